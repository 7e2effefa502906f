"""Joint errors with sides: named sides scored by name, A/B limbs by the best assignment.

The paper's polyline joints (section 2.4) name the two instances of a limb ``_a`` and
``_b`` and leave left and right undecided; a body fit names them ``_l`` and ``_r``, the
person's own sides, as the ground truth does. Both are scored here:

* a limb whose joints are named ``_l``/``_r`` is scored **by name**, and its side is
  *right* when its joints lie nearer the ground truth of that side than of the other
  (summed distance over the joints it gives);
* ``_a``/``_b`` limbs are assigned to L/R per limb kind (arms together, legs together)
  by the assignment of least summed error: the **A/B-optimal** numbers, a lower bound
  of what a side decision would give.

:func:`score_joints` does both for one frame. The joint sets are :data:`CANONICAL_JOINTS`
(the 16 of Table 1's chains) and :data:`ALL_JOINTS` (with wrists and ankles, which a
body model estimates and Table 1 does not).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

__all__ = ["CANONICAL_JOINTS", "ALL_JOINTS", "WRISTS_ANKLES", "EXTREMITIES", "LIMB_KINDS", "LIMBS",
           "BY_NAME", "AB_OPTIMAL", "JointScores", "limb_naming", "assign_sides", "sides_right",
           "score_joints"]

#: The 16 joints every estimate mode gives, under the ground truth's names (L/R).
CANONICAL_JOINTS: tuple[str, ...] = (
    "head_top", "neck", "chest", "pelvis",
    "shoulder_l", "shoulder_r", "elbow_l", "elbow_r", "hand_l", "hand_r",
    "hip_l", "hip_r", "knee_l", "knee_r", "foot_l", "foot_r",
)
#: Joints a body model adds (Table 1 splits a limb into three segments, without them).
WRISTS_ANKLES: tuple[str, ...] = ("wrist_l", "wrist_r", "ankle_l", "ankle_r")
#: All 20 ground-truth joints (``synth.skinning.JOINT_BONES``).
ALL_JOINTS: tuple[str, ...] = CANONICAL_JOINTS + WRISTS_ANKLES
#: Extremities as Bakken & Hilton report them (GT hand = fingertip, foot = toe tip,
#: head_top = the crown).
EXTREMITIES: tuple[str, ...] = ("head_top", "hand_l", "hand_r", "foot_l", "foot_r")
#: Joint bases per limb kind; the two instances of a kind are assigned together.
LIMB_KINDS: dict[str, tuple[str, ...]] = {
    "arm": ("shoulder", "elbow", "wrist", "hand"),
    "leg": ("hip", "knee", "ankle", "foot"),
}
#: The four limbs by ground-truth side.
LIMBS: dict[str, tuple[str, ...]] = {f"{kind}_{s}": tuple(f"{b}_{s}" for b in bases)
                                     for kind, bases in LIMB_KINDS.items() for s in ("l", "r")}
_LIMB_BASES = frozenset(b for bases in LIMB_KINDS.values() for b in bases)
#: How a limb kind was scored.
BY_NAME, AB_OPTIMAL = "by name", "A/B-optimal"


@dataclass(frozen=True)
class JointScores:
    """Joint errors of one frame.

    Attributes
    ----------
    errors_mm : dict
        Ground-truth joint name -> Euclidean error, millimetres.
    assignment : dict
        Estimate joint name -> the ground-truth name it was scored against.
    naming : dict
        Limb kind (``arm``, ``leg``) -> :data:`BY_NAME` or :data:`AB_OPTIMAL`, for the
        kinds the estimate gives.
    sides_right : dict
        Limb (``arm_l`` ...) named by side -> whether its side is right
        (:func:`sides_right`); A/B limbs have no entry.
    unmatched : tuple of str
        Estimate joints with no ground-truth counterpart (not scored).
    """

    errors_mm: dict = field(default_factory=dict)
    assignment: dict = field(default_factory=dict)
    naming: dict = field(default_factory=dict)
    sides_right: dict = field(default_factory=dict)
    unmatched: tuple = ()


def _dist(a, b) -> float:
    return float(np.linalg.norm(np.asarray(a, float) - np.asarray(b, float)))


def limb_naming(estimate: Mapping, kind: str) -> str | None:
    """:data:`BY_NAME`, :data:`AB_OPTIMAL` or None (no joint of that kind).

    Raises
    ------
    ValueError
        If the kind mixes ``_a/_b`` and ``_l/_r`` names.
    """
    bases = LIMB_KINDS[kind]
    mine = sorted(n for n in estimate if n[:-2] in bases and n[-2:] in ("_a", "_b", "_l", "_r"))
    ab = [n for n in mine if n.endswith(("_a", "_b"))]
    if ab and len(ab) != len(mine):
        raise ValueError(f"joints: {kind} joints mix _a/_b and _l/_r names ({', '.join(mine)})")
    if not mine:
        return None
    return AB_OPTIMAL if ab else BY_NAME


def assign_sides(estimate: Mapping[str, Sequence[float]],
                 truth: Mapping[str, Sequence[float]]) -> dict[str, str]:
    """Map estimate joint names to ground-truth names, deciding A/B -> L/R.

    Per limb kind (:data:`LIMB_KINDS`) the two ``_a``/``_b`` instances are assigned
    jointly: of ``a->l, b->r`` and ``a->r, b->l`` the one with the smaller summed
    Euclidean error over the joints present in both wins (ties keep ``a->l``). Names
    ending in ``_l``/``_r`` and unpaired names (``head_top``, ``chest`` ...) map to
    themselves.

    Parameters
    ----------
    estimate, truth : mapping name -> (3,) metres

    Returns
    -------
    dict
        Estimate name -> GT name, for every estimate name that has a GT counterpart.

    Raises
    ------
    ValueError
        If one limb kind mixes ``_a/_b`` and ``_l/_r`` names.
    """
    out: dict[str, str] = {}
    for name in estimate:
        if not name.endswith(("_a", "_b")) and name in truth:
            out[name] = name
    for kind, bases in LIMB_KINDS.items():
        if limb_naming(estimate, kind) != AB_OPTIMAL:
            continue
        ab = [n for n in estimate if n.endswith(("_a", "_b")) and n[:-2] in bases]
        best, best_cost = None, math.inf
        for a_side, b_side in (("l", "r"), ("r", "l")):
            side = {"a": a_side, "b": b_side}
            cand = {n: f"{n[:-2]}_{side[n[-1]]}" for n in ab}
            cost = sum(_dist(estimate[n], truth[g]) for n, g in cand.items() if g in truth)
            if cost < best_cost - 1e-12:
                best, best_cost = cand, cost
        out.update({n: g for n, g in best.items() if g in truth})
    return out


def sides_right(estimate: Mapping, truth: Mapping) -> dict[str, bool]:
    """For every limb the estimate names by side: is the side right?

    A limb's side is right when its joints, summed over those present in the estimate
    and on both sides of the ground truth, lie no farther from the ground truth of
    their own side than from the other side's.

    Parameters
    ----------
    estimate, truth : mapping name -> (3,) metres

    Returns
    -------
    dict
        ``arm_l``, ``arm_r``, ``leg_l``, ``leg_r`` (those the estimate gives) -> bool.
    """
    out = {}
    for limb, names in LIMBS.items():
        own = other = 0.0
        n = 0
        for name in names:
            mirror = name[:-1] + ("r" if name.endswith("_l") else "l")
            if name in estimate and name in truth and mirror in truth:
                own += _dist(estimate[name], truth[name])
                other += _dist(estimate[name], truth[mirror])
                n += 1
        if n:
            out[limb] = own <= other
    return out


def score_joints(estimate: Mapping, truth: Mapping) -> JointScores:
    """Errors, naming and side checks of one frame's joints (module docstring).

    Parameters
    ----------
    estimate : mapping name -> (3,) metres
        RESULT.json ``joints`` of the frame (``_a``/``_b`` or ``_l``/``_r`` limbs).
    truth : mapping name -> (3,) metres
        The frame's ground-truth joints.

    Returns
    -------
    JointScores
    """
    naming = {k: m for k in LIMB_KINDS if (m := limb_naming(estimate, k)) is not None}
    assignment = assign_sides(estimate, truth)
    errors = {g: _dist(estimate[n], truth[g]) * 1000.0 for n, g in assignment.items()}
    named = {n: p for n, p in estimate.items() if n[:-2] in _LIMB_BASES and n.endswith(("_l", "_r"))}
    return JointScores(errors_mm=errors, assignment=assignment, naming=naming,
                       sides_right=sides_right(named, truth),
                       unmatched=tuple(sorted(set(estimate) - set(assignment))))
