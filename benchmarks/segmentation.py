"""Benchmark of farm scene segmentation (paper section 4): regions -> classes -> layers.

Evaluates the default path (classical proposer + committed texture classifier) on

(a) synthetic farms with exact truth (:func:`farm_pipeline.synth.farm.generate_farm`, seeds not
    used in training): per-class IoU of the class map (background = grass + road) and mIoU;
(b) real scenes given on the command line, in the formats of ../shared/data:
    ``--image PATH --pixel-size M`` plus ``--fields VGG_JSON`` (field polygons, as in
    agoro_naip_fields) and/or ``--roads MASK_PNG`` (DeepGlobe road masks, white = road).
    ``--image`` may be repeated (then ``--pixel-size`` / ``--roads`` once or once each).

Metrics for a real scene with field polygons: ``field_iou`` (IoU of field pixels) and
``field_polygon_iou_median`` (median over labelled polygons of the best IoU against any
predicted field region). With a road mask: ``road_background_recall`` (share of road
pixels put in the background layer, where the roads stage looks for them).
``seconds_per_km2`` is the wall time of propose + classify + layers per km² of the
synthetic 0.5 m scenes (of the real scenes when ``--synthetic 0``); ``cpu_seconds_per_km2``
the process CPU time of the same (wall time is inflated on a shared machine).

Prints a table; the last line is one JSON object.

    .venv/bin/python benchmarks/segmentation.py \\
        --image ../shared/data/agoro_naip_fields/38.8381287601523--95.04570706051.png \\
        --image ../shared/data/agoro_naip_fields/39.6679328199836--95.4287818841267.png \\
        --image ../shared/data/agoro_naip_fields/43.7839925305993--92.4227786633144.png \\
        --pixel-size 1.0 --fields ../shared/data/agoro_naip_fields/annotations_subset.json
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from farm_pipeline.segmentation import classifier as classify  # noqa: E402
from farm_pipeline.segmentation import layers as L  # noqa: E402
from farm_pipeline.segmentation import proposals as segment  # noqa: E402
from farm_pipeline.core.errors import InputError  # noqa: E402

CLASS_NAMES = ("background", "field", "tree")


SEGMENT_PARAMS: dict = {}


def run_pipeline(rgb, pixel_size, model, sam_checkpoint=None, sam_model_type="vit_b"):
    """propose -> classify -> layers; returns (Layers, labels, seconds)."""
    t0 = time.perf_counter()
    c0 = time.process_time()
    valid = np.ones(rgb.shape[:2], bool)
    if sam_checkpoint:
        labels = segment.sam_regions(rgb, sam_checkpoint, sam_model_type, valid=valid, pixel_size=pixel_size)
    else:
        labels = segment.propose_regions(rgb, valid, pixel_size, SEGMENT_PARAMS or None)
    df = classify.classify_regions(rgb, labels, pixel_size, model)
    lay = L.build_layers(labels, df, rgb, pixel_size)
    run_pipeline.cpu_seconds = time.process_time() - c0
    return lay, labels, time.perf_counter() - t0


def class_iou(pred, truth, k):
    p, t = pred == k, truth == k
    u = (p | t).sum()
    return float((p & t).sum() / u) if u else float("nan")


def best_match_iou(gt_ids, pred_ids):
    """For each gt id > 0, the best IoU with any pred id > 0."""
    ng, npd = int(gt_ids.max()) + 1, int(pred_ids.max()) + 1
    C = np.bincount(gt_ids.ravel().astype(np.int64) * npd + pred_ids.ravel(), minlength=ng * npd).reshape(ng, npd).astype(np.float64)
    g = C.sum(axis=1)
    p = C.sum(axis=0)
    iou = C / np.maximum(g[:, None] + p[None, :] - C, 1)
    iou[:, 0] = 0
    return iou[1:][g[1:] > 0].max(axis=1) if ng > 1 else np.zeros(0)


def vgg_entry(ann: dict, image: Path) -> dict | None:
    for k, v in ann.items():
        if k == image.stem or v.get("filename") == image.name:
            return v
    return None


def load_image(path: Path) -> np.ndarray:
    bgr = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if bgr is None:
        raise InputError(path, "cannot read image")
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--image", action="append", default=[], help="real scene image (repeatable)")
    ap.add_argument("--pixel-size", action="append", type=float, default=[], help="metres per pixel")
    ap.add_argument("--fields", default=None, help="VGG Image Annotator JSON with field polygons")
    ap.add_argument("--roads", action="append", default=[], help="road mask PNG (white = road)")
    ap.add_argument("--synthetic", type=int, default=3, help="number of synthetic farms (0 = none)")
    ap.add_argument("--synthetic-size-m", type=float, default=512.0)
    ap.add_argument("--classifier", action="append", default=[],
                    help="classifier weights (default: committed); repeat once per --image to give each real "
                         "scene its own (e.g. leave-one-scene-out) model")
    ap.add_argument("--sam-checkpoint", default=None, help="use the SAM path with this checkpoint")
    ap.add_argument("--sam-model-type", default="vit_b")
    ap.add_argument("--preview-dir", default=None, help="write overlay PNGs here")
    ap.add_argument("--segment", action="append", default=[], metavar="KEY=VALUE",
                    help="override a SegmentParams default of the classical proposer")
    args = ap.parse_args(argv)
    SEGMENT_PARAMS.clear()
    for kv in args.segment:
        k, _, v = kv.partition("=")
        SEGMENT_PARAMS[k.strip()] = float(v)

    models = [classify.load_classifier(p) for p in args.classifier] or [classify.load_default_classifier()]
    model = models[0]
    rows = []
    out: dict = {}
    syn_time, syn_area, syn_cpu = 0.0, 0.0, 0.0
    if args.synthetic > 0:
        from farm_pipeline.synth import farm as synth

        inter = np.zeros(3)
        union = np.zeros(3)
        for i in range(args.synthetic):
            seed = 1000 + i
            sc = synth.generate_farm(seed=seed, size_m=args.synthetic_size_m, pixel_size=0.5)
            truth = np.zeros(sc.class_map.shape, np.uint8)
            truth[sc.class_map == synth.CLASS_FIELD] = 1
            truth[sc.class_map == synth.CLASS_TREE] = 2
            lay, labels, dt = run_pipeline(sc.rgb, 0.5, model, args.sam_checkpoint, args.sam_model_type)
            km2 = sc.rgb.shape[0] * sc.rgb.shape[1] * 0.25 / 1e6
            syn_time += dt
            syn_cpu += run_pipeline.cpu_seconds
            syn_area += km2
            for k in range(3):
                inter[k] += ((lay.class_map == k) & (truth == k)).sum()
                union[k] += ((lay.class_map == k) | (truth == k)).sum()
            fid_truth = np.asarray(sc.field_id_map)
            pm = best_match_iou(fid_truth, lay.field_ids)
            rows.append(
                {
                    "scene": f"synth_{seed}",
                    "px_m": 0.5,
                    "regions": int(labels.max()),
                    **{f"iou_{c}": class_iou(lay.class_map, truth, k) for k, c in enumerate(CLASS_NAMES)},
                    "field_iou": class_iou(lay.class_map, truth, 1),
                    "poly_iou_med": float(np.median(pm)) if pm.size else float("nan"),
                    "s_per_km2": dt / km2,
                }
            )
            if args.preview_dir:
                _preview(args.preview_dir, f"synth_{seed}", sc.rgb, lay)
        ious = inter / np.maximum(union, 1)
        out["synthetic_class_iou"] = {c: round(float(ious[k]), 4) for k, c in enumerate(CLASS_NAMES)}
        out["synthetic_miou"] = round(float(ious.mean()), 4)

    ann = json.loads(Path(args.fields).read_text()) if args.fields else None
    real_time, real_area = 0.0, 0.0
    fi, pol, rrec = [], [], []
    per_scene = {}
    for i, img in enumerate(args.image):
        img = Path(img)
        ps = args.pixel_size[i] if i < len(args.pixel_size) else (args.pixel_size[0] if args.pixel_size else None)
        if ps is None:
            ap.error("--pixel-size is required with --image")
        rgb = load_image(img)
        m_i = models[i] if len(models) == len(args.image) else model
        lay, labels, dt = run_pipeline(rgb, ps, m_i, args.sam_checkpoint, args.sam_model_type)
        km2 = rgb.shape[0] * rgb.shape[1] * ps * ps / 1e6
        real_time += dt
        real_area += km2
        row = {"scene": img.stem[:24], "px_m": ps, "regions": int(labels.max()), "s_per_km2": dt / km2}
        rec = {}
        if ann is not None:
            e = vgg_entry(ann, img)
            if e is not None:
                gt = np.zeros(rgb.shape[:2], np.int32)
                for j, pts in enumerate(classify.field_polygons_from_vgg(e)):
                    cv2.fillPoly(gt, [pts], j + 1)
                f_iou = class_iou(lay.class_map == 1, gt > 0, True)
                pm = best_match_iou(gt, lay.field_ids)
                row.update(field_iou=f_iou, poly_iou_med=float(np.median(pm)))
                fi.append(f_iou)
                pol.append(float(np.median(pm)))
                rec.update(field_iou=round(f_iou, 4), field_polygon_iou_median=round(float(np.median(pm)), 4))
        road_path = args.roads[i] if i < len(args.roads) else None
        if road_path:
            rm = cv2.imread(str(road_path), cv2.IMREAD_GRAYSCALE)
            if rm is None:
                raise InputError(road_path, "cannot read road mask")
            road = rm >= 128
            r = float(lay.background[road].mean()) if road.any() else float("nan")
            row["road_bg_recall"] = r
            rrec.append(r)
            rec["road_background_recall"] = round(r, 4)
        rec["seconds_per_km2"] = round(dt / km2, 3)
        per_scene[img.stem] = rec
        rows.append(row)
        if args.preview_dir:
            _preview(args.preview_dir, img.stem, rgb, lay)
    if fi:
        out["field_iou"] = round(float(np.mean(fi)), 4)
        out["field_polygon_iou_median"] = round(float(np.median(pol)), 4)
    if rrec:
        out["road_background_recall"] = round(float(np.nanmean(rrec)), 4)
    if per_scene:
        out["real_scenes"] = per_scene
    if syn_area > 0:
        out["seconds_per_km2"] = round(syn_time / syn_area, 3)
        out["cpu_seconds_per_km2"] = round(syn_cpu / syn_area, 3)
    elif real_area > 0:
        out["seconds_per_km2"] = round(real_time / real_area, 3)
    if real_area > 0:
        out["seconds_per_km2_real"] = round(real_time / real_area, 3)
    out["path"] = "sam" if args.sam_checkpoint else "classical"
    if SEGMENT_PARAMS:
        out["segment_params"] = dict(SEGMENT_PARAMS)

    cols = ["scene", "px_m", "regions", "iou_background", "iou_field", "iou_tree", "field_iou", "poly_iou_med", "road_bg_recall", "s_per_km2"]
    print(" ".join(f"{c:>24s}" if c == "scene" else f"{c:>14s}" for c in cols))
    for r in rows:
        cells = []
        for c in cols:
            v = r.get(c, "")
            if c == "scene":
                cells.append(f"{v:>24s}")
            elif isinstance(v, float):
                cells.append(f"{v:14.3f}")
            else:
                cells.append(f"{str(v):>14s}")
        print(" ".join(cells))
    print(json.dumps(out, sort_keys=True))
    return out


def _preview(folder, name, rgb, lay):
    from farm_pipeline.viz import preview

    Path(folder).mkdir(parents=True, exist_ok=True)
    colours = np.zeros(rgb.shape, np.uint8)
    colours[lay.class_map == 1] = (255, 220, 0)
    colours[lay.class_map == 2] = (0, 200, 0)
    colours[lay.background] = (200, 0, 200)
    ov = preview.overlay(rgb, colours, 0.45)
    edge = cv2.morphologyEx(lay.field_ids.astype(np.float32), cv2.MORPH_GRADIENT, np.ones((3, 3))) > 0
    ov[edge] = (255, 0, 0)
    cv2.imwrite(str(Path(folder) / f"{name}.png"), cv2.cvtColor(np.concatenate([rgb, ov], 1), cv2.COLOR_RGB2BGR))


if __name__ == "__main__":
    main()
