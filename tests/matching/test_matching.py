"""Tests of volcap.matching.edit_distance: exact GED against brute force and networkx, DB search."""

from __future__ import annotations

import itertools
import math
import random
from types import SimpleNamespace

import networkx as nx
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from volcap.matching.edit_distance import (EDGE_DEL_COST, Match, build_index, confidence,
                             edit_path_cost, ged_lower_bound, graph_edit_distance,
                             label_branches, match, node_del_cost, node_sub_cost)
from volcap.matching import _ged_kernel, _scan_kernel
from volcap.matching.edit_distance import _model_bounds
from volcap.matching.index import graph_arrays

NX_COSTS = dict(
    node_subst_cost=lambda a, b: node_sub_cost(a, b),
    node_del_cost=node_del_cost, node_ins_cost=node_del_cost,
    edge_subst_cost=lambda a, b: 0.0,
    edge_del_cost=lambda e: EDGE_DEL_COST, edge_ins_cost=lambda e: EDGE_DEL_COST)


def make_graph(vols, lens, edges) -> nx.Graph:
    g = nx.Graph()
    for i, (v, l) in enumerate(zip(vols, lens)):
        g.add_node(i, volume=float(v), length=float(l))
    g.add_edges_from(edges)
    return g


def random_graph(rng: random.Random, n: int, p: float, loops: bool = False) -> nx.Graph:
    vols = np.array([rng.random() + 1e-3 for _ in range(n)])
    lens = np.array([rng.random() + 1e-3 for _ in range(n)])
    edges = [(i, j) for i in range(n) for j in range(i + (0 if loops else 1), n)
             if rng.random() < (p / 3 if i == j else p)]
    return make_graph(vols / vols.sum(), lens / lens.sum(), edges)


def brute_force(g1, g2, k1=1.0, k2=1.0, k3=0.0):
    """Minimum of edit_path_cost over every injective partial node mapping."""
    n1, n2 = list(g1), list(g2)
    best = math.inf
    for k in range(min(len(n1), len(n2)) + 1):
        for sub in itertools.combinations(n1, k):
            for img in itertools.permutations(n2, k):
                m = dict.fromkeys(n1)
                m.update(zip(sub, img))
                best = min(best, edit_path_cost(g1, g2, m, k1, k2, k3=k3))
    return best


@st.composite
def graph_pairs(draw):
    seed = draw(st.integers(0, 2**32 - 1))
    rng = random.Random(seed)
    n1 = draw(st.integers(1, 9))
    # keep brute force and networkx tractable: the larger g1, the smaller g2
    n2 = draw(st.integers(1, {True: 4, False: 6}[n1 > 6]))
    p = draw(st.sampled_from([0.2, 0.4, 0.7]))
    swap = draw(st.booleans())
    g1, g2 = random_graph(rng, n1, p), random_graph(rng, n2, p)
    return (g2, g1) if swap else (g1, g2)


