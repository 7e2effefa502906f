"""Compiled Levenberg-Marquardt of the body fit (private; see :mod:`volcap.body.fit`).

The same residuals and Jacobian as :func:`volcap.body.fit.residuals`, the step and
the joint-limit projection of :func:`volcap.body.skeleton.clamp_pose`, all in one
numba call per start pose.

J^T J is not built row by row. Every residual is ``n . x`` of a point ``x`` rigidly
attached to one joint, moved along a unit direction ``n``, and every parameter
moves such a point by a twist (``v``, ``w``): a rotation about the world axis ``w``
through a pivot ``p`` (``v = p x w``) or a root translation (``w = 0``). Its
Jacobian entry is ``v . n + w . (x x n)``: the twist applied to the 6-vector
``z = (n, x x n)`` (the point's line in Plücker coordinates). So the kernel sums
``z z^T`` (6 x 6) and ``r z`` per joint while it walks the residuals, and forms
``J^T J = sum_j T_j (sum z z^T) T_j^T`` once per evaluation, ``T_j`` the twists of
the parameters that move joint ``j``: 27 multiply-adds per residual instead of one
per pair of its 38 parameters.
"""

from __future__ import annotations

import numpy as np

from volcap.jit import njit

from volcap.body._pose_kernel import apply_step, capsule_axes, clamp_all, fk_kernel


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
def _twists(pos, W, parent, dof_joint, dof_axis):
    """(P, 6): per parameter (v, w); a point x moving along n changes by v.n + w.(x x n)."""
    P = 6 + dof_joint.shape[0]
    T = np.zeros((P, 6))
    for i in range(3):
        T[i, i] = 1.0
    px, py, pz = pos[0, 0], pos[0, 1], pos[0, 2]
    # p x e_i for the root's rotations about the world axes through the root
    T[3, 1], T[3, 2] = pz, -py
    T[4, 0], T[4, 2] = -pz, px
    T[5, 0], T[5, 1] = py, -px
    for i in range(3):
        T[3 + i, 3 + i] = 1.0
    for d in range(dof_joint.shape[0]):
        j = dof_joint[d]
        ax = dof_axis[d]
        w0, w1, w2 = W[j, 0, ax], W[j, 1, ax], W[j, 2, ax]
        pj = parent[j]
        px, py, pz = pos[pj, 0], pos[pj, 1], pos[pj, 2]
        T[6 + d, 0] = py * w2 - pz * w1
        T[6 + d, 1] = pz * w0 - px * w2
        T[6 + d, 2] = px * w1 - py * w0
        T[6 + d, 3], T[6 + d, 4], T[6 + d, 5] = w0, w1, w2
    return T


@njit(cache=True, fastmath=True)
def _add(Z, G, grp, x0, x1, x2, n0, n1, n2, s, r):
    """Add the residual ``r`` of the point x, moving along n, with Jacobian scale ``s``,
    to the sums of its group ``grp``: z z^T (upper triangle) and r z."""
    z0, z1, z2 = s * n0, s * n1, s * n2
    z3, z4, z5 = s * (x1 * n2 - x2 * n1), s * (x2 * n0 - x0 * n2), s * (x0 * n1 - x1 * n0)
    G[grp, 0] += r * z0
    G[grp, 1] += r * z1
    G[grp, 2] += r * z2
    G[grp, 3] += r * z3
    G[grp, 4] += r * z4
    G[grp, 5] += r * z5
    Z[grp, 0] += z0 * z0
    Z[grp, 1] += z0 * z1
    Z[grp, 2] += z0 * z2
    Z[grp, 3] += z0 * z3
    Z[grp, 4] += z0 * z4
    Z[grp, 5] += z0 * z5
    Z[grp, 6] += z1 * z1
    Z[grp, 7] += z1 * z2
    Z[grp, 8] += z1 * z3
    Z[grp, 9] += z1 * z4
    Z[grp, 10] += z1 * z5
    Z[grp, 11] += z2 * z2
    Z[grp, 12] += z2 * z3
    Z[grp, 13] += z2 * z4
    Z[grp, 14] += z2 * z5
    Z[grp, 15] += z3 * z3
    Z[grp, 16] += z3 * z4
    Z[grp, 17] += z3 * z5
    Z[grp, 18] += z4 * z4
    Z[grp, 19] += z4 * z5
    Z[grp, 20] += z5 * z5


