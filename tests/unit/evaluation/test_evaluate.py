"""Tests of farm_pipeline.evaluation.metrics and farm_pipeline.evaluation.baseline on synthetic pairs with known answers."""

from __future__ import annotations

import math

import numpy as np
import pytest
from affine import Affine

from farm_pipeline.core.context import TileContext
from farm_pipeline.evaluation import metrics as ev
from farm_pipeline.evaluation.baseline import BaselineParams, baseline_crop_instances, baseline_tree_points
from farm_pipeline.core.errors import ConfigError, InputError


def _stripes(h, w, angle_deg, period=8.0, lo=60, hi=200):
    """Stripes whose crests run along ``angle_deg`` (image space, +col towards +row)."""
    rr, cc = np.mgrid[0:h, 0:w].astype(np.float64)
    t = math.radians(angle_deg)
    # normal of the stripe direction
    u = -cc * math.sin(t) + rr * math.cos(t)
    g = np.where(np.sin(2 * np.pi * u / period) > 0, hi, lo).astype(np.uint8)
    return np.repeat(g[..., None], 3, axis=2)


def _noise(h, w, seed=0):
    return np.random.default_rng(seed).integers(0, 256, (h, w, 3), dtype=np.uint8)


# ----------------------------------------------------------------------------- pixel metrics


def test_identical_images_give_inf_psnr_and_unit_ms_ssim():
    img = _noise(192, 200)
    assert ev.psnr(img, img) == math.inf
    assert ev.ms_ssim(img, img) == pytest.approx(1.0, abs=1e-5)
    assert ev.ssim(img, img) == pytest.approx(1.0, abs=1e-5)


def test_psnr_known_value_and_valid_mask():
    a = np.full((20, 20, 3), 100, np.uint8)
    b = a.copy()
    b[:, :10] = 110  # half the pixels off by 10: MSE = 50
    assert ev.psnr(a, b) == pytest.approx(10 * math.log10(255 ** 2 / 50.0), abs=1e-9)
    valid = np.zeros((20, 20), bool)
    valid[:, 10:] = True  # only the equal half
    assert ev.psnr(a, b, valid) == math.inf


def test_ms_ssim_orders_degradations_and_rejects_small_crops():
    img = _stripes(200, 200, 30)
    mild = np.clip(img.astype(int) + np.random.default_rng(1).normal(0, 10, img.shape), 0, 255).astype(np.uint8)
    bad = _noise(200, 200, 2)
    assert 1.0 > ev.ms_ssim(mild, img) > ev.ms_ssim(bad, img)
    with pytest.raises(InputError, match="160"):
        ev.ms_ssim(img[:150, :150], img[:150, :150])
    m = ev.fidelity_metrics(img[:150, :150], img[:150, :150], pixel_size=1.0)
    assert m["ms_ssim"] is None and any("MS-SSIM" in n for n in m["notes"])
    assert m["ssim"] == pytest.approx(1.0, abs=1e-5)


def test_shape_mismatch_is_a_clear_error():
    with pytest.raises(InputError, match="differs"):
        ev.psnr(np.zeros((10, 10, 3), np.uint8), np.zeros((10, 12, 3), np.uint8))


def test_metrics_use_the_core_only():
    img = _noise(260, 260, 3)
    render = img.copy()
    render[:30] = 0  # the halo is wrong, the core is exact
    core = (slice(30, 230), slice(30, 230))
    m = ev.fidelity_metrics(render, img, pixel_size=1.0, core=core)
    assert m["psnr"] == math.inf and m["ms_ssim"] == pytest.approx(1.0, abs=1e-5)
    assert m["core_shape"] == [200, 200]
    # a core-sized render is accepted as is
    m2 = ev.fidelity_metrics(img[core], img, pixel_size=1.0, core=core)
    assert m2["psnr"] == math.inf
    with pytest.raises(InputError, match="matches neither"):
        ev.fidelity_metrics(img[:100, :100], img, pixel_size=1.0, core=core)


# ----------------------------------------------------------------------------- LPIPS


