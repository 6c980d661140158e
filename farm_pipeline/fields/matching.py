"""Crop templates and texture matching of fields (paper sec. 5.1).

"For each crop type, we select a representative square region from satellite images
containing that crop ... We leverage the extracted feature values from the segmented areas
and compute the cosine similarity between these features and the template features. This
allows us to assign each segmented region to the most matched template."

* Six built-in templates (soybean, wheat, corn, sugarcane, harvested, bare soil) ship in
  the package data ``farm_pipeline/data/templates/`` with their crop parameters (``crops.yaml``).
* A region config may declare its own templates as square windows of its own image
  (``templates:`` of :class:`farm_pipeline.core.config.RegionConfig`) and pick the subset a
  scene uses (``template_subset``); ``crops:`` overrides crop parameters.
* Features are :func:`farm_pipeline.segmentation.features.batch_region_features` (GLCM, LBP, colour,
  oriented-filter energies: the one feature module shared with the region classifier),
  compared by :func:`farm_pipeline.segmentation.features.cosine_similarity` after standardising every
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

from farm_pipeline.core.croptable import CropParams, builtin_crop_table, load_crop_table, template_pixel_size_m
from farm_pipeline.data import data_path
from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.core.geo import pixel_size_of
from farm_pipeline.environment.ground import GrassParams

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
    "field_ground_colours",
    "grvi",
    "GRVI_VEGETATED",
    "scene_templates",
    "classify_fields",
]

#: Folder of the built-in templates and crops.yaml (package data).
TEMPLATE_DIR = data_path("templates")
#: Crops of the registry with a built-in template patch, in registry order.
BUILTIN_CROPS = tuple(n for n, p in builtin_crop_table().items() if p.template)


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


@dataclass(frozen=True)
class Template:
    """One texture template: a square RGB patch and the crop it stands for."""

    name: str
    crop: str
    rgb: np.ndarray
    pixel_size: float
    source: str
    window: tuple[int, int, int] | None = None  # (row, col, size) in the tile, for scene templates

    @property
    def builtin(self) -> bool:
        """A patch of the built-in library (not the region's image)."""
        return str(self.source).startswith(str(TEMPLATE_DIR))

    @property
    def mean_colour(self) -> np.ndarray:
        return self.rgb.reshape(-1, self.rgb.shape[-1])[:, :3].mean(0).astype(np.float64)

    @property
    def label(self) -> str:
        """Where the template came from, without machine-specific paths."""
        if self.builtin:
            return f"builtin:{Path(self.source).name}"
        if self.window is None and ("/" in str(self.source) or "\\" in str(self.source)):
            return f"region window of {Path(self.source).name}"
        return str(self.source)


def builtin_templates(subset: Iterable[str] | None = None, table: dict[str, CropParams] | None = None) -> list[Template]:
    """The built-in templates (optionally a subset, in the given order).

    Raises
    ------
    ConfigError
        An unknown name in ``subset`` or a missing template image.
    """
    table = table or builtin_crop_table()
    px = template_pixel_size_m()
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
    from farm_pipeline.io.raster import _open, open_imagery  # local import: raster_io pulls rasterio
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
    from farm_pipeline.segmentation.features import region_features

    return np.stack([region_features(t.rgb, np.ones(t.rgb.shape[:2], bool), t.pixel_size) for t in templates])


#: GRVI above which a field is green vegetation (Motohashi et al. 2010: GRVI > 0 green plants,
#: < 0 soil, water, senescent canopy); a small margin keeps grey-green soils out.
GRVI_VEGETATED = 0.02


def grvi(rgb: np.ndarray, mask: np.ndarray | None = None) -> float:
    """Green-Red Vegetation Index ``(G - R) / (G + R)`` of the mean colour of ``mask``.

    Motohashi, Tucker et al., *Green-Red Vegetation Index for remote sensing of vegetation
    phenology*, Remote Sensing 2(10), 2010: the visible-band counterpart of NDVI whose sign
    separates green vegetation (> 0) from soil and dry or senescent cover (< 0).
    """
    a = np.asarray(rgb)[..., :3].astype(np.float64)
    px = a.reshape(-1, 3) if mask is None else a[np.asarray(mask, bool)]
    if len(px) == 0:
        return math.nan
    r, g = px[:, 0].mean(), px[:, 1].mean()
    return float((g - r) / max(g + r, 1e-9))


def match_fields(rgb: np.ndarray, field_ids: np.ndarray, pixel_size: float, templates: list[Template],
                 min_area_px: int = 16, crop_table: dict[str, CropParams] | None = None,
                 grvi_vegetated: float | None = GRVI_VEGETATED,
                 template_features: np.ndarray | None = None, maps=None) -> pd.DataFrame:
    """Assign every field its most similar template (sec. 5.1, cosine similarity).

    With ``crop_table`` a vegetation test guards the texture match: a field whose GRVI
    (:func:`grvi`) exceeds ``grvi_vegetated`` is green vegetation and cannot be a crop
    without plants (harvested land, bare soil); it takes its most similar template among
    the planted crops instead (noted in ``note``).  Texture features are standardised per
    tile, so a template library from other imagery can rank a green field closest to bare
    soil; the GRVI sign does not depend on the library.

    Parameters
    ----------
    rgb : ndarray (H, W, 3) uint8
    field_ids : ndarray int (H, W)
        0 = not a field.
    pixel_size : float
    templates : list of Template
    min_area_px : int
        Smaller fields are reported with subcategory ``None`` and a note.
    maps : TextureMaps, optional
        :func:`farm_pipeline.segmentation.features.texture_maps` of ``rgb``, when the caller
        has it already (the per-pixel maps are most of the feature cost).

    Returns
    -------
    DataFrame
        ``field_id, subcategory, crop, similarity, sim_<template>..., note``.

    Raises
    ------
    InputError
        No templates, or mismatched shapes.
    """
    from farm_pipeline.segmentation.features import batch_region_features, cosine_similarity

    if not templates:
        raise InputError("templates", "no templates to match against")
    ids_img = np.asarray(field_ids)
    if ids_img.shape != np.asarray(rgb).shape[:2]:
        raise InputError("field_ids", f"shape {ids_img.shape} does not match image {np.asarray(rgb).shape[:2]}")
    cols = ["field_id", "subcategory", "crop", "similarity"] + [f"sim_{t.name}" for t in templates] + ["note"]
    present, counts = np.unique(ids_img[ids_img > 0], return_counts=True)
    if len(present) == 0:
        return pd.DataFrame(columns=cols)
    T = _template_features(templates) if template_features is None else np.asarray(template_features)
    big = present[counts >= min_area_px]
    rows = []
    if len(big):
        lab = np.where(np.isin(ids_img, big), ids_img, 0).astype(np.int32)
        fids, F = batch_region_features(rgb, lab, pixel_size, maps=maps)
        both = np.concatenate([T, F])
        S = cosine_similarity(F, T, center=both.mean(0), scale=both.std(0))
        planted = np.array([crop_table is not None and t.crop in crop_table and crop_table[t.crop].has_plants
                            for t in templates])
        gate = crop_table is not None and grvi_vegetated is not None and planted.any()
        if gate:
            from scipy import ndimage

            g = np.asarray(rgb)[..., :3].astype(np.float64)
            mr = ndimage.mean(g[..., 0], lab, fids)
            mg = ndimage.mean(g[..., 1], lab, fids)
            gv = (np.asarray(mg) - np.asarray(mr)) / np.maximum(np.asarray(mg) + np.asarray(mr), 1e-9)
        for i, (fid, s) in enumerate(zip(fids, S)):
            j = int(np.argmax(s))
            note = ""
            if gate and not planted[j] and gv[i] > grvi_vegetated:
                j = int(np.flatnonzero(planted)[np.argmax(s[planted])])
                note = f"green (GRVI {gv[i]:.3f} > {grvi_vegetated}): best planted template"
            rows.append([int(fid), templates[j].name, templates[j].crop, float(s[j])] + [float(x) for x in s] + [note])
    for fid, n in zip(present, counts):
        if n < min_area_px:
            rows.append([int(fid), None, None, math.nan] + [math.nan] * len(templates)
                        + [f"field too small for texture matching ({n} px < {min_area_px})"])
    return pd.DataFrame(rows, columns=cols).sort_values("field_id").reset_index(drop=True)


def field_ground_colours(field_subcategories) -> dict:
    """``{field_id: (r, g, b)}``: the ground under each field that :func:`classify_fields`
    recorded (``ground_r/g/b``); empty for a table without those columns."""
    if field_subcategories is None or len(field_subcategories) == 0 or "ground_r" not in field_subcategories:
        return {}
    g = field_subcategories[["ground_r", "ground_g", "ground_b"]].to_numpy(np.float64)
    return {int(f): g[i] for i, f in enumerate(field_subcategories["field_id"]) if np.isfinite(g[i]).all()}


#: the template's fine texture is what a Gaussian of this sigma (m) removes
TEXTURE_HIGHPASS_M = 4.0


def template_texture_axis(t: Template) -> np.ndarray:
    """Colour offset of one standard deviation of a template's fine texture (issue 21).

    The template's pixels minus their Gaussian blur (sigma :data:`TEXTURE_HIGHPASS_M`): the
    first principal axis of their colour covariance times the square root of its eigenvalue,
    signed so that the offset brightens (sum of channels >= 0).  The tillage texture of bare
    and harvested fields (:func:`farm_pipeline.environment.ground.tillage_texture`) has this
    colour and amplitude.
    """
    rgb = np.asarray(t.rgb, np.float32)[..., :3]
    sig = TEXTURE_HIGHPASS_M / float(t.pixel_size)
    if min(rgb.shape[:2]) < 4:
        return np.zeros(3)
    hp = (rgb - cv2.GaussianBlur(rgb, (0, 0), sig, borderType=cv2.BORDER_REFLECT)).reshape(-1, 3).astype(np.float64)
    w, v = np.linalg.eigh(np.cov(hp.T))
    axis = v[:, -1] * math.sqrt(max(float(w[-1]), 0.0))
    return axis if axis.sum() >= 0 else -axis


def field_texture_axes(field_subcategories) -> dict:
    """``{field_id: (r, g, b)}``: the template texture offset :func:`classify_fields` recorded
    (``ground_tex_r/g/b``) where it is not zero; empty for a table without those columns."""
    if field_subcategories is None or len(field_subcategories) == 0 or "ground_tex_r" not in field_subcategories:
        return {}
    g = field_subcategories[["ground_tex_r", "ground_tex_g", "ground_tex_b"]].to_numpy(np.float64)
    return {int(f): g[i] for i, f in enumerate(field_subcategories["field_id"])
            if np.isfinite(g[i]).all() and np.abs(g[i]).sum() > 0}


def _inscribed_square(mask: np.ndarray, max_size: int) -> tuple[int, int, int] | None:
    """(row, col, size) of a large square inside ``mask`` (centred on the farthest-inside pixel)."""
    d = cv2.distanceTransform(np.pad(mask, 1).astype(np.uint8), cv2.DIST_L2, 5)[1:-1, 1:-1]
    r, c = np.unravel_index(int(np.argmax(d)), d.shape)
    half = int(min(d[r, c] / math.sqrt(2.0), max_size / 2.0))
    if half < 1:
        return None
    size = 2 * half
    r0, c0 = max(0, r - half), max(0, c - half)
    r0, c0 = min(r0, mask.shape[0] - size), min(c0, mask.shape[1] - size)
    return int(r0), int(c0), int(size)


def scene_templates(rgb: np.ndarray, field_ids: np.ndarray, pixel_size: float, match: pd.DataFrame,
                    templates: list[Template], *, max_size_m: float = 96.0, min_size_m: float = 12.0,
                    crop_table: dict[str, CropParams] | None = None,
                    min_similarity: float = 0.3) -> list[Template]:
    """Templates cut from the scene itself: the paper's "representative square region" per crop.

    Sec. 5.1 has the user pick, for every crop type, a square region of the satellite image
    that contains it.  Where a region declares no window for a subcategory, this picks it
    automatically: after a first match against the library, the template is replaced by the
    largest square (``min_size_m`` .. ``max_size_m``) inside the field matched to it with the
    highest similarity.  Only the built-in library's templates are replaced (a region's own
    windows never are); a template no field matched is kept.  An exemplar must match with similarity >= ``min_similarity`` and, with
    ``crop_table``, agree with the crop on the GRVI test (green for a planted crop, not green
    for one without plants), so one doubtful field cannot teach a wrong template to the rest.
    """
    ids = np.asarray(field_ids)
    out = []
    lo_px, hi_px = max(4, int(round(min_size_m / pixel_size))), max(8, int(round(max_size_m / pixel_size)))
    for t in templates:
        if not t.builtin:
            out.append(t)
            continue
        cand = match[(match["subcategory"] == t.name) & (match["similarity"].astype(float) >= min_similarity)]
        new = None
        planted = crop_table[t.crop].has_plants if crop_table is not None and t.crop in crop_table else None
        for fid in cand.sort_values("similarity", ascending=False)["field_id"].head(5):
            fm = ids == int(fid)
            if planted is not None and (grvi(rgb, fm) > GRVI_VEGETATED) != planted:
                continue
            rr, cc = np.nonzero(fm)
            r0, c0 = rr.min(), cc.min()
            sq = _inscribed_square(fm[r0:rr.max() + 1, c0:cc.max() + 1], hi_px)
            if sq is None or sq[2] < lo_px:
                continue
            r, c, n = sq
            patch = np.ascontiguousarray(np.asarray(rgb)[r0 + r:r0 + r + n, c0 + c:c0 + c + n, :3]).astype(np.uint8)
            new = Template(t.name, t.crop, patch, float(pixel_size), f"scene field {int(fid)}",
                           (int(r0 + r), int(c0 + c), int(n)))
            break
        out.append(new or t)
    return out


def _features_in_scene(rgb: np.ndarray, pixel_size: float, templates: list[Template], maps=None) -> np.ndarray:
    """Template features; those cut from the tile are measured in the tile (one batch, the
    fields' code path), so a scene template sees the same neighbourhood as its field did."""
    from farm_pipeline.segmentation.features import batch_region_features

    T = [None] * len(templates)
    lab = np.zeros(np.asarray(rgb).shape[:2], np.int32)
    for i, t in enumerate(templates):
        if t.window is None:
            T[i] = _template_features([t])[0]
        else:
            r, c, n = t.window
            lab[r:r + n, c:c + n] = i + 1
    if lab.any():
        ids, F = batch_region_features(rgb, lab, pixel_size, maps=maps)
        for j, i in enumerate(ids):
            T[int(i) - 1] = F[j]
    return np.stack(T)


def classify_fields(rgb: np.ndarray, field_ids: np.ndarray, pixel_size: float, templates: list[Template],
                    crop_table: dict[str, CropParams], *, scene_pass: bool = True, soil_colour=None,
                    crop_edits: dict[int, str] | None = None, **kw) -> tuple[pd.DataFrame, list[Template]]:
    """Sec. 5.1 for one tile: match, cut scene templates, match again; ground colour per field.

    ``crop_edits`` (field id -> crop, the user's) override the match (column ``edited``).
    Returns the :func:`match_fields` table with the ground colour under each field
    (``ground_r, ground_g, ground_b``: the mean colour of the matched template for crops
    without plants, else the tile's soil colour: the bare-soil template's mean colour when
    it was cut from the scene or is a region window, ``soil_colour`` (default: the grass
    layer's) otherwise), for those crops also the template's fine texture
    (``ground_tex_r, ground_tex_g, ground_tex_b``: :func:`template_texture_axis`, 0 for planted
    crops; the tillage texture of the ground, issue 21) and ``template_source``, and the
    templates used.
    """
    from farm_pipeline.segmentation.features import texture_maps

    # the per-pixel texture maps of the tile, once for the three feature batches below
    maps = kw.pop("maps", None) or (texture_maps(rgb, pixel_size) if np.asarray(field_ids).any() else None)
    match = match_fields(rgb, field_ids, pixel_size, templates, crop_table=crop_table, maps=maps, **kw)
    used = templates
    if scene_pass and len(match):
        used = scene_templates(rgb, field_ids, pixel_size, match, templates, crop_table=crop_table)
        if any(a is not b for a, b in zip(used, templates)):
            match = match_fields(rgb, field_ids, pixel_size, used, crop_table=crop_table,
                                 template_features=_features_in_scene(rgb, pixel_size, used, maps=maps),
                                 maps=maps, **kw)
    match = match.copy()
    match["edited"] = False
    for fid, crop in (crop_edits or {}).items():
        sel = match["field_id"] == fid
        if crop and sel.any():
            match.loc[sel, ["subcategory", "crop", "edited"]] = [crop, crop, True]
    by_name = {t.name: t for t in used}
    by_crop = {t.crop: t for t in used}
    soil = next((t.mean_colour for t in used if t.crop == "bare_soil" and not t.builtin),
                np.asarray(GrassParams().soil_colour if soil_colour is None else soil_colour, np.float64))
    ground = np.tile(soil, (len(match), 1))
    tex = np.zeros((len(match), 3))
    for i, (sub, crop) in enumerate(zip(match["subcategory"], match["crop"])):
        p = crop_table.get(crop) if isinstance(crop, str) else None
        t = by_name.get(sub) if isinstance(sub, str) else None
        t = t or (by_crop.get(crop) if isinstance(crop, str) else None)
        if p is not None and not p.vitality and t is not None:
            ground[i] = t.mean_colour
            tex[i] = template_texture_axis(t)
    for j, ch in enumerate("rgb"):
        match[f"ground_{ch}"] = ground[:, j].astype(np.float32) if len(match) else pd.Series(dtype="float32")
        match[f"ground_tex_{ch}"] = tex[:, j].astype(np.float32) if len(match) else pd.Series(dtype="float32")
    match["template_source"] = [by_name[x].label if isinstance(x, str) and x in by_name else None
                                for x in match["subcategory"]]
    return match, used
