"""Numba kernels: cleanup's closing and opening on bit-packed boxes (private).

The cleanup of section 2.2 (:func:`volcap.skeleton.morphology.cleanup`) works on
the occupied box of a hull padded by empty voxels. Here that box is packed along
z into 64-bit words, ``nw`` words per (x, y) column, voxel z at bit z % 64 of
word z // 64: a 3x3x3 dilation or erosion is then an OR / AND of a word with its
neighbours and with itself shifted by one bit, 64 voxels per operation.
Components are found on the z-runs of set bits (``_label_kernel.components``).

The box's outer layer (one voxel on every side) must be empty on entry to the
morphology and stays empty (see the note above :func:`_cube_step`); bits at or
past the box's z extent are zero. Outside the box is background.

The grid is read eight bytes per load through an aligned uint64 view of its
bytes (:func:`box_bounds`, :func:`pack_box`); the whole grid has to be read once
to find its occupied box, so that read is the floor of the stage.
"""

from __future__ import annotations

import numpy as np

from volcap.jit import njit
from volcap.skeleton._label_kernel import components, ctz, paint_runs, zdown, zup

_ONE = np.uint64(1)
_TOP = np.uint64(63)
_ZERO = np.uint64(0)
#: Words OR-ed between two tests for a non-zero byte (1 KiB: a vectorised reduction).
_CHUNK = 128


@njit(cache=True, inline="always")
def _load8(words, i):
    """Bytes ``i:i + 8`` of ``words`` (uint64, little-endian) as one uint64."""
    w = i >> 3
    o = np.uint64(8 * (i & 7))
    v = words[w] >> o
    if o != _ZERO:
        v |= words[w + 1] << (np.uint64(64) - o)
    return v


@njit(cache=True, inline="always")
def _load8_bytes(f, pos):
    """Bytes ``f[pos:pos + 8]`` as one little-endian uint64, zero past the end of ``f``."""
    v = _ZERO
    for b in range(8):
        if pos + b < f.size:
            v |= np.uint64(f[pos + b]) << np.uint64(8 * b)
    return v


@njit(cache=True, inline="always")
def _byte_bits(v):
    """The 8 bytes of ``v`` as 8 bits (bit j set iff byte j is non-zero)."""
    # Fold every byte onto its lowest bit, then gather bit 8j to bit 56 + j by one
    # multiplication (the partial products land on distinct bits: no carries).
    v |= (v >> np.uint64(4)) & np.uint64(0x0F0F0F0F0F0F0F0F)
    v |= (v >> np.uint64(2)) & np.uint64(0x3333333333333333)
    v |= (v >> _ONE) & np.uint64(0x5555555555555555)
    v &= np.uint64(0x0101010101010101)
    return (v * np.uint64(0x0102040810204080)) >> np.uint64(56)


@njit(cache=True, inline="always")
def _chunk_or(words, i):
    """OR of ``words[i:i + _CHUNK]``."""
    # Unsigned indices: no negative-index wrap-around test, so the loop is vectorised.
    acc = _ZERO
    base = np.uint64(i)
    for j in range(_CHUNK):
        acc |= words[base + np.uint64(j)]
    return acc


@njit(cache=True)
def _any_between(f, words, k, p, q):
    """First non-zero byte of ``f[p:q]`` (``q`` if none)."""
    while p < q and (p < k or (p - k) & 7 != 0):
        if f[p]:
            return p
        p += 1
    if p >= q:
        return q
    i = (p - k) >> 3  # p >= k from here on, word-aligned
    qi = (q - k) >> 3
    while i + _CHUNK <= qi:
        if _chunk_or(words, i) != _ZERO:
            break
        i += _CHUNK
    while i < qi and words[i] == _ZERO:
        i += 1
    p = max(p, k + 8 * i)
    while p < q:
        if f[p]:
            return p
        p += 1
    return q


@njit(cache=True)
def _last_between(f, words, k, p, q):
    """Last non-zero byte of ``f[p:q]`` (``p - 1`` if none)."""
    while q > p and (q - 8 < k or (q - k) & 7 != 0):
        if f[q - 1]:
            return q - 1
        q -= 1
    if q <= p:
        return p - 1
    i = (q - k) >> 3  # words[:i] end at byte q
    pi = max(p - k + 7, 0) >> 3
    while i - _CHUNK >= pi:
        if _chunk_or(words, i - _CHUNK) != _ZERO:
            break
        i -= _CHUNK
    while i > pi and words[i - 1] == _ZERO:
        i -= 1
    q = min(q, k + 8 * i)
    while q > p:
        if f[q - 1]:
            return q - 1
        q -= 1
    return p - 1


