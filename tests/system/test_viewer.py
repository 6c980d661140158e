"""The bundled three.js viewer, loaded in headless chromium: a tile glb and a region tileset are drawn."""

from __future__ import annotations

import json
import shutil
import subprocess
import tempfile
from pathlib import Path

import geopandas as gpd
import numpy as np
import pytest
import shapely
from affine import Affine

from farm_pipeline.core.geo import GeoRaster
from farm_pipeline.scene.build import build_tile_scene, region_tileset
from farm_pipeline.scene.terrain import terrain_mesh

REPO = Path(__file__).resolve().parents[2]
VIEWER = REPO / "viewer"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
SKY = np.array([174, 205, 232])
CRS = "EPSG:32615"
X0, Y0 = 500000.0, 4600000.0

_BROWSER = [
    pytest.mark.skipif(CHROMIUM is None, reason="chromium not installed (apt-get install chromium)"),
    pytest.mark.skipif(not (VIEWER / "dist" / "viewer.js").exists() and not (VIEWER / "node_modules" / ".bin" / "esbuild").exists(),
                       reason="viewer bundle missing and cannot be built (run `npm ci` in viewer/)"),
]


def browser(fn):
    """Tests that draw in headless chromium (the server tests at the end need neither)."""
    for m in _BROWSER:
        fn = m(fn)
    return fn


def _tile(c, r, n_plants=1500, seed=0, **scene_kw):
    # rows run south (the key convention of the region grid)
    b = (X0 + 64 * c, Y0 - 64 * (r + 1), X0 + 64 * (c + 1), Y0 - 64 * r)
    z = np.fromfunction(lambda rr, cc: 200 + 3 * np.sin((cc + 64 * c) / 20.0) + 2 * np.cos((rr + 64 * r) / 15.0), (80, 80))
    dem = GeoRaster(z[None].astype(np.float32), Affine(1, 0, b[0] - 8, 0, -1, b[3] + 8), CRS)
    mesh = terrain_mesh(dem, b, grid_step_m=1.0)
    g = np.random.default_rng(seed)
    xs, ys = np.meshgrid(np.arange(b[0] + 5, b[0] + 35, 0.4), np.arange(b[1] + 5, b[1] + 35, 0.8))
    crops = gpd.GeoDataFrame({"crop": "corn", "vitality": 0.8, "yaw": g.uniform(0, 3, xs.size)},
                             geometry=gpd.points_from_xy(xs.ravel(), ys.ravel()), crs=CRS).iloc[:n_plants]
    trees = gpd.GeoDataFrame({"crown_radius": g.uniform(2, 4, 10), "height": g.uniform(6, 15, 10)},
                             geometry=gpd.points_from_xy(g.uniform(b[0] + 40, b[2] - 3, 10), g.uniform(b[1] + 3, b[3] - 3, 10)), crs=CRS)
    roads = gpd.GeoDataFrame({"width_m": [5.0]}, geometry=[shapely.LineString([(b[0], b[1] + 50), (b[2], b[1] + 52)])], crs=CRS)
    ground = GeoRaster(np.stack([np.full((64, 64), v, np.uint8) for v in (95, 130, 60)]), Affine(1, 0, b[0], 0, -1, b[3]), CRS)
    return b, build_tile_scene(mesh, ground=ground, crop_instances=crops, tree_points=trees, road_edges=roads,
                               tile_key=f"v__c{c:03d}_r{r:03d}", **scene_kw), mesh


