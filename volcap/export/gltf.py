"""glTF 2.0 binary (GLB) export: a skinned body on the animated skeleton, optionally the hull.

Nodes are the joints of :class:`volcap.export.skeleton.ExportSkeleton` (rest
translations = bone offsets, rest rotations identity); a skin binds them to a simple
body mesh (:mod:`volcap.export.body_mesh`: a prism per bone, rigid weights), so
Blender imports an armature and three.js a ``SkinnedMesh``; one animation moves
the joints: the root's translation and every joint's rotation per row (LINEAR, the
rows' times in seconds). glTF is +Y up, metres, so world ``(x, y, z)`` becomes
``(x, z, -y)`` (the person faces +Z, as glTF viewers expect). With hull points
(:func:`volcap.export.hull.hull_points`), each row gets a node with a POINTS
primitive coloured by part label (paper section 3.2 colours), shown only on its
row by a STEP scale animation (1 on its row, 0 elsewhere: a hidden frame shrinks
to one point at the origin). Written with ``pygltflib`` (docs/dependencies.md).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pygltflib as g
from scipy.spatial.transform import Rotation

from volcap.body.skeleton import BodyDims
from volcap.export.body_mesh import body_mesh, rest_positions
from volcap.export.bvh import AXES
from volcap.export.ik import SkeletonMotion
from volcap.io.atomic import atomic_write_bytes

__all__ = ["write_glb"]



class _Blob:
    """Accumulates accessors over one binary buffer."""

    def __init__(self, gltf: g.GLTF2):
        self.gltf = gltf
        self.data = bytearray()

    def add(self, array: np.ndarray, kind: str, *, target=None, normalized=False, minmax=False) -> int:
        array = np.ascontiguousarray(array)
        ctype = {np.dtype(np.float32): g.FLOAT, np.dtype(np.uint16): g.UNSIGNED_SHORT,
                 np.dtype(np.uint8): g.UNSIGNED_BYTE}[array.dtype]
        while len(self.data) % 4:
            self.data.append(0)
        view = g.BufferView(buffer=0, byteOffset=len(self.data), byteLength=array.nbytes, target=target)
        self.data += array.tobytes()
        self.gltf.bufferViews.append(view)
        acc = g.Accessor(bufferView=len(self.gltf.bufferViews) - 1, componentType=ctype,
                         count=int(array.shape[0]), type=kind, normalized=normalized or None)
        if minmax:
            flat = array.reshape(array.shape[0], -1)
            acc.min = flat.min(axis=0).astype(float).tolist()
            acc.max = flat.max(axis=0).astype(float).tolist()
        self.gltf.accessors.append(acc)
        return len(self.gltf.accessors) - 1


def _rgba(colors) -> np.ndarray:
    """(n, 4) uint8 opaque colours: vertex attributes must be 4-byte aligned (glTF 2.0, 3.6.2)."""
    rgb = np.asarray(colors, np.uint8).reshape(-1, 3)
    return np.concatenate([rgb, np.full((len(rgb), 1), 255, np.uint8)], axis=1)


def _quats(rot: np.ndarray) -> np.ndarray:
    """(f, 4) xyzw quaternions, signs chosen so consecutive rows are close (LINEAR blends)."""
    q = Rotation.from_matrix(rot).as_quat()
    for k in range(1, len(q)):
        if q[k] @ q[k - 1] < 0:
            q[k] = -q[k]
    return q.astype(np.float32)


def write_glb(sm: SkeletonMotion, path, *, hull=None, dims: BodyDims | None = None) -> Path:
    """Write the skinned, animated body of ``sm`` (and hull points) as a GLB file (atomic).

    Parameters
    ----------
    sm : SkeletonMotion
        From :func:`volcap.export.body_motion.skeleton_motion`.
    path : str or Path
    hull : sequence of (points (n, 3) metres, colors (n, 3) uint8) or None, optional
        One entry per row of ``sm`` (None: no points for that row).
    dims : BodyDims, optional
        Radii of the body mesh's bones (the fitted body's; default :class:`BodyDims`'s).

    Returns
    -------
    Path

    References
    ----------
    Paper sections 2.4 (joints) and 3.2 (label colours); docs/formats.md, *Exports*.
    """
    a = AXES["y"]
    sk = sm.skeleton
    gltf = g.GLTF2(asset=g.Asset(generator="volcap export", version="2.0"))
    gltf.scene = 0
    blob = _Blob(gltf)
    f = sm.rotations.shape[0]
    times = blob.add((np.arange(f) / sm.motion.fps).astype(np.float32).reshape(-1, 1), g.SCALAR,
                     minmax=True)
    local = np.einsum("ab,fjbc,dc->fjad", a, sm.rotations, a)
    anim = g.Animation(name="motion", samplers=[], channels=[])
    for j, name in enumerate(sk.joints):
        gltf.nodes.append(g.Node(name=name, translation=(a @ sk.offsets[j]).tolist(),
                                 children=[c for c in sk.children(j)]))
        rot = blob.add(_quats(local[:, j]), g.VEC4)
        anim.samplers.append(g.AnimationSampler(input=times, output=rot, interpolation="LINEAR"))
        anim.channels.append(g.AnimationChannel(sampler=len(anim.samplers) - 1,
                                                target=g.AnimationChannelTarget(node=j, path="rotation")))
    tr = blob.add((sm.root_positions @ a.T).astype(np.float32), g.VEC3)
    anim.samplers.append(g.AnimationSampler(input=times, output=tr, interpolation="LINEAR"))
    anim.channels.append(g.AnimationChannel(sampler=len(anim.samplers) - 1,
                                            target=g.AnimationChannelTarget(node=0, path="translation")))
    roots = [0, _skinned_body(gltf, blob, sk, a, dims)]
    if hull is not None:
        roots += _hull_nodes(gltf, blob, anim, hull, times, a, f)
    gltf.animations.append(anim)
    gltf.scenes.append(g.Scene(name="volcap", nodes=roots))
    gltf.buffers.append(g.Buffer(byteLength=len(blob.data)))
    gltf.set_binary_blob(bytes(blob.data))
    atomic_write_bytes(path, b"".join(gltf.save_to_bytes()))
    return Path(path)


def _skinned_body(gltf, blob, sk, a, dims) -> int:
    """The body mesh bound to the joint nodes (a skin); returns its node's index.

    Joint nodes rest with identity rotations, so a joint's bind matrix is a
    translation to its rest position and its inverse the opposite one.
    """
    mesh = body_mesh(sk, dims)
    rest = rest_positions(sk) @ a.T
    ibm = np.tile(np.eye(4, dtype=np.float32), (sk.n_joints, 1, 1))
    ibm[:, :3, 3] = -rest
    # glTF matrices are column-major: the transpose's rows are the columns
    ibm_acc = blob.add(np.ascontiguousarray(ibm.transpose(0, 2, 1)).reshape(-1, 16), g.MAT4)
    gltf.skins.append(g.Skin(name="volcap_body", joints=list(range(sk.n_joints)), skeleton=0,
                             inverseBindMatrices=ibm_acc))
    joints = np.zeros((len(mesh.joint), 4), np.uint16)
    joints[:, 0] = mesh.joint
    weights = np.zeros((len(mesh.joint), 4), np.float32)
    weights[:, 0] = 1.0
    pos = blob.add((mesh.vertices @ a.T).astype(np.float32), g.VEC3, target=g.ARRAY_BUFFER, minmax=True)
    col = blob.add(_rgba(mesh.colors), g.VEC4, target=g.ARRAY_BUFFER, normalized=True)
    jnt = blob.add(joints, g.VEC4, target=g.ARRAY_BUFFER)
    wgt = blob.add(weights, g.VEC4, target=g.ARRAY_BUFFER)
    idx = blob.add(mesh.faces.astype(np.uint16).reshape(-1), g.SCALAR, target=g.ELEMENT_ARRAY_BUFFER)
    gltf.materials.append(g.Material(name="body", pbrMetallicRoughness=g.PbrMetallicRoughness(
        baseColorFactor=[1.0, 1.0, 1.0, 1.0], metallicFactor=0.0, roughnessFactor=0.9)))
    gltf.meshes.append(g.Mesh(name="body", primitives=[g.Primitive(
        attributes=g.Attributes(POSITION=pos, COLOR_0=col, JOINTS_0=jnt, WEIGHTS_0=wgt),
        indices=idx, material=len(gltf.materials) - 1)]))
    gltf.nodes.append(g.Node(name="body", mesh=len(gltf.meshes) - 1, skin=len(gltf.skins) - 1))
    return len(gltf.nodes) - 1


def _hull_nodes(gltf, blob, anim, hull, times, a, f) -> list[int]:
    """One POINTS node per row with points, visible on its row only (STEP scale)."""
    gltf.materials.append(g.Material(name="hull", pbrMetallicRoughness=g.PbrMetallicRoughness(
        baseColorFactor=[1, 1, 1, 1], metallicFactor=0.0, roughnessFactor=1.0)))
    mat = len(gltf.materials) - 1
    out = []
    for r, entry in enumerate(hull):
        if entry is None or len(entry[0]) == 0:
            continue
        pts, cols = entry
        pos = blob.add((np.asarray(pts, float) @ a.T).astype(np.float32), g.VEC3,
                       target=g.ARRAY_BUFFER, minmax=True)
        col = blob.add(_rgba(cols), g.VEC4, target=g.ARRAY_BUFFER, normalized=True)
        gltf.meshes.append(g.Mesh(name=f"hull_{r}", primitives=[g.Primitive(
            attributes=g.Attributes(POSITION=pos, COLOR_0=col), mode=g.POINTS, material=mat)]))
        scale = np.zeros((f, 3), np.float32)
        scale[r] = 1.0
        gltf.nodes.append(g.Node(name=f"hull_{r}", mesh=len(gltf.meshes) - 1,
                                 scale=[1.0, 1.0, 1.0] if r == 0 else [0.0, 0.0, 0.0]))
        node = len(gltf.nodes) - 1
        anim.samplers.append(g.AnimationSampler(input=times, output=blob.add(scale, g.VEC3),
                                                interpolation="STEP"))
        anim.channels.append(g.AnimationChannel(sampler=len(anim.samplers) - 1,
                                                target=g.AnimationChannelTarget(node=node, path="scale")))
        out.append(node)
    return out
