"""A minimal database that keeps label accuracy on given frames (``mgdb select``).

The paper names "MGDB optimisation" as future work (section 4): a database as
small as possible that still labels the frames right. We solve it as set
selection over entries by **greedy forward selection with lazy evaluation**
(the CELF scheme of Leskovec et al.): each frame's top-K matches in the full
database are ranked once (:mod:`mgdb_tools.candidates`); with a subset S, a frame
is labelled by its cheapest candidate in S (its true best match in S whenever
that is among the full database's top K), and the subset's accuracy is the voxel
count its candidates get right, pooled over frames (``volcap eval``'s part-label
accuracy). Each step adds the entry of largest marginal gain; gains are kept in
a heap as upper bounds and only the top one is recomputed, so most entries are
never re-evaluated. Frames none of whose K candidates is selected count as
wrong, so predicted accuracies are pessimistic; :func:`write_subset` callers
measure the written database again with the real matcher.

References
----------
.. [1] J. Leskovec, A. Krause, C. Guestrin, C. Faloutsos, J. VanBriesen and
   N. Glance, "Cost-effective outbreak detection in networks", KDD 2007.
"""

from __future__ import annotations

import heapq
import os
import shutil
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import yaml

from volcap.io.atomic import atomic_open, atomic_write_text, fsync_dir, save_figure
from volcap.mgdb.database import graph_path, read_header

from .candidates import FrameCandidates

__all__ = [
    "OBJECTIVES",
    "Selection",
    "candidate_value",
    "curve_png",
    "curve_table",
    "greedy_select",
    "prefix_for_loss",
    "write_subset",
]


@dataclass(frozen=True)
class Selection:
    """Entries in the order greedy selection added them, and the accuracy after each.

    ``accuracy[i]`` is the pooled part-label accuracy with ``order[:i + 1]``;
    ``full_accuracy`` that of the whole database (every frame's best candidate).
    """

    order: tuple
    accuracy: tuple
    full_accuracy: float
    total_voxels: int
    evaluations: int

    def size_for(self, accuracy: float) -> int | None:
        """Fewest entries reaching ``accuracy`` (None if the greedy order never does)."""
        for i, a in enumerate(self.accuracy):
            if a >= accuracy - 1e-12:
                return i + 1
        return None


#: What a frame's match is worth: ``labels`` counts its right voxels; ``labels+topology``
#: counts them only when the matched class is the frame's true class as well (part
#: labels forgive a wrong class whose composite labels cover the right parts).
OBJECTIVES = ("labels", "labels+topology")


def candidate_value(c, objective: str = "labels") -> int:
    """Voxels a candidate gets right under ``objective`` (see :data:`OBJECTIVES`)."""
    if objective not in OBJECTIVES:
        raise ValueError(f"objective: expected one of {', '.join(OBJECTIVES)}, got {objective!r}")
    return c.correct if objective == "labels" or c.topology_ok else 0


def greedy_select(frames: Sequence[FrameCandidates], *, max_size: int | None = None,
                  objective: str = "labels", progress=None) -> Selection:
    """Greedy forward selection of entries by marginal gain in label accuracy (lazy).

    Parameters
    ----------
    frames : sequence of FrameCandidates
        Each frame's top-K candidates in the full database.
    max_size : int, optional
        Stop after this many entries (default: when no entry gains any more).
    objective : {"labels", "labels+topology"}
        What a frame's match is worth (:data:`OBJECTIVES`); accuracies are of that value.
    progress : callable(size, accuracy), optional

    Returns
    -------
    Selection
    """
    total = sum(fc.case.total for fc in frames)
    full = sum(candidate_value(fc.best, objective) for fc in frames if fc.best is not None)
    occ: dict[str, list[tuple[int, int, int]]] = {}   # entry -> [(frame, rank, correct)]
    for f, fc in enumerate(frames):
        for r, c in enumerate(fc.candidates):
            occ.setdefault(c.model_id, []).append((f, r, candidate_value(c, objective)))
    rank = [len(fc.candidates) for fc in frames]       # rank of the frame's pick (K = none)
    value = [0] * len(frames)

    def gain(e: str) -> int:
        return sum(c - value[f] for f, r, c in occ[e] if r < rank[f])

    heap = [(-gain(e), e) for e in sorted(occ)]
    heapq.heapify(heap)
    evals = len(heap)
    order, acc = [], []
    current = 0
    limit = len(occ) if max_size is None else min(int(max_size), len(occ))
    while heap and len(order) < limit:
        _, e = heapq.heappop(heap)
        g = gain(e)
        evals += 1
        if heap and g < -heap[0][0]:
            heapq.heappush(heap, (-g, e))   # bound was stale: someone else may be better
            continue
        if g <= 0 and max_size is None:
            break
        for f, r, c in occ[e]:
            if r < rank[f]:
                rank[f], value[f] = r, c
        current += g
        order.append(e)
        acc.append(current / total if total else 0.0)
        if progress:
            progress(len(order), acc[-1])
    return Selection(tuple(order), tuple(acc), full / total if total else 0.0, total, evals)


