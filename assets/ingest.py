"""Ingestion assets: the tile's imagery and elevation over tile+halo."""


import numpy as np
from dagster import AssetExecutionContext, MetadataValue, asset

from farm_pipeline.viz import preview
from farm_pipeline.io import raster as raster_io
from farm_pipeline.io.raster import open_imagery, read_tile_elevation, read_tile_imagery
from farm_pipeline.core.versioning import code_version
from resources.regions import RegionCatalog

from .common import add_metadata, fail_fast, preview_md, tile_metadata, tile_of, timer
from .partitions import tiles_partitions

_VERSION = code_version(raster_io)


@asset(partitions_def=tiles_partitions, group_name="ingest", code_version=_VERSION,
       description="RGB (+ extra bands such as NIR) uint8 over tile+halo, windowed read; nodata masked.")
@fail_fast
def imagery_tile(context: AssetExecutionContext, regions: RegionCatalog):
    cfg, tile = tile_of(context, regions)
    with timer() as t:
        raster = read_tile_imagery(cfg, tile)
    info = open_imagery(cfg)
    add_metadata(context, {
        **tile_metadata(tile, t()),
        "shape": MetadataValue.json(list(raster.data.shape)),
        "bands": MetadataValue.json(list(raster.band_names)),
        "crs": str(info.crs.to_string() if info.georeferenced or cfg.crs else "local metric"),
        "pixel_size_m": float(raster.pixel_size),
        "valid_share": float(raster.valid.mean()),
        **({"alpha_band": info.alpha_choice} if info.alpha_choice else {}),
        "preview": preview_md(raster.rgb(), "imagery"),
    })
    return raster


@asset(partitions_def=tiles_partitions, group_name="ingest", code_version=_VERSION,
       description="DEM resampled onto the tile+halo grid (metres, nodata filled, reprojected to the imagery CRS); "
                   "flat when the region has no DEM.")
@fail_fast
def elevation_tile(context: AssetExecutionContext, regions: RegionCatalog):
    cfg, tile = tile_of(context, regions)
    info = open_imagery(cfg)
    with timer() as t:
        dem = read_tile_elevation(cfg, tile, info.crs)
    z = dem.data[0]
    md = {
        **tile_metadata(tile, t()),
        "min_m": float(np.min(z)),
        "max_m": float(np.max(z)),
        "terrain": dem.tags.get("flat") or "from DEM",
        "preview": preview_md(preview.scalar_to_rgb(z), "elevation"),
    }
    if dem.tags.get("flat"):
        if cfg.elevation_path is not None:  # a DEM is configured but does not cover this tile
            md["dem_coverage"] = "not covered: flat terrain at 0 m"
            context.log.warning(f"{tile.key}: {dem.tags['flat']}")
        else:
            context.log.info(f"{tile.key}: {dem.tags['flat']}")
    add_metadata(context, md)
    return dem


ASSETS = [imagery_tile, elevation_tile]
