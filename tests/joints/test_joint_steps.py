"""Tests of the named steps of the joint fit (volcap.joints.steps, volcap.joints.fit),
of JointFitParams, of the junction index and of the two limb-completion rules.

Every test builds its own small graph with a known answer.
"""

from __future__ import annotations

import json
from dataclasses import asdict, replace

import networkx as nx
import numpy as np
import pytest
from tests.fixtures.branch_graphs import E_A, MIRROR, S_A, W_A, C, P, add_branch, connect, labels_of

from volcap.joints import steps
from volcap.joints.curves import branch_length_m
from volcap.joints.fit import (
    best_candidate,
    collect_joints,
    extend_free_ends,
    fit_chain,
    fit_joints,
    name_vertices,
)
from volcap.joints.params import JointFitParams
from volcap.joints.polyline import curve_length
from volcap.joints.table import LABEL_POINTS
from volcap.matching.completion import (
    chain_continuations,
    complete_limbs,
    single_continuations,
)
from volcap.matching.graph import junction_index
from volcap.pipeline import PipelineConfig

UP = np.array([0.0, 0.0, 1.0])


def graph_of(*parts):
    """Graph of ``(label, corners, (junction, junction))`` branches, ids 0, 1, ..."""
    g = nx.Graph()
    for n, (lab, corners, junc) in enumerate(parts):
        add_branch(g, n, lab, corners, junc)
    connect(g)
    return g


def curve_of(g, label, **kw):
    """The first LabelCurve of ``label`` and the graph's FitContext."""
    ctx = steps.fit_context(g, labels_of(g), **kw)
    return next(c for c in steps.label_curves(ctx) if c.label == label), ctx


# --- parameters and indices --------------------------------------------------------

def test_params_are_frozen_hashable_and_serialise_to_plain_json():
    p = JointFitParams()
    assert hash(p) == hash(JointFitParams())
    with pytest.raises(AttributeError):
        p.max_spur_m = 1.0
    d = p.to_dict()
    assert json.loads(json.dumps(d)) == d
    assert d["tip_reach_m"][0] == ["ARM", 0.15] and d["max_spur_m"] == 0.06
    # RESULT.json's config is written from asdict(PipelineConfig)
    cfg = asdict(PipelineConfig())
    assert json.loads(json.dumps(cfg))["joints"]["max_spur_m"] == 0.06
    assert p.tip_reach("LEG") == 0.25 and p.tip_reach("BODY") == np.inf
    assert p.prior("BODY") is None and p.max_chain("HEAD") is None
    with pytest.raises(ValueError, match="tip_reach_m"):
        JointFitParams(tip_reach_m={"ARM": 0.1})


def test_every_prior_has_one_fraction_per_fitted_vertex():
    priors = dict(JointFitParams().label_priors)
    assert set(priors) <= set(LABEL_POINTS)
    for base, fr in priors.items():
        spec = LABEL_POINTS[base]
        assert len(fr) == len(spec.points) + len(spec.hidden), base
        assert fr[0] == 0.0 and fr[-1] == 1.0 and list(fr) == sorted(fr), base


def test_junction_index_lists_every_branch_end_once_and_rings_twice():
    g = nx.Graph()
    g.add_node(0, end_junctions=[0, 1])
    g.add_node(1, end_junctions=[1, -1])
    g.add_node(2, end_junctions=[1, 1])   # a ring on junction 1
    g.add_node(3, end_junctions=[-1, -1])
    assert junction_index(g) == {0: (0,), 1: (0, 1, 2, 2)}
    g.add_node(4)
    with pytest.raises(ValueError, match="node 4: missing attribute 'end_junctions'"):
        junction_index(g)


def test_curve_length_is_the_branch_length():
    pts = np.array([(0, 0, 0), (0.3, 0, 0), (0.3, 0.4, 0)])
    assert curve_length(pts) == pytest.approx(0.7)
    assert curve_length(pts[:1]) == 0.0
    g = nx.Graph()
    g.add_node(0, points_m=pts)
    assert branch_length_m(g, 0) == curve_length(pts)


