import shutil

import numpy as np
import pytest
from affine import Affine
from PIL import Image

from farm_pipeline.core.config import load_region
from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.core.geo import GeoRaster
from farm_pipeline.io.raster import (
    open_imagery, read_geoparquet, read_geotiff, read_tile_elevation, read_tile_imagery, region_grid,
    write_geoparquet, write_geotiff,
)

from tests.conftest import random_rgb, shared_data, write_region, write_tif


def test_geotiff_region_crs_and_windowed_read(small_region):
    cfg = load_region(small_region)
    info, grid = region_grid(cfg)
    assert info.crs.to_epsg() == 32615 and info.georeferenced
    assert (grid.n_cols, grid.n_rows) == (3, 2)
    assert info.band_names == ("red", "green", "blue", "nir")
    t = grid.tile(1, 1)
    r = read_tile_imagery(cfg, t)
    assert r.data.dtype == np.uint8 and r.data.shape[0] == 4  # NIR kept
    assert r.data.shape[1:] == (int(t.halo_window.height), int(t.halo_window.width))
    assert r.transform == t.halo_transform
    import rasterio
    with rasterio.open(cfg.imagery_path) as src:
        full = src.read()
    w = t.halo_window
    np.testing.assert_array_equal(r.data, full[:, w.row_off:w.row_off + w.height, w.col_off:w.col_off + w.width])


def test_png_needs_pixel_size_and_gets_local_crs(tmp_path):
    Image.fromarray(np.moveaxis(random_rgb(64, 80), 0, -1)).save(tmp_path / "img.png")
    cfg = load_region(write_region(tmp_path, imagery="img.png"))
    with pytest.raises(InputError, match="no CRS.*pixel_size"):
        open_imagery(cfg)
    cfg = load_region(write_region(tmp_path, name="withps", imagery="img.png", pixel_size=0.5))
    info = open_imagery(cfg)
    assert not info.georeferenced and info.transform.a == 0.5 and info.transform.e == -0.5
    assert "local metric" in info.crs.to_wkt()
    assert info.transform * (0, 64) == (0.0, 0.0)  # default origin puts the image in the +x/+y quadrant
    cfg = load_region(write_region(tmp_path, name="utm", imagery="img.png", pixel_size=1.0,
                                   origin=[321935.0, 4301314.0], crs="EPSG:32615"))
    info = open_imagery(cfg)
    assert info.crs.to_epsg() == 32615 and info.transform * (0, 0) == (321935.0, 4301314.0)


def test_nodata_masked(tmp_path):
    d = random_rgb(100, 100)
    d[:, :30, :] = 0
    write_tif(tmp_path / "image.tif", d, nodata=0)
    cfg = load_region(write_region(tmp_path, tile_size_m=50, halo_m=5))
    _, g = region_grid(cfg)
    r = read_tile_imagery(cfg, g.tile(0, 0))
    assert not r.valid[:30].any() and r.valid[35:].all()
    with pytest.raises(InputError, match="no valid pixels"):
        # tile (0,0) rows 0..55 has valid rows; make an all-nodata raster instead
        write_tif(tmp_path / "empty.tif", np.zeros((3, 100, 100), np.uint8), nodata=0)
        cfg2 = load_region(write_region(tmp_path, name="empty", imagery="empty.tif", tile_size_m=50, halo_m=5))
        read_tile_imagery(cfg2, region_grid(cfg2)[1].tile(0, 0))


def test_16bit_imagery_scaled_consistently(tmp_path):
    d = (random_rgb(64, 64).astype(np.uint16) * 200)
    write_tif(tmp_path / "image.tif", d)
    cfg = load_region(write_region(tmp_path, tile_size_m=32, halo_m=4))
    _, g = region_grid(cfg)
    a = read_tile_imagery(cfg, g.tile(0, 0)).data
    b = read_tile_imagery(cfg, g.tile(1, 1)).data
    assert a.dtype == np.uint8 and a.max() > 200 and b.min() < 60


def test_elevation_reprojected_from_other_crs(tmp_path):
    """A DEM in geographic coordinates is reprojected onto the UTM tile grid."""
    from pyproj import Transformer

    write_tif(tmp_path / "image.tif", random_rgb(100, 100), transform=Affine(2, 0, 500000, 0, -2, 4600000))
    tr = Transformer.from_crs("EPSG:32615", "EPSG:4326", always_xy=True)
    lon0, lat1 = tr.transform(499900, 4600100)
    lon1, lat0 = tr.transform(500300, 4599700)
    n = 120
    dlon, dlat = (lon1 - lon0) / n, (lat1 - lat0) / n
    lons = lon0 + dlon * (np.arange(n) + 0.5)
    dem = np.tile((100 + (lons - lon0) * 1e4).astype(np.float32), (n, 1))  # rises eastwards
    dem[5:10, 5:10] = -9999
    write_tif(tmp_path / "dem.tif", dem, transform=Affine(dlon, 0, lon0, 0, -dlat, lat1), crs="EPSG:4326", nodata=-9999)
    cfg = load_region(write_region(tmp_path, elevation="dem.tif", tile_size_m=100, halo_m=10))
    _, g = region_grid(cfg)
    e = read_tile_elevation(cfg, g.tile(0, 0), open_imagery(cfg).crs)
    z = e.data[0]
    assert np.isfinite(z).all() and e.tags["flat"] == ""
    assert z.shape == (55, 55)
    assert (np.diff(z.mean(axis=0)) > 0).all()  # still rises eastwards after reprojection
    xs, _ = e.transform * (np.arange(55) + 0.5, np.zeros(55))
    lon_c, _ = tr.transform(xs, np.full(55, 4599950.0))
    np.testing.assert_allclose(z[27], 100 + (lon_c - lon0) * 1e4, atol=0.5)


