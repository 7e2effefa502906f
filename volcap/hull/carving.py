"""Visual hull by silhouette carving on a voxel grid (paper section 2.1).

The paper restores the person's volume by volume intersection (視体積交差法):
a voxel belongs to the hull iff it lies inside the back-projected silhouette
cone of every camera. We test the voxel *centre*: a voxel is kept iff its
centre projects into a foreground pixel of every mask (pixel centres at
integer coordinates, so the pixel is ``floor(u + 0.5), floor(v + 0.5)``). A
camera that does not see the centre (behind it or outside its image) either
removes the voxel (``unseen="carve"``) or does not constrain it
(``unseen="keep"``).

Voxel centres lie on integer multiples of the pitch, so grids of different
bounds (and trimesh's ``voxelized(pitch)``) share one lattice.

Speed: :class:`Carver` precomputes, per camera and per block of ``block**3``
voxels, the 8x8-pixel tile rectangle that the block's voxel centres project
into. Per frame each mask is reduced to summed-area tables of "tile has any
foreground" / "tile is all foreground" and packed to one 64-bit word per tile (one
pass over 64-bit words); a block dies when a camera's footprint holds no
foreground, and needs no per-voxel test against a camera whose footprint is
entirely foreground. With segmentation noise a speckle pixel lands in nearly every
footprint; then each block is also tested against its *hit masks*, the pixels its
voxel centres land on (one AND per tile, ``_hitmask_kernel``), which is the
per-voxel outcome of the whole block, and then the octants of the blocks left
against theirs. Only blocks near the silhouette surfaces cost per-voxel tests, so
the cost follows the occupied region rather than the grid; a voxel centre is
projected the first time a frame tests it and its pixel looked up in later frames
(:class:`volcap.hull.pixel_table.PixelTable`). :func:`carve` keeps its last few
carvers, so calling it frame after frame pays the set-up once.

Cold start: the set-up tables (the rig's common box, every camera's block
footprints and hit masks, the view count of every voxel centre) depend only on the rig, the
pitch and the box, and take seconds to compute; a :class:`Carver` keeps them
in a verified cache file (:mod:`volcap.io.cache`, by default under
``~/.cache/volcap/carving``), so a second process on the same rig loads them.
"""

from __future__ import annotations

import hashlib
from collections import OrderedDict
from collections.abc import Callable, Sequence
from functools import cache
from pathlib import Path

import numpy as np

from volcap.aot import kernels
from volcap.hull import cameras
from volcap.hull.pixel_table import PixelTable
from volcap.hull.cameras import Rig, common_bounds
from volcap.io.cache import cache_dir, load_arrays, store_arrays
from volcap.volume import Volume

__all__ = ["Carver", "carve", "brute_force_carve", "grid_for_bounds", "UNSEEN_POLICIES"]

UNSEEN_POLICIES = ("carve", "keep")
#: Largest grid a carver accepts (1 GB of occupancy; the 2 cm studio is 3.8 M).
MAX_GRID_VOXELS = 1e9
_TILE = 8  # pixels; one uint64 word of a bool mask row
#: Bump when the cached set-up tables change meaning (their layout here); a change
#: of the kernels or of the camera model changes the key by itself (:func:`_code_stamp`).
_TABLES_VERSION = 3

kern = kernels("volcap.hull._carving_kernel")
hkern = kernels("volcap.hull._hitmask_kernel")


def _pack_camera(cam) -> np.ndarray:
    """One camera as the kernels' float64 row (layout in ``_carving_kernel``)."""
    K, R, t, d = cam.K, cam.R, cam.t, cam.dist
    return np.array([K[0, 0], K[0, 1], K[0, 2], K[1, 1], K[1, 2], *R.reshape(-1), *t, *d,
                     cam.width, cam.height], dtype=np.float64)


@cache
def _code_stamp() -> bytes:
    """SHA-256 of the code that computes the cached tables (kernels, cameras, this file)."""
    h = hashlib.sha256()
    for path in (kern.__file__, hkern.__file__, cameras.__file__, __file__):
        try:
            h.update(Path(path).read_bytes())
        except (OSError, TypeError):  # no source file (a frozen install): the version alone
            h.update(str(path).encode())
    return h.digest()


