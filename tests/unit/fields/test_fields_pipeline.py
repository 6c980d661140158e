"""The field PLM of a tile end to end, and its handling of bad fields (paper sec. 5)."""

import math

import numpy as np
import pytest
from affine import Affine
from shapely import STRtree
from shapely.geometry import LineString

from farm_pipeline.core.errors import InputError
from farm_pipeline.fields.orientation import angle_difference
from farm_pipeline.fields.layout import (field_crop_instances, layout_fields, longest_boundary_direction,
                                           resolve_field_edits)
from farm_pipeline.fields.matching import load_crop_table


def scene(seed=0):
    """A 0.5 m scene: a striped field (rows at 30 deg), a uniform field, a tiny and a thin field."""
    H, W = 200, 320
    yy, xx = np.mgrid[0:H, 0:W].astype(np.float32)
    rs = np.random.default_rng(seed)
    th = math.radians(30)
    u = -xx * math.sin(th) + yy * math.cos(th)
    img = np.empty((H, W, 3), np.float32)
    img[:] = [95, 115, 70]
    stripes = 0.5 + 0.5 * np.sin(2 * np.pi * u / 6.0)
    ids = np.zeros((H, W), np.int32)
    ids[10:190, 10:150] = 1
    ids[20:120, 165:310] = 2  # 72.5 x 50 m, no rows visible
    ids[150:154, 170:174] = 3  # 2 m x 2 m
    ids[135:137, 165:315] = 4  # 1 m wide strip
    f1 = ids == 1
    img[f1] = np.array([60, 110, 45]) * stripes[f1, None] + np.array([130, 105, 80]) * (1 - stripes[f1, None])
    img[ids == 2] = [140, 115, 90]
    img += rs.normal(0, 4, img.shape)
    return np.clip(img, 0, 255).astype(np.uint8), ids, th


def test_layout_striped_uniform_tiny_and_thin_fields():
    rgb, ids, th = scene()
    tab = load_crop_table()
    lay = layout_fields(rgb, ids, 0.5, {1: "corn", 2: "corn", 3: "corn", 4: "wheat"}, tab)
    s = lay.summary.set_index("field_id")
    assert s.loc[1, "orientation_source"] == "image"
    assert s.loc[2, "orientation_source"] == "boundary_fallback" and "no orientation signal" in s.loc[2, "note"]
    assert s.loc[3, "orientation_source"] == "none" and "too small" in s.loc[3, "note"]
    assert s.loc[4, "orientation_source"] == "none" and "thin" in s.loc[4, "note"]
    dense = {f: [p for fid, k, p in lay.strands if fid == f and k == "dense"] for f in (1, 2, 3, 4)}
    assert not dense[3] and not dense[4]
    # striped field: dense rows follow the image's row direction
    e = np.degrees(np.concatenate([angle_difference(np.arctan2(*np.diff(p, axis=0).T[::-1]), th)
                                   for p in dense[1]]))
    assert np.median(e) < 4.0
    # uniform field: rows along its longest boundary (the 72.5 m side, along +col)
    e2 = np.degrees(np.concatenate([angle_difference(np.arctan2(*np.diff(p, axis=0).T[::-1]), 0.0)
                                    for p in dense[2]]))
    assert np.percentile(e2, 90) < 3.0
    for f in (1, 2):
        lines = [LineString(p) for p in dense[f]]
        a, b = STRtree(lines).query(lines, predicate="crosses")
        assert (a != b).sum() == 0
        c = np.concatenate([np.round(p).astype(int) for p in dense[f]])
        assert (ids[c[:, 1], c[:, 0]] == f).mean() > 0.98
    assert lay.confidence[ids == 1].mean() > 3 * lay.confidence[ids == 2].mean()
    # crop instances on the two fields with rows
    tr = Affine(0.5, 0, 0, 0, -0.5, 0)
    plants = field_crop_instances(lay, ids, 0.5, {1: "corn", 2: "corn"}, tab,
                                  np.where(ids > 0, 0.5, np.nan).astype(np.float32), tr,
                                  lambda f: np.random.default_rng(f))
    assert set(plants.field_id) == {1, 2} and len(plants) > 5000


def test_longest_boundary_direction():
    m = np.zeros((100, 100), np.uint8)
    m[40:60, 10:90] = 1
    assert abs(longest_boundary_direction(m)) < 0.05 or abs(longest_boundary_direction(m) - math.pi) < 0.05
    m = m.T.copy()
    assert abs(longest_boundary_direction(m) - math.pi / 2) < 0.05


