"""Helpers shared by the asset modules (reading the tile, timing, previews)."""

from __future__ import annotations

import collections.abc
import functools
import inspect
import sys
import time
import types
import typing
from contextlib import contextmanager

from dagster import Config, Failure, MetadataValue
from pydantic import BaseModel, Field, create_model

from farm_pipeline.viz import preview
from farm_pipeline.core.config import RegionConfig
from farm_pipeline.core.context import TileContext
from farm_pipeline.core.errors import FarmSceneError, InputError
from farm_pipeline.core.tiles import Tile
from resources.regions import RegionCatalog

__all__ = ["COG", "tile_of", "tile_context", "timer", "preview_md", "tile_metadata", "fail_fast", "input_failure", "run_config",
           "stage_params"]


def input_failure(exc: FarmSceneError) -> Failure:
    """A Dagster ``Failure`` of a deterministic input or config error: its one-line message, never retried."""
    meta = {"error": type(exc).__name__}
    if isinstance(exc, InputError):
        meta["file"] = exc.path
    tb = exc.__traceback__
    while tb is not None and tb.tb_next is not None:
        tb = tb.tb_next
    if tb is not None:  # where it was raised, in place of the trace (the message says what to fix)
        meta["raised_at"] = f"{tb.tb_frame.f_code.co_filename}:{tb.tb_lineno} in {tb.tb_frame.f_code.co_name}"
    return Failure(description=f"{type(exc).__name__}: {exc}", metadata=meta, allow_retries=False)


def fail_fast(fn):
    """Decorate an asset (or check) function: a ``FarmSceneError`` fails the step at once, with its message.

    ``InputError`` / ``ConfigError`` are deterministic (a bad file or config gives the same
    error on every try), so the job's ``RetryPolicy`` must not retry them; everything else
    (storage and network errors, crashes) is still retried.
    """
    if inspect.isgeneratorfunction(fn):
        @functools.wraps(fn)
        def gen_wrapper(*args, **kwargs):
            try:
                yield from fn(*args, **kwargs)
            except FarmSceneError as exc:
                raise input_failure(exc) from None
        return gen_wrapper

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except FarmSceneError as exc:
            raise input_failure(exc) from None
    return wrapper


#: definition metadata of the user-facing rasters: the IO manager stores them as Cloud-Optimized GeoTIFFs
COG = {"storage": "cog"}


def tile_of(context, regions: RegionCatalog) -> tuple[RegionConfig, Tile]:
    """The region config and tile of the partition being materialised."""
    return regions.tile(context.partition_key)


def tile_context(cfg: RegionConfig, tile: Tile, *, imagery=None, elevation=None, grid=None) -> TileContext:
    """The :class:`~farm_pipeline.core.context.TileContext` of ``tile``, from the ingest outputs.

    ``imagery`` (the ``imagery_tile`` raster) gives the grid, ``rgb`` and ``valid``;
    ``elevation`` (``elevation_tile``) the ``dem``; an asset that reads no image passes a
    raster on the tile grid as ``grid`` (e.g. ``layer_masks``).  Key, core / halo bounds and
    seed are the tile's and the region's.
    """
    return TileContext.from_rasters(tile.key, seed=cfg.seed, core_bounds=tile.core_bounds,
                                    halo_bounds=tile.halo_bounds, imagery=imagery, elevation=elevation, grid=grid)


@contextmanager
def timer():
    """``with timer() as t: ...`` then ``t()`` gives elapsed seconds."""
    t0 = time.perf_counter()
    box = {"t": None}
    yield lambda: box["t"] if box["t"] is not None else time.perf_counter() - t0
    box["t"] = time.perf_counter() - t0


def add_metadata(context, metadata: dict, asset_key: str | None = None) -> None:
    """Attach ``metadata`` to the asset's materialisation, stored once (not also on the step
    output, which doubled the run history); ``asset_key`` picks one asset of a multi-asset.
    An asset called directly with ``build_asset_context()`` (unit tests) has no
    materialisation: the metadata goes to its output there (output name = asset key)."""
    from dagster._core.execution.context.invocation import BaseDirectExecutionContext

    if isinstance(context, BaseDirectExecutionContext):
        if asset_key is None:
            context.add_output_metadata(metadata)
        else:
            context.add_output_metadata(metadata, output_name=asset_key)
    elif asset_key is None:
        context.add_asset_metadata(metadata)
    else:
        context.add_asset_metadata(metadata, asset_key=asset_key)


