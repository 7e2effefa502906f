"""``synth preview``: the views of one pose side by side in a labelled PNG."""

from __future__ import annotations

import argparse
import io

from PIL import Image

from synth.body import load_body
from synth.frames import resolve_pose_names
from synth.montage import montage
from synth.poses import load_library
from synth.render import Renderer
from synth.skinning import pose_body
from volcap.cli.tools import CLIError
from volcap.io.atomic import atomic_write_bytes

from .render import load_rig_arg


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("pose", metavar="POSE", help="library pose name (see `synth poses`)")
    parser.add_argument("--out", required=True, metavar="PNG", help="montage file to write")
    parser.add_argument("--images", action="store_true",
                        help="colour views (default: silhouette masks)")
    parser.add_argument("--rig", default="studio8", metavar="studio8|RIG.yaml",
                        help="camera rig (default studio8)")
    parser.add_argument("--height-scale", type=float, default=1.0, metavar="X")
    parser.add_argument("--thickness-scale", type=float, default=1.0, metavar="X")
    parser.add_argument("--platform", choices=("osmesa", "egl"), default=None)


def run(args) -> int:




    if not str(args.out).lower().endswith(".png"):
        raise CLIError(f"--out: {args.out}: expected a .png file name")
    library = load_library()
    (name,) = resolve_pose_names([args.pose], library)
    pose = library[name]
    rig = load_rig_arg(args.rig)
    body = load_body(args.height_scale, args.thickness_scale)
    posed = pose_body(body, pose.rotations)
    with Renderer(rig, images=args.images, platform=args.platform) as renderer:
        views = (renderer.images(posed.vertices, posed.faces) if args.images
                 else renderer.masks(posed.vertices, posed.faces))
    title = f"{name}  [{pose.topology or '-'}]  {pose.description}"
    img = montage(views, [c.name for c in rig], title=title)
    buf = io.BytesIO()
    Image.fromarray(img).save(buf, format="PNG")
    atomic_write_bytes(args.out, buf.getvalue())
    print(f"wrote {args.out} ({img.shape[1]}x{img.shape[0]}, {len(views)} views)")
    return 0