@njit(cache=True)
def box_bounds(f, words, k, nx, ny, nz):
    """Occupied box ``(x0, x1, y0, y1, z0, z1)`` (half-open) of a C-ordered grid, all 0 if empty.

    ``f`` is the grid's bytes (``nx * ny * nz``, 0 = empty) and ``words`` the
    aligned uint64 view of ``f[k:]``. Every byte outside the box is read once;
    inside it, only as far as the box's faces need.
    """
    box = np.zeros(6, np.int64)
    n, slab = f.size, ny * nz
    first = _any_between(f, words, k, 0, n)
    if first == n:
        return box
    last = _last_between(f, words, k, first, n)
    x0, x1 = first // slab, last // slab + 1
    # y: each slab only below the lowest row found so far and above the highest.
    y0, y1 = ny, 0
    for x in range(x0, x1):
        s = x * slab
        p = _any_between(f, words, k, s, s + y0 * nz)
        if p < s + y0 * nz:
            y0 = (p - s) // nz
        q = _last_between(f, words, k, s + y1 * nz, s + slab)
        if q >= s + y1 * nz:
            y1 = (q - s) // nz + 1
    # z: OR of the rows inside the box (a vectorised byte loop).
    acc = np.zeros(nz, np.uint8)
    for x in range(x0, x1):
        for y in range(y0, y1):
            r = (x * ny + y) * nz
            row = f[r:r + nz]
            for z in range(nz):
                acc[z] |= row[z]
    z0, z1 = nz, 0
    for z in range(nz):
        if acc[z]:
            z0 = min(z0, z)
            z1 = z + 1
    box[0], box[1], box[2], box[3], box[4], box[5] = x0, x1, y0, y1, z0, z1
    return box


@njit(cache=True)
def pack_box(f, words, k, ny, nz, lo, hi, pad, nw):
    """Bits of the grid's box ``lo:hi`` at offset ``pad`` in a box of ``nw`` words per column.

    ``f``, ``words``, ``k`` as in :func:`box_bounds`; ``(ny, nz)`` the grid's last two sizes.
    """
    bx = hi[0] - lo[0] + 2 * pad
    by = hi[1] - lo[1] + 2 * pad
    p = np.zeros((bx, by, nw), np.uint64)
    nzb = hi[2] - lo[2]
    w0, b0 = pad >> 6, np.uint64(pad & 63)
    for x in range(lo[0], hi[0]):
        for y in range(lo[1], hi[1]):
            px, py = x - lo[0] + pad, y - lo[1] + pad
            r = (x * ny + y) * nz + lo[2]
            # Eight voxels per load from the aligned words; bytewise only at the grid's ends.
            fast = r >= k and ((r + nzb + 7 - k) >> 3) + 1 < words.size
            for j in range((nzb + 63) >> 6):
                # A whole word of the row in a register, then one store: a test per
                # byte group (data-dependent branches) costs more than the loads.
                acc = _ZERO
                for g in range(8):
                    z = 64 * j + 8 * g
                    if z >= nzb:
                        break
                    v = _load8(words, r + z - k) if fast else _load8_bytes(f, r + z)
                    if v == _ZERO:  # most of a body's box is empty
                        continue
                    v = _byte_bits(v)
                    if nzb - z < 8:  # the bytes past the box belong to other voxels
                        v &= (_ONE << np.uint64(nzb - z)) - _ONE
                    acc |= v << np.uint64(8 * g)
                p[px, py, w0 + j] |= acc << b0
                if b0 != _ZERO and w0 + j + 1 < nw:
                    p[px, py, w0 + j + 1] |= acc >> (np.uint64(64) - b0)
    return p


# The morphology below runs over the flat word array, x-slabs 1 .. bx - 2, with the
# neighbours at flat offsets +-1 (z, carrying bits between words), +-nw (y) and
# +-by*nw (x). Where such a neighbour wraps into another column (z across columns,
# y across x-rows) it is in the box's outer layer, and the outer slabs are not
# computed (left 0): that is exact when the box's outer layer is empty before and
# after, which cleanup's pad guarantees (a set never grows more than its closing
# radius past the occupied box; the pad is that radius + 2). Unsigned indices keep
# the loops free of negative-index tests, so they vectorise.


