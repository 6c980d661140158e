"""Farmsteads: building footprints with simple models and yards (issue 21 item 5, an extension
beyond the paper).

From the built-up layer (``layer_masks`` class 4 and band ``building_id``,
:func:`farm_pipeline.segmentation.layers.with_built`) each farmstead becomes

* one ``kind == "yard"`` row: a connected built-up area (gravel / paved ground) with its
  median image colour outside the buildings,
* one ``kind == "building"`` row per footprint with

  - ``shape``: ``gable`` where the footprint is nearly its minimum rotated rectangle
    (area / rectangle area at least ``rect_snap``; the footprint is then that rectangle and
    the ridge runs along its long side), ``round`` where it is round (
    its area over that of its smallest enclosing circle at least ``round_min_circularity``:
    a grain bin or silo with a conical roof), else ``flat`` (the footprint as found, a flat roof);
  - ``eave_m`` / ``height_m``: typical values, no DSM being read -- a gable's eave is
    ``eave_base_m + eave_per_width * short side`` (clipped to ``[eave_min_m, eave_max_m]``),
    its ridge ``0.5 * short side * tan(roof_pitch_deg)`` higher; a bin's eave is
    ``bin_height_per_diameter * diameter``, its cone ``0.45 * radius`` higher; a flat roof
    ``flat_height_m``;
  - ``red, green, blue``: the roof colour from the image inside the footprint (the median
    of its brighter half: the sunlit plane, as the scene lights the model itself).

Every row carries ``farmstead_id`` (its yard) and ``anchored`` (its representative point
lies in the tile core).  The scene (:func:`farm_pipeline.scene.build.building_meshes`)
extrudes the footprints and puts the roofs on.
"""

from __future__ import annotations

import math

import numpy as np
from pydantic import Field
from scipy import ndimage as ndi

from farm_pipeline.core.errors import InputError
from farm_pipeline.core.params_base import ParamsModel

__all__ = ["FarmsteadParams", "farmsteads", "FARMSTEAD_COLUMNS", "building_model"]

FARMSTEAD_COLUMNS = ["farmstead_id", "kind", "shape", "area_m2", "eave_m", "height_m", "ridge_deg",
                     "red", "green", "blue", "anchored", "geometry"]


class FarmsteadParams(ParamsModel):
    """Parameters of the farmstead models (see the module docstring)."""

    section = "farmsteads"

    rect_snap: float = Field(0.85, ge=0, le=1, description="footprint / rotated rectangle area: a gable")
    round_min_circularity: float = Field(0.8, ge=0, le=1, description="A / (pi R^2), R the smallest enclosing "
                                                                      "circle's radius, at least: a round bin")
    eave_base_m: float = Field(2.5, ge=0, description="gable eave height: base (m) ...")
    eave_per_width: float = Field(0.15, ge=0, description="... plus this times the short side")
    eave_min_m: float = Field(3.0, ge=0)
    eave_max_m: float = Field(7.0, ge=0)
    roof_pitch_deg: float = Field(25.0, ge=0, lt=80, description="gable roof pitch (degrees)")
    bin_height_per_diameter: float = Field(0.9, gt=0, description="bin eave = this x diameter")
    flat_height_m: float = Field(4.0, gt=0, description="height of a flat-roofed building (m)")
    simplify_m: float = Field(0.5, ge=0, description="Douglas-Peucker tolerance of the outlines (m)")


def building_model(poly, p: FarmsteadParams | None = None):
    """``(shape, footprint, eave_m, height_m, ridge_deg)`` of one footprint polygon (CRS metres).

    ``ridge_deg`` is the ridge direction (degrees from +x towards +y) of a gable, NaN otherwise."""
    import shapely

    p = p or FarmsteadParams()
    area = float(poly.area)
    circ = area / max(math.pi * float(shapely.minimum_bounding_radius(poly)) ** 2, 1e-9)
    mrr = shapely.minimum_rotated_rectangle(poly)
    c = np.asarray(mrr.exterior.coords)[:4]
    e1, e2 = c[1] - c[0], c[2] - c[1]
    l1, l2 = float(np.hypot(*e1)), float(np.hypot(*e2))
    long_e = e1 if l1 >= l2 else e2
    short = min(l1, l2)
    if circ >= p.round_min_circularity and max(l1, l2) <= 1.3 * max(short, 1e-9):
        rad = math.sqrt(area / math.pi)
        fp = poly.centroid.buffer(rad, 16)
        eave = p.bin_height_per_diameter * 2 * rad
        return "round", fp, eave, eave + 0.45 * rad, float("nan")
    if area / max(float(mrr.area), 1e-9) >= p.rect_snap:
        eave = float(np.clip(p.eave_base_m + p.eave_per_width * short, p.eave_min_m, p.eave_max_m))
        rise = 0.5 * short * math.tan(math.radians(p.roof_pitch_deg))
        ang = math.degrees(math.atan2(long_e[1], long_e[0])) % 180.0
        return "gable", mrr, eave, eave + rise, ang
    return "flat", poly, p.flat_height_m, p.flat_height_m, float("nan")


