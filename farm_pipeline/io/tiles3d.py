"""OGC 3D Tiles 1.1 for a region: globe placement, tileset JSON (see :func:`region_tileset_files`)."""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from farm_pipeline import __version__
from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.io.gltf import crs_text as _crs_text

#: where a region in a local metric CRS (no geodetic meaning) is put on the globe:
#: (longitude, latitude) in degrees, height 0 - on the equator at the prime meridian.
DEFAULT_LONLAT = (0.0, 0.0)


def enu_to_ecef_matrix(lon_deg: float, lat_deg: float, height: float = 0.0) -> np.ndarray:
    """4x4 matrix mapping east-north-up metres at a geodetic point to ECEF (WGS84) metres."""
    from pyproj import Transformer

    tr = Transformer.from_crs("EPSG:4979", "EPSG:4978", always_xy=True)
    x, y, z = tr.transform(lon_deg, lat_deg, height)
    lam, phi = math.radians(lon_deg), math.radians(lat_deg)
    e = [-math.sin(lam), math.cos(lam), 0.0]
    n = [-math.sin(phi) * math.cos(lam), -math.sin(phi) * math.sin(lam), math.cos(phi)]
    u = [math.cos(phi) * math.cos(lam), math.cos(phi) * math.sin(lam), math.sin(phi)]
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = e, n, u, (x, y, z)
    return m


def _geodetic(crs):
    """pyproj CRS of ``crs`` if it is projected (geodetic meaning), None for local / missing."""
    if crs is None:
        return None
    from pyproj import CRS

    try:
        c = CRS.from_user_input(crs.to_wkt() if hasattr(crs, "to_wkt") else crs)
    except Exception:  # noqa: BLE001 - unparseable: treat as local metric
        return None
    if c.is_geographic:
        raise InputError("crs", "tiles must be in a projected (metric) CRS, got a geographic one")
    if not c.is_projected:
        return None
    return c


@lru_cache(maxsize=8)
def _transformers(crs_wkt: str):
    from pyproj import CRS, Transformer

    c = CRS.from_wkt(crs_wkt)
    return (Transformer.from_crs(c, "EPSG:4979", always_xy=True),
            Transformer.from_crs("EPSG:4979", "EPSG:4978", always_xy=True))


def _tile_frame_matrix(crs, x: float, y: float, delta: float = 50.0) -> np.ndarray:
    """Linearisation of ``(dx, dy, h)`` in a projected CRS at ``(x, y)`` -> ECEF (4x4)."""
    to_ll, to_ecef = _transformers(crs.to_wkt())
    xs = np.array([x, x + delta, x - delta, x, x])
    ys = np.array([y, y, y, y + delta, y - delta])
    lon, lat = to_ll.transform(xs, ys)
    ex, ey, ez = to_ecef.transform(lon, lat, np.zeros(5))
    p = np.column_stack([ex, ey, ez])
    m = np.eye(4)
    m[:3, 0] = (p[1] - p[2]) / (2 * delta)
    m[:3, 1] = (p[3] - p[4]) / (2 * delta)
    up = np.array(to_ecef.transform(lon[0], lat[0], 1.0)) - p[0]
    m[:3, 2] = up / np.linalg.norm(up)
    m[:3, 3] = p[0]
    return m


def _tile_records(tiles) -> list[tuple[str, tuple[float, float, float, float]]]:
    out = []
    for t in tiles:
        if isinstance(t, dict):
            key, b = t.get("key"), t.get("core_bounds", t.get("bounds"))
        elif isinstance(t, (tuple, list)) and len(t) == 2:
            key, b = t
        else:
            key, b = getattr(t, "key", None), getattr(t, "core_bounds", None)
        if key is None or b is None or len(b) != 4:
            raise InputError("tiles", f"each tile needs a key and (x0, y0, x1, y1) core bounds, got {t!r}")
        b = tuple(float(v) for v in b)
        if not (b[2] > b[0] and b[3] > b[1]):
            raise InputError("tiles", f"tile {key}: empty bounds {b}")
        out.append((str(key), b))
    if not out:
        raise InputError("tiles", "no tiles")
    keys = [k for k, _ in out]
    if len(set(keys)) != len(keys):
        raise InputError("tiles", "duplicate tile keys")
    return sorted(out)