def grid_for_bounds(bounds, pitch: float) -> tuple[np.ndarray, tuple[int, int, int]]:
    """Integer lattice index of the first voxel and the grid shape for a box.

    The grid holds every voxel centre ``k * pitch`` inside ``[lo, hi]`` (metres).

    Returns
    -------
    ilo : (3,) int64
        Lattice index of voxel ``[0, 0, 0]`` (its centre is ``ilo * pitch``).
    shape : tuple of 3 ints
    """
    pitch = float(pitch)
    if not np.isfinite(pitch) or pitch <= 0:
        raise ValueError(f"pitch: expected a positive number of metres, got {pitch!r}")
    try:
        lo, hi = (np.asarray(b, dtype=np.float64).reshape(3) for b in bounds)
    except (TypeError, ValueError):
        raise ValueError(f"bounds: expected (lo(3), hi(3)) in metres, got {bounds!r}") from None
    if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):
        raise ValueError("bounds: contains NaN or infinity")
    # A tiny tolerance keeps a bound given as an exact multiple of the pitch inside.
    ilo = np.ceil(lo / pitch - 1e-9).astype(np.int64)
    ihi = np.floor(hi / pitch + 1e-9).astype(np.int64)
    shape = ihi - ilo + 1
    if np.any(shape <= 0):
        raise ValueError(f"bounds: empty box lo={lo.tolist()} hi={hi.tolist()} at pitch {pitch}")
    if np.prod(shape, dtype=np.float64) > MAX_GRID_VOXELS:
        raise ValueError(f"bounds: grid of {' x '.join(map(str, shape))} voxels at pitch {pitch} m "
                         f"exceeds {MAX_GRID_VOXELS:.0e} voxels; use a smaller box or a coarser pitch")
    return ilo, tuple(int(s) for s in shape)


def _check_masks(rig: Rig, masks) -> list[np.ndarray]:
    masks = list(masks)
    if len(masks) != len(rig):
        raise ValueError(f"masks: expected {len(rig)} masks (one per camera), got {len(masks)}")
    out = []
    for cam, m in zip(rig, masks):
        m = np.asarray(m)
        if m.shape != (cam.height, cam.width):
            raise ValueError(f"masks[{cam.name}]: expected shape ({cam.height}, {cam.width}), "
                             f"got {m.shape}")
        if m.dtype != bool:
            m = m != 0
        out.append(np.ascontiguousarray(m))
    return out


def _check_policy(unseen: str) -> bool:
    if unseen not in UNSEEN_POLICIES:
        raise ValueError(f"unseen: expected one of {UNSEEN_POLICIES}, got {unseen!r}")
    return unseen == "carve"


_NOT_USED = np.ones((1, 1, 1), bool)