@settings(max_examples=220, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(graph_pairs())
def test_exact_against_brute_force_and_networkx(pair):
    g1, g2 = pair
    cost, mapping = graph_edit_distance(g1, g2)
    # the returned mapping is a valid edit path of exactly that cost
    assert set(mapping) == set(g1)
    assert abs(edit_path_cost(g1, g2, mapping) - cost) < 1e-9
    # optimal: equal to exhaustive enumeration
    assert abs(cost - brute_force(g1, g2)) < 1e-9
    assert ged_lower_bound(g1, g2) <= cost + 1e-12
    if g1.number_of_nodes() + g2.number_of_nodes() <= 10:
        ref = nx.graph_edit_distance(g1, g2, **NX_COSTS)
        # networkx's optimize_edit_paths is not always optimal (networkx issue
        # #8099); it always returns a valid path, so it is an upper bound, and
        # wherever it finds the optimum it must equal ours.
        assert cost <= ref + 1e-9


def test_networkx_agrees_on_most_pairs_and_is_never_better():
    rng = random.Random(7)
    equal = 0
    for _ in range(60):
        g1 = random_graph(rng, rng.randint(1, 6), 0.4)
        g2 = random_graph(rng, rng.randint(1, 5), 0.4)
        cost, _ = graph_edit_distance(g1, g2)
        ref = nx.graph_edit_distance(g1, g2, **NX_COSTS)
        assert cost <= ref + 1e-9
        equal += abs(cost - ref) < 1e-9
    assert equal >= 45


def test_networkx_suboptimal_case_is_ours_optimal():
    # A pair where networkx 3.6 returns 1.5835 but a cheaper path exists.
    rng = random.Random(1)
    while True:
        g1 = random_graph(rng, rng.randint(1, 6), 0.5)
        g2 = random_graph(rng, rng.randint(1, 5), 0.5)
        ref = nx.graph_edit_distance(g1, g2, **NX_COSTS)
        cost, mapping = graph_edit_distance(g1, g2)
        if cost < ref - 1e-6:
            break
    assert abs(brute_force(g1, g2) - cost) < 1e-12
    assert abs(edit_path_cost(g1, g2, mapping) - cost) < 1e-12


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(1, 6), st.integers(1, 5),
       st.floats(0.0, 3.0), st.floats(0.0, 3.0))
def test_self_loops_and_weights_against_brute_force(seed, n1, n2, k1, k2):
    rng = random.Random(seed)
    g1, g2 = random_graph(rng, n1, 0.5, loops=True), random_graph(rng, n2, 0.5, loops=True)
    cost, mapping = graph_edit_distance(g1, g2, k1, k2)
    assert abs(cost - brute_force(g1, g2, k1, k2)) < 1e-9
    assert abs(edit_path_cost(g1, g2, mapping, k1, k2) - cost) < 1e-9


def test_known_small_cases():
    a = make_graph([1.0], [1.0], [])
    b = make_graph([0.5, 0.5], [0.5, 0.5], [(0, 1)])
    # substitute (|1-.5| + |1-.5|), insert 0.5, insert the edge 0.1
    cost, mapping = graph_edit_distance(a, b)
    assert cost == pytest.approx(1.6)
    assert mapping[0] in (0, 1)
    assert graph_edit_distance(b, b) == (0.0, {0: 0, 1: 1})
    empty = nx.Graph()
    assert graph_edit_distance(empty, b) == (pytest.approx(1.1), {})
    cost, mapping = graph_edit_distance(b, empty)
    assert cost == pytest.approx(1.1) and mapping == {0: None, 1: None}


def test_upper_bound_prunes_only_when_exceeded():
    rng = random.Random(3)
    g1, g2 = random_graph(rng, 6, 0.4), random_graph(rng, 5, 0.4)
    exact, mapping = graph_edit_distance(g1, g2)
    assert graph_edit_distance(g1, g2, upper_bound=exact * 0.99) == (math.inf, None)
    assert graph_edit_distance(g1, g2, upper_bound=exact) == (exact, mapping)
    assert graph_edit_distance(g1, g2, upper_bound=exact + 1)[0] == exact


def line_graph_of_tree(tree: nx.Graph, rng: random.Random) -> nx.Graph:
    """Skeleton graph of a skeleton tree: branches adjacent iff they share a vertex."""
    lg = nx.convert_node_labels_to_integers(nx.line_graph(tree))
    vols = np.array([rng.random() for _ in lg])
    lens = np.array([rng.random() for _ in lg])
    for i in lg:
        lg.nodes[i].update(volume=vols[i] / vols.sum(), length=lens[i] / lens.sum())
    return lg


