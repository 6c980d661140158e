"""Table 2 of the paper (sec. 8.1): fidelity of top-down renders against the input imagery.

For every scene and every tile it runs, by calling the farm_pipeline stage functions
directly (no Dagster, so it is fast):

* segmentation -> classification -> layers -> templates (once: every method uses the
  *same* classified masks);
* **Ours**: field PLM (orientation, strands, deformation, dense rows), vitality, crop
  instances, tree PLM, roads, grass, terrain, scene, top-down render;
* **Ours w/o crop layout / w/o crop vitality / w/o trees**: the same with one PLM switched
  off through :class:`farm_pipeline.evaluation.metrics.PLMSwitches`;
* **Baseline**: the foliage-tool scatter of :mod:`farm_pipeline.evaluation.baseline` in the same masks,
  with the same roads, ground and renderer;

and measures each render against the imagery over the tile core with
:func:`farm_pipeline.evaluation.metrics.fidelity_metrics` (PSNR, MS-SSIM, LPIPS when local weights are
configured via FARM_LPIPS_BACKBONE / FARM_LPIPS_LINEAR, row-direction agreement, tree cover,
road overlap against a DeepGlobe mask when there is one).  Scores are averaged over tiles
(each tile core counts once), as the paper averages over its scenes.

Scenes: ``--sample`` (the bundled data_samples/*/region.yaml), ``--shared`` (the NAIP scenes
of ../shared/data/agoro_naip_fields at 1 m and the DeepGlobe scenes at 0.5 m), or any
``--image PATH --pixel-size M`` (repeatable).  Default: ``--sample``.

Prints a Table-2-style table; the last line is one JSON object
``{"psnr": {...}, "ms_ssim": {...}, "lpips": {...} or null, "row_direction_agreement": {...}}``
keyed by ``baseline, ours, no_crop_layout, no_vitality, no_trees``.

    .venv/bin/python benchmarks/fidelity.py --shared --max-tiles 1
    .venv/bin/python benchmarks/fidelity.py --image scene.png --pixel-size 0.5
"""

from __future__ import annotations

import argparse
import importlib
import json
import re
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from farm_pipeline.evaluation import metrics as ev  # noqa: E402
from farm_pipeline.environment.roads import road_mask_from_edges  # noqa: E402
from farm_pipeline.evaluation.baseline import BaselineParams, baseline_crop_instances, baseline_tree_points  # noqa: E402
from farm_pipeline.core.errors import InputError  # noqa: E402
from farm_pipeline.core.geo import GeoRaster  # noqa: E402

METHODS = ("baseline", "ours", "no_crop_layout", "no_vitality", "no_trees")
SHARED = ROOT.parent / "shared" / "data"


class MissingStage(RuntimeError):
    """A pipeline stage the evaluation needs is not implemented (yet)."""


def _need(module: str, *names: str):
    """Import ``module`` and return its attributes ``names``; fail loudly naming the stage."""
    try:
        m = importlib.import_module(module)
    except ImportError as exc:
        raise MissingStage(f"stage module {module} is missing ({exc}); no numbers without it") from None
    missing = [n for n in names if not hasattr(m, n)]
    if missing:
        raise MissingStage(f"stage {module} lacks {', '.join(missing)}; no numbers without it")
    out = [getattr(m, n) for n in names]
    return out[0] if len(out) == 1 else out


def _grass_function():
    """The grass layer stage (issue 5, sec. 3/6): the ground colour raster of the tile.

    Honesty rule of the evaluation: no input pixel may reach field or tree areas of the
    render, so the projection of satellite colour offsets is kept to grassland (the paper's
    projection intensity, sec. 3): ``field_intensity = tree_intensity = 0`` here, for every
    method and scene.  (With the grass stage's own defaults the image's striping shows
    through the soil under sparse crops and the row-direction measure reads it back.)
    """
    fn, params = _need("farm_pipeline.environment.ground", "ground_colour", "GrassParams")
    p = params(field_intensity=0.0, tree_intensity=0.0)
    return lambda rgb, class_map, px, road_mask, valid, field_base=None: fn(
        rgb, class_map, px, p, road_mask=road_mask, valid=valid, field_base=field_base)


