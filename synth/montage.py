"""Side-by-side montage of the views of one frame (for ``synth preview``)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from PIL import Image, ImageDraw

__all__ = ["montage"]


def montage(views: Sequence[np.ndarray], labels: Sequence[str] | None = None, *,
            columns: int | None = None, max_width_px: int = 2048, title: str | None = None) -> np.ndarray:
    """Tile camera views into one labelled RGB image.

    Parameters
    ----------
    views : sequence of (H, W) bool or (H, W, 3) uint8 arrays
        One view per camera (masks are drawn white on black).
    labels : sequence of str, optional
        Caption of each tile (camera names), drawn in its top-left corner.
    columns : int, optional
        Tiles per row; default 4 for 8 views (two rows of four).
    max_width_px : int
        The montage is downscaled (integer factor) to at most this width.
    title : str, optional
        A line of text above the tiles.

    Returns
    -------
    (H', W', 3) uint8 ndarray
    """

    if len(views) == 0:
        raise ValueError("montage: no views")
    tiles = []
    for v in views:
        a = np.asarray(v)
        if a.dtype == bool:
            a = np.repeat((a * 255).astype(np.uint8)[..., None], 3, axis=2)
        elif a.ndim == 2:
            a = np.repeat(a.astype(np.uint8)[..., None], 3, axis=2)
        tiles.append(a[..., :3].astype(np.uint8))
    h = max(t.shape[0] for t in tiles)
    w = max(t.shape[1] for t in tiles)
    n = len(tiles)
    cols = columns or (4 if n == 8 else min(n, math.ceil(math.sqrt(n))))
    rows = math.ceil(n / cols)
    step = max(1, math.ceil(cols * w / max_width_px))
    th, tw = math.ceil(h / step), math.ceil(w / step)
    gap = 4
    top = 24 if title else 0
    canvas = np.full((top + rows * (th + gap) - gap, cols * (tw + gap) - gap, 3), 40, np.uint8)
    for i, t in enumerate(tiles):
        r, c = divmod(i, cols)
        small = t[::step, ::step]
        y, x = top + r * (th + gap), c * (tw + gap)
        canvas[y:y + small.shape[0], x:x + small.shape[1]] = small
    img = Image.fromarray(canvas)
    draw = ImageDraw.Draw(img)
    if title:
        draw.text((6, 5), title, fill=(255, 255, 255))
    for i in range(n):
        if labels is None or i >= len(labels):
            break
        r, c = divmod(i, cols)
        y, x = top + r * (th + gap), c * (tw + gap)
        text = str(labels[i])
        draw.rectangle((x, y, x + 8 + 7 * len(text), y + 16), fill=(0, 0, 0))
        draw.text((x + 4, y + 3), text, fill=(255, 255, 0))
    return np.asarray(img)
