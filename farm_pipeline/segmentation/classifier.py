"""Region classifier: eq. (1) of paper section 4, ``Y = c(f(I ⊙ M))``.

For every region mask ``M`` of :mod:`.segment`, ``f`` extracts a fixed-length feature of
the masked image and ``c`` labels it *field*, *tree* or *background*.

``f`` (two implementations)
    * default, ``feature="texture"``: the weight-free texture features of
      :mod:`.features` (colour, GLCM, LBP, oriented filter energies) plus four shape
      descriptors of the mask (log area, log width from the distance transform,
      elongation, compactness) -- shape is part of ``I ⊙ M`` too.
    * the paper's, ``feature="resnet34"``: torchvision ResNet34 run once over the image,
      its ``layer4`` map average-pooled over each region mask (adaptive average pooling
      restricted to the mask), 512-d, plus the same shape descriptors. Weights come from a
      local file (``torch.load(weights_only=True)``), never downloaded.
``c``
    a small torch MLP (:class:`RegionClassifier`) with the input standardisation baked in.

Training: ``python -m farm_pipeline.segmentation.classifier train`` (writes the package's ``farm_pipeline/data/models/region_classifier.pt``)
builds labelled regions from synthetic farms (:mod:`.synth`, exact truth) and the shared
NAIP scenes (their VGG field polygons, plus the tree / background polygons of
``data_samples/labels/``), trains with a fixed seed, reports leave-one-scene-out accuracy
on the NAIP scenes and writes the weights (a few tens of kB) that
:func:`load_default_classifier` loads.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import pandas as pd
import torch
from scipy import ndimage as ndi

from farm_pipeline.segmentation import features as feat
from farm_pipeline.core.atomic import atomic_path
from farm_pipeline.data import data_path
from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.io.raster import read_rgb

__all__ = [
    "CLASSES",
    "DEFAULT_MODEL_PATH",
    "RegionClassifier",
    "ResNetRegionFeatures",
    "shape_features",
    "region_descriptors",
    "classify_regions",
    "load_classifier",
    "load_default_classifier",
    "save_classifier",
    "region_truth",
    "fit_classifier",
]

CLASSIFY_VERSION = "1"
#: Class names, in the order of the classifier's outputs.
CLASSES = ("background", "field", "tree")
#: Committed default weights.
DEFAULT_MODEL_PATH = data_path("models", "region_classifier.pt")
SHAPE_NAMES = ("shape_log_area_m2", "shape_log_width_m", "shape_log_elongation", "shape_compactness")


# ----------------------------------------------------------------------------- features f


def shape_features(labels: np.ndarray, pixel_size: float, ids: np.ndarray) -> np.ndarray:
    """Shape descriptors of each region (N, 4), in metres.

    ``log10 area``, ``log10 width`` (twice the largest distance to the region border, from
    the Euclidean distance transform), ``log10 elongation = area / width²`` and
    ``compactness = 4 pi area / perimeter²`` (1 for a disc).
    """
    lab = np.asarray(labels).astype(np.int64)
    inv, ids = feat._compact_labels(lab, ids)
    n = ids.size
    if n == 0:
        return np.zeros((0, 4), np.float32)
    flat = inv.ravel()
    area_px = np.bincount(flat, minlength=n + 1)[1:].astype(np.float64)
    pad = np.pad(inv, 1, mode="constant", constant_values=-1)
    c = pad[1:-1, 1:-1]
    border = (c != pad[:-2, 1:-1]) | (c != pad[2:, 1:-1]) | (c != pad[1:-1, :-2]) | (c != pad[1:-1, 2:])
    per_px = np.bincount(flat, weights=border.ravel().astype(np.float64), minlength=n + 1)[1:]
    dist = ndi.distance_transform_edt(~border) + 0.5
    maxd = np.zeros(n + 1)
    np.maximum.at(maxd, flat, dist.ravel())
    maxd = maxd[1:]
    ps = float(pixel_size)
    area = np.maximum(area_px, 1) * ps * ps
    width = np.maximum(2.0 * maxd * ps, ps)
    perim = np.maximum(per_px, 1) * ps * 1.1  # pixel-border count underestimates length
    out = np.stack(
        [np.log10(area), np.log10(width), np.log10(area / (width * width)), np.clip(4 * np.pi * area / perim**2, 0, 2)],
        axis=1,
    )
    out[area_px == 0] = 0
    return out.astype(np.float32)


class ResNetRegionFeatures:
    """The paper's ``f``: ResNet34 features average-pooled over each region mask.

    Parameters
    ----------
    weights_path : path
        Local file with a torchvision ``resnet34`` ``state_dict`` (e.g. the ImageNet
        ``resnet34-b627a593.pth``); loaded with ``torch.load(weights_only=True)``.
    device : str

    Raises
    ------
    InputError
        Missing file, or a file that is not a ResNet34 state dict.
    """

    dim = 512

    def __init__(self, weights_path: str | Path, device: str = "cpu"):
        import torchvision

        path = Path(weights_path)
        if not path.is_file():
            raise InputError(path, "ResNet34 weights file does not exist (configure resources.models.resnet_weights)")
        try:
            sd = torch.load(str(path), map_location="cpu", weights_only=True)
        except Exception as e:
            raise InputError(path, f"cannot read ResNet34 weights: {type(e).__name__}: {str(e)[:200]}") from None
        if isinstance(sd, dict) and "state_dict" in sd and isinstance(sd["state_dict"], dict):
            sd = sd["state_dict"]
        net = torchvision.models.resnet34(weights=None)
        try:
            net.load_state_dict(sd)
        except Exception as e:
            raise InputError(path, f"not a torchvision resnet34 state dict ({str(e).splitlines()[0][:200]})") from None
        net.fc = torch.nn.Identity()
        self.net = net.eval().to(device)
        self.device = device
        self.mean = torch.tensor([0.485, 0.456, 0.406]).view(1, 3, 1, 1)
        self.std = torch.tensor([0.229, 0.224, 0.225]).view(1, 3, 1, 1)

    @torch.no_grad()
    def feature_map(self, rgb: np.ndarray) -> np.ndarray:
        """``layer4`` feature map (512, h, w) of the whole image (stride 32)."""
        x = torch.from_numpy(np.ascontiguousarray(rgb[:, :, :3])).permute(2, 0, 1)[None].float() / 255.0
        x = ((x - self.mean) / self.std).to(self.device)
        n = self.net
        x = n.maxpool(n.relu(n.bn1(n.conv1(x))))
        x = n.layer4(n.layer3(n.layer2(n.layer1(x))))
        return x[0].cpu().numpy()

    def __call__(self, rgb: np.ndarray, labels: np.ndarray, ids: np.ndarray) -> np.ndarray:
        """Masked adaptive average pooling of the feature map over each region: (N, 512)."""
        import cv2

        fm = self.feature_map(rgb)
        c, h, w = fm.shape
        inv, ids = feat._compact_labels(labels, ids)
        n = ids.size
        out = np.zeros((n, c), np.float32)
        flatf = fm.reshape(c, -1)
        for k in range(n):
            m = cv2.resize((inv == k + 1).astype(np.float32), (w, h), interpolation=cv2.INTER_AREA).ravel()
            s = m.sum()
            if s <= 0:  # region smaller than a cell: take the cell holding its centre
                rr, cc = np.nonzero(inv == k + 1)
                j = int(min(h - 1, rr.mean() * h / inv.shape[0])) * w + int(min(w - 1, cc.mean() * w / inv.shape[1]))
                out[k] = flatf[:, j]
            else:
                out[k] = flatf @ m / s
        return out


def region_descriptors(
    rgb: np.ndarray,
    labels: np.ndarray,
    pixel_size: float,
    feature: str = "texture",
    resnet: ResNetRegionFeatures | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """``f(I ⊙ M)`` for every region: (ids, X) with the shape descriptors appended."""
    if feature == "texture":
        ids, X = feat.batch_region_features(rgb, labels, pixel_size)
    elif feature == "resnet34":
        if resnet is None:
            raise ConfigError("resnet_weights", "the resnet34 classifier needs ResNet34 weights configured")
        ids = np.unique(np.asarray(labels))
        ids = ids[ids > 0].astype(np.int64)
        X = resnet(rgb, labels, ids)
    else:
        raise ConfigError("feature", f"unknown feature extractor {feature!r}; use 'texture' or 'resnet34'")
    S = shape_features(labels, pixel_size, ids)
    return ids, np.concatenate([X, S], axis=1).astype(np.float32)


# ----------------------------------------------------------------------------- classifier c


class RegionClassifier(torch.nn.Module):
    """MLP ``c`` of eq. (1): standardise -> Linear-ReLU-(Dropout) x2 -> 3 logits.

    Parameters
    ----------
    in_dim : int
    hidden : int
    feature : {"texture", "resnet34"}
        Which ``f`` the inputs come from (stored with the weights).
    """

    def __init__(self, in_dim: int, hidden: int = 64, feature: str = "texture", dropout: float = 0.1):
        super().__init__()
        self.in_dim = int(in_dim)
        self.hidden = int(hidden)
        self.feature = feature
        self.register_buffer("mu", torch.zeros(self.in_dim))
        self.register_buffer("sigma", torch.ones(self.in_dim))
        self.net = torch.nn.Sequential(
            torch.nn.Linear(self.in_dim, hidden),
            torch.nn.ReLU(),
            torch.nn.Dropout(dropout),
            torch.nn.Linear(hidden, hidden // 2),
            torch.nn.ReLU(),
            torch.nn.Linear(hidden // 2, len(CLASSES)),
        )
        self.meta: dict[str, Any] = {}

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.net((x - self.mu) / self.sigma)

    @torch.no_grad()
    def predict_proba(self, X: np.ndarray) -> np.ndarray:
        self.eval()
        if X.shape[0] == 0:
            return np.zeros((0, len(CLASSES)), np.float32)
        if X.shape[1] != self.in_dim:
            raise InputError("features", f"classifier expects {self.in_dim} features, got {X.shape[1]}")
        return _forward_exact(self, np.asarray(X, np.float32))


def _forward_exact(model: RegionClassifier, X: np.ndarray) -> np.ndarray:
    """Softmax of the MLP's logits, in float64 numpy with a fixed order of every sum.

    torch's CPU matmul picks its kernel (MKL / oneDNN, AVX-512 / AVX2 / SSE) and its blocking
    from the CPU and the thread count, so the float32 probabilities it gave differed in the last
    bits between machines (measured with the CPU dispatch emulated as AVX2). Here every product
    is an IEEE multiply and every dot product one numpy reduction over a contiguous axis (a
    fixed pairwise order, whatever the SIMD width), in float64; only ``exp`` may differ by one
    float64 ulp between CPUs, which the float32 result cannot show except at a rounding tie.
    Eval mode: the dropout layer is the identity.
    """
    layers = [m for m in model.net if isinstance(m, torch.nn.Linear)]
    x = (X.astype(np.float64) - model.mu.double().numpy()) / model.sigma.double().numpy()
    for i, lin in enumerate(layers):
        W = lin.weight.detach().double().numpy()
        x = (x[:, None, :] * W[None, :, :]).sum(axis=2) + lin.bias.detach().double().numpy()
        if i < len(layers) - 1:
            x = np.maximum(x, 0.0)
    x = x - x.max(axis=1, keepdims=True)
    e = np.exp(x)
    return (e / e.sum(axis=1, keepdims=True)).astype(np.float32)


def save_classifier(model: RegionClassifier, path: str | Path) -> Path:
    """Write weights + metadata (plain tensors / str / numbers, loadable with weights_only)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    blob = {
        "format": "farm-scene-region-classifier",
        "version": CLASSIFY_VERSION,
        "feature_version": feat.FEATURE_VERSION,
        "feature": model.feature,
        "in_dim": model.in_dim,
        "hidden": model.hidden,
        "classes": list(CLASSES),
        "state_dict": {k: v.detach().clone().contiguous() for k, v in model.state_dict().items()},
        "meta": json.dumps(model.meta, sort_keys=True),
    }
    with atomic_path(path) as tmp:
        torch.save(blob, str(tmp))
    return path