@njit(cache=True)
def _cube_step(p, dilate):
    """One 3x3x3 dilation (OR) or erosion (AND) of packed ``p``: z, y, then x passes."""
    n = p.size
    a = p.reshape(n)
    t = np.zeros(n, np.uint64)
    u = np.zeros(n, np.uint64)
    sy = np.uint64(p.shape[2])
    sx = np.uint64(p.shape[1]) * sy
    lo, hi = sx, np.uint64(n) - sx if n > 2 * p.shape[1] * p.shape[2] else sx
    if dilate:
        for i in range(lo, hi):
            w = a[i]
            t[i] = w | zup(w, a[i - _ONE]) | zdown(w, a[i + _ONE])
        for i in range(lo, hi):
            u[i] = t[i] | t[i - sy] | t[i + sy]
        for i in range(lo, hi):
            t[i] = u[i] | u[i - sx] | u[i + sx]
    else:
        for i in range(lo, hi):
            w = a[i]
            t[i] = w & zup(w, a[i - _ONE]) & zdown(w, a[i + _ONE])
        for i in range(lo, hi):
            u[i] = t[i] & t[i - sy] & t[i + sy]
        for i in range(lo, hi):
            t[i] = u[i] & u[i - sx] & u[i + sx]
    return t.reshape(p.shape)


@njit(cache=True)
def close26(p, r):
    """Closing by the 3x3x3 cube iterated ``r`` times (``r`` dilations, then ``r`` erosions)."""
    out = p
    for _ in range(r):
        out = _cube_step(out, True)
    for _ in range(r):
        out = _cube_step(out, False)
    return out


@njit(cache=True)
def open26(p):
    """Opening by the 3x3x3 cube (one erosion, then one dilation)."""
    return _cube_step(_cube_step(p, False), True)


@njit(cache=True)
def open6(p):
    """Opening by the 6-connected cross (one erosion, then one dilation)."""
    n = p.size
    a = p.reshape(n)
    e = np.zeros(n, np.uint64)
    d = np.zeros(n, np.uint64)
    sy = np.uint64(p.shape[2])
    sx = np.uint64(p.shape[1]) * sy
    lo, hi = sx, np.uint64(n) - sx if n > 2 * p.shape[1] * p.shape[2] else sx
    for i in range(lo, hi):
        w = a[i]
        e[i] = (w & zup(w, a[i - _ONE]) & zdown(w, a[i + _ONE]) & a[i - sy] & a[i + sy]
                & a[i - sx] & a[i + sx])
    for i in range(lo, hi):
        w = e[i]
        d[i] = (w | zup(w, e[i - _ONE]) | zdown(w, e[i + _ONE]) | e[i - sy] | e[i + sy]
                | e[i - sx] | e[i + sx])
    return d.reshape(p.shape)


