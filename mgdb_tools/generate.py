"""Generate labelled MGDB entries from synthetic poses (paper section 2.3.2b, CAD data).

Each *work unit* is one posed body: render 8 OSMesa views with :mod:`synth`, carve,
clean and thin them with the very same :mod:`volcap` code a capture goes through,
build the skeleton graph and label every branch from the ground-truth parts of
the voxels it owns (:mod:`volcap.mgdb.autolabel`). Units are pure functions of their
description, so they run serially, in spawned worker processes (``--jobs``) or on
a Dask cluster (``--executor dask://HOST:PORT``); results are merged into the
database by the single writer (:class:`Writer`), never by the workers.

A unit whose graph an existing entry of the same topology already matches within
``dedupe_cost`` is counted, not stored, so the database keeps attribute diversity
without bloat. Re-running resumes: the outcome of every unit is journalled in
``DB/.generate/journal.jsonl`` and finished units are skipped.
"""

from __future__ import annotations

import json
import os
import re
import sys
import time
from collections import Counter
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path

import networkx as nx
import numpy as np
from tqdm import tqdm

from synth.body import PART_NAMES, load_body
from synth.bvh import read_bvh
from synth.groundtruth import voxelize
from synth.poses import (
    arm_mix_triples,
    jitter_pose,
    load_library,
    mix_pairs,
    mix_poses,
    random_pose,
)
from synth.render import Renderer
from synth.retarget import apply_name_map, load_name_map, retarget
from synth.skinning import pose_body
from volcap.hull.cameras import studio8
from volcap.hull.carving import Carver
from volcap.matching.attributes import add_height
from volcap.matching.edit_distance import graph_edit_distance
from volcap.mgdb.autolabel import ground_truth_labels, ground_truth_topology
from volcap.mgdb.database import ModelGraph, create_database, load_database, write_graph
from volcap.mgdb.lock import DatabaseLock
from volcap.parallel import imap
from volcap.pipeline import PipelineConfig, carve_hull, skeleton_stages

__all__ = ["WorkUnit", "plan_units", "run_unit", "unit_key", "Writer", "generate"]


@dataclass(frozen=True)
class WorkUnit:
    """One synthetic body pose to turn into a candidate MGDB entry."""

    kind: str                     # "pose" | "variant" | "mix" | "random" | "bvh"
    name: str                     # library pose, "<pose>~<seed>-<i>", "<upper>+<legs>[+<l>+<r>]",
                                  # "random-<seed>-<i>", "<clip>:<frame>"
    height_scale: float = 1.0
    thickness_scale: float = 1.0
    pitch: float = 0.02
    prune: bool = True
    seed: int | None = None
    index: int | None = None
    bvh: str | None = None
    frame: int | None = None
    jitter_deg: float = 0.0
    name_map: str | None = None   # BVH name-map file (synth.retarget.load_name_map)

    @property
    def key(self) -> str:
        return (f"{self.kind}:{self.name}:h{self.height_scale:g}:t{self.thickness_scale:g}"
                f":p{self.pitch:g}{'' if self.prune else ':noprune'}")


def plan_units(*, poses: Iterable[str] = (), random_n: int = 0, seed: int = 0,
               bvh: str | None = None, frames: Iterable[int] = (),
               bvh_frames: Mapping[str, Iterable[int]] | None = None,
               height_scales=(1.0,), thickness_scales=(1.0,), shapes=None,
               pitch: float = 0.02, prune: bool = True, variants: int = 0,
               jitter_deg: float = 8.0, mix: bool = False,
               name_map: str | None = None) -> list[WorkUnit]:
    """All work units, in a deterministic order, for every body shape requested.

    ``variants`` jittered copies of every library pose (:func:`synth.poses.jitter_pose`,
    ``jitter_deg`` per angle, seeded by ``seed``) are added after the poses themselves;
    with ``mix``, every pose's upper body on each other leg posture among ``poses``
    (:func:`synth.poses.mix_pairs`) and every pair of one pose's left and another's
    right arm (:func:`synth.poses.arm_mix_triples`).

    BVH frames come from ``bvh`` with ``frames`` and from every ``{path: frames}`` of
    ``bvh_frames``. Body shapes are every ``(height, thickness)`` pair of ``shapes``
    when given, else the product of ``height_scales`` and ``thickness_scales``.
    """
    poses = list(poses)
    base: list[dict] = [dict(kind="pose", name=p) for p in poses]
    base += [dict(kind="variant", name=f"{p}~{seed}-{i}", seed=seed, index=i, jitter_deg=jitter_deg)
             for p in poses for i in range(variants)]
    if mix and poses:
        lib = load_library()
        base += [dict(kind="mix", name=f"{u}+{lo}") for u, lo in mix_pairs(lib, poses)]
        base += [dict(kind="mix", name=f"{a}+{lo}+{a}+{b}")
                 for a, b, lo in arm_mix_triples(lib, poses)]
    base += [dict(kind="random", name=f"random-{seed}-{i}", seed=seed, index=i) for i in range(random_n)]
    sources = dict(bvh_frames or {})
    if bvh:
        sources = {str(bvh): frames, **sources}
    for path, fs in sources.items():
        stem = Path(path).stem
        base += [dict(kind="bvh", name=f"{stem}:{f}", bvh=str(path), frame=int(f),
                      name_map=name_map) for f in fs]
    if shapes is None:
        shapes = [(h, t) for h in height_scales for t in thickness_scales]
    return [WorkUnit(height_scale=float(h), thickness_scale=float(t), pitch=pitch, prune=prune, **b)
            for h, t in shapes for b in base]