def test_whiskered_twenty_branch_input_is_exact_on_itself_and_consistent():
    rng = random.Random(11)
    tree = nx.random_labeled_tree(21, seed=5)
    g = line_graph_of_tree(tree, rng)
    assert g.number_of_nodes() == 20
    cost, mapping = graph_edit_distance(g, g)
    assert cost == 0.0 and all(mapping[n] is not None for n in g)
    model = line_graph_of_tree(nx.random_labeled_tree(7, seed=2), rng)
    cost, mapping = graph_edit_distance(g, model)
    assert abs(edit_path_cost(g, model, mapping) - cost) < 1e-9
    assert ged_lower_bound(g, model) <= cost + 1e-12


def random_db(rng: random.Random, size: int) -> dict:
    db = {}
    for i in range(size):
        n = rng.randint(3, 8)
        db[f"g{i:03d}"] = line_graph_of_tree(
            nx.random_labeled_tree(n + 1, seed=rng.randint(0, 10**6)), rng)
    return db


def test_match_equals_brute_force_ranking_with_ties_by_id():
    rng = random.Random(5)
    for trial in range(4):
        db = random_db(rng, 25)
        db["zz_dup"] = db["g003"].copy()  # an exact tie: id order decides
        db["aa_dup"] = db["g003"].copy()
        query = db["g003"].copy() if trial == 0 else random_db(rng, 1)["g000"]
        full = sorted(((graph_edit_distance(query, g)[0], mid) for mid, g in db.items()),
                      key=lambda t: (round(t[0], 9), t[1]))
        for k in (1, 3, 5):
            got = match(query, db, k=k)
            assert [m.model_id for m in got] == [mid for _, mid in full[:k]]
            for m, (c, _) in zip(got, full):
                assert abs(m.cost - c) < 1e-9
                assert abs(edit_path_cost(query, db[m.model_id], m.mapping) - m.cost) < 1e-9
    assert [m.model_id for m in match(db["g003"], db, k=3)][:3] == ["aa_dup", "g003", "zz_dup"]


def test_match_prunes_most_models():
    rng = random.Random(9)
    db = random_db(rng, 300)
    stats = {}
    query = random_db(rng, 1)["g000"]
    result = match(query, db, k=3, stats=stats)
    assert len(result) == 3 and stats["models"] == 300
    never = stats["cheap_pruned"] + stats["bound_pruned"]
    assert never + stats["searched"] == 300
    assert never >= 150


def test_search_budget_returns_real_paths_and_reports_when_spent():
    rng = random.Random(11)
    db = random_db(rng, 120)
    query = random_db(random.Random(12), 1)["g000"]
    exact_stats, tight_stats, ample_stats = {}, {}, {}
    exact = match(query, db, k=3, stats=exact_stats)
    assert exact_stats["exact"] is True
    tight = match(query, db, k=3, stats=tight_stats, max_expanded=2)
    assert tight_stats["exact"] is False and tight_stats["expanded"] <= 3
    # each cost is that of a real edit path, so never below the exact distance
    for m in tight:
        assert abs(edit_path_cost(query, db[m.model_id], m.mapping) - m.cost) < 1e-9
        assert m.cost >= graph_edit_distance(query, db[m.model_id])[0] - 1e-9
    ample = match(query, db, k=3, stats=ample_stats, max_expanded=exact_stats["expanded"] + 1)
    assert ample_stats["exact"] is True
    assert [(m.model_id, round(m.cost, 9)) for m in ample] == [(m.model_id, round(m.cost, 9)) for m in exact]
    with pytest.raises(ValueError, match="max_expanded"):
        match(query, db, max_expanded=0)


def test_match_database_object_weights_and_unpacking():
    rng = random.Random(2)
    graphs = random_db(rng, 8)
    db = SimpleNamespace(graphs={k: SimpleNamespace(graph=g) for k, g in graphs.items()},
                         k1=1.0, k2=0.0)
    query = random_db(rng, 1)["g000"]
    got = match(query, db, k=8)
    want = sorted((graph_edit_distance(query, g, 1.0, 0.0)[0], mid)
                  for mid, g in graphs.items())
    assert [(m.model_id, pytest.approx(m.cost)) for m in got] == [(i, c) for c, i in want]
    model_id, cost, mapping = got[0]
    assert isinstance(got[0], Match) and model_id == got[0].model_id
    # overriding the weights, and a prepared index, give the plain-mapping answer
    assert [m.model_id for m in match(query, build_index(db), k=3, k2=1.0)] == \
        [m.model_id for m in match(query, graphs, k=3)]
    assert confidence(got) == pytest.approx(got[1].cost - got[0].cost)


