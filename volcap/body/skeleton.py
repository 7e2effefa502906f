"""The canonical articulated body: kinematic tree, body dimensions, forward kinematics.

The paper reads joints off skeleton polylines (section 2.4); the body model here is
what the fitted estimate (:mod:`volcap.body.fit`) moves instead: 20 joints with the
ground-truth names, one capsule per bone, joint rotations within anatomical limits.

Frames
------
World: metres, +Z up. Body-local (the root's frame at identity rotation): +x = the
person's own left, +y = their back, +z = up, so the person faces -y. The rest pose
is an "I" pose: legs straight down from the hips, arms hanging down from the
shoulders, feet pointing forward and slightly down.

Every non-root joint ``j`` owns the rotation ``Q_j`` of the bone that ends at it,
about that bone's start (its parent joint): ``W_j = W_parent @ Q_j`` and
``p_j = p_parent + W_j @ offset_j``. So the rotation stored at ``knee_l`` is the
left hip's ball joint, at ``ankle_l`` the knee's hinge, at ``foot_l`` the ankle.
:data:`ANATOMICAL` maps each stored rotation to the joint a person would name.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from volcap.aot import kernels
from volcap.errors import VolcapError
from volcap.io.atomic import atomic_write_text
from volcap.io.yamlio import MalformedYAMLError, read_yaml

__all__ = ["JOINTS", "PARENT", "BONE_NAMES", "DOF", "Dof", "ANATOMICAL", "BodyDims",
           "Pose", "rest_offsets", "forward_kinematics", "capsules", "read_body", "write_body",
           "rest_pose", "rotation_about", "clamp_pose", "limit_arrays", "matrix_to_quaternion",
           "quaternion_to_matrix", "TRUNK_SECTION_RATIOS", "section_excess"]

_kern = kernels("volcap.body._pose_kernel")

#: The 20 joints, root first, every parent before its children (ground-truth names).
JOINTS: tuple[str, ...] = (
    "pelvis", "hip_l", "knee_l", "ankle_l", "foot_l", "hip_r", "knee_r", "ankle_r", "foot_r",
    "chest", "neck", "head_top", "shoulder_l", "elbow_l", "wrist_l", "hand_l",
    "shoulder_r", "elbow_r", "wrist_r", "hand_r")
_J = {n: i for i, n in enumerate(JOINTS)}
#: Parent index of every joint (-1 for the root).
PARENT: tuple[int, ...] = (-1, 0, 1, 2, 3, 0, 5, 6, 7, 0, 9, 10, 9, 12, 13, 14, 9, 16, 17, 18)
#: Name of the bone ending at each non-root joint (index = joint index; 0 unused).
BONE_NAMES: tuple[str, ...] = (
    "", "pelvis_l", "thigh_l", "shin_l", "foot_l", "pelvis_r", "thigh_r", "shin_r", "foot_r",
    "spine", "neck", "head", "clavicle_l", "upper_arm_l", "forearm_l", "hand_l",
    "clavicle_r", "upper_arm_r", "forearm_r", "hand_r")
#: Stored rotation (joint index) -> the anatomical joint it is (section 2.4 naming).
ANATOMICAL: dict[str, str] = {
    "knee_l": "hip_l", "ankle_l": "knee_l", "foot_l": "ankle_l",
    "knee_r": "hip_r", "ankle_r": "knee_r", "foot_r": "ankle_r",
    "chest": "pelvis", "neck": "chest", "head_top": "neck",
    "elbow_l": "shoulder_l", "wrist_l": "elbow_l", "hand_l": "wrist_l",
    "elbow_r": "shoulder_r", "wrist_r": "elbow_r", "hand_r": "wrist_r"}
#: Bones whose far end is a free extremity (the capsule stops one radius short of it).
END_BONES = frozenset({_J["foot_l"], _J["foot_r"], _J["head_top"], _J["hand_l"], _J["hand_r"]})


@dataclass(frozen=True)
class Dof:
    """The degrees of freedom of one stored joint rotation.

    Attributes
    ----------
    joint : int
        Joint index whose ``Q`` this is.
    axes : tuple of int
        Local axes (0 = x, 1 = y, 2 = z) it may rotate about; a hinge has one.
    limit_deg : float
        Largest rotation from rest (ball and two-axis joints), degrees.
    hinge_range_deg : tuple of float or None
        For a hinge: (min, max) angle about its axis, degrees.
    hinge_sign : float
        +1 or -1: the hinge's positive flexion is about ``sign * axis``.
    twist_limit_deg : float
        Largest rotation about the bone's own rest axis (local z for every bone
        with this limit), degrees: a thigh turns about itself far less than it swings.
    """

    joint: int
    axes: tuple
    limit_deg: float = 180.0
    hinge_range_deg: tuple | None = None
    hinge_sign: float = 1.0
    twist_limit_deg: float = 180.0


#: Anatomical limits (degrees) from standard range-of-motion tables, generous by ~10°
#: because a fit at a limit is worse than an unusual but real pose.
DOF: tuple[Dof, ...] = (
    Dof(_J["knee_l"], (0, 1, 2), 130.0, twist_limit_deg=45.0), Dof(_J["ankle_l"], (0,), hinge_range_deg=(0.0, 155.0)),
    Dof(_J["foot_l"], (0, 2), 55.0),
    Dof(_J["knee_r"], (0, 1, 2), 130.0, twist_limit_deg=45.0), Dof(_J["ankle_r"], (0,), hinge_range_deg=(0.0, 155.0)),
    Dof(_J["foot_r"], (0, 2), 55.0),
    Dof(_J["chest"], (0, 1, 2), 70.0, twist_limit_deg=50.0),
    Dof(_J["neck"], (0, 1, 2), 60.0, twist_limit_deg=80.0),
    Dof(_J["head_top"], (0, 1), 50.0),
    Dof(_J["elbow_l"], (0, 1, 2), 180.0, twist_limit_deg=95.0),
    Dof(_J["wrist_l"], (0,), hinge_range_deg=(0.0, 155.0), hinge_sign=-1.0),
    Dof(_J["hand_l"], (0, 1), 80.0),
    Dof(_J["elbow_r"], (0, 1, 2), 180.0, twist_limit_deg=95.0),
    Dof(_J["wrist_r"], (0,), hinge_range_deg=(0.0, 155.0), hinge_sign=-1.0),
    Dof(_J["hand_r"], (0, 1), 80.0),
)

_BONE_FIELDS = ("pelvis_width", "pelvis_drop", "thigh", "shin", "foot", "spine", "neck", "head",
                "shoulder_width", "shoulder_drop", "upper_arm", "forearm", "hand")
_RADIUS_FIELDS = ("r_pelvis", "r_thigh", "r_shin", "r_foot", "r_spine", "r_neck", "r_head",
                  "r_clavicle", "r_upper_arm", "r_forearm", "r_hand", "r_spine_depth",
                  "r_spine_front")
#: The trunk's section relative to ``r_spine`` (its half width): half its depth and how
#: far its centre lies in front of the spine axis. The 95th percentiles of the carved
#: hull's trunk voxels about the rig's pelvis-chest line on six train/ captures
#: (``scripts/fit_trunk_section.py``, docs/joints.md "The trunk's section"); used for a
#: body file that does not give them.
TRUNK_SECTION_RATIOS = {"r_spine_depth": 0.65, "r_spine_front": 0.10}


@dataclass(frozen=True)
class BodyDims:
    """Bone lengths and segment radii of one subject, metres (the ``body.yaml`` file).

    Left and right are symmetric. ``pelvis_width`` is hip to hip, ``pelvis_drop`` how
    far the hips lie below the pelvis joint; ``shoulder_width`` is shoulder to
    shoulder and ``shoulder_drop`` how far the shoulders lie below the chest joint.
    ``foot`` runs ankle to toe tip, ``hand`` wrist to finger tip, ``head`` neck to
    head top. ``r_*`` are capsule radii; the trunk (the spine bone) is not round: its
    section is an ellipse of half width ``r_spine`` and half depth ``r_spine_depth``
    whose centre lies ``r_spine_front`` in front of the spine axis. ``provenance`` says
    where the numbers come from (a capture and its frames, or "default").
    """

    pelvis_width: float = 0.2207
    pelvis_drop: float = 0.0241
    thigh: float = 0.4213
    shin: float = 0.3817
    foot: float = 0.2004
    spine: float = 0.5164
    neck: float = 0.1089
    head: float = 0.1432
    shoulder_width: float = 0.3354
    shoulder_drop: float = 0.0644
    upper_arm: float = 0.2276
    forearm: float = 0.2263
    hand: float = 0.1768
    r_pelvis: float = 0.09
    r_thigh: float = 0.075
    r_shin: float = 0.05
    r_foot: float = 0.04
    r_spine: float = 0.13
    r_neck: float = 0.05
    r_head: float = 0.09
    r_clavicle: float = 0.06
    r_upper_arm: float = 0.045
    r_forearm: float = 0.035
    r_hand: float = 0.03
    r_spine_depth: float = 0.0845
    r_spine_front: float = 0.013
    provenance: str = "default: the synthetic default body (bones between its rest joints); radii guessed"

    def __post_init__(self):
        for f in _BONE_FIELDS + _RADIUS_FIELDS:
            v = getattr(self, f)
            if not (isinstance(v, (int, float)) and np.isfinite(v) and 0 <= v < 3.0):
                raise ValueError(f"BodyDims.{f}: expected a length in metres in [0, 3), got {v!r}")

    def bones(self) -> dict[str, float]:
        """Bone name -> length (metres)."""
        return {f: float(getattr(self, f)) for f in _BONE_FIELDS}

    def radii(self) -> np.ndarray:
        """(20,) capsule radius of the bone ending at each joint (0 for the root), metres."""
        r = {"pelvis_l": self.r_pelvis, "pelvis_r": self.r_pelvis, "thigh": self.r_thigh,
             "shin": self.r_shin, "foot": self.r_foot, "spine": self.r_spine, "neck": self.r_neck,
             "head": self.r_head, "clavicle": self.r_clavicle, "upper_arm": self.r_upper_arm,
             "forearm": self.r_forearm, "hand": self.r_hand}
        out = np.zeros(len(JOINTS))
        for j, b in enumerate(BONE_NAMES[1:], 1):
            out[j] = r.get(b, r.get(b[:-2], 0.0))
        return out

    def sections(self) -> np.ndarray:
        """(20, 3) section of the bone ending at each joint, metres: half width, half depth
        and how far the centre lies in front of the bone's axis (``(r, r, 0)`` for a
        round capsule; only the spine's is not)."""
        r = self.radii()
        out = np.stack([r, r, np.zeros_like(r)], axis=1)
        out[_J["chest"]] = (self.r_spine, self.r_spine_depth, self.r_spine_front)
        return out

    def scaled(self, length_scale: float, radius_scale: float = 1.0, provenance: str = "") -> "BodyDims":
        """These dims with every bone times ``length_scale`` and every radius times ``radius_scale``."""
        vals = {f: getattr(self, f) * length_scale for f in _BONE_FIELDS}
        vals.update({f: getattr(self, f) * radius_scale for f in _RADIUS_FIELDS})
        return BodyDims(**vals, provenance=provenance or self.provenance)

    def to_dict(self) -> dict:
        return {"format": "volcap-body", "version": 1,
                "bones_m": {f: round(float(getattr(self, f)), 5) for f in _BONE_FIELDS},
                "radii_m": {f: round(float(getattr(self, f)), 5) for f in _RADIUS_FIELDS},
                "provenance": self.provenance}


