"""Table 1 of the paper (sec. 8): computation time per stage, and how it scales with region size.

For each size (default 1, 4 and 16 km²) it writes a synthetic farm region at 0.5 m
(:func:`farm_pipeline.synth.farm.write_synthetic_region`, 512 m tiles with a 32 m halo), registers
its tiles in a fresh Dagster instance and materialises every tile-partitioned asset of the
code location through the tile job with the **multiprocess executor** (each step in its own
worker process, at most 2 at once, as the code location is configured), one run per tile.
``--tile-workers N`` runs the region as ``python -m assets.run_region`` does instead: every step
of a tile in one process (the in-process executor), N tiles at once in N worker processes
(:func:`assets.tile_runs.run_tiles`); ``--in-process``: one tile after the other in one process.

Reported:

* seconds per Table-1 stage (Seg., Field, Tree, Road, Scene, Rendering, Eval), summed over
  tiles from the step start / success events of the runs;
* wall seconds and seconds per km² for each size (cost per km² should stay flat);
* CPU seconds per km² (user + system of every worker process, sampled with psutil every
  0.25 s: insensitive to other load on the machine, unlike wall time);
* peak RSS of a worker (the largest step process seen by the sampler, and
  ``getrusage(RUSAGE_CHILDREN)`` as a cross-check);
* the time to re-materialise after changing one field through the warm edit service
  (``python -m assets.edit_service <region.yaml>``, started once, then one
  ``field --tile T --field-id F --crop / --row-spacing / --growth-stage ...`` line per edit: the
  ``assets.edit_cli`` command run in that process; only that tile's assets downstream of the changed
  edit source are re-run, the per-field memos recompute only that field), measured as the wall time
  from sending the line to its answer (it comes when the tile's glb and render are rewritten) and the
  service's CPU-s of the edit: the median of three edits of three different fields (a crop, a row
  spacing, a growth stage), then a second row spacing edit and one with ``--scene-only``.
  ``--cold-edits``: one ``python -m assets.edit_cli`` process per edit instead (imports and all).

Evaluation (``fidelity_metrics``) is off the production tile job; ``--evaluate`` runs
``farm_eval_job`` after each tile as well (column Eval).

Last line: one JSON object with ``cpu_seconds_per_km2`` and ``wall_seconds_per_km2`` (keyed by
size in km²), ``stage_cpu_seconds_per_km2`` (CPU of each step's process between its start and
success events, interpolated from the sampler, by Table-1 stage), ``orchestration_seconds_per_tile``
(all other CPU: the run coordinator, the forkserver, step start-up and event handling, per tile),
``peak_rss_gb``, ``load_average`` (1-minute load sampled during the run: mean, max, at the end),
``edit_rematerialize_seconds`` (median wall of the three edits; ``..._by_kind`` each,
``edit_rematerialize_cpu_seconds`` their median CPU-s, ``edit_path``, ``edit_load_average``),
``paper_table1_ratio`` (the paper's Table 1 seconds of the region's scene class / ours, per stage
and in total: > 1 means faster than the paper's i7 + RTX 3080),
``stage_seconds`` and ``wall_seconds`` (keyed by size).

    .venv/bin/python benchmarks/scale.py --sizes 1            # ~ one 1 km² region
    .venv/bin/python benchmarks/scale.py --sizes 1 4 16
    .venv/bin/python benchmarks/scale.py --sizes 1 --tile-workers 2   # as run_region runs a region
"""

import argparse
import json
import math
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

#: Table 1 columns, by asset name (then by asset group)
STAGE_OF_ASSET = {"tree_points": "Tree", "road_graph": "Road", "road_nodes": "Road", "road_edges": "Road",
                  "topdown_render": "Rendering",
                  "grass_layer": "Scene", "terrain_mesh": "Scene", "tile_scene": "Scene"}
STAGE_OF_GROUP = {"ingest": "Ingest", "segmentation": "Seg.", "fields": "Field", "environment": "Tree",
                  "scene": "Scene", "evaluation": "Eval"}
