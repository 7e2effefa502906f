"""Squared Euclidean distance transform (paper section 2.2).

The paper gives every object voxel the squared Euclidean distance to the
nearest surface voxel: the voxel's "depth" in the body, which orders the
thinning (:mod:`volcap.skeleton.thinning`) so that the skeleton ends up centred.

We compute it exactly in integers with the separable algorithm of Meijster,
Roerdink and Hesselink (2000) in numba, on the occupied bounding box only.
"""

from __future__ import annotations

import numpy as np

from volcap.jit import njit

__all__ = ["squared_edt", "occupied_box", "padded_box"]


def occupied_box(occ: np.ndarray):
    """Index bounds ``(lo, hi)`` (hi exclusive) of the ``True`` voxels, or None.

    Reduces over the leading axis first: numpy ORs whole planes there, which is
    ~20x faster than reducing over the contiguous axis of a large grid.
    """
    plane = occ.any(axis=0)
    ii = np.flatnonzero(occ.any(axis=(1, 2)))
    if len(ii) == 0:
        return None
    jj = np.flatnonzero(plane.any(axis=1))
    kk = np.flatnonzero(plane.any(axis=0))
    return (np.array([ii[0], jj[0], kk[0]], np.int64),
            np.array([ii[-1], jj[-1], kk[-1]], np.int64) + 1)


def padded_box(occ: np.ndarray, margin: int = 1):
    """Occupied bounding box grown by ``margin`` (clipped), as slices + padding."""
    lo, hi = occupied_box(occ)
    lo = lo - margin
    hi = hi + margin
    src = tuple(slice(max(l, 0), min(h, s)) for l, h, s in zip(lo, hi, occ.shape))
    pad = tuple((max(0, -l), max(0, h - s)) for l, h, s in zip(lo, hi, occ.shape))
    return src, pad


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
def _sqedt3(occ):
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
def _sqedt_window(occ):
    d = np.empty(occ.shape, np.int32)
    _pass_z(occ, d)
    h = np.empty(occ.shape, np.int32)
    _window_pass(d, h, 1)
    _window_pass(h, d, 0)
    return d


def squared_edt(occupancy, *, method: str = "auto") -> np.ndarray:
    """Exact squared Euclidean distance of each object voxel to the background.

    Parameters
    ----------
    occupancy : (nx, ny, nz) array_like of bool
        Object voxels are ``True``; voxels outside the array count as background.
    method : {"auto", "window", "meijster"}
        Same result; ``"window"`` scans a window of the voxel's own depth
        (fastest for thin bodies), ``"meijster"`` is the linear-time separable
        algorithm; ``"auto"`` picks by the size of the occupied box.

    Returns
    -------
    (nx, ny, nz) int32 ndarray
        Squared distance in voxel units^2 from each object voxel centre to the
        nearest background voxel centre (0 on the background), equal to
        ``scipy.ndimage.distance_transform_edt(padded) ** 2``.

    Examples
    --------
    >>> import numpy as np
    >>> cube = np.zeros((7, 7, 7), bool)
    >>> cube[1:6, 1:6, 1:6] = True
    >>> d = squared_edt(cube)
    >>> int(d[3, 3, 3]), int(d[2, 3, 3]), int(d[1, 1, 1]), int(d[0, 0, 0])
    (9, 4, 1, 0)

    References
    ----------
    Paper section 2.2 (squared Euclidean distance transform before thinning).
    A. Meijster, J. B. T. M. Roerdink, W. H. Hesselink, "A general algorithm for
    computing distance transforms in linear time", Mathematical Morphology and
    its Applications to Image and Signal Processing, 2000.
    """
    occ = np.asarray(occupancy)
    if occ.ndim != 3:
        raise ValueError(f"squared_edt: occupancy must be a 3-D array, got shape {occ.shape}")
    occ = occ.astype(bool, copy=False)
    out = np.zeros(occ.shape, np.int32)
    bounds = occupied_box(occ)
    if bounds is None:
        return out
    # Everything outside the occupied box is background, so the box alone gives
    # the same distances (outside the box = background in both cases).
    box = tuple(slice(a, b) for a, b in zip(*bounds))
    sub = np.ascontiguousarray(occ[box]).view(np.uint8)
    if method == "auto":
        # The windowed scan costs O(N * radius); Meijster's is O(N) but strided.
        # Depth is at most half the box's smallest side; bodies at 2 cm are
        # ~8 voxels deep, where the window wins.
        method = "window" if min(sub.shape) <= 48 else "meijster"
    if method == "window":
        out[box] = _sqedt_window(sub)
    elif method == "meijster":
        out[box] = _sqedt3(sub)
    else:
        raise ValueError(f"squared_edt: method must be 'auto', 'window' or 'meijster', got {method!r}")
    return out

