"""Crop instances along dense strands (paper sec. 5.2.2 / 5.3)."""

import math

import numpy as np
import pytest
from affine import Affine

from farm_pipeline.fields.placement import crop_rows, place_plants, plants_to_geodataframe
from farm_pipeline.fields.matching import load_crop_table


def _setup():
    H, W = 120, 200
    mask = np.zeros((H, W), bool)
    mask[10:110, 10:190] = True
    th = math.radians(20)
    t = np.array([math.cos(th), math.sin(th)])
    n = np.array([-t[1], t[0]])
    strands = [np.array([100, 60]) + o * n + np.linspace(-120, 120, 121)[:, None] * t for o in (-12, 0, 12)]
    tr = Affine(0.5, 0, 500000.0, 0, -0.5, 4600000.0)
    return mask, strands, th, tr


def test_plants_follow_rows_at_plant_and_row_spacing():
    mask, strands, th, tr = _setup()
    corn = load_crop_table()["corn"]
    vit = np.full(mask.shape, 0.6, np.float32)
    df = place_plants(strands, mask, corn, 0.5, 3, vit, np.random.default_rng(0), tr, field_id=7)
    assert len(df) > 1000 and (df.field_id == 7).all() and (df.crop == "corn").all()
    # world yaw of an image direction th (north-up, rows grow southwards) is -th, up to the jitter
    dyaw = np.angle(np.exp(1j * (df.yaw.to_numpy() + th) * 2)) / 2  # undirected difference
    assert np.median(np.abs(np.degrees(dyaw))) < 8
    # inside the field
    c, r = (~tr * (df.x.to_numpy(), df.y.to_numpy()))
    assert mask[np.floor(r).astype(int), np.floor(c).astype(int)].mean() > 0.99
    # along-row spacing: number of plants ~ total row length / plant spacing
    rows = crop_rows(strands, 3, corn.row_spacing_m / 0.5)
    assert len(rows) == 9
    # each strand stands for 3 rows 0.76 m apart: offsets across the row direction
    nrm = np.array([-math.sin(th), math.cos(th)])
    across = (np.stack([c, r], 1) - [100.5, 60.5]) @ nrm * 0.5  # metres
    lanes = np.round((across + 6) / 0.76)
    assert len(np.unique(lanes)) >= 9
    assert (df.stage == 2).all()  # v = 0.6 is in corn's (0.3, 1) stage
    assert np.allclose(df.vitality, 0.6, atol=1e-5)
    assert (df.height_m > 0).all()


def test_edits_and_determinism_and_bare_land():
    mask, strands, th, tr = _setup()
    tab = load_crop_table()
    vit = np.full(mask.shape, 0.2, np.float32)
    a = place_plants(strands, mask, tab["corn"], 0.5, 3, vit, np.random.default_rng(5), tr, 1)
    b = place_plants(strands, mask, tab["corn"], 0.5, 3, vit, np.random.default_rng(5), tr, 1)
    assert a.equals(b)
    assert (a.stage == 1).all()
    c = place_plants(strands, mask, tab["corn"], 0.5, 3, vit, np.random.default_rng(5), tr, 1, vitality_offset=0.5)
    assert (c.stage == 2).all() and np.allclose(c.vitality, 0.7, atol=1e-5)
    d = place_plants(strands, mask, tab["corn"], 0.5, 3, vit, np.random.default_rng(5), tr, 1, growth_stage=2)
    assert (d.stage == 2).all()
    e = place_plants(strands, mask, tab["bare_soil"], 0.5, 1, None, np.random.default_rng(5), tr, 1)
    assert len(e) == 0
    keep = place_plants(strands, mask, tab["corn"], 0.5, 3, vit, np.random.default_rng(5), tr, 1,
                        keep=lambda x, y: x < 500050.0)
    assert 0 < len(keep) < len(a) and (keep.x < 500050.0).all()
    g = plants_to_geodataframe(a, "EPSG:32615")
    assert g.crs.to_epsg() == 32615 and len(g) == len(a)
    assert np.allclose(g.geometry.x, a.x)
