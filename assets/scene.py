"""Scene assets (issue 6): terrain mesh, tile glb, top-down render, region 3D Tiles tileset.

Thin wrappers around :mod:`farm_pipeline.scene.terrain`, :mod:`farm_pipeline.scene.build` and
:mod:`farm_pipeline.scene.render`.

* ``terrain_mesh`` (tiles): RTIN heightfield of the tile core from ``elevation_tile``,
  stored exactly (``.bin`` = ``TerrainMesh.to_bytes()``).
* ``tile_scene`` (tiles): binary glTF 2.0 with ``EXT_mesh_gpu_instancing``, stored as its
  streamed 3D Tiles contents (``tile_scene/<key>/``, IO format ``glb_contents``) and read back
  whole (``python -m farm_pipeline.tools.tile_glb`` writes the whole glb of one).  Its optional
  inputs ``grass_layer``, ``crop_instances``, ``tree_points``, ``tile_roads`` are wired
  when another asset module of this code location defines them (looked up when this
  module is imported); a missing one is simply left out of the scene (logged).
* ``topdown_render`` (tiles): orthographic render over the extent and pixel grid of
  ``imagery_tile``, stored over the tile core (a COG); the tile's own instances overhanging the
  core into the halo go to the sidecar ``render_overhang/<key>.tif`` (for ``region_render``).
* ``region_tileset`` (unpartitioned): 3D Tiles 1.1 tileset.json built from the tile
  grids' keys and core bounds only (content URIs point at the ``tile_lod`` and ``tile_scene``
  files next to it in the artifact store: ``../tile_scene/<key>/<content>.glb``).
"""


import importlib
import importlib.util
import sys

import numpy as np
from affine import Affine
from dagster import AssetExecutionContext, AssetIn, MetadataValue, asset

from farm_pipeline.scene import plants
from farm_pipeline.scene import render
from farm_pipeline.scene import build as scene
from farm_pipeline.scene import buildings as scene_buildings
from farm_pipeline.scene import terrain
from farm_pipeline.io import gltf, tiles3d
from farm_pipeline.core.croptable import load_crop_table
from farm_pipeline.core.errors import InputError
from farm_pipeline.core.geo import GeoRaster
from farm_pipeline.core.params import RenderParams, SceneParams, TerrainParams, TilesetParams
from farm_pipeline.core.versioning import code_version
from resources.io import CONTENTS_FORMAT
from resources.regions import RegionCatalog

from .common import COG, add_metadata, fail_fast, preview_md, run_config, stage_params, tile_metadata, tile_of, timer
from .partitions import tiles_partitions
from .region_state import region_deps

#: optional upstream assets of tile_scene (produced by the fields / environment stages)
#: (the roads are the tile's cut of the region road graph, ``tile_roads``: one ribbon per road across seams)
OPTIONAL_INPUTS = ("grass_layer", "crop_instances", "tree_points", "tile_roads", "water_bodies", "farmsteads")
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
SceneConfig = run_config("SceneConfig", SceneParams, ["texture_max_px", "max_instances_per_node", "cell_m",
                                                      "max_cell_instances"])
RenderConfig = run_config("RenderConfig", RenderParams, ["supersample", "impostors"])
TilesetConfig = run_config("TilesetConfig", TilesetParams, ["min_height_m", "max_height_m"])

