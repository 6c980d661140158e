"""OGC 3D Tiles 1.1 for a region: globe placement, tileset JSON (see :func:`region_tileset_files`)."""

from __future__ import annotations

import math
import posixpath
from dataclasses import dataclass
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


def region_tileset(tiles, crs, **kw) -> dict:
    """The region's root ``tileset.json`` alone (:func:`region_tileset_files` with no external
    block tilesets unless ``block_tiles`` is given)."""
    kw.setdefault("block_tiles", None)
    return region_tileset_files(tiles, crs, **kw)[ROOT_FILE]


#: name of the root tileset in the mapping returned by :func:`region_tileset_files`
ROOT_FILE = "tileset.json"


def _rel(uri: str, from_file: str) -> str:
    """``uri`` (relative to the root tileset's folder) relative to the file ``from_file``."""
    d = posixpath.dirname(from_file)
    return posixpath.relpath(posixpath.normpath(uri), d or ".") if d else uri


def _half_diagonal(lo, hi) -> float:
    return float(np.linalg.norm((np.asarray(hi) - np.asarray(lo))[:2]) / 2.0)


def region_tileset_files(
    tiles,
    crs,
    *,
    content_uri: str = "{key}.glb",
    lod_uri: str | None = None,
    tile_info: dict | None = None,
    height_range: tuple[float, float] = (-500.0, 9000.0),
    height_offset=None,
    vertical_datum: str = "ellipsoid (not stated)",
    default_lonlat: tuple[float, float] = DEFAULT_LONLAT,
    margin_m: float = 32.0,
    block_tiles: int | None = 16,
    block_file: str = "blocks/c{col:04d}_r{row:04d}.json",
    node_lod=None,
    contents_uri: str | None = None,
) -> dict[str, dict]:
    """OGC 3D Tiles 1.1 tileset of a region: a root ``tileset.json`` plus one external tileset per block.

    The tile grid is a quadtree.  Every subtree of ``block_tiles`` x ``block_tiles`` tiles
    (a power of two) is written as its own small tileset (``block_file``) that its parent
    references as content, so the root holds only the block level (under 1 MB at 40,000
    tiles) and adding a tile rewrites the root and one block, never a 40,000-tile JSON.

    Parameters
    ----------
    tiles : iterable
        ``tiles.Tile`` objects (``key``, ``core_bounds``), dicts with ``key`` and
        ``core_bounds``/``bounds``, or ``(key, bounds)`` pairs.
    crs : object
        The imagery CRS.  Projected CRSs are placed on the globe with pyproj; a local
        metric CRS (no geodetic meaning) or None is placed at ``default_lonlat``.
    content_uri, lod_uri : str
        Formats (``{key}``) of a tile's full content and of its coarse (HLOD) content,
        relative to the root tileset's folder (rewritten relative to each block file).
    contents_uri : str, optional
        Format (``{key}``, ``{name}``) of a tile's streamed leaf contents
        (:func:`split_tile_contents`, listed in ``tile_info[key]["contents"]``).  A tile with
        them gets, below its coarse level, the ``base`` content refined by ADD into one child
        per spatial cell (each content at most :data:`MAX_CONTENT_BYTES`) instead of the
        whole scene as one content.
    tile_info : dict, optional
        Per tile key, what :func:`tile_lod` measured: ``height_range`` (min, max elevation
        of the tile's content, m) and ``geometric_error`` (m, what the coarse content leaves
        out).  A tile with info gets the coarse content refined by REPLACE into the full
        one; a tile without (its scene not built, or failed) gets ``height_range`` and
        only its full content, and is listed in ``extras.farm_scene.tiles_without_lod``.
    height_offset : callable, optional
        ``(lon, lat) -> metres`` added to every height of a tile (geoid undulation: DEM
        heights to ellipsoidal heights), evaluated at the tile centre.
    margin_m : float
        Horizontal margin of the boxes around the core bounds: plants and tree crowns
        anchored in the core overhang it (crown radii are clipped to
        ``MAX_CROWN_RADIUS_M`` < the default margin).
    node_lod : callable, optional
        ``(node_id, (col, row), span, members) -> (uri, geometric_error) | None`` makes the
        coarse content of a quadtree node above the tiles from its tiles with a LOD
        (``members``: ``(key, tile-to-root matrix, (col, row))``), e.g. with
        :func:`merge_lods`; the URI is relative to the root tileset's folder.  Such a node
        refines by REPLACE; a node without content by ADD.

    Returns
    -------
    dict
        File name (relative to the root's folder) -> tileset JSON object; the root is
        ``ROOT_FILE``.  The root's ``transform`` is the east-north-up frame at the region
        origin (south-west corner of the union of the tile bounds, ellipsoid height 0); each
        tile's transform maps its glb frame (after the y-up to z-up rotation of 3D Tiles:
        x east, y north, z up from the tile origin) into the root frame.  Bounding volumes
        are the boxes of the content they hold; an empty node's geometric error is the
        half diagonal of what it leaves out (its box), a tile's coarse content's the
        measured error, the full content's 0.
    """
    recs = _tile_records(tiles)
    info = dict(tile_info or {})
    if not margin_m >= 0:
        raise ConfigError("margin_m", f"must be >= 0, got {margin_m}")
    zmin, zmax = (float(v) for v in height_range)
    if not zmax > zmin:
        raise ConfigError("height_range", f"needs max > min, got {height_range}")
    if block_tiles is not None and (block_tiles < 1 or block_tiles & (block_tiles - 1)):
        raise ConfigError("block_tiles", f"must be a power of two, got {block_tiles}")
    geo = _geodetic(crs)
    rx0 = min(b[0] for _, b in recs)
    ry0 = min(b[1] for _, b in recs)
    rx1 = max(b[2] for _, b in recs)
    ry1 = max(b[3] for _, b in recs)
    if geo is not None:
        from pyproj import Transformer

        to_ll = Transformer.from_crs(geo, "EPSG:4979", always_xy=True)
        lon, lat = to_ll.transform(rx0, ry0)
        root_m = enu_to_ecef_matrix(lon, lat, 0.0)
        placement = {"crs": _crs_text(crs), "method": "pyproj local linearisation per tile"}
    else:
        to_ll = None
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
    files: dict[str, dict] = {}
    without_lod: list[str] = []
    lod_nodes: list[str] = []
    c0_r0 = {key: cr for cr, (key, _) in grid.items()}
    offsets = []

    def _split_leaf(key, box, parts, ti, fname, z0, z1):
        """The full detail of a tile as its streamed contents: the ``base`` content (terrain,
        roads) on the tile, below it each content of instances (a spatial cell's low plants, or
        its tall models) behind an empty tile with the cell content's own box and geometric
        error (the tallest instance it holds: what showing the base alone leaves out there), so
        a client loads a crop cell only where the crops, not the tallest tree of the tile,
        exceed its screen-space error.  The base's error is the largest of them (below the
        coarse level's, which also leaves out the terrain's detail)."""
        def cbox(p):
            lo, hi = np.array(p["lo"], float), np.array(p["hi"], float)
            lo[2], hi[2] = max(lo[2], z0), min(hi[2], z1)  # inside the tile's measured range
            c, hh = (lo + hi) / 2, np.maximum((hi - lo) / 2, 0) + 1e-3
            return _box(*c, *hh)

        uri = lambda nm: _rel(contents_uri.format(key=key, name=nm), fname)  # noqa: E731
        base = next((p for p in parts if p["name"] == "base"), None)
        cells = [p for p in parts if p["name"] != "base"]
        ge = float(ti["geometric_error"])
        tall = float(ti.get("tallest_instance_m", ge))
        top = float(max(min(tall, ge - 1e-3), 2e-3)) if cells else 0.0
        node = {"boundingVolume": {"box": box}, "refine": "ADD", "geometricError": top}
        if base is not None:
            node["content"] = {"uri": uri("base"), "boundingVolume": {"box": cbox(base)}}
        if cells:
            # a content listed without its error (an older tile_lod) gets the tile's tallest
            node["children"] = [{"boundingVolume": {"box": cbox(p)}, "refine": "ADD",
                                 "geometricError": float(min(max(float(p.get("error_m", tall)), 1e-3), top - 1e-3)),
                                 "children": [{"boundingVolume": {"box": cbox(p)}, "geometricError": 0.0,
                                               "content": {"uri": uri(p["name"])}}]} for p in cells]
        return node

    def leaf(key, b, fname):
        w, h = b[2] - b[0], b[3] - b[1]
        ti = info.get(key)
        z0, z1 = (float(v) for v in ti["height_range"]) if ti else (zmin, zmax)
        if height_offset is not None:
            clon, clat = (to_ll.transform((b[0] + b[2]) / 2, (b[1] + b[3]) / 2) if to_ll is not None
                          else default_lonlat)
            dz = float(height_offset(clon, clat))
            offsets.append(dz)
        else:
            dz = 0.0
        if geo is not None:
            m = root_inv @ _tile_frame_matrix(geo, b[0], b[1])
        else:
            m = np.eye(4)
            m[0, 3], m[1, 3] = b[0] - rx0, b[1] - ry0
        m = m @ np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, dz], [0, 0, 0, 1.0]])
        box = _box(w / 2, h / 2, (z0 + z1) / 2, w / 2 + margin_m, h / 2 + margin_m, (z1 - z0) / 2 + 1e-3)
        corners = np.array([[x, y, z, 1.0] for x in (-margin_m, w + margin_m) for y in (-margin_m, h + margin_m)
                            for z in (z0, z1)])
        cr = (m @ corners.T).T[:, :3]
        full = {"content": {"uri": _rel(content_uri.format(key=key), fname)}}
        if ti is not None and lod_uri is not None:
            child = {"boundingVolume": {"box": box}, "geometricError": 0.0, **full}
            parts = ti.get("contents") if contents_uri is not None else None
            if parts:
                child = _split_leaf(key, box, parts, ti, fname, z0, z1)
            node = {"boundingVolume": {"box": box}, "geometricError": float(ti["geometric_error"]),
                    "content": {"uri": _rel(lod_uri.format(key=key), fname)}, "refine": "REPLACE",
                    "children": [child]}
        else:
            without_lod.append(key)
            node = {"boundingVolume": {"box": box}, "geometricError": 0.0, **full}
        node["transform"] = [float(v) for v in m.T.reshape(-1)]
        return node, cr.min(axis=0), cr.max(axis=0), ([(key, m, c0_r0[key])] if ti is not None else [])

    def build(c0, r0, span, fname):
        if span == 1:
            t = grid.get((c0, r0))
            return leaf(*t, fname) if t is not None else None
        external = block_tiles is not None and span == block_tiles and span < span0
        own = block_file.format(col=c0, row=r0) if external else fname
        half = span // 2
        kids = [build(c0 + dc, r0 + dr, half, own) for dr in (0, half) for dc in (0, half)]
        kids = [k for k in kids if k is not None]
        if not kids:
            return None
        lo = np.min([k[1] for k in kids], axis=0)
        hi = np.max([k[2] for k in kids], axis=0)
        members = [mb for k in kids for mb in k[3]]
        ctr, hlf = (lo + hi) / 2, (hi - lo) / 2 + 1e-3
        child_ge = max(k[0]["geometricError"] for k in kids)
        node_id = f"L{int(math.log2(span))}_c{c0:04d}_r{r0:04d}"
        made = node_lod(node_id, (c0, r0), span, members) if node_lod is not None and members else None
        node = {"boundingVolume": {"box": _box(*ctr, *hlf)}}
        if made is not None:
            # coarse content of its tiles: the error it adds to theirs was measured by node_lod
            uri, ge = made
            node.update(geometricError=float(max(ge, child_ge + 1e-3)), refine="REPLACE",
                        content={"uri": _rel(uri, own)})
            lod_nodes.append(node_id)
        else:
            # an empty node shows nothing: what it leaves out is everything in its box
            node.update(geometricError=float(max(_half_diagonal(lo, hi), child_ge + 1e-3)), refine="ADD")
        node["children"] = [k[0] for k in kids]
        ge = node["geometricError"]
        if external:
            files[own] = {"asset": {"version": "1.1", "generator": f"farm-scene {__version__}"},
                          "geometricError": float(ge), "root": node}
            node = {"boundingVolume": node["boundingVolume"], "geometricError": float(ge),
                    "content": {"uri": _rel(own, fname)}}
        return node, lo, hi, members

    root, lo, hi, _ = build(0, 0, span0, ROOT_FILE)
    if "children" not in root or "transform" in root:  # one tile: wrap it so the root transform is the ENU frame
        ctr, hlf = (lo + hi) / 2, (hi - lo) / 2 + 1e-3
        root = {"boundingVolume": {"box": _box(*ctr, *hlf)},
                "geometricError": max(_half_diagonal(lo, hi), root["geometricError"] + 1e-3), "children": [root]}
    root.setdefault("refine", "ADD")
    root["transform"] = [float(v) for v in root_m.T.reshape(-1)]
    vd = {"datum": vertical_datum}
    if offsets:
        vd["offset_m_min_max"] = [round(min(offsets), 3), round(max(offsets), 3)]
    files[ROOT_FILE] = {
        "asset": {"version": "1.1", "generator": f"farm-scene {__version__}"},
        "geometricError": float(root["geometricError"] * 2.0),
        "root": root,
        "extras": {"farm_scene": {"placement": placement, "origin": [rx0, ry0, 0.0],
                                   "origin_lonlat": [float(lon), float(lat)], "tiles": len(recs),
                                   "height_range": [zmin, zmax], "vertical_datum": vd,
                                   "blocks": len(files), "tiles_without_lod": len(without_lod),
                                   "nodes_with_lod": len(lod_nodes),
                                   "tiles_without_lod_first": sorted(without_lod)[:20]}},
    }
    return dict(sorted(files.items()))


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


