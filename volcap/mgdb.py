"""The Model Graph Database (MGDB) on disk: format v1 (paper section 2.3.2).

A database is a directory::

    DB/mgdb.yaml          name, description, schema_version: 1,
                          matching: {k1, k2[, k3]}, labels: [{name, joints, colour}]
    DB/graphs/<id>.yaml   one labelled model graph each

A model graph has one node per skeleton branch carrying its Table 1 ``label`` and
its normalised ``length`` and ``volume`` (each sums to 1 over the graph) and,
optionally (our extension, :mod:`volcap.attributes`), its normalised ``height``
in [0, 1]; an edge joins two branches that share a junction. Everything is validated on load and
every problem is reported as ``file: key: problem``. See docs/mgdb-format.md.
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import networkx as nx
import yaml

from .atomic import atomic_write_text
from .labels import LABELS

__all__ = ["SCHEMA_VERSION", "Problem", "MGDBError", "ModelGraph", "Database",
           "load_database", "validate_database", "create_database", "write_graph",
           "remove_graph", "graph_from_skeleton_graph", "next_id", "relabel",
           "label_table", "graph_path", "NORM_TOL"]

SCHEMA_VERSION = 1
#: Tolerance on the sums of the normalised attributes.
NORM_TOL = 1e-3
_ID_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.+-]*$")
_KINDS = {"synthetic", "captured"}


@dataclass(frozen=True)
class Problem:
    """One validation finding; ``str()`` gives ``file: key: problem``."""

    file: str
    key: str
    message: str

    def __str__(self) -> str:
        return f"{self.file}: {self.key}: {self.message}"


class MGDBError(ValueError):
    """A database (or entry) failed validation; the message lists every problem."""

    def __init__(self, problems):
        self.problems = list(problems)
        super().__init__("\n".join(str(p) for p in self.problems))


@dataclass(frozen=True, eq=False)
class ModelGraph:
    """One labelled model graph of the MGDB.

    Parameters
    ----------
    id : str
        Entry id, also the file stem ``graphs/<id>.yaml``.
    topology : str
        Topology class name (e.g. a :func:`volcap.labels.topology_signature`).
    provenance : dict
        Where the entry came from (``kind: synthetic`` or ``kind: captured``).
    graph : networkx.Graph
        Nodes carry ``label`` (Table 1), ``length`` and ``volume`` (normalised,
        dimensionless) and optionally ``height`` (in [0, 1], our extension). ``graph.graph["cycle_rank"]`` is set when stored explicitly.
    """

    id: str
    topology: str
    provenance: dict
    graph: nx.Graph

    @property
    def labels(self) -> dict:
        return {n: d["label"] for n, d in self.graph.nodes(data=True)}

    @property
    def cycle_rank(self) -> int:
        """Independent loops; stored value if any, else ``E - V + components``."""
        g = self.graph
        if "cycle_rank" in g.graph:
            return int(g.graph["cycle_rank"])
        return g.number_of_edges() - g.number_of_nodes() + nx.number_connected_components(g)

    def to_dict(self) -> dict:
        """Plain-data form, exactly as written to ``graphs/<id>.yaml``."""
        nodes = [{"id": n, "label": str(d["label"]), "length": float(d["length"]),
                  "volume": float(d["volume"]),
                  **({"height": float(d["height"])} if "height" in d else {})}
                 for n, d in self.graph.nodes(data=True)]
        order = {n: i for i, n in enumerate(self.graph.nodes)}
        edges = sorted(([u, v] if order[u] <= order[v] else [v, u]
                        for u, v in self.graph.edges), key=lambda e: (order[e[0]], order[e[1]]))
        out = {"id": self.id, "topology": self.topology,
               "provenance": _plain(self.provenance), "nodes": nodes, "edges": edges}
        if "cycle_rank" in self.graph.graph:
            out["cycle_rank"] = int(self.graph.graph["cycle_rank"])
        return out

    @classmethod
    def from_dict(cls, data, file: str = "<graph>") -> "ModelGraph":
        """Build from plain data; raises :class:`MGDBError` listing every problem."""
        problems = check_graph_dict(data, file)
        if problems:
            raise MGDBError(problems)
        g = nx.Graph()
        for nd in data["nodes"]:
            extra = {"height": float(nd["height"])} if "height" in nd else {}
            g.add_node(nd["id"], label=nd["label"], length=float(nd["length"]),
                       volume=float(nd["volume"]), **extra)
        g.add_edges_from(tuple(e) for e in data["edges"])
        if "cycle_rank" in data:
            g.graph["cycle_rank"] = int(data["cycle_rank"])
        return cls(str(data["id"]), str(data["topology"]), dict(data["provenance"]), g)

    def same_content(self, other: "ModelGraph") -> bool:
        """True if both entries are identical apart from their ids."""
        a, b = self.to_dict(), other.to_dict()
        a.pop("id"), b.pop("id")
        return a == b


@dataclass(frozen=True, eq=False)
class Database:
    """A loaded MGDB: header fields and the model graphs by id.

    ``k1`` and ``k2`` weight the volume and length terms of the node
    substitution cost (section 3.1, both 1 by default); ``k3`` weights the
    branch-height term (our extension, ``matching.k3``; 0 = the paper).
    """

    path: Path
    name: str
    description: str
    k1: float
    k2: float
    graphs: dict = field(default_factory=dict)
    labels: tuple = ()
    k3: float = 0.0

    def __len__(self) -> int:
        return len(self.graphs)


def _plain(obj):
    """Recursively turn tuples/numpy scalars into YAML-safe plain data."""
    if isinstance(obj, Mapping):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if hasattr(obj, "item") and not isinstance(obj, (str, bytes)):
        return obj.item()
    return obj


def _is_num(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def label_table() -> list[dict]:
    """Table 1 as written in ``mgdb.yaml``: name, joint count and display colour."""
    return [{"name": lab.name, "joints": lab.n_joints, "colour": list(lab.color)}
            for lab in LABELS.values()]


def graph_path(db_path, graph_id: str) -> Path:
    return Path(db_path) / "graphs" / f"{graph_id}.yaml"


# --------------------------------------------------------------------- checks

def check_header_dict(data, file: str = "mgdb.yaml") -> list[Problem]:
    """Problems of the ``mgdb.yaml`` contents (schema, matching, label table)."""
    P = lambda key, msg: Problem(file, key, msg)  # noqa: E731
    if not isinstance(data, Mapping):
        return [P("<root>", f"expected a mapping, got {type(data).__name__}")]
    out = []
    if "schema_version" not in data:
        out.append(P("schema_version", "missing key"))
    elif data["schema_version"] != SCHEMA_VERSION:
        out.append(P("schema_version", f"unsupported version {data['schema_version']!r}"
                                        f" (this toolkit reads {SCHEMA_VERSION})"))
    for key in ("name",):
        if key not in data:
            out.append(P(key, "missing key"))
        elif not isinstance(data[key], str) or not data[key]:
            out.append(P(key, "expected a non-empty string"))
    if "description" in data and not isinstance(data["description"], (str, type(None))):
        out.append(P("description", "expected a string"))
    m = data.get("matching", {})
    if not isinstance(m, Mapping):
        out.append(P("matching", "expected a mapping {k1, k2, k3}"))
    else:
        for k in ("k1", "k2", "k3"):
            if k in m and not (_is_num(m[k]) and m[k] >= 0):
                out.append(P(f"matching.{k}", f"expected a number >= 0, got {m[k]!r}"))
    labels = data.get("labels")
    if labels is None:
        out.append(P("labels", "missing key"))
    elif not isinstance(labels, list):
        out.append(P("labels", "expected a list of {name, joints, colour}"))
    else:
        seen = set()
        for i, lab in enumerate(labels):
            key = f"labels[{i}]"
            if not isinstance(lab, Mapping) or "name" not in lab:
                out.append(P(key, "expected a mapping with a name"))
                continue
            name = lab["name"]
            if name not in LABELS:
                out.append(P(f"{key}.name", f"unknown label {name!r} (not in Table 1)"))
                continue
            if name in seen:
                out.append(P(f"{key}.name", f"duplicate label {name!r}"))
            seen.add(name)
            if "joints" in lab and lab["joints"] != LABELS[name].n_joints:
                out.append(P(f"{key}.joints", f"{lab['joints']!r} disagrees with Table 1"
                                              f" ({LABELS[name].n_joints})"))
            col = lab.get("colour")
            if col is not None and not (isinstance(col, list) and len(col) == 3 and
                                        all(isinstance(c, int) and 0 <= c <= 255 for c in col)):
                out.append(P(f"{key}.colour", "expected [r, g, b] integers 0-255"))
    return out


def _check_provenance(prov, P) -> list[Problem]:
    if not isinstance(prov, Mapping):
        return [P("provenance", "expected a mapping")]
    kind = prov.get("kind")
    if kind not in _KINDS:
        return [P("provenance.kind", f"expected one of {sorted(_KINDS)}, got {kind!r}")]
    out = []
    if kind == "captured":
        for k in ("capture", "frame"):
            if k not in prov:
                out.append(P(f"provenance.{k}", "missing key"))
    elif not any(k in prov for k in ("pose", "name", "bvh")):
        out.append(P("provenance.pose", "missing key (synthetic entries name a pose or a bvh)"))
    elif "bvh" in prov and "frame" not in prov:
        out.append(P("provenance.frame", "missing key (a bvh entry names its frame)"))
    return out


def check_graph_dict(data, file: str, labels: set | None = None) -> list[Problem]:
    """Problems of one ``graphs/<id>.yaml`` contents.

    ``labels`` is the database's label table (defaults to all of Table 1).
    """
    P = lambda key, msg: Problem(file, key, msg)  # noqa: E731
    if not isinstance(data, Mapping):
        return [P("<root>", f"expected a mapping, got {type(data).__name__}")]
    allowed = set(LABELS) if labels is None else labels
    out = []
    for key in ("id", "topology", "provenance", "nodes", "edges"):
        if key not in data:
            out.append(P(key, "missing key"))
    if "id" in data and not (isinstance(data["id"], str) and _ID_RE.match(data["id"])):
        out.append(P("id", f"expected an id of letters, digits, '_.+-', got {data['id']!r}"))
    if "topology" in data and not (isinstance(data["topology"], str) and data["topology"]):
        out.append(P("topology", "expected a non-empty string"))
    if "provenance" in data:
        out += _check_provenance(data["provenance"], P)
    if "cycle_rank" in data and not (isinstance(data["cycle_rank"], int)
                                     and not isinstance(data["cycle_rank"], bool)
                                     and data["cycle_rank"] >= 0):
        out.append(P("cycle_rank", "expected an integer >= 0"))
    nodes = data.get("nodes")
    ids: list = []
    if "nodes" in data:
        if not isinstance(nodes, list) or not nodes:
            out.append(P("nodes", "expected a non-empty list"))
            nodes = []
        sums = {"length": 0.0, "volume": 0.0}
        attrs_ok = True
        with_height = [isinstance(nd, Mapping) and "height" in nd for nd in nodes]
        for i, nd in enumerate(nodes):
            key = f"nodes[{i}]"
            if not isinstance(nd, Mapping):
                out.append(P(key, "expected a mapping {id, label, length, volume}"))
                attrs_ok = False
                continue
            for k in ("id", "label", "length", "volume"):
                if k not in nd:
                    out.append(P(f"{key}.{k}", "missing key"))
            if "id" in nd:
                nid = nd["id"]
                if not isinstance(nid, (int, str)) or isinstance(nid, bool):
                    out.append(P(f"{key}.id", f"expected an integer or string, got {nid!r}"))
                elif nid in ids:
                    out.append(P(f"{key}.id", f"duplicate node id {nid!r}"))
                else:
                    ids.append(nid)
            if "label" in nd and nd["label"] not in allowed:
                out.append(P(f"{key}.label", f"unknown label {nd['label']!r}"))
            for k in ("length", "volume"):
                if k not in nd:
                    attrs_ok = False
                    continue
                v = nd[k]
                if not _is_num(v):
                    out.append(P(f"{key}.{k}", f"expected a number, got {v!r}"))
                    attrs_ok = False
                elif not 0.0 <= v <= 1.0:
                    out.append(P(f"{key}.{k}", f"{v!r} not normalised (outside [0, 1])"))
                    attrs_ok = False
                else:
                    sums[k] += v
            # optional (our extension): a per-node position, not a share, so no sum
            if "height" in nd:
                h = nd["height"]
                if not _is_num(h):
                    out.append(P(f"{key}.height", f"expected a number, got {h!r}"))
                elif not 0.0 <= h <= 1.0:
                    out.append(P(f"{key}.height", f"{h!r} not normalised (outside [0, 1])"))
            elif any(with_height):
                out.append(P(f"{key}.height", "missing key (other nodes of this graph have "
                                              "a height: give it to all nodes or none)"))
        if attrs_ok and nodes:
            for k, s in sums.items():
                if abs(s - 1.0) > NORM_TOL:
                    out.append(P(f"nodes.{k}", f"not normalised: sums to {s:.6g}, expected 1"))
    edges = data.get("edges")
    if "edges" in data:
        if not isinstance(edges, list):
            out.append(P("edges", "expected a list of [id, id] pairs"))
            edges = []
        seen = set()
        ok_edges = []
        for i, e in enumerate(edges):
            key = f"edges[{i}]"
            if not (isinstance(e, list) and len(e) == 2):
                out.append(P(key, f"expected [id, id], got {e!r}"))
                continue
            bad = [x for x in e if x not in ids]
            if bad:
                out.append(P(key, f"names missing node {bad[0]!r}"))
                continue
            if e[0] == e[1]:
                out.append(P(key, f"self-loop on node {e[0]!r}"))
                continue
            pair = frozenset(e)
            if pair in seen:
                out.append(P(key, f"duplicate edge {e!r}"))
            seen.add(pair)
            ok_edges.append(e)
        if ids and len(ids) == len(nodes or []):
            g = nx.Graph()
            g.add_nodes_from(ids)
            g.add_edges_from(tuple(e) for e in ok_edges)
            n_comp = nx.number_connected_components(g)
            if n_comp > 1:
                out.append(P("edges", f"graph is disconnected ({n_comp} components)"))
    return out


# ------------------------------------------------------------------- reading

def _read_yaml(path: Path, file: str, problems: list):
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        problems.append(Problem(file, "<file>", f"cannot read: {exc.strerror or exc}"))
        return None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        what = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        problems.append(Problem(file, "<yaml>", f"malformed YAML{where}: {what}"))
        return None


def _scan(path) -> tuple[list[Problem], dict | None, dict]:
    """Read and check everything; return (problems, header, {id: ModelGraph})."""
    root = Path(path)
    problems: list[Problem] = []
    head_file = root / "mgdb.yaml"
    if not root.is_dir():
        return [Problem(str(root), "<dir>", "not a directory")], None, {}
    if not head_file.is_file():
        return [Problem("mgdb.yaml", "<file>", f"missing (is {root} an MGDB?)")], None, {}
    header = _read_yaml(head_file, "mgdb.yaml", problems)
    if header is not None:
        problems += check_header_dict(header)
    allowed = None
    if isinstance(header, Mapping) and isinstance(header.get("labels"), list):
        allowed = {lab.get("name") for lab in header["labels"] if isinstance(lab, Mapping)}
    graphs: dict[str, ModelGraph] = {}
    owner: dict[str, str] = {}
    gdir = root / "graphs"
    files = sorted(gdir.glob("*.yaml")) if gdir.is_dir() else []
    for f in files:
        rel = f"graphs/{f.name}"
        data = _read_yaml(f, rel, problems)
        if data is None and not any(p.file == rel for p in problems):
            problems.append(Problem(rel, "<root>", "empty file"))
        if data is None:
            continue
        ps = check_graph_dict(data, rel, allowed)
        gid = data.get("id") if isinstance(data, Mapping) else None
        if isinstance(gid, str) and gid != f.stem:
            ps.append(Problem(rel, "id", f"id {gid!r} differs from the file name {f.stem!r}"))
        if isinstance(gid, str) and gid in owner:
            ps.append(Problem(rel, "id", f"duplicate graph id {gid!r} (also in {owner[gid]})"))
        problems += ps
        if not ps:
            owner[gid] = rel
            graphs[gid] = ModelGraph.from_dict(data, rel)
        elif isinstance(gid, str):
            owner.setdefault(gid, rel)
    return problems, header, graphs


def validate_database(path) -> list[Problem]:
    """Check a database directory; return every problem found (empty if valid).

    Checks: schema version, missing keys and wrong types, unknown labels,
    attributes not normalised (``length`` and ``volume`` each in [0, 1] and
    summing to 1 within ``NORM_TOL``), edges naming missing nodes, duplicate
    node ids, duplicate graph ids (id vs file name and across files),
    disconnected graphs and malformed YAML (read with ``yaml.safe_load``).
    """
    return _scan(path)[0]


def load_database(path) -> Database:
    """Load and validate a database; raises :class:`MGDBError` on any problem."""
    problems, header, graphs = _scan(path)
    if problems:
        raise MGDBError(problems)
    m = header.get("matching") or {}
    return Database(Path(path), header["name"], header.get("description") or "",
                    float(m.get("k1", 1.0)), float(m.get("k2", 1.0)), graphs,
                    tuple(lab["name"] for lab in header["labels"]),
                    float(m.get("k3", 0.0)))


# ------------------------------------------------------------------- writing

def _lock(db_path):
    # Imported lazily: the lock lives with the authoring tools.
    from .lock import database_lock
    return database_lock(db_path, role="writer")


def _dump(data) -> str:
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, allow_unicode=True)


def create_database(path, name: str, description: str = "", k1: float = 1.0,
                    k2: float = 1.0, *, k3: float = 0.0) -> Database:
    """Create an empty database directory (refuses to overwrite an existing one).

    ``k1``, ``k2``, ``k3`` are written as ``matching:``; ``k3 = 0`` (the
    default) is the paper's cost, without the branch-height term.
    """
    root = Path(path)
    if (root / "mgdb.yaml").exists():
        raise ValueError(f"{root / 'mgdb.yaml'}: already exists")
    (root / "graphs").mkdir(parents=True, exist_ok=True)
    header = {"name": name, "description": description, "schema_version": SCHEMA_VERSION,
              "matching": {"k1": float(k1), "k2": float(k2), "k3": float(k3)},
              "labels": label_table()}
    problems = check_header_dict(header)
    if problems:
        raise MGDBError(problems)
    with _lock(root):
        atomic_write_text(root / "mgdb.yaml", _dump(header))
    return Database(root, name, description, float(k1), float(k2), {},
                    tuple(LABELS), float(k3))


def write_graph(db_path, model: ModelGraph) -> Path:
    """Validate ``model`` and write it as ``graphs/<id>.yaml`` atomically (under the lock).

    Overwrites an entry with the same id. Raises :class:`MGDBError` if the
    entry is invalid, so nothing invalid ever reaches the database.
    """
    root = Path(db_path)
    if not (root / "mgdb.yaml").is_file():
        raise ValueError(f"{root}: not an MGDB (no mgdb.yaml)")
    data = model.to_dict()
    target = graph_path(root, model.id)
    problems = check_graph_dict(data, f"graphs/{model.id}.yaml")
    if problems:
        raise MGDBError(problems)
    with _lock(root):
        atomic_write_text(target, _dump(data))
    return target


def remove_graph(db_path, graph_id: str) -> None:
    """Delete entry ``graph_id`` (under the lock); ``KeyError`` if absent."""
    root = Path(db_path)
    target = graph_path(root, graph_id)
    if not _ID_RE.match(str(graph_id)):
        raise KeyError(f"invalid graph id {graph_id!r}")
    with _lock(root):
        if not target.is_file():
            raise KeyError(f"{root}: no graph {graph_id!r}")
        os.unlink(target)
        from .atomic import _fsync_dir
        _fsync_dir(target.parent)


def relabel(model: ModelGraph, labels: Mapping, topology: str | None = None) -> ModelGraph:
    """A copy of ``model`` with some node labels (and optionally the topology) changed."""
    g = model.graph.copy()
    for n, lab in labels.items():
        if n not in g:
            raise KeyError(f"{model.id}: no node {n!r} (nodes: {list(g.nodes)})")
        if lab not in LABELS:
            raise KeyError(f"unknown label {lab!r}")
        g.nodes[n]["label"] = lab
    return ModelGraph(model.id, topology or model.topology, dict(model.provenance), g)


def graph_from_skeleton_graph(g: nx.Graph, labels: Mapping, *, id: str, topology: str,
                              provenance: Mapping) -> ModelGraph:
    """Model graph from a skeleton graph (section 2.3.1) and per-branch labels.

    Keeps only ``label``, ``length``, ``volume`` and, when present, ``height``
    of each node; ``length`` and ``volume`` are renormalised to sum to 1 (a
    no-op for graphs the pipeline already normalised). Nodes missing from ``labels`` become ``UNLABELED``.
    A stored ``cycle_rank`` in ``g.graph`` is kept.
    """
    out = nx.Graph()
    tot = {k: sum(float(d.get(k, 0.0)) for _, d in g.nodes(data=True)) for k in ("length", "volume")}
    for n, d in g.nodes(data=True):
        node_id = n.item() if hasattr(n, "item") else n
        attrs = {}
        for k in ("length", "volume"):
            if k not in d:
                raise ValueError(f"skeleton graph: node {n!r}: missing attribute {k!r}")
            attrs[k] = float(d[k]) / tot[k] if tot[k] > 0 else 0.0
        if "height" in d:
            attrs["height"] = float(d["height"])
        out.add_node(node_id, label=str(labels.get(n, "UNLABELED")), **attrs)
    for u, v in g.edges:
        if u != v:
            out.add_edge(u.item() if hasattr(u, "item") else u, v.item() if hasattr(v, "item") else v)
    if "cycle_rank" in g.graph:
        out.graph["cycle_rank"] = int(g.graph["cycle_rank"])
    return ModelGraph(str(id), str(topology), _plain(dict(provenance)), out)


def next_id(db: Database, prefix: str) -> str:
    """The next free id ``<prefix>-NNNN`` (one past the largest used number)."""
    pat = re.compile(rf"^{re.escape(prefix)}-(\d+)$")
    used = [int(m.group(1)) for gid in db.graphs if (m := pat.match(gid))]
    n = max(used, default=0) + 1
    while f"{prefix}-{n:04d}" in db.graphs:
        n += 1
    return f"{prefix}-{n:04d}"
