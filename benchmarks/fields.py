"""Benchmark of the field PLM (paper sec. 5): texture matching, row directions, coverage.

Synthetic scenes (farm_pipeline.synth.farm, ground truth known)::

    .venv/bin/python benchmarks/fields.py [--seeds 1 2 3] [--size-m 512] [--pixel-size 0.5]

Real scene (no truth: timings, counts and a preview with the strands over the image)::

    .venv/bin/python benchmarks/fields.py --image PATH --pixel-size 1.0 [--fields VGG_JSON] [--preview OUT.png]

Prints a table; the last line is one JSON object with the keys
``subcategory_accuracy`` (fields assigned their true crop template, sec. 5.1),
``direction_error_median_deg`` / ``direction_error_p90_deg`` (direction of the dense
strands vs the true row direction on straight-row fields), ``direction_error_median_curved_deg``
(contour-farmed fields), ``direction_error_median_boundary_deg`` (rows parallel to an irregular
boundary), ``coverage`` (share of field area within half a strand spacing of a dense strand),
``crossings_per_km2`` (dense strands of one field crossing each other, per km2 of field),
``seconds_per_km2`` (wall time of the whole field PLM: template matching, orientation, strands,
deformation, dense sampling, vitality, crop instances; per km2 of image), ``cpu_seconds_per_km2``
(the same in CPU time of the process: less sensitive to other jobs on a shared machine),
``load_average_1min`` and ``step_seconds`` (wall, summed over scenes).
Targets (issue 4): accuracy >= 0.9, median direction error <= 5 deg (<= 8 deg curved),
coverage >= 0.95, crossings ~ 0, <= 30 s per km2 at 0.5 m on 2 cores.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from shapely import STRtree  # noqa: E402
from shapely.geometry import LineString  # noqa: E402

from farm_pipeline.fields.orientation import angle_difference  # noqa: E402
from farm_pipeline.fields.layout import field_crop_instances, field_vitality, layout_fields  # noqa: E402
from farm_pipeline.fields.matching import builtin_templates, classify_fields, load_crop_table  # noqa: E402

#: the field_subcategories asset's two-pass matching (scene templates); --no-scene-pass: library only
SCENE_PASS = True
from farm_pipeline.core.seeding import rng  # noqa: E402


def run_plm(rgb, field_ids, px, transform, table, templates, seed=0, key="bench"):
    """The whole field PLM on one image; returns (subcats DataFrame, layout, vitality, plants, step seconds)."""
    steps = {}
    t = time.perf_counter()
    sub_df, _ = classify_fields(rgb, field_ids, px, templates, table, scene_pass=SCENE_PASS)
    steps["template_match"] = time.perf_counter() - t
    sub = {int(r.field_id): r.subcategory for r in sub_df.itertuples() if r.subcategory is not None}
    layout = layout_fields(rgb, field_ids, px, sub, table)
    steps.update(layout.step_seconds)
    t = time.perf_counter()
    vit = field_vitality(rgb, field_ids, sub, table, px, seed=seed)
    steps["vitality"] = time.perf_counter() - t
    t = time.perf_counter()
    plants = field_crop_instances(layout, field_ids, px, sub, table, vit, transform,
                                  lambda f: rng(seed, key, "plants", f))
    steps["crops"] = time.perf_counter() - t
    return sub_df, layout, vit, plants, steps


def direction_errors(layout, row_angle):
    H, W = row_angle.shape
    per_field = {}
    for fid, kind, s in layout.strands:
        if kind != "dense" or len(s) < 2:
            continue
        d = np.diff(s, axis=0)
        ang = np.mod(np.arctan2(d[:, 1], d[:, 0]), np.pi)
        mid = np.round((s[1:] + s[:-1]) / 2).astype(int)
        tr = row_angle[mid[:, 1].clip(0, H - 1), mid[:, 0].clip(0, W - 1)]
        e = np.degrees(angle_difference(ang, tr))
        per_field.setdefault(fid, []).extend(e[np.isfinite(tr)].tolist())
    return per_field


def coverage_and_crossings(layout, field_ids, px):
    H, W = field_ids.shape
    covered = 0
    total = 0
    crossings = 0
    summ = layout.summary.set_index("field_id")
    by = {}
    for fid, kind, s in layout.strands:
        if kind == "dense":
            by.setdefault(fid, []).append(s)
    field_area_px = 0
    for fid in summ.index:
        m = field_ids == fid
        if summ.loc[fid, "orientation_source"] == "none":
            continue  # too small / thin: no rows by design
        field_area_px += int(m.sum())
        total += int(m.sum())
        strands = by.get(fid, [])
        if not strands:
            continue
        ras = np.zeros((H, W), np.uint8)
        for s in strands:
            cv2.polylines(ras, [np.round(s).astype(np.int32).reshape(-1, 1, 2)], False, 1, 1)
        d = cv2.distanceTransform((ras == 0).astype(np.uint8), cv2.DIST_L2, 5)
        covered += int((d[m] <= max(0.5 * summ.loc[fid, "spacing_px"], 1.0)).sum())
        lines = [LineString(s) for s in strands if len(s) >= 2]
        tree = STRtree(lines)
        a, b = tree.query(lines, predicate="crosses")
        crossings += int((a < b).sum())
    km2 = field_area_px * px * px / 1e6
    return covered / max(total, 1), crossings, km2


def preview(rgb, layout, path, scale=2):
    img = cv2.resize(cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), None, fx=scale, fy=scale, interpolation=cv2.INTER_LINEAR)
    colours = {"dense": (0, 0, 255), "deformed": (0, 255, 255)}
    for kind in ("dense", "deformed"):
        for fid, k, s in layout.strands:
            if k == kind and len(s) >= 2:
                cv2.polylines(img, [np.round((s + 0.5) * scale).astype(np.int32).reshape(-1, 1, 2)], False,
                              colours[kind], 1, cv2.LINE_AA)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(path), img)


def synthetic(args):
    from farm_pipeline.synth.farm import generate_farm

    table = load_crop_table()
    templates = builtin_templates()
    rows = []
    all_steps: dict[str, float] = {}
    errs = {"straight": [], "contour": [], "boundary": []}
    n_ok = n_all = 0
    cov_num = cov_den = 0.0
    crossings = 0
    field_km2 = 0.0
    total_s = 0.0
    total_cpu = 0.0
    area_km2 = 0.0
    for seed in args.seeds:
        sc = generate_farm(seed=seed, size_m=args.size_m, pixel_size=args.pixel_size)
        t = time.perf_counter()
        tc = time.process_time()
        sub_df, layout, vit, plants, steps = run_plm(sc.rgb, sc.field_id_map, sc.pixel_size, sc.transform,
                                                     table, templates, seed=seed, key=f"synth{seed}")
        dt = time.perf_counter() - t
        total_cpu += time.process_time() - tc
        total_s += dt
        area_km2 += sc.rgb.shape[0] * sc.rgb.shape[1] * sc.pixel_size**2 / 1e6
        for k, v in steps.items():
            all_steps[k] = all_steps.get(k, 0.0) + v
        truth = dict(zip(sc.fields.field_id, sc.fields.crop))
        kinds = dict(zip(sc.fields.field_id, sc.fields.row_kind))
        ok = sum(1 for r in sub_df.itertuples() if truth.get(int(r.field_id)) == r.subcategory)
        n_ok += ok
        n_all += len(sub_df)
        per = direction_errors(layout, sc.row_angle)
        for fid, e in per.items():
            errs[kinds[fid]].extend(e)
        cov, cr, km2 = coverage_and_crossings(layout, sc.field_id_map, sc.pixel_size)
        n_fields_rows = int((layout.summary.orientation_source != "none").sum())
        cov_num += cov * km2
        cov_den += km2
        crossings += cr
        field_km2 += km2
        rows.append((seed, len(sub_df), ok / max(len(sub_df), 1), cov, cr, len(plants), dt, n_fields_rows))
        if args.preview_dir:
            preview(sc.rgb, layout, Path(args.preview_dir) / f"fields_synth_{seed}.png", scale=1)
    print(f"{'seed':>4} {'fields':>6} {'acc':>6} {'cover':>6} {'cross':>5} {'plants':>9} {'sec':>7}")
    for seed, nf, acc, cov, cr, npl, dt, _ in rows:
        print(f"{seed:>4} {nf:>6} {acc:>6.3f} {cov:>6.3f} {cr:>5} {npl:>9} {dt:>7.2f}")
    med = lambda v: float(np.median(v)) if v else float("nan")  # noqa: E731
    p90 = lambda v: float(np.percentile(v, 90)) if v else float("nan")  # noqa: E731
    out = {
        "subcategory_accuracy": round(n_ok / max(n_all, 1), 4),
        "direction_error_median_deg": round(med(errs["straight"]), 3),
        "direction_error_p90_deg": round(p90(errs["straight"]), 3),
        "direction_error_median_curved_deg": round(med(errs["contour"]), 3),
        "direction_error_p90_curved_deg": round(p90(errs["contour"]), 3),
        "direction_error_median_boundary_deg": round(med(errs["boundary"]), 3),
        "coverage": round(cov_num / max(cov_den, 1e-12), 4),
        "crossings_per_km2": round(crossings / max(field_km2, 1e-12), 3),
        "seconds_per_km2": round(total_s / max(area_km2, 1e-12), 2),
        "cpu_seconds_per_km2": round(total_cpu / max(area_km2, 1e-12), 2),
        "load_average_1min": round(os.getloadavg()[0], 2),
        "step_seconds": {k: round(v, 3) for k, v in all_steps.items()},
        "scenes": len(args.seeds),
        "pixel_size": args.pixel_size,
    }
    print(f"direction error straight: median {out['direction_error_median_deg']} p90 {out['direction_error_p90_deg']}"
          f" | contour: median {out['direction_error_median_curved_deg']} | boundary: median "
          f"{out['direction_error_median_boundary_deg']}")
    print(json.dumps(out))


def real(args):
    img = cv2.imread(args.image, cv2.IMREAD_COLOR)
    if img is None:
        raise SystemExit(f"{args.image}: cannot read image")
    rgb = cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
    H, W = rgb.shape[:2]
    ids = np.zeros((H, W), np.int32)
    if args.fields:
        data = json.loads(Path(args.fields).read_text())
        stem = Path(args.image).stem
        entry = data.get(stem) or next((v for v in data.values() if v.get("filename") == Path(args.image).name), None)
        if entry is None:
            raise SystemExit(f"{args.fields}: no entry for {stem}")
        for i, reg in enumerate(entry["regions"], start=1):
            sa = reg["shape_attributes"]
            pts = np.stack([sa["all_points_x"], sa["all_points_y"]], axis=1).astype(np.int32)
            cv2.fillPoly(ids, [pts], i)
    else:
        ids[:] = 1
    from affine import Affine

    transform = Affine(args.pixel_size, 0, 0, 0, -args.pixel_size, 0)
    t = time.perf_counter()
    tc = time.process_time()
    sub_df, layout, vit, plants, steps = run_plm(rgb, ids, args.pixel_size, transform, load_crop_table(),
                                                 builtin_templates())
    dt = time.perf_counter() - t
    cpu = time.process_time() - tc
    km2 = H * W * args.pixel_size**2 / 1e6
    s = layout.summary
    print(s[["field_id", "subcategory", "orientation_source", "confidence", "n_sparse", "n_dense"]].to_string())
    prev = args.preview or f"/tmp/fields/preview_{Path(args.image).stem}.png"
    preview(rgb, layout, prev, scale=2 if max(H, W) <= 1200 else 1)
    print(f"preview: {prev}")
    out = {
        "image": str(args.image),
        "fields": int(len(s)),
        "fallback_fields": int((s.orientation_source == "boundary_fallback").sum()),
        "dense_strands": int((s.n_dense).sum()),
        "plants": int(len(plants)),
        "subcategories": sub_df.subcategory.value_counts().to_dict(),
        "seconds_per_km2": round(dt / km2, 2),
        "cpu_seconds_per_km2": round(cpu / km2, 2),
        "load_average_1min": round(os.getloadavg()[0], 2),
        "step_seconds": {k: round(v, 3) for k, v in steps.items()},
    }
    print(json.dumps(out))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--no-scene-pass", action="store_true", help="match against the template library only")
    ap.add_argument("--size-m", type=float, default=512.0)
    ap.add_argument("--pixel-size", type=float, default=0.5)
    ap.add_argument("--image", help="real image (PNG/JPEG/GeoTIFF RGB)")
    ap.add_argument("--fields", help="VGG Image Annotator JSON with field polygons for --image")
    ap.add_argument("--preview", help="preview PNG path for --image")
    ap.add_argument("--preview-dir", help="write synthetic previews here")
    args = ap.parse_args(argv)
    global SCENE_PASS
    SCENE_PASS = not args.no_scene_pass
    if args.image:
        real(args)
    else:
        synthetic(args)


if __name__ == "__main__":
    main()
