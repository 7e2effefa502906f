"""A self-contained HTML page that plays an estimate in 3-D (three.js, inlined).

The page shows, per frame: the hull's surface voxels coloured by part label (when a
capture is given: carved again and labelled from the estimate's skeleton,
:mod:`volcap.export.hull`), the labelled skeleton voxels, the joints and the bones
between them, the matched model graph's id and edit cost (paper sections 2.3.2 and
3.2 colours); a frame slider, play/pause, drag to orbit, wheel to zoom. The URL
hash ``#frame=N`` opens capture frame ``N``. three.js (volcap/export/vendor/,
MIT) is inlined, so the page works from ``file://`` and offline.
"""

from __future__ import annotations

import base64
import functools
import html
import http.server
import json
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from volcap.export.hull import HullCarver
from volcap.export.skeleton import CANONICAL_PARENT, split_side
from volcap.io.atomic import atomic_write_text
from volcap.labels import JUNCTION_COLOR, LABEL_NAMES, label_color

__all__ = ["THREE_VERSION", "viewer_data", "viewer_html", "write_viewer", "serve", "frame_label_colours"]

#: three.js release inlined into the page (volcap/export/vendor/README.md).
THREE_VERSION = "0.170.0"
_HERE = Path(__file__).resolve().parent
BACKGROUND = "#1c1c24"


def _b64(array: np.ndarray) -> str:
    return base64.b64encode(np.ascontiguousarray(array).tobytes()).decode("ascii")


def _surface(ijk: np.ndarray) -> np.ndarray:
    """Mask of voxels with at least one empty 6-neighbour (the only ones a viewer sees)."""
    if len(ijk) == 0:
        return np.zeros(0, bool)
    lo = ijk.min(axis=0) - 1
    grid = np.zeros(tuple(ijk.max(axis=0) - lo + 2), bool)
    g = ijk - lo
    grid[tuple(g.T)] = True
    inner = np.ones(len(g), bool)
    for axis in range(3):
        for step in (-1, 1):
            nb = g.copy()
            nb[:, axis] += step
            inner &= grid[tuple(nb.T)]
    return ~inner


def _bones(names) -> list[list[str]]:
    """Pairs of estimated joints joined by a bone (nearest present canonical parent)."""
    present = set(names)
    out = []
    for name in names:
        base, side = (name[:-2], name[-2:]) if name[-2:] in ("_a", "_b") else split_side(name)
        while base in CANONICAL_PARENT:
            base = CANONICAL_PARENT[base]
            cand = base + side if base + side in present else base
            if cand in present:
                out.append([cand, name])
                break
    return out