def test_lpips_is_unavailable_without_local_weights(monkeypatch):
    for k in ("FARM_LPIPS_BACKBONE", "FARM_LPIPS_LINEAR", "FARM_LPIPS_NET"):
        monkeypatch.delenv(k, raising=False)
    metric, why = ev.load_lpips()
    assert metric is None and "unavailable" in why
    with pytest.raises(ConfigError):
        ev.LPIPS(ev.LPIPSConfig())
    img = _noise(170, 170)
    assert ev.fidelity_metrics(img, img, pixel_size=1.0, lpips_note=why)["lpips"] is None


def test_lpips_loads_local_files_and_checks_them(tmp_path):
    """The loader path with weight files written here (random values, only to exercise the
    code path: real evaluations need the published weights)."""
    import torch
    import torchvision

    torch.manual_seed(0)
    bb = tmp_path / "alexnet.pth"
    torch.save(torchvision.models.alexnet(weights=None).state_dict(), bb)
    lin = tmp_path / "alex_lin.pth"
    torch.save({f"lin{i}.model.1.weight": torch.rand(1, c, 1, 1) for i, c in enumerate((64, 192, 384, 256, 256))},
               lin)
    metric, _ = ev.load_lpips(ev.LPIPSConfig(net="alex", backbone_weights=str(bb), linear_weights=str(lin)))
    a = _noise(64, 64, 4)
    b = _noise(64, 64, 5)
    assert metric(a, a) == pytest.approx(0.0, abs=1e-7)
    assert metric(a, b) > 0
    bad = tmp_path / "bad_lin.pth"
    torch.save({"lin0.model.1.weight": torch.rand(1, 3, 1, 1)}, bad)
    with pytest.raises(InputError, match="lin0"):
        ev.LPIPS(ev.LPIPSConfig(backbone_weights=str(bb), linear_weights=str(bad)))
    with pytest.raises(InputError, match="does not exist"):
        ev.LPIPS(ev.LPIPSConfig(backbone_weights=str(tmp_path / "nope.pth"), linear_weights=str(lin)))


# ----------------------------------------------------------------------------- row directions


@pytest.mark.parametrize("angle", [0.0, 25.0, 90.0, 135.0])
def test_structure_tensor_finds_the_stripe_direction(angle):
    a, c = ev.structure_tensor_direction(_stripes(96, 96, angle))
    assert math.degrees(ev._angle_diff(a, math.radians(angle))) < 2.0
    assert c > 0.8


def _two_field_scene(render_angles, image_angles=(20.0, 110.0)):
    h, w = 128, 256
    ids = np.zeros((h, w), np.int32)
    ids[8:120, 8:124] = 1
    ids[8:120, 132:248] = 2
    img = np.full((h, w, 3), 120, np.uint8)
    ren = img.copy()
    for fid, ia, ra in zip((1, 2), image_angles, render_angles):
        m = ids == fid
        img[m] = _stripes(h, w, ia)[m]
        ren[m] = _stripes(h, w, ra)[m]
    return ren, img, ids


def test_row_direction_agreement_known_answers():
    ren, img, ids = _two_field_scene((20.0, 110.0))
    r = ev.row_direction_agreement(ren, img, ids, 0.5)
    assert r["row_fields_evaluated"] == 2
    assert r["row_direction_agreement"] == pytest.approx(1.0)
    assert r["row_direction_mean_cos"] > 0.99
    # field 2 rotated by 90 degrees: half the (equal-area) fields disagree, |cos| ~ 0 there
    ren, img, ids = _two_field_scene((20.0, 20.0))
    r = ev.row_direction_agreement(ren, img, ids, 0.5)
    assert r["row_direction_agreement"] == pytest.approx(0.5, abs=0.01)
    assert r["row_direction_mean_cos"] == pytest.approx(0.5, abs=0.03)
    # rotated by 30 degrees: outside the 10 degree tolerance, |cos 30| = 0.866
    ren, img, ids = _two_field_scene((50.0, 140.0))
    r = ev.row_direction_agreement(ren, img, ids, 0.5)
    assert r["row_direction_agreement"] == pytest.approx(0.0)
    assert r["row_direction_mean_cos"] == pytest.approx(math.cos(math.radians(30)), abs=0.03)
    assert r["row_direction_median_error_deg"] == pytest.approx(30.0, abs=2.0)


