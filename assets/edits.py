"""Edits as versioned inputs: observable source assets with one data version per tile.

An edit has parts read by different stages, so each part is its own source and an edit
re-runs only what reads it (farm_pipeline.editing.EDIT_PARTS):

* ``field_crop_edits``: a field's crop (``field_subcategories`` and what follows it);
* ``field_layout_edits``: a field's row / plant spacing, growth stage, vitality offset
  (``strands``, ``crop_instances``);
* ``tile_edits``: region-wide parameters and road hints (``tree_points``, ``grass_layer``,
  ``road_graph``).

A source's data version for a tile is the hash of its part of the edits touching the tile
(:func:`farm_pipeline.editing.tile_edits_version`).  After an edit and an observation,
Dagster marks stale only the touched tiles' assets downstream of the changed part.
"""

from dagster import DataVersion, DataVersionsByPartition, observable_source_asset

from farm_pipeline.editing import Edits, load_region_edits, tile_edits_version
from farm_pipeline.core.errors import InputError
from farm_pipeline.core.tiles import parse_tile_key
from resources.regions import RegionCatalog

from .partitions import TILES, tiles_partitions


def region_edits(cfg) -> Edits:
    """The region's edits, validated (schema, and crops against its crop table)."""
    return load_region_edits(cfg)


def _versions(context, regions: RegionCatalog, parts) -> DataVersionsByPartition:
    """Data versions of the tiles of this catalog's regions.

    The instance may hold partitions of regions this code location does not serve (the edit
    CLI serves one region; ``run_sample.sh`` registers both samples) or keys that are no
    longer tiles of their region's grid: those are skipped, their data version left as it
    was, never an error.
    """
    keys = context.instance.get_dynamic_partitions(TILES)
    known = regions.regions()
    cache: dict[str, Edits] = {}
    versions = {}
    skipped: dict[str, int] = {}
    for key in keys:
        try:
            name = parse_tile_key(key)[0]
            if name not in known:
                raise InputError(key, "region not in this catalog")
            cfg, tile = regions.tile(key)
        except InputError:
            region = key.split("__")[0]
            skipped[region] = skipped.get(region, 0) + 1
            continue
        if cfg.name not in cache:
            cache[cfg.name] = region_edits(cfg)
        versions[key] = DataVersion(tile_edits_version(cache[cfg.name], tile, parts))
    if skipped:
        context.log.info(f"not observed (region not served here, or not a tile of its grid): "
                         f"{', '.join(f'{r}: {n}' for r, n in sorted(skipped.items()))} partition(s)")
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
