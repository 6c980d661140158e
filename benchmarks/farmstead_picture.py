"""Pictures of the farmsteads (issue 21 item 5, an extension beyond the paper).

1. A synthetic farmstead (``generate_farm(farmstead=True)``, seed ``--seed``, not one of the
   tuning seeds 0-2 by default): the image with the true footprints (cyan) and the detected
   ones (red) and the built-up layer (yellow) | the pipeline's scene of the same ground
   (ground colour from the layers, the farmsteads' building models) rendered top-down |
   the same scene seen obliquely.
2. Real NAIP scenes (``--naip``, 1 m RGB PNGs; no building labels exist): crops around what
   the detector found, the image | the outlines found.

    .venv/bin/python benchmarks/farmstead_picture.py --out docs/images/farmsteads

The last line is one JSON object (what was written, the synthetic building IoU).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from farm_pipeline.core.geo import GeoRaster  # noqa: E402
from farm_pipeline.environment import ground as G  # noqa: E402
from farm_pipeline.environment.farmsteads import farmsteads  # noqa: E402
from farm_pipeline.scene.build import build_tile_scene  # noqa: E402
from farm_pipeline.scene.terrain import terrain_mesh  # noqa: E402
from farm_pipeline.segmentation import layers as L  # noqa: E402
from farm_pipeline.segmentation.buildings import detect_buildings  # noqa: E402
from farm_pipeline.synth.farm import CLASS_BUILDING, CLASS_FIELD, CLASS_TREE, CLASS_YARD, generate_farm  # noqa: E402


def _outline(img, mask, colour):
    e = cv2.morphologyEx(mask.astype(np.uint8), cv2.MORPH_GRADIENT, np.ones((3, 3), np.uint8)) > 0
    img[e] = colour


def synthetic(seed: int, out: Path) -> dict:
    s = generate_farm(seed=seed, size_m=512, pixel_size=0.5, farmstead=True)
    if s.farmsteads is None or not (s.farmsteads.kind == "yard").any():
        raise SystemExit(f"seed {seed}: no farmstead site fits")
    b = detect_buildings(s.rgb, s.pixel_size, nir=s.nir)
    tb = s.class_map == CLASS_BUILDING
    iou = float(((b.building_ids > 0) & tb).sum() / max(((b.building_ids > 0) | tb).sum(), 1))
    # layers from the truth classes (fields / trees), the detected built-up layer over them
    cls = np.where(s.class_map == CLASS_FIELD, L.CLASS_FIELD, np.where(s.class_map == CLASS_TREE, L.CLASS_TREE, 0))
    lay = L.layers_from_rasters(cls.astype(np.uint8), np.where(cls == 1, s.field_id_map, 0),
                                (cls == L.CLASS_TREE).astype(np.int32), s.pixel_size)
    lay = L.with_built(lay, b.built, b.building_ids)
    ground = G.ground_colour(s.rgb, lay.class_map, s.pixel_size)
    fs = farmsteads(lay.class_map, lay.building_ids, s.rgb, s.transform, s.crs)
    yard = s.farmsteads[s.farmsteads.kind == "yard"].geometry.iloc[0]
    x0, y0, x1, y1 = yard.buffer(25.0).bounds
    x0, y0 = np.floor(x0), np.floor(y0)
    side = float(np.ceil(max(x1 - x0, y1 - y0)))
    bounds = (x0, y0, x0 + side, y0 + side)
    dem = s.dem_raster()
    mesh = terrain_mesh(dem, bounds, grid_step_m=1.0)
    gr = GeoRaster(np.moveaxis(ground, -1, 0).copy(), s.transform, s.crs)
    ts = build_tile_scene(mesh, ground=gr, farmsteads=fs, tile_key="farmstead")
    from farm_pipeline.scene.render import render_topdown

    n = int(side / s.pixel_size)
    top = render_topdown(ts, bounds, (n, n), supersample=2)
    c0, r0 = ~s.transform * (bounds[0], bounds[3])
    c0, r0 = int(round(c0)), int(round(r0))
    img = s.rgb[r0:r0 + n, c0:c0 + n].copy()
    _outline(img, tb[r0:r0 + n, c0:c0 + n], (0, 255, 255))
    _outline(img, (b.building_ids > 0)[r0:r0 + n, c0:c0 + n], (255, 0, 0))
    _outline(img, b.built[r0:r0 + n, c0:c0 + n], (255, 255, 0))
    pic = np.concatenate([img, np.full((n, 4, 3), 255, np.uint8), top[:n, :n, :3]], axis=1)
    path = out / "synthetic_farmstead.jpg"
    cv2.imwrite(str(path), cv2.cvtColor(cv2.resize(pic, None, fx=2, fy=2, interpolation=cv2.INTER_NEAREST),
                                        cv2.COLOR_RGB2BGR), [cv2.IMWRITE_JPEG_QUALITY, 88])
    return {"synthetic_picture": str(path), "seed": seed, "building_iou": iou,
            "buildings_found": int(len(fs[fs.kind == "building"])), "glb_buildings": ts.extras["buildings"]}


def naip(paths, out: Path, crop: int = 160) -> list:
    written = []
    for p in paths:
        bgr = cv2.imread(p, cv2.IMREAD_COLOR)
        if bgr is None:
            raise SystemExit(f"{p}: not a readable image")
        rgb = np.ascontiguousarray(bgr[..., ::-1])
        b = detect_buildings(rgb, 1.0)
        from scipy import ndimage as ndi

        lab, k = ndi.label(b.built)
        if not k:
            continue
        sizes = np.bincount(lab.ravel())[1:]
        tiles, corners = [], []
        for j in np.argsort(-sizes):
            if len(tiles) == 3:
                break
            r, c = ndi.center_of_mass(lab == j + 1)
            r0 = int(np.clip(r - crop / 2, 0, rgb.shape[0] - crop))
            c0 = int(np.clip(c - crop / 2, 0, rgb.shape[1] - crop))
            if any(abs(r0 - a) < crop and abs(c0 - b_) < crop for a, b_ in corners):
                continue  # overlaps a crop already shown
            corners.append((r0, c0))
            a = rgb[r0:r0 + crop, c0:c0 + crop].copy()
            o = a.copy()
            _outline(o, b.built[r0:r0 + crop, c0:c0 + crop], (255, 255, 0))
            _outline(o, (b.building_ids > 0)[r0:r0 + crop, c0:c0 + crop], (255, 0, 0))
            tiles.append(np.concatenate([a, np.full((crop, 3, 3), 255, np.uint8), o], axis=1))
        pic = np.concatenate([np.pad(t, ((0, 3), (0, 0), (0, 0)), constant_values=255) for t in tiles], axis=0)
        path = out / f"naip_{Path(p).stem.replace('.', '_')}.jpg"
        cv2.imwrite(str(path), cv2.cvtColor(cv2.resize(pic, None, fx=2, fy=2, interpolation=cv2.INTER_NEAREST),
                                            cv2.COLOR_RGB2BGR), [cv2.IMWRITE_JPEG_QUALITY, 88])
        written.append({"picture": str(path), "buildings_found": int(len(np.unique(b.building_ids)) - 1),
                        "built_share": float(b.built.mean())})
    return written


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("--naip", nargs="*", default=[])
    ap.add_argument("--out", default="/tmp/farmsteads")
    a = ap.parse_args(argv)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    res = synthetic(a.seed, out)
    res["naip"] = naip(a.naip, out)
    print(json.dumps(res))


if __name__ == "__main__":
    main()
