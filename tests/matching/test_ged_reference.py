"""The exact search against the frozen old search (tests/fixtures/ged_reference.py).

The incremental edge counts, the dual bounds, the child bounds, the root cut and the
bipartite first models change how many search nodes are expanded, never the result:
the same cost bit for bit, the same mapping (the first optimal path of the same
depth-first order, so ties between optimal paths break the same way), and the same
ranked models. Small pairs are also checked against networkx's exact
``graph_edit_distance`` (ours <= networkx; see test_matching.py for why not ==).
"""

from __future__ import annotations

import random

import networkx as nx
import numpy as np
import pytest

from tests.fixtures.ged_reference import ged_reference, match_reference
from tests.matching.test_matching import (NX_COSTS, brute_force, line_graph_of_tree,
                                          nx_costs, random_graph, with_heights)
from volcap.matching.edit_distance import (_SCAN, _UB_SLACK, _UNBOUNDED, _kern, _model_bounds,
                                           _scan, _scan_order, build_index,
                                           graph_edit_distance, match)
from volcap.matching.index import graph_arrays


def _new(a1, a2, k3=0.0, best_init=np.inf, max_expanded=_UNBOUNDED):
    return _kern.ged_search(a1.vol, a1.length, a1.hgt, a1.adj, a1.loops, a2.vol, a2.length,
                            a2.hgt, a2.adj, a2.loops, 1.0, 1.0, float(k3), float(best_init),
                            int(max_expanded))


def _pairs(seed: int, count: int, n_max: int):
    rng = random.Random(seed)
    for _ in range(count):
        n1, n2 = rng.randint(1, n_max), rng.randint(1, n_max)
        g1 = random_graph(rng, n1, rng.uniform(0.1, 0.6), loops=rng.random() < 0.3)
        g2 = random_graph(rng, n2, rng.uniform(0.1, 0.6), loops=rng.random() < 0.3)
        k3 = rng.choice([0.0, 0.0, 1.0, 2.0])
        if k3:
            g1, g2 = with_heights(g1, rng, 0.2), with_heights(g2, rng, 0.2)
        yield g1, g2, k3


def _same_search(g1, g2, k3, best_init=np.inf):
    a1, a2 = graph_arrays(g1, sort=True), graph_arrays(g2)
    old = ged_reference(a1, a2, k3=k3, best_init=best_init)
    new = _new(a1, a2, k3, best_init)
    assert new[2] == old[2]                      # found
    assert new[0] == old[0] or not old[2]        # cost, bit for bit
    assert np.array_equal(new[1], old[1])        # the same optimal path
    assert new[3] <= old[3]                      # never more search nodes
    return old


@pytest.mark.parametrize("seed", range(4))
def test_random_pairs_equal_the_reference_bit_for_bit(seed):
    for g1, g2, k3 in _pairs(seed, 60, 9):
        old = _same_search(g1, g2, k3)
        # with an upper bound just above and just below the distance
        _same_search(g1, g2, k3, old[0] + 1e-9)
        _same_search(g1, g2, k3, old[0] - 1e-6)


def test_large_pairs_equal_the_reference_and_expand_fewer_nodes():
    rng = random.Random(11)
    fewer = 0
    for trial in range(12):
        # body-like inputs (line graphs of trees: limbs meeting at junctions) of 11-16
        # branches against models of 8-13, the sizes where the search is slow
        g1 = with_heights(line_graph_of_tree(
            nx.random_labeled_tree(rng.randint(12, 17), seed=rng.randint(0, 10**6)), rng), rng)
        g2 = with_heights(line_graph_of_tree(
            nx.random_labeled_tree(rng.randint(9, 14), seed=rng.randint(0, 10**6)), rng), rng)
        a1, a2 = graph_arrays(g1, sort=True), graph_arrays(g2)
        old = ged_reference(a1, a2, k3=1.0)
        new = _new(a1, a2, 1.0)
        assert new[0] == old[0] and np.array_equal(new[1], old[1])
        fewer += new[3] < old[3]
    assert fewer >= 6


