"""C3D export of the estimated joint centres, for biomechanics tools.

One C3D point per joint (paper section 2.4 joints, or a body fit's), labelled with
its name, in millimetres (the C3D convention) and world axes (+Z up, the usual
laboratory frame; ``POINT:X_SCREEN``/``Y_SCREEN`` say so). A row without an
estimate of a joint is an invalid point (residual -1, coordinates 0), as motion
capture systems write occlusions: C3D readers do their own gap filling. Written
with the ``c3d`` package (pure Python, docs/dependencies.md).
"""

from __future__ import annotations

import io
import warnings
from pathlib import Path

import c3d as _c3d
import numpy as np

from volcap.export.motion import JointMotion
from volcap.io.atomic import atomic_write_bytes

__all__ = ["write_c3d", "MM_PER_M"]

MM_PER_M = 1000.0


def write_c3d(motion: JointMotion, path) -> Path:
    """Write the joint centres of ``motion`` as a C3D file (atomic write).

    Parameters
    ----------
    motion : JointMotion
        From :func:`volcap.export.motion.load_result_motion`.
    path : str or Path

    Returns
    -------
    Path
        ``path``. Frame ``k`` of the file (first frame 1) is row ``k - 1`` of the
        motion; the rate is :attr:`JointMotion.fps`.

    References
    ----------
    Paper section 2.4 (the joints); docs/formats.md, *Exports*.
    """
    writer = _c3d.Writer(point_rate=float(motion.fps), analog_rate=0.0, point_scale=-1.0,
                         point_units="mm  ")
    labels = list(motion.names)   # A/B limbs as _l/_r; the descriptions say so
    writer.set_point_labels(labels)
    writer.point_group.add_str("DESCRIPTIONS", "Point descriptions",
                               *_pack([_describe(n, motion.sides_known) for n in motion.names]))
    writer.set_screen_axis("+X", "+Z")
    writer.set_start_frame(1)
    ok = motion.present()
    frames = []
    for r in range(motion.n_frames):
        pts = np.zeros((len(labels), 5), np.float32)
        pts[:, :3] = np.where(ok[r, :, None], motion.positions[r] * MM_PER_M, 0.0)
        pts[~ok[r], 3] = -1.0
        frames.append((pts, np.zeros((0, 0), np.float32)))
    writer.add_frames(frames)
    buf = io.BytesIO()
    with warnings.catch_warnings():   # "no analog data": there is none, by design
        warnings.simplefilter("ignore", UserWarning)
        writer.write(buf)
    atomic_write_bytes(path, buf.getvalue())
    return Path(path)


def _describe(name: str, sides_known: bool) -> str:
    if not sides_known and name[-2:] in ("_l", "_r"):
        return f"estimated joint centre, limb {'A' if name[-2:] == '_l' else 'B'} (side unknown, named as a guess)"
    return "estimated joint centre"


def _pack(strings: list[str]) -> tuple[str, int, int]:
    width = max(len(s) for s in strings)
    return "".join(s.ljust(width) for s in strings), width, len(strings)
