"""Two writers at once, and writers killed with SIGKILL: nothing reported as done is lost.

Every test starts real processes (the `mgdb` program, or a small driver script
around it) and then checks the ground truth on disk: each unit the generate
journal calls stored is in the database with that unit's own graph, each entry
of the database is listed, ``mgdb validate`` passes, and a refused writer is
told who holds the lock. Ordering between the processes is forced with a "go"
file the test creates, never with sleeps.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import networkx as nx
import pytest
import yaml

from mgdb_tools.queue import Suggestion, write_queue_item
from mgdb_tools.review.state import JOURNAL_NAME, ReviewSession
from volcap.labels import topology_signature
from volcap.mgdb.database import ModelGraph, create_database, load_database, write_graph
from volcap.mgdb.lock import DatabaseLock

REPO = Path(__file__).resolve().parents[2]
ENV = {**os.environ, "PYTHONPATH": str(REPO)}
TIMEOUT = 300  # seconds a child may take on a loaded machine before the test gives up

STAR = {0: "BODY", 1: "HEAD", 2: "ARM_A", 3: "ARM_B", 4: "LEG_A", 5: "LEG_B"}


def run_mgdb(*argv, check_one_line=False):
    r = subprocess.run([sys.executable, "-m", "mgdb_tools.cli", *map(str, argv)],
                       capture_output=True, text=True, env=ENV, timeout=TIMEOUT, check=False)
    if check_one_line and r.returncode == 2:
        assert r.stderr.count("\n") == 1, r.stderr
    return r


def script(tmp_path, name, text) -> Path:
    p = tmp_path / name
    p.write_text(textwrap.dedent(text))
    return p


_STARTED: list[subprocess.Popen] = []


@pytest.fixture(autouse=True)
def _no_process_left_behind():
    """A failed test must not leave a child waiting for its go file forever."""
    yield
    while _STARTED:
        proc = _STARTED.pop()
        if proc.poll() is None:
            proc.kill()
        proc.communicate()


def start(path, *argv, **env):
    proc = subprocess.Popen([sys.executable, str(path), *map(str, argv)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env={**ENV, **env})
    _STARTED.append(proc)
    return proc


def start_mgdb(*argv):
    proc = subprocess.Popen([sys.executable, "-m", "mgdb_tools.cli", *map(str, argv)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)
    _STARTED.append(proc)
    return proc


def finish(proc):
    out, err = proc.communicate(timeout=TIMEOUT)
    return proc.returncode, out, err


# ------------------------------------------------------------------ generate

# `mgdb generate` with the rendering replaced by a stand-in that returns a
# distinct graph per unit (its own topology, so no unit is a duplicate of
# another) and, with GO_FILE set, waits for that file before its first result.
GENERATE_DRIVER = """
    import os, signal, sys, time
    from pathlib import Path
    import mgdb_tools.generate as gen
    import volcap.mgdb.database as dbm
    from mgdb_tools.cli import main

    go = os.environ.get("GO_FILE")
    kill_after = os.environ.get("KILL_AFTER_WRITE")

    def fake_run_unit(unit):
        print("started", unit.name, flush=True)
        while go and not Path(go).exists():
            time.sleep(0.02)
        k = 1 + sum(map(ord, unit.name)) % 7
        lengths = [0.2, 0.1 + 0.01 * k, 0.15, 0.15, 0.2, 0.2]
        volumes = [0.4, 0.1, 0.08, 0.08, 0.17, 0.17]
        labels = ["BODY", "HEAD", "ARM_A", "ARM_B", "LEG_A", "LEG_B"]
        tl, tv = sum(lengths), sum(volumes)
        nodes = [{"id": i, "label": labels[i], "length": lengths[i] / tl,
                  "volume": volumes[i] / tv, "height": 0.1 * i} for i in range(6)]
        prov = {"kind": "synthetic", "unit": unit.kind, "name": unit.name,
                "body": {"height_scale": unit.height_scale, "thickness_scale": unit.thickness_scale},
                "pitch": unit.pitch, "pipeline": {"prune": unit.prune}}
        return {"key": unit.key, "status": "ok", "topology": "fake/" + unit.name, "cycle_rank": 0,
                "nodes": nodes, "edges": [[0, i] for i in range(1, 6)], "provenance": prov}

    gen.run_unit = fake_run_unit
    if kill_after:
        real = dbm.write_graph
        def dying(path, model):
            out = real(path, model)
            if model.provenance.get("name") == kill_after:
                os.kill(os.getpid(), signal.SIGKILL)   # entry written, journal line not
            return out
        dbm.write_graph = dying
        if hasattr(gen, "write_graph"):
            gen.write_graph = dying
    sys.exit(main(["generate", *sys.argv[1:], "--quiet"]))
