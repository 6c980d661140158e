"""The one ``Definitions`` object of the farm-scene code location (loaded by workspace.yaml).

Each stage module under ``assets/`` exports ``ASSETS`` (and optionally ``CHECKS``, ``JOBS``,
``SENSORS``, ``SCHEDULES``); this module assembles them.  ``farm_tile_job`` materialises
every tile-partitioned asset of the product path of one tile; ``farm_eval_job`` the evaluation
group of one tile (``fidelity_metrics``: baseline and ablation renders scored against the imagery,
paper sec. 8), which a production tile run does not pay for unless asked (``python -m
assets.run_region --evaluate`` / ``--evaluate-every N``, ``assets.edit_cli --evaluate``).
"""

from __future__ import annotations

import importlib
import os

from dagster import AssetSelection, Backoff, Definitions, RetryPolicy, define_asset_job, multiprocess_executor

from resources import FarmArtifactIOManager, RegionCatalog
from resources.models import ModelWeights

from .partitions import tiles_partitions
from .registry import EVAL_JOB_NAME, TILE_JOB_NAME

#: stage modules, in data-flow order
_MODULES = [
    "assets.ingest",
    "assets.segmentation",
    "assets.fields",
    "assets.environment",
    "assets.scene",
    "assets.evaluation",
    "assets.region",
    "assets.region_state",
    "assets.checks",
    "assets.edits",
    "assets.registry",
    "assets.schedules",
    "assets.run_monitor",
    "assets.tile_batch",
]

ASSETS, CHECKS, JOBS, SENSORS, SCHEDULES = [], [], [], [], []
for _name in _MODULES:
    _m = importlib.import_module(_name)
    ASSETS += getattr(_m, "ASSETS", [])
    CHECKS += getattr(_m, "CHECKS", [])
    JOBS += getattr(_m, "JOBS", [])
    SENSORS += getattr(_m, "SENSORS", [])
    SCHEDULES += getattr(_m, "SCHEDULES", [])


#: the asset group that is evaluation, not product (paper sec. 8)
EVAL_GROUP = "evaluation"


def _tile_asset_keys(evaluation: bool):
    """Tile-partitioned materialisable asset keys of the product path (or of the evaluation group)."""
    keys = []
    for a in ASSETS:
        if getattr(a, "partitions_def", None) == tiles_partitions and getattr(a, "is_materializable", False):
            keys.extend(k for k in a.keys if (a.group_names_by_key.get(k) == EVAL_GROUP) == evaluation)
    return keys


#: what ``farm_tile_job`` materialises: every tile asset of the product path
TILE_ASSET_KEYS = _tile_asset_keys(evaluation=False)
#: what ``farm_eval_job`` materialises (its upstream product assets must exist)
EVAL_ASSET_KEYS = _tile_asset_keys(evaluation=True)

#: the region-level assets: unpartitioned, reading their tiles through the tile digests
#: (assets/region_state.py); ``farm_region_job`` builds them, run_region after its tiles
REGION_ASSET_KEYS = sorted(
    (k for a in ASSETS if getattr(a, "is_materializable", False) and getattr(a, "partitions_def", None) is None
     for k in a.keys if any(d.path[0] == "tiles_digest" for d in a.asset_deps.get(k, ()))),
    key=lambda k: k.to_user_string())
REGION_JOB_NAME = "farm_region_job"


