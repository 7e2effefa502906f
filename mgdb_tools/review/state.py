"""The review session's persistent state: an append-only decision journal.

Nothing a reviewer decides is lost. Every decision is appended to
``QUEUE/decisions.jsonl`` (one JSON object per line, flushed and fsynced) *before*
the database is touched, and the journal line carries the complete DB entry, so
the database can always be rebuilt from it. On start the journal is replayed and
the database reconciled with it, item by item:

* a journalled accept whose DB write was lost (killed in between) is re-written;
* an undone or superseded accept whose entry is still in the DB is removed;
* an entry in the DB that names this queue but that no journal line mentions
  (the journal line was lost) is adopted: a ``recovered`` accept is journalled.

Label edits not yet accepted are journalled too (``draft`` lines with the
item's whole label map and any typed topology name), so a killed session resumes
with the labels as they were on screen; a decision on the item supersedes them.
A draft line that does not fit its item (a label not in Table 1, a branch the
graph does not have) is refused with a message naming the line, never applied.

Only entries whose provenance names this queue (``queue``, ``queue_item``) are
ever removed. A torn last line (power loss mid-write) is dropped.

One reviewer per queue and one writer per database: the session holds the
queue lock (``QUEUE/.review.lock``) and the DB lock for its whole life, so a
second reviewer of the same queue (whatever database it names) or of the same
database is refused with a message naming the holder.
Both are ``flock`` locks (:mod:`volcap.mgdb.lock`): released on exit, and a
lock left by a killed session is taken over.
"""

from __future__ import annotations

import getpass
import json
import os
import re
from datetime import datetime, timezone
from pathlib import Path

from mgdb_tools.queue_file import load_queue
from volcap.labels import LABELS, topology_signature
from volcap.mgdb.database import (
    ModelGraph,
    graph_from_skeleton_graph,
    graph_path,
    load_database,
    remove_graph,
    write_graph,
)
from volcap.mgdb.lock import DatabaseLock, DirectoryLock, LockHeld
from volcap.mgdb.table import GraphTable

__all__ = ["ReviewSession", "JOURNAL_NAME", "DECISIONS", "QUEUE_LOCK_NAME", "QueueLock",
           "QueueLocked"]

JOURNAL_NAME = "decisions.jsonl"
QUEUE_LOCK_NAME = ".review.lock"
#: Journal actions that decide an item (and can be undone).
DECISIONS = ("accept", "reject")
#: Key marking an in-memory draft record this session leaves out (never journalled).
_IGNORED = " ignored"


class QueueLocked(LockHeld):
    """Another session reviews the queue (message is one line naming the holder)."""


class QueueLock(DirectoryLock):
    """The lock of one queue directory (``QUEUE/.review.lock``), held by its one reviewer.

    Without it two reviewers of one queue (into different databases) append to
    the same journal: duplicate ``seq`` numbers, and each session's reconcile
    copies the other's accepts into its own database.
    """

    kind = "queue"
    lock_name = QUEUE_LOCK_NAME
    error = QueueLocked


def _now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


def _reviewer_default() -> str:
    try:
        return getpass.getuser()
    except Exception:
        return "reviewer"


def read_journal(path: Path) -> list[dict]:
    """Parse the journal; drop (and truncate) a torn final line, reject a bad middle line."""
    if not path.is_file():
        return []
    raw = path.read_bytes()
    lines = raw.split(b"\n")
    good_end = 0
    out = []
    for i, line in enumerate(lines):
        last = i == len(lines) - 1
        if not line.strip():
            if not last:
                good_end += len(line) + 1
            continue
        try:
            rec = json.loads(line)
            if not isinstance(rec, dict) or "action" not in rec:
                raise ValueError("not a decision record")
        except ValueError:
            tail_only = all(not x.strip() for x in lines[i + 1:])
            if tail_only:
                break  # torn write at the end: forget it
            raise ValueError(f"{path}: line {i + 1}: malformed journal line") from None
        if last:  # complete JSON but no newline: keep it, finish the line below
            out.append(rec)
            good_end = len(raw)
            break
        out.append(rec)
        good_end += len(line) + 1
    if good_end < len(raw) or (raw and not raw.endswith(b"\n")):
        with open(path, "r+b") as fh:
            fh.truncate(good_end)
            if good_end and not raw[:good_end].endswith(b"\n"):
                fh.seek(good_end)
                fh.write(b"\n")
            fh.flush()
            os.fsync(fh.fileno())
    return out


