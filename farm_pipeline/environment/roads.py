"""Road network generation: the road parametric layout model (paper section 6.2, Algorithm 1).

Inside the background mask (everything that is neither field nor tree, section 4):

1. **Potential road segments** (Alg. 1 line 1): the orientation field of the image
   (:func:`farm_pipeline.fields.orientation.orientation_field`) is traced with the project's
   one arc-sampling tracer (:func:`farm_pipeline.fields.strands.trace_strands`, section
   5.2.1); each strand is simplified (Douglas-Peucker) into straight line segments.  The
   centre lines of the road hints (step 3) are added as segments too, which is how the
   search is "extended from hint positions" (line 8).
2. **Clustering** (lines 2-6): starting with the longest unclustered segment, segments whose
   direction deviates by at most 5 degrees and whose endpoints lie within a projection
   (perpendicular) distance of the seed line join its cluster; each cluster becomes one
   segment along its PCA principal axis.
3. **Road hints** (line 7): a :class:`DeepLabV3Plus` network when local weights are
   configured (no download), else the classical default :func:`classical_road_hints`, an
   oriented strip detector (a homogeneous strip whose colour differs from both flanking
   strips, max over orientations and widths); plus user-drawn polylines (the paper's
   interactive hints).  The hints are completed by minimal-cost paths from their open ends
   over the road-likeness (:func:`complete_hints`, line 8 "extend search from hint
   positions": across gaps under trees, through villages, round curves).  Clusters that the
   hints do not support are dropped.
4. **Merging** (lines 9-12): rays are cast from every open segment end.  A ray that hits the
   middle of another road makes a *Junction* there; a ray that meets another road's end (or
   its ray) merges the two: angle difference <= threshold -> one straight PCA line (nodes
   *Linear*); larger -> a centripetal Catmull-Rom transition (nodes *Curvy*, tangents from
   the spline derivative).  This repeats until nothing merges.
5. The result (line 13) is a graph: nodes (coordinates, tangent, type) and edges (width).

All image work happens at a working resolution of at most ``work_pixel_m`` metres (default
1 m: roads are several metres wide) on tile(+halo) arrays; outputs are in CRS coordinates.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Literal, Sequence

import cv2
import geopandas as gpd
import numpy as np
import pandas as pd
from affine import Affine
from pydantic import Field
from shapely.geometry import LineString, Point

from farm_pipeline.core.context import TileContext
from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.core.geo import Bounds, check_pixel_size, check_rgb, pixel_to_world, world_to_pixel
from farm_pipeline.core.params_base import ParamsModel, Positive

__all__ = [
    "RoadParams",
    "RoadNetwork",
    "DeepLabV3Plus",
    "load_road_model",
    "predict_road_probability",
    "classical_road_hints",
    "hint_mask_from_strength",
    "complete_hints",
    "potential_segments",
    "road_orientation_field",
    "simplify_polyline",
    "cluster_segments",
    "suppress_duplicates",
    "catmull_rom_centripetal",
    "merge_network",
    "extract_road_network",
    "network_to_geodataframes",
    "profile_road_width",
    "to_networkx",
    "NODE_TYPES",
    "SURFACES",
    "surface_features",
    "classify_surface",
    "colour_cast",
    "trim_near",
]

NODE_TYPES = ("Linear", "Curvy", "Junction")
LINEAR, CURVY, JUNCTION = NODE_TYPES


class RoadParams(ParamsModel):
    """Parameters of the road PLM (section 6.2); lengths in metres, angles in degrees.

    Attributes
    ----------
    work_pixel_m : float
        Images finer than this are downsampled to it for road extraction.
    hint_widths_m, hint_length_m, hint_orientations
        Strip widths, strip length and number of orientations of the classical hint detector.
    hint_polarity : str
        Cues of the classical detector: ``'bright'`` (roads lighter than both sides),
        ``'grey'`` (less saturated than both sides) or ``'auto'`` (the larger of the two).
    hint_threshold, hint_low_threshold : float
        Hysteresis thresholds on the detector's contrast-to-texture ratio.
    hint_min_length_m : float
        Hint components whose centre line is shorter than this are dropped.
    hint_model_path : str or None
        Local DeepLabV3+ weights (``.pt`` state dict); ``None``: classical hints.
    hint_model_backbone : str
        ``resnet18`` / ``resnet34`` / ``resnet50`` / ``resnet101``.
    hint_model_threshold : float
        Probability threshold for the network's road mask.
    use_strands : bool
        Trace potential segments with the strand tracer (section 5.2.1).
    strand_radius_m : float
        Step length of the tracer.
    simplify_m : float
        Douglas-Peucker tolerance turning strands into straight segments.
    min_segment_m : float
        Shorter segments are ignored.
    cluster_angle_deg : float
        Angle deviation for clustering (Alg. 1 line 4: 5 degrees).
    cluster_distance_m : float
        Projection distance threshold for clustering.
    cluster_gap_m : float
        Largest gap along the axis between a segment and its cluster.
    hint_support : float
        Share of a cluster's length that must lie on the (dilated) hint mask.
    dedup_m : float
        Parallel cluster segments closer than this to a longer one are duplicates.
    extend_threshold : float or None
        Open road ends are extended by strands seeded at them through pixels whose hint
        strength stays above this (hysteresis-connected to the hints); ``None``: off.
    merge_angle_deg : float
        Angle threshold between PCA merge (Linear) and Catmull-Rom transition (Curvy).
    ray_length_m : float
        Length of the rays cast from segment ends.
    ray_cone_deg : float
        Largest angle between a ray and the direction to another road's end it may join.
    max_turn_deg : float
        Largest change of direction an end-to-end merge may introduce.
    junction_end_m : float
        A ray hit closer than this to the hit road's end counts as meeting that end.
    curve_step_m : float
        Spacing of the Catmull-Rom samples.
    min_road_m : float
        Isolated roads shorter than this are dropped at the end.
    default_width_m, min_width_m, max_width_m : float
        Road width when it cannot be measured (roads under 50 m, no cross-section contrast)
        and its bounds; longer roads are measured by :func:`profile_road_width`.
    hint_polyline_width_m : float
        Width drawn into the hint mask for a user polyline.
    max_iterations : int
        Guard of the merge loop.
    trace_length_m : float or None
        Reach of the minimal-path hint completion (:func:`complete_hints`); ``None``: off.
    trace_min_strength, trace_max_gap_m, trace_max_tortuosity, trace_cone_deg
        A traced path is kept when its mean road-likeness is at least ``trace_min_strength``,
        its longest weak run at most ``trace_max_gap_m``, its length at most
        ``trace_max_tortuosity`` times the straight distance, and its target lies in a cone of
        ``trace_cone_deg`` around the open end's direction.
    trace_smooth_m : float
        Gaussian smoothing (sigma, along the path) of a traced path's grid zigzag.
    trace_cover_m : float
        Traced path parts within this distance of a detected hint are not new (the hint's own
        centre line stays the road there); only the bridging parts are added.
    vector_dedup_m : float
        Detected road parts within this distance of a trusted vector road are dropped as
        duplicates of it (road vectors, issue 21).
    surface_* : float
        Thresholds of :func:`classify_surface` (paved / gravel / earth from CIELAB lightness,
        chroma and texture along the road).
    """

    section = "roads"

    work_pixel_m: Positive = 1.0
    hint_widths_m: tuple[float, ...] = Field((6.0,), min_length=1)
    hint_length_m: Positive = 50.0
    hint_orientations: int = Field(12, ge=4)
    hint_polarity: Literal["bright", "grey", "auto"] = "auto"
    hint_threshold: float = Field(1.0, description="classical hint detector threshold")
    hint_low_threshold: float = 0.5
    hint_min_length_m: float = 80.0
    hint_model_path: str | None = Field(None, description="local DeepLabV3+ weights (.pt); None = classical hints")
    hint_model_backbone: Literal["resnet18", "resnet34", "resnet50", "resnet101"] = Field(
        "resnet34", description="resnet18 | resnet34 | resnet50 | resnet101")
    hint_model_threshold: float = 0.5
    use_strands: bool = True
    strand_radius_m: Positive = 4.0
    simplify_m: Positive = 1.5
    min_segment_m: float = 6.0
    cluster_angle_deg: float = Field(5.0, gt=0, lt=90, description="clustering angle deviation")
    cluster_distance_m: Positive = Field(5.0, description="clustering projection distance")
    cluster_gap_m: float = 12.0
    hint_support: float = Field(0.6, ge=0, le=1)
    dedup_m: float = 6.0
    extend_threshold: float | None = 0.35
    merge_angle_deg: float = Field(5.0, ge=0, lt=90,
                                   description="PCA (Linear) vs Catmull-Rom (Curvy) threshold")
    ray_length_m: Positive = Field(40.0, description="rays cast from segment ends")
    ray_cone_deg: float = 35.0
    max_turn_deg: float = 100.0
    junction_end_m: float = 5.0
    curve_step_m: Positive = 3.0
    min_road_m: float = 30.0
    default_width_m: Positive = Field(5.0, description="road width when not measurable")
    min_width_m: float = 2.5
    max_width_m: float = 15.0
    hint_polyline_width_m: Positive = 5.0
    max_iterations: int = 5000
    trace_length_m: float | None = Field(200.0, description="minimal-path hint completion reach; None = off")
    trace_min_strength: float = Field(0.45, ge=0, le=1, description="least mean road-likeness of a traced path")
    trace_cone_deg: float = Field(50.0, gt=0, le=90, description="cone of a traced path's target around the end")
    trace_max_gap_m: float = Field(40.0, ge=0, description="longest weak run (r < 0.25) along a traced path")
    trace_max_tortuosity: float = Field(1.5, ge=1, description="path length / straight distance, at most")
    trace_smooth_m: float = Field(4.0, ge=0, description="Gaussian smoothing (sigma) along a traced path")
    trace_cover_m: float = Field(8.0, ge=0, description="traced path parts this close to a hint are not new")
    vector_dedup_m: Positive = Field(8.0, description="detected road parts closer than this to a vector road "
                                                      "are duplicates of it")
    surface_paved_max_chroma: float = Field(12.0, description="paved: CIELAB chroma at most this ...")
    surface_paved_max_lightness: float = Field(52.0, description="... and L* at most this ...")
    surface_paved_max_texture: float = Field(8.0, description="... and L* std at most this")
    surface_earth_min_chroma: float = Field(14.0, description="earth: chroma at least this (brown) ...")
    surface_earth_min_texture: float = Field(9.0, description="... or L* std at least this (ruts, grass)")

    def check(self) -> None:
        if any(w <= 0 for w in self.hint_widths_m):
            raise ValueError("hint_widths_m: need at least one positive width")


@dataclass
class RoadNetwork:
    """Result of :func:`extract_road_network`.

    Attributes
    ----------
    nodes : GeoDataFrame
        ``node_id, type (Linear|Curvy|Junction), tangent_x, tangent_y, geometry Point``.
    edges : GeoDataFrame
        ``edge_id, u, v, road_id, width_m, geometry LineString``.
    hint_mask : ndarray bool
        Road hint mask at the working resolution.
    work_transform : Affine
        Transform of ``hint_mask``.
    info : dict
        Counts, timings and warnings.
    """

    nodes: gpd.GeoDataFrame
    edges: gpd.GeoDataFrame
    hint_mask: np.ndarray
    work_transform: Affine
    info: dict = field(default_factory=dict)


# ============================================================================ hints: DeepLabV3+


def _torch():
    import torch  # local import: torch is heavy and only the model path needs it

    return torch


def _make_deeplab():
    torch = _torch()
    nn = torch.nn
    import torchvision
    from torchvision.models.segmentation.deeplabv3 import ASPP

    class DeepLabV3Plus(nn.Module):
        """DeepLabV3+ (Chen et al. 2018) for binary road masks (section 6.2, line 7).

        Encoder: a torchvision ResNet (built with ``weights=None``; no download) at output
        stride 16 (the last stage dilated), ASPP with rates 6/12/18; decoder: the stride-4
        low-level features reduced to 48 channels, concatenated with the upsampled ASPP
        output, two 3x3 convolutions and a 1x1 classifier, upsampled x4.

        Parameters
        ----------
        backbone : str
            ``resnet18``, ``resnet34`` (the usual DeepLabV3+ road backbone), ``resnet50`` or
            ``resnet101``.
        num_classes : int
            1 (sigmoid road probability) or 2 (softmax, class 1 = road).
        """

        def __init__(self, backbone: str = "resnet34", num_classes: int = 1):
            super().__init__()
            if backbone in ("resnet18", "resnet34"):
                net = getattr(torchvision.models, backbone)(weights=None)
                # dilate the last stage (BasicBlock has no dilation switch in torchvision)
                net.layer4[0].conv1.stride = (1, 1)
                net.layer4[0].downsample[0].stride = (1, 1)
                for blk in net.layer4:
                    for conv in (blk.conv1, blk.conv2):
                        if conv.kernel_size == (3, 3):
                            conv.dilation, conv.padding = (2, 2), (2, 2)
                low_ch, high_ch = 64, 512
            elif backbone in ("resnet50", "resnet101"):
                net = getattr(torchvision.models, backbone)(weights=None,
                                                             replace_stride_with_dilation=[False, False, True])
                low_ch, high_ch = 256, 2048
            else:
                raise ConfigError("roads.hint_model_backbone", f"unknown backbone {backbone!r}")
            self.backbone_name = backbone
            self.stem = nn.Sequential(net.conv1, net.bn1, net.relu, net.maxpool)
            self.layer1, self.layer2, self.layer3, self.layer4 = net.layer1, net.layer2, net.layer3, net.layer4
            self.aspp = ASPP(high_ch, [6, 12, 18], out_channels=256)
            self.low = nn.Sequential(nn.Conv2d(low_ch, 48, 1, bias=False), nn.BatchNorm2d(48), nn.ReLU(inplace=True))
            self.decoder = nn.Sequential(
                nn.Conv2d(256 + 48, 256, 3, padding=1, bias=False), nn.BatchNorm2d(256), nn.ReLU(inplace=True),
                nn.Conv2d(256, 256, 3, padding=1, bias=False), nn.BatchNorm2d(256), nn.ReLU(inplace=True),
            )
            self.classifier = nn.Conv2d(256, num_classes, 1)
            self.num_classes = num_classes

        def forward(self, x):
            F = torch.nn.functional
            size = x.shape[-2:]
            x = self.stem(x)
            low = self.layer1(x)
            x = self.layer4(self.layer3(self.layer2(low)))
            x = self.aspp(x)
            x = F.interpolate(x, size=low.shape[-2:], mode="bilinear", align_corners=False)
            x = self.decoder(torch.cat([x, self.low(low)], dim=1))
            x = self.classifier(x)
            return F.interpolate(x, size=size, mode="bilinear", align_corners=False)

    return DeepLabV3Plus


def DeepLabV3Plus(backbone: str = "resnet34", num_classes: int = 1):  # noqa: N802 (class factory)
    """Build a :class:`DeepLabV3Plus` torch module (see the class docstring); no download."""
    return _make_deeplab()(backbone=backbone, num_classes=num_classes)


def load_road_model(path: str, backbone: str = "resnet34"):
    """Load DeepLabV3+ road weights from a local file (a state dict, or ``{"state_dict": ...}``).

    Raises
    ------
    InputError
        If the file is missing or its tensors do not fit the architecture.
    """
    from pathlib import Path

    torch = _torch()
    p = Path(path)
    if not p.is_file():
        raise InputError(path, "road hint model weights not found (set roads.hint_model_path to a local .pt file)")
    try:
        sd = torch.load(p, map_location="cpu", weights_only=True)
    except Exception as e:  # noqa: BLE001
        raise InputError(path, f"cannot read road model weights: {e}") from e
    if isinstance(sd, dict) and "state_dict" in sd:
        sd = sd["state_dict"]
    if not isinstance(sd, dict) or "classifier.weight" not in sd:
        raise InputError(path, "not a DeepLabV3Plus state dict (no 'classifier.weight')")
    model = DeepLabV3Plus(backbone=backbone, num_classes=int(sd["classifier.weight"].shape[0]))
    try:
        model.load_state_dict(sd, strict=True)
    except RuntimeError as e:
        raise InputError(path, f"weights do not match DeepLabV3Plus({backbone}): {str(e)[:300]}") from e
    model.eval()
    return model


def predict_road_probability(model, rgb: np.ndarray, tile: int = 512) -> np.ndarray:
    """Road probability ``(H, W)`` float32 of a :class:`DeepLabV3Plus` on an RGB uint8 image.

    ImageNet normalisation; the image is processed in overlapping ``tile`` windows
    (padded to a multiple of 16) so memory stays bounded on CPU.
    """
    torch = _torch()
    rgb = np.asarray(rgb)[..., :3]
    H, W = rgb.shape[:2]
    mean = np.array([0.485, 0.456, 0.406], np.float32)
    std = np.array([0.229, 0.224, 0.225], np.float32)
    x = ((rgb.astype(np.float32) / 255.0 - mean) / std).transpose(2, 0, 1)
    out = np.zeros((H, W), np.float32)
    wsum = np.zeros((H, W), np.float32)
    step = max(16, tile - 64)
    with torch.no_grad():
        for r0 in range(0, max(1, H - 64), step) if H > tile else [0]:
            for c0 in range(0, max(1, W - 64), step) if W > tile else [0]:
                r1, c1 = min(H, r0 + tile), min(W, c0 + tile)
                patch = x[:, r0:r1, c0:c1]
                ph, pw = patch.shape[1:]
                padh, padw = (-ph) % 16, (-pw) % 16
                patch = np.pad(patch, ((0, 0), (0, padh), (0, padw)), mode="reflect" if min(ph, pw) > 16 else "edge")
                logit = model(torch.from_numpy(np.ascontiguousarray(patch))[None])[0]
                if logit.shape[0] == 1:
                    prob = torch.sigmoid(logit[0])
                else:
                    prob = torch.softmax(logit, dim=0)[1]
                out[r0:r1, c0:c1] += prob.numpy()[:ph, :pw]
                wsum[r0:r1, c0:c1] += 1
    return out / np.maximum(wsum, 1)


# ============================================================================ hints: classical


def _strip_kernel(theta: float, length: float, width: float, offset: float) -> np.ndarray:
    """Normalised rectangle kernel along ``theta`` (image space) shifted ``offset`` px sideways."""
    L = int(math.ceil(0.5 * math.hypot(length, 2 * abs(offset) + width))) + 1
    ys, xs = np.mgrid[-L:L + 1, -L:L + 1].astype(np.float32)
    d = (math.cos(theta), math.sin(theta))
    a = xs * d[0] + ys * d[1]
    b = -xs * d[1] + ys * d[0] - offset
    k = np.clip(length / 2 + 0.5 - np.abs(a), 0, 1) * np.clip(width / 2 + 0.5 - np.abs(b), 0, 1)
    return (k / max(k.sum(), 1e-6)).astype(np.float32)


def classical_road_hints(rgb: np.ndarray, mask: np.ndarray, pixel_size: float,
                         params: RoadParams | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Classical road-hint strength: an oriented homogeneous-strip detector (section 6.2 line 7).

    For each orientation ``theta`` and strip width ``w`` the mean ``C`` of a cue image over
    a centre strip of length ``hint_length_m`` is compared with the two flanking strips
    ``F_l, F_r`` of the same size::

        R = min(C - F_l, C - F_r) / (sigma_C + 4)

    where ``sigma_C`` is the cue's standard deviation inside the centre strip: roads are
    long, homogeneous strips that differ from both sides in the same sense, whereas crop
    rows, bunds along textured fields and buildings are not homogeneous along a 30-50 m
    strip.  Cues: CIE L* (paved and gravel roads are lighter than vegetation and soil; on
    the DeepGlobe road samples mapped roads are 15-40 L* levels above the scene median) and
    the negated chroma ``-sqrt(a*^2 + b*^2)`` (asphalt is greyer than the grass beside it).
    ``hint_polarity`` picks one cue or the larger response of both ('auto', the default).  The maximum over
    orientations, widths and cues is the hint strength; pixels outside ``mask`` get 0.

    Returns
    -------
    strength : ndarray float32 (H, W)
    angle : ndarray float32 (H, W) direction of the best strip, radians mod pi
    """
    params = params or RoadParams()
    rgb = np.asarray(rgb)[..., :3]
    lab = cv2.cvtColor(np.ascontiguousarray(rgb.astype(np.uint8)), cv2.COLOR_RGB2LAB).astype(np.float32)
    # cue images: lightness (roads lighter than both sides) and negated chroma (roads greyer
    # than both sides: asphalt / gravel next to vegetation or soil)
    L = lab[..., 0]
    chroma = np.hypot(lab[..., 1] - 128.0, lab[..., 2] - 128.0)
    if params.hint_polarity == "bright":
        cues = [L]
    elif params.hint_polarity == "grey":
        cues = [-chroma]
    else:  # 'auto': the larger response of the two cues
        cues = [L, -chroma]
    nc = len(cues)
    stack = np.dstack(cues + [c * c for c in cues]).astype(np.float32)  # cues, then squares
    first = np.ascontiguousarray(stack[..., :nc])
    best = np.full(rgb.shape[:2], -np.inf, np.float32)
    bang = np.zeros(rgb.shape[:2], np.float32)
    n = int(params.hint_orientations)
    bt = cv2.BORDER_REFLECT
    for wm in params.hint_widths_m:
        w = max(1.5, wm / pixel_size)
        ln = max(3.0, params.hint_length_m / pixel_size)
        for k in range(n):
            th = k * math.pi / n
            c_all = cv2.filter2D(stack, -1, _strip_kernel(th, ln, w, 0.0), borderType=bt).reshape(*L.shape, 2 * nc)
            a = cv2.filter2D(first, -1, _strip_kernel(th, ln, w, w), borderType=bt).reshape(*L.shape, nc)
            b = cv2.filter2D(first, -1, _strip_kernel(th, ln, w, -w), borderType=bt).reshape(*L.shape, nc)
            for ci in range(nc):
                c = c_all[..., ci]
                var = np.maximum(c_all[..., nc + ci] - c * c, 0)
                r = np.minimum(c - a[..., ci], c - b[..., ci]) / (np.sqrt(var) + 4.0)
                upd = r > best
                best[upd] = r[upd]
                bang[upd] = th
    best = np.maximum(best, 0)
    # strips running along the image border are artefacts of the border extension
    band = int(math.ceil(1.5 * max(params.hint_widths_m) / pixel_size))
    H, W = best.shape
    par_h = np.abs(np.sin(bang)) < math.sin(math.radians(20))  # runs along a row
    par_v = np.abs(np.cos(bang)) < math.sin(math.radians(20))  # runs along a column
    rows = np.arange(H)[:, None]
    cols = np.arange(W)[None, :]
    near_h = (rows < band) | (rows >= H - band)
    near_v = (cols < band) | (cols >= W - band)
    best[(near_h & par_h) | (near_v & par_v)] = 0
    m = np.asarray(mask, bool)
    best[~m] = 0
    return best, bang


