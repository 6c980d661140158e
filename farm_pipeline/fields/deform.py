"""Deformation of sparse strands by energy minimisation (paper sec. 5.2.2, eq. 4).

The energy of every strand point p_i is::

    E_B(p_i) = beta * (1 - |d(p_i) . d(B(p_i))|)                    boundary constraint
    E_N(p_i) = (1 - beta) * sum_{n in N(p_i)} (1 - |d(p_i) . d(n)|)  neighbourhood constraint
    E_R(p_i) = |p_i - pbar_i|^2 + omega1 |p_{i-1} - 2 p_i + p_{i+1}|^2   strand regulariser

    E = sum_i omega2 (E_B(p_i) + E_N(p_i)) + E_R(p_i)                 (4)

with beta = max(1 - m / l, 0), m the distance of p_i from the field boundary (a distance
transform of the mask, fig. 5(a)), B(p_i) the nearest boundary point (the index output of
the Euclidean distance transform) and d(B) the boundary tangent there; d(p) is the unit
direction of the strand at p (central difference), N(p) the points of *other* strands
within ``neighbour_radius_px`` whose direction differs by less than ``neighbour_angle``,
and pbar_i the point's initial position.  E is minimised with Adam for 50
iterations (omega1 = 10, omega2 = 50: the paper's values) on its analytic gradient
(:class:`_Eq4`: batched numpy over all strands of a tile, no autograd graph).

**Boundary range.**  The paper's l is "the influence range of the boundary constraint": the
boundary bends a strand only where beta > 0, i.e. within l of the field edge.  Eq. (4) as
written still lets a bend travel further: the curvature term omega1 |p_{i-1} - 2p_i + p_{i+1}|^2
and the neighbourhood term E_N carry the displacement of the points near the edge along the
strand and across to its neighbours, deep into the field (on a real field this turned
straight passes into S-curves).  With ``confine_to_boundary_range`` (default) only points
whose initial position lies within l of the boundary (m(pbar_i) < l, i.e. beta(pbar_i) > 0)
are free: ``p_i = pbar_i + [m(pbar_i) < l] * delta_i`` and Adam optimises delta, so the
displacement is exactly zero beyond the boundary range and eq. (4) is minimised over the
points inside it (the frozen interior points act as the fixed ends of the bend).

Pixels on the array border are not treated as field boundary: a field cut by the tile
edge is not bounded there.
"""

from __future__ import annotations

import math

import cv2
import numpy as np
from pydantic import BaseModel, ConfigDict, Field
from scipy import ndimage
from scipy.spatial import cKDTree

from farm_pipeline.core.errors import InputError
from farm_pipeline.fields.strands import resample_polyline

__all__ = ["DeformParams", "BoundaryField", "boundary_field", "boundary_field_labels", "deform_strands", "strand_energy",
           "strand_energy_gradient"]


class DeformParams(BaseModel):
    """Parameters of eq. (4); defaults are the paper's where it gives them.

    Attributes
    ----------
    omega1, omega2 : float
        Weights of eq. (4) (paper: 10 and 50).
    iterations : int
        Adam iterations (paper: 50).
    boundary_range_px : float
        l of beta = max(1 - m / l, 0): the influence range of the boundary, in pixels.
    lr : float
        Adam learning rate (pixels per iteration, roughly).
    point_spacing_px : float
        Strands are resampled at this arc length before optimising.
    neighbour_radius_px : float
        Radius of N(p).
    neighbour_angle : float
        Maximum direction difference (radians) of a neighbour in N(p).
    max_neighbours : int
        At most this many nearest neighbours per point enter N(p).
    confine_to_boundary_range : bool
        Only points within ``boundary_range_px`` of the boundary move (see the module
        docstring); False is eq. (4) over all points.
    length_unit_px : float, optional
        Unit of length of E_R (default: ``point_spacing_px``).  The paper does not state
        the unit of p; measuring positions in strand-point spacings makes the weights
        omega1, omega2 act the same at every image resolution (in raw pixels E_R would
        dwarf E_B at fine resolutions and no strand would bend).
    """

    model_config = ConfigDict(extra="forbid")

    omega1: float = Field(10.0, ge=0)
    omega2: float = Field(50.0, ge=0)
    iterations: int = Field(50, ge=0)
    boundary_range_px: float = Field(20.0, gt=0)
    lr: float = Field(0.5, gt=0)
    point_spacing_px: float = Field(4.0, gt=0)
    neighbour_radius_px: float = Field(24.0, gt=0)
    neighbour_angle: float = Field(math.pi / 6, gt=0, le=math.pi / 2)
    max_neighbours: int = Field(4, ge=0)
    length_unit_px: float | None = Field(None, gt=0)
    confine_to_boundary_range: bool = True


