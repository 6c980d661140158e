"""Import every pipeline stage module once, with no other effect.

Used as a ``preload_modules`` entry of the forkserver start method of the multiprocess
executor (:data:`assets.definitions.TILE_EXECUTOR`): the server process imports the heavy
libraries (torch, OpenCV, rasterio, geopandas, scikit-image, moderngl) and the stage
modules once, and every step process is forked from it with them already loaded.  Nothing
here may start threads, open files, create GL contexts or touch torch's thread pools, so a
fork of it is safe.
"""

from importlib import import_module

STAGE_MODULES = (
    "farm_pipeline.io.raster", "farm_pipeline.core.tiles", "farm_pipeline.segmentation.proposals", "farm_pipeline.segmentation.classifier",
    "farm_pipeline.segmentation.layers", "farm_pipeline.fields.layout", "farm_pipeline.fields.vitality",
    "farm_pipeline.fields.placement", "farm_pipeline.fields.matching", "farm_pipeline.environment.trees", "farm_pipeline.environment.roads",
    "farm_pipeline.environment.ground", "farm_pipeline.scene.terrain", "farm_pipeline.scene.plants", "farm_pipeline.scene.build",
    "farm_pipeline.scene.render", "farm_pipeline.evaluation.metrics", "farm_pipeline.evaluation.baseline", "farm_pipeline.checks",
    "farm_pipeline.viz.preview",
)

for _name in STAGE_MODULES:
    import_module(_name)
