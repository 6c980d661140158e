"""Regenerate the README pictures of the bundled sample (evaluation issue, item 6).

Needs the sample materialised first (``bash scripts/run_sample.sh``). Writes to docs/img/:

* ``sample_input.png``  - the input imagery of a tile's core,
* ``sample_render.png`` - the top-down render of that tile's scene (``topdown_render``),
* ``sample_eye.png``    - an eye-level view of the tile glb (the same renderer with a
  perspective camera, 6 m above the ground at the tile's south edge).

    .venv/bin/python benchmarks/readme_pictures.py [--tile naip_kansas__c000_r000]
"""

import argparse
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tile", default="naip_kansas__c000_r000")
    ap.add_argument("--artifacts", default=str(REPO / "artifacts"))
    ap.add_argument("--out", default=str(REPO / "docs" / "img"))
    a = ap.parse_args()
    import cv2

    from farm_pipeline.io.raster import read_geotiff
    from resources import RegionCatalog

    art, out = Path(a.artifacts), Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    img_p = art / "imagery_tile" / f"{a.tile}.tif"
    ren_p = art / "topdown_render" / f"{a.tile}.tif"
    glb_p = art / "tile_scene" / a.tile / "index.json"  # tile_scene is stored as its 3D Tiles contents
    for p in (img_p, ren_p, glb_p):
        if not p.exists():
            sys.exit(f"{p} is missing: run `bash scripts/run_sample.sh` first")
    _, tile = RegionCatalog().tile(a.tile)
    rs, cs = tile.core_in_halo
    for src, name in ((img_p, "sample_input.png"), (ren_p, "sample_render.png")):
        r = read_geotiff(src)
        rgb = np.moveaxis(r.data[:3], 0, -1)
        if rgb.shape[:2] != (rs.stop - rs.start, cs.stop - cs.start):  # over tile + halo (the render is core only)
            rgb = rgb[rs, cs]
        cv2.imwrite(str(out / name), cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2BGR))
        print(f"wrote {out / name}")
    # eye-level view: the same renderer with a perspective camera, standing at the south edge
    from farm_pipeline.scene.render import perspective_view, render_topdown, scene_buffers

    from farm_pipeline.io.tiles3d import tile_glb_from_contents

    glb = tile_glb_from_contents(lambda name: (glb_p.parent / name).read_bytes())
    sb = scene_buffers(glb)
    x0, y0, x1, y1 = tile.core_bounds
    w, h = x1 - x0, y1 - y0
    zs = [float(m["positions"][:, 1].mean()) for m in sb.meshes if m["instances"] is None]
    ground = float(np.median(zs)) if zs else 0.0
    eye = (0.5 * w, ground + 6.0, -0.02 * h)          # 6 m above the ground, near the south edge
    target = (0.5 * w, ground, -0.35 * h)
    img = render_topdown(glb, tile.core_bounds, (640, 1024), supersample=1, buffers=sb,
                         view_mvp=perspective_view(eye, target, fov_deg=60, aspect=1024 / 640),
                         background=(170, 200, 230))
    cv2.imwrite(str(out / "sample_eye.png"), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
    print(f"wrote {out / 'sample_eye.png'}")


if __name__ == "__main__":
    main()
