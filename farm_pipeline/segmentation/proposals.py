"""Region proposals: discrete, non-overlapping region masks (paper section 4, first stage).

The paper dissects the image into region masks with SAM automatic mask generation
[Kirillov et al. 2023] and then classifies each region (eq. (1), :mod:`.classify`).
Two proposers are provided:

:func:`propose_regions` (default, no weights needed)
    A classical, boundary-aware proposer: SLIC superpixels (Achanta et al. 2012, the
    ``cv2.ximgproc`` SLICO variant) of about ``superpixel_m`` metres, then greedy
    region-adjacency-graph merging (hierarchical merging in the spirit of Felzenszwalb &
    Huttenlocher 2004 / skimage's ``merge_hierarchical``) of adjacent regions whose
    colour and texture statistics are similar and whose shared boundary is weak. Region
    statistics are additive sums, so a merge costs O(degree). It runs at a working
    resolution of ``work_pixel_size`` metres (fields are tens of metres across) and the
    labels are resampled back to the input grid.

:func:`sam_regions` (the paper's path)
    ``segment_anything.SamAutomaticMaskGenerator`` with a local checkpoint; the
    overlapping mask records are turned into a non-overlapping label image by
    :func:`masks_to_labels` (highest predicted IoU, then stability, then smallest area
    first; unassigned pixels filled).

Both return ``labels (H, W) int32`` with ids ``1..N`` and ``0`` only where ``valid`` is
False (CONTRACTS.md).
"""

from __future__ import annotations

import heapq
from pathlib import Path
from typing import Any, Iterable, Mapping

import cv2
import numpy as np
from scipy import ndimage as ndi
from pydantic import Field

from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.core.geo import check_pixel_size, check_rgb
from farm_pipeline.core.params_base import NonNegative, ParamsModel, Positive

__all__ = [
    "SegmentParams",
    "propose_regions",
    "sam_regions",
    "masks_to_labels",
    "relabel_sequential",
    "fill_unassigned",
    "SAM_MODEL_TYPES",
]

#: Model types of ``segment_anything.sam_model_registry`` accepted by :func:`sam_regions`.
SAM_MODEL_TYPES = ("vit_b", "vit_l", "vit_h")


class SegmentParams(ParamsModel):
    """Parameters of the classical proposer (lengths in metres, areas in m²).

    Attributes
    ----------
    work_pixel_size : float
        Resolution the proposer works at (finer input is area-downsampled to it).
    superpixel_m : float
        SLIC superpixel size.
    slic_ruler : float
        SLIC compactness (higher: squarer superpixels, lower: follow colour edges more).
    smooth_m : float
        Gaussian pre-smoothing of the image (suppresses crop-row striping).
    merge_threshold : float
        Merging stops when the cheapest adjacent pair costs more than this.
    colour_weight, texture_weight, edge_weight : float
        Weights of the Lab-colour distance, log texture-energy distance and mean boundary
        gradient in the merge cost.
    small_area_m2 : float
        Regions smaller than this merge more readily (cost scaled by sqrt(area/small)).
    min_area_m2 : float
        Regions still smaller than this at the end are merged into their cheapest
        neighbour regardless of the threshold.
    line_weight : float
        Extra boundary strength on straight line segments (cv2.ximgproc
        FastLineDetector, Lee et al. 2014) at least ``line_min_m`` long: field edges
        and roads are long and straight, crop striping inside a field is not.
    line_min_m : float
    sam_points_per_side : int
        Point grid of the SAM automatic mask generator (:func:`sam_regions`).
    """

    section = "segmentation"

    work_pixel_size: Positive = Field(1.0, description="proposer working resolution (m)")
    superpixel_m: Positive = Field(8.0, description="SLIC superpixel size (m)")
    slic_ruler: NonNegative = 12.0
    smooth_m: NonNegative = Field(1.5, description="Gaussian pre-smoothing (m)")
    merge_threshold: NonNegative = Field(1.2, description="RAG merging stops above this cost")
    colour_weight: NonNegative = 1.0
    texture_weight: NonNegative = 0.25
    edge_weight: NonNegative = Field(5.0, description="weight of boundary gradient in the merge cost")
    small_area_m2: NonNegative = Field(2500.0, description="regions below this merge more readily; ~400 for "
                                                            "small-parcel landscapes (fields < 0.1 ha)")
    min_area_m2: NonNegative = Field(150.0, description="smallest region kept (m²)")
    line_weight: NonNegative = 0.0
    line_min_m: NonNegative = 30.0
    sam_points_per_side: int = Field(32, ge=1, description="SAM automatic mask generator grid (sam_regions)")

    @classmethod
    def from_any(cls, params: "SegmentParams | Mapping[str, Any] | None") -> "SegmentParams":
        """Build from ``None`` (defaults), a mapping of overrides, or an instance."""
        if params is None:
            return cls()
        if isinstance(params, cls):
            return params
        if isinstance(params, Mapping):
            return cls(**params)
        if hasattr(params, "model_dump"):
            return cls(**{k: v for k, v in params.model_dump().items() if k in cls.model_fields})
        raise ConfigError("segment params", f"expected a mapping or SegmentParams, got {type(params).__name__}")