def load_classifier(path: str | Path) -> RegionClassifier:
    """Load a classifier written by :func:`save_classifier`.

    Raises
    ------
    InputError
        Missing or unreadable file, or one that is not a region classifier of this version.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(path, "region classifier weights not found (train with `python -m farm_pipeline.segmentation.classifier train`)")
    try:
        blob = torch.load(str(path), map_location="cpu", weights_only=True)
    except Exception as e:
        raise InputError(path, f"cannot read classifier weights: {type(e).__name__}: {str(e)[:200]}") from None
    if not isinstance(blob, dict) or blob.get("format") != "farm-scene-region-classifier":
        raise InputError(path, "not a farm-scene region classifier file")
    if tuple(blob.get("classes", ())) != CLASSES:
        raise InputError(path, f"classifier classes {blob.get('classes')} differ from {CLASSES}")
    if blob["feature"] == "texture" and blob.get("feature_version") != feat.FEATURE_VERSION:
        raise InputError(path, f"trained on texture features v{blob.get('feature_version')}, code has v{feat.FEATURE_VERSION}; retrain")
    m = RegionClassifier(int(blob["in_dim"]), int(blob["hidden"]), feature=str(blob["feature"]))
    m.load_state_dict(blob["state_dict"])
    m.meta = json.loads(blob.get("meta", "{}"))
    return m.eval()


def load_default_classifier() -> RegionClassifier:
    """The committed texture-feature classifier (``farm_pipeline/data/models/region_classifier.pt``)."""
    return load_classifier(DEFAULT_MODEL_PATH)


def classify_regions(
    rgb: np.ndarray,
    labels: np.ndarray,
    pixel_size: float,
    model: RegionClassifier | str | Path | None = None,
    resnet: ResNetRegionFeatures | None = None,
    field_prob: np.ndarray | None = None,
) -> pd.DataFrame:
    """Label every region field / tree / background (eq. (1)).

    Parameters
    ----------
    rgb : ndarray (H, W, 3) uint8
    labels : ndarray (H, W) int
        Region ids (0 = no region).
    pixel_size : float
    model : RegionClassifier or path, optional
        Default: the committed classifier.
    resnet : ResNetRegionFeatures, optional
        Needed when ``model.feature == "resnet34"``.
    field_prob : ndarray (H, W) uint8, optional
        P(field) × 255 per pixel from the field network
        (:func:`farm_pipeline.segmentation.fieldnet.field_regions`). When given, it decides
        field or not: a region is a field iff its mean P(field) ≥ 0.5, ``prob_field`` is that
        mean, and the classifier only splits the rest between tree and background
        (its two probabilities rescaled to ``1 - prob_field``).

    Returns
    -------
    DataFrame with columns ``region_id, label, prob_background, prob_field, prob_tree,
    area_m2`` (one row per region id > 0, sorted by id).
    """
    if model is None:
        model = load_default_classifier()
    elif isinstance(model, (str, Path)):
        model = load_classifier(model)
    labels = np.asarray(labels)
    if labels.shape != np.asarray(rgb).shape[:2]:
        raise InputError("labels", f"label image shape {labels.shape} does not match image {np.asarray(rgb).shape[:2]}")
    ids, X = region_descriptors(rgb, labels, pixel_size, model.feature, resnet)
    P = model.predict_proba(X)
    counts = np.bincount(labels.ravel().astype(np.int64), minlength=int(ids.max(initial=0)) + 1)
    area = counts[ids] * float(pixel_size) ** 2
    if field_prob is not None and len(ids):
        P = _with_field_prob(P, labels, ids, counts, field_prob)
    df = pd.DataFrame(
        {
            "region_id": ids.astype(np.int64),
            "label": [CLASSES[i] for i in P.argmax(axis=1)] if len(ids) else [],
            **{f"prob_{c}": P[:, i].astype(np.float32) for i, c in enumerate(CLASSES)},
            "area_m2": area.astype(np.float64),
        }
    )
    return df


def _with_field_prob(P: np.ndarray, labels: np.ndarray, ids: np.ndarray, counts: np.ndarray,
                     field_prob: np.ndarray) -> np.ndarray:
    """Replace the field column by the network's mean P(field) per region (see classify_regions)."""
    fp = np.asarray(field_prob)
    if fp.shape != labels.shape:
        raise InputError("field_prob", f"field probability shape {fp.shape} does not match labels {labels.shape}")
    s = np.bincount(labels.ravel().astype(np.int64), weights=fp.ravel().astype(np.float64),
                    minlength=counts.size)
    pf = (s[ids] / np.maximum(counts[ids], 1) / 255.0)
    pf = np.round(pf * 65536.0) / 65536.0  # a grid, so that the >= 0.5 test is machine independent
    P = np.asarray(P, np.float64).copy()
    fi, bi, ti = CLASSES.index("field"), CLASSES.index("background"), CLASSES.index("tree")
    rest = P[:, bi] + P[:, ti]
    share_b = np.where(rest > 0, P[:, bi] / np.maximum(rest, 1e-12), 0.5)
    P[:, fi] = pf
    P[:, bi] = (1 - pf) * share_b
    P[:, ti] = (1 - pf) * (1 - share_b)
    # argmax must give field exactly when pf >= 0.5
    is_field = pf >= 0.5
    P[is_field, bi] = np.minimum(P[is_field, bi], pf[is_field] - 1e-9)
    P[is_field, ti] = np.minimum(P[is_field, ti], pf[is_field] - 1e-9)
    P[~is_field, fi] = np.minimum(pf[~is_field], np.maximum(P[~is_field, bi], P[~is_field, ti]) - 1e-9).clip(0)
    return P


