"""Field delineation metrics against partial polygon labels (issue 14's benchmark keys).

Labels are partial (not every field is drawn), so every metric here is computed on the
labelled polygons and their surroundings only, except ``field_iou`` which keeps the
project's historical definition (IoU of the field class with the union of the labelled
polygons) for comparability with earlier figures.

``best_match_iou``   per labelled polygon, the best IoU with any predicted field region;
``boundary_f1``      boundary F1 at a tolerance (m): recall over the labelled outlines,
                     precision over predicted boundary pixels that lie within the labelled
                     polygons grown by the tolerance;
``over_segmentation`` per labelled polygon, the number of predicted regions that lie
                     mostly (≥ 50 % of their area) inside it, averaged over polygons that
                     have at least one such region (1.0 = one region per field).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage as ndi


def class_iou(pred: np.ndarray, truth: np.ndarray) -> float:
    p, t = np.asarray(pred, bool), np.asarray(truth, bool)
    u = (p | t).sum()
    return float((p & t).sum() / u) if u else float("nan")


def _contingency(gt_ids: np.ndarray, pred_ids: np.ndarray):
    ng, npd = int(gt_ids.max()) + 1, int(pred_ids.max()) + 1
    C = np.bincount(gt_ids.ravel().astype(np.int64) * npd + pred_ids.ravel().astype(np.int64),
                    minlength=ng * npd).reshape(ng, npd).astype(np.float64)
    return C


def best_match_iou(gt_ids: np.ndarray, pred_ids: np.ndarray) -> np.ndarray:
    """For each gt id > 0 present, the best IoU with any pred id > 0."""
    C = _contingency(gt_ids, pred_ids)
    if C.shape[0] <= 1:
        return np.zeros(0)
    g = C.sum(axis=1)
    p = C.sum(axis=0)
    iou = C / np.maximum(g[:, None] + p[None, :] - C, 1)
    iou[:, 0] = 0
    return iou[1:][g[1:] > 0].max(axis=1)


def over_segmentation(gt_ids: np.ndarray, pred_ids: np.ndarray) -> float:
    """Mean number of predicted regions lying ≥ 50 % inside each labelled polygon."""
    C = _contingency(gt_ids, pred_ids)
    if C.shape[0] <= 1 or C.shape[1] <= 1:
        return float("nan")
    p = C.sum(axis=0)
    inside = C[1:, 1:] >= 0.5 * np.maximum(p[None, 1:], 1)
    n = inside.sum(axis=1)
    n = n[n > 0]
    return float(n.mean()) if n.size else float("nan")


def _edges(ids: np.ndarray) -> np.ndarray:
    e = np.zeros(ids.shape, bool)
    e[:, 1:] |= ids[:, 1:] != ids[:, :-1]
    e[1:, :] |= ids[1:, :] != ids[:-1, :]
    return e


def boundary_f1(gt_ids: np.ndarray, pred_ids: np.ndarray, pixel_size: float, tol_m: float = 3.0) -> dict:
    """Boundary precision / recall / F1 at ``tol_m`` (see module doc)."""
    gt_e = _edges(gt_ids)  # every id change touches a labelled polygon (0 is the only other id)
    pr_e = _edges(pred_ids)
    tol_px = tol_m / float(pixel_size)
    d_gt = ndi.distance_transform_edt(~gt_e) if gt_e.any() else np.full(gt_ids.shape, np.inf)
    d_pr = ndi.distance_transform_edt(~pr_e) if pr_e.any() else np.full(gt_ids.shape, np.inf)
    zone = ndi.distance_transform_edt(gt_ids == 0) <= tol_px
    pr_in = pr_e & zone
    tp_r = float((gt_e & (d_pr <= tol_px)).sum())
    tp_p = float((pr_in & (d_gt <= tol_px)).sum())
    rec = tp_r / max(float(gt_e.sum()), 1.0)
    prec = tp_p / max(float(pr_in.sum()), 1.0) if pr_in.any() else 0.0
    f1 = 2 * prec * rec / (prec + rec) if prec + rec > 0 else 0.0
    return {"precision": prec, "recall": rec, "f1": f1}


def score_scene(gt_ids: np.ndarray, field_mask: np.ndarray, pred_ids: np.ndarray, pixel_size: float) -> dict:
    """All delineation metrics of one scene (ids int, 0 = none)."""
    pm = best_match_iou(gt_ids, pred_ids)
    b = boundary_f1(gt_ids, pred_ids, pixel_size, 3.0)
    return {
        "field_iou": class_iou(field_mask, gt_ids > 0),
        "polygon_iou_median": float(np.median(pm)) if pm.size else float("nan"),
        "polygon_iou_mean": float(np.mean(pm)) if pm.size else float("nan"),
        "boundary_f1_3m": b["f1"],
        "boundary_precision_3m": b["precision"],
        "boundary_recall_3m": b["recall"],
        "over_segmentation": over_segmentation(gt_ids, pred_ids),
        "n_polygons": int(pm.size),
        "n_pred_fields": int(len(np.unique(pred_ids[pred_ids > 0]))),
    }
