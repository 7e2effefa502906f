"""`mgdb coverage`, `select`, `fit-costs`, `queue --select` on a tiny rendered capture.

The database entries are the capture's own frames, labelled from their ground truth
(exactly how `mgdb generate` labels entries), so what each command must find is known.
"""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from mgdb_tools.candidates import Candidate, FrameCandidates, pooled_accuracy, rank_all
from mgdb_tools.cases import FrameCase, case_from_masks, iter_capture_cases, score_labels
from mgdb_tools.cli import main
from mgdb_tools.costfit import FitConfig, evaluate_weights, fit_costs
from mgdb_tools.coverage import frame_coverage
from mgdb_tools.queue import load_queue
from mgdb_tools.select import greedy_select
from mgdb_tools.uncertainty import FrameScore, select_frames
from synth.frames import iter_library_frames, write_capture
from volcap.evaluation.label_accuracy import label_counts
from volcap.evaluation.view import joints_in_view
from volcap.hull.cameras import studio8
from volcap.hull.carving import Carver
from volcap.io.capture import open_capture
from volcap.io.yamlio import read_yaml_mapping
from volcap.labels import canonical_topology
from volcap.mgdb.database import (
    create_database,
    graph_from_skeleton_graph,
    load_database,
    validate_database,
    write_graph,
)
from volcap.pipeline import Pipeline, branch_records, junction_records

POSES = ["t_pose", "legs_together", "hands_on_hips"]


@pytest.fixture(scope="module")
def capture(tmp_path_factory):
    cap = tmp_path_factory.mktemp("dbtools") / "cap"
    write_capture(cap, list(iter_library_frames(POSES)), rig=studio8(), progress=False)
    return cap


@pytest.fixture(scope="module")
def cases(capture):
    return list(iter_capture_cases(capture))


def _entry(case, gid, labels=None, dlen=0.0, dvol=0.0):
    """A model graph of ``case``: its GT labels (or ``labels``), attributes nudged by
    +-dlen / +-dvol on two pairs of branches (sum of |changes| = 4 x d)."""
    g = case.graph.copy()
    nodes = sorted(g.nodes)
    for i, n in enumerate(nodes[:4]):
        s = 1 if i % 2 == 0 else -1
        g.nodes[n]["length"] = float(g.nodes[n]["length"]) + s * dlen
        g.nodes[n]["volume"] = float(g.nodes[n]["volume"]) + s * dvol
    return graph_from_skeleton_graph(g, labels or case.gt_labels, id=gid,
                                     topology=case.gt_topology,
                                     provenance={"kind": "synthetic", "pose": case.name})


@pytest.fixture(scope="module")
def db(tmp_path_factory, cases):
    """t_pose and legs_together (twice, near-duplicates), but no hands_on_hips."""
    root = tmp_path_factory.mktemp("db") / "db"
    create_database(root, "tiny", k3=1.0)
    write_graph(root, _entry(cases[0], "a-0001"))
    write_graph(root, _entry(cases[1], "b-0001"))
    write_graph(root, _entry(cases[1], "b-0002", dlen=0.002))
    return root


def test_case_counts_agree_with_volcap_eval(capture, cases):
    cap = open_capture(capture)
    pipe = Pipeline(cap.rig)
    for case in cases:
        vol, parts, names = cap.gt_volume(case.frame)
        junctions = junction_records(pipe.skeleton(cap.masks(case.frame)).skeleton)
        for labels in (case.gt_labels, {n: "HEAD" for n in case.graph.nodes}):
            c, t, _ = label_counts(branch_records(case.graph, labels), vol, parts, names,
                                   junctions=junctions)
            assert (score_labels(case, labels), case.total) == (c, t)
    assert 0.85 < score_labels(cases[0], cases[0].gt_labels) / cases[0].total < 1


def test_in_view_is_volcap_evals_rule_when_joints_are_known(capture):
    cap = open_capture(capture)
    vol, parts, names = cap.gt_volume(0)
    joints = cap.gt(0)["joints"]
    carver = Carver(cap.rig)
    assert case_from_masks("c", 0, cap.masks(0), carver, vol, parts, names,
                           gt_joints=joints).in_view
    # a hand 3 m out of the studio: out of view by the joints, though no mask shows it
    away = dict(joints, hand_l=[3.0, 0.0, 1.0])
    assert not joints_in_view(away, cap.rig)
    assert not case_from_masks("c", 0, cap.masks(0), carver, vol, parts, names,
                               gt_joints=away).in_view


