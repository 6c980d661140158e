"""The Dagster UI in a real browser: dagster-webserver on 127.0.0.1 and headless Debian chromium.

A temp DAGSTER_HOME gets two materialised partitions (of four) of a small synthetic region; the
webserver serves the project's workspace.yaml over it.  GraphQL asserts the content (asset
nodes, partition keys and counts, the preview metadata); chromium, driven over the DevTools
protocol, opens the asset graph and one asset's partition page, opens the preview and asserts
that the JPEG thumbnail the page shows is the one stored.  Screenshots and the DOM go to tests/artifacts/.
``test_ui_backfill_of_all_partitions_runs_one_tile_at_a_time`` (slow, ~1-2 min) launches the UI's
"materialise all partitions" backfill through GraphQL and lets a real ``dagster-daemon`` process
it under the project's run-queue limits.
Every process started here is killed by process group with SIGKILL; waits are bounded.
"""

import base64
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

from farm_pipeline.tools import headless

REPO = Path(__file__).resolve().parents[2]
ARTIFACTS = REPO / "tests" / "artifacts"
CHROMIUM = headless.CHROMIUM

pytestmark = [
    pytest.mark.skipif(CHROMIUM is None, reason="chromium is not installed (apt-get install -y chromium)"),
    pytest.mark.timeout(420),
]


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _kill_group(proc: subprocess.Popen) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    try:
        proc.wait(timeout=15)
    except subprocess.TimeoutExpired:
        pass


def _graphql(base: str, query: str, variables=None, timeout=60) -> dict:
    body = json.dumps({"query": query, "variables": variables or {}}).encode()
    req = urllib.request.Request(base + "/graphql", data=body, headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=timeout) as r:
        out = json.load(r)
    assert "errors" not in out, out
    return out["data"]


# ------------------------------------------------------------------ fixtures
@pytest.fixture(scope="module")
def ui_home(tmp_path_factory):
    """A DAGSTER_HOME with 2 of 4 tiles of a 256 m synthetic region materialised (ingest assets)."""
    from dagster import DagsterInstance, materialize

    from assets.ingest import elevation_tile, imagery_tile
    from assets.partitions import TILES
    from farm_pipeline.synth.farm import write_synthetic_region
    from resources import FarmArtifactIOManager, RegionCatalog

    root = tmp_path_factory.mktemp("ui")
    home = root / "home"
    home.mkdir()
    # the project's instance config: its run-queue limits are what the backfill test checks
    shutil.copy(REPO / "dagster_home" / "dagster.yaml", home / "dagster.yaml")
    write_synthetic_region(root / "region", name="ui_synth", seed=5, size_m=256, pixel_size=1.0,
                           tile_size_m=128, halo_m=16)
    region = root / "region" / "region.yaml"
    catalog = RegionCatalog(region_configs=[str(region)])
    keys = catalog.tile_keys()
    done = [keys[0], keys[1]]
    with DagsterInstance.from_config(str(home)) as instance:
        instance.add_dynamic_partitions(TILES, keys)
        for key in done:
            res = materialize([imagery_tile, elevation_tile], partition_key=key, instance=instance,
                              resources={"regions": catalog, "io_manager": FarmArtifactIOManager(root=str(root / "art"))})
            assert res.success
    return {"home": home, "region": region, "art": root / "art", "keys": keys, "done": done}


