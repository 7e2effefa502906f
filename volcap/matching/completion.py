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

Both rules are our extension, each a function of its own
(:func:`single_continuations`, :func:`chain_continuations`); their thresholds are
in :class:`volcap.joints.params.JointFitParams` (``max_spur_m``, ``max_chain_m``,
``max_chain_branches``), the record the joint fit reads.
"""

from __future__ import annotations

from collections.abc import Mapping

import networkx as nx

from volcap.joints.curves import branch_length_m
from volcap.joints.params import JointFitParams
from volcap.labels import label_base
from volcap.matching.graph import junction_index

__all__ = ["LIMB_BASES", "single_continuations", "chain_continuations", "complete_limbs"]

#: Labels (without the A/B instance) a deleted branch can continue.
LIMB_BASES = frozenset({"ARM", "LOWARM", "LEG"})


def _ends(graph, n) -> list:
    return [int(j) for j in graph.nodes[n].get("end_junctions", ())]


def _labelled(labels: Mapping, n) -> bool:
    return labels.get(n, "UNLABELED") != "UNLABELED"


def single_continuations(graph: nx.Graph, labels: Mapping, junctions: Mapping,
                         params: JointFitParams) -> dict:
    """First rule: one deleted branch continuing a limb (our extension).

    Parameters
    ----------
    graph : networkx.Graph
        Skeleton graph: nodes carry ``end_junctions`` and ``points_m``.
    labels : mapping node -> label
    junctions : mapping
        :func:`volcap.matching.graph.junction_index` of ``graph``.
    params : JointFitParams
        ``max_spur_m``: shorter branches are spurs and are not relabelled.

    Returns
    -------
    dict node -> label
        Only the relabelled branches: an UNLABELED branch with one free end and one
        junction end takes the label of the single labelled branch at that junction
        when that branch is a limb (:data:`LIMB_BASES`) whose other end is not free
        (so the junction is the limb's distal end; a branch off a limb that already
        has its free end is a side branch). Of several such branches at one junction
        only the longest is relabelled.
    """
    best: dict[int, tuple[float, object, str]] = {}  # junction -> (length, branch, limb label)
    for n in graph.nodes:
        if _labelled(labels, n):
            continue
        ends = _ends(graph, n)
        if len(ends) != 2 or sorted(ends)[0] != -1 or max(ends) < 0:
            continue  # needs exactly one free end and one junction end
        j = max(ends)
        named = [m for m in junctions.get(j, ()) if m != n and _labelled(labels, m)]
        if len(named) != 1 or label_base(labels[named[0]]) not in LIMB_BASES:
            continue
        if -1 in _ends(graph, named[0]):
            continue  # the limb already has its free end: n is a branch off its side
        length = branch_length_m(graph, n)
        if length >= params.max_spur_m and length > best.get(j, (-1.0,))[0]:
            best[j] = (length, n, labels[named[0]])
    return {n: limb_label for _, n, limb_label in best.values()}


def chain_continuations(graph: nx.Graph, labels: Mapping, junctions: Mapping,
                        params: JointFitParams, max_chain: int) -> dict:
    """Second rule: a chain of deleted branches continuing a limb (our extension).

    A limb label with no free end yet, whose branch ends at a junction touching no
    other labelled branch, takes the shortest chain of 2 to ``max_chain`` UNLABELED
    branches from there to a free end that passes no junction touching a labelled
    branch, is at most the limb's :meth:`JointFitParams.max_chain` long, and whose
    last (free-ended) branch is no spur (``max_spur_m``). Chains are given out
    nearest first, each branch once, each limb one chain. Rings are never part of
    a chain.

    Returns
    -------
    dict node -> label
        Only the relabelled branches.
    """
    has_free = {labels[n] for n in graph.nodes if _labelled(labels, n) and -1 in _ends(graph, n)}
    offers = []  # (chain length, limb label, chain branches)
    for n in graph.nodes:
        lab = labels.get(n, "UNLABELED")
        limit = params.max_chain(label_base(lab))
        ends = _ends(graph, n)
        if limit is None or lab in has_free or len(ends) != 2 or -1 in ends:
            continue
        far = [j for j in ends
               if not any(_labelled(labels, m) for m in junctions.get(j, ()) if m != n)]
        if len(far) != 1 or len(set(ends)) != 2:
            continue
        # depth-first over UNLABELED branches from the far junction
        stack = [(far[0], (), 0.0)]
        while stack:
            j, chain, length = stack.pop()
            for m in junctions.get(j, ()):
                if _labelled(labels, m) or m in chain or len(set(_ends(graph, m))) != 2:
                    continue
                e = _ends(graph, m)
                nxt = e[1] if e[0] == j else e[0]
                total = length + branch_length_m(graph, m)
                if total > limit:
                    continue
                if nxt == -1:
                    if len(chain) >= 1 and branch_length_m(graph, m) >= params.max_spur_m:
                        offers.append((total, lab, chain + (m,)))
                elif len(chain) + 1 < max_chain and not any(
                        _labelled(labels, x) for x in junctions.get(nxt, ())):
                    stack.append((nxt, chain + (m,), total))
    out: dict = {}
    done, used = set(), set()
    for total, lab, chain in sorted(offers, key=lambda o: (o[0], o[1], [str(c) for c in o[2]])):
        if lab in done or used.intersection(chain):
            continue
        for m in chain:
            out[m] = lab
        done.add(lab)
        used.update(chain)
    return out


def complete_limbs(graph: nx.Graph, labels: Mapping, *, params: JointFitParams | None = None,
                   max_chain: int | None = None) -> dict:
    """Labels with deleted limb continuations relabelled (see the module docstring).

    Parameters
    ----------
    graph : networkx.Graph
        Skeleton graph (``volcap.matching.graph``): nodes carry ``end_junctions`` (junction
        id, or -1 for a free end) and ``points_m``.
    labels : mapping node -> label
        From :func:`volcap.matching.edit_distance.label_branches`.
    params : JointFitParams, optional
        Thresholds; None = the defaults.
    max_chain : int, optional
        Most deleted branches in a chain; None =
        :attr:`JointFitParams.max_chain_branches`; 1 turns chains off.

    Returns
    -------
    dict node -> label
        A copy of ``labels`` with :func:`single_continuations` applied, then
        :func:`chain_continuations` on the result.
    """
    params = params or JointFitParams()
    if max_chain is None:
        max_chain = params.max_chain_branches
    junctions = junction_index(graph)
    out = dict(labels)
    out.update(single_continuations(graph, labels, junctions, params))
    if max_chain >= 2:
        out.update(chain_continuations(graph, out, junctions, params, max_chain))
    return out
