"""Write the whole glb of a tile stored as its 3D Tiles contents (``tile_scene/<key>/``).

Usage::

    python -m farm_pipeline.tools.tile_glb artifacts/tile_scene/<key> [OUT.glb]

``tile_scene`` is stored once, as the streamed contents the region tileset references
(``base.glb``, one glb per spatial cell, ``index.json``); this writes the one glb file with all of
them (default ``<key>.glb`` in the current folder) for Blender, a glTF viewer or
``?glb=`` of the bundled viewer.  ``serve_viewer`` serves ``data/tile_scene/<key>.glb`` this way
without writing anything.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from farm_pipeline.core.errors import InputError


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m farm_pipeline.tools.tile_glb", description=__doc__.split("\n\n")[0])
    ap.add_argument("folder", help="a stored tile: artifacts/tile_scene/<key> (holding index.json)")
    ap.add_argument("out", nargs="?", help="output glb (default: <key>.glb here)")
    a = ap.parse_args(argv)
    from farm_pipeline.core.atomic import write_bytes_atomic
    from farm_pipeline.io.tiles3d import CONTENTS_INDEX, tile_glb_from_contents

    folder = Path(a.folder)
    if not (folder / CONTENTS_INDEX).is_file():
        print(f"error: {folder}: no {CONTENTS_INDEX} (not a tile stored as its contents)", file=sys.stderr)
        return 2

    def read(name: str) -> bytes:
        try:
            return (folder / name).read_bytes()
        except FileNotFoundError:
            raise InputError(str(folder / name), f"listed in {CONTENTS_INDEX} but missing") from None

    try:
        data = tile_glb_from_contents(read)
    except InputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    out = Path(a.out or f"{folder.name}.glb")
    write_bytes_atomic(out, data)
    print(f"{out}: {len(data) / 1e6:.2f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
