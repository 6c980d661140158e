"""The artifact IO manager: one file per asset partition, format chosen by type.

Layout: ``<root>/<asset key path>/<partition key>.<ext>`` (``<asset>.<ext>`` when the
asset is not partitioned).  ``root`` is a local folder (default ``./artifacts`` or
``$FARM_ARTIFACT_ROOT``) or any fsspec / universal-pathlib URI (``memory://``,
``s3://bucket/prefix`` ...).

=====================  ==========================================================
value returned          stored as
=====================  ==========================================================
GeoRaster               tiled, deflate-compressed GeoTIFF with CRS and transform; a
                        Cloud-Optimized GeoTIFF (zstd) when the asset's definition
                        metadata says ``storage: cog``
GeoDataFrame            GeoParquet with CRS (row groups of 64k rows)
PlantInstances          compact plant Parquet (farm_pipeline/io/plants.py), read back
                        as a GeoDataFrame by ``read_crop_instances``
pandas DataFrame        Parquet
dict / list             JSON (sorted keys, so equal values give equal bytes)
bytes                   raw file; extension from the asset's metadata ``format``
bytes, ``format:        a tile glb stored as its streamed 3D Tiles contents: the folder
glb_contents``          ``<partition key>/`` with ``<content>.glb`` files and ``index.json``
                        (:func:`farm_pipeline.io.tiles3d.tile_content_files`), read back as
                        the whole tile glb (:func:`~farm_pipeline.io.tiles3d.tile_glb_from_contents`)
=====================  ==========================================================

A ``glb_contents`` folder is written whole into a temporary folder beside it, then swapped in
with two renames (on a remote filesystem: file by file, the index last).

An input may read less of a Parquet artifact (issue 19: building ~1M shapely points per tile was
most of reading the plants): ``AssetIn(metadata={"columns": [...]})`` reads only those columns (as
a plain DataFrame, no geometry unless listed), ``AssetIn(metadata={"points_xy": True})`` reads every
column but the geometry when the file has ``x`` and ``y`` columns (the consumer takes the points
from them; ``x``/``y`` are the point coordinates themselves, so the values are identical).

Writes are atomic (:mod:`farm_pipeline.core.atomic`): a temporary file beside the final one, unique to
the writer, then a rename (remote filesystems: upload to a unique temporary name, then move).
Files get the process umask's permissions (0644 under umask 022), as ordinary files do.
Asset and partition keys must be plain names (letters, digits, ``.``, ``_``, ``-``; no ``..``,
no ``/``, no final newline): any other key is refused before it becomes a path.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
import tempfile
from pathlib import Path

import geopandas as gpd
import pandas as pd
from dagster import ConfigurableIOManager, InputContext, OutputContext
from pydantic import Field
from upath import UPath

from farm_pipeline.core.errors import InputError
from farm_pipeline.core.geo import GeoRaster
from farm_pipeline.core.atomic import clean_stale_temps, temp_name, write_bytes_atomic
from farm_pipeline.io import tiles3d
from farm_pipeline.io.plants import PLANTS_META_KEY, PlantInstances, read_crop_instances, write_crop_instances
from farm_pipeline.io.raster import read_geoparquet, read_geotiff, write_geoparquet, write_geotiff

__all__ = ["FarmArtifactIOManager", "artifact_root_default", "SAFE_NAME_RE", "CONTENTS_FORMAT"]

SAFE_NAME_RE = re.compile(r"\A[A-Za-z0-9][A-Za-z0-9._-]{0,200}\Z")  # \Z, not $: "$" also passes a final newline
_EXTS = ("tif", "parquet", "json", "glb", "bin", "png")
#: metadata ``format`` of a bytes asset stored as a folder of 3D Tiles contents (a tile glb)
CONTENTS_FORMAT = "glb_contents"


def artifact_root_default() -> str:
    env = os.environ.get("FARM_ARTIFACT_ROOT")
    if env:
        return env
    return str(Path(__file__).resolve().parents[1] / "artifacts")


def _safe(name: str, what: str) -> str:
    if not isinstance(name, str) or not SAFE_NAME_RE.fullmatch(name) or ".." in name:
        raise InputError(repr(name), f"unsafe {what}: only letters, digits, '.', '_' and '-' are allowed (no paths or URIs)")
    return name


def _is_local(p: UPath) -> bool:
    return getattr(p, "protocol", "") in ("", "file", "local")


class FarmArtifactIOManager(ConfigurableIOManager):
    """Stores each asset partition as one file under ``root`` (see module docstring)."""

    root: str = Field(default_factory=artifact_root_default, description="local folder or fsspec URI")

    # ---------------------------------------------------------------- paths
    def _stem(self, context) -> UPath:
        parts = [_safe(p, "asset key") for p in context.asset_key.path]
        base = UPath(self.root).joinpath(*parts)
        if context.has_asset_partitions:
            key = context.asset_partition_key
            return base / _safe(key, "partition key")
        return base / parts[-1]

    def path_for(self, context, ext: str) -> UPath:
        stem = self._stem(context)
        return stem.with_name(stem.name + "." + ext)

    # ---------------------------------------------------------------- write
    def _write(self, target: UPath, writer) -> None:
        if _is_local(target):
            local = Path(target.path)
            writer(local)  # writers are atomic themselves
            return
        tmpdir = tempfile.mkdtemp(prefix="farm-io-")
        try:
            local = Path(tmpdir) / target.name
            writer(local)
            target.parent.mkdir(parents=True, exist_ok=True)
            tmp_remote = target.with_name(temp_name(target.name, ".tmp"))  # unique per writer
            fs = target.fs
            fs.put_file(str(local), tmp_remote.path)
            fs.mv(tmp_remote.path, target.path)
        finally:
            shutil.rmtree(tmpdir, ignore_errors=True)

    @staticmethod
    def _write_bytes(data: bytes):
        def w(p: Path):
            write_bytes_atomic(p, data)
        return w

    def _write_folder(self, target: UPath, files: dict[str, bytes]) -> None:
        """``files`` (name -> bytes) as the folder ``target``, replacing what was there."""
        if not _is_local(target):
            for name in sorted(files, key=lambda n: n == tiles3d.CONTENTS_INDEX):  # the index last
                self._write(target / name, self._write_bytes(files[name]))
            for p in list(target.iterdir()):
                if p.name not in files:
                    with contextlib.suppress(FileNotFoundError):
                        p.unlink()
            return
        final = Path(target.path)
        final.parent.mkdir(parents=True, exist_ok=True)
        clean_stale_temps(final)  # folders left by a killed writer of this tile
        tmp = final.with_name(temp_name(final.name, ".tmp"))
        tmp.mkdir()
        try:
            for name, data in files.items():
                (tmp / name).write_bytes(data)
            old = final.with_name(temp_name(final.name, ".old"))
            if final.exists():
                final.rename(old)
            tmp.rename(final)
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
        shutil.rmtree(old, ignore_errors=True)

    def handle_output(self, context: OutputContext, obj) -> None:
        if obj is None:
            return
        md = context.definition_metadata or {}
        if isinstance(obj, (bytes, bytearray)) and str(md.get("format", "")) == CONTENTS_FORMAT:
            stem = self._stem(context)
            key = context.asset_partition_key if context.has_asset_partitions else stem.name
            self._write_folder(stem, tiles3d.tile_content_files(bytes(obj), key))
            for other in _EXTS:  # an earlier single-file artifact must not shadow the folder
                stale = self.path_for(context, other)
                if stale.exists():
                    with contextlib.suppress(FileNotFoundError):
                        stale.unlink()
            context.add_output_metadata({"path": str(stem)})
            return
        if isinstance(obj, GeoRaster):
            md = context.definition_metadata or {}
            cog = str(md.get("storage", "")) == "cog"
            ext, writer = "tif", (lambda p: write_geotiff(obj, p, cog=cog))
        elif isinstance(obj, PlantInstances):
            ext, writer = "parquet", (lambda p: write_crop_instances(obj, p))
        elif isinstance(obj, (gpd.GeoDataFrame, pd.DataFrame)):
            ext, writer = "parquet", (lambda p: write_geoparquet(obj, p))
        elif isinstance(obj, (dict, list)):
            data = json.dumps(obj, sort_keys=True, indent=1, default=_json_default).encode()
            ext, writer = "json", self._write_bytes(data)
        elif isinstance(obj, (bytes, bytearray)):
            md = context.definition_metadata or {}
            ext = str(md.get("format", "bin"))
            writer = self._write_bytes(bytes(obj))
        else:
            raise TypeError(f"{context.asset_key.to_user_string()}: cannot store a {type(obj).__name__}")
        target = self.path_for(context, ext)
        self._write(target, writer)
        for other in _EXTS:  # a format change must not leave a stale sibling behind
            if other != ext:
                stale = self.path_for(context, other)
                if stale.exists():
                    with contextlib.suppress(FileNotFoundError):  # a concurrent writer removed it first
                        stale.unlink()
        context.add_output_metadata({"path": str(target)})

    # ---------------------------------------------------------------- read
    def _find(self, context) -> UPath:
        stem = self._stem(context)
        if (stem / tiles3d.CONTENTS_INDEX).exists():
            return stem
        for ext in _EXTS:
            p = self.path_for(context, ext)
            if p.exists():
                return p
        raise InputError(str(self._stem(context)), "artifact not found; materialise the upstream asset first")

    def read_columns(self, asset: str, partition_key: str, columns: list[str]):
        """Only ``columns`` of the Parquet artifact of ``asset`` / ``partition_key`` (a DataFrame).

        For a consumer that needs a few columns of a large artifact (an asset check counting the
        plants of each crop reads one column of ~1M rows, not the points)."""
        target = UPath(self.root) / _safe(asset, "asset key") / (_safe(partition_key, "partition key") + ".parquet")
        if not target.exists():
            raise InputError(str(target), "artifact not found; materialise the upstream asset first")
        if _is_local(target):
            return _read_local(Path(target.path), "parquet", columns=list(columns))
        tmpdir = tempfile.mkdtemp(prefix="farm-io-")
        try:
            local = Path(tmpdir) / target.name
            target.fs.get_file(target.path, str(local))
            return _read_local(local, "parquet", columns=list(columns))
        finally:
            shutil.rmtree(tmpdir, ignore_errors=True)

    def load_input(self, context: InputContext):
        p = self._find(context)
        if (p / tiles3d.CONTENTS_INDEX).exists():
            def read(name: str) -> bytes:
                try:
                    return (p / name).read_bytes()
                except FileNotFoundError:
                    raise InputError(str(p / name), "content listed in the tile's index.json is missing; "
                                                    "materialise the asset again") from None
            return tiles3d.tile_glb_from_contents(read)
        ext = p.suffix.lstrip(".")
        md = getattr(context, "definition_metadata", None) or {}
        sel = {k: md[k] for k in ("columns", "points_xy") if k in md}
        if _is_local(p):
            return _read_local(Path(p.path), ext, **sel)
        tmpdir = tempfile.mkdtemp(prefix="farm-io-")
        try:
            local = Path(tmpdir) / p.name
            p.fs.get_file(p.path, str(local))
            return _read_local(local, ext, **sel)
        finally:
            shutil.rmtree(tmpdir, ignore_errors=True)


def _read_parquet_part(path: Path, columns=None, points_xy: bool = False):
    """A Parquet artifact with only ``columns``, or without its geometry (``points_xy``); None: read it all."""
    import json as _json

    import pyarrow.parquet as pq

    schema = pq.read_schema(path)
    if PLANTS_META_KEY in (schema.metadata or {}):  # compact plants: x / y in metres, points only if asked
        return read_crop_instances(path, columns=columns, geometry=False)
    names = list(schema.names)
    geo = _json.loads((schema.metadata or {}).get(b"geo", b"{}") or b"{}")
    geom_cols = set((geo.get("columns") or {}).keys())
    if columns is not None:
        want = [c for c in columns if c in names]
        if geom_cols & set(want):
            return None  # a geometry asked for: the whole GeoDataFrame
        return pd.read_parquet(path, columns=want)
    if points_xy and {"x", "y"} <= set(names) and geom_cols:
        return pd.read_parquet(path, columns=[c for c in names if c not in geom_cols])
    return None


def _read_local(path: Path, ext: str, columns=None, points_xy: bool = False):
    if ext == "tif":
        return read_geotiff(path)
    if ext == "parquet":
        if columns is not None or points_xy:
            part = _read_parquet_part(path, columns, points_xy)
            if part is not None:
                return part
        return read_geoparquet(path)
    if ext == "json":
        return json.loads(path.read_text())
    return path.read_bytes()


def _json_default(o):
    import numpy as np

    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")
