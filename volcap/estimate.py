"""The capture loop of ``volcap estimate``: every selected frame through the pipeline.

In the paper frames are independent; in body mode (the default) a sequence is
tracked (:mod:`volcap.body.tracking`) and the subject's body is calibrated from the
capture first unless given (:func:`calibrate_capture`). A frame that fails is
recorded with its ``error`` and the loop goes on. :func:`estimate_capture` is the
library form of ``volcap estimate``; :meth:`EstimateResult.to_json_dict` is the
RESULT.json it writes (docs/formats.md).
"""

from __future__ import annotations

import dataclasses
import pickle
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import partial
from pathlib import Path

import numpy as np

from volcap.body.calibrate import Calibration, CalibrationParams, calibrate_body
from volcap.body.skeleton import BodyDims
from volcap.body.tracking import Tracker, TrackParams, default_track
from volcap.errors import VolcapError
from volcap.io.capture import open_capture
from volcap.io.jsonsafe import json_safe
from volcap.mgdb.database import load_database
from volcap.parallel import imap, run_in_order, worker_cached
from volcap.pipeline import FrameResult, Pipeline, PipelineConfig

__all__ = ["EstimateResult", "estimate_capture", "estimate_frame", "FrameJob", "run_frame_job",
           "config_record", "calibrate_capture", "calibration_frames", "labelled_graphs"]


def config_record(config: PipelineConfig, source: str) -> dict:
    """RESULT.json ``config``: every :class:`PipelineConfig` field, JSON-safe, plus ``source``."""
    return {**json_safe(dataclasses.asdict(config)), "source": source}


@dataclass(frozen=True)
class EstimateResult:
    """The estimate of a capture: what ``volcap estimate`` writes as RESULT.json.

    Attributes
    ----------
    capture : str
        Capture directory (absolute).
    mgdb : str
        Database directory (absolute).
    config : PipelineConfig
        As run; ``k3`` is the weight actually used (the database's when not given).
    source : str
        Silhouette source (``auto``, ``mask`` or ``image``).
    frames : tuple of FrameResult
        In the order estimated, without their in-memory ``skeleton`` (see ``on_frame``).
    dims : BodyDims or None
        The body fitted in body mode (given or calibrated), ``None`` in polyline mode.
    tracked : bool
        Whether the sequence was tracked.
    """

    capture: str
    mgdb: str
    config: PipelineConfig
    source: str
    frames: tuple[FrameResult, ...]
    dims: BodyDims | None = None
    tracked: bool = False

    @property
    def n_failed(self) -> int:
        """Frames that failed (their record has an ``error``)."""
        return sum(not f.ok for f in self.frames)

    @property
    def n_estimated(self) -> int:
        """Frames estimated."""
        return len(self.frames) - self.n_failed

    def to_json_dict(self) -> dict:
        """The RESULT.json document: ``capture``, ``mgdb``, ``config``, ``joint_mode``,
        ``tracked``, ``body`` (body mode), ``frames``."""
        doc = {"capture": self.capture, "mgdb": self.mgdb,
               "config": config_record(self.config, self.source),
               "joint_mode": self.config.joint_mode, "tracked": self.tracked}
        if self.dims is not None:
            doc["body"] = self.dims.to_dict()
        doc["frames"] = [f.to_record() for f in self.frames]
        return doc


def calibration_frames(frames: Sequence[int], n: int = 24) -> list[int]:
    """Up to ``n`` frames spread evenly over ``frames`` (the ones calibration looks at)."""
    frames = list(frames)
    if len(frames) <= n:
        return frames
    idx = np.unique(np.linspace(0, len(frames) - 1, n).round().astype(int))
    return [frames[i] for i in idx]


def labelled_graphs(capture, db, config: PipelineConfig | None = None, *,
                    frames: Sequence[int], source: str = "auto",
                    progress: Callable[[int, int, int], None] | None = None) -> list[tuple]:
    """The branch graph and branch labels of each frame that the pipeline estimates.

    Runs the pipeline up to the paper's polyline joints (section 2.4) on ``frames``;
    a frame that fails is left out. What calibration measures (:func:`calibrate_capture`,
    and ``scripts/fit_calibration.py``, which fits its references).

    Returns
    -------
    list of (networkx.Graph, dict)
        Per estimated frame: the graph and ``{branch id: Table 1 label}``.
    """
    config = dataclasses.replace(config or PipelineConfig(), joint_mode="polyline")
    if config.k3 is None:
        config = dataclasses.replace(config, k3=float(db.k3))
    pipe = Pipeline(capture.rig, db, config)
    got = []
    failed = 0
    for i, frame in enumerate(frames):
        try:
            fr = pipe.run(capture.masks(frame, source=source), frame=frame)
        except (ValueError, OSError):
            fr = None
        if fr is not None and fr.ok and fr.skeleton is not None:
            labels = {b["id"]: b["label"] for b in fr.fields["branches"]}
            got.append((fr.skeleton.graph, labels))
        else:
            failed += 1
        if progress is not None:
            progress(i + 1, len(frames), failed)
    return got


