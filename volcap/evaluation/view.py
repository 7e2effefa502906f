"""Is the body inside the studio's common field of view? (paper section 3.1)

A frame whose body leaves the region every camera sees is not a frame the method
can be asked about: the hull is cut where a camera loses the person, and a joint
outside a view is carved away. Such frames are reported apart and not scored
(docs/evaluation.md). *In view* here means: **every ground-truth joint projects
inside every camera's image** (in front of the camera, at least ``margin_px`` from
the border). The fingertips, toe tips and crown are joints, so a body in view has
its extremities in every image; the hull can still lose a sliver of an elbow or a
heel at the border, which this test does not see.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

__all__ = ["joints_in_view"]


def joints_in_view(joints: Mapping, cameras, margin_px: float = 0.0) -> bool:
    """True when every joint projects inside every camera's image.

    Parameters
    ----------
    joints : mapping name -> (3,) metres
        Ground-truth joints of one frame.
    cameras : iterable of volcap.hull.cameras.Camera
        The capture's rig.
    margin_px : float
        Distance a projection must keep from the image border, pixels.

    Returns
    -------
    bool
        ``True`` for no joints or no cameras (nothing says the body is out).
    """
    pts = np.asarray([np.asarray(v, float).reshape(3) for v in joints.values()]).reshape(-1, 3)
    if len(pts) == 0:
        return True
    for cam in cameras:
        uv = cam.project(pts)
        with np.errstate(invalid="ignore"):
            inside = (np.all(np.isfinite(uv), axis=1)
                      & (uv[:, 0] >= -0.5 + margin_px) & (uv[:, 0] <= cam.width - 0.5 - margin_px)
                      & (uv[:, 1] >= -0.5 + margin_px) & (uv[:, 1] <= cam.height - 0.5 - margin_px))
        if not inside.all():
            return False
    return True