_TERRAIN_VERSION = code_version(terrain, params=TerrainParams)
_SCENE_VERSION = code_version(scene, scene_buildings, gltf, plants, terrain, params={"scene": SceneParams(), "crops": load_crop_table()})
_RENDER_VERSION = code_version(render, params={"render": RenderParams(), "crops": load_crop_table()})
_LOD_VERSION = code_version(tiles3d, gltf)
_TILESET_VERSION = code_version(tiles3d, gltf, params=TilesetParams)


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
    add_metadata(context, {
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
                                    tree_points=upstream.get("tree_points"), road_edges=upstream.get("tile_roads"),
                                    water_bodies=upstream.get("water_bodies"),
                                    farmsteads=upstream.get("farmsteads"),
                                    tile_key=tile.key, seed=cfg.seed, texture_max_px=p.texture_max_px,
                                    max_instances_per_node=p.max_instances_per_node, cell_m=p.cell_m,
                                    max_cell_instances=p.max_cell_instances, crops=table)
    with timer() as tr:
        pv = render.render_topdown(ts, tile.core_bounds, (256, 256), supersample=1, crops=table)
    add_metadata(context, {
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
    # stored as its streamed 3D Tiles contents (tile_scene/<key>/), the instances once; read back whole
    code_version=_SCENE_VERSION, metadata={"format": CONTENTS_FORMAT},
    # the plants are read without their point geometry: the scene takes them from the x / y columns
    ins={"terrain_mesh": AssetIn("terrain_mesh"),
         **{k: AssetIn(k, metadata={"points_xy": True} if k == "crop_instances" else None) for k in AVAILABLE_INPUTS}},
    description="Binary glTF 2.0 of the tile: terrain with the ground colour texture, draped road ribbons, "
                "crops and trees as EXT_mesh_gpu_instancing instances of shared procedural models.  Stored as "
                "the tile's streamed 3D Tiles contents (tile_scene/<key>/: base.glb with terrain and roads, one "
                "glb per spatial cell of low plants and one per cell of tall models, each at most 4 MB, and "
                "index.json), the files region_tileset references; read back (and served by serve_viewer as "
                "tile_scene/<key>.glb) as the whole tile glb.",
)(fail_fast(_tile_scene))


@asset(partitions_def=tiles_partitions, metadata=COG, group_name="scene", code_version=_RENDER_VERSION,
       description="Orthographic top-down render of tile_scene on the pixel grid of imagery_tile (moderngl/EGL "
                   "on CPU), stored over the tile core only (a Cloud-Optimized GeoTIFF); the tile's own instances "
                   "overhanging its core into the halo are written beside it (render_overhang/<key>.tif) for the "
                   "region render's seams.")
@fail_fast
def topdown_render(context: AssetExecutionContext, config: RenderConfig, tile_scene: bytes, imagery_tile: GeoRaster,
                   regions: RegionCatalog) -> GeoRaster:
    cfg, tile = tile_of(context, regions)
    p = stage_params(cfg.params.render, config)
    with timer() as t:
        rgb, cover = render.render_topdown(tile_scene, imagery_tile.bounds, (imagery_tile.height, imagery_tile.width),
                                           supersample=p.supersample, impostors=p.impostors,
                                           crops=load_crop_table(overrides=cfg.crops or None), coverage=True)
    # stored over the tile core only (its halo was never valid; fidelity_metrics reads the core)
    rs, cs = tile.core_in_halo
    core = np.ascontiguousarray(rgb[rs, cs])
    # the tile's own plants, trees and ribbons overhanging its core into the halo: a sidecar the
    # region render lays over the neighbours, so a canopy is not cut at the seam (docs/REGION.md §9)
    over = render.overhang_mask(cover, (rs, cs))
    n_over = _write_overhang(context, tile.key, rgb, over, imagery_tile)
    add_metadata(context, {
        **tile_metadata(tile, t()),
        "shape": MetadataValue.json(list(core.shape[:2])),
        "pixel_size_m": float(imagery_tile.pixel_size),
        "overhang_px": n_over,
        "preview": preview_md(core, "top-down render"),
    })
    transform = imagery_tile.transform * Affine.translation(cs.start, rs.start)
    return GeoRaster(np.moveaxis(core, -1, 0), transform, imagery_tile.crs, band_names=("red", "green", "blue"))


def _write_overhang(context, key: str, rgb, valid, imagery_tile) -> int:
    """Write the tile's overhang (tile + halo GeoTIFF, mask = the overhanging pixels, the core
    masked) next to the assets' artifacts, or remove an old one when nothing overhangs; like
    tile_lod's streamed contents, a sidecar of this asset. Returns the overhanging pixels."""
    from upath import UPath

    from farm_pipeline.io.raster import write_geotiff

    root = getattr(context.resources.io_manager, "root", None)
    n = int(valid.sum())
    if root is None:
        return n
    from farm_pipeline.scene.region_render import OVERHANG_FOLDER

    p = UPath(root) / OVERHANG_FOLDER / f"{key}.tif"
    if n == 0:
        if p.exists():
            p.unlink()
        return 0
    data = np.where(valid[..., None], rgb, 0).astype(np.uint8)
    p.parent.mkdir(parents=True, exist_ok=True)
    write_geotiff(GeoRaster(np.moveaxis(data, -1, 0).copy(), imagery_tile.transform, imagery_tile.crs,
                            band_names=("red", "green", "blue"), valid=valid), p.path)
    return n


@asset(partitions_def=tiles_partitions, group_name="scene", code_version=_LOD_VERSION, metadata={"format": "glb"},
       required_resource_keys={"regions"},
       description="Coarse (HLOD) content of the tile for the region tileset: the terrain on a 32-cell grid draped "
                   "with the core of topdown_render (256 px), no instances; its geometric error (what it leaves "
                   "out: the grid's vertical error and the tallest instance) and the tile content's height range "
                   "are measured and stored in the glb's extras, with the tile's streamed leaf contents (the "
                   "files of tile_scene/<key>/) and their boxes and errors.")
@fail_fast
def tile_lod(context: AssetExecutionContext, terrain_mesh: bytes, tile_scene: bytes, topdown_render: GeoRaster) -> bytes:
    regions: RegionCatalog = context.resources.regions
    _, tile = tile_of(context, regions)
    mesh = terrain.TerrainMesh.from_bytes(terrain_mesh)
    # topdown_render is stored over the tile core only: it is the drape as it is
    rgb = np.moveaxis(np.asarray(topdown_render.data), 0, -1)
    if rgb.shape[:2] != (int(tile.window.height), int(tile.window.width)):
        raise InputError(f"tile {tile.key}: topdown_render is {rgb.shape[1]} x {rgb.shape[0]} px, "
                         f"not the tile core ({int(tile.window.width)} x {int(tile.window.height)} px)")
    with timer() as t:
        lod = tiles3d.tile_lod(mesh, tile_scene, rgb, tile_key=tile.key)
    context.add_output_metadata({
        **tile_metadata(tile, t()),
        "geometric_error_m": round(lod.geometric_error, 3),
        "terrain_error_m": round(lod.terrain_error_m, 3),
        "tallest_instance_m": round(lod.tallest_instance_m, 3),
        "height_range": MetadataValue.json(list(lod.height_range)),
        "glb_kb": round(len(lod.glb) / 1e3, 1),
        "contents": len(lod.contents),
        "max_content_mb": round(max((len(c.glb) for c in lod.contents), default=0) / 1e6, 3),
        "contents_mb": round(sum(len(c.glb) for c in lod.contents) / 1e6, 3),
    })
    return lod.glb


def _vertical(cfg):
    """(height offset function, description) of a region: its config keys, else its DEM's compound CRS."""
    datum = cfg.vertical_datum
    if datum is None and cfg.geoid_offset_m is None and cfg.elevation_path:
        import rasterio

        with rasterio.open(cfg.elevation_path) as src:
            datum = tiles3d.vertical_datum_of_crs(src.crs.to_wkt() if src.crs else None)
    return tiles3d.height_offset(datum, cfg.geoid_offset_m)


def _lod_infos(folder, keys, contents_folder=None) -> dict:
    """Height range, geometric error and streamed contents of every tile whose tile_lod exists
    (JSON chunk only); contents whose files are not in ``contents_folder`` are dropped."""
    out = {}
    for k in keys:
        p = folder / f"{k}.glb"
        if not p.exists():
            continue
        with p.open("rb") as f:
            head = f.read(20)
            jlen = int.from_bytes(head[12:16], "little")
            out[k] = tiles3d.lod_info(head + f.read(jlen))
        parts = out[k].get("contents")
        if parts and (contents_folder is None or not (contents_folder / k / f"{parts[-1]['name']}.glb").exists()):
            out[k].pop("contents")
    return out


def _node_lod(lod_folder, prefix: str, sink: dict):
    """region_tileset_files' ``node_lod``: merge the tiles' tile_lod glbs into ``sink[<prefix>/<id>.glb]``."""
    from functools import lru_cache

    @lru_cache(maxsize=512)  # depth-first quadtree: the tiles of the current subtree
    def grid(key):
        return tiles3d.lod_grid((lod_folder / f"{key}.glb").read_bytes())

    def make(node_id, cr, span, members):
        data, ge = tiles3d.merge_lods([(m, *grid(key), c) for key, m, c in members], cr, span, name=node_id)
        uri = f"{prefix}/{node_id}.glb"
        sink[uri] = data
        return uri, ge

    return make


def _write_if_changed(path, obj) -> bool:
    import json

    from farm_pipeline.core.atomic import write_bytes_atomic

    data = obj if isinstance(obj, bytes) else json.dumps(obj, sort_keys=True, separators=(",", ":")).encode()
    if path.exists() and path.read_bytes() == data:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    write_bytes_atomic(path, data)
    return True


@asset(group_name="scene", code_version=_TILESET_VERSION, deps=region_deps("tile_lod"), required_resource_keys={"io_manager", "regions"},
       description="OGC 3D Tiles 1.1 tileset of every region: the root tileset.json (block level only, < 1 MB at "
                   "40,000 tiles) and one external tileset per 16 x 16-tile block (region_tileset/blocks/<region>/, "
                   "rewritten only when it changes). Each tile: tile_lod content refined by REPLACE into tile_scene; "
                   "each quadtree node above: its tiles' LODs merged, thinned and in one mosaic texture "
                   "(region_tileset/nodes/<region>/), REPLACE; boxes from the measured height ranges, heights "
                   "converted to the ellipsoid (vertical_datum).")
@fail_fast
def region_tileset(context: AssetExecutionContext, config: TilesetConfig) -> dict:
    from upath import UPath

    regions: RegionCatalog = context.resources.regions

    root = getattr(context.resources.io_manager, "root", None)
    if root is None:
        raise ValueError("region_tileset needs the FarmArtifactIOManager (with a root folder) as io_manager")
    art = UPath(root)
    out, blocks, written, datums, without = {}, {}, 0, {}, {}
    with timer() as t:
        for name in sorted(regions.regions()):
            cfg = regions.region(name)
            info, grid = regions.grid(name)
            tiles = list(grid.tiles())
            fn, desc = _vertical(cfg)
            node_files: dict = {}
            files = tiles3d.region_tileset_files(
                tiles, info.crs, content_uri="../tile_scene/{key}/base.glb", lod_uri="../tile_lod/{key}.glb",
                tile_info=_lod_infos(art / "tile_lod", [tl.key for tl in tiles], art / "tile_scene"),
                contents_uri="../tile_scene/{key}/{name}.glb",
                height_range=(config.min_height_m, config.max_height_m), height_offset=fn, vertical_datum=desc,
                block_file=f"blocks/{name}/c{{col:04d}}_r{{row:04d}}.json",
                node_lod=_node_lod(art / "tile_lod", f"nodes/{name}", node_files))
            out[name] = files.pop(tiles3d.ROOT_FILE)
            blocks.update(files)
            blocks.update(node_files)
            datums[name] = desc
            without[name] = out[name]["extras"]["farm_scene"]["tiles_without_lod"]
        if not out:
            raise ValueError("no regions configured")
        base = art / "region_tileset"
        for rel, obj in sorted(blocks.items()):
            written += _write_if_changed(base / rel, obj)
    ts = scene.combine_tilesets(out)
    add_metadata(context, {
        "seconds": round(t(), 3),
        "regions": MetadataValue.json(sorted(out)),
        "tiles": int(sum(v["extras"]["farm_scene"]["tiles"] for v in out.values())),
        "files": len(blocks),
        "blocks_rewritten": written,
        "tiles_without_lod": MetadataValue.json(without),
        "vertical_datum": MetadataValue.json(datums),
        "origin_lonlat": MetadataValue.json({k: v["extras"]["farm_scene"]["origin_lonlat"] for k, v in out.items()}),
    })
    return ts


ASSETS = [terrain_mesh, tile_scene, topdown_render, tile_lod, region_tileset]
