"""Table 2 rows as configurations of the one tile pipeline (paper sec. 8.1, issue 15).

Every row of Table 2 is the Dagster tile pipeline itself (``farm_tile_job`` / the tile assets)
with a run config: the baseline and the ablations are not separate code paths that re-wire
the stages, they are knobs of four assets.

=====================  =========================================================================
asset (run config)      knob
=====================  =========================================================================
``vitality_map``        ``vitality_method``: ``calibrated`` (product default) / ``decolorize``
                        (the paper's sec. 5.3)
``strands``             ``layout``: ``image`` (the field PLM, sec. 5.2) / ``random`` (one random
                        row direction per field through the same dense sampler: w/o crop layout)
``crop_instances``      ``placement``: ``rows`` (along the dense strands) / ``scatter`` (the
                        foliage-tool baseline); ``vitality``: ``map`` / ``constant`` (the tile
                        mean of the map: w/o vitality) / ``field_mean`` (each field's mean of the
                        map: the fair baseline) / ``random`` (per plant U(0,1): the baseline)
``tree_points``         ``placement``: ``plm`` (sec. 6.1) / ``uniform`` (same count and crowns,
                        uniform over the masks: w/o tree PLM) / ``scatter`` (the baseline)
=====================  =========================================================================

:data:`ROWS` names each row's knobs; :meth:`Table2Row.run_config` turns them into the
Dagster run config and :meth:`Table2Row.changed_assets` says which assets a row recomputes
(with their downstream) on top of the product default's artifacts.  The functions below are
what those assets call for a non-default knob.
"""

from __future__ import annotations

from typing import Literal, Mapping

import numpy as np
from pydantic import BaseModel, ConfigDict

from farm_pipeline.core.context import TileContext
from farm_pipeline.core.errors import ConfigError
from farm_pipeline.evaluation import metrics as ev
from farm_pipeline.evaluation.baseline import BaselineParams, baseline_crop_instances, baseline_tree_points

__all__ = ["Table2Row", "ROWS", "LAYOUTS", "CROP_PLACEMENTS", "VITALITY_SOURCES", "TREE_PLACEMENTS",
           "random_row_layout", "variant_crop_instances", "variant_tree_points", "field_mean_vitality"]

LAYOUTS = ("image", "random")
CROP_PLACEMENTS = ("rows", "scatter")
VITALITY_SOURCES = ("map", "constant", "field_mean", "random")
TREE_PLACEMENTS = ("plm", "uniform", "scatter")
_ALLOWED = {("rows", "map"), ("rows", "constant"), ("rows", "field_mean"),
            ("scatter", "random"), ("scatter", "constant"), ("scatter", "field_mean")}


class Table2Row(BaseModel):
    """The knobs of one Table 2 row (defaults: the product)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    label: str
    vitality_method: Literal["calibrated", "decolorize"] = "calibrated"
    layout: Literal["image", "random"] = "image"
    crops: Literal["rows", "scatter"] = "rows"
    vitality: Literal["map", "constant", "field_mean", "random"] = "map"
    trees: Literal["plm", "uniform", "scatter"] = "plm"

    def run_config(self) -> dict:
        """Dagster run config (``{"ops": {...}}``) of the knobs that differ from the product."""
        ops: dict = {}
        if self.vitality_method != "calibrated":
            ops["vitality_map"] = {"config": {"vitality_method": self.vitality_method}}
        if self.layout != "image":
            ops["strands"] = {"config": {"layout": self.layout}}
        if self.crops != "rows" or self.vitality != "map":
            ops["crop_instances"] = {"config": {"placement": self.crops, "vitality": self.vitality}}
        if self.trees != "plm":
            ops["tree_points"] = {"config": {"placement": self.trees}}
        return {"ops": ops} if ops else {}

    def changed_assets(self) -> list[str]:
        """Asset keys whose config differs from the product (recompute these and downstream)."""
        return sorted(self.run_config().get("ops", {}))


#: Table 2 rows, in print order (JSON keys of benchmarks/fidelity.py)
ROWS: dict[str, Table2Row] = {
    "baseline": Table2Row(label="Baseline (foliage scatter)", crops="scatter", vitality="random",
                          trees="scatter"),
    "baseline_fair": Table2Row(label="Baseline, fair (field vitality)", crops="scatter", vitality="field_mean",
                               trees="scatter"),
    "ours_paper": Table2Row(label="Ours, paper (Decolorize)", vitality_method="decolorize"),
    "ours": Table2Row(label="Ours (calibrated vitality)"),
    "no_crop_layout": Table2Row(label="Ours w/o crop layout", layout="random"),
    "no_vitality": Table2Row(label="Ours w/o crop vitality", vitality="constant"),
    "no_trees": Table2Row(label="Ours w/o tree PLM", trees="uniform"),
}


def random_row_layout(rgb, field_ids, pixel_size, field_crop, crop_table, params, *, valid=None, overrides=None,
                      seed: int = 0, tile_key: str = ""):
    """The ``strands`` asset's ``layout: random``: one seeded random direction per field, no image rows."""
    sw = ev.PLMSwitches(crop_layout=False)
    angles = ev.field_angles_for_ablation(field_ids, sw, seed, tile_key)
    return ev.layout_without_image_rows(field_ids, pixel_size, field_crop, crop_table, angles, params, valid=valid,
                                        overrides=overrides, rgb=rgb)


