"""Tests of farm_pipeline.segmentation.features (paper sec. 4 eq. (1) default f, sec. 5.1 matching)."""

import numpy as np
import pytest

from farm_pipeline.segmentation import features as F
from farm_pipeline.core.errors import InputError


def _stripes(h, w, period_px, angle, seed, base=(90, 130, 60), amp=40):
    rng = np.random.default_rng(seed)
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    u = xx * np.cos(angle) + yy * np.sin(angle)
    s = np.sin(2 * np.pi * u / period_px)
    img = np.array(base, np.float32)[None, None, :] + amp * s[:, :, None]
    img += rng.normal(0, 4, img.shape)
    return np.clip(img, 0, 255).astype(np.uint8)


def _noise(h, w, seed, base=(40, 80, 40), amp=35, blur=2):
    import cv2

    rng = np.random.default_rng(seed)
    n = rng.normal(0, 1, (h, w)).astype(np.float32)
    n = cv2.GaussianBlur(n, (0, 0), blur)
    n /= n.std() + 1e-6
    img = np.array(base, np.float32)[None, None, :] + amp * n[:, :, None]
    return np.clip(img, 0, 255).astype(np.uint8)


def test_shape_names_and_finite():
    img = _stripes(96, 96, 8, 0.3, 0)
    f = F.region_features(img, np.ones((96, 96), bool), 0.5)
    assert f.shape == (F.N_FEATURES,) == (len(F.feature_names()),)
    assert f.dtype == np.float32 and np.isfinite(f).all()
    groups = F.feature_groups()
    assert sorted(np.concatenate(list(groups.values())).tolist()) == list(range(F.N_FEATURES))
    # LBP histograms sum to 1 per radius
    lbp = f[groups["lbp"]].reshape(2, -1)
    np.testing.assert_allclose(lbp.sum(axis=1), 1.0, atol=1e-5)


def test_batch_matches_single_and_colour_means():
    h = w = 64
    img = np.zeros((h, w, 3), np.uint8)
    img[:, :32] = (200, 50, 10)
    img[:, 32:] = (10, 60, 220)
    labels = np.zeros((h, w), np.int32)
    labels[:, :32] = 7
    labels[:, 32:] = 3
    ids, X = F.batch_region_features(img, labels, 1.0)
    assert ids.tolist() == [3, 7]
    names = F.feature_names()
    r = names.index("colour_r_mean")
    b = names.index("colour_b_mean")
    np.testing.assert_allclose(X[1, r], 200 / 255, atol=1e-4)
    np.testing.assert_allclose(X[0, b], 220 / 255, atol=1e-4)
    np.testing.assert_allclose(X[1, names.index("colour_r_std")], 0.0, atol=1e-4)
    single = F.region_features(img, labels == 7, 1.0)
    np.testing.assert_allclose(single, X[1], atol=1e-5)


def test_anisotropy_separates_rows_from_isotropic_texture():
    rows = _stripes(128, 128, 8, 0.7, 1)
    iso = _noise(128, 128, 2, base=(90, 130, 60), amp=40, blur=1.5)
    names = F.feature_names()
    fr = F.region_features(rows, np.ones((128, 128), bool), 1.0)
    fi = F.region_features(iso, np.ones((128, 128), bool), 1.0)
    for key in ("gabor_6m_anisotropy", "glcm_contrast_4m_spread"):
        k = names.index(key)
        assert fr[k] > 2 * fi[k], key


def test_rotation_invariance_and_matching():
    """Same crop texture at another row angle matches better than another crop."""
    a1 = _stripes(128, 128, 8, 0.2, 3)
    a2 = _stripes(128, 128, 8, 1.3, 4)
    b = _noise(128, 128, 5)
    c = _stripes(128, 128, 20, 0.5, 6, base=(150, 120, 90), amp=20)
    full = np.ones((128, 128), bool)
    X = np.stack([F.region_features(x, full, 1.0) for x in (a1, a2, b, c)])
    S = F.cosine_similarity(X[:1], X[1:])[0]
    assert S[0] > S[1] and S[0] > S[2]
    assert S[0] > 0.5