def _tile_phases():
    """(phase A, phase C) of the tile assets: A = what a region asset that tiles read back
    (``region_fields``, through ``tile_fields``) needs from the tiles, with its tile ancestors;
    C = the rest. ``run_region`` runs A for every tile, then that region asset, then C."""
    by_key = {k: a for a in ASSETS if hasattr(a, "asset_deps") for k in a.keys}
    tile_keys = set(TILE_ASSET_KEYS)
    feeding = set()  # region assets that per-tile assets depend on
    for k in tile_keys:
        for d in by_key[k].asset_deps.get(k, ()):
            if d in set(REGION_ASSET_KEYS):
                feeding.add(d)
    need, stack = set(), [d for r in feeding for d in by_key[r].asset_deps.get(r, ()) if d in tile_keys]
    while stack:
        k = stack.pop()
        if k in need:
            continue
        need.add(k)
        stack.extend(d for d in by_key[k].asset_deps.get(k, ()) if d in tile_keys)
    a = [k for k in TILE_ASSET_KEYS if k in need]
    return a, [k for k in TILE_ASSET_KEYS if k not in need], sorted(feeding, key=lambda k: k.to_user_string())


#: tile assets before / after the region assets that tiles read back (``FEEDING_REGION_KEYS``)
TILE_PHASE_A_KEYS, TILE_PHASE_C_KEYS, FEEDING_REGION_KEYS = _tile_phases()
farm_region_job = define_asset_job(
    REGION_JOB_NAME, selection=AssetSelection.assets(*REGION_ASSET_KEYS),
    description="The region-level assets (road graph, render mosaic, 3D Tiles tileset, fidelity summary) over "
                "the registered tiles; each reads its tiles' files, never loads every partition.",
    tags={"farm/kind": "region"})

#: transient storage errors (network filesystems, object stores) are retried; a permanent
#: failure fails this tile's run only: every tile is its own run, so neighbours go on.
TILE_RETRY_POLICY = RetryPolicy(max_retries=2, delay=0.5, backoff=Backoff.EXPONENTIAL)

farm_tile_job = define_asset_job(
    TILE_JOB_NAME,
    selection=AssetSelection.assets(*TILE_ASSET_KEYS),
    partitions_def=tiles_partitions,
    description="Materialise every stage of one tile (select the tile as the partition).",
    tags={"farm/kind": "tile"},
    op_retry_policy=TILE_RETRY_POLICY,
)

farm_eval_job = define_asset_job(
    EVAL_JOB_NAME,
    selection=AssetSelection.assets(*EVAL_ASSET_KEYS),
    partitions_def=tiles_partitions,
    description="Evaluate one tile (fidelity_metrics of its top-down render, sec. 8); its product assets must "
                "exist (farm_tile_job). Not part of a production tile run.",
    tags={"farm/kind": "tile", "farm/stage": "evaluation"},  # the same run queue limit
    op_retry_policy=TILE_RETRY_POLICY,
)

#: The multiprocess executor of every run: at most two steps at once (two cores), each step
#: forked from a server that has already imported the pipeline (torch, OpenCV, rasterio,
#: geopandas, the asset modules), so a step starts in well under a second instead of paying
#: a fresh interpreter's imports (several seconds) as the default "spawn" start does.
FORKSERVER_PRELOAD = ["assets.definitions", "farm_pipeline.tools.preload"]
TILE_EXECUTOR = multiprocess_executor.configured(
    {"max_concurrent": 2, "start_method": {"forkserver": {"preload_modules": FORKSERVER_PRELOAD}}})

RESOURCES = {
    "regions": RegionCatalog(),
    "io_manager": FarmArtifactIOManager(),
    # $FARM_FIELD_MODEL: another field network file ("" = the classical proposer alone)
    "models": ModelWeights(**({"field_model_weights": os.environ["FARM_FIELD_MODEL"]}
                              if "FARM_FIELD_MODEL" in os.environ else {})),
}


def build_defs(**resources) -> Definitions:
    """The code location's Definitions, with any resource replaced (tests, benchmarks)."""
    return Definitions(
        assets=ASSETS,
        asset_checks=CHECKS,
        jobs=[farm_tile_job, farm_eval_job, farm_region_job, *JOBS],
        sensors=SENSORS,
        schedules=SCHEDULES,
        resources={**RESOURCES, **resources},
        executor=TILE_EXECUTOR,
    )


defs = build_defs()
