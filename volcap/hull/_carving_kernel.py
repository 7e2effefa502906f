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
def _sat(a):
    h, w = a.shape
    s = np.zeros((h + 1, w + 1), np.int32)
    for r in range(h):
        acc = 0
        for c in range(w):
            acc += a[r, c]
            s[r + 1, c + 1] = s[r, c + 1] + acc
    return s


@njit(cache=True)
def tile_tables_words(words, height, tile_rows):
    """Summed-area tables of 'any foreground' and 'all foreground' per 8x``tile_rows`` tile.

    ``words`` is the mask viewed as ``(height, width // 8) uint64`` (one word = 8 pixels
    of a row = one tile column), the fast path for widths divisible by 8.
    """
    nty = (height + tile_rows - 1) // tile_rows
    ntx = words.shape[1]
    full = np.uint64(0x0101010101010101)
    anyc = np.zeros((nty, ntx), np.int32)
    allc = np.zeros((nty, ntx), np.int32)
    for r in range(height):
        tr = r // tile_rows
        for c in range(ntx):
            w = words[r, c]
            if w != 0:
                anyc[tr, c] += 1
                if w == full:
                    allc[tr, c] += 1
    any_t = np.zeros((nty, ntx), np.int32)
    all_t = np.zeros((nty, ntx), np.int32)
    for tr in range(nty):
        rows = min(tile_rows, height - tr * tile_rows)
        for c in range(ntx):
            any_t[tr, c] = 1 if anyc[tr, c] > 0 else 0
            all_t[tr, c] = 1 if allc[tr, c] == rows else 0
    return _sat(any_t), _sat(all_t)


@njit(cache=True)
def tile_tables_bytes(mask, tile):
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
    any_t = np.zeros((nty, ntx), np.int32)
    all_t = np.zeros((nty, ntx), np.int32)
    for tr in range(nty):
        rows = min(tile, h - tr * tile)
        for tc in range(ntx):
            cols = min(tile, w - tc * tile)
            any_t[tr, tc] = 1 if cnt[tr, tc] > 0 else 0
            all_t[tr, tc] = 1 if cnt[tr, tc] == rows * cols else 0
    return _sat(any_t), _sat(all_t)


@njit(cache=True, inline="always")
def _verdict(rect, b, nu, sat_any, sat_all, carve_unseen):
    """0: block ``b`` dies; 1: its voxels need the per-voxel test; 2: kept as a whole.

    A block dies when no voxel centre of it is seen and unseen voxels are carved, or
    when its footprint holds no foreground and its unseen voxels (if any) are carved.
    It is kept without per-voxel tests when no voxel of it is seen and unseen voxels
    are kept, or when it is fully seen and its footprint is entirely foreground.
    """
    r0 = np.int64(rect[b, 0])
    if r0 < 0:
        return 0 if carve_unseen else 2
    r1 = np.int64(rect[b, 1]) + 1
    c0 = np.int64(rect[b, 2])
    c1 = np.int64(rect[b, 3]) + 1
    n_any = sat_any[r1, c1] - sat_any[r0, c1] - sat_any[r1, c0] + sat_any[r0, c0]
    if n_any == 0:
        return 0 if (carve_unseen or nu == 0) else 1
    if nu == 0:
        n_all = sat_all[r1, c1] - sat_all[r0, c1] - sat_all[r1, c0] + sat_all[r0, c0]
        if n_all == (r1 - r0) * (c1 - c0):
            return 2
    return 1


@njit(cache=True)
def classify_blocks(state, rect, n_unseen, sat_any, sat_all, carve_unseen):
    """Kill blocks that one camera rejects; flag those that need per-voxel tests.

    ``state[b]`` (uint8, updated in place) is 0 for a dead block (:func:`_verdict`).
    Returns ``need`` (uint8 per block): 1 when the block's voxels must be tested
    against this camera; 0 for dead blocks and for blocks kept as a whole.
    """
    nb = state.shape[0]
    need = np.zeros(nb, np.uint8)
    for b in range(nb):
        if state[b] == 0:
            continue
        v = _verdict(rect, b, n_unseen[b], sat_any, sat_all, carve_unseen)
        if v == 0:
            state[b] = 0
        elif v == 1:
            need[b] = 1
    return need