# --- context -----------------------------------------------------------------------

def test_neighbour_labels_tell_spurs_from_deleted_parts():
    g = graph_of(("ARM_A", [C, E_A], (0, 1)),
                 ("UNLABELED", [E_A, E_A + (0, 0.04, 0)], (1, -1)),       # 4 cm spur
                 ("UNLABELED", [E_A, E_A + (0.2, 0, 0)], (1, -1)),        # 20 cm part
                 ("UNLABELED", [E_A, E_A + (0.1, 0, 0), E_A + (0.1, 0.1, 0), E_A],
                  (1, 1)))                                              # 30 cm ring
    got = steps.neighbour_labels(g, labels_of(g), JointFitParams())
    assert got == {0: "ARM_A", 1: "UNLABELED", 2: steps.DELETED, 3: "UNLABELED"}
    # a longer spur limit makes the 20 cm branch a spur
    assert steps.neighbour_labels(g, labels_of(g), JointFitParams(max_spur_m=0.25))[2] == \
        "UNLABELED"


def test_label_curves_name_second_instances_and_reject_unknown_labels():
    g = graph_of(("ARM_A", [C, S_A, E_A], (0, -1)),
                 ("ARM_A", [P, P + (0.1, 0, 0)], (2, -1)),   # a second, shorter piece
                 ("BODY", [C, P], (0, 2)))
    ctx = steps.fit_context(g, labels_of(g))
    curves = steps.label_curves(ctx)
    assert [c.name for c in curves] == ["ARM_A", "ARM_A#2", "BODY"]
    assert curves[0].members == frozenset({0, 1}) and curves[0].reading == "ARM"
    assert np.allclose(ctx.centroid, np.concatenate([g.nodes[n]["points_m"] for n in g]).mean(0))
    with pytest.raises(ValueError, match="unknown label 'ARMS'"):
        steps.fit_context(g, {0: "ARMS"})


def test_end_neighbours_and_counts_as_free():
    g = graph_of(("ARM_A", [C, E_A], (0, 1)),
                 ("BODY", [C, P], (0, 2)),
                 ("UNLABELED", [E_A, E_A + (0, 0.04, 0)], (1, -1)))
    c, ctx = curve_of(g, "ARM_A")
    assert steps.end_neighbours(c, ctx) == (("BODY",), ("UNLABELED",))
    assert steps.counts_as_free(c.ends[1], ("UNLABELED",))
    assert not steps.counts_as_free(c.ends[0], ("BODY",))
    assert steps.counts_as_free(("free", 0, 1), ())


# --- the curve rules ---------------------------------------------------------------

def test_read_label_reads_a_head_uparm_ending_free_at_the_top_as_a_head():
    top = C + (0.05, 0, 0.30)
    up_g = graph_of(("HEAD_UPARM", [C, top], (0, -1)), ("BODY", [C, P], (0, 1)))
    c, ctx = curve_of(up_g, "HEAD_UPARM")
    assert steps.read_label(c, ctx).reading == "HEAD"
    side = graph_of(("HEAD_UPARM", [C, C + (0.30, 0, 0.1)], (0, -1)), ("BODY", [C, P], (0, 1)))
    c, ctx = curve_of(side, "HEAD_UPARM")
    assert steps.read_label(c, ctx).reading == "HEAD_UPARM"   # runs sideways: an arm
    forearm = graph_of(("HEAD_UPARM", [C, top], (0, -1)), ("LOWARM_A", [C, W_A], (0, -1)))
    c, ctx = curve_of(forearm, "HEAD_UPARM")
    assert steps.read_label(c, ctx).reading == "HEAD_UPARM"   # a forearm says arm


