"""Procedural low-poly crop and tree models (paper sec. 5.3, sec. 6.1, sec. 7, Fig. 7, Fig. 12).

The paper instantiates one 3D model per crop type ``alpha`` and growth stage ``gamma``;
inside a stage the *vitality* ``v`` sampled at the planting position modulates "crop size
and leaf count" (sec. 5.3, Fig. 7: corn, stage 1 for ``v in (0, 0.3)``, stage 2 for
``v in (0.3, 1)``).  Cotton gets two models, budding and boll-opening, chosen by vitality
thresholds (sec. 7, Fig. 12).  Trees (sec. 6.1) come in several crown shapes and sizes.

Here every model is generated in code with numpy, deterministically (the only randomness is
``seeding.rng(0, "plants", model_id)``), cached with :func:`functools.lru_cache`, and kept
to a few hundred triangles.  A model is a flat-shaded triangle soup in a local frame
following glTF: metres, **+y up**, base at the origin, +x the model's forward direction.
Vertex colours are linear RGBA ``uint8`` (glTF ``COLOR_0``).

Model ids
---------
* crops: ``"{crop}_stage{s}_v{b}"`` with ``b`` in ``0..VITALITY_BINS-1`` the vitality bin
  inside the stage's interval (bigger and leafier with ``b``); ``"{crop}_stage{s}"`` is an
  alias of the middle bin.  A crop's stages and model family (:data:`MODEL_FAMILIES`:
  corn, wheat, soybean, sugarcane, cotton with stage 1 = boll-opening and stage 2 =
  budding, stubble) and its ripe / senescent stage (``ripe_stage``: golden wheat with nodding
  ears, brown soybean with pods, dry corn with hanging ears; issue 21) come from the crop registry (:mod:`farm_pipeline.core.croptable`; functions
  take a ``crops`` table, default the built-in one), so a crop declared in a region config
  with an existing family gets its own models.  ``bare_soil`` has no model.
* trees: ``"tree_{shape}_{size}"`` with shape in :data:`TREE_SHAPES` and size in
  ``("small", "large")``; each has a nominal height and crown radius that per-instance
  scales map onto the tree's measured ones.

Examples
--------
>>> m = get_model("corn_stage2_v2")
>>> 100 <= m.triangle_count <= 600
True
>>> get_model("corn_stage1_v0").leaf_count < get_model("corn_stage2_v2").leaf_count
True
>>> codes, ids = assign_crop_models(["corn", "corn", "bare_soil"], [0.1, 0.9, 0.5])
>>> [ids[c] if c >= 0 else None for c in codes]
['corn_stage1_v1', 'corn_stage2_v2', None]
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from farm_pipeline.core.croptable import NOT_CROPS, builtin_crop_table
from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.core.seeding import rng

__all__ = [
    "PlantModel",
    "MODEL_FAMILIES",
    "TREE_SHAPES",
    "TREE_SIZES",
    "VITALITY_BINS",
    "model_ids",
    "get_model",
    "crop_stage",
    "assign_crop_models",
    "assign_tree_models",
    "tree_foliage_rgb",
    "tree_tint",
    "TREE_FOLIAGE",
    "TREE_COLOR_0_RANGE",
]

#: vitality bins inside each growth stage (models per stage)
VITALITY_BINS = 3

TREE_SHAPES = ("round", "oval", "conifer", "spreading")
TREE_SIZES = {"small": (6.0, 2.0), "large": (14.0, 4.5)}  # nominal (height, crown radius) in m

#: foliage variants of the tree models (the ``leaf`` states of farm_pipeline.environment.trees)
#: -> model id suffix: green crowns, dry (yellow-brown) crowns, bare crowns (branches and a
#: thin grey-brown twig crown)
TREE_FOLIAGE = {"leaf_on": "", "dry": "_dry", "leaf_off": "_bare"}

#: sRGB crown colour of the dry and bare variants (the green ones are per shape in _build_tree)
_FOLIAGE_RGB = {"dry": (0.55, 0.45, 0.22), "leaf_off": (0.42, 0.37, 0.31)}

#: per-instance crown colour range: a tree's image colour (``crown_r/g/b``) tints its model by
#: ``image / model foliage`` (linear RGB) clipped to this range per channel
TREE_COLOR_0_RANGE = (0.5, 2.0)


@dataclass(frozen=True)
class PlantModel:
    """One shared low-poly mesh.

    Attributes
    ----------
    model_id : str
    kind : str
        ``"crop"`` or ``"tree"``.
    positions, normals : ndarray (V, 3) float32
        Local frame, metres, +y up, base at the origin.
    colors : ndarray (V, 4) uint8
        Linear RGBA vertex colours.
    indices : ndarray (T, 3) uint32
    nominal_height, nominal_radius : float
        Height and horizontal radius of the model (trees: the values per-instance scales
        are relative to).
    leaf_count : int
        Number of leaves (crops), crown lumps (trees) or stems (stubble, wheat).
    params : dict
        The parameters it was built from.
    """

    model_id: str
    kind: str
    positions: np.ndarray
    normals: np.ndarray
    colors: np.ndarray
    indices: np.ndarray
    nominal_height: float
    nominal_radius: float
    leaf_count: int
    params: dict = field(default_factory=dict)

    @property
    def triangle_count(self) -> int:
        return int(len(self.indices))

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(min, max) corners of the positions."""
        return self.positions.min(axis=0), self.positions.max(axis=0)


# ----------------------------------------------------------------------------- geometry helpers


