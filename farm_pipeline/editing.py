"""User edits of a region (paper section 7, "interactive editing").

A region's edits file (YAML; ``edits:`` in the region config) changes what the PLMs
produce without touching code:

.. code-block:: yaml

    version: 1
    fields:                      # per field: pick it by tile + field id, or by a point inside it
      - tile: naip_kansas__c000_r000
        field_id: 12
        crop: corn               # template / crop type (a built-in or one declared in the config)
        row_spacing_m: 0.76      # planting density
        plant_spacing_m: 0.2
        growth_stage: 2          # force a growth stage ...
      - at: [322100.0, 4301000.0]   # x, y in the imagery CRS
        vitality_offset: -0.2    # ... or shift the vitality map
    region:                      # per region
      tree_count: 400            # trees per tile in clustered regions
      cluster_weights: [0, 0.1, 0.45, 0.45]
      tree_spacing_m: 8          # spacing h of linear tree regions
      grass_projection: 0.6      # grass projection intensity
    roads:                       # user-drawn road polylines (interactive road hints)
      - points: [[322000, 4301100], [322400, 4301150]]
        width_m: 6

Which tiles an edit touches: a field edit by ``tile`` touches that tile; by ``at`` every
tile whose halo contains the point (the field under the point is edited in each, so a
field that crosses a seam near the point changes on both sides); region edits touch every
tile; a road hint touches every tile whose halo its polyline crosses.  The per-tile subset
is hashed (:func:`tile_edits_version`) so Dagster marks only touched tiles stale.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from farm_pipeline.core.config import read_yaml
from farm_pipeline.core.errors import ConfigError, format_problems, validation_problems
from farm_pipeline.core.tiles import KEY_RE, Tile

__all__ = ["FieldEdit", "RegionEdit", "RoadHint", "Edits", "load_edits", "load_region_edits", "check_edits",
           "check_field_ids", "edits_for_tile", "tile_edits_version", "save_edits", "EMPTY_EDITS", "EDIT_PARTS"]


class _Strict(BaseModel):
    # allow_inf_nan=False: NaN / inf anywhere (``at``, road points, spacings, offsets, weights)
    # is refused at validation, with the key named, instead of passing every ``<`` / ``>`` test
    # and touching nothing (or failing deep inside a later stage).
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class FieldEdit(_Strict):
    """Edits of one field."""

    tile: str | None = Field(default=None, description="tile key of the field")
    field_id: int | None = Field(default=None, ge=1, description="field id within the tile")
    at: tuple[float, float] | None = Field(default=None, description="a point (x, y, imagery CRS) inside the field")
    crop: str | None = Field(default=None, description="template / crop type")
    row_spacing_m: float | None = Field(default=None, gt=0, le=20)
    plant_spacing_m: float | None = Field(default=None, gt=0, le=20)
    growth_stage: int | None = Field(default=None, ge=1, le=10)
    vitality_offset: float | None = Field(default=None, ge=-1, le=1)

    @field_validator("tile")
    @classmethod
    def _tile_key(cls, v):
        if v is not None and not KEY_RE.fullmatch(v):  # fullmatch: no trailing newline
            raise ValueError("not a tile key '<region>__c<col>_r<row>'")
        return v

    @field_validator("crop")
    @classmethod
    def _crop_name(cls, v):
        if v is not None and not v.replace("_", "").replace("-", "").isalnum():
            raise ValueError("crop names use letters, digits, '_' and '-'")
        return v

    @model_validator(mode="after")
    def _target(self):
        by_id = self.tile is not None and self.field_id is not None
        if by_id == (self.at is not None):
            raise ValueError("give either 'tile' and 'field_id', or 'at' (a point inside the field)")
        if (self.tile is None) != (self.field_id is None):
            raise ValueError("'tile' and 'field_id' go together")
        if all(getattr(self, k) is None for k in ("crop", "row_spacing_m", "plant_spacing_m", "growth_stage",
                                                    "vitality_offset")):
            raise ValueError("a field edit must change something (crop, spacing, growth_stage or vitality_offset)")
        if self.growth_stage is not None and self.vitality_offset is not None:
            raise ValueError("give growth_stage or vitality_offset, not both")
        return self


class RegionEdit(_Strict):
    """Edits that apply to the whole region."""

    tree_count: int | None = Field(default=None, ge=0, le=1_000_000)
    cluster_weights: tuple[float, ...] | None = None
    tree_spacing_m: float | None = Field(default=None, gt=0, le=200)
    grass_projection: float | None = Field(default=None, ge=0, le=1)

    @field_validator("cluster_weights")
    @classmethod
    def _weights(cls, v):
        if v is not None:
            if len(v) < 1 or any(w < 0 for w in v) or sum(v) <= 0:
                raise ValueError("cluster_weights must be non-negative with a positive sum")
        return v


class RoadHint(_Strict):
    """A user-drawn road polyline (imagery CRS)."""

    points: tuple[tuple[float, float], ...] = Field(min_length=2)
    width_m: float = Field(default=6.0, gt=0, le=60)


class Edits(_Strict):
    version: int = 1
    fields: tuple[FieldEdit, ...] = ()
    region: RegionEdit = RegionEdit()
    roads: tuple[RoadHint, ...] = ()

    @field_validator("version")
    @classmethod
    def _v(cls, v):
        if v != 1:
            raise ValueError("only version 1 is known")
        return v


EMPTY_EDITS = Edits()


def load_edits(path: str | Path | None) -> Edits:
    """Load and validate an edits file; ``None`` gives no edits.

    Raises
    ------
    ConfigError
        Missing file, invalid YAML, unknown keys or impossible values (named).
    """
    if path is None:
        return EMPTY_EDITS
    p = Path(path)
    data = read_yaml(p, "edits")
    if data is None:
        return EMPTY_EDITS
    if not isinstance(data, dict):
        raise ConfigError(p, "an edits file must be a mapping with keys version, fields, region, roads")
    try:
        return Edits.model_validate(data)
    except ValidationError as exc:
        raise ConfigError(p, "invalid edits: " + validation_problems(exc)) from None


def _known_crops(cfg, crop_table=None) -> dict:
    if crop_table is None:
        from farm_pipeline.fields.matching import load_crop_table

        crop_table = load_crop_table(overrides=getattr(cfg, "crops", None) or None)
    return crop_table


def _region_extent(grid) -> tuple[float, float, float, float]:
    t = grid.transform
    return (t.c, t.f + grid.height * t.e, t.c + grid.width * t.a, t.f)


def check_edits(edits: Edits, cfg, path: str | Path | None = None, *, grid=None, crop_table=None) -> Edits:
    """Check ``edits`` against the region ``cfg`` they belong to; returns ``edits``.

    * every ``crop`` must be a crop of the region's crop table (the built-in ``crops.yaml``
      plus the config's ``crops:``): a crop without parameters gives a field no plants;
    * with ``grid`` (:func:`farm_pipeline.io.raster.region_grid`): every ``tile`` must be a
      tile of this region's grid, and every ``at`` point must lie inside the region's extent
      (else the entry touches no tile and is a silent no-op).

    Raises
    ------
    ConfigError
        Naming ``path`` (default: the config's edits file) and every bad key
        (``fields.<i>.<key>: problem; ...``).
    """
    src = path if path is not None else (cfg.edits_path or "edits")
    table = _known_crops(cfg, crop_table)
    problems: list[tuple[str, str]] = []
    keys = set(grid.keys()) if grid is not None else None
    ext = _region_extent(grid) if grid is not None else None
    for i, f in enumerate(edits.fields):
        if f.crop is not None and f.crop not in table:
            problems.append((f"fields.{i}.crop", f"unknown crop {f.crop!r}; known crops (crops.yaml and the "
                             f"region's 'crops:'): {', '.join(sorted(table))}"))
        if f.tile is not None and keys is not None and f.tile not in keys:
            region = KEY_RE.fullmatch(f.tile)["region"]
            if region != cfg.name:
                problems.append((f"fields.{i}.tile", f"{f.tile!r} is a tile of region {region!r}, not of "
                                 f"{cfg.name!r}"))
            else:
                problems.append((f"fields.{i}.tile", f"{f.tile!r} lies outside the region grid "
                                 f"({grid.n_cols} x {grid.n_rows} tiles, {_keys_range(grid)})"))
        if f.at is not None and ext is not None and not _in_bounds(f.at[0], f.at[1], ext):
            problems.append((f"fields.{i}.at", f"point ({f.at[0]:g}, {f.at[1]:g}) lies outside the region's "
                             f"extent x {ext[0]:g}..{ext[2]:g}, y {ext[1]:g}..{ext[3]:g}"))
    if problems:
        raise ConfigError(src, "invalid edits: " + format_problems(problems))
    return edits


def _keys_range(grid) -> str:
    ks = grid.keys()
    return ks[0] if len(ks) == 1 else f"{ks[0]} .. {ks[-1]}"


def check_field_ids(edits: Edits, field_ids: dict[str, set[int] | None], path: str | Path,
                    only: set[int] | None = None) -> None:
    """Check that every edit by ``tile`` + ``field_id`` names a field of that tile.

    ``field_ids`` maps tile key -> the ids of its ``field_polygons`` artifact, or ``None``
    when the tile has none yet (not materialised); ``only``: check those entry indexes.

    Raises
    ------
    ConfigError
        Naming ``path`` and the entry: an unknown id, or a tile without field polygons yet.
    """
    problems: list[tuple[str, str]] = []
    for i, f in enumerate(edits.fields):
        if f.tile is None or (only is not None and i not in only) or f.tile not in field_ids:
            continue
        ids = field_ids[f.tile]
        if ids is None:
            problems.append((f"fields.{i}.field_id", f"tile {f.tile} has no field polygons yet, so field "
                             f"{f.field_id} cannot be checked; materialise the tile first (python -m "
                             f"assets.run_region <region.yaml> --tiles {f.tile}), then edit it"))
        elif f.field_id not in ids:
            shown = sorted(ids)
            listed = ", ".join(map(str, shown[:40])) + (f", ... ({len(shown)} fields)" if len(shown) > 40 else "")
            problems.append((f"fields.{i}.field_id", f"tile {f.tile} has no field {f.field_id}; its fields "
                             f"(field_polygons): {listed or 'none'}"))
    if problems:
        raise ConfigError(path, "invalid edits: " + format_problems(problems))


def load_region_edits(cfg, crop_table=None) -> Edits:
    """:func:`load_edits` of a region's edits file, checked against its crop table
    (:func:`check_edits` without the grid): what the pipeline reads."""
    return check_edits(load_edits(cfg.edits_path), cfg, crop_table=crop_table)


def save_edits(edits: Edits, path: str | Path) -> None:
    """Write an edits file (atomic).

    A rewrite keeps the existing file's mode (a user's 0644 or 0664 stays so); a new file
    gets the process umask, as any new file.  A symlinked edits file stays a link: its
    target is rewritten.
    """
    import os

    from farm_pipeline.core.atomic import write_text_atomic

    data = edits.model_dump(mode="json", exclude_defaults=True)
    write_text_atomic(os.path.realpath(path), yaml.safe_dump(data, sort_keys=False), keep_mode=True)


def _in_bounds(x: float, y: float, b) -> bool:
    return b[0] <= x <= b[2] and b[1] <= y <= b[3]


#: The parts of an edit, each the input of different stages (one Dagster source each):
#: a field's crop (template matching), its row/plant layout (strands, plants), the
#: region-wide parameters (trees, grass) and the road hints.
EDIT_PARTS = ("crop", "layout", "region", "roads")
_FIELD_KEYS = {"crop": ("crop",), "layout": ("row_spacing_m", "plant_spacing_m", "growth_stage", "vitality_offset")}
_LOCATOR = ("field_id", "at")


def edits_for_tile(edits: Edits, tile: Tile, parts=None) -> dict:
    """The part of ``edits`` that touches ``tile``, as a canonical JSON-able dict.

    ``fields`` entries resolved by point keep their ``at`` so the field stage can look up the
    field under it; entries by id keep ``field_id``.  ``parts`` (a subset of
    :data:`EDIT_PARTS`) keeps only those parts: ``crop`` / ``layout`` keep the field entries
    that set a crop / a layout key, with only those keys.
    """
    if parts is not None:
        unknown = set(parts) - set(EDIT_PARTS)
        if unknown:
            raise ConfigError("edits", f"unknown edit parts {sorted(unknown)}; known: {list(EDIT_PARTS)}")
        full = edits_for_tile(edits, tile)
        out = {}
        for part in parts:
            if part in _FIELD_KEYS:
                keys = _FIELD_KEYS[part]
                out[part] = [{k: v for k, v in f.items() if k in keys or k in _LOCATOR}
                             for f in full["fields"] if any(k in f for k in keys)]
            else:
                out[part] = full[part]
        return out
    from shapely.geometry import LineString, box

    hb = tile.halo_bounds
    fields = []
    for f in edits.fields:
        if f.tile is not None:
            if f.tile != tile.key:
                continue
        elif not _in_bounds(f.at[0], f.at[1], hb):
            continue
        fields.append(f.model_dump(mode="json", exclude_none=True, exclude={"tile"}))
    halo = box(*hb)
    roads = [r.model_dump(mode="json") for r in edits.roads if LineString(r.points).intersects(halo)]
    return {
        "fields": fields,
        "region": edits.region.model_dump(mode="json", exclude_none=True),
        "roads": roads,
    }


def tile_edits_version(edits: Edits, tile: Tile, parts=None) -> str:
    """A short hash of the edits touching ``tile`` (its Dagster data version); ``parts``:
    only those parts (:func:`edits_for_tile`)."""
    blob = json.dumps(edits_for_tile(edits, tile, parts), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(blob.encode()).hexdigest()[:16]
