"""The `mgdb` maintenance commands: validate, stats, show, label, merge, remove, queue."""

from __future__ import annotations

import json
import shutil

import networkx as nx
import numpy as np
import pytest
import yaml
from PIL import Image

from mgdb_tools.cli import COMMANDS, main
from volcap.mgdb.ops import merge_databases
from mgdb_tools.queue import build_queue, load_queue, suggest
from volcap.labels import topology_signature
from volcap.mgdb.database import ModelGraph, create_database, load_database, write_graph

MINE = ["queue", "review", "validate", "stats", "show", "label", "merge", "remove"]


def model(gid, labels_lengths_volumes, edges, pose="T", topology=None):
    g = nx.Graph()
    for n, (lab, length, vol) in enumerate(labels_lengths_volumes):
        g.add_node(n, label=lab, length=length, volume=vol)
    g.add_edges_from(edges)
    topo = topology or topology_signature([x[0] for x in labels_lengths_volumes], 0)
    return ModelGraph(gid, topo, {"kind": "synthetic", "pose": pose, "seed": 0}, g)


STAR = [("BODY", 0.2, 0.4), ("HEAD", 0.12, 0.15), ("ARM_A", 0.17, 0.08), ("ARM_B", 0.17, 0.08),
        ("LEG_A", 0.17, 0.145), ("LEG_B", 0.17, 0.145)]
STAR_E = [(0, n) for n in range(1, 6)]
MERGED = [("HEAD_BODY_ARMS", 0.5, 0.7), ("LEG_A", 0.25, 0.15), ("LEG_B", 0.25, 0.15)]
MERGED_E = [(0, 1), (0, 2)]


def make_db(path, k1=1.0, extra=()):
    create_database(path, path.name, k1=k1)
    write_graph(path, model("syn-0001", STAR, STAR_E))
    write_graph(path, model("syn-0002", MERGED, MERGED_E, pose="arms-down"))
    for m in extra:
        write_graph(path, m)
    return path


@pytest.fixture
def db(tmp_path):
    return make_db(tmp_path / "db")


def mgdb(capsys, *argv):
    code = main(list(map(str, argv)))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("name", MINE)
def test_every_command_has_help(name, capsys):
    assert name in COMMANDS
    with pytest.raises(SystemExit) as info:
        main([name, "--help"])
    assert info.value.code == 0
    assert "usage: mgdb " + name in capsys.readouterr().out


def test_validate_ok_and_problems(db, capsys):
    assert mgdb(capsys, "validate", db)[:2] == (0, "ok: 2 graphs\n")
    p = db / "graphs" / "syn-0002.yaml"
    d = yaml.safe_load(p.read_text())
    d["nodes"][0]["label"] = "WING"
    d["edges"] = [[0, 1]]
    p.write_text(yaml.safe_dump(d))
    code, out, _ = mgdb(capsys, "validate", db)
    assert code == 1
    lines = out.splitlines()
    assert f"{p}: nodes[0].label: unknown label 'WING'" in lines
    assert f"{p}: edges: graph is disconnected (2 components)" in lines


def test_validate_missing_directory_is_an_error(tmp_path, capsys):
    code, out, _ = mgdb(capsys, "validate", tmp_path / "nope")
    assert code == 1 and "not a directory" in out


def test_stats_json_and_text(db, capsys):
    code, out, _ = mgdb(capsys, "stats", db, "--json")
    s = json.loads(out)
    assert code == 0 and s["n_graphs"] == 2 and s["n_topologies"] == 2
    assert s["labels"]["LEG_A"] == {"count": 2, "length": [0.17, 0.25], "volume": [0.145, 0.15]}
    assert s["labels"]["HEAD_BODY_ARMS"]["count"] == 1
    assert sum(s["topologies"].values()) == 2
    code, out, _ = mgdb(capsys, "stats", db)
    assert code == 0 and "2 graphs, 2 topologies" in out and "HEAD_BODY_ARMS" in out


def test_show_text_and_png(db, tmp_path, capsys):
    png = tmp_path / "g.png"
    code, out, _ = mgdb(capsys, "show", "syn-0001", "--db", db, "--png", png)
    assert code == 0
    assert "topology ARM*2+BODY+HEAD+LEG*2/c0" in out
    assert "0     BODY                0.200   0.400    5  1,2,3,4,5" in out
    img = np.asarray(Image.open(png).convert("RGB"))
    assert img.shape == (480, 640, 3)
    colours = {tuple(c) for c in img.reshape(-1, 3)}
    assert (40, 80, 255) in colours and (230, 40, 40) in colours  # head blue, body red
    code, _, err = mgdb(capsys, "show", "nope", "--db", db)
    assert code == 2 and "no graph 'nope'" in err


