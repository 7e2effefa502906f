"""Numba kernel of the exact error-correcting graph edit distance (private).

The search is a depth-first branch and bound over the nodes of ``g1`` (already
sorted by the caller, largest volume first). Every search node is bounded by
``g + LSAP`` where ``g`` is the exact cost of the partial edit path and the
linear sum assignment (Riesen & Bunke's bipartite bound) covers the remaining
nodes. The per-pair entries of that assignment hold the *exact* cost of the
edges between a remaining node and the already assigned ones (those edges have
exactly one end still open, so their cost is additive over the remaining pairs)
plus half the degree difference of the edges among the remaining nodes, which
keeps the bound admissible while staying tight.

Three cheaper steps leave out only subtrees that hold no path cheaper than the best
so far, so the search finds the same paths in the same order and returns the same
one, ties included (``tests/matching/test_ged_reference.py``): the edge counts of each
depth are updated from its parent's (:func:`_descend`) rather than summed again; a
dual of the assignment made from the parent's potentials in one pass
(:func:`node_bound`) cuts most nodes before the assignment is solved; and the parent's
dual bounds each child (:func:`_child_bounds`), which is then not expanded at all.
Each relaxation is lowered by far more than its rounding (:func:`shrunk`), so that
it cuts only where the assignment would.

Arrays (``n1``, ``n2`` nodes): ``vol*``, ``len*``, ``hgt*`` float64 (``hgt``:
normalised branch height, NaN where a node has none); ``a*`` uint8 symmetric
adjacency with a zero diagonal; ``sl*`` uint8 self-loop flags. Deleted nodes are
``-1`` in the returned assignment.

Node substitution costs ``k1 |dvol| + k2 |dlen| + k3 |dheight|``; the height
term is dropped for a pair where either node lacks a height. Every bound below
uses that exact pair cost, so they stay admissible with ``k3 > 0``.
"""

from __future__ import annotations

import numpy as np

from volcap.jit import njit

EDGE_COST = 0.1
_BIG = 1e18


@njit(cache=True, inline="always")
def sub_cost(i, j, vol1, len1, hgt1, vol2, len2, hgt2, k1, k2, k3):
    """Node substitution cost of ``i`` (g1) by ``j`` (g2)."""
    c = k1 * abs(vol1[i] - vol2[j]) + k2 * abs(len1[i] - len2[j])
    if k3 != 0.0:
        dh = abs(hgt1[i] - hgt2[j])
        if dh == dh:  # NaN (a node without height): no height term for this pair
            c += k3 * dh
    return c


@njit(cache=True)
def lsap_min(c, nr, nc, assign_row, lw, p, way, used):
    """Min-cost assignment of the rows of ``c[:nr, :nc]`` (``nr <= nc``).

    Shortest augmenting path Hungarian method with potentials, O(nr^2 nc).
    Writes the column of each row into ``assign_row`` and returns the cost.
    ``lw`` (3, >= nc + 1), ``p``, ``way``, ``used`` (>= nc + 1): work arrays, so that
    no search node allocates.
    """
    u = lw[0]
    v = lw[1]
    minv = lw[2]
    for j in range(nc + 1):
        u[j] = 0.0
        v[j] = 0.0
        p[j] = 0
        way[j] = 0
    for i in range(1, nr + 1):
        p[0] = i
        j0 = 0
        for j in range(nc + 1):
            minv[j] = _BIG
            used[j] = False
        while True:
            used[j0] = True
            i0 = p[j0]
            delta = _BIG
            j1 = 0
            for j in range(1, nc + 1):
                if not used[j]:
                    cur = c[i0 - 1, j - 1] - u[i0] - v[j]
                    if cur < minv[j]:
                        minv[j] = cur
                        way[j] = j0
                    if minv[j] < delta:
                        delta = minv[j]
                        j1 = j
            for j in range(nc + 1):
                if used[j]:
                    u[p[j]] += delta
                    v[j] -= delta
                else:
                    minv[j] -= delta
            j0 = j1
            if p[j0] == 0:
                break
        while True:
            j1 = way[j0]
            p[j0] = p[j1]
            j0 = j1
            if j0 == 0:
                break
    total = 0.0
    for j in range(1, nc + 1):
        if p[j] != 0:
            assign_row[p[j] - 1] = j - 1
            total += c[p[j] - 1, j - 1]
    return total


