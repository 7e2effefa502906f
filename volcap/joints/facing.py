"""Which way the body faces, from its feet (our extension).

A visual hull does not say where the front is, but a standing body's feet do: the
toes point forward, away from the shins. :func:`facing_from_feet` reads that
direction from the LEG curves of a joint fit (:mod:`volcap.joints.fit`), for a
caller that needs a front (sides, a body fit's start). No joint is moved by it: the
ground-truth ``head_top`` is the crown of the skin (docs/joints.md), the point the
fit finds at the top of the head's volume, so no offset is needed there.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from volcap.joints.params import JointFitParams
from volcap.joints.polyline import arc_length
from volcap.labels import label_base

__all__ = ["facing_from_feet"]


def facing_from_feet(curves: Mapping, point_names: Mapping, up=(0.0, 0.0, 1.0),
                     params: JointFitParams | None = None):
    """Horizontal unit vector the toes point along, or ``None``.

    Parameters
    ----------
    curves, point_names : mapping label instance -> curve (n, 3) / point names
        :attr:`volcap.joints.fit.Joints.curves` and ``point_names``: the LEG curves whose
        last point is a foot are read, over their last
        :attr:`JointFitParams.toe_run_m <volcap.joints.params.JointFitParams>`.
    up : array_like (3,)
    params : JointFitParams, optional
        ``toe_run_m``, ``min_toe_run_m``, ``feet_agree_cos``; None = the defaults.

    Returns
    -------
    ndarray (3,) or None
        ``None`` when no foot runs at least ``min_toe_run_m`` (5 cm) horizontally,
        or two feet disagree by more than ``feet_agree_cos`` allows (60 degrees).
    """
    params = params or JointFitParams()
    up = np.asarray(up, float)
    dirs = []
    for name, curve in curves.items():
        if label_base(name.split("#")[0]) != "LEG":
            continue
        if not point_names[name][-1].startswith("foot"):
            continue
        c = np.asarray(curve, float)
        if len(c) < 2:
            continue
        arc = arc_length(c)
        start = c[min(int(np.searchsorted(arc, arc[-1] - params.toe_run_m)), len(c) - 2)]
        d = c[-1] - start
        d = d - (d @ up) * up
        n = float(np.linalg.norm(d))
        if n >= params.min_toe_run_m:
            dirs.append(d / n)
    if not dirs or (len(dirs) == 2 and float(dirs[0] @ dirs[1]) < params.feet_agree_cos):
        return None
    f = np.mean(dirs, axis=0)
    return f / np.linalg.norm(f)
