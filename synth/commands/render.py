"""``synth render``: render poses, random poses or BVH frames into a capture directory."""

from __future__ import annotations

import argparse
from pathlib import Path

from synth import frames as fr
from synth.body import load_body
from synth.mask_noise import DEFAULT_LEVEL, noise_for_level
from synth.poses import load_library
from volcap.cli.tools import CLIError
from volcap.hull.cameras import load_rig, studio8


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("out_dir", metavar="OUT_DIR",
                        help="capture directory to write; an existing capture gets the new "
                             "frames appended after its last frame (same rig only)")
    src = parser.add_mutually_exclusive_group(required=True)
    src.add_argument("--pose", metavar="NAME[,NAME...]",
                     help="library pose names, comma-separated, or 'all' (see `synth poses`)")
    src.add_argument("--bvh", metavar="FILE", help="BVH motion retargeted onto the body")
    src.add_argument("--random", metavar="N", type=int, help="N random poses within joint limits")
    parser.add_argument("--frames", metavar="START:STOP:STEP",
                        help="BVH frames to render (Python slice semantics; default all)")
    parser.add_argument("--seed", type=int, default=0, help="random seed for --random (default 0)")
    parser.add_argument("--rig", default="studio8", metavar="studio8|RIG.yaml",
                        help="camera rig: the studio8 preset or a rig YAML file (default studio8)")
    parser.add_argument("--images", action="store_true",
                        help="also write colour images and per-camera background plates")
    parser.add_argument("--height-scale", type=float, default=1.0, metavar="X",
                        help="global body height scale (default 1.0)")
    parser.add_argument("--thickness-scale", type=float, default=1.0, metavar="X",
                        help="limb thickness scale (default 1.0)")
    parser.add_argument("--pitch", type=float, default=0.02, metavar="M",
                        help="ground-truth voxel edge in metres (default 0.02)")
    parser.add_argument("--platform", choices=("osmesa", "egl"), default=None,
                        help="PyOpenGL platform (default: $PYOPENGL_PLATFORM or osmesa)")
    parser.add_argument("--overwrite", action="store_true",
                        help="replace an existing capture in OUT_DIR instead of appending to it")
    parser.add_argument("--mask-noise", type=float, nargs="?", const=DEFAULT_LEVEL, default=0.0,
                        metavar="LEVEL",
                        help="segmentation noise on the written masks: boundary jitter, speckle, "
                             f"holes, a shadow under the feet (0 = clean, the default; without "
                             f"a value {DEFAULT_LEVEL:g}; docs/synth-rendering.md)")
    parser.add_argument("--noise-seed", type=int, default=0, metavar="S",
                        help="seed of the mask noise (default 0)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--name-map", metavar="FILE|NAME", default=None,
                        help="with --bvh: YAML map BVH joint -> rig joint for other skeletons "
                             "(shipped: cmu_mb, cmu_3dsmax, mixamo; default: detect the CMU namings)")
    parser.add_argument("--no-recentre", action="store_true",
                        help="with --bvh: keep the BVH's own horizontal position (default: the "
                             "clip is shifted once so its root trajectory is centred in the studio)")


def load_rig_arg(spec: str):
    """``studio8`` (1024x768) or a rig YAML path."""

    if spec == "studio8":
        return studio8()
    path = Path(spec)
    if not path.exists():
        raise CLIError(f"--rig: {spec}: no such preset or file (presets: studio8)")
    return load_rig(path)


def run(args) -> int:
    out = Path(args.out_dir)
    if out.exists() and not out.is_dir():
        raise CLIError(f"{out}: OUT_DIR exists and is a file, not a capture directory")
    if args.frames is not None and args.bvh is None:
        raise CLIError("--frames only applies to --bvh")
    if (args.name_map is not None or args.no_recentre) and args.bvh is None:
        raise CLIError("--name-map and --no-recentre only apply to --bvh")
    for name in ("height_scale", "thickness_scale", "pitch"):
        value = getattr(args, name)
        if not value > 0:
            raise CLIError(f"--{name.replace('_', '-')}: expected a positive number, got {value}")
    if args.random is not None and args.random < 1:
        raise CLIError(f"--random: expected a positive number of frames, got {args.random}")
    try:
        noise = noise_for_level(args.mask_noise)
    except ValueError as exc:
        raise CLIError(str(exc)) from None
    rig = load_rig_arg(args.rig)
    if args.pose is not None:
        library = load_library()
        names = fr.resolve_pose_names(args.pose, library)
        items, total = list(fr.iter_library_frames(names, library=library)), len(names)
    elif args.bvh is not None:
        if not Path(args.bvh).is_file():
            raise CLIError(f"--bvh: {args.bvh}: no such file")
        body = load_body(args.height_scale, args.thickness_scale)
        items = list(fr.iter_bvh_frames(args.bvh, args.frames, body=body,
                                        center=not args.no_recentre, name_map=args.name_map))
        total = len(items)
    else:
        items, total = fr.iter_random_frames(args.random, args.seed), args.random
    summary = fr.write_capture(args.out_dir, items, rig=rig, images=args.images,
                               height_scale=args.height_scale, thickness_scale=args.thickness_scale,
                               pitch=args.pitch, progress=not args.no_progress,
                               platform=args.platform, total=total, overwrite=args.overwrite,
                               rig_source=f"--rig {args.rig}", mask_noise=noise,
                               noise_seed=args.noise_seed)
    done = summary["frames"]
    where = f" (frames {done[0]}..{done[-1]})" if done else ""
    print(f"wrote {len(done)} frame(s) x {len(rig)} camera(s) to {args.out_dir}{where}")
    return 0