STAGES = ["Ingest", "Seg.", "Field", "Tree", "Road", "Scene", "Rendering", "Eval", "Other"]

#: the paper's Table 1 (sec. 8): average seconds per stage, i7-11700 + RTX 3080, by scene class
PAPER_STAGES = ["Seg.", "Field", "Tree", "Road", "Rendering"]
PAPER_TABLE1 = {
    "small": {"Seg.": 58.78, "Field": 305.65, "Tree": 156.98, "Road": 242.53, "Rendering": 4.38},  # < 1 km²
    "medium": {"Seg.": 86.20, "Field": 1315.02, "Tree": 162.88, "Road": 329.21, "Rendering": 14.84},  # 1-10 km²
    "large": {"Seg.": 134.58, "Field": 2201.46, "Tree": 167.79, "Road": 447.78, "Rendering": 96.34},  # > 10 km²
}
#: our stage columns that make up each of the paper's (its "Rendering" is the scene and its render)
OURS_OF_PAPER = {"Seg.": ["Ingest", "Seg."], "Field": ["Field"], "Tree": ["Tree"], "Road": ["Road"],
                 "Rendering": ["Scene", "Rendering"]}


def paper_class(km2: float) -> str:
    """The paper's scene class of a region size (small < 1 km² <= medium <= 10 km² < large)."""
    return "small" if km2 < 1.0 else ("medium" if km2 <= 10.0 else "large")


def tile_job():
    """The tile job of the code location (module-level, so the multiprocess executor can rebuild it)."""
    from assets.definitions import defs
    from assets.registry import TILE_JOB_NAME

    return defs.resolve_job_def(TILE_JOB_NAME)


def eval_job():
    """The evaluation job of the code location (``--evaluate``: fidelity_metrics after each tile)."""
    from assets.definitions import defs
    from assets.registry import EVAL_JOB_NAME

    return defs.resolve_job_def(EVAL_JOB_NAME)


def make_region(workdir: Path, km2: float, seed: int) -> Path:
    """A synthetic region of ``km2`` square kilometres at 0.5 m, with an edits file declared."""
    from farm_pipeline.synth.farm import write_synthetic_region

    side = math.sqrt(km2) * 1000.0
    name = f"scale_{str(km2).replace('.', 'p')}km2"
    d = workdir / name
    cfg = d / "region.yaml"
    if not cfg.exists():
        d.mkdir(parents=True, exist_ok=True)
        write_synthetic_region(d, name=name, seed=seed, size_m=side, pixel_size=0.5, tile_size_m=512.0, halo_m=32.0)
    text = cfg.read_text()
    if "edits:" not in text:
        cfg.write_text(text.rstrip("\n") + "\nedits: edits.yaml\n")
    from farm_pipeline.editing import load_edits, save_edits

    save_edits(load_edits(None), d / "edits.yaml")  # start every measurement from no edits
    return cfg


def _stage(asset_name: str, groups: dict) -> str:
    if asset_name in STAGE_OF_ASSET:
        return STAGE_OF_ASSET[asset_name]
    return STAGE_OF_GROUP.get(groups.get(asset_name, ""), "Other")


def step_windows(instance, run_id: str) -> dict[str, tuple[float, float, int | None]]:
    """(start, end, pid) of each step of a run (start -> success) from its event log."""
    from dagster import DagsterEventType

    start, out = {}, {}
    for rec in instance.all_logs(run_id, of_type={DagsterEventType.STEP_START, DagsterEventType.STEP_SUCCESS}):
        ev = rec.dagster_event
        if ev.event_type == DagsterEventType.STEP_START:
            start[ev.step_key] = (rec.timestamp, ev.pid)
        elif ev.step_key in start:
            t0, pid = start[ev.step_key]
            out[ev.step_key] = (t0, rec.timestamp, pid)
    return out


def step_seconds(instance, run_id: str) -> dict[str, float]:
    """Seconds of each step of a run (start -> success) from its event log."""
    return {k: t1 - t0 for k, (t0, t1, _) in step_windows(instance, run_id).items()}