def test_render_without_rows_does_not_agree_and_flat_image_is_not_evaluated():
    ren, img, ids = _two_field_scene((20.0, 110.0))
    flat = ren.copy()
    flat[ids == 1] = 90
    r = ev.row_direction_agreement(flat, img, ids, 0.5)
    assert r["row_direction_agreement"] == pytest.approx(0.5, abs=0.01)
    r = ev.row_direction_agreement(ren, np.full_like(img, 90), ids, 0.5)
    assert r["row_fields_evaluated"] == 0 and r["row_direction_agreement"] is None


def test_field_outline_does_not_bias_the_direction():
    """A bright field on dark ground with vertical stripes: the outline's long horizontal
    edges are eroded away, the stripes win."""
    h, w = 80, 240
    ids = np.zeros((h, w), np.int32)
    ids[20:60, 10:230] = 1
    img = np.zeros((h, w, 3), np.uint8)
    st = _stripes(h, w, 90.0, period=10, lo=150, hi=250)
    img[ids == 1] = st[ids == 1]
    df = ev.field_row_directions(img, img, ids, 1.0, edge_margin_m=3.0)
    assert math.degrees(ev._angle_diff(df["image_angle"][0], math.pi / 2)) < 3.0


# ----------------------------------------------------------------------------- trees, roads


def _discs(h, w, centres, r=6, bg=(150, 170, 110), tree=(40, 80, 35)):
    img = np.empty((h, w, 3), np.uint8)
    img[:] = bg
    yy, xx = np.mgrid[0:h, 0:w]
    m = np.zeros((h, w), bool)
    for cy, cx in centres:
        m |= (yy - cy) ** 2 + (xx - cx) ** 2 <= r * r
    img[m] = tree
    return img, m


def test_tree_cover_iou_known_answers():
    cs = [(20, 20), (20, 60), (60, 40)]
    img, m = _discs(100, 100, cs)
    assert ev.tree_cover_agreement(img, img)["tree_cover_iou"] == pytest.approx(1.0)
    shifted, m2 = _discs(100, 100, [(20, 20), (20, 60), (80, 80)])
    exp = (m & m2).sum() / (m | m2).sum()
    r = ev.tree_cover_agreement(shifted, img)
    assert r["tree_cover_iou"] == pytest.approx(exp, abs=1e-9)
    assert r["tree_cover_image"] == pytest.approx(m.mean(), abs=1e-9)
    none, _ = _discs(100, 100, [])
    assert ev.tree_cover_agreement(none, img)["tree_cover_iou"] == pytest.approx(0.0)


def test_road_overlap_relaxed_measures():
    ref = np.zeros((50, 50), bool)
    ref[24:27, :] = True
    assert ev.road_overlap(ref, ref, 1.0)["road_f1"] == pytest.approx(1.0)
    shifted = np.roll(ref, 2, axis=0)  # 2 m off: within a 3 m tolerance, IoU drops
    r = ev.road_overlap(shifted, ref, 1.0, tol_m=3.0)
    assert r["road_f1"] == pytest.approx(1.0) and r["road_iou"] == pytest.approx(1 / 5)
    far = np.roll(ref, 15, axis=0)
    assert ev.road_overlap(far, ref, 1.0)["road_f1"] is None or ev.road_overlap(far, ref, 1.0)["road_f1"] == 0


def test_road_mask_from_edges_has_the_width():
    from farm_pipeline.environment.roads import road_mask_from_edges

    import geopandas as gpd
    from shapely.geometry import LineString

    edges = gpd.GeoDataFrame({"width_m": [4.0]}, geometry=[LineString([(0, 25), (50, 25)])])
    m = road_mask_from_edges(edges, Affine(1, 0, 0, 0, -1, 50), (50, 50))
    assert m[:, 25].sum() == 4
    # missing / impossible widths get the road PLM's default width; no edges: an empty mask
    edges["width_m"] = [np.nan]
    assert road_mask_from_edges(edges, Affine(1, 0, 0, 0, -1, 50), (50, 50), default_width_m=6.0)[:, 25].sum() == 6
    assert not road_mask_from_edges(None, Affine(1, 0, 0, 0, -1, 50), (50, 50)).any()
    assert not hasattr(ev, "road_mask_from_edges")  # one road mask in the code base


