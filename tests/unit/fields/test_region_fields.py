"""Region-wide fields (issue 16): merge across seams, one decision per crossing field, row lattice."""

import math
import sys

import numpy as np
import pandas as pd
import pytest
from affine import Affine
from shapely import box
from shapely.geometry import LineString

from farm_pipeline.core.errors import InputError
from farm_pipeline.fields import region_fields as rf
from farm_pipeline.fields.layout import FieldPLMParams, layout_fields
from farm_pipeline.fields.strands import straight_strands

# region raster: 200 x 100 px at 1 m, origin (1000, 2000); two tiles of 100 px, halo 10 px
PX, X0, Y0, T, H = 1.0, 1000.0, 2000.0, 100, 10
TRUTH = np.zeros((100, 200), np.int32)
TRUTH[10:60, 30:170] = 1  # crosses the seam x = 100 px
TRUTH[10:90, 5:25] = 2  # tile 0 only (75 px from tile 1's raster)
TRUTH[70:90, 101:108] = 3  # right of the seam, inside tile 0's halo: tile 1's field, seen by both


def _view(col, crops=None, angle=None, conf=1.0, edits=None, relabel=None, edited=()):
    c0 = max(0, col * T - H)
    c1 = min(200, (col + 1) * T + H)
    ids = TRUTH[:, c0:c1].copy()
    if relabel:  # tiles number their fields independently
        ids = np.vectorize(lambda v: relabel.get(v, v))(ids).astype(np.int32)
    tr = Affine(PX, 0, X0 + c0 * PX, 0, -PX, Y0)
    core = (slice(0, 100), slice(col * T - c0, col * T - c0 + T))
    fids = sorted(int(f) for f in np.unique(ids) if f > 0)
    crops = crops or {}
    classes = pd.DataFrame({"field_id": fids, "crop": [crops.get(f, "corn") for f in fids],
                            "subcategory": [crops.get(f, "corn") + "_t" for f in fids],
                            "ground_r": [10.0 * (col + 1)] * len(fids), "ground_g": [20.0] * len(fids),
                            "ground_b": [30.0] * len(fids), "edited": [f in edited for f in fids]})
    a = None if angle is None else np.full(ids.shape, angle, np.float32)
    c = None if angle is None else np.full(ids.shape, conf, np.float32)
    return rf.TileFieldView(f"r__c{col:03d}_r000", ids, tr, core, classes, a, c, edits or {})


def test_a_field_crossing_the_seam_is_merged_with_the_smallest_id_and_one_decision():
    # tile 1 numbers the crossing field 7 and the seam-side field 3 as 4
    v0 = _view(0, crops={1: "corn"}, angle=0.3)
    v1 = _view(1, crops={7: "wheat", 4: "corn"}, angle=0.3, relabel={1: 7, 3: 4})
    table, st = rf.merge_region_fields([v0, v1])
    rid = rf.region_field_id("r__c000_r000", 1)
    cross = table[table["region_field_id"] == rid]
    assert sorted(zip(cross["tile"], cross["field_id"])) == [("r__c000_r000", 1), ("r__c001_r000", 7)]
    assert cross["crossing"].all() and set(cross["n_tiles"]) == {2}
    # area vote: tile 0 owns 70 columns of the field's core, tile 1 70 as well -> tie broken by crop name
    assert set(cross["crop"]) == {"corn"} and set(cross["subcategory"]) == {"corn_t"}
    assert set(cross["ground_r"]) == {10.0}  # the representative's (tile 0's) ground colour
    # field 3 lies in tile 1's core (and tile 0's halo): merged with tile 0's view, but not crossing
    f3 = table[table["region_field_id"] == rf.region_field_id("r__c000_r000", 3)]
    assert sorted(zip(f3["tile"], f3["field_id"])) == [("r__c000_r000", 3), ("r__c001_r000", 4)]
    assert not f3["crossing"].any()
    # field 2 is seen by tile 0 only: merged with nothing, not in the table
    assert 2 not in set(table.loc[table["tile"] == "r__c000_r000", "field_id"])
    assert st["crossing"] == 1
    # the order the tiles come in does not change the result (ids, decisions)
    t2, _ = rf.merge_region_fields(iter([v0, v1]))
    pd.testing.assert_frame_equal(table, t2)