def calibrate_capture(capture, db, config: PipelineConfig | None = None, *,
                      frames: Sequence[int] | None = None, source: str = "auto",
                      params: CalibrationParams | None = None,
                      progress: Callable[[int, int, int], None] | None = None) -> Calibration:
    """The subject's :class:`BodyDims` from frames of a capture (``volcap calibrate``).

    Hands the free limbs of :func:`labelled_graphs` on ``frames`` (default:
    :func:`calibration_frames` of the capture) to
    :func:`volcap.body.calibrate.calibrate_body`. Never reads ground truth.

    Raises
    ------
    VolcapError
        No usable frame (see :func:`calibrate_body`).
    """
    frames = calibration_frames(capture.frames) if frames is None else list(frames)
    got = labelled_graphs(capture, db, config, frames=frames, source=source, progress=progress)
    where = getattr(capture, "path", "capture")
    return calibrate_body(got, params, source=f"{where} frames {_frames_text(frames)}")


def _frames_text(frames: Sequence[int]) -> str:
    frames = list(frames)
    if len(frames) <= 6:
        return ",".join(map(str, frames))
    return f"{frames[0]}..{frames[-1]} ({len(frames)})"


def estimate_capture(capture, db, config: PipelineConfig | None = None, *,
                     frames: Sequence[int] | None = None, source: str = "auto",
                     progress: Callable[[int, int, int], None] | None = None,
                     on_frame: Callable[[FrameResult], None] | None = None,
                     dims: BodyDims | None = None, track: bool | None = None,
                     track_params: TrackParams | None = None, jobs: int = 1,
                     executor: str | None = None) -> EstimateResult:
    """Estimate part labels and joints for frames of a capture (paper Fig. 1).

    Parameters
    ----------
    capture : volcap.io.capture.Capture
        An opened capture directory (``rig``, ``frames``, ``masks(frame, source=...)``).
    db : volcap.mgdb.database.Database
        The model graph database; refused when it holds no graph.
    config : PipelineConfig, optional
        A ``k3`` of ``None`` is replaced by the database's ``matching.k3`` (the same
        matching, and RESULT.json records the weight used).
    frames : sequence of int, optional
        Default: every frame of the capture.
    source : {"auto", "mask", "image"}
        Silhouettes from mask files, from background subtraction, or masks when present.
    progress : callable(done, total, failed), optional
        Called after each frame.
    on_frame : callable(FrameResult), optional
        Called after each estimated frame with its in-memory
        :class:`volcap.pipeline.SkeletonResult` (e.g. for figures; with ``jobs > 1``
        in completion order, the volume sent back from the worker); the returned result keeps only the records, so a long
        capture does not hold every volume.
    dims : BodyDims, optional
        Body mode: the subject's body; default calibrated from the capture
        (:func:`calibrate_capture` on up to 24 of the selected frames).
    track : bool, optional
        Body mode: carry the body from frame to frame; default
        :func:`volcap.body.tracking.default_track` (the capture has an ``fps`` and
        the selected frames are close in time).
    jobs : int
        Worker processes for the frames (:func:`volcap.parallel.imap`); each opens
        the capture at ``capture.path`` and loads the database from ``db.path`` once
        (through its index). The result is the same as with one process, apart from
        ``timings_ms``. A tracked sequence runs in this process, in order (each frame
        starts from the previous one).
    executor : str, optional
        ``dask://HOST:PORT``: the frames go to that Dask cluster's workers instead
        (same result; the workers must see the capture and database paths).

    Returns
    -------
    EstimateResult

    Raises
    ------
    VolcapError
        No frame selected, or an empty database, before any frame is processed;
        ``jobs > 1`` or ``executor`` for a capture or database without a path.
    """
    config = config or PipelineConfig()
    frames = list(capture.frames if frames is None else frames)
    where = getattr(capture, "path", "capture")
    if not frames:
        raise VolcapError(f"{where}: no frames to estimate")
    if not db.graphs:
        raise VolcapError(f"{db.path}: the database has no model graphs; add some with "
                          "`mgdb generate` or pass another --mgdb")
    if config.k3 is None:
        config = dataclasses.replace(config, k3=float(db.k3))
    body = config.joint_mode == "body"
    if body and dims is None:
        dims = calibrate_capture(capture, db, config, frames=calibration_frames(frames),
                                 source=source).dims
    if track is None:
        track = body and default_track(getattr(capture, "fps", None), frames, track_params)
    track = bool(track and body)
    tracker = Tracker(track_params or TrackParams(), getattr(capture, "fps", None)) if track else None
    if (min(jobs, len(frames)) > 1 or executor) and not track:
        done = _estimate_parallel(capture, db, config, frames, source, dims, jobs, executor,
                                  progress, on_frame)
    else:
        pipe = Pipeline(capture.rig, db, config, dims=dims)
        done = []
        failed = 0
        for frame in frames:
            fr = estimate_frame(pipe, capture, frame, source, tracker)
            if on_frame is not None and fr.ok:
                on_frame(fr)
            failed += not fr.ok
            done.append(dataclasses.replace(fr, skeleton=None))
            if progress is not None:
                progress(len(done), len(frames), failed)
    return EstimateResult(capture=str(Path(str(where)).resolve()), mgdb=str(Path(db.path).resolve()),
                          config=config, source=source, frames=tuple(done),
                          dims=dims if body else None, tracked=track)


