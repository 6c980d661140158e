"""farm_tile_job on a dask.distributed cluster, with dagster-dask's executor.

``farm_dask_executor`` is dagster-dask's ``dask_executor`` (same name ``dask``, same config:
``cluster: {existing: {address: ...}}`` or ``cluster: {local: {n_workers: ...}}`` ...), with one
fix: dagster-dask 0.29.27 hands the run (a ``DagsterRun``) to ``Client.submit`` as a plain
argument, and dask >= 2025 walks every tuple argument looking for futures; a partitioned run's
``partitions_subset`` is a Dagster ``@record`` that forbids iteration, so every partitioned run
fails before its first step ("Iteration is not allowed on `@record` KeyRangesPartitionsSubset").
Here the arguments travel inside an opaque box; the worker function is dagster-dask's own
``query_on_dask_worker``.

``dask_tile_job()`` builds ``farm_tile_job_dask`` (farm_tile_job's asset selection and tile
partitions with this executor).  ``defs`` is a code location with that job, e.g.::

    dagster job execute -m deploy.dask_executor -j farm_tile_job_dask \\
        -c deploy/dask_run_config.yaml --tags '{"dagster/partition": "naip_kansas__c000_r000"}'

``dask_batch_job()`` builds ``farm_tile_batch_job_dask``: many tiles in one run, each lane of
``assets/tile_batch.py`` a dask task (its tiles' steps in that worker process), e.g.::

    python -m deploy.dask_batch --address tcp://SCHEDULER:8786 REGION.yaml

Steps run on the dask workers: each rebuilds the job from its reconstructable pointer, so the
workers need this repository importable (the same image / checkout) and the same instance
(``DAGSTER_HOME``, PostgreSQL for several machines) and artifact root.
"""

from __future__ import annotations

import dask.distributed
from dagster import (
    AssetSelection,
    DagsterEvent,
    Definitions,
    _check as check,
    define_asset_job,
    executor,
    multiple_process_executor_requirements,
)
from dagster._core.errors import raise_execution_interrupts
from dagster._core.execution.context.system import PlanOrchestrationContext
from dagster._core.execution.plan.plan import ExecutionPlan
from dagster._utils import iterate_with_context
from dagster_dask.executor import (
    DaskExecutor,
    dask_executor,
    get_dask_resource_requirements,
    query_on_dask_worker,
)

__all__ = ["farm_dask_executor", "FarmDaskExecutor", "dask_tile_job", "dask_batch_job", "DASK_JOB_NAME",
           "DASK_BATCH_JOB_NAME", "defs"]

DASK_JOB_NAME = "farm_tile_job_dask"
#: farm_tile_batch_job (assets/tile_batch.py) on dask: each lane (its tiles' steps in process) is one dask task
DASK_BATCH_JOB_NAME = "farm_tile_batch_job_dask"


class _Box:
    """An opaque holder: dask does not look inside it for futures."""

    __slots__ = ("value",)

    def __init__(self, value):
        self.value = value

    def __getstate__(self):
        return self.value

    def __setstate__(self, value):
        self.value = value


def _run_steps(dependencies, box: _Box):
    """Worker side: dagster-dask's step runner on the unboxed arguments."""
    return query_on_dask_worker(dependencies, *box.value)


class FarmDaskExecutor(DaskExecutor):
    """dagster-dask's executor, submitting each step's arguments boxed (see module docstring)."""

    def execute(self, plan_context: PlanOrchestrationContext, execution_plan: ExecutionPlan):
        check.inst_param(plan_context, "plan_context", PlanOrchestrationContext)
        check.inst_param(execution_plan, "execution_plan", ExecutionPlan)
        check.invariant(plan_context.instance.is_persistent, "Dask execution requires a persistent DagsterInstance")
        if self.cluster_type == "existing":
            cluster = self.cluster_configuration["address"]
        elif self.cluster_type == "local":
            from dask.distributed import LocalCluster

            cluster = LocalCluster(**self.build_dict(plan_context.job_name))
        else:  # yarn, ssh, pbs, ... : the parent builds the cluster object the same way
            return (yield from super().execute(plan_context, execution_plan))

        instance_ref = plan_context.instance.get_ref()
        try:
            with dask.distributed.Client(cluster) as client:
                futures, by_key = [], {}
                for level in execution_plan.get_steps_to_execute_by_level():
                    for step in level:
                        deps = [by_key[k] for inp in step.step_inputs for k in inp.dependency_keys]
                        box = _Box((plan_context.reconstructable_job, plan_context.dagster_run,
                                    plan_context.run_config, [step.key], instance_ref, execution_plan.known_state))
                        fut = client.submit(_run_steps, deps, box, key=f"{plan_context.job_name}.{step.key}",
                                            resources=get_dask_resource_requirements(step.tags), pure=False)
                        futures.append(fut)
                        by_key[step.key] = fut
                done = dask.distributed.as_completed(futures, with_results=True)
                for _fut, events in iterate_with_context(raise_execution_interrupts, done):
                    for ev in events:
                        yield check.inst(ev, DagsterEvent)
        finally:
            if not isinstance(cluster, str):
                cluster.close()


@executor(name="dask", config_schema=dask_executor.config_schema,
          requirements=multiple_process_executor_requirements())
def farm_dask_executor(init_context):
    """dagster-dask's executor (same config), see :class:`FarmDaskExecutor`."""
    ((cluster_type, cluster_configuration),) = init_context.executor_config["cluster"].items()
    return FarmDaskExecutor(cluster_type, cluster_configuration)


def _tile_job_parts():
    from assets import definitions as d

    sel = getattr(d.farm_tile_job, "selection", None) or AssetSelection.assets(*d.TILE_ASSET_KEYS)
    return d, sel


def _defs(lanes: int | None = None) -> Definitions:
    from assets.tile_batch import BATCH_LANES, batch_graph

    d, sel = _tile_job_parts()
    job = define_asset_job(DASK_JOB_NAME, selection=sel, partitions_def=d.tiles_partitions,
                           executor_def=farm_dask_executor, tags={"farm/kind": "tile"},
                           description="farm_tile_job with its steps on a dask.distributed cluster.")
    batch = batch_graph(lanes or BATCH_LANES).to_job(
        name=DASK_BATCH_JOB_NAME, executor_def=farm_dask_executor, tags={"farm/kind": "tile"},
        description="farm_tile_batch_job with each lane on a dask.distributed worker (run config: the lanes' tiles).")
    return Definitions(assets=d.ASSETS, asset_checks=d.CHECKS, jobs=[job, batch], resources=d.RESOURCES)


def dask_tile_job():
    """The job ``farm_tile_job_dask`` (reconstructable: ``reconstructable(dask_tile_job)``)."""
    return _defs().resolve_job_def(DASK_JOB_NAME)


def dask_batch_job(lanes: int | None = None):
    """The job ``farm_tile_batch_job_dask`` with ``lanes`` lanes (default ``BATCH_LANES``); reconstructable
    on the workers with :func:`reconstructable_batch_job`."""
    return _defs(lanes).resolve_job_def(DASK_BATCH_JOB_NAME)


def reconstructable_batch_job(lanes: int):
    """``dask_batch_job(lanes)`` as a pointer the dask workers rebuild the job from."""
    from dagster._core.definitions.reconstruct import build_reconstructable_job

    return build_reconstructable_job("deploy.dask_executor", "dask_batch_job", reconstructable_args=(lanes,))


defs = _defs()
