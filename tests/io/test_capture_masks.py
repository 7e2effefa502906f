"""Capture masks: 0/1 files read as binary, soft masks and missing frame directories named."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
from PIL import Image

from volcap.hull.cameras import studio8
from volcap.io.capture import CaptureWriter, open_capture

W, H = 40, 30


@pytest.fixture
def capture(tmp_path):
    rig = studio8(W, H)
    rng = np.random.default_rng(3)
    masks = [rng.random((H, W)) < 0.3 for _ in rig]
    with CaptureWriter(tmp_path / "c", rig) as w:
        w.write_masks(0, masks)
        w.write_masks(1, masks)
    return tmp_path / "c", masks


def test_0_1_mask_files_read_like_0_255(capture):
    root, masks = capture
    frame1 = root / "frames" / "000001"
    for cam, m in zip(open_capture(root).rig, masks):   # re-export every camera as 0/1
        Image.fromarray(m.astype(np.uint8), "L").save(frame1 / f"{cam.name}.mask.png")
    cap = open_capture(root)
    for a, b, m in zip(cap.masks(0), cap.masks(1), masks):
        assert np.array_equal(a, m) and np.array_equal(b, m) and m.any()


def test_soft_mask_in_a_capture_is_named(capture):
    root, masks = capture
    bad = root / "frames" / "000000" / "cam3.mask.png"
    Image.fromarray(np.where(masks[3], 250, 3).astype(np.uint8), "L").save(bad)
    with pytest.raises(ValueError, match=rf"{bad}: not a binary mask: 2 grey values \(3, 250\)"):
        open_capture(root).masks(0)


@pytest.mark.parametrize("source", ["auto", "mask", "image"])
def test_missing_frame_directory_is_named(capture, source):
    root, _ = capture
    shutil.rmtree(root / "frames" / "000001")
    cap = open_capture(root)
    with pytest.raises(ValueError, match=r"frames/000001: frame directory missing \(frame 1 is "
                                         r"listed in .*capture\.yaml\)"):
        cap.masks(1, source=source)
    with pytest.raises(ValueError, match="frame directory missing"):
        cap.images(1)
    assert len(cap.masks(0)) == 8