def test_label_branches_and_confidence():
    model = make_graph([0.5, 0.3, 0.2], [0.4, 0.3, 0.3], [(0, 1), (0, 2)])
    for n, lab in zip(model, ["BODY", "HEAD", "ARM_A"]):
        model.nodes[n]["label"] = lab
    query = make_graph([0.49, 0.31, 0.19, 0.01], [0.4, 0.3, 0.28, 0.02],
                       [(0, 1), (0, 2), (2, 3)])
    [(mid, cost, mapping)] = match(query, {"m": model}, k=3)
    labels = label_branches(query, model, mapping)
    assert labels == {0: "BODY", 1: "HEAD", 2: "ARM_A", 3: "UNLABELED"}
    assert confidence([Match("m", cost, mapping)]) == math.inf
    assert math.isnan(confidence([]))


def test_bad_input_names_node_and_key():
    g = make_graph([1.0], [1.0], [])
    bad = nx.Graph()
    bad.add_node("branch7", volume=0.5)
    with pytest.raises(ValueError, match="branch7.*length"):
        graph_edit_distance(bad, g)
    bad.nodes["branch7"]["length"] = "long"
    with pytest.raises(ValueError, match="branch7.*length.*not a number"):
        match(bad, {"m": g})
    with pytest.raises(ValueError, match="model 'm'"):
        match(g, {"m": bad})
    with pytest.raises(ValueError, match="directed"):
        graph_edit_distance(nx.DiGraph(g), g)
    with pytest.raises(ValueError, match="k: expected"):
        match(g, {"m": g}, k=0)


# ------------------------------------------------ the height term (our extension)

def with_heights(g: nx.Graph, rng: random.Random, p_missing: float = 0.0) -> nx.Graph:
    g = g.copy()
    for n in g:
        if rng.random() >= p_missing:
            g.nodes[n]["height"] = rng.random()
    return g


def nx_costs(k3):
    return dict(NX_COSTS, node_subst_cost=lambda a, b: node_sub_cost(a, b, 1.0, 1.0, k3))



def test_node_sub_cost_height_term():
    a = {"volume": 0.5, "length": 0.2, "height": 0.9}
    b = {"volume": 0.4, "length": 0.3, "height": 0.1}
    assert node_sub_cost(a, b) == pytest.approx(0.2)            # paper: k3 = 0
    assert node_sub_cost(a, b, k3=2.0) == pytest.approx(0.2 + 1.6)
    # a node without height: no height term for that pair
    assert node_sub_cost(a, {"volume": 0.4, "length": 0.3}, k3=2.0) == pytest.approx(0.2)


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(graph_pairs(), st.integers(0, 2**32 - 1), st.sampled_from([0.5, 1.0, 2.0, 5.0]),
       st.sampled_from([0.0, 0.0, 0.3]))
def test_height_term_against_brute_force_and_networkx(pair, seed, k3, p_missing):
    rng = random.Random(seed)
    g1, g2 = (with_heights(g, rng, p_missing) for g in pair)
    cost, mapping = graph_edit_distance(g1, g2, k3=k3)
    assert abs(edit_path_cost(g1, g2, mapping, k3=k3) - cost) < 1e-9
    assert abs(cost - brute_force(g1, g2, k3=k3)) < 1e-9
    assert ged_lower_bound(g1, g2, k3=k3) <= cost + 1e-12
    # the height term only adds cost
    assert cost >= graph_edit_distance(g1, g2)[0] - 1e-12
    if g1.number_of_nodes() + g2.number_of_nodes() <= 10:
        assert cost <= nx.graph_edit_distance(g1, g2, **nx_costs(k3)) + 1e-9


