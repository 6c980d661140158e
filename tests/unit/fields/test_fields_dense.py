"""Strand deformation (eq. 4) and iterative dense sampling (paper sec. 5.2.2)."""

import math

import cv2
import numpy as np
import pytest
import torch
from shapely import STRtree
from shapely.geometry import LineString

from farm_pipeline.core.errors import InputError
from farm_pipeline.fields.deform import (DeformParams, boundary_field, boundary_field_labels, deform_strands,
                                         strand_energy, strand_energy_gradient)
from farm_pipeline.fields.dense import DenseParams, dense_strands, strand_spacing


def seg_angles(s):
    d = np.diff(s, axis=0)
    return np.mod(np.arctan2(d[:, 1], d[:, 0]), np.pi)


def adiff(a, b):
    return np.abs(np.mod(np.asarray(a) - b + np.pi / 2, np.pi) - np.pi / 2)


def no_crossings(strands):
    lines = [LineString(s) for s in strands if len(s) >= 2]
    a, b = STRtree(lines).query(lines, predicate="crosses")
    return int((a != b).sum()) == 0


def coverage(mask, strands, spacing):
    ras = np.zeros(mask.shape, np.uint8)
    for s in strands:
        cv2.polylines(ras, [np.round(s).astype(np.int32).reshape(-1, 1, 2)], False, 1, 1)
    d = cv2.distanceTransform((ras == 0).astype(np.uint8), cv2.DIST_L2, 5)
    return float((d[mask] <= max(spacing / 2, 1.0)).mean())


def test_paper_defaults():
    p = DeformParams()
    assert (p.omega1, p.omega2, p.iterations) == (10.0, 50.0, 50)


def test_boundary_field_distance_and_tangent():
    m = np.zeros((60, 80), bool)
    m[10:50, 10:70] = True
    bf = boundary_field(m)
    assert bf.distance[30, 40] == pytest.approx(20, abs=1)
    assert bf.distance[10, 40] == 0
    t = bf.tangent[12, 40]  # nearest boundary: the top edge, running along +col
    assert abs(abs(t[0]) - 1) < 0.05
    t = bf.tangent[30, 12]  # left edge, along +row
    assert abs(abs(t[1]) - 1) < 0.05
    lab = m.astype(np.int32)
    lab[10:50, 40:70] = 2
    bl = boundary_field_labels(lab)
    assert bl.distance[30, 38] <= 1.5  # next to the border between fields 1 and 2


def test_deformation_aligns_strands_with_the_boundary_and_lowers_energy():
    m = np.zeros((120, 200), bool)
    m[20:110, 10:190] = True
    # a strand 4 px from the top boundary, tilted by ~8 deg, and one deep inside
    xs = np.linspace(20, 180, 41)
    s_near = np.stack([xs, 24 + (xs - 20) * math.tan(math.radians(8)) * 0.1], 1)
    s_tilt = np.stack([xs, 26 + (xs - 20) * math.tan(math.radians(20))], 1)
    s_deep = np.stack([xs, 80 + (xs - 20) * math.tan(math.radians(8)) * 0.3], 1)
    strands = [s_near, s_tilt, s_deep]
    # eq. (4) over every point (the tilted strand leaves the boundary range; the confined
    # default is tested below)
    p = DeformParams(boundary_range_px=40, point_spacing_px=4, confine_to_boundary_range=False)
    out = deform_strands(strands, m, p)
    assert len(out) == 3
    before = np.degrees(np.median(adiff(seg_angles(s_tilt), 0.0)))
    after = np.degrees(np.median(adiff(seg_angles(out[1]), 0.0)))
    assert after < 0.6 * before  # turned towards the boundary direction (0 rad)
    for s in out:
        c, r = np.round(s).astype(int).T
        assert m[r, c].all()
    # the optimised positions have a lower eq. (4) energy than the input (same sampling)
    from farm_pipeline.fields.strands import resample_polyline

    rs = [resample_polyline(s, 4) for s in strands]
    lens = np.array([len(s) for s in rs])
    first = np.repeat(np.concatenate([[0], np.cumsum(lens)[:-1]]), lens)
    idx = np.arange(lens.sum())
    last = first + np.repeat(lens, lens) - 1
    prev, nxt = np.maximum(idx - 1, first), np.minimum(idx + 1, last)
    inter = torch.from_numpy(((idx > first) & (idx < last)).astype(np.float32))
    P0 = np.concatenate(rs).astype(np.float32)
    bf = boundary_field(m)

    def energy(P):
        md, tb = bf.sample(P)
        beta = torch.from_numpy(np.maximum(1 - md / 40, 0).astype(np.float32))
        return float(strand_energy(torch.from_numpy(P), torch.from_numpy(P0), torch.from_numpy(prev),
                                   torch.from_numpy(nxt), inter, beta, torch.from_numpy(tb),
                                   torch.zeros((0, 2), dtype=torch.int64), p))

    from farm_pipeline.fields import deform as D

    P1 = D._optimise(P0, prev, nxt, inter.numpy(), np.zeros((0, 2), np.int64), bf, p).astype(np.float32)
    assert energy(P1) < energy(P0)


