"""Tests of farm_pipeline.segmentation.proposals: classical proposer and SAM mask conversion (paper sec. 4)."""

from functools import partial
from pathlib import Path

import numpy as np
import pytest

from farm_pipeline.segmentation import proposals as segment
from farm_pipeline.core.errors import ConfigError, InputError

DATA = Path(__file__).resolve().parents[4] / "shared" / "data"


def _checker_scene(seed=0, n=4, cell=64):
    """n x n parcels of distinct colour + striped texture, separated by 3 px grey roads."""
    rng = np.random.default_rng(seed)
    h = w = n * cell
    img = np.zeros((h, w, 3), np.float32)
    truth = np.zeros((h, w), np.int32)
    yy, xx = np.mgrid[0:h, 0:w]
    k = 1
    for i in range(n):
        for j in range(n):
            col = rng.uniform(40, 220, 3)
            ang = rng.uniform(0, np.pi)
            stripes = 12 * np.sin(2 * np.pi * (xx * np.cos(ang) + yy * np.sin(ang)) / 5.0)
            sl = (slice(i * cell, (i + 1) * cell), slice(j * cell, (j + 1) * cell))
            img[sl] = col[None, None, :] + stripes[sl][:, :, None]
            truth[sl] = k
            k += 1
    img += rng.normal(0, 5, img.shape)
    for t in range(1, n):
        img[t * cell - 1 : t * cell + 2, :] = 128
        img[:, t * cell - 1 : t * cell + 2] = 128
    return np.clip(img, 0, 255).astype(np.uint8), truth


def _best_iou(gt, lab):
    ng, nl = gt.max() + 1, lab.max() + 1
    C = np.bincount(gt.ravel() * nl + lab.ravel(), minlength=ng * nl).reshape(ng, nl).astype(float)
    iou = C / np.maximum(C.sum(1)[:, None] + C.sum(0)[None, :] - C, 1)
    return iou[1:, 1:].max(axis=1)


def test_propose_regions_follows_parcels():
    img, truth = _checker_scene()
    lab = segment.propose_regions(img, None, 1.0)
    assert lab.dtype == np.int32 and lab.shape == truth.shape
    ids = np.unique(lab)
    assert ids[0] == 1 and ids[-1] == ids.size  # 1..N, no 0
    best = _best_iou(truth, lab)
    # every parcel found as one region, not confetti (roads are separate thin regions)
    assert np.median(best) > 0.85, best
    assert lab.max() < 4 * truth.max()


def test_valid_mask_zero_only_outside_and_deterministic():
    img, _ = _checker_scene(1)
    valid = np.ones(img.shape[:2], bool)
    valid[:, :40] = False
    a = segment.propose_regions(img, valid, 1.0)
    b = segment.propose_regions(img, valid, 1.0)
    assert np.array_equal(a, b)
    assert (a[~valid] == 0).all() and (a[valid] > 0).all()
    all_invalid = segment.propose_regions(img, np.zeros_like(valid), 1.0)
    assert (all_invalid == 0).all()


def test_resolution_independence():
    """Same scene at 0.5 m gives about the same parcels as at 1 m."""
    import cv2

    img, truth = _checker_scene(2, n=3)
    big = cv2.resize(img, (img.shape[1] * 2, img.shape[0] * 2), interpolation=cv2.INTER_LINEAR)
    tbig = cv2.resize(truth, (img.shape[1] * 2, img.shape[0] * 2), interpolation=cv2.INTER_NEAREST)
    lab = segment.propose_regions(big, None, 0.5)
    assert lab.shape == tbig.shape
    assert np.median(_best_iou(tbig, lab)) > 0.85


def test_single_colour_tile_is_one_region():
    img = np.full((96, 128, 3), 90, np.uint8)
    lab = segment.propose_regions(img, None, 0.5)
    assert lab.max() == 1 and (lab == 1).all()