def hint_mask_from_strength(strength: np.ndarray, threshold: float, pixel_size: float,
                            min_length_m: float, mask: np.ndarray | None = None,
                            low_threshold: float | None = None) -> np.ndarray:
    """Binary hint mask from a strength map by hysteresis thresholding, cleaned by length.

    Pixels above ``threshold`` seed the mask, which grows through connected pixels above
    ``low_threshold`` (Canny-style hysteresis, so a road's weaker stretches stay attached);
    components whose skeleton is shorter than ``min_length_m`` are removed.
    """
    from skimage.filters import apply_hysteresis_threshold
    from skimage.morphology import skeletonize

    s = cv2.GaussianBlur(np.asarray(strength, np.float32), (0, 0), 1.0)
    lo = threshold if low_threshold is None else min(low_threshold, threshold)
    m = apply_hysteresis_threshold(s, lo, threshold)
    if mask is not None:
        m &= np.asarray(mask, bool)
    if not m.any():
        return m
    m = cv2.morphologyEx(m.astype(np.uint8), cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8)).astype(bool)
    sk = skeletonize(m)
    n, lab = cv2.connectedComponents(m.astype(np.uint8), connectivity=8)
    if n <= 1:
        return m
    sk_len = np.bincount(lab[sk], minlength=n) * pixel_size
    keep = sk_len >= min_length_m
    keep[0] = False
    return keep[lab]


def _rasterise_polylines(shape, polylines_px: list[np.ndarray], width_px: float) -> np.ndarray:
    out = np.zeros(shape, np.uint8)
    for pl in polylines_px:
        pts = np.round(np.asarray(pl) * 16).astype(np.int32).reshape(-1, 1, 2)
        cv2.polylines(out, [pts], False, 1, thickness=max(1, int(round(width_px))), lineType=cv2.LINE_8, shift=4)
    return out.astype(bool)


# ============================================================================ segments


def simplify_polyline(pts: np.ndarray, tol: float) -> np.ndarray:
    """Douglas-Peucker simplification of an ``(N, 2)`` polyline (keeps both ends)."""
    pts = np.asarray(pts, np.float32)
    if len(pts) <= 2:
        return pts.astype(float)
    out = cv2.approxPolyDP(pts.reshape(-1, 1, 2), float(tol), False).reshape(-1, 2)
    return out.astype(float)


def _segments_from_polylines(polylines: list[np.ndarray], tol: float, min_len: float) -> np.ndarray:
    segs = []
    for pl in polylines:
        pl = np.asarray(pl, float)
        if len(pl) < 2:
            continue
        sp = simplify_polyline(pl, tol)
        for a, b in zip(sp[:-1], sp[1:]):
            if np.hypot(*(b - a)) >= min_len:
                segs.append([a[0], a[1], b[0], b[1]])
    return np.asarray(segs, float).reshape(-1, 4)


