"""``volcap carve CAPTURE_DIR --frame F --out VOLUME.npz``: one frame to a voxel volume.

The visual hull of paper section 2.1 (:func:`volcap.hull.carving.carve`), written as
the NPZ of :func:`volcap.volume.save_volume`.
"""

from __future__ import annotations

import argparse
import time

from volcap.cli.tools import CLIError
from volcap.hull.carving import carve
from volcap.io.capture import open_capture
from volcap.volume import save_volume


def _bounds(text: str):
    try:
        vals = [float(v) for v in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected x0,y0,z0,x1,y1,z1 in metres, got {text!r}")
    if len(vals) != 6:
        raise argparse.ArgumentTypeError(f"expected 6 numbers x0,y0,z0,x1,y1,z1, got {len(vals)}")
    return vals[:3], vals[3:]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("capture", metavar="CAPTURE_DIR", help="capture directory (docs/formats.md)")
    parser.add_argument("--frame", type=int, required=True, help="frame number to carve")
    parser.add_argument("--out", required=True, metavar="VOLUME.npz", help="output volume NPZ")
    parser.add_argument("--pitch", type=float, default=0.02, help="voxel edge in metres (default 0.02)")
    parser.add_argument("--source", choices=("auto", "mask", "image"), default="auto",
                        help="silhouettes from mask files, background subtraction of images, "
                             "or masks when present (default)")
    parser.add_argument("--bounds", type=_bounds, default=None, metavar="x0,y0,z0,x1,y1,z1",
                        help="carving box in metres, e.g. --bounds=-1.5,-1.5,0,1.5,1.5,2.1 "
                             "(write '=' when it starts with a minus; default: the rig's "
                             "common field of view)")
    parser.add_argument("--unseen", choices=("carve", "keep"), default="carve",
                        help="voxels a camera does not see: removed (default) or unconstrained")
    parser.add_argument("--crop", action="store_true",
                        help="store only the occupied box (plus 1 voxel) instead of the full grid")


def run(args) -> int:
    if not args.pitch > 0:
        raise CLIError(f"--pitch: expected a positive number of metres, got {args.pitch}")
    cap = open_capture(args.capture)
    if args.frame not in cap.frames:
        raise CLIError(f"{cap.path}: frame {args.frame} is not in the capture "
                       f"(frames {cap.frames[0]}..{cap.frames[-1]})" if cap.frames
                       else f"{cap.path}: the capture has no frames")
    masks = cap.masks(args.frame, source=args.source)
    t0 = time.perf_counter()
    vol = carve(cap.rig, masks, pitch=args.pitch, bounds=args.bounds, unseen=args.unseen,
                crop=args.crop)
    ms = (time.perf_counter() - t0) * 1e3
    if args.crop:
        vol, _ = vol.crop(1)
    save_volume(vol, args.out)
    print(f"{args.out}: {vol.n_voxels} voxels, grid {vol.shape[0]}x{vol.shape[1]}x{vol.shape[2]} "
          f"at {vol.pitch * 100:g} cm ({ms:.0f} ms incl. set-up)")
    return 0
