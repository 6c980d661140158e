"""Region configuration: the small YAML file that declares one region.

Example
-------
.. code-block:: yaml

    name: naip_kansas            # lowercase letters, digits, '_' or '-'
    imagery: image.png           # GeoTIFF with CRS, or PNG/JPEG with pixel_size
    pixel_size: 1.0              # metres; required when the imagery has no georeferencing
    origin: [313740.0, 4301690.0]  # x, y of the top-left corner (optional)
    crs: EPSG:32615              # CRS of origin (optional; else a local metric CRS)
    elevation: dem.tif           # optional DEM (any CRS, reprojected onto the tiles)
    tile_size_m: 512
    halo_m: 32
    seed: 0
    road_vectors: roads.osm.pbf  # optional road vectors (GeoJSON, GeoPackage, GeoParquet, .osm, .osm.pbf)
    #   or: road_vectors: {path: roads.geojson, crs: EPSG:32615, layer: null}
    building_vectors: buildings.gpkg  # optional building footprints (GeoJSON, GeoPackage, GeoParquet polygons)
    params:                      # optional, per stage (see farm_pipeline.core.params.StageParams)
      trees: {crown_radius_m: 2.5}

Relative paths are resolved against the folder of the YAML file.  Unknown keys and
impossible values are rejected with a :class:`~farm_pipeline.core.errors.ConfigError` that names
the file and the key.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from farm_pipeline.core.errors import ConfigError, validation_problems
from farm_pipeline.core.params import StageParams
from farm_pipeline.core.tiles import MIN_TILE_PX

__all__ = ["RegionConfig", "RoadVectorsConfig", "TemplateWindow", "load_region", "region_from_dict", "read_yaml", "NAME_RE"]

#: Allowed region names (they become part of partition keys and file names).
NAME_RE = re.compile(r"^[a-z0-9](?:[a-z0-9-]|_(?!_))*$")


def _is_uri(s: str) -> bool:
    return "://" in s


class TemplateWindow(BaseModel):
    """A crop template declared as a square window of the region's own image (paper 5.1)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str = Field(description="template / subcategory name, e.g. 'corn' or 'cotton'")
    col: int = Field(ge=0, description="left pixel column of the window in the region image")
    row: int = Field(ge=0, description="top pixel row of the window in the region image")
    size: int = Field(gt=4, description="side of the square window in pixels")
    crop: str | None = Field(default=None, description="crop whose parameters the template uses (default: name)")


