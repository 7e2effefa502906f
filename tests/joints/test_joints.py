"""Tests of volcap.joints.fit: polyline splitting, named joints, extension, angles.

The curve rules of volcap.joints.steps are tested one by one in test_joint_steps.py.
"""

from __future__ import annotations

import networkx as nx
import numpy as np
import pytest

from volcap.joints.curves import join_branches
from volcap.joints.fit import fit_joints
from volcap.joints.params import JointFitParams
from volcap.joints.polyline import (extend_end, fit_polyline, interior_angles, line_costs,
                                    line_costs_numpy, split_polyline)
from volcap.joints.table import LABEL_POINTS
from volcap.labels import LABEL_NAMES, LABELS

from tests.fixtures.branch_graphs import (C, E_A, F_A, H, HIP_A, K_A, MIRROR, N, P,
                                         S_A, W_A, add_branch, connect, labels_of, sample,
                                         stick_figure)

VOXEL = 0.02


def test_split_l_shape_and_right_angle():
    pts = sample([(0, 0, 0), (0.3, 0, 0), (0.3, 0.2, 0)])
    idx = split_polyline(pts, 2)
    assert np.allclose(pts[idx], [(0, 0, 0), (0.3, 0, 0), (0.3, 0.2, 0)])
    assert interior_angles(pts[idx]) == pytest.approx([90.0])
    assert interior_angles([(0, 0, 0), (1, 0, 0), (2, 0, 0)]) == pytest.approx([180.0])
    assert interior_angles([(0, 0, 0), (1, 0, 0), (0, 0.0001, 0)])[0] < 1.0


def test_split_zigzag_with_noise_recovers_corners_within_a_voxel():
    corners = np.array([(0, 0, 0), (0.2, 0.15, 0), (0.4, -0.05, 0.05), (0.6, 0.12, 0.0),
                        (0.85, 0.0, 0.02)])
    rng = np.random.default_rng(0)
    for trial in range(5):
        pts = sample(corners) + rng.normal(0, 0.003, (len(sample(corners)), 3))
        idx = split_polyline(pts, 4)
        assert len(idx) == 5
        err = np.linalg.norm(pts[idx] - corners, axis=1)
        assert err.max() < VOXEL
    # asking for fewer segments splits the most deviating corner first
    idx = split_polyline(sample(corners), 1)
    assert list(idx) == [0, len(sample(corners)) - 1]


def test_split_closed_curve_and_degenerate_inputs():
    loop = sample([(0, 0, 0), (0.2, 0.1, 0), (0.4, 0, 0), (0.2, -0.1, 0), (0, 0, 0)])
    idx = split_polyline(loop, 2)
    assert np.allclose(loop[idx[1]], (0.4, 0, 0))
    assert list(split_polyline(np.zeros((2, 3)), 3)) == [0, 1]  # too few points
    with pytest.raises(ValueError, match="n_segments"):
        split_polyline(loop, 0)


def test_extend_end_moves_by_the_radius_along_the_branch():
    pts = sample([(0, 0, 1.0), (0, 0, 1.3)])
    out = extend_end(pts, 0.07)
    assert out == pytest.approx([0, 0, 1.37])
    bent = np.array([(0, 0, 0), (0.1, 0, 0), (0.2, 0, 0), (0.3, 0, 0)])
    assert np.linalg.norm(extend_end(bent, 0.05) - bent[-1]) == pytest.approx(0.05)


# Joints on a clear corner of the stick figure; the neck (a 20 degree bend) and
# the chest are placed by the anatomical prior instead (checked separately):
# the greedy split of the first version put them on the bend itself.
# KNOWN GAP: the figure's elbows sit at 68% of an arm with no hand (the prior
# says 51% of an arm with one); the prior-regularised fit misses them by ~10 cm.
EXPECTED = {"pelvis": P, "shoulder_a": S_A,
            "shoulder_b": S_A * MIRROR, "hip_a": HIP_A,
            "hip_b": HIP_A * MIRROR}
FREE_ENDS = {"head_top": (N, H, 0.09), "hand_a": (E_A, W_A, 0.03),
             "hand_b": (E_A * MIRROR, W_A * MIRROR, 0.03), "foot_a": (K_A, F_A, 0.04),
             "foot_b": (K_A * MIRROR, F_A * MIRROR, 0.04)}


