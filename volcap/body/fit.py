"""Fit the articulated body to one frame's labelled hull (Levenberg-Marquardt).

Our extension of the paper's section 2.4: instead of reading joints off the skeleton
polylines, the pose of :mod:`volcap.body.skeleton` (root position and orientation,
32 joint angles within limits) minimises, in the least-squares sense,

* hull voxels not explained by an allowed capsule: ``max(0, d - r)`` for the
  nearest capsule among those of the voxel's part label (merged labels allow the
  union of the parts they merge; :func:`volcap.body.data.allowed_bones`);
* capsule axes outside the hull: ``max(0, f r - s)`` at samples along every axis,
  ``s`` the signed inside distance;
* labelled skeleton points away from the axis of an allowed bone (the skeleton
  polylines as axis attractors);
* joint positions away from the paper's polyline joints (a weak prior where they
  exist), and joint limits (projection after every step, :func:`clamp_pose`).

The Jacobian is analytic: every degree of freedom is a rotation about a world axis
through the bone's start (or a root translation), so a point ``x`` moved by it has
velocity ``w x (x - pivot)``; the nearest-point distances differentiate by the
envelope theorem.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from volcap.aot import kernels
from volcap.body.data import FrameData, allowed_bones, signed_inside
from volcap.body.skeleton import (
    DOF,
    END_BONES,
    JOINTS,
    PARENT,
    BodyDims,
    Pose,
    capsules,
    clamp_pose,
    forward_kinematics,
    limit_arrays,
    rest_offsets,
    rotation_about,
)

__all__ = ["BodyFitParams", "FitResult", "fit_pose", "residuals", "ANCESTORS"]

_kern = kernels("volcap.body._fit_kernel")

_N = len(JOINTS)


def _ancestors() -> np.ndarray:
    a = np.zeros((_N, _N), bool)  # a[j, k]: k is j or an ancestor of j
    for j in range(_N):
        k = j
        while k >= 0:
            a[j, k] = True
            k = PARENT[k]
    return a


#: ``ANCESTORS[j, k]``: joint ``k``'s rotation moves joint ``j`` (``k`` is ``j`` or above it).
ANCESTORS = _ancestors()
#: (joint, local axis) of every rotational degree of freedom after the root's six.
_DOFS = tuple((d.joint, ax) for d in DOF for ax in d.axes)
N_PARAMS = 6 + len(_DOFS)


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
        two; train/ 05_02: the right start among the four in 9 of 12 frames).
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
        Also fit each facing with the legs' sides exchanged (six starts). Off: on the
        same train/ frames the lowest cost then picks wrong legs (MPJPE 86.5 -> 104.5 mm).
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
    arm_hypotheses: bool = True
    resolve_sides: bool = False
    w_feet: float = 1.0
    feet_recheck_m2: float = 8e-4
    restarts: int = 1
    w_unseen: float = 1.0
    surface_tips: bool = True
    leg_hypotheses: bool = False


@dataclass(frozen=True, eq=False)
class FitResult:
    """The fitted pose of one frame.

    Attributes
    ----------
    pose : Pose
    positions : ndarray (20, 3)
        World joint positions, metres (:data:`volcap.body.skeleton.JOINTS` order).
    cost : float
        Final sum of squared weighted residuals (m^2).
    rms_m : float
        Root mean square of the data residuals (voxel, inside, skeleton), metres.
    confidence : ndarray (20,)
        Per joint, 0-1: how much of its bone lies inside the hull and is supported
        by skeleton points of its part.
    iterations : int
    sides : dict
        The A/B -> l/r assignment of the hypothesis.
    evaluations : int
        How many times the residuals were evaluated (iterations plus rejected steps).
    tips : dict
        Extremity name (``head_top``, ``hand_l``, ...) -> the surface point (metres) of
        the labelled branch's free end that the fitted limb corresponds to
        (:func:`volcap.body.frame.surface_tips`); the frame's output takes these
        instead of the capsule ends. Empty: the capsule ends stand.
    """

    pose: Pose
    positions: np.ndarray
    cost: float
    rms_m: float
    confidence: np.ndarray
    iterations: int
    sides: dict
    evaluations: int = 0
    tips: dict = field(default_factory=dict)


def _seg_closest(x, a, b):
    """Closest points of segments (s) to points (n): returns c (n, s, 3), d (n, s)."""
    ab = b - a
    L2 = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-12)
    t = np.clip(np.einsum("nsk,sk->ns", x[:, None, :] - a[None], ab) / L2, 0.0, 1.0)
    c = a[None] + t[..., None] * ab[None]
    d = np.linalg.norm(x[:, None, :] - c, axis=2)
    return c, d


def _dof_axes(pos, W):
    """World axes (P-6, 3) and pivots (P-6, 3) of the rotational degrees of freedom."""
    axes = np.array([W[j][:, ax] for j, ax in _DOFS]) if _DOFS else np.zeros((0, 3))
    piv = np.array([pos[PARENT[j]] for j, _ in _DOFS]) if _DOFS else np.zeros((0, 3))
    return axes, piv


def _point_jac(x, joint, n, pos, W, axes, piv):
    """d(n . x)/d(params) for points ``x`` (k, 3) rigidly attached to ``joint`` (k,)."""
    k = len(x)
    J = np.zeros((k, N_PARAMS))
    J[:, 0:3] = n
    rel0 = x - pos[0]
    J[:, 3:6] = np.cross(rel0, n)  # n . (e_i x rel) = e_i . (rel x n)
    if _DOFS:
        jj = np.array([j for j, _ in _DOFS])
        mask = ANCESTORS[joint][:, jj]  # (k, D)
        v = np.cross(axes[None, :, :], x[:, None, :] - piv[None, :, :])  # (k, D, 3)
        J[:, 6:] = np.einsum("kdi,ki->kd", v, n) * mask
    return J


def residuals(pose: Pose, offsets: np.ndarray, radii: np.ndarray, data: FrameData,
              allowed_vox: np.ndarray, allowed_skel: np.ndarray, params: BodyFitParams,
              prior: dict | None = None, jacobian: bool = True, prior_weight: dict | None = None):
    """Weighted residuals (metres) of a pose and, with ``jacobian``, their Jacobian.

    Parameters
    ----------
    pose, offsets, radii
        The body (:func:`volcap.body.skeleton.rest_offsets`, ``BodyDims.radii()``).
    data : FrameData
    allowed_vox, allowed_skel : ndarray (n, 19), (m, 19) bool
        :meth:`FrameData.allowed` for the hypothesis' sides.
    params : BodyFitParams
    prior : dict, optional
        Joint index -> target position (metres) of the weak polyline prior.
    prior_weight : dict, optional
        Joint index -> factor of that joint's prior instead of the default (``w_tip``
        at the extremities, 1 elsewhere).

    Returns
    -------
    r : ndarray (k,)
    J : ndarray (k, 38) or None
    n_data : int
        How many of the residuals are data terms (the rest are the prior).
    """
    pos, W = forward_kinematics(pose, offsets)
    a, b = capsules(pos, radii)
    rseg = radii[1:]
    bone_joint = np.arange(1, _N)
    axes, piv = _dof_axes(pos, W)
    rs, Js = [], []

    x = data.voxels
    if len(x):
        c, d = _seg_closest(x, a, b)
        eff = np.where(allowed_vox, d - rseg[None], np.inf)
        s = np.argmin(eff, axis=1)
        ar = np.arange(len(x))
        rv = np.maximum(eff[ar, s], 0.0)
        w = params.w_voxel / np.sqrt(len(x))
        rs.append(w * rv)
        if jacobian:
            cc = c[ar, s]
            n = (x - cc) / np.maximum(d[ar, s], 1e-9)[:, None]
            Jv = -_point_jac(cc, bone_joint[s], n, pos, W, axes, piv) * w
            Jv[rv <= 0] = 0.0
            Js.append(Jv)

    k = max(1, params.axis_samples)
    t = (np.arange(k) + 0.5) / k
    y = (a[:, None, :] + t[None, :, None] * (b - a)[:, None, :]).reshape(-1, 3)
    yj = np.repeat(bone_joint, k)
    sd, grad = signed_inside(data, y)
    ri = np.maximum(params.inside_fraction * np.repeat(rseg, k) - sd, 0.0)
    w = params.w_inside / np.sqrt(len(y))
    rs.append(w * ri)
    if jacobian:
        Ji = -_point_jac(y, yj, grad, pos, W, axes, piv) * w
        Ji[ri <= 0] = 0.0
        Js.append(Ji)

    p = data.skel
    if len(p):
        c, d = _seg_closest(p, a, b)
        eff = np.where(allowed_skel, d, np.inf)
        s = np.argmin(eff, axis=1)
        ar = np.arange(len(p))
        rk = eff[ar, s]
        w = params.w_skeleton / np.sqrt(len(p))
        rs.append(w * rk)
        if jacobian:
            cc = c[ar, s]
            n = (p - cc) / np.maximum(rk, 1e-9)[:, None]
            Js.append(-_point_jac(cc, bone_joint[s], n, pos, W, axes, piv) * w)
    n_data = int(sum(len(r) for r in rs))

    if prior:
        idx = np.array(sorted(prior))
        tgt = np.array([prior[i] for i in idx])
        w = (params.w_prior * _prior_weights(idx, params, prior_weight) / np.sqrt(len(idx)))[:, None]
        rs.append(((pos[idx] - tgt) * w).reshape(-1))
        if jacobian:
            for ax in range(3):
                e = np.zeros((len(idx), 3))
                e[:, ax] = 1.0
                Js.append(_point_jac(pos[idx], idx, e, pos, W, axes, piv) * w)
            Jp = np.stack(Js[-3:], axis=1).reshape(-1, N_PARAMS)
            del Js[-3:]
            Js.append(Jp)
    r = np.concatenate(rs)
    J = np.concatenate(Js) if jacobian else None
    return r, J, n_data


def _step(pose: Pose, delta: np.ndarray) -> Pose:
    rot = pose.rotations.copy()
    rot[0] = rotation_about(delta[3:6], float(np.linalg.norm(delta[3:6]))) @ rot[0]
    acc: dict[int, np.ndarray] = {}
    for (j, ax), v in zip(_DOFS, delta[6:]):
        acc.setdefault(j, np.zeros(3))[ax] += v
    for j, v in acc.items():
        rot[j] = rot[j] @ rotation_about(v, float(np.linalg.norm(v)))
    return clamp_pose(Pose(pose.root_m + delta[0:3], rot))


def _limit_arrays():
    kind, locked, limit, hax, hsign, lo, hi, twist = limit_arrays()
    end = np.zeros(_N, np.bool_)
    end[list(END_BONES)] = True
    # the parameters that move each joint, ascending: the root's six, then its ancestors' axes
    chain = np.zeros((_N, N_PARAMS), np.int64)
    chain_n = np.zeros(_N, np.int64)
    for j in range(_N):
        ids = list(range(6)) + [6 + d for d, (k, _) in enumerate(_DOFS) if ANCESTORS[j, k]]
        chain[j, :len(ids)] = ids
        chain_n[j] = len(ids)
    # groups: the root and every joint with degrees of freedom, parents first; a point
    # belongs to the deepest group that moves it (volcap.body._fit_kernel)
    group_joint = [0] + [d.joint for d in DOF]
    joint_group = np.zeros(_N, np.int64)
    for j in range(_N):
        k = j
        while k > 0 and k not in group_joint:
            k = PARENT[k]
        joint_group[j] = group_joint.index(k)
    group_parent = np.array([-1] + [joint_group[PARENT[j]] for j in group_joint[1:]], np.int64)
    assert all(group_parent[g] < g for g in range(1, len(group_joint)))
    param_joint = np.array([0] * 6 + [j for j, _ in _DOFS], np.int64)
    tree = (chain, chain_n, joint_group, group_parent, joint_group[param_joint], param_joint)
    return (np.array(PARENT, np.int64), end, np.array([j for j, _ in _DOFS], np.int64),
            np.array([a for _, a in _DOFS], np.int64), tree, kind, locked, limit, hax,
            hsign, lo, hi, twist)


#: The kinematic tree and its limits as the arrays the compiled kernel takes.
_TREE = _limit_arrays()


#: Free extremities: their polyline joints are tips on the hull's surface.
_TIPS = frozenset(JOINTS.index(n) for n in ("head_top", "hand_l", "hand_r", "foot_l", "foot_r"))


def _prior_weights(idx: np.ndarray, params: BodyFitParams, factors: dict | None = None) -> np.ndarray:
    factors = factors or {}
    return np.array([factors.get(int(i), params.w_tip if int(i) in _TIPS else 1.0) for i in idx],
                    float)


@lru_cache(maxsize=512)
def _allowed_table(labels: tuple, sides: tuple) -> np.ndarray:
    """(len(labels), 19) bool: :func:`allowed_bones` of every label (memoised: pure and
    asked for by every start of every frame)."""
    table = np.stack([allowed_bones(lab, dict(sides)) for lab in labels])
    table.setflags(write=False)
    return table


def _fit_compiled(pose: Pose, offsets, radii, data: FrameData, sides: dict, params: BodyFitParams,
                  prior: dict | None, prior_weight: dict | None = None):
    parent, end, dj, da, tree, kind, locked, limit, hax, hsign, lo, hi, twist = _TREE
    table = _allowed_table(tuple(data.labels), tuple(sorted(sides.items())))
    gd = data.grouped
    idx = np.array(sorted(prior), np.int64) if prior else np.zeros(0, np.int64)
    tgt = np.array([prior[i] for i in idx], float).reshape(-1, 3) if prior else np.zeros((0, 3))
    pw = _prior_weights(idx, params, prior_weight)
    w = np.array([params.w_voxel, params.w_inside, params.w_skeleton, params.w_prior,
                  params.inside_fraction])
    root, rots, cost, rms, it, nev = _kern.lm_fit_kernel(
        np.asarray(pose.root_m, float), np.ascontiguousarray(pose.rotations, float), offsets,
        radii, parent, end, dj, da, tree, kind, locked, limit, hax, hsign, lo, hi, twist,
        gd.voxels, gd.vstart, gd.skel, gd.kstart, table, gd.inside_m, gd.origin,
        float(data.pitch), gd.vsorted, idx, tgt, pw, w, int(max(1, params.axis_samples)),
        int(params.iterations), float(params.damping), float(params.tol))
    pos, conf = _kern.confidence_kernel(root, rots, offsets, radii, parent, end, gd.skel, gd.kstart,
                                  table, gd.inside_m, gd.origin, float(data.pitch), gd.vsorted,
                                  _CONF_T)
    return Pose(root, rots), pos, float(cost), float(rms), np.round(conf, 3), int(it), int(nev)


def _normal_equations(pose: Pose, dims: BodyDims, data: FrameData, sides: dict,
                      params: BodyFitParams, prior: dict | None = None):
    """Cost, J^T J and J^T r of the compiled kernel at ``pose`` (for checks against
    :func:`residuals`)."""
    parent, end, dj, da, tree, kind, locked, limit, hax, hsign, lo, hi, twist = _TREE
    table = _allowed_table(tuple(data.labels), tuple(sorted(sides.items())))
    gd = data.grouped
    idx = np.array(sorted(prior), np.int64) if prior else np.zeros(0, np.int64)
    tgt = np.array([prior[i] for i in idx], float).reshape(-1, 3) if prior else np.zeros((0, 3))
    w = np.array([params.w_voxel, params.w_inside, params.w_skeleton, params.w_prior,
                  params.inside_fraction])
    cost, _, _, A, g = _kern.normal_eq_kernel(
        np.asarray(pose.root_m, float), np.ascontiguousarray(pose.rotations, float),
        rest_offsets(dims), dims.radii(), parent, end, dj, da, tree, gd.voxels, gd.vstart,
        gd.skel, gd.kstart, table, gd.inside_m, gd.origin, float(data.pitch), gd.vsorted, idx, tgt,
        _prior_weights(idx, params), w, int(max(1, params.axis_samples)), np.inf)
    return float(cost), A, g


def fit_pose(init: Pose, dims: BodyDims, data: FrameData, sides: dict,
             params: BodyFitParams | None = None, prior: dict | None = None, *,
             compiled: bool = True, prior_weight: dict | None = None) -> FitResult:
    """Levenberg-Marquardt from ``init`` (module docstring).

    Parameters
    ----------
    init : Pose
        Start pose (from the polyline joints, :func:`volcap.body.sides.initial_poses`,
        or the previous frame's fit).
    dims : BodyDims
    data : FrameData
    sides : dict
        A/B limb instance -> ``"l"``/``"r"`` (which bones a label allows).
    params : BodyFitParams, optional
    prior : dict, optional
        Joint index -> target position of the weak prior.
    prior_weight : dict, optional
        Joint index -> factor of its prior (default: ``w_tip`` at the extremities, 1
        elsewhere).
    compiled : bool
        Run the numba kernel (default); False runs the same iteration in numpy
        through :func:`residuals` (the readable reference, ~100x slower).

    Returns
    -------
    FitResult

    References
    ----------
    Paper section 2.4 (the joints this replaces); Mikic et al., "Human body model
    acquisition and tracking using voxel data", IJCV 2003 (body model fitted to voxels).
    """
    params = params or BodyFitParams()
    offsets = rest_offsets(dims)
    radii = dims.radii()
    if compiled:
        pose, pos, cost, rms, conf, it, nev = _fit_compiled(init, offsets, radii, data, sides,
                                                            params, prior, prior_weight)
        return FitResult(pose, pos, cost, rms, conf, it, dict(sides), evaluations=nev)
    av, ak = data.allowed(sides)
    pose = clamp_pose(init)
    r, J, nd = residuals(pose, offsets, radii, data, av, ak, params, prior,
                         prior_weight=prior_weight)
    cost = float(r @ r)
    lam = params.damping
    it = 0
    for it in range(1, params.iterations + 1):
        A = J.T @ J
        g = J.T @ r
        improved = False
        for _ in range(4):
            M = A + lam * (np.diag(np.diag(A)) + 1e-6 * np.eye(len(A)))
            try:
                delta = np.linalg.solve(M, -g)
            except np.linalg.LinAlgError:
                lam *= 10
                continue
            cand = _step(pose, delta)
            r2, J2, nd = residuals(cand, offsets, radii, data, av, ak, params, prior,
                                   prior_weight=prior_weight)
            c2 = float(r2 @ r2)
            if c2 < cost:
                rel = (cost - c2) / max(cost, 1e-12)
                pose, r, J, cost = cand, r2, J2, c2
                lam = max(lam / 3, 1e-6)
                improved = True
                break
            lam *= 5
        if not improved or rel < params.tol:
            break
    pos, _ = forward_kinematics(pose, offsets)
    conf = _confidence(pos, radii, data, ak, dims)
    rd = r[:nd]
    return FitResult(pose, pos, cost, float(np.sqrt(np.mean(rd ** 2) * 3)) if nd else 0.0,
                     conf, it, dict(sides))


#: Where along each bone's axis the confidence samples the hull (fractions).
_CONF_T = np.linspace(0.1, 0.9, 5)


def _confidence(pos, radii, data: FrameData, allowed_skel, dims) -> np.ndarray:
    """Per joint: share of its bone's axis inside the hull, halved without skeleton support."""
    a, b = capsules(pos, radii)
    t = _CONF_T
    y = (a[:, None, :] + t[None, :, None] * (b - a)[:, None, :]).reshape(-1, 3)
    s, _ = signed_inside(data, y)
    inside = (s > -data.pitch).reshape(len(a), -1).mean(axis=1)
    support = np.ones(len(a))
    if len(data.skel):
        _, d = _seg_closest(data.skel, a, b)
        eff = np.where(allowed_skel, d, np.inf)
        near = np.bincount(np.argmin(eff, axis=1), minlength=len(a))
        support = np.where(near > 0, 1.0, 0.5)
    conf = np.ones(_N)
    conf[1:] = inside * support
    conf[0] = float(np.mean(conf[[1, 5, 9]]))
    return np.round(conf, 3)

