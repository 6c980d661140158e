"""Dagster resources and IO managers of farm-scene."""

from .io import FarmArtifactIOManager, artifact_root_default
from .regions import RegionCatalog, default_region_configs

__all__ = ["FarmArtifactIOManager", "RegionCatalog", "artifact_root_default", "default_region_configs"]
