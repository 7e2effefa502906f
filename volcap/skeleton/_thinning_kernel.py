"""Numba kernels of the distance-ordered thinning (private; see :mod:`volcap.skeleton.thinning`)
and of the skeleton's voxel-to-branch assignment (:mod:`volcap.skeleton.skeletonize`).

The 3x3x3 neighbourhood of a voxel is packed into a 27-bit integer, bit
``9*(dx+1) + 3*(dy+1) + (dz+1)``, centre = bit 13. Connected components inside
the neighbourhood are found by bit-parallel flood fill: a 26-dilation of a bit
set is three 1-D dilations (shifts by 1, 3, 9 with wrap-around masks), a
6-dilation is their union (``is_simple``, the definition).

The thinning itself asks a table (``_simple_fast``): T6bar only looks at the
18-neighbourhood, and each corner's six neighbours in N26*(p) are pairwise
26-adjacent, so a corner either joins the one component its neighbours form or
is a component of its own. Hence p is simple iff the 18-neighbourhood alone
gives T6bar = 1 and T26 = 1 and no corner is isolated (or the 18-neighbourhood
is empty and exactly one corner is set): a 2^18-bit table (32 KB, built at
import from ``is_simple`` and frozen into the compiled code) instead of 2^26.
It equals ``is_simple`` on all 2^26 neighbourhoods (tested). In the thinning a
voxel's neighbourhood comes from the 9-bit (y, z) plane codes the work grid keeps
per voxel (``_pack``): three loads instead of 27.
"""

from __future__ import annotations

import numpy as np

from volcap.jit import njit

FULL = (1 << 27) - 1
CENTER = 1 << 13


def _mask(pred):
    m = 0
    for a in range(3):
        for b in range(3):
            for c in range(3):
                if pred(a, b, c):
                    m |= 1 << (9 * a + 3 * b + c)
    return m


Z0 = _mask(lambda a, b, c: c == 0)
Z2 = _mask(lambda a, b, c: c == 2)
Y0 = _mask(lambda a, b, c: b == 0)
Y2 = _mask(lambda a, b, c: b == 2)
# 18-neighbourhood without the centre: no corner (all three offsets non-zero).
N18 = _mask(lambda a, b, c: (a != 1) + (b != 1) + (c != 1) in (1, 2))
FACES6 = _mask(lambda a, b, c: (a != 1) + (b != 1) + (c != 1) == 1)
N26 = FULL & ~CENTER
# For the neighbour at bit b, the bit under which it sees the centre voxel.
CENTER_MIRROR = np.array([1 << (26 - b) for b in range(27)], np.int64)


@njit(cache=True, inline="always")
def _dil_z(s):
    return s | ((s << 1) & (FULL & ~Z0)) | ((s >> 1) & ~Z2)


@njit(cache=True, inline="always")
def _dil_y(s):
    return s | ((s << 3) & (FULL & ~Y0)) | ((s >> 3) & ~Y2)


@njit(cache=True, inline="always")
def _dil_x(s):
    return (s | (s << 9) | (s >> 9)) & FULL


@njit(cache=True, inline="always")
def _dil26(s):
    return _dil_x(_dil_y(_dil_z(s)))


@njit(cache=True, inline="always")
def _dil6(s):
    return (_dil_z(s) | _dil_y(s) | (s << 9) | (s >> 9)) & FULL


@njit(cache=True)
def t26(nb):
    """Number of 26-components of the object in N26*(p) (capped at 2)."""
    x = nb & N26
    count = 0
    while x:
        comp = x & -x
        while True:
            grown = _dil26(comp) & x
            if grown == comp:
                break
            comp = grown
        x &= ~comp
        count += 1
        if count > 1:
            return 2
    return count


@njit(cache=True)
def t6bar(nb):
    """Number of 6-components of the background in N18*(p) that are 6-adjacent
    to p (capped at 2)."""
    bg = ~nb & N18
    seeds = bg & FACES6
    count = 0
    while seeds:
        comp = seeds & -seeds
        while True:
            grown = _dil6(comp) & bg
            if grown == comp:
                break
            comp = grown
        bg &= ~comp
        seeds &= ~comp
        count += 1
        if count > 1:
            return 2
    return count


@njit(cache=True)
def is_simple(nb):
    """Simple point for (26, 6) connectivity, Bertrand & Malandain (1994)."""
    return t6bar(nb) == 1 and t26(nb) == 1


#: Bit positions of the 18-neighbourhood without the centre, in the order of
#: the table index (``_code18``).
POS18 = np.array([b for b in range(27) if (N18 >> b) & 1], np.int64)
CORNERS = _mask(lambda a, b, c: a != 1 and b != 1 and c != 1)


