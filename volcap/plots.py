"""Result figures as PNG, drawn off-screen with Pillow (paper Fig. 9 and 10).

:func:`skeleton_figure` draws one RESULT.json frame: the labelled skeleton in two
orthographic views (front x-z, side y-z) in the colours of section 3.2, junctions
white, the fitted joints and their polylines (section 2.4), the volume faintly behind,
and the matched model graph as a node-link drawing. :func:`graph_figure` draws a
graph alone (``mgdb show --png``) and :func:`skeleton_preview` a small two-view
thumbnail of a skeleton graph (review queue items), in the same colours and style.
:func:`montage` tiles figures.

No display, no OpenGL: Pillow only, so figures can be drawn anywhere (CI, workers).
"""

from __future__ import annotations

import io
import math
from collections.abc import Mapping, Sequence
from pathlib import Path

import networkx as nx
import numpy as np
from PIL import Image, ImageDraw, ImageFont

from volcap.io.atomic import atomic_write_bytes
from volcap.labels import JUNCTION_COLOR, label_color

__all__ = ["BACKGROUND", "JOINT_COLOR", "JOINT_CHAINS", "figure_size", "skeleton_figure",
           "graph_figure", "skeleton_preview", "montage", "project"]

#: Dark background so that white junctions and unlabelled branches show.
BACKGROUND = (18, 18, 26)
VOLUME_COLOR = (62, 62, 78)
JOINT_COLOR = (255, 214, 0)
TEXT_COLOR = (230, 230, 230)
EDGE_COLOR = (140, 140, 150)
TITLE_PX = 46
CAPTION_PX = 20
PANEL_ASPECT = 1.3  # panel height / width: a standing body is taller than wide

#: Kinematic chains joined by the joint polyline (section 2.4), in order.
JOINT_CHAINS: tuple[tuple[str, ...], ...] = (
    ("head_top", "neck", "chest", "pelvis"),
    *(("chest", f"shoulder_{s}", f"elbow_{s}", f"hand_{s}") for s in "ablr"),
    *(("pelvis", f"hip_{s}", f"knee_{s}", f"foot_{s}") for s in "ablr"),
)


def _font(size: int):
    try:
        return ImageFont.load_default(size)
    except TypeError:  # Pillow < 10.1: fixed-size bitmap font
        return ImageFont.load_default()


def figure_size(panel_px: int = 400) -> tuple[int, int]:
    """Pixel size ``(width, height)`` of a :func:`skeleton_figure` with this panel width."""
    return 3 * panel_px, TITLE_PX + int(round(PANEL_ASPECT * panel_px))


def project(points_m: np.ndarray, axes: tuple[int, int], center: np.ndarray, scale: float,
            origin_px: tuple[float, float]) -> np.ndarray:
    """Orthographic projection onto world axes ``(horizontal, vertical)`` -> pixels.

    Parameters
    ----------
    points_m : (n, 3) metres
    axes : (int, int)
        World axes shown horizontally (to the right) and vertically (up).
    center : (3,) metres
        World point drawn at ``origin_px``.
    scale : float
        Pixels per metre.
    origin_px : (float, float)

    Returns
    -------
    (n, 2) float pixels (image rows grow downwards, so the vertical axis is flipped).
    """
    p = np.asarray(points_m, float).reshape(-1, 3)
    h, v = axes
    u = origin_px[0] + (p[:, h] - center[h]) * scale
    w = origin_px[1] - (p[:, v] - center[v]) * scale
    return np.column_stack([u, w])


def _branches(frame_result: Mapping) -> list[tuple[str, np.ndarray, list]]:
    out = []
    for b in frame_result.get("branches") or []:
        pts = np.asarray(b.get("points_m") or [], float).reshape(-1, 3)
        out.append((str(b.get("label", "UNLABELED")), pts, list(b.get("end_types") or [])))
    return out


def _junctions(branches) -> np.ndarray:
    """Points shared by two or more branches, plus branch ends typed as junctions."""
    seen: dict[tuple, int] = {}
    extra = []
    for _, pts, ends in branches:
        for key in {tuple(np.round(p, 4)) for p in pts}:
            seen[key] = seen.get(key, 0) + 1
        for end, idx in zip(ends, (0, -1)):
            if len(pts) and "junc" in str(end).lower():
                extra.append(pts[idx])
    shared = [np.array(k) for k, c in seen.items() if c >= 2]
    allj = shared + extra
    return np.array(allj, float).reshape(-1, 3)


def _dot(draw, xy, r, fill, outline=None):
    x, y = xy
    draw.ellipse((x - r, y - r, x + r, y + r), fill=fill, outline=outline)