# ----------------------------------------------------------------------------- content bounds and HLOD


def glb_content_box(glb: bytes) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned box ``(lo, hi)`` of everything a glb draws, in the 3D Tiles tile frame
    (x east, y north, z up: glTF ``(x, -z, y)``), instances included (nodes of one level, which
    only translate).

    Plain meshes use their ``POSITION`` min/max; an ``EXT_mesh_gpu_instancing`` node uses
    its translations and scales with the model's extent (instances turn about the vertical
    only, so the vertical extent is exact and the horizontal one the model's radius).
    """
    from farm_pipeline.io.gltf import accessor_array, accessor_bounds, instance_trs, node_offset_scale, read_glb

    doc, binv = read_glb(glb)
    los, his = [], []
    for n in doc.get("nodes", []):
        if "mesh" not in n:
            continue
        prim = doc["meshes"][n["mesh"]]["primitives"][0]
        pmin, pmax = accessor_bounds(doc, prim["attributes"]["POSITION"])
        ext = n.get("extensions", {}).get("EXT_mesh_gpu_instancing")
        off, nsc = node_offset_scale(n)  # nodes here never rotate; scale: the dequantization's
        if ext is None:
            los.append(pmin * nsc + off)
            his.append(pmax * nsc + off)
            continue
        t, _, sc = instance_trs(doc, binv, n)
        pos = accessor_array(doc, binv, prim["attributes"]["POSITION"]).astype(np.float64)
        rad = float(np.sqrt(pos[:, 0] ** 2 + pos[:, 2] ** 2).max())
        rh = rad * np.maximum(sc[:, 0], sc[:, 2])
        ylo, yhi = t[:, 1] + np.minimum(sc[:, 1] * pmin[1], sc[:, 1] * pmax[1]), t[:, 1] + np.maximum(
            sc[:, 1] * pmin[1], sc[:, 1] * pmax[1])
        los.append(np.array([(t[:, 0] - rh).min(), ylo.min(), (t[:, 2] - rh).min()]))
        his.append(np.array([(t[:, 0] + rh).max(), yhi.max(), (t[:, 2] + rh).max()]))
    if not los:
        raise InputError("glb", "draws nothing")
    lo, hi = np.min(los, axis=0), np.max(his, axis=0)
    return np.array([lo[0], -hi[2], lo[1]]), np.array([hi[0], -lo[2], hi[1]])


def _node_tallest(doc, binv, n) -> float:
    """Largest height above its anchor of the instances of one ``EXT_mesh_gpu_instancing`` node (m)."""
    from farm_pipeline.io.gltf import accessor_array, accessor_bounds

    ext = n["extensions"]["EXT_mesh_gpu_instancing"]
    prim = doc["meshes"][n["mesh"]]["primitives"][0]
    ymax = float(accessor_bounds(doc, prim["attributes"]["POSITION"])[1][1])
    a = ext["attributes"]
    sy = accessor_array(doc, binv, a["SCALE"])[:, 1].max() if "SCALE" in a else 1.0
    return ymax * float(sy)


def tallest_instance_m(glb: bytes) -> float:
    """Largest height of an instanced model above its anchor (m): what a ground-only level leaves out."""
    from farm_pipeline.io.gltf import read_glb

    doc, binv = read_glb(glb)
    return max((_node_tallest(doc, binv, n) for n in doc.get("nodes", [])
                if "EXT_mesh_gpu_instancing" in n.get("extensions", {})), default=0.0)


#: largest 3D Tiles content file (bytes) :func:`split_tile_contents` aims at
MAX_CONTENT_BYTES = 4_000_000


@dataclass(frozen=True)
class TileContent:
    """One streamed leaf content of a tile: ``name``, glb bytes and its box ``(lo, hi)`` in the
    3D Tiles tile frame (x east, y north, z up from the tile origin)."""

    name: str
    glb: bytes
    lo: tuple
    hi: tuple
    instances: int = 0
    #: tallest instance in the content (m): what a level without it leaves out (0 for ``base``)
    error_m: float = 0.0


#: instanced models taller than this (m; trees) go into their own content per cell
#: (``<cell>.tall``), so a cell's low plants (crops, <= ~4 m) refine at their own small
#: geometric error (loaded within ~40 m of an eye-level camera at 16 px) and not at the
#: trees' (~15-25 m: ~1 km).
TALL_INSTANCE_M = 5.0


def split_tile_contents(scene_glb: bytes, tile_key: str = "", tall_m: float = TALL_INSTANCE_M) -> list[TileContent]:
    """The tile scene as streamed leaf contents: ``base`` (terrain, roads: every node without
    instances), one content per spatial cell (the ``extras.cell`` of its instanced nodes,
    :func:`farm_pipeline.scene.build.build_tile_scene`) with its models up to ``tall_m`` high,
    and one ``<cell>.tall`` with the taller ones, each with its tight box and its own geometric
    error (:attr:`TileContent.error_m`, the tallest instance it holds).

    Buffers are copied, not re-encoded (:func:`farm_pipeline.io.gltf.subset_glb`): the
    contents are byte-deterministic and hold exactly what the scene holds.
    """
    from farm_pipeline.io.gltf import read_glb, subset_glb

    doc, binv = read_glb(scene_glb)
    root = doc["nodes"][doc["scenes"][0]["nodes"][0]]
    meta = root.get("extras", {}).get("farm_scene", {})
    base, cells, err = [], {}, {}
    for ci in root.get("children", []):
        n = doc["nodes"][ci]
        if "EXT_mesh_gpu_instancing" in n.get("extensions", {}):
            h = _node_tallest(doc, binv, n)
            name = n.get("extras", {}).get("cell", "all") + (".tall" if h > tall_m else "")
            cells.setdefault(name, []).append(ci)
            err[name] = max(err.get(name, 0.0), h)
        else:
            base.append(ci)
    out = []
    for name, nodes in [("base", base), *sorted(cells.items())]:
        if not nodes:
            continue
        ex = {"farm_scene": {"tile_key": tile_key or meta.get("tile_key", ""), "content": name,
                             "origin": meta.get("origin"), "crs": meta.get("crs"), "frame": meta.get("frame")}}
        glb = subset_glb(scene_glb, nodes, name=f"{tile_key}/{name}", extras=ex)
        lo, hi = glb_content_box(glb)
        ninst = sum(int(doc["nodes"][i]["extras"].get("instance_count", 0)) for i in nodes if "extras" in doc["nodes"][i])
        out.append(TileContent(name, glb, tuple(float(v) for v in lo), tuple(float(v) for v in hi), ninst,
                               float(err.get(name, 0.0))))
    return out


#: the index of a tile's stored contents (:func:`tile_content_files`)
CONTENTS_INDEX = "index.json"


def tile_content_files(scene_glb: bytes, tile_key: str = "") -> dict[str, bytes]:
    """How a tile scene is stored: its streamed leaf contents (:func:`split_tile_contents`) as
    ``<name>.glb`` files, the very files the region tileset references, and ``index.json``
    (:data:`CONTENTS_INDEX`: the scene's root node name and extras, the contents in order with
    their boxes, instance counts and errors), so the instances are stored once; the whole tile glb
    is :func:`tile_glb_from_contents` of them.  Byte-deterministic."""
    import json

    from farm_pipeline.io.gltf import read_glb

    doc, _ = read_glb(scene_glb)
    root = doc["nodes"][doc["scenes"][doc.get("scene", 0)]["nodes"][0]]
    parts = split_tile_contents(scene_glb, tile_key)
    index = {"format": "farm-scene tile contents 1", "name": root.get("name", ""), "extras": root.get("extras"),
             "contents": [{"name": c.name, "bytes": len(c.glb), "instances": c.instances,
                           "error_m": round(c.error_m, 4), "lo": [round(v, 3) for v in c.lo],
                           "hi": [round(v, 3) for v in c.hi]} for c in parts]}
    files = {f"{c.name}.glb": c.glb for c in parts}
    files[CONTENTS_INDEX] = json.dumps(index, sort_keys=True, indent=1).encode()
    return files


def tile_glb_from_contents(read) -> bytes:
    """The whole tile glb from its stored contents (:func:`tile_content_files`); ``read(name)``
    returns the bytes of file ``name`` (a path in a folder, an object store key, ...).  Holds the
    same nodes, instances, metadata and root extras as the scene that was stored (models shared
    by several cells are stored once)."""
    import json

    from farm_pipeline.io.gltf import combine_glbs

    try:
        index = json.loads(read(CONTENTS_INDEX))
        names = [c["name"] for c in index["contents"]]
    except (ValueError, KeyError, TypeError) as exc:
        raise InputError(CONTENTS_INDEX, f"not a tile contents index: {exc}") from None
    return combine_glbs([read(f"{n}.glb") for n in names], name=index.get("name", ""), extras=index.get("extras"))


@dataclass
class TileLod:
    """The coarse (HLOD) content of one tile and what it leaves out."""

    glb: bytes
    geometric_error: float
    terrain_error_m: float
    tallest_instance_m: float
    height_range: tuple[float, float]
    contents: list = None


def _coarse_grid(surface: np.ndarray, step: int) -> tuple[np.ndarray, float]:
    """Every ``step``-th lattice height and the largest vertical error of its bilinear surface (m)."""
    n = surface.shape[0] - 1
    idx = np.arange(0, n + 1, step)
    if idx[-1] != n:
        idx = np.append(idx, n)
    g = surface[np.ix_(idx, idx)]
    k = np.arange(n + 1, dtype=np.float64)
    pos = np.interp(k, idx, np.arange(len(idx)))
    i0 = np.minimum(np.floor(pos).astype(int), len(idx) - 2)
    f = pos - i0
    # rows (j) and columns (i) interpolate the same way (square lattice)
    top = g[i0][:, i0] * (1 - f)[None, :] + g[i0][:, i0 + 1] * f[None, :]
    bot = g[i0 + 1][:, i0] * (1 - f)[None, :] + g[i0 + 1][:, i0 + 1] * f[None, :]
    approx = top * (1 - f)[:, None] + bot * f[:, None]
    return g, float(np.abs(approx - surface).max())


def _draped_gltf(png):
    """A new glTF document with one unlit-looking material textured by ``png`` (the top-down
    render draped over a coarse terrain): clamped, mip-mapped, not metallic, fully rough.
    Returns the document and the material index."""
    from farm_pipeline.io.gltf import Gltf

    gl = Gltf()
    gl.doc["samplers"] = [{"magFilter": 9729, "minFilter": 9987, "wrapS": 33071, "wrapT": 33071}]
    img = gl.add("images", {"bufferView": gl.view(png.tobytes()), "mimeType": "image/png", "name": "topdown"})
    tex = gl.add("textures", {"sampler": 0, "source": img})
    mat = gl.add("materials", {"name": "topdown", "pbrMetallicRoughness": {
        "baseColorTexture": {"index": tex}, "metallicFactor": 0.0, "roughnessFactor": 1.0}})
    return gl, mat


def tile_lod(terrain, scene_glb: bytes, texture_rgb: np.ndarray, *, grid_cells: int = 32,
             texture_px: int = 256, tile_key: str = "") -> TileLod:
    """Coarse content of a tile: its terrain on a ``grid_cells``-square grid draped with the
    top-down render (``texture_rgb``, the tile core, north up) at ``texture_px``, no instances.

    The geometric error is measured: the larger of the grid's largest vertical deviation
    from the full terrain surface and the tallest instanced model it leaves out.  The
    height range is the full content's (:func:`glb_content_box`) and the coarse one's.
    """
    import cv2

    from farm_pipeline.io.gltf import crs_text

    if grid_cells < 1:
        raise ConfigError("grid_cells", "must be >= 1")
    n = terrain.cells
    step = max(1, n // grid_cells)
    g, terr_err = _coarse_grid(np.asarray(terrain.surface, np.float64), step)
    m = g.shape[0]
    x0, y0, x1, y1 = (float(v) for v in terrain.bounds)
    u = np.linspace(0.0, 1.0, m)
    uu, vv = np.meshgrid(u, u)  # vv: row (north to south)
    # glTF frame: x east, y up, z south from the south-west corner (row 0 is the north edge)
    pos = np.column_stack([(uu * (x1 - x0)).ravel(), g.ravel(), ((vv - 1.0) * (y1 - y0)).ravel()]).astype(np.float32)
    ii = np.arange(m * m).reshape(m, m)
    a, b, c, d = ii[:-1, :-1].ravel(), ii[:-1, 1:].ravel(), ii[1:, :-1].ravel(), ii[1:, 1:].ravel()
    tri = np.concatenate([np.column_stack([a, c, b]), np.column_stack([b, c, d])]).astype(np.uint32)
    fn = np.cross(pos[tri[:, 1]].astype(np.float64) - pos[tri[:, 0]], pos[tri[:, 2]].astype(np.float64) - pos[tri[:, 0]])
    nrm = np.zeros((len(pos), 3))
    for k in range(3):
        np.add.at(nrm, tri[:, k], fn)
    nrm /= np.maximum(np.linalg.norm(nrm, axis=1, keepdims=True), 1e-12)
    uv = np.column_stack([uu.ravel(), vv.ravel()]).astype(np.float32)

    rgb = np.ascontiguousarray(np.asarray(texture_rgb)[..., :3].astype(np.uint8))
    hgt, wid = rgb.shape[:2]
    sc = min(1.0, texture_px / max(hgt, wid))
    if sc < 1.0:
        rgb = cv2.resize(rgb, (max(1, round(wid * sc)), max(1, round(hgt * sc))), interpolation=cv2.INTER_AREA)
    ok, png = cv2.imencode(".png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_PNG_COMPRESSION, 9])
    if not ok:
        raise InputError("topdown_render", "could not encode the LOD texture as PNG")

    tallest = tallest_instance_m(scene_glb)
    lo, hi = glb_content_box(scene_glb)
    # outward to the centimetre: the stored range always contains the content
    zr = (math.floor(min(lo[2], g.min()) * 100) / 100, math.ceil(max(hi[2], g.max()) * 100) / 100)
    err = float(max(terr_err, tallest))
    contents = split_tile_contents(scene_glb, tile_key)
    gl, mat = _draped_gltf(png)
    mesh = gl.mesh("terrain_lod", pos, nrm.astype(np.float32), tri, mat, uv=uv)
    extras = {"farm_scene": {"tile_key": tile_key, "crs": crs_text(terrain.crs), "origin": [x0, y0, 0.0],
                             "bounds": [x0, y0, x1, y1], "lod": {
                                 "geometric_error_m": round(err, 4), "terrain_error_m": round(terr_err, 4),
                                 "tallest_instance_m": round(tallest, 4), "grid_cells": m - 1,
                                 "height_range": [zr[0], zr[1]],
                                 # the streamed leaf contents (split_tile_contents): name -> box
                                 "contents": [{"name": c.name, "lo": [round(v, 3) for v in c.lo],
                                               "hi": [round(v, 3) for v in c.hi], "instances": c.instances,
                                               "error_m": round(c.error_m, 4)}
                                              for c in contents]}}}
    node = gl.add("nodes", {"name": tile_key or "tile", "mesh": mesh, "extras": extras})
    gl.doc["scenes"] = [{"name": tile_key or "tile", "nodes": [node]}]
    return TileLod(glb=gl.to_bytes(), geometric_error=err, terrain_error_m=terr_err, tallest_instance_m=tallest,
                   height_range=zr, contents=contents)


def lod_info(glb_head: bytes) -> dict:
    """``{"height_range", "geometric_error"}`` of a :func:`tile_lod` glb from its JSON chunk
    (``glb_head`` may be only the first bytes of the file, as far as the JSON chunk ends)."""
    import json
    import struct

    jlen = struct.unpack_from("<I", glb_head, 12)[0]
    doc = json.loads(bytes(glb_head[20:20 + jlen]))
    lod = doc["nodes"][doc["scenes"][0]["nodes"][0]]["extras"]["farm_scene"]["lod"]
    out = {"height_range": tuple(lod["height_range"]), "geometric_error": float(lod["geometric_error_m"])}
    if "contents" in lod:
        out["contents"] = lod["contents"]
        out["tallest_instance_m"] = float(lod.get("tallest_instance_m", 0.0))
    return out


# ----------------------------------------------------------------------------- vertical datum

#: geoid grids looked up offline (PROJ-data name, Debian proj-data name), per datum
_GEOID_GRIDS = {"egm96": ("us_nga_egm96_15.tif", "egm96_15.gtx")}
_DATUM_ALIASES = {"egm96": "egm96", "epsg:5773": "egm96", "ellipsoid": "ellipsoid", "wgs84": "ellipsoid",
                  "epsg:4979": "ellipsoid"}
_GRID_DIRS = ("/usr/share/proj", "/usr/local/share/proj")


def _find_grid(names) -> str | None:
    import os

    import pyproj

    dirs = [pyproj.datadir.get_data_dir(), *(os.environ.get("PROJ_DATA", "").split(os.pathsep)), *_GRID_DIRS]
    for d in dirs:
        for nm in names:
            p = os.path.join(d, nm) if d else ""
            if p and os.path.isfile(p):
                return p
    return None


def vertical_datum_of_crs(crs) -> str | None:
    """Name of the vertical datum of a compound CRS (e.g. a DEM's ``EPSG:32615+5773``), None if it has none."""
    if crs is None:
        return None
    from pyproj import CRS

    try:
        c = CRS.from_user_input(crs.to_wkt() if hasattr(crs, "to_wkt") else crs)
    except Exception:  # noqa: BLE001 - unparseable: no datum stated
        return None
    for sub in c.sub_crs_list or []:
        if sub.is_vertical:
            epsg = sub.to_epsg()
            return f"EPSG:{epsg}" if epsg else sub.name
    return None


def height_offset(vertical_datum: str | None, geoid_offset_m: float | None = None):
    """``(fn(lon, lat) -> m, description)`` turning heights in ``vertical_datum`` into ellipsoidal heights.

    ``geoid_offset_m`` (the region's documented constant undulation) wins when given.  A datum
    with an offline grid (EGM96: ``egm96_15.gtx`` from PROJ-data or Debian's ``proj-data``)
    uses PROJ's ``vgridshift``; no datum stated means the heights are taken as ellipsoidal.
    Any other datum (NAVD88, EGM2008, ...) needs ``geoid_offset_m`` (no grid ships offline).
    """
    if geoid_offset_m is not None:
        off = float(geoid_offset_m)
        return (lambda lon, lat: off), f"{vertical_datum or 'unnamed'} + geoid_offset_m {off:g} m"
    if vertical_datum is None:
        return None, "ellipsoid (not stated)"
    key = _DATUM_ALIASES.get(str(vertical_datum).strip().lower())
    if key == "ellipsoid":
        return None, "ellipsoid"
    if key is None:
        raise ConfigError("vertical_datum", f"{vertical_datum!r}: no offline geoid grid for it; set geoid_offset_m "
                                            f"(ellipsoidal minus {vertical_datum} height, m) in the region config")
    grid = _find_grid(_GEOID_GRIDS[key])
    if grid is None:
        raise ConfigError("vertical_datum", f"{vertical_datum!r}: geoid grid {_GEOID_GRIDS[key]} not found (install "
                                            "Debian proj-data or PROJ-data) - or set geoid_offset_m")
    tr = _geoid_transformer(grid)

    def fn(lon, lat):
        return float(tr.transform(lon, lat, 0.0)[2])

    return fn, f"{key.upper()} via {grid.rsplit('/', 1)[-1]}"


@lru_cache(maxsize=4)
def _geoid_transformer(grid: str):
    from pyproj import Transformer

    return Transformer.from_pipeline(f"+proj=vgridshift +grids={grid} +multiplier=1")


# ----------------------------------------------------------------------------- HLOD above the tiles


def lod_grid(glb: bytes) -> tuple[np.ndarray, np.ndarray, float]:
    """The terrain grid ``(m, m, 3)`` (tile frame, z up) and texture ``(H, W, 3)`` of a :func:`tile_lod`
    glb, and its geometric error."""
    import cv2

    from farm_pipeline.io.gltf import accessor_array, read_glb

    doc, binv = read_glb(glb)
    node = doc["nodes"][doc["scenes"][0]["nodes"][0]]
    prim = doc["meshes"][node["mesh"]]["primitives"][0]
    p = accessor_array(doc, binv, prim["attributes"]["POSITION"]).astype(np.float64)
    m = int(round(math.sqrt(len(p))))
    zup = np.column_stack([p[:, 0], -p[:, 2], p[:, 1]]).reshape(m, m, 3)
    bv = doc["bufferViews"][doc["images"][0]["bufferView"]]
    png = np.frombuffer(binv, np.uint8, count=bv["byteLength"], offset=bv.get("byteOffset", 0))
    rgb = cv2.cvtColor(cv2.imdecode(png, cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
    return zup, rgb, float(node["extras"]["farm_scene"]["lod"]["geometric_error_m"])


def merge_lods(members, origin_cr: tuple[int, int], span: int, *, tile_px: int = 256, min_px: int = 8,
               name: str = "") -> tuple[bytes, float]:
    """Coarse content of a quadtree node covering ``span`` x ``span`` tiles from its tiles' LODs.

    ``members``: ``(tile-to-root matrix, grid, rgb, geometric_error, (col, row))`` per tile with
    a LOD (:func:`lod_grid`).  Every tile's grid is thinned by ``span`` and its texture
    shrunk to ``max(min_px, tile_px // span)`` in one mosaic texture; positions are in the
    root frame around the node's centre (glTF node translation).  The geometric error is
    measured: the largest child error plus the largest vertical error of the thinned grids
    against the tiles' grids, and at least the texel size on the ground (detail the
    mosaic leaves out).

    Returns ``(glb bytes, geometric error)``.
    """
    import cv2

    tpx = max(int(min_px), int(tile_px) // int(span))
    c0, r0 = origin_cr
    mosaic = np.zeros((span * tpx, span * tpx, 3), np.uint8)
    pos_l, uv_l, tri_l, errs, texel = [], [], [], [], 0.0
    nv = 0
    for m, grid, rgb, ge, (c, r) in members:
        g = grid.shape[0]
        step = min(int(span), g - 1)
        sub, err = _coarse_grid(grid[:, :, 2], step)
        idx = np.arange(0, g, step)
        if idx[-1] != g - 1:
            idx = np.append(idx, g - 1)
        xy = grid[np.ix_(idx, idx)][:, :, :2]
        k = len(idx)
        local = np.column_stack([xy.reshape(-1, 2), sub.reshape(-1), np.ones(k * k)])
        w = (m @ local.T).T[:, :3]
        pos_l.append(w)
        u = idx / (g - 1)
        uu, vv = np.meshgrid(u, u)
        ox, oy = (c - c0) * tpx, (r - r0) * tpx
        uv_l.append(np.column_stack([(ox + uu.ravel() * tpx) / mosaic.shape[1], (oy + vv.ravel() * tpx) / mosaic.shape[0]]))
        ii = np.arange(k * k).reshape(k, k) + nv
        a, b, cc, d = ii[:-1, :-1].ravel(), ii[:-1, 1:].ravel(), ii[1:, :-1].ravel(), ii[1:, 1:].ravel()
        tri_l.append(np.concatenate([np.column_stack([a, cc, b]), np.column_stack([b, cc, d])]))
        nv += k * k
        mosaic[oy:oy + tpx, ox:ox + tpx] = cv2.resize(np.ascontiguousarray(rgb), (tpx, tpx), interpolation=cv2.INTER_AREA)
        width = float(np.linalg.norm(grid[0, -1, :2] - grid[0, 0, :2]))
        texel = max(texel, width / tpx)
        errs.append(ge + err)
    w = np.concatenate(pos_l)
    ctr = (w.min(0) + w.max(0)) / 2
    rel = w - ctr
    pos = np.column_stack([rel[:, 0], rel[:, 2], -rel[:, 1]]).astype(np.float32)
    tri = np.concatenate(tri_l).astype(np.uint32)
    fn = np.cross(pos[tri[:, 1]].astype(np.float64) - pos[tri[:, 0]], pos[tri[:, 2]].astype(np.float64) - pos[tri[:, 0]])
    nrm = np.zeros((len(pos), 3))
    for j in range(3):
        np.add.at(nrm, tri[:, j], fn)
    nrm /= np.maximum(np.linalg.norm(nrm, axis=1, keepdims=True), 1e-12)
    ok, png = cv2.imencode(".png", cv2.cvtColor(mosaic, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_PNG_COMPRESSION, 9])
    if not ok:
        raise InputError("tile_lod", "could not encode the node texture as PNG")
    ge = float(max(max(errs), texel))
    gl, mat = _draped_gltf(png)
    mesh = gl.mesh("terrain_lod", pos, nrm.astype(np.float32), tri, mat, uv=np.concatenate(uv_l).astype(np.float32))
    node = gl.add("nodes", {"name": name or "node", "mesh": mesh,
                            "translation": [float(ctr[0]), float(ctr[2]), float(-ctr[1])],
                            "extras": {"farm_scene": {"lod": {"geometric_error_m": round(ge, 4), "span_tiles": span,
                                                              "tiles": len(members), "texel_m": round(texel, 4)}}}})
    gl.doc["scenes"] = [{"name": name or "node", "nodes": [node]}]
    return gl.to_bytes(), ge
