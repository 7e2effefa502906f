"""Review queues: captured skeleton graphs awaiting labels (``mgdb queue``, paper 2.3.2b).

A queue is a directory::

    QUEUE/queue.yaml           schema_version, uid, source, created, items: [ids]
    QUEUE/items/<id>.yaml      one graph: source {capture, frame}, branches, edges,
                               2-D projections, top-k suggestions, preview path
    QUEUE/decisions.jsonl      the reviewer's append-only journal (review/state.py)

Each branch keeps what a reviewer needs to judge it without the volume: normalised
``length`` and ``volume``, ``degree``, ``end_types`` and its skeleton points
projected to a front view (x-z) and a top view (x-y), downsampled.
"""

from __future__ import annotations

from pathlib import Path

import networkx as nx
import numpy as np

from mgdb_tools.queue_file import (
    MAX_POINTS,
    Queue,
    QueueItem,
    Suggestion,
    load_queue,
    write_queue_item,
)
from volcap.io.capture import open_capture
from volcap.matching import edit_distance as matching
from volcap.matching.attributes import add_height
from volcap.matching.edit_distance import graph_edit_distance, label_branches
from volcap.pipeline import Pipeline
from volcap.plots import skeleton_preview

__all__ = ["Suggestion", "QueueItem", "Queue", "suggest", "write_queue_item", "load_queue",
           "build_queue", "queue_results", "queue_from_result", "graph_from_record",
           "suggestions_from_record", "item_id_for", "MAX_POINTS"]

def _py(x):
    return x.item() if hasattr(x, "item") else x


def _mapping_of(m):
    if hasattr(m, "model_id"):
        return m.model_id, float(m.cost), m.mapping
    mid, cost, mapping = tuple(m)[:3]
    return mid, float(cost), mapping


def suggest(graph: nx.Graph, db, k: int = 3, *, matcher=None, labeller=None) -> list[Suggestion]:
    """The matcher's top-``k`` models for ``graph`` as :class:`Suggestion` records.

    ``matcher(graph, db, k)`` and ``labeller(graph, model_graph, mapping)``
    default to :func:`volcap.matching.edit_distance.match` and :func:`volcap.matching.edit_distance.label_branches`.
    """
    if matcher is None or labeller is None:
        matcher = matcher or matching.match
        labeller = labeller or matching.label_branches
    out = []
    for m in matcher(graph, db, k=k)[:k]:
        mid, cost, mapping = _mapping_of(m)
        model = db.graphs[mid]
        labels = {_py(n): str(lab) for n, lab in labeller(graph, model.graph, mapping).items()}
        out.append(Suggestion(str(mid), cost, model.topology, labels))
    return out


def _queue_one(out_dir, item_id, graph, source, db, k, matcher, labeller) -> str:
    sugg = suggest(graph, db, k, matcher=matcher, labeller=labeller) if db is not None else []
    return _write_item(out_dir, item_id, graph, source, sugg)


def _write_item(out_dir, item_id, graph, source, sugg) -> str:
    preview = Path(out_dir) / "items" / f"{item_id}.png"
    if not skeleton_preview(graph, sugg[0].labels if sugg else {}, preview):
        preview = None
    write_queue_item(out_dir, item_id, graph, source, sugg, preview)
    return f"{item_id}: {graph.number_of_nodes()} branches, {len(sugg)} suggestions"


def item_id_for(capture_dir, frame) -> str:
    """Queue item id of a frame: ``<capture directory name>-<frame, 5 digits>``."""
    stem = Path(capture_dir).resolve().name or "capture"
    return f"{stem}-{int(frame):05d}"


def _pipeline_frame_graph():
    """``(capture_dir, frame) -> (graph, skeleton, timings)`` from the volcap pipeline."""

    cache: dict = {}

    def frame_graph(capture_dir, frame):
        key = str(capture_dir)
        if key not in cache:
            cap = open_capture(capture_dir)
            cache[key] = (cap, Pipeline(cap.rig, None))
        cap, pipe = cache[key]
        res = pipe.skeleton(cap.masks(frame))
        return res.graph, res.skeleton, res.timings_ms

    return frame_graph


def graph_from_record(record: dict) -> nx.Graph:
    """The skeleton graph of a RESULT.json frame record (``branches``, ``edges``).

    Nodes get ``length``, ``volume`` (normalised), ``length_m``, ``n_voxels``,
    ``end_types`` and ``points_m`` as the estimate stored them, and the branch
    ``height`` of :func:`volcap.matching.attributes.add_height`.
    """

    g = nx.Graph()
    for b in record["branches"]:
        g.add_node(int(b["id"]), length=float(b["length"]), volume=float(b["volume"]),
                   length_m=float(b["length_m"]), n_voxels=int(b["n_voxels"]),
                   end_types=tuple(b["end_types"]),
                   points_m=np.asarray(b["points_m"], float).reshape(-1, 3))
    for u, v in record.get("edges", ()):
        g.add_edge(int(u), int(v))
    g.graph["cycle_rank"] = int(record.get("cycle_rank", 0))
    g.graph["n_components"] = int(record.get("n_components", 1))
    return add_height(g)


