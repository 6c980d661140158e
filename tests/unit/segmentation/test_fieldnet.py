"""Tests of the field network (farm_pipeline.segmentation.fieldnet), its training targets and
the delineation metrics (farm_pipeline.evaluation.delineation)."""

import numpy as np
import pytest
import torch

from farm_pipeline.core.errors import InputError
from farm_pipeline.evaluation import delineation as D
from farm_pipeline.segmentation import classifier as C
from farm_pipeline.segmentation import fieldnet as fn
from farm_pipeline.segmentation import fieldnet_train as T


# ----------------------------------------------------------------------------- weights


def test_committed_model_loads_with_weights_only_and_records_its_training():
    m = fn.load_default_field_model()
    assert isinstance(m.net, fn.FieldNet)
    assert m.net.training is False
    assert fn.DEFAULT_MODEL_PATH.stat().st_size < 8_000_000
    scenes = __import__("json").loads(m.info["scenes"])
    assert sum(not s.startswith("synth_") for s in scenes) == 33
    assert m.info["train_wall_s"] <= 30 * 60


def test_bad_weight_files_are_clear_errors(tmp_path):
    with pytest.raises(InputError, match="not found"):
        fn.load_field_model(tmp_path / "missing.pt")
    good = fn.DEFAULT_MODEL_PATH.read_bytes()
    trunc = tmp_path / "trunc.pt"
    trunc.write_bytes(good[: len(good) // 3])
    with pytest.raises(InputError, match="truncated"):
        fn.load_field_model(trunc)
    other = tmp_path / "other.pt"
    torch.save({"format": "something-else"}, str(other))
    with pytest.raises(InputError, match="not a farm-scene field model"):
        fn.load_field_model(other)
    blob = torch.load(str(fn.DEFAULT_MODEL_PATH), weights_only=True)
    blob["widths"] = [16, 24, 32, 48, 64]  # the state dict no longer fits
    wrong = tmp_path / "wrong.pt"
    torch.save(blob, str(wrong))
    with pytest.raises(InputError, match="do not fit"):
        fn.load_field_model(wrong)
    blob["arch"] = "fieldnet-unet-v0"
    torch.save(blob, str(wrong))
    with pytest.raises(InputError, match="architecture"):
        fn.load_field_model(wrong)


def test_save_load_round_trip_gives_the_same_maps(tmp_path):
    torch.manual_seed(0)
    net = fn.FieldNet((8, 8, 8, 8, 8)).eval()
    fn.save_field_model(net, tmp_path / "m.pt", {"note": "test"})
    m = fn.load_field_model(tmp_path / "m.pt")
    rgb = np.random.default_rng(0).integers(0, 255, (100, 90, 3), dtype=np.uint8)
    a = fn.predict_maps(m, rgb, None, 1.0)
    b = fn.predict_maps(m, rgb, None, 1.0)
    assert a.extent.shape == (50, 45)  # 1 m -> 2 m working grid
    for x, y in ((a.extent, b.extent), (a.boundary, b.boundary), (a.distance, b.distance)):
        np.testing.assert_array_equal(x, y)
        # outputs on the 2^-16 grid (machine-independent thresholds)
        np.testing.assert_array_equal(np.round(x * 65536) / 65536, x)


def test_pixel_size_range():
    assert fn.in_trained_range(0.5) and fn.in_trained_range(1.0) and fn.in_trained_range(2.0)
    assert not fn.in_trained_range(5.0) and not fn.in_trained_range(0.1)


# ----------------------------------------------------------------------------- instances


def _maps(extent, boundary, distance):
    return fn.FieldMaps(extent.astype(np.float32), boundary.astype(np.float32), distance.astype(np.float32), 1.0)


def _distance_of(lab):
    from scipy import ndimage as ndi

    d = np.zeros(lab.shape)
    for i in np.unique(lab[lab > 0]):
        d = np.maximum(d, ndi.distance_transform_edt(lab == i))
    return np.minimum(d * fn.WORK_PIXEL_SIZE, fn.D_MAX_M) / fn.D_MAX_M


def test_instances_split_on_a_strong_boundary_and_merge_across_a_weak_one():
    truth = np.zeros((120, 200), np.int32)
    truth[10:110, 10:95] = 1
    truth[10:110, 100:190] = 2
    ext = (truth > 0).astype(float)
    bnd = np.zeros(truth.shape)
    bnd[:, 93:102] = 0.95  # a road between the two fields
    bnd[8:12, :] = bnd[108:112, :] = bnd[:, 8:12] = bnd[:, 188:192] = 0.9
    # a weak internal "tillage" line inside field 2, also cutting the distance map
    bnd[:, 140:143] = 0.2
    dist = _distance_of(truth)
    dist[:, 138:145] = 0.0
    lab = fn.instances_from_maps(_maps(ext, bnd, dist))
    assert lab.max() == 2
    pm = D.best_match_iou(truth, lab)
    assert pm.min() > 0.95


def test_instances_drop_fields_below_the_minimum_area():
    truth = np.zeros((60, 60), np.int32)
    truth[5:15, 5:15] = 1  # 10 x 10 px at 2 m = 400 m2 < 600 m2
    truth[25:55, 25:55] = 2
    lab = fn.instances_from_maps(_maps((truth > 0).astype(float), np.zeros(truth.shape), _distance_of(truth)))
    assert lab.max() == 1 and (lab[30, 30] == 1) and lab[10, 10] == 0


def test_classify_regions_follows_the_field_probability():
    rng = np.random.default_rng(1)
    rgb = rng.integers(60, 200, (80, 80, 3), dtype=np.uint8)
    labels = np.ones((80, 80), np.int32)
    labels[:, 40:] = 2
    prob = np.zeros((80, 80), np.uint8)
    prob[:, :40] = 230
    prob[:, 40:] = 40
    df = C.classify_regions(rgb, labels, 1.0, field_prob=prob)
    lab = dict(zip(df["region_id"], df["label"]))
    assert lab[1] == "field" and lab[2] in ("tree", "background")
    np.testing.assert_allclose(df["prob_field"].iloc[0], 230 / 255, atol=1e-4)
    P = df[["prob_background", "prob_field", "prob_tree"]].to_numpy()
    np.testing.assert_allclose(P.sum(axis=1), 1.0, atol=1e-5)


# ----------------------------------------------------------------------------- training targets


def test_targets_treat_unlabelled_pixels_as_unknown():
    ids = np.zeros((40, 40), np.int32)
    ids[10:30, 10:30] = 1
    ext_t, ext_w, bnd_t, bnd_w, dist_t, dist_w = T.targets(ids, 0.25)
    assert ext_t[20, 20] == 1 and ext_w[20, 20] == 1
    assert ext_t[2, 2] == 0 and ext_w[2, 2] == pytest.approx(0.25)  # weak prior only
    assert bnd_w[2, 2] == 0 and dist_w[2, 2] == 0  # boundary / distance: unknown
    assert bnd_t[10, 20] == 1 and bnd_t[9, 20] == 1  # the outline, both sides
    assert bnd_t[20, 20] == 0 and bnd_w[20, 20] == 1  # inside: no boundary, learnt
    # 9 px to the nearest outline pixel (both sides of an outline are edge pixels)
    assert dist_t[20, 20] == pytest.approx(9 * fn.WORK_PIXEL_SIZE / fn.D_MAX_M, abs=1e-6)
    known = ids.copy()
    known[known == 0] = T.KNOWN_NOT_FIELD  # synthetic truth: full weight everywhere
    _, ext_w2, _, bnd_w2, _, _ = T.targets(known, 0.25)
    assert ext_w2.min() == 1 and bnd_w2.min() == 1


def test_cv_folds_partition_the_scenes():
    from farm_pipeline.segmentation import fieldnet_train as mod

    names = [f"s{i:02d}" for i in range(33)]
    f = mod.cv_folds(names, 5)
    assert set(f) == set(names) and sorted(set(f.values())) == [0, 1, 2, 3, 4]
    sizes = np.bincount(list(f.values()))
    assert sizes.max() - sizes.min() <= 1
    assert f == mod.cv_folds(list(reversed(names)), 5)  # independent of the listing order


# ----------------------------------------------------------------------------- metrics


def test_delineation_metrics_on_known_truth():
    gt = np.zeros((100, 100), np.int32)
    gt[10:50, 10:90] = 1
    gt[55:90, 10:90] = 2
    perfect = D.score_scene(gt, gt > 0, gt, 1.0)
    assert perfect["polygon_iou_median"] == 1.0 and perfect["boundary_f1_3m"] == 1.0
    assert perfect["over_segmentation"] == 1.0 and perfect["field_iou"] == 1.0
    split = gt.copy()
    split[10:50, 50:90] = 3  # field 1 cut in two halves
    s = D.score_scene(gt, gt > 0, split, 1.0)
    assert s["over_segmentation"] == pytest.approx(1.5)
    assert D.best_match_iou(gt, split)[0] == pytest.approx(0.5)
    assert s["boundary_f1_3m"] < 1.0
    # a predicted field where nothing is labelled does not cost boundary precision
    far = np.zeros((140, 140), np.int32)
    far[:100, :100] = gt
    farp = far.copy()
    farp[110:135, 110:135] = 7
    assert D.boundary_f1(far, farp, 1.0)["f1"] == 1.0


def test_committed_model_delineates_a_synthetic_farm():
    """Synthetic truth (not a real-scene figure): the committed network finds the fields."""
    from farm_pipeline.synth import farm as synth

    sc = synth.generate_farm(seed=4242, size_m=384.0, pixel_size=0.5)
    lab, ext = fn.field_instances(sc.rgb, None, 0.5, fn.load_default_field_model())
    truth = np.asarray(sc.field_id_map)
    assert D.class_iou(lab > 0, truth > 0) > 0.8
    assert np.median(D.best_match_iou(truth, lab)) > 0.6


def test_held_out_model_is_the_fold_that_never_saw_the_scene(tmp_path):
    import json as _json

    import cv2
    import pytest

    from farm_pipeline.core.errors import InputError
    from farm_pipeline.segmentation import fieldnet_train as T
    from farm_pipeline.segmentation.fieldnet import FieldNet, save_field_model

    data = tmp_path / "data"
    d = data / "agoro_naip_fields_x"
    d.mkdir(parents=True)
    names = [f"s{i:02d}" for i in range(7)]
    ann = {}
    for n in names:
        cv2.imwrite(str(d / f"{n}.png"), np.zeros((8, 8, 3), np.uint8))
        ann[n] = {"filename": f"{n}.png", "regions": []}
    (d / "annotations_subset.json").write_text(_json.dumps(ann))
    folds = T.cv_folds(names, 3)
    models = tmp_path / "cv"
    net = FieldNet(widths=(4, 4, 4, 4, 4))
    for k in range(3):
        train = [n for n in names if folds[n] != k]
        save_field_model(net, models / f"fold{k}of3.pt", {"scenes": _json.dumps(train)})
    for n in names:
        p = T.held_out_model(models, n, data, k=3)
        assert p == models / f"fold{folds[n]}of3.pt"
    assert T.held_out_model(models, "not-a-labelled-scene", data, k=3) is None
    # a fold file that did see the scene is refused, never used as "held out"
    k0 = folds[names[0]]
    save_field_model(net, models / f"fold{k0}of3.pt", {"scenes": _json.dumps(names)})
    with pytest.raises(InputError, match="was trained on s00"):
        T.held_out_model(models, names[0], data, k=3)
    (models / f"fold{k0}of3.pt").unlink()
    with pytest.raises(InputError, match="no fold model"):
        T.held_out_model(models, names[0], data, k=3)
