"""Learned field delineation (paper sec. 4 stage 1, the region proposal step, for fields).

The paper proposes regions with SAM and classifies them (Eq. 1). SAM follows what is
visible at any scale, so on NAIP-like imagery large fields split along soil-moisture and
tillage patterns. This module is the project's default field proposer for RGB imagery at
0.3–2 m: a small fully convolutional network, :class:`FieldNet`, predicts three maps at a
fixed working resolution (:data:`WORK_PIXEL_SIZE`):

``extent``    P(pixel is inside an agricultural field);
``boundary``  P(pixel lies within ~3 m of a field edge);
``distance``  distance to the nearest field edge inside a field, ``min(d, D_MAX) / D_MAX``.

and :func:`instances_from_maps` turns them into field instances: markers where the pixel
is far from any edge (``distance``) and not on one (``boundary``), marker-controlled
watershed of the boundary map inside the extent, then hierarchical merging of adjacent
regions whose shared border is weak (mean boundary probability along it below
``merge_boundary``), the ultrametric-contour-map idea of boundary-driven merging
(``skimage.graph.merge_hierarchical``).

:func:`field_regions` is what the pipeline calls: the field extent is the ensemble (mean) of
the network's extent and the region classifier's P(field) (Eq. 1) on the classical
proposer's regions (:func:`farm_pipeline.segmentation.proposals.propose_regions`); field
instances come from the network's boundary and distance maps inside it, and outside it the
classical regions remain, so that the classifier still separates trees from background.

Weights are a local file (``torch.load(weights_only=True)``), committed at
``farm_pipeline/data/models/field_net.pt`` and never downloaded; training:
``python -m farm_pipeline.segmentation.fieldnet_train`` (see docs/MODEL_CARD_FIELDNET.md).

Determinism: the forward pass runs in float64 with one thread and its outputs are rounded
to a 2^-16 grid before any threshold, so the rounding differences between CPU kernels
(about 1e-16 relative) cannot change a label except at an exact tie on that grid.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import torch
from scipy import ndimage as ndi
from torch import nn

from farm_pipeline.core.errors import InputError

log = logging.getLogger(__name__)

FORMAT = "farm-scene-field-net"
ARCH = "fieldnet-unet-v1"
WORK_PIXEL_SIZE = 2.0
"""Working resolution of the network (m/px); every input is area-resampled to it."""
TRAINED_PIXEL_RANGE = (0.3, 2.5)
"""Input pixel sizes (m) the model is meant for; outside it :func:`field_regions` warns and
falls back to the classical proposer."""
D_MAX_M = 30.0
"""The distance head saturates at this distance from a field edge (m)."""
BOUNDARY_M = 3.0
"""Half-width of the boundary band the boundary head is trained on (m)."""
DEFAULT_MODEL_PATH = Path(__file__).resolve().parents[1] / "data" / "models" / "field_net.pt"


class _Block(nn.Module):
    def __init__(self, cin: int, cout: int, dilation: int = 1):
        super().__init__()
        self.body = nn.Sequential(
            nn.Conv2d(cin, cout, 3, padding=dilation, dilation=dilation, bias=False),
            nn.BatchNorm2d(cout),
            nn.ReLU(inplace=True),
            nn.Conv2d(cout, cout, 3, padding=1, bias=False),
            nn.BatchNorm2d(cout),
            nn.ReLU(inplace=True),
        )

    def forward(self, x):
        return self.body(x)


class FieldNet(nn.Module):
    """A small U-Net behind a space-to-depth step.

    Input: 7 channels at :data:`WORK_PIXEL_SIZE` — the RGB bands standardised per image
    over valid pixels (robust to season and sensor colour), their local contrast
    (standardised RGB minus an 8 px Gaussian), and the valid mask. ``pixel_unshuffle(2)``
    folds each 2 × 2 block into channels (28 at twice the working pixel), five U-Net levels
    (strides 1–16 of that, the last with dilated convolutions) see about 1 km of context,
    and ``pixel_shuffle(2)`` returns 3 maps (extent logit, boundary logit, distance) at the
    working resolution. On 2 CPU cores small-channel convolutions at full resolution are
    memory bound; the space-to-depth step makes training four times cheaper at the same
    output resolution.
    """

    IN_CHANNELS = 7
    PAD_MULTIPLE = 32

    def __init__(self, widths: tuple[int, ...] = (32, 48, 64, 96, 128)):
        super().__init__()
        self.widths = tuple(int(w) for w in widths)
        w = self.widths
        self.enc = nn.ModuleList()
        cin = self.IN_CHANNELS * 4
        for i, c in enumerate(w):
            self.enc.append(_Block(cin, c, dilation=2 if i == len(w) - 1 else 1))
            cin = c
        self.dec = nn.ModuleList()
        for i in range(len(w) - 1, 0, -1):
            self.dec.append(_Block(w[i] + w[i - 1], w[i - 1]))
        self.head = nn.Conv2d(w[0], 3 * 4, 1)

    def forward(self, x):
        x = nn.functional.pixel_unshuffle(x, 2)
        skips = []
        for i, blk in enumerate(self.enc):
            if i > 0:
                x = nn.functional.max_pool2d(x, 2, ceil_mode=True)
            x = blk(x)
            skips.append(x)
        for j, blk in enumerate(self.dec):
            skip = skips[-2 - j]
            x = nn.functional.interpolate(x, size=skip.shape[-2:], mode="bilinear", align_corners=False)
            x = blk(torch.cat([x, skip], 1))
        return nn.functional.pixel_shuffle(self.head(x), 2)


@dataclass
class FieldModel:
    """A loaded field network and its record (training data, recipe, metrics)."""

    net: FieldNet
    info: dict
    path: str = ""


@dataclass
class FieldMaps:
    """The network's three maps at the working resolution, and the resampling factor."""

    extent: np.ndarray
    boundary: np.ndarray
    distance: np.ndarray
    scale: float  # working pixel / input pixel


