"""The per-frame capture pipeline of the paper (Fig. 1), as one reusable object.

silhouettes -> carve (2.1) -> cleanup, squared EDT, thinning (2.2) -> skeleton,
graph (2.3.1, 2.3.2a) -> MGDB match, labels (2.3.2c) -> joints (2.4) -> with
``joint_mode="body"`` (the default, our extension) the articulated body fitted to the
labelled hull (:mod:`volcap.body`), started from the polyline joints.

In the paper frames are independent; :meth:`Pipeline.run` takes an optional
:class:`volcap.body.tracking.Tracker` that carries the body from frame to frame.
:class:`Pipeline` keeps the per-rig carving tables so a sequence pays for them once.
"""

from __future__ import annotations

import functools
import math
import time
from collections.abc import Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field

import networkx as nx
import numpy as np

from volcap import lazy
from volcap.body.fit import BodyFitParams
from volcap.body.skeleton import BodyDims
from volcap.body.tracking import Tracker
from volcap.hull.carving import Carver
from volcap.joints.fit import fit_joints
from volcap.joints.params import JointFitParams
from volcap.matching.attributes import add_height
from volcap.matching.completion import complete_limbs
from volcap.matching.edit_distance import confidence, label_branches, match
from volcap.matching.graph import skeleton_graph
from volcap.skeleton.distance import occupied_box
from volcap.skeleton.morphology import cleanup as _cleanup
from volcap.skeleton.skeletonize import Skeleton, skeletonize_volume
from volcap.volume import Volume

# Only joint_mode="body" fits the body; its module needs scipy.spatial (0.5-1 s to
# import), which the paper's polyline joints never use.
body_frame = lazy.module("volcap.body.frame")

__all__ = ["PipelineConfig", "SkeletonResult", "FrameResult", "Pipeline", "skeleton_stages",
           "estimate_graph", "match_graph", "estimate_match", "check_k3", "empty_hull_reason", "views_at_image_border"]


def check_k3(k3: float | None, name: str = "k3") -> float | None:
    """Check a branch-height matching weight (our extension, :mod:`volcap.matching.attributes`).

    Parameters
    ----------
    k3 : float or None
        ``None`` (use the database's ``matching.k3``) or a finite number >= 0.
    name : str
        How the value is called in the error message (e.g. ``"--k3"``).

    Returns
    -------
    float or None
        ``k3`` unchanged.

    Raises
    ------
    ValueError
        ``--k3: expected a finite number >= 0, got -1.0``.
    """
    if k3 is None:
        return None
    try:
        ok = float(k3) >= 0 and math.isfinite(float(k3))
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise ValueError(f"{name}: expected a finite number >= 0, got {k3!r}")
    return k3


