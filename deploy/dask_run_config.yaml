# Run configuration of farm_tile_job_dask (deploy/dask_executor.py: farm_tile_job with
# dagster-dask's executor) on an existing dask.distributed cluster:
#
#   dask scheduler --host 127.0.0.1 --port 8786 &
#   dask worker tcp://127.0.0.1:8786 --nworkers 2 --nthreads 1 &        # from the repository root
#   dagster job execute -m deploy.dask_executor -j farm_tile_job_dask -c deploy/dask_run_config.yaml \
#       --tags '{"dagster/partition": "naip_kansas__c000_r000"}'
#
# One thread per worker: Dagster steps are not thread safe.  Replace `existing` by
# `local: {n_workers: 2, threads_per_worker: 1}` to start a throw-away cluster per run.
# tests/test_distributed.py runs this job on a 2-process LocalCluster; tests/test_deploy_configs.py
# validates this file.
execution:
  config:
    cluster:
      existing:
        address: tcp://127.0.0.1:8786
resources:
  io_manager:
    config:
      root:
        env: FARM_ARTIFACT_ROOT
loggers:
  console:
    config:
      log_level: INFO
