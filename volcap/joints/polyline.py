"""Polylines fitted to skeleton curves (paper section 2.4, Fig. 8).

The paper splits a part's curve recursively at the point farthest from the chord
(:func:`split_polyline`); :func:`fit_polyline` is the least-squares polyline with
anatomical priors on its vertices' arc-length fractions, which :mod:`volcap.joints.fit`
uses. Points are (n, 3) arrays in metres (or voxels: nothing here depends on the
unit except ``scale_m``).
"""

from __future__ import annotations

import numpy as np

from volcap.aot import kernels

__all__ = ["arc_length", "curve_length", "split_polyline", "line_costs", "line_costs_numpy",
           "fit_polyline", "interior_angles", "extend_end"]

_kern = kernels("volcap.joints._polyline_kernel")


def arc_length(points) -> np.ndarray:
    """Cumulative length along a curve from its first point: ``(n,)``, ``0`` first."""
    p = np.asarray(points, float)
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(p, axis=0), axis=1))])


def curve_length(points) -> float:
    """Total length of a curve (sum of its steps), metres; ``0`` for fewer than 2 points.

    The one length of a skeleton branch: the graph's ``length_m``
    (:mod:`volcap.skeleton.skeletonize`), the spur test and the join weights
    (:func:`volcap.joints.curves.branch_length_m`) all use it.
    """
    p = np.asarray(points, float).reshape(-1, 3)
    return float(_row_norms(p[1:] - p[:-1]).sum()) if len(p) > 1 else 0.0


def _row_norms(d: np.ndarray) -> np.ndarray:
    # np.linalg.norm(d, axis=1) is exactly sqrt(add.reduce(d * d, axis=1)) for real
    # rows; called directly, without its argument handling (a few per curve).
    return np.sqrt(np.add.reduce(d * d, axis=1))