@pytest.mark.parametrize("reverse", [(), (0, 2, 3, 4), tuple(range(6))])
def test_stick_figure_named_joints(reverse):
    g = stick_figure(reverse)
    j = fit_joints(g, labels_of(g))
    assert set(j.positions) == set(EXPECTED) | set(FREE_ENDS) | {"chest", "neck", "elbow_a",
                                                                  "elbow_b", "knee_a", "knee_b"}
    for name, want in EXPECTED.items():
        assert np.linalg.norm(j.positions[name] - want) < VOXEL, name
    # chest (base of the neck) lies on the HEAD curve above the arm junction C
    # (it was C itself under the greedy fit; the prior puts it between C and N)
    assert C[2] < j.positions["chest"][2] < j.positions["neck"][2] < H[2]
    # The figure's knees (a 17 degree bend) sit at 52 % of its legs, which start at
    # a hip corner; the prior, measured on thinned legs running from the crotch,
    # says 45 %, so on so mild a bend the knee lands ~7 cm low.
    for e, want, tol in (("elbow_a", E_A, 0.12), ("elbow_b", E_A * MIRROR, 0.12),
                         ("knee_a", K_A, 0.08), ("knee_b", K_A * MIRROR, 0.08)):
        assert np.linalg.norm(j.positions[e] - want) < tol, e
    assert np.linalg.norm(j.positions["chest"][:2] - C[:2]) < 1e-9
    for name, (prev, end, r) in FREE_ENDS.items():
        d = (end - prev) / np.linalg.norm(end - prev)
        assert np.linalg.norm(j.positions[name] - (end + r * d)) < 1e-9, name
    assert j.point_names["ARM_A"] == ("chest", "shoulder_a", "elbow_a", "hand_a")
    assert j.point_names["LEG_B"] == ("pelvis", "hip_b", "knee_b", "foot_b")
    assert j.point_names["HEAD"] == ("chest", "neck", "head_top")
    assert j.point_names["BODY"] == ("chest", "pelvis")
    assert len(j.polylines["ARM_A"]) == LABELS["ARM_A"].n_joints + 1
    # elbow angle: interior angle between upper arm and forearm
    u, v = S_A - E_A, W_A - E_A
    want = np.degrees(np.arccos(u @ v / np.linalg.norm(u) / np.linalg.norm(v)))
    # the angle is that of the fitted polyline (the elbow itself: known gap above)
    assert j.angles["elbow_a"] == pytest.approx(interior_angles(j.polylines["ARM_A"])[1])
    assert j.angles["elbow_a"] == pytest.approx(want, abs=20.0)
    assert set(j.angles) == {"neck", "shoulder_a", "elbow_a", "shoulder_b", "elbow_b",
                             "hip_a", "knee_a", "hip_b", "knee_b"}


def test_a_hand_touching_the_thigh_is_a_junction_end_and_a_free_hand_is_not():
    g = stick_figure()
    j = fit_joints(g, labels_of(g))
    assert not j.junction_ends & {"head_top", "hand_a", "hand_b", "foot_a", "foot_b"}
    # arm A hangs down to the thigh and touches it: a loop arm - thigh - pelvis - chest
    x = HIP_A + 0.4 * (K_A - HIP_A)
    g = nx.Graph()
    add_branch(g, 0, "HEAD", [C, N, H], (0, -1), 0.09)
    add_branch(g, 1, "ARM_A", [C, S_A, E_A, x], (0, 2))
    add_branch(g, 2, "ARM_B", [C, S_A * MIRROR, E_A * MIRROR, W_A * MIRROR], (0, -1))
    add_branch(g, 3, "BODY", [C, P], (0, 1))
    add_branch(g, 4, "LEG_A", [P, HIP_A, x], (1, 2), 0.04)
    add_branch(g, 5, "LEG_A", [x, K_A, F_A], (2, -1), 0.04)
    add_branch(g, 6, "LEG_B", [P, HIP_A * MIRROR, K_A * MIRROR, F_A * MIRROR], (1, -1), 0.04)
    connect(g)
    j = fit_joints(g, labels_of(g))
    assert "hand_a" in j.junction_ends
    assert not j.junction_ends & {"head_top", "hand_b", "foot_a", "foot_b"}


