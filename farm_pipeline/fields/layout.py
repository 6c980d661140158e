"""The field PLM of one tile: L = (R_s, P_l, M_n) of eq. (2) applied to every field (sec. 5).

For each field (a mask M_n of the layer masks) with subcategory s (sec. 5.1) and crop
parameters P_l (``crops.yaml``), following the layout rules R_s:

1. orientation map (sec. 5.2.1, :func:`~farm_pipeline.fields.orientation.orientation_field`);
2. sparse strands by arc sampling (eq. 3, :func:`~farm_pipeline.fields.strands.trace_strands`);
3. strand deformation (eq. 4, :func:`~farm_pipeline.fields.deform.deform_strands`);
4. dense strands by iterative sampling (sec. 5.2.2, :func:`~farm_pipeline.fields.dense.dense_strands`);
5. vitality map (sec. 5.3, :func:`~farm_pipeline.fields.vitality.vitality_map`);
6. crop instances (:func:`~farm_pipeline.fields.placement.place_plants`).

Row direction of a field (``orientation_source`` of the summary), decided once per field:

* ``'image'``: the image shows one coherent dominant row direction over the whole field
  (:func:`~farm_pipeline.fields.orientation.dominant_row_direction`: robust field-wide
  structure tensor, coherence >= ``row_min_coherence`` and support >= ``row_min_support``).
  The sparse strands are straight lines along it across the field
  (:func:`~farm_pipeline.fields.strands.straight_strands`), eq. (4) bends them only within the
  boundary range l of beta = max(1 - m/l, 0) (``boundary_range_m``; the deformation is
  confined to it, see :mod:`~farm_pipeline.fields.deform`), and the dense sampling falls
  back to the same direction.  A uniformly planted field thus gets straight passes, not the
  noise of the local orientation map.
* ``'image_local'``: no single direction, but the local orientation map O_n is strong
  (mean confidence >= ``strong_confidence``: curved or contour rows): strands are traced
  through O_n by eq. (3), as in the paper.
* ``'boundary_fallback'``: neither: the texture shows no row direction, and the rows follow
  the field's longest boundary edge (the boundary-following default of sec. 5.2.2: "crops
  planted close to contour boundaries tend to align more closely with the contours").

Bad inputs are reported per field in the summary's ``note`` instead of failing the tile:
a field too small or too thin for a row gets no strands (``orientation_source = 'none'``).
"""

from __future__ import annotations

import math
import time
import sys
from dataclasses import dataclass, field
from typing import Literal

import cv2
import numpy as np
import pandas as pd
from scipy import ndimage
from affine import Affine
from pydantic import BaseModel, ConfigDict, Field

from farm_pipeline.core.errors import InputError
from farm_pipeline.core.geo import check_pixel_size
from farm_pipeline.core.memo import digest
from farm_pipeline.core.versioning import code_version
from farm_pipeline.fields.placement import PLANT_COLUMNS, place_plants
from farm_pipeline.fields.deform import DeformParams, deform_strands
from farm_pipeline.fields.dense import DenseParams, dense_strands, strand_spacing
from farm_pipeline.fields.orientation import dominant_row_direction, field_coherence, orientation_field
from farm_pipeline.fields.strands import StrandParams, straight_strands, trace_strands
from farm_pipeline.core.croptable import CropParams

__all__ = ["OrientationParams", "FieldPLMParams", "FieldLayout", "layout_fields", "longest_boundary_direction",
           "field_checks", "fields_orientation", "resolve_field_edits", "edited_crop",
           "field_crop_instances", "field_vitality"]


def _memo_version() -> str:
    """Version of the memoised per-field steps (tracing, deformation, dense sampling): the
    source digest of the modules that run them (parameters are part of each key)."""
    from farm_pipeline.fields import deform, dense, strands

    return code_version(strands, deform, dense, sys.modules[__name__])


class OrientationParams(BaseModel):
    """Parameters of the orientation map (sec. 5.2.1)."""

    model_config = ConfigDict(extra="forbid")

    n_orient: int = Field(32, ge=32)
    iterations: int = Field(3, ge=1)
    min_period_m: float = Field(1.5, gt=0)
    max_period_m: float = Field(16.0, gt=0)


