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

from typing import Annotated

import cv2
import numpy as np
from pydantic import Field

from farm_pipeline.core.errors import InputError
from farm_pipeline.core.geo import check_rgb
from farm_pipeline.core.params_base import ParamsModel

__all__ = ["GrassParams", "ground_colour", "grass_mask", "CLASS_BACKGROUND", "CLASS_FIELD", "CLASS_TREE",
           "CLASS_WATER"]

from farm_pipeline.segmentation.layers import CLASS_BACKGROUND, CLASS_FIELD, CLASS_TREE, CLASS_WATER  # noqa: E402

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


def grass_mask(class_map: np.ndarray, road_mask: np.ndarray | None = None) -> np.ndarray:
    """Grassland pixels: background (class 0) minus the roads (section 3)."""
    m = np.asarray(class_map) == CLASS_BACKGROUND
    if road_mask is not None:
        m &= ~np.asarray(road_mask, bool)
    return m


def ground_colour(rgb: np.ndarray, class_map: np.ndarray, pixel_size: float,
                  params: GrassParams | None = None, road_mask: np.ndarray | None = None,
                  valid: np.ndarray | None = None, field_base: np.ndarray | None = None,
                  grass_reference=None) -> np.ndarray:
    """Ground colour raster ``(H, W, 3)`` uint8 of a tile (projection intensity, section 3).

    Parameters
    ----------
    rgb : ndarray uint8 (H, W, 3)
        Satellite image of the tile.
    class_map : ndarray (H, W)
        0 background, 1 field, 2 tree, 3 water (``layer_masks`` band ``class``); under water
        the ground is the (blurred) image colour, seen through the water surface of the
        scene.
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
    bad = ~np.isin(cls, (CLASS_BACKGROUND, CLASS_FIELD, CLASS_TREE, CLASS_WATER))
    if bad.any():
        raise InputError("class_map", f"unknown class values {np.unique(cls[bad])[:5].tolist()} "
                                      "(expected 0 background, 1 field, 2 tree, 3 water)")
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
    wet = (cls == CLASS_WATER) & ok
    if wet.any():
        out[wet] = img[wet]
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


#: bump when the ground colour model changes (Dagster code_version of grass_layer)
__all__ += ["field_base_colours"]
