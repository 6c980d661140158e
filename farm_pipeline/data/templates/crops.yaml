# Built-in crop templates and crop parameters of the field PLM (paper sec. 5.1-5.3).
#
# template        square RGB patch (PNG) of this folder, cut by make_templates.py from the
#                 procedural farm generator (redistributable); its ground pixel size is
#                 template_pixel_size_m.
# row_spacing_m   planting row spacing. Dense strands are laid at the smallest whole
#                 multiple of it that is >= 4 px, the rows in between are interpolated
#                 (paper sec. 5.2.2, "interpolating it into a high-resolution mask").
# plant_spacing_m distance of two plant instances along a row (null: no plants).
# coverage_radius_m  radius of a plant's coverage area; Vitality(x, y) is the mean of the
#                 vitality map over it (sec. 5.3).
# stages          growth-stage intervals of the vitality v in [0, 1]: [v_low, v_high, stage]
#                 (sec. 5.3, fig. 7; e.g. corn: v in (0, 0.3) stage 1, (0.3, 1) stage 2).
# stage_height_m  plant height per stage (the procedural model scales to it).
# model           procedural plant model id (farm_pipeline.plants).
# vitality        false for harvested land and bare soil (no vitality map, fig. 4).
version: 1
template_pixel_size_m: 0.5
crops:
  soybean:
    template: soybean.png
    row_spacing_m: 0.76
    plant_spacing_m: 0.15
    coverage_radius_m: 0.3
    stages: [[0.0, 0.35, 1], [0.35, 0.7, 2], [0.7, 1.0, 3]]
    stage_height_m: {1: 0.25, 2: 0.6, 3: 0.9}
    model: soybean_v1
    vitality: true
  wheat:
    template: wheat.png
    row_spacing_m: 0.25
    plant_spacing_m: 0.25
    coverage_radius_m: 0.15
    stages: [[0.0, 0.4, 1], [0.4, 1.0, 2]]
    stage_height_m: {1: 0.4, 2: 0.9}
    model: wheat_v1
    vitality: true
  corn:
    template: corn.png
    row_spacing_m: 0.76
    plant_spacing_m: 0.2
    coverage_radius_m: 0.35
    stages: [[0.0, 0.3, 1], [0.3, 1.0, 2]]
    stage_height_m: {1: 0.8, 2: 2.4}
    model: corn_v1
    vitality: true
  sugarcane:
    template: sugarcane.png
    row_spacing_m: 1.5
    plant_spacing_m: 0.5
    coverage_radius_m: 0.6
    stages: [[0.0, 0.4, 1], [0.4, 1.0, 2]]
    stage_height_m: {1: 1.5, 2: 3.5}
    model: sugarcane_v1
    vitality: true
  harvested:
    template: harvested.png
    row_spacing_m: 3.0
    plant_spacing_m: null
    coverage_radius_m: 0.5
    stages: []
    stage_height_m: {}
    model: stubble_v1
    vitality: false
  bare_soil:
    template: bare_soil.png
    row_spacing_m: 2.5
    plant_spacing_m: null
    coverage_radius_m: 0.5
    stages: []
    stage_height_m: {}
    model: null
    vitality: false
