"""Left and right: the facing hypotheses of a frame and the start poses they give.

The paper names limb instances A/B (section 2.4) because a hull alone does not
say which arm is the left one. The body fit decides it: the root's facing is
ambiguous (front/back), so each frame is fitted from two start poses that differ
by a half turn about the body axis, with the A/B limbs assigned to the sides they
lie on in that start pose, and the hypothesis with the lower residual wins. What
breaks the symmetry is the body model's own asymmetry: the feet point forward
(the foot capsules must lie in the hull's feet), the knees and elbows bend only
one way. In a sequence, continuity decides too (:mod:`volcap.body.tracking`).
"""

from __future__ import annotations

import numpy as np

from volcap.aot import kernels
from volcap.body.params import BodyFitParams
from volcap.body.skeleton import DOF, JOINTS, PARENT, BodyDims, Pose, limit_arrays, rest_offsets, \
    rest_pose

#: Polyline joints trusted as a weak prior of the fit: the extremities, knees, elbows
#: and the chest. The polyline's pelvis, hips, shoulders and neck are placed by
#: arc-length priors where the branches split (section 2.4), often 10-20 cm off.
PRIOR_JOINTS = frozenset({"head_top", "chest", "hand_l", "hand_r", "foot_l", "foot_r",
                          "elbow_l", "elbow_r", "knee_l", "knee_r"})

__all__ = ["PRIOR_JOINTS", "root_frames", "limb_sides", "initial_pose", "start_poses", "side_joint_names"]

_J = {n: i for i, n in enumerate(JOINTS)}
_kern = kernels("volcap.body._pose_kernel")
_PARENT = np.array(PARENT, np.int64)
_LIMITS = limit_arrays()
#: Joints aimed at, in this order, when posing the start (bone ending at the joint
#: turned towards the polyline joint of the same name).
_AIM = ("chest", "neck", "head_top", "knee_l", "ankle_l", "knee_r", "ankle_r",
        "elbow_l", "wrist_l", "elbow_r", "wrist_r")
#: A polyline joint aimed at by a bone that does not end at it (no ankle or wrist in
#: the paper's polylines: the shin aims at the foot, the forearm at the hand).
_AIM_TARGET = {"ankle_l": "foot_l", "ankle_r": "foot_r", "wrist_l": "hand_l", "wrist_r": "hand_r"}
#: Hinges (the knees at ``ankle_*``, the elbows at ``wrist_*``) by the joint whose
#: rotation turns the bone above them (the hip at ``knee_*``, the shoulder at ``elbow_*``).
_HINGE_BELOW = {PARENT[d.joint]: d for d in DOF if d.hinge_range_deg is not None}


def _unit(v):
    n = np.linalg.norm(v)
    return v / n if n > 1e-9 else None


