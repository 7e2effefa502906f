"""The main job (``make demo``): render, estimate with the shipped MGDB, evaluate, draw.

Run as ``python scripts/demo.py [--out DIR]``:

1. ``synth``: a handful of library poses covering different topologies plus every
   60th frame of the CMU walk shipped in ``synth/motion``, 8 OSMesa views each, with
   ground truth;
2. ``volcap estimate`` with the shipped ``mgdb/``: RESULT.json and one figure per
   frame (labelled skeleton in two views and the matched model graph, paper Fig. 9/10);
3. ``volcap eval``: topology, part-label and joint accuracy, stage timings, written
   as JSON per set and summarised in ``summary.md``.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

# Run as a script (python scripts/demo.py), not installed: the repository root
# goes first on sys.path so that volcap and synth import from this checkout.
REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))

DEMO_POSES = ("t_pose", "walk_l", "arms_raised", "squat", "arm_on_body_l", "arms_on_body",
              "hands_clasped", "hands_on_hips", "hands_on_head", "legs_together",
              "head_on_shoulder_l", "full")


def run_set(out: Path, name: str, items, *, rig, mgdb=None, images=False, figures=True,
            height_scale=1.0, thickness_scale=1.0, quiet=False, mask_noise=None,
            joints: str | None = None) -> dict:
    """Render ``items`` into ``out/name``, estimate, evaluate; returns the metrics summary.

    ``mask_noise`` (:class:`synth.mask_noise.MaskNoise`, seed 0) is added to the masks
    written; ``joints`` is ``volcap estimate --joints`` (default: its default).
    """
    from synth.frames import write_capture
    from volcap.cli import main as volcap_main

    cap = out / name
    if not (cap / "capture.yaml").exists():
        write_capture(cap, list(items), rig=rig, images=images, height_scale=height_scale,
                      thickness_scale=thickness_scale, progress=not quiet, mask_noise=mask_noise)
    result = out / f"{name}_result.json"
    args = ["estimate", str(cap), "--out", str(result), "--source", "image" if images else "auto"]
    if mgdb:
        args += ["--mgdb", str(mgdb)]
    if figures:
        args += ["--figures", str(out / f"{name}_figures")]
    if quiet:
        args.append("--quiet")
    if joints:
        args += ["--joints", joints]
    # exit 1 = some frames failed (out of view, empty hull): they are scored as failures
    if volcap_main(args) == 2:
        raise RuntimeError(f"volcap estimate refused {cap}")
    metrics = out / f"{name}_metrics.json"
    if volcap_main(["eval", str(cap), str(result), "--out", str(metrics)]) == 2:
        raise RuntimeError(f"volcap eval refused {result}")
    return json.loads(metrics.read_text())


def summary_markdown(sets: dict[str, dict]) -> str:
    rows = [("topology correct", "topology_rate", "{:.1%}"),
            ("part-label accuracy", "label_accuracy", "{:.1%}"),
            ("MPJPE (mm)", "mpjpe_mm", "{:.1f}"),
            ("extremity error, mean (mm)", "extremity_mean_mm", "{:.1f}"),
            ("extremity error, median (mm)", "extremity_median_mm", "{:.1f}"),
            ("all extremities within 10 cm", "extremities_within_10cm", "{:.1%}"),
            ("frames per second (compute)", "fps_median", "{:.1f}")]
    head = "| metric | " + " | ".join(sets) + " |"
    lines = [head, "|---" * (len(sets) + 1) + "|"]
    for label, key, fmt in rows:
        vals = []
        for m in sets.values():
            v = m.get("summary", {}).get(key)
            vals.append("n/a" if v is None else fmt.format(v))
        lines.append(f"| {label} | " + " | ".join(vals) + " |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python scripts/demo.py", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default="out/demo", help="output folder (default out/demo)")
    p.add_argument("--bvh-frames", default="0:994:60", help="CMU walk frames START:STOP:STEP")
    p.add_argument("--mgdb", default=None, help="database (default: the shipped mgdb/)")
    p.add_argument("--images", action="store_true",
                   help="render colour images and use hue-aware background subtraction")
    args = p.parse_args(argv)

    from synth.bvh import default_bvh
    from synth.frames import iter_bvh_frames, iter_library_frames
    from synth.poses import load_library
    from volcap.hull.cameras import studio8
    from volcap.io.atomic import atomic_write_text

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    lib = load_library()
    poses = [n for n in DEMO_POSES if n in lib]
    rig = studio8()
    print(f"[demo] {len(poses)} library poses and CMU walk frames {args.bvh_frames}", file=sys.stderr)
    sets = {
        "poses": run_set(out, "poses", iter_library_frames(poses), rig=rig, mgdb=args.mgdb,
                         images=args.images),
        "walk": run_set(out, "walk", iter_bvh_frames(default_bvh(), args.bvh_frames), rig=rig,
                        mgdb=args.mgdb, images=args.images),
    }
    text = ("# Demo results\n\nLibrary poses and CMU 131_01 walk frames, rendered by `synth`, "
            "estimated with the shipped MGDB; see docs/accuracy.md for the held-out evaluation.\n\n"
            + summary_markdown(sets)
            + "\nFrames per second here are medians over a dozen frames from a cold start "
              "(the first frame compiles kernels and builds the database index); `make bench` "
              "(docs/performance.md) measures them after warm-up, with repeats.\n")
    atomic_write_text(out / "summary.md", text)
    print("\n" + text, file=sys.stderr)
    print(f"demo output: {out.resolve()}\n"
          f"  captures:  poses/ walk/ (rig.yaml, masks, ground truth)\n"
          f"  results:   poses_result.json walk_result.json\n"
          f"  metrics:   poses_metrics.json walk_metrics.json summary.md\n"
          f"  figures:   poses_figures/ walk_figures/", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
