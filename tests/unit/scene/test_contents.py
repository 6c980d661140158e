"""Small tiles (issue 17, item 2): quantized geometry and instances, spatial instance cells as
streamed leaf contents of at most 4 MB each, each with a tight box."""

from __future__ import annotations

import json
import re
import shutil
import subprocess

import numpy as np
import pytest

from farm_pipeline.checks import check_glb
from farm_pipeline.io.gltf import accessor_array, instance_trs, node_offset_scale, quantize_positions, read_glb
from farm_pipeline.io.tiles3d import (
    CONTENTS_INDEX,
    MAX_CONTENT_BYTES,
    ROOT_FILE,
    TALL_INSTANCE_M,
    glb_content_box,
    lod_info,
    region_tileset_files,
    split_tile_contents,
    tallest_instance_m,
    tile_content_files,
    tile_glb_from_contents,
    tile_lod,
)
from farm_pipeline.scene.build import build_tile_scene, glb_instance_counts
from tests.unit.scene.test_scene import (  # noqa: F401
    CRS,
    VIEWER,
    _bounds,
    _dem,
    _ground,
    _inputs,
    _node_ok,
    _walk,
    terrain_mesh,
)

pytestmark = pytest.mark.unit


@pytest.fixture(scope="module")
def celled():
    b = _bounds(0, 1)
    mesh = terrain_mesh(_dem(), b, grid_step_m=1.0, max_error_m=0.2)
    crops, trees, roads = _inputs(b)
    ts = build_tile_scene(mesh, ground=_ground(b), crop_instances=crops, tree_points=trees, road_edges=roads,
                          tile_key="t__c000_r001", cell_m=32.0, max_cell_instances=40)
    return mesh, ts


def test_quantized_positions_round_trip_and_share_a_lattice_across_tiles():
    rng = np.random.default_rng(1)
    a = np.column_stack([rng.uniform(0, 256, 500), rng.uniform(240, 280, 500), rng.uniform(-256, 0, 500)])
    q, xf = quantize_positions(a)
    assert q.dtype == np.int16 and q.shape == (500, 4)
    back = q[:, :3] / 32767.0 * np.array(xf["scale"]) + np.array(xf["translation"])
    step = xf["scale"][0] / 32767.0
    assert np.abs(back - a).max() <= step / 2 + 1e-9 and step < 5e-3
    # a neighbouring tile (shifted by the tile size): its border vertices dequantize to the same values
    b = a + [256.0, 0.0, 0.0]
    qb, xb = quantize_positions(b)
    assert xb["scale"] == xf["scale"]
    lat_a = (back - np.array(xf["translation"])) / step
    assert np.allclose(np.array(xb["translation"]) / step, np.round(np.array(xb["translation"]) / step))
    assert np.allclose(lat_a, np.round(lat_a), atol=1e-6)