def prefix_for_loss(sel: Selection, max_loss_points: float) -> int:
    """Fewest greedy entries within ``max_loss_points`` percentage points of the full accuracy."""
    n = sel.size_for(sel.full_accuracy - max_loss_points / 100.0)
    return len(sel.order) if n is None else n


def write_subset(db_path, ids: Sequence[str], out_path, *, note: dict | None = None) -> Path:
    """Write the entries ``ids`` of a database as a new database at ``out_path``.

    ``mgdb.yaml`` keeps the source's settings (name, matching weights, labels) and
    gets a ``selection:`` record (``note``). The directory is built beside
    ``out_path`` and renamed into place, so a reader never sees half of it;
    an existing ``out_path`` is refused.
    """
    src, out = Path(db_path), Path(out_path)
    if out.exists():
        raise ValueError(f"{out}: already exists (choose a new --out directory)")
    header = dict(read_header(src))
    header["description"] = (f"{len(ids)} entries selected from {src} by `mgdb select`"
                             + (f"; {header['description']}" if header.get("description") else ""))
    if note:
        header["selection"] = note
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        (tmp / "graphs").mkdir()
        for gid in ids:
            dst = graph_path(tmp, gid)
            dst.parent.mkdir(parents=True, exist_ok=True)
            with open(graph_path(src, gid), "rb") as fi, atomic_open(dst, "wb", encoding=None) as fo:
                shutil.copyfileobj(fi, fo)
        atomic_write_text(tmp / "mgdb.yaml", yaml.safe_dump(header, sort_keys=False,
                                                            default_flow_style=None))
        os.rename(tmp, out)
        fsync_dir(out.parent)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out


def curve_table(sel: Selection, sizes: Sequence[int] | None = None) -> list[tuple[int, float]]:
    """(size, accuracy) at 1, 2, 5, 10, 20, 50, ... entries and at the end of the order."""
    n = len(sel.order)
    if sizes is None:
        sizes, s = [], 1
        while s < n:
            sizes += [x for x in (s, 2 * s, 5 * s) if x < n]
            s *= 10
        sizes.append(n)
    return [(s, sel.accuracy[s - 1]) for s in sorted(set(sizes)) if 1 <= s <= n]


def curve_png(sel: Selection, out_png, *, db_size: int, chosen: int | None = None,
              title: str = "") -> Path:
    """Accuracy vs database size of the greedy order, with the full database's level."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=100)
    xs = range(1, len(sel.accuracy) + 1)
    ax.plot(xs, [100 * a for a in sel.accuracy], color="#27c", label="greedy subset")
    ax.axhline(100 * sel.full_accuracy, color="#888", ls="--",
               label=f"full database ({db_size} entries)")
    ax.axhline(100 * sel.full_accuracy - 1, color="#bbb", ls=":", label="1 point below")
    if chosen:
        ax.axvline(chosen, color="#d54", lw=1, label=f"written: {chosen} entries")
    ax.set_xscale("log")
    ax.set_xlabel("entries")
    ax.set_ylabel("part-label accuracy (%)")
    lo = min([100 * a for a in sel.accuracy[len(sel.accuracy) // 20:]] or [0])
    ax.set_ylim(max(0, lo - 2), 100)
    ax.set_title(title or "mgdb select")
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    out = save_figure(fig, out_png)
    plt.close(fig)
    return out
