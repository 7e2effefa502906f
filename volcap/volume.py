"""The occupancy-grid record shared by every stage (paper section 2.1).

A :class:`Volume` is a boolean array indexed ``[i, j, k]`` along world x, y, z,
with ``origin`` the world position (metres) of the *centre* of voxel ``[0, 0, 0]``
and ``pitch`` the voxel edge length (metres). World frame: metres, +Z up.
"""

from __future__ import annotations

import io
import struct
import zipfile
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from volcap.io.atomic import atomic_write_bytes

__all__ = ["Volume", "load_volume", "load_npz", "save_volume"]


@dataclass(frozen=True, eq=False)
class Volume:
    """Boolean occupancy grid.

    Parameters
    ----------
    occupancy : (nx, ny, nz) bool ndarray
        ``True`` where the voxel is inside the object.
    origin : (3,) float ndarray
        World coordinates (metres) of the centre of voxel ``[0, 0, 0]``.
    pitch : float
        Voxel edge length in metres.

    Examples
    --------
    >>> import numpy as np
    >>> occ = np.zeros((4, 4, 4), bool)
    >>> occ[1:3, 1:3, 1:3] = True
    >>> vol = Volume(occ, origin=(0.0, 0.0, 0.0), pitch=0.02)
    >>> vol.shape, vol.n_voxels
    ((4, 4, 4), 8)
    >>> vol.index_to_world([3, 0, 0]).tolist()
    [0.06, 0.0, 0.0]
    """

    occupancy: np.ndarray
    origin: np.ndarray
    pitch: float

    def __post_init__(self):
        occ = np.asarray(self.occupancy)
        if occ.ndim != 3:
            raise ValueError(f"occupancy must be a 3-D array, got shape {occ.shape}")
        origin = np.asarray(self.origin, dtype=np.float64).reshape(-1)
        if origin.shape != (3,) or not np.all(np.isfinite(origin)):
            raise ValueError(f"origin must be 3 finite numbers, got {self.origin!r}")
        pitch = float(self.pitch)
        if not np.isfinite(pitch) or pitch <= 0:
            raise ValueError(f"pitch must be a positive number of metres, got {self.pitch!r}")
        object.__setattr__(self, "occupancy", occ.astype(bool, copy=False))
        object.__setattr__(self, "origin", origin)
        object.__setattr__(self, "pitch", pitch)

    @property
    def shape(self) -> tuple[int, int, int]:
        return tuple(self.occupancy.shape)

    @property
    def n_voxels(self) -> int:
        """Number of occupied voxels."""
        return int(np.count_nonzero(self.occupancy))

    @property
    def voxel_volume_m3(self) -> float:
        return self.pitch ** 3

    def index_to_world(self, ijk) -> np.ndarray:
        """Voxel indices ``(..., 3)`` to world coordinates of their centres (metres)."""
        return self.origin + np.asarray(ijk, dtype=np.float64) * self.pitch

    def world_to_index(self, xyz) -> np.ndarray:
        """World coordinates ``(..., 3)`` to the nearest voxel indices (may be out of range)."""
        return np.rint((np.asarray(xyz, dtype=np.float64) - self.origin) / self.pitch).astype(np.int64)

    def occupied_centers(self) -> np.ndarray:
        """World coordinates ``(n, 3)`` of the centres of occupied voxels."""
        return self.index_to_world(np.argwhere(self.occupancy))

    def with_occupancy(self, occupancy: np.ndarray, offset=(0, 0, 0)) -> "Volume":
        """A volume on the same lattice; ``offset`` is the index of the new ``[0,0,0]``."""
        return Volume(occupancy, self.origin + np.asarray(offset) * self.pitch, self.pitch)

    def crop(self, margin: int = 1) -> tuple["Volume", np.ndarray]:
        """Crop to the occupied bounding box plus ``margin`` empty voxels.

        Returns the cropped volume and the index offset of its ``[0, 0, 0]`` in ``self``
        (the margin may extend past the original array; it is padded with ``False``).
        """
        occ = self.occupancy
        # per-axis projections: ~50x faster than argwhere on a full capture grid
        spans = [np.flatnonzero(occ.any(axis=tuple(a for a in range(3) if a != ax)))
                 for ax in range(3)]
        if len(spans[0]) == 0:
            return self.with_occupancy(np.zeros((1, 1, 1), bool)), np.zeros(3, np.int64)
        lo = np.array([s[0] for s in spans]) - margin
        hi = np.array([s[-1] for s in spans]) + margin + 1
        out = np.zeros(tuple(hi - lo), bool)
        src_lo = np.maximum(lo, 0)
        src_hi = np.minimum(hi, self.shape)
        out[tuple(slice(a - l, b - l) for a, b, l in zip(src_lo, src_hi, lo))] = \
            self.occupancy[tuple(slice(a, b) for a, b in zip(src_lo, src_hi))]
        return self.with_occupancy(out, lo), lo

    def equals(self, other: "Volume") -> bool:
        return (self.shape == other.shape and self.pitch == other.pitch
                and np.allclose(self.origin, other.origin)
                and np.array_equal(self.occupancy, other.occupancy))


