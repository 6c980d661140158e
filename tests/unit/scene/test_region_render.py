"""Region render VRT over per-tile GeoTIFFs and the seam colour step (issue 16, point 8)."""

import numpy as np
import pytest
import rasterio
from affine import Affine

from farm_pipeline.core.geo import GeoRaster
from farm_pipeline.io.raster import write_geotiff
from farm_pipeline.scene import region_render as rr

CRS = "EPSG:32615"
X0, Y0, TS, HALO = 500000.0, 4600000.0, 32, 4  # 1 m pixels, 32 m tiles, 4 m halo


def _write_tiles(folder, colours, rng):
    """2 x 1 tiles (tile + halo rasters, valid = core), each its own colour plus noise."""
    tiles = []
    for col, base in enumerate(colours):
        t = Affine(1.0, 0, X0 + col * TS - HALO, 0, -1.0, Y0 + HALO)
        n = TS + 2 * HALO
        data = np.clip(np.asarray(base, float)[:, None, None] + rng.normal(0, 3, (3, n, n)), 0, 255).astype(np.uint8)
        valid = np.zeros((n, n), bool)
        valid[HALO:-HALO, HALO:-HALO] = True
        key = f"r__c{col:03d}_r000"
        write_geotiff(GeoRaster(data, t, CRS, band_names=("red", "green", "blue"), valid=valid),
                      folder / "topdown_render" / f"{key}.tif")
        core = (X0 + col * TS, Y0 - TS, X0 + (col + 1) * TS, Y0)
        tiles.append((rr.RenderTile(f"../topdown_render/{key}.tif", core, t, n, n), data))
    return tiles


def _vrt(tmp_path, colours, seed=0):
    (tmp_path / "topdown_render").mkdir(exist_ok=True)
    (tmp_path / "region_render").mkdir(exist_ok=True)
    tiles = _write_tiles(tmp_path, colours, np.random.default_rng(seed))
    xml, grid = rr.vrt_xml([t for t, _ in tiles], rasterio.crs.CRS.from_user_input(CRS).to_wkt())
    p = tmp_path / "region_render" / "r.vrt"
    p.write_text(xml)
    return p, grid, tiles


def test_vrt_mosaics_the_tile_cores(tmp_path):
    p, grid, tiles = _vrt(tmp_path, [(90, 130, 60), (90, 130, 60)])
    assert (grid["width"], grid["height"]) == (2 * TS, TS)
    with rasterio.open(p) as ds:
        assert ds.count == 3 and ds.crs.to_epsg() == 32615
        assert ds.transform == Affine(1.0, 0, X0, 0, -1.0, Y0)
        mos = ds.read()
        mask = ds.read_masks(1)
    for col, (_, data) in enumerate(tiles):
        core = data[:, HALO:-HALO, HALO:-HALO]
        assert np.array_equal(mos[:, :, col * TS:(col + 1) * TS], core)
    assert (mask == 255).all()


def test_a_missing_tile_is_a_masked_hole(tmp_path):
    (tmp_path / "topdown_render").mkdir()
    (tmp_path / "region_render").mkdir()
    tiles = _write_tiles(tmp_path, [(90, 130, 60)] * 3, np.random.default_rng(0))
    xml, grid = rr.vrt_xml([tiles[0][0], tiles[2][0]], "EPSG:32615")  # c001 not rendered yet
    assert grid["width"] == 3 * TS and "relativeToVRT" in xml and "mask,1" in xml
    (tmp_path / "region_render" / "r.vrt").write_text(xml)
    with rasterio.open(tmp_path / "region_render" / "r.vrt") as ds:
        mask = ds.read_masks(1)
    assert (mask[:, :TS] == 255).all() and (mask[:, TS:2 * TS] == 0).all() and (mask[:, 2 * TS:] == 255).all()
    with pytest.raises(Exception):
        rr.vrt_xml([], "EPSG:32615")


def test_seam_step_sees_a_colour_step_and_not_a_uniform_seam(tmp_path):
    (tmp_path / "a").mkdir()
    same, grid, tiles = _vrt(tmp_path / "a", [(90, 130, 60)] * 2)
    seams = rr.seams_px([t.core_bounds for t, _ in tiles], grid)
    assert seams == [("v", TS, 0, TS)]
    s = rr.seam_step(same, seams, away_px=10)
    assert s["render_seam_ratio"] == pytest.approx(1.0, abs=0.2)
    (tmp_path / "b").mkdir()
    step, grid, tiles = _vrt(tmp_path / "b", [(90, 130, 60), (110, 150, 70)])
    s = rr.seam_step(step, seams, away_px=10)
    assert s["render_seam_step"] > 2 * s["render_away_step"] and s["seam_pairs"] == 3 * TS