@njit(cache=True)
def workspace(n1, n2):
    """Work arrays of a search of ``n1`` input nodes against models of up to ``n2``.

    Allocated once per query (:func:`scan_models`) rather than per model and never per
    search node; :func:`search` resets what it reads.
    """
    m = max(n1, n2) + 1
    f = np.full(n1, -2, np.int64)
    best_f = np.full(n1, -2, np.int64)
    used2 = np.zeros(n2, np.bool_)
    g = np.zeros(n1 + 1)
    cand = np.empty((n1 + 1, n2 + 1), np.int64)
    keys = np.empty(n2 + 1)
    ncand = np.zeros(n1 + 1, np.int64)
    pos = np.zeros(n1 + 1, np.int64)
    rows = np.empty(m, np.int64)
    cols = np.empty(m, np.int64)
    sub = np.empty((m, m))
    tmp = np.empty((m, m))
    arow = np.empty(m, np.int64)
    acol = np.empty(m, np.int64)
    first_cost = np.empty(n2 + 1)
    wk = np.empty((6, m))
    cross = np.zeros((n1 + 1, n1, max(n2, 1)))
    c1 = np.zeros((n1 + 1, n1))
    c2 = np.zeros((n1 + 1, max(n2, 1)))
    deg = np.zeros((2, m))
    lw = np.empty((3, m + 1))
    ip = np.empty((2, m + 1), np.int64)
    lused = np.empty(m + 1, np.bool_)
    pot = np.zeros((n1 + 1, 2, m))
    rest = np.empty((n1 + 1, n2 + 1))
    pair = np.empty((2, n1, max(n2, 1)))
    return (f, best_f, used2, g, cand, keys, ncand, pos, rows, cols, sub, tmp, arow, acol,
            first_cost, wk, cross, c1, c2, deg, lw, ip, lused, pot, rest, pair)


@njit(cache=True)
def reset(ws, vol1, len1, hgt1, a1, sl1, vol2, len2, hgt2, a2, sl2, k1, k2, k3):
    """Start a search of graph 1 against graph 2 in ``ws``: nothing assigned, no edge
    counted, the nodes' degrees (``deg[0]`` input, ``deg[1]`` model), and every pair's
    substitution cost and self-loop mismatch (``pair[0]``, ``pair[1]``)."""
    (f, best_f, used2, g, _, _, _, _, _, _, _, _, _, _, _, _, cross, c1, c2, deg, _, _,
     _, _, _, pair) = ws
    n1 = a1.shape[0]
    n2 = a2.shape[0]
    for i in range(n1):
        for j in range(n2):
            pair[0, i, j] = sub_cost(i, j, vol1, len1, hgt1, vol2, len2, hgt2, k1, k2, k3)
            pair[1, i, j] = sl1[i] != sl2[j]
    f[:] = -2
    best_f[:] = -2
    used2[:n2] = False
    g[0] = 0.0
    for i in range(n1):
        c1[0, i] = 0.0
        s = 0.0
        for a in range(n1):
            s += a1[i, a]
        deg[0, i] = s
        for j in range(n2):
            cross[0, i, j] = 0.0
    for j in range(n2):
        c2[0, j] = 0.0
        s = 0.0
        for k in range(n2):
            s += a2[j, k]
        deg[1, j] = s


@njit(cache=True)
def _descend(d, f, a1, a2, cross, c1, c2):
    """Edge counts of search depth ``d`` from those of ``d - 1`` and its choice ``f[d - 1]``.

    ``c1[d, i]``: edges from input node ``i >= d`` to the assigned nodes ``< d``;
    ``c2[d, j]``: edges from model node ``j`` to the used model nodes; ``cross[d, i, j]``:
    the edges between ``i`` and an assigned node ``a`` that the pair (i, j) cannot keep
    (exactly one of ``a1[i, a]``, ``a2[j, f[a]]``). Integers held as float64, so that
    the bound adds them as the from-scratch sums did.
    """
    n1 = a1.shape[0]
    n2 = a2.shape[0]
    a = d - 1
    c = f[a]
    for i in range(d, n1):
        e1 = a1[i, a]
        c1[d, i] = c1[a, i] + e1
        if c >= 0:
            for j in range(n2):
                cross[d, i, j] = cross[a, i, j] + (e1 != a2[j, c])
        else:
            for j in range(n2):
                cross[d, i, j] = cross[a, i, j] + e1
    for j in range(n2):
        c2[d, j] = c2[a, j] + (a2[j, c] if c >= 0 else 0)


