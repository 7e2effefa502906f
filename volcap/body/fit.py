"""Fit the articulated body to one frame's labelled hull (Levenberg-Marquardt).

Our extension of the paper's section 2.4: instead of reading joints off the skeleton
polylines, the pose of :mod:`volcap.body.skeleton` (root position and orientation,
32 joint angles within limits) minimises, in the least-squares sense,

* hull voxels not explained by an allowed capsule: ``max(0, d - r)`` for the
  nearest capsule among those of the voxel's part label (merged labels allow the
  union of the parts they merge; :func:`volcap.body.data.allowed_bones`). The
  trunk's capsule has the flat section of a trunk
  (:func:`volcap.body.skeleton.section_excess`): a round one as wide as the trunk
  reaches 5 cm in front of the belly and explains a forearm lying on it;
* capsule axes outside the hull: ``max(0, f r - s)`` at samples along every axis,
  ``s`` the signed inside distance (``r`` the trunk's half depth);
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
from volcap.body.params import BodyFitParams
from volcap.body.skeleton import (
    DOF,
    END_BONES,
    JOINTS,
    PARENT,
    BodyDims,
    Pose,
    capsules,
    clamp_pose,
    section_excess,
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
    selection : float
        The cost by which the frame's hypotheses were compared (fit cost plus the
        feet term, m^2, :func:`volcap.body.frame.best_fit`); NaN for a fit that was
        not compared.
    data_ss : float
        The part of ``cost`` from the data residuals (voxel, inside, skeleton), m^2:
        ``cost`` without the priors.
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
    selection: float = float("nan")
    data_ss: float = float("nan")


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
              prior: dict | None = None, jacobian: bool = True, prior_weight: dict | None = None,
              sections: np.ndarray | None = None):
    """Weighted residuals (metres) of a pose and, with ``jacobian``, their Jacobian.

    Parameters
    ----------
    pose, offsets, radii
        The body (:func:`volcap.body.skeleton.rest_offsets`, ``BodyDims.radii()``).
    sections : ndarray (20, 3), optional
        ``BodyDims.sections()``: bones whose section is not round explain voxels by
        :func:`volcap.body.skeleton.section_excess` and hold their axis inside the hull
        by their half depth; None: every capsule round (``radii``).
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

    flat = _flat_bones(sections)
    x = data.voxels
    if len(x):
        c, d = _seg_closest(x, a, b)
        excess = d - rseg[None]
        cc = c.copy()
        n = (x[:, None, :] - c) / np.maximum(d, 1e-9)[..., None]
        for j in flat:
            # the residual moves along its gradient through the voxel (the same line)
            excess[:, j - 1], n[:, j - 1] = section_excess(x, a[j - 1], b[j - 1], W[j],
                                                           sections[j])
            cc[:, j - 1] = x
        eff = np.where(allowed_vox, excess, np.inf)
        s = np.argmin(eff, axis=1)
        ar = np.arange(len(x))
        rv = np.maximum(eff[ar, s], 0.0)
        w = params.w_voxel / np.sqrt(len(x))
        rs.append(w * rv)
        if jacobian:
            Jv = -_point_jac(cc[ar, s], bone_joint[s], n[ar, s], pos, W, axes, piv) * w
            Jv[rv <= 0] = 0.0
            Js.append(Jv)

    k = max(1, params.axis_samples)
    t = (np.arange(k) + 0.5) / k
    y = (a[:, None, :] + t[None, :, None] * (b - a)[:, None, :]).reshape(-1, 3)
    yj = np.repeat(bone_joint, k)
    sd, grad = signed_inside(data, y)
    depth = rseg if sections is None else np.minimum(sections[1:, 0], sections[1:, 1])
    ri = np.maximum(params.inside_fraction * np.repeat(depth, k) - sd, 0.0)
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


def _flat_bones(sections: np.ndarray | None) -> list[int]:
    """Joints whose bone's section is not round (half width, half depth, offset)."""
    if sections is None:
        return []
    return [int(j) for j in np.flatnonzero((sections[:, 0] != sections[:, 1])
                                           | (sections[:, 2] != 0)) if j > 0]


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