def viewer_data(result: Mapping, *, capture=None, title: str = "", fps: float | None = None,
                progress=None) -> dict:
    """Everything the page draws, as a JSON-ready dict.

    Parameters
    ----------
    result : mapping
        A RESULT.json document (docs/formats.md).
    capture : volcap.io.capture.Capture, optional
        The captured frames: their hulls are carved with the result's settings and
        labelled from its skeleton. Without it the page shows skeletons and joints.
    title : str
        Page title.
    fps : float, optional
        Play rate (frames per second; default the capture's, else 10).
    progress : callable, optional
        Called as ``progress(done, total)`` per frame.

    Returns
    -------
    dict
        ``frames`` (per frame: ``frame``, ``model``, ``cost``, ``error``, ``joints``,
        ``branches`` (label index, points), ``hull`` (voxel indices and label
        indices, base64) or None), ``labels``, ``bones``, ``pitch``, ``center``,
        ``distance``, ``fps``, ``sides_known``, ``title``, ``background``.
    """
    labels = list(LABEL_NAMES)
    index = {name: k for k, name in enumerate(labels)}
    carver = HullCarver(capture, result.get("config") or {}) if capture is not None else None
    pitch = carver.pitch if carver else float((result.get("config") or {}).get("pitch") or 0.02)
    frames, names, used, pelvis = [], [], set(), []
    records = result.get("frames") or []
    for k, rec in enumerate(records):
        joints = {n: [float(v) for v in p] for n, p in (rec.get("joints") or {}).items()}
        names += [n for n in joints if n not in names]
        branches = []
        for br in rec.get("branches") or []:
            lab = index.get(str(br.get("label")), index["UNLABELED"])
            used.add(lab)
            branches.append({"label": lab, "points": np.round(np.asarray(
                br.get("points_m") or [], float).reshape(-1, 3), 4).tolist()})
        hull = None
        if carver is not None and not rec.get("error"):
            pts, _, labs = carver.points(int(rec["frame"]), rec)
            if len(pts):
                ijk = np.rint((pts - pts.min(axis=0)) / pitch).astype(np.int16)
                keep = _surface(ijk.astype(np.int64))
                lab_idx = np.array([index.get(x, index["UNLABELED"]) for x in labs], np.uint8)[keep]
                used.update(int(x) for x in np.unique(lab_idx))
                hull = {"n": int(keep.sum()), "origin": pts.min(axis=0).round(6).tolist(),
                        "ijk": _b64(ijk[keep]), "label": _b64(lab_idx)}
        if "pelvis" in joints:
            pelvis.append(joints["pelvis"])
        cost = rec.get("cost")
        frames.append({"frame": int(rec["frame"]), "model": rec.get("model"),
                       "cost": float(cost) if isinstance(cost, (int, float)) else None,
                       "error": rec.get("error"), "joints": joints, "branches": branches, "hull": hull})
        if progress is not None:
            progress(k + 1, len(records))
    center = np.median(pelvis, axis=0) if pelvis else np.array([0.0, 0.0, 0.9])
    if fps is None and capture is not None and capture.fps:
        fps = float(capture.fps)
    sides_known = not any(n.endswith(("_a", "_b")) for n in names)
    palette = [{"name": n, "color": list(label_color(n) if n != "UNLABELED" else JUNCTION_COLOR),
                "used": k in used} for k, n in enumerate(labels)]
    return {"title": title, "frames": frames, "labels": palette, "joint_names": names,
            "bones": _bones(names), "pitch": pitch, "center": [float(center[0]), float(center[1]), 0.9],
            "distance": 4.2, "fps": float(fps or 10.0), "sides_known": sides_known,
            "background": BACKGROUND}


def viewer_html(data: Mapping) -> str:
    """The page for :func:`viewer_data`'s ``data``: template, three.js and data inlined."""
    page = (_HERE / "viewer_page.html").read_text(encoding="utf-8")
    three = (_HERE / "vendor" / "three.module.min.js").read_text(encoding="utf-8")
    blob = json.dumps(data, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    return (page.replace("__TITLE__", html.escape(str(data.get("title") or "volcap")))
            .replace("__THREE__", three).replace("__DATA__", blob))


def write_viewer(result: Mapping, path, *, capture=None, title: str = "", progress=None) -> Path:
    """Write the viewer page of ``result`` to ``path`` (atomic write).

    Parameters
    ----------
    result : mapping
        A RESULT.json document.
    path : str or Path
    capture : volcap.io.capture.Capture, optional
        Shows the labelled hull (see :func:`viewer_data`).
    title : str
    progress : callable, optional

    Returns
    -------
    Path

    References
    ----------
    Paper sections 2.1 (hull), 2.3.2 (matched model, cost), 2.4 (joints), 3.2 (colours).
    """
    atomic_write_text(path, viewer_html(viewer_data(result, capture=capture, title=title,
                                                    progress=progress)))
    return Path(path)


def serve(path, port: int = 8000, *, host: str = "127.0.0.1", ready=print) -> None:
    """Serve the directory of ``path`` on ``host:port`` until interrupted (Ctrl-C).

    Parameters
    ----------
    path : str or Path
        The page (its directory is served).
    port : int
        0 picks a free port.
    host : str
        Localhost only by default; reach it over SSH with ``ssh -L PORT:localhost:PORT``.
    ready : callable
        Receives the page's URL once the server listens.
    """
    path = Path(path).resolve()
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(path.parent))
    with http.server.ThreadingHTTPServer((host, port), handler) as server:
        ready(f"http://{host}:{server.server_address[1]}/{path.name}")
        server.serve_forever()


def frame_label_colours(data: Mapping) -> Sequence[tuple]:
    """RGB colours of the labels the page uses (what a screenshot of it should show)."""
    return [tuple(lab["color"]) for lab in data["labels"] if lab["used"]]