"""


def unit_key(prov: dict) -> str:
    """The generate journal's key of the unit an entry came from (pose units)."""
    body, prune = prov["body"], prov["pipeline"]["prune"]
    return (f"{prov['unit']}:{prov['name']}:h{body['height_scale']:g}:t{body['thickness_scale']:g}"
            f":p{prov['pitch']:g}{'' if prune else ':noprune'}")


def pose_key(name: str) -> str:
    return f"pose:{name}:h1:t1:p0.02"


def journal_agrees(db: Path) -> dict:
    """Check the generate journal against the files; return {key: final record}.

    Every journal line is whole JSON; every unit journalled as stored is in the
    database with its own graph (not another unit's); every generated entry is
    the stored entry of its unit.
    """
    lines = (db / ".generate" / "journal.jsonl").read_text().splitlines()
    final = {}
    for line in lines:
        rec = json.loads(line)            # no torn or glued lines
        final[rec["key"]] = rec
    entries = {p.stem: yaml.safe_load(p.read_text()) for p in (db / "graphs").glob("*.yaml")}
    for key, rec in final.items():
        if rec["outcome"] == "stored":
            assert rec["id"] in entries, f"{key} journalled as stored in {rec['id']}, which is missing"
            assert unit_key(entries[rec["id"]]["provenance"]) == key, \
                f"{rec['id']} holds {unit_key(entries[rec['id']]['provenance'])}, journal says {key}"
    for gid, e in entries.items():
        key = unit_key(e["provenance"])
        assert final.get(key, {}).get("outcome") == "stored" and final[key]["id"] == gid, \
            f"{gid} ({key}) is not the journalled entry of its unit: {final.get(key)}"
    assert not list((db / "graphs").glob(".*.tmp")), "half-written file left behind"
    r = run_mgdb("validate", db)
    assert r.returncode == 0, r.stdout
    return final


def test_second_generate_is_refused_naming_the_holder(tmp_path):
    drv = script(tmp_path, "gen.py", GENERATE_DRIVER)
    db, go = tmp_path / "gc", tmp_path / "go"
    a = start(drv, db, "--poses", "walk_l,walk_r", GO_FILE=str(go))
    assert a.stdout.readline().startswith("started")          # A holds the database now
    b = start(drv, db, "--poses", "squat,kick_r", GO_FILE=str(go))
    b_first = b.stdout.readline()                              # "" once B has exited
    go.touch()
    (ra, out_a, _), (rb, _, err_b) = finish(a), finish(b)
    assert b_first == "" and rb == 2, "the second writer ran alongside the first"
    assert err_b.count("\n") == 1
    assert f"database {db} is locked by writer" in err_b and f"(pid {a.pid} on" in err_b
    assert "generate" in err_b and " since 20" in err_b
    assert ra == 0 and "2 new" in out_a
    final = journal_agrees(db)
    assert {k for k, r in final.items() if r["outcome"] == "stored"} == \
        {pose_key("walk_l"), pose_key("walk_r")}
    assert (db / ".mgdb.lock").read_text() == ""               # released on exit


