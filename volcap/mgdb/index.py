"""A compiled index of an MGDB: every YAML file's contents as columns of one binary file.

Parsing the graph files of a database costs seconds even with libyaml, and
decoding them from one JSON document still grows with every entry (0.6 s at
3,749 graphs). ``DB/mgdb.index`` therefore holds the parsed, validated contents
of ``mgdb.yaml`` and of every ``graphs/<id>.yaml`` as flat arrays: one row per
graph (id, topology, provenance kind, cycle rank, where its nodes and edges
start) and one per node (id, label code, ``length``, ``volume``, ``height``)
and per edge. A process maps them with :func:`numpy.frombuffer` and builds a
model graph only when it is asked for (:class:`volcap.mgdb.table.GraphTable`);
the matching index of paper section 2.3.2c is built from the same arrays
without any graph object (:func:`volcap.matching.index.index_from_columns`).

The YAML files stay the source of truth (section 2.3.2's database is the
directory of labelled graphs); the index is a cache that is only trusted when
it verifies:

* the magic line and :data:`INDEX_VERSION` match;
* the payload's size and CRC-32 match the header line's (a torn or truncated
  write, a flipped bit; CRC-32 rather than a cryptographic hash because it is
  7 times faster on 16 MB and the index guards against accidents, not attacks);
* the stamp of the directory listing matches: the name, size, mtime_ns and
  inode of every ``graphs/*.yaml`` and of ``mgdb.yaml`` (``os.scandir`` and a
  ``stat`` per file, no file is opened), so adding, removing, editing or
  atomically replacing any graph file invalidates it.

Otherwise it is rebuilt from YAML: when only graph files changed (``mgdb.yaml``
did not), only the added or changed files are parsed and checked again, the
entries of unchanged files are taken over from the old index. The file holds
JSON and raw little-endian arrays, never pickle: reading it constructs strings,
numbers, lists, mappings and numeric arrays only, it cannot execute code.
Layout::

    MGDB-INDEX\\n
    {"version": 2, "stamp": "<hex>", "crc32": <int>, "size": <bytes>}\\n
    <payload: 8-byte little-endian length of the meta JSON, the meta JSON
     {"header": {...}, "head_key": "...", "keys": [...], "ids": [...],
      "topologies": [...], "kinds": [...], "labels": [...],
      "arrays": {name: [dtype, shape, offset]}}, then the arrays, 8-byte aligned>
"""

from __future__ import annotations

import hashlib
import json
import operator
import os
import sys
import zlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from volcap.io.atomic import atomic_open

__all__ = ["INDEX_NAME", "INDEX_VERSION", "STALE", "Listing", "GraphColumns", "IndexContents",
           "list_graph_files", "columns_from_dicts", "node_ids", "graph_dict", "summarise", "read_index", "write_index",
           "encode_index", "decode_index"]

#: File name of the index, beside ``mgdb.yaml``.
INDEX_NAME = "mgdb.index"
#: Bump when the layout or the meaning of the payload changes (also when the
#: checks in :mod:`volcap.mgdb.schema` get stricter: an index only holds data
#: that passed them). Version 1 was one JSON document.
INDEX_VERSION = 2
_MAGIC = b"MGDB-INDEX\n"
#: :func:`decode_index`'s reason for an intact index of other graph files.
STALE = "graph files changed since it was built"
#: Readable by everyone who can read the YAML files of a shared database.
_MODE = 0o644
#: Node ids that are not integers (strings) are kept as JSON, per graph.
_INT64 = (-(2 ** 63), 2 ** 63 - 1)
_ARRAYS = {  # name -> dtype; every array of the payload
    "cycle_rank": "<i8", "node_start": "<i8", "edge_start": "<i8", "prov_start": "<i8",
    "nid_start": "<i8", "node_id": "<i8", "label": "<i2", "length": "<f8", "volume": "<f8",
    "height": "<f8", "edges": "<i4", "prov": "u1", "nid": "u1",
}


@dataclass(frozen=True)
class Listing:
    """The graph files of a database directory, sorted by name, and their stamp.

    ``keys`` holds each file's ``size:mtime_ns:inode`` (``head_key`` that of
    ``mgdb.yaml``); ``stamp`` is a hex digest over all of them and the names.
    """

    names: tuple
    keys: tuple
    head_key: str
    stamp: str


