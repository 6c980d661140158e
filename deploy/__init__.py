"""Deployment helpers and ready-to-use configurations of farm-scene (see README, "Deployment").

YAML files here are run configurations (``*_run_config.yaml``) and instance configurations
(``dagster.*.yaml``); ``deploy.dask_executor`` is the one Python module: dagster-dask's executor
with a fix for dask >= 2025 and the tile job that uses it.
"""
