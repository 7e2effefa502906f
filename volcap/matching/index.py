"""The model graphs of an MGDB as arrays, prepared once for repeated queries (paper 2.3.2c).

:func:`volcap.matching.edit_distance.match` compares an input graph with every
model graph of the database; the compiled scan reads the models' node
attributes and adjacency as stacked, zero-padded arrays (:class:`MatchIndex`).
:func:`build_index` makes them from networkx graphs; for a database loaded
from its compiled index (:class:`volcap.mgdb.table.GraphTable`) they are made
directly from the index's columns with a few vectorised numpy operations
(:func:`index_from_columns`), so a fresh process builds no graph object. Both
give the same arrays, bit for bit.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import NamedTuple

import networkx as nx
import numpy as np

__all__ = ["GraphArrays", "graph_arrays", "check_weights", "MatchIndex", "build_index",
           "index_from_columns", "index_for", "height_weights", "edge_shares", "EDGE_COST"]

#: Cost of deleting or inserting one edge (paper 2.3.2c), as the compiled kernels charge
#: it; here so that the index needs no kernel module (and no numba) to be built.
EDGE_COST = 0.1


class GraphArrays(NamedTuple):
    """Node attributes and adjacency of one graph, in a fixed node order."""

    nodes: list
    vol: np.ndarray
    length: np.ndarray
    hgt: np.ndarray  # NaN where a node has no height
    adj: np.ndarray
    loops: np.ndarray
    n_edges: int


def _check_attrs(g: nx.Graph, where: str) -> None:
    """Raise a ValueError naming the first node with a bad ``volume``/``length``."""
    for n, attrs in g.nodes(data=True):
        for key in ("volume", "length"):
            if key not in attrs:
                raise ValueError(f"{where}: node {n!r}: missing attribute {key!r}")
            try:
                v = float(attrs[key])
            except (TypeError, ValueError):
                raise ValueError(f"{where}: node {n!r}: {key}: not a number: "
                                 f"{attrs[key]!r}") from None
            if not math.isfinite(v) or v < 0:
                raise ValueError(f"{where}: node {n!r}: {key}: expected a finite "
                                 f"value >= 0, got {v!r}")
        if "height" in attrs:
            try:
                h = float(attrs["height"])
            except (TypeError, ValueError):
                raise ValueError(f"{where}: node {n!r}: height: not a number: "
                                 f"{attrs['height']!r}") from None
            if not math.isfinite(h):
                raise ValueError(f"{where}: node {n!r}: height: expected a finite "
                                 f"value, got {h!r}")


def graph_arrays(g: nx.Graph, where: str = "graph", *, sort: bool = False) -> GraphArrays:
    """Node attributes and adjacency of ``g`` as arrays, validated.

    With ``sort`` the nodes are ordered by volume, largest first (ties keep the
    graph's order), which is the order the search assigns them in.
    """
    if not isinstance(g, nx.Graph) or g.is_directed() or g.is_multigraph():
        raise ValueError(f"{where}: expected an undirected networkx.Graph, got "
                         f"{type(g).__name__}")
    nodes = list(g._node)
    try:
        vol = np.array([d["volume"] for d in g._node.values()], float)
        length = np.array([d["length"] for d in g._node.values()], float)
        hgt = np.array([d.get("height", math.nan) for d in g._node.values()], float)
        has_h = np.array(["height" in d for d in g._node.values()], bool)
        ok = bool(np.isfinite(vol).all() and np.isfinite(length).all()
                  and (vol >= 0).all() and (length >= 0).all()
                  and np.isfinite(hgt[has_h]).all())
    except (KeyError, TypeError, ValueError):
        ok = False
    if not ok:
        _check_attrs(g, where)
    if sort:
        order = np.argsort(-vol, kind="stable")
        nodes = [nodes[i] for i in order]
        vol = vol[order]
        length = length[order]
        hgt = hgt[order]
    index = {n: i for i, n in enumerate(nodes)}
    adj = np.zeros((len(nodes), len(nodes)), np.uint8)
    loops = np.zeros(len(nodes), np.uint8)
    n_edges = 0
    for u, nbrs in g._adj.items():
        i = index[u]
        for v in nbrs:
            j = index[v]
            if i == j:
                loops[i] = 1
                n_edges += 2  # counted once below, like the other edges
            else:
                adj[i, j] = 1
                n_edges += 1
    return GraphArrays(nodes, vol, length, hgt, adj, loops, n_edges // 2)


def check_weights(k1, k2, k3) -> None:
    """Raise a ValueError unless ``k1``, ``k2``, ``k3`` are finite numbers >= 0."""
    for name, w in (("k1", k1), ("k2", k2), ("k3", k3)):
        if not (isinstance(w, (int, float, np.floating)) and math.isfinite(w) and w >= 0):
            raise ValueError(f"{name}: expected a finite number >= 0, got {w!r}")


@dataclass(frozen=True, eq=False)
class MatchIndex:
    """A database prepared for repeated queries (arrays of every model graph).

    Build with :func:`build_index`; pass to :func:`volcap.matching.edit_distance.match`
    in place of the database. Rows are the models sorted by id; ``graphs`` and
    ``arrays`` are sequences by row (built on access for an index made from
    columns).
    """

    ids: tuple
    graphs: Sequence
    arrays: Sequence
    k1: float
    k2: float
    sorted_vol: np.ndarray  # (n_models, max_nodes): volumes ascending, zero-padded left
    n_edges: np.ndarray
    k3: float = 0.0
    #: The models' arrays stacked and zero-padded for the compiled scan:
    #: (sizes, vol, length, hgt, adj, loops), see :func:`_pack`.
    packed: tuple = ()

    @cached_property
    def bound_columns(self) -> tuple:
        """The models' node arrays transposed for the vectorised cheap bound.

        ``(count, sorted_vol_t, ins_t, volp_t, len_t, h_t, w_t, half_t, perm)``: columns
        are the models by size, largest first (``perm``: column -> row), row ``j`` their
        node ``j``; ``count[j]`` models have one. ``volp_t`` holds ``k1`` times the volume
        and 1e9 where there is no node (never the cheapest pair), ``len_t`` ``k2`` times
        the length, ``h_t`` 0 and ``w_t`` 0 where a node has no height, ``w_t`` = ``k3``
        elsewhere; ``half_t`` is half the node's degree times the edge cost and ``ins_t``
        its insertion entry of the root's assignment (volume, self-loop, half its edges).
        See :func:`volcap.matching._scan_kernel.model_bounds`.
        """
        sizes, vol, length, hgt, adj, loops = self.packed
        perm = np.argsort(-sizes, kind="stable")
        w = vol.shape[1]
        count = np.array([(sizes > j).sum() for j in range(w)], np.int64)
        col = lambda a: np.ascontiguousarray(a[perm].T)
        volp = np.where(np.arange(w) < sizes[:, None], self.k1 * vol, 1e9)
        h, wt = height_weights(hgt, self.k3)
        half, sl = edge_shares(adj, loops)
        return (count, col(self.sorted_vol), col(vol + EDGE_COST * sl + half), col(volp),
                col(self.k2 * length), col(h), col(wt), col(half), perm)


def edge_shares(adj: np.ndarray, loops: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Half of each node's edges times the edge cost, and its self-loop flag (0 / 1).

    ``adj`` (..., n, n) and ``loops`` (..., n) as in :class:`GraphArrays`: the terms by
    which Riesen & Bunke's bipartite costs charge a node for its edges.
    """
    return 0.5 * EDGE_COST * adj.sum(-1, dtype=np.float64), loops.astype(np.float64)


def height_weights(hgt: np.ndarray, k3: float) -> tuple[np.ndarray, np.ndarray]:
    """NaN-free heights and their weights: ``(hgt or 0, k3 or 0)`` where a node has a
    height or not, so that a pair's height cost is ``min(w1, w2) |h1 - h2|``."""
    missing = np.isnan(hgt)
    return np.where(missing, 0.0, hgt), np.where(missing, 0.0, k3)


class _Rows(Sequence):
    """A read-only sequence whose item ``r`` is ``make(r)``, made once on first access."""

    def __init__(self, n: int, make: Callable[[int], object]):
        self._n, self._make, self._done = n, make, {}

    def __len__(self) -> int:
        return self._n

    def __getitem__(self, r):
        if isinstance(r, slice):
            return [self[i] for i in range(*r.indices(self._n))]
        r = range(self._n)[r]  # IndexError and negative indices as a tuple has them
        if r not in self._done:
            self._done[r] = self._make(r)
        return self._done[r]


def _pack(arrays) -> tuple:
    n = len(arrays)
    w = max((len(a.nodes) for a in arrays), default=0)
    sizes = np.array([len(a.nodes) for a in arrays], np.int64)
    vol, length, hgt = np.zeros((n, w)), np.zeros((n, w)), np.full((n, w), math.nan)
    adj, loops = np.zeros((n, w, w), np.uint8), np.zeros((n, w), np.uint8)
    for r, a in enumerate(arrays):
        m = len(a.nodes)
        vol[r, :m], length[r, :m], hgt[r, :m] = a.vol, a.length, a.hgt
        adj[r, :m, :m], loops[r, :m] = a.adj, a.loops
    return sizes, vol, length, hgt, adj, loops


def _model_graph(m):
    # nx.Graph has a ``.graph`` attribute dict of its own: test the type first.
    return m if isinstance(m, nx.Graph) else getattr(m, "graph", m)


def _sorted_vol(vol: np.ndarray) -> np.ndarray:
    """Each row's volumes ascending, right-aligned after zeros (rows are zero-padded)."""
    return np.sort(vol, axis=1)  # volumes are >= 0, so the padding sorts first


def _reweighted(index: MatchIndex, k1, k2, k3) -> MatchIndex:
    if ((k1 is None or k1 == index.k1) and (k2 is None or k2 == index.k2)
            and (k3 is None or k3 == index.k3)):
        return index
    out = MatchIndex(index.ids, index.graphs, index.arrays,
                     index.k1 if k1 is None else float(k1),
                     index.k2 if k2 is None else float(k2), index.sorted_vol, index.n_edges,
                     index.k3 if k3 is None else float(k3), index.packed)
    check_weights(out.k1, out.k2, out.k3)
    return out


def build_index(db, *, k1: float | None = None, k2: float | None = None,
                k3: float | None = None) -> MatchIndex:
    """Prepare ``db`` for :func:`volcap.matching.edit_distance.match`.

    Parameters
    ----------
    db : Database, mapping or MatchIndex
        An object with ``.graphs`` (id -> object with ``.graph``) and ``.k1``,
        ``.k2`` and optionally ``.k3`` (:class:`volcap.mgdb.database.Database`), or a
        plain mapping id -> networkx.Graph (then ``k1 = k2 = 1``, ``k3 = 0``
        unless given). A database whose ``graphs`` still hold exactly the
        columns they were loaded from is indexed from those
        (:func:`index_from_columns`).
    k1, k2, k3 : float, optional
        Override the database's weights.
    """
    if isinstance(db, MatchIndex):
        return _reweighted(db, k1, k2, k3)
    if hasattr(db, "graphs") and not isinstance(db, Mapping):
        dk1, dk2 = float(getattr(db, "k1", 1.0)), float(getattr(db, "k2", 1.0))
        dk3 = float(getattr(db, "k3", 0.0))
        table = db.graphs
        if callable(getattr(table, "unchanged", None)) and table.unchanged():
            c = table.columns
            a = c.arrays
            out = index_from_columns(c.ids, a["node_start"], a["volume"], a["length"],
                                     a["height"], a["edge_start"], a["edges"],
                                     node_ids=table.node_ids,
                                     graph=lambda gid: _model_graph(table[gid]),
                                     k1=dk1, k2=dk2, k3=dk3)
            return _reweighted(out, k1, k2, k3)
        items = [(mid, _model_graph(m)) for mid, m in db.graphs.items()]
    elif isinstance(db, Mapping):
        items = [(mid, _model_graph(m)) for mid, m in db.items()]
        dk1, dk2, dk3 = 1.0, 1.0, 0.0
    else:
        raise ValueError(f"db: expected a Database, a mapping id -> graph or a "
                         f"MatchIndex, got {type(db).__name__}")
    items.sort(key=lambda t: str(t[0]))
    arrays = tuple(graph_arrays(g, f"model {mid!r}") for mid, g in items)
    packed = _pack(arrays)
    out = MatchIndex(tuple(mid for mid, _ in items), tuple(g for _, g in items), arrays,
                     dk1 if k1 is None else float(k1), dk2 if k2 is None else float(k2),
                     _sorted_vol(packed[1]),
                     np.array([a.n_edges for a in arrays], float),
                     dk3 if k3 is None else float(k3), packed)
    check_weights(out.k1, out.k2, out.k3)
    return out


def index_from_columns(ids: Sequence[str], node_start: np.ndarray, volume: np.ndarray,
                       length: np.ndarray, height: np.ndarray, edge_start: np.ndarray,
                       edges: np.ndarray, *, node_ids: Callable[[int], list],
                       graph: Callable[[str], nx.Graph], k1: float = 1.0, k2: float = 1.0,
                       k3: float = 0.0) -> MatchIndex:
    """:func:`build_index` of model graphs given as columns, without building them.

    Parameters
    ----------
    ids : sequence of str
        Model ids, one per column row (any order; the index sorts them).
    node_start, edge_start : (n + 1,) int arrays
        Model ``r``'s nodes are rows ``node_start[r]:node_start[r + 1]`` of
        ``volume``, ``length``, ``height``; its edges rows
        ``edge_start[r]:edge_start[r + 1]`` of ``edges``.
    volume, length : (N,) float arrays
        Normalised node attributes (unitless, >= 0), in each graph's node order.
    height : (N,) float array
        Normalised branch height in [0, 1], NaN where a node has none.
    edges : (E, 2) int array
        Node positions within the model (no self-loops, no duplicates).
    node_ids : callable(int) -> list
        The node ids of column row ``r`` (only called for models a query matches).
    graph : callable(str) -> networkx.Graph
        The model graph of an id, for :attr:`MatchIndex.graphs` (only called on access).
    k1, k2, k3 : float
        Substitution weights.

    Returns
    -------
    MatchIndex
        Equal to ``build_index`` of the same graphs, array for array.
    """
    node_start = np.asarray(node_start, np.int64)
    edge_start = np.asarray(edge_start, np.int64)
    n = len(ids)
    perm = np.array(sorted(range(n), key=ids.__getitem__), np.int64)  # rows by id, as build_index
    row_of = np.empty(n, np.int64)
    row_of[perm] = np.arange(n)
    counts = np.diff(node_start)
    sizes = counts[perm]
    w = int(sizes.max()) if n else 0
    owner = np.repeat(np.arange(n), counts)
    rows = row_of[owner]
    cols = np.arange(len(owner)) - node_start[owner]
    vol, lng, hgt = np.zeros((n, w)), np.zeros((n, w)), np.full((n, w), math.nan)
    nodes = slice(node_start[0], node_start[-1])  # node_start[0] is 0
    vol[rows, cols], lng[rows, cols], hgt[rows, cols] = volume[nodes], length[nodes], height[nodes]
    adj, loops = np.zeros((n, w, w), np.uint8), np.zeros((n, w), np.uint8)
    e_counts = np.diff(edge_start)
    e_rows = row_of[np.repeat(np.arange(n), e_counts)]
    e = np.asarray(edges, np.int64).reshape(-1, 2)
    adj[e_rows, e[:, 0], e[:, 1]] = 1
    adj[e_rows, e[:, 1], e[:, 0]] = 1
    packed = (sizes, vol, lng, hgt, adj, loops)
    sorted_ids = tuple(ids[r] for r in perm.tolist())

    def arrays(r: int) -> GraphArrays:
        m = int(sizes[r])
        return GraphArrays(node_ids(int(perm[r])), vol[r, :m], lng[r, :m], hgt[r, :m],
                           adj[r, :m, :m], loops[r, :m], int(e_counts[perm[r]]))

    out = MatchIndex(sorted_ids, _Rows(n, lambda r: graph(sorted_ids[r])), _Rows(n, arrays),
                     float(k1), float(k2), _sorted_vol(vol),
                     e_counts[perm].astype(float), float(k3), packed)
    check_weights(out.k1, out.k2, out.k3)
    return out


# Indexes of Database objects, so that repeated queries do not rebuild them.
_INDEX_CACHE: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def index_for(db, k1=None, k2=None, k3=None) -> MatchIndex:
    """:func:`build_index` of ``db``, kept for as long as ``db`` lives and is unchanged."""
    if isinstance(db, MatchIndex) or isinstance(db, Mapping):
        return build_index(db, k1=k1, k2=k2, k3=k3)
    graphs = getattr(db, "graphs", {})
    if callable(getattr(graphs, "unchanged", None)) and graphs.unchanged():
        key = ("columns", id(graphs), id(graphs.columns))
    else:  # detects graphs added, removed or replaced since the index was built
        key = tuple(map(id, graphs.values()))
    try:
        cached = _INDEX_CACHE.get(db)
    except TypeError:
        cached = None
    if cached is not None and cached[0] == key:
        index = cached[1]
    else:
        index = build_index(db)
        try:
            _INDEX_CACHE[db] = (key, index)
        except TypeError:
            pass
    return build_index(index, k1=k1, k2=k2, k3=k3)
