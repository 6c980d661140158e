"""Segmentation assets (paper section 4): region masks -> region labels -> layers.

Thin wrappers around :mod:`farm_pipeline.segmentation.proposals`, :mod:`farm_pipeline.segmentation.classifier` and
:mod:`farm_pipeline.segmentation.layers`; the model weights come from the ``models`` resource
(:class:`resources.models.ModelWeights`).
"""

import numpy as np
from dagster import AssetExecutionContext, MetadataValue, asset

import logging

from farm_pipeline.segmentation import classifier as classify
from farm_pipeline.segmentation import features
from farm_pipeline.segmentation import fieldnet
from farm_pipeline.segmentation import layers
from farm_pipeline.segmentation import proposals as segment
from farm_pipeline.segmentation import water
from farm_pipeline.segmentation import buildings
from farm_pipeline.core.geo import GeoRaster
from farm_pipeline.core.versioning import code_version
from resources.models import ModelWeights
from resources.regions import RegionCatalog

from .common import (COG, add_metadata, fail_fast, preview_md, run_config, stage_params, tile_context, tile_metadata,
                     tile_of, timer)
from .partitions import tiles_partitions

_SEG_VERSION = code_version(segment, fieldnet, params=segment.SegmentParams)
_CLS_VERSION = code_version(classify, features)
_LAYER_VERSION = code_version(layers, water, buildings,
                              params=[layers.LayerParams, water.WaterParams, buildings.BuildingParams])

RegionMaskConfig = run_config(
    "RegionMaskConfig", segment.SegmentParams,
    ["work_pixel_size", "superpixel_m", "smooth_m", "merge_threshold", "edge_weight", "min_area_m2",
     "small_area_m2", "sam_points_per_side"],
    doc="Classical proposer parameters (defaults tuned on the shared NAIP scenes); SAM when "
        "``models.sam_checkpoint`` is set.")

LayerConfig = run_config("LayerConfig", layers.LayerParams,
                         ["min_field_m2", "min_tree_m2", "linear_max_width_m", "linear_min_elongation"])


def layer_params(cfg, config=None) -> layers.LayerParams:
    """Layer parameters of every asset that builds or rebuilds layers: the region's
    ``params.layers``, then the run config."""
    return stage_params(cfg.params.layers, config)


def _with_vector_footprints(context, cfg, imagery_tile: GeoRaster, bld, valid):
    import rasterio.features

    from farm_pipeline.io.vectors import read_building_footprints

    H, W = imagery_tile.data.shape[1:]
    t = imagery_tile.transform
    bounds = (t.c, t.f + t.e * H, t.c + t.a * W, t.f)
    fp, warnings = read_building_footprints(cfg.building_vectors_path, crs=imagery_tile.crs, bounds=bounds,
                                            declared_crs=cfg.building_vectors.crs, layer=cfg.building_vectors.layer)
    for w in warnings:
        context.log.warning(f"{context.partition_key}: {w}")
    ids = np.zeros((H, W), np.int32)
    if len(fp):
        ids = rasterio.features.rasterize([(g, k) for k, g in enumerate(fp.geometry.values, start=1)],
                                          out_shape=(H, W), transform=t, fill=0, dtype="int32")
    return buildings.with_footprints(bld, ids, valid=valid)


def _layers_of(raster: GeoRaster, p: layers.LayerParams) -> layers.Layers:
    wid = raster.band("water_id") if "water_id" in raster.band_names else None
    bid = raster.band("building_id") if "building_id" in raster.band_names else None
    return layers.layers_from_rasters(raster.band("class"), raster.band("field_id"), raster.band("tree_region_id"),
                                      raster.pixel_size, p, valid=raster.valid, water_ids=wid, building_ids=bid)


@asset(partitions_def=tiles_partitions, metadata=COG, group_name="segmentation", code_version=_SEG_VERSION,
       description="Non-overlapping region masks over tile+halo (sec. 4 stage 1): SAM automatic masks when a "
                   "checkpoint is configured; else field instances of the field network (extent, boundary, "
                   "distance -> watershed + boundary merging) with the classical proposer's regions elsewhere; "
                   "band field_prob = P(field) x 255.")
