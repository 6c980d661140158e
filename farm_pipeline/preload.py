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
    "farm_pipeline.raster_io", "farm_pipeline.tiles", "farm_pipeline.segment", "farm_pipeline.classify",
    "farm_pipeline.layers", "farm_pipeline.fields.pipeline", "farm_pipeline.fields.vitality",
    "farm_pipeline.fields.crops", "farm_pipeline.fields.templates", "farm_pipeline.trees", "farm_pipeline.roads",
    "farm_pipeline.grass", "farm_pipeline.terrain", "farm_pipeline.plants", "farm_pipeline.scene",
    "farm_pipeline.render", "farm_pipeline.evaluate", "farm_pipeline.baseline", "farm_pipeline.checks",
    "farm_pipeline.preview",
)

for _name in STAGE_MODULES:
    import_module(_name)
