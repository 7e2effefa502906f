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
           "join_branches", "densify"]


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
    best = (-1.0, [], None)
    starts = sorted(m.nodes, key=lambda v: (m.degree(v) != 1, str(v)))
    for s in starts:
        stack = [(s, [], 0.0)]
        while stack:
            v, path, w = stack.pop()
            if w > best[0]:
                best = (w, path, s)
            used = {k for _, _, k in path}
            for _, u, k in m.edges(v, keys=True):
                if k not in used:
                    stack.append((u, path + [(v, u, k)], w + weight[k]))
    return best[1]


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
    while left:
        m = nx.MultiGraph()
        weight = {}
        for n in left:
            a, b = end_keys(graph, n)
            m.add_edge(a, b, key=n)
            weight[n] = branch_length_m(graph, n)
        comp = max(nx.connected_components(m), key=lambda c: (
            sum(weight[k] for _, _, k in m.subgraph(c).edges(keys=True)), -len(c)))
        trail = _longest_path(m.subgraph(comp).copy(), weight)
        pts, rad = [], []
        for v, u, n in trail:
            p, r = oriented_branch(graph, n, v)
            if pts and np.allclose(pts[-1][-1], p[0]):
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
