"""materialize() of the environment assets (paper sec. 6) on one tile of a synthetic region."""

import numpy as np
import pytest
import yaml
from dagster import DagsterInstance, materialize

from assets.environment import grass_layer, road_graph, tile_roads, tree_points
from assets.fields import field_subcategories, orientation_map, strands, tile_fields
from assets.ingest import elevation_tile, imagery_tile
from assets.partitions import TILES
from assets.segmentation import field_polygons, layer_masks, region_labels, region_masks, tree_regions
from farm_pipeline.environment import roads
from farm_pipeline.environment import trees
from farm_pipeline.io.raster import read_geoparquet, read_geotiff
from resources import FarmArtifactIOManager, RegionCatalog
from resources.models import ModelWeights

HINT = [[500010.0, 4599990.0], [500120.0, 4599990.0]]  # along the top of tile c000_r000


@pytest.fixture(scope="module")
def synth_region(tmp_path_factory):
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path_factory.mktemp("synth_env")
    write_synthetic_region(d, name="synth_e", seed=5, size_m=256, pixel_size=1.0, tile_size_m=128, halo_m=16)
    (d / "edits.yaml").write_text(yaml.safe_dump({
        "version": 1, "region": {"grass_projection": 0.3},
        "roads": [{"points": HINT, "width_m": 5.0}]}))
    cfg = yaml.safe_load((d / "region.yaml").read_text())
    cfg["edits"] = "edits.yaml"
    (d / "region.yaml").write_text(yaml.safe_dump(cfg))
    return d / "region.yaml"


def test_materialize_environment_assets(synth_region, tmp_path):
    catalog = RegionCatalog(region_configs=[str(synth_region)])
    key = catalog.tile_keys()[0]
    _, tile = catalog.tile(key)
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, catalog.tile_keys())
    io = FarmArtifactIOManager(root=str(tmp_path / "art"))
    res = materialize(
        [imagery_tile, elevation_tile, region_masks, region_labels, layer_masks, tree_regions, field_polygons,
         field_subcategories, tile_fields, orientation_map, strands, tree_points, road_graph, tile_roads,
         grass_layer],
        partition_key=key, instance=instance,
        resources={"regions": catalog, "io_manager": io, "models": ModelWeights()},
    )
    assert res.success
    for node in ("tree_points", "road_graph", "grass_layer"):
        mats = res.asset_materializations_for_node(node)
        assert mats and all("data:image/jpeg;base64" in m.metadata["preview"].value for m in mats), node

    art = tmp_path / "art"
    pts = read_geoparquet(art / "tree_points" / f"{key}.parquet")
    assert set(trees.TREE_COLUMNS) <= set(pts.columns) and pts.crs.to_epsg() == 32615
    x0, y0, x1, y1 = tile.core_bounds
    assert ((pts.x >= x0) & (pts.x < x1) & (pts.y >= y0) & (pts.y < y1)).all()
    assert set(pts["source"]) <= {"cluster", "line"}
    assert (pts.crown_radius > 0).all() and np.isfinite(pts.z).all()

    nodes = read_geoparquet(art / "road_nodes" / f"{key}.parquet")
    edges = read_geoparquet(art / "road_edges" / f"{key}.parquet")
    assert nodes.crs.to_epsg() == 32615 and len(edges) > 0
    assert set(nodes["type"]) <= set(roads.NODE_TYPES)
    G = roads.to_networkx(nodes, edges)
    assert G.number_of_nodes() == len(nodes)
    # the user-drawn hint from the edits file is part of the network
    on_hint = edges.geometry.interpolate(0.5, normalized=True)
    along = np.abs(on_hint.y - HINT[0][1]) < 2.0
    assert edges.geometry.length[along.to_numpy()].sum() >= 100.0

    # no region_road_graph yet: the tile's cut is its own graph
    cut = read_geoparquet(art / "tile_roads" / f"{key}.parquet")
    assert cut[["edge_id", "u", "v"]].equals(edges[["edge_id", "u", "v"]])
    assert res.asset_materializations_for_node("tile_roads")[0].metadata["region_road_graph"].value.startswith("missing")

    ground = read_geotiff(art / "grass_layer" / f"{key}.tif")
    img = read_geotiff(art / "imagery_tile" / f"{key}.tif")
    assert ground.data.shape == (3,) + img.data.shape[1:] and ground.transform == img.transform
    assert ground.band_names == ("red", "green", "blue") and ground.data.dtype == np.uint8
    md = res.asset_materializations_for_node("grass_layer")[0].metadata
    assert md["projection_intensity"].value == pytest.approx(0.3)  # from the edits file


