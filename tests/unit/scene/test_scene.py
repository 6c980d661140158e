"""Tile glb scenes (EXT_mesh_gpu_instancing), road ribbons, and the region's 3D Tiles tileset."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import geopandas as gpd
import cv2
import numpy as np
import pytest
import shapely
from affine import Affine
from scipy import ndimage

from farm_pipeline.core.errors import InputError
from farm_pipeline.core.geo import GeoRaster
from farm_pipeline.scene.plants import get_model
from farm_pipeline.io.gltf import accessor_bounds, instance_trs, node_offset_scale
from farm_pipeline.io.tiles3d import tile_glb_from_contents
from farm_pipeline.scene.build import (
    accessor_array,
    build_tile_scene,
    glb_instance_counts,
    read_glb,
    region_tileset,
    road_ribbons,
    row_instances_for_fields,
    yaw_to_quaternion,
)
from farm_pipeline.scene.terrain import terrain_height, terrain_mesh

REPO = Path(__file__).resolve().parents[3]
VIEWER = REPO / "viewer"
CRS = "EPSG:32615"
X0, Y0 = 500000.0, 4600000.0
TILE = 64.0


def _dem(seed=0, tiles=2, halo=8.0, px=1.0):
    n = int((tiles * TILE + 2 * halo) / px)
    r = np.random.default_rng(seed)
    z = ndimage.gaussian_filter(r.normal(size=(n, n)), 6) * 60 + 250.0
    return GeoRaster(z[None].astype(np.float32), Affine(px, 0, X0 - halo, 0, -px, Y0 + tiles * TILE + halo), CRS)


def _bounds(c, r, tiles=2):
    return (X0 + c * TILE, Y0 + (tiles - 1 - r) * TILE, X0 + (c + 1) * TILE, Y0 + (tiles - r) * TILE)


def _inputs(bounds, seed=0):
    x0, y0, x1, y1 = bounds
    g = np.random.default_rng(seed)
    n = 500
    crops = gpd.GeoDataFrame(
        {"crop": np.array(["corn", "wheat", "soybean", "bare_soil"])[g.integers(0, 4, n)],
         "stage": np.zeros(n), "vitality": g.uniform(0, 1, n), "yaw": g.uniform(0, np.pi, n),
         "scale": g.uniform(0.8, 1.2, n)},
        geometry=gpd.points_from_xy(g.uniform(x0 - 5, x1 + 5, n), g.uniform(y0 - 5, y1 + 5, n)), crs=CRS)
    trees = gpd.GeoDataFrame(
        {"crown_radius": g.uniform(1.5, 4, 12), "height": g.uniform(5, 18, 12),
         "species": ["pine", "oak", "unknown"] * 4},
        geometry=gpd.points_from_xy(g.uniform(x0, x1, 12), g.uniform(y0, y1, 12)), crs=CRS)
    roads = gpd.GeoDataFrame({"width_m": [5.0, 7.0]},
                             geometry=[shapely.LineString([(x0 - 10, y0 + 20), (x1 + 10, y0 + 30)]),
                                       shapely.LineString([(x0 + 30, y0 - 5), (x0 + 35, y1 + 5)])], crs=CRS)
    return crops, trees, roads


def _ground(bounds):
    x0, y0, x1, y1 = bounds
    rgb = np.zeros((3, 80, 80), np.uint8)
    rgb[0], rgb[1], rgb[2] = 90, 130, 60
    return GeoRaster(rgb, Affine(1.0, 0, x0 - 8, 0, -1.0, y1 + 8), CRS)


@pytest.fixture(scope="module")
def tile():
    dem = _dem()
    b = _bounds(0, 1)
    mesh = terrain_mesh(dem, b, grid_step_m=1.0, max_error_m=0.2)
    crops, trees, roads = _inputs(b)
    ts = build_tile_scene(mesh, ground=_ground(b), crop_instances=crops, tree_points=trees, road_edges=roads,
                          tile_key="t__c000_r001", max_instances_per_node=10)
    return mesh, crops, trees, roads, ts


def _in(b, gdf):
    x, y = shapely.get_x(gdf.geometry.values), shapely.get_y(gdf.geometry.values)
    return (x >= b[0]) & (x < b[2]) & (y > b[1]) & (y <= b[3])


def test_instance_counts_match_inputs_in_the_core(tile):
    mesh, crops, trees, _, ts = tile
    inside = _in(mesh.bounds, crops) & (crops.crop != "bare_soil").to_numpy()
    counts = glb_instance_counts(ts.glb)
    crop_total = sum(v for k, v in counts.items() if not k.startswith("tree_"))
    assert crop_total == int(inside.sum())
    assert sum(v for k, v in counts.items() if k.startswith("tree_")) == int(_in(mesh.bounds, trees).sum()) == 12
    assert counts == ts.instance_counts
    doc, _ = read_glb(ts.glb)
    assert doc["extensionsUsed"] == ["KHR_mesh_quantization", "EXT_mesh_gpu_instancing", "EXT_instance_features",
                                     "EXT_structural_metadata"]
    assert doc["extensionsRequired"] == ["KHR_mesh_quantization"]
    # one mesh per model, several nodes (chunks of 10) may share it
    names = [m["name"] for m in doc["meshes"]]
    assert len(names) == len(set(names))
    assert any(n["extras"]["instance_count"] == 10 for n in doc["nodes"] if "extras" in n and "instance_count" in n["extras"])


def test_instances_stand_on_the_terrain_with_rotation_from_yaw(tile):
    mesh, crops, _, _, ts = tile
    doc, binv = read_glb(ts.glb)
    ox, oy, oz = ts.origin
    checked = 0
    for n in doc["nodes"]:
        ext = n.get("extensions", {}).get("EXT_mesh_gpu_instancing")
        if not ext:
            continue
        a = ext["attributes"]
        t, q, s = instance_trs(doc, binv, n)  # translations relative to the cell's node, made absolute
        assert len(t) == len(q) == len(s) == n["extras"]["instance_count"]
        assert doc["accessors"][a["ROTATION"]]["componentType"] == 5120 and doc["accessors"][a["ROTATION"]]["normalized"]
        assert np.allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-2)
        x, y = t[:, 0] + ox, -t[:, 2] + oy
        assert np.allclose(t[:, 1], terrain_height(mesh, x, y) - oz, atol=2e-3)
        checked += len(t)
        if not n["extras"]["model_id"].startswith("tree_"):
            # the plant's yaw is recovered from its quaternion
            gx, gy = shapely.get_x(crops.geometry.values), shapely.get_y(crops.geometry.values)
            k = np.argmin((gx[:, None] - x[None, :]) ** 2 + (gy[:, None] - y[None, :]) ** 2, axis=0)
            # normalised int8 quaternion: 1/254 per component, about 0.5 degree of yaw
            assert np.allclose(np.abs(q[:, 1]), np.abs(np.sin(crops["yaw"].to_numpy()[k] / 2)), atol=4.5e-3)
            assert np.allclose(s[:, 0], crops["scale"].to_numpy()[k], atol=1e-5)
    assert checked == ts.instances


def test_yaw_quaternion_turns_model_x_to_the_map_direction():
    yaw = np.array([0.0, np.pi / 2, np.pi / 4])
    q = yaw_to_quaternion(yaw)
    v = np.array([1.0, 0.0, 0.0])
    out = []
    for x, y, z, w in q:
        u = np.array([x, y, z])
        out.append(v + 2 * np.cross(u, np.cross(u, v) + w * v))
    out = np.array(out)
    # map direction (cos yaw, sin yaw) in (east, north) == glTF (x, -z)
    assert np.allclose(out[:, 0], np.cos(yaw)) and np.allclose(-out[:, 2], np.sin(yaw)) and np.allclose(out[:, 1], 0)


def test_glb_is_deterministic_and_records_the_origin(tile):
    mesh, crops, trees, roads, ts = tile
    again = build_tile_scene(mesh, ground=_ground(mesh.bounds), crop_instances=crops, tree_points=trees,
                             road_edges=roads, tile_key="t__c000_r001", max_instances_per_node=10)
    assert again.glb == ts.glb
    doc, _ = read_glb(ts.glb)
    root = doc["nodes"][doc["scenes"][0]["nodes"][0]]
    meta = root["extras"]["farm_scene"]
    assert meta["origin"] == [mesh.bounds[0], mesh.bounds[1], 0.0]
    assert meta["crs"] == "EPSG:32615"
    assert len(ts.glb) % 4 == 0


def test_trimesh_reloads_the_glb_with_instancing_nodes(tile):
    trimesh = pytest.importorskip("trimesh")
    import io

    _, _, _, _, ts = tile
    sc = trimesh.load(io.BytesIO(ts.glb), file_type="glb")
    assert "terrain" in " ".join(sc.geometry.keys())
    total = 0
    per_model: dict = {}
    for _edge, data in sc.graph.transforms.edge_data.items():
        md = data.get("metadata") or {}
        if "EXT_mesh_gpu_instancing" in md.get("gltf_extensions", {}):
            assert data["geometry"] == md["model_id"]  # the node references the shared model mesh
            total += int(md["instance_count"])
            per_model[md["model_id"]] = per_model.get(md["model_id"], 0) + int(md["instance_count"])
    assert per_model == ts.instance_counts
    # one geometry per model, not per instance
    assert len(sc.geometry) == len(ts.instance_counts) + 2
    assert total == ts.instances
    terrain = [g for k, g in sc.geometry.items() if "terrain" in k][0]
    assert len(terrain.faces) == ts.terrain_triangles


def test_roads_are_draped_ribbons_of_their_width(tile):
    mesh, _, _, roads, _ = tile
    rm = road_ribbons(roads, mesh, lift_m=0.05)
    assert len(rm.triangles) > 0
    z = terrain_height(mesh, rm.positions[:, 0], rm.positions[:, 1])
    assert np.allclose(rm.positions[:, 2] - z, 0.05, atol=1e-9)
    b = mesh.bounds
    assert (rm.positions[:, 0] >= b[0] - 4).all() and (rm.positions[:, 0] <= b[2] + 4).all()
    # the covered area is about length x width of each road (clipped to the tile)
    p = rm.positions[rm.triangles]
    area = 0.5 * np.abs((p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1]) - (p[:, 2, 0] - p[:, 0, 0]) * (p[:, 1, 1] - p[:, 0, 1]))
    clipped = shapely.clip_by_rect(roads.geometry.values, *b)
    expect = float(sum(g.length * w for g, w in zip(clipped, roads.width_m)))
    assert area.sum() == pytest.approx(expect, rel=0.08)


def test_bad_inputs_raise():
    dem = _dem()
    mesh = terrain_mesh(dem, _bounds(0, 0), grid_step_m=2.0)
    with pytest.raises(InputError):
        build_tile_scene("not a mesh")
    with pytest.raises(InputError, match="crop"):
        build_tile_scene(mesh, crop_instances=gpd.GeoDataFrame({"vitality": [0.5]}, geometry=gpd.points_from_xy([X0 + 1], [Y0 + 1])))
    with pytest.raises(InputError):
        read_glb(b"not a glb at all....")


def _region(tmp_path, tiles=2):
    dem = _dem(tiles=tiles)
    recs = []
    for c in range(tiles):
        for r in range(tiles):
            b = _bounds(c, r, tiles)
            key = f"reg__c{c:03d}_r{r:03d}"
            mesh = terrain_mesh(dem, b, grid_step_m=1.0)
            crops, trees, roads = _inputs(b, seed=c + 10 * r)
            ts = build_tile_scene(mesh, ground=_ground(b), crop_instances=crops, tree_points=trees, road_edges=roads,
                                  tile_key=key)
            (tmp_path / "tiles").mkdir(exist_ok=True)
            (tmp_path / "tiles" / f"{key}.glb").write_bytes(ts.glb)
            recs.append({"key": key, "core_bounds": b})
    return recs


def _walk(node, parent_m, depth=0):
    m = parent_m @ (np.array(node["transform"]).reshape(4, 4).T if "transform" in node else np.eye(4))
    yield node, m, depth
    for ch in node.get("children", []):
        yield from _walk(ch, m, depth + 1)


def _content_bounds(glb: bytes):
    """Min/max of everything in a tile glb in 3D Tiles' z-up content frame (x, -z, y)."""
    doc, binv = read_glb(glb)
    pts = []
    for n in doc["nodes"]:
        if "mesh" not in n:
            continue
        prim = doc["meshes"][n["mesh"]]["primitives"][0]
        lo, hi = accessor_bounds(doc, prim["attributes"]["POSITION"])
        ext = n.get("extensions", {}).get("EXT_mesh_gpu_instancing")
        off, nsc = node_offset_scale(n)
        if ext:
            t, _, s = instance_trs(doc, binv, n)
            model = get_model(n["extras"]["model_id"])
            hr = float(np.hypot(model.positions[:, 0], model.positions[:, 2]).max())  # yaw-invariant
            r = hr * np.maximum(s[:, 0], s[:, 2])
            pts += [np.column_stack([t[:, 0] - r, t[:, 1] + lo[1] * s[:, 1], t[:, 2] - r]).min(0),
                    np.column_stack([t[:, 0] + r, t[:, 1] + hi[1] * s[:, 1], t[:, 2] + r]).max(0)]
        else:
            pts += [lo * nsc + off, hi * nsc + off]
    p = np.array(pts)
    zup = np.column_stack([p[:, 0], -p[:, 2], p[:, 1]])
    return zup.min(0), zup.max(0)


