"""volcap.estimate (the capture loop), volcap estimate / eval / skeleton exit codes and messages,
mgdb queue --result, default_mgdb.

One small database (`mgdb generate`, 3 poses) and one rendered capture whose frames are
chosen to fail in known ways: all-black views, a person outside the common field of view.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from volcap.cli import main as volcap
from volcap.defaults import default_mgdb
from volcap.body.fit import BodyFitParams, FitResult
from volcap.body.skeleton import rest_pose, rotation_about
from volcap.body.tracking import Tracker, TrackParams
from volcap.errors import VolcapError
from volcap.estimate import estimate_capture
from volcap.hull.cameras import studio8
from volcap.io.capture import CaptureWriter, open_capture
from volcap.mgdb.database import create_database, load_database
from volcap.pipeline import FrameResult, Pipeline, PipelineConfig, check_k3, empty_hull_reason

RECORD_KEYS = ["frame", "n_voxels", "n_components", "cycle_rank", "model", "topology", "cost",
               "margin", "suggestions", "match_exact", "joints", "angles", "junction_ends",
               "joint_mode", "branches", "edges", "junctions", "timings_ms"]
BODY_RECORD_KEYS = ["frame", "n_voxels", "n_components", "cycle_rank", "model", "topology", "cost",
                    "margin", "suggestions", "match_exact", "joints", "angles", "confidence",
                    "residual_m", "sides", "surface_tips", "regressed", "pose", "joint_mode", "fits",
                    "match_rank", "tracked", "recovered", "polyline", "branches", "edges", "junctions",
                    "timings_ms"]


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    from mgdb_tools.cli import main as mgdb
    from synth.frames import iter_library_frames, write_capture

    root = tmp_path_factory.mktemp("est")
    assert mgdb(["generate", str(root / "db"), "--poses", "t_pose,a_pose,rest", "--quiet"]) == 0
    items = list(iter_library_frames(["t_pose", "a_pose"]))
    # frames 2 and 3: the t-pose 3 m and 2.5 m from the centre, outside the studio's
    # common field of view (3 m: empty hull; 2.5 m: a hull of a few voxels)
    items.append(items[0]._replace(frame_index=2, root_translation=np.array([0.0, 3.0, 0.0])))
    items.append(items[0]._replace(frame_index=3, root_translation=np.array([2.5, 0.0, 0.0])))
    write_capture(root / "good", items[:2], rig=studio8(), progress=False)
    write_capture(root / "bad", items, rig=studio8(), progress=False)
    good = open_capture(root / "good")
    # frame 3 of "bad": views 2 and 5 all black
    masks = [m.copy() for m in good.masks(0)]
    masks[2][:] = False
    masks[5][:] = False
    with CaptureWriter(root / "bad3", good.rig) as w:
        w.write_masks(0, good.masks(0))
        w.write_masks(3, masks)
    return root


def test_estimate_capture_records_and_config(setup):
    cap, db = open_capture(setup / "good"), load_database(setup / "db")
    seen = []
    res = estimate_capture(cap, db, PipelineConfig(joint_mode="polyline"), on_frame=seen.append,
                           progress=lambda d, t, f: seen.append((d, t, f)))
    assert [f.frame for f in res.frames] == [0, 1] and res.n_failed == 0
    # on_frame gets the in-memory volume half; the kept records drop it
    frs = [s for s in seen if isinstance(s, FrameResult)]
    assert all(f.skeleton is not None and f.skeleton.volume.n_voxels > 0 for f in frs)
    assert all(f.skeleton is None for f in res.frames)
    assert (1, 2, 0) in seen and (2, 2, 0) in seen
    rec = res.frames[0].to_record()
    assert list(rec) == RECORD_KEYS and rec["joint_mode"] == "polyline"
    # the default mode is the body's
    assert PipelineConfig().joint_mode == "body"
    body = estimate_capture(cap, db, PipelineConfig(), frames=[0])
    assert list(body.frames[0].to_record()) == BODY_RECORD_KEYS
    assert rec["n_voxels"] == frs[0].skeleton.volume.n_voxels
    assert "decode" in rec["timings_ms"] and "total" in rec["timings_ms"]
    doc = res.to_json_dict()
    # k3 None is recorded as the weight used: the database's
    assert doc["config"]["k3"] == db.k3 and doc["config"]["source"] == "auto"
    assert doc["config"]["min_views"] == 6 and doc["config"]["bounds"] is None
    json.dumps(doc, allow_nan=False)


def test_cli_writes_what_the_library_returns_exit_0(setup, tmp_path, capsys):
    out = tmp_path / "r.json"
    rc = volcap(["estimate", str(setup / "good"), "--mgdb", str(setup / "db"), "--out", str(out)])
    err = capsys.readouterr().err
    assert rc == 0
    # stderr is not a terminal here: no progress-bar carriage returns in the log
    assert "\r" not in err and "2 estimated, 0 failed" in err
    lib = json.loads(json.dumps(estimate_capture(open_capture(setup / "good"),
                                                 load_database(setup / "db")).to_json_dict()))
    got = json.loads(out.read_text())
    strip = lambda d: [{k: v for k, v in f.items() if k != "timings_ms"} for f in d["frames"]]  # noqa: E731
    assert strip(got) == strip(lib) and got["config"] == lib["config"]


def test_failed_frames_exit_1_result_still_written(setup, tmp_path, capsys):
    out = tmp_path / "r.json"
    rc = volcap(["estimate", str(setup / "bad"), "--mgdb", str(setup / "db"), "--out", str(out),
                 "--quiet"])
    err = capsys.readouterr().err
    assert rc == 1
    frames = json.loads(out.read_text())["frames"]
    assert [("error" in f) for f in frames[:3]] == [False, False, True]
    n_failed = sum("error" in f for f in frames)
    assert f"{4 - n_failed} estimated, {n_failed} failed" in err
    assert "empty visual hull" in frames[2]["error"] and "field of view" in frames[2]["error"]


def test_hull_cut_by_the_field_of_view_is_named(setup, monkeypatch):
    import volcap.pipeline as pipeline

    def fails(*a, **k):  # what joint fitting raised on the few voxels left of this body
        raise ValueError("need at least one array to concatenate")

    monkeypatch.setattr(pipeline, "estimate_match", fails)
    cap = open_capture(setup / "bad")
    fr = Pipeline(cap.rig, load_database(setup / "db")).run(cap.masks(3), frame=3)
    assert fr.error.startswith("visual hull cut by the field of view (")
    assert "reach the image border" in fr.error and fr.error.endswith("concatenate")


def test_empty_views_are_named(setup):
    cap = open_capture(setup / "bad3")
    fr = Pipeline(cap.rig).run(cap.masks(3), frame=3)
    assert not fr.ok and "no foreground in views 2 (cam2), 5 (cam5)" in fr.error
    assert Pipeline(cap.rig).run(cap.masks(0), frame=0).ok


def test_views_that_disagree_are_told_apart_from_empty_views():
    masks = [np.zeros((40, 40), bool) for _ in range(3)]
    for m in masks:
        m[10:20, 10:20] = True
    assert "views disagree" in empty_hull_reason(masks)
    masks[1][:] = False
    assert "no foreground in views 1" in empty_hull_reason(masks)
    masks[1][0:5, 0:5] = True   # a silhouette at the image border: cut by the field of view
    assert "field of view" in empty_hull_reason(masks)


def test_eval_counts_failures_and_exits_1(setup, tmp_path, capsys):
    out = tmp_path / "r.json"
    volcap(["estimate", str(setup / "bad"), "--mgdb", str(setup / "db"), "--out", str(out), "--quiet"])
    capsys.readouterr()
    rc = volcap(["eval", str(setup / "bad"), str(out), "--out", str(tmp_path / "m.json")])
    text = capsys.readouterr().out
    assert rc == 1
    m = json.loads((tmp_path / "m.json").read_text())
    # frames with the body outside the field of view are counted apart, failures included
    s, o = m["summary"], m["out_of_view"]["summary"] or {"n_failed": 0, "n_estimated": 0}
    n = s["n_failed"] + o["n_failed"]
    assert n >= 1 and s["n_estimated"] + o["n_estimated"] == 4 - n
    assert f"{s['n_estimated']} estimated, {s['n_failed']} failed" in text


def test_eval_no_fps_when_no_frame_estimated(setup, tmp_path, capsys):
    doc = {"frames": [{"frame": f, "error": "RuntimeError: empty visual hull",
                       "timings_ms": {"carve": 3.0, "total": 4.0}} for f in (0, 1)]}
    (tmp_path / "r.json").write_text(json.dumps(doc))
    rc = volcap(["eval", str(setup / "good"), str(tmp_path / "r.json"),
                 "--out", str(tmp_path / "m.json")])
    text = capsys.readouterr().out
    assert rc == 1
    m = json.loads((tmp_path / "m.json").read_text())
    assert m["summary"]["fps_median"] is None and m["floors"]["fps_median"]["met"] is None
    assert m["summary"]["n_estimated"] == 0 and m["summary"]["n_failed"] == 2
    fps_line = next(line for line in text.splitlines() if line.startswith("fps (1000"))
    assert "met" not in fps_line.replace("NOT MET", "")
    assert "NOT MET" not in fps_line


def test_empty_database_refused_before_processing(setup, tmp_path, capsys):
    create_database(tmp_path / "empty", "empty")
    out = tmp_path / "r.json"
    rc = volcap(["estimate", str(setup / "good"), "--mgdb", str(tmp_path / "empty"),
                 "--out", str(out), "--quiet"])
    assert rc == 2 and not out.exists()
    assert "no model graphs" in capsys.readouterr().err
    with pytest.raises(VolcapError, match="no model graphs"):
        estimate_capture(open_capture(setup / "good"), load_database(tmp_path / "empty"))


def test_figures_naming_a_file_is_a_clear_error(setup, tmp_path, capsys):
    rc = volcap(["estimate", str(setup / "good"), "--mgdb", str(setup / "db"),
                 "--out", str(tmp_path / "r.json"), "--figures", str(setup / "good" / "rig.yaml")])
    err = capsys.readouterr().err
    assert rc == 2 and "is a file, expected a directory" in err and "Traceback" not in err
    assert not (tmp_path / "r.json").exists()


def test_k3_checked_once_for_estimate_and_generate(setup, tmp_path, capsys):
    from mgdb_tools.cli import main as mgdb

    for bad in ("-1", "inf", "nan"):
        assert volcap(["estimate", str(setup / "good"), "--mgdb", str(setup / "db"),
                       "--out", str(tmp_path / "r.json"), "--k3", bad]) == 2
        assert mgdb(["generate", str(tmp_path / "g"), "--poses", "t_pose", "--k3", bad,
                     "--quiet"]) == 2
    err = capsys.readouterr().err
    assert err.count("--k3: expected a finite number >= 0") == 6
    assert check_k3(None) is None and check_k3(0.5) == 0.5
    with pytest.raises(ValueError, match="k3"):
        PipelineConfig(k3=-1.0)


def test_skeleton_of_zero_size_volume_exits_2(tmp_path, capsys):
    np.savez(tmp_path / "v.npz", occupancy=np.zeros((0, 4, 4), bool), origin=np.zeros(3),
             pitch=np.float64(0.02))
    rc = volcap(["skeleton", str(tmp_path / "v.npz"), "--json", str(tmp_path / "o.json")])
    assert rc == 2 and not (tmp_path / "o.json").exists()
    err = capsys.readouterr().err  # the loader names the file and the empty axis
    assert str(tmp_path / "v.npz") in err and "empty grid of shape (0, 4, 4)" in err
    np.savez(tmp_path / "e.npz", occupancy=np.zeros((4, 4, 4), bool), origin=np.zeros(3),
             pitch=np.float64(0.02))
    assert volcap(["skeleton", str(tmp_path / "e.npz"), "--json", str(tmp_path / "o.json")]) == 2


def test_mgdb_queue_from_result_reuses_the_matches(setup, tmp_path, monkeypatch, capsys):
    from mgdb_tools.cli import main as mgdb
    from mgdb_tools.queue import load_queue
    from volcap.matching import edit_distance

    out = tmp_path / "r.json"
    volcap(["estimate", str(setup / "bad"), "--mgdb", str(setup / "db"), "--out", str(out), "--quiet"])

    def no_match(*a, **k):
        raise AssertionError("the database was matched again")

    monkeypatch.setattr(edit_distance, "match", no_match)
    rc = mgdb(["queue", str(setup / "bad"), "--result", str(out), "--out", str(tmp_path / "q"),
               "--db", str(setup / "db")])
    err = capsys.readouterr().err
    assert rc == 0 and "skipped: the estimate failed" in err
    q = load_queue(tmp_path / "q")
    frames = json.loads(out.read_text())["frames"]
    ok = [fr for fr in frames if "error" not in fr]
    assert [it.source["frame"] for it in q.items] == [fr["frame"] for fr in ok]
    for it, fr in zip(q.items, ok):
        s1 = it.suggestions[0]
        assert s1.model == fr["model"] and s1.labels == {b["id"]: b["label"] for b in fr["branches"]}
        assert [s.model for s in it.suggestions] == [m for m, _ in fr["suggestions"]]
        assert sorted(it.graph.nodes) == sorted(b["id"] for b in fr["branches"])


def test_volcap_does_not_import_mgdb_tools():
    root = Path(__file__).resolve().parent.parent
    hits = [str(p) for p in (root / "volcap").rglob("*.py")
            if "mgdb_tools" in p.read_text(encoding="utf-8").replace("mgdb-toolkit", "")]
    assert hits == []
    code = ("import sys, volcap.cli.commands.estimate, volcap.estimate; "
            "sys.exit(any(m.startswith('mgdb_tools') for m in sys.modules))")
    assert subprocess.run([sys.executable, "-c", code], cwd=root).returncode == 0


def test_estimate_help_documents_exit_codes(capsys):
    with pytest.raises(SystemExit):
        volcap(["estimate", "--help"])
    text = capsys.readouterr().out
    assert "exit status" in text and "--export-graphs" not in text
    for code in ("0 ", "1 ", "2 "):
        assert f"\n  {code}" in text


def test_default_mgdb_search_path(tmp_path, monkeypatch):
    import volcap.defaults as defaults

    monkeypatch.delenv("VOLCAP_MGDB", raising=False)
    monkeypatch.setattr(defaults, "REPO_ROOT", tmp_path / "checkout")
    monkeypatch.setattr(defaults.sys, "prefix", str(tmp_path / "prefix"))
    with pytest.raises(VolcapError) as e:
        default_mgdb()
    msg = str(e.value)
    assert str(tmp_path / "checkout" / "mgdb") in msg and "share/mgdb-toolkit/mgdb" in msg
    assert "--mgdb" in msg
    installed = tmp_path / "prefix" / "share" / "mgdb-toolkit" / "mgdb"
    create_database(installed, "shipped")
    assert default_mgdb() == installed
    create_database(tmp_path / "checkout" / "mgdb", "checkout")
    assert default_mgdb() == tmp_path / "checkout" / "mgdb"
    monkeypatch.setenv("VOLCAP_MGDB", str(tmp_path / "nowhere"))
    with pytest.raises(VolcapError, match="VOLCAP_MGDB"):
        default_mgdb()


def test_a_tracked_frame_competes_with_its_own_fit(setup):
    # the previous fit left the body lying on its back: the frame's own fit from the MGDB
    # matches wins over that start (competing), not only on a residual jump
    cap, db = open_capture(setup / "good"), load_database(setup / "db")
    masks = cap.masks(0)
    pipe = Pipeline(cap.rig, db, PipelineConfig())
    alone = pipe.run(masks, frame=1).fields
    wrong = rest_pose((0.0, 0.0, 0.9), rotation_about((1, 0, 0), np.pi / 2))
    fields = {}
    for compete in (True, False):
        tracker = Tracker(TrackParams(compete=compete))
        tracker.update(0, FitResult(wrong, np.zeros((20, 3)), 1.0, 0.01, np.ones(20), 3, {}))
        fields[compete] = pipe.run(masks, frame=1, tracker=tracker).fields
    assert fields[True]["tracked"] and fields[True]["recovered"]
    assert fields[True]["joints"] == alone["joints"]
    assert not fields[False]["recovered"] and fields[False]["joints"] != alone["joints"]


def test_a_runner_up_that_cannot_be_labelled_leaves_the_best_match(setup, monkeypatch):
    import volcap.pipeline as pipeline

    real = pipeline.estimate_match

    def runner_ups_fail(graph, db, matches, rank=0, **kw):
        if rank > 0:
            raise ValueError("need at least one array to concatenate")
        return real(graph, db, matches, rank, **kw)

    cap, db = open_capture(setup / "good"), load_database(setup / "db")
    # every labelling is rechecked, so the runner-ups are asked for
    config = PipelineConfig(body=BodyFitParams(match_recheck_m2=0.0))
    monkeypatch.setattr(pipeline, "estimate_match", runner_ups_fail)
    fr = Pipeline(cap.rig, db, config).run(cap.masks(0), frame=0)
    assert fr.error is None and fr.fields["match_rank"] == 0 and len(fr.fields["joints"]) == 20
