"""Benchmark of region-level consistency across tile seams (issue 16), through the Dagster assets.

Usage
-----
    .venv/bin/python benchmarks/seams.py --size-m 256 --tile-m 128      # 2 x 2 tiles, ~3 min on 2 cores
    .venv/bin/python benchmarks/seams.py --size-m 2048 --tile-m 512     # the issue's 2 x 2 km (slow)

A synthetic region (``farm_pipeline.synth.farm.write_synthetic_region``, with truth) is written,
every tile asset of every tile is materialised, then the region-level assets
(``region_road_graph``, ``region_render``). Prints a table and, as the last line, a JSON object.

Metrics (the issue's keys that are measured so far)
---------------------------------------------------
* ``road_seam_breaks``: region road edges ending within 3 m of a seam with no continuation,
  where a truth road crosses the seam (within 10 m); target 0.
* ``road_seam_breaks_unstitched``: the same for the per-tile graphs put side by side
  (what there was before the stitch; information).
* ``render_seam_step`` / ``render_away_step``: mean absolute colour step of the pixel pairs
  across the seams in the region render, and of the pairs 20 m to either side; target
  seam <= 1.1 x away. ``render_seam_ratio`` is their ratio.
* ``grass_same_pixel_diff``: mean absolute difference of the grass colour of the same pixel
  as coloured by the two tiles that see it (the halo overlap), grass pixels only: 0 when the
  ground colour cannot step at a seam.
* ``fields_split_share``: of the truth fields whose parts lie in two or more tile cores, the
  share that got more than one crop or ground colour (target 0; ``fields_crossing`` counts them).
* ``region_step_seconds_per_km2``: wall time of the region-level assets per km²;
  ``tile_seconds_per_km2``: of all per-tile assets (the issue's target: region <= 10 % of it).

Not measured yet (need the region-level fields of docs/REGION.md §5): ``row_seam_gap_p95_m``,
``row_seam_angle_p95_deg``; nor ``tree_seam_density_ratio``. ``fields_split_share`` is
measured but not fixed yet.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def _grass_same_pixel(art: Path, catalog, keys) -> float | None:
    from farm_pipeline.environment import roads
    from farm_pipeline.io.raster import read_geoparquet, read_geotiff

    tiles = {k: catalog.tile(k)[1] for k in keys}
    diffs = []
    for a in keys:
        for b in keys:
            if a >= b:
                continue
            ta, tb = tiles[a], tiles[b]
            ha, hb = ta.halo_bounds, tb.halo_bounds
            x0, y0 = max(ha[0], hb[0]), max(ha[1], hb[1])
            x1, y1 = min(ha[2], hb[2]), min(ha[3], hb[3])
            if x1 <= x0 or y1 <= y0:
                continue
            got = []
            for k in (a, b):
                g = read_geotiff(art / "grass_layer" / f"{k}.tif")
                lm = read_geotiff(art / "layer_masks" / f"{k}.tif")
                rm = roads.road_mask_from_edges(read_geoparquet(art / "road_edges" / f"{k}.parquet"), g.transform,
                                                g.data.shape[1:])
                inv = ~g.transform
                c0, r0 = inv * (x0, y1)
                c1, r1 = inv * (x1, y0)
                rs, cs = slice(round(r0), round(r1)), slice(round(c0), round(c1))
                got.append((g.data[:, rs, cs].astype(int), (lm.band("class")[rs, cs] == 0) & ~rm[rs, cs]))
            (ga, oka), (gb, okb) = got
            ok = oka & okb
            if ok.any():
                diffs.append(np.abs(ga - gb)[:, ok].ravel())
    return round(float(np.concatenate(diffs).mean()), 4) if diffs else None


def fields_split(art: Path, region_dir: Path, catalog, keys, min_px: int = 200) -> dict:
    """Truth fields whose core parts lie in two or more tiles, and how many of them got more
    than one crop or ground colour (the tiles' ``field_subcategories`` of the predicted field
    that covers most of the truth field's part in each tile)."""
    import rasterio

    from farm_pipeline.io.raster import read_geoparquet, read_geotiff

    with rasterio.open(region_dir / "truth" / "field_id.tif") as src:
        truth = src.read(1)
        tt = src.transform
    per_field: dict[int, list] = {}
    for k in keys:
        tile = catalog.tile(k)[1]
        lm = read_geotiff(art / "layer_masks" / f"{k}.tif")
        pred = lm.band("field_id")
        rs, cs = tile.core_in_halo
        pred = pred[rs, cs]
        inv = ~tt
        c0, r0 = inv * (tile.core_bounds[0], tile.core_bounds[3])
        tr = truth[round(r0):round(r0) + pred.shape[0], round(c0):round(c0) + pred.shape[1]]
        sub = read_geoparquet(art / "field_subcategories" / f"{k}.parquet")
        info = {int(r.field_id): (str(r.crop), tuple(round(float(v), 1) for v in (r.ground_r, r.ground_g, r.ground_b)))
                for r in sub.itertuples()}
        for f in np.unique(tr[tr > 0]):
            m = (tr == f) & (pred > 0)
            if m.sum() < min_px:
                continue
            ids, n = np.unique(pred[m], return_counts=True)
            best = int(ids[np.argmax(n)])
            if best in info:
                per_field.setdefault(int(f), []).append(info[best])
    crossing = {f: v for f, v in per_field.items() if len(v) >= 2}
    split = [f for f, v in crossing.items()
             if len({c for c, _ in v}) > 1 or max(np.ptp([g[i] for _, g in v]) for i in range(3)) > 1.0]
    return {"fields_crossing": len(crossing), "fields_split": len(split),
            "fields_split_share": round(len(split) / len(crossing), 4) if crossing else None}


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size-m", type=float, default=256.0)
    ap.add_argument("--tile-m", type=float, default=128.0)
    ap.add_argument("--halo-m", type=float, default=16.0)
    ap.add_argument("--pixel-size", type=float, default=1.0)
    ap.add_argument("--seed", type=int, default=5)
    ap.add_argument("--workdir", default=None)
    args = ap.parse_args(argv)

    from dagster import DagsterInstance, materialize

    from assets import region as region_assets
    from assets.definitions import ASSETS
    from assets.partitions import TILES, tiles_partitions
    from farm_pipeline.core.seams import interior_seams
    from farm_pipeline.environment import road_region
    from farm_pipeline.io.raster import read_geoparquet
    from farm_pipeline.synth.farm import write_synthetic_region
    from resources import FarmArtifactIOManager, RegionCatalog
    from resources.models import ModelWeights

    work = Path(args.workdir or tempfile.mkdtemp(prefix="seams-bench-"))
    sc = write_synthetic_region(work / "region", name="seams", seed=args.seed, size_m=args.size_m,
                                pixel_size=args.pixel_size, tile_size_m=args.tile_m, halo_m=args.halo_m)
    catalog = RegionCatalog(region_configs=[str(work / "region" / "region.yaml")])
    keys = catalog.tile_keys()
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, keys)
    art = work / "art"
    res = {"regions": catalog, "io_manager": FarmArtifactIOManager(root=str(art)), "models": ModelWeights()}
    tile_assets = [a for a in ASSETS if getattr(a, "partitions_def", None) == tiles_partitions
                   or not getattr(a, "is_materializable", True)]
    t0 = time.perf_counter()
    for k in keys:
        if not materialize(tile_assets, partition_key=k, instance=instance, resources=res).success:
            raise SystemExit(f"tile {k} failed")
    t_tiles = time.perf_counter() - t0
    t0 = time.perf_counter()
    if not materialize([region_assets.region_road_graph, region_assets.region_render], instance=instance,
                       resources=res).success:
        raise SystemExit("region assets failed")
    t_region = time.perf_counter() - t0
    km2 = (args.size_m / 1000.0) ** 2

    tiles = [catalog.tile(k)[1] for k in keys]
    seams = interior_seams([t.core_bounds for t in tiles])
    truth = list(sc.roads.geometry)
    man = json.loads((art / "region_road_graph" / "region_road_graph.json").read_text())["seams"]
    nodes = read_geoparquet(art / "region_road_graph" / man["nodes_file"])
    edges = read_geoparquet(art / "region_road_graph" / man["edges_file"])
    n_raw, e_raw = [], []
    for i, k in enumerate(keys):
        n = read_geoparquet(art / "road_nodes" / f"{k}.parquet")
        e = read_geoparquet(art / "road_edges" / f"{k}.parquet")
        off = i << 32
        n_raw.append(n.assign(node_id=n["node_id"] + off))
        e_raw.append(e.assign(u=e["u"] + off, v=e["v"] + off))
    import geopandas as gpd
    import pandas as pd

    raw_n = gpd.GeoDataFrame(pd.concat(n_raw, ignore_index=True), crs=nodes.crs)
    raw_e = gpd.GeoDataFrame(pd.concat(e_raw, ignore_index=True), crs=nodes.crs)
    rman = json.loads((art / "region_render" / "region_render.json").read_text())["seams"]
    out = {
        "tiles": len(keys),
        "size_m": args.size_m,
        "road_seam_breaks": road_region.seam_breaks(nodes, edges, seams, truth=truth),
        "road_seam_breaks_unstitched": road_region.seam_breaks(raw_n, raw_e, seams, truth=truth),
        "road_seam_joins": man["joined"],
        "road_seam_snaps": man["snapped"],
        "render_seam_step": rman["render_seam_step"],
        "render_away_step": rman["render_away_step"],
        "render_seam_ratio": rman["render_seam_ratio"],
        "grass_same_pixel_diff": _grass_same_pixel(art, catalog, keys),
        **fields_split(art, work / "region", catalog, keys),
        "region_step_seconds_per_km2": round(t_region / km2, 3),
        "tile_seconds_per_km2": round(t_tiles / km2, 3),
    }
    for k, v in out.items():
        print(f"{k:32s} {v}")
    print(json.dumps(out, sort_keys=True))
    return out


if __name__ == "__main__":
    main()
