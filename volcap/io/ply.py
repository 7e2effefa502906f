"""3-D exports any viewer opens: the volume and the labelled skeleton as PLY (open3d).

The volume becomes a point cloud of voxel centres; the skeleton a line set whose
segments join consecutive points of each branch, coloured by the branch's Table 1
label (section 3.2 colours). Files are written to a temporary file beside the target
and renamed, as every other write in the project.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from volcap.labels import label_color

__all__ = ["write_ply_volume", "write_ply_skeleton", "skeleton_lines"]


def _atomic_o3d(path, write) -> Path:
    """Run ``write(tmp_path) -> bool`` on a temp .ply beside ``path``, then rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=".ply", dir=path.parent)
    os.close(fd)
    try:
        if not write(tmp):
            raise ValueError(f"{path}: open3d could not write the PLY file")
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    return path


def _colors01(colors, n: int, where: str) -> np.ndarray:
    c = np.asarray(colors, dtype=np.float64)
    if c.shape == (3,):
        c = np.tile(c, (n, 1))
    if c.shape != (n, 3):
        raise ValueError(f"{where}: colors must be one RGB or (n_voxels={n}, 3), got {c.shape}")
    # Integer arrays and anything above 1 are 0-255 colours.
    if np.issubdtype(np.asarray(colors).dtype, np.integer) or c.max(initial=0) > 1.0:
        c = c / 255.0
    return np.clip(c, 0.0, 1.0)


def write_ply_volume(volume, path: str | Path, colors=None) -> Path:
    """Write the occupied voxel centres of ``volume`` as a PLY point cloud.

    Parameters
    ----------
    volume : volcap.volume.Volume
    path : path
    colors : (3,) or (n_voxels, 3), optional
        RGB in 0-1 (floats) or 0-255 (integers), in the order of
        ``volume.occupied_centers()`` (C order of the voxel indices).

    Returns
    -------
    Path of the file (points in metres).
    """
    import open3d as o3d

    pts = volume.occupied_centers()
    pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts))
    if colors is not None:
        pc.colors = o3d.utility.Vector3dVector(_colors01(colors, len(pts), str(path)))
    return _atomic_o3d(path, lambda tmp: o3d.io.write_point_cloud(tmp, pc, write_ascii=False))


def skeleton_lines(frame_result: Mapping) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Points, segments and segment colours of a frame's labelled skeleton.

    Returns
    -------
    points : (n, 3) metres
        All branch points, branch after branch.
    lines : (m, 2) int
        Consecutive points within each branch.
    colors : (m, 3) float 0-1
        The label colour of the segment's branch.
    """
    pts, lines, cols = [], [], []
    start = 0
    for b in frame_result.get("branches") or []:
        p = np.asarray(b.get("points_m") or [], float).reshape(-1, 3)
        pts.append(p)
        k = len(p)
        if k > 1:
            idx = start + np.arange(k - 1)
            lines.append(np.column_stack([idx, idx + 1]))
            cols.append(np.tile(np.asarray(label_color(b.get("label")), float) / 255.0,
                                (k - 1, 1)))
        start += k
    points = np.concatenate(pts) if pts else np.zeros((0, 3))
    seg = np.concatenate(lines).astype(np.int32) if lines else np.zeros((0, 2), np.int32)
    col = np.concatenate(cols) if cols else np.zeros((0, 3))
    return points, seg, col


def write_ply_skeleton(frame_result: Mapping, path: str | Path) -> Path:
    """Write a RESULT.json frame's labelled skeleton as a PLY line set (open3d).

    Parameters
    ----------
    frame_result : mapping
        A RESULT.json frame record with ``branches`` (``label``, ``points_m``).
    path : path

    Returns
    -------
    Path of the file.
    """
    import open3d as o3d

    points, seg, col = skeleton_lines(frame_result)
    ls = o3d.geometry.LineSet(o3d.utility.Vector3dVector(points),
                              o3d.utility.Vector2iVector(seg))
    ls.colors = o3d.utility.Vector3dVector(col)
    return _atomic_o3d(path, lambda tmp: o3d.io.write_line_set(tmp, ls, write_ascii=False))
