"""Open water detection: the water layer of a tile (an extension beyond the paper).

The paper (sections 3-4) divides a farm image into field, tree and background layers and
has no water class; ponds, rivers, ditches and wetlands then become grass or fields.  This
module adds a *water layer* (issue 21 item 4), decided per pixel before the layers are
built and laid over them (:func:`farm_pipeline.segmentation.layers.with_water`):

* **NIR available** (NAIP, the synthetic farms): the normalised difference water index
  ``NDWI = (G - NIR) / (G + NIR)`` (McFeeters 1996, "The use of the Normalized Difference
  Water Index (NDWI) in the delineation of open water features", IJRS 17(7)).  Open water
  absorbs the near infrared, so NDWI > ``ndwi_threshold`` is water; vegetation (NIR bright)
  and bare soil have NDWI < 0.  Dark pixels whose green is below ``ndwi_min_green`` (deep
  shadow, where the index is noise) are left out.
* **RGB only**: colour and texture.  Water is dark (CIE L* below ``max_lightness``), not
  green vegetation (excess-green chromaticity ``(2G - R - B) / (R + G + B)`` below
  ``max_exg``), not red-brown (blue at least ``min_blue_minus_red`` above red) and smooth:
  the local standard deviation of L* over a ``texture_window_m`` window is below
  ``max_texture`` (tree crowns and shadows are dark but textured) in a core from which the
  water grows through connected pixels of water colour (the window straddles the shore).  Where a DEM is given it
  is a cue: a water body must be flat (median DEM slope inside at most ``max_slope``,
  lidar DEMs are hydro-flattened) and lie low (its median elevation at most
  ``max_rise_m`` above the lowest point of its shore ring).

Both paths are cleaned the same way: holes below ``fill_holes_m2`` filled, bodies below
``min_area_m2`` dropped; the colour path is opened by ``open_m`` first (NDWI needs no
opening, and an opening would break a 2 m ditch at 0.5 m pixels).  Defaults were tuned on
synthetic seeds 0-2 (``farm_pipeline.synth.farm.generate_farm(water=True)``) and checked
visually on the shared NAIP GeoTIFF; the benchmark (``benchmarks/environment.py``)
reports other seeds.
"""

from __future__ import annotations

import cv2
import numpy as np
from pydantic import Field
from scipy import ndimage as ndi

from farm_pipeline.segmentation.inputs import disk, image_inputs
from farm_pipeline.core.params_base import ParamsModel

__all__ = ["WaterParams", "detect_water", "ndwi", "label_water_bodies"]


class WaterParams(ParamsModel):
    """Parameters of the water detector (see the module docstring)."""

    section = "water"

    enabled: bool = Field(True, description="detect water (False: no water layer)")
    ndwi_threshold: float = Field(0.3, ge=-1, le=1, description="NDWI above this is water (NIR path)")
    ndwi_smooth_m: float = Field(0.25, ge=0, description="Gaussian sigma (m) of G and NIR before the index")
    ndwi_min_green: float = Field(12.0, ge=0, le=255, description="darker green: NDWI not trusted")
    max_lightness: float = Field(34.0, ge=0, le=100, description="CIE L* below this (RGB path)")
    max_exg: float = Field(0.3, description="excess green below this (RGB path)")
    min_blue_minus_red: float = Field(-5.0, description="blue - red at least this (RGB path)")
    max_texture: float = Field(2.5, ge=0, description="local std of L* below this (RGB path)")
    texture_window_m: float = Field(3.0, gt=0, description="window of the local std (m)")
    max_slope: float = Field(0.03, ge=0, description="median DEM slope inside a body (DEM cue)")
    max_rise_m: float = Field(1.5, ge=0, description="median height above the shore minimum (DEM cue)")
    open_m: float = Field(0.5, ge=0, description="opening radius (m) of the colour path")
    fill_holes_m2: float = Field(30.0, ge=0, description="holes smaller than this are filled")
    min_area_m2: float = Field(60.0, ge=0, description="smaller water bodies are dropped")


def ndwi(green: np.ndarray, nir: np.ndarray) -> np.ndarray:
    """``(G - NIR) / (G + NIR)`` as float32 (0 where both are 0)."""
    g = np.asarray(green, np.float32)
    n = np.asarray(nir, np.float32)
    s = g + n
    return np.where(s > 0, (g - n) / np.maximum(s, 1e-6), 0.0).astype(np.float32)


def _colour_candidates(rgb: np.ndarray, pixel_size: float, p: WaterParams) -> np.ndarray:
    img = np.ascontiguousarray(rgb[..., :3])
    lab = cv2.cvtColor(img, cv2.COLOR_RGB2LAB).astype(np.float32)
    L = lab[..., 0] * (100.0 / 255.0)
    f = img.astype(np.float32)
    r, g, b = f[..., 0], f[..., 1], f[..., 2]
    exg = (2 * g - r - b) / np.maximum(r + g + b, 1.0)
    k = max(3, int(round(p.texture_window_m / pixel_size)) | 1)
    m1 = cv2.blur(L, (k, k))
    m2 = cv2.blur(L * L, (k, k))
    tex = np.sqrt(np.maximum(m2 - m1 * m1, 0.0))
    base = (L < p.max_lightness) & (exg < p.max_exg) & (b - r >= p.min_blue_minus_red)
    # smooth cores seed the water; it grows through connected pixels of water colour (the
    # window straddles the shore, so the texture gate alone would lose a shore band)
    seeds = base & (tex < p.max_texture)
    return ndi.binary_propagation(seeds, structure=np.ones((3, 3), bool), mask=base)


