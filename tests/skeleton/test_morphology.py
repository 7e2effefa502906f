"""Volume cleanup (paper section 2.2): tunnels closed, limbs kept, components preserved."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy import ndimage as ndi
from skimage.measure import euler_number

from tests.fixtures.solids import stick_figure, to_volume
from volcap.skeleton.morphology import (cleanup, closing, count_components, keep_largest_component, opening,
                               structure)
from volcap.volume import Volume


def vol(occ, pitch=0.02, origin=(0.0, 0.0, 0.0)):
    return Volume(np.asarray(occ, bool), np.asarray(origin, float), pitch)


def betti(occ):
    """(components, tunnels, cavities) with 26-connected object, 6-connected background."""
    occ = np.pad(np.asarray(occ, bool), 1)
    b0 = count_components(occ)
    lab, n = ndi.label(~occ)  # 6-connected background; the outside is label 1 (padded corner)
    b2 = n - 1
    chi = euler_number(occ, connectivity=3)
    return b0, b0 + b2 - chi, b2


def world_occ(v: Volume):
    """Set of occupied voxel lattice indices (independent of the grid's extent)."""
    idx = np.rint(v.occupied_centers() / v.pitch).astype(np.int64)
    return set(map(tuple, idx))


def block_with_tunnel():
    occ = np.zeros((12, 12, 12), bool)
    occ[2:10, 2:10, 2:10] = True
    occ[5, 5, :] = False  # a 1-voxel tunnel straight through
    return occ


def test_betti_helper():
    assert betti(block_with_tunnel()) == (1, 1, 0)
    hollow = np.zeros((7, 7, 7), bool)
    hollow[1:6, 1:6, 1:6] = True
    hollow[3, 3, 3] = False
    assert betti(hollow) == (1, 0, 1)


def test_closing_removes_one_voxel_tunnel():
    v = vol(block_with_tunnel())
    assert betti(closing(v).occupancy) == (1, 0, 0)
    out = cleanup(v)
    assert betti(out.occupancy) == (1, 0, 0)
    assert out.n_voxels == 8 ** 3


def test_closing_matches_scipy_and_does_not_clip_at_border():
    rng = np.random.default_rng(0)
    occ = ndi.binary_dilation(rng.random((10, 9, 8)) < 0.05)  # touches the array border
    v = vol(occ, origin=(0.1, 0.2, 0.3))
    for r in (1, 2):
        for conn in (6, 26):
            got = closing(v, r, conn)
            ref = ndi.binary_closing(np.pad(occ, 2 * r + 2), structure(conn), iterations=r)
            ref_v = vol(ref, origin=v.origin - (2 * r + 2) * v.pitch)
            assert world_occ(got) == world_occ(ref_v)
            assert world_occ(v) <= world_occ(got)
            got = opening(v, r, conn)
            ref = ndi.binary_opening(np.pad(occ, 2 * r + 2), structure(conn), iterations=r)
            assert world_occ(got) == world_occ(vol(ref, origin=v.origin - (2 * r + 2) * v.pitch))


def test_keep_largest_component():
    occ = np.zeros((10, 10, 10), bool)
    occ[1:4, 1:4, 1:4] = True
    occ[6:9, 6:9, 6:8] = True
    occ[0, 9, 0] = True
    out = keep_largest_component(vol(occ))
    assert out.n_voxels == 27 and out.occupancy[1:4, 1:4, 1:4].all()
    # Diagonal (26-)neighbours belong to one component.
    diag = np.zeros((3, 3, 3), bool)
    diag[0, 0, 0] = diag[1, 1, 1] = diag[2, 2, 2] = True
    assert keep_largest_component(vol(diag)).n_voxels == 3


def bar_on_block(thickness: int, length: int = 12):
    occ = np.zeros((14, 14, 14 + length), bool)
    occ[2:12, 2:12, 2:12] = True
    occ[6:6 + thickness, 6:6 + thickness, 12:12 + length] = True
    return occ


@pytest.mark.parametrize("thickness", [1, 2])
def test_thin_bar_survives_auto(thickness):
    occ = bar_on_block(thickness)
    out = cleanup(vol(occ))
    assert world_occ(vol(occ)) <= world_occ(out), "auto cleanup deleted part of a thin limb"
    # Alone, too: the auto opening would delete it entirely, so it is skipped.
    bar = np.zeros((6, 6, 20), bool)
    bar[2:2 + thickness, 2:2 + thickness, 2:18] = True
    out = cleanup(vol(bar))
    assert world_occ(out) == world_occ(vol(bar))


def test_plain_opening_destroys_thin_bar_but_auto_does_not():
    occ = bar_on_block(2)
    plain = cleanup(vol(occ), opening=True)
    assert len(world_occ(vol(occ)) - world_occ(plain)) >= 2 * 2 * 12  # the whole bar
    assert count_components(plain) == 1


@pytest.mark.parametrize("pitch", [0.01, 0.02])
def test_auto_removes_fine_protrusions_keeps_stubs(pitch):
    occ = np.zeros((20, 20, 28), bool)
    occ[4:16, 4:16, 4:16] = True
    occ[10, 10, 16:19] = True  # a 1-voxel spike 3 voxels long: its tip is a fine protrusion
    occ[5:7, 5:7, 16:22] = True  # a 2x2x6 stub: 24 voxels, more than 20 cm^3 at 1 and 2 cm
    v = vol(occ, pitch)
    out = world_occ(cleanup(v))
    assert (10, 10, 17) not in out and (10, 10, 18) not in out
    # Nothing but the spike's tip is lost (the stub, the cube's edges: larger pieces).
    assert world_occ(v) - out == {(10, 10, 17), (10, 10, 18)}


def test_cleanup_of_stick_figure_keeps_hands_and_feet():
    fig = stick_figure()
    v = to_volume(fig, 0.02)
    out = cleanup(v)
    assert count_components(out) == 1
    lost = world_occ(v) - world_occ(out)
    assert len(lost) <= 0.01 * v.n_voxels
    # Lowest hand voxel and the soles are still there.
    assert min(z for _, _, z in world_occ(out)) == min(z for _, _, z in world_occ(v))
    gained = world_occ(out) - world_occ(v)
    assert len(gained) <= 0.05 * v.n_voxels


def test_cleanup_crop_has_the_same_voxels():
    fig = stick_figure()
    v = to_volume(fig, 0.02, margin_m=0.3)
    full, cropped = cleanup(v), cleanup(v, crop=True)
    assert full.shape == v.shape and np.prod(cropped.shape) < np.prod(v.shape)
    assert world_occ(full) == world_occ(cropped)
    np.testing.assert_allclose(np.rint(cropped.origin / 0.02) * 0.02, cropped.origin, atol=1e-12)


def test_cleanup_keep_largest_drops_specks():
    occ = np.zeros((16, 16, 16), bool)
    occ[2:10, 2:10, 2:10] = True
    occ[13, 13, 13] = True
    assert cleanup(vol(occ)).n_voxels == 8 ** 3
    assert count_components(cleanup(vol(occ), keep_largest=False)) == 2


def test_closing_that_would_merge_components_is_done_per_component():
    # Two blocks one voxel apart: a global closing bridges them; cleanup must not.
    occ = np.zeros((8, 8, 20), bool)
    occ[2:6, 2:6, 2:9] = True
    occ[2:6, 2:6, 10:17] = True
    occ[3, 3, 4] = False  # a pocket the closing should still fill
    v = vol(occ)
    assert count_components(closing(v)) == 1
    out = cleanup(v, keep_largest=False)
    assert count_components(out) == 2
    assert world_occ(v) <= world_occ(out)


def test_bad_parameters():
    v = vol(block_with_tunnel())
    with pytest.raises(ValueError, match="opening"):
        cleanup(v, opening="sometimes")
    with pytest.raises(ValueError, match="connectivity"):
        closing(v, 1, 8)
    with pytest.raises(ValueError, match="radius_vox"):
        closing(v, -1)
    assert cleanup(vol(np.zeros((3, 3, 3), bool))).n_voxels == 0


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2 ** 31), density=st.floats(0.05, 0.45),
       opening_mode=st.sampled_from(["auto", True, False]), pitch=st.sampled_from([0.01, 0.02]))
