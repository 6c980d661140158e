# The crop registry (farm_pipeline.core.croptable): built-in crop templates, crop parameters of
# the field PLM (paper sec. 5.1-5.3), plant model families and synthetic-imagery colours.
# Every stage reads this table (a region config's `crops:` overrides or adds crops).
#
# template        square RGB patch (PNG) of this folder, cut by scripts/make_templates.py
#                 from the procedural farm generator (redistributable); its ground pixel
#                 size is template_pixel_size_m. null: no built-in template (a region
#                 declares its own window).
# row_spacing_m   planting row spacing. Dense strands are laid at the smallest whole
#                 multiple of it that is >= 4 px, the rows in between are interpolated
#                 (paper sec. 5.2.2, "interpolating it into a high-resolution mask").
# plant_spacing_m distance of two plant instances along a row (null: no plants).
# coverage_radius_m  radius of a plant's coverage area; Vitality(x, y) is the mean of the
#                 vitality map over it (sec. 5.3).
# stages          growth-stage intervals of the vitality v in [0, 1]: [v_low, v_high, stage]
#                 (sec. 5.3, fig. 7; e.g. corn: v in (0, 0.3) stage 1, (0.3, 1) stage 2).
# stage_height_m  plant height per stage (the procedural model scales to it).
# model           procedural plant model family (farm_pipeline.scene.plants.MODEL_FAMILIES), drawn
#                 at this crop's stages; null: no plant model. A crop without stages gets
#                 one model stage over all vitalities (stubble).
# ripe_stage      stage number of the crop's ripe / senescent plant models (golden wheat,
#                 brown soybean, dry corn: yellowed / browned, drooping leaves, seed heads).
#                 Not a vitality interval: the appearance fit (fields/appearance.py) draws a
#                 field at this stage where the ripe models explain its colour better than
#                 the growing ones; its height is in stage_height_m. null / absent: none.
# residue         true: the plants are crop residue (stubble rows of harvested land), placed
#                 along the rows at plant_spacing_m but no living canopy (template matching's
#                 green test and the vitality fit treat the crop as without plants).
# vitality        false for harvested land and bare soil (no vitality map, fig. 4).
# synth           look of the crop in the synthetic farm generator (farm_pipeline.synth.farm):
#                 visible row spacing range (m), canopy cover range, healthy / weak canopy
#                 and soil colours (RGB), NIR range, row contrast. Crops without it are
#                 not generated.
version: 1
template_pixel_size_m: 0.5
crops:
  soybean:
    template: soybean.png
    row_spacing_m: 0.76
    plant_spacing_m: 0.15
    coverage_radius_m: 0.3
    stages: [[0.0, 0.35, 1], [0.35, 0.7, 2], [0.7, 1.0, 3]]
    stage_height_m: {1: 0.25, 2: 0.6, 3: 0.9, 4: 0.8}
    model: soybean_v1
    ripe_stage: 4
    vitality: true
    synth: {spacing: [1.5, 2.2], cover: [0.45, 0.65], healthy: [60, 110, 44], weak: [128, 134, 72], soil: [128, 106, 84], nir: [130, 230], contrast: 1.0}
  wheat:
    template: wheat.png
    row_spacing_m: 0.25
    plant_spacing_m: 0.25
    coverage_radius_m: 0.15
    stages: [[0.0, 0.4, 1], [0.4, 1.0, 2]]
    stage_height_m: {1: 0.4, 2: 0.9, 3: 0.85}
    model: wheat_v1
    ripe_stage: 3
    vitality: true
    synth: {spacing: [2.0, 3.0], cover: [0.6, 0.75], healthy: [128, 140, 72], weak: [184, 166, 104], soil: [112, 98, 78], nir: [100, 170], contrast: 0.7}
  corn:
    template: corn.png
    row_spacing_m: 0.76
    plant_spacing_m: 0.2
    coverage_radius_m: 0.35
    stages: [[0.0, 0.3, 1], [0.3, 1.0, 2]]
    stage_height_m: {1: 0.8, 2: 2.4, 3: 2.3}
    model: corn_v1
    ripe_stage: 3
    vitality: true
    synth: {spacing: [2.0, 3.0], cover: [0.5, 0.7], healthy: [42, 80, 34], weak: [110, 118, 62], soil: [118, 98, 78], nir: [120, 220], contrast: 1.0}
  sugarcane:
    template: sugarcane.png
    row_spacing_m: 1.5
    plant_spacing_m: 0.5
    coverage_radius_m: 0.6
    stages: [[0.0, 0.4, 1], [0.4, 1.0, 2]]
    stage_height_m: {1: 1.5, 2: 3.5}
    model: sugarcane_v1
    vitality: true
    synth: {spacing: [2.5, 3.5], cover: [0.55, 0.72], healthy: [62, 104, 66], weak: [132, 134, 88], soil: [116, 100, 84], nir: [125, 225], contrast: 0.95}
  harvested:
    template: harvested.png
    row_spacing_m: 3.0
    plant_spacing_m: 0.5         # stubble clumps along the rows of the last pass (issue 21)
    coverage_radius_m: 0.5
    stages: []
    stage_height_m: {}
    model: stubble_v1
    residue: true
    vitality: false
    synth: {spacing: [3.0, 6.0], cover: [0.5, 0.5], healthy: [190, 166, 122], weak: [170, 150, 110], soil: [140, 120, 96], nir: [115, 135], contrast: 0.5}
  bare_soil:
    template: bare_soil.png
    row_spacing_m: 2.5
    plant_spacing_m: null
    coverage_radius_m: 0.5
    stages: []
    stage_height_m: {}
    model: null
    vitality: false
    synth: {spacing: [2.0, 3.5], cover: [0.5, 0.5], healthy: [140, 118, 94], weak: [118, 100, 82], soil: [140, 118, 94], nir: [70, 90], contrast: 0.25}
  cotton:                      # sec. 7's example; a region declares its own template window
    template: null
    row_spacing_m: 0.96
    plant_spacing_m: 0.1
    coverage_radius_m: 0.3
    stages: [[0.0, 0.5, 1], [0.5, 1.0, 2]]   # stage 1 boll-opening, stage 2 budding
    stage_height_m: {1: 0.9, 2: 1.2}
    model: cotton_v1
    vitality: true
