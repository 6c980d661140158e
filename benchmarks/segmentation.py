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

Leave-scenes-out cross-validation of the field network (``--cv K``): the labelled NAIP
scenes under ``--data`` (``agoro_naip_fields*/``, 33 in ../shared/data) are split into K
folds (a fixed shuffle of the sorted names); for each fold a network is trained on the
other folds (+ synthetic farms) with the committed recipe
(:class:`farm_pipeline.segmentation.fieldnet_train.Recipe`) and the whole segmentation
stage (field network + classical regions elsewhere -> classifier -> layers) is scored on
the held-out scenes; the classical proposer path is scored on the same scenes in the same
run. Keys: ``cv_field_iou_median``, ``cv_polygon_iou_median`` (median over scenes of each
scene's median best-match polygon IoU), ``cv_polygon_iou_p25`` (25th percentile over scenes
of the same), ``cv_boundary_f1_3m`` (median over scenes), ``cv_over_segmentation`` (mean over
scenes of the mean number of predicted regions lying mostly inside a labelled polygon),
the same with the prefix ``classical_``, and ``cv_seconds_per_km2`` /
``cv_cpu_seconds_per_km2`` of the model path. Metric definitions:
:mod:`farm_pipeline.evaluation.delineation`.

    .venv/bin/python benchmarks/segmentation.py --cv 5 --synthetic 0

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

from dataclasses import asdict  # noqa: E402

from farm_pipeline.evaluation import delineation  # noqa: E402
from farm_pipeline.io.raster import read_rgb  # noqa: E402
from farm_pipeline.segmentation import classifier as classify  # noqa: E402
from farm_pipeline.segmentation import fieldnet  # noqa: E402
from farm_pipeline.segmentation import layers as L  # noqa: E402
from farm_pipeline.segmentation import proposals as segment  # noqa: E402
from farm_pipeline.core.errors import InputError  # noqa: E402

CLASS_NAMES = ("background", "field", "tree")


SEGMENT_PARAMS: dict = {}
INSTANCE_PARAMS: dict = {}


def run_pipeline(rgb, pixel_size, model, sam_checkpoint=None, sam_model_type="vit_b", field_model=None):
    """propose -> classify -> layers (the region_masks / region_labels / layer_masks assets);
    returns (Layers, labels, seconds)."""
    t0 = time.perf_counter()
    c0 = time.process_time()
    valid = np.ones(rgb.shape[:2], bool)
    prob = None
    if sam_checkpoint:
        labels = segment.sam_regions(rgb, sam_checkpoint, sam_model_type, valid=valid, pixel_size=pixel_size)
    elif field_model is not None and fieldnet.in_trained_range(pixel_size):
        labels, prob, _ = fieldnet.field_regions(rgb, valid, pixel_size, field_model, SEGMENT_PARAMS or None,
                                                 fieldnet.InstanceParams(**INSTANCE_PARAMS), classifier=model)
    else:
        labels = segment.propose_regions(rgb, valid, pixel_size, SEGMENT_PARAMS or None)
    df = classify.classify_regions(rgb, labels, pixel_size, model, field_prob=prob)
    lay = L.build_layers(labels, df, rgb, pixel_size)
    run_pipeline.cpu_seconds = time.process_time() - c0
    return lay, labels, time.perf_counter() - t0