def _clean(mask: np.ndarray, pixel_size: float, p: WaterParams, open_m: float) -> np.ndarray:
    m = mask.astype(np.uint8)
    r = int(round(open_m / pixel_size))
    if r >= 1:
        m = cv2.morphologyEx(m, cv2.MORPH_OPEN, disk(r))
    m = m.astype(bool)
    px_area = pixel_size * pixel_size
    if p.fill_holes_m2 > 0:
        holes, nh = ndi.label(~m)
        if nh:
            sizes = np.bincount(holes.ravel(), minlength=nh + 1)
            small = sizes * px_area < p.fill_holes_m2
            small[0] = False
            # a hole touching the image border is outside, not a hole
            edge = np.unique(np.r_[holes[0], holes[-1], holes[:, 0], holes[:, -1]])
            small[edge] = False
            m |= small[holes]
    comp, n = ndi.label(m, structure=np.ones((3, 3), bool))
    if n:
        sizes = np.bincount(comp.ravel(), minlength=n + 1)
        keep = sizes * px_area >= p.min_area_m2
        keep[0] = False
        m = keep[comp]
    return m


def _dem_filter(mask: np.ndarray, dem: np.ndarray, pixel_size: float, p: WaterParams) -> np.ndarray:
    """Drop bodies that are not flat or do not lie low in their surroundings."""
    comp, n = ndi.label(mask, structure=np.ones((3, 3), bool))
    if not n:
        return mask
    z = np.asarray(dem, np.float32)
    gr, gc = np.gradient(z, pixel_size)
    slope = np.hypot(gr, gc)
    keep = np.zeros(n + 1, bool)
    ring_px = max(1, int(round(2.0 / pixel_size)))
    for k, sl in enumerate(ndi.find_objects(comp), start=1):
        if sl is None:
            continue
        sl = tuple(slice(max(s.start - ring_px - 1, 0), s.stop + ring_px + 1) for s in sl)
        m = comp[sl] == k
        ring = cv2.dilate(m.astype(np.uint8), disk(ring_px)).astype(bool) & ~m
        zz = z[sl]
        ok = np.isfinite(zz)
        if not (m & ok).any() or not (ring & ok).any():
            keep[k] = True
            continue
        flat = float(np.median(slope[sl][m & ok])) <= p.max_slope
        low = float(np.median(zz[m & ok])) - float(zz[ring & ok].min()) <= p.max_rise_m
        keep[k] = flat and low
    return keep[comp]


def detect_water(rgb: np.ndarray, pixel_size: float, nir: np.ndarray | None = None, valid: np.ndarray | None = None,
                 dem: np.ndarray | None = None, params: WaterParams | None = None) -> tuple[np.ndarray, str]:
    """The water mask of an image (see the module docstring).

    Parameters
    ----------
    rgb : ndarray uint8 (H, W, 3)
    pixel_size : float
        Metres per pixel.
    nir : ndarray (H, W), optional
        Near-infrared band: the NDWI path; without it the colour and texture path.
    valid : ndarray bool (H, W), optional
        Data pixels (others are never water).
    dem : ndarray float (H, W), optional
        Elevation on the image grid (metres): flatness and low-lying cue (RGB path only:
        NDWI is reliable on its own).
    params : WaterParams, optional

    Returns
    -------
    (mask, method)
        ``mask`` bool (H, W); ``method`` is ``"ndwi"``, ``"colour"`` or ``"disabled"``.

    Raises
    ------
    InputError
        Bad shapes or a non-positive pixel size.
    """
    p = params or WaterParams()
    img, H, W, ps, ok = image_inputs(rgb, pixel_size, valid, nir=nir, dem=dem)
    if not p.enabled:
        return np.zeros((H, W), bool), "disabled"
    if nir is not None:
        g = img[..., 1].astype(np.float32)
        n = np.asarray(nir, np.float32)
        sig = p.ndwi_smooth_m / ps
        if sig >= 0.3:  # sensor noise at sub-metre pixels: the index of a small neighbourhood
            g, n = cv2.GaussianBlur(g, (0, 0), sig), cv2.GaussianBlur(n, (0, 0), sig)
        cand = (ndwi(g, n) > p.ndwi_threshold) & (g >= p.ndwi_min_green)
        method = "ndwi"
    else:
        cand = _colour_candidates(img, ps, p)
        method = "colour"
    mask = _clean(cand & ok, ps, p, p.open_m if method == "colour" else 0.0) & ok
    if dem is not None and method == "colour":
        mask = _dem_filter(mask, dem, ps, p)
    return mask, method


def label_water_bodies(mask: np.ndarray) -> np.ndarray:
    """Water body ids (int32, 0 = dry): 8-connected components numbered by centroid (row,
    then column), so ids do not depend on the labelling order."""
    comp, n = ndi.label(np.asarray(mask, bool), structure=np.ones((3, 3), bool))
    if not n:
        return np.zeros(comp.shape, np.int32)
    rr, cc = np.indices(comp.shape)
    cnt = np.bincount(comp.ravel(), minlength=n + 1)[1:]
    cr = np.bincount(comp.ravel(), weights=rr.ravel(), minlength=n + 1)[1:] / cnt
    ccn = np.bincount(comp.ravel(), weights=cc.ravel(), minlength=n + 1)[1:] / cnt
    order = np.lexsort((np.round(ccn, 1), np.round(cr, 1)))
    lut = np.zeros(n + 1, np.int32)
    lut[1 + order] = np.arange(1, n + 1, dtype=np.int32)
    return lut[comp]
