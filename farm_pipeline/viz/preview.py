"""Small previews for the Dagster UI (Markdown metadata with an embedded image).

The Dagster UI shows images only through Markdown metadata, and every metadata value is stored
in the run's event log (with the step output and again with the materialisation) and in the
instance index. A preview is therefore a thumbnail of at most :data:`THUMB_PX` pixels encoded as
JPEG (:func:`jpeg_markdown`, a few KB), not a PNG of the tile.
"""

from __future__ import annotations

import base64

import cv2
import numpy as np

__all__ = ["THUMB_PX", "thumbnail", "png_bytes", "png_markdown", "jpeg_bytes", "jpeg_markdown", "colorize_labels", "overlay", "scalar_to_rgb"]


def thumbnail(img: np.ndarray, max_size: int = 320) -> np.ndarray:
    """Downscale an (H, W[, 3]) image so its longer side is at most ``max_size``."""
    h, w = img.shape[:2]
    f = max_size / max(h, w)
    if f >= 1:
        return img
    return cv2.resize(img, (max(1, int(w * f)), max(1, int(h * f))), interpolation=cv2.INTER_AREA)


def png_bytes(img: np.ndarray) -> bytes:
    """PNG encoding of an RGB (H, W, 3) or grey (H, W) uint8 image."""
    a = np.asarray(img)
    if a.dtype != np.uint8:
        a = np.clip(a, 0, 255).astype(np.uint8)
    if a.ndim == 3:
        a = cv2.cvtColor(a[..., :3], cv2.COLOR_RGB2BGR)
    ok, buf = cv2.imencode(".png", a)
    if not ok:
        raise ValueError("PNG encoding failed")
    return buf.tobytes()


def png_markdown(img: np.ndarray, alt: str = "preview", max_size: int = 320) -> str:
    """Markdown with the image embedded as a data URI (shown by the Dagster UI)."""
    b64 = base64.b64encode(png_bytes(thumbnail(img, max_size))).decode("ascii")
    return f"![{alt}](data:image/png;base64,{b64})"


#: longer side of a metadata thumbnail, pixels
THUMB_PX = 144
#: JPEG quality of a metadata thumbnail
THUMB_QUALITY = 60


def jpeg_bytes(img: np.ndarray, quality: int = THUMB_QUALITY) -> bytes:
    """Baseline JPEG encoding of an RGB (H, W, 3) or grey (H, W) uint8 image (deterministic)."""
    a = np.asarray(img)
    if a.dtype != np.uint8:
        a = np.clip(a, 0, 255).astype(np.uint8)
    if a.ndim == 3:
        a = cv2.cvtColor(np.ascontiguousarray(a[..., :3]), cv2.COLOR_RGB2BGR)
    ok, buf = cv2.imencode(".jpg", a, [cv2.IMWRITE_JPEG_QUALITY, int(quality), cv2.IMWRITE_JPEG_OPTIMIZE, 1])
    if not ok:
        raise ValueError("JPEG encoding failed")
    return buf.tobytes()


def jpeg_markdown(img: np.ndarray, alt: str = "preview", max_size: int = THUMB_PX,
                  quality: int = THUMB_QUALITY) -> str:
    """Markdown with a JPEG thumbnail (longer side <= ``max_size``) embedded as a data URI."""
    b64 = base64.b64encode(jpeg_bytes(thumbnail(img, max_size), quality)).decode("ascii")
    return f"![{alt}](data:image/jpeg;base64,{b64})"


def colorize_labels(labels: np.ndarray, seed: int = 0) -> np.ndarray:
    """Random but stable colours for an integer label image (0 stays black)."""
    labels = np.asarray(labels)
    n = int(labels.max()) + 1 if labels.size else 1
    rs = np.random.default_rng(seed)
    lut = rs.integers(40, 256, size=(max(n, 1), 3), dtype=np.uint8)
    lut[0] = 0
    return lut[np.clip(labels, 0, n - 1)]


def overlay(rgb: np.ndarray, colours: np.ndarray, alpha: float = 0.45, mask: np.ndarray | None = None) -> np.ndarray:
    """Blend ``colours`` over ``rgb`` (where ``mask``, default everywhere)."""
    out = rgb[..., :3].astype(np.float32).copy()
    col = colours.astype(np.float32)
    m = np.ones(rgb.shape[:2], bool) if mask is None else mask.astype(bool)
    out[m] = (1 - alpha) * out[m] + alpha * col[m]
    return out.clip(0, 255).astype(np.uint8)


def scalar_to_rgb(values: np.ndarray, vmin: float | None = None, vmax: float | None = None) -> np.ndarray:
    """Map a scalar field to a colour ramp (cv2 VIRIDIS); NaN shows black."""
    v = np.asarray(values, dtype=np.float32)
    fin = np.isfinite(v)
    if not fin.any():
        return np.zeros(v.shape + (3,), np.uint8)
    lo = float(np.nanmin(v)) if vmin is None else vmin
    hi = float(np.nanmax(v)) if vmax is None else vmax
    g = np.zeros(v.shape, np.uint8)
    g[fin] = np.clip((v[fin] - lo) / max(hi - lo, 1e-9) * 255, 0, 255).astype(np.uint8)
    rgb = cv2.cvtColor(cv2.applyColorMap(g, cv2.COLORMAP_VIRIDIS), cv2.COLOR_BGR2RGB)
    rgb[~fin] = 0
    return rgb
