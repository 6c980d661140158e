"""Evaluation of reconstructed farm scenes against the input imagery (paper sec. 8.1, Table 2).

The paper judges a reconstruction by rendering the 3D scene from straight above and
comparing that view with the satellite image it was built from, with PSNR, MS-SSIM and
LPIPS (Table 2: baseline, ours, and ours without each PLM).  This module holds

* the **pixel metrics** (:func:`psnr`, :func:`ms_ssim`, :func:`ssim`, :class:`LPIPS`), always
  computed over the tile *core* only (the halo belongs to the neighbours);
* **structural measures** that pixel metrics miss (:func:`row_direction_agreement`,
  :func:`tree_cover_agreement`, :func:`road_overlap`), defined below;
* :func:`fidelity_metrics`, the one call the ``fidelity_metrics`` asset and
  ``benchmarks/fidelity.py`` make;
* the **ablations** of Table 2 as configuration switches (:class:`PLMSwitches`) and the
  helpers that apply a switch by transforming the inputs of the existing stages
  (:func:`layout_without_image_rows`, :func:`switch_vitality`, :func:`switch_tree_params`).
  The paper's baseline (a foliage-tool scatter) is in :mod:`farm_pipeline.evaluation.baseline`.

Definitions of the structural measures
--------------------------------------
**Row direction** of a field in an image: the dominant orientation of the linear
structure tensor (Bigun & Granlund 1987; Kass & Witkin 1987)
``J = sum_field [gx^2, gx gy; gx gy, gy^2]`` of Gaussian-derivative gradients, summed over
the field mask eroded by ``edge_margin_m`` (so the field's own outline does not count).
The gradient's dominant angle is ``phi = 1/2 atan2(2 Jxy, Jxx - Jyy)``; rows run across
the gradient, ``theta = phi + pi/2 (mod pi)`` (image space, from +col towards +row, the
project's convention).  Coherence ``c = (l1 - l2) / (l1 + l2)`` in [0, 1] says how
one-directional the texture is.

A field shows **visible rows** when its coherence is at least ``min_coherence`` (0.1) *and*
the *support* of its direction - the share of the field whose local structure tensor
(3 px window) is coherent (>= 0.3), not flat (mean squared derivative >= 1 grey level^2 per
pixel) and within 20 deg of the field direction - is at least ``min_support`` (0.3), so a
stray edge across flat soil does not count as rows.

**Row-direction agreement** (``row_direction_agreement``): over the fields with visible rows
in the image, the area-weighted share of fields whose render direction lies within
``tolerance_deg`` (10 deg) of the image direction *and* that show visible rows in the render
(a render without visible rows does not agree).  What the render shows as stripes comes
from the crop rows *and* from the plants' vitality pattern (sec. 5.3), so both PLMs count.  Also reported: ``row_direction_mean_cos`` (area-weighted mean
of ``|cos(delta)|``, 1 = parallel, 0 = perpendicular or no visible rows in the render; a
random direction scores 2/pi ~ 0.64 on average) and ``row_direction_median_error_deg``
(over all evaluated fields, whatever the render's coherence).

**Tree-cover agreement** (``tree_cover_iou``): the IoU of the canopy masks of image and render
in the non-field part of the core, within the tree regions of the layer masks grown by
``tree_margin_m`` when they are given (where tree layouts differ; open grass would otherwise
dominate the score).  A pixel is canopy when it is green (excess-green
chromaticity ``(2G - R - B) / (R + G + B) > veg_min``) and darker than a luminance threshold
chosen on the *image* by Otsu's method over the evaluated area; the same threshold is
applied to the render, so one detector judges both.

**Water** (an extension beyond the paper): with the water layer given (``water_mask``,
``layer_masks`` class 3), water is left out of the tree-cover region (a dark pond is not
canopy), and ``water_delta_e`` is the mean CIE76 colour difference (Lab) between render and
image over the water pixels (``water_share``: their share of the core).

**Field texture** (:func:`field_texture_by_class`, issue 21): inside every field (its mask
eroded by ``edge_margin_m`` plus half the window, so the field's own outline does not count),
the *local standard deviation* of the grey value (Rec. 601 luma) in a ``window_m`` box;
``field_texture_ratio`` of a crop class is the mean local standard deviation of the render
over the pixels of the class's fields divided by the image's (1 is ideal: as much texture as
the image; a flat colour gives 0, the plants' sub-pixel noise alone gives little).  Beside
it, ``field_ms_ssim``: the MS-SSIM (Wang, Simoncelli & Bovik 2003, 5 scales, 11 px Gaussian
window sigma 1.5, the standard weights) of each field computed *inside the field only*
(:func:`masked_ms_ssim`: the SSIM and contrast-structure maps of each scale averaged over the
field mask downsampled with the image), averaged over the class's fields weighted by area.

**Road overlap** (``road_*``): precision, recall and F1 of a rendered road mask against a
reference road mask with a tolerance of ``tol_m`` (a predicted pixel is correct when a
reference pixel lies within the tolerance, and vice versa: the relaxed measures of Mnih &
Hinton 2010), plus the plain IoU.

Honesty: the metrics never look at how the render was made; callers must pass a render
whose fields and trees come from models only (issue 6).
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Literal, Mapping

import cv2
import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.core.geo import check_rgb
from farm_pipeline.core.seeding import rng as _rng

__all__ = [
    "MS_SSIM_MIN_SIDE",
    "core_slices_of",
    "slices_of_bounds",
    "align_to_core",
    "psnr",
    "ssim",
    "ms_ssim",
    "LPIPSConfig",
    "LPIPS",
    "load_lpips",
    "structure_tensor_direction",
    "direction_support",
    "field_row_directions",
    "row_direction_agreement",
    "canopy_mask",
    "tree_cover_agreement",
    "road_overlap",
    "masked_ms_ssim",
    "field_texture_by_class",
    "finish_field_texture",
    "fidelity_metrics",
    "PLMSwitches",
    "AblationConfig",
    "VARIANTS",
    "VARIANT_LABELS",
    "field_angles_for_ablation",
    "layout_without_image_rows",
    "switch_vitality",
    "switch_tree_params",
    "summarise_metrics",
]

#: pytorch-msssim's 5-scale MS-SSIM with an 11 px window needs the smaller side > 160 px
MS_SSIM_MIN_SIDE = 161


# ============================================================================ helpers


def _as_rgb(img, name: str) -> np.ndarray:
    return check_rgb(img, name, coerce=True, any_layout=True)


def _check_pair(a, b, valid=None):
    a = _as_rgb(a, "render")
    b = _as_rgb(b, "image")
    if a.shape != b.shape:
        raise InputError("render", f"render shape {a.shape[:2]} differs from the image's {b.shape[:2]}")
    if valid is not None:
        valid = np.asarray(valid, bool)
        if valid.shape != a.shape[:2]:
            raise InputError("valid", f"mask shape {valid.shape} differs from the image's {a.shape[:2]}")
    return a, b, valid


def core_slices_of(tile) -> tuple[slice, slice]:
    """``(row slice, col slice)`` of a :class:`farm_pipeline.core.tiles.Tile`'s core inside its halo array."""
    return tile.core_in_halo


