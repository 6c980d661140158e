"""Edits as versioned inputs: observable source assets with one data version per tile.

An edit has parts read by different stages, so each part is its own source and an edit
re-runs only what reads it (farm_pipeline.edits.EDIT_PARTS):

* ``field_crop_edits``: a field's crop (``field_subcategories`` and what follows it);
* ``field_layout_edits``: a field's row / plant spacing, growth stage, vitality offset
  (``strands``, ``crop_instances``);
* ``tile_edits``: region-wide parameters and road hints (``tree_points``, ``grass_layer``,
  ``road_graph``).

A source's data version for a tile is the hash of its part of the edits touching the tile
(:func:`farm_pipeline.edits.tile_edits_version`).  After an edit and an observation,
Dagster marks stale only the touched tiles' assets downstream of the changed part.
"""

from dagster import DataVersion, DataVersionsByPartition, observable_source_asset

from farm_pipeline.edits import Edits, load_edits, tile_edits_version
from resources.regions import RegionCatalog

from .partitions import TILES, tiles_partitions


def region_edits(cfg) -> Edits:
    return load_edits(cfg.edits_path)


def _versions(context, regions: RegionCatalog, parts) -> DataVersionsByPartition:
    keys = context.instance.get_dynamic_partitions(TILES)
    cache: dict[str, Edits] = {}
    versions = {}
    for key in keys:
        cfg, tile = regions.tile(key)
        if cfg.name not in cache:
            cache[cfg.name] = region_edits(cfg)
        versions[key] = DataVersion(tile_edits_version(cache[cfg.name], tile, parts))
    return DataVersionsByPartition(versions)


#: source asset -> the edit parts it versions
SOURCE_PARTS = {"field_crop_edits": ("crop",), "field_layout_edits": ("layout",), "tile_edits": ("region", "roads")}


@observable_source_asset(partitions_def=tiles_partitions, group_name="edits",
                         description="Crop edits of the fields of each tile (data version = hash of them).")
def field_crop_edits(context, regions: RegionCatalog):
    return _versions(context, regions, SOURCE_PARTS["field_crop_edits"])


@observable_source_asset(partitions_def=tiles_partitions, group_name="edits",
                         description="Row / plant spacing, growth stage and vitality offset edits of the fields "
                                     "of each tile (data version = hash of them).")
def field_layout_edits(context, regions: RegionCatalog):
    return _versions(context, regions, SOURCE_PARTS["field_layout_edits"])


@observable_source_asset(partitions_def=tiles_partitions, group_name="edits",
                         description="Region-wide edits (trees, grass) and road hints touching each tile "
                                     "(data version = hash of them).")
def tile_edits(context, regions: RegionCatalog):
    return _versions(context, regions, SOURCE_PARTS["tile_edits"])


EDIT_SOURCES = [field_crop_edits, field_layout_edits, tile_edits]
ASSETS = list(EDIT_SOURCES)