def test_road_graph_merges_region_road_vectors(synth_region, tmp_path):
    """A region naming an OSM extract (issue 21): its ways are trusted roads of road_edges."""
    import geopandas as gpd
    from pyproj import Transformer

    d = synth_region.parent
    truth = gpd.read_parquet(d / "truth" / "roads.parquet")
    road = truth[truth.road_id == 2].geometry.iloc[0]  # the north-south road
    tr = Transformer.from_crs(truth.crs, "EPSG:4326", always_xy=True)
    pts = [tr.transform(x, y) for x, y in road.coords]
    nodes = "".join(f'<node id="{i + 1}" lat="{lat:.9f}" lon="{lon:.9f}"/>' for i, (lon, lat) in enumerate(pts))
    refs = "".join(f'<nd ref="{i + 1}"/>' for i in range(len(pts)))
    (d / "roads.osm").write_text(f'<?xml version="1.0"?><osm version="0.6">{nodes}<way id="7">{refs}'
                                 '<tag k="highway" v="tertiary"/><tag k="surface" v="compacted"/></way></osm>')
    cfg = yaml.safe_load(synth_region.read_text())
    cfg.update(name="synth_v", road_vectors="roads.osm")
    cfg.pop("edits", None)
    (d / "region_v.yaml").write_text(yaml.safe_dump(cfg))
    catalog = RegionCatalog(region_configs=[str(d / "region_v.yaml")])
    keys = [k for k in catalog.tile_keys()
            if catalog.tile(k)[1].core_bounds[0] <= road.centroid.x < catalog.tile(k)[1].core_bounds[2]]
    key = keys[0]
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, catalog.tile_keys())
    io = FarmArtifactIOManager(root=str(tmp_path / "art"))
    res = materialize([imagery_tile, region_masks, region_labels, layer_masks, road_graph], partition_key=key,
                      instance=instance, resources={"regions": catalog, "io_manager": io, "models": ModelWeights()})
    assert res.success
    edges = read_geoparquet(tmp_path / "art" / "road_edges" / f"{key}.parquet")
    vec = edges[edges["source"] == "vector"]
    assert len(vec) and set(vec["surface"]) == {"gravel"} and set(vec["surface_source"]) == {"tag"}
    assert (vec.width_m == 6.5).all()
    assert max(road.distance(g) for g in vec.geometry) < 0.5
    md = [m for m in res.asset_materializations_for_node("road_graph") if m.asset_key.path[-1] == "road_edges"][0]
    assert md.metadata["vector_roads"].value >= 1


def _synthetic_layers_run(tmp_path, folder, name, seed, asset, **synth):
    """One 256 m synthetic tile (``write_synthetic_region(**synth)``) materialised up to
    ``layer_masks`` and ``asset``; returns (scene, key, layer_masks, the truth class map over it)."""
    import rasterio

    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path / folder
    scene = write_synthetic_region(d, name=name, seed=seed, size_m=256, pixel_size=1.0, tile_size_m=256,
                                   halo_m=16, **synth)
    catalog = RegionCatalog(region_configs=[str(d / "region.yaml")])
    key = catalog.tile_keys()[0]
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, catalog.tile_keys())
    io = FarmArtifactIOManager(root=str(tmp_path / "art"))
    res = materialize([imagery_tile, elevation_tile, region_masks, region_labels, layer_masks, asset],
                      partition_key=key, instance=instance,
                      resources={"regions": catalog, "io_manager": io, "models": ModelWeights()})
    assert res.success
    lay = read_geotiff(tmp_path / "art" / "layer_masks" / f"{key}.tif")
    with rasterio.open(d / "truth" / "class_map.tif") as src:
        win = rasterio.windows.from_bounds(*lay.bounds, transform=src.transform).round_offsets().round_lengths()
        truth = src.read(1, window=win, boundless=True, fill_value=255)
    return scene, key, lay, truth


