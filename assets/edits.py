"""Edits as a versioned input: an observable source asset with one data version per tile.

``tile_edits``'s data version for a tile is the hash of the edits that touch it
(farm_pipeline.edits.tile_edits_version).  Assets that use edits declare
``deps=[tile_edits]``; after an edit and an observation, Dagster marks stale only the
touched tiles' downstream assets.
"""

from dagster import DataVersion, DataVersionsByPartition, observable_source_asset

from farm_pipeline.edits import Edits, load_edits, tile_edits_version
from resources.regions import RegionCatalog

from .partitions import TILES, tiles_partitions


def region_edits(cfg) -> Edits:
    return load_edits(cfg.edits_path)


@observable_source_asset(partitions_def=tiles_partitions, group_name="edits",
                         description="User edits of the region touching each tile (data version = hash of them).")
def tile_edits(context, regions: RegionCatalog):
    keys = context.instance.get_dynamic_partitions(TILES)
    cache: dict[str, Edits] = {}
    versions = {}
    for key in keys:
        cfg, tile = regions.tile(key)
        if cfg.name not in cache:
            cache[cfg.name] = region_edits(cfg)
        versions[key] = DataVersion(tile_edits_version(cache[cfg.name], tile))
    return DataVersionsByPartition(versions)


ASSETS = [tile_edits]