def _draw_view(img, box, axes, caption, branches, junctions, joints, volume_points,
               center, scale):
    x0, y0, x1, y1 = box
    draw = ImageDraw.Draw(img)
    org = ((x0 + x1) / 2, (y0 + CAPTION_PX + y1) / 2)
    if volume_points is not None and len(volume_points):
        for u, w in project(volume_points, axes, center, scale, org):
            draw.point((u, w), fill=VOLUME_COLOR)
    # The painter's order matters in a projection: draw the branches nearest the viewer
    # last (front view looks along +y, side view along -x).
    depth_axis = 3 - sum(axes)
    sign = 1.0 if depth_axis == 1 else -1.0
    order = sorted(range(len(branches)),
                   key=lambda i: -sign * float(branches[i][1][:, depth_axis].mean())
                   if len(branches[i][1]) else 0.0)
    for i in order:
        lab, pts, _ = branches[i]
        if not len(pts):
            continue
        col = label_color(lab)
        px = project(pts, axes, center, scale, org)
        if len(px) > 1:
            draw.line([tuple(p) for p in px], fill=col, width=2)
        for p in px:
            _dot(draw, p, 2, col)
    for p in project(junctions, axes, center, scale, org) if len(junctions) else ():
        _dot(draw, p, 3.5, JUNCTION_COLOR)
    if joints:
        for chain in JOINT_CHAINS:
            present = [joints[n] for n in chain if n in joints]
            if len(present) > 1 and sum(n in joints for n in chain[1:]) > 0:
                px = project(np.array(present), axes, center, scale, org)
                draw.line([tuple(p) for p in px], fill=JOINT_COLOR, width=1)
        names = list(joints)
        for p in project(np.array([joints[n] for n in names]), axes, center, scale, org):
            _dot(draw, p, 4, JOINT_COLOR, outline=(0, 0, 0))
    draw.text((x0 + 6, y0 + 3), caption, fill=TEXT_COLOR, font=_font(13))


def _graph_nodes_edges(model_graph, frame_result):
    """(nodes {id: (label, volume)}, edges, caption) from a model graph or the frame."""
    if model_graph is None:
        nodes = {b.get("id", i): (str(b.get("label", "UNLABELED")), float(b.get("volume", 0.0)))
                 for i, b in enumerate(frame_result.get("branches") or [])}
        edges = [tuple(e) for e in frame_result.get("edges") or []]
        return nodes, edges, "input graph, predicted labels"

    g = model_graph
    if not isinstance(g, (nx.Graph, Mapping)) and isinstance(getattr(g, "graph", None), nx.Graph):
        g = g.graph  # a volcap.mgdb.database.ModelGraph record
    if isinstance(g, nx.Graph):
        nodes = {n: (str(d.get("label", "UNLABELED")), float(d.get("volume", 0.0)))
                 for n, d in g.nodes(data=True)}
        return nodes, list(g.edges()), "matched model graph"
    if isinstance(g, Mapping) and "nodes" in g:
        nodes = {n["id"]: (str(n.get("label", "UNLABELED")), float(n.get("volume", 0.0)))
                 for n in g["nodes"]}
        return nodes, [tuple(e) for e in g.get("edges") or []], "matched model graph"
    raise ValueError(f"model_graph: expected a networkx graph or a mapping with 'nodes', "
                     f"got {type(model_graph).__name__}")


def _layout(nodes, edges) -> dict:
    g = nx.Graph()
    g.add_nodes_from(nodes)
    g.add_edges_from((u, v) for u, v in edges if u in nodes and v in nodes)
    if len(g) == 0:
        return {}
    if len(g) == 1:
        return {n: np.zeros(2) for n in g}
    try:
        pos = nx.kamada_kawai_layout(g)
    except Exception:  # disconnected or degenerate: a seeded spring layout is fine
        pos = nx.spring_layout(g, seed=0)
    return {n: np.asarray(p, float) for n, p in pos.items()}


