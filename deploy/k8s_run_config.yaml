# Run configuration of farm_tile_job for dagster-k8s's k8s_job_executor: every step of a tile run
# is its own Kubernetes Job (pod), so the steps of one tile and the tiles of a backfill spread
# over the cluster's nodes.  Use it with a job built with executor_def=k8s_job_executor (see
# README, "Deployment"), paste it into the launchpad, or pass it with -c to `dagster job launch`.
#
# Assumes the Dagster Helm chart (run launcher K8sRunLauncher, PostgreSQL instance storage,
# deploy/dagster.postgres.yaml), an image of this repository, and in the namespace:
#   ConfigMap farm-scene-env   FARM_ARTIFACT_ROOT (e.g. s3://farm-scene/artifacts; needs s3fs in
#                              the image), FARM_REGIONS, EGL_PLATFORM=surfaceless
#   Secret farm-scene-secrets  DAGSTER_PG_URL, AWS_ACCESS_KEY_ID, AWS_SECRET_ACCESS_KEY
# Validated against farm_tile_job by tests/test_deploy_configs.py.
execution:
  config:
    job_namespace: farm-scene
    image_pull_policy: IfNotPresent
    service_account_name: dagster
    env_config_maps:
      - farm-scene-env
    env_secrets:
      - farm-scene-secrets
    env_vars:
      - OMP_NUM_THREADS=2          # match the cpu request: no oversubscribed BLAS threads
      - EGL_PLATFORM=surfaceless
    # steps of one tile run at once (a tile's DAG is a few branches wide)
    max_concurrent: 4
    retries:
      enabled: {}
    labels:
      app.kubernetes.io/part-of: farm-scene
    step_k8s_config:
      container_config:
        resources:
          requests:
            cpu: "2"
            memory: 4Gi
          limits:
            cpu: "2"
            memory: 8Gi
      pod_spec_config:
        restart_policy: Never
      job_spec_config:
        ttl_seconds_after_finished: 3600
        backoff_limit: 0
resources:
  io_manager:
    config:
      root:
        env: FARM_ARTIFACT_ROOT
loggers:
  console:
    config:
      log_level: INFO
