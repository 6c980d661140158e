"""Appearance of a crop's plants seen from above, and vitality calibrated against it (sec. 5.3).

The paper reads a plant's vitality ``v = Vitality(x, y)`` from the colour of the field and
lets it select the growth stage and size of the plant's model ("crop size and growth
stage"; fig. 7).  With the paper's Decolorize tone (:func:`farm_pipeline.fields.vitality.decolorize`)
the tone is normalised field by field, so a uniform field is stretched to the whole range
and the models' colour and cover need not match what the image shows.  This module closes
that loop with the plant models themselves (analysis by synthesis):

1. :func:`appearance_curve` *measures*, for each crop, what the full pipeline draws at a
   vitality ``v``: plants laid by :func:`farm_pipeline.fields.placement.place_plants` at the
   crop's row and plant spacing, with the stage, model, height and scale that vitality
   implies, rendered top-down by :func:`farm_pipeline.scene.render.render_topdown` over black
   and over white ground.  The renderer writes gamma-encoded fragments and averages the
   super-samples, so a pixel is linear in the ground colour ``S``::

       A(v; S) = F(v) + (1 - c(v)) * S          (F = c * mean plant colour, c = canopy cover)

   with ``F = A(v; black)`` and ``1 - c = (A(v; white) - A(v; black)) / 255``.  It is
   measured (in a short-lived child process, so no GL context stays in a pipeline worker)
   at ``K`` vitality levels once per crop and pixel size (the render's sampling
   changes how much ground small plants hide) and kept in memory and in a small JSON
   cache (``$FARM_CACHE_DIR``, default ``~/.cache/farm-scene``) keyed by everything it
   depends on.

2. :func:`calibrated_vitality` gives every field pixel the vitality whose predicted
   appearance ``A(v; S)`` is nearest (least squares in RGB) to the image colour smoothed
   over a plant's coverage area (Gaussian, sigma = ``coverage_radius_m``, at least one
   pixel), with a parabolic refinement between levels:

       v*(p) = argmin_v || A(v; S) - (G_sigma * I)(p) ||^2

   Crops are placed from that map exactly as from the paper's (the plant's vitality is its
   mean over the coverage disk).  Only one scalar per location is learned: the image's
   pixels never reach the render; the plants' own models and colours do.  Bare soil and
   harvested land get no vitality (NaN), as in the paper (fig. 4).

3. **Ripe fields** (issue 21): a crop with a ``ripe_stage`` (golden wheat, brown soybean,
   dry corn) has a second curve, measured the same way from its ripe models
   (:meth:`~farm_pipeline.core.croptable.CropParams.ripe_view`).  Each field is fitted with
   both; the fit decides where in the field (the error difference with the margin
   ``RIPE_ERROR_RATIO``, smoothed over ``RIPE_SMOOTH_M`` inside the field) its plants are
   drawn ripe, and the vitality is read from the chosen curve there.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import cv2
import numpy as np

from farm_pipeline.core.atomic import write_text_atomic
from farm_pipeline.core.errors import InputError
from farm_pipeline.core.memo import cache_root
from farm_pipeline.core.croptable import CropParams
from farm_pipeline.core.versioning import code_version

__all__ = ["AppearanceCurve", "appearance_curve", "calibrated_vitality", "APPEARANCE_VERSION", "RenderUnavailable"]


class RenderUnavailable(RuntimeError):
    """No headless GL context here, so the plants' appearance cannot be measured."""

#: bump when the measurement changes (part of the cache key)
APPEARANCE_VERSION = "1"
_LEVELS = 21
_BLOCK_PX = 32
_MIN_BLOCK_M = 8.0
_MEM: dict[str, "AppearanceCurve"] = {}


@dataclass(frozen=True)
class AppearanceCurve:
    """What the pipeline draws for one crop at vitality levels ``v`` (sRGB 0..255).

    ``plant[k]``: premultiplied plant colour F(v_k); ``bare[k]``: 1 - canopy cover at v_k.
    """

    crop: str
    v: np.ndarray
    plant: np.ndarray
    bare: np.ndarray

    def to_dict(self) -> dict:
        return {"crop": self.crop, "v": self.v.tolist(), "plant": self.plant.tolist(), "bare": self.bare.tolist()}

    @classmethod
    def from_dict(cls, d: dict) -> "AppearanceCurve":
        return cls(d["crop"], np.asarray(d["v"], float), np.asarray(d["plant"], float), np.asarray(d["bare"], float))

    def predict(self, soil) -> np.ndarray:
        """``(K, 3)`` pixel colours over ground of colour ``soil`` (3 values, 0..255)."""
        s = np.asarray(soil, np.float64).reshape(1, 3)
        return self.plant + self.bare[:, None] * s

    @property
    def cover(self) -> np.ndarray:
        return 1.0 - self.bare


