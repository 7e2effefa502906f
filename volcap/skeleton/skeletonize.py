"""Skeleton analysis: voxel classes, junction clusters, branches, owned volume.

Paper section 2.3.1 (Fig. 4): a skeleton voxel is an *end point* (one
26-neighbour), a *connection point* (two) or a *crossing* (three or more).
Touching crossing voxels form one junction cluster; a *branch* is a maximal run
of connection points between ends and/or junction clusters (closed loops with no
junction included). Every voxel of the volume is then given to its nearest
branch, measured through the object, which gives each branch the volume the
graph of section 2.3.2a needs.

The layout follows skan's ``Skeleton``: one frozen record holding the voxel
data, with the per-branch tables derived on demand.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from volcap.aot import kernels
from volcap.joints.polyline import arc_length
from volcap.skeleton.betti import sparse_betti_numbers
from volcap.skeleton.distance import occupied_box, padded_box, squared_edt
from volcap.skeleton.thinning import prune_spurs, thin
from volcap.skeleton.tracing import Trace, trace_branches, voxel_degrees
from volcap.volume import Volume

__all__ = ["Skeleton", "free_end_tip", "skeletonize_volume"]

_kern = kernels("volcap.skeleton._thinning_kernel")
_kern_skel = kernels("volcap.skeleton._skeleton_kernel")
#: :func:`free_end_tip`'s defaults, which the branch tables use.
_TIP_BACK, _TIP_CAP_VOX, _TIP_SURFACE_VOX = 1.0, 0.5, 0.5


def _assign_owner(occ: np.ndarray, paths) -> np.ndarray:
    """Branch id of the nearest branch voxel through the object, or -1."""
    owner = np.full(occ.shape, -1, np.int32)
    if not paths or not occ.any():
        return owner
    seeds = np.concatenate(paths)
    labels = np.repeat(np.arange(len(paths), dtype=np.int32), [len(p) for p in paths])
    if _fits_in_place(occ, seeds):
        # The kernel reads the grid as it is: same visiting order, so the same owner.
        flat = np.ravel_multi_index(tuple(seeds.T), occ.shape)
        out = _kern.geodesic_owner(occ.view(np.uint8).reshape(-1), flat, labels,
                                   np.array(occ.shape, np.int64))
        return out.reshape(occ.shape)
    src, pad = padded_box(occ, 1)
    # Work on the occupied box + 1 empty rim (no bounds checks in the kernel).
    sub = np.pad(occ[src], pad).astype(np.uint8)
    lo = np.array([sl.start - p[0] for sl, p in zip(src, pad)])
    seeds = seeds - lo
    sub[tuple(seeds.T)] = 1  # skeleton voxels lie in the object; be safe
    flat = np.ravel_multi_index(tuple(seeds.T), sub.shape).astype(np.int64)
    out = _kern.geodesic_owner(sub.ravel(), flat, labels, np.array(sub.shape, np.int64))
    core = tuple(slice(b, n - a) for (b, a), n in zip(pad, sub.shape))
    owner[src] = np.where(occ[src], out.reshape(sub.shape)[core], -1)
    return owner


def _fits_in_place(occ: np.ndarray, seeds: np.ndarray) -> bool:
    """True if the geodesic kernel can run on ``occ`` itself: a C-contiguous,
    writable bool grid with an empty rim (no bounds checks) holding every seed."""
    if occ.dtype != np.bool_ or not occ.flags.c_contiguous or not occ.flags.writeable \
            or min(occ.shape) < 3:
        return False
    if occ[0].any() or occ[-1].any() or occ[:, 0].any() or occ[:, -1].any() \
            or occ[:, :, 0].any() or occ[:, :, -1].any():
        return False
    return bool(occ[tuple(seeds.T)].all())


def free_end_tip(path_ijk, owned_ijk, end_radius_vox: float, *, back: float = 1.0,
                 cap_vox: float = 0.5, surface_vox: float = 0.5) -> np.ndarray:
    """The extremity of a branch's free end: its farthest owned voxels (paper 2.4).

    Thinning stops a branch about one local radius short of the surface (the
    end of a head's skeleton lies near the head's centre, a hand's in the
    palm, a foot's at the ankle while the foot points forward). The extremity
    is found in the branch's own volume instead: from a *root* on the path
    ``back`` end radii before the free end, the owned voxels that lie beyond
    the root (in the half-space along the end's direction, and nearer to the
    path beyond the root than to the path before it) are candidates, and the
    tip is the mean of those within ``cap_vox`` of the largest distance from
    the root, moved ``surface_vox`` further from the root: voxels are centres,
    and the hull's surface lies at least half a voxel beyond the last one. Measuring from a root behind the end, not from the end itself,
    makes the top of a round head win over its sides, and the toe of a foot
    plate win over the heel.

    Parameters
    ----------
    path_ijk : (n, 3) int array
        Branch voxels ordered towards the free end (the free end last).
    owned_ijk : (m, 3) int array
        Voxels owned by the branch (:attr:`Skeleton.owner`).
    end_radius_vox : float
        Local radius at the free end, voxels (square root of the squared EDT).
    back : float
        Root distance behind the end, in end radii (at least one voxel).
    cap_vox : float
        Voxels within this distance of the farthest are averaged (voxels).
    surface_vox : float
        Distance from the farthest voxel centres out to the surface (voxels).

    Returns
    -------
    ndarray (3,)
        Tip position in (fractional) voxel indices; the end voxel itself when
        no owned voxel lies beyond the root.

    References
    ----------
    Paper section 2.4 (joint points at the skeleton's ends); ``head_top``,
    ``hand_*`` and ``foot_*`` are such extremities (docs/joints.md).
    """
    path = np.asarray(path_ijk, np.float64).reshape(-1, 3)
    vox = np.asarray(owned_ijk, np.float64).reshape(-1, 3)
    end = path[-1]
    if len(vox) == 0:
        return end.copy()
    arc = arc_length(path)
    r = int(np.searchsorted(arc, arc[-1] - max(1.0, back * float(end_radius_vox))))
    r = min(max(r - 1, 0), len(path) - 1)
    root = path[r]
    t = end - root
    nt = float(np.linalg.norm(t))
    if nt > 0:
        vox = vox[(vox - root) @ (t / nt) >= 0.0]
    if len(vox) == 0:
        return end.copy()
    dist = np.linalg.norm(vox - root, axis=1)
    order = np.argsort(-dist, kind="stable")
    # Only voxels whose nearest path voxel lies beyond the root count: a bent
    # limb's own volume may fold back past the root's plane. Checked farthest
    # first, in chunks, so a few dozen voxels are tested, not the whole limb.
    keep: list = []
    best = None
    for c in range(0, len(order), 64):
        idx = order[c:c + 64]
        if best is not None and dist[idx[0]] < best - cap_vox:
            break
        ok = np.ones(len(idx), bool)
        if r > 0:
            v = vox[idx]
            d_end = ((v[:, None, :] - path[None, r:, :]) ** 2).sum(2).min(1)
            d_rest = ((v[:, None, :] - path[None, :r, :]) ** 2).sum(2).min(1)
            ok = d_end <= d_rest
        if ok.any():
            keep.extend(idx[ok].tolist())
            if best is None:
                best = float(dist[idx[ok][0]])
    if best is None:
        return end.copy()
    keep = np.array(keep)
    keep = keep[dist[keep] >= best - cap_vox]
    tip = vox[keep].mean(axis=0)
    reach = float(np.linalg.norm(tip - root))
    # never shorter than the skeleton's own end
    if reach < nt or reach == 0.0:
        return end.copy()
    return tip + (tip - root) * (surface_vox / reach)


@dataclass(frozen=True, eq=False)
class Branch:
    """One branch's derived record (see :attr:`Skeleton.branches`)."""

    id: int
    path_ijk: np.ndarray
    points_m: np.ndarray
    radius_m: np.ndarray
    length_m: float
    n_voxels: int
    volume_m3: float
    end_types: tuple
    end_junctions: tuple
    #: per end: extremity (world metres, (3,)) of a free end, None otherwise
    tips_m: tuple = (None, None)


@dataclass(frozen=True, eq=False)
class Skeleton:
    """A thinned volume analysed into branches and junction clusters.

    Build with :func:`skeletonize_volume` or :meth:`Skeleton.from_thinned`.

    Attributes
    ----------
    volume : Volume
        The (cleaned) object that was thinned.
    mask : (nx, ny, nz) bool ndarray
        Skeleton voxels.
    sqdist : (nx, ny, nz) int32 ndarray
        Squared distance transform of ``volume`` (voxels^2).
    trace : Trace
        Branch paths, end types and junction clusters (voxel indices).
    offset : (3,) int64 ndarray
        Index of ``volume``'s voxel [0, 0, 0] in the grid it was cropped from.
    owner : (nx, ny, nz) int32 ndarray
        Branch id owning each object voxel (nearest branch voxel through the
        object, breadth-first over 26-neighbours; junction voxels and their
        basins go to the nearest branch voxel; 3-4-5 chamfer geodesic distance,
        ties to the lower branch id), -1 outside the object or in components
        without a branch.

    References
    ----------
    Paper section 2.3.1 (Fig. 4: end points, connection points, crossings,
    branches) and 2.3.2a (branch length and volume).
    """

    volume: Volume
    mask: np.ndarray
    sqdist: np.ndarray
    trace: Trace
    owner: np.ndarray
    offset: np.ndarray = field(default_factory=lambda: np.zeros(3, np.int64))

    @classmethod
    def from_thinned(cls, volume: Volume, skel_mask, sqdist=None, *, offset=(0, 0, 0)) -> "Skeleton":
        """Analyse a skeleton mask of ``volume`` (same shape).

        ``offset`` only records where ``volume`` sits in a larger grid it was
        cropped from (see :func:`skeletonize_volume`).
        """
        skel = np.asarray(skel_mask, bool)
        if skel.shape != volume.shape:
            raise ValueError(f"skeleton mask shape {skel.shape} differs from volume shape {volume.shape}")
        if sqdist is None:
            sqdist = squared_edt(volume.occupancy)
        sqdist = np.asarray(sqdist)
        if sqdist.shape != volume.shape:
            raise ValueError(f"sqdist shape {sqdist.shape} differs from volume shape {volume.shape}")
        tr = trace_branches(skel)
        owner = _assign_owner(volume.occupancy, list(tr.paths))
        return cls(volume, skel, sqdist, tr, owner, np.asarray(offset, np.int64).reshape(3))

    def owner_on(self, volume: Volume) -> np.ndarray:
        """``owner`` on the grid of ``volume`` (same pitch, lattice-aligned), -1 elsewhere."""
        if not np.isclose(volume.pitch, self.volume.pitch):
            raise ValueError(f"owner_on: pitch {volume.pitch} differs from {self.volume.pitch}")
        off = np.rint((self.volume.origin - volume.origin) / volume.pitch).astype(np.int64)
        out = np.full(volume.shape, -1, np.int32)
        dst = tuple(slice(max(o, 0), min(o + n, m)) for o, n, m in zip(off, self.owner.shape, volume.shape))
        if all(d.start < d.stop for d in dst):
            src = tuple(slice(d.start - o, d.stop - o) for d, o in zip(dst, off))
            out[dst] = self.owner[src]
        return out

    # --- counts -----------------------------------------------------------------
    @property
    def n_branches(self) -> int:
        return len(self.trace.paths)

    @property
    def n_junctions(self) -> int:
        return self.trace.n_junctions

    @property
    def n_components(self) -> int:
        """26-connected components of the skeleton."""
        return self.trace.n_components

    @cached_property
    def n_skeleton_voxels(self) -> int:
        return int(np.count_nonzero(self.mask))

    @property
    def graph_cycle_rank(self) -> int:
        """Independent loops of the branch multigraph: E - V + C.

        Vertices are junction clusters, free ends, and one vertex per closed
        loop without a junction; edges are branches.
        """
        n_free = sum(e.count("end") for e in self.trace.end_types)
        n_loops = sum(1 for e in self.trace.end_types if e[0] == "loop")
        v = self.n_junctions + n_free + n_loops
        return self.n_branches - v + self.n_components

    @cached_property
    def cycle_rank(self) -> int:
        """Independent loops (tunnels) of the skeleton: its first Betti number.

        Equal to :attr:`graph_cycle_rank` unless a junction cluster itself
        encloses a tunnel (a tiny ring of crossing voxels around a one-voxel
        hole), which contracting the cluster would hide; the thinning keeps
        the input's tunnels, so this always equals the input's b1.
        """
        return sparse_betti_numbers(self.mask)[1]

    # --- per-branch tables --------------------------------------------------------
    @property
    def _flat(self) -> tuple:
        """The trace's flat arrays: branch voxels and their starts, end codes,
        end clusters, cluster voxels and their starts."""
        tr = self.trace
        return (tr.branch_voxels, tr.branch_start, tr.end_codes, tr.end_clusters,
                tr.cluster_voxels, tr.cluster_start)

    @cached_property
    def _tables(self) -> tuple:
        """Kernel tables: junction centres, branch points, radii, starts, lengths."""
        pc, pstart, ends, ejs, jv, jstart = self._flat
        sq = self.sqdist
        path_sq = sq[tuple(pc.T)].astype(np.float64)
        return _kern_skel.branch_tables(pc, pstart, ends, ejs, jv, jstart, path_sq,
                                        np.asarray(self.junction_radius_m, np.float64),
                                        self.volume.origin, float(self.volume.pitch))

    @cached_property
    def junction_points_m(self) -> np.ndarray:
        """(n_junctions, 3) centre of each junction cluster, metres."""
        return self._tables[0]

    @cached_property
    def junction_radius_m(self) -> np.ndarray:
        """(n_junctions,) largest local radius within each cluster, metres."""
        _, _, _, _, jv, jstart = self._flat
        if len(jstart) == 1:
            return np.array([])
        # the maximum in sqdist's own type, as np.sqrt of each cluster's max would
        return np.sqrt(np.maximum.reduceat(self.sqdist[tuple(jv.T)], jstart[:-1])) * self.volume.pitch

    @cached_property
    def _owned_tips(self) -> tuple:
        """Owned voxels per branch and the free ends' tips (world metres, (nb, 2, 3))."""
        pc, pstart, ends, _, _, _ = self._flat
        nb = len(pstart) - 1
        end_vox = np.stack([pc[pstart[:-1]], pc[pstart[1:] - 1]], axis=1) if nb else pc.reshape(0, 2, 3)
        # np.sqrt in sqdist's own type, then a float, as free_end_tip's callers did
        end_rad = np.sqrt(self.sqdist[tuple(end_vox.reshape(-1, 3).T)]).astype(np.float64).reshape(nb, 2)
        counts, tips, status, roots, owned, ostart = _kern_skel.owned_and_tips(
            np.ascontiguousarray(self.owner, np.int32), np.flatnonzero(self.volume.occupancy),
            pc, pstart, ends, end_rad, _TIP_BACK, _TIP_CAP_VOX, _TIP_SURFACE_VOX)
        for b, side in zip(*np.nonzero(status == 2)):
            path = self.trace.paths[b]
            p = np.ascontiguousarray(path if side == 1 else path[::-1])
            mine = owned[ostart[b]:ostart[b + 1]]
            # A voxel exactly on the root's plane decides: free_end_tip's own float
            # test, on the same C-ordered (m, 3) array (BLAS rounds by layout and row).
            vox, root = mine.astype(np.float64), p[roots[b, side]].astype(np.float64)
            t = p[-1] - root
            cand = (vox - root) @ (t / float(np.linalg.norm(t))) >= 0.0
            status[b, side], tips[b, side] = _kern_skel.decided_tip(
                p, mine, cand, int(roots[b, side]), _TIP_CAP_VOX, _TIP_SURFACE_VOX)
        return counts, self.volume.origin + tips * self.volume.pitch, status

    @cached_property
    def n_voxels(self) -> np.ndarray:
        """(n_branches,) object voxels owned by each branch."""
        return self._owned_tips[0]

    @cached_property
    def branches(self) -> tuple:
        """Per-branch :class:`Branch` records, by branch id."""
        _, pts, rad, start, length = self._tables
        _, tips, status = self._owned_tips
        vv = self.volume.voxel_volume_m3
        start, length, nvox, free = start.tolist(), length.tolist(), self.n_voxels.tolist(), \
            (status >= 0).tolist()
        # Junction ends reach the cluster centre so consecutive branches meet (in the tables).
        return tuple(Branch(b, path, pts[start[b]:start[b + 1]], rad[start[b]:start[b + 1]],
                            length[b], nvox[b], nvox[b] * vv, tuple(ends), tuple(int(j) for j in ej),
                            tuple(tips[b, s] if free[b][s] else None for s in (0, 1)))
                     for b, (path, ends, ej) in enumerate(zip(self.trace.paths, self.trace.end_types,
                                                             self.trace.end_junctions)))

    @property
    def total_length_m(self) -> float:
        return float(sum(br.length_m for br in self.branches))

    def classes(self) -> np.ndarray:
        """Voxel classes over the volume: 0 none, 1 end, 2 connection, 3 junction."""
        deg = voxel_degrees(self.mask)
        out = np.zeros(self.mask.shape, np.int8)
        out[self.mask & (deg <= 1)] = 1
        out[self.mask & (deg == 2)] = 2
        out[self.mask & (deg >= 3)] = 3
        return out


def _crop(volume: Volume) -> tuple[Volume, np.ndarray]:
    occ = volume.occupancy
    box = occupied_box(occ)
    if box is None:
        return volume, np.zeros(3, np.int64)
    if occ.flags.c_contiguous and (box[0] == 1).all() and (box[1] == np.array(occ.shape) - 1).all():
        return volume, np.zeros(3, np.int64)   # already the box + 1 empty voxel
    src, pad = padded_box(occ, 1)
    lo = np.array([sl.start - p[0] for sl, p in zip(src, pad)], np.int64)
    return Volume(np.pad(occ[src], pad), volume.origin + lo * volume.pitch, volume.pitch), lo


def skeletonize_volume(volume: Volume, method: str = "saito", prune: bool = False, *,
                       timings: dict | None = None) -> Skeleton:
    """Distance transform, thinning and skeleton analysis of a volume.

    Parameters
    ----------
    volume : Volume
        Occupancy grid (cleaned beforehand if needed, see ``volcap.skeleton.morphology``).
    method : {"saito", "lee"}
        Thinning method (:func:`volcap.skeleton.thinning.thin`).
    prune : bool
        Remove short spurs (:func:`volcap.skeleton.thinning.prune_spurs`); off by default
        as in the paper.
    timings : dict, optional
        If given, wall time in ms is added under ``"distance"``, ``"thinning"``
        (including pruning) and ``"skeleton"``.

    Returns
    -------
    Skeleton
        On ``volume`` cropped to its occupied box + 1 empty voxel (same lattice;
        ``Skeleton.offset`` is the index of the crop's voxel [0, 0, 0] in
        ``volume``, :meth:`Skeleton.owner_on` maps ``owner`` back). Cropping
        first keeps every stage proportional to the body, not the capture box.

    Examples
    --------
    A plus-shaped slab: four arms meeting in one junction cluster.

    >>> import numpy as np
    >>> from volcap.volume import Volume
    >>> plus = np.zeros((21, 21, 5), bool)
    >>> plus[1:20, 9:12, 1:4] = True
    >>> plus[9:12, 1:20, 1:4] = True
    >>> skel = skeletonize_volume(Volume(plus, origin=(0.0, 0.0, 0.0), pitch=0.02))
    >>> skel.n_branches, skel.n_junctions, skel.n_components, skel.cycle_rank
    (4, 1, 1, 0)

    References
    ----------
    Paper sections 2.2 and 2.3.1.
    """


    def lap(stage, t0):
        if timings is not None:
            timings[stage] = timings.get(stage, 0.0) + (time.perf_counter() - t0) * 1e3
        return time.perf_counter()

    t = time.perf_counter()
    volume, offset = _crop(volume)
    sq = squared_edt(volume.occupancy)
    t = lap("distance", t)
    skel = thin(volume.occupancy, method, sqdist=sq)
    if prune:
        skel = prune_spurs(skel, sq)
    t = lap("thinning", t)
    out = Skeleton.from_thinned(volume, skel, sq, offset=offset)
    _ = out.branches  # derive the tables inside the timed stage
    lap("skeleton", t)
    return out