@dataclass(frozen=True)
class GraphColumns:
    """The model graphs of a database as columns (one row per graph, node, edge).

    Attributes
    ----------
    ids, topologies, kinds : tuple of str
        Per graph: its id, topology class and ``provenance.kind``.
    label_names : tuple of str
        What the node label codes stand for.
    arrays : mapping of str to numpy.ndarray
        ``cycle_rank`` (-1 = not stored), ``node_start``/``edge_start`` (n + 1
        offsets into the node and edge rows), ``node_id`` (int node ids),
        ``label`` (codes), ``length``, ``volume`` (normalised, unitless),
        ``height`` (in [0, 1], NaN = none), ``edges`` ((E, 2) node positions
        within the graph, in file order), ``prov``/``prov_start`` (UTF-8 JSON
        of each provenance), ``nid``/``nid_start`` (JSON node ids of graphs
        whose ids are not all integers; empty for the others).
    """

    ids: tuple
    topologies: tuple
    kinds: tuple
    label_names: tuple
    arrays: Mapping

    def __len__(self) -> int:
        return len(self.ids)


@dataclass(frozen=True)
class IndexContents:
    """A verified index: the database header and its graphs as columns."""

    header: dict
    columns: GraphColumns


_NAME = operator.attrgetter("name")


def _stat_key(path_or_entry) -> str:
    try:
        st = path_or_entry.stat()
    except OSError:  # vanished or a broken link: reading it will report the problem
        return "-"
    return f"{st.st_size}:{st.st_mtime_ns}:{st.st_ino}"


def list_graph_files(root: str | os.PathLike) -> Listing:
    """List ``root/graphs/*.yaml`` with one ``os.scandir`` and a ``stat`` per file."""

    root = Path(root)
    try:
        with os.scandir(root / "graphs") as it:
            entries = sorted((e for e in it if e.name.endswith(".yaml")), key=_NAME)
    except (FileNotFoundError, NotADirectoryError):
        entries = []
    head_key = _stat_key(root / "mgdb.yaml")
    keys = tuple(_stat_key(e) for e in entries)
    names = tuple(e.name for e in entries)
    text = "".join(f"{n}\0{k}\n" for n, k in zip(names, keys))
    h = hashlib.sha256(f"mgdb.yaml\0{head_key}\n{text}".encode())
    return Listing(names, keys, head_key, h.hexdigest())


def _json_exact(obj) -> str | None:
    """Compact JSON of ``obj``, or None if it does not read back equal."""
    try:
        text = json.dumps(obj, ensure_ascii=False, allow_nan=False, separators=(",", ":"))
    except (TypeError, ValueError):
        return None
    return text if json.loads(text) == obj else None


def _int_ids(ids) -> bool:
    return all(type(n) is int and _INT64[0] <= n <= _INT64[1] for n in ids)


def columns_from_dicts(graphs: Sequence[Mapping]) -> GraphColumns | None:
    """Columns of checked graph dicts (:func:`volcap.mgdb.schema.check_graph_dict`).

    Returns None when an entry has no exact form here (YAML can hold what
    JSON cannot: timestamps, sets, non-string keys; a cycle rank beyond 64
    bits): such a database is simply not indexed rather than indexed inexactly.
    """

    labels: dict[str, int] = {}
    cols = {k: [] for k in ("cycle_rank", "node_start", "edge_start", "prov_start", "nid_start",
                            "node_id", "label", "length", "volume", "height", "edges")}
    prov, nid = bytearray(), bytearray()
    ids, topologies, kinds = [], [], []
    n_nodes = n_edges = 0
    for g in graphs:
        p = _json_exact(g["provenance"])
        rank = g.get("cycle_rank", -1)
        if p is None or not 0 <= rank <= _INT64[1] and rank != -1:
            return None
        node_ids = [nd["id"] for nd in g["nodes"]]
        pos = {n: i for i, n in enumerate(node_ids)}
        cols["nid_start"].append(len(nid))
        if _int_ids(node_ids):
            cols["node_id"] += node_ids
        else:
            text = _json_exact(node_ids)
            if text is None:
                return None
            nid += text.encode("utf-8")
            cols["node_id"] += [0] * len(node_ids)
        ids.append(str(g["id"]))
        topologies.append(str(g["topology"]))
        kinds.append(str(g["provenance"].get("kind", "?")))
        cols["cycle_rank"].append(rank)
        cols["node_start"].append(n_nodes)
        cols["edge_start"].append(n_edges)
        cols["prov_start"].append(len(prov))
        prov += p.encode("utf-8")
        for nd in g["nodes"]:
            cols["label"].append(labels.setdefault(nd["label"], len(labels)))
            cols["length"].append(nd["length"])
            cols["volume"].append(nd["volume"])
            cols["height"].append(nd.get("height", np.nan))
        cols["edges"] += [(pos[u], pos[v]) for u, v in g["edges"]]
        n_nodes += len(node_ids)
        n_edges += len(g["edges"])
    for k, end in (("node_start", n_nodes), ("edge_start", n_edges), ("prov_start", len(prov)),
                   ("nid_start", len(nid))):
        cols[k].append(end)
    arrays = {k: np.array(v, dtype=_ARRAYS[k]) for k, v in cols.items()}
    arrays["edges"] = arrays["edges"].reshape(-1, 2)
    arrays["prov"] = np.frombuffer(bytes(prov), np.uint8)
    arrays["nid"] = np.frombuffer(bytes(nid), np.uint8)
    return GraphColumns(tuple(ids), tuple(topologies), tuple(kinds), tuple(labels), arrays)