# ----------------------------------------------------------------------------- weights


def save_field_model(net: FieldNet, path: str | Path, info: dict) -> Path:
    """Write weights + record (tensors, str, numbers only: loadable with ``weights_only``)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    blob = {
        "format": FORMAT,
        "arch": ARCH,
        "widths": list(net.widths),
        "work_pixel_size": WORK_PIXEL_SIZE,
        "state_dict": {k: v.detach().to(torch.float32).clone() for k, v in net.state_dict().items()},
        "info": info,
    }
    tmp = path.with_suffix(path.suffix + ".tmp")
    torch.save(blob, str(tmp))
    tmp.replace(path)
    return path


def load_field_model(path: str | Path) -> FieldModel:
    """Load a file written by :func:`save_field_model`.

    Raises
    ------
    InputError
        Missing, truncated or unreadable file, or one of another format / architecture.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(path, "field model weights not found (configure models.field_model_weights)")
    try:
        blob = torch.load(str(path), map_location="cpu", weights_only=True)
    except Exception as e:
        raise InputError(path, f"cannot read field model weights (truncated or not a torch file): "
                               f"{type(e).__name__}: {str(e)[:160]}") from None
    if not isinstance(blob, dict) or blob.get("format") != FORMAT:
        raise InputError(path, "not a farm-scene field model file")
    if blob.get("arch") != ARCH:
        raise InputError(path, f"field model architecture {blob.get('arch')!r} is not {ARCH!r}")
    if float(blob.get("work_pixel_size", -1)) != WORK_PIXEL_SIZE:
        raise InputError(path, f"field model trained at {blob.get('work_pixel_size')} m/px, expected {WORK_PIXEL_SIZE}")
    net = FieldNet(tuple(blob.get("widths", ())))
    try:
        net.load_state_dict(blob["state_dict"])
    except Exception as e:
        raise InputError(path, f"field model weights do not fit the architecture: {str(e)[:200]}") from None
    net.eval()
    return FieldModel(net.double(), dict(blob.get("info", {})), str(path))


def load_default_field_model() -> FieldModel:
    """The committed model (``farm_pipeline/data/models/field_net.pt``)."""
    return load_field_model(DEFAULT_MODEL_PATH)


# ----------------------------------------------------------------------------- inputs


