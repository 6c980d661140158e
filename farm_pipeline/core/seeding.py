"""Deterministic random number generators.

Every random choice in the pipeline draws from a generator seeded by
``(global seed, tile key, object ids...)`` only, so the same inputs give byte-identical
outputs whatever the order tiles run in or how many workers run them.
"""

from __future__ import annotations

import hashlib

import numpy as np

__all__ = ["seed_of", "rng"]


def seed_of(global_seed: int, *parts: object) -> int:
    """A 64-bit seed derived from the global seed and any number of identifying parts."""
    h = hashlib.blake2b(digest_size=8)
    h.update(str(int(global_seed)).encode())
    for p in parts:
        h.update(b"\x1f")
        h.update(str(p).encode())
    return int.from_bytes(h.digest(), "little")


def rng(global_seed: int, *parts: object) -> np.random.Generator:
    """A numpy Generator seeded from ``(global_seed, *parts)``.

    >>> a = rng(0, "tile_c000_r000", 7).integers(0, 1000, 3)
    >>> b = rng(0, "tile_c000_r000", 7).integers(0, 1000, 3)
    >>> bool((a == b).all())
    True
    """
    return np.random.default_rng(seed_of(global_seed, *parts))
