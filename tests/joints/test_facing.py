"""Tests of volcap.joints.facing (the facing from the feet), and head_top left on the crown."""

from __future__ import annotations

import networkx as nx
import numpy as np
import pytest

from tests.fixtures.branch_graphs import C, H, HIP_A, MIRROR, N, P, S_A, E_A, W_A, add_branch, connect, sample
from volcap.joints.facing import facing_from_feet
from volcap.joints.fit import fit_joints

KNEE, ANKLE = np.array([0.10, 0.0, 0.50]), np.array([0.10, 0.02, 0.09])


def leg(forward):
    """A leg curve: hip, knee, ankle, then a 0.18 m foot along ``forward``."""
    f = np.asarray(forward, float)
    return sample([HIP_A, KNEE, ANKLE, ANKLE + 0.18 * f + [0.0, 0.0, -0.05]])


def names(*labels):
    return {lab: ("pelvis", "hip_a", "knee_a", "foot_a") for lab in labels}


@pytest.mark.parametrize("forward", [(0.0, -1.0, 0.0), (1.0, 0.0, 0.0), (0.6, 0.8, 0.0)])
def test_feet_give_the_direction_the_toes_point(forward):
    want = np.asarray(forward)
    one = facing_from_feet({"LEG_A": leg(forward)}, names("LEG_A"))
    assert one == pytest.approx(want, abs=0.05)
    assert np.linalg.norm(one) == pytest.approx(1.0) and one[2] == 0.0
    # two feet 30 degrees apart: their mean
    turned = (np.cos(np.radians(30)) * want
              + np.sin(np.radians(30)) * np.array([-want[1], want[0], 0.0]))
    both = facing_from_feet({"LEG_A": leg(forward), "LEG_B": leg(turned)},
                            names("LEG_A", "LEG_B"))
    mean = (want + turned) / np.linalg.norm(want + turned)
    assert both == pytest.approx(mean, abs=0.05)


def test_no_facing_from_vertical_or_disagreeing_feet():
    straight = sample([HIP_A, KNEE, ANKLE + [0.0, 0.0, -0.08]])
    assert facing_from_feet({"LEG_A": straight}, names("LEG_A")) is None
    apart = {"LEG_A": leg((0.0, -1.0, 0.0)), "LEG_B": leg((0.0, 1.0, 0.0))}
    assert facing_from_feet(apart, names("LEG_A", "LEG_B")) is None
    assert facing_from_feet({"ARM_A": leg((0.0, -1.0, 0.0))},
                            {"ARM_A": ("chest", "shoulder_a", "elbow_a", "hand_a")}) is None


def figure(forward):
    g = nx.Graph()
    add_branch(g, 0, "HEAD", [C, N, H], (0, -1), 0.09)
    add_branch(g, 1, "ARM_A", [C, S_A, E_A, W_A], (0, -1))
    add_branch(g, 2, "ARM_B", [C, S_A * MIRROR, E_A * MIRROR, W_A * MIRROR], (0, -1))
    add_branch(g, 3, "BODY", [C, P], (0, 1))
    f = np.asarray(forward, float)
    for n, lab, m in ((4, "LEG_A", 1), (5, "LEG_B", MIRROR)):
        add_branch(g, n, lab, [P, HIP_A * m, KNEE * m, ANKLE * m,
                               ANKLE * m + 0.18 * f + [0.0, 0.0, -0.05]], (1, -1), 0.04)
    connect(g)
    return g


def test_head_top_is_the_top_of_the_head_whichever_way_the_feet_point():
    """The crown is the ground truth's head_top: no offset towards the back of the head."""
    tops = []
    for forward in ((0.0, -1.0, 0.0), (1.0, 0.0, 0.0), (0.0, 0.0, 0.0)):
        g = figure(forward)
        labels = {n: d["label"] for n, d in g.nodes(data=True)}
        j = fit_joints(g, labels)
        tops.append(j.positions["head_top"])
        assert j.polylines["HEAD"][-1] == pytest.approx(j.positions["head_top"])
        # on the head's axis at or beyond the skeleton's end (moved out onto the surface)
        axis = (H - N) / np.linalg.norm(H - N)
        out = j.positions["head_top"] - H
        assert np.linalg.norm(out - (out @ axis) * axis) < 0.01
        assert out @ axis >= -1e-9
    assert tops[0] == pytest.approx(tops[1]) and tops[0] == pytest.approx(tops[2])
