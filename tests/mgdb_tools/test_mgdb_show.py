"""`mgdb show` and ModelGraph.cycle_rank: the loop count agrees with the topology name."""

from __future__ import annotations

import networkx as nx
import pytest

from mgdb_tools.cli import main as mgdb_main
from volcap.labels import topology_signature
from volcap.mgdb.database import ModelGraph, create_database, write_graph

T_LABELS = {0: "ARM_B", 1: "LEG_B", 2: "BODY", 3: "HEAD", 4: "LEG_A", 5: "ARM_A"}
# The branch graph the pipeline makes for a T pose (mgdb/graphs/syn-0001.yaml):
# shoulder junction {0, 2, 3, 5} and hip junction {1, 2, 4}, every pair adjacent.
T_EDGES = [(0, 2), (0, 3), (0, 5), (1, 2), (1, 4), (2, 3), (2, 4), (2, 5), (3, 5)]


def t_pose(topology=None, stored=None, gid="syn-0001"):
    g = nx.Graph()
    for n, lab in T_LABELS.items():
        g.add_node(n, label=lab, length=1 / 6, volume=1 / 6)
    g.add_edges_from(T_EDGES)
    if stored is not None:
        g.graph["cycle_rank"] = stored
    topo = topology or topology_signature(T_LABELS.values(), 0)
    return ModelGraph(gid, topo, {"kind": "synthetic", "pose": "T", "seed": 0}, g)


def test_cycle_rank_of_a_tree_skeleton_is_zero_not_the_junction_cliques():
    m = t_pose()
    assert m.topology.endswith("/c0")
    # the branch graph itself has E - V + C = 9 - 6 + 1 = 4 cycles, all from junction cliques
    assert nx.cycle_basis(m.graph) and len(nx.cycle_basis(m.graph)) == 4
    assert m.cycle_rank == 0


def test_cycle_rank_prefers_the_stored_value_and_is_none_when_unknown():
    assert t_pose(stored=1, topology="ARM*2+BODY+HEAD+LEG*2/c1").cycle_rank == 1
    assert t_pose(stored=2, topology="arms-crossed").cycle_rank == 2
    assert t_pose(topology="arms-crossed").cycle_rank is None
    assert t_pose(topology="odd/cx").cycle_rank is None


@pytest.mark.parametrize("topology, stored, expect", [
    (None, None, "skeleton loops: 0 (the /c0 of the topology name)"),
    ("arms-crossed", 1, "skeleton loops: 1 (stored cycle_rank)"),
    ("arms-crossed", None, "skeleton loops: unknown"),
])
def test_show_says_what_each_number_is(tmp_path, capsys, topology, stored, expect):
    db = tmp_path / "db"
    create_database(db, "show")
    write_graph(db, t_pose(topology, stored))
    assert mgdb_main(["show", "syn-0001", "--db", str(db)]) == 0
    out = capsys.readouterr().out
    assert expect in out
    assert "branch graph: 6 branches, 9 adjacencies" in out
    assert "cycle rank 4" not in out
