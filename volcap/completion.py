"""Limb completion: give a deleted branch that continues a limb that limb's label.

The edit path of section 2.3.2c deletes every input branch the model has no node
for, and section 2.3.2 leaves deleted branches UNLABELED. When the input has
*more* branches than the best model, a deleted branch is not always noise: a
forearm cut from its upper arm by a junction (the hand touching the thigh, a
bent elbow brushing the trunk) is deleted while the upper arm keeps the ARM
label, and the hand is then placed at the elbow. Such a branch is recognisable
without the model: it has a free end and meets exactly one labelled branch, a
limb, at that limb's far end from the body. It then carries the same limb.
"""

from __future__ import annotations

from collections.abc import Mapping

import networkx as nx

from .joints import MAX_SPUR_M, branch_length_m
from .labels import label_base

__all__ = ["LIMB_BASES", "MIN_CONTINUATION_M", "complete_limbs"]

#: Labels (without the A/B instance) a deleted branch can continue.
LIMB_BASES = frozenset({"ARM", "LOWARM", "LEG"})

#: Shorter deleted branches stay UNLABELED: a spur the pruning kept (metres;
#: a 2 cm hand is ~8 cm long, a whisker 1-3 voxels). The joint fit calls the
#: same branches spurs (:data:`volcap.joints.MAX_SPUR_M`).
MIN_CONTINUATION_M = MAX_SPUR_M


def complete_limbs(graph: nx.Graph, labels: Mapping, *,
                   min_length_m: float = MIN_CONTINUATION_M) -> dict:
    """Labels with deleted limb continuations relabelled (see the module docstring).

    Parameters
    ----------
    graph : networkx.Graph
        Skeleton graph (``volcap.graph``): nodes carry ``end_junctions`` (junction
        id, or -1 for a free end) and ``points_m``.
    labels : mapping node -> label
        From :func:`volcap.matching.label_branches`.
    min_length_m : float
        Shortest branch (metres along its skeleton) that is relabelled.

    Returns
    -------
    dict node -> label
        A copy of ``labels``; an UNLABELED branch with one free end and one
        junction end takes the label of the single labelled branch at that
        junction when that branch is a limb (:data:`LIMB_BASES`) whose other end
        is not free (so the junction is the limb's distal end) and no other
        labelled branch meets there. Of several such branches at one junction only
        the longest is relabelled.
    """
    out = dict(labels)
    at_junction: dict[int, list] = {}
    for n, d in graph.nodes(data=True):
        for j in d.get("end_junctions", ()):
            if int(j) >= 0:
                at_junction.setdefault(int(j), []).append(n)
    best: dict[int, tuple[float, object, str]] = {}  # junction -> (length, branch, limb label)
    for n, d in graph.nodes(data=True):
        if labels.get(n, "UNLABELED") != "UNLABELED":
            continue
        ends = [int(j) for j in d.get("end_junctions", ())]
        if len(ends) != 2 or sorted(ends)[0] != -1 or max(ends) < 0:
            continue  # needs exactly one free end and one junction end
        j = max(ends)
        named = [m for m in at_junction.get(j, ()) if m != n
                 and labels.get(m, "UNLABELED") != "UNLABELED"]
        if len(named) != 1 or label_base(labels[named[0]]) not in LIMB_BASES:
            continue
        limb_ends = [int(x) for x in graph.nodes[named[0]].get("end_junctions", ())]
        if -1 in limb_ends:
            continue  # the limb already has its free end: n is a branch off its side
        length = branch_length_m(graph, n)
        if length >= min_length_m and length > best.get(j, (-1.0,))[0]:
            best[j] = (length, n, labels[named[0]])
    for _, n, limb_label in best.values():
        out[n] = limb_label
    return out
