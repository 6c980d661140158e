"""Built-up areas: building footprints and farmyards (issue 21 item 5, an extension beyond the paper).

The paper (sections 3-4) has field, tree and background layers; farmsteads then become
background or fields.  This module finds *buildings* and the *yards* around them from the
image, per pixel, before the layers are built; :func:`farm_pipeline.segmentation.layers.with_built`
lays them over the other layers (class ``CLASS_BUILT``, band ``building_id``).

Why this detector (and not the region classifier's background class): a farmstead is a
cluster of small objects (5-40 m) inside one region of the proposer, so the region
classifier (eq. (1)) cannot separate it from the grass or field around it.  Instead:

1. **Built-up areas**: non-vegetated ground (NDVI ``(NIR - R) / (NIR + R)`` at most
   ``max_ndvi`` where a NIR band exists, else excess green ``(2G - R - B) / (R + G + B)``
   at most ``max_exg``) with strong colour contrast at the farmstead scale (the standard
   deviation of CIE L*, smoothed by 1 m, over a ``contrast_window_m`` window at least
   ``min_area_contrast``: roofs, shadows and gravel side by side; a bare field is
   uniform), opened by ``area_open_m`` (roads and tracks narrower than twice that vanish),
   holes filled, areas in ``[min_yard_m2, max_yard_m2]``.
2. **Buildings** within ``yard_m`` of such an area: pixels whose colour differs from the
   local ground (the median Lab colour over a ``window_m`` window: wider than a building,
   narrower than a yard) by at least ``min_contrast`` (CIE76), not vegetation and not
   *shadow* (darker than the ground by at least the factor ``shadow_max_ratio`` with its
   chromaticity, within ``shadow_max_chroma_shift``), opened by ``open_m``; each component
   (a component failing the shape test is split by openings of growing radius, up to
   ``split_levels`` times: roofs joined by mixed pixels) with an area in
   ``[min_area_m2, max_area_m2]``, a short side of at least
   ``min_width_m``, an aspect of at most ``max_aspect`` and a *rectangularity* (area / area
   of its minimum rotated rectangle, cv2.minAreaRect) of at least ``min_rectangularity``.
   The footprint is a disc where the blob is round (its area over that of its smallest
   enclosing circle at least ``round_min_circularity``: grain bins, silos; shape ``round``), the minimum rotated
   rectangle where the rectangularity is at least ``rect_snap`` (shape ``rect``), else
   the blob (shape ``flat``).
3. **Yards**: the built-up areas holding a building, plus light (L* at least
   ``yard_min_l``) non-vegetated ground within ``yard_m`` of a building, closed by
   ``yard_close_m``, holes filled; only parts connected to a building are kept.

Limits (measured, see ``benchmarks/environment.py`` ``building_iou``): a roof as dark as
a shadow on its yard with the yard's chromaticity (grey shingles, a grey roof plane turned
away from the sun) is taken for shadow, and a roof within ``min_contrast`` of its yard's
colour is not found; a round bin's shaded half is lost, so it is snapped as ``flat``.  A DSM
(normalised height) would separate roofs from shadow and ground directly.  Defaults were tuned on synthetic seeds 0-2
(:func:`farm_pipeline.synth.farm.generate_farm` with ``farmstead=True``); the benchmark
reports other seeds.
"""

from __future__ import annotations

import math

import cv2
import numpy as np
from pydantic import Field
from scipy import ndimage as ndi

from farm_pipeline.core.errors import InputError
from farm_pipeline.segmentation.inputs import disk, image_inputs
from farm_pipeline.core.params_base import ParamsModel

__all__ = ["BuildingParams", "detect_buildings", "Buildings", "footprint_polygons", "with_footprints"]


