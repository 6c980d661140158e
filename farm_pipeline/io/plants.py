"""Compact storage of plant instances (the ``crop_instances`` artifact).

A tile holds about 1.4 million plants (0.5 m imagery, 512 m tile). One GeoParquet row per plant
with float64 coordinates, a WKB point and Snappy costs ~52 bytes a plant (71 MB a tile); this
format costs ~6.5 bytes (~9 MB) and loses nothing a consumer uses:

=============  ==========================  ===============================================
column         stored as                   note
=============  ==========================  ===============================================
``x``, ``y``   int32, millimetres          offset from the tile core's lower-left corner
                                           (``origin`` in the file metadata), floored, so a
                                           plant in ``[minx, maxx)`` stays there; delta
                                           encoded (plants come row by row)
``z``          int32, millimetres          absolute height, delta encoded
``vitality``,  float16                     ~3 significant digits (yaw: 0.004 rad)
``yaw``,
``scale``,
``height_m``
``stage``      int8
``field_id``   int32, dictionary
``crop``,      dictionary-encoded strings
``model``,
``tile``
=============  ==========================  ===============================================

No geometry column is stored: :func:`read_crop_instances` rebuilds the Point geometry from
``x`` / ``y`` and gives the same GeoDataFrame (float64 coordinates, :data:`PLANT_COLUMNS`
+ ``tile``) that :func:`farm_pipeline.fields.placement.plants_to_geodataframe` made. The file
is zstd-compressed Parquet with the CRS and origin in its schema metadata (key
``farm:plants``); ``pandas.read_parquet`` also reads it (integer millimetres, no geometry).
Writes are atomic and byte-deterministic.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from farm_pipeline.core.atomic import atomic_path

__all__ = ["PlantInstances", "PLANTS_META_KEY", "write_crop_instances", "read_crop_instances", "is_plants_file"]

#: schema-metadata key that marks a compact plant file
PLANTS_META_KEY = b"farm:plants"
_FORMAT_VERSION = 1
_MM = 1000.0
_HALF = ("vitality", "yaw", "scale", "height_m")
_STRINGS = ("crop", "model", "tile")
_ORDER = ("field_id", "crop", "model", "stage", "vitality", "yaw", "scale", "height_m", "x", "y", "z", "tile")


@dataclass(frozen=True)
class PlantInstances:
    """Plant instances of one tile, to be stored compactly by the IO manager.

    ``frame`` has the plant columns (``x``, ``y``, ``z`` in the CRS's metres; a geometry
    column, if any, is ignored); ``origin`` is the tile core's lower-left corner.
    """

    frame: pd.DataFrame
    crs: object
    origin: tuple[float, float]


def _crs_text(crs) -> str | None:
    if crs is None:
        return None
    from pyproj import CRS

    return CRS.from_user_input(crs).to_wkt()


def write_crop_instances(plants: PlantInstances, path: str | os.PathLike, row_group_size: int = 262144) -> Path:
    """Write ``plants`` to ``path`` in the compact format (module docstring), atomically."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    df = plants.frame
    n = len(df)
    x0, y0 = (float(plants.origin[0]), float(plants.origin[1]))

    def col(name, default=np.nan):
        return df[name].to_numpy() if name in df.columns else np.full(n, default)

    def mm(v, base):
        v = np.asarray(v, np.float64)
        return np.floor((v - base) * _MM + 1e-6).astype(np.int32)  # +1e-6: 0.1 m stays 100 mm, not 99

    arrays = {
        "field_id": pa.array(np.asarray(col("field_id", -1), np.float64).astype(np.int32)),
        "stage": pa.array(np.nan_to_num(np.asarray(col("stage", -1), np.float64), nan=-1).astype(np.int8)),
        "x": pa.array(mm(col("x"), x0)),
        "y": pa.array(mm(col("y"), y0)),
        "z": pa.array(np.round(np.nan_to_num(np.asarray(col("z", 0.0), np.float64)) * _MM).astype(np.int32)),
    }
    for c in _HALF:
        arrays[c] = pa.array(np.asarray(col(c), np.float64).astype(np.float16))
    for c in _STRINGS:
        vals = df[c].astype(str).to_numpy() if c in df.columns else np.full(n, "", dtype=object)
        arrays[c] = pa.array(vals.astype(object), pa.string()).dictionary_encode()
    meta = {"version": _FORMAT_VERSION, "origin": [x0, y0], "crs": _crs_text(plants.crs),
            "units": {"x": "mm from origin", "y": "mm from origin", "z": "mm"}}
    table = pa.table({c: arrays[c] for c in _ORDER}).replace_schema_metadata(
        {PLANTS_META_KEY: json.dumps(meta, sort_keys=True).encode()})
    path = Path(path)
    with atomic_path(path) as tmp:
        pq.write_table(table, tmp, compression="zstd", compression_level=9, row_group_size=row_group_size,
                       use_dictionary=["field_id", "stage", *_STRINGS],
                       column_encoding={c: "DELTA_BINARY_PACKED" for c in ("x", "y", "z")})
    return path