#: Units a worker process renders before it is replaced (see ``_execute``); runs
#: of more units than this use worker processes even with ``jobs=1``.
UNITS_PER_WORKER = 250

# Per-process cache of the expensive, reusable objects (renderer, body, carver):
# workers are long-lived and render many units.
_CACHE: dict = {}


def _worker_state(unit: WorkUnit):
    if "rig" not in _CACHE:
        _CACHE["rig"] = studio8()
        _CACHE["renderer"] = Renderer(_CACHE["rig"])
    ck = ("carver", unit.pitch)
    if ck not in _CACHE:
        _CACHE[ck] = Carver(_CACHE["rig"], pitch=unit.pitch)
    bk = ("body", unit.height_scale, unit.thickness_scale)
    if bk not in _CACHE:
        _CACHE[bk] = load_body(height_scale=unit.height_scale, thickness_scale=unit.thickness_scale)
    return _CACHE["renderer"], _CACHE[ck], _CACHE[bk]


def _library() -> dict:
    """The pose library, parsed once per process (36 ms a parse, thousands of units)."""
    if "library" not in _CACHE:
        _CACHE["library"] = load_library()
    return _CACHE["library"]


def _unit_pose(unit: WorkUnit, body):
    """Rotations and declared topology of a unit.

    The database is translation invariant, so every unit is posed at the studio
    centre (a BVH frame's root translation is dropped).
    """
    if unit.kind == "pose":
        pose = _library()[unit.name]
        return pose.rotations, pose.topology
    if unit.kind == "variant":
        base = unit.name.split("~", 1)[0]
        rng = np.random.default_rng([int(unit.seed or 0), int(unit.index or 0),
                                     sum(map(ord, base))])
        pose = jitter_pose(_library()[base], rng, sd_deg=unit.jitter_deg)
        return pose.rotations, pose.topology
    if unit.kind == "mix":
        lib = _library()
        names = unit.name.split("+")  # upper+legs[+left arm+right arm]
        if len(names) not in (2, 4) or any(n not in lib for n in names):
            raise ValueError(f"mix unit {unit.name!r}: expected upper+legs[+left+right] pose names")
        arms = dict(zip(("left_arm", "right_arm"), (lib[n] for n in names[2:])))
        return mix_poses(lib[names[0]], lib[names[1]], **arms).rotations, None
    if unit.kind == "random":
        rng = np.random.default_rng([int(unit.seed or 0), int(unit.index or 0)])
        return random_pose(rng).rotations, None
    if unit.kind == "bvh":
        key = ("bvh", unit.bvh, unit.name_map)
        if key not in _CACHE:
            motion, kw = read_bvh(unit.bvh), {}
            if unit.name_map:
                nm = load_name_map(unit.name_map)
                motion, kw = apply_name_map(motion, nm), {"table": nm.table(), "units_to_m": nm.units_to_m}
            _CACHE[key] = (motion, kw)
        motion, kw = _CACHE[key]
        return retarget(motion, body, unit.frame, **kw)[0], None
    raise ValueError(f"unknown work unit kind {unit.kind!r}")


