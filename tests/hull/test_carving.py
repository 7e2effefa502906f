"""Visual-hull carving against analytic ground truth, a brute-force reference and open3d."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from volcap.hull.cameras import Camera, Rig, common_bounds, open3d_camera, studio8
from volcap.hull.carving import Carver, brute_force_carve, carve, grid_for_bounds
from tests.fixtures.solids import Ball, Box, Capsule, Union, stick_figure, to_volume
from tests.fixtures.masks import render_shape_mask

PITCH = 0.02


@pytest.fixture(scope="module")
def rig():
    return studio8(320, 240)


def masks_of(rig, shape):
    return [render_shape_mask(c, shape) for c in rig]


def box_around(shape, margin=0.1):
    lo, hi = shape.bounds()
    return lo - margin, hi + margin


SHAPES = {
    "ball": Ball((0.1, -0.05, 1.0), 0.25),
    "box": Box((-0.3, -0.2, 0.2), (0.25, 0.3, 0.9)),
    "capsule": Capsule((-0.4, 0.1, 0.5), (0.3, -0.2, 1.4), 0.12),
}


@pytest.fixture(scope="module")
def figure_case(rig):
    fig = stick_figure()
    return fig, masks_of(rig, fig)


@pytest.mark.parametrize("name", sorted(SHAPES))
def test_equals_brute_force_on_analytic_shapes(rig, name):
    shape = SHAPES[name]
    masks = masks_of(rig, shape)
    bounds = box_around(shape)
    fast = carve(rig, masks, pitch=PITCH, bounds=bounds)
    ref = brute_force_carve(rig, masks, PITCH, bounds)
    assert fast.n_voxels > 100
    assert fast.equals(ref)
    cropped = carve(rig, masks, pitch=PITCH, bounds=bounds, crop=True)
    assert_same_voxels(cropped, fast)
    assert np.prod(cropped.shape) <= np.prod(fast.shape)


def test_figure_full_common_volume_equals_brute_force(rig, figure_case):
    _, masks = figure_case
    fast = carve(rig, masks, pitch=0.03)  # default bounds: the rig's common volume
    ref = brute_force_carve(rig, masks, 0.03)
    assert fast.equals(ref)
    cropped = carve(rig, masks, pitch=0.03, crop=True)
    assert_same_voxels(cropped, fast)
    assert np.prod(cropped.shape) < 0.1 * np.prod(fast.shape)  # a box around the person
    lo, hi = common_bounds(rig)
    last = fast.index_to_world(np.array(fast.shape) - 1)
    assert np.all(fast.origin >= lo - 1e-9) and np.all(last <= hi + 1e-9)


def test_hull_contains_the_shape(rig, figure_case):
    fig, masks = figure_case
    hull = carve(rig, masks, pitch=PITCH)
    gt = to_volume(fig, PITCH)
    # Both grids lie on multiples of the pitch: compare voxel for voxel.
    idx = gt.world_to_index(gt.occupied_centers())
    hidx = np.rint((gt.occupied_centers() - hull.origin) / PITCH).astype(int)
    inside = hull.occupancy[tuple(hidx.T)]
    depth = -fig.sdf(gt.occupied_centers())
    # Pixel-centre sampling can miss voxels right at the skin (as measured on the
    # MakeHuman body), never one deeper than a pixel footprint (1.6 cm here: 4 m / 246 px).
    footprint = 4.0 / rig[0].K[0, 0]
    assert inside[depth > footprint].all()
    assert inside.mean() > 0.94
    assert len(idx) == gt.n_voxels
    # The hull is bigger than the shape, but not absurdly (phantom volume).
    assert gt.n_voxels < hull.n_voxels < 1.6 * gt.n_voxels


def test_work_follows_the_occupied_region(rig, figure_case):
    # Deterministic stand-in for "only the occupied region costs time": the
    # number of per-voxel projections is a small multiple of the hull, and a
    # tiny fraction of grid x cameras.
    _, masks = figure_case
    carver = Carver(rig, PITCH)
    hull = carver.carve(masks)
    st_ = carver.last_stats
    assert st_["voxels"] == np.prod(carver.shape) > 3_000_000
    assert st_["voxels_projected"] < 40 * hull.n_voxels
    assert st_["voxels_projected"] < 0.02 * st_["voxels"] * len(rig)
    assert st_["blocks_alive"] < 0.05 * st_["blocks"]


def test_hull_tightens_as_cameras_are_added(rig, figure_case):
    fig, masks = figure_case
    bounds = box_around(fig, 0.3)
    counts, prev = [], None
    for k in range(1, len(rig) + 1):
        sub = rig.subset(list(range(k)))
        v = carve(sub, masks[:k], pitch=PITCH, bounds=bounds)
        if prev is not None:
            assert not np.any(v.occupancy & ~prev), "adding a camera must only remove voxels"
        prev = v.occupancy
        counts.append(v.n_voxels)
    assert counts[-1] < counts[3] < counts[1] < counts[0]


def test_origin_on_pitch_multiples():
    ilo, shape = grid_for_bounds(((-0.031, 0.0, 0.019), (0.05, 0.1, 0.2)), 0.02)
    assert ilo.tolist() == [-1, 0, 1] and shape == (4, 6, 10)
    with pytest.raises(ValueError, match="bounds: empty"):
        grid_for_bounds(((0, 0, 0.011), (1, 1, 0.019)), 0.02)
    with pytest.raises(ValueError, match="pitch"):
        grid_for_bounds(((0, 0, 0), (1, 1, 1)), -1)
    with pytest.raises(ValueError, match="NaN"):
        grid_for_bounds(((0, 0, np.nan), (1, 1, 1)), 0.02)
    with pytest.raises(ValueError, match="too large|exceeds"):
        grid_for_bounds(((0, 0, 0), (10, 10, 10)), 0.001)


def test_unseen_policy(rig):
    # A box reaching far outside the common field of view: with "carve" nothing
    # outside it survives; with "keep" the cameras that do not see a voxel do not
    # constrain it, so "keep" is a superset and reaches further out.
    shape = Ball((0.0, 0.0, 1.0), 0.3)
    masks = masks_of(rig, shape)
    bounds = ((-2.6, -0.3, 0.0), (2.6, 0.3, 3.2))
    for policy in ("carve", "keep"):
        assert carve(rig, masks, pitch=0.04, bounds=bounds, unseen=policy).equals(
            brute_force_carve(rig, masks, 0.04, bounds, unseen=policy))
    a = carve(rig, masks, pitch=0.04, bounds=bounds, unseen="carve")
    b = carve(rig, masks, pitch=0.04, bounds=bounds, unseen="keep")
    assert not np.any(a.occupancy & ~b.occupancy) and b.n_voxels > a.n_voxels
    full = [np.ones((c.height, c.width), bool) for c in rig]
    every = carve(rig, full, pitch=0.04, bounds=bounds, unseen="carve")
    lo, hi = common_bounds(rig)
    c = every.occupied_centers()
    assert np.all(c >= lo - 1e-9) and np.all(c <= hi + 1e-9)
    assert carve(rig, full, pitch=0.04, bounds=bounds, unseen="keep").occupancy.all()


def test_empty_masks_give_empty_volume(rig):
    empty = [np.zeros((c.height, c.width), bool) for c in rig]
    assert carve(rig, empty, pitch=0.05).n_voxels == 0
    assert carve(rig, empty, pitch=0.05, crop=True).n_voxels == 0


def test_input_errors(rig):
    masks = [np.zeros((c.height, c.width), bool) for c in rig]
    with pytest.raises(ValueError, match="expected 8 masks"):
        carve(rig, masks[:7])
    with pytest.raises(ValueError, match=r"masks\[cam2\]: expected shape \(240, 320\)"):
        carve(rig, masks[:2] + [np.zeros((10, 10), bool)] + masks[3:])
    with pytest.raises(ValueError, match="unseen"):
        carve(rig, masks, unseen="ignore")


def test_uint8_masks_accepted(rig):
    shape = SHAPES["ball"]
    masks = masks_of(rig, shape)
    bounds = box_around(shape)
    a = carve(rig, masks, pitch=PITCH, bounds=bounds)
    b = carve(rig, [m.astype(np.uint8) * 255 for m in masks], pitch=PITCH, bounds=bounds)
    assert a.equals(b)


def test_distorted_and_odd_sized_cameras_equal_brute_force():
    # Widths not divisible by 8 take the byte path of the tile tables; distortion
    # bends footprints; block sizes that do not divide the grid exercise edges.
    cams = []
    for i in range(5):
        a = 2 * np.pi * i / 5
        cams.append(Camera.look_at(f"c{i}", (2 * np.cos(a), 2 * np.sin(a), 2.2), (0, 0, 0.9),
                                   fx=260, width=317 if i % 2 else 320, height=241,
                                   dist=(-0.2 + 0.05 * i, 0.05, 0.002, -0.001, 0.0)))
    rig = Rig(tuple(cams))
    shape = Union((Ball((0, 0, 1.2), 0.2), Capsule((0, 0, 0.3), (0.3, 0.2, 1.0), 0.08)))
    masks = masks_of(rig, shape)
    bounds = ((-0.7, -0.65, 0.05), (0.61, 0.63, 1.55))
    ref = brute_force_carve(rig, masks, PITCH, bounds)
    assert ref.n_voxels > 100
    for block in (1, 3, 8, 16):
        assert Carver(rig, PITCH, bounds, block=block).carve(masks).equals(ref)


def test_symmetric_rig_exact_ties():
    # Cameras on the axes, centred principal points and voxel centres on the
    # optical axes: projections land exactly on pixel edges. The compiled kernel
    # must round them exactly as the numpy reference does.
    cams = [Camera.look_at(f"c{i}", eye, (0, 0, 1), fx=100, width=64, height=48)
            for i, eye in enumerate([(2, 0, 1), (0, 2, 1), (-2, 0, 1), (0, -2, 1)])]
    rig = Rig(tuple(cams))
    rng = np.random.default_rng(5)
    masks = [rng.random((48, 64)) < 0.7 for _ in rig]
    bounds = ((-0.5, -0.5, 0.5), (0.5, 0.5, 1.5))
    assert carve(rig, masks, pitch=0.05, bounds=bounds).equals(
        brute_force_carve(rig, masks, 0.05, bounds))


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2 ** 31), pitch=st.sampled_from([0.03, 0.05, 0.07]),
       unseen=st.sampled_from(["carve", "keep"]), block=st.integers(1, 9))
def test_random_masks_equal_brute_force(seed, pitch, unseen, block):
    rng = np.random.default_rng(seed)
    cams = []
    for i in range(int(rng.integers(1, 5))):
        eye = rng.uniform([-3, -3, 1.5], [3, 3, 3])
        w, h = int(rng.integers(20, 70)), int(rng.integers(20, 60))
        cams.append(Camera.look_at(f"c{i}", eye, rng.uniform(-0.3, 0.3, 3) + (0, 0, 1),
                                   fx=float(rng.uniform(20, 80)), width=w, height=h,
                                   dist=tuple(rng.uniform(-0.05, 0.05, 5))))
    rig = Rig(tuple(cams))
    masks = [_blob_mask(rng, c) for c in rig]
    lo = rng.uniform(-1, 0, 3) + (0, 0, 1)
    bounds = (lo, lo + rng.uniform(0.2, 1.2, 3))
    carver = Carver(rig, pitch, bounds, block=block, hits_after=-1, cache=False)
    footprints_only = Carver(rig, pitch, bounds, block=block, hits_after=10 ** 9, cache=False)
    got = carver.carve(masks, unseen)
    assert carver.last_stats["hit_masks"] and not footprints_only.last_stats.get("hit_masks")
    assert got.equals(brute_force_carve(rig, masks, pitch, bounds, unseen))
    assert got.equals(footprints_only.carve(masks, unseen))
    cropped = carver.carve(masks, unseen, crop=True)
    assert_same_voxels(cropped, got)
    # the crop box is the footprint test's, with or without the hit masks
    assert cropped.equals(footprints_only.carve(masks, unseen, crop=True))


def _random_rig_and_masks(rng, n_frames):
    """A random distorted rig (some widths divisible by 8, some not) and masks per frame."""
    cams = []
    for i in range(int(rng.integers(1, 6))):
        eye = rng.uniform([-3, -3, 1.5], [3, 3, 3])
        w = int(8 * rng.integers(3, 9)) if rng.random() < 0.5 else int(rng.integers(20, 70))
        h = int(rng.integers(20, 60))
        cams.append(Camera.look_at(f"c{i}", eye, rng.uniform(-0.3, 0.3, 3) + (0, 0, 1),
                                   fx=float(rng.uniform(20, 80)), width=w, height=h,
                                   dist=tuple(rng.uniform(-0.05, 0.05, 5))))
    rig = Rig(tuple(cams))
    return rig, [[_blob_mask(rng, c) for c in rig] for _ in range(n_frames)]


def _blob_mask(rng, cam):
    """Blobby mask: random rectangles, so whole tiles are empty, mixed and full, and
    speckle (isolated pixels in and out)."""
    m = np.zeros((cam.height, cam.width), bool)
    for _ in range(int(rng.integers(0, 4))):
        r0, c0 = rng.integers(0, cam.height), rng.integers(0, cam.width)
        m[r0:r0 + rng.integers(1, 30), c0:c0 + rng.integers(1, 40)] = True
    m ^= rng.random(m.shape) < 0.01
    return m


def _brute_force_min_views(rig, masks, pitch, bounds, min_views):
    """Per-voxel numpy reference of ``Carver.carve(masks, min_views=m)``."""
    ilo, shape = grid_for_bounds(bounds, pitch)
    pts = (ilo + np.indices(shape).reshape(3, -1).T) * pitch
    seen = np.zeros(len(pts), int)
    inside_all = np.ones(len(pts), bool)
    for cam, m in zip(rig, masks):
        r, c, s = cam.pixel_index(pts)
        seen += s
        inside_all &= ~s | m[np.clip(r, 0, m.shape[0] - 1), np.clip(c, 0, m.shape[1] - 1)]
    return ((seen >= min_views) & inside_all).reshape(shape)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2 ** 31), pitch=st.sampled_from([0.03, 0.05]),
       block=st.sampled_from([2, 4, 8]), hits_after=st.sampled_from([-1, 10 ** 9]))
def test_frame_after_frame_equals_brute_force(seed, pitch, block, hits_after):
    # One carver over a sequence: later frames look up the pixels that earlier frames
    # projected (and project the centres no frame has tested yet), with every policy.
    rng = np.random.default_rng(seed)
    rig, frames = _random_rig_and_masks(rng, 3)
    lo = rng.uniform(-1, 0, 3) + (0, 0, 1)
    bounds = (lo, lo + rng.uniform(0.2, 1.2, 3))
    carver = Carver(rig, pitch, bounds, block=block, hits_after=hits_after, cache=False)
    for masks in frames:
        for unseen in ("carve", "keep"):
            got = carver.carve(masks, unseen)
            assert got.equals(brute_force_carve(rig, masks, pitch, bounds, unseen))
            assert_same_voxels(carver.carve(masks, unseen, crop=True), got)
        m = int(rng.integers(1, len(rig) + 1))
        got = carver.carve(masks, min_views=m)
        assert np.array_equal(got.occupancy, _brute_force_min_views(rig, masks, pitch, bounds, m))


def test_a_copied_carver_carves_the_same(rig, figure_case):
    import pickle
    _, masks = figure_case
    carver = Carver(rig, PITCH, cache=False)
    hull = carver.carve(masks)  # fills the pixel table; the copy starts without it
    copy = pickle.loads(pickle.dumps(carver))
    assert copy._pixels.used == 0 < carver._pixels.used
    assert copy.carve(masks).equals(hull) and copy.carve(masks, min_views=6).equals(
        carver.carve(masks, min_views=6))


def speckled(masks, fraction, seed=0):
    """``masks`` with ``fraction`` of their pixels flipped (segmentation speckle)."""
    rng = np.random.default_rng(seed)
    return [m ^ (rng.random(m.shape) < fraction) for m in masks]


@pytest.mark.parametrize("unseen", ["carve", "keep"])
def test_hit_masks_cull_speckle_with_the_same_hull(rig, figure_case, unseen):
    # Speckle puts a foreground pixel into nearly every block's footprint; the hit
    # masks must cull those blocks and carve exactly what the footprints alone carve.
    fig, masks = figure_case
    noisy = speckled(masks, 0.002)
    bounds = common_bounds(rig)
    plain = Carver(rig, PITCH, bounds, hits_after=10 ** 9, cache=False)
    hits = Carver(rig, PITCH, bounds, hits_after=-1, cache=False)
    ref = plain.carve(noisy, unseen)
    got = hits.carve(noisy, unseen)
    assert got.equals(ref) and got.n_voxels > 0
    assert hits.last_stats["hit_masks"] and not plain.last_stats["hit_masks"]
    assert hits.last_stats["blocks_alive"] < 0.5 * plain.last_stats["blocks_alive"]
    assert hits.last_stats["voxels_projected"] < 0.5 * plain.last_stats["voxels_projected"]
    assert hits.carve(noisy, unseen, crop=True).equals(plain.carve(noisy, unseen, crop=True))
    for m in (1, 6, 8):
        assert hits.carve(noisy, min_views=m).equals(plain.carve(noisy, min_views=m))
        assert hits.carve(masks, min_views=m).equals(plain.carve(masks, min_views=m))
    assert hits.carve(masks, unseen).equals(plain.carve(masks, unseen))


def test_hit_masks_only_when_many_blocks_survive(rig, figure_case):
    fig, masks = figure_case
    noisy = speckled(masks, 0.002)
    c = Carver(rig, PITCH, cache=False)
    clean_hull = c.carve(masks)
    alive = c.last_stats["blocks_alive"]
    assert not c.last_stats["hit_masks"] and c._hit_tables is None  # never loaded
    c.hits_after = alive - 1
    assert c.carve(masks).equals(clean_hull) and c.last_stats["hit_masks"]
    c.hits_after = 10 ** 9  # once loaded, they stay in use
    assert c.carve(masks).equals(clean_hull) and c.last_stats["hit_masks"]
    never = Carver(rig, PITCH, hits_after=10 ** 9, cache=False)
    assert never.carve(noisy).equals(c.carve(noisy)) and not never.last_stats["hit_masks"]


def assert_same_voxels(cropped, full):
    """``cropped`` lies on ``full``'s lattice, inside its grid, with the same voxels."""
    off = np.rint((cropped.origin - full.origin) / full.pitch).astype(int)
    np.testing.assert_allclose(cropped.origin, full.origin + off * full.pitch, atol=1e-12)
    assert np.all(off >= 0) and np.all(off + cropped.shape <= full.shape)
    assert cropped.n_voxels == full.n_voxels
    box = full.occupancy[tuple(slice(o, o + n) for o, n in zip(off, cropped.shape))]
    assert np.array_equal(box, cropped.occupancy)


