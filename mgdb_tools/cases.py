"""Ground-truth frames for measuring a database (coverage, selection, cost fitting).

A *case* is one frame seen the way ``volcap estimate`` sees it: its silhouettes are
carved, cleaned and thinned by the very code of the pipeline (sections 2.1-2.3.1),
and its skeleton graph is what the matcher gets (2.3.2a). Beside it the case keeps
what only the ground truth knows: the Table 1 label of every branch, labelled from
the true parts it owns (:mod:`volcap.mgdb.autolabel`, as ``mgdb generate`` labels
its entries), the frame's true topology class, and, per branch, how many of its
skeleton voxels fall in each body part. With those counts the part-label accuracy
of *any* labelling (any model, any costs) is a sum, equal to what
:func:`volcap.evaluation.label_accuracy.label_counts` gives for the same labels.

Sources are capture directories with ground truth (synthetic captures, see
docs/formats.md) or BVH files, rendered on the fly through :mod:`synth`.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import networkx as nx
import numpy as np
from scipy.spatial import cKDTree

from synth.body import PART_NAMES, load_body
from synth.frames import iter_bvh_frames, render_frame
from synth.render import Renderer
from volcap.errors import VolcapError
from volcap.evaluation.label_accuracy import NEAREST_PART_VOXELS, junction_zone_mask
from volcap.evaluation.view import joints_in_view
from volcap.hull.cameras import studio8
from volcap.hull.carving import Carver
from volcap.io.capture import open_capture, parse_frames
from volcap.labels import LABELS
from volcap.mgdb.autolabel import ground_truth_labels, ground_truth_topology
from volcap.pipeline import (
    PipelineConfig,
    carve_hull,
    junction_records,
    skeleton_stages,
    views_at_image_border,
)

__all__ = [
    "CaseConfig",
    "FrameCase",
    "SourceError",
    "case_from_masks",
    "iter_bvh_cases",
    "iter_capture_cases",
    "iter_cases",
    "part_histograms",
    "score_labels",
]


class SourceError(VolcapError):
    """A SOURCE that is neither a capture with ground truth nor a BVH file."""


@dataclass(frozen=True)
class CaseConfig:
    """How frames are turned into cases.

    Attributes
    ----------
    pitch : float
        Voxel edge, metres (the pipeline's default, paper section 3.1).
    prune : bool
        Spur pruning, as ``volcap estimate`` and ``mgdb generate`` (default on).
    max_border_views : int
        Without ground-truth joints, a frame whose silhouette reaches the image border
        in more views than this is *outside the common field of view*: with 8 cameras
        and the pipeline's ``min_views = 6``, a body part outside 3 or more views is
        carved away, so the frame measures the studio, not the database. With joints,
        the rule is ``volcap eval``'s (:func:`volcap.evaluation.view.joints_in_view`),
        so that both tools score the same frames.
    """

    pitch: float = 0.02
    prune: bool = True
    max_border_views: int = 2


@dataclass(frozen=True, eq=False)
class FrameCase:
    """One ground-truth frame ready to be matched.

    Attributes
    ----------
    source : str
        Capture directory or BVH file.
    frame : int
    graph : networkx.Graph or None
        Skeleton graph of the pipeline (None when the frame failed).
    part_hist : dict node -> (n_parts,) int ndarray
        Skeleton voxels of each branch per ground-truth part (outside junction balls,
        unknown voxels left out: the counting of ``volcap eval``).
    part_names : tuple of str
    gt_labels : dict node -> label
        Labels from the true parts (section 2.3.2b auto-labelling).
    gt_topology : str or None
    border_views : tuple of int
        Views whose silhouette reaches the image border.
    in_view : bool
        The body is inside the studio's common field of view (:class:`CaseConfig`).
    error : str or None
        Why the frame has no graph.
    gt_joints : dict str -> (3,) ndarray
        Ground-truth joints, world metres (``synth`` names, person's left/right).
    """

    source: str
    frame: int
    graph: nx.Graph | None
    part_hist: dict
    part_names: tuple
    gt_labels: dict
    gt_topology: str | None
    border_views: tuple = ()
    in_view: bool = True
    error: str | None = None
    gt_joints: dict = field(default_factory=dict)

    @property
    def name(self) -> str:
        return f"{Path(self.source).name}:{self.frame}"

    @property
    def total(self) -> int:
        """Scored skeleton voxels of the frame."""
        return int(sum(int(h.sum()) for h in self.part_hist.values()))


def _points_parts(points: np.ndarray, gt_volume, parts: np.ndarray, inside: np.ndarray,
                  tree) -> np.ndarray:
    """Ground-truth part at each point; nearest body voxel within the evaluation's radius."""
    ijk = gt_volume.world_to_index(points)
    in_grid = np.all((ijk >= 0) & (ijk < np.array(gt_volume.shape)), axis=1)
    out = np.full(len(points), -1, np.int64)
    g = ijk[in_grid]
    hit = inside[g[:, 0], g[:, 1], g[:, 2]]
    out[np.flatnonzero(in_grid)[hit]] = parts[g[hit, 0], g[hit, 1], g[hit, 2]]
    miss = np.flatnonzero(out < 0)
    if len(miss) and tree is not None:
        d, j = tree.query(ijk[miss], distance_upper_bound=NEAREST_PART_VOXELS + 1e-9)
        ok = np.isfinite(d)
        near = tree.data[j[ok]].astype(np.int64)
        out[miss[ok]] = parts[near[:, 0], near[:, 1], near[:, 2]]
    return out


def part_histograms(graph: nx.Graph, gt_volume, gt_parts: np.ndarray, n_parts: int, *,
                    junctions: Sequence[Mapping] | None = None) -> dict:
    """Skeleton voxels of every branch per ground-truth part (section 3.2 scoring).

    Parameters
    ----------
    graph : networkx.Graph
        Nodes carry ``points_m`` ((n, 3) metres).
    gt_volume : volcap.volume.Volume
    gt_parts : int ndarray
        Part index per GT voxel, -1 outside.
    n_parts : int
    junctions : sequence of mapping, optional
        RESULT.json junction records; points inside their balls are not scored.

    Returns
    -------
    dict node -> (n_parts,) int64 ndarray
    """
    parts = np.asarray(gt_parts)
    inside = gt_volume.occupancy & (parts >= 0)
    idx = np.argwhere(inside)
    tree = cKDTree(idx) if len(idx) else None
    out = {}
    for n, d in graph.nodes(data=True):
        pts = np.asarray(d.get("points_m", ()), float).reshape(-1, 3)
        if junctions:
            pts = pts[~junction_zone_mask(pts, junctions)]
        p = _points_parts(pts, gt_volume, parts, inside, tree) if len(pts) else np.zeros(0, int)
        out[n] = np.bincount(p[p >= 0], minlength=n_parts)[:n_parts].astype(np.int64)
    return out


def score_labels(case: FrameCase, labels: Mapping) -> int:
    """Skeleton voxels of ``case`` whose label covers their true part (Table 1 covers)."""
    correct = 0
    names = case.part_names
    for n, h in case.part_hist.items():
        lab = labels.get(n)
        if lab not in LABELS:
            continue
        covers = LABELS[lab].covers
        correct += int(sum(int(h[i]) for i, p in enumerate(names) if p in covers))
    return correct


def case_from_masks(source: str, frame: int, masks, carver, gt_volume, gt_parts, part_names,
                    config: CaseConfig = CaseConfig(), gt_joints=None) -> FrameCase:
    """Carve, thin and auto-label one frame (never raises for a bad frame)."""
    joints = {k: np.asarray(v, float) for k, v in (gt_joints or {}).items()}
    border = tuple(views_at_image_border(masks))
    in_view = (joints_in_view(joints, carver.rig) if joints
               else len(border) <= config.max_border_views)
    names = tuple(part_names)
    try:
        pc = PipelineConfig(pitch=config.pitch, prune=config.prune)
        hull = carve_hull(carver, masks, pc)
        if hull.n_voxels == 0:
            raise RuntimeError("empty visual hull")
        res = skeleton_stages(hull, pc)
        labels = ground_truth_labels(res.skeleton, res.graph, gt_volume, gt_parts, names)
        hist = part_histograms(res.graph, gt_volume, gt_parts, len(names),
                               junctions=junction_records(res.skeleton))
        return FrameCase(str(source), int(frame), res.graph, hist, names, labels,
                         ground_truth_topology(res.graph, labels), border, in_view,
                         gt_joints=joints)
    except Exception as exc:  # one bad frame is reported, not fatal
        return FrameCase(str(source), int(frame), None, {}, names, {}, None, border, in_view,
                         f"{type(exc).__name__}: {exc}", joints)


def iter_capture_cases(capture_dir, frames: str = "all",
                       config: CaseConfig = CaseConfig()) -> Iterator[FrameCase]:
    """Cases of the frames of a capture directory with ground truth (``gt/``)."""
    cap = open_capture(capture_dir)
    sel = parse_frames(frames, cap.frames)
    with_gt = [f for f in sel if cap.has_gt(f)]
    if not with_gt:
        raise SourceError(f"{capture_dir}: no selected frame has ground truth (gt/); "
                          "coverage needs synthetic captures or BVH files")
    carver = Carver(cap.rig, pitch=config.pitch)
    for f in with_gt:
        vol, parts, names = cap.gt_volume(f)
        yield case_from_masks(str(capture_dir), f, cap.masks(f), carver, vol, parts, names, config,
                              cap.gt(f).get("joints"))


def iter_bvh_cases(path, frames: str | None = None, *, height_scale: float = 1.0,
                   thickness_scale: float = 1.0, recentre: bool = True, name_map=None,
                   config: CaseConfig = CaseConfig()) -> Iterator[FrameCase]:
    """Cases of BVH frames rendered on the fly on one body shape (as ``synth render``)."""
    body = load_body(height_scale=float(height_scale), thickness_scale=float(thickness_scale))
    rig = studio8()
    carver = Carver(rig, pitch=config.pitch)
    with Renderer(rig) as renderer:
        for item in iter_bvh_frames(path, frames, body=body, center=recentre, name_map=name_map):
            fr = render_frame(renderer, body, item.rotations, root_translation=item.root_translation,
                              root_rotation=item.root_rotation, pitch=config.pitch, name=item.name)
            yield case_from_masks(str(path), item.frame_index, fr.masks, carver, fr.volume,
                                  fr.parts, PART_NAMES, config, fr.joints)


def iter_cases(sources: Iterable, frames: str | None = None, *, height_scale: float = 1.0,
               thickness_scale: float = 1.0, recentre: bool = True, name_map=None,
               config: CaseConfig = CaseConfig()) -> Iterator[FrameCase]:
    """Cases of every SOURCE: capture directories or ``.bvh`` files.

    ``frames`` selects frames in each source (``START:STOP:STEP`` or a list; None =
    every frame of a capture, every 60th of a BVH clip, 0.5 s at 120 Hz).
    """
    for src in sources:
        p = Path(src)
        if p.is_dir():
            yield from iter_capture_cases(p, frames or "all", config)
        elif p.is_file() and p.suffix.lower() == ".bvh":
            yield from iter_bvh_cases(p, frames or "0:-1:60", height_scale=height_scale,
                                      thickness_scale=thickness_scale, recentre=recentre,
                                      name_map=name_map, config=config)
        elif not p.exists():
            raise SourceError(f"{src}: no such capture directory or BVH file")
        else:
            raise SourceError(f"{src}: expected a capture directory or a .bvh file")
