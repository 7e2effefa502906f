"""`mgdb generate`: synthetic entries labelled from ground truth, dedupe, resume, Dask."""

from __future__ import annotations

import argparse
import json

import pytest

from mgdb_tools.cli import main
from mgdb_tools.commands import generate as cmd
from synth.bvh import default_bvh
from volcap.io.capture import parse_frames
from mgdb_tools.generate import WorkUnit, Writer, generate, plan_units, run_unit
from volcap.labels import LABELS
from volcap.mgdb.database import load_database, validate_database

FREE_LABELS = {"HEAD", "BODY", "ARM_A", "ARM_B", "LEG_A", "LEG_B"}


@pytest.fixture(scope="module")
def results():
    units = plan_units(poses=["t_pose", "a_pose", "legs_together", "arms_on_body", "hands_clasped"])
    return {u.name: run_unit(u) for u in units}


def _labels(res):
    return {n["label"] for n in res["nodes"]} - {"UNLABELED"}


def test_free_pose_gets_the_six_free_labels(results):
    for name in ("t_pose", "a_pose"):
        res = results[name]
        assert res["status"] == "ok", res
        assert _labels(res) == FREE_LABELS, (name, res["topology"])
        assert res["cycle_rank"] == 0
        assert res["topology"] == "ARM*2+BODY+HEAD+LEG*2/c0"
        # every limb branch is a limb, and the two instances are the two sides
        vols = {n["label"]: n["volume"] for n in res["nodes"]}
        assert vols["LEG_A"] > vols["ARM_A"] and vols["LEG_B"] > vols["ARM_B"]


def test_contact_poses_get_merged_labels(results):
    # legs pressed together merge into the trunk branch (BODY_LEGS), arms against the
    # sides into it (HEAD_BODY_ARMS), clasped hands close a loop
    assert "BODY_LEGS" in _labels(results["legs_together"])
    assert "HEAD_BODY_ARMS" in _labels(results["arms_on_body"])
    assert results["hands_clasped"]["cycle_rank"] >= 1


def test_attributes_are_normalised_and_labels_valid(results):
    for res in results.values():
        assert all(n["label"] in LABELS for n in res["nodes"])
        assert sum(n["volume"] for n in res["nodes"]) == pytest.approx(1, abs=1e-6)
        assert sum(n["length"] for n in res["nodes"]) == pytest.approx(1, abs=1e-6)
        ids = {n["id"] for n in res["nodes"]}
        assert all(a in ids and b in ids for a, b in res["edges"])


def test_writer_dedupes_and_resumes(tmp_path, results):
    db = tmp_path / "db"
    w = Writer(db, dedupe_cost=0.05)
    assert w.add(results["t_pose"]) == "stored"
    # the same graph again is a duplicate of the stored one, not a new entry
    assert w.add(dict(results["t_pose"], key="pose:t_pose-again")) == "duplicate"
    assert w.add({"key": "bad", "status": "failed", "reason": "boom"}) == "failed"
    assert validate_database(db) == []
    assert len(load_database(db).graphs) == 1
    # a new writer resumes from the journal: done units are not pending, failed ones are
    w2 = Writer(db)
    units = plan_units(poses=["t_pose"])
    assert units[0].key == results["t_pose"]["key"]
    assert w2.pending(units) == []
    assert w2.pending(plan_units(poses=["a_pose"])) == plan_units(poses=["a_pose"])
    journal = (db / ".generate" / "journal.jsonl").read_text().splitlines()
    assert [json.loads(line)["outcome"] for line in journal] == ["stored", "duplicate", "failed"]


def test_cli_generate_is_deterministic_and_resumes(tmp_path, capsys):
    db = tmp_path / "db"
    args = ["generate", str(db), "--poses", "t_pose,legs_together", "--quiet"]
    assert main(args) == 0
    first = sorted(p.read_text() for p in (db / "graphs").glob("*.yaml"))
    out = capsys.readouterr().out
    assert "2 new" in out
    assert main(args) == 0
    assert "2 skipped (done earlier)" in capsys.readouterr().out
    assert sorted(p.read_text() for p in (db / "graphs").glob("*.yaml")) == first
    assert main(["validate", str(db)]) == 0


