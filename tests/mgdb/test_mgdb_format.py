"""MGDB format v1: round trip, and validation of corrupted copies (issue 4)."""

from __future__ import annotations

import shutil

import networkx as nx
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from volcap.labels import LABEL_NAMES, topology_signature
from volcap.mgdb.database import (Database, ModelGraph, create_database, graph_from_skeleton_graph,
                                  load_database, next_id, relabel, remove_graph, validate_database,
                                  write_graph)
from volcap.mgdb.schema import MGDBError, Problem

# A free-limbs star: body in the middle, head, two arms, two legs (Fig. 9 topology).
STAR = {0: ("BODY", 0.20, 0.40), 1: ("HEAD", 0.12, 0.15), 2: ("ARM_A", 0.17, 0.08),
        3: ("ARM_B", 0.17, 0.08), 4: ("LEG_A", 0.17, 0.145), 5: ("LEG_B", 0.17, 0.145)}


def star_model(gid="syn-0001", pose="T"):
    g = nx.Graph()
    for n, (lab, length, vol) in STAR.items():
        g.add_node(n, label=lab, length=length, volume=vol)
    g.add_edges_from((0, n) for n in range(1, 6))
    labels = [lab for lab, _, _ in STAR.values()]
    return ModelGraph(gid, topology_signature(labels, 0),
                      {"kind": "synthetic", "pose": pose, "seed": 1,
                       "body": {"height_scale": 1.0, "thickness_scale": 1.0}}, g)


def chain_model(gid="cap-0001"):
    g = nx.path_graph(3)
    for n, (lab, length, vol) in enumerate([("ARM_C", 0.5, 0.3), ("HEAD_BODY_UPARMS", 0.3, 0.5),
                                            ("BODY_LEGS", 0.2, 0.2)]):
        g.nodes[n].update(label=lab, length=length, volume=vol)
    return ModelGraph(gid, "chain", {"kind": "captured", "capture": "cap1", "frame": 7,
                                     "reviewer": "ann", "labelled_at": "2026-01-01T00:00:00+00:00"}, g)


@pytest.fixture
def db(tmp_path):
    path = tmp_path / "db"
    create_database(path, "test", "two graphs", k1=1.0, k2=0.5)
    write_graph(path, star_model())
    write_graph(path, chain_model())
    return path


def test_round_trip(db):
    loaded = load_database(db)
    assert isinstance(loaded, Database)
    assert (loaded.name, loaded.description, loaded.k1, loaded.k2) == ("test", "two graphs", 1.0, 0.5)
    assert sorted(loaded.graphs) == ["cap-0001", "syn-0001"]
    assert set(loaded.labels) == set(LABEL_NAMES)
    star = loaded.graphs["syn-0001"]
    ref = star_model()
    assert star.same_content(ref) and star.to_dict() == ref.to_dict()
    assert nx.is_isomorphic(star.graph, ref.graph)
    assert star.graph.nodes[1] == {"label": "HEAD", "length": 0.12, "volume": 0.15}
    assert star.topology == "ARM*2+BODY+HEAD+LEG*2/c0" and star.cycle_rank == 0
    assert ModelGraph.from_dict(star.to_dict()).to_dict() == star.to_dict()
    assert loaded.graphs["cap-0001"].provenance["reviewer"] == "ann"
    assert validate_database(db) == []


def test_explicit_cycle_rank_round_trips(tmp_path):
    create_database(tmp_path / "d", "d")
    m = chain_model("loop")
    m.graph.graph["cycle_rank"] = 1
    write_graph(tmp_path / "d", m)
    back = load_database(tmp_path / "d").graphs["loop"]
    assert back.cycle_rank == 1 and back.to_dict()["cycle_rank"] == 1


def test_write_is_atomic_and_leaves_no_temp(db):
    files = sorted(p.name for p in (db / "graphs").iterdir())
    assert files == ["cap-0001.yaml", "syn-0001.yaml"]


