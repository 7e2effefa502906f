"""A simple body mesh on an export skeleton's rest pose: one prism per bone, rigid weights.

What a skinned glTF export (:func:`volcap.export.gltf.write_glb`) binds to its
joints so that Blender and three.js show an armature moving a body, not empties: per
bone of :class:`volcap.export.skeleton.ExportSkeleton` (parent joint to joint) a
closed prism of :data:`PRISM_SIDES` sides whose radius is the body model's capsule
radius of that bone (the fitted body's when the result has one), every vertex bound
with weight 1 to the joint whose rotation moves the bone (the bone's parent joint).
Colours are the part-label colours of paper section 3.2 (limb A = the left one).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from volcap.body.skeleton import JOINTS, PARENT, BodyDims
from volcap.export.skeleton import ExportSkeleton, split_side
from volcap.labels import label_color

__all__ = ["BodyMesh", "rest_positions", "body_mesh", "PRISM_SIDES", "part_label"]

#: Sides of each bone's prism (8: round enough to read as a limb, 16 vertices a bone).
PRISM_SIDES = 8
_PART = {"hip": "LEG", "knee": "LEG", "ankle": "LEG", "foot": "LEG",
         "shoulder": "ARM", "elbow": "ARM", "wrist": "ARM", "hand": "ARM",
         "neck": "HEAD", "head_top": "HEAD"}


@dataclass(frozen=True, eq=False)
class BodyMesh:
    """A triangle mesh in the rest pose, each vertex bound to one joint.

    Attributes
    ----------
    vertices : (n, 3) float64
        Rest-pose positions, world metres (+Z up).
    faces : (m, 3) int64
        Counter-clockwise seen from outside.
    joint : (n,) int64
        Index (into the skeleton's joints) of the joint each vertex follows.
    colors : (n, 3) uint8
        Part-label colour of each vertex.
    """

    vertices: np.ndarray
    faces: np.ndarray
    joint: np.ndarray
    colors: np.ndarray


def rest_positions(skeleton: ExportSkeleton) -> np.ndarray:
    """(j, 3) world position of every joint in the rest pose (root at the origin), metres."""
    out = np.zeros((skeleton.n_joints, 3))
    for j, p in enumerate(skeleton.parents):
        if p >= 0:
            out[j] = out[p] + skeleton.offsets[j]
    return out


def part_label(name: str) -> str:
    """Table 1 label of the part a bone ending at joint ``name`` belongs to."""
    base, side = split_side(name)
    part = _PART.get(base, "BODY")
    if part in ("LEG", "ARM"):
        return f"{part}_{'B' if side == '_r' else 'A'}"
    return part


def _prism(a: np.ndarray, b: np.ndarray, r: float) -> tuple[np.ndarray, np.ndarray]:
    axis = b - a
    axis /= np.linalg.norm(axis)
    helper = np.array([1.0, 0, 0]) if abs(axis[0]) < 0.9 else np.array([0, 1.0, 0])
    u = np.cross(axis, helper)
    u /= np.linalg.norm(u)
    v = np.cross(axis, u)
    t = 2 * np.pi * np.arange(PRISM_SIDES) / PRISM_SIDES
    ring = r * (np.cos(t)[:, None] * u + np.sin(t)[:, None] * v)
    verts = np.concatenate([a + ring, b + ring])
    n = PRISM_SIDES
    faces = []
    for k in range(n):
        k1 = (k + 1) % n
        faces += [[k, k1, n + k1], [k, n + k1, n + k]]      # side, outward (u, v, axis right-handed)
    for k in range(1, n - 1):
        faces += [[0, k + 1, k], [n, n + k, n + k + 1]]     # caps: bottom faces -axis, top +axis
    return verts, np.array(faces)


def _bone_radius(radii: np.ndarray, start: str, end: str) -> float:
    """Radius of the body bone leaving ``start`` towards ``end``: a paper-mode skeleton
    without wrists draws elbow to hand with the forearm's radius, not the hand's."""
    if end not in JOINTS:
        return 0.04
    k = JOINTS.index(end)
    while PARENT[k] >= 0 and JOINTS[PARENT[k]] != start:
        k = PARENT[k]
    return float(radii[k if PARENT[k] >= 0 else JOINTS.index(end)])


def body_mesh(skeleton: ExportSkeleton, dims: BodyDims | None = None) -> BodyMesh:
    """The rest-pose mesh of ``skeleton``: a prism per bone of non-zero length.

    Parameters
    ----------
    skeleton : ExportSkeleton
    dims : BodyDims, optional
        Capsule radii per bone (the fitted body's); default :class:`BodyDims`'s.

    Returns
    -------
    BodyMesh
        Zero-length bones (the junction joints) and End Sites get no prism.
    """
    radii = (dims or BodyDims()).radii()
    rest = rest_positions(skeleton)
    verts, faces, joint, cols = [], [], [], []
    for j, p in enumerate(skeleton.parents):
        if p < 0 or np.linalg.norm(skeleton.offsets[j]) < 1e-6:
            continue
        r = _bone_radius(radii, skeleton.source[p], skeleton.source[j])
        v, f = _prism(rest[p], rest[j], max(r, 0.01))
        faces.append(f + sum(len(x) for x in verts))
        verts.append(v)
        joint.append(np.full(len(v), p))
        cols.append(np.tile(np.asarray(label_color(part_label(skeleton.joints[j])), np.uint8), (len(v), 1)))
    return BodyMesh(np.concatenate(verts), np.concatenate(faces), np.concatenate(joint),
                    np.concatenate(cols))