@dataclass(frozen=True)
class PipelineConfig:
    """Parameters of every stage.

    Attributes
    ----------
    pitch : float
        Voxel edge, metres (paper section 3.1: 0.02).
    bounds : tuple or None
        ``(lo, hi)`` world box to carve (metres); ``None`` = the rig's common volume.
    cleanup : bool
        Opening/closing of section 2.2 (see :func:`volcap.skeleton.morphology.cleanup`).
    method : str
        ``"saito"`` (the paper's thinning) or ``"lee"`` (scikit-image, for comparison).
    prune : bool
        Spur pruning of the skeleton (:func:`volcap.skeleton.thinning.prune_spurs`). The paper
        does not prune and the skeleton module's default is off, as the paper's; the
        *pipeline* prunes by default because it measured better on held-out bodies
        (the library on an unseen body shape, against a database built both ways during
        development: topology 72 % -> 93 %, part labels 89 % -> 92 %), and
        MGDB entries are generated with the same setting, so inputs and models
        agree. ``--no-prune`` gives the paper's behaviour.
    k : int
        Number of ranked model matches kept (the runner-up gives the margin).
    min_views : int or None
        Carving policy (:meth:`volcap.hull.carving.Carver.carve`): keep a voxel seen by at
        least this many cameras and inside every silhouette that sees it. ``None``
        requires all cameras to see it (section 2.1's strict intersection), which cuts
        off limbs near the edge of the common field of view: on every 20th frame of
        the CMU walk, 6 of 8 views kept 99.5 % of the body inside the hull where the
        strict rule kept 85-99 %. Capped at the number of cameras.
    """

    pitch: float = 0.02
    bounds: tuple | None = None
    cleanup: bool = True
    method: str = "saito"
    prune: bool = True
    k: int = 3
    min_views: int | None = 6
    extend_to_surface: bool = True
    #: Weight of the branch-height term of node substitution (our extension,
    #: :mod:`volcap.matching.attributes`); ``None`` = the database's ``k3``.
    k3: float | None = None
    #: Relabel deleted branches that continue a limb (our extension,
    #: :mod:`volcap.matching.completion`); False = the paper's UNLABELED.
    complete_limbs: bool = True
    #: Tuned numbers of the joint fit and of limb completion (section 2.4).
    joints: JointFitParams = JointFitParams()
    #: Search nodes one database query may expand (:func:`volcap.matching.edit_distance.match`);
    #: ``None`` = exact search however long it takes. Chosen on training frames
    #: (``scripts/measure_match_budget.py``, docs/matching.md): 20,000 was above every
    #: query of 61 frames of CMU train/ (height x1.04, thickness x1.10; max 19,170) against
    #: the database before its last train/ pass; against the shipped one, 3 of 122 train
    #: frames on two other shapes expand more and 2 of them change their best match. It
    #: bounds the rare graph unlike every model (a validation frame of 19 branches took
    #: 178 s exact).
    match_budget: int | None = 20_000
    #: ``"body"`` (the default): joints of the articulated body fitted to the labelled
    #: hull, all of them, with sides (:mod:`volcap.body`, our extension);
    #: ``"polyline"``: the paper's polyline joints with ``_a``/``_b`` names (section
    #: 2.4), only where a labelled branch shows them. Chosen on train/ captures (docs/
    #: joints.md, "Joint modes"): on every train-side set the body has all 16 joints in
    #: every frame (the polyline 44-67 %), a lower MPJPE and at least as many frames
    #: with all 5 extremities within 10 cm.
    joint_mode: str = "body"
    #: Tuned numbers of the body fit (:class:`volcap.body.fit.BodyFitParams`).
    body: BodyFitParams = BodyFitParams()

    def __post_init__(self):
        check_k3(self.k3)
        if self.joint_mode not in ("body", "polyline"):
            raise ValueError(f"joint_mode: expected 'body' or 'polyline', got {self.joint_mode!r}")


class _Timer:
    def __init__(self):
        self.ms: dict[str, float] = {}

    @contextmanager
    def __call__(self, stage: str):
        t0 = time.perf_counter()
        try:
            yield
        finally:
            self.ms[stage] = self.ms.get(stage, 0.0) + (time.perf_counter() - t0) * 1e3


