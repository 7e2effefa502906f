"""Accuracy and speed of an estimate against synthetic ground truth (paper section 3).

The paper judges its results by eye (section 3.2, Fig. 9 and 10). With synthetic
captures the same questions are measured. In: a RESULT.json written by
``volcap estimate`` and the capture directory's ``gt/`` (joints, topology class,
per-voxel body parts). :mod:`~volcap.evaluation.metrics` scores every frame
(topology class, part labels, joint and extremity errors, stage timings) and
summarises them into a :class:`~volcap.evaluation.metrics.Report`, with the frames
whose body is outside the common field of view apart (:mod:`~volcap.evaluation.view`);
:mod:`~volcap.evaluation.joints` scores joints named by side by name and A/B limbs
by the best assignment; :mod:`~volcap.evaluation.timings` the stage timings;
:mod:`~volcap.evaluation.label_accuracy` is the part-label measure;
:mod:`~volcap.evaluation.report` prints the report as text tables. Out: the
``volcap eval`` JSON and tables (docs/evaluation.md).
"""

from __future__ import annotations

from volcap.lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "metrics": ["FrameMetrics", "Report", "evaluate", "evaluate_frame", "summarise",
                "load_result"],
    "timings": ["timing_stats"],
    "label_accuracy": ["label_counts"],
    "joints": ["score_joints", "assign_sides", "sides_right", "CANONICAL_JOINTS", "ALL_JOINTS"],
    "view": ["joints_in_view"],
    "report": ["format_report"],
})
