"""Numba kernels of the skeleton's per-branch tables (private; see :mod:`volcap.skeleton.skeletonize`).

Paper sections 2.3.2a and 2.4: every branch's points, radii and length, the
voxels each branch owns, and the extremity of every free end found in them.
Floats are computed as the numpy code they replaced computed them (numpy's
pairwise summation for lengths, integer arithmetic where the numpy code's
floats held integers), so the tables are bit-identical to it; the one float
test that BLAS rounds row by row is left to numpy (:func:`decided_tip`).
"""

from __future__ import annotations

import numpy as np

from volcap.jit import njit

from volcap.skeleton._trace_kernel import END, JUNCTION, LOOP, grid_coords


@njit(cache=True)
def _block_sum(a, lo, n):
    # One leaf of numpy's pairwise summation (n <= 128): 8 partial sums.
    if n < 8:
        res = 0.0
        for i in range(n):
            res += a[lo + i]
        return res
    r0, r1, r2, r3 = a[lo], a[lo + 1], a[lo + 2], a[lo + 3]
    r4, r5, r6, r7 = a[lo + 4], a[lo + 5], a[lo + 6], a[lo + 7]
    i = 8
    m = n - n % 8
    while i < m:
        r0 += a[lo + i]
        r1 += a[lo + i + 1]
        r2 += a[lo + i + 2]
        r3 += a[lo + i + 3]
        r4 += a[lo + i + 4]
        r5 += a[lo + i + 5]
        r6 += a[lo + i + 6]
        r7 += a[lo + i + 7]
        i += 8
    res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    while i < n:
        res += a[lo + i]
        i += 1
    return res


@njit(cache=True)
def _pairwise_sum(a, lo, n):
    # numpy's pairwise summation (``np.add.reduce`` of a contiguous float64
    # array: 8 partial sums up to 128 items, the two halves summed apart above),
    # so that a branch length equals ``np.linalg.norm(np.diff(p, axis=0),
    # axis=1).sum()`` bit for bit. Iterative: numba does not cache recursion.
    if n <= 128:
        return _block_sum(a, lo, n)
    # Post-order walk of the halving tree; the leaves come left to right, and
    # each pair of subtotals is added as the recursion would add them.
    seg_lo = np.empty(64, np.int64)
    seg_n = np.empty(64, np.int64)
    seg_state = np.empty(64, np.int64)
    vals = np.empty(64)
    top = 0
    nv = 0
    seg_lo[0], seg_n[0], seg_state[0] = lo, n, 0
    top = 1
    while top > 0:
        t = top - 1
        cn = seg_n[t]
        if cn <= 128:
            vals[nv] = _block_sum(a, seg_lo[t], cn)
            nv += 1
            top -= 1
            continue
        n2 = cn // 2
        n2 -= n2 % 8
        if seg_state[t] == 0:
            seg_state[t] = 1
            seg_lo[top], seg_n[top], seg_state[top] = seg_lo[t], n2, 0
            top += 1
        elif seg_state[t] == 1:
            seg_state[t] = 2
            seg_lo[top], seg_n[top], seg_state[top] = seg_lo[t] + n2, cn - n2, 0
            top += 1
        else:
            nv -= 1
            vals[nv - 1] = vals[nv - 1] + vals[nv]
            top -= 1
    return vals[0]


@njit(cache=True)
def branch_tables(pc, pstart, ends, ejs, jv, jstart, path_sq, jrad, origin, pitch):
    """Junction centres and every branch's points, radii and length (paper 2.3.2a).

    ``pc`` holds the branch voxels (``path_start`` splits them), ``path_sq``
    their squared depth (float64), ``jv``/``jstart`` the junction clusters'
    voxels and ``jrad`` their radii (metres). A branch's points run from the
    centre of the cluster at its first end, through its voxel centres, to the
    cluster at its other end; a closed loop of more than two voxels repeats
    its first point. Returns ``(junction_points, points, radii, start, length)``,
    the points and radii of branch ``b`` being rows ``start[b]:start[b + 1]``.
    """
    nj = jstart.shape[0] - 1
    jpts = np.empty((nj, 3))
    for j in range(nj):
        cnt = jstart[j + 1] - jstart[j]
        for k in range(3):
            s = 0
            for q in range(jstart[j], jstart[j + 1]):
                s += jv[q, k]
            # the mean of integers is exact in any summation order
            jpts[j, k] = origin[k] + (s / cnt) * pitch
    nb = pstart.shape[0] - 1
    bstart = np.zeros(nb + 1, np.int64)
    for b in range(nb):
        n = pstart[b + 1] - pstart[b]
        n += (ends[b, 0] == JUNCTION) + (ends[b, 1] == JUNCTION)
        if ends[b, 0] == LOOP and n > 2:
            n += 1
        bstart[b + 1] = bstart[b] + n
    pts = np.empty((bstart[nb], 3))
    rad = np.empty(bstart[nb])
    length = np.empty(nb)
    steps = np.empty(bstart[nb])
    for b in range(nb):
        m = bstart[b]
        if ends[b, 0] == JUNCTION:
            pts[m] = jpts[ejs[b, 0]]
            rad[m] = jrad[ejs[b, 0]]
            m += 1
        for q in range(pstart[b], pstart[b + 1]):
            for k in range(3):
                pts[m, k] = origin[k] + np.float64(pc[q, k]) * pitch
            rad[m] = np.sqrt(path_sq[q]) * pitch
            m += 1
        if ends[b, 1] == JUNCTION:
            pts[m] = jpts[ejs[b, 1]]
            rad[m] = jrad[ejs[b, 1]]
            m += 1
        if m < bstart[b + 1]:  # a loop closes on its first point
            pts[m] = pts[bstart[b]]
            rad[m] = rad[bstart[b]]
        n = bstart[b + 1] - bstart[b]
        for i in range(n - 1):
            p, q = bstart[b] + i, bstart[b] + i + 1
            dx = pts[q, 0] - pts[p, 0]
            dy = pts[q, 1] - pts[p, 1]
            dz = pts[q, 2] - pts[p, 2]
            steps[i] = np.sqrt(dx * dx + dy * dy + dz * dz)
        length[b] = _pairwise_sum(steps, 0, n - 1) if n > 1 else 0.0
    return jpts, pts, rad, bstart, length