def run_unit(unit: WorkUnit) -> dict:
    """Render, carve, thin, graph and auto-label one unit. Never raises.

    Returns a JSON-able dict: ``key``, ``status`` ("ok" | "failed"), and for "ok"
    ``topology``, ``nodes`` [{id, label, length, volume, height}], ``edges``,
    ``cycle_rank``, ``provenance``; for "failed" a ``reason``.
    """
    t0 = time.perf_counter()
    try:
        renderer, carver, body = _worker_state(unit)
        rotations, declared = _unit_pose(unit, body)
        posed = pose_body(body, rotations)
        masks = renderer.masks(posed.vertices, posed.faces)
        config = PipelineConfig(pitch=unit.pitch, prune=unit.prune)
        hull = carve_hull(carver, masks, config)
        if hull.n_voxels == 0:
            raise RuntimeError("empty visual hull")
        res = skeleton_stages(hull, config)
        gt, gt_parts = voxelize(posed.vertices, posed.faces, posed.vertex_part, pitch=unit.pitch)
        labels = ground_truth_labels(res.skeleton, res.graph, gt, gt_parts, PART_NAMES)
        g = res.graph
        if any("height" not in d for _, d in g.nodes(data=True)):
            add_height(g)
        prov = {"kind": "synthetic", "unit": unit.kind, "name": unit.name,
                "body": {"height_scale": unit.height_scale, "thickness_scale": unit.thickness_scale},
                "pitch": unit.pitch,
                "pipeline": {"cleanup": config.cleanup, "method": config.method, "prune": config.prune,
                             "min_views": config.min_views}}
        if declared:
            prov["declared_topology"] = declared
        if unit.kind in ("random", "variant"):
            prov.update(seed=unit.seed, index=unit.index)
        if unit.kind == "variant":
            prov.update(pose=unit.name.split("~", 1)[0], jitter_deg=unit.jitter_deg)
        if unit.kind == "mix":
            prov.update(dict(zip(("upper_pose", "leg_pose", "left_arm_pose", "right_arm_pose"),
                                 unit.name.split("+"))))
        if unit.kind == "bvh":
            prov.update(bvh=Path(unit.bvh).name, frame=unit.frame)
        return {
            "key": unit.key, "status": "ok",
            "topology": ground_truth_topology(g, labels),
            "cycle_rank": int(g.graph.get("cycle_rank", 0)),
            "nodes": [{"id": int(n), "label": labels[n], "length": float(d["length"]),
                       "volume": float(d["volume"]), "height": float(d["height"])}
                      for n, d in sorted(g.nodes(data=True))],
            "edges": sorted(sorted([int(a), int(b)]) for a, b in g.edges()),
            "provenance": prov,
            "seconds": round(time.perf_counter() - t0, 3),
        }
    except Exception as exc:  # reported in the summary, never fatal for the batch
        return {"key": unit.key, "status": "failed", "reason": f"{type(exc).__name__}: {exc}",
                "seconds": round(time.perf_counter() - t0, 3)}


def _model_from_result(res: dict, model_id: str) -> ModelGraph:
    g = nx.Graph()
    for n in res["nodes"]:
        extra = {"height": n["height"]} if "height" in n else {}
        g.add_node(n["id"], label=n["label"], length=n["length"], volume=n["volume"], **extra)
    g.add_edges_from(tuple(e) for e in res["edges"])
    return ModelGraph(id=model_id, topology=res["topology"], provenance=res["provenance"], graph=g)


def unit_key(provenance: dict) -> str | None:
    """The :attr:`WorkUnit.key` of the unit an entry was generated from (None if not generated).

    Read back from the provenance :func:`run_unit` writes, so the database itself
    says which unit each entry belongs to, whatever the journal says.
    """
    try:
        if provenance.get("kind") != "synthetic" or "unit" not in provenance:
            return None
        body = provenance.get("body") or {}
        return WorkUnit(kind=str(provenance["unit"]), name=str(provenance["name"]),
                        height_scale=float(body.get("height_scale", 1.0)),
                        thickness_scale=float(body.get("thickness_scale", 1.0)),
                        pitch=float(provenance["pitch"]),
                        prune=bool((provenance.get("pipeline") or {}).get("prune", True))).key
    except (KeyError, TypeError, ValueError, AttributeError):
        return None


#: Prefix of the ids of generated entries (``syn-0001``, ...).
ID_PREFIX = "syn"


