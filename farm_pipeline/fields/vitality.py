"""Vitality maps of crop fields (paper sec. 5.3).

The paper turns the colour of a field into grey values with the contrast-enhancing
colour-to-greyscale conversion of Grundland & Dodgson, *Decolorize: Fast, contrast
enhancing, color to grayscale conversion*, Pattern Recognition 40(11), 2007, and reads
the grey value as the crop's vitality; a plant's vitality is the mean of the map over its
coverage area, ``v = Vitality(x, y)``.

:func:`decolorize` implements the published algorithm with its three parameters:

* **effect** lambda (default 0.5): how much chromatic contrast is added to luminance;
* **scale** sigma (default ``sqrt(2 min(H, W))``): the radius of the neighbourhood in
  which colour contrasts are sampled;
* **noise** eta (default 0.001): the quantile treated as noise when normalising.

Steps (sec. 3 of Grundland & Dodgson): RGB -> YPQ (luminance Y, yellow-blue P and
red-green Q chroma); *Gaussian pairing*: every pixel is paired with a sample site
displaced by a Gaussian of standard deviation ``sigma sqrt(2/pi)`` per axis (reflected
at the borders); from the paired colour differences the *predominant chromatic axis* is
the sum of the chroma differences weighted by ``1 - (|dY| / Ys) / |dRGB|`` and signed by the
luminance difference; the chroma is projected on that axis and normalised by its
``1 - eta`` quantile; luminance and projection are combined with ``effect``; the
*dynamic range* is mapped to a target between the full range and the input luminance
range (``eta`` quantiles); finally the result is clamped to within
``effect * (Ymax / Cmax) * chroma`` of the input luminance (saturation constraint).

Vitality convention: :func:`vitality_map` normalises the tones to [0, 1] inside each
field (``eta`` quantiles) and reports ``1 - tone``: a dense, healthy green canopy is dark
in the visible bands, senescent, dry or yellowing crops are bright, so vitality increases
with canopy health.  Harvested land and bare soil get no vitality (NaN).
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from farm_pipeline.core.croptable import builtin_crop_table
from farm_pipeline.core.errors import InputError

__all__ = ["decolorize", "vitality_map", "plant_vitality"]

#: Subcategories without a vitality map (paper fig. 4).

_TO_YPQ = np.array(
    [
        [0.2989360212937753847527155, 0.5870430744511212909351327, 0.1140209042550033243121518],
        [0.5, 0.5, -1.0],
        [1.0, -1.0, 0.0],
    ]
)
_MAX_LUMINANCE = 1.0
_SCALE_LUMINANCE = 0.66856793424088827189
_MAX_SATURATION = 1.1180339887498948482


def _reflect(idx: np.ndarray, n: int) -> np.ndarray:
    """Reflect integer indices into [0, n) (mirror without repeating the edge)."""
    if n == 1:
        return np.zeros_like(idx)
    period = 2 * (n - 1)
    i = np.mod(idx, period)
    return np.where(i >= n, period - i, i)


def decolorize(rgb: np.ndarray, effect: float = 0.5, scale: float | None = None, noise: float = 0.001,
               mask: np.ndarray | None = None, rng: np.random.Generator | None = None) -> np.ndarray:
    """Grundland & Dodgson (2007) contrast-enhancing colour-to-greyscale conversion.

    Parameters
    ----------
    rgb : ndarray (H, W, 3)
        uint8 (0..255) or float (0..1) image.
    effect : float
        lambda in [0, 1]; 0 returns the luminance.
    scale : float, optional
        sigma in pixels; default ``sqrt(2 min(H, W))`` (the published default).
    noise : float
        eta in [0, 0.5).
    mask : ndarray of bool (H, W), optional
        Only pairs with both pixels in the mask contribute to the chromatic axis and only
        mask pixels to the quantiles (e.g. one field).
    rng : numpy Generator, optional
        Source of the Gaussian pairing (seeded default for determinism).

    Returns
    -------
    ndarray float32 (H, W)
        Grey tones in [0, 1].

    Raises
    ------
    InputError
        On a wrong shape or parameters out of range.
    """
    a = np.asarray(rgb)
    if a.ndim != 3 or a.shape[2] < 3:
        raise InputError("rgb", f"expected (H, W, 3), got shape {a.shape}")
    if not 0 <= effect <= 1:
        raise InputError("effect", f"must be in [0, 1], got {effect}")
    if not 0 <= noise < 0.5:
        raise InputError("noise", f"must be in [0, 0.5), got {noise}")
    H, W = a.shape[:2]
    pic = a[..., :3].astype(np.float64)
    if a.dtype == np.uint8 or pic.max() > 1.0 + 1e-9:
        pic = pic / 255.0
    m = np.ones((H, W), bool) if mask is None else np.asarray(mask, bool)
    if m.shape != (H, W):
        raise InputError("mask", f"shape {m.shape} does not match image {(H, W)}")
    if scale is None:
        scale = math.sqrt(2.0 * min(H, W))
    if scale <= 0:
        raise InputError("scale", f"must be > 0, got {scale}")
    rng = rng or np.random.default_rng(0)
    tol = 100 * np.finfo(float).eps
    alter = effect * (_MAX_LUMINANCE / _MAX_SATURATION)
    flat = pic.reshape(-1, 3)
    img = flat @ _TO_YPQ.T  # Y, P, Q
    orig_y = img[:, 0].copy()
    chroma = np.hypot(img[:, 1], img[:, 2])
    # Gaussian pairing
    rr, cc = np.divmod(np.arange(H * W), W)
    disp = (scale * math.sqrt(2.0 / math.pi)) * rng.standard_normal((H * W, 2))
    lr = _reflect(np.round(rr + disp[:, 0]).astype(np.int64), H)
    lc = _reflect(np.round(cc + disp[:, 1]).astype(np.int64), W)
    look = lr * W + lc
    delta = img - img[look]
    contrast_change = np.abs(delta[:, 0])
    contrast_dir = np.sign(delta[:, 0])
    cdiff = np.sqrt(((flat - flat[look]) ** 2).sum(1)) + np.finfo(float).eps
    # predominant chromatic axis
    weight = 1.0 - (contrast_change / _SCALE_LUMINANCE) / cdiff
    weight[cdiff < tol] = 0.0
    mf = m.reshape(-1)
    weight[~(mf & mf[look])] = 0.0
    ax = (delta[:, 1:3] * (weight * contrast_dir)[:, None]).sum(0)
    # projection onto the chromatic axis
    proj = img[:, 1] * ax[0] + img[:, 2] * ax[1]
    proj = proj / (np.quantile(np.abs(proj[mf]), 1 - noise) + tol)
    y = img[:, 0] + effect * proj
    lo, hi = np.quantile(y[mf], [noise, 1 - noise])
    y = (y - lo) / (hi - lo + tol)
    olo, ohi = np.quantile(orig_y[mf], [noise, 1 - noise])
    t_lo = effect * 0.0 + (1 - effect) * olo
    t_hi = effect * _MAX_LUMINANCE + (1 - effect) * ohi
    y = t_lo + y * (t_hi - t_lo + tol)
    y = np.minimum(np.maximum(y, orig_y - alter * chroma), orig_y + alter * chroma)
    y = np.clip(y, 0.0, _MAX_LUMINANCE)
    return y.reshape(H, W).astype(np.float32)


def vitality_map(rgb: np.ndarray, field_ids: np.ndarray, field_crop: dict | None = None,
                 effect: float = 0.5, scale: float | None = None, noise: float = 0.001,
                 seed: int = 0, crop_table: dict | None = None) -> np.ndarray:
    """Per-field vitality in [0, 1] (sec. 5.3); NaN outside fields and on harvested/bare land.

    Parameters
    ----------
    rgb : ndarray (H, W, 3)
    field_ids : ndarray int (H, W)
        0 = no field; each id is decolorized and normalised on its own.
    field_crop : dict, optional
        field id -> crop name; fields whose crop has ``vitality: false`` in ``crop_table``
        (default: the built-in registry) get NaN.
    effect, scale, noise : float
        Decolorize parameters (``scale`` default: ``sqrt(2 min(h, w))`` of each field's box).
    seed : int
        Seed of the Gaussian pairing (combined with the field id).
    """
    ids = np.asarray(field_ids)
    if ids.shape != np.asarray(rgb).shape[:2]:
        raise InputError("field_ids", f"shape {ids.shape} does not match image {np.asarray(rgb).shape[:2]}")
    out = np.full(ids.shape, np.nan, np.float32)
    field_crop = field_crop or {}
    table = builtin_crop_table() if crop_table is None else crop_table
    for fid in np.unique(ids):
        c = table.get(field_crop.get(int(fid)))
        if fid == 0 or (c is not None and not c.vitality):
            continue
        fm = ids == fid
        rr, cc = np.nonzero(fm)
        r0, r1, c0, c1 = rr.min(), rr.max() + 1, cc.min(), cc.max() + 1
        sub = fm[r0:r1, c0:c1]
        if sub.sum() < 4:
            continue
        tone = decolorize(np.asarray(rgb)[r0:r1, c0:c1], effect, scale, noise, mask=sub,
                          rng=np.random.default_rng([seed, int(fid)]))
        lo, hi = np.quantile(tone[sub], [noise, 1 - noise])
        v = 1.0 - np.clip((tone - lo) / max(hi - lo, 1e-6), 0, 1)
        out[r0:r1, c0:c1][sub] = v[sub]
    return out


def plant_vitality(vmap: np.ndarray, cols: np.ndarray, rows: np.ndarray, radius_px: float) -> np.ndarray:
    """``Vitality(x, y)``: mean of ``vmap`` over the disk of each plant's coverage area.

    Computed as a normalised box-free disk convolution (NaN pixels excluded), sampled at
    the plant positions ``(cols, rows)`` (pixel-index coordinates).
    """
    v = np.asarray(vmap, np.float32)
    ok = np.isfinite(v).astype(np.float32)
    r = max(0.5, float(radius_px))
    R = int(math.ceil(r))
    yy, xx = np.mgrid[-R : R + 1, -R : R + 1]
    k = (xx * xx + yy * yy <= r * r + 1e-9).astype(np.float32)
    num = cv2.filter2D(np.where(ok > 0, v, 0).astype(np.float32), -1, k, borderType=cv2.BORDER_CONSTANT)
    den = cv2.filter2D(ok, -1, k, borderType=cv2.BORDER_CONSTANT)
    H, W = v.shape
    c = np.clip(np.round(np.asarray(cols)).astype(np.int64), 0, W - 1)
    rr = np.clip(np.round(np.asarray(rows)).astype(np.int64), 0, H - 1)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(den[rr, c] > 0, num[rr, c] / den[rr, c], np.nan).astype(np.float32)
