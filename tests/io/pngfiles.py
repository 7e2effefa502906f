"""Hand-built PNG files for the mask reader tests: every filter type, chunk layout and flaw.

PIL writes one filter strategy and one chunk layout; these helpers write the others
(ISO/IEC 15948: chunk layout and CRC sections 5.3 and 5.5, filters section 9.2,
Paeth section 9.4), so that the fast reader meets what other tools may write.
"""

from __future__ import annotations

import struct
import zlib

import numpy as np
import pytest

from volcap.hull.silhouettes import read_mask
from volcap.io.maskpng import read_mask_fast

__all__ = ["SIGNATURE", "chunk", "filter_rows", "adam7_rows", "png", "fix_crcs",
           "assert_same_as_pil"]

SIGNATURE = b"\x89PNG\r\n\x1a\n"


def chunk(ctype: bytes, data: bytes, crc: int | None = None) -> bytes:
    """One chunk: length, type, data, CRC (the right one unless ``crc`` is given)."""
    crc = zlib.crc32(ctype + data) if crc is None else crc
    return struct.pack(">I", len(data)) + ctype + data + struct.pack(">I", crc & 0xFFFFFFFF)


def _paeth(a: int, b: int, c: int) -> int:
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else (b if pb <= pc else c)


def filter_rows(img: np.ndarray, filters) -> bytes:
    """The filtered scanlines of an 8-bit grey image (one byte per pixel), one filter per row.

    ``filters`` is an int (every row) or a sequence of filter types 0-4 (any other
    byte is written as it is, with the row unfiltered).
    """
    img = np.asarray(img, np.uint8)
    h, w = img.shape
    types = [filters] * h if isinstance(filters, int) else list(filters)
    out = bytearray()
    prev = [0] * w
    for y in range(h):
        row = [int(v) for v in img[y]]
        ft = types[y]
        enc = []
        for x in range(w):
            a = row[x - 1] if x else 0
            b, c = prev[x], (prev[x - 1] if x else 0)
            pred = {1: a, 2: b, 3: (a + b) // 2, 4: _paeth(a, b, c)}.get(ft, 0)
            enc.append((row[x] - pred) % 256)
        out.append(ft)
        out += bytes(enc)
        prev = row
    return bytes(out)


#: Adam7 passes: x start, y start, x step, y step (ISO/IEC 15948 section 8.2).
_ADAM7 = ((0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2),
          (0, 1, 1, 2))


def adam7_rows(img: np.ndarray, filters: int = 0) -> bytes:
    """The scanlines of an Adam7-interlaced 8-bit grey image: the 7 passes' sub-images."""
    img = np.asarray(img, np.uint8)
    out = b""
    for x0, y0, dx, dy in _ADAM7:
        sub = img[y0::dy, x0::dx]
        if sub.size:  # an empty pass has no scanlines at all
            out += filter_rows(sub, filters)
    return out


def png(img: np.ndarray | None = None, filters=0, *, shape=None, depth: int = 8, colour: int = 0,
        interlace: int = 0, raw: bytes | None = None, stream: bytes | None = None,
        idat_parts: int = 1, before=(), after=(), level: int = 6, iend: bool = True,
        trailing: bytes = b"") -> bytes:
    """A PNG of ``img`` (8-bit grey) or of the given ``raw`` scanlines or zlib ``stream``.

    ``before`` / ``after``: extra chunks (bytes from :func:`chunk`) before the first and
    after the last IDAT; ``idat_parts``: the stream split into that many IDAT chunks.
    """
    if img is not None:
        shape = img.shape
        raw = filter_rows(img, filters) if raw is None else raw
    h, w = shape
    if stream is None:
        stream = zlib.compress(raw, level)
    ihdr = struct.pack(">IIBBBBB", w, h, depth, colour, 0, 0, interlace)
    cuts = np.linspace(0, len(stream), idat_parts + 1).astype(int)
    idats = b"".join(chunk(b"IDAT", stream[a:b]) for a, b in zip(cuts[:-1], cuts[1:]))
    return (SIGNATURE + chunk(b"IHDR", ihdr) + b"".join(before) + idats + b"".join(after)
            + (chunk(b"IEND", b"") if iend else b"") + trailing)


def fix_crcs(data: bytes) -> bytes:
    """``data`` with the CRC of every whole chunk after the signature set right.

    For fuzzing past the CRC check: a mutated file whose chunks still parse reaches
    the decoder with its flaw (a broken zlib stream, a wrong size, a bad filter).
    """
    out = bytearray(data)
    pos = 8
    while pos + 12 <= len(out):
        n = int.from_bytes(out[pos:pos + 4], "big")
        end = pos + 12 + n
        if end > len(out):
            break
        out[end - 4:end] = struct.pack(">I", zlib.crc32(bytes(out[pos + 4:end - 4])))
        pos = end
    return bytes(out)


def assert_same_as_pil(path):
    """Both readers on one file: equal arrays, or the same exception and message.

    Returns the array read, or None when both raised.
    """
    try:
        want = read_mask(path)
    except Exception as exc:  # noqa: BLE001 - compared, not swallowed
        with pytest.raises(type(exc)) as got:
            read_mask_fast(path)
        assert str(got.value) == str(exc)
        return None
    got = read_mask_fast(path)
    assert got.dtype == bool and np.array_equal(got, want)
    return got
