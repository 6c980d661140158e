"""Water bodies: polygons with a flat surface height and a colour (an extension beyond the paper).

The paper's environment (section 6) has trees, roads and grassland; water is added by issue
21 item 4.  From the water layer (``layer_masks`` band ``water_id``,
:func:`farm_pipeline.segmentation.layers.with_water`) each water body becomes

* a polygon (CRS coordinates, simplified by ``simplify_m``),
* ``surface_m``: the height of its flat water surface, the terrain's local minimum along
  its shore -- robustly, the ``shore_percentile`` percentile of the DEM on a ring of width
  ``shore_ring_m`` just outside the body (a lake's level is set by its lowest shore; the
  minimum itself would follow one noisy DEM cell, a low percentile does not),
* ``red, green, blue``: its colour, the median image colour inside the body (the render
  draws the surface in it),
* ``area_m2`` and ``shore_px`` (the ring's size, how much evidence the level rests on).

The scene (:func:`farm_pipeline.scene.build.water_surfaces`) draws each body as a flat
polygon at ``surface_m``.
"""

from __future__ import annotations

import numpy as np
from pydantic import Field
from scipy import ndimage as ndi

from farm_pipeline.core.errors import InputError
from farm_pipeline.core.params_base import ParamsModel

__all__ = ["WaterBodyParams", "water_bodies", "shore_level", "SHORE_RING_M", "SHORE_PERCENTILE",
           "WATER_COLUMNS"]

#: default shore ring width (m) and DEM percentile on it that set a body's level (the
#: synthetic generator levels its water the same way, so its truth is this definition)
SHORE_RING_M = 1.0
SHORE_PERCENTILE = 5.0
WATER_COLUMNS = ["water_id", "area_m2", "surface_m", "shore_px", "red", "green", "blue", "anchored", "geometry"]


class WaterBodyParams(ParamsModel):
    """Parameters of the water bodies (see the module docstring)."""

    section = "water_bodies"

    shore_ring_m: float = Field(SHORE_RING_M, gt=0, description="shore ring width (m)")
    shore_percentile: float = Field(SHORE_PERCENTILE, ge=0, le=100, description="DEM percentile on the ring")
    simplify_m: float = Field(0.5, ge=0, description="Douglas-Peucker tolerance of the polygons (m)")


def shore_level(dem: np.ndarray, body: np.ndarray, dry: np.ndarray | None = None, *, ring_px: int = 2,
                percentile: float = SHORE_PERCENTILE) -> tuple[float, int]:
    """Water level of one body: the ``percentile`` of ``dem`` on the ``ring_px`` ring outside
    ``body`` (restricted to ``dry`` pixels and finite heights).  Returns ``(level, n_ring)``;
    with no ring pixel (a body filling the window) the level is the body's own low percentile."""
    import cv2

    m = np.asarray(body, bool)
    k = 2 * int(ring_px) + 1
    ring = cv2.dilate(m.astype(np.uint8), cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k))).astype(bool) & ~m
    z = np.asarray(dem, np.float64)
    ring &= np.isfinite(z)
    if dry is not None:
        ring &= np.asarray(dry, bool)
    if ring.any():
        return float(np.percentile(z[ring], percentile)), int(ring.sum())
    zz = z[m & np.isfinite(z)]
    return (float(np.percentile(zz, percentile)) if zz.size else float("nan")), 0


def water_bodies(water_ids: np.ndarray, dem: np.ndarray, rgb: np.ndarray, transform, crs, *,
                 params: WaterBodyParams | None = None, valid: np.ndarray | None = None, keep_in=None):
    """The water bodies of a tile as a GeoDataFrame (columns :data:`WATER_COLUMNS`).

    Parameters
    ----------
    water_ids : ndarray int (H, W)
        Water body ids (0 = dry), e.g. ``layer_masks`` band ``water_id``.
    dem : ndarray float (H, W)
        Elevation (metres) on the same grid.
    rgb : ndarray uint8 (H, W, 3)
        The image on the same grid (the water colour).
    transform : affine.Affine
        Pixel-corner transform of the grid; ``crs`` its CRS.
    params : WaterBodyParams, optional
    valid : ndarray bool (H, W), optional
        Data pixels (shore pixels outside are not used).
    keep_in : (x0, y0, x1, y1), optional
        Tile core bounds: only bodies that reach into the core are kept; ``anchored`` says
        whose representative point lies inside (each body is anchored in exactly one tile;
        the scene draws every kept body clipped to its tile, so a pond across a seam is whole).

    Returns
    -------
    GeoDataFrame

    Raises
    ------
    InputError
        Mismatched shapes.
    """
    import geopandas as gpd
    import rasterio.features
    import shapely
    from shapely.geometry import shape

    from farm_pipeline.core.geo import Bounds, pixel_size_of

    p = params or WaterBodyParams()
    ids = np.asarray(water_ids).astype(np.int32)
    z = np.asarray(dem, np.float32)
    img = np.asarray(rgb)
    for name, a in (("dem", z), ("rgb", img[..., 0] if img.ndim == 3 else img)):
        if a.shape != ids.shape:
            raise InputError(name, f"shape {a.shape} does not match water_id {ids.shape}")
    ok = np.ones(ids.shape, bool) if valid is None else np.asarray(valid, bool)
    ps = pixel_size_of(transform)
    ring_px = max(1, int(round(p.shore_ring_m / ps)))
    rows = []
    n = int(ids.max(initial=0))
    if n:
        polys: dict[int, list] = {}
        for geom, val in rasterio.features.shapes(ids, mask=ids > 0, connectivity=8, transform=transform):
            polys.setdefault(int(val), []).append(shape(geom))
        objs = ndi.find_objects(ids)
        for k in range(1, n + 1):
            sl = objs[k - 1]
            if sl is None or k not in polys:
                continue
            sl = tuple(slice(max(s.start - ring_px - 1, 0), s.stop + ring_px + 1) for s in sl)
            m = ids[sl] == k
            level, n_ring = shore_level(z[sl], m, dry=(ids[sl] == 0) & ok[sl], ring_px=ring_px,
                                        percentile=p.shore_percentile)
            col = np.median(img[sl][m][:, :3], axis=0) if img.ndim == 3 else np.full(3, np.nan)
            g = polys[k][0] if len(polys[k]) == 1 else shapely.union_all(polys[k])
            if p.simplify_m > 0:
                g = g.simplify(p.simplify_m, preserve_topology=True)
            rows.append((k, float(m.sum()) * ps * ps, level, n_ring, *(float(c) for c in col), True, g))
    df = gpd.GeoDataFrame(
        {c: [r[i] for r in rows] for i, c in enumerate(WATER_COLUMNS[:-1])},
        geometry=gpd.GeoSeries([r[-1] for r in rows], crs=crs), crs=crs)
    df = df.astype({"water_id": "int32", "area_m2": "float64", "surface_m": "float64", "shore_px": "int64",
                    "red": "float64", "green": "float64", "blue": "float64", "anchored": "bool"})
    if keep_in is not None and len(df):
        rp = shapely.point_on_surface(df.geometry.values)
        df["anchored"] = Bounds(*keep_in).contains(shapely.get_x(rp), shapely.get_y(rp))
        df = df[shapely.intersects(df.geometry.values, shapely.box(*keep_in))].reset_index(drop=True)
    return df