@njit(cache=True)
def _simple18_table(pos):
    # Bit c: the neighbourhood whose 18-neighbourhood is code c (bit t at
    # position pos[t]) and whose corners are empty is simple.
    tab = np.zeros(1 << 12, np.uint64)
    for code in range(1 << 18):
        nb = CENTER
        for t in range(18):
            if (code >> t) & 1:
                nb |= 1 << pos[t]
        if is_simple(nb):
            tab[code >> 6] |= np.uint64(1) << np.uint64(code & 63)
    return tab


SIMPLE18 = _simple18_table(POS18)


@njit(cache=True, inline="always")
def _code18(nb):
    # Gathers the 18 bits POS18 (planes dx = -1 and +1: bits 1, 3, 4, 5, 7 of
    # each; the middle plane without its centre) into 18 consecutive bits.
    p0 = nb & 511
    p2 = (nb >> 18) & 511
    g0 = ((p0 >> 1) & 1) | ((p0 >> 2) & 14) | ((p0 >> 3) & 16)
    g2 = ((p2 >> 1) & 1) | ((p2 >> 2) & 14) | ((p2 >> 3) & 16)
    mid = ((nb >> 9) & 15) | (((nb >> 14) & 15) << 4)
    return g0 | (mid << 5) | (g2 << 13)


@njit(cache=True, inline="always")
def _simple_fast(nb):
    """``is_simple(nb)`` from the 18-neighbourhood table and the corners."""
    obj18 = nb & N18
    corners = nb & CORNERS
    if obj18 == 0:
        return corners != 0 and (corners & (corners - 1)) == 0
    if corners & ~_dil26(obj18):
        return False   # an isolated corner is a second 26-component
    c = _code18(nb)
    return (SIMPLE18[c >> 6] >> np.uint64(c & 63)) & np.uint64(1) != 0


@njit(cache=True)
def _neigh_offsets(ny, nz):
    off = np.empty(27, np.int64)
    for a in range(3):
        for b in range(3):
            for c in range(3):
                off[9 * a + 3 * b + c] = (a - 1) * ny * nz + (b - 1) * nz + (c - 1)
    return off


#: Set bits of every 9-bit value (the object voxels of one plane of a neighbourhood).
POP9 = np.array([bin(i).count("1") for i in range(512)], np.int64)


@njit(cache=True, inline="always")
def _pack(plane, v, sx):
    # The 27-bit neighbourhood of v from the plane codes of v - sx, v, v + sx.
    return np.int64(plane[v - sx]) | (np.int64(plane[v]) << 9) | (np.int64(plane[v + sx]) << 18)


@njit(cache=True, inline="always")
def _count26(plane, v, sx):
    return POP9[plane[v - sx]] + POP9[plane[v]] + POP9[plane[v + sx]] - 1


@njit(cache=True, inline="always")
def _set_voxel(plane, w, sy, on):
    # Voxel w is at offset (dy, dz) from v = w - dy*sy - dz: bit 3*(dy+1) + (dz+1) of plane[v].
    for dy in range(-1, 2):
        for dz in range(-1, 2):
            b = np.uint16(1 << (3 * (dy + 1) + (dz + 1)))
            if on:
                plane[w - dy * sy - dz] |= b
            else:
                plane[w - dy * sy - dz] &= ~b


