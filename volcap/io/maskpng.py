"""Fast reading of a capture's mask PNGs (the 8 silhouettes of every frame, paper section 2.1).

A capture's masks are 8-bit grey PNGs of 0/255 (``synth``, most tools) or 0/1.
For those, libspng (through ``pyspng``) decodes about twice as fast as PIL, and the
binary check is two counts instead of a histogram. Every other file (1-bit or
16-bit masks, colour images, broken files) goes through
:func:`volcap.hull.silhouettes.read_mask`, which gives the same arrays and the
same error messages: this module only changes how fast a valid mask is read.
"""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np

from volcap.hull.silhouettes import read_mask

try:  # optional: the PIL reader is the fallback
    import pyspng
except ImportError:  # pragma: no cover - a dependency of the package
    pyspng = None

__all__ = ["read_mask_fast", "decode_mask_png", "binary_mask", "png_header", "FAST_DECODER"]

#: The decoder used for 8-bit grey masks: ``"pyspng"`` or ``"PIL"`` (not installed).
FAST_DECODER = "pyspng" if pyspng is not None else "PIL"

_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_header(data: bytes) -> tuple[int, int, int, int] | None:
    """``(width, height, bit_depth, colour_type)`` from a PNG's IHDR, ``None`` if not a PNG.

    References
    ----------
    PNG specification (ISO/IEC 15948), section 11.2.2 (IHDR).
    """
    if len(data) < 33 or data[:8] != _SIGNATURE or data[12:16] != b"IHDR":
        return None
    width, height, depth, colour = struct.unpack(">IIBB", data[16:26])
    return width, height, depth, colour


def binary_mask(a: np.ndarray) -> np.ndarray | None:
    """The silhouette of an 8-bit grey mask of 0/255 or 0/1, ``None`` for any other values.

    Parameters
    ----------
    a : ndarray of uint8, (H, W)

    Returns
    -------
    ndarray of bool or None
        ``a == on`` (``on`` = 255 or 1; all ``False`` for an all-black mask), the
        same array :func:`volcap.hull.silhouettes.read_mask` returns.
    """
    nonzero = np.count_nonzero(a)
    if nonzero == 0:
        return np.zeros(a.shape, dtype=bool)
    on = int(a.max())
    if on not in (1, 255):
        return None
    mask = a == on
    return mask if np.count_nonzero(mask) == nonzero else None


def decode_mask_png(data: bytes) -> np.ndarray | None:
    """Decode an 8-bit grey binary mask PNG with libspng; ``None`` when it is anything else.

    Returns ``None`` (never raises) for PNGs of another kind, undecodable bytes,
    non-binary values or when ``pyspng`` is not installed: the caller then reads
    the file with PIL, which gives the error message.
    """
    header = png_header(data)
    if pyspng is None or header is None or header[2:] != (8, 0):
        return None
    try:
        a = pyspng.load(data)
    except (RuntimeError, ValueError):
        return None
    if a.ndim != 2 or a.dtype != np.uint8 or a.shape != (header[1], header[0]):
        return None
    return binary_mask(a)


def read_mask_fast(path: str | Path) -> np.ndarray:
    """Read a mask file as bool ``(H, W)``: :func:`volcap.hull.silhouettes.read_mask`, faster.

    Raises
    ------
    ValueError
        As :func:`volcap.hull.silhouettes.read_mask` (the same message).
    """
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError:
        return read_mask(path)
    mask = decode_mask_png(data)
    return mask if mask is not None else read_mask(path)
