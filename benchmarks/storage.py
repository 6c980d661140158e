"""What a km² costs to store, and what a tile run costs the Dagster instance (issue 18).

Runs every tile asset of the chosen regions' tiles through Dagster on a fresh sqlite
``DAGSTER_HOME`` and artifact root under ``--workdir`` -- batched by default: one
``farm_tile_batch_job`` run of ``--batch`` tiles at a time (assets/tile_batch.py, executed in
process); ``--per-tile``: one ``farm_tile_job`` run per tile in process -- and, with
``--postgres URL``, again on a fresh PostgreSQL database (created on that server, from
deploy/dagster.postgres.yaml, dropped at the end), then measures:

* ``artifact_mb_per_km2`` and ``artifact_mb_per_km2_by_asset``: the artifact files of those
  tiles over the area of their cores (clipped to the imagery);
* ``instance_kb_per_tile_run``: growth of the instance per tile (sqlite: the instance folder,
  ``history/``: the per-run event-log databases, ``index.db``, ``runs.db``; ``storage/``;
  ``schedules/``; PostgreSQL: the total relation size of every table of the database), the larger
  of the two when both ran; ``instance_kb_per_tile_run_by_storage`` each;
* ``orchestration_seconds_per_tile``: (wall of the tile runs through Dagster - the stage work) /
  tiles, on the sqlite instance, where the stage work is the time spent in the asset and check
  compute functions and the artifact IO manager (:class:`StageTimer`);
  ``orchestration_cpu_seconds_per_tile`` the same in this process's CPU seconds (insensitive to
  other load on the machine, which the wall is not); ``..._outside_steps``: wall minus the step
  durations Dagster records (the old measure: a step's duration includes its event handling);
* ``noop_rebuild_runs``: run requests of the monthly rebuild schedule right after the build
  (nothing changed), and ``noop_sensor_runs`` of the region sensor's first tick;
* ``register_seconds_50k``: registering 50,000 tile keys on a fresh sqlite instance through
  ``assets.registry.register_keys`` (chunks of ``REGISTER_CHUNK``).

    .venv/bin/python benchmarks/storage.py                                   # synth_farm: 1 km², 4 tiles at 0.5 m
    .venv/bin/python benchmarks/storage.py --synth-size-m 2048               # a new 4 km² synthetic region (16 tiles)
    .venv/bin/python benchmarks/storage.py --region data_samples/naip_kansas/region.yaml --tiles 2
    .venv/bin/python benchmarks/storage.py --postgres postgresql+psycopg2://farm:farm@127.0.0.1:5432/farm_dagster

Prints a table, then one JSON line.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import shutil
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))


def _du(path: Path) -> int:
    return sum(p.stat().st_size for p in Path(path).rglob("*") if p.is_file()) if Path(path).exists() else 0


def _instance_bytes(home: Path) -> int:
    return sum(_du(home / d) for d in ("history", "storage", "schedules"))


def _core_area_km2(catalog, key: str) -> float:
    from farm_pipeline.io.raster import region_grid

    cfg, tile = catalog.tile(key)
    info, _ = region_grid(cfg)
    t = info.transform
    xs = sorted([t.c, t.c + t.a * info.width])
    ys = sorted([t.f, t.f + t.e * info.height])
    x0, y0, x1, y1 = tile.core_bounds
    w = max(0.0, min(x1, xs[1]) - max(x0, xs[0]))
    h = max(0.0, min(y1, ys[1]) - max(y0, ys[0]))
    return w * h / 1e6


def register_50k(workdir: Path, n: int = 50_000) -> float:
    from dagster import DagsterInstance

    from assets.registry import register_keys

    home = workdir / "register_home"
    shutil.rmtree(home, ignore_errors=True)
    home.mkdir(parents=True)
    (home / "dagster.yaml").write_text("telemetry:\n  enabled: false\n")
    side = int(n ** 0.5) + 1
    keys = [f"bench__c{c:03d}_r{r:03d}" for c in range(side) for r in range(side)][:n]
    with DagsterInstance.from_config(str(home)) as inst:
        t0 = time.perf_counter()
        added = register_keys(inst, keys)
        dt_s = time.perf_counter() - t0
        assert added == n and len(inst.get_dynamic_partitions("tiles")) == n
    shutil.rmtree(home, ignore_errors=True)
    return dt_s


def _pg_bytes(url: str) -> int:
    import sqlalchemy as sa

    eng = sa.create_engine(url)
    try:
        with eng.connect() as c:
            return int(c.execute(sa.text("SELECT coalesce(sum(pg_total_relation_size(c.oid)), 0) FROM pg_class c "
                                         "JOIN pg_namespace n ON n.oid = c.relnamespace WHERE n.nspname = 'public' "
                                         "AND c.relkind = 'r'")).scalar())
    finally:
        eng.dispose()


class _FreshPg:
    """A new database on the server of ``admin_url`` (dropped on exit): its URL."""

    def __init__(self, admin_url: str):
        import uuid

        import sqlalchemy as sa

        self.admin = sa.engine.make_url(admin_url)
        self.name = f"farm_bench_{uuid.uuid4().hex[:10]}"
        self.url = self.admin.set(database=self.name).render_as_string(hide_password=False)

    def _exec(self, sql):
        import sqlalchemy as sa

        eng = sa.create_engine(self.admin, isolation_level="AUTOCOMMIT")
        try:
            with eng.connect() as c:
                c.execute(sa.text(sql))
        finally:
            eng.dispose()

    def __enter__(self):
        self._exec(f"CREATE DATABASE {self.name}")
        return self.url

    def __exit__(self, *exc):
        self._exec(f"DROP DATABASE IF EXISTS {self.name} WITH (FORCE)")


class StageTimer:
    """Wall and CPU seconds (this process, all threads) spent in the stage work itself: the asset
    and check compute functions and the artifact IO manager's ``handle_output`` / ``load_input``;
    everything else of a run through Dagster is orchestration.  Patches Dagster's
    ``invoke_compute_fn`` (a generator result is timed per ``next``); the batch lanes are not
    stage work (their tiles' compute functions, inside them, are)."""

    def __init__(self):
        self.wall = self.cpu = 0.0
        self._depth = 0

    def _timed(self, f, *a, **k):
        if self._depth:
            return f(*a, **k)
        self._depth += 1
        t, c = time.perf_counter(), time.process_time()
        try:
            return f(*a, **k)
        finally:
            self.wall += time.perf_counter() - t
            self.cpu += time.process_time() - c
            self._depth -= 1

    def _gen(self, it):
        while True:
            try:
                v = self._timed(next, it)
            except StopIteration as stop:
                return stop.value
            yield v

    def __enter__(self):
        import inspect

        from dagster._core.execution.plan import compute_generator as cg

        from resources import FarmArtifactIOManager

        self._saved = (cg.invoke_compute_fn, FarmArtifactIOManager.handle_output, FarmArtifactIOManager.load_input)
        orig_invoke, orig_out, orig_in = self._saved
        timer = self

        def invoke(fn, *a, **k):
            name = getattr(getattr(fn, "decorated_fn", fn), "__name__", "")
            if name == "lane":  # assets/tile_batch.py: orchestration around its tiles' stage work
                return orig_invoke(fn, *a, **k)
            res = timer._timed(orig_invoke, fn, *a, **k)
            return timer._gen(res) if inspect.isgenerator(res) else res

        cg.invoke_compute_fn = invoke
        FarmArtifactIOManager.handle_output = lambda io, ctx, obj: timer._timed(orig_out, io, ctx, obj)
        FarmArtifactIOManager.load_input = lambda io, ctx: timer._timed(orig_in, io, ctx)
        return self

    def __exit__(self, *exc):
        from dagster._core.execution.plan import compute_generator as cg

        from resources import FarmArtifactIOManager

        cg.invoke_compute_fn, FarmArtifactIOManager.handle_output, FarmArtifactIOManager.load_input = self._saved


def run_tiles_through_dagster(instance, keys, *, batch: int, per_tile: bool = False) -> dict:
    """Materialise ``keys`` through Dagster in this process; wall, CPU and step seconds, failures, runs."""
    from dagster import DagsterEventType

    from assets.definitions import defs
    from assets.registry import TILE_JOB_NAME
    from assets.tile_batch import BATCH_JOB_NAME, batch_run_config

    quiet = {"loggers": {"console": {"config": {"log_level": "WARNING"}}}}
    wall = cpu = step = 0.0
    failed, runs = [], []
    if per_tile:
        job = defs.resolve_job_def(TILE_JOB_NAME)
        groups = [[k] for k in keys]
    else:
        job = defs.resolve_job_def(BATCH_JOB_NAME)
        groups = [keys[i:i + batch] for i in range(0, len(keys), batch)]
    stage_wall = stage_cpu = 0.0
    for g in groups:
        t0, c0 = time.perf_counter(), time.process_time()
        with StageTimer() as st:
            if per_tile:
                res = job.execute_in_process(partition_key=g[0], instance=instance, raise_on_error=False,
                                             run_config=quiet)
            else:
                res = job.execute_in_process(instance=instance, raise_on_error=False, run_config=batch_run_config(g))
        w, c = time.perf_counter() - t0, time.process_time() - c0
        stage_wall, stage_cpu = stage_wall + st.wall, stage_cpu + st.cpu
        if per_tile:
            s = sum(e.event_specific_data.duration_ms for e in res.all_events if e.is_step_success) / 1000.0
            bad = [] if res.success else list(g)
        else:  # the lanes' per-tile outcomes (assets/tile_batch.py)
            outcomes = [r.event_log_entry.dagster_event.event_specific_data.expectation_result
                        for r in instance.get_records_for_run(res.run_id, of_type=DagsterEventType.STEP_EXPECTATION_RESULT,
                                                              limit=100_000).records]
            outcomes = [o for o in outcomes if (o.label or "").startswith("tile ")]
            s = sum(o.metadata["step_seconds"].value for o in outcomes)
            bad = [o.metadata["tile"].value for o in outcomes if not o.success]
            bad += [k for k in g if k not in {o.metadata["tile"].value for o in outcomes}]
        wall, cpu, step = wall + w, cpu + c, step + s
        runs.append(res.run_id)
        failed += bad
        print(f"{len(g)} tile(s) in one run: {'ok' if not bad else 'FAILED ' + str(bad)} {w:.1f} s wall, "
              f"{c:.1f} CPU-s (steps {s:.1f} s; stage work {st.wall:.1f} s, {st.cpu:.1f} CPU-s)", flush=True)
    return {"wall": wall, "cpu": cpu, "step": step, "failed": failed, "runs": runs,
            "stage_wall": stage_wall, "stage_cpu": stage_cpu}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--region", action="append", help="region YAML (repeatable; default data_samples/synth_farm)")
    ap.add_argument("--synth-size-m", type=float, default=None,
                    help="generate a synthetic region of this side (m, 0.5 m pixels, 512 m tiles) instead")
    ap.add_argument("--synth-pixel-m", type=float, default=0.5, help="pixel size of --synth-size-m (m)")
    ap.add_argument("--synth-tile-m", type=float, default=512.0, help="tile size of --synth-size-m (m)")
    ap.add_argument("--tiles", type=int, default=None, help="at most this many tiles per region")
    ap.add_argument("--event-log", choices=("sharded", "consolidated"), default="sharded",
                    help="sqlite event log: Dagster's default (one database per run + an index, as "
                         "dagster_home/dagster.yaml) or ConsolidatedSqliteEventLogStorage (one database)")
    ap.add_argument("--workdir", default="/tmp/farm-storage-bench")
    ap.add_argument("--register", type=int, default=50_000, help="keys for register_seconds (0: skip)")
    ap.add_argument("--batch", type=int, default=16, help="tiles per farm_tile_batch_job run (default 16)")
    ap.add_argument("--per-tile", action="store_true", help="one farm_tile_job run per tile instead (the old way)")
    ap.add_argument("--postgres", metavar="URL",
                    help="also measure the run history on PostgreSQL: a server URL whose user may create "
                         "databases (a fresh database is made there and dropped)")
    args = ap.parse_args(argv)

    work = Path(args.workdir)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    home, art = work / "home", work / "artifacts"
    home.mkdir()
    yaml_text = "telemetry:\n  enabled: false\n"
    if args.event_log == "consolidated":
        yaml_text += ("event_log_storage:\n  module: dagster._core.storage.event_log\n"
                      "  class: ConsolidatedSqliteEventLogStorage\n  config:\n"
                      f"    base_dir: {home / 'history'}\n")
    (home / "dagster.yaml").write_text(yaml_text)
    regions = [str(Path(r).resolve()) for r in (args.region or [])]
    if args.synth_size_m:
        from farm_pipeline.synth.farm import write_synthetic_region

        d = work / "synth"
        write_synthetic_region(d, name="bench_synth", seed=3, size_m=args.synth_size_m,
                               pixel_size=args.synth_pixel_m, tile_size_m=args.synth_tile_m,
                               halo_m=min(32.0, args.synth_tile_m / 8))
        regions.append(str(d / "region.yaml"))
    if not regions:
        regions = [str(REPO / "data_samples" / "synth_farm" / "region.yaml")]
    os.environ.update(DAGSTER_HOME=str(home), FARM_ARTIFACT_ROOT=str(art), FARM_REGIONS=os.pathsep.join(regions))
    os.environ.setdefault("FARM_CACHE_DIR", str(work / "cache"))

    from dagster import DagsterInstance, build_schedule_context, build_sensor_context

    from assets.definitions import RESOURCES, TILE_ASSET_KEYS, defs
    from assets.rebuild import observe_edits, tiles_to_rebuild
    from assets.registry import region_tiles_sensor, register_tiles
    from assets.schedules import regional_rebuild_schedule

    catalog = RESOURCES["regions"]
    instance = DagsterInstance.get()
    keys = []
    for name in catalog.regions():
        ks = register_tiles(instance, catalog, name)
        keys += ks[: args.tiles] if args.tiles else ks
    observe_edits(instance, catalog, keys)
    s0 = _instance_bytes(home)
    run = run_tiles_through_dagster(instance, keys, batch=args.batch, per_tile=args.per_tile)
    wall, step, cpu, failed = run["wall"], run["step"], run["cpu"], run["failed"]
    stage_wall, stage_cpu = run["stage_wall"], run["stage_cpu"]
    per_run_db = [(home / "history" / "runs" / f"{r}.db").stat().st_size
                  if (home / "history" / "runs" / f"{r}.db").exists() else 0 for r in run["runs"]]
    s1 = _instance_bytes(home)
    n = max(len(keys), 1)
    kb_by_storage = {"sqlite": round((s1 - s0) / n / 1024, 1)}
    if args.postgres:
        import tempfile

        from dagster import DagsterInstance as _DI

        with _FreshPg(args.postgres) as url, tempfile.TemporaryDirectory(dir=work) as pg_home:
            shutil.copy(REPO / "deploy" / "dagster.postgres.yaml", Path(pg_home) / "dagster.yaml")
            old_url = os.environ.get("DAGSTER_PG_URL")
            os.environ["DAGSTER_PG_URL"] = url
            try:
                with _DI.from_config(pg_home) as pg:
                    from assets.registry import register_keys

                    register_keys(pg, keys)
                    observe_edits(pg, catalog, keys)
                    p0 = _pg_bytes(url)
                    pg_run = run_tiles_through_dagster(pg, keys, batch=args.batch, per_tile=args.per_tile)
                    p1 = _pg_bytes(url)
                failed += [f"postgresql:{k}" for k in pg_run["failed"]]
                kb_by_storage["postgresql"] = round((p1 - p0) / n / 1024, 1)
            finally:
                if old_url is None:
                    os.environ.pop("DAGSTER_PG_URL", None)
                else:
                    os.environ["DAGSTER_PG_URL"] = old_url

    area = sum(_core_area_km2(catalog, k) for k in keys)
    by_asset = {}
    for a in TILE_ASSET_KEYS:
        name = a.to_user_string()
        # a file per tile, or a folder (tile_scene: its streamed 3D Tiles contents, tile_scene/<key>/)
        b = sum(p.stat().st_size for k in keys for p in [*(art / name).glob(f"{k}.*"), *(art / name / k).rglob("*")]
                if p.is_file())
        by_asset[name] = round(b / 1e6 / area, 3)
    total = round(sum(by_asset.values()), 2)

    # a rebuild with nothing changed: the schedule's tick and the sensor's first tick
    when = dt.datetime.now(dt.timezone.utc)
    with build_schedule_context(instance=instance, scheduled_execution_time=when, resources={"regions": catalog},
                                repository_def=defs.get_repository_def()) as ctx:
        out = regional_rebuild_schedule(ctx)
    built = set(keys)  # tiles registered but not built here (--tiles) are rightly missing: not counted
    from assets.tile_batch import tiles_of_run_config

    noop_runs = len([r for r in out if set(tiles_of_run_config(r.run_config)) & built]) if isinstance(out, list) else 0
    with build_sensor_context(instance=instance, resources={"regions": catalog},
                              repository_def=defs.get_repository_def()) as sctx:
        sres = region_tiles_sensor(sctx)
    noop_sensor = len([r for r in sres.run_requests or [] if r.partition_key in built])
    t0 = time.perf_counter()
    observe_edits(instance, catalog, keys)
    left = tiles_to_rebuild(instance, keys, defs=defs)
    dry_run_s = time.perf_counter() - t0

    reg_s = register_50k(work) if args.register else None

    print(f"\n{'asset':24s} {'MB/km²':>10s}")
    for name, v in sorted(by_asset.items(), key=lambda kv: -kv[1]):
        print(f"{name:24s} {v:10.3f}")
    print(f"{'total':24s} {total:10.2f}   over {area:.3f} km² ({len(keys)} tiles)")
    print(f"instance: {kb_by_storage} KB per tile (per-run db {sum(per_run_db) / n / 1024:.0f} KB); "
          f"{'one run per tile' if args.per_tile else f'{args.batch} tiles per run'}")
    print(f"orchestration per tile: {(wall - stage_wall) / n:.2f} s wall, {(cpu - stage_cpu) / n:.2f} CPU-s "
          f"(runs: {wall:.1f} s wall, {cpu:.1f} CPU-s; stage work {stage_wall:.1f} s, {stage_cpu:.1f} CPU-s; "
          f"step durations {step:.1f} s; {n} tiles; load {os.getloadavg()[0]:.1f})")
    out = {
        "regions": [Path(r).parent.name for r in regions], "tiles": len(keys), "failed": failed,
        "area_km2": round(area, 4),
        "artifact_mb_per_km2": total, "artifact_mb_per_km2_by_asset": by_asset,
        "artifact_mb_per_km2_without_tile_scene": round(total - by_asset.get("tile_scene", 0.0), 2),
        "instance_kb_per_tile_run": max(kb_by_storage.values()),
        "instance_kb_per_tile_run_by_storage": kb_by_storage,
        "instance_run_db_kb_per_tile_run": round(sum(per_run_db) / n / 1024, 1),
        "instance_storage": f"sqlite ({args.event_log} event log)" + (" and postgresql" if args.postgres else ""),
        "tiles_per_run": 1 if args.per_tile else min(args.batch, len(keys)),
        "orchestration_seconds_per_tile": round((wall - stage_wall) / n, 3),
        "orchestration_cpu_seconds_per_tile": round((cpu - stage_cpu) / n, 3),
        "stage_work_seconds_per_tile": round(stage_wall / n, 3),
        "stage_work_cpu_seconds_per_tile": round(stage_cpu / n, 3),
        "orchestration_seconds_per_tile_outside_steps": round((wall - step) / n, 3),
        "load_average_1min_at_end": round(os.getloadavg()[0], 2),
        "wall_seconds_per_tile": round(wall / n, 2),
        "noop_rebuild_runs": noop_runs, "noop_sensor_runs": noop_sensor,
        "noop_rebuild_tiles": len(left), "rebuild_dry_run_seconds": round(dry_run_s, 3),
        "register_seconds_50k": None if reg_s is None else round(reg_s, 2),
    }
    print(json.dumps(out, sort_keys=True))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
