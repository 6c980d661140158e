"""Terrain heightfield meshes of tiles (issue 6, the ground of the scene of paper sec. 3).

The paper places every crop, tree and road on a terrain (sec. 3, sec. 8: the scene is built
in Unreal Engine 5 on a landscape).  Here the terrain of one tile is a triangulated
heightfield built from the tile's elevation raster:

1. The DEM is sampled on a regular lattice of ``(N + 1) x (N + 1)`` points spanning the
   tile's core bounds exactly (``N`` a power of two).  Samples are bilinear in the DEM,
   with the fractional pixel position snapped to 1/4096 pixel, so two tiles that read the
   same source pixels give bit-identical heights at a shared point.
2. The lattice is simplified with a right-triangulated irregular network (RTIN, the
   restricted binary-triangle hierarchy of Evans, Kirkpatrick & Townsend 2001, "Right
   triangulated irregular networks", Algorithmica 30; error propagation as in
   Mapbox's *Martini*).  A triangle is split when the vertical error accumulated over its
   sub-hierarchy exceeds the tolerance.  Lattice points on the tile border get an infinite
   error, so **every border lattice point is a vertex**: the border of a tile depends only on
   the DEM along that edge, and the neighbour tile has exactly the same border vertices
   (no cracks, no T-junctions).
3. The real vertical error of the mesh against all lattice samples is measured after
   extraction; while it exceeds the tolerance the split threshold is lowered, so the
   returned mesh satisfies ``max |mesh - DEM samples| <= tolerance``.

:func:`terrain_height` evaluates the exact piecewise-linear surface of the mesh (not the
DEM) at arbitrary points, vectorised, so every placed object stands on the rendered ground.

Examples
--------
>>> import numpy as np
>>> from affine import Affine
>>> from farm_pipeline.core.geo import GeoRaster
>>> z = np.fromfunction(lambda r, c: 0.1 * c, (66, 66), dtype=np.float32)[None]
>>> dem = GeoRaster(z, Affine(1, 0, -1, 0, -1, 65), None)
>>> mesh = terrain_mesh(dem, bounds=(0, 0, 64, 64), grid_step_m=1.0, max_error_m=0.05)
>>> len(mesh.triangles) < 64 * 64 * 2      # a plane simplifies to a few triangles
True
>>> round(float(terrain_height(mesh, [10.25], [3.0])[0]), 6)   # 0.1 per pixel column
1.075
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy import ndimage

from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.core.geo import GeoRaster

__all__ = [
    "TERRAIN_VERSION",
    "TerrainMesh",
    "terrain_mesh",
    "terrain_height",
    "sample_dem",
    "lattice_coordinates",
    "border_vertices",
    "lattice_cells",
]

#: bumped whenever the meshes change for the same inputs (Dagster code_version)
TERRAIN_VERSION = "1"

#: fractional DEM pixel positions are snapped to multiples of 1 / _SNAP
_SNAP = 4096.0


@dataclass(frozen=True)
class TerrainMesh:
    """A simplified heightfield mesh of one tile, in world (CRS) coordinates.

    Attributes
    ----------
    vertices : ndarray, (V, 3) float64
        ``x, y`` in the CRS of the DEM, ``z`` elevation in metres.
    triangles : ndarray, (T, 3) int32
        Vertex indices, counter-clockwise seen from above (+z).
    lattice_ij : ndarray, (V, 2) int32
        Lattice column ``i`` (west to east) and row ``j`` (north to south) of each vertex.
    surface : ndarray, (N + 1, N + 1) float64
        Height of the *mesh* surface at every lattice point (row ``j``, column ``i``).
    cell_main_diagonal : ndarray, (N, N) bool
        True where the finest RTIN level splits lattice cell ``(j, i)`` along its main
        diagonal ``(i, j)-(i+1, j+1)``; every mesh edge follows these diagonals.
    bounds : tuple of float
        ``(x0, y0, x1, y1)`` covered by the mesh.
    crs : object
        CRS of ``vertices`` (copied from the DEM).
    tolerance : float
        Requested maximum vertical error (m).
    max_error : float
        Measured maximum ``|surface - DEM samples|`` over the lattice (m).
    """

    vertices: np.ndarray
    triangles: np.ndarray
    lattice_ij: np.ndarray
    surface: np.ndarray
    cell_main_diagonal: np.ndarray
    bounds: tuple[float, float, float, float]
    crs: object
    tolerance: float
    max_error: float

    @property
    def cells(self) -> int:
        """Lattice cells per side ``N``."""
        return int(self.surface.shape[0] - 1)

    def vertex_normals(self) -> np.ndarray:
        """Area-weighted unit vertex normals ``(V, 3)`` (world frame, +z up)."""
        v = self.vertices
        t = self.triangles
        fn = np.cross(v[t[:, 1]] - v[t[:, 0]], v[t[:, 2]] - v[t[:, 0]])
        n = np.zeros_like(v)
        for k in range(3):
            np.add.at(n, t[:, k], fn)
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
        return n

    def to_bytes(self) -> bytes:
        """Exact, deterministic serialisation (deflate-compressed ``.npz``) for the artifact store."""
        import io
        import json

        buf = io.BytesIO()
        meta = {"bounds": list(self.bounds), "crs": None if self.crs is None else str(
            self.crs.to_wkt() if hasattr(self.crs, "to_wkt") else self.crs),
            "tolerance": self.tolerance, "max_error": self.max_error, "version": TERRAIN_VERSION}
        np.savez_compressed(buf, vertices=self.vertices, triangles=self.triangles, lattice_ij=self.lattice_ij,
                            surface=self.surface, cell_main_diagonal=self.cell_main_diagonal,
                            meta=np.frombuffer(json.dumps(meta, sort_keys=True).encode(), dtype=np.uint8))
        return buf.getvalue()

    @classmethod
    def from_bytes(cls, data: bytes) -> "TerrainMesh":
        """Inverse of :meth:`to_bytes`."""
        import io
        import json

        try:
            z = np.load(io.BytesIO(bytes(data)), allow_pickle=False)
            meta = json.loads(z["meta"].tobytes().decode())
            return cls(z["vertices"], z["triangles"], z["lattice_ij"], z["surface"], z["cell_main_diagonal"],
                       tuple(meta["bounds"]), meta["crs"], float(meta["tolerance"]), float(meta["max_error"]))
        except (OSError, KeyError, ValueError) as e:
            raise InputError("terrain_mesh", f"not a serialised TerrainMesh ({e})") from None

    def hillshade(self, size: int = 256) -> np.ndarray:
        """A small shaded-relief RGB preview ``(size, size, 3)`` of the mesh surface."""
        import cv2

        z = cv2.resize(self.surface.astype(np.float32), (size, size), interpolation=cv2.INTER_AREA)
        x0, y0, x1, y1 = self.bounds
        gy, gx = np.gradient(z, (y1 - y0) / size, (x1 - x0) / size)
        shade = np.clip(0.6 + 0.4 * (-gx * 0.5 + gy * 0.5) / np.sqrt(1 + gx ** 2 + gy ** 2), 0, 1)
        zn = (z - z.min()) / max(float(np.ptp(z)), 1e-6)
        rgb = np.stack([0.45 + 0.4 * zn, 0.55 + 0.25 * zn, 0.35 + 0.2 * zn], -1) * shade[..., None]
        return np.clip(rgb * 255, 0, 255).astype(np.uint8)

    def to_open3d(self, origin: tuple[float, float, float] = (0.0, 0.0, 0.0)):
        """The mesh as an ``open3d.geometry.TriangleMesh`` (vertices minus ``origin``)."""
        import open3d as o3d

        m = o3d.geometry.TriangleMesh(
            o3d.utility.Vector3dVector(self.vertices - np.asarray(origin, dtype=np.float64)),
            o3d.utility.Vector3iVector(self.triangles.astype(np.int32)),
        )
        m.compute_vertex_normals()
        return m


# ----------------------------------------------------------------------------- sampling


def _filled_dem(dem: GeoRaster) -> np.ndarray:
    """Band 0 of ``dem`` as float64 with nodata / invalid / NaN pixels filled by the nearest valid one."""
    z = np.asarray(dem.data[0], dtype=np.float64)
    bad = ~np.isfinite(z)
    if dem.nodata is not None and np.isfinite(dem.nodata):
        bad |= z == dem.nodata
    if dem.valid is not None:
        bad |= ~np.asarray(dem.valid, dtype=bool)
    if bad.all():
        raise InputError("elevation_tile", "the elevation raster holds no valid pixel")
    if bad.any():
        idx = ndimage.distance_transform_edt(bad, return_distances=False, return_indices=True)
        z = z[idx[0], idx[1]]
    return z


def sample_dem(dem: GeoRaster, x, y, _filled: np.ndarray | None = None) -> np.ndarray:
    """Bilinear DEM heights at world points ``(x, y)`` (edge-clamped).

    Pixel values are taken at pixel centres.  The fractional pixel position is snapped to
    1/4096 pixel so the result depends only on the source pixels and the world position,
    not on the floating-point offset of the window the DEM was read from (neighbouring
    tiles agree bit for bit).  Invalid pixels are filled by their nearest valid neighbour.

    Parameters
    ----------
    dem : GeoRaster
        Elevation raster (band 0, metres).
    x, y : array_like
        World coordinates in the DEM's CRS.

    Returns
    -------
    ndarray of float64, shape of ``np.broadcast(x, y)``.
    """
    z = _filled_dem(dem) if _filled is None else _filled
    h, w = z.shape
    if h < 2 or w < 2:
        raise InputError("elevation_tile", f"the elevation raster must be at least 2x2 pixels, got {w}x{h}")
    inv = ~dem.transform
    x = np.asarray(x, dtype=np.float64)
    y = np.asarray(y, dtype=np.float64)
    col = inv.a * x + inv.b * y + inv.c - 0.5
    row = inv.d * x + inv.e * y + inv.f - 0.5
    col = np.clip(np.round(col * _SNAP) / _SNAP, 0.0, w - 1.0)
    row = np.clip(np.round(row * _SNAP) / _SNAP, 0.0, h - 1.0)
    c0 = np.minimum(np.floor(col).astype(np.int64), w - 2)
    r0 = np.minimum(np.floor(row).astype(np.int64), h - 2)
    fx = col - c0
    fy = row - r0
    top = (1.0 - fx) * z[r0, c0] + fx * z[r0, c0 + 1]
    bot = (1.0 - fx) * z[r0 + 1, c0] + fx * z[r0 + 1, c0 + 1]
    return (1.0 - fy) * top + fy * bot


def lattice_coordinates(bounds, cells: int) -> tuple[np.ndarray, np.ndarray]:
    """World coordinates of the lattice columns (``x_i``, west to east) and rows (``y_j``, north to south).

    ``x_i = x0 (N - i) / N + x1 i / N`` so the end points are exactly ``x0`` and ``x1``; two
    tiles sharing an edge compute identical coordinates along it.
    """
    x0, y0, x1, y1 = (float(b) for b in bounds)
    k = np.arange(cells + 1, dtype=np.float64)
    xs = x0 * ((cells - k) / cells) + x1 * (k / cells)
    ys = y1 * ((cells - k) / cells) + y0 * (k / cells)
    return xs, ys


# ----------------------------------------------------------------------------- RTIN hierarchy


@dataclass(frozen=True)
class _Levels:
    n: int
    # per level: flat lattice indices of a, b (hypotenuse), m (its midpoint), and the
    # midpoints of the children's hypotenuses (a+c)/2, (b+c)/2
    ia: tuple
    ib: tuple
    im: tuple
    ilc: tuple
    irc: tuple
    main_diag: np.ndarray


@lru_cache(maxsize=4)
def _rtin_levels(n: int) -> _Levels:
    """The full binary right-triangle hierarchy on an ``(n+1)^2`` lattice (n a power of two)."""
    s = n + 1
    a = np.array([[0, 0], [n, n]], dtype=np.int32)
    b = np.array([[n, n], [0, 0]], dtype=np.int32)
    c = np.array([[n, 0], [0, n]], dtype=np.int32)
    nlev = 2 * int(round(math.log2(n)))
    ia, ib, im, ilc, irc = [], [], [], [], []
    main = np.zeros((n, n), dtype=bool)
    for lev in range(nlev):
        m = (a + b) // 2
        lc = (a + c) // 2
        rc = (b + c) // 2
        flat = lambda p: (p[:, 1].astype(np.int64) * s + p[:, 0])  # noqa: E731
        ia.append(flat(a)), ib.append(flat(b)), im.append(flat(m))
        ilc.append(flat(lc)), irc.append(flat(rc))
        if lev == nlev - 1:
            # legs a-c and b-c of the last hierarchical level are the unit cells' diagonals
            for p, q in ((a, c), (b, c)):
                ci = np.minimum(p[:, 0], q[:, 0])
                cj = np.minimum(p[:, 1], q[:, 1])
                is_main = (q[:, 0] - p[:, 0]) * (q[:, 1] - p[:, 1]) > 0
                main[cj, ci] = is_main
            break
        a, b, c = np.concatenate([c, b]), np.concatenate([a, c]), np.concatenate([m, m])
    for arr in (*ia, *ib, *im, *ilc, *irc, main):
        arr.setflags(write=False)
    return _Levels(n, tuple(ia), tuple(ib), tuple(im), tuple(ilc), tuple(irc), main)


def _hierarchy_errors(h: np.ndarray, lv: _Levels) -> np.ndarray:
    """Vertical error of every lattice point accumulated over its sub-hierarchy (Martini rule)."""
    n = lv.n
    flat_h = h.ravel()
    err = np.zeros_like(flat_h)
    border = np.zeros((n + 1, n + 1), dtype=bool)
    border[0, :] = border[-1, :] = border[:, 0] = border[:, -1] = True
    err[border.ravel()] = np.inf
    last = len(lv.im) - 1
    for lev in range(last, -1, -1):
        ia, ib, im = lv.ia[lev], lv.ib[lev], lv.im[lev]
        e = np.abs(0.5 * (flat_h[ia] + flat_h[ib]) - flat_h[im])
        if lev < last:
            e = np.maximum(e, np.maximum(err[lv.ilc[lev]], err[lv.irc[lev]]))
        np.maximum.at(err, im, e)
    return err


def _extract(err: np.ndarray, n: int, threshold: float) -> np.ndarray:
    """Top-down RTIN extraction: triangles ``(T, 3, 2)`` of lattice (i, j) coordinates."""
    s = n + 1
    a = np.array([[0, 0], [n, n]], dtype=np.int32)
    b = np.array([[n, n], [0, 0]], dtype=np.int32)
    c = np.array([[n, 0], [0, n]], dtype=np.int32)
    nlev = 2 * int(round(math.log2(n)))
    out = []
    for lev in range(nlev + 1):
        if len(a) == 0:
            break
        if lev == nlev:
            out.append(np.stack([a, b, c], axis=1))
            break
        m = (a + b) // 2
        split = err[m[:, 1].astype(np.int64) * s + m[:, 0]] > threshold
        keep = ~split
        if keep.any():
            out.append(np.stack([a[keep], b[keep], c[keep]], axis=1))
        a, b, c, m = a[split], b[split], c[split], m[split]
        a, b, c = np.concatenate([c, b]), np.concatenate([a, c]), np.concatenate([m, m])
    return np.concatenate(out, axis=0)


def _rasterise_surface(tris: np.ndarray, h: np.ndarray, n: int) -> np.ndarray:
    """Heights of the piecewise-linear mesh surface at every lattice point."""
    surf = np.full((n + 1, n + 1), np.nan)
    lo = tris.min(axis=1)
    ext = tris.max(axis=1) - lo
    key = ext[:, 0].astype(np.int64) * (n + 1) + ext[:, 1]
    for k in np.unique(key):
        sel = np.flatnonzero(key == k)
        ex, ey = int(ext[sel[0], 0]), int(ext[sel[0], 1])
        gx, gy = np.meshgrid(np.arange(ex + 1), np.arange(ey + 1))
        gx, gy = gx.ravel(), gy.ravel()
        step = max(1, 4_000_000 // len(gx))
        for s0 in range(0, len(sel), step):
            ss = sel[s0 : s0 + step]
            t = tris[ss].astype(np.int64)
            px = lo[ss, 0:1].astype(np.int64) + gx[None, :]
            py = lo[ss, 1:2].astype(np.int64) + gy[None, :]
            ax, ay = t[:, 0, 0:1], t[:, 0, 1:2]
            bx, by = t[:, 1, 0:1], t[:, 1, 1:2]
            cx, cy = t[:, 2, 0:1], t[:, 2, 1:2]
            det = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
            wb = ((px - ax) * (cy - ay) - (cx - ax) * (py - ay)) / det
            wc = ((bx - ax) * (py - ay) - (px - ax) * (by - ay)) / det
            wa = 1.0 - wb - wc
            inside = (wa >= -1e-9) & (wb >= -1e-9) & (wc >= -1e-9)
            za = h[ay, ax]
            zb = h[by, bx]
            zc = h[cy, cx]
            z = wa * za + wb * zb + wc * zc
            surf[py[inside], px[inside]] = z[inside]
    return surf


# ----------------------------------------------------------------------------- public API


def lattice_cells(side_m: float, grid_step_m: float) -> int:
    """Cells per side ``N = 2^k``, the smallest giving a spacing ``<= grid_step_m`` over ``side_m``.

    Pass the region's *nominal* tile size so every tile, including the cropped tiles on the
    region's edge, has the same ``N`` and neighbours share their border vertices.
    """
    if not (side_m > 0 and grid_step_m > 0):
        raise ConfigError("grid_step_m", f"side and step must be > 0, got {side_m}, {grid_step_m}")
    return 1 << max(1, int(math.ceil(math.log2(side_m / grid_step_m - 1e-9))))


def terrain_mesh(
    dem: GeoRaster,
    bounds: tuple[float, float, float, float] | None = None,
    *,
    grid_step_m: float | None = None,
    cells: int | None = None,
    max_error_m: float = 0.15,
) -> TerrainMesh:
    """Simplified, crack-free heightfield mesh of a tile (RTIN with a full-resolution border).

    Parameters
    ----------
    dem : GeoRaster
        Elevation raster (band 0, metres) covering ``bounds``; a halo of at least one DEM
        pixel around ``bounds`` makes border heights identical between neighbours (without
        it, edge pixels are clamped).
    bounds : tuple, optional
        ``(x0, y0, x1, y1)`` the mesh covers exactly (the tile's core bounds).  Default: the
        DEM's bounds.
    grid_step_m : float, optional
        Desired lattice spacing; the lattice has ``N = 2^k`` cells per side with ``k`` the
        smallest giving a spacing ``<= grid_step_m``.  Default: the DEM pixel size.
    cells : int, optional
        Lattice cells per side (a power of two); overrides ``grid_step_m``.  Neighbouring
        tiles must use the same ``N`` along their shared edge (true for equal-size tiles).
    max_error_m : float
        Maximum vertical error of the mesh against the lattice samples (m).

    Returns
    -------
    TerrainMesh

    Raises
    ------
    InputError
        If the DEM is not usable (no valid pixel, smaller than 2x2).
    ConfigError
        If a parameter is out of range.
    """
    if not isinstance(dem, GeoRaster):
        raise InputError("elevation_tile", f"expected a GeoRaster, got {type(dem).__name__}")
    if not (max_error_m >= 0 and np.isfinite(max_error_m)):
        raise ConfigError("max_error_m", f"must be a finite value >= 0, got {max_error_m}")
    if bounds is None:
        bounds = dem.bounds
    x0, y0, x1, y1 = (float(v) for v in bounds)
    if not (x1 > x0 and y1 > y0):
        raise ConfigError("bounds", f"empty bounds {bounds}")
    if cells is None:
        step = float(grid_step_m) if grid_step_m is not None else dem.pixel_size
        if not step > 0:
            raise ConfigError("grid_step_m", f"must be > 0, got {grid_step_m}")
        cells = lattice_cells(max(x1 - x0, y1 - y0), step)
    cells = int(cells)
    if cells < 2 or cells & (cells - 1) or cells > 4096:
        raise ConfigError("cells", f"must be a power of two in [2, 4096], got {cells}")
    filled = _filled_dem(dem)
    xs, ys = lattice_coordinates((x0, y0, x1, y1), cells)
    gx, gy = np.meshgrid(xs, ys)
    h = sample_dem(dem, gx, gy, _filled=filled)

    lv = _rtin_levels(cells)
    err = _hierarchy_errors(h, lv)
    threshold = float(max_error_m)
    for _ in range(12):
        tris = _extract(err, cells, threshold)
        surf = _rasterise_surface(tris, h, cells)
        max_err = float(np.nanmax(np.abs(surf - h)))
        if max_err <= max_error_m or threshold == 0.0:
            break
        threshold = 0.0 if threshold < max_error_m / 64 else threshold * 0.5
    # vertices
    s = cells + 1
    flat = tris[..., 1].astype(np.int64) * s + tris[..., 0]
    used, inv = np.unique(flat.ravel(), return_inverse=True)
    tri_idx = inv.reshape(-1, 3).astype(np.int32)
    vi = (used % s).astype(np.int32)
    vj = (used // s).astype(np.int32)
    verts = np.column_stack([xs[vi], ys[vj], h[vj, vi]])
    # counter-clockwise seen from above in world coordinates
    p = verts[tri_idx]
    area = (p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1]) - (p[:, 2, 0] - p[:, 0, 0]) * (p[:, 1, 1] - p[:, 0, 1])
    flip = area < 0
    tri_idx[flip] = tri_idx[flip][:, [0, 2, 1]]
    # deterministic triangle order (sorted by first vertex, then the others)
    order = np.lexsort((tri_idx[:, 2], tri_idx[:, 1], tri_idx[:, 0]))
    tri_idx = np.ascontiguousarray(tri_idx[order])
    return TerrainMesh(
        vertices=verts,
        triangles=tri_idx,
        lattice_ij=np.column_stack([vi, vj]),
        surface=surf,
        cell_main_diagonal=lv.main_diag,
        bounds=(x0, y0, x1, y1),
        crs=dem.crs,
        tolerance=float(max_error_m),
        max_error=max_err,
    )


def terrain_height(terrain, x, y) -> np.ndarray:
    """Ground height at world points, vectorised.

    Parameters
    ----------
    terrain : TerrainMesh or GeoRaster
        A mesh (exact piecewise-linear surface of its triangles) or an elevation raster
        (bilinear, see :func:`sample_dem`).
    x, y : array_like
        World coordinates; points outside the mesh are clamped to its border.

    Returns
    -------
    ndarray of float64
    """
    if isinstance(terrain, GeoRaster):
        return sample_dem(terrain, x, y)
    if not isinstance(terrain, TerrainMesh):
        raise InputError("terrain", f"expected a TerrainMesh or GeoRaster, got {type(terrain).__name__}")
    x = np.asarray(x, dtype=np.float64)
    y = np.asarray(y, dtype=np.float64)
    x0, y0, x1, y1 = terrain.bounds
    n = terrain.cells
    u = np.clip((x - x0) / (x1 - x0) * n, 0.0, n)
    v = np.clip((y1 - y) / (y1 - y0) * n, 0.0, n)
    i = np.minimum(np.floor(u).astype(np.int64), n - 1)
    j = np.minimum(np.floor(v).astype(np.int64), n - 1)
    fu = u - i
    fv = v - j
    zs = terrain.surface
    z00 = zs[j, i]
    z10 = zs[j, i + 1]
    z01 = zs[j + 1, i]
    z11 = zs[j + 1, i + 1]
    main = terrain.cell_main_diagonal[j, i]
    upper = fu >= fv  # main diagonal: triangle (i,j),(i+1,j),(i+1,j+1)
    z_main = np.where(upper, z00 + fu * (z10 - z00) + fv * (z11 - z10), z00 + fv * (z01 - z00) + fu * (z11 - z01))
    lower = fu + fv <= 1.0  # anti diagonal: triangle (i,j),(i+1,j),(i,j+1)
    z_anti = np.where(
        lower,
        z00 + fu * (z10 - z00) + fv * (z01 - z00),
        z11 + (1.0 - fu) * (z01 - z11) + (1.0 - fv) * (z10 - z11),
    )
    return np.where(main, z_main, z_anti)


def border_vertices(mesh: TerrainMesh, side: str) -> np.ndarray:
    """World coordinates ``(K, 3)`` of the mesh vertices on one border, sorted along it.

    ``side`` is one of ``"west", "east", "north", "south"``.
    """
    n = mesh.cells
    i, j = mesh.lattice_ij[:, 0], mesh.lattice_ij[:, 1]
    sel = {"west": i == 0, "east": i == n, "north": j == 0, "south": j == n}.get(side)
    if sel is None:
        raise ConfigError("side", f"must be west/east/north/south, got {side!r}")
    v = mesh.vertices[sel]
    key = v[:, 1] if side in ("west", "east") else v[:, 0]
    return v[np.argsort(key, kind="stable")]
