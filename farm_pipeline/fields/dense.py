"""Iterative rule-based sampling of dense strands (paper sec. 5.2.2, "Iterative sampling").

The deformed sparse strands form the *reference set*; dense strands are added to the
*sampled set* round by round.  Each round (paper's steps 1-4):

1. **Start.**  The first round starts on a reference line inside the field (the longest
   reference strand, at its middle); later rounds start at a designated coordinate: the
   field pixel farthest from every sampled strand (the largest remaining gap).
2. **Initial direction** from a window around the start: the direction of the nearest
   point on a reference strand within ``reference_radius_px``; otherwise that of the
   nearest point of a sampled strand within ``sampled_radius_px``; otherwise the image's
   orientation field (or, for a field without orientation signal, the fallback angle).
3. **Initial points** at equal intervals (the strand spacing) along both normal
   directions, walking along the local normal, until they leave the field or conflict
   with previously sampled strands (closer than ``conflict_factor x spacing``).
4. **Tracing** of all initial points of the round, both ways, simultaneously, by the
   paper's three rules:

   1) the search direction is the (inverse-distance weighted, doubled-angle) average of
      the directions of the nearest points on the *different* reference strands nearby;
   2) sampled strands nearby (from earlier rounds) enter that average with their own
      direction field, so the new strand continues their curvature (where no reference is
      near, they alone steer);
   3) a strand stops when it crosses a reference segment whose direction deviates by
      more than ``deviation_stop``, when it leaves the field, and (to keep the rows from
      crossing) when it comes closer than ``conflict_factor x spacing`` to another strand.

Rounds repeat until every field pixel lies within about half a spacing of a strand (or
``max_rounds``).  The spacing is the crop's row spacing in pixels, or a whole multiple of
it where rows are finer than the imagery (see :func:`strand_spacing`): the crop rows between
two dense strands are laid by :mod:`farm_pipeline.fields.placement` ("interpolating [the real
planting spacing] into a high-resolution mask", sec. 5.2.2).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import cv2
import numpy as np
from pydantic import BaseModel, ConfigDict, Field
from scipy.spatial import cKDTree

from farm_pipeline.core.errors import InputError

__all__ = ["DenseParams", "DenseResult", "dense_strands", "strand_spacing", "reference_direction_field"]


class DenseParams(BaseModel):
    """Parameters of the iterative dense sampling (sec. 5.2.2).

    Attributes
    ----------
    step_px : float
        Tracing step length (pixels).
    reference_radius_px : float
        "Nearby" for reference strands (rule 1, step 2).
    sampled_radius_factor : float
        "Nearby" for sampled strands, in spacings (rule 2, step 2).
    deviation_stop : float
        Rule 3: crossing a reference segment deviating by more than this stops a strand.
    max_turn : float
        Largest change of heading per step (radians); keeps strands smooth.
    conflict_factor : float
        Two strands conflict when closer than this many spacings.
    gap_factor : float
        A new round starts while some field pixel is farther than this many spacings from
        every strand.
    min_length_factor : float
        Strands shorter than this many spacings are dropped.
    max_rounds : int
    min_gap_share : float
        Rounds also stop when the uncovered pixels are fewer than this share of the field.
    starts_per_round : int
        Gaps more than 4 spacings apart are independent rounds; up to this many of them
        are started together (like running those rounds one after another, in fewer
        passes); rows traced from two starts that meet head-on are joined.
    grid_stride : int
        Stride (pixels) of the precomputed reference direction field.
    """

    model_config = ConfigDict(extra="forbid")

    step_px: float = Field(3.0, gt=0)
    reference_radius_px: float = Field(80.0, gt=0)
    sampled_radius_factor: float = Field(2.0, gt=0)
    deviation_stop: float = Field(math.pi / 4, gt=0, le=math.pi / 2)
    max_turn: float = Field(math.pi / 12, gt=0)
    conflict_factor: float = Field(0.45, gt=0, lt=1)
    gap_factor: float = Field(0.55, gt=0)
    min_length_factor: float = Field(1.0, ge=0)
    max_rounds: int = Field(300, ge=1)
    min_gap_share: float = Field(0.002, ge=0, lt=1)
    starts_per_round: int = Field(8, ge=1)
    grid_stride: int = Field(2, ge=1)


@dataclass
class DenseResult:
    """Dense strands of one field.

    Attributes
    ----------
    strands : list of ndarray
        ``(N, 2)`` (col, row) polylines.
    spacing_px : float
        Spacing they were laid at.
    rounds : int
        Sampling rounds run.
    notes : list of str
        What fallbacks were used (e.g. no reference strand near some start point).
    """

    strands: list = field(default_factory=list)
    spacing_px: float = 0.0
    rounds: int = 0
    notes: list = field(default_factory=list)


def strand_spacing(row_spacing_m: float, pixel_size: float, min_px: float = 4.0) -> tuple[float, int]:
    """Dense-strand spacing (pixels) and the number of crop rows each strand stands for.

    The spacing is ``k * row_spacing`` with the smallest whole ``k`` that makes it at least
    ``min_px`` pixels, so rows finer than the imagery are interpolated between strands.
    """
    if row_spacing_m <= 0 or pixel_size <= 0:
        raise InputError("row_spacing_m", f"row spacing and pixel size must be > 0, got {row_spacing_m}, {pixel_size}")
    k = max(1, int(math.ceil(min_px * pixel_size / row_spacing_m - 1e-9)))
    return k * row_spacing_m / pixel_size, k


def _tangents(s: np.ndarray) -> np.ndarray:
    d = np.gradient(s, axis=0)
    return d / (np.linalg.norm(d, axis=1, keepdims=True) + 1e-12)


def reference_direction_field(shape, mask, strands, radius, stride=2, k=12):
    """Rule 1 on a grid: doubled-angle average of the nearest points of distinct strands.

    Returns ``(vx, vy, has)`` at full resolution: the averaged doubled-angle vector
    (normalised) and whether any reference strand lies within ``radius``.
    """
    H, W = shape
    vx = np.zeros((H, W), np.float32)
    vy = np.zeros((H, W), np.float32)
    has = np.zeros((H, W), bool)
    if not strands:
        return vx, vy, has
    P = np.concatenate(strands)
    T = np.concatenate([_tangents(s) for s in strands])
    ids = np.concatenate([np.full(len(s), i) for i, s in enumerate(strands)])
    tree = cKDTree(P)
    gr, gc = np.mgrid[0:H:stride, 0:W:stride]
    gm = mask[gr, gc]
    q = np.stack([gc[gm], gr[gm]], axis=1).astype(np.float64)
    if len(q) == 0:
        return vx, vy, has
    kk = min(k, len(P))
    dist, nb = tree.query(q, k=kk, distance_upper_bound=radius)
    if kk == 1:
        dist, nb = dist[:, None], nb[:, None]
    ok = np.isfinite(dist)
    nbc = np.where(ok, nb, 0)
    sid = np.where(ok, ids[nbc], -1)
    # nearest point per distinct strand: drop later columns with an id seen before
    dup = np.zeros_like(ok)
    for j in range(1, kk):
        dup[:, j] = (sid[:, :j] == sid[:, j : j + 1]).any(axis=1)
    ok &= ~dup
    w = np.where(ok, 1.0 / (dist + 1.0), 0.0)
    tx, ty = T[nbc, 0], T[nbc, 1]
    cx = (w * (tx * tx - ty * ty)).sum(1)
    cy = (w * (2 * tx * ty)).sum(1)
    n = np.hypot(cx, cy)
    good = n > 1e-9
    gvx = np.zeros(gr.shape, np.float32)
    gvy = np.zeros(gr.shape, np.float32)
    ghas = np.zeros(gr.shape, np.uint8)
    sel = np.zeros(gm.sum(), bool)
    sel[good] = True
    tmpx = np.zeros(gm.sum(), np.float32)
    tmpy = np.zeros(gm.sum(), np.float32)
    tmpx[good] = cx[good] / n[good]
    tmpy[good] = cy[good] / n[good]
    gvx[gm] = tmpx
    gvy[gm] = tmpy
    ghas[gm] = sel
    if stride > 1:
        vx = cv2.resize(gvx, (W, H), interpolation=cv2.INTER_NEAREST)[:H, :W]
        vy = cv2.resize(gvy, (W, H), interpolation=cv2.INTER_NEAREST)[:H, :W]
        has = cv2.resize(ghas, (W, H), interpolation=cv2.INTER_NEAREST)[:H, :W].astype(bool)
        # nearest-resize puts grid cell (i, j) over pixels [i*stride, (i+1)*stride)
    else:
        vx, vy, has = gvx, gvy, ghas.astype(bool)
    return vx, vy, has & mask


def _splat_tangents(acc: np.ndarray, strands) -> None:
    """Add the doubled-angle tangents of ``strands`` to ``acc (3, H, W)`` (cos 2a, sin 2a, count)."""
    _, H, W = acc.shape
    for s in strands:
        t = _tangents(s)
        c = np.clip(np.round(s[:, 0]).astype(int), 0, W - 1)
        r = np.clip(np.round(s[:, 1]).astype(int), 0, H - 1)
        np.add.at(acc[0], (r, c), t[:, 0] ** 2 - t[:, 1] ** 2)
        np.add.at(acc[1], (r, c), 2 * t[:, 0] * t[:, 1])
        np.add.at(acc[2], (r, c), 1.0)


def _sampled_field(acc: np.ndarray, sigma: float):
    """Rule 2: direction field of the sampled strands (normalised convolution of tangents)."""
    ax = cv2.GaussianBlur(acc[0], (0, 0), sigma)
    ay = cv2.GaussianBlur(acc[1], (0, 0), sigma)
    wt = cv2.GaussianBlur(acc[2], (0, 0), sigma)
    n = np.maximum(np.hypot(ax, ay), 1e-9)
    has = wt > 0.05 / sigma
    return np.where(has, ax / n, 0), np.where(has, ay / n, 0), has


def _disk(radius: float) -> tuple[np.ndarray, np.ndarray]:
    R = int(math.floor(radius))
    yy, xx = np.mgrid[-R : R + 1, -R : R + 1]
    keep = xx * xx + yy * yy <= radius * radius + 1e-9
    return yy[keep], xx[keep]


def _join_head_on(polys: list, merges: list, K: int):
    """Join strands whose tips met head-on; yields ``(member strand indices, polyline)``.

    ``polys[k]`` runs from its backward tip (half-strand ``K + k``) to its forward tip
    (half-strand ``k``); ``merges`` pairs half-strands that met.
    """
    def end(g):
        return (g % K, "f" if g < K else "b")

    link: dict = {}
    for g1, g2 in merges:
        a, b = end(g1), end(g2)
        if a in link or b in link or a[0] == b[0]:
            continue
        link[a] = b
        link[b] = a
    used: set = set()
    for k in range(K):
        if k in used:
            continue
        cur, free = k, "b"  # walk back to the start of k's chain
        seen = {k}
        while (cur, free) in link:
            nk, ne = link[(cur, free)]
            if nk in seen:
                break
            seen.add(nk)
            cur, free = nk, ("f" if ne == "b" else "b")
        members, parts, entry = [], [], free
        while True:
            used.add(cur)
            members.append(cur)
            pk = polys[cur] if entry == "b" else polys[cur][::-1]
            parts.append(pk if not parts else pk[1:])
            out = "f" if entry == "b" else "b"
            nxt = link.get((cur, out))
            if nxt is None or nxt[0] in used:
                break
            cur, entry = nxt
        yield members, np.concatenate(parts)


def _reference_angle_raster(shape, reference) -> np.ndarray:
    """Reference raster for rule 3: angle (mod pi) of the reference segment at each pixel, -1 elsewhere."""
    ref_ang = np.full(shape, -1.0, np.float32)
    for s in reference:
        q = np.round(s).astype(np.int32)
        for a, b in zip(q[:-1], q[1:]):
            ang = math.atan2(b[1] - a[1], b[0] - a[0]) % math.pi
            cv2.line(ref_ang, (int(a[0]), int(a[1])), (int(b[0]), int(b[1])), float(ang), 2)
    return ref_ang


class _Sampler:
    """State of the iterative sampling of one field (sec. 5.2.2): rasters shared by the rounds.

    ``owner`` holds the id of the strand whose conflict disk covers each pixel, ``centre`` a
    thin raster of all sampled strands, ``tried`` the start areas that produced nothing;
    ``dir_img`` / ``none_img`` are the combined direction field of rules 1 and 2 and where
    neither applies (fallback).
    """

    def __init__(self, m, reference, sp, p, fb):
        H, W = m.shape
        self.m, self.reference, self.sp, self.p, self.fb = m, reference, sp, p, fb
        self.H, self.W = H, W
        self.step = min(p.step_px, 0.75 * sp)  # <= 2 x conflict radius: the stamped band stays continuous
        self.rc = p.conflict_factor * sp
        self.dr, self.dc = _disk(max(self.rc, 0.75))
        self.rvx, self.rvy, self.rhas = reference_direction_field((H, W), m, reference, p.reference_radius_px,
                                                                  p.grid_stride)
        self.ref_ang = _reference_angle_raster((H, W), reference)
        self.bdist = cv2.distanceTransform(np.pad(m, 1).astype(np.uint8), cv2.DIST_L2, 5)[1:-1, 1:-1]
        self.owner = np.zeros((H, W), np.int32)
        self.centre = np.zeros((H, W), np.uint8)  # thin raster of all sampled strands
        self.tried = np.zeros((H, W), np.uint8)
        self.sampled: list[np.ndarray] = []
        self.acc = np.zeros((3, H, W), np.float32)
        self.n_mask = int(m.sum())
        self.svx = np.zeros((H, W), np.float32)
        self.svy = np.zeros((H, W), np.float32)
        self.shas = np.zeros((H, W), bool)
        self.next_id = 1
        self.max_steps = int(4 * (H + W) / self.step) + 10
        self.rebuild_direction()

    def rebuild_direction(self):
        """Rules 1 and 2 (and fallbacks) on the whole field: doubled-angle mean -> angle mod pi."""
        rhas, shas = self.rhas, self.shas
        w_s = np.where(rhas, 0.5, 1.0)
        cx = np.where(rhas, self.rvx, 0.0) + np.where(shas, self.svx, 0.0) * w_s
        cy = np.where(rhas, self.rvy, 0.0) + np.where(shas, self.svy, 0.0) * w_s
        none = ~(rhas | shas)
        self.dir_img = np.where(none, self.fb, 0.5 * np.arctan2(cy, cx)).astype(np.float32)
        self.none_img = none

    @staticmethod
    def idx(pts):
        """Nearest pixel (col, row) of ``(N, 2)`` points."""
        c = np.floor(pts[:, 0] + 0.5).astype(np.int64)
        r = np.floor(pts[:, 1] + 0.5).astype(np.int64)
        return c, r

    def direction_at(self, pts: np.ndarray):
        """Direction (mod pi) and fallback flag at the pixels of ``pts`` (clamped to the image)."""
        c, r = self.idx(pts)
        c = np.minimum(np.maximum(c, 0), self.W - 1)
        r = np.minimum(np.maximum(r, 0), self.H - 1)
        return self.dir_img[r, c], self.none_img[r, c]

    def inside(self, pts):
        """Whether ``pts`` lie in the field, and their (clamped) pixels."""
        c, r = self.idx(pts)
        W, H = self.W, self.H
        ok = (c >= 0) & (c < W) & (r >= 0) & (r < H)
        c = np.minimum(np.maximum(c, 0), W - 1)
        r = np.minimum(np.maximum(r, 0), H - 1)
        ok &= self.m[r, c]
        return ok, c, r

    def conflict_free(self, c, r):
        """A seed may lie anywhere farther than the conflict distance from sampled strands."""
        return self.owner[r, c] == 0

    def start_points(self, rnd: int):
        """Step 1: the start point(s) of round ``rnd``; ``None`` when the field is covered.

        Round 0 starts on the longest reference strand, at its middle; otherwise (and later)
        at the largest remaining gaps, up to ``starts_per_round`` of them far apart.
        """
        p, sp, m = self.p, self.sp, self.m
        H, W = self.H, self.W
        starts = []
        if rnd == 0 and self.reference:
            longest = max(self.reference, key=lambda s: np.hypot(*np.diff(s, axis=0).T).sum())
            cand = longest[len(longest) // 2]
            ok, _, _ = self.inside(cand[None])
            if ok[0]:
                starts = [cand]
        if not starts:
            if self.centre.any():
                ds = cv2.distanceTransform((self.centre == 0).astype(np.uint8), cv2.DIST_L2, 5)
            else:
                ds = np.full((H, W), 1e9, np.float32)
            score = np.minimum(ds, self.bdist + 0.5 * sp)
            # only pixels where a seed would not conflict with sampled strands can start a round
            score[~m | (self.tried > 0) | (self.owner > 0) | (ds <= self.rc + 1.0)] = -1
            gap = score > p.gap_factor * sp
            if not gap.any() or gap.sum() < p.min_gap_share * self.n_mask:
                return None
            # far-apart gaps are filled in one pass (independent rounds); rows traced from two
            # of them that meet head-on are joined into one strand
            sup = max(2, int(4 * sp))
            for _ in range(1 if rnd == 0 else p.starts_per_round):
                flat = int(np.argmax(score))
                if score.flat[flat] <= p.gap_factor * sp:
                    break
                sc_, sr_ = flat % W, flat // W
                starts.append(np.array([sc_, sr_], float))
                score[max(0, sr_ - sup):sr_ + sup + 1, max(0, sc_ - sup):sc_ + sup + 1] = -1
            if not starts:
                return None
        return starts

    def normal_walk(self, start, ang: float, sgn: float, seeds: list) -> None:
        """Step 3 along one normal: append initial points at spacing intervals to ``seeds``.

        Walks the local normal from ``start`` until leaving the field or meeting a
        sampled strand's conflict disk.
        """
        # one point at a time: plain floats (the same IEEE arithmetic as the array
        # helpers, without numpy's per-call overhead on 1-element arrays; issue 19)
        H, W, m, owner, dir_img = self.H, self.W, self.m, self.owner, self.dir_img
        step, sp = self.step, self.sp
        px_, py_ = float(start[0]), float(start[1])
        nx_, ny_ = -math.sin(ang) * sgn, math.cos(ang) * sgn
        travelled = 0.0
        for _ in range(self.max_steps):
            c1 = min(max(math.floor(px_ + 0.5), 0), W - 1)
            r1 = min(max(math.floor(py_ + 0.5), 0), H - 1)
            a = float(dir_img[r1, c1])
            lx, ly = -math.sin(a), math.cos(a)
            if lx * nx_ + ly * ny_ < 0:
                lx, ly = -lx, -ly
            nx_, ny_ = lx, ly
            sub = min(step, sp - travelled)
            px_, py_ = px_ + sub * nx_, py_ + sub * ny_
            travelled += sub
            c1, r1 = math.floor(px_ + 0.5), math.floor(py_ + 0.5)
            if not (0 <= c1 < W and 0 <= r1 < H and m[r1, c1]):
                break
            if travelled + 1e-9 >= sp:
                if owner[r1, c1] != 0:
                    break
                seeds.append(np.array([px_, py_]))
                travelled = 0.0

    def initial_points(self, starts, rnd: int, notes: list) -> np.ndarray:
        """Steps 2 and 3: initial direction at each start, initial points along both normals.

        Returns the seeds that lie in the field, conflict with no sampled strand and are at
        least 0.9 spacing apart.
        """
        seeds = []
        for start in starts:
            # ---- step 2: initial direction ---------------------------------------------
            a0, none0 = self.direction_at(start[None])
            if none0[0]:
                notes.append(f"round {rnd}: no strand near start, used fallback direction")
            # ---- step 3: initial points along both normals (walking the local normal) --
            seeds.append(start.copy())
            for sgn in (1.0, -1.0):
                self.normal_walk(start, float(a0[0]), sgn, seeds)
        seeds = np.asarray(seeds)
        ok, c, r = self.inside(seeds)
        ok &= self.conflict_free(c, r)
        seeds = seeds[ok]
        if len(seeds) > 1:  # walks from different starts may overlap: keep seeds >= 0.9 spacing apart
            keep = np.ones(len(seeds), bool)
            for i, j in sorted(cKDTree(seeds).query_pairs(0.9 * self.sp)):
                if keep[i] and keep[j]:
                    keep[j] = False
            seeds = seeds[keep]
        return seeds

    def mark_tried(self, starts) -> None:
        """Exclude the areas around ``starts`` from later start points (they produced nothing)."""
        for st_ in starts:
            cv2.circle(self.tried, (int(st_[0]), int(st_[1])), max(2, int(2 * self.sp)), 1, -1)

    def stamp(self, c, r, tids) -> None:
        """Claim the free pixels of the conflict disks at pixels ``(c, r)`` for strands ``tids``."""
        H, W, owner = self.H, self.W, self.owner
        rr = np.minimum(np.maximum(r[:, None] + self.dr[None], 0), H - 1)
        cc = np.minimum(np.maximum(c[:, None] + self.dc[None], 0), W - 1)
        free = owner[rr, cc] == 0
        owner[rr[free], cc[free]] = np.repeat(tids, free.sum(1))

    def trace(self, seeds: np.ndarray, ids: np.ndarray):
        """Step 4: trace all strands of the round from ``seeds``, both ways, simultaneously.

        Applies rules 1-3 (direction from the combined field, stop at deviating reference
        segments, at the field's edge and at other strands' conflict disks).  Returns the
        tip history ``(S, 2K, 2)``, the alive flags ``(S, 2K)`` and the half-strand pairs
        that met head-on.
        """
        p, sp, rc, step = self.p, self.sp, self.rc, self.step
        owner, ref_ang = self.owner, self.ref_ang
        K = len(seeds)
        # claim the seed pixels
        c0 = np.round(seeds[:, 0]).astype(int)
        r0 = np.round(seeds[:, 1]).astype(int)
        a_seed, _ = self.direction_at(seeds)
        tip = np.concatenate([seeds, seeds])
        head = np.concatenate([a_seed, a_seed + math.pi])
        tid = np.concatenate([ids, ids])
        H, W = self.H, self.W
        rr = np.clip(r0[:, None] + self.dr[None], 0, H - 1)
        cc = np.clip(c0[:, None] + self.dc[None], 0, W - 1)
        free = owner[rr, cc] == 0
        owner[rr[free], cc[free]] = np.repeat(ids, free.sum(1))
        merges: list[tuple[int, int]] = []  # half-strands that met head-on
        hist = [tip.copy()]  # tip positions after every step (frozen once stopped)
        alive = [np.ones(2 * K, bool)]
        active = np.ones(2 * K, bool)
        for _ in range(self.max_steps):
            ia = np.flatnonzero(active)
            if len(ia) == 0:
                break
            a, none = self.direction_at(tip[ia])
            # align the mod-pi direction with the current heading, limit the turn
            d = np.mod(a - head[ia] + math.pi / 2, math.pi) - math.pi / 2
            d = np.clip(d, -p.max_turn, p.max_turn)
            h = head[ia] + d
            nxt = tip[ia] + step * np.stack([np.cos(h), np.sin(h)], axis=1)
            ok, c, r = self.inside(nxt)
            # conflict with other strands (stamped disks)
            own = owner[r, c]
            ok &= (own == 0) | (own == tid[ia])
            # look a little further ahead so strands stop before touching
            ahead = nxt + (rc * 0.5) * np.stack([np.cos(h), np.sin(h)], axis=1)
            oka, ca, ra = self.inside(ahead)
            own_a = owner[ra, ca]
            ok &= (own_a == 0) | (own_a == tid[ia]) | ~oka
            # rule 3: crossing a strongly deviating reference segment
            ra_ = ref_ang[r, c]
            dev = np.abs(np.mod(ra_ - np.mod(h, math.pi) + math.pi / 2, math.pi) - math.pi / 2)
            ok &= ~((ra_ >= 0) & (dev > p.deviation_stop))
            # two tips of this step meeting each other: the later one stops
            cand = np.flatnonzero(ok)
            if len(cand) > 1:
                pairs = cKDTree(nxt[cand]).query_pairs(2.0 * rc, output_type="ndarray")
                if len(pairs):
                    ti, tj = cand[pairs[:, 0]], cand[pairs[:, 1]]
                    diff = tid[ia[ti]] != tid[ia[tj]]
                    # head-on (one row traced from two seeds): both stop and are joined later
                    dvec = nxt[tj] - nxt[ti]
                    lateral = np.abs(dvec[:, 0] * np.sin(h[ti]) - dvec[:, 1] * np.cos(h[ti]))
                    head_on = diff & (np.cos(h[ti] - h[tj]) < -0.8) & (lateral < 0.35 * sp)
                    for a_, b_ in zip(ia[ti[head_on]], ia[tj[head_on]]):
                        merges.append((int(a_), int(b_)))
                    ok[ti[head_on]] = False
                    ok[tj[head_on]] = False
                    ok[np.maximum(ti, tj)[diff & ~head_on]] = False
            stop = ia[~ok]
            active[stop] = False
            go = ia[ok]
            if len(go) == 0:
                break
            tip[go] = nxt[ok]
            head[go] = h[ok]
            # stamp the conflict disks of the advanced tips
            self.stamp(c[ok], r[ok], tid[go])
            hist.append(tip.copy())
            alive.append(active.copy())
        return np.stack(hist), np.stack(alive), merges

    def assemble(self, hist_a, alive_a, merges, ids) -> list:
        """Strands of the round: both halves of each seed joined, head-on meetings joined.

        Strands shorter than ``min_length_factor`` spacings are dropped and their pixels
        released.
        """
        K = len(ids)
        new = []
        dropped = []
        polys = []
        for k in range(K):
            fw = hist_a[alive_a[:, k], k]
            bw = hist_a[alive_a[:, K + k], K + k]
            polys.append(np.concatenate([bw[::-1], fw[1:]]) if len(fw) > 1 else bw[::-1])
        for members, s in _join_head_on(polys, merges, K):
            length = np.hypot(*np.diff(s, axis=0).T).sum() if len(s) > 1 else 0.0
            if len(s) >= 2 and length >= self.p.min_length_factor * self.sp:
                new.append(s)
            else:
                dropped.extend(ids[k] for k in members)
        if dropped:
            self.owner[np.isin(self.owner, dropped)] = 0
        return new

    def add_sampled(self, new: list) -> None:
        """Move ``new`` strands into the sampled set and refresh the rule-2 direction field."""
        for s in new:
            cv2.polylines(self.centre, [np.round(s).astype(np.int32).reshape(-1, 1, 2)], False, 1, 1)
        self.sampled.extend(new)
        _splat_tangents(self.acc, new)
        self.svx, self.svy, self.shas = _sampled_field(self.acc, max(1.0, self.sp))
        self.shas &= self.m
        self.rebuild_direction()

    def run(self, res: DenseResult) -> None:
        """Sampling rounds (steps 1-4) until the field is covered or ``max_rounds``."""
        for rnd in range(self.p.max_rounds):
            starts = self.start_points(rnd)
            if starts is None:
                break
            res.rounds = rnd + 1
            seeds = self.initial_points(starts, rnd, res.notes)
            if len(seeds) == 0:
                self.mark_tried(starts)
                continue
            K = len(seeds)
            ids = np.arange(self.next_id, self.next_id + K)
            self.next_id += K
            hist_a, alive_a, merges = self.trace(seeds, ids)
            new = self.assemble(hist_a, alive_a, merges, ids)
            if not new:
                self.mark_tried(starts)
                continue
            self.add_sampled(new)
        res.strands = self.sampled


def _fallback_field(fallback_angle, shape) -> np.ndarray:
    """The fallback row direction as an ``(H, W)`` float32 array (default 0, along +col)."""
    if fallback_angle is None:
        return np.zeros(shape, np.float32)
    if np.isscalar(fallback_angle) or np.ndim(fallback_angle) == 0:
        return np.full(shape, float(fallback_angle), np.float32)
    fb = np.asarray(fallback_angle, np.float32)
    if fb.shape != shape:
        raise InputError("fallback_angle", f"shape {fb.shape} does not match mask {shape}")
    return fb


def dense_strands(mask: np.ndarray, reference: list[np.ndarray], spacing_px: float,
                  params: DenseParams | None = None, fallback_angle=None) -> DenseResult:
    """Fill one field with evenly spaced dense strands (sec. 5.2.2, iterative sampling).

    Parameters
    ----------
    mask : ndarray of bool (H, W)
        The field.
    reference : list of ndarray
        Deformed sparse strands (the reference set), (col, row) polylines.
    spacing_px : float
        Distance between neighbouring dense strands, in pixels.
    params : DenseParams, optional
    fallback_angle : float or ndarray (H, W), optional
        Row direction used where neither reference nor sampled strands are near: the
        image's orientation field, or the field's longest-boundary direction when the
        image shows no rows.  Default: 0 (along +col).

    Returns
    -------
    DenseResult

    Raises
    ------
    InputError
        If ``spacing_px`` is not positive or the mask is not 2-D.
    """
    p = params or DenseParams()
    m = np.asarray(mask, bool)
    if m.ndim != 2:
        raise InputError("mask", f"expected (H, W), got shape {m.shape}")
    if not spacing_px or spacing_px <= 0:
        raise InputError("spacing_px", f"must be > 0, got {spacing_px!r}")
    res = DenseResult(spacing_px=float(spacing_px))
    if not m.any():
        return res
    fb = _fallback_field(fallback_angle, m.shape)
    reference = [np.asarray(s, float) for s in reference if len(s) >= 2]
    _Sampler(m, reference, float(spacing_px), p, fb).run(res)
    return res
