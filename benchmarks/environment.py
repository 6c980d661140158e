"""Benchmark of the environmental elements (paper section 6): trees and roads.

Usage
-----
Synthetic scenes (truth from ``farm_pipeline.synth.farm``; the true layer masks are the input,
so this measures section 6 alone, not the segmentation of section 4)::

    .venv/bin/python benchmarks/environment.py --seeds 0 1 2 --size-m 512

A real scene (DeepGlobe format: road pixels 255 in an RGB/grey PNG; the whole image is
the background mask, since no field/tree layers exist for it, so unlabelled farm tracks
and field bunds count against precision)::

    .venv/bin/python benchmarks/environment.py --image ../shared/data/deepglobe_road/113_sat.jpg \
        --pixel-size 0.5 --roads ../shared/data/deepglobe_road/113_mask.png

Metrics
-------
* ``tree_count_error``: (placed - true) / true trees (signed, relative; target |.| <= 0.15).
* ``canopy_cover_error``: (area of the union of placed crown discs - true crown area) /
  true crown area (signed, relative; target |.| <= 0.15).
* ``tree_colour_error``: mean CIE76 delta E between the rendered crowns and the image's crowns
  on the tree layer (:func:`tree_colour_error`; on the synthetic scenes here; real scenes have no
  tree layer in this script, so ``--tree-artifacts DIR`` measures it on a pipeline run, e.g. of
  ``fidelity.py --work DIR``, from its own renders); ``tree_colour_error_untinted``: the same
  with every tree in its model's colour (before the crown colours, issue 21).
* ``tree_overlap_share``: share of trees whose rejection box (``box_scale`` x crown radius,
  section 6.1's bounding-box test) overlaps another tree's (target 0).
  ``crown_box_overlap_share`` reports the same for the full crown boxes (information).
* ``road_precision`` / ``road_recall`` / ``road_f1``: predicted and true centre lines sampled
  every 1 m; a sample matches when it lies within 3 m of the other centre line.  For real
  scenes the true centre line is the skeleton of the road mask (binarised at 128).
* ``road_recall_main`` (per DeepGlobe scene, ``--deepglobe DIR`` runs every ``<id>_mask.png``
  there): ``road_recall`` against the mask, whose roads are the mapped (main) roads only;
  ``road_precision_visible``: precision against the mask's roads plus the hand-drawn visible,
  unlabelled farm tracks of ``benchmarks/deepglobe_tracks.py`` (343 only).  The road defaults
  were not tuned on these scenes (the hint completion's were set on the synthetic scenes)::

      .venv/bin/python benchmarks/environment.py --deepglobe ../shared/data/deepglobe_road

* ``junction_recall``: share of true junctions with a predicted *Junction* node within 10 m
  (synthetic only).
* ``road_surface_accuracy``: share of true roads (synthetic: asphalt, gravel, earth) whose
  surface class (paved / gravel / earth) is that of the predicted edges along it (the
  length-weighted majority of the predicted edges within 3 m of its centre line; a road
  with no predicted edge near it counts as wrong).
* ``osm_merge_f1``: the synthetic roads 1 and 2 (the main road and the crossing road) are
  given as an OpenStreetMap extract (written in WGS 84, tagged ``highway``/``surface``),
  roads 3 and 4 only in the image; centre-line F1 at 3 m of the merged network against all
  truth (``osm_merge_precision`` / ``osm_merge_recall`` too).
* ``seconds_per_km2``: wall time of tree placement plus road extraction per km^2
  (``cpu_seconds_per_km2``: the process CPU time, less sensitive to other load).
* ``water_iou`` (synthetic, an extension beyond the paper): the IoU of the detected water
  layer (:func:`farm_pipeline.segmentation.water.detect_water`, NDWI: the synthetic image has
  a NIR band) with the true water of ``generate_farm(water=True)`` (a river, a ditch, ponds)
  over ``--water-seeds`` (default 3 4 5: the detector's defaults were tuned on seeds 0-2);
  ``water_iou_rgb`` the same without the NIR band (colour + texture + DEM cue);
  ``water_dry_false_m2`` the water found in the dry scenes of ``--seeds`` (target 0);
  ``water_level_error_m`` the mean |surface_m - truth| over the detected bodies (matched by
  overlap; the truth uses the same shore-ring definition, so this measures the detected
  shore, not the definition).
* ``--water-image PATH`` (a real RGB+NIR GeoTIFF, e.g. the shared NAIP scene): no labels
  exist, so ``water_rgb_vs_ndwi_iou`` is the agreement of the colour path with the NDWI path
  (not a truth IoU) and ``water_share_ndwi`` the NDWI water share.

* ``building_iou`` (synthetic, an extension beyond the paper, issue 21 item 5): the pixel IoU
  of the detected building footprints (:func:`farm_pipeline.segmentation.buildings.detect_buildings`
  with the NIR band) with the true footprints of ``generate_farm(farmstead=True)`` (a house, a
  barn, a machine shed, grain bins) over ``--building-seeds`` (default 3 4 5: the detector's
  defaults were tuned on seeds 0-2); ``building_iou_rgb`` the same without NIR;
  ``built_iou`` the IoU of the built-up layer (buildings and yard) with the true farmstead;
  ``building_precision`` / ``building_recall`` the pixel precision / recall of the footprints;
  ``buildings_found`` / ``buildings_true`` the counts; ``built_dry_false_m2`` the built-up area
  found in the farmstead-free scenes of ``--seeds`` (target 0).
* ``--building-image PATH`` (a real RGB image, e.g. a shared NAIP PNG, with
  ``--building-pixel-size``): no building labels exist, so only ``built_share`` and
  ``buildings_found`` are reported (look at the picture of ``--building-picture``).
* ``--only buildings`` runs only the building part (the other keys are then null).

The last printed line is one JSON object (means over the synthetic seeds).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import cv2  # noqa: E402
from affine import Affine  # noqa: E402
from scipy.spatial import cKDTree  # noqa: E402

from farm_pipeline.core.context import TileContext
from farm_pipeline.environment import roads as R  # noqa: E402
from farm_pipeline.environment import trees as T  # noqa: E402
from deepglobe_tracks import VISIBLE_TRACKS  # noqa: E402 (hand-drawn visible tracks)

TOL_M = 3.0
JUNCTION_TOL_M = 10.0


def sample_lines(geoms, step: float = 1.0) -> np.ndarray:
    """Points every ``step`` metres along LineStrings (CRS units)."""
    out = []
    for g in geoms:
        if g is None or g.is_empty:
            continue
        L = g.length
        n = max(2, int(math.ceil(L / step)) + 1)
        out.append(np.array([g.interpolate(t).coords[0][:2] for t in np.linspace(0, L, n)]))
    return np.concatenate(out) if out else np.zeros((0, 2))


def centreline_prf(pred: np.ndarray, truth: np.ndarray, tol: float = TOL_M):
    """(precision, recall, f1) of centre-line samples within ``tol`` of the other line."""
    if len(truth) == 0:
        return (0.0 if len(pred) else 1.0), 1.0, (0.0 if len(pred) else 1.0)
    if len(pred) == 0:
        return 1.0, 0.0, 0.0
    p = float((cKDTree(truth).query(pred)[0] <= tol).mean())
    r = float((cKDTree(pred).query(truth)[0] <= tol).mean())
    f = 2 * p * r / (p + r) if p + r > 0 else 0.0
    return p, r, f


def crown_cover_m2(points, transform: Affine, shape, pixel_size: float) -> float:
    """Area of the union of the crown discs of ``points`` rasterised on the image grid."""
    m = np.zeros(shape, np.uint8)
    inv = ~transform
    for x, y, r in zip(points["x"], points["y"], points["crown_radius"]):
        c, rw = inv * (x, y)
        cv2.circle(m, (int(round(c * 16 - 8)), int(round(rw * 16 - 8))), int(round(r / pixel_size * 16)), 1, -1,
                   shift=4)
    return float(m.sum()) * pixel_size**2


def overlap_share(points, scale: float) -> float:
    x = points["x"].to_numpy()
    y = points["y"].to_numpy()
    r = points["crown_radius"].to_numpy() * scale
    if len(x) < 2:
        return 0.0
    tree = cKDTree(np.c_[x, y])
    pairs = tree.query_pairs(2.0 * float(r.max()) * math.sqrt(2.0) + 1e-9, output_type="ndarray")
    if len(pairs) == 0:
        return 0.0
    a, b = pairs[:, 0], pairs[:, 1]
    lim = r[a] + r[b] - 1e-9
    hit = (np.abs(x[a] - x[b]) < lim) & (np.abs(y[a] - y[b]) < lim)
    involved = np.unique(np.r_[a[hit], b[hit]])
    return float(len(involved)) / len(x)


def _lab(rgb) -> np.ndarray:
    """CIELAB (L* 0-100, a*, b*) of sRGB uint8 pixels (OpenCV, D65)."""
    lab = cv2.cvtColor(np.ascontiguousarray(rgb, np.uint8).reshape(-1, 1, 3), cv2.COLOR_RGB2LAB)
    lab = lab.reshape(-1, 3).astype(float)
    return np.c_[lab[:, 0] * 100.0 / 255.0, lab[:, 1] - 128.0, lab[:, 2] - 128.0]


def tree_colour_error(rgb, transform: Affine, crs, dem, points, tree_mask, *, tint: bool = True) -> dict:
    """Mean CIE76 delta E between the rendered crowns and the image's crowns (issue 21).

    The trees are built into a tile scene (terrain from ``dem``, the image as the ground so only
    the crowns can differ) and rendered top down at the image's pixel size.  Per tree, the disc
    of half its crown radius: the render's mean colour over the disc against the image's mean
    colour over the disc's tree-layer pixels (``tree_mask``); trees whose disc holds fewer than
    3 tree-layer pixels are skipped.  ``tint=False`` drops the crown colours (every tree in its
    model's own colour: what there was before, the baseline).
    """
    from farm_pipeline.core.geo import GeoRaster
    from farm_pipeline.scene.build import build_tile_scene
    from farm_pipeline.scene.render import render_topdown
    from farm_pipeline.scene.terrain import terrain_mesh

    H, W = tree_mask.shape
    px = abs(transform.a)
    b = (transform.c, transform.f - H * px, transform.c + W * px, transform.f)
    pts = points if tint else points.drop(columns=[c for c in ("crown_r", "crown_g", "crown_b") if c in points])
    if len(pts) == 0:
        return {"tree_colour_error": None, "tree_colour_trees": 0}
    mesh = terrain_mesh(GeoRaster(np.asarray(dem, np.float32)[None], transform, crs), b, grid_step_m=4.0)
    ground = GeoRaster(np.moveaxis(np.asarray(rgb, np.uint8), -1, 0).copy(), transform, crs)
    ts = build_tile_scene(mesh, ground=ground, tree_points=pts, texture_max_px=max(H, W))
    img = render_topdown(ts, b, (H, W), supersample=2)
    errs = crown_delta_e(img, np.asarray(rgb, np.uint8), tree_mask, transform, pts)
    return {"tree_colour_error": float(np.mean(errs)) if errs else None, "tree_colour_trees": len(errs)}


def crown_delta_e(render, image, tree_mask, transform: Affine, points) -> list[float]:
    """Per tree: CIE76 delta E between ``render`` and ``image`` (sRGB uint8, same grid
    ``transform``) over the disc of half the crown radius; the image over the disc's
    ``tree_mask`` pixels (the tree layer), the render over the whole disc (its crown)."""
    H, W = tree_mask.shape
    px = abs(transform.a)
    inv = ~transform
    yy, xx = np.mgrid[-32:33, -32:33]
    errs = []
    for x, y, r in zip(points["x"].to_numpy(), points["y"].to_numpy(), points["crown_radius"].to_numpy()):
        c, rw = inv * (x, y)
        m = (xx**2 + yy**2) <= (0.5 * r / px) ** 2
        cc, ry = (int(c) + xx[m]), (int(rw) + yy[m])
        ok = (cc >= 0) & (cc < W) & (ry >= 0) & (ry < H)
        cc, ry = cc[ok], ry[ok]
        on = tree_mask[ry, cc]
        if on.sum() < 3:
            continue
        errs.append(float(np.linalg.norm(_lab(render[ry, cc]).mean(0) - _lab(image[ry[on], cc[on]]).mean(0))))
    return errs


def tree_colour_from_artifacts(root: Path) -> dict:
    """``tree_colour_error`` of a pipeline run (an artifact root, e.g. ``fidelity.py --work``):
    per tile, the pipeline's own ``topdown_render`` against ``imagery_tile`` on the tree layer
    (``layer_masks`` class 2) at the crowns of ``tree_points``; per scene (region) the mean over
    its trees.  ``tree_colour_error_untinted``: the same glb re-rendered with every tree in its
    model's own colour (the baseline), ``_rerendered``: re-rendered as it is (the same render
    settings as the baseline)."""
    from farm_pipeline.io.raster import read_geoparquet, read_geotiff

    out = {}
    for tp_path in sorted(Path(root).rglob("tree_points/*.parquet")):
        art = tp_path.parent.parent
        k = tp_path.stem
        ren_p = art / "topdown_render" / f"{k}.tif"
        if not ren_p.exists():
            continue
        ren = read_geotiff(ren_p)
        img = read_geotiff(art / "imagery_tile" / f"{k}.tif")
        lm = read_geotiff(art / "layer_masks" / f"{k}.tif")
        inv = ~img.transform
        c0, r0 = (int(round(v)) for v in inv * (ren.transform.c, ren.transform.f))
        h, w = ren.data.shape[1:]
        image = np.moveaxis(img.data[:3, r0:r0 + h, c0:c0 + w], 0, -1).astype(np.uint8)
        mask = lm.band("class")[r0:r0 + h, c0:c0 + w] == 2
        render = np.moveaxis(ren.data[:3], 0, -1).astype(np.uint8)
        pts = read_geoparquet(tp_path)
        errs = crown_delta_e(render, image, mask, ren.transform, pts)
        # the baseline: the same scene re-rendered with every tree in its model's own colour
        from farm_pipeline.scene.render import render_topdown, scene_buffers

        glb = (art / "tile_scene" / f"{k}.glb").read_bytes()
        sb = scene_buffers(glb)
        for m in sb.meshes:
            if m["instances"] is not None:
                m["instances"]["c"] = np.ones_like(m["instances"]["c"])
        px = abs(ren.transform.a)
        b = (ren.transform.c, ren.transform.f - h * px, ren.transform.c + w * px, ren.transform.f)
        plain = render_topdown(glb, b, (h, w), buffers=sb)
        errs0 = crown_delta_e(plain, image, mask, ren.transform, pts)
        errs1 = crown_delta_e(render_topdown(glb, b, (h, w)), image, mask, ren.transform, pts)  # same settings
        o = out.setdefault(str(art.relative_to(root)), ([], [], [], {}))
        o[0].extend(errs)
        o[1].extend(errs0)
        o[2].extend(errs1)
        for s in pts["leaf"] if "leaf" in pts else ():
            o[3][s] = o[3].get(s, 0) + 1
    mean = (lambda e: float(np.mean(e)) if e else None)
    return {scene: {"tree_colour_error": mean(e), "tree_colour_error_untinted": mean(e0),
                    "tree_colour_error_rerendered": mean(e1), "trees": len(e), "leaf_states": lv}
            for scene, (e, e0, e1, lv) in out.items()}


def surface_accuracy(edges, truth_roads, x0, y0, size_m) -> float:
    """Share of true roads whose surface is the length-weighted majority surface of the
    predicted edges within ``TOL_M`` of their centre line (inside the scene)."""
    from shapely.geometry import box

    from farm_pipeline.synth.farm import SURFACE_CLASS

    frame = box(x0, y0, x0 + size_m, y0 + size_m)
    ok = []
    for g, sf in zip(truth_roads.geometry, truth_roads.surface):
        near = g.intersection(frame).buffer(TOL_M)
        votes: dict[str, float] = {}
        for eg, es in zip(edges.geometry, edges["surface"] if "surface" in edges.columns else []):
            ln = eg.intersection(near).length
            if ln > 0:
                votes[es] = votes.get(es, 0.0) + ln
        ok.append(bool(votes) and max(votes, key=votes.get) == SURFACE_CLASS[sf])
    return float(np.mean(ok)) if ok else float("nan")


def write_osm(path: Path, lines, crs, tags) -> None:
    """A small OpenStreetMap XML extract of ``lines`` (in ``crs``) with the given way tags."""
    from pyproj import Transformer

    tr = Transformer.from_crs(crs, "EPSG:4326", always_xy=True)
    nodes, ways, nid = [], [], 1
    for k, (g, tg) in enumerate(zip(lines, tags)):
        refs = []
        for x, y in g.coords:
            lon, lat = tr.transform(x, y)
            nodes.append(f'  <node id="{nid}" lat="{lat:.8f}" lon="{lon:.8f}"/>')
            refs.append(nid)
            nid += 1
        t = "".join(f'<tag k="{a}" v="{b}"/>' for a, b in tg.items())
        ways.append(f'  <way id="{100 + k}">' + "".join(f'<nd ref="{r}"/>' for r in refs) + t + "</way>")
    path.write_text('<?xml version="1.0" encoding="UTF-8"?>\n<osm version="0.6" generator="farm-scene">\n'
                    + "\n".join(nodes + ways) + "\n</osm>\n", encoding="utf-8")


def osm_merge(s, background, truth, seed: int):
    """Roads 1-2 as an OSM extract, 3-4 only in the image: centreline P/R/F1 of the merge."""
    import tempfile

    from farm_pipeline.io.vectors import read_road_vectors

    given = s.roads[s.roads.road_id.isin([1, 2])]
    tags = [{"highway": "secondary" if rid == 1 else "unclassified",
             "surface": "asphalt" if sf == "asphalt" else sf} for rid, sf in zip(given.road_id, given.surface)]
    with tempfile.TemporaryDirectory() as td:
        path = Path(td) / f"synth{seed}.osm"
        write_osm(path, list(given.geometry), s.crs, tags)
        H, W = s.shape
        x0, y1 = s.transform.c, s.transform.f
        bounds = (x0, y1 + s.transform.e * H, x0 + s.transform.a * W, y1)
        vec, _ = read_road_vectors(str(path), crs=s.crs, bounds=bounds)
    net = R.extract_road_network(TileContext(key="", transform=s.transform, pixel_size=s.pixel_size, crs=s.crs,
                                             rgb=s.rgb),
                                 background, vector_roads=vec)
    return centreline_prf(sample_lines(net.edges.geometry), truth)


def run_synthetic(seed: int, size_m: float, pixel_size: float) -> dict:
    import rasterio.features

    from farm_pipeline.synth.farm import CLASS_GRASS, CLASS_ROAD, generate_farm

    s = generate_farm(seed=seed, size_m=size_m, pixel_size=pixel_size)
    ids = rasterio.features.rasterize(
        [(g, int(r)) for g, r in zip(s.tree_regions.geometry, s.tree_regions.region_id)],
        out_shape=s.shape, transform=s.transform, fill=0).astype(np.int32) if len(s.tree_regions) else \
        np.zeros(s.shape, np.int32)
    kinds = {int(r): k for r, k in zip(s.tree_regions.region_id, s.tree_regions.kind)}
    background = np.isin(s.class_map, [CLASS_GRASS, CLASS_ROAD])
    c0 = time.process_time()
    t0 = time.perf_counter()
    tp = T.place_trees(TileContext(key=f"synth{seed}", transform=s.transform, pixel_size=s.pixel_size, crs=s.crs,
                                   seed=seed, rgb=s.rgb, dem=s.dem),
                       ids, kinds)
    t_trees = time.perf_counter() - t0
    t0 = time.perf_counter()
    net = R.extract_road_network(TileContext(key="", transform=s.transform, pixel_size=s.pixel_size, crs=s.crs,
                                             rgb=s.rgb),
                                 background)
    t_roads = time.perf_counter() - t0
    cpu = time.process_time() - c0
    pts = tp.points
    n_true = len(s.trees)
    cover_true = float(s.tree_canopy.sum()) * s.pixel_size**2
    cover_pred = crown_cover_m2(pts, s.transform, s.shape, s.pixel_size)
    x0, y0 = s.transform.c, s.transform.f - size_m
    truth = sample_lines(s.roads.geometry)
    inside = (truth[:, 0] >= x0) & (truth[:, 0] <= x0 + size_m) & (truth[:, 1] >= y0) & (truth[:, 1] <= y0 + size_m)
    truth = truth[inside]
    p, r, f = centreline_prf(sample_lines(net.edges.geometry), truth)
    J = np.array([(g.x, g.y) for g in s.junctions.geometry]).reshape(-1, 2)
    surf_acc = surface_accuracy(net.edges, s.roads, x0, y0, size_m)
    mp, mr, mf = osm_merge(s, background, truth, seed)
    jn = net.nodes[net.nodes["type"] == "Junction"]
    if len(J) and len(jn):
        jr = float((cKDTree(np.array([(g.x, g.y) for g in jn.geometry])).query(J)[0] <= JUNCTION_TOL_M).mean())
    else:
        jr = 0.0 if len(J) else 1.0
    area_km2 = (s.shape[0] * s.shape[1]) * s.pixel_size**2 / 1e6
    tmask = ids > 0
    ce = tree_colour_error(s.rgb, s.transform, s.crs, s.dem, pts, tmask)
    ce0 = tree_colour_error(s.rgb, s.transform, s.crs, s.dem, pts, tmask, tint=False)
    return {
        **ce, "tree_colour_error_untinted": ce0["tree_colour_error"],
        "tree_leaf_states": {k: int((pts["leaf"] == k).sum()) for k in T.LEAF_STATES} if "leaf" in pts else {},
        "scene": f"synthetic seed {seed}",
        "trees": int(len(pts)), "trees_true": int(n_true),
        "tree_count_error": (len(pts) - n_true) / max(n_true, 1),
        "canopy_cover_error": (cover_pred - cover_true) / max(cover_true, 1e-9),
        "tree_overlap_share": overlap_share(pts, tp.info.get("box_scale", 1.0)),
        "crown_box_overlap_share": overlap_share(pts, 1.0),
        "road_precision": p, "road_recall": r, "road_f1": f, "junction_recall": jr,
        "road_surface_accuracy": surf_acc, "osm_merge_f1": mf, "osm_merge_precision": mp, "osm_merge_recall": mr,
        "seconds_trees": t_trees, "seconds_roads": t_roads,
        "seconds_per_km2": (t_trees + t_roads) / area_km2,
        "cpu_seconds_per_km2": cpu / area_km2,
        "road_nodes": dict(net.info.get("node_types", {})),
    }


def run_real(image: str, pixel_size: float, roads_mask: str | None) -> dict:
    from skimage.morphology import skeletonize

    bgr = cv2.imread(image, cv2.IMREAD_COLOR)
    if bgr is None:
        raise SystemExit(f"{image}: cannot read the image")
    rgb = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
    H, W = rgb.shape[:2]
    tf = Affine(pixel_size, 0, 0, 0, -pixel_size, H * pixel_size)
    c0 = time.process_time()
    t0 = time.perf_counter()
    net = R.extract_road_network(TileContext(key="", transform=tf, pixel_size=pixel_size, rgb=rgb),
                                 np.ones((H, W), bool))
    t_roads = time.perf_counter() - t0
    cpu = time.process_time() - c0
    out = {"scene": Path(image).name, "seconds_roads": t_roads,
           "seconds_per_km2": t_roads / (H * W * pixel_size**2 / 1e6),
           "cpu_seconds_per_km2": cpu / (H * W * pixel_size**2 / 1e6),
           "road_nodes": dict(net.info.get("node_types", {})),
           "tree_count_error": None, "canopy_cover_error": None, "tree_overlap_share": None,
           "junction_recall": None}
    if roads_mask:
        m = cv2.imread(roads_mask, cv2.IMREAD_GRAYSCALE)
        if m is None or m.shape != (H, W):
            raise SystemExit(f"{roads_mask}: cannot read the mask or its size differs from the image")
        sk = skeletonize(m >= 128)
        rr, cc = np.nonzero(sk)
        xs, ys = tf * (cc + 0.5, rr + 0.5)
        pred = sample_lines(net.edges.geometry)
        p, r, f = centreline_prf(pred, np.c_[xs, ys])
        out.update(road_precision=p, road_recall=r, road_f1=f, road_recall_main=r)
        tracks = VISIBLE_TRACKS.get(Path(image).name)
        if tracks:  # precision against the mask's roads plus the hand-drawn visible tracks
            from shapely.geometry import LineString

            seen = np.concatenate([np.c_[xs, ys], sample_lines(
                [LineString([tf * (c + 0.5, r_ + 0.5) for c, r_ in pl]) for pl in tracks])])
            out["road_precision_visible"] = centreline_prf(pred, seen)[0]
    else:
        out.update(road_precision=None, road_recall=None, road_f1=None)
    return out


def run_water(seed: int, size_m: float, pixel_size: float) -> dict:
    """Water layer and water bodies against the synthetic truth (see the module docstring)."""
    from farm_pipeline.environment.water import water_bodies
    from farm_pipeline.segmentation import water as W
    from farm_pipeline.synth.farm import CLASS_WATER, generate_farm

    s = generate_farm(seed=seed, size_m=size_m, pixel_size=pixel_size, water=True)
    truth = s.class_map == CLASS_WATER
    t0 = time.perf_counter()
    m, _ = W.detect_water(s.rgb, s.pixel_size, nir=s.nir)
    secs = time.perf_counter() - t0
    m_rgb, _ = W.detect_water(s.rgb, s.pixel_size, dem=s.dem)

    def iou(a, b):
        return float((a & b).sum() / max((a | b).sum(), 1))

    bodies = water_bodies(W.label_water_bodies(m), s.dem, s.rgb, s.transform, s.crs)
    errs = []
    for g, z in zip(bodies.geometry, bodies.surface_m):
        ov = s.water.geometry.intersection(g).area
        if ov.max() > 0:
            errs.append(abs(float(z) - float(s.water.surface_m.iloc[int(ov.argmax())])))
    return {"scene": f"synthetic water seed {seed}", "water_iou": iou(m, truth), "water_iou_rgb": iou(m_rgb, truth),
            "water_level_error_m": float(np.mean(errs)) if errs else None,
            "water_bodies": int(len(bodies)), "water_bodies_true": int(len(s.water)),
            "water_seconds_per_km2": secs / (s.shape[0] * s.shape[1] * s.pixel_size**2 / 1e6)}


def run_water_image(path: str) -> dict:
    """A real RGB+NIR GeoTIFF without labels: the colour path's agreement with NDWI."""
    import rasterio

    from farm_pipeline.segmentation import water as W

    with rasterio.open(path) as src:
        if src.count < 4:
            raise SystemExit(f"{path}: needs 4 bands (R, G, B, NIR), has {src.count}")
        a = src.read()
        ps = float(abs(src.transform.a))
    rgb = np.ascontiguousarray(np.moveaxis(a[:3], 0, -1)).astype(np.uint8)
    valid = a.max(axis=0) > 0
    m, _ = W.detect_water(rgb, ps, nir=a[3], valid=valid)
    m_rgb, _ = W.detect_water(rgb, ps, valid=valid)
    return {"scene": Path(path).name, "water_share_ndwi": float(m[valid].mean()),
            "water_share_rgb": float(m_rgb[valid].mean()),
            "water_rgb_vs_ndwi_iou": float((m & m_rgb).sum() / max((m | m_rgb).sum(), 1))}


