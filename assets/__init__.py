"""Dagster assets, checks, jobs, schedules and sensors of farm-scene.

The one ``Definitions`` object lives in :mod:`assets.definitions`.
"""

import warnings as _warnings

from dagster import BetaWarning as _Beta
from dagster import PreviewWarning as _Preview

# The code location uses these Dagster APIs on purpose (observable sources for edits and tile
# digests, explicit data versions of the region-field cuts, partitioned asset checks); their
# "beta" / "preview" notices were printed by every step and every command line, several times
# each. Other Dagster warnings still show.
_warnings.filterwarnings("ignore", category=_Beta, message=r"Function `(multi_)?observable_source_asset`")
_warnings.filterwarnings("ignore", category=_Beta, message=r"Parameter `data_version` of initializer `Output")
_warnings.filterwarnings("ignore", category=_Preview, message=r"Specifying a partitions_def on an AssetCheckSpec")
