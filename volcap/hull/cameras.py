"""Calibrated pinhole cameras and camera rigs (paper section 2.1 and 3.1).

Conventions are OpenCV's: a world point ``X`` (metres, +Z up, floor at z = 0)
maps to camera coordinates ``x_cam = R @ X + t``; the camera looks down its +Z
axis, image ``u`` grows to the right and ``v`` downwards, and pixel centres lie
at integer coordinates, so pixel ``(row, col)`` covers ``u`` in
``[col - 0.5, col + 0.5)`` and ``v`` in ``[row - 0.5, row + 0.5)``. Lens
distortion is OpenCV's five-coefficient model ``(k1, k2, p1, p2, k3)``.

The paper calibrates its cameras with a planar pattern (lens distortion) and a
calibration box (parameters) [13, 14]; here the result of such a calibration
is a :class:`Rig`, stored as YAML by :func:`save_rig` / :func:`load_rig`.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from volcap.io.atomic import atomic_write_text
from volcap.io.yamlio import read_yaml

__all__ = ["Camera", "Rig", "load_rig", "save_rig", "rig_from_dict", "rig_to_dict",
           "studio8", "common_bounds", "open3d_camera", "ORTHONORMAL_TOL"]

#: Largest allowed ``max |R^T R - I|`` and ``|det R - 1|`` for a rotation matrix.
ORTHONORMAL_TOL = 1e-6


def _as_array(value, shape, what: str) -> np.ndarray:
    try:
        arr = np.array(value, dtype=np.float64)
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"{what}: expected numbers of shape {shape}, got {value!r}") from None
    if arr.shape != shape:
        raise ValueError(f"{what}: expected shape {shape}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{what}: contains NaN or infinity")
    arr.setflags(write=False)
    return arr


def _flat_if_size(value, n: int):
    """``value`` flattened when it holds exactly ``n`` numbers (a column ``t``), else as is."""
    try:
        return np.reshape(np.asarray(value, dtype=np.float64), -1) if np.size(value) == n else value
    except (TypeError, ValueError, OverflowError):   # ragged or not numbers: _as_array says so
        return value


@dataclass(frozen=True, eq=False)
class Camera:
    """A calibrated pinhole camera with OpenCV conventions.

    Parameters
    ----------
    name : str
        Unique name within a rig (``"cam0"`` ...).
    K : (3, 3) array
        Intrinsic matrix ``[[fx, s, cx], [0, fy, cy], [0, 0, 1]]`` in pixels.
    dist : (5,) array
        Distortion ``k1, k2, p1, p2, k3`` (OpenCV order); zeros for none.
    R : (3, 3) array
        World-to-camera rotation (orthonormal, det +1).
    t : (3,) array
        World-to-camera translation in metres (``x_cam = R @ X + t``).
    width, height : int
        Image size in pixels.
    """

    name: str
    K: np.ndarray
    dist: np.ndarray
    R: np.ndarray
    t: np.ndarray
    width: int
    height: int

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name:
            raise ValueError(f"name: expected a non-empty string, got {self.name!r}")
        K = _as_array(self.K, (3, 3), "K")
        if K[0, 0] <= 0 or K[1, 1] <= 0 or not np.allclose(K[2], (0, 0, 1)) or K[1, 0] != 0:
            raise ValueError("K: expected [[fx, s, cx], [0, fy, cy], [0, 0, 1]] with fx, fy > 0")
        dist = _as_array(_flat_if_size(self.dist, 5), (5,), "dist")
        R = _as_array(self.R, (3, 3), "R")
        with np.errstate(over="ignore", invalid="ignore"):   # huge entries: err is inf, refused
            err = max(float(np.abs(R.T @ R - np.eye(3)).max()), abs(float(np.linalg.det(R)) - 1.0))
        err = err if np.isfinite(err) else np.inf
        if err > ORTHONORMAL_TOL:
            raise ValueError(f"R: not orthonormal with det +1 (error {err:.3g} > {ORTHONORMAL_TOL:g})")
        t = _as_array(_flat_if_size(self.t, 3), (3,), "t")
        for key in ("width", "height"):
            v = getattr(self, key)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v <= 0:
                raise ValueError(f"{key}: expected a positive integer number of pixels, got {v!r}")
            object.__setattr__(self, key, int(v))
        for key, v in (("K", K), ("dist", dist), ("R", R), ("t", t)):
            object.__setattr__(self, key, v)

    # ------------------------------------------------------------------ geometry
    @property
    def center(self) -> np.ndarray:
        """Optical centre in world coordinates (metres): ``-R^T t``."""
        return -self.R.T @ self.t

    @property
    def has_distortion(self) -> bool:
        return bool(np.any(self.dist != 0))

    def to_camera(self, points) -> np.ndarray:
        """World points ``(n, 3)`` to camera coordinates ``(n, 3)`` (metres)."""
        p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        X, Y, Z = p[:, 0], p[:, 1], p[:, 2]
        R, t = self.R, self.t
        # Written out term by term (no BLAS) so the compiled carving kernel, which
        # evaluates the same expression in the same order, gets bit-identical pixels.
        return np.stack([R[i, 0] * X + R[i, 1] * Y + R[i, 2] * Z + t[i] for i in range(3)], axis=1)

    def depth(self, points) -> np.ndarray:
        """Camera-frame ``z`` (metres, positive in front) of world points ``(n, 3)``."""
        return self.to_camera(points)[:, 2]

    def distort(self, xy: np.ndarray) -> np.ndarray:
        """Apply lens distortion to normalised image coordinates ``(n, 2)``."""
        k1, k2, p1, p2, k3 = self.dist
        x, y = xy[:, 0], xy[:, 1]
        r2 = x * x + y * y
        radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))
        xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x)
        yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y
        return np.stack([xd, yd], axis=1)

    def undistort(self, xy_d: np.ndarray, iterations: int = 50, tol: float = 1e-14) -> np.ndarray:
        """Invert :meth:`distort` by fixed-point iteration (as OpenCV ``undistortPoints``)."""
        k1, k2, p1, p2, k3 = self.dist
        xy_d = np.asarray(xy_d, dtype=np.float64)
        x0, y0 = xy_d[:, 0], xy_d[:, 1]
        x, y = x0.copy(), y0.copy()
        if not self.has_distortion:
            return np.stack([x, y], axis=1)
        for _ in range(iterations):
            r2 = x * x + y * y
            radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3))
            dx = 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x)
            dy = p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y
            xn, yn = (x0 - dx) / radial, (y0 - dy) / radial
            done = max(np.abs(xn - x).max(initial=0), np.abs(yn - y).max(initial=0)) < tol
            x, y = xn, yn
            if done:
                break
        return np.stack([x, y], axis=1)

    def project(self, points) -> np.ndarray:
        """Project world points ``(n, 3)`` to pixel coordinates ``(n, 2)`` = ``(u, v)``.

        Points on or behind the camera plane (``depth <= 0``) give NaN.
        """
        pc = self.to_camera(points)
        z = pc[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            xy = np.stack([pc[:, 0] / z, pc[:, 1] / z], axis=1)
        xy = self.distort(xy)
        K = self.K
        u = K[0, 0] * xy[:, 0] + K[0, 1] * xy[:, 1] + K[0, 2]
        v = K[1, 1] * xy[:, 1] + K[1, 2]
        uv = np.stack([u, v], axis=1)
        uv[~(z > 0)] = np.nan
        return uv

    def pixel_index(self, points) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Pixel ``(row, col)`` hit by each world point, and whether it is seen.

        Returns
        -------
        rows, cols : (n,) int64
            ``rint``-style nearest pixel, ``floor(v + 0.5)``, ``floor(u + 0.5)``
            (only meaningful where ``seen``).
        seen : (n,) bool
            In front of the camera and inside the image.
        """
        uv = self.project(points)
        with np.errstate(invalid="ignore"):
            cols = np.floor(uv[:, 0] + 0.5)
            rows = np.floor(uv[:, 1] + 0.5)
            seen = (cols >= 0) & (cols < self.width) & (rows >= 0) & (rows < self.height)
        cols = np.where(seen, cols, -1).astype(np.int64)
        rows = np.where(seen, rows, -1).astype(np.int64)
        return rows, cols, seen

    def rays(self, uv) -> tuple[np.ndarray, np.ndarray]:
        """Back-project pixel coordinates ``(n, 2)`` to world rays.

        Returns
        -------
        origins : (n, 3) array
            The optical centre (metres), repeated.
        directions : (n, 3) array
            Unit world directions; ``origin + s * direction`` projects to ``uv``
            for every ``s > 0``.
        """
        uv = np.asarray(uv, dtype=np.float64).reshape(-1, 2)
        K = self.K
        yd = (uv[:, 1] - K[1, 2]) / K[1, 1]
        xd = (uv[:, 0] - K[0, 2] - K[0, 1] * yd) / K[0, 0]
        xy = self.undistort(np.stack([xd, yd], axis=1))
        d_cam = np.column_stack([xy, np.ones(len(xy))])
        d = d_cam @ self.R  # R^T @ d for each row
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        return np.broadcast_to(self.center, d.shape).copy(), d

    @classmethod
    def look_at(cls, name: str, eye, target, up=(0.0, 0.0, 1.0), *, fx: float, fy: float | None = None,
                width: int, height: int, cx: float | None = None, cy: float | None = None,
                dist=(0.0, 0.0, 0.0, 0.0, 0.0)) -> "Camera":
        """A camera at ``eye`` looking at ``target`` with image ``v`` pointing away from ``up``.

        ``cx, cy`` default to the image centre ``((width - 1) / 2, (height - 1) / 2)``
        (pixel centres at integers).
        """
        eye = np.asarray(eye, dtype=np.float64)
        z = np.asarray(target, dtype=np.float64) - eye
        if not np.linalg.norm(z) > 0:
            raise ValueError("look_at: eye and target coincide")
        z /= np.linalg.norm(z)
        x = np.cross(z, np.asarray(up, dtype=np.float64))
        if np.linalg.norm(x) < 1e-9:
            raise ValueError("look_at: viewing direction is parallel to up")
        x /= np.linalg.norm(x)
        y = np.cross(z, x)
        R = np.stack([x, y, z])
        fy = fx if fy is None else fy
        cx = (width - 1) / 2.0 if cx is None else cx
        cy = (height - 1) / 2.0 if cy is None else cy
        K = np.array([[fx, 0.0, cx], [0.0, fy, cy], [0.0, 0.0, 1.0]])
        return cls(name, K, np.asarray(dist, float), R, -R @ eye, int(width), int(height))


