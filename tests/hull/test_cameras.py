"""Cameras and rigs: projection against hand-computed values, rays, YAML, validation."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from volcap.hull.cameras import Camera, Rig, common_bounds, load_rig, save_rig, studio8


def simple_camera(dist=(0, 0, 0, 0, 0), name="c"):
    # Camera at world (0, 0, -5) looking along +Z (R = I, t = (0, 0, 5)).
    K = [[800.0, 0.0, 320.0], [0.0, 600.0, 240.0], [0.0, 0.0, 1.0]]
    return Camera(name, K, dist, np.eye(3), [0.0, 0.0, 5.0], 640, 480)


def test_project_hand_computed_pinhole():
    cam = simple_camera()
    uv = cam.project([[1.0, -0.5, 0.0], [0.0, 0.0, 5.0]])
    # x_cam = (1, -0.5, 5): u = 800 * 0.2 + 320 = 480, v = 600 * -0.1 + 240 = 180.
    np.testing.assert_allclose(uv, [[480.0, 180.0], [320.0, 240.0]], atol=1e-12)
    np.testing.assert_allclose(cam.depth([[1.0, -0.5, 0.0]]), [5.0])
    np.testing.assert_allclose(cam.center, [0.0, 0.0, -5.0])


def test_project_hand_computed_distortion():
    k1, k2, p1, p2, k3 = 0.1, -0.05, 0.01, -0.02, 0.003
    cam = simple_camera((k1, k2, p1, p2, k3))
    x, y = 0.2, -0.1  # normalised coordinates of (1, -0.5, 0)
    r2 = x * x + y * y
    radial = 1 + k1 * r2 + k2 * r2 ** 2 + k3 * r2 ** 3
    xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x)
    yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y
    uv = cam.project([[1.0, -0.5, 0.0]])
    np.testing.assert_allclose(uv[0], [800 * xd + 320, 600 * yd + 240], rtol=0, atol=1e-9)
    # By hand: r2 = 0.05, radial = 1.004875375, xd = 0.197975075, yd = -0.0989875375.
    np.testing.assert_allclose(uv[0], [478.38006, 180.6074775], atol=1e-9)


def test_behind_camera_is_nan_and_unseen():
    cam = simple_camera()
    uv = cam.project([[0.0, 0.0, -6.0], [0.0, 0.0, -5.0]])
    assert np.isnan(uv).all()
    _, _, seen = cam.pixel_index([[0.0, 0.0, -6.0], [100.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
    assert seen.tolist() == [False, False, True]


def test_pixel_index_uses_pixel_centres_at_integers():
    cam = simple_camera()
    # u = 320 + 800 * x / 5: pick x so that u = 10.49 (pixel 10) and 10.5 (pixel 11).
    pts = [[(10.49 - 320) * 5 / 800, 0, 0], [(10.5 - 320) * 5 / 800 + 1e-12, 0, 0],
           [(-0.5 - 320) * 5 / 800 + 1e-12, 0, 0], [(-0.51 - 320) * 5 / 800, 0, 0]]
    rows, cols, seen = cam.pixel_index(pts)
    assert cols[:3].tolist() == [10, 11, 0] and seen.tolist() == [True, True, True, False]
    assert rows[0] == 240


@pytest.mark.parametrize("dist", [(0, 0, 0, 0, 0), (-0.25, 0.08, 0.001, -0.002, -0.01)])
def test_rays_back_project_onto_pixel(dist):
    cam = Camera.look_at("c", (2.0, -1.0, 2.5), (0, 0, 1), fx=700, fy=690, width=640, height=480,
                         dist=dist)
    rng = np.random.default_rng(0)
    uv = rng.uniform([0, 0], [639, 479], size=(200, 2))
    o, d = cam.rays(uv)
    np.testing.assert_allclose(np.linalg.norm(d, axis=1), 1.0)
    np.testing.assert_allclose(o, np.broadcast_to(cam.center, o.shape))
    for s in (0.5, 3.0):
        np.testing.assert_allclose(cam.project(o + s * d), uv, atol=1e-6)


def test_look_at_orientation():
    cam = Camera.look_at("c", (0, -3, 1), (0, 0, 1), fx=500, width=101, height=81)
    # The target is at the image centre; +Z world (up) is image -v; +X world is image +u.
    np.testing.assert_allclose(cam.project([[0, 0, 1]])[0], [50, 40], atol=1e-12)
    up, right = cam.project([[0, 0, 1.5], [0.5, 0, 1]])
    assert up[1] < 40 and abs(up[0] - 50) < 1e-9
    assert right[0] > 50 and abs(right[1] - 40) < 1e-9


def test_rig_access():
    rig = studio8()
    assert len(rig) == 8 and rig.names == [f"cam{i}" for i in range(8)]
    assert rig["cam3"] is rig[3] and [c.name for c in rig] == rig.names
    with pytest.raises(KeyError, match="cam9"):
        rig["cam9"]
    with pytest.raises(ValueError, match="duplicate"):
        Rig((rig[0], rig[0]))


def _cylinder_points(n, radius, height, seed=0):
    rng = np.random.default_rng(seed)
    r = radius * np.sqrt(rng.random(n))
    a = rng.random(n) * 2 * np.pi
    return np.column_stack([r * np.cos(a), r * np.sin(a), rng.random(n) * height])


def _seen_by_all(rig, pts):
    ok = np.ones(len(pts), bool)
    for cam in rig:
        ok &= cam.pixel_index(pts)[2]
    return ok


def test_studio8_matches_paper_studio():
    rig = studio8()
    centers = np.array([c.center for c in rig])
    # Ceiling cameras inside the 5 m x 5 m room, evenly spaced on a circle.
    assert np.all(np.abs(centers[:, :2]) < 2.5) and np.all(centers[:, 2] > 2.0)
    ang = np.sort(np.arctan2(centers[:, 1], centers[:, 0]) % (2 * np.pi))
    np.testing.assert_allclose(np.diff(ang), 2 * np.pi / 8, atol=1e-9)
    assert all(c.width == 1024 and c.height == 768 for c in rig)
    # Common field of view about 3 m across and 2 m high.
    assert _seen_by_all(rig, _cylinder_points(50000, 1.5, 2.0)).mean() > 0.85
    # A 1.9 m person (a 0.4 m radius column) at the centre is inside every image.
    assert _seen_by_all(rig, _cylinder_points(50000, 0.4, 1.9, seed=1)).all()
    # ... but not the room's corners: the field of view is not the whole room.
    assert not _seen_by_all(rig, np.array([[2.2, 2.2, 1.0]])).any()


def test_common_bounds_studio8():
    rig = studio8()
    lo, hi = common_bounds(rig)
    size = hi - lo
    assert lo[2] == 0.0
    assert np.all(size[:2] > 3.0) and np.all(size[:2] < 4.0) and 2.0 < size[2] < 2.6
    # Nothing outside the box is seen by all cameras.
    rng = np.random.default_rng(2)
    pts = rng.uniform([-3, -3, 0], [3, 3, 3], size=(100000, 3))
    outside = np.any((pts < lo) | (pts > hi), axis=1)
    assert not _seen_by_all(rig, pts[outside]).any()


def test_yaml_round_trip(tmp_path):
    rig = studio8(640, 480)
    cams = list(rig)
    cams[2] = Camera(cams[2].name, cams[2].K, (0.1, -0.01, 0.001, 0.002, 0.0001), cams[2].R,
                     cams[2].t, 640, 480)
    rig = Rig(tuple(cams))
    path = tmp_path / "rig.yaml"
    save_rig(rig, path)
    back = load_rig(path)
    assert back.names == rig.names
    for a, b in zip(rig, back):
        for key in ("K", "dist", "R", "t"):
            np.testing.assert_array_equal(getattr(a, key), getattr(b, key))
        assert (a.width, a.height) == (b.width, b.height)


def _write(tmp_path, data):
    p = tmp_path / "rig.yaml"
    p.write_text(data if isinstance(data, str) else yaml.safe_dump(data))
    return p


def _good(tmp_path):
    save_rig(studio8(64, 48), tmp_path / "rig.yaml")
    return yaml.safe_load((tmp_path / "rig.yaml").read_text())


def test_malformed_yaml(tmp_path):
    p = _write(tmp_path, "cameras: [\n  {name: a, K: [1, 2\n")
    with pytest.raises(ValueError, match=r"rig\.yaml: malformed YAML"):
        load_rig(p)
    p = _write(tmp_path, "- just\n- a list\n")
    with pytest.raises(ValueError, match=r"rig\.yaml: expected a mapping"):
        load_rig(p)
    p = _write(tmp_path, "!!python/object:os.system ls\n")
    with pytest.raises(ValueError, match=r"rig\.yaml: malformed YAML"):
        load_rig(p)


@pytest.mark.parametrize("mutate, pattern", [
    (lambda d: d.pop("cameras"), r"rig\.yaml: missing key 'cameras'"),
    (lambda d: d["cameras"][3].pop("K"), r"rig\.yaml: cameras\[3\]: missing key 'K'"),
    (lambda d: d["cameras"][1].pop("name"), r"cameras\[1\]: missing key 'name'"),
    (lambda d: d["cameras"][3]["R"].__setitem__(0, [1.0, 0.01, 0.0]),
     r"rig\.yaml: cameras\[3\]\.R: not orthonormal"),
    (lambda d: d["cameras"][2]["t"].__setitem__(1, float("nan")), r"cameras\[2\]\.t: .*NaN"),
    (lambda d: d["cameras"][2]["K"][0].__setitem__(0, float("inf")), r"cameras\[2\]\.K: .*infinity"),
    (lambda d: d["cameras"][0].__setitem__("t", [1.0, 2.0]), r"cameras\[0\]\.t: expected shape \(3,\)"),
    (lambda d: d["cameras"][0].__setitem__("dist", [0.0] * 4), r"cameras\[0\]\.dist: expected shape"),
    (lambda d: d["cameras"][0].__setitem__("K", "nope"), r"cameras\[0\]\.K: expected"),
    (lambda d: d["cameras"][5].__setitem__("name", "cam1"), r"cameras\[5\]\.name: duplicate name 'cam1'"),
    (lambda d: d["cameras"][4].__setitem__("width", 0), r"cameras\[4\]\.width: expected a positive"),
    (lambda d: d["cameras"][4].__setitem__("height", 2.5), r"cameras\[4\]\.height: expected a positive"),
    (lambda d: d["cameras"][6]["R"].__setitem__(2, [0.0, 0.0, 0.0]), r"cameras\[6\]\.R: not orthonormal"),
])
def test_invalid_rig_files(tmp_path, mutate, pattern):
    data = _good(tmp_path)
    mutate(data)
    p = _write(tmp_path, data)
    with pytest.raises(ValueError, match=pattern):
        load_rig(p)


def test_reflection_is_not_a_rotation(tmp_path):
    data = _good(tmp_path)
    data["cameras"][0]["R"] = (-np.array(data["cameras"][0]["R"])).tolist()
    with pytest.raises(ValueError, match=r"cameras\[0\]\.R: not orthonormal with det \+1"):
        load_rig(_write(tmp_path, data))


def test_missing_dist_defaults_to_zero(tmp_path):
    data = _good(tmp_path)
    del data["cameras"][0]["dist"]
    rig = load_rig(_write(tmp_path, data))
    assert not rig[0].has_distortion and math.isclose(rig[0].K[0, 0], data["cameras"][0]["K"][0][0])