def test_overhang_in_the_halo_is_laid_over_the_neighbour_and_nothing_else(tmp_path):
    """A canopy of tile 0 reaching 2 px over the seam (its overhang sidecar: tile + halo, mask =
    the overhanging pixels) shows in tile 1's core; the rest of tile 0's halo (masked) leaves
    tile 1's own pixels, and tile 1's core never paints over tile 0's overhang (cores first)."""
    for d in ("topdown_render", "render_overhang", "region_render"):
        (tmp_path / d).mkdir()
    n = TS + 2 * HALO
    items = []
    canopy = np.array([10, 90, 10], np.uint8)
    for col, base in enumerate([(40, 160, 40), (200, 200, 200)]):
        core_t = Affine(1.0, 0, X0 + col * TS, 0, -1.0, Y0)
        data = np.broadcast_to(np.asarray(base, np.uint8)[:, None, None], (3, TS, TS)).copy()
        key = f"r__c{col:03d}_r000"
        over = None
        if col == 0:  # a canopy in rows 10..14 from 3 px inside the core to 2 px over the seam
            data[:, 10:15, TS - 3:] = canopy[:, None, None]
            halo_t = Affine(1.0, 0, X0 - HALO, 0, -1.0, Y0 + HALO)
            od = np.zeros((3, n, n), np.uint8)
            ov = np.zeros((n, n), bool)
            ov[HALO + 10:HALO + 15, HALO + TS:HALO + TS + 2] = True
            od[:, ov] = canopy[:, None]
            write_geotiff(GeoRaster(od, halo_t, CRS, band_names=("red", "green", "blue"), valid=ov),
                          tmp_path / "render_overhang" / f"{key}.tif")
            over = (f"../render_overhang/{key}.tif", halo_t, n, n, (256, 256))
        write_geotiff(GeoRaster(data, core_t, CRS, band_names=("red", "green", "blue")),
                      tmp_path / "topdown_render" / f"{key}.tif")
        items.append(rr.RenderTile(f"../topdown_render/{key}.tif", (X0 + col * TS, Y0 - TS, X0 + (col + 1) * TS, Y0),
                                   core_t, TS, TS, overhang=over))
    xml, grid = rr.vrt_xml(items, rasterio.crs.CRS.from_user_input(CRS).to_wkt())
    assert xml.count("<UseMaskBand>true</UseMaskBand>") == 3  # one overhang source per band
    assert xml.index("ComplexSource") > xml.rindex("r__c001_r000.tif</SourceFilename>\n      <SourceBand>1<")
    (tmp_path / "region_render" / "r.vrt").write_text(xml)
    with rasterio.open(tmp_path / "region_render" / "r.vrt") as ds:
        mos = ds.read()
        mask = ds.read_masks(1)
    assert (mask == 255).all() and mos.shape == (3, TS, 2 * TS)
    assert (mos[:, 10:15, TS - 3:TS + 2] == canopy[:, None, None]).all()  # drawn whole across the seam
    assert (mos[:, 10:15, TS + 2:] == 200).all() and (mos[:, :10, TS:] == 200).all()  # the neighbour's own
    assert (mos[:, 15:, :TS] == np.array([40, 160, 40])[:, None, None]).all()


def test_tiles_without_overhang_give_no_complex_source(tmp_path):
    """Tiles with nothing overhanging (or older artifacts) mosaic as before: no ComplexSource."""
    t = Affine(1.0, 0, X0, 0, -1.0, Y0)
    xml, _ = rr.vrt_xml([rr.RenderTile("a.tif", (X0, Y0 - TS, X0 + TS, Y0), t, TS, TS)], "EPSG:32615")
    assert "ComplexSource" not in xml


def test_overlapping_tile_renders_are_refused_naming_them(tmp_path):
    t = Affine(1.0, 0, X0, 0, -1.0, Y0)
    a = rr.RenderTile("../topdown_render/a__c000_r000.tif", (X0, Y0 - TS, X0 + TS, Y0), t, TS, TS)
    b = rr.RenderTile("../topdown_render/b__c000_r000.tif", (X0 + 8, Y0 - TS, X0 + TS + 8, Y0),
                      t * Affine.translation(8, 0), TS, TS)
    from farm_pipeline.core.errors import InputError

    with pytest.raises(InputError, match="overlaps .*b__c000_r000"):
        rr.vrt_xml([a, b], "EPSG:32615")