def test_ground_truth_classes_are_the_poses(cases):
    assert [c.in_view for c in cases] == [True] * 3
    assert canonical_topology(cases[0].gt_topology) == "ARM*2+BODY+HEAD+LEG*2/c0"
    assert "BODY_LEGS" in cases[1].gt_topology
    assert cases[2].graph.graph.get("cycle_rank", 0) >= 1   # akimbo: two loops


def test_coverage_reports_the_missing_class(db, capture, tmp_path, capsys):
    png = tmp_path / "cov.png"
    assert main(["coverage", str(db), str(capture), "--json", "--png", str(png), "--quiet"]) == 0
    rep = json.loads(capsys.readouterr().out)
    s, frames = rep["summary"], rep["frames"]
    assert [f["covered"] for f in frames] == [True, True, False]
    assert frames[0]["cost"] == pytest.approx(0, abs=1e-9) and frames[0]["topology_ok"]
    assert s["covered"] == 2 and s["covered_share"] == pytest.approx(2 / 3)
    assert [m["topology"] for m in s["missing"]] == [frames[2]["gt_topology"]]
    assert s["missing"][0]["example"] == frames[2]["frame"] and s["missing"][0]["count"] == 1
    assert frames[2]["topology_ok"] is False
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_frames_outside_the_view_are_not_db_failures(cases):
    c = cases[0]
    out = FrameCase(c.source, c.frame, c.graph, c.part_hist, c.part_names, c.gt_labels,
                    c.gt_topology, border_views=(0, 3, 5), in_view=False)
    rec = frame_coverage(FrameCandidates(out, ()), set())
    assert rec.status == "outside view" and "[0, 3, 5]" in rec.reason


def _fc(total, cands):
    case = FrameCase("s", 0, None, {0: np.array([total])}, ("p",), {}, None)
    return FrameCandidates(case, tuple(Candidate(m, i * 0.1, "T", c, True)
                                       for i, (m, c) in enumerate(cands)))


def test_greedy_selection_finds_the_small_cover():
    frames = [_fc(10, [("a", 10), ("b", 4)]), _fc(10, [("b", 9), ("a", 10)]),
              _fc(10, [("c", 10), ("a", 2)]), _fc(10, [("d", 1), ("c", 10)])]
    sel = greedy_select(frames)
    # full database: 10 + 9 + 10 + 1 = 30 of 40; {a, c} reaches 10 + 10 + 10 + 10 = 40
    assert sel.full_accuracy == pytest.approx(0.75)
    assert set(sel.order[:2]) == {"a", "c"} and sel.accuracy[1] == pytest.approx(1.0)
    assert sel.size_for(sel.full_accuracy) == 2


def test_select_writes_a_smaller_database_that_keeps_accuracy(db, capture, cases, tmp_path, capsys):
    small = tmp_path / "small"
    assert main(["select", str(db), "--out", str(small), "--max-loss", "0", "--on", str(capture),
                 "--png", str(tmp_path / "curve.png"), "--quiet"]) == 0
    out = capsys.readouterr().out
    sdb = load_database(small)
    assert len(sdb.graphs) == 2 and "a-0001" in sdb.graphs   # one of the two near-duplicates
    assert validate_database(small) == []
    assert (sdb.k1, sdb.k2, sdb.k3) == (1.0, 1.0, 1.0)
    full = pooled_accuracy(rank_all(cases, load_database(db), k=2))
    assert pooled_accuracy(rank_all(cases, sdb, k=2)) == pytest.approx(full)
    assert "measured with the matcher" in out
    assert main(["select", str(db), "--out", str(small), "--size", "1", "--on", str(capture),
                 "--quiet"]) == 2   # refuses to overwrite


def test_fit_costs_recovers_the_weights_that_label_right(tmp_path, cases):
    """A decoy with wrong labels wins at k1 = k2 = 1; raising k1 over k2 must fix it."""
    c = cases[0]
    root = tmp_path / "fit"
    create_database(root, "fit", k3=0.0)
    write_graph(root, _entry(c, "true-0001", dlen=0.05))            # cost 0.2 k2
    swap = {"ARM_A": "LEG_A", "LEG_A": "ARM_A", "ARM_B": "LEG_B", "LEG_B": "ARM_B", "HEAD": "BODY",
            "BODY": "HEAD"}
    wrong = {n: swap.get(lab, lab) for n, lab in c.gt_labels.items()}
    write_graph(root, _entry(c, "decoy-0001", labels=wrong, dvol=0.025))  # cost 0.1 k1
    fdb = load_database(root)
    cfg = FitConfig(k3_grid=(0.0,), refine_steps=0)
    fit = fit_costs([c], fdb, config=cfg)
    assert fit.before.accuracy < 0.5 < fit.best.accuracy
    assert fit.best.k1 > fit.best.k2
    pools = [("decoy-0001", "true-0001")]
    direct = evaluate_weights([c], fdb, pools, fit.best.k1, fit.best.k2, 0.0)
    assert direct.accuracy == pytest.approx(fit.best.accuracy)
    assert pooled_accuracy(rank_all([c], fdb, k=2, k1=fit.best.k1, k2=fit.best.k2, k3=0.0)) \
        == pytest.approx(fit.best.accuracy)