def test_cleanup_never_changes_component_count(seed, density, opening_mode, pitch):
    rng = np.random.default_rng(seed)
    occ = ndi.binary_dilation(rng.random((14, 12, 10)) < density * 0.2, iterations=1)
    occ |= rng.random(occ.shape) < density * 0.1
    v = vol(occ, pitch)
    n = count_components(v)
    out = cleanup(v, keep_largest=False, opening=opening_mode)
    assert count_components(out) == n
    if n:
        assert count_components(cleanup(v, opening=opening_mode)) == 1


@pytest.mark.parametrize("joined_hands, size", [(False, (320, 240)), (True, (320, 240)),
                                                (True, (640, 480))])
def test_carved_figure_cleans_to_its_true_topology(joined_hands, size):
    # The raw 2 cm hull of the joined-hands figure has a phantom component, extra
    # tunnels and cavities (measured: (2, 2, 2) at 640x480); cleanup must bring
    # it back to the figure's own Betti numbers: a tree (1, 0, 0) or one loop (1, 1, 0).
    from volcap.hull.cameras import studio8
    from volcap.hull.carving import carve
    from tests.fixtures.masks import render_shape_mask

    rig = studio8(*size)
    fig = stick_figure(joined_hands=joined_hands)
    hull = carve(rig, [render_shape_mask(c, fig) for c in rig])
    out = cleanup(hull)
    expected = (1, 1, 0) if joined_hands else (1, 0, 0)
    assert betti(to_volume(fig, 0.02).occupancy) == expected
    assert betti(out.crop(1)[0].occupancy) == expected
    if joined_hands and size == (640, 480):
        assert betti(hull.crop(1)[0].occupancy) != expected  # the test is not vacuous


