"""Numba kernels of the skeleton's topology (private; see :mod:`volcap.skeleton.tracing`
and :func:`volcap.skeleton.betti.sparse_betti_numbers`).

Paper section 2.3.1: tracing a one-voxel skeleton into branches and junction
clusters, and the Betti numbers of the skeleton (its loops, section 2.2). Each
kernel gives what the numpy code it replaced gave, in the same order wherever
the order reaches the result: neighbours in lexicographic offset order,
branches sorted by their first voxel. The work is proportional to the
skeleton's voxels (a few hundred, given as ``np.flatnonzero`` of the mask),
not to its box.
"""

from __future__ import annotations

import numpy as np

from volcap.jit import njit

#: End codes of :func:`trace_kernel` (``Trace.end_types`` spells them out).
END, JUNCTION, LOOP = 0, 1, 2


def _cube_elements():
    # The 8 vertices, 12 edges and 6 faces of a voxel's closed cube, each as
    # the set of voxels sharing it (a 27-bit mask over the 3x3x3 block, bit
    # 9*(dx+1) + 3*(dy+1) + (dz+1)) with its sign in V - E + F.
    def bit(a, b, c):
        return 1 << (9 * (a + 1) + 3 * (b + 1) + (c + 1))
    masks, signs = [], []
    for u in (0, 1):
        for v in (0, 1):
            for w in (0, 1):
                masks.append(sum(bit(a, b, c) for a in (u - 1, u) for b in (v - 1, v)
                                 for c in (w - 1, w)))
                signs.append(1)
    for axis in range(3):
        for u in (0, 1):
            for v in (0, 1):
                m = 0
                for p in (u - 1, u):
                    for q in (v - 1, v):
                        d = [p, q]
                        d.insert(axis, 0)
                        m |= bit(*d)
                masks.append(m)
                signs.append(-1)
        for side in (-1, 1):
            d = [0, 0]
            d.insert(axis, side)
            masks.append(bit(*d) | bit(0, 0, 0))
            signs.append(1)
    return np.array(masks, np.int64), np.array(signs, np.int64)


#: See :func:`_cube_elements`; bits 0-12 are the neighbours before a voxel in raster order.
CUBE_MASKS, CUBE_SIGNS = _cube_elements()
EARLIER = (1 << 13) - 1


@njit(cache=True)
def _offsets26():
    # Lexicographic (dx, dy, dz): the order the old neighbour lists had.
    off = np.empty((26, 3), np.int64)
    m = 0
    for a in range(-1, 2):
        for b in range(-1, 2):
            for c in range(-1, 2):
                if a != 0 or b != 0 or c != 0:
                    off[m, 0], off[m, 1], off[m, 2] = a, b, c
                    m += 1
    return off


@njit(cache=True)
def grid_coords(shape, flat):
    """(n, 3) indices of the ascending flat (C-order) positions ``flat`` in a grid of ``shape``.

    Walks the rows (x, y) upwards instead of dividing: an integer division
    costs more than the whole walk.
    """
    ny, nz = shape[1], shape[2]
    n = flat.shape[0]
    coords = np.empty((n, 3), np.int64)
    x, y, row = 0, 0, 0   # row: flat position of (x, y, 0)
    for i in range(n):
        v = flat[i]
        while v >= row + nz:
            row += nz
            y += 1
            if y == ny:
                y = 0
                x += 1
        coords[i, 0], coords[i, 1], coords[i, 2] = x, y, v - row
    return coords


@njit(cache=True, inline="always")
def _at(mf, nx, ny, nz, x, y, z):
    """Flat position of a True voxel at (x, y, z) of the flat C-order mask
    ``mf`` (shape ``nx, ny, nz``), or -1: outside the grid is empty."""
    # Written as early returns on scalars: numba compiles this several times
    # faster than a chained comparison on ``mask.shape`` and ``mask[x, y, z]``.
    if x < 0 or x >= nx or y < 0 or y >= ny or z < 0 or z >= nz:
        return -1
    v = (x * ny + y) * nz + z
    return v if mf[v] else -1


@njit(cache=True, inline="always")
def _rank(flat, v):
    """Index of flat position ``v`` in the ascending ``flat`` (binary search)."""
    lo, hi = 0, flat.shape[0]
    while lo < hi:
        mid = (lo + hi) >> 1
        if flat[mid] < v:
            lo = mid + 1
        else:
            hi = mid
    return lo


