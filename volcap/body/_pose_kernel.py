"""Compiled rotations, joint limits and forward kinematics of the body (private).

The numba twins of :func:`volcap.body.skeleton.rotation_about`,
:func:`volcap.body.skeleton.clamp_pose` and :func:`volcap.body.skeleton.forward_kinematics`,
used inside the fit's Levenberg-Marquardt (:mod:`volcap.body._fit_kernel`); the aiming
loop of the start poses (:func:`volcap.body.sides.initial_pose`) and the feet term of
the capsules (:func:`volcap.body.facing.feet_cost`).
"""

from __future__ import annotations

import numpy as np
from volcap.jit import njit


@njit(cache=True)
def _mm(A, B):
    """A @ B of 3 x 3 matrices (numba's ``@`` calls BLAS, slow at this size)."""
    C = np.empty((3, 3))
    for i in range(3):
        a0, a1, a2 = A[i, 0], A[i, 1], A[i, 2]
        for k in range(3):
            C[i, k] = a0 * B[0, k] + a1 * B[1, k] + a2 * B[2, k]
    return C


@njit(cache=True)
def _mmt(A, B):
    """A @ B.T of 3 x 3 matrices."""
    C = np.empty((3, 3))
    for i in range(3):
        for k in range(3):
            C[i, k] = A[i, 0] * B[k, 0] + A[i, 1] * B[k, 1] + A[i, 2] * B[k, 2]
    return C


@njit(cache=True)
def _rot(ax, ay, az, ang):
    R = np.eye(3)
    n = np.sqrt(ax * ax + ay * ay + az * az)
    if n < 1e-12 or ang == 0.0:
        return R
    kx, ky, kz = ax / n, ay / n, az / n
    s, c = np.sin(ang), 1.0 - np.cos(ang)
    R[0, 0] = 1 - c * (ky * ky + kz * kz)
    R[1, 1] = 1 - c * (kx * kx + kz * kz)
    R[2, 2] = 1 - c * (kx * kx + ky * ky)
    R[0, 1] = -s * kz + c * kx * ky
    R[1, 0] = s * kz + c * kx * ky
    R[0, 2] = s * ky + c * kx * kz
    R[2, 0] = -s * ky + c * kx * kz
    R[1, 2] = -s * kx + c * ky * kz
    R[2, 1] = s * kx + c * ky * kz
    return R


@njit(cache=True)
def _rotvec(R):
    c = (R[0, 0] + R[1, 1] + R[2, 2] - 1.0) / 2.0
    c = min(1.0, max(-1.0, c))
    ang = np.arccos(c)
    v = np.zeros(3)
    if ang < 1e-9:
        return v
    v[0] = R[2, 1] - R[1, 2]
    v[1] = R[0, 2] - R[2, 0]
    v[2] = R[1, 0] - R[0, 1]
    s = np.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)
    if s < 1e-9:
        w, V = np.linalg.eigh(R + R.T)
        return V[:, 2] * ang
    return v / s * ang


@njit(cache=True)
def clamp_all(rots, kind, locked, limit, hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist):
    """Project every joint rotation of ``rots`` into its limits, in place."""
    which = np.ones(rots.shape[0], np.bool_)
    _clamp_some(rots, which, kind, locked, limit, hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist)


