"""The region road graph: the per-tile road graphs stitched across tile seams (issue 16, point 4).

Each tile extracts its road graph on tile + halo and keeps the edges whose midpoint lies in
its core (:func:`farm_pipeline.environment.roads.keep_in_bounds`), so near a seam the two
tiles' graphs overlap (an edge kept by one tile reaches into the other's core) or leave a gap
(the edge that crosses was dropped by the tile that drew it and the neighbour never drew it).
This module makes one connected graph of the region out of them, tile by tile:

1. **clip**: every edge of a tile is cut to the tile's core (closed box); a cut point gets a
   new *seam node*. Each tile then contributes only geometry inside its own core, so no
   stretch of road is drawn twice (no duplicated ribbons).
2. **snap**: nodes of different tiles that lie within ``snap_m`` of each other inside the
   ``snap_m`` band of an interior seam are merged into one node (union-find): the two cut
   points of a road crossing the seam, and the two copies of a junction sitting on the seam
   (a single junction, type ``Junction``).
3. **join**: dangling ends (degree 1) within ``join_m`` of an interior seam are paired with
   the nearest dangling end of another tile within ``join_m`` (greedy by distance, each end
   used once) by a ``seam_join`` edge: the gap left where the crossing edge was dropped.
4. **dedupe**: edges that collapsed (both ends merged) are dropped, and of edges joining the
   same two nodes the one with the smallest id is kept.

5. **one look per road**: a road continuing across a seam gets one width (length-weighted
   median) and one surface (length-weighted majority) over all its edges: each tile measured
   its own half, and a gravel half meeting an asphalt half was a visible step at the seam.

Ids are stable: a tile's node / edge ``i`` becomes ``tile_code << 32 | i`` (``tile_code =
row << 16 | col``), seam nodes and clipped pieces use the high bits of the low word, merged
nodes take the smallest member id, so re-running one tile changes the ids of that tile's
objects only. Road ids are unified across seams (a road continuing through a seam gets the
smallest of its per-tile road ids). The per-tile edge attributes other than the ids
(``source``, ``surface`` ...) are carried; a ``seam_join`` edge takes those of the edge it
continues. Column ``stitch`` says ``tile`` or ``seam_join``.

**Per-tile cut** (:func:`tile_cut`, asset ``tile_roads``): the region edges that reach into a
tile's tile + halo box. Every edge of the region graph lies in its owner tile's core (plus the
3 m of a snap and the 12 m of a join), so the cut reads only the owner rows of the tile and its
8 neighbours (:func:`neighbour_keys`, a parquet filter on ``tile``). The grass layer's road
mask and the scene's ribbons are drawn from the cut, so both tiles along a seam paint the
same road at the same place (one centreline, one width), and the scene clips each ribbon's
centreline to its own core: no gap, no ribbon drawn twice.

Everything here is plain geometry on GeoDataFrames (no Dagster): the region-level asset
(:mod:`assets.region`) reads the per-tile GeoParquet files one tile at a time and calls
:func:`stitch_road_graphs`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import geopandas as gpd
import numpy as np
import pandas as pd
from shapely.geometry import LineString, Point, box
from shapely.ops import unary_union

from farm_pipeline.core.errors import InputError
from farm_pipeline.core.seams import check_disjoint, interior_seams
from farm_pipeline.core.tiles import parse_tile_key

__all__ = ["TileRoads", "stitch_road_graphs", "interior_seams", "seam_breaks", "tile_code", "tile_cut",
           "neighbour_keys",
           "REGION_NODE_COLUMNS", "REGION_EDGE_COLUMNS"]

REGION_NODE_COLUMNS = ("node_id", "type", "tangent_x", "tangent_y", "seam", "tile")
REGION_EDGE_COLUMNS = ("edge_id", "u", "v", "road_id", "width_m", "stitch", "tile")
#: per-tile edge columns that are rewritten here; every other column (``source``, ``surface`` ...) is carried
_OWN_EDGE_COLUMNS = {"edge_id", "u", "v", "road_id", "width_m", "tile", "stitch"}

_SEAM_NODE = 1 << 30   # low-word flag of a node created where an edge is cut at the tile core
_PIECE_SHIFT = 24      # low word of a clipped edge: piece << 24 | edge id
_JOIN_EDGE = 1 << 31   # low-word flag of a seam_join edge
_EPS = 1e-6


def tile_code(key: str) -> int:
    """``row << 16 | col`` of a tile key (both < 65,536): the high word of the tile's region ids."""
    _, col, row = parse_tile_key(key)
    if col >= 1 << 16 or row >= 1 << 16:
        raise InputError(key, "tile column / row >= 65536 cannot be given a region-wide id")
    return (row << 16) | col


