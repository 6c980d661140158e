"""Sparse 2D strands traced through an orientation field (paper sec. 5.2.1).

This is the ONE arc-sampling tracer of the project: the field PLM uses it on crop-row
orientation maps, the road PLM (sec. 6.2) on road orientation maps.

Algorithm (sec. 5.2.1, extending Chai et al. 2012):

1. **Seeds** are the pixels that survive non-maximum suppression of the confidence map
   inside the mask (a local maximum over a ``seed_window_px`` window, at least
   ``min_seed_confidence``), processed from the most to the least confident.  A seed closer
   than ``seed_spacing_px`` to an existing strand is skipped.
2. **Arc sampling.**  From the current point p_i, travelling in the field direction at p_i
   (sign-aligned with the previous step), the candidates q_j lie on the arc of radius ``r``
   that spans +-alpha around that direction.  The pixels from p_i to q_j are found with
   Bresenham's algorithm and scored by eq. (3)::

       S(q_j) = 1/N sum_k I(|dtheta_ijk| <= lambda) * (1 - |dtheta_ijk| / (2 alpha))

   where dtheta_ijk is the difference between the orientation at p_i and at the k-th pixel
   (pixels outside the mask count as a difference of pi/2); the direction of p_i on the
   path to q_j is that of the chord p_i -> q_j (see ``arc_scores``).  The best candidate (ties go to
   the one nearest the centre line) becomes p_{i+1}.
3. **Curvature stop.**  The discrete curvature at a point is its turning angle (radians
   per step of length r).  Tracing stops where it differs from the mean curvature of the
   previous ``curvature_window`` steps by more than epsilon; also when the best score is
   below ``min_score``, when the next point leaves the mask, or when it comes within
   ``seed_spacing_px / 2`` of another strand (strands never cross).
4. Each seed is traced in both directions.

Defaults are the paper's: lambda = pi/16, alpha = pi/4, epsilon = 0.4.
"""

from __future__ import annotations

import math
from functools import lru_cache

import cv2
import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from farm_pipeline.core.errors import InputError

__all__ = ["StrandParams", "trace_strands", "find_seeds", "bresenham", "arc_scores", "resample_polyline",
           "straight_strands"]


class StrandParams(BaseModel):
    """Parameters of the arc-sampling tracer (sec. 5.2.1); defaults are the paper's.

    Attributes
    ----------
    lam : float
        lambda of eq. (3), angular threshold (radians); paper: pi/16.
    alpha : float
        Half-opening of the sampling arc (radians); paper: pi/4.
    epsilon : float
        Curvature-change stop threshold (radians of turning per step); paper: 0.4.
    radius_px : float
        Arc radius r, i.e. the step length, in pixels.
    n_arc : int
        Number of candidate points on the arc.
    curvature_window : int
        Number of previous steps whose mean curvature is the "average local curvature".
    seed_window_px : int
        Window of the non-maximum suppression that picks seeds.
    min_seed_confidence : float
        Seeds need at least this confidence.
    seed_spacing_px : float
        Minimum distance of a new seed from existing strands; strands stop at half of it.
    min_score : float
        Tracing stops when the best S(q_j) is below this.
    min_points : int
        Strands with fewer points are dropped.
    max_steps : int
        Hard cap on steps per direction.
    max_seeds : int
        Hard cap on the number of seeds tried.
    """

    model_config = ConfigDict(extra="forbid")

    lam: float = Field(math.pi / 16, gt=0, le=math.pi / 2)
    alpha: float = Field(math.pi / 4, gt=0, le=math.pi / 2)
    epsilon: float = Field(0.4, gt=0)
    radius_px: float = Field(4.0, ge=1.0)
    n_arc: int = Field(17, ge=3)
    curvature_window: int = Field(5, ge=1)
    seed_window_px: int = Field(9, ge=3)
    min_seed_confidence: float = Field(0.2, ge=0, le=1)
    seed_spacing_px: float = Field(10.0, ge=1.0)
    min_score: float = Field(0.05, ge=0, le=1)
    min_points: int = Field(3, ge=2)
    max_steps: int = Field(5000, ge=1)
    max_seeds: int = Field(20000, ge=1)