@njit(cache=True)
def _clamp_some(rots, which, kind, locked, limit, hinge_ax, hinge_sign, hinge_lo, hinge_hi,
                twist):
    """Project the rotations of the joints ``which`` (bool per joint) into their limits."""
    for j in range(1, rots.shape[0]):
        if not which[j]:
            continue
        if kind[j] == 0:
            rots[j] = np.eye(3)
            continue
        v = _rotvec(rots[j])
        for k in range(3):
            if locked[j, k]:
                v[k] = 0.0
        if kind[j] == 2:
            a = hinge_ax[j]
            ang = min(hinge_hi[j], max(hinge_lo[j], hinge_sign[j] * v[a]))
            e = np.zeros(3)
            e[a] = hinge_sign[j]
            rots[j] = _rot(e[0], e[1], e[2], ang)
            continue
        ang = np.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)
        if ang > limit[j]:
            v = v * (limit[j] / ang)
            ang = limit[j]
        R = _rot(v[0], v[1], v[2], ang)
        if twist[j] < np.pi:
            w = np.sqrt(max(0.0, 1.0 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
            if w > 1e-6:
                qz = (R[1, 0] - R[0, 1]) / (4 * w)
                t = 2 * np.arctan2(qz, w)
                t = (t + np.pi) % (2 * np.pi) - np.pi
                if abs(t) > twist[j]:
                    Tz = _rot(0.0, 0.0, 1.0, t)
                    R = _mm(_mmt(R, Tz), _rot(0.0, 0.0, 1.0, np.sign(t) * twist[j]))
        rots[j] = R


@njit(cache=True)
def clamp_kernel(rots, which, kind, locked, limit, hinge_ax, hinge_sign, hinge_lo, hinge_hi,
                 twist):
    """A copy of ``rots`` (n, 3, 3) with the joints ``which`` projected into their limits."""
    out = rots.copy()
    _clamp_some(out, which, kind, locked, limit, hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist)
    return out


@njit(cache=True)
def fk_kernel(root, rots, offsets, parent):
    """World joint positions (n, 3) and frames (n, 3, 3) (forward kinematics)."""
    n = rots.shape[0]
    pos = np.empty((n, 3))
    W = np.empty((n, 3, 3))
    pos[0] = root
    W[0] = rots[0]
    for j in range(1, n):
        p = parent[j]
        Wj = _mm(W[p], rots[j])
        W[j] = Wj
        for i in range(3):
            pos[j, i] = pos[p, i] + Wj[i, 0] * offsets[j, 0] + Wj[i, 1] * offsets[j, 1] + \
                Wj[i, 2] * offsets[j, 2]
    return pos, W


@njit(cache=True)
def capsule_axes(pos, radii, parent, end_mask):
    """Capsule axis ends (19, 3) each, end bones shortened (``skeleton.capsules``)."""
    n = pos.shape[0] - 1
    a = np.empty((n, 3))
    b = np.empty((n, 3))
    for s in range(n):
        j = s + 1
        a[s] = pos[parent[j]]
        b[s] = pos[j]
        if end_mask[j]:
            d = b[s] - a[s]
            L = np.sqrt(d[0] ** 2 + d[1] ** 2 + d[2] ** 2)
            if L > 1e-9:
                b[s] = b[s] - d / L * min(radii[j], 0.9 * L)
    return a, b


@njit(cache=True)
def apply_step(root, rots, delta, dof_joint, dof_axis, kind, locked, limit, hinge_ax, hinge_sign,
           hinge_lo, hinge_hi, twist):
    """The pose after a step ``delta`` (root shift, root rotation, joint angles), clamped."""
    r2 = rots.copy()
    root2 = root + delta[0:3]
    ang = np.sqrt(delta[3] ** 2 + delta[4] ** 2 + delta[5] ** 2)
    r2[0] = _mm(_rot(delta[3], delta[4], delta[5], ang), r2[0])
    acc = np.zeros((rots.shape[0], 3))
    for d in range(dof_joint.shape[0]):
        acc[dof_joint[d], dof_axis[d]] += delta[6 + d]
    for j in range(1, rots.shape[0]):
        v = acc[j]
        ang = np.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)
        if ang > 0:
            r2[j] = _mm(r2[j], _rot(v[0], v[1], v[2], ang))
    clamp_all(r2, kind, locked, limit, hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist)
    return root2, r2


@njit(cache=True)
def _unit3(x, out):
    """``out`` = x / |x|; False (``out`` untouched) when |x| <= 1e-9 (``sides._unit``)."""
    n = np.sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2])
    if n <= 1e-9:
        return False
    for i in range(3):
        out[i] = x[i] / n
    return True


@njit(cache=True)
def _cross3(a, b):
    c = np.empty(3)
    c[0] = a[1] * b[2] - a[2] * b[1]
    c[1] = a[2] * b[0] - a[0] * b[2]
    c[2] = a[0] * b[1] - a[1] * b[0]
    return c


@njit(cache=True)
def _bone_dir(W, off, j):
    """World direction (unnormalised) of the bone ending at joint j: ``W[j] @ off[j]``."""
    d = np.empty(3)
    for i in range(3):
        d[i] = W[j, i, 0] * off[j, 0] + W[j, i, 1] * off[j, 1] + W[j, i, 2] * off[j, 2]
    return d


@njit(cache=True)
def _set_local(rots, W, parent, j, R, which, kind, locked, limit, hinge_ax, hinge_sign, hinge_lo,
               hinge_hi, twist):
    """Joint j's rotation becomes ``W[parent]^T R W[j]`` (R a world rotation applied to
    its bone), projected into its limits."""
    rots[j] = _mm(_mm(W[parent[j]].T, R), W[j])
    which[:] = False
    which[j] = True
    _clamp_some(rots, which, kind, locked, limit, hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist)


