"""Tests of farm_pipeline.segmentation.classifier: eq. (1) Y = c(f(I ⊙ M)) (paper sec. 4)."""

from pathlib import Path

import numpy as np
import pytest
import torch

from farm_pipeline.segmentation import classifier as C
from farm_pipeline.segmentation import layers as L
from farm_pipeline.segmentation import proposals as segment
from farm_pipeline.core.errors import ConfigError, InputError

DATA = Path(__file__).resolve().parents[4] / "shared" / "data"


def test_shape_features_width_and_compactness():
    lab = np.zeros((120, 120), np.int32)
    yy, xx = np.mgrid[0:120, 0:120]
    lab[(yy - 40) ** 2 + (xx - 40) ** 2 < 30**2] = 1  # disc r = 30 px
    lab[100:110, 5:115] = 2  # 10 px x 110 px strip
    S = C.shape_features(lab, 0.5, np.array([1, 2]))
    # width = 2 x inscribed radius, in metres
    assert abs(10 ** S[0, 1] - 30.0) < 2.5  # disc diameter 60 px = 30 m
    assert abs(10 ** S[1, 1] - 5.0) < 1.0  # strip 10 px = 5 m
    assert S[0, 3] > 0.7 and S[1, 3] < 0.4  # compactness
    assert S[1, 2] > S[0, 2] + 0.8  # elongation (log10)
    np.testing.assert_allclose(10 ** S[1, 0], 10 * 110 * 0.25, rtol=1e-4)


def _blobs(n, seed):
    rs = np.random.default_rng(seed)
    X = np.concatenate([rs.normal(m, 1.0, (n, 6)) for m in (0.0, 3.0, -3.0)]).astype(np.float32)
    y = np.repeat(np.arange(3), n)
    return X, y


def test_fit_is_deterministic_and_learns(tmp_path):
    X, y = _blobs(60, 0)
    a = C.fit_classifier(X, y, seed=3, epochs=150)
    b = C.fit_classifier(X, y, seed=3, epochs=150)
    for (ka, va), (kb, vb) in zip(a.state_dict().items(), b.state_dict().items()):
        assert ka == kb and torch.equal(va, vb)
    Xt, yt = _blobs(50, 1)
    assert (a.predict_proba(Xt).argmax(1) == yt).mean() > 0.95
    p = C.save_classifier(a, tmp_path / "m.pt")
    m = C.load_classifier(p)
    np.testing.assert_allclose(m.predict_proba(Xt), a.predict_proba(Xt), atol=1e-6)


def test_load_errors(tmp_path):
    with pytest.raises(InputError, match="not found"):
        C.load_classifier(tmp_path / "none.pt")
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"garbage")
    with pytest.raises(InputError):
        C.load_classifier(bad)
    torch.save({"format": "something else"}, tmp_path / "other.pt")
    with pytest.raises(InputError, match="not a farm-scene"):
        C.load_classifier(tmp_path / "other.pt")
    with pytest.raises(ConfigError):
        C.region_descriptors(np.zeros((8, 8, 3), np.uint8), np.ones((8, 8), np.int32), 1.0, feature="vgg")


def test_committed_model_is_small_and_documented():
    assert C.DEFAULT_MODEL_PATH.is_file()
    assert C.DEFAULT_MODEL_PATH.stat().st_size < 1_000_000
    m = C.load_default_classifier()
    assert m.feature == "texture"
    assert m.meta["loso_naip_mean_accuracy"] is None or m.meta["loso_naip_mean_accuracy"] > 0.8
    assert "classify train" in m.meta["command"]


def test_default_model_on_unseen_synthetic_farm():
    """Seeded synthetic farm (not a training seed): area-weighted region accuracy vs truth."""
    from farm_pipeline.synth import farm as synth

    sc = synth.generate_farm(seed=4242, size_m=192.0, pixel_size=0.5)
    truth = np.zeros(sc.class_map.shape, np.uint8)
    truth[sc.class_map == synth.CLASS_FIELD] = 1
    truth[sc.class_map == synth.CLASS_TREE] = 2
    labels = segment.propose_regions(sc.rgb, None, 0.5)
    df = C.classify_regions(sc.rgb, labels, 0.5)
    assert list(df.columns) == ["region_id", "label", "prob_background", "prob_field", "prob_tree", "area_m2"]
    np.testing.assert_allclose(df[["prob_background", "prob_field", "prob_tree"]].sum(1), 1.0, atol=1e-5)
    y = C.region_truth(labels, truth, df.region_id.to_numpy(), 0.0)
    pred = df.label.map({c: i for i, c in enumerate(C.CLASSES)}).to_numpy()
    w = df.area_m2.to_numpy()
    assert (w * (pred == y)).sum() / w.sum() > 0.8
    lay = L.build_layers(labels, df, sc.rgb, 0.5)
    f_iou = ((lay.class_map == 1) & (truth == 1)).sum() / ((lay.class_map == 1) | (truth == 1)).sum()
    assert f_iou > 0.6  # all-field guess: ~0.38 on this scene


