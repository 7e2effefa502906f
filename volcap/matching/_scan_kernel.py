"""Numba kernel of the database scan (private): every model against one query.

Paper section 2.3.2c, after Messmer & Bunke's pruning: a vectorised lower bound of
the distance to every model (:func:`model_bounds`), then the models in its order,
each cut at its root bound when that already exceeds the k-th best cost
(:func:`_root_cut`) or searched exactly (:mod:`volcap.matching._ged_kernel`). Before
its search a model gets a real edit path (Riesen & Bunke's bipartite approximation
improved by local changes, :func:`_path_cost`), so that the k-th best cost is
nearly known before the first search. Array conventions as in
:mod:`volcap.matching._ged_kernel`.
"""

from __future__ import annotations

import numpy as np

from volcap.jit import njit
from volcap.matching._ged_kernel import (EDGE_COST, insert_cost, lsap_min, search, shrunk,
                                         sub_cost, workspace)


@njit(cache=True)
def _root_cut(vol1, len1, hgt1, sl1, deg1, dele1, vol2, len2, hgt2, a2, sl2, k1, k2, k3,
              best, rmat, wk, ws):
    """``(cut, bound)``: the root's bound (as :func:`node_bound` at depth 0, shrunk),
    and whether it reaches ``best``.

    The same bounds as the search's first node, without its bookkeeping: a dual of the
    assignment first, then the assignment itself, which is left in ``ws[12]`` (rows to
    columns of ``rmat``, or columns to rows where ``n1 > n2``) when it is solved. Most
    models a query reaches are cut here. ``deg1``, ``dele1``: the input nodes' degrees and deletion costs; ``rmat``
    (>= n1 x n2), ``wk`` (3, >= max(n1, n2)): work arrays; ``ws`` a
    :func:`~volcap.matching._ged_kernel.workspace` whose assignment arrays are borrowed.
    """
    n1 = vol1.shape[0]
    n2 = vol2.shape[0]
    if n1 == 0 or n2 == 0:
        return False, 0.0
    deg2 = wk[0]
    ins = wk[1]
    u = wk[2]
    base = 0.0
    for i in range(n1):
        base += dele1[i]
    for j in range(n2):
        s = 0.0
        for k in range(n2):
            s += a2[j, k]
        deg2[j] = s
        ins[j] = vol2[j] + EDGE_COST * sl2[j] + 0.5 * EDGE_COST * s
        base += ins[j]
    for i in range(n1):
        for j in range(n2):
            r = (sub_cost(i, j, vol1, len1, hgt1, vol2, len2, hgt2, k1, k2, k3)
                 + EDGE_COST * (sl1[i] != sl2[j]) + 0.5 * EDGE_COST * abs(deg1[i] - deg2[j])
                 - dele1[i] - ins[j])
            rmat[i, j] = r if r < 0.0 else 0.0
    by_rows = 0.0
    for i in range(n1):
        m = 0.0
        for j in range(n2):
            m = min(m, rmat[i, j])
        u[i] = m
        by_rows += m
    for j in range(n2):
        m = 0.0
        for i in range(n1):
            m = min(m, rmat[i, j] - u[i])
        by_rows += m
    by_cols = 0.0
    for j in range(n2):
        m = 0.0
        for i in range(n1):
            m = min(m, rmat[i, j])
        u[j] = m
        by_cols += m
    for i in range(n1):
        m = 0.0
        for j in range(n2):
            m = min(m, rmat[i, j] - u[j])
        by_cols += m
    dual = shrunk(base + max(by_rows, by_cols))
    if dual >= best:
        return True, dual
    tmp, arow, lw, ip, lused = ws[11], ws[12], ws[20], ws[21], ws[22]
    if n1 <= n2:
        red = lsap_min(rmat, n1, n2, arow, lw, ip[0], ip[1], lused)
    else:
        for i in range(n1):
            for j in range(n2):
                tmp[j, i] = rmat[i, j]
        red = lsap_min(tmp, n2, n1, arow, lw, ip[0], ip[1], lused)
    bound = shrunk(base + red)
    return bound >= best, bound


