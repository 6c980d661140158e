"""Profile one synthetic 512 m tile at 0.5 m through the tile job, in one process.

Writes a one-tile synthetic region (:func:`farm_pipeline.synth.farm.write_synthetic_region`),
registers it in a fresh Dagster instance and runs the tile job in process under cProfile.
Prints CPU seconds per step (``time.process_time`` between step start/end events, one
process, so it is the step's own CPU) and the top functions by cumulative and own time.

    python benchmarks/profile_tile.py --workdir /tmp/farm_profile [--evaluate] [--top 40]
"""

import argparse
import cProfile
import io
import json
import os
import pstats
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--workdir", type=Path, default=Path("/tmp/farm_profile"))
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--size-m", type=float, default=512.0)
    ap.add_argument("--top", type=int, default=40)
    ap.add_argument("--evaluate", action="store_true", help="also materialise the evaluation assets")
    ap.add_argument("--no-profile", action="store_true", help="step CPU times only (no cProfile overhead)")
    ap.add_argument("--pstats", type=Path, help="write the raw profile here")
    args = ap.parse_args(argv)
    d = args.workdir / "region"
    if not (d / "region.yaml").exists():
        from farm_pipeline.synth.farm import write_synthetic_region

        d.mkdir(parents=True, exist_ok=True)
        write_synthetic_region(d, name="prof", seed=args.seed, size_m=args.size_m, pixel_size=0.5,
                               tile_size_m=512.0, halo_m=32.0)
    run = args.workdir / f"run_{time.time_ns()}"
    os.environ.update(DAGSTER_HOME=str(run / "home"), FARM_REGIONS=str(d / "region.yaml"),
                      FARM_ARTIFACT_ROOT=str(run / "artifacts"), FARM_CACHE_DIR=str(run / "cache"))
    (run / "home").mkdir(parents=True, exist_ok=True)
    from dagster import DagsterInstance

    from assets.definitions import RESOURCES, defs
    from assets.registry import TILE_JOB_NAME, register_tiles

    instance = DagsterInstance.get()
    keys = register_tiles(instance, RESOURCES["regions"])
    job = defs.resolve_job_def(TILE_JOB_NAME)
    cpu_of_step, t_start = {}, {}
    from dagster import DagsterEventType

    def on_event(ev):  # event callbacks run in this process: CPU time between start and success
        de = ev.dagster_event
        if de is None:
            return
        if de.event_type == DagsterEventType.STEP_START:
            t_start[de.step_key] = (time.process_time(), time.perf_counter())
        elif de.event_type in (DagsterEventType.STEP_SUCCESS, DagsterEventType.STEP_FAILURE) \
                and de.step_key in t_start:
            c0, w0 = t_start.pop(de.step_key)
            cpu_of_step[de.step_key] = (time.process_time() - c0, time.perf_counter() - w0)

    prof = None if args.no_profile else cProfile.Profile()
    cpu0, w0 = time.process_time(), time.perf_counter()
    results = []
    for key in keys:
        kwargs = dict(partition_key=key, instance=instance, raise_on_error=False,
                      run_config={"loggers": {"console": {"config": {"log_level": "WARNING"}}}})
        # subscribe to events of the run through the instance's event listener hook
        orig = instance.handle_new_event

        def handle(event, *a, _orig=orig, **k):
            on_event(event)
            return _orig(event, *a, **k)

        instance.handle_new_event = handle
        if prof:
            prof.enable()
        res = job.execute_in_process(**kwargs)
        if prof:
            prof.disable()
        instance.handle_new_event = orig
        results.append(res.success)
    cpu, wall = time.process_time() - cpu0, time.perf_counter() - w0
    if prof:
        s = io.StringIO()
        st = pstats.Stats(prof, stream=s)
        if args.pstats:
            st.dump_stats(str(args.pstats))
        st.sort_stats("cumulative").print_stats(args.top)
        st.sort_stats("tottime").print_stats(args.top)
        print(s.getvalue())
    steps = {k: round(v[0], 2) for k, v in sorted(cpu_of_step.items(), key=lambda kv: -kv[1][0])}
    print(f"{'step':<28}{'CPU s':>8}{'wall s':>8}")
    for k, v in sorted(cpu_of_step.items(), key=lambda kv: -kv[1][0]):
        print(f"{k:<28}{v[0]:>8.2f}{v[1]:>8.2f}")
    print(json.dumps({"tiles": len(keys), "ok": all(results), "cpu_seconds": round(cpu, 2),
                      "wall_seconds": round(wall, 2), "step_cpu_seconds": steps,
                      "steps_cpu_total": round(sum(steps.values()), 2), "load_average": os.getloadavg(),
                      "profiled": prof is not None}))
    return 0 if all(results) else 1


if __name__ == "__main__":
    sys.exit(main())