# ------------------------------------------------------------------ open3d
def open3d_carve(rig, masks, bounds, pitch):
    """open3d's carve_silhouette on the same lattice (its origin = grid minimum corner)."""
    import open3d as o3d

    ilo, shape = grid_for_bounds(bounds, pitch)
    vg = o3d.geometry.VoxelGrid.create_dense(ilo * pitch - pitch / 2, np.array([1.0, 0.0, 0.0]), pitch,
                                             shape[0] * pitch, shape[1] * pitch, shape[2] * pitch)
    for cam, m in zip(rig, masks):
        p = open3d_camera(cam)
        # open3d silently removes every voxel for uint8/uint16 images: it needs float32.
        vg.carve_silhouette(o3d.geometry.Image(m.astype(np.float32)), p,
                            keep_voxels_outside_image=False)
    occ = np.zeros(shape, bool)
    idx = np.array([v.grid_index for v in vg.get_voxels()], dtype=np.int64).reshape(-1, 3)
    occ[tuple(idx.T)] = True
    return occ, vg


def test_consistent_with_open3d(rig, figure_case):
    fig, masks = figure_case
    bounds = box_around(fig, 0.2)
    ours = carve(rig, masks, pitch=PITCH, bounds=bounds)
    theirs, vg = open3d_carve(rig, masks, bounds, PITCH)
    # Same lattice: open3d's voxel (0,0,0) centre is our origin.
    v = vg.get_voxels()[0]
    np.testing.assert_allclose(vg.get_voxel_center_coordinate(v.grid_index),
                               ours.index_to_world(v.grid_index), atol=1e-6)
    both = np.count_nonzero(ours.occupancy & theirs)
    assert both >= 0.995 * ours.n_voxels
    # open3d is the looser hull (it keeps a voxel when any part of it projects inside).
    assert theirs.sum() > ours.n_voxels


