name: synth_farm
imagery: image.tif
elevation: dem.tif
tile_size_m: 512.0
halo_m: 32.0
seed: 7

# user edits of this region (paper sec. 7; schema: farm_pipeline/editing.py), written by
# `python -m assets.edit_cli` or by hand
edits: edits.yaml
