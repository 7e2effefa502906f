"""Which way the body faces, from its feet, and the head joint it places (our extension).

A visual hull does not say where the front is, but a standing body's feet do: the
toes point forward, away from the shins. This is used for one joint whose ground
truth lies off the hull's symmetric shape. ``head_top`` is the Head bone's tail
(the joint the ground truth names), the top of the skull above the neck joint.
The head's volume lies in front of it, because the face is there: on the default body at rest, the crown's
highest point is 6.1 cm in front of the bone tail and 0.9 cm higher. The joint fit
(:mod:`volcap.joints.fit`) finds the top of the head's volume. :func:`head_tail` moves
that point back along the facing direction, by a fraction of the head's radius
measured on training captures
(:attr:`volcap.joints.params.JointFitParams.head_tail_back`).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from volcap.joints.params import JointFitParams
from volcap.joints.polyline import arc_length
from volcap.labels import label_base

__all__ = ["facing_from_feet", "head_radius_m", "head_tail"]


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


def head_radius_m(curve, radius, params: JointFitParams | None = None) -> float:
    """The head's radius: the largest skeleton radius on the last
    :attr:`JointFitParams.head_span_m` of a head curve (metres), ``nan`` for an
    empty curve."""
    params = params or JointFitParams()
    c = np.asarray(curve, float).reshape(-1, 3)
    r = np.asarray(radius, float).reshape(-1)
    if len(c) == 0 or len(r) != len(c):
        return float("nan")
    arc = arc_length(c)
    return float(r[arc >= arc[-1] - params.head_span_m].max())


def head_tail(top, neck, head_radius_m: float, facing, up=(0.0, 0.0, 1.0),
              back: float | None = None):
    """The Head bone's tail from the top of the head's volume (see the module docstring).

    Parameters
    ----------
    top : array_like (3,)
        Top of the head's volume (metres).
    neck : array_like (3,) or None
        The neck joint; the head must rise from it within 45 degrees of ``up``.
    head_radius_m : float
        The head's radius (metres).
    facing : array_like (3,) or None
        From :func:`facing_from_feet`.
    back : float, optional
        Fraction of the head's radius; None =
        :attr:`JointFitParams.head_tail_back <volcap.joints.params.JointFitParams>`.

    Returns
    -------
    ndarray (3,)
        ``top`` moved back by ``back * head_radius_m``; ``top`` unchanged when the
        facing is unknown or the head is not upright (a bowed or lying head's top
        is not above its neck, and the offset would point elsewhere).
    """
    top = np.asarray(top, float)
    if back is None:
        back = JointFitParams().head_tail_back
    if facing is None or neck is None or not np.isfinite(head_radius_m):
        return top
    up = np.asarray(up, float)
    axis = top - np.asarray(neck, float)
    rise = float(axis @ up)
    if rise <= 0 or rise < np.linalg.norm(axis - rise * up):
        return top
    return top - back * float(head_radius_m) * np.asarray(facing, float)