@njit(cache=True)
def _tip_root(path, rad, back):
    # The root: ``back`` end radii (at least one voxel) before the free end
    # along the path, as np.searchsorted on the path's cumulative length.
    n = path.shape[0]
    arc = np.empty(n)
    arc[0] = 0.0
    total = 0.0
    for i in range(1, n):
        d2 = 0
        for k in range(3):
            d = path[i, k] - path[i - 1, k]
            d2 += d * d
        total += np.sqrt(np.float64(d2))
        arc[i] = total
    reach_back = back * rad
    x = arc[n - 1] - (reach_back if reach_back > 1.0 else 1.0)
    r = 0
    while r < n and arc[r] < x:  # side "left"
        r += 1
    return min(max(r - 1, 0), n - 1)


@njit(cache=True)
def _nearer_before(v, path, r, step):
    """Some voxel of ``path[:r]`` is strictly nearer to ``v`` than all of ``path[r:]``.

    A path voxel at distance D from ``v`` lets the scan skip the voxels up to
    (D - E) / s - 1 steps further, E being the distance to ``path[r:]`` and s
    the longest step between consecutive voxels of ``path[:r]`` (sqrt 3 on a
    traced branch): none of them can be nearer than E. The answer is that of
    the full scan; only stretches far from ``v`` are skipped.
    """
    n = path.shape[0]
    d_end = np.iinfo(np.int64).max
    for p in range(r, n):
        d2 = 0
        for k in range(3):
            d = v[k] - path[p, k]
            d2 += d * d
        d_end = min(d_end, d2)
    e = np.sqrt(np.float64(d_end))
    p = 0
    while p < r:
        d2 = 0
        for k in range(3):
            d = v[k] - path[p, k]
            d2 += d * d
        if d2 < d_end:
            return True
        if step == 0.0:
            return False  # every voxel before the root is this one
        skip = int((np.sqrt(np.float64(d2)) - e) / step) - 1
        p += max(skip, 1)
    return False


@njit(cache=True)
def _end_tip(path, owned, cand, r, cap_vox, surface_vox, out):
    # One free end, as volcap.skeleton.skeletonize.free_end_tip computes it,
    # with ``path`` running towards the free end and ``r`` its root. Returns 0
    # (the end voxel), 1 (``out`` holds the tip) or 2 (undecided, see below).
    # ``cand`` (one per owned voxel) says which lie beyond the root's plane;
    # empty, the kernel decides from the exact integer dot product with the
    # end's direction. The numpy code tests the sign of a float dot product
    # with the unit direction, which is the exact sign unless that is 0, where
    # rounding decides (and BLAS rounds differently from row to row): if such
    # a voxel would count, the answer is 2 and numpy's own test is needed.
    n = path.shape[0]
    for k in range(3):
        out[k] = path[n - 1, k]
    m = owned.shape[0]
    if m == 0:
        return 0
    t2 = 0
    for k in range(3):
        d = path[n - 1, k] - path[r, k]
        t2 += d * d
    nt = np.sqrt(np.float64(t2))
    sd = np.empty(m, np.int64)
    amb = np.zeros(m, np.bool_)
    idx = np.empty(m, np.int64)
    c = 0
    for i in range(m):
        dot = 0
        d2 = 0
        for k in range(3):
            d = owned[i, k] - path[r, k]
            dot += d * (path[n - 1, k] - path[r, k])
            d2 += d * d
        if cand.shape[0]:
            if not cand[i]:
                continue
        elif nt > 0 and dot < 0:
            continue
        else:
            amb[c] = nt > 0 and dot == 0
        sd[c] = d2
        idx[c] = i
        c += 1
    if c == 0:
        return 0
    step2 = 0  # the longest step along the path before the root (see _nearer_before)
    for p in range(1, r):
        d2 = 0
        for k in range(3):
            d = path[p, k] - path[p - 1, k]
            d2 += d * d
        step2 = max(step2, d2)
    step = np.sqrt(np.float64(step2))
    # Farthest first (sqrt is monotonic); only those within cap_vox of the
    # farthest that passes the test below count, so few are tested. Ties in
    # any order: the voxels counted are a set.
    order = np.argsort(-sd[:c])
    best = -1.0
    found = False
    acc = np.zeros(3, np.int64)
    cnt = 0
    for q in range(c):
        i = order[q]
        dist = np.sqrt(np.float64(sd[i]))
        if found and dist < best - cap_vox:
            break
        if r > 0 and _nearer_before(owned[idx[i]], path, r, step):
            continue  # nearer to the path before the root than to the path beyond it
        if amb[i]:
            return 2
        if not found:
            found = True
            best = dist
        for k in range(3):
            acc[k] += owned[idx[i], k]
        cnt += 1
    if not found:
        return 0
    tip = np.empty(3)
    dd = np.empty(3)
    for k in range(3):
        tip[k] = acc[k] / cnt  # the mean of integers: exact sums in any order
        dd[k] = tip[k] - path[r, k]
    reach = np.sqrt(dd[0] * dd[0] + dd[1] * dd[1] + dd[2] * dd[2])
    if reach < nt or reach == 0.0:  # never shorter than the skeleton's own end
        return 0
    f = surface_vox / reach
    for k in range(3):
        out[k] = tip[k] + dd[k] * f
    return 1