def build_region(d: Path, n: int = 4, fail: tuple[str, ...] = ()) -> dict:
    """A small region tileset laid out as the region_tileset asset writes it (``d/region_tileset/``
    root + external block tilesets, HLOD node contents; ``tile_lod`` and ``tile_scene/<key>/`` (the
    tile stored as its contents) next to it): ``n`` x ``n`` tiles of 64 m, each streamed as base +
    spatial cells of 32 m (low plants, and tall models apart).  A key in ``fail`` is a tile whose scene failed: no scene, LOD or contents
    written, so the tileset lists it without LOD and its content is missing.  Returns the tileset files."""
    import posixpath

    from farm_pipeline.io.tiles3d import (ROOT_FILE, lod_grid, lod_info, merge_lods, region_tileset_files,
                                          tile_content_files, tile_lod)

    recs, info, lods = [], {}, {}
    for c in range(n):
        for r in range(n):
            key = f"v__c{c:03d}_r{r:03d}"
            b, ts, mesh = _tile(c, r, seed=c + 2 * r, cell_m=32.0)
            recs.append((key, b))
            if key in fail:
                continue
            rgb = np.full((64, 64, 3), (95, 130, 60), np.uint8)
            lod = tile_lod(mesh, ts.glb, rgb, grid_cells=8, tile_key=key)
            (d / "tile_lod").mkdir(parents=True, exist_ok=True)
            (d / "tile_lod" / f"{key}.glb").write_bytes(lod.glb)
            (d / "tile_scene" / key).mkdir(parents=True, exist_ok=True)
            for name, data in tile_content_files(ts.glb, key).items():
                (d / "tile_scene" / key / name).write_bytes(data)
            info[key] = lod_info(lod.glb)
            lods[key] = lod_grid(lod.glb)
    out = d / "region_tileset"

    def node_lod(node_id, cr, span, members):
        data, ge = merge_lods([(m, *lods[k], cc) for k, m, cc in members], cr, span, name=node_id)
        (out / "nodes").mkdir(parents=True, exist_ok=True)
        (out / "nodes" / f"{node_id}.glb").write_bytes(data)
        return f"nodes/{node_id}.glb", ge

    files = region_tileset_files(recs, CRS, content_uri="../tile_scene/{key}/base.glb", lod_uri="../tile_lod/{key}.glb",
                                 tile_info=info, contents_uri="../tile_scene/{key}/{name}.glb",
                                 node_lod=node_lod, height_range=(150, 300), block_tiles=2)
    for name, obj in files.items():
        (out / posixpath.dirname(name)).mkdir(parents=True, exist_ok=True)
        (out / name).write_text(json.dumps(obj))
    assert ROOT_FILE in files
    return files


def _shot(base_url: str, query: str, out: Path) -> np.ndarray:
    import cv2

    with tempfile.TemporaryDirectory() as prof:
        cmd = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
               "--enable-unsafe-swiftshader", "--disable-background-networking", "--disable-component-update",
               "--disable-sync", "--no-first-run", f"--user-data-dir={prof}", "--window-size=800,600",
               "--virtual-time-budget=20000", f"--screenshot={out}", base_url + query]
        subprocess.run(cmd, capture_output=True, timeout=180)
    assert out.exists(), "chromium wrote no screenshot"
    img = cv2.imread(str(out))[:, :, ::-1]
    return img


def _drawn_share(img: np.ndarray) -> float:
    body = img[60:].astype(int)  # skip the info line at the top
    return float((np.abs(body - SKY).sum(axis=2) > 40).mean())


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    from farm_pipeline.tools.serve_viewer import serve_in_thread

    d = tmp_path_factory.mktemp("viewer_data")
    recs = []
    for c in range(2):
        for r in range(2):
            b, ts, _ = _tile(c, r, seed=c + 2 * r)
            (d / f"v__c{c:03d}_r{r:03d}.glb").write_bytes(ts.glb)
            recs.append((f"v__c{c:03d}_r{r:03d}", b))
    (d / "tileset.json").write_text(json.dumps(region_tileset(recs, CRS, height_range=(150, 300))))
    srv, base = serve_in_thread(d)
    yield base, d
    srv.shutdown()
    srv.server_close()


# --- region tileset streamed by 3DTilesRendererJS and CesiumJS (CDP-driven headless chromium) ----

def _cdp_missing() -> str | None:
    import importlib.util

    from farm_pipeline.tools.serve_viewer import cesium_dir

    if CHROMIUM is None:
        return "chromium not installed (apt-get install chromium)"
    if importlib.util.find_spec("websocket") is None:
        return "websocket-client missing (drives chromium over the DevTools protocol)"
    if not (VIEWER / "dist" / "viewer.js").exists():
        return "viewer/dist/viewer.js missing (npm ci && npm run build in viewer/)"
    if cesium_dir() is None:
        return "CesiumJS build missing (npm ci in viewer/)"
    return None


