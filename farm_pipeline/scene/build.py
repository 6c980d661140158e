"""Tile scenes as binary glTF 2.0 with GPU instancing, and the region as OGC 3D Tiles 1.1.

This assembles the procedural farm scene of the paper (sec. 3 overview, sec. 5.3 crop
models placed along strands, sec. 6.1 trees, sec. 6.2 roads; the paper builds it in
Unreal Engine 5, sec. 8) into open formats:

* one **binary glTF 2.0** per tile (:func:`build_tile_scene`): the terrain mesh of
  :mod:`farm_pipeline.scene.terrain` with a ground colour texture (grass layer; a soil colour
  under fields), road ribbons draped on the terrain (:func:`road_ribbons`), and every
  crop and tree as an instance of a shared model of :mod:`farm_pipeline.scene.plants` through
  ``EXT_mesh_gpu_instancing`` (one mesh per model; per-instance ``TRANSLATION``,
  ``ROTATION`` (unit quaternion from the yaw, normalised int16), ``SCALE``).  Instance
  buffers are built vectorised from the instance tables (no Python object per plant) and
  split into nodes of at most ``max_instances_per_node``.
* the **local frame** of a tile is glTF's: metres, ``x`` east, ``y`` up, ``z`` south, from
  the tile origin ``(x0, y0, 0)`` (south-west corner of the core bounds, height 0), so
  ``y`` is the absolute elevation.  The origin, CRS and bounds are recorded in the root
  node's ``extras.farm_scene`` and in :class:`TileScene`.
* one **3D Tiles 1.1** ``tileset.json`` per region (:func:`region_tileset`): a quadtree
  over the tile grid whose leaves hold the tiles' glb files, box bounding volumes,
  geometric error decreasing with depth, and transforms placing the region on the globe
  (root: east-north-up frame at the region origin; leaves: the local linearisation of the
  imagery CRS at each tile origin, computed with pyproj).

The glb bytes are deterministic: no timestamps, JSON with sorted keys, PNG textures.
"""

from __future__ import annotations

import json
import math
import struct
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from farm_pipeline import __version__
from farm_pipeline.core.croptable import builtin_crop_table
from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.core.geo import Bounds, GeoRaster, world_to_pixel
from farm_pipeline.scene.plants import assign_crop_models, assign_tree_models, get_model, tree_tint
from farm_pipeline.core.seeding import rng
from farm_pipeline.io.gltf import _ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER, _FLOAT, _SHORT, _UBYTE, _UINT, _USHORT  # noqa: F401
from farm_pipeline.io.gltf import Gltf as _Gltf, accessor_array, crs_text as _crs_text, read_glb, write_glb
from farm_pipeline.io.tiles3d import DEFAULT_LONLAT, combine_tilesets, enu_to_ecef_matrix, region_tileset  # noqa: F401 - re-exported
from farm_pipeline.scene.terrain import TerrainMesh, terrain_height

__all__ = [
    "InstanceGroup",
    "RoadMesh",
    "TileScene",
    "yaw_to_quaternion",
    "crop_instance_groups",
    "tree_instance_groups",
    "road_ribbons",
    "water_surfaces",
    "WATER_FALLBACK_COLOUR",
    "ground_texture",
    "build_tile_scene",
    "write_glb",
    "read_glb",
    "accessor_array",
    "glb_instance_counts",
    "region_tileset",
    "combine_tilesets",
    "enu_to_ecef_matrix",
    "DEFAULT_LONLAT",
    "MAX_CROWN_RADIUS_M",
    "row_instances_for_fields",
]


#: trees' crown radii are clipped to this, so contents overhang their tile by less than the
#: tileset's default horizontal margin
MAX_CROWN_RADIUS_M = 25.0

_ROAD_ASPHALT = (0.33, 0.33, 0.33)
_ROAD_GRAVEL = (0.62, 0.57, 0.47)
_ROAD_EARTH = (0.55, 0.42, 0.29)
#: ribbon colour (sRGB 0-1) of each road surface class (road_edges ``surface``)
ROAD_SURFACE_COLOURS = {"paved": _ROAD_ASPHALT, "gravel": _ROAD_GRAVEL, "earth": _ROAD_EARTH}
_GRASS_DEFAULT = (96, 128, 64)
_SOIL_DEFAULT = (118, 96, 74)


# ----------------------------------------------------------------------------- instances


@dataclass(frozen=True)
class InstanceGroup:
    """The instances of one model in a tile (local glTF frame).

    Attributes
    ----------
    model_id : str
    translation : ndarray (N, 3) float32
        Local position (x east, y up, z south), base of the model on the terrain.
    rotation : ndarray (N, 4) float32
        Unit quaternions ``(x, y, z, w)``.
    scale : ndarray (N, 3) float32
    features : dict, optional
        Per-instance properties (name -> array of N) written as ``EXT_instance_features`` +
        ``EXT_structural_metadata`` (:data:`FEATURE_CLASSES`).
    """

    model_id: str
    translation: np.ndarray
    rotation: np.ndarray
    scale: np.ndarray
    features: dict | None = None
    #: per-instance linear-RGB colour multiplier (N, 3) float32 (trees: the crown colour from
    #: the image, :func:`plants.tree_tint`), written as the ``_COLOR_0`` instancing attribute
    #: (the per-instance colour of EXT_mesh_gpu_instancing that three.js reads as
    #: ``InstancedMesh.instanceColor``, a linear multiplier of the material colour)
    tint: np.ndarray | None = None

    def __len__(self) -> int:
        return int(len(self.translation))


def yaw_to_quaternion(yaw) -> np.ndarray:
    """Quaternions ``(N, 4)`` (x, y, z, w) turning a model's +x towards ``yaw``.

    ``yaw`` is in radians in map (CRS) space, counter-clockwise from east (+x) towards
    north (+y), as written by the crop-layout stage (``fields.crops``).  In glTF's frame
    (x east, y up, z south) that is a rotation of ``yaw`` about +y.

    >>> q = yaw_to_quaternion([np.pi / 2])[0]   # +x turned to the north (-z)
    >>> bool(np.allclose(q, [0, np.sqrt(0.5), 0, np.sqrt(0.5)]))
    True
    """
    yaw = np.asarray(yaw, dtype=np.float64).reshape(-1)
    q = np.zeros((len(yaw), 4), dtype=np.float64)
    q[:, 1] = np.sin(yaw / 2.0)
    q[:, 3] = np.cos(yaw / 2.0)
    return q