def run_size(cfg_path: Path, km2: float, workdir: Path, edit: bool, evaluate: bool = False,
             in_process: bool = False, tile_workers: int = 0, cold_edits: bool = False) -> dict:
    """Materialise a region through Dagster in a child process (fresh imports, its own env)."""
    env = dict(os.environ)
    home = workdir / f"dagster_home_{cfg_path.parent.name}"
    home.mkdir(parents=True, exist_ok=True)
    env.update(DAGSTER_HOME=str(home), FARM_REGIONS=str(cfg_path),
               FARM_ARTIFACT_ROOT=str(workdir / f"artifacts_{cfg_path.parent.name}"),
               FARM_CACHE_DIR=str(workdir / f"cache_{cfg_path.parent.name}"))  # appearance curves, strands memo
    cmd = [sys.executable, str(Path(__file__).resolve()), "--child", str(cfg_path), "--km2", str(km2)]
    if not edit:
        cmd.append("--no-edit")
    if evaluate:
        cmd.append("--evaluate")
    if in_process:
        cmd.append("--in-process")
    if tile_workers:
        cmd += ["--tile-workers", str(tile_workers)]
    if cold_edits:
        cmd.append("--cold-edits")
    p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, text=True)  # progress goes to stderr as it runs
    lines = [ln for ln in p.stdout.splitlines() if ln.startswith("{")]
    if p.returncode != 0 or not lines:
        print(p.stdout[-4000:])
        raise SystemExit(f"scale run for {km2} km² failed (exit {p.returncode})")
    return json.loads(lines[-1])


class ProcessSampler:
    """Peak RSS and CPU seconds of every descendant process, sampled in a thread.

    The multiprocess executor forks each step from a forkserver, so ``RUSAGE_CHILDREN`` of
    this process does not see the step processes until the server exits; sampling the
    process tree does.  CPU is the last seen user+system time of each process, summed (a
    step's last < ``interval`` s is missed).
    """

    def __init__(self, interval: float = 0.25, include_self: bool = False):
        import threading

        self.include_self = include_self  # sample this process too (in-process steps: cpu_between)
        self.interval, self.cpu, self.rss = interval, {}, {}
        self.series: dict[tuple, list[tuple[float, float]]] = {}  # (pid, create time) -> [(time, cpu s)]
        self.loads: list[float] = []  # 1-minute load average, every sample
        self.ppid: dict[tuple, int] = {}  # (pid, create time) -> parent pid
        self._stop = threading.Event()
        self._t = threading.Thread(target=self._run, daemon=True)

    def _run(self):
        import psutil

        me = psutil.Process()
        while not self._stop.is_set():
            for p in ([me] if self.include_self else []) + me.children(recursive=True):
                try:
                    with p.oneshot():
                        c = p.cpu_times()
                        key = (p.pid, p.create_time())
                        self.cpu[key] = c.user + c.system
                        self.rss[key] = max(self.rss.get(key, 0), p.memory_info().rss)
                        self.series.setdefault(key, []).append((time.time(), c.user + c.system))
                        self.ppid.setdefault(key, p.ppid())
                except (psutil.NoSuchProcess, psutil.AccessDenied, psutil.ZombieProcess):
                    pass
            self.loads.append(os.getloadavg()[0])
            self._stop.wait(self.interval)

    def __enter__(self):
        self._t.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        self._t.join()

    def cpu_between(self, pid: int, t0: float, t1: float) -> float | None:
        """CPU seconds process ``pid`` spent between wall times ``t0`` and ``t1`` (interpolated samples)."""
        import numpy as np

        for key, ser in self.series.items():
            if key[0] != pid or not ser or ser[0][0] > t1 + 1.0 or ser[-1][0] < t0 - 1.0:
                continue
            ts, cs = np.array([t for t, _ in ser]), np.array([c for _, c in ser])
            # before the first sample the process had used ~its first sample's CPU (forked late)
            return float(np.interp(t1, ts, cs) - np.interp(t0, ts, cs, left=0.0 if t0 < ts[0] - 1.0 else cs[0]))
        return None

    @property
    def cpu_seconds(self) -> float:
        return float(sum(self.cpu.values()))

    @property
    def peak_rss_gb(self) -> float:
        return max(self.rss.values(), default=0) / 1024 ** 3


