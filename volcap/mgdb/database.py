"""The Model Graph Database (MGDB) on disk: format v1 (paper section 2.3.2).

A database is a directory::

    DB/mgdb.yaml          name, description, schema_version: 1,
                          matching: {k1, k2[, k3]}, labels: [{name, joints, colour}]
    DB/graphs/<id>.yaml   one labelled model graph each

A model graph has one node per skeleton branch carrying its Table 1 ``label`` and
its normalised ``length`` and ``volume`` (each sums to 1 over the graph) and,
optionally (our extension, :mod:`volcap.matching.attributes`), its normalised ``height``
in [0, 1]; an edge joins two branches that share a junction. Everything is validated on load and
every problem is reported as ``file: key: problem``. See docs/mgdb-format.md.
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from volcap import lazy
from volcap.io.atomic import fsync_dir, atomic_write_text
from volcap.io.yamlio import MalformedYAMLError, read_yaml
from volcap.labels import LABELS
from volcap.mgdb.index import (
    Listing,
    columns_from_dicts,
    list_graph_files,
    read_index,
    write_index,
)
from volcap.mgdb.lock import database_lock
from volcap.mgdb.table import GraphTable

# The format checks live in mgdb_schema; re-exported here, where they always were.
from volcap.mgdb.schema import (
    ID_RE,
    SCHEMA_VERSION,
    MGDBError,
    Problem,
    check_graph_dict,
    check_header_dict,
)

# Building a graph needs networkx; reading the index or the header does not
# (``mgdb stats``, ``mgdb label``), so it is imported on first use.
nx = lazy.module("networkx")

__all__ = ["ModelGraph", "Database",
           "load_database", "validate_database", "create_database", "write_graph",
           "remove_graph", "graph_from_skeleton_graph", "next_id", "relabel",
           "label_table", "graph_path", "read_header", "read_entry"]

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
    def cycle_rank(self) -> int | None:
        """Independent loops of the skeleton, or None if the entry does not say.

        The stored ``cycle_rank`` if any, else the ``/c<loops>`` ending of a
        :func:`volcap.labels.topology_signature` topology name. It is not
        ``E - V + components`` of this graph: its nodes are branches and its
        edges join branches meeting at a junction (section 2.3.1), so a junction
        of k branches is a k-clique adding (k-1)(k-2)/2 cycles the skeleton
        does not have (a T pose's graph has 4, its skeleton none).
        """
        g = self.graph
        if "cycle_rank" in g.graph:
            return int(g.graph["cycle_rank"])
        _, sep, loops = self.topology.rpartition("/c")
        return int(loops) if sep and loops.isdigit() else None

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
        return cls._from_checked(data)

    @classmethod
    def _from_checked(cls, data) -> "ModelGraph":
        # ``data`` passed check_graph_dict (here or before it went into the index).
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
    ``graphs`` maps id -> :class:`ModelGraph`: a dict, or (from
    :func:`load_database`) a :class:`volcap.mgdb.table.GraphTable` that builds
    each entry when first read.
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


def label_table() -> list[dict]:
    """Table 1 as written in ``mgdb.yaml``: name, joint count and display colour."""
    return [{"name": lab.name, "joints": lab.n_joints, "colour": list(lab.color)}
            for lab in LABELS.values()]


def graph_path(db_path, graph_id: str) -> Path:
    return Path(db_path) / "graphs" / f"{graph_id}.yaml"


# ------------------------------------------------------------------- reading

def _read_yaml(path: Path, problems: list):
    try:
        return read_yaml(path)
    except OSError as exc:
        problems.append(Problem(str(path), "<file>", f"cannot read: {exc.strerror or exc}"))
    except MalformedYAMLError as exc:
        where = f" at line {exc.line}" if exc.line is not None else ""
        problems.append(Problem(str(path), "<yaml>", f"malformed YAML{where}: {exc.problem}"))
    return None


def _scan(path, listing: Listing | None = None, reuse: Mapping | None = None):
    """Read and check every file once; return (problems, header, raw).

    ``raw`` is the parsed contents of the valid graph files, in file name
    order (what the index holds). Problems name each file by its path (``path/graphs/<id>.yaml``).
    ``listing`` is the directory listing to read (taken before reading, so
    that a file changed meanwhile makes the index stamp stale, not wrong).
    ``reuse`` maps file names to contents that passed these checks under the
    same ``mgdb.yaml`` and whose files did not change since: not read again.
    """
    root = Path(path)
    problems: list[Problem] = []
    head_file = root / "mgdb.yaml"
    if not root.is_dir():
        return [Problem(str(root), "<dir>", "not a directory")], None, []
    if not head_file.is_file():
        return [Problem(str(head_file), "<file>", f"missing (is {root} an MGDB?)")], None, []
    n_read_problems = len(problems)
    header = _read_yaml(head_file, problems)
    if len(problems) == n_read_problems:  # read and parsed (possibly empty): check it
        problems += check_header_dict(header, str(head_file))
    allowed = None
    if isinstance(header, Mapping) and isinstance(header.get("labels"), list):
        allowed = {lab.get("name") for lab in header["labels"]
                   if isinstance(lab, Mapping) and isinstance(lab.get("name"), str)}
    raw: list = []
    owner: dict[str, str] = {}
    names = (listing or list_graph_files(root)).names
    for name in names:
        f = root / "graphs" / name
        file = str(f)
        if reuse and name in reuse:  # its id is its file stem: checked when it was indexed
            data = reuse[name]
            owner[data["id"]] = file
            raw.append(data)
            continue
        data = _read_yaml(f, problems)
        if data is None and not any(p.file == file for p in problems):
            problems.append(Problem(file, "<root>", "empty file"))
        if data is None:
            continue
        ps = check_graph_dict(data, file, allowed)
        gid = data.get("id") if isinstance(data, Mapping) else None
        if isinstance(gid, str) and gid != f.stem:
            ps.append(Problem(file, "id", f"id {gid!r} differs from the file name {f.stem!r}"))
        if isinstance(gid, str) and gid in owner:
            ps.append(Problem(file, "id", f"duplicate graph id {gid!r} (also in {owner[gid]})"))
        problems += ps
        if not ps:
            owner[gid] = file
            raw.append(data)
        elif isinstance(gid, str):
            owner.setdefault(gid, file)
    return problems, header, raw


def validate_database(path) -> list[Problem]:
    """Check a database directory; return every problem found (empty if valid).

    Checks: schema version, missing keys and wrong types, unknown labels,
    attributes not normalised (``length`` and ``volume`` each in [0, 1] and
    summing to 1 within ``NORM_TOL``), edges naming missing nodes, duplicate
    node ids, duplicate graph ids (id vs file name and across files),
    disconnected graphs and malformed YAML. Always reads the YAML files (never
    the index, :mod:`volcap.mgdb.index`).
    """
    return _scan(path)[0]


def _database(root: Path, header: Mapping, graphs: dict) -> Database:
    m = header.get("matching") or {}
    return Database(root, header["name"], header.get("description") or "",
                    float(m.get("k1", 1.0)), float(m.get("k2", 1.0)), graphs,
                    tuple(lab["name"] for lab in header["labels"]),
                    float(m.get("k3", 0.0)))


def load_database(path, *, use_index: bool = True) -> Database:
    """Load and validate a database; raises :class:`MGDBError` on any problem.

    With ``use_index`` (the default) the compiled index ``mgdb.index`` is read
    instead of the YAML files when it verifies against them, and (re)written
    after reading them otherwise (:mod:`volcap.mgdb.index`); the result is the
    same either way. ``use_index=False`` reads the YAML files only and writes
    nothing.

    Examples
    --------
    A one-entry database in a temporary directory:

    >>> import tempfile
    >>> from pathlib import Path
    >>> import networkx as nx
    >>> tmp = tempfile.TemporaryDirectory()
    >>> root = Path(tmp.name) / "db"
    >>> _ = create_database(root, "demo")
    >>> g = nx.Graph()
    >>> g.add_node(0, label="BODY", length=0.6, volume=0.8)
    >>> g.add_node(1, label="HEAD", length=0.4, volume=0.2)
    >>> g.add_edge(0, 1)
    >>> entry = ModelGraph("head_body", "BODY+HEAD/c0", {"kind": "synthetic", "pose": "demo"}, g)
    >>> _ = write_graph(root, entry)
    >>> db = load_database(root)
    >>> db.name, len(db), sorted(db.graphs), db.k1, db.k2
    ('demo', 1, ['head_body'], 1.0, 1.0)
    >>> tmp.cleanup()
    """
    root = Path(path)
    listing, reuse = None, {}
    if use_index and (root / "mgdb.yaml").is_file():
        listing = list_graph_files(root)  # before reading: see _scan
        contents, reuse = read_index(root, listing)
        if contents is not None:
            return _database(root, contents.header,
                             GraphTable(contents.columns, ModelGraph._from_checked))
    problems, header, raw = _scan(root, listing, reuse)
    if problems:
        raise MGDBError(problems)
    columns = columns_from_dicts(raw)
    if columns is None:  # not exactly representable in the index: built now, not indexed
        return _database(root, header, {d["id"]: ModelGraph._from_checked(d) for d in raw})
    if listing is not None:
        write_index(root, listing, header, columns)
    return _database(root, header, GraphTable(columns, ModelGraph._from_checked))


# ------------------------------------------------------------------- writing

def _lock(db_path):
    return database_lock(db_path, role="writer")


def read_header(db_path) -> dict:
    """Read and check ``DB/mgdb.yaml`` alone (no graph is read).

    For writers that change one entry: they take the lock, then read only the
    header and that entry instead of the whole database. Raises
    :class:`MGDBError` naming ``mgdb.yaml`` and every problem.
    """
    root = Path(db_path)
    if not (root / "mgdb.yaml").is_file():
        raise MGDBError([Problem(str(root / "mgdb.yaml"), "<file>", f"missing (is {root} an MGDB?)")])
    problems: list[Problem] = []
    n_read_problems = len(problems)
    header = _read_yaml(root / "mgdb.yaml", problems)
    if len(problems) == n_read_problems:  # read and parsed (possibly empty): check it
        problems += check_header_dict(header, str(root / "mgdb.yaml"))
    if problems:
        raise MGDBError(problems)
    return header


def read_entry(db_path, graph_id: str, labels=None) -> ModelGraph:
    """Read and check the single entry ``graphs/<graph_id>.yaml``.

    ``labels`` (names, e.g. the header's label table) restricts the allowed node
    labels. Raises ``KeyError`` if there is no such entry and :class:`MGDBError`
    if it is invalid (as :func:`validate_database` would report it).
    """
    if not ID_RE.match(str(graph_id)):
        raise KeyError(f"invalid graph id {graph_id!r}")
    path = graph_path(db_path, graph_id)
    rel = str(path)
    if not path.is_file():
        raise KeyError(f"{db_path}: no graph {graph_id!r}")
    problems: list[Problem] = []
    data = _read_yaml(path, problems)
    if data is None and not problems:
        problems.append(Problem(rel, "<root>", "empty file"))
    if data is not None:
        allowed = None if labels is None else set(labels)
        problems += check_graph_dict(data, rel, allowed)
        if not problems and data.get("id") != graph_id:
            problems.append(Problem(rel, "id", f"id {data.get('id')!r} differs from the file name {graph_id!r}"))
    if problems:
        raise MGDBError(problems)
    return ModelGraph.from_dict(data, rel)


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
    if not ID_RE.match(str(graph_id)):
        raise KeyError(f"invalid graph id {graph_id!r}")
    with _lock(root):
        if not target.is_file():
            raise KeyError(f"{root}: no graph {graph_id!r}")
        os.unlink(target)
        fsync_dir(target.parent)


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