def _points_xy(gdf, name: str) -> tuple[np.ndarray, np.ndarray]:
    if "geometry" in getattr(gdf, "columns", ()):
        import shapely

        geom = np.asarray(gdf.geometry.values if hasattr(gdf.geometry, "values") else gdf["geometry"])
        return shapely.get_x(geom).astype(np.float64), shapely.get_y(geom).astype(np.float64)
    if {"x", "y"} <= set(getattr(gdf, "columns", ())):
        return np.asarray(gdf["x"], dtype=np.float64), np.asarray(gdf["y"], dtype=np.float64)
    raise InputError(name, "needs a point 'geometry' column or 'x' and 'y' columns")


def _column(df, name: str, default, n: int) -> np.ndarray:
    if name in getattr(df, "columns", ()):
        a = np.asarray(df[name], dtype=np.float64)
        return np.where(np.isfinite(a), a, default)
    return np.full(n, default, dtype=np.float64)


def _in_core(x, y, bounds) -> np.ndarray:
    """Anchors owned by the tile core: :meth:`geo.Bounds.contains`, the convention of
    ``tiles.Tile.core_contains`` and of every stage's core filter."""
    return Bounds(*bounds).contains(x, y) & np.isfinite(x) & np.isfinite(y)


def _groups(codes, ids, x, y, z, origin, rot, scale, features=None, tint=None) -> list[InstanceGroup]:
    """Split instance arrays by model code (stable order) into InstanceGroups."""
    ox, oy, oz = origin
    out = []
    order = np.argsort(codes, kind="stable")
    sc = codes[order]
    starts = np.searchsorted(sc, np.arange(len(ids)), side="left")
    ends = np.searchsorted(sc, np.arange(len(ids)), side="right")
    for k, mid in enumerate(ids):
        sel = order[starts[k] : ends[k]]
        if len(sel) == 0:
            continue
        t = np.empty((len(sel), 3), dtype=np.float32)
        t[:, 0] = x[sel] - ox
        t[:, 1] = z[sel] - oz
        t[:, 2] = -(y[sel] - oy)
        feats = {k: np.asarray(v)[sel] for k, v in features.items()} if features else None
        out.append(InstanceGroup(mid, t, rot[sel].astype(np.float32), scale[sel].astype(np.float32), feats,
                                 None if tint is None else np.asarray(tint, np.float32)[sel]))
    return out


def crop_instance_groups(crop_instances, terrain: TerrainMesh, origin, bounds=None, crops=None) -> list[InstanceGroup]:
    """Instance groups of the crop plants of a tile (sec. 5.3).

    Parameters
    ----------
    crop_instances : GeoDataFrame or DataFrame
        Points (``geometry`` or ``x``, ``y`` in the terrain CRS) with columns ``crop``,
        ``vitality`` (default 0.5), optional ``stage``, ``model_id`` (overrides the model
        choice of :func:`plants.assign_crop_models`), ``yaw`` (radians, counter-clockwise
        from east, default 0), ``height_m`` (where finite the model is scaled uniformly
        to this height) and else ``scale`` (uniform, default 1).
    terrain : TerrainMesh
        Gives every plant its height.
    origin : tuple
        Local frame origin ``(ox, oy, oz)`` in CRS coordinates.
    bounds : tuple, optional
        Keep only anchors in ``[x0, x1) x (y0, y1]`` (default: the terrain bounds).
    crops : dict of CropParams, optional
        The crop table (stages and model family per crop; default: the built-in registry).
    """
    if crop_instances is None or len(crop_instances) == 0:
        return []
    x, y = _points_xy(crop_instances, "crop_instances")
    keep = _in_core(x, y, bounds or terrain.bounds)
    n = len(x)
    if "model_id" in crop_instances.columns and crop_instances["model_id"].notna().all():
        import pandas as pd

        codes, ids = pd.factorize(crop_instances["model_id"].astype(str), sort=True)
        ids = [str(i) for i in ids]
        for i in ids:
            get_model(i, crops)  # validates
        codes = codes.astype(np.int32)
    else:
        if "crop" not in crop_instances.columns:
            raise InputError("crop_instances", "needs a 'crop' column (or 'model_id')")
        stage = crop_instances["stage"].to_numpy(dtype=np.float64, na_value=np.nan) if "stage" in crop_instances.columns else None
        codes, ids = assign_crop_models(crop_instances["crop"].to_numpy(), _column(crop_instances, "vitality", 0.5, n), stage,
                                        crops)
    keep &= codes >= 0
    idx = np.flatnonzero(keep)
    x, y, codes = x[idx], y[idx], codes[idx]
    z = terrain_height(terrain, x, y)
    rot = yaw_to_quaternion(_column(crop_instances, "yaw", 0.0, n)[idx])
    s = _column(crop_instances, "scale", 1.0, n)[idx]
    if "height_m" in crop_instances.columns:
        hm = _column(crop_instances, "height_m", np.nan, n)[idx]
        nominal = np.array([get_model(i, crops).nominal_height for i in ids]) if ids else np.ones(1)
        s = np.where(np.isfinite(hm) & (hm > 0), hm / nominal[codes], s)
    s = np.clip(s, 1e-3, 1e3)
    stage_v = (crop_instances["stage"].to_numpy(dtype=np.float64, na_value=np.nan)[idx]
               if "stage" in crop_instances.columns else np.full(len(idx), np.nan))
    crop_v = (crop_instances["crop"].astype(str).to_numpy()[idx] if "crop" in crop_instances.columns
              else np.asarray(ids, dtype=object)[codes])
    feats = {"field_id": _column(crop_instances, "field_id", -1, n)[idx].astype(np.int32),
             "crop": crop_v,
             "growth_stage": np.where(np.isfinite(stage_v), stage_v, -1.0).astype(np.float32),
             "vitality": _column(crop_instances, "vitality", 0.5, n)[idx].astype(np.float32)}
    return _groups(codes, ids, x, y, z, origin, rot, np.repeat(s[:, None], 3, axis=1), feats)


