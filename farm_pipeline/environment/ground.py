"""Grassland layer: the ground colour of the scene (paper sections 3 and 6).

The paper models grassland, the background left after the road network is extracted, with
no layout model: "considering their complex and unordered textures, we merely implement a
projection intensity parameter to regulate the addition of color offsets for the
corresponding sections of the satellite image in the 3D scene's ground" (section 3).

This module builds that ground colour raster for a tile.  For every pixel of class ``c``
(background / field / tree) with satellite colour ``I(p)``::

    G(p) = B_c + k_c * (I_s(p) - mean_c(I_s))

where ``B_c`` is the base ground colour of the class (grass, bare soil under fields, forest
floor under trees), ``mean_c(I_s)`` the mean satellite colour of the class in the tile and
``k_c`` the projection intensity in [0, 1]: 0 gives a uniform base colour, 1 projects the
full satellite colour variation onto it (and, with ``base=None``, reproduces the satellite
image exactly).  ``I_s`` is the satellite image blurred with ``blur_m`` so single-pixel
noise is not projected.  Fields get the soil colour (the crops are modelled on top of it);
roads, when a mask is given, get the road surface colour.

Example
-------
>>> import numpy as np
>>> rgb = np.full((8, 8, 3), 100, np.uint8); rgb[:, 4:] = 140
>>> cls = np.zeros((8, 8), np.uint8)
>>> g = ground_colour(rgb, cls, 1.0, GrassParams(projection_intensity=0.0))
>>> bool((g == g[0, 0]).all())
True
"""

from __future__ import annotations

import math
from typing import Annotated

import cv2
import numpy as np
from pydantic import Field

from farm_pipeline.core.errors import InputError
from farm_pipeline.core.geo import check_rgb
from farm_pipeline.core.params_base import ParamsModel

__all__ = ["GrassParams", "ground_colour", "grass_mask", "CLASS_BACKGROUND", "CLASS_FIELD", "CLASS_TREE",
           "CLASS_WATER", "CLASS_BUILT"]

from farm_pipeline.segmentation.layers import CLASS_BACKGROUND, CLASS_BUILT, CLASS_FIELD, CLASS_TREE, CLASS_WATER  # noqa: E402

#: an (r, g, b) colour, three values in 0..255
RGBColour = tuple[Annotated[float, Field(ge=0, le=255, allow_inf_nan=False)],
                  Annotated[float, Field(ge=0, le=255, allow_inf_nan=False)],
                  Annotated[float, Field(ge=0, le=255, allow_inf_nan=False)]]


class GrassParams(ParamsModel):
    """Parameters of the grassland layer.

    Attributes
    ----------
    projection_intensity : float
        ``k`` for grass (background) pixels, in [0, 1] (the paper's parameter).
    field_intensity, tree_intensity : float
        ``k`` under fields and under trees (the soil and forest floor are mostly hidden by
        plants, so little of the satellite colour is projected there by default).
    grass_colour : (r, g, b) or None
        Base grass colour; ``None``: the mean satellite colour of the tile's grass pixels.
    soil_colour, forest_floor_colour, road_colour : (r, g, b)
        Base colours under fields, under trees and on roads.
    blur_m : float
        Gaussian sigma (metres) applied to the satellite image before projection.
    tillage_stripes, tillage_streaks, tillage_grain : float
        Shares (relative amplitudes) of the three parts of the tillage texture of bare and
        harvested fields (:func:`tillage_texture`): stripes across the row lattice, streaks
        along the rows, fine grain.
    tillage_streak_m : float
        Length of the streaks along the rows (m).
    """

    section = "grass"

    projection_intensity: float = Field(0.6, ge=0, le=1, description="satellite colour offset share, 0..1")
    field_intensity: float = Field(0.0, ge=0, le=1, description="projection under fields (soil)")
    tree_intensity: float = Field(0.0, ge=0, le=1, description="projection under trees (forest floor)")
    grass_colour: RGBColour | None = None
    soil_colour: RGBColour = (122.0, 100.0, 76.0)
    forest_floor_colour: RGBColour = (72.0, 84.0, 52.0)
    road_colour: RGBColour = (150.0, 146.0, 138.0)
    blur_m: float = Field(1.0, ge=0, le=50, description="smoothing before projection (m)")
    tillage_stripes: float = Field(0.6, ge=0, le=1, description="tillage texture: stripes across the rows")
    tillage_streaks: float = Field(0.7, ge=0, le=1, description="tillage texture: streaks along the rows")
    tillage_grain: float = Field(0.4, ge=0, le=1, description="tillage texture: fine grain")
    tillage_streak_m: float = Field(12.0, gt=0, le=500, description="length of the streaks along the rows (m)")