# ----------------------------------------------------------------------------- helpers


def _check_image(rgb, valid, pixel_size):
    rgb = check_rgb(rgb, min_size=4)
    h, w = rgb.shape[:2]
    if valid is None:
        valid = np.ones((h, w), bool)
    valid = np.asarray(valid).astype(bool)
    if valid.shape != (h, w):
        raise InputError("valid", f"valid mask shape {valid.shape} does not match image {(h, w)}")
    return rgb, valid, check_pixel_size(pixel_size)


def relabel_sequential(labels: np.ndarray) -> np.ndarray:
    """Map the positive ids of ``labels`` to ``1..N`` in order of first appearance (row-major).

    Ordering by first appearance makes ids depend only on the partition, not on how it was
    computed. ``0`` stays ``0``.
    """
    lab = np.asarray(labels)
    flat = lab.ravel()
    pos = flat > 0
    out = np.zeros(flat.shape, np.int32)
    if pos.any():
        uniq, first = np.unique(flat[pos], return_index=True)
        order = np.argsort(first)
        new = np.empty(uniq.size, np.int32)
        new[order] = np.arange(1, uniq.size + 1, dtype=np.int32)
        out[pos] = new[np.searchsorted(uniq, flat[pos])]
    return out.reshape(lab.shape)


def fill_unassigned(labels: np.ndarray, valid: np.ndarray, min_pixels: int) -> np.ndarray:
    """Give every valid pixel with label 0 a label.

    Connected unassigned components of at least ``min_pixels`` become new regions; smaller
    ones take the label of the nearest assigned pixel. Invalid pixels become 0.
    """
    lab = np.where(valid, labels, 0).astype(np.int32)
    hole = valid & (lab == 0)
    if hole.any():
        comp, n = ndi.label(hole)
        if n:
            sizes = np.bincount(comp.ravel(), minlength=n + 1)
            big = np.flatnonzero(sizes >= max(1, min_pixels))
            big = big[big > 0]
            if big.size:
                nxt = int(lab.max()) + 1
                remap = np.zeros(n + 1, np.int32)
                remap[big] = np.arange(nxt, nxt + big.size, dtype=np.int32)
                add = remap[comp]
                lab = np.where(add > 0, add, lab)
        rest = valid & (lab == 0)
        if rest.any():
            if (lab > 0).any():
                _, (ri, ci) = ndi.distance_transform_edt(lab == 0, return_indices=True)
                lab = np.where(rest, lab[ri, ci], lab)
            else:
                lab = np.where(rest, 1, lab)
    return np.where(valid, lab, 0).astype(np.int32)


def _pair_stats(labels: np.ndarray, strength: np.ndarray, n: int):
    """Adjacent label pairs (4-neighbourhood): (a, b, boundary length, summed strength)."""
    keys, vals = [], []
    for sl_a, sl_b in (
        ((slice(None), slice(None, -1)), (slice(None), slice(1, None))),
        ((slice(None, -1), slice(None)), (slice(1, None), slice(None))),
    ):
        a = labels[sl_a].ravel()
        b = labels[sl_b].ravel()
        diff = a != b
        a, b = a[diff], b[diff]
        s = 0.5 * (strength[sl_a].ravel()[diff] + strength[sl_b].ravel()[diff])
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        keys.append(lo.astype(np.int64) * (n + 1) + hi)
        vals.append(s)
    if not keys:
        return (np.zeros(0, np.int64),) * 2 + (np.zeros(0),) * 2
    keys = np.concatenate(keys)
    vals = np.concatenate(vals)
    uk, inv = np.unique(keys, return_inverse=True)
    length = np.bincount(inv).astype(np.float64)
    ssum = np.bincount(inv, weights=vals)
    return uk // (n + 1), uk % (n + 1), length, ssum


