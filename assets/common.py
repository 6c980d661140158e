"""Helpers shared by the asset modules (reading the tile, timing, previews)."""

from __future__ import annotations

import time
from contextlib import contextmanager

from dagster import MetadataValue

from farm_pipeline import preview
from farm_pipeline.config import RegionConfig
from farm_pipeline.tiles import Tile
from resources.regions import RegionCatalog

__all__ = ["tile_of", "timer", "preview_md", "tile_metadata"]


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
