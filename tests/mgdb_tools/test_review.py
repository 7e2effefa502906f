"""`mgdb review`: Textual app (Pilot), decision journal, reconciliation, SIGKILL resume, lock."""

from __future__ import annotations

import asyncio
import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from datetime import datetime
from pathlib import Path

import networkx as nx
import numpy as np
import pytest
import yaml

from mgdb_tools.queue import Suggestion, load_queue, write_queue_item
from mgdb_tools.review.app import ReviewApp
from mgdb_tools.review.state import JOURNAL_NAME, ReviewSession, read_journal
from volcap.labels import topology_signature
from volcap.mgdb.database import create_database, load_database, validate_database

REPO = Path(__file__).resolve().parents[2]
LABELS = {0: "BODY", 1: "HEAD", 2: "ARM_A", 3: "ARM_B", 4: "LEG_A", 5: "LEG_B"}
NO_HEAD = {**LABELS, 1: "UNLABELED"}
TOPO1 = "ARM*2+BODY+HEAD+LEG*2/c0"
TOPO2 = "ARM*2+BODY+LEG*2/c0"


def star_graph(shift=0.0):
    """Free-limbs skeleton graph: trunk branch 0, head 1, arms 2-3, legs 4-5 (metres)."""
    g = nx.Graph()
    top, hip = np.array([0, 0, 1.4]), np.array([0, 0, 0.9])
    g.add_node(0, length=0.2, volume=0.4, points_m=np.linspace(top, hip, 10),
               end_types=["junction", "junction"])
    ends = {1: (0, 0, 1.7), 2: (-0.8, 0, 1.4 + shift), 3: (0.8, 0, 1.4), 4: (-0.2, 0, 0), 5: (0.2, 0, 0)}
    for n, e in ends.items():
        g.add_node(n, length=0.16, volume=0.12, points_m=np.linspace(top if n <= 3 else hip, e, 12),
                   end_types=["junction", "end"])
        g.add_edge(0, n)
    return g


def make_queue(root: Path, n_items=3, topologies=(TOPO1,) * 3):
    db = root / "db"
    create_database(db, "review-test")
    q = root / "queue"
    for i in range(n_items):
        first = Suggestion("syn-0001", 0.01 * (i + 1), topologies[i], LABELS)
        write_queue_item(q, f"cap-{i:05d}", star_graph(0.05 * i), {"capture": "capA", "frame": i},
                         [first, Suggestion("syn-0002", 0.2, TOPO2, NO_HEAD)])
    return q, db


@pytest.fixture
def qdb(tmp_path):
    return make_queue(tmp_path)


def entries(db):
    return {p.stem: yaml.safe_load(p.read_text()) for p in sorted((db / "graphs").glob("*.yaml"))}


def journal(q):
    return read_journal(q / JOURNAL_NAME)


def node_labels(entry):
    return {n["id"]: n["label"] for n in entry["nodes"]}


async def _run(q, db, keys, reviewer="ann", check=None):
    s = ReviewSession(q, db, reviewer)
    app = ReviewApp(s)
    try:
        async with app.run_test(size=(80, 24)) as pilot:
            await pilot.pause()
            for k in keys:
                await pilot.press(k)
                await pilot.pause()
            if check:
                check(app)
    finally:
        s.close()
    return app


def run_app(q, db, keys, reviewer="ann", check=None):
    """Drive a fresh app on (q, db) with Pilot key presses, then close it."""
    return asyncio.run(_run(q, db, keys, reviewer, check))


# ------------------------------------------------------------- app flows

def test_accept_suggestion_writes_entry_with_provenance(qdb):
    q, db = qdb
    seen = {}
    app = run_app(q, db, ["1"], check=lambda a: seen.update(sub=a.sub_title, index=a.index))
    assert seen == {"sub": "2 of 3 · 1 decided", "index": 1}
    (gid, e), = entries(db).items()
    assert gid == "cap-cap-00000" and e["topology"] == TOPO1 and node_labels(e) == LABELS
    prov = e["provenance"]
    assert (prov["kind"], prov["capture"], prov["frame"], prov["reviewer"]) == ("captured", "capA", 0, "ann")
    assert datetime.fromisoformat(prov["labelled_at"]).tzinfo is not None
    assert validate_database(db) == []
    (rec,) = journal(q)
    assert (rec["action"], rec["item"], rec["suggestion"], rec["model_id"]) == ("accept", "cap-00000", 1, gid)
    assert app.session.status("cap-00000") == "accepted"


