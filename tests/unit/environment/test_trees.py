"""Tree PLM (paper section 6.1): clustering, weights, eq. 5/6 sampling, box rejection, lines."""

from __future__ import annotations

import math

import numpy as np
import pytest
from affine import Affine

from farm_pipeline.core.context import TileContext
from farm_pipeline.environment import trees as T
from farm_pipeline.core.errors import ConfigError, InputError

PX = 0.5
TF = Affine(PX, 0, 500000.0, 0, -PX, 4600000.0)
GROUND = (150, 140, 100)
SHADOW = (40, 42, 32)
CANOPY_A = (40, 95, 35)
CANOPY_B = (70, 130, 55)


def forest_scene(n_trees=150, size=300, r_px=6, seed=1):
    """Disc crowns (two canopy tones) with offset shadows on bare ground, non-overlapping."""
    rs = np.random.default_rng(seed)
    rgb = np.zeros((size, size, 3), np.uint8)
    rgb[:] = GROUND
    yy, xx = np.mgrid[:size, :size]
    ids = np.zeros((size, size), np.int32)
    ids[20:size - 20, 20:size - 20] = 1
    idx = T.BoxIndex(2 * r_px)
    truth = []
    tries = 0
    while len(truth) < n_trees and tries < 100000:
        tries += 1
        c, r = rs.uniform(20 + r_px, size - 20 - r_px, 2)
        if idx.overlaps(c, r, r_px + 0.5):
            continue
        idx.add(c, r, r_px + 0.5)
        truth.append((c, r))
    canopy = np.zeros((size, size), bool)
    for c, r in truth:
        sh = np.hypot(xx - c - 4, yy - r - 4) < r_px
        rgb[sh & (rgb[..., 0] == GROUND[0])] = SHADOW
    for c, r in truth:
        d = np.hypot(xx - c, yy - r)
        rgb[d < r_px] = CANOPY_A
        rgb[d < r_px / 2] = CANOPY_B
        canopy |= d < r_px
    return rgb, ids, np.asarray(truth), canopy


def test_box_index_and_overlap_count():
    idx = T.BoxIndex(2.0)
    idx.add(10.0, 10.0, 2.0)
    assert idx.overlaps(13.9, 10.0, 2.0)  # |dx| = 3.9 < 4
    assert not idx.overlaps(14.1, 10.0, 2.0)
    assert idx.overlaps(13.0, 13.0, 2.0)  # boxes overlap diagonally where discs would not
    assert not idx.overlaps(10.0, 14.5, 2.0)
    x = np.array([0.0, 3.0, 10.0])
    assert T.count_box_overlaps(x, np.zeros(3), np.full(3, 2.0)) == 1
    assert T.count_box_overlaps(x, np.zeros(3), np.full(3, 1.0)) == 0
    with pytest.raises(ValueError):
        idx.overlaps(0, 0, 5.0)


def test_cluster_colours_shares_sorted_by_luminance():
    rgb = np.zeros((100, 100, 3), np.uint8)
    rgb[:, :50] = CANOPY_A  # 50 %
    rgb[:, 50:80] = GROUND  # 30 %
    rgb[:, 80:] = SHADOW  # 20 %
    mask = np.ones((100, 100), bool)
    mask[:5] = False  # shares are over the mask only
    labels, centres, shares = T.cluster_colours(rgb, mask, 3, np.random.default_rng(0))
    assert (labels[:5] == -1).all() and (labels[5:] >= 0).all()
    lum = T._luminance(centres)
    assert np.all(np.diff(lum) > 0)  # darkest first
    np.testing.assert_allclose(centres[0], SHADOW, atol=1)
    np.testing.assert_allclose(sorted(shares), [0.2, 0.3, 0.5], atol=1e-6)
    # asking for more clusters than distinct colours gives as many as there are
    _, c2, s2 = T.cluster_colours(rgb, mask, 6, np.random.default_rng(0))
    assert len(c2) == 3 and abs(s2.sum() - 1) < 1e-9


def test_auto_weights_reproduce_paper_fig9():
    centres = np.array([SHADOW, CANOPY_A, CANOPY_B, GROUND], float)
    w, roles = T.auto_cluster_weights(centres, shadow_weight=0.1)
    assert roles == ["shadow", "canopy", "canopy", "ground"]
    np.testing.assert_allclose(w, [0.1, 0.45, 0.45, 0.0])
    # an all-green forest: nothing is ground
    w2, roles2 = T.auto_cluster_weights(np.array([CANOPY_A, CANOPY_B], float))
    assert roles2 == ["canopy", "canopy"] and np.allclose(w2, 0.5)


def test_cluster_probabilities_and_zero_weights():
    s = T.cluster_probabilities([0.2, 0.3, 0.5], [0.0, 1.0, 1.0])
    np.testing.assert_allclose(s, [0, 0.375, 0.625])
    with pytest.raises(ConfigError):
        T.cluster_probabilities([0.5, 0.5], [0.0, 0.0])