@njit(cache=True, inline="always")
def _node_cost(i, j, vol1, sl1, pair):
    """Cost of node ``i``'s edit on its own: substitution by ``j`` with the self-loop
    mismatch, or deletion (``j`` = -1) with its self-loop."""
    if j < 0:
        return vol1[i] + EDGE_COST * sl1[i]
    return pair[0, i, j] + EDGE_COST * pair[1, i, j]


@njit(cache=True, inline="always")
def _kept(kept, i, j):
    return kept[i, j] if j >= 0 else 0.0


@njit(cache=True)
def _move_images(kept, a1, a2, u, old, new):
    """Update ``kept`` after node ``u``'s image changes from ``old`` to ``new``."""
    n1, n2 = kept.shape[0], a2.shape[0]
    for i in range(n1):
        if i != u and a1[i, u]:
            for j in range(n2):
                kept[i, j] += (float(a2[j, new]) if new >= 0 else 0.0) - (
                    float(a2[j, old]) if old >= 0 else 0.0)


@njit(cache=True)
def _improve(f, used, vol1, sl1, a1, vol2, sl2, a2, pair, kept):
    """Local search on the edit path of assignment ``f`` (-1 = deletion): the cheapest
    single change (a node to an unused model node or to deletion, or two nodes' images
    swapped), while one lowers the cost. ``used``: the model nodes that are images.

    Each change is priced exactly in O(1) from ``kept[i, j]``: the edges from ``i`` to
    other input nodes whose images are adjacent to ``j``, which an image ``j`` of ``i``
    would keep (an edge kept saves its deletion and its insertion).
    """
    n1 = vol1.shape[0]
    n2 = vol2.shape[0]
    for i in range(n1):
        for j in range(n2):
            kept[i, j] = 0.0
    for u in range(n1):
        _move_images(kept, a1, a2, u, -1, f[u])
    for _ in range(4 * (n1 + n2)):  # a safety cap: every change lowers the cost
        best = -1e-12
        bi, bi2, bj = -1, -1, -1
        for i in range(n1):
            a = f[i]
            ca = _node_cost(i, a, vol1, sl1, pair)
            ins_a = vol2[a] + EDGE_COST * sl2[a] if a >= 0 else 0.0
            ka = _kept(kept, i, a)
            for b in range(-1, n2):
                if b == a or (b >= 0 and used[b]):
                    continue
                d = (_node_cost(i, b, vol1, sl1, pair) - ca + ins_a
                     - (vol2[b] + EDGE_COST * sl2[b] if b >= 0 else 0.0)
                     - 2.0 * EDGE_COST * (_kept(kept, i, b) - ka))
                if d < best:
                    best, bi, bi2, bj = d, i, -1, b
            for i2 in range(i + 1, n1):
                b = f[i2]
                if b == a:
                    continue
                e = float(a1[i, i2] * a2[a, b]) if a >= 0 and b >= 0 else 0.0
                d = (_node_cost(i, b, vol1, sl1, pair) + _node_cost(i2, a, vol1, sl1, pair)
                     - ca - _node_cost(i2, b, vol1, sl1, pair)
                     - 2.0 * EDGE_COST * (_kept(kept, i, b) - ka + _kept(kept, i2, a)
                                          - _kept(kept, i2, b) + 2.0 * e))
                if d < best:
                    best, bi, bi2, bj = d, i, i2, -1
        if bi < 0:
            break
        a = f[bi]
        if bi2 < 0:
            if a >= 0:
                used[a] = False
            if bj >= 0:
                used[bj] = True
            f[bi] = bj
            _move_images(kept, a1, a2, bi, a, bj)
        else:
            b = f[bi2]
            f[bi], f[bi2] = b, a
            _move_images(kept, a1, a2, bi, a, b)
            _move_images(kept, a1, a2, bi2, b, a)