@dataclass(frozen=True, eq=False)
class Rig:
    """An ordered set of uniquely named cameras."""

    cameras: tuple[Camera, ...]

    def __post_init__(self):
        cams = tuple(self.cameras)
        if not cams:
            raise ValueError("cameras: a rig needs at least one camera")
        seen: dict[str, int] = {}
        for i, c in enumerate(cams):
            if not isinstance(c, Camera):
                raise ValueError(f"cameras[{i}]: not a Camera")
            if c.name in seen:
                raise ValueError(f"cameras[{i}].name: duplicate name {c.name!r} "
                                 f"(also cameras[{seen[c.name]}])")
            seen[c.name] = i
        object.__setattr__(self, "cameras", cams)

    @property
    def names(self) -> list[str]:
        return [c.name for c in self.cameras]

    def __len__(self) -> int:
        return len(self.cameras)

    def __iter__(self) -> Iterator[Camera]:
        return iter(self.cameras)

    def __getitem__(self, key: int | str) -> Camera:
        if isinstance(key, str):
            for c in self.cameras:
                if c.name == key:
                    return c
            raise KeyError(f"no camera named {key!r} (have {', '.join(self.names)})")
        return self.cameras[key]

    def subset(self, keys: Sequence[int | str]) -> "Rig":
        """A rig of the selected cameras, in the given order."""
        return Rig(tuple(self[k] for k in keys))


