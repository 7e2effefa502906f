"""``volcap``: marker-free motion capture from calibrated silhouettes."""

from __future__ import annotations

from volcap.cli.tools import dispatch

#: The top-level ``--help`` text (plain: argparse prints it as is).
DESCRIPTION = "volcap: marker-free motion capture from calibrated silhouettes."

COMMANDS = {
    "carve": "carve one frame of a capture directory into a voxel volume (NPZ)",
    "skeleton": "clean up and thin a volume, write its attributed skeleton graph (JSON)",
    "estimate": "estimate body-part labels and joints for frames of a capture",
    "calibrate": "measure the subject's bone lengths and radii from a capture (body.yaml)",
    "eval": "evaluate an estimate against the capture's synthetic ground truth",
    "export": "write an estimated motion as BVH, C3D or glTF (GLB) for other tools",
    "view": "write a self-contained HTML page that plays an estimate in 3-D",
    "kernels": "show or build the ahead-of-time compiled kernels (no numba at start-up)",
}


def main(argv=None) -> int:
    return dispatch("volcap", DESCRIPTION, "volcap.cli", COMMANDS, argv)


if __name__ == "__main__":
    raise SystemExit(main())