def _box_contains(box, lo, hi, tol=1e-6):
    c = np.array(box[:3])
    axes = np.array(box[3:]).reshape(3, 3)
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    for a in axes:
        half = np.linalg.norm(a)
        d = (corners - c) @ (a / half)
        if (np.abs(d) > half + tol).any():
            return False
    return True


def test_region_tileset_rules(tmp_path):
    recs = _region(tmp_path)
    ts = region_tileset(recs, CRS, content_uri="tiles/{key}.glb", height_range=(0.0, 600.0))
    (tmp_path / "tileset.json").write_text(json.dumps(ts))
    assert ts["asset"]["version"] == "1.1"
    root = ts["root"]
    assert ts["geometricError"] > root["geometricError"]
    leaves = 0
    for node, m, depth in _walk(root, np.eye(4)):
        for ch in node.get("children", []):
            assert ch["geometricError"] < node["geometricError"]  # decreasing with depth
            # child box (in its frame) lies inside the parent box (parent frame)
            cm = np.array(ch.get("transform", np.eye(4).reshape(-1))).reshape(4, 4).T
            b = ch["boundingVolume"]["box"]
            c = np.array(b[:3])
            ax = np.array(b[3:]).reshape(3, 3)
            corners = np.array([c + sx * ax[0] + sy * ax[1] + sz * ax[2] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
            pc = (cm @ np.column_stack([corners, np.ones(8)]).T).T[:, :3]
            assert _box_contains(node["boundingVolume"]["box"], pc.min(0), pc.max(0), tol=1e-2)
        if "content" in node:
            leaves += 1
            path = tmp_path / node["content"]["uri"]
            assert path.exists()  # URI resolves
            lo, hi = _content_bounds(path.read_bytes())
            assert _box_contains(node["boundingVolume"]["box"], lo, hi)
    assert leaves == 4
    # placement: the chain of transforms maps each tile origin to its ECEF position
    from pyproj import Transformer

    to_ecef = Transformer.from_crs(CRS, "EPSG:4978", always_xy=True)
    for node, m, _ in _walk(root, np.eye(4)):
        if "content" in node:
            key = Path(node["content"]["uri"]).stem
            b = next(r["core_bounds"] for r in recs if r["key"] == key)
            ecef = np.array(to_ecef.transform(b[0], b[1], 0.0))
            assert np.allclose(m[:3, 3], ecef, atol=1e-3)
            # a point 50 m east, 30 m north, 100 m up in the tile frame
            p = m @ np.array([50.0, 30.0, 100.0, 1.0])
            assert np.allclose(p[:3], to_ecef.transform(b[0] + 50, b[1] + 30, 100.0), atol=0.02)


def test_tileset_local_crs_default_placement_and_validation():
    from farm_pipeline.core.geo import LOCAL_METRIC_CRS_WKT
    from farm_pipeline.scene.build import DEFAULT_LONLAT, enu_to_ecef_matrix

    recs = [("a__c000_r000", (0, 0, 100, 100)), ("a__c001_r000", (100, 0, 200, 100))]
    ts = region_tileset(recs, LOCAL_METRIC_CRS_WKT)
    assert np.allclose(np.array(ts["root"]["transform"]).reshape(4, 4).T, enu_to_ecef_matrix(*DEFAULT_LONLAT))
    leaves = [n for n, _, _ in _walk(ts["root"], np.eye(4)) if "content" in n]
    assert sorted(np.array(n["transform"]).reshape(4, 4).T[0, 3] for n in leaves) == [0.0, 100.0]
    with pytest.raises(InputError):
        region_tileset([], CRS)
    with pytest.raises(InputError):
        region_tileset([("a", (0, 0, 1, 1)), ("a", (1, 0, 2, 1))], CRS)
    with pytest.raises(InputError, match="geographic"):
        region_tileset(recs, "EPSG:4326")


def test_row_instances_follow_the_field_rows():
    field = gpd.GeoDataFrame({"field_id": [1], "crop": ["corn"], "row_angle": [np.pi / 6], "row_spacing_m": [0.75]},
                             geometry=[shapely.box(X0, Y0, X0 + 30, Y0 + 20)], crs=CRS)
    pts = row_instances_for_fields(field, plant_spacing_m={"corn": 0.3})
    assert len(pts) == pytest.approx(600 / (0.75 * 0.3), rel=0.05)
    x, y = shapely.get_x(pts.geometry.values), shapely.get_y(pts.geometry.values)
    # the distance across rows (normal n = (sin, cos) of the image-space angle) is quantised
    v = (x - X0) * np.sin(np.pi / 6) + (y - Y0) * np.cos(np.pi / 6)
    frac = (v / 0.75) % 1.0
    assert np.mean(np.minimum(np.abs(frac - frac.mean()), 1 - np.abs(frac - frac.mean()))) < 0.15


def _node_ok() -> bool:
    return shutil.which("node") is not None and (VIEWER / "node_modules" / "gltf-validator").exists()


@pytest.mark.skipif(not _node_ok(), reason="node or viewer/node_modules/gltf-validator missing (run `npm ci` in viewer/)")
def test_khronos_gltf_validator_reports_no_errors(tmp_path, tile):
    recs = _region(tmp_path)
    files = sorted((tmp_path / "tiles").glob("*.glb"))
    (tmp_path / "one.glb").write_bytes(tile[4].glb)
    files.append(tmp_path / "one.glb")
    res = subprocess.run(["node", str(VIEWER / "validate.mjs"), *map(str, files)], capture_output=True, text=True,
                         timeout=120)
    reports = [json.loads(line) for line in res.stdout.splitlines() if line.startswith("{")]
    assert len(reports) == len(files) == len(recs) + 1, res.stderr
    for r in reports:
        assert r["errors"] == 0, r
        assert r["warnings"] == 0, r
    assert res.returncode == 0


def test_fields_stage_table_format_is_accepted(tile):
    """crop_instances as written by fields.crops (PLANT_COLUMNS): height_m drives the scale."""
    mesh = tile[0]
    b = mesh.bounds
    df = gpd.GeoDataFrame({
        "field_id": [1, 1, 2], "crop": ["soybean", "corn", "harvested"], "model": ["soybean_v1", "corn_v1", "stubble_v1"],
        "stage": np.array([3, 2, 0], np.int16), "vitality": np.array([0.9, 0.5, np.nan], np.float32),
        "yaw": np.array([0.3, 1.0, 2.0], np.float32), "scale": np.ones(3, np.float32),
        "height_m": np.array([0.9, 2.4, np.nan], np.float32),
        "x": [b[0] + 5, b[0] + 6, b[0] + 7], "y": [b[1] + 5, b[1] + 6, b[1] + 7], "z": [0.0, 0.0, 0.0]},
        geometry=gpd.points_from_xy([b[0] + 5, b[0] + 6, b[0] + 7], [b[1] + 5, b[1] + 6, b[1] + 7]), crs=CRS)
    ts = build_tile_scene(mesh, crop_instances=df)
    assert ts.instance_counts == {"corn_stage2_v0": 1, "harvested_stage1_v1": 1, "soybean_stage3_v1": 1}
    doc, binv = read_glb(ts.glb)
    for n in doc["nodes"]:
        ext = n.get("extensions", {}).get("EXT_mesh_gpu_instancing")
        if not ext:
            continue
        s = accessor_array(doc, binv, ext["attributes"]["SCALE"])[0]
        mid = n["extras"]["model_id"]
        want = {"corn_stage2_v0": 2.4, "soybean_stage3_v1": 0.9}.get(mid)
        if want is not None:
            assert s[1] * get_model(mid).nominal_height == pytest.approx(want, rel=1e-5)
        else:
            assert s[1] == pytest.approx(1.0)


def test_scene_assets_materialize_for_two_neighbouring_tiles(tmp_path):
    """terrain_mesh -> tile_scene -> topdown_render per tile, then region_tileset (Dagster materialize)."""
    from dagster import DagsterInstance, SourceAsset, materialize

    from assets import scene as scene_assets
    from assets.partitions import tiles_partitions
    from assets.ingest import elevation_tile, imagery_tile
    from assets.partitions import TILES
    from farm_pipeline.io.raster import read_geotiff, write_geoparquet, write_geotiff
    from farm_pipeline.synth.farm import write_synthetic_region
    from farm_pipeline.scene.terrain import TerrainMesh, border_vertices
    from resources import FarmArtifactIOManager, RegionCatalog

    sc = write_synthetic_region(tmp_path / "reg", name="scn", seed=5, size_m=256, pixel_size=1.0, tile_size_m=128,
                                halo_m=16)
    catalog = RegionCatalog(region_configs=[str(tmp_path / "reg" / "region.yaml")])
    keys = catalog.tile_keys()[:2]  # c000_r000 and its eastern neighbour c001_r000
    art = tmp_path / "art"
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, catalog.tile_keys())
    io = FarmArtifactIOManager(root=str(art))
    for key in keys:
        _, tile = catalog.tile(key)
        # upstream stages other engineers own: stand-ins written where their assets would be
        if "grass_layer" in scene_assets.AVAILABLE_INPUTS:
            g = GeoRaster(np.stack([np.full((144, 144), v, np.uint8) for v in (90, 130, 60)]), tile.halo_transform, CRS)
            write_geotiff(g, (art / "grass_layer").mkdir(parents=True, exist_ok=True) or art / "grass_layer" / f"{key}.tif")
        if "tree_points" in scene_assets.AVAILABLE_INPUTS:
            t = sc.trees.rename(columns={"crown_radius_m": "crown_radius", "height_m": "height"})
            write_geoparquet(t[tile.core_contains(t.geometry.x, t.geometry.y)],
                             (art / "tree_points").mkdir(parents=True, exist_ok=True) or art / "tree_points" / f"{key}.parquet")
        if "tile_roads" in scene_assets.AVAILABLE_INPUTS:  # the tile's cut of the region road graph
            write_geoparquet(sc.roads, (art / "tile_roads").mkdir(parents=True, exist_ok=True) or art / "tile_roads" / f"{key}.parquet")
        if "crop_instances" in scene_assets.AVAILABLE_INPUTS:
            ci = row_instances_for_fields(sc.fields, bounds=tile.core_bounds)
            write_geoparquet(ci, (art / "crop_instances").mkdir(parents=True, exist_ok=True) or art / "crop_instances" / f"{key}.parquet")
        if "water_bodies" in scene_assets.AVAILABLE_INPUTS:  # no water in this scene
            import geopandas as gpd

            wb = gpd.GeoDataFrame({"surface_m": np.zeros(0)}, geometry=[], crs=sc.roads.crs)
            write_geoparquet(wb, (art / "water_bodies").mkdir(parents=True, exist_ok=True) or art / "water_bodies" / f"{key}.parquet")
        if "farmsteads" in scene_assets.AVAILABLE_INPUTS:  # no farmstead in this scene
            import geopandas as gpd

            from farm_pipeline.environment.farmsteads import FARMSTEAD_COLUMNS

            fs = gpd.GeoDataFrame({c: [] for c in FARMSTEAD_COLUMNS[:-1]}, geometry=[], crs=sc.roads.crs)
            write_geoparquet(fs, (art / "farmsteads").mkdir(parents=True, exist_ok=True) or art / "farmsteads" / f"{key}.parquet")
        sources = [SourceAsset(k, partitions_def=tiles_partitions) for k in scene_assets.AVAILABLE_INPUTS]
        res = materialize([imagery_tile, elevation_tile, scene_assets.terrain_mesh, scene_assets.tile_scene,
                           scene_assets.topdown_render, scene_assets.tile_lod, *sources], partition_key=key, instance=instance,
                          resources={"regions": catalog, "io_manager": io})
        assert res.success
        md = res.asset_materializations_for_node("tile_scene")[0].metadata
        assert md["origin"].value == [tile.core_bounds[0], tile.core_bounds[1], 0.0]
        assert "data:image/jpeg;base64" in md["preview"].value
        glb = tile_glb_from_contents(lambda name: (art / "tile_scene" / key / name).read_bytes())
        assert glb[:4] == b"glTF"
        if "tree_points" in scene_assets.AVAILABLE_INPUTS:
            assert sum(v for k, v in glb_instance_counts(glb).items() if k.startswith("tree_")) > 0
        r = read_geotiff(art / "topdown_render" / f"{key}.tif")
        img = read_geotiff(art / "imagery_tile" / f"{key}.tif")
        rs, cs = catalog.tile(key)[1].core_in_halo  # the render is stored over the tile core only
        assert r.data.shape[1:] == img.data[0][rs, cs].shape
        assert r.transform == img.transform * Affine.translation(cs.start, rs.start)
        # tile_lod drapes exactly this core (PNG, lossless), whichever halo the tile has
        lod_doc, lod_bin = read_glb((art / "tile_lod" / f"{key}.glb").read_bytes())
        bv = lod_doc["bufferViews"][lod_doc["images"][0]["bufferView"]]
        png = np.frombuffer(lod_bin[bv.get("byteOffset", 0):bv.get("byteOffset", 0) + bv["byteLength"]], np.uint8)
        tex = cv2.cvtColor(cv2.imdecode(png, cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
        core = np.ascontiguousarray(np.moveaxis(r.data, 0, -1)[..., :3])
        assert np.array_equal(tex, cv2.resize(core, tex.shape[1::-1], interpolation=cv2.INTER_AREA))
        # its sidecar: the tile's own objects overhanging the core into the halo (never the core)
        ov = art / "render_overhang" / f"{key}.tif"
        if ov.exists():
            o = read_geotiff(ov)
            assert o.transform == img.transform and o.data.shape[1:] == img.data.shape[1:]
            assert not o.valid[rs, cs].any() and o.valid.any() and not o.data[:, ~o.valid].any()
    m0 = TerrainMesh.from_bytes((art / "terrain_mesh" / f"{keys[0]}.bin").read_bytes())
    m1 = TerrainMesh.from_bytes((art / "terrain_mesh" / f"{keys[1]}.bin").read_bytes())
    assert np.array_equal(border_vertices(m0, "east"), border_vertices(m1, "west"))
    res = materialize([scene_assets.region_tileset], instance=instance, resources={"regions": catalog, "io_manager": io})
    assert res.success
    ts = json.loads((art / "region_tileset" / "region_tileset.json").read_text())
    uris = [n["content"]["uri"] for n, _, _ in _walk(ts["root"], np.eye(4)) if "content" in n]
    # the root's coarse content, two tiles with coarse content + streamed contents (base + cells, issue 17),
    # two (not built) with the full URI only
    built = [k for k in keys if (art / "tile_scene" / k).is_dir()]
    streamed = [u for u in uris if any(f"/tile_scene/{k}/" in u for k in built)]
    assert len(streamed) >= 4 and sum("/base.glb" in u for u in streamed) == 2
    assert sum("/tile_scene/" in u for u in uris) == 2 + len(streamed)
    assert len(uris) == 5 + len(streamed)
    base = art / "region_tileset"
    # the root's and the two materialised tiles' resolve
    assert sum((base / u).resolve().exists() for u in uris) == 3 + len(streamed)
    assert ts["root"]["refine"] == "REPLACE" and ts["root"]["content"]["uri"].startswith("nodes/scn/")
    assert ts["extras"]["farm_scene"]["tiles_without_lod"] == 2
    lods = [n for n, _, _ in _walk(ts["root"], np.eye(4)) if "tile_lod" in n.get("content", {}).get("uri", "")]
    assert len(lods) == 2 and all(n["refine"] == "REPLACE" and n["geometricError"] > 0 for n in lods)
    assert all(n["boundingVolume"]["box"][11] < 200 for n in lods)  # tight, not -500..9000 m


def test_combined_tileset_of_two_regions_contains_both(tmp_path):
    from farm_pipeline.scene.build import combine_tilesets

    a = region_tileset([("a__c000_r000", (X0, Y0, X0 + 64, Y0 + 64))], CRS, height_range=(0, 100))
    b = region_tileset([("b__c000_r000", (X0 + 5000, Y0, X0 + 5064, Y0 + 64))], CRS, height_range=(0, 100))
    c = combine_tilesets({"a": a, "b": b})
    json.dumps(c)  # plain JSON types only
    assert [k["extras"]["region"] for k in c["root"]["children"]] == ["a", "b"]
    assert "transform" not in c["root"]  # ECEF root; the regions keep their ENU transforms
    for k in c["root"]["children"]:
        m = np.array(k["transform"]).reshape(4, 4).T
        bx = k["boundingVolume"]["box"]
        ctr = m @ np.array([*bx[:3], 1.0])
        assert _box_contains(c["root"]["boundingVolume"]["box"], ctr[:3], ctr[:3])
    assert combine_tilesets({"a": a}) is a
