"""Each frame's best database matches, scored against its ground truth (section 2.3.2c).

The database tools that measure or change a database (``mgdb coverage``,
``select``, ``fit-costs``) all ask one question per frame: *if this model were the
best match, how right would the labels be?* :func:`rank_candidates` answers it once
for a frame's top-K models (labels through the exact edit path, then the limb
completion of the pipeline), so that subsets of the database or other cost
weights are evaluated from the cache instead of matching again.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from volcap.labels import canonical_topology
from volcap.matching.completion import complete_limbs
from volcap.matching.edit_distance import graph_edit_distance, label_branches, match

from .cases import FrameCase, score_labels

__all__ = [
    "Candidate",
    "FrameCandidates",
    "labels_for",
    "pooled_accuracy",
    "rank_all",
    "rank_candidates",
]


@dataclass(frozen=True)
class Candidate:
    """One model as a frame's match: its cost and how right its labels are.

    ``correct`` counts the frame's skeleton voxels whose label covers their true
    part (out of :attr:`FrameCase.total`); ``topology_ok`` compares the model's
    class with the frame's ground-truth class.
    """

    model_id: str
    cost: float
    topology: str
    correct: int
    topology_ok: bool


@dataclass(frozen=True, eq=False)
class FrameCandidates:
    """A frame and its top-K candidates in ascending cost (ties by model id)."""

    case: FrameCase
    candidates: tuple

    @property
    def best(self) -> Candidate | None:
        return self.candidates[0] if self.candidates else None

    @property
    def margin(self) -> float:
        """Runner-up cost minus best cost (``inf`` with one candidate, ``nan`` with none)."""
        c = self.candidates
        if not c:
            return math.nan
        return math.inf if len(c) == 1 else float(c[1].cost - c[0].cost)


def labels_for(case: FrameCase, model_graph, mapping, *, complete: bool = True) -> dict:
    """Labels of the frame's branches from one model's edit path (as ``volcap estimate``)."""
    labels = label_branches(case.graph, model_graph, mapping)
    return complete_limbs(case.graph, labels) if complete else labels


def _candidate(case: FrameCase, model, model_id: str, cost: float, mapping,
               complete: bool) -> Candidate:
    labels = labels_for(case, model.graph, mapping, complete=complete)
    return Candidate(str(model_id), float(cost), model.topology, score_labels(case, labels),
                     canonical_topology(model.topology) == canonical_topology(case.gt_topology))


def rank_candidates(case: FrameCase, db, k: int = 20, *, k1: float | None = None,
                    k2: float | None = None, k3: float | None = None,
                    complete: bool = True, among: Sequence[str] | None = None) -> FrameCandidates:
    """The frame's ``k`` best models of ``db``, each with the accuracy of its labels.

    Parameters
    ----------
    case : FrameCase
    db : volcap.mgdb.database.Database
    k : int
        Candidates kept (fewer if the database is smaller).
    k1, k2, k3 : float, optional
        Cost weights; default the database's (``matching:`` of mgdb.yaml).
    complete : bool
        Apply the pipeline's limb completion to the labels (its default).
    among : sequence of str, optional
        Rank only these models, each by its exact edit distance (used to re-rank a
        cached candidate set under other weights without scanning the database).

    Returns
    -------
    FrameCandidates
        Empty when the frame has no graph.
    """
    if case.graph is None:
        return FrameCandidates(case, ())
    w1 = db.k1 if k1 is None else float(k1)
    w2 = db.k2 if k2 is None else float(k2)
    w3 = db.k3 if k3 is None else float(k3)
    if among is None:
        found = [(m.model_id, m.cost, m.mapping) for m in match(case.graph, db, k=k, k1=w1, k2=w2, k3=w3)]
    else:
        found = []
        for mid in among:
            cost, mapping = graph_edit_distance(case.graph, db.graphs[mid].graph, w1, w2, k3=w3)
            found.append((mid, cost, mapping))
        found.sort(key=lambda t: (t[1], str(t[0])))
        found = found[:k]
    return FrameCandidates(case, tuple(_candidate(case, db.graphs[mid], mid, cost, mapping, complete)
                                       for mid, cost, mapping in found))


def rank_all(cases: Iterable[FrameCase], db, k: int = 20, *, progress=None,
             **weights) -> list[FrameCandidates]:
    """:func:`rank_candidates` for every case; ``progress(i, n, case)`` after each."""
    cases = list(cases)
    out = []
    for i, c in enumerate(cases):
        out.append(rank_candidates(c, db, k, **weights))
        if progress:
            progress(i + 1, len(cases), c)
    return out


def pooled_accuracy(frames: Iterable[FrameCandidates]) -> float:
    """Part-label accuracy of the best candidates, voxels pooled over frames (``volcap eval``)."""
    correct = total = 0
    for fc in frames:
        total += fc.case.total
        if fc.best is not None:
            correct += fc.best.correct
    return correct / total if total else math.nan