def tree_instance_groups(tree_points, terrain: TerrainMesh, origin, bounds=None, *, seed: int = 0,
                         tile_key: str = "") -> list[InstanceGroup]:
    """Instance groups of the trees of a tile (sec. 6.1).

    Columns: ``crown_radius`` or ``crown_radius_m`` (default 3 m), ``height`` or
    ``height_m`` (default 8 m), optional ``species`` (mapped to crown shapes) and ``yaw``.
    The model's nominal size is scaled to the tree's crown radius (x, z) and height (y).
    Yaw and the shape of trees of unknown species come from
    ``seeding.rng(seed, tile_key, "trees")`` (deterministic per tile).
    """
    if tree_points is None or len(tree_points) == 0:
        return []
    x, y = _points_xy(tree_points, "tree_points")
    n = len(x)
    cols = tree_points.columns
    r = _column(tree_points, "crown_radius" if "crown_radius" in cols else "crown_radius_m", 3.0, n)
    h = _column(tree_points, "height" if "height" in cols else "height_m", 8.0, n)
    r = np.clip(r, 0.2, MAX_CROWN_RADIUS_M)
    h = np.clip(h, 0.5, 120.0)
    g = rng(seed, tile_key, "trees")
    shape_seed = g.integers(0, 1 << 30, n)
    yaw = _column(tree_points, "yaw", np.nan, n)
    rand_yaw = g.uniform(0.0, 2 * np.pi, n)
    yaw = np.where(np.isfinite(yaw), yaw, rand_yaw)
    species = tree_points["species"].astype(str).to_numpy() if "species" in cols else None
    foliage = tree_points["leaf"].astype(str).to_numpy() if "leaf" in cols else None
    codes, ids = assign_tree_models(h, species, shape_seed, foliage)
    crown = (np.column_stack([_column(tree_points, c, np.nan, n) for c in ("crown_r", "crown_g", "crown_b")])
             if "crown_r" in cols else np.full((n, 3), np.nan))
    keep = np.flatnonzero(_in_core(x, y, bounds or terrain.bounds))
    x, y, codes, r, h, yaw, crown = x[keep], y[keep], codes[keep], r[keep], h[keep], yaw[keep], crown[keep]
    tint = tree_tint(np.asarray(ids, dtype=object)[codes] if ids else np.zeros(0, object), crown)
    z = terrain_height(terrain, x, y)
    nom_h = np.array([get_model(i).nominal_height for i in ids]) if ids else np.ones(1)
    nom_r = np.array([get_model(i).nominal_radius for i in ids]) if ids else np.ones(1)
    scale = np.column_stack([r / nom_r[codes], h / nom_h[codes], r / nom_r[codes]])
    sp = (species[keep] if species is not None else np.full(len(keep), "unknown", dtype=object))
    feats = {"species": np.array([str(v) if v not in ("", "nan", "None") else "unknown" for v in sp], dtype=object),
             "height_m": h.astype(np.float32)}
    return _groups(codes, ids, x, y, z, origin, yaw_to_quaternion(yaw), scale, feats, tint)


# ----------------------------------------------------------------------------- roads


@dataclass(frozen=True)
class RoadMesh:
    """Road ribbons in world coordinates: positions (V, 3) float64, colours (V, 4) uint8 linear, triangles (T, 3)."""

    positions: np.ndarray
    colors: np.ndarray
    triangles: np.ndarray


def _srgb8_to_linear8(rgb) -> np.ndarray:
    c = np.asarray(rgb, dtype=np.float64)
    lin = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    return np.round(lin * 255).astype(np.uint8)


def road_ribbons(road_edges, terrain: TerrainMesh, bounds=None, *, step_m: float | None = None,
                 lift_m: float = 0.06, default_width_m: float = 4.0) -> RoadMesh:
    """Ribbon meshes along road centrelines, draped on the terrain (sec. 6.2).

    Each LineString (clipped to ``bounds``) is densified every ``step_m`` (default the
    terrain lattice spacing), offset to both sides by half its ``width_m`` along the
    normal of the smoothed tangent, with cross-section points every ``step_m`` so the
    ribbon follows the piecewise-linear ground; every vertex gets the terrain height plus
    ``lift_m``.  The colour follows the edge's ``surface`` (:data:`ROAD_SURFACE_COLOURS`:
    paved asphalt grey, gravel light grey-beige, earth brown); an edge without one (older
    artifacts) is asphalt when 6 m or wider, else gravel.
    """
    import shapely

    empty = RoadMesh(np.zeros((0, 3)), np.zeros((0, 4), np.uint8), np.zeros((0, 3), np.uint32))
    if road_edges is None or len(road_edges) == 0:
        return empty
    if "geometry" not in road_edges.columns:
        raise InputError("road_edges", "needs a LineString 'geometry' column")
    x0, y0, x1, y1 = bounds or terrain.bounds
    if step_m is None:
        step_m = (terrain.bounds[2] - terrain.bounds[0]) / terrain.cells
    step_m = float(step_m)
    if not step_m > 0:
        raise ConfigError("step_m", f"must be > 0, got {step_m}")
    widths = _column(road_edges, "width_m", default_width_m, len(road_edges))
    surfaces = (list(road_edges["surface"]) if "surface" in road_edges.columns else [None] * len(road_edges))
    geoms = shapely.clip_by_rect(np.asarray(road_edges.geometry.values), x0, y0, x1, y1)
    pos, col, tri = [], [], []
    nv = 0
    for g, w, sf in zip(geoms, widths, surfaces):
        if g is None or g.is_empty:
            continue
        for part in shapely.get_parts(g):
            if part.geom_type != "LineString" or part.length < 1e-6:
                continue
            c = shapely.get_coordinates(shapely.segmentize(part, step_m))
            keep = np.r_[True, np.linalg.norm(np.diff(c, axis=0), axis=1) > 1e-9]
            c = c[keep]
            if len(c) < 2:
                continue
            tan = np.gradient(c, axis=0)
            tan /= np.maximum(np.linalg.norm(tan, axis=1, keepdims=True), 1e-12)
            nrm = np.column_stack([-tan[:, 1], tan[:, 0]])
            w = float(max(w, 0.5))
            lat = np.linspace(-w / 2, w / 2, max(2, int(math.ceil(w / step_m)) + 1))
            p = c[:, None, :] + lat[None, :, None] * nrm[:, None, :]  # (K, L, 2)
            k, l_ = p.shape[:2]
            px, py = p[..., 0].ravel(), p[..., 1].ravel()
            pz = terrain_height(terrain, px, py) + lift_m
            pos.append(np.column_stack([px, py, pz]))
            base = np.asarray(ROAD_SURFACE_COLOURS.get(sf) if isinstance(sf, str) and sf in ROAD_SURFACE_COLOURS
                              else (_ROAD_ASPHALT if w >= 6.0 else _ROAD_GRAVEL))
            # lighter shoulders, darker centre line of wear
            shade = 1.0 + 0.12 * (np.abs(lat) / (w / 2)) ** 2
            cc = np.clip(base[None, :] * shade[:, None], 0, 1)
            cc = np.broadcast_to(cc[None], (k, l_, 3)).reshape(-1, 3)
            col.append(np.column_stack([_srgb8_to_linear8(cc), np.full(len(cc), 255, np.uint8)]))
            ii, jj = np.meshgrid(np.arange(k - 1), np.arange(l_ - 1), indexing="ij")
            a = (ii * l_ + jj).ravel()
            quads = np.stack([a, a + l_, a + l_ + 1, a + 1], axis=1) + nv
            t = np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
            tri.append(t)
            nv += k * l_
    if not pos:
        return empty
    positions = np.concatenate(pos)
    triangles = _facing_up(positions, np.concatenate(tri).astype(np.uint32), drop_degenerate=True)
    return RoadMesh(positions, np.concatenate(col), triangles)