class _RegionGraph:
    """Region adjacency graph with additive statistics and greedy merging."""

    def __init__(self, sums, counts, a, b, blen, bsum, p: SegmentParams, px_area):
        self.sums = [np.asarray(s, np.float64) for s in sums]
        self.counts = counts.astype(np.float64).tolist()
        self.adj: list[dict[int, list[float]]] = [dict() for _ in range(len(self.counts))]
        for i, j, l, s in zip(a.tolist(), b.tolist(), blen.tolist(), bsum.tolist()):
            self.adj[i][j] = [l, s]
            self.adj[j][i] = [l, s]
        self.parent = list(range(len(self.counts)))
        self.version = [0] * len(self.counts)
        self.alive = [c > 0 for c in self.counts]
        self.p = p
        self.px_area = px_area
        self.n_col = 4

    def find(self, i):
        while self.parent[i] != i:
            self.parent[i] = self.parent[self.parent[i]]
            i = self.parent[i]
        return i

    def descriptor(self, i):
        m = self.sums[i] / max(self.counts[i], 1.0)
        return m

    def cost(self, i, j):
        p = self.p
        mi, mj = self.desc[i], self.desc[j]
        dc = mi[: self.n_col] - mj[: self.n_col]
        dt = np.log(mi[self.n_col :] + 1e-3) - np.log(mj[self.n_col :] + 1e-3)
        l, s = self.adj[i][j]
        c = p.colour_weight * float(np.sqrt(dc @ dc)) + p.texture_weight * float(np.sqrt(dt @ dt)) + p.edge_weight * (s / l)
        small = min(self.counts[i], self.counts[j]) * self.px_area
        if p.small_area_m2 > 0 and small < p.small_area_m2:
            c *= np.sqrt(small / p.small_area_m2)
        return c

    def merge(self, i, j):
        """Merge j into i."""
        self.sums[i] = self.sums[i] + self.sums[j]
        self.counts[i] += self.counts[j]
        self.parent[j] = i
        self.alive[j] = False
        for k, (l, s) in self.adj[j].items():
            if k == i:
                continue
            e = self.adj[i].get(k)
            if e is None:
                self.adj[i][k] = [l, s]
                self.adj[k][i] = self.adj[i][k]
            else:
                e[0] += l
                e[1] += s
                self.adj[k][i] = e
            del self.adj[k][j]
        self.adj[i].pop(j, None)
        self.adj[j] = {}
        self.version[i] += 1
        self.version[j] += 1
        self.desc[i] = self.descriptor(i)

    def run(self, threshold, min_pixels):
        self.desc = [self.descriptor(i) for i in range(len(self.counts))]
        heap = []
        for i, nb in enumerate(self.adj):
            for j in nb:
                if i < j:
                    heap.append((self.cost(i, j), i, j, 0, 0))
        heapq.heapify(heap)
        while heap:
            c, i, j, vi, vj = heapq.heappop(heap)
            if c > threshold:
                break
            if not (self.alive[i] and self.alive[j]) or self.version[i] != vi or self.version[j] != vj:
                continue
            if self.counts[j] > self.counts[i]:
                i, j = j, i
            self.merge(i, j)
            for k in self.adj[i]:
                heapq.heappush(heap, (self.cost(i, k), i, k, self.version[i], self.version[k]))
        # final clean-up: tiny regions join their cheapest neighbour
        order = sorted((i for i in range(len(self.counts)) if self.alive[i]), key=lambda i: self.counts[i])
        for i in order:
            if not self.alive[i] or self.counts[i] >= min_pixels or not self.adj[i]:
                continue
            j = min(self.adj[i], key=lambda k: self.cost(i, k))
            if self.counts[j] >= self.counts[i]:
                self.merge(j, i)
            else:
                self.merge(i, j)
        return np.array([self.find(i) for i in range(len(self.counts))], np.int64)