@lru_cache(maxsize=4096)
def _bresenham_cached(dx: int, dy: int) -> np.ndarray:
    """Integer offsets of the Bresenham line from (0, 0) to (dx, dy), start excluded."""
    x, y = 0, 0
    sx, sy = (1 if dx > 0 else -1), (1 if dy > 0 else -1)
    adx, ady = abs(dx), abs(dy)
    err = adx - ady
    pts = []
    while (x, y) != (dx, dy):
        e2 = 2 * err
        if e2 > -ady:
            err -= ady
            x += sx
        if e2 < adx:
            err += adx
            y += sy
        pts.append((x, y))
    if not pts:
        pts.append((0, 0))
    out = np.array(pts, dtype=np.int64)
    out.setflags(write=False)
    return out


def bresenham(c0: int, r0: int, c1: int, r1: int) -> np.ndarray:
    """Pixels ``(K, 2)`` (col, row) passed by the line from (c0, r0) to (c1, r1), start excluded.

    Pitteway & Watkinson's (1980) integer line algorithm; the end pixel is included.
    """
    return _bresenham_cached(int(c1) - int(c0), int(r1) - int(r0)) + np.array([int(c0), int(r0)])


def find_seeds(confidence: np.ndarray, mask: np.ndarray, params: StrandParams) -> np.ndarray:
    """Seed pixels ``(K, 2)`` (col, row) by non-maximum suppression, most confident first."""
    conf = np.where(mask, confidence, 0).astype(np.float32)
    k = int(params.seed_window_px) | 1
    dil = cv2.dilate(conf, np.ones((k, k), np.uint8))
    cand = (conf >= dil) & (conf >= params.min_seed_confidence) & mask
    rr, cc = np.nonzero(cand)
    order = np.argsort(-conf[rr, cc], kind="stable")[: params.max_seeds]
    return np.stack([cc[order], rr[order]], axis=1)