def child(cfg_path: Path, km2: float, edit: bool, evaluate: bool = False, in_process: bool = False,
          tile_workers: int = 0, cold_edits: bool = False) -> int:
    """Inside the child: register tiles, run every tile with the multiprocess executor (or, with
    ``in_process``, every step of a tile in this process, one tile after the other; or, with
    ``tile_workers`` N, as ``python -m assets.run_region`` does: N tiles at once, each tile's steps in
    one worker process, :func:`assets.tile_runs.run_tiles`), then edit."""
    from dagster import DagsterInstance, execute_job, reconstructable

    from assets.definitions import RESOURCES, defs
    from assets.registry import register_tiles

    instance = DagsterInstance.get()
    keys = register_tiles(instance, RESOURCES["regions"])
    groups = {}
    for a in defs.assets:
        for k in getattr(a, "keys", []):
            try:
                groups[k.path[-1]] = a.group_names_by_key[k]
            except (AttributeError, KeyError):
                pass
    jobs = [reconstructable(tile_job)] + ([reconstructable(eval_job)] if evaluate else [])
    if in_process:
        jobs = [tile_job()] + ([eval_job()] if evaluate else [])
    stages = {s: 0.0 for s in STAGES}
    windows = []  # (stage, start, end, pid) of every step
    failed = []
    t0 = time.perf_counter()
    cpu0 = resource.getrusage(resource.RUSAGE_SELF)
    sampler = ProcessSampler(include_self=in_process or bool(tile_workers)).__enter__()
    if tile_workers:
        from assets.tile_runs import run_tiles

        for i, r in enumerate(run_tiles(keys, workers=tile_workers, evaluate_every=1 if evaluate else 0,
                                        instance=instance), 1):
            for run_id in r.run_ids:
                for step, (s0, s1, pid) in step_windows(instance, run_id).items():
                    stages[_stage(step, groups)] += s1 - s0
                    windows.append((_stage(step, groups), s0, s1, pid))
            ok = r.ok and r.eval_ok
            print(f"[{i}/{len(keys)}] {r.key}: {'ok' if ok else 'FAILED ' + r.message} {r.seconds + r.eval_seconds:.1f} s"
                  f" (worker {r.pid})", file=sys.stderr, flush=True)
            if not ok:
                failed.append(r.key)
    else:
        for i, key in enumerate(keys, 1):
            t1 = time.perf_counter()
            ok = True
            for job in jobs:
                if in_process:
                    res = job.execute_in_process(partition_key=key, instance=instance, raise_on_error=False,
                                                 run_config={"loggers": {"console": {"config": {"log_level": "WARNING"}}}})
                    ok &= res.success
                    run_id = res.run_id
                else:
                    with execute_job(job, instance=instance, tags={"dagster/partition": key},
                                     raise_on_error=False) as res:
                        ok &= res.success
                        run_id = res.run_id
                for step, (s0, s1, pid) in step_windows(instance, run_id).items():
                    stages[_stage(step, groups)] += s1 - s0
                    windows.append((_stage(step, groups), s0, s1, pid))
                if not ok:
                    break
            print(f"[{i}/{len(keys)}] {key}: {'ok' if ok else 'FAILED'} {time.perf_counter() - t1:.1f} s",
                  file=sys.stderr, flush=True)
            if not ok:
                failed.append(key)
    wall = time.perf_counter() - t0
    sampler.__exit__(None, None, None)
    cpu1 = resource.getrusage(resource.RUSAGE_SELF)
    cpu_parent = (cpu1.ru_utime - cpu0.ru_utime) + (cpu1.ru_stime - cpu0.ru_stime)
    rss_workers = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024 ** 2  # KiB -> GiB
    rss_self = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024 ** 2
    # CPU inside each step (its process, between its start and success events), by stage;
    # the rest of the CPU (coordinator, forkserver, step process start-up and event handling)
    # is orchestration
    stage_cpu = {s: 0.0 for s in STAGES}
    for stage, s0, s1, pid in windows:
        c = sampler.cpu_between(pid, s0, s1) if pid is not None else None
        stage_cpu[stage] += max(0.0, c or 0.0)
    # a child process of a step (the appearance-curve measurement of vitality_map) is that step's
    for key, ser in sampler.series.items():
        parent = sampler.ppid.get(key)
        for stage, s0, s1, pid in windows:
            if pid is not None and parent == pid and key[0] != pid and s0 - 1.0 <= ser[0][0] <= s1 + 1.0:
                stage_cpu[stage] += sampler.cpu.get(key, 0.0)
                break
    # in process, the sampler's series of this process is only used for the step windows
    me = os.getpid()
    total_cpu = sum(v for k, v in sampler.cpu.items() if k[0] != me) + cpu_parent
    out = {"km2": km2, "tiles": len(keys), "failed": failed, "wall_seconds": wall, "stage_seconds": stages,
           "stage_cpu_seconds": stage_cpu, "orchestration_cpu_seconds": total_cpu - sum(stage_cpu.values()),
           "peak_rss_worker_gb": max(sampler.peak_rss_gb, rss_workers), "peak_rss_parent_gb": rss_self,
           "cpu_seconds": total_cpu, "edit_seconds": None,
           "load_average": {"mean_1min": sum(sampler.loads) / max(1, len(sampler.loads)),
                            "max_1min": max(sampler.loads, default=0.0), "end": list(os.getloadavg())}}
    if edit and not failed:
        out.update(edit_three_fields(cfg_path, keys, cold=cold_edits))
    print(json.dumps(out))
    return 0 if not failed else 1


