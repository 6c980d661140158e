"""Environmental element assets (paper section 6): tree points, road graph, grass layer.

Thin wrappers around :mod:`farm_pipeline.environment.trees`, :mod:`farm_pipeline.environment.roads` and
:mod:`farm_pipeline.environment.ground`.  Each runs on the tile+halo arrays of ``imagery_tile`` and
``layer_masks`` and keeps the objects anchored in the tile core.

* ``tree_points`` (GeoParquet points): section 6.1.
* ``road_nodes`` + ``road_edges``: one ``multi_asset`` (``road_graph``) with two outputs,
  the graph's nodes and edges as GeoParquet (load them with
  :func:`farm_pipeline.environment.roads.to_networkx`): section 6.2, Algorithm 1.
* ``grass_layer`` (GeoTIFF, RGB ground colour): the projection-intensity rule of section 3.
* ``water_bodies`` (GeoParquet polygons with area, flat surface height at the shore minimum
  and colour): an extension beyond the paper (:mod:`farm_pipeline.environment.water`).
* ``farmsteads`` (GeoParquet: yards and building footprints with roof shape, heights and
  colour): an extension beyond the paper (:mod:`farm_pipeline.environment.farmsteads`).

Region edits (``tile_edits``) override ``tree_count``, ``cluster_weights``,
``tree_spacing_m``, ``grass_projection`` and add user-drawn road polylines.
"""


from typing import Literal

import numpy as np
from dagster import AssetExecutionContext, AssetKey, AssetOut, DataVersion, MetadataValue, Output, asset, multi_asset
from pydantic import Field
from shapely.geometry import LineString

from farm_pipeline.environment import ground as grass
from farm_pipeline.environment import ground_region
from farm_pipeline.segmentation import layers
from farm_pipeline.environment import road_region, roads
from farm_pipeline.environment import trees
from farm_pipeline.environment import water
from farm_pipeline.environment import farmsteads as farmstead_models
from farm_pipeline.core.errors import InputError
from farm_pipeline.editing import edits_for_tile
from farm_pipeline.evaluation import variants
from farm_pipeline.fields.matching import field_ground_colours, field_texture_axes
from farm_pipeline.core.geo import GeoRaster
from farm_pipeline.core.versioning import code_version
from farm_pipeline.io import vectors as road_vectors

from .common import (COG, add_metadata, cut_version, fail_fast, preview_md, run_config, stage_params, tile_context,
                     tile_metadata, tile_of, timer)
from .edits import region_edits, tile_edits
from .partitions import tiles_partitions
from .segmentation import layer_params
from resources.regions import RegionCatalog

TreeConfig = run_config(
    "TreeConfig", trees.TreeParams, ["k", "shadow_weight", "crown_radius_m", "box_scale", "line_spacing_m"],
    doc="Tree PLM parameters (section 6.1); edits override tree_count / cluster_weights / spacing.",
    extra={"cluster_weights": (list[float] | None, Field(None, description="w_i per cluster (darkest first); "
                                                                           "None = automatic")),
           "tree_count": (int | None, Field(None, description="trees per tile core in clustered regions; "
                                                              "None = from canopy")),
           "placement": (Literal["plm", "uniform", "scatter"],
                         Field("plm", description="plm: sec. 6.1; uniform: same trees uniform over the masks "
                                                  "(Table 2 w/o tree PLM); scatter: the foliage-tool baseline"))})

RoadConfig = run_config(
    "RoadConfig", roads.RoadParams,
    ["hint_model_path", "hint_model_backbone", "hint_threshold", "cluster_angle_deg", "cluster_distance_m",
     "merge_angle_deg", "ray_length_m", "default_width_m"],
    doc="Road PLM parameters (section 6.2, Algorithm 1).")

_TREES_VERSION = code_version(trees, params=trees.TreeParams)
_ROADS_VERSION = code_version(roads, road_vectors, params=roads.RoadParams)
from farm_pipeline.fields import matching as _matching  # noqa: E402 - the template texture the ground reads

_GRASS_VERSION = code_version(grass, ground_region, _matching, params=grass.GrassParams)
_TILE_ROADS_VERSION = code_version(road_region)
_WATER_VERSION = code_version(water, params=water.WaterBodyParams)
_FARMSTEAD_VERSION = code_version(farmstead_models, params=farmstead_models.FarmsteadParams)

