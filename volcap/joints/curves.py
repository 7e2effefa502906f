"""Joining same-label skeleton branches into curves (paper section 2.4).

A part label may cover several branches (a limb cut by a contact junction);
:func:`join_branches` joins them through their shared junctions into one curve
of points (metres) and skeleton radii, which :mod:`volcap.joints.fit` fits a polyline
to. Ends are keyed ``("j", junction id)`` or ``("free", branch, side)``.
"""

from __future__ import annotations

import networkx as nx
import numpy as np

from volcap.joints.polyline import curve_length

__all__ = ["node_attr", "branch_length_m", "end_keys", "is_ring", "oriented_branch",
           "join_branches", "densify", "points_close"]


def node_attr(graph, n, key):
    """Attribute ``key`` of graph node ``n``; ValueError naming both when it is missing."""
    try:
        return graph.nodes[n][key]
    except KeyError:
        raise ValueError(f"graph: node {n!r}: missing attribute {key!r}") from None


def branch_length_m(graph, n) -> float:
    """Length of branch ``n`` along its skeleton points (``points_m``), metres."""
    return curve_length(np.asarray(node_attr(graph, n, "points_m"), float))


def end_keys(graph, n) -> list:
    """The two end keys of branch ``n``: ``("j", junction id)`` or ``("free", n, side)``.

    ``side`` is 0 for the end at ``points_m[0]``, 1 for ``points_m[-1]``.
    """
    ej = list(node_attr(graph, n, "end_junctions"))
    if len(ej) != 2:
        raise ValueError(f"graph: node {n!r}: end_junctions: expected 2 ids, got {ej!r}")
    return [("j", int(j)) if int(j) >= 0 else ("free", n, s) for s, j in enumerate(ej)]


def is_ring(graph, n) -> bool:
    """True for a branch whose two ends are the same junction."""
    a, b = end_keys(graph, n)
    return a == b and a[0] == "j"


def oriented_branch(graph, n, start) -> tuple[np.ndarray, np.ndarray]:
    """Branch ``n``'s points and radii, running from its end keyed ``start``."""
    p = np.asarray(node_attr(graph, n, "points_m"), float).reshape(-1, 3)
    r = np.asarray(node_attr(graph, n, "radius_m"), float).reshape(-1)
    if len(r) != len(p):
        raise ValueError(f"graph: node {n!r}: radius_m has {len(r)} values for "
                         f"{len(p)} points")
    if end_keys(graph, n)[0] != start:
        p, r = p[::-1], r[::-1]
    return p, r


def _longest_path(m: nx.MultiGraph, weight) -> list:
    """Edge sequence of the heaviest trail through a small multigraph (DFS)."""
    return _heaviest_trail({v: {u: list(kd) for u, kd in m.adj[v].items()} for v in m.nodes},
                           weight)


def _heaviest_trail(adj: dict, weight) -> list:
    # The DFS of the trail search on a plain adjacency (node -> neighbour -> edge keys,
    # in networkx's insertion order): the search visits edges in exactly the order
    # MultiGraph.edges(v) gives, so ties between equal trails resolve as before.
    best = (-1.0, [], None)
    deg = {v: sum(len(ks) for ks in nb.values()) + len(nb.get(v, ())) for v, nb in adj.items()}
    starts = sorted(adj, key=lambda v: (deg[v] != 1, str(v)))
    for s in starts:
        stack = [(s, [], 0.0)]
        while stack:
            v, path, w = stack.pop()
            if w > best[0]:
                best = (w, path, s)
            used = {k for _, _, k in path}
            for u, ks in adj[v].items():
                for k in ks:
                    if k not in used:
                        stack.append((u, path + [(v, u, k)], w + weight[k]))
    return best[1]


