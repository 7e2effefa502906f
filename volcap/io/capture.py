"""The capture directory: a rig, per-frame silhouettes/images, optional ground truth.

Layout (``docs/formats.md``)::

    CAPTURE_DIR/
      rig.yaml                      # the Rig (volcap.hull.cameras.save_rig)
      capture.yaml                  # {format: volcap-capture, version: 1, frames: [ints],
                                    #  fps: float|null, source: str}
      frames/000000/cam0.mask.png   # silhouette (0/255)
      frames/000000/cam0.png        # colour image (optional)
      background/cam0.png           # background plate (needed for colour-only frames)
      gt/000000.json                # synthetic only: joints, pose, topology, ...
      gt/000000.npz                 # synthetic only: occupancy, origin, pitch, parts, part_names

Synthetic captures (``synth``) and real ones share it; ``volcap carve`` reads it.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import json
import math
import os
import shutil
import socket
import sys
from pathlib import Path

import numpy as np
import yaml

from volcap.hull.cameras import Rig, load_rig, save_rig
from volcap.hull.silhouettes import read_image, subtract_background, write_image, write_mask
from volcap.errors import VolcapError
from volcap.io.atomic import atomic_write_text
from volcap.io.maskpng import read_mask_fast
from volcap.io.yamlio import read_yaml_mapping
from volcap.volume import Volume, load_npz, load_volume, save_volume

__all__ = ["Capture", "CaptureWriter", "CaptureBusy", "open_capture", "parse_frames",
           "rig_difference", "FORMAT", "VERSION", "RIG_ATOL"]

FORMAT = "volcap-capture"
VERSION = 1
#: Largest difference (pixels for K, metres for t, unitless for R and dist) between
#: two rigs taken as equal: YAML keeps floats exactly, so this only absorbs rounding
#: in a hand-edited copy of the same calibration.
RIG_ATOL = 1e-9


def _frame_dir(root: Path, frame: int) -> Path:
    return root / "frames" / f"{int(frame):06d}"


def parse_frames(spec: str, available: list[int]) -> list[int]:
    """Frames selected by a CLI spec, in ascending order.

    ``"all"``; ``"7"``; ``"3,5,9"``; ``"start:stop[:step]"`` (Python slice of frame
    *numbers*, stop exclusive, either end may be empty); comma lists may mix both.

    Raises
    ------
    ValueError
        For malformed specs and for explicitly listed frames that do not exist.
    """
    avail = sorted(int(f) for f in available)
    spec = str(spec).strip()
    if spec in ("all", ":", ""):
        if spec == "":
            raise ValueError("frames: empty frame spec (use 'all', '3,5,9' or 'start:stop:step')")
        return avail
    have = set(avail)
    chosen: set[int] = set()
    for part in spec.split(","):
        part = part.strip()
        try:
            if ":" in part:
                bits = part.split(":")
                if len(bits) > 3:
                    raise ValueError
                start = int(bits[0]) if bits[0] else (avail[0] if avail else 0)
                stop = int(bits[1]) if len(bits) > 1 and bits[1] else (avail[-1] + 1 if avail else 0)
                step = int(bits[2]) if len(bits) > 2 and bits[2] else 1
                if step <= 0:
                    raise ValueError
                chosen.update(f for f in range(start, stop, step) if f in have)
            else:
                f = int(part)
                if f not in have:
                    raise ValueError(f"frames: frame {f} is not in the capture "
                                     f"(have {len(avail)} frames"
                                     + (f", {avail[0]}..{avail[-1]})" if avail else ")"))
                chosen.add(f)
        except ValueError as exc:
            if str(exc).startswith("frames:"):
                raise
            raise ValueError(f"frames: malformed spec {part!r} "
                             "(use 'all', '3,5,9' or 'start:stop:step')") from None
    return sorted(chosen)


def _read_capture_yaml(path: Path) -> dict:
    data = read_yaml_mapping(path)
    if data.get("format") != FORMAT:
        raise ValueError(f"{path}: format: expected {FORMAT!r}, got {data.get('format')!r}")
    if data.get("version") != VERSION:
        raise ValueError(f"{path}: version: unsupported {data.get('version')!r} (expected {VERSION})")
    frames = data.get("frames")
    if not isinstance(frames, list) or not all(isinstance(f, int) and not isinstance(f, bool)
                                               and f >= 0 for f in frames):
        raise ValueError(f"{path}: frames: expected a list of non-negative integers")
    if len(set(frames)) != len(frames):
        raise ValueError(f"{path}: frames: duplicate frame numbers")
    fps = data.get("fps")
    # a chained comparison, not math.isfinite: YAML integers may exceed float range
    if fps is not None and (isinstance(fps, bool) or not isinstance(fps, (int, float))
                            or not 0 < fps <= sys.float_info.max):
        raise ValueError(f"{path}: fps: expected a positive number or null, got {fps!r}")
    source = data.get("source", "")
    if not isinstance(source, str):
        raise ValueError(f"{path}: source: expected a string")
    return {"frames": sorted(frames), "fps": None if fps is None else float(fps), "source": source}


class Capture:
    """A capture directory opened for reading (see :func:`open_capture`)."""

    def __init__(self, path: str | Path):
        self.path = Path(path)
        if not self.path.is_dir():
            raise ValueError(f"{self.path}: not a capture directory")
        meta = self.path / "capture.yaml"
        if not meta.is_file():
            raise ValueError(f"{meta}: missing (not a capture directory)")
        info = _read_capture_yaml(meta)
        rig_path = self.path / "rig.yaml"
        if not rig_path.is_file():
            raise ValueError(f"{rig_path}: missing")
        self.rig: Rig = load_rig(rig_path)
        self.frames: list[int] = info["frames"]
        self.fps: float | None = info["fps"]
        self.source: str = info["source"]
        self._backgrounds: dict[str, np.ndarray] = {}

    def _check_frame(self, frame: int) -> Path:
        if int(frame) not in self.frames:
            raise ValueError(f"{self.path / 'capture.yaml'}: frame {frame} is not listed")
        d = _frame_dir(self.path, frame)
        if not d.is_dir():
            raise ValueError(f"{d}: frame directory missing (frame {int(frame)} is listed in "
                             f"{self.path / 'capture.yaml'})")
        return d

    def _check_shape(self, path: Path, arr: np.ndarray, cam) -> np.ndarray:
        if arr.shape[:2] != (cam.height, cam.width):
            raise ValueError(f"{path}: size {arr.shape[1]}x{arr.shape[0]} does not match "
                             f"rig camera {cam.name} ({cam.width}x{cam.height})")
        return arr

    def images(self, frame: int) -> list[np.ndarray]:
        """Colour images ``uint8 (H, W, 3)`` of ``frame`` in rig camera order."""
        d = self._check_frame(frame)
        out = []
        for cam in self.rig:
            p = d / f"{cam.name}.png"
            if not p.is_file():
                raise ValueError(f"{p}: missing colour image")
            out.append(self._check_shape(p, read_image(p), cam))
        return out

    def background(self, camera_name: str) -> np.ndarray:
        """Background plate ``uint8 (H, W, 3)`` of a camera."""
        if camera_name not in self._backgrounds:
            cam = self.rig[camera_name]
            p = self.path / "background" / f"{camera_name}.png"
            if not p.is_file():
                raise ValueError(f"{p}: missing background plate")
            self._backgrounds[camera_name] = self._check_shape(p, read_image(p), cam)
        return self._backgrounds[camera_name]

    def masks(self, frame: int, source: str = "auto", **subtract_kwargs) -> list[np.ndarray]:
        """Silhouettes ``bool (H, W)`` of ``frame`` in rig camera order.

        ``source``: ``"mask"`` reads ``CAM.mask.png``; ``"image"`` subtracts the
        background plate from ``CAM.png`` (:func:`subtract_background`); ``"auto"``
        uses the mask file of each camera when present, else its image. Mask files
        are decoded by :func:`volcap.io.maskpng.read_mask_fast` (zlib-ng and a
        compiled unfilter; PIL for anything but a plain 8-bit grey binary mask, with
        the same arrays and errors).
        """
        if source not in ("auto", "mask", "image"):
            raise ValueError(f"source: expected 'auto', 'mask' or 'image', got {source!r}")
        d = self._check_frame(frame)
        out = []
        for cam in self.rig:
            mp, ip = d / f"{cam.name}.mask.png", d / f"{cam.name}.png"
            if source == "mask" or (source == "auto" and mp.is_file()):
                if not mp.is_file():
                    raise ValueError(f"{mp}: missing mask")
                out.append(self._check_shape(mp, read_mask_fast(mp), cam))
            else:
                if not ip.is_file():
                    raise ValueError(f"{ip}: missing colour image (and no {mp.name})")
                img = self._check_shape(ip, read_image(ip), cam)
                out.append(subtract_background(img, self.background(cam.name), **subtract_kwargs))
        return out

    def has_gt(self, frame: int) -> bool:
        return (self.path / "gt" / f"{int(frame):06d}.json").is_file()

    def gt(self, frame: int) -> dict:
        """Ground-truth record of a synthetic frame (the JSON)."""
        p = self.path / "gt" / f"{int(frame):06d}.json"
        if not p.is_file():
            raise ValueError(f"{p}: missing ground truth")
        try:
            data = json.loads(p.read_text(encoding="utf-8"))
        except (json.JSONDecodeError, UnicodeDecodeError, RecursionError) as exc:
            raise ValueError(f"{p}: malformed JSON: {exc}") from None
        if not isinstance(data, dict):
            raise ValueError(f"{p}: expected a JSON object")
        joints = data.get("joints")
        if not isinstance(joints, dict):
            raise ValueError(f"{p}: joints: expected an object of name -> [x, y, z]")
        for name, xyz in joints.items():
            if (not isinstance(xyz, list) or len(xyz) != 3
                    or not all(isinstance(v, (int, float)) and math.isfinite(v) for v in xyz)):
                raise ValueError(f"{p}: joints.{name}: expected [x, y, z] finite numbers")
        return data

    def gt_volume(self, frame: int) -> tuple[Volume, np.ndarray, list[str]]:
        """Ground-truth voxels of a synthetic frame: ``(volume, parts, part_names)``.

        ``parts`` is int8 of the volume's shape, ``-1`` outside the body, else an
        index into ``part_names``.
        """
        p = self.path / "gt" / f"{int(frame):06d}.npz"
        if not p.is_file():
            raise ValueError(f"{p}: missing ground-truth volume")
        vol = load_volume(p)
        data = load_npz(p, ("parts", "part_names"))
        parts, names = data["parts"], data["part_names"]
        if parts.shape != vol.shape:
            raise ValueError(f"{p}: parts: shape {parts.shape} differs from occupancy {vol.shape}")
        if names.ndim != 1 or names.dtype.kind not in "US":
            raise ValueError(f"{p}: part_names: expected a 1-D array of strings")
        names = [str(n) for n in names]
        if parts.dtype.kind not in "iu":
            raise ValueError(f"{p}: parts: expected integers, got dtype {parts.dtype}")
        if parts.size and (parts.min() < -1 or parts.max() >= len(names)):
            raise ValueError(f"{p}: parts: values must be -1 or 0..{len(names) - 1}")
        if np.any((parts >= 0) != vol.occupancy):
            raise ValueError(f"{p}: parts: must be >= 0 exactly where occupancy is True")
        return vol, parts.astype(np.int8), names


def open_capture(path: str | Path) -> Capture:
    """Open a capture directory for reading (validates ``capture.yaml`` and ``rig.yaml``)."""
    return Capture(path)


class CaptureBusy(VolcapError):
    """Another writer holds the capture directory (message is one line)."""


def rig_difference(a: Rig, b: Rig, atol: float = RIG_ATOL) -> str | None:
    """How rig ``b`` differs from rig ``a`` (first difference, one phrase), or ``None``.

    Camera names, order, image sizes, ``K``, ``dist``, ``R`` and ``t`` are compared;
    numbers within ``atol`` are equal.
    """
    if a.names != b.names:
        return f"cameras {', '.join(a.names)} vs {', '.join(b.names)}"
    for ca, cb in zip(a, b):
        if (ca.width, ca.height) != (cb.width, cb.height):
            return f"{ca.name} is {ca.width}x{ca.height} vs {cb.width}x{cb.height}"
        for key in ("K", "dist", "R", "t"):
            if not np.allclose(getattr(ca, key), getattr(cb, key), rtol=0.0, atol=atol):
                return f"{ca.name}.{key} differs"
    return None


def _used_frames(root: Path) -> set[int]:
    """Frame numbers with any file on disk (listed or left by an interrupted writer)."""
    used = set()
    for sub, pattern in (("frames", "[0-9]*"), ("gt", "[0-9]*.*")):
        d = root / sub
        if d.is_dir():
            used.update(int(p.name.split(".")[0]) for p in d.glob(pattern)
                        if p.name.split(".")[0].isdecimal())
    return used


class CaptureWriter:
    """Write a capture directory frame by frame; re-opened on a capture, it appends.

    ``capture.yaml`` is rewritten atomically after every frame written, so a
    partially written capture stays readable (listing the frames completed).
    Use as a context manager or call :meth:`close`.

    Parameters
    ----------
    path : str or Path
        The capture directory (created if missing).
    rig : Rig
        Must equal the capture's ``rig.yaml`` when there is one (:func:`rig_difference`).
    source : str
        Written to ``capture.yaml``; empty keeps an existing capture's.
    fps : float, optional
        Written to ``capture.yaml``; ``None`` keeps an existing capture's. A capture
        that has frames at another rate is refused.
    overwrite : bool
        Delete the capture's frames, ground truth, backgrounds, ``capture.yaml``
        and ``rig.yaml`` first (other files in the directory are left alone).
    rig_source : str
        What ``rig`` is (a file name, a preset), for the refusal message.

    Raises
    ------
    VolcapError
        ``path`` is not a directory; the capture's rig differs from ``rig``, or its
        frames are at another ``fps``;
        another writer (this or another process) has the capture open
        (:class:`CaptureBusy`, ``path/.capture.lock`` is ``flock``-ed until :meth:`close`).

    Notes
    -----
    Frames listed when the writer opened are never rewritten: writing one raises
    ``VolcapError``. :attr:`next_frame` is the first number after every frame
    found on disk.
    """

    def __init__(self, path: str | Path, rig: Rig, *, source: str = "", fps: float | None = None,
                 overwrite: bool = False, rig_source: str = "the rig given"):
        self.path = Path(path)
        self.rig = rig
        if self.path.exists() and not self.path.is_dir():
            raise VolcapError(f"{self.path}: exists and is not a directory "
                              "(a capture is a directory)")
        self.path.mkdir(parents=True, exist_ok=True)
        self._lock = self._acquire_lock()
        try:
            if overwrite:
                self._clear()
            meta, rig_path = self.path / "capture.yaml", self.path / "rig.yaml"
            old = _read_capture_yaml(meta) if meta.is_file() else None
            if rig_path.is_file():
                diff = rig_difference(load_rig(rig_path), rig)
                if diff is not None:
                    raise VolcapError(f"{rig_path}: the capture's rig differs from {rig_source} "
                                      f"({diff}); write to a new directory or overwrite "
                                      "the capture")
            else:
                save_rig(rig, rig_path)
            self.existing: frozenset[int] = frozenset(old["frames"] if old else ())
            self.frames: set[int] = set(self.existing)
            self.source = str(source) if source or old is None else old["source"]
            if (fps is not None and old is not None and old["fps"] is not None
                    and old["frames"] and not math.isclose(float(fps), old["fps"])):
                # the frames already there were numbered at the old rate
                raise VolcapError(f"{meta}: the capture's frames are at {old['fps']:g} fps, "
                                  f"not {float(fps):g}; write to a new directory or "
                                  "overwrite the capture")
            self.fps = old["fps"] if fps is None and old is not None else \
                (None if fps is None else float(fps))
            self.next_frame: int = max(_used_frames(self.path) | set(self.existing), default=-1) + 1
            self._write_meta()
        except BaseException:
            self._release_lock()
            raise

    def _acquire_lock(self):
        fh = open(self.path / ".capture.lock", "a+", encoding="utf-8")
        try:
            fcntl.flock(fh.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            fh.seek(0)
            holder = fh.read().strip()
            fh.close()
            if exc.errno not in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                raise
            raise CaptureBusy(f"{self.path}: another writer has this capture open"
                              f"{f' ({holder})' if holder else ''}; wait for it to finish "
                              "or write to another directory") from None
        fh.seek(0)
        fh.truncate()
        fh.write(f"pid {os.getpid()} on {socket.gethostname()}\n")
        fh.flush()
        return fh

    def _release_lock(self) -> None:
        fh, self._lock = getattr(self, "_lock", None), None
        if fh is not None and not fh.closed:
            fh.truncate(0)
            fcntl.flock(fh.fileno(), fcntl.LOCK_UN)
            fh.close()

    def _clear(self) -> None:
        for sub in ("frames", "gt", "background"):
            if (self.path / sub).is_dir():
                shutil.rmtree(self.path / sub)
        for name in ("capture.yaml", "rig.yaml"):
            with contextlib.suppress(FileNotFoundError):
                (self.path / name).unlink()

    def _write_meta(self) -> None:
        data = {"format": FORMAT, "version": VERSION, "frames": sorted(self.frames),
                "fps": self.fps, "source": self.source}
        atomic_write_text(self.path / "capture.yaml", yaml.safe_dump(data, sort_keys=False,
                                                                     default_flow_style=None))

    def _frame(self, frame: int) -> int:
        if self._lock is None:
            raise VolcapError(f"{self.path}: the capture writer is closed")
        if isinstance(frame, bool) or int(frame) != frame or frame < 0:
            raise ValueError(f"frame: expected a non-negative integer, got {frame!r}")
        if int(frame) in self.existing:
            raise VolcapError(f"{self.path}: frame {int(frame)} is already in the capture "
                              f"(new frames start at {self.next_frame})")
        return int(frame)

    def _per_camera(self, items, what: str) -> list:
        items = list(items)
        if len(items) != len(self.rig):
            raise ValueError(f"{what}: expected {len(self.rig)} (one per camera), got {len(items)}")
        for cam, a in zip(self.rig, items):
            if np.shape(a)[:2] != (cam.height, cam.width):
                raise ValueError(f"{what}[{cam.name}]: expected {cam.height}x{cam.width}, "
                                 f"got shape {np.shape(a)}")
        return items

    def write_masks(self, frame: int, masks) -> None:
        f = self._frame(frame)
        d = _frame_dir(self.path, f)
        for cam, m in zip(self.rig, self._per_camera(masks, "masks")):
            write_mask(d / f"{cam.name}.mask.png", m)
        self.frames.add(f)
        self._write_meta()

    def write_images(self, frame: int, images) -> None:
        f = self._frame(frame)
        d = _frame_dir(self.path, f)
        for cam, img in zip(self.rig, self._per_camera(images, "images")):
            write_image(d / f"{cam.name}.png", np.asarray(img))
        self.frames.add(f)
        self._write_meta()

    def write_background(self, name: str, image) -> None:
        cam = self.rig[name]
        if np.shape(image)[:2] != (cam.height, cam.width):
            raise ValueError(f"background[{name}]: expected {cam.height}x{cam.width}, "
                             f"got shape {np.shape(image)}")
        write_image(self.path / "background" / f"{name}.png", np.asarray(image))

    def write_gt(self, frame: int, joints: dict, pose: str, topology: str | None, volume: Volume,
                 parts, part_names, extra: dict | None = None) -> None:
        f = self._frame(frame)
        parts = np.asarray(parts)
        if parts.shape != volume.shape:
            raise ValueError(f"parts: shape {parts.shape} differs from the volume {volume.shape}")
        record = {"joints": {str(k): [float(x) for x in np.asarray(v, float).reshape(3)]
                             for k, v in joints.items()},
                  "pose": str(pose), "topology": topology}
        if extra:
            clash = set(extra) & set(record)
            if clash:
                raise ValueError(f"extra: keys {sorted(clash)} are reserved")
            record.update(extra)
        gt = self.path / "gt"
        save_volume(volume, gt / f"{f:06d}.npz", parts=parts.astype(np.int8),
                    part_names=np.array([str(n) for n in part_names]))
        atomic_write_text(gt / f"{f:06d}.json", json.dumps(record, indent=1))

    def close(self) -> None:
        """Write ``capture.yaml`` a last time and release the capture (idempotent)."""
        if self._lock is None:
            return
        try:
            self._write_meta()
        finally:
            self._release_lock()

    def __enter__(self) -> "CaptureWriter":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
