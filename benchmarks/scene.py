"""Scene benchmark (issue 6): terrain, tile glb, render seconds per km², sizes, peak RSS.

Runs the scene stages tile by tile (512 m tiles, 32 m halo, windowed reads through the
foundation's ``raster_io``) on

* ``sample``: the bundled region ``data_samples/synth_farm`` (1 km² at 0.5 m), and
* ``synth``: a freshly generated synthetic region of 1 km² at 0.5 m (another seed),

with the region's ground truth standing in for the upstream stages that are measured by
their own benchmarks (fields: straight-row placement at the crop table's real row and
plant spacing, :func:`farm_pipeline.scene.build.row_instances_for_fields`; trees and roads: the
truth tables; grass: :func:`farm_pipeline.environment.ground.ground_colour` on the truth classes).

Each tile runs in a forked child process, so ``peak_rss_gb`` is the largest per-tile peak.
Stages timed per tile: ``grass`` (ground colour), ``placement`` (the row stand-in),
``terrain`` (RTIN mesh), ``scene`` (instances + roads + texture + glb bytes), ``render``
(orthographic top-down at the imagery pixel size, moderngl/EGL on CPU); ``tileset`` once
per region.  Also checked: every pair of neighbouring terrain meshes shares bit-identical
border vertices.

Usage: ``python benchmarks/scene.py [--quick] [--regions sample,synth] [--out DIR]``.
The last line printed is one JSON object.
"""

from __future__ import annotations

import argparse
import json
import resource
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

import geopandas as gpd  # noqa: E402
import rasterio  # noqa: E402

from farm_pipeline.environment import ground as grass  # noqa: E402
from farm_pipeline.synth import farm as synth  # noqa: E402
from farm_pipeline.core.config import load_region  # noqa: E402
from farm_pipeline.core.geo import GeoRaster  # noqa: E402
from farm_pipeline.io.raster import read_tile_elevation, read_tile_imagery, region_grid  # noqa: E402
from farm_pipeline.scene.render import render_topdown  # noqa: E402
from farm_pipeline.scene.build import build_tile_scene, region_tileset, row_instances_for_fields  # noqa: E402
from farm_pipeline.scene.terrain import border_vertices, terrain_mesh  # noqa: E402

STAGES = ["grass", "placement", "terrain", "scene", "render", "tileset"]


def _crop_spacing():
    from farm_pipeline.core.croptable import builtin_crop_table

    t = builtin_crop_table()
    rows = {k: float(v.row_spacing_m) for k, v in t.items()}
    plants = {k: float(v.plant_spacing_m) for k, v in t.items() if v.plant_spacing_m}
    plants.setdefault("harvested", 0.5)  # stubble clumps
    rows["harvested"] = 0.5
    return rows, plants


def _cpu() -> float:
    """CPU seconds of this process, all threads (llvmpipe renders on worker threads)."""
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def _window_array(path: Path, tile) -> np.ndarray:
    with rasterio.open(path) as src:
        return src.read(1, window=tile.halo_window, boundless=True, fill_value=0)


