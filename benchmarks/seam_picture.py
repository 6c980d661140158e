"""README picture of a tile seam before / after region fields (issue 16): a crop of two
``region_render`` VRTs of ``benchmarks/seams.py`` runs (synthetic region), one above the other,
the seam marked at the left and right edges.

    .venv/bin/python benchmarks/seam_picture.py BEFORE_WORKDIR AFTER_WORKDIR docs/img/seam_before_after.png \
        ["BEFORE LABEL" "AFTER LABEL"]
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np


def crop(workdir: Path, rows: slice, cols: slice) -> np.ndarray:
    import rasterio

    art = Path(workdir) / "art" / "region_render"
    vrt = json.loads((art / "region_render.json").read_text())
    name = next(iter(vrt))
    with rasterio.open(art / vrt[name]["vrt"]) as ds:
        img = ds.read()[:3, rows, cols]
    return np.moveaxis(img, 0, -1).copy()


def main(argv=None):
    import cv2

    a = argv or sys.argv[1:]
    before, after, out = Path(a[0]), Path(a[1]), Path(a[2])
    labels = (a[3], a[4]) if len(a) >= 5 else ("per tile (main)", "region fields")
    # the 256 m synthetic region of benchmarks/seams.py: its horizontal seam (row 128), 64 m either side
    rows, cols, seam_row, scale = slice(64, 192), slice(0, 256), 64, 2
    panels = []
    for wd, label in zip((before, after), labels):
        im = cv2.resize(crop(wd, rows, cols), None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST)
        r = seam_row * scale
        im[r - 1:r + 1, :12] = (255, 0, 0)  # the seam, marked at the edges only
        im[r - 1:r + 1, -12:] = (255, 0, 0)
        cv2.putText(im, label, (8, 24), cv2.FONT_HERSHEY_SIMPLEX, 0.7, (255, 255, 255), 2, cv2.LINE_AA)
        panels.append(im)
    sep = np.full((6, panels[0].shape[1], 3), 255, np.uint8)
    pic = np.concatenate([panels[0], sep, panels[1]], axis=0)
    out.parent.mkdir(parents=True, exist_ok=True)
    cv2.imwrite(str(out), cv2.cvtColor(pic, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_PNG_COMPRESSION, 9])
    print(out, pic.shape)


if __name__ == "__main__":
    main()