def test_accept_second_suggestion(qdb):
    q, db = qdb
    run_app(q, db, ["2"])
    e = entries(db)["cap-cap-00000"]
    assert node_labels(e) == NO_HEAD and e["topology"] == TOPO2


def test_relabel_with_picker_then_accept(qdb):
    q, db = qdb
    # select branch 2 (third row), open the picker, choose LOWARM_A, keep the edits
    seen = {}
    keys = ["down", "down", "l", "home"] + ["down"] * 6 + ["enter", "a"]
    run_app(q, db, keys, check=lambda a: seen.update(draft=a.drafts["cap-00000"]))
    e = entries(db)["cap-cap-00000"]
    expected = {**LABELS, 2: "LOWARM_A"}
    assert node_labels(e) == expected == seen["draft"]
    # labels no longer equal any suggestion: the topology is the signature
    assert e["topology"] == topology_signature(expected.values(), 0)
    assert journal(q)[-1]["suggestion"] is None


def test_relabel_to_match_a_suggestion_takes_its_topology(qdb):
    q, db = qdb
    run_app(q, db, ["down", "l", "end", "enter", "a"])  # head -> UNLABELED == suggestion 2
    assert entries(db)["cap-cap-00000"]["topology"] == TOPO2


def test_picker_escape_changes_nothing(qdb):
    q, db = qdb
    seen = {}
    run_app(q, db, ["l", "end", "escape"], check=lambda a: seen.update(d=dict(a.drafts["cap-00000"])))
    assert seen["d"] == LABELS and entries(db) == {}


def test_new_topology_name(qdb):
    q, db = qdb
    run_app(q, db, ["t", *"arms-up", "enter", "1"])
    assert entries(db)["cap-cap-00000"]["topology"] == "arms-up"


def test_reject_and_skip(qdb):
    q, db = qdb
    seen = {}
    run_app(q, db, ["x", "s"], check=lambda a: seen.update(index=a.index, sub=a.sub_title))
    assert entries(db) == {}
    assert [r["action"] for r in journal(q)] == ["reject", "skip"]
    assert seen == {"index": 2, "sub": "3 of 3 · 1 decided"}


def test_undo_removes_entry_and_returns_to_item(qdb):
    q, db = qdb
    seen = {}
    run_app(q, db, ["1", "1", "u"], check=lambda a: seen.update(index=a.index,
                                                                   st=a.session.status("cap-00001")))
    assert sorted(entries(db)) == ["cap-cap-00000"]
    assert seen == {"index": 1, "st": None}
    assert [r["action"] for r in journal(q)] == ["accept", "accept", "undo"]


def test_label_edits_survive_a_restart_before_accepting(qdb):
    q, db = qdb
    # edit branch 2, then quit without accepting (as if killed)
    keys = ["down", "down", "l", "home"] + ["down"] * 6 + ["enter"]
    run_app(q, db, keys)
    assert entries(db) == {}
    assert journal(q)[-1]["action"] == "draft"
    seen = {}
    run_app(q, db, [], check=lambda a: seen.update(labels=dict(a.labels_of(a.item)),
                                                   status=a.session.status("cap-00000")))
    assert seen == {"labels": {**LABELS, 2: "LOWARM_A"}, "status": None}
    # accepting the resumed draft writes the edited labels; the draft is then spent
    run_app(q, db, ["a"])
    assert node_labels(entries(db)["cap-cap-00000"]) == {**LABELS, 2: "LOWARM_A"}
    s = ReviewSession(q, db, "ann")
    try:
        assert s.draft("cap-00000") is None
        with pytest.raises(ValueError, match="unknown label"):
            s.save_draft("cap-00000", {0: "WING"})
    finally:
        s.close()


def test_resume_in_new_app_keeps_decisions_and_undo_crosses_restart(qdb):
    q, db = qdb
    run_app(q, db, ["1", "x"])
    seen = {}
    run_app(q, db, [], check=lambda a: seen.update(index=a.index, sub=a.sub_title))
    assert seen == {"index": 2, "sub": "3 of 3 · 2 decided"}
    assert sorted(entries(db)) == ["cap-cap-00000"]
    # undo after a restart: the reject of item 1, then the accept of item 0
    run_app(q, db, ["u", "u"], check=lambda a: seen.update(index2=a.index))
    assert entries(db) == {} and seen["index2"] == 0


