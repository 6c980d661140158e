"""Orientation field (paper sec. 5.2.1, after Chai et al. 2012) on seeded synthetic stripes."""

import numpy as np
import pytest

from farm_pipeline.core.errors import InputError
from farm_pipeline.fields.orientation import angle_difference, field_coherence, orientation_field


def stripes(theta, period=8.0, size=192, noise=10.0, seed=0):
    yy, xx = np.mgrid[0:size, 0:size].astype(np.float32)
    u = -xx * np.sin(theta) + yy * np.cos(theta)
    rs = np.random.default_rng(seed)
    return 120 + 40 * np.sin(2 * np.pi * u / period) + rs.normal(0, noise, (size, size))


def box_mask(size=192, m=16):
    mask = np.zeros((size, size), bool)
    mask[m:-m, m:-m] = True
    return mask


@pytest.mark.parametrize("theta", [0.0, 0.4, 1.3, 2.2, 3.0])
def test_straight_rows_direction(theta):
    mask = box_mask()
    a, c = orientation_field(stripes(theta), mask, 0.5)
    e = np.degrees(angle_difference(a[mask], theta))
    assert np.median(e) < 1.5
    assert np.percentile(e, 90) < 3.0
    assert c[mask].mean() > 0.5
    assert (a[~mask] == 0).all() and (c[~mask] == 0).all()
    assert a.dtype == np.float32 and (a >= 0).all() and (a < np.pi).all()


def test_curved_rows_direction():
    size = 192
    yy, xx = np.mgrid[0:size, 0:size].astype(np.float32)
    r = np.hypot(xx - 96, yy - 330)
    img = 120 + 40 * np.sin(2 * np.pi * r / 9.0) + np.random.default_rng(1).normal(0, 10, (size, size))
    truth = np.mod(np.arctan2(yy - 330, xx - 96) + np.pi / 2, np.pi)
    mask = box_mask()
    a, _ = orientation_field(img, mask, 0.5)
    e = np.degrees(angle_difference(a[mask], truth[mask]))
    assert np.median(e) < 2.0


def test_uniform_texture_has_low_confidence():
    mask = box_mask()
    img = 120 + np.random.default_rng(2).normal(0, 10, mask.shape)
    _, c = orientation_field(img, mask, 0.5)
    _, c_rows = orientation_field(stripes(0.7), mask, 0.5)
    assert c[mask].mean() < 0.15
    assert c_rows[mask].mean() > 3 * c[mask].mean()
    _, coh = field_coherence(*orientation_field(stripes(0.7), mask, 0.5), mask)
    assert coh > 0.5


def test_labels_keep_neighbouring_fields_apart():
    size = 192
    img = stripes(0.2, size=size)
    img[:, 96:] = stripes(1.4, size=size, seed=3)[:, 96:]
    labels = np.zeros((size, size), np.int32)
    labels[10:-10, 10:94] = 1
    labels[10:-10, 98:-10] = 2
    a, c = orientation_field(img, labels > 0, 0.5, labels=labels)
    for lab, th in ((1, 0.2), (2, 1.4)):
        m = labels == lab
        e = np.degrees(angle_difference(a[m], th))
        assert np.median(e) < 2.0
        assert np.percentile(e, 95) < 10.0  # no bleeding across the shared border


def test_bad_inputs():
    mask = box_mask()
    with pytest.raises(InputError):
        orientation_field(stripes(0.1), mask[:-1], 0.5)
    with pytest.raises(InputError):
        orientation_field(stripes(0.1), mask, 0.5, n_orient=16)
    with pytest.raises(InputError):
        orientation_field(stripes(0.1), mask, 0.0)
    a, c = orientation_field(stripes(0.1), np.zeros_like(mask), 0.5)
    assert not a.any() and not c.any()


# --------------------------------------------------------------- dominant row direction of a field


@pytest.mark.parametrize("theta_deg", [0.0, 17.0, 63.0, 90.0, 128.0, 171.0])
@pytest.mark.parametrize("pixel_size", [0.5, 1.0])
def test_dominant_direction_of_a_striped_field(theta_deg, pixel_size):
    """Synthetic striped field at a known angle (4 m period, noisy, a strong stray edge across
    it): the field-wide direction is recovered within 2 deg and the field is coherent."""
    from farm_pipeline.fields.orientation import dominant_row_direction

    th = np.radians(theta_deg)
    img = stripes(th, period=4.0 / pixel_size, noise=12.0, seed=int(theta_deg))
    img[100:103, :] += 80  # a track across the field: must not win over the rows
    rd = dominant_row_direction(img, box_mask(), pixel_size)
    assert rd.coherent and rd.support > 0.5 and rd.coherence > 0.5
    assert np.degrees(angle_difference(rd.angle, th)) < 2.0


def test_incoherent_noise_field_has_no_dominant_direction():
    from farm_pipeline.fields.orientation import dominant_row_direction

    rs = np.random.default_rng(3)
    img = cv2_blur(rs.normal(120, 25, (192, 192)).astype(np.float32), 1.0)
    rd = dominant_row_direction(img, box_mask(), 1.0)
    assert not rd.coherent and rd.coherence < 0.1
    flat = np.full((192, 192), 100.0, np.float32)
    rd = dominant_row_direction(flat, box_mask(), 1.0)
    assert not rd.coherent and rd.coherence == 0.0


def cv2_blur(a, s):
    import cv2

    return cv2.GaussianBlur(a, (0, 0), s)