def test_second_generate_with_wait_runs_after_the_first_and_both_are_stored(tmp_path):
    drv = script(tmp_path, "gen.py", GENERATE_DRIVER)
    db, go = tmp_path / "gc", tmp_path / "go"
    a = start(drv, db, "--poses", "walk_l,walk_r,squat", GO_FILE=str(go))
    assert a.stdout.readline().startswith("started")
    b = start(drv, db, "--poses", "lunge_l,wave_r", "--wait", GO_FILE=str(go))
    # B is blocked on A's lock (and says so) until A has finished
    assert any("waiting: database" in line for line in iter(b.stderr.readline, "")), "B did not wait"
    go.touch()
    (ra, out_a, _), (rb, out_b, _) = finish(a), finish(b)
    assert (ra, rb) == (0, 0)
    assert "3 new" in out_a and "2 new" in out_b and "5 graphs" in out_b
    final = journal_agrees(db)
    names = ["walk_l", "walk_r", "squat", "lunge_l", "wave_r"]
    assert {k: r["outcome"] for k, r in final.items()} == {pose_key(n): "stored" for n in names}
    assert len({r["id"] for r in final.values()}) == 5


def test_generate_killed_between_entry_and_journal_line_is_repaired(tmp_path):
    drv = script(tmp_path, "gen.py", GENERATE_DRIVER)
    db = tmp_path / "gc"
    rc, out, _ = finish(start(drv, db, "--poses", "walk_l,walk_r,squat", KILL_AFTER_WRITE="walk_r"))
    assert rc == -signal.SIGKILL
    assert sorted(p.stem for p in (db / "graphs").glob("*.yaml")) == ["syn-0001", "syn-0002"]
    # resume: walk_r's entry is adopted (not rendered again and called a duplicate of itself)
    rc, out, _ = finish(start(drv, db, "--poses", "walk_l,walk_r,squat"))
    assert rc == 0 and "1 new" in out and "journal repaired: 1" in out
    final = journal_agrees(db)
    assert final[pose_key("walk_r")] == {"key": pose_key("walk_r"), "outcome": "stored",
                                         "id": "syn-0002", "recovered": True}
    assert final[pose_key("squat")]["id"] == "syn-0003"


def test_generate_killed_mid_run_and_a_torn_journal_line_lose_nothing(tmp_path):
    drv = script(tmp_path, "gen.py", GENERATE_DRIVER)
    db, go = tmp_path / "gc", tmp_path / "go"
    poses = "walk_l,walk_r,squat,kick_r"
    a = start(drv, db, "--poses", poses, GO_FILE=str(go))
    a.stdout.readline()
    go.touch()
    for _ in range(2):                       # serial: the 3rd unit starts once 2 are merged
        assert a.stdout.readline().startswith("started")
    a.send_signal(signal.SIGKILL)
    assert finish(a)[0] == -signal.SIGKILL
    done = journal_agrees(db)
    assert len(done) in (2, 3)
    # a power cut in the middle of appending the next line
    with open(db / ".generate" / "journal.jsonl", "ab") as fh:
        fh.write(b'{"key": "pose:kick_r:h1:t1:p0.0')
    rc, out, _ = finish(start(drv, db, "--poses", poses))
    assert rc == 0 and f"{len(done)} skipped" in out
    final = journal_agrees(db)
    assert {k: r["outcome"] for k, r in final.items()} == \
        {pose_key(n): "stored" for n in poses.split(",")}


def test_entry_overwritten_by_another_unit_is_generated_again(tmp_path):
    # The damage two unlocked runs used to leave: the journal says walk_r is syn-0002,
    # but syn-0002 holds squat's graph. A run repairs it instead of skipping walk_r.
    drv = script(tmp_path, "gen.py", GENERATE_DRIVER)
    db = tmp_path / "gc"
    assert finish(start(drv, db, "--poses", "walk_l,walk_r"))[0] == 0
    other = tmp_path / "other"
    assert finish(start(drv, other, "--poses", "walk_l,squat"))[0] == 0
    (db / "graphs" / "syn-0002.yaml").write_text((other / "graphs" / "syn-0002.yaml").read_text())
    with open(db / ".generate" / "journal.jsonl", "a") as fh:
        fh.write(json.dumps({"key": pose_key("squat"), "outcome": "stored", "id": "syn-0002"}) + "\n")
    rc, out, _ = finish(start(drv, db, "--poses", "walk_l,walk_r,squat"))
    assert rc == 0 and "1 new" in out
    final = journal_agrees(db)
    assert final[pose_key("walk_r")]["id"] == "syn-0003"