class FieldPLMParams(BaseModel):
    """All parameters of the field PLM; defaults are the paper's values where it gives them.

    Pixel-valued parameters of :class:`StrandParams`, :class:`DeformParams` and
    :class:`DenseParams` that are tied to ground distances are set from the ``*_m`` values
    here and the tile's pixel size.
    """

    model_config = ConfigDict(extra="forbid")

    orientation: OrientationParams = Field(default_factory=OrientationParams)
    strands: StrandParams = Field(default_factory=StrandParams)
    deform: DeformParams = Field(default_factory=DeformParams)
    dense: DenseParams = Field(default_factory=DenseParams)
    seed_spacing_m: float = Field(8.0, gt=0, description="spacing of sparse strands (m)")
    arc_radius_m: float = Field(2.0, gt=0, description="arc radius r of the tracer (m), at least 3 px")
    boundary_range_m: float = Field(6.0, gt=0, description="l of beta = max(1 - m/l, 0) (m)")
    deform_unit_m: float = Field(1.0, gt=0, description="unit of length of E_R in eq. (4) (m)")
    min_strand_px: float = Field(4.0, ge=2, description="dense strands at least this many px apart")
    min_field_area_m2: float = Field(100.0, ge=0)
    min_width_m: float = Field(3.0, ge=0, description="fields thinner than this hold no row")
    min_confidence: float = Field(0.1, ge=0, le=1, description="mean confidence below: no orientation signal")
    min_coherence: float = Field(0.15, ge=0, le=1, description="coherence of the orientation map's directions "
                                 "(reported in the summary; the straight-row decision uses row_min_coherence)")
    strong_confidence: float = Field(0.5, ge=0, le=1, description="mean confidence of the orientation map from which "
                                     "a field without one dominant direction keeps its local image orientation "
                                     "(curved, contour rows); below it: boundary fallback")
    straight_rows: bool = Field(True, description="a field with one coherent dominant row direction gets straight "
                                "rows along it (False: every field is traced through the local orientation map)")
    row_min_coherence: float = Field(0.3, ge=0, le=1, description="field-wide structure-tensor coherence from "
                                     "which a field shows one dominant row direction (dominant_row_direction)")
    row_min_support: float = Field(0.35, ge=0, le=1, description="share of the field's pixels oriented along the "
                                   "dominant direction needed as well")
    min_seed_confidence: float = Field(0.1, ge=0, le=1)
    vitality_effect: float = Field(0.5, ge=0, le=1)
    vitality_noise: float = Field(0.001, ge=0, lt=0.5)
    vitality_scale: float | None = Field(None, gt=0)
    vitality_method: Literal["calibrated", "decolorize"] = Field(
        "calibrated", description="'calibrated': the vitality whose plants best reproduce the field's colour "
        "(fields.appearance); 'decolorize': the paper's per-field normalised Decolorize tone")


@dataclass
class FieldLayout:
    """Result of :func:`layout_fields` for one tile.

    Attributes
    ----------
    angle, confidence : ndarray float32 (H, W)
        Orientation map (0 outside fields).
    strands : list of (field_id, kind, ndarray)
        kind is 'sparse', 'deformed' or 'dense'; points are (col, row) pixel indices.
    summary : DataFrame
        One row per field: field_id, subcategory (the crop), area_m2, orientation_source, coherence,
        mean_angle, spacing_px, rows_per_strand, n_sparse, n_deformed, n_dense, rounds, note.
    step_seconds : dict
        Seconds per step, summed over fields.
    """

    angle: np.ndarray
    confidence: np.ndarray
    strands: list = field(default_factory=list)
    summary: pd.DataFrame = field(default_factory=pd.DataFrame)
    step_seconds: dict = field(default_factory=dict)


