"""The crop registry: every fact about a crop, read from one table (paper sec. 5.1-5.3, sec. 7).

The built-in table is the package's ``data/templates/crops.yaml``; a region config's
``crops:`` overrides keys of a built-in crop or declares a new one.  Every stage reads the
same :class:`CropParams`:

* template matching (sec. 5.1): ``template`` (a built-in patch), ``has_plants`` and
  ``vitality`` (the GRVI gate, ground colours);
* layout (sec. 5.2): ``row_spacing_m``; plant placement (sec. 5.3): ``plant_spacing_m``,
  ``coverage_radius_m``, ``stages``, ``stage_height_m``;
* vitality (sec. 5.3): ``vitality`` (false: no vitality map, fig. 4);
* plant models (:mod:`farm_pipeline.scene.plants`): ``model``, the procedural model family
  (``corn_v1``, ``wheat_v1``, ...; null: no plant model) drawn at the crop's own growth
  stages, so a new crop with an existing family is configuration only; ``ripe_stage``: the
  stage number of the crop's ripe / senescent models (issue 21; chosen per field by the
  appearance fit, :mod:`farm_pipeline.fields.appearance`);
* the synthetic farm generator (:mod:`farm_pipeline.synth.farm`): ``synth``, the crop's
  colours and visible row spacing in generated imagery.

The table of a region is a plain ``{crop name: CropParams}`` dict; fields are mapped to it
by crop name (:func:`field_crops`), never by template name.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Any, Mapping

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from farm_pipeline.data import data_path
from farm_pipeline.core.errors import ConfigError

__all__ = [
    "CROPS_YAML",
    "NOT_CROPS",
    "CropParams",
    "load_crop_table",
    "builtin_crop_table",
    "template_pixel_size_m",
    "field_crops",
]

#: The built-in crop registry (package data).
CROPS_YAML = data_path("templates", "crops.yaml")
#: Labels that name no crop (no plant model, no error).
NOT_CROPS = frozenset({"background", "none", ""})
_SYNTH_KEYS = frozenset({"spacing", "cover", "healthy", "weak", "soil", "nir", "contrast"})


class CropParams(BaseModel):
    """Layout parameters P_l of one crop (eq. 2, sec. 5.2-5.3) and its plant model family."""

    model_config = ConfigDict(extra="forbid")

    name: str
    template: str | None = None
    row_spacing_m: float = Field(gt=0)
    plant_spacing_m: float | None = Field(default=None, gt=0)
    coverage_radius_m: float = Field(0.3, gt=0)
    stages: list[tuple[float, float, int]] = Field(default_factory=list)
    stage_height_m: dict[int, float] = Field(default_factory=dict)
    model: str | None = None
    ripe_stage: int | None = Field(default=None, ge=1)
    residue: bool = False
    vitality: bool = True
    synth: dict[str, Any] | None = None

    @property
    def has_plants(self) -> bool:
        """Whether the crop is a living canopy drawn with plant instances (harvested land and bare
        soil are not; a ``residue`` crop's stubble rows are placed but are no canopy)."""
        return self.plant_spacing_m is not None and bool(self.model) and not self.residue

    @property
    def places_instances(self) -> bool:
        """Whether plant instances are laid along the crop's rows (a canopy or stubble rows)."""
        return self.plant_spacing_m is not None and bool(self.model)

    @property
    def model_stages(self) -> tuple[tuple[int, float, float], ...]:
        """``(stage, v_low, v_high)`` of the plant models, in the order stages are tested;
        a crop without stages has one model stage over all vitalities (stubble)."""
        if not self.stages:
            return ((1, 0.0, 1.0),)
        return tuple((int(s), float(lo), float(hi)) for lo, hi, s in self.stages)

    @property
    def all_model_stages(self) -> tuple[tuple[int, float, float], ...]:
        """:attr:`model_stages` plus the ripe / senescent stage (issue 21) over all vitalities,
        when the crop has one: every stage a plant model is built for."""
        green = self.model_stages
        if self.ripe_stage is None or any(s == self.ripe_stage for s, _, _ in green):
            return green
        return green + ((int(self.ripe_stage), 0.0, 1.0),)

    def ripe_view(self) -> "CropParams":
        """The crop drawn only at its ripe stage (one interval over all vitalities): what the
        appearance fit measures to decide whether a field looks ripe (sec. 5.3, issue 21)."""
        if self.ripe_stage is None:
            raise ValueError(f"crop {self.name!r} has no ripe_stage")
        return self.model_copy(update={"stages": [(0.0, 1.0, int(self.ripe_stage))]})

    def model_post_init(self, __context) -> None:
        for lo, hi, _ in self.stages:
            if not (0.0 <= lo < hi <= 1.0):
                raise ValueError(f"stage interval [{lo}, {hi}] must satisfy 0 <= low < high <= 1")
        if self.ripe_stage is not None:
            if not self.model:
                raise ValueError("ripe_stage needs a plant model")
            green = [int(st) for _, _, st in self.stages]
            if int(self.ripe_stage) in green and green != [int(self.ripe_stage)]:
                raise ValueError(f"ripe_stage {self.ripe_stage} is also a growing stage of the vitality intervals")
        if self.synth is not None and set(self.synth) != _SYNTH_KEYS:
            raise ValueError(f"synth needs exactly the keys {sorted(_SYNTH_KEYS)}, got {sorted(self.synth)}")
        if self.model is not None:
            from farm_pipeline.scene.plants import MODEL_FAMILIES  # plants reads this module: import when used

            if self.model not in MODEL_FAMILIES:
                raise ValueError(f"model {self.model!r} is no plant model family; known: {sorted(MODEL_FAMILIES)}")


@lru_cache(maxsize=8)
def _read(path: str) -> dict:
    p = Path(path)
    if not p.is_file():
        raise ConfigError(p, "crop parameter file does not exist")
    try:
        data = yaml.safe_load(p.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise ConfigError(p, f"not valid YAML: {exc}") from None
    if not isinstance(data, dict) or not isinstance(data.get("crops"), dict):
        raise ConfigError(p, "expected a mapping with a 'crops:' mapping")
    return data


def load_crop_table(path: str | Path | None = None, overrides: dict | None = None) -> dict[str, CropParams]:
    """Crop parameters from ``crops.yaml`` (default: the built-in one), plus overrides.

    Parameters
    ----------
    path : path, optional
    overrides : dict, optional
        ``{crop: {key: value}}`` (a region config's ``crops:``); a new crop needs at least
        ``row_spacing_m``.

    Raises
    ------
    ConfigError
        Missing file, bad YAML or invalid parameters (the message names crop and key).
    """
    p = Path(path) if path is not None else CROPS_YAML
    data = _read(str(p))
    raw = {k: dict(v or {}) for k, v in data["crops"].items()}
    for k, v in (overrides or {}).items():
        raw.setdefault(k, {}).update(v or {})
    out = {}
    for name, v in raw.items():
        try:
            out[name] = CropParams(name=name, **v)
        except (ValidationError, ValueError, TypeError) as exc:
            raise ConfigError(p, f"crops.{name}: {exc}") from None
    return out


@lru_cache(maxsize=1)
def _builtin() -> dict[str, CropParams]:
    return load_crop_table()


def builtin_crop_table() -> dict[str, CropParams]:
    """The built-in table (read once per process; a new dict, shared read-only entries)."""
    return dict(_builtin())


def template_pixel_size_m(path: str | Path | None = None) -> float:
    """Ground pixel size of the table's template patches."""
    return float(_read(str(Path(path) if path is not None else CROPS_YAML)).get("template_pixel_size_m", 0.5))


def field_crops(field_subcategories) -> dict[int, str]:
    """``{field_id: crop name}`` of a ``field_subcategories`` table (its ``crop`` column).

    The one bridge from template matching to the stages that need crop parameters: a
    template's name (``subcategory``) may differ from the crop it stands for.
    """
    if field_subcategories is None or len(field_subcategories) == 0:
        return {}
    return {int(f): c for f, c in zip(field_subcategories["field_id"], field_subcategories["crop"])
            if isinstance(c, str)}
