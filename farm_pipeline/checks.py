"""Consistency checks of the layers' artifacts (used by the Dagster asset checks).

Each function returns ``(passed, message, stats)``; the message says what is wrong in words a
user can act on.  They are pure functions on the artifacts, so they are tested directly.
"""

from __future__ import annotations

import numpy as np

__all__ = ["check_layer_partition", "check_strands_in_fields", "check_instance_density", "check_glb"]


def check_layer_partition(class_map, field_id, tree_region_id, valid=None, water_id=None, building_id=None):
    """Layer masks partition the tile: each valid pixel is exactly one of background (0),
    field (1), tree (2), water (3) or built-up (4); field ids are set exactly on field pixels,
    tree-region ids exactly on tree pixels, water ids (when given) exactly on water pixels,
    building ids (when given) only on built-up pixels."""
    c = np.asarray(class_map)
    f = np.asarray(field_id)
    t = np.asarray(tree_region_id)
    v = np.ones(c.shape, bool) if valid is None else np.asarray(valid, bool)
    bad_class = int(np.count_nonzero(v & ~np.isin(c, (0, 1, 2, 3, 4))))
    building_stray = (0 if building_id is None
                      else int(np.count_nonzero(v & (np.asarray(building_id) > 0) & (c != 4))))
    water_mismatch = (0 if water_id is None
                      else int(np.count_nonzero(v & ((c == 3) != (np.asarray(water_id) > 0)))))
    field_mismatch = int(np.count_nonzero(v & ((c == 1) != (f > 0))))
    tree_mismatch = int(np.count_nonzero(v & ((c == 2) != (t > 0))))
    both = int(np.count_nonzero(v & (f > 0) & (t > 0)))
    n = max(int(v.sum()), 1)
    shares = {k: float(np.count_nonzero(v & (c == i)) / n)
              for i, k in enumerate(("background", "field", "tree", "water", "built"))}
    stats = {"bad_class_px": bad_class, "field_id_mismatch_px": field_mismatch, "water_id_mismatch_px": water_mismatch,
             "building_id_stray_px": building_stray,
             "tree_id_mismatch_px": tree_mismatch, "overlap_px": both, **{f"share_{k}": s for k, s in shares.items()}}
    problems = []
    if bad_class:
        problems.append(f"{bad_class} px have a class other than background/field/tree/water/built-up")
    if building_stray:
        problems.append(f"{building_stray} px have a building id outside the built-up class")
    if water_mismatch:
        problems.append(f"{water_mismatch} px disagree between the water class and water ids")
    if field_mismatch:
        problems.append(f"{field_mismatch} px disagree between the field class and field ids")
    if tree_mismatch:
        problems.append(f"{tree_mismatch} px disagree between the tree class and tree-region ids")
    if both:
        problems.append(f"{both} px belong to a field and a tree region at once")
    return (not problems, "; ".join(problems) or "layers partition the tile", stats)


def check_strands_in_fields(strands, field_polygons, tolerance_m: float = 1.5, min_share: float = 0.98):
    """Dense strands lie inside their field: at least ``min_share`` of their vertices fall in
    the field polygon grown by ``tolerance_m`` (only fields present in ``field_polygons``)."""
    import shapely

    if strands is None or len(strands) == 0:
        return True, "no strands", {"vertices": 0}
    polys = {int(i): g for i, g in zip(field_polygons["field_id"], field_polygons.geometry)}
    grown_of: dict = {}  # field id -> its grown, prepared polygon (once per field, not per strand)
    inside = total = 0
    worst = None
    for fid, geom in zip(strands["field_id"], strands.geometry):
        poly = polys.get(int(fid))
        if poly is None or geom is None or geom.is_empty:
            continue
        pts = shapely.get_coordinates(geom)
        grown = grown_of.get(int(fid))
        if grown is None:
            grown = grown_of[int(fid)] = poly.buffer(tolerance_m)
            shapely.prepare(grown)
        ok = shapely.contains_xy(grown, pts[:, 0], pts[:, 1])
        inside += int(ok.sum())
        total += len(pts)
        share = ok.mean()
        if worst is None or share < worst[1]:
            worst = (int(fid), float(share))
    share = inside / total if total else 1.0
    stats = {"vertices": total, "inside_share": round(float(share), 4)}
    if worst:
        stats["worst_field"] = worst[0]
        stats["worst_field_share"] = round(worst[1], 4)
    passed = share >= min_share
    msg = (f"{share:.1%} of strand vertices lie in their field" if passed else
           f"only {share:.1%} of strand vertices lie in their field (field {worst[0]}: {worst[1]:.1%})")
    return passed, msg, stats


