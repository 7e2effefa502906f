"""Fast reading of a capture's mask PNGs (the 8 silhouettes of every frame, paper section 2.1).

A capture's masks are 8-bit grey PNGs of 0/255 (``synth``, most tools) or 0/1. The
plain ones (IHDR, IDAT chunks, IEND: what PIL and so ``CaptureWriter`` write) are
decoded here: the image data is inflated by zlib-ng (``zlib_ng``; the standard
``zlib`` when it is missing: the same bytes, ten times slower on these masks) and
unfiltered by a compiled kernel that checks on the way that the mask is binary
(:mod:`volcap.io._png_kernel`). Every other file (other chunks, 1-bit or 16-bit
masks, interlaced, palette or colour images, non-binary values, broken files) goes
through :func:`volcap.hull.silhouettes.read_mask`, which gives the same arrays and
the same error messages: this module only changes how fast a valid mask is read.

A file is decoded here only when it is well formed in every respect that PIL could
object to (every chunk's CRC, a complete zlib stream with its Adler-32 and nothing
after it, exactly the image's bytes, a pixel count within PIL's decompression-bomb
limit); so no file reads here that PIL would refuse.
"""

from __future__ import annotations

import struct
import zlib
from functools import cache
from pathlib import Path

import numpy as np
from PIL import Image

from volcap.aot import kernels
from volcap.hull.silhouettes import read_mask

try:  # optional: the standard zlib inflates the same streams, slower
    from zlib_ng import zlib_ng as _inflate
except ImportError:  # pragma: no cover - a dependency of the package
    _inflate = zlib

__all__ = ["read_mask_fast", "decode_mask_png", "binary_mask", "png_header", "FAST_DECODER",
           "INFLATE"]

#: The inflater of the plain 8-bit grey masks decoded here: ``"zlib-ng"`` or ``"zlib"``.
INFLATE = "zlib-ng" if _inflate is not zlib else "zlib"
#: The decoder of a capture's masks, as benchmarks report it.
FAST_DECODER = f"{INFLATE} + compiled unfilter"

_SIGNATURE = b"\x89PNG\r\n\x1a\n"
#: Length and type of an IHDR chunk of the standard 13 bytes (ISO/IEC 15948, 11.2.2).
_IHDR = b"\x00\x00\x00\x0dIHDR"
#: Bit depth, colour type, compression, filter and interlace methods decoded here:
#: 8-bit greyscale, deflate, adaptive filtering, not interlaced (11.2.2).
_PLAIN_GREY8 = (8, 0, 0, 0, 0)
_MAX_DIM = 2**31 - 1  # width and height limit (11.2.2)


@cache
def _unfilter():
    # looked up on first use: importing this module costs no kernel load
    return kernels("volcap.io._png_kernel").unfilter_mask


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


def _crc_ok(data: memoryview, start: int, length: int) -> bool:
    """The CRC of the chunk at ``start`` (over its type and data, ISO/IEC 15948 5.3, 5.5)."""
    end = start + 8 + length
    return zlib.crc32(data[start + 4:end]) == int.from_bytes(data[end:end + 4], "big")


def _plain_image_data(data: bytes) -> tuple[int, int, bytes | memoryview] | None:
    """``(width, height, zlib stream)`` of a plain 8-bit grey PNG, else ``None``.

    Plain: the signature, a 13-byte IHDR of :data:`_PLAIN_GREY8` with 0 < width,
    height < 2**31, one or more IDAT chunks, a zero-length IEND that ends the file,
    every CRC right (ISO/IEC 15948 sections 5.2-5.5, 11.2.2-11.2.5), and at most
    ``PIL.Image.MAX_IMAGE_PIXELS`` pixels (beyond it PIL warns or refuses the file).
    """
    if len(data) < 57 or data[:8] != _SIGNATURE or data[8:16] != _IHDR:
        return None
    width, height, *kind = struct.unpack_from(">IIBBBBB", data, 16)
    if tuple(kind) != _PLAIN_GREY8 or not (0 < width <= _MAX_DIM and 0 < height <= _MAX_DIM):
        return None
    view = memoryview(data)  # slices without copies
    if not _crc_ok(view, 8, 13):
        return None
    limit = Image.MAX_IMAGE_PIXELS
    if limit is not None and width * height > limit:
        return None
    parts, pos = [], 33
    while pos + 12 <= len(data):
        length = int.from_bytes(data[pos:pos + 4], "big")
        ctype, end = data[pos + 4:pos + 8], pos + 12 + length
        if end > len(data) or not _crc_ok(view, pos, length):
            return None
        if ctype == b"IEND":
            ok = length == 0 and end == len(data) and parts
            if not ok:
                return None
            return width, height, parts[0] if len(parts) == 1 else b"".join(parts)
        if ctype != b"IDAT":  # any other chunk: PIL decides what it means
            return None
        parts.append(view[pos + 8:pos + 8 + length])
        pos = end
    return None


def decode_mask_png(data: bytes) -> np.ndarray | None:
    """Decode a plain 8-bit grey binary mask PNG; ``None`` when it is anything else.

    The caller then reads the file with PIL, which gives the array or the error
    message.

    Parameters
    ----------
    data : bytes
        The whole file.

    Returns
    -------
    ndarray of bool, (H, W), or None
        The silhouette, equal to :func:`volcap.hull.silhouettes.read_mask`'s; ``None``
        (never an exception) for a PNG that is not plain (see
        :func:`_plain_image_data`), whose zlib stream is not complete and exact
        (ISO/IEC 15948 section 10: zlib format, deflate, Adler-32 checked), with an
        unknown filter type, or whose values are not 0/1 or 0/255.
    """
    plain = _plain_image_data(data)
    if plain is None:
        return None
    width, height, stream = plain
    size = height * (width + 1)  # a filter type byte per scanline (section 9.2)
    inflater = _inflate.decompressobj()
    try:
        raw = inflater.decompress(stream, size)
    except _inflate.error:
        return None
    if not inflater.eof or inflater.unused_data or len(raw) != size:
        return None
    img = np.empty((height, width), np.uint8)
    if _unfilter()(np.frombuffer(raw, np.uint8), img) < 0:
        return None
    return img.view(bool)  # 0/1 bytes: the kernel wrote value != 0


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