@njit(cache=True, fastmath=True)
def _assemble(Z, G, group_parent, param_group, param_joint, T, chain, chain_n):
    """J^T J and J^T r from the per-group sums (module docstring).

    A group is the root or one joint with degrees of freedom; a residual belongs to
    the deepest group that moves its point. Parameters p and q (q's group below or
    at p's) share exactly the residuals of q's group's subtree, so
    ``(J^T J)[p, q] = T_p S T_q^T`` with S the subtree's sum of z z^T.
    """
    ng = Z.shape[0]
    for k in range(ng - 1, 0, -1):  # parents come before their children
        pg = group_parent[k]
        for e in range(21):
            Z[pg, e] += Z[k, e]
        for e in range(6):
            G[pg, e] += G[k, e]
    P = T.shape[0]
    A = np.zeros((P, P))
    g = np.zeros(P)
    S = np.empty((6, 6))
    U = np.empty(6)
    for q in range(P):
        k = param_group[q]
        e = 0
        for a in range(6):
            for b in range(a, 6):
                S[a, b] = Z[k, e]
                S[b, a] = Z[k, e]
                e += 1
        Tq = T[q]
        gq = 0.0
        for a in range(6):
            U[a] = S[a, 0] * Tq[0] + S[a, 1] * Tq[1] + S[a, 2] * Tq[2] + S[a, 3] * Tq[3] + \
                S[a, 4] * Tq[4] + S[a, 5] * Tq[5]
            gq += Tq[a] * G[k, a]
        g[q] = gq
        j = param_joint[q]
        for i in range(chain_n[j]):
            p = chain[j, i]
            if p > q:
                break
            Tp = T[p]
            v = Tp[0] * U[0] + Tp[1] * U[1] + Tp[2] * U[2] + Tp[3] * U[3] + Tp[4] * U[4] + \
                Tp[5] * U[5]
            A[p, q] = v
            A[q, p] = v
    return A, g


@njit(cache=True)
def _nearest(y, vs):
    """Index of the voxel of ``vs`` (sorted by x) nearest to y, and its squared distance."""
    n = vs.shape[0]
    lo, hi = 0, n
    while lo < hi:
        mid = (lo + hi) // 2
        if vs[mid, 0] < y[0]:
            lo = mid + 1
        else:
            hi = mid
    best, bi = 1e18, -1
    for i in range(lo, n):
        dx = vs[i, 0] - y[0]
        if dx * dx >= best:
            break
        d2 = dx * dx + (vs[i, 1] - y[1]) ** 2 + (vs[i, 2] - y[2]) ** 2
        if d2 < best:
            best, bi = d2, i
    for i in range(lo - 1, -1, -1):
        dx = vs[i, 0] - y[0]
        if dx * dx >= best:
            break
        d2 = dx * dx + (vs[i, 1] - y[1]) ** 2 + (vs[i, 2] - y[2]) ** 2
        if d2 < best:
            best, bi = d2, i
    return bi, best


@njit(cache=True)
def _signed(y, inside, origin, pitch, vs, g):
    """Signed inside distance at one point, its gradient into ``g`` (see data.signed_inside).

    ``vs``: the subsampled hull voxels sorted by x (the outside distance is to them)."""
    g[0], g[1], g[2] = 0.0, 0.0, 0.0
    i = int(np.rint((y[0] - origin[0]) / pitch))
    j = int(np.rint((y[1] - origin[1]) / pitch))
    k = int(np.rint((y[2] - origin[2]) / pitch))
    nx, ny, nz = inside.shape
    if 1 <= i < nx - 1 and 1 <= j < ny - 1 and 1 <= k < nz - 1 and inside[i, j, k] > 0:
        g[0] = (inside[i + 1, j, k] - inside[i - 1, j, k]) / (2 * pitch)
        g[1] = (inside[i, j + 1, k] - inside[i, j - 1, k]) / (2 * pitch)
        g[2] = (inside[i, j, k + 1] - inside[i, j, k - 1]) / (2 * pitch)
        return inside[i, j, k] - 0.5 * pitch
    bi, best = _nearest(y, vs)
    if bi < 0:
        return 0.0
    d = np.sqrt(best)
    if d > 1e-9:
        for q in range(3):
            g[q] = -(y[q] - vs[bi, q]) / d
    return -d


@njit(cache=True)
def _is_flat(sections, j):
    """Whether the bone ending at joint ``j`` has a section that is not round."""
    return sections[j, 0] != sections[j, 1] or sections[j, 2] != 0.0