def save_volume(volume: Volume, path: str | Path, **extra: np.ndarray) -> None:
    """Write ``volume`` to an NPZ file atomically.

    Keys: ``occupancy`` (bool), ``origin`` (3 floats, metres, centre of voxel
    [0,0,0]), ``pitch`` (metres), plus any ``extra`` arrays (e.g. ``parts``).
    """
    buf = io.BytesIO()
    np.savez_compressed(buf, occupancy=volume.occupancy, origin=volume.origin,
                        pitch=np.float64(volume.pitch), **extra)
    atomic_write_bytes(path, buf.getvalue())


def load_npz(path: str | Path, keys, optional=()) -> dict[str, np.ndarray]:
    """Read the named arrays of an NPZ archive (``allow_pickle=False``).

    Parameters
    ----------
    path : str or Path
    keys : iterable of str
        Arrays that must be present.
    optional : iterable of str
        Arrays read when present.

    Returns
    -------
    dict str -> ndarray

    Raises
    ------
    FileNotFoundError
        ``path`` does not exist.
    ValueError
        ``"<path>: ..."`` for a file that is not an NPZ archive (a plain ``.npy``,
        a pickle, a corrupt or truncated archive, an array too large for memory)
        and for missing keys.
    """
    path = Path(path)
    keys, optional = list(keys), list(optional)
    try:
        data = np.load(path, allow_pickle=False)
        if not isinstance(data, np.lib.npyio.NpzFile):
            raise ValueError(f"{path}: not an NPZ archive (a single .npy array)")
        with data:
            missing = [k for k in keys if k not in data.files]
            if missing:
                raise ValueError(f"{path}: missing key(s) {', '.join(missing)} "
                                 f"(has {', '.join(data.files) or 'none'})")
            return {k: data[k] for k in keys + [k for k in optional if k in data.files]}
    except FileNotFoundError:
        raise
    except ValueError as exc:
        if str(exc).startswith(str(path)):
            raise
        raise ValueError(f"{path}: not a readable NPZ volume ({exc})") from None
    except MemoryError:
        raise ValueError(f"{path}: not a readable NPZ volume (an array is too large "
                         "for memory)") from None
    except (OSError, EOFError, zipfile.BadZipFile, zlib.error, KeyError, TypeError,
            struct.error, NotImplementedError, AttributeError) as exc:
        # numpy and zipfile let these out for corrupt or truncated archives
        raise ValueError(f"{path}: not a readable NPZ volume "
                         f"({type(exc).__name__}: {exc})") from None


def load_volume(path: str | Path) -> Volume:
    """Read a volume NPZ written by :func:`save_volume` (extra keys are ignored).

    Raises
    ------
    ValueError
        Naming the file and the missing or malformed key, for a file that is not
        an NPZ archive and for an empty (zero-size) occupancy grid.
    """
    path = Path(path)
    data = load_npz(path, ("occupancy", "origin", "pitch"))
    occ, origin, pitch = data["occupancy"], data["origin"], data["pitch"]
    if occ.ndim != 3:
        raise ValueError(f"{path}: occupancy: expected a 3-D array, got shape {occ.shape}")
    if occ.size == 0:
        raise ValueError(f"{path}: occupancy: empty grid of shape {occ.shape} "
                         "(every axis needs at least one voxel)")
    if occ.dtype != bool and (occ.dtype.kind not in "iu" or not np.isin(occ, (0, 1)).all()):
        raise ValueError(f"{path}: occupancy: expected booleans, got dtype {occ.dtype}")
    for key, arr in (("origin", origin), ("pitch", pitch)):
        if arr.dtype.kind not in "iuf":
            raise ValueError(f"{path}: {key}: expected numbers, got dtype {arr.dtype}")
    if pitch.size != 1:
        raise ValueError(f"{path}: pitch: expected one number, got shape {pitch.shape}")
    try:
        return Volume(occ, origin, float(pitch.reshape(-1)[0]))
    except (ValueError, IndexError, TypeError) as exc:
        raise ValueError(f"{path}: {exc}") from None