# ----------------------------------------------------------------------------- training


def region_truth(labels: np.ndarray, truth: np.ndarray, ids: np.ndarray, min_purity: float = 0.6) -> np.ndarray:
    """Majority class of each region from a truth raster (``255`` = unknown).

    Returns an (N,) int array of class indices into :data:`CLASSES`, ``-1`` where the
    labelled share or the purity is below ``min_purity``.
    """
    inv, ids = feat._compact_labels(labels, ids)
    n = ids.size
    t = np.asarray(truth).astype(np.int64)
    known = t != 255
    C = np.bincount(inv[known] * 3 + t[known], minlength=(n + 1) * 3).reshape(n + 1, 3)[1:].astype(np.float64)
    tot = np.bincount(inv.ravel(), minlength=n + 1)[1:].astype(np.float64)
    best = C.argmax(axis=1)
    purity = C.max(axis=1) / np.maximum(tot, 1)
    return np.where(purity >= min_purity, best, -1)


def fit_classifier(
    X: np.ndarray,
    y: np.ndarray,
    w: np.ndarray | None = None,
    feature: str = "texture",
    seed: int = 0,
    epochs: int = 400,
    hidden: int = 64,
    lr: float = 3e-3,
    weight_decay: float = 1e-3,
) -> RegionClassifier:
    """Train the MLP full-batch with Adam (deterministic for a given seed).

    ``w`` weights samples (the training command uses sqrt of region area, so large
    fields and woodlots matter more than slivers); classes are re-balanced.
    """
    X = np.asarray(X, np.float32)
    y = np.asarray(y, np.int64)
    if X.ndim != 2 or X.shape[0] != y.shape[0] or X.shape[0] == 0:
        raise InputError("training data", f"need (N, D) features and N labels, got {X.shape} and {y.shape}")
    w = np.ones(len(y), np.float32) if w is None else np.asarray(w, np.float32)
    torch.manual_seed(seed)
    g = torch.Generator().manual_seed(seed)
    m = RegionClassifier(X.shape[1], hidden, feature=feature)
    mu = X.mean(axis=0)
    sd = X.std(axis=0)
    m.mu.copy_(torch.from_numpy(mu))
    m.sigma.copy_(torch.from_numpy(np.where(sd > 1e-6, sd, 1.0).astype(np.float32)))
    cw = np.zeros(len(CLASSES), np.float32)
    for c in range(len(CLASSES)):
        s = w[y == c].sum()
        cw[c] = 0.0 if s == 0 else 1.0 / s
    sw = w * cw[y]
    sw = sw / sw.sum()
    Xt, yt, wt = torch.from_numpy(X), torch.from_numpy(y), torch.from_numpy(sw.astype(np.float32))
    opt = torch.optim.Adam(m.parameters(), lr=lr, weight_decay=weight_decay)
    m.train()
    for _ in range(epochs):
        # fixed-seed input noise as augmentation (in standardised units)
        noise = torch.randn(Xt.shape, generator=g) * 0.05 * m.sigma
        loss = (torch.nn.functional.cross_entropy(m(Xt + noise), yt, reduction="none") * wt).sum()
        opt.zero_grad()
        loss.backward()
        opt.step()
    return m.eval()


