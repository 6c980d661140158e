"""Every stage's parameters in one typed model: the ``params:`` section of a region YAML.

.. code-block:: yaml

    params:
      segmentation: {superpixel_m: 6}      # SegmentParams
      layers: {linear_max_width_m: 20}     # LayerParams (layer_masks, field_polygons, tree_regions, tree_points)
      water: {ndwi_threshold: 0.3}         # WaterParams (the water layer of layer_masks)
      water_bodies: {shore_percentile: 10} # WaterBodyParams
      buildings: {min_contrast: 15}        # BuildingParams (the built-up layer of layer_masks)
      farmsteads: {roof_pitch_deg: 30}     # FarmsteadParams (the farmsteads asset)
      fields: {boundary_range_m: 9}        # FieldPLMParams (nested: strands, deform, dense, orientation)
      trees: {crown_radius_m: 2.5}         # TreeParams
      roads: {ray_length_m: 60}            # RoadParams
      grass: {projection_intensity: 0.4}   # GrassParams
      terrain: {max_error_m: 0.1}          # TerrainParams
      scene: {texture_max_px: 2048}        # SceneParams
      render: {supersample: 3}             # RenderParams
      evaluation: {row_tolerance_deg: 15}  # FidelityParams

Each section is the stage's own parameter model (:class:`~farm_pipeline.core.params_base.ParamsModel`,
frozen, unknown keys refused), so a misspelt section or key fails when the region is
loaded, with the file and ``params.<section>.<key>`` named.  The Dagster run-config
classes are generated from the same models (:func:`assets.common.run_config`): each
default has one source.  Priority in an asset: user edits > run-config values that
differ from the default > region ``params`` > the model's defaults.

The stages whose knobs are function keywords (terrain, scene, render, evaluation) get a
small model here whose defaults are read from the function's signature.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from farm_pipeline.evaluation.metrics import fidelity_metrics
from farm_pipeline.fields.layout import FieldPLMParams
from farm_pipeline.environment.ground import GrassParams
from farm_pipeline.segmentation.layers import LayerParams
from farm_pipeline.core.params_base import ParamsModel, signature_default
from farm_pipeline.scene.render import render_topdown
from farm_pipeline.environment.roads import RoadParams
from farm_pipeline.io.tiles3d import region_tileset_files
from farm_pipeline.scene.build import build_tile_scene
from farm_pipeline.segmentation.proposals import SegmentParams
from farm_pipeline.segmentation.water import WaterParams
from farm_pipeline.environment.water import WaterBodyParams
from farm_pipeline.segmentation.buildings import BuildingParams
from farm_pipeline.environment.farmsteads import FarmsteadParams
from farm_pipeline.scene.terrain import terrain_mesh
from farm_pipeline.environment.trees import TreeParams

__all__ = ["StageParams", "TerrainParams", "SceneParams", "RenderParams", "TilesetParams", "FidelityParams"]


class TerrainParams(ParamsModel):
    """Terrain heightfield (:func:`farm_pipeline.scene.terrain.terrain_mesh`)."""

    section = "terrain"

    grid_step_m: float = Field(1.0, gt=0, description="lattice spacing of the terrain heightfield (m, rounded to "
                                                      "a power-of-two split of the tile)")
    max_error_m: float = Field(signature_default(terrain_mesh, "max_error_m"), gt=0,
                               description="maximum vertical error of the simplified mesh (m)")


class SceneParams(ParamsModel):
    """Tile glTF (:func:`farm_pipeline.scene.build.build_tile_scene`)."""

    section = "scene"

    texture_max_px: int = Field(signature_default(build_tile_scene, "texture_max_px"), ge=16,
                                description="longest side of the ground colour texture")
    max_instances_per_node: int = Field(signature_default(build_tile_scene, "max_instances_per_node"), ge=1,
                                        description="instances of one model per glTF node")
    cell_m: float = Field(signature_default(build_tile_scene, "cell_m"), gt=0,
                          description="side of the spatial instance cells (m), one streamed content each")
    max_cell_instances: int = Field(signature_default(build_tile_scene, "max_cell_instances"), ge=1,
                                    description="a cell holding more instances is split into quadrants "
                                                "(keeps each content under 4 MB)")


class RenderParams(ParamsModel):
    """Top-down render (:func:`farm_pipeline.scene.render.render_topdown`)."""

    section = "render"

    supersample: int = Field(signature_default(render_topdown, "supersample"), ge=1, le=4,
                             description="supersampling factor (1-4)")
    impostors: bool = Field(signature_default(render_topdown, "impostors"),
                            description="draw crops as top-down impostors of their models (fast, exact from above)")


_HEIGHTS = signature_default(region_tileset_files, "height_range")


class TilesetParams(ParamsModel):
    """Region 3D Tiles tileset (:func:`farm_pipeline.io.tiles3d.region_tileset_files`; heights of tiles without a measured range); run config only (the
    asset spans every region)."""

    section = "tileset"

    min_height_m: float = Field(_HEIGHTS[0], description="lowest elevation in the bounding volumes")
    max_height_m: float = Field(_HEIGHTS[1], description="highest elevation in the bounding volumes")


class FidelityParams(ParamsModel):
    """Evaluation settings (:func:`farm_pipeline.evaluation.metrics.fidelity_metrics`); LPIPS needs both weight
    files on local disk (nothing is downloaded)."""

    section = "evaluation"

    lpips_net: Literal["", "alex", "vgg"] = Field("alex", description="'alex' or 'vgg' ('': $FARM_LPIPS_NET)")
    lpips_backbone_weights: str = Field("", description="torchvision alexnet/vgg16 state dict (.pth); "
                                                        "empty: $FARM_LPIPS_BACKBONE or LPIPS unavailable")
    lpips_linear_weights: str = Field("", description="LPIPS v0.1 linear layers (.pth); "
                                                      "empty: $FARM_LPIPS_LINEAR or LPIPS unavailable")
    row_tolerance_deg: float = Field(signature_default(fidelity_metrics, "row_tolerance_deg"), gt=0, le=90,
                                     description="row directions within this agree")
    row_min_coherence: float = Field(signature_default(fidelity_metrics, "row_min_coherence"), ge=0, le=1,
                                     description="structure-tensor coherence for 'visible rows'")
    row_min_support: float = Field(signature_default(fidelity_metrics, "row_min_support"), ge=0, le=1,
                                   description="share of the field locally oriented along its direction")


class StageParams(BaseModel):
    """The region YAML's ``params:``: one section per stage, each its stage's parameter model."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    segmentation: SegmentParams = Field(default_factory=SegmentParams)
    layers: LayerParams = Field(default_factory=LayerParams)
    water: WaterParams = Field(default_factory=WaterParams)
    water_bodies: WaterBodyParams = Field(default_factory=WaterBodyParams)
    buildings: BuildingParams = Field(default_factory=BuildingParams)
    farmsteads: FarmsteadParams = Field(default_factory=FarmsteadParams)
    fields: FieldPLMParams = Field(default_factory=FieldPLMParams)
    trees: TreeParams = Field(default_factory=TreeParams)
    roads: RoadParams = Field(default_factory=RoadParams)
    grass: GrassParams = Field(default_factory=GrassParams)
    terrain: TerrainParams = Field(default_factory=TerrainParams)
    scene: SceneParams = Field(default_factory=SceneParams)
    render: RenderParams = Field(default_factory=RenderParams)
    evaluation: FidelityParams = Field(default_factory=FidelityParams)
