"""Region-wide fields (issue 16, docs/REGION.md section 5): one decision per field, whatever tiles it spans.

Every tile segments and classifies its own tile + halo (sec. 4, 5.1), so a field crossing a
seam is seen by two (or four) tiles, each of which would decide its crop, ground colour and
rows alone.  This module merges those views into **region fields** and decides, once per
region field:

* the crop, template (subcategory) and ground colour (sec. 5.1) — the paper's L = (R_s, P_l,
  M_n) of eq. (2) is one layout per field M_n, so one s and one P_l per field;
* the row direction (sec. 5.2.1: the orientation map O_n of the *whole* field) and the row
  lattice: straight rows at the crop's spacing (sec. 5.2.2), laid on lines anchored in region
  coordinates, so two tiles produce the same polylines and rows continue across the seam;
* the field's layout edits (row / plant spacing, growth stage, vitality offset; paper
  sec. 7), so an edit of one part of the field applies to all of it.

Merge rule.  Two neighbouring tiles label the same ground pixels in the overlap of their
halos (a strip ``2 * halo`` wide along the seam, or a square at a corner).  Tile A's field
``a`` and tile B's field ``b`` are the same field when they share at least ``min_px`` pixels
there and at least ``min_share`` of the smaller of the two's pixels in the strip.  Members are
joined by union-find; a region field's id is the smallest member's region-wide id
(``road_region.tile_code(key) << 32 | field_id``, docs/REGION.md section 2), so ids are stable
when tiles are added or re-run.  A region field **crosses** a seam when members in two or more
tiles own core pixels; only crossing fields get region decisions (the others stay per-tile,
exactly as before).

Decisions of a crossing field (pure functions of the members' phase-A evidence, so the result
does not depend on the order the tiles were read in):

* representative member: the largest (core pixels) member whose crop was edited by the user,
  else the largest member of the crop with the most core pixels (area-weighted vote; ties by
  crop name); crop, subcategory and ground colour are the representative's;
* row angle: the confidence-weighted doubled-angle mean of the orientation map over the
  members' core pixels (the field-wide structure of sec. 5.2.1); without any orientation
  signal, the longest boundary edge of the representative's core part (the boundary-following
  default of sec. 5.2.2);
* layout edits: per key, the value of the largest member that has one.

Bad input: tiles must share one pixel grid (windows of one raster: the region's); a tile with
a different pixel size or a misaligned transform is refused with a clear error, never merged.
Fields touching the region's outer edge are clipped there (the outer edge is not a seam).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from farm_pipeline.core.errors import InputError

__all__ = ["TileFieldView", "merge_region_fields", "COLUMNS", "EDIT_KEYS", "region_field_id"]

#: the layout-edit keys a region field shares between its members
EDIT_KEYS = ("row_spacing_m", "plant_spacing_m", "growth_stage", "vitality_offset")

COLUMNS = ["tile", "field_id", "region_field_id", "crossing", "n_tiles", "core_px", "crop", "subcategory",
           "ground_r", "ground_g", "ground_b", "crop_edited", "row_angle", "row_coherence", "edit"]


def region_field_id(key: str, field_id: int) -> int:
    """Region-wide id of tile ``key``'s field ``field_id`` (docs/REGION.md section 2)."""
    from farm_pipeline.environment.road_region import tile_code

    return (tile_code(key) << 32) | int(field_id)


@dataclass
class TileFieldView:
    """What one tile knows of its fields (phase A artifacts).

    ``field_ids``: the layer masks' ``field_id`` band over tile + halo; ``transform``: its
    affine (the region's pixel grid); ``core``: ``(row slice, col slice)`` of the core in it;
    ``classes``: the tile's ``field_subcategories`` table (``field_id, crop, subcategory,
    ground_r/g/b, edited``); ``angle`` / ``confidence``: its orientation map (or ``None``);
    ``edits``: ``{field_id: {key: value}}`` of the layout edits resolved in this tile.
    """

    key: str
    field_ids: np.ndarray
    transform: object
    core: tuple
    classes: pd.DataFrame
    angle: np.ndarray | None = None
    confidence: np.ndarray | None = None
    edits: dict = field(default_factory=dict)


class _UF:
    def __init__(self):
        self.p: dict = {}

    def find(self, a):
        self.p.setdefault(a, a)
        while self.p[a] != a:
            self.p[a] = self.p[self.p[a]]
            a = self.p[a]
        return a

    def union(self, a, b):
        ra, rb = self.find(a), self.find(b)
        if ra != rb:
            lo, hi = (ra, rb) if ra < rb else (rb, ra)
            self.p[hi] = lo