def run_buildings(seed: int, size_m: float, pixel_size: float) -> dict:
    """Building footprints and the built-up layer against the synthetic truth (module docstring)."""
    from farm_pipeline.segmentation.buildings import detect_buildings
    from farm_pipeline.synth.farm import CLASS_BUILDING, CLASS_YARD, generate_farm

    s = generate_farm(seed=seed, size_m=size_m, pixel_size=pixel_size, farmstead=True)
    tb = s.class_map == CLASS_BUILDING
    tu = tb | (s.class_map == CLASS_YARD)
    t0, c0 = time.perf_counter(), time.process_time()
    b = detect_buildings(s.rgb, s.pixel_size, nir=s.nir)
    secs, cpu = time.perf_counter() - t0, time.process_time() - c0
    b_rgb = detect_buildings(s.rgb, s.pixel_size)

    def iou(x, y):
        return float((x & y).sum() / max((x | y).sum(), 1))

    pb = b.building_ids > 0
    return {"scene": f"synthetic farmstead seed {seed}", "building_iou": iou(pb, tb),
            "building_iou_rgb": iou(b_rgb.building_ids > 0, tb), "built_iou": iou(b.built, tu),
            "building_precision": float((pb & tb).sum() / max(pb.sum(), 1)),
            "building_recall": float((pb & tb).sum() / max(tb.sum(), 1)),
            "buildings_found": int(len(np.unique(b.building_ids)) - 1),
            "buildings_true": int((s.farmsteads.kind != "yard").sum()),
            "building_seconds_per_km2": secs / (s.shape[0] * s.shape[1] * s.pixel_size**2 / 1e6),
            "building_cpu_seconds_per_km2": cpu / (s.shape[0] * s.shape[1] * s.pixel_size**2 / 1e6)}


