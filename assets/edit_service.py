"""A warm edit path: one long-running process that applies edits of a region and rebuilds what they touch.

    python -m assets.edit_service data_samples/naip_kansas/region.yaml
    field --tile naip_kansas__c000_r000 --field-id 3 --crop corn          <- one edit per line on stdin
    {"ok": true, "rc": 0, "seconds": 6.1, "cpu_seconds": 5.9, "load_average": [...], "argv": [...]}
    field --tile naip_kansas__c000_r000 --field-id 7 --row-spacing 0.9
    ...

Each line on stdin is what follows the region config on an ``assets.edit_cli`` command line
(``field ...``, ``region ...``, ``road ...``, ``rebuild``; options before the sub-command too, e.g.
``--evaluate field ...``); the service runs exactly that command (the same checks, the same
edits file, the same observation of the edit sources and the same re-materialisation of the
touched tiles' assets downstream of the changed source, so the Dagster lineage is the CLI's:
the edited tile's assets get new data versions), and answers one JSON line on stdout when the
tile's glb and render are rewritten (``rc`` 0: done, 1: a step failed, 2: the edit was refused,
nothing written; the CLI's messages go to stderr).  ``quit`` or the end of stdin ends it.

What it keeps between edits, and what an edit through the CLI pays each time instead (~4.8 CPU-s
of a 15.5 CPU-s row-spacing edit, docs/PROFILE.md): the code location imported (torch, OpenCV,
rasterio, geopandas, moderngl and the asset modules, ~2.8 CPU-s), its Definitions and resolved asset
graph, and the Dagster instance open.  It also turns on the per-field plant memo
(``FARM_PLANT_MEMO=1`` unless set: an interactive editing session is what it is for), so the first
edit of a tile stores every field's plants and later edits re-place only the edited field.

The outputs are the bytes of a cold rebuild (tests/dagster/test_edit_service.py).
"""

from __future__ import annotations

import contextlib
import json
import os
import resource
import shlex
import sys
import time
from pathlib import Path

__all__ = ["EditService", "main"]


def _cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_SELF)
    c = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime + c.ru_utime + c.ru_stime


class EditService:
    """The warm state of one region's edit session: its Definitions and the Dagster instance."""

    def __init__(self, config: str | Path, edits: str | None = None, instance=None):
        from assets.edit_cli import REPO, _defs

        from farm_pipeline.core.config import load_region

        self.config = str(Path(config).resolve())
        self.edits = edits
        load_region(self.config)  # a config that cannot be read is refused here, naming the file
        os.environ.setdefault("DAGSTER_HOME", str(REPO / "dagster_home"))
        os.environ.setdefault("FARM_PLANT_MEMO", "1")
        os.environ["FARM_REGIONS"] = self.config
        from dagster import DagsterInstance

        self.defs = _defs(self.config)
        self.defs.resolve_asset_graph()
        self.instance = instance or DagsterInstance.get()
        import moderngl  # noqa: F401 - the renderer's import, paid once

    def edit(self, argv: list[str]) -> dict:
        """Run one ``assets.edit_cli`` command (``argv`` after the config) in this process."""
        from assets.edit_cli import main as edit_main

        full = [self.config, *(["--edits", self.edits] if self.edits else []), *argv]
        c0, t0 = _cpu(), time.perf_counter()
        with contextlib.redirect_stdout(sys.stderr):
            try:
                rc = edit_main(full, defs=self.defs, instance=self.instance)
            except SystemExit as exc:  # argparse: a malformed line
                rc = exc.code if isinstance(exc.code, int) else 2
        return {"ok": rc == 0, "rc": rc, "seconds": round(time.perf_counter() - t0, 3),
                "cpu_seconds": round(_cpu() - c0, 3), "load_average": [round(v, 2) for v in os.getloadavg()],
                "argv": argv}

    def serve(self, lines, out=sys.stdout) -> int:
        """Apply the edit of every line of ``lines`` in turn; one JSON answer per edit on ``out``."""
        failed = 0
        print(json.dumps({"ready": True, "config": self.config}), file=out, flush=True)
        for line in lines:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            if line in ("quit", "exit"):
                break
            try:
                argv = shlex.split(line)
            except ValueError as exc:
                ans = {"ok": False, "rc": 2, "error": f"cannot parse the line: {exc}", "argv": line}
            else:
                ans = self.edit(argv)
            failed += not ans["ok"]
            print(json.dumps(ans), file=out, flush=True)
        return 1 if failed else 0


def main(argv=None) -> int:
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("config", help="region YAML")
    ap.add_argument("--edits", help="edits file (default: the config's 'edits')")
    args = ap.parse_args(argv)
    from farm_pipeline.core.errors import FarmSceneError

    try:
        svc = EditService(args.config, args.edits)
    except FarmSceneError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return svc.serve(sys.stdin)


if __name__ == "__main__":
    sys.exit(main())
