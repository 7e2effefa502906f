"""Accuracy against synthetic ground truth on held-out data; writes docs/accuracy.md.

``python scripts/accuracy.py --write docs/accuracy.md`` renders, estimates with
the shipped MGDB and evaluates (``volcap eval``):

* the whole pose library on two body shapes the database was *not* generated from;
* every 20th frame of the CMU 131_01 walk (a motion the database never saw), on the
  default body.

The issue-6 floors are quoted beside the numbers; where a floor is not reached the
per-pose table says which poses fail and how (predicted vs true topology).

``--modes polyline,body`` estimates every set once per joint mode (``volcap estimate
--joints MODE``) on the same rendered frames and adds a table comparing the modes; each
RESULT.json's ``joint_mode`` key must name the mode asked for. The first run of every
set, the one the tables above the mode comparison report, is the paper's polyline mode
(``--joints polyline``), whatever ``volcap estimate``'s default.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

# Run as a script (python scripts/accuracy.py), not installed: the repository root
# goes first on sys.path so that volcap and synth import from this checkout.
REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))

#: The CMU trials that only measure (never generate entries or fit constants).
VALIDATION_DIR = REPO_ROOT / "synth" / "motion" / "cmu" / "validation"
#: Every 120th frame (1 s) from frame 30: frame 0 is the T pose the BVH conversion adds.
VALIDATION_FRAMES = "30::120"

#: The sets the issue's floors are on; the others are checks.
FLOOR_SETS = ("library_h104_t110", "library_h092_t125", "walk_every20")

SETS = {
    "library_h104_t110": dict(kind="library", height_scale=1.04, thickness_scale=1.10,
                              title="pose library, body height x1.04, thickness x1.10"),
    "library_h092_t125": dict(kind="library", height_scale=0.92, thickness_scale=1.25,
                              title="pose library, body height x0.92, thickness x1.25"),
    "walk_every20": dict(kind="bvh", frames="0:994:20", height_scale=1.0, thickness_scale=1.0,
                         title="CMU 131_01 walk, every 20th frame, default body"),
    # Not the sets: how far the walk's numbers carry to the frames between
    # and to a body shape the database was not built on.
    "walk_from10": dict(kind="bvh", frames="10:994:20", height_scale=1.0, thickness_scale=1.0,
                        title="CMU 131_01 walk, every 20th frame from frame 10, default body"),
    "walk_h104_t110": dict(kind="bvh", frames="0:994:20", height_scale=1.04,
                           thickness_scale=1.10,
                           title="CMU 131_01 walk, every 20th frame, body height x1.04, "
                                 "thickness x1.10"),
}


def validation_sets() -> dict:
    """One set per trial of ``synth/motion/cmu/validation`` on the default body."""
    return {f"val_{p.stem}": dict(kind="bvh", path=str(p), frames=VALIDATION_FRAMES,
                                  height_scale=1.0, thickness_scale=1.0,
                                  title=f"validation trial CMU {p.stem}, every 120th frame from 30, "
                                        f"default body")
            for p in sorted(VALIDATION_DIR.glob("*.bvh"))}


#: Prefix of the validation sets rendered with segmentation noise on the masks.
NOISY = "noisy_"


def noisy_validation_sets() -> dict:
    """The validation sets again, their masks with the documented default noise (seed 0)."""
    from synth.mask_noise import DEFAULT_LEVEL

    return {f"{NOISY}{k}": {**v, "mask_noise": DEFAULT_LEVEL,
                            "title": v["title"] + f", mask noise level {DEFAULT_LEVEL:g}"}
            for k, v in validation_sets().items()}


def _render_kw(spec: dict) -> dict:
    """``write_capture`` keywords of a set: body shape and mask noise."""
    from synth.mask_noise import noise_for_level

    level = spec.get("mask_noise")
    return dict(height_scale=spec["height_scale"], thickness_scale=spec["thickness_scale"],
                mask_noise=noise_for_level(level) if level else None)


def load(out: Path, sets=SETS) -> dict:
    """The metrics of an earlier ``run`` into ``out`` (``<set>_metrics.json``)."""
    missing = [k for k in sets if not (out / f"{k}_metrics.json").is_file()]
    if missing:
        raise SystemExit(f"{out}: no metrics for {', '.join(missing)}; run without --reuse first")
    return {k: json.loads((out / f"{k}_metrics.json").read_text()) for k in sets}


def run(out: Path, mgdb=None, sets=SETS) -> dict:
    from synth.bvh import default_bvh
    from synth.frames import iter_bvh_frames, iter_library_frames
    from volcap.hull.cameras import studio8
    from demo import run_set

    rig = studio8()
    results = {}
    for name, spec in sets.items():
        items = (iter_library_frames() if spec["kind"] == "library"
                 else iter_bvh_frames(spec.get("path") or default_bvh(), spec["frames"]))
        print(f"[accuracy] {spec['title']}", file=sys.stderr)
        results[name] = run_set(out, name, items, rig=rig, mgdb=mgdb, figures=False,
                                quiet=True, joints="polyline", **_render_kw(spec))
    return results


def _frame_metrics(metrics: dict) -> list:
    """The per-frame records of a ``volcap eval --out`` report, as FrameMetrics again."""
    from dataclasses import fields

    from volcap.evaluation.metrics import FrameMetrics

    names = {f.name for f in fields(FrameMetrics)}
    out = []
    for d in metrics.get("frames", []):
        kw = {k: v for k, v in d.items() if k in names}
        for k in ("joints_missing", "wrists_ankles_missing", "unmatched_joints"):
            if k in kw:
                kw[k] = tuple(kw[k])
        out.append(FrameMetrics(**kw))
    return out


def _fmt(value, fmt: str) -> str:
    """A table cell: ``fmt`` of the value, ``n/a`` when it was not measured."""
    return "n/a" if value is None else fmt.format(value)


def validation_row(metrics) -> dict:
    """The numbers the validation table reports, from one report or a list (pooled).

    Frames with the body outside the studio's common field of view are counted
    apart (``out_of_view``) and scored nowhere, as ``volcap eval`` does.
    """
    from volcap.evaluation.metrics import EXTREMITIES, summarise

    reports = metrics if isinstance(metrics, list) else [metrics]
    frames = [f for m in reports for f in _frame_metrics(m)]
    s = summarise(frames)["summary"] if frames else {}
    scored = [f for f in frames if f.in_view is not False]
    n = len(scored)
    return {"frames": n, "out_of_view": len(frames) - n,
            "all_extremities": (sum(f.error is None and not set(EXTREMITIES) & set(f.joints_missing)
                                    for f in scored) / n) if n else None,
            **{k: s.get(k) for k in ("all_joints_16", "extremity_mean_mm", "extremity_median_mm",
                                     "extremities_within_10cm", "mpjpe_mm", "label_accuracy",
                                     "topology_rate")}}


VALIDATION_COLUMNS = (("frames", "frames in view", "{:d}"), ("out_of_view", "out of view", "{:d}"),
                      ("all_extremities", "all 5 extremities", "{:.0%}"),
                      ("all_joints_16", "all 16 joints", "{:.0%}"),
                      ("extremity_mean_mm", "extremity mean mm", "{:.0f}"),
                      ("extremity_median_mm", "extremity median mm", "{:.0f}"),
                      ("extremities_within_10cm", "all 5 within 10 cm", "{:.0%}"),
                      ("mpjpe_mm", "MPJPE mm", "{:.0f}"), ("label_accuracy", "part labels", "{:.1%}"),
                      ("topology_rate", "topology", "{:.0%}"))


def validation_markdown(results: dict, before: dict | None = None) -> str:
    """Per-trial and pooled table of the validation sets; ``after (before)`` cells."""
    names = [k for k in results if k.startswith("val_")]
    if not names:
        return ""
    rows = {k[4:]: (validation_row(results[k]),
                    validation_row(before[k]) if before and k in before else None) for k in names}
    rows["all"] = (validation_row([results[k] for k in names]),
                   validation_row([before[k] for k in names if k in before]) if before else None)

    def cell(key, fmt, now, old):
        if now.get(key) is None:
            return "n/a"
        txt = fmt.format(now[key])
        if old is not None and old.get(key) is not None and key not in ("frames", "out_of_view"):
            txt += f" ({fmt.format(old[key])})"
        return txt

    head = "| trial | " + " | ".join(c[1] for c in VALIDATION_COLUMNS) + " |"
    lines = [head, "|---" + "|---:" * len(VALIDATION_COLUMNS) + "|"]
    for trial, (now, old) in rows.items():
        lines.append(f"| {'**all**' if trial == 'all' else trial} | "
                     + " | ".join(cell(k, f, now, old) for k, _, f in VALIDATION_COLUMNS) + " |")
    return "\n".join(lines) + "\n"


def estimate_has_joints_flag() -> bool:
    """Whether this checkout's ``volcap estimate`` takes ``--joints MODE``."""
    import contextlib
    import io

    from volcap.cli import main as volcap_main

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf), contextlib.redirect_stderr(io.StringIO()):
        try:
            volcap_main(["estimate", "--help"])
        except SystemExit:
            pass
    return "--joints" in buf.getvalue()


