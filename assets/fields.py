"""Field PLM assets (paper section 5): subcategories, orientation map, strands, vitality, crops.

Thin wrappers around :mod:`farm_pipeline.fields`; every artifact of the section is its own
tile-partitioned asset:

``field_subcategories`` (5.1)  GeoDataFrame, one row per field of the tile+halo raster:
    subcategory (best template), crop, similarity to every template (``sim_<name>``),
    ``in_core`` (anchored in this tile), geometry where ``field_polygons`` has it.
``tile_fields`` (issue 16)     the tile's cut of ``region_fields`` (docs/REGION.md §5): ``field_subcategories``
    with one crop / template / ground colour, row angle and layout edits per field crossing a
    seam, ``region_field_id``, ``crossing``; DataVersion = hash of the cut. What the stages
    below read (the tile's own decisions where no ``region_fields`` exists).
``orientation_map`` (5.2.1)    GeoRaster bands ``angle`` (radians mod pi) and ``confidence``.
``strands`` (5.2.1-5.2.2)      GeoDataFrame LineStrings ``field_id, kind`` (sparse / deformed /
    dense), ``spacing_m``, ``rows_per_strand``, clipped to the tile core.
``vitality_map`` (5.3)         GeoRaster bands ``vitality`` in [0, 1] and ``ripe`` (1: the field
    is drawn at its crop's ripe stage, issue 21), NaN off fields and on
    harvested land / bare soil.
``crop_instances`` (5.3)       GeoDataFrame points with crop, model, stage, vitality, yaw,
    scale, height_m, z; anchored in the tile core.

Layer parameters come from the region config's ``params: {fields: {...}}``
(:class:`farm_pipeline.fields.layout.FieldPLMParams`) and the Dagster run config below;
per-field user edits (crop, spacings, growth stage, vitality offset) from the region's
edits file (``field_crop_edits`` for the crop, ``field_layout_edits`` for the rest).
"""


import math
import os
from typing import Literal

import geopandas as gpd
import numpy as np
import pandas as pd
from dagster import AssetExecutionContext, AssetKey, Config, DataVersion, MetadataValue, Output, asset
from pydantic import Field, create_model
from shapely import box as shp_box
from shapely.geometry import LineString

from farm_pipeline.core import croptable
from farm_pipeline.viz import preview
from farm_pipeline.editing import edits_for_tile
from farm_pipeline.fields import appearance, deform, dense, orientation, vitality
from farm_pipeline.fields import placement as crops
from farm_pipeline.fields import matching as templates
from farm_pipeline.fields import region_fields as rfields
from farm_pipeline.fields import layout as plm
from farm_pipeline.fields import strands as fstrands
from farm_pipeline.fields.placement import plants_frame
from farm_pipeline.io import plants as plants_io
from farm_pipeline.core.croptable import field_crops, load_crop_table
from farm_pipeline.fields.matching import classify_fields, field_ground_colours, region_templates
from farm_pipeline.core.memo import memo_for
from farm_pipeline.evaluation import variants
from farm_pipeline.core.geo import GeoRaster, pixel_to_world, world_to_pixel
from farm_pipeline.core.versioning import code_version
from resources.regions import RegionCatalog

from .common import (COG, add_metadata, cut_version, fail_fast, preview_md, run_config, stage_params, tile_context,
                     tile_metadata, tile_of, timer)
from .edits import field_crop_edits, field_layout_edits, region_edits
from .partitions import tiles_partitions

#: the stage's defaults: the field PLM parameters and the built-in crop table (crops.yaml is data
#: the field assets read, so a change to it is a change of their defaults)
_P = {"fields": plm.FieldPLMParams(), "crops": load_crop_table()}
_V_SUBCATEGORIES = code_version(templates, croptable, params=_P["crops"])
_V_ORIENTATION = code_version(orientation, plm, croptable, params=_P)
_V_TILE_FIELDS = code_version(rfields, croptable, params=_P["crops"])
_V_STRANDS = code_version(fstrands, deform, dense, plm, croptable, params=_P)
_V_VITALITY = code_version(vitality, appearance, plm, croptable, params=_P)
_V_CROPS = code_version(crops, plm, croptable, plants_io, params=_P)

_LAYOUT_FIELDS = ["strands.lam", "strands.alpha", "strands.epsilon", "deform.omega1", "deform.omega2",
                  "deform.iterations", "boundary_range_m", "seed_spacing_m", "min_confidence"]