@njit(cache=True)
def thin_kernel(occ, key, span, box, limit, out):
    """Distance-ordered sequential thinning of a grid's occupied box.

    Parameters
    ----------
    occ : (nx, ny, nz) bool, C order; the object.
    key : (nx, ny, nz) int32, squared distance (the priority), read at the object voxels.
    span, box : the rows' object spans and the occupied box, as ``row_spans`` gives them.
    limit : int, the largest key allowed (the bucket queue has one bucket per value).
    out : (nx, ny, nz) bool, all False; the skeleton is written into it.

    Returns
    -------
    n_deleted : int, -1 when a key is outside ``0 .. limit`` (then nothing is done)
    n_passes : int
    kmin, kmax : int, the smallest and largest key of the object voxels
    """
    x0, x1, y0, y1, z0, z1 = box[0], box[1], box[2], box[3], box[4], box[5]
    # The work grid is the occupied box with a 1-voxel empty rim, so every
    # neighbourhood is read without bounds checks.
    sy, sz = y1 - y0 + 2, z1 - z0 + 2
    sx = sy * sz
    n = (x1 - x0 + 2) * sx
    off = _neigh_offsets(sy, sz)
    # Instead of the voxels themselves, each voxel keeps the 9-bit code of its
    # (y, z) plane, bit 3*(dy+1) + (dz+1): a neighbourhood is then three loads,
    # and a deletion nine updates.
    plane = np.zeros(n, np.uint16)
    kw = np.empty(n, np.int32)      # read at object voxels only
    objs = np.empty(n, np.int64)    # object voxels in C order; survivors after each pass
    n_obj = 0
    kmin = np.int64(limit) + 1
    kmax = np.int64(0)
    for i in range(x0, x1):
        for j in range(y0, y1):
            base = ((i - x0 + 1) * sy + (j - y0 + 1)) * sz + 1 - z0
            for k in range(span[i, j, 0], span[i, j, 1]):
                if occ[i, j, k]:
                    v = base + k
                    kv = key[i, j, k]
                    _set_voxel(plane, v, sz, True)
                    kw[v] = kv
                    objs[n_obj] = v
                    n_obj += 1
                    kmin = min(kmin, kv)
                    kmax = max(kmax, kv)
    if kmin < 0 or kmax > limit:
        return -1, 0, kmin, kmax
    head = np.full(kmax + 2, -1, np.int64)
    nxt = np.empty(n_obj + 1, np.int64)
    vox = np.empty(n_obj + 1, np.int64)
    seen = np.zeros(n, np.uint8)
    batch = np.empty(n_obj + 1, np.int64)
    bcount = np.empty(n_obj + 1, np.int64)
    order = np.empty(n_obj + 1, np.int64)
    hist = np.zeros(28, np.int64)
    total_deleted = 0
    passes = 0
    while True:
        passes += 1
        # Queue every current border voxel: on the first pass the surface, on
        # later passes the few survivors a neighbour's deletion made deletable.
        # Only the surviving object voxels are visited (in C order, as a scan
        # of the grid would meet them).
        n_ent = 0
        kq = kmax + 1
        for k in range(kmax + 2):
            head[k] = -1
        m = 0
        for e in range(n_obj):
            v = objs[e]
            if (plane[v] >> 4) & 1 == 0:
                continue
            objs[m] = v
            m += 1
            # Border = 6-adjacent to the background (the background is 6-connected).
            if _pack(plane, v, sx) & FACES6 != FACES6:
                k = kw[v]
                vox[n_ent] = v
                nxt[n_ent] = head[k]
                head[k] = n_ent
                n_ent += 1
                seen[v] = 1
                if k < kq:
                    kq = k
        n_obj = m
        deleted_this_pass = 0
        k = kq
        while k <= kmax:
            if head[k] < 0:
                k += 1
                continue
            # Take the whole bucket as one batch of equal-distance border voxels.
            nb_ = 0
            e = head[k]
            head[k] = -1
            while e >= 0:
                v = vox[e]
                if (plane[v] >> 4) & 1:  # skip entries deleted since they were queued
                    batch[nb_] = v
                    nb_ += 1
                e = nxt[e]
            # Group by number of object 26-neighbours at the start of the batch;
            # fewest first (counting sort keeps the scan order within a group).
            for g in range(28):
                hist[g] = 0
            for i in range(nb_):
                c = _count26(plane, batch[i], sx)
                bcount[i] = c
                hist[c + 1] += 1
            for g in range(1, 28):
                hist[g] += hist[g - 1]
            for i in range(nb_):
                c = bcount[i]
                order[hist[c]] = batch[i]
                hist[c] += 1
            lo_k = k
            for i in range(nb_):
                v = order[i]
                if (plane[v] >> 4) & 1 == 0:
                    continue
                nb = _pack(plane, v, sx)
                live = nb & N26
                if live and (live & (live - 1)) == 0:
                    # End point (exactly one neighbour): keep, unless that
                    # neighbour's only neighbour is this voxel, i.e. a
                    # two-voxel component; then the shallower one goes (this
                    # one: it is processed first), as a ball thins to one voxel.
                    bit = 0
                    while (live >> bit) & 1 == 0:
                        bit += 1
                    q = v + off[bit]
                    nq = _pack(plane, q, sx) & N26
                    if nq != CENTER_MIRROR[bit]:
                        continue
                if not _simple_fast(nb):
                    continue
                _set_voxel(plane, v, sz, False)
                deleted_this_pass += 1
                # Queue the voxels this deletion newly exposed to the background.
                for bit in (4, 10, 12, 14, 16, 22):
                    w = v + off[bit]
                    if (nb >> bit) & 1 and seen[w] == 0:
                        kk = kw[w]
                        vox[n_ent] = w
                        nxt[n_ent] = head[kk]
                        head[kk] = n_ent
                        n_ent += 1
                        seen[w] = 1
                        if kk < lo_k:
                            lo_k = kk
            k = lo_k
        for e in range(n_ent):
            seen[vox[e]] = 0
        total_deleted += deleted_this_pass
        if deleted_this_pass == 0:
            break
    # The last pass deleted nothing: the survivors listed at its start are the skeleton.
    for e in range(n_obj):
        v = objs[e]
        i = v // (sy * sz)
        j = (v - i * sy * sz) // sz
        out[i - 1 + x0, j - 1 + y0, v - (i * sy + j) * sz - 1 + z0] = True
    return total_deleted, passes, kmin, kmax