# ---------------------------------------------------------------------- YAML
def rig_to_dict(rig: Rig) -> dict:
    """Plain-Python form of a rig (the YAML schema of ``docs/formats.md``)."""
    return {
        "format": "volcap-rig",
        "version": 1,
        "cameras": [
            {"name": c.name, "width": c.width, "height": c.height,
             "K": c.K.tolist(), "dist": c.dist.tolist(), "R": c.R.tolist(), "t": c.t.tolist()}
            for c in rig.cameras
        ],
    }


def rig_from_dict(data, source: str = "rig") -> Rig:
    """Validate and build a :class:`Rig`; errors read ``"<source>: cameras[3].R: ..."``."""
    if not isinstance(data, dict):
        raise ValueError(f"{source}: expected a mapping with key 'cameras', got {type(data).__name__}")
    if "cameras" not in data:
        raise ValueError(f"{source}: missing key 'cameras'")
    cams = data["cameras"]
    if not isinstance(cams, list) or not cams:
        raise ValueError(f"{source}: cameras: expected a non-empty list")
    out = []
    names: dict[str, int] = {}
    for i, entry in enumerate(cams):
        where = f"{source}: cameras[{i}]"
        if not isinstance(entry, dict):
            raise ValueError(f"{where}: expected a mapping")
        for key in ("name", "width", "height", "K", "R", "t"):
            if key not in entry:
                raise ValueError(f"{where}: missing key '{key}'")
        name = entry["name"]
        if not isinstance(name, str) or not name:
            raise ValueError(f"{where}.name: expected a non-empty string")
        if name in names:
            raise ValueError(f"{where}.name: duplicate name {name!r} (also cameras[{names[name]}])")
        names[name] = i
        try:
            cam = Camera(name, entry["K"], entry.get("dist", [0.0] * 5), entry["R"], entry["t"],
                         entry["width"], entry["height"])
        except ValueError as exc:
            raise ValueError(f"{where}.{exc}") from None
        out.append(cam)
    return Rig(tuple(out))


