"""Crop templates and texture matching of fields (paper sec. 5.1).

"For each crop type, we select a representative square region from satellite images
containing that crop ... We leverage the extracted feature values from the segmented areas
and compute the cosine similarity between these features and the template features. This
allows us to assign each segmented region to the most matched template."

* Six built-in templates (soybean, wheat, corn, sugarcane, harvested, bare soil) ship in
  ``data_samples/templates/`` with their crop parameters (``crops.yaml``).
* A region config may declare its own templates as square windows of its own image
  (``templates:`` of :class:`farm_pipeline.config.RegionConfig`) and pick the subset a
  scene uses (``template_subset``); ``crops:`` overrides crop parameters.
* Features are :func:`farm_pipeline.features.batch_region_features` (GLCM, LBP, colour,
  oriented-filter energies: the one feature module shared with the region classifier),
  compared by :func:`farm_pipeline.features.cosine_similarity` after standardising every
  feature over the templates and the fields of the tile together.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable

import cv2
import numpy as np
import pandas as pd
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from ..errors import ConfigError, InputError
from ..geo import pixel_size_of

__all__ = [
    "TEMPLATE_DIR",
    "BUILTIN_CROPS",
    "CropParams",
    "Template",
    "load_crop_table",
    "builtin_templates",
    "template_from_window",
    "region_templates",
    "match_fields",
    "stage_of",
]

#: Folder of the built-in templates and crops.yaml.
TEMPLATE_DIR = Path(__file__).resolve().parents[2] / "data_samples" / "templates"
BUILTIN_CROPS = ("soybean", "wheat", "corn", "sugarcane", "harvested", "bare_soil")


class CropParams(BaseModel):
    """Layout parameters P_l of one crop / subcategory (eq. 2, sec. 5.2-5.3)."""

    model_config = ConfigDict(extra="forbid")

    name: str
    template: str | None = None
    row_spacing_m: float = Field(gt=0)
    plant_spacing_m: float | None = Field(default=None, gt=0)
    coverage_radius_m: float = Field(0.3, gt=0)
    stages: list[tuple[float, float, int]] = Field(default_factory=list)
    stage_height_m: dict[int, float] = Field(default_factory=dict)
    model: str | None = None
    vitality: bool = True

    def model_post_init(self, __context) -> None:
        for lo, hi, _ in self.stages:
            if not (0.0 <= lo < hi <= 1.0):
                raise ValueError(f"stage interval [{lo}, {hi}] must satisfy 0 <= low < high <= 1")


def stage_of(v: np.ndarray, stages: list[tuple[float, float, int]]) -> np.ndarray:
    """Growth stage per vitality value (first interval with ``low <= v <= high``); 0 if none."""
    v = np.asarray(v, np.float64)
    out = np.zeros(v.shape, np.int16)
    done = np.zeros(v.shape, bool)
    for lo, hi, st in stages:
        sel = ~done & (v >= lo) & (v <= hi)
        out[sel] = st
        done |= sel
    return out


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
    p = Path(path) if path is not None else TEMPLATE_DIR / "crops.yaml"
    if not p.is_file():
        raise ConfigError(p, "crop parameter file does not exist")
    try:
        data = yaml.safe_load(p.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        raise ConfigError(p, f"not valid YAML: {exc}") from None
    if not isinstance(data, dict) or not isinstance(data.get("crops"), dict):
        raise ConfigError(p, "expected a mapping with a 'crops:' mapping")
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


@dataclass(frozen=True)
class Template:
    """One texture template: a square RGB patch and the crop it stands for."""

    name: str
    crop: str
    rgb: np.ndarray
    pixel_size: float
    source: str


def builtin_templates(subset: Iterable[str] | None = None, table: dict[str, CropParams] | None = None) -> list[Template]:
    """The built-in templates (optionally a subset, in the given order).

    Raises
    ------
    ConfigError
        An unknown name in ``subset`` or a missing template image.
    """
    table = table or load_crop_table()
    meta = yaml.safe_load((TEMPLATE_DIR / "crops.yaml").read_text(encoding="utf-8"))
    px = float(meta.get("template_pixel_size_m", 0.5))
    names = list(subset) if subset is not None else [c for c in BUILTIN_CROPS]
    out = []
    for n in names:
        if n not in table or not table[n].template:
            raise ConfigError("template_subset", f"unknown built-in template {n!r}; known: {sorted(BUILTIN_CROPS)}")
        f = TEMPLATE_DIR / table[n].template
        img = cv2.imread(str(f), cv2.IMREAD_COLOR)
        if img is None:
            raise InputError(f, "template image missing or unreadable")
        out.append(Template(n, n, cv2.cvtColor(img, cv2.COLOR_BGR2RGB), px, str(f)))
    return out


def template_from_window(image: np.ndarray, name: str, col: int, row: int, size: int, pixel_size: float,
                         crop: str | None = None, source: str = "region image") -> Template:
    """A template cut as a square window of a region's own image (paper sec. 5.1).

    Parameters
    ----------
    image : ndarray (H, W, 3)
        The region image (or a window of it whose origin is (0, 0)).

    Raises
    ------
    ConfigError
        If the window is empty or not fully inside the image.
    """
    H, W = image.shape[:2]
    if size <= 4:
        raise ConfigError(f"templates.{name}", f"window size must be > 4 px, got {size}")
    if col < 0 or row < 0 or col + size > W or row + size > H:
        raise ConfigError(f"templates.{name}", f"window col={col} row={row} size={size} lies outside the "
                          f"{W} x {H} image")
    patch = np.ascontiguousarray(image[row : row + size, col : col + size, :3]).astype(np.uint8)
    return Template(name, crop or name, patch, float(pixel_size), source)


def region_templates(cfg, table: dict[str, CropParams] | None = None) -> list[Template]:
    """Templates a region uses: its own windows plus built-ins, filtered by ``template_subset``.

    Windows are read with a windowed rasterio read of the region's imagery (never the
    whole image).

    Raises
    ------
    ConfigError
        A window outside the image, or a subset name that names no template.
    """
    from ..raster_io import _open, open_imagery  # local import: raster_io pulls rasterio
    from rasterio.windows import Window

    table = table or load_crop_table(overrides=getattr(cfg, "crops", None))
    own: list[Template] = []
    if cfg.templates:
        info = open_imagery(cfg)
        for tw in cfg.templates:
            if tw.col + tw.size > info.width or tw.row + tw.size > info.height:
                raise ConfigError(f"templates.{tw.name}", f"window col={tw.col} row={tw.row} size={tw.size} lies "
                                  f"outside the {info.width} x {info.height} image {info.path}")
            crop = tw.crop or tw.name
            if crop not in table:
                raise ConfigError(f"templates.{tw.name}", f"crop {crop!r} has no parameters; add it under 'crops:'")
            with _open(info.path) as src:
                data = src.read(list(info.band_indexes[:3]), window=Window(tw.col, tw.row, tw.size, tw.size))
            if data.dtype != np.uint8:
                lo, hi = np.percentile(data, [0.5, 99.5])
                data = np.clip((data - lo) * 255.0 / max(hi - lo, 1e-6), 0, 255).astype(np.uint8)
            own.append(Template(tw.name, crop, np.moveaxis(data, 0, -1).copy(), pixel_size_of(info.transform),
                                info.path))
    own_names = {t.name for t in own}
    subset = cfg.template_subset
    if subset is None:
        builtin_names = [c for c in BUILTIN_CROPS if c not in own_names]
    else:
        unknown = [s for s in subset if s not in own_names and s not in BUILTIN_CROPS]
        if unknown:
            raise ConfigError("template_subset", f"names no template: {unknown}")
        builtin_names = [s for s in subset if s not in own_names]
        own = [t for t in own if t.name in subset]
    return own + builtin_templates(builtin_names, table)


def _template_features(templates: list[Template]) -> np.ndarray:
    from ..features import region_features

    return np.stack([region_features(t.rgb, np.ones(t.rgb.shape[:2], bool), t.pixel_size) for t in templates])


def match_fields(rgb: np.ndarray, field_ids: np.ndarray, pixel_size: float, templates: list[Template],
                 min_area_px: int = 16) -> pd.DataFrame:
    """Assign every field its most similar template (sec. 5.1, cosine similarity).

    Parameters
    ----------
    rgb : ndarray (H, W, 3) uint8
    field_ids : ndarray int (H, W)
        0 = not a field.
    pixel_size : float
    templates : list of Template
    min_area_px : int
        Smaller fields are reported with subcategory ``None`` and a note.

    Returns
    -------
    DataFrame
        ``field_id, subcategory, crop, similarity, sim_<template>..., note``.

    Raises
    ------
    InputError
        No templates, or mismatched shapes.
    """
    from ..features import batch_region_features, cosine_similarity

    if not templates:
        raise InputError("templates", "no templates to match against")
    ids_img = np.asarray(field_ids)
    if ids_img.shape != np.asarray(rgb).shape[:2]:
        raise InputError("field_ids", f"shape {ids_img.shape} does not match image {np.asarray(rgb).shape[:2]}")
    cols = ["field_id", "subcategory", "crop", "similarity"] + [f"sim_{t.name}" for t in templates] + ["note"]
    present, counts = np.unique(ids_img[ids_img > 0], return_counts=True)
    if len(present) == 0:
        return pd.DataFrame(columns=cols)
    T = _template_features(templates)
    big = present[counts >= min_area_px]
    rows = []
    if len(big):
        lab = np.where(np.isin(ids_img, big), ids_img, 0).astype(np.int32)
        fids, F = batch_region_features(rgb, lab, pixel_size)
        both = np.concatenate([T, F])
        S = cosine_similarity(F, T, center=both.mean(0), scale=both.std(0))
        for fid, s in zip(fids, S):
            j = int(np.argmax(s))
            rows.append([int(fid), templates[j].name, templates[j].crop, float(s[j])] + [float(x) for x in s] + [""])
    for fid, n in zip(present, counts):
        if n < min_area_px:
            rows.append([int(fid), None, None, math.nan] + [math.nan] * len(templates)
                        + [f"field too small for texture matching ({n} px < {min_area_px})"])
    return pd.DataFrame(rows, columns=cols).sort_values("field_id").reset_index(drop=True)