GrassConfig = run_config("GrassConfig", grass.GrassParams, ["projection_intensity", "field_intensity", "blur_m"])


def _tile_edits(cfg, tile) -> dict:
    return edits_for_tile(region_edits(cfg), tile)


def _region_kinds(layer_masks: GeoRaster, tree_regions, params: layers.LayerParams) -> dict[int, str]:
    """Kind of every tree region id of the tile+halo raster: from ``tree_regions`` where the
    region is anchored in the core, else classified the same way (layers.tree_kind)."""
    ids = layer_masks.band("tree_region_id")
    kinds = {int(r): str(k) for r, k in zip(tree_regions["region_id"], tree_regions["kind"])} if len(tree_regions) else {}
    from scipy import ndimage as ndi

    objs = ndi.find_objects(ids.astype(np.int32))
    for k, sl in enumerate(objs, start=1):
        if sl is None or k in kinds:
            continue
        kinds[k] = layers.tree_kind(ids[sl] == k, layer_masks.pixel_size, params)[0]
    return kinds


@asset(partitions_def=tiles_partitions, group_name="environment", code_version=_TREES_VERSION,
       deps=[tile_edits],
       description="Tree instances (sec. 6.1): K-means colour clusters + Multinomial(S) with bounding-box rejection "
                   "in clustered regions, spacing-h rule along linear ones; points anchored in the tile core.")
@fail_fast
def tree_points(context: AssetExecutionContext, config: TreeConfig, imagery_tile: GeoRaster,
                elevation_tile: GeoRaster, layer_masks: GeoRaster, tree_regions, regions: RegionCatalog):
    cfg, tile = tile_of(context, regions)
    ed = _tile_edits(cfg, tile)["region"]
    ctx = tile_context(cfg, tile, imagery=imagery_tile, elevation=elevation_tile)
    ids = layer_masks.band("tree_region_id").astype(np.int32)
    kinds = _region_kinds(layer_masks, tree_regions, layer_params(cfg))
    base = stage_params(cfg.params.trees, config)
    update = {}
    weights = ed.get("cluster_weights", config.cluster_weights)
    if weights is not None:
        update.update(k=len(weights), weights=tuple(weights))
    count = ed.get("tree_count", config.tree_count)
    if count is not None:  # per core -> per tile+halo, by the forest pixels inside the core
        forest = np.isin(ids, [k for k, v in kinds.items() if v == "clustered"])
        cols, rows = np.meshgrid(np.arange(ids.shape[1]) + 0.5, np.arange(ids.shape[0]) + 0.5)
        xs, ys = layer_masks.transform * (cols, rows)
        core = tile.core_contains(xs, ys)
        n_core = max(int((forest & core).sum()), 1)
        update["n_trees"] = int(round(count * forest.sum() / n_core))
    if "tree_spacing_m" in ed:
        update["line_spacing_m"] = ed["tree_spacing_m"]
    params = stage_params(base, **update)
    with timer() as t:
        res = trees.place_trees(ctx, ids, kinds, params)
        if config.placement != "plm":  # a Table 2 baseline / ablation row
            res = variants.variant_tree_points(config.placement, res, ctx, ids, kinds, params)
    pts = res.points
    pts["tile"] = tile.key
    md = {
        **tile_metadata(tile, t()),
        "placement": config.placement,
        "n_trees": len(pts),
        "by_source": MetadataValue.json({k: int(v) for k, v in pts["source"].value_counts().items()}),
        "by_leaf": MetadataValue.json({k: int(v) for k, v in pts["leaf"].value_counts().items()}
                                      if "leaf" in pts.columns else {}),
        "info": MetadataValue.json({k: v for k, v in res.info.items() if isinstance(v, (int, float, str, type(None)))}),
        "preview": preview_md(trees.preview_trees(ctx.rgb, pts, ctx.transform), "trees"),
    }
    if res.clusters is not None:
        md["clusters"] = MetadataValue.md(res.clusters.table().to_markdown(index=False)
                                          if _has_tabulate() else res.clusters.table().to_string(index=False))
    add_metadata(context, md)
    return pts


