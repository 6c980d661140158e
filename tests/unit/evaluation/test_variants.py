"""Table 2 rows as configurations of the tile assets (farm_pipeline.evaluation.variants, issue 15)."""

import numpy as np
import pytest
from affine import Affine

from farm_pipeline.core.context import TileContext
from farm_pipeline.core.croptable import load_crop_table
from farm_pipeline.core.errors import ConfigError
from farm_pipeline.evaluation import variants as va
from farm_pipeline.evaluation.baseline import baseline_crop_instances


def test_rows_and_their_run_config():
    assert list(va.ROWS) == ["baseline", "baseline_fair", "ours_paper", "ours", "no_crop_layout", "no_vitality",
                             "no_trees"]
    assert va.ROWS["ours"].run_config() == {} and va.ROWS["ours"].changed_assets() == []
    assert va.ROWS["ours_paper"].run_config() == {"ops": {"vitality_map": {"config": {"vitality_method":
                                                                                       "decolorize"}}}}
    assert va.ROWS["no_crop_layout"].changed_assets() == ["strands"]
    assert va.ROWS["no_vitality"].changed_assets() == ["crop_instances"]
    assert va.ROWS["no_trees"].changed_assets() == ["tree_points"]
    assert va.ROWS["baseline"].changed_assets() == ["crop_instances", "tree_points"]
    # the fair baseline differs from the baseline only in the vitality its plants get
    b, f = va.ROWS["baseline"], va.ROWS["baseline_fair"]
    assert b.model_copy(update={"vitality": "field_mean", "label": f.label}) == f
    with pytest.raises(ConfigError, match="unknown Table 2 row"):
        va.check_rows(["ours", "bogus"])
    assert va.check_rows(["ours", "baseline"]) == ["baseline", "ours"]


def test_field_mean_vitality_and_the_fair_baseline():
    ids = np.zeros((40, 40), np.int32)
    ids[:, :20], ids[:, 20:] = 1, 2
    v = np.where(ids == 1, 0.2, 0.9).astype(np.float32)
    v[0, 0] = np.nan
    m = va.field_mean_vitality(v, ids)
    assert m == pytest.approx({1: 0.2, 2: 0.9}, abs=1e-6)
    table = load_crop_table()
    tr = Affine(1.0, 0, 0.0, 0, -1.0, 40.0)
    fair = baseline_crop_instances(ids, 1.0, tr, {1: "corn", 2: "corn"}, table, field_vitality=m)
    for f, val in m.items():
        assert np.allclose(fair.loc[fair["field_id"] == f, "vitality"], val)
    plain = baseline_crop_instances(ids, 1.0, tr, {1: "corn", 2: "corn"}, table)
    assert plain["vitality"].std() > 0.2  # the paper's baseline: U(0, 1) per plant
    # positions are the same draw: only the vitality differs
    assert np.allclose(plain[["x", "y"]].to_numpy(), fair[["x", "y"]].to_numpy())
    with pytest.raises(ConfigError, match="not a Table 2 configuration"):
        va.variant_crop_instances("rows", "random", TileContext(key="t", transform=tr, pixel_size=1.0), layout=None,
                                  field_ids=ids, field_crop={}, crop_table=table, vitality=v)
