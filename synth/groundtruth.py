"""Ground-truth voxels with body parts for synthetic frames.

The CAD side of the paper's database construction (section 2.3.2b) needs, for
each posed body, the volume a perfect capture would produce at the capture
resolution (section 2.1: 2 cm voxels) and the body part of every voxel, so that
skeleton branches can be labelled automatically and estimates evaluated.

The posed skin is closed, so a point-in-mesh test on voxel centres is an exact
solid voxelisation. (Marking surface voxels and filling them overestimates a
slim body by tens of percent at 2 cm.)
"""

from __future__ import annotations

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from volcap.volume import Volume

__all__ = ["voxelize", "voxel_grid", "mesh_volume_m3", "part_counts"]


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
             part_names=None) -> tuple[Volume, np.ndarray]:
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
    Uses ``trimesh.Trimesh.contains`` (ray casting through embree when
    ``embreex`` is installed). Paper section 2.1 (volume at 2 cm), 2.3.2b (CAD data).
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

    origin, shape = voxel_grid(v.min(0), v.max(0), pitch)
    mesh = trimesh.Trimesh(v, f, process=False, validate=False)
    axes = [origin[d] + pitch * np.arange(shape[d]) for d in range(3)]
    centres = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    inside = np.asarray(mesh.contains(centres), dtype=bool)
    occ = inside.reshape(shape)

    parts = np.full(shape, -1, np.int8)
    if inside.any():
        tri_parts = vp[f]
        # majority of three (ties -> the first vertex's part)
        face_part = np.where(tri_parts[:, 1] == tri_parts[:, 2], tri_parts[:, 1], tri_parts[:, 0])
        samples = np.vstack([v, v[f].mean(axis=1)])
        sample_part = np.concatenate([vp, face_part])
        _, nearest = cKDTree(samples).query(centres[inside])
        parts.reshape(-1)[np.flatnonzero(inside)] = sample_part[nearest].astype(np.int8)
    return Volume(occ, origin, pitch), parts


def part_counts(parts: np.ndarray, part_names) -> dict[str, int]:
    """Number of voxels of every part (all names present, zero when absent)."""
    p = np.asarray(parts)
    counts = np.bincount(p[p >= 0].astype(np.int64), minlength=len(part_names))
    return {name: int(counts[i]) for i, name in enumerate(part_names)}
