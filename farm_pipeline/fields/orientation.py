"""Dense 2D orientation field of crop rows (paper sec. 5.2.1, after Chai et al. 2012).

The paper computes "a 2D orientation map O_n from patches that are extracted using the
farmland mask M_n" with the method of Chai et al., *Single-View Hair Modeling for Portrait
Manipulation* (ACM TOG 31(4), 2012), sec. 4.1: the image is convolved with a bank of
oriented filters, each pixel takes the orientation of maximum response, a confidence is
derived from how peaked the response is over the orientations, and the field is refined
iteratively.

This module implements that scheme for the striped texture of farmland:

* The filter bank is a quadrature pair (even + odd) of oriented Gabor filters at
  ``n_orient`` >= 32 orientations, on a small image pyramid so that stripe periods from
  ``min_period_m`` to ``max_period_m`` are found (the bank's wavelength in pixels is derived
  from ``pixel_size``).  The response is the phase-invariant energy.
* The image is mean-removed and contrast-normalised *inside the mask only* (normalised
  convolution), so that the field boundary itself (a step edge to a road or a tree line)
  does not dominate the responses; each energy is divided by the filter's energy inside
  the mask, so that the mask edge does not make isotropic texture look oriented.
* Per pixel the orientation of maximum response is estimated without bin quantisation from
  the doubled-angle moment of the squared responses, ``sum_k F_k^2 exp(2 i theta_k)``; its
  relative length (1 for a single sharp peak, 0 for a flat response) is the peakedness
  confidence of Chai et al.
* Refinement (``iterations - 1`` rounds): the confidence-weighted doubled-angle field is
  diffused inside the mask by normalised Gaussian convolution, the orientation is re-read
  from it and the confidence becomes the local coherence (a round of Chai et al.'s
  iterative refinement, which re-filters the previous confidence-weighted estimate).

Per field, :func:`dominant_row_direction` decides whether the image shows *one* coherent
row direction over the whole field (a uniformly planted field with straight passes): a
field-wide structure tensor of robustly weighted local tensors.  The field PLM then lays
straight rows along it (see :mod:`farm_pipeline.fields.layout`).

Angles follow the project convention: radians in image (col, row) space, measured from the
+col axis towards +row, mod pi.  The angle is the *row* (stripe) direction, i.e.
perpendicular to the Gabor wave vector.
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import NamedTuple

import cv2
import numpy as np
from scipy import ndimage

from farm_pipeline.core.errors import InputError

__all__ = ["orientation_field", "gabor_pair", "to_gray", "field_coherence", "angle_difference",
           "RowDirection", "dominant_row_direction"]


def to_gray(gray_or_rgb: np.ndarray) -> np.ndarray:
    """Float32 luminance of an ``(H, W)`` or ``(H, W, 3+)`` image (Rec. 601 weights)."""
    a = np.asarray(gray_or_rgb)
    if a.ndim == 2:
        return a.astype(np.float32, copy=False)
    if a.ndim == 3 and a.shape[2] >= 3:
        a = a[..., :3].astype(np.float32)
        return (0.299 * a[..., 0] + 0.587 * a[..., 1] + 0.114 * a[..., 2]).astype(np.float32)
    raise InputError("image", f"expected (H, W) or (H, W, 3) array, got shape {a.shape}")


def angle_difference(a, b):
    """Absolute difference of two orientations mod pi, in [0, pi/2]."""
    d = np.abs(np.mod(np.asarray(a) - np.asarray(b) + np.pi / 2, np.pi) - np.pi / 2)
    return d


@lru_cache(maxsize=512)
def gabor_pair(wavelength_px: float, theta: float, aspect: float = 0.5):
    """Zero-mean even/odd Gabor kernels (float32) whose *stripes* run along ``theta``.

    Parameters
    ----------
    wavelength_px : float
        Period of the stripes the pair is tuned to, in pixels.
    theta : float
        Stripe (row) direction, radians in image space; the wave vector is theta + pi/2.
    aspect : float
        sigma_across / sigma_along; < 1 elongates the kernel along the stripes, which
        sharpens its orientation selectivity.
    """
    sigma_x = 0.56 * wavelength_px  # across the stripes (one-octave bandwidth)
    sigma_y = sigma_x / aspect  # along the stripes
    half = int(math.ceil(2.5 * max(sigma_x, sigma_y)))
    ys, xs = np.mgrid[-half : half + 1, -half : half + 1].astype(np.float32)
    nx, ny = -math.sin(theta), math.cos(theta)  # unit wave vector (normal to the stripes)
    u = xs * nx + ys * ny  # across
    v = xs * math.cos(theta) + ys * math.sin(theta)  # along
    env = np.exp(-0.5 * (u**2 / sigma_x**2 + v**2 / sigma_y**2)).astype(np.float32)
    even = env * np.cos(2 * np.pi * u / wavelength_px)
    odd = env * np.sin(2 * np.pi * u / wavelength_px)
    even -= env * (even.sum() / env.sum())  # remove the DC response
    odd -= env * (odd.sum() / env.sum())
    norm = math.sqrt(float((even**2).sum() + (odd**2).sum()) / 2.0)
    even, odd = (even / norm).astype(np.float32), (odd / norm).astype(np.float32)
    even.setflags(write=False)
    odd.setflags(write=False)
    return even, odd


@lru_cache(maxsize=512)
def _kernel_energy(wavelength_px: float, theta: float) -> np.ndarray:
    """even^2 + odd^2 of :func:`gabor_pair` (sums to 2): the pair's energy on unit white noise."""
    e, o = gabor_pair(wavelength_px, theta)
    k = (e * e + o * o).astype(np.float32)
    k.setflags(write=False)
    return k


