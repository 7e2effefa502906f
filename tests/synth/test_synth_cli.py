"""``synth`` command line: captures written by ``synth render`` read back with volcap."""

from __future__ import annotations

import numpy as np
import pytest

from synth.body import PART_NAMES, load_body
from synth.frames import GT_VERSION
from synth.cli import main
from synth.groundtruth import voxelize
from synth.mask_noise import add_mask_noise, noise_for_level
from synth.poses import load_library
from synth.skinning import JOINT_BONES, pose_body
from volcap.io.capture import open_capture
from volcap.hull.cameras import studio8

BVH = "synth/motion/131_01.bvh"


def iou(a, b):
    return np.count_nonzero(a & b) / max(np.count_nonzero(a | b), 1)


@pytest.fixture(scope="module")
def two_poses(tmp_path_factory):
    out = tmp_path_factory.mktemp("cap") / "two"
    rc = main(["render", str(out), "--pose", "t_pose,hands_clasped", "--images", "--no-progress"])
    assert rc == 0
    return out


def test_render_two_poses_is_a_readable_capture(two_poses):
    cap = open_capture(two_poses)
    assert cap.frames == [0, 1]
    assert cap.rig.names == studio8().names
    assert cap.source == "synth"
    lib = load_library()
    body = load_body()
    for frame, name in enumerate(["t_pose", "hands_clasped"]):
        gt = cap.gt(frame)
        assert gt["pose"] == name and gt["declared_topology"] == lib[name].topology
        # the ground-truth class comes from the carved hull labelled by the true parts
        assert gt["topology"] == {"t_pose": "ARM*2+BODY+HEAD+LEG*2/c0",
                                  "hands_clasped": "ARM_C+BODY+HEAD+LEG*2/c1"}[name]
        assert gt["body"] == {"height_scale": 1.0, "thickness_scale": 1.0}
        assert gt["source"] == {"kind": "library", "pose": name}
        posed = pose_body(body, lib[name].rotations)
        assert set(gt["joints"]) == set(JOINT_BONES)
        for j, xyz in posed.joints().items():
            np.testing.assert_allclose(gt["joints"][j], xyz, atol=1e-9)
        vol, parts, names = cap.gt_volume(frame)
        ref, ref_parts = voxelize(posed.vertices, posed.faces, posed.vertex_part)
        assert vol.equals(ref) and np.array_equal(parts, ref_parts)
        assert names == list(PART_NAMES)
        masks = cap.masks(frame, source="mask")
        assert len(masks) == 8 and all(m.any() for m in masks)
        # the colour images with their background plates give the same silhouettes
        for from_image, mask in zip(cap.masks(frame, source="image"), masks):
            assert iou(from_image, mask) >= 0.98
    # the two poses are not the same frame twice
    m0, m1 = cap.masks(0, source="mask"), cap.masks(1, source="mask")
    assert all(np.count_nonzero(a ^ b) > 1000 for a, b in zip(m0, m1))


def test_rendered_masks_match_a_direct_render(two_poses):
    from synth.render import Renderer

    cap = open_capture(two_poses)
    posed = pose_body(load_body(), load_library()["hands_clasped"].rotations)
    with Renderer(cap.rig) as r:
        direct = r.masks(posed.vertices, posed.faces)
    for a, b in zip(cap.masks(1, source="mask"), direct):
        assert np.array_equal(a, b)


def test_random_frames_are_reproducible(tmp_path):
    a, b, c = tmp_path / "a", tmp_path / "b", tmp_path / "c"
    assert main(["render", str(a), "--random", "2", "--seed", "7", "--no-progress"]) == 0
    assert main(["render", str(b), "--random", "2", "--seed", "7", "--no-progress"]) == 0
    assert main(["render", str(c), "--random", "1", "--seed", "8", "--no-progress"]) == 0
    ca, cb, cc = open_capture(a), open_capture(b), open_capture(c)
    assert ca.frames == [0, 1]
    for f in (0, 1):
        assert ca.gt(f) == cb.gt(f)
        assert ca.gt(f)["declared_topology"] is None and "/c" in ca.gt(f)["topology"]
        assert ca.gt(f)["source"] == {"kind": "random", "seed": 7, "index": f}
    assert ca.gt(0)["joints"] != cc.gt(0)["joints"]