def node_ids(columns: GraphColumns, row: int) -> list:
    """The node ids of graph ``row``, in file order."""
    a = columns.arrays
    i0, i1 = int(a["nid_start"][row]), int(a["nid_start"][row + 1])
    if i1 > i0:
        return json.loads(a["nid"][i0:i1].tobytes().decode("utf-8"))
    return a["node_id"][a["node_start"][row]:a["node_start"][row + 1]].tolist()


def graph_dict(columns: GraphColumns, row: int) -> dict:
    """Graph ``row`` as the plain dict it was read from (the keys ModelGraph uses)."""
    a = columns.arrays
    n0 = int(a["node_start"][row])
    e0, e1 = int(a["edge_start"][row]), int(a["edge_start"][row + 1])
    p0, p1 = int(a["prov_start"][row]), int(a["prov_start"][row + 1])
    ids = node_ids(columns, row)
    names = columns.label_names
    nodes = []
    for i, n in enumerate(ids, n0):
        nd = {"id": n, "label": names[a["label"][i]], "length": float(a["length"][i]),
              "volume": float(a["volume"][i])}
        h = float(a["height"][i])
        if h == h:  # NaN: the entry gives no heights
            nd["height"] = h
        nodes.append(nd)
    out = {"id": columns.ids[row], "topology": columns.topologies[row],
           "provenance": json.loads(a["prov"][p0:p1].tobytes().decode("utf-8")),
           "nodes": nodes, "edges": [[ids[u], ids[v]] for u, v in a["edges"][e0:e1].tolist()]}
    if a["cycle_rank"][row] >= 0:
        out["cycle_rank"] = int(a["cycle_rank"][row])
    return out


def summarise(columns: GraphColumns) -> dict:
    """Counts of topologies and provenance kinds, and per label the node count and ranges.

    Returns ``{"topologies": {name: n}, "provenance": {kind: n}, "labels":
    {label: {"count", "length": [min, max], "volume": [min, max]}}}``, each in
    first-seen order; ranges start from ``[1, 0]`` (the attributes lie in [0, 1]).
    """
    topo: dict[str, int] = {}
    kinds: dict[str, int] = {}
    for t in columns.topologies:
        topo[t] = topo.get(t, 0) + 1
    for k in columns.kinds:
        kinds[k] = kinds.get(k, 0) + 1
    a = columns.arrays
    codes = a["label"].astype(np.int64)
    first = dict.fromkeys(codes.tolist())  # label codes in first-seen order
    order = np.argsort(codes, kind="stable")
    uniq, starts, counts = np.unique(codes[order], return_index=True, return_counts=True)
    ranges = {}
    for k in ("length", "volume"):
        v = a[k][order]
        ranges[k] = (np.minimum.reduceat(v, starts), np.maximum.reduceat(v, starts)) if len(v) \
            else (v, v)
    where = {int(c): i for i, c in enumerate(uniq.tolist())}
    labels = {}
    for code in first:
        i = where[code]
        labels[columns.label_names[code]] = {"count": int(counts[i]), **{
            k: [min(1.0, float(lo[i])), max(0.0, float(hi[i]))] for k, (lo, hi) in ranges.items()}}
    return {"topologies": topo, "provenance": kinds, "labels": labels}


def encode_index(stamp: str, header: Mapping, columns: GraphColumns, *, head_key: str = "",
                 keys: Sequence[str] = ()) -> bytes | None:
    """The bytes of an index file, or None if ``header`` is not exactly JSON."""

    if _json_exact(header) is None:
        return None
    directory, chunks, offset = {}, [], 0
    for name in _ARRAYS:
        arr = np.ascontiguousarray(columns.arrays[name], dtype=_ARRAYS[name])
        directory[name] = [_ARRAYS[name], list(arr.shape), offset]
        raw = arr.tobytes()
        pad = -len(raw) % 8
        chunks.append(raw + b"\0" * pad)
        offset += len(raw) + pad
    meta = json.dumps({"header": header, "head_key": head_key, "keys": list(keys),
                       "ids": list(columns.ids), "topologies": list(columns.topologies),
                       "kinds": list(columns.kinds), "labels": list(columns.label_names),
                       "arrays": directory}, ensure_ascii=False,
                      separators=(",", ":")).encode("utf-8")
    meta += b" " * (-len(meta) % 8)
    body = len(meta).to_bytes(8, "little") + meta + b"".join(chunks)
    head = {"version": INDEX_VERSION, "stamp": stamp,
            "crc32": zlib.crc32(body), "size": len(body)}
    return _MAGIC + json.dumps(head).encode("ascii") + b"\n" + body