def test_reaccepting_a_decided_item_replaces_and_undo_restores(qdb):
    q, db = qdb
    run_app(q, db, ["1", "p", "2"])
    assert node_labels(entries(db)["cap-cap-00000"]) == NO_HEAD
    run_app(q, db, ["u"])
    assert node_labels(entries(db)["cap-cap-00000"]) == LABELS


def test_filter_by_suggested_topology(tmp_path):
    q, db = make_queue(tmp_path, 3, (TOPO1, "other/c0", TOPO1))
    seen = []
    # filters: all -> undecided -> topology TOPO1 -> topology other/c0
    run_app(q, db, ["f", "f", "f"], check=lambda a: seen.append((a.filter, a.index)))
    assert seen == [("topology other/c0", 1)]
    seen.clear()
    run_app(q, db, ["f", "f", "n", "n"], check=lambda a: seen.append((a.filter, a.index)))
    assert seen == [(f"topology {TOPO1}", 0)]  # 0 -> 2 -> 0, never the 'other' item


def test_help_and_palette_open(qdb):
    q, db = qdb
    names = []
    run_app(q, db, ["question_mark"], check=lambda a: names.append(type(a.screen).__name__))
    run_app(q, db, ["ctrl+p"], check=lambda a: names.append(type(a.screen).__name__))
    assert names == ["HelpScreen", "CommandPalette"]


# ------------------------------------------------------------ state layer

def test_lost_db_write_is_restored_on_restart(qdb):
    q, db = qdb
    with ReviewSession(q, db, "ann") as s:
        s.accept("cap-00000", LABELS)
    (db / "graphs" / "cap-cap-00000.yaml").unlink()
    with ReviewSession(q, db, "ann") as s:
        assert s.status("cap-00000") == "accepted"
    assert node_labels(entries(db)["cap-cap-00000"]) == LABELS


def test_lost_journal_line_is_recovered_from_db(qdb):
    q, db = qdb
    with ReviewSession(q, db, "ann") as s:
        s.accept("cap-00000", LABELS)
    (q / JOURNAL_NAME).write_text("")
    with ReviewSession(q, db, "ann") as s:
        assert s.status("cap-00000") == "accepted" and s.next_undecided() == 1
        assert journal(q)[-1]["recovered"] is True


def test_journalled_undo_whose_removal_was_lost(qdb):
    q, db = qdb
    with ReviewSession(q, db, "ann") as s:
        s.accept("cap-00000", LABELS)
        kept = (db / "graphs" / "cap-cap-00000.yaml").read_text()
        s.undo()
    (db / "graphs" / "cap-cap-00000.yaml").write_text(kept)  # as if killed before the unlink
    with ReviewSession(q, db, "ann"):
        pass
    assert entries(db) == {}


def test_torn_last_line_is_dropped(qdb):
    q, db = qdb
    with ReviewSession(q, db, "ann") as s:
        s.accept("cap-00000", LABELS)
    with open(q / JOURNAL_NAME, "a") as fh:
        fh.write('{"seq": 2, "action": "acc')
    with ReviewSession(q, db, "ann") as s:
        assert s.n_decided == 1
        s.reject("cap-00001")
    assert [r["action"] for r in journal(q)] == ["accept", "reject"]


def test_corrupt_middle_line_is_an_error(qdb):
    q, db = qdb
    (q / JOURNAL_NAME).write_text('garbage\n{"seq": 1, "action": "skip", "item": "cap-00000"}\n')
    with pytest.raises(ValueError, match="decisions.jsonl: line 1: malformed"):
        ReviewSession(q, db, "ann")


def test_entries_of_others_are_never_touched(qdb):
    q, db = qdb
    other = {"id": "cap-cap-00000", "topology": "x", "nodes": [{"id": 0, "label": "BODY", "length": 1.0,
             "volume": 1.0}], "edges": [], "provenance": {"kind": "captured", "capture": "B", "frame": 1}}
    (db / "graphs" / "cap-cap-00000.yaml").write_text(yaml.safe_dump(other))
    with ReviewSession(q, db, "ann") as s:
        mid = s.accept("cap-00000", LABELS)
        s.undo()
    assert mid == "cap-cap-00000-2"
    assert entries(db) == {"cap-cap-00000": other}


