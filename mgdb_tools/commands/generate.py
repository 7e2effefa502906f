"""``mgdb generate``: labelled MGDB entries from synthetic poses (section 2.3.2b)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from synth.bvh import read_bvh
from synth.poses import load_library
from synth.retarget import apply_name_map, load_name_map
from volcap.cli.tools import CLIError
from volcap.io.capture import parse_frames
from volcap.matching.edit_distance import RECOMMENDED_K3
from volcap.mgdb.database import load_database
from volcap.pipeline import check_k3

from ..generate import generate, plan_units


def _floats(text: str) -> list[float]:
    try:
        vals = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated numbers, got {text!r}") from None
    if not vals or any(v <= 0 for v in vals):
        raise argparse.ArgumentTypeError(f"expected positive numbers, got {text!r}")
    return vals


def _shapes(text: str) -> list[tuple[float, float]]:
    """``1x1,0.95x1.2`` -> [(1.0, 1.0), (0.95, 1.2)] (height scale, thickness scale)."""
    out = []
    for item in (v.strip() for v in text.split(",")):
        h, sep, t = item.partition("x")
        try:
            pair = (float(h), float(t)) if sep else None
        except ValueError:
            pair = None
        if pair is None or min(pair) <= 0:
            raise argparse.ArgumentTypeError(f"expected HEIGHTxTHICKNESS pairs such as 1x1,0.95x1.2, "
                                             f"got {item!r}")
        out.append(pair)
    return out


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("db", metavar="DB_DIR", help="database directory (created if missing)")
    p.add_argument("--poses", metavar="all|NAMES", default=None,
                   help="library poses: 'all' or comma-separated names (see `synth poses`)")
    p.add_argument("--variants", metavar="N", type=int, default=0,
                   help="also N jittered variants of every library pose (see --jitter)")
    p.add_argument("--jitter", metavar="DEG", type=float, default=8.0,
                   help="standard deviation of the variants' joint-angle noise, degrees")
    p.add_argument("--mix", action="store_true",
                   help="also mixed poses: every pose's upper body on each other leg posture of "
                        "--poses, and one pose's left arm with another's right arm")
    p.add_argument("--random", metavar="N", type=int, default=0, help="N random poses within joint limits")
    p.add_argument("--seed", type=int, default=0, help="seed of the random poses (deterministic)")
    p.add_argument("--bvh", metavar="FILE", action="append", default=[],
                   help="BVH motion to sample frames from (repeat for several files)")
    p.add_argument("--frames", default="0::60",
                   help="BVH frames START:STOP:STEP or a list, for every --bvh file (default every 60th)")
    p.add_argument("--name-map", metavar="FILE|NAME", default=None,
                   help="with --bvh: YAML map BVH joint -> rig joint for other skeletons "
                        "(shipped: cmu_mb, cmu_3dsmax, mixamo). Entries are always posed at the "
                        "studio centre (the database is translation invariant)")
    p.add_argument("--height-scales", type=_floats, default=[1.0], metavar="X,Y", help="body height scales")
    p.add_argument("--thickness-scales", type=_floats, default=[1.0], metavar="X,Y", help="limb thickness scales")
    p.add_argument("--shapes", type=_shapes, default=None, metavar="HxT,HxT",
                   help="body shapes as height x thickness pairs (e.g. 1x1,0.95x1.2); instead of "
                        "every combination of --height-scales and --thickness-scales")
    p.add_argument("--pitch", type=float, default=0.02, help="voxel size in metres")
    p.add_argument("--no-prune", action="store_true",
                   help="do not prune skeleton spurs (the paper's setting; use the same for estimate)")
    p.add_argument("--jobs", type=int, default=1, help="worker processes (spawned)")
    p.add_argument("--executor", default=None, metavar="dask://HOST:PORT",
                   help="run the work units on a Dask distributed cluster")
    p.add_argument("--dedupe-cost", type=float, default=0.05,
                   help="skip a result an entry of the same topology matches below this cost")
    p.add_argument("--k3", type=float, default=None, metavar="X",
                   help="branch-height matching weight written into a NEW database's mgdb.yaml "
                        "(our extension; default 1.0, measured in docs/matching.md; 0 = the paper)")
    p.add_argument("--wait", metavar="SECONDS", type=float, nargs="?", const=float("inf"),
                   default=0.0, help="wait (without SECONDS: as long as it takes) for a database "
                                     "another writer or reviewer holds; default: refuse at once")
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def _waiting(holder: str) -> None:
    print(f"mgdb generate: waiting: {holder}", file=sys.stderr, flush=True)


def run(args) -> int:
    poses: list[str] = []
    if args.poses:
        lib = load_library()
        if args.poses == "all":
            poses = list(lib)
        else:
            poses = [p.strip() for p in args.poses.split(",") if p.strip()]
            unknown = [p for p in poses if p not in lib]
            if unknown:
                raise CLIError(f"unknown pose(s) {', '.join(unknown)}; see `synth poses`")
    bvh_frames: dict[str, list[int]] = {}
    name_map = None
    if args.name_map and not args.bvh:
        raise CLIError("--name-map only applies to --bvh")
    nm = load_name_map(args.name_map) if args.name_map else None
    for path in args.bvh:
        motion = read_bvh(path)
        if nm is not None:
            apply_name_map(motion, nm)   # unmapped required joints: one clear line, now
            name_map = nm.source
        bvh_frames[path] = parse_frames(args.frames, list(range(len(motion.frames))))
    if (args.variants or args.mix) and not poses:
        raise CLIError(f"{'--variants' if args.variants else '--mix'} needs --poses")
    if not poses and not args.random and not any(bvh_frames.values()):
        raise CLIError("nothing to generate: give --poses, --random N or --bvh FILE")
    units = plan_units(poses=poses, random_n=args.random, seed=args.seed, bvh_frames=bvh_frames,
                       height_scales=args.height_scales, shapes=args.shapes,
                       thickness_scales=args.thickness_scales, pitch=args.pitch,
                       prune=not args.no_prune, variants=args.variants,
                       jitter_deg=args.jitter, mix=args.mix, name_map=name_map)
    check_k3(args.k3, "--k3")
    if args.k3 is not None and (Path(args.db) / "mgdb.yaml").exists():
        have = load_database(args.db).k3
        if have != args.k3:
            raise CLIError(f"{args.db}: existing database has matching.k3 = {have:g}; "
                           f"--k3 only applies to new databases (edit mgdb.yaml to change it)")
    writer = generate(args.db, units, jobs=args.jobs, executor=args.executor,
                      dedupe_cost=args.dedupe_cost, progress=not args.quiet,
                      k3=RECOMMENDED_K3 if args.k3 is None else args.k3,
                      wait=args.wait, on_wait=_waiting)
    s = writer.summary
    print(f"{args.db}: {s['stored']} new, {s['duplicate']} duplicates, {s['failed']} failed, "
          f"{s['skipped (done earlier)']} skipped (done earlier); "
          f"{len(writer.db.graphs)} graphs, {len({m.topology for m in writer.db.graphs.values()})} topologies")
    if s["recovered"]:
        print(f"  journal repaired: {s['recovered']} stored entries it did not list (run killed)")
    for topo, n in sorted(writer.new_by_topology.items()):
        print(f"  new {n:3d}  {topo}")
    for key, reason in writer.failures:
        print(f"  failed {key}: {reason}", file=sys.stderr)
    return 1 if s["failed"] and not s["stored"] and not s["duplicate"] else 0
