"""Silhouettes: mask and image files, hue-aware background subtraction, 2-D cleanup.

Paper section 2.1: "the target region is extracted from each input image by
background subtraction that takes hue into account" (色相を考慮した背景差分),
in a studio with a blue floor and blue curtains (section 3.1). A cast shadow
darkens the blue but keeps its hue and saturation; a person differs in hue
(skin, most clothes), in saturation (grey or white clothes) or in brightness
beyond what a shadow explains (black hair). :func:`subtract_background` encodes
exactly these three tests.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
from PIL import Image, UnidentifiedImageError

from volcap import lazy
from volcap.io.atomic import atomic_write_bytes

# Only the colour-image path (clean_mask) needs scipy; masks read without it.
ndi = lazy.module("scipy.ndimage")

__all__ = ["read_mask", "write_mask", "read_image", "write_image", "rgb_to_hsv",
           "subtract_background", "clean_mask"]


# ------------------------------------------------------------------ file IO
def _open_png(path: Path):
    try:
        img = Image.open(path)
        img.load()
    except FileNotFoundError:
        raise
    except (UnidentifiedImageError, Image.DecompressionBombError, OSError, SyntaxError,
            ValueError, EOFError) as exc:
        raise ValueError(f"{path}: not a readable image ({exc})") from None
    return img


#: Foreground value of a binary mask besides 1, per PIL grey mode (full scale).
_MASK_FULL_SCALE = {"L": (255,), "I;16": (65535,), "I;16B": (65535,), "I;16L": (65535,),
                    "I": (255, 65535)}


def _grey_values(a: np.ndarray) -> np.ndarray:
    """The distinct values of an integer image (a histogram for 8/16-bit: no sort)."""
    if a.dtype.kind == "u" and a.dtype.itemsize <= 2:
        return np.flatnonzero(np.bincount(a.ravel(), minlength=1))
    return np.unique(a)


def read_mask(path: str | Path) -> np.ndarray:
    """Read a binary mask image (1-bit, or 8/16-bit grey PNG) as bool ``(H, W)``.

    A grey mask is binary when its values are a subset of ``{0, 1}`` (a common
    export) or of ``{0, full scale}`` (255 for 8-bit, 65535 for 16-bit); the
    non-zero value is the person. An all-black mask is a valid, empty silhouette.

    Raises
    ------
    ValueError
        ``"<path>: ..."`` for unreadable files, multi-channel images and grey
        images with other values (anti-aliased or soft masks), listing the values.
    """
    path = Path(path)
    img = _open_png(path)
    if img.mode == "1":
        return np.array(img, dtype=bool)
    if img.mode not in _MASK_FULL_SCALE:
        raise ValueError(f"{path}: expected a single-channel mask (mode 1 or L), "
                         f"got mode {img.mode}")
    a = np.asarray(img)
    if a.ndim != 2 or a.dtype.kind not in "ui":
        raise ValueError(f"{path}: expected a single-channel mask, got a {a.dtype} array "
                         f"of shape {a.shape}")
    values = _grey_values(a)
    for on in (1, *_MASK_FULL_SCALE[img.mode]):
        if np.isin(values, (0, on)).all():
            return a == on
    shown = ", ".join(str(int(v)) for v in values[:8]) + (", ..." if len(values) > 8 else "")
    raise ValueError(f"{path}: not a binary mask: {len(values)} grey values ({shown}); "
                     f"expected only 0 and 1, or 0 and {_MASK_FULL_SCALE[img.mode][-1]}")


def write_mask(path: str | Path, mask: np.ndarray) -> None:
    """Write a bool mask atomically as an 8-bit 0/255 PNG."""

    m = np.asarray(mask)
    if m.ndim != 2:
        raise ValueError(f"{path}: mask must be 2-D (H, W), got shape {m.shape}")
    buf = io.BytesIO()
    Image.fromarray(np.where(m != 0, 255, 0).astype(np.uint8), "L").save(buf, format="PNG")
    atomic_write_bytes(path, buf.getvalue())


def read_image(path: str | Path) -> np.ndarray:
    """Read a colour image as ``uint8 (H, W, 3)`` RGB (alpha dropped, grey expanded)."""
    path = Path(path)
    img = _open_png(path)
    if img.mode not in ("RGB", "RGBA", "L", "P"):
        raise ValueError(f"{path}: expected an 8-bit RGB image, got mode {img.mode}")
    return np.asarray(img.convert("RGB"), dtype=np.uint8).copy()


def write_image(path: str | Path, image: np.ndarray) -> None:
    """Write an ``uint8 (H, W, 3)`` RGB image atomically as PNG."""

    a = np.asarray(image)
    if a.ndim != 3 or a.shape[2] != 3 or a.dtype != np.uint8:
        raise ValueError(f"{path}: image must be uint8 (H, W, 3), got {a.dtype} {a.shape}")
    buf = io.BytesIO()
    Image.fromarray(a, "RGB").save(buf, format="PNG")
    atomic_write_bytes(path, buf.getvalue())


# ------------------------------------------------------- background subtraction
def rgb_to_hsv(image: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``uint8 (H, W, 3)`` RGB to hue (degrees, 0-360), saturation and value (0-1)."""
    rgb = np.asarray(image, dtype=np.float32) / 255.0
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    v = rgb.max(axis=-1)
    c = v - rgb.min(axis=-1)
    s = np.divide(c, v, out=np.zeros_like(v), where=v > 0)
    safe = np.where(c > 0, c, 1.0)
    h = np.where(v == r, ((g - b) / safe) % 6.0,
                 np.where(v == g, (b - r) / safe + 2.0, (r - g) / safe + 4.0)) * 60.0
    h = np.where(c > 0, h, 0.0)
    return h, s, v