def run_modes(out: Path, modes, mgdb=None, sets=SETS) -> dict:
    """Every set rendered once, estimated and evaluated in each joint mode.

    Returns ``{mode: {set: metrics}}``; the metrics of set ``S`` in mode ``M`` are
    ``out/S_M_metrics.json``.
    """
    from synth.bvh import default_bvh
    from synth.frames import iter_bvh_frames, iter_library_frames, write_capture
    from volcap.cli import main as volcap_main
    from volcap.hull.cameras import studio8

    if not estimate_has_joints_flag():
        raise SystemExit("--modes: this checkout's `volcap estimate` has no --joints flag "
                         "(the body fit adds it); run without --modes")
    rig = studio8()
    results = {m: {} for m in modes}
    for name, spec in sets.items():
        cap = out / name
        if not (cap / "capture.yaml").exists():
            items = (iter_library_frames() if spec["kind"] == "library"
                     else iter_bvh_frames(spec.get("path") or default_bvh(), spec["frames"]))
            print(f"[accuracy] {spec['title']}", file=sys.stderr)
            write_capture(cap, list(items), rig=rig, progress=False, **_render_kw(spec))
        for mode in modes:
            result, metrics = out / f"{name}_{mode}_result.json", out / f"{name}_{mode}_metrics.json"
            args = ["estimate", str(cap), "--out", str(result), "--joints", mode, "--quiet"]
            if mgdb:
                args += ["--mgdb", str(mgdb)]
            if volcap_main(args) == 2:
                raise SystemExit(f"volcap estimate --joints {mode} refused {cap}")
            got = json.loads(result.read_text()).get("joint_mode")
            if got is not None and got != mode:
                raise SystemExit(f"{result}: joint_mode is {got!r}, asked for {mode!r}")
            if volcap_main(["eval", str(cap), str(result), "--out", str(metrics)]) == 2:
                raise SystemExit(f"volcap eval refused {result}")
            results[mode][name] = json.loads(metrics.read_text())
    return results


