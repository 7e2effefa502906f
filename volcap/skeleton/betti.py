"""Betti numbers of voxel sets: the topology the thinning must preserve.

The object is read with 26-connectivity, the background with 6-connectivity
(the pair used by the paper's thinning, section 2.2). With that pair the object
is the union of its closed unit cubes, so its Euler characteristic is that of a
cubical complex, chi = V - E + F - C, and b1 = b0 + b2 - chi.
"""

from __future__ import annotations

import numpy as np

from volcap.aot import kernels

__all__ = ["betti_numbers", "euler_characteristic", "n_components", "sparse_betti_numbers"]

_kern = kernels("volcap.skeleton._label_kernel")
_kern_sparse = kernels("volcap.skeleton._trace_kernel")


def _as_occ(occupancy) -> np.ndarray:
    occ = np.asarray(occupancy)
    if occ.ndim != 3:
        raise ValueError(f"occupancy must be a 3-D array, got shape {occ.shape}")
    return occ.astype(bool, copy=False)


def n_components(occupancy, connectivity: int = 26) -> int:
    """Number of connected components of the object (26- or 6-connectivity)."""
    occ = _as_occ(occupancy)
    if connectivity not in (6, 26):
        raise ValueError(f"connectivity must be 6 or 26, got {connectivity!r}")
    occ = np.ascontiguousarray(occ)
    return int(_kern.label26(occ)[1]) if connectivity == 26 else int(_kern.count6(occ))


def euler_characteristic(occupancy) -> int:
    """Euler characteristic of the union of the closed voxel cubes.

    Counts the distinct vertices, edges, faces and cubes of the cubical complex
    (26-connectivity of the object).
    """
    occ = _as_occ(occupancy)
    if not occ.any():
        return 0
    p = np.pad(occ, 1)
    # A lattice element is in the complex iff some incident voxel is occupied.
    # Vertices at voxel corners: OR over the 2x2x2 voxels around each corner.
    v = p[1:] | p[:-1]
    v = v[:, 1:] | v[:, :-1]
    v = v[:, :, 1:] | v[:, :, :-1]
    n_v = int(v.sum())
    n_e = 0
    n_f = 0
    for axis in range(3):
        # Edges parallel to ``axis``: OR over the 2x2 voxels around it in the other axes.
        e = p
        for other in range(3):
            if other != axis:
                sl_a = [slice(None)] * 3
                sl_b = [slice(None)] * 3
                sl_a[other] = slice(1, None)
                sl_b[other] = slice(None, -1)
                e = e[tuple(sl_a)] | e[tuple(sl_b)]
        n_e += int(e.sum())
        # Faces normal to ``axis``: OR of the two voxels on either side.
        sl_a = [slice(None)] * 3
        sl_b = [slice(None)] * 3
        sl_a[axis] = slice(1, None)
        sl_b[axis] = slice(None, -1)
        f = p[tuple(sl_a)] | p[tuple(sl_b)]
        n_f += int(f.sum())
    n_c = int(occ.sum())
    return n_v - n_e + n_f - n_c


def betti_numbers(occupancy) -> tuple[int, int, int]:
    """Betti numbers ``(b0, b1, b2)`` of a voxel object.

    Parameters
    ----------
    occupancy : (nx, ny, nz) array_like of bool
        Object voxels; voxels outside the array are background.

    Returns
    -------
    b0 : int
        Connected components (26-connectivity).
    b1 : int
        Tunnels (independent loops), from ``chi = b0 - b1 + b2``.
    b2 : int
        Cavities: 6-connected background components not connected to the outside.

    Examples
    --------
    >>> import numpy as np
    >>> ring = np.ones((3, 3, 1), bool)
    >>> ring[1, 1, 0] = False  # a square ring: one tunnel
    >>> betti_numbers(ring)
    (1, 1, 0)
    >>> shell = np.ones((3, 3, 3), bool)
    >>> shell[1, 1, 1] = False  # a hollow cube: one cavity
    >>> betti_numbers(shell)
    (1, 0, 1)

    References
    ----------
    Paper section 2.2: the skeleton must keep the components, cavities and
    tunnels of the original figure. T. Y. Kong, A. Rosenfeld, "Digital topology:
    introduction and survey", CVGIP 48 (1989).
    """
    occ = _as_occ(occupancy)
    b0 = n_components(occ, 26)
    bg = ~np.pad(occ, 1)
    b2 = int(_kern.count6(bg)) - 1
    chi = euler_characteristic(occ)
    return b0, b0 + b2 - chi, b2


def sparse_betti_numbers(occupancy) -> tuple[int, int, int]:
    """:func:`betti_numbers` of a sparse object (a skeleton), in time proportional to its voxels.

    The same three numbers, computed without flooding the background of the
    object's box: b0 by union-find over the voxels, the Euler characteristic by
    giving each vertex, edge and face of the cubical complex to the first voxel
    that has it, b2 from the background's runs between voxels along the last
    axis (a run joined to the outside is no cavity).

    Examples
    --------
    >>> import numpy as np
    >>> ring = np.zeros((5, 5, 3), bool)
    >>> ring[1:4, 1:4, 1] = True
    >>> ring[2, 2, 1] = False  # a square ring of 8 voxels: one tunnel
    >>> sparse_betti_numbers(ring) == betti_numbers(ring) == (1, 1, 0)
    True

    References
    ----------
    Paper section 2.2 (the topology the thinning keeps) and 2.3.1 (the
    skeleton's loops).
    """
    occ = np.ascontiguousarray(_as_occ(occupancy))
    b0, b1, b2 = _kern_sparse.sparse_betti(occ, np.flatnonzero(occ))
    return int(b0), int(b1), int(b2)