def test_cli_generate_unknown_pose_is_a_one_line_error(tmp_path, capsys):
    assert main(["generate", str(tmp_path / "db"), "--poses", "no_such_pose"]) == 2
    assert "unknown pose" in capsys.readouterr().err


def test_dask_executor_matches_serial(tmp_path, results):
    import distributed

    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        units = plan_units(poses=["t_pose"])
        w = generate(tmp_path / "db", units, executor=f"dask://{cluster.scheduler_address}",
                     progress=False)
    assert w.summary["stored"] == 1
    (model,) = load_database(tmp_path / "db").graphs.values()
    ref = results["t_pose"]
    assert model.topology == ref["topology"]
    assert sorted(d["label"] for _, d in model.graph.nodes(data=True)) == \
        sorted(n["label"] for n in ref["nodes"])


@pytest.mark.slow  # end to end: a database, a rendered capture, a review, a match
def test_round_trip_generate_review_accept_match(tmp_path):
    """generate -> queue a capture -> review-accept -> the matcher finds the new entry."""
    from mgdb_tools.queue import build_queue
    from mgdb_tools.review.state import ReviewSession
    from synth.frames import iter_library_frames, write_capture
    from volcap.hull.cameras import studio8
    from volcap.matching.edit_distance import match
    from volcap.pipeline import Pipeline

    db = tmp_path / "db"
    assert main(["generate", str(db), "--poses", "a_pose,legs_together", "--quiet"]) == 0
    cap = tmp_path / "cap"
    # a pose the database does not hold, on another body: what a reviewer would label
    write_capture(cap, list(iter_library_frames(["hands_on_hips"])), rig=studio8(),
                  height_scale=1.05, thickness_scale=1.15, progress=False)
    q = tmp_path / "queue"
    build_queue(cap, q, [0], load_database(db))
    with ReviewSession(q, db, reviewer="tester") as session:
        (item,) = session.items
        assert len(item.suggestions) >= 1
        labels = dict(item.suggestions[0].labels)
        new_id = session.accept(item.id, labels, topology="hands_on_hips_reviewed")
    assert validate_database(db) == []
    entry = load_database(db).graphs[new_id]
    assert entry.provenance["kind"] == "captured" and entry.provenance["reviewer"] == "tester"
    # the same frame estimated again now matches its reviewed entry exactly
    from volcap.io.capture import open_capture
    c = open_capture(cap)
    graph = Pipeline(c.rig).skeleton(c.masks(0)).graph
    best = match(graph, load_database(db), k=1)[0]
    assert best.model_id == new_id and best.cost == pytest.approx(0.0, abs=1e-9)


def test_pose_variants_are_planned_seeded_and_labelled():
    units = plan_units(poses=["t_pose"], variants=2, seed=3, jitter_deg=6.0)
    assert [u.kind for u in units] == ["pose", "variant", "variant"]
    assert len({u.key for u in units}) == 3
    a, b = run_unit(units[1]), run_unit(units[1])
    assert a["status"] == "ok" and a["nodes"] == b["nodes"]
    assert a["provenance"]["pose"] == "t_pose" and a["provenance"]["jitter_deg"] == 6.0
    # a small jitter of the T pose keeps its free-limb labels
    assert _labels(a) == FREE_LABELS
    assert run_unit(units[2])["nodes"] != a["nodes"]


