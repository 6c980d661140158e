"""The paper's baseline: a game engine's foliage-tool scatter in the classified areas (sec. 8.1).

"This baseline method utilized the Unreal Engine's built-in vegetation system to scatter
plants randomly within classified crop and forest areas, while enhancing vegetation
layout diversity through jitter operations and model replacement functionalities."

Given the *same* classified masks as the full pipeline (field ids with their crop
subcategory, tree region ids), the baseline

* scatters each field's plants uniformly at random over its mask (no rows, no image
  direction), at the crop's planting density ``1 / (row_spacing * plant_spacing)`` so it
  draws as many plants as the row layout would;
* varies the models as a foliage tool's model replacement does: per plant a random
  vitality in [0, 1] (hence a random growth stage and colour bin of the crop's models),
  a random yaw in [0, 2 pi) and a scale jitter;
* scatters trees uniformly over every tree region (clustered or linear alike) at the
  density of one crown disc per ``pi r^2`` of tree area, with jittered crown radius and
  height and a random species, without overlap tests (paint-brush scatter).

The outputs have exactly the schemas of the real PLMs (:data:`farm_pipeline.fields.placement.PLANT_COLUMNS`
for crops, :data:`farm_pipeline.environment.trees.TREE_COLUMNS` + geometry for trees), so the same scene
builder and renderer draw them.  Randomness: ``seeding.rng(seed, tile_key, "baseline", ...)``.
"""

from __future__ import annotations

import math
from typing import Mapping

import numpy as np
import pandas as pd
from pydantic import BaseModel, ConfigDict, Field

from farm_pipeline.core.errors import InputError
from farm_pipeline.core.geo import pixel_to_world
from farm_pipeline.core.seeding import rng as _rng

__all__ = ["BaselineParams", "baseline_crop_instances", "baseline_tree_points", "BASELINE_VERSION"]

BASELINE_VERSION = "1"