def test_height_term_agrees_with_networkx_on_most_pairs():
    rng = random.Random(17)
    equal = 0
    for _ in range(40):
        g1 = with_heights(random_graph(rng, rng.randint(1, 6), 0.4), rng)
        g2 = with_heights(random_graph(rng, rng.randint(1, 5), 0.4), rng)
        cost, _ = graph_edit_distance(g1, g2, k3=1.0)
        ref = nx.graph_edit_distance(g1, g2, **nx_costs(1.0))
        assert cost <= ref + 1e-9
        equal += abs(cost - ref) < 1e-9
    assert equal >= 30


def test_height_changes_the_mapping():
    # two limbs alike in volume and length: only the height tells them apart
    model = make_graph([0.6, 0.2, 0.2], [0.4, 0.3, 0.3], [(0, 1), (0, 2)])
    for n, (lab, h) in enumerate([("BODY", 0.6), ("HEAD", 0.95), ("LEG_A", 0.2)]):
        model.nodes[n].update(label=lab, height=h)
    query = make_graph([0.6, 0.2, 0.2], [0.4, 0.3, 0.3], [(0, 1), (0, 2)])
    query.nodes[1]["height"], query.nodes[2]["height"] = 0.25, 0.9
    query.nodes[0]["height"] = 0.6
    _, paper = graph_edit_distance(query, model)
    assert paper == {0: 0, 1: 1, 2: 2}  # first optimum by node order: head <-> leg
    cost, ours = graph_edit_distance(query, model, k3=1.0)
    assert ours == {0: 0, 1: 2, 2: 1} and cost == pytest.approx(0.1)
    assert label_branches(query, model, ours) == {0: "BODY", 1: "LEG_A", 2: "HEAD"}


def test_k3_zero_ignores_heights():
    rng = random.Random(4)
    for _ in range(20):
        g1, g2 = random_graph(rng, rng.randint(1, 7), 0.4), random_graph(rng, rng.randint(1, 6), 0.4)
        h1, h2 = with_heights(g1, rng), with_heights(g2, rng)
        assert graph_edit_distance(h1, h2) == graph_edit_distance(g1, g2)


def test_match_with_k3_equals_brute_force_ranking():
    rng = random.Random(21)
    db = {mid: with_heights(g, rng) for mid, g in random_db(rng, 40).items()}
    query = with_heights(random_db(rng, 1)["g000"], rng)
    for k3 in (0.5, 2.0):
        full = sorted(((graph_edit_distance(query, g, k3=k3)[0], mid) for mid, g in db.items()),
                      key=lambda t: (round(t[0], 9), t[1]))
        got = match(query, db, k=5, k3=k3)
        assert [m.model_id for m in got] == [mid for _, mid in full[:5]]
        for m, (c, _) in zip(got, full):
            assert abs(m.cost - c) < 1e-9
            assert abs(edit_path_cost(query, db[m.model_id], m.mapping, k3=k3) - m.cost) < 1e-9


def test_match_reads_k3_from_database_and_overrides():
    rng = random.Random(8)
    graphs = {mid: with_heights(g, rng) for mid, g in random_db(rng, 10).items()}
    query = with_heights(random_db(rng, 1)["g000"], rng)
    want = lambda k3: [(mid, pytest.approx(c)) for c, mid in sorted(  # noqa: E731
        (graph_edit_distance(query, g, k3=k3)[0], mid) for mid, g in graphs.items())]
    db = SimpleNamespace(graphs={k: SimpleNamespace(graph=g) for k, g in graphs.items()},
                         k1=1.0, k2=1.0, k3=2.0)
    assert [(m.model_id, m.cost) for m in match(query, db, k=10)] == want(2.0)
    assert [(m.model_id, m.cost) for m in match(query, db, k=10, k3=0.0)] == want(0.0)
    # a plain mapping and a database without k3 default to the paper (k3 = 0)
    assert [(m.model_id, m.cost) for m in match(query, graphs, k=10)] == want(0.0)
    index = build_index(db)
    assert index.k3 == 2.0 and build_index(index, k3=0.5).k3 == 0.5


