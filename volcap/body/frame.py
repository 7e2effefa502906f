"""One frame's body estimate: hypotheses, fit, and its RESULT.json fields.

The frame's labelled skeleton (paper 2.3.2c) and polyline joints (2.4) give the
start poses (:func:`volcap.body.sides.start_poses`); each is fitted
(:func:`volcap.body.fit.fit_pose`) and the lowest cost wins. A tracked frame
(:mod:`volcap.body.tracking`) adds the start predicted from the previous frames.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from volcap.body.data import FrameData, frame_data
from volcap.body.facing import feet_cost, selection_cost
from volcap.body.fit import BodyFitParams, FitResult, fit_pose
from volcap.body.sides import PRIOR_JOINTS, limb_sides, side_joint_names, start_poses
from volcap.body.skeleton import BONE_NAMES, JOINTS, PARENT, BodyDims, Pose

__all__ = ["fit_frame", "fit_data", "best_fit", "body_fields", "interior_angles"]

_J = {n: i for i, n in enumerate(JOINTS)}
#: Joint -> (one neighbour, other neighbour) whose interior angle is reported.
_ANGLES = {
    "hip_l": ("pelvis", "knee_l"), "knee_l": ("hip_l", "ankle_l"), "ankle_l": ("knee_l", "foot_l"),
    "hip_r": ("pelvis", "knee_r"), "knee_r": ("hip_r", "ankle_r"), "ankle_r": ("knee_r", "foot_r"),
    "chest": ("pelvis", "neck"), "neck": ("chest", "head_top"),
    "shoulder_l": ("chest", "elbow_l"), "elbow_l": ("shoulder_l", "wrist_l"),
    "wrist_l": ("elbow_l", "hand_l"),
    "shoulder_r": ("chest", "elbow_r"), "elbow_r": ("shoulder_r", "wrist_r"),
    "wrist_r": ("elbow_r", "hand_r"),
}


def _prior(named: dict) -> dict:
    return {_J[n]: np.asarray(p, float) for n, p in named.items() if n in PRIOR_JOINTS}


def fit_frame(skeleton, graph, labels: dict, joints: dict, dims: BodyDims,
              params: BodyFitParams | None = None, *, start: Pose | None = None,
              hypotheses: bool = True) -> tuple[FitResult, int]:
    """Fit the body to one frame; the best of its hypotheses.

    Parameters
    ----------
    skeleton, graph, labels
        The frame's :class:`volcap.skeleton.skeletonize.Skeleton`, branch graph and
        branch labels (id -> Table 1 label).
    joints : dict
        The paper's polyline joints (``_a``/``_b`` names), metres.
    dims : BodyDims
    params : BodyFitParams, optional
    start : Pose, optional
        A predicted start (tracking); its limbs' sides come from its root frame.
    hypotheses : bool
        Also fit the facing hypotheses from the polyline joints (always when no
        ``start``; with a ``start`` also when its fit's feet term exceeds
        ``params.feet_recheck_m2``).

    Returns
    -------
    fit : FitResult
        The fit of lowest selection cost (:func:`best_fit`).
    n_fits : int
        How many starts were fitted.
    """
    params = params or BodyFitParams()
    data = frame_data(skeleton, graph, labels, n_voxels=params.n_voxels,
                      n_skeleton=params.n_skeleton)
    return fit_data(data, joints, dims, params, start=start, hypotheses=hypotheses)


def _fit_restarted(start: Pose, dims, data, sides, params: BodyFitParams, prior) -> FitResult:
    # Levenberg-Marquardt stalls with its damping grown in a narrow valley; a restart
    # from where it stopped (fresh damping) often goes on, and which facing wins
    # depends on both facings' fits having converged
    fit = fit_pose(start, dims, data, sides, params, prior)
    for _ in range(params.restarts):
        again = fit_pose(fit.pose, dims, data, sides, params, prior)
        if again.cost >= fit.cost:
            break
        fit = again
    return fit


def fit_data(data: FrameData, joints: dict, dims: BodyDims, params: BodyFitParams, *,
             start: Pose | None = None, hypotheses: bool = True) -> tuple[FitResult, int]:
    """:func:`fit_frame` on the frame's fit arrays (:func:`volcap.body.data.frame_data`)."""
    fits = []
    if start is not None:
        sides = limb_sides(joints, start.rotations[0])
        named = side_joint_names(joints, sides)
        fits.append(_fit_restarted(start, dims, data, sides, params, _prior(named)))
    if start is not None and not hypotheses and params.w_feet > 0:
        # a tracked fit carries its facing along; feet it cannot explain say it may be
        # the wrong one, so the frame's own hypotheses compete with it
        hypotheses = feet_cost(fits[0].positions, dims.radii(), data.all_voxels,
                               dims.foot) > params.feet_recheck_m2
    if hypotheses or start is None:
        for pose, sides, named in start_poses(joints, data.all_voxels, dims,
                                              swap_arms=params.arm_hypotheses):
            fits.append(_fit_restarted(pose, dims, data, sides, params, _prior(named)))
    n = len(fits)
    if params.resolve_sides:
        # a fit may turn the root away from its start's facing; its limbs' labels then
        # belong to the other sides: refit once with the sides of the fitted root frame
        for f in sorted(fits, key=lambda f: f.cost)[:2]:
            sides = limb_sides(joints, f.pose.rotations[0])
            if sides != f.sides:
                named = side_joint_names(joints, sides)
                fits.append(fit_pose(f.pose, dims, data, sides, params, _prior(named)))
                n += 1
    return best_fit(fits, data.all_voxels, dims, params), n


