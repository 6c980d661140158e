"""One convention for which tile owns a point on a seam (geo.Bounds.contains, half-open), used
by the tile core test and by every stage's core filter (issue 20, point 6)."""

import geopandas as gpd
import numpy as np
from affine import Affine
from shapely.geometry import LineString, Point

from farm_pipeline.core.context import TileContext
from farm_pipeline.environment import roads
from farm_pipeline.scene import build as scene
from farm_pipeline.environment import trees
from farm_pipeline.core.geo import Bounds
from farm_pipeline.core.tiles import TileGrid

PS = 1.0
TF = Affine(PS, 0, 1000.0, 0, -PS, 2000.0)
GRID = TileGrid("reg", 64, 64, TF, 32.0, 4.0)


def _seam_points():
    """Points exactly on the vertical seam, the horizontal seam, the centre corner, the outer
    corners of the region and a few interior points."""
    xs = [1032.0, 1032.0, 1032.0, 1010.0, 1050.0, 1000.0, 1063.5, 1000.0, 1032.0]
    ys = [1990.0, 1950.0, 1968.0, 1968.0, 1968.0, 1999.0, 1936.0, 1936.0, 1936.0]
    return np.array(xs), np.array(ys)


def test_points_on_a_seam_belong_to_exactly_one_tile():
    x, y = _seam_points()
    owners = np.stack([t.core_contains(x, y) for t in GRID.tiles()])
    assert (owners.sum(axis=0) == 1).all(), owners.sum(axis=0)


def test_bounds_contains_is_half_open():
    b = Bounds(0.0, 0.0, 1.0, 1.0)
    assert b.contains([0.0, 0.5, 1.0, 0.5, 0.5], [0.5, 0.0, 0.5, 1.0, np.nan]).tolist() == [
        True, True, False, False, False]
    assert tuple(b) == (0.0, 0.0, 1.0, 1.0) and Bounds(*GRID.tile(0, 0).core_bounds) == GRID.tile(0, 0).core_bounds


def test_every_core_filter_uses_the_tile_convention():
    x, y = _seam_points()
    for t in GRID.tiles():
        want = t.core_contains(x, y)
        b = t.core_bounds
        # scene builder (crop / tree instances)
        assert (scene._in_core(x, y, b) == want).all()
        # tree points table
        cols, rows = ~TF * (x, y)
        n = len(x)
        pts = trees.tree_points_table(cols, rows, np.ones(n), np.ones(n),
                                      ["a"] * n, "cluster", np.ones(n, int), transform=TF, crs=None, keep_bounds=b)
        got = np.zeros(n, bool)
        for px, py in zip(pts["x"], pts["y"]):
            got |= (np.isclose(x, px) & np.isclose(y, py))
        assert (got == want).all()
        # road edges (by their midpoint)
        edges = gpd.GeoDataFrame(
            {"edge_id": np.arange(n), "u": np.arange(n), "v": np.arange(n) + 100, "width_m": 5.0},
            geometry=[LineString([(px - 1, py), (px + 1, py)]) for px, py in zip(x, y)])
        nodes = gpd.GeoDataFrame({"node_id": np.r_[np.arange(n), np.arange(n) + 100]},
                                 geometry=[Point(0, 0)] * (2 * n))
        _, kept = roads.keep_in_bounds(nodes, edges, b)
        assert (np.isin(np.arange(n), kept["edge_id"]) == want).all()


def test_one_rgb_check_everywhere():
    """Every stage that takes an image checks it with geo.check_rgb: the same message."""
    import pytest

    from farm_pipeline.segmentation import features
    from farm_pipeline.environment import ground as grass
    from farm_pipeline.segmentation import proposals as segment
    from farm_pipeline.core.errors import InputError
    from farm_pipeline.core.geo import check_rgb

    bad = np.zeros((8, 8, 3), np.float32)
    calls = [
        lambda: segment.propose_regions(bad, None, 1.0),
        lambda: trees.place_trees(TileContext(key="", transform=TF, pixel_size=1.0, rgb=bad),
                                  np.zeros((8, 8), int), {}),
        lambda: roads.extract_road_network(TileContext(key="", transform=TF, pixel_size=1.0, rgb=bad),
                                           np.ones((8, 8), bool)),
        lambda: grass.ground_colour(bad, np.zeros((8, 8), np.uint8), 1.0),
    ]
    for call in calls:
        with pytest.raises(InputError, match=r"expected an \(H, W, 3\) uint8 image, got float32 \(8, 8, 3\)"):
            call()
    # the stages that accept other images convert them the same way
    f = np.full((8, 8, 3), 0.5, np.float32)
    assert (check_rgb(f, coerce=True) == 128).all()
    assert features._check_rgb(f, 1.0).tobytes() == check_rgb(f, coerce=True).tobytes()
    assert check_rgb(np.zeros((3, 8, 9), np.uint8), any_layout=True).shape == (8, 9, 3)
    with pytest.raises(InputError, match="pixel_size"):
        segment.propose_regions(np.zeros((8, 8, 3), np.uint8), None, 0.0)