def check_stages() -> dict:
    """Every stage function the benchmark calls, resolved up front (MissingStage otherwise)."""
    s = {}
    s["propose_regions"] = _need("farm_pipeline.segmentation.proposals", "propose_regions")
    s["classify_regions"] = _need("farm_pipeline.segmentation.classifier", "classify_regions")
    s["build_layers"] = _need("farm_pipeline.segmentation.layers", "build_layers")
    s["region_templates"], s["classify_fields"], s["load_crop_table"] = _need(
        "farm_pipeline.fields.matching", "region_templates", "classify_fields", "load_crop_table")
    s["layout_fields"], s["field_crop_instances"], s["FieldPLMParams"] = _need(
        "farm_pipeline.fields.layout", "layout_fields", "field_crop_instances", "FieldPLMParams")
    s["vitality_map"] = _need("farm_pipeline.fields.layout", "field_vitality")
    s["place_trees"], s["TreeParams"] = _need("farm_pipeline.environment.trees", "place_trees", "TreeParams")
    s["extract_road_network"] = _need("farm_pipeline.environment.roads", "extract_road_network")
    s["grass"] = _grass_function()
    s["terrain_mesh"] = _need("farm_pipeline.scene.terrain", "terrain_mesh")
    s["build_tile_scene"] = _need("farm_pipeline.scene.build", "build_tile_scene")
    s["render_topdown"] = _need("farm_pipeline.scene.render", "render_topdown")
    return s


# ----------------------------------------------------------------------------- scenes


def _slug(stem: str) -> str:
    s = re.sub(r"[^a-z0-9]+", "-", stem.lower()).strip("-")
    return ("img-" + s)[:48].rstrip("-") or "img"


def scene_configs(args) -> list[tuple[object, Path | None]]:
    """(RegionConfig, road reference mask path or None) of every scene asked for."""
    from farm_pipeline.core.config import load_region, region_from_dict

    out = []
    if args.sample:
        for p in sorted((ROOT / "data_samples").glob("*/region.yaml")):
            out.append((load_region(p), None))
    images = list(args.image or [])
    sizes = list(args.pixel_size or [])
    if args.shared:
        if not SHARED.is_dir():
            raise InputError(SHARED, "shared data folder not found (needed by --shared)")
        for p in sorted((SHARED / "agoro_naip_fields").glob("*.png")):
            images.append(str(p))
            sizes.append(1.0)
        for p in sorted((SHARED / "deepglobe_road").glob("*_sat.jpg")):
            images.append(str(p))
            sizes.append(0.5)
    if images and len(sizes) not in (1, len(images)):
        raise InputError("--pixel-size", "give it once or once per --image")
    for i, img in enumerate(images):
        ps = float(sizes[i] if len(sizes) > 1 else sizes[0]) if sizes else None
        path = Path(img).resolve()
        if not path.is_file():
            raise InputError(path, "image not found")
        data = {"name": _slug(path.stem), "imagery": str(path), "tile_size_m": args.tile_size_m,
                "halo_m": args.halo_m, "seed": args.seed}
        if ps is not None:
            data["pixel_size"] = ps
        cfg = region_from_dict(data, source=str(path), base_dir=str(path.parent))
        mask = path.with_name(path.name.replace("_sat.jpg", "_mask.png"))
        out.append((cfg, mask if mask.is_file() and mask != path else None))
    # the same image twice (the bundled NAIP sample is one of the shared scenes) counts once
    import hashlib

    seen, unique = {}, []
    for cfg, mask in out:
        h = hashlib.sha1(Path(cfg.imagery_path).read_bytes()).hexdigest()
        if h in seen:
            print(f"{cfg.name}: same image as {seen[h]}, skipped", file=sys.stderr)
            continue
        seen[h] = cfg.name
        unique.append((cfg, mask))
    return unique


# ----------------------------------------------------------------------------- one tile