def subtract_background(image: np.ndarray, background: np.ndarray, *, hue_thresh: float = 20.0,
                        sat_min: float = 0.25, sat_thresh: float = 0.25, value_thresh: float = 0.15,
                        value_min: float = 0.15, shadow: float = 0.4) -> np.ndarray:
    """Hue-aware background subtraction (paper section 2.1).

    Parameters
    ----------
    image, background : (H, W, 3) uint8
        RGB frame and the background plate of the same camera.
    hue_thresh : float
        Hue change (degrees) that marks foreground where both pixels are
        saturated (``S >= sat_min``) and not dark (``V >= value_min``).
    sat_min : float
        Saturation below which hue is not meaningful.
    sat_thresh : float
        Saturation change that marks foreground (grey or white clothes on blue);
        only where both pixels are brighter than ``value_min``.
    value_thresh : float
        Brightness change (0-1) that marks foreground, unless it is a shadow.
    value_min : float
        Brightness below which hue and saturation are not trusted.
    shadow : float
        Darkest brightness ratio ``V / V_background`` a shadow can have; a pixel
        darker than the plate by at least this ratio, with the plate's hue and
        saturation, is background (``0``: any such darkening is a shadow;
        ``1``: none is).

    Returns
    -------
    (H, W) bool
        ``True`` for the person.
    """
    img, bg = np.asarray(image), np.asarray(background)
    if img.shape != bg.shape or img.ndim != 3 or img.shape[2] != 3:
        raise ValueError(f"image and background must both be (H, W, 3); got {img.shape} and {bg.shape}")
    h1, s1, v1 = rgb_to_hsv(img)
    h0, s0, v0 = rgb_to_hsv(bg)
    bright = (v1 >= value_min) & (v0 >= value_min)
    hue_ok = bright & (s1 >= sat_min) & (s0 >= sat_min)
    dh = np.abs(h1 - h0)
    dh = np.minimum(dh, 360.0 - dh)
    fg_hue = hue_ok & (dh > hue_thresh)
    fg_sat = bright & (np.abs(s1 - s0) > sat_thresh)
    ratio = np.divide(v1, v0, out=np.ones_like(v1), where=v0 > 0)
    is_shadow = (ratio >= shadow) & (v1 <= v0) & ~fg_hue & ~fg_sat
    fg_val = (np.abs(v1 - v0) > value_thresh) & ~is_shadow
    return fg_hue | fg_sat | fg_val


def clean_mask(mask: np.ndarray, min_blob_px: int = 50, max_hole_px: int = 50) -> np.ndarray:
    """Remove foreground blobs smaller than ``min_blob_px`` and fill holes up to ``max_hole_px``.

    Blobs are 8-connected, holes 4-connected background regions not touching
    the image border (the usual dual connectivities of 2-D digital topology).
    """

    m = np.asarray(mask, dtype=bool)
    if m.ndim != 2:
        raise ValueError(f"mask must be 2-D, got shape {m.shape}")
    out = m.copy()
    if min_blob_px > 0:
        lab, n = ndi.label(m, structure=np.ones((3, 3), bool))
        if n:
            sizes = np.bincount(lab.ravel())
            small = sizes < min_blob_px
            small[0] = False
            out[small[lab]] = False
    if max_hole_px > 0:
        lab, n = ndi.label(~out)
        if n:
            sizes = np.bincount(lab.ravel())
            fill = sizes <= max_hole_px
            fill[0] = False
            border = np.unique(np.concatenate([lab[0], lab[-1], lab[:, 0], lab[:, -1]]))
            fill[border] = False
            out[fill[lab]] = True
    return out
