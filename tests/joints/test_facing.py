"""Tests of volcap.joints.facing: the facing from the feet, and head_top at the Head bone's tail."""

from __future__ import annotations

import networkx as nx
import numpy as np
import pytest

from tests.fixtures.branch_graphs import C, H, HIP_A, MIRROR, N, P, S_A, E_A, W_A, add_branch, connect, sample
from volcap.joints.facing import facing_from_feet, head_radius_m, head_tail
from volcap.joints.fit import fit_joints
from volcap.joints.params import JointFitParams

HEAD_TAIL_BACK = JointFitParams().head_tail_back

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


def test_head_tail_moves_back_only_an_upright_head():
    top, neck, f = np.array([0.0, 0.0, 1.7]), np.array([0.0, 0.0, 1.55]), np.array([0, -1.0, 0])
    moved = head_tail(top, neck, 0.1, f, back=0.5)
    assert moved == pytest.approx(top + [0.0, 0.05, 0.0])
    assert head_tail(top, neck, 0.1, None) is not None
    assert head_tail(top, neck, 0.1, None) == pytest.approx(top)
    bowed = neck + [0.0, -0.2, 0.05]  # the head bent forward: its top is not above the neck
    assert head_tail(bowed, neck, 0.1, f) == pytest.approx(bowed)
    assert head_tail(top, None, 0.1, f) == pytest.approx(top)


def test_head_radius_is_the_largest_radius_near_the_curves_end():
    curve = sample([(0, 0, 1.2), (0, 0, 1.5), (0, 0, 1.7)])
    radius = np.linspace(0.13, 0.05, len(curve))
    radius[-6] = 0.09
    assert head_radius_m(curve, radius) == pytest.approx(max(0.09, radius[-14:].max()))
    assert np.isnan(head_radius_m(np.zeros((0, 3)), []))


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


def test_fit_joints_puts_head_top_behind_the_crown_when_the_feet_say_where_front_is():
    g = figure((0.0, -1.0, 0.0))
    labels = {n: d["label"] for n, d in g.nodes(data=True)}
    crown = fit_joints(g, labels, head_back=0.0)
    tail = fit_joints(g, labels)
    r = head_radius_m(crown.curves["HEAD"], crown.radii["HEAD"])
    shift = tail.positions["head_top"] - crown.positions["head_top"]
    assert shift == pytest.approx([0.0, HEAD_TAIL_BACK * r, 0.0])
    assert shift[1] > 0.03  # back (the toes point to -y), by about half the 9 cm head
    assert tail.polylines["HEAD"][-1] == pytest.approx(tail.positions["head_top"])
    # the other joints do not move
    for k, v in crown.positions.items():
        if k != "head_top":
            assert tail.positions[k] == pytest.approx(v)
    # feet straight down: no facing, no shift
    g = figure((0.0, 0.0, 0.0))
    j0, j1 = fit_joints(g, labels, head_back=0.0), fit_joints(g, labels)
    assert j1.positions["head_top"] == pytest.approx(j0.positions["head_top"])
