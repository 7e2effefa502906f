"""Plain-text tables of a ``volcap eval`` report (summary with floors, per pose, per joint).

:func:`format_report` prints what :func:`volcap.evaluation.metrics.evaluate` measured
(paper section 3; the last step of ``volcap eval``).
"""

from __future__ import annotations

from volcap.evaluation.label_accuracy import NEAREST_PART_VOXELS
from volcap.evaluation.metrics import Report

__all__ = ["format_report"]

def _f(x, fmt="{:.1f}", none="-"):
    return none if x is None else fmt.format(x)


def _pct(x):
    return _f(None if x is None else 100 * x, "{:.1f}%")


def _naming_line(s) -> str:
    parts = [f"{s.get(k, 0)} {name}" for k, name in (("frames_by_name", "with sides by name"),
                                                      ("frames_ab_optimal", "A/B-optimal"),
                                                      ("frames_mixed_naming", "mixed"))
             if s.get(k)]
    return "limb naming: " + (", ".join(parts) if parts else "no limb joints")


def format_report(report: Report) -> str:
    """Plain-text tables: summary with the accuracy floors, per pose, per joint, timings.

    The floors are :data:`volcap.evaluation.metrics.FLOORS` (docs/evaluation.md). Frames
    outside the common field of view get one line of their own after the per-joint table.
    """
    s = report.summary
    n_out = s.get("n_out_of_view", 0)
    lines = [f"volcap eval: {report.result} against {report.capture}",
             f"frames {s['n_frames']}: {s['n_estimated']} estimated, {s['n_failed']} failed"
             + "".join(f", {len(v)} {k.replace('_', ' ')}" for k, v in report.skipped.items() if v)
             + (f"; {n_out} more with the body outside the common field of view "
               f"({(report.out_of_view.get('summary') or {}).get('n_failed', 0)} failed), not scored"
                if n_out else ""),
             _naming_line(s),
             "", f"{'metric':<28}{'value':>12}  floor"]
    rows = [("topology correct", _pct(s["topology_rate"]), "topology_rate"),
            ("part-label accuracy", _pct(s["label_accuracy"]), "label_accuracy"),
            ("branch-label accuracy", _pct(s["branch_label_accuracy"]), None),
            ("MPJPE (mm), 16 joints", _f(s["mpjpe_mm"]), None),
            ("  sides by name", _f(s.get("mpjpe_by_name_mm")), None),
            ("  A/B-optimal", _f(s.get("mpjpe_ab_optimal_mm")), None),
            ("MPJPE (mm), all scored", _f(s.get("mpjpe_all_mm")), None),
            ("limbs with the right side", _pct(s.get("side_right_rate")), None),
            ("frames with all 16 joints", _pct(s.get("all_joints_16")), None),
            ("frames with all 20 joints", _pct(s.get("all_joints_20")), None),
            ("extremity error mean (mm)", _f(s["extremity_mean_mm"]), "extremity_mean_mm"),
            ("extremity error median (mm)", _f(s["extremity_median_mm"]), None),
            ("all extremities < 10 cm", _pct(s["extremities_within_10cm"]), None),
            ("fps (1000 / median total)", _f(s["fps_median"]), "fps_median"),
            ("fps (frames / summed total)", _f(s["fps_mean"]), None)]
    for name, val, key in rows:
        fl = report.floors.get(key) if key else None
        note = ""
        if fl:
            note = f"{fl['floor']}  " + {True: "met", False: "NOT MET", None: "n/a"}[fl["met"]]
        lines.append(f"{name:<28}{val:>12}  {note}")
    if s.get("gt_version") == 1:
        lines.append("(ground truth version 1: its head_top is the Head bone's tail, 2.5-3.3 cm from "
                     "the crown the estimate finds; re-render the capture for version 3)")
    if s.get("gt_version") in (1, 2):
        lines.append("(ground truth before version 3: frames retargeted from a BVH have the motion's "
                     "hip and shoulder girdles, 5-9 cm from the rig's joints; re-render BVH captures)")
    if s["topology_no_gt"]:
        lines.append(f"({s['topology_no_gt']} frames without a GT topology class excluded)")
    if s["unmatched_joints"]:
        lines.append(f"({s['unmatched_joints']} estimated joints have no GT counterpart; "
                     "see frames[].unmatched_joints)")
    if s["label_unknown_voxels"]:
        lines.append(f"({s['label_unknown_voxels']} skeleton voxels farther than "
                     f"{NEAREST_PART_VOXELS:g} voxels from the GT body: unknown part)")
    lines += ["", f"{'pose':<22}{'n':>4}{'topo':>8}{'labels':>8}{'MPJPE':>8}{'extr':>8}"
                  f"{'ok10':>7}  topology failures (predicted != truth)"]
    for pose, g in report.per_pose.items():
        fails = "; ".join(f"{x['frame']}: {x['predicted']} != {x['truth']}"
                          + (f" ({x['error']})" if 'error' in x else "")
                          for x in g["topology_failures"][:3])
        more = len(g["topology_failures"]) - 3
        fails += f"; +{more} more" if more > 0 else ""
        lines.append(f"{pose[:21]:<22}{g['n_frames']:>4}{_pct(g['topology_rate']):>8}"
                     f"{_pct(g['label_accuracy']):>8}{_f(g['mpjpe_mm']):>8}"
                     f"{_f(g['extremity_mean_mm']):>8}{_pct(g['extremities_within_10cm']):>7}  {fails}")
    lines += ["", f"{'joint':<14}{'mean mm':>9}{'median':>9}{'max':>9}{'n':>5}{'missing':>9}"]
    for n, j in report.per_joint.items():
        lines.append(f"{n:<14}{_f(j['mean_mm']):>9}{_f(j['median_mm']):>9}{_f(j['max_mm']):>9}"
                     f"{j['n']:>5}{j['missing']:>9}")
    oov = report.out_of_view or {}
    if oov.get("frames"):
        o = oov["summary"]
        lines += ["", f"out of view ({len(oov['frames'])} frames, not scored): "
                      f"MPJPE {_f(o['mpjpe_mm'])} mm, extremity mean {_f(o['extremity_mean_mm'])} mm, "
                      f"{o['n_failed']} failed; frames "
                      + ", ".join(str(f) for f in oov["frames"][:12])
                      + (" ..." if len(oov["frames"]) > 12 else "")]
    t = report.timings
    lines += ["", f"{'stage':<18}{'median ms':>11}{'p95 ms':>9}{'n':>5}"]
    for k, st in t["stages"].items():
        lines.append(f"{k:<18}{st['median_ms']:>11.2f}{st['p95_ms']:>9.2f}{st['n']:>5}")
    if t["total"]:
        lines.append(f"{'total (compute)':<18}{t['total']['median_ms']:>11.2f}"
                     f"{t['total']['p95_ms']:>9.2f}{t['total']['n']:>5}")
        lines.append(f"fps with decoding (median): {_f(t['fps_with_io_median'])}")
    if report.errors:
        lines += ["", f"failed frames ({len(report.errors)}):"]
        lines += [f"  frame {e['frame']}: {e['error']}" for e in report.errors[:20]]
        if len(report.errors) > 20:
            lines.append(f"  ... {len(report.errors) - 20} more in the JSON")
    return "\n".join(lines)