def _srgb_to_linear(c):
    c = np.asarray(c, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


class _Soup:
    """Accumulates triangles ``(3, 3)`` with per-vertex sRGB colours."""

    def __init__(self):
        self.tris: list[np.ndarray] = []
        self.cols: list[np.ndarray] = []

    def add(self, tris: np.ndarray, cols) -> None:
        tris = np.asarray(tris, dtype=np.float64).reshape(-1, 3, 3)
        cols = np.asarray(cols, dtype=np.float64)
        if cols.shape == (3,):
            cols = np.broadcast_to(cols, (len(tris), 3, 3))
        elif cols.shape == (len(tris), 3):
            cols = np.broadcast_to(cols[:, None, :], (len(tris), 3, 3))
        self.tris.append(tris)
        self.cols.append(np.asarray(cols).reshape(len(tris), 3, 3))

    def build(self):
        tris = np.concatenate(self.tris)
        cols = np.concatenate(self.cols)
        n = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
        area = np.linalg.norm(n, axis=1)
        ok = area > 1e-10
        tris, cols, n, area = tris[ok], cols[ok], n[ok], area[ok]
        n = n / area[:, None]
        pos = tris.reshape(-1, 3).astype(np.float32)
        nor = np.repeat(n, 3, axis=0).astype(np.float32)
        lin = _srgb_to_linear(np.clip(cols.reshape(-1, 3), 0, 1))
        rgba = np.concatenate([np.round(lin * 255), np.full((len(lin), 1), 255.0)], axis=1).astype(np.uint8)
        idx = np.arange(len(pos), dtype=np.uint32).reshape(-1, 3)
        return pos, nor, rgba, idx


def _quad_tris(p00, p01, p11, p10):
    """Two triangles of a quad given corners in order (arrays (..., 3))."""
    return np.stack([np.stack([p00, p01, p11], -2), np.stack([p00, p11, p10], -2)], -3).reshape(-1, 3, 3)


def _horizontal(yaw: float) -> np.ndarray:
    """Unit horizontal direction of a yaw angle (rotation about +y, x towards -z)."""
    return np.array([np.cos(yaw), 0.0, -np.sin(yaw)])


def _leaf(soup: _Soup, base, yaw, elev, length, width, droop, cols, segments=4, fold=0.25):
    """A curved, tapered, V-folded leaf blade starting at ``base``.

    Direction turns from elevation ``elev`` down by ``droop`` (radians) along the blade.
    ``cols`` is (base colour, tip colour).
    """
    d = _horizontal(yaw)
    side = np.cross(d, [0.0, 1.0, 0.0])
    side /= np.linalg.norm(side)
    pts = [np.asarray(base, dtype=np.float64)]
    for k in range(segments):
        ang = elev - droop * (k + 0.5) / segments
        pts.append(pts[-1] + (length / segments) * (np.cos(ang) * d + np.sin(ang) * np.array([0.0, 1.0, 0.0])))
    pts = np.array(pts)
    t = np.linspace(0.0, 1.0, segments + 1)
    w = 0.5 * width * np.sin(np.pi * (0.12 + 0.88 * t))
    w[-1] = 0.0
    up = np.array([0.0, 1.0, 0.0])
    left = pts - side * w[:, None]
    right = pts + side * w[:, None]
    mid = pts + up * (fold * w[:, None])
    c0, c1 = np.asarray(cols[0], float), np.asarray(cols[1], float)
    ct = c0[None] * (1 - t[:, None]) + c1[None] * t[:, None]
    tris, tcols = [], []
    for k in range(segments):
        if k == segments - 1:
            tris += [np.stack([left[k], mid[k], pts[k + 1]]), np.stack([mid[k], right[k], pts[k + 1]])]
            tcols += [np.stack([ct[k], ct[k], ct[k + 1]])] * 2
        else:
            tris += list(_quad_tris(left[k], left[k + 1], mid[k + 1], mid[k]))
            tris += list(_quad_tris(mid[k], mid[k + 1], right[k + 1], right[k]))
            cq = np.stack([ct[k], ct[k + 1], ct[k + 1]])
            cq2 = np.stack([ct[k], ct[k + 1], ct[k]])
            tcols += [cq, cq2, cq, cq2]
    soup.add(np.array(tris), np.array(tcols))


def _prism(soup: _Soup, p0, p1, r0, r1, sides, col, cap=True):
    """A tapered prism (stalk, trunk, stem) from ``p0`` to ``p1``."""
    p0 = np.asarray(p0, float)
    p1 = np.asarray(p1, float)
    axis = p1 - p0
    axis /= np.linalg.norm(axis)
    ref = np.array([1.0, 0.0, 0.0]) if abs(axis[0]) < 0.9 else np.array([0.0, 0.0, 1.0])
    u = np.cross(axis, ref)
    u /= np.linalg.norm(u)
    v = np.cross(axis, u)
    a = np.linspace(0.0, 2 * np.pi, sides, endpoint=False)
    ring = np.cos(a)[:, None] * u + np.sin(a)[:, None] * v
    b = p0 + r0 * ring
    t = p1 + r1 * ring
    nb = np.roll(b, -1, axis=0)
    nt = np.roll(t, -1, axis=0)
    soup.add(_quad_tris(b, nb, nt, t), col)
    if cap and r1 > 0:
        soup.add(np.stack([t, nt, np.broadcast_to(p1, t.shape)], 1)[:, [0, 2, 1]], col)


def _cone(soup: _Soup, base_c, radius, height, sides, col_side, col_base, jitter=None, yaw0=0.0):
    base_c = np.asarray(base_c, float)
    a = yaw0 + np.linspace(0.0, 2 * np.pi, sides, endpoint=False)
    r = radius * (1.0 if jitter is None else jitter)
    ring = base_c + np.stack([r * np.cos(a), np.zeros_like(a), r * np.sin(a)], 1)
    nring = np.roll(ring, -1, axis=0)
    apex = base_c + np.array([0.0, height, 0.0])
    soup.add(np.stack([ring, np.broadcast_to(apex, ring.shape), nring], 1), col_side)
    soup.add(np.stack([ring, nring, np.broadcast_to(base_c, ring.shape)], 1), col_base)


@lru_cache(maxsize=4)
def _icosphere(subdiv: int) -> tuple[np.ndarray, np.ndarray]:
    t = (1.0 + 5 ** 0.5) / 2.0
    v = np.array(
        [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t],
         [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]], dtype=np.float64)
    f = np.array(
        [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4],
         [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8],
         [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]], dtype=np.int64)
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    for _ in range(subdiv):
        verts = list(v)
        cache: dict = {}
        nf = []

        def mid(i, j):
            key = (min(i, j), max(i, j))
            if key not in cache:
                p = verts[i] + verts[j]
                verts.append(p / np.linalg.norm(p))
                cache[key] = len(verts) - 1
            return cache[key]

        for a, b, c in f:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            nf += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
        v, f = np.array(verts), np.array(nf)
    return v, f


