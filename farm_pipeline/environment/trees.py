"""Tree placement: the tree parametric layout model (paper section 6.1).

Two rules, one per kind of tree region produced by the segmentation (section 4):

* **clustered** regions (woodlots, orchards, forests): K-means clustering of the colours
  inside the forest mask into ``k`` clusters; ``r_i`` is the share of mask pixels in cluster
  ``c_i``, ``s_i = w_i r_i`` normalised to sum 1 (section 6.1).  Each of the ``t`` trees
  draws a cluster index ``i ~ Multinomial(S)`` (eq. 5) and a position uniformly among the
  pixels of that cluster (eq. 6); a position whose crown bounding box overlaps the box of an
  already placed tree is rejected (checked with a uniform grid hash, not a quadratic loop).
  The weights ``w_i`` default to an automatic assignment from the cluster colours: the
  ground-like cluster gets 0, the shadow cluster a low weight and the canopy clusters equal
  shares (the paper's Fig. 9 uses ``w = 0, 0.1, 0.45, 0.45``).
* **linear** regions (tree lines along roads and field edges): the procedural rule of
  section 6.1, trees placed along the region's centre line (its skeleton) at spacing ``h``
  with a random jitter.

Everything runs in pixel space on tile(+halo) arrays; the result is converted to CRS
coordinates with :func:`farm_pipeline.core.geo.pixel_to_world`.  Randomness comes only from
:func:`farm_pipeline.core.seeding.rng` (global seed, tile key, rule, region id).

Example
-------
>>> import numpy as np
>>> from affine import Affine
>>> rgb = np.full((64, 64, 3), 90, np.uint8); rgb[8:56, 8:56] = (30, 80, 30)
>>> regions = np.zeros((64, 64), np.int32); regions[4:60, 4:60] = 1
>>> ctx = TileContext(key="doc", transform=Affine(0.5, 0, 0, 0, -0.5, 32), pixel_size=0.5, rgb=rgb)
>>> res = place_trees(ctx, regions, {1: "clustered"}, TreeParams(k=2, crown_radius_m=1.5))
>>> len(res.points) > 10
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping

import cv2
import geopandas as gpd
import numpy as np
import pandas as pd
from shapely import points as _shp_points
from pydantic import Field

from farm_pipeline.core.context import TileContext
from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.core.params_base import ParamsModel
from farm_pipeline.core.geo import Bounds, check_pixel_size, check_rgb, pixel_to_world
from farm_pipeline.core.seeding import rng as _rng

__all__ = [
    "TreeParams",
    "ColourClusters",
    "TreePlacement",
    "BoxIndex",
    "cluster_colours",
    "auto_cluster_weights",
    "cluster_probabilities",
    "estimate_crown_radius",
    "default_tree_count",
    "place_cluster_trees",
    "place_line_trees",
    "skeleton_polylines",
    "place_trees",
    "TREE_COLUMNS",
    "TREE_APPEARANCE_COLUMNS",
    "LEAF_STATES",
    "crown_appearance",
    "leaf_state",
]

#: Columns of the tree point table (plus ``geometry``).
TREE_COLUMNS = ["tree_id", "x", "y", "z", "crown_radius", "height", "species", "source", "region_id"]

#: Appearance columns of the placed trees (after :data:`TREE_COLUMNS`): the crown's sRGB colour
#: in the image (0-255), the K-means cluster the tree was drawn from (-1: line rule) and the
#: foliage state (:data:`LEAF_STATES`), from :func:`crown_appearance`.
TREE_APPEARANCE_COLUMNS = ["crown_r", "crown_g", "crown_b", "cluster", "leaf"]

#: Foliage states of :func:`leaf_state`: green crowns, dry (yellow / brown) crowns, bare
#: (leafless) crowns.
LEAF_STATES = ("leaf_on", "dry", "leaf_off")

ROLE_GROUND = "ground"
ROLE_SHADOW = "shadow"
ROLE_CANOPY = "canopy"


class TreeParams(ParamsModel):
    """Parameters of the tree PLM (section 6.1).

    Attributes
    ----------
    k : int
        Number of colour clusters in the forest mask (paper Fig. 9: 4).
    weights : sequence of float or None
        ``w_i`` per cluster, in the order of clusters sorted by luminance (darkest first).
        ``None``: automatic (ground-like 0, shadow ``shadow_weight``, canopy equal shares).
    shadow_weight : float
        Weight of the shadow cluster in the automatic assignment (paper: 0.1).
    n_trees : int or None
        ``t``, the number of trees of the clustered regions of the tile. ``None``: derived
        from the canopy area and the crown size (:func:`default_tree_count`).
    crown_radius_m : float or None
        Mean crown radius (default 3 m, a typical broadleaf crown). ``None``: estimated from
        the image by LoG scale selection (:func:`estimate_crown_radius`; biased low on
        textured crowns, so not the default).
    box_scale : float
        Half-size of the rejection bounding box in crown radii.  1.0 is the full crown box
        (crowns never overlap); the default 0.5 boxes the crown core, so crowns may
        interlock as in dense stands (section 6.1's box test, applied to the core).
    crown_radius_jitter : float
        Relative standard deviation of the per-tree crown radius.
    height_ratio : float
        Tree height / crown radius.
    height_jitter : float
        Relative standard deviation of tree height.
    line_spacing_m : float or None
        ``h``: spacing of trees along linear regions. ``None``: estimated per region from the
        image, as the centre-line length divided by the number of crown brightness peaks
        along it (clipped to 1.5-5 crown radii; 2.5 radii when no peak is found).
    line_jitter : float
        Relative jitter of the spacing ``h`` (uniform in ``[-j, j] * h``) and lateral jitter.
    line_min_length_m : float
        Skeleton branches shorter than this are ignored.
    species : sequence of str
        Model ids to choose from; ``species_weights`` their probabilities.
    max_attempts : int
        Rejection sampling tries per requested tree (eq. 6 with box rejection).
    kmeans_sample : int
        Pixels sampled to fit K-means (all mask pixels are then assigned).
    min_region_px : int
        Forest masks with fewer pixels are skipped.
    """

    section = "trees"

    k: int = Field(4, ge=1, le=16, description="colour clusters in the forest mask")
    weights: tuple[float, ...] | None = Field(None, description="w_i per cluster (darkest first); None = automatic")
    shadow_weight: float = Field(0.1, description="automatic weight of the shadow cluster")
    n_trees: int | None = Field(None, ge=0, description="t, trees of the clustered regions; None = from canopy")
    crown_radius_m: float | None = Field(3.0, ge=0.2, le=30, description="mean crown radius; None = from the image")
    box_scale: float = Field(0.5, ge=0.1, le=1.5, description="rejection box half-size in crown radii")
    crown_radius_jitter: float = 0.15
    height_ratio: float = 2.6
    height_jitter: float = 0.15
    line_spacing_m: float | None = Field(None, gt=0, description="spacing h of linear regions; None = from the image")
    line_jitter: float = Field(0.2, ge=0, lt=0.5)
    line_min_length_m: float = 4.0
    species: tuple[str, ...] = Field(("broadleaf_a", "broadleaf_b", "conifer_a"), min_length=1)
    species_weights: tuple[float, ...] | None = (0.45, 0.35, 0.2)
    max_attempts: int = 40
    kmeans_sample: int = 20000
    min_region_px: int = 16
    crown_core: float = Field(0.6, gt=0, le=1.5, description="half-size of the crown window whose canopy pixels "
                                                           "give a tree's colour, in crown radii")
    leaf_on_a_max: float = Field(-3.0, description="CIELAB a* at or below which a crown is green (leaf on)")
    leaf_off_chroma_max: float = Field(12.0, ge=0, description="CIELAB chroma below which a non-green crown is "
                                                             "bare (leaf off: twigs and the ground between them)")

    def check(self) -> None:
        if self.weights is not None:
            w = np.asarray(self.weights, float)
            if w.shape != (int(self.k),):
                raise ValueError(f"weights: need {self.k} weights (one per cluster), got {len(w)}")
            if (w < 0).any() or not np.isfinite(w).all() or w.sum() <= 0:
                raise ValueError("weights: weights must be finite, >= 0 and not all 0")
        if self.species_weights is not None and len(self.species_weights) != len(self.species):
            raise ValueError("species_weights: one weight per species is needed")


@dataclass
class ColourClusters:
    """K-means clusters of the forest-mask colours (section 6.1).

    Attributes
    ----------
    labels : ndarray int16 (H, W)
        Cluster index per pixel, -1 outside the forest mask. Clusters are sorted by
        luminance, darkest first.
    centres : ndarray (k, 3)
        Mean RGB colour of each cluster.
    shares : ndarray (k,)
        ``r_i``: share of mask pixels in cluster ``i``.
    weights : ndarray (k,)
        ``w_i``.
    roles : list of str
        ``ground`` / ``shadow`` / ``canopy`` per cluster (automatic or from the weights).
    probabilities : ndarray (k,)
        ``s_i = w_i r_i / sum_j w_j r_j``.
    """

    labels: np.ndarray
    centres: np.ndarray
    shares: np.ndarray
    weights: np.ndarray
    roles: list
    probabilities: np.ndarray

    def table(self) -> pd.DataFrame:
        """One row per cluster: colour, share r_i, weight w_i, probability s_i, role."""
        return pd.DataFrame(
            {
                "cluster": np.arange(len(self.shares)),
                "r": self.centres[:, 0].round(1),
                "g": self.centres[:, 1].round(1),
                "b": self.centres[:, 2].round(1),
                "share_r": self.shares.round(4),
                "weight_w": self.weights.round(4),
                "prob_s": self.probabilities.round(4),
                "role": self.roles,
            }
        )


@dataclass
class TreePlacement:
    """Result of :func:`place_trees`."""

    points: gpd.GeoDataFrame
    clusters: ColourClusters | None
    info: dict = field(default_factory=dict)


# ----------------------------------------------------------------------------- helpers


def _check_mask(mask: np.ndarray, shape: tuple, name: str) -> np.ndarray:
    mask = np.asarray(mask)
    if mask.shape != shape:
        raise InputError(name, f"shape {mask.shape} does not match the image {shape}")
    return mask


def _luminance(c: np.ndarray) -> np.ndarray:
    c = np.asarray(c, float)
    return 0.299 * c[..., 0] + 0.587 * c[..., 1] + 0.114 * c[..., 2]


class BoxIndex:
    """Axis-aligned square boxes in a uniform grid hash (constant-time overlap queries).

    A tree at ``(x, y)`` with crown radius ``r`` occupies the box ``[x-r, x+r] x [y-r, y+r]``.
    Two boxes overlap when ``|dx| < r_a + r_b`` and ``|dy| < r_a + r_b``.  The cell size is
    ``2 * r_max`` so a query inspects only the 3x3 neighbouring cells.
    """

    def __init__(self, r_max: float):
        if not r_max > 0:
            raise ValueError("r_max must be > 0")
        self.r_max = float(r_max)
        self.cell = 2.0 * float(r_max)
        self._grid: dict[tuple[int, int], list[int]] = {}
        self.xs: list[float] = []
        self.ys: list[float] = []
        self.rs: list[float] = []

    def __len__(self) -> int:
        return len(self.xs)

    def overlaps(self, x: float, y: float, r: float) -> bool:
        if r > self.r_max:
            raise ValueError(f"radius {r} exceeds the index's r_max {self.r_max}")
        ci, cj = int(math.floor(x / self.cell)), int(math.floor(y / self.cell))
        xs, ys, rs = self.xs, self.ys, self.rs
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                for n in self._grid.get((ci + di, cj + dj), ()):
                    lim = r + rs[n]
                    if abs(xs[n] - x) < lim and abs(ys[n] - y) < lim:
                        return True
        return False

    def add(self, x: float, y: float, r: float) -> int:
        key = (int(math.floor(x / self.cell)), int(math.floor(y / self.cell)))
        self._grid.setdefault(key, []).append(len(self.xs))
        self.xs.append(float(x))
        self.ys.append(float(y))
        self.rs.append(float(r))
        return len(self.xs) - 1


def count_box_overlaps(x: np.ndarray, y: np.ndarray, r: np.ndarray) -> int:
    """Number of pairs of overlapping crown boxes (used by tests and the benchmark)."""
    x, y, r = (np.asarray(a, float) for a in (x, y, r))
    if len(x) < 2:
        return 0
    from scipy.spatial import cKDTree

    tree = cKDTree(np.c_[x, y])
    pairs = tree.query_pairs(2.0 * float(r.max()) * math.sqrt(2.0) + 1e-9, output_type="ndarray")
    if len(pairs) == 0:
        return 0
    a, b = pairs[:, 0], pairs[:, 1]
    lim = r[a] + r[b] - 1e-9
    return int(((np.abs(x[a] - x[b]) < lim) & (np.abs(y[a] - y[b]) < lim)).sum())


__all__.append("count_box_overlaps")


# ----------------------------------------------------------------------------- clustering


def _assign(X: np.ndarray, C: np.ndarray) -> np.ndarray:
    best = np.full(len(X), np.inf, np.float32)
    lab = np.zeros(len(X), np.int64)
    for j in range(len(C)):
        d = ((X - C[j].astype(X.dtype)) ** 2).sum(1)
        upd = d < best
        best[upd] = d[upd]
        lab[upd] = j
    return lab


def kmeans(X: np.ndarray, k: int, rng: np.random.Generator, n_init: int = 3, iters: int = 50) -> np.ndarray:
    """Lloyd's K-means with k-means++ seeding (Arthur & Vassilvitskii 2007), numpy only.

    Deterministic for a given generator (no global RNG state).  Returns the ``(k, D)``
    centres of the best of ``n_init`` runs (lowest inertia).
    """
    X = np.asarray(X, np.float32)
    best, best_inertia = None, np.inf
    for _ in range(n_init):
        C = np.empty((k, X.shape[1]), np.float32)
        C[0] = X[rng.integers(len(X))]
        d2 = ((X - C[0]) ** 2).sum(1)
        for j in range(1, k):
            tot = d2.sum()
            idx = rng.choice(len(X), p=d2 / tot) if tot > 0 else rng.integers(len(X))
            C[j] = X[idx]
            d2 = np.minimum(d2, ((X - C[j]) ** 2).sum(1))
        for _it in range(iters):
            lab = _assign(X, C)
            newC = C.copy()
            for j in range(k):
                m = lab == j
                if m.any():
                    newC[j] = X[m].mean(0)
            shift = np.abs(newC - C).max()
            C = newC
            if shift < 0.05:
                break
        lab = _assign(X, C)
        inertia = ((X - C[lab]) ** 2).sum()
        if inertia < best_inertia:
            best, best_inertia = C, inertia
    return best


__all__.append("kmeans")


def cluster_colours(rgb: np.ndarray, mask: np.ndarray, k: int, rng: np.random.Generator,
                    sample: int = 20000) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """K-means in colour space within the forest mask (section 6.1).

    Colours are clustered in CIE L*a*b* (perceptually even distances).  K-means is fitted on
    at most ``sample`` mask pixels and then every mask pixel is assigned to its nearest
    centre.  Clusters are renumbered by luminance, darkest first.

    Parameters
    ----------
    rgb : ndarray uint8 (H, W, 3)
    mask : ndarray bool (H, W)
    k : int
        Requested number of clusters (reduced when the mask has fewer distinct colours).
    rng : numpy Generator
        Seeds the pixel sample and K-means' initialisation.

    Returns
    -------
    labels : ndarray int16 (H, W), -1 outside ``mask``
    centres : ndarray float (k', 3) RGB means
    shares : ndarray float (k',) share ``r_i`` of mask pixels

    Raises
    ------
    InputError
        If the mask is empty.
    """
    rgb = check_rgb(rgb)
    mask = _check_mask(mask, rgb.shape[:2], "forest mask").astype(bool)
    idx = np.flatnonzero(mask.ravel())
    if idx.size == 0:
        raise InputError("forest mask", "no forest pixels: nothing to cluster")
    lab = cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2LAB).reshape(-1, 3).astype(np.float32)
    feats = lab[idx]
    n_distinct = len(np.unique(feats[:: max(1, len(feats) // 20000)], axis=0))
    k = int(max(1, min(k, n_distinct, idx.size)))
    fit = feats if idx.size <= sample else feats[rng.choice(idx.size, sample, replace=False)]
    C = kmeans(fit, k, rng)
    lab_labels = _assign(feats, C)
    flat_rgb = rgb.reshape(-1, 3)[idx].astype(float)
    centres = np.zeros((k, 3))
    counts = np.bincount(lab_labels, minlength=k).astype(float)
    for c in range(3):
        centres[:, c] = np.bincount(lab_labels, weights=flat_rgb[:, c], minlength=k) / np.maximum(counts, 1)
    keep = counts > 0
    order = np.argsort(_luminance(centres[keep]), kind="stable")
    old_ids = np.flatnonzero(keep)[order]
    remap = np.full(k, -1, np.int64)
    remap[old_ids] = np.arange(len(old_ids))
    labels = np.full(mask.size, -1, np.int16)
    labels[idx] = remap[lab_labels]
    centres = centres[old_ids]
    shares = counts[old_ids] / counts.sum()
    return labels.reshape(mask.shape), centres, shares


def auto_cluster_weights(centres: np.ndarray, shadow_weight: float = 0.1) -> tuple[np.ndarray, list]:
    """Default cluster weights from the cluster colours (section 6.1, Fig. 9).

    Rule (clusters as returned by :func:`cluster_colours`, darkest first):

    * **shadow**: the darkest cluster, when ``k >= 3`` and it is clearly darker than the
      next (luminance below 0.8 of the second darkest) -> ``shadow_weight``;
    * **ground**: among the clusters but the darkest, the one least like vegetation (lowest
      excess green ``2g - r - b`` of chromaticities; a cluster 10 % brighter within 0.1 of that
      excess green is taken instead: dry or bare crowns are no greener than the lit ground
      between them, but darker), when it
      is not green (excess green < 0.35 and 0.06 below the greenest cluster) or, with
      ``k >= 3``, clearly brighter than the rest (luminance > 1.3 times their mean: gaps
      show lit grass or soil) -> 0;
    * **canopy**: every other cluster, equal shares of ``1 - shadow_weight``.

    With four clusters ground / shadow / two canopy this gives the paper's
    ``w = 0, 0.1, 0.45, 0.45``.

    Returns
    -------
    weights : ndarray (k,)
    roles : list of str
    """
    c = np.asarray(centres, float)
    k = len(c)
    roles = [ROLE_CANOPY] * k
    if k == 0:
        return np.zeros(0), roles
    lum = _luminance(c)
    chrom = c / np.maximum(c.sum(axis=1, keepdims=True), 1e-6)
    exg = 2 * chrom[:, 1] - chrom[:, 0] - chrom[:, 2]
    if k >= 2:
        # ground: least green; require a clear gap to the greenest, or being clearly bright
        pool = np.arange(k) if k == 2 else np.delete(np.arange(k), int(np.argmin(lum)))
        cand = int(pool[np.lexsort((-lum[pool], exg[pool]))[0]])
        # nearly as un-green but brighter: the lit ground in the gaps (dry or bare crowns are
        # no greener than the ground; the ground is the brighter of the two)
        alike = [int(i) for i in pool if exg[i] - exg[cand] < 0.1 and lum[i] > 1.1 * lum[cand]]
        if alike:
            cand = max(alike, key=lambda i: lum[i])
        others = [i for i in range(k) if i != cand]
        green_gap = exg.max() - exg[cand]
        not_green = green_gap > 0.06 and exg[cand] < 0.35
        bright = k >= 3 and lum[cand] > 1.3 * float(np.mean(lum[others]))
        if not_green or bright:
            roles[cand] = ROLE_GROUND
    if k >= 3:
        rest = [i for i in range(k) if roles[i] != ROLE_GROUND]
        rest_sorted = sorted(rest, key=lambda i: lum[i])
        if len(rest_sorted) >= 2 and lum[rest_sorted[0]] < 0.8 * lum[rest_sorted[1]]:
            roles[rest_sorted[0]] = ROLE_SHADOW
    n_canopy = sum(r == ROLE_CANOPY for r in roles)
    w = np.zeros(k)
    has_shadow = ROLE_SHADOW in roles
    if n_canopy == 0:  # degenerate: everything ground/shadow -> treat all as canopy
        return np.full(k, 1.0 / k), [ROLE_CANOPY] * k
    canopy_total = 1.0 - (shadow_weight if has_shadow else 0.0)
    for i, r in enumerate(roles):
        w[i] = shadow_weight if r == ROLE_SHADOW else (canopy_total / n_canopy if r == ROLE_CANOPY else 0.0)
    return w, roles


def cluster_probabilities(shares: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """``s_i = w_i r_i / sum_j w_j r_j`` (section 6.1).

    Raises
    ------
    ConfigError
        If every ``w_i r_i`` is 0 (no cluster may receive trees).
    """
    s = np.asarray(weights, float) * np.asarray(shares, float)
    tot = s.sum()
    if not tot > 0:
        raise ConfigError("trees.weights", "every cluster has weight 0 or no pixels: no tree can be placed")
    return s / tot


def estimate_crown_radius(rgb: np.ndarray, canopy: np.ndarray, pixel_size: float,
                          r_min_m: float = 1.0, r_max_m: float = 8.0) -> float:
    """Crown radius from the image by scale-normalised Laplacian-of-Gaussian scale selection.

    Crowns appear as bright blobs (lit tops, darker rims and shadows).  For radii on a
    geometric scale the response ``-sigma^2 * LoG_sigma * L`` (``sigma = r / sqrt 2``) is
    averaged over canopy pixels where it is a local maximum; the radius whose mean peak
    response is highest is the dominant crown size (Lindeberg's scale selection).

    Returns the radius in metres (``3.0`` if the canopy is too small to measure).
    """
    rgb = check_rgb(rgb)
    canopy = _check_mask(canopy, rgb.shape[:2], "canopy mask").astype(bool)
    if canopy.sum() < 50:
        return 3.0
    lum = _luminance(rgb).astype(np.float32) / 255.0
    radii = np.geomspace(r_min_m, r_max_m, 12)
    best, best_r = -np.inf, 3.0
    for r in radii:
        s = max(0.6, (r / pixel_size) / math.sqrt(2.0))
        if 3 * s > min(lum.shape) / 2:
            break
        g = cv2.GaussianBlur(lum, (0, 0), s)
        resp = -(s * s) * cv2.Laplacian(g, cv2.CV_32F, ksize=1)
        k = max(3, int(2 * round(s) + 1))
        peaks = (resp >= cv2.dilate(resp, np.ones((k, k), np.uint8))) & canopy & (resp > 0)
        if peaks.sum() < 3:
            continue
        score = float(resp[peaks].mean())
        if score > best:
            best, best_r = score, float(r)
    return best_r


def default_tree_count(canopy_area_m2: float, crown_radius_m: float) -> int:
    """Default ``t``: the canopy area divided by the crown disc area ``pi r^2``."""
    if crown_radius_m <= 0:
        raise ConfigError("trees.crown_radius_m", "crown radius must be > 0")
    return int(round(max(0.0, canopy_area_m2) / (math.pi * crown_radius_m**2)))


# ----------------------------------------------------------------------------- placement


def place_cluster_trees(labels: np.ndarray, probabilities: np.ndarray, n_trees: int, r_mean_px: float,
                        gen: np.random.Generator, index: BoxIndex, params: TreeParams):
    """Eq. 5 and 6 with bounding-box rejection.

    For each of ``n_trees`` trees: ``i ~ Multinomial(S)`` (eq. 5), a pixel drawn uniformly
    from cluster ``C_i`` plus a sub-pixel offset (eq. 6), a crown radius around
    ``r_mean_px``; the position is rejected and redrawn (up to ``max_attempts`` times,
    redrawing the cluster too) while its box overlaps a placed tree in ``index``.

    Returns
    -------
    cols, rows, radii : ndarrays (pixel space); ``attempts`` (int) and ``rejected`` (int)
    """
    k = len(probabilities)
    members = [np.flatnonzero(labels.ravel() == i) for i in range(k)]
    w = labels.shape[1]
    p = np.asarray(probabilities, float)
    for i in range(k):
        if members[i].size == 0:
            p[i] = 0
    if p.sum() <= 0 or n_trees <= 0:
        return np.zeros(0), np.zeros(0), np.zeros(0), 0, 0
    p = p / p.sum()
    cols, rows, radii = [], [], []
    attempts = rejected = 0
    budget = int(n_trees) * int(params.max_attempts)
    # draw in batches to keep numpy overhead small; each try is one eq.5 + eq.6 draw
    batch = 4096
    while len(cols) < n_trees and attempts < budget:
        nb = min(batch, budget - attempts)
        ci = gen.choice(k, size=nb, p=p)  # eq. 5
        u = gen.random(nb)
        off = gen.random((nb, 2))
        rr = r_mean_px * np.clip(1.0 + params.crown_radius_jitter * gen.standard_normal(nb), 0.6, 1.4)
        for j in range(nb):
            attempts += 1
            m = members[ci[j]]
            pix = m[min(int(u[j] * m.size), m.size - 1)]  # eq. 6: uniform in C_i
            c = (pix % w) + off[j, 0]
            r_ = (pix // w) + off[j, 1]
            hb = params.box_scale * rr[j]
            if index.overlaps(c, r_, hb):
                rejected += 1
                continue
            index.add(c, r_, hb)
            cols.append(c)
            rows.append(r_)
            radii.append(rr[j])
            if len(cols) >= n_trees:
                break
    return np.asarray(cols), np.asarray(rows), np.asarray(radii), attempts, rejected


def skeleton_polylines(mask: np.ndarray) -> list[np.ndarray]:
    """Centre lines of a binary mask as (col, row) polylines (skeleton graph walk).

    The mask is skeletonised (Zhang's thinning, scikit-image); the 8-connected skeleton is
    split at junction pixels and each branch is walked end to end.  Isolated loops are cut
    open at an arbitrary pixel.
    """
    from skimage.morphology import skeletonize

    sk = skeletonize(np.asarray(mask, bool))
    if not sk.any():
        return []
    pad = np.pad(sk, 1).astype(np.uint8)
    nb = cv2.filter2D(pad, -1, np.ones((3, 3), np.float32), borderType=cv2.BORDER_CONSTANT) - pad
    nb = nb * pad
    H, W = pad.shape
    offs = [(-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1)]
    junction = (nb >= 3) & (pad > 0)
    visited = np.zeros_like(pad, bool)
    lines: list[np.ndarray] = []

    def walk(r0, c0, r1, c1):
        path = [(r0, c0), (r1, c1)]
        visited[r1, c1] = True
        pr, pc, r, c = r0, c0, r1, c1
        while True:
            if junction[r, c] and len(path) > 1 and (r, c) != (r0, c0):
                break
            nxt = None
            for dr, dc in offs:
                rr, cc = r + dr, c + dc
                if pad[rr, cc] and (rr, cc) != (pr, pc) and not visited[rr, cc]:
                    if nxt is None or junction[rr, cc]:
                        nxt = (rr, cc)
            if nxt is None:
                break
            pr, pc, (r, c) = r, c, nxt
            visited[r, c] = True
            path.append((r, c))
        return path

    starts = list(zip(*np.nonzero(((nb == 1) | junction) & (pad > 0))))
    for r0, c0 in starts:
        visited[r0, c0] = True
        for dr, dc in offs:
            r1, c1 = r0 + dr, c0 + dc
            if pad[r1, c1] and not visited[r1, c1]:
                path = walk(r0, c0, r1, c1)
                lines.append(np.array([(c - 1, r - 1) for r, c in path], float))
    # loops without end points
    rest = np.argwhere((pad > 0) & ~visited)
    while len(rest):
        r0, c0 = rest[0]
        visited[r0, c0] = True
        for dr, dc in offs:
            r1, c1 = r0 + dr, c0 + dc
            if pad[r1, c1] and not visited[r1, c1]:
                path = walk(r0, c0, r1, c1)
                lines.append(np.array([(c - 1, r - 1) for r, c in path], float))
                break
        rest = np.argwhere((pad > 0) & ~visited)
    return [ln for ln in lines if len(ln) >= 2]


def _polyline_length(p: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum()) if len(p) > 1 else 0.0


def _smooth_lines(lines: list[np.ndarray], min_len_px: float) -> list[np.ndarray]:
    out = []
    for ln in lines:
        if _polyline_length(ln) < min_len_px:
            continue
        if len(ln) >= 5:  # light smoothing of the pixel staircase
            ker = np.ones(5) / 5
            ln = np.c_[np.convolve(np.pad(ln[:, 0], 2, mode="edge"), ker, "valid"),
                       np.convolve(np.pad(ln[:, 1], 2, mode="edge"), ker, "valid")]
        out.append(ln)
    return out


def estimate_line_spacing(lum: np.ndarray, lines: list[np.ndarray], pixel_size: float, r_mean_m: float) -> float:
    """Tree spacing ``h`` of a linear region from the image (section 6.1's distance rule).

    The lightness, smoothed with sigma = 1 m, is sampled every 0.5 px along the centre
    lines; crowns show as peaks (lit crown tops between darker gaps and shadows).  ``h`` is
    the total centre-line length divided by the number of peaks at least 0.6 crown radius
    apart with a prominence of 3 grey levels, clipped to 1.5-5 crown radii.
    """
    from scipy.signal import find_peaks

    g = cv2.GaussianBlur(lum.astype(np.float32), (0, 0), max(0.5, 1.0 / pixel_size))
    total, peaks = 0.0, 0
    for ln in lines:
        seg = np.linalg.norm(np.diff(ln, axis=0), axis=1)
        cum = np.r_[0.0, np.cumsum(seg)]
        if cum[-1] <= 1:
            continue
        t = np.arange(0, cum[-1], 0.5)
        c = np.interp(t, cum, ln[:, 0])
        r = np.interp(t, cum, ln[:, 1])
        prof = cv2.remap(g, c.astype(np.float32).reshape(1, -1), r.astype(np.float32).reshape(1, -1),
                         cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE).ravel()
        pk, _ = find_peaks(prof, distance=max(1, int(0.6 * r_mean_m / pixel_size / 0.5)), prominence=3.0)
        total += cum[-1] * pixel_size
        peaks += len(pk)
    if peaks == 0 or total <= 0:
        return 2.5 * r_mean_m
    return float(np.clip(total / peaks, 1.5 * r_mean_m, 5.0 * r_mean_m))


__all__.append("estimate_line_spacing")


def place_line_trees(region_mask: np.ndarray, pixel_size: float, r_mean_m: float, spacing_m: float | None,
                     gen: np.random.Generator, index: BoxIndex, params: TreeParams,
                     lum: np.ndarray | None = None):
    """Trees along the centre line of a linear tree region (section 6.1, distance rule ``h``).

    The region's skeleton branches longer than ``line_min_length_m`` are smoothed and
    walked; a tree is put every ``h * (1 + U(-j, j))`` metres, shifted laterally by up to
    ``j`` crown radii, and kept only when its box does not overlap an earlier tree.

    Returns
    -------
    cols, rows, radii : ndarrays (pixel space)
    """
    lines = _smooth_lines(skeleton_polylines(region_mask), params.line_min_length_m / pixel_size)
    cols, rows, radii = [], [], []
    if spacing_m is None:
        spacing_m = (estimate_line_spacing(lum, lines, pixel_size, r_mean_m) if lum is not None
                     else 2.5 * r_mean_m)
    h_px = spacing_m / pixel_size
    r_px = r_mean_m / pixel_size
    for sm in lines:
        seg = np.linalg.norm(np.diff(sm, axis=0), axis=1)
        cum = np.r_[0.0, np.cumsum(seg)]
        if cum[-1] <= 0:
            continue
        s = gen.uniform(0, 0.5) * h_px
        while s <= cum[-1]:
            j = min(int(np.searchsorted(cum, s, side="right")) - 1, len(seg) - 1)
            t = 0.0 if seg[j] == 0 else (s - cum[j]) / seg[j]
            pt = sm[j] + t * (sm[j + 1] - sm[j])
            d = sm[j + 1] - sm[j]
            nrm = np.array([-d[1], d[0]]) / (np.linalg.norm(d) + 1e-9)
            pt = pt + nrm * gen.uniform(-params.line_jitter, params.line_jitter) * r_px
            rr = r_px * float(np.clip(1.0 + params.crown_radius_jitter * gen.standard_normal(), 0.6, 1.4))
            hb = params.box_scale * rr
            if not index.overlaps(pt[0] + 0.5, pt[1] + 0.5, hb):
                index.add(pt[0] + 0.5, pt[1] + 0.5, hb)
                cols.append(pt[0] + 0.5)
                rows.append(pt[1] + 0.5)
                radii.append(rr)
            s += h_px * (1.0 + gen.uniform(-params.line_jitter, params.line_jitter))
    return np.asarray(cols), np.asarray(rows), np.asarray(radii), float(spacing_m)


# ----------------------------------------------------------------------------- world-anchored placement
#
# Seam consistency (issue 16 item 5): every random number of the default placement is a hash
# of the *world* pixel it belongs to (CRS position / pixel size) and the global seed, never of
# the tile, so two tiles that see the same pixel (one in its core, one in its halo) draw the
# same candidates with the same priorities.  Each tree is then decided by priority-ordered
# rejection (random sequential adsorption, RSA): a candidate is accepted when its box overlaps
# no accepted candidate of higher priority.  That decision depends only on the candidates
# within a few crown boxes, so the tile whose core holds the tree decides it and a
# neighbouring tile's halo copy is identical (context only: it is dropped by the core filter).

_U64 = np.uint64
_GOLDEN = _U64(0x9E3779B97F4A7C15)
_M1 = _U64(0xBF58476D1CE4E5B9)
_M2 = _U64(0x94D049BB133111EB)

#: Streams of :func:`world_uniform` (one per independent random variable of a pixel).
(_S_CAND, _S_OFFX, _S_OFFY, _S_RAD1, _S_RAD2, _S_PRIO, _S_LINE, _S_JITX, _S_JITY, _S_SPECIES, _S_H1,
 _S_H2) = range(12)

#: RSA yield of aligned square boxes (side ``s`` at the mean crown radius, radius jitter 0.15):
#: candidate intensity ``c`` (per ``s^2``) -> accepted coverage ``theta`` (trees per ``s^2``).
#: Measured by simulation (50 s x 50 s, one run each; `tests/unit/environment/test_trees.py::
#: test_rsa_yield_table_matches_simulation` re-measures two points).  Used to choose the
#: candidate intensity that gives the paper's tree density ``t / canopy area = 1 / (pi r^2)``.
RSA_YIELD = ((0.1, 0.0828), (0.2, 0.14), (0.3, 0.1916), (0.5, 0.262), (0.7, 0.3012), (1.0, 0.3408),
             (1.5, 0.3796), (2.0, 0.4284), (3.0, 0.4504), (4.0, 0.4932), (6.0, 0.5144), (8.0, 0.53),
             (12.0, 0.5632), (20.0, 0.5928), (40.0, 0.6456))


def _splitmix(z: np.ndarray) -> np.ndarray:
    z = z + _GOLDEN
    z = (z ^ (z >> _U64(30))) * _M1
    z = (z ^ (z >> _U64(27))) * _M2
    return z ^ (z >> _U64(31))


def world_uniform(seed: int, ix: np.ndarray, iy: np.ndarray, stream: int) -> np.ndarray:
    """Uniform [0, 1) numbers that depend only on ``(seed, world pixel (ix, iy), stream)``.

    A counter-based generator (SplitMix64 finaliser, Steele et al. 2014) applied to the world
    pixel index, so every tile that sees a pixel draws the same number for it.
    """
    from farm_pipeline.core.seeding import seed_of

    base = _U64(seed_of(seed, "trees", "world", int(stream)))
    ix = np.asarray(ix).astype(np.int64).view(np.uint64)
    iy = np.asarray(iy).astype(np.int64).view(np.uint64)
    with np.errstate(over="ignore"):
        z = _splitmix(_splitmix(np.broadcast_to(base, ix.shape) ^ ix) ^ iy)
    return (z >> _U64(11)).astype(np.float64) * (1.0 / 9007199254740992.0)


def world_pixel_origin(transform) -> tuple[int, int]:
    """World pixel index ``(ix, iy)`` of pixel (0, 0) of an array with ``transform``
    (north-up grids; the region's tiles share one pixel grid, so indices agree across tiles)."""
    if transform.b != 0 or transform.d != 0:
        raise InputError("transform", "trees need a north-up grid (no rotation terms)")
    return int(round(transform.c / abs(transform.a))), int(round(-transform.f / abs(transform.e)))


def rsa_candidate_intensity(theta):
    """Candidate intensity (per box area) whose RSA yield is coverage ``theta`` (scalar or
    array; :data:`RSA_YIELD` interpolated linearly below its first row and in log intensity
    above; capped at the table's densest row)."""
    c = np.array([r[0] for r in RSA_YIELD])
    y = np.array([r[1] for r in RSA_YIELD])
    th = np.clip(np.asarray(theta, float), 0.0, y[-1])
    out = np.where(th <= y[0], th * c[0] / y[0], np.exp(np.interp(th, y, np.log(c))))
    return float(out) if out.ndim == 0 else out


def place_world_cluster_trees(labels: np.ndarray, rel_intensity: np.ndarray, r_mean_px: float, pixel_size: float,
                              seed: int, origin: tuple[int, int], index: BoxIndex, params: TreeParams):
    """Eq. 5 and 6 as a world-anchored point process with priority-ordered box rejection.

    Eq. 5 draws a cluster ``i`` with probability ``s_i = w_i r_i / sum_j w_j r_j`` and eq. 6 a
    pixel uniformly in ``C_i``, so the density of trees on a pixel of cluster ``i`` is
    proportional to ``s_i / |C_i|`` ~ ``w_i``.  Here that density is built locally:

    1. the target density of a pixel is ``rel / (pi r^2)``: ``rel_intensity`` (``w_i / w_max``
       of each pixel's cluster) averaged over the crown core (a box of about one crown
       radius) times the paper's canopy density ``t / canopy area = 1 / (pi r^2)``;
    2. candidates are drawn per world pixel (:func:`world_uniform`) at the intensity whose
       random-sequential-adsorption yield is that density (:func:`rsa_candidate_intensity`),
       each with a sub-pixel offset (eq. 6), a crown radius and a priority;
    3. candidates are accepted in priority order when their box misses every accepted box
       (the box test of sec. 6.1).

    Every random number belongs to a world pixel, and each decision depends only on the
    candidates a few crown boxes around it, so tiles sharing a seam place the same trees there
    as long as their clusterings agree; where two tiles' K-means (each fitted on its own
    tile + halo) differ a little, the crown-core average keeps the change in ``rel`` small.

    Returns
    -------
    cols, rows, radii : ndarrays (pixel space, radii in pixels)
    info : dict (candidate intensity, candidates, rejected, thinned)
    """
    s_px = 2.0 * params.box_scale * r_mean_px
    theta = s_px**2 / (math.pi * r_mean_px**2)  # canopy trees per box area
    cand_px = rsa_candidate_intensity(theta) / s_px**2  # candidates per pixel
    m = max(1, int(math.ceil(cand_px)))  # candidate streams per pixel (from the parameters only)
    rel = np.clip(np.asarray(rel_intensity, np.float32), 0.0, 1.0)
    kk = max(1, 2 * int(round(0.5 * r_mean_px)) + 1)  # the crown core: mean over a box of ~r
    rel = cv2.blur(rel, (kk, kk), borderType=cv2.BORDER_REPLICATE)
    rr, cc = np.nonzero((np.asarray(labels) >= 0) & (rel > 0.01))
    ix = cc.astype(np.int64) + origin[0]
    iy = rr.astype(np.int64) + origin[1]
    qpx = rsa_candidate_intensity(theta * rel[rr, cc]) / s_px**2 / m  # per stream
    cols, rows, rads, prio = [], [], [], []
    for k in range(m):
        sel = np.flatnonzero(world_uniform(seed, ix, iy, _S_CAND + 16 * k) < qpx)
        if sel.size == 0:
            continue
        sx, sy = ix[sel], iy[sel]
        cols.append(cc[sel] + world_uniform(seed, sx, sy, _S_OFFX + 16 * k))
        rows.append(rr[sel] + world_uniform(seed, sx, sy, _S_OFFY + 16 * k))
        u1 = np.maximum(world_uniform(seed, sx, sy, _S_RAD1 + 16 * k), 1e-12)
        u2 = world_uniform(seed, sx, sy, _S_RAD2 + 16 * k)
        z = np.sqrt(-2.0 * np.log(u1)) * np.cos(2 * np.pi * u2)  # Box-Muller
        rads.append(r_mean_px * np.clip(1.0 + params.crown_radius_jitter * z, 0.6, 1.4))
        prio.append(world_uniform(seed, sx, sy, _S_PRIO + 16 * k) + k)  # stream k after k-1: a total order
    if not cols:
        return np.zeros(0), np.zeros(0), np.zeros(0), {"candidates": 0, "rejected": 0}
    cols, rows, rads, prio = (np.concatenate(a) for a in (cols, rows, rads, prio))
    order = np.argsort(prio, kind="stable")
    acc = []
    hard = BoxIndex(index.r_max)  # the hard-core pattern of this rule alone (steps 1-2)
    for j in order:
        hb = params.box_scale * rads[j]
        if not hard.overlaps(cols[j], rows[j], hb):
            hard.add(cols[j], rows[j], hb)
            acc.append(j)
    out = np.asarray(acc, np.int64)
    for j in out:  # register in the shared index (line trees then avoid these crowns)
        index.add(cols[j], rows[j], params.box_scale * rads[j])
    return cols[out], rows[out], rads[out], {"candidate_intensity": round(cand_px, 6), "candidates": int(len(order)),
                                              "rejected": int(len(order) - len(acc))}


def place_world_line_trees(region_mask: np.ndarray, pixel_size: float, r_mean_m: float, spacing_m: float,
                           seed: int, origin: tuple[int, int], index: BoxIndex, params: TreeParams):
    """Trees along a linear region's centre line at spacing ``h`` (sec. 6.1), world-anchored.

    Every centre-line pixel (skeleton branches longer than ``line_min_length_m``) is a
    candidate with a world-pixel priority and a jitter of up to ``line_jitter`` crown radii;
    candidates are accepted in priority order when no accepted line tree lies within
    ``0.7476 h`` and their box misses every accepted box.  ``0.7476`` is Rényi's parking
    constant: a saturated 1-D random sequential adsorption with exclusion ``d`` has mean gap
    ``d / 0.7476``, so the mean spacing is ``h`` and the gaps lie between ``0.75 h`` and
    ``1.5 h``.

    Returns
    -------
    cols, rows, radii : ndarrays (pixel space)
    """
    lines = _smooth_lines(skeleton_polylines(region_mask), params.line_min_length_m / pixel_size)
    if not lines:
        return np.zeros(0), np.zeros(0), np.zeros(0)
    pts = np.concatenate(lines)
    pix = np.floor(pts + 0.5).astype(np.int64)  # the pixel of each centre-line vertex
    _, first = np.unique(pix[:, 0] * (1 << 32) + pix[:, 1], return_index=True)
    pts, pix = pts[np.sort(first)], pix[np.sort(first)]
    ix, iy = pix[:, 0] + origin[0], pix[:, 1] + origin[1]
    r_px = r_mean_m / pixel_size
    j = params.line_jitter
    cols = pts[:, 0] + 0.5 + (2 * world_uniform(seed, ix, iy, _S_JITX) - 1) * j * r_px
    rows = pts[:, 1] + 0.5 + (2 * world_uniform(seed, ix, iy, _S_JITY) - 1) * j * r_px
    u1 = np.maximum(world_uniform(seed, ix, iy, _S_RAD1), 1e-12)
    z = np.sqrt(-2.0 * np.log(u1)) * np.cos(2 * np.pi * world_uniform(seed, ix, iy, _S_RAD2))
    rads = r_px * np.clip(1.0 + params.crown_radius_jitter * z, 0.6, 1.4)
    order = np.argsort(world_uniform(seed, ix, iy, _S_LINE), kind="stable")
    d = 0.7476 * spacing_m / pixel_size
    spaced = BoxIndex(r_max=d / 2 + 1e-6)
    out = []
    for i in order:
        if _any_within(spaced, cols[i], rows[i], d):
            continue
        hb = params.box_scale * rads[i]
        if index.overlaps(cols[i], rows[i], hb):
            continue
        index.add(cols[i], rows[i], hb)
        spaced.add(cols[i], rows[i], d / 2)
        out.append(i)
    out = np.asarray(out, np.int64)
    return cols[out], rows[out], rads[out]


def _any_within(index: BoxIndex, x: float, y: float, d: float) -> bool:
    ci, cj = int(math.floor(x / index.cell)), int(math.floor(y / index.cell))
    for di in (-1, 0, 1):
        for dj in (-1, 0, 1):
            for n in index._grid.get((ci + di, cj + dj), ()):
                if (index.xs[n] - x) ** 2 + (index.ys[n] - y) ** 2 < d * d:
                    return True
    return False


__all__ += ["world_uniform", "world_pixel_origin", "rsa_candidate_intensity",
            "place_world_cluster_trees", "place_world_line_trees", "RSA_YIELD"]


def leaf_state(crown_rgb: np.ndarray, params: TreeParams | None = None) -> np.ndarray:
    """Foliage state of each crown from its image colour (CIELAB, D65).

    ``leaf_on`` where ``a* <= leaf_on_a_max`` (green); otherwise ``leaf_off`` where the chroma
    ``sqrt(a*^2 + b*^2)`` is below ``leaf_off_chroma_max`` (grey-brown: bare twigs and the
    ground seen through them), else ``dry`` (yellow, orange or brown foliage).
    """
    p = params or TreeParams()
    c = np.clip(np.round(np.asarray(crown_rgb, float)), 0, 255).astype(np.uint8).reshape(-1, 1, 3)
    lab = cv2.cvtColor(c, cv2.COLOR_RGB2LAB).reshape(-1, 3).astype(float)
    a, b = lab[:, 1] - 128.0, lab[:, 2] - 128.0
    out = np.where(a <= p.leaf_on_a_max, LEAF_STATES[0],
                   np.where(np.hypot(a, b) < p.leaf_off_chroma_max, LEAF_STATES[2], LEAF_STATES[1]))
    return out.astype(object)


def crown_appearance(rgb: np.ndarray, cols, rows, r_mean_px: float, crown_px: np.ndarray, fallback_rgb: np.ndarray,
                     params: TreeParams | None = None) -> np.ndarray:
    """The image colour of each tree's crown (sRGB, float (N, 3)).

    The mean colour of the ``crown_px`` pixels (canopy: the canopy clusters of the tree's
    region, or the lit half of a linear region) in a box of half-size ``crown_core`` x the
    mean crown radius around the tree; ``fallback_rgb`` (the centre of the K-means cluster the
    tree was drawn from, sec. 6.1) where that box holds no canopy pixel.
    """
    p = params or TreeParams()
    n = len(cols)
    if n == 0:
        return np.zeros((0, 3))
    k = max(1, 2 * int(round(p.crown_core * r_mean_px)) + 1)
    w = np.asarray(crown_px, np.float32)
    num = cv2.blur(np.asarray(rgb, np.float32) * w[..., None], (k, k), borderType=cv2.BORDER_CONSTANT)
    den = cv2.blur(w, (k, k), borderType=cv2.BORDER_CONSTANT)
    r = np.clip(np.asarray(rows).astype(np.int64), 0, w.shape[0] - 1)
    c = np.clip(np.asarray(cols).astype(np.int64), 0, w.shape[1] - 1)
    d = den[r, c]
    col = num[r, c] / np.maximum(d, 1e-6)[:, None]
    return np.where((d > 1e-3)[:, None], col, np.asarray(fallback_rgb, float)).astype(float)


def _empty_points(crs) -> gpd.GeoDataFrame:
    df = pd.DataFrame({c: pd.Series(dtype=t) for c, t in zip(
        TREE_COLUMNS + TREE_APPEARANCE_COLUMNS, ["int64", "float64", "float64", "float64", "float64", "float64",
                                                 "object", "object", "int64", "float64", "float64", "float64",
                                                 "int64", "object"])})
    return gpd.GeoDataFrame(df, geometry=gpd.GeoSeries([], crs=crs), crs=crs)


def place_trees(ctx: TileContext, tree_region_ids: np.ndarray, region_kinds: Mapping[int, str],
                params: TreeParams | None = None) -> TreePlacement:
    """Place the trees of one tile (section 6.1).

    Parameters
    ----------
    ctx : TileContext
        The tile: ``rgb`` (uint8 (H, W, 3), tile+halo; required), ``pixel_size`` (metres),
        ``transform`` and ``crs`` of the arrays (output points are in CRS coordinates),
        ``seed`` and ``key`` (generators ``rng(seed, key, "trees", ...)``), ``dem`` (sampled
        for ``z``; 0 when absent), ``valid`` (trees are placed only there) and
        ``core_bounds`` (only trees anchored in the core are kept; None keeps all).
    tree_region_ids : ndarray int (H, W)
        Tree region id per pixel (0 = no tree region).
    region_kinds : mapping int -> str
        ``'clustered'`` or ``'linear'`` per region id (ids missing here count as clustered).
    params : TreeParams

    Returns
    -------
    TreePlacement
        ``points`` GeoDataFrame with :data:`TREE_COLUMNS`; ``clusters`` (or None when the
        tile has no clustered region); ``info`` with counts, the crown radius used and the
        requested / placed / rejected numbers.

    Raises
    ------
    InputError, ConfigError
        On malformed arrays or parameters.
    """
    params = params or TreeParams()
    rgb = check_rgb(ctx.image())
    pixel_size, transform, crs, dem, valid = ctx.pixel_size, ctx.transform, ctx.crs, ctx.dem, ctx.valid
    seed, tile_key, keep_bounds = ctx.seed, ctx.key, ctx.core_bounds
    check_pixel_size(pixel_size)
    ids = _check_mask(tree_region_ids, rgb.shape[:2], "tree_region_ids").astype(np.int64)
    if dem is not None:
        dem = _check_mask(dem, rgb.shape[:2], "dem")
    if valid is not None:
        ids = np.where(_check_mask(valid, rgb.shape[:2], "valid").astype(bool), ids, 0)
    for rid, kind in region_kinds.items():
        if kind not in ("clustered", "linear"):
            raise InputError("tree_regions", f"region {rid}: kind must be 'clustered' or 'linear', got {kind!r}")
    present = [int(v) for v in np.unique(ids) if v != 0]
    linear_ids = [r for r in present if region_kinds.get(r, "clustered") == "linear"]
    clustered_ids = [r for r in present if r not in linear_ids]
    forest = np.isin(ids, clustered_ids) if clustered_ids else np.zeros(ids.shape, bool)
    info: dict = {"clustered_regions": len(clustered_ids), "linear_regions": len(linear_ids),
                  "forest_px": int(forest.sum())}

    clusters = None
    r_mean_m = params.crown_radius_m
    if r_mean_m is None:
        r_mean_m = estimate_crown_radius(rgb, forest | np.isin(ids, linear_ids), pixel_size) if present else 3.0
    info["crown_radius_m"] = float(r_mean_m)
    index = BoxIndex(r_max=params.box_scale * 1.41 * r_mean_m / pixel_size + 1e-6)
    origin = world_pixel_origin(transform) if params.n_trees is None else (0, 0)
    cols_all, rows_all, rad_all, src_all, reg_all, clus_all = [], [], [], [], [], []

    if forest.sum() >= params.min_region_px:
        gen = _rng(seed, tile_key, "trees", "cluster")
        labels, centres, shares = cluster_colours(rgb, forest, params.k, gen, params.kmeans_sample)
        if params.weights is not None and len(params.weights) == len(shares):
            weights = np.asarray(params.weights, float)
            roles = [ROLE_GROUND if w == 0 else ROLE_CANOPY for w in weights]
        elif params.weights is not None:
            raise ConfigError("trees.weights", f"{len(params.weights)} weights given but the forest mask has only "
                                               f"{len(shares)} distinct colour clusters")
        else:
            weights, roles = auto_cluster_weights(centres, params.shadow_weight)
        probs = cluster_probabilities(shares, weights)
        clusters = ColourClusters(labels, centres, shares, weights, roles, probs)
        canopy_px = sum(int((labels == i).sum()) for i, r in enumerate(roles) if r == ROLE_CANOPY)
        if canopy_px == 0:
            canopy_px = int(sum((labels == i).sum() for i in range(len(roles)) if weights[i] > 0))
        canopy_area = canopy_px * pixel_size**2
        t = params.n_trees if params.n_trees is not None else default_tree_count(canopy_area, r_mean_m)
        info.update(canopy_area_m2=float(canopy_area), trees_requested=int(t))
        if params.n_trees is None:  # world-anchored: the same trees whatever tile sees them (issue 16)
            w_ref = float(np.max(weights))  # the densest cluster gets the paper's canopy density
            rel = np.where(labels >= 0, np.asarray(weights, float)[np.maximum(labels, 0)] / w_ref, 0.0)
            c, r, rad, winfo = place_world_cluster_trees(labels, rel, r_mean_m / pixel_size, pixel_size, seed,
                                                         origin, index, params)
            info.update(placement="world", rejected=winfo["rejected"], candidates=winfo["candidates"],
                        cluster_trees=int(len(c)))
        else:  # an explicit count for this tile (edits, Table 2 variants): eq. 5-6 with redraws
            c, r, rad, att, rej = place_cluster_trees(labels, probs, int(t), r_mean_m / pixel_size,
                                                      gen, index, params)
            info.update(placement="count", attempts=int(att), rejected=int(rej), cluster_trees=int(len(c)))
        clus_all.append(labels[np.clip(r.astype(int), 0, ids.shape[0] - 1), np.clip(c.astype(int), 0, ids.shape[1] - 1)])
        # region id of each tree
        reg = ids[np.clip(r.astype(int), 0, ids.shape[0] - 1), np.clip(c.astype(int), 0, ids.shape[1] - 1)]
        cols_all.append(c); rows_all.append(r); rad_all.append(rad)
        src_all.append(np.full(len(c), "cluster", object)); reg_all.append(reg)
    else:
        info.update(cluster_trees=0)

    n_line = 0
    lum = _luminance(rgb) if linear_ids else None
    spacings = []
    for rid in linear_ids:
        if params.n_trees is None:  # world-anchored (issue 16): same trees in every tile that sees them
            mask = ids == rid
            h = params.line_spacing_m
            if h is None:
                h = estimate_line_spacing(lum, _smooth_lines(skeleton_polylines(mask), params.line_min_length_m
                                                             / pixel_size), pixel_size, r_mean_m)
            c, r, rad = place_world_line_trees(mask, pixel_size, r_mean_m, float(h), seed, origin, index, params)
        else:
            gen = _rng(seed, tile_key, "trees", "line", rid)
            c, r, rad, h = place_line_trees(ids == rid, pixel_size, r_mean_m, params.line_spacing_m, gen, index,
                                            params, lum=lum)
        spacings.append(h)
        n_line += len(c)
        cols_all.append(c); rows_all.append(r); rad_all.append(rad)
        src_all.append(np.full(len(c), "line", object)); reg_all.append(np.full(len(c), rid, np.int64))
        clus_all.append(np.full(len(c), -1, np.int64))
    info["line_trees"] = int(n_line)
    info["line_spacing_m"] = float(np.mean(spacings)) if spacings else None
    info["box_scale"] = float(params.box_scale)

    if not cols_all or sum(len(c) for c in cols_all) == 0:
        info["trees"] = 0
        return TreePlacement(_empty_points(crs), clusters, info)
    cols = np.concatenate(cols_all); rows = np.concatenate(rows_all)
    rad_px = np.concatenate(rad_all); src = np.concatenate(src_all); reg = np.concatenate(reg_all)
    # attributes, seeded per tile (deterministic whatever the count)
    n = len(cols)
    sp = np.asarray(params.species, object)
    pw = np.ones(len(sp)) if params.species_weights is None else np.asarray(params.species_weights, float)
    if params.n_trees is None:  # world-anchored: a tree's attributes do not depend on the tile
        wx = np.floor(cols).astype(np.int64) + origin[0]
        wy = np.floor(rows).astype(np.int64) + origin[1]
        u_sp = world_uniform(seed, wx, wy, _S_SPECIES)
        z_h = (np.sqrt(-2.0 * np.log(np.maximum(world_uniform(seed, wx, wy, _S_H1), 1e-12)))
               * np.cos(2 * np.pi * world_uniform(seed, wx, wy, _S_H2)))
    else:
        gen = _rng(seed, tile_key, "trees", "attributes")
        u_sp, z_h = gen.random(n), gen.standard_normal(n)
    species = sp[np.minimum(np.searchsorted(np.cumsum(pw) / pw.sum(), u_sp, side="right"), len(sp) - 1)]
    crown = rad_px * pixel_size
    height = crown * params.height_ratio * np.clip(1.0 + params.height_jitter * z_h, 0.6, 1.5)
    # appearance (issue 21): the crown's colour in the image, its cluster and foliage state
    clus = np.concatenate(clus_all).astype(np.int64)
    crown_px = np.zeros(ids.shape, bool)
    if clusters is not None:
        canopy_ids = [i for i, ro in enumerate(clusters.roles) if ro == ROLE_CANOPY]
        crown_px |= np.isin(clusters.labels, canopy_ids)
    if linear_ids:  # linear regions: their lit half (crown tops, not the shadows between)
        lin = np.isin(ids, linear_ids)
        k = max(3, 2 * int(round(r_mean_m / pixel_size)) + 1)
        lw = lin.astype(np.float32)
        local = cv2.blur(lum.astype(np.float32) * lw, (k, k)) / np.maximum(cv2.blur(lw, (k, k)), 1e-6)
        crown_px |= lin & (lum >= local)
    fallback = np.zeros((n, 3))
    if clusters is not None and (clus >= 0).any():
        fallback[clus >= 0] = clusters.centres[clus[clus >= 0]]
    if (clus < 0).any():
        fallback[clus < 0] = rgb[crown_px].mean(0) if crown_px.any() else rgb.reshape(-1, 3).mean(0)
    crown_rgb = crown_appearance(rgb, cols, rows, r_mean_m / pixel_size, crown_px, fallback, params)
    extra = {"crown_r": crown_rgb[:, 0].round(1), "crown_g": crown_rgb[:, 1].round(1),
             "crown_b": crown_rgb[:, 2].round(1), "cluster": clus, "leaf": leaf_state(crown_rgb, params)}
    pts = tree_points_table(cols, rows, crown, height, species, src, reg, transform=transform, crs=crs, dem=dem,
                            keep_bounds=keep_bounds, extra=extra)
    info["trees"] = int(len(pts))
    info["leaf"] = {s: int((pts["leaf"] == s).sum()) for s in LEAF_STATES}
    return TreePlacement(pts, clusters, info)


def tree_points_table(cols, rows, crown, height, species, source, region_id, *, transform, crs, dem=None,
                      keep_bounds=None, extra: Mapping | None = None) -> gpd.GeoDataFrame:
    """Tree points (``TREE_COLUMNS``) from pixel positions and attributes.

    ``z`` is sampled from ``dem`` (same grid as the pixel positions; 0 where missing);
    only trees whose anchor lies in ``keep_bounds`` (x0, y0, x1, y1; half-open) are kept.
    ``extra``: further columns (name -> array of one value per tree), after :data:`TREE_COLUMNS`.
    Shared by the tree PLM and the evaluation baseline.
    """
    cols = np.asarray(cols, float)
    rows = np.asarray(rows, float)
    n = len(cols)
    xs, ys = pixel_to_world(transform, cols, rows, centre=False)
    if dem is not None:
        z = np.asarray(dem, float)[np.clip(rows.astype(int), 0, dem.shape[0] - 1),
                                   np.clip(cols.astype(int), 0, dem.shape[1] - 1)]
        z = np.where(np.isfinite(z), z, 0.0)
    else:
        z = np.zeros(n)
    keep = np.ones(n, bool)
    if keep_bounds is not None:
        keep = Bounds(*keep_bounds).contains(xs, ys)
    src = np.asarray(source, object)
    if src.ndim == 0:
        src = np.full(n, src.item(), object)
    df = pd.DataFrame({
        "tree_id": np.arange(int(keep.sum()), dtype=np.int64),
        "x": xs[keep], "y": ys[keep], "z": z[keep], "crown_radius": np.asarray(crown)[keep],
        "height": np.asarray(height)[keep], "species": np.asarray(species, object)[keep], "source": src[keep],
        "region_id": np.asarray(region_id)[keep].astype(np.int64),
        **{k: np.asarray(v)[keep] for k, v in (extra or {}).items()},
    })
    return gpd.GeoDataFrame(df, geometry=_shp_points(df["x"].to_numpy(), df["y"].to_numpy()), crs=crs)


#: bump when the placement algorithm changes (Dagster code_version of tree_points)
__all__ += ["preview_trees", "tree_points_table"]


def preview_trees(rgb: np.ndarray, points: gpd.GeoDataFrame, transform) -> np.ndarray:
    """The image with each tree's crown drawn as a circle (red: cluster rule, yellow: line rule)."""
    out = np.ascontiguousarray(np.asarray(rgb)[..., :3].copy())
    if len(points) == 0:
        return out
    inv = ~transform
    px = abs(transform.a)
    for x, y, r, src in zip(points["x"], points["y"], points["crown_radius"], points["source"]):
        c, rw = inv * (x, y)
        cv2.circle(out, (int(c), int(rw)), max(1, int(round(r / px))),
                   (255, 40, 40) if src == "cluster" else (255, 230, 0), max(1, int(round(0.3 / px))))
    return out
