"""The region catalog resource: which regions exist and how they are tiled."""

from __future__ import annotations

import functools
import os
from pathlib import Path

from dagster import ConfigurableResource
from pydantic import Field

from farm_pipeline.core.config import RegionConfig, load_region
from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.io.raster import ImageryInfo, region_grid
from farm_pipeline.core.tiles import Tile, TileGrid, max_tiles_limit, parse_tile_key

__all__ = ["RegionCatalog", "default_region_configs", "REPO_ROOT"]

REPO_ROOT = Path(__file__).resolve().parents[1]


def default_region_configs() -> list[str]:
    """Region YAMLs from ``$FARM_REGIONS`` (os.pathsep-separated) or the bundled samples."""
    env = os.environ.get("FARM_REGIONS")
    if env:
        return [p for p in env.split(os.pathsep) if p]
    return [str(p) for p in sorted((REPO_ROOT / "data_samples").glob("*/region.yaml"))]


@functools.lru_cache(maxsize=64)
def _load(path: str, mtime: float) -> RegionConfig:
    return load_region(path)


class RegionCatalog(ConfigurableResource):
    """The regions this code location serves, each a region YAML (see farm_pipeline.core.config)."""

    region_configs: list[str] = Field(default_factory=default_region_configs,
                                      description="paths of region YAML files")

    def regions(self) -> dict[str, RegionConfig]:
        out: dict[str, RegionConfig] = {}
        for p in self.region_configs:
            try:
                mtime = os.stat(p).st_mtime
            except OSError:
                raise ConfigError(p, "region config file does not exist") from None
            cfg = _load(str(Path(p).resolve()), mtime)
            if cfg.name in out:
                raise ConfigError(p, f"region name {cfg.name!r} is declared twice")
            out[cfg.name] = cfg
        return out

    def region(self, name: str) -> RegionConfig:
        regs = self.regions()
        if name not in regs:
            raise InputError(name, f"unknown region; known: {sorted(regs)}")
        return regs[name]

    def config_path(self, name: str) -> str | None:
        """The YAML file that declares region ``name``."""
        for p in self.region_configs:
            try:
                if _load(str(Path(p).resolve()), os.stat(p).st_mtime).name == name:
                    return p
            except (OSError, ConfigError):
                continue
        return None

    def _grid_of(self, cfg: RegionConfig) -> tuple[ImageryInfo, TileGrid]:
        """The region's grid, bounded: at least MIN_TILE_PX px per tile, at most ``max_tiles`` tiles."""
        where = self.config_path(cfg.name) or cfg.name
        try:
            info, grid = region_grid(cfg)
        except ConfigError as exc:
            if exc.path != cfg.name:  # already names a file
                raise
            raise ConfigError(where, f"imagery {cfg.imagery_path}: {exc.problem}") from None
        grid.check_size(max_tiles_limit(cfg.max_tiles), cfg.imagery_path, where)
        return info, grid

    def grid(self, name: str) -> tuple[ImageryInfo, TileGrid]:
        return self._grid_of(self.region(name))

    def tile(self, key: str) -> tuple[RegionConfig, Tile]:
        """The region config and tile of a partition key."""
        name, _, _ = parse_tile_key(key)
        cfg = self.region(name)
        _, grid = self._grid_of(cfg)
        return cfg, grid.tile_for_key(key)

    def tile_keys(self, name: str | None = None) -> list[str]:
        names = [name] if name else list(self.regions())
        keys: list[str] = []
        for n in names:
            keys.extend(self.grid(n)[1].keys())
        return keys