def test_without_extension_the_ends_are_the_skeleton_ends():
    g = stick_figure()
    j = fit_joints(g, labels_of(g), extend_to_surface=False)
    for name, (_, end, _) in FREE_ENDS.items():
        assert np.allclose(j.positions[name], end), name


def test_upside_down_body_is_oriented_by_the_graph_not_by_up():
    g = stick_figure(reverse=(3,), flip=True)
    j = fit_joints(g, labels_of(g))
    assert -N[2] - 1e-9 < j.positions["chest"][2] < -C[2]  # on the (flipped) head curve
    assert np.linalg.norm(j.positions["pelvis"] - P * [1, 1, -1]) < 1e-9
    assert j.positions["head_top"][2] < -1.68  # extended away from the neck


def test_branches_of_one_label_are_joined_through_their_junction():
    g = stick_figure()
    g.remove_node(1)
    # ARM_A in two pieces meeting at junction 5 (the elbow), plus a whisker there
    add_branch(g, 10, "ARM_A", [E_A, W_A], (5, -1), 0.03)
    add_branch(g, 11, "ARM_A", [E_A, S_A, C], (5, 0), reverse=False)
    add_branch(g, 12, "UNLABELED", [E_A, E_A + (0, 0.03, 0)], (5, -1))
    connect(g)
    j = fit_joints(g, labels_of(g))
    assert j.point_names["ARM_A"] == ("chest", "shoulder_a", "elbow_a", "hand_a")
    # same polyline as the arm in one piece
    whole = fit_joints(stick_figure(), labels_of(stick_figure()))
    assert np.allclose(j.polylines["ARM_A"], whole.polylines["ARM_A"])
    assert np.linalg.norm(j.positions["shoulder_a"] - S_A) < VOXEL
    assert "ARM_A#2" not in j.polylines
    curves = join_branches(g, [10, 11])
    assert len(curves) == 1 and len(curves[0][0]) == len(sample([C, S_A, E_A, W_A]))


def test_composite_head_body_arms():
    g = nx.Graph()
    add_branch(g, 0, "HEAD_BODY_ARMS", [P, N, H], (1, -1), 0.09, reverse=True)
    add_branch(g, 1, "LEG_A", [P, HIP_A, K_A, F_A], (1, -1), 0.04)
    add_branch(g, 2, "LEG_B", [P, HIP_A * MIRROR, K_A * MIRROR, F_A * MIRROR], (1, -1), 0.04)
    connect(g)
    j = fit_joints(g, labels_of(g))
    assert j.point_names["HEAD_BODY_ARMS"] == ("pelvis", "neck", "head_top")
    assert P[2] < j.positions["neck"][2] < H[2]
    # pelvis is defined by the legs (rank 0 ... all rank 1 here: averaged, same point)
    assert np.linalg.norm(j.positions["pelvis"] - P) < 1e-9
    assert j.positions["head_top"][2] > H[2]


@pytest.mark.parametrize("same_junction", [True, False])
def test_hand_on_head_loop_puts_head_top_at_the_head_not_at_a_junction(same_junction):
    # HEAD_BODY_ARMS whose free end the hand swallowed: pelvis -> neck -> head top,
    # then down the arm (head top -> hand on the head -> elbow -> shoulder) back to
    # the shoulder junction (or to a second junction beside it).
    elbow, shoulder = np.array([0.25, 0.0, 1.55]), np.array([0.18, 0.0, 1.42])
    g = nx.Graph()
    back = 1 if same_junction else 2
    add_branch(g, 0, "HEAD_BODY_ARMS", [P, C, N, H, elbow, shoulder], (1, back))
    add_branch(g, 1, "LEG_A", [P, HIP_A, K_A, F_A], (1, -1), 0.04)
    add_branch(g, 2, "LEG_B", [P, HIP_A * MIRROR, K_A * MIRROR, F_A * MIRROR], (1, -1), 0.04)
    add_branch(g, 3, "ARM_A", [shoulder, shoulder + [0.2, 0.0, -0.3]], (back, -1))
    connect(g)
    j = fit_joints(g, labels_of(g), extend_to_surface=False)
    assert np.linalg.norm(j.positions["head_top"] - H) < VOXEL
    assert P[2] < j.positions["neck"][2] < H[2]
    # on the surface: the top of the apex's maximal ball (radius 5 cm), not sideways
    top = fit_joints(g, labels_of(g)).positions["head_top"]
    assert np.linalg.norm(top - (H + [0.0, 0.0, 0.05])) < VOXEL


