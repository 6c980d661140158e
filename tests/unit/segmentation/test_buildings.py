"""Built-up layer (issue 21 item 5, an extension beyond the paper): building footprints and yards
against the synthetic farmstead truth, a scene without buildings, the layers and bad input."""

import numpy as np
import pytest

from farm_pipeline.core.errors import InputError
from farm_pipeline.segmentation import layers as L
from farm_pipeline.segmentation.buildings import BuildingParams, detect_buildings
from farm_pipeline.synth.farm import CLASS_BUILDING, CLASS_YARD, generate_farm


@pytest.fixture(scope="module")
def farm():
    # seed 0 was one of the tuning seeds; the benchmark reports unseen seeds
    return generate_farm(seed=0, size_m=256, pixel_size=0.5, farmstead=True)


def _iou(a, b):
    return (a & b).sum() / max((a | b).sum(), 1)


@pytest.mark.parametrize("with_nir", [True, False])
def test_buildings_and_yard_match_the_synthetic_truth(farm, with_nir):
    s = farm
    b = detect_buildings(s.rgb, s.pixel_size, nir=s.nir if with_nir else None)
    assert b.method == ("ndvi" if with_nir else "colour")
    truth_b = s.class_map == CLASS_BUILDING
    truth_u = truth_b | (s.class_map == CLASS_YARD)
    assert truth_b.sum() > 1000
    assert _iou(b.building_ids > 0, truth_b) > 0.4
    assert _iou(b.built, truth_u) > 0.55
    # no building outside the farmstead (its yard grown by 10 m)
    far = ~np.asarray(__import__("cv2").dilate(truth_u.astype(np.uint8), np.ones((41, 41), np.uint8)), bool)
    assert not (b.building_ids[far] > 0).any()
    assert ((b.building_ids > 0) <= b.built).all()
    ids = np.unique(b.building_ids)
    assert list(ids) == list(range(ids.size))  # numbered 1..n


def test_no_buildings_in_a_scene_without_a_farmstead():
    s = generate_farm(seed=3, size_m=256, pixel_size=1.0)
    b = detect_buildings(s.rgb, s.pixel_size, nir=s.nir)
    assert b.built.sum() * s.pixel_size**2 < 400.0


def test_disabled_and_bad_input(farm):
    s = farm
    b = detect_buildings(s.rgb, s.pixel_size, params=BuildingParams(enabled=False))
    assert b.method == "disabled" and not b.built.any()
    with pytest.raises(InputError, match="nir"):
        detect_buildings(s.rgb, s.pixel_size, nir=s.nir[:10])
    with pytest.raises(InputError, match="uint8"):
        detect_buildings(s.rgb.astype(np.float32), s.pixel_size)
    with pytest.raises(InputError, match="pixel_size"):
        detect_buildings(s.rgb, 0.0)


def test_with_built_lays_the_layer_over_fields_and_background_only():
    cls = np.zeros((40, 40), np.uint8)
    cls[:, :20] = L.CLASS_FIELD
    cls[30:, 30:] = L.CLASS_TREE
    fid = np.where(cls == L.CLASS_FIELD, 1, 0).astype(np.int32)
    tid = np.where(cls == L.CLASS_TREE, 1, 0).astype(np.int32)
    lay = L.layers_from_rasters(cls, fid, tid, 1.0)
    built = np.zeros((40, 40), bool)
    built[10:35, 10:35] = True
    bid = np.zeros((40, 40), np.int32)
    bid[15:20, 15:25] = 1
    out = L.with_built(lay, built, bid)
    assert (out.class_map[10:30, 10:30] == L.CLASS_BUILT).all()
    assert (out.class_map[30:35, 30:35] == L.CLASS_TREE).all()  # trees stay
    assert (out.field_ids[out.class_map == L.CLASS_BUILT] == 0).all()
    assert (out.field_ids[:, :10] == 1).all()
    assert (out.building_ids[15:20, 15:25] == 1).all() and out.building_ids.sum() == 50
    from farm_pipeline.checks import check_layer_partition

    ok, msg, _ = check_layer_partition(out.class_map, out.field_ids, out.tree_region_ids, water_id=out.water_ids,
                                       building_id=out.building_ids)
    assert ok, msg
    bad = out.building_ids.copy()
    bad[0, 39] = 3  # a building id on background
    ok, msg, _ = check_layer_partition(out.class_map, out.field_ids, out.tree_region_ids, building_id=bad)
    assert not ok and "building id" in msg
    with pytest.raises(InputError, match="shape"):
        L.with_built(lay, built[:5], bid)
