"""Volume cleanup by closing, opening and component selection (paper section 2.2).

Before thinning the paper applies dilation and erosion to the whole volume "to
remove fine protrusions and holes" (膨張・収縮処理を行い，微細な突起や穴を取り除く).
Measured on 2 cm hulls of a body (``shared/notes/hull-topology-at-2cm.md``):

* a 26-connected 3x3x3 closing removes every spurious tunnel (hands, crotch,
  arms near the body), after which T and A poses thin to exactly five ends;
* a 3x3x3 opening at 2 cm deletes the hands and cuts forearms and ankles (a
  limb must be 3 voxels = 6 cm thick to survive); at 1 cm it is harmless.

So :func:`cleanup` always closes, but opens only resolution-aware (``"auto"``):
it takes a 6-connected opening, keeps only the removed pieces that are small
(fine protrusions, at most ``max_protrusion_m3``) and restores every larger
removed piece (thin limbs), and it drops the opening altogether if the number
of connected components changed. Every operation runs on the occupied box
padded by the structuring radius, so nothing is clipped at the array border.
"""

from __future__ import annotations

import sys

import numpy as np

from volcap import lazy
from volcap.aot import kernels
from volcap.volume import Volume

# Only the 6-/18-connected element and the per-component closing need scipy.
ndi = lazy.module("scipy.ndimage")

__all__ = ["closing", "opening", "keep_largest_component", "count_components", "cleanup",
           "structure"]

_kern = kernels("volcap.skeleton._label_kernel")
_mk = kernels("volcap.skeleton._morphology_kernel")

#: Removed pieces at most this large (m^3) count as protrusions in ``opening="auto"``
#: (20 cm^3: 2 voxels at 2 cm, 20 voxels at 1 cm; a 2 cm hand is ~300 cm^3).
MAX_PROTRUSION_M3 = 2.0e-5


def structure(connectivity: int = 26) -> np.ndarray:
    """The 3x3x3 structuring element of a connectivity (6: cross, 18, 26: cube)."""
    rank = {6: 1, 18: 2, 26: 3}.get(connectivity)
    if rank is None:
        raise ValueError(f"connectivity: expected 6, 18 or 26, got {connectivity!r}")
    # scipy.ndimage.generate_binary_structure(3, rank): city-block distance <= rank
    d = np.abs(np.indices((3, 3, 3)) - 1).sum(axis=0)
    return d <= rank


