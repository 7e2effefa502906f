"""Tracing a 1-voxel skeleton into branches and junction clusters (paper 2.3.1, Fig. 4).

A skeleton voxel is an *end point* (one 26-neighbour), a *connection point* (two)
or a *crossing* (three or more). Touching crossing voxels form one junction
cluster; a *branch* is a maximal run of connection points between ends and/or
junction clusters; closed loops with no junction are branches too.
:class:`volcap.skeleton.skeletonize.Skeleton` builds on the :class:`Trace` made here.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from volcap.aot import kernels

__all__ = ["Trace", "trace_branches", "voxel_degrees"]


_kern = kernels("volcap.skeleton._trace_kernel")
#: Names of the kernel's end codes (END, JUNCTION, LOOP).
_END_NAMES = ("end", "junction", "loop")

# The 26 neighbour offsets, ordered lexicographically (used for deterministic walks).
_OFFSETS = np.array([(a, b, c) for a in (-1, 0, 1) for b in (-1, 0, 1) for c in (-1, 0, 1)
                     if (a, b, c) != (0, 0, 0)], np.int64)


def _neighbour_pairs(coords: np.ndarray, shape) -> tuple[np.ndarray, np.ndarray]:
    """All ordered pairs (u, v) of 26-adjacent voxels among ``coords``."""
    n = len(coords)
    # Index map over the coordinates' own box (+1 rim), not the whole volume.
    lo = coords.min(0) - 1
    c1 = coords - lo
    index = np.full(tuple(c1.max(0) + 2), -1, np.int64)
    index[tuple(c1.T)] = np.arange(n)
    us, vs = [], []
    for off in _OFFSETS:
        nb = index[tuple((c1 + off).T)]
        hit = nb >= 0
        us.append(np.nonzero(hit)[0])
        vs.append(nb[hit])
    return np.concatenate(us), np.concatenate(vs)


def voxel_degrees(skel_mask) -> np.ndarray:
    """Number of skeleton 26-neighbours of every skeleton voxel (0 elsewhere)."""
    skel = np.asarray(skel_mask, bool)
    coords = np.argwhere(skel)
    out = np.zeros(skel.shape, np.int64)
    if len(coords):
        u, _ = _neighbour_pairs(coords, skel.shape)
        out[tuple(coords.T)] = np.bincount(u, minlength=len(coords))
    return out


@dataclass(frozen=True, eq=False)
class Trace:
    """Branches of a skeleton mask (voxel indices only, no volume).

    Stored as the tracing kernel gives them, flat: every branch's voxels in one
    array and every junction cluster's in another, each a row slice given by a
    start table. The per-branch tuples are derived from these.

    Attributes
    ----------
    branch_voxels : (m, 3) int64 array
        Non-junction voxels of all branches, branch after branch, each in order
        from one end to the other.
    branch_start : (n_branches + 1,) int64 array
        Branch ``b`` is ``branch_voxels[branch_start[b]:branch_start[b + 1]]``.
    end_codes : (n_branches, 2) int64 array
        End types as codes: 0 free end, 1 junction, 2 loop (:attr:`end_types`).
    end_clusters : (n_branches, 2) int64 array
        Junction cluster at each end, or -1.
    cluster_voxels : (k, 3) int64 array
        Voxels of all junction clusters, cluster after cluster.
    cluster_start : (n_junctions + 1,) int64 array
        Cluster ``j`` is ``cluster_voxels[cluster_start[j]:cluster_start[j + 1]]``.
    n_components : int
        26-connected components of the skeleton.
    """

    branch_voxels: np.ndarray
    branch_start: np.ndarray
    end_codes: np.ndarray
    end_clusters: np.ndarray
    cluster_voxels: np.ndarray
    cluster_start: np.ndarray
    n_components: int

    @cached_property
    def paths(self) -> tuple:
        """Tuple of (n, 3) int64 arrays: the ordered voxels of each branch."""
        s = self.branch_start.tolist()
        return tuple(self.branch_voxels[a:b] for a, b in zip(s[:-1], s[1:]))

    @cached_property
    def end_types(self) -> tuple:
        """Tuple of (str, str): ``'end'`` (free end), ``'junction'`` (touches a junction
        cluster) or ``'loop'`` (both items, a closed loop with no junction)."""
        return tuple((_END_NAMES[a], _END_NAMES[b]) for a, b in self.end_codes.tolist())

    @cached_property
    def end_junctions(self) -> tuple:
        """Tuple of (int, int): the junction cluster at each end, or -1."""
        return tuple((a, b) for a, b in self.end_clusters.tolist())

    @cached_property
    def junction_voxels(self) -> tuple:
        """Tuple of (m, 3) int64 arrays: the voxels of each junction cluster."""
        s = self.cluster_start.tolist()
        return tuple(self.cluster_voxels[a:b] for a, b in zip(s[:-1], s[1:]))

    @property
    def n_junctions(self) -> int:
        return len(self.cluster_start) - 1


def trace_branches(skel_mask) -> Trace:
    """Classify skeleton voxels and trace branches (paper section 2.3.1, Fig. 4).

    Parameters
    ----------
    skel_mask : (nx, ny, nz) bool array
        A thin skeleton (e.g. from :func:`volcap.skeleton.thinning.thin`).

    Returns
    -------
    Trace
        Branches ordered deterministically (by their first voxel, lexicographic).
        A lone voxel is a branch of one voxel with end types ``('end', 'end')``.
    """
    skel = np.asarray(skel_mask, bool)
    if skel.ndim != 3:
        raise ValueError(f"skeleton mask must be a 3-D array, got shape {skel.shape}")
    skel = np.ascontiguousarray(skel)
    coords, pv, ps, ends, ejs, jv, js, n_comp = _kern.trace_kernel(skel, np.flatnonzero(skel))
    return Trace(coords[pv], ps, ends, ejs, coords[jv], js, int(n_comp))