def test_two_real_generate_runs_on_one_database(tmp_path):
    """The reported case with OSMesa rendering: the later run waits, nothing is lost."""
    db = tmp_path / "gc"
    a = start_mgdb("generate", db, "--quiet", "--poses", "t_pose,legs_together", "--wait")
    b = start_mgdb("generate", db, "--quiet", "--poses", "arms_on_body,hands_clasped", "--wait")
    (ra, _, err_a), (rb, _, err_b) = finish(a), finish(b)
    assert (ra, rb) == (0, 0), (err_a, err_b)
    final = journal_agrees(db)
    names = ["t_pose", "legs_together", "arms_on_body", "hands_clasped"]
    assert set(final) == {pose_key(n) for n in names}
    # four different topologies: none is a duplicate of another
    assert {r["outcome"] for r in final.values()} == {"stored"}
    assert len(load_database(db).graphs) == 4


# ---------------------------------------------------------- label / remove

def star_model(gid: str, pose: str) -> ModelGraph:
    g = nx.Graph()
    for n, lab in STAR.items():
        g.add_node(n, label=lab, length=0.2 if n == 0 else 0.16, volume=0.4 if n == 0 else 0.12)
    g.add_edges_from((0, n) for n in range(1, 6))
    return ModelGraph(gid, topology_signature(STAR.values(), 0),
                      {"kind": "synthetic", "pose": pose}, g)


@pytest.fixture
def db(tmp_path):
    path = tmp_path / "db"
    create_database(path, "concurrency")
    for i in range(1, 4):
        write_graph(path, star_model(f"syn-{i:04d}", f"p{i}"))
    return path


# `mgdb ARGS...` whose writes first announce themselves and wait for GO_FILE:
# the slowest possible writer, so that another one runs in its read-write gap.
PAUSED_WRITER = """
    import os, sys, time
    from pathlib import Path
    import volcap.mgdb.database as dbm
    from mgdb_tools.cli import main
    real = dbm.write_graph
    def paused(path, model):
        print("writing", model.id, flush=True)
        while not Path(os.environ["GO_FILE"]).exists():
            time.sleep(0.02)
        return real(path, model)
    dbm.write_graph = paused
    try:
        import volcap.mgdb.ops as ops
        ops.write_graph = paused
    except ImportError:
        pass
    sys.exit(main(sys.argv[1:]))
"""


def labels_of(db, gid):
    return {n["id"]: n["label"] for n in yaml.safe_load((db / "graphs" / f"{gid}.yaml").read_text())["nodes"]}


@pytest.mark.parametrize("second", [["label", "syn-0001", "--set", "3=LOWARM_B"],
                                    ["remove", "syn-0001"]])
def test_writer_in_the_read_write_gap_of_label_is_refused(db, tmp_path, second):
    drv = script(tmp_path, "paused.py", PAUSED_WRITER)
    go = tmp_path / "go"
    a = start(drv, "label", "syn-0001", "--db", db, "--set", "2=LOWARM_A", GO_FILE=str(go))
    assert a.stdout.readline().split() == ["writing", "syn-0001"]
    rb = run_mgdb(*second, "--db", db, check_one_line=True)
    go.touch()
    ra, out_a, _ = finish(a)
    assert ra == 0 and "syn-0001: 2=LOWARM_A" in out_a
    # whatever reported success must be there
    assert rb.returncode == 2, f"{second[0]} reported success in another writer's gap"
    assert "is locked by writer" in rb.stderr and f"(pid {a.pid} on" in rb.stderr
    assert labels_of(db, "syn-0001")[2] == "LOWARM_A"
    assert run_mgdb("validate", db).returncode == 0