def _edit_targets(keys: list[str], n: int = 3):
    """The first tile with fields, its ``n`` largest fields (largest first) and their crops."""
    import geopandas as gpd
    import pandas as pd

    root = Path(os.environ["FARM_ARTIFACT_ROOT"])
    for k in keys:
        p = root / "field_polygons" / f"{k}.parquet"
        if p.exists():
            df = gpd.read_parquet(p)
            if len(df):
                fids = [int(f) for f in df.sort_values("area_m2", ascending=False)["field_id"].head(n)]
                sub = root / "field_subcategories" / f"{k}.parquet"
                crops = {}
                if sub.exists():
                    sc = pd.read_parquet(sub, columns=["field_id", "crop"])
                    crops = {int(f): str(c) for f, c in zip(sc["field_id"], sc["crop"])}
                return k, fids, crops
    return None, [], {}


def edit_one_field(cfg_path: Path, key: str, fid: int, edit: list[str], *extra: str):
    """Apply one field edit with the edit CLI (``edit``: its options, e.g. ``["--row-spacing", "0.9"]``),
    which returns once the tile's glb and render are rewritten; wall seconds of the command."""
    cmd = [sys.executable, "-m", "assets.edit_cli", str(cfg_path), *extra, "field", "--tile", key, "--field-id",
           str(fid), *edit]
    r0, t0 = resource.getrusage(resource.RUSAGE_CHILDREN), time.perf_counter()
    p = subprocess.run(cmd, cwd=str(REPO), capture_output=True, text=True, env=dict(os.environ))
    dt, r1 = time.perf_counter() - t0, resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    lines = [ln for ln in (p.stdout + p.stderr).splitlines()
             if ln.strip() and " - DEBUG - " not in ln and "Warning" not in ln and "return fn(" not in ln]
    return (dt if p.returncode == 0 else None), "\n".join(
        [f"field {fid} of {key}: {' '.join(edit)} ({dt:.1f} s wall, {cpu:.1f} CPU-s, load {os.getloadavg()[0]:.1f})"]
        + lines[-12:])


