"""Byte determinism across fresh processes, thread counts and hash seeds (issue 13).

The same tile is materialised through Dagster in five fresh interpreters: OpenMP / MKL /
OpenBLAS / OpenCV / torch / llvmpipe at their defaults, at 1, at 2 and at 4 threads, each with
another ``PYTHONHASHSEED`` and its own empty cache folder; every artifact must have the same
sha256 in all of them. The tile is the one on which ``cv2.magnitude``'s alignment-dependent
rounding changed ``region_labels`` between processes before the fix (checked: the same test
fails on 66bcc07).
"""

import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "scripts"))

import check_determinism  # noqa: E402


def test_one_tile_in_five_fresh_processes_with_different_thread_settings_gives_identical_bytes(tmp_path):
    region, key = check_determinism.small_region(tmp_path)
    summary = check_determinism.run_all(region, key, tmp_path, runs=5, parallel=2)
    assert summary["failed_runs"] == [], summary
    # every asset of the tile job and of the evaluation job wrote its artifact (20 today), so no
    # stage escaped the check; fidelity_metrics is off the tile job, materialised explicitly
    assert summary["artifacts"] >= 20, summary
    assert any(n.startswith("fidelity_metrics/") for n in summary["names"]), summary
    assert summary["differing"] == [], f"artifact bytes differ between processes: {summary['differing']}"
    assert summary["identical"]
