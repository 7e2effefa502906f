"""Numba kernels of the hit-mask block test of :mod:`volcap.hull.carving` (private).

A block's *hit mask* in a camera is the set of pixels its voxel centres project to,
stored as one 64-bit word per 8x8-pixel tile of the block's footprint rectangle (the
rectangle of ``_carving_kernel.footprints``, row by row), pixel ``(r, c)`` at bit ``8 *
(c % 8) + r % 8``. A frame's masks are packed the same way
(``_carving_kernel.tile_tables_words``), so ``hit & mask`` says exactly whether some
voxel centre of the block lands on foreground, and ``hit & ~mask`` whether some lands
on background: the per-voxel outcome of a whole block for one AND per tile.
"""

from __future__ import annotations

import numpy as np

from volcap.hull._carving_kernel import at, block_box, box_pixels, part_box, pixel, verdict
from volcap.jit import njit, prange, prefetch

#: Blocks ahead of the one tested whose first hit-mask words are fetched into the cache,
#: and how many 64-byte lines of them (the first camera's ~45 words are 6 lines).
#: Measured on the bench's noisy masks (common volume, carving frame after frame): 2
#: blocks and 8 lines took 0.1-0.2 ms off 2.4-2.7 ms; 1 block ahead, or 4 lines, less.
_PREFETCH_AHEAD = 2
_PREFETCH_LINES = 8


@njit(cache=True)
def _mark_hits(words, o, r0, c0, wt, P, ilo, pitch, i0, i1, j0, j1, k0, k1):
    """Set the bits of the pixels the voxel centres of a box land on, in one camera's
    words from ``o`` on (8x8 tiles from tile row ``r0``, column ``c0``, ``wt`` a row)."""
    for i in range(i0, i1):
        X = (ilo[0] + i) * pitch
        for j in range(j0, j1):
            Y = (ilo[1] + j) * pitch
            for k in range(k0, k1):
                r, c, seen = pixel(P, X, Y, (ilo[2] + k) * pitch)
                if seen:
                    w = o + ((r >> 3) - r0) * wt + (c >> 3) - c0
                    words[w] |= np.uint64(1) << np.uint64((c & 7) * 8 + (r & 7))


@njit(cache=True)
def _mark_box(words, g, rect, start, params, ilo, pitch, i0, i1, j0, j1, k0, k1):
    """:func:`_mark_hits` of box ``g`` (row ``g`` of ``rect``, its words in camera ``q``
    from ``start[g * cameras + q]`` on) in every camera that sees some of its centres."""
    n_cams = params.shape[0]
    for q in range(n_cams):
        r0 = rect[g, q, 0]
        if r0 < 0:
            continue
        c0 = rect[g, q, 2]
        wt = rect[g, q, 3] - c0 + 1
        _mark_hits(words, start[g * n_cams + q], r0, c0, wt, params[q], ilo, pitch,
                   i0, i1, j0, j1, k0, k1)


@njit(parallel=True, cache=True)
def hit_masks(params, ilo, shape, pitch, block, rect, start):
    """Hit masks of every block in every camera (rows of ``params``).

    ``rect (blocks, cameras, 4)`` are the footprint rectangles of ``footprints`` (8x8
    tiles, inclusive; row0 = -1 when no centre is seen); block ``b``'s words in camera
    ``q`` start at ``start[b * cameras + q]``, ``start[-1]`` words in all. Returns the
    words, ``(start[-1],) uint64``.
    """
    words = np.zeros(start[-1], np.uint64)
    for b in prange(rect.shape[0]):
        i0, i1, j0, j1, k0, k1 = block_box(b, shape, block)
        _mark_box(words, b, rect, start, params, ilo, pitch, i0, i1, j0, j1, k0, k1)
    return words