def _repo_root() -> Path:
    return Path(__file__).resolve().parents[2]


def _default_data_dir() -> Path:
    return _repo_root().parent / "shared" / "data"


def naip_scenes(data_dir: str | Path | None = None, labels_dir: str | Path | None = None) -> list[dict]:
    """The labelled NAIP scenes: image, pixel size and a truth raster per scene.

    Truth raster values: 1 inside the VGG field polygons, 2 / 0 inside the tree /
    background polygons of ``data_samples/labels/<stem>.geojson``, 255 elsewhere.
    """
    import cv2

    data_dir = Path(data_dir) if data_dir else _default_data_dir()
    labels_dir = Path(labels_dir) if labels_dir else _repo_root() / "data_samples" / "labels"
    ann_path = data_dir / "agoro_naip_fields" / "annotations_subset.json"
    if not ann_path.is_file():
        return []
    ann = json.loads(ann_path.read_text())
    out = []
    for stem, v in sorted(ann.items()):
        img_path = data_dir / "agoro_naip_fields" / v["filename"]
        rgb = read_rgb(img_path)
        truth = np.full(rgb.shape[:2], 255, np.uint8)
        extra = labels_dir / f"{stem}.geojson"
        if extra.is_file():
            gj = json.loads(extra.read_text())
            for cls_name, val in (("background", 0), ("tree", 2)):
                for f in gj["features"]:
                    if f["properties"].get("class") != cls_name:
                        continue
                    for ring in _rings(f["geometry"]):
                        cv2.fillPoly(truth, [np.round(np.asarray(ring)).astype(np.int32)], int(val))
        fields = field_polygons_from_vgg(v)
        for pts in fields:
            cv2.fillPoly(truth, [pts], 1)
        out.append({"name": stem, "rgb": rgb, "pixel_size": 1.0, "truth": truth, "fields": fields})
    return out


