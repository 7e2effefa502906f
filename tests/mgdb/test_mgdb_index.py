"""The compiled MGDB index (volcap.mgdb.index): same content as the YAML, never stale or damaged."""

from __future__ import annotations

import os
import shutil
import stat
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from volcap.io.yamlio import SAFE_LOADER, MalformedYAMLError, load_yaml
from volcap.mgdb import database as database_mod
from volcap.mgdb import index as index_mod
from volcap.mgdb.database import graph_path, load_database, relabel, remove_graph, write_graph
from volcap.mgdb.index import INDEX_NAME, list_graph_files
from volcap.mgdb.ops import database_stats

REPO = Path(__file__).resolve().parents[2]
SHIPPED = REPO / "mgdb"
N_SAMPLE = 40


@pytest.fixture
def db(tmp_path):
    """A copy of the shipped header and its first graph files (real generated entries)."""
    if not (SHIPPED / "mgdb.yaml").is_file():
        pytest.skip("the shipped mgdb/ is not in this checkout")
    path = tmp_path / "db"
    (path / "graphs").mkdir(parents=True)
    shutil.copy2(SHIPPED / "mgdb.yaml", path / "mgdb.yaml")
    for f in sorted((SHIPPED / "graphs").glob("*.yaml"))[:N_SAMPLE]:
        shutil.copy2(f, path / "graphs" / f.name)
    return path


def content(dbase) -> dict:
    """Everything a loaded database holds, as comparable plain data."""
    out = {"header": (dbase.name, dbase.description, dbase.k1, dbase.k2, dbase.k3, dbase.labels)}
    for gid, m in dbase.graphs.items():
        g = m.graph
        out[gid] = (m.id, m.topology, m.provenance, dict(g.graph), list(g.nodes(data=True)),
                    list(g.edges(data=True)), {n: list(g.adj[n]) for n in g})
    return out


def from_files(path) -> dict:
    """Ground truth straight from the YAML files: id -> (topology, nodes, edge set)."""
    out = {}
    for f in sorted((Path(path) / "graphs").glob("*.yaml")):
        d = yaml.safe_load(f.read_text())
        out[d["id"]] = (d["topology"], [(nd["id"], {k: nd[k] for k in nd if k != "id"})
                                        for nd in d["nodes"]],
                        {frozenset(e) for e in d["edges"]})
    return out


def as_truth(dbase) -> dict:
    return {gid: (m.topology, list(m.graph.nodes(data=True)), {frozenset(e) for e in m.graph.edges})
            for gid, m in dbase.graphs.items()}


def no_yaml(monkeypatch):
    """Make any YAML read fail, so a load that succeeds came from the index."""
    def refuse(path):
        raise AssertionError(f"YAML read although the index is valid: {path}")
    monkeypatch.setattr(database_mod, "read_yaml", refuse)


def test_index_is_written_and_gives_the_same_content(db, monkeypatch, capsys):
    plain = load_database(db, use_index=False)
    assert not (db / INDEX_NAME).exists()          # use_index=False writes nothing
    first = load_database(db)                       # cold: reads YAML, writes the index
    assert (db / INDEX_NAME).is_file()
    no_yaml(monkeypatch)
    warm = load_database(db)
    assert len(warm) == N_SAMPLE
    assert content(warm) == content(first) == content(plain)
    assert as_truth(warm) == from_files(db)
    assert capsys.readouterr().err == ""            # a missing index is built silently


def test_index_rebuilt_after_a_graph_file_changes(db):
    load_database(db)
    gid = sorted(load_database(db).graphs)[3]
    m = load_database(db).graphs[gid]
    node = next(iter(m.graph.nodes))
    new_label = "FULL" if m.graph.nodes[node]["label"] != "FULL" else "HEAD"
    write_graph(db, relabel(m, {node: new_label}, topology="edited"))
    again = load_database(db)
    assert again.graphs[gid].topology == "edited"
    assert again.graphs[gid].graph.nodes[node]["label"] == new_label
    assert as_truth(again) == from_files(db)