@njit(parallel=True, cache=True)
def unseen_counts(params, ilo, shape, pitch, block, ok):
    """Per coarse block and camera, how many of the block's voxels with ``ok`` set the
    camera does not see (``(blocks, cameras) int32``; with ``ok`` all True, the unseen
    counts of ``footprints``)."""
    n_blocks = (-(-shape[0] // block)) * (-(-shape[1] // block)) * (-(-shape[2] // block))
    n_cams = params.shape[0]
    out = np.zeros((n_blocks, n_cams), np.int32)
    for b in prange(n_blocks):
        i0, i1, j0, j1, k0, k1 = block_box(b, shape, block)
        for i in range(i0, i1):
            X = (ilo[0] + i) * pitch
            for j in range(j0, j1):
                Y = (ilo[1] + j) * pitch
                for k in range(k0, k1):
                    if ok[i, j, k]:
                        Z = (ilo[2] + k) * pitch
                        for q in range(n_cams):
                            if not pixel(params[q], X, Y, Z)[2]:
                                out[b, q] += 1
    return out


@njit(cache=True, inline="always")
def _lands_on(rect, o, start, hits, tw, row0, width, flip):
    """Whether some seen voxel centre of a block lands on foreground in this camera
    (``flip`` 0), or on background (``flip`` all ones: the packed masks inverted).

    ``rect[o:o + 4]`` is the block's footprint, ``hits[start:]`` its words in this
    camera, ``tw`` the flat packed masks whose rows for this camera start at row
    ``row0`` and are ``width`` long. The test stops after the first tile row that
    says yes.
    """
    r0 = np.int64(at(rect, o))
    r1 = np.int64(at(rect, o + 1))
    c0 = np.int64(at(rect, o + 2))
    wt = np.int64(at(rect, o + 3)) + 1 - c0
    h = start
    m = (row0 + r0) * width + c0
    for tr in range(r0, r1 + 1):
        any_ = np.uint64(0)
        for tc in range(wt):
            any_ |= at(hits, h + tc) & (at(tw, m + tc) ^ flip)
        if any_ != 0:
            return True
        h += wt
        m += width
    return False


#: ``flip`` of :func:`_lands_on`.
_FOREGROUND = np.uint64(0)
_BACKGROUND = ~np.uint64(0)


@njit(cache=True, inline="always")
def _words_in(rect, o):
    """Words of a block's hit mask in one camera: the tiles of its footprint
    ``rect[o:o + 4]`` (none when the camera sees no voxel centre of it)."""
    r0 = np.int64(at(rect, o))
    if r0 < 0:
        return 0
    return (np.int64(at(rect, o + 1)) + 1 - r0) * (np.int64(at(rect, o + 3)) + 1 - at(rect, o + 2))


@njit(cache=True)
def classify_hits(state, rect, n_unseen, n_kept, sats, first, hits, order, tw, carve_unseen,
                  keep_tile_state):
    """``classify_blocks`` with the hit masks: a block dies at a camera where none of its
    seen voxel centres lands on foreground.

    Per block the cameras take turns in the order ``order[b]`` (smallest footprint
    first: the fewest words to read and the fewest pixels for speckle to hit). Each
    first gets the tile test of ``verdict`` (``rect``, ``n_unseen``, ``sats`` as for
    ``classify_blocks``); when that is not conclusive the hit masks (block ``b``'s
    words from ``hits[first[b]]`` on, camera after camera in that order, each as many
    as its footprint has tiles; ``tw`` the packed masks) kill the block if no seen
    centre lands on foreground and the camera's unseen voxels do not stay: with
    ``carve_unseen``, or when ``n_kept[b, q]`` (the unseen voxels that could be kept)
    is 0. A block that survives needs no per-voxel test against a camera on whose
    foreground all its seen centres land, if its unseen voxels (if any) stay.

    ``state[b]`` (uint8, updated in place) becomes 0 for a block a tile test kills;
    with ``keep_tile_state`` the tile tests go on over every camera after the hit
    masks killed a block, so that ``state`` is exactly ``classify_blocks``' (the
    blocks ``crop`` keeps), otherwise the block's tests stop there and its state
    becomes 0 too. Returns ``need (blocks, cameras) uint8`` (1 when the block's voxels
    must be tested against that camera; 0 for dead blocks and for blocks a camera
    keeps whole) and ``alive (blocks,) uint8``, the blocks no test kills.
    """
    nb, n_cams = n_unseen.shape
    h1, w1 = sats.shape[1], sats.shape[2]
    th, tw_w = tw.shape[1], tw.shape[2]
    rf = rect.reshape(-1)
    sf = sats.reshape(-1)
    tf = tw.reshape(-1)
    need = np.zeros((nb, n_cams), np.uint8)
    alive = np.zeros(nb, np.uint8)
    start = np.empty(n_cams, np.int64)
    for b in range(nb):
        # the words of most blocks are read: fetch those of a block ahead meanwhile
        if b + _PREFETCH_AHEAD < nb:
            ahead = first[b + _PREFETCH_AHEAD]
            for line in range(min(_PREFETCH_LINES, (len(hits) - ahead + 7) // 8)):
                prefetch(hits, ahead + 8 * line)
        if state[b] == 0:
            continue
        dead = False
        h = first[b]
        for t in range(n_cams):
            q = order[b, t]
            o = (b * n_cams + q) * 4
            start[q] = h
            h += _words_in(rf, o)
            v = verdict(rf, o, n_unseen[b, q], sf, q * h1, w1, carve_unseen)
            if v == 0:
                state[b] = 0
                dead = True
                break
            # v == 3: no foreground in the footprint, so none under the centres either
            if v & 1 and not dead and (carve_unseen or n_kept[b, q] == 0) and (v == 3 or not (
                    _lands_on(rf, o, start[q], hits, tf, q * th, tw_w, _FOREGROUND))):
                dead = True
                if not keep_tile_state:
                    state[b] = 0
                    break
            need[b, q] = v & 1
        if dead:
            need[b, :] = 0
            continue
        alive[b] = 1
        for q in range(n_cams):
            # unseen voxels that stay pass this camera whatever the mask says
            if need[b, q] != 0 and (n_unseen[b, q] == 0 or not carve_unseen) and not (
                    _lands_on(rf, (b * n_cams + q) * 4, start[q], hits, tf, q * th, tw_w,
                              _BACKGROUND)):
                need[b, q] = 0
    return need, alive


@njit(parallel=True, cache=True)
def part_footprints(params, ilo, shape, pitch, block):
    """The octants' footprints of every block: ``rect (blocks * 8, cameras, 4) int32`` and
    ``n_unseen (blocks * 8, cameras) int32`` as ``footprints`` gives them for blocks
    (8x8 tiles; row ``8 * b + s`` is octant ``s`` of block ``b``, :func:`part_box`)."""
    n_blocks = (-(-shape[0] // block)) * (-(-shape[1] // block)) * (-(-shape[2] // block))
    n_cams = params.shape[0]
    rect = np.full((n_blocks * 8, n_cams, 4), -1, np.int32)
    n_unseen = np.zeros((n_blocks * 8, n_cams), np.int32)
    for g in prange(n_blocks * 8):
        i0, i1, j0, j1, k0, k1 = part_box(g >> 3, g & 7, shape, block)
        for q in range(n_cams):
            r0, r1, c0, c1, nu = box_pixels(params[q], ilo, pitch, i0, i1, j0, j1, k0, k1)
            n_unseen[g, q] = nu
            if r1 >= 0:
                rect[g, q, 0] = r0 >> 3
                rect[g, q, 1] = r1 >> 3
                rect[g, q, 2] = c0 >> 3
                rect[g, q, 3] = c1 >> 3
    return rect, n_unseen


@njit(parallel=True, cache=True)
def part_hit_masks(params, ilo, shape, pitch, block, rect, start):
    """:func:`hit_masks` of the octants (``rect`` of :func:`part_footprints`; octant row
    ``g``'s words in camera ``q`` from ``start[g * cameras + q]`` on)."""
    words = np.zeros(start[-1], np.uint64)
    for g in prange(rect.shape[0]):
        i0, i1, j0, j1, k0, k1 = part_box(g >> 3, g & 7, shape, block)
        _mark_box(words, g, rect, start, params, ilo, pitch, i0, i1, j0, j1, k0, k1)
    return words


@njit(cache=True)
def classify_parts(alive, need, rect, n_unseen, start, hits, tw, carve_unseen):
    """The hit-mask tests of :func:`classify_hits` on the octants of the live blocks.

    Octant ``8 * a + s`` is octant ``s`` of block ``alive[a]`` (tables of
    :func:`part_footprints` and :func:`part_hit_masks`). A camera that keeps the block
    whole (``need == 0``) keeps its octants whole; one that does not kills an octant
    none of whose seen centres lands on foreground (if its unseen voxels, if any, are
    carved), and needs no per-voxel test of an octant whose seen centres all land on
    foreground (if its unseen voxels, if any, stay). Returns ``part_need (len(alive) *
    8, cameras) uint8`` (0 everywhere for a dead octant) and ``part_alive (len(alive) *
    8,) uint8``.
    """
    n_cams = need.shape[1]
    th, tw_w = tw.shape[1], tw.shape[2]
    rf = rect.reshape(-1)
    tf = tw.reshape(-1)
    part_need = np.zeros((alive.shape[0] * 8, n_cams), np.uint8)
    part_alive = np.zeros(alive.shape[0] * 8, np.uint8)
    for a in range(alive.shape[0]):
        b = alive[a]
        for s in range(8):
            p = a * 8 + s
            g = b * 8 + s
            dead = False
            for q in range(n_cams):
                if need[b, q] == 0:
                    continue
                nu = n_unseen[g, q]
                h = g * n_cams + q
                if at(rf, h * 4) < 0:  # the camera sees no voxel of the octant
                    dead = carve_unseen
                elif not _lands_on(rf, h * 4, start[h], hits, tf, q * th, tw_w, _FOREGROUND):
                    dead = carve_unseen or nu == 0
                    part_need[p, q] = 1
                elif (nu == 0 or not carve_unseen) and not _lands_on(
                        rf, h * 4, start[h], hits, tf, q * th, tw_w, _BACKGROUND):
                    continue
                else:
                    part_need[p, q] = 1
                if dead:
                    break
            if dead:
                part_need[p, :] = 0
            else:
                part_alive[p] = 1
    return part_need, part_alive