def test_write_refuses_invalid_entry(db):
    bad = relabel(star_model("bad"), {})
    bad.graph.nodes[0]["volume"] = 0.9      # sums now > 1
    with pytest.raises(MGDBError, match="graphs/bad.yaml: nodes.volume: not normalised"):
        write_graph(db, bad)
    assert not (db / "graphs" / "bad.yaml").exists()


def test_create_refuses_existing(db):
    with pytest.raises(ValueError, match="already exists"):
        create_database(db, "again")


def test_remove_and_next_id(db):
    assert next_id(load_database(db), "syn") == "syn-0002"
    assert next_id(load_database(db), "new") == "new-0001"
    remove_graph(db, "syn-0001")
    assert sorted(load_database(db).graphs) == ["cap-0001"]
    with pytest.raises(KeyError):
        remove_graph(db, "syn-0001")


def test_graph_from_skeleton_graph_keeps_only_attributes():
    g = nx.Graph()
    g.add_node(0, length=2.0, volume=30.0, points=[[0, 0, 0]], degree=1)
    g.add_node(1, length=2.0, volume=10.0, points=[[0, 0, 1]], degree=1)
    g.add_edge(0, 1, junction=(1, 2, 3))
    m = graph_from_skeleton_graph(g, {0: "BODY"}, id="x", topology="t",
                                  provenance={"kind": "captured", "capture": "c", "frame": 1})
    assert m.graph.nodes[0] == {"label": "BODY", "length": 0.5, "volume": 0.75}
    assert m.graph.nodes[1]["label"] == "UNLABELED"
    assert m.graph.edges[0, 1] == {}


def star_with_heights(gid="syn-0002"):
    m = star_model(gid)
    for n, h in zip(m.graph, [0.6, 0.95, 0.8, 0.78, 0.25, 0.27]):
        m.graph.nodes[n]["height"] = h
    return m


def test_height_and_k3_round_trip(tmp_path):
    path = tmp_path / "h"
    made = create_database(path, "h", k1=1.0, k2=0.5, k3=1.5)
    assert made.k3 == 1.5
    write_graph(path, star_with_heights())
    write_graph(path, chain_model())  # entries without heights may coexist
    loaded = load_database(path)
    assert (loaded.k1, loaded.k2, loaded.k3) == (1.0, 0.5, 1.5)
    star = loaded.graphs["syn-0002"]
    assert star.graph.nodes[1] == {"label": "HEAD", "length": 0.12, "volume": 0.15,
                                   "height": 0.95}
    assert star.to_dict() == star_with_heights().to_dict()
    assert star.to_dict()["nodes"][4]["height"] == 0.25
    assert "height" not in loaded.graphs["cap-0001"].to_dict()["nodes"][0]
    assert yaml.safe_load((path / "mgdb.yaml").read_text())["matching"]["k3"] == 1.5
    assert validate_database(path) == []


def test_k3_defaults_to_paper(tmp_path, db):
    assert load_database(db).k3 == 0.0 and create_database(tmp_path / "z", "z").k3 == 0.0
    # a header written before k3 existed loads with k3 = 0
    _edit(db / "mgdb.yaml", lambda d: d["matching"].pop("k3"))
    assert load_database(db).k3 == 0.0


def test_graph_from_skeleton_graph_keeps_height():
    g = nx.Graph()
    g.add_node(0, length=2.0, volume=30.0, height=0.8, points_m=[[0, 0, 1]])
    g.add_node(1, length=2.0, volume=10.0, height=0.1, points_m=[[0, 0, 0]])
    g.add_edge(0, 1)
    m = graph_from_skeleton_graph(g, {0: "BODY", 1: "LOWBODY"}, id="x", topology="t",
                                  provenance={"kind": "captured", "capture": "c", "frame": 1})
    assert m.graph.nodes[0] == {"label": "BODY", "length": 0.5, "volume": 0.75, "height": 0.8}
    assert m.to_dict()["nodes"][1]["height"] == 0.1


