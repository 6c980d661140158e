"""Synthetic farmsteads (issue 21 item 5): truth consistent with the rasters, off by default."""

import numpy as np
import shapely

from farm_pipeline.synth.farm import CLASS_BUILDING, CLASS_FIELD, CLASS_TREE, CLASS_YARD, generate_farm


def test_farmstead_truth_matches_the_rasters_and_is_deterministic():
    a = generate_farm(seed=1, size_m=256, pixel_size=1.0, farmstead=True)
    b = generate_farm(seed=1, size_m=256, pixel_size=1.0, farmstead=True)
    assert np.array_equal(a.rgb, b.rgb) and a.farmsteads.equals(b.farmsteads)
    fs = a.farmsteads
    assert (fs.kind == "yard").sum() == 1 and set(fs.kind) >= {"yard", "house", "barn", "shed", "bin"}
    yard = fs[fs.kind == "yard"].geometry.iloc[0]
    bld = fs[fs.kind != "yard"]
    assert all(yard.contains(g) for g in bld.geometry)
    assert not shapely.union_all(bld.geometry.values).area < bld.area_m2.sum() - 1e-6  # no overlaps
    px_b = (a.class_map == CLASS_BUILDING).sum() * a.pixel_size**2
    assert abs(px_b - bld.area_m2.sum()) < 0.1 * bld.area_m2.sum()
    # no field or tree inside the yard; the yard class fills it
    inv = ~a.transform
    c0, r0 = inv * (yard.bounds[0], yard.bounds[3])
    c1, r1 = inv * (yard.bounds[2], yard.bounds[1])
    win = a.class_map[int(r0):int(r1), int(c0):int(c1)]
    assert np.isin(win, (CLASS_YARD, CLASS_BUILDING)).mean() > 0.6
    inside = shapely.contains_xy(yard.buffer(-1.0), *(a.transform * np.meshgrid(np.arange(a.shape[1]) + 0.5,
                                                                            np.arange(a.shape[0]) + 0.5)))
    assert not np.isin(a.class_map[inside], (CLASS_FIELD, CLASS_TREE)).any()
    # roofs carry no vegetation signal: NIR below red on every roof
    roof = a.class_map == CLASS_BUILDING
    assert (a.nir[roof].astype(int) <= a.rgb[roof][:, 0].astype(int) + 5).mean() > 0.95


def test_farmstead_off_leaves_the_scene_unchanged():
    off = generate_farm(seed=1, size_m=256, pixel_size=1.0)
    assert off.farmsteads is None
    on = generate_farm(seed=1, size_m=256, pixel_size=1.0, farmstead=True)
    assert len(on.farmsteads) and not np.array_equal(off.rgb, on.rgb)  # the farmstead is painted
    again = generate_farm(seed=1, size_m=256, pixel_size=1.0, farmstead=False)
    assert np.array_equal(off.rgb, again.rgb) and np.array_equal(off.class_map, again.class_map)
    # a scene too small for a yard beside the main road: an empty truth table, the image unchanged
    small_off = generate_farm(seed=2, size_m=192, pixel_size=1.0)
    small = generate_farm(seed=2, size_m=192, pixel_size=1.0, farmstead=True)
    assert len(small.farmsteads) == 0 and np.array_equal(small.rgb, small_off.rgb)
