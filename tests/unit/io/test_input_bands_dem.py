"""Input defects of the reliability probe: 4-band GeoTIFFs written with GDAL defaults, and a DEM that
overlaps nothing.

* GDAL/rasterio flag band 4 of any 4-band Byte GeoTIFF as alpha.  Read as a mask, an RGB+NIR
  file lost every pixel whose NIR is 0 (valid share 0.31 in the probe).  Band 4 is NIR unless it
  is a real alpha (only 0 and 255), and the choice is recorded in the tile's tags and metadata.
* A DEM that overlaps no tile of the region (a wrong file or CRS) gave flat terrain with rc 0;
  now it is an InputError naming the DEM, when the region grid is built (registration) and per
  tile.  A tile at the region's edge that the DEM does not cover stays flat, with a warning.
"""

import numpy as np
import pytest
from affine import Affine

from farm_pipeline.core.config import load_region
from farm_pipeline.core.errors import InputError
from farm_pipeline.io.raster import open_imagery, read_tile_elevation, read_tile_imagery, region_grid

from tests.conftest import random_rgb, write_region, write_tif


def _default_4band(path, band4):
    d = random_rgb(128, 128, bands=4)
    d[3] = band4
    write_tif(path, d)  # rasterio defaults: colorinterp R, G, B, alpha; no band descriptions
    import rasterio
    from rasterio.enums import ColorInterp

    with rasterio.open(path) as src:
        assert src.colorinterp[3] == ColorInterp.alpha and src.descriptions[3] is None
    return d


def test_default_written_rgbn_keeps_nir_and_every_pixel(tmp_path):
    nir = random_rgb(128, 128, bands=1, seed=3)[0]
    nir[:, :40] = 0  # NIR = 0 in the left columns (water, shadow)
    d = _default_4band(tmp_path / "image.tif", nir)
    cfg = load_region(write_region(tmp_path, tile_size_m=64, halo_m=8))
    info, g = region_grid(cfg)
    assert info.band_names == ("red", "green", "blue", "nir") and info.alpha_index is None
    assert "read as NIR" in info.alpha_choice
    r = read_tile_imagery(cfg, g.tile(0, 0))
    assert r.valid.mean() == 1.0  # was 0.31-like: the NIR=0 columns became nodata
    assert r.band_names == ("red", "green", "blue", "nir")
    h, w = r.data.shape[1:]
    np.testing.assert_array_equal(r.data[3], d[3, :h, :w])
    assert "read as NIR" in r.tags["alpha_band"]


def test_real_alpha_still_masks(tmp_path):
    alpha = np.full((128, 128), 255, np.uint8)
    alpha[:, :40] = 0
    _default_4band(tmp_path / "image.tif", alpha)
    cfg = load_region(write_region(tmp_path, tile_size_m=64, halo_m=8))
    info, g = region_grid(cfg)
    assert info.alpha_index == 4 and info.band_names == ("red", "green", "blue")
    assert "validity mask" in info.alpha_choice
    r = read_tile_imagery(cfg, g.tile(0, 0))
    assert r.data.shape[0] == 3
    assert not r.valid[:, :40].any() and r.valid[:, 40:].all()
    assert "validity mask" in r.tags["alpha_band"]


def test_imagery_tile_metadata_says_which_choice(tmp_path):
    from dagster import DagsterInstance, materialize

    from assets.ingest import imagery_tile
    from resources import FarmArtifactIOManager, RegionCatalog

    nir = random_rgb(128, 128, bands=1, seed=4)[0]
    nir[:, :40] = 0
    _default_4band(tmp_path / "image.tif", nir)
    reg = write_region(tmp_path, name="band", tile_size_m=64, halo_m=8)
    inst = DagsterInstance.ephemeral()
    inst.add_dynamic_partitions("tiles", ["band__c000_r000"])
    res = materialize([imagery_tile], partition_key="band__c000_r000", instance=inst,
                      resources={"regions": RegionCatalog(region_configs=[str(reg)]),
                                 "io_manager": FarmArtifactIOManager(root=str(tmp_path / "art"))})
    md = res.asset_materializations_for_node("imagery_tile")[0].metadata
    assert "read as NIR" in md["alpha_band"].value
    assert md["valid_share"].value == 1.0 and md["bands"].value == ["red", "green", "blue", "nir"]