class BoundaryField:
    """Distance to the field boundary and the boundary tangent at the nearest boundary point.

    Attributes
    ----------
    distance : ndarray float32 (H, W)
        m(p): Euclidean distance (pixels) to the nearest boundary pixel.
    tangent : ndarray float32 (H, W, 2)
        d(B(p)): unit tangent (col, row) of the boundary at the nearest boundary pixel.
    """

    def __init__(self, distance: np.ndarray, tangent: np.ndarray):
        self.distance = distance
        self.tangent = tangent

    def flat_index(self, col: np.ndarray, row: np.ndarray) -> np.ndarray:
        """Flat (row-major) index of the pixel nearest to each (col, row), clipped to the array."""
        H, W = self.distance.shape
        return (np.clip(np.round(row).astype(np.int64), 0, H - 1) * W
                + np.clip(np.round(col).astype(np.int64), 0, W - 1))

    def sample(self, pts: np.ndarray):
        """(m, d(B)) at ``pts (N, 2)`` (col, row), nearest pixel."""
        i = self.flat_index(pts[:, 0], pts[:, 1])
        return self.distance.reshape(-1)[i], self.tangent.reshape(-1, 2)[i]


def boundary_field(mask: np.ndarray, smooth_px: float = 2.0) -> BoundaryField:
    """Build the :class:`BoundaryField` of a mask (fig. 5(a) of the paper).

    The boundary pixels are the mask pixels with a 4-neighbour outside the mask (pixels on
    the array border excepted); their tangent is perpendicular to the gradient of the
    Gaussian-smoothed mask.
    """
    m = np.asarray(mask, bool)
    H, W = m.shape
    er = cv2.erode(m.astype(np.uint8), np.array([[0, 1, 0], [1, 1, 1], [0, 1, 0]], np.uint8),
                   borderType=cv2.BORDER_REPLICATE).astype(bool)
    bnd = m & ~er
    if not bnd.any():
        # the mask fills the whole array: no boundary anywhere
        return BoundaryField(np.full((H, W), np.inf, np.float32), np.zeros((H, W, 2), np.float32))
    sm = cv2.GaussianBlur(m.astype(np.float32), (0, 0), smooth_px)
    gy, gx = np.gradient(sm)
    tx, ty = -gy, gx
    nrm = np.hypot(tx, ty)
    nrm[nrm == 0] = 1
    tx, ty = tx / nrm, ty / nrm
    dist, (ir, ic) = ndimage.distance_transform_edt(~bnd, return_indices=True)
    tan = np.stack([tx[ir, ic], ty[ir, ic]], axis=-1).astype(np.float32)
    return BoundaryField(dist.astype(np.float32), tan)


