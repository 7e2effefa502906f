"""Compiled kernel of the polyline fit (volcap.joints.fit): segment deviation costs."""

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