def _facing_up(positions: np.ndarray, triangles: np.ndarray, *, drop_degenerate: bool = False) -> np.ndarray:
    """``triangles`` wound counter-clockwise seen from above (optionally without zero-area ones)."""
    pp = positions[triangles]
    area = (pp[:, 1, 0] - pp[:, 0, 0]) * (pp[:, 2, 1] - pp[:, 0, 1]) - (pp[:, 2, 0] - pp[:, 0, 0]) * (pp[:, 1, 1] - pp[:, 0, 1])
    if drop_degenerate:
        keep = np.abs(area) > 1e-9
        triangles, area = triangles[keep], area[keep]
    flip = area < 0
    triangles[flip] = triangles[flip][:, [0, 2, 1]]
    return triangles


#: water colour (sRGB 0..1) of a body without a measured colour
WATER_FALLBACK_COLOUR = (0.16, 0.24, 0.27)


def water_surfaces(water_bodies, terrain: TerrainMesh, bounds=None, *, lift_m: float = 0.1,
                   max_edge_m: float | None = None) -> RoadMesh:
    """Flat water surfaces (an extension beyond the paper): each water body polygon,
    clipped to ``bounds`` (default the terrain's), triangulated (constrained Delaunay, edges
    densified to ``max_edge_m``, default the terrain lattice spacing) at its ``surface_m``
    plus ``lift_m`` (above the terrain mesh's simplification error over hydro-flattened
    water), coloured with the body's ``red, green, blue`` (the image colour,
    :func:`farm_pipeline.environment.water.water_bodies`).  Same mesh type as the roads."""
    import shapely

    empty = RoadMesh(np.zeros((0, 3)), np.zeros((0, 4), np.uint8), np.zeros((0, 3), np.uint32))
    if water_bodies is None or len(water_bodies) == 0:
        return empty
    for c in ("geometry", "surface_m"):
        if c not in water_bodies.columns:
            raise InputError("water_bodies", f"needs a {c!r} column")
    x0, y0, x1, y1 = bounds or terrain.bounds
    step = float(max_edge_m or (terrain.bounds[2] - terrain.bounds[0]) / terrain.cells)
    geoms = shapely.clip_by_rect(np.asarray(water_bodies.geometry.values), x0, y0, x1, y1)
    levels = water_bodies["surface_m"].to_numpy(np.float64)
    has_col = {"red", "green", "blue"} <= set(water_bodies.columns)
    cols = (water_bodies[["red", "green", "blue"]].to_numpy(np.float64) / 255.0 if has_col
            else np.tile(WATER_FALLBACK_COLOUR, (len(water_bodies), 1)))
    pos, col, tri = [], [], []
    nv = 0
    for g, z, c in zip(geoms, levels, cols):
        if g is None or g.is_empty or not np.isfinite(z):
            continue
        c = np.where(np.isfinite(c), c, WATER_FALLBACK_COLOUR)
        g = shapely.segmentize(g.buffer(0), step)
        tris = shapely.get_parts(shapely.constrained_delaunay_triangles(g))
        if not len(tris):
            continue
        xy = shapely.get_coordinates(tris).reshape(-1, 4, 2)[:, :3]  # closed rings: drop the repeat
        k = len(xy)
        pos.append(np.column_stack([xy.reshape(-1, 2), np.full(3 * k, z + lift_m)]))
        rgba = np.r_[_srgb8_to_linear8(np.clip(c, 0, 1)), 255].astype(np.uint8)
        col.append(np.tile(rgba, (3 * k, 1)))
        tri.append(nv + np.arange(3 * k, dtype=np.int64).reshape(-1, 3))
        nv += 3 * k
    if not pos:
        return empty
    positions = np.concatenate(pos)
    triangles = _facing_up(positions, np.concatenate(tri).astype(np.uint32))
    return RoadMesh(positions, np.concatenate(col), triangles)


# ----------------------------------------------------------------------------- ground texture


def ground_texture(ground: GeoRaster | None, bounds, *, max_px: int = 1024, soil_polygons=None,
                   soil_rgb=_SOIL_DEFAULT, grass_rgb=_GRASS_DEFAULT) -> np.ndarray:
    """The ground colour of a tile as an ``(H, W, 3)`` uint8 sRGB image covering ``bounds``.

    ``ground`` (the grass layer) is resampled to at most ``max_px`` pixels a side; areas
    it does not cover get ``grass_rgb``.  ``soil_polygons`` (field polygons) are painted
    with ``soil_rgb``: under fields only the plant models carry the crop's look.
    """
    import cv2

    x0, y0, x1, y1 = bounds
    if ground is not None:
        if ground.data.shape[0] < 3:
            raise InputError("grass_layer", f"needs 3 colour bands, got {ground.data.shape[0]}")
        px = ground.pixel_size
    else:
        px = (x1 - x0) / 256
    w = int(min(max_px, max(8, round((x1 - x0) / px))))
    h = int(min(max_px, max(8, round((y1 - y0) / px * w / max((x1 - x0) / px, 1)))))
    tex = np.empty((h, w, 3), dtype=np.uint8)
    tex[:] = np.asarray(grass_rgb, dtype=np.uint8)
    if ground is not None:
        c0, r0 = world_to_pixel(ground.transform, x0, y1)
        c1, r1 = world_to_pixel(ground.transform, x1, y0)
        # source pixel window -> destination texture (inverse map for warpAffine)
        sx = (float(c1) - float(c0)) / w
        sy = (float(r1) - float(r0)) / h
        m = np.array([[sx, 0.0, float(c0) + 0.5 * sx - 0.5], [0.0, sy, float(r0) + 0.5 * sy - 0.5]])
        src = ground.rgb()
        if sx > 1.5 or sy > 1.5:  # downscaling: prefilter to avoid aliasing
            k = int(2 * round(max(sx, sy) / 2) + 1)
            src = cv2.GaussianBlur(src, (k, k), 0)
        tex = cv2.warpAffine(src, m, (w, h), flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP,
                             borderMode=cv2.BORDER_CONSTANT, borderValue=tuple(int(v) for v in grass_rgb))
        if ground.valid is not None:
            vm = cv2.warpAffine(ground.valid.astype(np.uint8), m, (w, h), flags=cv2.INTER_NEAREST | cv2.WARP_INVERSE_MAP,
                                borderMode=cv2.BORDER_CONSTANT, borderValue=0)
            tex[vm == 0] = np.asarray(grass_rgb, dtype=np.uint8)
    if soil_polygons is not None and len(soil_polygons):
        from affine import Affine
        from rasterio import features

        t = Affine((x1 - x0) / w, 0, x0, 0, -(y1 - y0) / h, y1)
        mask = features.rasterize(((g, 1) for g in soil_polygons.geometry if g is not None and not g.is_empty),
                                  out_shape=(h, w), transform=t, fill=0, dtype="uint8").astype(bool)
        tex[mask] = np.asarray(soil_rgb, dtype=np.uint8)
    return tex