def to_work(rgb: np.ndarray, valid: np.ndarray | None, pixel_size: float) -> tuple[np.ndarray, np.ndarray, float]:
    """Area-resample an RGB image (and its valid mask) to the working resolution.

    Returns ``(rgb_work float32 (h, w, 3), valid_work bool, scale)`` with ``scale`` the
    working pixel size over the input pixel size.
    """
    h, w = rgb.shape[:2]
    scale = WORK_PIXEL_SIZE / float(pixel_size)
    hw, ww = max(1, int(round(h / scale))), max(1, int(round(w / scale)))
    x = rgb.astype(np.float32)
    interp = cv2.INTER_AREA if scale > 1 else cv2.INTER_LINEAR
    xw = cv2.resize(x, (ww, hw), interpolation=interp)
    if valid is None:
        vw = np.ones((hw, ww), bool)
    else:
        vw = cv2.resize(valid.astype(np.float32), (ww, hw), interpolation=cv2.INTER_AREA) > 0.5
    return xw, vw, scale


def input_tensor(rgb_work: np.ndarray, valid_work: np.ndarray) -> np.ndarray:
    """The network input ``(7, h, w)`` float32: standardised RGB, local contrast, valid."""
    x = rgb_work.astype(np.float64)
    v = valid_work if valid_work.any() else np.ones(valid_work.shape, bool)
    mu = x[v].mean(axis=0)
    sd = x[v].std(axis=0) + 1.0
    z = (x - mu) / sd
    z[~valid_work] = 0.0
    zf = z.astype(np.float32)
    low = cv2.GaussianBlur(zf, (0, 0), 8.0, borderType=cv2.BORDER_REFLECT)
    # local contrast of the mean brightness: edges of dark tree lines, pale tracks
    lc = (zf - low)
    out = np.concatenate([zf, lc, valid_work[..., None].astype(np.float32)], axis=2)
    return np.ascontiguousarray(out.transpose(2, 0, 1))


def _pad_to(x: torch.Tensor, m: int = 16):
    h, w = x.shape[-2:]
    ph, pw = (-h) % m, (-w) % m
    if ph or pw:
        x = nn.functional.pad(x, (0, pw, 0, ph), mode="reflect" if min(h, w) > max(ph, pw) else "replicate")
    return x, h, w


def predict_maps(model: FieldModel, rgb: np.ndarray, valid: np.ndarray | None, pixel_size: float) -> FieldMaps:
    """Run the network (float64, one thread; outputs on a 2^-16 grid)."""
    xw, vw, scale = to_work(rgb, valid, pixel_size)
    x = torch.from_numpy(input_tensor(xw, vw))[None].double()
    prev = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        with torch.no_grad():
            xp, h, w = _pad_to(x, FieldNet.PAD_MULTIPLE)
            y = model.net(xp)[0, :, :h, :w].numpy()
    finally:
        torch.set_num_threads(prev)
    q = 65536.0
    ext = np.round(1.0 / (1.0 + np.exp(-y[0])) * q) / q
    bnd = np.round(1.0 / (1.0 + np.exp(-y[1])) * q) / q
    dist = np.round(np.clip(y[2], 0.0, 1.0) * q) / q
    ext[~vw] = 0.0
    return FieldMaps(ext.astype(np.float32), bnd.astype(np.float32), dist.astype(np.float32), scale)


# ----------------------------------------------------------------------------- instances


@dataclass(frozen=True)
class InstanceParams:
    """Thresholds of :func:`instances_from_maps`: geometric / a-priori values, except
    ``merge_boundary``, chosen on the development scenes only (docs/FIELDNET.md)."""

    extent_threshold: float = 0.5
    marker_distance: float = 0.1       # markers at >= 0.1 * D_MAX = 3 m from an edge
    marker_boundary: float = 0.3       # edges for the marker distance: boundary >= 0.3
    marker_h_px: float = 4.0           # h of the h-maxima (working pixels, 8 m)
    merge_boundary: float = 0.7        # merge neighbours whose shared border's mean P(boundary) is
                                       # below this (chosen on the development scenes, see
                                       # docs/FIELDNET.md: 0.65-0.8 a plateau, 0.9 merges real fields)
    min_field_m2: float = 600.0