def test_label_sets_validates_and_rewrites(db, capsys):
    code, out, _ = mgdb(capsys, "label", "syn-0001", "--db", db, "--set", "2=lowarm_a",
                        "--set", "3=LOWARM_B")
    assert code == 0
    m = load_database(db).graphs["syn-0001"]
    assert (m.graph.nodes[2]["label"], m.graph.nodes[3]["label"]) == ("LOWARM_A", "LOWARM_B")
    before = (db / "graphs" / "syn-0001.yaml").read_text()
    for bad, msg in [("2=TAIL", "unknown label 'TAIL'"), ("9=HEAD", "no node '9'"),
                     ("HEAD", "expected NODE=LABEL")]:
        code, _, err = mgdb(capsys, "label", "syn-0001", "--db", db, "--set", bad)
        assert code == 2 and msg in err and err.count("\n") == 1
    assert (db / "graphs" / "syn-0001.yaml").read_text() == before


def test_remove(db, capsys):
    assert mgdb(capsys, "remove", "syn-0002", "--db", db)[0] == 0
    assert sorted(load_database(db).graphs) == ["syn-0001"]
    code, _, err = mgdb(capsys, "remove", "syn-0002", "--db", db)
    assert code == 2 and "no graph 'syn-0002'" in err


def test_merge_dedupes_and_renames(tmp_path, capsys):
    a = make_db(tmp_path / "a")
    other = model("syn-0001", STAR[:1] + [("HEAD", 0.12, 0.15)] + STAR[2:], STAR_E, pose="A")
    b = tmp_path / "b"
    create_database(b, "b")
    write_graph(b, model("syn-0002", MERGED, MERGED_E, pose="arms-down"))   # identical to A's
    write_graph(b, model("dup-0009", STAR, STAR_E))                         # same content, other id
    write_graph(b, other)                                                   # id clash, different
    code, out, _ = mgdb(capsys, "merge", a, b, "--out", tmp_path / "c")
    assert code == 0 and "2 duplicates dropped, 1 renamed" in out
    c = load_database(tmp_path / "c")
    assert sorted(c.graphs) == ["syn-0001", "syn-0001-b", "syn-0002"]
    assert c.graphs["syn-0001-b"].provenance["pose"] == "A"
    # deterministic: merging again gives the same files
    merge_databases(a, b, tmp_path / "c2")
    for f in (tmp_path / "c" / "graphs").iterdir():
        assert f.read_text() == (tmp_path / "c2" / "graphs" / f.name).read_text()
    assert not list(tmp_path.glob(".c*"))  # no temporary directory left


def test_merge_refuses_different_costs_and_existing_out(tmp_path, capsys):
    a, b = make_db(tmp_path / "a"), make_db(tmp_path / "b", k1=2.0)
    code, _, err = mgdb(capsys, "merge", a, b, "--out", tmp_path / "c")
    assert code == 2 and "matching parameters differ" in err and not (tmp_path / "c").exists()
    code, _, err = mgdb(capsys, "merge", a, a, "--out", b)
    assert code == 2 and "already exists" in err


def test_commands_refuse_an_invalid_database(db, capsys):
    (db / "mgdb.yaml").write_text("schema_version: 7\nname: x\nlabels: []\n")
    code, _, err = mgdb(capsys, "remove", "syn-0001", "--db", db)
    assert code == 2 and "schema_version: unsupported version 7" in err
    assert (db / "graphs" / "syn-0001.yaml").exists()


# ----------------------------------------------------------------- queue

def skeleton_graph(frame):
    """Stand-in for volcap.pipeline.frame_graph: a star skeleton with points."""
    g = nx.Graph()
    for n, (_, length, vol) in enumerate(STAR):
        pts = np.linspace([0, 0, 1.0], [0.1 * n, 0.01 * frame, 1.0 + 0.1 * n], 40)
        g.add_node(n, length=length, volume=vol, points_m=pts,
                   end_types=["junction", "end" if n else "junction"])
    g.add_edges_from(STAR_E)
    return g, None, {}


def fake_match(graph, db, k=3):
    """Stand-in matcher: rank models by |node count difference|, identity mapping."""
    ranked = sorted(db.graphs, key=lambda m: (abs(len(db.graphs[m].graph) - len(graph)), m))
    return [(m, float(abs(len(db.graphs[m].graph) - len(graph))), {n: n if n in db.graphs[m].graph
             else None for n in graph}) for m in ranked[:k]]


def fake_labels(graph, model_graph, mapping):
    return {n: model_graph.nodes[m]["label"] if m is not None else "UNLABELED"
            for n, m in mapping.items()}