def test_open_loop_keeps_the_short_way_to_the_apex():
    crown = np.array([0.0, 0.0, 1.75])
    # junction 0 -> neck -> crown -> down through a hand on the head -> back to 0
    g = graph_of(("HEAD", [C, C + (0, 0, 0.15), crown, (0.25, 0, 1.6), (0.3, 0, 1.3), C],
                  (0, 0)),
                 ("BODY", [C, P], (0, 1)))
    c, ctx = curve_of(g, "HEAD")
    out = steps.open_loop(c, ctx)
    assert out.ends == (("j", 0), steps.APEX)
    assert np.allclose(out.points[0], C) and np.allclose(out.points[-1], crown)
    assert len(out.points) < len(c.points) / 2
    # a free end: nothing to open
    free = graph_of(("HEAD", [C, crown], (0, -1)), ("BODY", [C, P], (0, 1)))
    c, ctx = curve_of(free, "HEAD")
    assert steps.open_loop(c, ctx) is c


def test_orient_puts_the_free_end_of_a_limb_last_and_reads_neighbours_for_a_trunk():
    g = graph_of(("ARM_A", [W_A, E_A, S_A, C], (-1, 0)), ("BODY", [P, C], (1, 0)),
                 ("LEG_A", [P, P + (0.1, 0, -0.8)], (1, -1)), ("HEAD", [C, C + (0, 0, 0.3)],
                                                                (0, -1)))
    c, ctx = curve_of(g, "ARM_A")
    out = steps.orient(c, ctx)
    assert np.allclose(out.points[-1], W_A) and out.ends[-1][0] == "free"
    assert np.allclose(out.radius, c.radius[::-1])
    # BODY: the end meeting the head and arm is proximal (chest), even upside down
    flipped = nx.relabel_nodes(g, {}, copy=True)
    for n in flipped:
        flipped.nodes[n]["points_m"] = flipped.nodes[n]["points_m"] * (1, 1, -1)
    c, ctx = curve_of(flipped, "BODY")
    out = steps.orient(c, ctx)
    assert out.ends[0] == ("j", 0) and np.allclose(out.points[0], C * (1, 1, -1))
    assert steps.orient(out, ctx) is out


def test_cut_at_top_cuts_a_head_that_runs_on_past_its_crown():
    crown = np.array([0.0, 0.0, 1.75])
    chin = np.array([0.0, 0.40, 1.50])   # the web in front of the face
    g = graph_of(("HEAD", [C, crown, chin], (0, -1)), ("BODY", [C, P], (0, 1)))
    c, ctx = curve_of(g, "HEAD")
    c = steps.orient(c, ctx)
    out = steps.cut_at_top(c, ctx)
    assert out.ends[-1] == steps.APEX and np.allclose(out.points[-1], crown)
    # within the margin (the tip as high as the crown) it stays
    g.nodes[0]["tips_m"] = [None, crown + (0, 0.0, 0.02)]
    c, ctx = curve_of(g, "HEAD")
    assert steps.cut_at_top(steps.orient(c, ctx), ctx).ends[-1][0:2] == ("free", 0)
    # a larger margin keeps it too
    c, ctx = curve_of(graph_of(("HEAD", [C, crown, chin], (0, -1)), ("BODY", [C, P], (0, 1))),
                      "HEAD", params=JointFitParams(top_margin_m=0.5))
    assert steps.cut_at_top(steps.orient(c, ctx), ctx).ends[-1] == ("free", 0, 1)