def _has_tabulate() -> bool:
    try:
        import tabulate  # noqa: F401
    except ImportError:
        return False
    return True


@multi_asset(
    outs={
        "road_nodes": AssetOut(description="Road graph nodes (sec. 6.2): node_id, type Linear/Curvy/Junction, "
                                           "tangent_x, tangent_y, Point.", group_name="environment",
                               code_version=_ROADS_VERSION),
        "road_edges": AssetOut(description="Road graph edges: edge_id, u, v, road_id, width_m, source "
                                           "(vector/detected/user), surface (paved/gravel/earth), surface_source "
                                           "(tag/image), LineString; edges whose midpoint lies in the tile core.", group_name="environment",
                               code_version=_ROADS_VERSION),
    },
    partitions_def=tiles_partitions, deps=[tile_edits], name="road_graph",
    description="Algorithm 1: strands in the background -> clustering + PCA -> hints -> ray-cast merging.",
)
@fail_fast
def road_graph(context: AssetExecutionContext, config: RoadConfig, imagery_tile: GeoRaster, layer_masks: GeoRaster,
               regions: RegionCatalog):
    cfg, tile = tile_of(context, regions)
    road_edits = _tile_edits(cfg, tile)["roads"]
    hints = [LineString(r["points"]) for r in road_edits]
    ctx = tile_context(cfg, tile, imagery=imagery_tile)
    cls = layer_masks.band("class")
    background = cls == 0
    if "building_id" in layer_masks.band_names:  # yards stay road ground (a driveway, a road past a yard)
        background |= (cls == layers.CLASS_BUILT) & (layer_masks.band("building_id") == 0)
    params = stage_params(cfg.params.roads, config)
    with timer() as t:
        vec, vec_warnings = None, []
        if cfg.road_vectors is not None:  # trusted road vectors (issue 21), clipped to tile + halo
            vec, vec_warnings = road_vectors.read_road_vectors(
                cfg.road_vectors_path, crs=ctx.crs, bounds=tuple(ctx.halo_bounds),
                declared_crs=cfg.road_vectors.crs, layer=cfg.road_vectors.layer,
                default_width_m=params.default_width_m)
        net = roads.extract_road_network(ctx, background, params=params, hint_polylines=hints,
                                         hint_widths=[float(r.get("width_m", 6.0)) for r in road_edits],
                                         vector_roads=vec)
    nodes, edges = roads.keep_in_bounds(net.nodes, net.edges, ctx.core_bounds)
    nodes["tile"] = tile.key
    edges["tile"] = tile.key
    for w in vec_warnings + net.info.get("warnings", []):
        context.log.warning(f"{tile.key}: {w}")
    info = {k: v for k, v in net.info.items() if isinstance(v, (int, float, str))}
    prev = preview_md(roads.preview_network(ctx.rgb, nodes, edges, ctx.transform), "roads")
    # asset metadata (not output metadata): stored once with the materialisation, not also with the step output
    add_metadata(context, {
        **tile_metadata(tile, t()), "n_nodes": len(nodes),
        "node_types": MetadataValue.json({k: int((nodes["type"] == k).sum()) for k in roads.NODE_TYPES}),
        "info": MetadataValue.json(info), "preview": prev}, asset_key="road_nodes")
    add_metadata(context, {
        **tile_metadata(tile, t()), "n_edges": len(edges),
        "length_m": float(edges.geometry.length.sum()) if len(edges) else 0.0,
        "user_hints": len(hints), "vector_roads": 0 if vec is None else len(vec),
        "by_source": MetadataValue.json({k: int(v) for k, v in edges["source"].value_counts().items()}
                                        if "source" in edges.columns else {}),
        "by_surface": MetadataValue.json({k: int(v) for k, v in edges["surface"].value_counts().items()}
                                         if "surface" in edges.columns else {}),
        "preview": prev}, asset_key="road_edges")
    yield Output(nodes, output_name="road_nodes")
    yield Output(edges, output_name="road_edges")


def region_roads_path(context, region: str):
    """``<root>/region_road_graph/<region>.edges.parquet`` of the IO manager's root (written by
    ``region_road_graph``)."""
    from .region import _local, _root

    return _local(_root(context) / "region_road_graph" / f"{region}.edges.parquet")


