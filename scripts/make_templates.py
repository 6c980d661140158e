"""Cut the six built-in crop templates (paper sec. 5.1, fig. 4) from a synthetic farm.

The templates are square patches of the procedural generator (farm_pipeline.synth.farm), so
they are redistributable. They are cut from scenes (seeds 100, 101, ...) that the field
benchmark does not use, from the interior of a field of each crop (the largest square
inside the field, at most ``SIZE`` pixels, centred on the point farthest from its edge).

Run from the repository root::

    .venv/bin/python scripts/make_templates.py

The patches are written to the package data folder ``farm_pipeline/data/templates/``.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from farm_pipeline.data import data_path
from farm_pipeline.synth.farm import CROPS, generate_farm

SIZE = 128  # pixels (64 m at 0.5 m)
PIXEL_SIZE = 0.5


def main() -> None:
    out = data_path("templates")
    todo = set(CROPS)
    seed = 100
    while todo and seed < 120:
        sc = generate_farm(seed=seed, size_m=512.0, pixel_size=PIXEL_SIZE)
        for _, f in sc.fields.sort_values("field_id").iterrows():
            crop = f["crop"]
            if crop not in todo:
                continue
            m = (sc.field_id_map == f["field_id"]).astype(np.uint8)
            d = cv2.distanceTransform(np.pad(m, 1), cv2.DIST_C, 3)[1:-1, 1:-1]
            if d.max() < SIZE / 2 + 2:
                continue
            r, c = np.unravel_index(int(np.argmax(d)), d.shape)
            h = SIZE // 2
            patch = sc.rgb[r - h : r + h, c - h : c + h]
            cv2.imwrite(str(out / f"{crop}.png"), cv2.cvtColor(patch, cv2.COLOR_RGB2BGR))
            print(f"{crop}: seed {seed} field {f['field_id']} at col {c}, row {r}")
            todo.discard(crop)
        seed += 1
    if todo:
        raise SystemExit(f"no field large enough for: {sorted(todo)}")


if __name__ == "__main__":
    main()
