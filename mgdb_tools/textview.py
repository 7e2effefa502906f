"""Skeleton graphs as text: a branch table and a coloured 2-D projection.

Used by ``mgdb show`` and the review app, so that graphs can be judged over SSH
without a display. Colours are those of section 3.2 (:mod:`volcap.labels`); PNG
drawings of the same graphs are :mod:`volcap.plots`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import networkx as nx
import numpy as np
from rich.text import Text

from volcap.labels import label_color

__all__ = ["graph_text", "projection_text", "label_style", "wrap_list"]


def label_style(label: str) -> str:
    """Rich style string drawing text in the label's display colour."""
    r, g, b = label_color(label)
    return f"rgb({r},{g},{b})"


def wrap_list(items: Sequence[str], width: int, sep: str = ",") -> list[str]:
    """Join ``items`` with ``sep`` into lines of at most ``width`` cells, breaking only between items.

    Every line but the last ends with ``sep``, so a reader sees the list goes on.
    An item longer than ``width`` gets a line of its own (wider than ``width``):
    it is never cut.

    >>> wrap_list(["1", "2", "3", "14"], 4)
    ['1,2,', '3,14']
    >>> wrap_list(["1", "2", "3", "14"], 3)
    ['1,', '2,', '3,', '14']
    """
    lines: list[str] = []
    line = ""
    for i, item in enumerate(items):
        piece = item + (sep if i < len(items) - 1 else "")
        if line and len(line) + len(piece) > width:
            lines.append(line)
            line = ""
        line += piece
    if line:
        lines.append(line)
    return lines


def graph_text(graph: nx.Graph, labels: Mapping | None = None) -> str:
    """Table of branches: id, label, length, volume, degree and adjacency.

    Parameters
    ----------
    graph : networkx.Graph
        Nodes carry ``length`` and ``volume`` (normalised) and optionally ``label``.
    labels : mapping node -> str, optional
        Overrides the nodes' ``label`` attributes.
    """
    rows = ["node  label              length  volume  deg  adjacent"]
    for n, d in graph.nodes(data=True):
        lab = (labels or {}).get(n, d.get("label", "UNLABELED"))
        adj = ",".join(str(m) for m in sorted(graph.neighbors(n), key=str))
        rows.append(f"{str(n):<5} {lab:<18} {d['length']:6.3f}  {d['volume']:6.3f}"
                    f"  {graph.degree(n):>3}  {adj}")
    return "\n".join(rows)


def _rasterise(points: np.ndarray, lo, scale, width, height):
    """Cells (col, row) covered by the polyline through ``points`` (u, v)."""
    if len(points) == 0:
        return []
    dense = [points[:1]]
    for a, b in zip(points[:-1], points[1:]):
        steps = max(2, int(np.ceil(np.abs((b - a) * scale).max() * 2)) + 1)
        dense.append(np.linspace(a, b, steps))
    pts = np.concatenate(dense)
    col = np.clip(np.round((pts[:, 0] - lo[0]) * scale[0]).astype(int), 0, width - 1)
    row = np.clip(height - 1 - np.round((pts[:, 1] - lo[1]) * scale[1]).astype(int), 0, height - 1)
    return list(dict.fromkeys(zip(col.tolist(), row.tolist())))


def projection_text(branches: Sequence[tuple], labels: Mapping, width: int = 36,
                    height: int = 12, selected=None):
    """A coloured character-cell drawing of a skeleton projected to 2-D.

    Parameters
    ----------
    branches : sequence of (node id, (n, 2) array-like of metres)
        Ordered points of each branch in the projection plane (e.g. x-z front view).
    labels : mapping node -> str
        Current label of each branch; it picks the colour (section 3.2).
    width, height : int
        Size in character cells. Cells are about twice as tall as wide, so the
        horizontal scale is doubled to keep the aspect ratio.
    selected : node id, optional
        Drawn highlighted (reverse video) so the reviewer sees which branch a
        relabel will change.

    Returns
    -------
    rich.text.Text
    """

    arrays = [(n, np.asarray(p, dtype=float).reshape(-1, 2)) for n, p in branches]
    allp = [p for _, p in arrays if len(p)]
    grid: list[list[tuple[str, str]]] = [[(" ", "")] * width for _ in range(height)]
    if allp:
        stack = np.concatenate(allp)
        lo, hi = stack.min(0), stack.max(0)
        span = np.maximum(hi - lo, 1e-6)
        s = min((width - 1) / (2 * span[0]), (height - 1) / span[1])
        scale = np.array([2 * s, s])
        # centre the drawing in the box
        used = span * scale
        lo = lo - np.array([(width - 1 - used[0]) / scale[0] / 2, (height - 1 - used[1]) / scale[1] / 2])
        order = sorted(arrays, key=lambda np_: np_[0] == selected)  # selected drawn last (on top)
        for n, p in order:
            style = label_style(labels.get(n, "UNLABELED"))
            ch = "█" if n == selected else "•"
            if n == selected:
                style += " bold"
            for c, r in _rasterise(p, lo, scale, width, height):
                grid[r][c] = (ch, style)
    text = Text()
    for r, row in enumerate(grid):
        for ch, style in row:
            text.append(ch, style or None)
        if r < height - 1:
            text.append("\n")
    return text