def _to_local(p_world: np.ndarray, origin) -> np.ndarray:
    """World (x, y, z) -> glTF local (x east, y up, z south)."""
    ox, oy, oz = origin
    out = np.empty((len(p_world), 3), dtype=np.float32)
    out[:, 0] = p_world[:, 0] - ox
    out[:, 1] = p_world[:, 2] - oz
    out[:, 2] = -(p_world[:, 1] - oy)
    return out


def _smooth_normals(pos: np.ndarray, tri: np.ndarray) -> np.ndarray:
    fn = np.cross(pos[tri[:, 1]] - pos[tri[:, 0]], pos[tri[:, 2]] - pos[tri[:, 0]])
    n = np.zeros_like(pos, dtype=np.float64)
    for k in range(3):
        np.add.at(n, tri[:, k], fn)
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    return n.astype(np.float32)


@dataclass
class TileScene:
    """A built tile scene: the glb bytes and what went into it."""

    glb: bytes
    origin: tuple[float, float, float]
    bounds: tuple[float, float, float, float]
    crs: str | None
    instance_counts: dict[str, int]
    triangles: int
    unique_triangles: int
    terrain_triangles: int
    road_triangles: int
    extras: dict = field(default_factory=dict)

    @property
    def instances(self) -> int:
        return int(sum(self.instance_counts.values()))




#: per-instance properties of the instanced nodes (EXT_instance_features + EXT_structural_metadata):
#: class -> property -> (metadata type, component type or enum name)
FEATURE_CLASSES = {
    "crop": {"field_id": ("SCALAR", "INT32"), "crop": ("ENUM", "crop"), "growth_stage": ("SCALAR", "FLOAT32"),
             "vitality": ("SCALAR", "UINT8")},
    "tree": {"species": ("ENUM", "species"), "height_m": ("SCALAR", "FLOAT32")},
}
_FEATURE_DESCRIPTIONS = {
    "field_id": "field polygon id (-1: none)", "crop": "crop type", "growth_stage": "growth stage (-1: from vitality)",
    "vitality": "vitality 0..1 (normalised UINT8)", "species": "tree species", "height_m": "tree height (m)",
}


class _FeatureTables:
    """EXT_structural_metadata schema (classes of :data:`FEATURE_CLASSES`, enums from the tile's values)
    and one property table per instanced node, its instances' implicit feature ids indexing it."""

    def __init__(self, groups):
        self.enums: dict[str, list[str]] = {}
        for cls, props in FEATURE_CLASSES.items():
            for name, (typ, enum) in props.items():
                if typ == "ENUM":
                    vals = set(self.enums.get(enum, []))
                    for grp in groups:
                        if grp.features and name in grp.features:
                            vals.update(str(v) for v in grp.features[name])
                    self.enums[enum] = sorted(vals)
        self.tables: list[dict] = []

    def enum_dtype(self, enum: str):
        return np.uint8 if len(self.enums.get(enum, [])) <= 256 else np.uint16

    @staticmethod
    def class_of(grp) -> str | None:
        if not grp.features:
            return None
        return next((c for c, props in FEATURE_CLASSES.items() if set(props) <= set(grp.features)), None)

    def add(self, g, grp, sl) -> dict | None:
        cls = self.class_of(grp)
        if cls is None:
            return None
        props = {}
        for name, (typ, ct) in FEATURE_CLASSES[cls].items():
            v = np.asarray(grp.features[name])[sl]
            if typ == "ENUM":
                lut = {k: i for i, k in enumerate(self.enums[ct])}
                arr = np.array([lut[str(x)] for x in v], dtype=self.enum_dtype(ct))
            elif ct == "UINT8":  # normalised 0..1
                arr = np.round(np.clip(v.astype(np.float64), 0, 1) * 255).astype(np.uint8)
            else:
                arr = v.astype(np.int32 if ct == "INT32" else np.float32)
            props[name] = {"values": g.view(np.ascontiguousarray(arr).tobytes(), align=8)}
        self.tables.append({"class": cls, "count": int(len(v)), "properties": props})
        return {"featureIds": [{"featureCount": int(len(v)), "propertyTable": len(self.tables) - 1}]}

    def extension(self) -> dict:
        classes = {c: {"properties": {n: ({"type": "ENUM", "enumType": ct} if t == "ENUM"
                                          else {"type": t, "componentType": ct, "normalized": True} if ct == "UINT8"
                                          else {"type": t, "componentType": ct})
                                      | {"description": _FEATURE_DESCRIPTIONS[n]}
                                      for n, (t, ct) in props.items()}}
                   for c, props in FEATURE_CLASSES.items() if any(tb["class"] == c for tb in self.tables)}
        enums = {e: {"valueType": "UINT8" if len(vals) <= 256 else "UINT16",
                     "values": [{"name": v, "value": i} for i, v in enumerate(vals)]}
                 for e, vals in self.enums.items() if vals and any(
                     p == ("ENUM", e) for c in classes for p in FEATURE_CLASSES[c].values())}
        schema = {"id": "farm_scene", "classes": classes}
        if enums:
            schema["enums"] = enums
        return {"schema": schema, "propertyTables": self.tables}


