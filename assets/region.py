"""Region-level assets (issue 16; design: docs/REGION.md): objects larger than a tile made one.

Both assets are unpartitioned and read the per-tile artifacts straight from the IO manager's
root by tile key, one tile at a time (as ``fidelity_summary`` does), never by loading every
partition as a Dagster input, so they stay cheap for regions of tens of thousands of tiles.
Each writes one file set per region next to its own JSON manifest:

* ``region_road_graph``: the per-tile ``road_nodes`` / ``road_edges`` stitched across seams
  (:func:`farm_pipeline.environment.road_region.stitch_road_graphs`):
  ``<root>/region_road_graph/<region>.nodes.parquet`` and ``.edges.parquet`` (GeoParquet,
  the region's CRS, stable ids), manifest ``region_road_graph.json`` with counts and
  ``road_seam_breaks`` per region.
* ``region_render``: ``topdown_render`` of every tile mosaicked as a GDAL VRT over the
  per-tile GeoTIFFs (:mod:`farm_pipeline.scene.region_render`):
  ``<root>/region_render/<region>.vrt`` (paths relative to it: ``../topdown_render/<key>.tif``),
  manifest ``region_render.json`` with ``render_seam_step`` / ``render_away_step`` per region.

A tile whose artifact is missing is left out (counted in the manifest), so the assets can be
run while the tiles are still being materialised.
"""

import json

from dagster import AssetExecutionContext, DataVersion, MetadataValue, Output, asset

from farm_pipeline.core import seams as seam_geo
from farm_pipeline.core.atomic import write_bytes_atomic
from farm_pipeline.core.tiles import KEY_RE
from farm_pipeline.core.versioning import code_version
from farm_pipeline.environment import road_region
from farm_pipeline.fields import region_fields as rfields
from farm_pipeline.io.raster import read_geoparquet, write_geoparquet
from farm_pipeline.scene import region_render as mosaic
from resources.regions import RegionCatalog

from .common import fail_fast, timer
from .partitions import TILES
from .region_state import region_deps

_ROADS_VERSION = code_version(road_region, seam_geo)
_RENDER_VERSION = code_version(mosaic, seam_geo)
_FIELDS_VERSION = code_version(rfields)

#: the seam-join and snap distances of the road stitch (metres)
SNAP_M, JOIN_M = 3.0, 12.0
#: the "away from seams" offset of render_seam_step (metres)
AWAY_M = 20.0


def _root(context):
    root = getattr(context.resources.io_manager, "root", None)
    if root is None:
        raise ValueError(f"{context.asset_key.to_user_string()} needs the FarmArtifactIOManager (with a root folder)")
    from upath import UPath

    return UPath(root)


def _region_tiles(context, regions: RegionCatalog):
    """``{region: [Tile, ...]}`` of the registered tile keys (plain tile keys only, sorted)."""
    registered = set(context.instance.get_dynamic_partitions(TILES))
    out = {}
    for name in sorted(regions.regions()):
        _, grid = regions.grid(name)
        tiles = [t for t in grid.tiles() if t.key in registered and KEY_RE.fullmatch(t.key)]
        out[name] = tiles
    return out


def region_overlaps(regions: RegionCatalog) -> dict[str, list[str]]:
    """``{region: [other regions whose raster extent overlaps it, same CRS]}`` (only regions with
    an overlap). Regions are stitched separately and never merged with each other (docs/REGION.md
    §8): where two overlap, each region asset still gives each its own result and its manifest
    names the overlap, so the double coverage is visible instead of silently mosaicked twice."""
    from pyproj import CRS

    ext = {}
    for name in sorted(regions.regions()):
        info, grid = regions.grid(name)
        t = grid.transform
        x0, y1 = t * (0, 0)
        x1, y0 = t * (grid.width, grid.height)
        ext[name] = (CRS.from_user_input(info.crs), (x0, y0, x1, y1))
    out: dict[str, list[str]] = {}
    names = sorted(ext)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            if ext[a][0] == ext[b][0] and seam_geo.overlapping([(a, ext[a][1]), (b, ext[b][1])]):
                out.setdefault(a, []).append(b)
                out.setdefault(b, []).append(a)
    return out


def _local(p) -> str:
    if getattr(p, "protocol", "") not in ("", "file", "local"):
        raise ValueError(f"{p}: region assets read and write a local artifact root only")
    return p.path