@dataclass(frozen=True)
class TileRoads:
    """One tile's road graph (``road_nodes`` / ``road_edges``) and its core bounds."""

    key: str
    core_bounds: tuple[float, float, float, float]
    nodes: gpd.GeoDataFrame
    edges: gpd.GeoDataFrame


class _UF:
    def __init__(self):
        self.p: dict[int, int] = {}

    def find(self, a: int) -> int:
        p = self.p
        p.setdefault(a, a)
        root = a
        while p[root] != root:
            root = p[root]
        while p[a] != root:
            p[a], a = root, p[a]
        return root

    def union(self, a: int, b: int) -> None:
        ra, rb = self.find(a), self.find(b)
        if ra != rb:  # the smallest id is the root: merged ids do not depend on the order
            lo, hi = (ra, rb) if ra < rb else (rb, ra)
            self.p[hi] = lo


def _clip_tile(t: TileRoads, nodes: dict, edges: list) -> None:
    """Append the tile's nodes / edges clipped to its core (see the module docstring, step 1)."""
    code = tile_code(t.key) << 32
    if len(t.edges) == 0:
        return
    for col in ("node_id", "type"):
        if col not in t.nodes.columns:
            raise InputError(f"road_nodes/{t.key}", f"missing column {col!r}")
    for col in ("edge_id", "u", "v"):
        if col not in t.edges.columns:
            raise InputError(f"road_edges/{t.key}", f"missing column {col!r}")
    if len(t.nodes) and int(t.nodes["node_id"].max()) >= _SEAM_NODE or int(t.edges["edge_id"].max()) >= 1 << _PIECE_SHIFT:
        raise InputError(f"road_edges/{t.key}", f"node ids must be < {_SEAM_NODE} and edge ids < {1 << _PIECE_SHIFT} "
                                                "to get region-wide ids")
    pos = {int(i): (float(g.x), float(g.y)) for i, g in zip(t.nodes["node_id"], t.nodes.geometry)}
    info = {int(i): (str(k), float(tx), float(ty)) for i, k, tx, ty in
            zip(t.nodes["node_id"], t.nodes["type"],
                t.nodes["tangent_x"] if "tangent_x" in t.nodes else np.ones(len(t.nodes)),
                t.nodes["tangent_y"] if "tangent_y" in t.nodes else np.zeros(len(t.nodes)))}
    core = box(*t.core_bounds)
    widths = (np.asarray(t.edges["width_m"], float) if "width_m" in t.edges.columns
              else np.full(len(t.edges), np.nan))
    road_ids = (np.asarray(t.edges["road_id"], np.int64) if "road_id" in t.edges.columns
                else np.asarray(t.edges["edge_id"], np.int64))
    extra = [c for c in t.edges.columns if c not in _OWN_EDGE_COLUMNS and c != t.edges.geometry.name]
    n_seam = 0
    order = np.argsort(np.asarray(t.edges["edge_id"], np.int64), kind="stable")
    for k in order:
        eid, u, v = int(t.edges["edge_id"].iat[k]), int(t.edges["u"].iat[k]), int(t.edges["v"].iat[k])
        g = t.edges.geometry.iat[k]
        if g is None or g.is_empty or u not in pos or v not in pos:
            if u not in pos or v not in pos:
                raise InputError(f"road_edges/{t.key}", f"edge {eid} refers to a missing node")
            continue
        inside = core.covers(g)
        pieces = [g] if inside else [p for p in _lines(g.intersection(core)) if p.length > _EPS]
        for pi, piece in enumerate(pieces):
            cs = list(piece.coords)
            ends = []
            for c in (cs[0], cs[-1]):
                hit = None
                for nid in (u, v):
                    if math.dist(c, pos[nid]) < 1e-6:
                        hit = code | nid
                        break
                if hit is None:  # a cut point on the core boundary: a seam node
                    hit = code | _SEAM_NODE | n_seam
                    n_seam += 1
                    d = np.subtract(cs[-1], cs[0])
                    d = d / (np.hypot(*d) or 1.0)
                    nodes[hit] = [c[0], c[1], "Linear", float(d[0]), float(d[1]), True, t.key]
                else:
                    nid = hit & 0xFFFFFFFF
                    kind, tx, ty = info[nid]
                    nodes[hit] = [pos[nid][0], pos[nid][1], kind, tx, ty, False, t.key]
                ends.append(hit)
            edges.append([code | (pi << _PIECE_SHIFT) | eid, ends[0], ends[1], code | int(road_ids[k]),
                          float(widths[k]), "tile", t.key, cs, {c: t.edges[c].iat[k] for c in extra}])


