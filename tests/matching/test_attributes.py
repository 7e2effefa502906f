"""Tests of volcap.matching.attributes: the normalised branch height (our extension)."""

from __future__ import annotations

import networkx as nx
import numpy as np
import pytest

from volcap.matching.attributes import add_height, branch_heights


def star_body(offset=(0.0, 0.0, 0.0), scale: float = 1.0) -> nx.Graph:
    """A hand-built skeleton graph: head, trunk, two arms, two legs (metres)."""
    def seg(a, b, n=5):
        a, b = np.asarray(a, float), np.asarray(b, float)
        t = np.linspace(0.0, 1.0, n)[:, None]
        return (a + t * (b - a)) * scale + np.asarray(offset)

    branches = {
        "head": seg((0, 0, 1.4), (0, 0, 1.7)),       # mean z 1.55
        "trunk": seg((0, 0, 0.9), (0, 0, 1.4)),      # mean z 1.15
        "arm_a": seg((0, 0, 1.4), (0.6, 0, 1.4)),    # horizontal: mean z 1.4
        "arm_b": seg((0, 0, 1.4), (-0.3, 0, 1.0)),   # mean z 1.2
        "leg_a": seg((0, 0, 0.9), (0.1, 0, 0.0)),    # mean z 0.45
        "leg_b": seg((0, 0, 0.9), (-0.1, 0, 0.1)),   # mean z 0.5
    }
    g = nx.Graph()
    for name, pts in branches.items():
        g.add_node(name, points_m=pts, length=1 / 6, volume=1 / 6)
    g.add_edges_from([("head", "trunk"), ("head", "arm_a"), ("trunk", "arm_a"),
                      ("head", "arm_b"), ("trunk", "arm_b"), ("arm_a", "arm_b"),
                      ("trunk", "leg_a"), ("trunk", "leg_b"), ("leg_a", "leg_b")])
    return g


def test_heights_of_hand_built_graph():
    h = branch_heights(star_body())
    # z range 0.0 .. 1.7 over all branch points
    want = {"head": 1.55 / 1.7, "trunk": 1.15 / 1.7, "arm_a": 1.4 / 1.7,
            "arm_b": 1.2 / 1.7, "leg_a": 0.45 / 1.7, "leg_b": 0.5 / 1.7}
    assert h.keys() == want.keys()
    for k, v in want.items():
        assert h[k] == pytest.approx(v, abs=1e-12)
    assert h["head"] > h["arm_a"] > h["trunk"] > h["leg_b"] > h["leg_a"]


@pytest.mark.parametrize("offset,scale", [((3.0, -2.0, 0.7), 1.0), ((0, 0, 0), 0.6),
                                          ((-1.0, 0.5, -0.2), 1.3)])
def test_invariant_to_translation_and_scale(offset, scale):
    ref = branch_heights(star_body())
    got = branch_heights(star_body(offset, scale))
    for k in ref:
        assert got[k] == pytest.approx(ref[k], abs=1e-12)


def test_range_and_extremes():
    h = branch_heights(star_body())
    assert all(0.0 <= v <= 1.0 for v in h.values())
    # a branch made of the top point alone sits at 1, the bottom point alone at 0
    g = star_body()
    g.add_node("top", points_m=np.array([[0.0, 0.0, 1.7]]))
    g.add_node("bottom", points_m=np.array([[0.1, 0.0, 0.0]]))
    h = branch_heights(g)
    assert h["top"] == 1.0 and h["bottom"] == 0.0


def test_not_rotation_invariant_by_design():
    # lying down (z <-> x): the legs are no longer at the bottom
    g = star_body()
    for n in g:
        p = g.nodes[n]["points_m"]
        g.nodes[n]["points_m"] = p[:, [2, 1, 0]]
    assert branch_heights(g) != pytest.approx(branch_heights(star_body()))


def test_add_height_sets_attribute_in_place():
    g = star_body()
    assert add_height(g) is g
    assert nx.get_node_attributes(g, "height") == pytest.approx(branch_heights(star_body()))


def test_flat_and_empty_graphs():
    g = nx.Graph()
    g.add_node(0, points_m=np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 1.0]]))
    g.add_node(1, points_m=np.array([[0.0, 1.0, 1.0]]))
    assert branch_heights(g) == {0: 0.5, 1: 0.5}
    assert branch_heights(nx.Graph()) == {}


def test_bad_input_names_node():
    g = star_body()
    del g.nodes["leg_a"]["points_m"]
    with pytest.raises(ValueError, match="leg_a.*points_m"):
        branch_heights(g)
    g.nodes["leg_a"]["points_m"] = np.zeros((0, 3))
    with pytest.raises(ValueError, match="leg_a.*empty"):
        branch_heights(g)
    g.nodes["leg_a"]["points_m"] = [[0, 0, np.nan]]
    with pytest.raises(ValueError, match="leg_a.*not finite"):
        branch_heights(g)
    g.nodes["leg_a"]["points_m"] = [[0, 0]]
    with pytest.raises(ValueError, match="leg_a.*points_m"):
        branch_heights(g)


def test_skeleton_stages_graph_carries_height():
    # the pipeline's graphs carry the attribute, in [0, 1], head above feet
    from volcap.pipeline import PipelineConfig, skeleton_stages
    from volcap.volume import Volume

    occ = np.zeros((30, 9, 50), bool)
    occ[13:16, 3:6, 2:48] = True    # a vertical bar (a trunk with head and leg)
    occ[2:28, 3:6, 36:39] = True    # a horizontal bar near the top (two arms)
    res = skeleton_stages(Volume(occ, np.zeros(3), 0.02), PipelineConfig(cleanup=False))
    h = nx.get_node_attributes(res.graph, "height")
    assert set(h) == set(res.graph.nodes) and len(h) == 4
    assert all(0.0 <= v <= 1.0 for v in h.values())
    top, arm_a, arm_b, bottom = sorted(h.values(), reverse=True)
    # the cross bar is at z 0.74 m of 0.04..0.94: both arms at the same height
    assert arm_a == pytest.approx(arm_b) and arm_a == pytest.approx(0.7, abs=0.1)
    assert top > 0.85 and bottom < 0.45
