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
and pbar_i the point's initial position.  E is minimised with torch's Adam for 50
iterations (omega1 = 10, omega2 = 50: the paper's values).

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
import torch
from pydantic import BaseModel, ConfigDict, Field
from scipy import ndimage
from scipy.spatial import cKDTree

from farm_pipeline.core.errors import InputError
from farm_pipeline.fields.strands import resample_polyline

__all__ = ["DeformParams", "BoundaryField", "boundary_field", "boundary_field_labels", "deform_strands", "strand_energy"]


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

    def sample(self, pts: np.ndarray):
        """(m, d(B)) at ``pts (N, 2)`` (col, row), nearest pixel."""
        H, W = self.distance.shape
        c = np.clip(np.round(pts[:, 0]).astype(np.int64), 0, W - 1)
        r = np.clip(np.round(pts[:, 1]).astype(np.int64), 0, H - 1)
        return self.distance[r, c], self.tangent[r, c]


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
    for fid in np.unique(lab[bnd]):
        rr, cc = np.nonzero(lab == fid)
        r0, r1 = max(0, rr.min() - 4), min(H, rr.max() + 5)
        c0, c1 = max(0, cc.min() - 4), min(W, cc.max() + 5)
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


def _directions(P: torch.Tensor, prev: torch.Tensor, nxt: torch.Tensor) -> torch.Tensor:
    v = P[nxt] - P[prev]
    return v / (torch.linalg.norm(v, dim=1, keepdim=True) + 1e-9)


def strand_energy(P, Pbar, prev, nxt, interior, beta, tb, pairs, params: DeformParams):
    """Total energy E of eq. (4) for stacked points ``P (N, 2)`` (torch).

    ``beta (N,)`` and ``tb (N, 2)`` (boundary tangents) are treated as constants of an
    iteration; ``pairs (K, 2)`` index the neighbourhood N(p); ``interior`` marks points with
    both neighbours on their strand (the curvature term applies there).
    """
    d = _directions(P, prev, nxt)
    e_b = beta * (1.0 - torch.abs((d * tb).sum(1)))
    e_n = torch.zeros_like(beta)
    if pairs.shape[0]:
        dots = torch.abs((d[pairs[:, 0]] * d[pairs[:, 1]]).sum(1))
        e_n = e_n.index_add(0, pairs[:, 0], 1.0 - dots) * (1.0 - beta)
    unit = params.length_unit_px or params.point_spacing_px
    lap = (P[prev] - 2 * P + P[nxt]) / unit
    e_r = (((P - Pbar) / unit) ** 2).sum(1) + params.omega1 * (lap**2).sum(1) * interior
    return (params.omega2 * (e_b + e_n) + e_r).sum()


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

    n_threads = torch.get_num_threads()
    torch.set_num_threads(1)  # tiny tensors: extra threads only add synchronisation cost
    try:
        out = _optimise(P0, prev, nxt, interior, pairs, bf, params)
    finally:
        torch.set_num_threads(n_threads)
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
    """Adam on eq. (4); beta and d(B(p)) are re-read at the current positions every iteration."""
    Pbar = torch.tensor(P0)
    if params.confine_to_boundary_range:
        m0, _ = bf.sample(P0)
        free = torch.from_numpy((m0 < params.boundary_range_px).astype(np.float32))[:, None]
    else:
        free = torch.ones((len(P0), 1))
    delta = torch.zeros_like(Pbar, requires_grad=True)
    t_prev, t_nxt = torch.from_numpy(prev), torch.from_numpy(nxt)
    t_int = torch.from_numpy(interior)
    t_pairs = torch.from_numpy(pairs)
    opt = torch.optim.Adam([delta], lr=params.lr)
    P = Pbar + free * delta
    for _ in range(params.iterations):
        with torch.no_grad():
            mdist, tb = bf.sample(P.detach().numpy())
            beta = torch.from_numpy(np.maximum(1.0 - mdist / params.boundary_range_px, 0.0).astype(np.float32))
            tbt = torch.from_numpy(np.ascontiguousarray(tb))
        opt.zero_grad()
        P = Pbar + free * delta
        E = strand_energy(P, Pbar, t_prev, t_nxt, t_int, beta, tbt, t_pairs, params)
        E.backward()
        opt.step()
        P = Pbar + free * delta
    return P.detach().numpy().astype(np.float64)