def instances_from_maps(maps: FieldMaps, params: InstanceParams | None = None) -> np.ndarray:
    """Field instance labels (int32, 0 = not field) at the working resolution.

    1. extent mask ``E > extent_threshold``;
    2. markers: h-maxima of the distance from any edge (the smaller of the Euclidean
       distance to pixels with ``boundary >= marker_boundary`` and the distance head);
    3. marker-controlled watershed of the boundary map inside the mask
       (``skimage.segmentation.watershed``);
    4. hierarchical merging of adjacent instances whose mean boundary probability
       along the shared border is below ``merge_boundary`` (``skimage.graph``);
    5. instances smaller than ``min_field_m2`` are dropped (pixels become non-field).
    """
    from skimage import graph as skgraph
    from skimage.morphology import h_maxima
    from skimage.segmentation import watershed

    p = params or InstanceParams()
    mask = maps.extent > p.extent_threshold
    if not mask.any():
        return np.zeros(mask.shape, np.int32)
    # markers: peaks of "how far from any edge" (the smaller of the Euclidean distance to
    # the pixels with boundary >= marker_boundary and the distance head), h-maxima so that a
    # gap in a faint edge does not join two fields' markers
    edge = (maps.boundary >= p.marker_boundary) | ~mask
    dt = ndi.distance_transform_edt(~edge)
    dh = maps.distance.astype(np.float64) * (D_MAX_M / WORK_PIXEL_SIZE)
    score = np.minimum(dt, dh)
    score = np.round(score * 256.0) / 256.0
    peaks = h_maxima(score, p.marker_h_px) & (score >= p.marker_distance * D_MAX_M / WORK_PIXEL_SIZE)
    markers, n = ndi.label(peaks)
    if n == 0:
        markers, n = ndi.label(mask)
    # flood the boundary map; inside a flat field interior, ties break towards the marker
    elev = maps.boundary.astype(np.float64) - 1e-3 * score / max(float(score.max()), 1.0)
    lab = watershed(elev, markers, mask=mask).astype(np.int32)
    # extent pixels that no marker reached (islands without a seed) form their own regions
    rest = mask & (lab == 0)
    if rest.any():
        extra, m = ndi.label(rest)
        lab[rest] = extra[rest] + lab.max()
    if lab.max() > 1 and p.merge_boundary > 0:
        bmap = maps.boundary.astype(np.float64)
        rag = skgraph.rag_boundary(lab, bmap, connectivity=1)
        # ignore the "background" node 0 (non-field)
        if 0 in rag:
            rag.remove_node(0)

        def _merge(g, src, dst):
            g.nodes[dst]["count"] = g.nodes[dst].get("count", 0) + g.nodes[src].get("count", 0)

        def _weight(g, src, dst, n):
            d = g[src].get(n, {"count": 0, "weight": 0.0})
            e = g[dst].get(n, {"count": 0, "weight": 0.0})
            cnt = d.get("count", 0) + e.get("count", 0)
            w = (d.get("weight", 0.0) * d.get("count", 0) + e.get("weight", 0.0) * e.get("count", 0)) / max(cnt, 1)
            return {"count": cnt, "weight": w}

        lab = skgraph.merge_hierarchical(lab, rag, thresh=p.merge_boundary, rag_copy=False, in_place_merge=True,
                                         merge_func=_merge, weight_func=_weight).astype(np.int32) + 1
        lab[~mask] = 0  # merge_hierarchical numbers its output from 0
    from farm_pipeline.segmentation.proposals import relabel_sequential

    lab = relabel_sequential(lab * mask)
    min_px = p.min_field_m2 / WORK_PIXEL_SIZE ** 2
    if lab.max() > 0:
        cnt = np.bincount(lab.ravel())
        small = cnt < min_px
        small[0] = False
        if small.any():
            lab[small[lab]] = 0
            lab = relabel_sequential(lab)
    return lab