def _blob(soup: _Soup, centre, radii, col, g: np.random.Generator, subdiv=1, jitter=0.12, shade=0.15):
    """A jittered ellipsoid (crown lump, boll, bud) with per-face colour variation."""
    v, f = _icosphere(subdiv)
    r = 1.0 + jitter * g.uniform(-1.0, 1.0, len(v))
    p = np.asarray(centre, float) + v * r[:, None] * np.asarray(radii, float)
    tris = p[f]
    col = np.asarray(col, float)
    # darker underneath (cheap ambient occlusion) and random per-face variation
    ny = v[f].mean(axis=1)[:, 1]
    k = (1.0 - shade) + shade * (ny + 1.0) / 2.0
    k = k * (1.0 + 0.08 * g.uniform(-1, 1, len(f)))
    soup.add(tris, np.clip(col[None] * k[:, None], 0, 1))


def _iround(x) -> int:
    """Round half up (``round`` rounds half to even)."""
    return int(np.floor(x + 0.5))


def _lerp(a, b, t):
    return np.asarray(a, float) * (1 - t) + np.asarray(b, float) * t


# ----------------------------------------------------------------------------- crop builders

_GREEN_LOW = (0.62, 0.66, 0.26)   # weak, yellowish green (low vitality)
_GREEN_HIGH = (0.16, 0.42, 0.10)  # vigorous dark green (high vitality)


def _stage_vitality(crop: str, stages, stage: int, vbin: int) -> tuple[float, float]:
    """Representative vitality of a bin and its position ``t`` in the stage interval."""
    for s, lo, hi in stages:
        if s == stage:
            t = (vbin + 0.5) / VITALITY_BINS
            return lo + t * (hi - lo), t
    raise ConfigError("model_id", f"crop {crop!r} has no stage {stage}")


#: ripe / senescent colours (sRGB 0-1): dry tan to golden straw, brown pods and husks
_DRY_PALE = (0.80, 0.72, 0.52)
_DRY_GOLD = (0.86, 0.68, 0.30)
_DRY_BROWN = (0.52, 0.40, 0.24)


def _build_corn(stage: int, v: float, t: float, g, ripe: bool = False):
    soup = _Soup()
    green = _lerp(_GREEN_LOW, _GREEN_HIGH, min(1.0, v * 1.2))
    dark = green * 0.7
    if ripe:  # dry corn: tan, drooping, partly shed leaves; ears hanging down (issue 21)
        height = 2.0 + 0.4 * t
        tan = _lerp(_DRY_PALE, (0.66, 0.55, 0.36), t)
        _prism(soup, (0, 0, 0), (0, height, 0), 0.03, 0.016, 5, tan * 0.85)
        n_leaves = _iround(6 + 4 * t)
        for k in range(n_leaves):
            f = (k + 1) / (n_leaves + 1)
            yaw = np.pi * k + g.uniform(-0.5, 0.5)
            size = 1.0 - 0.45 * abs(f - 0.45) / 0.55
            _leaf(soup, (0, height * (0.08 + 0.8 * f), 0), yaw, np.radians(30 + g.uniform(-10, 10)), 0.8 * size,
                  0.06 * size, np.radians(120), (tan * 0.9, tan * g.uniform(0.85, 1.05)), segments=4, fold=0.1)
        for k in range(4):  # dry tassel
            _leaf(soup, (0, height * 0.98, 0), 2 * np.pi * k / 4, np.radians(60), 0.18, 0.012, np.radians(60),
                  (_DRY_BROWN, _DRY_BROWN), segments=2, fold=0.0)
        y_ear = height * 0.55  # ear hanging down in its dry husk
        _prism(soup, (0.03, y_ear, 0.0), (0.12, y_ear - 0.16, 0.0), 0.03, 0.02, 5, _lerp(_DRY_PALE, _DRY_BROWN, 0.4))
        return soup, n_leaves, height, 0.8
    if stage == 1:  # young plant: short, few leaves (Fig. 7 top)
        height = 0.25 + 0.55 * t
        n_leaves = _iround((3 + 3 * t))
        leaf_len = 0.25 + 0.35 * t
        leaf_w = 0.04 + 0.03 * t
    else:  # mature plant: tall, many leaves, tassel and ear (Fig. 7 bottom)
        height = 1.5 + 1.0 * t
        n_leaves = _iround((8 + 5 * t))
        leaf_len = 0.6 + 0.35 * t
        leaf_w = 0.07 + 0.03 * t
    r = 0.008 + 0.012 * (height / 2.5)
    _prism(soup, (0, 0, 0), (0, height, 0), r * 1.3, r * 0.7, 5, dark)
    golden = 2.39996323
    for k in range(n_leaves):
        f = (k + 1) / (n_leaves + 1)
        y = height * (0.08 + 0.8 * f)
        yaw = np.pi * k + g.uniform(-0.35, 0.35)  # distichous: alternate sides of the stalk
        if stage == 1:
            yaw = golden * k + g.uniform(-0.3, 0.3)
        size = 1.0 - 0.45 * abs(f - 0.45) / 0.55
        _leaf(soup, (0, y, 0), yaw, np.radians(55 - 20 * f + g.uniform(-8, 8)), leaf_len * size,
              leaf_w * size, np.radians(70 + 30 * f), (dark, green * (1.0 + 0.1 * g.uniform(-1, 1))), segments=4)
    if stage == 2:
        tassel = np.array([0.80, 0.70, 0.38])
        for k in range(5):
            yaw = 2 * np.pi * k / 5
            _leaf(soup, (0, height * 0.98, 0), yaw, np.radians(70), 0.22, 0.015, np.radians(40),
                  (tassel, tassel * 0.9), segments=2, fold=0.0)
        _prism(soup, (0.0, height * 0.5, 0.0), (0.07, height * 0.62, 0.0), 0.025, 0.012, 5, (0.55, 0.62, 0.30))
    return soup, n_leaves, height, leaf_len