class Writer:
    """The single writer: dedupes results against the database and stores new entries.

    The writer holds the database lock from before it reads the database until
    :meth:`close`, so a second ``mgdb generate`` (or ``mgdb label``, a reviewer)
    on the same database is refused, or waits, instead of allocating the same
    ids from the same stale view. Every entry is written before its journal
    line; on opening, the journal is made to agree with the files: an entry
    whose line was lost (killed in between) is adopted as ``stored`` with
    ``recovered: true``, a torn last line is cut off, and a unit whose journalled
    entry now holds another unit's graph is done again. A journalled entry that
    was removed stays removed (its unit is not redone).

    Parameters
    ----------
    db_path : Path
        Database directory (created if missing).
    dedupe_cost : float
        A result whose graph an existing entry of the same topology matches with an
        edit cost below this is counted as a duplicate, not stored.
    k3 : float
        ``matching.k3`` (branch-height weight) written when the database is created;
        an existing database keeps its own.
    wait : float
        Seconds to wait for a database another process holds (0: refuse at once,
        raising :class:`volcap.mgdb.lock.DatabaseLocked`; ``inf``: wait).
    on_wait : callable, optional
        Called once with the holder's description when waiting starts.
    """

    def __init__(self, db_path: Path, *, dedupe_cost: float = 0.05, name: str | None = None,
                 k3: float = 0.0, wait: float = 0.0, on_wait=None):
        self.db_path = Path(db_path)
        self.db_path.mkdir(parents=True, exist_ok=True)
        self._lock = DatabaseLock(self.db_path, role="writer", timeout=wait, on_wait=on_wait)
        self._lock.acquire()
        self.summary = Counter()
        self.new_by_topology: Counter = Counter()
        self.failures: list[tuple[str, str]] = []
        try:
            if not (self.db_path / "mgdb.yaml").exists():
                create_database(self.db_path, name or self.db_path.name,
                                description="generated by `mgdb generate` from synthetic poses",
                                k3=k3)
            self.db = load_database(self.db_path)
            self.dedupe_cost = dedupe_cost
            self.journal = self.db_path / ".generate" / "journal.jsonl"
            self.journal.parent.mkdir(parents=True, exist_ok=True)
            self.done: dict[str, dict] = {}
            self._redo: set[str] = set()
            self._used_ids: set[str] = set(self.db.graphs)
            self._read_journal()
            self._reconcile()
        except BaseException:
            self._lock.release()
            raise

    # ------------------------------------------------------------ lifecycle
    def close(self) -> None:
        """Release the database lock (the writer can no longer add results)."""
        self._lock.release()

    def __enter__(self) -> "Writer":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -------------------------------------------------------------- journal
    def _read_journal(self) -> None:
        if not self.journal.exists():
            return
        raw = self.journal.read_bytes()
        if raw and not raw.endswith(b"\n"):
            # A line torn by a kill: cut it off, or the next line would be glued to it.
            with open(self.journal, "r+b") as fh:
                fh.truncate(raw.rfind(b"\n") + 1)
                os.fsync(fh.fileno())
            raw = raw[:raw.rfind(b"\n") + 1]
        for line in raw.decode("utf-8", errors="replace").splitlines():
            try:
                rec = json.loads(line)
            except json.JSONDecodeError:
                continue  # a damaged line: that unit is simply redone
            if isinstance(rec, dict) and "key" in rec:
                self.done[rec["key"]] = rec
                if rec.get("id"):
                    self._used_ids.add(str(rec["id"]))

    def _reconcile(self) -> None:
        """Make the journal agree with the entries (see the class docstring)."""
        owner = {gid: unit_key(m.provenance) for gid, m in sorted(self.db.graphs.items())}
        for key, rec in self.done.items():
            theirs = owner.get(rec.get("id")) if rec.get("outcome") == "stored" else None
            if theirs is not None and theirs != key:
                self._redo.add(key)   # its entry was overwritten by another unit's
        for gid, key in owner.items():
            rec = self.done.get(key) if key else None
            if key is None or (rec and rec.get("outcome") == "stored" and owner.get(rec.get("id")) == key):
                continue
            self._log({"key": key, "outcome": "stored", "id": gid, "recovered": True})
            self._redo.discard(key)
            self.summary["recovered"] += 1

    def pending(self, units: Iterable[WorkUnit]) -> list[WorkUnit]:
        return [u for u in units if u.key in self._redo
                or self.done.get(u.key, {}).get("outcome") not in ("stored", "duplicate")]

    def _log(self, rec: dict) -> None:
        with open(self.journal, "a", encoding="utf-8") as fh:
            fh.write(json.dumps(rec) + "\n")
            fh.flush()
            os.fsync(fh.fileno())
        self.done[rec["key"]] = rec

    def _next_id(self) -> str:
        """One past the largest ``syn-NNNN`` in the database *or the journal*.

        Ids of removed entries are not reused, so a journal line never ends up
        naming another unit's entry.
        """
        pat = re.compile(rf"^{re.escape(ID_PREFIX)}-(\d+)$")
        used = [int(m.group(1)) for gid in self._used_ids if (m := pat.match(gid))]
        return f"{ID_PREFIX}-{max(used, default=0) + 1:04d}"

    def add(self, res: dict) -> str:
        """Merge one unit result; returns the outcome ("stored", "duplicate", "failed")."""
        if not self._lock.held:
            raise RuntimeError(f"{self.db_path}: writer is closed")
        if res["status"] != "ok":
            self.summary["failed"] += 1
            self.failures.append((res["key"], res.get("reason", "")))
            self._log({"key": res["key"], "outcome": "failed", "reason": res.get("reason")})
            return "failed"
        cand = _model_from_result(res, "_candidate")
        k1, k2 = self.db.k1, self.db.k2
        for mid, m in sorted(self.db.graphs.items()):
            if m.topology != cand.topology:
                continue
            cost, _ = graph_edit_distance(cand.graph, m.graph, k1=k1, k2=k2, k3=self.db.k3,
                                          upper_bound=self.dedupe_cost)
            if cost < self.dedupe_cost:
                self.summary["duplicate"] += 1
                self._log({"key": res["key"], "outcome": "duplicate", "of": mid, "cost": cost})
                return "duplicate"
        model = _model_from_result(res, self._next_id())
        write_graph(self.db_path, model)   # the entry first: a kill before the line is adopted
        self._used_ids.add(model.id)
        self.db.graphs[model.id] = model
        self.summary["stored"] += 1
        self.new_by_topology[model.topology] += 1
        self._log({"key": res["key"], "outcome": "stored", "id": model.id})
        self._redo.discard(res["key"])
        return "stored"


