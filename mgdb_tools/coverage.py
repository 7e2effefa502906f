"""Does a database cover these frames? (``mgdb coverage``, paper section 2.3.2b-c).

A frame is labelled right when a graph of its topology, with similar attributes,
is in the MGDB. For frames with ground truth (:mod:`mgdb_tools.cases`) this module
reports, per frame, whether the frame's true topology class is in the database at
all (*covered*), the best match's cost and margin, whether the matched topology is
the true one and the part-label accuracy of the match (voxel-wise, as
``volcap eval``). The summary says what to add: the missing classes with their
counts and an example frame each, and how costs differ between covered and not
covered frames (a high best cost on a covered frame means the attributes, not the
topology, are missing). Frames with the body outside the common field of view
are reported as such and left out of the shares.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from volcap.io.atomic import save_figure
from volcap.labels import canonical_topology

from .candidates import FrameCandidates

__all__ = [
    "FrameCoverage",
    "coverage_png",
    "format_coverage",
    "frame_coverage",
    "summarise_coverage",
]


@dataclass(frozen=True)
class FrameCoverage:
    """Coverage of one frame (``status``: ``ok``, ``outside view`` or ``failed``)."""

    frame: str
    status: str
    gt_topology: str | None = None
    covered: bool | None = None
    model: str | None = None
    topology: str | None = None
    cost: float | None = None
    margin: float | None = None
    topology_ok: bool | None = None
    label_correct: int = 0
    label_total: int = 0
    reason: str | None = None

    @property
    def label_accuracy(self) -> float | None:
        return self.label_correct / self.label_total if self.label_total else None

    def to_dict(self) -> dict:
        d = asdict(self)
        d["label_accuracy"] = self.label_accuracy
        if d["margin"] is not None and not math.isfinite(d["margin"]):
            d["margin"] = None
        return d


def frame_coverage(fc: FrameCandidates, db_topologies: set) -> FrameCoverage:
    """Coverage record of one ranked frame; ``db_topologies``: the database's classes."""
    case = fc.case
    if case.error is not None or case.graph is None:
        status = "outside view" if not case.in_view else "failed"
        return FrameCoverage(case.name, status, reason=case.error)
    topo = canonical_topology(case.gt_topology)
    covered = topo in db_topologies
    common = dict(gt_topology=topo, covered=covered, label_total=case.total)
    if not case.in_view:
        common["reason"] = f"silhouette at the image border in views {list(case.border_views)}"
    status = "ok" if case.in_view else "outside view"
    best = fc.best
    if best is None:
        return FrameCoverage(case.name, status, **common)
    return FrameCoverage(case.name, status, model=best.model_id, topology=best.topology,
                         cost=best.cost, margin=fc.margin, topology_ok=best.topology_ok,
                         label_correct=best.correct, **common)


def _dist(xs: Sequence[float]) -> dict:
    if not xs:
        return {"n": 0}
    a = np.asarray(xs, float)
    return {"n": len(a), "median": float(np.median(a)), "p90": float(np.percentile(a, 90)),
            "max": float(a.max()), "mean": float(a.mean())}


def summarise_coverage(frames: Iterable[FrameCoverage], *, db: str = "", n_entries: int = 0,
                       n_topologies: int = 0) -> dict:
    """Summary of frame records: shares, missing classes, cost distributions.

    Shares are over the frames inside the field of view that produced a graph.
    ``missing`` lists the true classes absent from the database, most frequent
    first, each with its count and the first frame showing it.
    """
    frames = list(frames)
    ok = [f for f in frames if f.status == "ok"]
    covered = [f for f in ok if f.covered]
    missing: dict[str, dict] = {}
    for f in ok:
        if not f.covered:
            m = missing.setdefault(f.gt_topology or "?", {"count": 0, "example": f.frame})
            m["count"] += 1
    correct = sum(f.label_correct for f in ok)
    total = sum(f.label_total for f in ok)
    topo = [f.topology_ok for f in ok if f.topology_ok is not None]
    status = Counter(f.status for f in frames)
    return {
        "db": db, "entries": n_entries, "topologies": n_topologies,
        "frames": len(frames), "in_view": len(ok), "outside_view": status["outside view"],
        "failed": status["failed"],
        "covered": len(covered), "covered_share": len(covered) / len(ok) if ok else None,
        "label_accuracy": correct / total if total else None,
        "label_accuracy_covered": _share(covered),
        "label_accuracy_not_covered": _share([f for f in ok if not f.covered]),
        "topology_rate": sum(topo) / len(topo) if topo else None,
        "missing": [{"topology": k, **v} for k, v in
                    sorted(missing.items(), key=lambda kv: (-kv[1]["count"], kv[0]))],
        "cost_covered": _dist([f.cost for f in covered if f.cost is not None]),
        "cost_not_covered": _dist([f.cost for f in ok if not f.covered and f.cost is not None]),
    }


