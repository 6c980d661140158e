"""Trees across tile seams (issue 16 item 5): each tree is decided once, by the tile whose core
holds it; a neighbour's halo copy is context only. Checked on a synthetic farm split into two
tiles against the same farm placed as one tile and against the synthetic truth."""

from __future__ import annotations

import numpy as np
import pytest
import rasterio.features
from scipy.spatial import cKDTree

from farm_pipeline.core.context import TileContext
from farm_pipeline.environment import trees as T


@pytest.fixture(scope="module")
def farm():
    from farm_pipeline.synth.farm import generate_farm

    s = generate_farm(seed=4, size_m=256.0, pixel_size=1.0)
    ids = rasterio.features.rasterize([(g, int(r)) for g, r in zip(s.tree_regions.geometry, s.tree_regions.region_id)],
                                      out_shape=s.shape, transform=s.transform, fill=0).astype(np.int32)
    kinds = {int(r): k for r, k in zip(s.tree_regions.region_id, s.tree_regions.kind)}
    return s, ids, kinds


def _tile(s, ids, kinds, c0, c1, r0, r1, core, key):
    """Place the trees of the window [r0:r1, c0:c1] (tile + halo) keeping those in ``core``."""
    tf = s.transform * s.transform.translation(c0, r0)
    ctx = TileContext(key=key, transform=tf, pixel_size=s.pixel_size, crs=s.crs, seed=7,
                      rgb=np.ascontiguousarray(s.rgb[r0:r1, c0:c1]), core_bounds=core)
    return T.place_trees(ctx, ids[r0:r1, c0:c1], kinds, T.TreeParams()).points


def test_trees_decided_once_across_a_seam(farm):
    s, ids, kinds = farm
    H, W = ids.shape
    x0, y1 = s.transform.c, s.transform.f
    # the seam: the column (80-176 m from the west edge) crossing the most tree land
    cs = 80 + int(np.argmax((ids[:, 80:176] > 0).sum(0)))
    xs = x0 + cs * s.pixel_size
    halo = 32
    left = _tile(s, ids, kinds, 0, cs + halo, 0, H, (x0, y1 - H, xs, y1), "w")
    right = _tile(s, ids, kinds, cs - halo, W, 0, H, (xs, y1 - H, x0 + W, y1), "e")
    whole = _tile(s, ids, kinds, 0, W, 0, H, (x0, y1 - H, x0 + W, y1), "all")
    tiled = np.r_[left[["x", "y"]].to_numpy(), right[["x", "y"]].to_numpy()]
    assert (left.x < xs).all() and (right.x >= xs).all()
    band = lambda p: np.abs(p[:, 0] - xs) <= 10.0  # the 20 m band around the seam
    wb = whole[["x", "y"]].to_numpy()
    assert band(wb).sum() >= 20  # the seam crosses woodland and tree lines
    # no duplicates: no two trees of the two tiles with overlapping crown boxes (the box test)
    both = np.r_[left.crown_radius, right.crown_radius] * T.TreeParams().box_scale
    assert T.count_box_overlaps(tiled[:, 0], tiled[:, 1], both) == 0
    # no misses: where the tiles' K-means agree, the tiled trees are the single-tile trees; the
    # trees that differ (each tile clusters its own tile + halo) are no more frequent in the
    # band than away from it (binomial 3 sigma)
    dm, _ = cKDTree(tiled).query(wb)
    miss = dm > 1e-6
    p_all = miss.mean()
    nb = int(band(wb).sum())
    assert miss[band(wb)].mean() <= p_all + 3 * np.sqrt(p_all * (1 - p_all) / nb) + 1e-9
    # the band's tree count matches the truth's within sampling error (Poisson, 3 sigma)
    tr = np.c_[s.trees.geometry.x, s.trees.geometry.y]
    nt, n = int(band(tr).sum()), int(band(tiled).sum())
    assert abs(n - nt) <= 3 * np.sqrt(nt) + 3
    # each tile clusters its own tile + halo (sec. 6.1 clusters per image): the counts of a
    # tile and of the single-tile run over the same core differ by that clustering only
    assert len(tiled) == pytest.approx(len(wb), rel=0.15)


def test_hard_core_pattern_is_independent_of_the_window():
    """Steps 1-2 of the world-anchored rule (candidates, box rejection) give the same trees in
    any window that contains them with a margin: the tile decides, the halo is context."""
    H = W = 160
    lab = np.zeros((H, W), np.int16)
    lab[:, 70:90] = -1  # a gap
    from affine import Affine

    p = T.TreeParams()
    got = []
    for c0 in (0, 40):
        tf = Affine(1.0, 0, 1000.0 + c0, 0, -1.0, 5000.0)
        c, r, rad, info = T.place_world_cluster_trees(lab[:, c0:], np.ones((H, W - c0)), 3.0, 1.0, 9,
                                                      T.world_pixel_origin(tf), T.BoxIndex(3.0), p)
        got.append(np.c_[c + c0, r])
    a, b = (g[(g[:, 0] >= 70) & (g[:, 0] < 160)] for g in got)  # >= 30 px from the second window's edge
    a, b = (g[np.lexsort((g[:, 1], g[:, 0]))] for g in (a, b))
    assert len(a) > 50 and a.shape == b.shape and np.allclose(a, b, atol=1e-9)
    # density: the paper's one crown per pi r^2 on the forest pixels (RSA_YIELD calibration)
    area = (lab >= 0).sum()
    assert len(got[0]) / area * np.pi * 9.0 == pytest.approx(1.0, rel=0.15)


def test_world_uniform_is_a_function_of_the_world_pixel():
    ix, iy = np.arange(-5, 5), np.full(10, 123456)
    a = T.world_uniform(3, ix, iy, 0)
    assert np.array_equal(a[2:], T.world_uniform(3, ix[2:], iy[2:], 0))  # independent of the window
    assert not np.allclose(a, T.world_uniform(4, ix, iy, 0)) and not np.allclose(a, T.world_uniform(3, ix, iy, 1))
    u = T.world_uniform(0, np.arange(200000) % 500, np.arange(200000) // 500, 2)
    assert 0 <= u.min() and u.max() < 1 and abs(u.mean() - 0.5) < 0.005 and abs(u.var() - 1 / 12) < 0.002


def test_rsa_yield_table_matches_simulation():
    """Two rows of RSA_YIELD re-measured: RSA of aligned boxes at candidate intensity c."""
    rs = np.random.default_rng(11)
    L = 30.0
    for c, want in ((0.7, 0.3012), (4.0, 0.4932)):
        n = rs.poisson(c * L * L)
        x, y = rs.uniform(0, L, n), rs.uniform(0, L, n)
        hb = 0.5 * np.clip(1 + 0.15 * rs.standard_normal(n), 0.6, 1.4)
        idx = T.BoxIndex(0.71)
        acc = sum(1 for i in range(n) if not idx.overlaps(x[i], y[i], hb[i]) and idx.add(x[i], y[i], hb[i]) >= 0)
        assert acc / L**2 == pytest.approx(want, rel=0.06)
    assert T.rsa_candidate_intensity(0.3012) == pytest.approx(0.7, rel=1e-6)
    assert T.rsa_candidate_intensity(5.0) == T.RSA_YIELD[-1][0]