# ------------------------------------------------------------------ DEM


def _region_with_dem(tmp_path, dem_transform, dem_crs="EPSG:32615", name="demr"):
    write_tif(tmp_path / "image.tif", random_rgb(128, 128))  # UTM 15N, x 500000..500128
    write_tif(tmp_path / "dem.tif", np.full((64, 64), 300.0, np.float32), transform=dem_transform, crs=dem_crs)
    return load_region(write_region(tmp_path, name=name, elevation="dem.tif", tile_size_m=64, halo_m=8))


def test_dem_that_overlaps_nothing_is_an_error_naming_the_dem(tmp_path):
    # the probe's case: a DEM in another UTM zone, far north
    cfg = _region_with_dem(tmp_path, Affine(1, 0, 500000, 0, -1, 6000000), dem_crs="EPSG:32633")
    with pytest.raises(InputError, match=r"dem\.tif: the DEM overlaps no tile of region 'demr'") as ei:
        region_grid(cfg)  # refused when the grid is built (tile registration)
    assert "image.tif" in str(ei.value) and "EPSG:32633" in str(ei.value)
    from farm_pipeline.core.tiles import TileGrid

    info = open_imagery(cfg)
    grid = TileGrid(cfg.name, info.width, info.height, info.transform, cfg.tile_size_m, cfg.halo_m)
    with pytest.raises(InputError, match="overlaps no tile"):
        read_tile_elevation(cfg, grid.tile(0, 0), info.crs)  # and per tile, never flat


def test_dem_missing_is_refused_with_the_grid(tmp_path):
    write_tif(tmp_path / "image.tif", random_rgb(128, 128))
    cfg = load_region(write_region(tmp_path, name="nodem", elevation="nodem.tif", tile_size_m=64, halo_m=8))
    with pytest.raises(InputError, match=r"nodem\.tif: file does not exist"):
        region_grid(cfg)


def test_dem_covering_part_of_the_region_gives_flat_edge_tiles_with_a_warning(tmp_path):
    # the DEM covers only the western half (x 500000..500064, all rows)
    cfg = _region_with_dem(tmp_path, Affine(1, 0, 500000, 0, -2, 4600000))
    _, g = region_grid(cfg)  # accepted
    crs = open_imagery(cfg).crs
    west = read_tile_elevation(cfg, g.tile(0, 0), crs)
    assert west.tags["flat"] == "" and np.allclose(west.data, 300.0)
    # tile (1, 0) halo reaches x 500056, inside the DEM: filled; shift the DEM to leave it uncovered
    write_tif(tmp_path / "dem.tif", np.full((64, 32), 300.0, np.float32), transform=Affine(1, 0, 500000, 0, -2, 4600000))
    east = read_tile_elevation(cfg, g.tile(1, 0), crs)
    assert "does not cover this tile" in east.tags["flat"] and (east.data == 0).all()


def test_elevation_tile_warns_for_an_uncovered_tile(tmp_path):
    from dagster import DagsterInstance, materialize

    from assets.ingest import elevation_tile
    from resources import FarmArtifactIOManager, RegionCatalog

    write_tif(tmp_path / "image.tif", random_rgb(128, 128))
    write_tif(tmp_path / "dem.tif", np.full((64, 32), 300.0, np.float32), transform=Affine(1, 0, 500000, 0, -2, 4600000))
    reg = write_region(tmp_path, name="edge", elevation="dem.tif", tile_size_m=64, halo_m=8)
    inst = DagsterInstance.ephemeral()
    inst.add_dynamic_partitions("tiles", ["edge__c001_r000"])
    import logging

    res = materialize([elevation_tile], partition_key="edge__c001_r000", instance=inst,
                      resources={"regions": RegionCatalog(region_configs=[str(reg)]),
                                 "io_manager": FarmArtifactIOManager(root=str(tmp_path / "art"))})
    md = res.asset_materializations_for_node("elevation_tile")[0].metadata
    assert md["dem_coverage"].value.startswith("not covered")
    warned = [e for e in inst.all_logs(res.run_id)
              if e.level == logging.WARNING and "does not cover this tile" in (e.user_message or "")]
    assert warned  # shown in the UI run log and on the CLI (run_region logs at WARNING)
