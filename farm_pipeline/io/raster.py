"""Raster and vector I/O: windowed imagery and DEM reads, atomic GeoTIFF/GeoParquet writes.

Every reader validates its input at the boundary and raises
:class:`~farm_pipeline.core.errors.InputError` naming the file and the problem.  Every writer
writes to a temporary file in the destination folder and renames it into place, so a
crash never leaves a half-written artifact under a final name.
"""

from __future__ import annotations

import functools
import os
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import rasterio
from affine import Affine
from rasterio.crs import CRS
from rasterio.enums import ColorInterp, MaskFlags, Resampling
from rasterio.errors import NotGeoreferencedWarning, RasterioError
from rasterio.warp import reproject, transform_bounds
from rasterio.windows import Window, from_bounds

from farm_pipeline.core.atomic import atomic_path
from farm_pipeline.core.config import RegionConfig
from farm_pipeline.core.errors import InputError
from farm_pipeline.core.geo import LOCAL_METRIC_CRS_WKT, GeoRaster
from farm_pipeline.core.tiles import Tile, TileGrid

__all__ = [
    "ImageryInfo",
    "open_imagery",
    "region_grid",
    "read_tile_imagery",
    "read_tile_elevation",
    "check_elevation",
    "atomic_path",
    "write_geotiff",
    "read_geotiff",
    "write_geoparquet",
    "read_geoparquet",
    "local_crs",
]

DEFAULT_BAND_NAMES = ("red", "green", "blue", "nir")


def local_crs() -> CRS:
    """The local metric CRS given to imagery that carries no georeferencing."""
    return CRS.from_wkt(LOCAL_METRIC_CRS_WKT)


@dataclass(frozen=True)
class ImageryInfo:
    """What the imagery raster is, without its pixels."""

    path: str
    width: int
    height: int
    transform: Affine
    crs: CRS
    dtype: str
    band_indexes: tuple[int, ...]      #: 1-based bands kept (alpha dropped)
    band_names: tuple[str, ...]
    alpha_index: int | None            #: 1-based alpha band used as validity mask
    nodata: float | None
    georeferenced: bool                #: False when transform/CRS came from the config
    alpha_choice: str = ""             #: how a band flagged alpha was taken (mask or data), "" if none
    alpha_as_data: bool = False        #: a band flagged alpha is read as data (so GDAL's mask is not used)


def _open(path: str):
    if "://" not in path and not Path(path).exists():
        raise InputError(path, "file does not exist")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", NotGeoreferencedWarning)
            return rasterio.open(path)
    except RasterioError as exc:
        raise InputError(path, f"cannot be read as a raster (corrupt, truncated or unsupported format): {exc}") from None


@functools.lru_cache(maxsize=64)
def _imagery_info_cached(path: str, mtime: float, pixel_size, origin, crs_text) -> ImageryInfo:
    with _open(path) as src:
        alpha, alpha_choice = _alpha_bands(src)
        bands = tuple(i for i in range(1, src.count + 1) if i not in alpha)
        if len(bands) < 3:
            raise InputError(path, f"imagery needs at least 3 colour bands (R, G, B), found {len(bands)}")
        if src.width < 16 or src.height < 16:
            raise InputError(path, f"raster is too small ({src.width} x {src.height} px; at least 16 x 16 needed)")
        descs = [src.descriptions[i - 1] for i in bands]
        names = tuple(
            (d.lower() if d else (DEFAULT_BAND_NAMES[k] if k < len(DEFAULT_BAND_NAMES) else f"band{k + 1}"))
            for k, d in enumerate(descs)
        )
        t = src.transform
        has_geo = src.crs is not None and not t.is_identity
        if has_geo:
            crs = src.crs
            if crs.is_geographic:
                raise InputError(path, f"imagery CRS {crs.to_string()} is geographic (degrees); reproject it to a projected metric CRS such as UTM")
            if t.b != 0 or t.d != 0:
                raise InputError(path, "imagery has a rotated transform; warp it north-up first")
            if pixel_size is not None and not np.isclose(abs(t.a), pixel_size, rtol=0.01):
                raise InputError(path, f"pixel_size {pixel_size} in the config disagrees with the file's {abs(t.a):.4g} m")
        else:
            if pixel_size is None:
                raise InputError(path, "raster has no CRS and no georeferencing; give pixel_size (metres) in the region config")
            ps = float(pixel_size)
            ox, oy = origin if origin is not None else (0.0, src.height * ps)
            t = Affine(ps, 0.0, ox, 0.0, -ps, oy)
            try:
                crs = CRS.from_user_input(crs_text) if crs_text else local_crs()
            except Exception as exc:
                raise InputError(path, f"crs {crs_text!r} of the region config is not a valid CRS: {exc}") from None
        return ImageryInfo(
            path=path, width=src.width, height=src.height, transform=t, crs=crs,
            dtype=src.dtypes[bands[0] - 1], band_indexes=bands, band_names=names,
            alpha_index=alpha[0] if alpha else None, nodata=src.nodata, georeferenced=has_geo,
            alpha_choice=alpha_choice,
            alpha_as_data=any(ci == ColorInterp.alpha and i + 1 not in alpha for i, ci in enumerate(src.colorinterp)),
        )


