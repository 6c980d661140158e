"""Texture features of image regions: the ONE feature module of the pipeline.

Paper section 4, eq. (1) ``Y = c(f(I ⊙ M))``: this module is the default, weight-free
feature extractor ``f`` (the paper's ``f`` is a ResNet34, see :mod:`farm_pipeline.segmentation.classifier`).
Section 5.1 (subcategory division by texture matching against crop templates) uses the
same features, compared by cosine similarity (:func:`cosine_similarity`).

Every feature is a statistic of a *per-pixel map computed once per image* and aggregated
per region label with ``np.bincount``, so a tile with thousands of regions costs about as
much as a tile with one. All spatial scales are given in metres and converted to pixels
with ``pixel_size``, so the same surface seen at 0.5 m and at 1 m gives similar features.

Feature groups (``feature_names()`` lists all ``N_FEATURES`` names in order):

``colour`` (20)
    mean and standard deviation of R, G, B (sRGB / 255), CIE L*a*b* (cv2, scaled to about
    [0, 1] / [-1, 1]), HSV saturation and value, excess-green ``2g - r - b`` of the
    chromaticity coordinates; saturation-weighted circular mean of hue (cos, sin).
``glcm`` (16)
    grey-level co-occurrence matrices (Haralick et al. 1973) of 16 grey levels at 1 m and
    4 m, over 4 directions, built per region with ``np.bincount`` and summarised with
    :func:`skimage.feature.graycoprops`: log contrast, homogeneity, energy, correlation,
    each as mean over directions and as directional spread (max - min), which is large for
    row-structured fields.
``lbp`` (20)
    rotation-invariant uniform local binary patterns (Ojala et al. 2002), P = 8, at radii
    1 m and 3 m (:func:`skimage.feature.local_binary_pattern`), 10-bin normalised
    histograms.
``filter`` (8)
    oriented filter energies: magnitude of complex Gabor responses at wavelengths 3, 6 and
    12 m and 6 orientations; per scale the log mean energy and the orientation anisotropy
    ``(max - min) / sum`` over orientations (rotation invariant); plus log mean and log
    standard deviation of the gradient magnitude.

The feature vector is rotation invariant (no absolute direction enters it) and
independent of region size and shape, so a square crop template and an irregular field
of the same crop give similar vectors.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from skimage.feature import graycoprops, local_binary_pattern

from farm_pipeline.core.errors import InputError
from farm_pipeline.core.geo import check_pixel_size, check_rgb

__all__ = [
    "FEATURE_VERSION",
    "N_FEATURES",
    "feature_names",
    "feature_groups",
    "TextureMaps",
    "texture_maps",
    "region_features",
    "batch_region_features",
    "cosine_similarity",
]

#: Bumped whenever the definition of any feature changes (tie Dagster code_version to it).
FEATURE_VERSION = "1"  # what the features mean (the classifier checks it); bit-level fixes bump the asset version

_GLCM_LEVELS = 16
_GLCM_DIST_M = (1.0, 4.0)
_GLCM_ANGLES = ((0, 1), (1, 1), (1, 0), (1, -1))  # (drow, dcol) unit steps: 0, 45, 90, 135 deg
_GLCM_PROPS = ("contrast", "homogeneity", "energy", "correlation")
_LBP_P = 8
_PRESMOOTH_M = 0.6
_LBP_R_M = (1.0, 3.0)
_GABOR_WAVELENGTH_M = (3.0, 6.0, 12.0)
_GABOR_N_ORIENT = 6
_COLOUR_CHANNELS = ("r", "g", "b", "lab_l", "lab_a", "lab_b", "hsv_s", "hsv_v", "exg")


def feature_names() -> list[str]:
    """Names of the feature vector's entries, in order (length ``N_FEATURES``)."""
    names: list[str] = []
    for c in _COLOUR_CHANNELS:
        names += [f"colour_{c}_mean", f"colour_{c}_std"]
    names += ["colour_hue_cos", "colour_hue_sin"]
    for d in _GLCM_DIST_M:
        for p in _GLCM_PROPS:
            names += [f"glcm_{p}_{d:g}m_mean", f"glcm_{p}_{d:g}m_spread"]
    for r in _LBP_R_M:
        names += [f"lbp_{r:g}m_bin{k}" for k in range(_LBP_P + 2)]
    for w in _GABOR_WAVELENGTH_M:
        names += [f"gabor_{w:g}m_logenergy", f"gabor_{w:g}m_anisotropy"]
    names += ["grad_logmean", "grad_logstd"]
    return names