@njit(cache=True, inline="always")
def shrunk(x):
    """``x`` lowered by far more than the rounding of a sum of a few dozen costs: a
    relaxation compared with ``best`` then cuts only where the exact bound would."""
    return x - 1e-12 * (abs(x) + 1.0)


@njit(cache=True)
def _child_bounds(d, r1, r2, rows, cols, base, dele, ins, pot, rest, n2):
    """Lower bounds of the cost after each child of search node ``d``, from its own
    assignment's dual (``pot``) alone: ``rest[j]`` (child ``d -> j``), ``rest[n2]``
    (deletion).

    A child's pair, deletion and insertion costs are at least its parent's (an edge to
    ``d`` turns from half a remaining edge into an exact one), so the parent's costs
    without row ``d`` and column ``j`` bound the child's assignment, and the parent's
    dual without ``u_d`` and ``v_j`` bounds that.
    """
    s = 0.0
    for ii in range(r1):
        s += pot[0, rows[ii]]
    for jj in range(r2):
        s += pot[1, cols[jj]]
    top = base - dele[0] + s - pot[0, d]
    rest[n2] = shrunk(top)
    for jj in range(r2):
        j = cols[jj]
        rest[j] = shrunk(top - ins[jj] - pot[1, j])


@njit(cache=True)
def node_bound(d, used2, vol1, len1, hgt1, sl1, vol2, len2, hgt2, sl2, k1, k2, k3, ws, g, best):
    """Admissible lower bound on the cost still to come after assigning nodes ``< d``.

    Returns ``(bound, first, cut)``. ``cut`` is True when a cheap relaxation of the
    assignment (each row, or each column, at its cheapest pair) already gives
    ``g + bound >= best``; the assignment is then not solved and ``first`` is -1.
    Otherwise the bound is the assignment's, and ``first`` the column it gives node
    ``d`` (-1 = deletion).

    Also fills ``first_cost[j]`` (j < n2: substitution of node ``d`` by ``j``;
    index n2: its deletion) with the per-pair costs used to order the children.
    The per-pair costs read the edge counts :func:`_descend` keeps (``ws``: the
    arrays of :func:`workspace`).
    """
    (_, _, _, _, _, _, _, _, rows, cols, sub, tmp, arow, acol, first_cost, wk, cross, c1,
     c2, deg, lw, ip, lused, pot, rest, pair) = ws
    n1 = vol1.shape[0]
    n2 = vol2.shape[0]
    r1 = n1 - d
    r2 = 0
    for j in range(n2):
        if not used2[j]:
            cols[r2] = j
            r2 += 1
    dele = wk[0]
    ins = wk[1]
    deg1 = wk[2]
    deg2 = wk[3]
    for ii in range(r1):
        i = d + ii
        rows[ii] = i
        c = c1[d, i]
        s = deg[0, i] - c
        deg1[ii] = s
        dele[ii] = vol1[i] + EDGE_COST * (c + sl1[i]) + 0.5 * EDGE_COST * s
    for jj in range(r2):
        j = cols[jj]
        c = c2[d, j]
        s = deg[1, j] - c
        deg2[jj] = s
        ins[jj] = vol2[j] + EDGE_COST * (c + sl2[j]) + 0.5 * EDGE_COST * s
    base = 0.0
    for ii in range(r1):
        base += dele[ii]
    for jj in range(r2):
        base += ins[jj]
    # The dual bounds below start from the parent's potentials (none at the root).
    pot_p = pot[max(d - 1, 0)]
    if d == 0:
        pot_p[:, :] = 0.0
    u = wk[4]
    for ii in range(r1):
        i = rows[ii]
        m = 0.0
        for jj in range(r2):
            j = cols[jj]
            cs = (pair[0, i, j] + EDGE_COST * (cross[d, i, j] + pair[1, i, j])
                  + 0.5 * EDGE_COST * abs(deg1[ii] - deg2[jj]))
            if ii == 0:
                first_cost[j] = cs
            # Reduced cost: a pair is only worth matching when it beats
            # deleting one node and inserting the other.
            r = cs - dele[ii] - ins[jj]
            r = r if r < 0.0 else 0.0
            sub[ii, jj] = r
            m = min(m, r - pot_p[1, j])
        u[ii] = m
    if r1 > 0:
        first_cost[n2] = dele[0]
    if r1 == 0 or r2 == 0:
        if r1 > 0:
            rest[d, n2] = shrunk(base - dele[0])
        return base, -1, False
    # Any dual of the assignment (potentials <= 0, u_i + v_j <= pair) bounds it from
    # below: rows at the largest potentials the parent's column potentials allow (in
    # the pair loop above), then columns at the largest those rows allow. The child's
    # pairs differ from its parent's in few edge terms, so they are nearly optimal.
    # Shrunk by far more than the rounding of the sums, so that it cuts only where the
    # assignment would.
    cheap = 0.0
    for ii in range(r1):
        cheap += u[ii]
    for jj in range(r2):
        m = 0.0
        for ii in range(r1):
            m = min(m, sub[ii, jj] - u[ii])
        cheap += m
    cheap += base
    cheap = shrunk(cheap)
    if g + cheap >= best:
        return cheap, -1, True
    u = lw[0]
    v = lw[1]
    first = -1
    if r1 <= r2:
        red = lsap_min(sub, r1, r2, arow, lw, ip[0], ip[1], lused)
        if sub[0, arow[0]] < 0.0:
            first = cols[arow[0]]
        for ii in range(r1):
            pot[d, 0, rows[ii]] = min(u[ii + 1], 0.0)
        for jj in range(r2):
            pot[d, 1, cols[jj]] = min(v[jj + 1], 0.0)
    else:
        for ii in range(r1):
            for jj in range(r2):
                tmp[jj, ii] = sub[ii, jj]
        red = lsap_min(tmp, r2, r1, acol, lw, ip[0], ip[1], lused)
        for jj in range(r2):
            if acol[jj] == 0 and tmp[jj, 0] < 0.0:
                first = cols[jj]
        for jj in range(r2):
            pot[d, 1, cols[jj]] = min(u[jj + 1], 0.0)
        for ii in range(r1):
            pot[d, 0, rows[ii]] = min(v[ii + 1], 0.0)
    _child_bounds(d, r1, r2, rows, cols, base, dele, ins, pot[d], rest[d], n2)
    return base + red, first, False


