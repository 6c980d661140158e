"""Small georeferencing value types and helpers shared by every stage.

Conventions
-----------
* Images are numpy arrays ``(H, W, C)`` (``rgb`` uint8) or ``(H, W)``; row 0 is north.
* ``transform`` is a rasterio/affine ``Affine`` mapping (col, row) pixel corners to CRS x, y.
  Pixel *centres* are at ``col + 0.5, row + 0.5``.
* Angles of orientation fields are radians in image space, measured from the +col axis
  towards +row (i.e. clockwise on a north-up map), taken mod pi.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple, Sequence

import numpy as np
from affine import Affine
from rasterio.crs import CRS

from farm_pipeline.core.errors import InputError

__all__ = [
    "GeoRaster",
    "pixel_to_world",
    "world_to_pixel",
    "pixel_size_of",
    "Bounds",
    "check_rgb",
    "check_pixel_size",
    "LOCAL_METRIC_CRS_WKT",
]

#: CRS given to images that carry no georeferencing but have an explicit pixel size.
LOCAL_METRIC_CRS_WKT = (
    'LOCAL_CS["farm-scene local metric",LOCAL_DATUM["local",0],UNIT["metre",1],'
    'AXIS["Easting",EAST],AXIS["Northing",NORTH]]'
)


@dataclass(frozen=True)
class GeoRaster:
    """A georeferenced raster held in memory.

    Attributes
    ----------
    data : ndarray
        ``(bands, H, W)`` array.
    transform : Affine
        Pixel-corner transform of ``data``.
    crs : CRS or None
        Coordinate reference system of ``transform``.
    nodata : float or None
        Value marking invalid pixels in ``data`` (if any).
    band_names : tuple of str
        One name per band (e.g. ``("red", "green", "blue", "nir")``).
    valid : ndarray of bool or None
        ``(H, W)`` mask, True where the pixel holds data.
    tags : dict
        Extra metadata written as GeoTIFF tags.
    """

    data: np.ndarray
    transform: Affine
    crs: CRS | None
    nodata: float | None = None
    band_names: tuple[str, ...] = ()
    valid: np.ndarray | None = None
    tags: dict = field(default_factory=dict)

    def __post_init__(self):
        if self.data.ndim != 3:
            raise ValueError(f"GeoRaster.data must be (bands, H, W), got shape {self.data.shape}")

    @property
    def height(self) -> int:
        return int(self.data.shape[1])

    @property
    def width(self) -> int:
        return int(self.data.shape[2])

    @property
    def pixel_size(self) -> float:
        return pixel_size_of(self.transform)

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """(minx, miny, maxx, maxy) in CRS units."""
        xs, ys = pixel_to_world(self.transform, np.array([0, self.width]), np.array([0, self.height]), centre=False)
        return float(min(xs)), float(min(ys)), float(max(xs)), float(max(ys))

    def band(self, name: str) -> np.ndarray:
        return self.data[self.band_names.index(name)]

    def rgb(self) -> np.ndarray:
        """The first three bands as ``(H, W, 3)`` uint8 (contiguous copy)."""
        return np.ascontiguousarray(np.moveaxis(self.data[:3], 0, -1)).astype(np.uint8, copy=False)


def pixel_size_of(transform: Affine) -> float:
    """Ground size of one pixel in CRS units (mean of |a| and |e|)."""
    return float((abs(transform.a) + abs(transform.e)) / 2.0)


def pixel_to_world(transform: Affine, cols, rows, centre: bool = True):
    """Map pixel (col, row) arrays to CRS (x, y) arrays.

    With ``centre=True`` integer indices are taken as pixel centres (adds 0.5).
    """
    c = np.asarray(cols, dtype=np.float64) + (0.5 if centre else 0.0)
    r = np.asarray(rows, dtype=np.float64) + (0.5 if centre else 0.0)
    a, b, xoff, d, e, yoff = transform.a, transform.b, transform.c, transform.d, transform.e, transform.f
    return a * c + b * r + xoff, d * c + e * r + yoff


def world_to_pixel(transform: Affine, xs, ys):
    """Map CRS (x, y) arrays to fractional pixel (col, row) coordinates (corner-based)."""
    inv = ~transform
    x = np.asarray(xs, dtype=np.float64)
    y = np.asarray(ys, dtype=np.float64)
    return inv.a * x + inv.b * y + inv.c, inv.d * x + inv.e * y + inv.f


class Bounds(NamedTuple):
    """An axis-aligned box ``(minx, miny, maxx, maxy)`` in CRS units (a tuple, so it unpacks
    and serialises like the bare 4-tuples it replaces).

    :meth:`contains` is the one convention of the code base for which tile owns a point:
    half-open, ``[minx, maxx) x [miny, maxy)``.  Tiles share their seams, so a point exactly
    on a seam (or a corner) belongs to exactly one of the tiles around it.
    """

    minx: float
    miny: float
    maxx: float
    maxy: float

    def contains(self, x, y) -> np.ndarray:
        """Whether points ``(x, y)`` lie in ``[minx, maxx) x [miny, maxy)`` (NaN: outside)."""
        x = np.asarray(x, dtype=np.float64)
        y = np.asarray(y, dtype=np.float64)
        return (x >= self.minx) & (x < self.maxx) & (y >= self.miny) & (y < self.maxy)


def check_rgb(rgb, name: str = "rgb", *, coerce: bool = False, any_layout: bool = False,
              min_size: int = 1) -> np.ndarray:
    """The one RGB image check: ``rgb`` as a contiguous ``(H, W, 3)`` uint8 array.

    Extra bands (NIR) are dropped.  With ``coerce`` a non-uint8 image is converted (floats in
    ``[0, 1]`` scaled by 255, then clipped to 0..255; NaN -> 0), without it it is an error;
    with ``any_layout`` a band-first ``(3|4, H, W)`` array and a grey ``(H, W)`` image are
    accepted too.

    Raises
    ------
    InputError
        Naming ``name``: wrong shape or dtype, or a side smaller than ``min_size``.
    """
    a = np.asarray(rgb)
    if any_layout and a.ndim == 3 and a.shape[0] in (3, 4) and a.shape[2] not in (3, 4):
        a = np.moveaxis(a[:3], 0, -1)  # (bands, H, W) -> (H, W, 3)
    if any_layout and a.ndim == 2:
        a = np.repeat(a[..., None], 3, axis=2)
    if a.ndim != 3 or a.shape[2] < 3:
        raise InputError(name, f"expected an (H, W, 3) uint8 image, got {a.dtype} {a.shape}")
    if a.dtype != np.uint8:
        if not coerce:
            raise InputError(name, f"expected an (H, W, 3) uint8 image, got {a.dtype} {a.shape}")
        if np.issubdtype(a.dtype, np.floating) and np.nanmax(a) <= 1.0 + 1e-6:
            a = np.clip(np.nan_to_num(a) * 255.0 + 0.5, 0, 255)
        a = np.clip(np.nan_to_num(a), 0, 255).astype(np.uint8)
    if a.shape[0] < min_size or a.shape[1] < min_size:
        raise InputError(name, f"image too small: {a.shape[0]}x{a.shape[1]} (at least {min_size}x{min_size})")
    return np.ascontiguousarray(a[:, :, :3])


def check_pixel_size(pixel_size) -> float:
    """``pixel_size`` as a positive finite float (metres), else an InputError naming it."""
    try:
        ps = float(pixel_size)
    except (TypeError, ValueError):
        raise InputError("pixel_size", f"must be a number of metres, got {pixel_size!r}") from None
    if not np.isfinite(ps) or ps <= 0:
        raise InputError("pixel_size", f"must be a positive number of metres, got {pixel_size!r}")
    return ps
