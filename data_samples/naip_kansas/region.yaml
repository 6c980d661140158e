# Real NAIP farmland, eastern Kansas (USDA NAIP, public domain), 1024 x 1024 px at ~1 m.
# The PNG carries no georeferencing: pixel_size and the UTM 15N origin of its top-left
# corner come from the source's documentation (centre 38.83813 N, -95.04571 E, +-512 m);
# treat the georeference as approximate (a few metres). See ATTRIBUTION.md.
name: naip_kansas
imagery: image.png
pixel_size: 1.0
origin: [321935.59, 4301314.06]
crs: EPSG:32615
tile_size_m: 512
halo_m: 32
seed: 0
# Crop templates as square windows of this image (paper sec. 5.1: the user picks one
# representative patch per crop); sugarcane does not grow here, so the subset leaves it out.
templates:
  - {name: soybean, col: 180, row: 280, size: 96}    # dark, even canopy
  - {name: corn, col: 800, row: 140, size: 96}       # dark green with row striping
  - {name: wheat, col: 330, row: 420, size: 64}      # light green drill strips
  - {name: harvested, col: 560, row: 140, size: 96}  # straw with swaths
  - {name: bare_soil, col: 4, row: 440, size: 40}    # tilled soil
template_subset: [soybean, corn, wheat, harvested, bare_soil]

# user edits of this region (paper sec. 7; schema: farm_pipeline/editing.py), written by
# `python -m assets.edit_cli` or by hand
edits: edits.yaml
