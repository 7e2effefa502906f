"""Compiled Levenberg-Marquardt of the body fit (private; see :mod:`volcap.body.fit`).

The same residuals and Jacobian as :func:`volcap.body.fit.residuals`, accumulated
straight into J^T J and J^T r row by row, the step and the joint-limit projection
of :func:`volcap.body.skeleton.clamp_pose`, all in one numba call per start pose.
"""

from __future__ import annotations

import numpy as np

from volcap.jit import njit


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
def _clamp(rots, kind, locked, limit, hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist):
    for j in range(1, rots.shape[0]):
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
                    R = (R @ Tz.T) @ _rot(0.0, 0.0, 1.0, np.sign(t) * twist[j])
        rots[j] = R


@njit(cache=True)
def _fk(root, rots, offsets, parent):
    n = rots.shape[0]
    pos = np.empty((n, 3))
    W = np.empty((n, 3, 3))
    pos[0] = root
    W[0] = rots[0]
    for j in range(1, n):
        p = parent[j]
        W[j] = W[p] @ rots[j]
        pos[j] = pos[p] + W[j] @ offsets[j]
    return pos, W


@njit(cache=True)
def _caps(pos, radii, parent, end_mask):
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
def _closest(x, a, b, s):
    """Closest point of segment ``s`` (rows of a, b) to x: (cx, cy, cz, distance)."""
    abx, aby, abz = b[s, 0] - a[s, 0], b[s, 1] - a[s, 1], b[s, 2] - a[s, 2]
    L2 = max(abx * abx + aby * aby + abz * abz, 1e-12)
    t = ((x[0] - a[s, 0]) * abx + (x[1] - a[s, 1]) * aby + (x[2] - a[s, 2]) * abz) / L2
    t = min(1.0, max(0.0, t))
    cx, cy, cz = a[s, 0] + t * abx, a[s, 1] + t * aby, a[s, 2] + t * abz
    d = np.sqrt((x[0] - cx) ** 2 + (x[1] - cy) ** 2 + (x[2] - cz) ** 2)
    return cx, cy, cz, d


@njit(cache=True)
def _row(x, joint, n, pos, W, parent, dof_joint, dof_axis, anc, scale, J):
    """J[:] = scale * d(n . x)/d(params) for a point x rigidly attached to ``joint``."""
    J[0] = scale * n[0]
    J[1] = scale * n[1]
    J[2] = scale * n[2]
    r0 = x - pos[0]
    J[3] = scale * (r0[1] * n[2] - r0[2] * n[1])
    J[4] = scale * (r0[2] * n[0] - r0[0] * n[2])
    J[5] = scale * (r0[0] * n[1] - r0[1] * n[0])
    for d in range(dof_joint.shape[0]):
        j = dof_joint[d]
        if not anc[joint, j]:
            J[6 + d] = 0.0
            continue
        ax = dof_axis[d]
        w0, w1, w2 = W[j, 0, ax], W[j, 1, ax], W[j, 2, ax]
        pj = parent[j]
        rx, ry, rz = x[0] - pos[pj, 0], x[1] - pos[pj, 1], x[2] - pos[pj, 2]
        vx, vy, vz = w1 * rz - w2 * ry, w2 * rx - w0 * rz, w0 * ry - w1 * rx
        J[6 + d] = scale * (vx * n[0] + vy * n[1] + vz * n[2])


@njit(cache=True)
def _accumulate(A, g, J, r, P):
    for p in range(P):
        jp = J[p]
        if jp == 0.0:
            continue
        g[p] += jp * r
        for p2 in range(p, P):
            A[p, p2] += jp * J[p2]


