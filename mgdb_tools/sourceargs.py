"""Command-line options shared by the commands that measure a database on frames.

``mgdb coverage``, ``select``, ``fit-costs`` and ``queue --select`` take the same
SOURCE arguments: capture directories with ground truth, or BVH files rendered on
the fly (:mod:`mgdb_tools.cases`).
"""

from __future__ import annotations

import argparse
import sys

from tqdm import tqdm

from .cases import CaseConfig, FrameCase, iter_cases

__all__ = ["add_source_arguments", "cases_from_args"]


def _positive(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not v > 0:
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}")
    return v


def add_source_arguments(p: argparse.ArgumentParser, *, option: str | None = None,
                         required: bool = True) -> None:
    """SOURCE... (positional, or after ``option`` such as ``--on``) and their options."""
    help_src = ("capture directories with ground truth (gt/) or BVH files, rendered on the fly")
    if option:
        p.add_argument(option, dest="sources", nargs="+", required=required, metavar="SOURCE",
                       help=help_src)
    else:
        p.add_argument("sources", nargs="+", metavar="SOURCE", help=help_src)
    p.add_argument("--frames", default=None, metavar="START:STOP:STEP",
                   help="frames of every source (default: every frame of a capture, "
                        "every 60th of a BVH file)")
    p.add_argument("--height-scale", type=_positive, default=1.0, metavar="X",
                   help="BVH sources: body height scale")
    p.add_argument("--thickness-scale", type=_positive, default=1.0, metavar="X",
                   help="BVH sources: limb thickness scale")
    p.add_argument("--name-map", default=None, metavar="FILE|NAME",
                   help="BVH sources: joint-name map (synth render --name-map)")
    p.add_argument("--no-recentre", action="store_true",
                   help="BVH sources: keep the clip's own horizontal position")
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def cases_from_args(args) -> list[FrameCase]:
    """Every case of ``args.sources``, with a progress bar on stderr."""
    it = iter_cases(args.sources, args.frames, height_scale=args.height_scale,
                    thickness_scale=args.thickness_scale, recentre=not args.no_recentre,
                    name_map=args.name_map, config=CaseConfig())
    return list(tqdm(it, desc="frames", unit="frame", file=sys.stderr,
                     disable=True if args.quiet else None))