def test_water_layer_and_water_bodies_on_a_wet_synthetic_tile(tmp_path):
    """A synthetic region with a river, a ditch and ponds (an extension beyond the paper): the
    water layer of layer_masks matches the truth and water_bodies carries the truth's levels."""
    from assets.environment import water_bodies
    from farm_pipeline.synth.farm import CLASS_WATER

    scene, key, lay, truth = _synthetic_layers_run(tmp_path, "wet", "synth_w", 9, water_bodies, water=True)
    assert (tmp_path / "wet" / "truth" / "water.parquet").exists()
    t = truth == CLASS_WATER
    p = lay.band("class") == 3
    assert t.sum() > 500
    assert (p & t).sum() / (p | t).sum() > 0.8
    assert ((lay.band("water_id") > 0) == p).all()
    wb = read_geoparquet(tmp_path / "art" / "water_bodies" / f"{key}.parquet")
    assert {"water_id", "area_m2", "surface_m", "red", "green", "blue", "anchored", "geometry"} <= set(wb.columns)
    assert wb.crs.to_epsg() == 32615 and len(wb) >= 2
    for g, z in zip(wb.geometry, wb.surface_m):
        ov = scene.water.geometry.intersection(g).area
        assert ov.max() > 0.5 * g.area
        # the DEM tile is resampled and quantised: a few centimetres
        assert abs(z - float(scene.water.surface_m.iloc[int(ov.argmax())])) < 0.3


def test_built_up_layer_and_farmsteads_on_a_synthetic_farmstead(tmp_path):
    """A synthetic region with a farmstead (issue 21 item 5, an extension beyond the paper):
    layer_masks carries the built-up class and building ids, and the farmsteads asset's
    footprints lie on the true buildings, with image roof colours and a yard."""
    import shapely

    from assets.environment import farmsteads
    from farm_pipeline.synth.farm import CLASS_BUILDING, CLASS_YARD

    scene, key, lay, truth = _synthetic_layers_run(tmp_path, "farm", "synth_f", 0, farmsteads, farmstead=True)
    assert (tmp_path / "farm" / "truth" / "farmsteads.parquet").exists()
    assert lay.band_names[-1] == "building_id"
    built = lay.band("class") == 4
    t_built = np.isin(truth, (CLASS_YARD, CLASS_BUILDING))
    assert (built & t_built).sum() / (built | t_built).sum() > 0.4
    assert ((lay.band("building_id") > 0) <= built).all()
    fs = read_geoparquet(tmp_path / "art" / "farmsteads" / f"{key}.parquet")
    assert fs.crs.to_epsg() == 32615 and (fs.kind == "yard").sum() >= 1
    b = fs[fs.kind == "building"]
    true_b = shapely.union_all(scene.farmsteads[scene.farmsteads.kind != "yard"].geometry.values)
    found = shapely.union_all(b.geometry.values)
    assert found.intersection(true_b).area / found.union(true_b).area > 0.3
    assert found.intersection(true_b).area / found.area > 0.45  # about half the footprint area is on buildings
    # a footprint on a true building has that building's roof colour (within sensor noise + shading)
    n_on = 0
    for g, r, gg, bb in zip(b.geometry, b.red, b.green, b.blue):
        ov = scene.farmsteads.geometry.intersection(g).area.to_numpy().copy()
        ov[scene.farmsteads.kind.to_numpy() == "yard"] = 0
        k = int(ov.argmax())
        if ov[k] < 0.5 * g.area:
            continue
        n_on += 1
        true_rgb = scene.farmsteads[["red", "green", "blue"]].iloc[k].to_numpy(float)
        got = np.array([r, gg, bb]) + 1.0
        true_rgb = true_rgb + 1.0
        # same chromaticity; brightness within the synthetic roof planes' shading (0.35-1.25)
        assert np.abs(got / got.sum() - true_rgb / true_rgb.sum()).max() < 0.03
        assert 0.7 < got.sum() / true_rgb.sum() < 1.3
    assert n_on >= 2
    assert (b.height_m >= b.eave_m).all() and (b.eave_m > 2.0).all()


