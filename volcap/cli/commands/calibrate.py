"""``volcap calibrate``: the subject's bone lengths and radii from a capture (body.yaml).

Argument parsing around :func:`volcap.estimate.calibrate_capture`. Exit codes: 0 =
written; 2 = bad usage or input, or no frame with a free limb.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from volcap.body.skeleton import write_body
from volcap.cli.tools import CLIError
from volcap.defaults import default_mgdb
from volcap.estimate import calibrate_capture, calibration_frames
from volcap.io.capture import open_capture, parse_frames
from volcap.mgdb.database import load_database
from volcap.pipeline import PipelineConfig


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("capture", metavar="CAPTURE_DIR", help="capture directory (docs/formats.md)")
    p.add_argument("--out", metavar="BODY.yaml", required=True, help="where to write the body")
    p.add_argument("--frames", default=None,
                   help="frames to measure: all, 3,5,9 or START:STOP:STEP (default: 24 spread "
                        "over the capture); frames with free limbs (a T or A pose) are best")
    p.add_argument("--mgdb", metavar="DIR", default=None,
                   help="model graph database (default: the shipped mgdb/)")
    p.add_argument("--source", choices=("auto", "mask", "image"), default="auto",
                   help="silhouettes from masks or from background subtraction")


def run(args) -> int:
    if Path(args.out).is_dir():
        raise CLIError(f"--out {args.out}: is a directory, expected a body.yaml file name")
    capture = open_capture(args.capture)
    frames = parse_frames(args.frames, capture.frames) if args.frames else \
        calibration_frames(capture.frames)
    if not frames:
        raise CLIError(f"{args.capture}: no frames selected by --frames {args.frames!r}")
    db_path = Path(args.mgdb) if args.mgdb else default_mgdb()
    if not (db_path / "mgdb.yaml").exists():
        raise CLIError(f"{db_path}: not an MGDB (no mgdb.yaml); pass --mgdb DIR")
    cal = calibrate_capture(capture, load_database(db_path), PipelineConfig(), frames=frames,
                            source=args.source)
    write_body(args.out, cal.dims)
    bones = ", ".join(f"{k} {v * 100:.1f}" for k, v in cal.dims.bones().items())
    print(f"wrote {args.out}: {cal.n_frames} of {len(frames)} frames used, length scale "
          f"{cal.length_scale:.3f}, thickness {cal.thickness:.2f}; bones (cm): {bones}",
          file=sys.stderr)
    return 0
