"""Content-addressed memo of per-field results, so an edit of one field recomputes one field.

A stage that works field by field (strands: sec. 5.2.2 tracing, deformation and dense
sampling) looks each field's result up under a digest of *everything* it depends on (the
field's pixels, its orientation map, every parameter, the algorithm version); only misses
are computed.  The result is the same as recomputing everything, bit for bit, because the
per-field computation does not depend on the other fields (the stages are written so).

:class:`DiskMemo` keeps one folder per tile (pickles named by digest, written atomically)
and :meth:`DiskMemo.prune` removes the entries a run did not use, so a tile's memo holds one
generation.  Default location: ``$FARM_MEMO_DIR``, else ``$FARM_CACHE_DIR/memo``, else
``~/.cache/farm-scene/memo``; ``FARM_MEMO=0`` turns it off.
"""

from __future__ import annotations

import hashlib
import json
import os
import pickle
from pathlib import Path

import numpy as np

from farm_pipeline.core.atomic import atomic_path

__all__ = ["digest", "DiskMemo", "memo_for", "cache_root"]


def cache_root() -> Path:
    """The project's cache folder: ``$FARM_CACHE_DIR``, else ``~/.cache/farm-scene``."""
    return Path(os.environ.get("FARM_CACHE_DIR") or Path.home() / ".cache" / "farm-scene")


def digest(*parts) -> str:
    """SHA-1 of arrays (dtype, shape, bytes) and JSON-able values, in order."""
    h = hashlib.sha1()
    for p in parts:
        if isinstance(p, np.ndarray):
            a = np.ascontiguousarray(p)
            h.update(f"nd{a.dtype.str}{a.shape}".encode())
            h.update(a.tobytes())
        elif isinstance(p, (list, tuple)) and p and all(isinstance(q, np.ndarray) for q in p):
            h.update(f"list{len(p)}".encode())
            for q in p:
                h.update(digest(q).encode())
        else:
            h.update(json.dumps(p, sort_keys=True, default=str).encode())
    return h.hexdigest()


class DiskMemo:
    """A folder of pickled results by digest (``get`` / ``put`` / ``prune``)."""

    def __init__(self, root: str | Path):
        self.root = Path(root)
        self.used: set[str] = set()
        self.hits = 0
        self.misses = 0

    def _path(self, key: str) -> Path:
        return self.root / f"{key}.pkl"

    def get(self, key: str):
        self.used.add(key)
        try:
            with open(self._path(key), "rb") as f:
                v = pickle.load(f)
        except (OSError, EOFError, pickle.UnpicklingError, AttributeError, ValueError):
            self.misses += 1
            return None
        self.hits += 1
        return v

    def put(self, key: str, value) -> None:
        self.used.add(key)
        try:
            with atomic_path(self._path(key)) as tmp, open(tmp, "wb") as f:
                pickle.dump(value, f, protocol=pickle.HIGHEST_PROTOCOL)
        except OSError:
            pass  # a read-only cache only costs a recomputation

    def prune(self) -> int:
        """Delete the entries not used since this memo was opened; returns how many."""
        n = 0
        if not self.root.is_dir():
            return 0
        for p in self.root.glob("*.pkl"):
            if p.stem not in self.used:
                try:
                    p.unlink()
                    n += 1
                except OSError:
                    pass
        return n


def memo_for(stage: str, tile_key: str) -> DiskMemo | None:
    """The memo of one stage and tile at the default location (None when turned off)."""
    if os.environ.get("FARM_MEMO", "1") == "0":
        return None
    from farm_pipeline.core.tiles import parse_tile_key

    parse_tile_key(tile_key)  # the key becomes a folder: only a real tile key (no "..", "/", newline)
    base = Path(os.environ.get("FARM_MEMO_DIR") or cache_root() / "memo")
    return DiskMemo(base / stage / tile_key)