def run_tile(stages: dict, cfg, tile, lpips, lpips_note: str, road_ref_full=None, methods=METHODS,
             save_dir: Path | None = None, supersample: int = 2) -> dict:
    """All methods on one tile: {method: metrics dict} plus 'seconds' per stage."""
    from farm_pipeline.fields.placement import plants_to_geodataframe
    from farm_pipeline.io.raster import open_imagery, read_tile_elevation, read_tile_imagery
    from farm_pipeline.core.seeding import rng

    secs: dict[str, float] = {}

    def timed(name, fn, *a, **k):
        t0 = time.perf_counter()
        r = fn(*a, **k)
        secs[name] = secs.get(name, 0.0) + time.perf_counter() - t0
        return r

    img = read_tile_imagery(cfg, tile)
    dem = read_tile_elevation(cfg, tile, open_imagery(cfg).crs)
    rgb = img.rgb()
    valid = img.valid if img.valid is not None else np.ones(rgb.shape[:2], bool)
    px, tr, crs, seed, key = img.pixel_size, img.transform, img.crs, cfg.seed, tile.key
    core = tile.core_in_halo
    core_bounds = tile.core_bounds
    dem_arr = dem.data[0].astype(np.float64)

    # ---- shared by every method: the classified masks, templates, roads, ground, terrain
    labels = timed("segmentation", stages["propose_regions"], rgb, valid, px)
    classes = timed("segmentation", stages["classify_regions"], rgb, labels, px)
    lay = timed("segmentation", stages["build_layers"], labels, classes, rgb, px, valid=valid)
    crop_table = stages["load_crop_table"](overrides=cfg.crops or None)
    templates = stages["region_templates"](cfg, crop_table)
    match, templates = timed("templates", stages["classify_fields"], rgb, lay.field_ids, px, templates, crop_table)
    from farm_pipeline.core.croptable import field_crops

    sub = field_crops(match)
    kinds = {int(r.region_id): str(r.kind) for r in lay.tree_regions.itertuples()} if len(lay.tree_regions) else {}
    roads = timed("roads", stages["extract_road_network"], rgb, lay.background, px, transform=tr, crs=crs,
                  valid=valid)
    road_pred = road_mask_from_edges(roads.edges, tr, rgb.shape[:2])  # the mask grass_layer paints
    from farm_pipeline.fields.matching import field_ground_colours
    from farm_pipeline.environment.ground import field_base_colours

    field_ground = field_ground_colours(match)
    base = field_base_colours(lay.field_ids, field_ground)
    ground_rgb = timed("grass", stages["grass"], rgb, lay.class_map, px, road_pred, valid, base)
    ground = GeoRaster(np.moveaxis(ground_rgb, -1, 0).copy(), tr, crs, band_names=("red", "green", "blue"),
                       valid=valid)
    terrain = timed("terrain", stages["terrain_mesh"], dem, core_bounds)
    road_ref = None
    if road_ref_full is not None:
        w = tile.halo_window
        road_ref = road_ref_full[int(w.row_off):int(w.row_off + w.height), int(w.col_off):int(w.col_off + w.width)]

    fp = stages["FieldPLMParams"]()
    layout = timed("fields", stages["layout_fields"], rgb, lay.field_ids, px, sub, crop_table, fp, valid=valid)
    vit = timed("fields", stages["vitality_map"], rgb, lay.field_ids, sub, crop_table, px, fp, seed=seed,
                field_soil=field_ground)
    keep = tile.core_contains

    def crops_for(layout_, vit_):
        df = stages["field_crop_instances"](layout_, lay.field_ids, px, sub, crop_table, vit_, tr,
                                            lambda f: rng(seed, key, "plants", f), dem=dem_arr, keep=keep)
        return plants_to_geodataframe(df, crs)

    tp = stages["TreeParams"]()
    full_trees = timed("trees", stages["place_trees"], rgb, lay.tree_region_ids, kinds, px, transform=tr, crs=crs,
                       params=tp, seed=seed, tile_key=key, dem=dem_arr, valid=valid, keep_bounds=core_bounds)
    ours_crops = timed("crops", crops_for, layout, vit)

    out: dict = {}
    for method in methods:
        t0 = time.perf_counter()
        if method == "baseline":
            bp = BaselineParams(crown_radius_m=float(full_trees.info.get("crown_radius_m", 3.0)))
            crops = plants_to_geodataframe(
                baseline_crop_instances(lay.field_ids, px, tr, sub, crop_table, seed=seed, tile_key=key, params=bp,
                                        dem=dem_arr, keep=keep), crs)
            trees = baseline_tree_points(lay.tree_region_ids, px, tr, crs, seed=seed, tile_key=key, params=bp,
                                         dem=dem_arr, keep_bounds=core_bounds)
        else:
            sw = ev.VARIANTS[method]
            if sw.crop_layout and sw.crop_vitality:
                crops = ours_crops
            else:
                lay_v = layout
                if not sw.crop_layout:
                    angles = ev.field_angles_for_ablation(lay.field_ids, sw, seed, key)
                    lay_v = ev.layout_without_image_rows(lay.field_ids, px, sub, crop_table, angles, fp, valid=valid,
                                                         rgb=rgb)
                crops = crops_for(lay_v, ev.switch_vitality(vit, sw))
            if sw.trees_plm:
                trees = full_trees.points
            else:
                tp2, kinds2 = ev.switch_tree_params(tp, kinds, sw, full_trees.info)
                trees = stages["place_trees"](rgb, lay.tree_region_ids, kinds2, px, transform=tr, crs=crs, params=tp2,
                                              seed=seed, tile_key=key, dem=dem_arr, valid=valid,
                                              keep_bounds=core_bounds).points
        secs[f"layout_{method}"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        scene = stages["build_tile_scene"](terrain, ground=ground, crop_instances=crops, tree_points=trees,
                                           road_edges=roads.edges, tile_key=key, seed=seed)
        secs["scene"] = secs.get("scene", 0.0) + time.perf_counter() - t0
        t0 = time.perf_counter()
        cr = core
        shape = (cr[0].stop - cr[0].start, cr[1].stop - cr[1].start)
        render = stages["render_topdown"](scene, bounds=core_bounds, shape=shape, supersample=supersample)
        secs["render"] = secs.get("render", 0.0) + time.perf_counter() - t0
        t0 = time.perf_counter()
        m = ev.fidelity_metrics(render, rgb, pixel_size=px, core=core, valid=valid, field_ids=lay.field_ids,
                                tree_region_ids=lay.tree_region_ids, road_pred=road_pred, road_reference=road_ref, lpips=lpips, lpips_note=lpips_note)
        secs["metrics"] = secs.get("metrics", 0.0) + time.perf_counter() - t0
        m["instances"] = int(scene.instances)
        m.pop("row_per_field", None)
        out[method] = m
        if save_dir is not None:
            _save_preview(save_dir / f"{key}_{method}.png", render)
    if save_dir is not None:
        _save_preview(save_dir / f"{key}_image.png", rgb[core])
    out["seconds"] = {k: round(v, 2) for k, v in secs.items()}
    return out


def _save_preview(path: Path, rgb):
    import cv2

    path.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(path), cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2BGR))


