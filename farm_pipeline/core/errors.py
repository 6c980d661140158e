"""Error types of farm_pipeline.

Every error raised on bad input names the offending file (or config key) and the problem,
so a user reading the Dagster run log knows what to fix without a stack trace.
"""

from __future__ import annotations

__all__ = ["FarmSceneError", "InputError", "ConfigError", "validation_problems", "format_problems"]


class FarmSceneError(Exception):
    """Base class of every error farm_pipeline raises on purpose."""


class InputError(FarmSceneError, ValueError):
    """An input file (raster, vector, weights, edits) is missing or unusable.

    Parameters
    ----------
    path : str
        The file (or URI) that is at fault.
    problem : str
        What is wrong with it, in words a user can act on.
    """

    def __init__(self, path: object, problem: str):
        self.path = str(path)
        self.problem = problem
        super().__init__(f"{self.path}: {problem}")


class ConfigError(InputError):
    """A region config, edits file or parameter set is invalid."""


def validation_problems(exc) -> str:
    """One line naming each bad key of a pydantic ``ValidationError`` ("key.sub: problem; ...")."""
    return format_problems((".".join(str(x) for x in e["loc"]) or "(config)",
                            "unknown key" if e["type"] == "extra_forbidden" else e["msg"]) for e in exc.errors())


def format_problems(problems) -> str:
    """``[(key, problem), ...]`` as one line "key: problem; key: problem" (the format of
    :func:`validation_problems`, for checks made outside pydantic)."""
    return "; ".join(f"{k}: {m}" for k, m in problems)
