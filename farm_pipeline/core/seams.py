"""Tile seams of a region: the segments shared by two tile cores (issue 16).

A seam is where two tile cores meet; the region's outer edge is not a seam. Region-level
steps (the road graph stitch, the region render's seam measure, the seam benchmarks) use
this one definition.
"""

from __future__ import annotations

__all__ = ["seam_segments", "interior_seams", "check_disjoint", "overlapping"]


def overlapping(named_bounds, tol: float = 1e-6) -> list[tuple[str, str]]:
    """Pairs ``(name_a, name_b)`` (sorted) of boxes ``(name, (x0, y0, x1, y1))`` whose interiors
    overlap by more than ``tol`` in area: tiles of one region grid never do, so an overlap means
    tiles of two regions (or a tile twice) were given to one region-level step."""
    import numpy as np
    import shapely

    items = [(str(n), tuple(map(float, b))) for n, b in named_bounds]
    if len(items) < 2:
        return []
    boxes = shapely.box(*np.asarray([b for _, b in items], float).T)
    tree = shapely.STRtree(boxes)
    ia, ib = tree.query(boxes, predicate="intersects")
    out = set()
    for a, b in zip(ia.tolist(), ib.tolist()):
        if a < b and shapely.area(shapely.intersection(boxes[a], boxes[b])) > tol:
            out.add(tuple(sorted((items[a][0], items[b][0]))))
    return sorted(out)


def check_disjoint(named_bounds, what: str = "tiles") -> None:
    """Raise :class:`~farm_pipeline.core.errors.InputError` naming the first two ``what`` whose
    boxes overlap (:func:`overlapping`): a region-level merge needs the tiles of one region."""
    from farm_pipeline.core.errors import InputError

    pairs = overlapping(named_bounds)
    if pairs:
        a, b = pairs[0]
        more = f" (and {len(pairs) - 1} more pair(s))" if len(pairs) > 1 else ""
        raise InputError(a, f"overlaps {b}{more}: {what} of one region never overlap; two regions whose tiles "
                            "overlap are processed separately, never merged")


def seam_segments(bounds, tol: float = 1e-6) -> list[tuple[str, float, float, float]]:
    """``("v", x, y0, y1)`` / ``("h", y, x0, x1)`` for every stretch shared by two core boxes.

    ``bounds``: the tile cores ``(x0, y0, x1, y1)`` (CRS units, y up). Sorted, so the result
    does not depend on the order of the tiles.
    """
    bl = [tuple(map(float, b)) for b in bounds]
    by_x0: dict[float, list] = {}
    by_y0: dict[float, list] = {}
    for b in bl:
        by_x0.setdefault(round(b[0], 6), []).append(b)
        by_y0.setdefault(round(b[1], 6), []).append(b)
    out = []
    for a in bl:
        for b in by_x0.get(round(a[2], 6), []):  # b is right of a
            lo, hi = max(a[1], b[1]), min(a[3], b[3])
            if hi - lo > tol:
                out.append(("v", a[2], lo, hi))
        for b in by_y0.get(round(a[3], 6), []):  # b is above a (y up)
            lo, hi = max(a[0], b[0]), min(a[2], b[2])
            if hi - lo > tol:
                out.append(("h", a[3], lo, hi))
    return sorted(out)


def interior_seams(bounds, tol: float = 1e-6):
    """The seams as one shapely ``MultiLineString`` (empty for a single tile)."""
    from shapely.geometry import LineString, MultiLineString

    segs = [LineString([(at, lo), (at, hi)]) if k == "v" else LineString([(lo, at), (hi, at)])
            for k, at, lo, hi in seam_segments(bounds, tol)]
    return MultiLineString(segs) if segs else MultiLineString()