def grass_mask(class_map: np.ndarray, road_mask: np.ndarray | None = None) -> np.ndarray:
    """Grassland pixels: background (class 0) minus the roads (section 3)."""
    m = np.asarray(class_map) == CLASS_BACKGROUND
    if road_mask is not None:
        m &= ~np.asarray(road_mask, bool)
    return m


def ground_colour(rgb: np.ndarray, class_map: np.ndarray, pixel_size: float,
                  params: GrassParams | None = None, road_mask: np.ndarray | None = None,
                  valid: np.ndarray | None = None, field_base: np.ndarray | None = None,
                  grass_reference=None, field_texture: np.ndarray | None = None) -> np.ndarray:
    """Ground colour raster ``(H, W, 3)`` uint8 of a tile (projection intensity, section 3).

    Parameters
    ----------
    rgb : ndarray uint8 (H, W, 3)
        Satellite image of the tile.
    class_map : ndarray (H, W)
        0 background, 1 field, 2 tree, 3 water, 4 built-up (``layer_masks`` band ``class``);
        under water the ground is the (blurred) image colour, seen through the water surface
        of the scene; a built-up area (a farmyard) is one flat gravel / paving colour, the
        median image colour of its connected area (its roofs are the scene's buildings).
    pixel_size : float
        Metres per pixel (for ``blur_m``).
    params : GrassParams
    road_mask : ndarray bool (H, W), optional
        Road surface pixels (painted ``road_colour``).
    valid : ndarray bool (H, W), optional
        Invalid pixels get the base grass colour.
    field_base : ndarray float (H, W, 3), optional
        Per-pixel base colour under fields (a parameter of each field's crop, e.g. straw for
        harvested land: :func:`field_base_colours`); NaN pixels use ``soil_colour``.
    grass_reference : (r, g, b), optional
        The colour the grass offsets are taken against (``mean_c`` of the module docstring)
        and, when ``params.grass_colour`` is None, the base grass colour: a *region*
        statistic (:func:`farm_pipeline.environment.ground_region.region_grass_colour`) makes
        the grass colour of a pixel the same in every tile that sees it, so the ground does
        not step at tile seams. ``None``: the tile's own grass mean (as before).
    field_texture : ndarray float (H, W, 3), optional
        Colour offsets added to ``field_base`` (the tillage texture of bare and harvested
        fields, :func:`tillage_texture`); NaN or 0 elsewhere.

    Returns
    -------
    ndarray uint8 (H, W, 3)

    Raises
    ------
    InputError
        On mismatched shapes, non-uint8 images or unknown class values.
    """
    params = params or GrassParams()
    rgb = check_rgb(rgb)
    cls = np.asarray(class_map)
    if cls.shape != rgb.shape[:2]:
        raise InputError("class_map", f"shape {cls.shape} does not match the image {rgb.shape[:2]}")
    bad = ~np.isin(cls, (CLASS_BACKGROUND, CLASS_FIELD, CLASS_TREE, CLASS_WATER, CLASS_BUILT))
    if bad.any():
        raise InputError("class_map", f"unknown class values {np.unique(cls[bad])[:5].tolist()} "
                                      "(expected 0 background, 1 field, 2 tree, 3 water, 4 built-up)")
    if not (pixel_size and pixel_size > 0):
        raise InputError("pixel_size", f"must be > 0, got {pixel_size}")
    img = rgb[..., :3].astype(np.float32)
    sig = params.blur_m / pixel_size
    if sig >= 0.3:
        img = cv2.GaussianBlur(img, (0, 0), sig)
    ok = np.ones(cls.shape, bool) if valid is None else np.asarray(valid, bool)
    if ok.shape != cls.shape:
        raise InputError("valid", f"shape {ok.shape} does not match the image {cls.shape}")
    roads = np.zeros(cls.shape, bool) if road_mask is None else np.asarray(road_mask, bool)
    if roads.shape != cls.shape:
        raise InputError("road_mask", f"shape {roads.shape} does not match the image {cls.shape}")
    grass = (cls == CLASS_BACKGROUND) & ~roads & ok
    ref = None if grass_reference is None else np.asarray(grass_reference, np.float32).reshape(3)
    grass_base = (np.asarray(params.grass_colour, np.float32) if params.grass_colour is not None
                  else ref if ref is not None
                  else (img[grass].mean(0) if grass.any() else np.array([96.0, 118.0, 68.0], np.float32)))
    out = np.empty_like(img)
    out[:] = grass_base
    layers = [
        ((cls == CLASS_BACKGROUND) & ~roads, grass_base, params.projection_intensity),
        (cls == CLASS_FIELD, np.asarray(params.soil_colour, np.float32), params.field_intensity),
        (cls == CLASS_TREE, np.asarray(params.forest_floor_colour, np.float32), params.tree_intensity),
    ]
    for i, (m, base, k) in enumerate(layers):
        sel = m & ok
        if not sel.any():
            continue
        mean = ref if (i == 0 and ref is not None) else img[sel].mean(0)
        out[sel] = base + k * (img[sel] - mean)
    if field_base is not None:
        fb = np.asarray(field_base, np.float32)
        if fb.shape != cls.shape + (3,):
            raise InputError("field_base", f"shape {fb.shape} does not match the image {cls.shape + (3,)}")
        sel = (cls == CLASS_FIELD) & ok & np.isfinite(fb).all(axis=-1)
        if sel.any():
            mean = img[(cls == CLASS_FIELD) & ok].mean(0)
            out[sel] = fb[sel] + params.field_intensity * (img[sel] - mean)
            if field_texture is not None:
                ft = np.asarray(field_texture, np.float32)
                if ft.shape != fb.shape:
                    raise InputError("field_texture", f"shape {ft.shape} does not match the image {fb.shape}")
                out[sel] += np.nan_to_num(ft[sel], nan=0.0)
    wet = (cls == CLASS_WATER) & ok
    if wet.any():
        out[wet] = img[wet]
    built = (cls == CLASS_BUILT) & ok
    if built.any():
        from scipy import ndimage as ndi

        comp, n = ndi.label(built, structure=np.ones((3, 3), bool))
        raw = rgb[..., :3]
        for k, sl in enumerate(ndi.find_objects(comp), start=1):
            if sl is not None:
                m = comp[sl] == k
                out[sl][m] = np.median(raw[sl][m], axis=0)
    if roads.any():
        out[roads & ok] = np.asarray(params.road_colour, np.float32)
    return np.clip(np.rint(out), 0, 255).astype(np.uint8)