def test_multinomial_cluster_draw_follows_s():
    """Eq. 5: with no rejection the share of trees per cluster is s_i."""
    H = W = 200
    labels = np.zeros((H, W), np.int16)
    labels[:, 100:] = 1
    labels[150:, :] = 2
    probs = np.array([0.2, 0.5, 0.3])
    params = T.TreeParams(box_scale=0.1)
    idx = T.BoxIndex(0.01)
    gen = np.random.default_rng(3)
    c, r, rad, att, rej = T.place_cluster_trees(labels, probs, 3000, 0.005, gen, idx, params)
    assert len(c) == 3000 and rej < 30
    got = np.bincount(labels[r.astype(int), c.astype(int)], minlength=3) / 3000
    np.testing.assert_allclose(got, probs, atol=0.03)


def test_place_trees_on_canopy_without_overlap():
    rgb, ids, truth, canopy = forest_scene()
    res = T.place_trees(TileContext(key="t", transform=TF, pixel_size=PX, crs="EPSG:32615", seed=0, rgb=rgb),
                        ids, {1: "clustered"}, params=T.TreeParams(crown_radius_m=3.0, box_scale=1.0))
    pts = res.points
    assert list(pts.columns[:9]) == T.TREE_COLUMNS
    assert res.clusters.roles.count("ground") == 1
    # default t from canopy area / crown area: the crowns here do not overlap
    assert abs(res.info["trees_requested"] - len(truth)) <= 0.15 * len(truth)
    assert len(pts) >= 0.7 * len(truth)
    assert T.count_box_overlaps(pts.x, pts.y, pts.crown_radius) == 0
    inv = ~TF
    cols, rows = inv * (pts.x.to_numpy(), pts.y.to_numpy())
    on_canopy = canopy[rows.astype(int), cols.astype(int)].mean()
    assert on_canopy >= 0.85  # ground weight 0, shadow 0.1
    assert set(pts.source) == {"cluster"} and (pts.region_id == 1).all()
    assert (pts.height > pts.crown_radius).all()


def test_explicit_tree_count_and_weights():
    rgb, ids, truth, canopy = forest_scene(n_trees=60)
    p = T.TreeParams(k=4, weights=(0.0, 0.5, 0.5, 0.0), n_trees=40, crown_radius_m=2.0)
    res = T.place_trees(TileContext(key="a", transform=TF, pixel_size=PX, seed=1, rgb=rgb),
                        ids, {1: "clustered"}, params=p)
    assert len(res.points) == 40
    np.testing.assert_allclose(res.clusters.weights, [0, 0.5, 0.5, 0])
    with pytest.raises(ConfigError):
        T.place_trees(TileContext(key="", transform=TF, pixel_size=PX, seed=1, rgb=rgb),
                      ids, {1: "clustered"}, params=T.TreeParams(k=3, weights=(1, 1)))


def test_line_trees_follow_centre_line_at_spacing():
    H, W = 60, 500  # 250 m x 30 m at 0.5 m
    ids = np.zeros((H, W), np.int32)
    ids[26:34, 20:480] = 7  # a 4 m wide, 230 m long tree line
    rgb = np.full((H, W, 3), 110, np.uint8)
    p = T.TreeParams(line_spacing_m=8.0, crown_radius_m=2.5, line_jitter=0.2)
    res = T.place_trees(TileContext(key="l", transform=TF, pixel_size=PX, seed=0, rgb=rgb),
                        ids, {7: "linear"}, params=p)
    pts = res.points
    assert (pts.source == "line").all()
    n_expected = 230 / 8.0
    assert abs(len(pts) - n_expected) <= 0.15 * n_expected
    rows = (TF.f - pts.y.to_numpy()) / PX
    assert np.abs(rows - 30).max() <= 0.2 * 2.5 / PX + 1.5  # lateral jitter <= j * r
    xs = np.sort(pts.x.to_numpy())
    gaps = np.diff(xs)
    assert gaps.min() >= 8.0 * 0.6 - 1e-6 and np.median(gaps) == pytest.approx(8.0, rel=0.2)


def test_line_spacing_estimated_from_crowns():
    H, W = 60, 600
    rgb = np.full((H, W, 3), 90, np.uint8)
    yy, xx = np.mgrid[:H, :W]
    for c in np.arange(30, 580, 20):  # crowns every 10 m
        rgb[np.hypot(xx - c, yy - 30) < 6] = (90, 160, 80)
    ids = np.zeros((H, W), np.int32)
    ids[22:38, 20:585] = 3
    res = T.place_trees(TileContext(key="e", transform=TF, pixel_size=PX, seed=0, rgb=rgb),
                        ids, {3: "linear"}, params=T.TreeParams(crown_radius_m=3.0))
    assert res.info["line_spacing_m"] == pytest.approx(10.0, rel=0.15)


def test_deterministic_and_seed_dependent():
    rgb, ids, _, _ = forest_scene(n_trees=50)
    p = T.TreeParams(crown_radius_m=2.5)
    ctx = TileContext(key="k", transform=TF, pixel_size=PX, seed=5, rgb=rgb)
    a = T.place_trees(ctx, ids, {1: "clustered"}, p).points
    b = T.place_trees(ctx, ids, {1: "clustered"}, p).points
    c = T.place_trees(ctx.replace(seed=6), ids, {1: "clustered"}, p).points
    assert a.drop(columns="geometry").equals(b.drop(columns="geometry"))
    assert not np.array_equal(a.x.to_numpy()[:10], c.x.to_numpy()[:10])