def labelled_scene(spec: str) -> dict:
    """A user-labelled scene for the ``train`` command: ``IMAGE,PIXEL_SIZE,LABELS_GEOJSON``.

    The GeoJSON holds polygons in pixel coordinates (col, row) of IMAGE with a ``class``
    property ``field`` / ``tree`` / ``background`` (e.g. a few fields of a new crop such as
    cotton, drawn in any GIS on the image); unlabelled pixels are ignored in training.

    Raises
    ------
    InputError
        Malformed spec, unreadable image or labels, or labels with no known class.
    """
    import cv2

    parts = spec.split(",")
    if len(parts) != 3:
        raise InputError(spec, "expected IMAGE,PIXEL_SIZE,LABELS_GEOJSON")
    img_path, ps, lab_path = parts[0], parts[1], parts[2]
    try:
        pixel_size = float(ps)
    except ValueError:
        raise InputError(spec, f"pixel size {ps!r} is not a number") from None
    if not pixel_size > 0:
        raise InputError(spec, "pixel size must be > 0")
    rgb = read_rgb(img_path)
    try:
        gj = json.loads(Path(lab_path).read_text())
        feats = gj["features"]
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise InputError(lab_path, f"not a GeoJSON FeatureCollection: {exc}") from None
    truth = np.full(rgb.shape[:2], 255, np.uint8)
    n = 0
    for f in feats:
        val = {"background": 0, "field": 1, "tree": 2}.get((f.get("properties") or {}).get("class"))
        if val is None:
            continue
        for ring in _rings(f["geometry"]):
            cv2.fillPoly(truth, [np.round(np.asarray(ring)).astype(np.int32)], int(val))
            n += 1
    if n == 0:
        raise InputError(lab_path, "no polygon with class field, tree or background")
    return {"name": Path(img_path).stem, "rgb": rgb, "pixel_size": pixel_size, "truth": truth}


