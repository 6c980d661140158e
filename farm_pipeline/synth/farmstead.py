"""Synthetic farmsteads with exact truth (issue 21 item 5, an extension beyond the paper).

A farmstead is a gravel yard beside the main road holding a house, a barn, a machine
shed and a row of round grain bins (every Midwest section has one).  Everything is in
the generator's *local* metres (x east, y down = image rows); :mod:`farm_pipeline.synth.farm`
calls :func:`farmstead_geometry`, cuts the fields / woodlots / trees by the yard,
paints it with :func:`paint_farmstead` and stores :func:`farmstead_truth`.

Rendering: roofs are flat colours with Lambert shading of each roof plane under the
generator's sun (a gable's two planes differ in brightness, a bin's cone is shaded by
azimuth), low NIR (no vegetation), and the buildings cast shadows on the yard
(ray-marched from a height raster, as the tree crowns do).
"""

from __future__ import annotations

import math

import numpy as np
import rasterio.features
import shapely
from affine import Affine
from shapely import affinity
from shapely.geometry import Point, Polygon, box
from shapely.ops import unary_union

from farm_pipeline.core.seeding import rng

__all__ = ["farmstead_geometry", "paint_farmstead", "farmstead_truth", "BUILDING_KINDS", "FARMSTEAD_COLUMNS"]

BUILDING_KINDS = ("house", "barn", "shed", "bin")
FARMSTEAD_COLUMNS = ["farmstead_id", "kind", "shape", "eave_m", "height_m", "area_m2", "red", "green", "blue",
                     "geometry"]

#: roof palettes (RGB) per kind: house shingles (brown, red, grey), barn (red, grey metal),
#: machine shed (galvanised), bins (bright galvanised steel)
_ROOF_RGB = {"house": [(112, 82, 66), (150, 64, 52), (120, 118, 120)],
             "barn": [(158, 58, 48), (160, 162, 165)],
             "shed": [(188, 190, 192), (176, 180, 184)],
             "bin": [(205, 207, 210), (196, 199, 202)]}
_YARD_RGB = np.array([170, 162, 148], np.float32)


def farmstead_geometry(seed: int, S: float, roads, verges, avoid) -> dict | None:
    """The farmstead of a scene (local metres), or ``None`` when no site fits.

    The yard (a ``55-75 x 45-60 m`` rectangle along the main road, set back behind its
    verge) is tried at positions along road 1 on both sides (a seeded order) and the first
    that stays clear of the other roads and of ``avoid`` (water, the riparian belt) wins.

    Returns
    -------
    dict ``yard`` (Polygon) and ``buildings``: a list of dicts ``kind, shape`` (gable /
    round), ``poly``, ``eave_m``, ``height_m``, ``ridge`` (unit vector of the ridge, local
    metres; None for a bin), ``rgb`` (roof colour).
    """
    r = rng(seed, "synth", "farmstead")
    A = roads[0]
    line = A["line"]
    others = unary_union([rd["line"].buffer(rd["width_m"] / 2 + verges[rd["road_id"]] + 6.0) for rd in roads[1:]])
    Ly, Dy = float(r.uniform(55.0, 75.0)), float(r.uniform(45.0, 60.0))
    off = A["width_m"] / 2 + verges[A["road_id"]] + 3.0
    cands = [(float(t), s) for t in np.linspace(0.1, 0.9, 17) for s in (1.0, -1.0)]
    order = r.permutation(len(cands))
    scene = box(0.0, 0.0, S, S)
    for i in order:
        t, side = cands[i]
        s0 = t * line.length
        p = np.asarray(line.interpolate(s0).coords[0])
        q = np.asarray(line.interpolate(min(s0 + 1.0, line.length)).coords[0])
        u = (q - p) / max(np.linalg.norm(q - p), 1e-9)
        v = side * np.array([-u[1], u[0]])
        c = p + v * (off + Dy / 2)
        ang = math.atan2(u[1], u[0])
        yard = affinity.translate(affinity.rotate(box(-Ly / 2, -Dy / 2, Ly / 2, Dy / 2), ang, origin=(0, 0),
                                                  use_radians=True), c[0], c[1])
        if not scene.buffer(-5.0).contains(yard) or yard.intersects(others) or \
                (avoid is not None and not avoid.is_empty and yard.buffer(8.0).intersects(avoid)):
            continue
        return dict(yard=yard, buildings=_buildings(r, c, u, v, Ly, Dy))
    return None