def test_index_rebuilt_after_a_graph_file_is_added_or_removed(db):
    before = load_database(db)
    src = before.graphs[sorted(before.graphs)[0]]
    added = type(src)("zz-added", src.topology, dict(src.provenance), src.graph.copy())
    write_graph(db, added)
    assert "zz-added" in load_database(db).graphs
    victim = sorted(before.graphs)[1]
    remove_graph(db, victim)
    after = load_database(db)
    assert victim not in after.graphs and "zz-added" in after.graphs
    assert len(after) == N_SAMPLE
    assert as_truth(after) == from_files(db)


def test_replaced_file_with_same_size_and_mtime_is_noticed(db):
    """An atomic rewrite (new inode) changes the stamp even if size and mtime_ns do not."""
    load_database(db)
    f = sorted((db / "graphs").glob("*.yaml"))[0]
    st = f.stat()
    text = f.read_text()
    d = yaml.safe_load(text)
    swapped = text.replace(d["topology"], d["topology"][::-1], 1)
    assert len(swapped) == len(text) and swapped != text
    tmp = f.with_suffix(".new")
    tmp.write_text(swapped)
    os.utime(tmp, ns=(st.st_atime_ns, st.st_mtime_ns))
    os.replace(tmp, f)
    assert f.stat().st_size == st.st_size and f.stat().st_mtime_ns == st.st_mtime_ns
    assert load_database(db).graphs[d["id"]].topology == d["topology"][::-1]


def _flip_last_byte(p):
    data = bytearray(p.read_bytes())
    data[-2] ^= 0x01
    p.write_bytes(bytes(data))