def load_rig(path: str | Path) -> Rig:
    """Read a rig YAML file (:func:`volcap.io.yamlio.read_yaml`) with validation.

    Raises
    ------
    ValueError
        ``"rig.yaml: cameras[3].R: not orthonormal ..."``-style messages for
        malformed YAML, missing keys, wrong shapes, non-orthonormal ``R``,
        NaN/inf, duplicate names and non-positive image sizes.
    """

    path = Path(path)
    return rig_from_dict(read_yaml(path), str(path))


def save_rig(rig: Rig, path: str | Path) -> None:
    """Write ``rig`` as YAML atomically (floats written with full precision)."""


    text = yaml.safe_dump(rig_to_dict(rig), sort_keys=False, default_flow_style=None)
    atomic_write_text(path, text)


# ---------------------------------------------------------------------- studio
def studio8(width: int = 1024, height: int = 768, *, radius_m: float = 2.45, height_m: float = 2.9,
            target=(0.0, 0.0, 0.8), hfov_deg: float = 66.0) -> Rig:
    """The paper's studio (section 3.1): 8 ceiling cameras around a 5 m x 5 m room.

    The cameras sit evenly on a circle of ``radius_m`` (just inside the walls) at
    ``height_m`` under the ceiling, all looking down at ``target`` above the
    floor centre; the common field of view is about 3 m in diameter and 2 m
    high, as in the paper (measured: 93 % of a 3 m x 2 m cylinder on the floor
    centre and all of a 1.9 m person at the centre are seen by all 8 cameras;
    :func:`common_bounds` is about 3.6 m x 3.6 m x 2.3 m). World: metres, +Z
    up, floor z = 0, room centre at the origin. Names ``"cam0"`` ... ``"cam7"``,
    ``cam0`` on +X, counter-clockwise.
    """
    fx = (width / 2.0) / math.tan(math.radians(hfov_deg) / 2.0)
    cams = []
    for i in range(8):
        a = 2.0 * math.pi * i / 8.0
        eye = (radius_m * math.cos(a), radius_m * math.sin(a), height_m)
        cams.append(Camera.look_at(f"cam{i}", eye, target, fx=fx, fy=fx, width=width, height=height))
    return Rig(tuple(cams))


def common_bounds(rig: Rig, *, floor_z: float | None = 0.0, step_m: float = 0.05,
                  search_lo=None, search_hi=None) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned box (metres) around the region every camera of ``rig`` sees.

    The region is sampled on a ``step_m`` grid over ``search_lo..search_hi``
    (default: the cameras' horizontal extent, ``floor_z`` to the highest camera)
    and the box of the points seen by all cameras is widened by one step.

    Returns
    -------
    lo, hi : (3,) arrays
        Box corners in metres; ``lo[2] >= floor_z`` when ``floor_z`` is given.
    """
    centers = np.array([c.center for c in rig])
    if search_lo is None:
        search_lo = centers.min(0) - step_m
        search_lo[2] = floor_z if floor_z is not None else centers[:, 2].min() - 3.0
    if search_hi is None:
        search_hi = centers.max(0) + step_m
    lo_s, hi_s = np.asarray(search_lo, float), np.asarray(search_hi, float)
    axes = [np.arange(a, b + step_m / 2, step_m) for a, b in zip(lo_s, hi_s)]
    pts = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    ok = np.ones(len(pts), bool)
    for cam in rig:
        _, _, seen = cam.pixel_index(pts[ok])
        ok[np.flatnonzero(ok)[~seen]] = False
    if not ok.any():
        raise ValueError("common_bounds: no point is seen by every camera of the rig")
    sel = pts[ok]
    lo, hi = sel.min(0) - step_m, sel.max(0) + step_m
    if floor_z is not None:
        lo[2] = max(lo[2], floor_z)
    return lo, hi


def open3d_camera(camera: Camera):
    """The same camera as ``open3d.camera.PinholeCameraParameters`` (for the peer oracle).

    open3d's pinhole model has no lens distortion; K, R and t carry over as they are
    (both use the OpenCV convention x_cam = R X + t, +Z forward, +Y down).
    """
    import open3d as o3d

    p = o3d.camera.PinholeCameraParameters()
    K = camera.K
    p.intrinsic = o3d.camera.PinholeCameraIntrinsic(camera.width, camera.height, K[0, 0], K[1, 1],
                                                    K[0, 2], K[1, 2])
    E = np.eye(4)
    E[:3, :3], E[:3, 3] = camera.R, camera.t
    p.extrinsic = E
    return p
