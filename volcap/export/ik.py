"""Joint rotations from estimated joint positions (inverse kinematics), gaps filled by slerp.

Per bone, the rotation that takes its rest direction (carried by the parent's
pose) onto the observed parent-to-child direction, with no twist about the bone
(the smallest such rotation, as :mod:`synth.retarget` does); the two junctions
get a full frame from their children: the pelvis from the two hips (lateral)
and the chest (up), the chest from the two shoulders and the neck; an upper arm or
thigh whose limb is bent is twisted so the elbow or knee bends as a hinge in the
rest pose's plane (its child, the lower bone, then swings in that plane). With the
bone lengths fixed (:func:`volcap.export.skeleton.bone_lengths`), forward
kinematics of these rotations puts every joint on its estimated direction; the
positions match the estimate exactly where its bone lengths are rigid.

A rotation that cannot be computed in a row (a failed frame, a joint missing in
it) is interpolated in that joint's parent frame by spherical linear
interpolation between the nearest rows that have it (held before the first and
after the last), and the row is reported as a gap.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

from volcap.export.motion import JointMotion
from volcap.export.skeleton import (END_SITE_FRACTION, REST_DIRECTIONS, ExportSkeleton, bone_lengths,
                                    build_tree, split_side)

__all__ = ["SkeletonMotion", "solve_skeleton", "forward_kinematics", "swing", "BEND_NORMALS",
           "slerp_gaps", "linear_gaps", "rest_direction", "METHODS"]

_EPS = 1e-9
#: Where a :class:`SkeletonMotion`'s rotations come from, in words.
METHODS = {
    "ik": "inverse kinematics on the estimated joint positions (volcap.export.ik)",
    "body": "the body fit's own rotations (RESULT frames' pose, body.bones_m; volcap.export.body_motion)",
}


@dataclass(frozen=True, eq=False)
class SkeletonMotion:
    """Rotations of an :class:`ExportSkeleton` over the rows of a :class:`JointMotion`.

    Attributes
    ----------
    skeleton : ExportSkeleton
    root_positions : (f, 3) float64
        Pelvis position per row, world metres (+Z up).
    rotations : (f, j, 3, 3) float64
        Local rotation of each joint in its parent's frame (world frame for the root).
    filled : (f, j) bool
        The rotation (or, for the root, also the position) was interpolated.
    motion : JointMotion
        The estimate it was solved from.
    method : {"ik", "body"}
        Where the rotations come from (:data:`METHODS`).
    """

    skeleton: ExportSkeleton
    root_positions: np.ndarray
    rotations: np.ndarray
    filled: np.ndarray
    motion: JointMotion
    method: str = "ik"

    def describe(self) -> str:
        """One line saying where the rotations come from (the side file's ``rotations:``)."""
        return METHODS[self.method]

    def gaps(self) -> list[tuple[int, str]]:
        """``[(frame, reason), ...]`` for every row with an interpolated value."""
        out = []
        names = self.skeleton.joints
        for r, fr in enumerate(self.motion.frames):
            fr = int(fr)
            if fr in self.motion.errors:
                out.append((fr, f"no estimate ({self.motion.errors[fr]}): every joint interpolated"))
            elif self.filled[r].any():
                missing = sorted({self.skeleton.source[j] or names[j]
                                  for j in np.flatnonzero(self.filled[r])})
                out.append((fr, "interpolated: " + ", ".join(missing)))
        return out


def swing(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Smallest rotations taking unit vectors ``a`` onto ``b``, batched.

    Parameters
    ----------
    a, b : (n, 3) float
        Unit vectors.

    Returns
    -------
    (n, 3, 3) float64
        Rodrigues rotations; a half turn about a perpendicular axis for opposite vectors.
    """
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    axis = np.cross(a, b)
    s = np.linalg.norm(axis, axis=1)
    c = np.clip(np.einsum("ij,ij->i", a, b), -1.0, 1.0)
    out = np.broadcast_to(np.eye(3), (len(a), 3, 3)).copy()
    ok = s > 1e-12
    k = np.zeros_like(a)
    k[ok] = axis[ok] / s[ok, None]
    kx = np.zeros((len(a), 3, 3))
    kx[:, 0, 1], kx[:, 0, 2], kx[:, 1, 2] = -k[:, 2], k[:, 1], -k[:, 0]
    kx[:, 1, 0], kx[:, 2, 0], kx[:, 2, 1] = k[:, 2], -k[:, 1], k[:, 0]
    out[ok] = (np.eye(3) + s[ok, None, None] * kx[ok]
               + (1 - c[ok])[:, None, None] * (kx[ok] @ kx[ok]))
    flip = ~ok & (c < 0)
    if flip.any():
        perp = np.cross(a[flip], [1.0, 0.0, 0.0])
        bad = np.linalg.norm(perp, axis=1) < 1e-6
        perp[bad] = np.cross(a[flip][bad], [0.0, 1.0, 0.0])
        perp /= np.linalg.norm(perp, axis=1, keepdims=True)
        out[flip] = 2.0 * np.einsum("ni,nj->nij", perp, perp) - np.eye(3)
    return out


def _unit(v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    n = np.linalg.norm(v, axis=-1)
    ok = np.isfinite(n) & (n > _EPS)
    out = np.zeros_like(v)
    out[ok] = v[ok] / n[ok, None]
    return out, ok


def _frames(up: np.ndarray, left: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rotation with columns (left, up x left, up) orthonormalised; and validity."""
    z, ok_z = _unit(up)
    x = left - z * np.einsum("ij,ij->i", left, z)[:, None]
    x, ok_x = _unit(x)
    out = np.broadcast_to(np.eye(3), (len(up), 3, 3)).copy()
    ok = ok_z & ok_x
    out[ok] = np.stack([x[ok], np.cross(z[ok], x[ok]), z[ok]], axis=2)
    return out, ok


def slerp_gaps(local: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """Rotations ``local`` (f, 3, 3) with the rows where ``valid`` is False filled.

    Spherical linear interpolation between the nearest valid rows, held before the
    first and after the last (identity when no row is valid).
    """
    f = len(local)
    if valid.all():
        return local
    idx = np.flatnonzero(valid)
    out = local.copy()
    if idx.size == 0:
        out[:] = np.eye(3)
        return out
    if idx.size == 1:
        out[~valid] = local[idx[0]]
        return out
    times = np.clip(np.arange(f), idx[0], idx[-1]).astype(float)
    slerp = Slerp(idx.astype(float), Rotation.from_matrix(local[idx]))
    out[~valid] = slerp(times[~valid]).as_matrix()
    return out


def rest_direction(name: str) -> np.ndarray:
    """Unit T-pose rest direction (world axes) of the bone ending at joint ``name``."""
    base, side = split_side(name)
    d = np.asarray(REST_DIRECTIONS.get(base, (0, 0, 1)), float)
    if side == "_r":
        d = d * np.array([-1.0, 1.0, 1.0])
    return d


def solve_skeleton(motion: JointMotion, *, body=None) -> SkeletonMotion:
    """Skeleton, bone lengths and per-row joint rotations of an estimate.

    Parameters
    ----------
    motion : JointMotion
        From :func:`volcap.export.motion.load_result_motion`.
    body : mapping, optional
        Fitted bone lengths ``{bone: metres}`` (see :data:`volcap.export.skeleton.BODY_BONES`).

    Returns
    -------
    SkeletonMotion
    """
    joints, parents, kinds, targets, sources = build_tree(motion.names)
    lengths = bone_lengths(motion, joints, parents, sources, body=body)
    f, nj = motion.n_frames, len(joints)
    pos = {name: motion.positions[:, motion.index(name)] for name in motion.names}
    world = np.zeros((f, nj, 3, 3))
    local = np.zeros((f, nj, 3, 3))
    filled = np.zeros((f, nj), bool)
    offsets = np.zeros((nj, 3))
    rest = {}   # child joint index -> unit rest direction in its parent's frame
    for j in range(nj):
        p = parents[j]
        wp = np.broadcast_to(np.eye(3), (f, 3, 3)) if p < 0 else world[:, p]
        here = pos[sources[j]]
        if kinds[j] == "hub":
            up, left = _hub_axes(j, joints, parents, targets, sources, pos)
            w, valid = _frames(up, left)
        elif kinds[j] in ("aim", "virtual"):
            c = targets[j]
            d, valid = _unit(pos[sources[c]] - here)
            if kinds[j] == "virtual":
                # the junction's bones keep their median direction in its frame at rest
                m, ok = (_unit(np.einsum("fji,fj->fi", wp[valid], d[valid]).mean(axis=0, keepdims=True))
                         if valid.any() else (None, [False]))
                rest[c] = m[0] if ok[0] else rest_direction(joints[c])
            else:
                rest[c] = rest_direction(joints[c])
            w = np.broadcast_to(np.eye(3), (f, 3, 3)).copy()
            a = np.einsum("fij,j->fi", wp[valid], rest[c])
            w[valid] = swing(a, d[valid]) @ wp[valid]
            base, side = split_side(joints[j])
            if base in BEND_NORMALS and kinds[c] == "aim":
                w = _bend_twist(w, d, pos[sources[targets[c]]] - pos[sources[c]], valid,
                                np.asarray(BEND_NORMALS[base][side], float))
        else:
            w, valid = np.array(wp), np.ones(f, bool)
        if p < 0:
            valid = valid & np.isfinite(here).all(axis=1)
        loc = np.einsum("fji,fjk->fik", wp, w)   # wp^T w
        local[:, j] = slerp_gaps(loc, valid)
        filled[:, j] = ~valid
        world[:, j] = wp @ local[:, j]
    for j in range(nj):
        if parents[j] >= 0 and j in rest:
            offsets[j] = lengths[j] * rest[j]
    end_offsets = np.zeros((nj, 3))
    for j in range(nj):
        if kinds[j] == "end" and parents[j] >= 0:
            end_offsets[j] = END_SITE_FRACTION * offsets[j] if lengths[j] > 0 else 0.02 * rest.get(j, np.array([0, 0, 1.0]))
    skel = ExportSkeleton(tuple(joints), tuple(parents), tuple(kinds), tuple(targets), offsets,
                          end_offsets, tuple(sources))
    root = linear_gaps(pos["pelvis"])
    return SkeletonMotion(skel, root, local, filled, motion)


#: Rest normal of the limb's bend plane (upper bone x lower bone, T-pose, world axes):
#: elbows bend forward (-Y), knees backward (+Y).
BEND_NORMALS = {"shoulder": {"_l": (0, 0, -1), "_r": (0, 0, 1)}, "hip": {"_l": (1, 0, 0), "_r": (1, 0, 0)}}
#: Bend (deg) below which an upper limb keeps the no-twist rotation, and the range over
#: which it turns to put its bend plane where the rest pose has it.
TWIST_FROM_DEG, TWIST_RANGE_DEG = 10.0, 20.0


def _bend_twist(w, d, lower, valid, n_rest):
    """Twist upper-limb rotations ``w`` about their bone ``d`` so the elbow or knee
    bends in the rest pose's bend plane (a hinge): fully from a bend of
    TWIST_FROM_DEG + TWIST_RANGE_DEG, not at all below TWIST_FROM_DEG (a straight limb
    gives no plane)."""
    e, ok = _unit(lower)
    ok &= valid
    if not ok.any():
        return w
    n = np.cross(d[ok], e[ok])
    bend = np.degrees(np.arcsin(np.clip(np.linalg.norm(n, axis=1), 0, 1)))
    bend = np.where(np.einsum("ij,ij->i", d[ok], e[ok]) < 0, 180 - bend, bend)
    n, has = _unit(n)
    cur = np.einsum("fij,j->fi", w[ok], n_rest)
    phi = np.arctan2(np.einsum("ij,ij->i", d[ok], np.cross(cur, n)), np.einsum("ij,ij->i", cur, n))
    weight = np.clip((bend - TWIST_FROM_DEG) / TWIST_RANGE_DEG, 0.0, 1.0) * has
    out = w.copy()
    out[ok] = Rotation.from_rotvec(d[ok] * (weight * phi)[:, None]).as_matrix() @ w[ok]
    return out


def _hub_axes(j, joints, parents, targets, sources, pos):
    """Up and left vectors of a junction: from its unsided child and its _l/_r children."""
    hub = sources[j]
    kids = [targets[v] for v, p in enumerate(parents) if p == j]
    names = {joints[c]: sources[c] for c in kids}
    unsided = [n for n in names if split_side(n)[1] == ""]
    pairs = sorted({split_side(n)[0] for n in names if split_side(n)[1]})
    pair = next((b for b in pairs if b + "_l" in names and b + "_r" in names), None)
    nan = np.full_like(pos[hub], np.nan)
    if unsided:
        up = pos[names[unsided[0]]] - pos[hub]
    elif parents[j] >= 0:
        up = pos[hub] - pos[sources[parents[j]]]
    else:
        up = nan
    left = pos[names[pair + "_l"]] - pos[names[pair + "_r"]] if pair else nan
    return up, left


def linear_gaps(x: np.ndarray) -> np.ndarray:
    """(f, 3) ``x`` with its NaN rows linearly interpolated (held at the ends; zeros if all NaN)."""
    ok = np.isfinite(x).all(axis=1)
    if ok.all() or not ok.any():
        return np.nan_to_num(x.copy())
    t = np.arange(len(x))
    return np.stack([np.interp(t, t[ok], x[ok, k]) for k in range(3)], axis=1)


def forward_kinematics(skeleton: ExportSkeleton, root_positions, rotations) -> tuple[np.ndarray, np.ndarray]:
    """World positions of every joint and every End Site.

    Parameters
    ----------
    skeleton : ExportSkeleton
    root_positions : (f, 3) float
    rotations : (f, j, 3, 3) float
        Local rotations (parent frame).

    Returns
    -------
    positions : (f, j, 3) float64
    end_sites : (f, j, 3) float64
        ``positions + world rotation @ end_offset`` (meaningful for ``"end"`` joints).
    """
    f, nj = rotations.shape[:2]
    world = np.zeros((f, nj, 3, 3))
    out = np.zeros((f, nj, 3))
    for j, p in enumerate(skeleton.parents):
        if p < 0:
            world[:, j] = rotations[:, j]
            out[:, j] = root_positions
        else:
            world[:, j] = world[:, p] @ rotations[:, j]
            out[:, j] = out[:, p] + world[:, p] @ skeleton.offsets[j]
    ends = out + np.einsum("fjik,jk->fji", world, skeleton.end_offsets)
    return out, ends