def test_deformation_displacement_is_zero_beyond_the_boundary_range():
    """Confined eq. (4) (the default): points farther than l from the boundary never move,
    points within l bend towards the boundary direction."""
    m = np.zeros((160, 240), bool)
    m[20:150, 10:230] = True
    l = 20.0
    p = DeformParams(boundary_range_px=l, point_spacing_px=4)
    assert p.confine_to_boundary_range
    # straight strands at 25 deg across the field: their ends are near the boundary
    th = math.radians(25)
    strands = []
    for off in range(-60, 61, 10):
        t = np.arange(-200, 201, 4.0)
        pts = np.stack([120 + t * math.cos(th) - off * math.sin(th), 85 + t * math.sin(th) + off * math.cos(th)], 1)
        c, r = np.round(pts).astype(int).T
        ok = (c >= 0) & (c < 240) & (r >= 0) & (r < 160)
        ok[ok] = m[r[ok], c[ok]]
        pts = pts[ok]
        if len(pts) >= 3:
            strands.append(pts)
    from farm_pipeline.fields import deform as D
    from farm_pipeline.fields.strands import resample_polyline

    rs = [resample_polyline(s, 4) for s in strands]
    lens = np.array([len(s) for s in rs])
    first = np.repeat(np.concatenate([[0], np.cumsum(lens)[:-1]]), lens)
    idx = np.arange(lens.sum())
    last = first + np.repeat(lens, lens) - 1
    prev, nxt = np.maximum(idx - 1, first), np.minimum(idx + 1, last)
    inter = ((idx > first) & (idx < last)).astype(np.float32)
    P0 = np.concatenate(rs).astype(np.float32)
    bf = boundary_field(m)
    # neighbour pairs between adjacent strands, so E_N could carry a bend inwards
    sid = np.repeat(np.arange(len(rs)), lens)
    from scipy.spatial import cKDTree

    pairs = np.array([(i, j) for i, j in cKDTree(P0).query_pairs(12.0) if sid[i] != sid[j]], np.int64)
    pairs = np.concatenate([pairs, pairs[:, ::-1]])
    P1 = D._optimise(P0, prev, nxt, inter, pairs, bf, p)
    disp = np.linalg.norm(P1 - P0, axis=1)
    m0, _ = bf.sample(P0)
    assert (disp[m0 >= l] == 0).all()  # exactly zero beyond the boundary range
    assert disp[m0 < l / 2].max() > 0.5  # and the boundary does bend the strands near it
    # unconfined eq. (4) moves interior points too (what the confinement prevents)
    P2 = D._optimise(P0, prev, nxt, inter, pairs, bf, p.model_copy(update={"confine_to_boundary_range": False}))
    assert np.linalg.norm(P2 - P0, axis=1)[m0 >= 2 * l].max() > 0.05


def _random_strands(rng, lens):
    lens = np.asarray(lens)
    first = np.repeat(np.concatenate([[0], np.cumsum(lens)[:-1]]), lens)
    idx = np.arange(lens.sum())
    last = first + np.repeat(lens, lens) - 1
    prev, nxt = np.maximum(idx - 1, first), np.minimum(idx + 1, last)
    inter = ((idx > first) & (idx < last)).astype(np.float64)
    # wiggly polylines ~4 px apart, and a perturbed copy of them as the current positions
    steps = rng.normal(size=(lens.sum(), 2)) + np.array([4.0, 0.0])
    P0 = np.concatenate([np.cumsum(steps[f:f + n], 0) + [0, 6.0 * k]
                         for k, (f, n) in enumerate(zip(np.concatenate([[0], np.cumsum(lens)[:-1]]), lens))])
    P = P0 + rng.normal(scale=0.7, size=P0.shape)
    beta = rng.uniform(0, 1, len(P0))
    beta[rng.uniform(size=len(P0)) < 0.3] = 0.0  # beyond the boundary range
    tb = rng.normal(size=P0.shape)
    tb /= np.linalg.norm(tb, axis=1, keepdims=True)
    sid = np.repeat(np.arange(len(lens)), lens)
    a = rng.integers(0, len(P0), 4 * len(P0))
    b = rng.integers(0, len(P0), 4 * len(P0))
    pairs = np.stack([a, b], 1)[sid[a] != sid[b]]
    return P, P0, prev, nxt, inter, beta, tb, pairs


