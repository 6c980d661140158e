"""Arc-sampling strand tracer (paper sec. 5.2.1, eq. 3)."""

import math

import numpy as np
import pytest
from shapely import STRtree
from shapely.geometry import LineString

from farm_pipeline.core.errors import InputError
from farm_pipeline.fields.strands import StrandParams, _paths, arc_scores, bresenham, find_seeds, trace_strands


def test_paper_defaults():
    p = StrandParams()
    assert p.lam == pytest.approx(math.pi / 16)
    assert p.alpha == pytest.approx(math.pi / 4)
    assert p.epsilon == pytest.approx(0.4)


def test_bresenham_is_8_connected_and_vectorised_paths_agree():
    rs = np.random.default_rng(0)
    for _ in range(300):
        c0, r0 = (int(v) for v in rs.integers(-10, 10, 2))
        q = rs.uniform(-8, 8, (1, 2)) + [c0, r0]
        line = bresenham(c0, r0, int(round(q[0, 0])), int(round(q[0, 1])))
        steps = np.abs(np.diff(np.vstack([[c0, r0], line]), axis=0))
        assert steps.max() <= 1
        assert tuple(line[-1]) == (int(round(q[0, 0])), int(round(q[0, 1])))
        pc, pr, ok = _paths(c0, r0, q)
        assert np.array_equal(np.stack([pc[0][ok[0]], pr[0][ok[0]]], 1), line)


def test_eq3_score_prefers_the_path_along_the_field():
    angle = np.full((40, 40), 0.3, np.float32)
    mask = np.ones((40, 40), bool)
    p = np.array([20.0, 20.0])
    phis = 0.3 + np.linspace(-math.pi / 4, math.pi / 4, 9)
    cand = np.stack([p[0] + 6 * np.cos(phis), p[1] + 6 * np.sin(phis)], 1)
    s = arc_scores(angle, mask, p, 0.3, cand, math.pi / 16, math.pi / 4)
    assert int(np.argmax(s)) == 4
    assert s[0] == 0.0 and s[-1] == 0.0  # 45 deg off: beyond lambda
    assert s[4] > 0.9


def test_straight_field_strands():
    H = W = 160
    th = 0.35
    angle = np.full((H, W), th, np.float32)
    conf = np.random.default_rng(1).uniform(0.5, 1.0, (H, W)).astype(np.float32)
    mask = np.zeros((H, W), bool)
    mask[10:150, 10:150] = True
    S = trace_strands(angle, conf, mask, StrandParams(seed_spacing_px=12))
    assert len(S) >= 8
    for s in S:
        d = np.diff(s, axis=0)
        e = np.degrees(np.abs(np.mod(np.arctan2(d[:, 1], d[:, 0]) - th + np.pi / 2, np.pi) - np.pi / 2))
        assert e.max() < 8.0 and np.median(e) < 3.0
        c, r = np.round(s).astype(int).T
        assert mask[r, c].all()
    longest = max(np.hypot(*np.diff(s, axis=0).T).sum() for s in S)
    assert longest > 100  # crosses most of the field
    lines = [LineString(s) for s in S]
    a, b = STRtree(lines).query(lines, predicate="crosses")
    assert (a != b).sum() == 0


def test_curved_field_strands_follow_circles():
    H = W = 160
    yy, xx = np.mgrid[0:H, 0:W]
    angle = np.mod(np.arctan2(yy - 260.0, xx - 80.0) + np.pi / 2, np.pi).astype(np.float32)
    conf = np.ones((H, W), np.float32)
    mask = np.ones((H, W), bool)
    mask[:4], mask[-4:], mask[:, :4], mask[:, -4:] = False, False, False, False
    S = trace_strands(angle, conf, mask, StrandParams(seed_spacing_px=14))
    assert len(S) >= 5
    for s in S:
        inner = (s[:, 0] > 12) & (s[:, 0] < W - 12) & (s[:, 1] > 12) & (s[:, 1] < H - 12)
        if inner.sum() < 10:
            continue  # strands running along the mask edge bend with it
        rad = np.hypot(s[inner, 0] - 80, s[inner, 1] - 260)
        assert rad.std() < 1.0  # stays on its circle


def test_curvature_stop_at_a_kink():
    H, W = 120, 120
    angle = np.zeros((H, W), np.float32)
    angle[:, 60:] = np.pi / 2  # rows turn by 90 deg at col 60
    conf = np.zeros((H, W), np.float32)
    conf[60, 20] = 1.0  # a single seed in the left part
    mask = np.ones((H, W), bool)
    S = trace_strands(angle, conf, mask, StrandParams(min_seed_confidence=0.5))
    assert len(S) == 1
    assert S[0][:, 0].max() < 66  # does not turn the corner


def test_seeds_are_local_maxima_inside_mask():
    conf = np.zeros((50, 50), np.float32)
    conf[10, 10], conf[30, 40], conf[45, 5] = 0.9, 0.8, 0.95
    mask = np.ones((50, 50), bool)
    mask[40:] = False
    seeds = find_seeds(conf, mask, StrandParams(min_seed_confidence=0.5))
    assert seeds.tolist() == [[10, 10], [40, 30]]


def test_bad_shapes():
    with pytest.raises(InputError):
        trace_strands(np.zeros((10, 10)), np.zeros((10, 11)), np.ones((10, 10), bool))