def suggestions_from_record(record: dict, graph: nx.Graph, db=None, *, k: int = 3,
                            k3: float | None = None) -> list[Suggestion]:
    """The estimate's matches as suggestions, without matching the database again.

    The first is the estimate's model with its labels (``branches[].label``). With
    ``db``, the runner-ups of ``record["suggestions"]`` follow, labelled through the
    exact edit path to that one model (section 2.3.2c); without it they are left out.
    """

    labels = {int(b["id"]): str(b["label"]) for b in record["branches"]}
    out = [Suggestion(str(record["model"]), float(record["cost"]), str(record["topology"]), labels)]
    if db is None:
        return out
    w3 = db.k3 if k3 is None else k3
    for mid, cost in list(record.get("suggestions") or ())[1:k]:
        model = db.graphs.get(str(mid))
        if model is None:
            continue
        _, mapping = graph_edit_distance(graph, model.graph, db.k1, db.k2, k3=w3)
        lab = {_py(n): str(v) for n, v in label_branches(graph, model.graph, mapping).items()}
        out.append(Suggestion(str(mid), float(cost), model.topology, lab))
    return out


def queue_from_result(out_dir, capture_dir, result: dict, db=None, *, frames=None, k: int = 3,
                      progress=None) -> Queue:
    """Queue the frames of a ``volcap estimate`` RESULT.json (``mgdb queue --result``).

    Parameters
    ----------
    out_dir : path
        Queue directory (created, or extended).
    capture_dir : path
        The capture the result was estimated from (names the items).
    result : dict
        The RESULT.json document (``frames`` with ``branches``, ``edges``, ``model``...).
    db : Database or None
        Labels the runner-up suggestions (:func:`suggestions_from_record`).
    frames : iterable of int, optional
        Only these frames of the result, queued in this order (default: all, in the
        result's order).
    progress : callable(str), optional
        One line per frame; frames that failed in the estimate are reported and skipped.
    """
    by_frame = {int(rec["frame"]): rec for rec in result["frames"]}
    # the given order is the review order (``mgdb queue --select`` ranks frames)
    order = list(by_frame) if frames is None else [int(f) for f in frames if int(f) in by_frame]
    k3 = (result.get("config") or {}).get("k3")
    capture_dir = Path(capture_dir)
    for frame in order:
        rec = by_frame[frame]
        item_id = item_id_for(capture_dir, frame)
        if rec.get("error") or "branches" not in rec:
            line = f"{item_id}: skipped: the estimate failed: {rec.get('error', 'no branches')}"
        else:
            graph = graph_from_record(rec)
            sugg = suggestions_from_record(rec, graph, db, k=k, k3=k3) if "model" in rec else []
            line = _write_item(out_dir, item_id, graph,
                               {"capture": str(capture_dir), "frame": frame}, sugg)
        if progress:
            progress(line)
    if not (Path(out_dir) / "queue.yaml").is_file():
        raise ValueError(f"{out_dir}: no frame could be queued (every selected frame failed "
                         "in the estimate?)")
    return load_queue(out_dir)


def queue_results(out_dir, capture_dir, results, db=None, *, k: int = 3, matcher=None,
                  labeller=None) -> Queue:
    """Queue already-computed skeleton graphs (matched again against ``db``).

    ``results`` is an iterable of ``(frame, result)`` where ``result.graph`` is the
    skeleton graph (a :class:`volcap.pipeline.SkeletonResult`) or a graph itself.
    """
    for frame, res in results:
        graph = res if isinstance(res, nx.Graph) else res.graph
        _queue_one(out_dir, item_id_for(capture_dir, frame), graph,
                   {"capture": str(capture_dir), "frame": int(frame)}, db, k, matcher, labeller)
    return load_queue(out_dir)


def build_queue(capture_dir, out_dir, frames, db=None, *, frame_graph=None, k: int = 3,
                matcher=None, labeller=None, progress=None) -> Queue:
    """Turn captured frames into a review queue (``mgdb queue``).

    Parameters
    ----------
    capture_dir : path
    out_dir : path
        Queue directory (created, or extended: frames already queued are replaced).
    frames : iterable of int
    db : volcap.mgdb.database.Database or None
        With a database each item gets the matcher's top-``k`` suggestions.
    frame_graph : callable(capture_dir, frame) -> (graph, skeleton, timings), optional
        Defaults to the volcap pipeline (carve, cleanup, thinning, graph).
    progress : callable(str), optional
        Called with one line per frame (a failed frame is reported, not fatal).

    Each item also gets a preview PNG (front and top view coloured by the first
    suggestion's labels) beside its YAML file.
    """
    if frame_graph is None:
        frame_graph = _pipeline_frame_graph()
    capture_dir = Path(capture_dir)
    for frame in frames:
        item_id = item_id_for(capture_dir, frame)
        try:
            graph, _skeleton, _timings = frame_graph(capture_dir, frame)
            line = _queue_one(out_dir, item_id, graph, {"capture": str(capture_dir), "frame": int(frame)},
                              db, k, matcher, labeller)
        except Exception as exc:  # one bad frame must not lose the others
            line = f"{item_id}: failed: {type(exc).__name__}: {exc}"
        if progress:
            progress(line)
    if not (Path(out_dir) / "queue.yaml").is_file():
        raise ValueError(f"{out_dir}: no frame could be queued")
    return load_queue(out_dir)
