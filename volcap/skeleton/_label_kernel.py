"""Numba kernels: 26-connected component labelling of 3-D boolean arrays (private).

``scipy.ndimage.label`` walks every voxel of the array; a 2 cm body hull fills
about a tenth of its box, so a flood fill seeded in raster order that only visits
occupied voxels is several times faster (:func:`label26`). Labels are numbered in
raster order of each component's first voxel, as scipy numbers them, so the two
agree exactly (``tests/skeleton/test_morphology.py``).

For cleanup's bit-packed boxes (:mod:`volcap.skeleton._morphology_kernel`: voxel z
of column (x, y) is bit z % 64 of word ``p[x, y, z // 64]``) the components come
from the z-runs of set bits instead (:func:`components`): a union-find over runs,
two runs of neighbouring columns being 26-connected when they overlap or touch
end to start. A 2 cm body hull of ~8000 voxels is ~700 runs. Components are
numbered the same way (the root of a set is its lowest run, runs are in raster
order).
"""

from __future__ import annotations

import numpy as np

from volcap.jit import njit


@njit(cache=True)
def label26(occ):
    """Labels (int32, 0 = background) and the number of 26-connected components."""
    nx, ny, nz = occ.shape
    lab = np.zeros((nx, ny, nz), np.int32)
    stack = np.empty((max(1, occ.size), 3), np.int64)
    n = 0
    for x in range(nx):
        for y in range(ny):
            for z in range(nz):
                if not occ[x, y, z] or lab[x, y, z] != 0:
                    continue
                n += 1
                lab[x, y, z] = n
                stack[0, 0], stack[0, 1], stack[0, 2] = x, y, z
                top = 1
                while top > 0:
                    top -= 1
                    cx, cy, cz = stack[top, 0], stack[top, 1], stack[top, 2]
                    for dx in range(-1, 2):
                        ix = cx + dx
                        if ix < 0 or ix >= nx:
                            continue
                        for dy in range(-1, 2):
                            iy = cy + dy
                            if iy < 0 or iy >= ny:
                                continue
                            for dz in range(-1, 2):
                                iz = cz + dz
                                if iz < 0 or iz >= nz:
                                    continue
                                if occ[ix, iy, iz] and lab[ix, iy, iz] == 0:
                                    lab[ix, iy, iz] = n
                                    stack[top, 0], stack[top, 1], stack[top, 2] = ix, iy, iz
                                    top += 1
    return lab, n


@njit(cache=True)
def count6(occ):
    """Number of 6-connected components of a 3-D boolean array (``scipy.ndimage.label``'s count)."""
    nx, ny, nz = occ.shape
    seen = np.zeros((nx, ny, nz), np.bool_)
    stack = np.empty((max(1, occ.size), 3), np.int64)
    n = 0
    for x in range(nx):
        for y in range(ny):
            for z in range(nz):
                if not occ[x, y, z] or seen[x, y, z]:
                    continue
                n += 1
                seen[x, y, z] = True
                stack[0, 0], stack[0, 1], stack[0, 2] = x, y, z
                top = 1
                while top > 0:
                    top -= 1
                    cx, cy, cz = stack[top, 0], stack[top, 1], stack[top, 2]
                    for k in range(6):
                        ix, iy, iz = cx, cy, cz
                        if k == 0:
                            ix -= 1
                        elif k == 1:
                            ix += 1
                        elif k == 2:
                            iy -= 1
                        elif k == 3:
                            iy += 1
                        elif k == 4:
                            iz -= 1
                        else:
                            iz += 1
                        if ix < 0 or ix >= nx or iy < 0 or iy >= ny or iz < 0 or iz >= nz:
                            continue
                        if occ[ix, iy, iz] and not seen[ix, iy, iz]:
                            seen[ix, iy, iz] = True
                            stack[top, 0], stack[top, 1], stack[top, 2] = ix, iy, iz
                            top += 1
    return n


# ------------------------------------------------------ runs of bit-packed columns
_ONE = np.uint64(1)
_TOP = np.uint64(63)
_ZERO = np.uint64(0)
_DEBRUIJN = np.uint64(0x03F79D71B4CB0A89)
_SHIFT58 = np.uint64(58)

#: Bit index of an isolated bit ``b`` is ``_CTZ[(b * _DEBRUIJN) >> 58]`` (a de Bruijn sequence).
_CTZ = np.zeros(64, np.int64)
_CTZ[[(((1 << i) * 0x03F79D71B4CB0A89) % (1 << 64)) >> 58 for i in range(64)]] = np.arange(64)


@njit(cache=True)
def ctz(w):
    """Index of the lowest set bit of a non-zero uint64."""
    low = w & (~w + _ONE)
    return _CTZ[np.int64((low * _DEBRUIJN) >> _SHIFT58)]

@njit(cache=True, inline="always")
def zup(w, below):
    """Word ``w`` of a column moved one voxel up in z (bit i <- bit i - 1)."""
    return (w << _ONE) | (below >> _TOP)


@njit(cache=True, inline="always")
def zdown(w, above):
    """Word ``w`` of a column moved one voxel down in z (bit i <- bit i + 1)."""
    return (w >> _ONE) | (above << _TOP)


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
            n += popcount(w & ~zup(w, below))  # run starts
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
            s = w & ~zup(w, below)  # run starts
            e = w & ~zdown(w, above)  # last voxels of runs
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
def paint_runs(out, keep, comp, start, stop, colptr):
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
    paint_runs(out, keep, comp, start, stop, colptr)
    return n, out
