"""Which joint each vertex of each label's polyline is (paper Table 1, section 2.4).

For every Table 1 label: the names of its polyline vertices from the proximal to
the distal end, the rank used when several labels name the same joint, how to
orient its curve, and the anthropometric prior of the vertices' arc-length
fractions. :mod:`volcap.joints.fit` fits the polylines; docs/joints.md lists the table.
"""

from __future__ import annotations

from dataclasses import dataclass

from volcap.labels import label_base as _base

__all__ = ["LABEL_POINTS", "PRIOR_SD", "PRIOR_SOURCE", "DEVIATION_SCALE_VOXELS"]


@dataclass(frozen=True)
class _Spec:
    # (names, rank) from the proximal to the distal end; "{x}" = the limb's a/b.
    points: tuple
    distal_free: bool = True  # a free skeleton end is the distal end
    proximal_near: frozenset = frozenset()  # neighbour labels marking the proximal end
    distal_near: frozenset = frozenset()
    distal_up: bool | None = None  # fallback: distal end higher (True) / lower (False)
    limb: bool = False  # last fallback: distal end farther from the body's centroid
    # Prior arc-length fraction (0 = proximal end, 1 = distal end/tip) of every
    # polyline vertex, None = no prior; see PRIOR_SOURCE.
    prior: tuple = ()
    # Indices (into the fitted chain, whose vertices are ``prior``) of unnamed
    # vertices: corners the Table 1 polyline has no joint for but the curve
    # has (the wrist, the ankle where the foot turns forward), or the HEAD's
    # start at the arm junction, which lies below the base of the neck.
    hidden: tuple = ()


_UPPER = frozenset({"HEAD", "ARM", "LOWARM", "HEAD_UPARM", "ARM_C", "HEAD_BODY_ARMS",
                    "HEAD_UPARMS_BODY", "HEAD_BODY_UPARMS"})
_LOWER = frozenset({"LEG", "BODY_LEGS", "LOWBODY"})
_TRUNK = frozenset({"BODY", "LOWBODY", "BODY_ARM", "BODY_UPARM"})


def _P(*items):
    return tuple((tuple(n.split("+")), r) for n, r in items)


#: Where the prior fractions come from. ARM, LEG and the HEAD's neck: measured
#: where the fit uses them, on the joined skeleton curves (tips included) of
#: captures estimated with the shipped MGDB, on *training* body shapes (library
#: poses at height x0.95/thickness x1.0 and x1.08/x1.35, 80 random poses at
#: x1.0/x1.2; ``tools/measure_priors.py``, clean limbs only): ARM shoulder 0.224,
#: elbow 0.499, wrist 0.774; LEG hip 0.083, knee 0.448, ankle 0.804; HEAD neck
#: 0.599 (medians; knee IQR 0.430-0.464). The first version took them from the
#: MakeHuman rig's rest joints (ARM 0.23/0.51/0.785, LEG 0.10/0.48/0.82, HEAD
#: neck 0.65), but a thinned leg starts at the crotch junction and runs down the
#: thigh's middle, not through the hip joint, so those put knees ~4 cm low. The
#: HEAD's chest keeps the rig's 0.38: the measured 0.333 fitted chests worse on
#: the same training captures (the fit also weighs the curve's corners). The
#: remaining labels still use the rig (``synth.body.load_body()``, default body;
#: the arm junction of a thinned trunk sits near the ``Spine1`` head):
#: BODY_LEGS Neck -> Hips -> knees -> toes:
#: pelvis 0.34, knees 0.62; FULL toes -> Hips -> Neck -> Head -> top: pelvis
#: 0.57, chest 0.86, neck 0.92; Hips -> Neck -> Head -> top: chest/neck 0.67
#: / 0.81; ARM_C (both arms, hands clasped): 0.12, 0.25, 0.5, 0.75, 0.88.
PRIOR_SOURCE = ("skeleton curves of training captures (tools/measure_priors.py) for ARM, LEG "
                "and the HEAD's neck; MakeHuman rig rest joints for the rest; see comment above")

#: Standard deviation of the prior fractions (fraction of the curve length):
#: body proportions vary by a few percent, and skeleton ends by about a voxel.
PRIOR_SD = 0.06

#: Deviation scale of the polyline fit, voxels: a digital skeleton wiggles by
#: about a voxel, systematically over many points, so the fit treats
#: deviations of up to a few voxels as noise (tuned on synthetic captures:
#: 1 voxel let the wiggles beat the prior on straight legs).
DEVIATION_SCALE_VOXELS = 2.0

