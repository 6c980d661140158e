import numpy as np
import pytest
from affine import Affine
from rasterio.windows import transform as wtransform

from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.core.tiles import TileGrid, parse_tile_key, tile_key


def grid(w=1000, h=700, ps=0.5, tile=128.0, halo=10.0):
    return TileGrid("reg", w, h, Affine(ps, 0, 300000.0, 0, -ps, 4500000.0), tile, halo)


def test_keys_round_trip():
    g = grid()
    for k in g.keys():
        region, c, r = parse_tile_key(k)
        assert tile_key(region, c, r) == k
        assert g.tile_for_key(k).key == k
    assert parse_tile_key("my-region_2__c012_r345") == ("my-region_2", 12, 345)


@pytest.mark.parametrize("bad", ["../etc__c000_r000", "/abs__c000_r000", "s3://x__c000_r000", "reg__c0_r0",
                                 "reg__c000_r000/..", "Reg__c000_r000", ""])
def test_bad_keys_rejected(bad):
    with pytest.raises(InputError):
        parse_tile_key(bad)


def test_cores_tile_region_without_gaps_or_overlap():
    g = grid(w=1000, h=700, ps=0.5, tile=128.0)  # 256 px tiles -> 4 x 3 tiles, last ones partial
    assert (g.n_cols, g.n_rows) == (4, 3)
    cover = np.zeros((700, 1000), np.int32)
    for t in g.tiles():
        w = t.window
        cover[int(w.row_off):int(w.row_off + w.height), int(w.col_off):int(w.col_off + w.width)] += 1
    assert (cover == 1).all()
    # bounds of cores tile the raster bounds exactly
    area = sum((t.core_bounds[2] - t.core_bounds[0]) * (t.core_bounds[3] - t.core_bounds[1]) for t in g.tiles())
    assert area == pytest.approx(1000 * 700 * 0.25)


def test_halos_clip_at_region_edges():
    g = grid(w=1000, h=700, ps=0.5, tile=128.0, halo=10.0)  # halo 20 px
    t00 = g.tile(0, 0)
    assert (t00.halo_window.col_off, t00.halo_window.row_off) == (0, 0)
    assert t00.halo_window.width == 256 + 20 and t00.halo_window.height == 256 + 20
    mid = g.tile(1, 1)
    assert (mid.halo_window.col_off, mid.halo_window.row_off) == (256 - 20, 256 - 20)
    assert mid.halo_window.width == 256 + 40
    last = g.tile(3, 2)
    assert last.halo_window.col_off + last.halo_window.width == 1000
    assert last.halo_window.row_off + last.halo_window.height == 700
    r, c = mid.core_in_halo
    assert (r.start, c.start, r.stop - r.start) == (20, 20, 256)


def test_windows_match_transforms():
    g = grid()
    for t in g.tiles():
        assert t.transform == wtransform(t.window, g.transform)
        x0, y1 = t.transform * (0, 0)
        assert (x0, y1) == (t.core_bounds[0], t.core_bounds[3])
        hx0, hy1 = t.halo_transform * (0, 0)
        assert (hx0, hy1) == (t.halo_bounds[0], t.halo_bounds[3])
        assert t.halo_bounds[0] <= t.core_bounds[0] and t.halo_bounds[2] >= t.core_bounds[2]


def test_core_contains_assigns_each_point_to_one_tile():
    g = grid()
    rs = np.random.default_rng(1)
    x = rs.uniform(300000, 300000 + 500, 2000)
    y = rs.uniform(4500000 - 350, 4500000, 2000)
    x[:5] = 300000 + 128.0  # exactly on a seam
    owners = np.zeros(x.size, int)
    for t in g.tiles():
        owners += t.core_contains(x, y)
    assert (owners == 1).all()


def test_grid_rejects_rotation_and_bad_sizes():
    with pytest.raises(InputError, match="rotated"):
        TileGrid("r", 10, 10, Affine(1, 0.1, 0, 0, -1, 0), 5, 1)
    with pytest.raises(ConfigError):
        TileGrid("r", 10, 10, Affine(1, 0, 0, 0, -1, 0), 5, 5)
    with pytest.raises(InputError):
        grid().tile(99, 0)
