"""A compiled index of an MGDB: the parsed contents of every YAML file in one file.

Parsing the 3,749 graph files of the shipped database costs seconds even with
libyaml; ``DB/mgdb.index`` holds the same plain data (``mgdb.yaml`` and every
``graphs/<id>.yaml`` as parsed and validated) as one JSON document, which
:func:`volcap.mgdb.database.load_database` reads instead. The YAML files stay
the source of truth (paper section 2.3.2's database is the directory of
labelled graphs); the index is a cache that is only trusted when it verifies:

* the magic line and :data:`INDEX_VERSION` match;
* the SHA-256 of the payload matches the one stored in the header line;
* the stamp of the directory listing matches: the name, size, mtime_ns and
  inode of every ``graphs/*.yaml`` and of ``mgdb.yaml`` (``os.scandir`` and a
  ``stat`` per file, no file is opened), so adding, removing, editing or
  atomically replacing any graph file invalidates it.

Otherwise it is rebuilt from YAML: when only graph files changed (``mgdb.yaml``
did not), only the added or changed files are parsed and checked again, the
entries of unchanged files are taken over from the old index. The file is JSON, never pickle: reading an
index constructs strings, numbers, lists and mappings only, it cannot execute
code. Layout::

    MGDB-INDEX\\n
    {"version": 1, "stamp": "<hex>", "sha256": "<hex>", "size": <bytes>}\\n
    <payload: UTF-8 JSON {"header": {...}, "graphs": [{...}, ...],
                          "head_key": "...", "keys": {"<file name>": "<stat key>", ...}}>
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
from dataclasses import dataclass
from pathlib import Path

from volcap.io.atomic import atomic_open

__all__ = ["INDEX_NAME", "INDEX_VERSION", "STALE", "Listing", "list_graph_files", "read_index",
           "write_index", "encode_index", "decode_index"]

#: File name of the index, beside ``mgdb.yaml``.
INDEX_NAME = "mgdb.index"
#: Bump when the layout or the meaning of the payload changes (also when the
#: checks in :mod:`volcap.mgdb.schema` get stricter: an index only holds data
#: that passed them).
INDEX_VERSION = 1
_MAGIC = b"MGDB-INDEX\n"
#: :func:`decode_index`'s reason for an intact index of other graph files.
STALE = "graph files changed since it was built"
#: Readable by everyone who can read the YAML files of a shared database.
_MODE = 0o644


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
            entries = sorted((e for e in it if e.name.endswith(".yaml")), key=lambda e: e.name)
    except (FileNotFoundError, NotADirectoryError):
        entries = []
    head_key = _stat_key(root / "mgdb.yaml")
    keys = tuple(_stat_key(e) for e in entries)
    h = hashlib.sha256(f"mgdb.yaml\0{head_key}\n".encode())
    for e, key in zip(entries, keys):
        h.update(f"{e.name}\0{key}\n".encode())
    return Listing(tuple(e.name for e in entries), keys, head_key, h.hexdigest())


def encode_index(stamp: str, payload: dict) -> bytes | None:
    """The bytes of an index file, or None if ``payload`` is not exactly JSON.

    YAML can hold what JSON cannot (timestamps, sets, binary, non-string keys);
    such a database is simply not indexed rather than indexed inexactly.
    """

    try:
        body = json.dumps(payload, ensure_ascii=False, allow_nan=False,
                          separators=(",", ":")).encode("utf-8")
    except (TypeError, ValueError):
        return None
    if json.loads(body) != payload:  # e.g. integer keys turned into strings
        return None
    head = {"version": INDEX_VERSION, "stamp": stamp,
            "sha256": hashlib.sha256(body).hexdigest(), "size": len(body)}
    return _MAGIC + json.dumps(head).encode("ascii") + b"\n" + body


def decode_index(data: bytes, stamp: str) -> tuple[dict | None, str]:
    """``(payload, reason)``: ``reason`` is "" for a valid index of ``stamp``.

    An intact index of other graph files gives its payload and :data:`STALE`;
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
    if len(body) != head.get("size") or hashlib.sha256(body).hexdigest() != head.get("sha256"):
        return None, "checksum mismatch (truncated or damaged)"
    try:
        payload = json.loads(body)
    except ValueError:
        return None, "damaged payload"
    if not (isinstance(payload, dict) and isinstance(payload.get("header"), dict)
            and isinstance(payload.get("graphs"), list) and isinstance(payload.get("keys"), dict)):
        return None, "damaged payload"
    return payload, "" if head.get("stamp") == stamp else STALE


def read_index(root: str | os.PathLike, listing: Listing) -> tuple[dict | None, dict]:
    """``(payload, reusable)`` of ``root/mgdb.index``.

    ``payload`` is the index's contents if it verifies, else None. ``reusable``
    maps the names of graph files unchanged since a stale but intact index was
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
        payload, reason = decode_index(data, listing.stamp)
        if payload is not None and not reason:
            return payload, {}
        if reason == STALE:
            if payload.get("head_key") != listing.head_key:
                return None, {}
            old = payload["keys"]
            now = dict(zip(listing.names, listing.keys))
            return None, {f"{g.get('id')}.yaml": g for g in payload["graphs"]
                          if isinstance(g, dict) and old.get(f"{g.get('id')}.yaml", "-") != "-"
                          and old[f"{g.get('id')}.yaml"] == now.get(f"{g.get('id')}.yaml")}
    print(f"{path}: {reason}; rebuilding it from the YAML files", file=sys.stderr)
    return None, {}


def write_index(root: str | os.PathLike, listing: Listing, payload: dict) -> bool:
    """Write ``root/mgdb.index`` atomically; False if it could not be written.

    Not writable (a read-only database) or not exactly JSON is no error: the
    database then loads from YAML every time. Two processes writing at once
    each rename a complete file into place, so either one wins.
    """

    payload = {**payload, "head_key": listing.head_key,
               "keys": dict(zip(listing.names, listing.keys))}
    data = encode_index(listing.stamp, payload)
    if data is None:
        return False
    try:
        with atomic_open(Path(root) / INDEX_NAME, "wb", encoding=None) as fh:
            os.fchmod(fh.fileno(), _MODE)  # the temporary file is private (0600)
            fh.write(data)
    except OSError:
        return False
    return True
