"""Which captured frames to review first (``mgdb queue --select``, paper 2.3.2b).

A studio grows its MGDB by labelling the frames the matcher is least sure of.
The criterion is a **ratio test** on the match (in the spirit of Lowe's test for
feature matches): ``ratio = c_best / c_other``, where ``c_best`` is the best
model's edit cost and ``c_other`` the cost of the best model of a *different
topology class*. A ratio near 1 means another class fits almost as well (the
labels hinge on a small difference); a high ``c_best`` with a far ``c_other``
still gives a middle ratio, while an exact match (``c_best = 0``) gives 0.
Runner-ups of the same class do not count: two near-identical entries of one
class make the plain margin small without making the labels uncertain.
Frames are ranked by ratio, highest first, and a frame whose graph is within
``dedupe_cost`` of one already picked is skipped (consecutive frames of a
capture are near duplicates; ``mgdb generate`` would not store both either).
``random`` picks uniformly, ``margin`` (lowest runner-up margin first) and ``cost``
(highest best cost first) are the plain criteria; all three for comparison
(docs/authoring-loop.md).

References
----------
.. [1] D. G. Lowe, "Distinctive image features from scale-invariant keypoints",
   IJCV 60(2), 2004 (the ratio test, section 7.1).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import networkx as nx
import numpy as np

from volcap.matching.edit_distance import graph_edit_distance, match

__all__ = ["CRITERIA", "FrameScore", "score_graph", "score_record", "select_frames"]

#: ``uncertain`` (the ratio test, the default); ``margin`` (lowest runner-up margin)
#: and ``cost`` (highest best cost), the plain criteria, for comparison; ``random``.
CRITERIA = ("uncertain", "margin", "cost", "random")


@dataclass(frozen=True)
class FrameScore:
    """A frame's match summary: best cost, plain margin, cost of another class, ratio."""

    frame: int
    cost: float
    margin: float
    other_cost: float
    ratio: float


def _ratio(best: float, other: float) -> float:
    if not math.isfinite(other):
        return 0.0
    return float(best / other) if other > 0 else 1.0


def score_graph(frame: int, graph: nx.Graph, db, k: int = 10) -> FrameScore:
    """Score a skeleton graph against ``db`` from its top-``k`` matches.

    Without another class among the ``k``, ``c_other`` is bounded below by the
    ``k``-th cost (the ratio is then an upper bound).
    """
    ms = match(graph, db, k=k)
    if not ms:
        return FrameScore(int(frame), math.inf, math.nan, math.inf, 1.0)
    top = db.graphs[ms[0].model_id].topology
    other = next((m.cost for m in ms[1:] if db.graphs[m.model_id].topology != top),
                 ms[-1].cost if len(ms) == k else math.inf)
    margin = ms[1].cost - ms[0].cost if len(ms) > 1 else math.inf
    return FrameScore(int(frame), ms[0].cost, margin, other, _ratio(ms[0].cost, other))


def score_record(record: dict, db=None) -> FrameScore | None:
    """Score a RESULT.json frame from its stored matches (``suggestions``); None if failed.

    With ``db`` the suggestions' classes are known and ``c_other`` is the first of
    another class; without it the runner-up's cost stands in for it.
    """
    if record.get("error") or "cost" not in record:
        return None
    best = float(record["cost"])
    sugg = [(str(m), float(c)) for m, c in (record.get("suggestions") or ())]
    top = record.get("topology")
    others = [c for m, c in sugg[1:]
              if db is None or (m in db.graphs and db.graphs[m].topology != top)]
    other = others[0] if others else (sugg[-1][1] if len(sugg) > 1 else math.inf)
    margin = float(record.get("margin", math.nan))
    return FrameScore(int(record["frame"]), best, margin, other, _ratio(best, other))


def select_frames(scores: Sequence[FrameScore], budget: int, criterion: str = "uncertain", *,
                  graphs: dict | None = None, dedupe_cost: float = 0.05, seed: int = 0,
                  k1: float = 1.0, k2: float = 1.0, k3: float = 0.0) -> list[FrameScore]:
    """The ``budget`` frames to review, in review order.

    Parameters
    ----------
    scores : sequence of FrameScore
    budget : int
    criterion : {"uncertain", "margin", "cost", "random"}
    graphs : dict frame -> networkx.Graph, optional
        With graphs, every criterion but "random" skips a frame within ``dedupe_cost`` (edit cost with
        weights ``k1``, ``k2``, ``k3``) of a frame already picked.
    seed : int
        Seed of "random".
    """
    if criterion not in CRITERIA:
        raise ValueError(f"--select: expected one of {', '.join(CRITERIA)}, got {criterion!r}")
    if budget < 1:
        raise ValueError(f"--budget: expected a positive number, got {budget}")
    scores = list(scores)
    if criterion == "random":
        rng = np.random.default_rng(seed)
        idx = rng.permutation(len(scores))[:budget]
        return [scores[i] for i in idx]
    keys = {"uncertain": lambda s: (-s.ratio, -s.cost, s.frame),
            "margin": lambda s: (math.inf if math.isnan(s.margin) else s.margin, -s.cost, s.frame),
            "cost": lambda s: (-s.cost, s.frame)}
    ranked = sorted(scores, key=keys[criterion])
    picked: list[FrameScore] = []
    for s in ranked:
        if len(picked) >= budget:
            break
        g = (graphs or {}).get(s.frame)
        if g is not None and any(
                graph_edit_distance(g, graphs[p.frame], k1, k2, k3=k3, upper_bound=dedupe_cost)[0]
                < dedupe_cost for p in picked if graphs.get(p.frame) is not None):
            continue
        picked.append(s)
    return picked
