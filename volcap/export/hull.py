"""Hull voxels of estimated frames, coloured by the part label of the nearest skeleton branch.

RESULT.json keeps each frame's labelled skeleton (branch voxel centres and labels),
not its hull. The hull is carved again from the capture's silhouettes with the
estimate's own settings (pitch, box, view policy and silhouette source from the
result's ``config``; paper section 2.1), and each hull voxel takes the label of the
nearest skeleton voxel: the branch whose maximal balls cover it, the voxel
ownership of section 2.3.1 to within the thinning's small offsets.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from scipy.spatial import cKDTree

from volcap.hull.carving import Carver
from volcap.io.capture import Capture
from volcap.labels import JUNCTION_COLOR, label_color

__all__ = ["HullCarver", "label_voxels"]


def label_voxels(points: np.ndarray, record: Mapping) -> list[str]:
    """Label of the skeleton branch nearest to each point.

    Parameters
    ----------
    points : (n, 3) float
        World metres.
    record : mapping
        One RESULT.json frame (``branches`` with ``label`` and ``points_m``).

    Returns
    -------
    list of str
        Table 1 labels (``"UNLABELED"`` without any labelled branch).
    """
    pts, labels = [], []
    for br in record.get("branches") or []:
        p = np.asarray(br.get("points_m") or [], float).reshape(-1, 3)
        pts.append(p)
        labels += [str(br.get("label") or "UNLABELED")] * len(p)
    if not labels or len(points) == 0:
        return ["UNLABELED"] * len(points)
    _, idx = cKDTree(np.concatenate(pts)).query(np.asarray(points, float))
    return [labels[i] for i in idx]


class HullCarver:
    """Carves frames of a capture with the settings an estimate recorded.

    Parameters
    ----------
    capture : Capture
        The captured frames (``volcap.io.capture.open_capture``).
    config : mapping
        RESULT.json ``config`` (``pitch``, ``bounds``, ``min_views``, ``source``).
    """

    def __init__(self, capture: Capture, config: Mapping):
        self.capture = capture
        pitch = float(config.get("pitch") or 0.02)
        bounds = config.get("bounds")
        self.source = str(config.get("source") or "auto")
        mv = config.get("min_views")
        self.min_views = None if mv is None else min(int(mv), len(capture.rig))
        self.carver = Carver(capture.rig, pitch=pitch, bounds=bounds)

    @property
    def pitch(self) -> float:
        return float(self.carver.pitch)

    def points(self, frame: int, record: Mapping) -> tuple[np.ndarray, np.ndarray, list[str]]:
        """Voxel centres (n, 3) metres, colours (n, 3) uint8 and labels of one frame.

        Empty arrays when the capture does not hold the frame.
        """
        if frame not in self.capture.frames:
            return np.zeros((0, 3)), np.zeros((0, 3), np.uint8), []
        vol = self.carver.carve(self.capture.masks(frame, source=self.source),
                                min_views=self.min_views)
        idx = np.argwhere(vol.occupancy)
        pts = np.asarray(vol.origin, float) + idx * float(vol.pitch)
        labels = label_voxels(pts, record)
        colours = np.array([label_color(lab) if lab != "UNLABELED" else JUNCTION_COLOR
                            for lab in labels], np.uint8).reshape(-1, 3)
        return pts, colours, labels
