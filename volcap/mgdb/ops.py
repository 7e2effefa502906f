"""Operations on whole databases and single entries: merge, stats, relabel, remove.

Every operation that changes a database takes its lock (:mod:`volcap.mgdb.lock`)
*before* it reads anything it will write back, so a concurrent writer can
neither slip in between the read and the write (a lost update) nor be
overwritten. Operations on one entry read only ``mgdb.yaml`` and that entry,
not the whole database, so a refusal comes at once. See docs/mgdb-format.md,
"Writing".
"""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from volcap.errors import VolcapError
from volcap.labels import LABEL_NAMES, topology_signature
from volcap.mgdb.database import (
    Database,
    ModelGraph,
    create_database,
    load_database,
    read_entry,
    read_header,
    relabel,
    remove_graph,
    write_graph,
)
from volcap.mgdb.index import summarise
from volcap.mgdb.lock import database_lock
from volcap.mgdb.table import GraphTable

__all__ = ["DatabaseOpError", "MergeReport", "merge_databases", "database_stats",
           "relabel_entry", "remove_entry"]


class DatabaseOpError(VolcapError):
    """A database operation was refused; the message names the database and why."""


@dataclass(frozen=True)
class MergeReport:
    """What :func:`merge_databases` did.

    ``n_from_a`` entries came from A, ``n_from_b`` from B; ``deduplicated`` are
    B's ids dropped as identical to an entry already there; ``renamed`` are
    ``(id in B, new id)`` pairs for ids A already used for another entry.
    """

    n_from_a: int
    n_from_b: int
    deduplicated: tuple
    renamed: tuple


def _merge_plan(merged: dict, other: Database) -> tuple[list[ModelGraph], list, list]:
    """Entries of ``other`` to add to ``merged`` (id -> ModelGraph), renamed where ids clash."""
    merged = dict(merged)
    add, dedup, renamed = [], [], []
    for gid in sorted(other.graphs):
        m = other.graphs[gid]
        if any(m.same_content(x) for x in merged.values()):
            dedup.append(gid)
            continue
        new = gid
        if new in merged:
            new, k = f"{gid}-b", 2
            while new in merged or new in other.graphs:
                new, k = f"{gid}-b{k}", k + 1
            renamed.append((gid, new))
        merged[new] = ModelGraph(new, m.topology, m.provenance, m.graph)
        add.append(merged[new])
    return add, dedup, renamed


