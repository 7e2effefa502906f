"""``volcap estimate``: part labels and joints for frames of a capture (paper Fig. 1).

Argument parsing around :func:`volcap.estimate.estimate_capture`, then RESULT.json and
the optional figures. Exit codes: 0 = every frame estimated; 1 = some or all frames
failed (RESULT.json is still written, with an ``error`` per failed frame); 2 = bad
usage or input (nothing is processed).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from volcap.body.skeleton import read_body
from volcap.cli.tools import CLIError, progress_bar
from volcap.defaults import default_mgdb
from volcap.estimate import estimate_capture
from volcap.io.atomic import atomic_write_text
from volcap.io.capture import open_capture, parse_frames
from volcap.io.ply import write_ply_skeleton, write_ply_volume
from volcap.mgdb.database import load_database
from volcap.parallel import available_cores, parse_executor
from volcap.pipeline import FrameResult, PipelineConfig, check_k3
from volcap.plots import skeleton_figure

EPILOG = """exit status:
  0  every selected frame was estimated
  1  some or all frames failed (RESULT.json is still written; each failed frame has an
     "error"; the counts and the first failures are printed)
  2  bad usage or input (unreadable capture, no MGDB or an empty one, bad option);
     nothing is written
"""


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("capture", metavar="CAPTURE_DIR", help="capture directory (docs/formats.md)")
    p.add_argument("--mgdb", metavar="DIR", default=None,
                   help="model graph database (default: the shipped mgdb/)")
    p.add_argument("--out", metavar="RESULT.json", required=True, help="where to write the result")
    p.add_argument("--frames", default="all", help="frames: all, 3,5,9 or START:STOP:STEP")
    p.add_argument("--figures", metavar="DIR", default=None,
                   help="write a PNG per frame (labelled skeleton, two views, matched model)")
    p.add_argument("--ply", action="store_true",
                   help="with --figures: also write the volume and labelled skeleton as PLY")
    p.add_argument("--source", choices=("auto", "mask", "image"), default="auto",
                   help="silhouettes from masks or from background subtraction (default: masks if present)")
    p.add_argument("--pitch", type=float, default=0.02, help="voxel size in metres (default 0.02)")
    p.add_argument("--method", choices=("saito", "lee"), default="saito", help="thinning method")
    p.add_argument("--no-cleanup", action="store_true", help="skip opening/closing")
    p.add_argument("--no-prune", action="store_true",
                   help="keep skeleton spurs (the paper's setting; the shipped MGDB is pruned)")
    p.add_argument("--k3", type=float, default=None, metavar="X",
                   help="weight of the branch-height matching term (our extension; "
                        "default: the database's matching.k3, 0 = the paper)")
    p.add_argument("--min-views", type=int, default=6, metavar="M",
                   help="keep voxels seen by >= M cameras and inside every silhouette that sees "
                        "them (default 6; 0 = all cameras must see a voxel, the paper's rule)")
    p.add_argument("--joints", choices=("body", "polyline"), default="body",
                   help="body (default): the articulated body fitted to the labelled hull, all "
                        "20 joints with _l/_r sides; polyline: the paper's polyline joints, _a/_b, "
                        "where a labelled branch shows them (docs/accuracy.md, 'Joint modes')")
    p.add_argument("--body", metavar="BODY.yaml", default=None,
                   help="the subject's body (from `volcap calibrate`); default: calibrate from "
                        "up to 24 of the selected frames first")
    track = p.add_mutually_exclusive_group()
    track.add_argument("--track", dest="track", action="store_true", default=None,
                       help="carry the body from frame to frame (default when the capture has "
                            "an fps and the frames are at most 0.25 s apart)")
    track.add_argument("--no-track", dest="track", action="store_false",
                       help="fit every frame on its own")
    p.add_argument("--jobs", type=int, default=1, metavar="N",
                   help="estimate frames in N worker processes (each loads the MGDB once; "
                        "same RESULT.json apart from timings_ms; default 1; 0 = every core)")
    p.add_argument("--executor", default=None, metavar="dask://HOST:PORT",
                   help="estimate frames on the workers of a running Dask scheduler "
                        "(they must see CAPTURE_DIR and the MGDB at the same paths)")
    p.add_argument("--quiet", action="store_true",
                   help="no progress bar (it is shown only when stderr is a terminal)")
    p.epilog = EPILOG
    p.formatter_class = argparse.RawDescriptionHelpFormatter


def run(args) -> int:
    check_k3(args.k3, "--k3")
    if args.jobs < 0:
        raise CLIError(f"--jobs {args.jobs}: expected a number of processes >= 0 (0 = every core)")
    jobs = args.jobs or available_cores()
    if args.executor:
        parse_executor(args.executor)  # a bad address exits 2 before the database loads
    fig_dir = Path(args.figures) if args.figures else None
    if fig_dir is not None and fig_dir.exists() and not fig_dir.is_dir():
        raise CLIError(f"--figures {fig_dir}: is a file, expected a directory (created if missing)")
    if Path(args.out).is_dir():
        raise CLIError(f"--out {args.out}: is a directory, expected a RESULT.json file name")
    capture = open_capture(args.capture)
    frames = parse_frames(args.frames, capture.frames)
    if not frames:
        raise CLIError(f"{args.capture}: no frames selected by --frames {args.frames!r}")
    db_path = Path(args.mgdb) if args.mgdb else default_mgdb()
    if not (db_path / "mgdb.yaml").exists():
        raise CLIError(f"{db_path}: not an MGDB (no mgdb.yaml); pass --mgdb DIR")
    db = load_database(db_path)
    config = PipelineConfig(pitch=args.pitch, cleanup=not args.no_cleanup,
                            method=args.method, prune=not args.no_prune,
                            min_views=args.min_views or None, k3=args.k3,
                            joint_mode=args.joints)
    dims = read_body(args.body) if args.body else None
    if fig_dir:
        fig_dir.mkdir(parents=True, exist_ok=True)

    def figures(fr: FrameResult) -> None:
        if fr.ok:
            _figures(fig_dir, fr, db, args.ply)

    with progress_bar(len(frames), "estimate", "frame", quiet=args.quiet) as bar:
        def progress(done: int, total: int, failed: int) -> None:
            bar.update(1)
            bar.set_postfix(ok=done - failed, failed=failed)

        result = estimate_capture(capture, db, config, frames=frames, source=args.source,
                                  progress=progress, on_frame=figures if fig_dir else None,
                                  dims=dims, track=args.track, jobs=jobs, executor=args.executor)
    if result.tracked and (jobs > 1 or args.executor):
        print("note: a tracked sequence runs in one process, frame after frame (each starts "
              "from the previous one); --no-track runs the frames in parallel", file=sys.stderr)
    atomic_write_text(args.out, json.dumps(result.to_json_dict(), indent=1))
    failed = [f for f in result.frames if not f.ok]
    print(f"wrote {args.out}: {len(result.frames)} frames, {result.n_estimated} estimated, "
          f"{len(failed)} failed", file=sys.stderr)
    for f in failed[:10]:
        print(f"  frame {f.frame}: {f.error}", file=sys.stderr)
    if len(failed) > 10:
        print(f"  ... {len(failed) - 10} more in {args.out}", file=sys.stderr)
    return 1 if failed else 0


def _figures(fig_dir: Path, fr: FrameResult, db, ply: bool) -> None:
    rec, res = fr.to_record(), fr.skeleton
    model = db.graphs[rec["model"]].graph if rec.get("model") in db.graphs else None
    pts = res.volume.occupied_centers() if res is not None else None
    skeleton_figure(rec, volume_points=pts, model_graph=model,
                    out_png=fig_dir / f"frame_{rec['frame']:06d}.png")
    if ply and res is not None:
        write_ply_volume(res.volume, fig_dir / f"frame_{rec['frame']:06d}_volume.ply")
        write_ply_skeleton(rec, fig_dir / f"frame_{rec['frame']:06d}_skeleton.ply")
