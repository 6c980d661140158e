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
  The tiles' field table is ``tile_fields`` (the region decisions) where it exists, else
  ``field_subcategories`` (before region fields).
* ``row_seam_gap_p95_m`` / ``row_seam_angle_p95_deg``: for every dense strand ending on an
  interior seam (within 0.25 m), the distance to the nearest strand end on the other side of
  the seam in the same truth field, and the angle between the two strands (directions over
  their last 3 m); 95th percentiles (targets 0.05 m and 1 deg). ``row_seam_ends`` counts the
  ends, ``row_seam_unmatched`` those with no strand end of the same truth field across within
  20 m: each counts as a gap of 20 m in ``row_seam_gap_p95_m`` (``row_seam_gap_p95_matched_m``:
  over the matched ends only).
* ``tree_seam_density_ratio``: trees per m² of tree-class land within 10 m of a seam (a 20 m
  band) over the same away from it (target 0.9-1.1), with its Poisson standard error ``_se``;
  ``tree_seam_ratio_vs_truth``: that ratio over the truth trees' own ratio (1 when the seams add
  or lose nothing), ``tree_seam_duplicates`` (crown-box overlaps between trees of two tiles,
  target 0) and the truth trees' miss rates in the band and away (:func:`tree_seam_density`).
  More seams (``--tile-m 128`` on ``--size-m 512``: 24 seam segments) make them tighter.
