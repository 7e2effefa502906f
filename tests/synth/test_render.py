"""Rendering agrees with volcap's camera model (issue 3, "Rendering and ground truth").

Oracles: volcap's ``Camera.project`` / ``Camera.rays`` (the capture side's model),
a brute-force numpy rasteriser of the projected triangles (pixel centres at
integer coordinates), volcap's own carving and background subtraction.
"""

from __future__ import annotations

import numpy as np
import pytest

from synth.body import load_body
from synth.render import Renderer, intrinsics_for, opencv_to_opengl_pose
from synth.skinning import pose_body
from volcap.hull.cameras import Camera, Rig, studio8

# A pose away from rest so that limbs cross the silhouette of the trunk in some views.
POSE = {"LeftArm": (0.0, 0.0, 0.9), "RightForeArm": (0.0, 0.0, -1.2), "LeftUpLeg": (0.5, 0.0, 0.0),
        "RightLeg": (0.7, 0.0, 0.0), "Head": (0.3, 0.0, 0.2)}


@pytest.fixture(scope="module")
def rig():
    return studio8()


@pytest.fixture(scope="module")
def renderer(rig):
    r = Renderer(rig, images=True)
    yield r
    r.close()


@pytest.fixture(scope="module")
def posed():
    return pose_body(load_body(), POSE)


@pytest.fixture(scope="module")
def posed_masks(renderer, posed):
    return renderer.masks(posed.vertices, posed.faces)


