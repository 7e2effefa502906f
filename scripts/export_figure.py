"""Draw docs/figures/export_body.png: the skinned body a GLB export carries, on a real fit.

Run as ``python scripts/export_figure.py [WORKDIR]``: renders three frames of the CMU
training clip 01_01 (synth, ``studio8``), estimates them with ``volcap estimate
--joints body``, exports ``--glb``, and draws per frame the body mesh of the export
(:mod:`volcap.export.body_mesh`) posed by the export's rotations, as linear blend
skinning with rigid weights does in Blender or three.js, with the fit's joints as dots.
A minute or two on one core.
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

# Run as a script, not installed: the checkout's packages first on sys.path.
REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

from synth.bvh import default_bvh  # noqa: E402
from synth.frames import iter_bvh_frames, write_capture  # noqa: E402
from volcap.cli import main as volcap  # noqa: E402
from volcap.export.body_mesh import body_mesh, rest_positions  # noqa: E402
from volcap.export.body_motion import body_dims, skeleton_motion  # noqa: E402
from volcap.export.motion import load_result_motion  # noqa: E402
from volcap.hull.cameras import studio8  # noqa: E402

OUT = REPO_ROOT / "docs" / "figures" / "export_body.png"
CLIP, FRAMES = "01_01.bvh", "0:120:40"


def posed_mesh(sm, dims, row: int):
    """Vertices of the export's body mesh in row ``row`` (world metres), and the mesh."""
    sk = sm.skeleton
    mesh = body_mesh(sk, dims)
    rest = rest_positions(sk)
    world = np.zeros((sk.n_joints, 3, 3))
    pos = np.zeros((sk.n_joints, 3))
    for j, p in enumerate(sk.parents):
        if p < 0:
            world[j], pos[j] = sm.rotations[row, j], sm.root_positions[row]
        else:
            world[j] = world[p] @ sm.rotations[row, j]
            pos[j] = pos[p] + world[p] @ sk.offsets[j]
    k = mesh.joint
    verts = np.einsum("nij,nj->ni", world[k], mesh.vertices - rest[k]) + pos[k]
    return verts, mesh


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    work = Path(argv[0]) if argv else Path(tempfile.mkdtemp(prefix="export_fig_"))
    cap, result = work / "cap", work / "RESULT.json"
    if not result.is_file():
        clip = default_bvh().parent / "cmu" / "train" / CLIP
        write_capture(cap, list(iter_bvh_frames(clip, FRAMES)), rig=studio8(), overwrite=True)
        if volcap(["estimate", str(cap), "--joints", "body", "--out", str(result), "--quiet"]) != 0:
            return 1
    doc = json.loads(result.read_text(encoding="utf-8"))
    motion = load_result_motion(result, fps=120.0, warn=lambda m: None)
    sm = skeleton_motion(doc, motion)
    dims = body_dims(doc, str(result))
    fig = plt.figure(figsize=(2.8 * motion.n_frames, 3.6))
    for r in range(motion.n_frames):
        ax = fig.add_subplot(1, motion.n_frames, r + 1, projection="3d")
        verts, mesh = posed_mesh(sm, dims, r)
        colors = mesh.colors[mesh.faces[:, 0]] / 255.0
        ax.add_collection3d(Poly3DCollection(verts[mesh.faces], facecolors=colors, edgecolors="none",
                                             alpha=0.85))
        joints = motion.positions[r]
        ax.scatter(*joints.T, c="#ffd600", s=10, depthshade=False)
        c = np.nanmean(joints, axis=0)
        for axis, set_lim in enumerate((ax.set_xlim, ax.set_ylim, ax.set_zlim)):
            set_lim(c[axis] - 0.55, c[axis] + 0.55)
        ax.view_init(elev=10, azim=-70)
        ax.set_box_aspect((1, 1, 1))
        ax.set_axis_off()
        ax.set_title(f"frame {int(motion.frames[r])}: {sm.method} rotations", fontsize=9)
    fig.suptitle(f"GLB export of `volcap estimate --joints body` ({CLIP} frames {FRAMES}): "
                 "skinned body, fitted joints (yellow)", fontsize=9)
    fig.tight_layout()
    OUT.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(OUT, dpi=110)
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