def _rings(geom: dict) -> list:
    if geom["type"] == "Polygon":
        return [geom["coordinates"][0]]
    if geom["type"] == "MultiPolygon":
        return [p[0] for p in geom["coordinates"]]
    return []


def field_polygons_from_vgg(entry: dict) -> list[np.ndarray]:
    """Pixel polygons ``(K, 2) int32`` (col, row) of a VGG Image Annotator entry."""
    polys = []
    for r in entry.get("regions", []):
        s = r["shape_attributes"]
        if s.get("name") != "polygon":
            continue
        pts = np.stack([s["all_points_x"], s["all_points_y"]], axis=1).astype(np.int32)
        if len(pts) >= 3:
            polys.append(pts)
    return polys


def synthetic_scenes(seeds: Sequence[int], size_m: float = 384.0, pixel_size: float = 0.5) -> list[dict]:
    """Synthetic farms (:func:`farm_pipeline.synth.farm.generate_farm`) with exact truth.

    A negative seed ``-s`` means seed ``s`` at twice the pixel size (coarser imagery), so
    one seed list covers both resolutions.
    """
    from farm_pipeline.synth import farm as synth

    out = []
    for s in seeds:
        s = int(s)
        px = pixel_size if s >= 0 else 2 * pixel_size
        sc = synth.generate_farm(seed=abs(s), size_m=size_m if s >= 0 else 2 * size_m, pixel_size=px)
        cm = np.asarray(sc.class_map)
        truth = np.zeros(cm.shape, np.uint8)  # grass & road -> background
        truth[cm == synth.CLASS_FIELD] = 1
        truth[cm == synth.CLASS_TREE] = 2
        out.append({"name": f"synth_{s}", "rgb": sc.rgb, "pixel_size": float(px), "truth": truth})
    return out