def _warn_overlaps(context, regions) -> dict[str, list[str]]:
    ov = region_overlaps(regions)
    for name, others in sorted(ov.items()):
        context.log.warning(f"region {name!r} overlaps {others}: regions are processed separately, never merged "
                            "(the overlap is rendered and stitched once per region)")
    return ov


@asset(group_name="region", code_version=_ROADS_VERSION, deps=region_deps("road_nodes", "road_edges"),
       required_resource_keys={"io_manager", "regions"},
       description="One road graph per region: the per-tile road graphs clipped to their cores, joined across "
                   "seams (snap, gap join, dedupe), stable region-wide ids; GeoParquet per region.")
@fail_fast
def region_road_graph(context: AssetExecutionContext) -> dict:
    regions: RegionCatalog = context.resources.regions
    root = _root(context)
    out_dir = root / "region_road_graph"
    out = {}
    overlaps = _warn_overlaps(context, regions)
    with timer() as t:
        for name, tiles in _region_tiles(context, regions).items():
            info, _ = regions.grid(name)
            missing = []

            def read():
                for tile in tiles:
                    pn = root / "road_nodes" / f"{tile.key}.parquet"
                    pe = root / "road_edges" / f"{tile.key}.parquet"
                    if not (pn.exists() and pe.exists()):
                        missing.append(tile.key)
                        continue
                    yield road_region.TileRoads(tile.key, tuple(tile.core_bounds), read_geoparquet(_local(pn)),
                                                read_geoparquet(_local(pe)))

            nodes, edges, st = road_region.stitch_road_graphs(read(), crs=info.crs, snap_m=SNAP_M, join_m=JOIN_M)
            present = [tl for tl in tiles if tl.key not in set(missing)]
            seams = seam_geo.interior_seams([tl.core_bounds for tl in present])
            out_dir.mkdir(parents=True, exist_ok=True)
            write_geoparquet(nodes, _local(out_dir / f"{name}.nodes.parquet"))
            write_geoparquet(edges, _local(out_dir / f"{name}.edges.parquet"))
            out[name] = {**st, "tiles_missing": len(missing), "overlaps_regions": overlaps.get(name, []),
                         "nodes_file": f"{name}.nodes.parquet",
                         "edges_file": f"{name}.edges.parquet",
                         "road_seam_breaks": road_region.seam_breaks(nodes, edges, seams, tol_m=SNAP_M),
                         "length_m": round(float(edges.geometry.length.sum()), 3) if len(edges) else 0.0}
    context.add_output_metadata({
        "seconds": round(t(), 3),
        "regions": MetadataValue.json(sorted(out)),
        "edges": int(sum(v["edges"] for v in out.values())),
        "road_seam_breaks": int(sum(v["road_seam_breaks"] for v in out.values())),
    })
    return out


@asset(group_name="region", code_version=_RENDER_VERSION, deps=region_deps("topdown_render"),
       required_resource_keys={"io_manager", "regions"},
       description="topdown_render of every tile of a region as one GDAL VRT (tile cores, then each tile's "
                   "instances overhanging into its neighbours; mask = rendered tiles), and the mean colour step "
                   "across seams against 20 m away (render_seam_step).")
@fail_fast
def region_render(context: AssetExecutionContext) -> dict:
    regions: RegionCatalog = context.resources.regions
    import rasterio

    root = _root(context)
    out_dir = root / "region_render"
    out = {}
    overlaps = _warn_overlaps(context, regions)
    with timer() as t:
        for name, tiles in _region_tiles(context, regions).items():
            info, grid = regions.grid(name)
            items, missing = [], 0
            for tile in tiles:
                p = root / "topdown_render" / f"{tile.key}.tif"
                if not p.exists():
                    missing += 1
                    continue
                over = None
                po = root / mosaic.OVERHANG_FOLDER / f"{tile.key}.tif"  # the sidecar of topdown_render
                if po.exists():
                    with rasterio.open(_local(po)) as ds:  # header only
                        over = (f"../{mosaic.OVERHANG_FOLDER}/{tile.key}.tif", ds.transform, ds.width, ds.height,
                                tuple(ds.block_shapes[0][::-1]))
                with rasterio.open(_local(p)) as ds:  # header only
                    items.append(mosaic.RenderTile(f"../topdown_render/{tile.key}.tif",
                                                          tuple(tile.core_bounds), ds.transform, ds.width, ds.height,
                                                          tuple(ds.block_shapes[0][::-1]), overhang=over))
            if not items:
                out[name] = {"tiles": 0, "tiles_missing": missing, "vrt": None}
                continue
            crs_wkt = rasterio.crs.CRS.from_user_input(info.crs).to_wkt()
            xml, g = mosaic.vrt_xml(items, crs_wkt)
            out_dir.mkdir(parents=True, exist_ok=True)
            vrt = out_dir / f"{name}.vrt"
            write_bytes_atomic(_local(vrt), xml.encode())
            away = max(1, round(AWAY_M / grid.pixel_size))
            st = mosaic.seam_step(_local(vrt), mosaic.seams_px([i.core_bounds for i in items], g), away)
            out[name] = {"tiles": len(items), "tiles_missing": missing, "overlaps_regions": overlaps.get(name, []),
                         "vrt": f"{name}.vrt",
                         "width": g["width"], "height": g["height"], "transform": list(g["transform"]),
                         "away_m": AWAY_M, **st}
    context.add_output_metadata({
        "seconds": round(t(), 3),
        "regions": MetadataValue.json(sorted(out)),
        "render_seam_step": MetadataValue.json({k: v.get("render_seam_step") for k, v in out.items()}),
        "render_away_step": MetadataValue.json({k: v.get("render_away_step") for k, v in out.items()}),
    })
    return json.loads(json.dumps(out))


