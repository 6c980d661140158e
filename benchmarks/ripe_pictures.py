"""README pictures of issue 21 (ripe and harvested fields): image | before | after, side by side.

Takes the ``--previews`` folders of two ``benchmarks/fidelity.py`` runs (one at the commit
before, one after) and writes, for every tile both have, one JPEG: the image core, the
render before and the render after, each labelled, at most ``--size`` px a side.

    .venv/bin/python benchmarks/ripe_pictures.py --before PREV_BEFORE --after PREV_AFTER \\
        --out docs/images/ripe [--tile KEY ...]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np


def panel(before: Path, after: Path, key: str, size: int) -> np.ndarray:
    import cv2

    ims = []
    for path, label in ((before / f"{key}_image.png", "image"), (before / f"{key}_ours.png", "before"),
                        (after / f"{key}_ours.png", "after")):
        im = cv2.imread(str(path), cv2.IMREAD_COLOR)
        if im is None:
            raise SystemExit(f"ripe_pictures: {path}: missing or unreadable")
        s = size / max(im.shape[:2])
        im = cv2.resize(im, (round(im.shape[1] * s), round(im.shape[0] * s)), interpolation=cv2.INTER_AREA)
        cv2.putText(im, label, (8, 26), cv2.FONT_HERSHEY_SIMPLEX, 0.8, (0, 0, 0), 4, cv2.LINE_AA)
        cv2.putText(im, label, (8, 26), cv2.FONT_HERSHEY_SIMPLEX, 0.8, (255, 255, 255), 2, cv2.LINE_AA)
        ims.append(im)
    h = min(i.shape[0] for i in ims)
    gap = np.full((h, 4, 3), 255, np.uint8)
    return np.hstack([ims[0][:h], gap, ims[1][:h], gap, ims[2][:h]])


def main(argv=None) -> int:
    import cv2

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--before", type=Path, required=True)
    ap.add_argument("--after", type=Path, required=True)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--tile", action="append", help="tile keys (default: every tile of both folders)")
    ap.add_argument("--size", type=int, default=400)
    a = ap.parse_args(argv)
    keys = a.tile or sorted({p.name[: -len("_ours.png")] for p in a.before.glob("*_ours.png")}
                            & {p.name[: -len("_ours.png")] for p in a.after.glob("*_ours.png")})
    if not keys:
        print("ripe_pictures: no tile in both folders", file=sys.stderr)
        return 2
    a.out.mkdir(parents=True, exist_ok=True)
    for k in keys:
        p = a.out / f"{k.split('__')[0]}.jpg"
        cv2.imwrite(str(p), panel(a.before, a.after, k, a.size), [cv2.IMWRITE_JPEG_QUALITY, 85])
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