def _tile_job(region_dir: Path, key: str, out_dir: Path) -> dict:
    """All scene stages of one tile (run in a forked child so its peak RSS is the tile's own)."""
    import cv2

    cfg = load_region(region_dir / "region.yaml")
    info, grid = region_grid(cfg)
    tile = grid.tile_for_key(key)
    truth = region_dir / "truth"
    fields = gpd.read_parquet(truth / "fields.parquet")
    trees = gpd.read_parquet(truth / "trees.parquet")
    roads = gpd.read_parquet(truth / "roads.parquet")
    rows, plants = _crop_spacing()
    b = tile.core_bounds
    img = read_tile_imagery(cfg, tile)
    dem = read_tile_elevation(cfg, tile, info.crs)
    cls = _window_array(truth / "class_map.tif", tile)
    vit = _window_array(truth / "vitality.tif", tile).astype(np.float32)
    t0, c0 = time.perf_counter(), _cpu()
    road_mask = cls == synth.CLASS_ROAD
    cls3 = np.where(road_mask, 0, cls).astype(np.uint8)
    g = grass.ground_colour(img.rgb(), cls3, img.pixel_size, road_mask=road_mask, valid=img.valid)
    ground = GeoRaster(np.moveaxis(g, -1, 0), img.transform, img.crs)
    t1, c1 = time.perf_counter(), _cpu()
    ci = row_instances_for_fields(fields, vitality=GeoRaster(vit[None], img.transform, img.crs), bounds=b,
                                  seed=cfg.seed, tile_key=tile.key, plant_spacing_m=plants, row_spacing_m=rows)
    t2, c2 = time.perf_counter(), _cpu()
    mesh = terrain_mesh(dem, b, grid_step_m=1.0, max_error_m=0.15)
    t3, c3 = time.perf_counter(), _cpu()
    ts = build_tile_scene(mesh, ground=ground, crop_instances=ci, tree_points=trees, road_edges=roads,
                          tile_key=tile.key, seed=cfg.seed)
    t4, c4 = time.perf_counter(), _cpu()
    h = int(round((b[3] - b[1]) / img.pixel_size))
    w = int(round((b[2] - b[0]) / img.pixel_size))
    rgb = render_topdown(ts, b, (h, w), supersample=2)
    t5, c5 = time.perf_counter(), _cpu()
    (out_dir / f"{tile.key}.glb").write_bytes(ts.glb)
    cv2.imwrite(str(out_dir / f"{tile.key}_render.png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    return {"tile": tile.key, "col": tile.col, "row": tile.row, "core_bounds": list(b),
            "instances": ts.instances, "triangles": ts.triangles,
            "terrain_triangles": ts.terrain_triangles, "terrain_max_error_m": round(mesh.max_error, 4),
            "glb_mb": round(len(ts.glb) / 1e6, 2), "terrain": mesh.to_bytes(),
            "peak_rss_gb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024 ** 2, 3),
            "seconds": dict(zip(STAGES, (t1 - t0, t2 - t1, t3 - t2, t4 - t3, t5 - t4))),
            "cpu_seconds": dict(zip(STAGES, (c1 - c0, c2 - c1, c3 - c2, c4 - c3, c5 - c4)))}


def run_region(region_dir: Path, out_dir: Path, quick: bool, log) -> dict:
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    from farm_pipeline.scene.terrain import TerrainMesh

    from farm_pipeline.scene.plants import get_model, model_ids

    for mid in model_ids():  # build the shared models once; the forked tile processes inherit the cache
        get_model(mid)
    cfg = load_region(region_dir / "region.yaml")
    info, grid = region_grid(cfg)
    times = {s: 0.0 for s in STAGES}
    cpu = {s: 0.0 for s in STAGES}
    meshes, per_tile, recs = {}, [], []
    keys = grid.keys()[:2] if quick else grid.keys()
    area_km2 = 0.0
    for key in keys:
        with ProcessPoolExecutor(max_workers=1, mp_context=mp.get_context("fork")) as ex:
            r = ex.submit(_tile_job, region_dir, key, out_dir).result()
        b = r["core_bounds"]
        area_km2 += (b[2] - b[0]) * (b[3] - b[1]) / 1e6
        for k, v in r["seconds"].items():
            times[k] += v
        for k, v in r["cpu_seconds"].items():
            cpu[k] += v
        meshes[(r["col"], r["row"])] = TerrainMesh.from_bytes(r.pop("terrain"))
        recs.append({"key": key, "core_bounds": tuple(b)})
        r["seconds"] = {k: round(v, 2) for k, v in r["seconds"].items()}
        per_tile.append(r)
        log(f"  {key}: {r['instances']:,} instances, {r['triangles']:,} triangles, {r['glb_mb']:.1f} MB glb, "
            f"terrain {r['terrain_triangles']:,} tris (err {r['terrain_max_error_m']:.3f} m), "
            f"peak RSS {r['peak_rss_gb']:.2f} GB, " + ", ".join(f"{k} {v:.2f}s" for k, v in r["seconds"].items()))
    t0 = time.perf_counter()
    tileset = region_tileset(recs, info.crs)
    times["tileset"] = time.perf_counter() - t0
    (out_dir / "tileset.json").write_text(json.dumps(tileset))
    seams, seams_ok = 0, 0
    for (c, r), m in meshes.items():
        for (dc, dr, s1, s2) in ((1, 0, "east", "west"), (0, 1, "south", "north")):
            other = meshes.get((c + dc, r + dr))
            if other is None:
                continue
            seams += 1
            seams_ok += int(np.array_equal(border_vertices(m, s1), border_vertices(other, s2)))
    return {
        "area_km2": area_km2,
        "seconds": times,
        "cpu_seconds": cpu,
        "instances": int(sum(t["instances"] for t in per_tile)),
        "triangles": int(sum(t["triangles"] for t in per_tile)),
        "glb_mb": float(sum(t["glb_mb"] for t in per_tile)),
        "peak_rss_gb_per_tile": float(max(t["peak_rss_gb"] for t in per_tile)),
        "seams_identical": f"{seams_ok}/{seams}",
        "tiles": per_tile,
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="two tiles per region only")
    ap.add_argument("--regions", default="sample,synth")
    ap.add_argument("--out", default=None, help="folder for glb, renders and tileset.json (default: a temp dir)")
    a = ap.parse_args(argv)
    out_root = Path(a.out) if a.out else Path(tempfile.mkdtemp(prefix="scene-bench-"))
    log = lambda s: print(s, flush=True)  # noqa: E731
    results = {}
    for name in a.regions.split(","):
        if name == "sample":
            rdir = REPO / "data_samples" / "synth_farm"
        elif name == "synth":
            rdir = out_root / "synth_region"
            if not (rdir / "region.yaml").exists():
                synth.write_synthetic_region(rdir, "bench_synth", seed=11, size_m=1024.0, pixel_size=0.5)
        else:
            raise SystemExit(f"unknown region {name!r}")
        od = out_root / name
        od.mkdir(parents=True, exist_ok=True)
        log(f"region {name} ({rdir}):")
        results[name] = run_region(rdir, od, a.quick, log)
    peak_gb = max(r["peak_rss_gb_per_tile"] for r in results.values())

    log("")
    log(f"{'region':8s} {'km2':>5s} " + " ".join(f"{s:>10s}" for s in STAGES) + f" {'total':>8s}  (s/km²)")
    for name, r in results.items():
        per = {k: v / r["area_km2"] for k, v in r["seconds"].items()}
        log(f"{name:8s} {r['area_km2']:5.2f} " + " ".join(f"{per[s]:10.2f}" for s in STAGES)
            + f" {sum(per.values()):8.2f}")
    log("CPU seconds per km² (all threads; robust to other load on the machine):")
    for name, r in results.items():
        per = {k: v / r["area_km2"] for k, v in r["cpu_seconds"].items()}
        log(f"{name:8s} {r['area_km2']:5.2f} " + " ".join(f"{per.get(s, 0.0):10.2f}" for s in STAGES)
            + f" {sum(per.values()):8.2f}")
    log("")
    for name, r in results.items():
        log(f"{name}: {r['instances']:,} instances, {r['triangles']:,} triangles drawn, "
            f"{r['glb_mb'] / r['area_km2']:.1f} MB glb per km², seams identical {r['seams_identical']}")
    log(f"peak RSS per tile {peak_gb:.2f} GB (each tile in its own forked process); outputs in {out_root}")
    main_r = results.get("synth") or next(iter(results.values()))
    area = main_r["area_km2"]
    per = {k: round(v / area, 3) for k, v in main_r["seconds"].items()}
    summary = {
        "benchmark": "scene",
        "region": "synth" if "synth" in results else next(iter(results)),
        "stage_seconds_per_km2": per,
        "total_seconds_per_km2": round(sum(per.values()), 3),
        "scene_render_seconds_per_km2": round(per["terrain"] + per["scene"] + per["render"] + per["tileset"], 3),
        "stage_cpu_seconds_per_km2": {k: round(v / area, 3) for k, v in main_r["cpu_seconds"].items()},
        "load_average_1min": round(__import__("os").getloadavg()[0], 2),
        "instances": main_r["instances"],
        "triangles": main_r["triangles"],
        "glb_mb_per_km2": round(main_r["glb_mb"] / area, 2),
        "peak_rss_gb": round(peak_gb, 3),
        "seams_identical": main_r["seams_identical"],
        "by_region": {k: {"stage_seconds_per_km2": {s: round(v / r["area_km2"], 3) for s, v in r["seconds"].items()},
                          "instances": r["instances"], "triangles": r["triangles"],
                          "glb_mb_per_km2": round(r["glb_mb"] / r["area_km2"], 2)} for k, r in results.items()},
    }
    print(json.dumps(summary, sort_keys=True))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