def potential_segments(gray_or_rgb: np.ndarray, mask: np.ndarray, pixel_size: float,
                       params: RoadParams | None = None, extra_polylines: list[np.ndarray] | None = None,
                       seed_points: np.ndarray | None = None,
                       field: tuple[np.ndarray, np.ndarray] | None = None):
    """Potential road line segments (Alg. 1 line 1) inside ``mask``.

    The orientation field (section 5.2.1, Chai et al. 2012) of the image is computed in the
    mask and traced with :func:`farm_pipeline.fields.strands.trace_strands`; strands and
    ``extra_polylines`` (the hint centre lines) are simplified into straight segments.
    With ``seed_points`` (col, row), strands start only within 3 px of those points (used
    to extend open road ends, Alg. 1 line 8).  ``field`` passes a precomputed
    ``(angle, confidence)`` orientation field (computed over a superset of ``mask``).

    Returns
    -------
    segments : ndarray (M, 4) ``x0, y0, x1, y1`` (col, row pixel indices)
    n_strands : int
    """
    params = params or RoadParams()
    polys: list[np.ndarray] = []
    n_strands = 0
    m = np.asarray(mask, bool)
    if params.use_strands and m.sum() >= 16:
        from farm_pipeline.fields.orientation import orientation_field
        from farm_pipeline.fields.strands import StrandParams, trace_strands

        if field is None:
            angle, conf = road_orientation_field(gray_or_rgb, m, pixel_size)
        else:
            angle, conf = field
            conf = np.where(m, conf, 0).astype(np.float32)
        r_px = max(1.5, params.strand_radius_m / pixel_size)
        sp = StrandParams(radius_px=r_px, seed_spacing_px=max(4.0, 2.0 * r_px), min_points=3,
                          min_seed_confidence=0.2)
        if seed_points is not None:
            near = np.zeros(m.shape, np.uint8)
            for c, r in np.asarray(seed_points, float).reshape(-1, 2):
                cv2.circle(near, (int(round(c)), int(round(r))), 3, 1, -1)
            conf = np.where(near > 0, np.maximum(conf, 0.21), 0).astype(np.float32)
        strands = trace_strands(angle, conf, m, sp)
        n_strands = len(strands)
        polys.extend(strands)
    if extra_polylines:
        polys.extend(extra_polylines)
    segs = _segments_from_polylines(polys, params.simplify_m / pixel_size, params.min_segment_m / pixel_size)
    return segs, n_strands


def road_orientation_field(image: np.ndarray, mask: np.ndarray, pixel_size: float, field_pixel_m: float = 2.0):
    """The section 5.2.1 orientation field (Chai et al. 2012, the fields module's one
    implementation) of a road-likeness image, with stripe periods suited to roads.

    The road-likeness map is smooth at the scale of a road's width, so the field is
    computed at ``field_pixel_m`` (default 2 m) and brought back to the input grid by
    interpolating the doubled-angle vector ``(cos 2a, sin 2a)`` and the confidence.
    """
    from farm_pipeline.fields.orientation import orientation_field

    img = np.asarray(image, np.float32)
    m = np.asarray(mask, bool)
    H, W = m.shape
    f = pixel_size / field_pixel_m
    if f >= 0.75 or min(H, W) * f < 32:
        return orientation_field(img, m, pixel_size, n_orient=32, iterations=2,
                                 min_period_m=max(2.0, 4 * pixel_size), max_period_m=max(8.0, 16 * pixel_size))
    w, h = max(1, int(round(W * f))), max(1, int(round(H * f)))
    ps = pixel_size * W / w
    small = cv2.resize(img, (w, h), interpolation=cv2.INTER_AREA)
    ms = cv2.resize(m.astype(np.uint8), (w, h), interpolation=cv2.INTER_NEAREST).astype(bool)
    ms |= cv2.resize(cv2.dilate(m.astype(np.uint8), np.ones((3, 3), np.uint8)), (w, h),
                     interpolation=cv2.INTER_AREA) > 0
    a, c = orientation_field(small, ms, ps, n_orient=32, iterations=2, min_period_m=4 * ps, max_period_m=8 * ps)
    cx = cv2.resize(np.cos(2 * a) * c, (W, H), interpolation=cv2.INTER_LINEAR)
    cy = cv2.resize(np.sin(2 * a) * c, (W, H), interpolation=cv2.INTER_LINEAR)
    conf = cv2.resize(c, (W, H), interpolation=cv2.INTER_LINEAR)
    angle = np.mod(0.5 * np.arctan2(cy, cx), np.pi).astype(np.float32)
    return np.where(m, angle, 0).astype(np.float32), np.where(m, np.clip(conf, 0, 1), 0).astype(np.float32)


def _angle_of(seg: np.ndarray) -> np.ndarray:
    seg = np.atleast_2d(seg)
    return np.mod(np.arctan2(seg[:, 3] - seg[:, 1], seg[:, 2] - seg[:, 0]), np.pi)


def _ang_diff(a, b):
    d = np.abs(np.mod(np.asarray(a) - np.asarray(b) + np.pi / 2, np.pi) - np.pi / 2)
    return d


def cluster_segments(segments: np.ndarray, angle_deg: float, distance_px: float, gap_px: float):
    """Cluster line segments and fit their principal axes (Alg. 1 lines 2-6).

    Starting with the longest unclustered segment as seed, every unclustered segment whose
    direction deviates by at most ``angle_deg`` from the seed's, whose two endpoints lie
    within ``distance_px`` of the seed line (projection distance) and whose extent along the
    seed line comes within ``gap_px`` of the cluster's joins the cluster; this repeats until
    the cluster stops growing, then with the next longest unclustered segment.  Each
    cluster's points (sampled along its segments, so long segments weigh more) give its
    principal axis by PCA; the cluster becomes the segment spanning their projections.

    Parameters
    ----------
    segments : ndarray (M, 4)

    Returns
    -------
    clusters : ndarray (C, 4) principal segments
    members : list of ndarray of int (segment indices per cluster)

    Raises
    ------
    InputError
        If ``segments`` is not ``(M, 4)`` or holds non-finite values.
    """
    S = np.asarray(segments, float)
    if S.size == 0:
        return np.zeros((0, 4)), []
    if S.ndim != 2 or S.shape[1] != 4 or not np.isfinite(S).all():
        raise InputError("road segments", f"need a finite (M, 4) array, got shape {S.shape}")
    L = np.hypot(S[:, 2] - S[:, 0], S[:, 3] - S[:, 1])
    valid = L > 1e-9  # zero-length segments cannot define a direction
    ang = _angle_of(S)
    order = [i for i in np.argsort(-L, kind="stable") if valid[i]]
    free = np.zeros(len(S), bool)
    free[order] = True
    tol = math.radians(angle_deg)
    out, members = [], []
    for seed in order:
        if not free[seed]:
            continue
        free[seed] = False
        d = np.array([math.cos(ang[seed]), math.sin(ang[seed])])
        nrm = np.array([-d[1], d[0]])
        o = S[seed, :2]
        proj = lambda P: (P - o) @ d  # noqa: E731
        tmin, tmax = sorted([0.0, float(proj(S[seed, 2:]))])
        mem = [seed]
        while True:
            cand = np.flatnonzero(free)
            if cand.size == 0:
                break
            A, B = S[cand, :2], S[cand, 2:]
            ok = _ang_diff(ang[cand], ang[seed]) <= tol
            ok &= (np.abs((A - o) @ nrm) <= distance_px) & (np.abs((B - o) @ nrm) <= distance_px)
            ta, tb = (A - o) @ d, (B - o) @ d
            lo, hi = np.minimum(ta, tb), np.maximum(ta, tb)
            ok &= (lo <= tmax + gap_px) & (hi >= tmin - gap_px)
            add = cand[ok]
            if add.size == 0:
                break
            free[add] = False
            mem.extend(add.tolist())
            tmin = min(tmin, float(lo[ok].min()))
            tmax = max(tmax, float(hi[ok].max()))
        pts = []
        for i in mem:
            n = max(2, int(math.ceil(L[i])) + 1)
            t = np.linspace(0, 1, n)[:, None]
            pts.append(S[i, :2] * (1 - t) + S[i, 2:] * t)
        P = np.concatenate(pts)
        mu = P.mean(axis=0)
        if len(mem) == 1:
            e = d
        else:
            _, _, vt = np.linalg.svd(P - mu, full_matrices=False)
            e = vt[0]
        s = (P - mu) @ e
        out.append(np.r_[mu + s.min() * e, mu + s.max() * e])
        members.append(np.asarray(mem))
    return np.asarray(out, float).reshape(-1, 4), members


def _point_segment_distance(P: np.ndarray, S: np.ndarray) -> np.ndarray:
    """Distances ``(N, M)`` from points ``P (N, 2)`` to segments ``S (M, 4)``."""
    a = S[None, :, :2]
    v = S[None, :, 2:] - S[None, :, :2]
    w = P[:, None, :] - a
    t = np.clip((w * v).sum(-1) / np.maximum((v * v).sum(-1), 1e-12), 0, 1)
    return np.linalg.norm(w - t[..., None] * v, axis=-1)


def suppress_duplicates(clusters: np.ndarray, dist_px: float, share: float = 0.7,
                        angle_deg: float = 20.0, priority: np.ndarray | None = None) -> np.ndarray:
    """Non-maximum suppression of parallel cluster segments that trace the same road.

    Longest first; a segment is dropped when at least ``share`` of its length lies within
    ``dist_px`` of an already kept segment of similar direction (strands along both road
    edges and the hint centre line would otherwise give parallel duplicates).  Segments in
    ``priority`` (user-drawn hints) count as kept before all others and are not returned.
    """
    C0 = np.asarray(clusters, float).reshape(-1, 4)
    Pr = np.zeros((0, 4)) if priority is None else np.asarray(priority, float).reshape(-1, 4)
    if len(C0) + len(Pr) < 2 or len(C0) == 0:
        return C0
    C = np.concatenate([Pr, C0])
    L = np.hypot(C[:, 2] - C[:, 0], C[:, 3] - C[:, 1])
    ang = _angle_of(C)
    kept: list[int] = list(range(len(Pr)))
    for i in len(Pr) + np.argsort(-L[len(Pr):], kind="stable"):
        if kept:
            K = np.asarray(kept)
            similar = K[_ang_diff(ang[K], ang[i]) <= math.radians(angle_deg)]
            if similar.size:
                n = max(2, int(math.ceil(L[i])) + 1)
                t = np.linspace(0, 1, n)[:, None]
                P = C[i, :2] * (1 - t) + C[i, 2:] * t
                d = _point_segment_distance(P, C[similar]).min(axis=1)
                if (d <= dist_px).mean() >= share:
                    continue
        kept.append(int(i))
    out = np.sort(np.asarray([k for k in kept if k >= len(Pr)], int))
    return C[out] if len(out) else np.zeros((0, 4))


# ============================================================================ splines


def catmull_rom_centripetal(p0, p1, p2, p3, n: int, alpha: float = 0.5):
    """Centripetal Catmull-Rom curve from ``p1`` to ``p2`` (Catmull & Rom 1974; alpha = 0.5).

    Barry-Goldman pyramidal evaluation with knots ``t_{i+1} = t_i + |P_{i+1} - P_i|^alpha``.

    Parameters
    ----------
    p0, p1, p2, p3 : array-like (2,)
        Control points; the curve runs from ``p1`` to ``p2``.
    n : int
        Number of samples (>= 2) including both ends.

    Returns
    -------
    points : ndarray (n, 2)
    tangents : ndarray (n, 2)
        Unit tangents: the normalised derivative of the spline at each sample.
    """
    P = [np.asarray(p, float) for p in (p0, p1, p2, p3)]
    t = [0.0]
    for a, b in zip(P[:-1], P[1:]):
        t.append(t[-1] + max(np.hypot(*(b - a)), 1e-6) ** alpha)
    t0, t1, t2, t3 = t
    ts = np.linspace(t1, t2, max(2, int(n)))

    def ev(u):
        u = np.atleast_1d(u)[:, None]
        A1 = (t1 - u) / (t1 - t0) * P[0] + (u - t0) / (t1 - t0) * P[1]
        A2 = (t2 - u) / (t2 - t1) * P[1] + (u - t1) / (t2 - t1) * P[2]
        A3 = (t3 - u) / (t3 - t2) * P[2] + (u - t2) / (t3 - t2) * P[3]
        B1 = (t2 - u) / (t2 - t0) * A1 + (u - t0) / (t2 - t0) * A2
        B2 = (t3 - u) / (t3 - t1) * A2 + (u - t1) / (t3 - t1) * A3
        return (t2 - u) / (t2 - t1) * B1 + (u - t1) / (t2 - t1) * B2

    pts = ev(ts)
    h = 1e-4 * (t2 - t1)
    der = (ev(ts + h) - ev(ts - h)) / (2 * h)  # derivative of the spline function
    nrm = np.linalg.norm(der, axis=1, keepdims=True)
    fallback = (P[2] - P[1]) / max(np.hypot(*(P[2] - P[1])), 1e-9)
    tan = np.where(nrm > 1e-12, der / np.maximum(nrm, 1e-12), fallback)
    return pts, tan


# ============================================================================ merging