def _multigraph_adjacency(edges) -> dict:
    # node -> neighbour -> [keys] as nx.MultiGraph.add_edge(a, b, key=n) builds it,
    # then as its copy() rebuilds it (nodes, then edges in adjacency order): the order
    # the trail search in join_branches used to see.
    def build(edge_seq, nodes=()):
        adj = {v: {} for v in nodes}
        for a, b, k in edge_seq:
            adj.setdefault(a, {})
            adj.setdefault(b, {})
            if b in adj[a]:
                if k not in adj[a][b]:
                    adj[a][b].append(k)
            else:
                ks = [k]
                adj[a][b] = ks
                adj[b][a] = ks
        return adj

    first = build(edges)
    return build(((a, b, k) for a, nb in first.items() for b, ks in nb.items() for k in ks),
                 first)


def _connected(adj: dict) -> bool:
    nodes = iter(adj)
    seen = {next(nodes)}
    todo = list(seen)
    while todo:
        for u in adj[todo.pop()]:
            if u not in seen:
                seen.add(u)
                todo.append(u)
    return len(seen) == len(adj)


def points_close(p, q) -> bool:
    """``np.allclose(p, q)`` for two short float sequences (rtol 1e-5, atol 1e-8).

    The same float comparisons without numpy's per-call overhead (the joins and
    tips of paper 2.4 compare a handful of points per curve).
    """
    return all(x == y or abs(x - y) <= 1e-8 + 1e-5 * abs(y) for x, y in zip(p, q))


def join_branches(graph: nx.Graph, nodes) -> list[tuple[np.ndarray, np.ndarray, list]]:
    """Join branches into curves through their shared junctions.

    Parameters
    ----------
    graph : networkx.Graph
        Skeleton graph; nodes carry ``points_m`` (n, 3), ``radius_m`` (n,) and
        ``end_junctions`` (junction id or -1 for ``points_m[0]`` and ``[-1]``).
    nodes : iterable
        The branches to join (e.g. all those with one label).

    Returns
    -------
    list of (points (n, 3), radius (n,), ends)
        One entry per curve, longest first; ``ends`` holds the two end keys
        ``("j", junction id)`` or ``("free", node, side)``. Branches that do not
        fit on the longest trail of their group start further curves.
    """
    left = sorted(nodes, key=str)
    out = []
    keys, weight = {}, {}
    for n in left:
        keys[n] = end_keys(graph, n)
        weight[n] = branch_length_m(graph, n)
    while left:
        adj = _multigraph_adjacency((*keys[n], n) for n in left)
        if _connected(adj):
            # One component (nearly always): it is the heaviest, and its copy is
            # the graph itself, so the plain adjacency gives the same trail.
            trail = _heaviest_trail(adj, weight)
        else:
            # Several: networkx's subgraph views iterate their node sets, and the
            # choice keeps their order exactly.
            m = nx.MultiGraph()
            for n in left:
                m.add_edge(*keys[n], key=n)
            comp = max(nx.connected_components(m), key=lambda c: (
                sum(weight[k] for _, _, k in m.subgraph(c).edges(keys=True)), -len(c)))
            trail = _longest_path(m.subgraph(comp).copy(), weight)
        pts, rad = [], []
        for v, u, n in trail:
            p, r = oriented_branch(graph, n, v)
            if pts and points_close(pts[-1][-1].tolist(), p[0].tolist()):
                p, r = p[1:], r[1:]
            pts.append(p)
            rad.append(r)
        out.append((np.concatenate(pts), np.concatenate(rad), [trail[0][0], trail[-1][1]]))
        used = {n for _, _, n in trail}
        left = [n for n in left if n not in used]
    return out


def densify(points: np.ndarray, radius: np.ndarray, n_min: int):
    """Insert midpoints into the longest steps until the curve has ``n_min`` points.

    A curve needs one point per polyline vertex; a short limb of a few skeleton
    points gets them at the middles of its longest steps (radii interpolated).
    """
    p, r = points, radius
    while 1 < len(p) < n_min:
        i = int(np.argmax(np.linalg.norm(np.diff(p, axis=0), axis=1)))
        p = np.insert(p, i + 1, (p[i] + p[i + 1]) / 2, axis=0)
        r = np.insert(r, i + 1, (r[i] + r[i + 1]) / 2)
    return p, r
