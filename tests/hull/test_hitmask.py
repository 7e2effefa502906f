"""The carver's packed masks and hit masks against per-pixel and per-voxel numpy."""

from __future__ import annotations

import numpy as np
import pytest

from volcap.hull.cameras import studio8
from volcap.hull.carving import Carver, hkern, kern

BOUNDS = ((-0.45, -0.35, 0.2), (0.4, 0.5, 1.3))
PITCH = 0.05


@pytest.fixture(scope="module")
def carver():
    return Carver(studio8(160, 120), PITCH, BOUNDS, block=4, cache=False)


def _unpack(bits, height, width):
    """The bool mask that packed masks ``bits (tile rows, tile cols)`` hold."""
    r, c = np.indices((height, width))
    words = bits[r >> 3, c >> 3]
    return ((words >> ((c & 7) * 8 + (r & 7)).astype(np.uint64)) & np.uint64(1)).astype(bool)


@pytest.mark.parametrize("height,width", [(24, 32), (21, 40), (19, 37)])
def test_packed_masks_hold_every_pixel(height, width):
    rng = np.random.default_rng(height * width)
    mask = rng.random((height, width)) < 0.3
    # whole tiles of foreground, also tiles cut by the right and the bottom edge
    mask[:8, :16] = mask[:8, (width - 1) // 8 * 8:] = mask[(height - 1) // 8 * 8:, :8] = True
    nty, ntx = -(-height // 8), -(-width // 8)
    sats = np.empty((1, nty + 1, ntx + 1, 2), np.int16)
    bits = np.full((1, nty, ntx), 0xFFFF, np.uint64)  # stale words must be overwritten
    kern.tile_tables_bytes(mask.view(np.uint8), 8, sats, bits, 0)
    assert np.array_equal(_unpack(bits[0], height, width), mask)
    # the summed-area tables of tiles with any and with only foreground (cut tiles count
    # their pixels inside the image)
    pad = np.zeros((nty * 8, ntx * 8), np.int64)
    pad[:height, :width] = mask
    inside = np.zeros_like(pad)
    inside[:height, :width] = 1
    fg = pad.reshape(nty, 8, ntx, 8).sum(axis=(1, 3))
    for k, tile in enumerate((fg > 0, fg == inside.reshape(nty, 8, ntx, 8).sum(axis=(1, 3)))):
        want = np.zeros((nty + 1, ntx + 1), np.int64)
        want[1:, 1:] = tile.cumsum(0).cumsum(1)
        assert np.array_equal(sats[0, :, :, k], want), k
    # pixels past the image are background
    assert not _unpack(bits[0], nty * 8, ntx * 8)[height:].any()
    assert not _unpack(bits[0], nty * 8, ntx * 8)[:, width:].any()
    if width % 8 == 0:
        words = np.full_like(bits, 0xFFFF)
        sats_w = np.empty_like(sats)
        kern.tile_tables_words(mask.view(np.uint8).view(np.uint64), height, 8, sats_w, words, 0)
        assert np.array_equal(words, bits) and np.array_equal(sats_w, sats)


def test_hit_masks_are_the_pixels_the_centres_land_on(carver):
    first, words, order = carver.hit_tables()
    n_cams = len(carver.rig)
    assert carver._rects.dtype == np.int16  # tile indices of a small rig
    nb = -(-np.array(carver.shape) // carver.block)
    sizes = np.zeros((carver.n_blocks, n_cams), np.int64)
    for b in range(carver.n_blocks):
        bi = np.array(np.unravel_index(b, tuple(nb))) * carver.block
        hi = np.minimum(bi + carver.block, carver.shape)
        idx = np.stack(np.meshgrid(*(np.arange(a, z) for a, z in zip(bi, hi)),
                                   indexing="ij"), -1).reshape(-1, 3)
        centres = (carver.ilo + idx) * carver.pitch
        for q, cam in enumerate(carver.rig):
            rows, cols, seen = cam.pixel_index(centres)
            r0, r1, c0, c1 = (int(v) for v in carver._rects[b, q])
            assert carver._unseen[b, q] == np.count_nonzero(~seen)
            if r0 < 0:
                assert not seen.any()
                continue
            sizes[b, q] = (r1 - r0 + 1) * (c1 - c0 + 1)
            # the block's words camera after camera in its order, each its footprint's tiles
            before = order[b, :list(order[b]).index(q)].astype(np.int64)
            at = first[b] + sum((int(v[1]) - int(v[0]) + 1) * (int(v[3]) - int(v[2]) + 1)
                                for v in carver._rects[b, before] if v[0] >= 0)
            block_words = words[at:][:sizes[b, q]].reshape(r1 - r0 + 1, -1)
            got = np.zeros(((r1 + 1) * 8, (c1 + 1) * 8), bool)
            got[r0 * 8:, c0 * 8:] = _unpack(block_words, (r1 - r0 + 1) * 8, (c1 - c0 + 1) * 8)
            want = np.zeros_like(got)
            want[rows[seen], cols[seen]] = True
            assert np.array_equal(got, want), (b, q)
    # each block's cameras smallest footprint first, their words one after the other
    assert np.all(np.diff(np.take_along_axis(sizes, order.astype(np.int64), axis=1), axis=1) >= 0)
    assert np.array_equal(first, np.concatenate([[0], np.cumsum(sizes.sum(axis=1))[:-1]]))
    assert len(words) == sizes.sum()


@pytest.mark.parametrize("min_views", [1, 5, 8])
def test_unseen_counts_of_the_voxels_enough_cameras_see(carver, min_views):
    ok = carver.seen_by(min_views)[0]
    got = carver._unseen_kept(min_views)
    nb = -(-np.array(carver.shape) // carver.block)
    idx = np.indices(carver.shape).reshape(3, -1).T
    block_of = np.ravel_multi_index(tuple((idx // carver.block).T), tuple(nb))
    centres = (carver.ilo + idx) * carver.pitch
    for q, cam in enumerate(carver.rig):
        unseen_ok = ~cam.pixel_index(centres)[2] & ok.reshape(-1)
        assert np.array_equal(got[:, q], np.bincount(block_of, unseen_ok, carver.n_blocks))
    every = hkern.unseen_counts(carver._param_rows, carver.ilo, np.array(carver.shape, np.int64),
                                carver.pitch, carver.block, np.ones(carver.shape, bool))
    assert np.array_equal(every, carver._unseen)


def test_octant_hit_masks_are_the_pixels_their_centres_land_on(carver):
    rect, unseen, start, words = carver.part_tables()
    n_cams = len(carver.rig)
    nb = -(-np.array(carver.shape) // carver.block)
    half = carver.block // 2
    assert np.array_equal(unseen.reshape(-1, 8, n_cams).sum(axis=1), carver._unseen)
    for g in range(0, carver.n_blocks * 8, 5):  # every 5th octant
        corner = np.array(np.unravel_index(g // 8, tuple(nb))) * carver.block
        lo = corner + half * np.array([(g % 8) >> 2, ((g % 8) >> 1) & 1, g % 2])
        hi = np.minimum(np.minimum(lo + half, corner + carver.block), carver.shape)
        idx = np.stack(np.meshgrid(*(np.arange(a, z) for a, z in zip(lo, hi)),
                                   indexing="ij"), -1).reshape(-1, 3)
        centres = (carver.ilo + idx) * carver.pitch
        for q, cam in enumerate(carver.rig):
            rows, cols, seen = cam.pixel_index(centres)
            assert unseen[g, q] == np.count_nonzero(~seen)
            r0, r1, c0, c1 = (int(v) for v in rect[g, q])
            if r0 < 0:
                assert not seen.any()
                continue
            n = (r1 - r0 + 1) * (c1 - c0 + 1)
            own = words[start[g * n_cams + q]:][:n].reshape(r1 - r0 + 1, -1)
            got = np.zeros(((r1 + 1) * 8, (c1 + 1) * 8), bool)
            got[r0 * 8:, c0 * 8:] = _unpack(own, (r1 - r0 + 1) * 8, (c1 - c0 + 1) * 8)
            want = np.zeros_like(got)
            want[rows[seen], cols[seen]] = True
            assert np.array_equal(got, want), (g, q)