def test_continue_into_shared_extremity_runs_both_shins_into_the_merged_feet():
    ankles, toes = np.array([0.0, 0.0, 0.1]), np.array([0.0, 0.2, 0.05])
    g = graph_of(("LEG_A", [P, (0.1, 0, 0.5), ankles], (1, 3)),
                 ("LEG_B", [P, (-0.1, 0, 0.5), ankles], (1, 3)),
                 ("UNLABELED", [ankles, toes], (3, -1)),
                 ("BODY", [C, P], (0, 1)))
    c, ctx = curve_of(g, "LEG_A")
    c = steps.orient(c, ctx)
    out = steps.continue_into_shared_extremity(c, ctx)
    assert out.ends[-1] == ("free", 2, 1) and np.allclose(out.points[-1], toes)
    assert len(out.points) == len(c.points) + len(g.nodes[2]["points_m"]) - 1
    # with a third branch at the ankles it is not the twins' shared extremity
    g.add_node(9, **{**g.nodes[2], "label": "ARM_A"})
    c, ctx = curve_of(g, "LEG_A")
    assert steps.continue_into_shared_extremity(steps.orient(c, ctx), ctx).ends[-1] == ("j", 3)


def test_add_tips_appends_a_tip_within_the_reading_s_reach_only():
    g = graph_of(("ARM_A", [C, S_A, E_A, W_A], (0, -1)), ("BODY", [C, P], (0, 1)))
    near = W_A + (0.05, 0, 0)
    g.nodes[0]["tips_m"] = [None, near]
    c, ctx = curve_of(g, "ARM_A")
    c = steps.orient(c, ctx)
    out = steps.add_tips(c, ctx)
    assert out.tip_used == (False, True)
    assert np.allclose(out.points[-1], near) and out.radius[-1] == 0.0
    assert len(out.points) == len(c.points) + 1
    c, ctx = curve_of(g, "ARM_A", params=JointFitParams(tip_reach_m=(("ARM", 0.03),)))
    out = steps.add_tips(steps.orient(c, ctx), ctx)
    assert out.tip_used == (False, False) and len(out.points) == len(c.points)


def test_limb_letter_from_the_label_the_forearm_or_the_unused_letter():
    g = graph_of(("HEAD_UPARM", [C, E_A], (0, 1)), ("LOWARM_B", [E_A, W_A], (1, -1)),
                 ("ARM_A", [C, S_A * MIRROR], (0, -1)))
    c, ctx = curve_of(g, "HEAD_UPARM")
    assert steps.limb_letter(c, ctx) == "b"
    c, ctx = curve_of(g, "ARM_A")
    assert steps.limb_letter(c, ctx) == "a"
    g.nodes[1]["label"] = "UNLABELED"
    c, ctx = curve_of(g, "HEAD_UPARM")
    assert steps.limb_letter(c, ctx) == "b"   # ARM_A is taken


# --- fitting and naming ------------------------------------------------------------

def arm_curve(**kw):
    g = graph_of(("ARM_A", [C, S_A, E_A, W_A], (0, -1)), ("BODY", [C, P], (0, 1)))
    c, ctx = curve_of(g, "ARM_A", **kw)
    return steps.orient(c, ctx), ctx


def test_fit_chain_has_a_vertex_per_named_and_hidden_point():
    c, ctx = arm_curve()
    chain = fit_chain(c, ctx)
    spec = LABEL_POINTS["ARM"]
    assert len(chain.vertices) == len(spec.points) + len(spec.hidden)
    assert np.allclose(chain.vertices[0], C) and np.allclose(chain.vertices[-1], W_A)
    assert np.linalg.norm(chain.vertices[1] - S_A) < 0.02   # the clear shoulder corner
    # a one-point curve puts every vertex there
    one = steps.LabelCurve("ARM_A", "ARM_A", frozenset({0}), W_A[None], np.array([0.03]),
                           c.ends, "ARM")
    assert np.allclose(fit_chain(one, ctx).vertices, W_A)


def test_extend_free_ends_moves_the_free_end_out_by_its_radius():
    c, ctx = arm_curve()
    chain = fit_chain(c, ctx)
    out = extend_free_ends(chain, c, ctx)
    d = (W_A - E_A) / np.linalg.norm(W_A - E_A)
    assert np.allclose(out.vertices[-1], W_A + 0.03 * d, atol=1e-3)
    assert np.allclose(out.vertices[:-1], chain.vertices[:-1])
    assert np.allclose(chain.vertices[-1], W_A)          # the input is not modified
    apex = replace(c, ends=(c.ends[0], steps.APEX))       # an apex: the ball's top/bottom
    got = extend_free_ends(chain, apex, ctx).vertices[-1]
    assert np.allclose(got, chain.points[-1] - chain.radius[-1] * UP)   # ARM: not up