#: Full-resolution windows sampled (a grid of n x n windows of px x px) to tell a real alpha band from NIR.
_ALPHA_SAMPLE = (8, 64)


def _is_real_alpha(src, band: int) -> bool:
    """True when ``band`` holds only 0 and the opaque value (255, or the dtype's maximum) with some
    opaque pixels, on a grid of full-resolution windows (never the overviews, whose averaging
    would blur a real alpha's edges)."""
    dtype = np.dtype(src.dtypes[band - 1])
    opaque = {255} | ({int(np.iinfo(dtype).max)} if dtype.kind in "iu" else set())
    n, px = _ALPHA_SAMPLE
    cols = np.unique(np.linspace(0, max(0, src.width - px), n).astype(int))
    rows = np.unique(np.linspace(0, max(0, src.height - px), n).astype(int))
    seen: set = set()
    for r in rows:
        for c in cols:
            a = src.read(band, window=Window(int(c), int(r), min(px, src.width), min(px, src.height)))
            seen.update(np.unique(a).tolist())
            if not seen <= ({0} | opaque):
                return False
    return bool(seen & opaque)


def _alpha_bands(src) -> tuple[list[int], str]:
    """The 1-based bands used as a validity mask, and a sentence saying what was decided.

    A band flagged alpha is a mask if its description says "alpha".  A band flagged alpha
    with a data description ("nir", ...) is data.  Without a description (GDAL and rasterio
    flag band 4 of any 4-band Byte GeoTIFF as alpha by default, RGB+NIR included) it is a
    mask only if it is a real alpha: values 0 and 255 only, checked on a sample of the
    raster; otherwise it is read as a data band (NIR for band 4).
    """
    alpha, notes = [], []
    for i, ci in enumerate(src.colorinterp):
        if ci != ColorInterp.alpha:
            continue
        desc = (src.descriptions[i] or "").strip().lower()
        b = i + 1
        if desc == "alpha":
            alpha.append(b)
            notes.append(f"band {b} described 'alpha': used as the validity mask")
        elif desc:
            notes.append(f"band {b} flagged alpha but described {desc!r}: read as data")
        else:
            try:
                real = _is_real_alpha(src, b)
            except RasterioError as exc:
                raise InputError(src.name, f"failed reading band {b} to tell alpha from NIR (corrupt or truncated?): {exc}") from None
            if real:
                alpha.append(b)
                notes.append(f"band {b} flagged alpha, values only 0/255: used as the validity mask")
            else:
                what = "NIR" if b == 4 else "data"
                notes.append(f"band {b} flagged alpha but holds values other than 0/255: read as {what}, not as a mask")
    return alpha, "; ".join(notes)


def open_imagery(cfg: RegionConfig) -> ImageryInfo:
    """Read the imagery's header (size, CRS, transform, bands) and validate it.

    Raises
    ------
    InputError
        Missing or unreadable file, fewer than 3 bands, geographic or rotated CRS, no
        georeferencing and no ``pixel_size``.
    """
    path = cfg.imagery_path
    try:
        mtime = os.stat(path).st_mtime if "://" not in path else 0.0
    except OSError:
        raise InputError(path, "file does not exist") from None
    return _imagery_info_cached(path, mtime, cfg.pixel_size, cfg.origin, cfg.crs)