def _pca_axes(points: np.ndarray):
    c = points - points.mean(axis=0)
    _, _, vt = np.linalg.svd(c[:: max(1, len(c) // 500)], full_matrices=False)
    return vt


def root_frames(joints: dict, voxels: np.ndarray) -> list[np.ndarray]:
    """The two candidate root rotations (columns: left, back, up) of a frame.

    ``up`` runs from the pelvis to the chest (or neck, head top) of the polyline
    joints, else along the hull's long axis, turned towards +z. The lateral axis
    runs between the hips (else the shoulders) A -> B, else along the hull's
    widest horizontal spread; the two hypotheses take it as the left or the right.

    Parameters
    ----------
    joints : dict
        Polyline joints (``_a``/``_b`` names), metres.
    voxels : ndarray (n, 3)
        Hull voxel centres.
    """
    up = None
    if "pelvis" in joints:
        for top in ("chest", "neck", "head_top"):
            if top in joints:
                up = _unit(np.asarray(joints[top]) - np.asarray(joints["pelvis"]))
                if up is not None:
                    break
    if up is None:
        up = _pca_axes(voxels)[0] if len(voxels) > 3 else np.array([0.0, 0.0, 1.0])
        if up[2] < 0:
            up = -up
    lat = None
    for a, b in (("hip_a", "hip_b"), ("shoulder_a", "shoulder_b")):
        if a in joints and b in joints:
            v = np.asarray(joints[a]) - np.asarray(joints[b])
            lat = _unit(v - (v @ up) * up)
            if lat is not None:
                break
    if lat is None:
        vt = _pca_axes(voxels) if len(voxels) > 3 else np.eye(3)
        for v in vt:
            lat = _unit(v - (v @ up) * up)
            if lat is not None and abs(v @ up) < 0.7:
                break
        if lat is None:
            lat = _unit(np.cross(up, [0.0, 1.0, 0.0])) or np.array([1.0, 0.0, 0.0])
    out = []
    for left in (lat, -lat):
        back = np.cross(up, left)
        out.append(np.column_stack([left, back, up]))
    return out


def limb_sides(joints: dict, root_rotation: np.ndarray) -> dict[str, str]:
    """Which side each A/B limb instance lies on for a root rotation.

    A limb whose polyline joints lie further along the root's left axis than its
    twin's is the left one; a limb without a twin is compared with the trunk.

    Returns
    -------
    dict
        ``{"ARM_A": "l"|"r", "ARM_B": ..., "LEG_A": ..., "LEG_B": ...}``.
    """
    left = root_rotation[:, 0]
    centre = np.mean([joints[n] for n in ("pelvis", "chest") if n in joints], axis=0) \
        if any(n in joints for n in ("pelvis", "chest")) else None
    out = {}
    for kind, names in (("ARM", ("shoulder", "elbow", "hand")), ("LEG", ("hip", "knee", "foot"))):
        m = {}
        for x in "ab":
            pts = [joints[f"{n}_{x}"] for n in names if f"{n}_{x}" in joints]
            if pts:
                m[x] = float(np.mean(pts, axis=0) @ left)
        if "a" in m and "b" in m:
            a_left = m["a"] >= m["b"]
        elif "a" in m and centre is not None:
            a_left = m["a"] >= float(centre @ left)
        elif "b" in m and centre is not None:
            a_left = m["b"] < float(centre @ left)
        else:
            a_left = True
        out[f"{kind}_A"], out[f"{kind}_B"] = ("l", "r") if a_left else ("r", "l")
    return out


def side_joint_names(joints: dict, sides: dict) -> dict:
    """The polyline joints renamed from ``_a``/``_b`` to ``_l``/``_r`` by ``sides``."""
    out = {}
    for n, p in joints.items():
        base, _, x = n.rpartition("_")
        if x in ("a", "b"):
            kind = "ARM" if base in ("shoulder", "elbow", "hand", "wrist") else "LEG"
            out[f"{base}_{sides.get(f'{kind}_{x.upper()}', x)}"] = np.asarray(p, float)
        else:
            out[n] = np.asarray(p, float)
    return out


def initial_pose(named: dict, root_rotation: np.ndarray, dims: BodyDims,
                 voxels: np.ndarray, *, min_bend_deg: float | None = None) -> Pose:
    """A start pose: the rest pose at the pelvis, bones turned towards the polyline joints.

    Each bone of :data:`_AIM` is turned (minimal rotation, then clamped to its
    limits) so that it points at the polyline joint of its name; a bone without one
    keeps its rest direction relative to its parent (an arm merged with the trunk
    hangs down, which is where such an arm is). An upper arm or thigh is then twisted
    about its axis so that the elbow's or knee's hinge plane holds the polyline hand or
    foot (the two-bone chain's own degree of freedom), and the forearm or shin is turned
    within that plane. A minimal rotation of the lower bone towards its target turns it
    about an axis that is in general not the hinge's, and the hinge keeps only its own
    axis' share (:func:`volcap.body.skeleton.clamp_pose`): a bent limb whose hinge plane
    does not hold its distal joint would start straight, or folded the wrong way. The
    plane is left as it is when the polyline limb bends less than ``min_bend_deg``.

    Parameters
    ----------
    named : dict
        Polyline joints with side names (:func:`side_joint_names`), metres.
    root_rotation : ndarray (3, 3)
    dims : BodyDims
    voxels : ndarray (n, 3)
        Hull voxel centres (the root goes to their centroid when no pelvis is known).
    min_bend_deg : float, optional
        A limb bent less than this (degrees) at its polyline elbow or knee keeps the
        upper bone's rest twist (default ``BodyFitParams.start_min_bend_deg``).
    """
    if min_bend_deg is None:
        min_bend_deg = BodyFitParams().start_min_bend_deg
    off = rest_offsets(dims)
    if "chest" in named:
        # the polyline's pelvis is where the legs' branches meet, often well above the
        # hip joints; its chest (the arms' junction) is steadier
        root = np.asarray(named["chest"], float) - root_rotation @ off[_J["chest"]]
    elif "pelvis" in named:
        root = np.asarray(named["pelvis"], float)
    else:
        root = voxels.mean(axis=0) if len(voxels) else np.zeros(3)
    pose = rest_pose(root, root_rotation)
    aims, targets, distals, axes, signs = [], [], [], [], []
    for name in _AIM:
        tgt = named.get(_AIM_TARGET.get(name, name))
        if tgt is None:
            continue
        j = _J[name]
        aims.append(j)
        targets.append(tgt)
        hinge = _HINGE_BELOW.get(j)
        lower = JOINTS[hinge.joint] if hinge else None
        distal = named.get(_AIM_TARGET.get(lower, lower)) if hinge else None
        distals.append(distal if distal is not None else np.zeros(3))
        axes.append(hinge.axes[0] if distal is not None else -1)
        signs.append(hinge.hinge_sign if distal is not None else 1.0)
    if not aims:
        return pose
    # turn, twist into the hinge plane, turn the lower bone: one compiled loop
    # (numpy reference: tests/fixtures/sides_reference.py)
    rot = _kern.aim_kernel(pose.root_m, pose.rotations, off, _PARENT, np.array(aims, np.int64),
                           np.array(targets, float).reshape(-1, 3),
                           np.array(distals, float).reshape(-1, 3), np.array(axes, np.int64),
                           np.array(signs, float), float(min_bend_deg), *_LIMITS)
    return Pose(pose.root_m, rot)


def start_poses(joints: dict, voxels: np.ndarray, dims: BodyDims, *,
                swap_arms: bool = False, swap_legs: bool = False,
                min_bend_deg: float | None = None) -> list[tuple[Pose, dict, dict]]:
    """The facing hypotheses of a frame: (start pose, A/B sides, side-named joints).

    Two (one per facing), or four with ``swap_arms``: each facing also with the arms'
    sides exchanged (arms crossed in front of the body lie on the other side); with
    ``swap_legs`` each facing also with the legs' sides exchanged (a leg crossed in
    front of the other, or legs whose polyline hips and knees say little).

    Parameters
    ----------
    joints : dict
        The paper's polyline joints of the frame (``_a``/``_b`` names), metres.
    voxels : ndarray (n, 3)
    dims : BodyDims
    min_bend_deg : float, optional
        :func:`initial_pose`'s limit (degrees) below which a limb's hinge plane is not set.
    """
    out = []
    for R in root_frames(joints, voxels):
        base = limb_sides(joints, R)
        variants = [base]
        if swap_arms:
            variants.append({**base, "ARM_A": base["ARM_B"], "ARM_B": base["ARM_A"]})
        if swap_legs:
            variants.append({**base, "LEG_A": base["LEG_B"], "LEG_B": base["LEG_A"]})
        for sides in variants:
            named = side_joint_names(joints, sides)
            out.append((initial_pose(named, R, dims, voxels, min_bend_deg=min_bend_deg),
                        sides, named))
    return out