# ----------------------------------------------------------------------------- ablation switches


def test_switches_and_variants():
    assert ev.VARIANTS["ours"] == ev.PLMSwitches()
    assert not ev.VARIANTS["no_crop_layout"].crop_layout and ev.VARIANTS["no_crop_layout"].trees_plm
    assert not ev.VARIANTS["no_vitality"].crop_vitality
    assert not ev.VARIANTS["no_trees"].trees_plm
    with pytest.raises(Exception):
        ev.PLMSwitches(crop_layout=False, bogus=1)
    assert ev.AblationConfig is ev.PLMSwitches


def test_switch_vitality_constant_keeps_nan():
    v = np.array([[0.1, 0.9], [np.nan, 0.5]], np.float32)
    assert ev.switch_vitality(v, ev.VARIANTS["ours"]) is v
    c = ev.switch_vitality(v, ev.VARIANTS["no_vitality"])
    assert np.isnan(c[1, 0]) and np.allclose(c[np.isfinite(c)], 0.5)
    c2 = ev.switch_vitality(v, ev.PLMSwitches(crop_vitality=False, constant_vitality=0.8))
    assert np.allclose(c2[np.isfinite(c2)], 0.8)


def test_switch_tree_params_makes_the_draw_uniform_with_same_count():
    from farm_pipeline.environment.trees import TreeParams

    p, kinds = ev.switch_tree_params(TreeParams(), {1: "clustered", 2: "linear"}, ev.VARIANTS["ours"])
    assert p == TreeParams() and kinds == {1: "clustered", 2: "linear"}
    info = {"cluster_trees": 30, "line_trees": 5, "trees": 20, "crown_radius_m": 2.5}
    p, kinds = ev.switch_tree_params(TreeParams(), {1: "clustered", 2: "linear"}, ev.VARIANTS["no_trees"], info)
    assert p.k == 1 and tuple(p.weights) == (1.0,) and p.n_trees == 35 and p.crown_radius_m == 2.5
    assert kinds == {1: "clustered", 2: "clustered"}


def test_uniform_tree_switch_spreads_trees_over_ground_clusters():
    """Full PLM: trees avoid the bright (ground-like) half of the forest mask; switched off,
    they spread uniformly over it."""
    from farm_pipeline.environment.trees import TreeParams, place_trees

    h, w = 96, 96
    rgb = np.zeros((h, w, 3), np.uint8)
    rgb[:, :48] = (35, 75, 30)      # canopy
    rgb[:, 48:] = (170, 150, 110)   # bare ground inside the forest mask
    ids = np.ones((h, w), np.int32)
    tr = Affine(0.5, 0, 0, 0, -0.5, 48)
    prm = TreeParams(k=2, crown_radius_m=1.0, n_trees=60)
    full = place_trees(TileContext(key="t", transform=tr, pixel_size=0.5, seed=1, rgb=rgb),
                       ids, {1: "clustered"}, params=prm)
    p2, kinds = ev.switch_tree_params(prm, {1: "clustered"}, ev.VARIANTS["no_trees"], full.info)
    abl = place_trees(TileContext(key="t", transform=tr, pixel_size=0.5, seed=1, rgb=rgb), ids, kinds, params=p2)
    share_full = float((full.points["x"] > 24).mean())
    share_abl = float((abl.points["x"] > 24).mean())
    assert share_full < 0.05
    assert 0.3 < share_abl < 0.7
    assert abs(len(abl.points) - len(full.points)) <= 0.2 * len(full.points)


