"""Numba kernels of :mod:`volcap.hull.carving` (private).

The projection below is the expression of :meth:`volcap.hull.cameras.Camera.project`
written out in the same order, so the compiled carver and the numpy reference
pick bit-identical pixels (no fast-math, which could reorder or fuse it).

Camera parameters travel as one float64 row per camera (``PARAMS`` layout):
``K00 K01 K02 K11 K12 | R00..R22 | t0 t1 t2 | k1 k2 p1 p2 k3 | width height``.
"""

from __future__ import annotations

import warnings

import numpy as np

from volcap.jit import njit, prange

# numba probes TBB first and warns when the system's TBB is too old; it then falls
# back to another threading layer, which is all we need.
warnings.filterwarnings("ignore", message="The TBB threading layer requires TBB")

N_PARAMS = 24


@njit(inline="always", cache=True)
def pixel(P, X, Y, Z):
    """(row, col, seen) of world point (X, Y, Z) for packed camera ``P``."""
    xc = P[5] * X + P[6] * Y + P[7] * Z + P[14]
    yc = P[8] * X + P[9] * Y + P[10] * Z + P[15]
    zc = P[11] * X + P[12] * Y + P[13] * Z + P[16]
    if not zc > 0.0:
        return -1, -1, False
    x = xc / zc
    y = yc / zc
    k1, k2, p1, p2, k3 = P[17], P[18], P[19], P[20], P[21]
    r2 = x * x + y * y
    radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))
    xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x)
    yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y
    u = P[0] * xd + P[1] * yd + P[2]
    v = P[3] * yd + P[4]
    fc = np.floor(u + 0.5)
    fr = np.floor(v + 0.5)
    if fc >= 0.0 and fc < P[22] and fr >= 0.0 and fr < P[23]:
        return np.int64(fr), np.int64(fc), True
    return -1, -1, False


@njit(inline="always", cache=True)
def _bit_of(r, c, ntw):
    """Pixel (r, c) in a camera's packed mask (:func:`tile_tables_words`) of ``ntw`` words
    a tile row: word ``(r // 8) * ntw + c // 8``, times 64, plus its bit in the word,
    ``8 * (c % 8) + r % 8``."""
    return ((r >> 3) * ntw + (c >> 3)) * 64 + (c & 7) * 8 + (r & 7)


