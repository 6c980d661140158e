# Edits of this sample region (farm_pipeline/editing.py); empty: the scene as segmented.
version: 1