def longest_boundary_direction(mask: np.ndarray) -> float:
    """Direction (radians mod pi, image space) of the longest edge of a field's outline."""
    m = np.asarray(mask, np.uint8)
    cs, _ = cv2.findContours(m, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    if not cs:
        return 0.0
    c = max(cs, key=cv2.contourArea)
    eps = max(1.0, 0.01 * cv2.arcLength(c, True))
    poly = cv2.approxPolyDP(c, eps, True).reshape(-1, 2).astype(float)
    if len(poly) < 2:
        return 0.0
    d = np.roll(poly, -1, axis=0) - poly
    j = int(np.argmax(np.hypot(d[:, 0], d[:, 1])))
    return float(math.atan2(d[j, 1], d[j, 0]) % math.pi)


def _bbox(m: np.ndarray, pad: int, shape):
    rr, cc = np.nonzero(m)
    H, W = shape
    return max(0, rr.min() - pad), min(H, rr.max() + 1 + pad), max(0, cc.min() - pad), min(W, cc.max() + 1 + pad)


def field_checks(field_ids: np.ndarray, pixel_size: float, field_crop: dict, crop_table: dict[str, CropParams],
                 params: FieldPLMParams | None = None, overrides: dict | None = None) -> dict:
    """Per field: area, crop name, strand spacing, rows per strand, bbox and whether it can hold rows.

    ``field_crop`` maps field id -> crop name (:func:`farm_pipeline.core.croptable.field_crops`, never
    a template name).

    Returns ``{field_id: (area_m2, crop, spacing_px, k, (r0, r1, c0, c1), width_m, needed_width_m, ok)}``.
    """
    p = params or FieldPLMParams()
    ids = np.asarray(field_ids)
    H, W = ids.shape
    px = float(pixel_size)
    default_crop = next(iter(crop_table.values()))
    out = {}
    objs = ndimage.find_objects(np.where(ids > 0, ids, 0).astype(np.int64))
    for i, sl in enumerate(objs):
        if sl is None:
            continue
        fid = i + 1
        rs, cs = sl
        r0, r1 = max(0, rs.start - 4), min(H, rs.stop + 4)
        c0, c1 = max(0, cs.start - 4), min(W, cs.stop + 4)
        fm = ids[r0:r1, c0:c1] == fid
        area_m2 = float(fm.sum()) * px * px
        sub = field_crop.get(fid)
        crop = crop_table.get(sub, default_crop) if sub is not None else default_crop
        crop = (overrides or {}).get(fid, crop)
        spacing_px, k = strand_spacing(crop.row_spacing_m, px, p.min_strand_px)
        inscribed = cv2.distanceTransform(np.pad(fm, 1).astype(np.uint8), cv2.DIST_L2, 5)[1:-1, 1:-1]
        width_m = 2.0 * float(inscribed.max()) * px
        need_w = max(p.min_width_m, spacing_px * px)
        ok = area_m2 >= p.min_field_area_m2 and width_m >= need_w
        out[fid] = (area_m2, sub, spacing_px, k, (r0, r1, c0, c1), width_m, need_w, ok)
    return out


def fields_orientation(rgb: np.ndarray, field_ids: np.ndarray, pixel_size: float, usable,
                       params: FieldPLMParams | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Orientation map (sec. 5.2.1) of the ``usable`` fields in one filter-bank run (0 elsewhere)."""
    p = params or FieldPLMParams()
    ids = np.asarray(field_ids)
    usable = list(usable)
    if not usable:
        return np.zeros(ids.shape, np.float32), np.zeros(ids.shape, np.float32)
    lab_u = np.where(np.isin(ids, usable), ids, 0)
    return orientation_field(rgb, lab_u > 0, pixel_size, p.orientation.n_orient, p.orientation.iterations,
                             labels=lab_u, min_period_m=p.orientation.min_period_m,
                             max_period_m=p.orientation.max_period_m)


_SUMMARY_COLUMNS = ["field_id", "subcategory", "area_m2", "orientation_source", "confidence", "coherence",
                    "row_coherence", "row_support", "mean_angle", "spacing_px", "rows_per_strand", "n_sparse", "n_deformed", "n_dense", "rounds",
                    "note"]


def _step_params(p: FieldPLMParams, px: float):
    """Parameters of steps 2-4 (sparse strands, deformation, dense sampling) in pixels of the tile."""
    r_px = max(3.0, p.arc_radius_m / px)
    seed_px = max(2 * r_px, p.seed_spacing_m / px)
    sp_params = p.strands.model_copy(update={"radius_px": r_px, "seed_spacing_px": seed_px,
                                             "seed_window_px": int(max(3, round(seed_px / 2))) | 1,
                                             "min_seed_confidence": p.min_seed_confidence})
    df_params = p.deform.model_copy(update={"boundary_range_px": p.boundary_range_m / px,
                                            "length_unit_px": p.deform_unit_m / px,
                                            "point_spacing_px": r_px,
                                            "neighbour_radius_px": 1.5 * seed_px})
    dn_params = p.dense.model_copy(update={"reference_radius_px": max(p.dense.reference_radius_px, 3 * seed_px)})
    return sp_params, df_params, dn_params


def _tile_orientation(rgb, ids, px, usable, p, orientation, steps):
    """Step 1 (sec. 5.2.1): the orientation map of all usable fields in one filter-bank run,
    or the precomputed ``orientation`` after a shape check."""
    t = time.perf_counter()
    if orientation is None:
        angle, conf = fields_orientation(rgb, ids, px, usable, p)
    else:
        angle, conf = (np.asarray(a, np.float32) for a in orientation)
        if angle.shape != ids.shape or conf.shape != ids.shape:
            raise InputError("orientation", f"orientation map shape {angle.shape} does not match {ids.shape}")
    steps["orientation"] += time.perf_counter() - t
    return angle, conf


def _field_orientation(rec: dict, a, c, fm, p: FieldPLMParams, rgb_sub=None, px: float = 1.0):
    """Step 1 per field: how the field's rows are directed (into ``rec``, see the module docstring).

    Returns ``(mode, angle)``: ``('straight', dominant angle)`` for a field with one coherent
    row direction, ``('local', None)`` for rows traced through the local orientation map,
    ``('boundary', longest-boundary direction)`` for the boundary fallback.
    """
    mean_a, coh = field_coherence(a, c, fm)
    mean_c = float(c[fm].mean())
    rec["coherence"], rec["mean_angle"], rec["confidence"] = coh, mean_a, mean_c
    rd = None
    if p.straight_rows and rgb_sub is not None:
        rd = dominant_row_direction(rgb_sub, fm, px, min_coherence=p.row_min_coherence,
                                    min_support=p.row_min_support)
        rec["row_coherence"], rec["row_support"] = rd.coherence, rd.support
        if rd.coherent:
            rec["orientation_source"] = "image"
            rec["mean_angle"] = rd.angle
            return "straight", rd.angle
    elif mean_c >= p.min_confidence and coh >= p.min_coherence:
        rec["orientation_source"] = "image_local"
        return "local", None
    if mean_c >= p.strong_confidence:
        rec["orientation_source"] = "image_local"
        return "local", None
    fb = longest_boundary_direction(fm)
    rec["orientation_source"] = "boundary_fallback"
    rec["mean_angle"] = fb
    if mean_c < p.min_confidence:
        why = f"mean confidence {mean_c:.3f} < {p.min_confidence}"
    elif rd is not None:
        why = (f"no dominant direction: coherence {rd.coherence:.3f} (>= {p.row_min_coherence}), support "
               f"{rd.support:.3f} (>= {p.row_min_support}); orientation-map confidence {mean_c:.3f} < "
               f"{p.strong_confidence}")
    else:
        why = f"directions incoherent: coherence {coh:.3f} < {p.min_coherence} at confidence {mean_c:.3f}"
    rec["note"] = (f"no orientation signal ({why}): rows follow the longest boundary direction "
                   f"({math.degrees(fb):.1f} deg)")
    return "boundary", fb


def _sparse_strands(fm, a, c, origin, shape, sp_params, df_params, memo, memo_version, steps, straight=None):
    """Step 2 (eq. 3): the sparse strands of one field (field-local pixels), or the memo's.

    Returns ``(sparse, deformed, key)``: ``deformed`` is the memoised deformed strands
    (local pixels) on a memo hit, else ``None``; ``key`` the memo key (``None`` without memo).
    """
    key = hit = None
    if memo is not None:
        key = digest("sparse+deformed", memo_version, fm, a, c, (*origin, *shape),
                     sp_params.model_dump(mode="json"), df_params.model_dump(mode="json"),
                     None if straight is None else float(straight))
        hit = memo.get(key)
    if hit is not None:
        sparse, deformed = hit
        return sparse, deformed, key
    t = time.perf_counter()
    if straight is None:
        sparse = trace_strands(a, c, fm, sp_params)
    else:  # one coherent direction: straight strands across the field
        sparse = straight_strands(fm, straight, sp_params.seed_spacing_px, sp_params.radius_px, sp_params.min_points)
    steps["sparse_strands"] += time.perf_counter() - t
    return sparse, None, key


def _deform_tile(ids, sparse_all: list, memo_deformed: dict, df_params, steps) -> dict[int, list]:
    """Step 3 (eq. 4): deformation of all fields' sparse strands in one optimisation.

    Each field's result depends on that field only, so memoised fields (``memo_deformed``)
    are simply left out and added back.  Returns field -> deformed strands (tile pixels).
    """
    t = time.perf_counter()
    deformed_all = []
    if sparse_all:
        lab = np.where(np.isin(ids, [f for f, _ in sparse_all]), ids, 0)
        deformed_all = deform_strands([s for _, s in sparse_all], lab, df_params, groups=[f for f, _ in sparse_all])
    steps["deform"] += time.perf_counter() - t
    by_field: dict[int, list] = {f: list(v) for f, v in memo_deformed.items()}
    for fid, s in deformed_all:
        by_field.setdefault(fid, []).append(s)
    return by_field


def _dense_field(rec: dict, bbox, fb, ids, angle, by_field, dn_params, memo, memo_version, steps):
    """Step 4 (sec. 5.2.2): dense strands of one field from its deformed strands (or the memo's).

    Where no reference is near, rows follow the field's orientation map (``fb`` None), the
    boundary direction ``fb`` (a float) for a field without orientation signal, or the
    dominant direction ``a`` of a coherent field (``fb = ('straight', a)``).  Returns the
    :class:`~farm_pipeline.fields.dense.DenseResult` (field-local pixels) and the field's offset.
    """
    r0, r1, c0, c1 = bbox
    fid = rec["field_id"]
    fm = ids[r0:r1, c0:c1] == fid
    off = np.array([c0, r0], float)
    deformed = [s - off for s in by_field.get(fid, [])]
    rec["n_deformed"] = len(deformed)
    if isinstance(fb, tuple):  # coherent field: the dominant direction where no reference is near
        fb = float(fb[1])
    elif fb is None and not deformed:
        rec["note"] = "no sparse strand could be traced; dense rows follow the orientation map"
    fallback = fb if fb is not None else angle[r0:r1, c0:c1]
    key = res = None
    if memo is not None:
        key = digest("dense", memo_version, fm, deformed, float(rec["spacing_px"]),
                     dn_params.model_dump(mode="json"), fallback if fb is None else float(fb))
        res = memo.get(key)
    if res is None:
        t = time.perf_counter()
        res = dense_strands(fm, deformed, rec["spacing_px"], dn_params, fallback_angle=fallback)
        steps["dense"] += time.perf_counter() - t
        if key is not None:
            memo.put(key, res)
    rec["n_dense"], rec["rounds"] = len(res.strands), res.rounds
    return res, off


def layout_fields(rgb: np.ndarray, field_ids: np.ndarray, pixel_size: float, field_crop: dict,
                  crop_table: dict[str, CropParams], params: FieldPLMParams | None = None,
                  valid: np.ndarray | None = None, orientation=None, overrides: dict | None = None,
                  memo=None, lattice: dict | None = None) -> FieldLayout:
    """Orientation map, sparse, deformed and dense strands of every field of a tile.

    Parameters
    ----------
    rgb : ndarray (H, W, 3) uint8
    field_ids : ndarray int (H, W)
        0 = not a field.
    pixel_size : float
    field_crop : dict
        field id -> crop name (:func:`farm_pipeline.core.croptable.field_crops` of the template
        matching, never a template name); unknown ids use the first crop of ``crop_table``
        for the row spacing.
    crop_table : dict of CropParams
    params : FieldPLMParams, optional
    valid : ndarray of bool, optional
        Pixels with data; fields are clipped to it.
    orientation : (angle, confidence), optional
        A precomputed orientation map (e.g. the ``orientation_map`` asset); computed
        with :func:`fields_orientation` when absent.
    overrides : dict, optional
        field id -> :class:`CropParams` replacing the table's (user edits of spacings).
    memo : :class:`farm_pipeline.core.memo.DiskMemo`, optional
        Per-field memo of the sparse + deformed strands and of the dense strands, keyed by
        a digest of everything each depends on (so an edit of one field's row spacing
        recomputes that field's dense strands only); the result is identical without it.
    lattice : dict, optional
        field id -> ``(angle, anchor_col, anchor_row)`` for the fields whose rows were decided
        once for the whole region (a field crossing a tile seam, docs/REGION.md section 5):
        their dense strands are the straight lines of the region lattice
        (:func:`~farm_pipeline.fields.strands.straight_strands` with ``anchor``) clipped to
        the field, with no per-tile orientation decision, deformation or size check (the
        tile's part of a large field may be a sliver; the field is not), so the strands of
        two tiles are the same polylines and continue across the seam
        (``orientation_source = 'region_lattice'``).

    Raises
    ------
    InputError
        Mismatched shapes or a non-positive pixel size.
    """
    p = params or FieldPLMParams()
    ids = np.asarray(field_ids)
    rgb = np.asarray(rgb)
    if ids.shape != rgb.shape[:2]:
        raise InputError("field_ids", f"shape {ids.shape} does not match image {rgb.shape[:2]}")
    check_pixel_size(pixel_size)
    if valid is not None:
        ids = np.where(valid, ids, 0)
    H, W = ids.shape
    px = float(pixel_size)
    steps = {"orientation": 0.0, "sparse_strands": 0.0, "deform": 0.0, "dense": 0.0}
    out_strands = []
    rows = []
    sp_params, df_params, dn_params = _step_params(p, px)
    todo = []  # (rec, bbox, fallback) of fields that get strands
    sparse_all: list = []
    memo_deformed: dict[int, list] = {}  # field -> deformed strands from the memo (global px)
    to_memo: dict[int, tuple] = {}  # field -> (key, local sparse strands, offset) computed now
    # pass 1: size checks; the orientation map of all usable fields in one filter-bank run
    checks = field_checks(ids, px, field_crop, crop_table, p, overrides)
    fids = sorted(checks)
    usable = [f for f in fids if checks[f][-1]]
    angle, conf = _tile_orientation(rgb, ids, px, usable, p, orientation, steps)
    memo_version = _memo_version() if memo is not None else None
    for fid in fids:
        area_m2, sub, spacing_px, k, (r0, r1, c0, c1), width_m, need_w, ok = checks[fid]
        rec = dict(field_id=fid, subcategory=sub, area_m2=area_m2, orientation_source="image", confidence=np.nan,
                   coherence=np.nan, row_coherence=np.nan, row_support=np.nan, mean_angle=np.nan, spacing_px=spacing_px, rows_per_strand=k, n_sparse=0,
                   n_deformed=0, n_dense=0, rounds=0, note="")
        rows.append(rec)
        fm = ids[r0:r1, c0:c1] == fid
        if lattice and fid in lattice:
            t_l = time.perf_counter()
            la, ac, ar = lattice[fid]
            dense_l = straight_strands(fm, float(la), spacing_px, 1.0, 2, anchor=(ac - c0, ar - r0))
            rec["orientation_source"], rec["mean_angle"], rec["n_dense"] = "region_lattice", float(la), len(dense_l)
            off = np.array([c0, r0], float)
            out_strands += [(fid, "dense", s[[0, -1]] + off) for s in dense_l]  # straight: the two ends
            steps["dense"] += time.perf_counter() - t_l
            continue
        if not ok:
            rec["orientation_source"] = "none"
            rec["note"] = (f"field too small or too thin for a row (area {area_m2:.0f} m2, width {width_m:.1f} m; "
                           f"needs >= {p.min_field_area_m2:.0f} m2 and >= {need_w:.1f} m)")
            continue
        a, c = angle[r0:r1, c0:c1], conf[r0:r1, c0:c1]
        t_o = time.perf_counter()
        mode, fa = _field_orientation(rec, a, c, fm, p, rgb[r0:r1, c0:c1], px)
        steps["orientation"] += time.perf_counter() - t_o
        if mode == "boundary":
            todo.append((rec, (r0, r1, c0, c1), fa))
            continue
        off = np.array([c0, r0], float)
        sparse, deformed, key = _sparse_strands(fm, a, c, (r0, c0), (H, W), sp_params, df_params, memo,
                                                memo_version, steps, straight=fa)
        if deformed is not None:
            memo_deformed[fid] = [s + off for s in deformed]
        else:
            sparse_all += [(fid, s + off) for s in sparse]
            if key is not None:
                to_memo[fid] = (key, sparse, off)
        out_strands += [(fid, "sparse", s + off) for s in sparse]
        rec["n_sparse"] = len(sparse)
        todo.append((rec, (r0, r1, c0, c1), None if mode == "local" else ("straight", fa)))
    by_field = _deform_tile(ids, sparse_all, memo_deformed, df_params, steps)
    for fid in sorted(by_field):
        out_strands += [(fid, "deformed", s) for s in by_field[fid]]
    for fid, (key, sparse, off) in to_memo.items():
        memo.put(key, (sparse, [s - off for s in by_field.get(fid, [])]))
    for rec, bbox, fb in todo:
        res, off = _dense_field(rec, bbox, fb, ids, angle, by_field, dn_params, memo, memo_version, steps)
        out_strands += [(rec["field_id"], "dense", s + off) for s in res.strands]
    summary = pd.DataFrame(rows, columns=_SUMMARY_COLUMNS)
    return FieldLayout(angle, conf, out_strands, summary, steps)


def field_vitality(rgb: np.ndarray, field_ids: np.ndarray, field_crop: dict, crop_table: dict[str, CropParams],
                   pixel_size: float, params: FieldPLMParams | None = None, *, seed: int = 0,
                   soil_colour=None, field_soil: dict | None = None, return_ripe: bool = False):
    """The tile's vitality map (sec. 5.3) by ``params.vitality_method``.

    With ``return_ripe``: ``(vitality, ripe)``, ``ripe`` 1 on the fields the appearance fit
    draws at their crop's ripe stage, 0 on the other fields with vitality, NaN elsewhere
    (issue 21; the paper's Decolorize has no ripe stage: 0 wherever it gives a vitality).

    ``calibrated`` (default): :func:`farm_pipeline.fields.appearance.calibrated_vitality`
    over the ground colour of each field (``field_soil``, from ``classify_fields``) or the
    grass layer's soil colour; ``decolorize``: the paper's per-field normalised tone
    (:func:`farm_pipeline.fields.vitality.vitality_map`).  NaN off fields and where a crop
    has no vitality.
    """
    from farm_pipeline.fields.appearance import RenderUnavailable, calibrated_vitality
    from farm_pipeline.fields.vitality import vitality_map

    p = params or FieldPLMParams()

    def decolorized():
        return vitality_map(rgb, field_ids, field_crop, effect=p.vitality_effect, scale=p.vitality_scale,
                            noise=p.vitality_noise, seed=seed, crop_table=crop_table)

    if p.vitality_method == "decolorize":
        v = decolorized()
        return (v, np.where(np.isfinite(v), 0.0, np.nan).astype(np.float32)) if return_ripe else v
    try:
        return calibrated_vitality(rgb, field_ids, field_crop, crop_table, pixel_size, soil_colour,
                                   field_soil=field_soil, return_ripe=return_ripe)
    except RenderUnavailable as exc:
        # never a silent switch to another method (issue 15): the configured one runs or the stage fails
        from farm_pipeline.core.errors import ConfigError

        raise ConfigError("params.fields.vitality_method",
                          f"'calibrated' needs a headless GL context to measure the plant models ({exc}); "
                          "provide one (EGL_PLATFORM=surfaceless with libEGL / llvmpipe) or set "
                          "vitality_method: decolorize for the paper's Decolorize vitality") from None


def _plants_memo_version() -> str:
    """Version of the memoised per-field plant placement: the source digest of its modules."""
    from farm_pipeline.fields import placement

    return code_version(placement, sys.modules[__name__])


def field_crop_instances(layout: FieldLayout, field_ids: np.ndarray, pixel_size: float, field_crop: dict,
                         crop_table: dict[str, CropParams], vitality: np.ndarray | None, transform,
                         rng_for, dem: np.ndarray | None = None, keep=None, rows_per_strand: dict | None = None,
                         field_edits: dict | None = None, memo=None, memo_id=None,
                         ripe: np.ndarray | None = None) -> pd.DataFrame:
    """Crop instances of every field of a tile along its dense strands (sec. 5.2.2 / 5.3).

    ``rng_for(field_id)`` returns the seeded generator of a field (e.g.
    ``lambda f: seeding.rng(seed, tile_key, "plants", f)``); ``keep(x, y)`` filters anchors
    (e.g. to the tile core); ``rows_per_strand`` (field id -> k) replaces the layout
    summary's; ``field_edits`` (:func:`resolve_field_edits`) applies user edits of spacing,
    growth stage and vitality offset; ``ripe`` (the vitality map's ``ripe`` band, issue 21)
    draws the fields the appearance fit found ripe at their crop's ripe stage.  Returns a
    DataFrame with :data:`PLANT_COLUMNS`.

    ``memo`` (:class:`farm_pipeline.core.memo.DiskMemo`) keeps each field's plants under a
    digest of everything its placement reads (its strands, mask, crop parameters, vitality and
    DEM windows, transform, edits, the code version) and ``memo_id``, a JSON-able identity of
    ``rng_for`` and ``keep`` (e.g. seed, tile key, core bounds) that the caller must give with a
    memo: an edit of one field re-places that field only, with the same bytes as a full run
    (each field's placement depends on that field alone).
    """
    if memo is not None and memo_id is None:
        raise ValueError("field_crop_instances: a memo needs memo_id (the identity of rng_for and keep)")
    version = _plants_memo_version() if memo is not None else None
    ids = np.asarray(field_ids)
    H, W = ids.shape
    by_field: dict[int, list] = {}
    for fid, kind, s in layout.strands:
        if kind == "dense":
            by_field.setdefault(int(fid), []).append(s)
    parts = []
    summ = layout.summary.set_index("field_id") if len(layout.summary) else None
    for fid, strands in sorted(by_field.items()):
        sub = field_crop.get(fid)
        if sub is None or sub not in crop_table:
            continue
        ed = (field_edits or {}).get(fid, {})
        crop = edited_crop(crop_table[sub], ed)
        if rows_per_strand and fid in rows_per_strand:
            k = int(rows_per_strand[fid])
        else:
            k = int(summ.loc[fid, "rows_per_strand"]) if summ is not None and fid in summ.index else 1
        fm_full = ids == fid
        r0, r1, c0, c1 = _bbox(fm_full, 4, (H, W))
        off = np.array([c0, r0], float)
        vit = None if vitality is None else vitality[r0:r1, c0:c1]
        rip = None if ripe is None or crop.ripe_stage is None else np.asarray(ripe)[r0:r1, c0:c1]
        dm = None if dem is None else dem[r0:r1, c0:c1]
        tr = transform * Affine.translation(c0, r0)
        local = [s - off for s in strands]
        fm = fm_full[r0:r1, c0:c1]
        voff, stage = float(ed.get("vitality_offset") or 0.0), ed.get("growth_stage")
        key = df = None
        if memo is not None:
            key = digest("plants", version, memo_id, int(fid), local, fm, crop.model_dump(mode="json"),
                         float(pixel_size), k, vit, tuple(tr), dm, voff, stage, rip)
            df = memo.get(key)
        if df is None:
            df = place_plants(local, fm, crop, pixel_size, k, vit, rng_for(fid), tr, fid, dm, keep,
                              vitality_offset=voff, growth_stage=stage, ripe=rip)
            if key is not None:
                memo.put(key, df)
        if len(df):
            parts.append(df)
    if not parts:
        return pd.DataFrame({c: pd.Series(dtype="float64") for c in PLANT_COLUMNS})
    return pd.concat(parts, ignore_index=True)


def resolve_field_edits(tile_edits: dict, field_ids: np.ndarray, transform) -> dict[int, dict]:
    """Per-field user edits of one tile: ``{field_id: {crop, row_spacing_m, ...}}``.

    ``tile_edits`` is :func:`farm_pipeline.editing.edits_for_tile` output; entries given by a
    point ``at`` are resolved to the field under that point (ignored off any field).
    """
    from farm_pipeline.core.geo import world_to_pixel

    ids = np.asarray(field_ids)
    H, W = ids.shape
    out: dict[int, dict] = {}
    for e in (tile_edits or {}).get("fields", []):
        e = dict(e)
        if "field_id" in e:
            fid = int(e.pop("field_id"))
        elif "at" in e:
            x, y = e.pop("at")
            c, r = world_to_pixel(transform, [x], [y])
            c, r = int(np.floor(c[0])), int(np.floor(r[0]))
            if not (0 <= r < H and 0 <= c < W) or ids[r, c] == 0:
                continue
            fid = int(ids[r, c])
        else:
            continue
        out.setdefault(fid, {}).update(e)
    return out


def edited_crop(crop: CropParams, edit: dict) -> CropParams:
    """Crop parameters with a field edit's spacings applied."""
    upd = {k: edit[k] for k in ("row_spacing_m", "plant_spacing_m") if edit.get(k) is not None}
    return crop.model_copy(update=upd) if upd else crop
