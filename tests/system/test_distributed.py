"""A real distributed run: every tile asset of farm_tile_job on a dask.distributed cluster of two
worker processes (dagster-dask), compared byte for byte with a local in-process run.

The job's steps are shipped to the dask workers, which rebuild the job from a reconstructable
pointer (``deploy.dask_executor.dask_tile_job``), write their events to the shared sqlite instance and their
artifacts to the shared artifact root.  Each event carries the pid of the process that made it:
the steps' STEP_START events must come from at least two distinct worker pids, none of them the
test process.  The reference is farm_tile_job executed in process in a fresh interpreter started
right after (same environment, same code on disk as the workers; the pytest process may hold
modules imported much earlier).
"""

import hashlib
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from dagster import DagsterEventType, execute_job, instance_for_test, reconstructable

from deploy.dask_executor import dask_tile_job

REPO = Path(__file__).resolve().parents[2]


_LOCAL_RUN = """
import json, sys
from dagster import DagsterEventType, DagsterInstance
from assets.definitions import defs
region, root, key = sys.argv[1:4]
inst = DagsterInstance.ephemeral()
inst.add_dynamic_partitions("tiles", [key])
res = defs.resolve_job_def("farm_tile_job").execute_in_process(
    partition_key=key, instance=inst,
    run_config={"resources": {"regions": {"config": {"region_configs": [region]}},
                              "io_manager": {"config": {"root": root}}},
                "loggers": {"console": {"config": {"log_level": "ERROR"}}}})
assert res.success
steps = {e.dagster_event.step_key: e.dagster_event.pid
         for e in inst.all_logs(res.run_id, of_type=DagsterEventType.STEP_START)}
print(json.dumps(steps))
"""


def _resources_config(region_yaml, root):
    return {"regions": {"config": {"region_configs": [str(region_yaml)]}},
            "io_manager": {"config": {"root": str(root)}}}


def _digest_tree(root: Path) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def region(tmp_path_factory):
    from farm_pipeline.synth.farm import write_synthetic_region

    d = tmp_path_factory.mktemp("dist_region")
    write_synthetic_region(d, name="dist", seed=11, size_m=256, pixel_size=1.0, tile_size_m=128, halo_m=16)
    return d / "region.yaml"


@pytest.fixture
def dask_cluster(tmp_path):
    distributed = pytest.importorskip("distributed")
    import dask

    # dask's nanny sets OMP/MKL/OPENBLAS_NUM_THREADS=1 in its workers by default; several stages'
    # floating-point results depend on the BLAS/OpenMP thread count, so the workers get the
    # test process's environment unchanged: the comparison is then about processes, not threads
    with dask.config.set({"distributed.nanny.pre-spawn-environ": {}}):
        cluster = distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, host="127.0.0.1",
                                           dashboard_address=None, local_directory=str(tmp_path / "dask"),
                                           silence_logs=40, memory_limit="3GiB")
    try:
        yield cluster
    finally:
        import psutil

        pids = [w.process.pid for w in cluster.workers.values() if getattr(w, "process", None) and w.process.pid]
        cluster.close(timeout=20)
        for pid in pids:  # never leave a worker behind (only our own children, by pid)
            try:
                p = psutil.Process(pid)
                if p.ppid() == os.getpid() and p.is_running():
                    p.kill()
            except psutil.NoSuchProcess:
                pass


def _step_starts(instance, run_id) -> dict[str, int]:
    """step key -> pid of the process that started the step."""
    return {e.dagster_event.step_key: e.dagster_event.pid
            for e in instance.all_logs(run_id, of_type=DagsterEventType.STEP_START)}