class BuildingParams(ParamsModel):
    """Parameters of the building / yard detector (see the module docstring)."""

    section = "buildings"

    enabled: bool = Field(True, description="detect buildings and yards (False: no built-up layer)")
    contrast_window_m: float = Field(10.0, gt=0, description="window (m) of the farmstead contrast (std of L*)")
    min_area_contrast: float = Field(9.0, ge=0, description="std of L* at least this: a built-up area")
    area_open_m: float = Field(4.0, ge=0, description="opening radius (m) of built-up areas (drops roads)")
    min_yard_m2: float = Field(300.0, ge=0, description="smaller built-up areas are dropped")
    max_yard_m2: float = Field(60000.0, gt=0, description="larger built-up areas are dropped")
    shadow_max_ratio: float = Field(0.75, gt=0, le=1, description="darker than the yard by this factor ...")
    shadow_max_chroma_shift: float = Field(0.04, ge=0, description="... with its chromaticity: a shadow pixel")
    max_ndvi: float = Field(0.05, description="NDVI above this is vegetation (NIR path)")
    max_exg: float = Field(0.06, description="excess green above this is vegetation (RGB path)")
    open_m: float = Field(1.0, ge=0, description="opening radius (m) of the roof candidates")
    window_m: float = Field(30.0, gt=0, description="window (m) of the local ground colour (a median)")
    min_contrast: float = Field(15.0, ge=0, description="CIE76 dE from the local ground colour: a roof pixel")
    min_width_m: float = Field(3.5, ge=0, description="short side of a building at least this (m)")
    max_aspect: float = Field(6.0, ge=1, description="long / short side at most this")
    min_area_m2: float = Field(25.0, ge=0, description="smaller blobs are not buildings")
    max_area_m2: float = Field(4000.0, gt=0, description="larger blobs are not buildings")
    split_levels: int = Field(2, ge=0, le=4, description="a blob failing the shape test is split by openings")
    min_rectangularity: float = Field(0.7, ge=0, le=1, description="area / min rotated rectangle area")
    rect_snap: float = Field(0.8, ge=0, le=1, description="footprint = the rotated rectangle above this")
    round_min_circularity: float = Field(0.8, ge=0, le=1, description="A / smallest enclosing circle: a round bin")
    yard_m: float = Field(15.0, ge=0, description="yards reach this far from a building (m)")
    yard_min_l: float = Field(40.0, ge=0, le=100, description="yard ground at least this light (L*)")
    yard_close_m: float = Field(2.0, ge=0, description="closing radius (m) of the yard mask")


class Buildings:
    """Result of :func:`detect_buildings`.

    Attributes
    ----------
    building_ids : (H, W) int32, 0 = no building (ids numbered by centroid: row, then column)
    built : (H, W) bool, buildings and yards (the built-up layer)
    shapes : dict id -> ``"rect" | "round" | "flat"``
    method : ``"ndvi"``, ``"colour"`` or ``"disabled"``
    """

    def __init__(self, building_ids, built, shapes, method):
        self.building_ids = building_ids
        self.built = built
        self.shapes = shapes
        self.method = method


def _lab(img):
    lab = cv2.cvtColor(np.ascontiguousarray(img[..., :3]), cv2.COLOR_RGB2LAB).astype(np.float32)
    return lab[..., 0] * (100.0 / 255.0), lab[..., 1] - 128.0, lab[..., 2] - 128.0


def _vegetation(img, nir, p: BuildingParams):
    f = img[..., :3].astype(np.float32)
    r, g, b = f[..., 0], f[..., 1], f[..., 2]
    if nir is not None:
        n = np.asarray(nir, np.float32)
        return (n - r) / np.maximum(n + r, 1.0) > p.max_ndvi
    return (2 * g - r - b) / np.maximum(r + g + b, 1.0) > p.max_exg


