"""Ground-truth voxelisation: exact on analytic shapes, consistent with trimesh on the body."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from synth.body import PART_NAMES, load_body
from synth.groundtruth import mesh_volume_m3, part_counts, voxel_grid, voxelize
from synth.skinning import pose_body

PITCH = 0.02


def lattice_count(lo, hi, pitch):
    """Number of multiples of ``pitch`` strictly inside ``(lo, hi)``."""
    return int(np.floor((hi - 1e-12) / pitch) - np.ceil((lo + 1e-12) / pitch) + 1)


@pytest.fixture(scope="module")
def rest():
    body = load_body()
    vol, parts = voxelize(body.vertices, body.faces, body.vertex_part, pitch=PITCH)
    return body, vol, parts


def test_box_voxelisation_is_exact():
    # box faces between lattice planes, so every centre is unambiguously in or out
    lo, hi = np.array([-0.113, 0.257, 0.031]), np.array([0.187, 0.449, 0.315])
    box = trimesh.creation.box(bounds=[lo, hi])
    vol, parts = voxelize(box.vertices, box.faces, pitch=PITCH)
    expected = np.prod([lattice_count(a, b, PITCH) for a, b in zip(lo, hi)])
    assert vol.n_voxels == expected
    centres = vol.occupied_centers()
    assert np.all((centres > lo) & (centres < hi))
    assert np.allclose(vol.origin / PITCH, np.round(vol.origin / PITCH), atol=1e-9)
    # part 0 everywhere inside, -1 exactly outside
    assert np.array_equal(parts >= 0, vol.occupancy) and set(np.unique(parts)) == {-1, 0}


def _winding(triangles, pts):
    """Generalised winding number of a closed triangle soup at ``pts`` (van Oosterom-Strackee)."""
    tri = triangles[None] - pts[:, None, None, :]   # (p, m, 3, 3)
    a, b, c = tri[..., 0, :], tri[..., 1, :], tri[..., 2, :]
    la, lb, lc = (np.linalg.norm(x, axis=-1) for x in (a, b, c))
    num = np.einsum("pmi,pmi->pm", a, np.cross(b, c))
    den = (la * lb * lc + np.einsum("pmi,pmi->pm", a, b) * lc
           + np.einsum("pmi,pmi->pm", b, c) * la + np.einsum("pmi,pmi->pm", c, a) * lb)
    return 2 * np.arctan2(num, den).sum(1) / (4 * np.pi)


def test_sphere_matches_brute_force_inside_test():
    mesh = trimesh.creation.icosphere(subdivisions=2, radius=0.15)
    mesh.apply_translation([0.311, -0.207, 0.5])
    vol, _ = voxelize(mesh.vertices, mesh.faces, pitch=PITCH)
    # reference: point-in-polyhedron by winding number over the triangles
    axes = [vol.origin[d] + PITCH * np.arange(vol.shape[d]) for d in range(3)]
    pts = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    winding = np.concatenate([_winding(mesh.vertices[mesh.faces], chunk)
                              for chunk in np.array_split(pts, 8)])
    ref = (np.abs(winding) > 0.5).reshape(vol.shape)
    assert np.array_equal(vol.occupancy, ref)


def test_grid_is_bounds_plus_one_empty_voxel(rest):
    body, vol, _ = rest
    occ = vol.occupancy
    for axis in range(3):
        assert not np.take(occ, 0, axis=axis).any() and not np.take(occ, -1, axis=axis).any()
    lo_c, hi_c = vol.origin, vol.index_to_world(np.array(vol.shape) - 1)
    assert np.all(lo_c <= body.vertices.min(0) - PITCH + 1e-9)
    assert np.all(hi_c >= body.vertices.max(0) + PITCH - 1e-9)
    origin, shape = voxel_grid(body.vertices.min(0), body.vertices.max(0), PITCH)
    assert np.allclose(origin, vol.origin) and shape == vol.shape


def test_body_volume_matches_mesh_volume(rest):
    body, vol, _ = rest
    mesh = trimesh.Trimesh(body.vertices, body.faces, process=False)
    assert mesh.is_watertight
    assert mesh_volume_m3(body.vertices, body.faces) == pytest.approx(mesh.volume, rel=1e-9)
    assert vol.n_voxels * PITCH ** 3 == pytest.approx(mesh.volume, rel=0.03)


def test_body_voxels_inside_trimesh_filled_voxelisation(rest):
    """Peer: trimesh's surface voxels + fill, on the same lattice, is a superset."""
    body, vol, _ = rest
    vg = trimesh.Trimesh(body.vertices, body.faces, process=False).voxelized(PITCH).fill()
    assert np.allclose(vg.transform[:3, 3] / PITCH, np.round(vg.transform[:3, 3] / PITCH))
    idx = vol.world_to_index(vg.points)
    theirs = np.zeros(vol.shape, bool)
    theirs[tuple(idx.T)] = True
    assert np.count_nonzero(vol.occupancy & ~theirs) <= 0.002 * vol.n_voxels
    # surface voxels overestimate a slim body (the reason for the inside test)
    assert theirs.sum() > 1.2 * vol.n_voxels