@njit(cache=True)
def _path_cost(ws, rmat, vol1, len1, hgt1, a1, sl1, vol2, len2, hgt2, a2, sl2, k1, k2, k3,
               kept):
    """The cost of a real edit path near the root's assignment (as :func:`_root_cut`
    left it in ``ws`` with its reduced matrix ``rmat``): an upper bound of the distance.

    The assignment gives Riesen & Bunke's approximate path (a pair whose reduced cost
    is not negative is a deletion and an insertion); :func:`_improve` then lowers its
    exact cost by single changes. On the first 16 models of the 111 train queries
    (docs/matching.md) the bipartite paths cost up to 1.40 times the distance (90th
    percentile), the improved ones 1.00. ``kept``: work array (>= n1 x n2).
    """
    n1 = vol1.shape[0]
    n2 = vol2.shape[0]
    f, used, arow, pair = ws[0][:n1], ws[2][:n2], ws[12], ws[25]
    f[:] = -1
    used[:] = False
    if n1 > 0 and n2 > 0:
        if n1 <= n2:
            for i in range(n1):
                if rmat[i, arow[i]] < 0.0:
                    f[i] = arow[i]
        else:
            for j in range(n2):
                if rmat[arow[j], j] < 0.0:
                    f[arow[j]] = j
    for i in range(n1):
        for j in range(n2):
            pair[0, i, j] = sub_cost(i, j, vol1, len1, hgt1, vol2, len2, hgt2, k1, k2, k3)
            pair[1, i, j] = sl1[i] != sl2[j]
        if f[i] >= 0:
            used[f[i]] = True
    _improve(f, used, vol1, sl1, a1, vol2, sl2, a2, pair, kept)
    # the cost from scratch, not from the changes' sums
    cost = 0.0
    for i in range(n1):
        j = f[i]
        cost += _node_cost(i, j, vol1, sl1, pair)
        for a in range(i):
            e2 = a2[j, f[a]] if j >= 0 and f[a] >= 0 else 0
            if a1[i, a] != e2:
                cost += EDGE_COST
    return cost + insert_cost(used, vol2, a2, sl2)


@njit(cache=True, fastmath=True)
def model_bounds(q_sorted, vol1, len1, h1, w1, dele1, half1, count, sv_t, ins_t, volp_t, len_t,
                 h_t, w_t, half_t, perm, k1, k2, n_edges1, n_edges2):
    """Cheap lower bound of the distance from the query to every model (one pass).

    The larger of two bounds:

    * ``min(k1, 1)`` times the 1-D earth mover's distance between the two volume
      multisets padded with zeros (a deletion costs ``|volume - 0|``), plus
      ``EDGE_COST`` per edge-count difference;
    * the pair bound with Riesen & Bunke's edge terms: every query node is deleted
      (volume, self-loop and half its edges) or substituted at no less than its node
      cost plus half the degree difference times ``EDGE_COST`` (each edit of an edge
      is shared by its two ends; a self-loop mismatch, which neither the database nor
      real skeletons have, is left out), so the sum of those minima bounds the whole
      edit path; likewise for the model's nodes (rows and columns, the larger).

    The model arrays are the columns of
    :attr:`volcap.matching.index.MatchIndex.bound_columns` (models by size, largest
    first, so that slot ``j`` holds a node in the first ``count[j]`` of them; the
    model loop is innermost and vectorises). Heights come NaN-free (``h*``, weights
    ``w*`` = ``k3`` or 0, a pair pays ``min(w1, w2) |dh|`` as :func:`sub_cost`).
    ``volp_t``, ``len_t`` come multiplied by ``k1``, ``k2`` (the query's are here).
    ``q_sorted``: the query's volumes ascending; ``dele1`` / ``ins_t``: the nodes'
    deletion / insertion entries, ``half*`` half the degree times ``EDGE_COST``.
    Returns bounds by model row (``perm`` maps column order to rows), rounded down so
    that rounding never makes a bound exceed the true cost.
    """
    n1 = vol1.shape[0]
    w, n = ins_t.shape
    emd = np.zeros(n)
    for t in range(n1 + w):
        b = q_sorted[t - w] if t >= w else 0.0
        if t >= n1:
            for r in range(n):
                emd[r] += abs(sv_t[t - n1, r] - b)
        else:
            for r in range(n):
                emd[r] += b
    rowm = np.empty((n1, n))
    for i in range(n1):
        for r in range(n):
            rowm[i, r] = dele1[i]
    col = np.zeros(n)
    cm = np.empty(n)
    for j in range(w):
        m = count[j]
        for r in range(m):
            cm[r] = ins_t[j, r]
        for i in range(n1):
            vi, li, hi, wi, di = k1 * vol1[i], k2 * len1[i], h1[i], w1[i], half1[i]
            for r in range(m):
                c = (abs(vi - volp_t[j, r]) + abs(li - len_t[j, r])
                     + min(wi, w_t[j, r]) * abs(hi - h_t[j, r]) + abs(di - half_t[j, r]))
                rowm[i, r] = min(rowm[i, r], c)
                cm[r] = min(cm[r], c)
        for r in range(m):
            col[r] += cm[r]
    kv = min(k1, 1.0)
    out = np.empty(n)
    for r in range(n):
        row = 0.0
        for i in range(n1):
            row += rowm[i, r]
        lb = max(kv * emd[r] + EDGE_COST * abs(n_edges1 - n_edges2[perm[r]]), max(row, col[r]))
        out[perm[r]] = lb * (1.0 - 1e-12) - 1e-12
    return out