@njit(cache=True)
def classify_fine(fstate, live, alive, need, rect, n_unseen, sat_any, sat_all, carve_unseen,
                  per):
    """:func:`classify_blocks` for the fine blocks inside the live coarse blocks.

    Fine block ``f = a * per + s`` is block ``s`` (x, y, z order) of coarse block
    ``alive[a]``; ``live`` lists the fine blocks still alive and ``fstate`` (uint8)
    marks them; ``rect``/``n_unseen`` are the fine footprints of
    :func:`footprints`, ``per`` rows per coarse block, so a coarse block's rows
    are adjacent in memory. A coarse block this camera keeps as a whole
    (``need == 0``) keeps its fine blocks too. Returns ``(live, todo)``: the fine
    blocks still alive after this camera and those whose voxels it must test. Each
    camera after the first visits only the survivors: with segmentation noise most
    fine blocks die at the first camera.
    """
    n = live.shape[0]
    out = np.empty(n, np.int64)
    todo = np.empty(n, np.int64)
    n_out = 0
    n_todo = 0
    # ``live`` in order, coarse block by coarse block: one division per coarse block
    # instead of two per fine block (the first camera sees every fine block).
    t = 0
    while t < n:
        a = live[t] // per
        b = alive[a]
        base = b * per - a * per  # row of fine block f in the footprint table: base + f
        end = (a + 1) * per
        while t < n and live[t] < end:
            f = live[t]
            t += 1
            v = 2
            if need[b] != 0:
                g = base + f
                v = _verdict(rect, g, n_unseen[g], sat_any, sat_all, carve_unseen)
            if v == 0:
                fstate[f] = 0
                continue
            out[n_out] = f
            n_out += 1
            if v == 1:
                todo[n_todo] = f
                n_todo += 1
    return out[:n_out].copy(), todo[:n_todo].copy()


# In the kernels below ``shape`` is the full grid's shape (it defines the block
# numbering) and ``occ`` holds the sub-box starting at voxel ``voff`` of the grid.
# They are serial on purpose: a frame is ~3 ms of work, and on a loaded 2-core
# machine OpenMP's barriers made the parallel version 10-20x slower (measured:
# 45 ms parallel vs 3.3 ms serial with another process busy).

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
def _fill_box(occ, voff, box):
    i0, i1, j0, j1, k0, k1 = box
    for i in range(i0, i1):
        for j in range(j0, j1):
            for k in range(k0, k1):
                occ[i - voff[0], j - voff[1], k - voff[2]] = True


@njit(cache=True, inline="always")
def _carve_box(occ, voff, box, P, mask, ilo, pitch, carve_unseen):
    """Per-voxel test of the still occupied voxels of ``box``; returns the number projected."""
    i0, i1, j0, j1, k0, k1 = box
    n_projected = 0
    for i in range(i0, i1):
        X = (ilo[0] + i) * pitch
        oi = i - voff[0]
        for j in range(j0, j1):
            Y = (ilo[1] + j) * pitch
            oj = j - voff[1]
            for k in range(k0, k1):
                ok = k - voff[2]
                if not occ[oi, oj, ok]:
                    continue
                Z = (ilo[2] + k) * pitch
                n_projected += 1
                r, c, seen = _pixel(P, X, Y, Z)
                if seen:
                    if mask[r, c] == 0:
                        occ[oi, oj, ok] = False
                elif carve_unseen:
                    occ[oi, oj, ok] = False
    return n_projected


@njit(cache=True)
def fill_blocks(occ, voff, shape, blocks, block):
    for n in range(blocks.shape[0]):
        _fill_box(occ, voff, _block_box(blocks[n], shape, block))


@njit(cache=True)
def carve_blocks(occ, voff, shape, blocks, P, mask, ilo, pitch, block, carve_unseen):
    """Per-voxel test of the listed blocks against one camera's mask (uint8).

    Returns the number of voxel centres projected.
    """
    n_projected = 0
    for n in range(blocks.shape[0]):
        n_projected += _carve_box(occ, voff, _block_box(blocks[n], shape, block), P, mask, ilo,
                                  pitch, carve_unseen)
    return n_projected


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


@njit(cache=True)
def fill_fine(occ, voff, shape, alive, fstate, block, fine):
    """Set every voxel of the live fine blocks (``fstate``, see :func:`classify_fine`)."""
    per = (block // fine) ** 3
    for f in range(fstate.shape[0]):
        if fstate[f] != 0:
            _fill_box(occ, voff, _fine_box(alive[f // per], f % per, shape, block, fine))


@njit(cache=True)
def carve_fine(occ, voff, shape, alive, todo, fstate, P, mask, ilo, pitch, block, fine,
               carve_unseen):
    """:func:`carve_blocks` over the fine blocks ``todo`` still alive in ``fstate``."""
    per = (block // fine) ** 3
    n_projected = 0
    for t in range(todo.shape[0]):
        f = todo[t]
        if fstate[f] != 0:
            n_projected += _carve_box(occ, voff, _fine_box(alive[f // per], f % per, shape,
                                                           block, fine),
                                      P, mask, ilo, pitch, carve_unseen)
    return n_projected