@asset(partitions_def=tiles_partitions, group_name="environment", code_version=_TILE_ROADS_VERSION,
       deps=[AssetKey("region_road_graph")], required_resource_keys={"io_manager", "regions"},
       description="The tile's cut of region_road_graph (issue 16): the region edges reaching into tile + halo, "
                   "whole (one centreline and width per road on both sides of a seam; consumers clip). "
                   "DataVersion = hash of the cut. Without region_road_graph, or when it does not hold this "
                   "tile yet: the tile's own road_edges.")
@fail_fast
def tile_roads(context: AssetExecutionContext, road_edges):
    from pathlib import Path

    import pyarrow.parquet as pq

    cfg, tile = tile_of(context, context.resources.regions)
    path = region_roads_path(context, cfg.name)
    source = "missing (the tile's own road_edges)"
    with timer() as t:
        cut = road_edges
        if Path(path).exists():
            import geopandas as gpd

            try:
                near = gpd.read_parquet(path, filters=[("tile", "in", road_region.neighbour_keys(tile.key))])
            except (OSError, ValueError, pq.lib.ArrowException) as exc:
                raise InputError(path, f"cannot read the region road graph: {exc}") from exc
            if len(road_edges) and not (near["tile"] == tile.key).any():
                source = "stale (region graph holds no edge of this tile: the tile's own road_edges)"
            else:
                cut = road_region.tile_cut(near.to_crs(road_edges.crs) if road_edges.crs else near,
                                           tile.halo_bounds)
                source = "read"
    version = cut_version(cut)
    add_metadata(context, {
        **tile_metadata(tile, t()),
        "region_road_graph": source,
        "n_edges": len(cut),
        "seam_joins": int((cut["stitch"] == "seam_join").sum()) if "stitch" in cut.columns else 0,
        "cut_version": version,
    })
    return Output(cut, data_version=DataVersion(version))


@asset(partitions_def=tiles_partitions, metadata=COG, group_name="environment", code_version=_GRASS_VERSION,
       deps=[tile_edits],
       description="Ground colour (RGB) over tile+halo: base grass / soil / forest-floor colours plus the projection "
                   "intensity share of the satellite colour offsets (sec. 3); bare and harvested fields: their "
                   "template's colour and fine texture along the field's rows (tillage texture, issue 21); "
                   "road surfaces painted.")
@fail_fast
def grass_layer(context: AssetExecutionContext, config: GrassConfig, imagery_tile: GeoRaster,
                layer_masks: GeoRaster, tile_roads, tile_fields, strands, regions: RegionCatalog) -> GeoRaster:
    cfg, tile = tile_of(context, regions)
    ed = _tile_edits(cfg, tile)["region"]
    ctx = tile_context(cfg, tile, imagery=imagery_tile)
    cls = layer_masks.band("class").astype(np.uint8)
    p = stage_params(cfg.params.grass, config)
    if "grass_projection" in ed:
        p = stage_params(p, projection_intensity=float(ed["grass_projection"]))
    k = p.projection_intensity
    with timer() as t:
        # the region road graph's cut: the same road surface on both sides of a seam
        road_mask = roads.road_mask_from_edges(tile_roads, ctx.transform, cls.shape)
        base = grass.field_base_colours(layer_masks.band("field_id"), field_ground_colours(tile_fields))
        # bare and harvested fields: the template's fine texture along the field's rows (issue 21)
        texture = grass.tillage_texture(layer_masks.band("field_id"), ctx.transform,
                                        grass.tillage_fields(field_texture_axes(tile_fields), strands), p,
                                        seed=cfg.seed)
        # one grass reference colour per region (not per tile): no colour step at tile seams
        reference = ground_region.region_grass_colour(cfg, regions.grid(cfg.name)[1])
        ground = grass.ground_colour(ctx.rgb, cls, ctx.pixel_size, p, road_mask=road_mask, valid=ctx.valid,
                                     field_base=base, grass_reference=reference, field_texture=texture)
    add_metadata(context, {
        **tile_metadata(tile, t()),
        "projection_intensity": k,
        "grass_reference": MetadataValue.json(list(reference)),
        "grass_share": float(grass.grass_mask(cls, road_mask).mean()),
        "preview": preview_md(ground, "ground colour"),
    })
    return GeoRaster(np.moveaxis(ground, -1, 0).copy(), ctx.transform, ctx.crs, nodata=None,
                     band_names=("red", "green", "blue"), valid=ctx.valid)