def feature_groups() -> dict[str, np.ndarray]:
    """Indices of each feature group (``colour``, ``glcm``, ``lbp``, ``filter``)."""
    names = feature_names()
    groups: dict[str, list[int]] = {"colour": [], "glcm": [], "lbp": [], "filter": []}
    for i, n in enumerate(names):
        key = n.split("_", 1)[0]
        key = {"gabor": "filter", "grad": "filter"}.get(key, key)
        groups[key].append(i)
    return {k: np.asarray(v, dtype=np.int64) for k, v in groups.items()}


N_FEATURES = len(feature_names())


def _px(metres: float, pixel_size: float, minimum: float = 1.0) -> float:
    return max(minimum, metres / pixel_size)


def _check_rgb(rgb, pixel_size) -> np.ndarray:
    rgb = check_rgb(rgb, coerce=True, min_size=2)
    check_pixel_size(pixel_size)
    return rgb


@dataclass(frozen=True)
class TextureMaps:
    """Per-pixel maps of one image from which region features are aggregated.

    Attributes
    ----------
    colour : ndarray (C, H, W) float32
        Colour channels (see ``_COLOUR_CHANNELS``) plus hue cos / sin weighted by saturation.
    grey_q : ndarray (H, W) uint8
        Grey image quantised to 16 levels (for the GLCM).
    lbp : list of ndarray (H, W) uint8
        Uniform LBP codes, one map per radius.
    gabor : ndarray (S, O, H, W) float32
        Gabor magnitude per scale and orientation.
    grad : ndarray (H, W) float32
        Gradient magnitude of the grey image (0..1 scale per pixel).
    pixel_size : float
    """

    colour: np.ndarray
    grey_q: np.ndarray
    lbp: list
    gabor: np.ndarray
    grad: np.ndarray
    pixel_size: float

    @property
    def shape(self) -> tuple[int, int]:
        return self.grey_q.shape


def _gabor_kernel(wavelength_px: float, theta: float) -> np.ndarray:
    """Complex Gabor kernel (real, imag) with bandwidth ~1 octave (sigma = 0.56 lambda)."""
    sigma = 0.56 * wavelength_px
    half = int(np.ceil(2.5 * sigma))
    y, x = np.mgrid[-half : half + 1, -half : half + 1].astype(np.float32)
    xr = x * np.cos(theta) + y * np.sin(theta)
    env = np.exp(-(x * x + y * y) / (2.0 * sigma * sigma))
    re = env * np.cos(2.0 * np.pi * xr / wavelength_px)
    im = env * np.sin(2.0 * np.pi * xr / wavelength_px)
    re -= re.mean()  # zero DC: flat areas give zero energy
    norm = np.abs(re).sum() + 1e-9
    return (re / norm).astype(np.float32), (im / (np.abs(im).sum() + 1e-9)).astype(np.float32)


def magnitude(re: np.ndarray, im: np.ndarray) -> np.ndarray:
    """``sqrt(re² + im²)`` element-wise, bit-exact whatever the thread count or CPU.

    ``cv2.magnitude`` is not: its SIMD body and its scalar head round differently, and where
    one ends and the other begins depends on the address of the output buffer modulo 32 bytes
    (measured: the same inputs written at 8 successive float offsets gave 4 different results).
    The address depends on what the allocator handed out before, so the same tile gave other
    bytes in another process or with another thread count (issue 13). numpy's multiply, add
    and sqrt are correctly rounded IEEE operations element by element, with no contraction into
    FMA, so these bytes depend on the inputs only.
    """
    re = np.asarray(re, np.float32)
    im = np.asarray(im, np.float32)
    return np.sqrt(re * re + im * im)


