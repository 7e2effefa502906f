"""Benchmark of the exact graph matcher (volcap.matching.edit_distance), paper section 2.3.2c.

Measures, on realistic skeleton graphs (line graphs of random body-like trees,
6-9 branches, perturbed attributes):

* the median speed-up of :func:`volcap.matching.edit_distance.graph_edit_distance` over
  networkx's exact ``graph_edit_distance`` with the same costs (floor: 100x);
* the time of one whole-database query (:func:`volcap.matching.edit_distance.match`, k=3) on
  a 23-graph database (the paper's size; target <= 2 ms) and on a 1,000-graph
  database (target <= 50 ms), after the index is built;
* the same with the branch-height term (``k3 = 1``, our extension; graphs carry
  a ``height`` per node), against networkx with the same costs.

Run as a script: ``python scripts/bench_matching.py``.
"""

from __future__ import annotations

import json
import statistics
import sys
import time
from pathlib import Path

import networkx as nx
import numpy as np

# Run as a script (python scripts/bench_matching.py), not installed: the repository root
# goes first on sys.path so that volcap and synth import from this checkout.
REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))

from volcap.matching.edit_distance import build_index, graph_edit_distance, match

_NX_COSTS = dict(
    node_subst_cost=lambda a, b: abs(a["volume"] - b["volume"]) + abs(a["length"] - b["length"]),
    node_del_cost=lambda a: a["volume"], node_ins_cost=lambda a: a["volume"],
    edge_subst_cost=lambda a, b: 0.0, edge_del_cost=lambda e: 0.1,
    edge_ins_cost=lambda e: 0.1)

# Skeleton trees of the body (junction/end vertices; every edge is a branch)
# named by their branches' (volume, length) shares: the standard five-limb
# star, arms merged into the trunk, one arm merged, a forearm sticking out.
_BODIES = [
    # (edges between skeleton vertices, volume share, length share) per branch
    [((0, 1), .12, .12), ((1, 2), .40, .20), ((1, 3), .08, .16), ((1, 4), .08, .16),
     ((2, 5), .16, .18), ((2, 6), .16, .18)],
    [((0, 2), .68, .45), ((2, 5), .16, .27), ((2, 6), .16, .28)],
    [((0, 1), .12, .13), ((1, 2), .48, .25), ((1, 3), .08, .22), ((2, 5), .16, .20),
     ((2, 6), .16, .20)],
    [((0, 1), .12, .12), ((1, 7), .42, .16), ((7, 2), .04, .04), ((7, 8), .04, .10),
     ((1, 3), .08, .16), ((2, 5), .15, .21), ((2, 6), .15, .21)],
]


# Normalised height of each skeleton vertex of _BODIES (head top 1, feet 0,
# hands hanging at the hips): branch heights are the mean of their ends.
_VERTEX_Z = {0: 1.0, 1: 0.82, 2: 0.5, 3: 0.5, 4: 0.5, 5: 0.0, 6: 0.0, 7: 0.7, 8: 0.6}


def _nx_costs(k3: float) -> dict:
    def sub(a, b):
        return _NX_COSTS["node_subst_cost"](a, b) + k3 * abs(a["height"] - b["height"])
    return dict(_NX_COSTS, node_subst_cost=sub) if k3 else _NX_COSTS


