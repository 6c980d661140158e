"""The per-tile facts every stage is handed together: :class:`TileContext`.

A tile's stage runs on arrays over tile+halo that share one grid (the imagery's): the RGB
image, its validity mask, the elevation resampled onto it, their affine transform, CRS and
pixel size; it keeps what anchors in the tile core, and seeds its generators from the
region's seed and the tile key.  Those facts used to travel as ten loose arguments
(``rgb, pixel_size, transform=, crs=, seed=, tile_key=, dem=, valid=, keep_bounds=``) that
every caller restated; a :class:`TileContext` carries them as one immutable value.

The assets build it once per tile from the ingest outputs (``assets.common.tile_context``);
tests and benchmarks build it from plain arrays with the constructor.  Lower-level numeric
helpers keep taking plain arrays.

>>> import numpy as np
>>> from affine import Affine
>>> ctx = TileContext(key="doc__c000_r000", transform=Affine(0.5, 0, 0, 0, -0.5, 8), pixel_size=0.5,
...                   rgb=np.zeros((16, 16, 3), np.uint8), core_bounds=(2.0, 2.0, 6.0, 6.0))
>>> ctx.shape, bool(ctx.core_contains(3.0, 3.0)), bool(ctx.core_contains(7.0, 3.0))
((16, 16), True, False)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from affine import Affine

from farm_pipeline.core.errors import InputError
from farm_pipeline.core.geo import Bounds
from farm_pipeline.core.seeding import rng as _rng

__all__ = ["TileContext"]


@dataclass(frozen=True, eq=False)
class TileContext:
    """The facts of one tile's tile+halo grid, shared by its stages.

    Parameters
    ----------
    key : str
        Partition key of the tile (``<region>__c<col>_r<row>``); with ``seed`` it seeds
        every generator: ``seeding.rng(seed, key, stage, ...)``.
    transform : Affine
        Of the tile+halo arrays (pixel -> CRS coordinates).
    pixel_size : float
        Metres per pixel of those arrays.
    crs : optional
        CRS of the arrays (anything geopandas accepts; None for local coordinates).
    seed : int
        The region's global seed.
    rgb : ndarray uint8 (H, W, 3), optional
        The imagery over tile+halo (None for a stage that reads no image).
    valid : ndarray bool (H, W), optional
        Pixels holding data (None: all).
    dem : ndarray float (H, W), optional
        Elevation in metres on the same grid (None: flat, ``z = 0``).
    core_bounds : Bounds or (x0, y0, x1, y1), optional
        The tile core in CRS units: objects are kept where their anchor falls in it
        (:meth:`geo.Bounds.contains`, half-open); None keeps everything.
    halo_bounds : Bounds or (x0, y0, x1, y1), optional
        The tile+halo extent in CRS units.
    """

    key: str
    transform: Affine
    pixel_size: float
    crs: Any = None
    seed: int = 0
    rgb: np.ndarray | None = None
    valid: np.ndarray | None = None
    dem: np.ndarray | None = None
    core_bounds: Bounds | None = None
    halo_bounds: Bounds | None = None

    def __post_init__(self):
        for name in ("core_bounds", "halo_bounds"):
            b = getattr(self, name)
            if b is not None and not isinstance(b, Bounds):
                object.__setattr__(self, name, Bounds(*(float(v) for v in b)))

    @classmethod
    def from_rasters(cls, key: str, *, seed: int = 0, core_bounds=None, halo_bounds=None, imagery=None,
                     elevation=None, grid=None) -> "TileContext":
        """The context of a tile from its rasters (``GeoRaster``-like: ``transform``, ``crs``,
        ``pixel_size``, ``rgb()``, ``valid``, ``data``).

        The grid (transform, CRS, pixel size) is ``grid``'s, else ``imagery``'s; ``rgb`` and
        ``valid`` (all True where the raster has no mask) come from ``imagery``; ``dem`` is
        band 1 of ``elevation`` when it lies on the same grid (same shape), else None.
        """
        ref = grid if grid is not None else imagery
        if ref is None:
            raise InputError(key, "a tile context needs the imagery or a raster on its grid")
        rgb = valid = None
        if imagery is not None:
            rgb = imagery.rgb()
            valid = imagery.valid if imagery.valid is not None else np.ones(rgb.shape[:2], bool)
        shape = tuple(np.shape(ref.data)[1:]) if getattr(ref, "data", None) is not None else None
        dem = None
        if elevation is not None and (shape is None or elevation.data.shape[1:] == shape):
            dem = elevation.data[0]
        return cls(key=key, transform=ref.transform, pixel_size=float(ref.pixel_size), crs=ref.crs, seed=int(seed),
                   rgb=rgb, valid=valid, dem=dem, core_bounds=core_bounds, halo_bounds=halo_bounds)

    @property
    def shape(self) -> tuple[int, int] | None:
        """(H, W) of the tile+halo arrays (of ``rgb``, else ``dem``; None when it holds neither)."""
        for a in (self.rgb, self.valid, self.dem):
            if a is not None:
                return tuple(np.shape(a)[:2])
        return None

    def image(self) -> np.ndarray:
        """``rgb``, or an ``InputError`` naming the tile when the context holds no image."""
        if self.rgb is None:
            raise InputError(self.key or "tile", "this stage needs the tile's image (TileContext.rgb)")
        return self.rgb

    def core_contains(self, x, y) -> np.ndarray:
        """Whether CRS points (x, y) anchor in the core (all True when ``core_bounds`` is None)."""
        if self.core_bounds is None:
            return np.ones(np.broadcast(np.asarray(x), np.asarray(y)).shape, bool)
        return self.core_bounds.contains(x, y)

    @property
    def keep(self):
        """``core_contains``, or None when the context keeps everything (for ``keep=`` callbacks)."""
        return None if self.core_bounds is None else self.core_bounds.contains

    def rng(self, *parts) -> np.random.Generator:
        """``seeding.rng(seed, key, *parts)``: the generator of one stage / object of this tile."""
        return _rng(self.seed, self.key, *parts)

    def replace(self, **changes) -> "TileContext":
        """A copy with ``changes`` (``dataclasses.replace``)."""
        import dataclasses

        return dataclasses.replace(self, **changes)
