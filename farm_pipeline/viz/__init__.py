"""Preview images (PNG) of every stage for the Dagster UI."""