def test_the_larger_part_decides_the_crop_and_a_user_crop_edit_wins():
    v0 = _view(0, crops={1: "wheat"})
    v1 = _view(1, crops={1: "corn"})
    # the field keeps 30 core columns in tile 0, 70 in tile 1
    v0.field_ids[:, : 60 + H] = np.where(v0.field_ids[:, : 60 + H] == 1, 0, v0.field_ids[:, : 60 + H])
    table, _ = rf.merge_region_fields([v0, v1])
    cross = table[table["crossing"]]
    assert set(cross["crop"]) == {"corn"} and set(cross["ground_r"]) == {20.0}
    v0e = _view(0, crops={1: "wheat"}, edited=(1,))
    v0e.field_ids[:] = v0.field_ids
    table, _ = rf.merge_region_fields([v0e, v1])
    cross = table[table["crossing"]]
    assert set(cross["crop"]) == {"wheat"} and cross["crop_edited"].all()


def test_row_direction_is_the_field_wide_doubled_angle_mean():
    a0, a1 = math.radians(10), math.radians(20)
    table, _ = rf.merge_region_fields([_view(0, angle=a0), _view(1, angle=a1)])
    ang = table.loc[table["crossing"], "row_angle"]
    assert np.allclose(ang, math.radians(15), atol=1e-4)
    # angles near 0 and pi are the same direction: the mean is 0, not pi / 2
    table, _ = rf.merge_region_fields([_view(0, angle=math.radians(2)), _view(1, angle=math.radians(178))])
    a = float(table.loc[table["crossing"], "row_angle"].iloc[0])
    assert min(a, math.pi - a) < 1e-4
    # no orientation signal: the longest boundary edge (the field is 140 x 50 px: horizontal)
    table, _ = rf.merge_region_fields([_view(0), _view(1)])
    a = float(table.loc[table["crossing"], "row_angle"].iloc[0])
    assert min(a, math.pi - a) < 0.05


def test_layout_edits_of_one_part_apply_to_the_whole_field():
    v0 = _view(0, edits={1: {"row_spacing_m": 1.5}})
    v1 = _view(1, edits={1: {"growth_stage": 3}})
    table, _ = rf.merge_region_fields([v0, v1])
    edits = set(table.loc[table["crossing"], "edit"])
    assert edits == {'{"growth_stage": 3, "row_spacing_m": 1.5}'}


def test_bad_tiles_are_refused_with_a_clear_error():
    v0, v1 = _view(0), _view(1)
    with pytest.raises(InputError, match="twice"):
        rf.merge_region_fields([v0, v0])
    v1.transform = v1.transform * Affine.translation(0.5, 0)
    with pytest.raises(InputError, match="not aligned"):
        rf.merge_region_fields([v0, v1])
    v2 = _view(1)
    v2.transform = Affine(0.5, 0, v2.transform.c, 0, -0.5, v2.transform.f)
    with pytest.raises(InputError, match="pixel grid"):
        rf.merge_region_fields([v0, v2])
    with pytest.raises(InputError, match="sorted"):
        rf.merge_region_fields(iter([_view(1), _view(0)]))


def test_apply_region_fields_replaces_the_crossing_fields_decisions_only():
    v0, v1 = _view(0, crops={1: "corn", 2: "wheat"}, angle=0.2), _view(1, crops={1: "wheat"}, angle=0.2)
    table, _ = rf.merge_region_fields([v0, v1])
    cut = rf.apply_region_fields(v1.classes, table[table["tile"] == v1.key], v1.key)
    r = cut.set_index("field_id")
    assert r.loc[1, "crop"] == "corn" and r.loc[1, "crossing"] and r.loc[1, "ground_r"] == 10.0
    assert r.loc[1, "region_field_id"] == rf.region_field_id("r__c000_r000", 1)
    assert not r.loc[3, "crossing"] and r.loc[3, "region_field_id"] == rf.region_field_id(v1.key, 3)
    # without region_fields: the tile's own table, tile-local region ids
    own = rf.apply_region_fields(v1.classes, None, v1.key)
    assert list(own["crop"]) == list(v1.classes["crop"]) and not own["crossing"].any()


