"""Terrain heightfield meshes: error tolerance, exact surface evaluation, crack-free tile borders."""

from __future__ import annotations

import numpy as np
import pytest
from affine import Affine
from scipy import ndimage

from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.core.geo import GeoRaster
from farm_pipeline.scene.terrain import (
    border_vertices,
    lattice_coordinates,
    sample_dem,
    terrain_height,
    terrain_mesh,
)

PX = 0.5
X0, Y1 = 500000.0, 4600256.0  # north-west corner of the big DEM (includes a 16 px halo)


def _big_dem(seed=0, n=4 * 128 + 64, amp=4.0):
    """A smooth random DEM at 0.5 m covering 2x2 tiles of 128 m plus a 16 m halo."""
    r = np.random.default_rng(seed)
    z = ndimage.gaussian_filter(r.normal(size=(n, n)), 12) * amp * 40 + 300.0
    z += np.fromfunction(lambda rr, cc: 0.01 * cc - 0.005 * rr, (n, n))
    return z.astype(np.float32)


def _window(z, col0, row0, w, h, crs="EPSG:32615"):
    """A DEM window as another tile would read it (own transform offset)."""
    t = Affine(PX, 0, X0 - 16 + col0 * PX, 0, -PX, Y1 + 16 - row0 * PX)
    return GeoRaster(z[None, row0 : row0 + h, col0 : col0 + w].copy(), t, crs)


def _tile_bounds(c, r, size=128.0):
    x0 = X0 + c * size
    y1 = Y1 - r * size
    return (x0, y1 - size, x0 + size, y1)


def _tile_dem(z, c, r, halo_px=8):
    """The DEM window of tile (c, r) with a halo, read from the big DEM."""
    col0 = 32 + c * 256 - halo_px
    row0 = 32 + r * 256 - halo_px
    return _window(z, col0, row0, 256 + 2 * halo_px, 256 + 2 * halo_px)


def test_plane_simplifies_to_few_triangles_and_is_exact():
    z = np.fromfunction(lambda r, c: 0.2 * c + 0.1 * r, (70, 70)).astype(np.float32)
    dem = GeoRaster(z[None], Affine(1, 0, -3, 0, -1, 67), None)
    m = terrain_mesh(dem, (0, 0, 64, 64), grid_step_m=1.0, max_error_m=0.01)
    full = 2 * 64 * 64
    assert m.max_error < 1e-6
    # only the forced full-resolution border remains dense
    assert len(m.triangles) < full // 4
    x = np.random.default_rng(0).uniform(0, 64, 500)
    y = np.random.default_rng(1).uniform(0, 64, 500)
    expect = 0.2 * (x + 3 - 0.5) + 0.1 * (67 - y - 0.5)
    assert np.allclose(terrain_height(m, x, y), expect, atol=1e-6)


def test_vertical_error_within_tolerance_and_simplified():
    z = _big_dem()
    dem = _tile_dem(z, 0, 0)
    b = _tile_bounds(0, 0)
    for tol in (0.05, 0.3):
        m = terrain_mesh(dem, b, grid_step_m=0.5, max_error_m=tol)
        assert m.cells == 256
        assert m.max_error <= tol + 1e-9
        # independent check: DEM samples at every lattice point vs the mesh surface
        xs, ys = lattice_coordinates(b, m.cells)
        gx, gy = np.meshgrid(xs, ys)
        dev = np.abs(terrain_height(m, gx.ravel(), gy.ravel()) - sample_dem(dem, gx.ravel(), gy.ravel()))
        assert dev.max() <= tol + 1e-6
        assert len(m.triangles) < 0.5 * 2 * 256 * 256
    coarse = terrain_mesh(dem, b, grid_step_m=0.5, max_error_m=0.3)
    fine = terrain_mesh(dem, b, grid_step_m=0.5, max_error_m=0.05)
    assert len(coarse.triangles) < len(fine.triangles)