def boundary_field_labels(labels: np.ndarray, smooth_px: float = 2.0) -> BoundaryField:
    """:class:`BoundaryField` of every field of a label image at once (0 = not a field).

    A field pixel is on the boundary where a 4-neighbour has another label. The nearest
    boundary pixel of a point inside field A is always on A's own boundary (any other
    field's boundary lies beyond it), so one distance transform serves all fields.  The
    tangent is that of the smoothed indicator of the pixel's own field.
    """
    lab = np.asarray(labels)
    H, W = lab.shape
    pad = np.pad(lab, 1, mode="edge")
    c = pad[1:-1, 1:-1]
    diff = (pad[:-2, 1:-1] != c) | (pad[2:, 1:-1] != c) | (pad[1:-1, :-2] != c) | (pad[1:-1, 2:] != c)
    bnd = (c != 0) & diff
    if not bnd.any():
        return BoundaryField(np.full((H, W), np.inf, np.float32), np.zeros((H, W, 2), np.float32))
    tx = np.zeros((H, W), np.float32)
    ty = np.zeros((H, W), np.float32)
    fids = np.unique(lab[bnd])
    # bounding box of every field in one pass (labels are small non-negative integers)
    boxes = ndimage.find_objects(lab) if np.issubdtype(lab.dtype, np.integer) and lab.min() >= 0 \
        and fids.max() < 1 << 20 else None
    for fid in fids:
        if boxes is not None:
            rs, cs = boxes[int(fid) - 1]
            rmin, rmax, cmin, cmax = rs.start, rs.stop - 1, cs.start, cs.stop - 1
        else:
            rr, cc = np.nonzero(lab == fid)
            rmin, rmax, cmin, cmax = rr.min(), rr.max(), cc.min(), cc.max()
        r0, r1 = max(0, rmin - 4), min(H, rmax + 5)
        c0, c1 = max(0, cmin - 4), min(W, cmax + 5)
        sub = (lab[r0:r1, c0:c1] == fid).astype(np.float32)
        sm = cv2.GaussianBlur(sub, (0, 0), smooth_px)
        gy, gx = np.gradient(sm)
        sel = bnd[r0:r1, c0:c1] & (sub > 0)
        tx[r0:r1, c0:c1][sel] = -gy[sel]
        ty[r0:r1, c0:c1][sel] = gx[sel]
    nrm = np.hypot(tx, ty)
    nrm[nrm == 0] = 1
    tx, ty = tx / nrm, ty / nrm
    dist, (ir, ic) = ndimage.distance_transform_edt(~bnd, return_indices=True)
    tan = np.stack([tx[ir, ic], ty[ir, ic]], axis=-1).astype(np.float32)
    return BoundaryField(dist.astype(np.float32), tan)


