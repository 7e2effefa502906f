"""Ground-truth tests of synth.body: the converted MakeHuman skin, rig and parts."""

import numpy as np
import pytest
import trimesh

from synth.body import BONE_PART, PART_NAMES, load_body, vec_roll_to_mat3
from volcap.labels import PARTS


def _mesh(b):
    return trimesh.Trimesh(b.vertices, b.faces, process=False)


def test_part_names_are_volcap_parts():
    assert PART_NAMES == PARTS
    assert set(BONE_PART.values()) == set(PARTS)


def test_skin_is_closed_genus_zero(body):
    assert body.vertices.shape == (13380, 3)
    assert body.faces.shape == (2 * 13378, 3)
    m = _mesh(body)
    assert m.is_watertight and m.is_winding_consistent
    assert m.euler_number == 2
    assert m.volume > 0  # outward normals
    assert 0.050 < m.volume < 0.060  # the slim default body, about 55 L


def test_world_frame(body):
    v = body.vertices
    assert v[:, 2].min() == pytest.approx(0.0, abs=1e-9)
    assert body.height_m == pytest.approx(v[:, 2].max())
    assert 1.6 < body.height_m < 1.75
    assert abs(v[:, 0].min() + v[:, 0].max()) < 1e-6            # centred in x
    bi = body.bone_index
    # person's left is +X, toes point to -Y (the body faces -Y), head above pelvis
    assert body.heads[bi("LeftArm"), 0] > 0.1 and body.heads[bi("RightArm"), 0] < -0.1
    assert body.landmarks["joint-l-finger-3-4"][0][0] > 0.3
    for side in ("l", "r"):
        toe = body.landmarks[f"joint-{side}-toe-2-4"][0]
        ankle = body.heads[bi("LeftFoot" if side == "l" else "RightFoot")]
        assert toe[1] < ankle[1] - 0.08
    assert body.heads[bi("Head"), 2] > body.heads[bi("Hips"), 2] + 0.5


def test_rig_order_and_lengths(body):
    for i, p in enumerate(body.parents):
        assert p < i
    assert body.parents[body.bone_index("Hips")] == -1
    assert np.all(body.bone_lengths > 0.005)
    # the rest joints are cube centroids: the knee sits about mid-leg
    bi = body.bone_index
    assert body.heads[bi("LeftLeg"), 2] == pytest.approx(0.48, abs=0.05)


def test_weights(body):
    assert body.weight_indices.shape == body.weight_values.shape
    assert body.weight_indices.shape[1] <= 8
    np.testing.assert_allclose(body.weights.sum(axis=1), 1.0, atol=1e-9)
    np.testing.assert_allclose(body.weight_values.sum(axis=1), 1.0, atol=1e-9)
    assert body.weights.shape == (13380, len(body.bones))


def _brute_roll_matrix(vec, roll):
    """Reference: smallest rotation of +Y onto vec (scipy), then roll about vec."""
    from scipy.spatial.transform import Rotation
    y = np.array([0.0, 1.0, 0.0])
    d = vec / np.linalg.norm(vec)
    axis = np.cross(y, d)
    ang = np.arctan2(np.linalg.norm(axis), y @ d)
    r = Rotation.from_rotvec(axis / np.linalg.norm(axis) * ang) if np.linalg.norm(axis) > 0 else Rotation.identity()
    return (Rotation.from_rotvec(d * roll) * r).as_matrix()


@pytest.mark.parametrize("vec,roll", [((1, 0, 0), 0.0), ((0.3, -0.5, 0.8), 1.2), ((0, 0, -1), -2.0),
                                      ((0.2, 0.9, -0.1), 0.4), ((-0.6, -0.1, -0.7), 3.0)])
def test_vec_roll_to_mat3_matches_reference(vec, roll):
    m = vec_roll_to_mat3(vec, roll)
    np.testing.assert_allclose(m, _brute_roll_matrix(np.array(vec, float), roll), atol=1e-12)


def test_vec_roll_to_mat3_degenerate_minus_y():
    m = vec_roll_to_mat3((0, -1, 0), 0.0)
    np.testing.assert_allclose(m, np.diag([-1.0, -1.0, 1.0]), atol=1e-12)
    np.testing.assert_allclose(m @ m.T, np.eye(3), atol=1e-12)


def test_rest_frames(body):
    f = body.rest_frames
    np.testing.assert_allclose(np.einsum("bij,bik->bjk", f, f), np.broadcast_to(np.eye(3), f.shape), atol=1e-6)  # Blender near -Y approximates
    np.testing.assert_allclose(np.linalg.det(f), 1.0, atol=1e-6)
    d = (body.tails - body.heads) / body.bone_lengths[:, None]
    np.testing.assert_allclose(f[:, :, 1], d, atol=1e-6)


def test_vertex_parts(body):
    counts = np.bincount(body.vertex_part, minlength=len(PART_NAMES))
    assert np.all(counts > 100)
    for name in PART_NAMES:
        x = body.vertices[body.part_mask(name), 0]
        if name.endswith("_l"):
            assert x.min() > 0
        elif name.endswith("_r"):
            assert x.max() < 0
    # the head part ends at the base of the neck (chest joint), not below it
    chest_z = body.heads[body.bone_index("Neck"), 2]
    assert body.vertices[body.part_mask("head"), 2].min() > chest_z - 0.05
    # fingertip landmarks are inside the hand part's extent
    for s in ("l", "r"):
        hand = body.vertices[body.part_mask(f"hand_{s}")]
        tip = body.landmarks[f"joint-{s}-finger-3-4"][0]
        assert np.linalg.norm(hand - tip, axis=1).min() < 0.015


def test_height_scale(body):
    tall = load_body(height_scale=1.1)
    assert tall.height_m == pytest.approx(1.1 * body.height_m, rel=1e-9)
    np.testing.assert_allclose(tall.vertices, 1.1 * body.vertices, atol=1e-12)
    np.testing.assert_allclose(tall.bone_lengths, 1.1 * body.bone_lengths, rtol=1e-9)
    assert _mesh(tall).volume == pytest.approx(1.1 ** 3 * _mesh(body).volume, rel=1e-9)
    assert load_body(height_scale=1.1) is tall  # cached


@pytest.mark.parametrize("s", [0.85, 1.25])
def test_thickness_scale(body, s):
    thick = load_body(thickness_scale=s)
    np.testing.assert_allclose(thick.bone_lengths, body.bone_lengths, rtol=1e-9)
    assert thick.vertices[:, 2].min() == pytest.approx(0.0, abs=1e-12)
    m = _mesh(thick)
    assert m.is_watertight
    ratio = m.volume / _mesh(body).volume
    # a cylinder about its axis scales by s^2; the ends add up to s^3, joint overlaps less
    lo, hi = sorted((s ** 1.6, s ** 2.4))
    assert lo < ratio < hi
    # the height barely changes (only the soles and the top of the skull move)
    assert thick.height_m == pytest.approx(body.height_m, abs=0.03)


def test_bad_shape_arguments():
    with pytest.raises(ValueError, match="height_scale"):
        load_body(height_scale=0)
    with pytest.raises(ValueError, match="thickness_scale"):
        load_body(thickness_scale=-1)


def test_unknown_bone(body):
    with pytest.raises(KeyError, match="LeftArm"):
        body.bone_index("LeftArmm")