def test_parts_are_plausible_at_rest(rest):
    body, vol, parts = rest
    counts = part_counts(parts, PART_NAMES)
    assert all(counts[p] > 0 for p in PART_NAMES), counts
    assert np.array_equal(parts >= 0, vol.occupancy)
    assert counts["torso"] == max(counts.values())
    joints = pose_body(body, {}).joints()
    centres = vol.index_to_world(np.argwhere(vol.occupancy))
    pv = parts[vol.occupancy]

    def of(name):
        return centres[pv == PART_NAMES.index(name)]

    assert of("head")[:, 2].min() > max(joints["shoulder_l"][2], joints["shoulder_r"][2]) - 0.05
    assert of("head")[:, 2].mean() > joints["neck"][2]
    # the person's left is +X (facing -Y)
    for part in ("upper_arm", "lower_arm", "hand", "upper_leg", "lower_leg", "foot"):
        assert np.all(of(f"{part}_l")[:, 0] > 0) and np.all(of(f"{part}_r")[:, 0] < 0), part
    assert of("foot_l")[:, 2].max() < joints["knee_l"][2]
    for side in "lr":
        hand = of(f"hand_{side}")
        d = np.linalg.norm(hand - joints[f"wrist_{side}"], axis=1)
        assert d.max() < 0.25
        leg = of(f"lower_leg_{side}")[:, 2]
        assert joints[f"ankle_{side}"][2] - 0.06 < leg.mean() < joints[f"knee_{side}"][2] + 0.06


def test_left_right_parts_mirror_at_rest(rest):
    _, _, parts = rest
    c = part_counts(parts, PART_NAMES)
    for name in PART_NAMES:
        if name.endswith("_l"):
            other = c[name[:-1] + "r"]
            assert abs(c[name] - other) <= max(3, 0.05 * other), name


def test_thicker_body_has_more_voxels(rest):
    _, vol, _ = rest
    thick = load_body(thickness_scale=1.3)
    v2, _ = voxelize(thick.vertices, thick.faces, thick.vertex_part, pitch=PITCH)
    assert v2.n_voxels > 1.15 * vol.n_voxels


def test_finer_pitch_converges_to_mesh_volume(rest):
    body, _, _ = rest
    vol, _ = voxelize(body.vertices, body.faces, body.vertex_part, pitch=0.01)
    assert vol.n_voxels * 0.01 ** 3 == pytest.approx(mesh_volume_m3(body.vertices, body.faces), rel=0.01)


@pytest.mark.parametrize("kwargs, match", [
    ({"pitch": 0.0}, "pitch"),
    ({"pitch": -0.02}, "pitch"),
    ({"vertex_part": np.zeros(3, np.int8)}, "vertex_part"),
])
def test_bad_arguments_name_the_problem(kwargs, match):
    box = trimesh.creation.box()
    with pytest.raises(ValueError, match=match):
        voxelize(box.vertices, box.faces, **kwargs)


def test_bad_faces_name_the_problem():
    box = trimesh.creation.box()
    with pytest.raises(ValueError, match="faces"):
        voxelize(box.vertices, box.faces + 100)
    with pytest.raises(ValueError, match="vertices"):
        voxelize(np.zeros((0, 3)), box.faces)