def _merge_maps(rgb_s: np.ndarray, pixel_size: float):
    """Per-pixel additive statistics for merging: Lab+ExG colour and two texture energies."""
    from farm_pipeline.segmentation.features import _gabor_kernel, magnitude  # one Gabor definition in the code base

    lab = cv2.cvtColor(rgb_s, cv2.COLOR_RGB2LAB).astype(np.float32)
    f = rgb_s.astype(np.float32) / 255.0
    tot = f.sum(axis=2) + 1e-3
    exg = (2 * f[:, :, 1] - f[:, :, 0] - f[:, :, 2]) / tot
    # colour channels scaled so that one unit ~ a clearly visible difference
    col = [lab[:, :, 0] / 40.0, (lab[:, :, 1] - 128.0) / 12.0, (lab[:, :, 2] - 128.0) / 12.0, exg / 0.08]
    grey = cv2.cvtColor(rgb_s, cv2.COLOR_RGB2GRAY).astype(np.float32) / 255.0
    tex = []
    for wl_m in (3.0, 8.0):
        wl = max(2.5, wl_m / pixel_size)
        e = np.zeros_like(grey)
        for oi in range(4):
            kr, ki = _gabor_kernel(wl, np.pi * oi / 4)
            e += magnitude(cv2.filter2D(grey, cv2.CV_32F, kr), cv2.filter2D(grey, cv2.CV_32F, ki))
        tex.append(e / 4.0)
    return np.stack(col + tex).astype(np.float32)


def _edge_strength(rgb_s: np.ndarray, pixel_size: float) -> np.ndarray:
    """Colour gradient magnitude (Lab units per metre / 20) of the image smoothed at 1.5 m."""
    lab = cv2.cvtColor(rgb_s, cv2.COLOR_RGB2LAB).astype(np.float32)
    lab = cv2.GaussianBlur(lab, (0, 0), max(0.5, 1.5 / pixel_size))
    g2 = np.zeros(lab.shape[:2], np.float32)
    for c in range(3):
        gx = cv2.Sobel(lab[:, :, c], cv2.CV_32F, 1, 0, ksize=3) / 8.0
        gy = cv2.Sobel(lab[:, :, c], cv2.CV_32F, 0, 1, ksize=3) / 8.0
        g2 += gx * gx + gy * gy
    # per metre, so the same edge has the same strength at any resolution
    return np.sqrt(g2) / (20.0 * pixel_size)


def _line_map(rgb_s: np.ndarray, pixel_size: float, min_len_m: float) -> np.ndarray:
    """1 on long straight line segments (FastLineDetector), 0 elsewhere."""
    grey = cv2.cvtColor(rgb_s, cv2.COLOR_RGB2GRAY)
    fld = cv2.ximgproc.createFastLineDetector(length_threshold=max(5, int(min_len_m / pixel_size)), distance_threshold=1.5, canny_th1=20, canny_th2=50, canny_aperture_size=3, do_merge=False)
    lines = fld.detect(grey)
    out = np.zeros(grey.shape, np.uint8)
    if lines is not None:
        for x0, y0, x1, y1 in np.asarray(lines).reshape(-1, 4):
            cv2.line(out, (int(round(x0)), int(round(y0))), (int(round(x1)), int(round(y1))), 1, 2)
    return out.astype(np.float32)