def test_label_with_wait_keeps_both_changes(db, tmp_path):
    drv = script(tmp_path, "paused.py", PAUSED_WRITER)
    go = tmp_path / "go"
    a = start(drv, "label", "syn-0002", "--db", db, "--set", "2=LOWARM_A", GO_FILE=str(go))
    assert a.stdout.readline().split() == ["writing", "syn-0002"]
    b = start_mgdb("label", "syn-0002", "--db", db, "--set", "3=LOWARM_B", "--wait", "120")
    go.touch()
    assert finish(a)[0] == 0 and finish(b)[0] == 0
    got = labels_of(db, "syn-0002")
    assert (got[2], got[3]) == ("LOWARM_A", "LOWARM_B")
    assert run_mgdb("validate", db).returncode == 0


def test_label_and_remove_check_the_lock_before_reading_the_database(db):
    # another entry is damaged: only a reader of the whole database would notice
    (db / "graphs" / "syn-0003.yaml").write_text("nodes: [unclosed\n")
    with DatabaseLock(db, role="reviewer", reviewer="ann"):
        for argv in (["label", "syn-0001", "--set", "2=LOWARM_A"], ["remove", "syn-0002"]):
            r = run_mgdb(*argv, "--db", db, check_one_line=True)
            assert r.returncode == 2 and f"database {db} is locked by reviewer ann" in r.stderr
    # free again: the command reads mgdb.yaml and its own entry only
    r = run_mgdb("label", "syn-0001", "--set", "2=LOWARM_A", "--db", db)
    assert r.returncode == 0, r.stderr
    assert labels_of(db, "syn-0001")[2] == "LOWARM_A"


def test_label_recomputes_the_topology(db):
    r = run_mgdb("label", "syn-0001", "--set", "1=UNLABELED", "--set", "4=BODY_LEGS",
                 "--set", "5=UNLABELED", "--set", "0=UNLABELED", "--db", db)
    assert r.returncode == 0, r.stderr
    m = load_database(db).graphs["syn-0001"]
    assert m.topology == topology_signature(m.labels.values(), m.cycle_rank)
    assert m.topology != topology_signature(STAR.values(), 0)
    r = run_mgdb("label", "syn-0002", "--set", "1=UNLABELED", "--topology", "named", "--db", db)
    assert r.returncode == 0 and load_database(db).graphs["syn-0002"].topology == "named"


def test_merge_into_an_existing_database_is_done_under_its_lock(db, tmp_path):
    b = tmp_path / "b"
    create_database(b, "b")
    write_graph(b, star_model("syn-0001", "other"))       # id clash, different provenance
    write_graph(b, star_model("new-0001", "p2"))          # same content as A's syn-0002
    with DatabaseLock(db, role="writer"):
        r = run_mgdb("merge", db, b, "--out", db, check_one_line=True)
        assert r.returncode == 2 and f"database {db} is locked by writer" in r.stderr
    r = run_mgdb("merge", db, b, "--out", db)
    assert r.returncode == 0 and "merged 3 + 1 graphs" in r.stdout, r.stderr
    assert sorted(load_database(db).graphs) == ["syn-0001", "syn-0001-b", "syn-0002", "syn-0003"]
    r = run_mgdb("merge", db, b, "--out", db)              # again: nothing new
    assert r.returncode == 0 and "merged 4 + 0 graphs" in r.stdout
    assert run_mgdb("validate", db).returncode == 0


# ------------------------------------------------------------------ review

def make_queue(root: Path, n_items: int = 4) -> Path:
    q = root / "queue"
    topo = topology_signature(STAR.values(), 0)
    for i in range(n_items):
        g = nx.Graph()
        for n in STAR:
            g.add_node(n, length=0.2 if n == 0 else 0.16 + 0.001 * i, volume=0.4 if n == 0 else 0.12)
        g.add_edges_from((0, n) for n in range(1, 6))
        write_queue_item(q, f"cap-{i:05d}", g, {"capture": "capA", "frame": i},
                         [Suggestion("syn-0001", 0.01, topo, STAR)])
    return q