def field_mean_vitality(vitality, field_ids) -> dict[int, float]:
    """Mean of the vitality map over each field's finite pixels."""
    v = np.asarray(vitality, np.float64)
    ids = np.asarray(field_ids)
    fin = np.isfinite(v) & (ids > 0)
    if not fin.any():
        return {}
    n = np.bincount(ids[fin], minlength=int(ids.max()) + 1)
    s = np.bincount(ids[fin], weights=v[fin], minlength=int(ids.max()) + 1)
    return {int(f): float(s[f] / n[f]) for f in np.flatnonzero(n)}


def _per_field_constant(vitality, field_ids) -> np.ndarray:
    means = field_mean_vitality(vitality, field_ids)
    ids = np.asarray(field_ids)
    lut = np.full(int(ids.max(initial=0)) + 1, np.nan, np.float32)
    for f, m in means.items():
        lut[f] = m
    out = lut[np.clip(ids, 0, None)]
    return np.where(np.isfinite(np.asarray(vitality, np.float32)), out, np.nan).astype(np.float32)


def variant_crop_instances(placement: str, vitality_source: str, ctx: TileContext, *, layout, field_ids, field_crop,
                           crop_table, vitality, rows_per_strand=None, field_edits=None, memo=None, ripe=None):
    """The ``crop_instances`` asset for ``placement`` x ``vitality_source`` (a DataFrame of plants);
    ``rows`` x ``map`` is the product.

    ``ctx`` gives the grid (``pixel_size``, ``transform``), the elevation (``dem``), the
    seeds (``rng(seed, key, "plants", field_id)``) and the core plants are kept in.  ``memo``: the
    per-field memo of the ``rows`` placement (:func:`~farm_pipeline.fields.layout.field_crop_instances`);
    ``ripe``: the vitality map's ripe band (the ``rows`` placement draws those fields ripe).
    """
    from farm_pipeline.fields.layout import field_crop_instances

    pixel_size, transform, dem, keep = ctx.pixel_size, ctx.transform, ctx.dem, ctx.keep

    if (placement, vitality_source) not in _ALLOWED:
        raise ConfigError("crop_instances.config", f"placement {placement!r} with vitality {vitality_source!r} is "
                          f"not a Table 2 configuration; allowed: {sorted(_ALLOWED)}")
    if placement == "rows":
        v = vitality
        if vitality_source == "constant":
            v = ev.switch_vitality(vitality, ev.PLMSwitches(crop_vitality=False))
        elif vitality_source == "field_mean":
            v = _per_field_constant(vitality, field_ids)
        core = None if ctx.core_bounds is None else [float(b) for b in ctx.core_bounds]
        return field_crop_instances(layout, field_ids, pixel_size, field_crop, crop_table, v, transform,
                                    lambda f: ctx.rng("plants", f), dem=dem, keep=keep,
                                    rows_per_strand=rows_per_strand, field_edits=field_edits, memo=memo,
                                    memo_id={"seed": ctx.seed, "tile": ctx.key, "rng": "plants", "core": core},
                                    ripe=ripe)
    fv = None
    if vitality_source == "field_mean":
        fv = field_mean_vitality(vitality, field_ids)
    elif vitality_source == "constant":
        v = np.asarray(vitality, np.float64)
        c = float(np.nanmean(v)) if np.isfinite(v).any() else 0.5
        fv = {int(f): c for f in np.unique(field_ids) if f > 0}
    return baseline_crop_instances(field_ids, pixel_size, transform, field_crop, crop_table, seed=ctx.seed,
                                   tile_key=ctx.key, params=BaselineParams(), dem=dem, keep=keep, field_vitality=fv)


def variant_tree_points(placement: str, full, ctx: TileContext, tree_region_ids, region_kinds, params):
    """The ``tree_points`` asset for ``placement`` given the full PLM's placement ``full`` on tile ``ctx``.

    ``uniform``: the same number of trees and crown radius as ``full``, uniform over the
    masks (:func:`farm_pipeline.evaluation.metrics.switch_tree_params`); ``scatter``: the
    foliage-tool baseline with ``full``'s crown radius.  Returns a ``TreePlacement``.
    """
    from farm_pipeline.environment.trees import TreePlacement, place_trees

    if placement == "plm":
        return full
    if placement == "uniform":
        p2, kinds2 = ev.switch_tree_params(params, region_kinds, ev.PLMSwitches(trees_plm=False), full.info)
        return place_trees(ctx, tree_region_ids, kinds2, p2)
    if placement == "scatter":
        bp = BaselineParams(crown_radius_m=float(full.info.get("crown_radius_m", 3.0)))
        pts = baseline_tree_points(tree_region_ids, ctx.pixel_size, ctx.transform, ctx.crs, seed=ctx.seed,
                                   tile_key=ctx.key, params=bp, dem=ctx.dem, keep_bounds=ctx.core_bounds)
        return TreePlacement(pts, None, {"trees": int(len(pts)), "crown_radius_m": bp.crown_radius_m,
                                         "placement": "baseline scatter"})
    raise ConfigError("tree_points.config.placement", f"unknown placement {placement!r}; one of {TREE_PLACEMENTS}")


def check_rows(names) -> list[str]:
    """The row names asked for, in :data:`ROWS` order (ConfigError on an unknown one)."""
    bad = [n for n in names if n not in ROWS]
    if bad:
        raise ConfigError("--rows", f"unknown Table 2 row(s) {bad}; known: {list(ROWS)}")
    return [n for n in ROWS if n in set(names)]