def run_buildings_image(path: str, pixel_size: float, picture: str | None = None) -> dict:
    """A real RGB image without building labels: what the detector finds (and a picture of it)."""
    from farm_pipeline.segmentation.buildings import detect_buildings

    bgr = cv2.imread(path, cv2.IMREAD_COLOR)
    if bgr is None:
        raise SystemExit(f"{path}: not a readable image")
    rgb = np.ascontiguousarray(bgr[..., ::-1])
    b = detect_buildings(rgb, pixel_size)
    if picture:
        ov = rgb.copy()
        for m, c in ((b.built, (255, 255, 0)), (b.building_ids > 0, (255, 0, 0))):
            e = cv2.morphologyEx(m.astype(np.uint8), cv2.MORPH_GRADIENT, np.ones((3, 3), np.uint8)) > 0
            ov[e] = c
        cv2.imwrite(picture, ov[..., ::-1])
    return {"scene": Path(path).name, "built_share": float(b.built.mean()),
            "buildings_found": int(len(np.unique(b.building_ids)) - 1)}


def _fmt(v):
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.3f}"
    return str(v)


def _warm_up():
    """Run both stages once on a small image so imports and caches are not timed."""
    rs = np.random.default_rng(0)
    rgb = rs.integers(60, 140, (96, 96, 3), dtype=np.uint8)
    ids = np.zeros((96, 96), np.int32)
    ids[10:60, 10:60] = 1
    T.place_trees(TileContext(key="", transform=Affine.identity(), pixel_size=1.0, rgb=rgb), ids, {1: "clustered"})
    R.extract_road_network(TileContext(key="", transform=Affine.identity(), pixel_size=1.0, rgb=rgb),
                           np.ones((96, 96), bool))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seeds", type=int, nargs="*", default=[0, 1, 2])
    ap.add_argument("--size-m", type=float, default=512.0)
    ap.add_argument("--synthetic-pixel-size", type=float, default=0.5)
    ap.add_argument("--image", help="real scene (RGB image); the synthetic scenes are skipped")
    ap.add_argument("--pixel-size", type=float, help="metres per pixel of --image")
    ap.add_argument("--roads", help="road mask PNG of --image (DeepGlobe format, road = 255)")
    ap.add_argument("--deepglobe", help="a folder of DeepGlobe scenes (<id>_sat.jpg + <id>_mask.png, 0.5 m): "
                                        "each one is run like --image; the synthetic scenes are skipped")
    ap.add_argument("--water-seeds", type=int, nargs="*", default=[3, 4, 5],
                    help="synthetic seeds of the water benchmark (0-2 tuned the detector)")
    ap.add_argument("--water-image", help="a real RGB+NIR GeoTIFF: colour-path agreement with NDWI (no labels)")
    ap.add_argument("--tree-artifacts", type=Path,
                    help="an artifact root of a pipeline run (e.g. fidelity.py --work DIR): only tree_colour_error "
                         "per scene from its topdown_render / imagery_tile / layer_masks / tree_points")
    ap.add_argument("--building-seeds", type=int, nargs="*", default=[3, 4, 5],
                    help="synthetic seeds of the building benchmark (0-2 tuned the detector)")
    ap.add_argument("--building-image", nargs="*", default=[], help="real RGB images (no building labels)")
    ap.add_argument("--building-pixel-size", type=float, default=1.0, help="metres per pixel of --building-image")
    ap.add_argument("--building-picture", help="folder: write each --building-image with the outlines found")
    ap.add_argument("--only", choices=["buildings"], help="run only this part")
    a = ap.parse_args(argv)
    if a.tree_artifacts:
        per = tree_colour_from_artifacts(a.tree_artifacts)
        for scene, v in per.items():
            print(f"{scene[:60]:60s} {_fmt(v['tree_colour_error']):>10s} {v['trees']:6d} trees")
        avg = {}
        for key in ("tree_colour_error", "tree_colour_error_untinted", "tree_colour_error_rerendered"):
            vals = [v[key] for v in per.values() if v[key] is not None]
            avg[key] = float(np.mean(vals)) if vals else None
        print(json.dumps({**avg, "per_scene": per}))
        return
    if a.only == "buildings":
        return _buildings_only(a)
    _warm_up()
    rows = []
    if a.image:
        if not a.pixel_size:
            ap.error("--pixel-size is required with --image")
        rows.append(run_real(a.image, a.pixel_size, a.roads))
    elif a.deepglobe:
        masks = sorted(Path(a.deepglobe).glob("*_mask.png"))
        if not masks:
            ap.error(f"--deepglobe {a.deepglobe}: no <id>_mask.png files there")
        for m in masks:
            rows.append(run_real(str(m.with_name(m.name.replace("_mask.png", "_sat.jpg"))), 0.5, str(m)))
    else:
        for seed in a.seeds:
            rows.append(run_synthetic(seed, a.size_m, a.synthetic_pixel_size))
    keys = ["tree_count_error", "canopy_cover_error", "tree_overlap_share", "road_precision", "road_recall",
            "road_f1", "junction_recall", "seconds_per_km2"]
    print(f"{'scene':24s} " + " ".join(f"{k[:14]:>14s}" for k in keys))
    for row in rows:
        print(f"{row['scene'][:24]:24s} " + " ".join(f"{_fmt(row.get(k)):>14s}" for k in keys))
        extra = {k: v for k, v in row.items() if k not in keys and k != "scene"}
        print("    " + json.dumps(extra, default=float))
    summary = {}
    for k in keys + ["crown_box_overlap_share", "cpu_seconds_per_km2", "road_surface_accuracy", "osm_merge_f1",
                     "osm_merge_precision", "osm_merge_recall", "tree_colour_error", "tree_colour_error_untinted"]:
        vals = [row.get(k) for row in rows if row.get(k) is not None]
        summary[k] = float(np.mean(vals)) if vals else None
    # ---- water (an extension beyond the paper)
    wrows = [] if (a.image or a.deepglobe) else [run_water(seed, a.size_m, a.synthetic_pixel_size) for seed in a.water_seeds]
    if a.water_image:
        wrows.append(run_water_image(a.water_image))
    wkeys = ["water_iou", "water_iou_rgb", "water_level_error_m", "water_rgb_vs_ndwi_iou", "water_share_ndwi"]
    if wrows:
        print(f"{'water scene':32s} " + " ".join(f"{k[:20]:>20s}" for k in wkeys))
        for row in wrows:
            print(f"{row['scene'][:32]:32s} " + " ".join(f"{_fmt(row.get(k)):>20s}" for k in wkeys))
    for k in wkeys:
        vals = [row.get(k) for row in wrows if row.get(k) is not None]
        summary[k] = float(np.mean(vals)) if vals else None
    if not (a.image or a.deepglobe):
        from farm_pipeline.segmentation import water as W
        from farm_pipeline.synth.farm import generate_farm

        dry = []
        for seed in a.seeds:
            sc = generate_farm(seed=seed, size_m=a.size_m, pixel_size=a.synthetic_pixel_size)
            dm, _ = W.detect_water(sc.rgb, sc.pixel_size, nir=sc.nir)
            dry.append(float(dm.sum()) * sc.pixel_size**2)
        summary["water_dry_false_m2"] = float(np.mean(dry)) if dry else None
    for k in ("road_recall_main", "road_precision_visible"):  # per DeepGlobe scene
        summary[k] = {row["scene"].split("_")[0]: row[k] for row in rows if row.get(k) is not None} or None
    summary["water_scenes"] = [row["scene"] for row in wrows]
    summary.update(_buildings(a))
    summary["scenes"] = [row["scene"] for row in rows]
    print(json.dumps(summary))


