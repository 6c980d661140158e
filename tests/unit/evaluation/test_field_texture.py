"""Field texture measures of issue 21: local-std ratio per crop class and MS-SSIM inside fields."""

import numpy as np
import pytest

from farm_pipeline.core.errors import InputError
from farm_pipeline.evaluation.metrics import field_texture_by_class, masked_ms_ssim, ms_ssim


def _textured(seed=0, shape=(192, 192)):
    import cv2

    g = np.random.default_rng(seed)
    n = cv2.GaussianBlur(g.normal(0, 1, shape).astype(np.float32), (0, 0), 2.0)
    n = n / n.std()
    return np.clip(np.array([150, 130, 100])[None, None] + 25 * n[..., None], 0, 255).astype(np.uint8)


def test_masked_ms_ssim_is_one_on_identity_close_to_ms_ssim_on_the_full_frame_and_orders_degradations():
    img = _textured()
    full = np.ones(img.shape[:2], bool)
    assert masked_ms_ssim(img, img, full) == pytest.approx(1.0, abs=1e-6)
    noisy = np.clip(img + np.random.default_rng(1).normal(0, 20, img.shape), 0, 255).astype(np.uint8)
    flat = np.broadcast_to(img.reshape(-1, 3).mean(0).astype(np.uint8), img.shape).copy()
    m_noisy, m_flat = masked_ms_ssim(noisy, img, full), masked_ms_ssim(flat, img, full)
    assert m_flat < m_noisy < 1.0
    # the same statistic as pytorch-msssim's (which drops the borders instead of reflecting them)
    assert m_noisy == pytest.approx(ms_ssim(noisy, img), abs=0.05)
    # only the field counts: a different outside does not change it much, a tiny field gives None
    mask = np.zeros(img.shape[:2], bool)
    mask[40:150, 30:160] = True
    other = img.copy()
    other[~mask] = 0
    assert masked_ms_ssim(other, img, mask) > 0.9
    tiny = np.zeros(img.shape[:2], bool)
    tiny[5:15, 5:15] = True
    assert masked_ms_ssim(img, img, tiny) is None


def test_texture_ratio_per_class_known_answers():
    img = _textured(2, (160, 240))
    ids = np.zeros(img.shape[:2], np.int32)
    ids[10:150, 10:115] = 1
    ids[10:150, 125:230] = 2
    flat = img.copy()
    flat[ids == 2] = img[ids == 2].mean(0).astype(np.uint8)  # field 2 rendered as one flat colour
    out = field_texture_by_class(flat, img, ids, {1: "wheat", 2: "harvested"}, 1.0)
    assert out["wheat"]["field_texture_ratio"] == pytest.approx(1.0, abs=1e-6)
    assert out["harvested"]["field_texture_ratio"] == pytest.approx(0.0, abs=1e-6)
    assert out["wheat"]["field_ms_ssim"] == pytest.approx(1.0, abs=1e-6) and out["harvested"]["field_ms_ssim"] < 0.5
    # a render with twice the contrast has about twice the local standard deviation
    loud = np.clip((img.astype(float) - 128) * 2 + 128, 0, 255).astype(np.uint8)
    r = field_texture_by_class(loud, img, ids, {1: "corn"}, 1.0)
    assert 1.8 < r["corn"]["field_texture_ratio"] < 2.1 and r["unknown"]["fields"] == 1
    with pytest.raises(InputError):
        field_texture_by_class(img, img, ids[:10], {}, 1.0)