def test_flat_terrain_without_dem(small_region):
    cfg = load_region(small_region)
    _, g = region_grid(cfg)
    e = read_tile_elevation(cfg, g.tile(0, 0), open_imagery(cfg).crs)
    assert (e.data == 0).all() and "no DEM" in e.tags["flat"]


def test_real_lidar_dem_on_its_own_grid(tmp_path):
    dem = shared_data("opengeos_lidar_dem", "dem.tif")
    import rasterio
    with rasterio.open(dem) as src:
        t = src.transform
    write_tif(tmp_path / "image.tif", random_rgb(400, 400), transform=t, crs="EPSG:26915")
    cfg = load_region(write_region(tmp_path, elevation=str(dem), tile_size_m=200, halo_m=10))
    _, g = region_grid(cfg)
    e = read_tile_elevation(cfg, g.tile(1, 1), open_imagery(cfg).crs)
    z = e.data[0]
    assert np.isfinite(z).all() and 370 < z.min() and z.max() < 420


def test_real_naip_geotiff_keeps_nir(tmp_path):
    naip = shared_data("opengeos_naip", "m_4709963_se_14_1_20190904.tif")
    cfg = load_region(write_region(tmp_path, imagery=str(naip), tile_size_m=1000, halo_m=50))
    info, g = region_grid(cfg)
    assert info.crs.to_epsg() == 26914 and info.transform.a == pytest.approx(5.0)
    r = read_tile_imagery(cfg, g.tile(0, 0))
    assert r.data.shape[0] == 4 and r.band_names[3] == "nir"


def test_geotiff_round_trip(tmp_path):
    rs = np.random.default_rng(3)
    valid = rs.random((300, 280)) > 0.1
    r = GeoRaster(rs.random((2, 300, 280)).astype(np.float32), Affine(0.5, 0, 10, 0, -0.5, 20), None,
                  band_names=("angle", "confidence"), valid=valid, tags={"k": "v"})
    from rasterio.crs import CRS
    r = GeoRaster(r.data, r.transform, CRS.from_epsg(32615), band_names=r.band_names, valid=valid, tags=r.tags)
    p = write_geotiff(r, tmp_path / "a.tif")
    back = read_geotiff(p)
    np.testing.assert_array_equal(back.data, r.data)
    assert back.transform == r.transform and back.crs.to_epsg() == 32615
    assert back.band_names == ("angle", "confidence") and back.tags["k"] == "v"
    np.testing.assert_array_equal(back.valid, valid)
    # deterministic bytes
    p2 = write_geotiff(r, tmp_path / "b.tif")
    assert p.read_bytes() == p2.read_bytes()
    assert not list(tmp_path.glob(".*tmp"))


def test_geoparquet_round_trip(tmp_path):
    import geopandas as gpd
    from shapely.geometry import Point

    g = gpd.GeoDataFrame({"tree_id": [1, 2], "h": [3.0, 4.5]}, geometry=[Point(1, 2), Point(3, 4)], crs="EPSG:32615")
    p = write_geoparquet(g, tmp_path / "t.parquet")
    back = read_geoparquet(p)
    assert back.crs.to_epsg() == 32615 and list(back.tree_id) == [1, 2] and back.geometry[1].x == 3


@pytest.mark.parametrize("case", ["missing", "truncated", "garbage", "two_bands", "geographic"])
def test_bad_rasters_named_errors(tmp_path, case):
    p = tmp_path / "image.tif"
    if case == "truncated":
        write_tif(p, random_rgb(256, 256))
        p.write_bytes(p.read_bytes()[:600])
    elif case == "garbage":
        p.write_bytes(b"this is not a tiff" * 100)
    elif case == "two_bands":
        write_tif(p, random_rgb(32, 32, bands=2))
    elif case == "geographic":
        write_tif(p, random_rgb(32, 32), transform=Affine(1e-5, 0, -95, 0, -1e-5, 39), crs="EPSG:4326")
    cfg = load_region(write_region(tmp_path, tile_size_m=16, halo_m=2))
    with pytest.raises(InputError) as ei:
        info, g = region_grid(cfg)
        read_tile_imagery(cfg, g.tile(0, 0))
    assert "image.tif" in str(ei.value)


def test_bad_configs_named_errors(tmp_path):
    for extra, msg in [({"tile_size_m": 0}, "tile_size_m"), ({"tile_size_m": -5}, "tile_size_m"),
                       ({"halo_m": 600}, "halo_m"), ({"colour": "red"}, "colour: unknown key"),
                       ({"name": "../up"}, "name")]:
        p = write_region(tmp_path, **extra)
        with pytest.raises(ConfigError) as ei:
            load_region(p)
        assert str(p) in str(ei.value) and msg in str(ei.value)
    (tmp_path / "broken.yaml").write_text("name: [unclosed")
    with pytest.raises(ConfigError, match="broken.yaml.*YAML"):
        load_region(tmp_path / "broken.yaml")
    with pytest.raises(ConfigError, match="does not exist"):
        load_region(tmp_path / "nope.yaml")