def upsample_labels(lab_work: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """Nearest-neighbour labels at the input grid (``shape``)."""
    return cv2.resize(lab_work.astype(np.int32), (shape[1], shape[0]), interpolation=cv2.INTER_NEAREST)


def upsample_map(m: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    return cv2.resize(m.astype(np.float32), (shape[1], shape[0]), interpolation=cv2.INTER_LINEAR)


def in_trained_range(pixel_size: float) -> bool:
    return TRAINED_PIXEL_RANGE[0] <= float(pixel_size) <= TRAINED_PIXEL_RANGE[1]


def field_instances(rgb: np.ndarray, valid: np.ndarray | None, pixel_size: float, model: FieldModel,
                    params: InstanceParams | None = None) -> tuple[np.ndarray, np.ndarray]:
    """``(labels, extent)`` at the input grid: field instances (0 = not field) and P(field)."""
    maps = predict_maps(model, rgb, valid, pixel_size)
    lab = instances_from_maps(maps, params)
    shape = rgb.shape[:2]
    out = upsample_labels(lab, shape)
    if valid is not None:
        out[~valid] = 0
    return out, upsample_map(maps.extent, shape)


def field_regions(rgb: np.ndarray, valid: np.ndarray | None, pixel_size: float, model: FieldModel,
                  segment_params: Any = None, params: InstanceParams | None = None,
                  classifier: Any = None, resnet: Any = None) -> tuple[np.ndarray, np.ndarray, int]:
    """Region labels for the classifier: field instances + classical regions elsewhere.

    The classical proposer (:func:`~farm_pipeline.segmentation.proposals.propose_regions`)
    partitions the whole tile; with a ``classifier`` (eq. 1) each of its regions gets
    P(field), and the field extent is the mean of that and the network's extent (an
    ensemble of the two field detectors: the texture classifier sees each region as a
    whole, the network its context). The instance step (:func:`instances_from_maps`) runs
    on the network's boundary and distance maps inside that extent; the classical regions
    fill the rest, for the classifier to split into trees and background.

    Returns ``(labels, field_prob, n_fields)``: ``labels`` int32 (0 = invalid), ids
    ``1..n_fields`` are the field instances, higher ids the classical regions restricted to
    the rest of the valid area; ``field_prob`` uint8 (P(field) × 255) per pixel.
    """
    from farm_pipeline.segmentation import proposals

    valid_m = np.ones(rgb.shape[:2], bool) if valid is None else valid.astype(bool)
    shape = rgb.shape[:2]
    classical = proposals.propose_regions(rgb, valid_m, pixel_size, segment_params)
    maps = predict_maps(model, rgb, valid_m, pixel_size)
    if classifier is not None and classical.max() > 0:
        from farm_pipeline.segmentation.classifier import classify_regions

        df = classify_regions(rgb, classical, pixel_size, classifier, resnet)
        lut = np.zeros(int(classical.max()) + 1, np.float32)
        lut[df["region_id"].to_numpy()] = df["prob_field"].to_numpy(np.float32)
        p_cls = cv2.resize(lut[classical], (maps.extent.shape[1], maps.extent.shape[0]), interpolation=cv2.INTER_AREA)
        ext = np.round((maps.extent + p_cls) * 0.5 * 65536.0) / 65536.0
        ext[maps.extent == 0] = 0.0  # invalid
        maps = FieldMaps(ext.astype(np.float32), maps.boundary, maps.distance, maps.scale)
    lab = instances_from_maps(maps, params)
    fields = upsample_labels(lab, shape)
    fields[~valid_m] = 0
    n_fields = int(fields.max(initial=0))
    rest = valid_m & (fields == 0)
    labels = fields.copy()
    if rest.any():
        other = np.where(rest, classical, 0)
        # split classical regions that the field instances cut into pieces
        other = _split_components(other)
        labels[other > 0] = other[other > 0] + n_fields
    prob = np.clip(np.round(upsample_map(maps.extent, shape) * 255.0), 0, 255).astype(np.uint8)
    return labels.astype(np.int32), prob, n_fields


def _split_components(lab: np.ndarray) -> np.ndarray:
    """Give each 4-connected piece of each label its own id (1..n)."""
    from skimage.measure import label as cc

    return cc(lab, background=0, connectivity=1).astype(np.int32)