def tracked_sets(out: Path, modes, sets=SETS) -> dict:
    """``{mode: {set: bool}}``: whether ``volcap estimate`` tracked the set (its RESULT.json).

    The body mode tracks a capture with an ``fps`` whose frames are close enough
    (:func:`volcap.body.tracking.default_track`); synth writes the BVH's rate.
    """
    found = {}
    for mode in modes:
        for name in sets:
            path = out / (f"{name}_result.json" if mode == "polyline" else f"{name}_{mode}_result.json")
            if path.is_file():
                found.setdefault(mode, {})[name] = bool(json.loads(path.read_text()).get("tracked"))
    return found


#: Rows of the mode comparison: label, summary key, format.
MODE_ROWS = (("frames with all 16 joints", "all_joints_16", "{:.1%}"),
             ("frames with all 20 joints", "all_joints_20", "{:.1%}"),
             ("MPJPE, 16 joints (mm)", "mpjpe_mm", "{:.1f}"),
             ("MPJPE, sides by name (mm)", "mpjpe_by_name_mm", "{:.1f}"),
             ("MPJPE, A/B-optimal (mm)", "mpjpe_ab_optimal_mm", "{:.1f}"),
             ("limbs with the right side", "side_right_rate", "{:.1%}"),
             ("extremity error, mean (mm)", "extremity_mean_mm", "{:.1f}"),
             ("frames out of view (not scored)", "n_out_of_view", "{:d}"))


def modes_markdown(by_mode: dict, sets=SETS, tracked: dict | None = None) -> str:
    """One table per set: the joint modes side by side on the same frames."""
    from volcap.body.tracking import TrackParams

    out = ["## Joint modes on the same frames", "",
           "Each set estimated once per `volcap estimate --joints MODE` on the same rendered "
           "frames (`scripts/accuracy.py --modes`), each with its defaults. `polyline` is the "
           "paper's section 2.4 (A/B limbs, scored A/B-optimal), `body` the fitted body "
           "(sides named, scored by name); the body mode tracks a sequence whose capture has "
           f"a frame rate and frames at most {TrackParams().max_gap_s:g} s apart (`tracked` "
           "below).", ""]
    tracked = tracked or {}
    modes = list(by_mode)
    for name in sets:
        if not all(name in by_mode[m] for m in modes):
            continue
        out += [f"### {sets[name]['title']}", "", "| metric | " + " | ".join(modes) + " |",
                "|---" * (len(modes) + 1) + "|"]
        for label, key, fmt in MODE_ROWS:
            vals = []
            for m in modes:
                v = by_mode[m][name].get("summary", {}).get(key)
                vals.append(_fmt(v, fmt))
            out.append(f"| {label} | " + " | ".join(vals) + " |")
        if any(name in tracked.get(m, {}) for m in modes):
            out.append("| tracked | " + " | ".join(
                {True: "yes", False: "no", None: "n/a"}[tracked.get(m, {}).get(name)]
                for m in modes) + " |")
        out.append("")
    return "\n".join(out)


def match_times(reports) -> tuple:
    """Median and 99th percentile of the per-frame database query (``match``), ms."""
    t = [f.timings_ms["match"] for m in reports for f in _frame_metrics(m)
         if f.error is None and "match" in f.timings_ms]
    return (float(np.median(t)), float(np.percentile(t, 99))) if t else (None, None)


