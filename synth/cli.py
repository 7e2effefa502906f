"""``synth``: posed CAD humans rendered into synthetic 8-camera captures with ground truth."""

from __future__ import annotations

from volcap.cli.tools import dispatch

#: The top-level ``--help`` text (plain: argparse prints it as is).
DESCRIPTION = "synth: posed CAD humans rendered into synthetic 8-camera captures with ground truth."

COMMANDS = {
    "render": "render poses, random poses or BVH frames into a capture directory",
    "poses": "list the pose library with each pose's topology class",
    "preview": "render the 8 views of one pose side by side into a PNG montage",
}


def main(argv=None) -> int:
    return dispatch("synth", DESCRIPTION, "synth", COMMANDS, argv)


if __name__ == "__main__":
    raise SystemExit(main())
