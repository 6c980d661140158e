"""Tests of farm_pipeline.segmentation.layers: class raster, field ids, tree kinds, polygons (paper sec. 3-4)."""

import numpy as np
import pandas as pd
import pytest
from affine import Affine

from farm_pipeline.segmentation import layers as L
from farm_pipeline.core.errors import InputError


def _scene():
    """200 x 200 px at 0.5 m: 2 fields, a woodlot, a tree line, background elsewhere."""
    lab = np.full((200, 200), 1, np.int32)  # 1: background (grass/road)
    lab[10:90, 10:190] = 2  # field A (top)
    lab[110:190, 100:190] = 3  # field B (bottom right)
    lab[110:190, 10:70] = 4  # woodlot 30 x 40 m
    lab[95:103, 10:190] = 5  # tree line 4 m x 90 m
    classes = pd.DataFrame({"region_id": [1, 2, 3, 4, 5], "label": ["background", "field", "field", "tree", "tree"]})
    return lab, classes


def test_build_layers_classes_ids_and_kinds():
    lab, classes = _scene()
    lay = L.build_layers(lab, classes, None, 0.5)
    assert lay.class_map.dtype == np.uint8
    assert (lay.class_map[lab == 2] == 1).all() and (lay.class_map[lab == 1] == 0).all()
    # field ids are ordered by centroid (top field first) and cover exactly the field pixels
    assert lay.field_ids[50, 50] == 1 and lay.field_ids[150, 150] == 2
    assert ((lay.field_ids > 0) == (lay.class_map == 1)).all()
    f = lay.fields.set_index("field_id")
    np.testing.assert_allclose(f.loc[1, "area_m2"], 80 * 180 * 0.25)
    np.testing.assert_allclose(f.loc[1, "geometry"].area * 0.25, 80 * 180 * 0.25, rtol=0.01)
    assert f.loc[2, "region_id"] == 3
    # trees: woodlot clustered, tree line linear, with plausible width
    t = lay.tree_regions
    assert len(t) == 2
    kinds = {int(lay.tree_region_ids[r, c]): k for (r, c), k in (((150, 40), "clustered"), ((99, 100), "linear"))}
    for rid, kind in kinds.items():
        row = t[t.region_id == rid].iloc[0]
        assert row.kind == kind, row
    line = t[t.kind == "linear"].iloc[0]
    assert 2.5 <= line.width_m <= 6.0 and 70 <= line.length_m <= 110
    assert lay.background.sum() == (lab == 1).sum()


def test_ids_do_not_depend_on_region_numbering():
    lab, classes = _scene()
    perm = np.array([0, 5, 3, 4, 1, 2])  # renumber regions
    lab2 = perm[lab]
    classes2 = classes.assign(region_id=perm[classes.region_id.to_numpy()])
    a = L.build_layers(lab, classes, None, 0.5)
    b = L.build_layers(lab2, classes2, None, 0.5)
    assert np.array_equal(a.field_ids, b.field_ids)
    assert np.array_equal(a.tree_region_ids, b.tree_region_ids)


def test_to_geodataframes_world_coordinates_and_core_filter():
    lab, classes = _scene()
    lay = L.build_layers(lab, classes, None, 0.5)
    tr = Affine(0.5, 0, 500000.0, 0, -0.5, 4600000.0)
    fields, trees = L.to_geodataframes(lay, tr, "EPSG:32615")
    assert fields.crs.to_epsg() == 32615 and len(fields) == 2
    minx, miny, maxx, maxy = fields[fields.field_id == 1].total_bounds
    np.testing.assert_allclose([minx, maxy], [500000 + 10 * 0.5, 4600000 - 10 * 0.5], atol=0.6)
    np.testing.assert_allclose(fields.geometry.area.sort_values().to_numpy(), np.sort(fields.area_m2.to_numpy()), rtol=0.02)
    # keep only objects anchored in the top half of the tile
    core = (500000.0, 4600000.0 - 50.0, 500100.0, 4600000.0)
    f2, t2 = L.to_geodataframes(lay, tr, "EPSG:32615", keep_in=core)
    assert f2.field_id.tolist() == [1]
    assert set(t2.kind) == {"linear"}  # the tree line's point lies at row ~99 (49.5 m)


def test_no_fields_and_all_forest_give_valid_empty_layers():
    lab = np.ones((64, 64), np.int32)
    lay = L.build_layers(lab, {1: "background"}, None, 1.0)
    assert (lay.class_map == 0).all() and len(lay.fields) == 0 and len(lay.tree_regions) == 0
    f, t = L.to_geodataframes(lay, Affine(1, 0, 0, 0, -1, 64), "EPSG:32615")
    assert len(f) == 0 and len(t) == 0 and list(f.columns)[:2] == ["field_id", "area_m2"]
    forest = L.build_layers(lab, {1: "tree"}, None, 1.0)
    assert (forest.class_map == 2).all() and len(forest.fields) == 0
    assert forest.tree_regions.kind.tolist() == ["clustered"] and not forest.background.any()


def test_invalid_pixels_and_small_objects():
    lab = np.zeros((50, 50), np.int32)
    lab[:, 10:] = 1
    lab[20:23, 20:23] = 2  # 9 m² field sliver -> background
    lay = L.build_layers(lab, {1: "background", 2: "field"}, None, 1.0)
    assert not lay.valid[:, :10].any() and not lay.background[:, :10].any()
    assert (lay.class_map == 1).sum() == 0 and len(lay.fields) == 0


def test_bad_inputs():
    lab = np.ones((10, 10), np.int32)
    with pytest.raises(InputError):
        L.build_layers(lab, {1: "lake"}, None, 1.0)
    with pytest.raises(InputError):
        L.build_layers(lab.astype(float), {1: "field"}, None, 1.0)
    with pytest.raises(InputError):
        L.build_layers(lab, {1: "field"}, np.zeros((5, 5, 3), np.uint8), 1.0)
    with pytest.raises(InputError):
        L.build_layers(lab, {1: "field"}, None, -1.0)
    with pytest.raises(InputError):
        L.build_layers(lab, [("x", 1)], None, 1.0)


def test_field_edge_trimming_removes_margin_of_other_colour():
    """A field region that swallowed a 2 m grass margin of another colour gives it back."""
    rs = np.random.default_rng(0)
    rgb = np.zeros((100, 100, 3), np.float32)
    rgb[:] = (150, 120, 60)  # field colour
    rgb[:, 86:] = (60, 140, 50)  # 2 m grass margin (cols 86..89) + grass region
    rgb += rs.normal(0, 4, rgb.shape)
    rgb = np.clip(rgb, 0, 255).astype(np.uint8)
    lab = np.ones((100, 100), np.int32)
    lab[:, 90:] = 2  # the field region swallowed the margin
    classes = {1: "field", 2: "background"}
    lay = L.build_layers(lab, classes, rgb, 0.5)
    assert (lay.class_map[:, 87:90] == 0).mean() > 0.9  # margin is background
    assert (lay.class_map[:, :84] == 1).mean() > 0.99  # field interior untouched
    off = L.build_layers(lab, classes, rgb, 0.5, L.LayerParams(trim_edge_m=0))
    assert (off.class_map[:, :90] == 1).all()