def test_bvh_frames_keep_frame_numbers_and_root_motion(tmp_path):
    from synth.bvh import read_bvh
    from synth.retarget import retarget

    out = tmp_path / "bvh"
    assert main(["render", str(out), "--bvh", BVH, "--frames", "0:40:20", "--no-progress"]) == 0
    cap = open_capture(out)
    assert cap.frames == [0, 20]
    # frame numbers are the BVH's, so the capture runs at the BVH's rate (what tracking
    # needs to know how far apart the frames are)
    assert cap.fps == pytest.approx(1.0 / read_bvh(BVH).frame_time)
    from synth.frames import clip_center_offset

    body, motion = load_body(), read_bvh(BVH)
    offset = clip_center_offset(motion, body)
    # the clip is shifted as a whole so its root path is centred in the studio
    xy = np.array([retarget(motion, body, k, floor="none")[1][:2] for k in range(0, motion.n_frames, 10)])
    np.testing.assert_allclose((xy.min(0) + xy.max(0)) / 2 + offset[:2], 0, atol=1e-9)
    assert np.abs(offset[:2]).max() > 0.1  # 131_01 is not recorded about our studio centre
    for f in cap.frames:
        gt = cap.gt(f)
        assert gt["declared_topology"] is None and "/c" in gt["topology"] and gt["source"]["kind"] == "bvh" and gt["source"]["frame"] == f
        result = retarget(motion, body, f)
        posed = pose_body(body, result[0], root_translation=np.asarray(result[1]) + offset,
                          root_rotation=result[2] if len(result) > 2 else None)
        np.testing.assert_allclose(gt["joints"]["pelvis"], posed.joints()["pelvis"], atol=1e-9)
        assert all(m.any() for m in cap.masks(f))


def test_library_poses_have_no_frame_rate(tmp_path):
    out = tmp_path / "poses"
    assert main(["render", str(out), "--pose", "t_pose,a_pose", "--no-progress"]) == 0
    assert open_capture(out).fps is None


def test_height_scale_reaches_the_ground_truth(tmp_path):
    out = tmp_path / "tall"
    assert main(["render", str(out), "--pose", "t_pose", "--height-scale", "1.1", "--no-progress"]) == 0
    gt = open_capture(out).gt(0)
    assert gt["body"]["height_scale"] == 1.1
    default = pose_body(load_body(), load_library()["t_pose"].rotations).joints()["head_top"][2]
    assert gt["joints"]["head_top"][2] == pytest.approx(1.1 * default, rel=0.03)


@pytest.mark.parametrize("argv, message", [
    (["--pose", "t_pos"], "unknown pose 't_pos' (close: t_pose"),
    (["--pose", "t_pose", "--frames", "0:3"], "--frames only applies to --bvh"),
    (["--random", "0"], "--random"),
    (["--pose", "t_pose", "--rig", "nowhere.yaml"], "--rig"),
    (["--bvh", "nowhere.bvh"], "--bvh"),
    (["--pose", "t_pose", "--height-scale", "-1"], "--height-scale"),
    (["--pose", "t_pose", "--mask-noise", "-1"], "--mask-noise: expected a level >= 0"),
])
def test_user_errors_are_one_line(tmp_path, capsys, argv, message):
    rc = main(["render", str(tmp_path / "x")] + argv)
    err = capsys.readouterr().err.strip()
    assert rc == 2
    assert message in err and len(err.splitlines()) == 1
    assert not (tmp_path / "x").exists()


def test_poses_lists_the_library(capsys):
    assert main(["poses"]) == 0
    out = capsys.readouterr().out
    lib = load_library()
    for name, pose in lib.items():
        line = next(ln for ln in out.splitlines() if ln.split()[:1] == [name])
        assert pose.topology in line
    assert f"({len(lib)} poses" in out


def test_preview_writes_a_labelled_montage(tmp_path, capsys):
    from PIL import Image

    out = tmp_path / "m.png"
    assert main(["preview", "t_pose", "--out", str(out)]) == 0
    img = np.asarray(Image.open(out).convert("RGB"))
    # 2 rows x 4 views of 1024x768 at half size, plus gaps and a title line
    assert img.shape[1] == 4 * 512 + 3 * 4 and img.shape[0] == 24 + 2 * 384 + 4
    tile = img[24:24 + 384, :512]
    assert (tile == 255).all(-1).sum() > 1000        # the white silhouette
    assert ((tile[..., 0] > 200) & (tile[..., 2] < 50)).any()  # the yellow camera label
    assert main(["preview", "nope", "--out", str(out)]) == 2
    assert "unknown pose 'nope'" in capsys.readouterr().err


def test_render_mask_noise_is_the_library_noise_on_the_clean_masks(two_poses, tmp_path):
    out = tmp_path / "noisy"
    assert main(["render", str(out), "--pose", "t_pose", "--mask-noise", "--noise-seed", "3",
                 "--no-progress"]) == 0
    clean_cap, cap = open_capture(two_poses), open_capture(out)
    gt = cap.gt(0)
    assert gt["gt_version"] == GT_VERSION == 3 and clean_cap.gt(0)["mask_noise"] is None
    assert gt["mask_noise"]["seed"] == 3 and gt["mask_noise"]["level"] == 1.0
    assert gt["mask_noise"]["speckle_fraction"] == pytest.approx(0.002)
    posed = pose_body(load_body(), load_library()["t_pose"].rotations)
    clean = clean_cap.masks(0, source="mask")
    want = add_mask_noise(clean, cap.rig, noise_for_level(1), seed=3, frame=0,
                          skin_vertices=posed.vertices)
    for got, w, c in zip(cap.masks(0, source="mask"), want, clean):
        np.testing.assert_array_equal(got, w)
        # speckle over the whole image (~1,570 px) and a 1 px boundary on a ~25k px body
        assert (got != c).any() and iou(got, c) > 0.75
    assert gt["joints"] == clean_cap.gt(0)["joints"]   # ground truth stays clean