def test_min_views_keeps_limbs_outside_some_views_and_equals_brute_force():
    """min_views=m: kept iff >= m cameras see the centre and all of those see it inside."""
    from volcap.hull.cameras import studio8
    from volcap.hull.carving import Carver
    from tests.fixtures.solids import Ball, Union
    from tests.fixtures.masks import render_shape_mask

    rig = studio8(width=256, height=192)
    # a ball near the edge of the common field of view: some cameras do not see all of it
    shape = Union((Ball((1.55, 0.0, 0.9), 0.12), Ball((0.0, 0.0, 1.0), 0.15)))
    masks = [render_shape_mask(cam, shape) for cam in rig]
    bounds = (np.array([-0.3, -0.3, 0.7]), np.array([1.9, 0.3, 1.2]))
    carver = Carver(rig, pitch=0.04, bounds=bounds)
    strict = carver.carve(masks)
    loose = carver.carve(masks, min_views=6)
    # brute force on the same lattice
    assert np.array_equal(loose.occupancy, _brute_force_min_views(rig, masks, 0.04, bounds, 6))
    # the strict hull is a subset, and the edge ball survives only in the loose one
    assert np.all(loose.occupancy[strict.occupancy])
    edge = loose.world_to_index(np.array([[1.55, 0.0, 0.9]]))[0]
    assert loose.occupancy[tuple(edge)]
    assert strict.n_voxels < loose.n_voxels  # the edge ball is cut where some views miss it
    with pytest.raises(ValueError, match="min_views"):
        carver.carve(masks, min_views=9)


