"""Distance-ordered, topology-preserving thinning (paper section 2.2).

The paper thins the cleaned visual hull with the sequential method of Saito and
Toriwaki [15]: after a squared Euclidean distance transform,

1. take the border voxels with the smallest distance value and classify them by
   the arrangement of their neighbours (here: their number of object
   26-neighbours);
2. delete the deletable voxels of one class sequentially;
3. do 2 for every class, fewest neighbours first (this suppresses spurs);
4. repeat 1-3 while deletable voxels exist.

Deletable = simple point for (26, 6) connectivity and not an end point (exactly
one object 26-neighbour). The result is one voxel thick except at crossings,
keeps the components, tunnels and cavities of the input, and lies near the
medial axis because the surface is peeled in order of depth.

``method="lee"`` runs scikit-image's :func:`skimage.morphology.skeletonize`
(Lee, Kashyap and Chu 1994) for comparison.
"""

from __future__ import annotations

import numpy as np

from volcap.aot import kernels
from volcap.skeleton.distance import padded_box, row_spans, squared_edt
from volcap.skeleton.tracing import trace_branches

__all__ = ["thin", "prune_spurs", "is_simple_point", "METHODS"]

_kern = kernels("volcap.skeleton._thinning_kernel")

METHODS = ("saito", "lee")



def thin(occupancy, method: str = "saito", *, sqdist=None) -> np.ndarray:
    """Thin a voxel object to a one-voxel-thick, topology-preserving skeleton.

    Parameters
    ----------
    occupancy : (nx, ny, nz) array_like of bool
        Object voxels (26-connectivity; background 6-connectivity).
    method : {"saito", "lee"}
        ``"saito"``: the paper's distance-ordered sequential thinning (compiled).
        ``"lee"``: :func:`skimage.morphology.skeletonize` (Lee 1994), for
        comparison; it can delete thin bars entirely, see
        https://github.com/scikit-image/scikit-image/issues/3757.
    sqdist : (nx, ny, nz) int array, optional
        Squared Euclidean distance transform of ``occupancy`` (see
        :func:`volcap.skeleton.distance.squared_edt`); computed when omitted.

    Returns
    -------
    (nx, ny, nz) bool ndarray
        The skeleton, a subset of ``occupancy``.

    Examples
    --------
    A 3 x 3 bar thins to its axis, one voxel short of either end:

    >>> import numpy as np
    >>> bar = np.zeros((5, 5, 13), bool)
    >>> bar[1:4, 1:4, 1:12] = True
    >>> skel = thin(bar)
    >>> np.argwhere(skel)[:, 2].tolist()
    [2, 3, 4, 5, 6, 7, 8, 9, 10]
    >>> {(int(i), int(j)) for i, j, _ in np.argwhere(skel)}
    {(2, 2)}

    The topology is kept: a hollow cube stays a closed shell around its cavity.

    >>> from volcap.skeleton.betti import betti_numbers
    >>> shell = np.ones((3, 3, 3), bool)
    >>> shell[1, 1, 1] = False
    >>> betti_numbers(thin(shell))
    (1, 0, 1)

    References
    ----------
    Paper section 2.2. T. Saito, J. Toriwaki, "A sequential thinning algorithm
    for three dimensional digital pictures using the Euclidean distance
    transformation", Proc. 9th SCIA (1995). G. Bertrand, G. Malandain, "A new
    characterization of three-dimensional simple points", Pattern Recognition
    Letters 15 (1994).
    """
    occ = np.asarray(occupancy)
    if occ.ndim != 3:
        raise ValueError(f"thin: occupancy must be a 3-D array, got shape {occ.shape}")
    occ = np.ascontiguousarray(occ, dtype=bool)
    if method not in METHODS:
        raise ValueError(f"thin: method must be one of {', '.join(METHODS)}, got {method!r}")
    out = np.zeros(occ.shape, bool)
    span, box = row_spans(occ)
    if box[1] == 0:
        return out
    if method == "lee":
        src, pad = padded_box(occ, 1)
        from skimage.morphology import skeletonize
        skel = skeletonize(np.pad(occ[src], pad)).astype(bool)
        core = tuple(slice(b, s - a) for (b, a), s in zip(pad, skel.shape))
        out[src] = skel[core]
        return out
    # The kernel works on the occupied box + 1 empty voxel (most of the speed; the
    # rim also removes all bounds checks); the bucket queue has one bucket per
    # distance value, up to this.
    limit = 3 * int(max(box[1::2] - box[0::2]) + 2) ** 2
    if sqdist is None:
        key = squared_edt(occ)
    else:
        key = np.asarray(sqdist)
        if key.shape != occ.shape:
            raise ValueError(f"thin: sqdist shape {key.shape} differs from "
                             f"occupancy shape {occ.shape}")
        if key.dtype != np.int32:
            key = _as_int32_keys(key, occ, limit)
        key = np.ascontiguousarray(key)
    n_deleted, _, kmin, kmax = _kern.thin_kernel(occ, key, span, box, limit, out)
    if n_deleted < 0:
        _bad_keys(min(kmin, 0), max(kmax, 0), limit)
    return out


