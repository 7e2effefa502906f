"""Tracking the body through a sequence (``volcap estimate --track``).

Our extension (the paper estimates every frame on its own). Each frame starts
from the previous fit with a constant-velocity prediction of the root; the
facing of the previous frame carries over (continuity of the sides). The frame is
also fitted on its own, from the MGDB matches' polyline joints (both facing
hypotheses, :mod:`volcap.body.sides`; the runner-up matches' labellings,
:func:`volcap.body.frame.fit_ranked`), and the lower selection cost wins (a
recovery when the frame's own fit wins), so one bad frame does not derail the
rest (``TrackParams.compete``; without it, only when the residual jumps above
``jump_factor`` times the recent median). A tracked fit whose feet the hull does not
confirm (:func:`volcap.body.facing.feet_cost`) is also compared with the frame's own
facing hypotheses (:func:`volcap.body.frame.fit_data`), so a wrong facing is not
carried on.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np

from volcap.body.fit import FitResult
from volcap.body.skeleton import Pose

__all__ = ["TrackParams", "Tracker", "default_track"]


@dataclass(frozen=True)
class TrackParams:
    """Tuned numbers of tracking.

    Attributes
    ----------
    jump_factor : float
        A residual above this times the median of the last ``history`` frames
        triggers re-initialisation from the MGDB match.
    history : int
        Frames in that median.
    max_gap_s : float
        Frames further apart than this (seconds) are not tracked: the previous
        pose says too little. Also the largest frame step for which
        ``volcap estimate`` tracks by default.
    compete : bool
        Every tracked frame is also fitted as an untracked one (its facings and the
        best matches' labellings, :func:`volcap.body.frame.fit_ranked`), and the
        lower selection cost wins; off: only when the residual jumps (``jump_factor``),
        and then the lower fit cost. Train-side sequences, MPJPE mm untracked /
        tracked without / with: the 131_01 walk every 20th frame 55.9 / 63.2 / 56.9,
        from frame 10 65.2 / 67.8 / 62.2, on height x1.04 / thickness x1.1 62.9 / 76.6 /
        63.7; train/ 05_02 frames 200:800:10 (x1.04, x1.1) 80.5 / 100.2 / 80.1, 13_26
        100:700:10 (x0.97, x1.15) 42.8 / 39.7 / 38.5 (docs/joints.md, "Measured:
        tracking against the frame's own hypotheses").
    """

    jump_factor: float = 1.5
    history: int = 5
    max_gap_s: float = 0.25
    compete: bool = True


def default_track(fps: float | None, frames, params: TrackParams | None = None) -> bool:
    """Whether ``volcap estimate`` tracks by default: the capture has an ``fps`` and the
    selected frames are at most ``max_gap_s`` apart (median step)."""
    params = params or TrackParams()
    frames = list(frames)
    if not fps or len(frames) < 2:
        return False
    step = float(np.median(np.diff(sorted(frames))))
    return step / float(fps) <= params.max_gap_s


@dataclass
class Tracker:
    """State of a tracked sequence: the last two fits and recent residuals.

    Use :meth:`predict` for a frame's start (``None`` = start from the MGDB match),
    :meth:`needs_recovery` on the fit from that start, and :meth:`update` with the
    frame's final fit (or ``None`` for a failed frame, which resets the track).
    """

    params: TrackParams = field(default_factory=TrackParams)
    fps: float | None = None
    _last: list = field(default_factory=list)
    _res: deque = field(default_factory=deque)

    def predict(self, frame: int) -> Pose | None:
        """The start pose of ``frame``: the previous fit, its root moved at constant velocity."""
        if not self._last:
            return None
        (f1, p1) = self._last[-1]
        if self.fps and (frame - f1) / self.fps > self.params.max_gap_s:
            return None
        root = p1.root_m.copy()
        if len(self._last) > 1:
            f0, p0 = self._last[-2]
            if f1 != f0:
                root = root + (p1.root_m - p0.root_m) * (frame - f1) / (f1 - f0)
        return Pose(root, p1.rotations.copy())

    def needs_recovery(self, fit: FitResult) -> bool:
        """True when ``fit``'s residual jumped (re-initialise from the MGDB match)."""
        if len(self._res) < 2:
            return False
        return fit.rms_m > self.params.jump_factor * float(np.median(self._res))

    def update(self, frame: int, fit: FitResult | None) -> None:
        """Record the frame's final fit (``None``: failed frame, the track restarts)."""
        if fit is None:
            self._last.clear()
            self._res.clear()
            return
        self._last = (self._last + [(frame, fit.pose)])[-2:]
        self._res.append(fit.rms_m)
        while len(self._res) > self.params.history:
            self._res.popleft()