def _decode_payload(body: bytes) -> tuple[dict, GraphColumns] | None:
    """(meta, columns) of a checksummed payload; None if its structure is wrong."""
    try:
        n = int.from_bytes(body[:8], "little")
        meta = json.loads(body[8:8 + n])
        base = 8 + n
        arrays = {}
        for name, dtype in _ARRAYS.items():
            dt, shape, off = meta["arrays"][name]
            if dt != dtype:
                return None
            count = int(np.prod(shape, dtype=np.int64))
            arrays[name] = np.frombuffer(body, dtype, count, base + off).reshape(shape)
        cols = GraphColumns(tuple(meta["ids"]), tuple(meta["topologies"]), tuple(meta["kinds"]),
                            tuple(meta["labels"]), arrays)
        ok = (isinstance(meta["header"], dict) and len(meta["keys"]) == len(cols)
              == len(cols.topologies) == len(cols.kinds) == len(arrays["cycle_rank"])
              and all(len(arrays[k]) == len(cols) + 1
                      for k in ("node_start", "edge_start", "prov_start", "nid_start")))
    except (ValueError, TypeError, KeyError, IndexError):
        return None
    return (meta, cols) if ok else None


def decode_index(data: bytes, stamp: str) -> tuple[tuple[dict, GraphColumns] | None, str]:
    """``((meta, columns), reason)``: ``reason`` is "" for a valid index of ``stamp``.

    An intact index of other graph files gives its contents and :data:`STALE`;
    anything else ``(None, reason)``.
    """

    if not data.startswith(_MAGIC):
        return None, "not an MGDB index"
    end = data.find(b"\n", len(_MAGIC))
    try:
        head = json.loads(data[len(_MAGIC):end]) if end > 0 else None
    except ValueError:
        head = None
    if not isinstance(head, dict):
        return None, "damaged header"
    if head.get("version") != INDEX_VERSION:
        return None, f"index version {head.get('version')!r}, this toolkit reads {INDEX_VERSION}"
    body = data[end + 1:]
    if len(body) != head.get("size") or zlib.crc32(body) != head.get("crc32"):
        return None, "checksum mismatch (truncated or damaged)"
    decoded = _decode_payload(body)
    if decoded is None:
        return None, "damaged payload"
    return decoded, "" if head.get("stamp") == stamp else STALE


def read_index(root: str | os.PathLike, listing: Listing) -> tuple[IndexContents | None, dict]:
    """``(contents, reusable)`` of ``root/mgdb.index``.

    ``contents`` is the index if it verifies, else None. ``reusable`` maps
    the names of graph files unchanged since a stale but intact index was
    built (same ``mgdb.yaml`` too) to their parsed, already checked contents.

    An index that is damaged, truncated, unreadable or of another version gets
    a one-line notice on stderr (the caller rebuilds it). A missing one, or an
    intact one whose stamp no longer matches (graph files were added, removed
    or edited: the normal case after ``mgdb label``, ``review`` ...), is
    rebuilt silently.
    """

    path = Path(root) / INDEX_NAME
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        return None, {}
    except OSError as exc:
        reason = f"cannot read: {exc.strerror or exc}"
    else:
        decoded, reason = decode_index(data, listing.stamp)
        if decoded is not None and not reason:
            return IndexContents(decoded[0]["header"], decoded[1]), {}
        if reason == STALE:
            meta, cols = decoded
            if meta.get("head_key") != listing.head_key:
                return None, {}
            now = dict(zip(listing.names, listing.keys))
            return None, {f"{gid}.yaml": graph_dict(cols, r)
                          for r, (gid, key) in enumerate(zip(cols.ids, meta["keys"]))
                          if key != "-" and now.get(f"{gid}.yaml") == key}
    print(f"{path}: {reason}; rebuilding it from the YAML files", file=sys.stderr)
    return None, {}


def write_index(root: str | os.PathLike, listing: Listing, header: Mapping,
                columns: GraphColumns) -> bool:
    """Write ``root/mgdb.index`` atomically; False if it could not be written.

    ``columns`` must hold the graph files of ``listing``, in its order. Not
    writable (a read-only database) or not exactly JSON is no error: the
    database then loads from YAML every time. Two processes writing at once
    each rename a complete file into place, so either one wins.
    """

    data = encode_index(listing.stamp, header, columns, head_key=listing.head_key,
                        keys=listing.keys)
    if data is None:
        return False
    try:
        with atomic_open(Path(root) / INDEX_NAME, "wb", encoding=None) as fh:
            os.fchmod(fh.fileno(), _MODE)  # the temporary file is private (0600)
            fh.write(data)
    except OSError:
        return False
    return True
