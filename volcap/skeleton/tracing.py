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

__all__ = ["Trace", "trace_branches", "voxel_degrees"]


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


def _count_components(nbrs, member) -> int:
    seen = ~member.copy()
    count = 0
    for k in range(len(nbrs)):
        if seen[k]:
            continue
        count += 1
        seen[k] = True
        stack = [k]
        while stack:
            x = stack.pop()
            for w in nbrs[x]:
                if not seen[w]:
                    seen[w] = True
                    stack.append(w)
    return count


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
    coords = np.argwhere(skel)
    n = len(coords)
    if n == 0:
        return Trace((), (), (), (), 0)
    u, v = _neighbour_pairs(coords, skel.shape)
    deg = np.bincount(u, minlength=n)
    order = np.argsort(u, kind="stable")
    u, v = u[order], v[order]
    start = np.concatenate([[0], np.cumsum(deg)])
    nbrs = [v[start[i]:start[i + 1]].tolist() for i in range(n)]
    n_comp = _count_components(nbrs, np.ones(n, bool))

    is_j = deg >= 3
    jcl = np.full(n, -1, np.int64)
    jidx = np.nonzero(is_j)[0]
    junction_voxels = []
    if len(jidx):
        # Junction clusters: flood fill over junction-junction adjacency, in
        # voxel order so cluster ids are deterministic.
        for k in jidx:
            if jcl[k] >= 0:
                continue
            cid = len(junction_voxels)
            jcl[k] = cid
            stack, members = [k], []
            while stack:
                x = stack.pop()
                members.append(x)
                for w in nbrs[x]:
                    if is_j[w] and jcl[w] < 0:
                        jcl[w] = cid
                        stack.append(w)
            junction_voxels.append(coords[np.sort(members)])

    visited = is_j.copy()
    paths, ends, ejs = [], [], []

    def walk(first_voxel, prev):
        # Follow connection points from ``first_voxel`` (entered from ``prev``,
        # -1 at a free end or on a loop) until an end point, a junction voxel
        # or the start again. Non-junction voxels have at most 2 neighbours.
        path = [first_voxel]
        visited[first_voxel] = True
        cur = first_voxel
        while True:
            cand = [w for w in nbrs[cur] if w != prev]
            if not cand:
                return path, ("end", -1)
            w = cand[0]  # on a loop start: the lower-numbered way round
            if is_j[w]:
                return path, ("junction", int(jcl[w]))
            if visited[w]:
                return path, ("loop" if w == path[0] else "end", -1)
            path.append(w)
            visited[w] = True
            prev, cur = cur, w

    # 1) branches leaving junction clusters
    for j, jv in enumerate(junction_voxels):
        for k in np.nonzero(jcl == j)[0]:
            for w in nbrs[k]:
                if is_j[w] or visited[w]:
                    continue
                path, (etype, ej) = walk(w, int(k))
                paths.append(path)
                ends.append(("junction", etype))
                ejs.append((j, ej))
    # 2) open chains between two free ends (components without junctions)
    for k in range(n):
        if not visited[k] and deg[k] <= 1:
            if deg[k] == 0:
                visited[k] = True
                paths.append([k])
                ends.append(("end", "end"))
                ejs.append((-1, -1))
                continue
            path, (etype, ej) = walk(k, -1)
            paths.append(path)
            ends.append(("end", etype))
            ejs.append((-1, ej))
    # 3) closed loops with no junction
    for k in range(n):
        if not visited[k]:
            path, _ = walk(k, -1)
            paths.append(path)
            ends.append(("loop", "loop"))
            ejs.append((-1, -1))

    # Deterministic branch order: by the first voxel of the (oriented) path.
    out_paths = [coords[p] for p in paths]
    key = sorted(range(len(out_paths)), key=lambda b: (tuple(out_paths[b][0]), len(out_paths[b])))
    return Trace(tuple(out_paths[b] for b in key), tuple(ends[b] for b in key),
                 tuple(ejs[b] for b in key), tuple(junction_voxels), n_comp)
