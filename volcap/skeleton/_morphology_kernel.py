"""Numba kernels: bit-packed closing, opening and 26-connected components (private).

The cleanup of section 2.2 (:func:`volcap.skeleton.morphology.cleanup`) works on
the occupied box of a hull padded by empty voxels. Here that box is packed along
z into 64-bit words, ``nw`` words per (x, y) column, voxel z at bit z % 64 of
word z // 64: a 3x3x3 dilation or erosion is then an OR / AND of a word with its
neighbours and with itself shifted by one bit, 64 voxels per operation.
Components are found on the z-runs of set bits (a union-find over runs: two runs
of neighbouring columns are 26-connected when they overlap or touch end to
start), so a 2 cm body hull of ~8000 voxels is ~700 runs instead of 8000
flood-fill steps. Components are numbered in raster order of their first voxel,
as ``scipy.ndimage.label`` numbers them.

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

_ONE = np.uint64(1)
_TOP = np.uint64(63)
_ZERO = np.uint64(0)
_DEBRUIJN = np.uint64(0x03F79D71B4CB0A89)
_SHIFT58 = np.uint64(58)
#: Words OR-ed between two tests for a non-zero byte (1 KiB: a vectorised reduction).
_CHUNK = 128


#: Bit index of an isolated bit ``b`` is ``_CTZ[(b * _DEBRUIJN) >> 58]`` (a de Bruijn sequence).
_CTZ = np.zeros(64, np.int64)
_CTZ[[(((1 << i) * 0x03F79D71B4CB0A89) % (1 << 64)) >> 58 for i in range(64)]] = np.arange(64)


@njit(cache=True)
def ctz(w):
    """Index of the lowest set bit of a non-zero uint64."""
    low = w & (~w + _ONE)
    return _CTZ[np.int64((low * _DEBRUIJN) >> _SHIFT58)]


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


@njit(cache=True, inline="always")
def _up(w, below):
    """Word ``w`` of a column moved one voxel up in z (bit i <- bit i - 1)."""
    return (w << _ONE) | (below >> _TOP)


@njit(cache=True, inline="always")
def _down(w, above):
    """Word ``w`` of a column moved one voxel down in z (bit i <- bit i + 1)."""
    return (w >> _ONE) | (above << _TOP)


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
            t[i] = w | _up(w, a[i - _ONE]) | _down(w, a[i + _ONE])
        for i in range(lo, hi):
            u[i] = t[i] | t[i - sy] | t[i + sy]
        for i in range(lo, hi):
            t[i] = u[i] | u[i - sx] | u[i + sx]
    else:
        for i in range(lo, hi):
            w = a[i]
            t[i] = w & _up(w, a[i - _ONE]) & _down(w, a[i + _ONE])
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
        e[i] = (w & _up(w, a[i - _ONE]) & _down(w, a[i + _ONE]) & a[i - sy] & a[i + sy]
                & a[i - sx] & a[i + sx])
    for i in range(lo, hi):
        w = e[i]
        d[i] = (w | _up(w, e[i - _ONE]) | _down(w, e[i + _ONE]) | e[i - sy] | e[i + sy]
                | e[i - sx] | e[i + sx])
    return d.reshape(p.shape)


@njit(cache=True, inline="always")
def popcount(w):
    """Number of set bits of a uint64 (branch-free)."""
    w -= (w >> _ONE) & np.uint64(0x5555555555555555)
    w = (w & np.uint64(0x3333333333333333)) + ((w >> np.uint64(2)) & np.uint64(0x3333333333333333))
    w = (w + (w >> np.uint64(4))) & np.uint64(0x0F0F0F0F0F0F0F0F)
    return np.int64((w * np.uint64(0x0101010101010101)) >> np.uint64(56))


@njit(cache=True)
def runs(p):
    """The z-runs of set bits in raster order: ``start``, ``stop`` (one past the last z)
    and ``colptr`` (the runs of column ``c = x * by + y`` are ``colptr[c]:colptr[c + 1]``)."""
    bx, by, nw = p.shape
    a = p.reshape(p.size)
    ncol = bx * by
    colptr = np.empty(ncol + 1, np.int64)
    colptr[0] = 0
    n = 0
    for c in range(ncol):
        below = _ZERO
        for k in range(c * nw, c * nw + nw):
            w = a[k]
            n += popcount(w & ~_up(w, below))  # run starts
            below = w
        colptr[c + 1] = n
    start = np.empty(n, np.int64)
    stop = np.empty(n, np.int64)
    for c in range(ncol):
        i = colptr[c]
        if i == colptr[c + 1]:
            continue
        j = i
        below = _ZERO
        for k in range(nw):
            w = a[c * nw + k]
            above = a[c * nw + k + 1] if k + 1 < nw else _ZERO
            s = w & ~_up(w, below)  # run starts
            e = w & ~_down(w, above)  # last voxels of runs
            while s != _ZERO:
                start[i] = 64 * k + ctz(s)
                s &= s - _ONE
                i += 1
            while e != _ZERO:
                stop[j] = 64 * k + ctz(e) + 1
                e &= e - _ONE
                j += 1
            below = w
    return start, stop, colptr


@njit(cache=True, inline="always")
def _find(parent, i):
    while parent[i] != i:
        parent[i] = parent[parent[i]]
        i = parent[i]
    return i


@njit(cache=True, inline="always")
def _join_columns(parent, start, stop, a0, a1, b0, b1):
    """Unite the runs of two neighbouring columns that touch (26-connected)."""
    i, j = a0, b0
    while i < a1 and j < b1:
        if stop[i] < start[j]:  # run i ends more than one voxel below run j
            i += 1
        elif stop[j] < start[i]:
            j += 1
        else:
            ri, rj = _find(parent, i), _find(parent, j)
            # The root is the lowest run index: the component's first voxel in raster order.
            if ri < rj:
                parent[rj] = ri
            elif rj < ri:
                parent[ri] = rj
            if stop[i] <= stop[j]:
                i += 1
            else:
                j += 1


@njit(cache=True)
def components(p):
    """26-connected components of packed ``p``: ``comp`` (of each run, 0-based, in raster
    order of the first voxel), ``sizes`` (voxels), and ``start, stop, colptr`` of :func:`runs`."""
    bx, by, nw = p.shape
    start, stop, colptr = runs(p)
    n = start.size
    parent = np.arange(n)
    for x in range(bx):
        for y in range(by):
            c = x * by + y
            a0, a1 = colptr[c], colptr[c + 1]
            if a0 == a1:
                continue
            # Forward neighbours only: each pair of adjacent columns is joined once.
            if y + 1 < by:
                _join_columns(parent, start, stop, a0, a1, colptr[c + 1], colptr[c + 2])
            if x + 1 < bx:
                for dy in range(-1, 2):
                    if 0 <= y + dy < by:
                        d = c + by + dy
                        _join_columns(parent, start, stop, a0, a1, colptr[d], colptr[d + 1])
    comp = np.empty(n, np.int64)
    n_comp = 0
    for i in range(n):
        # parent[i] <= i: roots come first, so one forward pass resolves every run.
        q = parent[i]
        if q == i:
            comp[i] = n_comp
            n_comp += 1
        else:
            comp[i] = comp[_find(parent, q)]
    sizes = np.zeros(n_comp, np.int64)
    for i in range(n):
        sizes[comp[i]] += stop[i] - start[i]
    return comp, sizes, start, stop, colptr


@njit(cache=True)
def count26(p):
    """Number of 26-connected components of packed ``p``."""
    return components(p)[1].size


@njit(cache=True)
def _set_run(p, x, y, s, e):
    """Set bits ``s:e`` of column ``(x, y)``."""
    for k in range(s >> 6, ((e - 1) >> 6) + 1):
        lo = max(s - 64 * k, 0)
        hi = min(e - 64 * k, 64)
        m = ~_ZERO if hi == 64 else (_ONE << np.uint64(hi)) - _ONE
        m &= ~((_ONE << np.uint64(lo)) - _ONE)
        p[x, y, k] |= m


@njit(cache=True)
def _paint(out, keep, comp, start, stop, colptr):
    """Set in ``out`` the runs whose component is marked in ``keep``."""
    bx, by, nw = out.shape
    for x in range(bx):
        for y in range(by):
            c = x * by + y
            for i in range(colptr[c], colptr[c + 1]):
                if keep[comp[i]]:
                    _set_run(out, x, y, start[i], stop[i])


@njit(cache=True)
def largest26(p):
    """Number of 26-connected components and the largest one (ties: the first in raster order)."""
    comp, sizes, start, stop, colptr = components(p)
    n = sizes.size
    if n <= 1:
        return n, p
    keep = np.zeros(n, np.bool_)
    keep[np.argmax(sizes)] = True
    out = np.zeros_like(p)
    _paint(out, keep, comp, start, stop, colptr)
    return n, out


@njit(cache=True)
def restore_large(closed, opened, pitch3, max_m3):
    """``opened`` plus the 26-connected pieces of ``closed & ~opened`` larger than ``max_m3``.

    Returns whether anything was removed by the opening, and the result.
    """
    removed = closed & ~opened
    if not removed.any():
        return False, closed
    comp, sizes, start, stop, colptr = components(removed)
    keep = np.empty(sizes.size, np.bool_)
    for c in range(sizes.size):
        # The same float expression as ``np.bincount(lab) * pitch ** 3 > max_m3``.
        keep[c] = np.float64(sizes[c]) * pitch3 > max_m3
    out = opened.copy()
    _paint(out, keep, comp, start, stop, colptr)
    return True, out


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
