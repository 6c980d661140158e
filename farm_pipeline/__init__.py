"""farm-scene domain library.

Pure functions and small value types on numpy arrays, GeoDataFrames and torch tensors
that implement "Large Scale Farm Scene Modeling from Remote Sensing Imagery"
(ACM TOG 43(6), 2024) section by section.  Nothing in this package imports Dagster.
"""

__version__ = "0.1.0"
