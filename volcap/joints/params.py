"""Every tuned number of the joint fit and of limb completion, in one frozen record.

The joint fit (paper section 2.4, :mod:`volcap.joints.fit` and its rules in
:mod:`volcap.joints.steps`), the facing cue (:mod:`volcap.joints.facing`) and
limb completion (:mod:`volcap.matching.completion`) read their thresholds and
priors from one :class:`JointFitParams`. ``volcap.pipeline.PipelineConfig``
carries one (``joints``), so a run's RESULT.json records the values it used.
Mappings are tuples of ``(key, value)`` pairs, so the record stays frozen and
hashable and ``dataclasses.asdict`` gives plain, JSON-serialisable values.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

__all__ = ["JointFitParams", "PRIOR_SOURCE"]

#: Where the prior fractions (:attr:`JointFitParams.label_priors`) come from. ARM,
#: LEG and the HEAD's neck: measured where the fit uses them, on the joined skeleton
#: curves (tips included) of captures estimated with the shipped MGDB, on *training*
#: body shapes (library poses at height x0.95/thickness x1.0 and x1.08/x1.35, 80
#: random poses at x1.0/x1.2; ``scripts/measure_priors.py``, clean limbs only): ARM
#: shoulder 0.224, elbow 0.499, wrist 0.774; LEG hip 0.083, knee 0.448, ankle 0.804;
#: HEAD neck 0.599 (medians; knee IQR 0.430-0.464). The first version took them from
#: the MakeHuman rig's rest joints (ARM 0.23/0.51/0.785, LEG 0.10/0.48/0.82, HEAD
#: neck 0.65), but a thinned leg starts at the crotch junction and runs down the
#: thigh's middle, not through the hip joint, so those put knees ~4 cm low. The
#: HEAD's chest keeps the rig's 0.38: the measured 0.333 fitted chests worse on the
#: same training captures (the fit also weighs the curve's corners). The remaining
#: labels still use the rig (``synth.body.load_body()``, default body; the arm
#: junction of a thinned trunk sits near the ``Spine1`` head): BODY_LEGS Neck ->
#: Hips -> knees -> toes: pelvis 0.34, knees 0.62; FULL toes -> Hips -> Neck -> Head
#: -> top: pelvis 0.57, chest 0.86, neck 0.92; Hips -> Neck -> Head -> top:
#: chest/neck 0.67 / 0.81; ARM_C (both arms, hands clasped): 0.12, 0.25, 0.5, 0.75,
#: 0.88.
PRIOR_SOURCE = ("skeleton curves of training captures (scripts/measure_priors.py) for ARM, LEG "
                "and the HEAD's neck; MakeHuman rig rest joints for the rest; see comment above")

#: Prior arc-length fraction (0 = proximal end, 1 = distal end/tip) of every vertex
#: of the fitted chain of a label (without A/B), hidden vertices included
#: (:attr:`volcap.joints.table.LabelSpec.hidden`); see :data:`PRIOR_SOURCE`.
_LABEL_PRIORS = (
    ("FULL", (0.0, 0.11, 0.32, 0.57, 0.86, 0.92, 1.0)),
    ("HEAD", (0.0, 0.38, 0.60, 1.0)),
    ("ARM", (0.0, 0.22, 0.50, 0.77, 1.0)),
    ("LOWARM", (0.0, 0.56, 1.0)),
    ("LEG", (0.0, 0.08, 0.45, 0.80, 1.0)),
    ("HEAD_BODY_ARMS", (0.0, 0.81, 1.0)),
    ("HEAD_UPARM", (0.0, 0.36, 0.69, 1.0)),
    ("HEAD_UPARMS_BODY", (0.0, 0.67, 1.0)),
    ("HEAD_BODY_UPARMS", (0.0, 0.67, 1.0)),
    ("BODY_LEGS", (0.0, 0.34, 0.62, 0.87, 1.0)),
    ("ARM_C", (0.0, 0.12, 0.25, 0.39, 0.5, 0.61, 0.75, 0.88, 1.0)),
)


@dataclass(frozen=True)
class JointFitParams:
    """Tuned numbers of the joint fit (paper section 2.4) and of limb completion.

    Attributes
    ----------
    prior_sd : float
        Standard deviation of the prior fractions (fraction of the curve length):
        body proportions vary by a few percent, and skeleton ends by about a voxel.
    hidden_sd_factor : float
        Hidden vertices (wrist, ankle) get ``prior_sd`` times this: held tighter
        so they cannot steal a named corner.
    deviation_scale_voxels : float
        Deviation scale of the polyline fit, voxels: a digital skeleton wiggles by
        about a voxel, systematically over many points, so the fit treats
        deviations of up to a few voxels as noise (tuned on synthetic captures: 1
        voxel let the wiggles beat the prior on straight legs).
    label_priors : tuple of (label, fractions)
        Prior arc-length fractions per label without A/B (:data:`PRIOR_SOURCE`);
        labels not listed have no prior.
    tip_reach_m : tuple of (label, metres)
        Farthest a free end's tip may lie from the skeleton end, per label read
        (labels not listed: no limit). Measured on the pose library (default body,
        2 cm), skeleton end to true extremity: arm median 8.5 cm, max 13.4; head
        median 11.8, 90th percentile 12.3 (a few phantom-volume heads beyond); leg
        median 5.7, max 19.5. Legs were re-measured on training captures with
        larger bodies and random poses (library at height x0.95/thickness x1.0 and
        x1.08/x1.35, 80 random poses at x1.0/x1.2): median 9.0, 95th percentile
        20.1, max 23.7 cm, hence 25 cm (arms there: 95th percentile 16.0 cm; a
        longer arm reach lets curled hands' tips in, so it stays). Merged labels
        ending in the same extremity get the same reach.
    max_spur_m : float
        UNLABELED branches shorter than this (metres along the skeleton) are spurs
        (fingers, thumb, heel; a 2 cm hand is ~8 cm long, a whisker 1-3 voxels):
        an end meeting only them counts as free, and limb completion does not
        relabel them. Longer ones are real parts the edit path deleted (two lower
        legs joined at the feet), unless they are rings back to one junction.
    top_margin_m : float
        How far (metres) the highest ball top of an upward part's curve must rise
        above its free end's tip before the curve is cut there
        (:func:`volcap.joints.steps.cut_at_top`). Two voxels: a head's own end
        ball and tip agree to about a voxel.
    end_direction_steps : int
        A free end is extended onto the surface along the direction from the curve
        point this many steps before the end (:func:`volcap.joints.polyline.extend_end`).
    toe_run_m : float
        Length of a leg curve's distal end read as the foot (metres along the
        curve): the foot plate from the ankle to the toe tip is 0.2-0.25 m.
    min_toe_run_m : float
        Shortest horizontal run of the foot part, metres: a shorter one points
        nowhere.
    feet_agree_cos : float
        Two feet give a facing only when their directions' cosine is at least this
        (0.5: within 60 degrees).
    max_chain_m : tuple of (label, metres)
        Longest chain of deleted branches (metres along the skeleton) that
        continues a limb (without A/B): the rest of a limb below its middle joint,
        with a third for detours and larger bodies. MakeHuman rig: knee to toe tip
        0.58 m, elbow to fingertip 0.40 m.
    max_chain_branches : int
        Most deleted branches in such a chain; 1 turns chains off.
    """

    prior_sd: float = 0.06
    hidden_sd_factor: float = 0.5
    deviation_scale_voxels: float = 2.0
    label_priors: tuple = _LABEL_PRIORS
    tip_reach_m: tuple = (("ARM", 0.15), ("LOWARM", 0.15), ("HEAD", 0.15),
                          ("HEAD_BODY_ARMS", 0.15), ("LEG", 0.25), ("BODY_LEGS", 0.25))
    max_spur_m: float = 0.06
    top_margin_m: float = 0.04
    end_direction_steps: int = 3
    toe_run_m: float = 0.12
    min_toe_run_m: float = 0.05
    feet_agree_cos: float = 0.5
    max_chain_m: tuple = (("LEG", 0.8), ("ARM", 0.55), ("LOWARM", 0.55))
    max_chain_branches: int = 3

    def __post_init__(self):
        for name in ("label_priors", "tip_reach_m", "max_chain_m"):
            pairs = getattr(self, name)
            if not isinstance(pairs, tuple) or not all(
                    isinstance(p, tuple) and len(p) == 2 and isinstance(p[0], str) for p in pairs):
                raise ValueError(f"JointFitParams.{name}: expected a tuple of (label, value) "
                                 f"pairs, got {pairs!r}")
        for lab, fr in self.label_priors:
            if not isinstance(fr, tuple) or len(fr) < 2:
                raise ValueError(f"JointFitParams.label_priors: {lab}: expected a tuple of "
                                 f"at least 2 fractions, got {fr!r}")

    def prior(self, base: str) -> tuple | None:
        """Prior fractions of label ``base`` (without A/B), or None."""
        return dict(self.label_priors).get(base)

    def tip_reach(self, base: str) -> float:
        """Tip reach of label ``base`` (without A/B), metres; infinity when unlisted."""
        return dict(self.tip_reach_m).get(base, math.inf)

    def max_chain(self, base: str) -> float | None:
        """Longest continuing chain of limb ``base``, metres; None = not a chain limb."""
        return dict(self.max_chain_m).get(base)

    def to_dict(self) -> dict:
        """Plain dict of every value (pairs and tuples as lists), for RESULT.json."""
        def plain(v):
            return [plain(x) for x in v] if isinstance(v, (tuple, list)) else v
        return {k: plain(v) for k, v in asdict(self).items()}