def body_graph(rng: np.random.Generator, whiskers: int | None = None) -> nx.Graph:
    """A realistic skeleton graph: a body tree, noisy shares, optional whiskers."""
    edges = list(_BODIES[rng.integers(len(_BODIES))])
    n_vert = 1 + max(max(e) for e, _, _ in edges)
    n_wh = int(rng.integers(0, 4)) if whiskers is None else whiskers
    for _ in range(n_wh):
        # a whisker: a tiny branch off a random skeleton vertex
        edges.append(((int(rng.integers(n_vert)), n_vert), .01, .02))
        n_vert += 1
    tree = nx.Graph()
    for k, ((a, b), v, l) in enumerate(edges):
        tree.add_edge(a, b, branch=k, volume=v, length=l)
    g = nx.Graph()
    vol = np.array([d["volume"] for _, _, d in tree.edges(data=True)])
    ln = np.array([d["length"] for _, _, d in tree.edges(data=True)])
    vol = vol * rng.uniform(0.75, 1.25, vol.size)
    ln = ln * rng.uniform(0.75, 1.25, ln.size)
    vol, ln = vol / vol.sum(), ln / ln.sum()
    z = {x: _VERTEX_Z.get(x, float(rng.uniform())) for x in tree.nodes}
    for (a, b, d), v, l in zip(tree.edges(data=True), vol, ln):
        # a noisy stand-in for volcap.matching.attributes.branch_heights
        h = 0.5 * (z[a] + z[b]) + rng.normal(0.0, 0.05)
        g.add_node(d["branch"], volume=float(v), length=float(l),
                   height=float(np.clip(h, 0.0, 1.0)))
    for x in tree.nodes:
        inc = [d["branch"] for _, _, d in tree.edges(x, data=True)]
        for i in range(len(inc)):
            for j in range(i + 1, len(inc)):
                g.add_edge(inc[i], inc[j])
    return nx.convert_node_labels_to_integers(g)


def _sized(rng, lo: int = 6, hi: int = 9) -> nx.Graph:
    """A body graph of ``lo``-``hi`` branches (whiskers added as needed)."""
    while True:
        g = body_graph(rng)
        if lo <= g.number_of_nodes() <= hi:
            return g


def _time(fn, repeat: int) -> float:
    best = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best.append(time.perf_counter() - t)
    return statistics.median(best)


def bench_matching(n_pairs: int = 12, seed: int = 0, k3: float = 0.0) -> dict:
    """Run the benchmark; returns the measured numbers (seconds, ratios).

    ``k3``: weight of the branch-height term (0 = the paper's cost).
    """
    rng = np.random.default_rng(seed)
    graph_edit_distance(body_graph(rng), body_graph(rng), k3=k3)  # compile / load the kernel
    speedups, ours_s, nx_s = [], [], []
    for _ in range(n_pairs):
        g1, g2 = _sized(rng), _sized(rng)
        t_ours = _time(lambda: graph_edit_distance(g1, g2, k3=k3), 5)
        t = time.perf_counter()
        ref = nx.graph_edit_distance(g1, g2, **_nx_costs(k3))
        t_nx = time.perf_counter() - t
        ours = graph_edit_distance(g1, g2, k3=k3)[0]
        assert ours <= ref + 1e-9, (ours, ref)
        speedups.append(t_nx / t_ours)
        ours_s.append(t_ours)
        nx_s.append(t_nx)
    out = {"k3": k3, "pairs": n_pairs, "median_speedup_vs_networkx": statistics.median(speedups),
           "median_ours_s": statistics.median(ours_s),
           "median_networkx_s": statistics.median(nx_s)}
    for size in (23, 1000):
        db = {f"m{i:04d}": _sized(rng) for i in range(size)}
        index = build_index(db, k3=k3)
        queries = [_sized(rng) for _ in range(20)]
        times, pruned = [], []
        for q in queries:
            times.append(_time(lambda: match(q, index, k=3), 3))
            st = {}
            match(q, index, k=3, stats=st)
            pruned.append(st["cheap_pruned"] + st["bound_pruned"])
        out[f"db{size}_query_median_s"] = statistics.median(times)
        out[f"db{size}_query_max_s"] = max(times)
        out[f"db{size}_never_searched_fraction"] = float(np.mean(pruned)) / size
    big = body_graph(rng, whiskers=12)
    out["whiskers_nodes"] = big.number_of_nodes()
    model = _sized(rng)
    out["whiskers_ged_s"] = _time(lambda: graph_edit_distance(big, model, k3=k3), 3)
    return out


if __name__ == "__main__":
    print(json.dumps([bench_matching(), bench_matching(k3=1.0)], indent=2))
