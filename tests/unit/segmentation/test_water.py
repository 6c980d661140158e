"""Water layer (an extension beyond the paper): detection against synthetic truth, the layer
overlay and its consumers."""

import numpy as np
import pytest
import rasterio.features

from farm_pipeline.checks import check_layer_partition
from farm_pipeline.core.errors import InputError
from farm_pipeline.environment.ground import ground_colour
from farm_pipeline.segmentation import layers
from farm_pipeline.segmentation.water import WaterParams, detect_water, label_water_bodies, ndwi
from farm_pipeline.synth.farm import CLASS_WATER, generate_farm


def _iou(a, b):
    return (a & b).sum() / max((a | b).sum(), 1)


@pytest.fixture(scope="module")
def wet():
    # seed 7 was not used to tune the detector (seeds 0-2 were)
    return generate_farm(seed=7, size_m=256, pixel_size=0.5, water=True)


def test_ndwi_values():
    assert ndwi(np.array([60.0]), np.array([20.0]))[0] == pytest.approx(0.5)
    assert ndwi(np.array([0.0]), np.array([0.0]))[0] == 0.0


def test_synthetic_water_recovered_with_nir(wet):
    truth = wet.class_map == CLASS_WATER
    assert truth.sum() > 2000
    m, method = detect_water(wet.rgb, wet.pixel_size, nir=wet.nir)
    assert method == "ndwi"
    assert _iou(m, truth) > 0.9
    # every pond is found on its own
    for g in wet.water[wet.water.kind == "pond"].geometry:
        tp = rasterio.features.rasterize([g], out_shape=wet.shape, transform=wet.transform).astype(bool) & truth
        assert _iou(m & tp, tp) > 0.85


def test_synthetic_water_recovered_from_colour_and_texture(wet):
    truth = wet.class_map == CLASS_WATER
    m, method = detect_water(wet.rgb, wet.pixel_size, dem=wet.dem)
    assert method == "colour"
    assert _iou(m, truth) > 0.7


@pytest.mark.parametrize("seed", [3, 6])
def test_dry_scene_has_no_water(seed):
    s = generate_farm(seed=seed, size_m=256, pixel_size=0.5)
    m, _ = detect_water(s.rgb, s.pixel_size, nir=s.nir)
    assert not m.any()
    m_rgb, _ = detect_water(s.rgb, s.pixel_size, dem=s.dem)
    assert m_rgb.mean() < 0.002


def test_disabled_and_bad_input():
    rgb = np.full((20, 20, 3), 40, np.uint8)
    m, method = detect_water(rgb, 1.0, nir=np.zeros((20, 20)), params=WaterParams(enabled=False))
    assert method == "disabled" and not m.any()
    with pytest.raises(InputError, match="nir"):
        detect_water(rgb, 1.0, nir=np.zeros((10, 20)))
    with pytest.raises(InputError, match="pixel_size"):
        detect_water(rgb, 0.0)


def test_water_bodies_numbered_by_position():
    m = np.zeros((30, 30), bool)
    m[20:25, 2:6] = True  # lower
    m[2:6, 20:25] = True  # upper: id 1
    ids = label_water_bodies(m)
    assert ids[3, 21] == 1 and ids[21, 3] == 2 and ids.max() == 2


def test_with_water_overrides_layers_and_keeps_the_partition():
    cls = np.zeros((40, 40), np.uint8)
    fid = np.zeros((40, 40), np.int32)
    tid = np.zeros((40, 40), np.int32)
    cls[:, :20] = layers.CLASS_FIELD
    fid[:, :20] = 1
    cls[30:, 30:] = layers.CLASS_TREE
    tid[30:, 30:] = 1
    lay = layers.layers_from_rasters(cls, fid, tid, 1.0)
    w = np.zeros((40, 40), bool)
    w[10:20, 10:30] = True  # across the field edge
    out = layers.with_water(lay, w)
    assert (out.class_map[w] == layers.CLASS_WATER).all()
    assert (out.field_ids[w] == 0).all() and out.field_ids[0, 0] == 1
    assert (out.water_ids[w] == 1).all() and out.water_ids.max() == 1
    assert not out.background[w].any()
    ok, msg, stats = check_layer_partition(out.class_map, out.field_ids, out.tree_region_ids, water_id=out.water_ids)
    assert ok, msg
    assert stats["share_water"] == pytest.approx(w.mean())
    # rebuilt from the rasters (what the polygon assets do), the water stays
    again = layers.layers_from_rasters(out.class_map, out.field_ids, out.tree_region_ids, 1.0)
    assert (again.water_ids == out.water_ids).all()
    # the grass layer accepts the water class: the image colour under water
    rgb = np.zeros((40, 40, 3), np.uint8)
    rgb[w] = (30, 50, 60)
    g = ground_colour(rgb, out.class_map, 1.0, valid=None)
    assert np.abs(g[15, 20].astype(int) - (30, 50, 60)).max() <= 12  # blurred at 1 m
    bad, msg, _ = check_layer_partition(out.class_map, out.field_ids, out.tree_region_ids,
                                        water_id=np.zeros_like(out.water_ids))
    assert not bad and "water" in msg