class RoadVectorsConfig(BaseModel):
    """Road vectors of a region (issue 21; read by :func:`farm_pipeline.io.vectors.read_road_vectors`):
    trusted roads merged with the roads detected in the image.  A plain string is the path."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    path: str = Field(min_length=1, description="GeoJSON / GeoPackage / GeoParquet / .osm / .osm.pbf file")
    crs: str | None = Field(default=None, description="CRS of a file that has none (a file's own CRS wins)")
    layer: str | None = Field(default=None, description="layer of a multi-layer file (OSM default: lines)")

    @model_validator(mode="before")
    @classmethod
    def _from_path(cls, v):
        return {"path": v} if isinstance(v, str) else v

    @field_validator("crs")
    @classmethod
    def _crs_ok(cls, v):
        if v is None:
            return v
        from pyproj import CRS
        from pyproj.exceptions import CRSError

        try:
            CRS.from_user_input(v)
        except CRSError as exc:
            raise ValueError(f"not a CRS: {v!r} ({exc})") from None
        return v


class BuildingVectorsConfig(RoadVectorsConfig):
    """Building footprints of a region (issue 21 item 5; read by
    :func:`farm_pipeline.io.vectors.read_building_footprints`): polygons trusted over the
    buildings detected in the image.  A plain string is the path (GeoJSON / GeoPackage /
    GeoParquet)."""


class RegionConfig(BaseModel):
    """A region: imagery, optional elevation, tiling and the global seed."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str
    imagery: str
    pixel_size: float | None = Field(default=None, gt=0, le=100)
    origin: tuple[float, float] | None = None
    crs: str | None = None
    elevation: str | None = None
    #: vertical datum of the DEM heights ("EGM96" / "EPSG:5773" use the offline geoid grid, "ellipsoid";
    #: any other, e.g. "NAVD88", needs geoid_offset_m). Unset: the DEM's compound CRS, else ellipsoid.
    vertical_datum: str | None = None
    #: ellipsoidal minus DEM height (m), one documented constant for the region; wins over the grid
    geoid_offset_m: float | None = Field(default=None, allow_inf_nan=False, ge=-120, le=100)
    tile_size_m: float = Field(default=512.0, gt=0, allow_inf_nan=False)
    halo_m: float = Field(default=32.0, ge=0, allow_inf_nan=False)
    #: most tiles this region may have (default: $FARM_MAX_TILES or 100,000; see farm_pipeline.core.tiles)
    max_tiles: int | None = Field(default=None, gt=0)
    seed: int = 0
    edits: str | None = None
    #: optional road vectors (trusted roads; detected roads fill what they lack)
    road_vectors: RoadVectorsConfig | None = None
    #: optional building footprints (trusted; detected buildings fill what they lack)
    building_vectors: BuildingVectorsConfig | None = None
    templates: tuple[TemplateWindow, ...] = ()
    template_subset: tuple[str, ...] | None = None
    crops: dict[str, dict[str, Any]] = Field(default_factory=dict)
    #: every stage's parameters (typed; unknown sections and keys are refused)
    params: StageParams = Field(default_factory=StageParams)
    #: folder of the YAML file; relative paths are resolved against it
    base_dir: str = "."

    @field_validator("name")
    @classmethod
    def _name_ok(cls, v: str) -> str:
        if not NAME_RE.match(v):
            raise ValueError(
                "must be lowercase letters, digits, '-' or single '_' (no '__', no '/', no '.')"
            )
        return v

    @model_validator(mode="after")
    def _halo_lt_tile(self) -> "RegionConfig":
        if self.halo_m >= self.tile_size_m:
            raise ValueError(f"halo_m ({self.halo_m}) must be smaller than tile_size_m ({self.tile_size_m})")
        if self.pixel_size is not None and self.tile_size_m < MIN_TILE_PX * self.pixel_size:
            raise ValueError(
                f"tile_size_m ({self.tile_size_m}) must span at least {MIN_TILE_PX} pixels of {self.pixel_size} m"
            )
        return self

    def resolve(self, p: str | None) -> str | None:
        """Resolve a path of this config against its folder (URIs pass through)."""
        if p is None:
            return None
        if _is_uri(p) or Path(p).is_absolute():
            return p
        return str((Path(self.base_dir) / p).resolve())

    @property
    def imagery_path(self) -> str:
        return self.resolve(self.imagery)  # type: ignore[return-value]

    @property
    def elevation_path(self) -> str | None:
        return self.resolve(self.elevation)

    @property
    def road_vectors_path(self) -> str | None:
        return self.resolve(self.road_vectors.path) if self.road_vectors is not None else None

    @property
    def building_vectors_path(self) -> str | None:
        return self.resolve(self.building_vectors.path) if self.building_vectors is not None else None

    @property
    def edits_path(self) -> str | None:
        return self.resolve(self.edits)


def region_from_dict(data: Any, source: str = "<dict>", base_dir: str | None = None) -> RegionConfig:
    """Validate a mapping as a :class:`RegionConfig`; errors name ``source`` and the key."""
    if not isinstance(data, dict):
        raise ConfigError(source, f"a region config must be a mapping of keys, got {type(data).__name__}")
    data = dict(data)
    if "base_dir" in data:
        raise ConfigError(source, "unknown key 'base_dir' (it is set from the file's location)")
    data["base_dir"] = base_dir if base_dir is not None else "."
    try:
        return RegionConfig.model_validate(data)
    except ValidationError as exc:
        raise ConfigError(source, "invalid region config: " + validation_problems(exc)) from None


def read_yaml(path: str | Path, what: str):
    """``yaml.safe_load`` of a file, with a ConfigError naming the file when it is missing or not YAML."""
    p = Path(path)
    if not p.is_file():
        raise ConfigError(p, f"{what} file does not exist")
    try:
        return yaml.safe_load(p.read_text(encoding="utf-8"))
    except (yaml.YAMLError, UnicodeDecodeError) as exc:
        raise ConfigError(p, f"not a valid YAML file ({exc.__class__.__name__}: {exc})") from None


def load_region(path: str | Path) -> RegionConfig:
    """Load and validate a region YAML file.

    Raises
    ------
    ConfigError
        If the file is missing, is not YAML, or holds unknown keys or impossible values.
    """
    p = Path(path)
    data = read_yaml(p, "region config")
    return region_from_dict(data, source=str(p), base_dir=str(p.resolve().parent))