def merge_databases(a, b, out, name: str | None = None, *, timeout: float = 0.0) -> MergeReport:
    """Merge databases ``a`` and ``b`` into ``out``: a new directory, or ``a`` itself.

    Entries identical apart from their id are stored once; an id used by both for
    different entries keeps A's entry and renames B's deterministically to
    ``<id>-b``, ``<id>-b2``, ... Both inputs must use the same ``k1``, ``k2``, ``k3``
    (costs are not comparable otherwise).

    A new ``out`` is built in a temporary sibling directory and renamed into
    place, so a failure never leaves a half-merged database. With ``out == a``
    the merge is done under A's lock (waiting up to ``timeout`` seconds for it),
    reading A only once the lock is held, and writes only B's new entries; an
    interrupted in-place merge is completed by running it again (what is already
    there is deduplicated). B is only read.

    Raises :class:`DatabaseOpError` (parameters differ, ``out`` exists) and
    :class:`volcap.mgdb.lock.DatabaseLocked`.
    """
    out = Path(out)
    if out.exists() and (out / "mgdb.yaml").is_file() and os.path.samefile(out, a):
        return _merge_in_place(Path(a), Path(b), timeout)
    if out.exists():
        raise DatabaseOpError(f"{out}: already exists (the output is a new directory or A itself)")
    da, db_ = load_database(a), load_database(b)
    _check_same_costs(da, db_)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        create_database(tmp, name or da.name, f"merge of {da.name} and {db_.name}",
                        da.k1, da.k2, k3=da.k3)
        add, dedup, renamed = _merge_plan(da.graphs, db_)
        for m in [*da.graphs.values(), *add]:
            write_graph(tmp, m)
        (tmp / ".mgdb.lock").unlink(missing_ok=True)
        tmp.rename(out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return MergeReport(len(da.graphs), len(add), tuple(dedup), tuple(renamed))


def _merge_in_place(a: Path, b: Path, timeout: float) -> MergeReport:
    if os.path.samefile(a, b):
        raise DatabaseOpError(f"{b}: cannot merge a database into itself")
    with database_lock(a, timeout=timeout):
        da, db_ = load_database(a), load_database(b)
        _check_same_costs(da, db_)
        add, dedup, renamed = _merge_plan(da.graphs, db_)
        for m in add:
            write_graph(a, m)
    return MergeReport(len(da.graphs), len(add), tuple(dedup), tuple(renamed))


def _check_same_costs(da: Database, db_: Database) -> None:
    if (da.k1, da.k2, da.k3) != (db_.k1, db_.k2, db_.k3):
        raise DatabaseOpError(
            f"matching parameters differ: {da.path} has k1={da.k1:g}, k2={da.k2:g}, "
            f"k3={da.k3:g}; {db_.path} has k1={db_.k1:g}, k2={db_.k2:g}, k3={db_.k3:g}")


def database_stats(db: Database) -> dict:
    """Summary of a loaded :class:`volcap.mgdb.database.Database` as plain data.

    Keys: ``name``, ``n_graphs``, ``n_topologies``, ``topologies`` (name ->
    count), ``labels`` (label -> {count, length: [min, max], volume: [min, max]}),
    ``provenance`` (kind -> count), ``k1``, ``k2``.
    """
    topo: dict[str, int] = {}
    labels: dict[str, dict] = {}
    kinds: dict[str, int] = {}
    columnar = isinstance(db.graphs, GraphTable) and db.graphs.unchanged()
    if columnar:  # from the index's columns: no graph is built
        s = summarise(db.graphs.columns)
        topo, labels, kinds = s["topologies"], s["labels"], s["provenance"]
    for m in () if columnar else db.graphs.values():
        topo[m.topology] = topo.get(m.topology, 0) + 1
        kind = str(m.provenance.get("kind", "?"))
        kinds[kind] = kinds.get(kind, 0) + 1
        for _, d in m.graph.nodes(data=True):
            s = labels.setdefault(d["label"], {"count": 0, "length": [1.0, 0.0], "volume": [1.0, 0.0]})
            s["count"] += 1
            for k in ("length", "volume"):
                s[k] = [min(s[k][0], d[k]), max(s[k][1], d[k])]
    return {"name": db.name, "n_graphs": len(db.graphs), "n_topologies": len(topo),
            "topologies": dict(sorted(topo.items(), key=lambda kv: (-kv[1], kv[0]))),
            "labels": dict(sorted(labels.items())), "provenance": dict(sorted(kinds.items())),
            "k1": db.k1, "k2": db.k2}


def _node_key(model: ModelGraph, text: str):
    for n in model.graph.nodes:
        if str(n) == str(text):
            return n
    raise DatabaseOpError(f"{model.id}: no node {text!r} "
                          f"(nodes: {', '.join(str(n) for n in model.graph.nodes)})")


def relabel_entry(db_path, graph_id: str, changes: Mapping, topology: str | None = None, *,
                  timeout: float = 0.0) -> ModelGraph:
    """Set node labels of one entry: read, change and rewrite it under the database lock.

    ``changes`` maps node ids (or their text, as typed) to Table 1 label names.
    The entry's topology becomes ``topology`` if given, else
    :func:`volcap.labels.topology_signature` of the new labels (a relabelled
    entry no longer belongs to its old class). The lock is taken first (waiting
    up to ``timeout`` seconds), then only ``mgdb.yaml`` and this entry are read.
    Returns the entry as written.
    """
    with database_lock(db_path, timeout=timeout):
        allowed = [lab["name"] for lab in read_header(db_path)["labels"]]
        try:
            model = read_entry(db_path, graph_id, allowed)
        except KeyError as exc:
            raise DatabaseOpError(exc.args[0]) from None
        resolved = {}
        for node, lab in changes.items():
            if lab not in allowed:
                raise DatabaseOpError(f"{db_path}: unknown label {lab!r} "
                                      f"(valid: {', '.join(LABEL_NAMES)})")
            resolved[_node_key(model, node)] = lab
        labels = {**model.labels, **resolved}
        topo = topology or topology_signature(labels.values(), model.cycle_rank)
        new = relabel(model, resolved, topo)
        write_graph(db_path, new)
    return new


def remove_entry(db_path, graph_id: str, *, timeout: float = 0.0) -> None:
    """Delete one entry under the database lock (waiting up to ``timeout`` seconds).

    Refuses a database whose ``mgdb.yaml`` does not validate; the entry itself
    need not (removing a damaged entry is how it is repaired).
    """
    with database_lock(db_path, timeout=timeout):
        read_header(db_path)
        try:
            remove_graph(db_path, graph_id)
        except KeyError as exc:
            raise DatabaseOpError(exc.args[0]) from None