def texture_maps(rgb: np.ndarray, pixel_size: float) -> TextureMaps:
    """Compute the per-pixel maps once per image (see module docstring).

    Parameters
    ----------
    rgb : ndarray (H, W, 3) uint8
    pixel_size : float
        Ground size of a pixel in metres.

    Returns
    -------
    TextureMaps

    Raises
    ------
    InputError
        If ``rgb`` is not an (H, W, 3) image or ``pixel_size`` is not positive.
    """
    rgb = _check_rgb(rgb, pixel_size)
    ps = float(pixel_size)
    h, w = rgb.shape[:2]
    f = rgb.astype(np.float32) / 255.0
    lab = cv2.cvtColor(rgb, cv2.COLOR_RGB2LAB).astype(np.float32)
    hsv = cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV).astype(np.float32)
    s = hsv[:, :, 1] / 255.0
    hue = hsv[:, :, 0] * (np.pi / 90.0)  # cv2 hue 0..179 -> radians 0..2pi
    tot = f.sum(axis=2) + 1e-6
    chrom = f / tot[:, :, None]
    exg = 2.0 * chrom[:, :, 1] - chrom[:, :, 0] - chrom[:, :, 2]
    colour = np.stack(
        [
            f[:, :, 0],
            f[:, :, 1],
            f[:, :, 2],
            lab[:, :, 0] / 255.0,
            (lab[:, :, 1] - 128.0) / 128.0,
            (lab[:, :, 2] - 128.0) / 128.0,
            s,
            hsv[:, :, 2] / 255.0,
            exg,
            s * np.cos(hue),
            s * np.sin(hue),
        ]
    ).astype(np.float32)

    grey8 = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY)
    # metric pre-smoothing (0.6 m Gaussian, minus the ~0.5 px blur every pixel has), so
    # fine-scale texture statistics agree between resolutions
    sig = float(np.sqrt(max(0.0, (_PRESMOOTH_M / ps) ** 2 - 0.25)))
    if sig > 0.3:
        grey8 = cv2.GaussianBlur(grey8, (0, 0), sig)
    grey_q = (grey8 // (256 // _GLCM_LEVELS)).astype(np.uint8)
    grey = grey8.astype(np.float32) / 255.0

    lbps = []
    for r_m in _LBP_R_M:
        code = local_binary_pattern(grey8, _LBP_P, _px(r_m, ps), method="uniform")
        lbps.append(code.astype(np.uint8))

    # oriented filter energies; coarse scales run on a downsampled image (same wavelength
    # in metres, fewer pixels) and the energy is resized back.
    gabor = np.empty((len(_GABOR_WAVELENGTH_M), _GABOR_N_ORIENT, h, w), dtype=np.float32)
    for si, wl_m in enumerate(_GABOR_WAVELENGTH_M):
        wl_px = _px(wl_m, ps, minimum=2.5)
        factor = max(1, int(wl_px // 4))
        if factor > 1 and min(h, w) // factor >= 8:
            small = cv2.resize(grey, (max(1, w // factor), max(1, h // factor)), interpolation=cv2.INTER_AREA)
            wl_s = wl_px / (w / small.shape[1])
        else:
            small, wl_s = grey, wl_px
        for oi in range(_GABOR_N_ORIENT):
            theta = np.pi * oi / _GABOR_N_ORIENT
            kr, ki = _gabor_kernel(wl_s, theta)
            re = cv2.filter2D(small, cv2.CV_32F, kr, borderType=cv2.BORDER_REFLECT)
            im = cv2.filter2D(small, cv2.CV_32F, ki, borderType=cv2.BORDER_REFLECT)
            mag = magnitude(re, im)
            if small.shape != grey.shape:
                mag = cv2.resize(mag, (w, h), interpolation=cv2.INTER_LINEAR)
            gabor[si, oi] = mag

    gx = cv2.Sobel(grey, cv2.CV_32F, 1, 0, ksize=3) / 8.0
    gy = cv2.Sobel(grey, cv2.CV_32F, 0, 1, ksize=3) / 8.0
    grad = magnitude(gx, gy) / ps  # per metre
    return TextureMaps(colour=colour, grey_q=grey_q, lbp=lbps, gabor=gabor, grad=grad, pixel_size=ps)


def _compact_labels(labels: np.ndarray, ids: np.ndarray | None):
    """Map labels to 0..N (0 = ignored) and return (inv (H,W) int64, ids (N,))."""
    lab = np.asarray(labels)
    if not np.issubdtype(lab.dtype, np.integer):
        if lab.dtype == bool:
            lab = lab.astype(np.int64)
        else:
            raise InputError("labels", f"labels must be an integer image, got dtype {lab.dtype}")
    lab = lab.astype(np.int64, copy=False)
    if ids is None:
        ids = np.unique(lab)
        ids = ids[ids > 0]
    else:
        ids = np.asarray(ids, dtype=np.int64)
    inv = np.zeros(lab.shape, dtype=np.int64)
    if ids.size:
        pos = np.searchsorted(ids, lab)
        pos = np.clip(pos, 0, ids.size - 1)
        hit = (ids[pos] == lab) & (lab > 0)
        inv[hit] = pos[hit] + 1
    return inv, ids


def _weighted_stats(inv_flat, counts, values_flat, n):
    s1 = np.bincount(inv_flat, weights=values_flat, minlength=n + 1)[1:]
    s2 = np.bincount(inv_flat, weights=values_flat.astype(np.float64) ** 2, minlength=n + 1)[1:]
    mean = s1 / counts
    var = np.maximum(s2 / counts - mean * mean, 0.0)
    return mean, np.sqrt(var)


def batch_region_features(
    rgb: np.ndarray,
    labels: np.ndarray,
    pixel_size: float,
    ids: np.ndarray | None = None,
    maps: TextureMaps | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Texture features of every labelled region of an image.

    Parameters
    ----------
    rgb : ndarray (H, W, 3) uint8
    labels : ndarray (H, W) int
        Region label image; 0 is ignored. Labels need not be consecutive.
    pixel_size : float
        Metres per pixel (sets the GLCM distances, LBP radii and Gabor wavelengths).
    ids : ndarray of int, optional
        Sorted region ids to compute (default: every id > 0 present). Ids absent from
        ``labels`` get an all-zero row.
    maps : TextureMaps, optional
        Precomputed :func:`texture_maps` of ``rgb`` (reuse across label images).

    Returns
    -------
    ids : ndarray (N,) int64
    F : ndarray (N, N_FEATURES) float32

    Raises
    ------
    InputError
        If shapes disagree, labels are not integers or the image is unusable.
    """
    if maps is None:
        maps = texture_maps(rgb, pixel_size)
    labels = np.asarray(labels)
    if labels.shape != maps.shape:
        raise InputError("labels", f"label image shape {labels.shape} does not match image {maps.shape}")
    inv, ids = _compact_labels(labels, ids)
    n = int(ids.size)
    F = np.zeros((n, N_FEATURES), dtype=np.float32)
    if n == 0:
        return ids, F
    flat = inv.ravel()
    counts_all = np.bincount(flat, minlength=n + 1)[1:].astype(np.float64)
    present = counts_all > 0
    counts = np.maximum(counts_all, 1.0)
    cols: list[np.ndarray] = []

    # colour
    nc = len(_COLOUR_CHANNELS)
    for ci in range(nc):
        m, s = _weighted_stats(flat, counts, maps.colour[ci].ravel(), n)
        cols += [m, s]
    for ci in (nc, nc + 1):
        cols.append(np.bincount(flat, weights=maps.colour[ci].ravel(), minlength=n + 1)[1:] / counts)

    # GLCM per region (pairs whose both pixels lie in the same region)
    L = _GLCM_LEVELS
    q = maps.grey_q.astype(np.int64)
    H, W = q.shape
    for d_m in _GLCM_DIST_M:
        d = int(round(_px(d_m, maps.pixel_size)))
        per_angle = {p: [] for p in _GLCM_PROPS}
        for dr, dc in _GLCM_ANGLES:
            r0, r1 = max(0, -dr * d), H - max(0, dr * d)
            c0, c1 = max(0, -dc * d), W - max(0, dc * d)
            if r1 <= r0 or c1 <= c0:
                P = np.zeros((n, L, L))
            else:
                a_lab = inv[r0:r1, c0:c1]
                b_lab = inv[r0 + dr * d : r1 + dr * d, c0 + dc * d : c1 + dc * d]
                same = (a_lab == b_lab) & (a_lab > 0)
                li = a_lab[same] - 1
                qa = q[r0:r1, c0:c1][same]
                qb = q[r0 + dr * d : r1 + dr * d, c0 + dc * d : c1 + dc * d][same]
                P = np.bincount(li * (L * L) + qa * L + qb, minlength=n * L * L).reshape(n, L, L).astype(np.float64)
                P = P + P.transpose(0, 2, 1)  # symmetric GLCM
            P4 = P.transpose(1, 2, 0)[:, :, None, :]
            empty = P.sum(axis=(1, 2)) == 0
            for p in _GLCM_PROPS:
                with np.errstate(invalid="ignore", divide="ignore"):
                    v = graycoprops(P4, p)[0]
                v = np.nan_to_num(v, nan=0.0)
                if p == "contrast":
                    v = np.log1p(v)
                elif p == "correlation":
                    v = np.where(empty, 0.0, v)
                else:
                    v = np.where(empty, 1.0, v)
                per_angle[p].append(v)
        for p in _GLCM_PROPS:
            arr = np.stack(per_angle[p])  # (4, n)
            cols += [arr.mean(axis=0), arr.max(axis=0) - arr.min(axis=0)]

    # LBP histograms
    nb = _LBP_P + 2
    for code in maps.lbp:
        hist = np.bincount(flat * nb + code.ravel().astype(np.int64), minlength=(n + 1) * nb)
        hist = hist.reshape(n + 1, nb)[1:].astype(np.float64) / counts[:, None]
        cols += list(hist.T)

    # oriented filter energies
    for si in range(maps.gabor.shape[0]):
        e = np.stack(
            [np.bincount(flat, weights=maps.gabor[si, oi].ravel(), minlength=n + 1)[1:] / counts for oi in range(maps.gabor.shape[1])]
        )  # (O, n)
        tot = e.sum(axis=0)
        cols.append(np.log(e.mean(axis=0) + 1e-4))
        cols.append((e.max(axis=0) - e.min(axis=0)) / (tot + 1e-4))
    gm, gs = _weighted_stats(flat, counts, maps.grad.ravel(), n)
    cols += [np.log(gm + 1e-4), np.log(gs + 1e-4)]

    F = np.stack(cols, axis=1).astype(np.float32)
    F[~present] = 0.0
    return ids, F


def region_features(rgb: np.ndarray, mask: np.ndarray, pixel_size: float) -> np.ndarray:
    """Texture feature vector of one masked region (``f(I ⊙ M)`` of eq. (1)).

    Parameters
    ----------
    rgb : ndarray (H, W, 3) uint8
    mask : ndarray (H, W) bool
        The region. Neighbourhood operators (LBP, Gabor) see the pixels around it too.
    pixel_size : float
        Metres per pixel.

    Returns
    -------
    ndarray (N_FEATURES,) float32

    Raises
    ------
    InputError
        If the mask is empty or its shape does not match the image.

    Examples
    --------
    >>> import numpy as np
    >>> img = np.full((32, 32, 3), 120, np.uint8)
    >>> region_features(img, np.ones((32, 32), bool), 0.5).shape == (N_FEATURES,)
    True
    """
    mask = np.asarray(mask).astype(bool)
    if not mask.any():
        raise InputError("mask", "region mask is empty")
    _, F = batch_region_features(rgb, mask.astype(np.int32), pixel_size)
    return F[0]


def cosine_similarity(
    a: np.ndarray, b: np.ndarray, center: np.ndarray | None = None, scale: np.ndarray | None = None
) -> np.ndarray:
    """Cosine similarity between feature rows (texture matching, sec. 5.1).

    Raw features are all of similar sign, so their cosine is close to 1 for anything.
    Features are therefore standardised first: ``(F - center) / scale``; by default
    ``center`` / ``scale`` are the mean / standard deviation over the rows of ``a`` and
    ``b`` together (pass fixed reference statistics for reproducible scores).

    Parameters
    ----------
    a : ndarray (N, D) or (D,)
    b : ndarray (M, D) or (D,)
    center, scale : ndarray (D,), optional

    Returns
    -------
    ndarray (N, M) in [-1, 1]
    """
    A = np.atleast_2d(np.asarray(a, dtype=np.float64))
    B = np.atleast_2d(np.asarray(b, dtype=np.float64))
    if A.shape[1] != B.shape[1]:
        raise InputError("features", f"feature lengths differ: {A.shape[1]} vs {B.shape[1]}")
    if center is None or scale is None:
        both = np.concatenate([A, B])
        center = both.mean(axis=0) if center is None else center
        scale = both.std(axis=0) if scale is None else scale
    scale = np.where(np.asarray(scale) > 1e-8, scale, 1.0)
    A = (A - center) / scale
    B = (B - center) / scale
    na = np.linalg.norm(A, axis=1, keepdims=True)
    nb = np.linalg.norm(B, axis=1, keepdims=True)
    return (A @ B.T) / np.maximum(na * nb.T, 1e-12)