@pytest.fixture(scope="module")
def webserver(ui_home, tmp_path_factory):
    exe = Path(sys.executable).with_name("dagster-webserver")
    exe = str(exe) if exe.exists() else shutil.which("dagster-webserver")
    if not exe:
        pytest.skip("dagster-webserver is not installed")
    port = _free_port()
    base = f"http://127.0.0.1:{port}"
    env = {**os.environ, "DAGSTER_HOME": str(ui_home["home"]), "FARM_REGIONS": str(ui_home["region"]),
           "FARM_ARTIFACT_ROOT": str(ui_home["art"])}
    log = tmp_path_factory.mktemp("ui_log") / "webserver.log"
    with open(log, "wb") as fh:
        proc = subprocess.Popen([exe, "-h", "127.0.0.1", "-p", str(port), "-w", str(REPO / "workspace.yaml")],
                                cwd=REPO, env=env, stdout=fh, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        deadline = time.monotonic() + 240
        location = None
        while time.monotonic() < deadline:
            if proc.poll() is not None:
                pytest.fail(f"dagster-webserver exited with {proc.returncode}:\n{log.read_text()[-3000:]}")
            try:
                data = _graphql(base, "{ workspaceOrError { ... on Workspace { locationEntries { name "
                                      "loadStatus locationOrLoadError { __typename ... on PythonError { message } } } } } }",
                                timeout=10)
                entries = data["workspaceOrError"]["locationEntries"]
                if entries and entries[0]["loadStatus"] == "LOADED":
                    err = entries[0]["locationOrLoadError"]
                    assert err["__typename"] == "RepositoryLocation", err
                    location = entries[0]["name"]
                    break
            except (urllib.error.URLError, ConnectionError, TimeoutError, OSError):
                pass
            time.sleep(1.0)
        if location is None:
            pytest.fail(f"dagster-webserver did not load the code location in time:\n{log.read_text()[-3000:]}")
        # dismiss the first-visit community dialog
        assert _graphql(base, "mutation { setNuxSeen }")["setNuxSeen"] is True
        yield {"base": base, "location": location, "pid": proc.pid, "env": env}
    finally:
        _kill_group(proc)


class Chromium(headless.Chromium):
    """The project's headless chromium (farm_pipeline.tools.headless) with the UI tests' helpers."""

    def __init__(self):
        pytest.importorskip("websocket", reason="websocket-client (a dagster-k8s dependency) is missing")
        super().__init__(window=(1600, 1000), allowed_prefixes=("",), reply_timeout=60.0)

    def js(self, expr):
        # lenient: an expression that throws while the SPA renders reads as "not yet"
        r = self.call("Runtime.evaluate", expression=expr, returnByValue=True, awaitPromise=True)
        return r["result"].get("value")

    def wait_for(self, expr, what, timeout=90.0):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            v = self.js(expr)
            if v:
                return v
            time.sleep(0.5)
        text = self.js("document.body ? document.body.innerText : ''") or ""
        shot = self.screenshot(ARTIFACTS / "ui_failure.png")
        raise AssertionError(f"timed out waiting for {what} (screenshot {shot}); page text: {text[:1500]!r}")

    def text(self) -> str:
        return self.js("document.body ? document.body.innerText : ''") or ""

    def dump_dom(self, path: Path) -> str:
        html = self.js("document.documentElement.outerHTML")
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(html)
        return html


@pytest.fixture
def browser():
    b = Chromium()
    try:
        yield b
    finally:
        b.close()


# ------------------------------------------------------------------ tests
def test_graphql_shows_assets_partitions_and_preview(webserver, ui_home):
    base = webserver["base"]
    nodes = _graphql(base, "{ assetNodes { assetKey { path } groupName isPartitioned partitionKeys "
                           "partitionStats { numMaterialized numPartitions } } }")["assetNodes"]
    by_name = {"/".join(n["assetKey"]["path"]): n for n in nodes}
    from assets.definitions import TILE_ASSET_KEYS

    assert {k.to_user_string() for k in TILE_ASSET_KEYS} <= set(by_name)
    for name in ("imagery_tile", "elevation_tile"):
        n = by_name[name]
        assert n["groupName"] == "ingest" and n["isPartitioned"]
        assert n["partitionKeys"] == ui_home["keys"]
        assert n["partitionStats"] == {"numMaterialized": 2, "numPartitions": 4}
    q = """query($key: AssetKeyInput!, $parts: [String!]) { assetOrError(assetKey: $key) { ... on Asset {
             assetMaterializations(partitions: $parts) { partition
               metadataEntries { label ... on MarkdownMetadataEntry { mdStr } ... on TextMetadataEntry { text } } } } } }"""
    mats = _graphql(base, q, {"key": {"path": ["imagery_tile"]}, "parts": [ui_home["done"][1]]})["assetOrError"][
        "assetMaterializations"]
    assert [m["partition"] for m in mats] == [ui_home["done"][1]]
    md = {e["label"]: e for e in mats[0]["metadataEntries"]}
    assert md["tile"]["text"] == ui_home["done"][1]
    jpg = _preview_image(md["preview"]["mdStr"])
    assert jpg[:3] == b"\xff\xd8\xff" and len(jpg) < 16_000  # a JPEG thumbnail, a few KB


def _preview_image(md: str) -> bytes:
    start = md.index("data:image/jpeg;base64,") + len("data:image/jpeg;base64,")
    end = md.index(")", start)
    return base64.b64decode(md[start:end])


def test_browser_asset_graph_and_partition_page(webserver, ui_home, browser):
    base, location = webserver["base"], webserver["location"]
    key = ui_home["done"][1]
    t0 = time.perf_counter()

    # 1. the asset graph of the ingest group
    browser.goto(f"{base}/locations/{location}/asset-groups/ingest")
    browser.wait_for("document.body && ['imagery_tile', '4 partitions', '50% filled']"
                     ".every(s => document.body.innerText.includes(s))", "the ingest asset graph")
    time.sleep(1.0)  # let the graph layout settle for the screenshot
    node_png = browser.screenshot(ARTIFACTS / "ui_asset_graph_node.png")  # 2 of 4 partitions: 50% filled
    # the group's graph also draws every downstream asset as a link: zoom out (the graph's own
    # zoom-out control) until both ingest nodes lie inside the viewport
    both = """['imagery_tile', 'elevation_tile'].every(name => [...document.querySelectorAll('div, span, a')]
        .filter(e => e.childElementCount === 0 && e.textContent.trim() === name).some(e => {
            const r = e.getBoundingClientRect();
            if (!(r.width > 0 && r.top >= 0 && r.left >= 0 && r.bottom <= innerHeight && r.right <= innerWidth)) return false;
            const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);  // not clipped or covered
            return !!hit && (hit === e || e.contains(hit) || (hit.contains(e) && hit.getBoundingClientRect().height < 200)); }))"""
    for _ in range(12):
        time.sleep(0.5)
        if browser.js(both):
            break
        assert browser.js("""(() => { const i = document.querySelector('button [aria-label="zoom_out"]');
            if (!i) return false; i.closest('button').click(); return true; })()"""), "no zoom-out control on the graph"
    browser.wait_for(both, "both ingest assets in the graph", timeout=20)
    time.sleep(1.0)  # let the graph layout settle for the screenshot
    graph_png = browser.screenshot(ARTIFACTS / "ui_asset_graph.png")
    graph_dom = browser.dump_dom(ARTIFACTS / "ui_asset_graph.html")
    assert "imagery_tile" in graph_dom and "elevation_tile" in graph_dom

    # 2. one asset's partition page: every tile listed, 2 materialised, the preview shows the stored thumbnail
    browser.goto(f"{base}/assets/imagery_tile?view=partitions&partition={key}")
    browser.wait_for("document.body && document.body.innerText.includes('Show Markdown')", "the partition metadata")
    text = browser.text()
    for k in ui_home["keys"]:
        assert k in text
    assert "Materialized (2)" in text and "Missing (2)" in text
    assert browser.js("""(() => { const els = [...document.querySelectorAll('button, a, span, div')]
        .filter(e => e.textContent.trim() === '[Show Markdown]');
        if (!els.length) return false; els[els.length - 1].click(); return true; })()""")
    src = browser.wait_for("""(() => { const i = [...document.querySelectorAll('img')].filter(i =>
        i.src.startsWith('data:image/jpeg;base64,') && i.complete && i.naturalWidth > 0);
        return i.length ? i[0].src : null; })()""", "the preview image")
    size = browser.js("""(() => { const i = [...document.querySelectorAll('img')].filter(i =>
        i.src.startsWith('data:image/jpeg;base64,'))[0]; return [i.naturalWidth, i.naturalHeight]; })()""")
    time.sleep(0.5)
    part_png = browser.screenshot(ARTIFACTS / "ui_partition_preview.png")
    dom = browser.dump_dom(ARTIFACTS / "ui_partition_preview.html")
    print(f"\nscreenshots: {node_png}  {graph_png}  {part_png}  (browser part {time.perf_counter() - t0:.1f} s)")

    # the image in the page is the preview stored with that partition's materialisation
    shown = base64.b64decode(src.split(",", 1)[1])
    q = """query($key: AssetKeyInput!, $parts: [String!]) { assetOrError(assetKey: $key) { ... on Asset {
             assetMaterializations(partitions: $parts) { metadataEntries { label ... on MarkdownMetadataEntry { mdStr } } } } } }"""
    mats = _graphql(base, q, {"key": {"path": ["imagery_tile"]}, "parts": [key]})["assetOrError"]["assetMaterializations"]
    stored = _preview_image(next(e for e in mats[0]["metadataEntries"] if e["label"] == "preview")["mdStr"])
    assert shown == stored
    import cv2
    import numpy as np

    img = cv2.imdecode(np.frombuffer(shown, np.uint8), cv2.IMREAD_COLOR)
    assert img is not None and list(size) == [img.shape[1], img.shape[0]]
    assert img.shape[:2] == (144, 144)  # tile (1, 0): 128 px core + 16 px halo
    assert img.std() > 5  # a farm, not a blank image
    assert key in dom
    for p in (node_png, graph_png, part_png):
        assert p.stat().st_size > 10_000


@pytest.mark.slow
def test_ui_backfill_of_all_partitions_runs_one_tile_at_a_time(webserver, ui_home):
    """The UI's "materialise all partitions" (the same GraphQL mutation), processed by a real
    dagster-daemon: every tile gets materialised, and the run queue of the project's
    dagster.yaml starts the backfill's runs one at a time (no two runs overlap)."""
    base = webserver["base"]
    data = _graphql(base, """mutation($p: LaunchBackfillParams!) { launchPartitionBackfill(backfillParams: $p) {
        __typename ... on LaunchBackfillSuccess { backfillId } ... on PythonError { message } } }""",
                    {"p": {"assetSelection": [{"path": ["imagery_tile"]}, {"path": ["elevation_tile"]}],
                           "allPartitions": True}})["launchPartitionBackfill"]
    assert data["__typename"] == "LaunchBackfillSuccess", data
    bid = data["backfillId"]
    exe = Path(sys.executable).with_name("dagster-daemon")
    log = ui_home["home"] / "daemon.log"
    with open(log, "wb") as fh:
        daemon = subprocess.Popen([str(exe), "run", "-w", str(REPO / "workspace.yaml")], cwd=REPO,
                                  env=webserver["env"], stdout=fh, stderr=subprocess.STDOUT, start_new_session=True)
    q = """query($id: String!, $f: RunsFilter) {
             partitionBackfillOrError(backfillId: $id) { ... on PartitionBackfill { status } }
             runsOrError(filter: $f) { ... on Runs { results { runId status startTime endTime
               tags { key value } } } } }"""
    variables = {"id": bid, "f": {"tags": [{"key": "dagster/backfill", "value": bid}]}}
    try:
        deadline, status = time.monotonic() + 480, None
        while time.monotonic() < deadline:
            if daemon.poll() is not None:
                pytest.fail(f"dagster-daemon exited with {daemon.returncode}:\n{log.read_text()[-3000:]}")
            d = _graphql(base, q, variables)
            status = d["partitionBackfillOrError"]["status"]
            runs = d["runsOrError"]["results"]
            running = [r for r in runs if r["status"] in ("STARTING", "STARTED")]
            assert len(running) <= 1, f"two backfill runs at once: {running}"
            if status in ("COMPLETED", "COMPLETED_SUCCESS", "COMPLETED_FAILED", "FAILED", "CANCELED"):
                break
            time.sleep(2.0)
    finally:
        _kill_group(daemon)
    assert status in ("COMPLETED", "COMPLETED_SUCCESS"), f"backfill {bid} ended {status}:\n{log.read_text()[-3000:]}"
    runs = _graphql(base, q, variables)["runsOrError"]["results"]
    parts = sorted(next(t["value"] for t in r["tags"] if t["key"] == "dagster/partition") for r in runs)
    assert parts == sorted(ui_home["keys"]) and all(r["status"] == "SUCCESS" for r in runs)
    spans = sorted((r["startTime"], r["endTime"]) for r in runs)
    for (s0, e0), (s1, _e1) in zip(spans, spans[1:]):
        assert s1 >= e0 - 1e-3, f"backfill runs overlapped: {spans}"
    nodes = _graphql(base, "{ assetNodes { assetKey { path } partitionStats { numMaterialized numPartitions } } }")
    stats = {"/".join(n["assetKey"]["path"]): n["partitionStats"] for n in nodes["assetNodes"]}
    assert stats["imagery_tile"] == stats["elevation_tile"] == {"numMaterialized": 4, "numPartitions": 4}
    print(f"\nbackfill {bid}: {len(runs)} runs one after another, {spans[-1][1] - spans[0][0]:.0f} s")
