"""The one idiom of stage parameters: a frozen pydantic model that refuses unknown keys.

Every stage's parameter class (:class:`~farm_pipeline.segmentation.proposals.SegmentParams`,
:class:`~farm_pipeline.segmentation.layers.LayerParams`, :class:`~farm_pipeline.environment.trees.TreeParams`,
:class:`~farm_pipeline.environment.roads.RoadParams`, :class:`~farm_pipeline.environment.ground.GrassParams`, the
small models of :mod:`farm_pipeline.core.params`; the field PLM's models are pydantic with
``extra="forbid"`` too) derives from :class:`ParamsModel`:

* values are validated when the object is built (types, ranges and the cross-field checks
  of :meth:`ParamsModel.check`), so a stage never sees an impossible parameter;
* building it directly with a bad value raises :class:`~farm_pipeline.core.errors.ConfigError`
  naming the section and the key (``trees.k: ...``); inside a region YAML the region loader
  names the file and ``params.<section>.<key>``;
* :mod:`farm_pipeline.core.params` aggregates them into ``StageParams``, the typed
  ``params:`` section of the region YAML, and the Dagster run-config classes are generated
  from them (:func:`assets.common.run_config`), so each default has one source.
"""

from __future__ import annotations

import inspect
from typing import Annotated, Any, ClassVar

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from farm_pipeline.core.errors import ConfigError, validation_problems

__all__ = ["ParamsModel", "signature_default", "Positive", "NonNegative"]

#: a finite number > 0 / >= 0 (lengths, areas, weights)
Positive = Annotated[float, Field(gt=0, allow_inf_nan=False)]
NonNegative = Annotated[float, Field(ge=0, allow_inf_nan=False)]


class ParamsModel(BaseModel):
    """Base of the stage parameter models (frozen, unknown keys refused)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    #: name of the section in error messages and in the region YAML ``params:``
    section: ClassVar[str] = ""

    def __init__(self, **data: Any):
        try:
            super().__init__(**data)
        except ValidationError as exc:
            raise ConfigError(self.section or type(self).__name__, validation_problems(exc)) from None

    def check(self) -> None:
        """Cross-field checks; raise ``ValueError("key: problem")``. Override in a subclass."""

    @model_validator(mode="after")
    def _run_check(self):
        self.check()
        return self


def signature_default(fn, name: str):
    """The default of keyword ``name`` of function ``fn`` (parameter models of stages whose
    knobs are function keywords take their defaults from the signature: one source)."""
    return inspect.signature(fn).parameters[name].default
