"""Forward kinematics and linear blend skinning of the synthetic body.

Pose rotations follow Blender's semantics for the MakeHuman/MPFB2 rig: each bone's
rotation is given in that bone's own rest frame (:attr:`synth.body.Body.rest_frames`,
local Y along the bone) as Euler XYZ angles in radians, i.e. the matrix
``Rz @ Ry @ Rx`` = ``scipy.spatial.transform.Rotation.from_euler('xyz', angles)``.
A bone's world pose matrix is ``P = P_parent @ B_parent^-1 @ B @ R`` with ``B`` the
rest matrix (rest frame, translation = rest head); vertices move by
``sum_k w_k P_k B_k^-1``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from .body import PART_NAMES, Body

__all__ = ["Posed", "pose_body", "local_rotation_matrices", "JOINT_BONES", "crown"]

#: Ground-truth joint name -> (bone, "head" | "tail" | "crown") or landmark cube name
#: (the 20 joints written to ``gt/<frame>.json``, docs/formats.md, docs/joints.md).
#: "head"/"tail" are the rig's joint centres; "crown" is the skin point of the
#: bone's body part farthest along the bone (:func:`crown`): the top of the head as a
#: person points at it, which is also what the top of a head's volume is. The
#: landmarks are the middle fingertip and the second toe's tip.
JOINT_BONES: dict[str, tuple[str, str] | str] = {
    "head_top": ("Head", "crown"), "neck": ("Head", "head"), "chest": ("Neck", "head"),
    "pelvis": ("Hips", "head"),
    "shoulder_l": ("LeftArm", "head"), "shoulder_r": ("RightArm", "head"),
    "elbow_l": ("LeftForeArm", "head"), "elbow_r": ("RightForeArm", "head"),
    "wrist_l": ("LeftHand", "head"), "wrist_r": ("RightHand", "head"),
    "hand_l": "joint-l-finger-3-4", "hand_r": "joint-r-finger-3-4",
    "hip_l": ("LeftUpLeg", "head"), "hip_r": ("RightUpLeg", "head"),
    "knee_l": ("LeftLeg", "head"), "knee_r": ("RightLeg", "head"),
    "ankle_l": ("LeftFoot", "head"), "ankle_r": ("RightFoot", "head"),
    "foot_l": "joint-l-toe-2-4", "foot_r": "joint-r-toe-2-4",
}


#: Body part (:data:`synth.body.PART_NAMES`) whose skin a "crown" joint is read from.
_CROWN_PART = {"Head": "head"}


def crown(vertices, bone_head, bone_tail) -> np.ndarray:
    """The vertex farthest along the bone ``bone_head -> bone_tail`` (metres).

    Parameters
    ----------
    vertices : (n, 3) array_like
        Skin vertices of the bone's part (for the Head bone: the head's skin).
    bone_head, bone_tail : (3,) array_like
        The posed bone.

    Returns
    -------
    (3,) ndarray
        A copy of the extreme vertex: for the Head bone the crown of the skull,
        2.3 cm in front of and 0.7 cm above the bone's tail on the default body at rest.

    References
    ----------
    Paper section 2.4 (the head's joint point at the end of the HEAD branch).
    """
    v = np.asarray(vertices, np.float64).reshape(-1, 3)
    if len(v) == 0:
        raise ValueError("crown: no vertices")
    axis = np.asarray(bone_tail, np.float64) - np.asarray(bone_head, np.float64)
    return v[int(np.argmax(v @ axis))].copy()


@dataclass(frozen=True, eq=False)
class Posed:
    """A posed body.

    Attributes
    ----------
    vertices : (n, 3) float64
        Skinned skin vertices, world metres.
    faces : (m, 3) int64
        Same triangles as the body.
    vertex_part : (n,) int8
        Body part per vertex (index into :data:`synth.body.PART_NAMES`).
    bone_heads, bone_tails : (b, 3) float64
        Posed bone heads and tails.
    bone_matrices : (b, 4, 4) float64
        World pose matrix of each bone (columns: local axes, translation = head).
    landmarks : dict str -> (3,) float64
        Skinned landmark cube centroids.
    bones : tuple of str
        Bone names, in the order of the arrays.
    """

    vertices: np.ndarray
    faces: np.ndarray
    vertex_part: np.ndarray
    bone_heads: np.ndarray
    bone_tails: np.ndarray
    bone_matrices: np.ndarray
    landmarks: dict
    bones: tuple

    def joints(self) -> dict[str, np.ndarray]:
        """The 20 ground-truth joints (``_l`` = the person's own left), metres.

        Definitions: :data:`JOINT_BONES` (``head_top`` is the crown of the skin).
        """
        out = {}
        for name, src in JOINT_BONES.items():
            if isinstance(src, str):
                out[name] = self.landmarks[src].copy()
                continue
            i = self.bones.index(src[0])
            if src[1] == "crown":
                part = PART_NAMES.index(_CROWN_PART[src[0]])
                out[name] = crown(self.vertices[self.vertex_part == part], self.bone_heads[i],
                                  self.bone_tails[i])
            else:
                out[name] = (self.bone_heads if src[1] == "head" else self.bone_tails)[i].copy()
        return out


def local_rotation_matrices(body: Body, rotations: Mapping) -> np.ndarray:
    """(b, 3, 3) bone-local rotation matrices from ``{bone: (3,) Euler XYZ radians}``.

    Missing bones stay at rest. Raises ``ValueError`` naming an unknown bone or a
    rotation that is not three finite numbers.
    """
    eul = np.zeros((len(body.bones), 3))
    for name, angles in rotations.items():
        if name not in body.bones:
            raise ValueError(f"pose_body: unknown bone {name!r} (valid: {', '.join(body.bones)})")
        try:
            a = np.asarray(angles, dtype=np.float64).reshape(3)
        except (TypeError, ValueError):
            raise ValueError(f"pose_body: bone {name!r}: rotation must be 3 numbers, got {angles!r}") from None
        if not np.all(np.isfinite(a)):
            raise ValueError(f"pose_body: bone {name!r}: rotation is not finite: {angles!r}")
        eul[body.bones.index(name)] = a
    return Rotation.from_euler("xyz", eul).as_matrix()


def _root_matrix(root_rotation) -> np.ndarray:
    if root_rotation is None:
        return np.eye(3)
    if isinstance(root_rotation, Rotation):
        return root_rotation.as_matrix()
    r = np.asarray(root_rotation, dtype=np.float64)
    if r.shape != (3, 3):
        raise ValueError(f"pose_body: root_rotation must be a 3x3 matrix or a scipy Rotation, got shape {r.shape}")
    return r


def pose_body(body: Body, rotations: Mapping, *, root_translation=None, root_rotation=None,
              floor: bool | None = None) -> Posed:
    """Pose the body: forward kinematics and linear blend skinning.

    Parameters
    ----------
    body : Body
        From :func:`synth.body.load_body`.
    rotations : mapping bone -> (3,) float
        Euler XYZ angles in radians, in each bone's rest frame (Blender pose
        rotations). Bones not listed stay at rest.
    root_translation : (3,) float, optional
        World displacement of the root (``Hips`` head), metres.
    root_rotation : (3, 3) array or scipy Rotation, optional
        World rotation of the whole body about the rest ``Hips`` head, applied before
        ``root_translation``.
    floor : bool, optional
        Shift the result vertically so its lowest vertex is on z = 0 (x, y are never
        changed). Default: True when ``root_translation`` is not given, False when it
        is (an explicit translation is kept as it is).

    Returns
    -------
    Posed

    References
    ----------
    Paper section 2.3.2b (posed CAD human); Blender's pose semantics (docs/synth-body.md).
    """
    if floor is None:
        floor = root_translation is None
    t = np.zeros(3) if root_translation is None else np.asarray(root_translation, np.float64).reshape(3)
    local = local_rotation_matrices(body, rotations)
    nb = len(body.bones)
    rest = np.zeros((nb, 4, 4))
    rest[:, :3, :3] = body.rest_frames
    rest[:, :3, 3] = body.heads
    rest[:, 3, 3] = 1.0
    rest_inv = np.linalg.inv(rest)
    loc = np.zeros((nb, 4, 4))
    loc[:, :3, :3] = local
    loc[:, 3, 3] = 1.0

    root = np.eye(4)
    r = _root_matrix(root_rotation)
    root_head = body.heads[[i for i, p in enumerate(body.parents) if p < 0][0]]
    root[:3, :3] = r
    root[:3, 3] = root_head - r @ root_head + t

    pose = np.empty((nb, 4, 4))
    for i, p in enumerate(body.parents):  # parents come first
        parent = root if p < 0 else pose[p] @ rest_inv[p]
        pose[i] = parent @ rest[i] @ loc[i]
    skin = pose @ rest_inv                                   # (b, 4, 4)
    blend = (body.weights @ skin[:, :3, :].reshape(nb, 12)).reshape(-1, 3, 4)
    verts = np.einsum("nij,nj->ni", blend[:, :, :3], body.vertices) + blend[:, :, 3]

    lengths = body.bone_lengths
    heads = pose[:, :3, 3].copy()
    tails = heads + pose[:, :3, 1] * lengths[:, None]
    landmarks = {}
    for name, (pos, w) in body.landmarks.items():
        m = (w @ skin[:, :3, :].reshape(nb, 12)).reshape(3, 4)
        landmarks[name] = m[:, :3] @ pos + m[:, 3]

    if floor:
        dz = -verts[:, 2].min()
        verts[:, 2] += dz
        heads[:, 2] += dz
        tails[:, 2] += dz
        pose[:, 2, 3] += dz
        for v in landmarks.values():
            v[2] += dz
    return Posed(vertices=verts, faces=body.faces, vertex_part=body.vertex_part,
                 bone_heads=heads, bone_tails=tails, bone_matrices=pose,
                 landmarks=landmarks, bones=body.bones)