@pytest.mark.parametrize("reverse", [False, True])
def test_free_ended_head_uparm_is_a_head_with_its_top(reverse):
    # The automatic labelling calls a head branch that owns the top of an upper arm
    # lying against the shoulder HEAD_UPARM. With a free top end and no forearm it
    # is read as a HEAD: chest, neck, head_top at the top, no shoulder/elbow there.
    g = stick_figure()
    g.nodes[0]["label"] = "HEAD_UPARM"
    if reverse:
        for key in ("points_m", "radius_m", "end_junctions", "end_types"):
            g.nodes[0][key] = g.nodes[0][key][::-1]
    j = fit_joints(g, labels_of(g), extend_to_surface=False)
    assert j.point_names["HEAD_UPARM"] == ("chest", "neck", "head_top")
    assert np.linalg.norm(j.positions["head_top"] - H) < VOXEL
    # the arms keep their own shoulders and elbows
    assert np.linalg.norm(j.positions["shoulder_a"] - S_A) < VOXEL


def test_a_head_branch_running_out_along_a_web_ends_at_the_heads_top():
    # Arms held forward: the hull fills the space above them, and the head's branch
    # climbs to the head, then runs 40 cm forward along that web, ending at chin
    # height. head_top is the top of the highest ball, not the web's far end.
    g = stick_figure()
    web_end = H + [0.0, -0.40, -0.12]
    pts = sample([C, N, H, web_end])
    rad = np.full(len(pts), 0.05)
    g.nodes[0].update(points_m=pts, radius_m=rad, tips_m=[None, web_end + [0, -0.03, 0]])
    j = fit_joints(g, labels_of(g))
    assert np.linalg.norm(j.positions["head_top"] - (H + [0.0, 0.0, 0.05])) < VOXEL
    # a head whose end is its top is left alone: the tip is used
    g = stick_figure()
    top = H + [0.0, 0.0, 0.09]
    g.nodes[0]["tips_m"] = [None, top]
    j = fit_joints(g, labels_of(g))
    assert np.linalg.norm(j.positions["head_top"] - top) < 1e-9


def test_head_uparm_keeps_its_arm_reading_when_a_forearm_or_a_sideways_end_says_arm():
    # Through the head into an upper arm ending at the forearm's junction: Table 1's
    # chest, neck, shoulder, elbow.
    elbow = np.array([0.45, 0.0, 1.60])
    g = nx.Graph()
    add_branch(g, 0, "HEAD_UPARM", [C, N, S_A + [0, 0, 0.2], elbow], (0, 2))
    add_branch(g, 1, "LOWARM_A", [elbow, elbow + [0.25, 0.0, 0.05]], (2, -1))
    add_branch(g, 2, "BODY", [C, P], (0, 1))
    connect(g)
    j = fit_joints(g, labels_of(g), extend_to_surface=False)
    assert j.point_names["HEAD_UPARM"][-2:] == ("shoulder_a", "elbow_a")
    # A head leaning on a raised arm, the whole arm in the branch: the free end is
    # the hand, 0.7 m to the side and barely higher; not read as a head top.
    g = nx.Graph()
    hand = np.array([0.70, 0.0, 1.56])
    add_branch(g, 0, "HEAD_UPARM", [C, N, elbow, hand], (0, -1))
    add_branch(g, 2, "BODY", [C, P], (0, 1))
    connect(g)
    j = fit_joints(g, labels_of(g), extend_to_surface=False)
    assert "head_top" not in j.positions