class Carver:
    """Reusable silhouette carver for one rig, pitch and box.

    Parameters
    ----------
    rig : Rig
    pitch : float
        Voxel edge in metres (paper: 0.02).
    bounds : (lo(3), hi(3)) or None
        Box in metres; default :func:`volcap.hull.cameras.common_bounds` of the rig.
    block : int
        Edge of the blocks in voxels.
    hits_after : int
        Test the blocks against their hit masks (the pixels their voxel centres land
        on) from the first frame whose footprint test leaves more than this many
        blocks alive on. With segmentation noise a speckle pixel falls into nearly
        every block's footprint, and only the pixels the centres land on still cull:
        the stick figure's noisy masks leave 4,084 of 7,935 blocks of 8 to the
        footprints and 221 to the hit masks (docs/performance.md); the octants of the
        blocks left (with an even ``block``) are tested the same way. The hit masks (30
        MB for the blocks and 65 MB for their octants for the 2 cm studio) are loaded
        then, so clean silhouettes (about 100 blocks alive) never pay for them; -1: from
        the first frame on. Results are identical either way.
    cache : bool or path
        Keep the set-up tables in the user cache (True, :func:`volcap.io.cache.cache_dir`),
        in this directory, or nowhere (False). Cached and computed tables are identical.

    Attributes
    ----------
    ilo : (3,) int64
        Lattice index of voxel ``[0, 0, 0]``; ``origin = ilo * pitch``.
    shape : tuple of 3 ints
    last_stats : dict
        Work of the last :meth:`carve`: ``blocks``, ``blocks_alive`` (after the block
        tests), ``hit_masks`` (whether the hit masks were used), ``voxels`` (grid
        size), ``voxels_projected`` (per-voxel tests over all cameras: a projection, or
        the look-up of a pixel an earlier frame projected).
    """

    def __init__(self, rig: Rig, pitch: float = 0.02, bounds=None, *, block: int = 8,
                 hits_after: int = 512, cache: bool | str | Path = True):
        self.rig = rig
        self.pitch = float(pitch)
        self.block = int(block)
        if self.block < 1:
            raise ValueError(f"block: expected a positive number of voxels, got {block!r}")
        self.hits_after = int(hits_after)
        self._hit_tables: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        self._part_tables: tuple[np.ndarray, ...] | None = None
        self._params = [_pack_camera(c) for c in rig]
        self._param_rows = np.stack(self._params)
        self._sat_shape = (len(rig), -(-max(c.height for c in rig) // _TILE) + 1,
                           -(-max(c.width for c in rig) // _TILE) + 1, 2)
        self._bits_shape = (len(rig), self._sat_shape[1] - 1, self._sat_shape[2] - 1)
        if self._bits_shape[1] * self._bits_shape[2] * 64 >= 2 ** 32 - 1:
            # the pixel table stores a pixel's bit in the packed mask + 1 in 32 bits
            raise ValueError("rig: images of 2**32 - 1 pixels or more are not supported")
        # tile counts fit int16 up to 32,767 tiles (12,288 for 1024x768): half the cache
        small = self._sat_shape[1] * self._sat_shape[2] < 2 ** 15
        self._sat_dtype = np.int16 if small else np.int32
        self._cache = cache_dir("carving") if cache is True else (Path(cache) if cache else None)
        rig_key = (f"carving tables {_TABLES_VERSION}, tile {_TILE}, {len(self._params)} cameras\n"
                   .encode() + _code_stamp() + self._param_rows.tobytes())
        if bounds is None:
            box = self._cached(rig_key + b"\ncommon_bounds",
                               lambda: dict(zip(("lo", "hi"), common_bounds(rig))))
            bounds = (box["lo"], box["hi"])
        self.bounds = tuple(np.asarray(b, dtype=np.float64).reshape(3) for b in bounds)
        self.ilo, self.shape = grid_for_bounds(bounds, self.pitch)
        self.origin = self.ilo * self.pitch
        self._key = (rig_key + np.array([self.pitch]).tobytes() + self.ilo.tobytes()
                     + np.array([*self.shape, self.block], np.int64).tobytes())
        tables = self._cached(self._key + b"\nfootprints", self._footprints)
        self._rects, self._unseen = tables["rect"], tables["unseen"]
        self.n_blocks = len(self._unseen)
        self.last_stats: dict = {}
        self._views: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        self._kept: dict[int, np.ndarray] = {}
        self._pixels = PixelTable(self.n_blocks, len(rig), self.block ** 3)

    def _cached(self, key: bytes, compute: Callable[[], dict]) -> dict:
        """``compute()`` (a dict of arrays), from the cache when it holds a verified copy."""
        hit = load_arrays(self._cache, key)
        if hit is not None:
            return hit
        out = {k: np.asarray(v) for k, v in compute().items()}
        store_arrays(self._cache, key, out)
        return out

    def _footprints(self) -> dict:
        shape = np.array(self.shape, np.int64)
        rects, unseen = zip(*(kern.footprints(P, self.ilo, shape, self.pitch, self.block,
                                              _TILE) for P in self._params))
        # cameras side by side: a block's tests against every camera read adjacent memory;
        # tile indices as int16 when they fit (half the bytes every frame's block tests read)
        rect = np.stack(rects, axis=1)
        small = max(max(c.width, c.height) for c in self.rig) // _TILE < np.iinfo(np.int16).max
        return {"rect": rect.astype(np.int16) if small else rect,
                "unseen": np.stack(unseen, axis=1)}

    def hit_tables(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The blocks' hit masks (``_hitmask_kernel``): ``(first, words, order)``, block
        ``b``'s words from ``words[first[b]]`` on, camera after camera smallest footprint
        first as ``order[b]`` lists them, each as many words as its footprint has tiles
        (loaded once)."""
        if self._hit_tables is None:
            t = self._cached(self._key + b"\nhit masks", self._hit_masks)
            self._hit_tables = (t["first"], t["words"], t["order"])
        return self._hit_tables

    def part_tables(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The hit masks of the blocks' octants: ``(rect, unseen, start, words)``
        (``_hitmask_kernel.part_footprints``, ``part_hit_masks``; loaded once)."""
        if self._part_tables is None:
            t = self._cached(self._key + b"\noctant hit masks", self._part_hit_masks)
            self._part_tables = (t["rect"], t["unseen"], t["start"], t["words"])
        return self._part_tables

    def _part_hit_masks(self) -> dict:
        shape = np.array(self.shape, np.int64)
        rect, unseen = hkern.part_footprints(self._param_rows, self.ilo, shape, self.pitch,
                                             self.block)
        r = rect.astype(np.int64)
        size = np.where(r[..., 0] >= 0, (r[..., 1] - r[..., 0] + 1) * (r[..., 3] - r[..., 2] + 1),
                        0)
        start = np.zeros(size.size + 1, np.int64)
        np.cumsum(size.reshape(-1), out=start[1:])
        words = hkern.part_hit_masks(self._param_rows, self.ilo, shape, self.pitch, self.block,
                                     rect, start)
        # tile indices fit int16 for images up to 262,136 pixels a side, unseen counts
        # uint8 for octants of up to 6**3 voxels: 4.6 instead of 10 MB for the 2 cm studio
        small = max(max(c.width, c.height) for c in self.rig) // _TILE < np.iinfo(np.int16).max
        return {"rect": rect.astype(np.int16) if small else rect,
                "unseen": unseen.astype(np.uint8) if (self.block // 2) ** 3 < 256 else unseen,
                "start": start, "words": words}

    def _hit_masks(self) -> dict:
        r = self._rects.astype(np.int64)
        size = np.where(r[..., 0] >= 0, (r[..., 1] - r[..., 0] + 1) * (r[..., 3] - r[..., 2] + 1),
                        0)
        # smallest footprint first: the fewest words to read, and the fewest pixels for
        # speckle to hit, so the likeliest to kill; a block's words in that order, so
        # the cameras it is tested against first are adjacent in memory
        order = np.argsort(size, axis=1, kind="stable")
        ordered = np.take_along_axis(size, order, axis=1)
        ends = np.cumsum(ordered.reshape(-1)).reshape(size.shape)
        start = np.empty(size.size + 1, np.int64)
        np.put_along_axis(start[:-1].reshape(size.shape), order, ends - ordered, axis=1)
        start[-1] = ends[-1, -1]
        words = hkern.hit_masks(self._param_rows, self.ilo, np.array(self.shape, np.int64),
                                self.pitch, self.block, self._rects.astype(np.int32), start)
        # per block only where its words start: the kernel adds up the footprints
        return {"first": ends[:, 0] - ordered[:, 0], "words": words,
                "order": order.astype(np.uint8)}

    def _unseen_kept(self, min_views: int) -> np.ndarray:
        """Per block and camera, the voxels at least ``min_views`` cameras see that the
        camera does not (cached per ``min_views``)."""
        if min_views not in self._kept:
            ok = self.seen_by(min_views)[0]
            self._kept[min_views] = self._cached(
                self._key + f"\nunseen of {min_views} views".encode(),
                lambda: {"count": hkern.unseen_counts(self._param_rows, self.ilo,
                                                      np.array(self.shape, np.int64),
                                                      self.pitch, self.block, ok)})["count"]
        return self._kept[min_views]

    def _view_counts(self) -> dict:
        return {"count": kern.view_counts(np.stack(self._params), self.ilo,
                                          np.array(self.shape, np.int64), self.pitch)}

    def seen_by(self, min_views: int) -> tuple[np.ndarray, np.ndarray]:
        """Voxels whose centre at least ``min_views`` cameras see, and the blocks holding any.

        Computed once per ``min_views`` (a projection of every grid centre into every
        camera, the compiled form of :meth:`volcap.hull.cameras.Camera.pixel_index`)
        and cached.
        """
        if min_views not in self._views:
            nx, ny, nz = self.shape
            count = self._cached(self._key + b"\nview_counts", self._view_counts)["count"]
            ok = count >= min_views
            b = self.block
            nb = -(-np.array(self.shape) // b)
            pad = np.zeros(tuple(nb * b), bool)
            pad[:nx, :ny, :nz] = ok
            blocks = pad.reshape(nb[0], b, nb[1], b, nb[2], b).any(axis=(1, 3, 5)).ravel()
            self._views[min_views] = (ok, blocks.astype(np.uint8))
        return self._views[min_views]

    def carve(self, masks: Sequence[np.ndarray], unseen: str = "carve", *,
              crop: bool = False, min_views: int | None = None) -> Volume:
        """Carve the hull of ``masks`` (one bool ``(H, W)`` per camera, rig order).

        With ``crop=True`` the volume covers only the blocks that survive the
        footprint test (a box around the hull, on the same lattice), which saves
        allocating and scanning the whole grid downstream.

        With ``min_views=m`` a voxel is kept iff at least ``m`` cameras see it and
        it projects inside the silhouette of every camera that sees it (``unseen``
        is then ignored). Near the edge of the common field of view this keeps the
        limbs that a camera or two cannot see, where ``unseen="carve"`` cuts them
        off, without the phantom cones ``unseen="keep"`` leaves where only one or
        two cameras look.
        """
        if min_views is not None:
            if not 1 <= int(min_views) <= len(self.rig):
                raise ValueError(f"min_views: expected 1..{len(self.rig)}, got {min_views!r}")
            seen_ok, block_ok = self.seen_by(int(min_views))
            unseen = "keep"
        carve_unseen = _check_policy(unseen)
        masks = _check_masks(self.rig, masks)
        state = np.ones(self.n_blocks, np.uint8) if min_views is None else block_ok.copy()
        sats = np.empty(self._sat_shape, self._sat_dtype)
        bits = np.empty(self._bits_shape, np.uint64)
        for q, (cam, m) in enumerate(zip(self.rig, masks)):
            if cam.width % _TILE == 0:
                kern.tile_tables_words(m.view(np.uint8).view(np.uint64), cam.height, _TILE,
                                       sats, bits, q)
            else:
                kern.tile_tables_bytes(m.view(np.uint8), _TILE, sats, bits, q)
        use_hits = self._hit_tables is not None
        if not use_hits:
            fresh = state.copy()
            need = kern.classify_blocks(state, self._rects, self._unseen, sats, carve_unseen)
            if np.count_nonzero(state) > self.hits_after:
                use_hits, state = True, fresh  # for this frame and the ones after
        if use_hits:
            kept = self._unseen if min_views is None else self._unseen_kept(int(min_views))
            need, alive = hkern.classify_hits(state, self._rects, self._unseen, kept, sats,
                                              *self.hit_tables(), bits, carve_unseen, crop)
            alive = np.flatnonzero(alive)
        else:
            alive = np.flatnonzero(state)
        shape = np.array(self.shape, np.int64)
        voff = np.zeros(3, np.int64)
        if crop:
            boxed = np.flatnonzero(state)  # the blocks the footprint tests leave
            if len(boxed) == 0:
                return Volume(np.zeros((1, 1, 1), bool), self.origin.copy(), self.pitch)
            nb = -(-shape // self.block)
            bidx = np.stack(np.unravel_index(boxed, tuple(nb)), axis=1)
            voff = bidx.min(axis=0) * self.block
            vhi = np.minimum((bidx.max(axis=0) + 1) * self.block, shape)
            occ = np.zeros(tuple(vhi - voff), bool)
        else:
            occ = np.zeros(self.shape, bool)
        if use_hits and self.block % 2 == 0:
            parts = 8
            need, live = hkern.classify_parts(alive, need, *self.part_tables(), bits,
                                              carve_unseen)
        else:
            parts, need, live = 1, need[alive], np.ones(len(alive), np.uint8)
        tested = alive[need.reshape(len(alive), parts * len(self.rig)).any(axis=1)]
        # with min_views, only the voxels enough cameras see can be set
        use_seen = min_views is not None
        seen = seen_ok if use_seen else _NOT_USED
        with self._pixels.lock:
            slots, pixels = self._pixels.rows_for(tested)
            projected = kern.carve_voxels(occ, voff, shape, alive, parts, need, live,
                                          self._param_rows, bits, self.ilo, self.pitch,
                                          self.block, carve_unseen, slots, pixels, seen,
                                          use_seen)
        self.last_stats = {"blocks": self.n_blocks, "blocks_alive": int(len(alive)),
                           "hit_masks": use_hits, "voxels": int(np.prod(shape)),
                           "voxels_projected": int(projected)}
        return Volume(occ, (self.ilo + voff) * self.pitch, self.pitch)


def carve(rig: Rig, masks: Sequence[np.ndarray], *, pitch: float = 0.02, bounds=None,
          unseen: str = "carve", crop: bool = False) -> Volume:
    """Visual hull of silhouettes on a voxel grid (paper section 2.1).

    Parameters
    ----------
    rig : Rig
        Calibrated cameras.
    masks : sequence of (H, W) bool arrays
        Silhouettes in rig camera order (``True`` = person).
    pitch : float
        Voxel edge in metres (paper: 2 cm).
    bounds : (lo(3), hi(3)) or None
        Box in metres; default the rig's common volume (:func:`common_bounds`).
    unseen : {"carve", "keep"}
        What a camera that does not see a voxel centre does to it.
    crop : bool
        Return only a box around the hull (see :meth:`Carver.carve`) instead of
        the whole ``bounds`` grid.

    Returns
    -------
    Volume
        ``origin`` is a multiple of ``pitch``; voxel ``[i, j, k]`` is kept iff its
        centre projects into a foreground pixel of every camera that sees it
        (and, with ``"carve"``, every camera sees it).

    Examples
    --------
    A ball of radius 0.3 m seen by the paper's 8-camera studio (section 3.1), at a
    small image size and a 10 cm pitch; its silhouettes are the pixels its points
    project to:

    >>> import numpy as np
    >>> from volcap.hull.cameras import studio8
    >>> rig = studio8(width=160, height=120)
    >>> g = np.mgrid[-0.3:0.3:61j, -0.3:0.3:61j, -0.3:0.3:61j].reshape(3, -1).T
    >>> points = g[np.linalg.norm(g, axis=1) <= 0.3] + (0.0, 0.0, 0.8)
    >>> masks = []
    >>> for camera in rig.cameras:
    ...     rows, cols, seen = camera.pixel_index(points)
    ...     mask = np.zeros((camera.height, camera.width), bool)
    ...     mask[rows[seen], cols[seen]] = True
    ...     masks.append(mask)
    >>> box = ((-0.5, -0.5, 0.3), (0.5, 0.5, 1.3))
    >>> hull = carve(rig, masks, pitch=0.1, bounds=box)
    >>> hull.shape, hull.n_voxels
    ((11, 11, 11), 140)
    >>> bool(hull.occupancy[5, 5, 5]), bool(hull.occupancy[0, 0, 0])  # centre, corner
    (True, False)

    The block-pruned carver keeps exactly the voxels of the per-voxel reference:

    >>> hull.equals(brute_force_carve(rig, masks, pitch=0.1, bounds=box))
    True

    References
    ----------
    Paper section 2.1 (volume intersection from 8 calibrated ceiling cameras).
    """
    _check_policy(unseen)
    return _cached_carver(rig, pitch, bounds).carve(masks, unseen, crop=crop)


_CARVERS: "OrderedDict[tuple, Carver]" = OrderedDict()
_CARVER_CACHE_SIZE = 4


def _cached_carver(rig: Rig, pitch: float, bounds) -> Carver:
    """Reuse the set-up of recent (rig, pitch, bounds): repeated ``carve`` calls on a
    sequence cost the per-frame time only. Rigs are immutable and compared by identity."""
    key_bounds = None if bounds is None else tuple(
        tuple(float(x) for x in np.asarray(b, dtype=np.float64).reshape(-1)) for b in bounds)
    key = (id(rig), float(pitch), key_bounds)
    hit = _CARVERS.get(key)
    if hit is not None and hit.rig is rig:
        _CARVERS.move_to_end(key)
        return hit
    carver = Carver(rig, pitch, bounds)
    _CARVERS[key] = carver
    while len(_CARVERS) > _CARVER_CACHE_SIZE:
        _CARVERS.popitem(last=False)
    return carver


def brute_force_carve(rig: Rig, masks: Sequence[np.ndarray], pitch: float = 0.02, bounds=None,
                      unseen: str = "carve") -> Volume:
    """Per-voxel numpy reference of :func:`carve` (slow; for tests)."""
    carve_unseen = _check_policy(unseen)
    masks = _check_masks(rig, masks)
    if bounds is None:
        bounds = common_bounds(rig)
    ilo, shape = grid_for_bounds(bounds, pitch)
    idx = np.indices(shape).reshape(3, -1).T
    centers = (ilo + idx) * float(pitch)
    keep = np.ones(len(centers), bool)
    for cam, m in zip(rig, masks):
        rows, cols, seen = cam.pixel_index(centers)
        hit = np.zeros(len(centers), bool)
        hit[seen] = m[rows[seen], cols[seen]]
        keep &= hit | (~seen & (not carve_unseen))
    return Volume(keep.reshape(shape), ilo * float(pitch), float(pitch))
