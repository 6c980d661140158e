"""Table 2 of the paper (sec. 8.1): fidelity of top-down renders against the input imagery.

Every row is **the Dagster tile pipeline itself**, materialised in process into an artifact
root in a temporary folder (nothing here re-wires the stages):

* ``ours`` (the product default: calibrated vitality) is ``farm_tile_job`` executed for the
  tile, exactly what a production run materialises;
* every other row is a run config of four tile assets
  (:data:`farm_pipeline.evaluation.variants.ROWS`): on a copy of the ``ours`` artifacts the
  assets whose config differs and everything downstream of them (scene, render) are
  materialised again, so the classified masks, templates, roads, ground and terrain are the
  same for every row:

  - ``baseline``: the foliage-tool scatter (random positions, per-plant random vitality,
    jitter, random tree species) in the same masks;
  - ``baseline_fair``: the same scatter, each field's plants given that field's mean of the
    product's vitality map (the same per-field colour freedom as Ours);
  - ``ours_paper``: every PLM as the paper describes it: Decolorize vitality (sec. 5.3);
  - ``no_crop_layout`` / ``no_vitality`` / ``no_trees``: ablations of ``ours``.

Each render (``topdown_render`` artifact) is measured against ``imagery_tile`` over the tile
core with :func:`farm_pipeline.evaluation.metrics.fidelity_metrics` (PSNR, MS-SSIM, LPIPS when
local weights are configured via FARM_LPIPS_BACKBONE / FARM_LPIPS_LINEAR, row-direction
agreement, tree-cover IoU as the tree metric, road F1 against a DeepGlobe mask when there is
one).  Scores are averaged over the tiles of a scene, then over scenes (each scene counts once).

A row that cannot run its configured method fails the run with the step's error (e.g.
calibrated vitality without a headless GL context); nothing falls back to another method.

Scenes: ``--shared`` = the DeepGlobe scenes of ../shared/data/deepglobe_road (0.5 m) and the
NAIP scenes of ../shared/data/agoro_naip_fields_extra (1 m; ``--naip-extra N`` takes the first
N).  The shipped field network was trained on all 33 labelled NAIP scenes, so on a NAIP scene
it segments in-sample: ``--cv-model-dir DIR`` segments each labelled NAIP scene with the
cross-validation fold network that never saw it (the JSON's ``field_network`` says, per scene,
which network ran and whether it saw the scene).  The three agoro_naip_fields scenes are *not*
in --shared: the committed region classifier was trained on them (give them with --image to
see in-sample numbers).  ``--sample``: the bundled data_samples/*/region.yaml; ``--image PATH
--pixel-size M`` (repeatable): any image.

Prints a table per scene and the scene-weighted table; the last line is one JSON object
``{"psnr": {row: v}, "ms_ssim": {...}, "row_direction_agreement": {...}, "tree_metric": {...},
"field_texture_ratio": {row: {crop: v}}, "field_ms_ssim": {row: {crop: v}},
"per_scene": {scene: {"psnr": {...}, ..., "tiles": n}}, "lpips": null or {...}}``.
``field_texture_ratio`` (issue 21) is, per crop class, the render's mean local standard
deviation inside the class's fields over the image's (1 is ideal; a flat colour gives 0) and
``field_ms_ssim`` the MS-SSIM inside each field, area-weighted over the class
(:func:`farm_pipeline.evaluation.metrics.field_texture_by_class`): pooled over a scene's tiles,
then averaged over the scenes that have the class.

    .venv/bin/python benchmarks/fidelity.py --shared --naip-extra 2 --max-tiles 1
    .venv/bin/python benchmarks/fidelity.py --image scene.png --pixel-size 0.5 --rows ours baseline
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from farm_pipeline.core.errors import FarmSceneError, InputError  # noqa: E402
from farm_pipeline.evaluation import metrics as ev  # noqa: E402
from farm_pipeline.evaluation.variants import ROWS, check_rows  # noqa: E402

METHODS = tuple(ROWS)
METRICS = {"psnr": "psnr", "ms_ssim": "ms_ssim", "row_direction_agreement": "row_direction_agreement",
           "tree_metric": "tree_cover_iou"}
SHARED = ROOT.parent / "shared" / "data"


# ----------------------------------------------------------------------------- scenes


def _slug(stem: str) -> str:
    s = re.sub(r"[^a-z0-9]+", "-", stem.lower()).strip("-")
    return ("img-" + s)[:48].rstrip("-") or "img"


def scene_configs(args) -> list[tuple[object, Path | None, object]]:
    """(RegionConfig, road reference mask path or None, region YAML path or mapping) of every scene."""
    if getattr(args, "naip_extra", None) is not None and args.naip_extra < 0:
        raise InputError("--naip-extra", "must be >= 0")
    from farm_pipeline.core.config import load_region, region_from_dict

    out = []
    if args.sample:
        for p in sorted((ROOT / "data_samples").glob("*/region.yaml")):
            out.append((load_region(p), None, p))
    for p in getattr(args, "region", None) or []:
        out.append((load_region(p), None, Path(p)))
    images = list(args.image or [])
    sizes = list(args.pixel_size or [])
    if args.shared:
        if not SHARED.is_dir():
            raise InputError(SHARED, "shared data folder not found (needed by --shared)")
        for p in sorted((SHARED / "deepglobe_road").glob("*_sat.jpg")):
            images.append(str(p))
            sizes.append(0.5)
        extra = sorted((SHARED / "agoro_naip_fields_extra").glob("*.png"))
        for p in extra[: args.naip_extra] if args.naip_extra is not None else extra:
            images.append(str(p))
            sizes.append(1.0)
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
        out.append((cfg, mask if mask.is_file() and mask != path else None, data))
    # the same image twice (the bundled NAIP sample is one of the shared scenes) counts once
    import hashlib

    seen, unique = {}, []
    for cfg, mask, src in out:
        h = hashlib.sha1(Path(cfg.imagery_path).read_bytes()).hexdigest()
        if h in seen:
            print(f"{cfg.name}: same image as {seen[h]}, skipped", file=sys.stderr)
            continue
        seen[h] = cfg.name
        unique.append((cfg, mask, src))
    return unique


def field_model_for(image: Path, cv_model_dir: Path | None, k: int) -> tuple[Path | None, str]:
    """(field network file or None for the shipped one, what it saw) for the scene of ``image``.

    With ``cv_model_dir``, a labelled NAIP scene gets the fold network that never saw it
    (``fieldnet_train.held_out_model``). Otherwise the shipped network is used, and the note
    says whether it was trained on this very scene (its recorded training scenes), so an
    in-sample figure is never reported as held out.
    """
    from assets.definitions import RESOURCES
    from farm_pipeline.segmentation import fieldnet_train

    if cv_model_dir is not None and SHARED.is_dir():
        p = fieldnet_train.held_out_model(cv_model_dir, image.stem, SHARED, k)
        if p is not None:
            return p, f"held out ({p.name}, not trained on this scene)"
    fm = RESOURCES["models"].field_model()  # what the product uses ($FARM_FIELD_MODEL or the shipped file)
    if fm is None:
        return None, "none (classical proposer)"
    seen = json.loads(fm.info.get("scenes", "[]"))
    if image.stem in seen:
        print(f"warning: {image.name}: the shipped field network was trained on this scene (in-sample "
              f"segmentation); give --cv-model-dir for a held-out figure", file=sys.stderr)
        return None, f"{Path(fm.path).name} (IN-SAMPLE: trained on this scene)"
    return None, f"{Path(fm.path).name} (not trained on this scene)"


# ----------------------------------------------------------------------------- one tile


def _region_yaml(src, folder: Path) -> Path:
    """The region config as a YAML file (the RegionCatalog resource reads files)."""
    import yaml

    if isinstance(src, (str, Path)):
        return Path(src)
    folder.mkdir(parents=True, exist_ok=True)
    p = folder / f"{src['name']}.yaml"
    p.write_text(yaml.safe_dump(dict(src), sort_keys=False))
    return p


class TilePipeline:
    """The Dagster tile pipeline of one region, materialised in process (one artifact root per row)."""

    def __init__(self, region_yaml: Path, work: Path, supersample: int | None = None, field_model: Path | None = None):
        from dagster import DagsterInstance

        from assets.definitions import ASSETS, RESOURCES, TILE_ASSET_KEYS, build_defs
        from assets.partitions import TILES
        from assets.registry import TILE_JOB_NAME
        from resources import FarmArtifactIOManager, RegionCatalog

        self.catalog = RegionCatalog(region_configs=[str(region_yaml)])
        self.instance = DagsterInstance.ephemeral()
        self.keys = self.catalog.tile_keys()
        self.instance.add_dynamic_partitions(TILES, self.keys)
        self.work = Path(work)
        self._assets, self._tile_keys, self._build_defs, self._job = ASSETS, TILE_ASSET_KEYS, build_defs, TILE_JOB_NAME
        self._io, self._base_resources = FarmArtifactIOManager, dict(RESOURCES)
        if field_model is not None:  # a held-out cross-validation network instead of the shipped one
            from resources.models import ModelWeights

            self._base_resources["models"] = ModelWeights(field_model_weights=str(field_model))
        self.render_config = ({"topdown_render": {"config": {"supersample": int(supersample)}}}
                              if supersample else {})

    def root(self, row: str, key: str) -> Path:
        return self.work / key / row

    def _resources(self, root: Path) -> dict:
        return {**self._base_resources, "regions": self.catalog, "io_manager": self._io(root=str(root))}

    def run_ours(self, key: str):
        """``farm_tile_job`` for the tile: the product's artifacts, under ``root('ours', key)``."""
        root = self.root("ours", key)
        job = self._build_defs(**self._resources(root)).get_job_def(self._job)
        res = job.execute_in_process(partition_key=key, instance=self.instance,
                                     run_config={"ops": dict(self.render_config)} if self.render_config else None)
        self._check_method(res, ROWS["ours"])
        return root

    def run_row(self, row: str, key: str):
        """Row ``row`` of Table 2: its changed assets and their downstream on a copy of the ``ours`` root."""
        from dagster import AssetKey, AssetSelection, materialize

        spec = ROWS[row]
        if row == "ours":
            return self.root("ours", key)
        src, root = self.root("ours", key), self.root(row, key)
        if root.exists():
            shutil.rmtree(root)
        shutil.copytree(src, root)
        changed = spec.changed_assets()
        sel = (AssetSelection.assets(*[AssetKey(k) for k in changed]).downstream()
               & AssetSelection.assets(*self._tile_keys)) - AssetSelection.groups("evaluation")
        run_config = spec.run_config()
        run_config.setdefault("ops", {}).update(self.render_config)
        res = materialize(self._assets, selection=sel, partition_key=key, instance=self.instance,
                          resources=self._resources(root), run_config=run_config)
        self._check_method(res, spec)
        return root

    @staticmethod
    def _check_method(res, spec):
        """The vitality method the run reports is the row's (no silent switch)."""
        if not res.success:
            raise RuntimeError(f"the tile pipeline failed for row {spec.label!r}")
        mats = [m for m in res.get_asset_materialization_events()
                if m.asset_key.to_user_string() == "vitality_map"]
        for m in mats:
            got = m.materialization.metadata.get("vitality_method")
            got = getattr(got, "value", got)
            if got != spec.vitality_method:
                raise RuntimeError(f"row {spec.label!r} asked for vitality {spec.vitality_method!r}, the run "
                                   f"reports {got!r}")


