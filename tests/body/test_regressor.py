"""volcap.body.regressor: the learned joint offsets, their frames, and that they help.

Ground truth: library poses rendered on a body shape the offsets were not fitted on
(height x0.92, thickness x1.25); the fits are scored with and without the regressor.
"""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from volcap.body.frame import pose_from_fields
from volcap.body.regressor import JOINT_OFFSETS_M, length_scale, regress_joints
from volcap.body.skeleton import JOINTS, BodyDims, Pose, forward_kinematics, rest_offsets, rest_pose, \
    rotation_about
from volcap.cli import main as volcap
from volcap.export.body_motion import body_dims

EXTREMITIES = {"head_top", "hand_l", "hand_r", "foot_l", "foot_r"}


def _bent_pose(root=(0.1, -0.2, 0.9)):
    pose = rest_pose(np.array(root, float), rotation_about([0, 0, 1], 0.7))
    rots = pose.rotations.copy()
    rots[JOINTS.index("knee_l")] = rotation_about([1, 0, 0], -0.6)
    rots[JOINTS.index("ankle_l")] = rotation_about([1, 0, 0], 0.9)
    rots[JOINTS.index("elbow_r")] = rotation_about([0, 1, 0], 0.8)
    rots[JOINTS.index("chest")] = rotation_about([1, 0, 0], 0.3)
    return Pose(pose.root_m, rots)


def test_no_offsets_gives_the_fitted_joints():
    pose, dims = _bent_pose(), BodyDims()
    pos, _ = forward_kinematics(pose, rest_offsets(dims))
    np.testing.assert_array_equal(regress_joints(pose, dims, {}), pos)


def test_offsets_turn_with_their_bone_and_scale_with_the_body():
    pose, dims = _bent_pose(), BodyDims()
    base = regress_joints(pose, dims)
    # a rigid turn of the whole body turns every regressed joint with it
    R = rotation_about([0.3, -0.2, 1.0], 1.1)
    turned = Pose(R @ pose.root_m, pose.rotations.copy())
    turned.rotations[0] = R @ pose.rotations[0]
    np.testing.assert_allclose(regress_joints(turned, dims), base @ R.T, atol=1e-12)
    # the knee's offset lies in the thigh's frame: bending the knee moves it with the thigh only
    pos, W = forward_kinematics(pose, rest_offsets(dims))
    k = JOINTS.index("knee_l")
    np.testing.assert_allclose(base[k] - pos[k], W[k] @ np.asarray(JOINT_OFFSETS_M["knee_l"]), atol=1e-12)
    # a body 1.2x the size moves its joints 1.2x as far
    big = replace(dims, **{f: getattr(dims, f) * 1.2 for f in ("spine", "thigh", "shin")})
    assert length_scale(big) == pytest.approx(1.2)
    pos_b, W_b = forward_kinematics(pose, rest_offsets(big))
    np.testing.assert_allclose(regress_joints(pose, big)[k] - pos_b[k],
                               1.2 * W_b[k] @ np.asarray(JOINT_OFFSETS_M["knee_l"]), atol=1e-12)


def test_table_is_symmetric_and_leaves_extremities():
    assert not EXTREMITIES & set(JOINT_OFFSETS_M)
    assert set(JOINT_OFFSETS_M) == set(JOINTS) - EXTREMITIES
    for n, d in JOINT_OFFSETS_M.items():
        if n.endswith("_l"):
            r = JOINT_OFFSETS_M[n[:-1] + "r"]
            assert (d[0], d[1], d[2]) == (-r[0], r[1], r[2])
        elif not n.endswith("_r"):
            assert d[0] == 0.0
        assert np.linalg.norm(d) < 0.06   # a few cm: a joint definition, not a pose


@pytest.mark.slow
def test_regressed_joints_are_closer_to_the_truth(tmp_path):
    from synth.frames import iter_library_frames, write_capture
    from volcap.hull.cameras import studio8

    poses = ["t_pose", "a_pose", "walk_l", "squat", "knee_raised_r", "arms_forward"]
    cap = tmp_path / "cap"
    write_capture(cap, iter_library_frames(poses), rig=studio8(), height_scale=0.92,
                  thickness_scale=1.25, progress=False)
    out = tmp_path / "RESULT.json"
    assert volcap(["estimate", str(cap), "--joints", "body", "--out", str(out), "--quiet"]) == 0
    doc = json.loads(out.read_text())
    dims = body_dims(doc)
    err = {"fitted": [], "regressed": []}
    for rec in doc["frames"]:
        truth = json.loads((cap / "gt" / f"{rec['frame']:06d}.json").read_text())["joints"]
        pose = pose_from_fields(rec)
        fitted, _ = forward_kinematics(pose, rest_offsets(dims))
        for kind, pos in (("fitted", fitted), ("regressed", regress_joints(pose, dims))):
            err[kind] += [np.linalg.norm(pos[JOINTS.index(n)] - truth[n]) for n in JOINT_OFFSETS_M]
        for n in JOINT_OFFSETS_M:   # the record's joints are the regressed ones
            assert np.allclose(rec["joints"][n], regress_joints(pose, dims)[JOINTS.index(n)], atol=2e-5)
    fitted, regressed = np.mean(err["fitted"]), np.mean(err["regressed"])
    assert regressed < fitted - 0.005, (fitted, regressed)