def test_write_refuses_bad_height(db):
    m = star_with_heights()
    m.graph.nodes[0]["height"] = -0.1
    with pytest.raises(MGDBError, match=r"nodes\[0\]\.height: -0.1 not normalised"):
        write_graph(db, m)


# ---------------------------------------------------------- corrupted copies

def _edit(path, fn):
    data = yaml.safe_load(path.read_text())
    fn(data)
    path.write_text(yaml.safe_dump(data, sort_keys=False))


def _set(d, key, value):
    d[key] = value


CORRUPTIONS = {
    "schema": ("mgdb.yaml", lambda d: _set(d, "schema_version", 2),
               "mgdb.yaml: schema_version: unsupported version 2"),
    "unknown label": ("graphs/syn-0001.yaml", lambda d: d["nodes"][1].update(label="TAIL"),
                      "graphs/syn-0001.yaml: nodes[1].label: unknown label 'TAIL'"),
    "not normalised": ("graphs/syn-0001.yaml", lambda d: d["nodes"][0].update(length=0.5),
                       "graphs/syn-0001.yaml: nodes.length: not normalised"),
    "out of range": ("graphs/syn-0001.yaml", lambda d: d["nodes"][0].update(volume=1.5),
                     "graphs/syn-0001.yaml: nodes[0].volume: 1.5 not normalised"),
    "missing node": ("graphs/syn-0001.yaml", lambda d: d["edges"].append([0, 9]),
                     "graphs/syn-0001.yaml: edges[5]: names missing node 9"),
    "duplicate node": ("graphs/syn-0001.yaml", lambda d: d["nodes"][2].update(id=1),
                       "graphs/syn-0001.yaml: nodes[2].id: duplicate node id 1"),
    "id vs file": ("graphs/syn-0001.yaml", lambda d: _set(d, "id", "cap-0001"),
                   "graphs/syn-0001.yaml: id: duplicate graph id 'cap-0001'"),
    "disconnected": ("graphs/syn-0001.yaml", lambda d: d["edges"].pop(),
                     "graphs/syn-0001.yaml: edges: graph is disconnected (2 components)"),
    "missing key": ("graphs/cap-0001.yaml", lambda d: d.pop("topology"),
                    "graphs/cap-0001.yaml: topology: missing key"),
    "wrong type": ("graphs/cap-0001.yaml", lambda d: d["nodes"][0].update(length="long"),
                   "graphs/cap-0001.yaml: nodes[0].length: expected a number"),
    "provenance": ("graphs/cap-0001.yaml", lambda d: d["provenance"].pop("frame"),
                   "graphs/cap-0001.yaml: provenance.frame: missing key"),
    "label table": ("mgdb.yaml", lambda d: d["labels"].append({"name": "WING"}),
                    "mgdb.yaml: labels[19].name: unknown label 'WING'"),
    # the optional height (our extension) and its weight k3
    "height range": ("graphs/syn-0001.yaml", lambda d: _heights(d, {2: 1.2}),
                     "graphs/syn-0001.yaml: nodes[2].height: 1.2 not normalised"),
    "height type": ("graphs/syn-0001.yaml", lambda d: _heights(d, {3: "up"}),
                    "graphs/syn-0001.yaml: nodes[3].height: expected a number"),
    "height partial": ("graphs/syn-0001.yaml", lambda d: _heights(d, {4: None}),
                       "graphs/syn-0001.yaml: nodes[4].height: missing key"),
    "k3": ("mgdb.yaml", lambda d: d["matching"].update(k3=-0.5),
           "mgdb.yaml: matching.k3: expected a number >= 0"),
}


def _heights(d, changes):
    """Give every node a valid height, then apply ``changes`` (None = remove)."""
    for i, nd in enumerate(d["nodes"]):
        nd["height"] = 0.1 * i
    for i, h in changes.items():
        if h is None:
            d["nodes"][i].pop("height")
        else:
            d["nodes"][i]["height"] = h