def write_body(path, dims: BodyDims) -> None:
    """Write ``dims`` as body.yaml (atomically)."""
    atomic_write_text(path, yaml.safe_dump(dims.to_dict(), sort_keys=False))


def read_body(path) -> BodyDims:
    """Read a body.yaml written by :func:`write_body` (or by hand).

    Raises
    ------
    VolcapError
        Naming the file and the missing or bad key.
    """
    path = Path(path)
    try:
        data = read_yaml(path)
    except MalformedYAMLError as exc:
        raise VolcapError(str(exc)) from None
    except OSError as exc:
        raise VolcapError(f"{path}: cannot read the body file: {exc.strerror or exc}") from None
    if not isinstance(data, dict) or data.get("format") != "volcap-body":
        raise VolcapError(f"{path}: not a body file (expected 'format: volcap-body')")
    vals = {}
    for group, names in (("bones_m", _BONE_FIELDS), ("radii_m", _RADIUS_FIELDS)):
        g = data.get(group)
        if not isinstance(g, dict):
            raise VolcapError(f"{path}: {group}: expected a mapping of lengths in metres")
        for n in names:
            if n in TRUNK_SECTION_RATIOS and n not in g and "r_spine" in g:
                # a body file written before the trunk had a section: the reference shape
                vals[n] = TRUNK_SECTION_RATIOS[n] * g["r_spine"]
                continue
            if n not in g:
                raise VolcapError(f"{path}: {group}.{n}: missing")
            vals[n] = g[n]
    try:
        return BodyDims(**vals, provenance=str(data.get("provenance", path)))
    except ValueError as exc:
        raise VolcapError(f"{path}: {exc}") from None