def test_bad_inputs():
    with pytest.raises(InputError):
        segment.propose_regions(np.zeros((10, 10), np.uint8), None, 1.0)
    with pytest.raises(InputError):
        segment.propose_regions(np.zeros((10, 10, 3), np.float32), None, 1.0)
    with pytest.raises(InputError):
        segment.propose_regions(np.zeros((10, 10, 3), np.uint8), None, 0.0)
    with pytest.raises(InputError):
        segment.propose_regions(np.zeros((10, 10, 3), np.uint8), np.ones((5, 5), bool), 1.0)
    with pytest.raises(ConfigError):
        segment.propose_regions(np.zeros((10, 10, 3), np.uint8), None, 1.0, {"no_such": 1})


# ---------------------------------------------------------------- SAM mask conversion


def _rec(mask, iou, stab=0.95):
    return {"segmentation": mask, "area": int(mask.sum()), "predicted_iou": iou, "stability_score": stab}


def test_masks_to_labels_priority_and_fill():
    """Fake SamAutomaticMaskGenerator records (no model): overlap resolution + hole filling."""
    h, w = 40, 60
    big = np.zeros((h, w), bool)
    big[:, :40] = True  # a field
    small = np.zeros((h, w), bool)
    small[10:20, 10:20] = True  # a tree clump inside it, more confident
    dup = np.zeros((h, w), bool)
    dup[:, :39] = True  # near duplicate of `big`, lower IoU -> dropped
    right = np.zeros((h, w), bool)
    right[:, 45:] = True  # leaves a gap (cols 40..44) to fill
    lab = segment.masks_to_labels([_rec(big, 0.9), _rec(small, 0.97), _rec(dup, 0.8), _rec(right, 0.92)], (h, w), min_pixels=16)
    assert (lab > 0).all()
    assert lab.max() == 4  # small, big-minus-small, right, filled gap (40 px wide -> own region)
    assert len(np.unique(lab[10:20, 10:20])) == 1
    assert lab[15, 15] != lab[0, 0]
    assert lab[0, 0] == lab[39, 38]
    gap = np.unique(lab[:, 40:45])
    assert gap.size == 1 and gap[0] not in (lab[0, 0], lab[0, 50])
    # small holes take the nearest label instead of becoming regions
    lab2 = segment.masks_to_labels([_rec(big, 0.9), _rec(right, 0.92)], (h, w), min_pixels=300)
    assert lab2.max() == 2 and (lab2 > 0).all()
    # invalid pixels are 0, and only they
    valid = np.ones((h, w), bool)
    valid[:5] = False
    lab3 = segment.masks_to_labels([_rec(big, 0.9)], (h, w), valid=valid)
    assert (lab3[:5] == 0).all() and (lab3[5:] > 0).all()
    with pytest.raises(InputError):
        segment.masks_to_labels([_rec(np.ones((3, 3), bool), 0.9)], (h, w))


def _tiny_sam():
    """A randomly initialised, tiny SAM (img_size 256, 1 block, 32-d) -- format test only."""
    import torch
    from segment_anything.modeling import ImageEncoderViT, MaskDecoder, PromptEncoder, Sam, TwoWayTransformer

    torch.manual_seed(0)
    d = 32
    return Sam(
        image_encoder=ImageEncoderViT(
            img_size=256, patch_size=16, embed_dim=32, depth=1, num_heads=2, mlp_ratio=2,
            norm_layer=partial(torch.nn.LayerNorm, eps=1e-6), out_chans=d, qkv_bias=True,
            use_rel_pos=True, window_size=4, global_attn_indexes=(0,),
        ),
        prompt_encoder=PromptEncoder(embed_dim=d, image_embedding_size=(16, 16), input_image_size=(256, 256), mask_in_chans=4),
        mask_decoder=MaskDecoder(
            num_multimask_outputs=3,
            transformer=TwoWayTransformer(depth=1, embedding_dim=d, mlp_dim=64, num_heads=2),
            transformer_dim=d, iou_head_depth=2, iou_head_hidden_dim=32,
        ),
        pixel_mean=[123.675, 116.28, 103.53],
        pixel_std=[58.395, 57.12, 57.375],
    ).eval()