class _Net:
    """Mutable road network during merging: nodes with types/tangents, roads = node-id paths."""

    def __init__(self):
        self.xy: list[np.ndarray] = []
        self.kind: list[str] = []
        self.tan: list[np.ndarray | None] = []
        self.roads: dict[int, list[int]] = {}
        self.closed: set[tuple[int, int]] = set()  # (road id, end 0/1) no longer open
        self.user: set[int] = set()
        self.vector: set[int] = set()  # roads holding trusted vector lines (issue 21)
        self.attrs: dict[int, int] = {}  # road id -> row of the vector table it came from
        self.fixed: set[int] = set()  # nodes of vector lines: never moved by a PCA merge
        self._next_road = 0

    def add_node(self, p, kind=LINEAR, tan=None) -> int:
        self.xy.append(np.asarray(p, float))
        self.kind.append(kind)
        self.tan.append(None if tan is None else np.asarray(tan, float))
        return len(self.xy) - 1

    def add_road(self, ids: list[int]) -> int:
        rid = self._next_road
        self._next_road += 1
        self.roads[rid] = list(ids)
        return rid

    def end(self, rid: int, e: int):
        ids = self.roads[rid]
        if e == 0:
            p, q = self.xy[ids[0]], self.xy[ids[1]]
        else:
            p, q = self.xy[ids[-1]], self.xy[ids[-2]]
        d = p - q
        return p, d / max(np.hypot(*d), 1e-9)

    def length(self, rid: int) -> float:
        P = np.asarray([self.xy[i] for i in self.roads[rid]])
        return float(np.hypot(*np.diff(P, axis=0).T).sum())

    def edges_array(self):
        E, owner, pos = [], [], []
        for rid, ids in self.roads.items():
            for k in range(len(ids) - 1):
                E.append(np.r_[self.xy[ids[k]], self.xy[ids[k + 1]]])
                owner.append(rid)
                pos.append(k)
        return np.asarray(E, float).reshape(-1, 4), np.asarray(owner, int), np.asarray(pos, int)


def _ray_hits(p, d, E, R):
    """Ray p + t d (0 < t <= R) against segments E (K, 4): (t, s) per segment (inf if none)."""
    a = E[:, :2]
    v = E[:, 2:] - a
    den = d[0] * v[:, 1] - d[1] * v[:, 0]
    w = a - p
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (w[:, 0] * v[:, 1] - w[:, 1] * v[:, 0]) / den
        s = (w[:, 0] * d[1] - w[:, 1] * d[0]) / den
    ok = (np.abs(den) > 1e-9) & (t > 1e-6) & (t <= R) & (s >= 0) & (s <= 1)
    return np.where(ok, t, np.inf), s


def _pca_straighten(net: _Net, ids: list[int]):
    """Project the Linear nodes ``ids`` onto their PCA principal axis (Linear merge)."""
    fixed = [i for i in ids if i in net.fixed]
    if len(fixed) == len(ids):
        return
    # a run holding vector nodes keeps them: the detected nodes go onto the vector line
    base = fixed if len(fixed) >= 2 else ids
    P = np.asarray([net.xy[i] for i in base])
    mu = P.mean(axis=0)
    _, _, vt = np.linalg.svd(P - mu, full_matrices=False)
    e = vt[0]
    for i in ids:
        if net.kind[i] == LINEAR and i not in net.fixed:
            net.xy[i] = mu + ((net.xy[i] - mu) @ e) * e
            net.tan[i] = e.copy()


def _add_vector_roads(net: _Net, polylines: list[np.ndarray], attr_rows: list[int], merge_tol: float):
    """Trusted vector lines into the network: a node shared by several lines (same
    coordinates, as OSM ways share nodes) is one node, a *Junction* where three or more
    road arms meet; an interior vertex that turns by more than ``merge_tol`` is *Curvy*
    (tangent: the bisector of its two edges).  Every end is closed: a detected road's ray
    may still reach it (a Junction), but the vector line is never extended or bent."""
    key_of: dict[tuple[int, int], int] = {}
    degree: dict[int, int] = {}
    ends: list[tuple[int, int, int]] = []
    for pl, row in zip(polylines, attr_rows):
        ids: list[int] = []
        for k, p in enumerate(pl):
            key = (int(round(p[0] * 1000)), int(round(p[1] * 1000)))
            nid = key_of.get(key)
            if nid is None:
                nid = key_of[key] = net.add_node(p, LINEAR)
                net.fixed.add(nid)
            if ids and ids[-1] == nid:
                continue
            ids.append(nid)
        if len(ids) < 2:
            continue
        for k, nid in enumerate(ids):
            degree[nid] = degree.get(nid, 0) + (1 if k in (0, len(ids) - 1) else 2)
        P = np.asarray([net.xy[i] for i in ids])
        for k in range(1, len(ids) - 1):
            a, b = P[k] - P[k - 1], P[k + 1] - P[k]
            na, nb = np.hypot(*a), np.hypot(*b)
            if na < 1e-9 or nb < 1e-9:
                continue
            turn = math.acos(float(np.clip((a @ b) / (na * nb), -1, 1)))
            if turn > merge_tol and net.kind[ids[k]] == LINEAR:
                t = a / na + b / nb
                net.kind[ids[k]] = CURVY
                net.tan[ids[k]] = t / max(np.hypot(*t), 1e-9)
        rid = net.add_road(ids)
        net.vector.add(rid)
        net.attrs[rid] = int(row)
        ends += [(rid, 0, ids[0]), (rid, 1, ids[-1])]
    # an end on another line's edge (a T whose shared vertex was not kept) becomes a vertex of it
    for rid, e, nid in ends:
        p = net.xy[nid]
        for rid2 in sorted(net.vector):
            if rid2 == rid or nid in net.roads[rid2]:
                continue
            ids2 = net.roads[rid2]
            P2 = np.asarray([net.xy[i] for i in ids2])
            S2 = np.c_[P2[:-1], P2[1:]]
            dd = _point_segment_distance(p[None], S2)[0]
            k = int(np.argmin(dd))
            if dd[k] <= 0.5:
                ids2.insert(k + 1, nid)
                degree[nid] = degree.get(nid, 0) + 2
                break
    for nid, d in degree.items():
        if d >= 3:
            net.kind[nid] = JUNCTION
            net.tan[nid] = None
    for rid, e, _nid in ends:  # trusted: a vector line is never extended or bent at its ends
        net.closed.add((rid, e))


def trim_near(segments: np.ndarray, priority: np.ndarray, dist_px: float, min_len_px: float) -> np.ndarray:
    """Parts of ``segments (N, 4)`` farther than ``dist_px`` from every ``priority`` segment
    (the trusted vector roads), each at least ``min_len_px`` long: a detected road running
    along a vector road is a duplicate, and only what the vectors lack is kept."""
    S = np.asarray(segments, float).reshape(-1, 4)
    Pr = np.asarray(priority, float).reshape(-1, 4)
    if len(S) == 0 or len(Pr) == 0:
        return S
    out = []
    for s in S:
        L = float(np.hypot(s[2] - s[0], s[3] - s[1]))
        n = max(2, int(math.ceil(L)) + 1)
        t = np.linspace(0, 1, n)
        P = s[:2] * (1 - t[:, None]) + s[2:] * t[:, None]
        far = _point_segment_distance(P, Pr).min(axis=1) > dist_px
        if far.all():
            out.append(s)
            continue
        # runs of far samples
        d = np.diff(np.r_[0, far.astype(np.int8), 0])
        for a, b in zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1) - 1):
            if (t[b] - t[a]) * L >= min_len_px:
                out.append(np.r_[P[a], P[b]])
    return np.asarray(out, float).reshape(-1, 4)


def merge_network(segments: np.ndarray, params: RoadParams, pixel_size: float,
                  user_polylines: list[np.ndarray] | None = None,
                  vector_polylines: list[np.ndarray] | None = None,
                  vector_rows: list[int] | None = None) -> tuple[_Net, dict]:
    """Merge clustered segments into a road network (Alg. 1 lines 8-12).

    Every open end casts a ray of length ``ray_length_m`` along its outward direction and
    the nearest of these events is applied, until no end can merge any more:

    * the ray crosses another road away from that road's ends (or the end already lies on
      it): the end is extended to the crossing, which becomes a **Junction** node shared by
      both roads;
    * the ray meets another road's end (their rays cross within the ray length, or the ends
      face each other within ``ray_cone_deg``): if the two end directions differ by at most
      ``merge_angle_deg`` the two straight runs are merged into one PCA line (**Linear**
      nodes); otherwise a centripetal Catmull-Rom transition joins them (**Curvy** nodes,
      tangents from the spline derivative).

    ``vector_polylines`` (trusted road vectors, issue 21) enter as fixed roads
    (:func:`_add_vector_roads`): detected roads join them by the same junction and merge
    events, and a Linear merge with a vector road moves only the detected nodes.

    Returns the network and counts of each event.
    """
    R = params.ray_length_m / pixel_size
    end_tol = params.junction_end_m / pixel_size
    cone = math.radians(params.ray_cone_deg)
    merge_tol = math.radians(params.merge_angle_deg)
    step = params.curve_step_m / pixel_size
    net = _Net()
    for s in np.asarray(segments, float).reshape(-1, 4):
        d = s[2:] - s[:2]
        if np.hypot(*d) < 1e-6:
            continue
        t = d / np.hypot(*d)
        net.add_road([net.add_node(s[:2], LINEAR, t), net.add_node(s[2:], LINEAR, t)])
    for pl in user_polylines or []:
        ids = [net.add_node(p, LINEAR) for p in pl]
        net.user.add(net.add_road(ids))
    if vector_polylines:
        _add_vector_roads(net, vector_polylines, list(vector_rows if vector_rows is not None
                                                      else range(len(vector_polylines))),
                          math.radians(params.merge_angle_deg))
    stats = {"junctions": 0, "linear_merges": 0, "curvy_merges": 0, "iterations": 0}
    for _it in range(params.max_iterations):
        stats["iterations"] = _it + 1
        actions = _candidate_actions(net, R, end_tol, cone, math.radians(params.max_turn_deg))
        if not actions:
            break
        touched: set[int] = set()
        applied = 0
        for dist_, act in sorted(actions, key=lambda x: (x[0], x[1][1], x[1][2])):
            involved = {act[1], act[3]}
            if involved & touched or any(r not in net.roads for r in involved):
                continue
            touched |= involved
            if act[0] == "junction":
                _, rid, e, ob, k, hit = act
                jn = net.add_node(hit, JUNCTION, None)
                ids_b = net.roads[ob]
                a_, b_ = net.xy[ids_b[k]], net.xy[ids_b[k + 1]]
                net.tan[jn] = (b_ - a_) / max(np.hypot(*(b_ - a_)), 1e-9)
                ids_b.insert(k + 1, jn)
                ids = net.roads[rid]
                if e == 0:
                    ids.insert(0, jn)
                else:
                    ids.append(jn)
                net.closed.add((rid, e))
                stats["junctions"] += 1
            else:
                _, rid, e, rid2, e2 = act
                new_rid = _join_ends(net, rid, e, rid2, e2, merge_tol, step, stats)
                touched.add(new_rid)
            applied += 1
        if applied == 0:
            break
    stats["crossings"] = _split_crossings(net)
    stats["junctions"] += stats["crossings"]
    return net, stats


def _split_crossings(net: _Net, max_new: int = 10000) -> int:
    """Insert a shared *Junction* node where edges of two roads cross in their interiors
    (an X crossing has no segment end near it, so no ray finds it)."""
    made = 0
    while made < max_new:
        E, owner, pos = net.edges_array()
        if len(E) < 2:
            return made
        a, v = E[:, :2], E[:, 2:] - E[:, :2]
        # pairwise segment intersection parameters
        den = v[:, None, 0] * v[None, :, 1] - v[:, None, 1] * v[None, :, 0]
        w = a[None, :, :] - a[:, None, :]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (w[..., 0] * v[None, :, 1] - w[..., 1] * v[None, :, 0]) / den
            u = (w[..., 0] * v[:, None, 1] - w[..., 1] * v[:, None, 0]) / den
        eps = 1e-6
        ok = (np.abs(den) > 1e-9) & (t > eps) & (t < 1 - eps) & (u > eps) & (u < 1 - eps)
        ok &= owner[:, None] != owner[None, :]
        ij = np.argwhere(np.triu(ok, 1))
        if len(ij) == 0:
            return made
        i, j = ij[0]
        hit = a[i] + t[i, j] * v[i]
        jn = net.add_node(hit, JUNCTION, v[i] / max(np.hypot(*v[i]), 1e-9))
        ra, ka, rb, kb = int(owner[i]), int(pos[i]), int(owner[j]), int(pos[j])
        net.roads[ra].insert(ka + 1, jn)
        net.roads[rb].insert(kb + 1, jn)
        made += 1
    return made