def _view_counts_reference(carver):
    """Cameras seeing each grid centre, one numpy projection per camera and z-slice."""
    nx, ny, nz = carver.shape
    count = np.zeros(carver.shape, np.uint8)
    ii, jj = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
    for k in range(nz):
        ijk = np.stack([ii.ravel(), jj.ravel(), np.full(ii.size, k)], axis=1)
        pts = (carver.ilo + ijk) * carver.pitch
        for cam in carver.rig:
            count[:, :, k] += cam.pixel_index(pts)[2].reshape(nx, ny).astype(np.uint8)
    return count


@pytest.mark.parametrize("pitch", [0.02, 0.05])
def test_seen_by_equals_per_camera_projection_of_every_centre(pitch):
    # The studio (some cameras do not see the whole common box) and a distorted,
    # odd-sized rig whose views cut the box differently.
    distorted = Rig(tuple(
        Camera.look_at(f"c{i}", (2 * np.cos(a), 2 * np.sin(a), 2.2), (0, 0, 0.9), fx=160,
                       width=161, height=119, dist=(-0.2 + 0.05 * i, 0.05, 0.002, -0.001, 0.0))
        for i, a in enumerate(np.linspace(0, 2 * np.pi, 5, endpoint=False))))
    for rig in (studio8(), distorted):
        carver = Carver(rig, pitch=pitch)
        ref = _view_counts_reference(carver)
        assert len(np.unique(ref)) > 2  # the test sees partial coverage, not all-or-nothing
        for m in (1, 3, len(rig)):
            ok, blocks = carver.seen_by(m)
            np.testing.assert_array_equal(ok, ref >= m)
            assert blocks.sum() <= carver.n_blocks and blocks.any()