def test_mixed_poses_are_planned_and_rendered_with_their_provenance():
    units = plan_units(poses=["t_pose", "walk_l", "hands_on_head"], mix=True)
    mixes = [u for u in units if u.kind == "mix"]
    names = {u.name for u in mixes}
    assert "t_pose+walk_l" in names and "walk_l+t_pose" in names
    assert any(n.count("+") == 3 for n in names)
    assert plan_units(poses=["t_pose"], mix=False) == plan_units(poses=["t_pose"])
    res = run_unit(next(u for u in mixes if u.name == "t_pose+walk_l"))
    assert res["status"] == "ok"
    assert res["provenance"]["upper_pose"] == "t_pose" and res["provenance"]["leg_pose"] == "walk_l"
    assert "declared_topology" not in res["provenance"]
    bad = run_unit(WorkUnit(kind="mix", name="t_pose+nonexistent"))
    assert bad["status"] == "failed" and "nonexistent" in bad["reason"]


def test_long_runs_use_recycled_worker_processes(tmp_path, results, monkeypatch):
    # A run longer than UNITS_PER_WORKER goes to worker processes, each replaced after
    # that many units (the OSMesa renderer leaks); the entries are the serial ones.
    import mgdb_tools.generate as gen

    # 2 units per worker, 3 units, 1 worker: the pattern that deadlocks
    # ProcessPoolExecutor(max_tasks_per_child=2) on Python 3.11 (CPython gh-115634)
    monkeypatch.setattr(gen, "UNITS_PER_WORKER", 2)
    monkeypatch.setattr(gen, "_CACHE", {})
    names = ["t_pose", "hands_clasped", "arms_on_body"]
    w = generate(tmp_path / "db", plan_units(poses=names), jobs=1, progress=False)
    assert gen._CACHE == {}  # nothing was rendered in this process
    assert w.summary["stored"] == 3
    got = {m.provenance["name"]: m.topology for m in load_database(tmp_path / "db").graphs.values()}
    assert got == {n: results[n]["topology"] for n in names}


def test_several_bvh_files_and_paired_shapes_are_planned_in_order():
    units = plan_units(bvh_frames={"a/x.bvh": [0, 30], "b/y.bvh": [5]}, shapes=[(1.0, 1.0), (0.95, 1.35)])
    assert [(u.name, u.height_scale, u.thickness_scale) for u in units] == [
        ("x:0", 1.0, 1.0), ("x:30", 1.0, 1.0), ("y:5", 1.0, 1.0),
        ("x:0", 0.95, 1.35), ("x:30", 0.95, 1.35), ("y:5", 0.95, 1.35)]
    # paired shapes are not the product of the two lists
    assert len(plan_units(poses=["t_pose"], height_scales=[1, 2], thickness_scales=[1, 2])) == 4
    assert len(plan_units(poses=["t_pose"], shapes=[(1, 1), (2, 2)])) == 2


def test_cli_generate_takes_several_bvh_files_and_the_default_frames(tmp_path, capsys):
    bvh = str(default_bvh())
    train = sorted((default_bvh().parent / "cmu" / "train").glob("*.bvh"))[:1]
    db = tmp_path / "db"
    args = ["generate", str(db), "--bvh", bvh, "--bvh", str(train[0]), "--frames", "0:1",
            "--shapes", "1x1", "--quiet", "--dedupe-cost", "0"]
    assert main(args) == 0
    provenance = sorted(m.provenance.get("bvh") for m in load_database(db).graphs.values())
    assert provenance == sorted([default_bvh().name, train[0].name])


@pytest.mark.parametrize("bad", ["1x", "x1", "1,2", "0x1", "ax1"])
def test_cli_generate_rejects_malformed_shapes(tmp_path, capsys, bad):
    with pytest.raises(SystemExit) as exc:
        main(["generate", str(tmp_path / "db"), "--poses", "t_pose", "--shapes", bad])
    assert exc.value.code == 2
    assert "HEIGHTxTHICKNESS" in capsys.readouterr().err


def test_default_frames_select_every_60th_frame():
    p = argparse.ArgumentParser()
    cmd.add_arguments(p)
    spec = p.parse_args(["db", "--bvh", "x.bvh"]).frames
    assert parse_frames(spec, list(range(130))) == [0, 60, 120]