@lru_cache(maxsize=1)
def _plants_source_digest() -> str:
    """The source of everything a measurement runs (plant models, plant placement, scene
    building, renderer): a change to any of them invalidates the measured curves."""
    from farm_pipeline.core import croptable
    from farm_pipeline.scene import plants
    from farm_pipeline.scene import render
    from farm_pipeline.scene import build as scene
    from farm_pipeline.fields import placement as crops

    return code_version(plants, croptable, crops, scene, render)


def _key(crop: CropParams, levels: int, pixel_size: float) -> str:
    blob = json.dumps({"crop": crop.model_dump(mode="json"), "levels": levels, "block": _BLOCK_PX,
                       "min_block_m": _MIN_BLOCK_M, "px": round(float(pixel_size), 6), "v": APPEARANCE_VERSION,
                       "plants_src": _plants_source_digest()}, sort_keys=True)
    return hashlib.sha1(blob.encode()).hexdigest()[:20]


def _measure(crop: CropParams, levels: int, pixel_size: float, seed: int = 0) -> AppearanceCurve:
    """Render ``levels`` blocks of plants at constant vitality over black and white ground.

    The render uses the tile renderer's sampling at ``pixel_size`` (``topdown_render``'s
    supersample 2): small plants cover a different share of coarse samples than of fine
    ones, so a curve is only valid at the pixel size it was measured at.
    """
    from affine import Affine

    from farm_pipeline.core.geo import GeoRaster
    from farm_pipeline.scene.render import egl_context, render_topdown
    from farm_pipeline.scene.build import build_tile_scene
    from farm_pipeline.scene.terrain import terrain_mesh
    from farm_pipeline.fields.placement import place_plants, plants_to_geodataframe

    try:
        egl_context().release()
    except Exception as exc:  # moderngl raises plain Exceptions when EGL / Mesa is missing
        raise RenderUnavailable(f"cannot measure the plant appearance: no headless GL context ({exc})") from None
    px = float(pixel_size)
    bw = max(_BLOCK_PX, int(math.ceil(_MIN_BLOCK_M / px)))
    H, W = bw, bw * levels
    x0, y0 = 500000.0, 4000000.0 + H * px
    tr = Affine(px, 0.0, x0, 0.0, -px, y0)
    crs = "EPSG:32615"
    vs = np.linspace(0.0, 1.0, levels)
    vmap = np.repeat(vs.astype(np.float32), bw)[None, :].repeat(H, 0)
    rs = crop.row_spacing_m / px
    strands = [np.array([[c, -1.0], [c, H + 1.0]]) for c in np.arange(rs / 2, W, rs)]
    df = place_plants(strands, np.ones((H, W), bool), crop, px, 1, vmap, np.random.default_rng([seed, 7]), tr, 1,
                      dem=np.zeros((H, W)))
    gdf = plants_to_geodataframe(df, crs)
    bounds = (x0, y0 - H * px, x0 + W * px, y0)
    dem = GeoRaster(np.zeros((1, H, W), np.float32), tr, crs, band_names=("elevation",))
    terrain = terrain_mesh(dem, bounds)
    out = []
    for level in (0, 255):
        ground = GeoRaster(np.full((3, H, W), level, np.uint8), tr, crs, band_names=("red", "green", "blue"))
        scene = build_tile_scene(terrain, ground=ground, crop_instances=gdf, tile_key="appearance", seed=seed,
                                 crops={crop.name: crop})
        out.append(render_topdown(scene, bounds=bounds, shape=(H, W), supersample=2,
                                  crops={crop.name: crop}).astype(np.float64))
    black, white = out
    m = max(1, bw // 5)  # skip the block borders (coverage disks straddle them)
    plant, bare = [], []
    for k in range(levels):
        sl = (slice(m, H - m), slice(k * bw + m, (k + 1) * bw - m))
        b = black[sl].reshape(-1, 3).mean(0)
        w = white[sl].reshape(-1, 3).mean(0)
        plant.append(b)
        bare.append(float(np.clip(((w - b) / 255.0).mean(), 0.0, 1.0)))
    return AppearanceCurve(crop.name, vs, np.array(plant), np.array(bare))


def _measure_isolated(crop: CropParams, levels: int, pixel_size: float) -> AppearanceCurve:
    """:func:`_measure` of one crop in a short-lived child process (see :func:`_measure_many_isolated`)."""
    return _measure_many_isolated([crop], levels, pixel_size)[0]


def _measure_many_isolated(crops: list[CropParams], levels: int, pixel_size: float) -> list[AppearanceCurve]:
    """:func:`_measure` of every crop of ``crops``, all in ONE short-lived child process.

    The vitality step runs before the torch-heavy strand deformation, often in the same
    process (in-process and dask executors run many steps in one process), and Mesa's
    llvmpipe must not share a process with a later triton import
    (:func:`farm_pipeline.scene.render.egl_context`), so the measurement keeps its GL context out
    of pipeline processes.  One child for all the crops of a tile pays the interpreter start,
    the imports and the GL context once (a child per crop cost ~3 s each, issue 19); each
    curve is the same as a child of its own would measure (every measurement seeds its own
    generator and builds its own scene).
    """
    import subprocess
    import sys
    import tempfile

    if not crops:
        return []
    with tempfile.TemporaryDirectory(prefix="farm-appearance-") as d:
        outs = [Path(d) / f"curve{i}.json" for i in range(len(crops))]
        cmd = [sys.executable, "-m", "farm_pipeline.fields.appearance", "--levels", str(levels),
               "--pixel-size", repr(float(pixel_size))]
        for crop, out in zip(crops, outs):
            cmd += ["--crop-json", json.dumps(crop.model_dump(mode="json")), "--out", str(out)]
        env = dict(os.environ)
        root = str(Path(__file__).resolve().parents[2])
        env["PYTHONPATH"] = root + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
        p = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
        if p.returncode == 3:
            raise RenderUnavailable(p.stderr.strip().splitlines()[-1] if p.stderr.strip() else "no GL context")
        if p.returncode != 0 or not all(o.is_file() for o in outs):
            raise RuntimeError(f"appearance measurement of {[c.name for c in crops]!r} failed (exit {p.returncode}): "
                               f"{p.stderr[-2000:]}")
        return [AppearanceCurve.from_dict(json.loads(o.read_text())) for o in outs]


def _main(argv=None) -> int:
    """Child entry point of :func:`_measure_many_isolated` (exit 3: no GL context).

    ``--crop-json`` and ``--out`` are given once per crop, in pairs."""
    import argparse
    import sys

    ap = argparse.ArgumentParser()
    ap.add_argument("--crop-json", required=True, action="append")
    ap.add_argument("--levels", type=int, required=True)
    ap.add_argument("--pixel-size", type=float, required=True)
    ap.add_argument("--out", required=True, action="append")
    a = ap.parse_args(argv)
    if len(a.crop_json) != len(a.out):
        ap.error("give one --out per --crop-json")
    for cj, out in zip(a.crop_json, a.out):
        crop = CropParams(**json.loads(cj))
        try:
            c = _measure(crop, a.levels, a.pixel_size)
        except RenderUnavailable as exc:
            print(str(exc), file=sys.stderr)
            return 3
        Path(out).write_text(json.dumps(c.to_dict()))
    return 0


def _cached_curve(crop: CropParams, levels: int, pixel_size: float):
    """(key, cache path, the curve from memory or the cache folder, else None)."""
    key = _key(crop, levels, pixel_size)
    if key in _MEM:
        return key, None, _MEM[key]
    path = cache_root() / "appearance" / f"{crop.name}_{key}.json"
    curve = None
    if path.is_file():
        try:
            curve = AppearanceCurve.from_dict(json.loads(path.read_text()))
        except (OSError, ValueError, KeyError):
            curve = None
    if curve is not None:
        _MEM[key] = curve
    return key, path, curve


def prefetch_curves(crops, pixel_size: float, levels: int = _LEVELS) -> None:
    """Measure the appearance curves of ``crops`` that are not cached yet, in one child process."""
    if not pixel_size or pixel_size <= 0:
        raise InputError("pixel_size", f"must be > 0, got {pixel_size!r}")
    todo, seen = [], set()
    for crop in crops:
        if crop is None or not crop.has_plants or not crop.vitality:
            continue
        key, path, curve = _cached_curve(crop, levels, pixel_size)
        if curve is None and key not in seen:
            seen.add(key)
            todo.append((key, path, crop))
    if not todo:
        return
    for (key, path, _), curve in zip(todo, _measure_many_isolated([c for _, _, c in todo], levels, pixel_size)):
        try:
            write_text_atomic(path, json.dumps(curve.to_dict()))
        except OSError:
            pass  # a read-only home only costs a re-measurement
        _MEM[key] = curve


def appearance_curve(crop: CropParams, pixel_size: float, levels: int = _LEVELS) -> AppearanceCurve | None:
    """The measured :class:`AppearanceCurve` of ``crop`` at ``pixel_size`` (None for crops without plants)."""
    if not crop.has_plants or not crop.vitality:
        return None
    if not pixel_size or pixel_size <= 0:
        raise InputError("pixel_size", f"must be > 0, got {pixel_size!r}")
    key, path, curve = _cached_curve(crop, levels, pixel_size)
    if curve is None:
        curve = _measure_isolated(crop, levels, pixel_size)
        try:
            write_text_atomic(path, json.dumps(curve.to_dict()))
        except OSError:
            pass  # a read-only home only costs a re-measurement
    _MEM[key] = curve
    return curve


#: a pixel is drawn ripe where its ripe models' fit error is below this share of the growing
#: models' (issue 21; chosen on the dev scenes 41.201467--92.079428 and 41.331528--92.025913 only)
RIPE_ERROR_RATIO = 0.8
#: the ripe / growing decision is the error difference averaged over a field's pixels with a
#: Gaussian of this sigma (m): ripe parts of a field are drawn ripe, not single pixels
RIPE_SMOOTH_M = 6.0


def calibrated_vitality(rgb: np.ndarray, field_ids: np.ndarray, field_crop: dict, crop_table: dict,
                        pixel_size: float, soil_colour=None, *,
                        field_soil: dict | None = None, return_ripe: bool = False):
    """Vitality map in [0, 1] whose plants best reproduce the field's colour (module docstring).

    Parameters
    ----------
    rgb : ndarray uint8 (H, W, 3)
    field_ids : ndarray int (H, W)
    field_crop : dict field id -> crop name
    crop_table : dict name -> CropParams
    pixel_size : float
    soil_colour : 3 floats, optional
        Ground colour under planted fields (default: the grass layer's soil colour).
    field_soil : dict field id -> 3 floats, optional
        The ground colour of individual fields instead (``classify_fields``' ``ground_*``).

    return_ripe : bool
        Also return the ripe map (issue 21): for a crop with a ``ripe_stage`` the fit is made
        twice, with the growing models' curve and with the ripe models' curve
        (:meth:`CropParams.ripe_view`); a pixel is drawn ripe (1) where the ripe curve's
        squared error, minus ``RIPE_ERROR_RATIO`` times the growing curve's, averaged over the
        field's pixels with a Gaussian of ``RIPE_SMOOTH_M``, is negative (a uniformly ripe field
        is ripe everywhere, a field ripening in parts is ripe in those parts), and its vitality
        is then the ripe curve's (the ripe models' density and colour).

    Returns
    -------
    ndarray float32 (H, W): NaN off fields, on crops without vitality and unknown crops;
    with ``return_ripe`` the tuple ``(vitality, ripe)`` (ripe: 1 / 0 where vitality is finite).
    """
    a = np.asarray(rgb)
    ids = np.asarray(field_ids)
    if a.ndim != 3 or a.shape[2] < 3 or ids.shape != a.shape[:2]:
        raise InputError("rgb/field_ids", f"expected (H, W, 3) and (H, W), got {a.shape} and {ids.shape}")
    if not pixel_size or pixel_size <= 0:
        raise InputError("pixel_size", f"must be > 0, got {pixel_size!r}")
    out = np.full(ids.shape, np.nan, np.float32)
    ripe_out = np.full(ids.shape, np.nan, np.float32)
    img = a[..., :3].astype(np.float32)
    field_soil = field_soil or {}
    if soil_colour is None:
        from farm_pipeline.environment.ground import GrassParams

        soil_colour = GrassParams().soil_colour
    flat = ids.ravel()
    order = np.argsort(flat, kind="stable")
    present = np.unique(flat[flat > 0])
    bounds = np.searchsorted(flat[order], np.stack([present, present + 1]))
    smoothed: dict[float, np.ndarray] = {}
    names = {field_crop.get(int(f)) for f in present}
    used = [crop_table.get(n) for n in sorted(n for n in names if isinstance(n, str))]
    prefetch_curves(used + [c.ripe_view() for c in used if c is not None and c.ripe_stage is not None], pixel_size)
    for i, fid in enumerate(present):
        name = field_crop.get(int(fid))
        crop = crop_table.get(name) if isinstance(name, str) else None
        curve = appearance_curve(crop, pixel_size) if crop is not None else None
        if curve is None:
            continue
        sigma = max(1.0, crop.coverage_radius_m / pixel_size)
        if sigma not in smoothed:
            ksz = int(2 * math.ceil(3 * sigma) + 1)
            smoothed[sigma] = cv2.GaussianBlur(img, (ksz, ksz), sigma).reshape(-1, 3)
        pix = order[bounds[0, i]:bounds[1, i]]
        p = smoothed[sigma][pix].astype(np.float64)  # (N, 3)
        soil = field_soil.get(int(fid), soil_colour)
        err = _fit_error(p, curve, soil)
        v = _refine_argmin(err, curve.v)
        is_ripe = np.zeros(len(pix), bool)
        if crop.ripe_stage is not None:
            rcurve = appearance_curve(crop.ripe_view(), pixel_size)
            err_r = _fit_error(p, rcurve, soil)
            is_ripe = _ripe_where(err_r.min(1) - RIPE_ERROR_RATIO * err.min(1), pix, ids.shape,
                                  RIPE_SMOOTH_M / pixel_size)
            if is_ripe.any():
                v = np.where(is_ripe, _refine_argmin(err_r, rcurve.v), v)
        out.reshape(-1)[pix] = v
        ripe_out.reshape(-1)[pix] = is_ripe.astype(np.float32)
    return (out, ripe_out) if return_ripe else out


def _ripe_where(d: np.ndarray, pix: np.ndarray, shape, sigma_px: float) -> np.ndarray:
    """Where a field's ripe models fit better: ``d`` (ripe error minus the margin times the
    growing models' error, per field pixel ``pix`` of a ``shape`` grid) averaged with a Gaussian
    of ``sigma_px`` over the field's own pixels (normalised convolution), below 0."""
    rr, cc = np.divmod(pix, shape[1])
    r0, c0 = rr.min(), cc.min()
    h, w = rr.max() - r0 + 1, cc.max() - c0 + 1
    num = np.zeros((h, w), np.float32)
    den = np.zeros((h, w), np.float32)
    num[rr - r0, cc - c0] = d
    den[rr - r0, cc - c0] = 1.0
    s = max(0.5, float(sigma_px))
    num = cv2.GaussianBlur(num, (0, 0), s, borderType=cv2.BORDER_CONSTANT)
    den = cv2.GaussianBlur(den, (0, 0), s, borderType=cv2.BORDER_CONSTANT)
    return (num[rr - r0, cc - c0] / np.maximum(den[rr - r0, cc - c0], 1e-6)) < 0


def _fit_error(p: np.ndarray, curve: AppearanceCurve, soil) -> np.ndarray:
    """Squared RGB distance ``(N, K)`` of the smoothed pixels ``p`` to the curve's levels over ``soil``."""
    pred = curve.predict(soil)  # (K, 3)
    return np.maximum((p * p).sum(1)[:, None] - 2 * p @ pred.T + (pred * pred).sum(1)[None], 0.0)


def _refine_argmin(err: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Argmin of ``err`` (N, K) over the levels ``v``, refined by a parabola through 3 levels."""
    K = err.shape[1]
    k = np.argmin(err, axis=1)
    kc = np.clip(k, 1, K - 2)
    r = np.arange(len(k))
    e0, e1, e2 = err[r, kc - 1], err[r, kc], err[r, kc + 1]
    den = e0 - 2 * e1 + e2
    with np.errstate(invalid="ignore", divide="ignore"):
        off = np.where(np.isfinite(den) & (den > 1e-12), 0.5 * (e0 - e2) / den, 0.0)
    off = np.clip(off, -1.0, 1.0)
    step = v[1] - v[0] if K > 1 else 1.0
    est = np.where((k == kc), v[kc] + off * step, v[k])
    return np.clip(est, 0.0, 1.0).astype(np.float32)


if __name__ == "__main__":
    raise SystemExit(_main())