def test_vector_building_footprints_from_the_region_config(tmp_path):
    """building_vectors (a GeoJSON in WGS 84) in the region config: its footprints are in the
    built-up layer (reprojected) and in the farmsteads asset; a missing file fails clearly."""
    import geopandas as gpd
    from shapely.geometry import box

    from assets.environment import farmsteads
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path / "vec"
    write_synthetic_region(d, name="synth_v", seed=5, size_m=128, pixel_size=1.0, tile_size_m=128, halo_m=8)
    # a shed drawn in a field where the image shows none: the vectors are trusted
    shed = box(500040.0, 4599940.0, 500060.0, 4599952.0)
    gpd.GeoSeries([shed], crs="EPSG:32615").to_crs("EPSG:4326").to_frame("geometry").to_file(d / "b.geojson")
    cfg = yaml.safe_load((d / "region.yaml").read_text())
    cfg["building_vectors"] = "b.geojson"
    (d / "region.yaml").write_text(yaml.safe_dump(cfg))
    catalog = RegionCatalog(region_configs=[str(d / "region.yaml")])
    key = catalog.tile_keys()[0]
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, catalog.tile_keys())
    io = FarmArtifactIOManager(root=str(tmp_path / "art"))
    res = materialize([imagery_tile, elevation_tile, region_masks, region_labels, layer_masks, farmsteads],
                      partition_key=key, instance=instance,
                      resources={"regions": catalog, "io_manager": io, "models": ModelWeights()})
    assert res.success
    lay = read_geotiff(tmp_path / "art" / "layer_masks" / f"{key}.tif")
    t = lay.transform
    c0, r0 = ~t * (500040.5, 4599951.5)
    c1, r1 = ~t * (500059.5, 4599940.5)
    win = lay.band("building_id")[int(r0):int(r1) + 1, int(c0):int(c1) + 1]
    assert (win > 0).mean() > 0.95 and len(np.unique(win[win > 0])) == 1  # one footprint (WGS 84 edges: a corner px)
    fs = read_geoparquet(tmp_path / "art" / "farmsteads" / f"{key}.parquet")
    b = fs[fs.kind == "building"]
    ov = b.geometry.intersection(shed).area
    assert ov.max() > 0.9 * shed.area and b.iloc[int(ov.argmax())]["shape"] == "gable"
    # a missing footprint file: a clear error naming it
    cfg["building_vectors"] = "missing.geojson"
    (d / "region.yaml").write_text(yaml.safe_dump(cfg))
    catalog2 = RegionCatalog(region_configs=[str(d / "region.yaml")])
    res2 = materialize([imagery_tile, elevation_tile, region_masks, region_labels, layer_masks],
                       partition_key=key, instance=instance, raise_on_error=False,
                       resources={"regions": catalog2, "io_manager": FarmArtifactIOManager(root=str(tmp_path / "a2")),
                                  "models": ModelWeights()})
    assert not res2.success
    failures = [e for e in res2.all_events if e.event_type_value == "STEP_FAILURE"]
    assert failures and "missing.geojson" in str(failures[0].event_specific_data.error.message)