@njit(cache=True)
def _section_excess(dx, dy, dz, W, j, sections, g):
    """``volcap.body.skeleton.section_excess`` of one point, offset (dx, dy, dz) from its
    closest axis point, for the bone ending at joint ``j``; its gradient into ``g``."""
    w, h, f = sections[j, 0], sections[j, 1], sections[j, 2]
    u = dx * W[j, 0, 0] + dy * W[j, 1, 0] + dz * W[j, 2, 0]
    v = dx * W[j, 0, 1] + dy * W[j, 1, 1] + dz * W[j, 2, 1] + f
    z = dx * W[j, 0, 2] + dy * W[j, 1, 2] + dz * W[j, 2, 2]
    dn = max(np.sqrt(u * u + v * v + z * z), 1e-9)
    rho = max(np.sqrt(u * u / (w * w) + v * v / (h * h) + z * z / (h * h)), 1e-9)
    c0 = (1.0 - 1.0 / rho) / dn
    c1 = dn / (rho * rho * rho)
    gu = u * (c0 + c1 / (w * w))
    gv = v * (c0 + c1 / (h * h))
    gz = z * (c0 + c1 / (h * h))
    for q in range(3):
        g[q] = gu * W[j, q, 0] + gv * W[j, q, 1] + gz * W[j, q, 2]
    return dn * (1.0 - 1.0 / rho)


@njit(cache=True, fastmath=True)
def _nearest_allowed(pts_t, start, table, a, b, radii, use_radius, best, bseg, sections, W):
    """Per point, the allowed segment whose axis (minus its radius with ``use_radius``) is
    nearest: ``best`` (distance) and ``bseg`` (index, -1 if none).

    With ``use_radius``, a bone whose section is not round (``sections``, frames ``W``)
    measures the point's :func:`_section_excess` instead.

    Points (``pts_t``: coordinates by rows, (3, n)) are grouped by label code (code c owns
    columns ``start[c]:start[c + 1]``) and ``table[c, s]`` says whether code c allows
    segment s; segment-major loops over contiguous runs of each coordinate, without
    branches, are what the compiler turns into vector instructions. Segments are tried in
    index order with a strict ``<``, so ties go to the lowest index, as ``argmin`` does."""
    best[:] = 1e18
    bseg[:] = -1
    for s in range(a.shape[0]):
        ax, ay, az = a[s, 0], a[s, 1], a[s, 2]
        abx, aby, abz = b[s, 0] - ax, b[s, 1] - ay, b[s, 2] - az
        L2 = max(abx * abx + aby * aby + abz * abz, 1e-12)
        rad = radii[s + 1] if use_radius else 0.0
        flat = use_radius and _is_flat(sections, s + 1)
        j = s + 1
        ux, uy, uz = W[j, 0, 0], W[j, 1, 0], W[j, 2, 0]
        vx, vy, vz = W[j, 0, 1], W[j, 1, 1], W[j, 2, 1]
        zx, zy, zz = W[j, 0, 2], W[j, 1, 2], W[j, 2, 2]
        iw2 = 1.0 / (sections[j, 0] * sections[j, 0])
        ih2 = 1.0 / (sections[j, 1] * sections[j, 1])
        f = sections[j, 2]
        for c in range(table.shape[0]):
            if not table[c, s]:
                continue
            lo, hi = start[c], start[c + 1]
            x, y, z = pts_t[0, lo:hi], pts_t[1, lo:hi], pts_t[2, lo:hi]
            bs, bg = best[lo:hi], bseg[lo:hi]
            if flat:
                # _section_excess without its gradient, branch-free like the round loop
                for i in range(hi - lo):
                    px, py, pz = x[i] - ax, y[i] - ay, z[i] - az
                    t = min(1.0, max(0.0, (px * abx + py * aby + pz * abz) / L2))
                    dx, dy, dz = px - t * abx, py - t * aby, pz - t * abz
                    u = dx * ux + dy * uy + dz * uz
                    v = dx * vx + dy * vy + dz * vz + f
                    q = dx * zx + dy * zy + dz * zz
                    dn = np.sqrt(u * u + v * v + q * q)
                    rho = np.sqrt(u * u * iw2 + (v * v + q * q) * ih2)
                    e = dn - dn / max(rho, 1e-9)
                    nearer = e < bs[i]
                    bs[i] = e if nearer else bs[i]
                    bg[i] = s if nearer else bg[i]
                continue
            for i in range(hi - lo):
                px, py, pz = x[i] - ax, y[i] - ay, z[i] - az
                t = (px * abx + py * aby + pz * abz) / L2
                t = min(1.0, max(0.0, t))
                dx, dy, dz = px - t * abx, py - t * aby, pz - t * abz
                e = np.sqrt(dx * dx + dy * dy + dz * dz) - rad
                nearer = e < bs[i]
                bs[i] = e if nearer else bs[i]
                bg[i] = s if nearer else bg[i]