def propose_regions(
    rgb: np.ndarray,
    valid: np.ndarray | None,
    pixel_size: float,
    params: SegmentParams | Mapping[str, Any] | None = None,
) -> np.ndarray:
    """Classical region proposer: SLIC superpixels + boundary-aware RAG merging (sec. 4).

    Parameters
    ----------
    rgb : ndarray (H, W, 3) uint8
        Tile (+halo) image.
    valid : ndarray (H, W) bool or None
        Pixels that hold data (None: all).
    pixel_size : float
        Metres per pixel.
    params : SegmentParams or mapping, optional
        Overrides of the defaults (tuned on the shared NAIP scenes).

    Returns
    -------
    labels : ndarray (H, W) int32
        Region ids ``1..N``; ``0`` exactly where ``valid`` is False.

    Raises
    ------
    InputError
        On a malformed image, mask or pixel size.
    ConfigError
        On unknown or invalid parameters.
    """
    rgb, valid, ps = _check_image(rgb, valid, pixel_size)
    p = SegmentParams.from_any(params)
    h, w = rgb.shape[:2]
    if not valid.any():
        return np.zeros((h, w), np.int32)
    # fill invalid pixels with the mean colour so they do not create edges
    if not valid.all():
        rgb = rgb.copy()
        rgb[~valid] = rgb[valid].mean(axis=0).astype(np.uint8)
    factor = p.work_pixel_size / ps
    if factor > 1.25:
        ww, wh = max(4, int(round(w / factor))), max(4, int(round(h / factor)))
        work = cv2.resize(rgb, (ww, wh), interpolation=cv2.INTER_AREA)
        wps = ps * w / ww
    else:
        work, wps = rgb, ps
    sig = p.smooth_m / wps
    work_s = cv2.GaussianBlur(work, (0, 0), sig) if sig > 0.3 else work
    lab = cv2.cvtColor(work_s, cv2.COLOR_RGB2LAB)
    region_px = max(3, int(round(p.superpixel_m / wps)))
    sp = cv2.ximgproc.createSuperpixelSLIC(lab, algorithm=cv2.ximgproc.SLICO, region_size=region_px, ruler=p.slic_ruler)
    sp.iterate(6)
    sp.enforceLabelConnectivity(25)
    sl = sp.getLabels().astype(np.int64)
    n = int(sl.max()) + 1
    maps = _merge_maps(work_s, wps)
    flat = sl.ravel()
    counts = np.bincount(flat, minlength=n)
    sums = np.stack([np.bincount(flat, weights=m.ravel(), minlength=n) for m in maps], axis=1)
    strength = _edge_strength(work, wps)
    if p.line_weight > 0:
        strength = strength + p.line_weight * _line_map(work_s, wps, p.line_min_m)
    a, b, blen, bsum = _pair_stats(sl, strength, n)
    g = _RegionGraph(sums, counts, a, b, blen, bsum, p, wps * wps)
    root = g.run(p.merge_threshold, max(1, int(round(p.min_area_m2 / (wps * wps)))))
    merged = root[sl].astype(np.int32) + 1
    if merged.shape != (h, w):
        merged = cv2.resize(merged, (w, h), interpolation=cv2.INTER_NEAREST)
    merged = np.where(valid, merged, 0)
    return relabel_sequential(fill_unassigned(merged, valid, 1))


# ----------------------------------------------------------------------------- SAM path


def masks_to_labels(
    masks: Iterable[Mapping[str, Any]],
    shape: tuple[int, int],
    valid: np.ndarray | None = None,
    min_pixels: int = 16,
    min_kept_fraction: float = 0.2,
) -> np.ndarray:
    """Turn overlapping SAM mask records into a non-overlapping label image.

    Masks are painted in priority order (highest ``predicted_iou``, then highest
    ``stability_score``, then *smallest* area, so a confident small object inside a large
    mask keeps its own region); each pixel belongs to the first mask that claims it. A mask
    that keeps fewer than ``min_kept_fraction`` of its pixels or fewer than ``min_pixels``
    is dropped (it was mostly a duplicate). Unassigned valid pixels are filled with
    :func:`fill_unassigned`.

    Parameters
    ----------
    masks : iterable of dict
        Records as returned by ``SamAutomaticMaskGenerator.generate`` (``output_mode=
        "binary_mask"``): keys ``segmentation`` (H, W) bool, ``area``, ``predicted_iou``,
        ``stability_score``.
    shape : (H, W)
    valid : ndarray (H, W) bool, optional
    min_pixels : int
    min_kept_fraction : float

    Returns
    -------
    labels : ndarray (H, W) int32, ids 1..N, 0 only where invalid.
    """
    h, w = int(shape[0]), int(shape[1])
    valid = np.ones((h, w), bool) if valid is None else np.asarray(valid, bool)
    recs = []
    for k, m in enumerate(masks):
        seg = np.asarray(m["segmentation"], bool)
        if seg.shape != (h, w):
            raise InputError("sam masks", f"mask {k} has shape {seg.shape}, expected {(h, w)}")
        area = float(m.get("area", seg.sum()))
        recs.append((-float(m.get("predicted_iou", 0.0)), -float(m.get("stability_score", 0.0)), area, k, seg))
    recs.sort(key=lambda r: r[:4])
    lab = np.zeros((h, w), np.int32)
    nxt = 1
    for _, _, area, _, seg in recs:
        take = seg & valid & (lab == 0)
        nt = int(take.sum())
        tot = int((seg & valid).sum())
        if nt < min_pixels or tot == 0 or nt < min_kept_fraction * tot:
            continue
        lab[take] = nxt
        nxt += 1
    return relabel_sequential(fill_unassigned(lab, valid, min_pixels))


_SAM_EMBED_DIM = {"vit_b": 768, "vit_l": 1024, "vit_h": 1280}


