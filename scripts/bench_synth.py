"""Benchmark of synthetic frame generation (synth, issue 3 "Tests and speed").

Medians (milliseconds) of: skinning one pose, 8 depth-only views at 1024x768
(silhouettes), 8 colour views, solid voxelisation at 2 cm, and one full
synthetic frame (pose + 8 masks + ground-truth voxels with parts + joints), on
the default ``studio8`` rig through OSMesa (or ``PYOPENGL_PLATFORM=egl``).
Floor (``bench_floors``): a full frame within ``synth_frame_ms`` on one core.

Run as a script: ``python scripts/bench_synth.py [repeats]``; pin to one core
with ``taskset -c 0`` for the floor.
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

# Run as a script (python scripts/bench_synth.py), not installed: the repository root
# goes first on sys.path so that volcap and synth import from this checkout.
REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))

from bench_floors import FLOORS
from bench_timing import median_ms


FLOOR_FULL_FRAME_MS = FLOORS["synth_frame_ms"]


def bench_synth(repeats: int = 5, *, pose: str = "t_pose", images: bool = True) -> dict:
    """Median timings (ms) of the stages of one synthetic frame.

    Returns
    -------
    dict
        ``skinning_ms``, ``masks_8_views_ms``, ``colour_8_views_ms`` (when
        ``images``), ``voxelize_ms``, ``full_frame_ms``, plus ``platform``,
        ``image_size``, ``gt_voxels`` and ``floor_full_frame_ms``.
    """
    from synth.body import load_body
    from synth.frames import render_frame
    from synth.groundtruth import voxelize
    from synth.poses import load_library
    from synth.render import Renderer
    from synth.skinning import pose_body
    from volcap.hull.cameras import studio8

    rig = studio8()
    body = load_body()
    rotations = load_library()[pose].rotations
    out = {"platform": os.environ.get("PYOPENGL_PLATFORM"), "repeats": repeats,
           "image_size": [rig[0].width, rig[0].height], "pose": pose}
    posed = pose_body(body, rotations)
    out["skinning_ms"] = median_ms(lambda: pose_body(body, rotations), repeats, warmup=False)
    with Renderer(rig, images=images) as renderer:
        renderer.masks(posed.vertices, posed.faces)  # warm-up: context, shaders
        # a fresh copy each time so the mesh upload is counted, as in a real frame
        out["masks_8_views_ms"] = median_ms(
            lambda: renderer.masks(posed.vertices.copy(), posed.faces), repeats, warmup=False)
        if images:
            renderer.images(posed.vertices, posed.faces)
            out["colour_8_views_ms"] = median_ms(
                lambda: renderer.images(posed.vertices.copy(), posed.faces), repeats,
                warmup=False)
        voxelize(posed.vertices, posed.faces, posed.vertex_part)
        out["voxelize_ms"] = median_ms(
            lambda: voxelize(posed.vertices, posed.faces, posed.vertex_part, pitch=0.02), repeats,
            warmup=False)
        vol, _ = voxelize(posed.vertices, posed.faces, posed.vertex_part)
        out["gt_voxels"] = vol.n_voxels
        out["full_frame_ms"] = median_ms(lambda: render_frame(renderer, body, rotations), repeats, warmup=False)
    out["floor_full_frame_ms"] = FLOOR_FULL_FRAME_MS
    out["meets_floor"] = out["full_frame_ms"] <= FLOOR_FULL_FRAME_MS
    return out


if __name__ == "__main__":
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    print(json.dumps(bench_synth(n), indent=2))