def test_build_queue_with_stand_in_pipeline_and_matcher(db, tmp_path):
    capture = tmp_path / "cap7"
    capture.mkdir()
    calls = []

    def frame_graph(cap, frame):
        calls.append(frame)
        if frame == 3:
            raise RuntimeError("empty visual hull")
        return skeleton_graph(frame)

    log = []
    q = build_queue(capture, tmp_path / "q", [0, 3, 5], load_database(db), frame_graph=frame_graph,
                    matcher=fake_match, labeller=fake_labels, progress=log.append)
    assert calls == [0, 3, 5]
    assert [it.id for it in q.items] == ["cap7-00000", "cap7-00005"]
    assert any("cap7-00003: failed: RuntimeError: empty visual hull" in line for line in log)
    it = q.items[1]
    assert it.source == {"capture": str(capture), "frame": 5}
    s1, s2 = it.suggestions
    assert (s1.model, s1.cost, s1.topology) == ("syn-0001", 0.0, "ARM*2+BODY+HEAD+LEG*2/c0")
    assert s1.labels == {n: lab for n, (lab, _, _) in enumerate(STAR)}
    assert s2.model == "syn-0002" and s2.labels[5] == "UNLABELED"
    assert len(it.branches[1]["front"]) == 24    # downsampled from 40 points
    assert it.branches[5]["front"][-1] == [0.5, 1.5] and it.branches[5]["top"][-1] == [0.5, 0.05]
    assert it.preview == "items/cap7-00005.png"
    img = np.asarray(Image.open(tmp_path / "q" / it.preview).convert("RGB"))
    assert (40, 80, 255) in {tuple(c) for c in img.reshape(-1, 3)}   # the head, in blue
    # re-running replaces items instead of duplicating them
    q2 = build_queue(capture, tmp_path / "q", [5], load_database(db), frame_graph=frame_graph,
                     matcher=fake_match, labeller=fake_labels)
    assert [i.id for i in q2.items] == ["cap7-00000", "cap7-00005"] and q2.uid == q.uid


def test_suggest_accepts_record_style_matches(db):
    class Match:
        def __init__(self, model_id, cost, mapping):
            self.model_id, self.cost, self.mapping = model_id, cost, mapping

    g, _, _ = skeleton_graph(0)
    out = suggest(g, load_database(db), 1, matcher=lambda g_, d, k: [Match(*fake_match(g_, d, k)[0])],
                  labeller=fake_labels)
    assert [s.model for s in out] == ["syn-0001"]


def test_queue_files_are_validated(tmp_path):
    with pytest.raises(ValueError, match="queue.yaml: missing"):
        load_queue(tmp_path)
    (tmp_path / "queue.yaml").write_text("uid: x\nitems: [a]\n")
    with pytest.raises(ValueError, match="'a' has no file"):
        load_queue(tmp_path)
    (tmp_path / "items").mkdir()
    (tmp_path / "items" / "a.yaml").write_text("id: a\nsource: {}\nbranches: []\n")
    with pytest.raises(ValueError, match=r"a.yaml: edges: missing key"):
        load_queue(tmp_path)


def test_review_refuses_missing_queue(db, tmp_path, capsys):
    code, _, err = mgdb(capsys, "review", tmp_path / "noqueue", "--db", db)
    assert code == 2 and "is" in err and "a review queue" in err


def test_copy_of_db_still_valid_after_commands(db, tmp_path, capsys):
    shutil.copytree(db, tmp_path / "copy")
    assert mgdb(capsys, "label", "syn-0002", "--db", tmp_path / "copy", "--set", "1=LEG_B",
                "--set", "2=LEG_A")[0] == 0
    assert mgdb(capsys, "validate", tmp_path / "copy")[0] == 0


def test_suggest_with_the_real_matcher(db):
    """volcap.matching.edit_distance as the default matcher: the star graph finds the star model at cost 0."""
    g, _, _ = skeleton_graph(0)
    out = suggest(g, load_database(db), 3)
    assert [s.model for s in out] == ["syn-0001", "syn-0002"]
    assert out[0].cost == pytest.approx(0.0, abs=1e-9) and out[0].cost < out[1].cost
    assert out[0].labels == {n: lab for n, (lab, _, _) in enumerate(STAR)}


def test_queue_results_for_estimate_export(db, tmp_path):
    class Result:  # the shape of volcap.pipeline.SkeletonResult used here
        def __init__(self, graph):
            self.graph = graph

    cap = tmp_path / "take1"
    g0, g1 = skeleton_graph(0)[0], skeleton_graph(1)[0]
    g1.graph["cycle_rank"] = 1
    from mgdb_tools.queue import queue_results
    q = queue_results(tmp_path / "q", cap, [(0, Result(g0)), (1, g1)], load_database(db),
                      matcher=fake_match, labeller=fake_labels)
    assert [(it.id, it.cycle_rank) for it in q.items] == [("take1-00000", 0), ("take1-00001", 1)]
    assert q.items[0].suggestions[0].model == "syn-0001"


def test_output_into_a_closed_pipe_is_quiet(db, monkeypatch, capsys):
    # `mgdb stats DB | head -1`: the reader has left; exit 141, no traceback.
    import os
    import sys

    r, w = os.pipe()
    os.close(r)
    out = open(w, "w", buffering=1)
    try:
        with capsys.disabled():
            monkeypatch.setattr(sys, "stdout", out)
            assert main(["stats", str(db)]) == 141
    finally:
        monkeypatch.undo()
        out.close()