class _Eq4:
    """Eq. (4) and its analytic gradient for a fixed set of stacked strands (numpy, no autograd).

    Built once per optimisation from the strand topology (``prev``/``nxt``/``interior``) and the
    neighbourhood pairs, so every iteration is a handful of vectorised numpy operations over all
    points of the tile.  With ``d_i = v_i / (|v_i| + eps)``, ``v_i = p_{nxt(i)} - p_{prev(i)}``:

    * dE_B/dd_i = -omega2 beta_i sgn(d_i . d(B_i)) d(B_i)
    * dE_N/dd_a = -omega2 (1 - beta_a) sgn(d_a . d_b) d_b for every pair (a, b) of N, and the
      same with a and b exchanged for d_b (two ``bincount`` scatters)
    * dd/dv = I / (|v| + eps) - v v^T / (|v| (|v| + eps)^2), then dE/dp_nxt += dE/dv, dE/dp_prev -= dE/dv
    * dE_R/dp_i = 2 (p_i - pbar_i) / u^2 + omega1 sum over the Laplacians L_j = (p_{j-1} - 2p_j + p_{j+1}) / u
      that contain p_i of 2 L_j c_ij / u (c = 1, -2, 1)

    beta and d(B) are constants of an iteration (re-read at the current positions by the
    caller), as in the paper's iterative minimisation; |x| has derivative sgn(x) (0 at 0).
    """

    def __init__(self, Pbar, prev, nxt, interior, pairs, params: DeformParams):
        self.Pbar = np.asarray(Pbar, np.float64)
        self.prev = np.asarray(prev, np.int64)
        self.nxt = np.asarray(nxt, np.int64)
        self.interior = np.asarray(interior, np.float64)
        pairs = np.asarray(pairs, np.int64).reshape(-1, 2)
        self.pa, self.pb = pairs[:, 0], pairs[:, 1]
        self.pab = np.concatenate([self.pa, self.pb])  # scatter targets of the E_N gradient
        self.np_ = np.concatenate([self.nxt, self.prev])  # scatter targets of dE/dv and the Laplacian
        self.n = len(self.Pbar)
        self.unit = float(params.length_unit_px or params.point_spacing_px)
        self.omega1, self.omega2 = float(params.omega1), float(params.omega2)

    def _directions(self, x, y):
        vx, vy = x[self.nxt] - x[self.prev], y[self.nxt] - y[self.prev]
        nv = np.sqrt(vx * vx + vy * vy)
        ne = nv + 1e-9
        return vx, vy, nv, ne, vx / ne, vy / ne

    def energy(self, P, beta, tb) -> float:
        """E of eq. (4) at ``P (N, 2)``."""
        P = np.asarray(P, np.float64)
        beta = np.asarray(beta, np.float64)
        tb = np.asarray(tb, np.float64)
        x, y = P[:, 0], P[:, 1]
        _, _, _, _, dx, dy = self._directions(x, y)
        e_b = beta * (1.0 - np.abs(dx * tb[:, 0] + dy * tb[:, 1]))
        e_n = 0.0
        if len(self.pa):
            dots = np.abs(dx[self.pa] * dx[self.pb] + dy[self.pa] * dy[self.pb])
            e_n = np.bincount(self.pa, 1.0 - dots, self.n) * (1.0 - beta)
        u = self.unit
        lx = (x[self.prev] - 2 * x + x[self.nxt]) / u
        ly = (y[self.prev] - 2 * y + y[self.nxt]) / u
        rx, ry = (x - self.Pbar[:, 0]) / u, (y - self.Pbar[:, 1]) / u
        e_r = rx * rx + ry * ry + self.omega1 * (lx * lx + ly * ly) * self.interior
        return float((self.omega2 * (e_b + e_n) + e_r).sum())

    def gradient(self, P, beta, tb) -> np.ndarray:
        """dE/dP ``(N, 2)`` of eq. (4) at ``P`` (beta, d(B) held constant)."""
        P = np.asarray(P, np.float64)
        g = np.empty_like(P)
        g[:, 0], g[:, 1] = self.gradient_xy(P[:, 0], P[:, 1], np.asarray(beta, np.float64),
                                            np.asarray(tb, np.float64))
        return g

    def gradient_xy(self, x, y, beta, tb):
        """dE/dx, dE/dy for point columns ``x, y (N,)`` (the optimiser's layout)."""
        w2, u, n = self.omega2, self.unit, self.n
        vx, vy, nv, ne, dx, dy = self._directions(x, y)
        tx, ty = tb[:, 0], tb[:, 1]
        wb = -w2 * beta * np.sign(dx * tx + dy * ty)
        gdx, gdy = wb * tx, wb * ty
        if len(self.pa):
            pa, pb = self.pa, self.pb
            dax, day, dbx, dby = dx[pa], dy[pa], dx[pb], dy[pb]
            w = -w2 * (1.0 - beta[pa]) * np.sign(dax * dbx + day * dby)
            gdx += np.bincount(self.pab, np.concatenate([w * dbx, w * dax]), n)
            gdy += np.bincount(self.pab, np.concatenate([w * dby, w * day]), n)
        with np.errstate(divide="ignore", invalid="ignore"):
            k = np.where(nv > 0, (vx * gdx + vy * gdy) / (nv * ne * ne), 0.0)
        gvx, gvy = gdx / ne - vx * k, gdy / ne - vy * k
        c = 2.0 * self.omega1 / (u * u)
        lx = c * self.interior * (x[self.prev] - 2 * x + x[self.nxt])
        ly = c * self.interior * (y[self.prev] - 2 * y + y[self.nxt])
        r = 2.0 / (u * u)
        gx = r * (x - self.Pbar[:, 0]) - 2.0 * lx + np.bincount(self.np_, np.concatenate([gvx + lx, lx - gvx]), n)
        gy = r * (y - self.Pbar[:, 1]) - 2.0 * ly + np.bincount(self.np_, np.concatenate([gvy + ly, ly - gvy]), n)
        return gx, gy


