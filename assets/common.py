"""Helpers shared by the asset modules (reading the tile, timing, previews)."""

from __future__ import annotations

import functools
import inspect
import time
from contextlib import contextmanager

from dagster import Failure, MetadataValue

from farm_pipeline import preview
from farm_pipeline.config import RegionConfig
from farm_pipeline.errors import FarmSceneError, InputError
from farm_pipeline.tiles import Tile
from resources.regions import RegionCatalog

__all__ = ["tile_of", "timer", "preview_md", "tile_metadata", "fail_fast", "input_failure"]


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


def tile_of(context, regions: RegionCatalog) -> tuple[RegionConfig, Tile]:
    """The region config and tile of the partition being materialised."""
    return regions.tile(context.partition_key)


@contextmanager
def timer():
    """``with timer() as t: ...`` then ``t()`` gives elapsed seconds."""
    t0 = time.perf_counter()
    box = {"t": None}
    yield lambda: box["t"] if box["t"] is not None else time.perf_counter() - t0
    box["t"] = time.perf_counter() - t0


def preview_md(img, alt: str = "preview", max_size: int = 320):
    return MetadataValue.md(preview.png_markdown(img, alt=alt, max_size=max_size))


def tile_metadata(tile: Tile, seconds: float) -> dict:
    return {
        "tile": tile.key,
        "core_bounds": MetadataValue.json(list(tile.core_bounds)),
        "seconds": round(float(seconds), 3),
    }