def vgg_entry(ann: dict, image: Path) -> dict | None:
    for k, v in ann.items():
        if k == image.stem or v.get("filename") == image.name:
            return v
    return None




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
    ap.add_argument("--proposer", choices=("fieldnet", "classical"), default="fieldnet",
                    help="field proposer of the --image / synthetic scenes (default: the product's, fieldnet)")
    ap.add_argument("--field-model", default=None, help="field network weights (default: committed)")
    ap.add_argument("--cv", type=int, default=0, metavar="K",
                    help="K-fold leave-scenes-out cross-validation of the field network over --data")
    ap.add_argument("--data", default=str(Path(__file__).resolve().parents[2] / "shared" / "data"),
                    help="folder with agoro_naip_fields*/ (default ../shared/data)")
    ap.add_argument("--cv-steps", type=int, default=None,
                    help="override the recipe's training steps (smoke tests only: not the committed recipe)")
    ap.add_argument("--cv-model-dir", default=None,
                    help="keep each fold's trained network here and reuse it when the recipe and the fold's "
                         "training scenes are the same (re-scoring without retraining)")
    ap.add_argument("--jobs", type=int, default=1,
                    help="folds trained and scored side by side (each training uses one thread)")
    ap.add_argument("--cv-folds", default=None, help="only these fold indices, comma separated (smoke tests)")
    ap.add_argument("--sam-checkpoint", default=None, help="use the SAM path with this checkpoint")
    ap.add_argument("--sam-model-type", default="vit_b")
    ap.add_argument("--preview-dir", default=None, help="write overlay PNGs here")
    ap.add_argument("--preview-width", type=int, default=0,
                    help="scale previews to this width and write JPEG (for docs/)")
    ap.add_argument("--instance", action="append", default=[], metavar="KEY=VALUE",
                    help="override an InstanceParams default of the field network's instance step")
    ap.add_argument("--cv-scenes", default=None,
                    help="score only held-out scenes whose name starts with one of these (comma separated)")
    ap.add_argument("--segment", action="append", default=[], metavar="KEY=VALUE",
                    help="override a SegmentParams default of the classical proposer")
    args = ap.parse_args(argv)
    _preview.width = args.preview_width
    _set_instance_params(args)
    SEGMENT_PARAMS.clear()
    for kv in args.segment:
        k, _, v = kv.partition("=")
        SEGMENT_PARAMS[k.strip()] = float(v)

    models = [classify.load_classifier(p) for p in args.classifier] or [classify.load_default_classifier()]
    model = models[0]
    rows = []
    out: dict = {}
    fmodel = None
    if args.proposer == "fieldnet" and not args.sam_checkpoint:
        fmodel = fieldnet.load_field_model(args.field_model) if args.field_model else fieldnet.load_default_field_model()
    if args.cv:
        out.update(run_cv(args, model, rows))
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
            lay, labels, dt = run_pipeline(sc.rgb, 0.5, model, args.sam_checkpoint, args.sam_model_type, fmodel)
            km2 = sc.rgb.shape[0] * sc.rgb.shape[1] * 0.25 / 1e6
            syn_time += dt
            syn_cpu += run_pipeline.cpu_seconds
            syn_area += km2
            for k in range(3):
                inter[k] += ((lay.class_map == k) & (truth == k)).sum()
                union[k] += ((lay.class_map == k) | (truth == k)).sum()
            fid_truth = np.asarray(sc.field_id_map)
            pm = delineation.best_match_iou(fid_truth, lay.field_ids)
            rows.append(
                {
                    "scene": f"synth_{seed}",
                    "px_m": 0.5,
                    "regions": int(labels.max()),
                    **{f"iou_{c}": delineation.class_iou(lay.class_map == k, truth == k) for k, c in enumerate(CLASS_NAMES)},
                    "field_iou": delineation.class_iou(lay.class_map == 1, truth == 1),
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
        rgb = read_rgb(img)
        m_i = models[i] if len(models) == len(args.image) else model
        lay, labels, dt = run_pipeline(rgb, ps, m_i, args.sam_checkpoint, args.sam_model_type, fmodel)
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
                f_iou = delineation.class_iou(lay.class_map == 1, gt > 0)
                pm = delineation.best_match_iou(gt, lay.field_ids)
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
    out["path"] = "sam" if args.sam_checkpoint else args.proposer
    if SEGMENT_PARAMS:
        out["segment_params"] = dict(SEGMENT_PARAMS)
    if INSTANCE_PARAMS:
        out["instance_params"] = dict(INSTANCE_PARAMS)

    cols = ["scene", "px_m", "regions", "iou_background", "iou_field", "iou_tree", "field_iou", "poly_iou_med", "road_bg_recall", "s_per_km2"]
    if args.cv:
        cols = ["scene", "fold", "path", "n_polys", "fields", "field_iou", "poly_iou_med", "bf1_3m", "overseg", "s_per_km2"]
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


def _set_instance_params(args):
    INSTANCE_PARAMS.clear()
    for kv in args.instance:
        k, _, v = kv.partition("=")
        INSTANCE_PARAMS[k.strip()] = float(v)


def _summary(per_scene: list[dict], prefix: str) -> dict:
    def med(key):
        v = np.array([r[key] for r in per_scene if np.isfinite(r[key])])
        return round(float(np.median(v)), 4) if v.size else float("nan")

    pol = np.array([r["polygon_iou_median"] for r in per_scene if np.isfinite(r["polygon_iou_median"])])
    ov = np.array([r["over_segmentation"] for r in per_scene if np.isfinite(r["over_segmentation"])])
    return {
        f"{prefix}field_iou_median": med("field_iou"),
        f"{prefix}polygon_iou_median": med("polygon_iou_median"),
        f"{prefix}polygon_iou_p25": round(float(np.percentile(pol, 25)), 4) if pol.size else float("nan"),
        f"{prefix}polygon_iou_min": round(float(pol.min()), 4) if pol.size else float("nan"),
        f"{prefix}boundary_f1_3m": med("boundary_f1_3m"),
        f"{prefix}over_segmentation": round(float(ov.mean()), 4) if ov.size else float("nan"),
    }


def _cv_fold(job) -> dict:
    """Train on every fold but ``k``, score fold ``k`` with both paths (one process)."""
    from farm_pipeline.segmentation import fieldnet_train as T

    args, k, folds, recipe = job
    _preview.width = args.preview_width
    _set_instance_params(args)
    classifier_model = classify.load_default_classifier()
    naip = T.labelled_naip_scenes(args.data)
    synth = [T.synthetic_scene(5000 + i, recipe.synthetic_size_m) for i in range(recipe.synthetic_scenes)]
    tr = [x for x in naip if folds[x[0]] != k]
    te = [x for x in naip if folds[x[0]] == k]
    t0 = time.perf_counter()
    cached = Path(args.cv_model_dir) / f"fold{k}of{args.cv}.pt" if args.cv_model_dir else None
    fm = None
    if cached is not None and cached.is_file():
        fm = fieldnet.load_field_model(cached)
        names = [x[0] for x in tr] + [s.name for s in synth]
        if fm.info.get("recipe") != json.dumps(asdict(recipe), sort_keys=True) or json.loads(fm.info["scenes"]) != names:
            fm = None
        else:
            print(f"  fold {k}: reusing {cached}", file=sys.stderr, flush=True)
    if fm is None:
        net, info = T.train([T.naip_scene(*x) for x in tr] + synth, recipe,
                            log=lambda m, k=k: print(f"  fold {k}: {m}", file=sys.stderr, flush=True))
        if cached is not None:
            fieldnet.save_field_model(net, cached, info)
        fm = fieldnet.FieldModel(net.double().eval(), info, f"cv fold {k}")
    info = fm.info
    train = (time.perf_counter() - t0, info["train_cpu_s"])
    res = {"fieldnet": [], "classical": []}
    cost = {"wall": 0.0, "cpu": 0.0, "km2": 0.0}
    per_scene, rows = {}, []
    if args.cv_scenes:
        te = [x for x in te if x[0].startswith(tuple(args.cv_scenes.split(",")))]
    for name, path, polys in te:
        rgb = read_rgb(path)
        gt = T.polygon_ids(rgb.shape[:2], polys)
        km2 = rgb.shape[0] * rgb.shape[1] / 1e6
        rec = {}
        for pth in ("fieldnet", "classical"):
            lay, labels, dt = run_pipeline(rgb, 1.0, classifier_model, field_model=fm if pth == "fieldnet" else None)
            sc = delineation.score_scene(gt, lay.class_map == 1, lay.field_ids, 1.0)
            sc["s_per_km2"] = dt / km2
            sc["cpu_s_per_km2"] = run_pipeline.cpu_seconds / km2
            res[pth].append(sc)
            if pth == "fieldnet":
                cost["wall"] += dt
                cost["cpu"] += run_pipeline.cpu_seconds
                cost["km2"] += km2
            rec[pth] = {kk: (round(v, 4) if isinstance(v, float) else v) for kk, v in sc.items()}
            rows.append({"scene": name[:24], "fold": str(k), "path": pth, "n_polys": str(sc["n_polygons"]),
                         "fields": str(sc["n_pred_fields"]), "field_iou": sc["field_iou"],
                         "poly_iou_med": sc["polygon_iou_median"], "bf1_3m": sc["boundary_f1_3m"],
                         "overseg": sc["over_segmentation"], "s_per_km2": sc["s_per_km2"]})
            if args.preview_dir and pth == "fieldnet":
                _preview(args.preview_dir, f"cv_{name}", rgb, lay, gt)
        per_scene[name] = {"fold": k, "set": Path(path).parent.name, **rec}
        print(f"  fold {k} {name[:24]}: fieldnet poly {rec['fieldnet']['polygon_iou_median']:.3f} "
              f"classical {rec['classical']['polygon_iou_median']:.3f}", file=sys.stderr, flush=True)
    return {"res": res, "cost": cost, "per_scene": per_scene, "rows": rows, "train": train, "info": info}


def run_cv(args, classifier_model, rows: list) -> dict:
    """K-fold leave-scenes-out CV (see module doc); appends table rows, returns JSON keys."""
    from dataclasses import replace

    from farm_pipeline.segmentation import fieldnet_train as T

    naip = T.labelled_naip_scenes(args.data)
    if len(naip) < args.cv:
        raise SystemExit(f"{args.data}: {len(naip)} labelled scenes, fewer than --cv {args.cv}")
    recipe = T.Recipe() if args.cv_steps is None else replace(T.Recipe(), steps=args.cv_steps)
    folds = T.cv_folds([n for n, _, _ in naip], args.cv)
    only = {int(x) for x in args.cv_folds.split(",")} if args.cv_folds else None
    todo = [k for k in range(args.cv) if only is None or k in only]
    if args.jobs > 1 and len(todo) > 1:
        import concurrent.futures as cf
        import multiprocessing as mp

        with cf.ProcessPoolExecutor(max_workers=args.jobs, mp_context=mp.get_context("spawn")) as ex:
            parts = list(ex.map(_cv_fold, [(args, k, folds, recipe) for k in todo]))
    else:
        parts = [_cv_fold((args, k, folds, recipe)) for k in todo]
    res = {"fieldnet": [], "classical": []}
    cost = {"wall": 0.0, "cpu": 0.0, "km2": 0.0}
    per_scene: dict = {}
    train_s = []
    info = {}
    for part in parts:
        for pth in res:
            res[pth] += part["res"][pth]
        for kk in cost:
            cost[kk] += part["cost"][kk]
        per_scene.update(part["per_scene"])
        rows += part["rows"]
        train_s.append(part["train"])
        info = part["info"]
    out = {"cv_k": args.cv, "cv_scenes": len(per_scene), "cv_recipe": json.loads(info["recipe"]),
           "cv_recipe_is_committed": args.cv_steps is None,
           **_summary(res["fieldnet"], "cv_"), **_summary(res["classical"], "classical_cv_"),
           "cv_seconds_per_km2": round(cost["wall"] / max(cost["km2"], 1e-9), 3),
           "cv_cpu_seconds_per_km2": round(cost["cpu"] / max(cost["km2"], 1e-9), 3),
           "cv_train_wall_s_mean": round(float(np.mean([a for a, _ in train_s])), 1),
           "cv_train_cpu_s_mean": round(float(np.mean([b for _, b in train_s])), 1),
           "cv_per_scene": per_scene}
    # the 30 scenes of agoro_naip_fields_extra alone: the first wave's three scenes were its
    # development set (the classical defaults and the instance step's thresholds were looked at there)
    extra = [n for n, r in per_scene.items() if r["set"] == "agoro_naip_fields_extra"]
    if extra and len(extra) < len(per_scene):
        for pth, pre in (("fieldnet", "cv_extra_"), ("classical", "classical_cv_extra_")):
            out.update(_summary([per_scene[n][pth] for n in extra], pre))
        out["cv_extra_scenes"] = len(extra)
    return out


def _preview(folder, name, rgb, lay, gt=None):
    from farm_pipeline.viz import preview

    Path(folder).mkdir(parents=True, exist_ok=True)
    colours = np.zeros(rgb.shape, np.uint8)
    colours[lay.class_map == 1] = (255, 220, 0)
    colours[lay.class_map == 2] = (0, 200, 0)
    colours[lay.background] = (200, 0, 200)
    ov = preview.overlay(rgb, colours, 0.45)
    edge = cv2.morphologyEx(lay.field_ids.astype(np.float32), cv2.MORPH_GRADIENT, np.ones((3, 3))) > 0
    ov[edge] = (255, 0, 0)
    if gt is not None:  # labelled outlines in cyan
        ge = cv2.morphologyEx(gt.astype(np.float32), cv2.MORPH_GRADIENT, np.ones((3, 3))) > 0
        ov[ge & ~edge] = (0, 255, 255)
    pic = np.concatenate([rgb, ov], 1)
    width = int(_preview.width or 0)
    if width and pic.shape[1] > width:  # small JPEGs for the docs
        pic = cv2.resize(pic, (width, int(round(pic.shape[0] * width / pic.shape[1]))), interpolation=cv2.INTER_AREA)
        cv2.imwrite(str(Path(folder) / f"{name}.jpg"), cv2.cvtColor(pic, cv2.COLOR_RGB2BGR),
                    [cv2.IMWRITE_JPEG_QUALITY, 82])
    else:
        cv2.imwrite(str(Path(folder) / f"{name}.png"), cv2.cvtColor(pic, cv2.COLOR_RGB2BGR))


_preview.width = 0


if __name__ == "__main__":
    main()
