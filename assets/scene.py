"""Scene assets (issue 6): terrain mesh, tile glb, top-down render, region 3D Tiles tileset.

Thin wrappers around :mod:`farm_pipeline.scene.terrain`, :mod:`farm_pipeline.scene.build` and
:mod:`farm_pipeline.scene.render`.

* ``terrain_mesh`` (tiles): RTIN heightfield of the tile core from ``elevation_tile``,
  stored exactly (``.bin`` = ``TerrainMesh.to_bytes()``).
* ``tile_scene`` (tiles): binary glTF 2.0 with ``EXT_mesh_gpu_instancing``.  Its optional
  inputs ``grass_layer``, ``crop_instances``, ``tree_points``, ``road_edges`` are wired
  when another asset module of this code location defines them (looked up when this
  module is imported); a missing one is simply left out of the scene (logged).
* ``topdown_render`` (tiles): orthographic render over the extent and pixel grid of
  ``imagery_tile`` (valid = the tile core), a GeoTIFF.
* ``region_tileset`` (unpartitioned): 3D Tiles 1.1 tileset.json built from the tile
  grids' keys and core bounds only (content URIs point at the ``tile_scene`` files next
  to it in the artifact store: ``../tile_scene/<key>.glb``).
"""


import importlib
import importlib.util
import sys

import numpy as np
from dagster import AssetExecutionContext, AssetIn, MetadataValue, asset

from farm_pipeline.scene import plants
from farm_pipeline.scene import render
from farm_pipeline.scene import build as scene
from farm_pipeline.scene import terrain
from farm_pipeline.core.croptable import load_crop_table
from farm_pipeline.core.geo import GeoRaster
from farm_pipeline.core.params import RenderParams, SceneParams, TerrainParams, TilesetParams
from farm_pipeline.core.versioning import code_version
from resources.regions import RegionCatalog

from .common import fail_fast, preview_md, run_config, stage_params, tile_metadata, tile_of, timer
from .partitions import tiles_partitions

#: optional upstream assets of tile_scene (produced by the fields / environment stages)
OPTIONAL_INPUTS = ("grass_layer", "crop_instances", "tree_points", "road_edges")
_FALLBACK_MODULES = ("assets.ingest", "assets.segmentation", "assets.fields", "assets.environment",
                     "assets.trees", "assets.roads", "assets.grass")


def _defined_asset_keys() -> set[str]:
    """Asset keys defined by the other asset modules of the code location."""
    defs = sys.modules.get("assets.definitions")
    names = list(getattr(defs, "_MODULES", None) or _FALLBACK_MODULES)
    keys: set[str] = set()
    for name in names:
        if name == __name__:
            continue
        try:
            if name not in sys.modules and importlib.util.find_spec(name) is None:
                continue
            mod = importlib.import_module(name)
        except Exception:  # noqa: BLE001 - a broken sibling module is reported by definitions itself
            continue
        for a in getattr(mod, "ASSETS", []):
            for k in getattr(a, "keys", []):
                keys.add(k.to_user_string())
    return keys


AVAILABLE_INPUTS = tuple(k for k in OPTIONAL_INPUTS if k in _defined_asset_keys())


TerrainConfig = run_config("TerrainConfig", TerrainParams, ["grid_step_m", "max_error_m"])
SceneConfig = run_config("SceneConfig", SceneParams, ["texture_max_px", "max_instances_per_node"])
RenderConfig = run_config("RenderConfig", RenderParams, ["supersample", "impostors"])
TilesetConfig = run_config("TilesetConfig", TilesetParams, ["min_height_m", "max_height_m"])

_TERRAIN_VERSION = code_version(terrain, params=TerrainParams)
_SCENE_VERSION = code_version(scene, plants, terrain, params={"scene": SceneParams(), "crops": load_crop_table()})
_RENDER_VERSION = code_version(render, params={"render": RenderParams(), "crops": load_crop_table()})
_TILESET_VERSION = code_version(scene, params=TilesetParams)


@asset(partitions_def=tiles_partitions, group_name="scene", code_version=_TERRAIN_VERSION,
       metadata={"format": "bin"},
       description="Simplified heightfield (RTIN) of the tile core within a vertical tolerance; border "
                   "vertices at full lattice resolution, identical to the neighbours' (no cracks).")
@fail_fast
def terrain_mesh(context: AssetExecutionContext, config: TerrainConfig, elevation_tile: GeoRaster,
                 regions: RegionCatalog) -> bytes:
    cfg, tile = tile_of(context, regions)
    p = stage_params(cfg.params.terrain, config)
    # N from the nominal tile size: cropped tiles on the region edge match their neighbours
    cells = terrain.lattice_cells(cfg.tile_size_m, p.grid_step_m)
    with timer() as t:
        mesh = terrain.terrain_mesh(elevation_tile, tile.core_bounds, cells=cells, max_error_m=p.max_error_m)
    context.add_output_metadata({
        **tile_metadata(tile, t()),
        "triangles": int(len(mesh.triangles)),
        "vertices": int(len(mesh.vertices)),
        "cells": mesh.cells,
        "max_error_m": round(mesh.max_error, 4),
        "preview": preview_md(mesh.hillshade(), "terrain"),
    })
    return mesh.to_bytes()