def slices_of_bounds(transform, bounds, shape) -> tuple[slice, slice]:
    """``(row slice, col slice)`` of the CRS ``bounds`` (x0, y0, x1, y1) in an array on ``transform``.

    Raises
    ------
    InputError
        If the bounds are not inside the array or not on its pixel grid (to 1 % of a pixel).
    """
    from farm_pipeline.core.geo import world_to_pixel

    x0, y0, x1, y1 = (float(v) for v in bounds)
    c0, r0 = world_to_pixel(transform, x0, y1)
    c1, r1 = world_to_pixel(transform, x1, y0)
    vals = np.array([float(c0), float(r0), float(c1), float(r1)])
    iv = np.round(vals)
    if np.abs(vals - iv).max() > 0.01:
        raise InputError("bounds", f"bounds {bounds} are not on the raster's pixel grid (offsets {vals - iv})")
    c0, r0, c1, r1 = (int(v) for v in iv)
    h, w = int(shape[0]), int(shape[1])
    if not (0 <= r0 < r1 <= h and 0 <= c0 < c1 <= w):
        raise InputError("bounds", f"bounds {bounds} -> rows {r0}:{r1}, cols {c0}:{c1} outside the {h}x{w} raster")
    return slice(r0, r1), slice(c0, c1)


def align_to_core(render: np.ndarray, image: np.ndarray, core: tuple[slice, slice] | None,
                  *others: np.ndarray | None):
    """Crop the image (and ``others``, image-sized masks) and the render to the tile core.

    ``render`` may cover the halo (the same extent as ``image``, cropped like it) or the
    core only (then only the image side is cropped).  ``core`` None: no cropping.

    Returns
    -------
    (render_core, image_core, *others_core)

    Raises
    ------
    InputError
        If the render matches neither the image's nor the core's size.
    """
    render = np.asarray(render)
    image = np.asarray(image)
    rs = render.shape[:2] if render.ndim == 3 and render.shape[2] in (3, 4) else render.shape[-2:]
    ish = image.shape[:2] if image.ndim == 3 and image.shape[2] in (3, 4) else image.shape[-2:]
    if core is None:
        return (render, image, *others)
    rsl, csl = core
    core_shape = (len(range(*rsl.indices(ish[0]))), len(range(*csl.indices(ish[1]))))

    def crop(a):
        if a is None:
            return None
        a = np.asarray(a)
        if a.ndim == 3 and a.shape[0] in (3, 4) and a.shape[2] not in (3, 4):
            return a[:, rsl, csl]
        return a[rsl, csl]

    if tuple(rs) == tuple(ish):
        r = crop(render)
    elif tuple(rs) == core_shape:
        r = render
    else:
        raise InputError("topdown_render", f"render size {tuple(rs)} matches neither the image {tuple(ish)} "
                                           f"nor its core {core_shape}")
    return (r, crop(image), *(crop(o) for o in others))


# ============================================================================ pixel metrics


def psnr(render, image, valid=None, data_range: float = 255.0) -> float:
    """Peak signal-to-noise ratio in dB over the valid pixels (all RGB channels).

    ``10 log10(R^2 / MSE)``; ``inf`` for identical images.

    >>> a = np.zeros((8, 8, 3), np.uint8); b = a.copy(); b[0, 0] = 255
    >>> round(psnr(a, b), 2)   # one of 64 pixels fully wrong: MSE = 255^2 / 64
    18.06
    """
    a, b, valid = _check_pair(render, image, valid)
    d = a.astype(np.float64) - b.astype(np.float64)
    if valid is not None:
        if not valid.any():
            raise InputError("valid", "no valid pixel to compare")
        d = d[valid]
    mse = float(np.mean(d * d))
    if mse == 0.0:
        return math.inf
    return float(10.0 * math.log10(data_range * data_range / mse))


def _fill_invalid(a: np.ndarray, b: np.ndarray, valid):
    """Both images get the image's mean colour where invalid (windowed metrics need a full grid)."""
    if valid is None or valid.all():
        return a, b
    fill = b[valid].mean(axis=0).astype(np.uint8) if valid.any() else np.zeros(3, np.uint8)
    a = a.copy()
    b = b.copy()
    a[~valid] = fill
    b[~valid] = fill
    return a, b


def _tensor(a: np.ndarray):
    import torch

    return torch.from_numpy(np.ascontiguousarray(a.transpose(2, 0, 1))).float()[None]


def ssim(render, image, valid=None) -> float:
    """Single-scale SSIM (Wang et al. 2004, 11 px Gaussian window, pytorch-msssim).

    Invalid pixels are set to the same colour in both images.  Needs >= 11 px a side.
    """
    from pytorch_msssim import ssim as _ssim

    a, b, valid = _check_pair(render, image, valid)
    if min(a.shape[:2]) < 11:
        raise InputError("image", f"SSIM needs at least 11 px a side, got {a.shape[:2]}")
    a, b = _fill_invalid(a, b, valid)
    import torch

    with torch.inference_mode():  # no autograd graph: ~40 % faster on CPU
        return float(_ssim(_tensor(a), _tensor(b), data_range=255.0, size_average=True))


def ms_ssim(render, image, valid=None) -> float:
    """Multi-scale SSIM (Wang, Simoncelli & Bovik 2003), 5 scales, pytorch-msssim defaults.

    The paper's Table 2 measure.  Invalid pixels are set to the same colour in both images.

    Raises
    ------
    InputError
        If the smaller side is not larger than 160 px (the 4 downsamplings of 5-scale
        MS-SSIM with an 11 px window need that); use :func:`ssim` for smaller crops.
    """
    from pytorch_msssim import ms_ssim as _ms_ssim

    a, b, valid = _check_pair(render, image, valid)
    if min(a.shape[:2]) < MS_SSIM_MIN_SIDE:
        raise InputError("image", f"MS-SSIM needs more than {MS_SSIM_MIN_SIDE - 1} px a side, got "
                                  f"{a.shape[0]}x{a.shape[1]}; the crop is too small (SSIM is reported instead)")
    a, b = _fill_invalid(a, b, valid)
    import torch

    with torch.inference_mode():
        return float(_ms_ssim(_tensor(a), _tensor(b), data_range=255.0, size_average=True))


# ============================================================================ LPIPS