def _footprint(mask: np.ndarray, p: BuildingParams, px: float):
    """(keep, shape, filled footprint) of one candidate blob (a crop with a 2 px margin)."""
    m8 = mask.astype(np.uint8)
    cs, _ = cv2.findContours(m8, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    if not cs:
        return False, "", mask
    c = max(cs, key=cv2.contourArea)
    area = float(mask.sum())
    (cx, cy), (w, h), ang = cv2.minAreaRect(c)
    # pixel-count area against the rectangle of pixel centres (+1 px each side)
    rect_area = max((w + 1.0) * (h + 1.0), 1.0)
    rectangularity = min(area / rect_area, 1.0)
    short, long_ = sorted((w + 1.0, h + 1.0))
    if rectangularity < p.min_rectangularity or short * px < p.min_width_m or long_ / short > p.max_aspect:
        return False, "", mask
    _, r_enc = cv2.minEnclosingCircle(c)
    circ = area / (math.pi * (r_enc + 0.5) ** 2)  # contour through pixel centres: + half a pixel
    out = np.zeros_like(m8)
    if circ >= p.round_min_circularity and 0.8 <= (w + 1) / max(h + 1, 1e-6) <= 1.25:
        rad = math.sqrt(area / math.pi)
        cv2.circle(out, (int(round(cx)), int(round(cy))), max(int(round(rad - 0.5)), 1), 1, -1)
        return True, "round", out.astype(bool)
    if rectangularity >= p.rect_snap:
        pts = cv2.boxPoints(((cx, cy), (w + 1.0, h + 1.0), ang))
        cv2.fillConvexPoly(out, np.round(pts - 0.5).astype(np.int32), 1)
        return True, "rect", out.astype(bool) | mask
    return True, "flat", mask


def detect_buildings(rgb: np.ndarray, pixel_size: float, nir: np.ndarray | None = None,
                     valid: np.ndarray | None = None, exclude: np.ndarray | None = None,
                     params: BuildingParams | None = None) -> Buildings:
    """Building footprints and yards of an image (see the module docstring).

    Parameters
    ----------
    rgb : ndarray uint8 (H, W, 3)
    pixel_size : float
        Metres per pixel.
    nir : ndarray (H, W), optional
        Near-infrared band (NDVI vegetation test); without it the excess-green test.
    valid : ndarray bool (H, W), optional
        Data pixels (others are never built-up).
    exclude : ndarray bool (H, W), optional
        Pixels that are never built-up (e.g. the water layer).
    params : BuildingParams, optional

    Returns
    -------
    Buildings

    Raises
    ------
    InputError
        Bad shapes or dtypes, a non-positive pixel size.
    """
    p = params or BuildingParams()
    img, H, W, ps, ok = image_inputs(rgb, pixel_size, valid, nir=nir, exclude=exclude)
    if exclude is not None:
        ok = ok & ~np.asarray(exclude, bool)
    method = "ndvi" if nir is not None else "colour"
    if not p.enabled:
        return Buildings(np.zeros((H, W), np.int32), np.zeros((H, W), bool), {}, "disabled")
    L, A, Bb = _lab(img)
    veg = _vegetation(img, nir, p)
    Lab = np.stack([L, A, Bb], -1)
    px_area = ps * ps
    # 1. built-up areas: non-vegetated ground with strong colour contrast at the farmstead scale
    Ls = cv2.GaussianBlur(L, (0, 0), max(1.0 / ps, 0.5))
    k = max(3, int(round(p.contrast_window_m / ps)) | 1)
    m1 = cv2.blur(Ls, (k, k))
    std = np.sqrt(np.maximum(cv2.blur(Ls * Ls, (k, k)) - m1 * m1, 0.0))
    area0 = (~veg & ok & (std >= p.min_area_contrast)).astype(np.uint8)
    r_open = max(int(round(p.area_open_m / ps)), 1)
    area0 = cv2.morphologyEx(area0, cv2.MORPH_OPEN, disk(r_open)).astype(bool)
    area0 = ndi.binary_fill_holes(area0)
    lab_a, na = ndi.label(area0, structure=np.ones((3, 3), bool))
    if na:
        sizes_a = np.bincount(lab_a.ravel(), minlength=na + 1) * px_area
        good = (sizes_a >= p.min_yard_m2) & (sizes_a <= p.max_yard_m2)
        good[0] = False
        area0 = good[lab_a]
    ids = np.zeros((H, W), np.int32)
    shapes_tmp: dict[int, str] = {}
    if area0.any():
        # 2. buildings near the built-up areas: pixels whose colour differs from the local
        # ground (the median Lab colour of a window_m window) and that are neither vegetation
        # nor shadow (darker than the ground by a common factor, with its chromaticity)
        reach = cv2.dilate(area0.astype(np.uint8), disk(max(int(round(p.yard_m / ps)), 1))).astype(bool) & ok
        kb = min(max(5, int(round(p.window_m / ps)) | 1), 255)
        lab8 = cv2.cvtColor(np.ascontiguousarray(img[..., :3]), cv2.COLOR_RGB2LAB)
        bg8 = np.stack([cv2.medianBlur(np.ascontiguousarray(lab8[..., c]), kb) for c in range(3)], -1)
        bg = bg8.astype(np.float32)
        bg_lab = np.stack([bg[..., 0] * (100.0 / 255.0), bg[..., 1] - 128.0, bg[..., 2] - 128.0], -1)
        de = np.linalg.norm(Lab - bg_lab, axis=-1)
        bg_rgb = cv2.cvtColor(bg8, cv2.COLOR_LAB2RGB).astype(np.float32) + 1.0
        rgb_f = img[..., :3].astype(np.float32) + 1.0
        ratio = rgb_f.sum(-1) / bg_rgb.sum(-1)
        shift = np.abs(rgb_f / rgb_f.sum(-1, keepdims=True) - bg_rgb / bg_rgb.sum(-1, keepdims=True)).max(-1)
        shadow = (ratio < p.shadow_max_ratio) & (shift <= p.shadow_max_chroma_shift)
        cand = reach & (de >= p.min_contrast) & ~shadow & ~veg
        r_b = max(int(round(p.open_m / ps)), 1)
        cand = cv2.morphologyEx(cand.astype(np.uint8), cv2.MORPH_OPEN, disk(r_b)).astype(bool)
        comp, n = ndi.label(cand, structure=np.ones((3, 3), bool))
        nxt = [1]

        def accept(blob, sl, depth):
            """Gate one blob; a blob that fails is split by a stronger opening (two roofs
            joined by a fringe of mixed pixels) up to ``split_levels`` times."""
            if blob.sum() * px_area < p.min_area_m2:
                return
            if blob.sum() * px_area <= p.max_area_m2:
                keep, shape, fp = _footprint(blob, p, ps)
                if keep:
                    sub = ids[sl]
                    sub[fp & ok[sl] & (sub == 0)] = nxt[0]
                    shapes_tmp[nxt[0]] = shape
                    nxt[0] += 1
                    return
            if depth >= p.split_levels:
                return
            opened = cv2.morphologyEx(blob.astype(np.uint8), cv2.MORPH_OPEN, disk(r_b + depth + 1)).astype(bool)
            parts, k = ndi.label(opened, structure=np.ones((3, 3), bool))
            for q in range(1, k + 1):
                accept(parts == q, sl, depth + 1)

        for j, sl in enumerate(ndi.find_objects(comp), start=1):
            if sl is None:
                continue
            sl = tuple(slice(max(t.start - 2, 0), min(t.stop + 2, dim)) for t, dim in zip(sl, (H, W)))
            accept(comp[sl] == j, sl, 0)
    building_ids, shapes = _number(ids, shapes_tmp)
    bmask = building_ids > 0
    built = bmask.copy()
    if bmask.any():
        # 3. yards: the built-up areas holding a building, plus non-vegetated light ground within yard_m
        lab_a, na = ndi.label(area0, structure=np.ones((3, 3), bool))
        near_b = cv2.dilate(bmask.astype(np.uint8), disk(max(int(round(2.0 / ps)), 1))).astype(bool)
        touch = np.zeros(na + 1, bool)
        touch[np.unique(lab_a[near_b])] = True
        touch[0] = False
        near = cv2.dilate(bmask.astype(np.uint8), disk(max(int(round(p.yard_m / ps)), 1))).astype(bool)
        yard = touch[lab_a] | (near & ~veg & (L >= p.yard_min_l) & ok) | bmask
        rc = int(round(p.yard_close_m / ps))
        if rc >= 1:
            yard = cv2.morphologyEx(yard.astype(np.uint8), cv2.MORPH_CLOSE, disk(rc)).astype(bool) & ok
        yard = ndi.binary_fill_holes(yard) & ok
        lab_y, _ = ndi.label(yard, structure=np.ones((3, 3), bool))
        keep_y = np.zeros(int(lab_y.max()) + 1, bool)
        keep_y[np.unique(lab_y[bmask])] = True
        keep_y[0] = False
        built = keep_y[lab_y] | bmask
    return Buildings(building_ids, built, shapes, method)


def _number(ids: np.ndarray, shapes: dict):
    """Renumber building ids 1..n by centroid (row, then column)."""
    u = np.unique(ids)
    u = u[u > 0]
    if not u.size:
        return np.zeros(ids.shape, np.int32), {}
    rr, cc = np.nonzero(ids)
    v = ids[rr, cc]
    n = int(ids.max())
    cnt = np.bincount(v, minlength=n + 1)
    cr = np.bincount(v, weights=rr, minlength=n + 1)[u] / cnt[u]
    ccn = np.bincount(v, weights=cc, minlength=n + 1)[u] / cnt[u]
    order = np.lexsort((np.round(ccn, 1), np.round(cr, 1)))
    lut = np.zeros(n + 1, np.int32)
    lut[u[order]] = np.arange(1, u.size + 1, dtype=np.int32)
    return lut[ids], {int(lut[k]): s for k, s in shapes.items() if lut[k] > 0}


def footprint_polygons(building_ids: np.ndarray, simplify_px: float = 0.5) -> dict[int, object]:
    """Pixel-space (corner coordinates) polygons of every building id."""
    import rasterio.features
    import shapely
    from shapely.geometry import shape

    out: dict[int, list] = {}
    ids = np.asarray(building_ids, np.int32)
    if not (ids > 0).any():
        return {}
    for geom, val in rasterio.features.shapes(ids, mask=ids > 0, connectivity=8):
        out.setdefault(int(val), []).append(shape(geom))
    res = {}
    for k, gs in sorted(out.items()):
        g = gs[0] if len(gs) == 1 else shapely.union_all(gs)
        res[k] = g.simplify(simplify_px, preserve_topology=True) if simplify_px > 0 else g
    return res


def with_footprints(b: Buildings, footprint_ids: np.ndarray, valid: np.ndarray | None = None,
                    params: BuildingParams | None = None) -> Buildings:
    """Merge trusted vector footprints (a raster of footprint ids, 0 elsewhere, e.g. the
    region's ``building_vectors`` rasterised on the tile grid) with the detected buildings:
    a detected building touching a footprint is replaced by it, the others are kept; every
    footprint is built-up, and so is light bare ground within ``yard_m`` only where the
    detector found a yard.  Ids are renumbered by centroid."""
    fp = np.asarray(footprint_ids).astype(np.int64)
    if fp.shape != b.building_ids.shape:
        raise InputError("building_vectors", f"footprint raster {fp.shape} does not match the image "
                                             f"{b.building_ids.shape}")
    ok = np.ones(fp.shape, bool) if valid is None else np.asarray(valid, bool)
    fp = np.where(ok, fp, 0)
    det = b.building_ids
    hit = np.unique(det[(fp > 0) & (det > 0)])
    kept = np.where(np.isin(det, hit), 0, det).astype(np.int64)
    off = int(det.max(initial=0))
    ids = np.where(fp > 0, fp + off, kept).astype(np.int32)
    shapes = {int(k): v for k, v in b.shapes.items() if k not in set(hit.tolist())}
    for k in np.unique(fp[fp > 0]):
        shapes[int(k) + off] = "vector"
    ids, shapes = _number(ids, shapes)
    return Buildings(ids, b.built | (ids > 0), shapes, b.method + "+vectors")