@pytest.mark.parametrize("name", sorted(CORRUPTIONS))
def test_each_corruption_is_caught_and_named(db, tmp_path, name):
    rel, fn, expected = CORRUPTIONS[name]
    copy = tmp_path / "copy"
    shutil.copytree(db, copy)
    _edit(copy / rel, fn)
    lines = [str(p) for p in validate_database(copy)]
    # problems name the file by its real path, not relative to the database
    assert any(line.startswith(f"{copy}/{expected}") for line in lines), lines
    with pytest.raises(MGDBError) as info:
        load_database(copy)
    assert f"{copy}/{expected}" in str(info.value)
    assert all(isinstance(p, Problem) for p in info.value.problems)


def test_id_differs_from_file_name(db):
    _edit(db / "graphs/syn-0001.yaml", lambda d: _set(d, "id", "other"))
    assert f"{db}/graphs/syn-0001.yaml: id: id 'other' differs from the file name 'syn-0001'" in \
        [str(p) for p in validate_database(db)]


def test_bad_yaml_is_reported_with_line(db):
    (db / "graphs/syn-0001.yaml").write_text("id: syn-0001\nnodes: [\n  - {id: 0\n")
    lines = [str(p) for p in validate_database(db)]
    assert any(line.startswith(f"{db}/graphs/syn-0001.yaml: <yaml>: malformed YAML at line") for line in lines)


def test_unsafe_yaml_tag_is_rejected(db):
    (db / "graphs/syn-0001.yaml").write_text("!!python/object/apply:os.system ['true']\n")
    lines = [str(p) for p in validate_database(db)]
    assert any("graphs/syn-0001.yaml: <yaml>: malformed YAML" in line for line in lines)


def test_every_problem_is_listed_not_just_the_first(db):
    _edit(db / "graphs/syn-0001.yaml", lambda d: (d["nodes"][1].update(label="TAIL"),
                                                   d["edges"].append([0, 42])))
    _edit(db / "mgdb.yaml", lambda d: _set(d, "schema_version", "one"))
    files_keys = {(p.file, p.key) for p in validate_database(db)}
    g = str(db / "graphs/syn-0001.yaml")
    assert {(str(db / "mgdb.yaml"), "schema_version"), (g, "nodes[1].label"),
            (g, "edges[5]")} <= files_keys


def test_missing_header(tmp_path):
    (tmp_path / "graphs").mkdir()
    assert [str(p) for p in validate_database(tmp_path)][0].startswith(f"{tmp_path}/mgdb.yaml: <file>: missing")


@st.composite
def labelled_trees(draw):
    n = draw(st.integers(1, 9))
    parents = [draw(st.integers(0, i - 1)) for i in range(1, n)]
    w_len = draw(st.lists(st.floats(0.01, 1.0), min_size=n, max_size=n))
    w_vol = draw(st.lists(st.floats(0.01, 1.0), min_size=n, max_size=n))
    labels = draw(st.lists(st.sampled_from(LABEL_NAMES), min_size=n, max_size=n))
    g = nx.Graph()
    for i in range(n):
        g.add_node(i, label=labels[i], length=w_len[i] / sum(w_len), volume=w_vol[i] / sum(w_vol))
    g.add_edges_from((i + 1, p) for i, p in enumerate(parents))
    return ModelGraph(f"g-{n}", topology_signature(labels, 0), {"kind": "synthetic", "pose": "p"}, g)


@settings(max_examples=40, deadline=None)
@given(labelled_trees())
def test_random_graphs_round_trip_through_yaml(m):
    back = ModelGraph.from_dict(yaml.safe_load(yaml.safe_dump(m.to_dict())))
    assert back.to_dict() == m.to_dict()
    assert nx.utils.graphs_equal(back.graph, m.graph)