FieldLayoutConfig = run_config(
    "FieldLayoutConfig", plm.FieldPLMParams, _LAYOUT_FIELDS,
    doc="Run-config knobs of the field PLM; defaults are the paper's values (sec. 5.2).")
StrandsConfig = run_config(
    "StrandsConfig", plm.FieldPLMParams, _LAYOUT_FIELDS,
    doc="Run-config knobs of the field PLM's strands; defaults are the paper's values (sec. 5.2). "
        "layout: random is Table 2's 'w/o crop layout' (farm_pipeline.evaluation.variants).",
    extra={"layout": (Literal["image", "random"], Field("image", description="image: rows from the image "
                      "(sec. 5.2); random: one seeded random direction per field (Table 2 ablation)"))})

VitalityConfig = run_config(
    "VitalityConfig", plm.FieldPLMParams, ["vitality_method"],
    doc="vitality_method: calibrated (product default) or decolorize (the paper's sec. 5.3).")

CropInstancesConfig = create_model(
    "CropInstancesConfig", __base__=Config, __module__=__name__,
    placement=(Literal["rows", "scatter"], Field("rows", description="rows: along the dense strands; scatter: "
                                                 "the foliage-tool baseline of Table 2")),
    vitality=(Literal["map", "constant", "field_mean", "random"],
              Field("map", description="map: the vitality map; constant: its tile mean (w/o vitality); "
                                       "field_mean: each field's mean (fair baseline); random: per plant")))
CropInstancesConfig.__doc__ = "Crop placement and vitality source (Table 2 rows; defaults: the product)."


def _params(cfg, config=None) -> plm.FieldPLMParams:
    """Region ``params.fields`` first; run-config values that differ from the defaults win."""
    return stage_params(cfg.params.fields, config)


def _field_edits(cfg, tile, layer_masks: GeoRaster, tile_fields=None) -> dict[int, dict]:
    """The tile's field edits; a field crossing a seam takes its region field's merged layout
    edits (``tile_fields``), so an edit of one part applies to the whole field."""
    ed = edits_for_tile(region_edits(cfg), tile)
    out = plm.resolve_field_edits(ed, layer_masks.band("field_id"), layer_masks.transform)
    for fid, e in rfields.region_layout_edits(tile_fields).items():
        out.setdefault(fid, {}).update(e)
    return out


def _lattice(tile, layer_masks: GeoRaster, tile_fields) -> dict:
    """Region row lattice of the tile's crossing fields, anchored at the region raster's origin."""
    rt = tile.raster_transform
    c, r = world_to_pixel(layer_masks.transform, [rt.c], [rt.f])
    return rfields.region_lattice(tile_fields, (float(c[0]), float(r[0])))


def _crop_table(cfg):
    return load_crop_table(overrides=cfg.crops or None)


def _overrides(table, field_crop, edits):
    out = {}
    for fid, e in edits.items():
        crop = field_crop.get(fid)
        if crop in table:
            c = plm.edited_crop(table[crop], e)
            if c is not table[crop]:
                out[fid] = c
    return out


@asset(partitions_def=tiles_partitions, group_name="fields", code_version=_V_SUBCATEGORIES, deps=[field_crop_edits],
       description="Sec. 5.1 texture matching: each field's best template (cosine similarity of the shared "
                   "texture features) and its similarity to every template; user crop edits override.")
@fail_fast
def field_subcategories(context: AssetExecutionContext, imagery_tile: GeoRaster, layer_masks: GeoRaster,
                        field_polygons, regions: RegionCatalog):
    cfg, tile = tile_of(context, regions)
    ids = layer_masks.band("field_id").astype(np.int32)
    rgb = imagery_tile.rgb()
    with timer() as t:
        table = _crop_table(cfg)
        crop_edits = {fid: e["crop"] for fid, e in _field_edits(cfg, tile, layer_masks).items() if e.get("crop")}
        df, templates = classify_fields(rgb, ids, imagery_tile.pixel_size, region_templates(cfg, table), table,
                                        crop_edits=crop_edits)
    geoms = {}
    if field_polygons is not None and len(field_polygons):
        geoms = dict(zip(field_polygons["field_id"].astype(int), field_polygons.geometry))
    df["in_core"] = df["field_id"].map(lambda f: int(f) in geoms)
    gdf = gpd.GeoDataFrame(df, geometry=[geoms.get(int(f)) for f in df["field_id"]], crs=layer_masks.crs)
    gdf["tile"] = tile.key
    counts = df.loc[df["in_core"], "subcategory"].value_counts().to_dict()
    notes = [n for n in df["note"] if n]
    add_metadata(context, {
        **tile_metadata(tile, t()),
        "n_fields": int(len(df)),
        "templates": MetadataValue.json({tp.name: tp.label for tp in templates}),
        "subcategories": MetadataValue.json({str(k): int(v) for k, v in counts.items()}),
        "edited_fields": int(df["edited"].sum()),
        "notes": MetadataValue.json(notes[:20]),
    })
    return gdf