def _build_wheat(stage: int, v: float, t: float, g, ripe: bool = False):
    soup = _Soup()
    if ripe:  # ripe small grain: golden stems, heavy ears nodding over, dry blades (issue 21)
        n = _iround(12 + 8 * t)
        height = 0.75 + 0.2 * t
        col = _lerp(_DRY_PALE, _DRY_GOLD, t)
        radius = 0.07 + 0.04 * t
        for k in range(n):
            a = g.uniform(0, 2 * np.pi)
            rr = radius * np.sqrt(g.uniform(0, 1))
            base = np.array([rr * np.cos(a), 0.0, rr * np.sin(a)])
            lean = np.array([np.cos(a), 0, np.sin(a)]) * g.uniform(0.05, 0.15) * height
            top = base + lean + np.array([0.0, height * g.uniform(0.85, 1.0), 0.0])
            c = col * g.uniform(0.9, 1.08)
            _prism(soup, base, top, 0.004, 0.003, 3, c * 0.92, cap=False)
            # the ear nods: it points outwards and down from the top of the stem
            nod = np.array([np.cos(a), 0.0, np.sin(a)]) * 0.07 + np.array([0.0, -0.05, 0.0])
            _prism(soup, top, top + nod, 0.017, 0.009, 4, c * 1.04)
            for j in range(2):  # dry, drooping blades
                _leaf(soup, base + (top - base) * (0.3 + 0.2 * j), a + np.pi * j + g.uniform(-0.4, 0.4),
                      np.radians(25), 0.18, 0.016, np.radians(80), (c * 0.85, c * 0.95), segments=2, fold=0.0)
        return soup, n, height, height
    if stage == 1:
        n = _iround((8 + 6 * t))
        height = 0.25 + 0.25 * t
        col = _lerp(_GREEN_LOW, _GREEN_HIGH, 0.5 + 0.5 * t)
    else:
        n = _iround((10 + 6 * t))
        height = 0.65 + 0.3 * t
        col = _lerp((0.83, 0.72, 0.40), (0.55, 0.60, 0.25), t)
    radius = 0.06 + 0.04 * t
    for k in range(n):
        a = g.uniform(0, 2 * np.pi)
        rr = radius * np.sqrt(g.uniform(0, 1))
        base = np.array([rr * np.cos(a), 0.0, rr * np.sin(a)])
        lean = np.array([np.cos(a), 0, np.sin(a)]) * g.uniform(0.02, 0.10) * height
        top = base + lean + np.array([0.0, height * g.uniform(0.85, 1.05), 0.0])
        if stage == 1:
            _leaf(soup, base, a + g.uniform(-0.5, 0.5), np.radians(70), height * 1.1, 0.012, np.radians(50),
                  (col * 0.8, col), segments=3, fold=0.0)
        else:
            _prism(soup, base, top, 0.004, 0.003, 3, col * 0.9, cap=False)
            ear_top = top + (top - base) / np.linalg.norm(top - base) * 0.09
            _prism(soup, top, ear_top, 0.016, 0.008, 4, col * 1.05)
            # two blades per stem: the canopy closes over the soil when the wheat is headed
            for j in range(2):
                _leaf(soup, base + (top - base) * (0.35 + 0.2 * j), a + np.pi * j + g.uniform(-0.4, 0.4),
                      np.radians(35), 0.16 + 0.06 * t, 0.018, np.radians(50), (col * 0.8, col * 0.95), segments=2,
                      fold=0.0)
    return soup, n, height, height


def _build_soybean(stage: int, v: float, t: float, g, ripe: bool = False):
    soup = _Soup()
    if ripe:  # senescent soybean (issue 21): yellowing canopy (high t) to brown, defoliated stems with pods
        height = 0.6 + 0.25 * t
        brown = _lerp(_DRY_BROWN, (0.66, 0.54, 0.33), t)
        leafc = _lerp((0.62, 0.50, 0.28), (0.80, 0.72, 0.44), t)  # browning to pale straw-yellow
        n = _iround(8 + 5 * t)
        leaves = 0
        for k in range(n):
            yaw = 2.39996323 * k + g.uniform(-0.3, 0.3)
            f = (k + 1) / (n + 1)
            d = _horizontal(yaw)
            # the canopy of a mature stand is closed across the rows (no bare stripes between them)
            tip = np.array([0.0, height * (0.35 + 0.55 * f), 0.0]) + d * (0.15 + 0.12 * t) * (1.2 - f)
            _prism(soup, (0, 0, 0), tip, 0.007, 0.005, 3, brown * 0.8, cap=False)
            if k % 2 == 0:  # a pod
                _blob(soup, tip * 0.7 + d * 0.02, (0.02, 0.012, 0.02), brown * g.uniform(0.9, 1.1), g, subdiv=0,
                      jitter=0.15)
            if g.uniform() < 0.2 + 0.8 * t:  # the leaves still on the plant, drooping
                for j in range(3):
                    _leaf(soup, tip, yaw + (j - 1) * 1.0, np.radians(0), 0.09 + 0.06 * t, 0.07 + 0.03 * t,
                          np.radians(60), (leafc * 0.85, leafc * g.uniform(0.9, 1.05)), segments=2, fold=0.1)
                    leaves += 1
        return soup, leaves, height, height
    f = ((stage - 1) + t) / 3.0  # overall growth in [0, 1] across the three stages
    height = 0.15 + 0.8 * f
    t = f
    n = _iround((4 + 9 * t))
    green = _lerp(_GREEN_LOW, (0.22, 0.48, 0.14), min(1.0, 0.3 + v))
    for k in range(n):
        yaw = 2.39996323 * k + g.uniform(-0.2, 0.2)
        f = (k + 1) / (n + 1)
        y = height * (0.35 + 0.55 * f)
        d = _horizontal(yaw)
        tip = np.array([0.0, y, 0.0]) + d * (0.08 + 0.12 * t) * (1.2 - f)
        _prism(soup, (0, 0, 0), tip, 0.006, 0.004, 3, green * 0.7, cap=False)
        for j in range(3):  # trifoliate leaf
            _leaf(soup, tip, yaw + (j - 1) * 1.0, np.radians(15), 0.07 + 0.05 * t, 0.05 + 0.03 * t,
                  np.radians(35), (green * 0.85, green), segments=2, fold=0.1)
    return soup, n * 3, height, height


