"""The export rotations of a body fit: the fitted pose itself, not IK on its joints.

With ``volcap estimate --joints body`` every frame record holds the fitted pose
(root position, one quaternion per bone; docs/formats.md, *body mode*) and the result
the subject's ``body`` record (bone lengths). :func:`body_skeleton_motion` turns them
into a :class:`volcap.export.ik.SkeletonMotion` on the same tree as the IK path
(:func:`volcap.export.skeleton.build_tree` over the body's 20 joints, so the CMU
namings apply), and the BVH and glTF writers take it unchanged.

The body model stores at each joint the rotation of the bone *ending* there; a BVH
or glTF joint rotates the bones *leaving* it. So each exported joint that points one
bone takes that bone's world frame, a junction (pelvis, chest) its own, and the
zero-length joints at a junction the frame of the bone they start. The rest pose is
re-expressed as the T-pose of the IK path (arms along +-X, feet along -Y; legs and
spine as fitted): each bone's frame is multiplied by a constant rotation ``C`` and its
offset by ``C^T``, which leaves every joint position as the fit has it. Rows without a
fitted pose (a failed frame, a frame without ``pose``) are filled by slerp of the
body's local rotations and linear interpolation of the root, and listed as gaps.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from scipy.spatial.transform import Rotation

from volcap.body.skeleton import BONE_NAMES, JOINTS, PARENT, BodyDims, dims_fields, rest_offsets
from volcap.export.ik import (SkeletonMotion, linear_gaps, rest_direction, slerp_gaps, solve_skeleton,
                              swing)
from volcap.export.motion import ExportError, JointMotion
from volcap.export.skeleton import END_SITE_FRACTION, ExportSkeleton, build_tree, split_side

__all__ = ["skeleton_motion", "has_body_pose", "body_dims", "read_poses", "body_world_frames", "tpose_corrections",
           "body_skeleton_motion", "T_POSE_BONES"]

_J = {n: i for i, n in enumerate(JOINTS)}
#: Body joints whose incoming bone is turned to the IK path's T-pose rest direction
#: (the others keep the body's rest offset: legs and spine are already vertical, the
#: hips and shoulders sit where the fit puts them).
T_POSE_BONES = frozenset({"elbow", "wrist", "hand", "foot"})


def has_body_pose(doc: Mapping) -> bool:
    """True when a RESULT.json document carries a body fit's rotations.

    That is: a ``body`` record with ``bones_m`` and at least one frame with a ``pose``
    (``volcap estimate --joints body``).
    """
    body = doc.get("body")
    if not (isinstance(body, Mapping) and isinstance(body.get("bones_m"), Mapping)):
        return False
    return any(isinstance(rec, Mapping) and isinstance(rec.get("pose"), Mapping)
               for rec in doc.get("frames") or [])


def body_dims(doc: Mapping, source: str = "RESULT.json") -> BodyDims:
    """The subject's :class:`BodyDims` from a result's ``body`` record.

    Raises
    ------
    ExportError
        A missing bone length or one that is not a length in metres, naming the file.
    """
    body = doc.get("body") if isinstance(doc.get("body"), Mapping) else {}
    bones, radii = body.get("bones_m"), body.get("radii_m") or {}
    if not isinstance(bones, Mapping) or not isinstance(radii, Mapping):
        raise ExportError(f"{source}: body.bones_m: expected a mapping of bone lengths in metres")
    bone_fields, radius_fields = dims_fields()
    missing = [f for f in bone_fields if f not in bones]
    if missing:
        raise ExportError(f"{source}: body.bones_m: missing {', '.join(missing)}")
    vals = {f: bones[f] for f in bone_fields}
    vals.update({f: radii[f] for f in radius_fields if f in radii})
    try:
        return BodyDims(**vals, provenance=str(body.get("provenance", source)))
    except (TypeError, ValueError) as exc:
        raise ExportError(f"{source}: body: {exc}") from None


def _quaternion(value, where: str) -> np.ndarray:
    q = np.asarray(value, float) if isinstance(value, list) else np.zeros(0)
    if q.shape != (4,) or not np.isfinite(q).all() or not 0.5 < np.linalg.norm(q) < 1.5:
        raise ExportError(f"{where}: expected a unit quaternion [w, x, y, z]")
    return np.array([q[1], q[2], q[3], q[0]]) / np.linalg.norm(q)


def read_poses(doc: Mapping, motion: JointMotion) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Fitted root positions and local rotations of every row of ``motion``.

    Parameters
    ----------
    doc : mapping
        The RESULT.json document ``motion`` was read from.
    motion : JointMotion
        Its rows (:func:`volcap.export.motion.load_result_motion`).

    Returns
    -------
    root : (f, 3) float64
        ``pose.root_m`` per row (NaN where the row has no pose), world metres.
    rotations : (f, 20, 3, 3) float64
        ``rotations[:, 0]`` the root's world rotation, the others each bone's rotation
        in its parent bone's frame (:mod:`volcap.body.skeleton`); identity without pose.
    valid : (f,) bool
        The row has a fitted pose.

    Raises
    ------
    ExportError
        A pose without a bone, or a value that is not a unit quaternion or a position.
    """
    src = motion.source or "RESULT.json"
    records = {rec.get("frame"): rec for rec in doc.get("frames") or [] if isinstance(rec, Mapping)}
    f = motion.n_frames
    root = np.full((f, 3), np.nan)
    rot = np.tile(np.eye(3), (f, len(JOINTS), 1, 1))
    valid = np.zeros(f, bool)
    for r, fr in enumerate(motion.frames):
        rec = records.get(int(fr))
        pose = rec.get("pose") if isinstance(rec, Mapping) and not rec.get("error") else None
        if not isinstance(pose, Mapping):
            continue
        where = f"{src}: frame {int(fr)}: pose"
        xyz = np.asarray(pose.get("root_m"), float) if isinstance(pose.get("root_m"), list) else np.zeros(0)
        if xyz.shape != (3,) or not np.isfinite(xyz).all():
            raise ExportError(f"{where}.root_m: expected [x, y, z] metres")
        rots = pose.get("rotations")
        if not isinstance(rots, Mapping):
            raise ExportError(f"{where}.rotations: expected a mapping bone -> [w, x, y, z]")
        quats = []
        for j in range(len(JOINTS)):
            bone = "root" if j == 0 else BONE_NAMES[j]
            if bone not in rots:
                raise ExportError(f"{where}.rotations.{bone}: missing")
            quats.append(_quaternion(rots[bone], f"{where}.rotations.{bone}"))
        root[r] = xyz
        rot[r] = Rotation.from_quat(np.array(quats)).as_matrix()
        valid[r] = True
    return root, rot, valid