@fail_fast
def region_masks(context: AssetExecutionContext, config: RegionMaskConfig, imagery_tile: GeoRaster,
                 models: ModelWeights, regions: RegionCatalog) -> GeoRaster:
    cfg, tile = tile_of(context, regions)
    p = stage_params(cfg.params.segmentation, config)
    ctx = tile_context(cfg, tile, imagery=imagery_tile)
    rgb, valid, ps = ctx.image(), ctx.valid, ctx.pixel_size
    field_model = models.field_model()
    proposer = "sam " + models.sam_model_type if models.uses_sam else "classical"
    if field_model is not None and not fieldnet.in_trained_range(ps):
        logging.getLogger(__name__).warning(
            "%s: pixel size %.3g m is outside the field network's range %s m; using the classical proposer",
            context.partition_key, ps, fieldnet.TRAINED_PIXEL_RANGE)
        context.log.warning(f"pixel size {ps:.3g} m outside the field network's range "
                            f"{fieldnet.TRAINED_PIXEL_RANGE} m: classical proposer")
        proposer = f"classical (pixel size {ps:.3g} m outside the field network's range)"
        field_model = None
    prob = None
    with timer() as t:
        if models.uses_sam:
            labels = segment.sam_regions(rgb, models.sam_checkpoint, models.sam_model_type, valid=valid,
                                         pixel_size=ps, points_per_side=p.sam_points_per_side, device=models.device)
        elif field_model is not None:
            labels, prob, n_fields = fieldnet.field_regions(rgb, valid, ps, field_model, p,
                                                            classifier=models.classifier(), resnet=models.resnet())
            proposer = f"field network ({n_fields} field instances) + classical elsewhere"
        else:
            labels = segment.propose_regions(rgb, valid, ps, p)
    bands = [labels.astype(np.int32)] + ([prob.astype(np.int32)] if prob is not None else [])
    names = ("region_id",) + (("field_prob",) if prob is not None else ())
    out = GeoRaster(np.stack(bands), imagery_tile.transform, imagery_tile.crs, nodata=0,
                    band_names=names, valid=valid)
    add_metadata(context, {
        "tile": context.partition_key,
        "seconds": round(t(), 3),
        "proposer": proposer,
        "n_regions": int(labels.max()),
        "preview": preview_md(layers.preview_regions(rgb, labels), "region masks"),
    })
    return out


@asset(partitions_def=tiles_partitions, group_name="segmentation", code_version=_CLS_VERSION,
       description="Eq. (1) Y = c(f(I ⊙ M)): field / tree / background per region, with class probabilities.")
@fail_fast
def region_labels(context: AssetExecutionContext, imagery_tile: GeoRaster, region_masks: GeoRaster,
                  models: ModelWeights):
    rgb = imagery_tile.rgb()
    labels = region_masks.band("region_id")
    prob = region_masks.band("field_prob") if "field_prob" in region_masks.band_names else None
    with timer() as t:
        df = classify.classify_regions(rgb, labels, imagery_tile.pixel_size, models.classifier(), models.resnet(),
                                       field_prob=prob)
    counts = df["label"].value_counts().to_dict()
    lut = np.zeros(int(labels.max(initial=0)) + 1, np.uint8)
    lut[df["region_id"].to_numpy()] = [{"background": 0, "field": 1, "tree": 2}[v] for v in df["label"]]
    add_metadata(context, {
        "tile": context.partition_key,
        "seconds": round(t(), 3),
        "n_regions": len(df),
        "counts": MetadataValue.json({k: int(v) for k, v in counts.items()}),
        "preview": preview_md(layers.preview_classes(rgb, lut[labels], valid=labels > 0), "region labels"),
    })
    return df


@asset(partitions_def=tiles_partitions, metadata=COG, group_name="segmentation", code_version=_LAYER_VERSION,
       description="Layer rasters over tile+halo: class (0 background, 1 field, 2 tree, 3 water, 4 built-up), "
                   "field_id, tree_region_id, water_id, building_id (water: NDWI where the imagery has a NIR band, "
                   "else colour and texture; built-up: farmstead buildings and yards; extensions beyond the paper).")
