"""The review queue on disk: reading and writing queue files (paper 2.3.2b).

Split from :mod:`mgdb_tools.queue` (which builds queues from captures with the
whole pipeline) so that ``mgdb review`` reads a queue without importing the
capture pipeline and its compiled kernels. Layout: see :mod:`mgdb_tools.queue`
and docs/review.md.
"""

from __future__ import annotations

import uuid
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import networkx as nx
import numpy as np
import yaml

from volcap.io.atomic import atomic_write_text
from volcap.io.yamlio import read_yaml_mapping
from volcap.labels import LABELS, topology_signature

__all__ = ["Suggestion", "QueueItem", "Queue", "write_queue_item", "load_queue", "MAX_POINTS"]

#: Points kept per branch and view in the queue files.
MAX_POINTS = 24


@dataclass(frozen=True)
class Suggestion:
    """One matcher proposal: model id, edit cost, its topology, labels per input node."""

    model: str
    cost: float
    topology: str
    labels: dict


@dataclass(frozen=True, eq=False)
class QueueItem:
    id: str
    source: dict
    graph: nx.Graph          # nodes carry length, volume (normalised)
    branches: tuple          # dicts as stored (with front/top projections)
    suggestions: tuple       # of Suggestion
    preview: str | None
    cycle_rank: int


@dataclass(frozen=True, eq=False)
class Queue:
    path: Path
    uid: str
    source: str
    items: tuple             # of QueueItem, in queue order

    def index(self, item_id: str) -> int:
        for i, it in enumerate(self.items):
            if it.id == item_id:
                return i
        raise KeyError(item_id)


def _py(x):
    return x.item() if hasattr(x, "item") else x


def _downsample(points: np.ndarray, n: int = MAX_POINTS) -> np.ndarray:
    if len(points) <= n:
        return points
    idx = np.unique(np.round(np.linspace(0, len(points) - 1, n)).astype(int))
    return points[idx]


def _branch_record(g: nx.Graph, n) -> dict:
    d = g.nodes[n]
    rec = {"id": _py(n), "length": float(d["length"]), "volume": float(d["volume"]),
           "degree": int(g.degree(n))}
    if "end_types" in d:
        rec["end_types"] = [str(e) for e in d["end_types"]]
    if "height" in d:  # our extension (volcap.matching.attributes): kept for the accepted entry
        rec["height"] = float(d["height"])
    for k in ("length_m", "n_voxels"):
        if k in d:
            rec[k] = _py(d[k])
    pts = d.get("points_m")
    if pts is not None and len(pts):
        p = _downsample(np.asarray(pts, dtype=float).reshape(-1, 3))
        rec["front"] = np.round(p[:, [0, 2]], 4).tolist()   # x-z: seen from the front
        rec["top"] = np.round(p[:, [0, 1]], 4).tolist()     # x-y: seen from above
    return rec


def _relative(path, qdir: Path) -> str | None:
    """Preview paths inside the queue are stored relative to it (queues can move)."""
    if not path:
        return None
    try:
        return str(Path(path).resolve().relative_to(qdir.resolve()))
    except ValueError:
        return str(path)


def _read_queue_yaml(path: Path) -> dict:
    return read_yaml_mapping(path)


def _ensure_queue(queue_dir: Path, source: str | None) -> dict:
    qfile = queue_dir / "queue.yaml"
    if qfile.is_file():
        return _read_queue_yaml(qfile)
    return {"schema_version": 1, "uid": uuid.uuid4().hex[:12], "source": source or "",
            "created": datetime.now(timezone.utc).isoformat(timespec="seconds"), "items": []}


