"""Model weights resource: where the segmentation models' weights live (never downloaded).

=====================  =======================================================================
field                   meaning
=====================  =======================================================================
sam_checkpoint          local SAM checkpoint (.pth). Empty: the classical region proposer
                        (farm_pipeline.segmentation.proposals.propose_regions) is used instead of SAM.
sam_model_type          vit_b | vit_l | vit_h (must match the checkpoint)
resnet_weights          local torchvision resnet34 state dict; needed only by a classifier
                        trained on ResNet34 features (the paper's f)
classifier_weights      region classifier (farm_pipeline.segmentation.classifier); default: the committed
                        farm_pipeline/data/models/region_classifier.pt (texture features)
device                  torch device for SAM / ResNet ("cpu", "cuda")
=====================  =======================================================================
"""

from __future__ import annotations

import functools
import os

from dagster import ConfigurableResource
from pydantic import Field

from farm_pipeline.segmentation.classifier import DEFAULT_MODEL_PATH, RegionClassifier, ResNetRegionFeatures, load_classifier
from farm_pipeline.core.errors import ConfigError
from farm_pipeline.segmentation.proposals import SAM_MODEL_TYPES

__all__ = ["ModelWeights"]


@functools.lru_cache(maxsize=8)
def _classifier(path: str, mtime: float) -> RegionClassifier:
    return load_classifier(path)


@functools.lru_cache(maxsize=2)
def _resnet(path: str, mtime: float, device: str) -> ResNetRegionFeatures:
    return ResNetRegionFeatures(path, device=device)


class ModelWeights(ConfigurableResource):
    """Local paths of the model weights used by the segmentation assets (paper sec. 4)."""

    sam_checkpoint: str = Field(default="", description="SAM checkpoint path; empty = classical proposer")
    sam_model_type: str = Field(default="vit_b", description="vit_b | vit_l | vit_h")
    resnet_weights: str = Field(default="", description="torchvision resnet34 state dict (paper's f)")
    classifier_weights: str = Field(default=str(DEFAULT_MODEL_PATH), description="region classifier weights")
    device: str = Field(default="cpu", description="torch device")

    @property
    def uses_sam(self) -> bool:
        return bool(self.sam_checkpoint.strip())

    def classifier(self) -> RegionClassifier:
        """The configured region classifier (cached per file version)."""
        path = self.classifier_weights
        mtime = os.stat(path).st_mtime if os.path.isfile(path) else -1.0
        if mtime < 0:
            return load_classifier(path)  # raises a clear InputError
        return _classifier(os.path.abspath(path), mtime)

    def resnet(self) -> ResNetRegionFeatures | None:
        """ResNet34 feature extractor when configured, else None."""
        if not self.resnet_weights.strip():
            return None
        path = self.resnet_weights
        mtime = os.stat(path).st_mtime if os.path.isfile(path) else -1.0
        if mtime < 0:
            return ResNetRegionFeatures(path, device=self.device)  # raises a clear InputError
        return _resnet(os.path.abspath(path), mtime, self.device)

    def check(self) -> None:
        """Validate the settings without loading anything large."""
        if self.uses_sam and self.sam_model_type not in SAM_MODEL_TYPES:
            raise ConfigError("sam_model_type", f"{self.sam_model_type!r} is not one of {SAM_MODEL_TYPES}")