def region_grid(cfg: RegionConfig) -> tuple[ImageryInfo, TileGrid]:
    """The imagery header and the tile grid of a region.

    Also checks the region's DEM, if any, once per file version: it must exist, be readable
    and overlap the imagery (see :func:`check_elevation`), so a wrong DEM is refused when the
    tiles are registered, not after most stages of every tile.
    """
    info = open_imagery(cfg)
    check_elevation(cfg, info)
    return info, TileGrid(cfg.name, info.width, info.height, info.transform, cfg.tile_size_m, cfg.halo_m)


def _dem_frame(cfg: RegionConfig, src, imagery_crs: CRS):
    """(DEM CRS, target CRS, DEM transform) used to read the DEM onto the imagery grid."""
    src_crs = src.crs
    no_geo = src_crs is None or src.transform.is_identity
    dst_crs = imagery_crs
    if no_geo or imagery_crs.to_wkt() == local_crs().to_wkt():
        # Without georeferencing on either side the DEM is taken to share the imagery frame.
        src_crs = dst_crs = imagery_crs
        src_transform = src.transform if not no_geo else cfg_transform_like(cfg, src)
    else:
        src_transform = src.transform
    return src_crs, dst_crs, src_transform


def _dem_window(path: str, src, src_crs, dst_crs, src_transform, bounds) -> Window | None:
    """The DEM window (with a 2-pixel pad) covering ``bounds`` of the imagery CRS; None if none."""
    try:
        sb = transform_bounds(dst_crs, src_crs, *bounds, densify_pts=21) if src_crs != dst_crs else bounds
    except Exception as exc:  # pyproj/GDAL errors on impossible CRS pairs
        raise InputError(path, f"cannot reproject DEM from {src_crs} to the imagery CRS: {exc}") from None
    if not np.all(np.isfinite(sb)):
        return None
    win = from_bounds(*sb, transform=src_transform)
    win = win.round_offsets(op="floor").round_lengths(op="ceil")
    pad = 2
    win = Window(win.col_off - pad, win.row_off - pad, win.width + 2 * pad, win.height + 2 * pad)
    try:
        return win.intersection(Window(0, 0, src.width, src.height))
    except Exception:  # rasterio.errors.WindowError: no overlap
        return None


@functools.lru_cache(maxsize=64)
def _check_elevation_cached(name: str, imagery: str, pixel_size, origin, path: str, mtime: float, crs_wkt: str,
                            bounds: tuple) -> None:
    from types import SimpleNamespace

    cfg = SimpleNamespace(name=name, imagery_path=imagery, pixel_size=pixel_size, origin=origin)
    with _open(path) as src:
        src_crs, dst_crs, src_transform = _dem_frame(cfg, src, CRS.from_wkt(crs_wkt))
        if _dem_window(path, src, src_crs, dst_crs, src_transform, bounds) is None:
            db = rasterio.transform.array_bounds(src.height, src.width, src_transform)
            fmt = lambda b: "(" + ", ".join(f"{v:.6g}" for v in b) + ")"  # noqa: E731
            raise InputError(path, f"the DEM overlaps no tile of region '{cfg.name}': DEM bounds "
                                   f"{fmt((db[0], db[1], db[2], db[3]))} in {src_crs.to_string() if src_crs else 'no CRS'}, "
                                   f"imagery {Path(cfg.imagery_path).name} bounds {fmt(bounds)} in "
                                   f"{CRS.from_wkt(crs_wkt).to_string()}; wrong DEM file or wrong CRS?")


def check_elevation(cfg: RegionConfig, info: ImageryInfo | None = None) -> None:
    """Refuse a configured DEM that is missing, unreadable or overlaps no tile of the region.

    A DEM that covers only part of the region is accepted: the tiles it does not cover get
    flat terrain, with a warning (:func:`read_tile_elevation`, the ``elevation_tile`` asset).

    Raises
    ------
    InputError
        Naming the DEM file, the region and both extents.
    """
    path = cfg.elevation_path
    if path is None:
        return
    info = info or open_imagery(cfg)
    try:
        mtime = os.stat(path).st_mtime if "://" not in path else 0.0
    except OSError:
        raise InputError(path, f"file does not exist (the DEM of region '{cfg.name}')") from None
    b = rasterio.transform.array_bounds(info.height, info.width, info.transform)
    origin = tuple(cfg.origin) if cfg.origin is not None else None
    _check_elevation_cached(cfg.name, cfg.imagery_path, cfg.pixel_size, origin, path, mtime, info.crs.to_wkt(),
                            (b[0], b[1], b[2], b[3]))