def test_dask_run_matches_local_run_byte_for_byte(region, tmp_path, dask_cluster):
    from resources import RegionCatalog

    keys = RegionCatalog(region_configs=[str(region)]).tile_keys()
    key = keys[-1]  # an inner corner tile: halo on two sides, clipped on two
    assert len(dask_cluster.scheduler_info["workers"]) == 2
    (tmp_path / "home").mkdir()
    # no compute-log capture: each captured step would start `tail -F` + a watcher process in the
    # worker and wait up to 30 s each for them to exit; the test is about where steps run and
    # what they write, not about their stdout
    no_logs = {"compute_logs": {"module": "dagster._core.storage.noop_compute_log_manager",
                                "class": "NoOpComputeLogManager"}}
    with instance_for_test(temp_dir=str(tmp_path / "home"), overrides=no_logs) as instance:
        instance.add_dynamic_partitions("tiles", keys)
        dist_root, local_root = tmp_path / "dist_art", tmp_path / "local_art"
        cfg = {"resources": _resources_config(region, dist_root),
               "execution": {"config": {"cluster": {"existing": {"address": dask_cluster.scheduler_address}}}},
               "loggers": {"console": {"config": {"log_level": "WARNING"}}}}
        t0 = time.perf_counter()
        with execute_job(reconstructable(dask_tile_job), instance=instance, run_config=cfg,
                         tags={"dagster/partition": key}) as res:
            assert res.success, [e.message for e in res.all_events if e.is_failure]
            dist_steps = _step_starts(instance, res.run_id)
        t_dist = time.perf_counter() - t0

    # the same job in process (multiprocess executor replaced by in-process), in a fresh
    # interpreter with the same environment, on its own artifact root
    t0 = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", _LOCAL_RUN, str(region), str(local_root), key], cwd=REPO,
                         env=os.environ.copy(), capture_output=True, text=True, timeout=400)
    assert out.returncode == 0, out.stderr[-3000:]
    local_steps = json.loads(out.stdout.strip().splitlines()[-1])
    t_local = time.perf_counter() - t0

    pids = set(dist_steps.values())
    print(f"\n{len(dist_steps)} steps on worker pids {sorted(pids)}; dask run {t_dist:.1f} s, "
          f"in-process run {t_local:.1f} s")
    # every step of the tile ran, on the workers, in two different processes
    assert set(dist_steps) == set(local_steps) and len(dist_steps) >= 2
    assert len(set(local_steps.values())) == 1  # the reference ran every step in one process
    assert os.getpid() not in pids
    assert len(pids) >= 2, f"all steps ran in one process: {dist_steps}"
    assert pids <= {w.process.pid for w in dask_cluster.workers.values()}

    # one artifact per asset output, the same names, the same bytes
    dist, local_files = _digest_tree(dist_root), _digest_tree(local_root)
    from assets.definitions import TILE_ASSET_KEYS

    # one file per tile asset (asset-check steps write none), but tile_scene: stored as its streamed
    # leaf contents under tile_scene/<key>/ (index.json, base.glb, one glb per spatial cell)
    leaves = [k for k in dist if k.startswith(f"tile_scene/{key}/")]
    assert any(k.endswith("/base.glb") for k in leaves) and f"tile_scene/{key}/index.json" in leaves
    # and topdown_render's sidecar (the tile's objects overhanging its core, docs/REGION.md §9)
    from farm_pipeline.scene.region_render import OVERHANG_FOLDER

    sidecars = [k for k in dist if k.startswith(f"{OVERHANG_FOLDER}/")]
    assert sidecars in ([], [f"{OVERHANG_FOLDER}/{key}.tif"])
    # the folder counts as the asset's one artifact
    assert len(dist) - len(leaves) + 1 - len(sidecars) == len(TILE_ASSET_KEYS)
    assert all(k.endswith(key + k[k.rindex("."):]) for k in dist if k not in leaves)
    assert sorted(dist) == sorted(local_files)
    differing = [k for k in dist if dist[k] != local_files[k]]
    assert not differing, f"distributed artifacts differ from the local run: {differing}"


# --- beyond one machine: `dask scheduler` + two `dask worker` processes over TCP, PostgreSQL run storage ---

from tests.system.test_postgres import pg_database  # noqa: E402,F401 - the fresh-database fixture

