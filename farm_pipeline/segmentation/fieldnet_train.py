"""Training recipe of the field network (:mod:`farm_pipeline.segmentation.fieldnet`).

    python -m farm_pipeline.segmentation.fieldnet_train \\
        --data ../shared/data --out farm_pipeline/data/models/field_net.pt

trains on every labelled NAIP scene under ``--data`` (``agoro_naip_fields*/`` with their
VGG ``annotations_subset.json``) plus synthetic farms (:mod:`farm_pipeline.synth.farm`,
exact truth), with a fixed seed and a fixed number of steps (:class:`Recipe`), on the CPU.
``benchmarks/segmentation.py --cv K`` calls :func:`train` with the same recipe on the
training folds of a leave-scenes-out split.

Labels and "unknown"
--------------------
The NAIP labels are partial: not every field is drawn. Per pixel of a real scene:

* inside a labelled polygon: extent 1, boundary 0 (1 within :data:`BOUNDARY_M` of its
  outline), distance = distance to the outline; full weight — this is what teaches the
  network that moisture and tillage patterns *inside* a field are not boundaries;
* within :data:`BOUNDARY_M` outside a polygon's outline: boundary 1 (full weight);
* elsewhere: **unknown**. The boundary and distance losses ignore it; the extent loss sees
  it only through a weak prior (weight :attr:`Recipe.unlabelled_weight`, target 0), the
  usual positive-unlabelled treatment: appearances that occur inside labelled fields are
  learnt as field from the full-weight positives whatever the unlabelled pixels say,
  while woods, towns and water, which never occur inside a polygon, are pushed to "not
  field". Synthetic farms have exact truth everywhere (full weight).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import cv2
import numpy as np
import torch
from scipy import ndimage as ndi

from farm_pipeline.io.raster import read_rgb
from farm_pipeline.segmentation import fieldnet as fn

UNKNOWN = 0
KNOWN_NOT_FIELD = -1
OUTSIDE = -2


@dataclass(frozen=True)
class Recipe:
    """The committed training recipe (every CV fold uses the same)."""

    steps: int = 1200
    batch: int = 8
    crop: int = 128                 # working pixels (256 m at 2 m)
    lr: float = 3e-3
    weight_decay: float = 1e-4
    unlabelled_weight: float = 0.25
    boundary_pos_weight: float = 3.0
    synthetic_scenes: int = 6
    synthetic_size_m: float = 512.0
    seed: int = 0
    threads: int = 1                # one thread: results do not depend on the core count, and
                                    # K folds train side by side (benchmarks/segmentation.py --jobs)


# ----------------------------------------------------------------------------- data


@dataclass
class Scene:
    name: str
    rgb: np.ndarray      # float32 (h, w, 3) at the working resolution
    ids: np.ndarray      # int32: >0 polygon / field id, 0 unknown, -1 known not field
    pixel_size: float    # source pixel size (m)


def labelled_naip_scenes(data_root: str | Path) -> list[tuple[str, Path, list[np.ndarray]]]:
    """``[(stem, image path, [polygon (K, 2) int32 (col, row)])]`` of every labelled NAIP scene."""
    from farm_pipeline.segmentation.classifier import field_polygons_from_vgg

    out = []
    root = Path(data_root)
    for d in sorted(root.glob("agoro_naip_fields*")):
        ann_p = d / "annotations_subset.json"
        if not ann_p.is_file():
            continue
        ann = json.loads(ann_p.read_text())
        for key in sorted(ann):
            e = ann[key]
            img = d / e.get("filename", key + ".png")
            if img.is_file():
                out.append((img.stem, img, field_polygons_from_vgg(e)))
    return out


def cv_folds(names: list[str], k: int, seed: int = 0) -> dict[str, int]:
    """Fold of each scene for leave-scenes-out cross-validation: a fixed shuffle of the sorted
    names, dealt round-robin (``benchmarks/segmentation.py --cv K`` trains fold ``k``'s network
    on every scene whose fold is not ``k`` and saves it as ``fold{k}of{K}.pt``)."""
    order = sorted(names)
    perm = np.random.default_rng(seed).permutation(len(order))
    return {order[j]: i % k for i, j in enumerate(perm)}


def held_out_model(cv_model_dir: str | Path, scene: str, data_root: str | Path, k: int = 5) -> Path | None:
    """The cross-validation fold network of ``cv_model_dir`` that never saw ``scene`` (an image
    stem of the labelled NAIP scenes under ``data_root``), or None when ``scene`` is not one of them.

    Raises ``InputError`` when the fold file is missing or was trained on ``scene`` after all
    (its recorded training scenes), so a benchmark never reports in-sample figures as held out.
    """
    from farm_pipeline.core.errors import InputError

    from .fieldnet import load_field_model

    names = [n for n, _, _ in labelled_naip_scenes(data_root)]
    if scene not in names:
        return None
    fold = cv_folds(names, k)[scene]
    path = Path(cv_model_dir) / f"fold{fold}of{k}.pt"
    if not path.is_file():
        raise InputError(path, f"no fold model for {scene} (fold {fold} of {k}); train it with "
                               f"benchmarks/segmentation.py --cv {k} --cv-model-dir {cv_model_dir}")
    seen = json.loads(load_field_model(path).info.get("scenes", "[]"))
    if scene in seen:
        raise InputError(path, f"was trained on {scene}: not a held-out model for it")
    return path


def polygon_ids(shape: tuple[int, int], polygons: list[np.ndarray], scale: float = 1.0) -> np.ndarray:
    """Rasterise polygons (pixel coords of the source grid) onto a grid ``scale`` times coarser."""
    ids = np.zeros(shape, np.int32)
    shift = 4
    for j, p in enumerate(polygons):
        q = np.round(np.asarray(p, np.float64) / scale * (1 << shift)).astype(np.int32)
        cv2.fillPoly(ids, [q], j + 1, lineType=cv2.LINE_8, shift=shift)
    return ids


def naip_scene(name: str, path: Path, polygons: list[np.ndarray], pixel_size: float = 1.0) -> Scene:
    rgb = read_rgb(path)
    xw, _, scale = fn.to_work(rgb, None, pixel_size)
    ids = polygon_ids(xw.shape[:2], polygons, scale)
    return Scene(name, xw, ids, pixel_size)


def synthetic_scene(seed: int, size_m: float) -> Scene:
    from farm_pipeline.synth import farm as synth

    sc = synth.generate_farm(seed=seed, size_m=size_m, pixel_size=0.5)
    xw, _, scale = fn.to_work(sc.rgb, None, 0.5)
    shape = xw.shape[:2]
    fid = cv2.resize(np.asarray(sc.field_id_map, np.int32), (shape[1], shape[0]), interpolation=cv2.INTER_NEAREST)
    ids = np.where(fid > 0, fid, KNOWN_NOT_FIELD).astype(np.int32)
    return Scene(f"synth_{seed}", xw, ids, 0.5)


# ----------------------------------------------------------------------------- targets


def targets(ids: np.ndarray, unlabelled_weight: float):
    """Per-pixel targets and weights of the three heads from an id map (see module doc)."""
    inside = ids > 0
    pad = np.pad(ids, 1, mode="edge")
    edge = np.zeros(ids.shape, bool)
    for dy, dx in ((0, 1), (2, 1), (1, 0), (1, 2)):
        nb = pad[dy:dy + ids.shape[0], dx:dx + ids.shape[1]]
        edge |= (nb != ids) & (inside | (nb > 0)) & (nb != OUTSIDE) & (ids != OUTSIDE)
    d_edge = ndi.distance_transform_edt(~edge) * fn.WORK_PIXEL_SIZE if edge.any() else \
        np.full(ids.shape, 1e6)
    band = d_edge <= fn.BOUNDARY_M
    ext_t = inside.astype(np.float32)
    ext_w = np.where(inside | (ids == KNOWN_NOT_FIELD), 1.0, unlabelled_weight).astype(np.float32)
    bnd_t = band.astype(np.float32)
    bnd_w = (inside | band | (ids == KNOWN_NOT_FIELD)).astype(np.float32)
    dist_t = (np.minimum(d_edge, fn.D_MAX_M) / fn.D_MAX_M).astype(np.float32)
    dist_w = inside.astype(np.float32)
    out = ids == OUTSIDE
    for w in (ext_w, bnd_w, dist_w):
        w[out] = 0.0
    return ext_t, ext_w, bnd_t, bnd_w, dist_t, dist_w


# ----------------------------------------------------------------------------- augmentation


def _augment(scene: Scene, crop: int, rng: np.random.Generator):
    """A random rotated / scaled / flipped / colour-jittered crop and its id map."""
    h, w = scene.ids.shape
    zoom = float(np.exp(rng.uniform(np.log(0.7), np.log(1.4))))   # field size / GSD variation
    ang = float(rng.uniform(0, 360))
    cx = rng.uniform(0, w)
    cy = rng.uniform(0, h)
    M = cv2.getRotationMatrix2D((cx, cy), ang, zoom)
    M[0, 2] += crop / 2 - cx
    M[1, 2] += crop / 2 - cy
    rgb = cv2.warpAffine(scene.rgb, M, (crop, crop), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT)
    ids = cv2.warpAffine(scene.ids, M, (crop, crop), flags=cv2.INTER_NEAREST, borderMode=cv2.BORDER_CONSTANT,
                         borderValue=OUTSIDE)
    valid = cv2.warpAffine(np.ones((h, w), np.uint8), M, (crop, crop), flags=cv2.INTER_NEAREST,
                           borderMode=cv2.BORDER_CONSTANT, borderValue=0) > 0
    if rng.random() < 0.5:
        rgb, ids, valid = rgb[:, ::-1], ids[:, ::-1], valid[:, ::-1]
    # colour / season jitter: per-channel gain and offset, gamma, saturation, blur, noise
    x = rgb / 255.0
    x = np.clip(x, 0, 1) ** float(np.exp(rng.normal(0, 0.25)))
    grey = x.mean(axis=2, keepdims=True)
    x = grey + (x - grey) * float(rng.uniform(0.5, 1.5))
    x = x * rng.uniform(0.8, 1.2, 3) + rng.normal(0, 0.05, 3)
    if rng.random() < 0.3:
        x = cv2.GaussianBlur(x.astype(np.float32), (0, 0), float(rng.uniform(0.5, 1.2)))
    x = x + rng.normal(0, 0.01, x.shape)
    # a tile edge / nodata stripe sometimes, so that the valid channel is learnt
    if rng.random() < 0.15:
        k = int(rng.integers(8, crop // 3))
        sl = [slice(None), slice(None)]
        sl[int(rng.integers(0, 2))] = slice(0, k)
        valid = valid.copy()
        valid[tuple(sl)] = False
    rgb = (np.clip(x, -0.5, 1.5) * 255.0).astype(np.float32)
    ids = np.ascontiguousarray(ids).copy()
    ids[~valid] = OUTSIDE
    return np.ascontiguousarray(rgb), ids, np.ascontiguousarray(valid)


def _batch(scenes: list[Scene], recipe: Recipe, rng: np.random.Generator, probs: np.ndarray):
    xs, ts = [], []
    for _ in range(recipe.batch):
        s = scenes[int(rng.choice(len(scenes), p=probs))]
        rgb, ids, valid = _augment(s, recipe.crop, rng)
        xs.append(fn.input_tensor(rgb, valid))
        ts.append(np.stack(targets(ids, recipe.unlabelled_weight)))
    return torch.from_numpy(np.stack(xs)), torch.from_numpy(np.stack(ts))


# ----------------------------------------------------------------------------- training


def load_training_scenes(naip: list[tuple[str, Path, list[np.ndarray]]], recipe: Recipe) -> list[Scene]:
    scenes = [naip_scene(n, p, polys) for n, p, polys in naip]
    scenes += [synthetic_scene(5000 + i, recipe.synthetic_size_m) for i in range(recipe.synthetic_scenes)]
    return scenes


def train(scenes: list[Scene], recipe: Recipe = Recipe(), log=print) -> tuple[fn.FieldNet, dict]:
    """Train a :class:`~farm_pipeline.segmentation.fieldnet.FieldNet` with ``recipe``."""
    torch.manual_seed(recipe.seed)
    rng = np.random.default_rng(recipe.seed)
    prev_threads = torch.get_num_threads()
    torch.set_num_threads(recipe.threads)
    net = fn.FieldNet()
    opt = torch.optim.AdamW(net.parameters(), lr=recipe.lr, weight_decay=recipe.weight_decay)
    sched = torch.optim.lr_scheduler.OneCycleLR(opt, max_lr=recipe.lr, total_steps=recipe.steps, pct_start=0.1)
    # sample scenes by labelled area so that sparsely labelled scenes are not over-weighted
    area = np.array([max(float((s.ids != UNKNOWN).mean()), 0.1) for s in scenes])
    probs = area / area.sum()
    t0 = time.perf_counter()
    c0 = time.process_time()
    net.train()
    losses = []
    try:
        for step in range(recipe.steps):
            x, t = _batch(scenes, recipe, rng, probs)
            y = net(x)
            ext_t, ext_w, bnd_t, bnd_w, dist_t, dist_w = (t[:, k] for k in range(6))
            l_ext = (torch.nn.functional.binary_cross_entropy_with_logits(y[:, 0], ext_t, reduction="none") * ext_w
                     ).sum() / ext_w.sum().clamp_min(1.0)
            pw = torch.where(bnd_t > 0, recipe.boundary_pos_weight, 1.0)
            l_bnd = (torch.nn.functional.binary_cross_entropy_with_logits(y[:, 1], bnd_t, reduction="none") * bnd_w * pw
                     ).sum() / (bnd_w * pw).sum().clamp_min(1.0)
            l_dist = (torch.nn.functional.smooth_l1_loss(y[:, 2], dist_t, reduction="none", beta=0.1) * dist_w
                      ).sum() / dist_w.sum().clamp_min(1.0)
            loss = l_ext + l_bnd + 2.0 * l_dist
            opt.zero_grad()
            loss.backward()
            opt.step()
            sched.step()
            losses.append(float(loss.detach()))
            if log and (step % 100 == 0 or step == recipe.steps - 1):
                log(f"step {step:5d}  loss {np.mean(losses[-100:]):.4f}  ({time.perf_counter() - t0:.0f} s)")
    finally:
        torch.set_num_threads(prev_threads)
    net.eval()
    info = {
        "recipe": json.dumps(asdict(recipe), sort_keys=True),
        "scenes": json.dumps([s.name for s in scenes]),
        "train_wall_s": round(time.perf_counter() - t0, 1),
        "train_cpu_s": round(time.process_time() - c0, 1),
        "final_loss": round(float(np.mean(losses[-100:])), 5),
        "torch": str(torch.__version__),
    }
    return net, info


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", default=str(Path(__file__).resolve().parents[2].parent / "shared" / "data"),
                    help="folder holding agoro_naip_fields*/ (default ../shared/data)")
    ap.add_argument("--out", default=str(fn.DEFAULT_MODEL_PATH))
    ap.add_argument("--steps", type=int, default=None, help="override Recipe.steps (not the committed recipe)")
    args = ap.parse_args(argv)
    recipe = Recipe() if args.steps is None else Recipe(steps=args.steps)
    naip = labelled_naip_scenes(args.data)
    if not naip:
        sys.exit(f"{args.data}: no agoro_naip_fields*/annotations_subset.json scenes found")
    print(f"{len(naip)} labelled NAIP scenes + {recipe.synthetic_scenes} synthetic farms; recipe {asdict(recipe)}")
    scenes = load_training_scenes(naip, recipe)
    net, info = train(scenes, recipe)
    fn.save_field_model(net, args.out, info)
    print(f"wrote {args.out}: {json.dumps(info)}")


if __name__ == "__main__":
    main()
