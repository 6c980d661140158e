"""Code versions derived from the code: a digest of the source of the modules a stage runs
plus the stage's default parameters.

Every Dagster asset's ``code_version``, the per-field strands memo key
(:mod:`farm_pipeline.core.memo`, :mod:`farm_pipeline.fields.layout`) and the appearance-curve
cache key (:mod:`farm_pipeline.fields.appearance`) come from :func:`code_version`, so a
change to a stage's code marks exactly that stage (and, through Dagster's staleness,
everything downstream) stale; nobody has to remember to bump a constant.

The digest is of *content*, not of location: each module's source is normalised (line
endings, trailing whitespace, trailing blank lines) and hashed on its own, and the module
digests are combined in sorted order, so moving a file (or renaming its module) without
changing its code keeps the version.  The trade-off is explicit: any edit of a listed
module, a comment included, gives a new version (a cheap rerun rather than a stale
artifact that looks fresh).

Each stage lists the ``farm_pipeline`` modules it runs itself, not everything they import
transitively (``topdown_render`` -> ``render``; ``tile_scene`` -> ``scene``, ``plants``,
``terrain``): a shared foundation module (``geo``, ``errors``) does not invalidate every
artifact, and an upstream stage's change reaches downstream assets through staleness.
"""

from __future__ import annotations

import hashlib
import json
from functools import lru_cache
from pathlib import Path
from types import ModuleType
from typing import Any

__all__ = ["code_version", "module_digest"]

#: length of the hexadecimal version strings
VERSION_CHARS = 16


def _normalised(text: str) -> str:
    lines = text.replace("\r\n", "\n").replace("\r", "\n").split("\n")
    return "\n".join(line.rstrip() for line in lines).rstrip("\n") + "\n"


def _module_source(module: ModuleType) -> str:
    """The source text of ``module`` (tests replace this to simulate an edit)."""
    return Path(module.__file__).read_text(encoding="utf-8")


@lru_cache(maxsize=None)
def _digest_of(name: str, source: str) -> str:
    return hashlib.sha256(_normalised(source).encode("utf-8")).hexdigest()


def module_digest(module: ModuleType) -> str:
    """SHA-256 of the normalised source of one module (independent of its path and name)."""
    return _digest_of(module.__name__, _module_source(module))


def _params_blob(params: Any) -> Any:
    if params is None:
        return None
    if isinstance(params, type):
        params = params()
    if hasattr(params, "model_dump"):
        return params.model_dump(mode="json")
    if isinstance(params, dict):
        return {str(k): _params_blob(v) for k, v in params.items()}
    if isinstance(params, (list, tuple)):
        return [_params_blob(v) for v in params]
    return params


def code_version(*modules: ModuleType, params: Any = None) -> str:
    """Version string of a stage that runs ``modules`` with default parameters ``params``.

    Parameters
    ----------
    modules : module
        The modules whose code the stage runs (its own stage modules).
    params : pydantic model, model class, mapping / sequence of them, or None
        The stage's default parameters and the data it reads as defaults (the crop table):
        a changed default changes the version. A model class stands for its defaults.

    Returns
    -------
    str
        16 hexadecimal characters, a function of the modules' normalised sources (in
        sorted order of their digests, so independent of file paths and module names)
        and of ``params``.
    """
    if not modules:
        raise ValueError("code_version needs at least one module")
    h = hashlib.sha256()
    for d in sorted(module_digest(m) for m in modules):
        h.update(d.encode())
    h.update(json.dumps(_params_blob(params), sort_keys=True, default=str).encode())
    return h.hexdigest()[:VERSION_CHARS]