def test_name_vertices_drops_hidden_vertices_and_fills_in_the_letter():
    c, ctx = arm_curve()
    fit = name_vertices(fit_chain(c, ctx), c, ctx)
    assert fit.names == (("chest",), ("shoulder_a",), ("elbow_a",), ("hand_a",))
    assert fit.ranks == (1, 0, 0, 0) and len(fit.polyline) == 4 and len(fit.angles) == 2


def test_collect_joints_keeps_the_lowest_rank_and_averages_ties():
    assert np.allclose(best_candidate([(1, [0, 0, 0]), (0, [1, 0, 0]), (0, [3, 0, 0])]),
                       [2, 0, 0])
    a, b = arm_curve()
    fit = name_vertices(fit_chain(a, b), a, b)
    other = replace(fit, name="ARM_A#2", polyline=fit.polyline + 1.0)
    j = collect_joints([fit, other])
    assert np.allclose(j.positions["hand_a"], fit.polyline[-1] + 0.5)
    assert set(j.polylines) == {"ARM_A", "ARM_A#2"}
    assert j.point_names["ARM_A"] == ("chest", "shoulder_a", "elbow_a", "hand_a")
    assert "hand_a" not in j.angles and "elbow_a" in j.angles


def test_fit_joints_reads_its_numbers_from_the_params():
    g = graph_of(("ARM_A", [C, S_A, E_A, W_A], (0, -1)), ("BODY", [C, P], (0, 1)))
    far = W_A + (0.12, 0, 0)
    g.nodes[0]["tips_m"] = [None, far]
    assert np.allclose(fit_joints(g, labels_of(g)).positions["hand_a"], far)
    short = JointFitParams(tip_reach_m=(("ARM", 0.1),))
    assert not np.allclose(fit_joints(g, labels_of(g), params=short).positions["hand_a"], far)


# --- limb completion rules ---------------------------------------------------------

def cut_arm():
    return graph_of(("ARM_A", [C, S_A, E_A], (0, 5)), ("BODY", [C, P], (0, 1)),
                    ("UNLABELED", [E_A, W_A], (5, -1)),
                    ("UNLABELED", [E_A, E_A + (0, 0.04, 0)], (5, -1)))


def test_single_continuations_give_the_forearm_its_arm():
    g = cut_arm()
    labels = labels_of(g)
    got = single_continuations(g, labels, junction_index(g), JointFitParams())
    assert got == {2: "ARM_A"}
    assert single_continuations(g, labels, junction_index(g),
                                JointFitParams(max_spur_m=0.5)) == {}
    assert complete_limbs(g, labels, params=JointFitParams(max_spur_m=0.5))[2] == "UNLABELED"


def test_chain_continuations_follow_deleted_branches_to_a_free_end():
    knee, shin, toe = np.array([0.1, 0, 0.5]), np.array([0.1, 0, 0.3]), np.array([0.1, 0, 0.05])
    g = graph_of(("LEG_A", [P, knee], (1, 2)), ("BODY", [C, P], (0, 1)),
                 ("UNLABELED", [knee, shin], (2, 3)), ("UNLABELED", [shin, toe], (3, -1)))
    labels = labels_of(g)
    got = chain_continuations(g, labels, junction_index(g), JointFitParams(), max_chain=3)
    assert got == {2: "LEG_A", 3: "LEG_A"}
    assert chain_continuations(g, labels, junction_index(g), JointFitParams(), max_chain=1) == {}
    short = JointFitParams(max_chain_m=(("LEG", 0.3),))
    assert chain_continuations(g, labels, junction_index(g), short, max_chain=3) == {}