class BaselineParams(BaseModel):
    """Parameters of the foliage-tool baseline.

    Attributes
    ----------
    density_factor : float
        Plants per m^2 relative to the crop's row-layout density.
    scale_jitter : float
        Scale uniform in ``[1 - j, 1 + j]``.
    tree_density_factor : float
        Trees per crown disc area of the tree regions.
    crown_radius_m : float
        Mean crown radius (the full pipeline's estimate is passed here for a fair comparison).
    crown_radius_jitter, height_ratio, height_jitter : float
        As :class:`farm_pipeline.environment.trees.TreeParams`.
    species : tuple of str
        Tree model ids to replace among, uniformly.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    density_factor: float = Field(1.0, gt=0, le=10)
    scale_jitter: float = Field(0.2, ge=0, lt=1)
    tree_density_factor: float = Field(1.0, gt=0, le=10)
    crown_radius_m: float = Field(3.0, ge=0.2, le=30)
    crown_radius_jitter: float = Field(0.15, ge=0, lt=1)
    height_ratio: float = Field(2.6, gt=0)
    height_jitter: float = Field(0.15, ge=0, lt=1)
    species: tuple[str, ...] = ("broadleaf_a", "broadleaf_b", "conifer_a")


def _empty_plants() -> pd.DataFrame:
    from farm_pipeline.fields.placement import PLANT_COLUMNS

    return pd.DataFrame({c: pd.Series(dtype="float64") for c in PLANT_COLUMNS})


def baseline_crop_instances(field_ids, pixel_size: float, transform, field_crop: Mapping[int, str],
                            crop_table: Mapping, *, seed: int = 0, tile_key: str = "",
                            params: BaselineParams | None = None, dem=None, keep=None,
                            field_vitality: Mapping[int, float] | None = None) -> pd.DataFrame:
    """Crop instances scattered uniformly inside each field (the baseline's crops).

    Parameters
    ----------
    field_ids : ndarray int (H, W)
        The classified field masks (0 = no field), as the full pipeline uses.
    pixel_size : float
    transform : Affine
        Pixel-corner transform of ``field_ids``.
    field_crop : mapping field id -> crop name
        The crop of each field (fields without a known crop or without plants get none).
    crop_table : mapping name -> CropParams
    seed, tile_key : seed the generators per field.
    params : BaselineParams
    dem : ndarray (H, W), optional
        Terrain height for ``z``.
    keep : callable, optional
        ``keep(x, y) -> bool`` anchor filter (the tile core).
    field_vitality : mapping field id -> vitality, optional
        The *fair* baseline (Table 2 row ``baseline_fair``): every plant of a field gets that
        field's vitality (the mean of the full pipeline's vitality map over the field), so the
        baseline has the same per-field colour freedom as Ours; without it (the paper's
        baseline) each plant draws a vitality uniformly in [0, 1].

    Returns
    -------
    DataFrame with :data:`farm_pipeline.fields.placement.PLANT_COLUMNS`.
    """
    from farm_pipeline.fields.matching import stage_of

    p = params or BaselineParams()
    ids = np.asarray(field_ids)
    if ids.ndim != 2:
        raise InputError("field_ids", f"expected (H, W), got shape {ids.shape}")
    if not pixel_size or pixel_size <= 0:
        raise InputError("pixel_size", f"must be > 0, got {pixel_size!r}")
    H, W = ids.shape
    flat = ids.ravel()
    order = np.argsort(flat, kind="stable")
    sorted_ids = flat[order]
    parts = []
    for fid in [int(f) for f in np.unique(flat) if f > 0]:
        sub = field_crop.get(fid)
        crop = crop_table.get(sub) if sub is not None else None
        if crop is None or crop.plant_spacing_m is None or crop.residue:  # the foliage tool scatters crops only
            continue
        lo, hi = np.searchsorted(sorted_ids, [fid, fid + 1])
        pix = order[lo:hi]
        area = len(pix) * pixel_size * pixel_size
        n = int(round(p.density_factor * area / (crop.row_spacing_m * crop.plant_spacing_m)))
        if n <= 0:
            continue
        g = _rng(seed, tile_key, "baseline", "crops", fid)
        pick = pix[g.integers(0, len(pix), n)]
        cols = (pick % W) + g.random(n)  # jitter inside the pixel (pixel-corner coordinates)
        rows = (pick // W) + g.random(n)
        x, y = pixel_to_world(transform, cols, rows, centre=False)
        if keep is not None:
            kk = np.asarray(keep(x, y), bool)
            cols, rows, x, y = cols[kk], rows[kk], x[kk], y[kk]
            n = len(x)
            if n == 0:
                continue
        v = g.random(n).astype(np.float32) if crop.vitality else np.full(n, np.nan, np.float32)
        if crop.vitality and field_vitality is not None and np.isfinite(field_vitality.get(fid, np.nan)):
            v = np.full(n, float(field_vitality[fid]), np.float32)
        stage = stage_of(np.nan_to_num(v, nan=-1.0), crop.stages)
        h_stage = np.array([crop.stage_height_m.get(int(s), np.nan) for s in range(int(stage.max(initial=0)) + 1)])
        height = np.where(stage > 0, h_stage[stage] * (0.85 + 0.3 * np.nan_to_num(v)), np.nan)
        scale = g.uniform(1.0 - p.scale_jitter, 1.0 + p.scale_jitter, n)
        yaw = g.uniform(0.0, 2 * math.pi, n)
        if dem is not None:
            z = np.asarray(dem, np.float64)[np.clip(rows.astype(np.int64), 0, H - 1),
                                            np.clip(cols.astype(np.int64), 0, W - 1)]
        else:
            z = np.full(n, np.nan)
        parts.append(pd.DataFrame({
            "field_id": np.full(n, fid, np.int32), "crop": crop.name, "model": crop.model,
            "stage": stage.astype(np.int16), "vitality": v, "yaw": yaw.astype(np.float32),
            "scale": scale.astype(np.float32), "height_m": height.astype(np.float32), "x": x, "y": y, "z": z}))
    if not parts:
        return _empty_plants()
    return pd.concat(parts, ignore_index=True)


def baseline_tree_points(tree_region_ids, pixel_size: float, transform, crs, *, seed: int = 0,
                         tile_key: str = "", params: BaselineParams | None = None, dem=None,
                         keep_bounds: tuple[float, float, float, float] | None = None):
    """Trees scattered uniformly over all tree regions (the baseline's trees).

    Returns
    -------
    GeoDataFrame with :data:`farm_pipeline.environment.trees.TREE_COLUMNS` (``source = 'baseline'``).
    """
    import geopandas as gpd

    from farm_pipeline.environment.trees import TREE_COLUMNS

    p = params or BaselineParams()
    ids = np.asarray(tree_region_ids)
    if ids.ndim != 2:
        raise InputError("tree_region_ids", f"expected (H, W), got shape {ids.shape}")
    if not pixel_size or pixel_size <= 0:
        raise InputError("pixel_size", f"must be > 0, got {pixel_size!r}")
    H, W = ids.shape
    pix = np.flatnonzero(ids.ravel() > 0)
    area = len(pix) * pixel_size * pixel_size
    n = int(round(p.tree_density_factor * area / (math.pi * p.crown_radius_m ** 2)))
    g = _rng(seed, tile_key, "baseline", "trees")
    if n <= 0 or len(pix) == 0:
        df = pd.DataFrame({c: pd.Series(dtype=t) for c, t in zip(
            TREE_COLUMNS, ["int64", "float64", "float64", "float64", "float64", "float64", "object", "object",
                           "int64"])})
        return gpd.GeoDataFrame(df, geometry=gpd.GeoSeries([], crs=crs), crs=crs)
    pick = pix[g.integers(0, len(pix), n)]
    cols = (pick % W) + g.random(n)
    rows = (pick // W) + g.random(n)
    crown = p.crown_radius_m * np.clip(1.0 + p.crown_radius_jitter * g.standard_normal(n), 0.6, 1.4)
    height = crown * p.height_ratio * np.clip(1.0 + p.height_jitter * g.standard_normal(n), 0.6, 1.5)
    species = np.asarray(p.species, object)[g.integers(0, len(p.species), n)]
    region = ids.ravel()[pick].astype(np.int64)
    from farm_pipeline.environment.trees import tree_points_table

    return tree_points_table(cols, rows, crown, height, species, "baseline", region, transform=transform, crs=crs,
                             dem=dem, keep_bounds=keep_bounds)