def test_bad_k3_and_height_are_reported():
    g = make_graph([1.0], [1.0], [])
    with pytest.raises(ValueError, match="k3"):
        graph_edit_distance(g, g, k3=-1.0)
    with pytest.raises(ValueError, match="k3"):
        match(g, {"m": g}, k3=float("nan"))
    bad = g.copy()
    bad.nodes[0]["height"] = "high"
    with pytest.raises(ValueError, match="node 0.*height.*not a number"):
        graph_edit_distance(bad, g, k3=1.0)
    bad.nodes[0]["height"] = float("inf")
    with pytest.raises(ValueError, match="model 'm'.*height"):
        match(g, {"m": bad})


def _with_heights(g: nx.Graph, rng: random.Random, missing: float) -> nx.Graph:
    for n in g.nodes:
        if rng.random() >= missing:
            g.nodes[n]["height"] = rng.random()
    return g


@pytest.mark.parametrize("k3", [0.0, 1.0])
def test_model_bounds_never_exceed_the_distance_and_beat_the_volume_bound(k3):
    # The vectorised bound orders and prunes the whole database: it must stay
    # below every exact distance (heights partly missing, as in old databases)
    # and be at least the volume earth mover's bound it replaced.
    rng = random.Random(21)
    db = {mid: _with_heights(g, rng, 0.3) for mid, g in random_db(rng, 60).items()}
    index = build_index(db, k3=k3)
    for q in range(6):
        query = _with_heights(random_graph(rng, rng.randint(1, 8), 0.4), rng, 0.2 * (q % 2))
        qa = graph_arrays(query, "query", sort=True)
        bounds = _model_bounds(qa, index)
        for r, mid in enumerate(index.ids):
            exact = graph_edit_distance(query, db[mid], k3=k3)[0]
            assert bounds[r] <= exact + 1e-12
            vq = sorted(d["volume"] for _, d in query.nodes(data=True))
            vm = sorted(d["volume"] for _, d in db[mid].nodes(data=True))
            n = max(len(vq), len(vm))
            emd = sum(abs(a - b) for a, b in zip([0.0] * (n - len(vq)) + vq,
                                                  [0.0] * (n - len(vm)) + vm))
            edges = EDGE_DEL_COST * abs(query.number_of_edges() - db[mid].number_of_edges())
            assert bounds[r] >= emd + edges - 1e-9


def _half_edges(g: nx.Graph, n) -> float:
    # a node's share of its edits of edges: half of each edge, all of a self-loop
    loop = g.has_edge(n, n)
    return EDGE_DEL_COST * (loop + 0.5 * (g.degree(n) - 2 * loop))


@pytest.mark.parametrize("k3", [0.0, 1.0])
def test_model_bounds_reach_the_pair_bound_with_edge_terms(k3):
    # Each query node (rows) or each model node (columns) at its cheapest entry of the
    # root's assignment: deletion, or substitution plus half the degree difference.
    # The vectorised bound must be at least the larger sum, and stay below the
    # distance (random graphs with self-loops, which the bound leaves out of pairs).
    rng = random.Random(5)
    db = {mid: _with_heights(g, rng, 0.3) for mid, g in random_db(rng, 40).items()}
    db["loops"] = _with_heights(random_graph(rng, 5, 0.5, loops=True), rng, 0.0)
    index = build_index(db, k3=k3)
    for q in range(6):
        query = _with_heights(random_graph(rng, rng.randint(1, 8), 0.4, loops=q % 3 == 0),
                              rng, 0.2 * (q % 2))
        bounds = _model_bounds(graph_arrays(query, "query", sort=True), index)
        for r, mid in enumerate(index.ids):
            m = db[mid]

            def pair(a, b):
                deg = abs(query.degree(a) - 2 * query.has_edge(a, a)
                          - m.degree(b) + 2 * m.has_edge(b, b))
                return (node_sub_cost(query.nodes[a], m.nodes[b], k3=k3)
                        + 0.5 * EDGE_DEL_COST * deg)

            rows = sum(min([node_del_cost(query.nodes[a]) + _half_edges(query, a)]
                           + [pair(a, b) for b in m.nodes]) for a in query.nodes)
            cols = sum(min([node_del_cost(m.nodes[b]) + _half_edges(m, b)]
                           + [pair(a, b) for a in query.nodes]) for b in m.nodes)
            assert bounds[r] >= max(rows, cols) - 1e-9
            assert bounds[r] <= graph_edit_distance(query, m, k3=k3)[0] + 1e-12