def _grid_bytes(occ: np.ndarray) -> tuple[np.ndarray, np.ndarray, int]:
    """The bytes of ``occ`` (C order), their aligned uint64 view from byte ``k``, and ``k``."""
    a = np.ascontiguousarray(occ).reshape(-1).view(np.uint8)
    # The kernels read eight voxels per word as little-endian bytes; elsewhere an
    # empty word view makes them read byte by byte (same result).
    k = min(-a.ctypes.data % 8, a.size) if sys.byteorder == "little" else a.size
    return a, a[k:k + (a.size - k) // 8 * 8].view(np.uint64), k


def _occupied_box(occ: np.ndarray, grid=None) -> tuple[np.ndarray, np.ndarray] | None:
    """``(lo, hi)`` (int64, half-open) of the occupied voxels of ``occ``; None if empty."""
    f, words, k = grid or _grid_bytes(occ)
    b = _mk.box_bounds(f, words, k, *occ.shape)
    if b[1] == 0:
        return None
    return b[0::2].copy(), b[1::2].copy()


def _padded(volume: Volume, pad: int) -> tuple[np.ndarray, np.ndarray]:
    """Occupied box of ``volume`` plus ``pad`` empty voxels, and its index offset."""
    occ = volume.occupancy
    box = _occupied_box(occ)
    if box is None:
        return np.zeros((1, 1, 1), bool), np.zeros(3, np.int64)
    lo, hi = box
    out = np.zeros(tuple(hi - lo + 2 * pad), bool)
    out[tuple(slice(pad, pad + b - a) for a, b in zip(lo, hi))] = \
        occ[tuple(slice(a, b) for a, b in zip(lo, hi))]
    return out, lo - pad


def _shift_op(occ: np.ndarray, axis: int, op) -> np.ndarray:
    """``op`` of ``occ`` with its two neighbours along ``axis`` (outside = background)."""
    out = occ.copy()
    lo = [slice(None)] * 3
    hi = [slice(None)] * 3
    lo[axis], hi[axis] = slice(None, -1), slice(1, None)
    lo, hi = tuple(lo), tuple(hi)
    op(out[hi], occ[lo], out=out[hi])
    op(out[lo], occ[hi], out=out[lo])
    if op is np.logical_and:
        edge = [slice(None)] * 3
        for idx in (0, -1):
            edge[axis] = idx
            out[tuple(edge)] = False
    return out


def _step(occ: np.ndarray, connectivity: int, op) -> np.ndarray:
    if connectivity == 26:
        # The 3x3x3 cube is separable: three 1-D passes.
        for axis in range(3):
            occ = _shift_op(occ, axis, op)
        return occ
    if connectivity == 6:
        # The cross is the union (dilation) / intersection (erosion) of the 1-D passes.
        parts = [_shift_op(occ, axis, op) for axis in range(3)]
        return op(op(parts[0], parts[1]), parts[2])
    return (ndi.binary_dilation if op is np.logical_or else ndi.binary_erosion)(
        occ, structure(connectivity))


def _dilate(occ: np.ndarray, r: int, connectivity: int) -> np.ndarray:
    for _ in range(r):
        occ = _step(occ, connectivity, np.logical_or)
    return occ


def _erode(occ: np.ndarray, r: int, connectivity: int) -> np.ndarray:
    for _ in range(r):
        occ = _step(occ, connectivity, np.logical_and)
    return occ


def _close(occ, r, connectivity=26):
    return _erode(_dilate(occ, r, connectivity), r, connectivity)


def _open(occ, r, connectivity=26):
    return _dilate(_erode(occ, r, connectivity), r, connectivity)


def _paste(volume: Volume, occ: np.ndarray, offset: np.ndarray) -> Volume:
    """Write a cropped result back onto the input's grid (growing it if needed)."""
    lo = np.minimum(offset, 0)
    hi = np.maximum(offset + occ.shape, volume.shape)
    if np.any(lo < 0) or np.any(hi > volume.shape):
        # The result reaches past the input array: enlarge the grid instead of clipping.
        out = np.zeros(tuple(hi - lo), bool)
        sl = tuple(slice(o - l, o - l + s) for o, l, s in zip(offset, lo, occ.shape))
        out[sl] = occ
        return volume.with_occupancy(out, lo)
    out = np.zeros(volume.shape, bool)
    out[tuple(slice(o, o + s) for o, s in zip(offset, occ.shape))] = occ
    return volume.with_occupancy(out)


def _check_radius(radius_vox: int) -> int:
    if isinstance(radius_vox, bool) or int(radius_vox) != radius_vox or radius_vox < 0:
        raise ValueError(f"radius_vox: expected a non-negative integer, got {radius_vox!r}")
    return int(radius_vox)


def closing(volume: Volume, radius_vox: int = 1, connectivity: int = 26) -> Volume:
    """Morphological closing (dilate then erode) with the ``connectivity`` element
    iterated ``radius_vox`` times. Fills holes and tunnels narrower than about
    ``2 * radius_vox`` voxels. The result may grow past the input array; it is
    then returned on a larger grid rather than clipped.
    """
    r = _check_radius(radius_vox)
    if r == 0 or volume.n_voxels == 0:
        return volume
    # The erosion treats outside the array as background: a pad of r + 1 empty
    # voxels keeps the dilated set inside, so nothing is clipped.
    occ, off = _padded(volume, r + 1)
    out = _close(occ, r, connectivity)
    return _paste(volume, out, off)


def opening(volume: Volume, radius_vox: int = 1, connectivity: int = 26) -> Volume:
    """Morphological opening (erode then dilate): removes parts thinner than about
    ``2 * radius_vox + 1`` voxels, which at 2 cm includes hands and forearms."""
    r = _check_radius(radius_vox)
    if r == 0 or volume.n_voxels == 0:
        return volume
    occ, off = _padded(volume, r + 1)
    out = _open(occ, r, connectivity)
    return _paste(volume, out, off)


def _label(occ: np.ndarray, connectivity: int = 26) -> tuple[np.ndarray, int]:
    """``scipy.ndimage.label`` with the same numbering; 26-connected runs compiled."""
    if connectivity == 26:
        lab, n = _kern.label26(np.ascontiguousarray(occ, dtype=bool))
        return lab, int(n)
    lab, n = ndi.label(occ, structure(connectivity))
    return lab, int(n)


def count_components(volume: Volume | np.ndarray, connectivity: int = 26) -> int:
    """Number of ``connectivity``-connected object components."""
    occ = volume.occupancy if isinstance(volume, Volume) else np.asarray(volume, bool)
    return _label(occ, connectivity)[1]


def keep_largest_component(volume: Volume, connectivity: int = 26) -> Volume:
    """Keep only the largest ``connectivity``-connected component (ties: lowest label)."""
    if volume.n_voxels == 0:
        return volume
    occ, off = _padded(volume, 0)
    lab, n = _label(occ, connectivity)
    if n <= 1:
        return volume
    sizes = np.bincount(lab.ravel())
    sizes[0] = 0
    return _paste(volume, lab == int(np.argmax(sizes)), off)


def _pack(occ: np.ndarray, lo, hi, pad: int, grid=None) -> np.ndarray:
    """``occ[lo:hi]`` packed along z (``_morphology_kernel``) in a box padded by ``pad``."""
    nw = (int(hi[2] - lo[2]) + 2 * pad + 63) // 64
    f, words, k = grid or _grid_bytes(occ)
    return _mk.pack_box(f, words, k, occ.shape[1], occ.shape[2], np.asarray(lo, np.int64),
                        np.asarray(hi, np.int64), pad, nw)


def _unpack(packed: np.ndarray, nz: int) -> np.ndarray:
    """The bool box of ``packed`` (its first ``nz`` voxels along z)."""
    # Voxel z is bit z % 64 of word z // 64: little-endian bytes, little bit order.
    b = packed.astype("<u8", copy=False).view(np.uint8)
    return np.unpackbits(b, axis=-1, count=nz, bitorder="little").view(bool)


def cleanup(volume: Volume, *, closing: bool | int = True, opening: bool | str = "auto",
            keep_largest: bool = True, max_protrusion_m3: float = MAX_PROTRUSION_M3,
            crop: bool = False) -> Volume:
    """Section 2.2 cleanup: remove fine holes and protrusions without breaking limbs.

    Parameters
    ----------
    volume : Volume
        A raw visual hull.
    closing : bool or int
        26-connected closing radius in voxels (``True`` = 1, ``False`` = 0).
    opening : {"auto", True, False}
        ``"auto"``: 6-connected opening whose large removed pieces (thin limbs,
        > ``max_protrusion_m3``) are put back, skipped if it changes the number
        of components. ``True``: plain 26-connected 3x3x3 opening (destroys 2 cm
        hands). ``False``: none.
    keep_largest : bool
        Keep only the largest 26-connected component (first).
    max_protrusion_m3 : float
        Largest piece the ``"auto"`` opening may delete.
    crop : bool
        Return the occupied box padded by ``closing + 2`` empty voxels (same
        lattice) instead of the input's grid.

    Returns
    -------
    Volume
        On the input's grid (grown if the closing reaches past it), or cropped. Without
        ``keep_largest`` the number of 26-connected components equals the
        input's: a closing that would merge components is applied to each
        component separately, and dropped if that still merges them.

    Notes
    -----
    The box is processed bit-packed along z (:mod:`volcap.skeleton._morphology_kernel`);
    the result is the same as the voxel-wise closing, opening and labelling
    (``tests/skeleton/test_morphology.py`` compares them with scipy).
    """
    if opening not in ("auto", True, False):
        raise ValueError(f"opening: expected 'auto', True or False, got {opening!r}")
    r_close = 1 if closing is True else 0 if closing is False else _check_radius(closing)
    grid = _grid_bytes(volume.occupancy)
    box = _occupied_box(volume.occupancy, grid)
    if box is None:
        return volume
    lo, hi = box
    pad = r_close + 2
    nz = int(hi[2] - lo[2]) + 2 * pad
    occ = _pack(volume.occupancy, lo, hi, pad, grid)
    if keep_largest:
        n0, occ = _kern.largest26(occ)
        n0 = min(n0, 1)
    else:
        n0 = _kern.count26(occ)
    if r_close:
        closed = _mk.close26(occ, r_close)
        # A closing by the cube keeps a 26-connected set connected; it can only
        # merge components, so the count needs checking when there are several.
        if n0 > 1 and _kern.count26(closed) != n0:
            lab, _ = _label(_unpack(occ, nz), 26)
            closed = _pack(_closing_per_component(lab, n0, r_close), (0, 0, 0), lab.shape, 0)
            if _kern.count26(closed) != n0:
                closed = occ
        occ = closed
    if opening == "auto":
        removed, same, out = _mk.auto_opening(occ, _mk.open6(occ), float(volume.pitch) ** 3,
                                              float(max_protrusion_m3))
        # ``same``: the deleted pieces provably left as many components as the closing
        # had. The closing has n0 of them: checked above when n0 > 1, and a 3x3x3
        # closing of one component is one component (each voxel it adds is a
        # 26-neighbour of the set). A wider closing of one component is not
        # checked, so its count is taken. Nothing removed: nothing to count.
        if removed and ((same and (n0 > 1 or r_close <= 1)) or _kern.count26(out) == n0):
            occ = out
    elif opening:
        opened = _mk.open26(occ)
        if _kern.count26(opened) == n0:
            occ = opened
    off = lo - pad
    shape = (*(hi[:2] - lo[:2] + 2 * pad), nz)
    if crop:
        out = np.zeros(shape, bool)
        _mk.paint(out, occ, 0, 0, 0)
        return volume.with_occupancy(out, off)
    # As _paste: on the input's grid, grown where the padded box reaches past it.
    glo = np.minimum(off, 0)
    ghi = np.maximum(off + shape, volume.shape)
    out = np.zeros(tuple(ghi - glo), bool)
    ox, oy, oz = (int(o) for o in off - glo)
    _mk.paint(out, occ, ox, oy, oz)
    if np.any(glo < 0) or np.any(ghi > volume.shape):
        return volume.with_occupancy(out, glo)
    return volume.with_occupancy(out)


def _closing_per_component(lab: np.ndarray, n: int, r: int) -> np.ndarray:
    """Close each component inside its own Voronoi cell so closings cannot touch."""
    cube = structure(26)
    # Nearest-component map; cells are separated by a 1-voxel gap where two meet.
    _, idx = ndi.distance_transform_edt(lab == 0, return_indices=True)
    owner = lab[tuple(idx)]
    grown = ndi.grey_dilation(owner, footprint=cube)
    shrunk = -ndi.grey_dilation(-owner, footprint=cube)
    interior = grown == shrunk  # voxels whose whole neighbourhood has one owner
    out = np.zeros(lab.shape, bool)
    for c in range(1, n + 1):
        comp = _close(lab == c, r)
        out |= comp & (((owner == c) & interior) | (lab == c))
    return out
