"""The column-parity voxelisation equals the trimesh ray casting it replaced, voxel for voxel.

Oracle: ``tests/fixtures/voxelize_reference.py`` (every centre through
``trimesh.Trimesh.contains``, as ``voxelize`` did before) and exact inside tests of
solids whose surface passes exactly through lattice columns.
"""

from __future__ import annotations

import numpy as np
import pytest

from synth.body import load_body
from synth.groundtruth import column_parity, near_surface, voxel_grid, voxelize
from synth.poses import load_library
from synth.skinning import pose_body
from tests.fixtures.voxelize_reference import voxelize as reference_voxelize

PITCH = 0.02


def same(a, b):
    (va, pa), (vb, pb) = a, b
    return (np.array_equal(va.occupancy, vb.occupancy) and np.array_equal(va.origin, vb.origin)
            and va.pitch == vb.pitch and np.array_equal(pa, pb) and pa.dtype == pb.dtype)


@pytest.mark.parametrize("pose, root, shape", [
    ("t_pose", None, (1.0, 1.0)),          # symmetric: midline columns run along mesh edges
    ("hands_clasped", None, (1.0, 1.0)),   # touching skin
    ("squat", (0.37, -0.61, 0.0), (1.1, 1.3)),
    ("walk_l", (-0.52, 0.23, -0.013), (0.9, 1.0)),   # feet through the floor
])
def test_voxelize_equals_trimesh_reference(pose, root, shape):
    body = load_body(*shape)
    posed = pose_body(body, load_library()[pose].rotations, root_translation=root)
    args = (posed.vertices, posed.faces, posed.vertex_part)
    assert same(voxelize(*args, pitch=PITCH), reference_voxelize(*args, pitch=PITCH))


def test_voxelize_equals_reference_at_1_cm():
    posed = pose_body(load_body(), load_library()["arms_crossed"].rotations)
    args = (posed.vertices, posed.faces, posed.vertex_part)
    assert same(voxelize(*args, pitch=0.01), reference_voxelize(*args, pitch=0.01))


def octahedron(radius, centre):
    v = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], float)
    f = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4],
                  [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    return v * radius + centre, f


@pytest.mark.parametrize("centre", [(0.0, 0.0, 0.0), (0.04, -0.1, 0.3)])
def test_column_parity_through_vertices_and_edges(centre):
    # the top and bottom vertices sit on a lattice column, four edges in lattice planes
    v, f = octahedron(0.105, np.array(centre))
    origin, shape = voxel_grid(v.min(0), v.max(0), PITCH)
    axes = [origin[d] + PITCH * np.arange(shape[d]) for d in range(3)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), -1)
    exact = np.abs(grid - np.array(centre)).sum(-1) < 0.105
    assert np.array_equal(column_parity(v, f, axes), exact)
    # and reversed orientation / vertex order changes nothing (parity, not winding)
    assert np.array_equal(column_parity(v, f[:, ::-1], axes), exact)


def test_near_surface_finds_centres_within_the_distance():
    v, f = octahedron(0.1 + 5e-7, np.zeros(3))      # the centres (0.1, 0, 0) ... are 2.9e-7 m away
    origin, shape = voxel_grid(v.min(0), v.max(0), PITCH)
    axes = [origin[d] + PITCH * np.arange(shape[d]) for d in range(3)]
    near = np.unravel_index(near_surface(v, f, axes, 1e-6), shape)
    pts = np.stack([axes[d][near[d]] for d in range(3)], 1)
    on_face = np.abs(np.abs(np.stack(np.meshgrid(*axes, indexing="ij"), -1)).sum(-1) - 0.1) < 1e-9
    assert len(pts) >= on_face.sum() > 0
    assert np.all(np.abs(np.abs(pts).sum(1) - 0.1) < 1e-6 * np.sqrt(3) + 1e-12)
    assert len(near_surface(v, f, axes, 1e-8)) == 0


def test_centres_on_the_skin_go_to_ray_casting():
    # lattice centres 3e-8 m from the faces: decided by trimesh, as before
    v, f = octahedron(0.1 + 5e-8, np.array([0.02, 0.04, 0.1]))
    origin, shape = voxel_grid(v.min(0), v.max(0), PITCH)
    axes = [origin[d] + PITCH * np.arange(shape[d]) for d in range(3)]
    assert len(near_surface(v, f, axes, 4e-7 * np.linalg.norm(v.max(0) - v.min(0)))) > 0
    assert same(voxelize(v, f, pitch=PITCH), reference_voxelize(v, f, pitch=PITCH))
