"""``volcap eval``: accuracy and speed of a RESULT.json against the capture's ground truth.

The evaluation of paper section 3 on synthetic captures
(:func:`volcap.evaluation.metrics.evaluate`, docs/evaluation.md).

Failed frames of the estimate count as failures (topology, extremities) and are listed;
speed is measured on estimated frames only. Frames with the body outside the common
field of view are reported apart and not scored. Exit codes: 0 = every frame of the
result that has ground truth was estimated; 1 = some or all failed, in view or not (the
report is still printed and written); 2 = bad usage or input.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from volcap.cli.tools import CLIError
from volcap.evaluation.metrics import evaluate
from volcap.evaluation.report import format_report
from volcap.io.atomic import atomic_write_text


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("capture", metavar="CAPTURE_DIR", help="capture directory with gt/ (synth render)")
    p.add_argument("result", metavar="RESULT.json", help="output of `volcap estimate`")
    p.add_argument("--out", metavar="metrics.json", default=None,
                   help="also write the metrics as JSON (per frame, per pose, per joint, timings)")


def run(args) -> int:
    capture, result = Path(args.capture), Path(args.result)
    if not capture.is_dir():
        raise CLIError(f"{capture}: no such capture directory")
    if not result.is_file():
        raise CLIError(f"{result}: no such RESULT.json file")
    report = evaluate(capture, result)
    print(format_report(report))
    if args.out:
        atomic_write_text(args.out, report.to_json())
        print(f"\nwrote {args.out}")
    outside = (report.out_of_view or {}).get("summary") or {}
    return 1 if report.summary["n_failed"] or outside.get("n_failed") else 0
