"""Model weights resource: where the segmentation models' weights live (never downloaded).

=====================  =======================================================================
field                   meaning
=====================  =======================================================================
sam_checkpoint          local SAM checkpoint (.pth). Empty: the classical region proposer
                        (farm_pipeline.segmentation.proposals.propose_regions) is used instead of SAM.
sam_model_type          vit_b | vit_l | vit_h (must match the checkpoint)
field_model_weights     field delineation network (farm_pipeline.segmentation.fieldnet); default:
                        the committed farm_pipeline/data/models/field_net.pt. Empty: the classical
                        proposer alone (the path of the first wave). Ignored when SAM is set.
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
from farm_pipeline.segmentation import fieldnet
from farm_pipeline.core.errors import ConfigError
from farm_pipeline.segmentation.proposals import SAM_MODEL_TYPES

__all__ = ["ModelWeights"]


@functools.lru_cache(maxsize=8)
def _classifier(path: str, mtime: float) -> RegionClassifier:
    return load_classifier(path)


@functools.lru_cache(maxsize=4)
def _field_model(path: str, mtime: float) -> fieldnet.FieldModel:
    return fieldnet.load_field_model(path)


@functools.lru_cache(maxsize=2)
def _resnet(path: str, mtime: float, device: str) -> ResNetRegionFeatures:
    return ResNetRegionFeatures(path, device=device)


class ModelWeights(ConfigurableResource):
    """Local paths of the model weights used by the segmentation assets (paper sec. 4)."""

    sam_checkpoint: str = Field(default="", description="SAM checkpoint path; empty = classical proposer")
    sam_model_type: str = Field(default="vit_b", description="vit_b | vit_l | vit_h")
    resnet_weights: str = Field(default="", description="torchvision resnet34 state dict (paper's f)")
    classifier_weights: str = Field(default=str(DEFAULT_MODEL_PATH), description="region classifier weights")
    field_model_weights: str = Field(default=str(fieldnet.DEFAULT_MODEL_PATH),
                                     description="field delineation network weights; empty = classical proposer")
    device: str = Field(default="cpu", description="torch device")

    @property
    def uses_sam(self) -> bool:
        return bool(self.sam_checkpoint.strip())

    @property
    def uses_field_model(self) -> bool:
        return not self.uses_sam and bool(self.field_model_weights.strip())

    def field_model(self) -> fieldnet.FieldModel | None:
        """The configured field network (cached per file version), None when not configured."""
        if not self.uses_field_model:
            return None
        path = self.field_model_weights
        mtime = os.stat(path).st_mtime if os.path.isfile(path) else -1.0
        if mtime < 0:
            return fieldnet.load_field_model(path)  # raises a clear InputError
        return _field_model(os.path.abspath(path), mtime)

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
        """Validate the settings before a run: the SAM model type, and the small model files
        (field network, region classifier) are loaded, so that a missing, truncated or
        wrong-architecture file is a one-line :class:`InputError` before any tile runs."""
        if self.uses_sam and self.sam_model_type not in SAM_MODEL_TYPES:
            raise ConfigError("sam_model_type", f"{self.sam_model_type!r} is not one of {SAM_MODEL_TYPES}")
        self.field_model()
        self.classifier()
