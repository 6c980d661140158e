"""Streaming size of the region 3D Tiles (issue 17) on a synthetic region through the Dagster assets.

``leaf_mb_per_km2`` counts the leaf contents the tileset references: each tile's
``tile_scene/<key>/*.glb`` (base + spatial cells; ``tile_scene`` is stored as them, so
``tile_scene_mb_per_km2`` is the same files plus the small ``index.json``); ``max_content_mb``
the largest of those and the LOD contents.  ``scene_artifact_mb_per_km2_by_asset``: what each
scene-stage asset stores per km² (the upstream inputs here are synthetic files, not measured).

``first_frame_seconds_overview`` / ``first_frame_seconds_eye`` (targets 15 s / 30 s): the region
in the bundled 3DTilesRendererJS viewer (viewer/index.html) in headless chromium with software GL
(SwiftShader), cold, from 3 km and at eye level (1.7 m); "first frame" as defined in docs/TILES.md
(navigation start until every tile the view needs is loaded and one frame with them is drawn).
``js_heap_mb_peak``: the page's used JS heap (main isolate), peak of the two loads
(``js_heap_with_array_buffers_mb_peak``: plus its array buffer backing stores, the tile data).
``cesium_first_frame_seconds_overview``: the overview in viewer/cesium.html.  ``--no-browser`` skips these.

``encode_seconds_per_km2`` is the build time of ``tile_scene`` + ``tile_lod`` (asset metadata
``seconds``); the region_tileset step is reported apart.  Upstream stages (crops, trees) are the synthetic truth written where their assets would be (as in
tests/unit/scene/test_scene.py), so this measures the scene -> tileset part only.  Last line: JSON.

    PYTHONPATH=$PWD EGL_PLATFORM=surfaceless .venv/bin/python benchmarks/streaming.py [--size-m 1024] [--tile-m 256] [--no-browser]
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def _first_frame(base: str, page: str, query: str, status: str, window, timeout: float = 1800.0, shot=None) -> dict:
    """One cold load of a viewer page in a fresh headless chromium (software GL): the page's first
    frame (ms since navigation start, see docs/TILES.md), its counts and the peak JS heap sampled
    every 0.25 s (Runtime.getHeapUsage of the page's main isolate)."""
    from farm_pipeline.tools.headless import Chromium

    peak = [0.0, 0.0]
    with Chromium(window=window, allowed_prefixes=(base, "data:", "blob:", "about:"), reply_timeout=timeout) as b:
        def sample():
            used, with_buffers = b.heap_mb()
            peak[0], peak[1] = max(peak[0], used), max(peak[1], with_buffers)

        b.goto(base + page + query)
        b.wait_for(f"(window.{status} && (window.{status}.firstFrameMs !== null || window.{status}.error !== null))"
                   " || document.title.startsWith('error')", timeout=timeout, on_poll=sample)
        sample()
        st = b.js(f"window.{status}")
        cpu = b.cpu_seconds()
        if st.get("error") or st.get("firstFrameMs") is None:
            raise RuntimeError(f"{page}{query}: {st.get('error') or b.js('document.title')}")
        if shot is not None:
            b.screenshot(Path(shot))
        return {"cpu_seconds": cpu, "seconds": st["firstFrameMs"] / 1000.0, "frame_seconds": (st.get("frameMs") or 0) / 1000.0,
                "heap_mb": peak[0], "heap_buffers_mb": peak[1],
                "contents": st.get("tilesLoaded"),
                "problems": len(b.problems), "drawn_share": st.get("drawnShare")}


def browser_figures(art: Path, window=(1280, 720), shots=None) -> dict:
    """First frame of the region in the bundled 3DTilesRendererJS viewer from 3 km (overview) and at
    eye level (1.7 m), and of the overview in CesiumJS; JS heap peak over the viewer's two loads;
    the browser's CPU seconds per load (``browser_cpu_seconds_*``, all its processes).  ``shots``: a
    folder for the PNG of each first frame (``overview.png``, ``eye.png``, ``cesium_overview.png``)."""
    shot = (lambda n: None) if shots is None else (lambda n: Path(shots) / f"{n}.png")  # noqa: E731
    from farm_pipeline.tools.headless import CHROMIUM
    from farm_pipeline.tools.serve_viewer import cesium_dir, serve_in_thread

    if CHROMIUM is None:
        return {"browser_note": "chromium not installed"}
    srv, base = serve_in_thread(art)
    try:
        q = "?tileset=data/region_tileset/region_tileset.json"
        ov = _first_frame(base, "", q + "&view=overview&distance=3000", "__viewerStatus", window,
                          shot=shot("overview"))
        eye = _first_frame(base, "", q + "&view=eye", "__viewerStatus", window, shot=shot("eye"))
        out = {"first_frame_seconds_overview": round(ov["seconds"], 2), "first_frame_seconds_eye": round(eye["seconds"], 2),
               "js_heap_mb_peak": round(max(ov["heap_mb"], eye["heap_mb"]), 1),
               "js_heap_with_array_buffers_mb_peak": round(max(ov["heap_buffers_mb"], eye["heap_buffers_mb"]), 1),
               "first_frame_contents_overview": ov["contents"], "first_frame_contents_eye": eye["contents"],
               "first_frame_draw_seconds_overview": round(ov["frame_seconds"], 2),
               "first_frame_draw_seconds_eye": round(eye["frame_seconds"], 2),
               "browser_cpu_seconds_overview": round(ov["cpu_seconds"], 1),
               "browser_cpu_seconds_eye": round(eye["cpu_seconds"], 1),
               "browser_problems": ov["problems"] + eye["problems"], "browser_window": f"{window[0]}x{window[1]}"}
        if cesium_dir() is not None:
            ce = _first_frame(base, "cesium.html", q + "&view=overview&distance=3000", "__cesiumStatus", window,
                             shot=shot("cesium_overview"))
            out.update(cesium_first_frame_seconds_overview=round(ce["seconds"], 2),
                       cesium_js_heap_mb_peak=round(ce["heap_mb"], 1), browser_problems=out["browser_problems"] + ce["problems"])
        return out
    finally:
        srv.shutdown()
        srv.server_close()


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--size-m", type=float, default=1024.0)
    ap.add_argument("--tile-m", type=float, default=256.0)
    ap.add_argument("--keep", action="store_true", help="keep the temporary artifact folder (printed)")
    ap.add_argument("--no-browser", action="store_true", help="skip the headless chromium first-frame figures")
    ap.add_argument("--window", default="1280x720", help="browser window for the first-frame figures (WxH)")
    ap.add_argument("--shots", metavar="DIR", help="save the PNG of each first frame in DIR")
    ap.add_argument("--browser-only", metavar="ART", help="only the first-frame figures, on an artifact folder kept "
                                                          "by an earlier --keep run (its region_tileset)")
    a = ap.parse_args()
    if a.browser_only:
        try:
            out = browser_figures(Path(a.browser_only), tuple(int(v) for v in a.window.split("x")), a.shots)
        except Exception as e:  # noqa: BLE001 - reported as the JSON line
            out = {"browser_note": f"{type(e).__name__}: {e}"[:500]}
        for k, v in out.items():
            print(f"{k:40s} {v}")
        print(json.dumps(out, sort_keys=True))
        return
    from dagster import DagsterInstance, SourceAsset, materialize

    from assets import scene as sa
    from assets.ingest import elevation_tile, imagery_tile
    from assets.partitions import TILES, tiles_partitions
    from farm_pipeline.io import tiles3d
    from farm_pipeline.io.raster import write_geoparquet
    from farm_pipeline.scene.build import glb_instance_counts, row_instances_for_fields
    from farm_pipeline.synth.farm import write_synthetic_region
    from resources import FarmArtifactIOManager, RegionCatalog

    tmp = Path(tempfile.mkdtemp(prefix="streaming-"))
    sc = write_synthetic_region(tmp / "reg", name="strm", seed=3, size_m=a.size_m, pixel_size=1.0,
                                tile_size_m=a.tile_m, halo_m=16)
    cat = RegionCatalog(region_configs=[str(tmp / "reg" / "region.yaml")])
    keys = cat.tile_keys()
    art = tmp / "art"
    inst = DagsterInstance.ephemeral()
    inst.add_dynamic_partitions(TILES, keys)
    io = FarmArtifactIOManager(root=str(art))
    enc = 0.0
    for key in keys:
        _, tile = cat.tile(key)
        if "tree_points" in sa.AVAILABLE_INPUTS:
            t = sc.trees.rename(columns={"crown_radius_m": "crown_radius", "height_m": "height"})
            (art / "tree_points").mkdir(parents=True, exist_ok=True)
            write_geoparquet(t[tile.core_contains(t.geometry.x, t.geometry.y)], art / "tree_points" / f"{key}.parquet")
        if "crop_instances" in sa.AVAILABLE_INPUTS:
            (art / "crop_instances").mkdir(parents=True, exist_ok=True)
            write_geoparquet(row_instances_for_fields(sc.fields, bounds=tile.core_bounds),
                             art / "crop_instances" / f"{key}.parquet")
        if "tile_roads" in sa.AVAILABLE_INPUTS:  # the tile's cut of the region road graph
            (art / "tile_roads").mkdir(parents=True, exist_ok=True)
            write_geoparquet(sc.roads, art / "tile_roads" / f"{key}.parquet")
        if "grass_layer" in sa.AVAILABLE_INPUTS:
            import numpy as np

            from farm_pipeline.core.geo import GeoRaster
            from farm_pipeline.io.raster import write_geotiff

            n = int(round(a.tile_m + 32))
            (art / "grass_layer").mkdir(parents=True, exist_ok=True)
            write_geotiff(GeoRaster(np.stack([np.full((n, n), v, np.uint8) for v in (90, 130, 60)]),
                                    tile.halo_transform, sc.crs if hasattr(sc, "crs") else None),
                          art / "grass_layer" / f"{key}.tif")
        if "water_bodies" in sa.AVAILABLE_INPUTS:  # the synthetic truth (none unless generated with water)
            import geopandas as gpd
            import numpy as np

            wb = sc.water if getattr(sc, "water", None) is not None else gpd.GeoDataFrame(
                {"surface_m": np.zeros(0)}, geometry=[], crs=sc.roads.crs)
            (art / "water_bodies").mkdir(parents=True, exist_ok=True)
            write_geoparquet(wb, art / "water_bodies" / f"{key}.parquet")
        if "farmsteads" in sa.AVAILABLE_INPUTS:  # the synthetic truth has none in this region: an empty table
            import geopandas as gpd

            from farm_pipeline.environment.farmsteads import FARMSTEAD_COLUMNS

            (art / "farmsteads").mkdir(parents=True, exist_ok=True)
            write_geoparquet(gpd.GeoDataFrame({c: [] for c in FARMSTEAD_COLUMNS[:-1]}, geometry=[], crs=sc.roads.crs),
                             art / "farmsteads" / f"{key}.parquet")
        src = [SourceAsset(k, partitions_def=tiles_partitions) for k in sa.AVAILABLE_INPUTS]
        res = materialize([imagery_tile, elevation_tile, sa.terrain_mesh, sa.tile_scene, sa.topdown_render,
                           sa.tile_lod, *src], partition_key=key, instance=inst,
                          resources={"regions": cat, "io_manager": io}, raise_on_error=False)
        if not res.success:
            print(f"{key}: failed", file=sys.stderr)
            continue
        for node in ("tile_scene", "tile_lod"):
            enc += float(res.asset_materializations_for_node(node)[0].metadata["seconds"].value)
    t0 = time.perf_counter()
    res = materialize([sa.region_tileset], instance=inst, resources={"regions": cat, "io_manager": io})
    tileset_s = time.perf_counter() - t0
    km2 = a.size_m ** 2 / 1e6
    # the leaf level a client streams: each tile's contents (base + spatial cells, tile_contents/)
    # where region_tileset references them, else the whole tile_scene glb
    from farm_pipeline.io.tiles3d import CONTENTS_INDEX

    scenes = sorted(p for p in (art / "tile_scene").iterdir() if (p / CONTENTS_INDEX).is_file())
    leaves = [p for s_ in scenes for p in sorted(s_.glob("*.glb"))]
    lods = sorted((art / "tile_lod").glob("*.glb")) + sorted((art / "region_tileset").rglob("nodes/**/*.glb"))
    leaf_b = sum(p.stat().st_size for p in leaves)
    lod_b = sum(p.stat().st_size for p in lods)
    root = art / "region_tileset" / "region_tileset.json"
    blocks = list((art / "region_tileset").rglob("blocks/**/*.json"))
    inst_n = sum(sum(glb_instance_counts(p.read_bytes()).values()) for p in leaves)
    # root size at 40,000 tiles: the same structure for a 200 x 200 key grid (no scenes)
    x0, y0 = 500000.0, 4600000.0
    grid = [(f"g__c{c:03d}_r{r:03d}", (x0 + c * 512, y0 - (r + 1) * 512, x0 + (c + 1) * 512, y0 - r * 512))
            for r in range(200) for c in range(200)]
    files = tiles3d.region_tileset_files(grid, "EPSG:32615", content_uri="../tile_scene/{key}.glb",
                                         lod_uri="../tile_lod/{key}.glb",
                                         tile_info={k: {"height_range": (250.0, 280.0), "geometric_error": 15.0}
                                                    for k, _ in grid})
    enc_b = lambda o: len(json.dumps(o, sort_keys=True, separators=(",", ":")).encode())  # noqa: E731
    ts = json.loads(root.read_text())

    def depth(n, d=1):
        return max([d] + [depth(c, d + 1) for c in n.get("children", [])])

    out = {
        "region_km2": round(km2, 4), "tiles": len(keys), "tiles_built": len(scenes), "leaf_contents": len(leaves),
        "tile_scene_mb_per_km2": round(sum(f.stat().st_size for p in scenes for f in p.iterdir()) / 1e6 / km2, 3),
        "scene_artifact_mb_per_km2_by_asset": {
            a_: round(sum(f.stat().st_size for f in (art / a_).rglob("*") if f.is_file()) / 1e6 / km2, 3)
            for a_ in ("terrain_mesh", "tile_scene", "topdown_render", "tile_lod", "region_tileset")},
        "leaf_mb_per_km2": round(leaf_b / 1e6 / km2, 3),
        "all_levels_mb_per_km2": round((leaf_b + lod_b) / 1e6 / km2, 3),
        "lod_mb_per_km2": round(lod_b / 1e6 / km2, 3),
        "max_content_mb": round(max(p.stat().st_size for p in leaves + lods) / 1e6, 3),
        "root_tileset_bytes": root.stat().st_size, "block_files": len(blocks),
        "root_tileset_bytes_at_40000_tiles": enc_b(files[tiles3d.ROOT_FILE]),
        "max_block_tileset_bytes_at_40000_tiles": max(enc_b(v) for k, v in files.items() if k != tiles3d.ROOT_FILE),
        "levels": depth(ts["root"]) + (1 if blocks else 0),
        "instances_per_km2": round(inst_n / km2),
        "validator_errors": None,
        "encode_seconds_per_km2": round(enc / km2, 2),
        "region_tileset_seconds": round(tileset_s, 2),
        "vertical_datum": ts["extras"]["farm_scene"]["vertical_datum"],
    }
    try:
        import shutil
        import subprocess

        v = Path(__file__).resolve().parents[1] / "viewer"
        if shutil.which("node") and (v / "node_modules" / "gltf-validator").exists():
            r = subprocess.run(["node", str(v / "validate.mjs"), *map(str, leaves + lods)], capture_output=True,
                               text=True, timeout=600)
            out["validator_errors"] = sum(json.loads(x)["errors"] for x in r.stdout.splitlines() if x.startswith("{"))
    except Exception as e:  # noqa: BLE001 - reported, not fatal
        out["validator_note"] = str(e)
    if not a.no_browser:
        try:
            out.update(browser_figures(art, tuple(int(v) for v in a.window.split("x")), a.shots))
        except Exception as e:  # noqa: BLE001 - reported, not fatal
            out["browser_note"] = f"{type(e).__name__}: {e}"[:500]
    if a.keep:
        out["artifacts"] = str(art)
    else:
        import shutil

        shutil.rmtree(tmp, ignore_errors=True)
    for k, v in out.items():
        print(f"{k:40s} {v}")
    print(json.dumps(out, sort_keys=True))


if __name__ == "__main__":
    main()