@asset(partitions_def=tiles_partitions, group_name="environment", code_version=_WATER_VERSION,
       description="Water bodies of the water layer (an extension beyond the paper): polygons with area_m2, the "
                   "flat surface height surface_m (a low percentile of the DEM on the shore ring: the terrain's "
                   "local minimum along the shore) and the median image colour; every body reaching into the tile core "
                   "(column anchored: its representative point lies in the core).")
@fail_fast
def water_bodies(context: AssetExecutionContext, imagery_tile: GeoRaster, elevation_tile: GeoRaster,
                 layer_masks: GeoRaster, regions: RegionCatalog):
    cfg, tile = tile_of(context, regions)
    ctx = tile_context(cfg, tile, imagery=imagery_tile, elevation=elevation_tile)
    if ctx.dem is None:
        raise InputError("elevation_tile", f"{tile.key}: the elevation {elevation_tile.data.shape[1:]} is not on the "
                                           f"imagery grid {imagery_tile.data.shape[1:]}")
    ids = (layer_masks.band("water_id") if "water_id" in layer_masks.band_names
           else np.zeros(layer_masks.data.shape[1:], np.int32))
    with timer() as t:
        bodies = water.water_bodies(ids, ctx.dem, ctx.rgb, ctx.transform, ctx.crs,
                                    params=stage_params(cfg.params.water_bodies), valid=ctx.valid,
                                    keep_in=tile.core_bounds)
    bodies["tile"] = tile.key
    add_metadata(context, {
        **tile_metadata(tile, t()),
        "n_water_bodies": int(bodies["anchored"].sum()) if len(bodies) else 0,
        "water_m2": float(bodies.loc[bodies["anchored"], "area_m2"].sum()) if len(bodies) else 0.0,
        "preview": preview_md(layers.preview_classes(ctx.rgb, layer_masks.band("class"), valid=ctx.valid), "water"),
    })
    return bodies


@asset(partitions_def=tiles_partitions, group_name="environment", code_version=_FARMSTEAD_VERSION,
       description="Farmsteads of the built-up layer (an extension beyond the paper): yards (kind yard, gravel / "
                   "paved ground, median image colour) and building footprints (kind building: shape gable / round / "
                   "flat, eave_m and height_m typical values, roof colour from the image inside the footprint); "
                   "every row reaching into the tile core (anchored: its representative point lies in the core).")
@fail_fast
def farmsteads(context: AssetExecutionContext, imagery_tile: GeoRaster, layer_masks: GeoRaster,
               regions: RegionCatalog):
    cfg, tile = tile_of(context, regions)
    ctx = tile_context(cfg, tile, imagery=imagery_tile)
    cls = layer_masks.band("class")
    bid = (layer_masks.band("building_id") if "building_id" in layer_masks.band_names
           else np.zeros(cls.shape, np.int32))
    with timer() as t:
        df = farmstead_models.farmsteads(cls, bid, ctx.rgb, ctx.transform, ctx.crs,
                                         params=stage_params(cfg.params.farmsteads), valid=ctx.valid,
                                         keep_in=tile.core_bounds, built_class=layers.CLASS_BUILT)
    df["tile"] = tile.key
    anchored = df[df["anchored"]] if len(df) else df
    add_metadata(context, {
        **tile_metadata(tile, t()),
        "n_buildings": int((anchored["kind"] == "building").sum()) if len(df) else 0,
        "n_yards": int((anchored["kind"] == "yard").sum()) if len(df) else 0,
        "by_shape": MetadataValue.json({k: int(v) for k, v in anchored.loc[anchored["kind"] == "building", "shape"]
                                        .value_counts().items()} if len(df) else {}),
        "preview": preview_md(layers.preview_classes(ctx.rgb, cls, valid=ctx.valid), "farmsteads"),
    })
    return df


ASSETS = [tree_points, road_graph, tile_roads, grass_layer, water_bodies, farmsteads]