@njit(cache=True)
def _offsets_by_step(ny, nz):
    # Neighbour offsets by chamfer step (face, edge, corner), each group in
    # lexicographic order.
    face = np.empty(6, np.int64)
    edge = np.empty(12, np.int64)
    corner = np.empty(8, np.int64)
    i = j = k = 0
    for a in range(-1, 2):
        for b in range(-1, 2):
            for c in range(-1, 2):
                nzc = (a != 0) + (b != 0) + (c != 0)
                o = a * ny * nz + b * nz + c
                if nzc == 1:
                    face[i] = o
                    i += 1
                elif nzc == 2:
                    edge[j] = o
                    j += 1
                elif nzc == 3:
                    corner[k] = o
                    k += 1
    return face, edge, corner


@njit(cache=True)
def geodesic_owner(obj, seeds_flat, seed_label, shape):
    # Multi-source shortest paths through the object with 3-4-5 chamfer step
    # costs (face, edge, corner: ~1, sqrt 2, sqrt 3 times 3) by Dial's bucket
    # queue. Every object voxel gets the label of its nearest seed; ties go to
    # the voxel reached first (seeds in the given order, FIFO buckets).
    #
    # Distance and label share one int64 per voxel (distance in the high
    # half), -1 outside the object, so one load tells both whether a
    # neighbour is object and whether it improves. A voxel expanded at
    # distance d sends its face, edge and corner neighbours to three different
    # buckets (d+3, d+4, d+5), so handling the three groups one after the
    # other fills every bucket in the order the 26 offsets did.
    ny, nz = shape[1], shape[2]
    n = obj.shape[0]
    face, edge, corner = _offsets_by_step(ny, nz)
    low = np.int64(0xFFFFFFFF)   # label bits; all set = no label yet
    unreached = (np.int64(0x7FFFFFFF) << 32) | low
    state = np.empty(n, np.int64)
    n_obj = 0
    for v in range(n):
        o = obj[v]
        n_obj += o
        state[v] = unreached if o else np.int64(-1)
    # A voxel enters a bucket only when its distance drops: at most once per
    # neighbour, so no bucket outgrows this.
    cap = 26 * n_obj + seeds_flat.shape[0] + 1
    bucket = np.empty((6, cap), np.int32)
    count = np.zeros(6, np.int64)
    for i in range(seeds_flat.shape[0]):
        s = seeds_flat[i]
        if state[s] & low == low:
            state[s] = np.int64(seed_label[i])  # distance 0
            bucket[0, count[0]] = s
            count[0] += 1
    pending = count[0]
    d = 0
    while pending > 0:
        q = d % 6
        q3, q4, q5 = (d + 3) % 6, (d + 4) % 6, (d + 5) % 6
        n3, n4, n5 = count[q3], count[q4], count[q5]
        for e in range(count[q]):
            v = bucket[q, e]
            sv = state[v]
            if sv >> 32 != d:  # stale entries carry a larger old distance
                continue
            lab = sv & low
            nd = np.int64(d + 3)
            for t in range(6):
                w = v + face[t]
                if nd < state[w] >> 32:
                    state[w] = (nd << 32) | lab
                    bucket[q3, n3] = w
                    n3 += 1
            nd = np.int64(d + 4)
            for t in range(12):
                w = v + edge[t]
                if nd < state[w] >> 32:
                    state[w] = (nd << 32) | lab
                    bucket[q4, n4] = w
                    n4 += 1
            nd = np.int64(d + 5)
            for t in range(8):
                w = v + corner[t]
                if nd < state[w] >> 32:
                    state[w] = (nd << 32) | lab
                    bucket[q5, n5] = w
                    n5 += 1
        pending += (n3 - count[q3]) + (n4 - count[q4]) + (n5 - count[q5]) - count[q]
        count[q3], count[q4], count[q5] = n3, n4, n5
        count[q] = 0
        d += 1
    owner = np.empty(n, np.int32)
    for v in range(n):
        lab = state[v] & low
        owner[v] = -1 if lab == low else np.int32(lab)
    return owner
