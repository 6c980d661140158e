"""The region's grass reference colour: one colour per region, so the ground colour does not
step at tile seams (issue 16, point 6).

The grass layer (:func:`farm_pipeline.environment.ground.ground_colour`) projects the
satellite colour offsets ``k * (I(p) - R)`` onto a base colour. With ``R`` the mean colour of
the *tile's* grass pixels, two tiles give the same pixel colours that differ by
``(1 - k) * (R_a - R_b)``: a visible step along the seam. Here ``R`` is a statistic of the
*region*, computed by every tile the same way from region-level input only (the imagery), so
it needs no region-level asset, no phase ordering and no cross-tile dependency: an edit of one
tile still re-runs that tile only, and a new tile gets the same colour as the others.

The statistic is the median colour of the vegetated pixels (green-red vegetation index
``(G - R) / (G + R) > 0.02``, the rule of the field-template matching) over a fixed sample of
``n x n`` windows of ``win_px`` pixels evenly spread over the imagery raster (bounded cost: the
same few hundred kilobytes read for a 1 km² or a 10,000 km² region), read through the tile
reader (:func:`farm_pipeline.io.raster.read_tile_imagery`: same bands, scaling and nodata
rules). It falls back to the median of all valid sampled pixels, then to the default grass
colour.
"""

from __future__ import annotations

import numpy as np

from farm_pipeline.core.config import RegionConfig
from farm_pipeline.core.tiles import TileGrid

__all__ = ["region_grass_colour", "DEFAULT_GRASS"]

DEFAULT_GRASS = (96.0, 118.0, 68.0)
#: rasters up to this many pixels are read in one go (PNG / JPEG imagery has no windowed read)
_WHOLE_PX = 1 << 22


def region_grass_colour(cfg: RegionConfig, grid: TileGrid, n: int = 6, win_px: int = 96,
                        grvi_min: float = 0.02) -> tuple[float, float, float]:
    """The region's grass reference colour ``(r, g, b)`` (module docstring)."""
    from farm_pipeline.core.errors import InputError
    from farm_pipeline.io.raster import read_tile_imagery

    px = grid.pixel_size
    win = max(16, min(win_px, grid.width, grid.height))
    sample = TileGrid(grid.region, grid.width, grid.height, grid.transform, win * px, 0.0)
    cols = sorted({int(round(v)) for v in np.linspace(0, sample.n_cols - 1, min(n, sample.n_cols))})
    rows = sorted({int(round(v)) for v in np.linspace(0, sample.n_rows - 1, min(n, sample.n_rows))})
    whole = None
    if grid.width * grid.height <= _WHOLE_PX:  # small raster (or PNG / JPEG: no windowed read): read once
        side = max(grid.width, grid.height) * px
        try:
            whole = read_tile_imagery(cfg, TileGrid(grid.region, grid.width, grid.height, grid.transform, side,
                                                    0.0).tile(0, 0))
        except InputError:
            return DEFAULT_GRASS
        whole_rgb, whole_ok = whole.rgb(), (whole.valid if whole.valid is not None
                                            else np.ones((grid.height, grid.width), bool))
    pix = []
    for r in rows:
        for c in cols:
            if whole is not None:
                rs, cs = slice(r * win, (r + 1) * win), slice(c * win, (c + 1) * win)
                rgb, ok = whole_rgb[rs, cs].reshape(-1, 3), whole_ok[rs, cs].reshape(-1)
            else:
                try:
                    ras = read_tile_imagery(cfg, sample.tile(c, r))
                except InputError:  # an all-nodata window (a hole in the imagery)
                    continue
                rgb = ras.rgb().reshape(-1, 3)
                ok = ras.valid.reshape(-1) if ras.valid is not None else np.ones(len(rgb), bool)
            pix.append(rgb[ok])
    if not pix or not sum(len(p) for p in pix):
        return DEFAULT_GRASS
    allp = np.concatenate(pix).astype(np.float32)
    grvi = (allp[:, 1] - allp[:, 0]) / np.maximum(allp[:, 1] + allp[:, 0], 1.0)
    veg = allp[grvi > grvi_min]
    use = veg if len(veg) >= 64 else allp
    return tuple(float(round(v, 3)) for v in np.median(use, axis=0))