def best_fit(fits: list[FitResult], voxels: np.ndarray, dims: BodyDims,
             params: BodyFitParams) -> FitResult:
    """The fit of lowest selection cost: its own cost plus the feet term.

    The feet term (:func:`volcap.body.facing.feet_cost`, weight
    ``params.w_feet``) scores every hull voxel about the fitted ankles, which is
    what tells a forward-facing fit from a backward one (section 2.4 extension).

    Parameters
    ----------
    fits : list of FitResult
        The frame's fitted hypotheses (at least one).
    voxels : ndarray (n, 3)
        All hull voxel centres, metres.
    dims : BodyDims
    params : BodyFitParams
    """
    if params.w_feet <= 0 or len(fits) == 1:
        return min(fits, key=lambda f: f.cost)
    radii = dims.radii()
    return min(fits, key=lambda f: selection_cost(
        f.cost, feet_cost(f.positions, radii, voxels, dims.foot), params.w_feet))


def interior_angles(positions: np.ndarray) -> dict[str, float]:
    """Interior angle (degrees, 180 = straight) at every inner joint of the body."""
    out = {}
    for j, (a, b) in _ANGLES.items():
        u = positions[_J[a]] - positions[_J[j]]
        v = positions[_J[b]] - positions[_J[j]]
        nu, nv = np.linalg.norm(u), np.linalg.norm(v)
        if nu > 1e-9 and nv > 1e-9:
            out[j] = float(np.degrees(np.arccos(np.clip(u @ v / (nu * nv), -1, 1))))
    return out


def body_fields(fit: FitResult) -> dict:
    """The RESULT.json frame fields of a body fit (docs/formats.md, "body mode").

    ``joints`` (20 names, metres), ``angles`` (degrees), ``confidence`` (0-1 per
    joint), ``residual_m`` (RMS of the data residuals), ``sides`` (A/B label ->
    l/r), and ``pose``: ``root_m`` and ``rotations``, bone name -> quaternion
    ``[w, x, y, z]`` of that bone's rotation in its parent bone's frame (``root``:
    the body frame in the world; rest offsets from the ``body`` record).
    """
    q = Rotation.from_matrix(fit.pose.rotations).as_quat()  # x, y, z, w
    wxyz = np.concatenate([q[:, 3:], q[:, :3]], axis=1)
    rots = {"root": np.round(wxyz[0], 6).tolist()}
    for j in range(1, len(JOINTS)):
        rots[BONE_NAMES[j]] = np.round(wxyz[j], 6).tolist()
    return {
        "joints": {n: [round(float(v), 5) for v in fit.positions[i]] for i, n in enumerate(JOINTS)},
        "angles": {n: round(a, 2) for n, a in interior_angles(fit.positions).items()},
        "confidence": {n: float(fit.confidence[i]) for i, n in enumerate(JOINTS)},
        "residual_m": round(float(fit.rms_m), 5),
        "sides": dict(fit.sides),
        "pose": {"root_m": [round(float(v), 5) for v in fit.pose.root_m], "rotations": rots,
                 "parents": {n: (JOINTS[PARENT[i]] if PARENT[i] >= 0 else None)
                             for i, n in enumerate(JOINTS)}},
    }
