"""Anatomical joints from the fitted body: a learned joint regressor.

The body model's capsules are fitted to the hull, so each bone's axis runs through
the middle of its segment's volume. A person's joint centres do not: the spine lies
behind the middle of the trunk, the hip joints above and behind the middle of the
thighs' tops, the base of the neck above the top of the trunk's volume. Read off the
fitted skeleton as it is, the trunk's joints come out 2-5 cm in front of and below
the rig's (train/ captures, docs/joints.md, *Joint regressor*).

As body models with a surface do (the joint regressor of SMPL, Loper et al. 2015),
the reported joints are a fixed function of the fitted body: each inner joint is the
fitted joint plus a constant offset in the frame of the bone ending at it (the
pelvis: the root's frame), scaled by the body's length scale. The offsets are
fitted on train/ captures by ``scripts/fit_joint_offsets.py`` (the median, over
frames where the joint lies within 15 cm of the truth, of the truth's position in
that bone frame minus the fitted joint's). The fitted pose itself (``pose`` in
RESULT.json, and the exports built from it) stays the kinematic skeleton of the fit.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from volcap.body.skeleton import JOINTS, BodyDims, Pose, forward_kinematics, rest_offsets

__all__ = ["JOINT_OFFSETS_M", "OFFSETS_SOURCE", "length_scale", "regress_joints"]

#: Joint -> offset (metres at the default body's size) in the frame of the bone ending
#: at that joint (body-local axes at rest: +x the person's left, +y back, +z up).
#: Extremities are not regressed: they are surface tips or capsule ends.
JOINT_OFFSETS_M: dict[str, tuple[float, float, float]] = {
    "pelvis": (0.0000, 0.0189, 0.0274),
    "hip_l": (-0.0021, 0.0203, 0.0285),
    "knee_l": (0.0032, -0.0146, 0.0296),
    "ankle_l": (-0.0119, -0.0094, 0.0320),
    "hip_r": (0.0021, 0.0203, 0.0285),
    "knee_r": (-0.0032, -0.0146, 0.0296),
    "ankle_r": (0.0119, -0.0094, 0.0320),
    "chest": (0.0000, 0.0050, 0.0296),
    "neck": (0.0000, 0.0302, 0.0321),
    "shoulder_l": (-0.0035, 0.0148, 0.0179),
    "elbow_l": (0.0044, -0.0134, 0.0039),
    "wrist_l": (0.0054, 0.0101, -0.0113),
    "shoulder_r": (0.0035, 0.0148, 0.0179),
    "elbow_r": (-0.0044, -0.0134, 0.0039),
    "wrist_r": (-0.0054, 0.0101, -0.0113),
}
#: Where :data:`JOINT_OFFSETS_M` was measured.
OFFSETS_SOURCE = ("scripts/fit_joint_offsets.py on five train/ captures (ground truth version 3, "
                  "shipped database of 4,701 graphs, calibrated bodies, untracked): frames "
                  "120::360 of the 17 trials (default body), 05_02 0:1124:100, 13_26 0:2000:100 "
                  "(height x1.1, thickness x1.3), frames 240::720 of the 17 trials (x0.94, x1.2), "
                  "the 29 library poses; 97-155 samples per joint")

_J = {n: i for i, n in enumerate(JOINTS)}


_REF = BodyDims()
#: The default body's spine + thigh + shin, metres (the unit of :func:`length_scale`).
_REF_LENGTH_M = _REF.spine + _REF.thigh + _REF.shin


def length_scale(dims: BodyDims) -> float:
    """The body's size relative to the default body (ratio of the trunk lengths)."""
    return float((dims.spine + dims.thigh + dims.shin) / _REF_LENGTH_M)


def _offset_arrays(offsets: Mapping[str, tuple]) -> tuple[np.ndarray, np.ndarray]:
    if offsets is JOINT_OFFSETS_M:
        return _DEFAULT_ARRAYS
    return (np.array([_J[n] for n in offsets], np.int64),
            np.array([offsets[n] for n in offsets], float).reshape(-1, 3))


def regress_joints(pose: Pose, dims: BodyDims,
                   offsets: Mapping[str, tuple] | None = None) -> np.ndarray:
    """The reported joints (20, 3) of a fitted pose: its joints plus the regressor's offsets.

    Parameters
    ----------
    pose : Pose
        A fitted pose (:func:`volcap.body.fit.fit_pose`).
    dims : BodyDims
        The body it was fitted with.
    offsets : mapping, optional
        Joint name -> offset in metres at the default size (default
        :data:`JOINT_OFFSETS_M`); ``{}`` gives the fitted joints unchanged.

    Returns
    -------
    ndarray (20, 3)
        In :data:`volcap.body.skeleton.JOINTS` order, metres.
    """
    offsets = JOINT_OFFSETS_M if offsets is None else offsets
    pos, W = forward_kinematics(pose, rest_offsets(dims))
    out = np.array(pos, float)
    if not offsets:
        return out
    idx, d = _offset_arrays(offsets)
    out[idx] = pos[idx] + np.einsum("jab,jb->ja", W[idx], length_scale(dims) * d)
    return out


#: :data:`JOINT_OFFSETS_M` as (joint indices, offsets) arrays, built once.
_DEFAULT_ARRAYS = (np.array([_J[n] for n in JOINT_OFFSETS_M], np.int64),
                   np.array(list(JOINT_OFFSETS_M.values()), float))
