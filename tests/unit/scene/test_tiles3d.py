"""Region 3D Tiles at scale (external block tilesets), tight volumes, tile HLOD, vertical datum (issue 17)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from farm_pipeline.core.errors import ConfigError
from farm_pipeline.io.tiles3d import (
    ROOT_FILE,
    glb_content_box,
    height_offset,
    lod_grid,
    lod_info,
    merge_lods,
    region_tileset_files,
    tile_lod,
    vertical_datum_of_crs,
)
from tests.unit.scene.test_scene import CRS, X0, Y0, _box_contains, _content_bounds, _walk, tile  # noqa: F401

pytestmark = pytest.mark.unit


def _grid(n, size=512.0):
    return [(f"r__c{c:03d}_r{r:03d}", (X0 + c * size, Y0 - (r + 1) * size, X0 + (c + 1) * size, Y0 - r * size))
            for r in range(n) for c in range(n)]


def _nbytes(obj) -> int:
    return len(json.dumps(obj, sort_keys=True, separators=(",", ":")).encode())


def test_root_tileset_stays_small_at_40000_tiles_and_one_new_tile_rewrites_one_block():
    recs = _grid(200)  # 40,000 keys, no scenes
    files = region_tileset_files(recs, CRS, content_uri="../tile_scene/{key}.glb", height_range=(0, 600))
    root = files[ROOT_FILE]
    assert _nbytes(root) < 1_000_000
    assert max(_nbytes(v) for v in files.values()) < 1_000_000
    assert root["extras"]["farm_scene"]["tiles"] == 40000
    # every tile is a leaf of exactly one block; the root references blocks only
    n_leaves = sum(1 for f in files.values() for node, _, _ in _walk(f["root"], np.eye(4))
                   if node.get("content", {}).get("uri", "").endswith(".glb"))
    assert n_leaves == 40000
    # a new tile (a 201st column on row 0) changes the root and the one block it falls in
    more = region_tileset_files(recs + _grid(201)[200:201], CRS, content_uri="../tile_scene/{key}.glb",
                                height_range=(0, 600))
    changed = sorted(k for k in more if files.get(k) != more[k])
    assert ROOT_FILE in changed and len(changed) == 2, changed
    # (its time is a benchmark figure, benchmarks/streaming.py, not a test assertion)


def _nodes(files, name=ROOT_FILE, m=np.eye(4), depth=0):
    """(node, parent, world matrix, depth, file) over the tileset, following external tilesets."""
    def walk(node, parent, m, depth, fname):
        mm = m @ (np.array(node["transform"]).reshape(4, 4).T if "transform" in node else np.eye(4))
        yield node, parent, mm, depth, fname
        uri = node.get("content", {}).get("uri", "")
        if uri.endswith(".json"):
            import posixpath
            sub = posixpath.normpath(posixpath.join(posixpath.dirname(fname), uri))
            ext = files[sub]["root"]
            assert ext["geometricError"] <= node["geometricError"] + 1e-9
            yield from walk(ext, node, mm, depth + 1, sub)
        for ch in node.get("children", []):
            yield from walk(ch, node, mm, depth + 1, fname)
    yield from walk(files[name]["root"], None, m, depth, name)


def _world_corners(box, m):
    c, ax = np.array(box[:3]), np.array(box[3:]).reshape(3, 3)
    corners = np.array([c + sx * ax[0] + sy * ax[1] + sz * ax[2] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    return (m @ np.column_stack([corners, np.ones(8)]).T).T[:, :3]


def test_tight_volumes_hlod_and_measured_errors(tmp_path, tile):
    mesh, _, _, _, ts = tile
    rgb = np.full((64, 64, 3), 120, np.uint8)
    lod = tile_lod(mesh, ts.glb, rgb, grid_cells=8, tile_key="t__c000_r001")
    # measured: the coarse grid deviates from the terrain; the tallest tree is left out
    assert 0 < lod.terrain_error_m < 60 and lod.tallest_instance_m > 4
    assert lod.geometric_error == max(lod.terrain_error_m, lod.tallest_instance_m)
    lo, hi = glb_content_box(ts.glb)
    assert np.allclose(lo, _content_bounds(ts.glb)[0], atol=1e-3) and np.allclose(hi, _content_bounds(ts.glb)[1], atol=1e-3)
    info = lod_info(lod.glb[:4096] if len(lod.glb) > 4096 else lod.glb)
    assert info["height_range"][0] <= lo[2] and info["height_range"][1] >= hi[2]
    assert info["height_range"][1] - info["height_range"][0] < 400  # not -500..9000
    key, b = "t__c000_r001", tuple(mesh.bounds)
    (tmp_path / "scene").mkdir()
    (tmp_path / "scene" / f"{key}.glb").write_bytes(ts.glb)
    (tmp_path / "lod").mkdir()
    (tmp_path / "lod" / f"{key}.glb").write_bytes(lod.glb)
    others = [(f"t__c{c:03d}_r{r:03d}", (b[0] + c * 64, b[1] - (r - 1) * 64, b[2] + c * 64, b[3] - (r - 1) * 64))
              for c in range(4) for r in range(4) if (c, r) != (0, 1)]
    files = region_tileset_files([(key, b)] + others, CRS, content_uri="../scene/{key}.glb",
                                 lod_uri="../lod/{key}.glb", tile_info={key: info}, height_range=(0, 600),
                                 block_tiles=2)
    assert len(files) == 5  # root + 4 blocks
    assert files[ROOT_FILE]["extras"]["farm_scene"]["tiles_without_lod"] == 15
    # every tile with a LOD (the same coarse glb for all 16 here) and every node above them with content
    grid, rgb_l, ge_l = lod_grid(lod.glb)
    (tmp_path / "nodes").mkdir()

    def node_lod(node_id, cr, span, members):
        data, ge = merge_lods([(m, grid, rgb_l, ge_l, c) for _, m, c in members], cr, span, name=node_id)
        (tmp_path / "nodes" / f"{node_id}.glb").write_bytes(data)
        return f"../nodes/{node_id}.glb", ge

    keys = [key] + [k for k, _ in others]
    for k in keys[1:]:
        (tmp_path / "lod" / f"{k}.glb").write_bytes(lod.glb)
    files = region_tileset_files([(key, b)] + others, CRS, content_uri="../scene/{key}.glb",
                                 lod_uri="../lod/{key}.glb", tile_info={k: info for k in keys}, height_range=(0, 600),
                                 block_tiles=2, node_lod=node_lod)
    assert files[ROOT_FILE]["extras"]["farm_scene"]["nodes_with_lod"] == 5  # 4 blocks and the root
    seen = {"lod": 0, "full": 0, "node": 0}
    for node, parent, m, depth, fname in _nodes(files):
        if parent is not None:
            pm = m @ np.linalg.inv(np.array(node["transform"]).reshape(4, 4).T) if "transform" in node else m
            wc = _world_corners(node["boundingVolume"]["box"], m)
            # parent box in the parent's frame
            inv = np.linalg.inv(pm)
            loc = (inv @ np.column_stack([wc, np.ones(8)]).T).T[:, :3]
            assert _box_contains(parent["boundingVolume"]["box"], loc.min(0), loc.max(0), tol=1e-2)
            # geometric errors decrease with depth (equal only across an external-tileset link)
            if parent.get("content", {}).get("uri", "").endswith(".json"):
                assert node["geometricError"] <= parent["geometricError"]
            else:
                assert node["geometricError"] < parent["geometricError"]
            if not node.get("content", {}).get("uri", "").endswith(".json") and fname == ROOT_FILE or depth:
                assert node["geometricError"] <= parent["geometricError"]
                if parent.get("content", {}).get("uri", "").endswith(".json") is False:
                    assert node["geometricError"] < parent["geometricError"] or parent.get("content")
        uri = node.get("content", {}).get("uri", "")
        if uri.endswith(".glb"):
            path = (tmp_path / "x" / fname).parent / uri
            if path.resolve().exists():
                data = path.resolve().read_bytes()
                clo, chi = glb_content_box(data)
                assert _box_contains(node["boundingVolume"]["box"], clo, chi, tol=1e-2)
                seen["lod" if "/lod/" in uri else "node" if "/nodes/" in uri else "full"] += 1
                if "/lod/" in uri:
                    assert node["refine"] == "REPLACE" and node["geometricError"] == info["geometric_error"]
                    assert node["children"][0]["geometricError"] == 0
    assert seen == {"lod": 16, "full": 1, "node": 5}
    # every level has content; errors grow with the span (texel size of the coarser mosaics)
    assert all("content" in n for n, _, _, _, _ in _nodes(files))


def _need_egm96():
    """The EGM96 grid ships with Debian's proj-data (.ci/run installs it); a user's machine
    without it skips these two checks with the reason, the rest of the datum logic still runs."""
    try:
        height_offset("EGM96")
    except ConfigError as exc:
        if "not found" in str(exc):
            pytest.skip(f"EGM96 grid not installed ({exc}); apt-get install proj-data")
        raise


def test_vertical_datum_egm96_at_a_known_point_and_offsets():
    _need_egm96()
    fn, desc = height_offset("EGM96")
    # EGM96 undulation near 39N 98W (Kansas) is about -28 m (NGA EGM96 15' grid)
    assert fn(-98.0, 39.0) == pytest.approx(-27.79, abs=0.05)
    assert "egm96_15" in desc
    assert height_offset(None) == (None, "ellipsoid (not stated)")
    assert height_offset("ellipsoid")[0] is None
    fn2, d2 = height_offset("NAVD88", -28.5)
    assert fn2(0, 0) == -28.5 and "NAVD88" in d2
    with pytest.raises(ConfigError, match="geoid_offset_m"):
        height_offset("NAVD88")
    assert vertical_datum_of_crs("EPSG:32615+5773") == "EPSG:5773"
    assert vertical_datum_of_crs("EPSG:32615") is None


def test_tileset_heights_follow_the_geoid():
    _need_egm96()
    recs = _grid(2)
    flat = region_tileset_files(recs, CRS, height_range=(0, 100), block_tiles=None)[ROOT_FILE]
    fn, desc = height_offset("EGM96")
    geo = region_tileset_files(recs, CRS, height_range=(0, 100), block_tiles=None, height_offset=fn,
                               vertical_datum=desc)[ROOT_FILE]
    a = [n for n, _, _ in _walk(flat["root"], np.eye(4)) if "content" in n][0]
    g = [n for n, _, _ in _walk(geo["root"], np.eye(4)) if "content" in n][0]
    dz = np.array(g["transform"]).reshape(4, 4).T[:3, 3] - np.array(a["transform"]).reshape(4, 4).T[:3, 3]
    # UTM 15N at 500 km E, 4600 km N ~ 41.5N 93W: EGM96 about -30 m, straight down in the ENU root
    assert -40 < dz[2] < -20 and np.hypot(dz[0], dz[1]) < 0.5
    assert geo["extras"]["farm_scene"]["vertical_datum"]["datum"].startswith("EGM96")


def test_khronos_gltf_validator_accepts_the_lod_glb(tmp_path, tile):
    import shutil
    import subprocess

    from tests.unit.scene.test_scene import VIEWER, _node_ok

    if not _node_ok():
        pytest.skip("node or viewer/node_modules/gltf-validator missing (run `npm ci` in viewer/)")
    mesh, _, _, _, ts = tile
    g = np.random.default_rng(0).integers(0, 255, (64, 64, 3)).astype(np.uint8)
    p = tmp_path / "lod.glb"
    lod = tile_lod(mesh, ts.glb, g, grid_cells=8, tile_key="t__c000_r001").glb
    p.write_bytes(lod)
    grid, rgb, ge = lod_grid(lod)
    q = tmp_path / "node.glb"
    q.write_bytes(merge_lods([(np.eye(4), grid, rgb, ge, (0, 0)), (np.eye(4), grid + [64, 0, 0], rgb, ge, (1, 0))],
                             (0, 0), 2)[0])
    res = subprocess.run([shutil.which("node"), str(VIEWER / "validate.mjs"), str(p), str(q)], capture_output=True,
                         text=True, timeout=120)
    reports = [json.loads(line) for line in res.stdout.splitlines() if line.startswith("{")]
    assert len(reports) == 2, res.stderr
    for r in reports:
        assert r["errors"] == 0 and r["warnings"] == 0, r


def test_instanced_nodes_carry_per_instance_metadata(tile):
    """EXT_instance_features + EXT_structural_metadata: one property table per instanced node (implicit
    feature ids = instance index); decoded values are the inputs'. (The Khronos validator does not check
    these extensions, so they are checked here.)"""
    from farm_pipeline.io.gltf import read_glb

    mesh, crops, trees, _, ts = tile
    doc, binv = read_glb(ts.glb)
    assert {"EXT_instance_features", "EXT_structural_metadata"} <= set(doc["extensionsUsed"])
    meta = doc["extensions"]["EXT_structural_metadata"]
    enums = {k: [v["name"] for v in e["values"]] for k, e in meta["schema"]["enums"].items()}
    tables = meta["propertyTables"]
    seen_heights, n_total, crops_seen = [], 0, set()
    for n in doc["nodes"]:
        ext = n.get("extensions", {})
        if "EXT_mesh_gpu_instancing" not in ext:
            continue
        count = doc["accessors"][ext["EXT_mesh_gpu_instancing"]["attributes"]["TRANSLATION"]]["count"]
        fid = ext["EXT_instance_features"]["featureIds"][0]
        assert "attribute" not in fid and fid["featureCount"] == count
        tb = tables[fid["propertyTable"]]
        assert tb["count"] == count
        cls = meta["schema"]["classes"][tb["class"]]["properties"]

        def values(name):
            bv = doc["bufferViews"][tb["properties"][name]["values"]]
            assert bv["byteOffset"] % 8 == 0
            p = cls[name]
            if p["type"] == "ENUM":
                dt = {"UINT8": np.uint8, "UINT16": np.uint16}[meta["schema"]["enums"][p["enumType"]]["valueType"]]
            else:
                dt = {"INT32": np.int32, "FLOAT32": np.float32, "UINT8": np.uint8}[p["componentType"]]
            v = np.frombuffer(binv, dt, count=count, offset=bv["byteOffset"])
            return v / 255.0 if p.get("normalized") else v

        n_total += count
        if tb["class"] == "tree":
            assert n["extras"]["model_id"].startswith("tree")
            seen_heights += list(values("height_m"))
            assert set(enums["species"][i] for i in values("species")) <= {"pine", "oak", "unknown"}
        else:
            crops_seen |= {enums["crop"][i] for i in values("crop")}
            v = values("vitality")
            assert ((v >= 0) & (v <= 1)).all() and (values("field_id") == -1).all()
    assert n_total == ts.instances
    x, y = trees.geometry.x.to_numpy(), trees.geometry.y.to_numpy()
    b = mesh.bounds
    core = (x >= b[0]) & (x < b[2]) & (y >= b[1]) & (y < b[3])
    assert np.allclose(sorted(seen_heights), sorted(np.clip(trees["height"].to_numpy()[core], 0.5, 120)), atol=1e-4)
    assert crops_seen <= set(crops["crop"]) and crops_seen


def test_region_config_states_the_vertical_datum(tmp_path):
    from assets.scene import _vertical
    from farm_pipeline.core.config import region_from_dict

    base = {"name": "vd", "imagery": "x.png", "pixel_size": 1.0}
    assert _vertical(region_from_dict(base))[1] == "ellipsoid (not stated)"
    fn, desc = _vertical(region_from_dict({**base, "vertical_datum": "EGM96"}))
    assert fn(-98.0, 39.0) == pytest.approx(-27.79, abs=0.05)
    fn, desc = _vertical(region_from_dict({**base, "vertical_datum": "NAVD88", "geoid_offset_m": -28.0}))
    assert fn(0, 0) == -28.0 and desc.startswith("NAVD88")
    with pytest.raises(ConfigError, match="geoid_offset_m"):
        _vertical(region_from_dict({**base, "vertical_datum": "NAVD88"}))
    with pytest.raises(Exception, match="geoid_offset_m"):
        region_from_dict({**base, "geoid_offset_m": float("nan")})