def test_field_edits_resolve_by_id_and_point():
    ids = np.zeros((50, 50), np.int32)
    ids[:25] = 1
    ids[25:] = 2
    tr = Affine(1, 0, 1000, 0, -1, 2000)
    ed = {"fields": [{"field_id": 1, "crop": "wheat"}, {"at": [1010.5, 1960.5], "growth_stage": 2},
                     {"at": [5000, 5000], "crop": "corn"}]}
    out = resolve_field_edits(ed, ids, tr)
    assert out == {1: {"crop": "wheat"}, 2: {"growth_stage": 2}}


def test_bad_inputs():
    rgb, ids, _ = scene()
    with pytest.raises(InputError):
        layout_fields(rgb, ids[:-1], 0.5, {}, load_crop_table())
    with pytest.raises(InputError):
        layout_fields(rgb, ids, 0.0, {}, load_crop_table())


def _dense_of(lay, f):
    return [p for fid, k, p in lay.strands if fid == f and k == "dense"]


def test_memoised_layout_is_identical_and_incremental(tmp_path):
    from farm_pipeline.fields.layout import edited_crop
    from farm_pipeline.core.memo import DiskMemo

    rgb, ids, th = scene(1)
    tab = load_crop_table()
    sub = {1: "corn", 2: "corn"}
    plain = layout_fields(rgb, ids, 0.5, sub, tab)
    m1 = DiskMemo(tmp_path / "memo")
    first = layout_fields(rgb, ids, 0.5, sub, tab, memo=m1)
    assert m1.hits == 0 and m1.misses > 0
    m2 = DiskMemo(tmp_path / "memo")
    again = layout_fields(rgb, ids, 0.5, sub, tab, memo=m2)
    assert m2.misses == 0 and m2.hits == m1.misses
    for lay in (first, again):
        assert len(lay.strands) == len(plain.strands)
        for (f, k, p), (f0, k0, p0) in zip(lay.strands, plain.strands):
            assert (f, k) == (f0, k0) and np.array_equal(p, p0)
    # a row-spacing edit of field 1: its sparse/deformed strands are reused, its dense ones are not
    ovr = {1: edited_crop(tab["corn"], {"row_spacing_m": 1.6})}
    m3 = DiskMemo(tmp_path / "memo")
    edited = layout_fields(rgb, ids, 0.5, sub, tab, overrides=ovr, memo=m3)
    assert m3.misses == 1 and m3.hits == m2.hits - 1
    fresh = layout_fields(rgb, ids, 0.5, sub, tab, overrides=ovr)
    for f in (1, 2):
        a, b = _dense_of(edited, f), _dense_of(fresh, f)
        assert len(a) == len(b) and all(np.array_equal(x, y) for x, y in zip(a, b))
    assert len(_dense_of(edited, 1)) < len(_dense_of(plain, 1))  # wider rows: fewer strands
    assert m3.prune() == 1  # the old dense entry of field 1


def test_memoised_plants_are_identical_and_only_the_edited_field_is_re_placed(tmp_path):
    import pandas as pd

    from farm_pipeline.core.memo import DiskMemo

    rgb, ids, _ = scene(2)
    tab = load_crop_table()
    sub = {1: "corn", 2: "corn"}
    lay = layout_fields(rgb, ids, 0.5, sub, tab)
    tr = Affine(0.5, 0, 0, 0, -0.5, 0)
    vit = np.where(ids > 0, 0.5, np.nan).astype(np.float32)

    def plants(edits=None, memo=None, memo_id=None):
        return field_crop_instances(lay, ids, 0.5, sub, tab, vit, tr, lambda f: np.random.default_rng(f),
                                    field_edits=edits, memo=memo, memo_id=memo_id)

    plain = plants()
    ident = {"rng": "default_rng(field id)"}
    m1 = DiskMemo(tmp_path / "plants")
    pd.testing.assert_frame_equal(plants(memo=m1, memo_id=ident), plain)
    assert (m1.hits, m1.misses) == (0, 2)
    m2 = DiskMemo(tmp_path / "plants")
    pd.testing.assert_frame_equal(plants(memo=m2, memo_id=ident), plain)
    assert (m2.hits, m2.misses) == (2, 0)
    # a growth-stage edit of field 2 re-places field 2 only, as a fresh run does
    stage = 1 if int(plain[plain.field_id == 2]["stage"].iloc[0]) != 1 else 3
    ed = {2: {"growth_stage": stage}}
    m3 = DiskMemo(tmp_path / "plants")
    edited = plants(ed, m3, ident)
    assert (m3.hits, m3.misses) == (1, 1)
    pd.testing.assert_frame_equal(edited, plants(ed))
    assert (edited[edited.field_id == 2]["stage"] == stage).all()
    assert not (plain[plain.field_id == 2]["stage"] == stage).any()
    pd.testing.assert_frame_equal(edited[edited.field_id == 1], plain[plain.field_id == 1])
    assert m3.prune() == 1  # field 2's old entry
    # another generator identity is another key: nothing is reused across seeds
    m4 = DiskMemo(tmp_path / "plants")
    plants(ed, m4, {"rng": "other"})
    assert m4.hits == 0
    with pytest.raises(ValueError):
        plants(memo=m4)