def _candidate_actions(net: _Net, R: float, end_tol: float, cone: float, max_turn: float):
    """For every open end, its nearest merge event (junction or end-to-end), vectorised."""
    E, owner, pos = net.edges_array()
    ends = [(rid, e) for rid in sorted(net.roads) for e in (0, 1) if (rid, e) not in net.closed]
    if not ends or len(E) == 0:
        return []
    P = np.zeros((len(ends), 2))
    D = np.zeros((len(ends), 2))
    for i, (rid, e) in enumerate(ends):
        P[i], D[i] = net.end(rid, e)
    end_rid = np.asarray([r for r, _ in ends])
    a, v = E[:, :2], E[:, 2:] - E[:, :2]
    vv = np.maximum((v * v).sum(1), 1e-12)
    # end node positions of each road, for "hit near an end" tests
    first = {rid: net.xy[ids[0]] for rid, ids in net.roads.items()}
    last = {rid: net.xy[ids[-1]] for rid, ids in net.roads.items()}
    cos_cone = math.cos(cone)
    actions = []
    for i, (rid, e) in enumerate(ends):
        p, d = P[i], D[i]
        best = None
        # (a) ray hits another road (or the end lies on it)
        t, s = _ray_hits(p, d, E, R)
        ss = np.clip(((p - a) * v).sum(1) / vv, 0, 1)
        dist = np.hypot(*(a + ss[:, None] * v - p).T)
        snap = dist <= max(1.0, 0.5 * end_tol)
        other = owner != rid
        cost = np.where(other & snap, dist, np.where(other, t, np.inf))
        k = int(np.argmin(cost)) if len(cost) else -1
        if k >= 0 and np.isfinite(cost[k]):
            hit = (a[k] + ss[k] * v[k]) if snap[k] else p + t[k] * d
            ob = int(owner[k])
            if np.hypot(*(hit - first[ob])) <= end_tol and (ob, 0) not in net.closed:
                best = (float(cost[k]), ("end", rid, e, ob, 0))
            elif np.hypot(*(hit - last[ob])) <= end_tol and (ob, 1) not in net.closed:
                best = (float(cost[k]), ("end", rid, e, ob, 1))
            elif (np.hypot(*(hit - first[ob])) > 1e-6 and np.hypot(*(hit - last[ob])) > 1e-6):
                best = (float(cost[k]), ("junction", rid, e, ob, int(pos[k]), hit))
        # (b) another road's end in reach whose ray meets this one (or that faces it)
        G = P - p
        gd = np.hypot(G[:, 0], G[:, 1])
        ok = (end_rid != rid) & (gd <= R)
        if best is not None:
            ok &= gd < best[0]
        if ok.any():
            idx = np.flatnonzero(ok)
            g = G[idx] / np.maximum(gd[idx, None], 1e-9)
            facing = ((g @ d) >= cos_cone) & ((-(g * D[idx]).sum(1)) >= cos_cone)
            den = d[0] * D[idx, 1] - d[1] * D[idx, 0]
            with np.errstate(divide="ignore", invalid="ignore"):
                tt = (G[idx, 0] * D[idx, 1] - G[idx, 1] * D[idx, 0]) / den
                uu = (G[idx, 0] * d[1] - G[idx, 1] * d[0]) / den
            crossing = (np.abs(den) > 1e-9) & (tt > 0) & (tt <= R) & (uu > 0) & (uu <= R)
            turn_ok = (-(D[idx] @ d)) >= math.cos(max_turn)
            good = ((facing | crossing) & turn_ok) | (gd[idx] < 1e-6)
            if good.any():
                j = idx[good][np.argmin(gd[idx][good])]
                best = (float(gd[j]), ("end", rid, e, int(end_rid[j]), ends[j][1]))
        if best is not None:
            actions.append(best)
    return actions


def _straight_run(net: _Net, ids: list[int], tol_px: float = 1.5) -> list[int]:
    """Trailing nodes of ``ids`` (ending at ids[-1]) that lie on the last edge's line."""
    run = [ids[-1], ids[-2]]
    a, b = net.xy[ids[-1]], net.xy[ids[-2]]
    d = (b - a) / max(np.hypot(*(b - a)), 1e-9)
    n = np.array([-d[1], d[0]])
    for i in reversed(ids[:-2]):
        if net.kind[i] == CURVY or abs((net.xy[i] - a) @ n) > tol_px:
            break
        run.append(i)
    return run


def _join_ends(net: _Net, rid: int, e: int, rid2: int, e2: int, merge_tol: float, step: float, stats: dict):
    """Merge road ``rid`` (at end e) with road ``rid2`` (at end e2): PCA line or Catmull-Rom."""
    A = list(net.roads[rid]) if e == 1 else list(reversed(net.roads[rid]))
    B = list(net.roads[rid2]) if e2 == 0 else list(reversed(net.roads[rid2]))
    _, da = net.end(rid, e)
    _, db = net.end(rid2, e2)
    # direction difference between the two end segments, as lines
    diff = math.acos(np.clip(abs(float(da @ (-db))), 0, 1))
    same_sense = float(da @ (-db)) > 0
    p, q = net.xy[A[-1]], net.xy[B[0]]
    gap = float(np.hypot(*(q - p)))
    if diff <= merge_tol and same_sense:
        run = _straight_run(net, A) + _straight_run(net, list(reversed(B)))
        _pca_straighten(net, list(dict.fromkeys(run)))
        mid = []
        stats["linear_merges"] += 1
    else:
        p0 = net.xy[A[-2]]
        p3 = net.xy[B[1]]
        n = max(3, int(math.ceil(gap / step)) + 1)
        pts, tans = catmull_rom_centripetal(p0, p, q, p3, n)
        net.kind[A[-1]] = CURVY if net.kind[A[-1]] == LINEAR else net.kind[A[-1]]
        net.tan[A[-1]] = tans[0]
        net.kind[B[0]] = CURVY if net.kind[B[0]] == LINEAR else net.kind[B[0]]
        net.tan[B[0]] = tans[-1]
        mid = [net.add_node(pt, CURVY, tg) for pt, tg in zip(pts[1:-1], tans[1:-1])]
        stats["curvy_merges"] += 1
    if gap < 1e-6:  # coincident ends: drop the duplicate node
        B = B[1:]
    new_ids = A + mid + B
    user = rid in net.user or rid2 in net.user
    vec = rid in net.vector or rid2 in net.vector
    attr = net.attrs.get(rid, net.attrs.get(rid2))
    # other-end closure flags carry over
    a_other_closed = (rid, 1 - e) in net.closed
    b_other_closed = (rid2, 1 - e2) in net.closed
    for key in [(rid, 0), (rid, 1), (rid2, 0), (rid2, 1)]:
        net.closed.discard(key)
    del net.roads[rid]
    del net.roads[rid2]
    net.user.discard(rid)
    net.user.discard(rid2)
    net.vector.discard(rid)
    net.vector.discard(rid2)
    net.attrs.pop(rid, None)
    net.attrs.pop(rid2, None)
    nid = net.add_road(new_ids)
    if user:
        net.user.add(nid)
    if vec:
        net.vector.add(nid)
    if attr is not None:
        net.attrs[nid] = attr
    if a_other_closed:
        net.closed.add((nid, 0))
    if b_other_closed:
        net.closed.add((nid, 1))
    return nid


# ============================================================================ output


def _node_tangents(net: _Net) -> dict[int, np.ndarray]:
    tans: dict[int, np.ndarray] = {}
    for ids in net.roads.values():
        P = np.asarray([net.xy[i] for i in ids])
        for k, i in enumerate(ids):
            if net.tan[i] is not None and net.kind[i] in (CURVY, JUNCTION):
                tans.setdefault(i, net.tan[i])
                continue
            a = P[max(0, k - 1)]
            b = P[min(len(P) - 1, k + 1)]
            d = b - a
            nn_ = np.hypot(*d)
            if nn_ > 1e-9:
                tans.setdefault(i, d / nn_)
    return tans


def _polyline_frames(polyline: np.ndarray, step_px: float):
    """Samples every ``step_px`` along a pixel polyline: columns, rows and unit normals
    ``(c, r, nrm)``; ``None`` for a polyline shorter than 2 px."""
    P = np.asarray(polyline, float)
    seg = np.hypot(*np.diff(P, axis=0).T)
    if len(P) < 2 or seg.sum() < 2:
        return None
    s = np.r_[0, np.cumsum(seg)]
    t = np.arange(0.0, s[-1], step_px)
    c = np.interp(t, s, P[:, 0])
    r = np.interp(t, s, P[:, 1])
    k = np.clip(np.searchsorted(s, t, side="right") - 1, 0, len(seg) - 1)
    d = (P[k + 1] - P[k]) / np.maximum(seg[k, None], 1e-9)
    return c, r, np.c_[-d[:, 1], d[:, 0]]


def profile_road_width(cues: list[np.ndarray], polyline: np.ndarray, lo_px: float, hi_px: float,
                       flank_px: float, step_px: float = 0.5) -> float | None:
    """Road width (px) from the cross-section of the image along a road centre line.

    Profiles of each cue image perpendicular to the polyline (every 2 px along it) are
    median-averaged; for each candidate width ``w`` the contrast of the centre interval
    ``|o| <= w/2`` against the two flanks ``w/2 < |o| <= w/2 + flank`` is
    ``min(C - F_l, C - F_r) / (std_C + 2)``, which is largest when ``w`` matches the
    road's width (narrower: the flanks are still road; wider: the centre mixes in verge).
    Returns ``None`` when no width gives a positive contrast.
    """
    frames = _polyline_frames(polyline, 2.0)
    if frames is None:
        return None
    c, r, nrm = frames
    R_ = hi_px / 2 + flank_px + 1
    off = np.arange(-R_, R_ + 1e-9, step_px)
    X = (c[:, None] + off[None, :] * nrm[:, 0:1]).astype(np.float32)
    Y = (r[:, None] + off[None, :] * nrm[:, 1:2]).astype(np.float32)
    best_w, best_v = None, 0.0
    profs = [np.median(cv2.remap(cue, X, Y, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE), axis=0)
             for cue in cues]
    for w in np.arange(lo_px, hi_px + 1e-9, step_px):
        cen = np.abs(off) <= w / 2
        lft = (off < -w / 2) & (off >= -w / 2 - flank_px)
        rgt = (off > w / 2) & (off <= w / 2 + flank_px)
        for prof in profs:
            v = min(prof[cen].mean() - prof[lft].mean(), prof[cen].mean() - prof[rgt].mean())
            v /= prof[cen].std() + 2.0  # a homogeneous centre: widths beyond the road mix in verge
            if v > best_v:
                best_v, best_w = v, float(w)
    return best_w


def _road_width_px(net: _Net, ids: list[int], dist_hint: np.ndarray | None, default_px: float,
                   lo: float, hi: float) -> float:
    if dist_hint is None:
        return default_px
    P = np.asarray([net.xy[i] for i in ids])
    seg = np.hypot(*np.diff(P, axis=0).T)
    n = max(2, int(seg.sum()) + 1)
    s = np.r_[0, np.cumsum(seg)]
    t = np.linspace(0, s[-1], n)
    c = np.interp(t, s, P[:, 0]).round().astype(int)
    r = np.interp(t, s, P[:, 1]).round().astype(int)
    H, W = dist_hint.shape
    ok = (c >= 0) & (c < W) & (r >= 0) & (r < H)
    v = dist_hint[r[ok], c[ok]]
    v = v[v > 0]
    if v.size < max(3, 0.3 * n):
        return default_px
    # the distance transform counts the centre pixel itself: a w px wide strip peaks at (w + 1) / 2
    return float(np.clip(2.0 * np.median(v) - 1.0, lo, hi))


def network_to_geodataframes(net: _Net, transform: Affine, crs, widths_m: dict[int, float],
                             road_attrs: dict[int, dict] | None = None):
    """Nodes and edges GeoDataFrames (CRS coordinates) of a merged network.

    Nodes: ``node_id, type, tangent_x, tangent_y, geometry`` (tangents are unit vectors in
    CRS axes).  Edges: one per consecutive node pair of each road: ``edge_id, u, v,
    road_id, width_m, source (vector | detected | user), surface (paved | gravel | earth),
    surface_source (tag | image), geometry``.
    """
    road_attrs = road_attrs or {}
    used = sorted({i for ids in net.roads.values() for i in ids})
    remap = {old: new for new, old in enumerate(used)}
    tans = _node_tangents(net)
    P = np.asarray([net.xy[i] for i in used], float).reshape(-1, 2)
    xs, ys = pixel_to_world(transform, P[:, 0], P[:, 1], centre=True)
    tx, ty = [], []
    for i in used:
        t = tans.get(i, np.array([1.0, 0.0]))
        wx = transform.a * t[0] + transform.b * t[1]
        wy = transform.d * t[0] + transform.e * t[1]
        nrm = math.hypot(wx, wy) or 1.0
        tx.append(wx / nrm)
        ty.append(wy / nrm)
    nodes = gpd.GeoDataFrame(
        {"node_id": np.arange(len(used), dtype=np.int64), "type": [net.kind[i] for i in used],
         "tangent_x": np.asarray(tx, float), "tangent_y": np.asarray(ty, float)},
        geometry=[Point(x, y) for x, y in zip(xs, ys)], crs=crs)
    rows = []
    for road_no, (rid, ids) in enumerate(sorted(net.roads.items())):
        for u, v in zip(ids[:-1], ids[1:]):
            if u == v:
                continue
            at = road_attrs.get(rid, {})
            rows.append((remap[u], remap[v], road_no, widths_m.get(rid, 5.0),
                         LineString([(xs[remap[u]], ys[remap[u]]), (xs[remap[v]], ys[remap[v]])]),
                         at.get("source", "detected"), at.get("surface", "gravel"), at.get("surface_source", "image")))
    edges = gpd.GeoDataFrame(
        {"edge_id": np.arange(len(rows), dtype=np.int64),
         "u": np.asarray([r[0] for r in rows], np.int64), "v": np.asarray([r[1] for r in rows], np.int64),
         "road_id": np.asarray([r[2] for r in rows], np.int64),
         "width_m": np.asarray([r[3] for r in rows], float),
         "source": pd.Series([r[5] for r in rows], dtype="object"),
         "surface": pd.Series([r[6] for r in rows], dtype="object"),
         "surface_source": pd.Series([r[7] for r in rows], dtype="object")},
        geometry=gpd.GeoSeries([r[4] for r in rows], crs=crs), crs=crs)
    return nodes, edges