@njit(cache=True)
def _insert_top(top, k, x):
    """Insert ``x`` into the ascending ``top[:k]``, dropping its largest value."""
    i = k
    while i > 0 and top[i - 1] > x:
        if i < k:
            top[i] = top[i - 1]
        i -= 1
    if i < k:
        top[i] = x


@njit(cache=True)
def _kth(k, costs, n_found, ub, pending, lo, hi):
    """The ``k``-th smallest of ``costs[:n_found]`` and ``ub[pending[lo:hi]]`` (inf if
    fewer): ``k`` models cost no more. ``ub[pending[lo:hi]]`` is ascending, so only its
    first ``k`` can count: the rest of the batch is not read for every model searched."""
    top = np.full(k, np.inf)
    for t in range(n_found):
        _insert_top(top, k, costs[t])
    for t in range(lo, min(hi, lo + k)):
        _insert_top(top, k, ub[pending[t]])
    return top[k - 1]


@njit(cache=True)
def scan_models(vol1, len1, hgt1, a1, sl1, sizes, vol2, len2, hgt2, a2, sl2, order, lbs,
                k, k1, k2, k3, slack, budget, n_batch, n_sorted):
    """The ``k`` cheapest models, scanning them in ascending order of ``lbs``.

    Model ``r`` is ``vol2[r, :sizes[r]]`` etc. (padded stacks, ``a2`` of shape
    (models, w, w)). Ties are kept in row order (the caller's rows are sorted by model
    id).

    ``lbs`` are lower bounds of every model's distance (:func:`model_bounds`). The
    scan goes in batches: up to ``n_batch`` models whose root bound is below the cap
    (:func:`_root_cut`, then the bound itself) get a real edit path
    (:func:`_path_cost`), and the cap is the k-th lowest cost known, those paths' or
    the exact costs of models searched (k models cost no more); then the batch's
    models are searched exactly, cheapest path first, each with the cap as upper
    bound. The scan stops at the first lower bound above the cap. Whatever the order,
    every model cheaper than the k-th is searched with a bound above its cost, so the
    result is that of searching every model; the paths found first (near the exact
    costs on most models) only spare search nodes.

    ``bound_pruned`` counts the models stopped at their root bound. The searches
    together expand at most ``budget`` search nodes; when that is spent the scan stops
    with the best paths found so far (``stats[4]`` = 1).

    Only ``order[:n_sorted]`` need be in ascending order of ``lbs``, the rest no lower
    and in any order: it is sorted if the scan gets there (most queries end well
    before, and sorting every model cost more than the rest of a typical query).

    Returns ``(costs (k,), rows (k,), assign (k, n1), n_found, stats)`` with
    ``stats`` = [cheap_pruned, bound_pruned, searched, expanded, budget_hit].
    """
    n1 = vol1.shape[0]
    costs = np.full(k, np.inf)
    rows = np.full(k, -1, np.int64)
    assign = np.full((k, n1), -2, np.int64)
    n_found = 0
    stats = np.zeros(5, np.int64)
    ws = workspace(n1, vol2.shape[1])
    m = max(n1, vol2.shape[1])
    rmat = np.empty((n1, vol2.shape[1]))
    kept = np.empty((n1, vol2.shape[1]))
    rwk = np.empty((3, m))
    deg1 = np.zeros(n1)
    dele1 = np.empty(n1)
    for i in range(n1):
        for a in range(n1):
            deg1[i] += a1[i, a]
        dele1[i] = vol1[i] + EDGE_COST * sl1[i] + 0.5 * EDGE_COST * deg1[i]
    visit = order.copy()
    nv = visit.shape[0]
    n_batch = max(n_batch, 1)
    batch = np.empty(n_batch, np.int64)
    ub = np.empty(n_batch)
    rb = np.empty(n_batch)
    top = np.full(k, np.inf)  # the k lowest costs known: exact ones and the batch's paths
    pos = 0
    done = False
    while not done:
        nb = 0
        top[:] = costs
        while nb < n_batch:
            if pos == nv:
                done = True
                break
            if pos == n_sorted:
                tail = visit[pos:].copy()
                visit[pos:] = tail[np.argsort(lbs[tail], kind="mergesort")]
            r = visit[pos]
            cap = top[k - 1] + slack
            if lbs[r] > cap:
                stats[0] += nv - pos
                done = True
                break
            pos += 1
            n2 = sizes[r]
            cut, bound = _root_cut(vol1, len1, hgt1, sl1, deg1, dele1, vol2[r, :n2],
                                   len2[r, :n2], hgt2[r, :n2], a2[r, :n2, :n2], sl2[r, :n2],
                                   k1, k2, k3, cap, rmat, rwk, ws)
            if cut:
                stats[1] += 1
                continue
            cost = _path_cost(ws, rmat, vol1, len1, hgt1, a1, sl1, vol2[r, :n2], len2[r, :n2],
                              hgt2[r, :n2], a2[r, :n2, :n2], sl2[r, :n2], k1, k2, k3, kept)
            batch[nb] = r
            ub[nb] = cost
            rb[nb] = bound
            nb += 1
            _insert_top(top, k, cost)
        by_cost = np.argsort(ub[:nb], kind="mergesort")
        for t in range(nb):
            if stats[3] >= budget:
                stats[4] = 1
                done = True
                break
            b = by_cost[t]
            r = batch[b]
            cap = _kth(k, costs, n_found, ub, by_cost, t, nb) + slack
            if rb[b] >= cap:
                stats[1] += 1
                continue
            n2 = sizes[r]
            cost, found, expanded, _, complete = search(
                ws, vol1, len1, hgt1, a1, sl1, vol2[r, :n2], len2[r, :n2], hgt2[r, :n2],
                a2[r, :n2, :n2], sl2[r, :n2], k1, k2, k3, cap, budget - stats[3])
            f = ws[1]
            stats[3] += expanded
            if not complete:
                stats[4] = 1
            if not found:
                stats[1 if expanded <= 1 else 2] += 1
                continue
            stats[2] += 1
            # insert (cost, r) keeping (cost, row) order; drop what falls off the end
            i = min(n_found, k)
            while i > 0 and (costs[i - 1] > cost or (costs[i - 1] == cost and rows[i - 1] > r)):
                if i < k:
                    costs[i] = costs[i - 1]
                    rows[i] = rows[i - 1]
                    assign[i] = assign[i - 1]
                i -= 1
            if i < k:
                costs[i] = cost
                rows[i] = r
                assign[i] = f
            n_found = min(n_found + 1, k)
        if stats[3] >= budget and not done:
            stats[4] = 1
            done = True
    return costs, rows, assign, n_found, stats
