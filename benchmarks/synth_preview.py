"""Preview and time the synthetic farm generator (farm_pipeline.synth.farm).

Writes PNGs of a scene and its truth (image, NIR, class map, field ids, row angle,
vitality, DEM, truth vectors drawn over the image) to ``--out`` and prints a timing
table; the last line is one JSON object.

    .venv/bin/python benchmarks/synth_preview.py --size 1024 --pixel 0.5 --seed 7 --out /tmp/synth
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

from farm_pipeline.synth import farm as synth  # noqa: E402
from farm_pipeline.core.geo import world_to_pixel  # noqa: E402


def _colorize_labels(lab: np.ndarray) -> np.ndarray:
    rs = np.random.default_rng(0)
    lut = rs.integers(40, 255, (int(lab.max()) + 1, 3)).astype(np.uint8)
    lut[0] = 0
    return lut[lab]


def _angle_rgb(angle: np.ndarray) -> np.ndarray:
    h = np.nan_to_num(angle / np.pi * 180.0, nan=0.0).astype(np.uint8)  # OpenCV hue 0..179
    hsv = np.stack([h, np.full_like(h, 220), np.where(np.isnan(angle), 0, 230).astype(np.uint8)], -1)
    return cv2.cvtColor(hsv, cv2.COLOR_HSV2RGB)


def render_truth_overlay(scene: synth.SynthScene) -> np.ndarray:
    """The image with field outlines, tree points, road centrelines and junctions drawn on it."""
    img = scene.rgb.copy()
    t = scene.transform
    shift = 3

    def pts(coords):
        c, r = world_to_pixel(t, coords[:, 0], coords[:, 1])
        return np.round(np.c_[c - 0.5, r - 0.5] * (1 << shift)).astype(np.int32).reshape(-1, 1, 2)

    for g in scene.fields.geometry:
        cv2.polylines(img, [pts(np.asarray(g.exterior.coords))], True, (255, 255, 0), 1, cv2.LINE_AA, shift)
    for g in scene.tree_regions.geometry:
        for p in getattr(g, "geoms", [g]):
            cv2.polylines(img, [pts(np.asarray(p.exterior.coords))], True, (0, 255, 255), 1, cv2.LINE_AA, shift)
    for g in scene.roads.geometry:
        cv2.polylines(img, [pts(np.asarray(g.coords))], False, (255, 0, 0), 1, cv2.LINE_AA, shift)
    for p in scene.trees.geometry:
        q = pts(np.array([[p.x, p.y]]))[0, 0]
        cv2.circle(img, tuple(int(v) for v in q), 2 << shift, (255, 0, 255), -1, cv2.LINE_AA, shift)
    for p, k in zip(scene.junctions.geometry, scene.junctions["kind"]):
        q = pts(np.array([[p.x, p.y]]))[0, 0]
        cv2.circle(img, tuple(int(v) for v in q), 6 << shift, (255, 255, 255) if k == "X" else (255, 128, 0), 2,
                   cv2.LINE_AA, shift)
    return img


def crop_gallery(scene: synth.SynthScene, size: int = 120, zoom: int = 3) -> np.ndarray:
    """A 1:zoom close-up of the centre of one field per (crop, row kind), labelled."""
    tiles = []
    f = scene.fields
    for crop in synth.CROPS:
        row = []
        for kind in synth.ROW_KINDS:
            sel = f[(f.crop == crop) & (f.row_kind == kind)]
            tile = np.zeros((size * zoom, size * zoom, 3), np.uint8)
            if len(sel):
                fid = int(sel.field_id.iloc[int(np.argmax(sel.geometry.area.values))])
                rr, cc = np.nonzero(scene.field_id_map == fid)
                r0 = int(np.clip(np.median(rr) - size // 2, 0, scene.shape[0] - size))
                c0 = int(np.clip(np.median(cc) - size // 2, 0, scene.shape[1] - size))
                tile = cv2.resize(scene.rgb[r0:r0 + size, c0:c0 + size], None, fx=zoom, fy=zoom,
                                  interpolation=cv2.INTER_NEAREST)
            tile = np.ascontiguousarray(tile)
            cv2.putText(tile, f"{crop}/{kind}", (4, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255), 1)
            row.append(tile)
        tiles.append(np.concatenate(row, 1))
    return np.concatenate(tiles, 0)


def save_previews(scene: synth.SynthScene, out: Path) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    cm_lut = np.array([[110, 150, 80], [230, 200, 60], [20, 90, 20], [128, 128, 128]], np.uint8)
    dem = scene.dem
    dn = ((dem - dem.min()) / max(float(np.ptp(dem)), 1e-6) * 255).astype(np.uint8)
    imgs = {
        "image": scene.rgb,
        "nir": np.repeat(scene.nir[..., None], 3, -1),
        "class_map": cm_lut[scene.class_map],
        "field_id": _colorize_labels(scene.field_id_map),
        "row_angle": _angle_rgb(scene.row_angle),
        "vitality": np.repeat((scene.vitality * 255).astype(np.uint8)[..., None], 3, -1),
        "dem": cv2.applyColorMap(dn, cv2.COLORMAP_TURBO)[..., ::-1],
        "truth_overlay": render_truth_overlay(scene),
    }
    H, W = scene.rgb.shape[:2]
    c0, r0 = W // 2 - 256, H // 2 - 256
    imgs["image_crop"] = scene.rgb[max(r0, 0):r0 + 512, max(c0, 0):c0 + 512]
    imgs["crop_gallery"] = crop_gallery(scene)
    paths = []
    for k, v in imgs.items():
        p = out / f"synth_{k}.png"
        cv2.imwrite(str(p), np.ascontiguousarray(v[..., ::-1]))
        paths.append(p)
    return paths


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--size", type=float, default=1024.0)
    ap.add_argument("--pixel", type=float, default=0.5)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--out", type=Path, default=Path("/tmp/synth_preview"))
    a = ap.parse_args(argv)
    t0, c0 = time.perf_counter(), time.process_time()
    scene = synth.generate_farm(seed=a.seed, size_m=a.size, pixel_size=a.pixel)
    dt, cpu = time.perf_counter() - t0, time.process_time() - c0
    save_previews(scene, a.out)
    H, W = scene.shape
    res = dict(benchmark="synth_generate", size_m=a.size, pixel_size=a.pixel, pixels=H * W, seconds=round(dt, 3),
               cpu_seconds=round(cpu, 3),
               n_fields=len(scene.fields), n_trees=len(scene.trees), n_tree_regions=len(scene.tree_regions),
               n_roads=len(scene.roads), crops=sorted(set(scene.fields.crop)),
               row_kinds=sorted(set(scene.fields.row_kind)))
    print(f"{'size_m':>8} {'pixel':>6} {'pixels':>10} {'wall_s':>8} {'cpu_s':>8} {'fields':>7} {'trees':>6}")
    print(f"{a.size:8.0f} {a.pixel:6.2f} {H * W:10d} {dt:8.2f} {cpu:8.2f} {len(scene.fields):7d} {len(scene.trees):6d}")
    print(f"previews in {a.out}")
    print(json.dumps(res))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