@njit(cache=True)
def _neighbours(mask, flat, coords):
    """26-neighbour lists (CSR), each in lexicographic offset order.

    Looked up in the mask itself and ranked by binary search in ``flat``: a
    dense index map over the skeleton's box would cost more to fill than the
    few hundred voxels cost to search. ``bits`` holds each voxel's 3x3x3
    neighbourhood as a 27-bit mask (see :func:`_cube_elements`).
    """
    n = coords.shape[0]
    nx, ny, nz = mask.shape
    mf = mask.reshape(-1)
    off = _offsets26()
    start = np.zeros(n + 1, np.int64)
    nbr = np.empty(26 * n, np.int64)
    bits = np.zeros(n, np.int64)
    m = 0
    for i in range(n):
        x, y, z = coords[i, 0], coords[i, 1], coords[i, 2]
        word = 0
        for t in range(26):
            v = _at(mf, nx, ny, nz, x + off[t, 0], y + off[t, 1], z + off[t, 2])
            if v >= 0:
                nbr[m] = _rank(flat, v)
                m += 1
                word |= 1 << (t + (t >= 13))  # skip the centre's bit
        bits[i] = word
        start[i + 1] = m
    return start, nbr[:m], bits


@njit(cache=True)
def _walk(first, prev, start, nbr, is_j, jcl, visited, pv, npv):
    # Follow connection points from ``first`` (entered from ``prev``, -1 at a
    # free end or on a loop) until an end point, a junction voxel or the start
    # again; the path is appended to ``pv``. Non-junction voxels have at most
    # two neighbours; on a loop the first in offset order is taken.
    pv[npv] = first
    npv += 1
    visited[first] = True
    cur = first
    while True:
        w = -1
        for e in range(start[cur], start[cur + 1]):
            if nbr[e] != prev:
                w = nbr[e]
                break
        if w < 0:
            return npv, END, -1
        if is_j[w]:
            return npv, JUNCTION, jcl[w]
        if visited[w]:
            return npv, (LOOP if w == first else END), -1
        pv[npv] = w
        npv += 1
        visited[w] = True
        prev, cur = cur, w


