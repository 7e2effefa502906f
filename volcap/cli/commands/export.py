"""``volcap export RESULT.json --bvh|--c3d|--glb OUT``: the estimated motion for other tools.

BVH (animation tools: Blender, MotionBuilder) with the body fit's own rotations when the
result has them (``--joints body``, :mod:`volcap.export.body_motion`), else rotations
solved on the estimated joints of paper section 2.4 (:mod:`volcap.export.ik`); the
side file says which. C3D (biomechanics)
of the joint centres, GLB (glTF viewers) of the animated skeleton and, with
``--hull --capture DIR``, the labelled hull per frame. Interpolated frames are listed
in ``OUT.bvh.gaps.txt``. Exit codes: 0 written; 2 bad usage or input.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from volcap.cli.tools import CLIError
from volcap.export.body_motion import body_dims, skeleton_motion
from volcap.export.bvh import AXES, NAMINGS, UNITS, write_bvh
from volcap.export.c3d import write_c3d
from volcap.export.gltf import write_glb
from volcap.export.hull import HullCarver
from volcap.export.motion import load_result_motion
from volcap.io.capture import open_capture


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("result", metavar="RESULT.json", help="output of `volcap estimate`")
    p.add_argument("--bvh", metavar="OUT.bvh", help="write a BVH file (and OUT.bvh.gaps.txt)")
    p.add_argument("--c3d", metavar="OUT.c3d", help="write the joint centres as a C3D file (mm)")
    p.add_argument("--glb", metavar="OUT.glb", help="write the animated skeleton as glTF binary")
    p.add_argument("--naming", choices=tuple(NAMINGS), default="ours",
                   help="BVH joint names: ours (default), or a CMU release's for retargeting tools")
    p.add_argument("--fps", type=float, default=None,
                   help="capture frame rate in Hz (default: the capture's capture.yaml, else 30)")
    p.add_argument("--units", choices=tuple(UNITS), default="m", help="BVH length unit (default m)")
    p.add_argument("--up", choices=tuple(AXES), default="y",
                   help="BVH up axis: y (default, the BVH convention) or z (the capture's world)")
    p.add_argument("--hull", action="store_true",
                   help="GLB: add each frame's hull as points coloured by label (needs --capture)")
    p.add_argument("--capture", metavar="DIR", help="capture directory (for --hull)")
    p.add_argument("--rotations", choices=("auto", "body", "ik"), default="auto",
                   help="BVH/GLB rotations: the body fit's own (body), IK on the joint positions "
                        "(ik), or body when the result has a fit (auto, default)")


def run(args) -> int:
    if not (args.bvh or args.c3d or args.glb):
        raise CLIError("nothing to write: give --bvh, --c3d and/or --glb")
    if args.fps is not None and not args.fps > 0:
        raise CLIError(f"--fps: expected a positive number of frames per second, got {args.fps}")
    if args.hull and not (args.glb and args.capture):
        raise CLIError("--hull needs --glb and --capture DIR")
    result = Path(args.result)
    if not result.is_file():
        raise CLIError(f"{result}: no such RESULT.json file")
    for out in (args.bvh, args.c3d, args.glb):
        if out and Path(out).is_dir():
            raise CLIError(f"{out}: is a directory, expected an output file")
    motion = load_result_motion(result, fps=args.fps, warn=lambda m: print(f"warning: {m}"))
    needs_rotations = args.bvh or args.glb
    doc = json.loads(result.read_text(encoding="utf-8"))
    sm = skeleton_motion(doc, motion, args.rotations) if needs_rotations else None
    if args.bvh:
        side = write_bvh(sm, args.bvh, naming=args.naming, units=args.units, up=args.up)
        gaps = sm.gaps()
        print(f"wrote {args.bvh}: {len(sm.skeleton.joints)} joints, {motion.n_frames} frames at "
              f"{motion.fps:g} fps, {sm.method} rotations, {len(gaps)} interpolated (listed in {side})")
    if args.c3d:
        write_c3d(motion, args.c3d)
        print(f"wrote {args.c3d}: {len(motion.names)} points, {motion.n_frames} frames at "
              f"{motion.fps:g} Hz, mm")
    if args.glb:
        hull = _hull(doc, args.capture, motion) if args.hull else None
        dims = body_dims(doc, str(result)) if isinstance(doc.get("body"), dict) else None
        write_glb(sm, args.glb, hull=hull, dims=dims)
        print(f"wrote {args.glb}: skinned body on {len(sm.skeleton.joints)} joints, "
              f"{motion.n_frames} samples, {sm.method} rotations"
              + (f", hull points on {sum(h is not None for h in hull)} frames" if hull else ""))
    return 0


def _hull(doc: dict, capture_dir: str, motion):
    carver = HullCarver(open_capture(capture_dir), doc.get("config") or {})
    records = {rec["frame"]: rec for rec in doc["frames"]}
    out = []
    for k, fr in enumerate(motion.frames):
        rec = records.get(int(fr))
        if rec is None or rec.get("error"):
            out.append(None)
            continue
        pts, cols, _ = carver.points(int(fr), rec)
        out.append((pts, cols))
        print(f"\rhull {k + 1}/{motion.n_frames}", end="", flush=True)
    print()
    return out