def _bad_keys(kmin, kmax, limit):
    raise ValueError("thin: sqdist must be squared distances in voxels^2 "
                     f"(0 .. {limit}), got {kmin} .. {kmax}")


def _as_int32_keys(sqdist: np.ndarray, occ: np.ndarray, limit: int) -> np.ndarray:
    """``sqdist`` of another dtype as int32 keys, checked at the object voxels first."""
    key = sqdist.astype(np.int64)
    vals = key[occ]
    kmin, kmax = min(int(vals.min()), 0), max(int(vals.max()), 0)
    if kmin < 0 or kmax > limit:
        _bad_keys(kmin, kmax, limit)
    return key.astype(np.int32)


def is_simple_point(neighbourhood) -> bool:
    """Whether the centre of a 3x3x3 boolean block is a (26, 6) simple point."""
    nb = np.asarray(neighbourhood, bool)
    if nb.shape != (3, 3, 3):
        raise ValueError(f"neighbourhood must be 3x3x3, got {nb.shape}")
    bits = int((nb.ravel().astype(np.int64) << np.arange(27, dtype=np.int64)).sum())
    return bool(_kern.is_simple(bits))


def prune_spurs(skel_mask, sqdist, *, extra_voxels: float = 1.0,
                max_rounds: int = 3) -> np.ndarray:
    """Remove short end branches ("spurs", the paper's "hige", section 3.3).

    An end branch (from an end voxel to a junction) is removed when its length
    in voxels is at most the local radius at the junction plus
    ``extra_voxels``; the result is thinned again so it stays one voxel thick
    and keeps its topology (loops and components are never touched: only
    branches with a free end are removed, and never the last branch of a
    component). Off by default in the pipeline, as in the paper.

    Parameters
    ----------
    skel_mask : (nx, ny, nz) bool array
        A skeleton from :func:`thin`.
    sqdist : (nx, ny, nz) int array
        Squared distance transform of the original object (voxels^2).
    extra_voxels : float
        Slack added to the junction radius, voxels.
    max_rounds : int
        Pruning rounds (a removed spur can expose another).

    Returns
    -------
    (nx, ny, nz) bool ndarray
    """
    skel = np.asarray(skel_mask, bool).copy()
    sq = np.asarray(sqdist)
    if sq.shape != skel.shape:
        raise ValueError(f"prune_spurs: sqdist shape {sq.shape} differs from skeleton {skel.shape}")
    for _ in range(max_rounds):
        tr = trace_branches(skel)
        removed = False
        # Junction clusters with how many branches touch them: never strip a
        # junction below 2 branches in one round, that would merge the others.
        ej = tr.end_clusters
        degree = np.bincount(ej[ej >= 0], minlength=tr.n_junctions).tolist()
        if tr.n_junctions:
            cv = tr.cluster_voxels
            radius = np.sqrt(np.maximum.reduceat(sq[cv[:, 0], cv[:, 1], cv[:, 2]],
                                                 tr.cluster_start[:-1])).tolist()
        start = tr.branch_start.tolist()
        # End branches: one free end (code 0) and one at a junction (code 1).
        for b, (e0, e1) in enumerate(tr.end_codes.tolist()):
            if {e0, e1} != {0, 1}:
                continue
            j = int(ej[b, 0] if e0 == 1 else ej[b, 1])
            if degree[j] < 3:
                continue
            if start[b + 1] - start[b] <= radius[j] + extra_voxels:
                path = tr.branch_voxels[start[b]:start[b + 1]]
                skel[path[:, 0], path[:, 1], path[:, 2]] = False
                degree[j] -= 1
                removed = True
        if not removed:
            break
        # The thinning reads the distances at the skeleton's voxels only.
        skel = thin(skel, sqdist=sq)
    return skel
