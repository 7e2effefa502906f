"""Synthetic frames: pose the body, render every camera, voxelise the ground truth.

One synthetic frame is what a real capture session would give for one instant
(silhouettes, optionally colour images; paper section 2.1) plus what only the
CAD side knows (section 2.3.2b): the exact volume with body parts and the named
joints. :func:`write_capture` turns a stream of work items (library poses, BVH
frames or random poses) into a capture directory in the format real captures use
(``docs/formats.md``), readable with ``volcap.io.capture.open_capture``.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import numpy as np
from tqdm import tqdm

from volcap.hull.carving import Carver
from volcap.io.capture import CaptureWriter
from volcap.mgdb.autolabel import ground_truth_labels, ground_truth_topology
from volcap.pipeline import PipelineConfig, carve_hull, skeleton_stages
from volcap.volume import Volume

from .body import PART_NAMES, load_body
from .bvh import read_bvh
from .groundtruth import voxelize
from .mask_noise import MaskNoise, add_mask_noise
from .poses import load_library, random_pose
from .render import Renderer
from .retarget import apply_name_map, load_name_map, retarget
from .skinning import pose_body

#: Version of the ``gt/<frame>.json`` joint definitions (docs/formats.md): 3 = BVH frames
#: keep the rig's own hip and shoulder girdles (:data:`synth.retarget.GIRDLE_BONES`; in
#: 2 they had the motion's skeleton proportions); 2 = head_top is the crown of the skin
#: (1, unversioned, was the Head bone's tail).
GT_VERSION = 3

__all__ = ["GT_VERSION", "SynthFrame", "FrameItem", "render_frame", "iter_library_frames", "iter_bvh_frames",
           "iter_random_frames", "write_capture", "resolve_pose_names"]


@dataclass(frozen=True, eq=False)
class SynthFrame:
    """One rendered synthetic frame with its ground truth.

    Attributes
    ----------
    pose_name : str
    topology : str or None
        Declared topology class of the pose (library poses), else ``None``.
    posed : synth.skinning.Posed
    masks : list of (H, W) bool ndarray
        One silhouette per camera, rig order.
    images : list of (H, W, 3) uint8 ndarray or None
    volume : Volume
        Ground-truth solid voxels (centres on multiples of the pitch).
    parts : (nx, ny, nz) int8 ndarray
        Part index per voxel into ``part_names``, -1 outside.
    part_names : tuple of str
    joints : dict str -> (3,) ndarray
        Named ground-truth joints, world metres (person's own left/right).
    """

    pose_name: str
    topology: str | None
    posed: object
    masks: list
    images: list | None
    volume: Volume
    parts: np.ndarray
    part_names: tuple
    joints: dict


class FrameItem(NamedTuple):
    """A unit of work for :func:`write_capture`: which pose goes into which frame."""

    frame_index: int
    name: str
    rotations: Mapping
    root_translation: np.ndarray | None
    topology: str | None
    source: dict | None = None
    root_rotation: np.ndarray | None = None


def render_frame(renderer, body, pose_or_rotations, *, root_translation=None, root_rotation=None,
                 pitch: float = 0.02,
                 images: bool = False, name: str | None = None,
                 topology: str | None = None) -> SynthFrame:
    """Pose ``body``, render its silhouettes (and colour images) and its ground truth.

    Parameters
    ----------
    renderer : synth.render.Renderer
        Reused across frames; built with ``images=True`` when ``images`` is set.
    body : synth.body.Body
    pose_or_rotations : synth.poses.Pose or mapping bone -> (3,) Euler XYZ radians
    root_translation : (3,) array_like, optional
        Root (``Hips``) displacement in metres; without it the body stands on the floor.
    root_rotation : (3, 3) array_like, optional
        World rotation of the whole body about its rest ``Hips`` head (BVH frames).
    pitch : float
        Ground-truth voxel edge, metres (paper: 0.02).
    images : bool
        Also render colour views.
    name, topology : str, optional
        Override the pose's name and declared topology class.

    Returns
    -------
    SynthFrame
    """

    rotations = getattr(pose_or_rotations, "rotations", pose_or_rotations)
    if not isinstance(rotations, Mapping):
        raise ValueError(f"pose: expected a Pose or a mapping bone -> rotation, "
                         f"got {type(pose_or_rotations).__name__}")
    name = name if name is not None else getattr(pose_or_rotations, "name", "custom")
    if topology is None:
        topology = getattr(pose_or_rotations, "topology", None)
    posed = pose_body(body, rotations, root_translation=root_translation, root_rotation=root_rotation)
    masks = renderer.masks(posed.vertices, posed.faces)
    colour = renderer.images(posed.vertices, posed.faces) if images else None
    volume, parts = voxelize(posed.vertices, posed.faces, posed.vertex_part, pitch=pitch,
                             part_names=PART_NAMES)
    return SynthFrame(pose_name=name, topology=topology, posed=posed, masks=masks, images=colour,
                      volume=volume, parts=parts, part_names=tuple(PART_NAMES),
                      joints=posed.joints())


# ------------------------------------------------------------------------ work items
def resolve_pose_names(names, library: Mapping) -> list[str]:
    """Validate pose names against a library; ``"all"`` (or ``None``) means every pose.

    Raises
    ------
    ValueError
        ``unknown pose 'tpose' (close: t_pose, a_pose)``, one line.
    """
    if names is None or names == "all" or (not isinstance(names, str) and list(names) == ["all"]):
        return list(library)
    if isinstance(names, str):
        names = [n.strip() for n in names.split(",") if n.strip()]
    out = []
    for n in names:
        if n not in library:
            close = difflib.get_close_matches(n, list(library), n=5, cutoff=0.4)
            hint = f"close: {', '.join(close)}" if close else f"known: {', '.join(sorted(library))}"
            raise ValueError(f"unknown pose {n!r} ({hint})")
        out.append(n)
    if not out:
        raise ValueError("pose: no pose names given")
    return out


def iter_library_frames(names=None, *, library: Mapping | None = None) -> Iterator[FrameItem]:
    """Work items for named library poses, frames numbered 0, 1, ...

    Parameters
    ----------
    names : str, sequence of str or None
        Comma-separated names, a list, or ``"all"``/``None`` for the whole library.
    library : mapping name -> Pose, optional
        Default :func:`synth.poses.load_library`.
    """
    if library is None:
        library = load_library()
    for i, n in enumerate(resolve_pose_names(names, library)):
        pose = library[n]
        yield FrameItem(i, n, pose.rotations, None, getattr(pose, "topology", None) or None,
                        {"kind": "library", "pose": n})


def clip_center_offset(motion, body, *, step: int = 10, **retarget_kw) -> np.ndarray:
    """World (x, y) shift that puts the centre of a clip's root trajectory at the origin.

    The studio's common field of view is about 3 m across (section 3.1); CMU trials
    are not recorded about our studio centre (131_01 walks along y near 1.9 m), so
    clips are centred as a whole: the motion inside the clip is kept.
    """

    xy = np.array([retarget(motion, body, k, floor="none", **retarget_kw)[1][:2]
                   for k in range(0, motion.n_frames, max(1, step))])
    offset = np.zeros(3)
    offset[:2] = -(xy.min(0) + xy.max(0)) / 2
    return offset


def iter_bvh_frames(path, frames=None, *, body=None, center: bool = True,
                    name_map=None) -> Iterator[FrameItem]:
    """Work items for frames of a BVH clip retargeted onto ``body``.

    Parameters
    ----------
    path : str or Path
        BVH file (any channel order; CMU 3dsMax- or MotionBuilder-friendly names).
    frames : str, range or sequence of int, optional
        ``"START:STOP:STEP"`` or explicit frame numbers; default every frame.
    body : synth.body.Body, optional
        Retargeting target (default: the default body).
    center : bool
        Shift the clip horizontally, once for all its frames, so that its root
        trajectory is centred in the studio (:func:`clip_center_offset`); False keeps
        the BVH's own position (``--no-recentre``). Heights are never changed here.
    name_map : path, str or synth.retarget.NameMap, optional
        BVH joint names -> rig joints (:func:`synth.retarget.load_name_map`) for
        skeletons other than the two CMU namings.

    Yields
    ------
    FrameItem
        ``frame_index`` is the BVH frame number; the root translation is kept,
        shifted once for the whole clip when ``center`` (:func:`clip_center_offset`).
    """

    motion = read_bvh(path)
    kw: dict = {}
    if name_map is not None:
        nm = name_map if hasattr(name_map, "joints") else load_name_map(name_map)
        motion = apply_name_map(motion, nm)
        kw = {"table": nm.table(), "units_to_m": nm.units_to_m}
    n = motion.n_frames
    sel = motion.frame_indices(frames) if frames is None or isinstance(frames, str) else list(frames)
    if len(sel) == 0:
        raise ValueError(f"{path}: frames {frames!r} select no frame (motion has {n} frames)")
    body = body if body is not None else load_body()
    stem = Path(path).stem
    offset = clip_center_offset(motion, body, **kw) if center else np.zeros(3)
    for k in sel:
        if not 0 <= int(k) < n:
            raise ValueError(f"{path}: frame {k} out of range (motion has {n} frames)")
        result = retarget(motion, body, int(k), **kw)
        # (rotations, root_translation[, root_rotation]): the root orientation may be
        # returned separately or folded into the Hips rotation
        rotations, root = result[0], np.asarray(result[1], float) + offset
        root_rot = result[2] if len(result) > 2 else None
        yield FrameItem(int(k), f"{stem}:{int(k)}", rotations, root, None,
                        {"kind": "bvh", "file": Path(path).name, "frame": int(k),
                         "fps": 1.0 / motion.frame_time}, root_rot)


def iter_random_frames(n: int, seed: int, *, rng=None) -> Iterator[FrameItem]:
    """``n`` random poses within joint limits, reproducible from ``seed``."""

    if n < 1:
        raise ValueError(f"--random: expected a positive number of frames, got {n}")
    rng = rng if rng is not None else np.random.default_rng(seed)
    for i in range(int(n)):
        pose = random_pose(rng, name=f"random-{int(seed)}-{i}")
        # random poses have no declared class ("" = whatever the ground truth shows)
        yield FrameItem(i, pose.name, pose.rotations, None, pose.topology or None,
                        {"kind": "random", "seed": int(seed), "index": i})


# ------------------------------------------------------------------------ capture directory
def ground_truth_topology_of(carver, frame: "SynthFrame") -> tuple[str | None, list[str]]:
    """Ground-truth topology class of a rendered frame, and its branch labels.

    The class is what the capture pipeline *should* find: the frame's own masks are
    carved, cleaned and thinned exactly as ``volcap estimate`` does, and every branch
    is labelled from the ground-truth parts it owns (:mod:`volcap.mgdb.autolabel`); the
    class is the signature of that labelled graph. A pose's declared class (the
    contact it was designed for) is kept beside it as ``declared_topology``.
    """

    config = PipelineConfig(pitch=frame.volume.pitch)
    hull = carve_hull(carver, frame.masks, config)
    if hull.n_voxels == 0:
        return None, []
    res = skeleton_stages(hull, config)
    labels = ground_truth_labels(res.skeleton, res.graph, frame.volume, frame.parts,
                                 frame.part_names)
    return ground_truth_topology(res.graph, labels), sorted(labels.values())


def _items_fps(items) -> float | None:
    """The one frame rate of a sequence of work items (``source["fps"]``), else None."""
    if not isinstance(items, Sequence) or not items:
        return None
    rates = {(it.source or {}).get("fps") for it in items}
    return rates.pop() if len(rates) == 1 else None


def write_capture(out_dir, items: Iterable[FrameItem], *, rig, images: bool = False,
                  height_scale: float = 1.0, thickness_scale: float = 1.0, pitch: float = 0.02,
                  progress: bool = True, platform: str | None = None, total: int | None = None,
                  overwrite: bool = False, rig_source: str = "the rig given",
                  mask_noise: MaskNoise | None = None, noise_seed: int = 0,
                  fps: float | None = None) -> dict:
    """Render work items into a capture directory through ``volcap.io.capture.CaptureWriter``.

    Into an existing capture the frames are appended: item ``frame_index`` ``i``
    becomes frame ``next + i``, ``next`` being one past the last frame on disk
    (0 for a new capture, so BVH frames keep their numbers there); the capture's
    rig must be ``rig``.

    Parameters
    ----------
    out_dir : str or Path
    items : iterable of FrameItem
    rig : volcap.hull.cameras.Rig
    images : bool
        Also write colour images and one background plate per camera.
    height_scale, thickness_scale : float
        Body shape (``synth.body.load_body``).
    pitch : float
        Ground-truth voxel edge, metres.
    progress : bool
        Show a tqdm bar over frames (count and rate) on stderr.
    platform : {None, "osmesa", "egl"}
    total : int, optional
        Number of items, for the progress bar when ``items`` has no ``len``.
    overwrite : bool
        Replace an existing capture instead of appending to it.
    rig_source : str
        What ``rig`` is (preset or file), named when the capture's rig differs.
    mask_noise : synth.mask_noise.MaskNoise, optional
        Segmentation noise added to the written masks (not to the colour images, and
        not to the masks the ground-truth topology is carved from); None = clean.
    noise_seed : int
        Seed of the mask noise (:func:`synth.mask_noise.add_mask_noise`).
    fps : float, optional
        Frame rate written to ``capture.yaml`` (frame numbers per second). By default
        the motion's own when ``items`` is a sequence of BVH frames of one rate (their
        ``source["fps"]``), else none: a capture with a rate is tracked by default in
        the body mode (:func:`volcap.body.tracking.default_track`), and tracking needs
        to know how far apart its frames are.

    Returns
    -------
    dict
        ``{"frames": [frame numbers written], "out_dir": str}``.

    Raises
    ------
    volcap.errors.VolcapError
        Before anything is rendered: ``out_dir`` is a file, the capture's rig
        differs from ``rig``, or another writer has the capture open.

    Notes
    -----
    gt JSON per frame: ``{"joints": {name: [x, y, z]}, "pose": name, "topology": class
    (:func:`ground_truth_topology_of`), "declared_topology": the pose's class or null,
    "gt_branch_labels": [...], "body": {"height_scale", "thickness_scale"},
    "source": {...}, "gt_version": GT_VERSION, "mask_noise": settings or null}`` plus the
    ground-truth voxel NPZ (``occupancy``, ``origin``, ``pitch``, ``parts``, part names).
    """




    body = load_body(float(height_scale), float(thickness_scale))
    noise = None if mask_noise is None or mask_noise.clean else mask_noise
    if fps is None:
        fps = _items_fps(items)
    if total is None and hasattr(items, "__len__"):
        total = len(items)
    written = []
    # the writer first: a refused capture costs no rendering
    with CaptureWriter(out_dir, rig, source="synth", overwrite=overwrite,
                       rig_source=rig_source, fps=fps) as writer, \
            Renderer(rig, images=images, platform=platform) as renderer:
        base = writer.next_frame
        if images:
            for cam, plate in zip(rig, renderer.backgrounds()):
                if not (writer.path / "background" / f"{cam.name}.png").is_file():
                    writer.write_background(cam.name, plate)
        bar = tqdm(items, total=total, unit="frame", disable=None if progress else True, desc="synth render",
                   dynamic_ncols=True)
        carver = Carver(rig, pitch=pitch)
        for item in bar:
            frame = render_frame(renderer, body, item.rotations, root_translation=item.root_translation,
                                 root_rotation=item.root_rotation, pitch=pitch, images=images,
                                 name=item.name, topology=item.topology)
            extra = {"body": {"height_scale": float(height_scale),
                              "thickness_scale": float(thickness_scale)},
                     "source": dict(item.source or {}),
                     "declared_topology": item.topology,
                     "gt_version": GT_VERSION,
                     "mask_noise": None if noise is None else {"seed": int(noise_seed),
                                                               **noise.to_dict()}}
            topology, gt_labels = ground_truth_topology_of(carver, frame)
            extra["gt_branch_labels"] = gt_labels
            # ground truth first: the writer lists a frame once its views are written,
            # so an interrupted run never lists a frame without its ground truth
            number = base + item.frame_index
            writer.write_gt(number, joints={k: [float(x) for x in v]
                                                      for k, v in frame.joints.items()},
                            pose=item.name, topology=topology, volume=frame.volume,
                            parts=frame.parts, part_names=list(frame.part_names), extra=extra)
            if images:
                writer.write_images(number, frame.images)
            masks = frame.masks if noise is None else add_mask_noise(
                frame.masks, rig, noise, seed=noise_seed, frame=number,
                skin_vertices=frame.posed.vertices)
            writer.write_masks(number, masks)
            written.append(number)
            bar.set_postfix_str(item.name, refresh=False)
    return {"frames": written, "out_dir": str(out_dir)}