# ------------------------------------------------------- real processes

DRIVER = textwrap.dedent("""
    import os, signal, sys, time
    from mgdb_tools.review.state import ReviewSession
    from volcap.mgdb import database as mgdb
    q, db, mode = sys.argv[1], sys.argv[2], sys.argv[3]
    s = ReviewSession(q, db, "bob")
    labels = dict(s.items[0].suggestions[0].labels)
    if mode == "kill-inside-write":
        real = mgdb.write_graph
        def dying(path, model):
            if model.id.endswith("00001"):
                os.kill(os.getpid(), signal.SIGKILL)   # journal written, DB write not
            return real(path, model)
        import mgdb_tools.review.state as st
        st.write_graph = dying
    for it in s.items:
        s.accept(it.id, labels)
        print("done", it.id, flush=True)
        time.sleep(0.3 if mode == "slow" else 0)
    print("finished", flush=True)
    time.sleep(60)
""")


def _driver(tmp_path, q, db, mode):
    script = tmp_path / "driver.py"
    script.write_text(DRIVER)
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    return subprocess.Popen([sys.executable, str(script), str(q), str(db), mode],
                            stdout=subprocess.PIPE, text=True, env=env)


def test_sigkill_mid_run_resumes_with_decisions_kept(tmp_path):
    q, db = make_queue(tmp_path, n_items=6, topologies=(TOPO1,) * 6)
    proc = _driver(tmp_path, q, db, "slow")
    done = [proc.stdout.readline().split()[1] for _ in range(2)]
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    with ReviewSession(q, db, "ann") as s:
        decided = [it.id for it in s.items if s.status(it.id)]
        assert done == decided[:2] and len(decided) in (2, 3)   # the 3rd may have been in flight
        assert s.next_undecided() == len(decided)
    assert sorted(entries(db)) == [f"cap-{d}" for d in decided]
    assert validate_database(db) == []


def test_sigkill_between_journal_and_db_write(tmp_path):
    q, db = make_queue(tmp_path)
    proc = _driver(tmp_path, q, db, "kill-inside-write")
    out = proc.communicate(timeout=60)[0]
    assert proc.returncode == -signal.SIGKILL and out.split() == ["done", "cap-00000"]
    assert sorted(entries(db)) == ["cap-cap-00000"]          # second write never happened
    assert [r["item"] for r in journal(q)] == ["cap-00000", "cap-00001"]
    with ReviewSession(q, db, "ann") as s:
        assert s.n_decided == 2 and s.next_undecided() == 2
    assert sorted(entries(db)) == ["cap-cap-00000", "cap-cap-00001"]


def test_second_reviewer_is_refused_with_a_clear_message(qdb):
    q, db = qdb
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    with ReviewSession(q, db, "ann"):
        for argv in (["review", str(q), "--db", str(db), "--reviewer", "bob"],
                     ["remove", "syn-0001", "--db", str(db)]):
            r = subprocess.run([sys.executable, "-m", "mgdb_tools.cli", *argv], capture_output=True,
                               text=True, env=env, timeout=60)
            assert r.returncode == 2
            line = r.stderr.strip()
            assert "\n" not in line
            assert f"database {db} is locked by reviewer ann (pid {os.getpid()}" in line
            assert "since 20" in line
    # released on close: the lock file is emptied and the next writer gets in at once
    assert (db / ".mgdb.lock").read_text() == ""
    with ReviewSession(q, db, "bob"):
        pass


def test_lock_of_dead_holder_is_taken_over(qdb):
    q, db = qdb
    (db / ".mgdb.lock").write_text(json.dumps({"pid": 999999, "role": "reviewer", "reviewer": "zed"}))
    with ReviewSession(q, db, "ann"):
        info = json.loads((db / ".mgdb.lock").read_text())
        assert info["pid"] == os.getpid() and info["reviewer"] == "ann"


