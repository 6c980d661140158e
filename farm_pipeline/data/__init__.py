"""Data shipped inside the package (found through :mod:`importlib.resources`, so an
installed wheel finds it as well as a checkout):

* ``templates/``: the built-in crop templates (square RGB patches, paper sec. 5.1) and the
  crop registry ``crops.yaml`` (:mod:`farm_pipeline.core.croptable`); the patches are cut by
  ``scripts/make_templates.py``.
* ``models/region_classifier.pt``: the committed region classifier c (eq. 1), rebuilt by
  ``python -m farm_pipeline.segmentation.classifier train``.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

__all__ = ["data_path"]


def data_path(*parts: str) -> Path:
    """File-system path of a data file of the package (an unpacked install or a checkout)."""
    return Path(str(files(__name__).joinpath(*parts)))