def strand_energy(P, Pbar, prev, nxt, interior, beta, tb, pairs, params: DeformParams) -> float:
    """Total energy E of eq. (4) for stacked points ``P (N, 2)`` (arrays or CPU tensors).

    ``beta (N,)`` and ``tb (N, 2)`` (boundary tangents) are treated as constants of an
    iteration; ``pairs (K, 2)`` index the neighbourhood N(p); ``interior`` marks points with
    both neighbours on their strand (the curvature term applies there).
    """
    return _Eq4(Pbar, prev, nxt, interior, pairs, params).energy(P, beta, tb)


def strand_energy_gradient(P, Pbar, prev, nxt, interior, beta, tb, pairs, params: DeformParams) -> np.ndarray:
    """Analytic dE/dP ``(N, 2)`` of eq. (4) (see :class:`_Eq4`), arguments as :func:`strand_energy`."""
    return _Eq4(Pbar, prev, nxt, interior, pairs, params).gradient(P, beta, tb)


def deform_strands(strands: list[np.ndarray], mask: np.ndarray, params: DeformParams | None = None,
                   boundary: BoundaryField | None = None, groups=None) -> list[np.ndarray]:
    """Deform sparse strands by minimising eq. (4) with Adam (sec. 5.2.2).

    Parameters
    ----------
    strands : list of ndarray
        ``(N, 2)`` (col, row) polylines (e.g. from :func:`trace_strands`).
    mask : ndarray of bool (H, W)
        The field; defines m(p) and B(p).
    params : DeformParams, optional
    boundary : BoundaryField, optional
        Precomputed :func:`boundary_field` of ``mask`` (or :func:`boundary_field_labels`).
    groups : sequence of int, optional
        Field id of every strand: all fields of a tile are then optimised in one run,
        ``mask`` is the label image, neighbourhoods N(p) stay inside a field and each
        strand is trimmed to its own field.

    Returns
    -------
    list of ndarray
        The deformed strands, resampled at ``point_spacing_px``, trimmed to the mask
        (with ``groups``: a list of ``(group, strand)`` pairs).
    """
    params = params or DeformParams()
    lab = np.asarray(mask)
    if lab.ndim != 2:
        raise InputError("mask", f"expected (H, W), got shape {lab.shape}")
    if groups is None:
        lab = lab.astype(bool).astype(np.int32)
        gl = [1] * len(strands)
    else:
        gl = [int(g) for g in groups]
        if len(gl) != len(strands):
            raise InputError("groups", f"{len(gl)} groups for {len(strands)} strands")
    keep = [(g, resample_polyline(s, params.point_spacing_px)) for g, s in zip(gl, strands) if len(s) >= 2]
    keep = [(g, s) for g, s in keep if len(s) >= 3]
    if not keep:
        return []
    rs = [s for _, s in keep]
    sgroup = np.array([g for g, _ in keep])
    bf = boundary or (boundary_field(lab > 0) if groups is None else boundary_field_labels(lab))
    lens = np.array([len(s) for s in rs])
    start = np.concatenate([[0], np.cumsum(lens)[:-1]])
    sid = np.repeat(np.arange(len(rs)), lens)
    idx = np.arange(lens.sum())
    first = start[sid]
    last = first + lens[sid] - 1
    prev = np.maximum(idx - 1, first)
    nxt = np.minimum(idx + 1, last)
    interior = ((idx > first) & (idx < last)).astype(np.float32)
    P0 = np.concatenate(rs).astype(np.float32)

    # neighbourhood N(p): other strands, similar orientation (fixed from the initial strands)
    v = P0[nxt] - P0[prev]
    d0 = v / (np.linalg.norm(v, axis=1, keepdims=True) + 1e-9)
    pairs = np.zeros((0, 2), np.int64)
    if params.max_neighbours > 0 and len(rs) > 1:
        # neighbours are searched within each group (field) on its own, so a field's result
        # does not depend on which other fields are optimised in the same batch
        pgroup = sgroup[sid]
        found = []
        for g in np.unique(pgroup):
            sel = np.flatnonzero(pgroup == g)
            if len(sel) < 2:
                continue
            tree = cKDTree(P0[sel])
            k = min(len(sel), params.max_neighbours * 4 + 1)
            dist, nb = tree.query(P0[sel], k=k, distance_upper_bound=params.neighbour_radius_px)
            dist, nb = dist.reshape(len(sel), -1), nb.reshape(len(sel), -1)
            ok = np.isfinite(dist) & (nb < len(sel))
            nbc = sel[np.where(ok, nb, 0)]
            me = sel[:, None]
            ok &= sid[nbc] != sid[me]
            ok &= np.abs((d0[nbc] * d0[me]).sum(-1)) >= math.cos(params.neighbour_angle)
            # keep the max_neighbours nearest valid ones
            rank = np.cumsum(ok, axis=1)
            ok &= rank <= params.max_neighbours
            found.append(np.stack([np.broadcast_to(me, ok.shape)[ok], nbc[ok]], axis=1))
        if found:
            pairs = np.concatenate(found).astype(np.int64)

    out = _optimise(P0, prev, nxt, interior, pairs, bf, params)
    H, W = lab.shape
    res = []
    for s0, n, g in zip(start, lens, sgroup):
        s = out[s0 : s0 + n]
        c = np.round(s[:, 0]).astype(int)
        r = np.round(s[:, 1]).astype(int)
        inside = (c >= 0) & (c < W) & (r >= 0) & (r < H)
        inside[inside] = lab[r[inside], c[inside]] == g
        # keep the longest run of points inside the mask
        if not inside.any():
            continue
        runs = np.flatnonzero(np.diff(np.concatenate([[0], inside.astype(int), [0]])))
        st, en = runs[0::2], runs[1::2]
        j = int(np.argmax(en - st))
        if en[j] - st[j] >= 2:
            res.append(s[st[j] : en[j]] if groups is None else (int(g), s[st[j] : en[j]]))
    return res