def test_scene_geometry_and_instances_are_quantized(celled):
    mesh, ts = celled
    doc, binv = read_glb(ts.glb)
    assert "KHR_mesh_quantization" in doc["extensionsRequired"]
    terr = next(n for n in doc["nodes"] if n.get("name") == "terrain")
    prim = doc["meshes"][terr["mesh"]]["primitives"][0]
    pa = doc["accessors"][prim["attributes"]["POSITION"]]
    assert pa["componentType"] == 5122 and pa["normalized"]
    assert doc["bufferViews"][pa["bufferView"]]["byteStride"] == 8
    off, sc = node_offset_scale(terr)
    pos = accessor_array(doc, binv, prim["attributes"]["POSITION"]) * sc + off
    want = np.column_stack([mesh.vertices[:, 0] - mesh.bounds[0], mesh.vertices[:, 2],
                            -(mesh.vertices[:, 1] - mesh.bounds[1])])
    assert np.abs(pos - want).max() < sc[0] / 32767
    assert doc["accessors"][prim["attributes"]["NORMAL"]]["componentType"] == 5120
    inst = [n for n in doc["nodes"] if "EXT_mesh_gpu_instancing" in n.get("extensions", {})]
    for n in inst:
        a = n["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]
        assert doc["accessors"][a["ROTATION"]]["componentType"] == 5120
        assert doc["accessors"][a["TRANSLATION"]]["componentType"] == 5126
        # relative to the cell's corner: inside the cell
        t_rel = accessor_array(doc, binv, a["TRANSLATION"])
        x0, y0, x1, y1 = ts.extras["cells"][n["extras"]["cell"]]
        assert n["translation"] == [x0, 0.0, -y0]
        assert (t_rel[:, 0] >= -1e-4).all() and (t_rel[:, 0] <= x1 - x0 + 1e-4).all()
        assert (-t_rel[:, 2] >= -1e-4).all() and (-t_rel[:, 2] <= y1 - y0 + 1e-4).all()
    assert len({n["extras"]["cell"] for n in inst}) > 2
    ok, msg, _ = check_glb(ts.glb, size_xz=(mesh.bounds[2] - mesh.bounds[0], mesh.bounds[3] - mesh.bounds[1]))
    assert ok, msg


def test_split_contents_hold_the_scene_each_small_with_a_tight_box(celled):
    mesh, ts = celled
    parts = split_tile_contents(ts.glb, "t__c000_r001")
    assert parts[0].name == "base" and len(parts) > 3
    doc0, _ = read_glb(parts[0].glb)
    assert not any("EXT_mesh_gpu_instancing" in n.get("extensions", {}) for n in doc0["nodes"])
    assert {n.get("name") for n in doc0["nodes"]} >= {"terrain", "roads"}
    total: dict = {}
    for p in parts:
        assert len(p.glb) <= MAX_CONTENT_BYTES
        ok, msg, _ = check_glb(p.glb)
        assert ok, (p.name, msg)
        lo, hi = glb_content_box(p.glb)
        assert np.allclose(lo, p.lo) and np.allclose(hi, p.hi)
        for k, v in glb_instance_counts(p.glb).items():
            total[k] = total.get(k, 0) + v
        if p.name != "base":
            # a cell's box is its cell (plus the models' radius), not the tile
            x0, y0, x1, y1 = ts.extras["cells"][p.name.removesuffix(".tall")]
            assert lo[0] > x0 - 30 and hi[0] < x1 + 30 and lo[1] > y0 - 30 and hi[1] < y1 + 30
    assert total == ts.instance_counts
    # instances keep their metadata: one property table per node, in the content
    d, binv = read_glb(parts[1].glb)
    meta = d["extensions"]["EXT_structural_metadata"]
    for n in d["nodes"]:
        ext = n.get("extensions", {})
        if "EXT_instance_features" in ext:
            tb = meta["propertyTables"][ext["EXT_instance_features"]["featureIds"][0]["propertyTable"]]
            t, _, _ = instance_trs(d, binv, n)
            assert tb["count"] == len(t)
    # deterministic
    assert [p.glb for p in split_tile_contents(ts.glb, "t__c000_r001")] == [p.glb for p in parts]


def test_region_tileset_streams_the_cells_below_the_coarse_level(celled):
    mesh, ts = celled
    g = np.random.default_rng(0).integers(0, 255, (64, 64, 3)).astype(np.uint8)
    lod = tile_lod(mesh, ts.glb, g, grid_cells=8, tile_key="t__c000_r001")
    info = lod_info(lod.glb)
    assert [c["name"] for c in info["contents"]] == [c.name for c in lod.contents]
    files = region_tileset_files([("t__c000_r001", mesh.bounds)], CRS, content_uri="../tile_scene/{key}.glb",
                                 lod_uri="../tile_lod/{key}.glb", tile_info={"t__c000_r001": info},
                                 contents_uri="../tile_contents/{key}/{name}.glb", block_tiles=None)
    nodes = list(_walk(files[ROOT_FILE]["root"], np.eye(4)))
    uris = [n["content"]["uri"] for n, _, _ in nodes if "content" in n]
    assert "../tile_scene/t__c000_r001.glb" not in uris
    assert uris.count("../tile_lod/t__c000_r001.glb") == 1
    assert sum(u.startswith("../tile_contents/t__c000_r001/") for u in uris) == len(lod.contents)
    lodn = next(n for n, _, _ in nodes if n.get("content", {}).get("uri", "").startswith("../tile_lod"))
    leaf = lodn["children"][0]
    assert leaf["refine"] == "ADD" and 0 < leaf["geometricError"] < lodn["geometricError"]
    # each content of instances behind an empty tile with the content's own error (its tallest
    # instance): a cell of low plants refines at its crops' height, not at the tile's tallest tree
    by_name = {c.name: c for c in lod.contents}
    errs = {}
    for gate in leaf["children"]:
        assert "content" not in gate and len(gate["children"]) == 1 and gate["refine"] == "ADD"
        (c,) = gate["children"]
        assert c["geometricError"] == 0 and gate["geometricError"] < leaf["geometricError"]
        name = c["content"]["uri"].rsplit("/", 1)[1][:-4]
        part = by_name[name]
        assert part.error_m == pytest.approx(tallest_instance_m(part.glb))
        assert gate["geometricError"] == pytest.approx(min(part.error_m, leaf["geometricError"] - 1e-3), abs=1e-4)
        assert gate["boundingVolume"] == c["boundingVolume"]
        errs[name] = gate["geometricError"]
    low = [e for n, e in errs.items() if not n.endswith(".tall")]
    tall = [e for n, e in errs.items() if n.endswith(".tall")]
    assert low and tall and max(low) <= TALL_INSTANCE_M < min(tall)
    assert leaf["geometricError"] == pytest.approx(min(lod.tallest_instance_m, lodn["geometricError"] - 1e-3))


@pytest.mark.skipif(not _node_ok(), reason="node or viewer/node_modules/gltf-validator missing (run `npm ci` in viewer/)")
def test_khronos_gltf_validator_accepts_the_quantized_scene_and_its_contents(tmp_path, celled):
    _, ts = celled
    paths = [tmp_path / "scene.glb"]
    paths[0].write_bytes(ts.glb)
    for p in split_tile_contents(ts.glb, "t__c000_r001")[:4]:
        paths.append(tmp_path / f"{p.name}.glb")
        paths[-1].write_bytes(p.glb)
    res = subprocess.run([shutil.which("node"), str(VIEWER / "validate.mjs"), *map(str, paths)], capture_output=True,
                         text=True, timeout=300)
    reports = [json.loads(line) for line in res.stdout.splitlines() if line.startswith("{")]
    assert len(reports) == len(paths), res.stderr
    for r in reports:
        assert r["errors"] == 0 and r["warnings"] == 0, r


def test_tile_scene_is_stored_once_as_its_contents_and_reads_back_whole(celled, tmp_path):
    """Issue 17/18: the stored tile is its streamed contents (what the tileset references) plus an
    index; the whole glb made from them holds the same instances, metadata and root extras, and
    splits into byte-identical contents again."""
    from dagster import asset, materialize

    from farm_pipeline.io.gltf import read_glb as rg
    from resources.io import CONTENTS_FORMAT, FarmArtifactIOManager

    _, ts = celled
    files = tile_content_files(ts.glb, "t__c000_r001")
    parts = split_tile_contents(ts.glb, "t__c000_r001")
    assert sorted(files) == sorted([f"{p.name}.glb" for p in parts] + [CONTENTS_INDEX])
    assert all(files[f"{p.name}.glb"] == p.glb for p in parts)
    whole = tile_glb_from_contents(files.__getitem__)
    assert glb_instance_counts(whole) == ts.instance_counts
    d0, _ = rg(ts.glb)
    d1, _ = rg(whole)
    root0, root1 = (d["nodes"][d["scenes"][0]["nodes"][0]] for d in (d0, d1))
    assert root1["extras"] == root0["extras"] and root1["name"] == root0["name"]
    assert len(d1["extensions"]["EXT_structural_metadata"]["propertyTables"]) == len(
        d0["extensions"]["EXT_structural_metadata"]["propertyTables"])
    assert len(d1["meshes"]) <= len(d0["meshes"])  # a model shared by several cells is stored once
    assert [p.glb for p in split_tile_contents(whole, "t__c000_r001")] == [p.glb for p in parts]
    ok, msg, _ = check_glb(whole)
    assert ok, msg
    # through the IO manager: a folder of the contents, read back as the whole glb
    @asset(metadata={"format": CONTENTS_FORMAT})
    def tile_scene():
        return ts.glb

    seen = {}

    @asset
    def reader(tile_scene):
        seen["glb"] = tile_scene
        return {"n": len(tile_scene)}

    io = FarmArtifactIOManager(root=str(tmp_path / "art"))
    (tmp_path / "art" / "tile_scene").mkdir(parents=True)
    (tmp_path / "art" / "tile_scene" / "tile_scene.glb").write_bytes(b"stale single file")
    assert materialize([tile_scene, reader], resources={"io_manager": io}).success
    folder = tmp_path / "art" / "tile_scene" / "tile_scene"
    stored = {p.name: p.read_bytes() for p in folder.iterdir()}
    assert stored == tile_content_files(ts.glb, "tile_scene")
    assert not (tmp_path / "art" / "tile_scene" / "tile_scene.glb").exists()
    assert seen["glb"] == tile_glb_from_contents(lambda n: stored[n])
    assert sorted(p.name for p in folder.parent.iterdir()) == ["tile_scene"]  # no temporary folder left
    # an object-store root (fsspec, not the local branch): file by file, the same files
    remote = tmp_path / "remote"
    io2 = FarmArtifactIOManager(root=f"simplecache::file://{remote}")
    assert materialize([tile_scene, reader], resources={"io_manager": io2}).success
    assert {p.name: p.read_bytes() for p in (remote / "tile_scene" / "tile_scene").iterdir()} == stored
    assert seen["glb"] == tile_glb_from_contents(lambda n: stored[n])
    # a missing content: a clear error naming the file, not a stack trace from deep inside
    (folder / f"{parts[1].name}.glb").unlink()
    with pytest.raises(Exception, match=re.escape(f"{parts[1].name}.glb")):
        materialize([tile_scene.to_source_asset(), reader], resources={"io_manager": io})
