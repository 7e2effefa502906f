"""Skeleton graph (paper 2.3.2a, Fig. 7), its JSON, and `volcap skeleton`."""

import argparse
import json

import networkx as nx
import numpy as np
import pytest

from volcap.cli.commands import skeleton as skeleton_cmd
from tests.fixtures.solids import ball, stick_figure, to_volume
from volcap.matching.graph import graph_to_json, skeleton_graph
from volcap.skeleton.skeletonize import Skeleton, skeletonize_volume
from volcap.volume import Volume, save_volume


@pytest.fixture(scope="module")
def figure_graph(stick_volume):
    return skeleton_graph(skeletonize_volume(stick_volume))


def _by_role(g):
    # torso: the branch between two junctions; arms/head at the upper junction.
    torso = [n for n, d in g.nodes(data=True) if d["end_types"] == ["junction", "junction"]]
    return torso


def test_stick_figure_graph_adjacency(figure_graph):
    g = figure_graph
    assert g.number_of_nodes() == 6
    (torso,) = _by_role(g)
    # shoulder junction: torso, head, 2 arms (6 edges); hip: torso, 2 legs (3 edges)
    assert g.number_of_edges() == 9
    assert g.degree[torso] == 5
    limbs = sorted(g.degree[n] for n in g if n != torso)
    assert limbs == [2, 2, 3, 3, 3]       # legs see 2 others, head/arms 3
    assert nx.is_connected(g)
    for a, b, d in g.edges(data=True):
        shared = set(g.nodes[a]["end_junctions"]) & set(g.nodes[b]["end_junctions"]) - {-1}
        assert d["junctions"] == sorted(shared)


def test_attributes_sum_to_one_and_raw_values_present(figure_graph):
    g = figure_graph
    assert np.isclose(sum(d["length"] for _, d in g.nodes(data=True)), 1.0)
    assert np.isclose(sum(d["volume"] for _, d in g.nodes(data=True)), 1.0)
    for _, d in g.nodes(data=True):
        assert d["length_m"] > 0 and d["n_voxels"] > 0
        assert np.isclose(d["volume_m3"], d["n_voxels"] * 0.02 ** 3)
        assert d["points_m"].shape[1] == 3 and len(d["radius_m"]) == len(d["points_m"])
    # the two legs are the longest branches; the torso owns the most volume
    (torso,) = _by_role(g)
    assert max(g.nodes, key=lambda n: g.nodes[n]["volume"]) == torso
    assert g.graph["pitch"] == 0.02 and g.graph["cycle_rank"] == 0 and g.graph["n_components"] == 1
    assert len(g.graph["junctions"]) == 2


def test_joined_hands_loop_and_two_branch_loop_get_one_edge():
    g = skeleton_graph(skeletonize_volume(to_volume(stick_figure(joined_hands=True))))
    assert g.graph["cycle_rank"] == 1 and g.number_of_nodes() == 5
    # a ring with two tails: the ring's two halves share both junctions -> one edge
    m = np.zeros((21, 15, 3), bool)
    gy, gx = np.mgrid[0:21, 0:15]
    m[:, :, 1] = np.abs(np.hypot(gy - 10, gx - 7) - 5) < 0.5
    m[0:6, 7, 1] = True
    m[15:21, 7, 1] = True
    vol = Volume(m, (0, 0, 0), 1.0)
    g = skeleton_graph(Skeleton.from_thinned(vol, m))
    halves = [n for n, d in g.nodes(data=True) if d["end_types"] == ["junction", "junction"]]
    assert len(halves) == 2 and g.graph["cycle_rank"] == 1
    assert g.edges[halves[0], halves[1]]["junctions"] == [0, 1]


def test_single_voxel_does_not_divide_by_zero():
    g = skeleton_graph(skeletonize_volume(to_volume(ball())))
    (d,) = [d for _, d in g.nodes(data=True)]
    assert d["length"] == 1.0 and d["volume"] == 1.0 and d["length_m"] == 0.0
    empty = skeleton_graph(skeletonize_volume(Volume(np.zeros((3, 3, 3), bool), (0, 0, 0), 0.02)))
    assert empty.number_of_nodes() == 0 and graph_to_json(empty)["branches"] == []


def test_json_schema(figure_graph):
    doc = graph_to_json(figure_graph)
    assert set(doc) == {"branches", "edges", "n_components", "cycle_rank", "n_skeleton_voxels"}
    assert [b["id"] for b in doc["branches"]] == list(range(6))
    for b in doc["branches"]:
        assert set(b) == {"id", "length", "volume", "length_m", "n_voxels", "end_types"}
    assert all(a < b for a, b in doc["edges"]) and len(doc["edges"]) == 9
    json.dumps(doc)


def _run(argv):
    p = argparse.ArgumentParser()
    skeleton_cmd.add_arguments(p)
    return skeleton_cmd.run(p.parse_args(argv))


def test_command_writes_the_documented_json(tmp_path):
    path = tmp_path / "fig.npz"
    save_volume(to_volume(stick_figure(joined_hands=True)), path)
    out = tmp_path / "out.json"
    assert _run([str(path), "--json", str(out), "--no-cleanup"]) == 0
    doc = json.loads(out.read_text())
    assert doc["cycle_rank"] == 1 and doc["n_components"] == 1 and len(doc["branches"]) == 5
    assert set(doc["timings_ms"]) == {"distance", "thinning", "skeleton", "graph"}
    assert _run([str(path), "--json", str(out), "--no-cleanup", "--method", "lee", "--prune"]) == 0
    assert "branches" in json.loads(out.read_text())


def test_command_runs_cleanup_from_morphology(tmp_path, monkeypatch):
    calls = []

    def fake_cleanup(volume, **kw):
        calls.append(volume.n_voxels)
        return volume

    monkeypatch.setattr(skeleton_cmd, "cleanup", fake_cleanup)
    path = tmp_path / "ball.npz"
    save_volume(to_volume(ball()), path)
    out = tmp_path / "o.json"
    assert _run([str(path), "--json", str(out)]) == 0
    assert calls and "cleanup" in json.loads(out.read_text())["timings_ms"]


def test_command_rejects_bad_file(tmp_path):
    bad = tmp_path / "bad.npz"
    np.savez(bad, occupancy=np.ones((3, 3, 3), bool))
    with pytest.raises(ValueError, match="bad.npz"):
        _run([str(bad), "--json", str(tmp_path / "x.json"), "--no-cleanup"])