def _lines(g):
    if g.is_empty:
        return []
    if isinstance(g, LineString):
        return [g]
    if hasattr(g, "geoms"):
        out = []
        for p in g.geoms:
            out.extend(_lines(p))
        return out
    return []


def stitch_road_graphs(tiles, crs=None, *, snap_m: float = 3.0, join_m: float = 12.0):
    """One region road graph out of per-tile graphs (module docstring: clip, snap, join, dedupe).

    Parameters
    ----------
    tiles : iterable of TileRoads
        Every tile of the region that has a road graph (read one at a time; only the
        clipped graph of a tile is kept in memory).
    crs : CRS of the output (default: the first tile's).
    snap_m : float
        Nodes of different tiles closer than this, in the band of this width around an
        interior seam, are one node.
    join_m : float
        Dangling ends within this distance of a seam are joined to the nearest dangling end
        of another tile within this distance.

    Returns
    -------
    (nodes, edges, info) : GeoDataFrame, GeoDataFrame, dict
        Columns :data:`REGION_NODE_COLUMNS` / :data:`REGION_EDGE_COLUMNS` plus geometry,
        sorted by id; ``info`` counts what each step did.

    Raises
    ------
    InputError
        Two tiles whose cores overlap (tiles of two regions, or one tile twice), naming them.
    """
    from scipy.spatial import cKDTree

    nodes: dict[int, list] = {}
    edges: list[list] = []
    bounds, keys = [], []
    for t in tiles:
        if crs is None and t.nodes.crs is not None:
            crs = t.nodes.crs
        bounds.append(tuple(map(float, t.core_bounds)))
        keys.append(t.key)
        _clip_tile(t, nodes, edges)
    check_disjoint(list(zip(keys, bounds)), "tile cores")
    seams = interior_seams(bounds)
    info = {"tiles": len(bounds), "tile_nodes": len(nodes), "tile_edges": len(edges), "snapped": 0, "joined": 0,
            "dropped_collapsed": 0, "dropped_duplicate": 0}
    ids = np.fromiter(nodes, np.int64, len(nodes))
    xy = np.array([nodes[i][:2] for i in ids], float).reshape(-1, 2)
    tile_of = np.array([nodes[i][6] for i in ids], object)
    uf = _UF()
    if len(ids) and not seams.is_empty:
        import shapely

        dist = shapely.distance(shapely.points(xy), seams)
        band = np.flatnonzero(dist <= snap_m)
        if len(band) > 1:
            tree = cKDTree(xy[band])
            for a, b in sorted(tree.query_pairs(snap_m)):
                ia, ib = band[a], band[b]
                if tile_of[ia] != tile_of[ib]:
                    uf.union(int(ids[ia]), int(ids[ib]))
                    info["snapped"] += 1
    # merged nodes: the position of the real (non-seam) members, else of the cut points
    groups: dict[int, list[int]] = {}
    for i in ids:
        groups.setdefault(uf.find(int(i)), []).append(int(i))
    out_nodes = {}
    for root, members in groups.items():
        members.sort()
        real = [m for m in members if not nodes[m][5]] or members
        x = float(np.mean([nodes[m][0] for m in real]))
        y = float(np.mean([nodes[m][1] for m in real]))
        kinds = [nodes[m][2] for m in real]
        kind = "Junction" if "Junction" in kinds else kinds[0]
        tx, ty = nodes[real[0]][3], nodes[real[0]][4]
        out_nodes[root] = [x, y, kind, tx, ty, all(nodes[m][5] for m in members), nodes[root][6]]
    # re-point the edges, drop collapsed ones and duplicates (same two nodes)
    seen: dict[tuple[int, int], int] = {}
    kept = []
    for e in sorted(edges, key=lambda r: r[0]):
        u, v = uf.find(e[1]), uf.find(e[2])
        if u == v:
            info["dropped_collapsed"] += 1
            continue
        pair = (min(u, v), max(u, v))
        if pair in seen:
            info["dropped_duplicate"] += 1
            continue
        seen[pair] = e[0]
        cs = list(e[7])
        cs[0] = tuple(out_nodes[u][:2])
        cs[-1] = tuple(out_nodes[v][:2])
        kept.append([e[0], u, v, e[3], e[4], e[5], e[6], cs, e[8]])
    # join dangling ends across seams
    deg: dict[int, int] = {}
    for e in kept:
        deg[e[1]] = deg.get(e[1], 0) + 1
        deg[e[2]] = deg.get(e[2], 0) + 1
    for n, d in deg.items():  # a merged node where three or more edges meet is a junction
        if d >= 3 and len(groups.get(n, ())) > 1:
            out_nodes[n][2] = "Junction"
    ends = sorted(n for n, d in deg.items() if d == 1)
    edge_of = {}
    for e in kept:
        for n in (e[1], e[2]):
            if deg[n] == 1:
                edge_of[n] = e
    if len(ends) > 1 and not seams.is_empty:
        import shapely

        exy = np.array([out_nodes[n][:2] for n in ends], float)
        near = shapely.distance(shapely.points(exy), seams) <= join_m
        cand = np.flatnonzero(near)
        pairs = []
        if len(cand) > 1:
            tree = cKDTree(exy[cand])
            for a, b in tree.query_pairs(join_m):
                na, nb = ends[cand[a]], ends[cand[b]]
                if out_nodes[na][6] == out_nodes[nb][6]:
                    continue  # same owner tile: not a seam gap
                if edge_of[na][0] == edge_of[nb][0]:
                    continue
                d = float(np.hypot(*(exy[cand[a]] - exy[cand[b]])))
                pairs.append((round(d, 9), min(na, nb), max(na, nb)))
        used = set()
        for d, na, nb in sorted(pairs):
            if na in used or nb in used:
                continue
            used.update((na, nb))
            ea, eb = edge_of[na], edge_of[nb]
            w = np.nanmean([ea[4], eb[4]]) if np.isfinite([ea[4], eb[4]]).any() else float("nan")
            kept.append([(na & ~0xFFFFFFFF) | _JOIN_EDGE | (na & 0x3FFFFFFF), na, nb, min(ea[3], eb[3]), float(w),
                         "seam_join", out_nodes[na][6], [tuple(out_nodes[na][:2]), tuple(out_nodes[nb][:2])],
                         dict(ea[8])])
            info["joined"] += 1
    # road ids unified across seams: roads meeting at a merged degree-2 node or a join are one road
    ruf = _UF()
    by_node: dict[int, list[int]] = {}
    joined = set()
    for e in kept:
        by_node.setdefault(e[1], []).append(e[3])
        by_node.setdefault(e[2], []).append(e[3])
        ruf.find(e[3])
        if e[5] == "seam_join":
            joined.update((e[1], e[2]))
    for n, rs in by_node.items():
        seam_node = len(groups.get(n, ())) > 1 or n in joined
        if seam_node and len(rs) == 2 and out_nodes[n][2] != "Junction":
            ruf.union(rs[0], rs[1])
    used_nodes = sorted(by_node)
    nd = gpd.GeoDataFrame(
        {"node_id": np.asarray(used_nodes, np.int64),
         "type": [out_nodes[n][2] for n in used_nodes],
         "tangent_x": np.asarray([out_nodes[n][3] for n in used_nodes], float),
         "tangent_y": np.asarray([out_nodes[n][4] for n in used_nodes], float),
         "seam": np.asarray([out_nodes[n][5] for n in used_nodes], bool),
         "tile": [out_nodes[n][6] for n in used_nodes]},
        geometry=gpd.GeoSeries([Point(out_nodes[n][:2]) for n in used_nodes], crs=crs), crs=crs)
    kept.sort(key=lambda r: r[0])
    ed = gpd.GeoDataFrame(
        {"edge_id": np.asarray([e[0] for e in kept], np.int64),
         "u": np.asarray([e[1] for e in kept], np.int64), "v": np.asarray([e[2] for e in kept], np.int64),
         "road_id": np.asarray([ruf.find(e[3]) for e in kept], np.int64),
         "width_m": np.asarray([e[4] for e in kept], float),
         "stitch": [e[5] for e in kept], "tile": [e[6] for e in kept],
         **{c: [e[8].get(c) for e in kept] for c in sorted({c for e in kept for c in e[8]})}},
        geometry=gpd.GeoSeries([LineString(e[7]) for e in kept], crs=crs), crs=crs)
    info["roads_harmonised"] = _one_road_one_look(ed)
    info["nodes"], info["edges"] = len(nd), len(ed)
    return nd.reset_index(drop=True), ed.reset_index(drop=True), info


