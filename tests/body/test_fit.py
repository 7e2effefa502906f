"""volcap.body.fit: the Levenberg-Marquardt body fit, on volumes made from the body model itself.

Ground truth: a pose of the body model is voxelised (its capsules at 2 cm), the fit
starts from a perturbed pose and must find the true joints again.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from volcap.body.data import FrameData, allowed_bones
from volcap.body.fit import _DOFS, N_PARAMS, BodyFitParams, _step, fit_pose, residuals
from volcap.body.skeleton import (
    BONE_NAMES,
    JOINTS,
    BodyDims,
    Pose,
    capsules,
    forward_kinematics,
    rest_offsets,
    rest_pose,
    rotation_about,
)

J = {n: i for i, n in enumerate(JOINTS)}
SIDES = {"ARM_A": "l", "ARM_B": "r", "LEG_A": "l", "LEG_B": "r"}
PART_LABEL = {**{b: "BODY" for b in ("pelvis_l", "pelvis_r", "spine", "clavicle_l", "clavicle_r")},
              "neck": "HEAD", "head": "HEAD",
              **{f"{b}_l": "ARM_A" for b in ("upper_arm", "forearm", "hand")},
              **{f"{b}_r": "ARM_B" for b in ("upper_arm", "forearm", "hand")},
              **{f"{b}_l": "LEG_A" for b in ("thigh", "shin", "foot")},
              **{f"{b}_r": "LEG_B" for b in ("thigh", "shin", "foot")}}


def true_pose() -> Pose:
    p = rest_pose((0.1, -0.2, 0.95), rotation_about((0, 0, 1), 0.4))
    rot = p.rotations.copy()
    rot[J["elbow_l"]] = rotation_about((0, 1, 0), -1.2)     # left arm raised sideways
    rot[J["wrist_l"]] = rotation_about((-1, 0, 0), 1.0)     # elbow bent ~57 degrees
    rot[J["elbow_r"]] = rotation_about((1, 0, 0), -0.6)     # right arm forward
    rot[J["knee_l"]] = rotation_about((1, 0, 0), -0.7)      # left thigh forward
    rot[J["ankle_l"]] = rotation_about((1, 0, 0), 0.9)      # left knee bent
    return Pose(p.root_m, rot)


def make_data(pose: Pose, dims: BodyDims, pitch=0.02, seed=0) -> FrameData:
    off, radii = rest_offsets(dims), dims.radii()
    pos, _ = forward_kinematics(pose, off)
    a, b = capsules(pos, radii)
    lo, hi = pos.min(0) - 0.25, pos.max(0) + 0.25
    origin = np.floor(lo / pitch) * pitch
    shape = tuple(np.ceil((hi - origin) / pitch).astype(int) + 1)
    grid = origin + np.stack(np.meshgrid(*[np.arange(n) for n in shape], indexing="ij"), -1) * pitch
    x = grid.reshape(-1, 3)
    occ = np.zeros(len(x), bool)
    for s in range(len(a)):
        ab = b[s] - a[s]
        t = np.clip((x - a[s]) @ ab / max(ab @ ab, 1e-12), 0, 1)
        occ |= np.linalg.norm(x - (a[s] + t[:, None] * ab), axis=1) <= radii[s + 1]
    occ = occ.reshape(shape)
    inside = ndimage.distance_transform_edt(occ) * pitch
    centres = grid[occ]
    rng = np.random.default_rng(seed)
    vox = centres[rng.choice(len(centres), 300, replace=False)]
    labels = ("UNLABELED", "BODY", "HEAD", "ARM_A", "ARM_B", "LEG_A", "LEG_B")
    skel, sl = [], []
    for s in range(len(a)):
        lab = PART_LABEL[BONE_NAMES[s + 1]]
        for t in np.linspace(0.1, 0.9, 5):
            skel.append(a[s] + t * (b[s] - a[s]))
            sl.append(labels.index(lab))
    return FrameData(vox, np.zeros(len(vox), np.int64), np.array(skel), np.array(sl), labels,
                     inside, origin, pitch, centres)


def perturbed(pose: Pose, seed=1, angle=0.25, shift=0.05) -> Pose:
    rng = np.random.default_rng(seed)
    d = np.zeros(N_PARAMS)
    d[:3] = rng.normal(0, shift / np.sqrt(3), 3)
    d[3:] = rng.normal(0, angle / np.sqrt(3), N_PARAMS - 3)
    return _step(pose, d)


def joint_errors(fit_pos, pose, dims):
    pos, _ = forward_kinematics(pose, rest_offsets(dims))
    return np.linalg.norm(fit_pos - pos, axis=1)


@pytest.fixture(scope="module")
def scene():
    dims = BodyDims()
    pose = true_pose()
    return dims, pose, make_data(pose, dims)


def test_fit_recovers_a_voxelised_pose(scene):
    dims, pose, data = scene
    start = perturbed(pose)
    e0 = joint_errors(forward_kinematics(start, rest_offsets(dims))[0], pose, dims)
    fit = fit_pose(start, dims, data, SIDES, BodyFitParams(iterations=30))
    e = joint_errors(fit.positions, pose, dims)
    assert e0.mean() > 0.05  # the start is really off
    assert e.mean() < 0.02 and e.max() < 0.05, dict(zip(JOINTS, np.round(e, 3)))
    assert fit.rms_m < 0.01
    assert fit.confidence.min() > 0.5


def test_kernel_equals_the_numpy_reference(scene):
    dims, pose, data = scene
    start = perturbed(pose, seed=2)
    p = BodyFitParams(iterations=6)
    a = fit_pose(start, dims, data, SIDES, p, compiled=False)
    b = fit_pose(start, dims, data, SIDES, p, compiled=True)
    assert b.cost == pytest.approx(a.cost, rel=1e-6) and a.iterations == b.iterations
    assert np.allclose(a.positions, b.positions, atol=1e-6)


def test_analytic_jacobian_matches_finite_differences(scene):
    dims, pose, data = scene
    start = perturbed(pose, seed=3)
    off, radii = rest_offsets(dims), dims.radii()
    av, ak = data.allowed(SIDES)
    p = BodyFitParams(w_inside=0.0)  # the inside term is piecewise constant on the grid
    prior = {J["hand_l"]: np.zeros(3), J["foot_r"]: np.ones(3)}
    sec = dims.sections()  # the trunk's flat section included
    r, Jm, _ = residuals(start, off, radii, data, av, ak, p, prior, sections=sec)
    h = 1e-6
    # root shift and turns, a hip, a knee, the spine's bend and twist, a shoulder
    for k in (0, 4, 5, 6, 9, 18, 20, 30):
        d = np.zeros(N_PARAMS)
        d[k] = h
        # the same update as a step, without the limits (the start is inside them)
        rot = start.rotations.copy()
        rot[0] = rotation_about(d[3:6], np.linalg.norm(d[3:6])) @ rot[0]
        for (j, ax), v in zip(_DOFS, d[6:]):
            if v:
                e = np.zeros(3)
                e[ax] = v
                rot[j] = rot[j] @ rotation_about(e, v)
        r2, _, _ = residuals(Pose(start.root_m + d[:3], rot), off, radii, data, av, ak, p, prior,
                             jacobian=False, sections=sec)
        assert np.allclose((r2 - r) / h, Jm[:, k], atol=1e-4)


def test_labels_restrict_the_bones():
    a = allowed_bones("ARM_A", SIDES)
    names = {BONE_NAMES[s + 1] for s in np.flatnonzero(a)}
    assert names == {"clavicle_l", "upper_arm_l", "forearm_l", "hand_l"}
    both = {BONE_NAMES[s + 1] for s in np.flatnonzero(allowed_bones("BODY_LEGS", SIDES))}
    assert {"thigh_l", "thigh_r", "spine", "foot_r"} <= both and "hand_l" not in both
    assert allowed_bones("UNLABELED", SIDES).all()
    swapped = {**SIDES, "ARM_A": "r"}
    assert {BONE_NAMES[s + 1] for s in np.flatnonzero(allowed_bones("ARM_A", swapped))} == \
        {"clavicle_r", "upper_arm_r", "forearm_r", "hand_r"}
