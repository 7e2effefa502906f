"""The rules that prepare one label's curve for its polyline (paper section 2.4, our extensions).

The paper joins the branches of a part label into one curve and approximates it
by a polyline with the label's joint count (Table 1); the polyline runs from the
proximal end (e.g. the shoulder) to the distal one (the hand). Which end is which,
and where a curve really ends, a visual hull does not always say: contacts close
limbs into loops, merge feet, and fill space in front of the face. Each rule here
is one named, separately tested function ``LabelCurve, FitContext -> LabelCurve``,
applied by :func:`volcap.joints.fit.fit_joints` in the order of :data:`CURVE_STEPS`,
then :func:`add_tips` with ``extend_to_surface``:

1. :func:`read_label` (our extension): a HEAD_UPARM branch ending free at the
   head's top is read as a HEAD.
2. :func:`open_loop` (our extension): a curve whose free end a contact swallowed
   is cut at its apex.
3. :func:`orient` (paper 2.4 names proximal -> distal; the cues are ours): the
   curve is reversed when it runs distal -> proximal.
4. :func:`cut_at_top` (our extension): an upward part running past its top is cut
   there.
5. :func:`continue_into_shared_extremity` (our extension): a shin ending at merged
   feet is continued to their tip.
6. :func:`add_tips` (our extension): the extremities found in the hull
   (``tips_m``) are appended to the free ends.

An end is keyed ``("j", junction id)`` or ``("free", branch, side)``
(:func:`volcap.joints.curves.end_keys`); :data:`APEX` is the free end a cut makes.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace

import networkx as nx
import numpy as np

from volcap.joints.curves import (
    branch_length_m,
    end_keys,
    is_ring,
    join_branches,
    node_attr,
    oriented_branch,
    points_close,
)
from volcap.joints.params import JointFitParams
from volcap.joints.table import LABEL_POINTS, LabelSpec
from volcap.labels import LABELS, label_base
from volcap.matching.graph import junction_index

__all__ = ["APEX", "DELETED", "FREE_TOP_READING", "FitContext", "LabelCurve", "neighbour_labels",
           "fit_context", "label_curves", "end_neighbours", "counts_as_free", "read_label",
           "open_loop", "orient", "cut_at_top", "continue_into_shared_extremity", "add_tips",
           "limb_letter", "CURVE_STEPS"]

#: End key of a curve cut at its apex (:func:`open_loop`, :func:`cut_at_top`): free,
#: but no branch tip.
APEX = ("free", None, None)

#: Neighbour label standing for an UNLABELED branch longer than a spur.
DELETED = "UNLABELED (deleted)"

#: Labels whose curve, when one end is free, no forearm meets it and the free end
#: is its top, is read with another label's points. HEAD_UPARM's Table 1 polyline
#: runs through the head into an upper arm that ends at the forearm's junction, but
#: the automatic labelling (:mod:`volcap.mgdb.autolabel`) also gives HEAD_UPARM to a
#: head branch that owns the top of an upper arm lying against the shoulder or
#: the head (965 of its 1,013 nodes in the shipped MGDB have no forearm
#: neighbour). Such a branch ends free at the head's top, so it is a HEAD; it
#: rises from its junction end to its free end, where an arm joined to the head
#: (a head leaning on a raised arm, the free end the hand) runs sideways.
FREE_TOP_READING = {"HEAD_UPARM": "HEAD"}


@dataclass(frozen=True, eq=False)
class FitContext:
    """What every rule may read about one frame's labelled graph.

    Attributes
    ----------
    graph : networkx.Graph
        The skeleton graph.
    labels : mapping node -> str
        Table 1 label of every branch.
    params : JointFitParams
    up : ndarray (3,)
        World up.
    parts : mapping str -> tuple of node
        Label -> its branches (UNLABELED left out), in graph order.
    junctions : mapping int -> tuple of node
        :func:`volcap.matching.graph.junction_index` of the graph.
    as_neighbour : mapping node -> str
        :func:`neighbour_labels`: the label a neighbouring curve sees.
    centroid : ndarray (3,)
        Mean of all skeleton points (orients limbs without other cues).
    arm_letters : frozenset of str
        a/b instances of the ARM and LOWARM labels present.
    """

    graph: nx.Graph
    labels: Mapping
    params: JointFitParams
    up: np.ndarray
    parts: Mapping
    junctions: Mapping
    as_neighbour: Mapping
    centroid: np.ndarray
    arm_letters: frozenset


@dataclass(frozen=True, eq=False)
class LabelCurve:
    """One label instance's curve on its way through the rules.

    Attributes
    ----------
    label : str
        Branch label (``"ARM_A"``).
    name : str
        Instance name: the label, ``"ARM_A#2"`` for a second curve.
    members : frozenset
        All branches carrying ``label``.
    points, radius : ndarray (n, 3), (n,)
        Curve points (metres) and skeleton radii (0 at appended tips).
    ends : tuple of two end keys
    reading : str
        Label without A/B whose Table 1 points the curve is fitted with.
    tip_used : tuple of bool
        Whether the tip of the first / last end was appended (:func:`add_tips`).
    """

    label: str
    name: str
    members: frozenset
    points: np.ndarray
    radius: np.ndarray
    ends: tuple
    reading: str
    tip_used: tuple = (False, False)

    @property
    def spec(self) -> LabelSpec:
        """The Table 1 point table the curve is read with."""
        return LABEL_POINTS[self.reading]


def neighbour_labels(graph: nx.Graph, labels: Mapping, params: JointFitParams) -> dict:
    """Node -> its label as a neighbouring curve's end sees it (our extension).

    An UNLABELED branch at least :attr:`JointFitParams.max_spur_m` long is a part
    the edit path deleted (two shins joined at the feet), not a spur (finger,
    thumb), and becomes :data:`DELETED`, so an end meeting it does not count as
    free. A ring back to one junction (thumb and finger closed into a loop at a
    hand) leads nowhere and stays UNLABELED at any length.
    """
    out = {}
    for n in graph.nodes:
        lab = labels.get(n, "UNLABELED")
        if (lab == "UNLABELED" and branch_length_m(graph, n) >= params.max_spur_m
                and not is_ring(graph, n)):
            lab = DELETED
        out[n] = lab
    return out


def fit_context(graph: nx.Graph, labels: Mapping, *, up=(0.0, 0.0, 1.0),
                params: JointFitParams | None = None) -> FitContext:
    """The :class:`FitContext` of a labelled graph; ValueError for an unknown label."""
    params = params or JointFitParams()
    parts: dict[str, list] = {}
    for n in graph.nodes:
        lab = labels.get(n, "UNLABELED")
        if lab not in LABELS:
            raise ValueError(f"labels: node {n!r}: unknown label {lab!r}")
        if lab != "UNLABELED":
            parts.setdefault(lab, []).append(n)
    as_neighbour = neighbour_labels(graph, labels, params)
    junctions = junction_index(graph)
    all_pts = [np.asarray(node_attr(graph, n, "points_m"), float).reshape(-1, 3) for n in graph]
    centroid = np.concatenate(all_pts).mean(axis=0) if all_pts else np.zeros(3)
    arm_letters = frozenset(lab[-1].lower() for lab in labels.values()
                            if label_base(lab) in ("ARM", "LOWARM") and lab.endswith(("_A", "_B")))
    return FitContext(graph, labels, params, np.asarray(up, float),
                      {k: tuple(v) for k, v in parts.items()}, junctions, as_neighbour,
                      centroid, arm_letters)


def label_curves(ctx: FitContext) -> list[LabelCurve]:
    """Every label's branches joined into curves (:func:`volcap.joints.curves.join_branches`),
    labels in sorted order, longest curve first; each read as its own label."""
    out = []
    for lab in sorted(ctx.parts):
        members = frozenset(ctx.parts[lab])
        for inst, (pts, rad, ends) in enumerate(join_branches(ctx.graph, ctx.parts[lab])):
            out.append(LabelCurve(lab, lab if inst == 0 else f"{lab}#{inst + 1}", members,
                                  pts, rad, tuple(ends), label_base(lab)))
    return out


def end_neighbours(c: LabelCurve, ctx: FitContext) -> tuple:
    """Per end of the curve, the labels (:func:`neighbour_labels`) of the other
    branches at its junction; ``()`` for a free end."""
    return tuple(() if e[0] == "free" else
                 tuple(ctx.as_neighbour[m] for m in ctx.junctions.get(e[1], ())
                       if m not in c.members)
                 for e in c.ends)


def counts_as_free(end, nbrs) -> bool:
    """An end is free when it is, or meets only UNLABELED spurs (finger and thumb)."""
    return end[0] == "free" or all(b == "UNLABELED" for b in nbrs)


def _ball_heights(pts, rad, up, top: bool = True) -> np.ndarray:
    # The height of the *volume* at each point: the top (bottom) of its maximal ball,
    # so a head's wide ball beats a raised elbow whose centre line is as high.
    return pts @ up + (rad if top else -rad)


def read_label(c: LabelCurve, ctx: FitContext) -> LabelCurve:
    """Choose the label whose points the curve is fitted with (our extension).

    :data:`FREE_TOP_READING`: a HEAD_UPARM curve with exactly one free end, no
    forearm at either end, whose free end lies within 45 degrees of straight up
    from its other end, is read as a HEAD. Otherwise the curve keeps its label.
    """
    base = label_base(c.label)
    other = FREE_TOP_READING.get(base)
    # A curve from label_curves is already read as its base label: no copy then.
    keep = c if c.reading == base else replace(c, reading=base)
    if other is None or len(c.points) < 2:
        return keep
    nbrs = end_neighbours(c, ctx)
    free = [counts_as_free(e, nb) for e, nb in zip(c.ends, nbrs)]
    if free[0] == free[1] or any(label_base(b) == "LOWARM" for nb in nbrs for b in nb):
        return keep
    pts, up = c.points, ctx.up
    chord = (pts[0] - pts[-1]) if free[0] else (pts[-1] - pts[0])
    rise = float(chord @ up)
    # Within 45 degrees of up: a head. A raised arm the head leans on (the whole
    # arm joined to the head, its free end the hand) runs sideways.
    if rise <= float(np.linalg.norm(chord - rise * up)):
        return keep
    return replace(c, reading=other)


def open_loop(c: LabelCurve, ctx: FitContext) -> LabelCurve:
    """Keep the end-to-apex part of a curve whose free end a contact swallowed (our extension).

    A hand resting on the head closes the head and that arm into one branch that
    leaves the shoulder junction and comes back to it (or to the other shoulder's):
    HEAD_BODY_ARMS, HEAD. Its polyline must still end at the head's top, not at a
    junction. A curve whose label has a free distal end that is up or down, but
    whose ends both meet more than spurs, is cut at its apex (the highest ball top
    when the distal end is up, the lowest ball bottom when down) and the shorter
    part is kept: the direct path (the neck), not the detour through the touching
    limb. Unchanged when the apex is one of its ends.
    """
    spec = c.spec
    if not spec.distal_free or spec.distal_up is None:
        return c
    if any(counts_as_free(e, nb) for e, nb in zip(c.ends, end_neighbours(c, ctx))):
        return c
    pts, rad = c.points, c.radius
    if len(pts) < 3:
        return c
    h = _ball_heights(pts, rad, ctx.up, spec.distal_up)
    apex = int(np.argmax(h) if spec.distal_up else np.argmin(h))
    if apex in (0, len(pts) - 1):
        return c
    step = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    if step[:apex].sum() <= step[apex:].sum():
        return replace(c, points=pts[:apex + 1], radius=rad[:apex + 1], ends=(c.ends[0], APEX))
    return replace(c, points=pts[apex:][::-1], radius=rad[apex:][::-1], ends=(c.ends[1], APEX))


def _distal_first(c: LabelCurve, ctx: FitContext) -> bool:
    spec, pts, up = c.spec, c.points, ctx.up
    nbrs = end_neighbours(c, ctx)
    free = [counts_as_free(e, nb) for e, nb in zip(c.ends, nbrs)]
    if spec.distal_free and free[0] != free[1]:
        return free[0]
    score = [sum(label_base(b) in spec.proximal_near for b in nb)
             - sum(label_base(b) in spec.distal_near for b in nb) for nb in nbrs]
    if score[0] != score[1]:
        return score[1] > score[0]
    if len(pts) > 1:
        h0, h1 = float(pts[0] @ up), float(pts[-1] @ up)
        if spec.distal_up is not None and abs(h1 - h0) > 1e-9:
            return (h0 > h1) if spec.distal_up else (h0 < h1)
        if spec.limb:
            d0 = float(np.linalg.norm(pts[0] - ctx.centroid))
            d1 = float(np.linalg.norm(pts[-1] - ctx.centroid))
            return d0 > d1
    return False


def orient(c: LabelCurve, ctx: FitContext) -> LabelCurve:
    """Make the curve run proximal -> distal (paper 2.4; the cues are our extension).

    The cues, first decisive one wins: (a) for labels with a free distal end, the
    one free end (:func:`counts_as_free`) is distal; (b) neighbour labels at each
    end (:attr:`LabelSpec.proximal_near` / ``distal_near``), so an upside-down body
    is still named right; (c) height along ``up`` (:attr:`LabelSpec.distal_up`);
    (d) for limbs, the end farther from the skeleton's centroid is distal.
    """
    if not _distal_first(c, ctx):
        return c
    return replace(c, points=c.points[::-1], radius=c.radius[::-1], ends=c.ends[::-1])


def _free_tip(graph, n, side):
    if n is None:  # a cut curve's apex has no branch tip
        return None
    tips = graph.nodes[n].get("tips_m")
    if tips is None or len(tips) != 2 or tips[side] is None:
        return None
    t = np.asarray(tips[side], float).reshape(-1)
    if t.shape != (3,) or not np.isfinite(t).all():
        raise ValueError(f"graph: node {n!r}: tips_m[{side}]: expected 3 finite numbers")
    return t


def cut_at_top(c: LabelCurve, ctx: FitContext) -> LabelCurve:
    """Cut an upward part's curve where its top is, when it runs on past it (our extension).

    With both arms held forward, the hull fills the space above the arms in front
    of the face (no camera looks between them), and the head's branch climbs to
    the head and then runs out along that web: its free end and tip lie 40 cm in
    front of the head, at chin height. The head's top is the highest ball top on
    the curve (as in :func:`open_loop`), so when that rises more than
    :attr:`JointFitParams.top_margin_m` above the free end's tip (and above the
    proximal end: a body upside down is oriented by the graph), the curve is cut
    there and its end becomes :data:`APEX`. Applies to labels whose free distal
    end is up; the curve runs proximal -> distal.
    """
    spec, pts, rad, ends = c.spec, c.points, c.radius, c.ends
    if not (spec.distal_free and spec.distal_up and ends[-1][0] == "free" and ends[-1] != APEX):
        return c
    if len(pts) < 3:
        return c
    up = ctx.up
    h = _ball_heights(pts, rad, up)
    apex = int(np.argmax(h))
    if apex in (0, len(pts) - 1) or float((pts[apex] - pts[0]) @ up) <= 0:
        return c
    _, n, side = ends[-1]
    tip = _free_tip(ctx.graph, n, side)
    end_top = float(tip @ up) if tip is not None else float(h[-1])
    if h[apex] <= end_top + ctx.params.top_margin_m:
        return c
    return replace(c, points=pts[:apex + 1], radius=rad[:apex + 1], ends=(ends[0], APEX))


def continue_into_shared_extremity(c: LabelCurve, ctx: FitContext) -> LabelCurve:
    """Continue a limb curve ending at a junction into its twin's extremity (our extension).

    Feet side by side merge into one branch below the ankles, with a free end at
    the toes, and both shins end at its junction: the edit path keeps the shins as
    LEG_A and LEG_B and deletes the merged feet, and limb completion
    (:mod:`volcap.matching.completion`) leaves the branch UNLABELED because two
    limbs meet there. When the only branches at the curve's distal junction are one
    UNLABELED branch with a free end and the other instance of the same limb, the
    curve is continued through that branch and ends at its free end, so both feet
    are the merged feet's tip. Applies to limbs with a free distal end; the curve
    runs proximal -> distal.
    """
    spec, end = c.spec, c.ends[-1]
    if not (spec.distal_free and spec.limb) or end[0] != "j":
        return c
    graph, labels = ctx.graph, ctx.labels
    others = [(m, labels.get(m, "UNLABELED")) for m in ctx.junctions.get(end[1], ())
              if m not in c.members]
    loose = [m for m, lab in others if lab == "UNLABELED"]
    twins = [m for m, lab in others if lab != "UNLABELED"]
    base = label_base(c.label)
    if len(loose) != 1 or not twins or any(label_base(labels[m]) != base for m in twins):
        return c
    u = loose[0]
    keys = end_keys(graph, u)
    if end not in keys or is_ring(graph, u):
        return c
    out = 1 if keys[0] == end else 0
    if keys[out][0] != "free":
        return c
    p, r = oriented_branch(graph, u, end)  # from the junction out to the free end
    if len(p) and np.allclose(p[0], c.points[-1]):
        p, r = p[1:], r[1:]
    return replace(c, points=np.vstack([c.points, p]), radius=np.concatenate([c.radius, r]),
                   ends=(c.ends[0], keys[out]))


def add_tips(c: LabelCurve, ctx: FitContext) -> LabelCurve:
    """Append the branch tips of the curve's free ends (``tips_m``; our extension).

    Thinning stops about a radius short of the surface; the skeleton stage finds
    each free end's extremity in the branch's owned volume
    (:func:`volcap.skeleton.skeletonize.free_end_tip`). A tip farther than the
    reading's :meth:`JointFitParams.tip_reach` from its skeleton end is not the
    part's own extremity (a hand curled against the face owns face voxels) and is
    not used. ``tip_used`` records which ends got (or already were) their tip;
    appended tips have radius 0.
    """
    pts, rad = c.points, c.radius
    reach = ctx.params.tip_reach(c.reading)
    used = [False, False]
    for pos, end in ((0, c.ends[0]), (1, c.ends[-1])):
        if end[0] != "free":
            continue
        _, n, side = end
        tip = _free_tip(ctx.graph, n, side)
        if tip is None:
            continue
        near = pts[0] if pos == 0 else pts[-1]
        if np.linalg.norm(tip - near) > reach:
            continue
        used[pos] = True
        if points_close(tip.tolist(), near.tolist()):
            continue
        if pos == 0:
            pts, rad = np.vstack([tip, pts]), np.concatenate([[0.0], rad])
        else:
            pts, rad = np.vstack([pts, tip]), np.concatenate([rad, [0.0]])
    return replace(c, points=pts, radius=rad, tip_used=tuple(used))


def limb_letter(c: LabelCurve, ctx: FitContext) -> str:
    """a/b instance of a limb label; for HEAD_UPARM the adjacent forearm's.

    Without a forearm neighbour, the letter no ARM/LOWARM label uses (``"a"`` when
    both are used).
    """
    if c.label.endswith(("_A", "_B")):
        return c.label[-1].lower()
    for side in end_neighbours(c, ctx)[::-1]:  # the distal end's forearm first
        for lab in side:
            if label_base(lab) == "LOWARM" and lab.endswith(("_A", "_B")):
                return lab[-1].lower()
    free = sorted({"a", "b"} - ctx.arm_letters)
    return free[0] if free else "a"


#: The rules every curve goes through, in order, before its tips (:func:`add_tips`).
CURVE_STEPS = (read_label, open_loop, orient, cut_at_top, continue_into_shared_extremity)