def test_keep_bounds_and_dem():
    rgb, ids, _, _ = forest_scene(n_trees=80)
    dem = np.full(ids.shape, 42.0, np.float32)
    x0, y1 = TF.c, TF.f
    bounds = (x0, y1 - 75.0, x0 + 75.0, y1)  # the top-left quarter
    res = T.place_trees(TileContext(key="q", transform=TF, pixel_size=PX, rgb=rgb, dem=dem, core_bounds=bounds),
                        ids, {1: "clustered"}, params=T.TreeParams(crown_radius_m=3.0))
    pts = res.points
    assert len(pts) > 0 and (pts.z == 42.0).all()
    assert (pts.x < x0 + 75.0).all() and (pts.y >= y1 - 75.0).all()


def test_no_forest_gives_empty_table():
    rgb = np.full((50, 50, 3), 100, np.uint8)
    res = T.place_trees(TileContext(key="", transform=Affine.identity(), pixel_size=1.0, rgb=rgb),
                        np.zeros((50, 50), np.int32), {})
    assert len(res.points) == 0 and res.info["trees"] == 0
    assert list(res.points.columns[:9]) == T.TREE_COLUMNS
    with pytest.raises(InputError):
        T.cluster_colours(rgb, np.zeros((50, 50), bool), 3, np.random.default_rng(0))


def test_bad_inputs_raise_clear_errors():
    rgb = np.full((20, 20, 3), 100, np.uint8)
    ids = np.zeros((20, 20), np.int32)
    with pytest.raises(InputError, match="tree_region_ids"):
        T.place_trees(TileContext(key="", transform=Affine.identity(), pixel_size=1.0, rgb=rgb),
                      np.zeros((10, 10), np.int32), {})
    with pytest.raises(InputError, match="uint8"):
        T.place_trees(TileContext(key="", transform=Affine.identity(), pixel_size=1.0, rgb=rgb.astype(float)),
                      ids, {})
    with pytest.raises(InputError, match="kind"):
        T.place_trees(TileContext(key="", transform=Affine.identity(), pixel_size=1.0, rgb=rgb), ids, {1: "forest"})
    with pytest.raises(InputError, match="pixel_size"):
        T.place_trees(TileContext(key="", transform=Affine.identity(), pixel_size=0.0, rgb=rgb), ids, {})
    with pytest.raises(ConfigError):
        T.TreeParams(k=0).validate()
    with pytest.raises(ConfigError):
        T.TreeParams(box_scale=3.0).validate()


@pytest.mark.slow
def test_synthetic_farm_counts_within_15_percent():
    import rasterio.features

    from farm_pipeline.synth.farm import generate_farm

    s = generate_farm(seed=3, size_m=256.0, pixel_size=0.5)
    ids = rasterio.features.rasterize([(g, int(r)) for g, r in zip(s.tree_regions.geometry, s.tree_regions.region_id)],
                                      out_shape=s.shape, transform=s.transform, fill=0).astype(np.int32)
    kinds = {int(r): k for r, k in zip(s.tree_regions.region_id, s.tree_regions.kind)}
    res = T.place_trees(TileContext(key="s", transform=s.transform, pixel_size=s.pixel_size, crs=s.crs, seed=0,
                                    rgb=s.rgb),
                        ids, kinds)
    assert abs(len(res.points) - len(s.trees)) <= 0.15 * max(len(s.trees), 1) + 3
    assert math.isfinite(res.info["crown_radius_m"])


def test_crown_colour_and_leaf_state_from_the_image():
    """Issue 21: each tree carries its crown's image colour and a foliage state from it."""
    tones = {"leaf_on": (45, 110, 40), "dry": (150, 110, 50), "leaf_off": (105, 98, 92)}
    for state, col in tones.items():
        rgb, ids, truth, canopy = forest_scene(n_trees=80)
        rgb[canopy] = col  # every crown in this tone (shadows and ground as before)
        res = T.place_trees(TileContext(key="c", transform=TF, pixel_size=PX, seed=0, rgb=rgb),
                            ids, {1: "clustered"}, T.TreeParams(crown_radius_m=3.0))
        pts = res.points
        assert set(T.TREE_APPEARANCE_COLUMNS) <= set(pts.columns) and len(pts) > 30
        got = pts[["crown_r", "crown_g", "crown_b"]].to_numpy()
        assert np.abs(np.median(got, axis=0) - col).max() <= 6  # the crown's colour, not the ground's
        assert (pts.leaf == state).mean() >= 0.8, (state, pts.leaf.value_counts().to_dict())
        assert (pts.cluster >= 0).all() and (pts.cluster < len(res.clusters.shares)).all()
    np.testing.assert_array_equal(T.leaf_state(np.array([[40, 120, 40], [160, 120, 40], [110, 105, 100]])),
                                  ["leaf_on", "dry", "leaf_off"])
