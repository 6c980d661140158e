"""Vitality (paper sec. 5.3): Grundland & Dodgson (2007) Decolorize, per-field normalisation."""

import numpy as np
import pytest

from farm_pipeline.core.errors import InputError
from farm_pipeline.fields.matching import load_crop_table, stage_of
from farm_pipeline.fields.vitality import decolorize, plant_vitality, vitality_map


def test_effect_zero_is_the_luminance():
    rs = np.random.default_rng(0)
    img = rs.integers(0, 256, (40, 50, 3)).astype(np.uint8)
    y = decolorize(img, effect=0.0)
    lum = (img.astype(float) / 255) @ np.array([0.2989360212937753847527155, 0.5870430744511212909351327,
                                                0.1140209042550033243121518])
    assert np.allclose(y, lum, atol=1e-5)


def test_isoluminant_colours_get_separated_and_output_is_deterministic():
    # red and green patches of (almost) equal luminance: plain grey cannot tell them apart
    img = np.zeros((64, 64, 3), np.float64)
    img[:, :32] = [0.8, 0.28, 0.4]
    img[:, 32:] = [0.2, 0.6, 0.2]
    lum = img @ np.array([0.29894, 0.58704, 0.11402])
    assert abs(lum[0, 0] - lum[0, 40]) < 0.02
    y = decolorize(img, effect=0.5, rng=np.random.default_rng(1))
    assert abs(float(y[:, :32].mean() - y[:, 32:].mean())) > 0.08
    assert (y >= 0).all() and (y <= 1).all()
    assert np.array_equal(y, decolorize(img, effect=0.5, rng=np.random.default_rng(1)))


def test_vitality_orders_healthy_above_senescent_and_skips_bare_land():
    rs = np.random.default_rng(2)
    img = np.zeros((80, 120, 3), np.float64)
    img[:, :60] = [64, 116, 46]  # healthy green canopy
    img[:, 60:] = [170, 160, 90]  # yellowing crop
    img = np.clip(img + rs.normal(0, 4, img.shape), 0, 255).astype(np.uint8)
    ids = np.zeros((80, 120), np.int32)
    ids[5:75, 5:115] = 1
    bare = ids.copy()
    bare[5:75, 5:115] = 2
    v = vitality_map(img, ids, {1: "corn"})
    assert np.isnan(v[ids == 0]).all()
    assert np.nanmean(v[:, :60]) > np.nanmean(v[:, 60:]) + 0.5
    f = v[ids == 1]
    assert f.min() >= 0 and f.max() <= 1 and f.max() - f.min() > 0.9  # normalised per field
    assert np.isnan(vitality_map(img, bare, {2: "bare_soil"})).all()
    assert np.isnan(vitality_map(img, bare, {2: "harvested"})).all()


def test_growth_stage_thresholds_follow_the_crop_intervals():
    corn = load_crop_table()["corn"]
    assert stage_of(np.array([0.1, 0.29, 0.31, 0.9]), corn.stages).tolist() == [1, 1, 2, 2]
    soy = load_crop_table()["soybean"]
    assert stage_of(np.array([0.2, 0.5, 0.8]), soy.stages).tolist() == [1, 2, 3]
    assert stage_of(np.array([0.5]), []).tolist() == [0]


def test_plant_vitality_is_the_mean_over_the_coverage_disk():
    v = np.zeros((21, 21), np.float32)
    v[:, 11:] = 1.0
    v[0, 0] = np.nan
    m = plant_vitality(v, np.array([10, 3]), np.array([10, 10]), 2.0)
    yy, xx = np.mgrid[-2:3, -2:3]
    disk = xx * xx + yy * yy <= 4
    expect = v[8:13, 8:13][disk].mean()
    assert m[0] == pytest.approx(expect, abs=1e-6)
    assert m[1] == 0.0


def test_bad_inputs():
    with pytest.raises(InputError):
        decolorize(np.zeros((4, 4)))
    with pytest.raises(InputError):
        decolorize(np.zeros((4, 4, 3)), effect=2.0)
    with pytest.raises(InputError):
        vitality_map(np.zeros((4, 4, 3), np.uint8), np.zeros((5, 4), np.int32))