def body_world_frames(root: np.ndarray, rotations: np.ndarray, offsets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Forward kinematics of the body model over rows (paper section 2.4 joints).

    Parameters
    ----------
    root : (f, 3) float
    rotations : (f, 20, 3, 3) float
        As :func:`read_poses` returns them.
    offsets : (20, 3) float
        :func:`volcap.body.skeleton.rest_offsets`.

    Returns
    -------
    positions : (f, 20, 3) float64
    frames : (f, 20, 3, 3) float64
        World rotation of the bone ending at each joint (the root's own).
    """
    f, n = rotations.shape[:2]
    pos = np.empty((f, n, 3))
    W = np.empty((f, n, 3, 3))
    pos[:, 0], W[:, 0] = root, rotations[:, 0]
    for j in range(1, n):
        p = PARENT[j]
        W[:, j] = W[:, p] @ rotations[:, j]
        pos[:, j] = pos[:, p] + W[:, j] @ offsets[j]
    return pos, W


def tpose_corrections(offsets: np.ndarray) -> np.ndarray:
    """(20, 3, 3) constant rotation ``C_j`` per body bone: ``C_j @ t = offset_j / |offset_j|``.

    ``t`` is the bone's T-pose rest direction (:func:`volcap.export.ik.rest_direction`)
    for the bones of :data:`T_POSE_BONES`; identity for the others.
    """
    out = np.tile(np.eye(3), (len(JOINTS), 1, 1))
    for j, name in enumerate(JOINTS):
        length = np.linalg.norm(offsets[j])
        if split_side(name)[0] in T_POSE_BONES and length > 0:
            out[j] = swing(rest_direction(name)[None], (offsets[j] / length)[None])[0]
    return out


def body_skeleton_motion(doc: Mapping, motion: JointMotion) -> SkeletonMotion:
    """The export skeleton and per-row rotations of a body-mode result.

    Parameters
    ----------
    doc : mapping
        A RESULT.json document with a body fit (:func:`has_body_pose`).
    motion : JointMotion
        Its rows (:func:`volcap.export.motion.load_result_motion`).

    Returns
    -------
    SkeletonMotion
        ``method="body"``; forward kinematics of it gives the fit's joints (of the
        result's ``body`` record) in every row with a pose.

    Raises
    ------
    ExportError
        No frame with a pose, or a bad ``body`` or ``pose`` record.

    References
    ----------
    Paper section 2.4 (the joints); docs/formats.md, *body mode* and *Exports*.
    """
    src = motion.source or "RESULT.json"
    dims = body_dims(doc, src)
    off = rest_offsets(dims)
    root, rot, valid = read_poses(doc, motion)
    if not valid.any():
        raise ExportError(f"{src}: no frame has a fitted body pose")
    for j in range(len(JOINTS)):
        rot[:, j] = slerp_gaps(rot[:, j], valid)
    root = linear_gaps(root)
    _, W = body_world_frames(root, rot, off)
    C = tpose_corrections(off)
    joints, parents, kinds, targets, sources = build_tree(JOINTS)
    nj = len(joints)
    body = [_J[s] for s in sources]
    for e in range(nj):
        if kinds[e] != "virtual" and parents[e] >= 0 and PARENT[body[e]] != body[parents[e]]:
            raise ExportError(f"{src}: the export tree does not follow the body's at {joints[e]}")
    world = np.empty((motion.n_frames, nj, 3, 3))
    local = np.empty_like(world)
    offsets = np.zeros((nj, 3))
    end_offsets = np.zeros((nj, 3))
    for e in range(nj):
        p = parents[e]
        if kinds[e] == "hub":
            world[:, e] = W[:, body[e]]
        elif kinds[e] == "end":
            world[:, e] = world[:, p]
        else:   # "aim" or "virtual": the frame of the one bone it starts
            b = _J[sources[targets[e]]]
            world[:, e] = W[:, b] @ C[b]
        local[:, e] = world[:, e] if p < 0 else np.swapaxes(world[:, p], 1, 2) @ world[:, e]
        if p >= 0 and kinds[e] != "virtual":
            offsets[e] = C[body[e]].T @ off[body[e]]
        if kinds[e] == "end":
            end_offsets[e] = END_SITE_FRACTION * offsets[e]
    skel = ExportSkeleton(tuple(joints), tuple(parents), tuple(kinds), tuple(targets), offsets,
                          end_offsets, tuple(sources))
    filled = np.repeat(~valid[:, None], nj, axis=1)
    return SkeletonMotion(skel, root, local, filled, motion, method="body")


def skeleton_motion(doc: Mapping, motion: JointMotion, method: str = "auto") -> SkeletonMotion:
    """The rotations every rotating export (BVH, glTF) writes, by ``method``.

    Parameters
    ----------
    doc : mapping
        The RESULT.json document.
    motion : JointMotion
        Its rows.
    method : {"auto", "body", "ik"}
        ``"body"``: the fit's own rotations (:func:`body_skeleton_motion`);
        ``"ik"``: inverse kinematics on the joint positions
        (:func:`volcap.export.ik.solve_skeleton`, with the ``body`` record's bone
        lengths when there is one); ``"auto"``: ``"body"`` when the result has a body
        fit's poses (:func:`has_body_pose`), else ``"ik"`` (the paper's polyline joints).

    Returns
    -------
    SkeletonMotion

    Raises
    ------
    ExportError
        ``"body"`` for a result without a body fit, or an unknown ``method``.
    """
    if method not in ("auto", "body", "ik"):
        raise ExportError(f"rotations: {method!r} is not one of auto, body, ik")
    fitted = has_body_pose(doc)
    if method == "body" and not fitted:
        raise ExportError(f"{motion.source or 'RESULT.json'}: no body fit to take rotations from "
                          "(estimate with --joints body, or export with IK rotations)")
    if method == "body" or (method == "auto" and fitted):
        return body_skeleton_motion(doc, motion)
    body = doc.get("body") if isinstance(doc.get("body"), Mapping) else {}
    bones = body.get("bones_m") if isinstance(body.get("bones_m"), Mapping) else None
    lengths = {k: float(v) for k, v in bones.items() if isinstance(v, (int, float))} if bones else None
    return solve_skeleton(motion, body=lengths)
