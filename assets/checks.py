"""Asset checks on each layer (thin: the logic is in farm_pipeline.checks).

Blocking checks stop the tile's run before downstream output would be wrong.
"""

import numpy as np
from dagster import AssetCheckResult, AssetCheckSeverity, AssetIn, asset_check

from farm_pipeline import checks
from farm_pipeline.core.croptable import field_crops, load_crop_table
from farm_pipeline.core.geo import GeoRaster
from resources.regions import RegionCatalog

from .fields import crop_instances, strands
from .common import fail_fast
from .partitions import tiles_partitions
from .scene import tile_scene
from .segmentation import layer_masks


def _result(passed, msg, stats, severity=AssetCheckSeverity.ERROR):
    return AssetCheckResult(passed=bool(passed), description=msg, metadata=stats,
                            severity=severity)


@asset_check(asset=layer_masks, partitions_def=tiles_partitions, blocking=True,
             description="fields, trees, water, built-up and background partition the tile; ids sit exactly on their class")
@fail_fast
def layer_masks_partition_tile(layer_masks: GeoRaster):
    return _result(*checks.check_layer_partition(layer_masks.band("class"), layer_masks.band("field_id"),
                                                 layer_masks.band("tree_region_id"), layer_masks.valid,
                                                 water_id=(layer_masks.band("water_id")
                                                           if "water_id" in layer_masks.band_names else None),
                                                 building_id=(layer_masks.band("building_id")
                                                              if "building_id" in layer_masks.band_names else None)))


@asset_check(asset=strands, partitions_def=tiles_partitions, blocking=True, additional_ins={"field_polygons": AssetIn("field_polygons")},
             description="dense strands lie inside their field (1.5 m tolerance)")
@fail_fast
def strands_inside_fields(strands, field_polygons):
    dense = strands[strands["kind"] == "dense"] if len(strands) else strands
    return _result(*checks.check_strands_in_fields(dense, field_polygons))


@asset_check(asset=crop_instances, partitions_def=tiles_partitions, additional_ins={"layer_masks": AssetIn("layer_masks"),
                                                   "tile_fields": AssetIn("tile_fields")},
             required_resource_keys={"io_manager", "regions"},
             description="plants per m² of each crop within [0.25, 4] x 1 / (row spacing x plant spacing)")
@fail_fast
def crop_density_in_bounds(context, layer_masks: GeoRaster, tile_fields):
    cfg, tile = context.resources.regions.tile(context.partition_key)
    table = load_crop_table(overrides=cfg.crops or None)
    ids = layer_masks.band("field_id")
    rs, cs = tile.core_in_halo
    core = ids[rs, cs]
    px_area = layer_masks.pixel_size ** 2
    crop_of = field_crops(tile_fields)
    fid, n = np.unique(core[core > 0], return_counts=True)
    area: dict[str, float] = {}
    for f, c in zip(fid, n):
        crop = crop_of.get(int(f))
        if crop is not None:
            area[crop] = area.get(crop, 0.0) + float(c) * px_area
    expected = {k: 1.0 / (p.row_spacing_m * p.plant_spacing_m) for k, p in table.items() if p.plant_spacing_m}
    # only the crop column of the plants (~1M rows): not the GeoDataFrame with a point per plant
    plant_crops = context.resources.io_manager.read_columns("crop_instances", context.partition_key, ["crop"])
    counts = plant_crops["crop"].value_counts().to_dict() if len(plant_crops) else {}
    return _result(*checks.check_instance_density(counts, area, expected), severity=AssetCheckSeverity.WARN)


@asset_check(asset=tile_scene, partitions_def=tiles_partitions, blocking=True,
             description="the tile glb is structurally valid glTF 2.0 with consistent EXT_mesh_gpu_instancing")
@fail_fast
def tile_scene_glb_valid(context, tile_scene: bytes, regions: RegionCatalog):
    _, tile = regions.tile(context.partition_key)
    x0, y0, x1, y1 = tile.core_bounds
    return _result(*checks.check_glb(tile_scene, size_xz=(x1 - x0, y1 - y0)))


CHECKS = [layer_masks_partition_tile, strands_inside_fields, crop_density_in_bounds, tile_scene_glb_valid]
