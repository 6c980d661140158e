"""Square tiles of a region in the imagery's projected CRS.

A region's imagery is cut into squares of ``tile_size_m`` starting at the raster's
top-left corner.  Each :class:`Tile` knows its core (the part it owns) and its halo (the
core grown by ``halo_m`` and clipped to the raster), as rasterio windows and as bounds.
Objects are computed on tile+halo and kept only where their anchor falls in the core, so
neighbouring tiles agree at seams.

Keys are stable and human readable: ``<region>__c<col>_r<row>`` (col and row zero padded
to three digits), e.g. ``naip_kansas__c001_r000``.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass

import numpy as np
from affine import Affine
from rasterio.windows import Window
from rasterio.windows import transform as window_transform

from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.core.geo import Bounds

__all__ = ["Tile", "TileGrid", "tile_key", "parse_tile_key", "KEY_RE", "MIN_TILE_PX", "DEFAULT_MAX_TILES",
           "max_tiles_limit"]

#: a tile's side must span at least this many pixels (segmentation and terrain need room)
MIN_TILE_PX = 16
#: most tiles a region may have unless its config (``max_tiles``) or ``$FARM_MAX_TILES`` says otherwise:
#: every tile becomes a Dagster partition, and a raster header claiming a huge size must
#: not register millions of them
DEFAULT_MAX_TILES = 100_000

KEY_RE = re.compile(r"^(?P<region>[a-z0-9](?:[a-z0-9-]|_(?!_))*)__c(?P<col>\d{3,})_r(?P<row>\d{3,})\Z")


def max_tiles_limit(configured: int | None = None) -> int:
    """The tile-count bound of a region: its config's ``max_tiles``, else ``$FARM_MAX_TILES``, else 100,000."""
    if configured is not None:
        return int(configured)
    env = os.environ.get("FARM_MAX_TILES", "").strip()
    if env:
        try:
            val = int(env)
        except ValueError:
            val = 0
        if val <= 0:
            raise ConfigError("FARM_MAX_TILES", f"must be a positive integer, got {env!r}")
        return val
    return DEFAULT_MAX_TILES


def tile_key(region: str, col: int, row: int) -> str:
    """Partition key of tile (col, row) of ``region``.

    >>> tile_key("naip", 1, 12)
    'naip__c001_r012'
    """
    if col < 0 or row < 0:
        raise ValueError("tile col and row must be >= 0")
    return f"{region}__c{col:03d}_r{row:03d}"


def parse_tile_key(key: str) -> tuple[str, int, int]:
    """Inverse of :func:`tile_key`.

    Raises
    ------
    InputError
        If ``key`` is not a tile key (this also rejects path traversal such as ``../x``).

    >>> parse_tile_key("naip__c001_r012")
    ('naip', 1, 12)
    """
    m = KEY_RE.match(str(key))
    if not m:
        raise InputError(key, "not a tile key of the form '<region>__c<col>_r<row>'")
    return m["region"], int(m["col"]), int(m["row"])


@dataclass(frozen=True)
class Tile:
    """One tile: its key, core and halo windows, bounds and transforms."""

    region: str
    col: int
    row: int
    window: Window          #: core window in the imagery raster
    halo_window: Window     #: core + halo, clipped to the raster
    raster_transform: Affine

    @property
    def key(self) -> str:
        return tile_key(self.region, self.col, self.row)

    @property
    def transform(self) -> Affine:
        """Transform of the core window's array."""
        return window_transform(self.window, self.raster_transform)

    @property
    def halo_transform(self) -> Affine:
        """Transform of the halo window's array."""
        return window_transform(self.halo_window, self.raster_transform)

    @property
    def pixel_size(self) -> float:
        return float(abs(self.raster_transform.a))

    @staticmethod
    def _bounds(w: Window, t: Affine) -> Bounds:
        x0, y0 = t * (w.col_off, w.row_off)
        x1, y1 = t * (w.col_off + w.width, w.row_off + w.height)
        return Bounds(min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1))

    @property
    def core_bounds(self) -> Bounds:
        """(minx, miny, maxx, maxy) of the core in CRS units."""
        return self._bounds(self.window, self.raster_transform)

    @property
    def halo_bounds(self) -> Bounds:
        return self._bounds(self.halo_window, self.raster_transform)

    @property
    def core_in_halo(self) -> tuple[slice, slice]:
        """(row slice, col slice) selecting the core inside a halo-sized array."""
        r0 = int(self.window.row_off - self.halo_window.row_off)
        c0 = int(self.window.col_off - self.halo_window.col_off)
        return slice(r0, r0 + int(self.window.height)), slice(c0, c0 + int(self.window.width))

    def core_contains(self, x, y) -> np.ndarray:
        """Whether CRS points (x, y) anchor in this tile's core: :meth:`geo.Bounds.contains`
        (``[minx, maxx) x [miny, maxy)``, the one seam convention of every stage)."""
        return self.core_bounds.contains(x, y)

    def as_dict(self) -> dict:
        return {
            "key": self.key,
            "region": self.region,
            "col": self.col,
            "row": self.row,
            "core_bounds": list(self.core_bounds),
            "halo_bounds": list(self.halo_bounds),
            "window": [int(self.window.col_off), int(self.window.row_off), int(self.window.width), int(self.window.height)],
            "halo_window": [
                int(self.halo_window.col_off), int(self.halo_window.row_off),
                int(self.halo_window.width), int(self.halo_window.height),
            ],
        }


