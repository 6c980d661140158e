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