@njit(cache=True)
def trace_kernel(mask, flat):
    """Branches and junction clusters of a skeleton mask (paper 2.3.1, Fig. 4).

    ``flat`` lists the mask's True voxels (``np.flatnonzero``, ascending).

    Returns
    -------
    coords : (n, 3) int64, the skeleton voxels in raster order.
    path_vox : (total,) int64, indices into ``coords`` of every branch's voxels,
        branch after branch, each from one end to the other.
    path_start : (n_branches + 1,) int64, where each branch starts in ``path_vox``.
    ends, end_junctions : (n_branches, 2) int64, end codes (END, JUNCTION, LOOP)
        and the junction cluster at each end (-1 if none).
    junction_vox, junction_start : cluster members (indices into ``coords``,
        ascending) and where each cluster starts.
    n_components : int64, 26-connected components.
    """
    coords = grid_coords(mask.shape, flat)
    n = coords.shape[0]
    start, nbr, _ = _neighbours(mask, flat, coords)
    deg = start[1:] - start[:-1]

    # Components: a flood fill from each unvisited voxel.
    stack = np.empty(max(n, 1), np.int64)
    seen = np.zeros(n, np.bool_)
    n_comp = 0
    for k in range(n):
        if seen[k]:
            continue
        n_comp += 1
        seen[k] = True
        stack[0] = k
        top = 1
        while top > 0:
            top -= 1
            x = stack[top]
            for e in range(start[x], start[x + 1]):
                w = nbr[e]
                if not seen[w]:
                    seen[w] = True
                    stack[top] = w
                    top += 1

    # Junction clusters: touching crossing voxels, numbered by their first voxel.
    is_j = deg >= 3
    jcl = np.full(n, -1, np.int64)
    jvox = np.empty(n, np.int64)
    jstart = np.zeros(n + 1, np.int64)
    nj = 0
    m = 0
    for k in range(n):
        if not is_j[k] or jcl[k] >= 0:
            continue
        jcl[k] = nj
        stack[0] = k
        top = 1
        while top > 0:
            top -= 1
            x = stack[top]
            jvox[m] = x
            m += 1
            for e in range(start[x], start[x + 1]):
                w = nbr[e]
                if is_j[w] and jcl[w] < 0:
                    jcl[w] = nj
                    stack[top] = w
                    top += 1
        jvox[jstart[nj]:m] = np.sort(jvox[jstart[nj]:m])
        nj += 1
        jstart[nj] = m

    visited = is_j.copy()
    pv = np.empty(n, np.int64)
    pstart = np.zeros(n + 1, np.int64)
    ends = np.empty((n, 2), np.int64)
    ejs = np.empty((n, 2), np.int64)
    nb = 0
    npv = 0
    # 1) branches leaving junction clusters, cluster by cluster, voxel by voxel
    for j in range(nj):
        for q in range(jstart[j], jstart[j + 1]):
            k = jvox[q]
            for e in range(start[k], start[k + 1]):
                w = nbr[e]
                if is_j[w] or visited[w]:
                    continue
                npv, et, ej = _walk(w, k, start, nbr, is_j, jcl, visited, pv, npv)
                ends[nb, 0], ends[nb, 1] = JUNCTION, et
                ejs[nb, 0], ejs[nb, 1] = j, ej
                nb += 1
                pstart[nb] = npv
    # 2) open chains between two free ends (components without junctions)
    for k in range(n):
        if not visited[k] and deg[k] <= 1:
            if deg[k] == 0:
                visited[k] = True
                pv[npv] = k
                npv += 1
                et, ej = END, -1
            else:
                npv, et, ej = _walk(k, -1, start, nbr, is_j, jcl, visited, pv, npv)
            ends[nb, 0], ends[nb, 1] = END, et
            ejs[nb, 0], ejs[nb, 1] = -1, ej
            nb += 1
            pstart[nb] = npv
    # 3) closed loops with no junction
    for k in range(n):
        if not visited[k]:
            npv, et, ej = _walk(k, -1, start, nbr, is_j, jcl, visited, pv, npv)
            ends[nb, 0], ends[nb, 1] = LOOP, LOOP
            ejs[nb, 0], ejs[nb, 1] = -1, -1
            nb += 1
            pstart[nb] = npv

    # Deterministic order: by first voxel (raster order is lexicographic; no two
    # branches share a voxel, so the keys are distinct).
    first = np.empty(nb, np.int64)
    for b in range(nb):
        first[b] = pv[pstart[b]]
    order = np.argsort(first)
    out_pv = np.empty(npv, np.int64)
    out_start = np.zeros(nb + 1, np.int64)
    out_ends = np.empty((nb, 2), np.int64)
    out_ejs = np.empty((nb, 2), np.int64)
    m = 0
    for i in range(nb):
        b = order[i]
        for q in range(pstart[b], pstart[b + 1]):
            out_pv[m] = pv[q]
            m += 1
        out_start[i + 1] = m
        out_ends[i, 0], out_ends[i, 1] = ends[b, 0], ends[b, 1]
        out_ejs[i, 0], out_ejs[i, 1] = ejs[b, 0], ejs[b, 1]
    return (coords, out_pv, out_start, out_ends, out_ejs, jvox[:jstart[nj]].copy(),
            jstart[:nj + 1].copy(), n_comp)


@njit(cache=True)
def _find(parent, i):
    while parent[i] != i:
        parent[i] = parent[parent[i]]
        i = parent[i]
    return i