def test_legs_joined_at_the_feet_put_the_foot_at_the_bottom_not_at_a_knee():
    # One LEG branch runs from a knee junction down to the feet and up to the other
    # knee's junction, where a long deleted (UNLABELED) shin meets it: that end is
    # not a spur end, so the curve is cut at its lowest point, the foot.
    knee_b = K_A * MIRROR
    feet = np.array([0.0, 0.0, 0.05])
    g = nx.Graph()
    add_branch(g, 0, "BODY_LEGS", [C, P, HIP_A], (0, 1))
    add_branch(g, 1, "LEG_A", [HIP_A, K_A, feet, knee_b], (1, 2))
    add_branch(g, 2, "UNLABELED", [knee_b, knee_b + [0.0, 0.0, -0.2]], (2, -1))
    add_branch(g, 3, "HEAD", [C, N, H], (0, -1), 0.09)
    connect(g)
    j = fit_joints(g, labels_of(g), extend_to_surface=False)
    assert np.linalg.norm(j.positions["foot_a"] - feet) < VOXEL
    # a 4 cm spur there instead is a toe: that end stays the free end
    g.nodes[2]["points_m"] = np.array([knee_b, knee_b + [0.0, 0.0, -0.04]])
    j = fit_joints(g, labels_of(g), extend_to_surface=False)
    assert np.linalg.norm(j.positions["foot_a"] - knee_b) < VOXEL


def test_a_hand_closed_into_a_ring_is_still_the_arms_free_end():
    # Thumb and finger touching close a 12 cm ring at the hand: the arm's far end is
    # a junction where only that UNLABELED ring meets. The ring leads nowhere, so the
    # end is free and the hand is there, not at the arm's other end, a junction low
    # on the trunk where BODY ends and LOWBODY starts (LOWBODY marks an arm's
    # distal end when a hand touches the hip).
    low = C + [0.0, 0.0, -0.1]
    shoulder, elbow = low + [0.15, 0.0, 0.02], low + [0.3, 0.0, -0.2]
    ring = [W_A, W_A + [0.04, 0.0, 0.03], W_A + [0.08, 0.0, 0.0], W_A + [0.04, 0.0, -0.03], W_A]
    g = nx.Graph()
    add_branch(g, 0, "HEAD", [C, N, H], (0, -1), 0.09)
    add_branch(g, 1, "ARM_B", [C, S_A * MIRROR, E_A * MIRROR, W_A * MIRROR], (0, -1))
    add_branch(g, 2, "BODY", [C, low], (0, 2))
    add_branch(g, 3, "ARM_A", [low, shoulder, elbow, W_A], (2, 5))
    add_branch(g, 4, "UNLABELED", ring, (5, 5))
    add_branch(g, 5, "LOWBODY", [low, P], (2, 1))
    add_branch(g, 6, "LEG_A", [P, HIP_A, K_A, F_A], (1, -1), 0.04)
    add_branch(g, 7, "LEG_B", [P, HIP_A * MIRROR, K_A * MIRROR, F_A * MIRROR], (1, -1), 0.04)
    connect(g)
    j = fit_joints(g, labels_of(g), extend_to_surface=False)
    assert np.linalg.norm(j.positions["hand_a"] - W_A) < VOXEL


def test_feet_merged_into_one_branch_are_both_legs_feet():
    # Feet side by side: the thighs are one BODY_LEGS branch down to the knees, the
    # two shins (LEG_A, LEG_B) run from the knees' junction to the ankles' junction,
    # and the merged feet are one UNLABELED branch from there to the toes. Both feet
    # are at its free end, not at the ankles' junction.
    knees, ankles = np.array([0.0, 0.0, 0.45]), np.array([0.0, 0.0, 0.08])
    toes = np.array([0.0, -0.16, 0.03])
    g = nx.Graph()
    add_branch(g, 0, "HEAD", [C, N, H], (0, -1), 0.09)
    add_branch(g, 1, "BODY_LEGS", [C, P, knees], (0, 2))
    add_branch(g, 2, "LEG_A", [knees, knees + [0.06, 0.0, -0.18], ankles], (2, 3))
    add_branch(g, 3, "LEG_B", [knees, knees - [0.06, 0.0, 0.18], ankles], (2, 3))
    add_branch(g, 4, "UNLABELED", [ankles, toes], (3, -1))
    connect(g)
    j = fit_joints(g, labels_of(g), extend_to_surface=False)
    for foot in ("foot_a", "foot_b"):
        assert np.linalg.norm(j.positions[foot] - toes) < VOXEL, foot
    # the branch below the ankles leading to another junction is not a shared foot
    g.nodes[4]["end_junctions"] = [3, 4]
    j = fit_joints(g, labels_of(g), extend_to_surface=False)
    assert np.linalg.norm(j.positions["foot_a"] - ankles) < VOXEL


