"""Run farm_tile_job for tiles in a subprocess, optionally SIGKILLing it at an artifact rename.

    python -m tests.system.crash_runner REGION_YAML ROOT KEY[,KEY...] [--kill-suffix .tif --kill-nth 1] [--evaluate]

With ``--kill-suffix`` the process kills itself (SIGKILL, no cleanup) at the moment the
n-th artifact with that suffix would be renamed into place (a file, or a folder of such files
swapped in whole): its temp file or folder is written but the final name never appears.  With ``--evaluate`` each tile's evaluation job (fidelity_metrics)
runs after its tile job.  Used by tests/system/test_reliability.py and scripts/check_determinism.py.
"""

import argparse
import os
import signal
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("region")
    ap.add_argument("root")
    ap.add_argument("keys")
    ap.add_argument("--kill-suffix")
    ap.add_argument("--kill-nth", type=int, default=1)
    ap.add_argument("--evaluate", action="store_true", help="also materialise the evaluation assets of each tile")
    a = ap.parse_args()
    os.environ["FARM_REGIONS"] = a.region
    os.environ["FARM_ARTIFACT_ROOT"] = a.root
    if a.kill_suffix:
        seen = {"n": 0}

        def commits(src, dst) -> bool:
            """An artifact of that format gets its final name: a file, or a folder of such files
            swapped in whole (resources/io.py: glb_contents)."""
            if os.path.basename(str(dst)).startswith("."):
                return False
            if os.path.isdir(src):
                return any(f.endswith(a.kill_suffix) for f in os.listdir(src))
            return str(dst).endswith(a.kill_suffix)

        def killing(real):
            def move(src, dst, *args, **kw):
                if commits(src, dst):
                    seen["n"] += 1
                    if seen["n"] >= a.kill_nth:
                        os.kill(os.getpid(), signal.SIGKILL)
                return real(src, dst, *args, **kw)
            return move

        os.replace = killing(os.replace)
        os.rename = killing(os.rename)  # pathlib's Path.rename (folder swaps)
    from dagster import DagsterInstance

    from assets.definitions import EVAL_JOB_NAME, TILE_JOB_NAME, build_defs
    from resources import FarmArtifactIOManager, RegionCatalog

    defs = build_defs(regions=RegionCatalog(region_configs=[a.region]), io_manager=FarmArtifactIOManager(root=a.root))
    inst = DagsterInstance.ephemeral()
    keys = a.keys.split(",")
    inst.add_dynamic_partitions("tiles", keys)
    jobs = [defs.resolve_job_def(TILE_JOB_NAME)] + ([defs.resolve_job_def(EVAL_JOB_NAME)] if a.evaluate else [])
    ok = True
    for k in keys:
        for job in jobs:
            res = job.execute_in_process(partition_key=k, instance=inst, raise_on_error=False,
                                         run_config={"loggers": {"console": {"config": {"log_level": "ERROR"}}}})
            ok &= res.success
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
