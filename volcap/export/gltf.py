"""glTF 2.0 binary (GLB) export: the animated skeleton, optionally the hull per frame.

Nodes are the joints of :class:`volcap.export.skeleton.ExportSkeleton` (rest
translations = bone offsets), each showing a small marker; one animation moves
them: the root's translation and every joint's rotation per row (LINEAR, the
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

from volcap.export.bvh import AXES
from volcap.export.ik import SkeletonMotion
from volcap.io.atomic import atomic_write_bytes

__all__ = ["write_glb", "MARKER_RADIUS_M"]

#: Half edge of the octahedron drawn at every joint (m).
MARKER_RADIUS_M = 0.02
_JOINT_RGBA = [1.0, 214 / 255, 0.0, 1.0]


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


def _marker(blob: _Blob, gltf: g.GLTF2) -> int:
    """A small octahedron mesh (the joint marker); returns its mesh index."""
    r = MARKER_RADIUS_M
    v = np.array([[r, 0, 0], [-r, 0, 0], [0, r, 0], [0, -r, 0], [0, 0, r], [0, 0, -r]], np.float32)
    f = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5],
                  [0, 3, 5]], np.uint16)
    pos = blob.add(v, g.VEC3, target=g.ARRAY_BUFFER, minmax=True)
    idx = blob.add(f.reshape(-1), g.SCALAR, target=g.ELEMENT_ARRAY_BUFFER)
    gltf.materials.append(g.Material(name="joint", pbrMetallicRoughness=g.PbrMetallicRoughness(
        baseColorFactor=_JOINT_RGBA, metallicFactor=0.0, roughnessFactor=1.0)))
    gltf.meshes.append(g.Mesh(name="joint_marker", primitives=[g.Primitive(
        attributes=g.Attributes(POSITION=pos), indices=idx, material=len(gltf.materials) - 1)]))
    return len(gltf.meshes) - 1


def _quats(rot: np.ndarray) -> np.ndarray:
    """(f, 4) xyzw quaternions, signs chosen so consecutive rows are close (LINEAR blends)."""
    q = Rotation.from_matrix(rot).as_quat()
    for k in range(1, len(q)):
        if q[k] @ q[k - 1] < 0:
            q[k] = -q[k]
    return q.astype(np.float32)


def write_glb(sm: SkeletonMotion, path, *, hull=None) -> Path:
    """Write the skeleton animation (and hull points) of ``sm`` as a GLB file (atomic).

    Parameters
    ----------
    sm : SkeletonMotion
        From :func:`volcap.export.ik.solve_skeleton`.
    path : str or Path
    hull : sequence of (points (n, 3) metres, colors (n, 3) uint8) or None, optional
        One entry per row of ``sm`` (None: no points for that row).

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
    marker = _marker(blob, gltf)
    f = sm.rotations.shape[0]
    times = blob.add((np.arange(f) / sm.motion.fps).astype(np.float32).reshape(-1, 1), g.SCALAR,
                     minmax=True)
    local = np.einsum("ab,fjbc,dc->fjad", a, sm.rotations, a)
    anim = g.Animation(name="motion", samplers=[], channels=[])
    for j, name in enumerate(sk.joints):
        node = g.Node(name=name, mesh=marker, translation=(a @ sk.offsets[j]).tolist(),
                      children=[c for c in sk.children(j)])
        gltf.nodes.append(node)
        rot = blob.add(_quats(local[:, j]), g.VEC4)
        anim.samplers.append(g.AnimationSampler(input=times, output=rot, interpolation="LINEAR"))
        anim.channels.append(g.AnimationChannel(sampler=len(anim.samplers) - 1,
                                                target=g.AnimationChannelTarget(node=j, path="rotation")))
    tr = blob.add((sm.root_positions @ a.T).astype(np.float32), g.VEC3)
    anim.samplers.append(g.AnimationSampler(input=times, output=tr, interpolation="LINEAR"))
    anim.channels.append(g.AnimationChannel(sampler=len(anim.samplers) - 1,
                                            target=g.AnimationChannelTarget(node=0, path="translation")))
    roots = [0]
    if hull is not None:
        roots += _hull_nodes(gltf, blob, anim, hull, times, a, f)
    gltf.animations.append(anim)
    gltf.scenes.append(g.Scene(name="volcap", nodes=roots))
    gltf.buffers.append(g.Buffer(byteLength=len(blob.data)))
    gltf.set_binary_blob(bytes(blob.data))
    atomic_write_bytes(path, b"".join(gltf.save_to_bytes()))
    return Path(path)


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
        col = blob.add(np.asarray(cols, np.uint8).reshape(-1, 3), g.VEC3, target=g.ARRAY_BUFFER,
                       normalized=True)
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