def _path_of(query, model, k3):
    """``(cost, bound, mapping)`` of the scan's edit path for one pair, and its root bound."""
    a1, a2 = graph_arrays(query, "q", sort=True), graph_arrays(model, "m")
    n1, n2 = len(a1.nodes), len(a2.nodes)
    ws = _ged_kernel.workspace(n1, n2)
    rmat, kept, wk = np.empty((n1, n2)), np.empty((n1, n2)), np.empty((4, max(n1, n2)))
    deg1 = a1.adj.sum(1).astype(float)
    dele1 = a1.vol + EDGE_DEL_COST * a1.loops + 0.5 * EDGE_DEL_COST * deg1
    arrays = (a2.vol, a2.length, a2.hgt, a2.adj, a2.loops, 1.0, 1.0, k3)
    cut, bound = _scan_kernel._root_cut(a1.vol, a1.length, a1.hgt, a1.loops, deg1, dele1,
                                        *arrays, np.inf, rmat, wk, ws)
    assert not cut
    cost = _scan_kernel._path_cost(ws, rmat, a1.vol, a1.length, a1.hgt, a1.adj, a1.loops,
                                   *arrays, kept)
    f = ws[0][:n1]
    return cost, bound, {n: (a2.nodes[j] if j >= 0 else None) for n, j in zip(a1.nodes, f)}


@pytest.mark.parametrize("k3", [0.0, 1.0])
def test_scan_paths_are_real_and_no_single_change_improves_them(k3):
    # The scan caps its searches with these paths' costs: each must be the cost of the
    # path it returns (an upper bound of the distance), above the root's bound, and no
    # reassignment of one node (to a free model node or to deletion) or swap of two
    # images may lower it (the local search stops only there).
    rng = random.Random(8)
    for t in range(30):
        g1 = _with_heights(random_graph(rng, rng.randint(1, 7), 0.4, loops=t % 4 == 0), rng, 0.2)
        g2 = _with_heights(random_graph(rng, rng.randint(1, 7), 0.4, loops=t % 3 == 0), rng, 0.2)
        cost, bound, mapping = _path_of(g1, g2, k3)
        exact = graph_edit_distance(g1, g2, k3=k3)[0]
        assert cost == pytest.approx(edit_path_cost(g1, g2, mapping, k3=k3), abs=1e-12)
        assert bound <= exact + 1e-12 <= cost + 2e-12
        free = set(g2.nodes) - set(mapping.values())
        for u in g1.nodes:
            for v in list(free) + [None]:
                if v != mapping[u]:
                    assert edit_path_cost(g1, g2, {**mapping, u: v}, k3=k3) >= cost - 1e-9
            for w in g1.nodes:
                if w != u and mapping[u] != mapping[w]:
                    moved = {**mapping, u: mapping[w], w: mapping[u]}
                    assert edit_path_cost(g1, g2, moved, k3=k3) >= cost - 1e-9


def test_index_charges_edges_as_the_kernels():
    # the index builds the bound's edge terms without importing a kernel module
    from volcap.matching import index
    assert index.EDGE_COST == _ged_kernel.EDGE_COST == EDGE_DEL_COST
