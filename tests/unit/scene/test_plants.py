"""Procedural crop and tree models: budgets, Fig. 7 growth behaviour, determinism, model choice."""

from __future__ import annotations

import numpy as np
import pytest

from farm_pipeline.scene import plants
from farm_pipeline.core.croptable import builtin_crop_table
from farm_pipeline.core.errors import ConfigError, InputError
from farm_pipeline.scene.plants import (
    TREE_SHAPES,
    assign_crop_models,
    assign_tree_models,
    get_model,
    model_ids,
)


@pytest.mark.parametrize("mid", model_ids())
def test_every_model_is_low_poly_valid_and_standing_on_the_ground(mid):
    m = get_model(mid)
    assert 30 <= m.triangle_count <= 600, m.triangle_count
    assert m.positions.dtype == np.float32 and m.colors.dtype == np.uint8 and m.indices.dtype == np.uint32
    assert np.isfinite(m.positions).all()
    assert np.allclose(np.linalg.norm(m.normals, axis=1), 1.0, atol=1e-4)
    lo, hi = m.bounds()
    assert -0.02 <= lo[1] <= 0.05  # base on the ground (y up)
    assert hi[1] == pytest.approx(m.nominal_height, rel=0.25)
    assert int(m.indices.max()) < len(m.positions)
    assert not m.positions.flags.writeable  # shared, read-only


def test_required_crops_and_stages_exist():
    ids = set(model_ids("crop"))
    for need in ("corn_stage1_v0", "corn_stage2_v0", "wheat_stage1_v0", "soybean_stage1_v0",
                 "sugarcane_stage1_v0", "cotton_stage1_v0", "cotton_stage2_v0", "harvested_stage1_v0"):
        assert need in ids
    assert len(TREE_SHAPES) >= 3 and len(model_ids("tree")) >= 6
    assert get_model("corn_stage1").model_id == "corn_stage1_v1"  # alias of the middle bin


def test_corn_size_and_leaf_count_grow_with_vitality_fig7():
    seq = [get_model(f"corn_stage{s}_v{b}") for s in (1, 2) for b in range(plants.VITALITY_BINS)]
    leaves = [m.leaf_count for m in seq]
    heights = [m.nominal_height for m in seq]
    assert leaves == sorted(leaves) and leaves[0] < leaves[-1]
    assert all(b > a for a, b in zip(heights, heights[1:]))
    # stage 2 (v in (0.3, 1)) is a tall plant with many leaves, stage 1 a seedling
    assert seq[3].nominal_height > 2 * seq[2].nominal_height
    assert seq[3].leaf_count > seq[2].leaf_count


def test_cotton_boll_opening_has_white_bolls_and_budding_does_not():
    def white_share(m):
        c = m.colors[:, :3].astype(float)
        return float(((c > 200).all(axis=1)).mean())

    assert white_share(get_model("cotton_stage1_v1")) > 0.05
    assert white_share(get_model("cotton_stage2_v1")) == 0.0


def test_tree_shapes_differ_and_sizes_scale():
    conifer = get_model("tree_conifer_large")
    rnd = get_model("tree_round_large")
    # a conifer is widest low down, a round crown near the top
    def width_in(m, lo, hi):
        p = m.positions
        y = p[:, 1] / m.nominal_height
        sel = (y >= lo) & (y <= hi)
        return float(np.hypot(p[sel][:, 0], p[sel][:, 2]).max()) if sel.any() else 0.0

    assert width_in(conifer, 0.0, 0.45) > 1.5 * width_in(conifer, 0.75, 1.0)
    assert width_in(rnd, 0.45, 0.8) > 3 * width_in(rnd, 0.0, 0.2)
    assert get_model("tree_round_small").nominal_height < rnd.nominal_height


def test_models_are_deterministic_across_cache_clears():
    a = get_model("soybean_stage1_v2")
    pa, ca = a.positions.copy(), a.colors.copy()
    get_model.cache_clear()
    b = get_model("soybean_stage1_v2")
    assert b is not a
    assert np.array_equal(pa, b.positions) and np.array_equal(ca, b.colors)
    assert get_model("soybean_stage1_v2") is b  # cached


def test_assign_crop_models_thresholds_and_overrides():
    codes, ids = assign_crop_models(["corn", "corn", "corn", "bare_soil", "wheat"], [0.05, 0.29, 0.31, 0.5, 0.9])
    got = [ids[c] if c >= 0 else None for c in codes]
    assert got == ["corn_stage1_v0", "corn_stage1_v2", "corn_stage2_v0", None, "wheat_stage2_v2"]
    # an explicit stage wins over the vitality interval
    codes, ids = assign_crop_models(["corn"], [0.9], stage=[1])
    assert ids[codes[0]] == "corn_stage1_v2"
    with pytest.raises(InputError, match="unknown crop"):
        assign_crop_models(["rice"], [0.5])
    with pytest.raises(ConfigError):
        get_model("corn_stage9_v0")
    with pytest.raises(ConfigError):
        get_model("tree_blob_small")
    assert set(builtin_crop_table()["corn"].model_stages[0][1:]) == {0.0, 0.3}


def test_assign_tree_models_species_and_size():
    codes, ids = assign_tree_models([5.0, 20.0, 8.0], ["Scots pine", "oak", None], np.array([0, 0, 1]))
    got = [ids[c] for c in codes]
    assert got[0] == "tree_conifer_small"
    assert got[1] == "tree_spreading_large"
    assert got[2].endswith("_small")