def _build_sugarcane(stage: int, v: float, t: float, g, ripe: bool = False):
    soup = _Soup()
    t = ((stage - 1) + t) / 2.0  # overall growth across the two stages
    height = 1.2 + 2.6 * t
    n_stalks = 2 + _iround((3 * t))
    green = _lerp(_GREEN_LOW, (0.25, 0.50, 0.16), min(1.0, 0.4 + v))
    stalk = np.array([0.55, 0.58, 0.30])
    leaves = 0
    for s in range(n_stalks):
        a = 2 * np.pi * s / n_stalks + g.uniform(-0.3, 0.3)
        base = np.array([0.06 * np.cos(a), 0.0, 0.06 * np.sin(a)])
        top = base + np.array([0.1 * np.cos(a), height * g.uniform(0.8, 1.0), 0.1 * np.sin(a)])
        _prism(soup, base, top, 0.02, 0.015, 4, stalk)
        for k in range(4):
            yaw = a + np.pi * k + g.uniform(-0.4, 0.4)
            y = top[1] * (0.7 + 0.08 * k)
            p = base + (top - base) * (y / top[1])
            _leaf(soup, p, yaw, np.radians(60), 0.9 + 0.5 * t, 0.05, np.radians(110), (green * 0.8, green), segments=4)
            leaves += 1
    return soup, leaves, height, 1.2


def _build_cotton(stage: int, v: float, t: float, g, ripe: bool = False):
    soup = _Soup()
    height = 0.6 + 0.5 * t
    n = _iround((6 + 4 * t))
    if stage == 1:  # boll-opening: sparser, drying leaves, white bolls
        green = _lerp((0.55, 0.50, 0.28), (0.40, 0.48, 0.20), t)
    else:  # budding: vigorous green bush with small green squares
        green = _lerp((0.30, 0.50, 0.18), _GREEN_HIGH, t)
    _prism(soup, (0, 0, 0), (0, height, 0), 0.012, 0.006, 4, (0.40, 0.32, 0.20))
    for k in range(n):
        yaw = 2.39996323 * k + g.uniform(-0.2, 0.2)
        f = (k + 1) / (n + 1)
        y = height * (0.2 + 0.75 * f)
        d = _horizontal(yaw)
        tip = np.array([0.0, y, 0.0]) + d * 0.22 * (1.2 - f)
        _prism(soup, (0, y * 0.8, 0), tip, 0.005, 0.004, 3, (0.40, 0.35, 0.22), cap=False)
        _leaf(soup, tip, yaw, np.radians(10), 0.15, 0.14, np.radians(30), (green * 0.85, green), segments=2, fold=0.05)
        if stage == 1:
            _blob(soup, tip + np.array([0, 0.03, 0]), (0.035, 0.03, 0.035), (0.96, 0.95, 0.92), g, subdiv=0,
                  jitter=0.2, shade=0.1)
        else:
            _blob(soup, tip + np.array([0, 0.02, 0]), (0.015, 0.02, 0.015), green * 1.1, g, subdiv=0, jitter=0.1)
    return soup, n, height, 0.25


def _build_harvested(stage: int, v: float, t: float, g, ripe: bool = False):
    soup = _Soup()
    n = 12
    straw = np.array([0.78, 0.70, 0.46])
    for k in range(n):
        a = g.uniform(0, 2 * np.pi)
        rr = 0.08 * np.sqrt(g.uniform(0, 1))
        base = np.array([rr * np.cos(a), 0.0, rr * np.sin(a)])
        top = base + np.array([g.uniform(-0.02, 0.02), g.uniform(0.08, 0.22), g.uniform(-0.02, 0.02)])
        _prism(soup, base, top, 0.006, 0.005, 3, straw * g.uniform(0.85, 1.05))
    # a little flattened straw litter on the ground
    for k in range(4):
        a = g.uniform(0, 2 * np.pi)
        _leaf(soup, (0, 0.01, 0), a, np.radians(2), 0.25, 0.02, 0.0, (straw * 0.9, straw), segments=2, fold=0.0)
    return soup, n, 0.2, 0.12


#: procedural crop model families (the ``model:`` of a crop in the registry) -> builder
MODEL_FAMILIES = {
    "corn_v1": _build_corn,
    "wheat_v1": _build_wheat,
    "soybean_v1": _build_soybean,
    "sugarcane_v1": _build_sugarcane,
    "cotton_v1": _build_cotton,
    "stubble_v1": _build_harvested,
}


# ----------------------------------------------------------------------------- tree builders


