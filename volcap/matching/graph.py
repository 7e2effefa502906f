"""The skeleton as an attributed graph (paper section 2.3.2a, Fig. 7).

Each *branch* of the skeleton becomes a node carrying its length divided by the
total skeleton length and its owned volume divided by the total volume (both
attributes sum to 1 over the graph); two nodes are joined by an edge when their
branches meet at a junction cluster. This is the graph matched against the
Model Graph Database.

A plain :class:`networkx.Graph` is used, as in the paper: two branches that
share two junction clusters (a loop made of two branches) get a single edge,
whose ``junctions`` attribute lists both clusters. A branch that leaves and
re-enters the same cluster (a loop on one junction) has no self-edge.
"""

from __future__ import annotations

import networkx as nx
import numpy as np

from volcap.skeleton.skeletonize import Skeleton

__all__ = ["skeleton_graph", "junction_index", "graph_to_json"]


def junction_index(graph: nx.Graph) -> dict[int, tuple]:
    """Junction cluster id -> the branches ending there, one entry per branch end.

    Parameters
    ----------
    graph : networkx.Graph
        Skeleton graph whose nodes carry ``end_junctions`` (two ids, -1 = free end).

    Returns
    -------
    dict int -> tuple of node
        In node order, then end order. A branch leaving and re-entering one
        junction (a ring) is listed twice; callers wanting each branch once
        take ``set``. Free ends are not indexed.

    Raises
    ------
    ValueError
        A node without ``end_junctions`` or with other than two of them.
    """
    index: dict[int, list] = {}
    for n, d in graph.nodes(data=True):
        if "end_junctions" not in d:
            raise ValueError(f"graph: node {n!r}: missing attribute 'end_junctions'")
        ej = list(d["end_junctions"])
        if len(ej) != 2:
            raise ValueError(f"graph: node {n!r}: end_junctions: expected 2 ids, got {ej!r}")
        for j in ej:
            if int(j) >= 0:
                index.setdefault(int(j), []).append(n)
    return {j: tuple(ns) for j, ns in index.items()}


def skeleton_graph(skel: Skeleton) -> nx.Graph:
    """Attributed branch-adjacency graph of a skeleton.

    Parameters
    ----------
    skel : Skeleton
        From :func:`volcap.skeleton.skeletonize.skeletonize_volume`.

    Returns
    -------
    networkx.Graph
        Node ``b`` (int branch id) has ``length`` (``length_m`` / total, sums
        to 1), ``volume`` (``volume_m3`` / total owned volume, sums to 1),
        ``length_m``, ``volume_m3``, ``n_voxels``, ``end_types``,
        ``end_junctions``, ``points_m``, ``radius_m``, ``path_ijk``, ``tips_m``
        (per end of ``points_m``: the extremity of a free end, a (3,) world
        point in metres found in the branch's owned volume, see
        :func:`volcap.skeleton.skeletonize.free_end_tip`; None at junction and loop
        ends). Edge
        ``(a, b)`` has ``junctions`` (sorted list of shared cluster ids). Graph
        attributes: ``junctions`` ({cluster id: [x, y, z] metres}), ``pitch``,
        ``n_components``, ``cycle_rank`` (tunnels of the skeleton),
        ``graph_cycle_rank`` (loops visible in the branch multigraph; smaller
        only when a junction cluster encloses a tunnel), ``n_skeleton_voxels``.

        When every branch has zero length (one voxel per component) the length
        shares are split equally; with no owned volume, likewise for volume.

    Examples
    --------
    The plus-shaped slab of :func:`~volcap.skeleton.skeletonize.skeletonize_volume`:
    four branches, all meeting at one junction, so every pair shares an edge.

    >>> from volcap.skeleton.skeletonize import skeletonize_volume
    >>> import numpy as np
    >>> from volcap.volume import Volume
    >>> plus = np.zeros((21, 21, 5), bool)
    >>> plus[1:20, 9:12, 1:4] = True
    >>> plus[9:12, 1:20, 1:4] = True
    >>> g = skeleton_graph(skeletonize_volume(Volume(plus, (0.0, 0.0, 0.0), 0.02)))
    >>> g.number_of_nodes(), g.number_of_edges()
    (4, 6)
    >>> round(sum(length for _, length in g.nodes(data="length")), 9)
    1.0

    References
    ----------
    Paper section 2.3.2a and Fig. 7 (nodes = branches, attributes = normalised
    length and volume, edges = connections between branches).
    """
    branches = skel.branches
    g = nx.Graph()
    g.graph["junctions"] = {j: [float(c) for c in p] for j, p in enumerate(skel.junction_points_m)}
    g.graph["pitch"] = float(skel.volume.pitch)
    g.graph["n_components"] = int(skel.n_components)
    g.graph["cycle_rank"] = int(skel.cycle_rank)
    g.graph["graph_cycle_rank"] = int(skel.graph_cycle_rank)
    g.graph["n_skeleton_voxels"] = int(skel.n_skeleton_voxels)
    if not branches:
        return g
    lengths = np.array([b.length_m for b in branches])
    volumes = np.array([b.volume_m3 for b in branches])
    n = len(branches)
    # Zero totals (single voxels): equal shares keep the "sums to 1" invariant.
    len_share = lengths / lengths.sum() if lengths.sum() > 0 else np.full(n, 1.0 / n)
    vol_share = volumes / volumes.sum() if volumes.sum() > 0 else np.full(n, 1.0 / n)
    for b in branches:
        g.add_node(b.id, length=float(len_share[b.id]), volume=float(vol_share[b.id]),
                   length_m=float(b.length_m), volume_m3=float(b.volume_m3),
                   n_voxels=int(b.n_voxels), end_types=list(b.end_types),
                   end_junctions=list(b.end_junctions), points_m=b.points_m,
                   radius_m=b.radius_m, path_ijk=b.path_ijk,
                   tips_m=[None if t is None else np.asarray(t, float) for t in b.tips_m])
    at_junction = junction_index(g)
    for j in sorted(at_junction):
        ids = sorted(set(at_junction[j]))
        for x in range(len(ids)):
            for y in range(x + 1, len(ids)):
                a, c = ids[x], ids[y]
                if g.has_edge(a, c):
                    g.edges[a, c]["junctions"].append(j)
                else:
                    g.add_edge(a, c, junctions=[j])
    return g


def graph_to_json(graph: nx.Graph) -> dict:
    """The ``volcap skeleton`` JSON document of a skeleton graph (paper 2.3.2a, Fig. 7).

    Returns
    -------
    dict
        ``{"branches": [{"id", "length", "volume", "length_m", "n_voxels",
        "end_types"}], "edges": [[id, id], ...], "n_components",
        "cycle_rank", "n_skeleton_voxels"}``; the caller adds ``timings_ms``.
        Branches by id, edges sorted with the smaller id first.
    """
    branches = []
    for b in sorted(graph.nodes):
        d = graph.nodes[b]
        branches.append({"id": int(b), "length": float(d["length"]), "volume": float(d["volume"]),
                         "length_m": float(d["length_m"]), "n_voxels": int(d["n_voxels"]),
                         "end_types": list(d["end_types"])})
    edges = sorted([sorted((int(a), int(c))) for a, c in graph.edges])
    return {"branches": branches, "edges": edges,
            "n_components": int(graph.graph.get("n_components", 0)),
            "cycle_rank": int(graph.graph.get("cycle_rank", 0)),
            "n_skeleton_voxels": int(graph.graph.get("n_skeleton_voxels", 0))}