@functools.lru_cache(maxsize=16)
def _scale_of(path: str, dtype: str, mtime: float, bands: tuple[int, ...]) -> tuple[float, float]:
    """(low, high) of a non-uint8 raster, from a decimated read (never the full raster)."""
    with _open(path) as src:
        f = max(1, int(np.ceil(max(src.width, src.height) / 512)))
        arr = src.read(list(bands), out_shape=(len(bands), max(1, src.height // f), max(1, src.width // f)),
                       masked=True).astype(np.float64)
        vals = arr.compressed()
        vals = vals[np.isfinite(vals)]
        if vals.size == 0:
            return 0.0, 1.0
        lo, hi = np.percentile(vals, [0.2, 99.8])
        return float(lo), float(max(hi, lo + 1e-6))


def read_tile_imagery(cfg: RegionConfig, tile: Tile) -> GeoRaster:
    """Windowed read of a tile's imagery over tile+halo.

    Returns a ``GeoRaster`` of uint8 bands (R, G, B and any extra bands such as NIR) with
    ``valid`` False where the raster has nodata (nodata value, dataset mask, alpha, NaN).
    Non-uint8 rasters are scaled linearly to 0..255 by robust percentiles of the whole
    raster (computed on a decimated read), so all tiles share one scale.

    Raises
    ------
    InputError
        Unreadable or truncated raster, or a tile with no valid pixels.
    """
    info = open_imagery(cfg)
    w = tile.halo_window
    try:
        with _open(info.path) as src:
            data = src.read(list(info.band_indexes), window=w)
            if info.alpha_index is not None:
                valid = src.read(info.alpha_index, window=w) > 0
            elif info.alpha_as_data and MaskFlags.alpha in src.mask_flag_enums[0]:
                # GDAL's dataset mask would be the alpha-flagged band, which is data (NIR) here
                valid = np.ones(data.shape[1:], bool)
                if src.nodata is not None:
                    valid &= ~(data == src.nodata).all(axis=0)
            else:
                valid = src.dataset_mask(window=w) > 0
    except RasterioError as exc:
        raise InputError(info.path, f"failed reading tile {tile.key} (corrupt or truncated raster?): {exc}") from None
    if np.issubdtype(data.dtype, np.floating):
        valid &= np.isfinite(data).all(axis=0)
    if data.dtype != np.uint8:
        lo, hi = _scale_of(info.path, info.dtype, os.stat(info.path).st_mtime if "://" not in info.path else 0.0,
                           info.band_indexes)
        d = np.nan_to_num(data.astype(np.float32), nan=lo)
        data = np.clip((d - lo) * (255.0 / (hi - lo)), 0, 255).round().astype(np.uint8)
    if not valid.any():
        raise InputError(info.path, f"tile {tile.key} holds no valid pixels (all nodata)")
    data = np.where(valid[None], data, 0).astype(np.uint8)
    return GeoRaster(
        data=data, transform=tile.halo_transform, crs=info.crs, nodata=None,
        band_names=info.band_names, valid=valid,
        tags={"tile_key": tile.key, "source": Path(info.path).name,
              **({"alpha_band": info.alpha_choice} if info.alpha_choice else {})},
    )


def read_tile_elevation(cfg: RegionConfig, tile: Tile, imagery_crs: CRS) -> GeoRaster:
    """The region's DEM resampled onto the tile+halo grid (metres, nodata filled).

    The DEM may be in any CRS: only the part covering the tile is read and reprojected
    to the imagery CRS with bilinear resampling.  Holes are filled with the nearest valid
    height.  Without a DEM (or with a DEM that does not cover this tile, e.g. a tile at the
    region's edge) the terrain is flat at 0 m and the raster's ``tags['flat']`` says why
    (the ``elevation_tile`` asset logs it as a warning).

    Raises
    ------
    InputError
        Missing or unreadable DEM file, or a DEM that overlaps no tile of the region
        (:func:`check_elevation`; a wrong file or CRS, never silently flat).
    """
    w = tile.halo_window
    shape = (int(w.height), int(w.width))
    path = cfg.elevation_path

    def flat(reason: str) -> GeoRaster:
        return GeoRaster(np.zeros((1,) + shape, np.float32), tile.halo_transform, imagery_crs,
                         band_names=("elevation",), tags={"flat": reason, "tile_key": tile.key})

    if path is None:
        return flat("no DEM configured for this region: flat terrain at 0 m")
    check_elevation(cfg)  # a DEM that overlaps no tile of the region is an error, not flat terrain
    with _open(path) as src:
        src_crs, dst_crs, src_transform = _dem_frame(cfg, src, imagery_crs)
        win = _dem_window(path, src, src_crs, dst_crs, src_transform, tile.halo_bounds)
        if win is None:
            return flat(f"DEM {Path(path).name} does not cover this tile: flat terrain at 0 m")
        try:
            arr = src.read(1, window=win, masked=True).astype(np.float32)
        except RasterioError as exc:
            raise InputError(path, f"failed reading DEM (corrupt or truncated?): {exc}") from None
        src_nodata = src.nodata
        win_t = rasterio.windows.transform(win, src_transform)
    a = np.ma.filled(arr, np.nan)
    if src_nodata is not None:
        a[np.isclose(a, src_nodata)] = np.nan
    a[~np.isfinite(a) | (np.abs(a) > 1e5)] = np.nan
    if not np.isfinite(a).any():
        return flat(f"DEM {Path(path).name} has only nodata over this tile: flat terrain at 0 m")
    dst = np.full(shape, np.nan, np.float32)
    reproject(a, dst, src_transform=win_t, src_crs=src_crs, dst_transform=tile.halo_transform,
              dst_crs=dst_crs, resampling=Resampling.bilinear, src_nodata=np.nan, dst_nodata=np.nan)
    missing = ~np.isfinite(dst)
    if missing.all():
        return flat(f"DEM {Path(path).name} does not cover this tile: flat terrain at 0 m")
    if missing.any():
        from scipy.ndimage import distance_transform_edt

        idx = distance_transform_edt(missing, return_distances=False, return_indices=True)
        dst = dst[tuple(idx)]
    return GeoRaster(dst[None].astype(np.float32), tile.halo_transform, imagery_crs, band_names=("elevation",),
                     tags={"flat": "", "tile_key": tile.key, "source": Path(path).name,
                           "filled_share": f"{missing.mean():.4f}"})


def cfg_transform_like(cfg: RegionConfig, src) -> Affine:
    """Transform for a non-georeferenced DEM: the region's pixel size and origin."""
    if cfg.pixel_size is None:
        raise InputError(src.name, "DEM has no georeferencing and the region config gives no pixel_size")
    ps = float(cfg.pixel_size)
    ox, oy = cfg.origin if cfg.origin is not None else (0.0, src.height * ps)
    return Affine(ps, 0.0, ox, 0.0, -ps, oy)


def _write_gtiff(raster: GeoRaster, tmp) -> None:
    """Write ``raster`` as a tiled, deflate GeoTIFF at ``tmp`` (not atomic: callers give a private path)."""
    data = raster.data
    bands, h, w = data.shape
    profile = dict(driver="GTiff", width=w, height=h, count=bands, dtype=data.dtype.name,
                   crs=raster.crs, transform=raster.transform, compress="deflate",
                   nodata=raster.nodata, interleave="band" if bands > 4 else "pixel")
    if w >= 256 and h >= 256:
        profile.update(tiled=True, blockxsize=256, blockysize=256)
    if np.issubdtype(data.dtype, np.floating) or data.dtype.itemsize > 1:
        profile["predictor"] = 3 if np.issubdtype(data.dtype, np.floating) else 2
    with rasterio.Env(GDAL_TIFF_INTERNAL_MASK=True):
        with rasterio.open(tmp, "w", **profile) as dst:
            dst.write(data)
            for i, name in enumerate(raster.band_names[:bands]):
                dst.set_band_description(i + 1, name)
            if raster.tags:
                dst.update_tags(**{k: str(v) for k, v in raster.tags.items()})
            if raster.valid is not None:
                dst.write_mask(np.where(raster.valid, 255, 0).astype(np.uint8))


def write_geotiff(raster: GeoRaster, path: str | os.PathLike, cog: bool = False, overviews: bool = False) -> Path:
    """Write a GeoRaster as a tiled, deflate-compressed GeoTIFF (atomic).

    The validity mask (if any) is stored as an internal mask band; band names as band
    descriptions; ``tags`` as dataset tags.  No timestamp is embedded, so equal rasters
    give identical bytes.

    With ``cog`` the file is a Cloud-Optimized GeoTIFF (GDAL's COG driver: 512 px blocks,
    zstd, the floating-point predictor for float data, IFDs and the mask first), which any
    COG reader (QGIS, GDAL's ``/vsicurl/``, titiler) opens in ranges; ``overviews`` adds
    GDAL's automatic overview levels (averaged) to it.
    """
    if cog:
        return _write_cog(raster, path, overviews)
    path = Path(path)
    with atomic_path(path) as tmp:
        _write_gtiff(raster, tmp)
    return path


def _write_cog(raster: GeoRaster, path: str | os.PathLike, overviews: bool) -> Path:
    import uuid

    from rasterio.shutil import copy as rio_copy
    from rasterio.shutil import delete as rio_delete

    path = Path(path)
    floating = np.issubdtype(raster.data.dtype, np.floating)
    src = f"/vsimem/farm-cog-{uuid.uuid4().hex}.tif"  # the COG driver copies from a dataset: one in memory
    try:
        _write_gtiff(raster, src)
        with atomic_path(path) as tmp:  # the one file written to disk, atomically
            with rasterio.Env(GDAL_TIFF_INTERNAL_MASK=True):
                rio_copy(src, tmp, driver="COG", compress="ZSTD", level=15, blocksize=512,
                         predictor="YES" if floating else "NO", bigtiff="IF_SAFER",
                         overviews="AUTO" if overviews else "NONE", overview_resampling="average")
    finally:
        try:
            rio_delete(src)
        except Exception:  # noqa: BLE001 - not written (the error that got us here is the one to see)
            pass
    return path


def read_geotiff(path: str | os.PathLike) -> GeoRaster:
    """Read a GeoTIFF written by :func:`write_geotiff` (or any GeoTIFF) fully."""
    path = str(path)
    with _open(path) as src:
        data = src.read()
        names = tuple(d or f"band{i + 1}" for i, d in enumerate(src.descriptions))
        flags = src.mask_flag_enums[0] if src.count else []
        valid = None
        if any(f.name == "per_dataset" for f in flags):
            valid = src.dataset_mask() > 0
        return GeoRaster(data, src.transform, src.crs, nodata=src.nodata, band_names=names,
                         valid=valid, tags=dict(src.tags()))


def write_geoparquet(gdf, path: str | os.PathLike, row_group_size: int | None = 65536) -> Path:
    """Write a GeoDataFrame (or plain DataFrame) as (Geo)Parquet, atomically."""
    import geopandas as gpd

    path = Path(path)
    with atomic_path(path) as tmp:
        kw = {"row_group_size": row_group_size} if row_group_size else {}
        if isinstance(gdf, gpd.GeoDataFrame):
            if len(gdf) and gdf.geometry.name in gdf and bool((gdf.geom_type == "Point").all()):
                # point layers (plants: ~1M per tile) in the native GeoArrow encoding: reading
                # them back skips the WKB parse of every point (issue 19); GeoParquet 1.1
                kw["geometry_encoding"] = "geoarrow"
            gdf.to_parquet(tmp, index=False, **kw)
        else:
            gdf.to_parquet(tmp, index=False, **kw)
    return path


def read_geoparquet(path: str | os.PathLike):
    """Read a GeoParquet file (plain Parquet gives a pandas DataFrame; a compact plant file,
    :mod:`farm_pipeline.io.plants`, a GeoDataFrame of points)."""
    import geopandas as gpd
    import pandas as pd
    import pyarrow.parquet as pq

    md = pq.read_schema(path).metadata or {}
    from farm_pipeline.io.plants import PLANTS_META_KEY, read_crop_instances

    if PLANTS_META_KEY in md:  # a compact crop_instances file: the same GeoDataFrame as before
        return read_crop_instances(path)
    if b"geo" in md:
        return gpd.read_parquet(path)
    return pd.read_parquet(path)


def read_rgb(path: str | os.PathLike) -> np.ndarray:
    """An 8-bit RGB image file (PNG / JPEG, not georeferenced) as ``(H, W, 3) uint8``.

    Raises
    ------
    InputError
        The file is missing or not an image OpenCV can decode.
    """
    import cv2

    bgr = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if bgr is None:
        raise InputError(path, "cannot read image")
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