def test_a_tip_beyond_the_parts_reach_is_not_used():
    # A hand curled against the face owns face voxels: its "tip" lies far from the
    # palm. Within JointFitParams.tip_reach_m the tip is the hand; beyond it, the end is extended
    # by its radius instead.

    def hand_with_tip(tip):
        g = nx.Graph()
        add_branch(g, 0, "ARM_A", [C, S_A, E_A, W_A], (0, -1))
        add_branch(g, 1, "BODY", [C, P], (0, 1))
        g.nodes[0]["tips_m"] = [None, np.asarray(tip, float)]
        connect(g)
        return fit_joints(g, labels_of(g)).positions["hand_a"]

    direction = (W_A - E_A) / np.linalg.norm(W_A - E_A)
    near = W_A + 0.08 * direction
    assert np.linalg.norm(hand_with_tip(near) - near) < 1e-9
    far = W_A + np.array([-0.2, 0.0, 0.2])
    assert np.linalg.norm(far - W_A) > JointFitParams().tip_reach("ARM")
    got = hand_with_tip(far)
    assert np.linalg.norm(got - far) > 0.15
    assert np.linalg.norm(got - (W_A + 0.03 * direction)) < VOXEL


def test_arm_c_loop_and_merged_limb_points():
    hands = np.array([0.0, 0.35, 1.20])
    corners = [C, S_A, E_A, hands, E_A * MIRROR, S_A * MIRROR, C]
    g = nx.Graph()
    add_branch(g, 0, "ARM_C", corners, (0, 0))
    add_branch(g, 1, "BODY", [C, P], (0, 1))
    connect(g)
    j = fit_joints(g, labels_of(g))
    assert np.allclose(j.positions["hand_a"], j.positions["hand_b"])
    assert np.linalg.norm(j.positions["hand_a"] - hands) < VOXEL
    got = {j.positions["elbow_a"].round(3).tobytes(), j.positions["elbow_b"].round(3).tobytes()}
    assert got == {E_A.round(3).tobytes(), (E_A * MIRROR).round(3).tobytes()}
    assert np.linalg.norm(j.positions["chest"] - C) < 1e-9


def test_every_label_has_a_point_table_matching_table_1():
    for name in LABEL_NAMES:
        if name == "UNLABELED":
            continue
        base = name[:-2] if name.endswith(("_A", "_B")) else name
        assert len(LABEL_POINTS[base].points) == LABELS[name].n_joints + 1, name


@pytest.mark.parametrize("label", [n for n in LABEL_NAMES if n != "UNLABELED"])
def test_every_label_fits_a_single_branch(label):
    g = nx.Graph()
    add_branch(g, 0, label, [C, N, H, H + (0.1, 0, -0.2), H + (0.3, 0, -0.2), P, F_A, W_A],
               (0, -1))
    j = fit_joints(g, {0: label})
    assert len(j.polylines[label]) == LABELS[label].n_joints + 1
    assert all(np.isfinite(p).all() for p in j.positions.values())
    assert all("{x}" not in n for n in j.positions)


def test_bad_inputs_name_the_problem():
    g = stick_figure()
    with pytest.raises(ValueError, match="unknown label 'ARMS'"):
        fit_joints(g, {0: "ARMS"})
    del g.nodes[0]["end_junctions"]
    with pytest.raises(ValueError, match="node 0: missing attribute 'end_junctions'"):
        fit_joints(g, labels_of(g))


# --- the prior-regularised fit (fit_polyline) -------------------------------------

SD = JointFitParams().prior_sd

