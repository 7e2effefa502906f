"""Compiled kernels of the polyline fit (volcap.joints.fit, paper section 2.4).

The segment deviation costs and the dynamic programme over the vertex indices.
"""

from __future__ import annotations

import numpy as np

from volcap.jit import njit


@njit(cache=True)
def line_costs(pts, w):  # pragma: no cover - compiled
    """C[a, b] = sum over a < j < b of w_j * (squared distance of p_j to the line a-b).

    Infinity for b <= a. A zero-length chord measures distances to the point p_a.
    """
    n = pts.shape[0]
    out = np.full((n, n), np.inf)
    for a in range(n):
        out[a, a] = np.inf
        for b in range(a + 1, n):
            ux = pts[b, 0] - pts[a, 0]
            uy = pts[b, 1] - pts[a, 1]
            uz = pts[b, 2] - pts[a, 2]
            nu = np.sqrt(ux * ux + uy * uy + uz * uz)
            if nu > 0:
                ux /= nu
                uy /= nu
                uz /= nu
            c = 0.0
            for j in range(a + 1, b):
                qx = pts[j, 0] - pts[a, 0]
                qy = pts[j, 1] - pts[a, 1]
                qz = pts[j, 2] - pts[a, 2]
                t = qx * ux + qy * uy + qz * uz
                d = qx * qx + qy * qy + qz * qz - t * t
                c += w[j] * (d if d > 0 else 0.0)
            out[a, b] = c
    return out


@njit(cache=True)
def fit_vertices(pts, scale, scale2, prior, sd2, use_prior):  # pragma: no cover - compiled
    """Vertex indices of the least-cost polyline: the whole programme of fit_polyline.

    ``scale2`` is ``scale ** 2`` as Python computed it. ``K = len(prior) - 1``
    segments through ``n > K + 1`` points; vertex k (0 < k < K)
    pays ``(frac - prior[k])**2 / sd2[k]`` when ``use_prior[k]``. Every float is
    computed in numpy's order (step lengths summed x, y, z; cumulative arc; weights
    ``(left + right) / 2 / scale``), so the indices are numpy's. Returns the K + 1
    indices, first 0 and last n - 1. Each step takes, per end point b, the first a
    of least ``best[a] + cost[a, b]`` (np.argmin's choice, a NaN first).
    """
    n = pts.shape[0]
    n_seg = prior.shape[0] - 1
    step = np.empty(n - 1)
    for i in range(n - 1):
        dx = pts[i + 1, 0] - pts[i, 0]
        dy = pts[i + 1, 1] - pts[i, 1]
        dz = pts[i + 1, 2] - pts[i, 2]
        step[i] = np.sqrt(dx * dx + dy * dy + dz * dz)
    arc = np.empty(n)
    arc[0] = 0.0
    for i in range(n - 1):
        arc[i + 1] = arc[i] + step[i] if i > 0 else step[0]
    total = arc[n - 1]
    frac = np.empty(n)
    if total > 0:
        for i in range(n):
            frac[i] = arc[i] / total
    else:  # np.linspace(0, 1, n)
        d = 1.0 / (n - 1)
        for i in range(n):
            frac[i] = i * d + 0.0
        frac[n - 1] = 1.0
    w = np.empty(n)
    for i in range(n):
        left = step[i] if i < n - 1 else 0.0
        right = step[i - 1] if i > 0 else 0.0
        w[i] = (left + right) / 2 / scale
    cost = line_costs(pts, w)
    for a in range(n):
        for b in range(n):
            cost[a, b] = cost[a, b] / scale2
    best = np.full(n, np.inf)
    best[0] = 0.0
    new = np.empty(n)
    back = np.empty((n_seg, n), np.int64)
    for k in range(1, n_seg + 1):
        for b in range(n):
            arg = 0
            m = best[0] + cost[0, b]
            if not np.isnan(m):
                for a in range(1, n):
                    t = best[a] + cost[a, b]
                    if np.isnan(t):
                        arg = a
                        m = t
                        break
                    if t < m:
                        arg = a
                        m = t
            back[k - 1, b] = arg
            if k < n_seg and use_prior[k]:
                t = frac[b] - prior[k]
                m = m + t * t / sd2[k]
            new[b] = m
        for b in range(n):
            best[b] = new[b]
    idx = np.empty(n_seg + 1, np.int64)
    idx[n_seg] = n - 1
    for k in range(n_seg - 1, -1, -1):
        idx[k] = back[k, idx[k + 1]]
    return idx
