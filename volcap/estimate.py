"""The capture loop of ``volcap estimate``: every selected frame through the pipeline.

Frames are independent (no tracking, as in the paper), so a frame that fails is
recorded with its ``error`` and the loop goes on. :func:`estimate_capture` is the
library form of ``volcap estimate``; :meth:`EstimateResult.to_json_dict` is the
RESULT.json it writes (docs/formats.md).
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from volcap.errors import VolcapError
from volcap.io.jsonsafe import json_safe
from volcap.pipeline import FrameResult, Pipeline, PipelineConfig

__all__ = ["EstimateResult", "estimate_capture", "config_record"]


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
    """

    capture: str
    mgdb: str
    config: PipelineConfig
    source: str
    frames: tuple[FrameResult, ...]

    @property
    def n_failed(self) -> int:
        """Frames that failed (their record has an ``error``)."""
        return sum(not f.ok for f in self.frames)

    @property
    def n_estimated(self) -> int:
        """Frames estimated."""
        return len(self.frames) - self.n_failed

    def to_json_dict(self) -> dict:
        """The RESULT.json document: ``capture``, ``mgdb``, ``config``, ``frames``."""
        return {"capture": self.capture, "mgdb": self.mgdb,
                "config": config_record(self.config, self.source),
                "frames": [f.to_record() for f in self.frames]}


def estimate_capture(capture, db, config: PipelineConfig | None = None, *,
                     frames: Sequence[int] | None = None, source: str = "auto",
                     progress: Callable[[int, int, int], None] | None = None,
                     on_frame: Callable[[FrameResult], None] | None = None) -> EstimateResult:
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
        Called after each frame with its in-memory :class:`volcap.pipeline.SkeletonResult`
        (e.g. for figures); the returned result keeps only the records, so a long
        capture does not hold every volume.

    Returns
    -------
    EstimateResult

    Raises
    ------
    VolcapError
        No frame selected, or an empty database, before any frame is processed.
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
    pipe = Pipeline(capture.rig, db, config)
    done: list[FrameResult] = []
    failed = 0
    for frame in frames:
        t0 = time.perf_counter()
        try:
            masks = capture.masks(frame, source=source)
        except (ValueError, OSError) as exc:
            fr = FrameResult(frame=frame, error=f"{type(exc).__name__}: {exc}")
        else:
            decode_ms = (time.perf_counter() - t0) * 1e3
            fr = pipe.run(masks, frame=frame)
            fr = dataclasses.replace(fr, timings_ms={**fr.timings_ms, "decode": round(decode_ms, 3)})
            if on_frame is not None:
                on_frame(fr)
        failed += not fr.ok
        done.append(dataclasses.replace(fr, skeleton=None))
        if progress is not None:
            progress(len(done), len(frames), failed)
    return EstimateResult(capture=str(Path(str(where)).resolve()), mgdb=str(Path(db.path).resolve()),
                          config=config, source=source, frames=tuple(done))