def is_plants_file(path: str | os.PathLike) -> bool:
    """Whether ``path`` is a compact plant file written by :func:`write_crop_instances`."""
    import pyarrow.parquet as pq

    return PLANTS_META_KEY in (pq.read_schema(path).metadata or {})


def read_crop_instances(path: str | os.PathLike, columns: list[str] | None = None, geometry: bool = True):
    """Read a ``crop_instances`` artifact as a GeoDataFrame of Point geometries.

    Parameters
    ----------
    path : path-like
        ``<artifact root>/crop_instances/<tile key>.parquet``; a plain GeoParquet file (the
        format before the compact one) is read as it is.
    columns : list of str, optional
        Only these attribute columns (``x`` and ``y`` are always read when ``geometry``).
    geometry : bool
        Build the Point geometry (a GeoDataFrame with the file's CRS); False gives a pandas
        DataFrame, which is faster for millions of plants.

    Returns
    -------
    GeoDataFrame (or DataFrame)
        Columns ``field_id`` (int32), ``crop``, ``model``, ``tile`` (str), ``stage`` (int8),
        ``vitality``, ``yaw``, ``scale``, ``height_m``, ``x``, ``y``, ``z`` (float64; x, y, z
        in the CRS's metres) and ``geometry``.
    """
    import geopandas as gpd
    import pyarrow.parquet as pq

    schema = pq.read_schema(path)
    md = schema.metadata or {}
    if PLANTS_META_KEY not in md:
        out = gpd.read_parquet(path) if b"geo" in md else pd.read_parquet(path)
        return out if columns is None else out[[c for c in out.columns if c in set(columns) | {"geometry"}]]
    meta = json.loads(md[PLANTS_META_KEY])
    want = list(_ORDER) if columns is None else [c for c in _ORDER if c in set(columns)]
    read = list(dict.fromkeys(want + (["x", "y"] if geometry else [])))
    tbl = pq.read_table(path, columns=read)
    x0, y0 = meta["origin"]
    data = {}
    for c in read:
        a = tbl.column(c).to_numpy() if c not in _STRINGS else None
        if c in _STRINGS:
            data[c] = tbl.column(c).cast("string").to_numpy(zero_copy_only=False).astype(object)
        elif c == "x":
            data[c] = x0 + a.astype(np.float64) / _MM
        elif c == "y":
            data[c] = y0 + a.astype(np.float64) / _MM
        elif c == "z":
            data[c] = a.astype(np.float64) / _MM
        elif c in _HALF:
            data[c] = a.astype(np.float64)
        else:
            data[c] = a
    df = pd.DataFrame(data, columns=read)
    if not geometry:
        return df[want]
    gdf = gpd.GeoDataFrame(df, geometry=gpd.points_from_xy(df["x"], df["y"]), crs=meta.get("crs"))
    return gdf[want + ["geometry"]]