def _buildings(r, c, u, v, Ly, Dy) -> list:
    """House, barn, shed and bins in the yard frame (u along the road, v away from it)."""
    def at(fu, fv):  # yard fractions -> local metres
        return c + u * ((fu - 0.5) * Ly) + v * ((fv - 0.5) * Dy)

    def rect(kind, fu, fv, L, Wd, along_u, eave, pitch_deg):
        ax = u if along_u else v
        ctr = at(fu, fv)
        ang = math.atan2(ax[1], ax[0])
        poly = affinity.translate(affinity.rotate(box(-L / 2, -Wd / 2, L / 2, Wd / 2), ang, origin=(0, 0),
                                                  use_radians=True), ctr[0], ctr[1])
        rise = 0.5 * Wd * math.tan(math.radians(pitch_deg))
        rgb = _ROOF_RGB[kind][int(r.integers(len(_ROOF_RGB[kind])))]
        return dict(kind=kind, shape="gable", poly=poly, eave_m=eave, height_m=eave + rise, ridge=ax,
                    rgb=rgb, pitch_deg=pitch_deg)

    out = [rect("house", r.uniform(0.18, 0.24), r.uniform(0.22, 0.3), r.uniform(11.0, 14.0), r.uniform(8.0, 9.5),
                True, r.uniform(5.0, 6.0), r.uniform(25.0, 35.0)),
           rect("barn", r.uniform(0.68, 0.74), r.uniform(0.6, 0.68), r.uniform(24.0, 28.0), r.uniform(12.0, 14.0),
                False, r.uniform(5.0, 7.0), r.uniform(25.0, 35.0)),
           rect("shed", r.uniform(0.24, 0.3), r.uniform(0.74, 0.8), r.uniform(18.0, 22.0), r.uniform(11.0, 13.0),
                True, r.uniform(4.0, 5.0), r.uniform(10.0, 15.0))]
    n_bins = 2 + int(Ly > 65.0)
    rad = float(r.uniform(4.0, 5.0))
    for k in range(n_bins):
        ctr = at(0.5, 0.2) + u * (k * (2 * rad + 2.0) - 0.5 * (n_bins - 1) * (2 * rad + 2.0))
        eave = float(r.uniform(7.0, 9.0))
        rgb = _ROOF_RGB["bin"][int(r.integers(2))]
        out.append(dict(kind="bin", shape="round", poly=Point(ctr).buffer(rad, 32), eave_m=eave,
                        height_m=eave + 0.45 * rad, ridge=None, rgb=rgb, pitch_deg=24.0))
    keep = []
    for b in out:  # no overlaps (a jitter that made two touch drops the later one)
        if all(not b["poly"].buffer(1.5).intersects(k["poly"]) for k in keep):
            keep.append(b)
    return keep


def _roof_height(b, X, Y) -> np.ndarray:
    """Roof surface height above ground (m) at local points ``X, Y``."""
    poly = b["poly"]
    cx, cy = poly.centroid.x, poly.centroid.y
    if b["shape"] == "round":
        rad = math.sqrt(poly.area / math.pi)
        d = np.hypot(X - cx, Y - cy)
        return b["eave_m"] + (b["height_m"] - b["eave_m"]) * np.clip(1 - d / rad, 0, 1)
    ax = b["ridge"]
    n = np.array([-ax[1], ax[0]])
    d = np.abs((X - cx) * n[0] + (Y - cy) * n[1])
    half = poly.area / max(_length_along(poly, ax), 1e-6) / 2
    return b["eave_m"] + (b["height_m"] - b["eave_m"]) * np.clip(1 - d / half, 0, 1)


def _length_along(poly, ax) -> float:
    c = np.asarray(poly.exterior.coords)
    t = c @ ax
    return float(t.max() - t.min())