def _masked_blur(img: np.ndarray, m: np.ndarray, sigma: float) -> np.ndarray:
    """Normalised convolution: Gaussian mean of ``img`` over the pixels where ``m`` is 1."""
    num = cv2.GaussianBlur(img * m, (0, 0), sigma, borderType=cv2.BORDER_REFLECT)
    den = cv2.GaussianBlur(m, (0, 0), sigma, borderType=cv2.BORDER_REFLECT)
    return num / np.maximum(den, 1e-6)


def _normalise(gray: np.ndarray, m: np.ndarray, sigma: float, contrast_floor: float) -> np.ndarray:
    """Mean-removed, contrast-normalised image inside the mask, zero outside."""
    mean = _masked_blur(gray, m, sigma)
    hp = (gray - mean) * m
    var = _masked_blur(hp * hp, m, sigma)
    return (hp / (np.sqrt(var) + contrast_floor)).astype(np.float32)


def _groups(lab: np.ndarray, pad: int):
    """(id, slice_r, slice_c) of every label > 0 of a compact label image, padded."""
    H, W = lab.shape
    out = []
    for i, sl in enumerate(ndimage.find_objects(lab)):
        if sl is None:
            continue
        rs, cs = sl
        out.append((i + 1, slice(max(0, rs.start - pad), min(H, rs.stop + pad)),
                    slice(max(0, cs.start - pad), min(W, cs.stop + pad))))
    return out


def _normalise_groups(img: np.ndarray, lab: np.ndarray, sigma: float, floor: float) -> np.ndarray:
    """:func:`_normalise` done separately inside every label (no mixing across fields)."""
    out = np.zeros(img.shape, np.float32)
    pad = int(math.ceil(3 * sigma))
    for i, rs, cs in _groups(lab, pad):
        mi = (lab[rs, cs] == i)
        n = _normalise(img[rs, cs], mi.astype(np.float32), sigma, floor)
        out[rs, cs][mi] = n[mi]
    return out


