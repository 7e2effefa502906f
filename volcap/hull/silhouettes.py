"""Silhouettes: mask and image files, hue-aware background subtraction, 2-D cleanup.

Paper section 2.1: "the target region is extracted from each input image by
background subtraction that takes hue into account" (色相を考慮した背景差分),
in a studio with a blue floor and blue curtains (section 3.1). A cast shadow
darkens the blue but keeps its hue and saturation; a person differs in hue
(skin, most clothes), in saturation (grey or white clothes) or in brightness
beyond what a shadow explains (black hair). :func:`subtract_background` encodes
exactly these three tests. :func:`render_shape_mask` renders exact silhouettes
of the analytic solids of :mod:`volcap.figures` for tests and benchmarks.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
from PIL import Image, UnidentifiedImageError
from scipy import ndimage as ndi

from volcap.figures import Ball, Box, Capsule, Union
from volcap.io.atomic import atomic_write_bytes

__all__ = ["read_mask", "write_mask", "read_image", "write_image", "rgb_to_hsv",
           "subtract_background", "clean_mask", "render_shape_mask"]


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


# ------------------------------------------------------- analytic silhouettes
def _ray_segment_distance(o, d, a, b):
    """Distance between the half-lines ``o + s d`` (s >= 0, unit d) and segment ``a``-``b``."""
    u = b - a
    w0 = o - a
    uu = float(u @ u)
    dw = np.einsum("ij,ij->i", d, w0)
    if uu == 0.0:
        s = np.maximum(-dw, 0.0)
        return np.linalg.norm(w0 + s[:, None] * d, axis=1)
    du = d @ u
    uw = w0 @ u
    zero = np.zeros(len(o))

    def dist(s, t):
        return np.linalg.norm(w0 + s[:, None] * d - t[:, None] * u, axis=1)

    # |w0 + s d - t u|^2 is convex on (s >= 0, 0 <= t <= 1): its minimum is the free
    # optimum when feasible, else the exact minimum of one of the edges s = 0, t = 0, t = 1.
    best = np.minimum.reduce([dist(zero, np.clip(uw / uu, 0.0, 1.0)),
                              dist(np.maximum(-dw, 0.0), zero),
                              dist(np.maximum(du - dw, 0.0), zero + 1.0)])
    denom = uu - du * du
    with np.errstate(divide="ignore", invalid="ignore"):
        s_free = (du * uw - uu * dw) / denom
        t_free = (uw + s_free * du) / uu
    free = (denom > 1e-12 * uu) & (s_free >= 0) & (t_free >= 0) & (t_free <= 1)
    if free.any():
        best[free] = np.minimum(best[free], np.linalg.norm(
            w0[free] + s_free[free, None] * d[free] - t_free[free, None] * u, axis=1))
    return best


def _ray_hits(shape, o, d) -> np.ndarray:
    if isinstance(shape, Union):
        hit = np.zeros(len(o), bool)
        for p in shape.parts:
            hit |= _ray_hits(p, o, d)
        return hit
    if isinstance(shape, Ball):
        return _ray_segment_distance(o, d, shape.center, shape.center) <= shape.radius
    if isinstance(shape, Capsule):
        return _ray_segment_distance(o, d, shape.a, shape.b) <= shape.radius
    if isinstance(shape, Box):
        with np.errstate(divide="ignore", invalid="ignore"):
            t1 = (shape.lo - o) / d
            t2 = (shape.hi - o) / d
        t1 = np.where(np.isnan(t1), -np.inf, t1)
        t2 = np.where(np.isnan(t2), np.inf, t2)
        tmin = np.minimum(t1, t2).max(axis=1)
        tmax = np.maximum(t1, t2).min(axis=1)
        return tmax >= np.maximum(tmin, 0.0)
    raise TypeError(f"render_shape_mask: cannot render {type(shape).__name__}")


def render_shape_mask(camera, shape) -> np.ndarray:
    """Exact silhouette of an analytic solid (Ball, Box, Capsule or Union of them).

    A pixel is foreground iff the ray through its centre (with lens distortion,
    :meth:`Camera.rays`) meets the solid. Without distortion only the pixels
    around the projected bounding box are traced.
    """
    h, w = camera.height, camera.width
    r0, r1, c0, c1 = 0, h, 0, w
    if not camera.has_distortion:
        lo, hi = shape.bounds()
        corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                            for z in (lo[2], hi[2])])
        if np.all(camera.depth(corners) > 0):
            uv = camera.project(corners)
            c0 = int(np.clip(np.floor(uv[:, 0].min()) - 1, 0, w))
            c1 = int(np.clip(np.ceil(uv[:, 0].max()) + 2, 0, w))
            r0 = int(np.clip(np.floor(uv[:, 1].min()) - 1, 0, h))
            r1 = int(np.clip(np.ceil(uv[:, 1].max()) + 2, 0, h))
    out = np.zeros((h, w), bool)
    if r1 <= r0 or c1 <= c0:
        return out
    vv, uu = np.mgrid[r0:r1, c0:c1]
    uv = np.column_stack([uu.ravel(), vv.ravel()]).astype(np.float64)
    o, d = camera.rays(uv)
    out[r0:r1, c0:c1] = _ray_hits(shape, o, d).reshape(r1 - r0, c1 - c0)
    return out