def to_networkx(nodes: gpd.GeoDataFrame, edges: gpd.GeoDataFrame):
    """Load a road graph (nodes / edges GeoDataFrames) into an undirected ``networkx.Graph``.

    Node attributes: ``type, tangent (tx, ty), x, y``; edge attributes: ``edge_id, road_id,
    width_m, length`` (CRS units) and ``geometry``.

    Raises
    ------
    InputError
        If an edge refers to a node id that is not in ``nodes``.
    """
    import networkx as nx

    for col in ("node_id", "type", "tangent_x", "tangent_y"):
        if col not in nodes.columns:
            raise InputError("road_nodes", f"missing column {col!r}")
    for col in ("u", "v", "width_m"):
        if col not in edges.columns:
            raise InputError("road_edges", f"missing column {col!r}")
    G = nx.Graph()
    for row in nodes.itertuples(index=False):
        G.add_node(int(row.node_id), type=row.type, tangent=(float(row.tangent_x), float(row.tangent_y)),
                   x=float(row.geometry.x), y=float(row.geometry.y))
    known = set(G.nodes)
    for row in edges.itertuples(index=False):
        if int(row.u) not in known or int(row.v) not in known:
            raise InputError("road_edges", f"edge {getattr(row, 'edge_id', '?')} refers to a missing node")
        G.add_edge(int(row.u), int(row.v), edge_id=int(getattr(row, "edge_id", -1)),
                   road_id=int(getattr(row, "road_id", -1)), width_m=float(row.width_m),
                   length=float(row.geometry.length), geometry=row.geometry)
    return G


# ============================================================================ driver


def _empty_network(crs):
    nodes = gpd.GeoDataFrame({"node_id": pd.Series(dtype="int64"), "type": pd.Series(dtype="object"),
                              "tangent_x": pd.Series(dtype="float64"), "tangent_y": pd.Series(dtype="float64")},
                             geometry=gpd.GeoSeries([], crs=crs), crs=crs)
    edges = gpd.GeoDataFrame({"edge_id": pd.Series(dtype="int64"), "u": pd.Series(dtype="int64"),
                              "v": pd.Series(dtype="int64"), "road_id": pd.Series(dtype="int64"),
                              "width_m": pd.Series(dtype="float64"), "source": pd.Series(dtype="object"),
                              "surface": pd.Series(dtype="object"), "surface_source": pd.Series(dtype="object")},
                             geometry=gpd.GeoSeries([], crs=crs), crs=crs)
    return nodes, edges


def _user_polylines_px(hint_polylines, transform: Affine, shape, name="road hints", widths=None):
    """CRS polylines -> pixel (col, row index) polylines clipped to the image, the width of
    each part's hint (or None) and warnings."""
    from shapely.geometry import box as _box

    H, W = shape
    out, out_w, warnings = [], [], []
    if hint_polylines is None:
        return out, out_w, warnings
    if isinstance(hint_polylines, gpd.GeoDataFrame):
        geoms = list(hint_polylines.geometry)
    else:
        geoms = list(hint_polylines)
    frame = _box(-0.5, -0.5, W - 0.5, H - 0.5)
    if widths is not None and len(widths) != len(geoms):
        raise InputError(name, f"{len(widths)} widths given for {len(geoms)} hint polylines")
    for k, g in enumerate(geoms):
        if isinstance(g, (LineString,)):
            coords = np.asarray(g.coords, float)
        else:
            try:
                coords = np.asarray(getattr(g, "coords", g), float)
            except (TypeError, ValueError) as e:
                raise InputError(name, f"hint {k}: not a polyline ({e})") from e
        if coords.ndim != 2 or coords.shape[1] < 2 or len(coords) < 2:
            raise InputError(name, f"hint {k}: a polyline needs at least 2 (x, y) points, got shape {coords.shape}")
        if not np.isfinite(coords[:, :2]).all():
            raise InputError(name, f"hint {k}: non-finite coordinates")
        cols, rows = world_to_pixel(transform, coords[:, 0], coords[:, 1])
        px = np.c_[cols - 0.5, rows - 0.5]
        if np.hypot(*np.diff(px, axis=0).T).sum() < 1e-6:
            raise InputError(name, f"hint {k}: zero-length polyline")
        clipped = LineString(px).intersection(frame)
        if clipped.is_empty:
            warnings.append(f"hint {k} lies outside the tile and was ignored")
            continue
        parts = list(getattr(clipped, "geoms", [clipped]))
        for part in parts:
            if isinstance(part, LineString) and part.length > 1e-6:
                out.append(np.asarray(part.coords, float))
                out_w.append(None if widths is None else float(widths[k]))
    return out, out_w, warnings


def _vector_polylines_px(vectors, transform: Affine, shape):
    """Vector road lines (CRS) -> pixel polylines clipped to the image and their table rows."""
    from shapely.geometry import box as _box

    H, W = shape
    frame = _box(-0.5, -0.5, W - 0.5, H - 0.5)
    out, rows = [], []
    if vectors is None or len(vectors) == 0:
        return out, rows
    import shapely

    for k, g0 in enumerate(vectors.geometry):
        for g in ([] if g0 is None or g0.is_empty else shapely.get_parts(g0)):
            if g.geom_type != "LineString":
                continue
            c = np.asarray(g.coords, float)[:, :2]
            if len(c) < 2 or not np.isfinite(c).all():
                continue
            _vector_part_px(c, k, transform, frame, out, rows)
    return out, rows


def _vector_part_px(c, k, transform, frame, out, rows):
    """One CRS line part ``c (N, 2)`` of table row ``k`` -> pixel polylines inside ``frame``."""
    cols, rws = world_to_pixel(transform, c[:, 0], c[:, 1])
    line = LineString(np.c_[cols - 0.5, rws - 0.5])
    clipped = line if frame.contains(line) else line.intersection(frame)
    if clipped.is_empty:
        return
    for part in getattr(clipped, "geoms", [clipped]):
        if isinstance(part, LineString) and part.length > 0.5:
            out.append(np.asarray(part.coords, float))
            rows.append(k)


# ============================================================================ surface (issue 21)

SURFACES = ("paved", "gravel", "earth")


def colour_cast(lab: np.ndarray, valid: np.ndarray | None = None, share: float = 0.05) -> tuple[float, float]:
    """The scene's colour cast as CIELAB (a*, b*): the median of its ``share`` least saturated
    pixels (roads, roofs, concrete and shadows are near-neutral; a hazy or warm-balanced
    image shifts them all).  :func:`surface_features` measures chroma relative to it."""
    a = lab[..., 1].astype(np.float32) - 128.0
    b = lab[..., 2].astype(np.float32) - 128.0
    if valid is not None and valid.any():
        a, b = a[valid], b[valid]
    a, b = a.ravel(), b.ravel()
    if a.size == 0:
        return 0.0, 0.0
    c = np.hypot(a, b)
    k = max(1, int(share * c.size))
    idx = np.argpartition(c, k - 1)[:k]
    return float(np.median(a[idx])), float(np.median(b[idx]))


def surface_features(lab: np.ndarray, polyline_px: np.ndarray, width_px: float,
                     cast: tuple[float, float] = (0.0, 0.0)) -> dict | None:
    """Colour and texture of the road surface along a centre line.

    ``lab`` is the OpenCV CIELAB image (uint8 scaling: L*255/100, a+128, b+128); samples every
    pixel along the line over the central 60 % of the road width (at least the centre
    line).  Returns ``lightness`` (mean L*, 0-100), ``chroma`` (CIELAB chroma of the median
    a*, b*, relative to the scene's ``cast``: :func:`colour_cast`), ``redness`` (median a*),
    ``yellowness`` (median b*, both relative to the cast), ``texture`` (robust std,
    1.4826 x MAD, of L* after removing the cross-road median profile: potholes, mottling,
    loose surface; tree shadows and crossing roads are a minority of samples) and ``n``;
    ``None`` when fewer than 8 samples lie in the image.
    """
    frames = _polyline_frames(polyline_px, 1.0)
    if frames is None:
        return None
    c, r, nrm = frames
    half = max(0.0, 0.3 * float(width_px))
    off = np.arange(-half, half + 1e-9, 1.0) if half >= 1.0 else np.zeros(1)
    X = c[:, None] + off[None, :] * nrm[:, 0:1]
    Y = r[:, None] + off[None, :] * nrm[:, 1:2]
    H, W = lab.shape[:2]
    ok = ((X >= 0) & (X <= W - 1) & (Y >= 0) & (Y <= H - 1)).all(axis=1)
    if ok.sum() < 8:
        return None
    X, Y = X[ok].astype(np.float32), Y[ok].astype(np.float32)
    ch = [cv2.remap(np.ascontiguousarray(lab[..., i]).astype(np.float32), X, Y, cv2.INTER_LINEAR) for i in range(3)]
    L = ch[0] * (100.0 / 255.0)
    a = float(np.median(ch[1])) - 128.0 - float(cast[0])
    b = float(np.median(ch[2])) - 128.0 - float(cast[1])
    res = L - np.median(L, axis=0, keepdims=True)
    tex = float(1.4826 * np.median(np.abs(res - np.median(res))))  # robust: tree shadows, crossings
    return {"lightness": float(L.mean()), "chroma": float(math.hypot(a, b)), "redness": a, "yellowness": b,
            "texture": tex, "n": int(L.size)}


def classify_surface(f: dict | None, params: RoadParams | None = None) -> str:
    """Surface class of a road from :func:`surface_features` (simple, documented rules).

    * **paved** (asphalt, concrete seal): grey and smooth: chroma <= ``surface_paved_max_chroma``,
      L* <= ``surface_paved_max_lightness`` and texture <= ``surface_paved_max_texture``;
    * **earth** (dirt / farm tracks): brown: chroma >= ``surface_earth_min_chroma``, or rough
      and brownish: texture >= ``surface_earth_min_texture`` with chroma >= 0.7 x that;
    * **gravel**: the rest (light, slightly warm grey-beige, fairly even).

    Tuned on the synthetic farms' truth (``benchmarks/environment.py``:
    ``road_surface_accuracy``) and checked by eye on the shared DeepGlobe / NAIP scenes; no
    features means ``gravel`` (the commonest rural surface).
    """
    p = params or RoadParams()
    if f is None:
        return "gravel"
    if (f["chroma"] <= p.surface_paved_max_chroma and f["lightness"] <= p.surface_paved_max_lightness
            and f["texture"] <= p.surface_paved_max_texture):
        return "paved"
    if f["chroma"] >= p.surface_earth_min_chroma or (f["texture"] >= p.surface_earth_min_texture
                                                     and f["chroma"] >= 0.7 * p.surface_earth_min_chroma):
        return "earth"
    return "gravel"