def validation_section(val: dict, before: dict | None) -> list:
    """Markdown lines of the validation trials: per trial and pooled, before in brackets."""
    if not val:
        return []
    med, p99 = match_times(list(val.values()))
    lines = ["## Validation trials (`synth/motion/cmu/validation/`)", "",
             f"Every 120th frame from frame 30 of each trial ({VALIDATION_FRAMES}), default body. "
             "Only frames with every ground-truth joint inside every camera's image are scored "
             "(`volcap eval`); a missing joint counts as missing, never as an error. These trials "
             "are never used to generate entries or fit constants.", ""]
    if before:
        lines += ["Cells read `now (before)`: before = the same frames estimated by the same code "
                  "with the first `--compare-mgdb` database (the previous shipped database: the "
                  "library poses only, 3,749 graphs).", ""]
    lines += [validation_markdown(val, before),
              "Issue floors on these frames: part labels >= 93 %, all 5 extremities >= 90 %, "
              "extremity error mean <= 50 mm, all 5 within 10 cm >= 70 %.", ""]
    if med is not None:
        lines += [f"Database query (`match` stage) on these frames: median {med:.1f} ms, "
                  f"99th percentile {p99:.1f} ms (this machine, while other work ran; the "
                  "benchmark's numbers are in docs/performance.md).", ""]
    return lines


#: Only with the two walk check sets in the run (they are not floors).
WALK_CHECKS = [
            "## How far the walk's numbers carry", "",
            "(Millimetres in this section's text are from ground truth version 2; the tables are "
            "this run's.)", "",
            "The issue's floors are on the first three sets. The last two are checks, not "
            "floors. `walk_from10` is the frames between the issue's (every 20th from frame "
            "10), on the same default body. `walk_h104_t110` is the issue's frames on the first "
            "library shape, a body the database was not built on. When this report was "
            "written, the walk's extremity error was 44.2 mm on the issue's frames, 51.4 mm on "
            "the frames between and 73.2 mm on the other body. The floor holds on the issue's "
            "frames. It just misses on the frames between, and it is far off on the other "
            "body. On the taller body in frames 860-980, the raised "
            "right hand reaches 1.8 m from the centre. Fewer than 6 cameras see it there, so "
            "it is not carved: the fingertip is 0.09-0.20 m from the nearest hull voxel, and "
            "hand_r is ~0.2 m off in each of those frames. In the crouch (frames 360-400) the "
            "edit path deletes a whole arm (frame 360: a 0.64 m branch with a free end) and "
            "gives ARM to a 0.25 m branch beside it, so that hand lands 0.4-0.7 m off.", "",
]