def _offset(a: TileFieldView, b: TileFieldView) -> tuple[int, int]:
    """Integer (col, row) offset of b's raster in a's pixel frame; refuses misaligned grids."""
    ta, tb = a.transform, b.transform
    if not (math.isclose(ta.a, tb.a, rel_tol=1e-9) and math.isclose(ta.e, tb.e, rel_tol=1e-9)
            and ta.b == tb.b == ta.d == tb.d == 0):
        raise InputError(b.key, f"pixel grid differs from {a.key}'s ({tb.a}, {tb.e} vs {ta.a}, {ta.e}): "
                                "tiles of one region must be windows of one raster")
    dc, dr = (tb.c - ta.c) / ta.a, (tb.f - ta.f) / ta.e
    if abs(dc - round(dc)) > 1e-6 or abs(dr - round(dr)) > 1e-6:
        raise InputError(b.key, f"not aligned with {a.key}'s pixel grid (offset {dc:.3f}, {dr:.3f} px)")
    return int(round(dc)), int(round(dr))


def _pair_overlaps(a: TileFieldView, b: TileFieldView, min_px: int, min_share: float):
    """Member pairs ``(a_id, b_id)`` of the same field in the overlap of a's and b's rasters."""
    dc, dr = _offset(a, b)
    Ha, Wa = a.field_ids.shape
    Hb, Wb = b.field_ids.shape
    c0, c1 = max(0, dc), min(Wa, dc + Wb)
    r0, r1 = max(0, dr), min(Ha, dr + Hb)
    if c1 <= c0 or r1 <= r0:
        return []
    la = a.field_ids[r0:r1, c0:c1].astype(np.int64).ravel()
    lb = b.field_ids[r0 - dr:r1 - dr, c0 - dc:c1 - dc].astype(np.int64).ravel()
    na = dict(zip(*np.unique(la[la > 0], return_counts=True)))
    nb = dict(zip(*np.unique(lb[lb > 0], return_counts=True)))
    both = (la > 0) & (lb > 0)
    if not both.any():
        return []
    pairs, n = np.unique(np.stack([la[both], lb[both]], axis=1), axis=0, return_counts=True)
    out = []
    for (ia, ib), k in zip(pairs, n):
        if k >= min_px and k >= min_share * min(na[ia], nb[ib]):
            out.append((int(ia), int(ib)))
    return out


def _member_stats(v: TileFieldView) -> dict[int, dict]:
    """Core pixels, orientation sums and classes of every field of a tile."""
    rs, cs = v.core
    core = v.field_ids[rs, cs].astype(np.int64)
    ids, npx = np.unique(core[core > 0], return_counts=True)
    stats = {int(f): {"core_px": int(k), "c": 0.0, "cs": 0.0, "sn": 0.0} for f, k in zip(ids, npx)}
    if v.angle is not None and v.confidence is not None and len(ids):
        a = np.asarray(v.angle, np.float64)[rs, cs]
        c = np.asarray(v.confidence, np.float64)[rs, cs]
        sel = core > 0
        lab = core[sel]
        cc, aa = np.where(np.isfinite(c[sel]), c[sel], 0.0), np.nan_to_num(a[sel])
        idx = np.searchsorted(ids, lab)
        for name, w in (("c", cc), ("cs", cc * np.cos(2 * aa)), ("sn", cc * np.sin(2 * aa))):
            sums = np.bincount(idx, weights=w, minlength=len(ids))
            for j, f in enumerate(ids):
                stats[int(f)][name] = float(sums[j])
    cl = v.classes
    if cl is not None and len(cl):
        for r in cl.itertuples():
            s = stats.setdefault(int(r.field_id), {"core_px": 0, "c": 0.0, "cs": 0.0, "sn": 0.0})
            s.update(crop=str(r.crop) if isinstance(r.crop, str) else None,
                     subcategory=str(r.subcategory) if isinstance(r.subcategory, str) else None,
                     ground=tuple(float(getattr(r, f"ground_{ch}", np.nan)) for ch in "rgb"),
                     edited=bool(getattr(r, "edited", False)))
    return stats