def _seg_distance(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance of each point to the segment ``a``-``b`` (the chord)."""
    ab = b - a
    den = float(ab @ ab)
    if den <= 0.0:
        return np.linalg.norm(points - a, axis=1)
    t = np.clip((points - a) @ ab / den, 0.0, 1.0)
    return np.linalg.norm(points - (a + t[:, None] * ab), axis=1)


def split_polyline(points, n_segments: int) -> np.ndarray:
    """Recursive chord splitting of a curve into ``n_segments`` pieces (paper 2.4).

    Parameters
    ----------
    points : array_like (n, 3)
        Ordered curve points (metres or voxels).
    n_segments : int
        Wanted number of segments (Table 1 joint count).

    Returns
    -------
    ndarray of int
        Sorted indices of the polyline vertices into ``points``: ``0``, the
        split points, ``n - 1``. At each step the segment whose farthest
        interior point deviates most from its chord is split at that point
        (distance to the chord *segment*, so closed curves split too). Fewer
        than ``n_segments + 1`` indices are returned only when the curve has
        too few points.
    """
    pts = np.asarray(points, float)
    if pts.ndim != 2 or pts.shape[0] < 1:
        raise ValueError(f"points: expected an (n, 3) array, got shape {pts.shape}")
    if n_segments < 1:
        raise ValueError(f"n_segments: expected >= 1, got {n_segments}")
    cuts = [0, len(pts) - 1] if len(pts) > 1 else [0]
    while len(cuts) - 1 < n_segments:
        best = (-1.0, None)
        for s, e in zip(cuts[:-1], cuts[1:]):
            if e - s < 2:
                continue
            d = _seg_distance(pts[s + 1:e], pts[s], pts[e])
            i = int(np.argmax(d))
            if d[i] > best[0]:
                best = (float(d[i]), s + 1 + i)
        if best[1] is None:
            break
        cuts = sorted(cuts + [best[1]])
    return np.array(cuts, int)


def line_costs(pts: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Segment costs of the polyline fit (compiled kernel).

    ``C[a, b]`` is the weighted squared distance of points ``a+1 .. b-1`` to the
    line through points ``a`` and ``b`` (``w`` per point); infinity for ``b <= a``.
    """
    return _kern.line_costs(np.ascontiguousarray(pts, np.float64),
                                       np.ascontiguousarray(w, np.float64))


def line_costs_numpy(pts: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Prefix-sum NumPy form of :func:`line_costs` (the reference its kernel is tested on)."""
    n = len(pts)
    c1 = np.concatenate([[0.0], np.cumsum(w)])
    s1 = np.concatenate([np.zeros((1, 3)), np.cumsum(w[:, None] * pts, axis=0)])
    s2 = np.concatenate([np.zeros((1, 3, 3)),
                         np.cumsum(w[:, None, None] * pts[:, :, None] * pts[:, None, :], axis=0)])
    a = np.arange(n)[:, None]
    b = np.arange(n)[None, :]
    lo, hi = np.minimum(a + 1, n), np.maximum(b, a + 1)  # interior = [a+1, b)
    m = c1[hi] - c1[lo]
    m1 = s1[hi] - s1[lo]
    m2 = s2[hi] - s2[lo]
    pa = np.broadcast_to(pts[:, None, :], (n, n, 3))
    # second moment of q = p - p_a from prefix sums
    qq = (m2 - pa[..., :, None] * m1[..., None, :] - m1[..., :, None] * pa[..., None, :]
          + m[..., None, None] * pa[..., :, None] * pa[..., None, :])
    u = pts[None, :, :] - pts[:, None, :]
    nu = np.linalg.norm(u, axis=-1)
    u = np.where(nu[..., None] > 0, u / np.where(nu > 0, nu, 1.0)[..., None], 0.0)
    cost = np.trace(qq, axis1=-2, axis2=-1) - np.einsum("abi,abij,abj->ab", u, qq, u)
    cost = np.maximum(cost, 0.0)
    cost[b <= a] = np.inf
    return cost


def fit_polyline(points, n_segments: int, prior=None, *, scale_m: float = 0.02,
                 prior_sd=None) -> np.ndarray:
    r"""Least-deviation polyline through a curve, with a weak prior on its vertices.

    The robust form of the paper's polyline fit (section 2.4, Fig. 8): the
    vertices are chosen among the curve points, first and last fixed, by
    dynamic programming over all split indices, minimising

    .. math:: E = \sum_j w_j\, d_j^2 / h^2 + \sum_k (t_k - \mu_k)^2 / s^2

    where :math:`d_j` is the distance of curve point *j* to the line of the
    polyline segment it falls in, :math:`w_j` its share of the curve's arc
    length in units of ``scale_m`` (:math:`h`, the voxel pitch), :math:`t_k`
    the arc-length fraction of inner vertex *k* and :math:`\mu_k` its prior
    fraction (``prior[k]``; None = no prior). A clear corner (a bent elbow or
    knee) costs many :math:`h^2` of deviation when missed and wins over the
    prior; on a straight limb the deviation is flat and the prior places the
    joint where the body's proportions put it, instead of where voxel noise
    makes the largest chord deviation (the greedy split's failure).

    Parameters
    ----------
    points : array_like (n, 3)
        Ordered curve points (metres).
    n_segments : int
        Number of segments (Table 1 joint count).
    prior : sequence of float or None, optional
        ``n_segments + 1`` fractions (the first and last are ignored), or None.
    scale_m : float
        Deviation scale, metres (the voxel pitch).
    prior_sd : float or sequence of float, optional
        Standard deviation of the prior fractions (one for all, or per vertex);
        required with a ``prior`` (the joint fit passes
        :attr:`volcap.joints.params.JointFitParams.prior_sd`).

    Returns
    -------
    ndarray of int
        Sorted vertex indices into ``points`` (``0`` ... ``n - 1``); fewer than
        ``n_segments + 1`` only when the curve has too few points.

    References
    ----------
    Paper section 2.4 (polyline approximation, joint count of Table 1).
    """
    pts = np.asarray(points, float)
    if pts.ndim != 2 or pts.shape[0] < 1:
        raise ValueError(f"points: expected an (n, 3) array, got shape {pts.shape}")
    if n_segments < 1:
        raise ValueError(f"n_segments: expected >= 1, got {n_segments}")
    n = len(pts)
    if prior is not None and len(prior) != n_segments + 1:
        raise ValueError(f"prior: expected {n_segments + 1} fractions, got {len(prior)}")
    if prior is not None and prior_sd is None:
        raise ValueError("prior_sd: required with a prior")
    if n <= n_segments + 1:
        return np.arange(n)
    # The programme is compiled (it was two dozen small numpy calls per curve); the
    # prior's numbers are prepared here as Python floats, as numpy received them.
    mu = np.zeros(n_segments + 1)
    sd2 = np.ones(n_segments + 1)
    use = np.zeros(n_segments + 1, np.bool_)
    if prior is not None:
        for k in range(1, n_segments):
            if prior[k] is not None:
                sd = prior_sd[k] if np.ndim(prior_sd) else prior_sd
                mu[k], sd2[k], use[k] = float(prior[k]), float(sd) ** 2, True
    return _kern.fit_vertices(np.ascontiguousarray(pts, np.float64), float(scale_m),
                              float(scale_m) ** 2, mu, sd2, use)


def interior_angles(polyline) -> np.ndarray:
    """Interior angle (degrees) at every inner vertex of a polyline; 180 = straight."""
    p = np.asarray(polyline, float)
    if len(p) < 3:
        return np.zeros(0)
    u = p[:-2] - p[1:-1]
    v = p[2:] - p[1:-1]
    nu = _row_norms(u)
    nv = _row_norms(v)
    ok = (nu > 0) & (nv > 0)
    c = np.full(len(u), -1.0)  # a zero-length segment counts as straight
    if ok.any():
        with np.errstate(invalid="ignore", divide="ignore"):  # products underflowing to 0
            c[ok] = np.einsum("ij,ij->i", u, v)[ok] / (nu * nv)[ok]
    return np.degrees(np.arccos(np.clip(c, -1.0, 1.0)))


def extend_end(points, radius_m: float, n_back: int = 3) -> np.ndarray:
    """The curve's last point moved outward by ``radius_m`` along the curve's direction.

    Thinning stops about one local radius (the distance transform at the end
    point) short of the surface; this puts the end joint on the surface.

    Parameters
    ----------
    points : array_like (n, 3)
        Curve, the end to extend last.
    radius_m : float
        Local radius at the end (metres).
    n_back : int
        The direction is taken from the point ``n_back`` steps before the end.
    """
    p = np.asarray(points, float)
    if len(p) < 2:
        return p[-1].copy()
    d = p[-1] - p[max(0, len(p) - 1 - n_back)]
    n = float(np.linalg.norm(d))
    if n == 0.0:
        return p[-1].copy()
    return p[-1] + float(radius_m) * d / n