def test_real_app_in_a_pty_killed_and_restarted(qdb):
    """The actual `mgdb review` program: press 1, SIGKILL it, restart, state kept."""
    import pty
    import select

    q, db = qdb
    pid, fd = pty.fork()
    if pid == 0:  # child
        os.environ.update(PYTHONPATH=str(REPO), TERM="xterm-256color", COLUMNS="80", LINES="24")
        os.execv(sys.executable, [sys.executable, "-m", "mgdb_tools.cli", "review", str(q),
                                  "--db", str(db), "--reviewer", "pty"])
    try:
        def read_until(pred, timeout=30.0):
            end = time.monotonic() + timeout
            buf = b""
            while time.monotonic() < end and not pred(buf):
                r, _, _ = select.select([fd], [], [], 0.1)
                if r:
                    try:
                        buf += os.read(fd, 65536)
                    except OSError:
                        break
            return buf

        screen = read_until(lambda b: b"syn-0002" in b)
        assert b"syn-0002" in screen, screen[-500:]
        os.write(fd, b"1")
        end = time.monotonic() + 30
        while time.monotonic() < end and len(journal(q)) < 1:
            read_until(lambda b: False, timeout=0.1)
        assert len(journal(q)) == 1
    finally:
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
        os.close(fd)
    with ReviewSession(q, db, "ann") as s:
        assert s.status("cap-00000") == "accepted" and s.next_undecided() == 1
    assert entries(db)["cap-cap-00000"]["provenance"]["reviewer"] == "pty"


# -------------------------------------------------------------- snapshots

def _app(tmp_path):
    q, db = make_queue(tmp_path)
    return ReviewApp(ReviewSession(q, db, "ann"))


def test_snapshot_main_screen(tmp_path, snap_compare):
    app = _app(tmp_path)
    try:
        assert snap_compare(app, terminal_size=(80, 24))
    finally:
        app.session.close()


def test_snapshot_label_picker(tmp_path, snap_compare):
    app = _app(tmp_path)
    try:
        assert snap_compare(app, press=["down", "l"], terminal_size=(80, 24))
    finally:
        app.session.close()


def test_snapshot_help(tmp_path, snap_compare):
    app = _app(tmp_path)
    try:
        assert snap_compare(app, press=["question_mark"], terminal_size=(80, 24))
    finally:
        app.session.close()


def test_queue_round_trip(qdb):
    q, _ = qdb
    queue = load_queue(q)
    assert [it.id for it in queue.items] == ["cap-00000", "cap-00001", "cap-00002"]
    it = queue.items[1]
    assert it.source == {"capture": "capA", "frame": 1} and it.cycle_rank == 0
    assert nx.is_isomorphic(it.graph, star_graph())
    b2 = it.branches[2]
    assert b2["degree"] == 1 and b2["end_types"] == ["junction", "end"]
    assert b2["front"][-1] == [-0.8, 1.45] and b2["top"][-1] == [-0.8, 0.0]
    assert len(it.branches[0]["front"]) == 10
    assert it.suggestions[0] == Suggestion("syn-0001", 0.02, TOPO1, LABELS)


def test_accepted_entry_is_found_by_the_matcher(qdb):
    """Round trip: review-accept a captured graph, then matching finds the new entry."""
    from volcap.matching.edit_distance import match

    q, db = qdb
    run_app(q, db, ["2"])
    loaded = load_database(db)
    query = load_queue(q).items[0].graph
    (best, cost, mapping), = [tuple(m)[:3] for m in match(query, loaded, k=1)]
    assert best == "cap-cap-00000" and cost == pytest.approx(0.0, abs=1e-9)
    assert loaded.graphs[best].graph.nodes[1]["label"] == "UNLABELED"


def test_accepted_entry_keeps_branch_heights(tmp_path):
    # graphs queued by `volcap estimate` carry the optional height (volcap.matching.attributes)
    from volcap.matching.attributes import add_height, branch_heights

    db = tmp_path / "db"
    create_database(db, "heights")
    g = add_height(star_graph())
    write_queue_item(tmp_path / "q", "cap-00000", g, {"capture": "capA", "frame": 0})
    item = load_queue(tmp_path / "q").items[0]
    assert nx.get_node_attributes(item.graph, "height") == pytest.approx(branch_heights(g))
    s = ReviewSession(tmp_path / "q", db, "ann")
    try:
        gid = s.accept("cap-00000", LABELS)
    finally:
        s.close()
    (e,) = entries(db).values()
    assert {n["id"]: n["height"] for n in e["nodes"]} == pytest.approx(branch_heights(g))
    assert load_database(db).graphs[gid].graph.nodes[1]["height"] == pytest.approx(1.55 / 1.7)  # head: mean z 1.55 of 0..1.7
