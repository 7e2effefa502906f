"""The main job (``make demo``): render, estimate with the shipped MGDB, evaluate, draw.

1. ``synth``: a handful of library poses covering different topologies plus frames
   of the CMU walk shipped in ``synth/motion``, 8 OSMesa views each, with ground truth;
2. ``volcap estimate`` with the shipped ``mgdb/``: RESULT.json and one figure per frame
   (labelled skeleton in two views and the matched model graph, paper Fig. 9/10);
3. ``volcap eval``: topology, part-label and joint accuracy, stage timings.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

DEMO_POSES = ("t_pose", "a_pose", "walk", "arms_raised", "arm_on_body_l", "hands_clasped",
              "hands_on_head", "legs_together", "knee_raised_l", "full_closed")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m volcap.demo", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default="out/demo", help="output folder (default out/demo)")
    p.add_argument("--bvh-frames", default="0:994:60", help="CMU walk frames START:STOP:STEP")
    p.add_argument("--images", action="store_true",
                   help="render colour images and use hue-aware background subtraction")
    args = p.parse_args(argv)

    from synth.poses import load_library
    from synth.frames import iter_bvh_frames, iter_library_frames, write_capture
    from synth.motion import default_bvh
    from volcap.cameras import studio8
    from volcap.cli import main as volcap_main

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    lib = load_library()
    poses = [n for n in DEMO_POSES if n in lib] or list(lib)[:8]
    rig = studio8()
    print(f"[1/3] rendering {len(poses)} library poses and CMU walk frames {args.bvh_frames}",
          file=sys.stderr)
    write_capture(out / "poses", iter_library_frames(poses), rig=rig, images=args.images)
    write_capture(out / "walk", iter_bvh_frames(default_bvh(), args.bvh_frames), rig=rig,
                  images=args.images)
    src = "image" if args.images else "auto"
    rc = 0
    for name in ("poses", "walk"):
        print(f"[2/3] estimating {name}", file=sys.stderr)
        rc |= volcap_main(["estimate", str(out / name), "--out", str(out / f"{name}_result.json"),
                           "--figures", str(out / f"{name}_figures"), "--source", src])
        print(f"[3/3] evaluating {name}", file=sys.stderr)
        rc |= volcap_main(["eval", str(out / name), str(out / f"{name}_result.json"),
                           "--out", str(out / f"{name}_metrics.json")])
    print(f"\ndemo output: {out.resolve()}\n  results: poses_result.json, walk_result.json\n"
          f"  metrics: poses_metrics.json, walk_metrics.json\n"
          f"  figures: poses_figures/, walk_figures/", file=sys.stderr)
    return rc


if __name__ == "__main__":
    raise SystemExit(main())
