"""volcap.body._fit_kernel: the compiled fit computes what the readable numpy reference does.

The reference is :func:`volcap.body.fit.residuals` (residual vector and Jacobian in
numpy); the kernel never forms them and sums J^T J through per-group 6 x 6 sums
instead. Ground truth: the reference's J^T r, J^T J and r.r at random poses about a
voxelised body whose voxels carry the labels of the parts they belong to.
"""

from __future__ import annotations

import numpy as np
import pytest

from tests.body.test_fit import PART_LABEL, SIDES, J, make_data, perturbed, true_pose
from volcap.body.data import FrameData, frame_data
from volcap.body.fit import BodyFitParams, _confidence, _normal_equations, fit_pose, residuals
from volcap.body.skeleton import BONE_NAMES, BodyDims, capsules, forward_kinematics, rest_offsets

LABELS = ("UNLABELED", "BODY", "HEAD", "ARM_A", "ARM_B", "LEG_A", "LEG_B", "BODY_LEGS")


def labelled(data: FrameData, pose, dims) -> FrameData:
    """``data`` with every voxel labelled by its nearest bone's part (every 7th left
    UNLABELED, every 11th BODY_LEGS), so each label allows a different set of bones."""
    pos, _ = forward_kinematics(pose, rest_offsets(dims))
    a, b = capsules(pos, dims.radii())
    x = data.voxels
    ab = b - a
    t = np.clip(np.einsum("nsk,sk->ns", x[:, None] - a[None], ab) / np.einsum("sk,sk->s", ab, ab),
                0, 1)
    d = np.linalg.norm(x[:, None] - (a[None] + t[..., None] * ab[None]), axis=2)
    lab = np.array([LABELS.index(PART_LABEL[BONE_NAMES[s + 1]]) for s in np.argmin(d, axis=1)])
    lab[::7] = 0
    lab[::11] = LABELS.index("BODY_LEGS")
    skl = np.array([LABELS.index(data.labels[c]) for c in data.skel_label])
    return FrameData(data.voxels, lab, data.skel, skl, LABELS, data.inside_m, data.origin,
                     data.pitch, data.all_voxels)


@pytest.fixture(scope="module")
def scene():
    dims = BodyDims()
    pose = true_pose()
    return dims, pose, labelled(make_data(pose, dims), pose, dims)


PRIOR = {J["hand_l"]: np.array([0.5, 0.1, 1.2]), J["knee_r"]: np.array([0.0, -0.1, 0.5]),
         J["chest"]: np.array([0.1, -0.2, 1.4])}


@pytest.mark.parametrize("seed", [11, 12, 13, 14])
def test_cost_gradient_and_normal_matrix_equal_the_reference(scene, seed):
    dims, pose, data = scene
    p = BodyFitParams()
    at = perturbed(pose, seed=seed, angle=0.4, shift=0.08)
    av, ak = data.allowed(SIDES)
    r, Jm, _ = residuals(at, rest_offsets(dims), dims.radii(), data, av, ak, p, PRIOR,
                         sections=dims.sections())
    cost, A, g = _normal_equations(at, dims, data, SIDES, p, PRIOR)
    assert cost == pytest.approx(float(r @ r), rel=1e-6)
    assert np.allclose(g, Jm.T @ r, rtol=1e-6, atol=1e-9 * np.abs(Jm.T @ r).max())
    ref = Jm.T @ Jm
    assert np.allclose(A, ref, rtol=1e-6, atol=1e-9 * np.abs(ref).max())


def test_fit_and_confidence_equal_the_reference(scene):
    dims, pose, data = scene
    p = BodyFitParams(iterations=6)
    start = perturbed(pose, seed=5)
    a = fit_pose(start, dims, data, SIDES, p, PRIOR, compiled=False)
    b = fit_pose(start, dims, data, SIDES, p, PRIOR)
    assert b.cost == pytest.approx(a.cost, rel=1e-6) and a.iterations == b.iterations
    assert np.allclose(a.positions, b.positions, atol=1e-6)
    # the data part of the cost, without the prior's
    assert b.data_ss == pytest.approx(a.data_ss, rel=1e-6) and 0 < b.data_ss < b.cost
    _, ak = data.allowed(SIDES)
    ref = _confidence(b.positions, dims.radii(), data, ak, dims)
    assert np.array_equal(b.confidence, ref)
    assert b.evaluations >= b.iterations + 1