@njit(cache=True)
def sparse_betti(mask, flat):
    """Betti numbers ``(b0, b1, b2)`` of a sparse voxel set (26/6 connectivity).

    Same numbers as :func:`volcap.skeleton.betti.betti_numbers`, in time
    proportional to the voxels (``flat``, the mask's True voxels ascending):
    b0 by union-find over 26-neighbours; the Euler characteristic of the
    closed cubes by giving each vertex, edge and face to the first voxel
    (raster order) that has it; b2 from the background's runs along the last
    axis, joined across the others where they overlap (the first and last run
    of a column, and a column with no voxel, are the outside).
    """
    n = flat.shape[0]
    if n == 0:
        return 0, 0, 0
    coords = grid_coords(mask.shape, flat)
    start, nbr, bits = _neighbours(mask, flat, coords)
    parent = np.arange(n)
    for i in range(n):
        for e in range(start[i], start[i + 1]):
            a, b = _find(parent, i), _find(parent, nbr[e])
            if a != b:
                parent[max(a, b)] = min(a, b)
    b0 = 0
    for i in range(n):
        if _find(parent, i) == i:
            b0 += 1

    # Euler characteristic V - E + F - C of the union of closed cubes: each
    # vertex, edge and face is counted by the first voxel (raster order) that
    # has it, i.e. by voxel i when none of the neighbours before it shares it.
    chi = 0
    for i in range(n):
        before = bits[i] & EARLIER
        for e in range(CUBE_MASKS.shape[0]):
            if before & CUBE_MASKS[e] == 0:
                chi += CUBE_SIGNS[e]
        chi -= 1

    # b2: the background of the voxels' box grown by one, as runs along z
    # between the voxels of each (x, y) column; node 0 of the union-find is
    # the outside, every gap between two voxels of a column is a node.
    lo = coords[0].copy()
    hi = coords[0].copy()
    for i in range(n):
        for k in range(3):
            lo[k] = min(lo[k], coords[i, k])
            hi[k] = max(hi[k], coords[i, k])
    lo -= 1
    nx, ny, nz = hi[0] - lo[0] + 2, hi[1] - lo[1] + 2, hi[2] - lo[2] + 2
    col = np.zeros(nx * ny + 1, np.int64)   # column c's voxels: col[c]:col[c + 1]
    for i in range(n):
        col[(coords[i, 0] - lo[0]) * ny + (coords[i, 1] - lo[1]) + 1] += 1
    for c in range(nx * ny):
        col[c + 1] += col[c]
    run_node = np.zeros(n, np.int64)   # node of the gap above voxel i (-1: none)
    n_nodes = 1
    for c in range(nx * ny):
        for i in range(col[c], col[c + 1] - 1):
            if coords[i + 1, 2] > coords[i, 2] + 1:
                run_node[i] = n_nodes
                n_nodes += 1
            else:
                run_node[i] = -1
        if col[c + 1] > col[c]:
            run_node[col[c + 1] - 1] = 0  # above the last voxel: the outside
    rp = np.arange(n_nodes)
    for c in range(nx * ny):
        if col[c + 1] == col[c]:
            continue
        cx, cy = c // ny, c % ny
        for dn in range(4):
            ox = cx + (1 if dn == 0 else -1 if dn == 1 else 0)
            oy = cy + (1 if dn == 2 else -1 if dn == 3 else 0)
            c2 = ox * ny + oy
            if col[c2 + 1] == col[c2]:
                # an empty column is all outside: every run here touches it
                for i in range(col[c], col[c + 1]):
                    if run_node[i] > 0:
                        a = _find(rp, run_node[i])
                        if a != 0:
                            rp[a] = 0
                continue
            if c2 < c:
                continue  # two columns with voxels: joined once
            # Sweep both columns' runs upwards; run p of a column spans from one
            # above its voxel p-1 (from z = 0 for p = 0) to one below its voxel p.
            pa, pb = 0, 0
            na, nb = col[c + 1] - col[c], col[c2 + 1] - col[c2]
            while pa <= na and pb <= nb:
                a_lo = 0 if pa == 0 else coords[col[c] + pa - 1, 2] - lo[2] + 1
                a_hi = nz - 1 if pa == na else coords[col[c] + pa, 2] - lo[2] - 1
                b_lo = 0 if pb == 0 else coords[col[c2] + pb - 1, 2] - lo[2] + 1
                b_hi = nz - 1 if pb == nb else coords[col[c2] + pb, 2] - lo[2] - 1
                if a_lo <= a_hi and b_lo <= b_hi and a_lo <= b_hi and b_lo <= a_hi:
                    ra = _find(rp, 0 if pa == 0 else run_node[col[c] + pa - 1])
                    rb = _find(rp, 0 if pb == 0 else run_node[col[c2] + pb - 1])
                    if ra != rb:
                        rp[max(ra, rb)] = min(ra, rb)
                if a_hi < b_hi:
                    pa += 1
                else:
                    pb += 1
    b2 = 0
    for k in range(1, n_nodes):
        if _find(rp, k) == k:
            b2 += 1
    return b0, b0 + b2 - chi, b2