def _draw_graph(img, box, model_graph, frame_result):
    x0, y0, x1, y1 = box
    draw = ImageDraw.Draw(img)
    nodes, edges, caption = _graph_nodes_edges(model_graph, frame_result)
    pos = _layout(nodes, edges)
    font = _font(12)
    if pos:
        xy = np.array(list(pos.values()))
        lo, hi = xy.min(0), xy.max(0)
        span = np.maximum(hi - lo, 1e-9)
        pad = 50
        w, h = (x1 - x0) - 2 * pad, (y1 - y0) - CAPTION_PX - 2 * pad
        s = min(w / span[0], h / span[1]) if len(pos) > 1 else 0.0
        mid = (lo + hi) / 2
        c = np.array([(x0 + x1) / 2, (y0 + CAPTION_PX + y1) / 2])
        pix = {n: c + (p - mid) * s * np.array([1, -1]) for n, p in pos.items()}
        for u, v in edges:
            if u in pix and v in pix:
                draw.line([tuple(pix[u]), tuple(pix[v])], fill=EDGE_COLOR, width=2)
        for n, (lab, vol) in nodes.items():
            r = 6 + 28 * math.sqrt(max(vol, 0.0))  # area ~ volume
            _dot(draw, pix[n], r, label_color(lab), outline=(255, 255, 255))
            text = f"{n}: {lab}"
            tw = draw.textlength(text, font=font)
            draw.text((pix[n][0] - tw / 2, pix[n][1] + r + 2), text, fill=TEXT_COLOR, font=font)
    draw.text((x0 + 6, y0 + 3), caption, fill=TEXT_COLOR, font=_font(13))


def _fmt(x, spec=".3f"):
    return format(x, spec) if isinstance(x, (int, float)) else "-"


def skeleton_figure(frame_result: Mapping, *, volume_points: Sequence | None = None,
                    model_graph=None, out_png: str | Path, panel_px: int = 400) -> Path:
    """Draw one estimated frame like the paper's Fig. 9 and 10.

    Parameters
    ----------
    frame_result : mapping
        A RESULT.json frame record: ``branches`` (``label``, ``points_m``, ``end_types``),
        ``edges``, ``joints``, ``frame``, ``model``, ``topology``, ``cost``, ``margin``.
    volume_points : (n, 3) metres, optional
        Voxel centres drawn faintly behind the skeleton.
    model_graph : networkx.Graph, volcap.mgdb.database.ModelGraph or mapping, optional
        The matched model graph (nodes with ``label`` and ``volume``); default: the
        frame's own branch graph with its predicted labels.
    out_png : path
        Written atomically.
    panel_px : int
        Width of each of the three panels; see :func:`figure_size`.

    Returns
    -------
    Path of the PNG.

    References
    ----------
    Paper section 3.2 (colours) and Fig. 9, 10.
    """
    if panel_px < 100:
        raise ValueError(f"panel_px must be >= 100, got {panel_px}")
    W, H = figure_size(panel_px)
    img = Image.new("RGB", (W, H), BACKGROUND)
    branches = _branches(frame_result)
    joints = {k: np.asarray(v, float) for k, v in (frame_result.get("joints") or {}).items()}
    vol = None if volume_points is None else np.asarray(volume_points, float).reshape(-1, 3)
    clouds = [p for _, p, _ in branches if len(p)] + [np.array(list(joints.values()))
                                                      .reshape(-1, 3)]
    if vol is not None:
        clouds.append(vol)
    allp = np.concatenate(clouds) if clouds else np.zeros((0, 3))
    panel_h = H - TITLE_PX
    if len(allp):
        lo, hi = allp.min(0), allp.max(0)
        center = (lo + hi) / 2
        span_h = max(hi[0] - lo[0], hi[1] - lo[1], 1e-3)
        span_v = max(hi[2] - lo[2], 1e-3)
        # One scale for both views, so lengths compare across them.
        scale = 0.88 * min(panel_px / span_h, (panel_h - CAPTION_PX) / span_v)
    else:
        center, scale = np.zeros(3), 1.0
    junctions = _junctions(branches)
    for i, (axes, cap) in enumerate((((0, 2), "front (x-z)"), ((1, 2), "side (y-z)"))):
        box = (i * panel_px, TITLE_PX, (i + 1) * panel_px, H)
        _draw_view(img, box, axes, cap, branches, junctions, joints, vol, center, scale)
    _draw_graph(img, (2 * panel_px, TITLE_PX, W, H), model_graph, frame_result)
    draw = ImageDraw.Draw(img)
    for i in (1, 2):
        draw.line([(i * panel_px, TITLE_PX), (i * panel_px, H)], fill=(60, 60, 70), width=1)
    fr = frame_result
    line1 = (f"frame {fr.get('frame', '-')}   model {fr.get('model', '-')}   "
             f"topology {fr.get('topology', '-')}")
    line2 = (f"cost {_fmt(fr.get('cost'))}   margin {_fmt(fr.get('margin'))}   "
             f"branches {len(branches)}   joints {len(joints)}")
    if fr.get("error"):
        line2 = f"error: {fr['error']}"
    draw.text((8, 4), line1, fill=TEXT_COLOR, font=_font(16))
    draw.text((8, 25), line2, fill=TEXT_COLOR, font=_font(14))
    return _save(img, out_png)


