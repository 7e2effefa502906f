"""Squared Euclidean distance transform (paper section 2.2).

The paper gives every object voxel the squared Euclidean distance to the
nearest surface voxel: the voxel's "depth" in the body, which orders the
thinning (:mod:`volcap.skeleton.thinning`) so that the skeleton ends up centred.

We compute it exactly in integers with the separable algorithm of Meijster,
Roerdink and Hesselink (2000) in numba, on the occupied bounding box only.
"""

from __future__ import annotations

import numpy as np

from volcap.aot import kernels

__all__ = ["squared_edt", "occupied_box", "padded_box"]

_kern = kernels("volcap.skeleton._distance_kernel")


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
        out[box] = _kern.sqedt_window(sub)
    elif method == "meijster":
        out[box] = _kern.sqedt3(sub)
    else:
        raise ValueError(f"squared_edt: method must be 'auto', 'window' or 'meijster', got {method!r}")
    return out

