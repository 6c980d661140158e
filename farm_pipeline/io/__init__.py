"""Reading and writing: rasters (GeoTIFF), vectors (GeoParquet)."""