def test_bad_scenes_do_not_crash():
    """Single-colour tile, all-forest tile: valid (possibly empty) layers."""
    from farm_pipeline.synth import farm as synth

    flat = np.full((128, 128, 3), (120, 140, 90), np.uint8)
    lab = segment.propose_regions(flat, None, 0.5)
    df = C.classify_regions(flat, lab, 0.5)
    lay = L.build_layers(lab, df, flat, 0.5)
    assert len(df) == 1 and lay.class_map.shape == (128, 128)
    # all forest: a crop of a synthetic woodlot
    sc = synth.generate_farm(seed=7, size_m=256.0, pixel_size=0.5)
    tree = sc.class_map == synth.CLASS_TREE
    rr, cc = np.nonzero(tree)
    k = np.argmin((rr - rr.mean()) ** 2 + (cc - cc.mean()) ** 2)
    r0, c0 = max(0, rr[k] - 24), max(0, cc[k] - 24)
    crop = np.ascontiguousarray(sc.rgb[r0 : r0 + 48, c0 : c0 + 48])
    lab = segment.propose_regions(crop, None, 0.5)
    lay = L.build_layers(lab, C.classify_regions(crop, lab, 0.5), crop, 0.5)
    assert lay.class_map.shape == crop.shape[:2]
    assert set(np.unique(lay.class_map)) <= {0, 1, 2}


def test_resnet_path_with_random_weights(tmp_path):
    """The paper's f with a RANDOMLY initialised resnet34 saved to a local file (shape/format only)."""
    import torchvision

    torch.manual_seed(0)
    wpath = tmp_path / "resnet34.pth"
    torch.save(torchvision.models.resnet34(weights=None).state_dict(), wpath)
    f = C.ResNetRegionFeatures(wpath)
    rgb = np.random.default_rng(0).integers(0, 255, (96, 128, 3), dtype=np.uint8)
    lab = np.ones((96, 128), np.int32)
    lab[:, 64:] = 2
    lab[5:8, 5:8] = 3  # smaller than a feature cell
    ids, X = C.region_descriptors(rgb, lab, 1.0, feature="resnet34", resnet=f)
    assert ids.tolist() == [1, 2, 3] and X.shape == (3, 512 + 4) and np.isfinite(X).all()
    m = C.fit_classifier(X, np.array([0, 1, 2]), feature="resnet34", epochs=5)
    df = C.classify_regions(rgb, lab, 1.0, m, resnet=f)
    assert len(df) == 3
    with pytest.raises(InputError, match="does not exist"):
        C.ResNetRegionFeatures(tmp_path / "missing.pth")
    torch.save({"fc.weight": torch.zeros(3, 3)}, tmp_path / "wrong.pth")
    with pytest.raises(InputError, match="resnet34"):
        C.ResNetRegionFeatures(tmp_path / "wrong.pth")
    with pytest.raises(ConfigError):
        C.classify_regions(rgb, lab, 1.0, m, resnet=None)


@pytest.mark.skipif(not (DATA / "agoro_naip_fields").is_dir(), reason="shared data (../shared/data) not present")
def test_real_naip_field_iou():
    """Default path on a real NAIP quarter scene vs its VGG field polygons.

    The committed classifier saw these scenes' regions in training (held-out numbers are in
    the model's metadata / the train command's report); this checks the wired pipeline.
    """
    import cv2
    import json

    d = DATA / "agoro_naip_fields"
    stem = "38.8381287601523--95.04570706051"
    ann = json.loads((d / "annotations_subset.json").read_text())
    rgb = cv2.cvtColor(cv2.imread(str(d / f"{stem}.png")), cv2.COLOR_BGR2RGB)[512:, :512].copy()
    gt = np.zeros((1024, 1024), np.uint8)
    for pts in C.field_polygons_from_vgg(ann[stem]):
        cv2.fillPoly(gt, [pts], 1)
    gt = gt[512:, :512] > 0
    lab = segment.propose_regions(rgb, None, 1.0)
    lay = L.build_layers(lab, C.classify_regions(rgb, lab, 1.0), rgb, 1.0)
    f = lay.class_map == 1
    assert (f & gt).sum() / (f | gt).sum() > 0.75