@njit(cache=True)
def _normal_eq(root, rots, offsets, radii, sections, parent, end_mask, dof_joint, dof_axis,
               tree, voxels, vstart, skel, kstart, table, inside, origin, pitch, vsorted,
               prior_idx, prior_tgt, prior_w, w, nsamp, limit, voxels_t, skel_t):
    """Cost, data sum of squares and count, J^T J, J^T r at a pose (``voxels_t``,
    ``skel_t``: ``voxels`` and ``skel`` transposed, C-contiguous).

    Stops as soon as the (growing) cost reaches ``limit``: such a step is rejected
    anyway; it then returns that partial cost and empty sums."""
    pos, W = fk_kernel(root, rots, offsets, parent)
    a, b = capsule_axes(pos, radii, parent, end_mask)
    nb = a.shape[0]
    chain, chain_n, joint_group, group_parent, param_group, param_joint = tree
    ng = group_parent.shape[0]
    Z = np.zeros((ng, 21))
    G = np.zeros((ng, 6))
    cost = 0.0
    data_ss = 0.0
    nd = 0
    y = np.zeros(3)
    gr = np.zeros(3)
    P = 6 + dof_joint.shape[0]
    # hull voxels explained by an allowed capsule
    nv = voxels.shape[0]
    if nv:
        sc = w[0] / np.sqrt(nv)
        best = np.empty(nv)
        bseg = np.empty(nv, np.int64)
        _nearest_allowed(voxels_t, vstart, table, a, b, radii, True, best, bseg, sections, W)
        nd += nv
        for i in range(nv):
            s = bseg[i]
            if s < 0 or best[i] <= 0:
                continue
            cx, cy, cz, d = _closest(voxels[i], a, b, s)
            r = sc * best[i]
            cost += r * r
            data_ss += r * r
            if _is_flat(sections, s + 1):
                # along the excess' gradient through the voxel (the same line's moment)
                _section_excess(voxels[i, 0] - cx, voxels[i, 1] - cy, voxels[i, 2] - cz, W,
                                s + 1, sections, gr)
                _add(Z, G, joint_group[s + 1], voxels[i, 0], voxels[i, 1], voxels[i, 2], gr[0],
                     gr[1], gr[2], -sc, r)
                continue
            dd = max(d, 1e-9)
            _add(Z, G, joint_group[s + 1], cx, cy, cz, (voxels[i, 0] - cx) / dd,
                 (voxels[i, 1] - cy) / dd, (voxels[i, 2] - cz) / dd, -sc, r)
        if cost >= limit:
            return cost, data_ss, nd, np.zeros((P, P)), np.zeros(P)
    # capsule axes inside the hull
    sc = w[1] / np.sqrt(nb * nsamp)
    for s in range(nb):
        for k in range(nsamp):
            t = (k + 0.5) / nsamp
            for q in range(3):
                y[q] = a[s, q] + t * (b[s, q] - a[s, q])
            sd = _signed(y, inside, origin, pitch, vsorted, gr)
            nd += 1
            e = w[4] * min(sections[s + 1, 0], sections[s + 1, 1]) - sd
            if e <= 0:
                continue
            r = sc * e
            cost += r * r
            data_ss += r * r
            _add(Z, G, joint_group[s + 1], y[0], y[1], y[2], gr[0], gr[1], gr[2], -sc, r)
    if cost >= limit:
        return cost, data_ss, nd, np.zeros((P, P)), np.zeros(P)
    # labelled skeleton points on an allowed axis
    ns = skel.shape[0]
    if ns:
        sc = w[2] / np.sqrt(ns)
        best = np.empty(ns)
        bseg = np.empty(ns, np.int64)
        _nearest_allowed(skel_t, kstart, table, a, b, radii, False, best, bseg, sections, W)
        nd += ns
        for i in range(ns):
            s = bseg[i]
            if s < 0:
                continue
            cx, cy, cz, d = _closest(skel[i], a, b, s)
            r = sc * d
            cost += r * r
            data_ss += r * r
            dd = max(d, 1e-9)
            _add(Z, G, joint_group[s + 1], cx, cy, cz, (skel[i, 0] - cx) / dd,
                 (skel[i, 1] - cy) / dd, (skel[i, 2] - cz) / dd, -sc, r)
        if cost >= limit:
            return cost, data_ss, nd, np.zeros((P, P)), np.zeros(P)
    # weak prior towards the polyline joints
    npr = prior_idx.shape[0]
    for i in range(npr):
        sc = w[3] * prior_w[i] / np.sqrt(npr)
        jj = prior_idx[i]
        for q in range(3):
            r = sc * (pos[jj, q] - prior_tgt[i, q])
            cost += r * r
            _add(Z, G, joint_group[jj], pos[jj, 0], pos[jj, 1], pos[jj, 2], 1.0 if q == 0 else 0.0,
                 1.0 if q == 1 else 0.0, 1.0 if q == 2 else 0.0, sc, r)
    if cost >= limit:
        return cost, data_ss, nd, np.zeros((P, P)), np.zeros(P)
    T = _twists(pos, W, parent, dof_joint, dof_axis)
    A, g = _assemble(Z, G, group_parent, param_group, param_joint, T, chain, chain_n)
    return cost, data_ss, nd, A, g


