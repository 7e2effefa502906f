"""Tests of volcap.matching.completion: deleted branches that continue a limb take its label."""

from __future__ import annotations

import networkx as nx
import numpy as np

from tests.fixtures.branch_graphs import (C, E_A, HIP_A, K_A, MIRROR, P, S_A, W_A, F_A, H, N, add_branch,
                         connect, labels_of)
from volcap.matching.completion import complete_limbs
from volcap.joints.fit import fit_joints

SPUR_TIP = E_A + np.array([0.0, 0.04, -0.02])  # 4.5 cm spur off the elbow


def split_arm_figure():
    """Stick figure whose arm A is cut at the elbow (junction 5) with a spur there.

    Node 1 is the upper arm (ARM_A), 6 the forearm and 7 the spur, both deleted by
    the edit path (UNLABELED), as when the model has no node for them.
    """
    g = nx.Graph()
    parts = [
        ("HEAD", [C, N, H], (0, -1)),
        ("ARM_A", [C, S_A, E_A], (0, 5)),
        ("ARM_B", [C, S_A * MIRROR, E_A * MIRROR, W_A * MIRROR], (0, -1)),
        ("BODY", [C, P], (0, 1)),
        ("LEG_A", [P, HIP_A, K_A, F_A], (1, -1)),
        ("LEG_B", [P, HIP_A * MIRROR, K_A * MIRROR, F_A * MIRROR], (1, -1)),
        ("UNLABELED", [E_A, W_A], (5, -1)),
        ("UNLABELED", [E_A, SPUR_TIP], (5, -1)),
    ]
    for n, (lab, corners, junc) in enumerate(parts):
        add_branch(g, n, lab, corners, junc)
    connect(g)
    return g


def test_forearm_cut_off_at_the_elbow_joins_its_arm_and_the_hand_reaches_the_wrist():
    g = split_arm_figure()
    before = labels_of(g)
    after = complete_limbs(g, before)
    assert after[6] == "ARM_A"          # the forearm continues the arm
    assert after[7] == "UNLABELED"      # the spur is shorter than a continuation
    assert {n: after[n] for n in range(6)} == {n: before[n] for n in range(6)}
    assert before[6] == "UNLABELED"     # the input mapping is not modified
    # without completion the hand is put at the elbow; with it, at the arm's end
    hand_without = fit_joints(g, before, extend_to_surface=False).positions["hand_a"]
    hand_with = fit_joints(g, after, extend_to_surface=False).positions["hand_a"]
    assert np.linalg.norm(hand_without - E_A) < 0.03
    assert np.linalg.norm(hand_with - W_A) < 0.03


def test_only_the_longest_of_two_continuations_is_relabelled():
    g = split_arm_figure()
    g.nodes[7]["points_m"] = np.array([E_A, E_A + [0.0, 0.1, 0.0]])  # 10 cm: long enough
    after = complete_limbs(g, labels_of(g))
    assert (after[6], after[7]) == ("ARM_A", "UNLABELED")


def test_branches_at_the_trunk_or_beside_a_complete_limb_stay_unlabelled():
    g = split_arm_figure()
    # at the chest junction (head, arms, body meet) a deleted branch is not a limb part
    add_branch(g, 8, "UNLABELED", [C, C + [0.0, 0.2, 0.0]], (0, -1))
    connect(g)
    assert complete_limbs(g, labels_of(g))[8] == "UNLABELED"
    # a limb that has its free end: a deleted branch at its other end is a sibling
    lone = nx.Graph()
    add_branch(lone, 0, "LEG_A", [HIP_A, K_A, F_A], (3, -1))
    add_branch(lone, 1, "UNLABELED", [HIP_A, HIP_A + [0.0, 0.2, -0.1]], (3, -1))
    connect(lone)
    assert complete_limbs(lone, labels_of(lone))[1] == "UNLABELED"
    # a deleted branch between two junctions (no free end) is not a continuation
    g2 = split_arm_figure()
    g2.nodes[6]["end_junctions"] = [5, 1]
    assert complete_limbs(g2, labels_of(g2))[6] == "UNLABELED"


def split_leg_figure():
    """Stick figure whose leg A ends at the knee (junction 5): the shin is cut at a
    second junction (6, mid-shin, where a 4 cm spur leaves) into two deleted
    branches, 7 (knee -> mid-shin) and 8 (mid-shin -> foot, free)."""
    g = nx.Graph()
    mid = (K_A + F_A) / 2
    parts = [
        ("HEAD", [C, N, H], (0, -1)),
        ("ARM_A", [C, S_A, E_A, W_A], (0, -1)),
        ("ARM_B", [C, S_A * MIRROR, E_A * MIRROR, W_A * MIRROR], (0, -1)),
        ("BODY", [C, P], (0, 1)),
        ("LEG_A", [P, HIP_A, K_A], (1, 5)),
        ("LEG_B", [P, HIP_A * MIRROR, K_A * MIRROR, F_A * MIRROR], (1, -1)),
        ("UNLABELED", [], ()),  # placeholder id 6, removed below
        ("UNLABELED", [K_A, mid], (5, 6)),
        ("UNLABELED", [mid, F_A], (6, -1)),
        ("UNLABELED", [mid, mid + [0.0, -0.04, 0.0]], (6, -1)),
    ]
    for n, (lab, corners, junc) in enumerate(parts):
        if corners:
            add_branch(g, n, lab, corners, junc)
    connect(g)
    return g


def test_a_shin_cut_into_a_chain_of_deleted_branches_joins_its_leg():
    g = split_leg_figure()
    before = labels_of(g)
    after = complete_limbs(g, before)
    assert (after[7], after[8], after[9]) == ("LEG_A", "LEG_A", "UNLABELED")
    foot = fit_joints(g, after, extend_to_surface=False).positions["foot_a"]
    assert np.linalg.norm(foot - F_A) < 0.03
    assert complete_limbs(g, before, max_chain=1)[7] == "UNLABELED"


def test_no_chain_through_labelled_parts_or_beyond_a_limbs_reach():
    # a hand touching the mid-shin junction: the chain would run through a contact
    g = split_leg_figure()
    mid = (K_A + F_A) / 2
    add_branch(g, 10, "LOWARM_B", [mid, mid + [0.0, 0.3, 0.3]], (6, -1))
    connect(g)
    after = complete_limbs(g, labels_of(g))
    assert (after[7], after[8]) == ("UNLABELED", "UNLABELED")
    # a chain longer than JointFitParams.max_chain_m for LEG (0.8 m): not the rest of one leg
    g = split_leg_figure()
    far = F_A + [0.0, 0.0, -0.5]
    g.nodes[8]["points_m"] = np.array([(K_A + F_A) / 2, F_A, far])
    after = complete_limbs(g, labels_of(g))
    assert (after[7], after[8]) == ("UNLABELED", "UNLABELED")