def test_fit_costs_cli_writes_weights_with_provenance(tmp_path, db, capture, capsys):
    work = tmp_path / "db"
    shutil.copytree(db, work)
    assert main(["fit-costs", str(work), "--on", str(capture), "--quiet"]) == 0
    m = load_database(work)
    fitted = read_yaml_mapping(work / "mgdb.yaml")["matching"]["fitted"]
    assert fitted["objective"] == "labels" and fitted["sources"] == [str(capture)]
    assert "label_accuracy" in fitted["before"] and "label_accuracy" in fitted["after"]
    assert validate_database(work) == [] and m.k1 > 0
    assert main(["fit-costs", str(work), "--paper"]) == 0
    m = load_database(work)
    assert (m.k1, m.k2, m.k3) == (1.0, 1.0, 0.0)
    assert main(["fit-costs", str(work)]) == 2


def test_uncertain_selection_ranks_by_ratio_and_skips_duplicates(cases):
    g = {0: cases[0].graph, 1: cases[0].graph.copy(), 2: cases[1].graph}
    scores = [FrameScore(0, 0.5, 0.1, 0.55, 0.5 / 0.55), FrameScore(1, 0.5, 0.1, 0.55, 0.5 / 0.55),
              FrameScore(2, 0.1, 0.9, 1.0, 0.1)]
    picked = select_frames(scores, 2, "uncertain", graphs=g)
    assert [s.frame for s in picked] == [0, 2]     # frame 1 is frame 0 again
    assert [s.frame for s in select_frames(scores, 3, "cost", graphs=g)] == [0, 2]
    low = FrameScore(3, 0.05, 0.01, 0.06, 0.05 / 0.06)
    assert select_frames([*scores, low], 1, "margin")[0].frame == 3
    rnd = select_frames(scores, 2, "random", seed=1)
    assert len({s.frame for s in rnd}) == 2
    with pytest.raises(ValueError, match="--budget"):
        select_frames(scores, 0)


def test_queue_select_orders_the_queue(db, capture, tmp_path):
    q = tmp_path / "q"
    assert main(["queue", str(capture), "--out", str(q), "--db", str(db),
                 "--select", "uncertain", "--budget", "2"]) == 0
    items = load_queue(q).items
    assert len(items) == 2
    # hands_on_hips (frame 2) has no entry of its class: it is the least certain
    assert items[0].source["frame"] == 2
    assert main(["queue", str(capture), "--out", str(q), "--select", "uncertain",
                 "--budget", "2"]) == 2


def test_bad_sources_are_one_line_errors(db, tmp_path, capsys):
    assert main(["coverage", str(db), str(tmp_path / "nope"), "--quiet"]) == 2
    assert "no such capture directory or BVH file" in capsys.readouterr().err
    (tmp_path / "x.txt").write_text("hi")
    assert main(["select", str(db), "--out", str(tmp_path / "s"), "--size", "1", "--on",
                 str(tmp_path / "x.txt"), "--quiet"]) == 2
    assert "expected a capture directory or a .bvh file" in capsys.readouterr().err
    assert not (tmp_path / "s").exists()


def test_the_topology_objective_prefers_the_right_class():
    case = FrameCase("s", 0, None, {0: np.array([10])}, ("p",), {}, None)
    # "w" covers the parts (composite labels) but is the wrong class; "r" is right, 8 of 10
    fc = FrameCandidates(case, (Candidate("w", 0.1, "W", 10, False), Candidate("r", 0.2, "R", 8, True)))
    assert greedy_select([fc]).order == ("w",)
    sel = greedy_select([fc], objective="labels+topology")
    assert sel.order == ("r",) and sel.accuracy == (0.8,) and sel.full_accuracy == 0.0