def _window_masks():
    """4x4x4 window bit ``16 dx + 4 dy + dz``: the bits not at dz = 0, dz = 3, dy = 0, dy = 3."""
    d = np.arange(64)
    return tuple(np.uint64(sum(1 << int(i) for i in d[keep])) for keep in
                 (d % 4 != 0, d % 4 != 3, d // 4 % 4 != 0, d // 4 % 4 != 3))


_NOT_Z0, _NOT_Z3, _NOT_Y0, _NOT_Y3 = _window_masks()


@njit(cache=True, inline="always")
def _grow4(m):
    """3x3x3 dilation of a 4x4x4 window mask (clipped to the window)."""
    m |= ((m << _ONE) & _NOT_Z0) | ((m >> _ONE) & _NOT_Z3)
    m |= ((m << np.uint64(4)) & _NOT_Y0) | ((m >> np.uint64(4)) & _NOT_Y3)
    return m | (m << np.uint64(16)) | (m >> np.uint64(16))


@njit(cache=True)
def _window(p, x0, y0, z0):
    """The 4x4x4 bits of packed ``p`` from voxel (x0, y0, z0) as one window mask."""
    m = _ZERO
    w, o = z0 >> 6, np.uint64(z0 & 63)
    for dx in range(4):
        for dy in range(4):
            v = p[x0 + dx, y0 + dy, w] >> o
            if o > np.uint64(60) and w + 1 < p.shape[2]:
                v |= p[x0 + dx, y0 + dy, w + 1] << (np.uint64(64) - o)
            m |= (v & np.uint64(15)) << np.uint64(16 * dx + 4 * dy)
    return m


@njit(cache=True)
def _deletions_keep_count(out, dropped, comp, start, stop, colptr, n_comp):
    """Whether deleting the ``dropped`` pieces provably kept the number of components.

    A sufficient test, piece by piece: the piece's 26-neighbours left in ``out``
    are not empty and are connected to each other inside the 4x4x4 window around
    the piece. Then every component keeps a voxel, and a path through the piece
    can go round it, so ``out`` has as many components as ``out`` plus the pieces
    (the pieces are distinct components of the removed set, never adjacent to
    each other). False when a piece fails or does not fit in a window (bounding
    box wider than 2 voxels): the caller then counts.
    """
    bx, by, nw = out.shape
    big = 1 << 40
    lo = np.full((n_comp, 3), big, np.int64)
    hi = np.full((n_comp, 3), -1, np.int64)
    for c in range(bx * by):
        x, y = c // by, c % by
        for i in range(colptr[c], colptr[c + 1]):
            q = comp[i]
            if dropped[q]:
                for a, v0, v1 in ((0, x, x), (1, y, y), (2, start[i], stop[i] - 1)):
                    lo[q, a] = min(lo[q, a], v0)
                    hi[q, a] = max(hi[q, a], v1)
    for q in range(n_comp):
        if dropped[q]:
            if hi[q, 0] - lo[q, 0] > 1 or hi[q, 1] - lo[q, 1] > 1 or hi[q, 2] - lo[q, 2] > 1:
                return False
            if lo[q, 0] < 1 or lo[q, 1] < 1 or lo[q, 2] < 1 or lo[q, 0] + 3 > bx \
                    or lo[q, 1] + 3 > by or lo[q, 2] + 3 > 64 * nw:
                return False
    piece = np.zeros(n_comp, np.uint64)
    for c in range(bx * by):
        x, y = c // by, c % by
        for i in range(colptr[c], colptr[c + 1]):
            q = comp[i]
            if dropped[q]:
                for z in range(start[i], stop[i]):
                    b = 16 * (x - lo[q, 0] + 1) + 4 * (y - lo[q, 1] + 1) + z - lo[q, 2] + 1
                    piece[q] |= _ONE << np.uint64(b)
    for q in range(n_comp):
        if not dropped[q]:
            continue
        around = _window(out, lo[q, 0] - 1, lo[q, 1] - 1, lo[q, 2] - 1)
        touch = _grow4(piece[q]) & around
        if touch == _ZERO:
            return False  # the piece was a whole component
        reach = touch & (~touch + _ONE)
        while True:
            more = _grow4(reach) & around
            if more == reach:
                break
            reach = more
        if touch & ~reach != _ZERO:
            return False
    return True


@njit(cache=True)
def auto_opening(closed, opened, pitch3, max_m3):
    """``opened`` plus the 26-connected pieces of ``closed & ~opened`` larger than ``max_m3``.

    Returns
    -------
    removed : bool
        Whether the opening removed anything (if not, the result is ``closed``).
    same_count : bool
        Proven that the result has as many components as ``closed``
        (:func:`_deletions_keep_count`); False means not proven, not different.
    out : packed array
    """
    removed = closed & ~opened
    if not removed.any():
        return False, True, closed
    comp, sizes, start, stop, colptr = components(removed)
    keep = np.empty(sizes.size, np.bool_)
    for c in range(sizes.size):
        # The same float expression as ``np.bincount(lab) * pitch ** 3 > max_m3``.
        keep[c] = np.float64(sizes[c]) * pitch3 > max_m3
    out = opened.copy()
    paint_runs(out, keep, comp, start, stop, colptr)
    same = _deletions_keep_count(out, ~keep, comp, start, stop, colptr, sizes.size)
    return True, same, out


@njit(cache=True)
def paint(out, p, ox, oy, oz):
    """Set ``out[ox + x, oy + y, oz + z]`` for every set bit of packed ``p`` (``out`` all False)."""
    bx, by, nw = p.shape
    for x in range(bx):
        for y in range(by):
            for k in range(nw):
                w = p[x, y, k]
                while w != _ZERO:
                    # One run of set bits of this word at a time.
                    s = ctz(w)
                    rest = ~(w >> np.uint64(s))
                    n = 64 - s if rest == _ZERO else ctz(rest)
                    z = oz + 64 * k + s
                    for i in range(n):
                        out[ox + x, oy + y, z + i] = True
                    if s + n == 64:
                        break
                    w &= ~((_ONE << np.uint64(s + n)) - _ONE)
