"""Joint positions and angles from a labelled skeleton graph (paper section 2.4, Fig. 8).

The branches that carry the same part label are joined into one curve; each
curve is approximated by a polyline by splitting it recursively at the point
farthest from the chord between its ends until it has as many segments as the
label's joint count (Table 1). The polyline's vertices (split points and ends)
become named joints; the angles between consecutive segments are the joint
angles. Which name each vertex of each label gets is the table
:data:`LABEL_POINTS` (:mod:`volcap.joints.table`, documented in docs/joints.md).

Conventions
-----------
* Positions are world coordinates in metres; ``up`` (default +z) is only used
  to orient a curve when the graph gives no cue.
* An angle is the interior angle at the joint between the two segments that
  meet there, in degrees: 180 = straight, 90 = a right-angle corner.
* ``_a``/``_b`` are the two instances of a limb (the ``_A``/``_B`` labels);
  left/right is not decided (the paper does not, and nothing in a visual hull
  tells a body's front from its back reliably).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import networkx as nx
import numpy as np

# Joining branches into curves lives in curves; re-exported here, where it always was.
from volcap.joints.curves import (  # noqa: F401
    _attr,
    _densify,
    _end_keys,
    _oriented,
    branch_length_m,
    join_branches,
)
from volcap.joints.facing import (
    HEAD_TAIL_BACK,
    facing_from_feet,
    head_radius_m,
    head_tail,
)
from volcap.joints.polyline import (  # noqa: F401
    _line_costs,
    _line_costs_numpy,
    extend_end,
    fit_polyline,
    interior_angles,
    split_polyline,
)

# The per-label point table lives in joint_table, polyline fitting in polyline;
# both re-exported here, where they always were.
from volcap.joints.table import (  # noqa: F401
    DEVIATION_SCALE_VOXELS,
    LABEL_POINTS,
    PRIOR_SD,
    PRIOR_SOURCE,
    _base,
    _Spec,
    _spec,
)
from volcap.labels import LABELS

__all__ = ["Joints", "LABEL_POINTS", "PRIOR_SD", "MAX_SPUR_M", "split_polyline", "fit_polyline",
           "interior_angles", "extend_end", "branch_length_m", "join_branches", "fit_joints"]


@dataclass(frozen=True)
class Joints:
    """Fitted joints of one frame (paper section 2.4).

    Attributes
    ----------
    positions : dict str -> ndarray (3,)
        Joint name -> world position, metres.
    angles : dict str -> float
        Joint name -> interior angle at the joint, degrees (180 = straight).
    polylines : dict str -> ndarray (p, 3)
        Label instance (``"ARM_A"``, a second instance ``"ARM_A#2"``) -> the
        fitted polyline, ``n_joints + 1`` vertices, proximal end first, free
        ends extended to the surface when requested.
    point_names : dict str -> tuple of str
        Label instance -> the name(s) of each polyline vertex, ``+``-joined.
    curves : dict str -> ndarray (n, 3)
        Label instance -> the joined skeleton curve the polyline was fitted to.
    radii : dict str -> ndarray (n,)
        Label instance -> the skeleton radius (metres) at every curve point, 0 at
        appended tips.
    """

    positions: dict
    angles: dict
    polylines: dict
    point_names: dict
    curves: dict
    radii: dict = field(default_factory=dict)


def fit_joints(graph: nx.Graph, labels: Mapping, *, extend_to_surface: bool = True,
               up=(0.0, 0.0, 1.0), head_back: float | None = None) -> Joints:
    """Named joints, angles and fitted polylines of a labelled skeleton (paper 2.4).

    Parameters
    ----------
    graph : networkx.Graph
        Skeleton graph (``volcap.matching.graph.skeleton_graph``): nodes carry
        ``points_m``, ``radius_m``, ``end_junctions``; ``volume`` is used to
        find the body's centroid for orienting limbs without other cues.
    labels : mapping node -> str
        Table 1 label of every branch (``label_branches``); UNLABELED and
        missing branches are ignored.
    extend_to_surface : bool
        Move every free end joint outward along its branch by the local radius
        at the end (the distance transform), onto the surface.
    up : array_like (3,)
        World up direction, only used when the graph cannot orient a curve.
    head_back : float, optional
        ``head_top`` is moved from the top of the head's volume back to the Head
        bone's tail by this fraction of the head's radius, along the facing the
        feet give (:func:`volcap.joints.facing.head_tail`); default
        :data:`volcap.joints.facing.HEAD_TAIL_BACK`, 0 = the top of the volume. Only with
        ``extend_to_surface``.

    Returns
    -------
    Joints
    """
    up = np.asarray(up, float)
    if head_back is None:
        head_back = HEAD_TAIL_BACK
    if not extend_to_surface:
        head_back = 0.0
    by_label: dict[str, list] = {}
    for n in graph.nodes:
        lab = labels.get(n, "UNLABELED")
        if lab not in LABELS:
            raise ValueError(f"labels: node {n!r}: unknown label {lab!r}")
        if lab != "UNLABELED":
            by_label.setdefault(lab, []).append(n)
    # junction id -> labels of the branches ending there; a deleted branch longer
    # than a spur is _DELETED, so an end meeting it does not count as free. A ring
    # leaving and re-entering one junction (thumb and finger closed into a loop at
    # a hand) leads nowhere, so it counts as a spur at any length.
    at_junction: dict[int, list] = {}
    for n in graph.nodes:
        lab = labels.get(n, "UNLABELED")
        if (lab == "UNLABELED" and branch_length_m(graph, n) >= MAX_SPUR_M
                and not _is_ring(graph, n)):
            lab = _DELETED
        for key in _end_keys(graph, n):
            if key[0] == "j":
                at_junction.setdefault(key[1], []).append((n, lab))
    all_pts = [np.asarray(_attr(graph, n, "points_m"), float).reshape(-1, 3) for n in graph]
    centroid = (np.concatenate(all_pts).mean(axis=0) if all_pts else np.zeros(3))
    arm_letters = {lab[-1].lower() for lab in labels.values()
                   if _base(lab) in ("ARM", "LOWARM") and lab.endswith(("_A", "_B"))}

    pitch = float(graph.graph.get("pitch", 0.02))
    head_src: list = []  # (rank, curve, vertex) of every head_top candidate
    radii: dict = {}
    cand_pos: dict[str, list] = {}
    cand_ang: dict[str, list] = {}
    polylines, point_names, curves = {}, {}, {}
    for lab in sorted(by_label):
        label_spec = _spec(lab)
        for inst, (pts, rad, ends) in enumerate(join_branches(graph, by_label[lab])):
            name = lab if inst == 0 else f"{lab}#{inst + 1}"
            members = set(by_label[lab])

            def neighbours(ends):
                return [[] if e[0] == "free" else
                        [l for m, l in at_junction.get(e[1], []) if m not in members]
                        for e in ends]

            nbrs = neighbours(ends)
            read_as = _reading(lab, ends, nbrs, pts, up)
            spec = label_spec if read_as == _base(lab) else LABEL_POINTS[read_as]
            if (spec.distal_free and spec.distal_up is not None
                    and not any(_counts_as_free(e, nb) for e, nb in zip(ends, nbrs))):
                pts, rad, ends = _open_loop(spec, pts, rad, ends, up)
                nbrs = neighbours(ends)
            if _distal_first(spec, ends, nbrs, pts, up, centroid):
                pts, rad, ends, nbrs = pts[::-1], rad[::-1], ends[::-1], nbrs[::-1]
            if (spec.distal_free and spec.distal_up and ends[-1][0] == "free"
                    and ends[-1] != _APEX):
                pts, rad, ends = _top_before_end(graph, pts, rad, ends, up)
            if spec.distal_free and spec.limb:
                pts, rad, ends = _shared_extremity(graph, labels, at_junction, members,
                                                   _base(lab), pts, rad, ends)
            letter = _letter(lab, nbrs, arm_letters)
            names = [tuple(s.format(x=letter) for s in ns) for ns, _ in spec.points]
            ranks = [r for _, r in spec.points]
            n_seg = len(spec.points) - 1
            if extend_to_surface:
                pts, rad, tip_used = _with_tips(graph, by_label[lab], pts, rad, ends,
                                                TIP_REACH_M.get(read_as, math.inf))
            else:
                tip_used = (False, False)
            prior = spec.prior or None
            n_fit = n_seg + len(spec.hidden)
            dpts, drad = _densify(pts, rad, n_fit + 1)
            # hidden vertices are held tighter so they cannot steal a named corner
            sds = [PRIOR_SD / 2 if i in spec.hidden else PRIOR_SD for i in range(n_fit + 1)]
            idx = fit_polyline(dpts, n_fit, prior, scale_m=DEVIATION_SCALE_VOXELS * pitch,
                               prior_sd=sds)
            poly = dpts[idx]
            if len(poly) < n_fit + 1:  # a one-point curve: every joint sits there
                poly = np.repeat(poly[:1], n_fit + 1, axis=0)
            if extend_to_surface:
                # graphs without tips: move free ends out by the local radius
                if ends[-1] == _APEX:  # an opened loop: the top (bottom) of its ball
                    poly[-1] = dpts[-1] + drad[-1] * (up if spec.distal_up else -up)
                elif ends[-1][0] == "free" and not tip_used[1] and len(dpts) > 1:
                    poly[-1] = extend_end(dpts, drad[-1])
                if ends[0][0] == "free" and not tip_used[0] and len(dpts) > 1:
                    poly[0] = extend_end(dpts[::-1], drad[0])
            if spec.hidden:
                poly = poly[[i for i in range(n_fit + 1) if i not in spec.hidden]]
            angles = interior_angles(poly)
            for i, (ns, r) in enumerate(zip(names, ranks)):
                for jn in ns:
                    cand_pos.setdefault(jn, []).append((r, poly[i]))
                    if 0 < i < len(poly) - 1:
                        cand_ang.setdefault(jn, []).append((r, angles[i - 1]))
                    if jn == "head_top":
                        head_src.append((r, name, i))
            polylines[name] = poly
            point_names[name] = tuple("+".join(ns) for ns in names)
            curves[name] = pts
            radii[name] = rad
    positions = {k: _best(v) for k, v in sorted(cand_pos.items())}
    angles = {k: float(_best(v)) for k, v in sorted(cand_ang.items())}
    if head_src and head_back:
        _move_head_top(positions, polylines, curves, radii, point_names, head_src, up,
                       head_back)
    return Joints(positions, angles, polylines, point_names, curves, radii)


def _move_head_top(positions, polylines, curves, radii, point_names, head_src, up, back):
    """head_top from the top of the head's volume to the bone's tail (:mod:`volcap.joints.facing`)."""
    facing = facing_from_feet(curves, point_names, up)
    if facing is None:
        return
    r0 = min(r for r, _, _ in head_src)
    src = [(name, i) for r, name, i in head_src if r == r0]
    radius = float(np.mean([head_radius_m(curves[n], radii[n]) for n, _ in src]))
    moved = head_tail(positions["head_top"], positions.get("neck"), radius, facing, up, back)
    shift = moved - positions["head_top"]
    positions["head_top"] = moved
    for name, i in src:
        polylines[name][i] = polylines[name][i] + shift


#: Farthest a free end's tip may lie from the skeleton end, per label (metres).
#: Measured on the pose library (default body, 2 cm), skeleton end to true
#: extremity: arm median 8.5 cm, max 13.4; head median 11.8, 90th percentile
#: 12.3 (a few phantom-volume heads beyond); leg median 5.7, max 19.5. Legs were
#: re-measured on training captures with larger bodies and random poses (library
#: at height x0.95/thickness x1.0 and x1.08/x1.35, 80 random poses at x1.0/x1.2):
#: median 9.0, 95th percentile 20.1, max 23.7 cm, hence 25 cm (arms there: 95th
#: percentile 16.0 cm; a longer arm reach lets curled hands' tips in, so it stays).
#: Merged labels ending in the same extremity get the same reach.
TIP_REACH_M = {"ARM": 0.15, "LOWARM": 0.15, "HEAD": 0.15, "HEAD_BODY_ARMS": 0.15, "LEG": 0.25,
               "BODY_LEGS": 0.25}

#: End key of an opened loop's apex (:func:`_open_loop`): free, but no branch tip.
_APEX = ("free", None, None)

#: UNLABELED branches shorter than this (metres along the skeleton) are spurs
#: (fingers, thumb, heel) and an end meeting only them counts as free; longer ones
#: are real parts the edit path deleted (two lower legs joined at the feet), unless
#: they are rings back to the same junction (a hand closed into a loop).
MAX_SPUR_M = 0.06

#: Neighbour label standing for an UNLABELED branch longer than a spur.
_DELETED = "UNLABELED (deleted)"


def _is_ring(graph, n) -> bool:
    """True for a branch whose two ends are the same junction."""
    a, b = _end_keys(graph, n)
    return a == b and a[0] == "j"


def _counts_as_free(end, nbrs) -> bool:
    # An end that meets only UNLABELED spurs (finger and thumb) is free.
    return end[0] == "free" or all(b == "UNLABELED" for b in nbrs)


def _ball_heights(pts, rad, up, top: bool = True) -> np.ndarray:
    # The height of the *volume* at each point: the top (bottom) of its maximal ball,
    # so a head's wide ball beats a raised elbow whose centre line is as high.
    return pts @ up + (rad if top else -rad)


def _open_loop(spec: _Spec, pts, rad, ends, up):
    """The end-to-apex part of a curve whose label's free end was swallowed by a contact.

    A hand resting on the head closes the head and that arm into one branch that
    leaves the shoulder junction and comes back to it (or to the other shoulder's):
    HEAD_BODY_ARMS, HEAD. Its polyline must still end at the head's top, not at a
    junction. The curve is cut at its apex (the highest ball top when the label's
    distal end is up, the lowest ball bottom when down) and the shorter part is kept: the direct path (the
    neck), not the detour through the touching limb. Returns the curve unchanged
    when the apex is one of its ends.
    """
    if len(pts) < 3:
        return pts, rad, ends
    h = _ball_heights(pts, rad, up, spec.distal_up)
    apex = int(np.argmax(h) if spec.distal_up else np.argmin(h))
    if apex in (0, len(pts) - 1):
        return pts, rad, ends
    step = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    if step[:apex].sum() <= step[apex:].sum():
        return pts[:apex + 1], rad[:apex + 1], [ends[0], _APEX]
    return pts[apex:][::-1], rad[apex:][::-1], [ends[1], _APEX]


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


def _reading(label, ends, nbrs, pts, up) -> str:
    """The label (without A/B) whose points a curve is fitted with (:data:`FREE_TOP_READING`)."""
    base = _base(label)
    other = FREE_TOP_READING.get(base)
    if other is None or len(pts) < 2:
        return base
    free = [_counts_as_free(e, nb) for e, nb in zip(ends, nbrs)]
    if free[0] == free[1] or any(_base(b) == "LOWARM" for nb in nbrs for b in nb):
        return base
    chord = (pts[0] - pts[-1]) if free[0] else (pts[-1] - pts[0])
    rise = float(chord @ up)
    # Within 45 degrees of up: a head. A raised arm the head leans on (the whole
    # arm joined to the head, its free end the hand) runs sideways.
    if rise <= float(np.linalg.norm(chord - rise * up)):
        return base
    return other


#: How far (metres) the highest ball top of an upward part's curve must rise
#: above its free end's tip before the curve is cut there (:func:`_top_before_end`).
#: Two voxels: a head's own end ball and tip agree to about a voxel.
TOP_MARGIN_M = 0.04


def _top_before_end(graph, pts, rad, ends, up):
    """Cut a curve whose distal end should be its top where its top is.

    With both arms held forward, the hull fills the space above the arms in front
    of the face (no camera looks between them), and the head's branch climbs to
    the head and then runs out along that web: its free end and tip lie 40 cm in
    front of the head, at chin height. The head's top is the highest ball top on
    the curve (as in :func:`_open_loop`), so when that rises more than
    :data:`TOP_MARGIN_M` above the free end's tip, the curve is cut there and
    its end becomes an apex. ``pts`` runs proximal -> distal.
    """
    if len(pts) < 3:
        return pts, rad, ends
    h = _ball_heights(pts, rad, up)
    apex = int(np.argmax(h))
    # the apex must be where the curve climbed to, not its proximal end (a body
    # upside down, whose head hangs from the trunk, is oriented by the graph)
    if apex in (0, len(pts) - 1) or float((pts[apex] - pts[0]) @ up) <= 0:
        return pts, rad, ends
    _, n, side = ends[-1]
    tip = _free_tip(graph, n, side)
    end_top = float(tip @ up) if tip is not None else float(h[-1])
    if h[apex] <= end_top + TOP_MARGIN_M:
        return pts, rad, ends
    return pts[:apex + 1], rad[:apex + 1], [ends[0], _APEX]


def _shared_extremity(graph, labels, at_junction, members, base, pts, rad, ends):
    """Continue a limb curve that ends at a junction into the extremity its twin shares.

    Feet side by side merge into one branch below the ankles, with a free end at
    the toes, and both shins end at its junction: the edit path keeps the shins as
    LEG_A and LEG_B and deletes the merged feet, and limb completion
    (:mod:`volcap.matching.completion`) leaves the branch UNLABELED because two limbs meet
    there. When the only branches at the curve's distal junction are one
    UNLABELED branch with a free end and the other instance of the same limb, the
    curve is continued through that branch and ends at its free end, so both feet
    are the merged feet's tip. ``pts`` runs proximal -> distal.
    """
    end = ends[-1]
    if end[0] != "j":
        return pts, rad, ends
    others = [(m, labels.get(m, "UNLABELED")) for m, _ in at_junction.get(end[1], [])
              if m not in members]
    loose = [m for m, lab in others if lab == "UNLABELED"]
    twins = [m for m, lab in others if lab != "UNLABELED"]
    if (len(loose) != 1 or not twins
            or any(_base(labels[m]) != base for m in twins)):
        return pts, rad, ends
    u = loose[0]
    keys = _end_keys(graph, u)
    if end not in keys or _is_ring(graph, u):
        return pts, rad, ends
    out = 1 if keys[0] == end else 0
    if keys[out][0] != "free":
        return pts, rad, ends
    p, r = _oriented(graph, u, end)  # from the junction out to the free end
    if len(p) and np.allclose(p[0], pts[-1]):
        p, r = p[1:], r[1:]
    return np.vstack([pts, p]), np.concatenate([rad, r]), [ends[0], keys[out]]


def _free_tip(graph, n, side):
    if n is None:  # the apex of an opened loop has no branch tip
        return None
    tips = graph.nodes[n].get("tips_m")
    if tips is None or len(tips) != 2 or tips[side] is None:
        return None
    t = np.asarray(tips[side], float).reshape(-1)
    if t.shape != (3,) or not np.isfinite(t).all():
        raise ValueError(f"graph: node {n!r}: tips_m[{side}]: expected 3 finite numbers")
    return t


def _with_tips(graph, members, pts, rad, ends, reach_m=math.inf):
    """The curve with the branch tips of its free ends added (``tips_m``).

    A tip farther than ``reach_m`` from its skeleton end is not the part's own
    extremity (a hand curled against the face owns face voxels) and is not used.
    """
    used = [False, False]
    for pos, end in ((0, ends[0]), (1, ends[-1])):
        if end[0] != "free":
            continue
        _, n, side = end
        tip = _free_tip(graph, n, side)
        if tip is None:
            continue
        near = pts[0] if pos == 0 else pts[-1]
        if np.linalg.norm(tip - near) > reach_m:
            continue
        used[pos] = True
        if np.allclose(tip, near):
            continue
        if pos == 0:
            pts, rad = np.vstack([tip, pts]), np.concatenate([[0.0], rad])
        else:
            pts, rad = np.vstack([pts, tip]), np.concatenate([rad, [0.0]])
    return pts, rad, tuple(used)


def _best(cands):
    """Mean of the lowest-rank candidates (deterministic duplicate resolution)."""
    r0 = min(r for r, _ in cands)
    return np.mean([np.asarray(v, float) for r, v in cands if r == r0], axis=0)


def _letter(label, nbrs, arm_letters) -> str:
    """a/b instance of a limb label; for HEAD_UPARM the adjacent forearm's."""
    if label.endswith(("_A", "_B")):
        return label[-1].lower()
    for side in nbrs[::-1]:  # the distal end's forearm first
        for lab in side:
            if _base(lab) == "LOWARM" and lab.endswith(("_A", "_B")):
                return lab[-1].lower()
    free = sorted({"a", "b"} - arm_letters)
    return free[0] if free else "a"


def _distal_first(spec: _Spec, ends, nbrs, pts, up, centroid) -> bool:
    """True when the curve runs distal -> proximal and must be reversed.

    An end that meets only UNLABELED spurs (finger and thumb at a hand, shorter than
    :data:`MAX_SPUR_M`) counts as free.
    """
    free = [_counts_as_free(e, nb) for e, nb in zip(ends, nbrs)]
    if spec.distal_free and free[0] != free[1]:
        return free[0]
    score = [sum(_base(b) in spec.proximal_near for b in nb)
             - sum(_base(b) in spec.distal_near for b in nb) for nb in nbrs]
    if score[0] != score[1]:
        return score[1] > score[0]
    if len(pts) > 1:
        h0, h1 = float(pts[0] @ up), float(pts[-1] @ up)
        if spec.distal_up is not None and abs(h1 - h0) > 1e-9:
            return (h0 > h1) if spec.distal_up else (h0 < h1)
        if spec.limb:
            d0 = float(np.linalg.norm(pts[0] - centroid))
            d1 = float(np.linalg.norm(pts[-1] - centroid))
            return d0 > d1
    return False