@fail_fast
def layer_masks(context: AssetExecutionContext, config: LayerConfig, imagery_tile: GeoRaster,
                region_masks: GeoRaster, region_labels, regions: RegionCatalog) -> GeoRaster:
    cfg, _ = tile_of(context, regions)
    rgb = imagery_tile.rgb()
    p = layer_params(cfg, config)
    nir = imagery_tile.band("nir") if "nir" in imagery_tile.band_names else None
    with timer() as t:
        lay = layers.build_layers(region_masks.band("region_id"), region_labels, rgb, imagery_tile.pixel_size, p)
        wmask, wmethod = water.detect_water(rgb, imagery_tile.pixel_size, nir=nir, valid=lay.valid,
                                            params=stage_params(cfg.params.water))
        lay = layers.with_water(lay, wmask, p)
        bld = buildings.detect_buildings(rgb, imagery_tile.pixel_size, nir=nir, valid=lay.valid, exclude=wmask,
                                         params=stage_params(cfg.params.buildings))
        if cfg.building_vectors is not None:  # trusted footprints (issue 21), rasterised on the tile grid
            bld = _with_vector_footprints(context, cfg, imagery_tile, bld, lay.valid)
        lay = layers.with_built(lay, bld.built, bld.building_ids, p)
    data = np.stack([lay.class_map.astype(np.int32), lay.field_ids, lay.tree_region_ids, lay.water_ids,
                     lay.building_ids])
    valid = region_masks.valid
    area = float(imagery_tile.pixel_size) ** 2
    add_metadata(context, {
        "tile": context.partition_key,
        "seconds": round(t(), 3),
        "field_share": float((lay.class_map == 1).mean()),
        "tree_share": float((lay.class_map == 2).mean()),
        "background_m2": float(lay.background.sum() * area),
        "n_fields": int(lay.field_ids.max(initial=0)),
        "n_tree_regions": int(lay.tree_region_ids.max(initial=0)),
        "water_share": float((lay.class_map == layers.CLASS_WATER).mean()),
        "n_water_bodies": int(lay.water_ids.max(initial=0)),
        "water_method": wmethod,
        "built_share": float((lay.class_map == layers.CLASS_BUILT).mean()),
        "n_buildings": int(len(np.unique(lay.building_ids)) - (1 if (lay.building_ids == 0).any() else 0)),
        "building_method": bld.method,
        "preview": preview_md(layers.preview_classes(rgb, lay.class_map, lay.field_ids, valid=lay.valid), "layers"),
    })
    return GeoRaster(data, region_masks.transform, region_masks.crs, nodata=None,
                     band_names=("class", "field_id", "tree_region_id", "water_id", "building_id"), valid=valid)


@asset(partitions_def=tiles_partitions, group_name="segmentation", code_version=_LAYER_VERSION,
       description="Field polygons (field_id, area_m2) whose representative point lies in the tile core.")
@fail_fast
def field_polygons(context: AssetExecutionContext, config: LayerConfig, layer_masks: GeoRaster,
                   imagery_tile: GeoRaster, regions: RegionCatalog):
    cfg, tile = tile_of(context, regions)
    with timer() as t:
        fields, _ = layers.to_geodataframes(_layers_of(layer_masks, layer_params(cfg, config)), layer_masks.transform,
                                           layer_masks.crs,
                                            keep_in=tile.core_bounds)
    fields["tile"] = tile.key
    add_metadata(context, {
        **tile_metadata(tile, t()),
        "n_fields": len(fields),
        "area_m2_total": float(fields["area_m2"].sum()) if len(fields) else 0.0,
        "preview": preview_md(layers.preview_fields(imagery_tile.rgb(), layer_masks.band("field_id"),
                                                    valid=layer_masks.valid), "field instances"),
    })
    return fields


@asset(partitions_def=tiles_partitions, group_name="segmentation", code_version=_LAYER_VERSION,
       description="Tree regions classified clustered (woodlot) or linear (tree line) by shape, anchored in the core.")
@fail_fast
def tree_regions(context: AssetExecutionContext, config: LayerConfig, layer_masks: GeoRaster,
                 regions: RegionCatalog):
    cfg, tile = tile_of(context, regions)
    with timer() as t:
        lay = _layers_of(layer_masks, layer_params(cfg, config))
        _, trees = layers.to_geodataframes(lay, layer_masks.transform, layer_masks.crs, keep_in=tile.core_bounds)
    trees["tile"] = tile.key
    kinds = trees["kind"].value_counts().to_dict() if len(trees) else {}
    add_metadata(context, {
        **tile_metadata(tile, t()),
        "n_tree_regions": len(trees),
        "kinds": MetadataValue.json({k: int(v) for k, v in kinds.items()}),
    })
    return trees


ASSETS = [region_masks, region_labels, layer_masks, field_polygons, tree_regions]
