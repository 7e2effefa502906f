"""Joint positions and angles from a labelled skeleton graph (paper section 2.4, Fig. 8).

The branches that carry the same part label are joined into one curve; each
curve is approximated by a polyline with as many segments as the label's joint
count (Table 1). The polyline's vertices become named joints; the angles between
consecutive segments are the joint angles. :func:`fit_joints` is a sequence of
named steps over one :class:`volcap.joints.steps.LabelCurve` per label instance:

1. join the label's branches (:func:`volcap.joints.steps.label_curves`);
2. the curve rules of :mod:`volcap.joints.steps` (reading, opened loops,
   orientation, cut at the top, shared extremities, tips; our extensions);
3. fit the polyline (:func:`fit_chain`: the paper's polyline approximation in its
   prior-regularised form, :func:`volcap.joints.polyline.fit_polyline`) and put free
   ends on the surface (:func:`extend_free_ends`);
4. name the vertices (:data:`volcap.joints.table.LABEL_POINTS`, docs/joints.md) and
   resolve joints named by several labels (:func:`collect_joints`).

``head_top`` is the top of the head's volume, which is what the ground truth
means by it (the crown of the skin; docs/joints.md).

Every tuned number comes from one :class:`volcap.joints.params.JointFitParams`.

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

from collections.abc import Mapping
from dataclasses import dataclass, field, replace

import networkx as nx
import numpy as np

from volcap.joints.curves import densify
from volcap.joints.params import JointFitParams
from volcap.joints.polyline import extend_end, fit_polyline, interior_angles
from volcap.joints.steps import (
    APEX,
    CURVE_STEPS,
    FitContext,
    LabelCurve,
    add_tips,
    counts_as_free,
    end_neighbours,
    fit_context,
    label_curves,
    limb_letter,
)

__all__ = ["Joints", "ChainFit", "InstanceFit", "fit_chain", "extend_free_ends", "name_vertices",
           "collect_joints", "best_candidate", "fit_joints"]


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
    junction_ends : frozenset of str
        The joints named at an end of their curve that is not free (it meets other
        labelled branches): a hand there is where the arm touches something (the
        body, the head: a loop), and that end may be the shoulder's as well as the
        hand's. Hands in the middle of an ARM_C loop are not at an end.
    """

    positions: dict
    angles: dict
    polylines: dict
    point_names: dict
    curves: dict
    radii: dict = field(default_factory=dict)
    junction_ends: frozenset = frozenset()


@dataclass(frozen=True, eq=False)
class ChainFit:
    """The fitted chain of one curve, hidden vertices included.

    Attributes
    ----------
    points, radius : ndarray (m, 3), (m,)
        The curve, densified to at least one point per vertex.
    vertices : ndarray (k + 1, 3)
        The chain's vertices (``k`` = named segments + hidden vertices).
    """

    points: np.ndarray
    radius: np.ndarray
    vertices: np.ndarray


@dataclass(frozen=True, eq=False)
class InstanceFit:
    """One label instance's named polyline.

    Attributes
    ----------
    name : str
        Label instance (``"ARM_A"``, ``"ARM_A#2"``).
    polyline : ndarray (p, 3)
        Named vertices, proximal end first.
    names : tuple of tuple of str
        Joint name(s) of every vertex.
    ranks : tuple of int
        Rank of every vertex (:data:`volcap.joints.table.LABEL_POINTS`).
    angles : ndarray (p - 2,)
        Interior angle at every inner vertex, degrees.
    curve, radius : ndarray
        The curve the polyline was fitted to and its skeleton radii.
    free : tuple of bool
        Whether the first and the last vertex are at a free end of the curve
        (:func:`volcap.joints.steps.counts_as_free`).
    """

    name: str
    polyline: np.ndarray
    names: tuple
    ranks: tuple
    angles: np.ndarray
    curve: np.ndarray
    radius: np.ndarray
    free: tuple = (False, False)


def fit_chain(c: LabelCurve, ctx: FitContext) -> ChainFit:
    """The label's polyline through the curve, hidden vertices included (paper 2.4).

    The curve is densified to one point per vertex at least, and
    :func:`volcap.joints.polyline.fit_polyline` chooses the vertices with the
    reading's prior fractions (:meth:`JointFitParams.prior`), deviation scale
    :attr:`JointFitParams.deviation_scale_voxels` x pitch, and prior standard
    deviation :attr:`JointFitParams.prior_sd`, tighter by
    :attr:`JointFitParams.hidden_sd_factor` at hidden vertices so they cannot steal
    a named corner. A one-point curve puts every vertex there.
    """
    spec, params = c.spec, ctx.params
    pitch = float(ctx.graph.graph.get("pitch", 0.02))
    n_fit = len(spec.points) - 1 + len(spec.hidden)
    dpts, drad = densify(c.points, c.radius, n_fit + 1)
    sds = [params.prior_sd * params.hidden_sd_factor if i in spec.hidden else params.prior_sd
           for i in range(n_fit + 1)]
    idx = fit_polyline(dpts, n_fit, params.prior(c.reading),
                       scale_m=params.deviation_scale_voxels * pitch, prior_sd=sds)
    vertices = dpts[idx]
    if len(vertices) < n_fit + 1:
        vertices = np.repeat(vertices[:1], n_fit + 1, axis=0)
    return ChainFit(dpts, drad, vertices)