def _load_sam(checkpoint: str | Path, model_type: str):
    """Build a SAM of ``model_type`` and load a local checkpoint, with clear errors.

    The state dict is read first (``torch.load(weights_only=True)``) and its image-encoder
    width checked against ``model_type``, so a wrong file fails fast, before the (large)
    model is built.
    """
    if model_type not in SAM_MODEL_TYPES:
        raise ConfigError("sam_model_type", f"unknown SAM model type {model_type!r}; use one of {SAM_MODEL_TYPES}")
    path = Path(checkpoint)
    if not path.is_file():
        raise InputError(path, "SAM checkpoint file does not exist (configure resources.models.sam_checkpoint)")
    import torch

    try:
        sd = torch.load(str(path), map_location="cpu", weights_only=True)
    except Exception as e:  # unpickling garbage, truncated files, ...
        raise InputError(path, f"cannot read SAM checkpoint: {type(e).__name__}: {str(e)[:200]}") from None
    key = "image_encoder.patch_embed.proj.weight"
    if not isinstance(sd, dict) or key not in sd:
        raise InputError(path, "file is not a segment-anything SAM checkpoint (no image encoder weights)")
    dim = int(sd[key].shape[0])
    if dim != _SAM_EMBED_DIM[model_type]:
        other = [k for k, v in _SAM_EMBED_DIM.items() if v == dim]
        hint = f" (looks like {other[0]})" if other else ""
        raise InputError(path, f"checkpoint does not hold a SAM {model_type} model: encoder width {dim}{hint}")
    try:
        from segment_anything import sam_model_registry
    except ImportError as e:  # pragma: no cover - dependency is pinned
        raise ConfigError("segment_anything", f"package not importable: {e}") from None
    model = sam_model_registry[model_type](checkpoint=None)
    try:
        model.load_state_dict(sd)
    except RuntimeError as e:
        msg = str(e).splitlines()[0][:200]
        raise InputError(path, f"checkpoint does not hold a SAM {model_type} model ({msg})") from None
    return model


def sam_regions(
    rgb: np.ndarray,
    checkpoint: str | Path | None,
    model_type: str = "vit_b",
    valid: np.ndarray | None = None,
    pixel_size: float = 1.0,
    points_per_side: int = 32,
    pred_iou_thresh: float = 0.86,
    stability_score_thresh: float = 0.92,
    min_region_m2: float = 25.0,
    model: Any = None,
    device: str = "cpu",
) -> np.ndarray:
    """The paper's region masks: SAM automatic mask generation -> non-overlapping labels.

    Parameters
    ----------
    rgb : ndarray (H, W, 3) uint8
    checkpoint : path
        Local SAM checkpoint (``sam_vit_b_01ec64.pth`` etc.); never downloaded.
    model_type : {"vit_b", "vit_l", "vit_h"}
    valid : ndarray (H, W) bool, optional
    pixel_size : float
        Metres per pixel (sets the minimum region size).
    points_per_side, pred_iou_thresh, stability_score_thresh :
        ``SamAutomaticMaskGenerator`` settings (its defaults).
    min_region_m2 : float
        Smaller mask fragments are dropped / absorbed.
    model : segment_anything.modeling.Sam, optional
        An already built model (tests pass a tiny randomly initialised one); then
        ``checkpoint`` is ignored.
    device : str
        Torch device to run on.

    Returns
    -------
    labels : ndarray (H, W) int32

    Raises
    ------
    InputError
        Missing checkpoint file, or a file that does not hold a ``model_type`` SAM.
    ConfigError
        Unknown model type.
    """
    rgb, valid, ps = _check_image(rgb, valid, pixel_size)
    if model is None:
        if checkpoint is None or str(checkpoint) == "":
            raise ConfigError("sam_checkpoint", "no SAM checkpoint configured")
        model = _load_sam(checkpoint, model_type)
    from segment_anything import SamAutomaticMaskGenerator

    model.to(device)
    model.eval()
    gen = SamAutomaticMaskGenerator(
        model,
        points_per_side=int(points_per_side),
        pred_iou_thresh=float(pred_iou_thresh),
        stability_score_thresh=float(stability_score_thresh),
        output_mode="binary_mask",
    )
    import torch

    with torch.no_grad():
        records = gen.generate(rgb)
    min_px = max(1, int(round(min_region_m2 / (ps * ps))))
    return masks_to_labels(records, rgb.shape[:2], valid, min_pixels=min_px)