def test_layout_without_image_rows_follows_the_given_angle():
    from farm_pipeline.fields.matching import load_crop_table

    table = load_crop_table()
    ids = np.zeros((120, 120), np.int32)
    ids[10:110, 10:110] = 1
    sw = ev.PLMSwitches(crop_layout=False, layout_orientation="fixed", fixed_angle_deg=30.0)
    angles = ev.field_angles_for_ablation(ids, sw)
    assert angles == {1: pytest.approx(math.radians(30.0))}
    lay = ev.layout_without_image_rows(ids, 0.5, {1: "corn"}, table, angles)
    dense = [s for f, k, s in lay.strands if k == "dense"]
    assert len(dense) > 5
    d = np.concatenate([np.diff(s, axis=0) for s in dense])
    ang = np.arctan2(d[:, 1], d[:, 0]) % np.pi
    med = float(np.degrees(np.median(np.abs(((ang - math.radians(30)) + np.pi / 2) % np.pi - np.pi / 2))))
    assert med < 5.0
    # random orientation: seeded, deterministic, different per field
    sw_r = ev.PLMSwitches(crop_layout=False)
    ids2 = ids.copy()
    ids2[60:110, 10:110] = 2
    a1 = ev.field_angles_for_ablation(ids2, sw_r, seed=3, tile_key="k")
    assert a1 == ev.field_angles_for_ablation(ids2, sw_r, seed=3, tile_key="k")
    assert a1[1] != a1[2] and all(0 <= v < math.pi for v in a1.values())


# ----------------------------------------------------------------------------- baseline


def test_baseline_crops_schema_density_and_seeding():
    from farm_pipeline.fields.placement import PLANT_COLUMNS
    from farm_pipeline.fields.matching import load_crop_table

    table = load_crop_table()
    ids = np.zeros((100, 100), np.int32)
    ids[:50, :] = 1
    ids[50:, :] = 2
    tr = Affine(0.5, 0, 1000.0, 0, -0.5, 2000.0)
    sub = {1: "corn", 2: "harvested"}
    df = baseline_crop_instances(ids, 0.5, tr, sub, table, seed=0, tile_key="t")
    assert list(df.columns) == PLANT_COLUMNS
    corn = table["corn"]
    area = 50 * 100 * 0.25
    assert len(df) == round(area / (corn.row_spacing_m * corn.plant_spacing_m))
    assert set(df["field_id"]) == {1}  # harvested land has no plants
    # all inside field 1: rows 0..50 -> y in (2000 - 25, 2000]
    assert df["y"].min() >= 1975.0 and df["y"].max() <= 2000.0
    assert df["x"].min() >= 1000.0 and df["x"].max() <= 1050.0
    # model variation: several stages, yaw covering the circle
    assert df["stage"].nunique() == 2 and df["yaw"].std() > 1.5
    # seeded: same inputs same table; another seed differs
    df2 = baseline_crop_instances(ids, 0.5, tr, sub, table, seed=0, tile_key="t")
    assert df.equals(df2)
    df3 = baseline_crop_instances(ids, 0.5, tr, sub, table, seed=1, tile_key="t")
    assert not np.allclose(df["x"].to_numpy(), df3["x"].to_numpy())
    # uniform: no preferred direction in the positions (vs a row layout)
    x = df["x"].to_numpy()
    assert abs(np.mean(x < 1025.0) - 0.5) < 0.02


def test_baseline_trees_schema_count_and_core_filter():
    from farm_pipeline.environment.trees import TREE_COLUMNS

    ids = np.zeros((80, 80), np.int32)
    ids[:40, :40] = 3
    tr = Affine(1.0, 0, 0, 0, -1.0, 80.0)
    p = BaselineParams(crown_radius_m=2.0)
    pts = baseline_tree_points(ids, 1.0, tr, "EPSG:32615", seed=0, tile_key="t", params=p)
    assert list(pts.columns[:-1]) == TREE_COLUMNS and pts.crs is not None
    assert len(pts) == round(1600 / (math.pi * 4.0))
    assert (pts["region_id"] == 3).all() and (pts["source"] == "baseline").all()
    assert pts["x"].max() <= 40 and pts["y"].min() >= 40
    core = baseline_tree_points(ids, 1.0, tr, None, seed=0, tile_key="t", params=p, keep_bounds=(0, 60, 20, 80))
    assert 0 < len(core) < len(pts)
    empty = baseline_tree_points(np.zeros((10, 10), np.int32), 1.0, tr, None)
    assert len(empty) == 0 and list(empty.columns[:-1]) == TREE_COLUMNS