@njit(cache=True)
def normal_eq_kernel(root, rots, offsets, radii, sections, parent, end_mask, dof_joint, dof_axis,
                     tree, voxels, vstart, skel, kstart, table, inside, origin, pitch, vsorted,
                     prior_idx, prior_tgt, prior_w, w, nsamp, limit):
    """Cost, data sum of squares and count, J^T J and J^T r at one pose (``_normal_eq``)."""
    return _normal_eq(root, rots, offsets, radii, sections, parent, end_mask, dof_joint,
                      dof_axis, tree, voxels, vstart, skel, kstart, table, inside, origin, pitch,
                      vsorted, prior_idx, prior_tgt, prior_w, w, nsamp, limit,
                      np.ascontiguousarray(voxels.T), np.ascontiguousarray(skel.T))


@njit(cache=True, fastmath=True)
def _solve_spd(M, g):
    """-M^-1 g for a symmetric positive definite M (Cholesky, in place of M)."""
    P = M.shape[0]
    for j in range(P):
        d = M[j, j]
        for k in range(j):
            d -= M[j, k] * M[j, k]
        d = np.sqrt(max(d, 1e-300))
        M[j, j] = d
        for i in range(j + 1, P):
            v = M[i, j]
            for k in range(j):
                v -= M[i, k] * M[j, k]
            M[i, j] = v / d
    x = np.empty(P)
    for i in range(P):
        v = -g[i]
        for k in range(i):
            v -= M[i, k] * x[k]
        x[i] = v / M[i, i]
    for i in range(P - 1, -1, -1):
        v = x[i]
        for k in range(i + 1, P):
            v -= M[k, i] * x[k]
        x[i] = v / M[i, i]
    return x


@njit(cache=True)
def _lm(root, rots, offsets, radii, sections, parent, end_mask, dof_joint, dof_axis, tree,
        kind, locked, limit, hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist,
        voxels, vstart, skel, kstart, table, inside, origin, pitch, vsorted,
        prior_idx, prior_tgt, prior_w, w, nsamp, iterations, damping, tol, voxels_t, skel_t):
    """One Levenberg-Marquardt run from (root, rots): root, rots, cost, data RMS, data
    sum of squares, iterations and evaluations."""
    rots = rots.copy()
    clamp_all(rots, kind, locked, limit, hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist)
    cost, dss, nd, A, g = _normal_eq(root, rots, offsets, radii, sections, parent, end_mask,
                                     dof_joint, dof_axis, tree, voxels, vstart, skel, kstart,
                                     table, inside, origin, pitch, vsorted, prior_idx, prior_tgt,
                                     prior_w, w, nsamp, np.inf, voxels_t, skel_t)
    lam = damping
    P = A.shape[0]
    it = 0
    nev = 1
    for it in range(1, iterations + 1):
        improved = False
        rel = 0.0
        for _ in range(4):
            M = A.copy()
            for p in range(P):
                M[p, p] += lam * (A[p, p] + 1e-6)
            delta = _solve_spd(M, g)
            root2, rots2 = apply_step(root, rots, delta, dof_joint, dof_axis, kind, locked, limit,
                                  hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist)
            c2, d2, n2, A2, g2 = _normal_eq(root2, rots2, offsets, radii, sections, parent,
                                            end_mask, dof_joint, dof_axis, tree, voxels, vstart,
                                            skel, kstart, table, inside, origin, pitch, vsorted,
                                            prior_idx, prior_tgt, prior_w, w, nsamp, cost,
                                            voxels_t, skel_t)
            nev += 1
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
    return root, rots, cost, rms, dss, it, nev