def _field_views(root, tiles, cfg, missing):
    """:class:`rfields.TileFieldView` of each tile with its phase-A field artifacts, read one at a
    time, sorted by (row, col) (what :func:`rfields.merge_region_fields` holds: two tile rows)."""
    import pandas as pd

    from farm_pipeline.editing import edits_for_tile
    from farm_pipeline.fields.layout import resolve_field_edits
    from farm_pipeline.io.raster import read_geotiff

    from .edits import region_edits

    edits = region_edits(cfg)
    for tile in sorted(tiles, key=lambda t: (t.row, t.col)):
        pl = root / "layer_masks" / f"{tile.key}.tif"
        pc = root / "field_subcategories" / f"{tile.key}.parquet"
        po = root / "orientation_map" / f"{tile.key}.tif"
        if not (pl.exists() and pc.exists()):
            missing.append(tile.key)
            continue
        lm = read_geotiff(_local(pl))
        ids = lm.band("field_id").astype("int32")
        om = read_geotiff(_local(po)) if po.exists() else None
        ed = resolve_field_edits(edits_for_tile(edits, tile), ids, lm.transform)
        yield rfields.TileFieldView(
            tile.key, ids, lm.transform, tile.core_in_halo,
            pd.read_parquet(_local(pc), columns=["field_id", "crop", "subcategory", "ground_r", "ground_g",
                                                 "ground_b", "edited"]),
            None if om is None else om.band("angle"), None if om is None else om.band("confidence"), ed)


@asset(group_name="region", code_version=_FIELDS_VERSION,
       deps=region_deps("layer_masks", "field_subcategories", "orientation_map", "field_layout_edits"),
       required_resource_keys={"io_manager", "regions"},
       description="Fields merged across tile seams (overlap of the tiles' halos), one region-wide id each, and "
                   "one crop / template / ground colour / row direction / layout edit per field crossing a seam "
                   "(docs/REGION.md §5); parquet per region, read by each tile's tile_fields cut. "
                   "DataVersion = hash of the tables.")
@fail_fast
def region_fields(context: AssetExecutionContext):
    import hashlib

    regions: RegionCatalog = context.resources.regions
    root = _root(context)
    out_dir = root / "region_fields"
    out, h = {}, hashlib.sha256()
    with timer() as t:
        for name, tiles in _region_tiles(context, regions).items():
            missing: list[str] = []
            table, st = rfields.merge_region_fields(_field_views(root, tiles, regions.region(name), missing))
            out_dir.mkdir(parents=True, exist_ok=True)
            path = out_dir / f"{name}.parquet"
            table.to_parquet(_local(path), index=False)
            h.update(name.encode())
            h.update(table.to_csv(index=False).encode())
            out[name] = {**st, "tiles_missing": len(missing), "file": f"{name}.parquet"}
    context.add_output_metadata({
        "seconds": round(t(), 3),
        "regions": MetadataValue.json(sorted(out)),
        "crossing_fields": int(sum(v["crossing"] for v in out.values())),
    })
    return Output(out, data_version=DataVersion(h.hexdigest()[:32]))


ASSETS = [region_road_graph, region_fields, region_render]
