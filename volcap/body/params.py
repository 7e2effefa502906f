"""The tuned numbers of the body fit (:mod:`volcap.body.fit`, :mod:`volcap.body.frame`).

One frozen dataclass, every number with its unit and where it was measured; kept apart
from the fit so that the fit's module stays about its algorithm.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["BodyFitParams"]


@dataclass(frozen=True)
class BodyFitParams:
    """Tuned numbers of the body fit.

    Weights are relative (residuals are metres, each term divided by the square
    root of its count so that terms compare as RMS distances). Fitted on train/
    captures (05_02 frames 0:1124:100 at the default body, 13_26 0:2000:100 at
    height x1.1, thickness x1.3): chosen by hand among a few values for the lowest
    MPJPE there.

    Attributes
    ----------
    n_voxels : int
        Hull voxels sampled per frame.
    n_skeleton : int
        Labelled skeleton points sampled per frame.
    w_voxel, w_inside, w_skeleton, w_prior : float
        Weights of the four terms (module docstring). ``w_prior`` rechecked on the 47
        train/ frames of ``w_unseen``: 0.25 / 0.5 / 1 gave MPJPE 86.5 / 85.4 / 89.2 mm and
        extremity mean 87.2 / 97.6 / 100.2 mm.
    w_tip : float
        Extra factor of the prior at the extremities (head top, hands, feet): the
        polyline's tips are surface points and far more accurate than its inner joints
        (train/ 05_02: median 30 mm against 50-300 mm). Rechecked with surface tips and
        ``w_unseen`` 1 on the 47 train/ frames of ``w_unseen``: 2 / 4 / 8 gave MPJPE
        103.8 / 86.5 / 87.3 mm (the tips hold the limbs on their sides).
    inside_fraction : float
        ``f``: how deep inside the hull (in radii) a capsule axis should lie.
    axis_samples : int
        Samples per capsule axis for the inside term.
    iterations : int
        Levenberg-Marquardt iterations at most.
    damping : float
        Initial damping (times the diagonal of J^T J).
    tol : float
        Stop when a step lowers the cost by less than this fraction.
    arm_hypotheses : bool
        Also fit each facing with the arms' sides exchanged (four starts instead of
        two). Off: measured on train/ (every 360th frame from 120 of the 17 trials, the
        default body and height x0.94 / thickness x1.2, 97 frames in view, docs/joints.md
        "Measured: arm sides"), with the hinge-plane starts the two starts give limbs
        with the right side 95.9 % against 92.3 % for four, MPJPE 78.4 against 83.8 mm
        (without them 91.5 % / 89.9 mm against 89.9 % / 91.0 mm): an arm-swapped fit
        that folds both arms across the chest often costs less than the right one.
    start_min_bend_deg : float
        Degrees. A start's upper arm or thigh is twisted so that the elbow's or knee's
        hinge plane holds the polyline hand or foot
        (:func:`volcap.body.sides.initial_pose`) when the polyline limb bends by at least
        this much. Same train/ frames, two starts: 0 / 11.5 / 15 / 20.5 / 30 gave limbs
        with the right side 94.3 / 95.6 / 95.9 / 95.9 / 94.6 % and MPJPE 81.6 / 78.4 /
        78.4 / 78.2 / 82.4 mm (never twisted: 91.5 %, 89.9 mm); 15 is inside the flat
        range.
    resolve_sides : bool
        Refit the two best fits once when their fitted root frame gives the A/B limbs
        other sides than their start did. Off: on train/ it moved MPJPE from 125.4 to
        126.5 mm (05_02) and 88.2 to 85.4 mm (13_26), for up to two more fits a frame.
    w_feet : float
        Weight of the feet term (:func:`volcap.body.facing.feet_cost`, m^2) added to a
        fit's cost when the frame's hypotheses are compared (not inside the fit).
        0 turns it off. Measured on train/ 05_02, 13_26 and 02_01 (docs/joints.md):
        0.25-3 choose the same facings there, 4 picks a worse arm start on 05_02.
    restarts : int
        Refit every start this many times from where its fit stopped (fresh damping)
        while that lowers its cost (:func:`volcap.body.frame.fit_data`). Train/,
        calibrated dims, untracked: 0 -> 1 moved MPJPE from 156.1 to 131.1 mm on 05_02
        (facing right 10 -> 11 of 12), 86.2 -> 86.1 on 13_26, 131.8 -> 132.2 on 02_01;
        2 changed nothing more.
    feet_recheck_m2 : float
        A tracked frame (one start, from the previous frame) whose fit has a feet term
        above this (m^2) is also fitted from both facing hypotheses. Train/ 05_02, 13_26,
        02_01 (56 frames, best fit of each facing): above 8e-4 are 18 % of the
        right-facing fits and 86 % of the wrong-facing ones.
    w_unseen : float
        Prior factor (like ``w_tip``) holding the elbow, wrist and hand (knee, ankle,
        foot) of a limb without any polyline joint where the start pose has them, at
        rest beside the trunk (:func:`volcap.body.frame.unseen_limb_prior`). Train/
        (the 47 in-view frames of every 360th frame of the 17 trials, height x1.04,
        thickness x1.1, calibrated dims, surface tips): 0 / 0.5 / 1 / 2 / 4 gave
        extremity mean 103.8 / 86.1 / 87.2 / 86.7 / 91.1 mm and MPJPE 92.6 / 86.4 /
        86.5 / 86.2 / 88.5 mm; 1 is the middle of the flat range. The hands of arms
        merged with the trunk: 505 -> 224 mm mean.
    surface_tips : bool
        The labelled branches' free-end tips are the extremities
        (:func:`volcap.body.frame.surface_tips`), not the capsule ends. Same train/
        frames, ``w_unseen`` 0: extremity mean 112.1 -> 103.8 mm, MPJPE 95.2 -> 92.6 mm.
    leg_hypotheses : bool
        Also fit each facing with the legs' sides exchanged (two more starts). Off: on
        the 47 train/ frames of ``w_unseen`` the lowest cost then picked wrong legs (MPJPE
        86.5 -> 104.5 mm); rechecked with the hinge-plane starts on the 97 frames of
        ``arm_hypotheses``: limbs with the right side 95.9 -> 86.1 %, MPJPE 78.4 -> 89.3 mm.
    regress_joints : bool
        Report the inner joints through the joint regressor
        (:mod:`volcap.body.regressor`, offsets fitted on train/ captures); off: the
        fitted skeleton's joints as they are.
    match_hypotheses : int
        How many of the best MGDB matches' labellings may be fitted
        (:func:`volcap.body.frame.fit_ranked`; 1: only the best match's; at most the
        pipeline's ``k`` matches exist). Train/, shipped database, untracked, two sets:
        every 400th frame from 77 of the 17 trials at height x1.04, thickness x1.1 (42
        frames in view) and from 277 at x0.94, x1.2 (43): 1 / 2 / 3 gave MPJPE 68.9 /
        62.2 / 62.3 and 68.7 / 66.2 / 63.0 mm, extremity mean 92.3 / 79.1 / 79.2 and
        91.0 / 89.6 / 80.9 mm (docs/joints.md, "Measured: the runner-up matches'
        labellings").
    junction_hypotheses : bool
        Fit a frame whose polyline has an extremity at a junction end of its curve
        twice, with and without those extremities, and keep the fit whose data explain
        the frame better (:func:`volcap.body.frame.fit_data`). Off: they are priors
        and surface tips like free ends. Train/ (the 228 frames of docs/joints.md
        "What did not help") and the 14 contact poses on four more shapes (x0.97 /
        x1.0, x1.1 / x1.15, x0.95 / x1.3, x1.02 / x0.9; 56 frames): MPJPE 59.3 and 46.5
        mm kept, 56.4 and 55.2 mm dropped, 56.7 and 46.8 mm both.
    match_recheck_m2 : float
        m^2. A runner-up's labelling is fitted only while the best fit's selection cost
        exceeds this. Same frames, three matches: 0 / 5e-3 / 8e-3 gave MPJPE 62.4 / 62.3
        / 63.9 and 62.8 / 63.0 / 62.5 mm for 3.00 / 1.67 / 1.45 and 3.00 / 1.74 / 1.60
        labellings fitted per frame.
    """

    n_voxels: int = 300
    n_skeleton: int = 120
    w_voxel: float = 1.0
    w_inside: float = 1.0
    w_skeleton: float = 1.5
    w_prior: float = 0.25
    w_tip: float = 4.0
    inside_fraction: float = 0.5
    axis_samples: int = 3
    iterations: int = 15
    damping: float = 1e-2
    tol: float = 1e-3
    arm_hypotheses: bool = False
    resolve_sides: bool = False
    w_feet: float = 1.0
    feet_recheck_m2: float = 8e-4
    restarts: int = 1
    w_unseen: float = 1.0
    surface_tips: bool = True
    leg_hypotheses: bool = False
    start_min_bend_deg: float = 15.0
    regress_joints: bool = True
    match_hypotheses: int = 3
    match_recheck_m2: float = 5e-3
    junction_hypotheses: bool = True