def build_tile_scene(
    terrain: TerrainMesh,
    *,
    ground: GeoRaster | None = None,
    crop_instances=None,
    tree_points=None,
    road_edges=None,
    soil_polygons=None,
    water_bodies=None,
    farmsteads=None,
    tile_key: str = "",
    seed: int = 0,
    texture_max_px: int = 1024,
    max_instances_per_node: int = 1 << 20,
    cell_m: float = 128.0,
    max_cell_instances: int = 80_000,
    crops=None,
) -> TileScene:
    """Assemble one tile's binary glTF 2.0 scene with ``EXT_mesh_gpu_instancing``.

    Parameters
    ----------
    terrain : TerrainMesh
        The tile's terrain (its bounds are the tile core; objects outside are dropped).
    ground : GeoRaster, optional
        RGB ground colour (the grass layer), used as the terrain's base colour texture.
    crop_instances, tree_points, road_edges : GeoDataFrame, optional
        See :func:`crop_instance_groups`, :func:`tree_instance_groups`, :func:`road_ribbons`.
    soil_polygons : GeoDataFrame, optional
        Field polygons; the texture shows soil colour under them.
    water_bodies : GeoDataFrame, optional
        Water bodies (``surface_m``, colour): flat surfaces, :func:`water_surfaces`.
    farmsteads : GeoDataFrame, optional
        Yards and buildings (the ``farmsteads`` asset): extruded footprints with gable, conical or
        flat roofs in the image's roof colour, :func:`farm_pipeline.scene.buildings.building_meshes`.
    tile_key : str
        Recorded in the glb and used to seed tree shapes and yaws.
    texture_max_px : int
        Longest side of the ground texture.
    max_instances_per_node : int
        Instances of one model in one cell are split into nodes of at most this many.
    cell_m, max_cell_instances : float, int
        Instances are grouped into spatial cells: squares of ``cell_m`` from the tile's
        south-west corner, each split into quadrants while it holds more than
        ``max_cell_instances`` (so every cell's content stays under the 3D Tiles content
        budget, :func:`farm_pipeline.io.tiles3d.split_tile_contents`).  Every (cell, model)
        is one ``EXT_mesh_gpu_instancing`` node (``extras.cell``) whose ``translation`` is the
        cell's corner; its ``TRANSLATION`` attribute is relative to it.
    crops : dict of CropParams, optional
        The region's crop table (:func:`farm_pipeline.core.croptable.load_crop_table`): stages
        and model family of every crop (default: the built-in registry).

    Returns
    -------
    TileScene
    """
    import cv2

    if not isinstance(terrain, TerrainMesh):
        raise InputError("terrain_mesh", f"expected a TerrainMesh, got {type(terrain).__name__}")
    if max_instances_per_node < 1:
        raise ConfigError("max_instances_per_node", "must be >= 1")
    if not cell_m > 0 or max_cell_instances < 1:
        raise ConfigError("cell_m", f"cell_m must be > 0 and max_cell_instances >= 1, got {cell_m}, {max_cell_instances}")
    x0, y0, x1, y1 = terrain.bounds
    origin = (float(x0), float(y0), 0.0)
    crop_groups = crop_instance_groups(crop_instances, terrain, origin, crops=crops)
    tree_groups = tree_instance_groups(tree_points, terrain, origin, seed=seed, tile_key=tile_key)
    roads = road_ribbons(road_edges, terrain)
    water = water_surfaces(water_bodies, terrain)
    from farm_pipeline.scene.buildings import building_meshes

    houses = building_meshes(farmsteads, terrain)

    g = _Gltf()
    doc = g.doc
    doc["samplers"] = [{"magFilter": 9729, "minFilter": 9987, "wrapS": 33071, "wrapT": 33071}]
    tex = ground_texture(ground, terrain.bounds, max_px=texture_max_px, soil_polygons=soil_polygons)
    ok, png = cv2.imencode(".png", cv2.cvtColor(tex, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_PNG_COMPRESSION, 6])
    if not ok:
        raise InputError("grass_layer", "could not encode the ground texture as PNG")
    img = g.add("images", {"bufferView": g.view(png.tobytes()), "mimeType": "image/png", "name": "ground"})
    texi = g.add("textures", {"sampler": 0, "source": img})
    m_terrain = g.add("materials", {"name": "ground", "pbrMetallicRoughness": {
        "baseColorTexture": {"index": texi}, "metallicFactor": 0.0, "roughnessFactor": 1.0}})
    m_vc = g.add("materials", {"name": "vertex_colour", "pbrMetallicRoughness": {
        "metallicFactor": 0.0, "roughnessFactor": 0.95}})
    m_plant = g.add("materials", {"name": "plant", "doubleSided": True, "pbrMetallicRoughness": {
        "metallicFactor": 0.0, "roughnessFactor": 0.8}})

    children = []
    # terrain
    tv = _to_local(terrain.vertices, origin)
    uv = np.column_stack([(terrain.vertices[:, 0] - x0) / (x1 - x0), (y1 - terrain.vertices[:, 1]) / (y1 - y0)])
    tn = _smooth_normals(tv.astype(np.float64), terrain.triangles)
    mt, xf = g.mesh("terrain", tv, tn, terrain.triangles, m_terrain, uv=uv, quantize_position=True)
    children.append(g.add("nodes", {"name": "terrain", "mesh": mt, **xf}))
    # roads
    if len(roads.triangles):
        rv = _to_local(roads.positions, origin)
        mr, xf = g.mesh("roads", rv, _smooth_normals(rv.astype(np.float64), roads.triangles), roads.triangles, m_vc,
                        colors=roads.colors, quantize_position=True)
        children.append(g.add("nodes", {"name": "roads", "mesh": mr, **xf}))
    # water surfaces (flat, facing up)
    if len(water.triangles):
        wv = _to_local(water.positions, origin)
        wn = np.tile(np.array([[0.0, 1.0, 0.0]], np.float32), (len(wv), 1))
        m_water = g.add("materials", {"name": "water", "pbrMetallicRoughness": {
            "metallicFactor": 0.0, "roughnessFactor": 0.1}})
        mw, xf = g.mesh("water", wv, wn, water.triangles, m_water, colors=water.colors, quantize_position=True)
        children.append(g.add("nodes", {"name": "water", "mesh": mw, **xf}))
    # buildings (flat-shaded: every face has its own vertices)
    if len(houses.triangles):
        bv = _to_local(houses.positions, origin)
        m_bld = g.add("materials", {"name": "buildings", "doubleSided": True, "pbrMetallicRoughness": {
            "metallicFactor": 0.0, "roughnessFactor": 0.7}})
        mb, xf = g.mesh("buildings", bv, _smooth_normals(bv.astype(np.float64), houses.triangles), houses.triangles,
                        m_bld, colors=houses.colors, quantize_position=True)
        children.append(g.add("nodes", {"name": "buildings", "mesh": mb, **xf}))
    # instanced plants and trees
    counts: dict[str, int] = {}
    ftab = _FeatureTables(crop_groups + tree_groups)
    total_tris = len(terrain.triangles) + len(roads.triangles) + len(water.triangles) + len(houses.triangles)
    unique_tris = total_tris
    cells = _instance_cells(crop_groups + tree_groups, (x1 - x0, y1 - y0), float(cell_m), int(max_cell_instances))
    for grp in crop_groups + tree_groups:
        model = get_model(grp.model_id, crops)
        # model geometry: float positions (the mesh is shared by all instances, a few kB; a
        # dequantization transform on the node would also scale the instance translations),
        # normalised int8 normals (KHR_mesh_quantization)
        mm = g.mesh(grp.model_id, model.positions, model.normals, model.indices, m_plant, colors=model.colors,
                    quantize=True)
        unique_tris += model.triangle_count
        counts[grp.model_id] = counts.get(grp.model_id, 0) + len(grp)
        total_tris += model.triangle_count * len(grp)
        # yaw-only unit quaternions as normalised int8 (< 0.5 degree)
        rot8 = np.round(np.clip(grp.rotation, -1, 1) * 127).astype(np.int8)
        cid = cells.index_of(grp.translation)
        order = np.argsort(cid, kind="stable")
        bounds_ = np.searchsorted(cid[order], np.arange(len(cells.names) + 1))
        for c in range(len(cells.names)):
            sel = order[bounds_[c]:bounds_[c + 1]]
            if not len(sel):
                continue
            corner = np.array([cells.boxes[c][0], 0.0, -cells.boxes[c][1]])
            t_rel = (grp.translation[sel].astype(np.float64) - corner).astype(np.float32)
            sub = InstanceGroup(grp.model_id, t_rel, grp.rotation[sel], grp.scale[sel],
                                {k: np.asarray(v)[sel] for k, v in grp.features.items()} if grp.features else None,
                                None if grp.tint is None else grp.tint[sel])
            r8 = rot8[sel]
            for part, s0 in enumerate(range(0, len(sub), max_instances_per_node)):
                sl = slice(s0, s0 + max_instances_per_node)
                attrs = {"TRANSLATION": g.accessor(sub.translation[sl], "VEC3", minmax=True),
                         "ROTATION": g.accessor(r8[sl], "VEC4", normalized=True),
                         "SCALE": g.accessor(np.ascontiguousarray(sub.scale[sl], np.float32), "VEC3", minmax=True)}
                if sub.tint is not None and not np.all(sub.tint[sl] == 1.0):
                    attrs["_COLOR_0"] = g.accessor(np.ascontiguousarray(sub.tint[sl], np.float32), "VEC3")
                n = len(sub.translation[sl])
                exts = {"EXT_mesh_gpu_instancing": {"attributes": attrs}}
                feat = ftab.add(g, sub, sl)
                if feat is not None:
                    exts["EXT_instance_features"] = feat
                children.append(g.add("nodes", {
                    "name": f"{grp.model_id}#{cells.names[c]}#{part}", "mesh": mm, "extensions": exts,
                    "translation": [float(v) for v in corner],
                    "extras": {"model_id": grp.model_id, "instance_count": n, "cell": cells.names[c]}}))
    if crop_groups or tree_groups:
        g.use("EXT_mesh_gpu_instancing")
    if ftab.tables:
        g.use("EXT_instance_features")
        g.use("EXT_structural_metadata")
        doc.setdefault("extensions", {})["EXT_structural_metadata"] = ftab.extension()
    extras = {"farm_scene": {
        "tile_key": tile_key, "crs": _crs_text(terrain.crs), "origin": list(origin),
        "bounds": [float(v) for v in terrain.bounds],
        "frame": "metres from origin; x east, y up (absolute elevation), z south",
        "instance_counts": dict(sorted(counts.items())),
        "cells": {nm: [float(v) for v in b] for nm, b in zip(cells.names, cells.boxes) if nm in cells.used},
        "terrain": {"triangles": int(len(terrain.triangles)), "max_error_m": float(terrain.max_error),
                    "tolerance_m": float(terrain.tolerance), "cells": terrain.cells},
        "water": {"bodies": int(len(water_bodies)) if water_bodies is not None else 0,
                  "triangles": int(len(water.triangles))},
        "buildings": {"count": int((farmsteads["kind"] == "building").sum()) if farmsteads is not None
                      and len(farmsteads) else 0, "triangles": int(len(houses.triangles))},
    }}
    root = g.add("nodes", {"name": tile_key or "tile", "children": children, "extras": extras})
    doc["scenes"] = [{"name": tile_key or "tile", "nodes": [root]}]
    glb = g.to_bytes()
    return TileScene(glb=glb, origin=origin, bounds=tuple(float(v) for v in terrain.bounds),
                     crs=_crs_text(terrain.crs), instance_counts=dict(sorted(counts.items())),
                     triangles=int(total_tris), unique_triangles=int(unique_tris),
                     terrain_triangles=int(len(terrain.triangles)), road_triangles=int(len(roads.triangles)),
                     extras=extras["farm_scene"])