#: Rest direction of the foot (ankle -> toe tip) in the body frame: forward and 16°
#: down, the default rig's rest foot.
_FOOT_DIR = np.array([0.0, -np.cos(np.radians(16.0)), -np.sin(np.radians(16.0))])


def rest_offsets(dims: BodyDims) -> np.ndarray:
    """(20, 3) offset of every joint from its parent in the rest pose (body frame), metres."""
    b = dims.bones()
    off = np.zeros((len(JOINTS), 3))
    for s, sx in (("l", 1.0), ("r", -1.0)):
        off[_J[f"hip_{s}"]] = (sx * b["pelvis_width"] / 2, 0.0, -b["pelvis_drop"])
        off[_J[f"knee_{s}"]] = (0.0, 0.0, -b["thigh"])
        off[_J[f"ankle_{s}"]] = (0.0, 0.0, -b["shin"])
        off[_J[f"foot_{s}"]] = b["foot"] * _FOOT_DIR
        off[_J[f"shoulder_{s}"]] = (sx * b["shoulder_width"] / 2, 0.0, -b["shoulder_drop"])
        off[_J[f"elbow_{s}"]] = (0.0, 0.0, -b["upper_arm"])
        off[_J[f"wrist_{s}"]] = (0.0, 0.0, -b["forearm"])
        off[_J[f"hand_{s}"]] = (0.0, 0.0, -b["hand"])
    off[_J["chest"]] = (0.0, 0.0, b["spine"])
    off[_J["neck"]] = (0.0, 0.0, b["neck"])
    off[_J["head_top"]] = (0.0, 0.0, b["head"])
    return off