def region_fields_path(context, region: str):
    """``<root>/region_fields/<region>.parquet`` of the IO manager's root (written by ``region_fields``)."""
    from .region import _local, _root

    return _local(_root(context) / "region_fields" / f"{region}.parquet")


@asset(partitions_def=tiles_partitions, group_name="fields", code_version=_V_TILE_FIELDS,
       deps=[AssetKey("region_fields")], required_resource_keys={"io_manager", "regions"},
       description="The tile's cut of region_fields (issue 16): field_subcategories with the region-wide crop, "
                   "template and ground colour of every field crossing a seam, its region id, row angle and "
                   "merged layout edits. DataVersion = hash of the cut, so a region_fields change makes stale "
                   "only the tiles whose cut changed. Without region_fields: the tile's own decisions.")
@fail_fast
def tile_fields(context: AssetExecutionContext, field_subcategories):
    from pathlib import Path

    cfg, tile = tile_of(context, context.resources.regions)
    path = region_fields_path(context, cfg.name)
    with timer() as t:
        region = pd.read_parquet(path, filters=[("tile", "==", tile.key)]) if Path(path).exists() else None
        gdf = rfields.apply_region_fields(field_subcategories, region, tile.key)
    n_cross = int(gdf["crossing"].sum()) if len(gdf) else 0
    version = cut_version(gdf)
    add_metadata(context, {
        **tile_metadata(tile, t()),
        "region_fields": "read" if region is not None else "missing (per-tile decisions)",
        "crossing_fields": n_cross,
        "cut_version": version,
    })
    return Output(gdf, data_version=DataVersion(version))


@asset(partitions_def=tiles_partitions, group_name="fields", code_version=_V_ORIENTATION,
       description="Sec. 5.2.1 orientation map (Chai et al. 2012 filter bank, >= 32 orientations, iterative "
                   "refinement) over the fields that can hold rows: bands angle (rad mod pi), confidence.")
@fail_fast
def orientation_map(context: AssetExecutionContext, config: FieldLayoutConfig, imagery_tile: GeoRaster,
                    layer_masks: GeoRaster, field_subcategories, regions: RegionCatalog) -> GeoRaster:
    cfg, tile = tile_of(context, regions)
    p = _params(cfg, config)
    ids = layer_masks.band("field_id").astype(np.int32)
    table = _crop_table(cfg)
    field_crop = field_crops(field_subcategories)
    with timer() as t:
        checks = plm.field_checks(ids, imagery_tile.pixel_size, field_crop, table, p,
                                  _overrides(table, field_crop, _field_edits(cfg, tile, layer_masks)))
        usable = [f for f, c in checks.items() if c[-1]]
        angle, conf = plm.fields_orientation(imagery_tile.rgb(), ids, imagery_tile.pixel_size, usable, p)
    m = np.isin(ids, usable)
    hue = preview.overlay(imagery_tile.rgb(), preview.scalar_to_rgb(np.where(m, angle, np.nan), 0, math.pi), 0.6, m)
    add_metadata(context, {
        **tile_metadata(tile, t()),
        "n_fields": len(usable),
        "mean_confidence": float(conf[m].mean()) if m.any() else 0.0,
        "preview": preview_md(hue, "orientation"),
    })
    return GeoRaster(np.stack([angle, conf]).astype(np.float32), layer_masks.transform, layer_masks.crs,
                     nodata=None, band_names=("angle", "confidence"), valid=layer_masks.valid)


def _to_world(transform, pts):
    x, y = pixel_to_world(transform, pts[:, 0], pts[:, 1])
    return np.stack([x, y], axis=1)


@asset(partitions_def=tiles_partitions, group_name="fields", code_version=_V_STRANDS, deps=[field_layout_edits],
       description="Sec. 5.2 strands: sparse (arc sampling, eq. 3), deformed (eq. 4, Adam) and dense (iterative "
                   "rule-based sampling at the crop's row spacing) LineStrings, clipped to the tile core.")