streaming = pytest.mark.skipif(_cdp_missing() is not None, reason=str(_cdp_missing()))
GAP = "v__c001_r002"  # the tile whose scene failed in the "gap" region


@pytest.fixture(scope="module")
def regions(tmp_path_factory):
    """Two 256 m regions of 16 tiles (root + 4 external blocks, HLOD, base + cells): ``ok`` and
    ``gap`` (one tile's scene failed), served on 127.0.0.1."""
    from farm_pipeline.tools.serve_viewer import serve_in_thread

    d = tmp_path_factory.mktemp("regions")
    files = build_region(d / "ok")
    build_region(d / "gap", fail=(GAP,))
    srv, base = serve_in_thread(d)
    yield base, d, files
    srv.shutdown()
    srv.server_close()


def _open(base: str, page: str, query: str, status: str, shot: Path, timeout: float = 300.0):
    """Load a viewer page in headless chromium until it reports its first frame (or an error);
    returns (status object, browser problems, requested URLs, screenshot)."""
    import cv2

    from farm_pipeline.tools.headless import Chromium

    with Chromium(window=(800, 560), allowed_prefixes=(base, "data:", "blob:", "about:")) as b:
        b.goto(base + page + query)
        b.wait_for(f"(window.{status} && (window.{status}.firstFrameMs !== null || window.{status}.error !== null))"
                   " || document.title.startsWith('error')", timeout=timeout)
        st = b.js(f"window.{status}")
        st["title"] = b.js("document.title")
        st["info"] = b.js("document.getElementById('info').textContent")
        if page.startswith("cesium"):
            st["crop"] = b.js("window.__pickScan(10, 'vitality')")
            st["tree"] = b.js("window.__pickScan(12, 'species')")
        b.screenshot(shot)
        return st, list(b.problems), list(b.requests), cv2.imread(str(shot))[:, :, ::-1]


@browser
def test_viewer_draws_a_tile_glb(served, tmp_path):
    base, d = served
    img = _shot(base, "?glb=data/v__c000_r000.glb", tmp_path / "tile.png")
    shutil.copy(tmp_path / "tile.png", d / "tile_screenshot.png")
    assert _drawn_share(img) > 0.2
    body = img[60:].astype(int)
    green = (body[..., 1] > body[..., 0] + 10) & (body[..., 1] > body[..., 2] + 10)
    assert green.mean() > 0.05  # terrain grass, crops and trees


@streaming
@pytest.mark.slow
def test_viewer_draws_the_region_tileset(served, tmp_path):
    # a tileset of whole-tile glbs (no LOD): streamed, so driven over CDP (it never stops animating)
    base, _ = served
    st, problems, _, img = _open(base, "", "?tileset=data/tileset.json&view=top", "__viewerStatus", tmp_path / "t.png")
    assert problems == [] and st["tilesLoaded"] == 4, (problems, st)
    assert _drawn_share(img) > 0.1 and st["drawnShare"] > 0.1  # the 128 m square seen from 1.6 radii


@browser
def test_viewer_check_fails_when_nothing_is_drawn(served, tmp_path):
    base, _ = served
    img = _shot(base, "?glb=data/does_not_exist.glb", tmp_path / "none.png")
    assert _drawn_share(img) < 0.02