def _eq4_autograd(P, P0, prev, nxt, inter, beta, tb, pairs, p):
    """Eq. (4) transcribed in torch (float64), differentiated by autograd: the reference."""
    t = {k: torch.from_numpy(np.asarray(v)) for k, v in dict(P0=P0, prev=prev, nxt=nxt, inter=inter, beta=beta,
                                                             tb=tb, pairs=pairs).items()}
    Pt = torch.tensor(P, dtype=torch.float64, requires_grad=True)
    v = Pt[t["nxt"]] - Pt[t["prev"]]
    d = v / (torch.linalg.norm(v, dim=1, keepdim=True) + 1e-9)
    e_b = t["beta"] * (1 - torch.abs((d * t["tb"]).sum(1)))
    pa, pb = t["pairs"][:, 0], t["pairs"][:, 1]
    e_n = torch.zeros_like(t["beta"]).index_add(0, pa, 1 - torch.abs((d[pa] * d[pb]).sum(1))) * (1 - t["beta"])
    u = p.length_unit_px or p.point_spacing_px
    lap = (Pt[t["prev"]] - 2 * Pt + Pt[t["nxt"]]) / u
    e_r = (((Pt - t["P0"]) / u) ** 2).sum(1) + p.omega1 * (lap**2).sum(1) * t["inter"]
    E = (p.omega2 * (e_b + e_n) + e_r).sum()
    E.backward()
    return float(E.detach()), Pt.grad.numpy()


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_analytic_gradient_of_eq4_matches_autograd_and_finite_differences(seed):
    rng = np.random.default_rng(seed)
    P, P0, prev, nxt, inter, beta, tb, pairs = _random_strands(rng, rng.integers(3, 30, 12))
    p = DeformParams(length_unit_px=2.0)
    args = (P0, prev, nxt, inter, beta, tb, pairs, p)
    g = strand_energy_gradient(P, *args)
    E_ref, g_ref = _eq4_autograd(P, *args)
    assert strand_energy(P, *args) == pytest.approx(E_ref, rel=1e-12)
    assert np.abs(g).max() > 1.0  # a non-trivial gradient
    np.testing.assert_allclose(g, g_ref, rtol=1e-9, atol=1e-9 * np.abs(g_ref).max())
    # central differences of the energy on a sample of coordinates (|.| is smooth away from 0)
    h = 1e-6
    for i in rng.choice(len(P), 25, replace=False):
        for c in (0, 1):
            Pp, Pm = P.copy(), P.copy()
            Pp[i, c] += h
            Pm[i, c] -= h
            fd = (strand_energy(Pp, *args) - strand_energy(Pm, *args)) / (2 * h)
            assert fd == pytest.approx(g[i, c], rel=1e-5, abs=1e-4)


def test_adam_on_the_analytic_gradient_lowers_eq4_like_torch_adam():
    """The numpy Adam of _optimise takes torch.optim.Adam's steps on the same gradients (unconfined;
    the mask covers the array, so beta = 0 everywhere) and lowers E."""
    from farm_pipeline.fields import deform as D

    rng = np.random.default_rng(5)
    P, P0, prev, nxt, inter, beta, tb, pairs = _random_strands(rng, [12, 15, 9])
    P0 = P0 + 20.0
    bf = boundary_field(np.ones((100, 120), bool))
    p = DeformParams(iterations=20, confine_to_boundary_range=False, length_unit_px=2.0)
    P1 = D._optimise(P0, prev, nxt, inter, pairs, bf, p)
    # torch Adam on the autograd energy of the same problem
    zero = np.zeros(len(P0))
    delta = torch.zeros((len(P0), 2), dtype=torch.float64, requires_grad=True)
    opt = torch.optim.Adam([delta], lr=p.lr)
    for _ in range(p.iterations):
        opt.zero_grad()
        _, g = _eq4_autograd((torch.from_numpy(P0) + delta).detach().numpy(), P0, prev, nxt, inter, zero,
                             np.zeros_like(P0), pairs, p)
        delta.grad = torch.from_numpy(g)
        opt.step()
    np.testing.assert_allclose(P1, P0 + delta.detach().numpy(), atol=1e-9)
    args = (P0, prev, nxt, inter, zero, np.zeros_like(P0), pairs, p)
    assert strand_energy(P1, *args) < 0.9 * strand_energy(P0, *args)


def test_strand_spacing_multiples():
    sp, k = strand_spacing(0.76, 0.5, 4.0)
    assert k == 3 and sp == pytest.approx(4.56)
    sp, k = strand_spacing(3.0, 0.5, 4.0)
    assert k == 1 and sp == pytest.approx(6.0)
    with pytest.raises(InputError):
        strand_spacing(0.0, 0.5)


def _rot_rect_mask(shape, centre, size, angle_deg):
    m = np.zeros(shape, np.uint8)
    box = cv2.boxPoints((centre, size, angle_deg)).astype(np.int32)
    cv2.fillPoly(m, [box], 1)
    return m.astype(bool)