def extend_free_ends(chain: ChainFit, c: LabelCurve, ctx: FitContext) -> ChainFit:
    """Free end vertices moved onto the surface, where no tip was appended (paper 2.4).

    Thinning stops about one local radius short of the surface: a free end is moved
    out by its radius along the curve (:func:`volcap.joints.polyline.extend_end`).
    A curve cut at its apex (:data:`volcap.joints.steps.APEX`) ends at the top
    (bottom) of that ball instead.
    """
    dpts, drad, up = chain.points, chain.radius, ctx.up
    back = ctx.params.end_direction_steps
    v = chain.vertices.copy()
    if c.ends[-1] == APEX:
        v[-1] = dpts[-1] + drad[-1] * (up if c.spec.distal_up else -up)
    elif c.ends[-1][0] == "free" and not c.tip_used[1] and len(dpts) > 1:
        v[-1] = extend_end(dpts, drad[-1], n_back=back)
    if c.ends[0][0] == "free" and not c.tip_used[0] and len(dpts) > 1:
        v[0] = extend_end(dpts[::-1], drad[0], n_back=back)
    return replace(chain, vertices=v)


def name_vertices(chain: ChainFit, c: LabelCurve, ctx: FitContext) -> InstanceFit:
    """The chain without its hidden vertices, named after Table 1 (paper 2.4).

    ``{x}`` in a name is the limb's a/b (:func:`volcap.joints.steps.limb_letter`).
    """
    spec = c.spec
    letter = limb_letter(c, ctx)
    poly = chain.vertices
    if spec.hidden:
        poly = poly[[i for i in range(len(poly)) if i not in spec.hidden]]
    names = tuple(tuple(s.format(x=letter) for s in ns) for ns, _ in spec.points)
    free = tuple(bool(counts_as_free(e, nb)) for e, nb in zip(c.ends, end_neighbours(c, ctx)))
    return InstanceFit(c.name, poly, names, tuple(r for _, r in spec.points),
                       interior_angles(poly), c.points, c.radius, free)


def best_candidate(cands):
    """Mean of the lowest-rank ``(rank, value)`` candidates (deterministic duplicate resolution)."""
    r0 = min(r for r, _ in cands)
    best = [v for r, v in cands if r == r0]
    if len(best) == 1:  # most joints: the mean of one value is that value, copied
        return np.array(best[0], float)
    return np.mean([np.asarray(v, float) for v in best], axis=0)


def _lowest_rank_any(cands) -> bool:
    """Whether some lowest-rank ``(rank, flag)`` candidate has its flag set (the
    candidates :func:`best_candidate` would keep)."""
    r0 = min(r for r, _ in cands)
    return any(flag for r, flag in cands if r == r0)


def collect_joints(fits) -> Joints:
    """Joints of all instances; a joint named by several keeps the lowest rank's mean.

    An angle belongs to an inner vertex only (none at curve ends). A joint is at a
    junction end when the instance whose position it keeps names it at one.
    """
    cand_pos: dict[str, list] = {}
    cand_ang: dict[str, list] = {}
    at_end: dict[str, list] = {}
    for f in fits:
        last = len(f.polyline) - 1
        for i, (ns, r) in enumerate(zip(f.names, f.ranks)):
            for jn in ns:
                cand_pos.setdefault(jn, []).append((r, f.polyline[i]))
                at_end.setdefault(jn, []).append((r, (i == 0 and not f.free[0])
                                                  or (i == last and not f.free[1])))
                if 0 < i < last:
                    cand_ang.setdefault(jn, []).append((r, f.angles[i - 1]))
    junction = frozenset(k for k, v in at_end.items() if _lowest_rank_any(v))
    return Joints({k: best_candidate(v) for k, v in sorted(cand_pos.items())},
                  {k: float(best_candidate(v)) for k, v in sorted(cand_ang.items())},
                  {f.name: f.polyline for f in fits},
                  {f.name: tuple("+".join(ns) for ns in f.names) for f in fits},
                  {f.name: f.curve for f in fits}, {f.name: f.radius for f in fits}, junction)


def fit_joints(graph: nx.Graph, labels: Mapping, *, extend_to_surface: bool = True,
               up=(0.0, 0.0, 1.0),
               params: JointFitParams | None = None) -> Joints:
    """Named joints, angles and fitted polylines of a labelled skeleton (paper 2.4).

    Parameters
    ----------
    graph : networkx.Graph
        Skeleton graph (``volcap.matching.graph.skeleton_graph``): nodes carry
        ``points_m``, ``radius_m``, ``end_junctions``, optionally ``tips_m``.
    labels : mapping node -> str
        Table 1 label of every branch (``label_branches``); UNLABELED and
        missing branches are ignored.
    extend_to_surface : bool
        Put every free end joint on the surface: the branch tip (``tips_m``) when
        there is one within reach, else the end moved outward along its branch by
        the local radius (the distance transform).
    up : array_like (3,)
        World up direction, only used when the graph cannot orient a curve.
    params : JointFitParams, optional
        Tuned numbers; None = the defaults.

    Returns
    -------
    Joints
    """
    params = params or JointFitParams()
    ctx = fit_context(graph, labels, up=up, params=params)
    fits = []
    for c in label_curves(ctx):
        for step in CURVE_STEPS:
            c = step(c, ctx)
        if extend_to_surface:
            c = add_tips(c, ctx)
        chain = fit_chain(c, ctx)
        if extend_to_surface:
            chain = extend_free_ends(chain, c, ctx)
        fits.append(name_vertices(chain, c, ctx))
    return collect_joints(fits)