#: Proposer settings whose regions are used as training samples: the default and a finer
#: over-segmentation (more, smaller regions; the classifier must handle both).
TRAIN_SEGMENT_VARIANTS = (None, {"merge_threshold": 0.6})


def scene_samples(scene: dict, variants=TRAIN_SEGMENT_VARIANTS, min_purity: float = 0.6) -> list:
    """Propose regions on a scene (once per variant); return [(X, y, w), ...] of its labelled regions."""
    from farm_pipeline.segmentation.proposals import propose_regions

    out = []
    for params in variants:
        labels = propose_regions(scene["rgb"], None, scene["pixel_size"], params)
        ids, X = region_descriptors(scene["rgb"], labels, scene["pixel_size"])
        y = region_truth(labels, scene["truth"], ids, min_purity)
        area = np.bincount(labels.ravel(), minlength=int(ids.max(initial=0)) + 1)[ids] * scene["pixel_size"] ** 2
        keep = y >= 0
        out.append((X[keep], y[keep], np.sqrt(area[keep]).astype(np.float32)))
    return out


def _accuracy(model, X, y, w):
    if len(y) == 0:
        return float("nan"), float("nan")
    pred = model.predict_proba(X).argmax(axis=1)
    return float((pred == y).mean()), float((w * (pred == y)).sum() / w.sum())


