"""Numba kernel: 26-connected component labelling of a 3-D boolean array (private).

``scipy.ndimage.label`` walks every voxel of the array; a 2 cm body hull fills
about a tenth of its box, so a flood fill seeded in raster order that only visits
occupied voxels is several times faster. Labels are numbered in raster order of
each component's first voxel, as scipy numbers them, so the two agree exactly
(``tests/skeleton/test_morphology.py``).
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
