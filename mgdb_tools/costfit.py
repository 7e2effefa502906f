"""Fitting the matching weights k1, k2, k3 on ground-truth frames (``mgdb fit-costs``).

The paper leaves the weights of node substitution,
``k1 |volume1 - volume2| + k2 |length1 - length2|`` (section 2.3.2c), at 1 and names
learning them as future work; ``k3`` weighs our branch-height term
(:mod:`volcap.matching.attributes`). The fit maximises **part-label accuracy**
(voxel-wise, pooled over frames, as ``volcap eval``): the database's whole job
is to label branches, the labels are what changes when the weights change, and
the score is dense (every skeleton voxel counts) and needs no joint fit, whose
own errors (section 2.4) would otherwise be fitted into the matching weights.
``objective="extremities"`` minimises the mean extremity error instead (head
top, hands, feet; a missing one counts :attr:`FitConfig.missing_extremity_m`).

The search is a grid over log-spaced weights followed by coordinate refinement
(the score is piecewise constant in the weights, so gradient and simplex
methods stall on its plateaus). Every frame's candidate models are ranked once
under a few anchor weightings (:func:`candidate_pools`); each trial weighting
re-ranks only those by their exact edit distance, so a trial costs a few dozen
edit distances per frame, not a database scan (on the shipped database: pools of
15-40 models, about 1 s per frame to build, 40 ms per frame and weighting).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from itertools import product

import numpy as np

from volcap.evaluation.metrics import EXTREMITIES, assign_sides
from volcap.joints.fit import fit_joints
from volcap.matching.edit_distance import graph_edit_distance, match

from .candidates import labels_for
from .cases import FrameCase, score_labels

__all__ = [
    "OBJECTIVES",
    "CostFit",
    "FitConfig",
    "Trial",
    "candidate_pools",
    "evaluate_weights",
    "fit_costs",
]

OBJECTIVES = ("labels", "extremities")


@dataclass(frozen=True)
class FitConfig:
    """Search space of the fit.

    Attributes
    ----------
    k1_grid, k2_grid : tuple of float
        Trial values of the volume and length weights (unitless: the attributes
        are shares of the whole skeleton).
    k3_grid : tuple of float
        Trial values of the branch-height weight (0 = the paper's cost).
    refine_steps : int
        Coordinate-refinement rounds after the grid, each halving the log step.
    pool_k : int
        Candidates per frame and anchor weighting (:func:`candidate_pools`).
    missing_extremity_m : float
        Error charged for an extremity the estimate does not give (metres; the
        extremity objective only). 0.3 m, about a forearm's length: a chosen
        penalty (a missing hand should cost more than a misplaced one), not a
        measured number.
    """

    k1_grid: tuple = (0.25, 0.5, 1.0, 2.0, 4.0)
    k2_grid: tuple = (0.25, 0.5, 1.0, 2.0, 4.0)
    k3_grid: tuple = (0.0, 0.5, 1.0, 2.0)
    refine_steps: int = 2
    pool_k: int = 10
    missing_extremity_m: float = 0.3


@dataclass(frozen=True)
class Trial:
    """One weighting and its score (``accuracy``: part labels; ``extremity_mm``: mean error)."""

    k1: float
    k2: float
    k3: float
    accuracy: float
    extremity_mm: float | None = None


@dataclass(frozen=True)
class CostFit:
    """Result of :func:`fit_costs`: before (the database's weights), the paper's, the best."""

    before: Trial
    paper: Trial
    best: Trial
    objective: str
    trials: tuple
    frames: int


def candidate_pools(cases: Sequence[FrameCase], db, config: FitConfig = FitConfig()) -> list[tuple]:
    """Each frame's candidate model ids: its top-``pool_k`` under anchor weightings.

    Anchors: the database's weights, the paper's (1, 1, 0), and every corner of the
    grid, so a trial weighting's best model is, in practice, in the pool.
    """
    anchors = {(db.k1, db.k2, db.k3), (1.0, 1.0, 0.0)}
    anchors |= set(product((min(config.k1_grid), max(config.k1_grid)),
                           (min(config.k2_grid), max(config.k2_grid)),
                           (min(config.k3_grid), max(config.k3_grid))))
    pools = []
    for c in cases:
        ids: set = set()
        if c.graph is not None:
            for k1, k2, k3 in sorted(anchors):
                ids |= {m.model_id for m in match(c.graph, db, k=config.pool_k, k1=k1, k2=k2, k3=k3)}
        pools.append(tuple(sorted(ids)))
    return pools


def _extremity_error_m(case: FrameCase, labels: dict, missing_m: float) -> float:
    try:
        est = {n: np.asarray(p, float) for n, p in fit_joints(case.graph, labels).positions.items()}
        assignment = assign_sides(est, case.gt_joints)
    except Exception:  # a labelling the joint fit cannot use: every extremity missing
        return missing_m
    got = {g: float(np.linalg.norm(est[n] - case.gt_joints[g])) for n, g in assignment.items()}
    return float(np.mean([got.get(e, missing_m) for e in EXTREMITIES]))


def evaluate_weights(cases: Sequence[FrameCase], db, pools: Sequence[tuple], k1: float,
                     k2: float, k3: float, *, objective: str = "labels",
                     config: FitConfig = FitConfig()) -> Trial:
    """Score one weighting: every frame labelled by its cheapest pooled candidate."""
    correct = total = 0
    ext: list[float] = []
    for case, pool in zip(cases, pools):
        total += case.total
        best = None
        for mid in pool:
            cost, mapping = graph_edit_distance(case.graph, db.graphs[mid].graph, k1, k2, k3=k3,
                                                upper_bound=None if best is None else best[0])
            if mapping is not None and (best is None or (cost, mid) < best[:2]):
                best = (cost, mid, mapping)
        if best is None:
            if objective == "extremities":
                ext.append(config.missing_extremity_m)
            continue
        labels = labels_for(case, db.graphs[best[1]].graph, best[2])
        correct += score_labels(case, labels)
        if objective == "extremities":
            ext.append(_extremity_error_m(case, labels, config.missing_extremity_m))
    return Trial(float(k1), float(k2), float(k3), correct / total if total else math.nan,
                 1000 * float(np.mean(ext)) if ext else None)


def _better(a: Trial, b: Trial | None, objective: str, home: tuple) -> bool:
    """Is ``a`` better than ``b``? Ties go to the weighting nearer ``home`` (log distance)."""
    if b is None:
        return True
    sa = a.accuracy if objective == "labels" else -(a.extremity_mm or math.inf)
    sb = b.accuracy if objective == "labels" else -(b.extremity_mm or math.inf)
    if abs(sa - sb) > 1e-12:
        return sa > sb

    def dist(t):
        return sum(abs(math.log((x + 0.1) / (h + 0.1))) for x, h in zip((t.k1, t.k2, t.k3), home))
    return dist(a) < dist(b) - 1e-12


def fit_costs(cases: Sequence[FrameCase], db, *, objective: str = "labels",
              config: FitConfig = FitConfig(), progress=None) -> CostFit:
    """Grid search then coordinate refinement of (k1, k2, k3) on ``cases``.

    Parameters
    ----------
    cases : sequence of FrameCase
        Training frames with ground truth (frames without a graph are left out).
    db : volcap.mgdb.database.Database
    objective : {"labels", "extremities"}
    config : FitConfig
    progress : callable(done, total, trial), optional

    Returns
    -------
    CostFit
    """
    if objective not in OBJECTIVES:
        raise ValueError(f"objective: expected one of {', '.join(OBJECTIVES)}, got {objective!r}")
    cases = [c for c in cases if c.graph is not None and c.in_view]
    if not cases:
        raise ValueError("fit-costs: no frame inside the field of view with a skeleton graph")
    pools = candidate_pools(cases, db, config)
    home = (db.k1, db.k2, db.k3)
    seen: dict[tuple, Trial] = {}
    grid = list(product(config.k1_grid, config.k2_grid, config.k3_grid))
    n_planned = len(grid) + 2 + 6 * config.refine_steps

    def trial(w) -> Trial:
        w = tuple(round(float(x), 6) for x in w)
        if w not in seen:
            seen[w] = evaluate_weights(cases, db, pools, *w, objective=objective, config=config)
            if progress:
                progress(len(seen), n_planned, seen[w])
        return seen[w]

    before = trial(home)
    paper = trial((1.0, 1.0, 0.0))
    best = before
    for w in grid:
        t = trial(w)
        if _better(t, best, objective, home):
            best = t
    step = math.log(2.0) / 2
    for _ in range(config.refine_steps):
        for axis in range(3):
            for sign in (-1, 1):
                w = [best.k1, best.k2, best.k3]
                w[axis] = w[axis] * math.exp(sign * step) if w[axis] > 0 else (0.25 if sign > 0 else 0.0)
                t = trial(w)
                if _better(t, best, objective, home):
                    best = t
        step /= 2
    return CostFit(before, paper, best, objective, tuple(seen.values()), len(cases))