def write_queue_item(queue_dir, item_id: str, graph: nx.Graph, source: dict,
                     suggestions=(), preview_png=None) -> Path:
    """Store one graph awaiting labels as ``items/<item_id>.yaml`` and list it in queue.yaml.

    Parameters
    ----------
    queue_dir : path
        Created if missing.
    item_id : str
        Unique within the queue (``<capture>-<frame>`` by :func:`build_queue`).
    graph : networkx.Graph
        Skeleton graph (section 2.3.1): nodes carry ``length`` and ``volume``
        (normalised); optionally ``points_m`` ((n, 3) metres), ``end_types``,
        ``length_m``, ``n_voxels``. ``graph.graph["cycle_rank"]`` is kept if set.
    source : dict
        ``{capture, frame}``.
    suggestions : sequence of Suggestion or (model_id, cost, labels[, topology])
    preview_png : path or None
        Stored relative to the queue directory when inside it.

    Both files are written atomically; re-writing an item replaces it.
    """
    qdir = Path(queue_dir)
    for k in ("length", "volume"):
        missing = [n for n, d in graph.nodes(data=True) if k not in d]
        if missing:
            raise ValueError(f"{item_id}: node {missing[0]!r}: missing attribute {k!r}")
    sugg = []
    for s in suggestions:
        if not isinstance(s, Suggestion):
            mid, cost, labels, *rest = s
            topo = rest[0] if rest else topology_signature(labels.values(), 0)
            s = Suggestion(str(mid), float(cost), str(topo), dict(labels))
        bad = [lab for lab in s.labels.values() if lab not in LABELS]
        if bad:
            raise ValueError(f"{item_id}: suggestion {s.model}: unknown label {bad[0]!r}")
        sugg.append({"model": s.model, "cost": round(float(s.cost), 6), "topology": s.topology,
                     "labels": {_py(n): lab for n, lab in s.labels.items()}})
    cyc = graph.graph.get("cycle_rank")
    if cyc is None:
        cyc = graph.number_of_edges() - graph.number_of_nodes() + nx.number_connected_components(graph)
    order = {n: i for i, n in enumerate(graph.nodes)}
    item = {"id": item_id,
            "source": {k: _py(v) for k, v in source.items()},
            "cycle_rank": int(cyc),
            "branches": [_branch_record(graph, n) for n in graph.nodes],
            "edges": sorted(([_py(u), _py(v)] if order[u] <= order[v] else [_py(v), _py(u)]
                             for u, v in graph.edges if u != v),
                            key=lambda e: (order[e[0]], order[e[1]])),
            "suggestions": sugg,
            "preview": _relative(preview_png, qdir)}
    path = qdir / "items" / f"{item_id}.yaml"
    atomic_write_text(path, yaml.safe_dump(item, sort_keys=False, default_flow_style=None))
    q = _ensure_queue(qdir, str(source.get("capture", "")))
    if item_id not in q["items"]:
        q["items"].append(item_id)
        atomic_write_text(qdir / "queue.yaml", yaml.safe_dump(q, sort_keys=False))
    return path


def _item_from_dict(data, file: str) -> QueueItem:
    try:
        g = nx.Graph()
        for b in data["branches"]:
            extra = {"height": float(b["height"])} if "height" in b else {}
            g.add_node(b["id"], length=float(b["length"]), volume=float(b["volume"]), **extra)
        for u, v in data["edges"]:
            if u not in g or v not in g:
                raise ValueError(f"edge [{u}, {v}] names a missing branch")
            g.add_edge(u, v)
        g.graph["cycle_rank"] = int(data.get("cycle_rank", 0))
        sugg = tuple(Suggestion(str(s["model"]), float(s["cost"]), str(s["topology"]),
                                dict(s["labels"])) for s in data.get("suggestions") or ())
        return QueueItem(str(data["id"]), dict(data["source"]), g, tuple(data["branches"]),
                         sugg, data.get("preview"), int(data.get("cycle_rank", 0)))
    except KeyError as exc:
        raise ValueError(f"{file}: {exc.args[0]}: missing key") from None
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{file}: {exc}") from None


def load_queue(queue_dir) -> Queue:
    """Read a queue directory; ``ValueError`` naming the file and key on bad input."""
    qdir = Path(queue_dir)
    qfile = qdir / "queue.yaml"
    if not qfile.is_file():
        raise ValueError(f"{qfile}: missing (is {qdir} a review queue? see `mgdb queue`)")
    q = _read_queue_yaml(qfile)
    for k in ("uid", "items"):
        if k not in q:
            raise ValueError(f"{qfile}: {k}: missing key")
    items = []
    for item_id in q["items"]:
        f = qdir / "items" / f"{item_id}.yaml"
        if not f.is_file():
            raise ValueError(f"{qfile}: items: {item_id!r} has no file {f}")
        items.append(_item_from_dict(_read_queue_yaml(f), str(f)))
    return Queue(qdir, str(q["uid"]), str(q.get("source", "")), tuple(items))