def test_straight_limb_gets_joints_at_the_prior_fractions():
    rng = np.random.default_rng(1)
    pts = sample([(0, 0, 1.0), (0.8, 0, 1.0)], step=0.02)
    pts = pts + rng.normal(0, 0.004, pts.shape)  # sub-voxel wiggle
    prior = (0.0, 0.23, 0.51, 1.0)
    idx = fit_polyline(pts, 3, prior, prior_sd=SD)
    frac = idx / (len(pts) - 1)
    assert frac[[0, -1]] == pytest.approx([0, 1])
    assert frac[1:3] == pytest.approx(prior[1:3], abs=0.04)


@pytest.mark.parametrize("bend_deg", [45, 90])
def test_bent_limb_gets_its_corner_against_the_prior(bend_deg):
    # elbow at 65% of the length while the prior says 51%
    a = np.radians(bend_deg)
    elbow = np.array([0.52, 0, 0])
    hand = elbow + 0.28 * np.array([np.cos(a), np.sin(a), 0])
    pts = sample([(0, 0, 0), (0.15, 0, 0), elbow, hand], step=0.02)
    idx = fit_polyline(pts, 3, (0.0, 0.23, 0.51, 1.0), prior_sd=SD)
    assert np.linalg.norm(pts[idx[2]] - elbow) < VOXEL


def test_fit_polyline_without_prior_is_the_least_squares_polyline():
    corners = np.array([(0, 0, 0), (0.2, 0.15, 0), (0.4, -0.05, 0.05), (0.6, 0.12, 0.0)])
    pts = sample(corners)
    idx = fit_polyline(pts, 3)
    assert np.allclose(pts[idx], corners)
    with pytest.raises(ValueError, match="prior: expected 4"):
        fit_polyline(pts, 3, (0.0, 0.5, 1.0))


def test_hand_tip_reaches_the_far_end_of_a_capsule_arm():
    from tests.fixtures.solids import Capsule, Union, to_volume
    from volcap.matching.graph import skeleton_graph
    from volcap.skeleton.skeletonize import skeletonize_volume
    far = np.array([0.74, 0.0, 1.0])
    body = Union((Capsule((0, 0, 0.6), (0, 0, 1.2), 0.12),
                  Capsule((0.0, 0, 1.0), far - (0.04, 0, 0), 0.04)))
    vol = to_volume(body, pitch=VOXEL)
    g = skeleton_graph(skeletonize_volume(vol))
    tips = [np.asarray(t) for n in g for t in g.nodes[n]["tips_m"] if t is not None]
    assert tips
    # the arm capsule's far surface point is its axis end + radius = far
    best = min(np.linalg.norm(t - far) for t in tips)
    assert best <= VOXEL + 1e-9
    # the skeleton itself ends about a radius short
    ends = [np.asarray(g.nodes[n]["points_m"]) for n in g]
    assert min(min(np.linalg.norm(e[0] - far), np.linalg.norm(e[-1] - far)) for e in ends) > VOXEL
    # fit_joints uses the tip for the arm's free end
    arm = min(g, key=lambda n: min(np.linalg.norm(np.asarray(t) - far)
                                   for t in g.nodes[n]["tips_m"] if t is not None)
              if any(t is not None for t in g.nodes[n]["tips_m"]) else np.inf)
    labels = {n: ("ARM_A" if n == arm else "UNLABELED") for n in g}
    j = fit_joints(g, labels)
    assert np.linalg.norm(j.positions["hand_a"] - far) <= VOXEL + 1e-9
    j0 = fit_joints(g, labels, extend_to_surface=False)
    assert np.linalg.norm(j0.positions["hand_a"] - far) > VOXEL


def test_line_cost_kernel_equals_numpy_reference():
    rng = np.random.default_rng(3)
    for n in (1, 2, 3, 7, 40):
        pts = np.cumsum(rng.normal(size=(n, 3)) * 0.02, axis=0)
        w = rng.uniform(0.5, 1.5, n)
        a, b = line_costs(pts, w), line_costs_numpy(pts, w)
        fin = np.isfinite(b)
        assert np.array_equal(fin, np.isfinite(a))
        np.testing.assert_allclose(a[fin], b[fin], rtol=1e-9, atol=1e-12)