class LPIPSConfig(BaseModel):
    """Where LPIPS finds its weights (Zhang et al. 2018, "The Unreasonable Effectiveness of Deep
    Features as a Perceptual Metric").

    Both files must be present locally; nothing is downloaded.  ``backbone_weights`` is a
    torchvision ``alexnet`` / ``vgg16`` ImageNet state dict (e.g. ``alexnet-owt-7be5be79.pth``);
    ``linear_weights`` the LPIPS v0.1 linear layers (``alex.pth`` / ``vgg.pth`` of the
    ``lpips`` package: keys ``lin0.model.1.weight`` ...).  Without them LPIPS is reported as
    unavailable (None) - it is never computed with a random backbone.

    :meth:`from_env` reads ``FARM_LPIPS_NET``, ``FARM_LPIPS_BACKBONE`` and ``FARM_LPIPS_LINEAR``.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    net: Literal["alex", "vgg"] = "alex"
    backbone_weights: str | None = None
    linear_weights: str | None = None

    @property
    def configured(self) -> bool:
        return bool(self.backbone_weights) and bool(self.linear_weights)

    @classmethod
    def from_env(cls) -> "LPIPSConfig":
        return cls(net=os.environ.get("FARM_LPIPS_NET", "alex"),
                   backbone_weights=os.environ.get("FARM_LPIPS_BACKBONE") or None,
                   linear_weights=os.environ.get("FARM_LPIPS_LINEAR") or None)


_LPIPS_CHANNELS = {"alex": (64, 192, 384, 256, 256), "vgg": (64, 128, 256, 512, 512)}
_LPIPS_SLICES = {"alex": (0, 2, 5, 8, 10, 12), "vgg": (0, 4, 9, 16, 23, 30)}


def _load_state(path: str, what: str) -> dict:
    import torch

    p = Path(path)
    if not p.is_file():
        raise InputError(p, f"{what} file does not exist")
    try:
        sd = torch.load(p, map_location="cpu", weights_only=True)
    except Exception as exc:  # noqa: BLE001 - any unreadable file is the user's input error
        raise InputError(p, f"cannot read {what} with torch.load(weights_only=True): {exc}") from None
    if isinstance(sd, dict) and "state_dict" in sd and isinstance(sd["state_dict"], dict):
        sd = sd["state_dict"]
    if not isinstance(sd, dict):
        raise InputError(p, f"{what} is not a state dict")
    return sd


class LPIPS:
    """LPIPS distance with a torchvision backbone and linear layers loaded from local files.

    ``d(x, y) = sum_l mean_hw || w_l * (f_l(x) / |f_l(x)| - f_l(y) / |f_l(y)|) ||^2`` over five
    ReLU layers ``f_l`` of AlexNet or VGG16 (channel-normalised), inputs scaled to [-1, 1]
    and shifted/scaled as in the reference implementation.  Lower is more similar; 0 for
    identical images.

    Parameters
    ----------
    config : LPIPSConfig
        Must be :attr:`~LPIPSConfig.configured`.

    Raises
    ------
    ConfigError
        If the weights are not configured; ``InputError`` if a file is missing or does not
        fit the network.
    """

    def __init__(self, config: LPIPSConfig):
        import torch
        import torchvision

        if not config.configured:
            raise ConfigError("lpips", "LPIPS needs both backbone_weights and linear_weights (local files)")
        self.config = config
        net = config.net
        model = torchvision.models.alexnet(weights=None) if net == "alex" else torchvision.models.vgg16(weights=None)
        sd = _load_state(config.backbone_weights, f"LPIPS {net} backbone weights")
        feats = {k[len("features."):]: v for k, v in sd.items() if k.startswith("features.")}
        if not feats:
            feats = sd  # a bare `features` state dict
        try:
            model.features.load_state_dict(feats, strict=True)
        except RuntimeError as exc:
            raise InputError(config.backbone_weights, f"weights do not fit torchvision {net}: {exc}") from None
        self.features = model.features.eval()
        lin = _load_state(config.linear_weights, "LPIPS linear layers")
        self.lin = []
        for i, ch in enumerate(_LPIPS_CHANNELS[net]):
            w = lin.get(f"lin{i}.model.1.weight", lin.get(f"lin{i}.weight"))
            if w is None or tuple(w.shape) != (1, ch, 1, 1):
                raise InputError(config.linear_weights, f"layer lin{i}: expected a (1, {ch}, 1, 1) weight, got "
                                                        f"{None if w is None else tuple(w.shape)}")
            self.lin.append(w.float())
        self.shift = torch.tensor([-0.030, -0.088, -0.188]).view(1, 3, 1, 1)
        self.scale = torch.tensor([0.458, 0.448, 0.450]).view(1, 3, 1, 1)
        for p in self.features.parameters():
            p.requires_grad_(False)

    def _layers(self, x):
        s = _LPIPS_SLICES[self.config.net]
        out = []
        h = x
        for i in range(5):
            for j in range(s[i], s[i + 1]):
                h = self.features[j](h)
            out.append(h)
        return out

    def __call__(self, render, image, valid=None) -> float:
        import torch

        a, b, valid = _check_pair(render, image, valid)
        a, b = _fill_invalid(a, b, valid)
        with torch.no_grad():
            xa = (_tensor(a) / 127.5 - 1.0 - self.shift) / self.scale
            xb = (_tensor(b) / 127.5 - 1.0 - self.shift) / self.scale
            total = 0.0
            for fa, fb, w in zip(self._layers(xa), self._layers(xb), self.lin):
                na = fa / (torch.sqrt((fa * fa).sum(1, keepdim=True)) + 1e-10)
                nb = fb / (torch.sqrt((fb * fb).sum(1, keepdim=True)) + 1e-10)
                d = torch.nn.functional.conv2d((na - nb) ** 2, w)
                total += float(d.mean())
        return float(total)


def load_lpips(config: LPIPSConfig | None = None) -> tuple[LPIPS | None, str]:
    """The LPIPS metric if its local weights are configured, else ``(None, reason)``.

    ``config`` None: :meth:`LPIPSConfig.from_env`.  A configured but missing or wrong file
    raises :class:`InputError` (the user asked for LPIPS; silently skipping would hide it).
    """
    cfg = config if config is not None else LPIPSConfig.from_env()
    if not cfg.configured:
        return None, ("LPIPS unavailable: no local backbone/linear weights configured "
                      "(set FARM_LPIPS_BACKBONE and FARM_LPIPS_LINEAR); never computed with a random backbone")
    return LPIPS(cfg), f"LPIPS {cfg.net} from {cfg.backbone_weights} + {cfg.linear_weights}"


# ============================================================================ row direction


def _gray(rgb: np.ndarray) -> np.ndarray:
    a = np.asarray(rgb)
    if a.ndim == 3:
        a = cv2.cvtColor(_as_rgb(a, "image"), cv2.COLOR_RGB2GRAY)
    return a.astype(np.float32)


def structure_tensor_direction(gray_or_rgb, mask=None, sigma_px: float = 1.0) -> tuple[float, float]:
    """Dominant row direction and coherence of the texture inside ``mask``.

    Linear structure tensor summed over the mask (see module docstring).

    Returns
    -------
    angle : float
        Row (stripe) direction, radians mod pi, image space (+col towards +row); NaN when
        the mask is empty or the texture is flat.
    coherence : float
        ``(l1 - l2) / (l1 + l2)`` in [0, 1] (0 for isotropic or flat texture).

    >>> rr, cc = np.mgrid[0:64, 0:64]
    >>> stripes = (np.sin(2 * np.pi * rr / 6.0) > 0).astype(np.uint8) * 200   # rows along +col
    >>> a, c = structure_tensor_direction(stripes)
    >>> round(float(np.degrees(a)) % 180, 1) in (0.0, 180.0), c > 0.9
    (True, True)
    """
    g = _gray(gray_or_rgb)
    if sigma_px > 0:
        g = cv2.GaussianBlur(g, (0, 0), sigma_px)
    gx = cv2.Sobel(g, cv2.CV_32F, 1, 0, ksize=3)
    gy = cv2.Sobel(g, cv2.CV_32F, 0, 1, ksize=3)
    m = np.ones(g.shape, bool) if mask is None else np.asarray(mask, bool)
    if m.shape != g.shape:
        raise InputError("mask", f"mask shape {m.shape} differs from the image's {g.shape}")
    if not m.any():
        return math.nan, 0.0
    gx, gy = gx[m].astype(np.float64), gy[m].astype(np.float64)
    jxx, jyy, jxy = float((gx * gx).sum()), float((gy * gy).sum()), float((gx * gy).sum())
    tr = jxx + jyy
    if tr <= 1e-9:
        return math.nan, 0.0
    coh = math.sqrt((jxx - jyy) ** 2 + 4 * jxy * jxy) / tr
    phi = 0.5 * math.atan2(2 * jxy, jxx - jyy)
    return float((phi + math.pi / 2) % math.pi), float(min(1.0, coh))


def _angle_diff(a: float, b: float) -> float:
    """Smallest difference of two axial angles (mod pi), in [0, pi/2]."""
    d = abs((a - b) % math.pi)
    return min(d, math.pi - d)


def direction_support(gray, mask, angle: float, *, sigma_px: float = 1.0, window_px: float = 3.0,
                      min_local_coherence: float = 0.3, min_energy: float = 1.0,
                      tolerance_deg: float = 20.0) -> float:
    """Share of ``mask`` whose *local* texture runs along ``angle`` (0..1).

    Local structure tensor (gradients at ``sigma_px``, integrated with a Gaussian of
    ``window_px``); a pixel supports the direction when its local coherence is at least
    ``min_local_coherence``, its gradient energy (mean squared derivative, grey levels per
    pixel) at least ``min_energy`` and its local row direction within ``tolerance_deg`` of
    ``angle``.  A single straight edge in an otherwise flat field gives a coherent field
    tensor but little support, so support tells visible rows from stray edges.
    """
    m = np.asarray(mask, bool)
    if not m.any() or not np.isfinite(angle):
        return 0.0
    g = _gray(gray)
    if sigma_px > 0:
        g = cv2.GaussianBlur(g, (0, 0), sigma_px)
    gx = cv2.Sobel(g, cv2.CV_32F, 1, 0, ksize=3) / 8.0
    gy = cv2.Sobel(g, cv2.CV_32F, 0, 1, ksize=3) / 8.0
    jxx = cv2.GaussianBlur(gx * gx, (0, 0), window_px)
    jyy = cv2.GaussianBlur(gy * gy, (0, 0), window_px)
    jxy = cv2.GaussianBlur(gx * gy, (0, 0), window_px)
    tr = jxx + jyy
    coh = np.sqrt((jxx - jyy) ** 2 + 4 * jxy * jxy) / np.maximum(tr, 1e-9)
    theta = (0.5 * np.arctan2(2 * jxy, jxx - jyy) + np.pi / 2) % np.pi
    d = np.abs((theta - angle) % np.pi)
    d = np.minimum(d, np.pi - d)
    ok = (coh >= min_local_coherence) & (tr >= min_energy) & (d <= math.radians(tolerance_deg)) & m
    return float(ok.sum() / m.sum())


def field_row_directions(render, image, field_ids, pixel_size: float, *, edge_margin_m: float = 3.0,
                         sigma_px: float = 1.0, min_pixels: int = 100):
    """Per-field dominant row direction in the render and in the image.

    Returns
    -------
    pandas.DataFrame
        ``field_id, pixels, image_angle, image_coherence, image_support, render_angle,
        render_coherence, render_support, delta_deg`` (angles in radians mod pi, image
        space; support from :func:`direction_support`).
    """
    import pandas as pd

    a, b, _ = _check_pair(render, image)
    ids = np.asarray(field_ids)
    if ids.shape != a.shape[:2]:
        raise InputError("field_ids", f"shape {ids.shape} differs from the image's {a.shape[:2]}")
    if not pixel_size or pixel_size <= 0:
        raise InputError("pixel_size", f"must be > 0, got {pixel_size!r}")
    ga, gb = _gray(a), _gray(b)
    margin = max(2, int(math.ceil(edge_margin_m / pixel_size)))
    k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * margin + 1, 2 * margin + 1))
    rows = []
    for fid in [int(f) for f in np.unique(ids) if f > 0]:
        fm = cv2.erode((ids == fid).astype(np.uint8), k, borderType=cv2.BORDER_CONSTANT, borderValue=0).astype(bool)
        n = int(fm.sum())
        if n < min_pixels:
            continue
        rr, cc = np.nonzero(fm)
        pad = 4
        r0, r1 = max(0, rr.min() - pad), min(ids.shape[0], rr.max() + 1 + pad)
        c0, c1 = max(0, cc.min() - pad), min(ids.shape[1], cc.max() + 1 + pad)
        sub = fm[r0:r1, c0:c1]
        ia, ic = structure_tensor_direction(gb[r0:r1, c0:c1], sub, sigma_px)
        ra, rc = structure_tensor_direction(ga[r0:r1, c0:c1], sub, sigma_px)
        isup = direction_support(gb[r0:r1, c0:c1], sub, ia, sigma_px=sigma_px)
        rsup = direction_support(ga[r0:r1, c0:c1], sub, ra, sigma_px=sigma_px)
        delta = math.degrees(_angle_diff(ra, ia)) if np.isfinite(ia) and np.isfinite(ra) else math.nan
        rows.append(dict(field_id=fid, pixels=n, image_angle=ia, image_coherence=ic, image_support=isup,
                         render_angle=ra, render_coherence=rc, render_support=rsup, delta_deg=delta))
    cols = ["field_id", "pixels", "image_angle", "image_coherence", "image_support", "render_angle",
            "render_coherence", "render_support", "delta_deg"]
    return pd.DataFrame(rows, columns=cols)


def row_direction_agreement(render, image, field_ids, pixel_size: float, *, tolerance_deg: float = 10.0,
                            min_coherence: float = 0.1, min_support: float = 0.3, edge_margin_m: float = 3.0,
                            sigma_px: float = 1.0, min_pixels: int = 100) -> dict:
    """Row-direction agreement of render and image over the fields (see module docstring).

    Returns
    -------
    dict
        ``row_direction_agreement`` (area-weighted share of fields within ``tolerance_deg``,
        None when no field shows rows in the image), ``row_direction_mean_cos``,
        ``row_direction_median_error_deg``, ``row_fields_evaluated``, ``row_fields_total``
        and ``per_field`` (list of dicts).
    """
    df = field_row_directions(render, image, field_ids, pixel_size, edge_margin_m=edge_margin_m,
                              sigma_px=sigma_px, min_pixels=min_pixels)
    ev = df[(df["image_coherence"] >= min_coherence) & (df["image_support"] >= min_support)
            & np.isfinite(df["image_angle"])]
    out = {"row_fields_total": int(len(df)), "row_fields_evaluated": int(len(ev)),
           "row_direction_agreement": None, "row_direction_mean_cos": None,
           "row_direction_median_error_deg": None,
           "per_field": [{k: (None if isinstance(v, float) and not np.isfinite(v) else
                              (int(v) if k in ("field_id", "pixels") else float(v)))
                          for k, v in r.items()} for r in df.to_dict("records")]}
    if len(ev) == 0:
        return out
    w = ev["pixels"].to_numpy(float)
    delta = ev["delta_deg"].to_numpy(float)
    seen = ((ev["render_coherence"].to_numpy(float) >= min_coherence)
            & (ev["render_support"].to_numpy(float) >= min_support) & np.isfinite(delta))
    ok = seen & (np.nan_to_num(delta, nan=90.0) <= tolerance_deg)
    # a render without visible rows scores 0 (it does not agree), as in the share above
    cosd = np.where(seen, np.abs(np.cos(np.radians(np.nan_to_num(delta, nan=90.0)))), 0.0)
    out["row_direction_agreement"] = float((w * ok).sum() / w.sum())
    out["row_direction_mean_cos"] = float((w * cosd).sum() / w.sum())
    out["row_direction_median_error_deg"] = float(np.median(np.nan_to_num(delta, nan=90.0)))
    return out


# ============================================================================ trees and roads


def _otsu(values: np.ndarray) -> float:
    """Otsu's (1979) threshold of 0-255 values: dark class ``<= t`` maximises the
    between-class variance; among equal maxima the middle one is taken."""
    v = np.clip(np.round(np.asarray(values, np.float64)), 0, 255).astype(np.int64).ravel()
    if v.size == 0:
        return math.nan
    hist = np.bincount(v, minlength=256).astype(np.float64)
    p = hist / hist.sum()
    w0 = np.cumsum(p)
    mu = np.cumsum(p * np.arange(256))
    w1 = 1.0 - w0
    with np.errstate(invalid="ignore", divide="ignore"):
        sb = (mu[-1] * w0 - mu) ** 2 / (w0 * w1)
    sb = np.where((w0 > 0) & (w1 > 0), sb, -1.0)
    if sb.max() < 0:
        return math.nan  # one single value: no split
    best = np.flatnonzero(sb >= sb.max() * (1 - 1e-12))
    return float(best[len(best) // 2])


def canopy_mask(rgb, region=None, *, threshold: float | None = None, veg_min: float = 0.02) -> tuple[np.ndarray, float]:
    """Tree canopy pixels: green and darker than ``threshold`` (luminance 0-255).

    A pixel is canopy when its rounded luminance is ``<= threshold``; ``threshold`` None:
    Otsu's threshold of the luminance of the green pixels in ``region``
    (all pixels if None).  Returns ``(mask, threshold)``; the mask is False outside ``region``.
    """
    a = _as_rgb(rgb, "image").astype(np.float32)
    reg = np.ones(a.shape[:2], bool) if region is None else np.asarray(region, bool)
    if reg.shape != a.shape[:2]:
        raise InputError("region", f"mask shape {reg.shape} differs from the image's {a.shape[:2]}")
    r, g, b = a[..., 0], a[..., 1], a[..., 2]
    exg = (2 * g - r - b) / (r + g + b + 1e-6)
    lum = 0.299 * r + 0.587 * g + 0.114 * b
    veg = (exg > veg_min) & reg
    if threshold is None:
        threshold = _otsu(lum[veg]) if veg.sum() >= 16 else math.nan
    if not np.isfinite(threshold):
        return np.zeros(a.shape[:2], bool), float("nan")
    # Otsu's classes as cv2 forms them: dark = rounded luminance <= threshold
    return veg & (np.round(lum) <= threshold), float(threshold)


def tree_cover_agreement(render, image, region=None, *, veg_min: float = 0.02) -> dict:
    """IoU of the canopy masks of render and image (one detector, threshold fixed on the image).

    Returns ``tree_cover_iou`` (None when neither shows canopy), ``tree_cover_image`` and
    ``tree_cover_render`` (canopy share of ``region``) and the threshold used.
    """
    a, b, region = _check_pair(render, image, region)
    mi, thr = canopy_mask(b, region, veg_min=veg_min)
    if not np.isfinite(thr):
        return {"tree_cover_iou": None, "tree_cover_image": 0.0, "tree_cover_render": None, "canopy_threshold": None}
    mr, _ = canopy_mask(a, region, threshold=thr, veg_min=veg_min)
    n = float(region.sum()) if region is not None else float(mi.size)
    union = int((mi | mr).sum())
    return {"tree_cover_iou": float((mi & mr).sum() / union) if union else None,
            "tree_cover_image": float(mi.sum() / max(n, 1.0)), "tree_cover_render": float(mr.sum() / max(n, 1.0)),
            "canopy_threshold": float(thr)}


def road_overlap(pred, reference, pixel_size: float, *, tol_m: float = 3.0, region=None) -> dict:
    """Relaxed precision / recall / F1 and IoU of a road mask against a reference road mask.

    Returns ``road_precision``, ``road_recall``, ``road_f1`` (None where undefined) and
    ``road_iou``.
    """
    p = np.asarray(pred, bool)
    r = np.asarray(reference, bool)
    if p.shape != r.shape:
        raise InputError("road mask", f"shapes differ: {p.shape} vs {r.shape}")
    if region is not None:
        reg = np.asarray(region, bool)
        p, r = p & reg, r & reg
    tol = max(0, int(round(tol_m / pixel_size)))
    k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * tol + 1, 2 * tol + 1))
    rd = cv2.dilate(r.astype(np.uint8), k).astype(bool)
    pd_ = cv2.dilate(p.astype(np.uint8), k).astype(bool)
    prec = float((p & rd).sum() / p.sum()) if p.any() else None
    rec = float((r & pd_).sum() / r.sum()) if r.any() else None
    f1 = (2 * prec * rec / (prec + rec)) if prec is not None and rec is not None and prec + rec > 0 else None
    union = int((p | r).sum())
    return {"road_precision": prec, "road_recall": rec, "road_f1": f1,
            "road_iou": float((p & r).sum() / union) if union else None}


# ============================================================================ one call


_MS_SSIM_WEIGHTS = (0.0448, 0.2856, 0.3001, 0.2363, 0.1333)


def masked_ms_ssim(render, image, mask, *, min_pixels: int = 4) -> float | None:
    """5-scale MS-SSIM of two images restricted to ``mask`` (a field), or None when too small.

    Per scale ``j`` the SSIM statistics use the standard 11 px Gaussian window (sigma 1.5,
    ``C1 = (0.01 L)^2``, ``C2 = (0.03 L)^2``, per colour channel, reflected at the borders);
    the contrast-structure map ``cs_j`` (scales 1-4) and the SSIM map (scale 5) are averaged
    over the mask pixels (the mask is 2x2-averaged with the images and kept where >= 0.5).
    ``MS-SSIM = prod_j relu(cs_j)^w_j * relu(ssim_5)^w_5`` with Wang et al.'s weights, as in
    pytorch-msssim.  Outside the mask both images get the image's mean colour over the mask,
    so the neighbours of a field (other fields, roads) do not enter its score.  None when the mask has fewer than ``min_pixels`` pixels at the coarsest
    scale (a field under ~32 px a side).
    """
    a = np.asarray(render, np.float32)[..., :3]
    b = np.asarray(image, np.float32)[..., :3]
    m = np.asarray(mask, np.float32)
    if a.shape != b.shape or m.shape != a.shape[:2]:
        raise InputError("mask", f"shapes {a.shape}, {b.shape} and mask {m.shape} do not match")
    inside = m >= 0.5
    if inside.any() and not inside.all():  # the surroundings are the same in both: only the field counts
        fill = b[inside].mean(axis=0)
        a, b = a.copy(), b.copy()
        a[~inside] = fill
        b[~inside] = fill
    c1, c2 = (0.01 * 255.0) ** 2, (0.03 * 255.0) ** 2
    vals = []
    for j in range(len(_MS_SSIM_WEIGHTS)):
        sel = m >= 0.5
        if int(sel.sum()) < min_pixels:
            return None

        def g(x):
            return cv2.GaussianBlur(x, (11, 11), 1.5, borderType=cv2.BORDER_REFLECT)

        mu_a, mu_b = g(a), g(b)
        saa, sbb, sab = g(a * a) - mu_a ** 2, g(b * b) - mu_b ** 2, g(a * b) - mu_a * mu_b
        cs = (2 * sab + c2) / (saa + sbb + c2)
        if j < len(_MS_SSIM_WEIGHTS) - 1:
            vals.append(float(cs[sel].mean()))
            h, w = a.shape[:2]
            if min(h, w) < 2:
                return None
            h2, w2 = h // 2 * 2, w // 2 * 2
            a = cv2.resize(a[:h2, :w2], (w2 // 2, h2 // 2), interpolation=cv2.INTER_AREA)
            b = cv2.resize(b[:h2, :w2], (w2 // 2, h2 // 2), interpolation=cv2.INTER_AREA)
            m = cv2.resize(m[:h2, :w2], (w2 // 2, h2 // 2), interpolation=cv2.INTER_AREA)
        else:
            ssim_map = (2 * mu_a * mu_b + c1) / (mu_a ** 2 + mu_b ** 2 + c1) * cs
            vals.append(float(ssim_map[sel].mean()))
    return float(np.prod([max(v, 0.0) ** w for v, w in zip(vals, _MS_SSIM_WEIGHTS)]))


def _local_std(gray: np.ndarray, k: int) -> np.ndarray:
    mu = cv2.blur(gray, (k, k), borderType=cv2.BORDER_REFLECT)
    mu2 = cv2.blur(gray * gray, (k, k), borderType=cv2.BORDER_REFLECT)
    return np.sqrt(np.maximum(mu2 - mu * mu, 0.0))


def field_texture_by_class(render, image, field_ids, field_crop: Mapping, pixel_size: float, *,
                           valid=None, window_m: float = 5.0, edge_margin_m: float = 3.0) -> dict:
    """Per crop class: local-standard-deviation sums of render and image and per-field MS-SSIM
    (module docstring, *Field texture*), as pooled sums so tiles and scenes can be combined.

    Returns ``{crop: {"render_std": sum, "image_std": sum, "pixels": n, "field_texture_ratio":
    render_std / image_std, "ms_ssim_area": sum of MS-SSIM x field pixels, "ms_ssim_pixels": n,
    "field_ms_ssim": area-weighted mean or None, "fields": n}}``; fields whose crop is unknown
    count as ``"unknown"``.
    """
    a, b, valid = _check_pair(render, image, valid)
    ids = np.asarray(field_ids)
    if ids.shape != a.shape[:2]:
        raise InputError("field_ids", f"shape {ids.shape} does not match the render {a.shape[:2]}")
    if not (pixel_size and pixel_size > 0):
        raise InputError("pixel_size", f"must be > 0, got {pixel_size}")
    k = max(3, int(round(window_m / pixel_size)) | 1)
    ga, gb = _gray(a).astype(np.float32), _gray(b).astype(np.float32)
    sa, sb = _local_std(ga, k), _local_std(gb, k)
    r = max(1, int(round(edge_margin_m / pixel_size)) + k // 2)
    se = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1))
    ok = np.ones(ids.shape, bool) if valid is None else np.asarray(valid, bool)
    out: dict = {}
    from scipy import ndimage

    objs = ndimage.find_objects(np.where(ok & (ids > 0), ids, 0).astype(np.int64))
    H, W = ids.shape
    for i, sl in enumerate(objs):
        if sl is None:
            continue
        fid = i + 1
        r0, r1 = max(0, sl[0].start - r), min(H, sl[0].stop + r)
        c0, c1 = max(0, sl[1].start - r), min(W, sl[1].stop + r)
        fm = (ids[r0:r1, c0:c1] == fid) & ok[r0:r1, c0:c1]
        inner = cv2.erode(np.pad(fm, r).astype(np.uint8), se)[r:-r, r:-r].astype(bool)
        if not inner.any():
            continue
        crop = field_crop.get(fid)
        d = out.setdefault(str(crop) if isinstance(crop, str) else "unknown",
                           {"render_std": 0.0, "image_std": 0.0, "pixels": 0, "ms_ssim_area": 0.0,
                            "ms_ssim_pixels": 0, "fields": 0})
        d["render_std"] += float(sa[r0:r1, c0:c1][inner].sum())
        d["image_std"] += float(sb[r0:r1, c0:c1][inner].sum())
        d["pixels"] += int(inner.sum())
        d["fields"] += 1
        ms = masked_ms_ssim(a[r0:r1, c0:c1], b[r0:r1, c0:c1], fm)
        if ms is not None:
            d["ms_ssim_area"] += ms * int(fm.sum())
            d["ms_ssim_pixels"] += int(fm.sum())
    return {c: finish_field_texture(d) for c, d in sorted(out.items())}


def finish_field_texture(d: dict) -> dict:
    """The ratio and mean MS-SSIM of pooled :func:`field_texture_by_class` sums."""
    d = dict(d)
    d["field_texture_ratio"] = d["render_std"] / d["image_std"] if d["image_std"] > 0 else None
    d["field_ms_ssim"] = d["ms_ssim_area"] / d["ms_ssim_pixels"] if d["ms_ssim_pixels"] else None
    return d


def fidelity_metrics(render, image, *, pixel_size: float, core: tuple[slice, slice] | None = None,
                     valid=None, field_ids=None, tree_region_ids=None, road_pred=None, road_reference=None,
                     water_mask=None, lpips: LPIPS | None = None, lpips_note: str | None = None,
                     row_tolerance_deg: float = 10.0, row_min_coherence: float = 0.1,
                     row_min_support: float = 0.3, tree_margin_m: float = 5.0) -> dict:
    """Every Table-2 measure and the structural measures of one render against its image.

    Parameters
    ----------
    render : ndarray (H, W, 3) uint8
        The top-down render (same grid as ``image`` or as its core).
    image : ndarray (H, W, 3) uint8
        The imagery (tile + halo or core).
    pixel_size : float
    core : (row slice, col slice), optional
        Tile core inside ``image``; metrics are computed there only.
    valid, field_ids, tree_region_ids, road_pred, road_reference : ndarray, optional
        Image-sized masks: data pixels; field ids (0 = no field) for the row directions and
        to exclude fields from the tree cover; tree region ids (0 = none): the tree cover is
        compared within these regions grown by ``tree_margin_m`` (else over all non-field
        pixels); rendered and reference road masks.
    water_mask : ndarray bool, optional
        The water layer: left out of the tree cover, ``water_delta_e`` measured on it.
    lpips : LPIPS, optional
        When None, ``lpips`` is None and ``lpips_note`` says why.

    Returns
    -------
    dict of plain floats / None (JSON-ready): ``psnr, ssim, ms_ssim, lpips,
    row_direction_agreement, row_direction_mean_cos, row_direction_median_error_deg,
    row_fields_evaluated, tree_cover_iou, tree_cover_image, tree_cover_render, road_*,
    water_share, water_delta_e``,
    ``core_shape`` and ``notes``.
    """
    render, image, valid, field_ids, tree_region_ids, road_pred, road_reference, water_mask = align_to_core(
        render, image, core, valid, field_ids, tree_region_ids, road_pred, road_reference, water_mask)
    a, b, valid = _check_pair(render, image, valid)
    notes = []
    out: dict = {"core_shape": [int(a.shape[0]), int(a.shape[1])]}
    p = psnr(a, b, valid)
    out["psnr"] = p if np.isfinite(p) else float("inf")
    out["ssim"] = ssim(a, b, valid) if min(a.shape[:2]) >= 11 else None
    if min(a.shape[:2]) >= MS_SSIM_MIN_SIDE:
        out["ms_ssim"] = ms_ssim(a, b, valid)
    else:
        out["ms_ssim"] = None
        notes.append(f"MS-SSIM not defined for a {a.shape[0]}x{a.shape[1]} px core (needs > "
                     f"{MS_SSIM_MIN_SIDE - 1} px a side); see 'ssim'")
    if lpips is not None:
        out["lpips"] = lpips(a, b, valid)
    else:
        out["lpips"] = None
        notes.append(lpips_note or "LPIPS unavailable: no local weights configured")
    region = valid.copy() if valid is not None else np.ones(a.shape[:2], bool)
    if field_ids is not None:
        fid = np.where(region, np.asarray(field_ids), 0)
        rd = row_direction_agreement(a, b, fid, pixel_size, tolerance_deg=row_tolerance_deg,
                                     min_coherence=row_min_coherence, min_support=row_min_support)
        out.update({k: v for k, v in rd.items() if k != "per_field"})
        out["row_per_field"] = rd["per_field"]
        region &= np.asarray(field_ids) == 0
    else:
        out.update(row_direction_agreement=None, row_direction_mean_cos=None, row_direction_median_error_deg=None,
                   row_fields_evaluated=0)
        notes.append("no field ids given: row-direction agreement not computed")
    if tree_region_ids is not None:
        t = np.asarray(tree_region_ids) > 0
        r = max(1, int(round(tree_margin_m / pixel_size)))
        t = cv2.dilate(t.astype(np.uint8), cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1)))
        region &= t.astype(bool)
    if water_mask is not None:
        wet = np.asarray(water_mask, bool)
        if wet.shape != a.shape[:2]:
            raise InputError("water_mask", f"shape {wet.shape} does not match the render {a.shape[:2]}")
        region &= ~wet
        if valid is not None:
            wet = wet & np.asarray(valid, bool)
        out["water_share"] = float(wet.mean())
        if wet.any():
            la = cv2.cvtColor(np.ascontiguousarray(a[..., :3]).astype(np.float32) / 255.0, cv2.COLOR_RGB2LAB)
            lb = cv2.cvtColor(np.ascontiguousarray(b[..., :3]).astype(np.float32) / 255.0, cv2.COLOR_RGB2LAB)
            out["water_delta_e"] = float(np.linalg.norm(la[wet] - lb[wet], axis=1).mean())
        else:
            out["water_delta_e"] = None
    else:
        out.update(water_share=None, water_delta_e=None)
    out.update(tree_cover_agreement(a, b, region))
    if road_pred is not None and road_reference is not None:
        out.update(road_overlap(road_pred, road_reference, pixel_size, region=valid))
    else:
        out.update(road_precision=None, road_recall=None, road_f1=None, road_iou=None)
    out["notes"] = notes
    return out


def summarise_metrics(per_tile: Mapping[str, Mapping], keys=("psnr", "ssim", "ms_ssim", "lpips",
                                                          "row_direction_agreement", "tree_cover_iou",
                                                          "road_f1")) -> dict:
    """Region summary of per-tile metric dicts: mean, min, max and count of each key.

    PSNR is averaged as the PSNR of the mean MSE when all tiles have equal size would be
    the pixel-pooled value; here the plain mean of tile PSNRs is reported (as in Table 2,
    an average over scenes) and ``inf`` tiles are excluded from it.
    """
    out: dict = {"tiles": len(per_tile)}
    for k in keys:
        vals = [float(m[k]) for m in per_tile.values() if m.get(k) is not None and np.isfinite(float(m[k]))]
        out[k] = ({"mean": float(np.mean(vals)), "min": float(np.min(vals)), "max": float(np.max(vals)),
                   "count": len(vals)} if vals else {"mean": None, "min": None, "max": None, "count": 0})
    return out


# ============================================================================ ablations


class PLMSwitches(BaseModel):
    """Which procedural layout models (PLMs) are on: the ablations of Table 2 as configuration.

    Attributes
    ----------
    crop_layout : bool
        Off ("w/o crop layout"): dense rows do not take their direction from the image: the
        orientation map and the traced/deformed strands are replaced by one direction per
        field (``layout_orientation``: ``'random'`` - seeded per field - or ``'fixed'`` at
        ``fixed_angle_deg``) before the same dense sampler of sec. 5.2.2 runs; ``'boundary'``
        feeds the field PLM an orientation map without confidence, so every field takes its
        no-signal fallback (rows along the longest boundary).
    crop_vitality : bool
        Off ("w/o crop vitality"): the vitality map is replaced by one constant value
        (``constant_vitality``, default the tile's mean vitality over fields), so every
        plant of a crop gets the same growth stage and size.
    trees_plm : bool
        Off ("w/o trees"): the colour-cluster multinomial draw of eq. (5)-(6) and the line
        rule are replaced by uniform positions over all tree masks (one cluster, weight 1),
        with the same number of trees and crown size as the full PLM.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    crop_layout: bool = True
    crop_vitality: bool = True
    trees_plm: bool = True
    layout_orientation: Literal["random", "fixed", "boundary"] = "random"
    fixed_angle_deg: float = Field(0.0, ge=0.0, lt=180.0)
    constant_vitality: float | None = Field(None, ge=0.0, le=1.0)


#: the name the issue uses
AblationConfig = PLMSwitches

#: Table 2 rows that are the full pipeline with switches (the baseline is a separate method)
VARIANTS: dict[str, PLMSwitches] = {
    "ours": PLMSwitches(),
    "no_crop_layout": PLMSwitches(crop_layout=False),
    "no_vitality": PLMSwitches(crop_vitality=False),
    "no_trees": PLMSwitches(trees_plm=False),
}

VARIANT_LABELS = {
    "baseline": "Baseline",
    "ours": "Ours",
    "no_crop_layout": "Ours w/o crop layout",
    "no_vitality": "Ours w/o crop vitality",
    "no_trees": "Ours w/o trees",
}


def field_angles_for_ablation(field_ids, switches: PLMSwitches, seed: int = 0,
                              tile_key: str = "") -> dict[int, float] | None:
    """One row direction per field for the "w/o crop layout" ablation (radians mod pi).

    Random angles are drawn from ``seeding.rng(seed, tile_key, "ablation_layout", field_id)``
    (deterministic, independent of the field order).  None for ``layout_orientation =
    'boundary'`` (the pipeline's own no-signal fallback decides).
    """
    if switches.layout_orientation == "boundary":
        return None
    ids = [int(f) for f in np.unique(np.asarray(field_ids)) if f > 0]
    if switches.layout_orientation == "fixed":
        a = math.radians(switches.fixed_angle_deg) % math.pi
        return {f: a for f in ids}
    return {f: float(_rng(seed, tile_key, "ablation_layout", f).uniform(0.0, math.pi)) for f in ids}


def layout_without_image_rows(field_ids, pixel_size: float, field_crop: Mapping, crop_table: Mapping,
                              angles: Mapping[int, float] | None, params=None, valid=None, overrides=None,
                              rgb=None):
    """Field layout with the image's row directions switched off ("w/o crop layout").

    ``angles`` given (``layout_orientation`` 'random' or 'fixed'): the orientation map of
    sec. 5.2.1 is replaced by the constant ``angles[field_id]`` and the reference set
    (traced and deformed strands) is empty; the dense strands then come from the same
    iterative sampler :func:`farm_pipeline.fields.dense.dense_strands`, with the spacing and
    size checks of :func:`farm_pipeline.fields.layout.field_checks` - what
    :func:`~farm_pipeline.fields.layout.layout_fields` uses.

    ``angles`` None ('boundary'): :func:`~farm_pipeline.fields.layout.layout_fields` itself
    runs with an orientation map of zero confidence as its input, so every field takes its
    pipeline's no-signal fallback (rows along the longest boundary).  ``rgb`` is needed then.

    Returns a :class:`~farm_pipeline.fields.layout.FieldLayout` that
    :func:`~farm_pipeline.fields.layout.field_crop_instances` consumes unchanged.
    """
    import pandas as pd

    from farm_pipeline.fields.dense import dense_strands
    from farm_pipeline.fields.layout import FieldLayout, FieldPLMParams, field_checks, layout_fields

    p = params or FieldPLMParams()
    ids = np.asarray(field_ids)
    if valid is not None:
        ids = np.where(np.asarray(valid, bool), ids, 0)
    if not pixel_size or pixel_size <= 0:
        raise InputError("pixel_size", f"must be > 0, got {pixel_size!r}")
    if angles is None:
        if rgb is None:
            raise InputError("rgb", "the 'boundary' layout ablation runs layout_fields and needs the image")
        zero = np.zeros(ids.shape, np.float32)
        # no image signal at all: neither the orientation map nor the field-wide dominant direction
        p_nosignal = p.model_copy(update={"straight_rows": False})
        return layout_fields(rgb, ids, pixel_size, dict(field_crop), dict(crop_table), p_nosignal, valid=valid,
                             orientation=(zero, zero), overrides=overrides)
    px = float(pixel_size)
    H, W = ids.shape
    angle = np.zeros((H, W), np.float32)
    conf = np.zeros((H, W), np.float32)
    strands, rows = [], []
    checks = field_checks(ids, px, dict(field_crop), dict(crop_table), p, overrides)
    for fid in sorted(checks):
        area_m2, sub, spacing_px, k, (r0, r1, c0, c1), width_m, need_w, ok = checks[fid]
        th = float(angles.get(fid, 0.0)) % math.pi
        rec = dict(field_id=fid, subcategory=sub, area_m2=area_m2, orientation_source="ablation_constant",
                   confidence=np.nan, coherence=np.nan, mean_angle=th, spacing_px=spacing_px, rows_per_strand=k,
                   n_sparse=0, n_deformed=0, n_dense=0, rounds=0, note="w/o crop layout: one direction per field")
        rows.append(rec)
        if not ok:
            rec["orientation_source"] = "none"
            rec["note"] = "field too small or too thin for a row"
            continue
        fm = ids[r0:r1, c0:c1] == fid
        angle[r0:r1, c0:c1][fm] = th
        res = dense_strands(fm, [], spacing_px, p.dense, fallback_angle=th)
        off = np.array([c0, r0], float)
        strands += [(fid, "dense", s + off) for s in res.strands]
        rec["n_dense"], rec["rounds"] = len(res.strands), res.rounds
    summary = pd.DataFrame(rows, columns=["field_id", "subcategory", "area_m2", "orientation_source", "confidence",
                                          "coherence", "mean_angle", "spacing_px", "rows_per_strand", "n_sparse",
                                          "n_deformed", "n_dense", "rounds", "note"])
    return FieldLayout(angle, conf, strands, summary, {})


def switch_vitality(vitality, switches: PLMSwitches):
    """The vitality map the crop instances see: unchanged, or one constant ("w/o crop vitality").

    The constant (``switches.constant_vitality``, default the mean of the map over its finite
    pixels, 0.5 if none) replaces every finite pixel; NaN (no vitality: harvested land, bare
    soil, outside fields) stays NaN.
    """
    if vitality is None or switches.crop_vitality:
        return vitality
    v = np.asarray(vitality, np.float32)
    fin = np.isfinite(v)
    c = switches.constant_vitality
    if c is None:
        c = float(v[fin].mean()) if fin.any() else 0.5
    return np.where(fin, np.float32(c), np.float32(np.nan)).astype(np.float32)


def switch_tree_params(params, region_kinds: Mapping[int, str], switches: PLMSwitches,
                       full_info: Mapping | None = None):
    """Tree parameters and region kinds for the tree stage under ``switches``.

    With the tree PLM off: one colour cluster of weight 1 (so eq. (5)-(6) reduce to a
    uniform draw over the whole mask), every tree region treated as a uniform area (no line
    rule), and - from ``full_info`` (the ``info`` of the full PLM's placement) - the same
    number of trees and the same crown radius, so only the positions differ.

    Returns
    -------
    (TreeParams, dict region_id -> kind)
    """
    from farm_pipeline.environment.trees import TreeParams

    p = params or TreeParams()
    if switches.trees_plm:
        return p, dict(region_kinds)
    upd: dict = {"k": 1, "weights": (1.0,)}
    if full_info:
        # trees placed over tile + halo by the full PLM (before the core filter)
        if "cluster_trees" in full_info or "line_trees" in full_info:
            upd["n_trees"] = int(full_info.get("cluster_trees", 0)) + int(full_info.get("line_trees", 0))
        elif full_info.get("trees") is not None:
            upd["n_trees"] = int(full_info["trees"])
        if full_info.get("crown_radius_m") is not None:
            upd["crown_radius_m"] = float(full_info["crown_radius_m"])
    return p.model_copy(update=upd), {int(k): "clustered" for k in region_kinds}