def measure_tile(root: Path, key: str, tile, lpips=None, lpips_note=None, road_ref_full=None) -> dict:
    """Table 2 measures of the ``topdown_render`` artifact against ``imagery_tile`` (tile core)."""
    from farm_pipeline.environment.roads import road_mask_from_edges
    from farm_pipeline.io.raster import read_geoparquet, read_geotiff

    img = read_geotiff(root / "imagery_tile" / f"{key}.tif")
    ren = read_geotiff(root / "topdown_render" / f"{key}.tif")
    lm = read_geotiff(root / "layer_masks" / f"{key}.tif")
    rgb = img.rgb()
    render = np.ascontiguousarray(np.moveaxis(ren.data[:3], 0, -1)).astype(np.uint8)
    valid = img.valid if img.valid is not None else np.ones(rgb.shape[:2], bool)
    edges = read_geoparquet(root / "road_edges" / f"{key}.parquet")
    road_pred = road_mask_from_edges(edges, img.transform, rgb.shape[:2])
    road_ref = None
    if road_ref_full is not None:
        w = tile.halo_window
        road_ref = road_ref_full[int(w.row_off):int(w.row_off + w.height), int(w.col_off):int(w.col_off + w.width)]
    m = ev.fidelity_metrics(render, rgb, pixel_size=img.pixel_size, core=tile.core_in_halo, valid=valid,
                            field_ids=lm.band("field_id"), tree_region_ids=lm.band("tree_region_id"),
                            road_pred=road_pred, road_reference=road_ref, lpips=lpips, lpips_note=lpips_note)
    m.pop("row_per_field", None)
    from farm_pipeline.core.croptable import field_crops

    crops = field_crops(read_geoparquet(root / "tile_fields" / f"{key}.parquet"))
    core = tile.core_in_halo
    m["field_texture"] = ev.field_texture_by_class(render[core], rgb[core], lm.band("field_id")[core], crops,
                                                   img.pixel_size, valid=valid[core])
    m["instances"] = int(len(read_geoparquet(root / "crop_instances" / f"{key}.parquet"))
                         + len(read_geoparquet(root / "tree_points" / f"{key}.parquet")))
    m["_render_core"] = render[tile.core_in_halo]
    m["_image_core"] = rgb[tile.core_in_halo]
    return m