def estimate_frame(pipe: Pipeline, capture, frame: int, source: str = "auto",
                   tracker: Tracker | None = None) -> FrameResult:
    """One frame of :func:`estimate_capture`: read its silhouettes, run the pipeline.

    Never raises for a bad frame: an unreadable mask becomes the record's ``error``.
    ``timings_ms["decode"]`` is the time spent reading the masks (ms).
    """
    t0 = time.perf_counter()
    try:
        masks = capture.masks(frame, source=source)
    except (ValueError, OSError) as exc:
        if tracker is not None:
            tracker.update(frame, None)
        return FrameResult(frame=frame, error=f"{type(exc).__name__}: {exc}")
    decode_ms = (time.perf_counter() - t0) * 1e3
    fr = pipe.run(masks, frame=frame, tracker=tracker)
    return dataclasses.replace(fr, timings_ms={**fr.timings_ms, "decode": round(decode_ms, 3)})


@dataclass(frozen=True)
class FrameJob:
    """What a worker needs to estimate frames of a capture on its own (picklable).

    Attributes
    ----------
    capture, mgdb : str
        Capture and database directories (absolute).
    config : PipelineConfig
        With ``k3`` resolved.
    source : str
        Silhouette source.
    dims : BodyDims or None
        Body mode: the subject's body.
    keep_skeleton : bool
        Send the in-memory volume half back (for ``on_frame``).
    """

    capture: str
    mgdb: str
    config: PipelineConfig
    source: str = "auto"
    dims: BodyDims | None = None
    keep_skeleton: bool = False


def _worker_pipeline(job: FrameJob):
    capture = open_capture(job.capture)
    return capture, Pipeline(capture.rig, load_database(job.mgdb), job.config, dims=job.dims)


def run_frame_job(job: FrameJob, frame: int) -> FrameResult:
    """:func:`estimate_frame` in a worker: the capture and database are opened once per worker."""
    # keyed by the pickled job: a config holding an array (bounds) is not hashable
    key = pickle.dumps(dataclasses.replace(job, keep_skeleton=False))
    capture, pipe = worker_cached(key, partial(_worker_pipeline, job))
    fr = estimate_frame(pipe, capture, frame, job.source)
    return fr if job.keep_skeleton and fr.ok else dataclasses.replace(fr, skeleton=None)


def _estimate_parallel(capture, db, config, frames, source, dims, jobs, executor,
                       progress, on_frame) -> list[FrameResult]:
    where = getattr(capture, "path", None)
    if where is None or getattr(db, "path", None) is None:
        raise VolcapError("jobs > 1 or an executor needs a capture and a database on disk "
                          "(their paths are opened by every worker)")
    job = FrameJob(capture=str(Path(where).resolve()), mgdb=str(Path(db.path).resolve()),
                   config=config, source=source, dims=dims, keep_skeleton=on_frame is not None)
    failed = 0
    count = 0

    def arrived(_i: int, fr: FrameResult) -> None:
        nonlocal failed, count
        count += 1
        failed += not fr.ok
        if on_frame is not None and fr.ok:
            on_frame(fr)
        if progress is not None:
            progress(count, len(frames), failed)

    results = run_in_order(imap(partial(run_frame_job, job), frames, jobs=jobs, executor=executor),
                           len(frames), on_result=arrived)
    return [dataclasses.replace(fr, skeleton=None) for fr in results]
