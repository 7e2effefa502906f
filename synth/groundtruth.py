"""Ground-truth voxels with body parts for synthetic frames.

The CAD side of the paper's database construction (section 2.3.2b) needs, for
each posed body, the volume a perfect capture would produce at the capture
resolution (section 2.1: 2 cm voxels) and the body part of every voxel, so that
skeleton branches can be labelled automatically and estimates evaluated.

The posed skin is closed, so a point-in-mesh test on voxel centres is an exact
solid voxelisation. (Marking surface voxels and filling them overestimates a
slim body by tens of percent at 2 cm.) The test counts, along every vertical
column of voxel centres, the skin's crossings below each centre
(:func:`column_parity`); centres within a float32 rounding of the skin, where
that exact count and the ray casting the ground truth was first made with
(``trimesh.Trimesh.contains``, embree in float32) may disagree, are decided by the
ray casting, so the two give the same voxels.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from volcap.volume import Volume

__all__ = ["voxelize", "voxel_grid", "mesh_volume_m3", "part_counts", "column_parity",
           "near_surface", "InsideTest"]


@dataclass(frozen=True)
class InsideTest:
    """Which voxel centres the exact column parity leaves to ray casting.

    Attributes
    ----------
    defer_within : float
        Centres closer than this to a triangle's plane (inside the triangle's
        bounding box grown by twice as much) go to ``trimesh.Trimesh.contains``,
        as a fraction of the mesh's bounding-box diagonal (trimesh scales that
        diagonal to 100 units before rounding to float32). Measured on a posed
        body (diagonal 2.5 m, 40,000 skin points moved along the face normal):
        trimesh misjudges 4,130 points at 3e-8 m, 44 at 1e-7 m and none at
        2e-7 m (the float32 step of its scaled coordinates is 1.9e-7 m); 4e-7 of
        the diagonal is 1e-6 m, five times that.
    """

    defer_within: float = 4e-7


def _triangle_boxes(v, f):
    """Per triangle, the lower and upper corner of its bounding box."""
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    return np.minimum(np.minimum(a, b), c), np.maximum(np.maximum(a, b), c)


def _lattice_ranges(lo, hi, axes):
    """Per box, the index range ``[start, stop)`` of ``axes`` values in ``[lo, hi]``."""
    start = np.searchsorted(axes, lo, "left")
    stop = np.searchsorted(axes, hi, "right")
    return start, np.maximum(stop, start)


def _expand(ranges):
    """``(box, index per axis)`` of every lattice point of every box's index ranges."""
    counts = np.ones(len(ranges[0][0]), np.int64)
    for start, stop in ranges:
        counts *= stop - start
    box = np.repeat(np.arange(len(counts)), counts)
    rank = np.arange(len(box)) - np.repeat(np.cumsum(counts) - counts, counts)
    out = []
    for start, stop in reversed(ranges):
        n = (stop - start)[box]
        out.append(start[box] + rank % n)
        rank //= n
    return box, out[::-1]


def _edge_signs(xy, tri, px, py):
    """Side of ``(px, py)`` of each triangle edge (3 arrays): +1 left, -1 right, never 0.

    Each edge is evaluated from its lower-numbered vertex, so the two triangles on an
    edge see the same value with opposite signs and a column is counted in exactly
    one of them; a point on an edge's line is moved by ``(eps, eps**2)`` (simulation
    of simplicity), which a symmetric body's midline columns need. A triangle whose
    projection is a segment is never entered.
    """
    out = []
    for s, t in ((0, 1), (1, 2), (2, 0)):
        u, w = tri[:, s], tri[:, t]
        flip = u > w
        lo, hi = np.where(flip, w, u), np.where(flip, u, w)
        dx, dy = xy[hi, 0] - xy[lo, 0], xy[hi, 1] - xy[lo, 1]
        val = np.sign(dx * (py - xy[lo, 1]) - dy * (px - xy[lo, 0]))
        tie = np.where(dy != 0, -np.sign(dy), np.sign(dx))
        val = np.where(val == 0, tie, val)
        out.append(np.where(flip, -val, val))
    return out