BUILDING_KEYS = ["building_iou", "building_iou_rgb", "built_iou", "building_precision", "building_recall",
                 "buildings_found", "buildings_true", "building_cpu_seconds_per_km2"]


def _buildings(a) -> dict:
    """The building part: a table, and the summary keys (means over the synthetic seeds)."""
    real_only = bool(a.image or getattr(a, "deepglobe", None))
    brows = [] if real_only else [run_buildings(seed, a.size_m, a.synthetic_pixel_size) for seed in a.building_seeds]
    real = []
    for path in a.building_image:
        pic = str(Path(a.building_picture) / (Path(path).stem + "_buildings.png")) if a.building_picture else None
        real.append(run_buildings_image(path, a.building_pixel_size, pic))
    print(f"{'building scene':32s} " + " ".join(f"{k[:18]:>18s}" for k in BUILDING_KEYS + ["built_share"]))
    for row in brows + real:
        print(f"{row['scene'][:32]:32s} " + " ".join(f"{_fmt(row.get(k)):>18s}" for k in BUILDING_KEYS + ["built_share"]))
    out = {}
    for k in BUILDING_KEYS:
        vals = [row.get(k) for row in brows if row.get(k) is not None]
        out[k] = float(np.mean(vals)) if vals else None
    if not real_only:
        from farm_pipeline.segmentation.buildings import detect_buildings
        from farm_pipeline.synth.farm import generate_farm

        dry = []
        for seed in a.seeds:
            sc = generate_farm(seed=seed, size_m=a.size_m, pixel_size=a.synthetic_pixel_size)
            dry.append(float(detect_buildings(sc.rgb, sc.pixel_size, nir=sc.nir).built.sum()) * sc.pixel_size**2)
        out["built_dry_false_m2"] = float(np.mean(dry)) if dry else None
    out["building_scenes"] = [row["scene"] for row in brows]
    out["building_real_scenes"] = {row["scene"]: {k: row[k] for k in ("built_share", "buildings_found")}
                                   for row in real}
    return out


def _buildings_only(a) -> None:
    print(json.dumps(_buildings(a)))


if __name__ == "__main__":
    main()