def train_command(argv: Sequence[str] | None = None) -> dict:
    """``python -m farm_pipeline.segmentation.classifier train``: build, evaluate and save the classifier."""
    ap = argparse.ArgumentParser(prog="python -m farm_pipeline.segmentation.classifier train", description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=str(DEFAULT_MODEL_PATH), help="where to write the weights")
    ap.add_argument("--data-dir", default=None, help="shared data folder (default ../shared/data)")
    ap.add_argument("--labels-dir", default=None, help="tree/background GeoJSON folder (default data_samples/labels)")
    ap.add_argument("--synthetic-seeds", default="0,1,2,3,4,5,-6,-7",
                    help="comma separated synthetic farm seeds (384 m at 0.5 m; negative: 768 m at 1 m)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--epochs", type=int, default=400)
    ap.add_argument("--no-naip", action="store_true", help="train on synthetic scenes only")
    ap.add_argument("--loso-out", default=None, help="also save each leave-one-NAIP-scene-out model here")
    ap.add_argument("--extra", action="append", default=[], metavar="IMAGE,PIXEL_SIZE,LABELS_GEOJSON",
                    help="add a user-labelled scene (e.g. a few fields of a new crop); repeatable")
    args = ap.parse_args(argv)
    torch.set_num_threads(1)
    torch.use_deterministic_algorithms(True)
    t0 = time.time()
    seeds = [int(s) for s in args.synthetic_seeds.split(",") if s.strip()]
    scenes = synthetic_scenes(seeds)
    naip = [] if args.no_naip else naip_scenes(args.data_dir, args.labels_dir)
    extra = [labelled_scene(e) for e in args.extra]
    samples = {sc["name"]: scene_samples(sc) for sc in scenes + naip + extra}
    names = list(samples)

    def stack(keys):
        parts = [v for k in keys for v in samples[k]]
        return tuple(np.concatenate([p[i] for p in parts]) for i in range(3))

    report: dict[str, Any] = {"n_regions": {k: int(sum(len(v[1]) for v in samples[k])) for k in names}}
    held = {}
    for sc in naip:  # leave-one-NAIP-scene-out
        train_keys = [k for k in names if k != sc["name"]]
        m = fit_classifier(*stack(train_keys), seed=args.seed, epochs=args.epochs)
        acc, wacc = _accuracy(m, *samples[sc["name"]][0])  # default proposer regions
        if args.loso_out:
            m.meta = {"held_out_scene": sc["name"], "accuracy": acc, "command": "loso"}
            save_classifier(m, Path(args.loso_out) / f"loso_{sc['name']}.pt")
        held[sc["name"]] = {"accuracy": round(acc, 4), "area_weighted_accuracy": round(wacc, 4)}
    if seeds:  # a held-out synthetic farm, unseen in training
        test = synthetic_scenes([max(abs(s) for s in seeds) + 101])[0]
        Xs, ys, ws = scene_samples(test, variants=(None,))[0]
        m = fit_classifier(*stack(names), seed=args.seed, epochs=args.epochs)
        acc, wacc = _accuracy(m, Xs, ys, ws)
        held[test["name"] + "_heldout"] = {"accuracy": round(acc, 4), "area_weighted_accuracy": round(wacc, 4)}
    report["held_out"] = held
    naip_acc = [v["accuracy"] for k, v in held.items() if not k.startswith("synth")]
    report["loso_naip_mean_accuracy"] = round(float(np.mean(naip_acc)), 4) if naip_acc else None
    model = fit_classifier(*stack(names), seed=args.seed, epochs=args.epochs)
    model.meta = {
        "trained_on": names,
        "seed": args.seed,
        "epochs": args.epochs,
        "held_out": held,
        "loso_naip_mean_accuracy": report["loso_naip_mean_accuracy"],
        "command": "python -m farm_pipeline.segmentation.classifier train " + " ".join(argv if argv is not None else sys.argv[2:]),
    }
    save_classifier(model, args.out)
    report["out"] = str(args.out)
    report["seconds"] = round(time.time() - t0, 1)
    for k, v in held.items():
        print(f"{k:45s} acc={v['accuracy']:.3f} area-weighted={v['area_weighted_accuracy']:.3f}")
    print(json.dumps(report, sort_keys=True))
    return report


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] != "train":
        print("usage: python -m farm_pipeline.segmentation.classifier train [--out PATH] [options]", file=sys.stderr)
        return 2
    train_command(argv[1:])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