# A reviewer: opens the session (prints "opened" or the refusal), waits for
# GO_FILE if set, then accepts every item, printing each.
REVIEWER = """
    import os, sys, time
    from pathlib import Path
    from mgdb_tools.review.state import ReviewSession
    from volcap.errors import VolcapError
    q, db, name = sys.argv[1:4]
    try:
        s = ReviewSession(q, db, name)
    except VolcapError as exc:
        print("refused", exc, flush=True)
        sys.exit(2)
    print("opened", flush=True)
    go = os.environ.get("GO_FILE")
    while go and not Path(go).exists():
        time.sleep(0.02)
    for it in s.items:
        if s.status(it.id) is None:
            s.accept(it.id, dict(it.suggestions[0].labels))
            print("done", it.id, flush=True)
            time.sleep(float(os.environ.get("PAUSE", "0")))
    s.close()
"""


def journal(q: Path) -> list[dict]:
    return [json.loads(line) for line in (q / JOURNAL_NAME).read_text().splitlines()]


def cap_entries(db: Path) -> list[str]:
    return sorted(p.stem for p in (db / "graphs").glob("cap-*.yaml"))


def test_second_reviewer_of_a_queue_is_refused_whatever_its_database(tmp_path):
    q = make_queue(tmp_path)
    db1, db2 = tmp_path / "db1", tmp_path / "db2"
    create_database(db1, "one")
    create_database(db2, "two")
    drv = script(tmp_path, "reviewer.py", REVIEWER)
    go = tmp_path / "go"
    a = start(drv, q, db1, "ann", GO_FILE=str(go))
    assert a.stdout.readline().strip() == "opened"
    b = start(drv, q, db2, "bob", GO_FILE=str(go))
    b_first = b.stdout.readline()
    go.touch()
    (ra, _, _), (rb, _, _) = finish(a), finish(b)
    assert rb == 2 and b_first.startswith("refused queue "), b_first
    assert f"is locked by reviewer ann (pid {a.pid} on" in b_first and "since 20" in b_first
    assert ra == 0
    recs = journal(q)
    assert len({r["seq"] for r in recs}) == len(recs) == 4
    assert {r["reviewer"] for r in recs} == {"ann"}
    assert cap_entries(db1) == [f"cap-cap-{i:05d}" for i in range(4)] and cap_entries(db2) == []
    assert (q / ".review.lock").read_text() == ""            # released on exit
    for d in (db1, db2):
        assert run_mgdb("validate", d).returncode == 0


def test_reviewer_killed_mid_run_its_queue_lock_is_taken_over_and_nothing_is_lost(tmp_path):
    q = make_queue(tmp_path, n_items=6)
    db = tmp_path / "db"
    create_database(db, "one")
    drv = script(tmp_path, "reviewer.py", REVIEWER)
    a = start(drv, q, db, "ann", PAUSE="0.3")
    assert a.stdout.readline().strip() == "opened"
    done = [a.stdout.readline().split()[1] for _ in range(2)]
    a.send_signal(signal.SIGKILL)
    assert finish(a)[0] == -signal.SIGKILL
    holder = json.loads((q / ".review.lock").read_text())   # left behind by the dead session
    assert holder["pid"] == a.pid and holder["reviewer"] == "ann"
    with ReviewSession(q, db, "bob") as s:
        assert json.loads((q / ".review.lock").read_text())["pid"] == os.getpid()
        decided = [it.id for it in s.items if s.status(it.id)]
        assert decided[:2] == done and len(decided) in (2, 3)  # a 3rd may have been in flight
        for it in s.items[len(decided):]:
            s.accept(it.id, dict(it.suggestions[0].labels))
    recs = journal(q)                                         # every line whole JSON
    seqs = [r["seq"] for r in recs]
    assert seqs == sorted(set(seqs))
    assert cap_entries(db) == [f"cap-cap-{i:05d}" for i in range(6)]
    assert run_mgdb("validate", db).returncode == 0