def column_parity(vertices, faces, axes) -> np.ndarray:
    """Inside test of lattice points by counting the crossings of vertical lines.

    Parameters
    ----------
    vertices : (n, 3) float64 ndarray
    faces : (m, 3) int64 ndarray
        A closed surface.
    axes : sequence of three 1-D float64 ndarrays
        Increasing x, y and z coordinates of the lattice.

    Returns
    -------
    (len(x), len(y), len(z)) bool ndarray
        True where an odd number of triangles cross the vertical line through the
        point below it: the point is inside the closed surface (for a
        self-intersecting one, inside an odd number of its sheets, as ray parity
        in any direction gives). Exact up to the rounding of one crossing height.

    References
    ----------
    Paper section 2.1 (the volume at the capture resolution).
    """
    v, f = vertices, faces
    shape = tuple(len(a) for a in axes)
    lo, hi = _triangle_boxes(v, f)
    box, (ci, cj) = _expand([_lattice_ranges(lo[:, d], hi[:, d], axes[d]) for d in range(2)])
    px, py = axes[0][ci], axes[1][cj]
    s0, s1, s2 = _edge_signs(v[:, :2], f[box], px, py)
    hit = (s0 == s1) & (s1 == s2) & (s0 != 0)
    box, ci, cj, px, py = box[hit], ci[hit], cj[hit], px[hit], py[hit]
    # height of the triangle's plane over the column: barycentric weights from the
    # projected sub-triangle areas
    a, b, c = (v[f[box, k]] for k in range(3))
    wa = (b[:, 0] - px) * (c[:, 1] - py) - (b[:, 1] - py) * (c[:, 0] - px)
    wb = (c[:, 0] - px) * (a[:, 1] - py) - (c[:, 1] - py) * (a[:, 0] - px)
    wc = (a[:, 0] - px) * (b[:, 1] - py) - (a[:, 1] - py) * (b[:, 0] - px)
    zc = (wa * a[:, 2] + wb * b[:, 2] + wc * c[:, 2]) / (wa + wb + wc)
    first_above = np.searchsorted(axes[2], zc, "right")
    flips = np.zeros((shape[0] * shape[1], shape[2] + 1), np.int64)
    np.add.at(flips, (ci * shape[1] + cj, first_above), 1)
    return (np.cumsum(flips[:, :-1], axis=1) & 1).astype(bool).reshape(shape)


def near_surface(vertices, faces, axes, distance: float) -> np.ndarray:
    """Flat indices of the lattice points within ``distance`` of a triangle's plane.

    Only points inside the triangle's bounding box grown by ``2 * distance`` count,
    which keeps every point within ``distance`` of the surface (and a few more).

    Parameters
    ----------
    vertices, faces, axes
        As in :func:`column_parity`.
    distance : float
        Metres.

    Returns
    -------
    (k,) int64 ndarray
        Sorted, unique indices into the C-ordered lattice.
    """
    v, f = vertices, faces
    shape = tuple(len(a) for a in axes)
    lo, hi = _triangle_boxes(v, f)
    grow = 2.0 * distance
    box, idx = _expand([_lattice_ranges(lo[:, d] - grow, hi[:, d] + grow, axes[d])
                        for d in range(3)])
    if len(box) == 0:
        return np.zeros(0, np.int64)
    a, b, c = (v[f[box, k]] for k in range(3))
    normal = np.cross(b - a, c - a)
    length = np.linalg.norm(normal, axis=1)
    pts = np.stack([axes[d][idx[d]] for d in range(3)], axis=1)
    height = np.abs(np.einsum("ij,ij->i", pts - a, normal))
    # degenerate triangles: every point of their box
    close = (height < distance * length) | (length == 0)
    return np.unique(np.ravel_multi_index(tuple(i[close] for i in idx), shape))


def mesh_volume_m3(vertices, faces) -> float:
    """Signed enclosed volume (m^3) of a closed triangle mesh, outward-oriented > 0."""
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def voxel_grid(lo, hi, pitch: float, margin: int = 1) -> tuple[np.ndarray, tuple[int, int, int]]:
    """Lattice of voxel centres on multiples of ``pitch`` covering ``[lo, hi]`` + ``margin`` voxels.

    Returns
    -------
    origin : (3,) ndarray
        Centre of voxel ``[0, 0, 0]`` (an integer multiple of ``pitch``), metres.
    shape : tuple of int
    """
    lo_k = np.floor(np.asarray(lo, dtype=np.float64) / pitch).astype(np.int64) - margin
    hi_k = np.ceil(np.asarray(hi, dtype=np.float64) / pitch).astype(np.int64) + margin
    return lo_k * pitch, tuple(int(n) for n in (hi_k - lo_k + 1))