def rasterize(uv, faces, shape):
    """Pixels ``[r, c]`` whose centre ``(u=c, v=r)`` lies in a projected triangle (edges included)."""
    h, w = shape
    out = np.zeros(shape, bool)
    tri = uv[np.asarray(faces)]
    lo = np.floor(tri.min(1)).astype(np.int64)
    size = (np.ceil(tri.max(1)).astype(np.int64) - lo).max(1) + 1
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    area = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    edges = [(a, b), (b, c), (c, a)]
    prev = 0
    for box in (2, 4, 8, 16, 32, 64, 128, 256, 1024):
        sel = np.flatnonzero((size > prev) & (size <= box) & (area != 0))
        prev = box
        off = np.stack(np.meshgrid(np.arange(box), np.arange(box)), -1).reshape(-1, 2)
        for chunk in np.array_split(sel, max(1, len(sel) * box * box // 2_000_000 + 1)):
            if len(chunk) == 0:
                continue
            p = lo[chunk, None, :] + off[None]
            e = [(q1[chunk, None, 0] - q0[chunk, None, 0]) * (p[..., 1] - q0[chunk, None, 1])
                 - (q1[chunk, None, 1] - q0[chunk, None, 1]) * (p[..., 0] - q0[chunk, None, 0])
                 for q0, q1 in edges]
            inside = ((e[0] >= 0) & (e[1] >= 0) & (e[2] >= 0)) | ((e[0] <= 0) & (e[1] <= 0) & (e[2] <= 0))
            pu, pv = p[..., 0][inside], p[..., 1][inside]
            ok = (pu >= 0) & (pu < w) & (pv >= 0) & (pv < h)
            out[pv[ok], pu[ok]] = True
    return out


def iou(a, b):
    return np.count_nonzero(a & b) / max(np.count_nonzero(a | b), 1)


# ---------------------------------------------------------------------- conventions
def test_opencv_to_opengl_pose_maps_camera_axes():
    rng = np.random.default_rng(3)
    from scipy.spatial.transform import Rotation
    R = Rotation.random(random_state=4).as_matrix()
    t = rng.normal(size=3)
    pose = opencv_to_opengl_pose(R, t)
    X = rng.normal(size=(20, 3))
    x_cv = X @ R.T + t
    x_gl = (np.linalg.inv(pose) @ np.c_[X, np.ones(len(X))].T).T[:, :3]
    # OpenGL camera: same x, y up instead of down, looking down -z instead of +z
    np.testing.assert_allclose(x_gl, x_cv * [1, -1, -1], atol=1e-12)
    np.testing.assert_allclose(pose[:3, 3], -R.T @ t, atol=1e-12)
    assert np.isclose(np.linalg.det(pose[:3, :3]), 1.0)


def test_intrinsics_shift_principal_point_by_half_pixel(rig):
    cam = rig[0]
    fx, fy, cx, cy = intrinsics_for(cam)
    assert (fx, fy) == (cam.K[0, 0], cam.K[1, 1])
    assert (cx, cy) == (cam.K[0, 2] + 0.5, cam.K[1, 2] + 0.5)


def test_distortion_and_skew_are_rejected(rig):
    c = rig[0]
    distorted = Camera(c.name, c.K, [0.1, 0, 0, 0, 0], c.R, c.t, c.width, c.height)
    with pytest.raises(ValueError, match="distortion"):
        intrinsics_for(distorted)
    K = c.K.copy()
    K[0, 1] = 1.0
    with pytest.raises(ValueError, match="skew"):
        intrinsics_for(Camera(c.name, K, c.dist, c.R, c.t, c.width, c.height))


def test_rendered_pixel_samples_the_ray_of_camera_project(renderer, rig):
    """Pixel [r, c] of a tilted plane has exactly the depth of the point projecting to (u=c, v=r)."""
    cam = rig[2]
    p0 = np.array([0.0, 0.0, 1.0])
    # facing the camera but tilted ~35 deg, so depth changes across every pixel
    n = (cam.center - p0) / np.linalg.norm(cam.center - p0) + np.array([0.7, 0.0, 0.0])
    n /= np.linalg.norm(n)
    e1 = np.cross(n, [0, 0, 1.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(n, e1)
    quad = p0 + 0.4 * np.array([-e1 - e2, e1 - e2, e1 + e2, -e1 + e2])
    depth = renderer.depths(quad, np.array([[0, 1, 2], [0, 2, 3]]))[2]
    rows, cols = np.nonzero(depth > 0)
    assert len(rows) > 10_000
    pick = np.random.default_rng(0).choice(len(rows), 500, replace=False)

    def depth_of(uv):
        o, d = cam.rays(uv)
        s = ((p0 - o) @ n) / (d @ n)
        X = o + s[:, None] * d
        np.testing.assert_allclose(cam.project(X), uv, atol=1e-6)
        return cam.depth(X)

    uv = np.c_[cols[pick], rows[pick]].astype(float)
    err = np.abs(depth[rows[pick], cols[pick]] - depth_of(uv))
    assert err.max() < 2e-4  # 24-bit depth buffer at ~3 m: ~10 um steps
    # the test can fail: the OpenGL half-pixel convention would be off by millimetres
    err_gl = np.abs(depth[rows[pick], cols[pick]] - depth_of(uv + 0.5))
    assert np.median(err_gl) > 1e-3


# ---------------------------------------------------------------------- masks
def test_masks_match_rasterised_projection(rig, posed, posed_masks):
    for cam, mask in zip(rig, posed_masks):
        assert mask.shape == (cam.height, cam.width) and mask.dtype == bool
        ref = rasterize(cam.project(posed.vertices), posed.faces, (cam.height, cam.width))
        assert ref.sum() > 5000
        assert iou(mask, ref) >= 0.98, cam.name
        # in practice nearly pixel-exact: only ties on triangle edges differ
        assert np.count_nonzero(mask ^ ref) <= 0.002 * ref.sum(), cam.name


def test_renderer_is_reused_across_bodies(renderer, posed, posed_masks):
    rest = load_body()
    m_rest = renderer.masks(rest.vertices, rest.faces)
    assert any(np.count_nonzero(a ^ b) > 500 for a, b in zip(m_rest, posed_masks))
    again = renderer.masks(posed.vertices, posed.faces)
    assert all(np.array_equal(a, b) for a, b in zip(again, posed_masks))
    # in-place edits of the same array are noticed (no stale upload)
    v = posed.vertices.copy()
    first = renderer.masks(v, posed.faces)
    v[:, 0] += 0.3
    moved = renderer.masks(v, posed.faces)
    assert not np.array_equal(first[0], moved[0])


def test_renewed_context_renders_the_same_pixels(rig, posed, posed_masks, monkeypatch):
    # The context is replaced every RENEW_AFTER_RENDERS views (OSMesa keeps memory);
    # masks and colour images across a renewal equal those of an unrenewed renderer.
    import synth.render as render_mod

    with Renderer(rig, images=True) as plain:
        ref_images = plain.images(posed.vertices, posed.faces)
    monkeypatch.setattr(render_mod, "RENEW_AFTER_RENDERS", 3)
    with Renderer(rig, images=True) as r:
        for _ in range(2):
            masks = r.masks(posed.vertices, posed.faces)
            assert all(np.array_equal(a, b) for a, b in zip(masks, posed_masks))
            images = r.images(posed.vertices, posed.faces)
            assert all(np.array_equal(a, b) for a, b in zip(images, ref_images))
        first = r._renderer
        r.masks(posed.vertices, posed.faces)
        assert r._renderer is not first  # it was renewed


def test_colour_images_and_background_plates(renderer, posed, posed_masks):
    images = renderer.images(posed.vertices, posed.faces)
    plates = renderer.backgrounds()
    from scipy.ndimage import binary_dilation
    for img, plate, mask in zip(images, plates, posed_masks):
        assert img.dtype == np.uint8 and img.shape == mask.shape + (3,)
        far = ~binary_dilation(mask, iterations=2)
        # the person casts no shadow: away from it, image == plate
        assert np.array_equal(img[far], plate[far])
        # blue studio, skin-coloured person
        bg = plate.reshape(-1, 3).astype(int)
        assert np.mean(bg[:, 2] > bg[:, 0]) > 0.99
        inner = mask & ~binary_dilation(~mask, iterations=2)
        skin = img[inner].astype(int)
        assert np.mean(skin[:, 0] > skin[:, 2]) > 0.95


def test_background_subtraction_recovers_masks(renderer, posed, posed_masks):
    from volcap.hull import silhouettes
    images = renderer.images(posed.vertices, posed.faces)
    plates = renderer.backgrounds()
    for img, plate, mask in zip(images, plates, posed_masks):
        got = silhouettes.subtract_background(img, plate)
        assert iou(got, mask) >= 0.98


def test_carved_hull_contains_ground_truth(rig, posed, posed_masks):
    from volcap.hull import carving
    from synth.groundtruth import voxelize
    gt, _ = voxelize(posed.vertices, posed.faces, posed.vertex_part, pitch=0.02)
    hull = carving.carve(rig, posed_masks, pitch=0.02)
    centres = gt.occupied_centers()
    idx = hull.world_to_index(centres)
    inside = np.all((idx >= 0) & (idx < hull.shape), axis=1)
    hit = np.zeros(len(centres), bool)
    hit[inside] = hull.occupancy[tuple(idx[inside].T)]
    assert hit.mean() >= 0.99
    # and the lattices agree (both on multiples of the pitch), so the check is voxel-exact
    assert np.allclose(np.round(hull.origin / 0.02) * 0.02, hull.origin, atol=1e-9)


def test_custom_rig_of_one_camera():
    cam = Camera.look_at("solo", (0.0, -3.0, 1.0), (0.0, 0.0, 0.9), fx=500.0, width=320, height=240)
    body = load_body()
    with Renderer(Rig((cam,))) as r:
        (mask,) = r.masks(body.vertices, body.faces)
    ref = rasterize(cam.project(body.vertices), body.faces, (240, 320))
    assert iou(mask, ref) >= 0.98
    with pytest.raises(RuntimeError, match="closed"):
        r.masks(body.vertices, body.faces)