class _Vol:
    def __init__(self, occ):
        self.occupancy, self.pitch, self.origin = occ, 0.02, np.zeros(3)


class _Skel:
    def __init__(self, occ, owner):
        self.volume, self.owner = _Vol(occ), owner
        self.sqdist = occ.astype(np.int32)


class _Graph:
    def __init__(self, nodes):
        self._n = nodes

    def nodes(self, data=False):
        return list(self._n.items())


def test_frame_data_labels_each_voxel_by_its_owning_branch():
    occ = np.zeros((4, 4, 4), bool)
    occ[1:3, 1:3, 1:3] = True
    owner = np.full(occ.shape, -1, np.int32)
    owner[1, 1:3, 1:3] = 4   # ARM_A
    owner[2, 1, 1:3] = 7     # LEG_B
    owner[2, 2, 1] = 9       # a branch without a label
    # owner[2, 2, 2] stays -1: a voxel no branch owns
    graph = _Graph({4: {"points_m": np.zeros((2, 3))}, 7: {"points_m": np.ones((3, 3))},
                    9: {"points_m": np.ones((1, 3))}})
    d = frame_data(_Skel(occ, owner), graph, {4: "ARM_A", 7: "LEG_B"}, n_voxels=100)
    got = {tuple(np.rint(v / 0.02).astype(int)): d.labels[c] for v, c in zip(d.voxels, d.voxel_label)}
    assert len(got) == 8
    assert all(got[(1, j, k)] == "ARM_A" for j in (1, 2) for k in (1, 2))
    assert got[(2, 1, 1)] == got[(2, 1, 2)] == "LEG_B"
    assert got[(2, 2, 1)] == got[(2, 2, 2)] == "UNLABELED"
    assert len(d.skel) == 5  # the unlabelled branch's point is not an axis attractor


def test_frame_data_grid_arrays_are_the_volumes():
    rng = np.random.default_rng(2)
    occ = rng.random((5, 7, 6)) < 0.4
    skel = _Skel(occ, np.full(occ.shape, -1, np.int32))
    skel.sqdist = rng.integers(0, 30, occ.shape).astype(np.int32) * occ
    skel.volume.origin = np.array([0.3, -0.1, 0.05])
    d = frame_data(skel, _Graph({}), {}, n_voxels=1000)
    assert np.array_equal(d.all_voxels, skel.volume.origin + np.argwhere(occ) * 0.02)
    assert np.array_equal(d.inside_m, np.sqrt(skel.sqdist.astype(float)) * 0.02)


@pytest.mark.parametrize("compiled", [True, False])
def test_restarts_keep_refitting_while_the_cost_drops(scene, compiled):
    # the kernel's restart loop against the same loop over single fits
    dims, pose, data = scene
    p = BodyFitParams(iterations=3)
    start = perturbed(pose, seed=6)
    ref = fit_pose(start, dims, data, SIDES, p, PRIOR, compiled=compiled)
    runs = 1
    for _ in range(3):
        again = fit_pose(ref.pose, dims, data, SIDES, p, PRIOR, compiled=compiled)
        if again.cost >= ref.cost:
            break
        ref, runs = again, runs + 1
    assert runs > 1  # the test needs a restart that helps
    fit = fit_pose(start, dims, data, SIDES, p, PRIOR, compiled=compiled, restarts=3)
    assert fit.cost == ref.cost and fit.iterations == ref.iterations
    assert np.array_equal(fit.positions, ref.positions)
    assert np.array_equal(fit.pose.rotations, ref.pose.rotations)
    assert np.array_equal(fit.confidence, ref.confidence)
