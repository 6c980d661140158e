"""Procedural synthetic farm scenes with exact ground truth.

The generator builds a plausible top-down farm image (RGB + NIR at a given ground
sampling distance) together with the truth every stage of the pipeline is evaluated
against: field polygons with crop type, row kind, row direction and row spacing
(paper sec. 5.1-5.3), per-pixel row direction and vitality (sec. 5.2.1, 5.3), tree
points with crown radius and height in clustered and linear tree regions (sec. 6.1),
road centrelines with widths and T/X junctions (sec. 6.2), grassland (sec. 6.3) and a
smooth DEM (sec. 7).

Layout (all in *local* metres, x east, y **down** = image rows, origin at the
north-west corner of the scene):

1. road network: a straight west-east road, a straight north-south road crossing it
   (X junction), a straight road starting on the north-south road (T junction) and a
   curved (cubic Bezier) road ending on the west-east road (T junction);
2. a meandering stream with a riparian tree belt and a winding grassed waterway;
   blocks = scene minus road corridors and these strips, recursively split into
   parcels by straight or wavy cuts; parcels become fields (with grass margins),
   woodlots or pasture;
3. tree lines along some roads and field edges (spacing ``h`` = 6-10 m with gaps,
   sec. 6.1) and clustered trees with gaps in woodlots;
4. per-field row geometry: rows are level sets of a phase function ``phi`` (metres):
   straight rows ``phi = n . p``; contour rows ``phi = v + a sin(2 pi u / L) + k u^2/2``
   in a frame aligned with the DEM contour at the field centre; boundary-following rows
   ``phi = distance to the field boundary`` (paper sec. 5.2.2, the boundary rule).
   The true row direction is the tangent of the level set, i.e. perpendicular to
   ``grad phi`` (radians, image space, from +col towards +row, mod pi);
5. rendering: crop rows as a smooth stripe profile of canopy over soil with the
   crop's palette and the field's vitality (smooth noise: healthier / weaker
   patches), tree crowns as shaded domes with cast shadows, asphalt and gravel roads and
   earth tracks (brown, rutted, a grass strip between the ruts) with soft edges and wheel tracks, mottled grass, and DEM hill shading.

Every random draw comes from :func:`farm_pipeline.core.seeding.rng` keyed by
``(seed, "synth", <part>, <object id>)``, so a scene is a pure function of its
arguments and the files written by :func:`write_synthetic_region` are byte-identical
for the same arguments.
"""

from __future__ import annotations

import math
import numbers
import re
from dataclasses import dataclass
from pathlib import Path

import cv2
import geopandas as gpd
import numpy as np
import rasterio
import rasterio.features
import shapely
import shapely.ops
from scipy import ndimage
import yaml
from affine import Affine
from rasterio.crs import CRS
from shapely import affinity
from shapely.geometry import LineString, Point, Polygon, box
from shapely.ops import unary_union

from farm_pipeline.core.atomic import atomic_path, write_text_atomic
from farm_pipeline.core.croptable import builtin_crop_table
from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.core.geo import GeoRaster
from farm_pipeline.core.seeding import rng
from farm_pipeline.environment.water import SHORE_PERCENTILE, SHORE_RING_M, shore_level

__all__ = [
    "CLASS_GRASS",
    "CLASS_FIELD",
    "CLASS_TREE",
    "CLASS_ROAD",
    "CLASS_WATER",
    "CLASS_YARD",
    "CLASS_BUILDING",
    "CLASS_NAMES",
    "CROPS",
    "ROW_KINDS",
    "SUN_AZIMUTH_DEG",
    "SUN_ELEVATION_DEG",
    "SynthScene",
    "generate_farm",
    "write_synthetic_region",
]

CLASS_GRASS = 0
CLASS_FIELD = 1
CLASS_TREE = 2
CLASS_ROAD = 3
#: open water (ponds, a river, a ditch); only in scenes generated with ``water=True``
CLASS_WATER = 4
#: farmstead yard (gravel) and building footprints; only in scenes generated with ``farmstead=True``
CLASS_YARD = 5
CLASS_BUILDING = 6
CLASS_NAMES = {CLASS_GRASS: "grass", CLASS_FIELD: "field", CLASS_TREE: "tree", CLASS_ROAD: "road",
               CLASS_WATER: "water", CLASS_YARD: "yard", CLASS_BUILDING: "building"}

#: crops the generator draws: those of the crop registry with a ``synth:`` style (registry order)
CROPS = tuple(n for n, p in builtin_crop_table().items() if p.synth)
ROW_KINDS = ("straight", "contour", "boundary")
#: crops with living canopy (they get a vitality map, paper Fig. 4)
LIVING_CROPS = tuple(n for n in CROPS if builtin_crop_table()[n].has_plants and builtin_crop_table()[n].vitality)

#: Sun position used for shading and shadows (morning, from the south-east).
SUN_AZIMUTH_DEG = 135.0
SUN_ELEVATION_DEG = 50.0

# Crop appearance (the registry's ``synth:``): visible row spacing (m), canopy cover range,
# colours (RGB), NIR. Row spacings are "visible" spacings: at 0.5 m pixels rows closer than
# 3 px cannot be resolved, so the generator uses max(spacing, 3 * pixel_size).
_CROP_STYLE = {n: builtin_crop_table()[n].synth for n in CROPS}

#: region names as farm_pipeline.core.config.NAME_RE accepts them (tile keys are built from them)
_REGION_NAME_RE = re.compile(r"^[a-z0-9](?:[a-z0-9-]|_(?!_))*$")

_GRASS_RGB = np.array([98, 118, 70], np.float32)
_GRASS_DRY_RGB = np.array([146, 142, 94], np.float32)
_WOOD_GROUND_RGB = np.array([70, 86, 52], np.float32)
_GRAVEL_RGB = np.array([172, 164, 150], np.float32)
_ASPHALT_RGB = np.array([98, 98, 102], np.float32)
_EARTH_RGB = np.array([190, 160, 122], np.float32)
#: truth ``surface`` of the synthetic roads -> the pipeline's classes (farm_pipeline.environment.roads.SURFACES)
SURFACE_CLASS = {"asphalt": "paved", "gravel": "gravel", "earth": "earth"}


@dataclass
class SynthScene:
    """A generated farm scene and its ground truth.

    Attributes
    ----------
    rgb : ndarray, uint8, (H, W, 3)
        Top-down colour image.
    nir : ndarray, uint8, (H, W)
        Near-infrared band (vegetation bright).
    dem : ndarray, float32, (H, W)
        Elevation in metres (smooth, 20-40 m relief).
    transform : Affine
        Pixel-corner transform to ``crs`` (north-up).
    crs : CRS
        Projected metric CRS of ``transform`` and of every GeoDataFrame.
    pixel_size : float
        Ground sampling distance in metres.
    class_map : ndarray, uint8, (H, W)
        ``CLASS_GRASS`` / ``CLASS_FIELD`` / ``CLASS_TREE`` / ``CLASS_ROAD``. Tree pixels
        are the tree regions (woodlots including their gaps, and tree-line crowns).
    field_id_map : ndarray, int32, (H, W)
        Field id of each field pixel, 0 elsewhere.
    row_angle : ndarray, float32, (H, W)
        True row direction (radians, image space, from +col towards +row, mod pi);
        NaN outside fields.
    vitality : ndarray, float32, (H, W)
        Crop vitality in [0, 1] on fields with living crops, 0 elsewhere.
    fields, trees, tree_regions, roads, junctions : GeoDataFrame
        Vector truth in ``crs`` (see docs/CONTRACTS.md "Synthetic farms").
    tree_canopy : ndarray, bool, (H, W)
        Pixels covered by a tree crown (extra).
    canopy_height : ndarray, float32, (H, W)
        Height of the crown surface above ground in metres, 0 off crowns (extra).
    row_phase : ndarray, float32, (H, W)
        Row phase ``phi / spacing`` (rows at integer values), NaN outside fields (extra).
    seed : int
        Seed the scene was generated from.
    water : GeoDataFrame or None
        Water truth (scenes generated with ``water=True``): ``water_id, kind`` (pond /
        river / ditch), ``surface_m`` (the flat water level: the 5th percentile of the DEM
        on a 1 m shore ring, the DEM inside being hydro-flattened to it as in lidar DEMs),
        ``area_m2, geometry``. ``None`` for dry scenes. Water pixels are
        ``class_map == CLASS_WATER`` (a road over water is a bridge and stays road).
    farmsteads : GeoDataFrame or None
        Farmstead truth (scenes generated with ``farmstead=True``,
        :mod:`farm_pipeline.synth.farmstead`): one ``kind == "yard"`` row and one row per
        building (house / barn / shed / bin) with ``shape`` (gable / round), ``eave_m``,
        ``height_m``, ``area_m2``, roof colour ``red, green, blue``. Yard pixels are
        ``class_map == CLASS_YARD``, building footprints ``CLASS_BUILDING``.
    """

    rgb: np.ndarray
    nir: np.ndarray
    dem: np.ndarray
    transform: Affine
    crs: CRS
    pixel_size: float
    class_map: np.ndarray
    field_id_map: np.ndarray
    row_angle: np.ndarray
    vitality: np.ndarray
    fields: gpd.GeoDataFrame
    trees: gpd.GeoDataFrame
    tree_regions: gpd.GeoDataFrame
    roads: gpd.GeoDataFrame
    junctions: gpd.GeoDataFrame
    tree_canopy: np.ndarray
    canopy_height: np.ndarray
    row_phase: np.ndarray
    seed: int = 0
    water: gpd.GeoDataFrame | None = None
    farmsteads: gpd.GeoDataFrame | None = None

    @property
    def shape(self) -> tuple[int, int]:
        return self.class_map.shape

    def image_raster(self) -> GeoRaster:
        """The image as a :class:`~farm_pipeline.core.geo.GeoRaster` (bands red, green, blue, nir)."""
        data = np.concatenate([np.moveaxis(self.rgb, -1, 0), self.nir[None]], axis=0)
        return GeoRaster(data=data, transform=self.transform, crs=self.crs, nodata=None,
                         band_names=("red", "green", "blue", "nir"), valid=np.ones(self.shape, bool))

    def dem_raster(self) -> GeoRaster:
        """The DEM as a one-band float32 :class:`~farm_pipeline.core.geo.GeoRaster` (metres)."""
        return GeoRaster(data=self.dem[None], transform=self.transform, crs=self.crs, nodata=None,
                         band_names=("elevation",), valid=np.ones(self.shape, bool))

    @property
    def local_to_crs(self) -> list[float]:
        """shapely affine matrix mapping local metres (x east, y down) to CRS."""
        return [1.0, 0.0, 0.0, -1.0, float(self.transform.c), float(self.transform.f)]


# =================================================================================
# small helpers


def _det(fn):
    """Wrap a numpy transcendental so it is evaluated in float64.

    numpy's float32 SIMD kernels (sin, cos, exp, arctan2, ...) may round the last bit
    differently in vector and scalar code paths, and which elements take which path
    depends on memory alignment; evaluating in float64 and rounding to float32 makes
    the written files byte-identical run to run.
    """

    def wrapped(*args):
        arrs = [np.asarray(a) for a in args]
        out = fn(*[a.astype(np.float64) if a.dtype == np.float32 else a for a in arrs])
        if any(a.dtype == np.float32 for a in arrs):
            return out.astype(np.float32)
        return out

    wrapped.__name__ = "_" + fn.__name__
    return wrapped


_cos, _sin, _exp, _arctan, _arctan2 = (_det(f) for f in (np.cos, np.sin, np.exp, np.arctan, np.arctan2))


