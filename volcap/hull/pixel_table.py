"""The pixel table of :class:`volcap.hull.carving.Carver`: where each voxel
centre a frame has tested lands in each camera, so later frames look it up instead of
projecting it again."""

from __future__ import annotations

import threading

import numpy as np

__all__ = ["PixelTable"]


class PixelTable:
    """The pixel of every voxel centre a frame has tested, per camera, for later frames.

    Rows are handed out per block on first use (``pixels[slots[b], q]``, layout in
    ``_carving_kernel``), so memory follows the region the person has occupied: 16 KB a
    block of 8 voxels for 8 cameras, about 2 MB for a person standing, up to the 7,935
    blocks of the 2 cm studio (127 MB). The rows are zero-initialised pages, which the
    system provides on first touch.
    """

    def __init__(self, n_blocks: int, n_cameras: int, voxels_per_block: int):
        self.slots = np.full(n_blocks, -1, np.int64)
        self.pixels = np.zeros((0, n_cameras, voxels_per_block), np.uint32)
        self.used = 0
        # one carve at a time fills the table: two would hand out the same rows
        self.lock = threading.Lock()

    def __reduce__(self):
        # a copied carver starts with an empty table (a lock cannot be pickled, and the
        # table is only a cache of projections)
        return PixelTable, (len(self.slots), *self.pixels.shape[1:])

    def rows_for(self, blocks: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(slots, pixels)`` with a row for each of ``blocks`` (hold :attr:`lock`)."""
        new = blocks[self.slots[blocks] < 0]
        if len(new):
            end = self.used + len(new)
            if end > len(self.pixels):
                size = max(end, min(2 * len(self.pixels), len(self.slots)))
                grown = np.zeros((size, *self.pixels.shape[1:]), np.uint32)
                grown[:self.used] = self.pixels[:self.used]
                self.pixels = grown
            self.slots[new] = np.arange(self.used, end)
            self.used = end
        return self.slots, self.pixels
