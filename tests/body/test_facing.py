"""volcap.body.facing: the feet tell a forward-facing fit from a backward one.

Ground truth: a crouching pose of the body model (both knees bent, feet pointing
forward) is voxelised; the frame's polyline joints are its true joints with A/B
names, so both facing hypotheses of :func:`volcap.body.sides.start_poses` start
from the right joint positions and only the facing differs.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from tests.body.test_fit import make_data
from volcap.body.facing import feet_cost, selection_cost
from volcap.body.fit import BodyFitParams, fit_pose
from volcap.body.frame import _prior, best_fit, fit_data
from volcap.body.sides import start_poses
from volcap.body.skeleton import JOINTS, BodyDims, Pose, capsules, forward_kinematics, \
    rest_offsets, rest_pose, rotation_about

J = {n: i for i, n in enumerate(JOINTS)}
_POLYLINE = ("pelvis", "chest", "neck", "head_top", "shoulder", "elbow", "hand", "hip", "knee", "foot")


def crouch() -> Pose:
    """Both thighs forward, knees bent ~70 degrees, feet forward (faces -y turned by 0.3 rad)."""
    p = rest_pose((0.0, 0.0, 0.85), rotation_about((0, 0, 1), 0.3))
    rot = p.rotations.copy()
    for s in "lr":
        rot[J[f"knee_{s}"]] = rotation_about((1, 0, 0), -0.8)
        rot[J[f"ankle_{s}"]] = rotation_about((1, 0, 0), 1.2)
    rot[J["elbow_l"]] = rotation_about((0, 1, 0), -0.5)
    rot[J["elbow_r"]] = rotation_about((0, 1, 0), 0.5)
    return Pose(p.root_m, rot)


def polyline_joints(pos: np.ndarray) -> dict:
    out = {}
    for n in _POLYLINE:
        if n in J:
            out[n] = pos[J[n]]
        else:
            out[f"{n}_a"], out[f"{n}_b"] = pos[J[f"{n}_l"]], pos[J[f"{n}_r"]]
    return out


@pytest.fixture(scope="module")
def fits():
    dims = BodyDims()
    pose = crouch()
    pos, _ = forward_kinematics(pose, rest_offsets(dims))
    data = make_data(pose, dims)
    params = BodyFitParams()
    out = []
    for start, sides, named in start_poses(polyline_joints(pos), data.all_voxels, dims,
                                           swap_arms=False):
        out.append(fit_pose(start, dims, data, sides, params, _prior(named)))
    return dims, pose, pos, data, params, out


def _forward(fit, pose) -> bool:
    """The fit's left axis agrees with the true one."""
    return float(fit.pose.rotations[0][:, 0] @ pose.rotations[0][:, 0]) > 0


def test_both_facings_are_fitted(fits):
    _, pose, _, _, _, out = fits
    assert sorted(_forward(f, pose) for f in out) == [False, True]


def test_feet_term_is_small_for_the_forward_fit_and_large_for_the_backward(fits):
    dims, pose, _, data, _, out = fits
    cost = {_forward(f, pose): feet_cost(f.positions, dims.radii(), data.all_voxels, dims.foot)
            for f in out}
    assert cost[True] < 2e-4  # (1.4 cm)^2: the toes are inside the fitted feet
    assert cost[False] > 3 * cost[True]


def test_selection_faces_forward_and_finds_the_feet(fits):
    dims, pose, pos, data, params, out = fits
    best = best_fit(out, data.all_voxels, dims, params)
    assert _forward(best, pose)
    for n in ("foot_l", "foot_r", "knee_l", "knee_r"):
        assert np.linalg.norm(best.positions[J[n]] - pos[J[n]]) < 0.05, n


def test_true_pose_explains_its_own_feet():
    dims = BodyDims()
    pose = crouch()
    pos, _ = forward_kinematics(pose, rest_offsets(dims))
    data = make_data(pose, dims)
    assert feet_cost(pos, dims.radii(), data.all_voxels, dims.foot) < 1e-5
    # the same joints with the feet turned back to front leave the toes uncovered
    back = pos.copy()
    for s in "lr":
        back[J[f"foot_{s}"]] = 2 * pos[J[f"ankle_{s}"]] - pos[J[f"foot_{s}"]]
    assert feet_cost(back, dims.radii(), data.all_voxels, dims.foot) > 1e-4


