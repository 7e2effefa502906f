"""Compiled kernels of :mod:`volcap.skeleton.distance` (paper section 2.2).

Meijster, Roerdink and Hesselink's separable exact squared distance transform
(``sqedt3``, on the occupied box) and the windowed scan that is faster on thin
bodies (``sqedt_window``, on the whole grid but only over each row's object span
from ``row_spans``), both in integers.
"""

from __future__ import annotations

import numpy as np

from volcap.jit import njit

__all__ = ["sqedt3", "sqedt_window", "row_spans", "box_bounds"]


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
def box_bounds(occ):
    """Occupied box ``(x0, x1, y0, y1, z0, z1)`` of a grid (half-open), all 0 if empty."""
    nx, ny, nz = occ.shape
    m = ny * nz
    flat = occ.reshape(-1)
    box = np.zeros(6, np.int64)
    # ORs over whole planes vectorise (rows are too short to): which planes are
    # occupied, and the union of the occupied planes for the y and z extent.
    union = np.zeros(m, np.bool_)
    x0, x1 = nx, 0
    for i in range(nx):
        plane = flat[i * m:(i + 1) * m]
        acc = False
        for t in range(m):
            acc |= plane[t]
        if acc:
            x0 = min(x0, i)
            x1 = i + 1
            for t in range(m):
                union[t] |= plane[t]
    if x1 == 0:
        return box
    cols = np.zeros(nz, np.bool_)
    y0, y1 = ny, 0
    for j in range(ny):
        row = union[j * nz:(j + 1) * nz]
        acc = False
        for k in range(nz):
            acc |= row[k]
            cols[k] |= row[k]
        if acc:
            y0 = min(y0, j)
            y1 = j + 1
    z0 = 0
    while not cols[z0]:
        z0 += 1
    z1 = nz
    while not cols[z1 - 1]:
        z1 -= 1
    box[0], box[1], box[2], box[3], box[4], box[5] = x0, x1, y0, y1, z0, z1
    return box


@njit(cache=True)
def row_spans(occ):
    """First and one-past-last object ``k`` of every ``(i, j)`` row, and the occupied box.

    Returns ``span`` (nx, ny, 2) int32 (``0, 0`` for an empty row and outside the
    box) and ``box`` as :func:`box_bounds` gives it.
    """
    box = box_bounds(occ)
    span = np.zeros((occ.shape[0], occ.shape[1], 2), np.int32)
    z0, z1 = box[4], box[5]
    for i in range(box[0], box[1]):
        for j in range(box[2], box[3]):
            row = occ[i, j, z0:z1]
            acc = False   # vectorised; the searches below run on occupied rows only
            for k in range(z1 - z0):
                acc |= row[k]
            if not acc:
                continue
            k0 = 0
            while not row[k0]:
                k0 += 1
            k1 = z1 - z0
            while not row[k1 - 1]:
                k1 -= 1
            span[i, j, 0] = k0 + z0
            span[i, j, 1] = k1 + z0
    return span, box


@njit(cache=True)
def _window(f, h, occ, span, box, axis, shift):
    # h[u] = min over u' of (u - u')^2 + f[u'] along ``axis`` (1 = y, 0 = x), at
    # the object voxels of the box; f in box coordinates, h in box (shift 0) or
    # grid (shift 1) coordinates; elsewhere f = 0 and h stays 0. Terms with
    # (u - u')^2 >= the best so far cannot win, so each voxel looks only
    # sqrt(its distance) voxels each way: O(N * R). Past the box everything is
    # background (in the grid or outside it): distance du.
    x0, y0, z0 = box[0], box[2], box[4]
    n = f.shape[axis]
    for i in range(f.shape[0]):
        for j in range(f.shape[1]):
            for k in range(span[i + x0, j + y0, 0] - z0, span[i + x0, j + y0, 1] - z0):
                if not occ[i + x0, j + y0, k + z0]:
                    continue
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
                h[i + shift * x0, j + shift * y0, k + shift * z0] = best


@njit(cache=True)
def sqedt_window(occ, span, box, out):
    """Windowed squared EDT of a grid's occupied box, written into ``out`` (all 0 before)."""
    x0, x1, y0, y1, z0, z1 = box[0], box[1], box[2], box[3], box[4], box[5]
    d = np.zeros((x1 - x0, y1 - y0, z1 - z0), np.int32)
    for i in range(x0, x1):
        for j in range(y0, y1):
            k0, k1 = span[i, j, 0], span[i, j, 1]
            # 1-D distance along z; outside the span is background (or outside).
            g = 0
            for k in range(k0, k1):
                g = g + 1 if occ[i, j, k] else 0
                d[i - x0, j - y0, k - z0] = g
            g = 0
            for k in range(k1 - 1, k0 - 1, -1):
                g = g + 1 if occ[i, j, k] else 0
                dk = d[i - x0, j - y0, k - z0]
                if g < dk:
                    dk = g
                d[i - x0, j - y0, k - z0] = dk * dk
    h = np.zeros(d.shape, np.int32)
    _window(d, h, occ, span, box, 1, 0)
    _window(h, out, occ, span, box, 0, 1)