@dataclass
class _Cells:
    """Spatial cells of a tile's instances: names, boxes ``(x0, y0, x1, y1)`` in metres from
    the tile's south-west corner (x east, y north), the quadtree leaves of a ``cell_m`` grid."""

    names: list
    boxes: list
    cell_m: float
    levels: dict
    used: set

    def index_of(self, t_local) -> np.ndarray:
        """Cell index of each local glTF translation ``(N, 3)`` (x east, z south)."""
        x = np.asarray(t_local[:, 0], np.float64)
        y = -np.asarray(t_local[:, 2], np.float64)
        out = np.zeros(len(x), np.int64)
        for i, (bx0, by0, bx1, by1) in enumerate(self.boxes):
            m = (x >= bx0) & (x < bx1) & (y >= by0) & (y < by1)
            out[m] = i
        # anchors on the far edges (x = w, y = 0 of the core's half-open convention)
        # fall in the nearest cell
        lost = np.ones(len(x), bool)
        for bx0, by0, bx1, by1 in self.boxes:
            lost &= ~((x >= bx0) & (x < bx1) & (y >= by0) & (y < by1))
        if lost.any():
            c = np.array([[(b[0] + b[2]) / 2, (b[1] + b[3]) / 2] for b in self.boxes])
            d = (x[lost, None] - c[None, :, 0]) ** 2 + (y[lost, None] - c[None, :, 1]) ** 2
            out[lost] = np.argmin(d, axis=1)
        self.used.update(self.names[i] for i in np.unique(out))
        return out