class ReviewSession:
    """Decisions on one queue, persisted in its journal and mirrored in the DB.

    Parameters
    ----------
    queue_dir : path
        A queue written by :mod:`mgdb_tools.queue` (read by :mod:`mgdb_tools.queue_file`).
    db_path : path
        The MGDB accepted graphs are written to.
    reviewer : str, optional
        Recorded in every journal line and DB entry (default: the login name).
    """

    def __init__(self, queue_dir, db_path, reviewer: str | None = None):
        self.queue = load_queue(queue_dir)
        self.db_path = Path(db_path)
        self.reviewer = reviewer or _reviewer_default()
        self.journal_path = Path(queue_dir) / JOURNAL_NAME
        self._queue_lock = QueueLock(queue_dir, role="reviewer", reviewer=self.reviewer)
        self._lock = DatabaseLock(self.db_path, role="reviewer", reviewer=self.reviewer)
        self._lock.acquire()
        try:
            self._queue_lock.acquire()
            # Refuse to write into a broken DB. Read once: the lock keeps other
            # writers out for the whole session, so this copy (kept up to date
            # by our own writes below) is what is on disk.
            # A GraphTable builds an entry's graph only when it is read.
            self._entries = load_database(self.db_path).graphs
            self.records = read_journal(self.journal_path)
            self._seq = max((r.get("seq", 0) for r in self.records), default=0)
            self.reconcile()
        except BaseException:
            self.close()
            raise

    # ------------------------------------------------------------ lifecycle
    def close(self) -> None:
        self._lock.release()
        self._queue_lock.release()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # -------------------------------------------------------------- queries
    @property
    def items(self):
        return self.queue.items

    def _undone(self) -> set:
        return {r["undoes"] for r in self.records if r["action"] == "undo"}

    def decision(self, item_id: str) -> dict | None:
        """The effective (latest, not undone) accept/reject record of an item."""
        undone = self._undone()
        eff = None
        for r in self.records:
            if r["action"] in DECISIONS and r.get("item") == item_id and r["seq"] not in undone:
                eff = r
        return eff

    def status(self, item_id: str) -> str | None:
        d = self.decision(item_id)
        return {"accept": "accepted", "reject": "rejected"}[d["action"]] if d else None

    @property
    def n_decided(self) -> int:
        return sum(self.status(it.id) is not None for it in self.items)

    def next_undecided(self, start: int = 0) -> int | None:
        """Index of the first undecided item at or after ``start`` (wrapping)."""
        n = len(self.items)
        for k in range(n):
            i = (start + k) % n
            if self.status(self.items[i].id) is None:
                return i
        return None

    def draft(self, item_id: str) -> dict | None:
        """The item's journalled edits made after its last decision or undo, if any.

        Returns ``{"labels": {node: label}, "topology": str | None}`` or None.
        Raises ValueError naming the journal line if that draft does not fit the
        item; a draft passed to :meth:`ignore_draft` is None.
        """
        last = None
        for r in self.records:
            if r.get("item") != item_id:
                continue
            if r["action"] == "draft":
                last = r
            elif r["action"] in DECISIONS + ("undo",):
                last = None
        if last is None or last.get(_IGNORED):
            return None
        return self._parse_draft(item_id, last)

    def _parse_draft(self, item_id: str, rec: dict) -> dict:
        where = f"{self.journal_path}: draft seq {rec.get('seq')} of {item_id}"
        raw, topology = rec.get("labels"), rec.get("topology")
        if not isinstance(raw, dict):
            raise ValueError(f"{where}: labels is not a mapping")
        if topology is not None and not isinstance(topology, str):
            raise ValueError(f"{where}: topology is not a string")
        nodes = {str(n): n for n in self.items[self.queue.index(item_id)].graph.nodes}
        labels = {}
        for k, v in raw.items():
            if str(k) not in nodes:
                raise ValueError(f"{where}: the graph has no branch {k!r}")
            if v not in LABELS:
                raise ValueError(f"{where}: unknown label {v!r}")
            labels[nodes[str(k)]] = v
        return {"labels": labels, "topology": topology}

    def ignore_draft(self, item_id: str) -> None:
        """Leave the item's current draft out for the rest of this session.

        For a draft the app could not show; it stays in the journal (which is
        append-only) and is reported again by the next session. Only the
        in-memory record is marked.
        """
        for r in self.records:
            if r.get("item") == item_id and r["action"] == "draft":
                r[_IGNORED] = True

    def last_decision(self) -> dict | None:
        undone = self._undone()
        for r in reversed(self.records):
            if r["action"] in DECISIONS and r["seq"] not in undone:
                return r
        return None

    # -------------------------------------------------------------- actions
    def _append(self, rec: dict) -> dict:
        self._seq += 1
        rec = {"seq": self._seq, "time": _now(), "reviewer": self.reviewer, **rec}
        line = (json.dumps(rec, sort_keys=True) + "\n").encode()
        fd = os.open(self.journal_path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        try:
            os.write(fd, line)
            os.fsync(fd)
        finally:
            os.close(fd)
        self.records.append(rec)
        return rec

    def _model_id(self, item_id: str) -> str:
        # Deterministic per item so that re-applying a decision is idempotent.
        base = "cap-" + re.sub(r"[^A-Za-z0-9_.+-]", "_", item_id)
        mine = {r.get("model_id") for r in self.records if r.get("item") == item_id}
        cand, k = base, 2
        while True:
            if cand in mine or cand not in self._entries or self._is_ours(cand, item_id):
                return cand
            cand, k = f"{base}-{k}", k + 1

    def _is_ours(self, model_id: str, item_id: str | None = None) -> bool:
        if model_id not in self._entries:
            return False
        if isinstance(self._entries, GraphTable):
            # Only captured entries name a queue; the kind is a column, the rest is JSON.
            if self._entries.kind(model_id) != "captured":
                return False
            prov = self._entries.provenance(model_id)
        else:
            prov = self._entries[model_id].provenance
        return prov.get("queue") == self.queue.uid and (item_id is None or prov.get("queue_item") == item_id)

    def accept(self, item_id: str, labels: dict, *, topology: str | None = None,
               suggestion: int | None = None) -> str:
        """Accept ``labels`` for an item; returns the DB entry id written.

        The topology is ``topology`` if given (a reviewer's new class name), else
        the accepted suggestion's if its labels were kept unchanged, else
        :func:`volcap.labels.topology_signature` of the labels.
        """
        item = self.items[self.queue.index(item_id)]
        labels = {n: labels.get(n, "UNLABELED") for n in item.graph.nodes}
        bad = [lab for lab in labels.values() if lab not in LABELS]
        if bad:
            raise ValueError(f"unknown label {bad[0]!r}")
        if not topology:
            topology = topology_signature(labels.values(), item.cycle_rank)
            for s in item.suggestions:
                if s.labels == labels:
                    topology = s.topology
                    break
        model_id = self._model_id(item_id)
        prov = {"kind": "captured", "capture": item.source.get("capture"),
                "frame": item.source.get("frame"), "reviewer": self.reviewer,
                "labelled_at": _now(), "queue": self.queue.uid, "queue_item": item_id}
        model = graph_from_skeleton_graph(item.graph, labels, id=model_id, topology=topology,
                                          provenance=prov)
        entry = model.to_dict()
        self._append({"action": "accept", "item": item_id, "model_id": model_id,
                      "suggestion": suggestion, "topology": topology, "entry": entry})
        self._reconcile_item(item_id)
        return model_id

    def reject(self, item_id: str, reason: str = "") -> None:
        self.items[self.queue.index(item_id)]
        self._append({"action": "reject", "item": item_id, "reason": reason})
        self._reconcile_item(item_id)

    def save_draft(self, item_id: str, labels: dict, topology: str | None = None) -> None:
        """Journal the labels being edited (not a decision: the item stays undecided)."""
        self.items[self.queue.index(item_id)]
        bad = [lab for lab in labels.values() if lab not in LABELS]
        if bad:
            raise ValueError(f"unknown label {bad[0]!r}")
        self._append({"action": "draft", "item": item_id, "topology": topology or None,
                      "labels": {str(n): lab for n, lab in labels.items()}})

    def skip(self, item_id: str) -> None:
        """Journal a skip (audit only: the item stays undecided)."""
        self._append({"action": "skip", "item": item_id})

    def undo(self) -> dict | None:
        """Undo the last accept/reject (also one made before a restart); returns it."""
        last = self.last_decision()
        if last is None:
            return None
        self._append({"action": "undo", "undoes": last["seq"], "item": last["item"]})
        self._reconcile_item(last["item"])
        return last

    # ------------------------------------------------------------ reconcile
    def _reconcile_item(self, item_id: str) -> None:
        eff = self.decision(item_id)
        want = eff if eff and eff["action"] == "accept" else None
        ids = {r["model_id"] for r in self.records
               if r["action"] == "accept" and r.get("item") == item_id}
        for mid in sorted(ids):
            if want is not None and mid == want["model_id"]:
                continue
            if self._is_ours(mid, item_id):
                remove_graph(self.db_path, mid)
                del self._entries[mid]
        if want is not None:
            mid = want["model_id"]
            current = self._entries.get(mid)
            if current is None or current.to_dict() != want["entry"]:
                model = ModelGraph.from_dict(want["entry"], str(graph_path(self.db_path, mid)))
                write_graph(self.db_path, model)
                self._entries[mid] = model

    def reconcile(self) -> None:
        """Make the DB agree with the journal (see the module docstring)."""
        known = {r.get("model_id") for r in self.records if r["action"] == "accept"}
        item_ids = {it.id for it in self.items}
        for mid in sorted(self._entries):
            if mid in known or not self._is_ours(mid):
                continue
            entry = self._entries[mid].to_dict()
            item_id = entry["provenance"].get("queue_item")
            if item_id in item_ids:
                self._append({"action": "accept", "item": item_id, "model_id": mid,
                              "suggestion": None, "topology": entry.get("topology"),
                              "entry": entry, "recovered": True})
        for item_id in sorted(item_ids):
            self._reconcile_item(item_id)