def _share(frames: Sequence[FrameCoverage]) -> float | None:
    t = sum(f.label_total for f in frames)
    return sum(f.label_correct for f in frames) / t if t else None


def _pct(x) -> str:
    return "-" if x is None else f"{100 * x:.1f} %"


def _num(x, spec=".3f") -> str:
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, spec)


def format_coverage(frames: Sequence[FrameCoverage], summary: dict, *, per_frame: bool = True) -> str:
    """Plain-text report: one line per frame (optional), then the summary."""
    lines = []
    if per_frame:
        lines.append(f"{'frame':<24} {'status':<12} {'covered':<7} {'cost':>7} {'margin':>7} "
                     f"{'labels':>7} {'topo':<4} true class -> matched class")
        for f in frames:
            lines.append(f"{f.frame:<24} {f.status:<12} {('-' if f.covered is None else 'yes' if f.covered else 'NO'):<7} "
                         f"{_num(f.cost):>7} {_num(f.margin):>7} {_pct(f.label_accuracy):>7} "
                         f"{('-' if f.topology_ok is None else 'ok' if f.topology_ok else 'no'):<4} "
                         f"{f.gt_topology or '-'} -> {f.topology or '-'}"
                         + (f"  ({f.reason})" if f.reason else ""))
        lines.append("")
    s = summary
    lines.append(f"{s['db']}: {s['entries']} entries, {s['topologies']} topologies")
    lines.append(f"frames: {s['frames']} ({s['in_view']} in view, {s['outside_view']} outside the "
                 f"common field of view, {s['failed']} failed)")
    lines.append(f"covered (true class in the database): {s['covered']} of {s['in_view']} "
                 f"({_pct(s['covered_share'])})")
    lines.append(f"part-label accuracy: {_pct(s['label_accuracy'])} (covered "
                 f"{_pct(s['label_accuracy_covered'])}, not covered {_pct(s['label_accuracy_not_covered'])}); "
                 f"topology right: {_pct(s['topology_rate'])}")
    for key, what in (("cost_covered", "covered"), ("cost_not_covered", "not covered")):
        d = s[key]
        if d["n"]:
            lines.append(f"best cost, {what}: median {d['median']:.3f}, p90 {d['p90']:.3f}, "
                         f"max {d['max']:.3f} ({d['n']} frames)")
    if s["missing"]:
        lines.append(f"missing classes ({len(s['missing'])}):")
        for m in s["missing"]:
            lines.append(f"  {m['count']:4d}  {m['topology']}  e.g. {m['example']}")
    return "\n".join(lines)


def coverage_png(frames: Sequence[FrameCoverage], out_png, *, title: str = "") -> Path:
    """Histogram of best-match costs, covered vs not covered frames (matplotlib Agg)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = [f for f in frames if f.status == "ok" and f.cost is not None]
    cov = [f.cost for f in ok if f.covered]
    unc = [f.cost for f in ok if not f.covered]
    hi = max([*cov, *unc, 0.1])
    bins = np.linspace(0, hi * 1.02, 30)
    fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=100)
    ax.hist([cov, unc], bins=bins, stacked=True, color=["#3a7", "#d54"],
            label=[f"true class in DB ({len(cov)})", f"not in DB ({len(unc)})"])
    ax.set_xlabel("best match cost (graph edit distance)")
    ax.set_ylabel("frames")
    ax.set_title(title or "mgdb coverage")
    ax.legend()
    fig.tight_layout()
    out = save_figure(fig, out_png)
    plt.close(fig)
    return out