def _field_scene(kind, theta, pixel_size=1.0, seed=0):
    """A 1 m tile with one 150 x 90 m field (long side along +col): ``kind`` 'stripes' (rows at
    ``theta``, 4 m period, with local noise) or 'noise' (isotropic texture, no rows)."""
    H, W = 140, 220
    yy, xx = np.mgrid[0:H, 0:W].astype(np.float32)
    rs = np.random.default_rng(seed)
    ids = np.zeros((H, W), np.int32)
    ids[25:115, 35:185] = 1
    if kind == "stripes":
        u = -xx * math.sin(theta) + yy * math.cos(theta)
        g = 110 + 30 * np.sin(2 * np.pi * u / (4.0 / pixel_size)) + rs.normal(0, 15, (H, W))
    else:
        import cv2

        g = 110 + cv2.GaussianBlur(rs.normal(0, 30, (H, W)).astype(np.float32), (0, 0), 1.5)
    g = np.where(ids > 0, g, 150)
    rgb = np.clip(np.stack([g * 0.8, g, g * 0.6], -1), 0, 255).astype(np.uint8)
    return rgb, ids


def _dense_angles(lay, fid=1):
    segs = [p for f, k, p in lay.strands if f == fid and k == "dense"]
    return segs


def test_coherent_field_gets_straight_rows_along_the_image_direction():
    """Known truth: rows at 37 deg.  The field is detected as coherent, its rows are straight
    along 37 deg in the interior (beyond the boundary range), only the edge may bend."""
    from farm_pipeline.fields.layout import FieldPLMParams

    th = math.radians(37)
    rgb, ids = _field_scene("stripes", th)
    p = FieldPLMParams()
    lay = layout_fields(rgb, ids, 1.0, {1: "corn"}, load_crop_table(), p)
    s = lay.summary.set_index("field_id")
    assert s.loc[1, "orientation_source"] == "image"
    assert float(angle_difference(s.loc[1, "mean_angle"], th)) < math.radians(2)
    import cv2

    inner = cv2.distanceTransform(np.pad(ids == 1, 1).astype(np.uint8), cv2.DIST_L2, 5)[1:-1, 1:-1]
    errs = []
    for pts in _dense_angles(lay):
        mid = 0.5 * (pts[1:] + pts[:-1])
        d = np.diff(pts, axis=0)
        far = inner[np.round(mid[:, 1]).astype(int), np.round(mid[:, 0]).astype(int)] > p.boundary_range_m + 2
        errs.append(angle_difference(np.arctan2(d[far, 1], d[far, 0]), th))
    e = np.degrees(np.concatenate(errs))
    assert len(e) > 200 and np.percentile(e, 95) < 2.0  # straight, not waving
    # the sparse strands are straight lines along the detected direction
    sparse = [p_ for f, k, p_ in lay.strands if k == "sparse"]
    assert sparse
    for pts in sparse:
        d = np.diff(pts, axis=0)
        assert np.degrees(angle_difference(np.arctan2(d[:, 1], d[:, 0]), s.loc[1, "mean_angle"])).max() < 1e-6


def test_incoherent_noise_field_uses_the_boundary_following_default():
    from farm_pipeline.fields.layout import FieldPLMParams

    rgb, ids = _field_scene("noise", 0.0, seed=2)
    lay = layout_fields(rgb, ids, 1.0, {1: "corn"}, load_crop_table(), FieldPLMParams())
    s = lay.summary.set_index("field_id")
    assert s.loc[1, "orientation_source"] == "boundary_fallback"
    assert "longest boundary" in s.loc[1, "note"]
    e = np.degrees(np.concatenate([angle_difference(np.arctan2(*np.diff(p_, axis=0).T[::-1]), 0.0)
                                   for p_ in _dense_angles(lay)]))
    assert np.percentile(e, 90) < 3.0  # along the 150 m side (+col)
