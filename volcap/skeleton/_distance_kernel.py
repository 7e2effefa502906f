"""Compiled kernels of :mod:`volcap.skeleton.distance` (paper section 2.2).

Meijster, Roerdink and Hesselink's separable exact squared distance transform
(``sqedt3``) and the windowed scan that is faster on thin bodies
(``sqedt_window``), both in integers on the occupied box.
"""

from __future__ import annotations

import numpy as np

from volcap.jit import njit

__all__ = ["sqedt3", "sqedt_window"]


@njit(cache=True)
def _line_edt(f, out, buf_s, buf_t):
    # Meijster's second phase on one line ``f`` (squared distances of the
    # previous axes, with virtual background sites f=0 at both ends): lower
    # envelope of the parabolas (x - u)^2 + f[u], exact in integers.
    m = f.shape[0]
    q = 0
    buf_s[0] = 0
    buf_t[0] = 0
    for u in range(1, m):
        while q >= 0:
            a = buf_t[q] - buf_s[q]
            b = buf_t[q] - u
            if a * a + f[buf_s[q]] > b * b + f[u]:
                q -= 1
            else:
                break
        if q < 0:
            q = 0
            buf_s[0] = u
        else:
            i = buf_s[q]
            w = 1 + (u * u - i * i + f[u] - f[i]) // (2 * (u - i))
            if w < m:
                q += 1
                buf_s[q] = u
                buf_t[q] = w
    for u in range(m - 1, -1, -1):
        d = u - buf_s[q]
        out[u] = d * d + f[buf_s[q]]
        if u == buf_t[q]:
            q -= 1


@njit(cache=True)
def sqedt3(occ):
    nx, ny, nz = occ.shape
    d = np.empty((nx, ny, nz), np.int64)
    # Phase 1 along z: squared 1-D distance to background, outside the box = background.
    _pass_z(occ, d)
    # Phases along y then x; each line padded with one background site per end.
    n = max(nx, ny) + 2
    f = np.zeros(n, np.int64)
    out = np.zeros(n, np.int64)
    bs = np.zeros(n, np.int64)
    bt = np.zeros(n, np.int64)
    for i in range(nx):
        for k in range(nz):
            f[0] = 0
            f[ny + 1] = 0
            for j in range(ny):
                f[j + 1] = d[i, j, k]
            _line_edt(f[:ny + 2], out[:ny + 2], bs, bt)
            for j in range(ny):
                d[i, j, k] = out[j + 1]
    for j in range(ny):
        for k in range(nz):
            f[0] = 0
            f[nx + 1] = 0
            for i in range(nx):
                f[i + 1] = d[i, j, k]
            _line_edt(f[:nx + 2], out[:nx + 2], bs, bt)
            for i in range(nx):
                d[i, j, k] = out[i + 1] if occ[i, j, k] else 0
    return d.astype(np.int32)


@njit(cache=True)
def _pass_z(occ, d):
    nx, ny, nz = occ.shape
    gmax = 0
    for i in range(nx):
        for j in range(ny):
            g = 0
            for k in range(nz):
                g = g + 1 if occ[i, j, k] else 0
                d[i, j, k] = g
            g = 0
            for k in range(nz - 1, -1, -1):
                g = g + 1 if occ[i, j, k] else 0
                if g < d[i, j, k]:
                    d[i, j, k] = g
                if d[i, j, k] > gmax:
                    gmax = d[i, j, k]
                d[i, j, k] = d[i, j, k] * d[i, j, k]
    return gmax


@njit(cache=True)
def _window_pass(f, h, axis):
    # h[u] = min over u' of (u - u')^2 + f[u'] along ``axis``, outside = 0.
    # Terms with (u - u')^2 >= the best so far cannot win, so each voxel looks
    # only sqrt(its distance) voxels each way: O(N * R), cache-friendly because
    # the innermost loop runs along the contiguous axis.
    nx, ny, nz = f.shape
    n = f.shape[axis]
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                best = f[i, j, k]
                u = i if axis == 0 else j
                du = 1
                while du * du < best:
                    dd = du * du
                    lo = u - du
                    hi = u + du
                    if lo < 0 or hi >= n:
                        best = dd
                        break
                    if axis == 0:
                        a = f[lo, j, k]
                        b = f[hi, j, k]
                    else:
                        a = f[i, lo, k]
                        b = f[i, hi, k]
                    if b < a:
                        a = b
                    if dd + a < best:
                        best = dd + a
                    du += 1
                h[i, j, k] = best


@njit(cache=True)
def sqedt_window(occ):
    d = np.empty(occ.shape, np.int32)
    _pass_z(occ, d)
    h = np.empty(occ.shape, np.int32)
    _window_pass(d, h, 1)
    _window_pass(h, d, 0)
    return d
