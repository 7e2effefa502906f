"""volcap.body.sides: start poses whose bent limbs reach the polyline's hands and feet.

Ground truth: a pose of the body model with both arms raised sideways and the forearms
bent upwards ("hands up": the elbow hinges' plane is vertical, so the upper arms are
twisted about their own axes), voxelised at 2 cm; the frame's polyline joints are its
true joints with A/B names (:func:`tests.body.test_facing.polyline_joints`).
"""

from __future__ import annotations

import numpy as np
import pytest

from tests.body.test_facing import polyline_joints
from tests.body.test_fit import make_data
from tests.fixtures.sides_reference import turn_towards, twist_into_hinge_plane
from volcap.body.fit import BodyFitParams
from volcap.body.frame import fit_data
from volcap.body.sides import _AIM, _AIM_TARGET, _HINGE_BELOW, initial_pose, side_joint_names, \
    start_poses
from volcap.body.skeleton import JOINTS, BodyDims, Pose, clamp_pose, forward_kinematics, \
    rest_offsets, rest_pose, rotation_about

J = {n: i for i, n in enumerate(JOINTS)}
ARM = ("elbow_l", "wrist_l", "hand_l", "elbow_r", "wrist_r", "hand_r")


def hands_up() -> Pose:
    """Upper arms raised ~69 degrees sideways and twisted ~86 degrees, elbows bent ~126
    degrees upwards, hands beside the head (the body turned 0.3 rad about the vertical)."""
    p = rest_pose((0.0, 0.0, 0.95), rotation_about((0, 0, 1), 0.3))
    rot = p.rotations.copy()
    for s, sign in (("l", -1.0), ("r", 1.0)):
        rot[J[f"elbow_{s}"]] = rotation_about((0, 1, 0), sign * 1.2) @ rotation_about((0, 0, 1), -sign * 1.5)
        rot[J[f"wrist_{s}"]] = rotation_about((1, 0, 0), -2.2)
    return Pose(p.root_m, rot)


@pytest.fixture(scope="module")
def scene():
    dims = BodyDims()
    pose = hands_up()
    pos, _ = forward_kinematics(pose, rest_offsets(dims))
    return dims, pose, pos, make_data(pose, dims)


def test_the_pose_is_within_the_limits_and_its_hands_are_up(scene):
    dims, pose, pos, _ = scene
    clamped, _ = forward_kinematics(clamp_pose(pose), rest_offsets(dims))
    np.testing.assert_allclose(clamped, pos, atol=1e-9)
    for s in "lr":
        assert pos[J[f"hand_{s}"]][2] > pos[J[f"elbow_{s}"]][2] + 0.15


def test_the_start_bends_the_elbows_towards_the_polyline_hands(scene):
    dims, pose, pos, data = scene
    joints = polyline_joints(pos)
    # the facing hypothesis whose left axis is the body's
    start, sides, named = next(
        (p, s, n) for p, s, n in start_poses(joints, data.all_voxels, dims)
        if p.rotations[0][:, 0] @ pose.rotations[0][:, 0] > 0)
    got, _ = forward_kinematics(start, rest_offsets(dims))
    err = {n: float(np.linalg.norm(got[J[n]] - pos[J[n]])) for n in ARM}
    # before the hinge-plane twist the forearms bent forwards or stayed straight: hands 30+ cm off
    assert max(err.values()) < 0.03, err