def graph_figure(graph: nx.Graph, out_png: str | Path, *, labels: Mapping | None = None,
                 title: str = "", size: tuple[int, int] = (640, 480)) -> Path:
    """Node-link drawing of a skeleton or model graph, coloured by label (section 3.2).

    Parameters
    ----------
    graph : networkx.Graph
        Nodes with ``label`` (unless given in ``labels``) and normalised ``volume``
        (disc area ~ volume).
    out_png : path
        Written atomically.
    labels : mapping node -> label, optional
        Overrides the nodes' ``label`` attributes.
    title : str
        Drawn top left.
    size : (width, height)
        Pixels.

    Returns
    -------
    Path of the PNG.
    """
    w, h = size
    g = nx.Graph()
    for n, d in graph.nodes(data=True):
        g.add_node(n, label=(labels or {}).get(n, d.get("label", "UNLABELED")),
                   volume=float(d.get("volume", 0.0)))
    g.add_edges_from(graph.edges())
    img = Image.new("RGB", (w, h), BACKGROUND)
    top = TITLE_PX if title else 0
    _draw_graph(img, (0, top, w, h), g, {})
    if title:
        ImageDraw.Draw(img).text((8, 8), title, fill=TEXT_COLOR, font=_font(16))
    return _save(img, out_png)


def skeleton_preview(graph: nx.Graph, labels: Mapping, out_png: str | Path, *,
                     size: tuple[int, int] = (360, 200)) -> bool:
    """Small preview of a skeleton graph: front (x-z) and top (x-y) views side by side.

    Branch polylines come from the nodes' ``points_m`` ((n, 3) metres), coloured by
    ``labels`` (section 3.2) and drawn like :func:`skeleton_figure`'s views.

    Returns
    -------
    bool
        False (and nothing written) if no node has points.
    """
    branches = [(str(labels.get(n, "UNLABELED")), np.asarray(d["points_m"], float).reshape(-1, 3),
                 list(d.get("end_types") or []))
                for n, d in sorted(graph.nodes(data=True))
                if d.get("points_m") is not None and len(d["points_m"])]
    if not branches:
        return False
    w, h = size
    panel = w // 2
    allp = np.concatenate([p for _, p, _ in branches])
    lo, hi = allp.min(0), allp.max(0)
    center = (lo + hi) / 2
    span_h = max(hi[0] - lo[0], 1e-3)
    span_v = max(hi[2] - lo[2], hi[1] - lo[1], 1e-3)
    scale = 0.88 * min(panel / span_h, (h - CAPTION_PX) / span_v)
    img = Image.new("RGB", (w, h), BACKGROUND)
    junctions = _junctions(branches)
    for i, (axes, cap) in enumerate((((0, 2), "front (x-z)"), ((0, 1), "top (x-y)"))):
        _draw_view(img, (i * panel, 0, (i + 1) * panel, h), axes, cap, branches, junctions,
                   {}, None, center, scale)
    ImageDraw.Draw(img).line([(panel, 0), (panel, h)], fill=(60, 60, 70), width=1)
    _save(img, out_png)
    return True


def _save(img: Image.Image, out_png) -> Path:
    buf = io.BytesIO()
    img.save(buf, format="PNG")
    atomic_write_bytes(out_png, buf.getvalue())
    return Path(out_png)


def montage(pngs: Sequence[str | Path], out_png: str | Path, cols: int = 3) -> Path:
    """Tile PNG figures into a grid (row-major), each cell as large as the largest image.

    Parameters
    ----------
    pngs : sequence of paths
    out_png : path
        Written atomically.
    cols : int
        Images per row.

    Returns
    -------
    Path of the montage.
    """
    if not pngs:
        raise ValueError("montage: no images given")
    if cols < 1:
        raise ValueError(f"montage: cols must be >= 1, got {cols}")
    images = []
    for p in pngs:
        try:
            with Image.open(p) as im:
                images.append(im.convert("RGB"))
        except (OSError, ValueError) as exc:
            raise ValueError(f"{p}: not a readable image ({exc})") from None
    cw = max(im.width for im in images)
    ch = max(im.height for im in images)
    cols = min(cols, len(images))
    rows = math.ceil(len(images) / cols)
    out = Image.new("RGB", (cols * cw, rows * ch), BACKGROUND)
    for k, im in enumerate(images):
        out.paste(im, ((k % cols) * cw, (k // cols) * ch))
    return _save(out, out_png)
