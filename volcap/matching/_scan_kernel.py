"""Numba kernel of the database scan (private): every model against one query.

Paper section 2.3.2c, after Messmer & Bunke's pruning: a vectorised lower bound of
the distance to every model (:func:`model_bounds`), then the models in its order,
each cut at its root bound when that already exceeds the k-th best cost
(:func:`_root_cut`) or searched exactly (:mod:`volcap.matching._ged_kernel`). The
first models are visited in the order of their bipartite paths' costs (Riesen &
Bunke's approximation, :func:`_bipartite_cost`), whose k-th bounds every search
from the start. Array conventions as in :mod:`volcap.matching._ged_kernel`.
"""

from __future__ import annotations

import numpy as np

from volcap.jit import njit
from volcap.matching._ged_kernel import (EDGE_COST, insert_cost, node_bound, reset, search,
                                         shrunk, sub_cost, workspace)


@njit(cache=True)
def _root_cut(vol1, len1, hgt1, sl1, deg1, dele1, vol2, len2, hgt2, a2, sl2, k1, k2, k3,
              best, rmat, wk):
    """True when the root's dual bound (as :func:`node_bound` at depth 0) reaches ``best``.

    The same bound as the search's first node, without its bookkeeping: most models a
    query reaches are cut here. ``deg1``, ``dele1``: the input nodes' degrees and
    deletion costs; ``rmat`` (>= n1 x n2), ``wk`` (3, >= max(n1, n2)): work arrays.
    """
    n1 = vol1.shape[0]
    n2 = vol2.shape[0]
    if n1 == 0 or n2 == 0:
        return False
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
    return shrunk(base + max(by_rows, by_cols)) >= best


@njit(cache=True)
def _bipartite_cost(ws, vol1, len1, hgt1, a1, sl1, vol2, len2, hgt2, a2, sl2, k1, k2, k3):
    """Cost of the edit path the root's assignment gives (Riesen & Bunke's
    approximation): an upper bound of the distance, from one assignment."""
    n1 = vol1.shape[0]
    n2 = vol2.shape[0]
    reset(ws, vol1, len1, hgt1, a1, sl1, vol2, len2, hgt2, a2, sl2, k1, k2, k3)
    f, used = ws[0], ws[2]
    if n1 > 0 and n2 > 0:
        node_bound(0, used[:n2], vol1, len1, hgt1, sl1, vol2, len2, hgt2, sl2, k1, k2, k3, ws,
               0.0, np.inf)
        sub, tmp, arow, acol = ws[10], ws[11], ws[12], ws[13]
        if n1 <= n2:
            for i in range(n1):
                f[i] = arow[i] if sub[i, arow[i]] < 0.0 else -1
        else:
            f[:] = -1
            for j in range(n2):
                if tmp[j, acol[j]] < 0.0:
                    f[acol[j]] = j
    else:
        f[:] = -1
    pair = ws[25]
    cost = 0.0
    for i in range(n1):
        j = f[i]
        if j < 0:
            cost += vol1[i] + EDGE_COST * sl1[i]
        else:
            used[j] = True
            cost += pair[0, i, j] + EDGE_COST * pair[1, i, j]
        for a in range(i):
            e2 = a2[j, f[a]] if j >= 0 and f[a] >= 0 else 0
            if a1[i, a] != e2:
                cost += EDGE_COST
    return cost + insert_cost(used[:n2], vol2, a2, sl2)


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
def scan_models(vol1, len1, hgt1, a1, sl1, sizes, vol2, len2, hgt2, a2, sl2, order, lbs,
                k, k1, k2, k3, slack, budget, n_first, n_sorted):
    """The ``k`` cheapest models, scanning them in ascending order of ``lbs``.

    Model ``r`` is ``vol2[r, :sizes[r]]`` etc. (padded stacks, ``a2`` of shape
    (models, w, w)). Each is searched exactly with the current k-th best cost as
    upper bound; the scan stops at the first lower bound above it. Ties are kept
    in row order (the caller's rows are sorted by model id).

    ``lbs`` are lower bounds of every model's distance (:func:`model_bounds`);
    ``bound_pruned`` counts the models whose search stopped at its root bound.

    The searches together expand at most ``budget`` search nodes; when that is
    spent the scan stops with the best paths found so far (``stats[4]`` = 1).

    Only ``order[:n_sorted]`` need be in ascending order of ``lbs``, the rest no lower
    and in any order: it is sorted if the scan gets there (most queries end well
    before, and sorting every model cost more than the rest of a typical query).

    The first ``n_first`` models of ``order`` are visited in the order of their
    bipartite paths' costs instead, and the k-th of those costs bounds every search
    from the start (the result does not change; fewer nodes are expanded).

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
    rwk = np.empty((3, m))
    deg1 = np.zeros(n1)
    dele1 = np.empty(n1)
    for i in range(n1):
        for a in range(n1):
            deg1[i] += a1[i, a]
        dele1[i] = vol1[i] + EDGE_COST * sl1[i] + 0.5 * EDGE_COST * deg1[i]
    # The first models are searched in the order of their bipartite paths' costs, and
    # the k-th of those costs caps every search from the start: a k-th best found late
    # would leave the first searches loosely bounded. Exact all the same: k models
    # cost no more than the cap.
    n_first = min(n_first, order.shape[0])
    ub = np.empty(n_first)
    for t in range(n_first):
        r = order[t]
        n2 = sizes[r]
        ub[t] = _bipartite_cost(ws, vol1, len1, hgt1, a1, sl1, vol2[r, :n2], len2[r, :n2],
                                hgt2[r, :n2], a2[r, :n2, :n2], sl2[r, :n2], k1, k2, k3)
    cap = np.inf
    if n_first >= k:
        cap = np.sort(ub)[k - 1]
    visit = order.copy()
    visit[:n_first] = order[:n_first][np.argsort(ub, kind="mergesort")]
    for pos in range(visit.shape[0]):
        if stats[3] >= budget:
            stats[4] = 1
            break
        if pos == max(n_sorted, n_first) and pos < visit.shape[0]:
            tail = visit[pos:].copy()
            visit[pos:] = tail[np.argsort(lbs[tail], kind="mergesort")]
        r = visit[pos]
        kth = min(costs[k - 1], cap)
        have_kth = kth < np.inf
        if have_kth and lbs[r] > kth + slack:
            if pos < n_first:  # not yet in the order of lbs
                stats[0] += 1
                continue
            stats[0] += visit.shape[0] - pos
            break
        n2 = sizes[r]
        best_init = kth + slack if have_kth else np.inf
        if have_kth and _root_cut(vol1, len1, hgt1, sl1, deg1, dele1, vol2[r, :n2], len2[r, :n2],
                                  hgt2[r, :n2], a2[r, :n2, :n2], sl2[r, :n2], k1, k2, k3,
                                  best_init, rmat, rwk):
            stats[1] += 1
            continue
        cost, found, expanded, _, complete = search(
            ws, vol1, len1, hgt1, a1, sl1, vol2[r, :n2], len2[r, :n2], hgt2[r, :n2],
            a2[r, :n2, :n2], sl2[r, :n2], k1, k2, k3, best_init, budget - stats[3])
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
    return costs, rows, assign, n_found, stats