def test_dense_straight_rows_even_spacing_full_coverage():
    H = W = 220
    th = math.radians(25)
    m = _rot_rect_mask((H, W), (110, 110), (170, 120), 25)
    t = np.array([math.cos(th), math.sin(th)])
    n = np.array([-t[1], t[0]])
    refs = [np.array([110, 110]) + o * n + np.linspace(-60, 60, 31)[:, None] * t for o in (-30, 0, 30)]
    sp = 6.0
    R = dense_strands(m, refs, sp)
    assert len(R.strands) >= 15
    e = np.degrees(np.concatenate([adiff(seg_angles(s), th) for s in R.strands]))
    assert np.median(e) < 1.0 and np.percentile(e, 90) < 4.0
    assert coverage(m, R.strands, sp) > 0.95
    assert no_crossings(R.strands)
    # spacing: offsets of strand midpoints along the normal are ~sp apart
    mids = np.array([s[len(s) // 2] for s in R.strands if len(s) > 20])
    off = np.sort((mids - 110) @ n)
    gaps = np.diff(off)
    assert np.median(gaps) == pytest.approx(sp, rel=0.15)


def test_dense_curved_rows_follow_reference_circles():
    H = W = 200
    yy, xx = np.mgrid[0:H, 0:W]
    m = np.zeros((H, W), bool)
    m[20:180, 20:180] = True
    cx, cy = 100.0, 330.0
    refs = []
    for R0 in (170.0, 210.0, 250.0, 290.0):
        a = np.linspace(-0.5, 0.5, 80) - math.pi / 2
        s = np.stack([cx + R0 * np.cos(a), cy + R0 * np.sin(a)], 1)
        s = s[(s[:, 0] > 22) & (s[:, 0] < 178) & (s[:, 1] > 22) & (s[:, 1] < 178)]
        if len(s) > 5:
            refs.append(s)
    R = dense_strands(m, refs, 6.0)
    truth = np.mod(np.arctan2(yy - cy, xx - cx) + np.pi / 2, np.pi)
    errs = []
    for s in R.strands:
        mid = np.round((s[1:] + s[:-1]) / 2).astype(int)
        errs.append(adiff(seg_angles(s), truth[mid[:, 1], mid[:, 0]]))
    e = np.degrees(np.concatenate(errs))
    assert np.median(e) < 3.0
    assert coverage(m, R.strands, 6.0) > 0.95
    assert no_crossings(R.strands)


def test_dense_without_references_uses_fallback_direction():
    m = np.zeros((120, 160), bool)
    m[10:110, 10:150] = True
    R = dense_strands(m, [], 5.0, fallback_angle=0.0)
    assert R.strands and any("fallback" in n for n in R.notes)
    e = np.degrees(np.concatenate([adiff(seg_angles(s), 0.0) for s in R.strands]))
    assert np.percentile(e, 95) < 1.0
    assert coverage(m, R.strands, 5.0) > 0.95


def test_dense_bad_inputs():
    with pytest.raises(InputError):
        dense_strands(np.ones((10, 10), bool), [], 0.0)
    with pytest.raises(InputError):
        dense_strands(np.ones((10, 10), bool), [], 4.0, fallback_angle=np.zeros((5, 5)))
    assert dense_strands(np.zeros((10, 10), bool), [], 4.0).strands == []
    assert DenseParams().deviation_stop == pytest.approx(math.pi / 4)


def test_dense_sampling_is_deterministic():
    m = _rot_rect_mask((160, 160), (80, 80), (120, 90), 10)
    refs = [np.array([[30.0, 70.0], [130.0, 88.0]]), np.array([[30.0, 90.0], [130.0, 108.0]])]
    a = dense_strands(m, refs, 5.0)
    b = dense_strands(m, refs, 5.0)
    assert len(a.strands) == len(b.strands) and all(np.array_equal(x, y) for x, y in zip(a.strands, b.strands))


def test_rows_met_head_on_are_joined():
    from farm_pipeline.fields.dense import _join_head_on

    # strand 0 runs x 0..10 (forward tip at x=10), strand 1 runs x 20..12 (forward tip at x=12)
    p0 = np.stack([np.arange(0, 11.0), np.zeros(11)], 1)
    p1 = np.stack([np.arange(20, 11.0, -1), np.zeros(9)], 1)
    p2 = np.stack([np.arange(0, 11.0), np.full(11, 5.0)], 1)
    out = list(_join_head_on([p0, p1, p2], [(0, 1)], 3))  # half-strands 0 and 1 (forward tips) met
    assert sorted(len(m) for m, _ in out) == [1, 2]
    joined = next(s for m, s in out if len(m) == 2)
    assert joined[0, 0] == 0 and joined[-1, 0] == 20 and np.all(np.diff(joined[:, 0]) > 0)