def field_base_colours(field_ids: np.ndarray, colour_of_field: dict) -> np.ndarray:
    """``(H, W, 3)`` float base colours under fields from ``{field_id: (r, g, b)}`` (NaN elsewhere).

    The colour of a field is a parameter of its crop: for crops whose look no plant model
    carries (harvested land, bare soil) it is the mean colour of the crop's template patch
    (paper sec. 5.1), never the field's own pixels.
    """
    ids = np.asarray(field_ids)
    lut_n = int(ids.max()) + 1 if ids.size else 1
    lut = np.full((lut_n, 3), np.nan, np.float32)
    for f, c in colour_of_field.items():
        if 0 < int(f) < lut_n and c is not None:
            lut[int(f)] = np.asarray(c, np.float32)[:3]
    return lut[np.clip(ids, 0, lut_n - 1)]


def _hash01(*ints, seed: int = 0) -> np.ndarray:
    """Deterministic uniform values in [0, 1) of integer lattice coordinates (splitmix64 mix)."""
    h = np.full(np.broadcast(*ints).shape, np.uint64(seed * 0x9E3779B97F4A7C15 % (1 << 64)), np.uint64)
    with np.errstate(over="ignore"):
        for k in ints:
            h ^= np.asarray(k, np.int64).astype(np.uint64) + np.uint64(0x9E3779B97F4A7C15) + (h << np.uint64(6)) \
                + (h >> np.uint64(2))
            h ^= h >> np.uint64(30)
            h *= np.uint64(0xBF58476D1CE4E5B9)
            h ^= h >> np.uint64(27)
            h *= np.uint64(0x94D049BB133111EB)
            h ^= h >> np.uint64(31)
    return (h >> np.uint64(11)).astype(np.float64) / float(1 << 53)


