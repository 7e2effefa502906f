"""One frame's body estimate: hypotheses, fit, and its RESULT.json fields.

The frame's labelled skeleton (paper 2.3.2c) and polyline joints (2.4) give the
start poses (:func:`volcap.body.sides.start_poses`); each is fitted
(:func:`volcap.body.fit.fit_pose`) and the lowest cost wins. A tracked frame
(:mod:`volcap.body.tracking`) adds the start predicted from the previous frames.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterable

import numpy as np

from volcap.body.data import FrameData, frame_data
from volcap.body.facing import feet_cost, selection_cost
from volcap.body.fit import BodyFitParams, FitResult, fit_pose
from volcap.body.regressor import JOINT_OFFSETS_M, regress_joints
from volcap.body.sides import PRIOR_JOINTS, limb_sides, side_joint_names, start_poses
from volcap.body.skeleton import BONE_NAMES, JOINTS, PARENT, BodyDims, Pose, forward_kinematics, \
    matrix_to_quaternion, quaternion_to_matrix, rest_offsets

__all__ = ["fit_frame", "fit_data", "fit_ranked", "labelling_key", "best_fit", "body_fields", "interior_angles",
           "unseen_limb_prior", "surface_tips", "pose_from_fields", "observed_joints",
           "data_selection"]

_J = {n: i for i, n in enumerate(JOINTS)}
#: Joint -> (one neighbour, other neighbour) whose interior angle is reported.
_ANGLES = {
    "hip_l": ("pelvis", "knee_l"), "knee_l": ("hip_l", "ankle_l"), "ankle_l": ("knee_l", "foot_l"),
    "hip_r": ("pelvis", "knee_r"), "knee_r": ("hip_r", "ankle_r"), "ankle_r": ("knee_r", "foot_r"),
    "chest": ("pelvis", "neck"), "neck": ("chest", "head_top"),
    "shoulder_l": ("chest", "elbow_l"), "elbow_l": ("shoulder_l", "wrist_l"),
    "wrist_l": ("elbow_l", "hand_l"),
    "shoulder_r": ("chest", "elbow_r"), "elbow_r": ("shoulder_r", "wrist_r"),
    "wrist_r": ("elbow_r", "hand_r"),
}


def _prior(named: dict) -> dict:
    return {_J[n]: np.asarray(p, float) for n, p in named.items() if n in PRIOR_JOINTS}


def fit_frame(skeleton, graph, labels: dict, joints: dict, dims: BodyDims,
              params: BodyFitParams | None = None, *, start: Pose | None = None,
              hypotheses: bool = True, junction_ends=()) -> tuple[FitResult, int]:
    """Fit the body to one frame; the best of its hypotheses.

    Parameters
    ----------
    skeleton, graph, labels
        The frame's :class:`volcap.skeleton.skeletonize.Skeleton`, branch graph and
        branch labels (id -> Table 1 label).
    joints : dict
        The paper's polyline joints (``_a``/``_b`` names), metres.
    dims : BodyDims
    params : BodyFitParams, optional
    start : Pose, optional
        A predicted start (tracking); its limbs' sides come from its root frame.
    hypotheses : bool
        Also fit the facing hypotheses from the polyline joints (always when no
        ``start``; with a ``start`` also when its fit's feet term exceeds
        ``params.feet_recheck_m2``).
    junction_ends : iterable of str
        The polyline joints at a junction end of their curve
        (:attr:`volcap.joints.fit.Joints.junction_ends`): extremities there are
        fitted both with and without (:func:`fit_data`).

    Returns
    -------
    fit : FitResult
        The fit of lowest selection cost (:func:`best_fit`).
    n_fits : int
        How many starts were fitted.
    """
    params = params or BodyFitParams()
    data = frame_data(skeleton, graph, labels, n_voxels=params.n_voxels,
                      n_skeleton=params.n_skeleton)
    return fit_data(data, joints, dims, params, start=start, hypotheses=hypotheses,
                    junction_ends=junction_ends)


#: The polyline's extremities (section 2.4), A/B names as the paper gives them.
_EXTREMITIES = frozenset({"head_top", "hand_a", "hand_b", "foot_a", "foot_b"})


def observed_joints(joints: dict, junction_ends) -> dict:
    """The polyline joints without the extremities at a junction end.

    A hand or foot (head top) of the paper's polylines is the end of its labelled
    curve. When that end meets other branches (the hand touches the hip, the head
    leans on an arm: a loop in the skeleton), the point is where the limb meets
    something, and which end of the curve is the hand is a guess (docs/joints.md,
    "Extremities at a junction"). Without it the fit places the limb from the hull
    and the rest of its curve; :func:`fit_data` fits both.

    Parameters
    ----------
    joints : dict
        The polyline joints (``_a``/``_b`` names), metres.
    junction_ends : iterable of str
        :attr:`volcap.joints.fit.Joints.junction_ends`.

    Returns
    -------
    dict
        ``joints`` without the extremities among ``junction_ends``.
    """
    drop = _EXTREMITIES & set(junction_ends)
    return {n: p for n, p in joints.items() if n not in drop}


#: Joints of each limb that the polyline may give, and the joints an unseen limb's
#: prior holds where the start pose puts them.
_LIMB_SEEN = {"arm": ("elbow", "hand"), "leg": ("knee", "foot")}
_LIMB_HELD = {"arm": ("elbow", "wrist", "hand"), "leg": ("knee", "ankle", "foot")}


def unseen_limb_prior(named: dict, start: Pose, dims: BodyDims,
                      weight: float) -> tuple[dict, dict]:
    """The prior of limbs, or their distal halves, the polyline joints do not show: stay
    where the start has them.

    A limb merged with the trunk in the hull (BODY_ARM, ...) has no polyline joint; a
    start from the polyline joints leaves it at rest relative to its parent (an arm
    hanging at the side), a tracked start where the previous frame's fit had it.
    Without a prior nothing in the data keeps it there: inside a merged part every
    allowed capsule explains the voxels, and the fit folds the arm into the trunk. A
    limb with an elbow (knee) but no hand (foot) is the same below the elbow: the start
    continues the forearm straight on, and its wrist and hand are held there.

    Parameters
    ----------
    named : dict
        The polyline joints with side names (:func:`volcap.body.sides.side_joint_names`).
    start : Pose
        The start pose of the fit.
    dims : BodyDims
    weight : float
        Prior factor of those joints (``BodyFitParams.w_unseen``; 0: no prior).

    Returns
    -------
    prior : dict
        Joint index -> target position (metres).
    factors : dict
        Joint index -> prior factor.
    """
    if weight <= 0:
        return {}, {}
    pos, _ = forward_kinematics(start, rest_offsets(dims))
    prior, factors = {}, {}
    for kind, (mid, tip) in _LIMB_SEEN.items():
        for s in "lr":
            if f"{tip}_{s}" in named:
                continue
            held = _LIMB_HELD[kind][1:] if f"{mid}_{s}" in named else _LIMB_HELD[kind]
            for b in held:
                j = _J[f"{b}_{s}"]
                prior[j] = pos[j].copy()
                factors[j] = float(weight)
    return prior, factors


def _fit_restarted(start: Pose, dims, data, sides, params: BodyFitParams, prior,
                   named: dict | None = None) -> FitResult:
    # Levenberg-Marquardt stalls with its damping grown in a narrow valley; a restart
    # from where it stopped (fresh damping) often goes on, and which facing wins
    # depends on both facings' fits having converged
    extra, factors = unseen_limb_prior(named or {}, start, dims, params.w_unseen)
    prior = {**prior, **extra}
    return fit_pose(start, dims, data, sides, params, prior, prior_weight=factors,
                    restarts=params.restarts)


def fit_data(data: FrameData, joints: dict, dims: BodyDims, params: BodyFitParams, *,
             start: Pose | None = None, hypotheses: bool = True,
             junction_ends=()) -> tuple[FitResult, int]:
    """:func:`fit_frame` on the frame's fit arrays (:func:`volcap.body.data.frame_data`).

    An extremity at a junction end of its curve is where the limb touches something:
    the hand on the head or the hip, or the shoulder's end of an arm whose curve was
    read backwards (docs/joints.md, "Extremities at a junction"). With
    ``params.junction_hypotheses`` the frame is fitted twice, with those extremities
    (as priors, but not as surface tips: the contact is not the finger tip) and without
    them, and the fit whose data explain the frame better wins
    (:func:`data_selection`: the priors differ between the two, so they are left out).
    """
    junction = _EXTREMITIES & set(junction_ends) & set(joints)
    if not junction or not params.junction_hypotheses:
        return _fit_facings(data, joints, dims, params, start, hypotheses, frozenset())
    kept = _fit_facings(data, joints, dims, params, start, hypotheses, junction)
    dropped = _fit_facings(data, observed_joints(joints, junction), dims, params, start,
                           hypotheses, frozenset())
    best = min((kept, dropped), key=lambda fn: data_selection(fn[0]))
    return best[0], kept[1] + dropped[1]


def data_selection(fit: FitResult) -> float:
    """A fit's selection cost (:func:`best_fit`) without its prior terms, m^2.

    The data residuals' sum of squares (:attr:`FitResult.data_ss`) plus the selection's
    feet term: comparable between fits of one frame whatever priors they had.
    """
    return fit.data_ss + (fit.selection - fit.cost)


def _fit_facings(data: FrameData, joints: dict, dims: BodyDims, params: BodyFitParams,
                 start: Pose | None, hypotheses: bool, no_tips: frozenset) -> tuple[FitResult, int]:
    # the start from ``start`` and the facing hypotheses; the best, with the surface
    # tips of the joints not in ``no_tips``
    fits = []
    if start is not None:
        sides = limb_sides(joints, start.rotations[0])
        named = side_joint_names(joints, sides)
        fits.append(_fit_restarted(start, dims, data, sides, params, _prior(named), named))
    if start is not None and not hypotheses and params.w_feet > 0:
        # a tracked fit carries its facing along; feet it cannot explain say it may be
        # the wrong one, so the frame's own hypotheses compete with it
        hypotheses = feet_cost(fits[0].positions, dims.radii(), data.all_voxels,
                               dims.foot) > params.feet_recheck_m2
    if hypotheses or start is None:
        for pose, sides, named in start_poses(joints, data.all_voxels, dims,
                                              swap_arms=params.arm_hypotheses,
                                              swap_legs=params.leg_hypotheses,
                                              min_bend_deg=params.start_min_bend_deg):
            fits.append(_fit_restarted(pose, dims, data, sides, params, _prior(named), named))
    n = len(fits)
    if params.resolve_sides:
        # a fit may turn the root away from its start's facing; its limbs' labels then
        # belong to the other sides: refit once with the sides of the fitted root frame
        for f in sorted(fits, key=lambda f: f.cost)[:2]:
            sides = limb_sides(joints, f.pose.rotations[0])
            if sides != f.sides:
                named = side_joint_names(joints, sides)
                fits.append(fit_pose(f.pose, dims, data, sides, params, _prior(named)))
                n += 1
    best = best_fit(fits, data.all_voxels, dims, params)
    if params.surface_tips:
        tips = {k: p for k, p in joints.items() if k not in no_tips}
        best = dataclasses.replace(best, tips=surface_tips(best.positions, tips))
    return best, n


def surface_tips(positions: np.ndarray, joints: dict) -> dict[str, np.ndarray]:
    """The labelled branches' free-end tips as the fitted body's extremities.

    A polyline tip (section 2.4, ``extend_to_surface``) is a point on the hull's
    surface at the free end of a labelled branch: the crown, a fingertip, a toe. The
    body's own extremity is a capsule end, which the fit's other terms pull off the
    surface (train/: head top 85 mm mean against the tip's 62 mm on the frames both
    give). Each A/B tip goes to the fitted extremity of its kind (hand, foot) it
    corresponds to: of the two assignments, the one of smaller summed distance
    to the fitted extremities, so the body decides the side.

    Parameters
    ----------
    positions : ndarray (20, 3)
        The fitted joints (:data:`volcap.body.skeleton.JOINTS` order), metres.
    joints : dict
        The paper's polyline joints (``_a``/``_b`` names), metres.

    Returns
    -------
    dict
        Extremity name (``head_top``, ``hand_l``, ...) -> tip (3,), for the
        extremities whose branch has a free end.
    """
    out = {}
    if "head_top" in joints:
        out["head_top"] = np.asarray(joints["head_top"], float)
    for base in ("hand", "foot"):
        tips = {x: np.asarray(joints[f"{base}_{x}"], float) for x in "ab" if f"{base}_{x}" in joints}
        if not tips:
            continue
        best, best_cost = None, np.inf
        for perm in (("l", "r"), ("r", "l")):
            cand = {x: s for x, s in zip("ab", perm) if x in tips}
            cost = sum(float(np.linalg.norm(tips[x] - positions[_J[f"{base}_{s}"]]))
                       for x, s in cand.items())
            if cost < best_cost:
                best, best_cost = cand, cost
        out.update({f"{base}_{s}": tips[x] for x, s in best.items()})
    return out


def best_fit(fits: list[FitResult], voxels: np.ndarray, dims: BodyDims,
             params: BodyFitParams) -> FitResult:
    """The fit of lowest selection cost: its own cost plus the feet term.

    The feet term (:func:`volcap.body.facing.feet_cost`, weight
    ``params.w_feet``) scores every hull voxel about the fitted ankles, which is
    what tells a forward-facing fit from a backward one (section 2.4 extension).

    Parameters
    ----------
    fits : list of FitResult
        The frame's fitted hypotheses (at least one).
    voxels : ndarray (n, 3)
        All hull voxel centres, metres.
    dims : BodyDims
    params : BodyFitParams

    Returns
    -------
    FitResult
        The chosen fit, its ``selection`` set.
    """
    if params.w_feet <= 0:
        best = min(fits, key=lambda f: f.cost)
        return dataclasses.replace(best, selection=float(best.cost))
    radii = dims.radii()
    scored = [(selection_cost(f.cost, feet_cost(f.positions, radii, voxels, dims.foot),
                              params.w_feet), i) for i, f in enumerate(fits)]
    sel, i = min(scored)
    return dataclasses.replace(fits[i], selection=sel)


_SWAP = {"A": "B", "B": "A"}


def labelling_key(labels: dict) -> tuple:
    """A labelling up to the A/B names of its limbs (section 2.4: A/B are not sides).

    Two labellings with the same key give the same body fits: the fit names the
    sides from where the limbs lie, not from their letters.
    """
    def swapped(arms: bool, legs: bool) -> tuple:
        out = []
        for b, lab in labels.items():
            base, _, letter = str(lab).rpartition("_")
            if letter in _SWAP and ((arms and "ARM" in base) or (legs and base == "LEG")):
                lab = f"{base}_{_SWAP[letter]}"
            out.append((str(b), str(lab)))
        return tuple(sorted(out))
    return min(swapped(a, g) for a in (False, True) for g in (False, True))


def fit_ranked(candidates: Iterable[tuple[dict, dict]],
               fit_one: Callable[[dict, dict], tuple[FitResult, int]],
               params: BodyFitParams | None = None) -> tuple[FitResult, int, int]:
    """Fit the labellings of the best MGDB matches; the fit of lowest selection cost.

    The match of least edit distance (section 2.3.2c) is not always the labelling the
    body explains best: a merged or borderline branch may go either way between the
    best matches. The first labelling is always fitted; the next ones (up to
    ``params.match_hypotheses`` matches, each distinct labelling once,
    :func:`labelling_key`) only while the best fit's selection cost
    (:func:`best_fit`) exceeds ``params.match_recheck_m2``, so a frame that fits
    well costs one labelling.

    Parameters
    ----------
    candidates : iterable of (labels, joints)
        Per match, best first: branch labels (id -> Table 1 label) and what
        ``fit_one`` takes with them (the polyline joints, ``_a``/``_b`` names,
        metres, or a record holding them). Consumed lazily: a runner-up is drawn only
        when it is fitted.
    fit_one : callable(labels, joints) -> (FitResult, int)
        The frame's fit of one labelling, e.g. :func:`fit_frame` with the frame's
        skeleton, graph, body and parameters bound.
    params : BodyFitParams, optional

    Returns
    -------
    fit : FitResult
    rank : int
        The match whose labelling ``fit`` took (0 = the best match).
    n_fits : int
        How many starts were fitted in all.
    """
    params = params or BodyFitParams()
    best, best_rank, n, seen = None, 0, 0, set()
    it = iter(candidates)
    for rank in range(max(1, params.match_hypotheses)):
        if best is not None and best.selection <= params.match_recheck_m2:
            break  # before drawing the next candidate: its labelling costs a polyline fit
        labels, joints = next(it, (None, None))
        if labels is None:
            break
        key = labelling_key(labels)
        if key in seen:
            continue
        seen.add(key)
        fit, k = fit_one(labels, joints)
        n += k
        if best is None or fit.selection < best.selection:
            best, best_rank = fit, rank
    if best is None:
        raise ValueError("fit_ranked: no labelling to fit")
    return best, best_rank, n


#: :data:`_ANGLES` as index arrays: the joint, and its two neighbours.
_ANGLE_IDX = tuple(np.array(c) for c in zip(*((_J[j], _J[a], _J[b]) for j, (a, b) in _ANGLES.items())))


def interior_angles(positions: np.ndarray) -> dict[str, float]:
    """Interior angle (degrees, 180 = straight) at every inner joint of the body."""
    j, a, b = _ANGLE_IDX
    p = np.asarray(positions, float)
    u, v = p[a] - p[j], p[b] - p[j]
    nu, nv = np.sqrt((u * u).sum(axis=1)), np.sqrt((v * v).sum(axis=1))
    ok = (nu > 1e-9) & (nv > 1e-9)
    cos = (u * v).sum(axis=1) / np.where(ok, nu * nv, 1.0)
    deg = np.degrees(np.arccos(np.clip(cos, -1, 1)))
    return {n: float(d) for n, d, k in zip(_ANGLES, deg, ok) if k}


def body_fields(fit: FitResult, dims: BodyDims | None = None,
                offsets: dict | None = None) -> dict:
    """The RESULT.json frame fields of a body fit (docs/formats.md, "body mode").

    ``joints`` (20 names, metres; the inner joints through the joint regressor
    (:func:`volcap.body.regressor.regress_joints` with ``offsets``) when ``dims`` is
    given, else the fitted skeleton's; an extremity is its labelled branch's surface tip
    where :attr:`FitResult.tips` has one, else the capsule end), ``angles``
    (degrees), ``confidence`` (0-1 per
    joint), ``residual_m`` (RMS of the data residuals), ``sides`` (A/B label ->
    l/r), ``surface_tips`` (the extremities given as surface tips: the skeleton of
    ``pose`` ends at the capsule ends instead), and ``pose``: ``root_m`` and ``rotations``, bone name -> quaternion
    ``[w, x, y, z]`` of that bone's rotation in its parent bone's frame (``root``:
    the body frame in the world; rest offsets from the ``body`` record).
    """
    wxyz = matrix_to_quaternion(fit.pose.rotations)
    rots = {"root": np.round(wxyz[0], 6).tolist()}
    for j in range(1, len(JOINTS)):
        rots[BONE_NAMES[j]] = np.round(wxyz[j], 6).tolist()
    pos = np.array(fit.positions, float) if dims is None else regress_joints(fit.pose, dims, offsets)
    regressed = [] if dims is None else sorted(JOINT_OFFSETS_M if offsets is None else offsets)
    for n, p in fit.tips.items():
        pos[_J[n]] = p
    return {
        "joints": {n: [round(float(v), 5) for v in pos[i]] for i, n in enumerate(JOINTS)},
        "angles": {n: round(a, 2) for n, a in interior_angles(pos).items()},
        "confidence": {n: float(fit.confidence[i]) for i, n in enumerate(JOINTS)},
        "residual_m": round(float(fit.rms_m), 5),
        "sides": dict(fit.sides),
        "surface_tips": sorted(fit.tips),
        "regressed": regressed,
        "pose": {"root_m": [round(float(v), 5) for v in fit.pose.root_m], "rotations": rots,
                 "parents": {n: (JOINTS[PARENT[i]] if PARENT[i] >= 0 else None)
                             for i, n in enumerate(JOINTS)}},
    }


def pose_from_fields(fields: dict) -> Pose:
    """The fitted :class:`Pose` of a RESULT.json body-mode frame (the inverse of
    :func:`body_fields`' ``pose``, to the 6 decimals it keeps)."""
    rots = fields["pose"]["rotations"]
    wxyz = np.array([rots["root" if j == 0 else BONE_NAMES[j]] for j in range(len(JOINTS))], float)
    R = quaternion_to_matrix(wxyz)
    return Pose(np.asarray(fields["pose"]["root_m"], float), R)