def run_tile(pipe: TilePipeline, key: str, tile, rows, lpips=None, lpips_note=None, road_ref_full=None,
             save_dir: Path | None = None, keep_artifacts: bool = False) -> dict:
    """Every row asked for on one tile: {row: metrics dict} plus 'seconds' per row."""
    out: dict = {"seconds": {}}
    t0 = time.perf_counter()
    pipe.run_ours(key)
    out["seconds"]["ours"] = round(time.perf_counter() - t0, 1)
    for row in rows:
        t0 = time.perf_counter()
        root = pipe.run_row(row, key)
        m = measure_tile(root, key, tile, lpips, lpips_note, road_ref_full)
        if row != "ours":
            out["seconds"][row] = round(time.perf_counter() - t0, 1)
        r, im = m.pop("_render_core"), m.pop("_image_core")
        if save_dir is not None:
            _save_preview(save_dir / f"{key}_{row}.png", r)
            _save_preview(save_dir / f"{key}_image.png", im)
        if row != "ours" and not keep_artifacts:
            shutil.rmtree(root, ignore_errors=True)
        out[row] = m
    return out


def _save_preview(path: Path, rgb):
    import cv2

    path.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(path), cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2BGR))


# ----------------------------------------------------------------------------- table


def _mean(vals):
    v = [float(x) for x in vals if x is not None and np.isfinite(float(x))]
    return float(np.mean(v)) if v else None