def test_straight_strands_with_an_anchor_are_the_same_lines_in_every_frame():
    m = np.zeros((60, 80), bool)
    m[5:55, 5:75] = True
    a = 0.4
    s1 = straight_strands(m, a, 4.0, 1.0, 2, anchor=(-100.0, -30.0))
    # the same mask seen from a frame shifted by (13, 7) px
    m2 = np.zeros((80, 100), bool)
    m2[12:62, 18:88] = True
    s2 = straight_strands(m2, a, 4.0, 1.0, 2, anchor=(-87.0, -23.0))
    assert len(s1) == len(s2) > 5
    for p, q in zip(s1, s2):
        assert np.allclose(p + [13, 7], q, atol=1e-9)


def test_rows_of_a_crossing_field_meet_at_the_seam_from_both_tiles():
    """layout_fields with the region lattice in two tiles, clipped to their cores: every row of
    the field ending on the seam in one tile has the same end point and direction in the other."""
    ang = math.radians(33)
    rng = np.random.default_rng(0)
    strands_w = {}
    for col in (0, 1):
        v = _view(col, relabel={1: 5 + col})  # different local ids
        rgb = rng.integers(0, 255, (*v.field_ids.shape, 3), dtype=np.uint8)
        fid = 5 + col
        anchor = (~v.transform) * (X0, Y0)
        lay = layout_fields(rgb, v.field_ids, PX, {}, _crop_table(), FieldPLMParams(),
                            lattice={fid: (ang, *anchor)})
        summ = lay.summary.set_index("field_id")
        assert summ.loc[fid, "orientation_source"] == "region_lattice"
        core = box(X0 + col * T, Y0 - 100, X0 + (col + 1) * T, Y0)
        out = []
        for f, kind, pts in lay.strands:
            if f != fid or kind != "dense":
                continue
            xy = [v.transform * (c + 0.5, r + 0.5) for c, r in pts]
            g = LineString(xy).intersection(core)
            if not g.is_empty:
                out.append(g)
        strands_w[col] = out
    seam_x = X0 + T
    ends = {col: [] for col in (0, 1)}
    for col, lines in strands_w.items():
        for g in lines:
            for p in (g.coords[0], g.coords[-1]):
                if abs(p[0] - seam_x) < 1e-6:
                    ends[col].append(p)
    assert len(ends[0]) == len(ends[1]) >= 8
    e0, e1 = np.array(sorted(ends[0], key=lambda p: p[1])), np.array(sorted(ends[1], key=lambda p: p[1]))
    assert np.abs(e0 - e1).max() < 1e-6
    for g in strands_w[0] + strands_w[1]:
        (x0, y0), (x1, y1) = g.coords[0], g.coords[-1]
        assert abs(((math.atan2(-(y1 - y0), x1 - x0)) - ang + math.pi / 2) % math.pi - math.pi / 2) < 1e-6


def _crop_table():
    from farm_pipeline.core.croptable import load_crop_table

    return load_crop_table()


