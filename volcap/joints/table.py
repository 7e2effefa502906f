"""Which joint each vertex of each label's polyline is (paper Table 1, section 2.4).

For every Table 1 label: the names of its polyline vertices from the proximal to
the distal end, the rank used when several labels name the same joint, how to
orient its curve, and which vertices of the fitted chain are hidden (unnamed
corners). The anthropometric prior of the vertices' arc-length fractions is a
tuned number and lives in :class:`volcap.joints.params.JointFitParams`.
:mod:`volcap.joints.fit` fits the polylines; docs/joints.md lists the table.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["LABEL_POINTS", "LabelSpec"]


@dataclass(frozen=True)
class LabelSpec:
    """How one Table 1 label's polyline is read (paper Table 1, section 2.4).

    Attributes
    ----------
    points : tuple of ((names, ...), rank)
        The polyline's named vertices from the proximal to the distal end; each
        vertex has one or more joint names (``"{x}"`` = the limb's a/b) and the
        rank used when several labels name the same joint (lowest wins).
    distal_free : bool
        A free skeleton end is the distal end.
    proximal_near, distal_near : frozenset of str
        Neighbour labels (without A/B) marking the proximal / distal end.
    distal_up : bool or None
        Fallback: the distal end is higher (True) / lower (False).
    limb : bool
        Last fallback: the distal end is farther from the body's centroid.
    hidden : tuple of int
        Indices into the fitted chain (whose vertices the prior fractions of
        :attr:`volcap.joints.params.JointFitParams.label_priors` describe) of
        unnamed vertices: corners the Table 1 polyline has no joint for but the
        curve has (the wrist, the ankle where the foot turns forward), or the
        HEAD's start at the arm junction, which lies below the base of the neck.
    """

    points: tuple
    distal_free: bool = True
    proximal_near: frozenset = frozenset()
    distal_near: frozenset = frozenset()
    distal_up: bool | None = None
    limb: bool = False
    hidden: tuple = ()


_UPPER = frozenset({"HEAD", "ARM", "LOWARM", "HEAD_UPARM", "ARM_C", "HEAD_BODY_ARMS",
                    "HEAD_UPARMS_BODY", "HEAD_BODY_UPARMS"})
_LOWER = frozenset({"LEG", "BODY_LEGS", "LOWBODY"})
_TRUNK = frozenset({"BODY", "LOWBODY", "BODY_ARM", "BODY_UPARM"})


def _P(*items):
    return tuple((tuple(n.split("+")), r) for n, r in items)


#: Point names of every Table 1 label, proximal end first, with the rank used
#: when several labels define the same joint (lowest rank wins, equal ranks are
#: averaged). See docs/joints.md.
LABEL_POINTS: dict[str, LabelSpec] = {
    "FULL": LabelSpec(_P(("foot_a+foot_b", 1), ("pelvis", 1), ("chest", 1), ("neck", 1),
                          ("head_top", 1)), distal_free=False, distal_up=True, hidden=(1, 2)),
    "HEAD": LabelSpec(_P(("chest", 0), ("neck", 0), ("head_top", 0)),
                       proximal_near=_TRUNK | {"ARM"}, distal_up=True, hidden=(0,)),
    "BODY": LabelSpec(_P(("chest", 1), ("pelvis", 0)), distal_free=False,
                       proximal_near=_UPPER, distal_near=_LOWER, distal_up=False),
    "LOWBODY": LabelSpec(_P(("chest", 2), ("pelvis", 0)), distal_free=False,
                          proximal_near=_UPPER | {"BODY", "BODY_ARM", "BODY_UPARM"},
                          distal_near=frozenset({"LEG", "BODY_LEGS"}), distal_up=False),
    # An arm whose hand touches the body has two junction ends: the shoulder's is
    # where the head and the other arm start, the hand's meets the legs or lower trunk.
    "ARM": LabelSpec(_P(("chest", 1), ("shoulder_{x}", 0), ("elbow_{x}", 0), ("hand_{x}", 0)),
                      limb=True, hidden=(3,),
                      proximal_near=frozenset({"HEAD", "ARM", "HEAD_UPARM", "BODY_ARM",
                                               "BODY_UPARM"}),
                      distal_near=frozenset({"LEG", "LOWBODY", "BODY_LEGS"})),
    "LOWARM": LabelSpec(_P(("elbow_{x}", 1), ("hand_{x}", 0)), limb=True, hidden=(1,)),
    "LEG": LabelSpec(_P(("pelvis", 1), ("hip_{x}", 0), ("knee_{x}", 0), ("foot_{x}", 0)),
                      distal_up=False, limb=True, hidden=(3,)),
    "HEAD_BODY_ARMS": LabelSpec(_P(("pelvis", 1), ("neck", 1), ("head_top", 0)),
                                 proximal_near=_LOWER, distal_up=True),
    "HEAD_UPARM": LabelSpec(_P(("chest", 1), ("neck", 1), ("shoulder_{x}", 1), ("elbow_{x}", 1)),
                             distal_free=False, proximal_near=_TRUNK | {"ARM", "HEAD"},
                             distal_near=frozenset({"LOWARM"}), distal_up=True),
    "HEAD_UPARMS_BODY": LabelSpec(_P(("pelvis", 1), ("chest", 1), ("head_top", 1)),
                                   proximal_near=_LOWER, distal_near=frozenset({"LOWARM"}),
                                   distal_up=True),
    "HEAD_BODY_UPARMS": LabelSpec(_P(("pelvis", 1), ("chest", 1), ("head_top", 1)),
                                   proximal_near=_LOWER, distal_near=frozenset({"LOWARM"}),
                                   distal_up=True),
    "BODY_ARM": LabelSpec(_P(("chest", 1), ("pelvis", 1)), distal_free=False,
                           proximal_near=_UPPER, distal_near=_LOWER, distal_up=False),
    "BODY_UPARM": LabelSpec(_P(("chest", 1), ("pelvis", 1)), distal_free=False,
                             proximal_near=_UPPER, distal_near=_LOWER, distal_up=False),
    "BODY_LEGS": LabelSpec(_P(("chest", 1), ("pelvis", 1), ("knee_a+knee_b", 1),
                               ("foot_a+foot_b", 1)),
                            proximal_near=_UPPER, distal_up=False, hidden=(3,)),
    "ARM_C": LabelSpec(_P(("chest", 1), ("shoulder_a", 0), ("elbow_a", 0), ("hand_a+hand_b", 0),
                           ("elbow_b", 0), ("shoulder_b", 0), ("chest", 1)), distal_free=False,
                        hidden=(3, 5)),
}