def _edge_boundary_angles(v: TileFieldView) -> dict[int, float]:
    """Longest-boundary direction of the core part of every field touching the core's edge
    (only those can cross a seam): the fallback row direction of a field without signal."""
    from scipy import ndimage

    from farm_pipeline.fields.layout import longest_boundary_direction

    rs, cs = v.core
    core = v.field_ids[rs, cs].astype(np.int64)
    edge = np.unique(np.concatenate([core[0], core[-1], core[:, 0], core[:, -1]]))
    out = {}
    objs = ndimage.find_objects(np.where(np.isin(core, edge[edge > 0]), core, 0))
    for i, sl in enumerate(objs):
        if sl is not None:
            out[i + 1] = float(longest_boundary_direction(core[sl] == i + 1) % math.pi)
    return out


def merge_region_fields(views, *, min_px: int = 20, min_share: float = 0.5) -> tuple[pd.DataFrame, dict]:
    """Merge the tiles' fields across seams and decide each crossing field once (module docstring).

    ``views``: :class:`TileFieldView` of the tiles of one region, or an iterator of them
    sorted by (row, col) (e.g. read one at a time from the artifacts): the label rasters of
    the current and the previous row of tiles only are kept, so a region of any size merges
    in the memory of two tile rows.  Returns ``(table, stats)``: one row per member of a
    region field with two or more members (:data:`COLUMNS`), sorted by tile and field id;
    ``stats``: counts (``tiles``, ``members``, ``region_fields``, ``crossing``).

    Raises :class:`InputError` for a tile given twice, a tile off the region's pixel grid or
    tiles of two regions.
    """
    from farm_pipeline.core.tiles import parse_tile_key

    uf = _UF()
    stats: dict[str, dict] = {}
    fallback: dict[str, dict] = {}
    edits: dict[str, dict] = {}
    held: dict[tuple, TileFieldView] = {}  # (col, row) -> view of the last two tile rows
    last = first_region = None
    for v in views:
        region, col, row = parse_tile_key(v.key)
        if first_region is None:
            first_region = region
        elif region != first_region:
            raise InputError(v.key, f"a tile of region {region!r} given with the tiles of {first_region!r}: regions "
                                    "are merged separately (two regions whose tiles overlap are never merged)")
        if v.key in stats:
            raise InputError(v.key, "a tile was given twice")
        if last is not None and (row, col) < last:
            raise InputError(v.key, "tiles must come sorted by (row, col)")
        last = (row, col)
        for (c, r) in list(held):
            if r < row - 1:
                del held[(c, r)]
        for (c, r), b in sorted(held.items()):
            if max(abs(c - col), abs(r - row)) == 1:
                for ib, iv in _pair_overlaps(b, v, min_px, min_share):
                    uf.union(region_field_id(b.key, ib), region_field_id(v.key, iv))
        stats[v.key] = _member_stats(v)
        fallback[v.key] = _edge_boundary_angles(v)
        edits[v.key] = dict(v.edits or {})
        held[(col, row)] = v
    held.clear()
    groups: dict[int, list] = {}
    for m in list(uf.p):
        groups.setdefault(uf.find(m), []).append(m)
    member_of = {}
    for k in stats:
        tc = region_field_id(k, 0)
        for fid in stats[k]:
            member_of[tc | fid] = (k, fid)
    rows = []
    n_cross = 0
    for rid in sorted(groups):
        mem = sorted(member_of[m] for m in groups[rid] if m in member_of)
        if len(mem) < 2:
            continue
        st = [(k, f, stats[k][f]) for k, f in mem]
        owning = {k for k, f, s in st if s["core_px"] > 0}
        crossing = len(owning) >= 2
        n_cross += crossing
        rep = _representative(st)
        rs = rep[2]
        C = sum(s["c"] for _, _, s in st)
        S2 = sum(s["sn"] for _, _, s in st)
        C2 = sum(s["cs"] for _, _, s in st)
        if C > 1e-9:
            ang = float((0.5 * math.atan2(S2, C2)) % math.pi)
            coh = float(math.hypot(S2, C2) / C)
        else:
            ang, coh = float(fallback[rep[0]].get(rep[1], 0.0)), 0.0
        edit = {}
        for k, f, s in sorted(st, key=lambda t: (-t[2]["core_px"], t[0], t[1])):
            for key, val in (edits[k].get(f) or {}).items():
                if key in EDIT_KEYS and val is not None and key not in edit:
                    edit[key] = val
        g = rs.get("ground", (np.nan,) * 3)
        for k, f, s in st:
            rows.append((k, f, rid, crossing, len(owning), s["core_px"], rs.get("crop"), rs.get("subcategory"),
                         g[0], g[1], g[2], bool(rs.get("edited", False)), ang, coh,
                         json.dumps(edit, sort_keys=True)))
    df = pd.DataFrame(rows, columns=COLUMNS)
    df = df.astype({"field_id": "int64", "region_field_id": "int64", "n_tiles": "int64", "core_px": "int64",
                    "ground_r": "float64", "ground_g": "float64", "ground_b": "float64",
                    "row_angle": "float64", "row_coherence": "float64", "crossing": "bool", "crop_edited": "bool"})
    df = df.sort_values(["tile", "field_id"]).reset_index(drop=True)
    return df, {"tiles": len(stats), "members": int(len(df)),
                "region_fields": int(df["region_field_id"].nunique()) if len(df) else 0, "crossing": int(n_cross)}