KEYS = ("psnr", "ms_ssim", "ssim", "lpips", "row_direction_agreement", "row_direction_mean_cos", "tree_cover_iou",
        "road_f1", "instances")


_POOLED = ("render_std", "image_std", "pixels", "ms_ssim_area", "ms_ssim_pixels", "fields")


def _pool_texture(per_tile_tex: list[dict]) -> dict:
    """Per crop class: the field-texture sums of a scene's tiles pooled, ratio and MS-SSIM of the pool."""
    pooled: dict = {}
    for tex in per_tile_tex:
        for crop, d in (tex or {}).items():
            p = pooled.setdefault(crop, {k: 0 for k in _POOLED})
            for k in _POOLED:
                p[k] += d[k]
    return {c: ev.finish_field_texture(p) for c, p in sorted(pooled.items())}


def aggregate(per_tile: list[dict], rows=METHODS) -> dict:
    """Mean over the tiles of a scene of every measure of every row (field texture: pooled per class)."""
    out = {}
    for m in rows:
        if not any(m in t for t in per_tile):
            continue
        out[m] = {k: _mean([t[m].get(k) for t in per_tile if m in t]) for k in KEYS}
        out[m]["field_texture"] = _pool_texture([t[m].get("field_texture") for t in per_tile if m in t])
    return out