def _one_road_one_look(ed: gpd.GeoDataFrame) -> int:
    """A road that continues across a seam is one road: one width and one surface over all its
    edges (in place). Each tile measured them on its own side (the width from its own mask,
    the surface from its own pixels), so the two halves of one road could differ (a gravel half
    meeting an asphalt half at the seam); the length-weighted median width and the
    length-weighted majority surface (ties: the smaller name) of the road's edges are taken.
    Roads within one tile keep their per-edge values. Returns how many roads were changed."""
    if len(ed) == 0:
        return 0
    length = ed.geometry.length.to_numpy()
    changed = 0
    for rid, idx in ed.groupby("road_id").indices.items():
        if ed["tile"].iloc[idx].nunique() < 2:
            continue
        before = ed.iloc[idx][[c for c in ("width_m", "surface") if c in ed.columns]].copy()
        w = ed["width_m"].to_numpy(float)[idx]
        ok = np.isfinite(w)
        if ok.any():
            order = np.argsort(w[ok], kind="stable")
            cum = np.cumsum(length[idx][ok][order])
            med = float(w[ok][order][np.searchsorted(cum, cum[-1] / 2.0)])
            ed.iloc[idx, ed.columns.get_loc("width_m")] = med
        if "surface" in ed.columns:
            votes: dict = {}
            for sf, ln in zip(ed["surface"].iloc[idx], length[idx]):
                if isinstance(sf, str):
                    votes[sf] = votes.get(sf, 0.0) + float(ln)
            if votes:
                best = sorted(votes.items(), key=lambda kv: (-round(kv[1], 6), kv[0]))[0][0]
                ed.iloc[idx, ed.columns.get_loc("surface")] = best
        changed += not before.equals(ed.iloc[idx][before.columns])
    return changed