@lru_cache(maxsize=64)
def _body_arrays(dims: BodyDims) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rest offsets, radii and sections of a body (memoised: every start of every frame
    asks; shared, so not to be written; writable because the compiled kernels' signatures
    say so)."""
    return rest_offsets(dims), dims.radii(), dims.sections()


@lru_cache(maxsize=64)
def _weights(params: BodyFitParams) -> np.ndarray:
    """The kernel's term weights of ``params`` (memoised like :func:`_body_arrays`)."""
    return np.array([params.w_voxel, params.w_inside, params.w_skeleton, params.w_prior,
                     params.inside_fraction])


def _fit_compiled(pose: Pose, offsets, radii, sections, data: FrameData, sides: dict,
                  params: BodyFitParams, prior: dict | None, prior_weight: dict | None = None,
                  restarts: int = 0):
    parent, end, dj, da, tree, kind, locked, limit, hax, hsign, lo, hi, twist = _TREE
    table = _allowed_table(tuple(data.labels), tuple(sorted(sides.items())))
    gd = data.grouped
    idx = np.array(sorted(prior), np.int64) if prior else np.zeros(0, np.int64)
    tgt = np.array([prior[i] for i in idx], float).reshape(-1, 3) if prior else np.zeros((0, 3))
    pw = _prior_weights(idx, params, prior_weight)
    root, rots, cost, rms, dss, it, nev, pos, conf = _kern.lm_fit_kernel(
        np.asarray(pose.root_m, float), np.ascontiguousarray(pose.rotations, float), offsets,
        radii, sections, parent, end, dj, da, tree, kind, locked, limit, hax, hsign, lo, hi,
        twist,
        gd.voxels, gd.vstart, gd.skel, gd.kstart, table, gd.inside_m, gd.origin,
        float(data.pitch), gd.vsorted, idx, tgt, pw, _weights(params),
        int(max(1, params.axis_samples)), int(params.iterations), float(params.damping),
        float(params.tol), int(restarts), _CONF_T)
    return (Pose(root, rots), pos, float(cost), float(rms), float(dss), np.round(conf, 3), int(it),
            int(nev))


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
        rest_offsets(dims), dims.radii(), dims.sections(), parent, end, dj, da, tree,
        gd.voxels, gd.vstart,
        gd.skel, gd.kstart, table, gd.inside_m, gd.origin, float(data.pitch), gd.vsorted, idx, tgt,
        _prior_weights(idx, params), w, int(max(1, params.axis_samples)), np.inf)
    return float(cost), A, g


def fit_pose(init: Pose, dims: BodyDims, data: FrameData, sides: dict,
             params: BodyFitParams | None = None, prior: dict | None = None, *,
             compiled: bool = True, prior_weight: dict | None = None,
             restarts: int = 0) -> FitResult:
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
    restarts : int
        Fit again from where the fit stopped (fresh damping), up to this many times
        while that lowers the cost; the result is the last fit kept.

    Returns
    -------
    FitResult

    References
    ----------
    Paper section 2.4 (the joints this replaces); Mikic et al., "Human body model
    acquisition and tracking using voxel data", IJCV 2003 (body model fitted to voxels).
    """
    params = params or BodyFitParams()
    offsets, radii, sections = _body_arrays(dims)
    if compiled:
        pose, pos, cost, rms, dss, conf, it, nev = _fit_compiled(
            init, offsets, radii, sections, data, sides, params, prior, prior_weight, restarts)
        return FitResult(pose, pos, cost, rms, conf, it, dict(sides), evaluations=nev,
                         data_ss=dss)
    fit = _fit_numpy(init, offsets, radii, sections, dims, data, sides, params, prior,
                     prior_weight)
    for _ in range(restarts):
        again = _fit_numpy(fit.pose, offsets, radii, sections, dims, data, sides, params, prior,
                           prior_weight)
        if again.cost >= fit.cost:
            break
        fit = again
    return fit


def _fit_numpy(init: Pose, offsets, radii, sections, dims: BodyDims, data: FrameData,
               sides: dict, params: BodyFitParams, prior: dict | None,
               prior_weight: dict | None) -> FitResult:
    """:func:`fit_pose`'s iteration in numpy through :func:`residuals`."""
    av, ak = data.allowed(sides)
    pose = clamp_pose(init)
    r, J, nd = residuals(pose, offsets, radii, data, av, ak, params, prior,
                         prior_weight=prior_weight, sections=sections)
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
                                   prior_weight=prior_weight, sections=sections)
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
                     conf, it, dict(sides), data_ss=float(rd @ rd))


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

