name: synth_farm
imagery: image.tif
elevation: dem.tif
tile_size_m: 512.0
halo_m: 32.0
seed: 7