def test_terrain_height_is_the_mesh_surface():
    z = _big_dem(seed=3)
    m = terrain_mesh(_tile_dem(z, 1, 0), _tile_bounds(1, 0), grid_step_m=1.0, max_error_m=0.2)
    r = np.random.default_rng(5)
    x0, y0, x1, y1 = m.bounds
    px = r.uniform(x0, x1, 300)
    py = r.uniform(y0, y1, 300)
    # brute force: barycentric interpolation in the triangle that contains each point
    v = m.vertices[m.triangles]  # (T, 3, 3)
    a, b_, c = v[:, 0, :2], v[:, 1, :2], v[:, 2, :2]
    p = np.stack([px, py], 1)[:, None, :]
    det = (b_[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b_[:, 1] - a[:, 1])
    wb = ((p[..., 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (p[..., 1] - a[:, 1])) / det
    wc = ((b_[:, 0] - a[:, 0]) * (p[..., 1] - a[:, 1]) - (p[..., 0] - a[:, 0]) * (b_[:, 1] - a[:, 1])) / det
    wa = 1 - wb - wc
    inside = (wa >= -1e-9) & (wb >= -1e-9) & (wc >= -1e-9)
    k = inside.argmax(axis=1)
    assert inside.any(axis=1).all()
    i = np.arange(len(px))
    zz = wa[i, k] * v[k, 0, 2] + wb[i, k] * v[k, 1, 2] + wc[i, k] * v[k, 2, 2]
    assert np.allclose(terrain_height(m, px, py), zz, atol=1e-9)
    # triangles are counter-clockwise seen from above
    assert (det > 0).all()


def test_neighbouring_tiles_share_identical_border_vertices():
    z = _big_dem(seed=7)
    meshes = {(c, r): terrain_mesh(_tile_dem(z, c, r, halo_px=4 + 3 * c + 5 * r), _tile_bounds(c, r),
                                   grid_step_m=1.0, max_error_m=0.25)
              for c in range(2) for r in range(2)}
    for r in range(2):
        a, b = border_vertices(meshes[(0, r)], "east"), border_vertices(meshes[(1, r)], "west")
        assert len(a) == meshes[(0, r)].cells + 1
        assert np.array_equal(a, b)  # bit-identical x, y and z
    for c in range(2):
        a, b = border_vertices(meshes[(c, 0)], "south"), border_vertices(meshes[(c, 1)], "north")
        assert np.array_equal(a, b)
    # the interiors differ in structure (adaptive) yet the seams match
    assert len(meshes[(0, 0)].triangles) != len(meshes[(1, 1)].triangles)


def test_deterministic_and_nodata_filled():
    z = _big_dem(seed=2)
    dem = _tile_dem(z, 0, 1)
    b = _tile_bounds(0, 1)
    m1 = terrain_mesh(dem, b, grid_step_m=1.0)
    m2 = terrain_mesh(dem, b, grid_step_m=1.0)
    assert np.array_equal(m1.vertices, m2.vertices) and np.array_equal(m1.triangles, m2.triangles)
    bad = dem.data.copy()
    bad[0, 50:60, 50:60] = -9999
    holed = GeoRaster(bad, dem.transform, dem.crs, nodata=-9999)
    m3 = terrain_mesh(holed, b, grid_step_m=1.0)
    assert np.isfinite(m3.vertices).all()
    assert m3.vertices[:, 2].min() > 200  # the -9999 hole was filled from neighbours


def test_invalid_inputs_raise_clear_errors():
    dem = GeoRaster(np.zeros((1, 10, 10), np.float32), Affine(1, 0, 0, 0, -1, 10), None)
    with pytest.raises(ConfigError):
        terrain_mesh(dem, (0, 0, 10, 10), cells=6)
    with pytest.raises(ConfigError):
        terrain_mesh(dem, (0, 0, 10, 10), max_error_m=-1)
    with pytest.raises(ConfigError):
        terrain_mesh(dem, (5, 5, 5, 10))
    nan = GeoRaster(np.full((1, 10, 10), np.nan, np.float32), dem.transform, None)
    with pytest.raises(InputError, match="no valid pixel"):
        terrain_mesh(nan)
    with pytest.raises(InputError):
        terrain_mesh(np.zeros((10, 10)))


def test_open3d_export_and_normals_point_up():
    z = _big_dem(seed=1)
    m = terrain_mesh(_tile_dem(z, 0, 0), _tile_bounds(0, 0), grid_step_m=2.0)
    n = m.vertex_normals()
    assert (n[:, 2] > 0.5).all()
    o3 = m.to_open3d(origin=(X0, Y1 - 128, 0.0))
    assert len(o3.triangles) == len(m.triangles)
    assert np.allclose(np.asarray(o3.vertices)[:, 0].min(), 0.0)


def test_serialisation_round_trip_is_exact():
    from farm_pipeline.scene.terrain import TerrainMesh

    z = _big_dem(seed=4)
    m = terrain_mesh(_tile_dem(z, 1, 1), _tile_bounds(1, 1), grid_step_m=1.0)
    data = m.to_bytes()
    assert data == m.to_bytes()  # deterministic bytes
    back = TerrainMesh.from_bytes(data)
    assert np.array_equal(back.vertices, m.vertices) and np.array_equal(back.triangles, m.triangles)
    assert np.array_equal(back.surface, m.surface) and back.bounds == m.bounds and back.max_error == m.max_error
    assert m.hillshade(64).shape == (64, 64, 3)
    with pytest.raises(InputError):
        TerrainMesh.from_bytes(b"garbage")


def test_cropped_edge_tile_matches_its_full_neighbour_with_nominal_cells():
    from farm_pipeline.scene.terrain import lattice_cells

    z = _big_dem(seed=9)
    full = _tile_bounds(0, 0)
    x0, y0, x1, y1 = _tile_bounds(1, 0)
    cropped = (x0, y0, x0 + 40.0, y1)  # a region-edge tile only 40 m wide
    n = lattice_cells(128.0, 1.0)
    a = terrain_mesh(_tile_dem(z, 0, 0), full, cells=n)
    b = terrain_mesh(_tile_dem(z, 1, 0), cropped, cells=n)
    assert np.array_equal(border_vertices(a, "east"), border_vertices(b, "west"))
    assert b.max_error <= b.tolerance