@dataclass(frozen=True)
class SkeletonResult:
    """Output of the volume half of the pipeline (sections 2.2-2.3.2a)."""

    #: The visual hull after cleanup (section 2.2), cropped to its box + 1 empty voxel
    #: when cleaned.
    volume: Volume
    #: Thinned skeleton with its branches and junctions (section 2.2, 2.3.1).
    skeleton: Skeleton
    #: Branch graph with normalised attributes (section 2.3.1, 2.3.2a).
    graph: nx.Graph
    #: Stage -> milliseconds, up to the graph.
    timings_ms: dict[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class FrameResult:
    """The estimate of one frame: one RESULT.json frame record, plus the volume half in memory.

    Attributes
    ----------
    frame : int or None
        Frame number.
    fields : dict
        The record's fields between ``frame`` and ``error``/``timings_ms``, in
        RESULT.json order (docs/formats.md): ``n_voxels``, ..., ``junctions`` for an
        estimated frame; what was computed before the failure for a failed one.
    error : str or None
        ``"ExceptionType: message"`` of a failed frame, ``None`` when estimated.
    timings_ms : dict
        Stage -> milliseconds (``total`` = compute time, ``decode`` = reading the masks).
    skeleton : SkeletonResult or None
        The volume, skeleton and graph of the frame (not written to RESULT.json);
        ``None`` for a failed frame, or once dropped to save memory.
    """

    frame: int | None
    fields: dict = field(default_factory=dict)
    error: str | None = None
    timings_ms: dict[str, float] = field(default_factory=dict)
    skeleton: SkeletonResult | None = field(default=None, repr=False, compare=False)

    @property
    def ok(self) -> bool:
        """True when the frame was estimated (no ``error``)."""
        return self.error is None

    def to_record(self) -> dict:
        """The RESULT.json frame dict (docs/formats.md)."""
        rec: dict = {"frame": self.frame, **self.fields}
        if self.error is not None:
            rec["error"] = self.error
        rec["timings_ms"] = dict(self.timings_ms)
        return rec


def views_at_image_border(masks: Sequence[np.ndarray]) -> list[int]:
    """Indices of the views whose foreground reaches the image border.

    Such a silhouette is cut by the camera's field of view: part of the person is
    outside the image, so the visual hull (section 2.1) loses that part.
    """
    out = []
    for i, m in enumerate(masks):
        m = np.asarray(m, bool)
        if m.ndim == 2 and m.size and (m[0].any() or m[-1].any() or m[:, 0].any() or m[:, -1].any()):
            out.append(i)
    return out


def _views(idx: Sequence[int], rig=None) -> str:
    names = []
    for i in idx:
        cam = rig.cameras[i] if rig is not None and i < len(rig.cameras) else None
        names.append(f"{i} ({cam.name})" if cam is not None else str(i))
    return ", ".join(names)


def empty_hull_reason(masks: Sequence[np.ndarray], rig=None) -> str:
    """Why carving ``masks`` gave no voxel, as one line (section 2.1).

    Names the views without foreground (all-black masks), else the views whose
    silhouettes are cut by the image border (the person outside the studio's common
    field of view), else says the views disagree (calibration or masks).
    """
    empty = [i for i, m in enumerate(masks) if not np.asarray(m).any()]
    border = [i for i in views_at_image_border(masks) if i not in empty]
    if empty:
        msg = f"empty visual hull: no foreground in views {_views(empty, rig)}"
        if border:
            msg += (f"; the silhouettes in views {_views(border, rig)} reach the image border "
                    "(the person is outside the studio's common field of view?)")
        return msg
    if border:
        return (f"empty visual hull: cut by the field of view: the silhouettes in views "
                f"{_views(border, rig)} reach the image border (the person is outside the "
                "studio's common field of view)")
    return ("empty visual hull: the views disagree (every view has foreground, but no voxel "
            "is inside the silhouettes of the cameras that see it; check the calibration "
            "and the masks)")


def _cleanup_cropped(volume: Volume) -> Volume:
    """Cleanup (section 2.2) of ``volume``, cropped to the cleaned hull's box + 1 empty voxel.

    The voxels and, bit for bit, the origin that cropping ``cleanup(volume)`` (on the
    input's grid, grown where the closing's padded box reaches past it) would give,
    without allocating that grid (3.8 M voxels at 2 cm) and scanning it again.
    """
    cleaned = _cleanup(volume, crop=True)
    tight = occupied_box(cleaned.occupancy)
    if tight is None:
        return _cleanup(volume)
    off = np.rint((cleaned.origin - volume.origin) / volume.pitch).astype(np.int64)
    grid_lo = np.minimum(off, 0)   # index 0 of the grown grid in the input's
    t0, t1 = tight[0] - 1, tight[1] + 1
    occ = np.ascontiguousarray(cleaned.occupancy[t0[0]:t1[0], t0[1]:t1[1], t0[2]:t1[2]])
    # The two steps of with_occupancy: the grown grid's origin, then the crop's.
    grid_origin = volume.origin + grid_lo * volume.pitch
    return Volume(occ, grid_origin + (off - grid_lo + t0) * volume.pitch, volume.pitch)


def skeleton_stages(volume: Volume, config: PipelineConfig | None = None, *,
                    timer: _Timer | None = None) -> SkeletonResult:
    """Cleanup, squared EDT, thinning, skeleton and graph of one volume (2.2-2.3.2a).

    Used identically by ``volcap estimate``, ``mgdb generate`` and the ground truth of
    ``synth``, so that model graphs and input graphs come from the same code.
    """
    c = config or PipelineConfig()
    cleanup, method, prune = c.cleanup, c.method, c.prune

    timer = timer or _Timer()
    if cleanup:
        with timer("cleanup"):
            volume = _cleanup_cropped(volume)
    skel = skeletonize_volume(volume, method=method, prune=prune, timings=timer.ms)
    with timer("graph"):
        graph = skeleton_graph(skel)
        add_height(graph)  # our extension (docs/matching.md); unused while k3 = 0
    return SkeletonResult(volume, skel, graph, dict(timer.ms))


def match_graph(graph, db, *, k: int = 3, k3: float | None = None,
                match_budget: int | None = None, timer: _Timer | None = None) -> tuple[list, bool]:
    """The ``k`` (at least 2) best MGDB matches of a skeleton graph (section 2.3.2c).

    Returns
    -------
    matches : list of volcap.matching.edit_distance.Match
        Best first; never empty.
    exact : bool
        False when ``match_budget`` search nodes did not suffice for an exact search.
    """
    timer = timer or _Timer()
    stats: dict = {}
    with timer("match"):
        matches = match(graph, db, k=max(2, k), k3=k3, stats=stats, max_expanded=match_budget)
    if not matches:
        raise RuntimeError("no model in the database matched")
    return matches, bool(stats.get("exact", True))


def estimate_match(graph, db, matches: Sequence, rank: int = 0, *, k: int = 3,
                   extend_to_surface: bool = True, timer: _Timer | None = None,
                   complete: bool = True, joint_params: JointFitParams | None = None,
                   exact: bool = True) -> dict:
    """Label branches and fit polyline joints after the match of rank ``rank`` (2.3.2c, 2.4).

    With ``complete`` (our extension), deleted branches that continue a limb take
    its label (:func:`volcap.matching.completion.complete_limbs`). ``joint_params``
    (None = the defaults) go to limb completion and the joint fit.

    Returns the part of a RESULT.json frame record that depends on the database:
    ``model``, ``topology``, ``cost``, ``margin`` (of the best match),
    ``labels`` (node -> label), ``joints``, ``angles``, ``junction_ends`` (the joints
    at an end of their curve that meets other branches), ``match_exact``.
    """
    timer = timer or _Timer()
    chosen = matches[rank]
    model = db.graphs[chosen.model_id]
    with timer("labels"):
        labels = label_branches(graph, model.graph, chosen.mapping)
        if complete:
            labels = complete_limbs(graph, labels, params=joint_params)
    with timer("joints"):
        joints = fit_joints(graph, labels, extend_to_surface=extend_to_surface,
                            params=joint_params)
    return {
        "model": chosen.model_id,
        "topology": model.topology,
        "cost": float(chosen.cost),
        "margin": float(confidence(matches)),
        "labels": labels,
        "suggestions": [(m.model_id, float(m.cost)) for m in matches[:k]],
        "match_exact": bool(exact),
        "joints": {n: [float(v) for v in p] for n, p in joints.positions.items()},
        "angles": {n: float(a) for n, a in joints.angles.items()},
        "junction_ends": sorted(joints.junction_ends),
    }


def estimate_graph(graph, db, *, k: int = 3, extend_to_surface: bool = True,
                   timer: _Timer | None = None, k3: float | None = None,
                   complete: bool = True, joint_params: JointFitParams | None = None,
                   match_budget: int | None = None) -> dict:
    """Match a skeleton graph against the MGDB, label branches, fit joints (2.3.2c, 2.4).

    :func:`match_graph` then :func:`estimate_match` of the best match; ``match_exact``
    is False when ``match_budget`` search nodes did not suffice for an exact search
    (the best match found is used).
    """
    matches, exact = match_graph(graph, db, k=k, k3=k3, match_budget=match_budget, timer=timer)
    return estimate_match(graph, db, matches, 0, k=k, extend_to_surface=extend_to_surface,
                          timer=timer, complete=complete, joint_params=joint_params, exact=exact)


def branch_records(graph, labels: dict | None = None) -> list[dict]:
    """RESULT.json ``branches``: id, label, normalised attributes and skeleton points (metres)."""
    out = []
    for n, d in sorted(graph.nodes(data=True)):
        out.append({
            "id": int(n),
            "label": (labels or {}).get(n, "UNLABELED"),
            "length": float(d["length"]),
            "volume": float(d["volume"]),
            "length_m": float(d["length_m"]),
            "n_voxels": int(d["n_voxels"]),
            "end_types": list(d["end_types"]),
            "points_m": np.round(np.asarray(d["points_m"], float), 4).tolist(),
        })
    return out


def carve_hull(carver, masks, config: PipelineConfig | None = None) -> Volume:
    """Carve with the pipeline's view policy (``config.min_views``), as every tool does."""
    return carver.carve(masks, min_views=_min_views(config or PipelineConfig(), carver.rig))


def _min_views(config: PipelineConfig, rig) -> int | None:
    """``config.min_views`` capped at the number of cameras (None = all must see)."""
    return None if config.min_views is None else min(int(config.min_views), len(rig))


def junction_records(skeleton) -> list[dict]:
    """RESULT.json ``junctions``: centre (metres) and maximal-ball radius of each cluster."""
    pts, rad = skeleton.junction_points_m, skeleton.junction_radius_m
    return [{"id": i, "position": np.round(p, 4).tolist(), "radius_m": round(float(r), 4)}
            for i, (p, r) in enumerate(zip(pts, rad))]


class Pipeline:
    """Masks in, one RESULT.json frame record out.

    Parameters
    ----------
    rig : volcap.hull.cameras.Rig
    db : volcap.mgdb.database.Database or None
        Without a database only the skeleton graph is produced.
    config : PipelineConfig
    dims : BodyDims, optional
        The subject's body for ``joint_mode="body"`` (default: the default body).
    """

    def __init__(self, rig, db=None, config: PipelineConfig | None = None,
                 dims: BodyDims | None = None):
        self.rig = rig
        self.db = db
        self.config = config or PipelineConfig()
        self.dims = dims or BodyDims()
        self.carver = Carver(rig, pitch=self.config.pitch, bounds=self.config.bounds)
        mv = _min_views(self.config, rig)
        if mv is not None:
            # the per-rig view-count table is built once here, not inside frame 1's timing
            self.carver.seen_by(mv)

    def carve(self, masks: Sequence[np.ndarray], timer: _Timer | None = None) -> Volume:
        timer = timer or _Timer()
        with timer("carve"):
            return carve_hull(self.carver, masks, self.config)

    def skeleton(self, masks: Sequence[np.ndarray], timer: _Timer | None = None) -> SkeletonResult:
        """Carve and run the volume half of the pipeline."""
        timer = timer or _Timer()
        volume = self.carve(masks, timer)
        if volume.n_voxels == 0:
            raise RuntimeError(empty_hull_reason(masks, self.rig))
        return skeleton_stages(volume, self.config, timer=timer)

    def run(self, masks: Sequence[np.ndarray], frame: int | None = None,
            tracker: Tracker | None = None) -> FrameResult:
        """Full estimate of one frame; never raises for a bad frame (``error`` field instead).

        With ``tracker`` (body mode), the body starts from its prediction and is
        re-initialised from the MGDB match when the residual jumps.
        """
        timer = _Timer()
        record: dict = {}
        res = None
        error = None
        t0 = time.perf_counter()
        try:
            res = self.skeleton(masks, timer)
            record.update(n_voxels=res.volume.n_voxels,
                          n_components=int(res.graph.graph.get("n_components", 1)),
                          cycle_rank=int(res.graph.graph.get("cycle_rank", 0)))
            labels = None
            if self.db is not None:
                cfg = self.config
                matches, exact = match_graph(res.graph, self.db, k=cfg.k, k3=cfg.k3,
                                             match_budget=cfg.match_budget, timer=timer)
                estimate = functools.partial(
                    estimate_match, res.graph, self.db, matches, k=cfg.k,
                    extend_to_surface=cfg.extend_to_surface, complete=cfg.complete_limbs,
                    joint_params=cfg.joints, exact=exact)
                est, body = estimate(0, timer=timer), None
                if cfg.joint_mode == "body":
                    with timer("body"):
                        est, body = self._body(res, est, estimate, len(matches), frame, tracker)
                labels = est.pop("labels")
                ends = est.pop("junction_ends")
                record.update(est)
                if body is None:
                    record["junction_ends"] = ends
                    record["joint_mode"] = "polyline"
                else:
                    record.update(body)
                    record["polyline"] = {"joints": est["joints"], "angles": est["angles"],
                                          "junction_ends": ends}
            record["branches"] = branch_records(res.graph, labels)
            record["edges"] = sorted([sorted([int(a), int(b)]) for a, b in res.graph.edges()])
            record["junctions"] = junction_records(res.skeleton)
        except Exception as exc:  # a failed frame must not stop the sequence
            error = f"{type(exc).__name__}: {exc}"
            if tracker is not None:
                tracker.update(frame, None)
            border = views_at_image_border(masks)
            if res is not None and border:
                # A hull cut by the image borders fails deep inside a later stage; name the cause.
                error = (f"visual hull cut by the field of view ({res.volume.n_voxels} voxels; "
                         f"the silhouettes in views {_views(border, self.rig)} reach the image "
                         f"border): {error}")
            res = None
        timer.ms["total"] = (time.perf_counter() - t0) * 1e3
        return FrameResult(frame=frame, fields=record, error=error,
                           timings_ms={k: round(v, 3) for k, v in timer.ms.items()}, skeleton=res)

    def _body(self, res: SkeletonResult, est: dict, estimate, n_matches: int, frame,
              tracker) -> tuple[dict, dict]:
        """The body fit of a frame: the estimate of the match whose labelling it took
        (``est`` or a runner-up's, ``estimate(rank)``) and the RESULT fields of the body
        (``joints`` become the body's, the paper's move to ``polyline``)."""
        ests = [est]

        def ranked():
            # a runner-up is labelled only when the fit asks for it
            for rank in range(n_matches):
                if rank == len(ests):
                    try:
                        ests.append(estimate(rank))
                    except Exception:  # a runner-up it cannot label: the best match stands
                        return
                yield ests[rank]["labels"], ests[rank]

        def fit_one(labels, est, **kw):
            joints = {n: np.asarray(p, float) for n, p in est["joints"].items()}
            return body_frame.fit_frame(res.skeleton, res.graph, labels, joints, self.dims,
                                        self.config.body, junction_ends=est["junction_ends"],
                                        **kw)
        start = tracker.predict(frame) if tracker is not None else None
        recovered = False
        if start is None:
            fit, rank, n = body_frame.fit_ranked(ranked(), fit_one, self.config.body)
        else:
            rank = 0
            fit, n = fit_one(est["labels"], est, start=start,
                             hypotheses=False)
            if tracker.params.compete or tracker.needs_recovery(fit):
                fit2, rank2, n2 = body_frame.fit_ranked(ranked(), fit_one, self.config.body)
                n += n2
                recovered = fit2.selection < fit.selection if tracker.params.compete \
                    else fit2.cost < fit.cost
                fit, rank = (fit2, rank2) if recovered else (fit, rank)
        if tracker is not None:
            tracker.update(frame, fit)
        out = body_frame.body_fields(fit, self.dims, None if self.config.body.regress_joints else {})
        out["joint_mode"] = "body"
        out["fits"] = n
        out["match_rank"] = rank
        out["tracked"] = start is not None
        out["recovered"] = recovered
        return ests[rank], out
