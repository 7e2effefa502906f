"""The synthetic CAD human: MakeHuman skin, CMU-named rig, skinning weights, body parts.

The paper builds part of its Model Graph Database from CAD human data
(section 2.3.2b). This module loads that human: the MakeHuman "hm08" base mesh skin
(CC0, converted by ``scripts/convert_makehuman.py`` into ``synth/assets``) with the
31-bone rig named as the CMU MotionBuilder-friendly BVH release.

World frame as in :mod:`volcap`: metres, +Z up, rest feet on z = 0, the person faces
-Y and their own left is +X, centred at x = y = 0.

Body parts (:data:`PART_NAMES`) come from each vertex's dominant bone. The neck bones
(``Neck``, ``Neck1``) belong to ``head``: in the volume the neck is part of the head
branch that leaves the trunk at the base of the neck (the ``chest`` joint, head of
``Neck``), which is where the paper's HEAD and BODY branches meet. The clavicle
bones (``LeftShoulder``/``RightShoulder``) and ``LHipJoint``/``RHipJoint`` belong
to ``torso``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np

from volcap.labels import PARTS

__all__ = ["PART_NAMES", "BONE_PART", "Body", "load_body", "vec_roll_to_mat3", "ASSET_PATH"]

PART_NAMES: tuple[str, ...] = PARTS
ASSET_PATH = Path(__file__).resolve().parent / "assets" / "makehuman_body.npz"


def _side_parts(s: str, S: str) -> dict[str, str]:
    return {
        f"{S}Shoulder": "torso", f"{s[0].upper()}HipJoint": "torso",
        f"{S}Arm": f"upper_arm_{s}", f"{S}ForeArm": f"lower_arm_{s}",
        f"{S}Hand": f"hand_{s}", f"{S}FingerBase": f"hand_{s}", f"{S}HandFinger1": f"hand_{s}",
        f"{s[0].upper()}Thumb": f"hand_{s}",
        f"{S}UpLeg": f"upper_leg_{s}", f"{S}Leg": f"lower_leg_{s}",
        f"{S}Foot": f"foot_{s}", f"{S}ToeBase": f"foot_{s}",
    }


#: Rig bone -> ground-truth body part (see the module docstring for the neck).
BONE_PART: dict[str, str] = {
    "Hips": "torso", "LowerBack": "torso", "Spine": "torso", "Spine1": "torso",
    "Neck": "head", "Neck1": "head", "Head": "head",
    **_side_parts("l", "Left"), **_side_parts("r", "Right"),
}


def vec_roll_to_mat3(vector, roll: float) -> np.ndarray:
    """Rest orientation of a bone from its direction and roll, as Blender computes it.

    Parameters
    ----------
    vector : (3,) array_like
        Tail minus head, any length > 0.
    roll : float
        Roll about the bone axis, radians.

    Returns
    -------
    (3, 3) ndarray
        Rotation whose columns are the bone's local X, Y, Z axes in armature space;
        local Y points from head to tail.

    Notes
    -----
    The minimal rotation taking +Y onto the bone direction (Rodrigues about
    ``Y x dir``), followed by the roll about the bone axis: Blender's
    ``vec_roll_to_mat3_normalized``, including its treatment of directions close to
    -Y (a half turn about Z).
    """
    v = np.asarray(vector, dtype=np.float64)
    n = np.linalg.norm(v)
    if not n > 0:
        raise ValueError("vec_roll_to_mat3: zero-length bone")
    x, y, z = v / n
    theta = 1.0 + y
    theta_alt = x * x + z * z
    if theta > 6.1e-3 or theta_alt > 2.5e-4 ** 2:
        if theta <= 6.1e-3:
            theta = theta_alt * 0.5 + theta_alt * theta_alt * 0.125
        b = np.array([[1 - x * x / theta, x, -x * z / theta],
                      [-x, y, -z],
                      [-x * z / theta, z, 1 - z * z / theta]])
    else:
        b = np.diag([-1.0, -1.0, 1.0])
    axis = np.array([x, y, z])
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    r = np.eye(3) + np.sin(roll) * k + (1 - np.cos(roll)) * (k @ k)
    return r @ b


@dataclass(frozen=True, eq=False)
class Body:
    """A rest-pose body ready for skinning.

    Attributes
    ----------
    vertices : (n, 3) float64
        Rest skin, world metres, +Z up, soles on z = 0, facing -Y, left = +X.
    faces : (m, 3) int64
        Triangles of the skin (quads split), closed genus-0 surface.
    bones : tuple of str
        Bone names, parents before children.
    parents : tuple of int
        Parent bone index, -1 for the root (``Hips``).
    heads, tails : (b, 3) float64
        Rest bone heads and tails, world metres.
    rolls : (b,) float64
        Bone rolls, radians.
    rest_frames : (b, 3, 3) float64
        Rest orientations (columns = local axes), :func:`vec_roll_to_mat3`.
    weight_indices : (n, k) int64
        Bones weighting each vertex (padding entries have weight 0).
    weight_values : (n, k) float64
        Their weights; each row sums to 1.
    weights : (n, b) float64
        The same weights as a dense matrix (small: 31 bones).
    vertex_part : (n,) int8
        Index into :data:`PART_NAMES` of each vertex (dominant bone, :data:`BONE_PART`).
    landmarks : dict str -> (position (3,), weights (b,))
        Rest positions and bone weights of the landmark cubes (``joint-l-finger-3-4``,
        ``joint-r-finger-3-4``, ``joint-l-toe-2-4``, ``joint-r-toe-2-4``).
    height_m : float
        Height of the rest skin (top of the head above the soles), metres.
    height_scale, thickness_scale : float
        The shape parameters this body was built with.
    """

    vertices: np.ndarray
    faces: np.ndarray
    bones: tuple
    parents: tuple
    heads: np.ndarray
    tails: np.ndarray
    rolls: np.ndarray
    rest_frames: np.ndarray
    weight_indices: np.ndarray
    weight_values: np.ndarray
    weights: np.ndarray
    vertex_part: np.ndarray
    landmarks: dict = field(repr=False)
    height_m: float = 0.0
    height_scale: float = 1.0
    thickness_scale: float = 1.0

    def bone_index(self, name: str) -> int:
        """Index of bone ``name``; ``KeyError`` naming the valid bones otherwise."""
        try:
            return self.bones.index(name)
        except ValueError:
            raise KeyError(f"unknown bone {name!r} (valid: {', '.join(self.bones)})") from None

    @property
    def bone_lengths(self) -> np.ndarray:
        """(b,) rest bone lengths, metres."""
        return np.linalg.norm(self.tails - self.heads, axis=1)

    def part_mask(self, part: str) -> np.ndarray:
        """Boolean (n,) mask of the vertices of ``part`` (a name of :data:`PART_NAMES`)."""
        return self.vertex_part == PART_NAMES.index(part)


def _closest_on_segments(points, heads, tails):
    """Closest point of each point's segment (row-wise), clamped to the segment."""
    d = tails - heads
    t = np.einsum("ij,ij->i", points - heads, d) / np.einsum("ij,ij->i", d, d)
    return heads + np.clip(t, 0.0, 1.0)[:, None] * d