def voxelize(vertices, faces, vertex_part=None, *, pitch: float = 0.02,
             part_names=None, inside_test: InsideTest = InsideTest()) -> tuple[Volume, np.ndarray]:
    """Solid voxelisation of a closed body mesh with a body part per voxel.

    Parameters
    ----------
    vertices : (n, 3) array_like
        Posed skin, world metres.
    faces : (m, 3) array_like of int
        Triangles; the surface must be closed (watertight) for the inside test.
    vertex_part : (n,) array_like of int, optional
        Part index of every vertex (``synth.body.PART_NAMES``); without it every
        occupied voxel gets part 0.
    pitch : float
        Voxel edge (metres); the paper captures at 0.02.
    part_names : sequence of str, optional
        Only used to check that ``vertex_part`` indexes it.
    inside_test : InsideTest
        Which centres go to ray casting.

    Returns
    -------
    volume : Volume
        Occupancy of the voxels whose centre is inside the skin; centres lie on
        integer multiples of ``pitch`` (like trimesh's ``voxelized``); the grid is
        the mesh bounds plus one empty voxel on every side.
    parts : (nx, ny, nz) int8 ndarray
        Part of each occupied voxel, -1 elsewhere: the part of the nearest
        skin sample (vertices and face centroids, a face taking its vertices'
        majority part).

    Notes
    -----
    Inside: :func:`column_parity`, with the centres :func:`near_surface` finds decided by
    ``trimesh.Trimesh.contains`` (ray casting through embree when ``embreex`` is
    installed), which decided every centre before. Paper section 2.1 (volume at 2 cm),
    2.3.2b (CAD data).
    """

    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    if v.ndim != 2 or v.shape[1] != 3 or len(v) == 0:
        raise ValueError(f"vertices: expected a non-empty (n, 3) array, got shape {v.shape}")
    if f.ndim != 2 or f.shape[1] != 3 or len(f) == 0:
        raise ValueError(f"faces: expected a non-empty (m, 3) array, got shape {f.shape}")
    if f.min() < 0 or f.max() >= len(v):
        raise ValueError(f"faces: vertex index out of range 0..{len(v) - 1}")
    pitch = float(pitch)
    if not np.isfinite(pitch) or pitch <= 0:
        raise ValueError(f"pitch: expected a positive number of metres, got {pitch!r}")
    if vertex_part is None:
        vp = np.zeros(len(v), np.int64)
    else:
        vp = np.asarray(vertex_part).astype(np.int64).reshape(-1)
        if vp.shape != (len(v),):
            raise ValueError(f"vertex_part: expected {len(v)} entries, got {vp.shape[0]}")
        if part_names is not None and (vp.min() < 0 or vp.max() >= len(part_names)):
            raise ValueError(f"vertex_part: values must index part_names (0..{len(part_names) - 1})")

    lo, hi = v.min(0), v.max(0)
    origin, shape = voxel_grid(lo, hi, pitch)
    axes = [origin[d] + pitch * np.arange(shape[d]) for d in range(3)]
    occ = column_parity(v, f, axes)
    doubt = near_surface(v, f, axes, inside_test.defer_within * float(np.linalg.norm(hi - lo)))
    if len(doubt):
        mesh = trimesh.Trimesh(v, f, process=False, validate=False)
        occ.reshape(-1)[doubt] = mesh.contains(_centres(axes, np.unravel_index(doubt, shape)))

    parts = np.full(shape, -1, np.int8)
    inside = np.flatnonzero(occ)
    if len(inside):
        tri_parts = vp[f]
        # majority of three (ties -> the first vertex's part)
        face_part = np.where(tri_parts[:, 1] == tri_parts[:, 2], tri_parts[:, 1], tri_parts[:, 0])
        samples = np.vstack([v, v[f].mean(axis=1)])
        sample_part = np.concatenate([vp, face_part])
        _, nearest = cKDTree(samples).query(_centres(axes, np.unravel_index(inside, shape)))
        parts.reshape(-1)[inside] = sample_part[nearest].astype(np.int8)
    return Volume(occ, origin, pitch), parts


def _centres(axes, index) -> np.ndarray:
    """(k, 3) centres of the voxels ``index`` (a tuple of three index arrays)."""
    return np.stack([axes[d][index[d]] for d in range(3)], axis=1)


def part_counts(parts: np.ndarray, part_names) -> dict[str, int]:
    """Number of voxels of every part (all names present, zero when absent)."""
    p = np.asarray(parts)
    counts = np.bincount(p[p >= 0].astype(np.int64), minlength=len(part_names))
    return {name: int(counts[i]) for i, name in enumerate(part_names)}
