"""Road PLM (paper section 6.2, Algorithm 1): clustering, splines, merging, hints, graph."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest
from affine import Affine
from scipy.spatial import cKDTree
from shapely.geometry import LineString

from farm_pipeline.core.context import TileContext
from farm_pipeline.environment import roads as R
from farm_pipeline.core.errors import ConfigError, InputError

TF1 = Affine(1.0, 0, 500000.0, 0, -1.0, 4600000.0)


def _samples(geoms, step=1.0):
    pts = []
    for g in geoms:
        n = max(2, int(g.length / step) + 1)
        pts.append(np.array([g.interpolate(t).coords[0] for t in np.linspace(0, g.length, n)]))
    return np.concatenate(pts) if pts else np.zeros((0, 2))


def _prf(pred, truth, tol=3.0):
    if len(pred) == 0:
        return 0.0, 0.0, 0.0
    p = (cKDTree(truth).query(pred)[0] <= tol).mean()
    r = (cKDTree(pred).query(truth)[0] <= tol).mean()
    return p, r, 2 * p * r / max(p + r, 1e-9)


def road_scene(size=320, seed=0):
    """Grass texture with a straight W-E gravel road, a N-S road crossing it (X junction) and
    a curved road ending on the W-E road (T junction); 1 m pixels.  Returns rgb, truth lines
    (pixel coords) and junction pixel positions."""
    rs = np.random.default_rng(seed)
    base = np.array([98, 118, 70], np.float32)
    noise = cv2.GaussianBlur(rs.normal(0, 1, (size, size)).astype(np.float32), (0, 0), 3) * 40
    img = base + noise[..., None] * np.array([0.6, 0.8, 0.4], np.float32)
    img += rs.normal(0, 4, (size, size, 3)).astype(np.float32)
    road = np.zeros((size, size), np.uint8)
    ew = np.array([[0, 120], [size - 1, 132]], float)
    ns = np.array([[200, 0], [206, size - 1]], float)
    t = np.linspace(0, 1, 60)
    curve = np.c_[40 + 60 * t + 30 * np.sin(t * math.pi), size - 1 - (size - 1 - 126) * t ** 0.8]
    for line, w in ((ew, 6), (ns, 5), (curve, 5)):
        cv2.polylines(road, [np.round(line * 16).astype(np.int32).reshape(-1, 1, 2)], False, 1, thickness=w,
                      shift=4)
    img[road > 0] = np.array([172, 164, 150], np.float32) + rs.normal(0, 4, (int(road.sum()), 3))
    rgb = np.clip(img, 0, 255).astype(np.uint8)
    # X junction of ew and ns, T junction where the curve meets ew
    return rgb, [ew, ns, curve], np.array([[202.5, 126.6], curve[-1]])


def test_cluster_segments_angle_and_distance():
    segs = np.array([
        [0, 0, 100, 0],  # longest: the seed
        [110, 1, 150, 2.5],  # ~2 deg, 1-2.5 px off, small gap -> joins
        [20, 2, 60, 6],  # ~5.7 deg -> does not join
        [30, 20, 80, 20],  # parallel but 20 px away -> does not join
        [5, 5, 5, 5],  # zero length: ignored
    ], float)
    cl, mem = R.cluster_segments(segs, 5.0, 3.0, 20.0)
    assert len(cl) == 3
    assert sorted(mem[0].tolist()) == [0, 1]
    # PCA principal axis of the first cluster spans both segments
    a, b = cl[0, :2], cl[0, 2:]
    assert min(a[0], b[0]) == pytest.approx(0, abs=1.0) and max(a[0], b[0]) == pytest.approx(150, abs=1.0)
    assert all(4 not in m for m in mem)
    with pytest.raises(InputError):
        R.cluster_segments(np.zeros((3, 3)), 5, 3, 10)
    with pytest.raises(InputError):
        R.cluster_segments(np.array([[0, 0, np.nan, 1.0]]), 5, 3, 10)
    assert R.cluster_segments(np.zeros((0, 4)), 5, 3, 10)[0].shape == (0, 4)


def test_cluster_collinear_segments_give_one_axis():
    # all collinear: one cluster, axis along the common line
    segs = np.array([[0, 0, 10, 10], [12, 12, 30, 30], [31, 31, 50, 50]], float)
    cl, mem = R.cluster_segments(segs, 5, 2, 5)
    assert len(cl) == 1
    d = cl[0, 2:] - cl[0, :2]
    assert abs(abs(d[0]) - abs(d[1])) < 1e-6 and np.hypot(*d) == pytest.approx(50 * math.sqrt(2), rel=1e-6)


def test_catmull_rom_centripetal_ends_and_derivative():
    p0, p1, p2, p3 = (0, 0), (10, 0), (20, 10), (20, 20)
    pts, tan = R.catmull_rom_centripetal(p0, p1, p2, p3, 21)
    np.testing.assert_allclose(pts[0], p1, atol=1e-9)
    np.testing.assert_allclose(pts[-1], p2, atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(tan, axis=1), 1.0, atol=1e-9)
    # tangents agree with the direction of the sampled curve
    chord = np.diff(pts, axis=0)
    chord /= np.linalg.norm(chord, axis=1, keepdims=True)
    mid = 0.5 * (tan[:-1] + tan[1:])
    mid /= np.linalg.norm(mid, axis=1, keepdims=True)
    assert (np.sum(chord * mid, axis=1) > 0.995).all()
    # collinear control points give a straight segment
    pts2, tan2 = R.catmull_rom_centripetal((0, 0), (1, 0), (2, 0), (3, 0), 5)
    np.testing.assert_allclose(pts2[:, 1], 0, atol=1e-12)
    np.testing.assert_allclose(tan2, [[1, 0]] * 5, atol=1e-9)


def _roads_of(net):
    return {rid: [net.kind[i] for i in ids] for rid, ids in net.roads.items()}


def test_merge_t_junction():
    segs = np.array([[0, 50, 200, 50], [100, 60, 100, 150]], float)  # vertical ends 10 px below
    net, stats = R.merge_network(segs, R.RoadParams(), 1.0)
    assert stats["junctions"] == 1
    j = [i for i, k in enumerate(net.kind) if k == "Junction"]
    assert len(j) == 1
    np.testing.assert_allclose(net.xy[j[0]], [100, 50], atol=1e-6)
    assert sum(j[0] in ids for ids in net.roads.values()) == 2  # shared by both roads


def test_merge_collinear_gap_is_linear_pca():
    segs = np.array([[0, 0, 50, 0.5], [70, 0.8, 120, 1.0]], float)
    net, stats = R.merge_network(segs, R.RoadParams(), 1.0)
    assert stats["linear_merges"] == 1 and len(net.roads) == 1
    ids = next(iter(net.roads.values()))
    P = np.asarray([net.xy[i] for i in ids])
    assert all(net.kind[i] == "Linear" for i in ids)
    # all nodes on one straight line (PCA)
    d = (P[-1] - P[0]) / np.linalg.norm(P[-1] - P[0])
    off = np.abs((P - P[0]) @ np.array([-d[1], d[0]]))
    assert off.max() < 1e-6


def test_merge_corner_is_curvy_catmull_rom():
    segs = np.array([[0, 0, 60, 0], [75, 15, 75, 80]], float)  # L-corner, rays cross at (75, 0)
    net, stats = R.merge_network(segs, R.RoadParams(), 1.0)
    assert stats["curvy_merges"] == 1 and len(net.roads) == 1
    ids = next(iter(net.roads.values()))
    kinds = [net.kind[i] for i in ids]
    assert kinds.count("Curvy") >= 3
    tans = [net.tan[i] for i in ids if net.kind[i] == "Curvy"]
    ang = [math.degrees(math.atan2(t[1], t[0])) for t in tans]
    # centripetal Catmull-Rom: the end tangents lean towards the chord P2 - P0 / P3 - P1
    assert ang[0] == pytest.approx(0, abs=30) and ang[-1] == pytest.approx(90, abs=30)
    assert np.all(np.diff(ang) >= -1e-6)  # turning monotonically


def test_merge_nothing_to_merge_and_degenerate():
    segs = np.array([[0, 0, 30, 0], [0, 200, 30, 200], [5, 5, 5, 5]], float)
    net, stats = R.merge_network(segs, R.RoadParams(), 1.0)
    assert len(net.roads) == 2 and stats["junctions"] == stats["linear_merges"] == stats["curvy_merges"] == 0


def test_extract_network_on_drawn_scene():
    rgb, lines, junctions = road_scene()
    H, W = rgb.shape[:2]
    net = R.extract_road_network(TileContext(key="", transform=TF1, pixel_size=1.0, crs="EPSG:32615", rgb=rgb),
                                 np.ones((H, W), bool))
    assert net.info["hint_source"] == "classical"
    truth = np.concatenate([_samples([LineString(list(zip(*(TF1 * (ln[:, 0] + 0.5, ln[:, 1] + 0.5)))))])
                            for ln in lines])
    p, r, f = _prf(_samples(net.edges.geometry), truth)
    assert f >= 0.8, (p, r, f)
    types = set(net.nodes["type"])
    assert types <= set(R.NODE_TYPES) and "Junction" in types
    jn = np.array([(g.x, g.y) for g, t in zip(net.nodes.geometry, net.nodes["type"]) if t == "Junction"])
    jx, jy = TF1 * (junctions[:, 0], junctions[:, 1])
    d = cKDTree(jn).query(np.c_[jx, jy])[0]
    assert (d <= 10).mean() >= 0.5
    # tangents are unit vectors, edges refer to existing nodes, widths measured
    np.testing.assert_allclose(np.hypot(net.nodes.tangent_x, net.nodes.tangent_y), 1.0, atol=1e-6)
    assert set(net.edges.u) | set(net.edges.v) <= set(net.nodes.node_id)
    assert net.edges.width_m.between(2.5, 15).all()
    G = R.to_networkx(net.nodes, net.edges)
    assert G.number_of_nodes() == len(net.nodes) and G.number_of_edges() <= len(net.edges)
    assert max(dict(G.degree).values()) >= 3


def test_extract_is_deterministic():
    rgb, _, _ = road_scene(size=200, seed=4)
    a = R.extract_road_network(TileContext(key="", transform=TF1, pixel_size=1.0, rgb=rgb), np.ones((200, 200), bool))
    b = R.extract_road_network(TileContext(key="", transform=TF1, pixel_size=1.0, rgb=rgb), np.ones((200, 200), bool))
    assert a.nodes.equals(b.nodes) and a.edges.equals(b.edges)


def test_no_background_and_hint_outside_tile():
    rgb = np.full((100, 100, 3), 120, np.uint8)
    net = R.extract_road_network(TileContext(key="", transform=TF1, pixel_size=1.0, rgb=rgb),
                                 np.zeros((100, 100), bool))
    assert len(net.nodes) == 0 and len(net.edges) == 0
    assert any("no background" in w for w in net.info["warnings"])
    far = LineString([(600000, 4700000), (600100, 4700000)])
    net2 = R.extract_road_network(TileContext(key="", transform=TF1, pixel_size=1.0, rgb=rgb),
                                  np.ones((100, 100), bool), hint_polylines=[far])
    assert any("outside the tile" in w for w in net2.info["warnings"])
    assert len(net2.edges) == 0  # a flat image has no roads


def test_user_hint_polyline_becomes_road():
    rgb = np.full((120, 120, 3), 120, np.uint8)
    hint = LineString([(500010.0, 4599940.0), (500110.0, 4599940.0)])  # row 60, cols 10..110
    net = R.extract_road_network(TileContext(key="", transform=TF1, pixel_size=1.0, rgb=rgb),
                                 np.ones((120, 120), bool), hint_polylines=[hint], hint_widths=[9.0])
    assert net.info["user_hints"] == 1
    assert net.edges.width_m.between(7.5, 10.5).all()  # the hint's width, measured back from the hint mask
    pts = _samples(net.edges.geometry)
    assert len(pts) > 0 and np.abs(pts[:, 1] - 4599940.0).max() <= 1.0
    assert pts[:, 0].max() - pts[:, 0].min() >= 95


def test_bad_hints_and_inputs():
    rgb = np.full((50, 50, 3), 120, np.uint8)
    bg = np.ones((50, 50), bool)
    with pytest.raises(InputError, match="zero-length"):
        R.extract_road_network(TileContext(key="", transform=TF1, pixel_size=1.0, rgb=rgb),
                               bg, hint_polylines=[np.array([[500010.0, 4599990.0]] * 2)])
    with pytest.raises(InputError, match="widths"):
        R.extract_road_network(TileContext(key="", transform=TF1, pixel_size=1.0, rgb=rgb),
                               bg, hint_polylines=[LineString([(0, 0), (1, 1)])], hint_widths=[1.0, 2.0])
    with pytest.raises(InputError, match="at least 2"):
        R.extract_road_network(TileContext(key="", transform=TF1, pixel_size=1.0, rgb=rgb),
                               bg, hint_polylines=[np.array([[1.0, 2.0]])])
    with pytest.raises(InputError, match="background"):
        R.extract_road_network(TileContext(key="", transform=TF1, pixel_size=1.0, rgb=rgb), np.ones((10, 10), bool))
    with pytest.raises(InputError, match="uint8"):
        R.extract_road_network(TileContext(key="", transform=TF1, pixel_size=1.0, rgb=rgb.astype(np.float32)), bg)
    with pytest.raises(ConfigError):
        R.RoadParams(cluster_angle_deg=0).validate()
    with pytest.raises(ConfigError):
        R.RoadParams(hint_polarity="dark").validate()


def test_to_networkx_checks_ids():
    import geopandas as gpd
    from shapely.geometry import Point

    nodes = gpd.GeoDataFrame({"node_id": [0, 1], "type": ["Linear", "Junction"], "tangent_x": [1.0, 1.0],
                              "tangent_y": [0.0, 0.0]}, geometry=[Point(0, 0), Point(10, 0)])
    edges = gpd.GeoDataFrame({"edge_id": [0], "u": [0], "v": [1], "road_id": [0], "width_m": [5.0]},
                             geometry=[LineString([(0, 0), (10, 0)])])
    G = R.to_networkx(nodes, edges)
    assert G.nodes[1]["type"] == "Junction" and G.edges[0, 1]["length"] == pytest.approx(10.0)
    bad = edges.assign(v=[7])
    with pytest.raises(InputError, match="missing node"):
        R.to_networkx(nodes, bad)


@pytest.mark.slow  # dominated by importing torch/torchvision (~5-10 s on the shared CI cores)
def test_deeplabv3plus_weights_roundtrip(tmp_path):
    torch = pytest.importorskip("torch")
    torch.manual_seed(0)
    model = R.DeepLabV3Plus("resnet18", num_classes=1).eval()
    path = tmp_path / "road.pt"
    torch.save(model.state_dict(), path)
    loaded = R.load_road_model(str(path), "resnet18")
    sd0, sd1 = model.state_dict(), loaded.state_dict()
    assert sd0.keys() == sd1.keys() and all(torch.equal(sd0[k], sd1[k]) for k in sd0)
    rgb = np.random.default_rng(0).integers(0, 255, (40, 56, 3), dtype=np.uint8)
    net = R.extract_road_network(TileContext(key="", transform=TF1, pixel_size=1.0, rgb=rgb),
                                 np.ones((40, 56), bool), hint_model=loaded)
    assert net.info["hint_source"] == "deeplabv3plus"
    prob = R.predict_road_probability(loaded, rgb)
    assert prob.shape == (40, 56) and (prob >= 0).all() and (prob <= 1).all()
    with pytest.raises(InputError, match="not found"):
        R.load_road_model(str(tmp_path / "missing.pt"))
    torch.save({"foo": torch.zeros(1)}, tmp_path / "bad.pt")
    with pytest.raises(InputError, match="state dict"):
        R.load_road_model(str(tmp_path / "bad.pt"))


@pytest.mark.slow
def test_deepglobe_113_main_road_found():
    from skimage.morphology import skeletonize

    from tests.conftest import shared_data

    img = shared_data("deepglobe_road", "113_sat.jpg")
    mask = shared_data("deepglobe_road", "113_mask.png")
    rgb = cv2.cvtColor(cv2.imread(str(img)), cv2.COLOR_BGR2RGB)
    m = cv2.imread(str(mask), cv2.IMREAD_GRAYSCALE) >= 128
    tf = Affine(0.5, 0, 0, 0, -0.5, 512.0)
    net = R.extract_road_network(TileContext(key="", transform=tf, pixel_size=0.5, rgb=rgb), np.ones(m.shape, bool))
    rr, cc = np.nonzero(skeletonize(m))
    xs, ys = tf * (cc + 0.5, rr + 0.5)
    p, r, f = _prf(_samples(net.edges.geometry), np.c_[xs, ys])
    # honest floor of the classical detector on this real scene (see benchmarks/environment.py)
    # (measured with the minimal-path hint completion: P 0.51, R 0.44, F1 0.47 -- the main road
    # is found end to end; the faint village lane south of it is missed)
    assert p >= 0.45 and r >= 0.38 and f >= 0.4, (p, r, f)


def test_profile_road_width_matches_drawn_road():
    rs = np.random.default_rng(2)
    img = np.full((120, 200), 90.0, np.float32) + rs.normal(0, 3, (120, 200)).astype(np.float32)
    img[56:64] = 150.0  # an 8 px wide bright road along row 60 (rows 56..63)
    line = np.array([[10.0, 59.5], [190.0, 59.5]])
    w = R.profile_road_width([img], line, 2.0, 20.0, 3.0)
    assert w == pytest.approx(8.0, abs=1.0)
    assert R.profile_road_width([np.full((50, 50), 9.0, np.float32)], np.array([[5.0, 25.0], [45.0, 25.0]]),
                                2.0, 10.0, 3.0) is None  # flat: no contrast


def _arc_road_under_trees(seed=1, size=320):
    """Grass texture with a curved gravel road (an arc of radius 300 m, 1 m pixels) whose middle
    80 m run under tree crowns (the road shows only faintly between them)."""
    rs = np.random.default_rng(seed)
    noise = cv2.GaussianBlur(rs.normal(0, 1, (size, size)).astype(np.float32), (0, 0), 3) * 40
    img = np.array([98, 118, 70], np.float32) + noise[..., None] * np.array([0.6, 0.8, 0.4], np.float32)
    img += rs.normal(0, 4, (size, size, 3)).astype(np.float32)
    t = np.linspace(-0.62, 0.62, 400)
    curve = np.c_[160 + 300 * np.sin(t), 400 - 300 * np.cos(t)]
    road = np.zeros((size, size), np.uint8)
    cv2.polylines(road, [np.round(curve * 16).astype(np.int32).reshape(-1, 1, 2)], False, 1, thickness=6, shift=4)
    yy, xx = np.nonzero(road)
    w = np.where((xx >= 120) & (xx < 200), 0.35, 1.0)[:, None]
    img[yy, xx] = w * (np.array([172, 164, 150], np.float32) + rs.normal(0, 4, (len(yy), 3))) + (1 - w) * img[yy, xx]
    for _ in range(25):
        cx = rs.uniform(120, 200)
        cy = np.interp(rs.uniform(120, 200), curve[:, 0], curve[:, 1]) + rs.normal(0, 6)
        cv2.circle(img, (int(cx), int(cy)), int(rs.uniform(3, 6)), (40, 60, 30), -1)
    return np.clip(img, 0, 255).astype(np.uint8), curve


def test_hint_completion_bridges_a_curved_road_under_trees():
    rgb, curve = _arc_road_under_trees()
    H, W = rgb.shape[:2]
    truth = _samples([LineString(list(zip(*(TF1 * (curve[:, 0] + 0.5, curve[:, 1] + 0.5)))))])
    ctx = TileContext(key="", transform=TF1, pixel_size=1.0, rgb=rgb)
    on = R.extract_road_network(ctx, np.ones((H, W), bool))
    off = R.extract_road_network(ctx, np.ones((H, W), bool), params=R.RoadParams(trace_length_m=None))
    p_on, r_on, _ = _prf(_samples(on.edges.geometry), truth)
    p_off, r_off, _ = _prf(_samples(off.edges.geometry), truth)
    # measured: on P 0.97 R 0.90; off P 1.00 R 0.74 (the stretch under the crowns is lost)
    assert on.info["trace_paths"] >= 1
    assert p_on >= 0.9 and r_on >= 0.85 and r_on >= r_off + 0.1, (p_on, r_on, p_off, r_off)


def test_hint_completion_needs_road_likeness():
    """An open hint end facing plain texture (no road ridge) is not extended, and the paths
    that are kept follow a ridge to the next hint."""
    rs = np.random.default_rng(0)
    strength = (rs.random((200, 200)) * 0.15).astype(np.float32)  # r < 0.25 everywhere
    hint = np.zeros((200, 200), bool)
    hint[98:103, 10:90] = True  # a hint strip ending at col 89 in the middle of nothing
    out, paths = R.complete_hints(hint, strength, np.ones_like(hint), 1.0)
    assert paths == [] and (out == hint).all()
    # a ridge continuing the strip to a second hint 60 px further: bridged along the ridge
    strength[99:102, 90:150] = 0.8
    hint2 = hint.copy()
    hint2[98:103, 150:190] = True
    out, paths = R.complete_hints(hint2, strength, np.ones_like(hint), 1.0)
    assert len(paths) >= 1
    pts = np.concatenate(paths)
    assert np.abs(pts[:, 1] - 100).max() <= 2.0  # on the ridge row
    assert out[100, 95:145].all()  # the gap is in the completed hint
    off, none = R.complete_hints(hint2, strength, np.ones_like(hint), 1.0, R.RoadParams(trace_length_m=None))
    assert none == [] and (off == hint2).all()