@fail_fast
def strands(context: AssetExecutionContext, config: StrandsConfig, imagery_tile: GeoRaster,
            layer_masks: GeoRaster, orientation_map: GeoRaster, tile_fields, regions: RegionCatalog):
    cfg, tile = tile_of(context, regions)
    p = _params(cfg, config)
    ids = layer_masks.band("field_id").astype(np.int32)
    table = _crop_table(cfg)
    field_crop = field_crops(tile_fields)
    ovr = _overrides(table, field_crop, _field_edits(cfg, tile, layer_masks, tile_fields))
    memo = memo_for("strands", tile.key)  # per-field results: an edit of one field redoes one field
    with timer() as t:
        if config.layout == "random":  # Table 2 "w/o crop layout"
            memo = None
            lay = variants.random_row_layout(imagery_tile.rgb(), ids, imagery_tile.pixel_size, field_crop, table, p,
                                             valid=layer_masks.valid, overrides=ovr, seed=cfg.seed,
                                             tile_key=tile.key)
        else:
            lay = plm.layout_fields(imagery_tile.rgb(), ids, imagery_tile.pixel_size, field_crop, table, p,
                                    valid=layer_masks.valid,
                                    orientation=(orientation_map.band("angle"), orientation_map.band("confidence")),
                                    overrides=ovr, memo=memo, lattice=_lattice(tile, layer_masks, tile_fields))
    if memo is not None:
        memo.prune()
    px = imagery_tile.pixel_size
    summ = lay.summary.set_index("field_id")
    core = shp_box(*tile.core_bounds)
    rows = []
    for fid, kind, pts in lay.strands:
        if len(pts) < 2:
            continue
        g = LineString(_to_world(layer_masks.transform, pts)).intersection(core)
        if g.is_empty:
            continue
        parts = list(g.geoms) if hasattr(g, "geoms") else [g]
        for part in parts:
            if part.geom_type == "LineString" and part.length > 0:
                rows.append((int(fid), kind, float(summ.loc[fid, "spacing_px"]) * px,
                             int(summ.loc[fid, "rows_per_strand"]), part))
    gdf = gpd.GeoDataFrame(pd.DataFrame(rows, columns=["field_id", "kind", "spacing_m", "rows_per_strand",
                                                        "geometry"]), geometry="geometry", crs=layer_masks.crs)
    gdf["tile"] = tile.key
    img = imagery_tile.rgb().copy()
    import cv2

    for fid, kind, pts in lay.strands:
        if kind in ("dense", "deformed") and len(pts) >= 2:
            cv2.polylines(img, [np.round(pts).astype(np.int32).reshape(-1, 1, 2)], False,
                          (255, 0, 0) if kind == "dense" else (255, 255, 0), 1)
    notes = {int(f): n for f, n in zip(lay.summary["field_id"], lay.summary["note"]) if n}
    add_metadata(context, {
        **tile_metadata(tile, t()),
        "counts": MetadataValue.json({k: int(v) for k, v in gdf["kind"].value_counts().to_dict().items()}),
        "fallback_fields": MetadataValue.json(
            [int(f) for f, s in zip(lay.summary["field_id"], lay.summary["orientation_source"])
             if s == "boundary_fallback"]),
        "field_notes": MetadataValue.json({str(k): v for k, v in list(notes.items())[:30]}),
        "step_seconds": MetadataValue.json({k: round(v, 3) for k, v in lay.step_seconds.items()}),
        "memo": MetadataValue.json({"hits": memo.hits, "misses": memo.misses} if memo is not None else None),
        "preview": preview_md(img, "strands"),
    })
    return gdf


@asset(partitions_def=tiles_partitions, metadata=COG, group_name="fields", code_version=_V_VITALITY,
       description="Sec. 5.3 vitality map in [0, 1]: by default the vitality whose plant models best reproduce "
                   "the field's colour (appearance-calibrated); params.fields.vitality_method: decolorize gives the "
                   "paper's per-field Grundland & Dodgson tone. NaN off fields and on harvested land / bare soil.")