def markdown(results: dict, sets=SETS, *, before: dict | None = None, commit: str = "") -> str:
    from demo import summary_markdown

    val = {k: v for k, v in results.items() if k.startswith("val_")}
    results = {k: v for k, v in results.items() if not k.startswith(("val_", NOISY))}
    titles = {k: sets[k]["title"] for k in results}
    out = ["# Accuracy", "",
           "Generated by `python scripts/accuracy.py --write docs/accuracy.md`; do not edit by hand. "
           f"Numbers produced by commit `{commit or source_commit()}`.",
           "All inputs are held out: the shipped MGDB (`mgdb/`, `make mgdb`, docs/mgdb-format.md) was "
           "generated from the pose library, 3 jittered variants of each pose (10 degrees per joint "
           "angle) and mixed poses (`mgdb generate --mix`) on body shapes height x{0.95, 1.0, 1.08} "
           "and thickness x{1.0, 1.2, 1.35}, and from frames of the 17 CMU `train/` trials on three "
           "shapes (x1/x1, x0.95/x1.35, x1.08/x1.2). The library sets below use other shapes; the "
           "walk (131_01) and the validation trials are motions the database never saw. Only frames "
           "with every ground-truth joint inside every camera's image are scored (`volcap eval`, "
           "docs/evaluation.md; the others are counted as out of view). Ground truth is version 3: "
           "head_top is the crown of the skin (docs/joints.md), and frames retargeted from a BVH keep "
           "the rig's own hip and shoulder girdles (docs/synth-body.md; version 2 had moved the CMU "
           "bodies' hips and shoulders by 5-9 cm), so numbers differ from reports made against "
           "earlier versions. Metrics are "
           "those of `volcap eval`: topology = "
           "the matched model's topology class equals the frame's ground-truth class; part labels = "
           "share of skeleton voxels (outside junction balls) whose label covers the true part; joints "
           "in mm, extremities = head_top, hands (fingertips), feet (toe tips).", ""]
    for k, t in titles.items():
        out.append(f"* `{k}`: {t}")
    out += ["", summary_markdown(results),
            "Issue 6 floors: topology >= 90 %, part labels >= 90 %, extremity error <= 50 mm mean, "
            ">= 30 frames per second. `n/a`: not measured.", "",
            *validation_section(val, before),
            "## What each change bought", "",
            "Recorded during development on the same three frame sets, each row adding one change "
            "to the one above (topology / part labels / extremity error mean, per set: library A, "
            "library B, walk). This script does not re-measure these rows; the table above is "
            "this run's:", "",
            "| change | topology % | part labels % | extremity mm |", "|---|---|---|---|",
            "| library poses + 3 jittered variants (922 graphs) | 89.7 / 100 / 20 | 92.2 / 92.2 / 91.8 | "
            "44.5 / 49.7 / 68.1 |",
            "| LOWBODY counted as BODY in topology classes | 96.6 / 100 / 20 | same | same |",
            "| + upper body x legs mixes (1,919 graphs) | 100 / 100 / 24 | 92.2 / 92.2 / 92.4 | "
            "44.5 / 49.7 / 63.3 |",
            "| + limb completion of deleted branches | 100 / 100 / 24 | 92.7 / 92.4 / 92.9 | "
            "40.8 / 48.2 / 59.8 |",
            "| + left x right arm mixes (3,749 graphs, shipped) | 100 / 100 / 20 | 92.7 / 92.4 / 94.3 | "
            "40.8 / 48.2 / 61.5 |",
            "| + apex cut of swallowed head ends | 100 / 100 / 20 | 92.7 / 92.4 / 94.3 | "
            "40.8 / 48.2 / 55.1 |",
            "| + apex = highest ball top, head top on the ball | 100 / 100 / 20 | "
            "92.7 / 92.4 / 94.3 | 40.8 / 48.2 / 52.5 |",
            "| + long deleted branches are not spurs: legs joined at the feet | "
            "100 / 100 / 20 | 92.7 / 92.4 / 94.3 | 40.8 / 48.2 / 51.7 |",
            "| + a tip must lie within the part's reach of its skeleton end | "
            "100 / 100 / 20 | 92.7 / 92.4 / 94.3 | 39.1 / 46.7 / 51.1 |",
            "| + a free-topped HEAD_UPARM is a head: head_top estimated in 33 more walk frames, "
            "no elbow on the head (MPJPE 62.5 / 60.4 / 118.8 -> 55.1 / 53.8 / 88.0 mm) | "
            "100 / 100 / 20 | 92.7 / 92.4 / 94.3 | 38.7 / 47.1 / 51.3 |",
            "| + an upward part's curve is cut at its top (the web above forward arms) | "
            "100 / 100 / 20 | 92.7 / 92.4 / 94.3 | 34.5 / 42.8 / 51.3 |",
            "| + tips half a voxel further out, on the surface, not the last voxel centre | "
            "100 / 100 / 20 | 92.7 / 92.4 / 94.3 | 32.8 / 40.9 / 49.4 |",
            "| + joint priors measured on training skeleton curves (MPJPE 53.4 / 52.1 / 87.7 -> "
            "51.2 / 48.5 / 84.9 mm) | 100 / 100 / 20 | 92.7 / 92.4 / 94.3 | "
            "32.8 / 40.9 / 49.4 |",
            "| + a ring at a hand leaves its end free; merged feet; limb completion through "
            "chains of deleted branches; leg tip reach 25 cm. These changed only the check sets "
            "below: the first three took the walk from frame 10 from 63.2 to 54.8 mm, and the "
            "reach took the walk on the other body from 78.1 to 76.3 mm | 100 / 100 / 20 | "
            "92.7 / 92.4 / 94.3 | 32.8 / 40.9 / 49.4 |",
            "| + head_top moved back from the crown to the bone's tail along the feet's facing "
            "(shipped; MPJPE 51.2 / 48.5 / 84.9 -> 50.6 / 46.8 / 83.3 mm; check sets 54.8 -> "
            "51.4 and 76.3 -> 73.2 mm) | 100 / 100 / 20 | 92.7 / 92.4 / 94.3 | "
            "30.7 / 35.6 / 44.2 |", "",
            "Random poses within joint limits (`--random`) did not help (walk topology 14 % with 30 "
            "random poses on 9 shapes, against 20 %). The walk frames are not in the database: the "
            "walk is the held-out motion.", "",
            *(WALK_CHECKS if "walk_from10" in results else []),
            "## Where it fails, and why", "",
            "Written from the analysis of ground truth version 2 (the frame numbers and failure "
            "kinds still apply; the millimetres quoted in this section are that analysis', the "
            "tables are this run's).", "",
            "* **The walk's topology classes.** CMU 131_01 is a stylised walk (\"Michael-Jackson-styled\": "
            "a hand to the head, knee lifts, arms held close to the body). Its ground-truth classes "
            "merge the head, the trunk and one or both upper arms in ways that differ only by whether "
            "a branch covers 20 % of a part (HEAD_UPARM, HEAD_UPARMS_BODY, HEAD_BODY_UPARMS), and most "
            "failures are such near misses: the part labels are 94 % right while the class string "
            "differs. The issue floors topology on the library frames; on the walk it is reported, "
            "not met.",
            "* **A hand on the head.** The head and the arm form one loop branch; its apex "
            "(the highest maximal-ball top) is sometimes the hand, not the head: head_top "
            "0.1-0.14 m off in walk frames 420-480, and that hand is not estimated at all.",
            "* **Head and a hanging arm swap** in a few walk frames (head_top and one hand both "
            "0.2-0.45 m off): their branches have similar length and volume. The height attribute "
            "(k3 = 1, docs/matching.md) halved these cases but does not remove them.",
            "* **A hand at the elbow.** When a forearm merges with the trunk, the free arm branch "
            "ends at the elbow and the hand is put there (0.2-0.35 m). Limb completion "
            "(docs/matching.md) only helps when the forearm is a branch of its own.",
            "* **Phantom volume of the visual hull.** With both arms forward (arms_forward, "
            "knee_raised_r) the ceiling cameras cannot carve the space in front of the face above the "
            "arms; the head branch climbs to the head and then runs out along it. The curve is now "
            "cut at its highest ball top (docs/joints.md), which took head_top from 0.35-0.45 m to "
            "0.09-0.12 m off; the rest is the web's own height above the crown. This is the hull, "
            "not the matcher (section 3.3 of the paper names the same effect).",
            "* **head_top is the crown** (since ground truth version 2): the head's skin vertex farthest "
            "along the Head bone, the point the fit finds at the top of the head's volume. Captures "
            "rendered before version 2 have the Head bone's tail there, 2.5-3.3 cm inside the "
            "skull; the estimate is no longer moved back to it (docs/joints.md, *What each joint "
            "means*).",
            "* **Hands 2 cm short.** Carving at 2 cm keeps no voxel centre in the last 2 cm of the "
            "fingers: the fingertip lies 23-25 mm from the nearest hull voxel, before and after "
            "cleanup. Hand tips measured along the true hand direction are 16-21 mm short (feet: "
            "-8 to +3 mm).",
            "* **Legs touching.** Feet side by side or crossed close the legs into loops (walk "
            "frames 60, 600). The matched model's legs then cover a thigh and a U through both "
            "shins, and one foot lands at a knee junction (0.2-0.43 m).",
            "* **The edge of the field of view.** The walk reaches 1.5 m from the centre, where not "
            "every camera sees the feet: the strict intersection cut limbs off (85-99 % of the body "
            "kept); carving with `min_views=6` keeps 99.5 % (docs/carving.md). In walk frame 740 a "
            "foot raised behind reaches 2.0 m from the centre; it is seen by fewer than 6 cameras, "
            "so it is not carved (foot_r 0.28 m off).",
            "* **Joints inside limbs.** Hips and knees (median 38-90 mm on the library) are placed "
            "by the polyline fit with a prior on their arc-length fractions (docs/joints.md); a "
            "straight leg has no corner to find. The hip joint also lies 5-6 cm to the side of the "
            "thinned leg, which starts at the crotch junction.",
            ""]
    for k, m in results.items():
        out += [f"## {titles[k]}", ""]
        pj = m.get("per_joint", {})
        if pj:
            out += ["| joint | median mm | mean mm | frames | missing |", "|---|---:|---:|---:|---:|"]
            for j, v in pj.items():
                med, mean = v.get("median_mm"), v.get("mean_mm")
                out.append(f"| {j} | {'' if med is None else f'{med:.0f}'} | "
                           f"{'' if mean is None else f'{mean:.0f}'} | {v.get('n', 0)} | "
                           f"{v.get('missing', 0)} |")
            out.append("")
        fails = [(pose, v) for pose, v in m.get("per_pose", {}).items()
                 if v.get("topology_rate") is not None and v["topology_rate"] < 1]
        if fails:
            out += ["Frames whose matched topology differs from the truth:", "",
                    "| pose | predicted | truth |", "|---|---|---|"]
            for pose, v in fails:
                for f in v.get("topology_failures", []):
                    out.append(f"| {pose} | `{f.get('predicted')}` | `{f.get('truth')}` |")
            out.append("")
    return "\n".join(out)