def test_a_nearly_straight_limb_keeps_its_rest_twist():
    dims = BodyDims()
    pose = rest_pose((0.0, 0.0, 0.95))
    rot = pose.rotations.copy()
    rot[J["elbow_l"]] = rotation_about((0, 1, 0), -1.2)  # left arm raised sideways
    pos, _ = forward_kinematics(Pose(pose.root_m, rot), rest_offsets(dims))
    named = side_joint_names(polyline_joints(pos), {"ARM_A": "l", "ARM_B": "r",
                                                    "LEG_A": "l", "LEG_B": "r"})
    # the polyline hand 8 degrees upwards of the straight arm: a bend out of the rest
    # hinge plane (which holds the body's front), too small to say where the plane is
    elbow, hand = pos[J["elbow_l"]], pos[J["hand_l"]]
    lift = rotation_about(np.cross(hand - elbow, (0.0, 0.0, 1.0)), np.radians(8.0))
    named["hand_l"] = elbow + lift @ (hand - elbow)
    start = lambda limit: initial_pose(named, pose.rotations[0], dims, np.zeros((0, 3)),
                                       min_bend_deg=limit)
    never, kept, free = start(180.0), start(15.0), start(0.0)
    np.testing.assert_allclose(kept.rotations[J["elbow_l"]], never.rotations[J["elbow_l"]],
                               atol=1e-12)
    # without the limit the 8 degrees turn the upper arm about its axis (by up to its
    # twist limit) so that the elbow bends upwards
    turned = never.rotations[J["elbow_l"]].T @ free.rotations[J["elbow_l"]]
    assert np.degrees(np.arccos(np.clip((np.trace(turned) - 1) / 2, -1, 1))) > 45.0


@pytest.mark.parametrize("params", [BodyFitParams(), BodyFitParams(iterations=5, restarts=0,
                                                                    arm_hypotheses=True)])
def test_the_fit_keeps_hands_up_arms_on_their_sides(scene, params):
    """From the old starts a short fit (5 iterations, the arm-swapped starts too) chose the
    arm-swapped fit, both arms folded across the head (hands 0.6 m off): the right-sided
    start had not reached the arms, as on the train/ frames of docs/joints.md."""
    dims, pose, pos, data = scene
    fit, _ = fit_data(data, polyline_joints(pos), dims, params)
    assert fit.sides["ARM_A"] == "l" and fit.sides["ARM_B"] == "r"
    for n in ARM:
        assert np.linalg.norm(fit.positions[J[n]] - pos[J[n]]) < 0.05, n


def _aimed_numpy(named, root_m, root_rotation, dims, min_bend_deg):
    """:func:`initial_pose`'s bones aimed through its numpy steps (``turn_towards``,
    ``twist_into_hinge_plane`` of tests/fixtures/sides_reference.py) instead of the compiled loop: the reference."""
    off = rest_offsets(dims)
    pose = rest_pose(root_m, root_rotation)
    for name in _AIM:
        tgt = named.get(_AIM_TARGET.get(name, name))
        if tgt is None:
            continue
        j = J[name]
        pose = turn_towards(pose, j, tgt, off)
        if j in _HINGE_BELOW:
            lower = JOINTS[_HINGE_BELOW[j].joint]
            distal = named.get(_AIM_TARGET.get(lower, lower))
            if distal is not None:
                pose = twist_into_hinge_plane(pose, j, distal, off, min_bend_deg)
    return pose


@pytest.mark.parametrize("seed", range(6))
def test_compiled_start_pose_equals_the_numpy_steps(seed):
    rng = np.random.default_rng(seed)
    dims = BodyDims()
    pos = forward_kinematics(rest_pose((0.0, 0.0, 1.0)), rest_offsets(dims))[0]
    named = {n: pos[J[n]] + rng.normal(0, 0.12, 3) for n in
             ("chest", "neck", "head_top", "knee_l", "foot_l", "knee_r", "foot_r", "elbow_l",
              "hand_l", "elbow_r", "hand_r")}
    for n in rng.choice(sorted(named), size=seed, replace=False):
        del named[n]  # limbs and joints the polyline does not show
    R = rotation_about((0, 0, 1), float(rng.uniform(-3, 3)))
    for bend in (0.0, 15.0, 60.0):
        got = initial_pose(named, R, dims, pos, min_bend_deg=bend)
        ref = _aimed_numpy(named, got.root_m, R, dims, bend)
        assert np.allclose(got.rotations, ref.rotations, rtol=0, atol=1e-12)