@njit(cache=True, inline="always")
def block_box(b, shape, block):
    """Voxel index ranges (i0, i1, j0, j1, k0, k1) of coarse block ``b``."""
    nby = (shape[1] + block - 1) // block
    nbz = (shape[2] + block - 1) // block
    i0 = b // (nby * nbz) * block
    j0 = (b // nbz) % nby * block
    k0 = b % nbz * block
    return (i0, min(i0 + block, shape[0]), j0, min(j0 + block, shape[1]),
            k0, min(k0 + block, shape[2]))


@njit(cache=True, inline="always")
def part_box(b, s, shape, block):
    """Voxel ranges (i0, i1, j0, j1, k0, k1) of part ``s`` (x, y, z order, 0..7) of block
    ``b``: its octant of ``block // 2`` voxels a side, cut at the grid's edge (empty past
    it)."""
    i0, i1, j0, j1, k0, k1 = block_box(b, shape, block)
    h = block // 2
    a0 = i0 + (s >> 2) * h
    b0 = j0 + ((s >> 1) & 1) * h
    c0 = k0 + (s & 1) * h
    return (a0, min(a0 + h, i1), b0, min(b0 + h, j1), c0, min(c0 + h, k1))


@njit(parallel=True, cache=True)
def view_counts(params, ilo, shape, pitch):
    """Number of cameras (rows of ``params``) that see each voxel centre of the grid."""
    nx, ny, nz = shape[0], shape[1], shape[2]
    count = np.zeros((nx, ny, nz), np.uint8)
    for i in prange(nx):
        X = (ilo[0] + i) * pitch
        for j in range(ny):
            Y = (ilo[1] + j) * pitch
            for k in range(nz):
                Z = (ilo[2] + k) * pitch
                c = 0
                for q in range(params.shape[0]):
                    if pixel(params[q], X, Y, Z)[2]:
                        c += 1
                count[i, j, k] = c
    return count


@njit(cache=True)
def box_pixels(P, ilo, pitch, i0, i1, j0, j1, k0, k1):
    """Pixel bounds (row0, row1, col0, col1; row1 = -1 when none is seen) of the voxel
    centres of a box in one camera, and how many of them the camera does not see."""
    r0 = 1 << 30
    r1 = -1
    c0 = 1 << 30
    c1 = -1
    nu = 0
    for i in range(i0, i1):
        X = (ilo[0] + i) * pitch
        for j in range(j0, j1):
            Y = (ilo[1] + j) * pitch
            for k in range(k0, k1):
                r, c, seen = pixel(P, X, Y, (ilo[2] + k) * pitch)
                if seen:
                    r0 = min(r0, r)
                    r1 = max(r1, r)
                    c0 = min(c0, c)
                    c1 = max(c1, c)
                else:
                    nu += 1
    return r0, r1, c0, c1, nu


@njit(parallel=True, cache=True)
def footprints(P, ilo, shape, pitch, block, tile):
    """Per block of ``block**3`` voxels: tile rectangle of the pixels its voxel centres hit.

    Returns ``rect (blocks, 4) int32`` = tile row0, row1, col0, col1 (inclusive; row0 =
    -1 when no voxel centre of the block is seen) and ``n_unseen (blocks,) int32``, the
    centres the camera does not see (blocks in x, y, z order, :func:`block_box`).
    """
    nbx = (shape[0] + block - 1) // block
    nby = (shape[1] + block - 1) // block
    nbz = (shape[2] + block - 1) // block
    rect = np.empty((nbx * nby * nbz, 4), np.int32)
    n_unseen = np.zeros(nbx * nby * nbz, np.int32)
    for b in prange(nbx * nby * nbz):
        i0, i1, j0, j1, k0, k1 = block_box(b, shape, block)
        r0, r1, c0, c1, nu = box_pixels(P, ilo, pitch, i0, i1, j0, j1, k0, k1)
        if r1 < 0:
            rect[b, 0] = -1
            rect[b, 1] = -1
            rect[b, 2] = -1
            rect[b, 3] = -1
        else:
            rect[b, 0] = r0 // tile
            rect[b, 1] = r1 // tile
            rect[b, 2] = c0 // tile
            rect[b, 3] = c1 // tile
        n_unseen[b] = nu
    return rect, n_unseen


@njit(cache=True, inline="always")
def _full_word(rows, cols):
    """The packed word (:func:`_bit_of`) of a tile whose first ``rows`` rows and ``cols``
    columns are all foreground."""
    col = (np.uint64(1) << np.uint64(rows)) - np.uint64(1)
    full = np.uint64(0)
    for k in range(cols):
        full |= col << np.uint64(8 * k)
    return full


@njit(cache=True, inline="always")
def _tile_sums(sats, bits, q, tr, ntx, full, full_last):
    """Row ``tr + 1`` of camera ``q``'s summed-area tables once ``bits[q, tr, :ntx]`` holds
    the tile row's packed words: 'any' and 'all' (``full``: the word of a tile whose pixels
    are all foreground, ``full_last`` that of the last, maybe narrower, tile)."""
    row = bits[q, tr]
    sats[q, tr + 1, 0, 0] = 0
    sats[q, tr + 1, 0, 1] = 0
    acc_any = 0
    acc_all = 0
    for c in range(ntx):
        y = row[c]
        acc_any += 1 if y != 0 else 0
        if c < ntx - 1:
            acc_all += 1 if y == full else 0
        else:
            acc_all += 1 if y == full_last else 0
        sats[q, tr + 1, c + 1, 0] = sats[q, tr, c + 1, 0] + acc_any
        sats[q, tr + 1, c + 1, 1] = sats[q, tr, c + 1, 1] + acc_all


@njit(cache=True)
def tile_tables_words(words, height, tile_rows, sats, bits, q):
    """Camera ``q``'s summed-area tables of 'any foreground' and 'all foreground' tiles,
    and its mask packed one 64-bit word per tile.

    ``words`` is the mask viewed as ``(height, width // 8) uint64`` (one word = 8 pixels
    of a row = one tile column), the fast path for widths divisible by 8. ``bits[q, tr,
    tc]`` gets tile ``(tr, tc)`` of the mask, pixel ``(r, c)`` at bit ``8 * (c % 8) + r %
    8`` (:func:`_bit_of`): row ``r``'s word shifted by ``r % 8`` puts its 8 pixels (bytes
    of 0 or 1) at those bits, so a tile is 8 shifts and ORs of whole rows of words, which
    the compiler vectorises; pixels past the image are 0. A tile has foreground iff its
    word is not 0 and is all foreground iff every bit of its rows is set. Writes
    ``sats[q, :, :, 0]`` (any) and ``sats[q, :, :, 1]`` (all), rows ``0..nty``, columns
    ``0..ntx`` (the rest of a table padded for a larger camera is not touched); the two
    side by side, so a block's tests read the same cache lines.
    """
    nty = (height + tile_rows - 1) // tile_rows
    ntx = words.shape[1]
    for c in range(ntx + 1):
        sats[q, 0, c, 0] = 0
        sats[q, 0, c, 1] = 0
    for tr in range(nty):
        r0 = tr * tile_rows
        row = bits[q, tr]
        first = words[r0]
        for c in range(ntx):
            row[c] = first[c]
        n = min(tile_rows, height - r0)
        for j in range(1, n):
            shift = np.uint64(j)
            w = words[r0 + j]
            for c in range(ntx):
                row[c] |= w[c] << shift
        full = _full_word(n, 8)
        _tile_sums(sats, bits, q, tr, ntx, full, full)


@njit(cache=True)
def tile_tables_bytes(mask, tile, sats, bits, q):
    """As :func:`tile_tables_words` for any width (``mask`` uint8, square tiles)."""
    h, w = mask.shape
    nty = (h + tile - 1) // tile
    ntx = (w + tile - 1) // tile
    for tr in range(nty):
        for tc in range(ntx):
            bits[q, tr, tc] = 0
    for r in range(h):
        tr = r // tile
        for c in range(w):
            if mask[r, c] != 0:
                bits[q, tr, c // tile] |= np.uint64(1) << np.uint64((c & 7) * 8 + (r & 7))
    for c in range(ntx + 1):
        sats[q, 0, c, 0] = 0
        sats[q, 0, c, 1] = 0
    for tr in range(nty):
        n = min(tile, h - tr * tile)
        _tile_sums(sats, bits, q, tr, ntx, _full_word(n, tile),
                   _full_word(n, w - (ntx - 1) * tile))


@njit(cache=True, inline="always")
def at(a, i):
    """``a[i]`` of a flat array for an index known to be in range: an unsigned index
    skips numba's negative-index wrap-around (measured: the block tests ran 2.3x faster
    on flat arrays with unsigned indices than on 3- and 4-d indexing)."""
    return a[np.uint64(i)]


@njit(cache=True, inline="always")
def verdict(rect, o, nu, sats, row0, width, carve_unseen):
    """0: the block dies at this camera; 1: its voxels need the per-voxel test; 2: kept;
    3: as 1, and none of its seen voxels lands on foreground.

    ``rect[o:o + 4]`` is the block's footprint in this camera (flat tables), ``sats``
    the flat tables of :func:`tile_tables_words`, whose rows for this camera start at
    row ``row0`` and are ``width`` entries long. A block dies when no voxel centre of it
    is seen and unseen voxels are carved, or when its footprint holds no foreground
    and its unseen voxels (if any) are carved. It is kept without per-voxel tests when
    no voxel of it is seen and unseen voxels are kept, or when it is fully seen and its
    footprint is entirely foreground. 3 is the block whose footprint holds no foreground
    but whose unseen voxels stay: only they can pass this camera.
    """
    r0 = np.int64(at(rect, o))
    if r0 < 0:
        return 0 if carve_unseen else 2
    r1 = np.int64(at(rect, o + 1)) + 1
    c0 = np.int64(at(rect, o + 2))
    c1 = np.int64(at(rect, o + 3)) + 1
    i00 = ((row0 + r0) * width + c0) * 2
    i01 = ((row0 + r0) * width + c1) * 2
    i10 = ((row0 + r1) * width + c0) * 2
    i11 = ((row0 + r1) * width + c1) * 2
    n_any = (np.int64(at(sats, i11)) - at(sats, i01)) - at(sats, i10) + at(sats, i00)
    if n_any == 0:
        return 0 if (carve_unseen or nu == 0) else 3
    if nu == 0:
        n_all = ((np.int64(at(sats, i11 + 1)) - at(sats, i01 + 1)) - at(sats, i10 + 1)
                 + at(sats, i00 + 1))
        if n_all == (r1 - r0) * (c1 - c0):
            return 2
    return 1


@njit(cache=True)
def classify_blocks(state, rect, n_unseen, sats, carve_unseen):
    """Kill blocks that one camera rejects; flag those that need per-voxel tests.

    ``rect (blocks, cameras, 4)`` and ``n_unseen (blocks, cameras)`` are the footprint
    tables of :func:`footprints` side by side, ``sats`` the tables of
    :func:`tile_tables_words`. ``state[b]`` (uint8, updated in place) becomes 0 for a
    dead block (:func:`verdict`); a block's cameras are tested in turn until one
    kills it. Returns ``need (blocks, cameras) uint8``: 1 when the block's voxels must
    be tested against that camera; 0 for dead blocks and for blocks kept as a whole.
    """
    nb, n_cams = n_unseen.shape
    h1, w1 = sats.shape[1], sats.shape[2]
    rf = rect.reshape(-1)
    sf = sats.reshape(-1)
    need = np.zeros((nb, n_cams), np.uint8)
    for b in range(nb):
        if state[b] == 0:
            continue
        for q in range(n_cams):
            v = verdict(rf, (b * n_cams + q) * 4, n_unseen[b, q], sf, q * h1, w1,
                         carve_unseen)
            if v == 0:
                state[b] = 0
                need[b, :] = 0
                break
            need[b, q] = v & 1  # 1 and 3
    return need


# In the kernels below ``shape`` is the full grid's shape (it defines the block
# numbering) and ``occ`` holds the sub-box starting at voxel ``voff`` of the grid.
# They are serial on purpose: a frame is ~3 ms of work, and on a loaded 2-core
# machine OpenMP's barriers made the parallel version 10-20x slower (measured:
# 45 ms parallel vs 3.3 ms serial with another process busy).
#
# ``pixels[slots[b], q]`` holds, for camera ``q`` and coarse block ``b``, the pixel of
# each voxel centre of the block: 0 = not projected yet, UNSEEN = the camera does not
# see it, otherwise the pixel's bit in the packed mask plus 1 (:func:`_bit_of`), so a
# test reads 1/8 of the bytes a bool mask would take. A centre is projected the first
# time a frame tests it and looked up afterwards; the projection is the same, so is
# the pixel. The voxels of a block are in x, y, z order in each row.

UNSEEN = np.uint32(0xFFFFFFFF)


@njit(cache=True, inline="always")
def _fg(bits, wbase, e):
    """Whether pixel-table entry ``e`` (seen) is a foreground pixel of the camera whose
    packed mask starts at word ``wbase`` of the flat ``bits``."""
    b = np.uint64(e - 1)
    return (at(bits, wbase + (b >> np.uint64(6))) >> (b & np.uint64(63))) & np.uint64(1) != 0


@njit(cache=True)
def carve_voxels(occ, voff, shape, blocks, parts, need, live, params, bits, ilo, pitch, block,
                 carve_unseen, slots, pixels, seen, use_seen):
    """Occupancy of the listed blocks: each voxel tested against the cameras ``need``
    marks for its part of the block, in turn until one rejects it.

    Row ``r`` of ``need (len(blocks) * parts, cameras)`` and ``live`` is block
    ``blocks[r // parts]`` whole (``parts == 1``) or its octant ``r % parts``
    (``parts == 8``, :func:`part_box`); parts whose ``live`` is 0 hold no voxel of
    the hull. ``bits`` are the packed masks of :func:`tile_tables_words`. ``occ`` starts
    empty and only the kept voxels are written (with ``use_seen``, only voxels
    ``seen`` marks are tested), rather than setting the blocks and clearing them camera
    by camera; the camera that rejected the last voxel tests the next one first: with
    segmentation noise most of a block's voxels fail the same camera. Returns the
    number of per-voxel tests (a projection, or the look-up of a pixel an earlier
    frame projected).
    """
    n_cams, per = pixels.shape[1], pixels.shape[2]
    ntw = bits.shape[2]
    cam_words = bits.shape[1] * ntw
    bf = bits.reshape(-1)
    pf = pixels.reshape(-1)
    sf = seen.reshape(-1)
    sy = occ.shape[2]
    sx = occ.shape[1] * sy
    gy = shape[2]
    gx = shape[1] * gy
    flat = occ.reshape(-1)
    cams = np.empty(n_cams, np.int64)
    n_tested = 0
    for t in range(live.shape[0]):
        if live[t] == 0:
            continue
        b = blocks[t // parts]
        n_q = 0
        for q in range(n_cams):
            if need[t, q] != 0:
                cams[n_q] = q
                n_q += 1
        bi, _, bj, _, bk, _ = block_box(b, shape, block)
        if parts == 1:
            i0, i1, j0, j1, k0, k1 = block_box(b, shape, block)
        else:
            i0, i1, j0, j1, k0, k1 = part_box(b, t % parts, shape, block)
        row = slots[b] * n_cams * per
        for i in range(i0, i1):
            X = (ilo[0] + i) * pitch
            for j in range(j0, j1):
                Y = (ilo[1] + j) * pitch
                o = (i - voff[0]) * sx + (j - voff[1]) * sy - voff[2]
                p = row + ((i - bi) * block + j - bj) * block - bk
                g = i * gx + j * gy
                for k in range(k0, k1):
                    if use_seen and not at(sf, g + k):
                        continue
                    keep = True
                    for x in range(n_q):
                        q = cams[x]
                        n_tested += 1
                        pq = p + k + q * per
                        e = at(pf, pq)
                        if e == 0:
                            r, c, vis = pixel(params[q], X, Y, (ilo[2] + k) * pitch)
                            e = np.uint32(_bit_of(r, c, ntw) + 1) if vis else UNSEEN
                            pf[np.uint64(pq)] = e
                        if e == UNSEEN:
                            keep = not carve_unseen
                        elif not _fg(bf, q * cam_words, e):
                            keep = False
                        if not keep:
                            cams[x] = cams[0]
                            cams[0] = q
                            break
                    if keep:  # occ starts empty: pages the hull misses stay untouched
                        flat[np.uint64(o + k)] = True
    return n_tested