@fail_fast
def vitality_map(context: AssetExecutionContext, config: VitalityConfig, imagery_tile: GeoRaster,
                 layer_masks: GeoRaster, tile_fields, regions: RegionCatalog) -> GeoRaster:
    cfg, tile = tile_of(context, regions)
    p = _params(cfg, config)
    with timer() as t:
        v, ripe = plm.field_vitality(imagery_tile.rgb(), layer_masks.band("field_id").astype(np.int32),
                                     field_crops(tile_fields), _crop_table(cfg), imagery_tile.pixel_size, p,
                                     seed=cfg.seed, field_soil=field_ground_colours(tile_fields), return_ripe=True)
    fin = np.isfinite(v)
    add_metadata(context, {
        **tile_metadata(tile, t()),
        "vitality_method": p.vitality_method,
        "field_share_with_vitality": float(fin.mean()),
        "mean_vitality": float(v[fin].mean()) if fin.any() else float("nan"),
        "ripe_share": float((ripe[fin] > 0.5).mean()) if fin.any() else 0.0,
        "preview": preview_md(preview.scalar_to_rgb(v, 0.0, 1.0), "vitality"),
    })
    return GeoRaster(np.stack([v, ripe]).astype(np.float32), layer_masks.transform, layer_masks.crs, nodata=None,
                     band_names=("vitality", "ripe"), valid=layer_masks.valid)


@asset(partitions_def=tiles_partitions, group_name="fields", code_version=_V_CROPS, deps=[field_layout_edits],
       description="Crop instances along the dense strands at the crop's row and plant spacing: crop, model, "
                   "growth stage (vitality intervals), vitality (mean over the coverage area), yaw, scale, z. "
                   "Stored compactly (mm integers, float16, zstd; farm_pipeline/io/plants.py): read with "
                   "farm_pipeline.io.plants.read_crop_instances (a GeoDataFrame of points).")
@fail_fast
def crop_instances(context: AssetExecutionContext, config: CropInstancesConfig, strands, vitality_map: GeoRaster,
                   layer_masks: GeoRaster, tile_fields, elevation_tile: GeoRaster, regions: RegionCatalog):
    cfg, tile = tile_of(context, regions)
    ids = layer_masks.band("field_id").astype(np.int32)
    table = _crop_table(cfg)
    field_crop = field_crops(tile_fields)
    edits = _field_edits(cfg, tile, layer_masks, tile_fields)
    ctx = tile_context(cfg, tile, grid=layer_masks, elevation=elevation_tile)  # no image: the layer grid
    tr = ctx.transform
    dense = strands[strands["kind"] == "dense"] if len(strands) else strands
    lay_strands = []
    k_of: dict[int, int] = {}
    for fid, k, g in zip(dense["field_id"], dense["rows_per_strand"], dense.geometry):
        xy = np.asarray(g.coords)
        c, r = world_to_pixel(tr, xy[:, 0], xy[:, 1])
        lay_strands.append((int(fid), "dense", np.stack([c - 0.5, r - 0.5], axis=1)))
        k_of[int(fid)] = int(k)
    layout = plm.FieldLayout(np.zeros(ids.shape, np.float32), np.zeros(ids.shape, np.float32), lay_strands)
    x0, y0, x1, y1 = ctx.core_bounds
    # per-field plants, so an edit of one field re-places one field: opt-in ($FARM_PLANT_MEMO=1),
    # because it keeps ~53 MB of pickled plants per 512 m tile in the cache for ~1 CPU-s per edit
    memo = memo_for("crop_instances", tile.key) if os.environ.get("FARM_PLANT_MEMO") == "1" else None
    with timer() as t:  # rows x map is the product; the other pairs are Table 2 baseline / ablation rows
        df = variants.variant_crop_instances(
            config.placement, config.vitality, ctx, layout=layout, field_ids=ids, field_crop=field_crop,
            crop_table=table, vitality=vitality_map.band("vitality"), rows_per_strand=k_of, field_edits=edits,
            memo=memo, ripe=vitality_map.band("ripe") if "ripe" in vitality_map.band_names else None)
    if memo is not None:
        memo.prune()
    # the stored table has no geometry (farm_pipeline/io/plants.py): no Point objects are built here
    gdf = plants_frame(df)
    gdf["tile"] = tile.key
    area_km2 = max((x1 - x0) * (y1 - y0) / 1e6, 1e-12)
    add_metadata(context, {
        **tile_metadata(tile, t()),
        "placement": config.placement,
        "vitality_source": config.vitality,
        "n_plants": int(len(gdf)),
        "memo": MetadataValue.json({"hits": memo.hits, "misses": memo.misses} if memo is not None else None),
        "plants_per_km2": float(len(gdf) / area_km2),
        "by_crop": MetadataValue.json({str(k): int(v) for k, v in gdf["crop"].value_counts().to_dict().items()}
                                      if len(gdf) else {}),
    })
    # stored compactly (farm_pipeline/io/plants.py); read back as this GeoDataFrame by read_crop_instances
    return plants_io.PlantInstances(gdf, ctx.crs, (x0, y0))


ASSETS = [field_subcategories, tile_fields, orientation_map, strands, vitality_map, crop_instances]