#: Point names of every Table 1 label, proximal end first, with the rank used
#: when several labels define the same joint (lowest rank wins, equal ranks are
#: averaged). See docs/joints.md.
LABEL_POINTS: dict[str, _Spec] = {
    "FULL": _Spec(_P(("foot_a+foot_b", 1), ("pelvis", 1), ("chest", 1), ("neck", 1),
                     ("head_top", 1)), distal_free=False, distal_up=True,
                  prior=(0.0, 0.11, 0.32, 0.57, 0.86, 0.92, 1.0), hidden=(1, 2)),
    "HEAD": _Spec(_P(("chest", 0), ("neck", 0), ("head_top", 0)),
                  proximal_near=_TRUNK | {"ARM"}, distal_up=True,
                  prior=(0.0, 0.38, 0.60, 1.0), hidden=(0,)),
    "BODY": _Spec(_P(("chest", 1), ("pelvis", 0)), distal_free=False,
                  proximal_near=_UPPER, distal_near=_LOWER, distal_up=False),
    "LOWBODY": _Spec(_P(("chest", 2), ("pelvis", 0)), distal_free=False,
                     proximal_near=_UPPER | {"BODY", "BODY_ARM", "BODY_UPARM"},
                     distal_near=frozenset({"LEG", "BODY_LEGS"}), distal_up=False),
    # An arm whose hand touches the body has two junction ends: the shoulder's is
    # where the head and the other arm start, the hand's meets the legs or lower trunk.
    "ARM": _Spec(_P(("chest", 1), ("shoulder_{x}", 0), ("elbow_{x}", 0), ("hand_{x}", 0)),
                 limb=True, prior=(0.0, 0.22, 0.50, 0.77, 1.0), hidden=(3,),
                 proximal_near=frozenset({"HEAD", "ARM", "HEAD_UPARM", "BODY_ARM", "BODY_UPARM"}),
                 distal_near=frozenset({"LEG", "LOWBODY", "BODY_LEGS"})),
    "LOWARM": _Spec(_P(("elbow_{x}", 1), ("hand_{x}", 0)), limb=True,
                    prior=(0.0, 0.56, 1.0), hidden=(1,)),
    "LEG": _Spec(_P(("pelvis", 1), ("hip_{x}", 0), ("knee_{x}", 0), ("foot_{x}", 0)),
                 distal_up=False, limb=True, prior=(0.0, 0.08, 0.45, 0.80, 1.0),
                 hidden=(3,)),
    "HEAD_BODY_ARMS": _Spec(_P(("pelvis", 1), ("neck", 1), ("head_top", 0)),
                            proximal_near=_LOWER, distal_up=True, prior=(0.0, 0.81, 1.0)),
    "HEAD_UPARM": _Spec(_P(("chest", 1), ("neck", 1), ("shoulder_{x}", 1), ("elbow_{x}", 1)),
                        distal_free=False, proximal_near=_TRUNK | {"ARM", "HEAD"},
                        distal_near=frozenset({"LOWARM"}), distal_up=True,
                        prior=(0.0, 0.36, 0.69, 1.0)),
    "HEAD_UPARMS_BODY": _Spec(_P(("pelvis", 1), ("chest", 1), ("head_top", 1)),
                              proximal_near=_LOWER, distal_near=frozenset({"LOWARM"}),
                              distal_up=True, prior=(0.0, 0.67, 1.0)),
    "HEAD_BODY_UPARMS": _Spec(_P(("pelvis", 1), ("chest", 1), ("head_top", 1)),
                              proximal_near=_LOWER, distal_near=frozenset({"LOWARM"}),
                              distal_up=True, prior=(0.0, 0.67, 1.0)),
    "BODY_ARM": _Spec(_P(("chest", 1), ("pelvis", 1)), distal_free=False,
                      proximal_near=_UPPER, distal_near=_LOWER, distal_up=False),
    "BODY_UPARM": _Spec(_P(("chest", 1), ("pelvis", 1)), distal_free=False,
                        proximal_near=_UPPER, distal_near=_LOWER, distal_up=False),
    "BODY_LEGS": _Spec(_P(("chest", 1), ("pelvis", 1), ("knee_a+knee_b", 1),
                          ("foot_a+foot_b", 1)),
                       proximal_near=_UPPER, distal_up=False, prior=(0.0, 0.34, 0.62, 0.87, 1.0),
                       hidden=(3,)),
    "ARM_C": _Spec(_P(("chest", 1), ("shoulder_a", 0), ("elbow_a", 0), ("hand_a+hand_b", 0),
                      ("elbow_b", 0), ("shoulder_b", 0), ("chest", 1)), distal_free=False,
                   prior=(0.0, 0.12, 0.25, 0.39, 0.5, 0.61, 0.75, 0.88, 1.0),
                   hidden=(3, 5)),
}


def _spec(label: str) -> _Spec | None:
    if label == "UNLABELED":
        return None
    return LABEL_POINTS[_base(label)]
