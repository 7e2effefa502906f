"""Body-part labels of the MGDB (paper Table 1) and the ground-truth body parts.

Table 1 gives, for every label a model-graph node can carry, the number of
joints (polyline segments) that part is split into in section 2.4. Section 3.2
gives the display colours. ``PARTS`` are the fine ground-truth parts of the
synthetic body; every label *covers* a set of parts (composite labels such as
``BODY_ARM`` cover several), which is what automatic labelling and evaluation use.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

__all__ = ["PARTS", "Label", "LABELS", "LABEL_NAMES", "label", "label_color",
           "covered_parts", "label_for_parts", "label_side",
           "label_base", "topology_signature", "canonical_topology"]

#: Fine ground-truth parts (person's own left/right), as written by ``synth``.
PARTS: tuple[str, ...] = (
    "head", "torso",
    "upper_arm_l", "upper_arm_r", "lower_arm_l", "lower_arm_r", "hand_l", "hand_r",
    "upper_leg_l", "upper_leg_r", "lower_leg_l", "lower_leg_r", "foot_l", "foot_r",
)

_ARM_L = frozenset({"upper_arm_l", "lower_arm_l", "hand_l"})
_ARM_R = frozenset({"upper_arm_r", "lower_arm_r", "hand_r"})
_LEG_L = frozenset({"upper_leg_l", "lower_leg_l", "foot_l"})
_LEG_R = frozenset({"upper_leg_r", "lower_leg_r", "foot_r"})
_UPARMS = frozenset({"upper_arm_l", "upper_arm_r"})
_ALL = frozenset(PARTS)

# Display colours of section 3.2 (RGB 0-255): head blue, body red, arms cyan, legs
# green, body with upper arm or arm purple, head+body+arms grey, whole body grey,
# junctions and unlabelled white.
_BLUE, _RED, _CYAN, _GREEN = (40, 80, 255), (230, 40, 40), (0, 220, 230), (40, 200, 60)
_PURPLE, _GREY, _WHITE = (170, 60, 210), (150, 150, 150), (255, 255, 255)


@dataclass(frozen=True)
class Label:
    """One row of Table 1.

    Attributes
    ----------
    name : str
        Label as written in MGDB files (Table 1, with ``_`` for spaces).
    n_joints : int
        Number of polyline segments the part is split into (section 2.4).
    covers : frozenset of str
        Ground-truth parts the label stands for. A/B limb instances cover either
        side; ``covers`` lists both and ``limbs`` says how many instances.
    color : tuple of int
        Display colour (section 3.2), RGB 0-255.
    """

    name: str
    n_joints: int
    covers: frozenset
    color: tuple
    limbs: int = 0


def _L(name, n, covers, color, limbs=0):
    return Label(name, n, frozenset(covers), color, limbs)


LABELS: dict[str, Label] = {lab.name: lab for lab in (
    _L("FULL", 4, _ALL, _GREY),
    _L("HEAD", 2, {"head"}, _BLUE),
    _L("BODY", 1, {"torso"}, _RED),
    _L("LOWBODY", 1, {"torso"}, _RED),
    _L("ARM_A", 3, _ARM_L | _ARM_R, _CYAN, 1),
    _L("ARM_B", 3, _ARM_L | _ARM_R, _CYAN, 1),
    _L("LOWARM_A", 1, {"lower_arm_l", "hand_l", "lower_arm_r", "hand_r"}, _CYAN, 1),
    _L("LOWARM_B", 1, {"lower_arm_l", "hand_l", "lower_arm_r", "hand_r"}, _CYAN, 1),
    _L("LEG_A", 3, _LEG_L | _LEG_R, _GREEN, 1),
    _L("LEG_B", 3, _LEG_L | _LEG_R, _GREEN, 1),
    _L("HEAD_BODY_ARMS", 2, {"head", "torso"} | _ARM_L | _ARM_R, _GREY),
    _L("HEAD_UPARM", 3, {"head"} | _UPARMS, _PURPLE, 1),
    _L("HEAD_UPARMS_BODY", 2, {"head", "torso"} | _UPARMS, _PURPLE),
    _L("HEAD_BODY_UPARMS", 2, {"head", "torso"} | _UPARMS, _PURPLE),
    _L("BODY_ARM", 1, {"torso"} | _ARM_L | _ARM_R, _PURPLE, 1),
    _L("BODY_UPARM", 1, {"torso"} | _UPARMS, _PURPLE, 1),
    _L("BODY_LEGS", 3, {"torso"} | _LEG_L | _LEG_R, _RED),
    _L("ARM_C", 6, _ARM_L | _ARM_R, _CYAN),
    _L("UNLABELED", 1, frozenset(), _WHITE),
)}

LABEL_NAMES: tuple[str, ...] = tuple(LABELS)
JUNCTION_COLOR = _WHITE


def label(name: str) -> Label:
    """Look up a Table 1 label; raises ``KeyError`` naming the valid labels."""
    try:
        return LABELS[name]
    except KeyError:
        raise KeyError(f"unknown label {name!r} (valid: {', '.join(LABEL_NAMES)})") from None


def label_color(name: str) -> tuple:
    return LABELS[name].color if name in LABELS else _WHITE


#: Parts that a branch carries only if its skeleton path runs through them: the
#: trunk and the head are where limbs start, so every limb branch owns some of their
#: volume near its junction, and a loop of clasped arms in front of the belly owns a
#: lot of it without the body being part of that branch.
AXIAL_PARTS = frozenset({"torso", "head"})


def covered_parts(counts: Mapping[str, float], totals: Mapping[str, float], *,
                  min_coverage: float = 0.2, min_branch_share: float = 0.01,
                  branch_share: float = 1.0, path_share: Mapping[str, float] | None = None,
                  min_path_share: float = 0.25, axial_coverage: float = 0.5) -> set[str]:
    """Ground-truth parts a branch stands for (section 2.3.2b, automatic labelling).

    A part is covered when the branch owns at least ``min_coverage`` of that part's
    voxels. Judging by the part's coverage rather than by the branch's composition
    matters: an arm branch starts at a junction inside the chest and owns the
    shoulder girdle, often half of its own voxels, yet only ~12 % of the torso.
    A branch covering no part that way (a short trunk segment between two
    junctions) stands for its dominant part. Whiskers, branches with less than
    ``min_branch_share`` of the whole volume, cover nothing (UNLABELED).

    Parameters
    ----------
    counts : mapping part -> voxels (or m^3) of that part owned by the branch
    totals : mapping part -> voxels (or m^3) of that part in the whole volume
    branch_share : float
        The branch's share of the whole volume.
    path_share : mapping part -> float, optional
        Share of the branch's skeleton points lying in each part. When given, an
        axial part (:data:`AXIAL_PARTS`) covered less than ``axial_coverage`` counts
        only if at least ``min_path_share`` of the path runs through it (a branch
        owning most of the trunk, as in the FULL pose, carries it whatever its path).
    """
    own = sum(max(v, 0.0) for v in counts.values())
    if own <= 0 or branch_share < min_branch_share:
        return set()
    present = {p for p, v in counts.items()
               if v > 0 and totals.get(p, 0) > 0 and v / totals[p] >= min_coverage}
    if path_share is not None:
        present = {p for p in present
                   if p not in AXIAL_PARTS or counts[p] / totals[p] >= axial_coverage
                   or path_share.get(p, 0.0) >= min_path_share}
    if not present:
        present = {max(counts, key=counts.get)}
    return present


def label_for_parts(present: Iterable[str], *, head_share: float = 0.0,
                    torso_share: float = 0.0) -> str:
    """Table 1 label of a branch covering the ground-truth parts ``present``.

    Composite labels follow section 3.2's reading of Table 1: a branch that
    carries the trunk and one arm is BODY_ARM, the trunk and both legs BODY_LEGS,
    both arms joined through the hands ARM_C, everything FULL. Limb labels are
    returned as the ``_A`` instance; the caller assigns A/B.

    Examples
    --------
    >>> label_for_parts({"torso", "upper_arm_l", "lower_arm_l"})
    'BODY_ARM'
    >>> label_for_parts({"upper_leg_r", "lower_leg_r", "foot_r"})
    'LEG_A'
    >>> label_for_parts(set())
    'UNLABELED'
    """
    p = set(present)
    if not p:
        return "UNLABELED"
    head, torso = "head" in p, "torso" in p
    # A hand or a foot alone does not make a limb of a branch: ownership leaks a
    # touching hand's few voxels into whatever branch passes by.
    n_arms = sum(bool(p & {f"upper_arm_{s}", f"lower_arm_{s}"}) for s in "lr")
    n_legs = sum(bool(p & {f"upper_leg_{s}", f"lower_leg_{s}"}) for s in "lr")
    lower_arm = any(q.startswith("lower_arm") for q in p)
    if head and torso and n_legs:
        return "FULL"
    if n_legs == 2 or (torso and n_legs):
        return "BODY_LEGS"
    if n_legs == 1:
        return "LEG_A"
    if torso and n_arms == 2:
        return "HEAD_BODY_ARMS" if lower_arm else "HEAD_BODY_UPARMS"
    if head and torso and n_arms == 1:
        return "HEAD_BODY_ARMS" if lower_arm else "HEAD_UPARMS_BODY"
    if head and n_arms:
        return "HEAD_UPARM"
    if torso and n_arms == 1:
        return "BODY_ARM" if lower_arm else "BODY_UPARM"
    if head and torso:
        return "HEAD" if head_share >= torso_share else "BODY"
    if head:
        return "HEAD"
    if torso:
        return "BODY"
    if n_arms == 2:
        return "ARM_C"
    if any(q.startswith("upper_arm") for q in p):
        return "ARM_A"
    if any(q.startswith(("lower_arm", "hand")) for q in p):
        return "LOWARM_A"
    if any(q.startswith("foot") for q in p):
        return "LEG_A"  # a foot cut off at the ankle by a junction
    return "UNLABELED"


def label_base(name: str) -> str:
    """A Table 1 label without its limb instance: ``"ARM_A"`` -> ``"ARM"``."""
    return name[:-2] if name.endswith(("_A", "_B")) else name


def label_side(parts: Iterable[str]) -> str | None:
    """``"l"``/``"r"`` when the limb parts in ``parts`` are all on one side, else None."""
    sides = {q[-1] for q in parts if q.endswith(("_l", "_r"))}
    return sides.pop() if len(sides) == 1 else None


def topology_signature(labels: Iterable[str], cycle_rank: int) -> str:
    """Canonical topology class name of a labelled graph.

    A topology class (section 3.1: "13 topologies") says which body parts are
    merged into which branches and how many loops the skeleton has, not into how
    many pieces spurious junctions happen to cut a part. So the signature lists
    each label present once, limb labels with the number of distinct instances
    (A, B), and the number of independent loops, e.g. ``"ARM*2+BODY+HEAD+LEG*2/c0"``.
    UNLABELED branches (whiskers) do not count, and LOWBODY counts as BODY: it is
    the trunk below a second junction on it (two arms leaving the chest at different
    heights), the trunk cut into two pieces, not another merge of parts. A loop
    closed on the trunk still shows in the loop count.

    Examples
    --------
    Standing apart (Fig. 5a), and with the hands joined (one loop, an arm label
    spanning both arms):

    >>> topology_signature(["HEAD", "BODY", "ARM_A", "ARM_B", "LEG_A", "LEG_B"], 0)
    'ARM*2+BODY+HEAD+LEG*2/c0'
    >>> topology_signature(["HEAD", "BODY", "ARM_C", "LEG_A", "LEG_B", "UNLABELED"], 1)
    'ARM_C+BODY+HEAD+LEG*2/c1'
    """
    trunk: set[str] = set()
    limbs: dict[str, set[str]] = {}
    for name in labels:
        if name == "UNLABELED":
            continue
        if name == "LOWBODY":
            name = "BODY"
        if name.endswith(("_A", "_B")):
            limbs.setdefault(name[:-2], set()).add(name[-1])
        else:
            trunk.add(name)
    items = [(k, 1) for k in trunk] + [(k, len(v)) for k, v in limbs.items()]
    body = "+".join(f"{k}*{v}" if v > 1 else k for k, v in sorted(items))
    return f"{body or 'EMPTY'}/c{int(cycle_rank)}"


def canonical_topology(name: str | None) -> str | None:
    """A topology class name rewritten by :func:`topology_signature`'s current rules.

    Class names stored in older databases or captures (``"BODY+LOWBODY/c0"``)
    compare equal to today's (``"BODY/c0"``). Names that are not signatures (a
    pose's declared topology such as ``"free"``) are returned unchanged.
    """
    if not name or "/c" not in name:
        return name
    body, _, cyc = name.rpartition("/c")
    if not cyc.isdigit():
        return name
    labels: list[str] = []
    for item in body.split("+"):
        base, _, n = item.partition("*")
        if not n:
            labels.append(base)
        elif n.isdigit():
            labels += [f"{base}_{chr(ord('A') + i)}" for i in range(int(n))]
        else:
            return name
    if labels == ["EMPTY"]:
        labels = []
    return topology_signature(labels, int(cyc))