class WarmEditor:
    """``python -m assets.edit_service <region.yaml>`` as a child: started (and its imports paid) once,
    then one edit per line; each answer comes when the tile's glb and render are rewritten."""

    def __init__(self, cfg_path: Path):
        t0 = time.perf_counter()
        self.log = cfg_path.parent / "edit_service.log"  # its stderr: the CLI's messages, Dagster's warnings
        with open(self.log, "w") as err:
            self.proc = subprocess.Popen([sys.executable, "-m", "assets.edit_service", str(cfg_path)],
                                         cwd=str(REPO), stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=err,
                                         text=True, env=dict(os.environ))
        ready = json.loads(self.proc.stdout.readline() or "{}")
        if not ready.get("ready"):
            raise RuntimeError(f"the edit service did not start (exit status {self.proc.poll()}; see {self.log})")
        self.start_seconds = time.perf_counter() - t0

    def edit(self, key: str, fid: int, edit: list[str], *extra: str):
        """Wall seconds (``None``: failed) and a log line of one field edit, as :func:`edit_one_field`."""
        line = " ".join([*extra, "field", "--tile", key, "--field-id", str(fid), *edit])
        t0 = time.perf_counter()
        self.proc.stdin.write(line + "\n")
        self.proc.stdin.flush()
        ans = json.loads(self.proc.stdout.readline() or '{"ok": false, "cpu_seconds": 0, "rc": -1}')
        dt = time.perf_counter() - t0
        return (dt if ans["ok"] else None), ans.get("cpu_seconds"), (
            f"field {fid} of {key}: {' '.join(edit)} ({dt:.1f} s wall, {ans.get('cpu_seconds', 0):.1f} CPU-s, "
            f"load {os.getloadavg()[0]:.1f}, rc {ans.get('rc')}, warm service)")

    def close(self):
        self.proc.stdin.close()
        self.proc.wait(timeout=60)