def _execute(units: list[WorkUnit], jobs: int, executor: str | None) -> Iterator[dict]:
    # spawned workers (volcap.parallel.imap): forking a process that holds a GL context
    # hangs (OSMesa). Workers are replaced after UNITS_PER_WORKER units: a 6,000-unit run
    # got a worker OOM-killed at 12 GB (OSMesa kept ~3 MB per render, now renewed by
    # synth.render; trimesh's voxelisation fragments the heap), and a new process starts clean.
    for _, res in imap(run_unit, units, jobs=jobs, executor=executor,
                       max_tasks_per_child=UNITS_PER_WORKER):
        yield res


def generate(db_path, units: list[WorkUnit], *, jobs: int = 1, executor: str | None = None,
             dedupe_cost: float = 0.05, progress: bool = True, k3: float = 0.0,
             wait: float = 0.0, on_wait=None) -> Writer:
    """Run ``units`` and merge their results into the database at ``db_path``.

    The database lock is held for the whole run (see :class:`Writer`; ``wait``
    and ``on_wait`` as there) and released on return, also on error.
    Results arrive in completion order; the writer sorts nothing, but unit results
    are deterministic and the journal order is the order of merging. For a fully
    deterministic database use ``jobs=1`` or re-run (already stored units are skipped).
    """
    with Writer(Path(db_path), dedupe_cost=dedupe_cost, k3=k3, wait=wait, on_wait=on_wait) as writer:
        _run(writer, units, jobs, executor, progress)
    return writer


def _run(writer: Writer, units: list[WorkUnit], jobs: int, executor: str | None,
         progress: bool) -> None:

    todo = writer.pending(units)
    writer.summary["skipped (done earlier)"] = len(units) - len(todo)
    if not todo:
        return
    results = _execute(todo, jobs, executor)
    if jobs > 1 or executor:
        # merge in plan order so the database does not depend on worker timing
        order = {u.key: i for i, u in enumerate(todo)}
        buffered: dict[int, dict] = {}
        nxt = 0
        with tqdm(total=len(todo), desc="generate", unit="pose", disable=None if progress else True,
                  file=sys.stderr) as bar:
            for res in results:
                buffered[order[res["key"]]] = res
                bar.update(1)
                while nxt in buffered:
                    writer.add(buffered.pop(nxt))
                    nxt += 1
                bar.set_postfix(stored=writer.summary["stored"], dup=writer.summary["duplicate"],
                                failed=writer.summary["failed"])
    else:
        with tqdm(total=len(todo), desc="generate", unit="pose", disable=None if progress else True,
                  file=sys.stderr) as bar:
            for res in results:
                writer.add(res)
                bar.update(1)
                bar.set_postfix(stored=writer.summary["stored"], dup=writer.summary["duplicate"],
                                failed=writer.summary["failed"])
