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
def _pixel(P, X, Y, Z):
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
                    if _pixel(params[q], X, Y, Z)[2]:
                        c += 1
                count[i, j, k] = c
    return count


@njit(parallel=True, cache=True)
def footprints(P, ilo, shape, pitch, block, fine, tile):
    """Per block of ``fine`` voxels: tile rectangle of the pixels its voxel centres hit.

    Returns ``rect (rows, 4) int32`` = tile row0, row1, col0, col1 (inclusive; row0 = -1
    when no voxel centre of the block is seen) and ``n_unseen (rows,) int32``, the
    centres the camera does not see. Row ``b * per + s`` (``per = (block // fine) **
    3``) is fine block ``s`` (x, y, z order) of coarse block ``b``, so ``fine == block``
    gives the coarse blocks' table; fine blocks past the grid's edge hold no voxel and
    get ``row0 = -1`` and no unseen voxel.
    """
    nbx = (shape[0] + block - 1) // block
    nby = (shape[1] + block - 1) // block
    nbz = (shape[2] + block - 1) // block
    pa = block // fine
    per = pa * pa * pa
    rect = np.empty((nbx * nby * nbz * per, 4), np.int32)
    n_unseen = np.zeros(nbx * nby * nbz * per, np.int32)
    for b in prange(nbx * nby * nbz):
        for s in range(per):
            i0 = (b // (nby * nbz) * pa + s // (pa * pa)) * fine
            j0 = ((b // nbz) % nby * pa + (s // pa) % pa) * fine
            k0 = (b % nbz * pa + s % pa) * fine
            r0 = 1 << 30
            r1 = -1
            c0 = 1 << 30
            c1 = -1
            nu = 0
            for i in range(i0, min(i0 + fine, shape[0])):
                X = (ilo[0] + i) * pitch
                for j in range(j0, min(j0 + fine, shape[1])):
                    Y = (ilo[1] + j) * pitch
                    for k in range(k0, min(k0 + fine, shape[2])):
                        Z = (ilo[2] + k) * pitch
                        r, c, seen = _pixel(P, X, Y, Z)
                        if seen:
                            r0 = min(r0, r)
                            r1 = max(r1, r)
                            c0 = min(c0, c)
                            c1 = max(c1, c)
                        else:
                            nu += 1
            g = b * per + s
            if r1 < 0:
                rect[g, 0] = -1
                rect[g, 1] = -1
                rect[g, 2] = -1
                rect[g, 3] = -1
            else:
                rect[g, 0] = r0 // tile
                rect[g, 1] = r1 // tile
                rect[g, 2] = c0 // tile
                rect[g, 3] = c1 // tile
            n_unseen[g] = nu
    return rect, n_unseen


@njit(cache=True)
def tile_tables_words(words, height, tile_rows, sats, q):
    """Camera ``q``'s summed-area tables of 'any foreground' and 'all foreground' tiles.

    ``words`` is the mask viewed as ``(height, width // 8) uint64`` (one word = 8 pixels
    of a row = one tile column), the fast path for widths divisible by 8. A tile has
    foreground iff the OR of its words is not 0 and is all foreground iff their AND has
    every byte 1; both run over whole rows of words, which the compiler vectorises.
    Writes ``sats[q, :, :, 0]`` (any) and ``sats[q, :, :, 1]`` (all), rows ``0..nty``,
    columns ``0..ntx`` (the rest of a table padded for a larger camera is not touched);
    the two side by side, so a block's tests read the same cache lines.
    """
    nty = (height + tile_rows - 1) // tile_rows
    ntx = words.shape[1]
    full = np.uint64(0x0101010101010101)
    ors = np.empty(ntx, np.uint64)
    ands = np.empty(ntx, np.uint64)
    for c in range(ntx + 1):
        sats[q, 0, c, 0] = 0
        sats[q, 0, c, 1] = 0
    for tr in range(nty):
        r0 = tr * tile_rows
        for c in range(ntx):
            ors[c] = words[r0, c]
            ands[c] = words[r0, c]
        for r in range(r0 + 1, min(r0 + tile_rows, height)):
            for c in range(ntx):
                w = words[r, c]
                ors[c] |= w
                ands[c] &= w
        sats[q, tr + 1, 0, 0] = 0
        sats[q, tr + 1, 0, 1] = 0
        acc_any = 0
        acc_all = 0
        for c in range(ntx):
            acc_any += 1 if ors[c] != 0 else 0
            acc_all += 1 if ands[c] == full else 0
            sats[q, tr + 1, c + 1, 0] = sats[q, tr, c + 1, 0] + acc_any
            sats[q, tr + 1, c + 1, 1] = sats[q, tr, c + 1, 1] + acc_all


@njit(cache=True)
def tile_tables_bytes(mask, tile, sats, q):
    """As :func:`tile_tables_words` for any width (``mask`` uint8, square tiles)."""
    h, w = mask.shape
    nty = (h + tile - 1) // tile
    ntx = (w + tile - 1) // tile
    cnt = np.zeros((nty, ntx), np.int32)
    for r in range(h):
        tr = r // tile
        for c in range(w):
            if mask[r, c] != 0:
                cnt[tr, c // tile] += 1
    for c in range(ntx + 1):
        sats[q, 0, c, 0] = 0
        sats[q, 0, c, 1] = 0
    for tr in range(nty):
        rows = min(tile, h - tr * tile)
        sats[q, tr + 1, 0, 0] = 0
        sats[q, tr + 1, 0, 1] = 0
        acc_any = 0
        acc_all = 0
        for tc in range(ntx):
            cols = min(tile, w - tc * tile)
            acc_any += 1 if cnt[tr, tc] > 0 else 0
            acc_all += 1 if cnt[tr, tc] == rows * cols else 0
            sats[q, tr + 1, tc + 1, 0] = sats[q, tr, tc + 1, 0] + acc_any
            sats[q, tr + 1, tc + 1, 1] = sats[q, tr, tc + 1, 1] + acc_all


@njit(cache=True, inline="always")
def _at(a, i):
    """``a[i]`` of a flat array for an index known to be in range: an unsigned index
    skips numba's negative-index wrap-around (measured: the block tests ran 2.3x faster
    on flat arrays with unsigned indices than on 3- and 4-d indexing)."""
    return a[np.uint64(i)]


@njit(cache=True, inline="always")
def _verdict(rect, o, nu, sats, row0, width, carve_unseen):
    """0: the block dies at this camera; 1: its voxels need the per-voxel test; 2: kept.

    ``rect[o:o + 4]`` is the block's footprint in this camera (flat tables), ``sats``
    the flat tables of :func:`tile_tables_words`, whose rows for this camera start at
    row ``row0`` and are ``width`` entries long. A block dies when no voxel centre of it
    is seen and unseen voxels are carved, or when its footprint holds no foreground
    and its unseen voxels (if any) are carved. It is kept without per-voxel tests when
    no voxel of it is seen and unseen voxels are kept, or when it is fully seen and its
    footprint is entirely foreground.
    """
    r0 = np.int64(_at(rect, o))
    if r0 < 0:
        return 0 if carve_unseen else 2
    r1 = np.int64(_at(rect, o + 1)) + 1
    c0 = np.int64(_at(rect, o + 2))
    c1 = np.int64(_at(rect, o + 3)) + 1
    i00 = ((row0 + r0) * width + c0) * 2
    i01 = ((row0 + r0) * width + c1) * 2
    i10 = ((row0 + r1) * width + c0) * 2
    i11 = ((row0 + r1) * width + c1) * 2
    n_any = (np.int64(_at(sats, i11)) - _at(sats, i01)) - _at(sats, i10) + _at(sats, i00)
    if n_any == 0:
        return 0 if (carve_unseen or nu == 0) else 1
    if nu == 0:
        n_all = ((np.int64(_at(sats, i11 + 1)) - _at(sats, i01 + 1)) - _at(sats, i10 + 1)
                 + _at(sats, i00 + 1))
        if n_all == (r1 - r0) * (c1 - c0):
            return 2
    return 1


@njit(cache=True)
def classify_blocks(state, rect, n_unseen, sats, carve_unseen):
    """Kill blocks that one camera rejects; flag those that need per-voxel tests.

    ``rect (blocks, cameras, 4)`` and ``n_unseen (blocks, cameras)`` are the footprint
    tables of :func:`footprints` side by side, ``sats`` the tables of
    :func:`tile_tables_words`. ``state[b]`` (uint8, updated in place) becomes 0 for a
    dead block (:func:`_verdict`); a block's cameras are tested in turn until one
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
            v = _verdict(rf, (b * n_cams + q) * 4, n_unseen[b, q], sf, q * h1, w1,
                         carve_unseen)
            if v == 0:
                state[b] = 0
                need[b, :] = 0
                break
            if v == 1:
                need[b, q] = 1
    return need


@njit(cache=True, inline="always")
def _kills(rect, o, nu, sats, row0, width, carve_unseen):
    """1 when :func:`_verdict` is 0, computed without branches (the outcome is a coin
    toss on noisy masks, which a branch would mispredict half the time)."""
    r0 = np.int64(_at(rect, o))
    seen = r0 >= 0
    r0 = max(r0, 0)  # an unseen block's rectangle is all -1: read row and column 0
    r1 = max(np.int64(_at(rect, o + 1)) + 1, 0)
    c0 = max(np.int64(_at(rect, o + 2)), 0)
    c1 = max(np.int64(_at(rect, o + 3)) + 1, 0)
    i00 = ((row0 + r0) * width + c0) * 2
    i01 = ((row0 + r0) * width + c1) * 2
    i10 = ((row0 + r1) * width + c0) * 2
    i11 = ((row0 + r1) * width + c1) * 2
    n_any = (np.int64(_at(sats, i11)) - _at(sats, i01)) - _at(sats, i10) + _at(sats, i00)
    return np.int64((n_any == 0) & (carve_unseen | ((nu == 0) & seen)))


@njit(cache=True)
def classify_fine(alive, need, rect, n_unseen, sats, carve_unseen, per):
    """:func:`classify_blocks` for the fine blocks inside the live coarse blocks.

    Fine block ``f = a * per + s`` is block ``s`` (x, y, z order) of coarse block
    ``alive[a]``; ``rect``/``n_unseen`` are the fine footprints of :func:`footprints`
    (``per`` rows per coarse block, cameras side by side). A coarse block that a
    camera keeps as a whole (``need == 0``) keeps its fine blocks too. Inside each
    coarse block the cameras take turns on the fine blocks still alive (most die at
    the first camera on noisy masks), starting with the camera that killed most in the
    previous coarse block; only the survivors get the full test that says which
    cameras must test their voxels. Returns ``(live, todo)``: the fine blocks that no
    camera kills, and per live block and camera 1 when its voxels need the per-voxel
    test (``todo (len(live), cameras) uint8``).
    """
    n_cams = need.shape[1]
    h1, w1 = sats.shape[1], sats.shape[2]
    rf = rect.reshape(-1)
    sf = sats.reshape(-1)
    uf = n_unseen.reshape(-1)
    live = np.empty(alive.shape[0] * per, np.int64)
    todo = np.empty((alive.shape[0] * per, n_cams), np.uint8)
    surv = np.empty(per, np.int64)
    n = 0
    first = 0
    for a in range(alive.shape[0]):
        b = alive[a]
        for s in range(per):
            surv[s] = s
        n_s = per
        best = -1
        best_q = first
        for t in range(n_cams):
            q = first + t
            if q >= n_cams:
                q -= n_cams
            if need[b, q] == 0:
                continue
            m = 0
            for x in range(n_s):
                s = surv[x]
                g = (b * per + s) * n_cams + q
                surv[m] = s
                m += 1 - _kills(rf, g * 4, _at(uf, g), sf, q * h1, w1, carve_unseen)
            if n_s - m > best:
                best = n_s - m
                best_q = q
            n_s = m
            if n_s == 0:
                break
        first = best_q
        for x in range(n_s):
            s = surv[x]
            for q in range(n_cams):
                g = (b * per + s) * n_cams + q
                v = 2
                if need[b, q] != 0:
                    v = _verdict(rf, g * 4, _at(uf, g), sf, q * h1, w1, carve_unseen)
                todo[n, q] = v & 1
            live[n] = a * per + s
            n += 1
    return live[:n].copy(), todo[:n].copy()


# In the kernels below ``shape`` is the full grid's shape (it defines the block
# numbering) and ``occ`` holds the sub-box starting at voxel ``voff`` of the grid.
# They are serial on purpose: a frame is ~3 ms of work, and on a loaded 2-core
# machine OpenMP's barriers made the parallel version 10-20x slower (measured:
# 45 ms parallel vs 3.3 ms serial with another process busy).
#
# ``pixels[slots[b], q]`` holds, for camera ``q`` and coarse block ``b``, the pixel of
# each voxel centre of the block: 0 = not projected yet, UNSEEN = the camera does not
# see it, otherwise ``row * width + col + 1``. A centre is projected the first time a
# frame tests it and looked up afterwards; the projection is the same, so is the pixel.
# The voxels of each fine block are adjacent in the row (``lay_ij``, ``lay_k``), so
# testing one reads one cache line of the table rather than one per voxel row.

UNSEEN = np.uint32(0xFFFFFFFF)


@njit(cache=True, inline="always")
def _block_box(b, shape, block):
    """Voxel index ranges (i0, i1, j0, j1, k0, k1) of coarse block ``b``."""
    nby = (shape[1] + block - 1) // block
    nbz = (shape[2] + block - 1) // block
    i0 = b // (nby * nbz) * block
    j0 = (b // nbz) % nby * block
    k0 = b % nbz * block
    return (i0, min(i0 + block, shape[0]), j0, min(j0 + block, shape[1]),
            k0, min(k0 + block, shape[2]))


@njit(cache=True, inline="always")
def _fine_box(b, s, shape, block, fine):
    """Voxel index ranges (i0, i1, j0, j1, k0, k1) of fine block ``s`` of coarse block ``b``."""
    pa = block // fine
    nby = (shape[1] + block - 1) // block
    nbz = (shape[2] + block - 1) // block
    i0 = (b // (nby * nbz) * pa + s // (pa * pa)) * fine
    j0 = ((b // nbz) % nby * pa + (s // pa) % pa) * fine
    k0 = (b % nbz * pa + s % pa) * fine
    return (i0, min(i0 + fine, shape[0]), j0, min(j0 + fine, shape[1]),
            k0, min(k0 + fine, shape[2]))


@njit(cache=True, inline="always")
def _fill_box(occ, voff, box, seen, use_seen):
    """Set the voxels of ``box`` (those of them ``seen`` marks when ``use_seen``)."""
    i0, i1, j0, j1, k0, k1 = box
    for i in range(i0, i1):
        for j in range(j0, j1):
            for k in range(k0, k1):
                occ[i - voff[0], j - voff[1], k - voff[2]] = seen[i, j, k] if use_seen else True


@njit(cache=True, inline="always")
def _carve_box(occ, voff, box, corner, block, P, mask, pixels, row, lay_ij, lay_k, ilo, pitch,
               carve_unseen):
    """Per-voxel test of the still occupied voxels of ``box`` (inside the coarse block
    whose first voxel is ``corner``) against one camera; ``pixels[row:row + block**3]``
    (flat) is that block's row of the pixel table, voxel (i, j, k) of the block at
    ``lay_ij[i * block + j] + lay_k[k]``. Returns the number of voxels tested and the
    number still occupied after the test."""
    i0, i1, j0, j1, k0, k1 = box
    width = np.int64(P[22])
    sy = occ.shape[2]
    sx = occ.shape[1] * sy
    flat = occ.reshape(-1)
    n_tested = 0
    n_left = 0
    for i in range(i0, i1):
        X = (ilo[0] + i) * pitch
        for j in range(j0, j1):
            Y = (ilo[1] + j) * pitch
            o = (i - voff[0]) * sx + (j - voff[1]) * sy - voff[2]
            p = row + _at(lay_ij, (i - corner[0]) * block + j - corner[1])
            for k in range(k0, k1):
                if not _at(flat, o + k):
                    continue
                n_tested += 1
                pk = p + _at(lay_k, k - corner[2])
                e = _at(pixels, pk)
                if e == 0:
                    r, c, seen = _pixel(P, X, Y, (ilo[2] + k) * pitch)
                    e = np.uint32(r * width + c + 1) if seen else UNSEEN
                    pixels[np.uint64(pk)] = e
                if e == UNSEEN:
                    if carve_unseen:
                        flat[np.uint64(o + k)] = False
                        continue
                elif _at(mask, np.int64(e) - 1) == 0:
                    flat[np.uint64(o + k)] = False
                    continue
                n_left += 1
    return n_tested, n_left


@njit(cache=True)
def fill_blocks(occ, voff, shape, blocks, block, seen, use_seen):
    """Set the voxels of the listed blocks (``seen`` as in :func:`_fill_box`)."""
    for n in range(blocks.shape[0]):
        _fill_box(occ, voff, _block_box(blocks[n], shape, block), seen, use_seen)


@njit(cache=True)
def carve_blocks(occ, voff, shape, blocks, P, mask, ilo, pitch, block, carve_unseen, q, slots,
                 pixels, lay_ij, lay_k):
    """Per-voxel test of the listed blocks against camera ``q`` (``mask`` flat uint8).

    Returns the number of voxel centres tested.
    """
    n_tested = 0
    corner = np.empty(3, np.int64)
    n_cams, per = pixels.shape[1], pixels.shape[2]
    flat = pixels.reshape(-1)
    for n in range(blocks.shape[0]):
        b = blocks[n]
        box = _block_box(b, shape, block)
        corner[0], corner[1], corner[2] = box[0], box[2], box[4]
        n_tested += _carve_box(occ, voff, box, corner, block, P, mask, flat,
                               (slots[b] * n_cams + q) * per, lay_ij, lay_k, ilo, pitch,
                               carve_unseen)[0]
    return n_tested


@njit(cache=True)
def fill_fine(occ, voff, shape, alive, live, block, fine, seen, use_seen):
    """Set every voxel of the live fine blocks (see :func:`classify_fine`).

    Returns each one's voxel box and the first voxel of its coarse block, ``(len(live),
    9) int64``, for :func:`carve_fine` (which would otherwise redo the divisions once
    per camera).
    """
    per = (block // fine) ** 3
    boxes = np.empty((live.shape[0], 9), np.int64)
    for t in range(live.shape[0]):
        f = live[t]
        b = alive[f // per]
        box = _fine_box(b, f % per, shape, block, fine)
        cb = _block_box(b, shape, block)
        boxes[t, 0], boxes[t, 1], boxes[t, 2], boxes[t, 3], boxes[t, 4], boxes[t, 5] = box
        boxes[t, 6], boxes[t, 7], boxes[t, 8] = cb[0], cb[2], cb[4]
        _fill_box(occ, voff, box, seen, use_seen)
    return boxes


@njit(cache=True)
def carve_fine(occ, voff, alive, live, boxes, todo, empty, P, mask, ilo, pitch, block, fine,
               carve_unseen, q, slots, pixels, lay_ij, lay_k):
    """:func:`carve_blocks` over the live fine blocks whose ``todo[:, q]`` is set
    (``boxes`` from :func:`fill_fine`).

    ``empty`` (uint8 per live fine block, updated) marks those left without an occupied
    voxel by the cameras before, which later cameras skip: with segmentation noise most
    of them are speckle that the first camera testing them removes, and touching their
    voxels again would be a cache miss each in the grid."""
    per = (block // fine) ** 3
    n_cams, row_len = pixels.shape[1], pixels.shape[2]
    flat = pixels.reshape(-1)
    n_tested = 0
    for t in range(live.shape[0]):
        if todo[t, q] == 0 or empty[t] != 0:
            continue
        box = (boxes[t, 0], boxes[t, 1], boxes[t, 2], boxes[t, 3], boxes[t, 4], boxes[t, 5])
        row = (slots[alive[live[t] // per]] * n_cams + q) * row_len
        tested, left = _carve_box(occ, voff, box, boxes[t, 6:], block, P, mask, flat, row,
                                  lay_ij, lay_k, ilo, pitch, carve_unseen)
        n_tested += tested
        if left == 0:
            empty[t] = 1
    return n_tested