def test_a_2km_field_over_4x4_tiles_is_one_region_field_with_continuous_rows():
    """A 2 km x 1.96 km field (4 m pixels) over 16 tiles of 512 m: one region field, every part
    crossing, and every row end on every seam has its twin on the other side."""
    px, tile, halo, n = 4.0, 128, 8, 4
    truth = np.zeros((n * tile, n * tile), np.int32)
    truth[10:500, 4:504] = 1
    truth[0:6, 0:20] = 2  # a small field at the region's outer edge: clipped there, merged with nothing
    origin = (5000.0, 9000.0)
    views, frames = [], {}
    for row in range(n):
        for col in range(n):
            r0, c0 = max(0, row * tile - halo), max(0, col * tile - halo)
            r1, c1 = min(n * tile, (row + 1) * tile + halo), min(n * tile, (col + 1) * tile + halo)
            ids = truth[r0:r1, c0:c1] * (10 + row * n + col)  # each tile numbers its own fields
            ids[truth[r0:r1, c0:c1] == 2] = 1
            tr = Affine(px, 0, origin[0] + c0 * px, 0, -px, origin[1] - r0 * px)
            core = (slice(row * tile - r0, row * tile - r0 + tile), slice(col * tile - c0, col * tile - c0 + tile))
            fids = sorted(int(f) for f in np.unique(ids) if f > 0)
            classes = pd.DataFrame({"field_id": fids, "crop": ["corn"] * len(fids), "subcategory": ["corn"] * len(fids),
                                    "ground_r": [1.0] * len(fids), "ground_g": [2.0] * len(fids),
                                    "ground_b": [3.0] * len(fids), "edited": [False] * len(fids)})
            a = np.full(ids.shape, 0.7, np.float32)
            key = f"big__c{col:03d}_r{row:03d}"
            views.append(rf.TileFieldView(key, ids, tr, core, classes, a, np.ones_like(a), {}))
            frames[key] = (ids, tr, core, classes)
    table, st = rf.merge_region_fields(iter(views))
    big = table[table["crossing"]]
    assert big["region_field_id"].nunique() == 1 and len(big) == 16 and set(big["n_tiles"]) == {16}
    assert np.allclose(big["row_angle"], 0.7, atol=1e-5)
    assert not ((table["tile"] == "big__c000_r000") & (table["field_id"] == 1)).any()
    ends = []
    for key, (ids, tr, core, classes) in frames.items():
        cut = rf.apply_region_fields(classes, table[table["tile"] == key], key)
        lat = rf.region_lattice(cut, (~tr) * origin)
        assert len(lat) == 1
        z = np.zeros(ids.shape, np.float32)
        lay = layout_fields(np.zeros((*ids.shape, 3), np.uint8), ids, px, {}, _crop_table(), FieldPLMParams(),
                            orientation=(z, z), lattice=lat)
        (rs, cs) = core
        cb = box(*(tr * (cs.start, rs.stop)), *(tr * (cs.stop, rs.start)))
        for f, kind, pts in lay.strands:
            if kind != "dense" or f not in lat:
                continue
            g = LineString([tr * (c + 0.5, r + 0.5) for c, r in pts]).intersection(cb)
            for part in getattr(g, "geoms", [g]):
                if part.is_empty:
                    continue
                for p in (part.coords[0], part.coords[-1]):
                    on_v = min(abs((p[0] - origin[0]) / px - k * tile) for k in range(1, n)) < 1e-6
                    on_h = min(abs((origin[1] - p[1]) / px - k * tile) for k in range(1, n)) < 1e-6
                    if on_v or on_h:
                        ends.append((key, p))
    assert len(ends) > 300
    pts = np.array([p for _, p in ends])
    keys = np.array([k for k, _ in ends])
    for i, (k, p) in enumerate(ends):
        d = np.hypot(*(pts - p).T)
        assert ((d < 1e-6) & (keys != k)).any(), (k, p)


def test_tiles_of_two_regions_are_refused():
    v0, v1 = _view(0), _view(1)
    v1.key = "other__c001_r000"
    with pytest.raises(InputError, match="region 'other'"):
        rf.merge_region_fields([v0, v1])


def test_a_field_touching_the_region_edge_is_clipped_there_and_still_merged(monkeypatch):
    """A field from the region's west edge to its east edge, across the seam: one region field
    (the outer edge is no seam: nothing beyond it), its rows clipped at the raster's edge."""
    truth = np.zeros((100, 200), np.int32)
    truth[20:80, :] = 1  # touches both outer edges, crosses the seam at x = 100 px
    monkeypatch.setattr(sys.modules[__name__], "TRUTH", truth)
    v0, v1 = _view(0, angle=0.0), _view(1, angle=0.0)
    table, st = rf.merge_region_fields([v0, v1])
    assert st["crossing"] == 1 and set(table["region_field_id"]) == {rf.region_field_id("r__c000_r000", 1)}
    # the region lattice in tile 0 (whose raster starts at the region's west edge): the rows of
    # the field are laid and clipped at that edge (no error, nothing beyond the region)
    row0 = table[table["tile"] == "r__c000_r000"].iloc[0]
    assert row0["crossing"]
    anchor = (~v0.transform) * (X0, Y0)
    rgb = np.random.default_rng(1).integers(0, 255, (*v0.field_ids.shape, 3), dtype=np.uint8)
    lay = layout_fields(rgb, v0.field_ids, PX, {}, _crop_table(), FieldPLMParams(),
                        lattice={1: (0.0, *anchor)})
    dense = [pts for f, kind, pts in lay.strands if f == 1 and kind == "dense"]
    assert len(dense) >= 8
    xs = np.concatenate([np.asarray(p)[:, 0] for p in dense])
    assert xs.min() >= -0.5 and xs.min() < 2.0  # from the region's west edge, not beyond it