@dataclass(frozen=True, eq=False)
class Pose:
    """A body pose: root translation and one local rotation per joint.

    Attributes
    ----------
    root_m : ndarray (3,)
        World position of the pelvis, metres.
    rotations : ndarray (20, 3, 3)
        ``rotations[0]`` = the root's world rotation (body frame -> world), the
        others the local rotation ``Q_j`` of the bone ending at joint ``j`` in its
        parent's frame (module docstring); identity = the rest pose.
    """

    root_m: np.ndarray
    rotations: np.ndarray = field(default_factory=lambda: np.tile(np.eye(3), (len(JOINTS), 1, 1)))


def rest_pose(root_m=(0.0, 0.0, 0.0), root_rotation=None) -> Pose:
    """The rest pose at ``root_m`` with the root's world rotation (default identity)."""
    rot = np.tile(np.eye(3), (len(JOINTS), 1, 1))
    if root_rotation is not None:
        rot[0] = np.asarray(root_rotation, float)
    return Pose(np.asarray(root_m, float).copy(), rot)


def forward_kinematics(pose: Pose, offsets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World joint positions and frames of a pose.

    Parameters
    ----------
    pose : Pose
    offsets : ndarray (20, 3)
        :func:`rest_offsets` of the subject's :class:`BodyDims`.

    Returns
    -------
    positions : ndarray (20, 3)
        World joint positions, metres.
    frames : ndarray (20, 3, 3)
        World rotation ``W_j`` of the bone ending at each joint (the root's own).
    """
    return _kern.fk_kernel(np.asarray(pose.root_m, float).reshape(3),
                     np.ascontiguousarray(pose.rotations, float),
                     np.ascontiguousarray(offsets, float), _PARENT)


def capsules(positions: np.ndarray, radii: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Capsule axes of the 19 bones: start and end points (metres), end bones shortened.

    A bone ending at a free extremity (hand, foot, head top) stops one radius before
    it, so the capsule's surface, not its axis, reaches the extremity.

    Returns
    -------
    a, b : ndarray (19, 3)
        Start and end of the capsule of the bone ending at joint ``j + 1``.
    """
    a = positions[list(PARENT[1:])].copy()
    b = positions[1:].copy()
    for j in END_BONES:
        d = b[j - 1] - a[j - 1]
        L = float(np.linalg.norm(d))
        if L > 1e-9:
            b[j - 1] -= d / L * min(radii[j], 0.9 * L)
    return a, b


def section_excess(points: np.ndarray, a: np.ndarray, b: np.ndarray, frame: np.ndarray,
                   section) -> tuple[np.ndarray, np.ndarray]:
    """How far points lie outside one bone's capsule of elliptical section, and its gradient.

    The capsule is the axis ``a``-``b`` swept by an ellipse of half width ``w`` (along
    the bone frame's x, the body's left) and half depth ``h`` (along its y, the back),
    centred ``f`` in front of the axis (``-y``); its ends are half ellipsoids of axial
    half length ``h``. The excess of a point is its distance from the section's centre
    line times ``1 - 1 / rho``, ``rho`` the point's ellipse norm: exact along every ray
    from the centre line (so ``|d| - r`` for a round capsule, ``w = h = r``, ``f = 0``),
    negative inside.

    Parameters
    ----------
    points : ndarray (n, 3)
        Metres.
    a, b : ndarray (3,)
        The capsule's axis ends, metres.
    frame : ndarray (3, 3)
        World rotation of the bone (columns: its x, y and axis directions).
    section : sequence of 3 floats
        ``(w, h, f)``, metres (:meth:`BodyDims.sections`).

    Returns
    -------
    excess : ndarray (n,)
        Metres.
    grad : ndarray (n, 3)
        Its gradient with respect to the point (world axes).
    """
    x = np.asarray(points, float).reshape(-1, 3)
    ab = b - a
    t = np.clip((x - a) @ ab / max(float(ab @ ab), 1e-12), 0.0, 1.0)
    d = x - (a + t[:, None] * ab)
    w, h, f = (float(v) for v in section)
    q = d @ frame
    q[:, 1] += f
    radii = np.array([w, h, h])
    dn = np.maximum(np.linalg.norm(q, axis=1), 1e-9)
    rho = np.maximum(np.sqrt(((q / radii) ** 2).sum(axis=1)), 1e-9)
    excess = dn * (1.0 - 1.0 / rho)
    gq = q * (((1.0 - 1.0 / rho) / dn)[:, None] + (dn / rho ** 3)[:, None] / radii ** 2)
    return excess, gq @ frame.T


def rotation_about(axis, angle: float) -> np.ndarray:
    """Rotation matrix of ``angle`` radians about ``axis`` (Rodrigues)."""
    k = np.asarray(axis, float)
    n = np.linalg.norm(k)
    if n < 1e-12 or angle == 0.0:
        return np.eye(3)
    k = k / n
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * (K @ K)


def matrix_to_quaternion(R: np.ndarray) -> np.ndarray:
    """Unit quaternions ``[w, x, y, z]`` of rotation matrices (n, 3, 3) -> (n, 4).

    Shepperd's method: the quaternion is built from the largest of the trace and the
    diagonal, so no division is by a small number; the sign is that component's
    (positive), as scipy's ``Rotation.from_matrix`` gives it (a numpy copy keeps
    scipy.spatial's 0.7 s import out of a one-frame estimate).

    References
    ----------
    S. W. Shepperd, "Quaternion from rotation matrix", J. Guidance and Control 1(3), 1978.
    """
    R = np.asarray(R, float).reshape(-1, 3, 3)
    diag = np.stack([R[:, 0, 0], R[:, 1, 1], R[:, 2, 2]], axis=1)
    trace = diag.sum(axis=1)
    choice = np.argmax(np.column_stack([diag, trace]), axis=1)
    q = np.empty((len(R), 4))  # x, y, z, w
    for n in range(len(R)):
        c, m = int(choice[n]), R[n]
        if c == 3:
            q[n] = (m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1], 1.0 + trace[n])
        else:
            i, j, k = c, (c + 1) % 3, (c + 2) % 3
            q[n, i] = 1.0 - trace[n] + 2.0 * m[i, i]
            q[n, j] = m[j, i] + m[i, j]
            q[n, k] = m[k, i] + m[i, k]
            q[n, 3] = m[k, j] - m[j, k]
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    return np.concatenate([q[:, 3:], q[:, :3]], axis=1)


def quaternion_to_matrix(wxyz: np.ndarray) -> np.ndarray:
    """Rotation matrices (n, 3, 3) of quaternions ``[w, x, y, z]`` (n, 4), normalised first."""
    q = np.asarray(wxyz, float).reshape(-1, 4)
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1)], axis=1)