def check_instance_density(counts_by_crop: dict, area_by_crop_m2: dict, expected_density_by_crop: dict,
                           low: float = 0.25, high: float = 4.0, min_area_m2: float = 2000.0):
    """Plant instances per m² of each crop are within [low, high] × 1 / (row × plant spacing)."""
    ratios = {}
    bad = []
    for crop, area in area_by_crop_m2.items():
        exp = expected_density_by_crop.get(crop)
        if not exp or area < min_area_m2:
            continue
        obs = counts_by_crop.get(crop, 0) / area
        r = obs / exp
        ratios[crop] = round(float(r), 3)
        if not (low <= r <= high):
            bad.append(f"{crop}: {obs:.2f}/m² vs expected {exp:.2f}/m² (x{r:.2f})")
    msg = "; ".join(bad) if bad else "instance densities match the crops' spacing"
    return not bad, msg, {"density_ratio": ratios}


def check_glb(data: bytes, size_xz: tuple[float, float] | None = None, margin_m: float = 64.0):
    """A glb is structurally valid: glTF 2.0 header and chunks, every accessor inside its
    buffer view and buffer, instancing accessors of one count per node, finite translations
    inside the tile's local frame (``size_xz`` = tile width and height in metres)."""
    from farm_pipeline.core.errors import InputError
    from farm_pipeline.scene.build import accessor_array, read_glb

    try:
        doc, binv = read_glb(bytes(data))
    except (InputError, ValueError) as exc:
        return False, f"not a valid glb: {exc}", {}
    problems = []
    blen = len(binv)
    for i, bv in enumerate(doc.get("bufferViews", [])):
        if bv.get("byteOffset", 0) + bv["byteLength"] > blen:
            problems.append(f"bufferView {i} runs past the BIN chunk")
    comp = {5126: 4, 5121: 1, 5123: 2, 5125: 4, 5122: 2, 5120: 1}
    ncomp = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}
    for i, a in enumerate(doc.get("accessors", [])):
        bv = doc["bufferViews"][a["bufferView"]]
        elem = comp[a["componentType"]] * ncomp[a["type"]]
        stride = bv.get("byteStride", elem)
        need = a.get("byteOffset", 0) + stride * (a["count"] - 1) + elem if a["count"] else 0
        if need > bv["byteLength"]:
            problems.append(f"accessor {i} runs past its bufferView")
    instances = 0
    for n in doc.get("nodes", []):
        ext = n.get("extensions", {}).get("EXT_mesh_gpu_instancing")
        if not ext:
            continue
        counts = {doc["accessors"][j]["count"] for j in ext["attributes"].values()}
        if len(counts) != 1:
            problems.append(f"node {n.get('name')}: instancing attributes differ in count {sorted(counts)}")
            continue
        from farm_pipeline.io.gltf import instance_trs

        t = instance_trs(doc, binv, n)[0]  # in the tile frame: the node's (cell's) translation applied
        instances += len(t)
        if not np.isfinite(t).all():
            problems.append(f"node {n.get('name')}: non-finite instance translations")
        elif size_xz is not None and len(t):
            w, h = size_xz
            out = (t[:, 0] < -margin_m) | (t[:, 0] > w + margin_m) | (t[:, 2] > margin_m) | (t[:, 2] < -h - margin_m)
            if out.any():
                problems.append(f"node {n.get('name')}: {int(out.sum())} instances outside the tile")
    if instances and "EXT_mesh_gpu_instancing" not in doc.get("extensionsUsed", []):
        problems.append("EXT_mesh_gpu_instancing used but not declared")
    stats = {"instances": instances, "meshes": len(doc.get("meshes", [])), "bin_bytes": blen}
    return not problems, "; ".join(problems) or "glb is structurally valid", stats