@njit(cache=True)
def lm_fit_kernel(root, rots, offsets, radii, sections, parent, end_mask, dof_joint, dof_axis,
                  tree, kind, locked, limit, hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist,
                  voxels, vstart, skel, kstart, table, inside, origin, pitch, vsorted,
                  prior_idx, prior_tgt, prior_w, w, nsamp, iterations, damping, tol, restarts,
                  conf_t):
    """Levenberg-Marquardt from (root, rots), restarted (fresh damping) from where it
    stopped up to ``restarts`` times while that lowers the cost.

    ``voxels`` and ``skel`` are grouped by label code (``vstart``, ``kstart``: where each
    code's run starts, one entry more than codes), ``table[c, s]``: code c allows
    segment s. Returns root, rots, cost, data RMS, data sum of squares, iterations and
    evaluations of the last run kept, then the joint positions and confidence of its pose
    (``_confidence``, samples at ``conf_t``)."""
    voxels_t, skel_t = np.ascontiguousarray(voxels.T), np.ascontiguousarray(skel.T)
    root, rots, cost, rms, dss, it, nev = _lm(
        root, rots, offsets, radii, sections, parent, end_mask, dof_joint, dof_axis, tree, kind,
        locked, limit, hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist, voxels, vstart, skel,
        kstart, table, inside, origin, pitch, vsorted, prior_idx, prior_tgt, prior_w, w, nsamp,
        iterations, damping, tol, voxels_t, skel_t)
    for _ in range(restarts):
        root2, rots2, cost2, rms2, dss2, it2, nev2 = _lm(
            root, rots, offsets, radii, sections, parent, end_mask, dof_joint, dof_axis, tree,
            kind, locked, limit, hinge_ax, hinge_sign, hinge_lo, hinge_hi, twist, voxels, vstart,
            skel, kstart, table, inside, origin, pitch, vsorted, prior_idx, prior_tgt, prior_w,
            w, nsamp, iterations, damping, tol, voxels_t, skel_t)
        if cost2 >= cost:
            break
        root, rots, cost, rms, dss, it, nev = root2, rots2, cost2, rms2, dss2, it2, nev2
    pos, conf = _confidence(root, rots, offsets, radii, sections, parent, end_mask, skel,
                            kstart, table, inside, origin, pitch, vsorted, conf_t)
    return root, rots, cost, rms, dss, it, nev, pos, conf


@njit(cache=True)
def _confidence(root, rots, offsets, radii, sections, parent, end_mask, skel, kstart, table,
                inside, origin, pitch, vsorted, ts):
    """Joint positions and per-joint confidence (see ``volcap.body.fit._confidence``)."""
    pos, W = fk_kernel(root, rots, offsets, parent)
    a, b = capsule_axes(pos, radii, parent, end_mask)
    nb = a.shape[0]
    conf = np.ones(nb + 1)
    y = np.zeros(3)
    gr = np.zeros(3)
    near = np.zeros(nb, np.int64)
    ns = skel.shape[0]
    if ns:
        best = np.empty(ns)
        bseg = np.empty(ns, np.int64)
        _nearest_allowed(np.ascontiguousarray(skel.T), kstart, table, a, b, radii, False, best,
                         bseg, sections, W)
        for i in range(ns):
            if bseg[i] >= 0:
                near[bseg[i]] += 1
    for s in range(nb):
        k_in = 0
        for k in range(ts.shape[0]):
            t = ts[k]
            for q in range(3):
                y[q] = a[s, q] + t * (b[s, q] - a[s, q])
            if _signed(y, inside, origin, pitch, vsorted, gr) > -pitch:
                k_in += 1
        support = 1.0 if (ns == 0 or near[s] > 0) else 0.5
        conf[s + 1] = k_in / ts.shape[0] * support
    conf[0] = (conf[1] + conf[5] + conf[9]) / 3.0
    return pos, conf
