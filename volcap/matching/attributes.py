"""Extra node attributes for matching: the branch ``height`` (our extension).

The paper's node attributes, normalised length and volume (section 2.3.2c),
are invariant to posture and orientation, and its conclusion (section 4) names
"graph attributes suited to topology identification" as future work. In a
studio the subject stands on the floor with +Z up, so *where* a branch sits
vertically separates legs from arms and the head from a leg even when their
length and volume shares are alike. This module adds that cue.

``height`` is each branch's mean z, rescaled so that the lowest skeleton point
is 0 and the highest is 1: dimensionless, in [0, 1], invariant to translation
and to body size (uniform scale), but deliberately *not* to rotation away
from upright. It is not in the paper; :mod:`volcap.matching.edit_distance` weights it by
``k3``, which defaults to 0 (the paper's cost). See docs/matching.md.
"""

from __future__ import annotations

import math

import networkx as nx
import numpy as np

__all__ = ["HEIGHT_KEY", "branch_heights", "add_height"]

#: Node attribute name of the normalised branch height.
HEIGHT_KEY = "height"

#: Below this z range (metres) the skeleton is flat: every branch gets 0.5.
_FLAT_M = 1e-9


def _points(graph: nx.Graph, n) -> np.ndarray:
    d = graph.nodes[n]
    if "points_m" not in d:
        raise ValueError(f"graph: node {n!r}: missing attribute 'points_m' "
                         f"(skeleton points, metres) needed for its height")
    try:
        pts = np.asarray(d["points_m"], dtype=float).reshape(-1, 3)
    except (TypeError, ValueError):
        raise ValueError(f"graph: node {n!r}: points_m: expected an (n, 3) array of "
                         f"metres") from None
    if len(pts) == 0:
        raise ValueError(f"graph: node {n!r}: points_m: empty")
    if not np.isfinite(pts).all():
        raise ValueError(f"graph: node {n!r}: points_m: not finite")
    return pts


def branch_heights(graph: nx.Graph) -> dict:
    """Normalised height of every branch of a skeleton graph (our extension).

    Parameters
    ----------
    graph : networkx.Graph
        Skeleton graph of :func:`volcap.matching.graph.skeleton_graph`: one node per
        branch carrying ``points_m``, its skeleton points ((n, 3) world
        metres, +Z up).

    Returns
    -------
    dict
        Node -> ``(mean z of its points - zmin) / (zmax - zmin)``, where
        ``zmin``/``zmax`` range over the points of *all* branches; a value in
        [0, 1] (0 = at the lowest skeleton point, 1 = at the highest). If the
        skeleton has no vertical extent every branch gets 0.5.

    Notes
    -----
    Not in the paper: a cue for its future work, "graph attributes suited to
    topology identification" (section 4). Translation and uniform-scale
    invariant; assumes the subject is upright (+Z up, as in the studio).
    """
    pts = {n: _points(graph, n) for n in graph.nodes}
    if not pts:
        return {}
    zmin = min(float(p[:, 2].min()) for p in pts.values())
    zmax = max(float(p[:, 2].max()) for p in pts.values())
    span = zmax - zmin
    if not math.isfinite(span) or span < _FLAT_M:
        return dict.fromkeys(pts, 0.5)
    # clip: rounding must not push a branch a hair outside [0, 1]
    return {n: float(min(1.0, max(0.0, (p[:, 2].mean() - zmin) / span)))
            for n, p in pts.items()}


def add_height(graph: nx.Graph) -> nx.Graph:
    """Set the node attribute ``height`` (see :func:`branch_heights`) in place.

    Returns the same graph, for chaining.
    """
    nx.set_node_attributes(graph, branch_heights(graph), HEIGHT_KEY)
    return graph