def _box(cx, cy, cz, hx, hy, hz) -> list[float]:
    return [float(v) for v in (cx, cy, cz, hx, 0.0, 0.0, 0.0, hy, 0.0, 0.0, 0.0, hz)]


def region_tileset(
    tiles,
    crs,
    *,
    content_uri: str = "{key}.glb",
    height_range: tuple[float, float] = (-500.0, 9000.0),
    default_lonlat: tuple[float, float] = DEFAULT_LONLAT,
    leaf_geometric_error: float = 0.0,
    margin_m: float = 32.0,
) -> dict:
    """OGC 3D Tiles 1.1 ``tileset.json`` of a region from its tile keys and core bounds only.

    Parameters
    ----------
    tiles : iterable
        ``tiles.Tile`` objects (``key``, ``core_bounds``), dicts with ``key`` and
        ``core_bounds``/``bounds``, or ``(key, bounds)`` pairs.
    crs : object
        The imagery CRS.  Projected CRSs are placed on the globe with pyproj; a local
        metric CRS (no geodetic meaning) or None is placed at ``default_lonlat``.
    content_uri : str
        Format of a tile's content URI relative to the tileset.json (``{key}``).
    height_range : tuple
        Elevation range (m) of the bounding boxes; tile contents are never read, so the
        default covers every terrain on Earth.
    leaf_geometric_error : float
        Geometric error of the leaves (full detail).
    margin_m : float
        Horizontal margin of the boxes around the core bounds: plants and tree crowns
        anchored in the core overhang it (crown radii are clipped to
        ``MAX_CROWN_RADIUS_M`` < the default margin).

    Returns
    -------
    dict
        The tileset JSON object.  The root's ``transform`` is the east-north-up frame at
        the region origin (south-west corner of the union of the tile bounds, height 0);
        each leaf's transform maps its glb frame (after the y-up to z-up rotation of
        3D Tiles: x east, y north, z up from the tile origin) into the root frame.
    """
    recs = _tile_records(tiles)
    if not margin_m >= 0:
        raise ConfigError("margin_m", f"must be >= 0, got {margin_m}")
    zmin, zmax = (float(v) for v in height_range)
    if not zmax > zmin:
        raise ConfigError("height_range", f"needs max > min, got {height_range}")
    geo = _geodetic(crs)
    rx0 = min(b[0] for _, b in recs)
    ry0 = min(b[1] for _, b in recs)
    rx1 = max(b[2] for _, b in recs)
    ry1 = max(b[3] for _, b in recs)
    if geo is not None:
        from pyproj import Transformer

        lon, lat = Transformer.from_crs(geo, "EPSG:4979", always_xy=True).transform(rx0, ry0)
        root_m = enu_to_ecef_matrix(lon, lat, 0.0)
        placement = {"crs": _crs_text(crs), "method": "pyproj local linearisation per tile"}
    else:
        lon, lat = default_lonlat
        root_m = enu_to_ecef_matrix(lon, lat, 0.0)
        placement = {"crs": _crs_text(crs), "method": f"local metric CRS placed at default lon/lat {list(default_lonlat)}"}
    root_inv = np.linalg.inv(root_m)

    # tile grid indices
    tw = float(np.median([b[2] - b[0] for _, b in recs]))
    th = float(np.median([b[3] - b[1] for _, b in recs]))
    grid = {}
    for key, b in recs:
        c = int(round((b[0] - rx0) / tw))
        r = int(round((ry1 - b[3]) / th))
        grid[(c, r)] = (key, b)
    ncol = max(c for c, _ in grid) + 1
    nrow = max(r for _, r in grid) + 1
    span0 = 1 << int(math.ceil(math.log2(max(ncol, nrow, 1))))

    def leaf(key, b):
        w, h = b[2] - b[0], b[3] - b[1]
        if geo is not None:
            m = root_inv @ _tile_frame_matrix(geo, b[0], b[1])
        else:
            m = np.eye(4)
            m[0, 3], m[1, 3] = b[0] - rx0, b[1] - ry0
        box = _box(w / 2, h / 2, (zmin + zmax) / 2, w / 2 + margin_m, h / 2 + margin_m, (zmax - zmin) / 2)
        corners = np.array([[x, y, z, 1.0] for x in (-margin_m, w + margin_m) for y in (-margin_m, h + margin_m)
                            for z in (zmin, zmax)])
        cr = (m @ corners.T).T[:, :3]
        node = {"boundingVolume": {"box": box}, "geometricError": float(leaf_geometric_error),
                "content": {"uri": content_uri.format(key=key)},
                "transform": [float(v) for v in m.T.reshape(-1)]}
        return node, cr.min(axis=0), cr.max(axis=0)

    def build(c0, r0, span, depth):
        if span == 1:
            t = grid.get((c0, r0))
            return leaf(*t) if t is not None else None
        half = span // 2
        kids = [build(c0 + dc, r0 + dr, half, depth + 1) for dr in (0, half) for dc in (0, half)]
        kids = [k for k in kids if k is not None]
        if not kids:
            return None
        lo = np.min([k[1] for k in kids], axis=0)
        hi = np.max([k[2] for k in kids], axis=0)
        ctr, hlf = (lo + hi) / 2, (hi - lo) / 2 + 1e-3
        ge = float(leaf_geometric_error + span * max(tw, th) / 8.0)
        node = {"boundingVolume": {"box": _box(*ctr, *hlf)}, "geometricError": ge, "children": [k[0] for k in kids]}
        return node, lo, hi

    root, lo, hi = build(0, 0, span0, 0)
    if "children" not in root:  # a single tile: wrap it so the root transform is the ENU frame
        ctr, hlf = (lo + hi) / 2, (hi - lo) / 2 + 1e-3
        root = {"boundingVolume": {"box": _box(*ctr, *hlf)}, "geometricError": float(leaf_geometric_error + max(tw, th) / 8.0),
                "children": [root]}
    root["refine"] = "ADD"
    root["transform"] = [float(v) for v in root_m.T.reshape(-1)]
    return {
        "asset": {"version": "1.1", "generator": f"farm-scene {__version__}"},
        "geometricError": float(root["geometricError"] * 2.0),
        "root": root,
        "extras": {"farm_scene": {"placement": placement, "origin": [rx0, ry0, 0.0],
                                   "origin_lonlat": [float(lon), float(lat)], "tiles": len(recs),
                                   "height_range": [zmin, zmax]}},
    }