def extract_road_network(ctx: TileContext, background: np.ndarray, *, params: RoadParams | None = None,
                         hint_polylines=None, hint_widths: Sequence[float] | None = None,
                         hint_model=None, vector_roads: gpd.GeoDataFrame | None = None) -> RoadNetwork:
    """Road network of one tile (section 6.2, Algorithm 1).

    Parameters
    ----------
    ctx : TileContext
        The tile: ``rgb`` (uint8 (H, W, 3), tile+halo; required), ``pixel_size`` (metres per
        pixel of ``rgb``), ``transform`` and ``crs`` of ``rgb`` (outputs are in CRS
        coordinates) and ``valid`` (roads are searched only there; None: everywhere).
        The whole tile+halo network is returned: cut it to the core with :func:`keep_in_bounds`.
    background : ndarray bool (H, W)
        Background mask (neither field nor tree); roads are searched only here.
    params : RoadParams
    hint_polylines : GeoDataFrame / list of LineString or (N, 2) arrays in CRS coords, optional
        User-drawn road hints (interactive editing).  Hints outside the tile are ignored with
        a warning in ``info['warnings']``.
    hint_widths : sequence of float, optional
        Road width (m) of each hint polyline (default ``hint_polyline_width_m``).
    hint_model : torch module, optional
        A loaded :class:`DeepLabV3Plus`; else ``params.hint_model_path`` is loaded when set;
        else the classical detector is used.
    vector_roads : GeoDataFrame, optional
        Trusted road centre lines in ``crs`` (:func:`farm_pipeline.io.vectors.read_road_vectors`:
        ``width_m``, ``surface``, ``highway``).  They enter the merge as fixed roads; detected
        roads fill only what they lack (parts within ``vector_dedup_m`` of a vector road are
        duplicates and dropped) and join them by Algorithm 1's junction and merge events.

    Returns
    -------
    RoadNetwork

    Raises
    ------
    InputError
        Malformed arrays or hint polylines.
    """
    t_start = time.perf_counter()
    params = params or RoadParams()
    rgb = check_rgb(ctx.image())
    pixel_size, transform, crs, valid = ctx.pixel_size, ctx.transform, ctx.crs, ctx.valid
    check_pixel_size(pixel_size)
    bg = np.asarray(background)
    if bg.shape != rgb.shape[:2]:
        raise InputError("background mask", f"shape {bg.shape} does not match the image {rgb.shape[:2]}")
    bg = bg.astype(bool)
    if valid is not None:
        v = np.asarray(valid)
        if v.shape != bg.shape:
            raise InputError("valid", f"shape {v.shape} does not match the image {rgb.shape[:2]}")
        bg &= v.astype(bool)
    info: dict = {"warnings": [], "background_share": float(bg.mean()) if bg.size else 0.0}
    img, bgw, wtf, wpx = _working_image(rgb, bg, pixel_size, transform, params)
    info["work_pixel_m"] = float(wpx)
    user_px, user_w, warns = _user_polylines_px(hint_polylines, wtf, bgw.shape, widths=hint_widths)
    info["warnings"].extend(warns)
    info["user_hints"] = len(user_px)
    if (vector_roads is not None and len(vector_roads) and crs is not None
            and getattr(vector_roads, "crs", None) is not None and vector_roads.crs != crs):
        vector_roads = vector_roads.to_crs(crs)  # read_road_vectors already did; a caller's own table
    vec_px, vec_rows = _vector_polylines_px(vector_roads, wtf, bgw.shape)
    vec_segs = np.asarray([np.r_[a, b] for pl in vec_px for a, b in zip(pl[:-1], pl[1:])], float).reshape(-1, 4)
    info["vector_roads"] = len(vec_px)
    crs_out = crs
    if not bgw.any() and not user_px and not vec_px:
        info["warnings"].append("no background pixels: no roads searched")
        nodes, edges = _empty_network(crs_out)
        info.update(seconds=time.perf_counter() - t_start, roads=0)
        return RoadNetwork(nodes, edges, np.zeros(bgw.shape, bool), wtf, info)

    t0 = time.perf_counter()
    hint, hint_detected, strength, traced = _road_hints(img, bgw, wpx, params, hint_model, user_px, user_w, info)
    info["hint_seconds"] = time.perf_counter() - t0
    info["hint_share"] = float(hint.mean())

    t0 = time.perf_counter()
    segs, n_strands, zone, ridge_img, relaxed, field = _segments_near_hints(
        hint, hint_detected, strength, bgw, wpx, params, learned=info["hint_source"] == "deeplabv3plus",
        traced=traced)
    info.update(strands=int(n_strands), segments=int(len(segs)), segment_seconds=time.perf_counter() - t0)

    t0 = time.perf_counter()
    user_segs = np.asarray([np.r_[a, b] for pl in user_px for a, b in zip(pl[:-1], pl[1:])], float).reshape(-1, 4)
    clusters, n_before = _supported_clusters(segs, zone, wpx, params, user_segs, vec_segs)
    info.update(clusters=int(len(clusters)), duplicates_removed=int(n_before - len(clusters)),
                cluster_seconds=time.perf_counter() - t0)

    t0 = time.perf_counter()
    net, stats = _merge_roads(clusters, params, wpx, user_px, user_segs, vec_px, vec_rows, vec_segs,
                              ridge_img, relaxed, field, info)
    info.update(stats)
    info["merge_seconds"] = time.perf_counter() - t0

    lab = cv2.cvtColor(np.ascontiguousarray(img), cv2.COLOR_RGB2LAB).astype(np.float32)
    widths = _road_widths(net, hint if relaxed is None else hint | relaxed, lab, wpx, params, vector_roads)
    road_attrs = _road_attributes(net, img, lab, bgw, valid, widths, wpx, params, vector_roads, info)
    # remap road ids in output order
    ordered = {rid: widths[rid] for rid in sorted(net.roads)}
    if not net.roads:
        nodes, edges = _empty_network(crs_out)
    else:
        nodes, edges = network_to_geodataframes(net, wtf, crs_out, ordered, road_attrs)
    info["roads"] = len(net.roads)
    info["nodes"] = int(len(nodes))
    info["edges"] = int(len(edges))
    info["node_types"] = {k: int((nodes["type"] == k).sum()) for k in NODE_TYPES} if len(nodes) else {}
    info["seconds"] = time.perf_counter() - t_start
    return RoadNetwork(nodes, edges, hint, wtf, info)


def _working_image(rgb, bg, pixel_size, transform, params: RoadParams):
    """The image and background mask at the road stage's working resolution (and its transform
    and pixel size): roads are searched at ``params.work_pixel_m`` or the native pixel, if coarser."""
    f = min(1.0, pixel_size / params.work_pixel_m)
    H, W = bg.shape
    if f >= 1.0:
        return rgb[..., :3], bg, transform, pixel_size
    w_w, w_h = max(1, int(round(W * f))), max(1, int(round(H * f)))
    img = cv2.resize(rgb[..., :3], (w_w, w_h), interpolation=cv2.INTER_AREA)
    bgw = cv2.resize(bg.astype(np.uint8), (w_w, w_h), interpolation=cv2.INTER_NEAREST).astype(bool)
    return img, bgw, transform * Affine.scale(W / w_w, H / w_h), pixel_size * W / w_w


def _road_hints(img, bgw, wpx, params: RoadParams, hint_model, user_px, user_w, info: dict):
    """Algorithm 1 line 7: the road hint mask (learned or classical), plus the user's polylines.

    Returns the hint mask, the detected part of it alone (user polylines become roads directly,
    not via their skeleton) and the road-likeness image the hints were thresholded from."""
    if hint_model is None and params.hint_model_path:
        hint_model = load_road_model(params.hint_model_path, params.hint_model_backbone)
    if hint_model is not None:
        prob = predict_road_probability(hint_model, img)
        strength = np.where(bgw, prob, 0).astype(np.float32)
        hint = hint_mask_from_strength(strength, params.hint_model_threshold, wpx, params.hint_min_length_m, bgw)
        info["hint_source"] = "deeplabv3plus"
    else:
        strength, _ = classical_road_hints(img, bgw, wpx, params)
        hint = hint_mask_from_strength(strength, params.hint_threshold, wpx, params.hint_min_length_m, bgw,
                                       low_threshold=params.hint_low_threshold)
        info["hint_source"] = "classical"
    hint_detected = hint.copy()
    hint, paths = complete_hints(hint, strength, bgw, wpx, params, info,
                                 scale=params.hint_model_threshold if hint_model is not None else None)
    for pl, wm in zip(user_px, user_w):
        hint |= _rasterise_polylines(bgw.shape, [pl], (wm or params.hint_polyline_width_m) / wpx)
    return hint, hint_detected, strength, paths


def _segments_near_hints(hint, hint_detected, strength, bgw, wpx, params: RoadParams, learned: bool,
                         traced: list | None = None):
    """Algorithm 1 lines 1 and 8: potential segments, traced as strands near the hints.

    The strands run on the road-likeness image (its ridge is the road centre line). Returns the
    segments, the strand count, the search zone, the ridge image, the relaxed (hysteresis) mask
    for extensions and the orientation field, which the extension step reuses."""
    from farm_pipeline.environment.trees import skeleton_polylines

    zone_r = max(1, int(round(1.0 / wpx)))
    zone = cv2.dilate(hint.astype(np.uint8), cv2.getStructuringElement(cv2.MORPH_ELLIPSE,
                                                                         (2 * zone_r + 1, 2 * zone_r + 1))).astype(bool)
    zone &= bgw | hint
    hint_lines = skeleton_polylines(hint_detected) if hint_detected.any() else []
    hint_lines += list(traced or [])  # the minimal paths that complete the hints
    ridge_scale = max(float(np.percentile(strength[zone], 99)) if zone.any() else 0.0,
                      params.hint_model_threshold if learned else params.hint_threshold)
    ridge = np.clip(strength / max(ridge_scale, 1e-6), 0, 1)
    ridge_img = (ridge * 255).astype(np.float32)
    relaxed = None
    field = None
    if params.extend_threshold is not None:
        from skimage.filters import apply_hysteresis_threshold

        relaxed = apply_hysteresis_threshold(cv2.GaussianBlur(strength, (0, 0), 1.0),
                                             min(params.extend_threshold, params.hint_low_threshold),
                                             params.hint_threshold) & (bgw | hint)
    if params.use_strands and (zone.any() or (relaxed is not None and relaxed.any())):
        field = road_orientation_field(ridge_img, zone | relaxed if relaxed is not None else zone, wpx)
    segs, n_strands = potential_segments(ridge_img, zone, wpx, params, extra_polylines=hint_lines, field=field)
    return segs, n_strands, zone, ridge_img, relaxed, field


def _supported_clusters(segs, zone, wpx, params: RoadParams, user_segs, vec_segs):
    """Algorithm 1 lines 2-6: cluster the segments (PCA per cluster), keep clusters the hints
    support, drop duplicates (user segments first; detected parts along trusted vector roads).
    Returns the clusters and their count before the duplicate removal."""
    clusters, members = cluster_segments(segs, params.cluster_angle_deg, params.cluster_distance_m / wpx,
                                         params.cluster_gap_m / wpx)
    keep = []
    for cl in clusters:
        n = max(2, int(math.ceil(np.hypot(cl[2] - cl[0], cl[3] - cl[1]))) + 1)
        t = np.linspace(0, 1, n)[:, None]
        P = np.round(cl[:2] * (1 - t) + cl[2:] * t).astype(int)
        ok = (P[:, 0] >= 0) & (P[:, 0] < zone.shape[1]) & (P[:, 1] >= 0) & (P[:, 1] < zone.shape[0])
        sup = zone[P[ok, 1], P[ok, 0]].mean() if ok.any() else 0.0
        keep.append(sup >= params.hint_support and (n - 1) * wpx >= params.min_segment_m)
    clusters = clusters[np.asarray(keep, bool)] if len(clusters) else clusters
    n_before = len(clusters)
    clusters = suppress_duplicates(clusters, params.dedup_m / wpx, priority=user_segs)
    if len(vec_segs):  # vector roads are trusted: detected parts along them are duplicates
        clusters = trim_near(clusters, vec_segs, params.vector_dedup_m / wpx, params.min_segment_m / wpx)
    return clusters, n_before


def _merge_roads(clusters, params: RoadParams, wpx, user_px, user_segs, vec_px, vec_rows, vec_segs,
                 ridge_img, relaxed, field, info: dict):
    """Algorithm 1 lines 9-12: merge the clusters into roads (with the user's and the vector
    roads), extend open road ends through weaker road-likeness (line 8, "extend search from
    hint positions"), and drop isolated short roads (both ends open, not user-drawn or vector)."""
    net, stats = merge_network(clusters, params, wpx, user_polylines=user_px, vector_polylines=vec_px,
                               vector_rows=vec_rows)
    if params.extend_threshold is not None and net.roads:
        ends = np.asarray([net.end(rid, e)[0] for rid in net.roads for e in (0, 1)
                           if (rid, e) not in net.closed]).reshape(-1, 2)
        if len(ends) and relaxed is not None and relaxed.any():
            ext, n_ext = potential_segments(ridge_img, relaxed, wpx, params, seed_points=ends, field=field)
            prio = np.concatenate([clusters.reshape(-1, 4), user_segs])
            ext = suppress_duplicates(ext, params.dedup_m / wpx, priority=prio)
            if len(vec_segs):
                ext = trim_near(ext, vec_segs, params.vector_dedup_m / wpx, params.min_segment_m / wpx)
            info["extension_segments"] = int(len(ext))
            if len(ext):
                net, stats = merge_network(np.concatenate([clusters.reshape(-1, 4), ext]), params, wpx,
                                           user_polylines=user_px, vector_polylines=vec_px, vector_rows=vec_rows)
    node_roads: dict[int, int] = {}
    for rid, ids in net.roads.items():
        for i in set(ids):
            node_roads[i] = node_roads.get(i, 0) + 1
    for rid in list(net.roads):
        ids = net.roads[rid]
        connected = any(node_roads.get(i, 0) > 1 for i in ids)
        if (not connected and rid not in net.user and rid not in net.vector
                and net.length(rid) * wpx < params.min_road_m):
            del net.roads[rid]
    return net, stats


def _road_widths(net, width_mask, lab, wpx, params: RoadParams, vector_roads) -> dict:
    """Width (m) of every road: a vector road's tag (or class); a user road's hint width,
    measured back from the hint mask's distance transform; a long detected road's colour
    cross-section profile; else the default width."""
    dist = cv2.distanceTransform(width_mask.astype(np.uint8), cv2.DIST_L2, 3) if width_mask.any() else None
    cues = [lab[..., 0], -np.hypot(lab[..., 1] - 128.0, lab[..., 2] - 128.0).astype(np.float32)]
    widths = {}
    lo, hi = params.min_width_m / wpx, params.max_width_m / wpx
    vec_width = (np.asarray(vector_roads["width_m"], float) if vector_roads is not None and len(vector_roads)
                 and "width_m" in vector_roads.columns else None)
    for rid, ids in net.roads.items():
        if rid in net.vector and vec_width is not None and np.isfinite(vec_width[net.attrs[rid]]):
            widths[rid] = float(vec_width[net.attrs[rid]])  # from the tags (or the class)
            continue
        if rid in net.user:
            wp = _road_width_px(net, ids, dist, params.default_width_m / wpx, lo, hi)
        elif net.length(rid) * wpx >= 50.0:  # long enough for a stable cross-section
            wp = profile_road_width(cues, np.asarray([net.xy[i] for i in ids]), lo, hi, 3.0 / wpx, step_px=0.5)
        else:
            wp = None
        if wp is None:
            wp = params.default_width_m / wpx
        widths[rid] = wpx * wp
    return widths