@streaming
def test_3dtiles_renderer_streams_the_region_by_screen_space_error(regions, tmp_path):
    base, d, files = regions
    url = "?tileset=data/ok/region_tileset/tileset.json"
    st, problems, reqs, img = _open(base, "", url + "&view=oblique", "__viewerStatus", tmp_path / "near.png")
    shutil.copy(tmp_path / "near.png", d / "stream_screenshot.png")
    assert problems == [] and st["error"] is None, (problems, st)
    assert st["title"].startswith("ready:") and st["tilesFailed"] == 0
    # the root and its 4 external block tilesets, then down to the tiles' cells (all in view)
    assert st["tilesetsLoaded"] == 1 + sum(1 for k in files if k.startswith("blocks/"))
    cells = [p.name for p in (d / "ok" / "tile_scene").rglob("x*.glb")]
    n_tall = sum(n.endswith(".tall.glb") for n in cells)
    n_low = len(cells) - n_tall

    def requested(reqs):
        got = [u for u in reqs if "/tile_scene/" in u and "/x" in u]
        tall = sum(u.endswith(".tall.glb") for u in got)
        return tall, len(got) - tall

    tall, low = requested(reqs)
    # each cell content refines at its own error (its tallest instance): from ~290 m the trees'
    # cells (6-15 m) load, most of the corn's (2.5 m) do not - every tile's base does
    assert 0 < n_tall and 0 < n_low and tall / n_tall > 0.5 and low / n_low < tall / n_tall
    assert sum("/tile_scene/" in u and u.endswith("/base.glb") for u in reqs) == 16
    assert st["tilesLoaded"] >= tall + low + 16 and st["visible"] > 16
    assert st["drawnShare"] > 0.15 and _drawn_share(img) > 0.15  # the page's own check and the screenshot
    # at eye level the corn next to the camera loads (and is drawn)
    st, problems, reqs, img = _open(base, "", url + "&view=eye", "__viewerStatus", tmp_path / "eye.png")
    assert problems == [] and st["error"] is None and st["title"].startswith("ready:"), (problems, st)
    tall_e, low_e = requested(reqs)
    assert low_e >= 1 and st["drawnShare"] > 0.15 and _drawn_share(img) > 0.15
    # 3 km away the region is a few pixels: the coarse levels suffice, no leaf content is fetched
    st, problems, reqs, img = _open(base, "", url + "&view=overview", "__viewerStatus", tmp_path / "far.png")
    assert problems == [] and st["error"] is None and st["tilesLoaded"] >= 1, (problems, st)
    assert not any("/tile_scene/" in u for u in reqs)
    assert any("/nodes/" in u for u in reqs)
    assert _drawn_share(img) > 0.0005


@streaming
def test_cesium_loads_the_region_tileset_and_picks_plant_metadata(regions, tmp_path):
    base, d, _ = regions
    # 80 m from the centre (default 1.6 x the radius, ~290 m): the corn cells in front load too (their own
    # error, 2.5 m), so that a crop plant and a tree can be picked
    st, problems, reqs, img = _open(base, "cesium.html", "?tileset=data/ok/region_tileset/tileset.json&distance=80",
                                    "__cesiumStatus", tmp_path / "cesium.png")
    shutil.copy(tmp_path / "cesium.png", d / "cesium_screenshot.png")
    assert problems == [] and st["error"] is None, (problems, st)  # nothing outside 127.0.0.1 either
    assert st["title"].startswith("ready:") and st["tilesFailed"] == 0 and st["allLoaded"]
    assert sum("/tile_scene/" in u for u in reqs) > 16 and any("/blocks/" in u for u in reqs)
    assert any(u.startswith(base + "dist/cesium/Cesium.js") for u in reqs)  # CesiumJS served from here
    assert st["tilesLoaded"] > 16 and st["drawnShare"] > 0.15
    # EXT_instance_features + EXT_structural_metadata through Cesium's picking: a crop plant, a tree
    crop = st["crop"]["properties"]
    assert set(crop) == {"field_id", "crop", "growth_stage", "vitality"}, crop
    assert crop["crop"] == "corn" and crop["field_id"] == -1 and abs(crop["vitality"] - 0.8) < 0.01
    tree = st["tree"]["properties"]
    assert {"species", "height_m"} <= set(tree) and 6 <= tree["height_m"] <= 15, tree
    assert st["info"].startswith("data/ok/region_tileset/tileset.json:")