def _value_noise(u: np.ndarray, w: np.ndarray, seed: int) -> np.ndarray:
    """Smooth value noise of unit variance at lattice coordinates ``(u, w)`` (cell size 1)."""
    iu, iw = np.floor(u), np.floor(w)
    fu, fw = u - iu, w - iw
    su, sw = fu * fu * (3 - 2 * fu), fw * fw * (3 - 2 * fw)
    iu, iw = iu.astype(np.int64), iw.astype(np.int64)
    c = [[_hash01(iu + a, iw + b, seed=seed) for b in (0, 1)] for a in (0, 1)]
    v = (c[0][0] * (1 - su) * (1 - sw) + c[1][0] * su * (1 - sw) + c[0][1] * (1 - su) * sw + c[1][1] * su * sw)
    return (v - 0.5) / 0.214  # smoothstep-interpolated uniform lattice values have sd ~0.214 (measured)


def tillage_texture(field_ids: np.ndarray, transform, field_texture: dict, params: GrassParams | None = None,
                    seed: int = 0) -> np.ndarray:
    """Colour offsets ``(H, W, 3)`` of the tillage texture of bare and harvested fields (issue 21).

    A field without plant canopy is not one flat colour: the image shows the rows of the
    last pass (stubble rows, combine swaths, tillage ridges) and streaks along them.  For a
    field ``f`` with ``field_texture[f] = (axis, angle, period_m)`` - ``axis`` the colour
    offset of one standard deviation of its template's fine texture (the first principal
    colour axis of the template's high-passed pixels times its standard deviation, recorded
    by :func:`farm_pipeline.fields.matching.classify_fields`), ``angle`` the direction of its
    rows in the CRS (radians from east towards north: its dense strands / the region's row
    lattice), ``period_m`` the spacing of its strand lattice - every pixel centre ``(x, y)``
    gets ``n(x, y) * axis`` with a unit-variance texture in the field's row frame
    ``u = x cos a + y sin a`` (along the rows), ``w = -x sin a + y cos a`` (across)::

        n = (s_1 sqrt(2) sin(2 pi w / P + 0.6 N(u / L, 0)) + s_2 N(u / L, w / (P / 2))
             + s_3 N(x / px, y / px)) / sqrt(s_1^2 + s_2^2 + s_3^2)

    ``N`` smooth value noise of unit variance hashed from *world* lattice coordinates (so a
    field crossing a tile seam, whose rows come from the region lattice, gets the same texture
    in both tiles), ``L = tillage_streak_m``, ``s_1, s_2, s_3`` the stripe, streak and grain
    shares of ``params``.  NaN outside the textured fields.
    """
    p = params or GrassParams()
    ids = np.asarray(field_ids)
    H, W = ids.shape
    out = np.full((H, W, 3), np.nan, np.float32)
    if not field_texture:
        return out
    px = float(abs(transform.a))
    s1, s2, s3 = p.tillage_stripes, p.tillage_streaks, p.tillage_grain
    norm = math.sqrt(s1 * s1 + s2 * s2 + s3 * s3) or 1.0
    L = float(p.tillage_streak_m)
    for fid, (axis, angle, period) in sorted(field_texture.items()):
        rr, cc = np.nonzero(ids == int(fid))
        if not len(rr):
            continue
        x = transform.c + (cc + 0.5) * transform.a + (rr + 0.5) * transform.b
        y = transform.f + (cc + 0.5) * transform.d + (rr + 0.5) * transform.e
        a = float(angle) if np.isfinite(angle) else 0.0
        P = max(float(period), 2 * px)
        u = x * math.cos(a) + y * math.sin(a)
        w = -x * math.sin(a) + y * math.cos(a)
        wiggle = _value_noise(u / L, np.zeros_like(u), seed + 1)
        n = (s1 * math.sqrt(2.0) * np.sin(2 * np.pi * w / P + 0.6 * wiggle)
             + s2 * _value_noise(u / L, w / (P / 2), seed + 2)
             + s3 * math.sqrt(12.0) * (_hash01(np.floor(x / px), np.floor(y / px), seed=seed + 3) - 0.5)) / norm
        out[rr, cc] = (n[:, None] * np.asarray(axis, np.float64)[None, :3]).astype(np.float32)
    return out