* ``region_step_seconds_per_km2``: wall time of the region-level assets per km²;
  ``tile_seconds_per_km2``: of all per-tile assets (the issue's target: region <= 10 % of it).

``--measure-only WORKDIR`` measures the artifacts of an earlier run (e.g. of another branch)
without running anything (timings are then ``null``). All numbers are synthetic.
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
                rp = art / "tile_roads" / f"{k}.parquet"
                rm = roads.road_mask_from_edges(read_geoparquet(rp if rp.exists() else art / "road_edges" / f"{k}.parquet"),
                                                g.transform, g.data.shape[1:])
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
        sub = _field_table(art, k)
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


def fields_split_region(art: Path, keys) -> dict:
    """Without truth: of the region fields crossing a seam (``region_fields``' ``crossing``), the
    share whose parts got more than one crop or ground colour in the tiles' ``tile_fields``."""
    import pandas as pd

    parts = []
    for k in keys:
        t = _field_table(art, k)
        if "region_field_id" in t.columns and len(t):
            parts.append(pd.DataFrame(t.drop(columns="geometry", errors="ignore")))
    if not parts:
        return {"fields_crossing": 0, "fields_split": 0, "fields_split_share": None}
    t = pd.concat(parts)
    t = t[t["crossing"].astype(bool)]
    split = 0
    groups = t.groupby("region_field_id")
    for _, g in groups:
        if g["crop"].nunique() > 1 or max(np.ptp(g[c].to_numpy(float)) for c in ("ground_r", "ground_g", "ground_b")) > 1.0:
            split += 1
    n = groups.ngroups
    return {"fields_crossing": n, "fields_split": split, "fields_split_share": round(split / n, 4) if n else None}


def _field_table(art: Path, k: str):
    from farm_pipeline.io.raster import read_geoparquet

    p = art / "tile_fields" / f"{k}.parquet"
    return read_geoparquet(p if p.exists() else art / "field_subcategories" / f"{k}.parquet")


def _end_dir(line, at_start: bool, back_m: float = 3.0):
    """Unit direction of a strand at one end, over its last ``back_m`` metres (pointing outwards)."""
    L = line.length
    d = min(back_m, L)
    if at_start:
        p0, p1 = line.interpolate(d), line.interpolate(0.0)
    else:
        p0, p1 = line.interpolate(L - d), line.interpolate(L)
    v = np.array([p1.x - p0.x, p1.y - p0.y])
    n = np.hypot(*v)
    return v / n if n > 0 else v


#: search radius of a row end's partner across the seam; an end without one counts as a gap of this
UNMATCHED_M = 20.0


def _truth_field_at(region_dir: Path):
    """``field_at(tile, x, y)``: the truth field id of the synthetic region at a point."""
    import rasterio

    with rasterio.open(region_dir / "truth" / "field_id.tif") as src:
        truth = src.read(1)
        inv = ~src.transform

    def field_at(_tile, x, y):
        c, r = inv * (x, y)
        r, c = int(np.floor(r)), int(np.floor(c))
        return int(truth[r, c]) if 0 <= r < truth.shape[0] and 0 <= c < truth.shape[1] else 0

    return field_at


def _region_field_at(art: Path, keys):
    """``field_at(tile, x, y)`` without truth (real imagery): the region field id (``tile_fields``)
    of the tile's predicted field at a point, so ends are paired within one region field."""
    from farm_pipeline.io.raster import read_geotiff

    cache = {}

    def field_at(tile, x, y):
        if tile not in cache:
            lm = read_geotiff(art / "layer_masks" / f"{tile}.tif")
            tf = _field_table(art, tile)
            rid = (dict(zip(tf["field_id"].astype(int), tf["region_field_id"].astype("int64")))
                   if "region_field_id" in tf.columns else {})
            cache[tile] = (lm.band("field_id"), ~lm.transform, rid)
        ids, inv, rid = cache[tile]
        c, r = inv * (x, y)
        r, c = int(np.floor(r)), int(np.floor(c))
        f = int(ids[r, c]) if 0 <= r < ids.shape[0] and 0 <= c < ids.shape[1] else 0
        return int(rid.get(f, 0)) if f > 0 else 0

    return field_at


def row_seams(art: Path, field_at, catalog, keys, tol_m: float = 0.25) -> dict:
    """Gap and angle of the dense strands at the seams (module docstring); ``field_at(tile, x, y)``
    labels the field an end belongs to (the truth, or the region field without truth)."""
    from farm_pipeline.core.seams import seam_segments
    from farm_pipeline.io.raster import read_geoparquet

    tiles = {k: catalog.tile(k)[1] for k in keys}
    segs = seam_segments([t.core_bounds for t in tiles.values()])
    ends = []  # (tile, field, x, y, direction)

    for k in keys:
        st = read_geoparquet(art / "strands" / f"{k}.parquet")
        st = st[st["kind"] == "dense"] if len(st) else st
        x0, y0, x1, y1 = tiles[k].core_bounds
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        for g in st.geometry:
            for at_start in (True, False):
                p = np.asarray(g.coords[0 if at_start else -1])
                on = False
                for kind, at, lo, hi in segs:
                    if kind == "v" and abs(p[0] - at) <= tol_m and lo - tol_m <= p[1] <= hi + tol_m:
                        on = True
                    if kind == "h" and abs(p[1] - at) <= tol_m and lo - tol_m <= p[0] <= hi + tol_m:
                        on = True
                if not on:
                    continue
                inside = p + 0.5 * (np.array([cx, cy]) - p) / max(np.hypot(cx - p[0], cy - p[1]), 1e-9)
                f = field_at(k, *inside)
                if f > 0:
                    ends.append((k, f, p, _end_dir(g, at_start)))
    gaps, matched, angles, unmatched = [], [], [], 0
    for i, (k, f, p, d) in enumerate(ends):
        best = None
        for k2, f2, p2, d2 in ends:
            if k2 == k or f2 != f:
                continue
            dist = float(np.hypot(*(p2 - p)))
            if best is None or dist < best[0]:
                best = (dist, d2)
        if best is None or best[0] > UNMATCHED_M:
            unmatched += 1
            gaps.append(UNMATCHED_M)  # no partner within the search radius: a gap of at least that
            continue
        gaps.append(best[0])
        matched.append(best[0])
        # the two ends point at each other across the seam: the angle between d and -d2
        c = float(np.clip(np.dot(d, -best[1]), -1.0, 1.0))
        angles.append(float(np.degrees(np.arccos(c))))
    p95 = (lambda v: round(float(np.percentile(v, 95)), 4) if v else None)
    return {"row_seam_ends": len(ends), "row_seam_unmatched": unmatched, "row_seam_gap_p95_m": p95(gaps),
            "row_seam_gap_p95_matched_m": p95(matched), "row_seam_angle_p95_deg": p95(angles)}


def tree_seam_density(art: Path, catalog, keys, band_m: float = 10.0, truth=None, match_m: float = 3.0) -> dict:
    """Trees at the seams (issue 16 item 5), with sampling errors.

    * ``tree_seam_density_ratio``: trees per m² of tree-class land within ``band_m`` of a seam
      (a 20 m band) over the same away from it; ``_se`` its Poisson standard error
      ``ratio * sqrt(1/n_band + 1/n_away)``.
    * ``tree_seam_density_ratio_truth``: the same ratio of the truth trees (``truth``: x, y)
      over the same land: what the scene itself gives (tree belts may follow seams), and
      ``tree_seam_ratio_vs_truth`` = ratio / truth ratio with its standard error: 1 when the
      seams add or lose nothing.
    * ``tree_seam_duplicates``: pairs of trees of two different tiles whose crown boxes overlap
      (the placement's own box test, ``box_scale`` x crown radius): trees decided twice (target
      0); ``tree_seam_close_pairs`` / ``tree_interior_close_pairs_per_tree``: pairs closer than
      ``match_m`` across tiles vs within one tile, per tree of the band (the same when seams
      change nothing).
    * ``tree_miss_rate_band`` / ``_away``: share of the truth trees with no placed tree within
      ``match_m``, in the band and away from it, with binomial standard errors (equal when
      seams lose nothing).
    """
    import pandas as pd
    from scipy.spatial import cKDTree

    from farm_pipeline.core.seams import seam_segments
    from farm_pipeline.environment.trees import TreeParams, count_box_overlaps
    from farm_pipeline.io.raster import read_geoparquet, read_geotiff

    tiles = {k: catalog.tile(k)[1] for k in keys}
    segs = seam_segments([t.core_bounds for t in tiles.values()])

    def near(x, y):
        x, y = np.asarray(x, float), np.asarray(y, float)
        m = np.zeros(np.broadcast(x, y).shape, bool)
        for kind, at, lo, hi in segs:
            if kind == "v":
                m |= (np.abs(x - at) <= band_m) & (y >= lo - band_m) & (y <= hi + band_m)
            else:
                m |= (np.abs(y - at) <= band_m) & (x >= lo - band_m) & (x <= hi + band_m)
        return m

    n_band = n_away = 0
    a_band = a_away = 0.0
    parts = []
    for i, k in enumerate(keys):
        lm = read_geotiff(art / "layer_masks" / f"{k}.tif")
        rs, cs = tiles[k].core_in_halo
        cls = lm.band("class")[rs, cs]
        tr = lm.transform
        rr, cc = np.nonzero(cls == 2)
        xs, ys = tr * (cc + cs.start + 0.5, rr + rs.start + 0.5)
        px2 = abs(tr.a * tr.e)
        nb = near(xs, ys)
        a_band += nb.sum() * px2
        a_away += (~nb).sum() * px2
        tp = read_geoparquet(art / "tree_points" / f"{k}.parquet")
        if len(tp):
            tb = near(tp["x"].to_numpy(), tp["y"].to_numpy())
            n_band += int(tb.sum())
            n_away += int((~tb).sum())
            parts.append(pd.DataFrame({"x": tp["x"].to_numpy(), "y": tp["y"].to_numpy(),
                                       "r": tp["crown_radius"].to_numpy(), "tile": i}))

    def ratio(nb, na):
        return (nb / a_band) / (na / a_away) if a_band and a_away and na and nb else None

    def se(r, nb, na):
        return r * np.sqrt(1.0 / nb + 1.0 / na) if r is not None else None

    rd = (lambda v: None if v is None else round(float(v), 4))
    r_pred = ratio(n_band, n_away)
    out = {"trees_seam_band": n_band, "trees_away": n_away, "tree_seam_density_ratio": rd(r_pred),
           "tree_seam_density_ratio_se": rd(se(r_pred, n_band, n_away))}
    pts = pd.concat(parts, ignore_index=True) if parts else pd.DataFrame(columns=["x", "y", "r", "tile"])
    if len(pts) > 1:
        P = pts[["x", "y"]].to_numpy(float)
        tile = pts["tile"].to_numpy()
        hb = pts["r"].to_numpy(float) * TreeParams().box_scale
        kd = cKDTree(P)
        pairs = kd.query_pairs(2.0 * float(hb.max()) * np.sqrt(2.0) + 1e-9, output_type="ndarray")
        dup = 0
        if len(pairs):
            a, b = pairs[:, 0], pairs[:, 1]
            lim = hb[a] + hb[b] - 1e-9
            ov = (np.abs(P[a, 0] - P[b, 0]) < lim) & (np.abs(P[a, 1] - P[b, 1]) < lim)
            dup = int((ov & (tile[a] != tile[b])).sum())
        close = kd.query_pairs(match_m, output_type="ndarray")
        inb = near(P[:, 0], P[:, 1])
        cross = int((tile[close[:, 0]] != tile[close[:, 1]]).sum()) if len(close) else 0
        same_band = int(((tile[close[:, 0]] == tile[close[:, 1]]) & inb[close[:, 0]]).sum()) if len(close) else 0
        out.update(tree_seam_duplicates=dup, tree_seam_close_pairs=cross,
                   tree_seam_close_pairs_per_tree=rd(cross / max(n_band, 1)),
                   tree_interior_close_pairs_per_tree=rd(same_band / max(n_band, 1)),
                   tree_within_tile_box_overlaps=int(count_box_overlaps(P[:, 0], P[:, 1], hb)) - dup)
    if truth is not None and len(truth):
        inside = np.zeros(len(truth), bool)
        for t in tiles.values():
            inside |= t.core_contains(truth[:, 0], truth[:, 1])
        T_ = truth[inside]
        tb = near(T_[:, 0], T_[:, 1])
        ntb, nta = int(tb.sum()), int((~tb).sum())
        r_t = ratio(ntb, nta)
        out["tree_seam_density_ratio_truth"] = rd(r_t)
        out["tree_seam_density_ratio_truth_se"] = rd(se(r_t, ntb, nta))
        if r_pred is not None and r_t:
            v = r_pred / r_t
            out["tree_seam_ratio_vs_truth"] = rd(v)
            out["tree_seam_ratio_vs_truth_se"] = rd(v * np.sqrt(1 / n_band + 1 / n_away + 1 / ntb + 1 / nta))
        if len(pts):
            d, _ = cKDTree(pts[["x", "y"]].to_numpy(float)).query(T_)
            miss = d > match_m
            for name, m in (("band", tb), ("away", ~tb)):
                n = int(m.sum())
                p = float(miss[m].mean()) if n else None
                out[f"tree_miss_rate_{name}"] = rd(p)
                out[f"tree_miss_rate_{name}_se"] = rd(np.sqrt(p * (1 - p) / n)) if n else None
    return out


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size-m", type=float, default=256.0)
    ap.add_argument("--tile-m", type=float, default=128.0)
    ap.add_argument("--halo-m", type=float, default=16.0)
    ap.add_argument("--pixel-size", type=float, default=1.0)
    ap.add_argument("--seed", type=int, default=5)
    ap.add_argument("--workdir", default=None)
    ap.add_argument("--region", default=None, metavar="REGION_YAML",
                    help="run this region (e.g. real imagery) instead of a synthetic one; metrics that need "
                         "truth use the predicted region fields / count every road end at a seam")
    ap.add_argument("--measure-only", default=None, metavar="WORKDIR",
                    help="measure the artifacts of an earlier run in WORKDIR (nothing is run)")
    args = ap.parse_args(argv)

    from resources import RegionCatalog

    t_tiles = t_region = None
    if args.measure_only:
        work = Path(args.measure_only)
        catalog = RegionCatalog(region_configs=[str(work / "region" / "region.yaml")])
        keys = catalog.tile_keys()
        size_m = None
    else:
        work, catalog, keys, t_tiles, t_region = _run(args)
        size_m = args.size_m
    out = measure(work, catalog, keys)
    out["size_m"] = size_m
    km2 = (args.size_m / 1000.0) ** 2
    if args.region:
        b = [catalog.tile(k)[1].core_bounds for k in keys]
        km2 = sum((x1 - x0) * (y1 - y0) for x0, y0, x1, y1 in b) / 1e6
        out["size_m"] = None
        out["area_km2"] = round(km2, 4)
        out["region"] = Path(args.region).resolve().parent.name
    out["region_step_seconds_per_km2"] = round(t_region / km2, 3) if t_region is not None else None
    out["tile_seconds_per_km2"] = round(t_tiles / km2, 3) if t_tiles is not None else None
    for k, v in out.items():
        print(f"{k:32s} {v}")
    print(json.dumps(out, sort_keys=True))
    return out


def _run(args):
    """Write the synthetic region and materialise it: phase A of every tile, ``region_fields``,
    ``region_road_graph``, phase C of every tile (the cuts ``tile_fields`` / ``tile_roads`` and what follows), the region
    leaves."""
    from dagster import AssetSelection, DagsterInstance, materialize

    from assets import region as region_assets
    from assets.definitions import ASSETS
    from assets.partitions import TILES, tiles_partitions
    from farm_pipeline.synth.farm import write_synthetic_region
    from resources import FarmArtifactIOManager, RegionCatalog
    from resources.models import ModelWeights

    work = Path(args.workdir or tempfile.mkdtemp(prefix="seams-bench-"))
    if args.region:  # a given region: its folder is linked as work/region (nothing is copied)
        (work).mkdir(parents=True, exist_ok=True)
        if not (work / "region").exists():
            (work / "region").symlink_to(Path(args.region).resolve().parent, target_is_directory=True)
        if Path(args.region).name != "region.yaml":
            raise SystemExit(f"{args.region}: name the region's config region.yaml (its folder is the region)")
    else:
        write_synthetic_region(work / "region", name="seams", seed=args.seed, size_m=args.size_m,
                               pixel_size=args.pixel_size, tile_size_m=args.tile_m, halo_m=args.halo_m)
    catalog = RegionCatalog(region_configs=[str(work / "region" / "region.yaml")])
    keys = catalog.tile_keys()
    instance = DagsterInstance.ephemeral()
    instance.add_dynamic_partitions(TILES, keys)
    art = work / "art"
    res = {"regions": catalog, "io_manager": FarmArtifactIOManager(root=str(art)), "models": ModelWeights()}
    tile_assets = [a for a in ASSETS if getattr(a, "partitions_def", None) == tiles_partitions
                   or not getattr(a, "is_materializable", True)]
    keys_c = {k for a in tile_assets if getattr(a, "partitions_def", None) == tiles_partitions
              and getattr(a, "is_materializable", False) for k in a.keys}
    phase_c = (AssetSelection.assets("tile_fields", "tile_roads").downstream() & AssetSelection.assets(*keys_c))
    phase_a = AssetSelection.assets(*keys_c) - phase_c
    t_tiles = 0.0
    for sel in (phase_a, None, phase_c):
        t0 = time.perf_counter()
        if sel is None:  # the region assets the tiles read back (their cuts: tile_fields, tile_roads)
            if not materialize([region_assets.region_fields, region_assets.region_road_graph], instance=instance,
                               resources=res).success:
                raise SystemExit("region_fields / region_road_graph failed")
            t_region_fields = time.perf_counter() - t0
            continue
        for k in keys:
            if not materialize(tile_assets, selection=sel, partition_key=k, instance=instance, resources=res).success:
                raise SystemExit(f"tile {k} failed")
        t_tiles += time.perf_counter() - t0
    t0 = time.perf_counter()
    if not materialize([region_assets.region_render], instance=instance, resources=res).success:
        raise SystemExit("region assets failed")
    t_region = time.perf_counter() - t0 + t_region_fields
    return work, catalog, keys, t_tiles, t_region


def _truth_trees(region_dir: Path):
    from farm_pipeline.io.raster import read_geoparquet

    t = read_geoparquet(region_dir / "truth" / "trees.parquet")
    return np.stack([t.geometry.x.to_numpy(), t.geometry.y.to_numpy()], axis=1) if len(t) else None


def measure(work: Path, catalog, keys) -> dict:
    """Every metric of the module docstring from the artifacts under ``work/art``."""
    import geopandas as gpd
    import pandas as pd

    from farm_pipeline.core.seams import interior_seams
    from farm_pipeline.environment import road_region
    from farm_pipeline.io.raster import read_geoparquet

    art = work / "art"
    tiles = [catalog.tile(k)[1] for k in keys]
    seams = interior_seams([t.core_bounds for t in tiles])
    has_truth = (work / "region" / "truth" / "roads.parquet").exists()
    region_name = keys[0].split("__")[0]
    # without truth (real imagery) every road end at a seam is a break
    truth = list(read_geoparquet(work / "region" / "truth" / "roads.parquet").geometry) if has_truth else None
    man = json.loads((art / "region_road_graph" / "region_road_graph.json").read_text())[region_name]
    nodes = read_geoparquet(art / "region_road_graph" / man["nodes_file"])
    edges = read_geoparquet(art / "region_road_graph" / man["edges_file"])
    n_raw, e_raw = [], []
    for i, k in enumerate(keys):
        n = read_geoparquet(art / "road_nodes" / f"{k}.parquet")
        e = read_geoparquet(art / "road_edges" / f"{k}.parquet")
        off = i << 32
        n_raw.append(n.assign(node_id=n["node_id"] + off))
        e_raw.append(e.assign(u=e["u"] + off, v=e["v"] + off))
    raw_n = gpd.GeoDataFrame(pd.concat(n_raw, ignore_index=True), crs=nodes.crs)
    raw_e = gpd.GeoDataFrame(pd.concat(e_raw, ignore_index=True), crs=nodes.crs)
    rman = json.loads((art / "region_render" / "region_render.json").read_text())[region_name]
    return {
        "tiles": len(keys),
        "road_seam_breaks": road_region.seam_breaks(nodes, edges, seams, truth=truth),
        "road_seam_breaks_unstitched": road_region.seam_breaks(raw_n, raw_e, seams, truth=truth),
        "road_seam_joins": man["joined"],
        "road_seam_snaps": man["snapped"],
        "render_seam_step": rman["render_seam_step"],
        "render_away_step": rman["render_away_step"],
        "render_seam_ratio": rman["render_seam_ratio"],
        "grass_same_pixel_diff": _grass_same_pixel(art, catalog, keys),
        **(fields_split(art, work / "region", catalog, keys) if has_truth else fields_split_region(art, keys)),
        **row_seams(art, _truth_field_at(work / "region") if has_truth else _region_field_at(art, keys), catalog, keys),
        **tree_seam_density(art, catalog, keys, truth=_truth_trees(work / "region") if has_truth else None),
    }


if __name__ == "__main__":
    main()
