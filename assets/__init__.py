"""Dagster assets, checks, jobs, schedules and sensors of farm-scene.

The one ``Definitions`` object lives in :mod:`assets.definitions`.
"""
