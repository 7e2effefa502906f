"""Accuracy and speed of an estimate against synthetic ground truth (paper 3, ``volcap eval``).

The paper evaluates by eye (section 3.2, Fig. 9 and 10: "correctly labelled"). With
synthetic captures we can measure what it shows:

* **topology** - the matched model's topology class equals the frame's ground-truth class;
* **part labels** - the share of skeleton voxels whose predicted label (Table 1) *covers*
  the ground-truth body part of the volume at that voxel (composite labels such as
  ``BODY_ARM`` cover several parts, ``UNLABELED`` covers none);
* **joints** - per-joint error (mm), MPJPE, and the extremity error (head top, hands, feet)
  that Bakken & Hilton (2012) report for the same family of methods; limbs named by side
  are scored by name (and their side checked), A/B limb instances are matched to the
  person's L/R by the assignment of least error (:mod:`volcap.evaluation.joints`);
* **completeness** - the share of frames with all 16 canonical joints (and all 20, when
  wrists and ankles are estimated);
* **speed** - per-stage median and 95th percentile, frames per second.

:func:`evaluate_frame` scores one RESULT.json frame record; :func:`evaluate` a whole
RESULT.json against a capture directory's ``gt/``. Frames whose body is outside the
common field of view (:func:`volcap.evaluation.view.joints_in_view`) are reported apart
and not scored.

References
----------
.. [1] R. A. Bakken and A. Hilton, "Real-time pose estimation using tree structures built
   from skeletonised volume sequences", VISAPP 2012.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from volcap.evaluation.joints import (AB_OPTIMAL, ALL_JOINTS, BY_NAME, CANONICAL_JOINTS,
                                      EXTREMITIES, LIMB_KINDS, WRISTS_ANKLES, assign_sides,
                                      score_joints)
from volcap.evaluation.label_accuracy import label_counts
from volcap.evaluation.timings import timing_stats
from volcap.evaluation.view import joints_in_view
from volcap.io.capture import open_capture
from volcap.io.jsonsafe import json_safe
from volcap.labels import canonical_topology

__all__ = ["FrameMetrics", "Report", "ESTIMATE_JOINTS", "ALL_JOINTS", "EXTREMITIES", "LIMB_KINDS",
           "assign_sides", "timing_stats", "evaluate_frame",
           "summarise", "evaluate", "load_result"]

#: The 16 joints every estimate mode gives (:data:`volcap.evaluation.joints.CANONICAL_JOINTS`).
ESTIMATE_JOINTS: tuple[str, ...] = CANONICAL_JOINTS
#: An extremity further than this from the truth fails the frame (metres).
EXTREMITY_TOLERANCE_M = 0.10
#: Accuracy and speed targets of the toolkit (docs/evaluation.md, *Floors*):
#: metric key in the summary -> (comparison, value).
FLOORS = {
    "topology_rate": (">=", 0.90),
    "label_accuracy": (">=", 0.90),
    "extremity_mean_mm": ("<=", 50.0),
    "fps_median": (">=", 30.0),
}


@dataclass(frozen=True)
class FrameMetrics:
    """Scores of one frame.

    Attributes
    ----------
    frame : int
    pose : str or None
        Ground-truth pose name (the per-pose breakdown groups on it).
    topology_pred, topology_gt : str or None
    topology_correct : bool or None
        ``None`` when the ground truth has no topology class (excluded from the rate).
    label_correct, label_total, label_unknown : int
        Skeleton voxels (per branch point) whose label covers the GT part, voxels with a
        known GT part, and voxels with no GT voxel within 3 voxels (not in ``label_total``).
    joint_errors_mm : dict
        GT joint name -> Euclidean error in millimetres, for joints estimated.
    joints_missing : tuple of str
        GT joints in :data:`ESTIMATE_JOINTS` (the 16) that the estimate did not give.
    wrists_ankles_missing : tuple of str
        GT wrists and ankles the estimate did not give.
    assignment : dict
        Estimate joint name -> GT joint name used.
    naming : dict
        Limb kind -> ``"by name"`` or ``"A/B-optimal"`` (how it was scored).
    sides_right : dict
        Limb named by side (``arm_l`` ...) -> whether its side is right.
    in_view : bool or None
        Every GT joint inside every camera's image; ``None`` = not known (no rig).
        Frames with ``False`` are reported apart and not scored.
    gt_version : int
        The ground truth's ``gt_version`` (1 when absent: head_top = the Head bone's tail).
    unmatched_joints : tuple of str
        Estimate joints with no GT counterpart (not scored).
    extremities_ok : bool
        All five extremities estimated and within 10 cm.
    timings_ms : dict
    error : str or None
        The estimate's ``error`` field for a failed frame.
    """

    frame: int
    pose: str | None = None
    topology_pred: str | None = None
    topology_gt: str | None = None
    topology_correct: bool | None = None
    label_correct: int = 0
    label_total: int = 0
    label_unknown: int = 0
    branch_correct: int = 0
    branch_total: int = 0
    joint_errors_mm: dict = field(default_factory=dict)
    joints_missing: tuple = ()
    wrists_ankles_missing: tuple = ()
    assignment: dict = field(default_factory=dict)
    naming: dict = field(default_factory=dict)
    sides_right: dict = field(default_factory=dict)
    unmatched_joints: tuple = ()
    extremities_ok: bool = False
    timings_ms: dict = field(default_factory=dict)
    error: str | None = None
    in_view: bool | None = None
    gt_version: int = 1

    @property
    def label_accuracy(self) -> float | None:
        return self.label_correct / self.label_total if self.label_total else None

    @property
    def mpjpe_mm(self) -> float | None:
        """Mean error over the 16 canonical joints given."""
        e = [v for k, v in self.joint_errors_mm.items() if k in CANONICAL_JOINTS]
        return float(np.mean(e)) if e else None

    @property
    def frame_naming(self) -> str | None:
        """``"by name"``, ``"A/B-optimal"``, ``"mixed"`` (one kind each) or None (no limbs)."""
        modes = set(self.naming.values())
        return None if not modes else modes.pop() if len(modes) == 1 else "mixed"

    @property
    def all_16(self) -> bool:
        """Estimated, with all 16 canonical joints."""
        return self.error is None and not self.joints_missing

    @property
    def all_20(self) -> bool:
        """Estimated, with all 20 joints (wrists and ankles too)."""
        return self.all_16 and not self.wrists_ankles_missing

    @property
    def has_wrists_ankles(self) -> bool:
        return any(k in WRISTS_ANKLES for k in self.joint_errors_mm)

    @property
    def extremity_errors_mm(self) -> dict:
        return {k: v for k, v in self.joint_errors_mm.items() if k in EXTREMITIES}

    def to_dict(self) -> dict:
        d = asdict(self)
        for k in ("joints_missing", "wrists_ankles_missing", "unmatched_joints"):
            d[k] = list(getattr(self, k))
        d.update(label_accuracy=self.label_accuracy, mpjpe_mm=self.mpjpe_mm,
                 frame_naming=self.frame_naming)
        return d


# --- joints ---------------------------------------------------------------------------

def _vec(p, where: str) -> np.ndarray:
    try:
        v = np.asarray(p, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        v = np.empty(0)
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise ValueError(f"{where}: expected 3 finite numbers (metres), got {p!r}")
    return v


# --- one frame ------------------------------------------------------------------------

def evaluate_frame(result_frame: Mapping, gt: Mapping, gt_volume=None, gt_parts=None,
                   part_names: Sequence[str] = (), cameras=None) -> FrameMetrics:
    """Score one RESULT.json frame record against its ground truth.

    Parameters
    ----------
    result_frame : mapping
        A ``frames[i]`` record of RESULT.json (``frame``, ``topology``, ``branches``,
        ``joints``, ``timings_ms``, ``error`` ...).
    gt : mapping
        The frame's ``gt/`` JSON: ``joints`` (GT names -> metres), ``pose``, ``topology``.
    gt_volume : volcap.volume.Volume, optional
        Ground-truth voxels; without it (or ``gt_parts``) labels are not scored.
    gt_parts : int ndarray, optional
        Part index per voxel, ``-1`` outside.
    part_names : sequence of str
    cameras : sequence of volcap.hull.cameras.Camera, optional
        The capture's rig, for :attr:`FrameMetrics.in_view`; without it ``in_view``
        is None (the frame is scored).

    Returns
    -------
    FrameMetrics
    """
    frame = int(result_frame.get("frame", -1))
    where = f"frame {frame}"
    gt_joints = {k: _vec(v, f"{where}: gt joints: {k}") for k, v in (gt.get("joints") or {}).items()}
    topo_gt = canonical_topology(gt.get("topology"))
    error = result_frame.get("error")
    pred = canonical_topology(result_frame.get("topology"))
    topo_ok = None if topo_gt is None else (error is None and pred == topo_gt)
    in_view = None if cameras is None else joints_in_view(gt_joints, cameras)
    common = dict(frame=frame, pose=gt.get("pose"), topology_pred=pred, topology_gt=topo_gt,
                  topology_correct=topo_ok, timings_ms=dict(result_frame.get("timings_ms") or {}),
                  in_view=in_view, gt_version=int(gt.get("gt_version") or 1))
    expected = tuple(n for n in ESTIMATE_JOINTS if n in gt_joints)
    expected_wa = tuple(n for n in WRISTS_ANKLES if n in gt_joints)
    if error is not None:
        return FrameMetrics(**common, joints_missing=expected, wrists_ankles_missing=expected_wa,
                            error=str(error))

    est = {k: _vec(v, f"{where}: joints: {k}") for k, v in (result_frame.get("joints") or {}).items()}
    try:
        scores = score_joints(est, gt_joints)
    except ValueError as exc:
        raise ValueError(f"{where}: {exc}") from None
    errors = scores.errors_mm
    missing = tuple(n for n in expected if n not in errors)
    ext_ok = all(n in errors and errors[n] <= EXTREMITY_TOLERANCE_M * 1000.0
                 for n in EXTREMITIES)

    c = t = u = 0
    per_branch: list[bool] = []
    if gt_volume is not None and gt_parts is not None:
        c, t, u = label_counts(result_frame.get("branches") or [], gt_volume, gt_parts,
                               part_names, junctions=result_frame.get("junctions"),
                               _branch_out=per_branch)
    return FrameMetrics(**common, label_correct=c, label_total=t, label_unknown=u,
                        branch_correct=sum(per_branch), branch_total=len(per_branch),
                        joint_errors_mm=errors, joints_missing=missing,
                        wrists_ankles_missing=tuple(n for n in expected_wa if n not in errors),
                        assignment=scores.assignment, naming=scores.naming,
                        sides_right=scores.sides_right, extremities_ok=ext_ok,
                        unmatched_joints=scores.unmatched)


# --- aggregation ----------------------------------------------------------------------

def _mean(xs):
    xs = list(xs)
    return float(np.mean(xs)) if xs else None


def _group(frames: Sequence[FrameMetrics]) -> dict:
    topo = [f for f in frames if f.topology_correct is not None]
    lab_c = sum(f.label_correct for f in frames)
    lab_t = sum(f.label_total for f in frames)
    errs = [e for f in frames for k, e in f.joint_errors_mm.items() if k in CANONICAL_JOINTS]
    ext = [e for f in frames for e in f.extremity_errors_mm.values()]
    sides = [ok for f in frames for ok in f.sides_right.values()]
    with_wa = any(f.has_wrists_ankles for f in frames)

    def mpjpe_of(naming):
        return _mean(e for f in frames if f.frame_naming == naming
                     for k, e in f.joint_errors_mm.items() if k in CANONICAL_JOINTS)

    def share(xs):
        xs = list(xs)
        return sum(xs) / len(xs) if xs else None

    return {
        "n_frames": len(frames),
        "n_estimated": sum(f.error is None for f in frames),
        "n_failed": sum(f.error is not None for f in frames),
        "topology_rate": (sum(f.topology_correct for f in topo) / len(topo)) if topo else None,
        "topology_evaluated": len(topo),
        "topology_no_gt": len(frames) - len(topo),
        "label_accuracy": lab_c / lab_t if lab_t else None,
        "label_voxels": lab_t,
        "label_unknown_voxels": sum(f.label_unknown for f in frames),
        "branch_label_accuracy": (sum(f.branch_correct for f in frames)
                                  / max(1, sum(f.branch_total for f in frames)))
        if any(f.branch_total for f in frames) else None,
        "mpjpe_mm": _mean(errs),
        "mpjpe_all_mm": _mean(e for f in frames for e in f.joint_errors_mm.values()),
        "mpjpe_by_name_mm": mpjpe_of(BY_NAME),
        "mpjpe_ab_optimal_mm": mpjpe_of(AB_OPTIMAL),
        "frames_by_name": sum(f.frame_naming == BY_NAME for f in frames),
        "frames_ab_optimal": sum(f.frame_naming == AB_OPTIMAL for f in frames),
        "frames_mixed_naming": sum(f.frame_naming == "mixed" for f in frames),
        "side_right_rate": share(sides),
        "side_limbs": len(sides),
        "all_joints_16": share(f.all_16 for f in frames),
        "all_joints_20": share(f.all_20 for f in frames) if with_wa else None,
        "unmatched_joints": sum(len(f.unmatched_joints) for f in frames),
        "extremity_mean_mm": _mean(ext),
        "extremity_median_mm": float(np.median(ext)) if ext else None,
        "extremities_within_10cm": (sum(f.extremities_ok for f in frames) / len(frames))
        if frames else None,
    }


def summarise(frames: Sequence[FrameMetrics]) -> dict:
    """Aggregate frame metrics: overall, per joint, per pose, timings, failures, floors.

    Rates pool over frames (topology, extremities-within-10 cm, all joints; failed frames
    count as failures) or over voxels and joints (label accuracy, MPJPE, extremity error).
    Frames whose ``in_view`` is False are left out of everything but the timings and
    the errors, and summarised apart under ``out_of_view``.
    """
    all_frames = list(frames)
    outside = [f for f in all_frames if f.in_view is False]
    frames = [f for f in all_frames if f.in_view is not False]
    summary = _group(frames)
    summary["n_out_of_view"] = len(outside)
    summary["gt_version"] = min((f.gt_version for f in all_frames), default=None)
    out_of_view = {"frames": [f.frame for f in outside],
                   "summary": _group(outside) if outside else None}
    with_wa = any(f.has_wrists_ankles for f in frames)
    per_joint = {}
    names = sorted({n for f in frames for n in f.joint_errors_mm} | set(ESTIMATE_JOINTS),
                   key=lambda n: (ALL_JOINTS.index(n) if n in ALL_JOINTS else 99, n))
    for n in names:
        e = [f.joint_errors_mm[n] for f in frames if n in f.joint_errors_mm]
        miss = sum(n in f.joints_missing or (with_wa and n in f.wrists_ankles_missing)
                   for f in frames)
        if e or miss:
            per_joint[n] = {"mean_mm": _mean(e), "median_mm": float(np.median(e)) if e else None,
                            "max_mm": float(np.max(e)) if e else None,
                            "n": len(e), "missing": miss}
    per_pose = {}
    poses = sorted({f.pose for f in frames if f.pose is not None})
    for p in poses + ([None] if any(f.pose is None for f in frames) else []):
        fs = [f for f in frames if f.pose == p]
        g = _group(fs)
        g["topology_failures"] = [
            {"frame": f.frame, "predicted": f.topology_pred, "truth": f.topology_gt,
             **({"error": f.error} if f.error else {})}
            for f in fs if f.topology_correct is False]
        per_pose[p if p is not None else "(none)"] = g
    # Speed is measured on work done: a failed frame's partial timings are not a frame
    # rate, and with no frame estimated there is no fps (the floor is n/a, never met).
    timings = timing_stats([f.timings_ms for f in all_frames if f.error is None])
    summary.update(fps_median=timings["fps_median"], fps_mean=timings["fps_mean"])
    floors = {}
    for key, (op, value) in FLOORS.items():
        got = summary.get(key)
        met = None if got is None else (got >= value if op == ">=" else got <= value)
        floors[key] = {"value": got, "floor": f"{op} {value:g}", "met": met}
    return {"summary": summary, "per_joint": per_joint, "per_pose": per_pose,
            "timings": timings, "floors": floors, "out_of_view": out_of_view,
            "errors": [{"frame": f.frame, "error": f.error} for f in all_frames if f.error]}


@dataclass(frozen=True)
class Report:
    """Evaluation of one RESULT.json; :meth:`to_json` is what ``volcap eval --out`` writes."""

    capture: str
    result: str
    frames: tuple
    summary: dict
    per_joint: dict
    per_pose: dict
    timings: dict
    floors: dict
    errors: list
    skipped: dict = field(default_factory=dict)
    out_of_view: dict = field(default_factory=dict)

    @classmethod
    def from_frames(cls, frames: Sequence[FrameMetrics], *, capture: str = "", result: str = "",
                    skipped: Mapping | None = None) -> "Report":
        return cls(capture=str(capture), result=str(result), frames=tuple(frames),
                   skipped=dict(skipped or {}), **summarise(frames))

    def to_dict(self) -> dict:
        return {"capture": self.capture, "result": self.result, "summary": self.summary,
                "floors": self.floors, "per_pose": self.per_pose, "per_joint": self.per_joint,
                "timings": self.timings, "errors": self.errors, "skipped": self.skipped,
                "out_of_view": self.out_of_view,
                "frames": [f.to_dict() for f in self.frames]}

    def to_json(self, indent: int | None = 1) -> str:
        return json.dumps(json_safe(self.to_dict()), indent=indent)


# --- files ----------------------------------------------------------------------------

def load_result(path: str | Path) -> dict:
    """Read and check a RESULT.json (``volcap estimate`` output).

    Raises
    ------
    ValueError
        Naming the file and the problem (not JSON, no ``frames`` list, a frame without
        an integer ``frame``).
    FileNotFoundError
    """
    path = Path(path)
    if path.is_dir():
        raise ValueError(f"{path}: is a directory, expected a RESULT.json file")
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}: not valid JSON (line {exc.lineno}: {exc.msg})") from None
    except UnicodeDecodeError:
        raise ValueError(f"{path}: not a text file") from None
    if not isinstance(data, dict) or not isinstance(data.get("frames"), list):
        raise ValueError(f"{path}: frames: missing or not a list (not a RESULT.json?)")
    for i, fr in enumerate(data["frames"]):
        if not isinstance(fr, dict) or not isinstance(fr.get("frame"), int):
            raise ValueError(f"{path}: frames[{i}]: frame: missing or not an integer")
    return data


def _open_capture(capture_dir):
    return open_capture(capture_dir)


def evaluate(capture_dir: str | Path, result_json_path: str | Path, *, capture=None) -> Report:
    """Evaluate a RESULT.json against the ground truth of a capture directory.

    Parameters
    ----------
    capture_dir : path
        Capture directory with ``gt/`` (written by ``synth render``).
    result_json_path : path
        Output of ``volcap estimate``.
    capture : object, optional
        An opened capture (``has_gt(frame)``, ``gt(frame)``, ``gt_volume(frame)`` ->
        ``(Volume, parts, part_names)``, ``frames``); default
        ``volcap.io.capture.open_capture(capture_dir)``.

    Returns
    -------
    Report
        Frames with the body outside the common field of view (a GT joint outside a
        camera's image, :func:`volcap.evaluation.view.joints_in_view`) are in
        ``out_of_view``, not in the summary. Frames of the result without ground truth are skipped and counted in
        ``skipped["no_gt"]``; capture frames with ground truth absent from the result in
        ``skipped["not_estimated"]``.
    """
    result = load_result(result_json_path)
    if capture is None:
        if not Path(capture_dir).is_dir():
            raise ValueError(f"{capture_dir}: not a capture directory")
        capture = _open_capture(capture_dir)
    metrics, no_gt = [], []
    rig = getattr(capture, "rig", None)
    for fr in result["frames"]:
        f = fr["frame"]
        if not capture.has_gt(f):
            no_gt.append(f)
            continue
        gt = capture.gt(f)
        try:
            vol, parts, names = capture.gt_volume(f)
        except FileNotFoundError:
            vol = parts = None
            names = ()
        try:
            metrics.append(evaluate_frame(fr, gt, vol, parts, names, cameras=rig))
        except ValueError as exc:
            raise ValueError(f"{result_json_path}: {exc}") from None
    done = {fr["frame"] for fr in result["frames"]}
    not_est = [f for f in getattr(capture, "frames", ()) if f not in done and capture.has_gt(f)]
    return Report.from_frames(metrics, capture=str(capture_dir), result=str(result_json_path),
                              skipped={"no_gt": no_gt, "not_estimated": not_est})

