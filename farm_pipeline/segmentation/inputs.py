"""Checks of a detector's raster inputs, shared by the layer detectors (water, built-up areas).

One place for what every per-pixel detector of this package expects: an (H, W, 3+) uint8 image,
a positive pixel size, and optional (H, W) masks / bands aligned with it.  A bad input is an
:class:`~farm_pipeline.core.errors.InputError` naming the argument, never a numpy broadcast error
deep inside a detector.
"""

from __future__ import annotations

import cv2
import numpy as np

from farm_pipeline.core.errors import InputError


def image_inputs(rgb, pixel_size, valid=None, **aligned):
    """``(img, H, W, pixel_size, valid)`` after checking ``rgb`` (uint8, (H, W, >=3)), the pixel
    size (finite, > 0) and that ``valid`` and every array of ``aligned`` (``None`` = absent) is
    (H, W); ``valid`` defaults to all True."""
    img = np.asarray(rgb)
    if img.ndim != 3 or img.shape[2] < 3:
        raise InputError("rgb", f"expected an (H, W, 3) image, got shape {img.shape}")
    if img.dtype != np.uint8:
        raise InputError("rgb", f"expected uint8, got {img.dtype}")
    H, W = img.shape[:2]
    ps = float(pixel_size)
    if not np.isfinite(ps) or ps <= 0:
        raise InputError("pixel_size", f"must be positive, got {pixel_size!r}")
    ok = np.ones((H, W), bool) if valid is None else np.asarray(valid, bool)
    for name, a in (("valid", ok), *aligned.items()):
        if a is not None and np.asarray(a).shape != (H, W):
            raise InputError(name, f"shape {np.asarray(a).shape} does not match the image {(H, W)}")
    return img, H, W, ps, ok


def disk(r_px: int) -> np.ndarray:
    """A filled disc structuring element of radius ``r_px`` pixels (OpenCV ellipse kernel)."""
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r_px + 1, 2 * r_px + 1))