def tree_foliage_rgb(shape: str, foliage: str = "leaf_on") -> np.ndarray:
    """sRGB (0-1) base crown colour of a tree model variant."""
    if foliage != "leaf_on":
        return np.array(_FOLIAGE_RGB[foliage])
    return np.array({"round": (0.20, 0.36, 0.14), "oval": (0.24, 0.40, 0.16),
                     "conifer": (0.10, 0.26, 0.14), "spreading": (0.30, 0.40, 0.16)}[shape])


def _build_tree(shape: str, size: str, g, foliage: str = "leaf_on"):
    soup = _Soup()
    H, R = TREE_SIZES[size]
    trunk_col = (0.36, 0.27, 0.18)
    base_green = tree_foliage_rgb(shape, foliage)
    bare = foliage == "leaf_off"
    lumps = 1
    tr = (0.045 if size == "small" else 0.035) * H
    if shape == "conifer":
        _prism(soup, (0, 0, 0), (0, 0.3 * H, 0), tr, tr * 0.7, 6, trunk_col)
        tiers = 3 if size == "small" else 4
        for k in range(tiers):
            f = k / tiers
            y = 0.15 * H + f * 0.62 * H
            rad = R * (1.0 - 0.7 * f)
            hh = 0.85 * H - f * 0.62 * H
            jit = 1.0 + 0.12 * g.uniform(-1, 1, 9)
            _cone(soup, (0, y, 0), rad, hh, 9, base_green * (0.9 + 0.1 * k), base_green * 0.6, jitter=jit,
                  yaw0=g.uniform(0, 1))
        lumps = tiers
    else:
        if shape == "round":
            cy, ry, rx = 0.62 * H, 0.36 * H, R
            crown_base = cy - ry
        elif shape == "oval":
            cy, ry, rx = 0.58 * H, 0.42 * H, R
            crown_base = cy - ry
        else:  # spreading: wide flat crown high on the trunk
            cy, ry, rx = 0.78 * H, 0.2 * H, R
            crown_base = cy - ry
        _prism(soup, (0, 0, 0), (0, crown_base + 0.3 * ry, 0), tr, tr * 0.6, 6, trunk_col)
        n_sub = 1 if size == "small" else 3
        if bare:  # leafless: main branches up into a thin, flat twig crown
            for k in range(5):
                a = 2 * np.pi * k / 5 + g.uniform(-0.3, 0.3)
                _prism(soup, (0, crown_base, 0), (0.8 * rx * np.cos(a), cy + 0.3 * ry, 0.8 * rx * np.sin(a)),
                       tr * 0.45, tr * 0.15, 4, trunk_col)
            _blob(soup, (0, cy + 0.25 * ry, 0), (rx * 0.88, ry * 0.45, rx * 0.88), base_green, g, subdiv=1,
                  jitter=0.2)
            return soup, 1, H, R
        _blob(soup, (0, cy, 0), (rx * 0.92, ry * 0.95, rx * 0.92), base_green, g, subdiv=1, jitter=0.1)
        for k in range(n_sub - 1):
            a = 2 * np.pi * k / (n_sub - 1) + g.uniform(-0.4, 0.4)
            off = np.array([0.45 * rx * np.cos(a), 0.15 * ry * g.uniform(-1, 1), 0.45 * rx * np.sin(a)])
            _blob(soup, np.array([0, cy, 0]) + off, (rx * 0.55, ry * 0.65, rx * 0.55), base_green * 1.12, g,
                  subdiv=1, jitter=0.15)
        if shape == "spreading":
            for k in range(3):  # branches into the crown
                a = 2 * np.pi * k / 3
                _prism(soup, (0, crown_base, 0), (0.5 * rx * np.cos(a), cy, 0.5 * rx * np.sin(a)), tr * 0.5,
                       tr * 0.3, 4, trunk_col)
        lumps = n_sub
    return soup, lumps, H, R


# ----------------------------------------------------------------------------- registry


def _modelled(crops=None) -> dict:
    """``{crop: CropParams}`` of the crops of a table that have a plant model."""
    table = builtin_crop_table() if crops is None else crops
    return {c: p for c, p in table.items() if p.model}


def _crop_ids(crops=None) -> list[str]:
    out = []
    for crop, p in _modelled(crops).items():
        for s, _, _ in p.all_model_stages:
            out += [f"{crop}_stage{s}_v{b}" for b in range(VITALITY_BINS)]
    return out


def _tree_ids() -> list[str]:
    return [f"tree_{shape}_{size}{suffix}" for shape in TREE_SHAPES for size in TREE_SIZES
            for suffix in TREE_FOLIAGE.values()]


def _parse_tree_id(mid: str) -> tuple[str, str, str]:
    """``tree_{shape}_{size}[_dry|_bare]`` -> (shape, size, foliage)."""
    parts = mid.split("_")
    foliage = "leaf_on"
    if len(parts) == 4:
        by_suffix = {v.lstrip("_"): k for k, v in TREE_FOLIAGE.items() if v}
        if parts[3] not in by_suffix:
            raise ConfigError("model_id", f"unknown tree model {mid!r}; variants {tuple(TREE_FOLIAGE)}")
        foliage = by_suffix[parts.pop()]
    if len(parts) != 3 or parts[1] not in TREE_SHAPES or parts[2] not in TREE_SIZES:
        raise ConfigError("model_id", f"unknown tree model {mid!r}; shapes {TREE_SHAPES}, sizes {tuple(TREE_SIZES)}")
    return parts[1], parts[2], foliage


def model_ids(kind: str | None = None, crops=None) -> list[str]:
    """All model ids (``kind`` ``"crop"``, ``"tree"`` or None for both) of the crops of a
    table (default: the built-in one), without aliases."""
    if kind == "crop":
        return _crop_ids(crops)
    if kind == "tree":
        return _tree_ids()
    if kind is None:
        return _crop_ids(crops) + _tree_ids()
    raise ConfigError("kind", f"must be 'crop', 'tree' or None, got {kind!r}")