def _representative(st):
    """The member whose crop / template / ground colour the region field takes (module docstring)."""
    edited = [t for t in st if t[2].get("edited") and t[2]["core_px"] > 0]
    if edited:
        return min(edited, key=lambda t: (-t[2]["core_px"], t[0], t[1]))
    votes: dict = {}
    for k, f, s in st:
        if s.get("crop") is not None:
            votes[s["crop"]] = votes.get(s["crop"], 0) + s["core_px"]
    if not votes:
        return min(st, key=lambda t: (-t[2]["core_px"], t[0], t[1]))
    crop = min(votes, key=lambda c: (-votes[c], c))
    return min((t for t in st if t[2].get("crop") == crop), key=lambda t: (-t[2]["core_px"], t[0], t[1]))


def apply_region_fields(classes, region: pd.DataFrame | None, key: str):
    """A tile's field table (``field_subcategories``) with the region decisions of its crossing fields.

    Adds ``region_field_id`` (the tile-local field's own region-wide id where it is merged with
    nothing), ``crossing``, ``row_angle`` (NaN: decided per tile) and ``region_edit`` (JSON of the
    field's merged layout edits); replaces ``crop``, ``subcategory`` and ``ground_r/g/b`` of the
    crossing fields by the region's.  ``region``: the rows of the region table for this tile
    (``None`` or empty: no region decisions, the tile's own).
    """
    out = classes.copy()
    fids = out["field_id"].astype("int64") if len(out) else pd.Series(dtype="int64")
    out["region_field_id"] = [region_field_id(key, int(f)) for f in fids]
    out["crossing"] = False
    out["row_angle"] = np.nan
    out["region_edit"] = "{}"
    if region is None or not len(region) or not len(out):
        return out
    reg = region[(region["tile"] == key) & region["crossing"]].set_index("field_id")
    idx = {int(f): i for i, f in enumerate(fids)}
    for fid, r in reg.iterrows():
        i = idx.get(int(fid))
        if i is None:
            continue
        row = out.index[i]
        out.loc[row, ["region_field_id", "crossing", "row_angle", "region_edit"]] = [
            int(r["region_field_id"]), True, float(r["row_angle"]), str(r["edit"])]
        if isinstance(r["crop"], str):
            out.loc[row, "crop"] = r["crop"]
        if isinstance(r["subcategory"], str):
            out.loc[row, "subcategory"] = r["subcategory"]
        for ch in "rgb":
            if f"ground_{ch}" in out.columns and np.isfinite(r[f"ground_{ch}"]):
                out.loc[row, f"ground_{ch}"] = float(r[f"ground_{ch}"])
    out["crossing"] = out["crossing"].astype(bool)
    out["region_field_id"] = out["region_field_id"].astype("int64")
    return out


def region_lattice(tile_fields, anchor_px) -> dict[int, tuple[float, float, float]]:
    """``{field_id: (row angle, anchor col, anchor row)}`` of a tile's crossing fields, for
    :func:`farm_pipeline.fields.layout.layout_fields` ``lattice``: ``anchor_px`` is the
    region raster's origin in the tile's pixel frame, the same point for every tile."""
    if tile_fields is None or not len(tile_fields) or "crossing" not in tile_fields:
        return {}
    ac, ar = (float(v) for v in anchor_px)
    sel = tile_fields[tile_fields["crossing"].astype(bool)]
    return {int(f): (float(a), ac, ar) for f, a in zip(sel["field_id"], sel["row_angle"]) if np.isfinite(a)}


def region_layout_edits(tile_fields) -> dict[int, dict]:
    """``{field_id: edits}`` of a tile's crossing fields (the region field's merged layout edits)."""
    if tile_fields is None or not len(tile_fields) or "region_edit" not in tile_fields:
        return {}
    out = {}
    for f, c, e in zip(tile_fields["field_id"], tile_fields["crossing"], tile_fields["region_edit"]):
        if bool(c):
            d = json.loads(e) if isinstance(e, str) and e else {}
            if d:
                out[int(f)] = d
    return out