@njit(cache=True)
def _step_cost(d, c, vol1, sl1, pair, cross, c1):
    """Exact cost added by assigning node ``d`` to ``c`` (-1 = delete).

    Each edge to an assigned node that the step deletes adds ``EDGE_COST`` in turn
    (the edge counts of :func:`_descend` say how many), as the sum over the assigned
    nodes did.
    """
    if c < 0:
        cost = vol1[d] + EDGE_COST * sl1[d]
        for _ in range(int(c1[d, d])):
            cost += EDGE_COST
        return cost
    cost = pair[0, d, c]
    if pair[1, d, c] != 0.0:
        cost += EDGE_COST
    for _ in range(int(cross[d, d, c])):
        cost += EDGE_COST
    return cost


@njit(cache=True)
def insert_cost(used2, vol2, a2, sl2):
    """Cost of inserting every unused node of g2 and its edges."""
    n2 = vol2.shape[0]
    cost = 0.0
    for j in range(n2):
        if not used2[j]:
            cost += vol2[j] + EDGE_COST * sl2[j]
            for k in range(n2):
                if a2[j, k] and (used2[k] or k > j):
                    cost += EDGE_COST
    return cost


@njit(cache=True)
def search(ws, vol1, len1, hgt1, a1, sl1, vol2, len2, hgt2, a2, sl2, k1, k2, k3, best_init,
            max_expanded):
    """:func:`ged_search` in the work arrays ``ws`` (:func:`workspace`); the assignment
    is ``ws[1][:n1]``, valid until the next search in ``ws``."""
    (f, best_f, used2, g, cand, keys, ncand, pos, _, _, _, _, _, _, first_cost, _, cross,
     c1, c2, _, _, _, _, _, rest, pair) = ws
    n1 = vol1.shape[0]
    n2 = vol2.shape[0]
    reset(ws, vol1, len1, hgt1, a1, sl1, vol2, len2, hgt2, a2, sl2, k1, k2, k3)
    used = used2[:n2]
    best = best_init
    found = False
    expanded = 0
    root_bound = 0.0
    d = 0
    expand = True
    complete = True
    while True:
        if expand:
            expand = False
            if expanded >= max_expanded and d < n1:
                complete = False
                break
            if d == n1:
                total = g[d] + insert_cost(used, vol2, a2, sl2)
                if total < best:
                    best = total
                    best_f[:] = f
                    found = True
                d -= 1
                if d < 0:
                    break
                if f[d] >= 0:
                    used[f[d]] = False
                f[d] = -2
                continue
            expanded += 1
            if d > 0:
                _descend(d, f, a1, a2, cross, c1, c2)
            lb, first, cut = node_bound(d, used, vol1, len1, hgt1, sl1, vol2, len2, hgt2, sl2,
                                    k1, k2, k3, ws, g[d], best)
            if d == 0:
                root_bound = lb
            if cut or g[d] + lb >= best:
                d -= 1
                if d < 0:
                    break
                if f[d] >= 0:
                    used[f[d]] = False
                f[d] = -2
                continue
            # children: the assignment's choice first, then by per-pair cost
            nc = 0
            for j in range(n2):
                if not used[j]:
                    cand[d, nc] = j
                    keys[nc] = first_cost[j]
                    nc += 1
            cand[d, nc] = -1
            keys[nc] = first_cost[n2]
            nc += 1
            for x in range(nc):
                if cand[d, x] == first:
                    keys[x] = -1.0
            for x in range(1, nc):
                kx = keys[x]
                cx = cand[d, x]
                y = x - 1
                while y >= 0 and keys[y] > kx:
                    keys[y + 1] = keys[y]
                    cand[d, y + 1] = cand[d, y]
                    y -= 1
                keys[y + 1] = kx
                cand[d, y + 1] = cx
            ncand[d] = nc
            pos[d] = 0
        if pos[d] < ncand[d]:
            c = cand[d, pos[d]]
            pos[d] += 1
            delta = _step_cost(d, c, vol1, sl1, pair, cross, c1)
            if g[d] + delta >= best:
                continue
            if g[d] + delta + rest[d, c if c >= 0 else n2] >= best:
                continue
            f[d] = c
            if c >= 0:
                used[c] = True
            g[d + 1] = g[d] + delta
            d += 1
            expand = True
        else:
            d -= 1
            if d < 0:
                break
            if f[d] >= 0:
                used[f[d]] = False
            f[d] = -2
    return best, found, expanded, root_bound, complete