@njit(cache=True)
def _signed(y, inside, origin, pitch, voxels):
    """Signed inside distance and its gradient at one point (see data.signed_inside)."""
    g = np.zeros(3)
    i = int(np.rint((y[0] - origin[0]) / pitch))
    j = int(np.rint((y[1] - origin[1]) / pitch))
    k = int(np.rint((y[2] - origin[2]) / pitch))
    nx, ny, nz = inside.shape
    if 1 <= i < nx - 1 and 1 <= j < ny - 1 and 1 <= k < nz - 1 and inside[i, j, k] > 0:
        g[0] = (inside[i + 1, j, k] - inside[i - 1, j, k]) / (2 * pitch)
        g[1] = (inside[i, j + 1, k] - inside[i, j - 1, k]) / (2 * pitch)
        g[2] = (inside[i, j, k + 1] - inside[i, j, k - 1]) / (2 * pitch)
        return inside[i, j, k] - 0.5 * pitch, g
    best, bi = 1e18, -1
    for v in range(voxels.shape[0]):
        d2 = (y[0] - voxels[v, 0]) ** 2 + (y[1] - voxels[v, 1]) ** 2 + (y[2] - voxels[v, 2]) ** 2
        if d2 < best:
            best, bi = d2, v
    if bi < 0:
        return 0.0, g
    d = np.sqrt(best)
    if d > 1e-9:
        for q in range(3):
            g[q] = -(y[q] - voxels[bi, q]) / d
    return -d, g


@njit(cache=True)
def _normal_eq(root, rots, offsets, radii, parent, end_mask, dof_joint, dof_axis, anc,
               voxels, av, skel, ak, inside, origin, pitch, prior_idx, prior_tgt, prior_w, w, nsamp):
    """Cost, data sum of squares and count, J^T J, J^T r at a pose."""
    P = 6 + dof_joint.shape[0]
    A = np.zeros((P, P))
    g = np.zeros(P)
    J = np.zeros(P)
    pos, W = _fk(root, rots, offsets, parent)
    a, b = _caps(pos, radii, parent, end_mask)
    nb = a.shape[0]
    cost = 0.0
    data_ss = 0.0
    nd = 0
    n = np.zeros(3)
    bc = np.zeros(3)
    y = np.zeros(3)
    # hull voxels explained by an allowed capsule
    nv = voxels.shape[0]
    if nv:
        sc = w[0] / np.sqrt(nv)
        for i in range(nv):
            x = voxels[i]
            best, bs = 1e18, -1
            bd = 0.0
            for s in range(nb):
                if not av[i, s]:
                    continue
                cx, cy, cz, d = _closest(x, a, b, s)
                e = d - radii[s + 1]
                if e < best:
                    best, bs, bd = e, s, d
                    bc[0], bc[1], bc[2] = cx, cy, cz
            nd += 1
            if bs < 0 or best <= 0:
                continue
            r = sc * best
            cost += r * r
            data_ss += r * r
            for q in range(3):
                n[q] = (x[q] - bc[q]) / max(bd, 1e-9)
            _row(bc, bs + 1, n, pos, W, parent, dof_joint, dof_axis, anc, -sc, J)
            _accumulate(A, g, J, r, P)
    # capsule axes inside the hull
    sc = w[1] / np.sqrt(nb * nsamp)
    for s in range(nb):
        for k in range(nsamp):
            t = (k + 0.5) / nsamp
            for q in range(3):
                y[q] = a[s, q] + t * (b[s, q] - a[s, q])
            sd, gr = _signed(y, inside, origin, pitch, voxels)
            nd += 1
            e = w[4] * radii[s + 1] - sd
            if e <= 0:
                continue
            r = sc * e
            cost += r * r
            data_ss += r * r
            _row(y, s + 1, gr, pos, W, parent, dof_joint, dof_axis, anc, -sc, J)
            _accumulate(A, g, J, r, P)
    # labelled skeleton points on an allowed axis
    ns = skel.shape[0]
    if ns:
        sc = w[2] / np.sqrt(ns)
        for i in range(ns):
            x = skel[i]
            best, bs = 1e18, -1
            for s in range(nb):
                if not ak[i, s]:
                    continue
                cx, cy, cz, d = _closest(x, a, b, s)
                if d < best:
                    best, bs = d, s
                    bc[0], bc[1], bc[2] = cx, cy, cz
            nd += 1
            if bs < 0:
                continue
            r = sc * best
            cost += r * r
            data_ss += r * r
            for q in range(3):
                n[q] = (x[q] - bc[q]) / max(best, 1e-9)
            _row(bc, bs + 1, n, pos, W, parent, dof_joint, dof_axis, anc, -sc, J)
            _accumulate(A, g, J, r, P)
    # weak prior towards the polyline joints
    npr = prior_idx.shape[0]
    if npr:
        for i in range(npr):
            sc = w[3] * prior_w[i] / np.sqrt(npr)
            jj = prior_idx[i]
            for q in range(3):
                n[:] = 0.0
                n[q] = 1.0
                r = sc * (pos[jj, q] - prior_tgt[i, q])
                cost += r * r
                _row(pos[jj], jj, n, pos, W, parent, dof_joint, dof_axis, anc, sc, J)
                _accumulate(A, g, J, r, P)
    for p in range(P):
        for p2 in range(p):
            A[p, p2] = A[p2, p]
    return cost, data_ss, nd, A, g


