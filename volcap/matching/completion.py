"""Limb completion: give a deleted branch that continues a limb that limb's label.

The edit path of section 2.3.2c deletes every input branch the model has no node
for, and section 2.3.2 leaves deleted branches UNLABELED. When the input has
*more* branches than the best model, a deleted branch is not always noise: a
forearm cut from its upper arm by a junction (the hand touching the thigh, a
bent elbow brushing the trunk) is deleted while the upper arm keeps the ARM
label, and the hand is then placed at the elbow. Such a branch is recognisable
without the model: it has a free end and meets exactly one labelled branch, a
limb, at that limb's far end from the body. It then carries the same limb.

When contacts cut the rest of a limb into *several* deleted branches (a shin
crossing the other leg: thigh, then two junctions, then the foot), the limb's far
junction leads through a short chain of deleted branches, touching nothing
labelled, to a free end. :func:`complete_limbs` then gives the chain the limb's
label too, nearest chains first, each branch to one limb only.
"""

from __future__ import annotations

from collections.abc import Mapping

import networkx as nx

from volcap.joints.curves import branch_length_m
from volcap.joints.fit import MAX_SPUR_M
from volcap.labels import label_base

__all__ = ["LIMB_BASES", "MIN_CONTINUATION_M", "MAX_CHAIN_M", "complete_limbs"]

#: Labels (without the A/B instance) a deleted branch can continue.
LIMB_BASES = frozenset({"ARM", "LOWARM", "LEG"})

#: Shorter deleted branches stay UNLABELED: a spur the pruning kept (metres;
#: a 2 cm hand is ~8 cm long, a whisker 1-3 voxels). The joint fit calls the
#: same branches spurs (:data:`volcap.joints.fit.MAX_SPUR_M`).
MIN_CONTINUATION_M = MAX_SPUR_M

#: Longest chain of deleted branches (metres along the skeleton, at most
#: ``max_chain`` branches) that continues a limb: the rest of a limb below its
#: middle joint, with a third for detours and larger bodies. MakeHuman rig: knee to
#: toe tip 0.58 m, elbow to fingertip 0.40 m (``volcap.joints.table.PRIOR_SOURCE``).
MAX_CHAIN_M = {"LEG": 0.8, "ARM": 0.55, "LOWARM": 0.55}


def complete_limbs(graph: nx.Graph, labels: Mapping, *,
                   min_length_m: float = MIN_CONTINUATION_M, max_chain: int = 3) -> dict:
    """Labels with deleted limb continuations relabelled (see the module docstring).

    Parameters
    ----------
    graph : networkx.Graph
        Skeleton graph (``volcap.matching.graph``): nodes carry ``end_junctions`` (junction
        id, or -1 for a free end) and ``points_m``.
    labels : mapping node -> label
        From :func:`volcap.matching.edit_distance.label_branches`.
    min_length_m : float
        Shortest branch (metres along its skeleton) that is relabelled; for a
        chain, its last (free-ended) branch.
    max_chain : int
        Most deleted branches in a chain (see the module docstring); 1 turns
        chains off.

    Returns
    -------
    dict node -> label
        A copy of ``labels``; an UNLABELED branch with one free end and one
        junction end takes the label of the single labelled branch at that
        junction when that branch is a limb (:data:`LIMB_BASES`) whose other end
        is not free (so the junction is the limb's distal end) and no other
        labelled branch meets there. Of several such branches at one junction only
        the longest is relabelled. Then a limb label with no free end yet, whose
        branch ends at a junction touching no other labelled branch, takes the
        shortest chain of 2 to ``max_chain`` UNLABELED branches from there to a
        free end that passes no junction touching a labelled branch and is at
        most :data:`MAX_CHAIN_M` long; chains are given out nearest first, each
        branch once.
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
    if max_chain >= 2:
        _complete_chains(graph, out, at_junction, min_length_m, max_chain)
    return out


def _complete_chains(graph, out: dict, at_junction: dict, min_length_m: float,
                     max_chain: int) -> None:
    """Second rule of :func:`complete_limbs`, applied to ``out`` in place."""
    def ends(n):
        return [int(j) for j in graph.nodes[n].get("end_junctions", ())]

    def labelled(m):
        return out.get(m, "UNLABELED") != "UNLABELED"

    has_free = {out[n] for n in graph.nodes if labelled(n) and -1 in ends(n)}
    offers = []  # (chain length, limb label, chain branches)
    for n in graph.nodes:
        lab = out.get(n, "UNLABELED")
        base = label_base(lab)
        if base not in MAX_CHAIN_M or lab in has_free or len(ends(n)) != 2 or -1 in ends(n):
            continue
        far = [j for j in ends(n)
               if not any(labelled(m) for m in at_junction.get(j, ()) if m != n)]
        if len(far) != 1 or len(set(ends(n))) != 2:
            continue
        # depth-first over UNLABELED branches from the far junction
        stack = [(far[0], (), 0.0)]
        while stack:
            j, chain, length = stack.pop()
            for m in at_junction.get(j, ()):
                if labelled(m) or m in chain or len(set(ends(m))) != 2:
                    continue
                e = ends(m)
                nxt = e[1] if e[0] == j else e[0]
                total = length + branch_length_m(graph, m)
                if total > MAX_CHAIN_M[base]:
                    continue
                if nxt == -1:
                    if len(chain) >= 1 and branch_length_m(graph, m) >= min_length_m:
                        offers.append((total, lab, chain + (m,)))
                elif len(chain) + 1 < max_chain and not any(
                        labelled(x) for x in at_junction.get(nxt, ())):
                    stack.append((nxt, chain + (m,), total))
    done, used = set(), set()
    for total, lab, chain in sorted(offers, key=lambda o: (o[0], o[1], [str(c) for c in o[2]])):
        if lab in done or used.intersection(chain):
            continue
        for m in chain:
            out[m] = lab
        done.add(lab)
        used.update(chain)