@njit(cache=True)
def ged_search(vol1, len1, hgt1, a1, sl1, vol2, len2, hgt2, a2, sl2, k1, k2, k3, best_init,
               max_expanded):
    """Exact GED by depth-first branch and bound, stopped after ``max_expanded`` nodes.

    Returns ``(cost, assignment, found, expanded, root_bound, complete)``; ``found``
    is False when no edit path cheaper than ``best_init`` was found; ``complete`` is
    False when the search stopped at ``max_expanded`` (the cost is then an upper
    bound: the best path found so far). ``root_bound`` is the root's bound, or a
    cheaper relaxation of it where that already reached ``best_init``.
    """
    ws = workspace(vol1.shape[0], vol2.shape[0])
    best, found, expanded, root_bound, complete = search(
        ws, vol1, len1, hgt1, a1, sl1, vol2, len2, hgt2, a2, sl2, k1, k2, k3, best_init,
        max_expanded)
    return best, ws[1].copy(), found, expanded, root_bound, complete


@njit(cache=True)
def root_bound(vol1, len1, hgt1, a1, sl1, vol2, len2, hgt2, a2, sl2, k1, k2, k3):
    """The bipartite lower bound of the whole edit distance (no search)."""
    n1 = vol1.shape[0]
    n2 = vol2.shape[0]
    used2 = np.zeros(n2, np.bool_)
    if n1 == 0:
        return insert_cost(used2, vol2, a2, sl2)
    ws = workspace(n1, n2)
    reset(ws, vol1, len1, hgt1, a1, sl1, vol2, len2, hgt2, a2, sl2, k1, k2, k3)
    lb, _, _ = node_bound(0, used2, vol1, len1, hgt1, sl1, vol2, len2, hgt2, sl2, k1, k2, k3,
                      ws, 0.0, np.inf)
    return lb