@dataclass(frozen=True)
class TileGrid:
    """The tiling of one region's raster.

    Parameters
    ----------
    region : str
        Region name (prefix of every key).
    width, height : int
        Raster size in pixels.
    transform : Affine
        Raster transform; must be north-up (no rotation) with square pixels.
    tile_size_m, halo_m : float
        Tile side and halo in CRS units (metres).
    """

    region: str
    width: int
    height: int
    transform: Affine
    tile_size_m: float
    halo_m: float

    def __post_init__(self):
        t = self.transform
        if t.b != 0 or t.d != 0:
            raise InputError(self.region, "rotated or sheared raster transforms are not supported; warp the imagery north-up first")
        if t.a <= 0 or t.e >= 0:
            raise InputError(self.region, "raster transform must be north-up (positive x step, negative y step)")
        if not math.isclose(abs(t.a), abs(t.e), rel_tol=1e-3):
            raise InputError(self.region, f"pixels must be square, got {abs(t.a)} x {abs(t.e)}")
        if self.width < 1 or self.height < 1:
            raise InputError(self.region, f"raster has no pixels ({self.width} x {self.height})")
        if not (math.isfinite(self.tile_size_m) and math.isfinite(self.halo_m)):
            raise ConfigError(self.region, f"tile_size_m and halo_m must be finite numbers, got {self.tile_size_m} and {self.halo_m}")
        if self.tile_size_m <= 0 or not (0 <= self.halo_m < self.tile_size_m):
            raise ConfigError(self.region, "need tile_size_m > 0 and 0 <= halo_m < tile_size_m")
        if self.tile_size_m < MIN_TILE_PX * abs(t.a) * (1 - 1e-9):
            raise ConfigError(self.region, f"tile_size_m {self.tile_size_m:g} m is {self.tile_size_m / abs(t.a):.3g} px of the "
                                           f"imagery's {abs(t.a):g} m pixels; a tile must span at least {MIN_TILE_PX} px "
                                           f"(tile_size_m >= {MIN_TILE_PX * abs(t.a):g})")

    def check_size(self, max_tiles: int, source: str, config: str | None = None) -> None:
        """Raise :class:`ConfigError` naming ``config`` (or ``source``) when the grid has more than ``max_tiles`` tiles.

        Counted from the header's size only: nothing is decoded and no key is listed.
        """
        n = len(self)
        if n > max_tiles:
            where = config or source
            raise ConfigError(where, f"imagery {source} ({self.width} x {self.height} px of {self.pixel_size:g} m) "
                                     f"gives {n:,} tiles of {self.tile_size_m:g} m ({self.n_cols} x {self.n_rows}), "
                                     f"more than max_tiles = {max_tiles:,}; use a larger tile_size_m, or raise the "
                                     f"limit with `max_tiles: {n}` in the region config or FARM_MAX_TILES={n}")

    @property
    def pixel_size(self) -> float:
        return float(self.transform.a)

    @property
    def tile_px(self) -> int:
        return max(1, int(round(self.tile_size_m / self.pixel_size)))

    @property
    def halo_px(self) -> int:
        return int(round(self.halo_m / self.pixel_size))

    @property
    def n_cols(self) -> int:
        return math.ceil(self.width / self.tile_px)

    @property
    def n_rows(self) -> int:
        return math.ceil(self.height / self.tile_px)

    def __len__(self) -> int:
        return self.n_cols * self.n_rows

    def tile(self, col: int, row: int) -> Tile:
        if not (0 <= col < self.n_cols and 0 <= row < self.n_rows):
            raise InputError(tile_key(self.region, max(col, 0), max(row, 0)),
                             f"tile outside the region grid ({self.n_cols} x {self.n_rows} tiles)")
        s, h = self.tile_px, self.halo_px
        c0, r0 = col * s, row * s
        w = Window(c0, r0, min(s, self.width - c0), min(s, self.height - r0))
        hc0, hr0 = max(0, c0 - h), max(0, r0 - h)
        hc1 = min(self.width, c0 + int(w.width) + h)
        hr1 = min(self.height, r0 + int(w.height) + h)
        hw = Window(hc0, hr0, hc1 - hc0, hr1 - hr0)
        return Tile(self.region, col, row, w, hw, self.transform)

    def tile_for_key(self, key: str) -> Tile:
        region, col, row = parse_tile_key(key)
        if region != self.region:
            raise InputError(key, f"tile key belongs to region {region!r}, not {self.region!r}")
        return self.tile(col, row)

    def keys(self) -> list[str]:
        return [tile_key(self.region, c, r) for r in range(self.n_rows) for c in range(self.n_cols)]

    def tiles(self):
        for r in range(self.n_rows):
            for c in range(self.n_cols):
                yield self.tile(c, r)