@streaming
def test_a_tile_whose_scene_failed_leaves_a_reported_gap(regions, tmp_path):
    base, d, _ = regions
    st, problems, reqs, img = _open(base, "", "?tileset=data/gap/region_tileset/tileset.json&view=oblique",
                                    "__viewerStatus", tmp_path / "gap.png")
    # the viewer goes on: every other tile and the levels above the gap load and draw
    assert st["error"] is None and st["title"].startswith("ready:"), st
    assert st["tilesFailed"] == 1 and GAP in st["failed"][0] and GAP in st["info"] and "failed" in st["info"]
    # ... and the only problems reported are the missing tile's (404, 3d-tiles-renderer's own log of it)
    assert all(GAP in p or "Failed to load resource" in p or "error code 404" in p for p in problems), problems
    assert any(GAP in p for p in problems)
    keys = {p.stem for p in (d / "gap" / "tile_lod").glob("*.glb")}
    assert len(keys) == 15 and GAP not in keys
    for k in keys:  # every other tile is drawn (its coarse level at least; the near ones down to the cells)
        assert any(f"/tile_lod/{k}.glb" in u or f"/tile_scene/{k}/" in u for u in reqs), k
    assert sum("/tile_scene/" in u and "/x" in u for u in reqs) > 8
    assert any("/nodes/L1_c0000_r0002.glb" in u for u in reqs)  # the gap's parent level
    assert st["drawnShare"] > 0.15


# --- the server itself (no browser, no bundle needed) ---------------------------------------

@pytest.fixture
def plain_server(tmp_path, monkeypatch):
    from farm_pipeline.tools import serve_viewer

    monkeypatch.setattr(serve_viewer, "ensure_bundle", lambda *a, **k: None)
    d = tmp_path / "data"
    (d / "sub").mkdir(parents=True)
    (d / "tile.glb").write_bytes(b"glTF0000")
    (d / "sub" / "a.txt").write_text("a")
    srv, base = serve_viewer.serve_in_thread(d, idle_timeout=1.0)
    yield srv, srv.server_address[1]
    srv.shutdown()
    srv.server_close()


def _raw(port: int, target: str, host: str | None = "127.0.0.1:{port}", version: str = "HTTP/1.1") -> int:
    """Status code of a raw GET (so odd paths and Host headers reach the server unchanged)."""
    import socket

    req = f"GET {target} {version}\r\n"
    if host is not None:
        req += f"Host: {host.format(port=port)}\r\n"
    req += "Connection: close\r\n\r\n"
    with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
        s.sendall(req.encode("latin-1"))
        data = b""
        while b"\r\n" not in data:
            chunk = s.recv(4096)
            if not chunk:
                break
            data += chunk
    assert data, f"no response to {target!r}"
    return int(data.split(b" ", 2)[1])


def test_server_serves_files_but_never_lists_folders(plain_server):
    _, port = plain_server
    assert _raw(port, "/data/tile.glb") == 200
    assert _raw(port, "/data/sub/a.txt") == 200
    for folder in ["/data/", "/data/sub/", "/data/sub/../"]:
        assert _raw(port, folder) == 404, folder
    assert _raw(port, "/data") in (301, 404)  # a redirect to /data/, which is 404


def test_server_serves_a_stored_tile_as_its_whole_glb(plain_server, tmp_path):
    """tile_scene is stored as its contents (tile_scene/<key>/); ``?glb=data/tile_scene/<key>.glb``
    still gets one glb: the whole tile, made from them."""
    import urllib.request

    from farm_pipeline.io.tiles3d import tile_content_files, tile_glb_from_contents
    from farm_pipeline.tools.tile_glb import main as tile_glb_main

    _, port = plain_server
    _, ts, _ = _tile(0, 0, n_plants=300, cell_m=32.0)
    folder = tmp_path / "data" / "ts" / "v__c000_r000"
    folder.mkdir(parents=True)
    files = tile_content_files(ts.glb, "v__c000_r000")
    for name, data in files.items():
        (folder / name).write_bytes(data)
    want = tile_glb_from_contents(files.__getitem__)
    with urllib.request.urlopen(f"http://127.0.0.1:{port}/data/ts/v__c000_r000.glb", timeout=30) as r:
        assert r.headers["Content-Type"] == "model/gltf-binary" and r.read() == want
    assert _raw(port, "/data/ts/v__c000_r000/base.glb") == 200  # the contents themselves, as the tileset asks
    assert _raw(port, "/data/ts/v__c001_r000.glb") == 404
    # the documented command writes the same file
    assert tile_glb_main([str(folder), str(tmp_path / "whole.glb")]) == 0
    assert (tmp_path / "whole.glb").read_bytes() == want
    assert tile_glb_main([str(tmp_path / "data")]) == 2  # not a stored tile: a one-line error