def _road_attributes(net, img, lab, bgw, valid, widths, wpx, params: RoadParams, vector_roads, info: dict) -> dict:
    """Source (vector / user / detected) and surface of every road: a vector tag where present,
    else classified from the image along the road, relative to the scene's colour cast."""
    vec_surf = (list(vector_roads["surface"]) if vector_roads is not None and len(vector_roads)
                and "surface" in vector_roads.columns else None)
    road_attrs = {}
    lab_u8 = cv2.cvtColor(np.ascontiguousarray(img), cv2.COLOR_RGB2LAB)
    valid_w = (cv2.resize(valid.astype(np.uint8), (bgw.shape[1], bgw.shape[0]), interpolation=cv2.INTER_NEAREST)
               .astype(bool) if valid is not None else None)
    cast = colour_cast(lab_u8, valid_w) if net.roads else (0.0, 0.0)
    info["colour_cast_ab"] = [round(cast[0], 3), round(cast[1], 3)]
    for rid, ids in net.roads.items():
        tag = vec_surf[net.attrs[rid]] if (vec_surf is not None and rid in net.attrs) else None
        if isinstance(tag, str) and tag in SURFACES:
            surf, ssrc = tag, "tag"
        else:
            feats = surface_features(lab, np.asarray([net.xy[i] for i in ids]), widths[rid] / wpx, cast)
            surf, ssrc = classify_surface(feats, params), "image"
        src = "vector" if rid in net.vector else ("user" if rid in net.user else "detected")
        road_attrs[rid] = {"source": src, "surface": surf, "surface_source": ssrc}
    return road_attrs


#: bump when the road algorithm changes (Dagster code_version of road_graph)
__all__ += ["preview_network", "road_mask_from_edges"]

_NODE_COLOURS = {LINEAR: (0, 220, 0), CURVY: (255, 0, 255), JUNCTION: (255, 60, 0)}


def preview_network(rgb: np.ndarray, nodes: gpd.GeoDataFrame, edges: gpd.GeoDataFrame, transform) -> np.ndarray:
    """The image with road edges (cyan) and nodes coloured by type (green Linear, magenta
    Curvy, orange Junction)."""
    out = np.ascontiguousarray(np.asarray(rgb)[..., :3].copy())
    inv = ~transform
    th = max(1, int(round(out.shape[0] / 300)))
    for g in edges.geometry:
        c = np.asarray([inv * xy for xy in g.coords])
        cv2.polylines(out, [np.round(c).astype(np.int32).reshape(-1, 1, 2)], False, (0, 255, 255), th)
    for t, g in zip(nodes["type"], nodes.geometry):
        c, r = inv * (g.x, g.y)
        cv2.circle(out, (int(c), int(r)), 2 * th, _NODE_COLOURS.get(t, (255, 255, 255)), -1)
    return out


def road_mask_from_edges(edges: gpd.GeoDataFrame | None, transform, shape, *,
                         default_width_m: float | None = None) -> np.ndarray:
    """Raster ``(H, W)`` bool of the road surfaces: each edge buffered by half its width
    (round caps, so joined edges leave no notch at a junction).

    The one road mask of the code base: the ground colour (``grass_layer``) paints it and the
    evaluation (:func:`farm_pipeline.evaluation.metrics.road_overlap`) scores it.  Edges without a
    usable ``width_m`` (column missing, NaN, <= 0) get ``default_width_m`` (default:
    :attr:`RoadParams.default_width_m`); empty geometries are skipped.
    """
    import rasterio.features

    h, w = int(shape[0]), int(shape[1])
    if edges is None or len(edges) == 0:
        return np.zeros((h, w), bool)
    dw = RoadParams().default_width_m if default_width_m is None else float(default_width_m)
    widths = (np.asarray(edges["width_m"], float) if "width_m" in edges.columns else np.full(len(edges), dw))
    widths = np.where(np.isfinite(widths) & (widths > 0), widths, dw)
    shapes = [(g.buffer(wd / 2.0, cap_style="round"), 1) for g, wd in zip(edges.geometry, widths)
              if g is not None and not g.is_empty]
    if not shapes:
        return np.zeros((h, w), bool)
    return rasterio.features.rasterize(shapes, out_shape=(h, w), transform=transform, fill=0).astype(bool)


def keep_in_bounds(nodes: gpd.GeoDataFrame, edges: gpd.GeoDataFrame, bounds):
    """Edges whose midpoint lies in ``bounds`` (x0, y0, x1, y1; the tile core, half-open) and
    the nodes they use, so neighbouring tiles do not both keep an edge at a seam."""
    if len(edges) == 0:
        return nodes.iloc[0:0].copy(), edges.copy()
    mid = edges.geometry.interpolate(0.5, normalized=True)
    keep = Bounds(*bounds).contains(mid.x.to_numpy(), mid.y.to_numpy())
    e = edges[keep].copy()
    used = set(e["u"]).union(e["v"])
    n = nodes[nodes["node_id"].isin(used)].copy()
    return n, e


__all__.append("keep_in_bounds")


# ============================================================================ hint completion


def _runs(flags: np.ndarray) -> list[tuple[int, int]]:
    """``[start, stop)`` index ranges of the True runs of a 1-D bool array."""
    f = np.r_[False, np.asarray(flags, bool), False].astype(np.int8)
    d = np.diff(f)
    return list(zip(np.flatnonzero(d == 1).tolist(), np.flatnonzero(d == -1).tolist()))


def _skeleton_ends(mask: np.ndarray, tangent_px: float):
    """Open ends of the hint mask's centre lines: ``(N, 2)`` (col, row) points, their outward unit
    tangents (from the last ``tangent_px`` of the centre line) and the component label of each."""
    from farm_pipeline.environment.trees import skeleton_polylines

    from skimage.morphology import skeletonize

    sk = skeletonize(mask)
    nb = cv2.filter2D(sk.astype(np.uint8), -1, np.ones((3, 3), np.float32), borderType=cv2.BORDER_CONSTANT)
    is_end = sk & (nb == 2)  # itself plus one neighbour
    _, lab = cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)
    pts, tans, comps = [], [], []
    k = max(2, int(round(tangent_px)))
    for pl in skeleton_polylines(mask):
        pl = np.asarray(pl, float)
        if len(pl) < 3:
            continue
        for end, back in ((pl[0], pl[min(k, len(pl) - 1)]), (pl[-1], pl[max(0, len(pl) - 1 - k)])):
            c, r = int(round(end[0])), int(round(end[1]))
            if not is_end[r, c]:
                continue
            t = end - back
            n = float(np.hypot(*t))
            if n < 1e-6:
                continue
            pts.append(end)
            tans.append(t / n)
            comps.append(int(lab[r, c]))
    return (np.asarray(pts, float).reshape(-1, 2), np.asarray(tans, float).reshape(-1, 2),
            np.asarray(comps, int), lab)


def complete_hints(hint: np.ndarray, strength: np.ndarray, mask: np.ndarray, pixel_size: float,
                   params: RoadParams | None = None, info: dict | None = None,
                   scale: float | None = None) -> tuple[np.ndarray, list]:
    """Complete the road hints by minimal paths from their open ends (Alg. 1 line 8, "extend the
    search from hint positions", across stretches where the hint detector is weak: roads under
    trees, through villages, round curves).

    From every open end of the hint mask's centre lines a minimal-cost path (Dijkstra on the
    8-connected grid, :class:`skimage.graph.MCP_Geometric`) is searched over the road-likeness
    ``r = clip(strength / hint_threshold, 0, 1)`` with the cost ``1 / (0.1 + r)^2`` per metre, so
    the path follows the ridge of the strip detector and crosses weak gaps only where they are
    short.  Targets are another hint component or the image border within ``trace_length_m``
    and in a cone of ``trace_cone_deg`` around the end's outward tangent; the target with the
    least cost per straight-line metre is taken.  The path is kept when it is road-like: its
    mean ``r`` is at least ``trace_min_strength``, its longest run with ``r < 0.25`` is at most
    ``trace_max_gap_m`` and its length is at most ``trace_max_tortuosity`` times the straight
    distance.  Kept paths are drawn into the hint mask (``hint_polyline_width_m`` wide), so the
    rest of Algorithm 1 (segments, clusters, merging, junctions, curves) treats them as hints.

    Returns
    -------
    hint : ndarray bool
        The completed hint mask.
    paths : list of ndarray (N, 2)
        The kept paths, (col, row) working pixels.
    """
    from scipy.ndimage import gaussian_filter1d
    from skimage.graph import MCP_Geometric

    params = params or RoadParams()
    hint = np.asarray(hint, bool).copy()
    smooth_px = params.trace_smooth_m / pixel_size
    paths: list[np.ndarray] = []
    if params.trace_length_m is None or not hint.any():
        return hint, paths
    H, W = hint.shape
    m = np.asarray(mask, bool)
    r = np.clip(np.asarray(strength, np.float32) / max(params.hint_threshold if scale is None else scale, 1e-6),
                0, 1)
    r = np.where(m, r, 0).astype(np.float32)
    cost = (1.0 / (0.1 + r) ** 2).astype(np.float64)
    cost[~m] = np.inf
    R = params.trace_length_m / pixel_size
    ends, tans, comps, lab = _skeleton_ends(hint, 15.0 / pixel_size)
    done = np.zeros(len(ends), bool)
    cone = math.cos(math.radians(params.trace_cone_deg))
    border = np.zeros((H, W), bool)
    border[0, :] = border[-1, :] = border[:, 0] = border[:, -1] = True
    Ri = int(math.ceil(R))
    gap_px = params.trace_max_gap_m / pixel_size
    pad_px = params.trace_cover_m / pixel_size
    covered = cv2.dilate(hint.astype(np.uint8), cv2.getStructuringElement(
        cv2.MORPH_ELLIPSE, (2 * int(pad_px) + 1, 2 * int(pad_px) + 1))).astype(bool)
    n_tried = 0
    for i in np.argsort(comps, kind="stable"):
        if done[i]:
            continue
        p, t, ci = ends[i], tans[i], comps[i]
        c0, r0 = int(round(p[0])), int(round(p[1]))
        x0, x1, y0, y1 = max(0, c0 - Ri), min(W, c0 + Ri + 1), max(0, r0 - Ri), min(H, r0 + Ri + 1)
        lw = lab[y0:y1, x0:x1]
        target = ((lw > 0) & (lw != ci)) | (border[y0:y1, x0:x1] & m[y0:y1, x0:x1])
        yy, xx = np.nonzero(target)
        if not len(yy):
            continue
        dx, dy = xx + x0 - p[0], yy + y0 - p[1]
        d = np.hypot(dx, dy)
        ok = (d <= R) & (d >= 3) & ((dx * t[0] + dy * t[1]) >= cone * d)
        if not ok.any():
            continue
        yy, xx, d = yy[ok], xx[ok], d[ok]
        n_tried += 1
        mcp = MCP_Geometric(cost[y0:y1, x0:x1], fully_connected=True)
        cum, _ = mcp.find_costs([(r0 - y0, c0 - x0)])
        score = cum[yy, xx] / d
        if not np.isfinite(score).any():
            continue
        j = int(np.nanargmin(np.where(np.isfinite(score), score, np.inf)))
        path = np.asarray(mcp.traceback((int(yy[j]), int(xx[j]))), float)  # (row, col) in window
        if len(path) < 3:
            continue
        rv = r[path[:, 0].astype(int) + y0, path[:, 1].astype(int) + x0]
        steps = np.hypot(*np.diff(path, axis=0).T)
        length = float(steps.sum())
        weak = np.r_[rv < 0.25, False]
        run, longest = 0.0, 0.0
        for w_, s_ in zip(weak[:-1], np.r_[steps, 0.0]):
            run = run + s_ if w_ else 0.0
            longest = max(longest, run)
        if (float(rv.mean()) < params.trace_min_strength or longest > gap_px
                or length > params.trace_max_tortuosity * d[j]):
            continue
        # the 8-connected grid path zigzags round the ridge: smooth it along its length
        pl = gaussian_filter1d(np.c_[path[:, 1] + x0, path[:, 0] + y0], smooth_px, axis=0, mode="nearest")
        # only the parts off the detected hints are new: elsewhere the hint's own centre line
        # (the middle of the strip, not the detector's ridge) stays the road's position
        off = ~covered[np.clip(np.round(pl[:, 1]).astype(int), 0, H - 1), np.clip(np.round(pl[:, 0]).astype(int), 0, W - 1)]
        k_pad = int(round(pad_px))
        for a, b in _runs(off):
            a, b = max(0, a - k_pad), min(len(pl), b + k_pad)
            if float(steps[a:b - 1].sum()) >= params.min_segment_m / pixel_size:
                paths.append(pl[a:b])
                hint |= _rasterise_polylines(hint.shape, [pl[a:b]], params.hint_polyline_width_m / pixel_size)
        # the ends this path reached are connected now
        done |= np.hypot(*(ends - pl[-1]).T) <= 10.0 / pixel_size
        done[i] = True
    if info is not None:
        info["trace_tried"] = int(n_tried)
        info["trace_paths"] = len(paths)
    return hint, paths  # (the cost is infinite outside the mask: paths stay in it)
