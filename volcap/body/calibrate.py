"""The subject's body dimensions from the capture itself (``volcap calibrate``).

Our extension of the paper (section 2.4 reads joints per frame and never learns
the subject). Two numbers are measured, robustly over many frames, from what the
MGDB-labelled skeleton gives where the topology is free (a limb's own label, no
merged parts):

* the **length scale** ``s``: skeleton geodesics between free extremities (head top
  to a foot, a hand to a foot, a hand to the head top: the branch lengths along
  the branch graph's shortest path plus both tips) divided by their length on the
  reference body; the median over every such pair of every frame. A geodesic does
  not change when a limb bends, so any pose with free limbs will do. Hand to hand
  and foot to foot are left out: on train captures they varied 3-5x more (legs
  apart shorten the skeleton at the crotch);
* the **thickness** ``t``: the median skeleton radius of free arm and leg branches
  over its reference, divided by ``s``.

Bones are the reference body's times ``s``, hand and foot lengthened with ``t``
(finger and toe tips are skin points, further out on a thicker body); radii are
the reference radii times ``s t``. Nothing here reads ground truth: the reference
numbers are constants fitted on train/ captures (:class:`CalibrationParams`).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable
from dataclasses import dataclass, replace

import networkx as nx
import numpy as np

from volcap.body.skeleton import BodyDims, dims_fields
from volcap.errors import VolcapError

__all__ = ["CalibrationParams", "Calibration", "extremity_geodesics", "limb_radii",
           "calibrate_body"]

_KIND = {"ARM_A": "arm", "ARM_B": "arm", "LEG_A": "leg", "LEG_B": "leg", "HEAD": "head"}


@dataclass(frozen=True)
class CalibrationParams:
    """Reference numbers of calibration (metres at height scale 1, thickness 1).

    Fitted by ``scripts/fit_calibration.py`` on three train/ captures (``synth
    render``, ground truth version 3): 05_02 frames 0:1124:100 on the default body,
    13_26 frames 0:2000:100 at height x1.1, thickness x1.3, and frames 120::360 of
    each of the 17 trials on the default body; from the default pipeline's skeletons
    and labels with the shipped database of 4,701 graphs. Each reference is the mean
    over the captures of the per-capture median divided by its height scale (radii: by
    height x thickness). The thickness slopes of hand and
    foot come from the synthetic rig (finger and toe tips at thickness 0.8 / 1.0 / 1.3).

    Attributes
    ----------
    geodesic_ref_m : tuple of (pair, metres)
        Median skeleton geodesic between free extremities of each kind of pair, at
        thickness 1.
    geodesic_thickness_slope_m : tuple of (pair, metres)
        How much longer that geodesic is per unit of thickness above 1 (a thicker
        body's branches meet further inside it).
    radius_ref_m : dict
        Median skeleton radius of free ARM and LEG branches (middle 60 %).
    thickness_slope_m : dict
        Extra hand / foot length per unit of thickness above 1 (metres).
    min_frames : int
        Frames with at least one free chain needed; fewer -> error.
    """

    geodesic_ref_m: tuple = (("head-leg", 2.0513), ("arm-leg", 2.3818), ("arm-head", 1.3245))
    geodesic_thickness_slope_m: tuple = (("head-leg", 0.154), ("arm-leg", 0.0926), ("arm-head", 0.2655))
    radius_ref_m: tuple = (("arm", 0.0326), ("leg", 0.0495))
    thickness_slope_m: tuple = (("hand", 0.0577), ("foot", 0.035))
    min_frames: int = 1


@dataclass(frozen=True)
class Calibration:
    """What calibration measured.

    Attributes
    ----------
    dims : BodyDims
    length_scale : float
    thickness : float
    n_frames : int
        Frames that gave at least one free chain.
    chains : dict
        Extremity pair -> (number of measurements, median geodesic in metres).
    """

    dims: BodyDims
    length_scale: float
    thickness: float
    n_frames: int
    chains: dict


def extremity_geodesics(graph, labels: dict) -> dict[str, list[float]]:
    """Skeleton geodesics (metres) between the free extremities of one frame.

    Parameters
    ----------
    graph : networkx.Graph
        Branch graph (``length_m``, ``points_m``, ``tips_m``, ``end_types``).
    labels : dict
        Branch id -> Table 1 label; an extremity counts when its label (``ARM_A``,
        ``LEG_B``, ``HEAD``) occurs once and its branch has a free end.

    Returns
    -------
    dict
        ``"head-leg"``, ``"arm-leg"``, ``"arm-head"``, ``"arm-arm"``, ``"leg-leg"`` ->
        lengths: the branches' ``length_m`` along the shortest branch path, plus
        each end branch's tip beyond its skeleton end.
    """
    vals = list(labels.values())
    ends = {}
    for n, d in graph.nodes(data=True):
        lab = labels.get(n)
        if lab in _KIND and vals.count(lab) == 1 and "end" in d.get("end_types", ()):
            ends[lab] = n
    out: dict[str, list[float]] = {}

    def weight(u, v, _e):
        return 0.5 * (graph.nodes[u]["length_m"] + graph.nodes[v]["length_m"])

    for a, b in itertools.combinations(sorted(ends), 2):
        try:
            path = nx.shortest_path(graph, ends[a], ends[b], weight=weight)
        except nx.NetworkXNoPath:
            continue
        L = sum(float(graph.nodes[n]["length_m"]) for n in path)
        for n in (ends[a], ends[b]):
            d = graph.nodes[n]
            pts = np.asarray(d["points_m"], float).reshape(-1, 3)
            for t in d.get("tips_m") or ():
                if t is not None and len(pts):
                    t = np.asarray(t, float)
                    L += float(min(np.linalg.norm(t - pts[0]), np.linalg.norm(t - pts[-1])))
        out.setdefault("-".join(sorted((_KIND[a], _KIND[b]))), []).append(L)
    return out


def limb_radii(graph, labels: dict) -> dict[str, list[float]]:
    """Median skeleton radius (metres, middle 60 % of the branch) of free arm and leg branches."""
    out: dict[str, list[float]] = {"arm": [], "leg": []}
    for n, d in graph.nodes(data=True):
        lab = labels.get(n, "")
        kind = {"ARM_A": "arm", "ARM_B": "arm", "LEG_A": "leg", "LEG_B": "leg"}.get(lab)
        if kind is None or "radius_m" not in d:
            continue
        r = np.asarray(d["radius_m"], float)
        m = len(r)
        if m:
            out[kind].append(float(np.median(r[m // 5: m - m // 5] if m > 4 else r)))
    return out


def calibrate_body(frames: Iterable[tuple[dict, object, dict]],
                   params: CalibrationParams | None = None, *, reference: BodyDims | None = None,
                   source: str = "capture") -> Calibration:
    """Body dimensions of the subject from frames of a capture (module docstring).

    Parameters
    ----------
    frames : iterable of (graph, labels)
        Per frame: the branch graph and its labels (branch id -> Table 1 label), as
        :class:`volcap.pipeline.Pipeline` gives them.
    params : CalibrationParams, optional
    reference : BodyDims, optional
        The reference body (default :class:`BodyDims`'s defaults).
    source : str
        Written into the result's provenance.

    Returns
    -------
    Calibration

    Raises
    ------
    VolcapError
        When no frame has a free chain (every limb merged): name a T/A-pose frame
        with ``--frames``, or give ``--body``.
    """
    params = params or CalibrationParams()
    ref = reference or BodyDims()
    gref = dict(params.geodesic_ref_m)
    lens: dict[str, list[float]] = {k: [] for k in gref}
    rads: dict[str, list[float]] = {"arm": [], "leg": []}
    used = 0
    for graph, labels in frames:
        c = {k: v for k, v in extremity_geodesics(graph, labels).items() if k in gref}
        if any(c.values()):
            used += 1
        for k, v in c.items():
            lens[k] += v
        for k, v in limb_radii(graph, labels).items():
            rads[k] += v
    if used < params.min_frames or not any(lens.values()):
        raise VolcapError(f"{source}: no frame shows a free head, arm or leg (every limb merged "
                          "with the trunk); calibrate on other frames (--frames) or pass --body")
    rref = dict(params.radius_ref_m)
    slope = dict(params.geodesic_thickness_slope_m)
    # length scale and thickness depend on each other (a thicker body's geodesics run
    # longer): the scale at thickness 1, the thickness at that scale, the scale again
    t = 1.0
    for _ in range(2):
        s = float(np.median([x / (gref[k] + slope.get(k, 0.0) * (t - 1.0))
                             for k, v in lens.items() for x in v]))
        ratios = [r / (s * rref[k]) for k, v in rads.items() for r in v]
        t = float(np.median(ratios)) if ratios else 1.0
    bones, radii = dims_fields()
    vals = {b: getattr(ref, b) for b in bones}
    for b, slope in params.thickness_slope_m:
        vals[b] = vals[b] + slope * (t - 1.0)
    vals = {b: v * s for b, v in vals.items()}
    vals.update({r: getattr(ref, r) * s * t for r in radii})
    dims = replace(ref, **vals, provenance=f"volcap calibrate {source}: {used} frames, "
                   f"length scale {s:.3f}, thickness {t:.2f}")
    return Calibration(dims, s, t, used, {k: (len(v), float(np.median(v)) if v else None)
                                          for k, v in lens.items()})