def _class_means(blocks: list[dict], key: str) -> dict:
    """Mean over scenes of a per-class value (each scene counts once per class it has)."""
    classes = sorted({c for b in blocks for c in (b or {})})
    return {c: _mean([b[c].get(key) for b in blocks if b and c in b]) for c in classes}


def scene_weighted(per_scene: dict[str, dict], rows=METHODS) -> dict:
    """Mean over scenes of the per-scene means (each scene counts once, however many tiles it has)."""
    out = {}
    for m in rows:
        if not any(m in a for a in per_scene.values()):
            continue
        out[m] = {k: _mean([a[m].get(k) for a in per_scene.values() if m in a]) for k in KEYS}
        tex = [a[m].get("field_texture") for a in per_scene.values() if m in a]
        out[m]["field_texture"] = {c: {"field_texture_ratio": r, "field_ms_ssim": s} for (c, r), s in zip(
            _class_means(tex, "field_texture_ratio").items(), _class_means(tex, "field_ms_ssim").values())}
    return out


def table_json(agg: dict, per_scene: dict[str, dict], tiles: dict[str, int], with_lpips: bool) -> dict:
    """The last line of the benchmark: scene-weighted measures per row, per scene, LPIPS or null."""
    def block(a):
        return {name: {m: a[m][k] for m in a} for name, k in METRICS.items()}

    def texture(a, key):
        return {m: {c: d.get(key) for c, d in a[m].get("field_texture", {}).items()} for m in a}

    out = block(agg)
    out["field_texture_ratio"] = texture(agg, "field_texture_ratio")
    out["field_ms_ssim"] = texture(agg, "field_ms_ssim")
    out["per_scene"] = {s: {**block(a), "field_texture_ratio": texture(a, "field_texture_ratio"),
                            "field_ms_ssim": texture(a, "field_ms_ssim"), "tiles": tiles.get(s, 0)}
                        for s, a in per_scene.items()}
    out["lpips"] = {m: agg[m]["lpips"] for m in agg} if with_lpips else None
    return out


def _fmt(v, nd=3):
    return "n/a" if v is None else f"{v:.{nd}f}"