@pytest.mark.parametrize("seed", range(6))
def test_compiled_26_labelling_equals_scipy(seed):
    from scipy import ndimage as ndi

    from volcap.skeleton._label_kernel import label26

    rng = np.random.default_rng(seed)
    occ = rng.random((13, 11, 17)) < (0.15 + 0.05 * seed)
    ref, n_ref = ndi.label(occ, np.ones((3, 3, 3), bool))
    lab, n = label26(occ)
    assert n == n_ref and np.array_equal(lab, ref)
    empty, n0 = label26(np.zeros((0, 4, 4), bool))
    assert n0 == 0 and empty.shape == (0, 4, 4)


# ------------------------------------------- the bit-packed cleanup against scipy
CUBE = np.ones((3, 3, 3), bool)
CROSS = ndi.generate_binary_structure(3, 1)


def _count(occ):
    return ndi.label(occ, CUBE)[1]


def _ref_close(occ, r):
    return ndi.binary_erosion(ndi.binary_dilation(occ, CUBE, iterations=r), CUBE, iterations=r)


def _ref_per_component(lab, n, r):
    # The Voronoi-cell construction of morphology._closing_per_component, in scipy terms.
    _, idx = ndi.distance_transform_edt(lab == 0, return_indices=True)
    owner = lab[tuple(idx)]
    grown, shrunk = (ndi.grey_dilation(s * owner, footprint=CUBE) for s in (1, -1))
    interior = grown == -shrunk
    out = np.zeros(lab.shape, bool)
    for c in range(1, n + 1):
        out |= _ref_close(lab == c, r) & (((owner == c) & interior) | (lab == c))
    return out


