"""Compiled PNG unfiltering of 8-bit grey binary masks, fused with the binary check.

PNG specification (ISO/IEC 15948), section 9 (filtering): every scanline of the
decompressed image data starts with its filter type byte (0 None, 1 Sub, 2 Up,
3 Average, 4 Paeth, section 9.2), and the filters of an 8-bit grey image work on
one byte per pixel (``bpp = 1``). The masks are the silhouettes of paper section
2.1; :mod:`volcap.io.maskpng` decides which files come here.
"""

from __future__ import annotations

import numpy as np

from volcap.jit import njit

__all__ = ["unfilter_mask", "NOT_BINARY", "BAD_FILTER", "BAD_SIZE"]

#: Status of :func:`unfilter_mask` when a value other than 0 and the one "on" value
#: (1 or 255) occurs, or both 1 and 255 do.
NOT_BINARY = -1
#: Status when a scanline's filter type byte is not 0-4.
BAD_FILTER = -2
#: Status when ``raw`` is not ``H * (W + 1)`` bytes long.
BAD_SIZE = -3


@njit(cache=True, nogil=True)
def unfilter_mask(raw, img):
    """Unfilter ``raw`` into ``img`` as 0/1 and tell whether the mask is binary.

    Parameters
    ----------
    raw : ndarray of uint8, (H * (W + 1),)
        The inflated image data: per scanline a filter type byte and ``W`` bytes.
    img : ndarray of uint8, (H, W)
        Receives ``value & 1`` per pixel: ``value != 0`` (the silhouette) when the
        mask is binary, so the caller can view it as bool.

    Returns
    -------
    int
        The mask's "on" value, 1 or 255 (0 for an all-black mask), or
        :data:`NOT_BINARY`, :data:`BAD_FILTER` or :data:`BAD_SIZE` (negative):
        then ``img`` is meaningless.

    Notes
    -----
    Filters: ISO/IEC 15948 section 9.2, arithmetic modulo 256; the Paeth predictor
    of section 9.4 (ties go to ``a``, then ``b``). The binary check is three byte
    ORs (of all values; of ``v & 0xFE``, zero iff every value is 0 or 1; of
    ``v ^ -(v & 1)`` modulo 256, zero iff every value is 0 or 255), which the
    compiler vectorises, where counting values would widen every byte.
    """
    h, w = img.shape
    if h == 0 or w == 0 or raw.size != h * (w + 1):
        return BAD_SIZE
    zero = np.zeros(w, np.uint8)  # the row above the first one is zero (section 9.2)
    # per-column accumulators: element-wise byte ORs vectorise, a scalar reduction
    # over bytes would widen them to 64 bits
    acc = np.zeros((3, w), np.uint8)
    any_on = acc[0]
    not01 = acc[1]
    not0ff = acc[2]
    for y in range(h):
        base = y * (w + 1)
        ft = raw[base]
        row = raw[base + 1:base + 1 + w]
        cur = img[y]
        prev = img[y - 1] if y > 0 else zero
        if ft == 0:
            for x in range(w):
                cur[x] = row[x]
        elif ft == 1:
            left = np.uint8(0)
            for x in range(w):
                left = np.uint8(row[x] + left)
                cur[x] = left
        elif ft == 2:
            for x in range(w):
                cur[x] = np.uint8(row[x] + prev[x])
        elif ft == 3:
            left = np.int32(0)
            for x in range(w):
                left = np.int32(np.uint8(row[x] + ((left + np.int32(prev[x])) >> 1)))
                cur[x] = np.uint8(left)
        elif ft == 4:
            a = np.int32(0)
            c = np.int32(0)
            for x in range(w):
                b = np.int32(prev[x])
                if b == c:
                    # |p - a| = |b - c| = 0 is the least distance: the predictor is a
                    # (the usual case in a mask: the row above is flat here)
                    pred = a
                else:
                    pa = abs(b - c)  # |p - a| with p = a + b - c
                    pb = abs(a - c)  # |p - b|
                    pc = abs(a + b - 2 * c)  # |p - c|
                    pred = a if (pa <= pb and pa <= pc) else (b if pb <= pc else c)
                a = np.int32(np.uint8(row[x] + pred))
                cur[x] = np.uint8(a)
                c = b
        else:
            return BAD_FILTER
        for x in range(w):
            v = cur[x]
            any_on[x] |= v
            not01[x] |= v & 0xFE
            not0ff[x] |= v ^ (0 - (v & 1))
        if y > 0:  # the row above is no longer needed as a predictor
            for x in range(w):
                prev[x] = prev[x] & np.uint8(1)
    last = img[h - 1]
    for x in range(w):
        last[x] = last[x] & np.uint8(1)
    if any_on.max() == 0:
        return 0
    if not01.max() == 0:
        return 1
    if not0ff.max() == 0:
        return 255
    return NOT_BINARY