def test_small_pairs_against_networkx_exact_and_brute_force():
    for g1, g2, k3 in _pairs(21, 40, 5):
        cost, mapping = graph_edit_distance(g1, g2, k3=k3)
        assert cost == pytest.approx(brute_force(g1, g2, k3=k3), abs=1e-9)
        # networkx prices a self-loop otherwise than the paper's edge deletion
        if not any(nx.number_of_selfloops(g) for g in (g1, g2)):
            ref = nx.graph_edit_distance(g1, g2, **(nx_costs(k3) if k3 else NX_COSTS))
            assert cost <= ref + 1e-9
        _same_search(g1, g2, k3)


def test_identical_nodes_break_ties_as_the_reference():
    # two model nodes with equal attributes: both optimal paths cost the same; the
    # reference's (first in its depth-first order) must be returned
    g = nx.path_graph(4)
    for n in g:
        g.nodes[n].update(volume=0.25, length=0.25)
    q = g.copy()
    q.nodes[0]["volume"] = 0.3
    _same_search(q, g, 0.0)
    _same_search(g, g, 0.0)


def _db(rng: random.Random, size: int) -> dict:
    db = {}
    for i in range(size):
        tree = nx.random_labeled_tree(rng.randint(5, 12), seed=rng.randint(0, 10**6))
        db[f"m{i:03d}"] = with_heights(line_graph_of_tree(tree, rng), rng)
    return db


@pytest.mark.parametrize("seed", range(3))
def test_database_scan_equals_the_reference(seed):
    rng = random.Random(seed)
    db = _db(rng, 120)
    db["dup_a"] = db["m007"].copy()  # exact ties between models: id order decides
    db["dup_b"] = db["m007"].copy()
    index = build_index(db, k3=1.0)
    queries = [db["m007"]] + [with_heights(line_graph_of_tree(
        nx.random_labeled_tree(rng.randint(6, 15), seed=rng.randint(0, 10**6)), rng), rng)
        for _ in range(8)]
    for q in queries:
        for k in (1, 3):
            old = match_reference(q, index, k)
            a = graph_arrays(q, sort=True)
            lbs = _model_bounds(a, index)
            for n_batch, n_sorted in ((1, len(lbs)), (_SCAN.batch_models, 20), (200, 5)):
                order, n_sorted = _scan_order(lbs, n_sorted)
                new = _scan.scan_models(a.vol, a.length, a.hgt, a.adj, a.loops, *index.packed,
                                        order, lbs, k, index.k1, index.k2, index.k3,
                                        _UB_SLACK, _UNBOUNDED, n_batch, n_sorted)
                n = int(old[3])
                assert int(new[3]) == n
                assert np.array_equal(new[0][:n], old[0][:n])   # costs, bit for bit
                assert np.array_equal(new[1][:n], old[1][:n])   # models
                assert np.array_equal(new[2][:n], old[2][:n])   # mappings
                assert new[4][3] <= old[4][3] and not new[4][4]
        got = match(q, index, k=3)
        assert [m.cost for m in got] == list(old[0][:int(old[3])])


def test_budget_is_spent_no_sooner_than_the_reference():
    rng = random.Random(3)
    db = _db(rng, 80)
    index = build_index(db, k3=1.0)
    q = with_heights(line_graph_of_tree(nx.random_labeled_tree(18, seed=4), rng), rng)
    for budget in (50, 200, 1000):
        old = match_reference(q, index, 3, budget)
        stats: dict = {}
        match(q, index, k=3, max_expanded=budget, stats=stats)
        assert stats["expanded"] <= budget
        if not old[4][4]:      # the reference finished within the budget: so do we
            assert stats["exact"]


def test_scan_order_sorts_the_lowest_bounds_first():
    rng = np.random.default_rng(0)
    lbs = rng.choice([0.1, 0.2, 0.3, 0.5], 300) + rng.random(300) * (rng.random(300) < 0.5)
    order, n = _scan_order(lbs, 40)
    assert n >= 40 and sorted(order.tolist()) == list(range(300))
    full = np.argsort(lbs, kind="stable")
    assert np.array_equal(order[:n], full[:n])        # ascending, ties by row
    assert lbs[order[n:]].min() > lbs[order[n - 1]]
    order, n = _scan_order(lbs, 500)
    assert n == 300 and np.array_equal(order, full)