def _paths(c0: int, r0: int, cand: np.ndarray):
    """Bresenham pixels of all candidate paths from (c0, r0), padded to a common length.

    Bresenham's algorithm steps along the major axis and takes, at every step, the pixel
    nearest to the ideal line; that is computed here for all candidates at once.
    Returns ``cols (J, L)``, ``rows (J, L)`` and ``valid (J, L)``; the start is excluded.
    """
    dx = np.round(cand[:, 0]).astype(np.int64) - c0
    dy = np.round(cand[:, 1]).astype(np.int64) - r0
    n = np.maximum(np.abs(dx), np.abs(dy))
    L = max(1, int(n.max()))
    t = np.arange(1, L + 1)[None, :]
    nn = np.maximum(n, 1)[:, None]
    # nearest pixel on the minor axis, ties towards the start (integer arithmetic, as Bresenham)
    pc = c0 + np.sign(dx)[:, None] * ((2 * np.abs(dx)[:, None] * t + nn - 1) // (2 * nn))
    pr = r0 + np.sign(dy)[:, None] * ((2 * np.abs(dy)[:, None] * t + nn - 1) // (2 * nn))
    ok = t <= np.maximum(n, 1)[:, None]
    return pc, pr, ok


def arc_scores(angle: np.ndarray, mask: np.ndarray, p: np.ndarray, theta_p: float,
               cand: np.ndarray, lam: float, alpha: float) -> np.ndarray:
    """Eq. (3) score S(q_j) of every candidate ``cand (J, 2)`` (col, row) from point ``p``.

    dtheta_ijk is read as the difference between the direction the current point p_i takes
    on the path to q_j (the chord p_i -> q_j) and the orientation at the k-th Bresenham pixel
    of that path; with it, the score prefers the path that runs *along* the field, and the
    factor 1 - |dtheta| / (2 alpha) damps paths at larger angular differences (sec. 5.2.1).
    ``theta_p`` (the field orientation at p_i) is kept for API symmetry.
    """
    H, W = angle.shape
    c0, r0 = int(round(p[0])), int(round(p[1]))
    phi = np.arctan2(cand[:, 1] - p[1], cand[:, 0] - p[0])
    pc, pr, ok = _paths(c0, r0, cand)
    inside = ok & (pc >= 0) & (pc < W) & (pr >= 0) & (pr < H)
    pcc = np.clip(pc, 0, W - 1)
    prc = np.clip(pr, 0, H - 1)
    th = angle[prc, pcc]
    dd = np.abs(np.mod(th - phi[:, None] + np.pi / 2, np.pi) - np.pi / 2)
    dd = np.where(inside & mask[prc, pcc], dd, np.pi / 2)
    val = (dd <= lam) * (1.0 - dd / (2.0 * alpha))
    n = ok.sum(1)
    return (val * ok).sum(1) / np.maximum(n, 1)


def _trace_direction(angle, mask, blocked, p0, t0, params: StrandParams) -> list[np.ndarray]:
    """Trace from ``p0`` with initial travel vector ``t0``; returns the new points (p0 excluded)."""
    H, W = angle.shape
    r = params.radius_px
    offs = np.linspace(-params.alpha, params.alpha, params.n_arc)
    tie = 1e-6 * np.abs(offs)
    pts: list[np.ndarray] = []
    p = np.asarray(p0, float)
    heading = math.atan2(t0[1], t0[0])
    curv: list[float] = []
    prev_dir = heading
    for _ in range(params.max_steps):
        ci, ri = int(round(p[0])), int(round(p[1]))
        theta_p = float(angle[ri, ci])
        # align the field's (mod pi) direction with the travel direction
        phi0 = theta_p if math.cos(theta_p - heading) >= 0 else theta_p + math.pi
        phis = phi0 + offs
        cand = np.stack([p[0] + r * np.cos(phis), p[1] + r * np.sin(phis)], axis=1)
        s = arc_scores(angle, mask, p, theta_p, cand, params.lam, params.alpha) - tie
        j = int(np.argmax(s))
        if s[j] < params.min_score:
            break
        # the arc is continuous: refine the best candidate's angle between its neighbours
        # (parabola through the three scores), so the step is not quantised to the arc grid
        phi = phis[j]
        if 0 < j < len(phis) - 1:
            den = s[j - 1] - 2 * s[j] + s[j + 1]
            if den < -1e-12:
                phi += float(np.clip(0.5 * (s[j - 1] - s[j + 1]) / den, -0.5, 0.5)) * (phis[1] - phis[0])
        q = np.array([p[0] + r * math.cos(phi), p[1] + r * math.sin(phi)])
        qc, qr = int(round(q[0])), int(round(q[1]))
        if not (0 <= qc < W and 0 <= qr < H) or not mask[qr, qc] or blocked[qr, qc]:
            break
        new_dir = math.atan2(q[1] - p[1], q[0] - p[0])
        if pts or curv:
            k = (new_dir - prev_dir + math.pi) % (2 * math.pi) - math.pi
            if len(curv) >= params.curvature_window:
                mean_k = float(np.mean(curv[-params.curvature_window:]))
                if abs(k - mean_k) > params.epsilon:
                    break
            curv.append(k)
        else:
            curv.append(0.0)
        prev_dir = new_dir
        heading = new_dir
        pts.append(q)
        p = q
    return pts


def trace_strands(angle: np.ndarray, confidence: np.ndarray, mask: np.ndarray,
                  params: StrandParams | None = None) -> list[np.ndarray]:
    """Trace sparse strands through an orientation field by arc sampling (sec. 5.2.1, eq. 3).

    Parameters
    ----------
    angle : ndarray (H, W)
        Orientation, radians mod pi, image space (+col towards +row).
    confidence : ndarray (H, W)
        Confidence in [0, 1]; seeds are its NMS maxima.
    mask : ndarray of bool (H, W)
        Where strands may run.
    params : StrandParams, optional
        Tracer parameters (paper defaults).

    Returns
    -------
    list of ndarray
        One ``(N, 2)`` float64 array of (col, row) pixel-index coordinates per strand,
        in tracing order, most confident seed first.

    Raises
    ------
    InputError
        If the three arrays do not have the same 2-D shape.
    """
    params = params or StrandParams()
    angle = np.asarray(angle, np.float32)
    confidence = np.asarray(confidence, np.float32)
    mask = np.asarray(mask, bool)
    if angle.ndim != 2 or angle.shape != confidence.shape or angle.shape != mask.shape:
        raise InputError("trace_strands", f"angle {angle.shape}, confidence {confidence.shape} and "
                         f"mask {mask.shape} must be the same (H, W) shape")
    H, W = angle.shape
    blocked = np.zeros((H, W), np.uint8)
    strands: list[np.ndarray] = []
    seeds = find_seeds(confidence, mask, params)
    half = max(1, int(round(params.seed_spacing_px / 2)))
    thick = 2 * half + 1
    for c, r in seeds:
        r0, r1, c0, c1 = max(0, r - half), r + half + 1, max(0, c - half), c + half + 1
        if blocked[r0:r1, c0:c1].any():
            continue
        th = float(angle[r, c])
        t = np.array([math.cos(th), math.sin(th)])
        p0 = np.array([c, r], float)
        fwd = _trace_direction(angle, mask, blocked, p0, t, params)
        bwd = _trace_direction(angle, mask, blocked, p0, -t, params)
        pts = bwd[::-1] + [p0] + fwd
        if len(pts) < params.min_points:
            continue
        arr = np.asarray(pts, float)
        strands.append(arr)
        cv2.polylines(blocked, [np.round(arr).astype(np.int32).reshape(-1, 1, 2)], False, 1,
                      thickness=thick)
    return strands


def resample_polyline(pts: np.ndarray, step: float) -> np.ndarray:
    """Resample a polyline ``(N, 2)`` at (nearly) uniform arc length ``step``; ends kept."""
    pts = np.asarray(pts, float)
    if len(pts) < 2:
        return pts.copy()
    seg = np.hypot(*np.diff(pts, axis=0).T)
    s = np.concatenate([[0], np.cumsum(seg)])
    L = s[-1]
    if L <= 0:
        return pts[:1].copy()
    n = max(2, int(round(L / step)) + 1)
    t = np.linspace(0, L, n)
    return np.stack([np.interp(t, s, pts[:, 0]), np.interp(t, s, pts[:, 1])], axis=1)


def straight_strands(mask: np.ndarray, angle: float, spacing_px: float, step_px: float,
                     min_points: int = 3, anchor=None, phase: float = 0.0) -> list[np.ndarray]:
    """Straight sparse strands along one direction across a field (a coherent field, sec. 5.2.1).

    Where the image shows one dominant row direction over the whole field
    (:func:`farm_pipeline.fields.orientation.dominant_row_direction`), tracing eq. (3) through
    the local orientation map O_n follows the noise of the local estimates; the rows of
    such a field are the straight passes of the planter.  The strands are the lines at
    ``angle`` through the field, ``spacing_px`` apart (offsets measured from the field's
    centroid, so the result does not depend on the bounding box), sampled every
    ``step_px``; each run of samples inside the mask with at least ``min_points`` points is
    one strand.  They are the reference set that eq. (4) then deforms near the boundary.

    ``anchor`` (col, row), optional: measure the line offsets (``(k + phase) * spacing_px``)
    and the sample positions from this point instead of the centroid.  Two tiles that give
    the same anchor in region coordinates (each in its own pixel frame) lay the same lattice
    of lines, so the rows of a field crossing a seam are the same lines on both sides
    (issue 16, docs/REGION.md section 5).

    Returns
    -------
    list of ndarray
        ``(N, 2)`` (col, row) polylines.
    """
    m = np.asarray(mask, bool)
    if m.ndim != 2:
        raise InputError("mask", f"expected (H, W), got shape {m.shape}")
    if spacing_px <= 0 or step_px <= 0:
        raise InputError("spacing_px", f"spacing and step must be > 0, got {spacing_px}, {step_px}")
    rr, cc = np.nonzero(m)
    if len(rr) == 0:
        return []
    H, W = m.shape
    u = np.array([math.cos(angle), math.sin(angle)])  # along the rows
    nrm = np.array([-u[1], u[0]])  # across
    ctr = np.array([cc.mean(), rr.mean()]) if anchor is None else np.asarray(anchor, np.float64)
    pts = np.stack([cc, rr], axis=1).astype(np.float64) - ctr
    a_lo, a_hi = float((pts @ u).min()) - 1.0, float((pts @ u).max()) + 1.0
    n_lo, n_hi = float((pts @ nrm).min()), float((pts @ nrm).max())
    k0, k1 = int(math.floor(n_lo / spacing_px - phase)), int(math.ceil(n_hi / spacing_px - phase))
    if anchor is None:
        t = np.arange(a_lo, a_hi + step_px, step_px)
    else:  # sample positions on the lattice too: the same points in every tile
        t = np.arange(math.floor(a_lo / step_px), math.ceil(a_hi / step_px) + 1) * step_px
    out = []
    for k in range(k0, k1 + 1):
        line = ctr + ((k + phase) * spacing_px) * nrm + t[:, None] * u
        c = np.floor(line[:, 0] + 0.5).astype(np.int64)
        r = np.floor(line[:, 1] + 0.5).astype(np.int64)
        inside = (c >= 0) & (c < W) & (r >= 0) & (r < H)
        inside[inside] = m[r[inside], c[inside]]
        if not inside.any():
            continue
        runs = np.flatnonzero(np.diff(np.concatenate([[0], inside.astype(np.int8), [0]])))
        for st, en in zip(runs[0::2], runs[1::2]):
            if en - st >= min_points:
                out.append(line[st:en].copy())
    return out
