"""Stage timings of an estimate: median and 95th percentile per stage, frames per second.

The paper reports speed per stage (section 3.3); ``volcap eval`` reads the
``timings_ms`` RESULT.json gives every frame (docs/evaluation.md).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

__all__ = ["IO_STAGES", "timing_stats"]

#: Stages outside the compute path: image decoding is file I/O, not capture compute,
#: so it is reported beside the frame rate rather than in it.
IO_STAGES = ("decode",)

def _total_ms(t: Mapping) -> float:
    # The pipeline's "total" covers every compute stage; decoding is timed outside it.
    if "total" in t:
        return float(t["total"])
    return float(sum(v for k, v in t.items() if k not in IO_STAGES))


def timing_stats(timings: Sequence[Mapping[str, float]]) -> dict:
    """Median and 95th percentile per stage, and frames per second.

    Parameters
    ----------
    timings : sequence of mapping stage -> milliseconds
        The ``timings_ms`` of each frame. ``total`` (if present) is the compute time of
        the frame; otherwise the sum of the stages other than :data:`IO_STAGES`.

    Returns
    -------
    dict
        ``stages``: stage -> ``{"median_ms", "p95_ms", "n"}`` (over frames that have the
        stage); ``total``: the same for the per-frame total; ``fps_median`` =
        1000 / median total; ``fps_mean`` = frames * 1000 / summed total;
        ``fps_with_io_median``: as ``fps_median`` with decoding added.
    """
    timings = [t for t in timings if t]
    stages: dict[str, list[float]] = {}
    for t in timings:
        for k, v in t.items():
            stages.setdefault(k, []).append(float(v))

    def stat(xs):
        a = np.asarray(xs, float)
        return {"median_ms": float(np.median(a)), "p95_ms": float(np.percentile(a, 95)),
                "n": int(len(a))}

    totals = [_total_ms(t) for t in timings]
    with_io = [_total_ms(t) + sum(float(t.get(k, 0.0)) for k in IO_STAGES) for t in timings]
    out = {"stages": {k: stat(v) for k, v in stages.items() if k != "total"},
           "total": stat(totals) if totals else None,
           "fps_median": None, "fps_mean": None, "fps_with_io_median": None}
    if totals:
        med, s = float(np.median(totals)), float(np.sum(totals))
        out["fps_median"] = 1000.0 / med if med > 0 else None
        out["fps_mean"] = len(totals) * 1000.0 / s if s > 0 else None
        mio = float(np.median(with_io))
        out["fps_with_io_median"] = 1000.0 / mio if mio > 0 else None
    return out