def limit_arrays() -> tuple[np.ndarray, ...]:
    """The limits of :data:`DOF` as arrays per joint (what the compiled kernels take).

    Returns
    -------
    kind : ndarray (20,) of int
        0 no degrees of freedom (kept at rest), 1 ball or two-axis joint, 2 hinge.
    locked : ndarray (20, 3) bool
        Local axes the joint may not rotate about.
    limit : ndarray (20,)
        Largest rotation from rest, radians.
    hinge_axis, hinge_sign, hinge_lo, hinge_hi : ndarray (20,)
        A hinge's axis, sign and range (radians).
    twist : ndarray (20,)
        Largest twist about local z, radians (pi: no limit).
    """
    n = len(JOINTS)
    kind = np.zeros(n, np.int64)
    locked = np.ones((n, 3), np.bool_)
    limit = np.full(n, np.pi)
    hax = np.zeros(n, np.int64)
    hsign = np.ones(n)
    lo = np.zeros(n)
    hi = np.zeros(n)
    twist = np.full(n, np.pi)
    for d in DOF:
        j = d.joint
        locked[j] = [k not in d.axes for k in range(3)]
        limit[j] = np.radians(d.limit_deg)
        twist[j] = np.radians(d.twist_limit_deg) if d.twist_limit_deg < 180 else np.pi
        if d.hinge_range_deg is not None:
            kind[j] = 2
            hax[j] = d.axes[0]
            hsign[j] = d.hinge_sign
            lo[j], hi[j] = np.radians(d.hinge_range_deg)
        else:
            kind[j] = 1
    return kind, locked, limit, hax, hsign, lo, hi, twist


_PARENT = np.array(PARENT, np.int64)
_LIMITS = limit_arrays()


def clamp_pose(pose: Pose, joints=None) -> Pose:
    """``pose`` with every joint rotation inside its anatomical limits (:data:`DOF`).

    Hinges keep only their axis's angle, clamped to their range; ball and two-axis
    joints lose any rotation about a locked axis and are shortened to their limit,
    then their twist about the bone's axis is clamped. Joints without degrees of
    freedom (hips, clavicles) are reset to rest. With ``joints`` (indices), only
    those are projected.
    """
    which = np.zeros(len(JOINTS), np.bool_)
    if joints is None:
        which[1:] = True
    else:
        which[list(joints)] = True
    rot = _kern.clamp_kernel(np.ascontiguousarray(pose.rotations, float), which, *_LIMITS)
    return Pose(np.asarray(pose.root_m, float).copy(), rot)


def dims_fields() -> tuple[tuple[str, ...], tuple[str, ...]]:
    """Names of the bone and radius fields of :class:`BodyDims`."""
    return _BONE_FIELDS, _RADIUS_FIELDS