def _instance_cells(groups, size, cell_m: float, max_n: int, min_m: float = 4.0) -> _Cells:
    """Quadtree cells over ``size`` (w, h) metres: a ``cell_m`` grid, each cell split into
    quadrants while it holds more than ``max_n`` of the groups' instances."""
    w, h = size
    if groups:
        x = np.concatenate([np.asarray(g_.translation[:, 0], np.float64) for g_ in groups])
        y = np.concatenate([-np.asarray(g_.translation[:, 2], np.float64) for g_ in groups])
    else:
        x = y = np.zeros(0)
    names, boxes = [], []

    def visit(bx0, by0, s, idx):
        if len(idx) > max_n and s / 2 >= min_m:
            hs = s / 2
            for dy in (0.0, hs):
                for dx in (0.0, hs):
                    cx0, cy0 = bx0 + dx, by0 + dy
                    m = (x[idx] >= cx0) & (x[idx] < cx0 + hs) & (y[idx] >= cy0) & (y[idx] < cy0 + hs)
                    visit(cx0, cy0, hs, idx[m])
            return
        names.append(f"x{bx0:07.2f}_y{by0:07.2f}_s{s:06.2f}".replace(".", "p"))
        boxes.append((bx0, by0, bx0 + s, by0 + s))

    nx, ny = max(1, math.ceil(w / cell_m - 1e-9)), max(1, math.ceil(h / cell_m - 1e-9))
    xc = np.clip(np.floor(x / cell_m), 0, nx - 1).astype(np.int64)
    yc = np.clip(np.floor(y / cell_m), 0, ny - 1).astype(np.int64)
    for j in range(ny):
        for i in range(nx):
            visit(i * cell_m, j * cell_m, cell_m, np.flatnonzero((xc == i) & (yc == j)))
    return _Cells(names, boxes, cell_m, {}, set())


def glb_instance_counts(data: bytes) -> dict[str, int]:
    """Instances per mesh name in a glb, counted from the EXT_mesh_gpu_instancing accessors."""
    doc, _ = read_glb(data)
    out: dict[str, int] = {}
    for n in doc.get("nodes", []):
        ext = n.get("extensions", {}).get("EXT_mesh_gpu_instancing")
        if ext is None:
            continue
        cnt = doc["accessors"][ext["attributes"]["TRANSLATION"]]["count"]
        name = doc["meshes"][n["mesh"]]["name"]
        out[name] = out.get(name, 0) + int(cnt)
    return dict(sorted(out.items()))


# ----------------------------------------------------------------------------- reference placement

def row_instances_for_fields(fields, *, vitality: GeoRaster | None = None, bounds=None, seed: int = 0,
                             tile_key: str = "", plant_spacing_m: dict | None = None,
                             row_spacing_m: dict | None = None, default_row_spacing_m: float = 0.75):
    """Straight-row crop instances inside field polygons (a stand-in for the strand stage).

    The crop-layout stage (paper sec. 5.2) places plants along deformed strands; this
    reference placement (for demos, tests and benchmarks that run without it) puts them
    on straight rows at each field's ``row_angle`` (radians, image space; the polygon's
    long axis where NaN), the field's ``row_spacing_m`` apart (or ``row_spacing_m[crop]``
    where given), ``plant_spacing_m[crop]`` along the
    row (default: the crop registry's ``plant_spacing_m``; crops without one get no
    instances unless given here), with vitality sampled from ``vitality`` (band 0, default 0.6) and a yaw across
    the row (counter-clockwise from east) with seeded jitter.  Vectorised per field.

    Returns
    -------
    geopandas.GeoDataFrame
        Points with ``crop, stage, vitality, yaw, scale, field_id``.
    """
    import geopandas as gpd
    import shapely

    spacing = {c: p.plant_spacing_m for c, p in builtin_crop_table().items() if p.has_plants}
    spacing.update(plant_spacing_m or {})
    cols: dict[str, list] = {k: [] for k in ("x", "y", "crop", "vitality", "yaw", "field_id")}
    for i, row in enumerate(fields.itertuples(index=False)):
        poly = row.geometry
        crop = str(getattr(row, "crop", "corn"))
        if poly is None or poly.is_empty or crop not in spacing:
            continue
        if bounds is not None:
            poly = shapely.clip_by_rect(poly, *bounds)
            if poly.is_empty:
                continue
        th = float(getattr(row, "row_angle", np.nan))
        if not np.isfinite(th):
            rect = np.asarray(poly.minimum_rotated_rectangle.exterior.coords)[:3]
            e1, e2 = rect[1] - rect[0], rect[2] - rect[1]
            e = e1 if np.hypot(*e1) >= np.hypot(*e2) else e2
            th = float(np.arctan2(-e[1], e[0]))  # world (x, north) -> image-space angle
        if row_spacing_m and crop in row_spacing_m:
            rs = float(row_spacing_m[crop])
        else:
            rs = float(getattr(row, "row_spacing_m", default_row_spacing_m) or default_row_spacing_m)
        ps = float(spacing[crop])
        d = np.array([np.cos(th), -np.sin(th)])
        n = np.array([np.sin(th), np.cos(th)])
        c = np.asarray(poly.centroid.coords[0])
        pts = np.asarray(poly.exterior.coords) - c if poly.geom_type == "Polygon" else shapely.get_coordinates(poly) - c
        u, v = pts @ d, pts @ n
        uu = np.arange(np.floor(u.min() / ps), np.ceil(u.max() / ps) + 1) * ps
        vv = (np.arange(np.floor(v.min() / rs), np.ceil(v.max() / rs) + 1) + 0.5) * rs
        U, V = np.meshgrid(uu, vv)
        x = c[0] + U.ravel() * d[0] + V.ravel() * n[0]
        y = c[1] + U.ravel() * d[1] + V.ravel() * n[1]
        inside = shapely.contains_xy(poly, x, y)
        x, y = x[inside], y[inside]
        g = rng(seed, tile_key, "rows", int(getattr(row, "field_id", i)))
        x = x + g.normal(0, 0.03, len(x))
        y = y + g.normal(0, 0.03, len(y))
        cols["x"].append(x)
        cols["y"].append(y)
        cols["crop"].append(np.full(len(x), crop, dtype=object))
        cols["yaw"].append(-th + np.pi / 2 + g.normal(0, 0.35, len(x)))  # across the row, CCW from east
        cols["field_id"].append(np.full(len(x), int(getattr(row, "field_id", i))))
        if vitality is not None:
            from farm_pipeline.scene.terrain import sample_dem

            vv_ = np.clip(sample_dem(vitality, x, y), 0, 1)
        else:
            vv_ = np.full(len(x), 0.6)
        cols["vitality"].append(vv_)
    if not cols["x"]:
        return gpd.GeoDataFrame({"crop": [], "stage": [], "vitality": [], "yaw": [], "scale": [], "field_id": []},
                                geometry=gpd.points_from_xy([], []), crs=fields.crs)
    data = {k: np.concatenate(v) for k, v in cols.items()}
    x, y = data.pop("x"), data.pop("y")
    data["stage"] = np.zeros(len(x), dtype=np.int64)  # 0: from vitality
    data["scale"] = np.ones(len(x))
    return gpd.GeoDataFrame(data, geometry=gpd.points_from_xy(x, y), crs=fields.crs)