def test_sam_regions_with_tiny_random_model_gives_valid_label_image():
    """The SAM code path end to end, with a RANDOMLY INITIALISED tiny model.

    Random weights make meaningless masks: this only checks that SamAutomaticMaskGenerator
    output is converted to a non-overlapping 1..N label image covering the valid pixels.
    """
    img, _ = _checker_scene(3, n=2, cell=48)
    valid = np.ones(img.shape[:2], bool)
    valid[:8] = False
    lab = segment.sam_regions(
        img, None, valid=valid, pixel_size=1.0, points_per_side=4, pred_iou_thresh=-10.0,
        stability_score_thresh=0.0, min_region_m2=4.0, model=_tiny_sam(),
    )
    assert lab.shape == img.shape[:2] and lab.dtype == np.int32
    assert (lab[~valid] == 0).all() and (lab[valid] > 0).all()
    ids = np.unique(lab[valid])
    assert np.array_equal(ids, np.arange(1, ids.size + 1))


def test_sam_bad_checkpoint(tmp_path):
    img = np.zeros((32, 32, 3), np.uint8)
    with pytest.raises(InputError, match="does not exist"):
        segment.sam_regions(img, tmp_path / "missing.pth", "vit_b")
    with pytest.raises(ConfigError, match="model type"):
        segment.sam_regions(img, tmp_path / "missing.pth", "vit_xxl")
    with pytest.raises(ConfigError):
        segment.sam_regions(img, None)
    junk = tmp_path / "junk.pth"
    junk.write_bytes(b"this is not a checkpoint")
    with pytest.raises(InputError, match="junk.pth"):
        segment.sam_regions(img, junk, "vit_b")


def test_sam_wrong_model_type_checkpoint(tmp_path):
    """A checkpoint of another width (tiny SAM) or a non-SAM state dict -> clear InputError."""
    import torch

    ck = tmp_path / "tiny.pth"
    torch.save(_tiny_sam().state_dict(), ck)
    with pytest.raises(InputError, match="does not hold a SAM vit_b"):
        segment.sam_regions(np.zeros((32, 32, 3), np.uint8), ck, "vit_b")
    other = tmp_path / "resnet.pth"
    torch.save({"conv1.weight": torch.zeros(2, 3, 3, 3)}, other)
    with pytest.raises(InputError, match="not a segment-anything SAM checkpoint"):
        segment.sam_regions(np.zeros((32, 32, 3), np.uint8), other, "vit_h")


@pytest.mark.skipif(not (DATA / "agoro_naip_fields").is_dir(), reason="shared data (../shared/data) not present")
def test_naip_regions_follow_field_polygons():
    """Oracle check of the proposer on a real NAIP scene: labelled fields are recovered as regions."""
    import json

    import cv2

    d = DATA / "agoro_naip_fields"
    ann = json.loads((d / "annotations_subset.json").read_text())
    stem = "43.7839925305993--92.4227786633144"
    rgb = cv2.cvtColor(cv2.imread(str(d / f"{stem}.png")), cv2.COLOR_BGR2RGB)[:512, :512]
    gt = np.zeros(rgb.shape[:2], np.int32)
    for i, r in enumerate(ann[stem]["regions"]):
        s = r["shape_attributes"]
        cv2.fillPoly(gt, [np.stack([s["all_points_x"], s["all_points_y"]], 1).astype(np.int32)], i + 1)
    lab = segment.propose_regions(rgb, None, 1.0)
    present = np.bincount(gt.ravel())[1:] > 2000  # polygons mostly inside the crop
    best = _best_iou(gt, lab)[present[: gt.max()]]
    assert np.median(best) > 0.7, np.round(best, 2)
