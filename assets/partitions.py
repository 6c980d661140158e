"""Tile partitions: one dynamic partition per georeferenced tile of every region.

Keys are ``<region>__c<col>_r<row>`` (see farm_pipeline.core.tiles).  They are added by the
``register_tiles`` job or the ``region_tiles_sensor`` from the region configs, so two or
more regions coexist in one partition set and a new region needs no code change.
"""

from dagster import DynamicPartitionsDefinition

TILES = "tiles"
tiles_partitions = DynamicPartitionsDefinition(name=TILES)