def _optimise(P0, prev, nxt, interior, pairs, bf: BoundaryField, params: DeformParams) -> np.ndarray:
    """Adam on eq. (4) with its analytic gradient; beta and d(B(p)) are re-read at the current
    positions every iteration.

    Adam is torch's default (betas 0.9 / 0.999, eps 1e-8) written out in numpy over the
    displacements delta, ``p = pbar + free * delta``.
    """
    eq = _Eq4(P0, prev, nxt, interior, pairs, params)
    Pbar = eq.Pbar
    n = len(Pbar)
    if params.confine_to_boundary_range:
        m0, _ = bf.sample(P0)
        free = (m0 < params.boundary_range_px).astype(np.float64)
    else:
        free = np.ones(n)
    b1, b2, eps = 0.9, 0.999, 1e-8
    bx, by = Pbar[:, 0].copy(), Pbar[:, 1].copy()
    dlt = np.zeros((2, n))  # delta, Adam's first and second moments, as (x, y) rows
    m1 = np.zeros((2, n))
    m2 = np.zeros((2, n))
    x, y = bx, by
    dist = bf.distance.reshape(-1)
    tan = bf.tangent.reshape(-1, 2)
    for t in range(1, params.iterations + 1):
        i = bf.flat_index(x, y)  # beta and d(B) at the current positions
        beta = np.maximum(1.0 - dist[i].astype(np.float64) / params.boundary_range_px, 0.0)
        g = np.stack(eq.gradient_xy(x, y, beta, tan[i].astype(np.float64)))
        g *= free
        m1 = b1 * m1 + (1.0 - b1) * g
        m2 = b2 * m2 + (1.0 - b2) * (g * g)
        dlt -= (params.lr / (1.0 - b1**t)) * m1 / (np.sqrt(m2) / math.sqrt(1.0 - b2**t) + eps)
        x, y = bx + free * dlt[0], by + free * dlt[1]
    return np.stack([x, y], axis=1)