def _canonical(model_id: str, modelled: dict) -> str:
    head, _, tail = model_id.rpartition("_")
    if head in modelled and tail.startswith("stage"):
        return f"{model_id}_v{VITALITY_BINS // 2}"
    return model_id


def get_model(model_id: str, crops=None) -> PlantModel:
    """The shared mesh of a model id (cached; arrays are read-only).

    ``crops`` is the crop table whose crops' stages and model families the crop ids name
    (default: the built-in one).

    Raises
    ------
    ConfigError
        If the id is unknown.
    """
    modelled = _modelled(crops)
    mid = _canonical(str(model_id), modelled)
    if mid.startswith("tree_"):
        return _get_model(mid, None, None)
    crop = mid.rsplit("_", 2)[0]
    p = modelled.get(crop)
    if p is None:
        raise ConfigError("model_id", f"unknown model id {model_id!r}; known: {model_ids(crops=crops)}")
    return _get_model(mid, p.model, p.all_model_stages, p.ripe_stage)


@lru_cache(maxsize=None)
def _get_model(mid: str, family: str | None, stages, ripe_stage: int | None = None) -> PlantModel:
    g = rng(0, "plants", mid)
    if mid.startswith("tree_"):
        shape, size, foliage = _parse_tree_id(mid)
        soup, count, h, r = _build_tree(shape, size, g, foliage)
        kind, params = "tree", {"shape": shape, "size": size, "foliage": foliage,
                                "foliage_rgb": tuple(float(v) for v in tree_foliage_rgb(shape, foliage))}
    else:
        try:
            crop, st, vb = mid.rsplit("_", 2)
            stage = int(st.removeprefix("stage"))
            vbin = int(vb.removeprefix("v"))
        except ValueError:
            raise ConfigError("model_id", f"unknown model id {mid!r}; known: {model_ids()}") from None
        if family not in MODEL_FAMILIES or not 0 <= vbin < VITALITY_BINS:
            raise ConfigError("model_id", f"unknown model id {mid!r}; known: {model_ids()}")
        v, t = _stage_vitality(crop, stages, stage, vbin)
        ripe = ripe_stage is not None and stage == int(ripe_stage)
        soup, count, h, r = MODEL_FAMILIES[family](stage, v, t, g, ripe=ripe)
        kind, params = "crop", {"crop": crop, "stage": stage, "vitality": v, "ripe": ripe}
    pos, nor, col, idx = soup.build()
    for a in (pos, nor, col, idx):
        a.setflags(write=False)
    return PlantModel(mid, kind, pos, nor, col, idx, float(h), float(r), int(count), params)


get_model.cache_clear = _get_model.cache_clear  # type: ignore[attr-defined]


def crop_stage(crop: str, vitality, crops=None) -> tuple[np.ndarray, np.ndarray]:
    """Growth stage and vitality bin of each vitality value for one crop (sec. 5.3, Fig. 7).

    Returns
    -------
    stage : ndarray of int
    vbin : ndarray of int in ``[0, VITALITY_BINS)``
    """
    modelled = _modelled(crops)
    if crop not in modelled:
        raise InputError("crop_instances", f"unknown crop {crop!r}; known: {sorted(modelled)}")
    v = np.clip(np.nan_to_num(np.asarray(vitality, dtype=np.float64), nan=0.5), 0.0, 1.0)
    stages = modelled[crop].model_stages
    stage = np.full(v.shape, stages[-1][0], dtype=np.int64)
    lo = np.full(v.shape, stages[-1][1])
    hi = np.full(v.shape, stages[-1][2])
    for s, a, b in reversed(stages):
        m = v < b
        stage[m], lo[m], hi[m] = s, a, b
    t = (v - lo) / np.maximum(hi - lo, 1e-9)
    vbin = np.clip((t * VITALITY_BINS).astype(np.int64), 0, VITALITY_BINS - 1)
    return stage, vbin


def assign_crop_models(crop, vitality, stage=None, crops=None) -> tuple[np.ndarray, list[str]]:
    """Model of every crop instance, vectorised.

    Parameters
    ----------
    crop : array_like of str
        Crop type per instance (``bare_soil`` and empty get no model).
    vitality : array_like of float
        Vitality ``v`` in [0, 1] per instance (sec. 5.3).
    stage : array_like of int, optional
        Growth stage per instance; where given (>= 1) it overrides the stage implied by
        the vitality, and the bin is then the vitality's position in that stage's interval.
    crops : dict of CropParams, optional
        The crop table (default: the built-in one); crops without a model family get none.

    Returns
    -------
    codes : ndarray of int32
        Index into ``ids`` per instance, -1 for no model.
    ids : list of str
        Model ids used, sorted.
    """
    import pandas as pd

    crop_codes, crop_names = pd.factorize(pd.Series(np.asarray(crop, dtype=object)).astype("string").fillna(""),
                                          sort=True)
    v = np.asarray(vitality, dtype=np.float64)
    if len(crop_codes) != v.size:
        raise InputError("crop_instances", f"crop ({len(crop_codes)}) and vitality ({v.size}) lengths differ")
    v = v.reshape(-1)
    st_in = None
    if stage is not None:
        st_in = np.nan_to_num(np.asarray(stage, dtype=np.float64).reshape(-1), nan=0.0).astype(np.int64)
    table = builtin_crop_table() if crops is None else crops
    modelled = _modelled(table)
    out = np.full(v.shape, -1, dtype=np.int64)
    labels: list[str] = []
    for ci, c in enumerate(crop_names):
        c = str(c)
        if c.lower() in NOT_CROPS or (c in table and not table[c].model):
            continue
        if c not in modelled:
            raise InputError("crop_instances", f"unknown crop {c!r}; known: {sorted(table)}")
        m = np.flatnonzero(crop_codes == ci)
        vm = v[m]
        s, b = crop_stage(c, vm, table)
        if st_in is not None:
            given = st_in[m]
            for sn, lo, hi in modelled[c].all_model_stages:
                sel = given == sn
                if sel.any():
                    t = (np.clip(np.nan_to_num(vm[sel], nan=0.5), 0, 1) - lo) / max(hi - lo, 1e-9)
                    s[sel] = sn
                    b[sel] = np.clip((t * VITALITY_BINS).astype(np.int64), 0, VITALITY_BINS - 1)
        key = s * VITALITY_BINS + b
        uk = np.unique(key)
        lut = np.full(int(uk.max()) + 1 if len(uk) else 1, -1, dtype=np.int64)
        lut[uk] = len(labels) + np.arange(len(uk))
        labels += [f"{c}_stage{k // VITALITY_BINS}_v{k % VITALITY_BINS}" for k in uk]
        out[m] = lut[key]
    order = np.argsort(labels)
    remap = np.empty(len(labels), dtype=np.int64)
    remap[order] = np.arange(len(labels))
    codes = np.full(out.shape, -1, dtype=np.int32)
    if labels:
        ok = out >= 0
        codes[ok] = remap[out[ok]]
    return codes, [labels[i] for i in order]