def ref_cleanup(v, closing=True, opening="auto", keep_largest=True, max_protrusion_m3=2.0e-5,
                crop=False):
    """cleanup() voxel by voxel with scipy.ndimage (the slow reference, same component logic)."""
    r = 1 if closing is True else 0 if closing is False else int(closing)
    if not v.occupancy.any():
        return v
    idx = np.argwhere(v.occupancy)
    lo, hi, pad = idx.min(axis=0), idx.max(axis=0) + 1, r + 2
    occ = np.zeros(tuple(hi - lo + 2 * pad), bool)
    occ[tuple(slice(pad, -pad) for _ in range(3))] = v.occupancy[tuple(map(slice, lo, hi))]
    lab, n0 = ndi.label(occ, CUBE)
    if keep_largest and n0 > 1:
        sizes = np.bincount(lab.ravel())
        sizes[0] = 0
        occ, n0 = lab == np.argmax(sizes), 1
    if r:
        closed = _ref_close(occ, r)
        if n0 > 1 and _count(closed) != n0:
            closed = _ref_per_component(lab, n0, r)
            if _count(closed) != n0:
                closed = occ
        occ = closed
    if opening == "auto":
        opened = ndi.binary_dilation(ndi.binary_erosion(occ, CROSS), CROSS)
        removed = occ & ~opened
        if removed.any():
            rl, _ = ndi.label(removed, CUBE)
            restore = np.bincount(rl.ravel()) * v.pitch ** 3 > max_protrusion_m3
            restore[0] = False
            out = opened | restore[rl]
            if _count(out) == n0:
                occ = out
    elif opening:
        opened = ndi.binary_opening(occ, CUBE)
        if _count(opened) == n0:
            occ = opened
    off = lo - pad
    if crop:
        return v.with_occupancy(occ, off)
    glo, ghi = np.minimum(off, 0), np.maximum(off + occ.shape, v.shape)
    out = np.zeros(tuple(ghi - glo), bool)
    out[tuple(slice(o - g, o - g + s) for o, g, s in zip(off, glo, occ.shape))] = occ
    if np.any(glo < 0) or np.any(ghi > v.shape):
        return v.with_occupancy(out, glo)
    return v.with_occupancy(out)


def assert_same_volume(got, ref):
    assert got.shape == ref.shape and got.pitch == ref.pitch
    np.testing.assert_array_equal(got.origin, ref.origin)
    assert got.occupancy.dtype == bool and got.occupancy.flags.c_contiguous
    np.testing.assert_array_equal(got.occupancy, ref.occupancy)


def unaligned(occ, shift):
    """``occ`` copied into a C-contiguous array starting ``shift`` bytes into a buffer."""
    buf = np.zeros(occ.size + 16, bool)[shift:shift + occ.size]
    buf[:] = occ.ravel()
    return buf.reshape(occ.shape)


OPTIONS = [dict(), dict(keep_largest=False), dict(closing=2), dict(closing=False),
           dict(opening=True), dict(opening=False), dict(crop=True),
           dict(closing=2, opening=True, keep_largest=False, crop=True)]


@pytest.mark.parametrize("kw", OPTIONS)
def test_cleanup_equals_the_scipy_reference_on_analytic_volumes(kw):
    fig = stick_figure()
    shapes = [block_with_tunnel(), bar_on_block(1), bar_on_block(2), to_volume(fig, 0.02).occupancy]
    two = np.zeros((8, 8, 20), bool)
    two[2:6, 2:6, 2:9] = two[2:6, 2:6, 10:17] = True  # a closing would merge them
    shapes.append(two)
    tall = np.zeros((7, 6, 150), bool)  # columns of three 64-bit words, runs across words
    tall[2:5, 1:5, 0:150] = True
    tall[3, 2, 60:70] = False
    tall[0, 0, 63:66] = True
    shapes.append(tall)
    edge = np.zeros((5, 5, 5), bool)
    edge[0, :, :] = edge[:, :, 4] = True  # on the array border: the result grows the grid
    shapes.append(edge)
    read_only = bar_on_block(2)
    read_only.flags.writeable = False
    fig_occ = to_volume(fig, 0.02).occupancy
    shapes += [np.asfortranarray(fig_occ), fig_occ[::2, :, ::-1], read_only]
    for occ in shapes:
        for pitch in (0.01, 0.02):
            v = vol(occ, pitch, origin=(0.1, -0.2, 0.3))
            assert_same_volume(cleanup(v, **kw), ref_cleanup(v, **kw))


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2 ** 31), shape=st.tuples(st.integers(1, 12), st.integers(1, 12),
                                                     st.sampled_from([1, 7, 30, 63, 64, 65, 130])),
       density=st.floats(0.02, 0.5), kw=st.sampled_from(OPTIONS),
       pitch=st.sampled_from([0.01, 0.02]), shift=st.integers(0, 7))
