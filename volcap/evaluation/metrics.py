"""Accuracy and speed of an estimate against synthetic ground truth (paper 3, ``volcap eval``).

The paper evaluates by eye (section 3.2, Fig. 9 and 10: "correctly labelled"). With
synthetic captures we can measure what it shows:

* **topology** - the matched model's topology class equals the frame's ground-truth class;
* **part labels** - the share of skeleton voxels whose predicted label (Table 1) *covers*
  the ground-truth body part of the volume at that voxel (composite labels such as
  ``BODY_ARM`` cover several parts, ``UNLABELED`` covers none);
* **joints** - per-joint error (mm), MPJPE, and the extremity error (head top, hands, feet)
  that Bakken & Hilton (2012) report for the same family of methods, with the estimate's
  A/B limb instances matched to the person's L/R by the assignment of least error;
* **speed** - per-stage median and 95th percentile, frames per second.

:func:`evaluate_frame` scores one RESULT.json frame record; :func:`evaluate` a whole
RESULT.json against a capture directory's ``gt/``.

References
----------
.. [1] R. A. Bakken and A. Hilton, "Real-time pose estimation using tree structures built
   from skeletonised volume sequences", VISAPP 2012.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from volcap.evaluation.label_accuracy import label_counts
from volcap.io.capture import open_capture
from volcap.io.jsonsafe import json_safe
from volcap.labels import canonical_topology

__all__ = ["FrameMetrics", "Report", "ESTIMATE_JOINTS", "EXTREMITIES", "LIMB_KINDS",
           "assign_sides", "timing_stats", "evaluate_frame",
           "summarise", "evaluate", "load_result"]

#: Joints an estimate can give, under their ground-truth names (L/R). GT wrists and
#: ankles have no estimate counterpart (Table 1 splits limbs into 3 segments).
ESTIMATE_JOINTS: tuple[str, ...] = (
    "head_top", "neck", "chest", "pelvis",
    "shoulder_l", "shoulder_r", "elbow_l", "elbow_r", "hand_l", "hand_r",
    "hip_l", "hip_r", "knee_l", "knee_r", "foot_l", "foot_r",
)
#: Extremities as Bakken & Hilton report them (GT hand = fingertip, foot = toe tip).
EXTREMITIES: tuple[str, ...] = ("head_top", "hand_l", "hand_r", "foot_l", "foot_r")
#: Joints whose A/B instances are assigned to L/R together, per limb kind.
LIMB_KINDS: dict[str, tuple[str, ...]] = {
    "arm": ("shoulder", "elbow", "hand"),
    "leg": ("hip", "knee", "foot"),
}
#: An extremity further than this from the truth fails the frame (metres).
EXTREMITY_TOLERANCE_M = 0.10
#: Stages outside the compute path: image decoding is file I/O, not capture compute,
#: so it is reported beside the frame rate rather than in it.
IO_STAGES = ("decode",)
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
        GT joints in :data:`ESTIMATE_JOINTS` that the estimate did not give.
    assignment : dict
        Estimate joint name -> GT joint name used.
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
    assignment: dict = field(default_factory=dict)
    unmatched_joints: tuple = ()
    extremities_ok: bool = False
    timings_ms: dict = field(default_factory=dict)
    error: str | None = None

    @property
    def label_accuracy(self) -> float | None:
        return self.label_correct / self.label_total if self.label_total else None

    @property
    def mpjpe_mm(self) -> float | None:
        e = list(self.joint_errors_mm.values())
        return float(np.mean(e)) if e else None

    @property
    def extremity_errors_mm(self) -> dict:
        return {k: v for k, v in self.joint_errors_mm.items() if k in EXTREMITIES}

    def to_dict(self) -> dict:
        d = asdict(self)
        d["joints_missing"] = list(self.joints_missing)
        d["unmatched_joints"] = list(self.unmatched_joints)
        d.update(label_accuracy=self.label_accuracy, mpjpe_mm=self.mpjpe_mm)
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


def assign_sides(estimate: Mapping[str, Sequence[float]],
                 truth: Mapping[str, Sequence[float]]) -> dict[str, str]:
    """Map estimate joint names to ground-truth names, deciding A/B -> L/R.

    Per limb kind (:data:`LIMB_KINDS`: arms = shoulder, elbow, hand; legs = hip, knee,
    foot) the two instances are assigned jointly: of ``a->l, b->r`` and ``a->r, b->l`` the
    one with the smaller summed Euclidean error over the joints present in both wins
    (ties keep ``a->l``). Names already ending in ``_l``/``_r`` and unpaired names
    (``head_top``, ``chest`` ...) map to themselves.

    Parameters
    ----------
    estimate, truth : mapping name -> (3,) metres

    Returns
    -------
    dict
        Estimate name -> GT name, for every estimate name that has a GT counterpart.

    Raises
    ------
    ValueError
        If one limb kind mixes ``_a/_b`` and ``_l/_r`` names.
    """
    out: dict[str, str] = {}
    for name in estimate:
        if not name.endswith(("_a", "_b")) and name in truth:
            out[name] = name
    for kind, bases in LIMB_KINDS.items():
        ab = [n for n in estimate if n.endswith(("_a", "_b")) and n[:-2] in bases]
        if not ab:
            continue
        if any(n[:-2] in bases and n.endswith(("_l", "_r")) for n in estimate):
            raise ValueError(f"joints: {kind} joints mix _a/_b and _l/_r names "
                             f"({', '.join(sorted(n for n in estimate if n[:-2] in bases))})")
        best, best_cost = None, math.inf
        for a_side, b_side in (("l", "r"), ("r", "l")):
            side = {"a": a_side, "b": b_side}
            cand = {n: f"{n[:-2]}_{side[n[-1]]}" for n in ab}
            cost = sum(float(np.linalg.norm(np.asarray(estimate[n], float)
                                            - np.asarray(truth[g], float)))
                       for n, g in cand.items() if g in truth)
            if cost < best_cost - 1e-12:
                best, best_cost = cand, cost
        out.update({n: g for n, g in best.items() if g in truth})
    return out


# --- one frame ------------------------------------------------------------------------

def evaluate_frame(result_frame: Mapping, gt: Mapping, gt_volume=None, gt_parts=None,
                   part_names: Sequence[str] = ()) -> FrameMetrics:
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
    common = dict(frame=frame, pose=gt.get("pose"), topology_pred=pred, topology_gt=topo_gt,
                  topology_correct=topo_ok, timings_ms=dict(result_frame.get("timings_ms") or {}))
    expected = tuple(n for n in ESTIMATE_JOINTS if n in gt_joints)
    if error is not None:
        return FrameMetrics(**common, joints_missing=expected, error=str(error))

    est = {k: _vec(v, f"{where}: joints: {k}") for k, v in (result_frame.get("joints") or {}).items()}
    try:
        assignment = assign_sides(est, gt_joints)
    except ValueError as exc:
        raise ValueError(f"{where}: {exc}") from None
    errors = {g: float(np.linalg.norm(est[n] - gt_joints[g]) * 1000.0)
              for n, g in assignment.items()}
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
                        assignment=assignment, extremities_ok=ext_ok,
                        unmatched_joints=tuple(sorted(set(est) - set(assignment))))


# --- aggregation ----------------------------------------------------------------------

def _mean(xs):
    xs = list(xs)
    return float(np.mean(xs)) if xs else None


def _total_ms(t: Mapping) -> float:
    # The pipeline's "total" covers every compute stage; decoding is timed outside it.
    if "total" in t:
        return float(t["total"])
    return float(sum(v for k, v in t.items() if k not in IO_STAGES))


def timing_stats(timings: Sequence[Mapping[str, float]]) -> dict:
    """Median and 95th percentile per stage, and frames per second.

    Parameters
    ----------
    timings : sequence of mapping stage -> milliseconds
        The ``timings_ms`` of each frame. ``total`` (if present) is the compute time of
        the frame; otherwise the sum of the stages other than :data:`IO_STAGES`.

    Returns
    -------
    dict
        ``stages``: stage -> ``{"median_ms", "p95_ms", "n"}`` (over frames that have the
        stage); ``total``: the same for the per-frame total; ``fps_median`` =
        1000 / median total; ``fps_mean`` = frames * 1000 / summed total;
        ``fps_with_io_median``: as ``fps_median`` with decoding added.
    """
    timings = [t for t in timings if t]
    stages: dict[str, list[float]] = {}
    for t in timings:
        for k, v in t.items():
            stages.setdefault(k, []).append(float(v))

    def stat(xs):
        a = np.asarray(xs, float)
        return {"median_ms": float(np.median(a)), "p95_ms": float(np.percentile(a, 95)),
                "n": int(len(a))}

    totals = [_total_ms(t) for t in timings]
    with_io = [_total_ms(t) + sum(float(t.get(k, 0.0)) for k in IO_STAGES) for t in timings]
    out = {"stages": {k: stat(v) for k, v in stages.items() if k != "total"},
           "total": stat(totals) if totals else None,
           "fps_median": None, "fps_mean": None, "fps_with_io_median": None}
    if totals:
        med, s = float(np.median(totals)), float(np.sum(totals))
        out["fps_median"] = 1000.0 / med if med > 0 else None
        out["fps_mean"] = len(totals) * 1000.0 / s if s > 0 else None
        mio = float(np.median(with_io))
        out["fps_with_io_median"] = 1000.0 / mio if mio > 0 else None
    return out


def _group(frames: Sequence[FrameMetrics]) -> dict:
    topo = [f for f in frames if f.topology_correct is not None]
    lab_c = sum(f.label_correct for f in frames)
    lab_t = sum(f.label_total for f in frames)
    errs = [e for f in frames for e in f.joint_errors_mm.values()]
    ext = [e for f in frames for e in f.extremity_errors_mm.values()]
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
        "unmatched_joints": sum(len(f.unmatched_joints) for f in frames),
        "extremity_mean_mm": _mean(ext),
        "extremity_median_mm": float(np.median(ext)) if ext else None,
        "extremities_within_10cm": (sum(f.extremities_ok for f in frames) / len(frames))
        if frames else None,
    }


def summarise(frames: Sequence[FrameMetrics]) -> dict:
    """Aggregate frame metrics: overall, per joint, per pose, timings, failures, floors.

    Rates pool over frames (topology, extremities-within-10 cm; failed frames count as
    failures) or over voxels and joints (label accuracy, MPJPE, extremity error).
    """
    summary = _group(frames)
    per_joint = {}
    names = sorted({n for f in frames for n in f.joint_errors_mm} | set(ESTIMATE_JOINTS),
                   key=lambda n: (ESTIMATE_JOINTS.index(n) if n in ESTIMATE_JOINTS else 99, n))
    for n in names:
        e = [f.joint_errors_mm[n] for f in frames if n in f.joint_errors_mm]
        miss = sum(n in f.joints_missing for f in frames)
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
    timings = timing_stats([f.timings_ms for f in frames if f.error is None])
    summary.update(fps_median=timings["fps_median"], fps_mean=timings["fps_mean"])
    floors = {}
    for key, (op, value) in FLOORS.items():
        got = summary.get(key)
        met = None if got is None else (got >= value if op == ">=" else got <= value)
        floors[key] = {"value": got, "floor": f"{op} {value:g}", "met": met}
    return {"summary": summary, "per_joint": per_joint, "per_pose": per_pose,
            "timings": timings, "floors": floors,
            "errors": [{"frame": f.frame, "error": f.error} for f in frames if f.error]}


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

    @classmethod
    def from_frames(cls, frames: Sequence[FrameMetrics], *, capture: str = "", result: str = "",
                    skipped: Mapping | None = None) -> "Report":
        return cls(capture=str(capture), result=str(result), frames=tuple(frames),
                   skipped=dict(skipped or {}), **summarise(frames))

    def to_dict(self) -> dict:
        return {"capture": self.capture, "result": self.result, "summary": self.summary,
                "floors": self.floors, "per_pose": self.per_pose, "per_joint": self.per_joint,
                "timings": self.timings, "errors": self.errors, "skipped": self.skipped,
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
        Frames of the result without ground truth are skipped and counted in
        ``skipped["no_gt"]``; capture frames with ground truth absent from the result in
        ``skipped["not_estimated"]``.
    """
    result = load_result(result_json_path)
    if capture is None:
        if not Path(capture_dir).is_dir():
            raise ValueError(f"{capture_dir}: not a capture directory")
        capture = _open_capture(capture_dir)
    metrics, no_gt = [], []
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
            metrics.append(evaluate_frame(fr, gt, vol, parts, names))
        except ValueError as exc:
            raise ValueError(f"{result_json_path}: {exc}") from None
    done = {fr["frame"] for fr in result["frames"]}
    not_est = [f for f in getattr(capture, "frames", ()) if f not in done and capture.has_gt(f)]
    return Report.from_frames(metrics, capture=str(capture_dir), result=str(result_json_path),
                              skipped={"no_gt": no_gt, "not_estimated": not_est})