#: species ids of farm_pipeline.environment.trees (TreeParams.species) with their crown shapes
_SPECIES_IDS = {"broadleaf_a": "round", "broadleaf_b": "spreading", "conifer_a": "conifer"}

_SPECIES_SHAPE = (
    (("conifer", "pine", "spruce", "fir", "cedar", "juniper", "larch"), "conifer"),
    (("poplar", "cypress", "oval", "columnar", "birch"), "oval"),
    (("spreading", "acacia", "oak", "umbrella", "walnut"), "spreading"),
    (("round", "maple", "ash", "elm", "willow", "broadleaf", "deciduous"), "round"),
)


def assign_tree_models(height_m, species=None, shape_seed: np.ndarray | None = None,
                       foliage=None) -> tuple[np.ndarray, list[str]]:
    """Model of every tree (shape from species, size class from height), vectorised.

    Parameters
    ----------
    height_m : array_like of float
        Tree heights; trees under 10 m use the ``small`` models.
    species : array_like of str, optional
        Species / kind names mapped to crown shapes (pine -> conifer, poplar -> oval, ...).
        Unknown or missing species get a shape from ``shape_seed``.
    shape_seed : ndarray of int, optional
        Deterministic integers (e.g. from ``seeding.rng``) choosing shapes of unknown species;
        default: round for all.
    foliage : array_like of str, optional
        ``leaf_on`` / ``dry`` / ``leaf_off`` per tree (:data:`TREE_FOLIAGE`; unknown or
        missing: ``leaf_on``): the model variant.

    Returns
    -------
    codes : ndarray of int32 into ``ids``; ids : list of str (sorted).
    """
    h = np.nan_to_num(np.asarray(height_m, dtype=np.float64), nan=8.0)
    n = len(h)
    shape_idx = np.full(n, -1, dtype=np.int64)
    if species is not None:
        sp = np.char.lower(np.asarray(species, dtype=str))
        for sid, shape in _SPECIES_IDS.items():
            shape_idx[sp == sid] = TREE_SHAPES.index(shape)
        for words, shape in _SPECIES_SHAPE:  # free-text species names
            hit = np.zeros(n, dtype=bool)
            for w in words:
                hit |= np.char.find(sp, w) >= 0
            shape_idx[(shape_idx < 0) & hit] = TREE_SHAPES.index(shape)
    free = shape_idx < 0
    if shape_seed is not None:
        choices = np.array([TREE_SHAPES.index(s) for s in ("round", "oval", "spreading", "round", "conifer")])
        shape_idx[free] = choices[np.asarray(shape_seed)[free] % len(choices)]
    else:
        shape_idx[free] = TREE_SHAPES.index("round")
    size_idx = (h >= 10.0).astype(np.int64)  # 0 small, 1 large
    sizes = list(TREE_SIZES)
    fol = list(TREE_FOLIAGE)
    fol_idx = np.zeros(n, dtype=np.int64)
    if foliage is not None:
        fa = np.asarray(foliage, dtype=str)
        for i, f in enumerate(fol):
            fol_idx[fa == f] = i
    key = (shape_idx * 2 + size_idx) * len(fol) + fol_idx
    uk = np.unique(key)
    ids = [f"tree_{TREE_SHAPES[k // (2 * len(fol))]}_{sizes[(k // len(fol)) % 2]}{TREE_FOLIAGE[fol[k % len(fol)]]}"
           for k in uk]
    order = np.argsort(ids)
    rank = np.empty(len(uk), dtype=np.int64)
    rank[order] = np.arange(len(uk))
    codes = rank[np.searchsorted(uk, key)].astype(np.int32)
    return codes, [ids[i] for i in order]


def tree_tint(model_ids, crown_rgb) -> np.ndarray:
    """Per-instance linear-RGB multiplier (N, 3) float32 that turns each tree model's base crown
    colour into the tree's image crown colour (``crown_rgb``: sRGB 0-255, NaN = keep the model's),
    clipped to :data:`TREE_COLOR_0_RANGE` (the model's colour range)."""
    crown = np.asarray(crown_rgb, dtype=np.float64).reshape(-1, 3)
    out = np.ones((len(crown), 3))
    ok = np.isfinite(crown).all(1)
    if ok.any():
        base = np.array([get_model(m).params["foliage_rgb"] for m in np.asarray(model_ids, dtype=object)[ok]])
        want = _srgb_to_linear(np.clip(crown[ok] / 255.0, 0, 1))
        out[ok] = np.clip(want / np.maximum(_srgb_to_linear(base), 1e-4), *TREE_COLOR_0_RANGE)
    return out.astype(np.float32)