def print_table(agg: dict, title: str):
    print(f"\n{title}")
    print(f"{'Row':<34}{'PSNR↑':>9}{'MS-SSIM↑':>10}{'LPIPS↓':>9}{'RowDir↑':>9}{'|cos|↑':>8}{'TreeIoU↑':>10}"
          f"{'RoadF1↑':>9}{'inst.':>10}")
    for m, r in agg.items():
        print(f"{ROWS[m].label + ' [' + m + ']':<34}{_fmt(r['psnr']):>9}{_fmt(r['ms_ssim'], 4):>10}"
              f"{_fmt(r['lpips'], 4):>9}{_fmt(r['row_direction_agreement']):>9}{_fmt(r['row_direction_mean_cos']):>8}"
              f"{_fmt(r['tree_cover_iou']):>10}{_fmt(r['road_f1']):>9}{_fmt(r['instances'], 0):>10}", flush=True)
    classes = sorted({c for r in agg.values() for c in r.get("field_texture", {})})
    if classes:
        print(f"{'field texture ratio / field MS-SSIM':<34}" + "".join(f"{c[:16]:>18}" for c in classes))
        for m, r in agg.items():
            t = r.get("field_texture", {})
            print(f"{ROWS[m].label + ' [' + m + ']':<34}" + "".join(
                f"{_fmt(t.get(c, {}).get('field_texture_ratio')) + ' / ' + _fmt(t.get(c, {}).get('field_ms_ssim')):>18}"
                for c in classes), flush=True)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sample", action="store_true", help="the bundled data_samples regions (default)")
    ap.add_argument("--shared", action="store_true", help="the shared DeepGlobe and held-out NAIP scenes")
    ap.add_argument("--naip-extra", type=int, default=None,
                    help="with --shared: only the first N scenes of agoro_naip_fields_extra (default: all)")
    ap.add_argument("--no-deepglobe", action="store_true", help="with --shared: leave the DeepGlobe scenes out")
    ap.add_argument("--region", action="append", help="a region YAML (repeatable)")
    ap.add_argument("--image", action="append", help="any image (PNG/JPEG/GeoTIFF); repeatable")
    ap.add_argument("--pixel-size", action="append", type=float, help="metres per pixel of --image")
    ap.add_argument("--rows", nargs="+", default=list(METHODS), help=f"Table 2 rows (default: all of {METHODS})")
    ap.add_argument("--max-tiles", type=int, default=0, help="at most this many tiles per scene (0: all)")
    ap.add_argument("--tile-size-m", type=float, default=512.0)
    ap.add_argument("--halo-m", type=float, default=32.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--supersample", type=int, default=None,
                    help="render supersampling (1-4) of every row (default: the topdown_render asset's)")
    ap.add_argument("--work", type=Path, default=None, help="artifact roots here (default: a temporary folder)")
    ap.add_argument("--previews", type=Path, default=None, help="write renders and image cores here (PNG)")
    ap.add_argument("--cv-model-dir", type=Path, default=None,
                    help="segment each labelled NAIP scene with the cross-validation fold network that never saw "
                         "it (fold<k>of<K>.pt, as benchmarks/segmentation.py --cv K --cv-model-dir writes them); "
                         "other scenes use the shipped network")
    ap.add_argument("--cv", type=int, default=5, help="number of folds of --cv-model-dir (default 5)")
    args = ap.parse_args(argv)
    if not (args.sample or args.shared or args.image or args.region):
        args.sample = True
    try:
        rows = check_rows(args.rows)
        scenes = scene_configs(args)
    except FarmSceneError as exc:
        print(f"fidelity benchmark: {exc}", file=sys.stderr)
        return 2
    if args.shared and args.no_deepglobe:
        scenes = [s for s in scenes if "deepglobe" not in str(s[0].imagery_path)]
    lpips, note = ev.load_lpips()
    print(note)
    work = args.work or Path(tempfile.mkdtemp(prefix="farm-table2-"))
    per_scene, tiles_of, provenance = {}, {}, {}
    try:
        for cfg, mask_path, src in scenes:
            model, provenance[cfg.name] = field_model_for(Path(cfg.imagery_path), args.cv_model_dir, args.cv)
            print(f"{cfg.name}: field network: {provenance[cfg.name]}", flush=True)
            pipe = TilePipeline(_region_yaml(src, work / "regions"), work / cfg.name, args.supersample, model)
            ref = None
            if mask_path is not None:
                import cv2

                m = cv2.imread(str(mask_path), cv2.IMREAD_GRAYSCALE)
                ref = m > 127 if m is not None else None
            keys = pipe.keys[: args.max_tiles] if args.max_tiles else pipe.keys
            scene_tiles = []
            for key in keys:
                t0 = time.perf_counter()
                tile = pipe.catalog.tile(key)[1]
                r = run_tile(pipe, key, tile, rows, lpips, note, ref, save_dir=args.previews,
                             keep_artifacts=args.work is not None)
                print(f"{key}: {time.perf_counter() - t0:.1f} s  " + "  ".join(
                    f"{m}={_fmt(r[m]['psnr'], 2)}dB/{_fmt(r[m]['ms_ssim'], 4)}" for m in rows), flush=True)
                print(f"  seconds: {json.dumps(r['seconds'])}", flush=True)
                scene_tiles.append(r)
            per_scene[cfg.name] = aggregate(scene_tiles, rows)
            tiles_of[cfg.name] = len(scene_tiles)
            print_table(per_scene[cfg.name], f"scene {cfg.name} ({len(scene_tiles)} tiles)")
    except Exception as exc:  # noqa: BLE001 - a failed row is never replaced by another method
        print(f"fidelity benchmark failed: {type(exc).__name__}: {exc}", file=sys.stderr)
        return 1
    finally:
        if args.work is None:
            shutil.rmtree(work, ignore_errors=True)
    if not per_scene:
        print("no scene to evaluate", file=sys.stderr)
        return 2
    agg = scene_weighted(per_scene, rows)
    print_table(agg, f"Table 2 (scene-weighted mean over {len(per_scene)} scenes, {sum(tiles_of.values())} tiles)")
    out = table_json(agg, per_scene, tiles_of, lpips is not None)
    out["field_network"] = provenance
    print(json.dumps(out, allow_nan=False, default=lambda o: None))
    return 0


if __name__ == "__main__":
    sys.exit(main())