@njit(cache=True)
def owned_and_tips(owner, obj, pc, pstart, ends, end_rad, back, cap_vox, surface_vox):
    """Voxels owned by each branch and the extremity of every free end (paper 2.4).

    ``owner`` is the owner grid (3-D), ``obj`` the flat positions of the object's
    voxels (ascending; every owned voxel is one), ``pc``/``pstart`` the branch
    voxels, ``ends`` the end codes and ``end_rad`` the local radius at each end.

    Returns
    -------
    n_voxels : (n_branches,) int64, owned voxels per branch.
    tips : (n_branches, 2, 3) float64, per branch and end the tip in voxel indices.
    status : (n_branches, 2) int64, -1 not a free end, 0 the end voxel, 1 a tip
        found in the owned volume, 2 undecided (:func:`decided_tip` finishes it).
    roots : (n_branches, 2) int64, the root's index on the path towards the end.
    owned, owned_start : the owned voxels (raster order) of the branches with a
        free end, branch ``b``'s being rows ``owned_start[b]:owned_start[b + 1]``.
    """
    nb = pstart.shape[0] - 1
    own = owner.reshape(-1)
    counts = np.zeros(nb, np.int64)
    need = np.zeros(nb, np.bool_)
    for b in range(nb):
        need[b] = ends[b, 0] == END or ends[b, 1] == END
    for i in range(obj.shape[0]):
        o = own[obj[i]]
        if 0 <= o < nb:
            counts[o] += 1
    ostart = np.zeros(nb + 1, np.int64)
    for b in range(nb):
        ostart[b + 1] = ostart[b] + (counts[b] if need[b] else 0)
    fill = ostart[:-1].copy()
    owned = np.empty((ostart[nb], 3), np.int64)
    ocoords = grid_coords(owner.shape, obj)
    for i in range(obj.shape[0]):
        o = own[obj[i]]
        if 0 <= o < nb and need[o]:
            q = fill[o]
            owned[q, 0], owned[q, 1], owned[q, 2] = ocoords[i, 0], ocoords[i, 1], ocoords[i, 2]
            fill[o] = q + 1
    tips = np.zeros((nb, 2, 3))
    status = np.full((nb, 2), -1, np.int64)
    roots = np.zeros((nb, 2), np.int64)
    no_cand = np.zeros(0, np.bool_)
    for b in range(nb):
        s, e = pstart[b], pstart[b + 1]
        for side in range(2):
            if ends[b, side] != END:
                continue
            path = np.empty((e - s, 3), np.int64)  # towards this end
            for i in range(e - s):
                q = s + i if side == 1 else e - 1 - i
                path[i, 0], path[i, 1], path[i, 2] = pc[q, 0], pc[q, 1], pc[q, 2]
            r = _tip_root(path, end_rad[b, side], back)
            roots[b, side] = r
            status[b, side] = _end_tip(path, owned[ostart[b]:ostart[b + 1]], no_cand, r,
                                       cap_vox, surface_vox, tips[b, side])
    return counts, tips, status, roots, owned, ostart


@njit(cache=True)
def decided_tip(path, owned, cand, r, cap_vox, surface_vox):
    """An undecided tip of :func:`owned_and_tips`, with ``cand`` (which owned
    voxels lie beyond the root's plane) decided by the caller: ``(status, tip)``."""
    out = np.empty(3)
    status = _end_tip(path, owned, cand, r, cap_vox, surface_vox, out)
    return status, out
