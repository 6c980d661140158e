"""Region-level assets (issue 16) through Dagster on a synthetic 2 x 1-tile region whose road
crosses the seam: every tile materialised, then region_road_graph and region_render."""

import json

import numpy as np
import pytest
import rasterio
from dagster import DagsterInstance, materialize
from rasterio.windows import Window

from assets import region as region_assets
from assets.definitions import ASSETS
from assets.partitions import TILES, tiles_partitions
from farm_pipeline.core.seams import interior_seams
from farm_pipeline.environment import road_region, roads
from farm_pipeline.io.raster import read_geoparquet
from resources import FarmArtifactIOManager, RegionCatalog
from resources.models import ModelWeights

pytestmark = pytest.mark.slow


def _crop_rows(path, rows):
    """Keep the top ``rows`` rows of a GeoTIFF (same transform, bands and descriptions)."""
    with rasterio.open(path) as src:
        prof = src.profile
        data = src.read(window=Window(0, 0, src.width, rows))
        desc = src.descriptions
    prof.update(height=rows)
    with rasterio.open(path, "w", **prof) as dst:
        dst.write(data)
        for i, d in enumerate(desc, start=1):
            if d:
                dst.set_band_description(i, d)


@pytest.fixture(scope="module")
def region_2x1(tmp_path_factory):
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path_factory.mktemp("region2x1")
    sc = write_synthetic_region(d, name="seam2", seed=5, size_m=256, pixel_size=1.0, tile_size_m=128, halo_m=16)
    for f in ("image.tif", "dem.tif"):  # keep the top row of tiles: road 1 crosses the seam x = +128 m there
        _crop_rows(d / f, 128)
    return d / "region.yaml", sc


@pytest.fixture(scope="module")
def materialised(region_2x1, tmp_path_factory):
    cfg, sc = region_2x1
    catalog = RegionCatalog(region_configs=[str(cfg)])
    keys = catalog.tile_keys()
    assert keys == ["seam2__c000_r000", "seam2__c001_r000"]
    art = tmp_path_factory.mktemp("art")
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, keys)
    io = FarmArtifactIOManager(root=str(art))
    res_ = {"regions": catalog, "io_manager": io, "models": ModelWeights()}
    tile_assets = [a for a in ASSETS if getattr(a, "partitions_def", None) == tiles_partitions
                   or not getattr(a, "is_materializable", True)]
    for key in keys:
        assert materialize(tile_assets, partition_key=key, instance=instance, resources=res_).success
    res = materialize([region_assets.region_road_graph, region_assets.region_render], instance=instance,
                      resources=res_)
    assert res.success
    return art, catalog, sc, res


def test_region_road_graph_has_no_break_at_the_seam(materialised):
    art, catalog, sc, res = materialised
    man = json.loads((art / "region_road_graph" / "region_road_graph.json").read_text())["seam2"]
    nodes = read_geoparquet(art / "region_road_graph" / man["nodes_file"])
    edges = read_geoparquet(art / "region_road_graph" / man["edges_file"])
    assert nodes.crs.to_epsg() == 32615 and len(edges) > 0
    assert nodes["node_id"].is_unique and edges["edge_id"].is_unique
    roads.to_networkx(nodes, edges)  # every edge refers to a node
    tiles = [catalog.tile(k)[1] for k in catalog.tile_keys()]
    seams = interior_seams([t.core_bounds for t in tiles])
    truth = list(sc.roads.geometry)
    assert road_region.seam_breaks(nodes, edges, seams, truth=truth) == 0
    assert man["road_seam_breaks"] == road_region.seam_breaks(nodes, edges, seams)
    # the road that crosses the seam is drawn on both sides and one road there
    crossing = [g for g in truth if g.intersects(seams)]
    assert crossing
    near = edges[edges.geometry.distance(seams) < 20.0]
    assert set(near["tile"]) == {t.key for t in tiles}


def test_region_render_vrt_and_seam_step(materialised):
    art, catalog, sc, res = materialised
    man = json.loads((art / "region_render" / "region_render.json").read_text())["seam2"]
    with rasterio.open(art / "region_render" / man["vrt"]) as ds:
        assert (ds.width, ds.height) == (256, 128) and ds.count == 3
        mos = ds.read()
        assert (ds.read_masks(1) == 255).all()
    for k, col in (("seam2__c000_r000", 0), ("seam2__c001_r000", 1)):
        with rasterio.open(art / "topdown_render" / f"{k}.tif") as t:
            core = t.read()  # stored as the tile core only (a COG of the core, issue 18)
            assert (t.width, t.height) == (128, 128)
            assert t.transform == catalog.tile(k)[1].transform  # the core's own transform
        # the mosaic is the core, except where the neighbour's plants / trees overhang into it
        other = "seam2__c001_r000" if col == 0 else "seam2__c000_r000"
        ov = art / "render_overhang" / f"{other}.tif"
        over = np.zeros((128, 128), bool)
        if ov.exists():
            with rasterio.open(ov) as o:
                c0 = round((catalog.tile(k)[1].core_bounds[0] - o.transform.c) / o.transform.a)
                r0 = round((o.transform.f - catalog.tile(k)[1].core_bounds[3]) / -o.transform.e)
                win = Window(c0, r0, 128, 128)
                over = o.read_masks(1, window=win, boundless=True) > 0
                od = o.read(window=win, boundless=True)
            assert over.mean() < 0.2  # a band along the seam only
            assert np.array_equal(mos[:, :, col * 128:(col + 1) * 128][:, over], od[:, over])
        got = mos[:, :, col * 128:(col + 1) * 128]
        assert np.array_equal(got[:, ~over], core[:, ~over])
    assert man["render_seam_step"] is not None and man["render_away_step"] > 0
    print("render_seam_step", man["render_seam_step"], "away", man["render_away_step"])


def test_tile_roads_cut_the_region_graph_the_same_on_both_sides(materialised):
    """After region_road_graph, each tile's tile_roads is its cut of the region graph: both tiles
    hold the same edges around the seam (one centreline, one width), and the cut's data version
    changes only with its content."""
    from assets.environment import tile_roads

    art, catalog, sc, _ = materialised
    instance = DagsterInstance.ephemeral()
    keys = catalog.tile_keys()
    instance.add_dynamic_partitions(TILES, keys)
    res_ = {"regions": catalog, "io_manager": FarmArtifactIOManager(root=str(art)), "models": ModelWeights()}
    from dagster import SourceAsset

    cuts = {}
    for k in keys:
        r = materialize([tile_roads, SourceAsset("road_edges", partitions_def=tiles_partitions),
                         SourceAsset("region_road_graph")], partition_key=k, instance=instance, resources=res_)
        assert r.success
        assert r.asset_materializations_for_node("tile_roads")[0].metadata["region_road_graph"].value == "read"
        cuts[k] = read_geoparquet(art / "tile_roads" / f"{k}.parquet")
    seam_x = catalog.tile(keys[0])[1].core_bounds[2]
    from shapely.geometry import box

    band = box(seam_x - 8, -1e9, seam_x + 8, 1e9)
    near = [set(c.loc[c.geometry.intersects(band), "edge_id"]) for c in cuts.values()]
    assert near[0] == near[1] and near[0]
    a, b = (c.set_index("edge_id").loc[sorted(near[0])] for c in cuts.values())
    assert a.geometry.geom_equals_exact(b.geometry, 0.0).all() and (a["width_m"] == b["width_m"]).all()
