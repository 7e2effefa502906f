"""``volcap estimate``: part labels and joints for frames of a capture (paper Fig. 1)."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from tqdm import tqdm

from volcap.cli.tools import CLIError
from volcap.defaults import default_mgdb
from volcap.io.atomic import atomic_write_text
from volcap.io.capture import open_capture, parse_frames
from volcap.io.ply import write_ply_skeleton, write_ply_volume
from volcap.mgdb.database import load_database
from volcap.pipeline import Pipeline, PipelineConfig
from volcap.plots import skeleton_figure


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
    p.add_argument("--export-graphs", metavar="QUEUE_DIR", default=None,
                   help="also queue the frames' graphs for `mgdb review`")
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
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def run(args) -> int:


    capture = open_capture(args.capture)
    frames = parse_frames(args.frames, capture.frames)
    if not frames:
        raise CLIError(f"{args.capture}: no frames selected by --frames {args.frames!r}")
    db_path = Path(args.mgdb) if args.mgdb else default_mgdb()
    if not (db_path / "mgdb.yaml").exists():
        raise CLIError(f"{db_path}: not an MGDB (no mgdb.yaml); pass --mgdb DIR")
    db = load_database(db_path)
    if args.k3 is not None and not (args.k3 >= 0 and args.k3 != float("inf")):
        raise CLIError(f"--k3: expected a finite number >= 0, got {args.k3!r}")
    config = PipelineConfig(pitch=args.pitch, cleanup=not args.no_cleanup,
                            method=args.method, prune=not args.no_prune,
                            min_views=args.min_views or None, k3=args.k3)
    pipe = Pipeline(capture.rig, db, config)
    fig_dir = Path(args.figures) if args.figures else None
    if fig_dir:
        fig_dir.mkdir(parents=True, exist_ok=True)
    records, graphs = [], []
    bar = tqdm(frames, desc="estimate", unit="frame", disable=args.quiet, file=sys.stderr)
    for frame in bar:
        t0 = time.perf_counter()
        try:
            masks = capture.masks(frame, source=args.source)
        except (ValueError, OSError) as exc:
            records.append({"frame": frame, "error": f"{type(exc).__name__}: {exc}",
                            "timings_ms": {}})
            continue
        decode_ms = (time.perf_counter() - t0) * 1e3
        rec = pipe.run(masks, frame=frame)
        rec["timings_ms"]["decode"] = round(decode_ms, 3)
        res = rec.pop("_result", None)
        if fig_dir and "error" not in rec:
            _figures(fig_dir, rec, res, db, args.ply)
        if args.export_graphs and res is not None:
            graphs.append((frame, res))
        records.append(rec)
        ok = sum("error" not in r for r in records)
        bar.set_postfix(ok=ok, failed=len(records) - ok)
    out = {"capture": str(Path(args.capture).resolve()), "mgdb": str(db_path.resolve()),
           "config": {"pitch": args.pitch, "method": args.method, "cleanup": not args.no_cleanup,
                      "prune": not args.no_prune, "source": args.source,
                      "k3": float(db.k3 if args.k3 is None else args.k3)},
           "frames": records}
    atomic_write_text(args.out, json.dumps(out, indent=1))
    if args.export_graphs:
        from mgdb_tools.queue import queue_results
        queue_results(args.export_graphs, Path(args.capture), graphs, db)
    failed = [r for r in records if "error" in r]
    print(f"wrote {args.out}: {len(records)} frames, {len(failed)} failed", file=sys.stderr)
    for r in failed[:10]:
        print(f"  frame {r['frame']}: {r['error']}", file=sys.stderr)
    return 0


def _figures(fig_dir: Path, rec: dict, res, db, ply: bool) -> None:
    model = db.graphs[rec["model"]].graph if rec.get("model") in db.graphs else None
    pts = res.volume.occupied_centers() if res is not None else None
    skeleton_figure(rec, volume_points=pts, model_graph=model,
                    out_png=fig_dir / f"frame_{rec['frame']:06d}.png")
    if ply and res is not None:
        write_ply_volume(res.volume, fig_dir / f"frame_{rec['frame']:06d}_volume.ply")
        write_ply_skeleton(rec, fig_dir / f"frame_{rec['frame']:06d}_skeleton.ply")