def neighbour_keys(key: str) -> list[str]:
    """The key of tile ``key`` and of its (up to) 8 neighbours, sorted: the owners of every
    region edge that can reach into its tile + halo box (halo < tile size)."""
    from farm_pipeline.core.tiles import tile_key

    region, col, row = parse_tile_key(key)
    return sorted(tile_key(region, c, r) for c in (col - 1, col, col + 1) for r in (row - 1, row, row + 1)
                  if c >= 0 and r >= 0)


def tile_cut(edges: gpd.GeoDataFrame, bounds) -> gpd.GeoDataFrame:
    """The region edges whose geometry meets the box ``bounds`` (a tile's tile + halo),
    whole (not clipped: the consumers clip), sorted by ``edge_id``, index reset."""
    if edges is None or len(edges) == 0:
        return edges
    import shapely

    keep = shapely.intersects(np.asarray(edges.geometry.values), box(*map(float, bounds)))
    out = edges[keep]
    if "edge_id" in out.columns:
        out = out.sort_values("edge_id", kind="stable")
    return out.reset_index(drop=True)


def seam_breaks(nodes: gpd.GeoDataFrame, edges: gpd.GeoDataFrame, seams, *, tol_m: float = 3.0,
                truth=None, truth_tol_m: float = 10.0) -> int:
    """Road edges ending within ``tol_m`` of a seam with no continuation (degree-1 nodes there).

    With ``truth`` (the truth road centrelines), only ends where a truth road crosses the seam
    within ``truth_tol_m`` count (a road that really ends near a seam is not a break).
    """
    import shapely

    if len(edges) == 0 or seams is None or seams.is_empty:
        return 0
    deg = pd.concat([edges["u"], edges["v"]]).value_counts()
    ends = nodes[nodes["node_id"].map(deg).fillna(0).to_numpy() == 1]
    if len(ends) == 0:
        return 0
    pts = shapely.points(np.c_[ends.geometry.x, ends.geometry.y])
    near = shapely.distance(pts, seams) <= tol_m
    if truth is None:
        return int(near.sum())
    crossings = unary_union([g.intersection(seams) for g in truth if g is not None and not g.is_empty])
    if crossings.is_empty:
        return 0
    return int((near & (shapely.distance(pts, crossings) <= truth_tol_m)).sum())