def field_row_angles(strands, kind: str = "dense") -> dict:
    """``{field_id: angle}``: the mean direction (CRS radians from east, mod pi) of each field's
    strands of ``kind``, length-weighted axial mean (angle doubling)."""
    if strands is None or len(strands) == 0:
        return {}
    sel = strands[strands["kind"] == kind] if "kind" in strands.columns else strands
    acc: dict[int, np.ndarray] = {}
    for fid, g in zip(sel["field_id"], sel.geometry):
        if g is None or g.is_empty:
            continue
        xy = np.asarray(g.coords, np.float64)
        d = np.diff(xy, axis=0)
        ln = np.hypot(d[:, 0], d[:, 1])
        th = 2 * np.arctan2(d[:, 1], d[:, 0])
        v = acc.setdefault(int(fid), np.zeros(2))
        v += [(ln * np.cos(th)).sum(), (ln * np.sin(th)).sum()]
    return {f: float(np.mod(0.5 * math.atan2(v[1], v[0]), math.pi)) for f, v in acc.items() if np.hypot(*v) > 0}


def tillage_fields(field_axes: dict, strands, default_period_m: float = 6.0) -> dict:
    """``{field_id: (axis, angle, period_m)}`` for :func:`tillage_texture`: each textured field's
    template texture ``axis`` (``matching.field_texture_axes``), the mean direction of its dense
    strands and their median spacing (``spacing_m``).  A field without strands (too small for
    rows) gets angle 0 (east) and ``default_period_m``."""
    angles = field_row_angles(strands)
    period: dict[int, float] = {}
    if strands is not None and len(strands) and "spacing_m" in strands.columns:
        d = strands[strands["kind"] == "dense"] if "kind" in strands.columns else strands
        for fid, grp in d.groupby("field_id")["spacing_m"]:
            period[int(fid)] = float(np.median(grp.to_numpy(np.float64)))
    return {int(f): (np.asarray(a, np.float64), angles.get(int(f), 0.0), period.get(int(f), default_period_m))
            for f, a in field_axes.items()}


#: bump when the ground colour model changes (Dagster code_version of grass_layer)
__all__ += ["field_base_colours", "tillage_texture", "field_row_angles", "tillage_fields"]