def _roof_colour(px: np.ndarray, ground=None) -> np.ndarray:
    """Roof colour of the pixels inside a footprint: of its brighter half (the sunlit roof
    plane; the scene lights the model itself, so the shaded plane's colour would darken it
    twice), the median of the half most unlike the yard's colour ``ground`` (a footprint's
    edge pixels mix in yard)."""
    px = px.astype(np.float64)
    lum = px @ np.array([0.299, 0.587, 0.114])
    lit = px[lum >= np.median(lum)]
    px = lit if len(lit) else px
    if ground is not None and np.isfinite(ground).all() and len(px) >= 4:
        d = np.abs(px - np.asarray(ground, np.float64)).sum(1)
        px = px[d >= np.median(d)]
    return np.median(px, axis=0)


def farmsteads(class_map: np.ndarray, building_ids: np.ndarray, rgb: np.ndarray, transform, crs, *,
               params: FarmsteadParams | None = None, valid: np.ndarray | None = None, keep_in=None,
               built_class: int = 4):
    """The farmsteads of a tile as a GeoDataFrame (columns :data:`FARMSTEAD_COLUMNS`).

    Parameters
    ----------
    class_map, building_ids : ndarray (H, W)
        ``layer_masks`` bands ``class`` (built-up = ``built_class``) and ``building_id``.
    rgb : ndarray uint8 (H, W, 3)
        The image on the same grid (roof and yard colours).
    transform, crs
        Pixel-corner transform of the grid and its CRS.
    params : FarmsteadParams, optional
    valid : ndarray bool (H, W), optional
    keep_in : (x0, y0, x1, y1), optional
        Tile core bounds: only rows reaching into the core are kept; ``anchored`` says whose
        representative point lies inside (each object is anchored in exactly one tile).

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

    p = params or FarmsteadParams()
    cls = np.asarray(class_map)
    bid = np.asarray(building_ids).astype(np.int32)
    img = np.asarray(rgb)
    for name, a in (("building_id", bid), ("rgb", img[..., 0] if img.ndim == 3 else img)):
        if a.shape != cls.shape:
            raise InputError(name, f"shape {a.shape} does not match the class band {cls.shape}")
    ok = np.ones(cls.shape, bool) if valid is None else np.asarray(valid, bool)
    ps = pixel_size_of(transform)
    built = (cls == built_class) & ok
    yard_ids, n_yards = ndi.label(built, structure=np.ones((3, 3), bool))
    rows = []

    def polys_of(ids):
        out: dict[int, list] = {}
        if (ids > 0).any():
            for geom, val in rasterio.features.shapes(ids.astype(np.int32), mask=ids > 0, connectivity=8,
                                                      transform=transform):
                out.setdefault(int(val), []).append(shape(geom))
        return {k: (v[0] if len(v) == 1 else shapely.union_all(v)) for k, v in out.items()}

    ypolys = polys_of(yard_ids)
    yard_rgb = {}
    for k in range(1, n_yards + 1):
        if k not in ypolys:
            continue
        m = (yard_ids == k) & (bid == 0)
        col = np.median(img[m][:, :3], axis=0) if m.any() else np.full(3, np.nan)
        yard_rgb[k] = col
        g = ypolys[k].simplify(p.simplify_m, preserve_topology=True) if p.simplify_m > 0 else ypolys[k]
        rows.append(dict(farmstead_id=k, kind="yard", shape="flat", area_m2=float((yard_ids == k).sum()) * ps * ps,
                         eave_m=0.0, height_m=0.0, ridge_deg=float("nan"), red=float(col[0]), green=float(col[1]),
                         blue=float(col[2]), anchored=True, geometry=g))
    bpolys = polys_of(np.where(built, bid, 0))
    objs = ndi.find_objects(np.where(built, bid, 0))
    for k in sorted(bpolys):
        sl = objs[k - 1]
        m = bid[sl] == k
        fy = np.bincount(yard_ids[sl][m].ravel()).argmax() if m.any() else 0
        col = _roof_colour(img[sl][m][:, :3], yard_rgb.get(int(fy)))
        g = bpolys[k]
        if p.simplify_m > 0:
            g = g.simplify(p.simplify_m, preserve_topology=True)
        if not g.is_valid:
            g = shapely.make_valid(g)
        if g.geom_type != "Polygon":  # a pixel outline pinched at a corner: its largest part
            parts = [q for q in shapely.get_parts(g) if q.geom_type == "Polygon"]
            if not parts:
                continue
            g = max(parts, key=lambda q: q.area)
        shp, fp, eave, height, ridge = building_model(g, p)
        rows.append(dict(farmstead_id=int(fy), kind="building", shape=shp, area_m2=float(fp.area), eave_m=float(eave),
                         height_m=float(height), ridge_deg=float(ridge), red=float(col[0]), green=float(col[1]),
                         blue=float(col[2]), anchored=True, geometry=fp))
    df = gpd.GeoDataFrame({c: [r[c] for r in rows] for c in FARMSTEAD_COLUMNS[:-1]},
                          geometry=gpd.GeoSeries([r["geometry"] for r in rows], crs=crs), crs=crs)
    df = df.astype({"farmstead_id": "int32", "kind": object, "shape": object, "area_m2": "float64",
                    "eave_m": "float64", "height_m": "float64", "ridge_deg": "float64", "red": "float64",
                    "green": "float64", "blue": "float64", "anchored": "bool"})
    if keep_in is not None and len(df):
        rp = shapely.point_on_surface(df.geometry.values)
        df["anchored"] = Bounds(*keep_in).contains(shapely.get_x(rp), shapely.get_y(rp))
        df = df[shapely.intersects(df.geometry.values, shapely.box(*keep_in))].reset_index(drop=True)
    return df