def test_selection_cost_adds_the_weighted_feet_term():
    assert selection_cost(1.0, 0.5, 2.0) == 2.0
    assert selection_cost(1.0, 0.5, 0.0) == 1.0


def test_a_tracked_backward_start_is_rechecked_and_turned(fits):
    dims, pose, pos, data, params, out = fits
    # a backward fit that leaves the toes out: from the start without the hinge-plane
    # twist (with it, this clean crouch's backward fit tucks its toes into the shins,
    # feet term 2.8e-4 m^2; on train/ hulls 88 % of backward fits stay above the recheck)
    start, sides, named = next((p, s, n) for p, s, n in start_poses(
        polyline_joints(pos), data.all_voxels, dims, swap_arms=False, min_bend_deg=180.0)
        if p.rotations[0][:, 0] @ pose.rotations[0][:, 0] < 0)
    backward = fit_pose(start, dims, data, sides, params, _prior(named))
    # this clean crouch's tracked refit of it keeps 7.5e-4 m^2 of feet unexplained, just
    # under the threshold measured on train/ hulls: the test's threshold is below it
    params = replace(params, feet_recheck_m2=4e-4)
    assert feet_cost(backward.positions, dims.radii(), data.all_voxels,
                     dims.foot) > params.feet_recheck_m2
    fit, n = fit_data(data, polyline_joints(pos), dims, params, start=backward.pose,
                      hypotheses=False)
    assert n > 1 and _forward(fit, pose)
    # without the feet term the tracked start is trusted as it is
    fit0, n0 = fit_data(data, polyline_joints(pos), dims, replace(params, w_feet=0.0),
                        start=backward.pose, hypotheses=False)
    assert n0 == 1 and not _forward(fit0, pose)


def test_a_restart_goes_on_where_the_fit_stopped():
    dims = BodyDims()
    pose = crouch()
    pos, _ = forward_kinematics(pose, rest_offsets(dims))
    data = make_data(pose, dims)
    joints = polyline_joints(pos)
    # start far off (the joints shifted 5 cm), so the first fit stops short
    joints = {n: p + np.array([0.05, -0.03, 0.02]) for n, p in joints.items()}
    once, _ = fit_data(data, joints, dims, BodyFitParams(restarts=0, iterations=4))
    again, _ = fit_data(data, joints, dims, BodyFitParams(restarts=2, iterations=4))
    assert again.cost < once.cost


def _feet_cost_numpy(positions, radii, voxels, reach_m, min_voxels=5):
    """The feet term in numpy, as written before it was compiled (the reference)."""
    a, b = capsules(positions, radii)
    seg = np.array([J["ankle_l"], J["foot_l"], J["ankle_r"], J["foot_r"]]) - 1
    a, b, r = a[seg], b[seg], radii[1:][seg]
    total = 0.0
    for side in "lr":
        near = np.linalg.norm(voxels - positions[J[f"ankle_{side}"]], axis=1) < reach_m
        if int(near.sum()) < min_voxels:
            continue
        x = voxels[near]
        ab = b - a
        t = np.clip(np.einsum("nsk,sk->ns", x[:, None] - a[None], ab)
                    / np.maximum(np.einsum("sk,sk->s", ab, ab), 1e-12), 0.0, 1.0)
        d = np.linalg.norm(x[:, None] - (a[None] + t[..., None] * ab[None]), axis=2) - r
        total += float(np.mean(np.maximum(d, 0.0).min(axis=1) ** 2))
    return total


def test_feet_cost_equals_the_numpy_reference(fits):
    dims, _, pos, data, _, _ = fits
    rng = np.random.default_rng(4)
    for k in range(6):
        p = pos + rng.normal(0, 0.04, pos.shape) * k
        ref = _feet_cost_numpy(p, dims.radii(), data.all_voxels, dims.foot)
        assert feet_cost(p, dims.radii(), data.all_voxels, dims.foot) == pytest.approx(ref, rel=1e-12)
    assert ref > 0
    far = pos + np.array([5.0, 0.0, 0.0])  # no voxel about the ankles: nothing to explain
    assert feet_cost(far, dims.radii(), data.all_voxels, dims.foot) == 0.0
