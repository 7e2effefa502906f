"""Squared Euclidean distance transform (paper section 2.2).

The paper gives every object voxel the squared Euclidean distance to the
nearest surface voxel: the voxel's "depth" in the body, which orders the
thinning (:mod:`volcap.skeleton.thinning`) so that the skeleton ends up centred.

We compute it exactly in integers in numba: a windowed separable scan over the
rows' object spans for thin bodies, or the linear-time algorithm of Meijster,
Roerdink and Hesselink (2000) on the occupied bounding box for thick ones.
"""

from __future__ import annotations

import numpy as np

from volcap.aot import kernels

__all__ = ["squared_edt", "row_spans", "occupied_box", "padded_box"]

_kern = kernels("volcap.skeleton._distance_kernel")


def row_spans(occ: np.ndarray):
    """Object span of every ``(i, j)`` row of a boolean grid and its occupied box.

    Parameters
    ----------
    occ : (nx, ny, nz) bool ndarray

    Returns
    -------
    span : (nx, ny, 2) int32 ndarray
        First and one past the last ``k`` of the row's object voxels (0, 0 if none).
    box : (6,) int64 ndarray
        ``(x0, x1, y0, y1, z0, z1)``, half-open; all 0 when ``occ`` is empty.
    """
    return _kern.row_spans(np.ascontiguousarray(occ, dtype=bool))


def occupied_box(occ: np.ndarray):
    """Index bounds ``(lo, hi)`` (hi exclusive) of the ``True`` voxels, or None."""
    box = _kern.box_bounds(np.ascontiguousarray(occ, dtype=bool))
    if box[1] == 0:
        return None
    return box[0::2].copy(), box[1::2].copy()


def padded_box(occ: np.ndarray, margin: int = 1):
    """Occupied bounding box grown by ``margin`` (clipped), as slices + padding."""
    lo, hi = occupied_box(occ)
    lo = lo - margin
    hi = hi + margin
    src = tuple(slice(max(l, 0), min(h, s)) for l, h, s in zip(lo, hi, occ.shape))
    pad = tuple((max(0, -l), max(0, h - s)) for l, h, s in zip(lo, hi, occ.shape))
    return src, pad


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
    occ = np.ascontiguousarray(occ, dtype=bool)
    span, box = _kern.row_spans(occ)
    if box[1] == 0:
        return np.zeros(occ.shape, np.int32)
    if method == "auto":
        # The windowed scan costs O(N * radius); Meijster's is O(N) but strided.
        # Depth is at most half the box's smallest side; bodies at 2 cm are
        # ~8 voxels deep, where the window wins.
        method = "window" if min(box[1::2] - box[0::2]) <= 48 else "meijster"
    # Everything outside the occupied box is background, so the box alone gives
    # the same distances (outside the box = background in both cases).
    out = np.zeros(occ.shape, np.int32)
    if method == "window":
        # Only the rows' object spans are visited; the rest of ``out`` stays 0.
        _kern.sqedt_window(occ, span, box, out)
        return out
    if method == "meijster":
        sl = tuple(slice(a, b) for a, b in zip(box[0::2], box[1::2]))
        out[sl] = _kern.sqedt3(np.ascontiguousarray(occ[sl]).view(np.uint8))
        return out
    raise ValueError(f"squared_edt: method must be 'auto', 'window' or 'meijster', got {method!r}")
