"""Tracing a 1-voxel skeleton into branches and junction clusters (paper 2.3.1, Fig. 4).

A skeleton voxel is an *end point* (one 26-neighbour), a *connection point* (two)
or a *crossing* (three or more). Touching crossing voxels form one junction
cluster; a *branch* is a maximal run of connection points between ends and/or
junction clusters; closed loops with no junction are branches too.
:class:`volcap.skeleton.skeletonize.Skeleton` builds on the :class:`Trace` made here.
"""

from __future__ import annotations

from dataclasses import dataclass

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

    Attributes
    ----------
    paths : tuple of (n, 3) int64 arrays
        Ordered non-junction voxels of each branch, from one end to the other.
    end_types : tuple of (str, str)
        ``'end'`` (free end), ``'junction'`` (touches a junction cluster) or
        ``'loop'`` (both items, a closed loop with no junction).
    end_junctions : tuple of (int, int)
        Junction cluster at each end, or -1.
    junction_voxels : tuple of (m, 3) int64 arrays
        Voxels of each junction cluster.
    n_components : int
        26-connected components of the skeleton.
    """

    paths: tuple
    end_types: tuple
    end_junctions: tuple
    junction_voxels: tuple
    n_components: int

    @property
    def n_junctions(self) -> int:
        return len(self.junction_voxels)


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
    if len(coords) == 0:
        return Trace((), (), (), (), 0)
    # One array of branch voxels, one of cluster voxels; each branch or cluster
    # is a row slice of it.
    pc, jc = coords[pv], coords[jv]
    ps, js = ps.tolist(), js.tolist()
    return Trace(tuple(pc[a:b] for a, b in zip(ps[:-1], ps[1:])),
                 tuple((_END_NAMES[a], _END_NAMES[b]) for a, b in ends.tolist()),
                 tuple((a, b) for a, b in ejs.tolist()),
                 tuple(jc[a:b] for a, b in zip(js[:-1], js[1:])), int(n_comp))