def combine_tilesets(tilesets: dict) -> dict:
    """One tileset.json for several regions: each region's root becomes a child of a root in ECEF.

    A single region is returned unchanged.  The combined root's box is the ECEF
    axis-aligned box of the regions' root boxes (after their transforms).
    """
    if not tilesets:
        raise InputError("tilesets", "nothing to combine")
    if len(tilesets) == 1:
        return next(iter(tilesets.values()))
    kids, los, his, ges = [], [], [], []
    for name in sorted(tilesets):
        r = dict(tilesets[name]["root"])
        m = np.array(r["transform"]).reshape(4, 4).T
        b = r["boundingVolume"]["box"]
        c, ax = np.array(b[:3]), np.array(b[3:]).reshape(3, 3)
        corners = np.array([c + sx * ax[0] + sy * ax[1] + sz * ax[2] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        pc = (m @ np.column_stack([corners, np.ones(8)]).T).T[:, :3]
        los.append(pc.min(0))
        his.append(pc.max(0))
        ges.append(float(tilesets[name]["geometricError"]))
        r["extras"] = {"region": name}
        kids.append(r)
    lo, hi = np.min(los, axis=0), np.max(his, axis=0)
    ctr, hlf = (lo + hi) / 2, (hi - lo) / 2 + 1e-3
    root = {"boundingVolume": {"box": _box(*ctr, *hlf)}, "geometricError": max(ges), "refine": "ADD", "children": kids}
    return {"asset": {"version": "1.1", "generator": f"farm-scene {__version__}"}, "geometricError": 2 * max(ges),
            "root": root, "extras": {"farm_scene": {"regions": sorted(tilesets)}}}
