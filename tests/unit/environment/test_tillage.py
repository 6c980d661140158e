"""Tillage texture of bare and harvested fields (issue 21): oriented, seamless, the template's amplitude."""

import math

import numpy as np
from affine import Affine

from farm_pipeline.environment.ground import GrassParams, field_row_angles, ground_colour, tillage_texture
from farm_pipeline.evaluation.metrics import structure_tensor_direction
from farm_pipeline.fields.matching import Template, template_texture_axis


def test_texture_follows_the_rows_has_the_template_amplitude_and_continues_across_a_seam():
    px, H, W = 1.0, 200, 240
    tr = Affine(px, 0, 500000.0, 0, -px, 4000000.0)
    ids = np.ones((H, W), np.int32)
    axis = np.array([12.0, 10.0, 6.0])
    for deg in (0.0, 30.0, 120.0):
        a = math.radians(deg)  # CRS: from east towards north
        t = tillage_texture(ids, tr, {1: (axis, a, 6.0)}, GrassParams(), seed=3)
        assert np.isfinite(t).all()
        n = t[..., 0] / axis[0]
        assert abs(n.mean()) < 0.15 and 0.75 < n.std() < 1.25, (n.mean(), n.std())
        np.testing.assert_allclose(t / axis, np.broadcast_to(n[..., None], t.shape), atol=1e-4)  # one colour axis
        # the dominant texture direction is the row direction (image space: from +col towards +row = -north)
        theta, coh = structure_tensor_direction((n * 40 + 128).clip(0, 255).astype(np.uint8), sigma_px=1.0)
        want = (-a) % math.pi
        err = abs((theta - want + math.pi / 2) % math.pi - math.pi / 2)
        assert math.degrees(err) < 10, (deg, math.degrees(theta), math.degrees(want))
    # a second tile overlapping the first by 40 columns: the same field has the same texture there
    t1 = tillage_texture(ids, tr, {1: (axis, 0.5, 6.0)}, seed=3)
    tr2 = tr * Affine.translation(W - 40, 0)
    t2 = tillage_texture(ids * 7, tr2, {7: (axis, 0.5, 6.0)}, seed=3)  # another tile, another local id
    np.testing.assert_array_equal(t1[:, W - 40:], t2[:, :40])
    # untextured pixels are NaN; another seed gives another texture
    ids2 = ids.copy()
    ids2[:, :10] = 2
    t3 = tillage_texture(ids2, tr, {1: (axis, 0.5, 6.0)}, seed=4)
    assert np.isnan(t3[:, :10]).all() and not np.allclose(t3[:, 10:], t1[:, 10:])


def test_template_axis_measures_the_fine_texture_and_the_ground_is_no_longer_flat():
    g = np.random.default_rng(0)
    flat = np.full((64, 64, 3), (150, 130, 100), np.float64)
    stripes = flat + 20.0 * np.sin(np.arange(64) * 2 * np.pi / 4)[None, :, None] * np.array([1.0, 0.9, 0.6])
    ax = template_texture_axis(Template("h", "harvested", stripes.clip(0, 255).astype(np.uint8), 1.0, "x"))
    assert np.all(ax > 0) and 11 < np.linalg.norm(ax) < 22, ax  # 20 * sqrt(1 + .81 + .36) / sqrt(2) = 20.8
    assert np.linalg.norm(template_texture_axis(Template("b", "bare_soil", flat.astype(np.uint8), 1.0, "x"))) < 1e-6
    ids = np.ones((40, 40), np.int32)
    cls = np.ones((40, 40), np.uint8)
    rgb = (g.normal(120, 10, (40, 40, 3))).clip(0, 255).astype(np.uint8)
    base = np.full((40, 40, 3), 150.0, np.float32)
    tex = tillage_texture(ids, Affine(1, 0, 0, 0, -1, 40), {1: (ax, 0.0, 6.0)})
    out = ground_colour(rgb, cls, 1.0, field_base=base, field_texture=tex)
    assert out.std() > 5 and abs(out.mean() - 150) < 5
    assert ground_colour(rgb, cls, 1.0, field_base=base).std() == 0


def test_row_angles_of_strands_are_their_axial_mean():
    import geopandas as gpd
    from shapely.geometry import LineString

    gdf = gpd.GeoDataFrame({"field_id": [1, 1, 2], "kind": ["dense"] * 3},
                           geometry=[LineString([(0, 0), (10, 10)]), LineString([(10, 10), (0, 0)]),
                                     LineString([(0, 0), (0, 5)])])
    a = field_row_angles(gdf)
    assert abs(a[1] - math.pi / 4) < 1e-9 and abs(a[2] - math.pi / 2) < 1e-9