def orientation_field(
    gray_or_rgb: np.ndarray,
    mask: np.ndarray,
    pixel_size: float,
    n_orient: int = 32,
    iterations: int = 3,
    *,
    labels: np.ndarray | None = None,
    min_period_m: float = 1.5,
    max_period_m: float = 16.0,
    smooth_periods: float = 1.0,
    contrast_floor: float = 2.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Row-direction field and its confidence inside ``mask`` (sec. 5.2.1, Chai et al. 2012).

    Parameters
    ----------
    gray_or_rgb : ndarray
        ``(H, W)`` grey or ``(H, W, 3)`` RGB image (any numeric dtype, 0..255 scale).
    mask : ndarray of bool
        ``(H, W)``; the field(s) to analyse.  Outside the mask angle and confidence are 0.
    pixel_size : float
        Metres per pixel; sets the filter wavelengths.
    n_orient : int
        Number of filter orientations over [0, pi); at least 32 (Chai et al.).
    iterations : int
        1 = filter bank only; each further iteration is one refinement round.
    labels : ndarray of int (H, W), optional
        Field ids (0 = none); with it the contrast normalisation and the refinement are
        done per field, so neighbouring fields do not mix, while the filter bank runs
        once over the whole image (much faster than one call per field).  ``mask`` is
        then intersected with ``labels > 0``.
    min_period_m, max_period_m : float
        Range of stripe periods (metres) the pyramid of filter banks covers.
    smooth_periods : float
        Diffusion radius of the refinement, in multiples of the finest wavelength.
    contrast_floor : float
        Grey levels added to the local standard deviation before contrast normalisation,
        so that flat areas (sensor noise only) do not get amplified into false stripes.

    Returns
    -------
    angle : ndarray float32 (H, W)
        Row direction, radians mod pi (image space, +col towards +row).
    confidence : ndarray float32 (H, W)
        In [0, 1]: peakedness of the filter response x local coherence.

    Raises
    ------
    InputError
        On mismatched shapes, a non-positive pixel size or n_orient < 32.
    """
    gray = to_gray(gray_or_rgb)
    m = np.asarray(mask).astype(bool)
    if m.shape != gray.shape:
        raise InputError("mask", f"shape {m.shape} does not match image shape {gray.shape}")
    if labels is not None:
        labels = np.asarray(labels)
        if labels.shape != gray.shape:
            raise InputError("labels", f"shape {labels.shape} does not match image shape {gray.shape}")
        m = m & (labels > 0)
    if not (pixel_size and pixel_size > 0):
        raise InputError("pixel_size", f"must be > 0, got {pixel_size!r}")
    if n_orient < 32:
        raise InputError("n_orient", f"the paper's filter bank needs >= 32 orientations, got {n_orient}")
    if iterations < 1:
        raise InputError("iterations", f"must be >= 1, got {iterations}")
    if max_period_m < min_period_m:
        raise InputError("max_period_m", "must be >= min_period_m")
    H, W = gray.shape
    angle = np.zeros((H, W), np.float32)
    conf = np.zeros((H, W), np.float32)
    if not m.any():
        return angle, conf

    lam0 = max(3.0, min_period_m / pixel_size)
    n_levels = 1
    while lam0 * 2**n_levels * pixel_size <= max_period_m * 1.001 and n_levels < 6:
        n_levels += 1
    # Work on the bounding box of the mask plus a small margin (the normalised image is
    # zero outside the mask, so filter responses need no wider context).
    margin = int(math.ceil(2 * lam0))
    rr, cc = np.nonzero(m)
    r0, r1 = max(0, rr.min() - margin), min(H, rr.max() + 1 + margin)
    c0, c1 = max(0, cc.min() - margin), min(W, cc.max() + 1 + margin)
    g = gray[r0:r1, c0:c1]
    msub = m[r0:r1, c0:c1]
    if labels is not None:
        _, inv = np.unique(np.where(msub, labels[r0:r1, c0:c1], 0), return_inverse=True)
        lab0 = inv.reshape(msub.shape).astype(np.int32)  # compact ids, 0 stays 0
    else:
        lab0 = msub.astype(np.int32)
    mf = msub.astype(np.float32)

    vx, vy, tot = _filter_bank(g, lab0, mf, lam0, n_levels, n_orient, contrast_floor)
    # Peakedness of the response over orientations (1 = one sharp peak, 0 = flat).
    peak = np.sqrt(vx * vx + vy * vy) / np.maximum(tot, 1e-12)
    ang = 0.5 * np.arctan2(vy, vx)
    c = np.clip(peak, 0.0, 1.0) * mf
    ang, c = _smooth_orientation(ang, c, lab0, max(1.0, smooth_periods * lam0), iterations)
    # gabor_pair(theta) is tuned to stripes running along theta: `ang` is the row direction.
    row_dir = np.mod(ang, np.pi).astype(np.float32)
    row_dir[row_dir >= np.float32(np.pi)] = 0.0  # float32 rounding of mod can give pi
    angle[r0:r1, c0:c1] = np.where(msub, row_dir, 0)
    conf[r0:r1, c0:c1] = np.where(msub, c, 0)
    return angle, conf


def _filter_bank(g, lab0, mf, lam0: float, n_levels: int, n_orient: int, contrast_floor: float):
    """Sum over pyramid levels of the doubled-angle vector of the squared Gabor energies
    ``(sum F_k^2 cos 2θ_k, sum F_k^2 sin 2θ_k)`` and of ``sum F_k^2`` (Chai et al. 2012).

    Each level halves the image through a masked pyramid (pixels outside the fields must
    not bleed into field edges) and keeps the filter wavelength, so the bank covers periods
    ``lam0 * 2**level``; coarser levels are resized back to the base grid."""
    h, w = g.shape
    thetas = np.arange(n_orient, dtype=np.float64) * np.pi / n_orient
    cos2, sin2 = np.cos(2 * thetas), np.sin(2 * thetas)
    vx = np.zeros((h, w), np.float32)
    vy = np.zeros((h, w), np.float32)
    tot = np.zeros((h, w), np.float32)
    img = g
    wgt = mf
    for lev in range(n_levels):
        if lev > 0:
            num = cv2.pyrDown(img * wgt)
            wgt = cv2.pyrDown(wgt)
            img = num / np.maximum(wgt, 1e-3)
        lab_l = lab0 if lev == 0 else cv2.resize(lab0, (img.shape[1], img.shape[0]), interpolation=cv2.INTER_NEAREST)
        lx, ly, lt = _level_energies(img, lab_l, lam0, thetas, cos2, sin2, contrast_floor)
        if lev > 0:
            lx = cv2.resize(lx, (w, h), interpolation=cv2.INTER_LINEAR)
            ly = cv2.resize(ly, (w, h), interpolation=cv2.INTER_LINEAR)
            lt = cv2.resize(lt, (w, h), interpolation=cv2.INTER_LINEAR)
        vx += lx
        vy += ly
        tot += lt
    return vx, vy, tot


def _level_energies(img, lab_l, lam: float, thetas, cos2, sin2, contrast_floor: float):
    """One pyramid level of the filter bank: quadrature Gabor energies at every orientation,
    each divided by the kernel energy inside the mask (normalised convolution: a field edge,
    texture on one side and nothing on the other, must not look oriented)."""
    norm = _normalise_groups(img, lab_l, 1.5 * lam, contrast_floor)
    mk = (lab_l > 0).astype(np.float32)
    # the kernel energy inside the mask is smooth: compute it at half resolution
    half = min(mk.shape) >= 64
    mk_h = cv2.resize(mk, ((mk.shape[1] + 1) // 2, (mk.shape[0] + 1) // 2), interpolation=cv2.INTER_AREA) \
        if half else mk
    lx = np.zeros(img.shape, np.float32)
    ly = np.zeros(img.shape, np.float32)
    lt = np.zeros(img.shape, np.float32)
    for k, th in enumerate(thetas):
        ke, ko = gabor_pair(lam, float(th))
        re = cv2.filter2D(norm, cv2.CV_32F, ke, borderType=cv2.BORDER_CONSTANT)
        ro = cv2.filter2D(norm, cv2.CV_32F, ko, borderType=cv2.BORDER_CONSTANT)
        e2 = re * re + ro * ro  # squared quadrature energy F_k^2
        if half:
            inside = cv2.filter2D(mk_h, cv2.CV_32F, _kernel_energy(lam / 2, float(th)),
                                  borderType=cv2.BORDER_CONSTANT)
            inside = cv2.resize(inside, (mk.shape[1], mk.shape[0]), interpolation=cv2.INTER_LINEAR)
        else:
            inside = cv2.filter2D(mk, cv2.CV_32F, _kernel_energy(lam, float(th)), borderType=cv2.BORDER_CONSTANT)
        e2 = e2 * (2.0 / np.maximum(inside, 0.5))
        lx += e2 * np.float32(cos2[k])
        ly += e2 * np.float32(sin2[k])
        lt += e2
    return lx, ly, lt


def _smooth_orientation(ang, c, lab0, sig: float, iterations: int):
    """``iterations - 1`` rounds of confidence-weighted smoothing of the doubled angle inside
    each field (never across fields); the confidence becomes the smoothed resultant times the
    square root of the local coherence."""
    groups = _groups(lab0, int(math.ceil(3 * sig)))
    for _ in range(iterations - 1):
        new_a = np.zeros_like(ang)
        new_c = np.zeros_like(c)
        for i, rs, cs in groups:
            mi = (lab0[rs, cs] == i).astype(np.float32)
            cg, ag = c[rs, cs], ang[rs, cs]
            wx = _masked_blur(cg * np.cos(2 * ag), mi, sig)
            wy = _masked_blur(cg * np.sin(2 * ag), mi, sig)
            cm = _masked_blur(cg, mi, sig)
            res = np.sqrt(wx * wx + wy * wy)
            coh = res / np.maximum(cm, 1e-6)  # local coherence in [0, 1]
            sel = mi > 0
            new_a[rs, cs][sel] = (0.5 * np.arctan2(wy, wx))[sel]
            new_c[rs, cs][sel] = np.clip(res * np.sqrt(np.clip(coh, 0, 1)), 0, 1)[sel]
        ang, c = new_a, new_c
    return ang, c


def field_coherence(angle: np.ndarray, confidence: np.ndarray, mask: np.ndarray) -> tuple[float, float]:
    """Confidence-weighted mean direction and its coherence over one mask.

    Returns ``(mean_angle mod pi, coherence in [0, 1])``; coherence near 0 means the field
    has no dominant row direction (uniform texture).
    """
    m = np.asarray(mask, bool)
    if not m.any():
        return 0.0, 0.0
    c = confidence[m].astype(np.float64)
    a = angle[m].astype(np.float64)
    sx, sy = (c * np.cos(2 * a)).sum(), (c * np.sin(2 * a)).sum()
    n = max(float(m.sum()), 1.0)
    return float(np.mod(0.5 * math.atan2(sy, sx), np.pi)), float(math.hypot(sx, sy) / n)


class RowDirection(NamedTuple):
    """Dominant row direction of one field (:func:`dominant_row_direction`).

    Attributes
    ----------
    angle : float
        Row direction, radians mod pi (image space), NaN when the field has no texture.
    coherence : float
        Field-wide coherence in [0, 1]: length of the weighted mean doubled-angle vector of the
        local directions (1 = every pixel along ``angle``, 0 = isotropic).
    support : float
        Share of the field's inner pixels whose local texture is oriented (local coherence
        >= ``min_local_coherence``, gradient energy >= ``min_energy``) *and* within
        ``tolerance_deg`` of ``angle``: a single stray edge in flat soil gives a coherent
        tensor but little support.
    sigma_px : float
        Gradient scale (pixels) that gave the most coherent result.
    pixels : int
        Inner pixels measured.
    coherent : bool
        Whether the field shows one dominant row direction (see :func:`dominant_row_direction`).
    """

    angle: float
    coherence: float
    support: float
    sigma_px: float
    pixels: int
    coherent: bool = False


def _local_tensor(g: np.ndarray, sigma: float, window: float):
    """Local structure tensor (J_xx, J_yy, J_xy) of ``g``: Scharr gradients (more isotropic than
    Sobel at stripe periods of a few pixels) of the image smoothed at ``sigma``, integrated
    with a Gaussian of ``window`` pixels."""
    gs = cv2.GaussianBlur(g, (0, 0), sigma) if sigma > 0 else g
    gx = cv2.Scharr(gs, cv2.CV_32F, 1, 0) / 32.0
    gy = cv2.Scharr(gs, cv2.CV_32F, 0, 1) / 32.0
    jxx = cv2.GaussianBlur(gx * gx, (0, 0), window)
    jyy = cv2.GaussianBlur(gy * gy, (0, 0), window)
    jxy = cv2.GaussianBlur(gx * gy, (0, 0), window)
    return jxx, jyy, jxy


def _direction_mode(theta: np.ndarray, w: np.ndarray, bins: int = 180, smooth_bins: float = 2.0,
                    refine_deg: float = 6.0) -> float:
    """Mode (radians mod pi) of axial angles ``theta`` weighted by ``w``, refined by the weighted
    doubled-angle mean within ``refine_deg`` of the histogram peak."""
    h = np.bincount(np.minimum((theta / math.pi * bins).astype(np.int64), bins - 1), weights=w, minlength=bins)
    h = ndimage.gaussian_filter1d(h, smooth_bins, mode="wrap")
    a0 = (int(np.argmax(h)) + 0.5) * math.pi / bins
    near = angle_difference(theta, a0) <= math.radians(refine_deg)
    if not near.any():
        return float(a0)
    d = np.mod(theta[near] - a0 + math.pi / 2, math.pi) - math.pi / 2  # signed, around a0
    wn = w[near]
    x, y = (wn * np.cos(2 * d)).sum(), (wn * np.sin(2 * d)).sum()
    return float(np.mod(a0 + 0.5 * math.atan2(y, x), math.pi))


def dominant_row_direction(gray_or_rgb: np.ndarray, mask: np.ndarray, pixel_size: float, *,
                           sigma_px: tuple[float, ...] = (1.0, 2.0), window_m: float = 3.0,
                           edge_margin_m: float = 3.0, min_local_coherence: float = 0.3,
                           min_energy: float = 1.0, tolerance_deg: float = 20.0,
                           energy_clip_quantile: float = 0.9, min_coherence: float = 0.3,
                           min_support: float = 0.35) -> RowDirection:
    """One row direction of a whole field, with a robust measure of how coherent it is.

    The paper's orientation map O_n (sec. 5.2.1, after Chai et al. 2012) is a *local* field;
    a uniformly planted field has one direction of travel of the planter, which a local
    field read through noise turns into wavy rows.  This is the field-wide estimate:

    * the field is eroded by ``edge_margin_m`` so that its outline (a step edge to a road or
      a tree line) does not count as rows;
    * at every inner pixel the local structure tensor ``J_p = G_w * (grad I grad I^T)``
      (gradients at scale sigma, window ``window_m``) gives a local direction theta_p
      (perpendicular to the dominant gradient), a local coherence
      ``c_p = sqrt((J_xx - J_yy)^2 + 4 J_xy^2) / (J_xx + J_yy)`` and an energy
      ``e_p = J_xx + J_yy``;
    * robust weighting: ``w_p = c_p * min(e_p, e_q)`` with ``e_q`` the ``energy_clip_quantile``
      of the energies, so a few strong edges (a track, a ditch) cannot outweigh the rows;
    * the field's coherence is the length of ``sum_p w_p exp(2 i theta_p)`` over
      ``sum_p w_p``; its direction is the *mode* of the weighted distribution of theta_p
      (peak of a 1-degree histogram smoothed over 2 degrees), refined by the weighted
      doubled-angle mean of the pixels within 6 degrees of the peak: pixels of other
      structures (tracks, wheel marks, soil patches) are left out instead of biasing a mean;
    * support: the share of inner pixels that are oriented (``c_p >= min_local_coherence``,
      ``e_p >= min_energy``) and within ``tolerance_deg`` of the field direction.

    The field is *coherent* (one dominant row direction) when coherence >= ``min_coherence``
    and support >= ``min_support`` (defaults tuned on the three scenes of
    ``agoro_naip_fields`` against the visible rows of
    :func:`farm_pipeline.evaluation.metrics.row_direction_agreement`, never on a reported
    scene).  The gradient scales ``sigma_px`` (pixels: rows are a few pixels apart at any
    resolution the product takes, 0.3-1 m) are tried from fine to coarse and the first
    coherent one is returned (a coarser scale is never preferred when a finer one already
    shows the rows, as smoothing alone raises coherence); when none is coherent, the finest.

    Returns
    -------
    RowDirection
        NaN angle and zero coherence when the inner field is empty or flat.
    """
    m = np.asarray(mask, bool)
    g = to_gray(gray_or_rgb)
    if m.shape != g.shape:
        raise InputError("mask", f"shape {m.shape} does not match image shape {g.shape}")
    if not (pixel_size and pixel_size > 0):
        raise InputError("pixel_size", f"must be > 0, got {pixel_size!r}")
    margin = max(2, int(math.ceil(edge_margin_m / pixel_size)))
    k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * margin + 1, 2 * margin + 1))
    inner = cv2.erode(m.astype(np.uint8), k, borderType=cv2.BORDER_CONSTANT, borderValue=0).astype(bool)
    n = int(inner.sum())
    best = RowDirection(math.nan, 0.0, 0.0, 0.0, n)
    if n < 16:
        return best
    window = max(1.0, window_m / pixel_size)
    for sigma in sigma_px:
        jxx, jyy, jxy = (j[inner].astype(np.float64) for j in _local_tensor(g, sigma, window))
        tr = jxx + jyy
        if tr.max(initial=0.0) <= 1e-9:
            continue
        coh = np.sqrt((jxx - jyy) ** 2 + 4 * jxy * jxy) / np.maximum(tr, 1e-9)
        # local row direction: perpendicular to the dominant gradient (doubled angle + pi)
        c2, s2 = -(jxx - jyy) / np.maximum(coh * tr, 1e-12), -2 * jxy / np.maximum(coh * tr, 1e-12)
        w = coh * np.minimum(tr, np.quantile(tr, energy_clip_quantile))
        sx, sy, sw = float((w * c2).sum()), float((w * s2).sum()), float(w.sum())
        if sw <= 1e-12:
            continue
        R = float(min(1.0, math.hypot(sx, sy) / sw))
        theta = np.mod(0.5 * np.arctan2(s2, c2), np.pi)
        ang = _direction_mode(theta, w)
        ok = (coh >= min_local_coherence) & (tr >= min_energy) & \
             (angle_difference(theta, ang) <= math.radians(tolerance_deg))
        sup = float(ok.mean())
        cand = RowDirection(ang, R, sup, sigma, n, bool(R >= min_coherence and sup >= min_support))
        if cand.coherent:
            return cand
        if not np.isfinite(best.angle):
            best = cand
    return best