@njit(cache=True)
def aim_kernel(root, rots, offsets, parent, aim_joint, aim_target, hinge_target, hinge_axis,
               hinge_sgn, min_bend_deg, kind, locked, limit, hinge_ax, hinge_sign, hinge_lo,
               hinge_hi, twist):
    """Bones turned towards their targets in order, limbs twisted into their hinge planes.

    The compiled loop of ``volcap.body.sides.initial_pose``: for every ``aim_joint[i]``
    the bone ending at it is turned (minimal rotation, then clamped) towards
    ``aim_target[i]``; where ``hinge_axis[i] >= 0`` that bone (upper arm, thigh) is then
    twisted about itself so that its hinge below (local axis ``hinge_axis[i]``, sign
    ``hinge_sgn[i]``) bends towards ``hinge_target[i]``, unless the limb bends by less
    than ``min_bend_deg``. Returns the new local rotations (root and its translation
    stay)."""
    rots = rots.copy()
    which = np.zeros(rots.shape[0], np.bool_)
    u = np.empty(3)
    v = np.empty(3)
    for i in range(aim_joint.shape[0]):
        j = aim_joint[i]
        p = parent[j]
        pos, W = fk_kernel(root, rots, offsets, parent)
        if _unit3(_bone_dir(W, offsets, j), u) and _unit3(aim_target[i] - pos[p], v):
            axis = _cross3(u, v)
            s = np.sqrt(axis[0] ** 2 + axis[1] ** 2 + axis[2] ** 2)
            c = min(1.0, max(-1.0, u[0] * v[0] + u[1] * v[1] + u[2] * v[2]))
            if s >= 1e-9:
                R = _rot(axis[0] / s, axis[1] / s, axis[2] / s, np.arctan2(s, c))
                _set_local(rots, W, parent, j, R, which, kind, locked, limit, hinge_ax,
                           hinge_sign, hinge_lo, hinge_hi, twist)
        if hinge_axis[i] < 0:
            continue
        pos, W = fk_kernel(root, rots, offsets, parent)
        if not (_unit3(_bone_dir(W, offsets, j), u) and _unit3(hinge_target[i] - pos[j], v)):
            continue
        k = _cross3(u, v)
        s = np.sqrt(k[0] ** 2 + k[1] ** 2 + k[2] ** 2)
        if s < 1e-9 or np.degrees(np.arctan2(s, u[0] * v[0] + u[1] * v[1] + u[2] * v[2])) \
                < min_bend_deg:
            continue
        k = k / s
        a = np.empty(3)
        for q in range(3):
            a[q] = hinge_sgn[i] * W[j, q, hinge_axis[i]]
        au = a[0] * u[0] + a[1] * u[1] + a[2] * u[2]
        if not _unit3(a - au * u, a):
            continue
        ak = _cross3(a, k)
        phi = np.arctan2(ak[0] * u[0] + ak[1] * u[1] + ak[2] * u[2],
                         a[0] * k[0] + a[1] * k[1] + a[2] * k[2])
        _set_local(rots, W, parent, j, _rot(u[0], u[1], u[2], phi), which, kind, locked, limit,
                   hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist)
    return rots


@njit(cache=True)
def feet_kernel(positions, radii, parent, end_mask, voxels, reach, min_voxels, segs, ankles):
    """The feet term (``volcap.body.facing.feet_cost``): per ankle, the mean squared
    distance outside the nearest of the capsules ``segs`` of the voxels within ``reach``
    of it (ankles with fewer than ``min_voxels`` such voxels add nothing), summed."""
    a, b = capsule_axes(positions, radii, parent, end_mask)
    total = 0.0
    for q in range(ankles.shape[0]):
        c = positions[ankles[q]]
        n = 0
        ss = 0.0
        for i in range(voxels.shape[0]):
            x0, x1, x2 = voxels[i, 0], voxels[i, 1], voxels[i, 2]
            dx, dy, dz = x0 - c[0], x1 - c[1], x2 - c[2]
            if np.sqrt(dx * dx + dy * dy + dz * dz) >= reach:
                continue
            e = np.inf
            for k in range(segs.shape[0]):
                s = segs[k]
                abx, aby, abz = b[s, 0] - a[s, 0], b[s, 1] - a[s, 1], b[s, 2] - a[s, 2]
                L2 = max(abx * abx + aby * aby + abz * abz, 1e-12)
                t = ((x0 - a[s, 0]) * abx + (x1 - a[s, 1]) * aby + (x2 - a[s, 2]) * abz) / L2
                t = min(1.0, max(0.0, t))
                px, py, pz = a[s, 0] + t * abx, a[s, 1] + t * aby, a[s, 2] + t * abz
                d = np.sqrt((x0 - px) ** 2 + (x1 - py) ** 2 + (x2 - pz) ** 2) - radii[s + 1]
                e = min(e, max(d, 0.0))
            n += 1
            ss += e * e
        if n >= min_voxels:
            total += ss / n
    return total