def test_cleanup_equals_the_scipy_reference_on_random_blobs(seed, shape, density, kw, pitch, shift):
    rng = np.random.default_rng(seed)
    occ = ndi.binary_dilation(rng.random(shape) < density * 0.2)
    occ |= rng.random(shape) < density * 0.1
    v = vol(unaligned(occ, shift), pitch)
    assert_same_volume(cleanup(v, **kw), ref_cleanup(v, **kw))


@pytest.mark.parametrize("shape", [(1, 1, 1), (3, 1, 9), (40, 30, 29), (13, 50, 64), (2, 3, 1000)])
def test_occupied_box_of_sparse_grids(shape):
    from volcap.skeleton.morphology import _occupied_box

    rng = np.random.default_rng(sum(shape))
    for shift in (0, 3):
        for n in (0, 1, 2, 5):
            occ = np.zeros(shape, bool)
            occ[tuple(rng.integers(0, s, n) for s in shape)] = True
            box = _occupied_box(unaligned(occ, shift))
            if n == 0:
                assert box is None
                continue
            idx = np.argwhere(occ)
            assert box[0].tolist() == idx.min(axis=0).tolist()
            assert box[1].tolist() == (idx.max(axis=0) + 1).tolist()


@pytest.mark.parametrize("pad", [0, 1, 2, 57, 63, 64, 65, 130])
def test_packing_round_trip(pad):
    from volcap.skeleton.morphology import _grid_bytes, _occupied_box, _pack, _unpack

    rng = np.random.default_rng(pad)
    for shape in [(5, 4, 3), (6, 7, 64), (3, 5, 129)]:
        occ = unaligned(rng.random(shape) < 0.3, pad % 8)
        occ[0, 0, 0] = occ[-1, -1, -1] = True
        lo, hi = _occupied_box(occ)
        packed = _pack(occ, lo, hi, pad, _grid_bytes(occ))
        assert packed.shape == (shape[0] + 2 * pad, shape[1] + 2 * pad,
                                (shape[2] + 2 * pad + 63) // 64)
        np.testing.assert_array_equal(_unpack(packed, shape[2] + 2 * pad), np.pad(occ, pad))


def test_bit_index_table():
    from volcap.skeleton._morphology_kernel import ctz

    for i in range(64):
        assert ctz(np.uint64(1 << i)) == i
        assert ctz(np.uint64(((1 << 64) - 1) << i & ((1 << 64) - 1))) == i


@settings(max_examples=80, deadline=None)
@given(seed=st.integers(0, 2 ** 31), shape=st.tuples(st.integers(2, 10), st.integers(2, 10),
                                                     st.sampled_from([5, 30, 65])),
       density=st.floats(0.02, 0.6))
def test_the_local_count_proof_of_the_auto_opening_is_sound(seed, shape, density):
    # cleanup skips recounting when auto_opening proves the deletions kept the count.
    from volcap.skeleton._label_kernel import count26
    from volcap.skeleton._morphology_kernel import auto_opening, open6
    from volcap.skeleton.morphology import _grid_bytes, _occupied_box, _pack

    rng = np.random.default_rng(seed)
    occ = ndi.binary_dilation(rng.random(shape) < density * 0.2)
    occ |= rng.random(shape) < density * 0.15
    box = _occupied_box(occ)
    if box is None:
        return
    packed = _pack(occ, *box, 2, _grid_bytes(occ))
    removed, same, out = auto_opening(packed, open6(packed), 0.02 ** 3, 2.0e-5)
    if same and removed:
        assert count26(out) == count26(packed) == ndi.label(occ, CUBE)[1]