def test_server_serves_cesium_from_its_package_when_not_copied(plain_server, tmp_path, monkeypatch):
    from farm_pipeline.tools import serve_viewer

    if not (VIEWER / serve_viewer.CESIUM_BUILD / "Cesium.js").exists():
        pytest.skip("node_modules/cesium missing (npm ci in viewer/)")
    _, port = plain_server
    assert _raw(port, "/dist/cesium/Cesium.js") == 200
    assert _raw(port, "/dist/cesium/Workers/") == 404  # no listing there either
    assert _raw(port, "/dist/cesium/does_not_exist.js") == 404
    # without a copy in dist/cesium the package's build is what is served
    monkeypatch.setattr(serve_viewer, "VIEWER_DIR", tmp_path)
    (tmp_path / serve_viewer.CESIUM_BUILD).mkdir(parents=True)
    (tmp_path / serve_viewer.CESIUM_BUILD / "Cesium.js").write_text("// stub")
    assert _raw(port, "/dist/cesium/Cesium.js") == 200
    assert serve_viewer.cesium_dir(tmp_path) == tmp_path / serve_viewer.CESIUM_BUILD
    assert serve_viewer.cesium_dir(tmp_path / "nothing") is None


def test_server_refuses_nul_bytes_with_400(plain_server):
    _, port = plain_server
    assert _raw(port, "/data/%00") == 400
    assert _raw(port, "/data/tile.glb%00.txt") == 400
    assert _raw(port, "/data/tile.glb") == 200  # the server lives on


def test_server_checks_the_host_header(plain_server):
    _, port = plain_server
    for ok in ["127.0.0.1:{port}", "localhost:{port}", "[::1]:{port}", "LOCALHOST:{port}"]:
        assert _raw(port, "/data/tile.glb", host=ok) == 200, ok
    for bad in ["evil.example:{port}", "evil.example", "127.0.0.1", "127.0.0.1:1", "localhost.evil.example:{port}", ""]:
        assert _raw(port, "/data/tile.glb", host=bad) == 400, bad
    assert _raw(port, "/data/tile.glb", host=None, version="HTTP/1.0") == 400


def test_server_closes_idle_connections(plain_server):
    import socket
    import threading
    import time

    _, port = plain_server
    base = threading.active_count()
    socks = [socket.create_connection(("127.0.0.1", port), timeout=10) for _ in range(5)]
    time.sleep(0.3)
    assert threading.active_count() >= base + 5
    t0 = time.monotonic()
    for s in socks:
        assert s.recv(1024) == b""  # closed by the server (idle timeout 1 s here, 30 s by default)
        s.close()
    assert time.monotonic() - t0 < 8
    for _ in range(50):
        if threading.active_count() <= base:
            break
        time.sleep(0.1)
    assert threading.active_count() <= base


def test_cli_one_line_errors(tmp_path, monkeypatch, capsys):
    import os
    import socket
    import subprocess
    import sys

    from farm_pipeline.tools import serve_viewer

    r = subprocess.run([sys.executable, "-m", "farm_pipeline.tools.serve_viewer", "--data", str(tmp_path / "nope")],
                       cwd=REPO, capture_output=True, text=True, timeout=120,
                       env={**os.environ, "PYTHONPATH": str(REPO)})
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert r.stderr.strip().count("\n") == 0 and "nope" in r.stderr and "does not exist" in r.stderr

    monkeypatch.setattr(serve_viewer, "ensure_bundle", lambda *a, **k: None)
    (tmp_path / "d").mkdir()
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen(1)
        port = busy.getsockname()[1]
        assert serve_viewer.main(["--data", str(tmp_path / "d"), "--port", str(port)]) == 2
    err = capsys.readouterr().err
    assert err.strip().count("\n") == 0 and f"127.0.0.1:{port}" in err and "in use" in err