def _tile_scene(context: AssetExecutionContext, config: SceneConfig, terrain_mesh: bytes, regions: RegionCatalog,
                **upstream) -> bytes:
    cfg, tile = tile_of(context, regions)
    p = stage_params(cfg.params.scene, config)
    mesh = terrain.TerrainMesh.from_bytes(terrain_mesh)
    table = load_crop_table(overrides=cfg.crops or None)
    missing = [k for k in OPTIONAL_INPUTS if k not in upstream]
    if missing:
        context.log.warning(f"{tile.key}: upstream assets not defined in this code location, left out: {missing}")
    with timer() as t:
        ts = scene.build_tile_scene(mesh, ground=upstream.get("grass_layer"),
                                    crop_instances=upstream.get("crop_instances"),
                                    tree_points=upstream.get("tree_points"), road_edges=upstream.get("road_edges"),
                                    tile_key=tile.key, seed=cfg.seed, texture_max_px=p.texture_max_px,
                                    max_instances_per_node=p.max_instances_per_node, crops=table)
    with timer() as tr:
        pv = render.render_topdown(ts, tile.core_bounds, (256, 256), supersample=1, crops=table)
    context.add_output_metadata({
        **tile_metadata(tile, t()),
        "origin": MetadataValue.json(list(ts.origin)),
        "frame": "metres from origin; x east, y up (absolute elevation), z south",
        "crs": str(ts.crs),
        "instances": ts.instances,
        "instance_counts": MetadataValue.json(ts.instance_counts),
        "triangles_drawn": ts.triangles,
        "triangles_unique": ts.unique_triangles,
        "glb_mb": round(len(ts.glb) / 1e6, 3),
        "inputs_missing": MetadataValue.json(missing),
        "preview_seconds": round(tr(), 3),
        "preview": preview_md(pv, "tile scene"),
    })
    return ts.glb


tile_scene = asset(
    name="tile_scene", partitions_def=tiles_partitions, group_name="scene",
    code_version=_SCENE_VERSION, metadata={"format": "glb"},
    # the plants are read without their point geometry: the scene takes them from the x / y columns
    ins={"terrain_mesh": AssetIn("terrain_mesh"),
         **{k: AssetIn(k, metadata={"points_xy": True} if k == "crop_instances" else None) for k in AVAILABLE_INPUTS}},
    description="Binary glTF 2.0 of the tile: terrain with the ground colour texture, draped road ribbons, "
                "crops and trees as EXT_mesh_gpu_instancing instances of shared procedural models.",
)(fail_fast(_tile_scene))


@asset(partitions_def=tiles_partitions, group_name="scene", code_version=_RENDER_VERSION,
       description="Orthographic top-down render of tile_scene over the extent and pixel grid of imagery_tile "
                   "(moderngl/EGL on CPU); valid = the tile core.")
@fail_fast
def topdown_render(context: AssetExecutionContext, config: RenderConfig, tile_scene: bytes, imagery_tile: GeoRaster,
                   regions: RegionCatalog) -> GeoRaster:
    cfg, tile = tile_of(context, regions)
    p = stage_params(cfg.params.render, config)
    with timer() as t:
        rgb = render.render_topdown(tile_scene, imagery_tile.bounds, (imagery_tile.height, imagery_tile.width),
                                    supersample=p.supersample, impostors=p.impostors,
                                    crops=load_crop_table(overrides=cfg.crops or None))
    valid = np.zeros((imagery_tile.height, imagery_tile.width), bool)
    rs, cs = tile.core_in_halo
    valid[rs, cs] = True
    context.add_output_metadata({
        **tile_metadata(tile, t()),
        "shape": MetadataValue.json([imagery_tile.height, imagery_tile.width]),
        "pixel_size_m": float(imagery_tile.pixel_size),
        "preview": preview_md(rgb, "top-down render"),
    })
    return GeoRaster(np.moveaxis(rgb, -1, 0), imagery_tile.transform, imagery_tile.crs,
                     band_names=("red", "green", "blue"), valid=valid)


@asset(group_name="scene", code_version=_TILESET_VERSION, deps=[tile_scene],
       description="OGC 3D Tiles 1.1 tileset.json of every region (quadtree of the tile grid, box volumes, "
                   "geometric error decreasing with depth, globe placement from the imagery CRS). Reads tile "
                   "keys and bounds only; content URIs are ../tile_scene/<key>.glb.")
@fail_fast
def region_tileset(context: AssetExecutionContext, config: TilesetConfig, regions: RegionCatalog) -> dict:
    out = {}
    with timer() as t:
        for name in sorted(regions.regions()):
            info, grid = regions.grid(name)
            out[name] = scene.region_tileset(list(grid.tiles()), info.crs, content_uri="../tile_scene/{key}.glb",
                                             height_range=(config.min_height_m, config.max_height_m))
    if not out:
        raise ValueError("no regions configured")
    ts = scene.combine_tilesets(out)
    context.add_output_metadata({
        "seconds": round(t(), 3),
        "regions": MetadataValue.json(sorted(out)),
        "tiles": int(sum(v["extras"]["farm_scene"]["tiles"] for v in out.values())),
        "origin_lonlat": MetadataValue.json({k: v["extras"]["farm_scene"]["origin_lonlat"] for k, v in out.items()}),
    })
    return ts


ASSETS = [terrain_mesh, tile_scene, topdown_render, region_tileset]