def paint_farmstead(fs: dict, H: int, W: int, px: float, to_px: Affine, gn2, grain, rgb, nir, *,
                    sun, cast_shadow, seed: int = 0):
    """Paint the yard, the roofs (shaded planes) and the building shadows into ``rgb`` /
    ``nir`` (in place).  ``sun`` is the unit vector towards the sun in (col, row, up) and
    ``cast_shadow(height, px)`` the generator's shadow ray marcher.

    Returns ``(yard_mask, building_ids)``: bool (H, W) and int32 (H, W), ids 1..n in the
    order of ``fs["buildings"]``."""
    yard = rasterio.features.rasterize([fs["yard"]], out_shape=(H, W), transform=to_px, fill=0,
                                       dtype="uint8").astype(bool)
    bids = np.zeros((H, W), np.int32)
    if fs["buildings"]:
        bids = rasterio.features.rasterize([(b["poly"], k) for k, b in enumerate(fs["buildings"], start=1)],
                                           out_shape=(H, W), transform=to_px, fill=0, dtype="int32")
    ry = rng(seed, "synth", "yard_colour")
    col = _YARD_RGB * np.float32(ry.uniform(0.93, 1.05))
    sel = yard & (bids == 0)
    rgb[sel] = col * (1.0 + 0.06 * gn2[sel] + 0.05 * grain[sel])[:, None]
    nir[sel] = 0.85 * col.mean() * (1.0 + 0.04 * gn2[sel])
    hgt = np.zeros((H, W), np.float32)
    rows, cols = np.nonzero(bids)
    if rows.size:
        X = (cols + 0.5) * px
        Y = (rows + 0.5) * px
        k = bids[rows, cols]
        zr = np.zeros(rows.size, np.float32)
        shade = np.ones(rows.size, np.float32)
        for i, b in enumerate(fs["buildings"], start=1):
            m = k == i
            if not m.any():
                continue
            z = _roof_height(b, X[m], Y[m])
            zr[m] = z
            # plane normal from the roof slope (finite difference of the roof surface)
            e = 0.05
            dzx = (_roof_height(b, X[m] + e, Y[m]) - _roof_height(b, X[m] - e, Y[m])) / (2 * e)
            dzy = (_roof_height(b, X[m], Y[m] + e) - _roof_height(b, X[m], Y[m] - e)) / (2 * e)
            nn = np.sqrt(dzx * dzx + dzy * dzy + 1.0)
            lam = (-dzx * sun[0] - dzy * sun[1] + sun[2]) / nn / sun[2]
            shade[m] = np.clip(lam, 0.35, 1.25)
        hgt[rows, cols] = zr
        roof = np.array([b["rgb"] for b in fs["buildings"]], np.float32)[k - 1]
        rgb[rows, cols] = roof * (shade * (1.0 + 0.015 * grain[rows, cols]))[:, None]
        nir[rows, cols] = 0.8 * roof.mean(1) * shade
    sh = cast_shadow(hgt, px) * (bids == 0)
    rgb *= (1.0 - 0.5 * sh)[..., None]
    nir *= 1.0 - 0.45 * sh
    return yard, bids


def farmstead_truth(fs: dict | None, px: float, local_to_crs, crs_obj):
    """Truth GeoDataFrame (:data:`FARMSTEAD_COLUMNS`): one ``yard`` row and one row per
    building (``kind`` house / barn / shed / bin), in CRS coordinates."""
    import geopandas as gpd

    rec = []
    if fs is not None:
        y = fs["yard"]
        rec.append(dict(farmstead_id=1, kind="yard", shape="flat", eave_m=0.0, height_m=0.0, area_m2=float(y.area),
                        red=float(_YARD_RGB[0]), green=float(_YARD_RGB[1]), blue=float(_YARD_RGB[2]),
                        geometry=affinity.affine_transform(y, local_to_crs)))
        for b in fs["buildings"]:
            rec.append(dict(farmstead_id=1, kind=b["kind"], shape=b["shape"], eave_m=float(b["eave_m"]),
                            height_m=float(b["height_m"]), area_m2=float(b["poly"].area),
                            red=float(b["rgb"][0]), green=float(b["rgb"][1]), blue=float(b["rgb"][2]),
                            geometry=affinity.affine_transform(b["poly"], local_to_crs)))
    return gpd.GeoDataFrame(rec, columns=FARMSTEAD_COLUMNS, geometry="geometry", crs=crs_obj).astype(
        {"farmstead_id": "int32"})


def cut_by_yard(yard: Polygon, field_polys, woods, linear_regions, cluster_trees, line_trees, largest, polys):
    """Fields, woodlots, tree lines and trees lose what lies in the yard (2 m margin)."""
    yu = yard.buffer(2.0)
    fp = []
    for k, g in field_polys:
        g2 = largest(g.difference(yu))
        if g2 is not None and g2.area > 300.0:
            fp.append((k, g2))
    woods = [p for w in woods for p in polys(w.difference(yu)) if p.area > 200.0]
    linear_regions = [p for w in linear_regions for p in polys(w.difference(yu)) if p.area > 1.0]

    def clear(trees):
        if not trees:
            return trees
        t = np.asarray([tr[:3] for tr in trees], np.float64)
        d = shapely.distance(yard, shapely.points(t[:, 0], t[:, 1]))
        return [tr for tr, dd in zip(trees, d) if dd > tr[2] + 0.5]

    return fp, woods, linear_regions, clear(cluster_trees), clear(line_trees)