_LOCAL_TILES = """
import sys
from dagster import DagsterInstance
from assets.definitions import defs
region, root, keys = sys.argv[1], sys.argv[2], sys.argv[3:]
inst = DagsterInstance.ephemeral()
inst.add_dynamic_partitions("tiles", keys)
job = defs.resolve_job_def("farm_tile_job")
for key in keys:
    res = job.execute_in_process(
        partition_key=key, instance=inst,
        run_config={"resources": {"regions": {"config": {"region_configs": [region]}},
                                  "io_manager": {"config": {"root": root}}},
                    "loggers": {"console": {"config": {"log_level": "ERROR"}}}})
    assert res.success, key
"""


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def dask_cli_cluster(tmp_path, pg_database):
    """``dask scheduler`` and two ``dask worker`` processes (no nanny: the worker process is the one
    we started, so its pid is the one the steps must report), as on several machines: the workers
    get the instance's ``DAGSTER_PG_URL`` from their environment, nothing else."""
    pytest.importorskip("distributed")
    import distributed
    import psutil

    url, _db = pg_database
    dask_bin = str(Path(sys.executable).with_name("dask"))
    env = {**os.environ, "DAGSTER_PG_URL": url,
           "PYTHONPATH": os.pathsep.join([str(REPO), *filter(None, [os.environ.get("PYTHONPATH")])])}
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    logs = tmp_path / "dask_logs"
    logs.mkdir()
    procs = []

    def start(name, argv):
        fh = open(logs / f"{name}.log", "wb")
        procs.append((subprocess.Popen(argv, cwd=REPO, env=env, stdout=fh, stderr=subprocess.STDOUT), fh))

    try:
        start("scheduler", [dask_bin, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"])
        for i in range(2):
            start(f"worker{i}", [dask_bin, "worker", address, "--nthreads", "1", "--no-nanny", "--host", "127.0.0.1",
                                 "--no-dashboard", "--name", f"w{i}", "--local-directory", str(tmp_path / f"w{i}")])
        deadline = time.monotonic() + 120
        workers = {}
        while time.monotonic() < deadline:
            dead = [p.args[1] for p, _ in procs if p.poll() is not None]
            assert not dead, f"dask {dead} exited: " + "".join((logs / f).read_text()[-2000:] for f in os.listdir(logs))
            try:
                with distributed.Client(address, timeout=5) as client:
                    workers = client.scheduler_info()["workers"]
            except OSError:
                workers = {}
            if len(workers) == 2:
                break
            time.sleep(1.0)
        assert len(workers) == 2, "two dask workers did not join the scheduler in 120 s"
        yield {"address": address, "worker_pids": {p.pid for p, _ in procs[1:]}, "env": env, "url": url}
    finally:
        for p, fh in reversed(procs):  # workers first, then the scheduler; only our own processes, by pid
            if p.poll() is None:
                p.terminate()
        for p, fh in procs:
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                try:
                    psutil.Process(p.pid).kill()
                except psutil.NoSuchProcess:
                    pass
                p.wait(timeout=10)
            fh.close()


@pytest.mark.slow
def test_batch_on_dask_cli_cluster_with_postgres_matches_local_run(region, tmp_path, dask_cli_cluster, monkeypatch):
    from dagster import AssetKey, DagsterInstance

    from assets.definitions import TILE_ASSET_KEYS
    from assets.rebuild import tiles_to_rebuild
    from resources import RegionCatalog

    keys = RegionCatalog(region_configs=[str(region)]).tile_keys()
    assert len(keys) == 4
    home = tmp_path / "home"
    home.mkdir()
    # the shipped PostgreSQL instance config; no compute-log capture (see the test above)
    (home / "dagster.yaml").write_text((REPO / "deploy" / "dagster.postgres.yaml").read_text()
                                       + "\ncompute_logs:\n  module: dagster._core.storage.noop_compute_log_manager\n"
                                         "  class: NoOpComputeLogManager\n")
    dist_root, local_root = tmp_path / "dist_art", tmp_path / "local_art"
    env = {**dask_cli_cluster["env"], "DAGSTER_HOME": str(home), "FARM_ARTIFACT_ROOT": str(dist_root)}
    t0 = time.perf_counter()
    out = subprocess.run([sys.executable, "-m", "deploy.dask_batch", "--address", dask_cli_cluster["address"],
                          str(region), "--batch", "4"], cwd=REPO, env=env, capture_output=True, text=True,
                         timeout=600)
    t_dist = time.perf_counter() - t0
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    assert "done: 4/4 tiles" in out.stdout

    t0 = time.perf_counter()
    ref = subprocess.run([sys.executable, "-c", _LOCAL_TILES, str(region), str(local_root), *keys], cwd=REPO,
                         env=os.environ.copy(), capture_output=True, text=True, timeout=600)
    assert ref.returncode == 0, ref.stderr[-3000:]
    print(f"\n4 tiles: dask batch run {t_dist:.1f} s (with registration), local per-tile runs "
          f"{time.perf_counter() - t0:.1f} s")

    # one run for the 4 tiles, its lanes' steps in the two worker processes, each tile's
    # assets materialised under its own partition by that run, nothing stale afterwards
    monkeypatch.setenv("DAGSTER_PG_URL", dask_cli_cluster["url"])
    with DagsterInstance.from_config(str(home)) as inst:
        runs = [r for r in inst.get_runs() if r.tags.get("farm/trigger") == "dask_batch"]
        assert len(runs) == 1 and runs[0].is_success
        run_id = runs[0].run_id
        starts = _step_starts(inst, run_id)
        assert set(starts) == {"tile_lane_0", "tile_lane_1"}
        assert set(starts.values()) == dask_cli_cluster["worker_pids"], (starts, dask_cli_cluster["worker_pids"])
        from dagster import DagsterEventType

        tile_pids = {r.event_log_entry.dagster_event.event_specific_data.expectation_result.metadata["tile"].value:
                     r.event_log_entry.dagster_event.pid
                     for r in inst.get_records_for_run(run_id, of_type=DagsterEventType.STEP_EXPECTATION_RESULT).records}
        assert set(tile_pids) == set(keys) and set(tile_pids.values()) == dask_cli_cluster["worker_pids"]
        for a in TILE_ASSET_KEYS:
            assert inst.get_materialized_partitions(a) == set(keys), a
        recs = inst.fetch_materializations(AssetKey("tile_scene"), limit=10).records
        assert {r.partition_key for r in recs} == set(keys) and {r.run_id for r in recs} == {run_id}
        assert tiles_to_rebuild(inst, keys) == {}

    dist, local_files = _digest_tree(dist_root), _digest_tree(local_root)
    assert dist and sorted(dist) == sorted(local_files)
    differing = [k for k in dist if dist[k] != local_files[k]]
    assert not differing, f"artifacts of the dask batch run differ from the local run: {differing}"