def preview_md(img, alt: str = "preview", max_size: int = preview.THUMB_PX):
    """A thumbnail for the Dagster UI: JPEG of at most ``max_size`` px (capped at twice
    :data:`~farm_pipeline.viz.preview.THUMB_PX`) as Markdown (a few KB).

    Metadata lives in the run history (event log and index), so it must stay small: the
    full-resolution result is the artifact itself.
    """
    return MetadataValue.md(preview.jpeg_markdown(img, alt=alt, max_size=min(int(max_size), 2 * preview.THUMB_PX)))


def cut_version(gdf) -> str:
    """DataVersion of a tile's cut of a region-level table (``tile_fields``, ``tile_roads``): the
    hash of its content, so a region asset change makes stale only the tiles whose cut changed
    (docs/REGION.md §3)."""
    import hashlib

    import pandas as pd

    h = hashlib.sha256()
    cols = [c for c in gdf.columns if c != "geometry"]
    h.update(",".join(cols).encode())
    h.update(pd.util.hash_pandas_object(pd.DataFrame(gdf[cols]).astype(str), index=False).values.tobytes())
    if "geometry" in gdf.columns:
        for g in gdf.geometry:
            h.update(b"" if g is None else g.wkb)
    return h.hexdigest()[:32]


def tile_metadata(tile: Tile, seconds: float) -> dict:
    return {
        "tile": tile.key,
        "core_bounds": MetadataValue.json(list(tile.core_bounds)),
        "seconds": round(float(seconds), 3),
    }


# ----------------------------------------------------------------------------- run config <-> parameters

#: generated Config class -> (parameter model, {config field: dotted path in the model})
_SOURCES: dict[type, tuple[type[BaseModel], dict[str, str]]] = {}


def _config_type(tp):
    """A Dagster-friendly annotation for a parameter model's field type (tuples and
    sequences become lists, literals strings; the parameter model validates the values)."""
    origin = typing.get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        args = [_config_type(a) for a in typing.get_args(tp)]
        out = args[0]
        for a in args[1:]:
            out = out | a
        return out
    if origin is typing.Literal:
        return type(typing.get_args(tp)[0])
    if origin in (tuple, list, collections.abc.Sequence):
        args = [a for a in typing.get_args(tp) if a is not Ellipsis]
        return list[_config_type(args[0]) if args else float]
    if origin is typing.Annotated:
        return _config_type(typing.get_args(tp)[0])
    return tp


def run_config(name: str, params_cls: type[BaseModel], fields: list[str], *, doc: str | None = None,
               extra: dict | None = None) -> type[Config]:
    """A Dagster ``Config`` class exposing ``fields`` of the parameter model ``params_cls``.

    Defaults and descriptions are the model's own (one source); a dotted path
    (``"strands.lam"``) exposes a nested model's field under its last name. ``extra`` adds
    asset-level knobs that are not parameters of the model (``name: (type, Field(...))``).
    Turn a config back into parameters with :func:`stage_params`.
    """
    base = params_cls()
    spec, paths = {}, {}
    for path in fields:
        *parents, leaf = path.split(".")
        obj = base
        for p in parents:
            obj = getattr(obj, p)
        info = type(obj).model_fields[leaf]
        spec[leaf] = (_config_type(info.annotation), Field(getattr(obj, leaf), description=info.description))
        paths[leaf] = path
    spec.update(extra or {})
    module = sys._getframe(1).f_globals.get("__name__", __name__)
    cls = create_model(name, __base__=Config, __module__=module, **spec)
    cls.__doc__ = doc or f"Run-config knobs of {params_cls.__name__} (defaults: the parameter model's)."
    _SOURCES[cls] = (params_cls, paths)
    return cls


def stage_params(region_section: BaseModel | None, config: Config | None = None, **update):
    """The parameters an asset runs with: the region's ``params.<stage>`` section, then the
    run-config values that differ from the defaults, then ``update`` (user edits, values the
    asset derives). Values are validated by the parameter model (a ``ConfigError`` names
    the key)."""
    if config is None:
        params_cls, paths = type(region_section), {}
    else:
        params_cls, paths = _SOURCES[type(config)]
    data = (region_section if region_section is not None else params_cls()).model_dump()
    if config is not None:
        default = type(config)()
        for leaf, path in paths.items():
            v = getattr(config, leaf)
            if v != getattr(default, leaf):
                *parents, key = path.split(".")
                d = data
                for p in parents:
                    d = d[p]
                d[key] = v
    data.update(update)
    return params_cls(**data)