@pytest.mark.parametrize("damage", [
    lambda p: p.write_bytes(p.read_bytes()[: len(p.read_bytes()) // 2]),   # truncated
    _flip_last_byte,                                                       # one bit flipped
    lambda p: p.write_bytes(b"garbage"),                                   # not an index
    lambda p: p.write_bytes(p.read_bytes().replace(
        f'"version": {index_mod.INDEX_VERSION}'.encode(), b'"version": 99', 1)),
    lambda p: p.write_bytes(b""),                                          # empty
], ids=["truncated", "bitflip", "garbage", "version", "empty"])
def test_damaged_index_is_not_trusted(db, capsys, damage):
    truth = content(load_database(db, use_index=False))
    load_database(db)
    idx = db / INDEX_NAME
    damage(idx)
    capsys.readouterr()
    loaded = load_database(db)
    err = capsys.readouterr().err
    assert content(loaded) == truth
    assert err.count("\n") == 1 and str(idx) in err and "rebuilding" in err
    assert index_mod.decode_index(idx.read_bytes(), list_graph_files(db).stamp)[0] is not None


def test_index_with_valid_checksum_but_other_content_is_not_used_when_stale(db, monkeypatch):
    """The stamp ties the index to the files: an index built for another DB state is not used."""
    load_database(db)
    old = (db / INDEX_NAME).read_bytes()
    gid = sorted(load_database(db).graphs)[0]
    remove_graph(db, gid)
    (db / INDEX_NAME).write_bytes(old)              # intact, checksum fine, but stale
    assert gid not in load_database(db).graphs


def test_read_only_database_loads_without_index(db, monkeypatch):
    """mkstemp in a read-only directory fails: the database still loads, from YAML."""
    def refuse(*a, **k):
        raise PermissionError(13, "Permission denied")
    monkeypatch.setattr(index_mod, "atomic_open", refuse)
    truth = content(load_database(db, use_index=False))
    assert content(load_database(db)) == truth
    assert not (db / INDEX_NAME).exists()


def test_read_only_directory_for_real(db):
    modes = {p: p.stat().st_mode for p in (db, db / "graphs")}
    for p in modes:
        p.chmod(stat.S_IRUSR | stat.S_IXUSR | stat.S_IRGRP | stat.S_IXGRP)
    try:
        if os.access(db, os.W_OK):
            pytest.skip("running with privileges that ignore directory permissions")
        truth = as_truth(load_database(db))
        assert truth == from_files(db) and not (db / INDEX_NAME).exists()
    finally:
        for p, mode in modes.items():
            p.chmod(mode)


def test_graph_errors_name_the_real_path(db):
    f = graph_path(db, sorted(load_database(db).graphs)[0])
    f.write_text(f.read_text().replace("label: ", "label: X", 1))
    with pytest.raises(database_mod.MGDBError) as info:
        load_database(db)
    assert str(info.value).startswith(f"{f}: nodes[0].label: unknown label 'X")


def test_two_processes_rebuilding_at_once_both_succeed(db):
    """Both rename a complete file into place; whichever survives verifies."""
    truth = content(load_database(db, use_index=False))
    code = ("import sys; from volcap.mgdb.database import load_database; "
            "print(len(load_database(sys.argv[1])))")
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    for _ in range(2):
        (db / INDEX_NAME).unlink(missing_ok=True)
        procs = [subprocess.Popen([sys.executable, "-c", code, str(db)], env=env,
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
                 for _ in range(2)]
        outs = [p.communicate(timeout=120) for p in procs]
        assert [p.returncode for p in procs] == [0, 0], outs
        assert [o for o, _ in outs] == [f"{N_SAMPLE}\n"] * 2 and [e for _, e in outs] == ["", ""]
        assert not [p for p in db.iterdir() if p.name.endswith(".tmp")]
        assert index_mod.decode_index((db / INDEX_NAME).read_bytes(),
                                      list_graph_files(db).stamp)[0] is not None
        assert content(load_database(db)) == truth


def test_non_json_provenance_is_not_indexed(db):
    """YAML timestamps have no exact JSON form: such a database loads from YAML every time."""
    f = sorted((db / "graphs").glob("*.yaml"))[0]
    f.write_text(f.read_text().replace("provenance:\n", "provenance:\n  when: 2026-01-01\n", 1))
    loaded = load_database(db)
    assert not (db / INDEX_NAME).exists()
    assert str(loaded.graphs[f.stem].provenance["when"]) == "2026-01-01"


def test_one_safe_reader_with_libyaml():
    assert SAFE_LOADER is (yaml.CSafeLoader if yaml.__with_libyaml__ else yaml.SafeLoader)
    with pytest.raises(MalformedYAMLError):          # no object construction, ever
        load_yaml("!!python/object/apply:os.system ['true']\n", "x.yaml")
    with pytest.raises(MalformedYAMLError) as info:
        load_yaml("a: 1\nb: [\n  - {c: 2\n", "x.yaml")
    assert str(info.value).startswith("x.yaml: malformed YAML at line ") and info.value.line >= 3
    assert load_yaml("a: [1, 2.5, x]\n") == {"a": [1, 2.5, "x"]}


def test_stale_index_reparses_only_the_changed_files(db, monkeypatch):
    load_database(db)
    names = sorted(p.name for p in (db / "graphs").glob("*.yaml"))
    f = db / "graphs" / names[5]
    f.write_text(f.read_text().replace("topology: ", "topology: x", 1))
    read = []
    real = database_mod.read_yaml
    monkeypatch.setattr(database_mod, "read_yaml", lambda p: (read.append(Path(p).name), real(p))[1])
    loaded = load_database(db)
    assert read == ["mgdb.yaml", names[5]]
    assert loaded.graphs[f.stem].topology.startswith("x")
    assert as_truth(loaded) == from_files(db)
    monkeypatch.setattr(database_mod, "read_yaml", real)
    (db / "mgdb.yaml").write_text((db / "mgdb.yaml").read_text() + "\n")   # header changed:
    read.clear()                                                           # everything again
    monkeypatch.setattr(database_mod, "read_yaml", lambda p: (read.append(Path(p).name), real(p))[1])
    load_database(db)
    assert len(read) == 1 + N_SAMPLE


def test_columns_give_back_every_entry_exactly(db):
    """graph_dict of every column row equals the YAML file's checked contents."""
    raw = [yaml.safe_load(f.read_text()) for f in sorted((db / "graphs").glob("*.yaml"))]
    cols = index_mod.columns_from_dicts(raw)
    for r, d in enumerate(raw):
        back = index_mod.graph_dict(cols, r)
        want = {k: d[k] for k in ("id", "topology", "provenance", "edges", "cycle_rank") if k in d}
        want["nodes"] = [{k: nd[k] for k in ("id", "label", "length", "volume", "height") if k in nd}
                         for nd in d["nodes"]]
        assert back == want
        assert [type(n["id"]) for n in back["nodes"]] == [type(n["id"]) for n in d["nodes"]]


def test_string_node_ids_and_cycle_rank_survive_the_index(db, monkeypatch):
    f = sorted((db / "graphs").glob("*.yaml"))[0]
    d = yaml.safe_load(f.read_text())
    rename = {nd["id"]: f"b{nd['id']}" for nd in d["nodes"]}
    for nd in d["nodes"]:
        nd["id"] = rename[nd["id"]]
    d["edges"] = [[rename[u], rename[v]] for u, v in d["edges"]]
    d["cycle_rank"] = 2
    f.write_text(yaml.safe_dump(d, sort_keys=False))
    truth = content(load_database(db, use_index=False))
    load_database(db)
    no_yaml(monkeypatch)
    warm = load_database(db)
    assert content(warm) == truth
    assert list(warm.graphs[d["id"]].graph.nodes)[0] == d["nodes"][0]["id"]
    assert warm.graphs[d["id"]].cycle_rank == 2


def test_graph_table_builds_entries_only_when_read(db, monkeypatch):
    load_database(db)
    built = []
    real = database_mod.ModelGraph._from_checked
    monkeypatch.setattr(database_mod.ModelGraph, "_from_checked",
                        classmethod(lambda cls, d: (built.append(d["id"]), real(d))[1]))
    warm = load_database(db)
    ids = list(warm.graphs)
    assert ids == sorted(p.stem for p in (db / "graphs").glob("*.yaml")) and built == []
    assert len(warm) == N_SAMPLE and ids[3] in warm.graphs and "nope" not in warm.graphs
    assert warm.graphs.provenance(ids[2]) == yaml.safe_load(
        graph_path(db, ids[2]).read_text())["provenance"]
    m = warm.graphs[ids[1]]
    assert warm.graphs[ids[1]] is m and built == [ids[1]]
    with pytest.raises(KeyError):
        warm.graphs["nope"]


def test_graph_table_behaves_like_a_dict_when_changed(db):
    table = load_database(db).graphs
    plain = dict(load_database(db, use_index=False).graphs)
    ids = list(plain)
    assert table.unchanged()
    extra = type(plain[ids[0]])("zz-new", "T", {"kind": "synthetic", "pose": "x"},
                                plain[ids[0]].graph.copy())
    for t in (table, plain):
        t["zz-new"] = extra
        del t[ids[4]]
        t[ids[5]] = extra
    assert not table.unchanged()
    assert list(table) == list(plain) and len(table) == len(plain)
    assert all(table[k] is plain[k] for k in (ids[5], "zz-new"))
    assert ids[4] not in table and table.get(ids[4]) is None
    with pytest.raises(KeyError):
        del table[ids[4]]


def test_stats_from_columns_equal_stats_from_graphs(db):
    warm = load_database(db)
    assert database_stats(warm) == database_stats(
        type(warm)(warm.path, warm.name, warm.description, warm.k1, warm.k2,
                   dict(warm.graphs), warm.labels, warm.k3))


def test_validate_ignores_the_index(db):
    """An in-place edit that keeps size, mtime and inode fools the index, never validate."""
    load_database(db)
    f = sorted((db / "graphs").glob("*.yaml"))[0]
    st = f.stat()
    text = f.read_text()
    label = yaml.safe_load(text)["nodes"][0]["label"]
    broken = text.replace(f"label: {label}", f"label: {label[::-1]}", 1)
    assert len(broken) == len(text) and broken != text
    with open(f, "r+", encoding="utf-8") as fh:        # same inode, same size
        fh.write(broken)
    os.utime(f, ns=(st.st_atime_ns, st.st_mtime_ns))
    assert load_database(db).graphs[f.stem].graph.nodes[0]["label"] == label   # the cache
    problems = database_mod.validate_database(db)
    assert [p.file for p in problems] == [str(f)] and "unknown label" in problems[0].message
    with pytest.raises(database_mod.MGDBError):
        load_database(db, use_index=False)