@lru_cache(maxsize=16)
def load_body(height_scale: float = 1.0, thickness_scale: float = 1.0) -> Body:
    """Load the MakeHuman body, optionally reshaped (cached per arguments).

    Parameters
    ----------
    height_scale : float
        Uniform scale about the floor centre (0, 0, 0): 1.1 makes a 10 % taller
        (and proportionally wider) person.
    thickness_scale : float
        Each skin vertex's offset from its dominant bone's axis (the closest point on
        the head-tail segment) is multiplied by this; limbs and trunk get thicker,
        bone lengths are unchanged. Applied before ``height_scale``; the result is
        shifted back onto the floor.

    Returns
    -------
    Body

    References
    ----------
    Paper section 2.3.2b (database entries generated from CAD human data);
    docs/synth-body.md (the body and its ground truth).
    """
    if not (np.isfinite(height_scale) and height_scale > 0):
        raise ValueError(f"load_body: height_scale must be > 0, got {height_scale!r}")
    if not (np.isfinite(thickness_scale) and thickness_scale > 0):
        raise ValueError(f"load_body: thickness_scale must be > 0, got {thickness_scale!r}")
    with np.load(ASSET_PATH) as z:
        data = {k: z[k] for k in z.files}
    verts = data["vertices"].astype(np.float64)
    heads = data["heads"].astype(np.float64)
    tails = data["tails"].astype(np.float64)
    rolls = data["rolls"].astype(np.float64)
    bones = tuple(str(b) for b in data["bones"])
    parents = tuple(int(p) for p in data["parents"])
    w_idx = data["weight_indices"].astype(np.int64)
    w_val = data["weight_values"].astype(np.float64)
    w_val /= w_val.sum(axis=1, keepdims=True)
    n, nb = len(verts), len(bones)
    dense = np.zeros((n, nb))
    np.add.at(dense, (np.repeat(np.arange(n), w_idx.shape[1]), w_idx.ravel()), w_val.ravel())
    dominant = dense.argmax(axis=1)
    bone_part = np.array([PART_NAMES.index(BONE_PART[b]) for b in bones], dtype=np.int8)

    lm_pos = data["landmark_positions"].astype(np.float64)
    lm_dense = np.zeros((len(lm_pos), nb))
    for i, (ii, vv) in enumerate(zip(data["landmark_indices"], data["landmark_values"])):
        np.add.at(lm_dense[i], ii.astype(np.int64), vv.astype(np.float64))
    lm_dense /= lm_dense.sum(axis=1, keepdims=True)

    if thickness_scale != 1.0:
        s = float(thickness_scale)
        for pts, dom in ((verts, dominant), (lm_pos, lm_dense.argmax(axis=1))):
            foot = _closest_on_segments(pts, heads[dom], tails[dom])
            pts[:] = foot + s * (pts - foot)
        dz = -verts[:, 2].min()
        for a in (verts, heads, tails, lm_pos):
            a[:, 2] += dz
    if height_scale != 1.0:
        for a in (verts, heads, tails, lm_pos):
            a *= float(height_scale)

    frames = np.stack([vec_roll_to_mat3(t - h, r) for h, t, r in zip(heads, tails, rolls)])
    landmarks = {str(name): (lm_pos[i].copy(), lm_dense[i].copy())
                 for i, name in enumerate(data["landmark_names"])}
    for a in (verts, heads, tails, frames, dense, w_val):
        a.setflags(write=False)
    return Body(
        vertices=verts, faces=data["faces"].astype(np.int64), bones=bones, parents=parents,
        heads=heads, tails=tails, rolls=rolls, rest_frames=frames,
        weight_indices=w_idx, weight_values=w_val, weights=dense,
        vertex_part=bone_part[dominant], landmarks=landmarks,
        height_m=float(verts[:, 2].max() - verts[:, 2].min()),
        height_scale=float(height_scale), thickness_scale=float(thickness_scale),
    )