def _noise(r: np.random.Generator, shape: tuple[int, int], scale_px: float) -> np.ndarray:
    """Smooth value noise (zero mean, unit std) with feature size ``scale_px`` pixels."""
    H, W = shape
    if scale_px <= 1.0:
        return r.standard_normal((H, W)).astype(np.float32)
    gh = int(math.ceil(H / scale_px)) + 4
    gw = int(math.ceil(W / scale_px)) + 4
    g = r.standard_normal((gh, gw)).astype(np.float32)
    up = cv2.resize(g, (int(round(gw * scale_px)), int(round(gh * scale_px))), interpolation=cv2.INTER_CUBIC)
    o = int(round(1.5 * scale_px))
    out = up[o:o + H, o:o + W]
    if out.shape != (H, W):  # rounding at tiny sizes
        out = cv2.resize(up, (W, H), interpolation=cv2.INTER_LINEAR)
    out = out - out.mean()
    sd = float(out.std())
    return (out / sd if sd > 1e-6 else out).astype(np.float32)


def _fbm(r: np.random.Generator, shape, scale_px: float, octaves: int = 3, gain: float = 0.5) -> np.ndarray:
    """Fractal sum of :func:`_noise` octaves (unit std)."""
    out = np.zeros(shape, np.float32)
    amp, s = 1.0, scale_px
    for _ in range(octaves):
        out += amp * _noise(r, shape, s)
        amp *= gain
        s /= 2.0
    sd = float(out.std())
    return out / sd if sd > 1e-6 else out


def _sun_vector() -> np.ndarray:
    """Unit vector towards the sun in (col, row, up) coordinates."""
    az = math.radians(SUN_AZIMUTH_DEG)
    el = math.radians(SUN_ELEVATION_DEG)
    # azimuth clockwise from north; +col = east, +row = south
    return np.array([math.sin(az) * math.cos(el), -math.cos(az) * math.cos(el), math.sin(el)])


def _lambert(dzdc: np.ndarray, dzdr: np.ndarray) -> np.ndarray:
    """Lambert shading of a height field, normalised so flat ground = 1."""
    s = _sun_vector()
    n = np.sqrt(dzdc * dzdc + dzdr * dzdr + 1.0)
    lam = (-dzdc * s[0] - dzdr * s[1] + s[2]) / n
    return (lam / s[2]).astype(np.float32)


def _polys(geom) -> list[Polygon]:
    """The non-empty polygons of a (multi)polygon / collection."""
    if geom is None or geom.is_empty:
        return []
    if isinstance(geom, Polygon):
        return [geom]
    out = []
    for g in getattr(geom, "geoms", []):
        out.extend(_polys(g))
    return out


def _largest(geom) -> Polygon | None:
    ps = _polys(geom)
    return max(ps, key=lambda p: p.area) if ps else None


def _bezier(p0, p1, p2, p3, n=64) -> np.ndarray:
    t = np.linspace(0.0, 1.0, n)[:, None]
    p0, p1, p2, p3 = (np.asarray(p, float) for p in (p0, p1, p2, p3))
    return (1 - t) ** 3 * p0 + 3 * (1 - t) ** 2 * t * p1 + 3 * (1 - t) * t ** 2 * p2 + t ** 3 * p3


def _halfplane_cut(poly: Polygon, centre, direction, amplitude, wavelength, phase):
    """Split ``poly`` by a (possibly wavy) line through ``centre`` along ``direction``."""
    ux, uy = direction
    nx, ny = -uy, ux
    R = 4.0 * math.sqrt(poly.area) + 4.0 * poly.length
    t = np.linspace(-R, R, 257)
    off = amplitude * _sin(2 * np.pi * t / wavelength + phase) if amplitude > 0 else 0.0 * t
    xs = centre[0] + t * ux + off * nx
    ys = centre[1] + t * uy + off * ny
    side = Polygon(list(zip(xs, ys)) + [(xs[-1] + R * nx, ys[-1] + R * ny), (xs[0] + R * nx, ys[0] + R * ny)])
    if not side.is_valid:
        side = side.buffer(0)
    return poly.intersection(side), poly.difference(side)


def _long_axis(poly: Polygon) -> tuple[np.ndarray, float, float]:
    """Unit long-axis direction of the minimum rotated rectangle, its length and width."""
    rect = poly.minimum_rotated_rectangle
    c = np.asarray(rect.exterior.coords)[:4]
    e1, e2 = c[1] - c[0], c[2] - c[1]
    l1, l2 = np.hypot(*e1), np.hypot(*e2)
    if l1 >= l2:
        return e1 / max(l1, 1e-9), l1, l2
    return e2 / max(l2, 1e-9), l2, l1


def _bbox_slices(geom, px: float, H: int, W: int, pad: int = 2):
    x0, y0, x1, y1 = geom.bounds
    c0 = max(int(math.floor(x0 / px)) - pad, 0)
    r0 = max(int(math.floor(y0 / px)) - pad, 0)
    c1 = min(int(math.ceil(x1 / px)) + pad, W)
    r1 = min(int(math.ceil(y1 / px)) + pad, H)
    return slice(r0, r1), slice(c0, c1)


def _grid(rs: slice, cs: slice, px: float):
    """Local metre coordinates of the pixel centres of a window."""
    X = ((np.arange(cs.start, cs.stop, dtype=np.float32) + 0.5) * px)[None, :]
    Y = ((np.arange(rs.start, rs.stop, dtype=np.float32) + 0.5) * px)[:, None]
    return X, Y


# =================================================================================
# layout
# =================================================================================