def test_summarise_metrics():
    s = ev.summarise_metrics({"a": {"psnr": 10.0, "ms_ssim": 0.5}, "b": {"psnr": 20.0, "ms_ssim": None},
                              "c": {"psnr": float("inf")}})
    assert s["tiles"] == 3 and s["psnr"]["mean"] == 15.0 and s["psnr"]["count"] == 2
    assert s["ms_ssim"]["count"] == 1 and s["lpips"]["count"] == 0


def test_boundary_layout_ablation_runs_the_field_plm_without_orientation_signal():
    from farm_pipeline.fields.matching import load_crop_table

    table = load_crop_table()
    ids = np.zeros((100, 140), np.int32)
    ids[10:50, 10:130] = 1  # long side along +col
    rgb = _stripes(100, 140, 90.0)  # image rows across the long side
    sw = ev.PLMSwitches(crop_layout=False, layout_orientation="boundary")
    assert ev.field_angles_for_ablation(ids, sw) is None
    lay = ev.layout_without_image_rows(ids, 0.5, {1: "corn"}, table, None, rgb=rgb)
    assert (lay.summary["orientation_source"] == "boundary_fallback").all()
    dense = [s for f, k, s in lay.strands if k == "dense"]
    d = np.concatenate([np.diff(s, axis=0) for s in dense])
    ang = np.degrees(np.arctan2(np.abs(d[:, 1]), np.abs(d[:, 0])))
    assert np.median(ang) < 5.0  # along the boundary, not the image's 90 degrees


def test_fidelity_benchmark_rows_are_the_issue_15_rows():
    import importlib.util
    from pathlib import Path

    path = Path(__file__).resolve().parents[3] / "benchmarks" / "fidelity.py"
    spec = importlib.util.spec_from_file_location("fidelity_bench", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    assert set(mod.METHODS) == {"baseline", "baseline_fair", "ours_paper", "ours", "no_crop_layout", "no_vitality",
                                "no_trees"}
    assert set(mod.METRICS) == {"psnr", "ms_ssim", "row_direction_agreement", "tree_metric"}
    # scene-weighted: a scene of 3 tiles counts as much as a scene of 1
    a = mod.aggregate([{"ours": {"psnr": 10.0}}, {"ours": {"psnr": 10.0}}, {"ours": {"psnr": 10.0}}], ["ours"])
    b = mod.aggregate([{"ours": {"psnr": 20.0}}], ["ours"])
    agg = mod.scene_weighted({"a": a, "b": b}, ["ours"])
    assert agg["ours"]["psnr"] == 15.0
    js = mod.table_json(agg, {"a": a, "b": b}, {"a": 3, "b": 1}, with_lpips=False)
    assert js["psnr"] == {"ours": 15.0} and js["lpips"] is None
    assert js["per_scene"]["a"]["tiles"] == 3 and js["per_scene"]["b"]["psnr"] == {"ours": 20.0}
    assert list(js)[:4] == ["psnr", "ms_ssim", "row_direction_agreement", "tree_metric"]


def test_a_stray_edge_in_flat_soil_is_not_rows():
    """Flat field with one straight line across it: coherent tensor, but no support."""
    h, w = 120, 120
    ids = np.zeros((h, w), np.int32)
    ids[5:115, 5:115] = 1
    ren = np.full((h, w, 3), 110, np.uint8)
    ren[58:61, :] = 40  # one dark line along +col
    img = _stripes(h, w, 0.0)
    df = ev.field_row_directions(ren, img, ids, 0.5)
    assert df["render_coherence"][0] > 0.5 and df["render_support"][0] < 0.3
    assert df["image_support"][0] > 0.5
    r = ev.row_direction_agreement(ren, img, ids, 0.5)
    assert r["row_fields_evaluated"] == 1 and r["row_direction_agreement"] == 0.0
