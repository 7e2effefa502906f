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
import statistics
import sys
import time
from pathlib import Path

# Run as a script (python scripts/bench_synth.py), not installed: the repository root
# goes first on sys.path so that volcap and synth import from this checkout.
REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))

from bench_floors import FLOORS


FLOOR_FULL_FRAME_MS = FLOORS["synth_frame_ms"]


def _medians_ms(fn, repeats: int) -> tuple[float, float]:
    """Median wall and CPU time (``process_time``: every thread of the process) of ``fn()``.

    CPU time is the steadier figure on a shared machine, and with llvmpipe's and
    embree's threads on two cores it is what one core would take.
    """
    wall, cpu = [], []
    for _ in range(max(1, repeats)):
        c0, t0 = time.process_time(), time.perf_counter()
        fn()
        wall.append((time.perf_counter() - t0) * 1e3)
        cpu.append((time.process_time() - c0) * 1e3)
    return float(statistics.median(wall)), float(statistics.median(cpu))


def bench_synth(repeats: int = 5, *, pose: str = "t_pose", images: bool = True) -> dict:
    """Median timings (ms) of the stages of one synthetic frame.

    Returns
    -------
    dict
        ``skinning_ms``, ``masks_8_views_ms``, ``colour_8_views_ms`` (when
        ``images``), ``voxelize_ms``, ``full_frame_ms`` (wall) and the same with
        ``_cpu_ms`` (CPU time), plus ``platform``, ``image_size``, ``gt_voxels`` and
        ``floor_full_frame_ms``.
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

    def timed(key, fn):
        out[f"{key}_ms"], out[f"{key}_cpu_ms"] = _medians_ms(fn, repeats)

    timed("skinning", lambda: pose_body(body, rotations))
    with Renderer(rig, images=images) as renderer:
        renderer.masks(posed.vertices, posed.faces)  # warm-up: context, shaders
        # a fresh copy each time so the mesh upload is counted, as in a real frame
        timed("masks_8_views", lambda: renderer.masks(posed.vertices.copy(), posed.faces))
        if images:
            renderer.images(posed.vertices, posed.faces)
            timed("colour_8_views", lambda: renderer.images(posed.vertices.copy(), posed.faces))
        voxelize(posed.vertices, posed.faces, posed.vertex_part)
        timed("voxelize", lambda: voxelize(posed.vertices, posed.faces, posed.vertex_part, pitch=0.02))
        vol, _ = voxelize(posed.vertices, posed.faces, posed.vertex_part)
        out["gt_voxels"] = vol.n_voxels
        timed("full_frame", lambda: render_frame(renderer, body, rotations))
    out["floor_full_frame_ms"] = FLOOR_FULL_FRAME_MS
    out["meets_floor"] = out["full_frame_ms"] <= FLOOR_FULL_FRAME_MS
    return out


if __name__ == "__main__":
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    print(json.dumps(bench_synth(n), indent=2))