def _make_dem(seed: int, H: int, W: int, px: float) -> np.ndarray:
    """Smooth DEM (metres): a few broad Gaussian hills/valleys plus low-frequency noise."""
    r = rng(seed, "synth", "dem")
    S = max(H, W) * px
    g = max(32, min(256, max(H, W) // 8))
    gy, gx = np.mgrid[0:g, 0:g].astype(np.float64)
    gx = (gx + 0.5) / g * W * px
    gy = (gy + 0.5) / g * H * px
    z = np.zeros((g, g))
    for _ in range(int(r.integers(4, 7))):
        cx, cy = r.uniform(-0.2 * S, 1.2 * S, 2)
        sig = r.uniform(0.18, 0.5) * S
        z += r.uniform(-1.0, 1.0) * _exp(-((gx - cx) ** 2 + (gy - cy) ** 2) / (2 * sig * sig))
    z += 0.15 * _noise(r, (g, g), g / 4.0)
    z = (z - z.min()) / max(z.max() - z.min(), 1e-9)
    relief = r.uniform(20.0, 40.0)
    base = r.uniform(180.0, 320.0)
    zz = cv2.resize((base + relief * z).astype(np.float32), (W, H), interpolation=cv2.INTER_CUBIC)
    return zz.astype(np.float32)


def _make_roads(seed: int, S: float):
    """Road centrelines (local metres) and their junctions.

    Returns a list of dicts ``road_id, width_m, surface, line`` and a list of
    ``(kind, Point)`` junctions.
    """
    r = rng(seed, "synth", "roads")
    ext = 0.1 * S
    # A: west-east, straight
    ya = r.uniform(0.30, 0.42) * S
    ta = math.radians(r.uniform(-6, 6))
    A = LineString([(-ext, ya - (0.5 * S + ext) * math.tan(ta)), (S + ext, ya + (0.5 * S + ext) * math.tan(ta))])
    # B: north-south, straight, crosses A (X junction)
    xb = r.uniform(0.55, 0.64) * S
    tb = math.radians(r.uniform(-5, 5))
    B = LineString([(xb - (0.5 * S + ext) * math.tan(tb), -ext), (xb + (0.5 * S + ext) * math.tan(tb), S + ext)])
    # C: starts on B (T junction) and runs east
    yc = r.uniform(0.68, 0.84) * S
    tc = math.radians(r.uniform(-8, 8))
    c_far = LineString([(-ext, yc - (0.5 * S + ext) * math.tan(tc)), (S + ext, yc + (0.5 * S + ext) * math.tan(tc))])
    pc = c_far.intersection(B)
    C = LineString([(pc.x, pc.y), c_far.coords[-1]])
    # D: curved road from the south edge ending on A (T junction)
    x0 = r.uniform(0.08, 0.22) * S
    x3 = r.uniform(0.22, 0.36) * S
    pa = LineString([(x3, -ext), (x3, S + ext)]).intersection(A)
    p0 = (x0, S + ext)
    p1 = (x0 + r.uniform(0.2, 0.3) * S, S - r.uniform(0.15, 0.3) * S)
    p2 = (x3 - r.uniform(0.14, 0.2) * S, pa.y + r.uniform(0.15, 0.25) * S)
    pts = _bezier(p0, p1, p2, (pa.x, pa.y), n=96)
    D = LineString(pts)
    roads = [
        dict(road_id=1, width_m=float(r.uniform(6.0, 8.0)), surface="asphalt", kind="straight", line=A),
        dict(road_id=2, width_m=float(r.uniform(5.0, 7.0)), surface="gravel", kind="straight", line=B),
        dict(road_id=3, width_m=float(r.uniform(4.0, 6.0)), surface="gravel", kind="straight", line=C),
        dict(road_id=4, width_m=float(r.uniform(4.0, 5.5)), surface="earth", kind="curved", line=D),
    ]
    # the eastern road is a gravel road or an earth track (own stream: the geometry draws stay)
    if rng(seed, "synth", "road_surface").uniform() < 0.5:
        roads[2]["surface"] = "earth"
    pab = A.intersection(B)
    junctions = [("X", Point(pab.x, pab.y)), ("T", Point(pc.x, pc.y)), ("T", Point(pa.x, pa.y))]
    return roads, junctions


def _strip(r: np.random.Generator, pts: np.ndarray, half_width: tuple[float, float], wiggle: float,
           wavelength: float) -> tuple[LineString, Polygon]:
    """A meandering centreline through ``pts`` (Bezier control points) and a strip of
    smoothly varying width around it."""
    c = _bezier(*pts, n=200)
    seg = np.diff(c, axis=0)
    s = np.r_[0.0, np.cumsum(np.hypot(*seg.T))]
    t = np.gradient(c, axis=0)
    t /= np.hypot(*t.T)[:, None]
    nrm = np.c_[-t[:, 1], t[:, 0]]
    c = c + nrm * (wiggle * np.sin(2 * np.pi * s / wavelength + r.uniform(0, 2 * np.pi)))[:, None]
    hw = r.uniform(*half_width) * (1.0 + 0.3 * np.sin(2 * np.pi * s / (0.7 * wavelength) + r.uniform(0, 6.3)))
    left = c + nrm * hw[:, None]
    right = c - nrm * hw[:, None]
    poly = Polygon(np.r_[left, right[::-1]]).buffer(0)
    return LineString(c), _largest(poly)


def _natural_strips(seed: int, S: float, roads: list) -> tuple[Polygon | None, Polygon | None]:
    """Riparian tree belt (east of the north-south road, crossing the eastern road) and a
    grassed waterway (west of it, south of the main road), both in local metres."""
    r = rng(seed, "synth", "streams")
    ext = 0.1 * S
    # belt: from the east edge, across road C, to the south edge
    y0 = r.uniform(0.48, 0.6) * S
    x3 = r.uniform(0.72, 0.92) * S
    pts = np.array([(S + ext, y0), (r.uniform(0.8, 0.95) * S, y0 + r.uniform(0.1, 0.2) * S),
                    (x3 + r.uniform(-0.1, 0.1) * S, r.uniform(0.75, 0.9) * S), (x3, S + ext)])
    _, belt = _strip(r, pts, (7.0, 13.0), r.uniform(6.0, 14.0), r.uniform(90.0, 160.0))
    # waterway: a narrow winding strip from the main road down towards the south
    A = roads[0]["line"]
    xa = r.uniform(0.36, 0.46) * S
    pa = LineString([(xa, -ext), (xa, S + ext)]).intersection(A)
    pts = np.array([(pa.x, pa.y), (xa + r.uniform(-0.05, 0.05) * S, pa.y + 0.15 * S),
                    (xa + r.uniform(-0.08, 0.02) * S, pa.y + 0.3 * S),
                    (xa + r.uniform(-0.1, 0.0) * S, pa.y + r.uniform(0.38, 0.5) * S)])
    _, waterway = _strip(r, pts, (3.0, 5.0), r.uniform(4.0, 10.0), r.uniform(70.0, 120.0))
    clip = box(0.0, 0.0, S, S)
    return (belt.intersection(clip) if belt is not None else None,
            waterway.intersection(clip) if waterway is not None else None)


def _split_parcels(seed: int, block: Polygon, block_id: int, target: float) -> list[Polygon]:
    """Recursively split a block into parcels (straight or wavy cuts across the long axis)."""
    out: list[Polygon] = []
    stack = [(block, 0, (block_id,))]
    while stack:
        poly, depth, key = stack.pop()
        r = rng(seed, "synth", "split", *key)
        if poly.area <= target * r.uniform(0.9, 1.8) or depth >= 7:
            out.append(poly)
            continue
        u, L, Wd = _long_axis(poly)
        c = np.asarray(poly.centroid.coords[0])
        proj = np.asarray(poly.exterior.coords) @ u
        lo, hi = proj.min(), proj.max()
        f = r.uniform(0.35, 0.65)
        centre = c + (lo + f * (hi - lo) - c @ u) * u
        cut_dir = np.array([-u[1], u[0]])
        # cuts are mostly exactly perpendicular, sometimes a bit skewed / wavy
        if r.random() < 0.25:
            ang = math.radians(r.uniform(-12, 12))
            cut_dir = np.array([cut_dir[0] * math.cos(ang) - cut_dir[1] * math.sin(ang),
                                cut_dir[0] * math.sin(ang) + cut_dir[1] * math.cos(ang)])
        amp = r.uniform(4.0, 0.06 * Wd + 5.0) if r.random() < 0.2 else 0.0
        wl = r.uniform(1.2, 2.5) * max(Wd, 20.0)
        a, b = _halfplane_cut(poly, centre, cut_dir, amp, wl, r.uniform(0, 2 * np.pi))
        pieces = _polys(a) + _polys(b)
        pieces = [p for p in pieces if p.area > 1.0]
        if len(pieces) < 2 or min(p.area for p in pieces) < 0.15 * target:
            out.append(poly)
            continue
        for i, p in enumerate(pieces):
            stack.append((p, depth + 1, key + (i,)))
    return out


def _blob(r: np.random.Generator, cx: float, cy: float, rx: float, ry: float, rot: float) -> Polygon:
    """An irregular closed blob (noisy ellipse)."""
    th = np.linspace(0, 2 * np.pi, 97)[:-1]
    rad = np.ones_like(th)
    for k in range(2, 6):
        rad += r.uniform(0.03, 0.12) / (k - 1) ** 0.5 * _sin(k * th + r.uniform(0, 2 * np.pi))
    x = rx * rad * _cos(th)
    y = ry * rad * _sin(th)
    cr, sr = math.cos(rot), math.sin(rot)
    return Polygon(np.c_[cx + cr * x - sr * y, cy + sr * x + cr * y]).buffer(0)


# =================================================================================
# trees
# =================================================================================


def _line_trees(r: np.random.Generator, line: LineString, spacing: tuple[float, float],
                radius: tuple[float, float], height: tuple[float, float], gap_p: float):
    """Trees along ``line`` at variable intervals ``h`` (paper sec. 6.1), with gaps."""
    out = []
    s = r.uniform(0.0, spacing[1])
    L = line.length
    while s < L:
        h = r.uniform(*spacing)
        if r.random() >= gap_p:
            p = line.interpolate(s)
            jit = r.normal(0.0, 0.4, 2)
            rad = float(r.uniform(*radius))
            out.append((p.x + jit[0], p.y + jit[1], rad, float(r.uniform(*height))))
        elif r.random() < 0.3:
            s += r.uniform(10.0, 30.0)  # longer gap
        s += h
    return out


def _cluster_trees(r: np.random.Generator, region: Polygon, px: float):
    """Clustered trees with gaps inside a woodlot polygon (jittered grid, noise-thinned)."""
    rmean = r.uniform(2.8, 4.0)
    cell = 1.55 * rmean
    x0, y0, x1, y1 = region.bounds
    gx = np.arange(x0 + cell / 2, x1, cell)
    gy = np.arange(y0 + cell / 2, y1, cell)
    if gx.size == 0 or gy.size == 0:
        return []
    X, Y = np.meshgrid(gx, gy)
    X = X + r.uniform(-0.35, 0.35, X.shape) * cell
    Y = Y + r.uniform(-0.35, 0.35, Y.shape) * cell
    # gaps: thin by smooth noise (clearings) plus random misses
    nz = _noise(r, X.shape, max(2.0, 25.0 / cell))
    keep = (nz > r.uniform(-1.0, -0.6)) & (r.random(X.shape) > 0.08)
    # mostly medium crowns, some big old trees
    rad = np.clip(np.where(r.random(X.shape) < 0.12, r.normal(4.5, 0.4, X.shape), r.normal(rmean, 0.6, X.shape)),
                  2.0, 5.0)
    hgt = np.clip(r.normal(16.0, 4.0, X.shape), 8.0, 28.0)
    X, Y, rad, hgt = X[keep], Y[keep], rad[keep], hgt[keep]
    if X.size == 0:
        return []
    # crowns must lie inside the region: test centres against the region shrunk by radius
    inner = [region.buffer(-rr) for rr in (2.0, 3.0, 4.0, 5.0)]
    ok = np.zeros(X.size, bool)
    pts = shapely.points(X, Y)
    for i, rr in enumerate((2.0, 3.0, 4.0, 5.0)):
        lo = rr - 1.0 if i else 0.0
        sel = (rad > lo) & (rad <= rr)
        if sel.any() and not inner[i].is_empty:
            ok[sel] = shapely.contains(inner[i], pts[sel])
    return [(float(a), float(b), float(c), float(d)) for a, b, c, d in zip(X[ok], Y[ok], rad[ok], hgt[ok])]


def _render_canopy(trees: list, H: int, W: int, px: float):
    """Crown surface height (m), per-pixel tree index and crown mask (max-composited domes)."""
    ch = np.zeros((H, W), np.float32)
    tid = np.full((H, W), -1, np.int32)
    for i, (x, y, rad, hgt) in enumerate(trees):
        rp = rad / px
        c, rr = x / px - 0.5, y / px - 0.5
        c0, c1 = max(int(c - rp) - 1, 0), min(int(c + rp) + 2, W)
        r0, r1 = max(int(rr - rp) - 1, 0), min(int(rr + rp) + 2, H)
        if c0 >= c1 or r0 >= r1:
            continue
        dc = np.arange(c0, c1, dtype=np.float32)[None, :] - c
        dr = np.arange(r0, r1, dtype=np.float32)[:, None] - rr
        d2 = (dc * dc + dr * dr) / (rp * rp)
        inside = d2 < 1.0
        # dome: ellipsoidal crown, its top at the tree height
        depth = min(rad * 1.2, hgt * 0.6)
        h = np.where(inside, hgt - depth + depth * np.sqrt(np.clip(1.0 - d2, 0.0, 1.0)), 0.0).astype(np.float32)
        sub = ch[r0:r1, c0:c1]
        win = h > sub
        sub[win] = h[win]
        tid[r0:r1, c0:c1][win] = i
    return ch, tid, ch > 0


def _cast_shadow(ch: np.ndarray, px: float) -> np.ndarray:
    """Soft shadow strength in [0, 1] cast by the crown surface ``ch`` (ray marching to the sun)."""
    H, W = ch.shape
    out = np.zeros((H, W), np.float32)
    if not (ch > 0).any():
        return out
    s = _sun_vector()
    d = s[:2] / np.hypot(s[0], s[1])
    tan_el = s[2] / np.hypot(s[0], s[1])
    rows = np.flatnonzero((ch > 0).any(1))
    cols = np.flatnonzero((ch > 0).any(0))
    K = int(math.ceil(float(ch.max()) / tan_el / px)) + 1
    r0 = max(rows[0] - K - 2, 0)
    r1 = min(rows[-1] + K + 3, H)
    c0 = max(cols[0] - K - 2, 0)
    c1 = min(cols[-1] + K + 3, W)
    sub = ch[r0:r1, c0:c1]
    h, w = sub.shape
    occ = np.full((h, w), -1e9, np.float32)
    pad = K + 2
    P = np.pad(sub, pad)
    last = None
    for k in range(1, K + 1):
        dx = int(round(k * d[0]))
        dy = int(round(k * d[1]))
        if (dx, dy) == last:
            continue
        last = (dx, dy)
        dist_m = math.hypot(dx, dy) * px
        shifted = P[pad + dy:pad + dy + h, pad + dx:pad + dx + w]
        np.maximum(occ, shifted - dist_m * tan_el, out=occ)
    out[r0:r1, c0:c1] = np.clip((occ - sub - 0.2) / 1.5, 0.0, 1.0)
    return out


# =================================================================================
# fields: row geometry and appearance
# =================================================================================


def _row_geometry(kind: str, m: np.ndarray, X: np.ndarray, Y: np.ndarray, px: float,
                  params: dict) -> tuple[np.ndarray, np.ndarray]:
    """Row phase ``phi`` (metres, rows are its level sets) and true row angle.

    straight: ``phi = -x sin(theta) + y cos(theta)`` (rows along theta).
    contour:  ``phi = v + a sin(2 pi u / L + p) + k u^2 / 2`` with ``(u, v)`` the frame
              of the DEM contour direction ``theta0`` at the field centre.
    boundary: ``phi`` = Euclidean distance to the field boundary (smoothed); rows are
              parallel to the (irregular) boundary (paper sec. 5.2.2, boundary rule).
    The angle is the level-set tangent, perpendicular to ``grad phi``, mod pi.
    """
    if kind == "straight":
        th = params["theta"]
        phi = -X * math.sin(th) + Y * math.cos(th)
        ang = np.full(m.shape, th % math.pi, np.float32)
        return np.broadcast_to(phi, m.shape).astype(np.float32), ang
    if kind == "contour":
        th = params["theta"]
        cx, cy = params["centre"]
        dx, dy = X - cx, Y - cy
        u = dx * math.cos(th) + dy * math.sin(th)
        v = -dx * math.sin(th) + dy * math.cos(th)
        a, L, p, k = params["amp"], params["wavelength"], params["phase"], params["curv"]
        phi = v + a * _sin(2 * np.pi * u / L + p) + 0.5 * k * u * u
        dphidu = a * 2 * np.pi / L * _cos(2 * np.pi * u / L + p) + k * u
        ang = np.mod(th + _arctan(-dphidu), np.pi)
        return np.broadcast_to(phi, m.shape).astype(np.float32), np.broadcast_to(ang, m.shape).astype(np.float32)
    if kind == "boundary":
        # exact EDT (scipy): cv2's precise distance transform is not bit-reproducible run to run
        dist = ndimage.distance_transform_edt(np.pad(m, 1)).astype(np.float32)[1:-1, 1:-1]
        phi = (dist - 0.5) * px
        phi = cv2.GaussianBlur(phi.astype(np.float32), (0, 0), 1.2)
        gr, gc = np.gradient(phi)
        ang = np.mod(_arctan2(gr, gc) + np.pi / 2, np.pi).astype(np.float32)
        return phi.astype(np.float32), ang
    raise ValueError(kind)


def _field_vitality(r: np.random.Generator, m: np.ndarray, X: np.ndarray, Y: np.ndarray, dem: np.ndarray,
                    px: float) -> np.ndarray:
    """Vitality in [0, 1] of one field (paper sec. 5.3: healthier / weaker patches).

    A field mean, smooth multi-scale noise, zero to three weak patches (noisy Gaussian
    dips: poor soil, waterlogging) or a healthier patch, and a gentle terrain term
    (hollows wetter and greener than crests).
    """
    shape = m.shape
    vit = r.uniform(0.45, 0.75) + r.uniform(0.08, 0.15) * (
        0.7 * _noise(r, shape, r.uniform(25.0, 60.0) / px) + 0.3 * _noise(r, shape, 8.0 / px))
    rr, cc = np.nonzero(m)
    for _ in range(int(r.integers(0, 4))):
        j = int(r.integers(rr.size))
        cx, cy = (cc[j] + 0.5) * px + X[0, 0] - 0.5 * px, (rr[j] + 0.5) * px + Y[0, 0] - 0.5 * px
        sig = float(np.clip(r.uniform(0.08, 0.2) * math.sqrt(rr.size) * px, 4.0, 30.0))
        d2 = ((X - cx) ** 2 + (Y - cy) ** 2) / (2 * sig * sig)
        shape_n = 1.0 + 0.35 * _noise(r, shape, sig / px / 2.0)
        sign = -1.0 if r.random() < 0.8 else 1.0
        vit = vit + sign * r.uniform(0.15, 0.35) * _exp(-d2 * shape_n.clip(0.3, None))
    h = dem[m]
    if h.size and float(np.ptp(h)) > 0.1:
        vit = vit + 0.1 * (float(h.mean()) - dem) / max(float(np.ptp(h)), 1.0)
    return np.clip(vit, 0.0, 1.0).astype(np.float32)


def _smoothstep(e0, e1, x):
    t = np.clip((x - e0) / (e1 - e0), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def _row_profile(t: np.ndarray, cover: np.ndarray, spacing_px: float, soft: float = 0.1) -> np.ndarray:
    """Band-limited canopy coverage across rows.

    A rectangular pulse of duty cycle ``cover`` per row period (rows at integer ``t``)
    as a truncated, Gaussian-tapered Fourier series ``cover + sum_k 2 sin(pi k cover) /
    (pi k) cos(2 pi k t)``, keeping only harmonics whose period is above 2.2 pixels so
    the sampled texture does not alias (aliasing would bias the apparent row angle).
    """
    K = max(1, min(4, int(spacing_px / 2.2)))
    out = np.array(cover, dtype=np.float32, copy=True) * np.ones_like(t, dtype=np.float32)
    for k in range(1, K + 1):
        a = 2.0 * _sin(np.pi * k * cover) / (np.pi * k) * math.exp(-((k * soft * np.pi) ** 2) / 2.0)
        out += (a * _cos(2.0 * np.pi * k * t)).astype(np.float32)
    return np.clip(out, 0.0, 1.0)


def _render_field(crop: str, phi: np.ndarray, ang: np.ndarray, vit: np.ndarray, spacing: float,
                  r: np.random.Generator, px: float, style_jitter: np.ndarray):
    """Colour (h, w, 3) float and NIR (h, w) of one field from its row phase and vitality."""
    st = _CROP_STYLE[crop]
    shape = phi.shape
    t = phi / spacing
    cos_t = _cos(2 * np.pi * t)
    sin_t = _sin(2 * np.pi * t)
    soil = np.asarray(st["soil"], np.float32) * style_jitter
    mott = 1.0 + 0.06 * _noise(r, shape, 12.0 / px) + 0.03 * _noise(r, shape, 3.0 / px)
    grain = _noise(r, shape, 1.4)
    # side lighting of the row ridges: the side facing the sun is brighter
    s = _sun_vector()
    nrm = np.stack([-_sin(ang), _cos(ang)])  # row normal (col, row)
    facing = nrm[0] * s[0] + nrm[1] * s[1]
    if crop in LIVING_CROPS:
        cover0 = r.uniform(*st["cover"])
        # healthier plants cover more of the row period; capped below canopy closure so
        # the rows stay visible (orientation truth must be measurable in the image)
        cover = np.clip(cover0 + 0.4 * (vit - 0.55), 0.15, 0.8)
        spx = spacing / px
        cov = _row_profile(t, cover, spx, soft=0.08 + 0.1 * (1.0 - st["contrast"]))
        cov = np.clip(cov + 0.08 * _noise(r, shape, 1.2 / px), 0.0, 1.0)
        cov = st["contrast"] * cov + (1.0 - st["contrast"]) * np.clip(cover + 0.05 * grain, 0, 1)
        healthy = np.asarray(st["healthy"], np.float32) * style_jitter
        weak = np.asarray(st["weak"], np.float32) * style_jitter
        v3 = vit[..., None]
        canopy = weak + (healthy - weak) * v3
        leaf = 1.0 + 0.07 * _noise(r, shape, 1.5 / px)[..., None] + 0.04 * grain[..., None]
        # (a product of two row-frequency terms has energy at 2x the row frequency:
        # only used where that is still below the Nyquist limit)
        light = 1.0 - (0.12 * st["contrast"] * (sin_t * facing) if spx >= 4.4 else 0.0 * sin_t)
        c3 = cov[..., None]
        rgb = soil[None, None, :] * mott[..., None] * (1.0 - c3) + canopy * leaf * light[..., None] * c3
        n0, n1 = st["nir"]
        nir = (n0 + (n1 - n0) * vit) * cov + 80.0 * mott * (1.0 - cov)
        if crop == "wheat":  # tramlines: paired wheel tracks every 18-24 m
            T = r.uniform(18.0, 24.0)
            ph = np.mod(phi - r.uniform(0, T), T)
            tw = max(0.4, 0.7 * px)
            track = _exp(-((ph - 0.0) / tw) ** 2) + _exp(-((ph - 1.9) / tw) ** 2)
            track = np.clip(track * 0.7, 0, 0.8)[..., None]
            rgb = rgb * (1 - track) + soil * 0.95 * track
            nir = nir * (1 - track[..., 0]) + 80.0 * track[..., 0]
    elif crop == "harvested":
        straw = np.asarray(st["healthy"], np.float32) * style_jitter
        # light / dark swaths of the combine passes plus a faint stubble texture
        swath = _row_profile(t, np.float32(0.5), spacing / px, soft=0.12) - 0.5
        band = 1.0 + 0.14 * swath + 0.025 * _noise(r, shape, 6.0 / px)
        patches = np.clip(0.3 + 0.8 * _noise(r, shape, 20.0 / px), 0, 1) * 0.3
        col = straw[None, None, :] * (1 - patches[..., None]) + soil * patches[..., None]
        rgb = col * (band * mott + 0.04 * grain)[..., None]
        nir = (125.0 - 25.0 * patches) * band
    else:  # bare soil
        wet = np.clip(0.4 + 0.3 * _noise(r, shape, 40.0 / px), 0, 1)[..., None]
        col = soil * (1.0 - 0.12 * wet)
        tex = 1.0 + 0.07 * cos_t * (0.7 + 0.3 * facing) + 0.04 * grain
        rgb = col * (mott * tex)[..., None]
        nir = 80.0 * mott * tex * (1.0 - 0.15 * wet[..., 0])
    return rgb.astype(np.float32), nir.astype(np.float32)


# =================================================================================
# main generator
# =================================================================================


def _validate(seed, size_m, pixel_size, crs, origin):
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        raise ConfigError("seed", f"must be an integer, got {seed!r}")
    seed = int(seed)
    if seed < 0:
        raise ConfigError("seed", f"must be >= 0, got {seed}")
    if not (isinstance(size_m, numbers.Real) and math.isfinite(size_m)) or size_m < 128.0:
        raise ConfigError("size_m", f"must be a number >= 128 m (room for roads and fields), got {size_m!r}")
    if not (isinstance(pixel_size, numbers.Real) and math.isfinite(pixel_size)) or not (0.1 <= pixel_size <= 2.0):
        raise ConfigError("pixel_size", f"must be between 0.1 and 2.0 m (rows must be resolvable), got {pixel_size!r}")
    n = int(round(size_m / pixel_size))
    if n > 8192:
        raise ConfigError("size_m", f"scene of {n} px a side is too large (max 8192)")
    try:
        crs_obj = CRS.from_user_input(crs)
    except Exception as exc:  # rasterio raises CRSError
        raise ConfigError("crs", f"cannot parse CRS {crs!r}: {exc}") from None
    if not crs_obj.is_projected:
        raise ConfigError("crs", f"must be a projected metric CRS, got {crs_obj.to_string()}")
    try:
        ox, oy = (float(v) for v in origin)
    except Exception:
        raise ConfigError("origin", f"must be (x, y) of the north-west corner, got {origin!r}") from None
    return seed, float(size_m), float(pixel_size), crs_obj, (ox, oy), n


def _road_distance(roads, H: int, W: int, px: float, to_px: Affine):
    """Signed distance (m) of every pixel to the nearest road edge (negative on the road) and
    the index of that road; a pixel on two roads stays with the earlier (more important) one."""
    road_dist = np.full((H, W), np.inf, np.float32)
    road_idx = np.full((H, W), -1, np.int16)
    for i, rd in enumerate(roads):
        # exact distance to the centreline, computed for the pixels of a band around the
        # road (everything rendered or classified from road_dist lies inside the band)
        band = rasterio.features.rasterize([rd["line"].buffer(0.5 * rd["width_m"] + 2.0 + 4.0 * px)],
                                           out_shape=(H, W), transform=to_px, fill=0, dtype="uint8")
        nr, nc = np.nonzero(band)
        d = np.full((H, W), np.inf, np.float32)
        d[nr, nc] = shapely.distance(rd["line"], shapely.points((nc + 0.5) * px, (nr + 0.5) * px))
        d = d - 0.5 * rd["width_m"]  # signed distance to the road edge (m)
        # a pixel already on an earlier (more important) road stays with it: the main
        # road's surface runs through the junction
        better = (d < road_dist) & ~((road_dist <= 0.0) & (d <= 0.0))
        road_dist[better] = d[better]
        road_idx[better] = i
    return road_dist, road_idx


def _parcels(seed: int, S: float, roads, corridors, scene_box):
    """The blocks between roads, a riparian tree belt and a grassed waterway, split into parcels
    (sorted north to south, west to east). Returns the belts, the waterway and the parcels."""
    belt, waterway = _natural_strips(seed, S, roads)
    belts = [g for g in _polys(belt.difference(corridors.buffer(1.0)))] if belt is not None else []
    belts = [g for g in belts if g.area > 500.0]
    waterway = waterway.difference(corridors) if waterway is not None else None
    cut = unary_union([corridors, waterway] + [g.buffer(2.0) for g in belts])
    blocks = [p for p in _polys(scene_box.difference(cut)) if p.area > 400.0]
    blocks.sort(key=lambda p: (round(p.centroid.y, 3), round(p.centroid.x, 3)))
    target = float(np.clip(S * S / 34.0, 1500.0, 60000.0))
    parcels: list[Polygon] = []
    for bi, b in enumerate(blocks):
        parcels.extend(_split_parcels(seed, b, bi, target))
    parcels = [p for p in parcels if p.area > 200.0]
    parcels.sort(key=lambda p: (round(p.centroid.y, 3), round(p.centroid.x, 3)))

    return belts, waterway, parcels


def _land_use(seed: int, parcels, belts):
    """Parcel use (woodlot, pasture, field), the woodlot polygons (with one blob biting a field)
    and the field polygons (parcel minus margins and woodlots). Also returns the fields'
    generator ``rf``, which the field painting continues (so the scene stays the same bytes)."""
    n = len(parcels)
    # parcel use: woodlots (largest share of compact parcels), pasture, fields
    ru = rng(seed, "synth", "landuse")
    order = ru.permutation(n)
    n_wood = max(1, int(round(0.12 * n)))
    n_grass = max(1, int(round(0.12 * n)))
    use = ["field"] * n
    for k in order[:n_wood]:
        use[k] = "wood"
    for k in order[n_wood:n_wood + n_grass]:
        use[k] = "grass"

    # woodlots: irregular shapes inside their parcel; a second blob bites a corner of a field
    woods: list[Polygon] = [g.simplify(0.1) for g in belts]
    for k in range(n):
        if use[k] != "wood":
            continue
        p = parcels[k]
        rw = rng(seed, "synth", "wood", k)
        inner = p.buffer(-rw.uniform(1.0, 3.0), join_style="mitre")
        c = p.centroid
        u, L, Wd = _long_axis(p)
        blob = _blob(rw, c.x, c.y, 0.62 * L, 0.62 * Wd, math.atan2(u[1], u[0]))
        g = _largest(inner.intersection(blob))
        if g is not None and g.area > 300.0:
            woods.append(g)
    # one woodlot blob across a field parcel edge: makes that field irregular
    field_ks = [k for k in range(n) if use[k] == "field"]
    if field_ks:
        rw = rng(seed, "synth", "wood_bite")
        k = field_ks[int(rw.integers(len(field_ks)))]
        p = parcels[k]
        ext = np.asarray(p.exterior.coords)
        v = ext[int(rw.integers(len(ext) - 1))]
        u, L, Wd = _long_axis(p)
        blob = _blob(rw, v[0], v[1], 0.45 * Wd, 0.35 * Wd, rw.uniform(0, np.pi))
        g = _largest(blob.intersection(p.buffer(-1.5)))
        if g is not None and g.area > 300.0:
            woods.append(g)
    woods = [w.simplify(0.1) for w in woods]  # (vertex count: exact shape is not needed)
    wood_union = unary_union(woods) if woods else Polygon()

    # field polygons: parcel minus margins and woodlots
    rf = rng(seed, "synth", "fields")
    field_polys: list[tuple[int, Polygon]] = []
    for k in field_ks:
        margin = rf.uniform(1.2, 2.8)
        g = parcels[k].buffer(-margin, join_style="mitre", mitre_limit=3.0)
        if not wood_union.is_empty:
            g = g.difference(wood_union.buffer(2.0))
        g = _largest(g)
        if g is not None and g.area > 300.0:
            field_polys.append((k, g))

    return use, woods, wood_union, field_polys, rf


def _tree_lines(seed: int, roads, scene_box, corridors, parcels, field_polys, wood_union):
    """Tree lines along some roads and the longest edge of a few fields: the line trees, the
    linear tree regions (crowns joined by a strip) and the fields minus the strips under them."""
    rt = rng(seed, "synth", "tree_lines")
    tree_line_runs: list[list[tuple]] = []
    lined = set(int(v) for v in rt.choice(len(roads), size=2, replace=False))
    for ri, rd in enumerate(roads):
        if ri not in lined and rt.random() > 0.5:
            continue
        sides = [1.0, -1.0] if rt.random() < 0.3 else [1.0 if rt.random() < 0.5 else -1.0]
        for side in sides:
            rad_rng = (2.0, 3.5)
            off = rd["width_m"] / 2 + 1.0 + rad_rng[1]
            line = rd["line"].offset_curve(side * off).intersection(scene_box)
            for seg in getattr(line, "geoms", [line]):
                if seg.is_empty or seg.geom_type != "LineString" or seg.length < 40:
                    continue
                a = rt.uniform(0.0, 0.25)
                b = rt.uniform(0.65, 1.0)
                sub = shapely.ops.substring(seg, a * seg.length, b * seg.length)
                tree_line_runs.append(_line_trees(rt, sub, (6.0, 10.0), rad_rng, (7.0, 16.0), 0.1))
    # along field edges: the longest edge of a few fields, on the parcel boundary
    fe_count = 0
    for fi in rt.permutation(len(field_polys)):
        if fe_count >= max(2, len(field_polys) // 6):
            break
        k, g = field_polys[fi]
        ring = np.asarray(parcels[k].simplify(1.0).exterior.coords)
        seg_len = np.hypot(*(ring[1:] - ring[:-1]).T)
        j = int(np.argmax(seg_len))
        if seg_len[j] < 60.0:
            continue
        edge = LineString([ring[j], ring[j + 1]])
        if edge.buffer(4.0).intersects(corridors):  # road edges already handled above
            continue
        tree_line_runs.append(_line_trees(rt, edge, (6.0, 10.0), (2.0, 4.0), (8.0, 18.0), 0.12))
        fe_count += 1
    # drop line trees on roads, in woodlots, outside the scene or overlapping others;
    # linear tree regions = crowns joined by a strip along each run (gaps > 16 m split it)
    kept: list[tuple] = []
    linear_parts = []
    road_core = unary_union([rd["line"].buffer(rd["width_m"] / 2 + 0.8) for rd in roads])
    for run in tree_line_runs:
        run_kept: list[tuple] = []
        for (x, y, rad, hgt) in run:
            crown = Point(x, y).buffer(rad, 16)
            if crown.intersects(road_core) or not scene_box.buffer(-0.5).contains(crown):
                continue
            if not wood_union.is_empty and crown.buffer(2.0).intersects(wood_union):
                continue
            if any((x - a) ** 2 + (y - b) ** 2 < (0.75 * (rad + c)) ** 2 for a, b, c, _ in kept):
                continue
            kept.append((x, y, rad, hgt))
            run_kept.append((x, y, rad, hgt))
        pieces: list[list[tuple]] = []
        for t in run_kept:
            if pieces and math.hypot(t[0] - pieces[-1][-1][0], t[1] - pieces[-1][-1][1]) <= 16.0:
                pieces[-1].append(t)
            else:
                pieces.append([t])
        for pc in pieces:
            g = unary_union([Point(x, y).buffer(rad + 0.3, 24) for x, y, rad, _ in pc])
            if len(pc) > 1:
                w = min(t[2] for t in pc) * 0.8
                g = unary_union([g, LineString([(t[0], t[1]) for t in pc]).buffer(w, cap_style="round")])
            linear_parts.append(g)
    line_trees = kept
    linear_regions = _polys(unary_union(linear_parts).difference(unary_union([road_core, wood_union])))\
        if linear_parts else []
    linear_regions = [g.simplify(0.1) for g in linear_regions if g.area > 1.0]

    # fields lose the strips under tree-line crowns
    if linear_regions:
        lin_union = unary_union(linear_regions).buffer(1.0)
        new = []
        for k, g in field_polys:
            g2 = _largest(g.difference(lin_union))
            if g2 is not None and g2.area > 300.0:
                new.append((k, g2))
        field_polys = new
    field_polys = [(k, g.simplify(0.1)) for k, g in field_polys]

    return line_trees, linear_regions, field_polys


def _base_layers(seed, H, W, px, to_px, parcels, use, waterway, class_map, tree_region_mask, road_mask):
    """Base layers of the image: grass ground (noise, dry patches), pastures, the waterway and
    the woodlot understorey.  Returns ``(rgb, nir, gn2, grain)`` (the fine noises are reused
    by the road and tree painting)."""
    n = len(parcels)
    rb = rng(seed, "synth", "ground")
    gn1 = _fbm(rb, (H, W), 25.0 / px, 3)
    gn2 = _noise(rb, (H, W), 2.5 / px)
    grain = _noise(rb, (H, W), 1.4)
    dry = np.clip(0.3 + 0.22 * _fbm(rb, (H, W), 90.0 / px, 2), 0.0, 1.0)
    rgb = (_GRASS_RGB + (_GRASS_DRY_RGB - _GRASS_RGB) * dry[..., None])
    rgb = rgb * (1.0 + 0.05 * gn1 + 0.05 * gn2 + 0.03 * grain)[..., None]
    nir = (165.0 - 40.0 * dry) * (1.0 + 0.05 * gn1 + 0.03 * grain)
    # pasture parcels: a bit more yellow/patchy
    grass_parcels = [parcels[k] for k in range(n) if use[k] == "grass"]
    if grass_parcels:
        gm = rasterio.features.rasterize([(g, 1) for g in grass_parcels], out_shape=(H, W), transform=to_px,
                                         dtype="uint8").astype(bool) & (class_map == CLASS_GRASS)
        rgb[gm] = rgb[gm] * np.array([1.08, 1.03, 0.95], np.float32)
    if waterway is not None and not waterway.is_empty:  # lush grass in the waterway
        wwm = rasterio.features.rasterize([waterway], out_shape=(H, W), transform=to_px,
                                          dtype="uint8").astype(bool) & (class_map == CLASS_GRASS)
        rgb[wwm] = rgb[wwm] * np.array([0.86, 1.0, 0.86], np.float32)
        nir[wwm] = nir[wwm] * 1.08
    # woodlot ground (gaps between crowns)
    # (shrubby, shaded understorey fading into the surrounding grass, no hard edge)
    if tree_region_mask.any():
        tr, tc = np.nonzero(tree_region_mask)
        pad = int(math.ceil(8.0 / px))
        ws = (slice(max(tr.min() - pad, 0), min(tr.max() + pad + 1, H)),
              slice(max(tc.min() - pad, 0), min(tc.max() + pad + 1, W)))
        wf = cv2.GaussianBlur(tree_region_mask[ws].astype(np.float32), (0, 0), 2.0 / px)
        wf = np.clip(wf * 1.6, 0.0, 1.0) * ~road_mask[ws]
        under = _WOOD_GROUND_RGB * (1.0 + 0.12 * gn2[ws] + 0.06 * grain[ws])[..., None]
        rgb[ws] = rgb[ws] * (1.0 - 0.75 * wf[..., None]) + under * (0.75 * wf[..., None])
        nir[ws] = nir[ws] * (1.0 - 0.3 * wf)
    return rgb, nir, gn2, grain


def _field_crop(r, i: int, crops_cycle: list) -> str:
    """Crop of field ``i``: the first fields cycle through all crops, later ones are drawn."""
    crop = CROPS[crops_cycle[i % len(CROPS)]] if i < len(CROPS) else CROPS[int(r.integers(len(CROPS)))]
    if i >= len(CROPS) and r.random() < 0.35:  # more living crops than bare land
        crop = ("soybean", "corn", "wheat")[int(r.integers(3))]
    return crop


def _row_kind(r, i: int, g, pk) -> str:
    """Row kind of field ``i`` (polygon ``g``, parcel ``pk``): straight, contour or boundary-following."""
    # irregular = the parcel (before tree-line bites) is clearly non-convex or has
    # curved / many sides; farmers follow such boundaries with their rows
    concave = 1.0 - g.area / max(g.convex_hull.area, 1e-9)
    n_sides = len(pk.simplify(1.5).exterior.coords) - 1
    irregular = concave > 0.06 or n_sides > 8
    roll = r.random()
    if irregular and roll < 0.4:
        kind = "boundary"
    elif roll < 0.74:
        kind = "straight"
    elif roll < 0.92:
        kind = "contour"
    else:
        kind = "boundary"
    if i == 1:
        kind = "contour"  # every scene has each row kind
    elif i == 2:
        kind = "boundary"
    return kind


def _row_params(kind: str, r, g, dgr, dgc, px: float, H: int, W: int):
    """Row-geometry parameters of a field by its kind (straight: angle; contour: waves along the
    slope); returns ``(params, theta_rec)``, the recorded row angle (NaN unless straight)."""
    c = g.centroid
    u, L, Wd = _long_axis(g)
    params: dict = {}
    theta_rec = float("nan")
    if kind == "straight":
        base = math.atan2(u[1], u[0])
        if r.random() < 0.3:
            base += math.pi / 2
        if r.random() < 0.25:
            base = r.uniform(0, math.pi)
        theta = float(np.mod(base + math.radians(r.normal(0, 1.5)), math.pi))
        params["theta"] = theta
        theta_rec = theta
    elif kind == "contour":
        ci = min(max(int(c.y / px), 0), H - 1), min(max(int(c.x / px), 0), W - 1)
        gcx, gry = float(dgc[ci]), float(dgr[ci])
        theta0 = math.atan2(gcx, -gry) if abs(gcx) + abs(gry) > 1e-6 else math.atan2(u[1], u[0])
        wl = r.uniform(0.8, 1.6) * max(L, 60.0)
        slope_wave = r.uniform(0.15, 0.35)
        amp = slope_wave * wl / (2 * np.pi)
        curv = r.uniform(-1.0, 1.0) * 0.3 / max(L / 2, 30.0)
        params = dict(theta=theta0, centre=(c.x, c.y), amp=amp, wavelength=wl,
                      phase=r.uniform(0, 2 * np.pi), curv=curv)
    return params, theta_rec


def _paint_fields(seed, field_polys, parcels, rf, field_id_map, dem, dgr, dgc, px, local_to_crs, rgb, nir):
    """Paint every field's crop rows into ``rgb`` / ``nir`` (in place); row kind, direction and
    spacing per field, vitality patches (paper sec. 5.3).  Returns ``(row_angle, row_phase,
    vitality, records)``: the truth rasters and the field records."""
    H, W = field_id_map.shape
    row_angle = np.full((H, W), np.nan, np.float32)
    row_phase = np.full((H, W), np.nan, np.float32)
    vitality = np.zeros((H, W), np.float32)
    crops_cycle = list(rf.permutation(len(CROPS)))
    records = []
    for i, (k, g) in enumerate(field_polys):
        fid = i + 1
        r = rng(seed, "synth", "field", fid)
        crop = _field_crop(r, i, crops_cycle)
        kind = _row_kind(r, i, g, parcels[k])
        st = _CROP_STYLE[crop]
        spacing = float(max(r.uniform(*st["spacing"]), 3.0 * px))
        rs, cs = _bbox_slices(g, px, H, W)
        m = field_id_map[rs, cs] == fid
        if not m.any():
            continue
        X, Y = _grid(rs, cs, px)
        params, theta_rec = _row_params(kind, r, g, dgr, dgc, px, H, W)
        phi, ang = _row_geometry(kind, m, X, Y, px, params)
        # vitality: field mean + smooth patches (healthier / weaker), paper sec. 5.3
        if crop in LIVING_CROPS:
            vit = _field_vitality(r, m, X, Y, dem[rs, cs], px)
        else:
            vit = np.zeros(m.shape, np.float32)
        jitter = (r.uniform(0.97, 1.03, 3) * r.uniform(0.92, 1.08)).astype(np.float32)
        frgb, fnir = _render_field(crop, phi, ang, vit, spacing, r, px, jitter)
        sub_rgb = rgb[rs, cs]
        sub_rgb[m] = frgb[m]
        nir[rs, cs][m] = fnir[m]
        row_angle[rs, cs][m] = ang[m]
        row_phase[rs, cs][m] = (phi / spacing)[m]
        vitality[rs, cs][m] = vit[m]
        records.append(dict(field_id=fid, crop=crop, row_kind=kind, row_angle=theta_rec,
                            row_spacing_m=spacing, geometry=affinity.affine_transform(g, local_to_crs)))
    return row_angle, row_phase, vitality, records


def _paint_roads(roads, road_dist, road_idx, px, gn2, grain, rgb, nir) -> None:
    """Paint the road surfaces (gravel, asphalt, earth; wheel tracks, shoulders) into ``rgb`` /
    ``nir`` in place."""
    surf = np.array([1.0 if rd["surface"] != "asphalt" else 0.0 for rd in roads], np.float32)
    earth = np.array([1.0 if rd["surface"] == "earth" else 0.0 for rd in roads], np.float32)
    widths = np.array([rd["width_m"] for rd in roads], np.float32)
    near = road_dist < 1.5
    if near.any():
        idx = road_idx[near].astype(np.int64)
        g = surf[idx][:, None]
        e = earth[idx][:, None]
        base = (_GRAVEL_RGB * g + _ASPHALT_RGB * (1 - g)) * (1 - e) + _EARTH_RGB * e
        dcent = road_dist[near] + 0.5 * widths[idx]  # distance to centreline (m)
        # wheel tracks on gravel (deeper ruts on earth), darker shoulders on all
        track = g[:, 0] * (0.10 + 0.05 * e[:, 0]) * _exp(-((dcent - 0.24 * widths[idx]) / 0.5) ** 2)
        shoulder = 0.10 * _smoothstep(-1.2, 0.0, road_dist[near])
        col = base * (1.0 - track - shoulder + (0.05 + 0.03 * e[:, 0]) * gn2[near]
                      + (0.04 + 0.02 * e[:, 0]) * grain[near])[:, None]
        # earth tracks: a grass strip between the wheel ruts
        strip = (e[:, 0] * 0.25 * _exp(-(dcent / (0.09 * widths[idx])) ** 2))[:, None]
        col = col * (1 - strip) + _GRASS_RGB * strip
        alpha = np.clip(0.5 - road_dist[near] / px, 0.0, 1.0)[:, None]
        rgb[near] = rgb[near] * (1 - alpha) + col * alpha
        nir[near] = nir[near] * (1 - alpha[:, 0]) + (70.0 + 30.0 * g[:, 0]) * alpha[:, 0]


def _paint_trees(seed, cluster_trees, line_trees, H, W, px, grain, rgb, nir):
    """Paint the tree crowns and their cast shadows into ``rgb`` / ``nir`` in place.

    Returns ``(all_trees, canopy_height, canopy)``."""
    all_trees = [t + ("cluster",) for t in cluster_trees] + [t + ("line",) for t in line_trees]
    ch, tid, canopy = _render_canopy([t[:4] for t in all_trees], H, W, px)
    rtc = rng(seed, "synth", "tree_colour")
    shadow = _cast_shadow(ch, px)
    if all_trees:
        tcol = np.clip(rtc.normal([52, 78, 42], [6, 8, 5], (len(all_trees), 3)), 25, 120).astype(np.float32)
        chn = ch + np.where(canopy, 0.35 * _noise(rtc, (H, W), 1.3 / px) + 0.2 * grain, 0.0).astype(np.float32)
        gr, gc = np.gradient(chn, px)
        shade = np.clip(_lambert(gc, gr), 0.3, 1.3)
        cm = canopy
        tc = tcol[tid[cm]] * (shade[cm] * (1.0 - 0.45 * shadow[cm]))[:, None]
        rgb[cm] = tc
        nir[cm] = (185.0 + 20.0 * rtc.standard_normal(len(all_trees)).astype(np.float32)[tid[cm]] / 2) \
            * shade[cm] * (1.0 - 0.4 * shadow[cm])
    ground_sh = shadow * (~canopy)
    rgb *= (1.0 - 0.5 * ground_sh)[..., None]
    nir *= (1.0 - 0.45 * ground_sh)
    return all_trees, ch, canopy


def _terrain_and_sensor(seed, dgr, dgc, rgb, nir):
    """Terrain shading and sensor noise (in place); returns the ``uint8`` RGB and NIR images."""
    hs = np.clip(_lambert(dgc, dgr), 0.6, 1.4)
    rs_ = rng(seed, "synth", "sensor")
    rgb *= hs[..., None]
    nir *= hs
    rgb += rs_.normal(0.0, 0.6, rgb.shape).astype(np.float32)
    rgb_u8 = np.clip(np.rint(rgb), 0, 255).astype(np.uint8)
    nir_u8 = np.clip(np.rint(nir), 0, 255).astype(np.uint8)
    return rgb_u8, nir_u8


def _vector_truth(records, all_trees, tree_regions_local, roads, junctions, scene_box, local_to_crs, ox, oy,
                  crs_obj):
    """Vector ground truth in the output CRS: ``(fields, trees, tree_regions, roads, junctions)``."""
    fields = gpd.GeoDataFrame(records, columns=["field_id", "crop", "row_kind", "row_angle", "row_spacing_m",
                                                "geometry"], geometry="geometry", crs=crs_obj)
    fields = fields.astype({"field_id": "int32", "row_angle": "float64", "row_spacing_m": "float64"})
    tx, ty = ox, oy
    trec = []
    for j, (x, y, rad, hgt, kind) in enumerate(all_trees):
        trec.append(dict(tree_id=j + 1, crown_radius_m=float(rad), height_m=float(hgt), kind=kind,
                         geometry=Point(tx + x, ty - y)))
    trees = gpd.GeoDataFrame(trec, columns=["tree_id", "crown_radius_m", "height_m", "kind", "geometry"],
                             geometry="geometry", crs=crs_obj)
    trees = trees.astype({"tree_id": "int32"})
    tree_regions = gpd.GeoDataFrame(
        [dict(region_id=j + 1, kind=kd, geometry=affinity.affine_transform(g, local_to_crs))
         for j, (g, kd) in enumerate(tree_regions_local)],
        columns=["region_id", "kind", "geometry"], geometry="geometry", crs=crs_obj).astype({"region_id": "int32"})
    road_rec = []
    for rd in roads:
        ln = rd["line"].intersection(scene_box)
        if ln.geom_type != "LineString":
            ln = max(getattr(ln, "geoms", [ln]), key=lambda q: q.length)
        road_rec.append(dict(road_id=rd["road_id"], width_m=rd["width_m"], surface=rd["surface"],
                             kind=rd["kind"], geometry=affinity.affine_transform(ln, local_to_crs)))
    roads_gdf = gpd.GeoDataFrame(road_rec, columns=["road_id", "width_m", "surface", "kind", "geometry"],
                                 geometry="geometry", crs=crs_obj).astype({"road_id": "int32"})
    junctions_gdf = gpd.GeoDataFrame(
        [dict(kind=kd, geometry=affinity.affine_transform(p, local_to_crs)) for kd, p in junctions],
        columns=["kind", "geometry"], geometry="geometry", crs=crs_obj)
    return fields, trees, tree_regions, roads_gdf, junctions_gdf


# =================================================================================
# water (an extension beyond the paper: issue 21 item 4)
# =================================================================================

#: water colours (mean RGB, per-body spread) and NIR as a share of the green band (open
#: water absorbs the near infrared: NDWI 0.3-0.7; a muddy ditch reflects a little more)
_WATER_STYLE = {"pond": ((34.0, 54.0, 62.0), 7.0, (0.2, 0.45)),
                "river": ((44.0, 62.0, 64.0), 6.0, (0.25, 0.45)),
                "ditch": ((56.0, 64.0, 52.0), 5.0, (0.35, 0.5))}


def _water_geometry(seed: int, S: float, dem: np.ndarray, px: float, roads, corridors, verges) -> list:
    """Water bodies in local metres: ``[(kind, polygon, flat_m, fade_m), ...]``.

    A river in the north-west (from the west edge to the north edge, north of the main
    road), a ditch beside the main road east of the crossing road (where the road is
    flattest), and one or two ponds at the lowest points of the smoothed DEM away from
    roads and the river.
    """
    r = rng(seed, "synth", "water")
    ext = 0.1 * S
    y0 = r.uniform(0.08, 0.16) * S
    x3 = r.uniform(0.28, 0.42) * S
    pts = np.array([(-ext, y0), (0.15 * S, y0 + r.uniform(0.0, 0.06) * S),
                    (x3 - r.uniform(0.04, 0.1) * S, r.uniform(0.08, 0.14) * S), (x3, -ext)])
    _, river = _strip(r, pts, (5.0, 8.0), r.uniform(4.0, 10.0), r.uniform(90.0, 150.0))
    road_surf = unary_union([rd["line"].buffer(rd["width_m"] / 2 + 0.5, cap_style="flat") for rd in roads])
    bodies = []
    if river is not None:
        bodies.append(("river", river.intersection(box(0, 0, S, S)).difference(road_surf), 4.0, 45.0))
    # ditch: beside road A, east of road B, on the side and stretch where the DEM varies least
    A = roads[0]
    off = A["width_m"] / 2 + verges[A["road_id"]] + 1.5
    length = float(r.uniform(60.0, 110.0))
    side = 1.0 if r.random() < 0.5 else -1.0
    line = A["line"]
    best = None
    H, W = dem.shape
    for x_start in np.linspace(0.72 * S, S - length - 10.0, 6):
        s0 = line.project(Point(x_start, line.centroid.y))
        seg = shapely.ops.substring(line, s0, s0 + length)
        cand = seg.offset_curve(side * off)
        if cand.is_empty:
            continue
        q = np.array([cand.interpolate(t, normalized=True).coords[0] for t in np.linspace(0, 1, 12)])
        rr_ = np.clip((q[:, 1] / px).astype(int), 0, H - 1)
        cc_ = np.clip((q[:, 0] / px).astype(int), 0, W - 1)
        spread = float(np.ptp(dem[rr_, cc_]))
        if best is None or spread < best[0]:
            best = (spread, cand)
    if best is not None:
        ditch = best[1].buffer(float(r.uniform(0.9, 1.4)), cap_style="round").difference(road_surf)
        bodies.append(("ditch", ditch, 1.0, 6.0))
    # ponds at the lowest points of the smoothed DEM, away from roads, the river and the ditch
    sm = cv2.GaussianBlur(dem.astype(np.float32), (0, 0), 10.0 / px)
    step = 8.0
    g = np.arange(45.0, S - 45.0, step)
    X, Y = np.meshgrid(g, g)
    X, Y = X.ravel(), Y.ravel()
    z = sm[np.clip((Y / px).astype(int), 0, H - 1), np.clip((X / px).astype(int), 0, W - 1)]
    avoid = unary_union([corridors.buffer(30.0)] + [b[1].buffer(35.0) for b in bodies])
    ok = ~shapely.contains_xy(avoid, X, Y)
    order = np.lexsort((X, Y, z))
    ponds = []
    for i in order:
        if not ok[i]:
            continue
        if any(math.hypot(X[i] - px_, Y[i] - py_) < 90.0 for px_, py_ in ponds):
            continue
        ponds.append((float(X[i]), float(Y[i])))
        if len(ponds) == 2:
            break
    for k, (cx, cy) in enumerate(ponds):
        rx = float(r.uniform(14.0, 24.0)) if k == 0 else float(r.uniform(8.0, 13.0))
        pond = _blob(r, cx, cy, rx, rx * float(r.uniform(0.6, 0.95)), float(r.uniform(0, math.pi)))
        bodies.append(("pond", pond.difference(road_surf), 3.0, 30.0))
    return [(k, _largest(p), f, fd) for k, p, f, fd in bodies if _largest(p) is not None and _largest(p).area > 20.0]


def _carve_water(bodies, dem: np.ndarray, px: float, to_px: Affine):
    """Lower (or raise) the terrain around each water body to a flat level and hydro-flatten
    the water (the DEM inside = the level, as lidar DEMs deliver it).

    The level of a body is the pipeline's own definition
    (:func:`farm_pipeline.environment.water.shore_level`: the ``SHORE_PERCENTILE``
    percentile of the carved DEM on a ``SHORE_RING_M`` shore ring outside it).
    Returns ``(dem, body_ids, levels)``: body ids 1..n per pixel (0 = dry).
    """
    H, W = dem.shape
    dem = dem.astype(np.float32).copy()
    ids = np.zeros((H, W), np.int32)
    levels = []
    for k, (kind, poly, flat_m, fade_m) in enumerate(bodies, start=1):
        m = rasterio.features.rasterize([poly], out_shape=(H, W), transform=to_px, fill=0, dtype="uint8").astype(bool)
        m &= ids == 0
        dist = cv2.distanceTransform((~m).astype(np.uint8), cv2.DIST_L2, 5) * px
        zb = float(np.percentile(dem[m], 5.0)) if m.any() else float(dem.min())
        w = 1.0 - _smoothstep(flat_m, fade_m, dist)
        dem = (dem + (zb - dem) * w).astype(np.float32)
        ids[m] = k
    ring_px = max(1, int(round(SHORE_RING_M / px)))
    for k in range(1, len(bodies) + 1):
        m = ids == k
        lev, _ = shore_level(dem, m, dry=ids == 0, ring_px=ring_px, percentile=SHORE_PERCENTILE)
        dem[m] = lev
        levels.append(lev)
    return dem, ids, levels


def _cut_by_water(water_union, field_polys, woods, linear_regions, cluster_trees, line_trees):
    """Fields, woodlots, tree lines and trees lose what lies in the water (1 m margin)."""
    wu = water_union.buffer(1.0)
    fp = []
    for k, g in field_polys:
        g2 = _largest(g.difference(wu))
        if g2 is not None and g2.area > 300.0:
            fp.append((k, g2))
    woods = [p for w in woods for p in _polys(w.difference(wu)) if p.area > 200.0]
    linear_regions = [p for w in linear_regions for p in _polys(w.difference(wu)) if p.area > 1.0]

    def dry(trees):
        if not trees:
            return trees
        t = np.asarray([tr[:3] for tr in trees], np.float64)
        d = shapely.distance(water_union, shapely.points(t[:, 0], t[:, 1]))
        return [tr for tr, dd in zip(trees, d) if dd > tr[2] + 0.5]

    return fp, woods, linear_regions, dry(cluster_trees), dry(line_trees)


def _paint_water(seed, bodies, ids, gn2, grain, px, rgb, nir) -> None:
    """Paint the water bodies (dark, smooth, low NIR; a soft 1 px shore) into ``rgb`` / ``nir``."""
    for k, (kind, _, _, _) in enumerate(bodies, start=1):
        m = ids == k
        if not m.any():
            continue
        r = rng(seed, "synth", "water_colour", k)
        mean, sd, nir_rng = _WATER_STYLE[kind]
        col = np.clip(np.asarray(mean, np.float32) + r.normal(0.0, sd, 3).astype(np.float32), 12, 120)
        nv = float(col[1] * r.uniform(*nir_rng))
        a = np.clip(cv2.GaussianBlur(m.astype(np.float32), (0, 0), 0.6), 0.0, 1.0)
        a = np.maximum(a, m.astype(np.float32))
        sel = a > 0.01
        ripple = (1.0 + 0.025 * gn2[sel] + 0.012 * grain[sel])[:, None]
        aa = a[sel][:, None]
        rgb[sel] = rgb[sel] * (1 - aa) + col * ripple * aa
        nir[sel] = nir[sel] * (1 - aa[:, 0]) + nv * aa[:, 0]


def _water_truth(bodies, ids, levels, px, local_to_crs, crs_obj) -> gpd.GeoDataFrame:
    rec = []
    for k, (kind, poly, _, _) in enumerate(bodies, start=1):
        rec.append(dict(water_id=k, kind=kind, surface_m=float(levels[k - 1]),
                        area_m2=float((ids == k).sum()) * px * px,
                        geometry=affinity.affine_transform(poly, local_to_crs)))
    return gpd.GeoDataFrame(rec, columns=["water_id", "kind", "surface_m", "area_m2", "geometry"],
                            geometry="geometry", crs=crs_obj).astype({"water_id": "int32"})


def generate_farm(seed: int = 0, size_m: float = 512.0, pixel_size: float = 0.5, crs="EPSG:32615",
                  origin=(500000.0, 4600000.0), water: bool = False, farmstead: bool = False) -> SynthScene:
    """Generate a procedural farm scene with ground truth.

    Parameters
    ----------
    seed : int
        Global seed; the scene is a deterministic function of all arguments.
    size_m : float
        Side of the square scene in metres (>= 128).
    pixel_size : float
        Ground sampling distance in metres (0.1-2.0).
    crs : str or CRS
        Projected metric CRS of the output.
    origin : (float, float)
        CRS coordinates of the north-west (upper-left) corner.
    water : bool
        Add water (``CLASS_WATER``, truth in ``SynthScene.water``): a river, a ditch beside
        the main road and one or two ponds at DEM lows, the terrain carved to a flat level
        around each. ``False`` (default) leaves every other output byte-identical to a
        scene generated before water existed.
    farmstead : bool
        Add a farmstead (:mod:`farm_pipeline.synth.farmstead`: a gravel yard beside the main
        road with a house, a barn, a machine shed and grain bins; truth in
        ``SynthScene.farmsteads``). ``False`` (default) leaves every output unchanged.

    Returns
    -------
    SynthScene

    Raises
    ------
    ConfigError
        On invalid arguments.
    """
    seed, S, px, crs_obj, (ox, oy), N = _validate(seed, size_m, pixel_size, crs, origin)
    H = W = N
    S = N * px
    scene_box = box(0.0, 0.0, S, S)
    local_to_crs = [1.0, 0.0, 0.0, -1.0, ox, oy]
    to_px = Affine(px, 0.0, 0.0, 0.0, px, 0.0)  # pixel -> local metres (y down)

    dem = _make_dem(seed, H, W, px)
    dgr, dgc = np.gradient(dem.astype(np.float32), px)

    # ---------------------------------------------------------------- roads
    roads, junctions = _make_roads(seed, S)
    rr = rng(seed, "synth", "road_side")
    verges = {rd["road_id"]: float(rr.uniform(2.0, 3.5)) for rd in roads}
    corridors = unary_union([rd["line"].buffer(rd["width_m"] / 2 + verges[rd["road_id"]], cap_style="flat")
                             for rd in roads])
    road_dist, road_idx = _road_distance(roads, H, W, px, to_px)
    road_mask = road_dist <= 0.0
    bodies, water_ids, levels = [], None, []
    if water:
        bodies = _water_geometry(seed, S, dem, px, roads, corridors, verges)
        dem, water_ids, levels = _carve_water(bodies, dem, px, to_px)
        dgr, dgc = np.gradient(dem.astype(np.float32), px)
        water_ids[road_mask] = 0  # bridges

    # ---------------------------------------------------------------- parcels
    # natural features cutting the blocks: a stream with a riparian tree belt (a long
    # clustered tree region) and a grassed waterway (a winding grass strip)
    belts, waterway, parcels = _parcels(seed, S, roads, corridors, scene_box)
    use, woods, wood_union, field_polys, rf = _land_use(seed, parcels, belts)

    # ---------------------------------------------------------------- tree lines
    line_trees, linear_regions, field_polys = _tree_lines(seed, roads, scene_box, corridors, parcels,
                                                          field_polys, wood_union)

    cluster_trees: list[tuple] = []
    for wi, wpoly in enumerate(woods):
        cluster_trees.extend(_cluster_trees(rng(seed, "synth", "wood_trees", wi), wpoly, px))
    if bodies:
        field_polys, woods, linear_regions, cluster_trees, line_trees = _cut_by_water(
            unary_union([b[1] for b in bodies]), field_polys, woods, linear_regions, cluster_trees, line_trees)
    fs = None
    if farmstead:
        from farm_pipeline.synth import farmstead as FS

        fs = FS.farmstead_geometry(seed, S, roads, verges,
                                   unary_union([b[1] for b in bodies] + list(belts)) if (bodies or belts) else None)
        if fs is not None:
            field_polys, woods, linear_regions, cluster_trees, line_trees = FS.cut_by_yard(
                fs["yard"], field_polys, woods, linear_regions, cluster_trees, line_trees, _largest, _polys)

    # ---------------------------------------------------------------- rasterise truth
    field_id_map = np.zeros((H, W), np.int32)
    if field_polys:
        field_id_map = rasterio.features.rasterize(
            [(g, i + 1) for i, (_, g) in enumerate(field_polys)], out_shape=(H, W), transform=to_px,
            fill=0, dtype="int32")
    tree_regions_local = [(g, "clustered") for g in woods] + [(g, "linear") for g in linear_regions]
    tree_region_mask = np.zeros((H, W), bool)
    if tree_regions_local:
        tree_region_mask = rasterio.features.rasterize(
            [(g, 1) for g, _ in tree_regions_local], out_shape=(H, W), transform=to_px, fill=0,
            dtype="uint8").astype(bool)
    class_map = np.full((H, W), CLASS_GRASS, np.uint8)
    class_map[field_id_map > 0] = CLASS_FIELD
    class_map[tree_region_mask] = CLASS_TREE
    if water_ids is not None:
        class_map[water_ids > 0] = CLASS_WATER
        tree_region_mask &= water_ids == 0
    class_map[road_mask] = CLASS_ROAD
    field_id_map[class_map != CLASS_FIELD] = 0

    # ---------------------------------------------------------------- base layers
    rgb, nir, gn2, grain = _base_layers(seed, H, W, px, to_px, parcels, use, waterway, class_map,
                                        tree_region_mask, road_mask)
    # ---------------------------------------------------------------- fields
    row_angle, row_phase, vitality, records = _paint_fields(seed, field_polys, parcels, rf, field_id_map, dem,
                                                            dgr, dgc, px, local_to_crs, rgb, nir)
    # ---------------------------------------------------------------- roads
    _paint_roads(roads, road_dist, road_idx, px, gn2, grain, rgb, nir)
    # ---------------------------------------------------------------- trees
    all_trees, ch, canopy = _paint_trees(seed, cluster_trees, line_trees, H, W, px, grain, rgb, nir)
    fs_gdf = None
    if farmstead:
        from farm_pipeline.synth import farmstead as FS

        if fs is not None:
            yard_m, bids = FS.paint_farmstead(fs, H, W, px, to_px, gn2, grain, rgb, nir, sun=_sun_vector(),
                                              cast_shadow=_cast_shadow, seed=seed)
            class_map[yard_m & (class_map != CLASS_ROAD)] = CLASS_YARD
            class_map[bids > 0] = CLASS_BUILDING
            field_id_map[class_map != CLASS_FIELD] = 0
            flat = yard_m | (bids > 0)  # yards and roofs are not hill-shaded
            dgr, dgc = np.where(flat, 0.0, dgr).astype(np.float32), np.where(flat, 0.0, dgc).astype(np.float32)
        fs_gdf = FS.farmstead_truth(fs, px, [1.0, 0.0, 0.0, -1.0, ox, oy], crs_obj)
    water_gdf = None
    if water_ids is not None:
        _paint_water(seed, bodies, water_ids, gn2, grain, px, rgb, nir)
        flat = water_ids > 0  # water is not hill-shaded
        dgr, dgc = np.where(flat, 0.0, dgr).astype(np.float32), np.where(flat, 0.0, dgc).astype(np.float32)
        water_gdf = _water_truth(bodies, water_ids, levels, px, [1.0, 0.0, 0.0, -1.0, ox, oy], crs_obj)
    # ---------------------------------------------------------------- terrain shading, sensor
    rgb_u8, nir_u8 = _terrain_and_sensor(seed, dgr, dgc, rgb, nir)
    # ---------------------------------------------------------------- vector truth
    fields, trees, tree_regions, roads_gdf, junctions_gdf = _vector_truth(
        records, all_trees, tree_regions_local, roads, junctions, scene_box, local_to_crs, ox, oy, crs_obj)

    return SynthScene(
        rgb=rgb_u8, nir=nir_u8, dem=dem, transform=Affine(px, 0.0, ox, 0.0, -px, oy), crs=crs_obj,
        pixel_size=px, class_map=class_map, field_id_map=field_id_map, row_angle=row_angle,
        vitality=vitality, fields=fields, trees=trees, tree_regions=tree_regions, roads=roads_gdf,
        junctions=junctions_gdf, tree_canopy=canopy, canopy_height=ch, row_phase=row_phase, seed=seed,
        water=water_gdf, farmsteads=fs_gdf)


# =================================================================================
# writing
# =================================================================================


def _write_tif(path: Path, data: np.ndarray, transform: Affine, crs: CRS, nodata=None,
               descriptions: tuple[str, ...] = (), compress: str = "deflate") -> None:
    """Tiled, compressed GeoTIFF written atomically (temp file + os.replace)."""
    if data.ndim == 2:
        data = data[None]
    bands, H, W = data.shape
    with atomic_path(path) as tmp:
        profile = dict(driver="GTiff", width=W, height=H, count=bands, dtype=data.dtype.name, crs=crs,
                       transform=transform, tiled=True, blockxsize=256, blockysize=256,
                       interleave="pixel" if bands > 1 else "band")
        if compress == "jpeg":
            profile.update(compress="jpeg", jpeg_quality=92)
        else:
            profile.update(compress="deflate", predictor=3 if data.dtype.kind == "f" else 2, zlevel=9)
        if nodata is not None:
            profile["nodata"] = nodata
        with rasterio.open(tmp, "w", **profile) as dst:
            dst.write(data)
            for i, d in enumerate(descriptions):
                dst.set_band_description(i + 1, d)


def _write_parquet(path: Path, gdf: gpd.GeoDataFrame) -> None:
    with atomic_path(path) as tmp:
        gdf.to_parquet(tmp, index=False)


def _quantise(a: np.ndarray, step_pow2: int) -> np.ndarray:
    """Round to multiples of 2**-step_pow2 (zeroes low mantissa bits: better compression)."""
    q = float(2 ** step_pow2)
    return (np.round(a.astype(np.float64) * q) / q).astype(np.float32)


def write_synthetic_region(out_dir, name: str, seed: int, size_m: float, pixel_size: float,
                           tile_size_m: float = 512, halo_m: float = 32, crs="EPSG:32615",
                           origin=(500000.0, 4600000.0), image_compress: str = "deflate",
                           water: bool = False, farmstead: bool = False) -> SynthScene:
    """Generate a scene and write it as a region folder.

    Writes ``image.tif`` (R, G, B, NIR uint8), ``dem.tif`` (float32 metres),
    ``truth/class_map.tif``, ``truth/row_angle.tif`` (float32, NaN nodata),
    ``truth/field_id.tif``, ``truth/vitality.tif``, ``truth/{fields,trees,tree_regions,
    roads,junctions}.parquet`` (GeoParquet) and ``region.yaml`` (keys ``name, imagery,
    elevation, tile_size_m, halo_m, seed``; paths relative to the folder). Every file is
    written atomically and is byte-identical for identical arguments.

    Parameters
    ----------
    out_dir : str or Path
        Region folder (created if missing).
    name : str
        Region name (``farm_pipeline.core.config`` name rule: lowercase, digits, '-', '_').
    seed, size_m, pixel_size, crs, origin
        As in :func:`generate_farm`.
    tile_size_m, halo_m : float
        Tiling written to ``region.yaml``.
    image_compress : {"deflate", "jpeg"}
        Compression of ``image.tif``: lossless deflate (default; the file holds exactly
        ``scene.rgb`` / ``scene.nir``) or JPEG quality 92 (about 2.5x smaller, lossy,
        like NAIP's own delivery). Truth rasters are always deflate.
    water : bool
        As in :func:`generate_farm`; the water truth is written to ``truth/water.parquet``.
    farmstead : bool
        As in :func:`generate_farm`; the farmstead truth is written to ``truth/farmsteads.parquet``.

    Returns
    -------
    SynthScene
        The generated scene.

    Raises
    ------
    ConfigError
        On invalid arguments.
    InputError
        When ``out_dir`` cannot be created or written.
    """
    if not isinstance(name, str) or not _REGION_NAME_RE.match(name):
        raise ConfigError("name", "must be lowercase letters, digits, '-' or single '_' (the region name rule "
                                  f"of farm_pipeline.core.config), got {name!r}")
    for key, v in (("tile_size_m", tile_size_m), ("halo_m", halo_m)):
        if not isinstance(v, numbers.Real) or not math.isfinite(v) or v < 0 or (key == "tile_size_m" and v <= 0):
            raise ConfigError(key, f"must be a positive number, got {v!r}")
    if image_compress not in ("deflate", "jpeg"):
        raise ConfigError("image_compress", f"must be 'deflate' or 'jpeg', got {image_compress!r}")
    scene = generate_farm(seed=seed, size_m=size_m, pixel_size=pixel_size, crs=crs, origin=origin, water=water,
                           farmstead=farmstead)
    out = Path(out_dir)
    try:
        (out / "truth").mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(out, f"cannot create output folder: {exc}") from None
    t, c = scene.transform, scene.crs
    img = np.concatenate([np.moveaxis(scene.rgb, -1, 0), scene.nir[None]], axis=0)
    _write_tif(out / "image.tif", img, t, c, descriptions=("red", "green", "blue", "nir"), compress=image_compress)
    _write_tif(out / "dem.tif", _quantise(scene.dem, 8), t, c, nodata=-9999.0, descriptions=("elevation",))
    _write_tif(out / "truth" / "class_map.tif", scene.class_map, t, c, descriptions=("class",))
    _write_tif(out / "truth" / "field_id.tif", scene.field_id_map, t, c, descriptions=("field_id",))
    _write_tif(out / "truth" / "row_angle.tif", _quantise(scene.row_angle, 10), t, c, nodata=float("nan"),
               descriptions=("row_angle",))
    _write_tif(out / "truth" / "vitality.tif", _quantise(scene.vitality, 8), t, c, descriptions=("vitality",))
    for nm in ("fields", "trees", "tree_regions", "roads", "junctions"):
        _write_parquet(out / "truth" / f"{nm}.parquet", getattr(scene, nm))
    if scene.water is not None:
        _write_parquet(out / "truth" / "water.parquet", scene.water)
    if scene.farmsteads is not None:
        _write_parquet(out / "truth" / "farmsteads.parquet", scene.farmsteads)
    cfg = dict(name=name, imagery="image.tif", elevation="dem.tif", tile_size_m=float(tile_size_m),
               halo_m=float(halo_m), seed=int(scene.seed))
    write_text_atomic(out / "region.yaml", yaml.safe_dump(cfg, sort_keys=False))
    return scene
