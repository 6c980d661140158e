"""Simple building models of the farmsteads (issue 21 item 5, an extension beyond the paper).

Each ``kind == "building"`` row of the ``farmsteads`` asset
(:func:`farm_pipeline.environment.farmsteads.farmsteads`) becomes a closed, flat-shaded mesh:

* walls: the footprint extruded from ``base_sink_m`` below its lowest ground point (so no
  gap shows on a slope) to ``eave_m`` above its highest ground point;
* roof by ``shape``: ``gable`` (the footprint is a rectangle: two planes meeting at a
  ridge along the long side at ``height_m``, two vertical gable ends), ``round`` (a cone
  rising to ``height_m``: grain bins, silos), ``flat`` (the footprint triangulated,
  constrained Delaunay, at ``eave_m``);
* colours: the roof in the row's ``red, green, blue`` (the image colour inside the
  footprint), the walls a blend of it with a light neutral (``WALL_COLOUR``), since the
  image shows no walls.

Only anchored buildings (representative point in the tile core) are drawn, whole, so a
building across a tile seam is drawn once.
"""

from __future__ import annotations

import numpy as np

from farm_pipeline.core.errors import InputError

__all__ = ["building_meshes", "WALL_COLOUR", "BUILDING_COLUMNS"]

#: sRGB 0..1 wall colour the roof colour is blended with (share ``wall_blend``)
WALL_COLOUR = (0.82, 0.80, 0.74)
BUILDING_COLUMNS = ("geometry", "kind", "shape", "eave_m", "height_m", "red", "green", "blue")


def _ring(poly) -> np.ndarray:
    """Exterior ring (counter-clockwise, no repeated end point)."""
    from shapely.geometry.polygon import orient

    c = np.asarray(orient(poly, 1.0).exterior.coords)[:-1]
    keep = np.r_[True, np.linalg.norm(np.diff(c, axis=0), axis=1) > 1e-6]
    return c[keep]


def building_meshes(farmsteads, terrain, *, base_sink_m: float = 0.3, wall_blend: float = 0.6):
    """World-coordinate meshes of the buildings (a :class:`farm_pipeline.scene.build.RoadMesh`:
    positions, linear-light RGBA colours, triangles; each face has its own vertices, so the
    viewer's normals are face normals)."""
    import shapely

    from farm_pipeline.scene.build import RoadMesh, _srgb8_to_linear8
    from farm_pipeline.scene.terrain import terrain_height

    empty = RoadMesh(np.zeros((0, 3)), np.zeros((0, 4), np.uint8), np.zeros((0, 3), np.uint32))
    if farmsteads is None or len(farmsteads) == 0:
        return empty
    missing = [c for c in BUILDING_COLUMNS if c not in farmsteads.columns]
    if missing:
        raise InputError("farmsteads", f"needs columns {missing}")
    b = farmsteads[farmsteads["kind"] == "building"]
    if "anchored" in b.columns:
        b = b[b["anchored"].astype(bool)]
    pos, col, tri = [], [], []
    nv = 0

    def add(verts, faces, rgb):
        nonlocal nv
        v = np.asarray(verts, np.float64)
        f = np.asarray(faces, np.int64)
        # each triangle its own three vertices (flat shading)
        pv = v[f].reshape(-1, 3)
        pos.append(pv)
        c = np.r_[_srgb8_to_linear8(np.clip(rgb, 0, 1)), 255].astype(np.uint8)
        col.append(np.tile(c, (len(pv), 1)))
        tri.append(nv + np.arange(len(pv), dtype=np.int64).reshape(-1, 3))
        nv += len(pv)

    for g, shp, eave, height, r, gg, bb in zip(b.geometry.values, b["shape"], b["eave_m"], b["height_m"],
                                                b["red"], b["green"], b["blue"]):
        if g is None or g.is_empty or g.geom_type != "Polygon" or not np.isfinite([eave, height]).all():
            continue
        roof = np.array([r, gg, bb], np.float64) / 255.0
        if not np.isfinite(roof).all():
            roof = np.array(WALL_COLOUR)
        wall = (1 - wall_blend) * roof + wall_blend * np.asarray(WALL_COLOUR)
        ring = _ring(g)
        if len(ring) < 3:
            continue
        zg = terrain_height(terrain, ring[:, 0], ring[:, 1])
        z0 = float(zg.min()) - base_sink_m
        ze = float(zg.max()) + float(eave)
        zr = float(zg.max()) + float(max(height, eave))
        n = len(ring)
        # walls: one quad per edge, outward (ring counter-clockwise seen from above)
        wv, wf = [], []
        for i in range(n):
            a, c = ring[i], ring[(i + 1) % n]
            k = len(wv)
            wv += [(a[0], a[1], z0), (c[0], c[1], z0), (c[0], c[1], ze), (a[0], a[1], ze)]
            wf += [(k, k + 1, k + 2), (k, k + 2, k + 3)]
        add(wv, wf, wall)
        if shp == "gable" and n == 4:
            e0 = np.linalg.norm(ring[1] - ring[0])
            e1 = np.linalg.norm(ring[2] - ring[1])
            if e0 > e1:  # make ring[0]-ring[1] a short side (gable end)
                ring = np.roll(ring, -1, axis=0)
            p0, p1, p2, p3 = ring
            m01 = (p0 + p1) / 2
            m23 = (p2 + p3) / 2
            rv = [(*p0, ze), (*p1, ze), (*p2, ze), (*p3, ze), (*m01, zr), (*m23, zr)]
            # planes p1-p2-ridge and p3-p0-ridge, gable ends p0-p1-m01 and p2-p3-m23
            add(rv, [(1, 2, 5), (1, 5, 4), (3, 0, 4), (3, 4, 5)], roof)
            add(rv, [(0, 1, 4), (2, 3, 5)], wall)
        elif shp == "round":
            ctr = ring.mean(0)
            rv = [(*p, ze) for p in ring] + [(ctr[0], ctr[1], zr)]
            add(rv, [(i, (i + 1) % n, n) for i in range(n)], roof)
        else:
            tris = shapely.get_parts(shapely.constrained_delaunay_triangles(g))
            if len(tris):
                xy = shapely.get_coordinates(tris).reshape(-1, 4, 2)[:, :3]
                rv = np.column_stack([xy.reshape(-1, 2), np.full(3 * len(xy), ze)])
                f = np.arange(len(rv)).reshape(-1, 3)
                # counter-clockwise seen from above (facing up)
                pp = rv[f]
                area = (pp[:, 1, 0] - pp[:, 0, 0]) * (pp[:, 2, 1] - pp[:, 0, 1]) - \
                       (pp[:, 2, 0] - pp[:, 0, 0]) * (pp[:, 1, 1] - pp[:, 0, 1])
                f[area < 0] = f[area < 0][:, [0, 2, 1]]
                add(rv, f, roof)
    if not pos:
        return empty
    return RoadMesh(np.concatenate(pos), np.concatenate(col), np.concatenate(tri).astype(np.uint32))