@njit(cache=True)
def _apply(root, rots, delta, dof_joint, dof_axis, kind, locked, limit, hinge_ax, hinge_sign,
           hinge_lo, hinge_hi, twist):
    r2 = rots.copy()
    root2 = root + delta[0:3]
    ang = np.sqrt(delta[3] ** 2 + delta[4] ** 2 + delta[5] ** 2)
    r2[0] = _rot(delta[3], delta[4], delta[5], ang) @ r2[0]
    acc = np.zeros((rots.shape[0], 3))
    for d in range(dof_joint.shape[0]):
        acc[dof_joint[d], dof_axis[d]] += delta[6 + d]
    for j in range(1, rots.shape[0]):
        v = acc[j]
        ang = np.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)
        if ang > 0:
            r2[j] = r2[j] @ _rot(v[0], v[1], v[2], ang)
    _clamp(r2, kind, locked, limit, hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist)
    return root2, r2


@njit(cache=True)
def lm_fit_kernel(root, rots, offsets, radii, parent, end_mask, dof_joint, dof_axis, anc,
                  kind, locked, limit, hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist,
                  voxels, av, skel, ak, inside, origin, pitch, prior_idx, prior_tgt, prior_w, w,
                  nsamp, iterations, damping, tol):
    """Levenberg-Marquardt from (root, rots); returns root, rots, cost, data RMS, iterations."""
    rots = rots.copy()
    _clamp(rots, kind, locked, limit, hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist)
    cost, dss, nd, A, g = _normal_eq(root, rots, offsets, radii, parent, end_mask, dof_joint,
                                     dof_axis, anc, voxels, av, skel, ak, inside, origin, pitch,
                                     prior_idx, prior_tgt, prior_w, w, nsamp)
    lam = damping
    P = A.shape[0]
    it = 0
    for it in range(1, iterations + 1):
        improved = False
        rel = 0.0
        for _ in range(4):
            M = A.copy()
            for p in range(P):
                M[p, p] += lam * (A[p, p] + 1e-6)
            delta = np.linalg.solve(M, -g)
            root2, rots2 = _apply(root, rots, delta, dof_joint, dof_axis, kind, locked, limit,
                                  hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist)
            c2, d2, n2, A2, g2 = _normal_eq(root2, rots2, offsets, radii, parent, end_mask,
                                            dof_joint, dof_axis, anc, voxels, av, skel, ak,
                                            inside, origin, pitch, prior_idx, prior_tgt, prior_w,
                                            w, nsamp)
            if c2 < cost:
                rel = (cost - c2) / max(cost, 1e-12)
                root, rots, cost, dss, nd, A, g = root2, rots2, c2, d2, n2, A2, g2
                lam = max(lam / 3.0, 1e-6)
                improved = True
                break
            lam *= 5.0
        if not improved or rel < tol:
            break
    rms = np.sqrt(dss / max(nd, 1) * 3.0)
    return root, rots, cost, rms, it
