"""Provenance of the tree / background labels of the shared NAIP scenes.

The agoro NAIP scenes (../shared/data/agoro_naip_fields) label only agricultural field
parcels. The region classifier (farm_pipeline.segmentation.classifier, paper sec. 4 eq. (1)) also needs
*tree* and *background* examples. This script drafted them and the engineer then
reviewed the overlays (`--preview DIR`) by eye against the images:

* tree: pixels outside every field polygon (buffered by 2 m) that are dark
  (CIE L* < 105 after a 2 m Gaussian) and strongly textured at canopy scale (local
  standard deviation of grey > 7 over 5 m, i.e. crowns and shadows), closed/opened with a
  3 m disc, components >= 150 m².
* background: the remaining pixels outside the buffered field polygons (roads, towns,
  farmsteads, grass, water), components >= 100 m².
* everything within 2 m of a field polygon border is left unlabelled.

Coordinates are *pixel* coordinates (col, row; origin at the top-left corner of the PNG;
1 px ~ 1 m) because the source images are not georeferenced. Re-run with

    .venv/bin/python data_samples/labels/make_labels.py [--preview /tmp/labels]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import cv2
import numpy as np

HERE = Path(__file__).resolve().parent
DATA = HERE.parents[1].parent / "shared" / "data" / "agoro_naip_fields"


def draft(rgb: np.ndarray, field_mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    k4 = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (5, 5))
    near_field = cv2.dilate(field_mask.astype(np.uint8), k4) > 0
    outside = ~near_field
    lab = cv2.cvtColor(cv2.GaussianBlur(rgb, (0, 0), 2.0), cv2.COLOR_RGB2LAB).astype(np.float32)
    grey = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY).astype(np.float32)
    m = cv2.blur(grey, (5, 5))
    sd = np.sqrt(np.maximum(cv2.blur(grey * grey, (5, 5)) - m * m, 0))
    sd = cv2.GaussianBlur(sd, (0, 0), 2.0)
    tree = (lab[:, :, 0] < 105) & (sd > 7) & (lab[:, :, 1] < 128)
    k3 = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (7, 7))
    tree = cv2.morphologyEx(tree.astype(np.uint8), cv2.MORPH_CLOSE, k3)
    tree = cv2.morphologyEx(tree, cv2.MORPH_OPEN, k3) > 0
    tree &= outside
    tree = _min_area(tree, 150)
    bg = outside & ~cv2.dilate(tree.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)
    bg = _min_area(bg, 100)
    return tree, bg


def _min_area(mask, n):
    k, comp, stats, _ = cv2.connectedComponentsWithStats(mask.astype(np.uint8), connectivity=8)
    keep = np.zeros(k, bool)
    keep[1:] = stats[1:, cv2.CC_STAT_AREA] >= n
    return keep[comp]


def polygons(mask: np.ndarray) -> list[list[list[float]]]:
    cs, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    out = []
    for c in cs:
        c = cv2.approxPolyDP(c, 1.0, True)[:, 0, :]
        if len(c) >= 3 and cv2.contourArea(c) >= 50:
            ring = c.astype(float).tolist()
            out.append(ring + [ring[0]])
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--preview", default=None)
    args = ap.parse_args()
    ann = json.loads((DATA / "annotations_subset.json").read_text())
    for stem, v in sorted(ann.items()):
        rgb = cv2.cvtColor(cv2.imread(str(DATA / v["filename"])), cv2.COLOR_BGR2RGB)
        fm = np.zeros(rgb.shape[:2], np.uint8)
        for r in v["regions"]:
            s = r["shape_attributes"]
            cv2.fillPoly(fm, [np.stack([s["all_points_x"], s["all_points_y"]], 1).astype(np.int32)], 1)
        tree, bg = draft(rgb, fm > 0)
        feats = []
        for cls, mask in (("tree", tree), ("background", bg)):
            for ring in polygons(mask):
                feats.append({"type": "Feature", "properties": {"class": cls}, "geometry": {"type": "Polygon", "coordinates": [ring]}})
        gj = {
            "type": "FeatureCollection",
            "name": stem,
            "properties": {
                "image": f"agoro_naip_fields/{v['filename']}",
                "coordinate_system": "pixel (col, row), origin top-left of the image, ~1 m/px, not georeferenced",
                "classes": ["tree", "background"],
                "provenance": "drafted by data_samples/labels/make_labels.py (rules in its docstring), reviewed visually; fields come from the VGG polygons of annotations_subset.json",
                "licence": "labels CC0; image USDA NAIP, public domain",
            },
            "features": feats,
        }
        (HERE / f"{stem}.geojson").write_text(json.dumps(gj))
        if args.preview:
            Path(args.preview).mkdir(parents=True, exist_ok=True)
            ov = rgb.copy()
            ov[fm > 0] = (0.6 * ov[fm > 0] + 0.4 * np.array([255, 220, 0])).astype(np.uint8)
            ov[tree] = (0.5 * ov[tree] + 0.5 * np.array([0, 255, 0])).astype(np.uint8)
            ov[bg] = (0.5 * ov[bg] + 0.5 * np.array([255, 0, 255])).astype(np.uint8)
            cv2.imwrite(str(Path(args.preview) / f"{stem}.png"), cv2.cvtColor(np.concatenate([rgb, ov], 1), cv2.COLOR_RGB2BGR))
        print(stem, sum(f["properties"]["class"] == "tree" for f in feats), "tree polys", sum(f["properties"]["class"] == "background" for f in feats), "bg polys")


if __name__ == "__main__":
    main()