def edit_three_fields(cfg_path: Path, keys: list[str], cold: bool = False) -> dict:
    """Three edits of three different fields, one after the other: a crop, a row spacing and a
    growth stage (``edit_rematerialize_seconds`` is their median wall time), then a second row
    spacing edit of the same field and one with ``--scene-only``; through the warm edit service
    (:mod:`assets.edit_service`), or with ``cold`` one ``python -m assets.edit_cli`` process per edit."""
    key, fids, crops = _edit_targets(keys)
    if key is None or len(fids) < 3:
        return {"edit_output": "fewer than 3 fields to edit (field_polygons missing or too few fields)"}
    other = next(c for c in ("corn", "soybean", "wheat") if c != crops.get(fids[0]))
    edits = [("crop", fids[0], ["--crop", other]), ("row_spacing", fids[1], ["--row-spacing", "0.9"]),
             ("growth_stage", fids[2], ["--growth-stage", "2"])]
    warm = None if cold else WarmEditor(cfg_path)

    def one(fid, ed, *extra):
        if warm is None:
            dt, log = edit_one_field(cfg_path, key, fid, ed, *extra)
            return dt, None, log
        return warm.edit(key, fid, ed, *extra)

    out, cpu, logs = {}, {}, []
    for name, fid, ed in edits:
        out[name], cpu[name], log = one(fid, ed)
        logs.append(f"[{name}: {out[name] if out[name] is None else round(out[name], 1)} s] {log}")
    ok = [v for v in out.values() if v is not None]
    med = sorted(ok)[len(ok) // 2] if len(ok) == 3 else None
    again, _, log = one(fids[1], ["--row-spacing", "0.8"])
    logs.append(f"[row_spacing again] {log}")
    scene_only, _, log = one(fids[1], ["--row-spacing", "0.7"], "--scene-only")
    logs.append(f"[scene only] {log}")
    res = {"edit_seconds": med, "edit_seconds_by_kind": out, "edit_output": "\n".join(logs),
           "edit_seconds_again": again, "edit_scene_only_seconds": scene_only,
           "edit_load_average": list(os.getloadavg()), "edit_path": "cli (cold)" if cold else "edit_service (warm)"}
    if warm is not None:
        res["edit_cpu_seconds_by_kind"] = cpu
        ok_cpu = [v for k, v in cpu.items() if out[k] is not None]
        res["edit_cpu_seconds"] = sorted(ok_cpu)[len(ok_cpu) // 2] if len(ok_cpu) == 3 else None
        res["edit_service_start_seconds"] = warm.start_seconds
        warm.close()
    return res


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", type=float, nargs="+", default=[1.0, 4.0, 16.0], help="region sizes in km²")
    ap.add_argument("--workdir", type=Path, default=Path("/tmp/farm_scale"))
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--child", type=Path, help=argparse.SUPPRESS)
    ap.add_argument("--km2", type=float, help=argparse.SUPPRESS)
    ap.add_argument("--no-edit", action="store_true", help="skip the one-field edit measurement")
    ap.add_argument("--cold-edits", action="store_true",
                    help="edit with one python -m assets.edit_cli process per edit instead of the warm edit service")
    ap.add_argument("--evaluate", action="store_true",
                    help="also run the evaluation job (fidelity_metrics) of every tile (column Eval; not product)")
    ap.add_argument("--in-process", action="store_true",
                    help="run every step of a tile in one process (the in-process executor, as "
                         "python -m assets.run_region does) instead of the multiprocess executor")
    ap.add_argument("--tile-workers", type=int, default=0, metavar="N",
                    help="as python -m assets.run_region runs a region: N tiles at once, each tile's steps in "
                         "one worker process (assets/tile_runs.py)")
    args = ap.parse_args(argv)
    if args.child:
        return child(args.child, args.km2, not args.no_edit, args.evaluate, args.in_process, args.tile_workers,
                     args.cold_edits)
    args.workdir.mkdir(parents=True, exist_ok=True)
    results = {}
    for km2 in args.sizes:
        t0 = time.perf_counter()
        cfg = make_region(args.workdir, km2, args.seed)
        print(f"{km2:g} km²: region written in {time.perf_counter() - t0:.1f} s", flush=True)
        results[km2] = run_size(cfg, km2, args.workdir, edit=not args.no_edit and km2 == min(args.sizes),
                                evaluate=args.evaluate, in_process=args.in_process, tile_workers=args.tile_workers,
                                cold_edits=args.cold_edits)
    print(f"\n{'km²':>6}{'tiles':>7}" + "".join(f"{s:>10}" for s in STAGES) + f"{'steps s':>9}{'wall s':>9}"
          f"{'s/km²':>9}{'CPU s/km²':>10}{'RSS GB':>8}")
    for km2, r in results.items():
        print(f"{km2:>6g}{r['tiles']:>7}" + "".join(f"{r['stage_seconds'][s]:>10.1f}" for s in STAGES)
              + f"{sum(r['stage_seconds'].values()):>9.1f}{r['wall_seconds']:>9.1f}{r['wall_seconds'] / km2:>9.1f}"
              f"{r['cpu_seconds'] / km2:>10.1f}"
              f"{r['peak_rss_worker_gb']:>8.2f}")
    print("(stage columns: seconds inside the steps, summed over tiles; wall also holds the executor's "
          "per-step fork and event handling; CPU: user+system of all processes)")
    edit = next((r["edit_seconds"] for r in results.values() if r.get("edit_seconds") is not None), None)
    for r in results.values():
        if r.get("edit_output"):
            print(f"\none-field edit ({edit if edit is None else round(edit, 1)} s):\n{r['edit_output']}")
    spk = [r["wall_seconds"] / k for k, r in results.items()]
    cpk = [r["cpu_seconds"] / k for k, r in results.items()]
    if len(spk) > 1:
        print(f"cost per km² varies by {100 * (max(spk) / min(spk) - 1):.1f}% (wall) and "
              f"{100 * (max(cpk) / min(cpk) - 1):.1f}% (CPU) across sizes")
    print(f"\n{'km²':>6}{'class':>8}" + "".join(f"{s:>10}" for s in PAPER_STAGES) + f"{'total':>9}"
          "   (paper Table 1 seconds / ours, wall; > 1: we are faster)")
    ratios = {}
    for km2, r in results.items():
        cls = paper_class(km2)
        paper = PAPER_TABLE1[cls]
        ours = {s: sum(r["stage_seconds"][x] for x in OURS_OF_PAPER[s]) for s in PAPER_STAGES}
        ratio = {s: (paper[s] / ours[s] if ours[s] > 0 else None) for s in PAPER_STAGES}
        ratio["total"] = sum(paper.values()) / r["wall_seconds"]
        ratios[f"{km2:g}"] = {"paper_class": cls, "paper_seconds": paper, "ratio": ratio}
        print(f"{km2:>6g}{cls:>8}" + "".join(f"{ratio[s]:>10.2f}" if ratio[s] else f"{'-':>10}"
                                              for s in PAPER_STAGES) + f"{ratio['total']:>9.2f}")
    print(json.dumps({
        "cpu_seconds_per_km2": {f"{k:g}": r["cpu_seconds"] / k for k, r in results.items()},
        "wall_seconds_per_km2": {f"{k:g}": r["wall_seconds"] / k for k, r in results.items()},
        "seconds_per_km2": {f"{k:g}": r["wall_seconds"] / k for k, r in results.items()},
        "stage_cpu_seconds_per_km2": {f"{k:g}": {s: v / k for s, v in r["stage_cpu_seconds"].items()}
                                      for k, r in results.items()},
        "orchestration_seconds_per_tile": {f"{k:g}": r["orchestration_cpu_seconds"] / max(1, r["tiles"])
                                           for k, r in results.items()},
        "peak_rss_gb": max(r["peak_rss_worker_gb"] for r in results.values()),
        "load_average": {f"{k:g}": r["load_average"] for k, r in results.items()},
        "evaluation_included": bool(args.evaluate),
        "executor": (f"in_process, {args.tile_workers} tiles at once (run_region)" if args.tile_workers
                     else "in_process" if args.in_process else "multiprocess"),
        "paper_table1_ratio": ratios,
        "edit_rematerialize_seconds": edit,
        "edit_rematerialize_seconds_by_kind": next((r.get("edit_seconds_by_kind") for r in results.values()
                                                    if r.get("edit_seconds_by_kind")), None),
        "edit_rematerialize_cpu_seconds": next((r.get("edit_cpu_seconds") for r in results.values()
                                                if r.get("edit_cpu_seconds") is not None), None),
        "edit_rematerialize_cpu_seconds_by_kind": next((r.get("edit_cpu_seconds_by_kind") for r in results.values()
                                                        if r.get("edit_cpu_seconds_by_kind")), None),
        "edit_path": next((r.get("edit_path") for r in results.values() if r.get("edit_path")), None),
        "edit_service_start_seconds": next((r.get("edit_service_start_seconds") for r in results.values()
                                            if r.get("edit_service_start_seconds") is not None), None),
        "edit_load_average": next((r.get("edit_load_average") for r in results.values()
                                   if r.get("edit_load_average")), None),
        "edit_rematerialize_seconds_second_edit": next((r.get("edit_seconds_again") for r in results.values()
                                                        if r.get("edit_seconds_again") is not None), None),
        "edit_scene_only_seconds": next((r.get("edit_scene_only_seconds") for r in results.values()
                                         if r.get("edit_scene_only_seconds") is not None), None),
        "stage_seconds": {f"{k:g}": r["stage_seconds"] for k, r in results.items()},
        "wall_seconds": {f"{k:g}": r["wall_seconds"] for k, r in results.items()},
        "step_seconds_per_km2": {f"{k:g}": sum(r["stage_seconds"].values()) / k for k, r in results.items()},
        "tiles": {f"{k:g}": r["tiles"] for k, r in results.items()},
        "failed_tiles": {f"{k:g}": r["failed"] for k, r in results.items()},
    }))
    return 0


if __name__ == "__main__":
    sys.exit(main())