# ----------------------------------------------------------------------------- table


def _mean(vals):
    v = [float(x) for x in vals if x is not None and np.isfinite(float(x))]
    return float(np.mean(v)) if v else None


def aggregate(per_tile: list[dict]) -> dict:
    """Mean over tiles of every metric of every method."""
    keys = ("psnr", "ms_ssim", "ssim", "lpips", "row_direction_agreement", "row_direction_mean_cos",
            "tree_cover_iou", "road_f1", "instances")
    return {m: {k: _mean([t[m].get(k) for t in per_tile if m in t]) for k in keys} for m in METHODS
            if any(m in t for t in per_tile)}


def _fmt(v, nd=3):
    return "n/a" if v is None else f"{v:.{nd}f}"


def print_table(agg: dict, title: str):
    print(f"\n{title}")
    print(f"{'Method':<26}{'PSNR↑':>9}{'MS-SSIM↑':>10}{'LPIPS↓':>9}{'RowDir↑':>9}{'|cos|↑':>8}{'TreeIoU↑':>10}"
          f"{'RoadF1↑':>9}{'inst.':>10}")
    for m, r in agg.items():
        print(f"{ev.VARIANT_LABELS[m]:<26}{_fmt(r['psnr']):>9}{_fmt(r['ms_ssim'], 4):>10}{_fmt(r['lpips'], 4):>9}"
              f"{_fmt(r['row_direction_agreement']):>9}{_fmt(r['row_direction_mean_cos']):>8}"
              f"{_fmt(r['tree_cover_iou']):>10}{_fmt(r['road_f1']):>9}{_fmt(r['instances'], 0):>10}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sample", action="store_true", help="the bundled data_samples regions (default)")
    ap.add_argument("--shared", action="store_true", help="the shared NAIP and DeepGlobe scenes")
    ap.add_argument("--image", action="append", help="any image (PNG/JPEG/GeoTIFF); repeatable")
    ap.add_argument("--pixel-size", action="append", type=float, help="metres per pixel of --image")
    ap.add_argument("--max-tiles", type=int, default=0, help="at most this many tiles per scene (0: all)")
    ap.add_argument("--tile-size-m", type=float, default=512.0)
    ap.add_argument("--halo-m", type=float, default=32.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--supersample", type=int, default=2,
                    help="render supersampling (1-4), the same for every method (default: the topdown_render "
                         "asset's 2)")
    ap.add_argument("--previews", type=Path, default=None, help="write renders and image cores here (PNG)")
    args = ap.parse_args(argv)
    if not (args.sample or args.shared or args.image):
        args.sample = True
    try:
        stages = check_stages()
    except MissingStage as exc:
        print(f"fidelity benchmark cannot run: {exc}", file=sys.stderr)
        return 2
    lpips, note = ev.load_lpips()
    print(note)
    per_tile, per_scene = [], {}
    for cfg, mask_path in scene_configs(args):
        from farm_pipeline.io.raster import region_grid

        _, grid = region_grid(cfg)
        ref = None
        if mask_path is not None:
            import cv2

            m = cv2.imread(str(mask_path), cv2.IMREAD_GRAYSCALE)
            ref = m > 127 if m is not None else None
        tiles = list(grid.tiles())
        if args.max_tiles:
            tiles = tiles[: args.max_tiles]
        scene_tiles = []
        for tile in tiles:
            t0 = time.perf_counter()
            r = run_tile(stages, cfg, tile, lpips, note, ref, save_dir=args.previews, supersample=args.supersample)
            print(f"{tile.key}: {time.perf_counter() - t0:.1f} s  " + "  ".join(
                f"{m}={r[m]['psnr']:.2f}dB/{_fmt(r[m]['ms_ssim'], 4)}" for m in METHODS), flush=True)
            print(f"  seconds: {json.dumps(r['seconds'])}", flush=True)
            scene_tiles.append(r)
        per_tile += scene_tiles
        per_scene[cfg.name] = aggregate(scene_tiles)
        print_table(per_scene[cfg.name], f"scene {cfg.name} ({len(scene_tiles)} tiles)")
    if not per_tile:
        print("no scene to evaluate", file=sys.stderr)
        return 2
    agg = aggregate(per_tile)
    print_table(agg, f"Table 2 (mean over {len(per_tile)} tiles of {len(per_scene)} scenes)")
    result = {
        "psnr": {m: agg[m]["psnr"] for m in METHODS},
        "ms_ssim": {m: agg[m]["ms_ssim"] for m in METHODS},
        "lpips": ({m: agg[m]["lpips"] for m in METHODS} if lpips is not None else None),
        "row_direction_agreement": {m: agg[m]["row_direction_agreement"] for m in METHODS},
    }
    print(json.dumps(result, allow_nan=False, default=lambda o: None))
    return 0


if __name__ == "__main__":
    sys.exit(main())
