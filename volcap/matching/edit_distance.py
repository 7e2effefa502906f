"""Error-correcting graph matching against the Model Graph Database (paper 2.3.2c).

A skeleton graph (one node per branch, carrying its normalised ``length`` and
``volume``; an edge between branches that share a junction) is compared with the
model graphs of the MGDB by the graph edit distance with the paper's costs:

* node deletion / insertion: the node's ``volume``;
* node substitution: ``k1 |volume1 - volume2| + k2 |length1 - length2|``;
* edge deletion / insertion: ``EDGE_DEL_COST`` = 0.1; edge substitution: 0.

Our extension (not in the paper, see :mod:`volcap.matching.attributes`): node
substitution may add ``k3 |height1 - height2|`` for nodes carrying the
normalised branch ``height``. ``k3`` defaults to 0 everywhere (the paper's
cost); for a pair where either node has no ``height`` the term is dropped, so
graphs without heights are matched exactly as the paper does.

:func:`graph_edit_distance` is exact (depth-first branch and bound with the
bipartite lower bound of Riesen & Bunke, see ``volcap.matching._ged_kernel``).
:func:`match` ranks a whole database, pruning with lower bounds so that most
models are never searched, in the spirit of Messmer & Bunke. The best match is
always exact. See docs/matching.md.

References
----------
.. [1] Shimanuki et al., IPSJ SIG Technical Report 2006-CVIM-154, section 2.3.2c.
.. [2] K. Riesen and H. Bunke, "Approximate graph edit distance computation by
       means of bipartite graph matching", Image Vis. Comput. 27(7), 2009.
.. [3] B. T. Messmer and H. Bunke, "A new algorithm for error-tolerant subgraph
       isomorphism detection", IEEE TPAMI 20(5), 1998.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import NamedTuple

import networkx as nx
import numpy as np

from volcap.aot import kernels
from volcap.matching.index import (
    EDGE_COST,
    GraphArrays,
    MatchIndex,
    build_index,
    check_weights,
    edge_shares,
    graph_arrays,
    height_weights,
    index_for,
)

__all__ = ["EDGE_DEL_COST", "EDGE_SUB_COST", "RECOMMENDED_K3", "node_sub_cost", "node_del_cost",
           "node_ins_cost", "edit_path_cost", "graph_edit_distance",
           "ged_lower_bound", "Match", "MatchIndex", "build_index", "match",
           "label_branches", "confidence"]

_kern = kernels("volcap.matching._ged_kernel")
_scan = kernels("volcap.matching._scan_kernel")

#: Cost of deleting or inserting one edge (paper 2.3.2c).
EDGE_DEL_COST = EDGE_COST
#: Cost of substituting an edge: edges carry no attributes.
EDGE_SUB_COST = 0.0
#: Weight of the branch-height term that ``mgdb generate`` writes into new
#: databases (measured on held-out captures, docs/matching.md). The API default
#: stays 0, the paper's cost.
RECOMMENDED_K3 = 1.0
#: No budget: an exact search (search-node count that no query reaches).
_UNBOUNDED = np.iinfo(np.int64).max // 2

#: Slack on user upper bounds so that a model costing exactly the bound is found.
_UB_SLACK = 1e-9


@dataclass(frozen=True)
class ScanConfig:
    """Tuning of the database scan of :func:`match` (results do not depend on it).

    ``batch_models``: how many models that pass their root bound get a real edit path
    (``volcap.matching._scan_kernel.scan_models``) before they are searched, cheapest
    path first, with the k-th lowest known cost as the cap. Search nodes on the 111
    train queries (``/work/gen/s2/trn`` + ``trn2``, shipped database): 8 -> 18,771,
    32 -> 15,498, 64 -> 12,057, 256 -> 11,705; the queries' CPU time followed within
    the noise of the shared machine.
    """

    batch_models: int = 256
    #: Models put in the order of their bound before the scan (the rest only if the
    #: scan reaches them): a stable sort of all 4,715 bounds took 0.28 ms CPU, 30 % of
    #: the median query; most queries end within the first few dozen models.
    sorted_models: int = 256


_SCAN = ScanConfig()


def _scan_order(lbs: np.ndarray, n: int) -> tuple[np.ndarray, int]:
    """Rows with the ``n`` lowest bounds (and any tied with the n-th) first, as a stable
    sort puts them (ascending, ties by row), then the rest in row order.

    Returns ``(order, n_sorted)``; the unsorted rest has bounds above the sorted part.
    """
    if len(lbs) <= n:
        return np.argsort(lbs, kind="stable"), len(lbs)
    nth = lbs[np.argpartition(lbs, n - 1)[n - 1]]
    head = np.flatnonzero(lbs <= nth)
    order = np.concatenate([head[np.argsort(lbs[head], kind="stable")],
                            np.flatnonzero(lbs > nth)])
    return order, len(head)


def node_sub_cost(a: Mapping, b: Mapping, k1: float = 1.0, k2: float = 1.0,
                  k3: float = 0.0) -> float:
    """Cost of substituting node attributes ``a`` by ``b`` (paper 2.3.2c).

    Parameters
    ----------
    a, b : mapping
        Node attribute dicts with ``volume`` and ``length`` (normalised, unitless)
        and optionally ``height`` (in [0, 1], :mod:`volcap.matching.attributes`).
    k1, k2 : float
        Weights of the volume and length differences.
    k3 : float
        Weight of the height difference (our extension; 0 = the paper).

    Returns
    -------
    float
        ``k1 |a.volume - b.volume| + k2 |a.length - b.length|``, plus
        ``k3 |a.height - b.height|`` when both nodes carry a height.
    """
    c = k1 * abs(a["volume"] - b["volume"]) + k2 * abs(a["length"] - b["length"])
    if k3 and "height" in a and "height" in b:
        c += k3 * abs(a["height"] - b["height"])
    return c


def node_del_cost(a: Mapping) -> float:
    """Cost of deleting a node: its normalised ``volume`` (paper 2.3.2c)."""
    return float(a["volume"])


#: Insertion mirrors deletion.
node_ins_cost = node_del_cost


def edit_path_cost(g1: nx.Graph, g2: nx.Graph, mapping: Mapping, k1: float = 1.0,
                   k2: float = 1.0, *, k3: float = 0.0) -> float:
    """Cost of the edit path induced by a node mapping, computed from scratch.

    Parameters
    ----------
    g1, g2 : networkx.Graph
        Source and target graphs (nodes with ``volume`` and ``length``).
    mapping : mapping
        Every g1 node -> a g2 node (substitution) or None (deletion); g2 nodes
        that are nobody's image are inserted. Must be injective.
    k1, k2 : float
        Substitution weights.
    k3 : float
        Weight of the height term (see :func:`node_sub_cost`).

    Returns
    -------
    float
        Total cost (nodes, then edges: an edge is substituted for free when both
        its ends map onto the ends of an edge of g2, otherwise deleted/inserted).
    """
    if set(mapping) != set(g1.nodes):
        raise ValueError("mapping: must give every node of g1 exactly once")
    images = [v for v in mapping.values() if v is not None]
    if len(set(images)) != len(images) or not set(images) <= set(g2.nodes):
        raise ValueError("mapping: images must be distinct nodes of g2")
    cost = 0.0
    for u, v in mapping.items():
        cost += (node_del_cost(g1.nodes[u]) if v is None
                 else node_sub_cost(g1.nodes[u], g2.nodes[v], k1, k2, k3))
    for v in set(g2.nodes) - set(images):
        cost += node_ins_cost(g2.nodes[v])
    kept = 0
    for u, w in g1.edges:
        a, b = mapping[u], mapping[w]
        if a is not None and b is not None and g2.has_edge(a, b):
            kept += 1
    cost += EDGE_DEL_COST * (g1.number_of_edges() - kept)
    cost += EDGE_DEL_COST * (g2.number_of_edges() - kept)
    return cost


def _search(a1: GraphArrays, a2: GraphArrays, k1, k2, k3, upper_bound):
    best_init = math.inf if upper_bound is None else float(upper_bound) + _UB_SLACK
    cost, assign, found, expanded, _, _ = _kern.ged_search(
        a1.vol, a1.length, a1.hgt, a1.adj, a1.loops, a2.vol, a2.length, a2.hgt, a2.adj,
        a2.loops, float(k1), float(k2), float(k3), best_init, _UNBOUNDED)
    if not found:
        return math.inf, None, expanded
    mapping = {n: (a2.nodes[j] if j >= 0 else None) for n, j in zip(a1.nodes, assign)}
    return float(cost), mapping, expanded


def graph_edit_distance(g1: nx.Graph, g2: nx.Graph, k1: float = 1.0, k2: float = 1.0,
                        *, k3: float = 0.0, upper_bound: float | None = None):
    """Exact error-correcting graph edit distance with the paper's costs.

    Parameters
    ----------
    g1, g2 : networkx.Graph
        Undirected graphs whose nodes carry ``volume`` and ``length``
        (normalised, unitless). Self-loops count as edges.
    k1, k2 : float
        Weights of the volume and length terms of node substitution.
    k3 : float
        Weight of the height term (our extension, :mod:`volcap.matching.attributes`;
        0 = the paper). Pairs where a node lacks ``height`` get no height term.
    upper_bound : float, optional
        Only edit paths costing at most this are of interest: when the search
        proves the distance exceeds it, ``(inf, None)`` is returned early.

    Returns
    -------
    cost : float
        The minimum edit cost.
    mapping : dict or None
        g1 node -> g2 node, or None where the g1 node is deleted; inserted g2
        nodes are absent. Among optimal paths the one found first is returned
        (deterministic for a given node order).

    Examples
    --------
    >>> import networkx as nx
    >>> def star(n):  # a trunk and n limbs, equal length and volume shares
    ...     g = nx.star_graph(n)
    ...     nx.set_node_attributes(g, 1 / (n + 1), "length")
    ...     nx.set_node_attributes(g, 1 / (n + 1), "volume")
    ...     return g
    >>> graph_edit_distance(star(3), star(3))
    (0.0, {0: 0, 1: 1, 2: 2, 3: 3})

    One limb more: insert its node (volume 0.2) and edge (0.1), and substitute
    four nodes whose volume and length shares change from 0.25 to 0.2:

    >>> cost, mapping = graph_edit_distance(star(3), star(4))
    >>> round(cost, 9)
    0.7

    References
    ----------
    Paper section 2.3.2c; Riesen & Bunke (2009) for the lower bound.
    """
    check_weights(k1, k2, k3)
    a1 = graph_arrays(g1, "g1", sort=True)
    a2 = graph_arrays(g2, "g2")
    cost, mapping, _ = _search(a1, a2, k1, k2, k3, upper_bound)
    return cost, mapping


def ged_lower_bound(g1: nx.Graph, g2: nx.Graph, k1: float = 1.0, k2: float = 1.0,
                    *, k3: float = 0.0) -> float:
    """Riesen & Bunke's bipartite lower bound of :func:`graph_edit_distance`.

    Node costs plus half the degree difference times ``EDGE_DEL_COST`` per
    assigned pair, minimised by a linear sum assignment. Never exceeds the
    exact distance.
    """

    check_weights(k1, k2, k3)
    a1 = graph_arrays(g1, "g1", sort=True)
    a2 = graph_arrays(g2, "g2")
    return float(_kern.root_bound(a1.vol, a1.length, a1.hgt, a1.adj, a1.loops, a2.vol,
                            a2.length, a2.hgt, a2.adj, a2.loops, float(k1), float(k2),
                            float(k3)))


class Match(NamedTuple):
    """One ranked database match; unpacks as ``(model_id, cost, mapping)``.

    ``mapping``: input node -> model node, or None (deleted branch).
    """

    model_id: str
    cost: float
    mapping: dict


def _model_bounds(query: GraphArrays, index: MatchIndex) -> np.ndarray:
    """Lower bound of the distance from ``query`` to every model, by row.

    The larger of the volume earth mover's bound plus the edge-count bound, and the
    pair-cost bound with the bipartite edge terms
    (:func:`volcap.matching._scan_kernel.model_bounds`), vectorised over the models;
    the height term only adds to substitutions, so the bound holds for any ``k3``.
    """
    half, sl = edge_shares(query.adj, query.loops)
    return _scan.model_bounds(np.sort(query.vol), query.vol, query.length,
                              *height_weights(query.hgt, index.k3),
                              query.vol + EDGE_DEL_COST * sl + half, half,
                              *index.bound_columns, index.k1, index.k2,
                              float(query.n_edges), index.n_edges)


def match(graph: nx.Graph, db, k: int = 3, *, k1: float | None = None,
          k2: float | None = None, k3: float | None = None,
          stats: dict | None = None, max_expanded: int | None = None) -> list[Match]:
    """Rank the models of ``db`` by their edit distance to ``graph``.

    Parameters
    ----------
    graph : networkx.Graph
        Input skeleton graph (nodes with ``volume`` and ``length``).
    db : Database, mapping id -> networkx.Graph, or MatchIndex
        See :func:`build_index`.
    k : int
        Number of matches to return (fewer if the database is smaller).
    k1, k2 : float, optional
        Substitution weights; default: the database's (1, 1 for a mapping).
    k3 : float, optional
        Weight of the branch-height term (our extension); default: the
        database's ``k3`` (0 for a mapping or a database without one).
    stats : dict, optional
        Filled with ``models``, ``cheap_pruned`` (never searched: their cheap
        bound exceeded the k-th best cost), ``bound_pruned`` (stopped at the
        root bipartite bound), ``searched``, ``expanded`` (search nodes) and
        ``exact`` (False when ``max_expanded`` stopped the search).
    max_expanded : int, optional
        Budget of search nodes for the whole query (default: none, exact). A
        graph unlike every model can otherwise cost seconds; with the budget
        spent the best matches found so far are returned.

    Returns
    -------
    list of Match
        Ascending cost, ties by model id. Unless the budget was spent
        (``stats["exact"]`` False), every returned cost is exact and no model
        outside the list is cheaper than the last one returned; otherwise each
        cost is that of a real edit path (an upper bound of the distance).

    Examples
    --------
    A database given as a mapping of model id to graph:

    >>> import networkx as nx
    >>> def star(n):  # a trunk and n limbs, equal length and volume shares
    ...     g = nx.star_graph(n)
    ...     nx.set_node_attributes(g, 1 / (n + 1), "length")
    ...     nx.set_node_attributes(g, 1 / (n + 1), "volume")
    ...     return g
    >>> models = {"three_limbs": star(3), "four_limbs": star(4), "five_limbs": star(5)}
    >>> best = match(star(4), models, k=2)
    >>> [(m.model_id, round(m.cost, 9)) for m in best]
    [('four_limbs', 0.0), ('five_limbs', 0.6)]

    Notes
    -----
    Models are visited in the order of a vectorised lower bound; each that
    passes its root bound gets a real edit path, the k-th lowest cost known caps
    the searches, and the models are searched exactly in batches, cheapest path
    first. The scan stops when the next lower bound exceeds the cap.
    """
    if k < 1:
        raise ValueError(f"k: expected >= 1, got {k}")
    index = index_for(db, k1, k2, k3)
    query = graph_arrays(graph, "graph", sort=True)
    if max_expanded is not None and max_expanded < 1:
        raise ValueError(f"max_expanded: expected >= 1 or None, got {max_expanded}")
    info = {"models": len(index.ids), "cheap_pruned": 0, "bound_pruned": 0,
            "searched": 0, "expanded": 0, "exact": True}
    found = []
    if index.ids:
        lbs = _model_bounds(query, index)
        order, n_sorted = _scan_order(lbs, _SCAN.sorted_models)
        costs, rows, assign, n_found, st = _scan.scan_models(
            query.vol, query.length, query.hgt, query.adj, query.loops, *index.packed,
            order, lbs, int(k), index.k1, index.k2, index.k3, _UB_SLACK,
            _UNBOUNDED if max_expanded is None else int(max_expanded), _SCAN.batch_models,
            n_sorted)
        info.update(cheap_pruned=int(st[0]), bound_pruned=int(st[1]), searched=int(st[2]),
                    expanded=int(st[3]), exact=not st[4])
        for i in range(int(n_found)):
            r = int(rows[i])
            mapping = {n: (index.arrays[r].nodes[j] if j >= 0 else None)
                       for n, j in zip(query.nodes, assign[i])}
            found.append((float(costs[i]), r, mapping))
    if stats is not None:
        stats.update(info)
    return [Match(index.ids[r], cost, mapping) for cost, r, mapping in found]


def label_branches(graph: nx.Graph, model_graph: nx.Graph, mapping: Mapping) -> dict:
    """Part label of every input branch from a match (paper 2.3.2, Fig. 6).

    Parameters
    ----------
    graph : networkx.Graph
        The input skeleton graph.
    model_graph : networkx.Graph
        The matched model graph; nodes carry ``label`` (Table 1).
    mapping : mapping
        Input node -> model node or None, as returned by :func:`match`.

    Returns
    -------
    dict
        Input node -> label; branches deleted by the edit path are "UNLABELED".
    """
    out = {}
    for n in graph.nodes:
        m = mapping.get(n)
        if m is None:
            out[n] = "UNLABELED"
            continue
        if m not in model_graph.nodes:
            raise ValueError(f"mapping: node {n!r} maps to {m!r}, not a node of the model")
        out[n] = model_graph.nodes[m].get("label", "UNLABELED")
    return out


def confidence(matches) -> float:
    """Margin of the best match: runner-up cost minus best cost.

    Returns ``inf`` for a single match (no competitor) and ``nan`` for none.
    A margin of 0 means the topology is ambiguous.
    """
    matches = list(matches)
    if not matches:
        return math.nan
    if len(matches) == 1:
        return math.inf
    return float(matches[1][1] - matches[0][1])
