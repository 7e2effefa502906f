"""Estimated joint positions of a RESULT.json as one array over a uniform frame grid.

Every exporter (BVH, C3D, glTF, the viewer) reads the estimate through
:func:`load_result_motion`: joint names with their sides, positions per frame
(NaN where a frame failed or a joint is missing), the frame rate and which
frames are gaps. The joints are those of paper section 2.4 (Table 1 polylines,
``_a``/``_b`` limb instances) or of a side-aware body fit (``_l``/``_r``).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from functools import reduce
from pathlib import Path

import numpy as np

from volcap.errors import VolcapError
from volcap.io.yamlio import read_yaml_mapping

__all__ = ["ExportError", "JointMotion", "load_result_motion", "motion_from_positions",
           "DEFAULT_FPS"]

#: Frame rate used when neither ``--fps`` nor the capture's ``capture.yaml`` gives one (Hz).
DEFAULT_FPS = 30.0


class ExportError(VolcapError):
    """A RESULT.json (or an export option) that cannot be exported; the message names the file."""


@dataclass(frozen=True, eq=False)
class JointMotion:
    """Joint positions over a uniform frame grid.

    Attributes
    ----------
    names : tuple of str
        Joint names with ``_l``/``_r`` sides (``_a`` read as left, ``_b`` as right
        when ``sides_known`` is False).
    positions : (f, j, 3) float64
        World metres (+Z up, docs/formats.md); NaN where a joint is not estimated.
    frames : (f,) int
        Capture frame number of every grid row (uniform step).
    fps : float
        Rows per second of the grid (capture rate / frame step).
    sides_known : bool
        False when the estimate named limbs A/B (no left/right decided).
    errors : dict int -> str
        Frame number -> why it has no estimate (a failed frame, or absent from the
        result between estimated frames).
    models : tuple of str or None
        Matched model graph id per row (None for gaps).
    costs : (f,) float64
        Edit cost per row (NaN for gaps).
    source : str
        The RESULT.json path.
    """

    names: tuple
    positions: np.ndarray
    frames: np.ndarray
    fps: float
    sides_known: bool = True
    errors: dict | None = None
    models: tuple = ()
    costs: np.ndarray | None = None
    source: str = ""

    @property
    def n_frames(self) -> int:
        return int(self.positions.shape[0])

    def index(self, name: str) -> int:
        return self.names.index(name)

    def present(self) -> np.ndarray:
        """(f, j) bool: the joint has a position in that row."""
        return np.isfinite(self.positions).all(axis=2)


_SIDE_OF = {"_a": "_l", "_b": "_r", "_l": "_l", "_r": "_r"}


def _side_name(name: str) -> tuple[str, str | None]:
    """Canonical name and the suffix it had (``_a``/``_b``/``_l``/``_r``) or None."""
    suffix = name[-2:]
    if suffix in _SIDE_OF and len(name) > 2:
        return name[:-2] + _SIDE_OF[suffix], suffix
    return name, None


def _capture_fps(doc: dict, where: Path) -> float | None:
    cap = doc.get("capture")
    if not isinstance(cap, str):
        return None
    path = Path(cap)
    if not path.is_absolute():
        path = where.parent / path
    try:
        fps = read_yaml_mapping(path / "capture.yaml").get("fps")
    except (OSError, ValueError):
        return None
    return float(fps) if isinstance(fps, (int, float)) and fps > 0 else None


def load_result_motion(path, *, fps: float | None = None, warn=print) -> JointMotion:
    """Read a RESULT.json into a :class:`JointMotion`.

    Parameters
    ----------
    path : str or Path
        Output of ``volcap estimate`` (docs/formats.md).
    fps : float, optional
        Capture frame rate (Hz); default the capture's ``capture.yaml`` ``fps``,
        else :data:`DEFAULT_FPS` with a warning.
    warn : callable
        Receives one line per warning (sides unknown, assumed frame rate).

    Returns
    -------
    JointMotion
        Rows from the first to the last frame of the result, at the greatest
        common step of its frame numbers; rows the result lacks are gaps.

    Raises
    ------
    ExportError
        Not JSON, no ``frames`` list, a joint that is not three finite numbers, no
        frame with joints.
    """
    path = Path(path)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ExportError(f"{path}: cannot read RESULT.json: {exc}") from None
    if not isinstance(doc, dict) or not isinstance(doc.get("frames"), list):
        raise ExportError(f"{path}: not a RESULT.json (no 'frames' list)")
    records, suffixes, names = {}, set(), []
    for i, rec in enumerate(doc["frames"]):
        if not isinstance(rec, dict) or not isinstance(rec.get("frame"), int):
            raise ExportError(f"{path}: frames[{i}]: no integer 'frame'")
        # a failed frame may keep joints of a stage before the failure (a body-mode frame
        # whose fit failed keeps the polyline joints): not the estimate, so not read
        joints = {} if rec.get("error") else rec.get("joints") or {}
        if not isinstance(joints, dict):
            raise ExportError(f"{path}: frames[{i}].joints: not a mapping")
        pos = {}
        for name, xyz in joints.items():
            arr = np.asarray(xyz, dtype=float) if isinstance(xyz, list) else np.zeros(0)
            if arr.shape != (3,) or not np.isfinite(arr).all():
                raise ExportError(f"{path}: frames[{i}].joints.{name}: expected [x, y, z] metres")
            canon, suffix = _side_name(name)
            suffixes.add(suffix)
            pos[canon] = arr
            if canon not in names:
                names.append(canon)
        records[rec["frame"]] = (rec, pos)
    if not names:
        raise ExportError(f"{path}: no frame has joints (every frame failed?)")
    sides_known = not ({"_a", "_b"} & suffixes)
    if not sides_known:
        warn(f"{path}: limbs are named A/B (no left/right decided): exporting A as left, B as right")
    if fps is None:
        fps = _capture_fps(doc, path)
        if fps is None:
            warn(f"{path}: the capture gives no frame rate; assuming {DEFAULT_FPS:g} fps (--fps)")
            fps = DEFAULT_FPS
    numbers = sorted(records)
    step = reduce(math.gcd, (b - a for a, b in zip(numbers, numbers[1:])), 0) or 1
    grid = np.arange(numbers[0], numbers[-1] + 1, step)
    positions = np.full((len(grid), len(names), 3), np.nan)
    errors, models, costs = {}, [], np.full(len(grid), np.nan)
    for r, fr in enumerate(grid):
        rec, pos = records.get(int(fr), (None, {}))
        if rec is None:
            errors[int(fr)] = "not in the result"
        elif rec.get("error"):
            errors[int(fr)] = str(rec["error"])
        elif not pos:
            errors[int(fr)] = "no joints"
        for name, xyz in pos.items():
            positions[r, names.index(name)] = xyz
        models.append(rec.get("model") if rec else None)
        if rec and isinstance(rec.get("cost"), (int, float)):
            costs[r] = float(rec["cost"])
    return JointMotion(tuple(names), positions, grid, float(fps) / step, sides_known, errors,
                       tuple(models), costs, str(path))


def motion_from_positions(joints_per_frame, *, fps: float = DEFAULT_FPS, frames=None,
                          source: str = "") -> JointMotion:
    """A :class:`JointMotion` from ``[{name: (3,)}, ...]`` (one dict per row; None = gap).

    Parameters
    ----------
    joints_per_frame : sequence of mapping or None
        Joint positions in world metres per row.
    fps : float
        Rows per second.
    frames : sequence of int, optional
        Frame numbers (default ``0..f-1``).
    source : str
        Name used in messages.

    Returns
    -------
    JointMotion
    """
    names, suffixes = [], set()
    for joints in joints_per_frame:
        for name in joints or {}:
            canon, suffix = _side_name(name)
            suffixes.add(suffix)
            if canon not in names:
                names.append(canon)
    f = len(joints_per_frame)
    positions = np.full((f, len(names), 3), np.nan)
    errors = {}
    grid = np.arange(f) if frames is None else np.asarray(frames, int)
    for r, joints in enumerate(joints_per_frame):
        if not joints:
            errors[int(grid[r])] = "no joints"
        for name, xyz in (joints or {}).items():
            positions[r, names.index(_side_name(name)[0])] = np.asarray(xyz, float)
    return JointMotion(tuple(names), positions, grid, float(fps), not ({"_a", "_b"} & suffixes),
                       errors, (None,) * f, np.full(f, np.nan), source)