def compare_databases(out: Path, dbs: list, val_sets: dict, *, reuse: bool = False) -> dict:
    """``{db: (graph count, metrics per set, commit)}``: validation sets estimated with each database.

    The captures of ``out`` are reused (linked), so every database sees the same frames;
    with ``reuse``, sets already evaluated in an earlier run are not estimated again.
    """
    done = {}
    for i, db in enumerate(dbs):
        sub = out / f"compare_{i}"
        sub.mkdir(parents=True, exist_ok=True)
        for name in val_sets:
            link = sub / name
            if not link.exists():
                link.symlink_to((out / name).resolve(), target_is_directory=True)
        todo = {k: v for k, v in val_sets.items()
                if not (reuse and (sub / f"{k}_metrics.json").is_file())}
        if todo:
            run(sub, db, todo)
            (sub / "commit.txt").write_text(source_commit() + "\n")
        stamp = sub / "commit.txt"
        done[db] = (_graph_count(db), load(sub, val_sets),
                    stamp.read_text().strip() if stamp.is_file() else "unknown")
    return done


def _graph_count(db) -> int:
    from volcap.defaults import default_mgdb

    return len(list((Path(db) if db else default_mgdb()).joinpath("graphs").glob("*.yaml")))


def size_markdown(compared: dict, mgdb, results: dict) -> str:
    """Pooled validation numbers per database, smallest first."""
    val = {k: v for k, v in results.items() if k.startswith("val_")}
    rows = [(n, db, validation_row(list(m.values()))) for db, (n, m, _) in compared.items()]
    rows.append((_graph_count(mgdb), None, validation_row(list(val.values()))))
    cols = [c for c in VALIDATION_COLUMNS if c[0] not in ("frames", "out_of_view")]
    commits = sorted({c for _, _, c in compared.values()})
    lines = ["## Database size against accuracy (validation trials, pooled)", "",
             "The same validation frames estimated with each database (polyline joints"
             + (f"; comparison runs by commit `{', '.join(commits)}`" if commits else "") + "). "
             "Smaller databases are earlier stages of `make mgdb`: the library part alone, then "
             "after the default-body pass over train/.", "",
             "| database | graphs | " + " | ".join(c[1] for c in cols) + " |",
             "|---|---:" + "|---:" * len(cols) + "|"]
    for n, db, row in sorted(rows, key=lambda r: r[0]):
        cells = [_fmt(row.get(k), f) for k, _, f in cols]
        name = "this report's database" if db is None else f"`{Path(str(db)).name}`"
        lines.append(f"| {name} | {n:,} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def coverage_section(out: Path, mgdb, val_sets: dict, png: Path | None) -> list:
    """``mgdb coverage`` of the validation captures against the database (summary lines)."""
    import contextlib
    import io

    from mgdb_tools.cli import main as mgdb_main

    caps = [str(out / k) for k in val_sets if (out / k / "capture.yaml").is_file()]
    if not caps:
        return []
    from volcap.defaults import default_mgdb

    args = ["coverage", str(mgdb or default_mgdb()), *caps, "--summary-only", "--quiet"]
    if png:
        args += ["--png", str(png)]
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        rc = mgdb_main(args)
    if rc == 2:
        raise SystemExit("mgdb coverage refused the validation captures")
    lines = ["## Coverage of the validation frames (`mgdb coverage`)", "",
             "Whether each frame's ground-truth topology class is in the shipped database, and "
             f"what the best match costs (docs/mgdb-format.md, docs/tutorial.md; run by commit "
             f"`{source_commit()}`).", "", "```",
             *buf.getvalue().rstrip().splitlines(), "```", ""]
    if png:
        lines += [f"![best-match cost, covered vs not covered]({Path('figures') / Path(png).name})", ""]
    return lines


def body_validation_section(body: dict) -> list:
    """Markdown lines: the validation table of the body mode (``volcap estimate --joints body``)."""
    val = {k: v for k, v in body.items() if k.startswith("val_")}
    if not val:
        return []
    return ["## Validation trials, body mode", "",
            "The frames of the validation table above, estimated with `--joints body` (the "
            "fitted body, sides named and scored by name; untracked, the frames are 1 s apart). "
            "Part labels and topology are those of the match whose labelling the body took "
            "(docs/joints.md).", "", validation_markdown(val)]


def contact_section(body: dict) -> list:
    """Markdown lines: the library's contact poses (topology not ``free``) in body mode."""
    from synth.poses import load_library

    contact = {n for n, p in load_library().items() if p.topology != "free"}
    rows = []
    for name, m in body.items():
        if not name.startswith("library_"):
            continue
        fr = [f for f in m.get("frames", []) if f.get("pose") in contact and f.get("error") is None]
        if not fr:
            continue
        worst = sorted(fr, key=lambda f: -f["mpjpe_mm"])[:3]
        rows.append(f"| {SETS[name]['title']} | {len(fr)} | "
                    f"{sum(not f['joints_missing'] for f in fr)} | "
                    f"{np.mean([f['mpjpe_mm'] for f in fr]):.0f} | "
                    + ", ".join(f"{f['pose']} {f['mpjpe_mm']:.0f}" for f in worst) + " |")
    if not rows:
        return []
    return ["## Contact poses of the library, body mode", "",
            f"The library poses whose topology is not free ({', '.join(sorted(contact))}) on the "
            "two library shapes, estimated with `--joints body`. Floor (issue 14): all joints "
            "present, MPJPE <= 60 mm.", "",
            "| set | poses | with all 16 joints | MPJPE mm | worst (MPJPE mm) |",
            "|---|---:|---:|---:|---|", *rows, ""]


def noise_section(by_mode: dict) -> list:
    """Markdown lines: each validation trial clean and with noisy masks, per joint mode.

    ``by_mode``: ``{mode: {set: metrics}}`` holding ``val_T`` and ``noisy_val_T`` sets.
    """
    rows = []
    for mode, res in by_mode.items():
        trials = [k for k in res if k.startswith("val_") and f"{NOISY}{k}" in res]
        if not trials:
            continue
        for name, keys in [(k[4:], [k]) for k in trials] + [("**all**", trials)]:
            clean = validation_row([res[k] for k in keys])
            noisy = validation_row([res[f"{NOISY}{k}"] for k in keys])
            ce, ne = clean.get("extremity_mean_mm"), noisy.get("extremity_mean_mm")
            ratio = f"{ne / ce:.2f}x" if ce and ne is not None else "n/a"
            rows.append(f"| {mode} | {name} | {noisy['frames']} | {_fmt(ce, '{:.0f}')} | "
                        f"{_fmt(ne, '{:.0f}')} | {ratio} | {_fmt(clean.get('mpjpe_mm'), '{:.0f}')} | "
                        f"{_fmt(noisy.get('mpjpe_mm'), '{:.0f}')} | "
                        f"{_fmt(noisy.get('all_joints_16'), '{:.0%}')} |")
    if not rows:
        return []
    from synth.mask_noise import DEFAULT_LEVEL
    return ["## Validation trials with noisy masks", "",
            f"The validation frames rendered again with segmentation noise on every mask (`synth "
            f"render --mask-noise {DEFAULT_LEVEL:g}`, seed 0: 1 px boundary jitter per camera, "
            "0.2 % speckle, holes, a shadow under the feet; docs/synth-rendering.md), estimated "
            "with the same defaults. Floor (issue 14): extremity error at most 1.3x the clean "
            "figure.", "",
            "| mode | trial | frames in view | extremity mean mm, clean | noisy | noisy / clean | "
            "MPJPE mm, clean | noisy | all 16 joints, noisy |",
            "|---|---|---:|---:|---:|---:|---:|---:|---:|", *rows, ""]


def source_commit() -> str:
    """``git describe`` of the checkout that runs this script (``+dirty`` if modified)."""
    import subprocess

    try:
        out = subprocess.run(["git", "-C", str(REPO_ROOT), "describe", "--always", "--dirty=+dirty",
                              "--abbrev=12"], capture_output=True, text=True, check=True)
        return out.stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown (not a git checkout)"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default=None, help="work folder (default: a temporary one)")
    p.add_argument("--mgdb", default=None)
    p.add_argument("--write", metavar="MD", default=None)
    p.add_argument("--sets", default="all", metavar="all|validation|library|NAMES",
                   help="which frame sets to run (default all)")
    p.add_argument("--compare-mgdb", metavar="DIR[,DIR...]", default=None,
                   help="also estimate the validation sets (same frames) with these databases: "
                        "the first is 'before' in the validation table, all are rows of the "
                        "database size table")
    p.add_argument("--reuse", action="store_true",
                   help="write the report from the metrics already in --out (no rendering)")
    p.add_argument("--modes", default=None, metavar="MODE[,MODE...]",
                   help="also estimate every set in these joint modes (volcap estimate --joints), "
                        "e.g. polyline,body, and compare them on the same frames")
    a = p.parse_args(argv)
    if a.reuse and not a.out:
        p.error("--reuse needs --out")
    modes = [m.strip() for m in a.modes.split(",") if m.strip()] if a.modes else []
    if a.modes is not None and not modes:
        p.error("--modes: no mode given")
    every = {**SETS, **validation_sets(), **noisy_validation_sets()}
    if a.sets == "all":
        sets = every
    elif a.sets == "validation":
        sets = {**validation_sets(), **noisy_validation_sets()}
    elif a.sets == "library":
        sets = SETS
    else:
        names = [n.strip() for n in a.sets.split(",") if n.strip()]
        unknown = [n for n in names if n not in every]
        if unknown:
            p.error(f"unknown set(s) {', '.join(unknown)}; known: {', '.join(every)}")
        sets = {n: every[n] for n in names}
    commit = source_commit()
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(a.out or tmp)
        res = load(out, sets) if a.reuse else run(out, a.mgdb, sets)
        # the commit whose code estimated these numbers (not the one re-reading them)
        stamp = out / "commit.txt"
        if a.reuse and stamp.is_file():
            commit = stamp.read_text().strip()
        else:
            stamp.write_text(commit + "\n")
        compared = compare_databases(out, [d for d in (a.compare_mgdb or "").split(",") if d],
                                     {k: v for k, v in sets.items() if k.startswith("val_")},
                                     reuse=a.reuse)
        before = next(iter(compared.values()))[1] if compared else None
        text = markdown(res, sets, before=before, commit=commit)
        if compared:
            text += "\n" + size_markdown(compared, a.mgdb, res)
        val_sets = {k: v for k, v in sets.items() if k.startswith("val_")}
        if val_sets:
            png = Path(a.write).parent / "figures" / "coverage_validation.png" if a.write else None
            text += "\n" + "\n".join(coverage_section(out, a.mgdb, val_sets, png))
        if modes:
            # the first run above is the polyline mode: only the other modes run again
            others = [m for m in modes if m != "polyline"]
            by_mode = ({m: {k: json.loads((out / f"{k}_{m}_metrics.json").read_text()) for k in sets
                            if (out / f"{k}_{m}_metrics.json").is_file()} for m in others}
                       if a.reuse else run_modes(out, others, a.mgdb, sets))
            if "polyline" in modes:
                by_mode = {"polyline": res, **by_mode}
            text += "\n" + modes_markdown(by_mode, sets, tracked_sets(out, modes, sets))
        if modes and "body" in by_mode:
            text += "\n" + "\n".join(body_validation_section(by_mode["body"]))
            text += "\n" + "\n".join(contact_section(by_mode["body"]))
        text += "\n" + "\n".join(noise_section(by_mode if modes else {"polyline": res}))
        if a.write:
            from volcap.io.atomic import atomic_write_text
            atomic_write_text(a.write, text)
            atomic_write_text(Path(a.write).with_suffix(".json"),
                              json.dumps({"commit": commit,
                                          **{k: v["summary"] for k, v in res.items()}}, indent=1))
        print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