def test_scale_awareness():
    """A texture seen at 1 m and resampled to 2 m keeps its features close."""
    import cv2

    img = _stripes(256, 256, 12, 0.4, 7)
    other = _noise(256, 256, 8)
    small = cv2.resize(img, (128, 128), interpolation=cv2.INTER_AREA)
    f1 = F.region_features(img, np.ones((256, 256), bool), 1.0)
    f2 = F.region_features(small, np.ones((128, 128), bool), 2.0)
    fo = F.region_features(other, np.ones((256, 256), bool), 1.0)
    names = F.feature_names()
    k = names.index("gabor_12m_logenergy")
    # energy at a fixed metric wavelength is kept across resolutions
    assert abs(f1[k] - f2[k]) < 0.5
    S = F.cosine_similarity(np.stack([f1, fo]), f2[None])[:, 0]
    assert S[0] > S[1]


def test_ids_absent_get_zero_rows_and_label_zero_ignored():
    img = _noise(40, 40, 9)
    labels = np.zeros((40, 40), np.int32)
    labels[5:20, 5:20] = 2
    ids, X = F.batch_region_features(img, labels, 0.5, ids=np.array([1, 2]))
    assert ids.tolist() == [1, 2]
    assert np.all(X[0] == 0) and np.any(X[1] != 0)
    ids, X = F.batch_region_features(img, np.zeros((40, 40), np.int32), 0.5)
    assert ids.size == 0 and X.shape == (0, F.N_FEATURES)


def test_single_pixel_region_and_flat_image_are_finite():
    img = np.full((30, 30, 3), 77, np.uint8)
    labels = np.ones((30, 30), np.int32)
    labels[10, 10] = 2
    ids, X = F.batch_region_features(img, labels, 1.0)
    assert np.isfinite(X).all()


@pytest.mark.parametrize(
    "rgb, mask, ps",
    [
        (np.zeros((10, 10), np.uint8), np.ones((10, 10), bool), 1.0),
        (np.zeros((10, 10, 3), np.uint8), np.zeros((10, 10), bool), 1.0),
        (np.zeros((10, 10, 3), np.uint8), np.ones((10, 10), bool), -1.0),
        (np.zeros((10, 10, 3), np.uint8), np.ones((9, 10), bool), 1.0),
    ],
)
def test_bad_inputs(rgb, mask, ps):
    with pytest.raises(InputError):
        F.region_features(rgb, mask, ps)


def _maps_digest(maps) -> str:
    import hashlib

    h = hashlib.sha256()
    for a in (maps.colour, maps.grey_q, *maps.lbp, maps.gabor, maps.grad):
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


def test_texture_maps_bytes_do_not_depend_on_memory_layout_or_threads():
    """Issue 13: cv2.magnitude's roundings depended on the address of the array it writes (its
    SIMD body and scalar head split where the buffer is 32-byte aligned), so the same image gave
    other bytes whenever the allocator handed out another address: region_labels changed between
    processes. The texture maps and the proposer's merge statistics must be the same bytes
    whatever was allocated before and however many OpenCV threads run."""
    import cv2

    from farm_pipeline.segmentation import proposals as segment

    rgb = np.concatenate([_stripes(160, 160, 6, 0.4, 1), _noise(160, 160, 2)], axis=1)
    before = cv2.getNumThreads()
    digests, merge, keep = set(), set(), []
    try:
        for i, n in enumerate((1, 2, 8, 2, 1, 3, 4, 2)):
            cv2.setNumThreads(n)
            keep.append(np.empty(i * 3 + 1, np.float32))  # shift the allocator's next addresses
            digests.add(_maps_digest(F.texture_maps(rgb, 0.5)))
            merge.add(segment._merge_maps(rgb, 0.5).tobytes())
    finally:
        cv2.setNumThreads(before)
    assert len(digests) == 1 and len(merge) == 1


def test_magnitude_is_the_correctly_rounded_hypotenuse():
    rng = np.random.default_rng(3)
    a, b = rng.normal(0, 1, (2, 257, 131)).astype(np.float32)
    ref = np.sqrt(a.astype(np.float64) ** 2 + b.astype(np.float64) ** 2)
    m = F.magnitude(a, b)
    assert m.dtype == np.float32 and m.shape == a.shape
    # float32 squares and sum, then a correctly rounded sqrt: within 2 ulp of the exact value
    assert np.all(np.abs(m - ref) <= 2 * np.spacing(ref.astype(np.float32)))
