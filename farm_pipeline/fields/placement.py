"""Crop instances along dense strands (paper sec. 5.2.2 end, sec. 5.3).

"By referencing the actual crop planting spacing and interpolating it into a
high-resolution mask, we can arrange crops to align their planting directions with the
input satellite image."  Every dense strand stands for ``k`` crop rows (see
:func:`farm_pipeline.fields.dense.strand_spacing`): the rows are the strand offset along
its normal by ``(j - (k - 1) / 2) * row_spacing`` for ``j = 0..k-1``, so the gaps between
evenly spaced strands are filled with rows at the real planting spacing.  Plants sit along
each row every ``plant_spacing_m`` (with a small seeded jitter), inside the field only.

Per plant: position (CRS x, y; z from the terrain if given), yaw from the row tangent
(radians, counter-clockwise from +x / east, plus a small jitter), vitality
``v = Vitality(x, y)`` (mean of the vitality map over the plant's coverage disk, sec. 5.3),
growth stage from the crop's vitality intervals (or its ripe stage where the appearance fit
found the field ripe, issue 21), height and a model scale.

Everything is vectorised over all plants of a field.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from farm_pipeline.core.croptable import CropParams
from farm_pipeline.core.geo import pixel_to_world
from farm_pipeline.fields.matching import stage_of
from farm_pipeline.fields.vitality import plant_vitality

__all__ = ["PLANT_COLUMNS", "crop_rows", "place_plants", "plants_frame", "plants_to_geodataframe"]

PLANT_COLUMNS = ["field_id", "crop", "model", "stage", "vitality", "yaw", "scale", "height_m", "x", "y", "z"]


def _resample_with_tangents(s: np.ndarray, step: float):
    seg = np.hypot(*np.diff(s, axis=0).T)
    cum = np.concatenate([[0], np.cumsum(seg)])
    L = cum[-1]
    if L <= 0:
        return np.zeros((0, 2)), np.zeros((0, 2))
    n = max(1, int(L / step))
    t = (np.arange(n) + 0.5) * (L / n)
    pts = np.stack([np.interp(t, cum, s[:, 0]), np.interp(t, cum, s[:, 1])], axis=1)
    i = np.clip(np.searchsorted(cum, t) - 1, 0, len(s) - 2)
    tan = (s[i + 1] - s[i]) / np.maximum(seg[i], 1e-9)[:, None]
    return pts, tan


def crop_rows(strands: list[np.ndarray], k: int, row_spacing_px: float, step_px: float = 1.0) -> list[np.ndarray]:
    """The ``k`` crop rows (polylines) each dense strand stands for (offsets along its normal)."""
    out = []
    offs = (np.arange(k) - (k - 1) / 2.0) * row_spacing_px
    for s in strands:
        if len(s) < 2:
            continue
        pts, tan = _resample_with_tangents(np.asarray(s, float), step_px)
        if len(pts) < 2:
            continue
        nrm = np.stack([-tan[:, 1], tan[:, 0]], axis=1)
        for o in offs:
            out.append(pts + o * nrm)
    return out


#: how far (in strand spacings) a strand's rows may reach into a gap before Voronoi clipping
_VORONOI_REACH = 1


def _voronoi_keep(pts, tan, own, dist_own, strands, rs_px):
    """Keep the row points nearer to their own strand than to any other (ties to the own one)."""
    from scipy.spatial import cKDTree

    samples, sid = [], []
    for j, s in enumerate(strands):
        if len(s) < 2:
            continue
        q, _ = _resample_with_tangents(np.asarray(s, float), 1.0)
        q = np.concatenate([np.asarray(s, float)[:1], q, np.asarray(s, float)[-1:]])
        samples.append(q)
        sid.append(np.full(len(q), j))
    tree = cKDTree(np.concatenate(samples))
    sid = np.concatenate(sid)
    # A point is dropped only when its nearest sample is another strand's and nearer than
    # ``dist_own - rs/4``.  Points of one row offset share that threshold, so each offset is one
    # query bounded by it: the tree search stops at the threshold (issue 19, the query was 2/3
    # of the placement), and when a sample lies within it the nearest one is found as before.
    # Points on the strand itself (offset 0) are always kept.
    ok = np.ones(len(pts), bool)
    thr = dist_own - 0.25 * rs_px
    for t in np.unique(thr):
        if t <= 0:
            continue
        sel = np.flatnonzero(thr == t)
        d, i = tree.query(pts[sel], k=1, distance_upper_bound=float(t))
        hit = np.isfinite(d)
        drop = np.zeros(len(sel), bool)
        drop[hit] = (sid[i[hit]] != own[sel[hit]]) & (d[hit] < t)
        ok[sel[drop]] = False
    return pts[ok], tan[ok]


def place_plants(strands: list[np.ndarray], field_mask: np.ndarray, crop: CropParams, pixel_size: float,
                 k: int, vitality: np.ndarray | None, rng: np.random.Generator, transform,
                 field_id: int, dem: np.ndarray | None = None, keep=None, vitality_offset: float = 0.0,
                 growth_stage: int | None = None, ripe: np.ndarray | None = None) -> pd.DataFrame:
    """Plant instances of one field along its dense strands.

    Every dense strand stands for ``k`` rows at the crop's row spacing (sec. 5.2.2).  Dense
    strands are only roughly ``k`` rows apart where they follow the image, so each strand
    lays rows out to one strand spacing on either side and keeps those in its Voronoi cell (nearer to it than to any other strand): converging
    strands do not stack rows on each other and diverging ones leave no bare band (up to
    two spacings wide).

    Parameters
    ----------
    strands : list of ndarray
        Dense strands, (col, row) pixel-index polylines.
    field_mask : ndarray of bool (H, W)
    crop : CropParams
        Row and plant spacing, stage intervals, model.
    pixel_size : float
    k : int
        Crop rows per dense strand.
    vitality : ndarray (H, W) or None
        Vitality map (NaN where none); None or NaN gives vitality NaN and stage 0.
    rng : numpy Generator
        Seeded per (tile, field): jitter of positions and yaw.
    transform : Affine
        Pixel-corner transform of the arrays (for CRS coordinates and the yaw).
    field_id : int
    dem : ndarray (H, W), optional
        Terrain height on the same grid (z of each plant); NaN when absent.
    keep : callable, optional
        ``keep(x, y) -> bool array``: e.g. the tile core test; plants outside are dropped.
    vitality_offset : float
        User edit: added to every plant's vitality (clipped to [0, 1]) before the stage.
    growth_stage : int, optional
        User edit: every plant gets this stage.
    ripe : ndarray (H, W), optional
        Where > 0.5 (the appearance fit found the field ripe, issue 21), a plant gets the
        crop's ``ripe_stage`` instead of the stage of its vitality interval (its vitality
        still sets the model's bin, height and scale); a ``growth_stage`` edit wins.

    Returns
    -------
    DataFrame with :data:`PLANT_COLUMNS` (empty for crops without plants).
    """
    empty = pd.DataFrame({c: pd.Series(dtype="float64") for c in PLANT_COLUMNS})
    if crop.plant_spacing_m is None or not strands:
        return empty
    rs_px = crop.row_spacing_m / pixel_size
    ps_px = crop.plant_spacing_m / pixel_size
    P, Tn, S = [], [], []
    for j, s in enumerate(strands):
        if len(s) < 2:
            continue
        pts, tan = _resample_with_tangents(np.asarray(s, float), ps_px)
        if len(pts):
            P.append(pts)
            Tn.append(tan)
            S.append(np.full(len(pts), j))
    if not P:
        return empty
    P = np.concatenate(P)
    Tn = np.concatenate(Tn)
    S = np.concatenate(S)
    N = np.stack([-Tn[:, 1], Tn[:, 0]], axis=1)
    voronoi = len(strands) > 1
    if voronoi:
        # rows out to one strand spacing either side, then each strand keeps the rows of its
        # Voronoi cell: uneven strands neither overlap nor leave gaps (up to twice the spacing)
        offs = (np.arange(2 * _VORONOI_REACH * k + 1) - _VORONOI_REACH * k) * rs_px
    else:
        offs = (np.arange(k) - (k - 1) / 2.0) * rs_px
    K = len(offs)
    # K offset rows: (K, n, 2) -> (K n, 2)
    pts = (P[None] + offs[:, None, None] * N[None]).reshape(-1, 2)
    tan = np.broadcast_to(Tn[None], (K,) + Tn.shape).reshape(-1, 2)
    if voronoi:
        own = np.broadcast_to(S[None], (K, len(S))).reshape(-1)
        dist_own = np.broadcast_to(np.abs(offs)[:, None], (K, len(S))).reshape(-1)
        pts, tan = _voronoi_keep(pts, tan, own, dist_own, strands, rs_px)
    n = len(pts)
    jit = rng.normal(0.0, 0.08, (n, 2))  # along / across jitter in units of the spacings
    pts = pts + tan * (jit[:, :1] * ps_px) + np.stack([-tan[:, 1], tan[:, 0]], 1) * (jit[:, 1:] * 0.5 * min(rs_px, ps_px))
    H, W = field_mask.shape
    c = np.round(pts[:, 0]).astype(np.int64)
    r = np.round(pts[:, 1]).astype(np.int64)
    ok = (c >= 0) & (c < W) & (r >= 0) & (r < H)
    ok[ok] = field_mask[r[ok], c[ok]]
    pts, tan = pts[ok], tan[ok]
    if not len(pts):
        return empty
    x, y = pixel_to_world(transform, pts[:, 0], pts[:, 1])
    if keep is not None:
        kk = np.asarray(keep(x, y), bool)
        pts, tan, x, y = pts[kk], tan[kk], x[kk], y[kk]
        if not len(pts):
            return empty
    # yaw in CRS space: the world direction of the row tangent
    a, b, d, e = transform.a, transform.b, transform.d, transform.e
    wx = a * tan[:, 0] + b * tan[:, 1]
    wy = d * tan[:, 0] + e * tan[:, 1]
    yaw = np.mod(np.arctan2(wy, wx) + rng.normal(0, math.radians(8.0), len(pts)), 2 * math.pi)
    if vitality is not None and crop.vitality:
        v = plant_vitality(vitality, pts[:, 0], pts[:, 1], crop.coverage_radius_m / pixel_size)
    else:
        v = np.full(len(pts), np.nan, np.float32)
    if vitality_offset:
        v = np.clip(v + np.float32(vitality_offset), 0.0, 1.0).astype(np.float32)
    stage = stage_of(np.nan_to_num(v, nan=-1.0), crop.stages)
    if ripe is not None and crop.ripe_stage is not None:
        H_, W_ = field_mask.shape
        cr = np.clip(np.round(pts[:, 0]).astype(np.int64), 0, W_ - 1)
        rr_ = np.clip(np.round(pts[:, 1]).astype(np.int64), 0, H_ - 1)
        is_ripe = np.nan_to_num(np.asarray(ripe, np.float32)[rr_, cr], nan=0.0) > 0.5
        stage = np.where(is_ripe, np.int16(crop.ripe_stage), stage).astype(np.int16)
    if growth_stage is not None:
        stage = np.full(len(pts), int(growth_stage), np.int16)
    h_stage = np.array([crop.stage_height_m.get(int(s), np.nan) for s in range(int(stage.max(initial=0)) + 1)])
    height = np.where(stage > 0, h_stage[stage] * (0.85 + 0.3 * np.nan_to_num(v)), np.nan)
    scale = np.where(np.isfinite(v), 0.7 + 0.6 * np.nan_to_num(v), 1.0) * rng.uniform(0.9, 1.1, len(pts))
    if dem is not None:
        cc = np.clip(np.round(pts[:, 0]).astype(np.int64), 0, W - 1)
        rr = np.clip(np.round(pts[:, 1]).astype(np.int64), 0, H - 1)
        z = np.asarray(dem, np.float64)[rr, cc]
    else:
        z = np.full(len(pts), np.nan)
    return pd.DataFrame({
        "field_id": np.full(len(pts), int(field_id), np.int32),
        "crop": crop.name,
        "model": crop.model,
        "stage": stage.astype(np.int16),
        "vitality": v.astype(np.float32),
        "yaw": yaw.astype(np.float32),
        "scale": scale.astype(np.float32),
        "height_m": height.astype(np.float32),
        "x": x,
        "y": y,
        "z": z,
    })


def plants_frame(df: pd.DataFrame) -> pd.DataFrame:
    """The plant table as stored (:class:`farm_pipeline.io.plants.PlantInstances`: attributes and
    ``x``/``y``/``z``, no geometry); an empty one has the :data:`PLANT_COLUMNS`."""
    if len(df) == 0:
        return pd.DataFrame({c: pd.Series(dtype="float64") for c in PLANT_COLUMNS})
    return df


def plants_to_geodataframe(df: pd.DataFrame, crs):
    """A GeoDataFrame of Point geometries (x, y) with the plant attributes."""
    import geopandas as gpd

    df = plants_frame(df)
    return gpd.GeoDataFrame(df, geometry=gpd.points_from_xy(df["x"], df["y"]), crs=crs)
