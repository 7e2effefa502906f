"""Figures (PNG, Pillow) and 3-D exports (PLY, open3d) of a hand-made RESULT frame."""

from __future__ import annotations

import networkx as nx
import numpy as np
import pytest
from PIL import Image

from volcap.labels import JUNCTION_COLOR, label_color
from volcap.plots import (BACKGROUND, JOINT_COLOR, figure_size, graph_figure, montage, project,
                          skeleton_figure, skeleton_preview)
from volcap.volume import Volume


def _frame():
    z = np.arange(0.90, 1.42, 0.02)
    body = [[0.0, 0.0, float(v)] for v in z]
    head = [[0.0, 0.0, float(v)] for v in np.arange(1.40, 1.62, 0.02)]
    arm = [[float(x), 0.0, 1.40 - 0.5 * float(x)] for x in np.arange(0.0, 0.5, 0.02)]
    leg = [[0.1 * (0.9 - float(v)), -0.05, float(v)] for v in np.arange(0.9, 0.0, -0.02)]
    return {"frame": 12, "model": "m07", "topology": "ARM+BODY+HEAD+LEG/c0", "cost": 0.25,
            "margin": 0.5,
            "branches": [
                {"id": 0, "label": "BODY", "volume": 0.5, "points_m": body,
                 "end_types": ["junction", "junction"]},
                {"id": 1, "label": "HEAD", "volume": 0.1, "points_m": head,
                 "end_types": ["junction", "end"]},
                {"id": 2, "label": "ARM_A", "volume": 0.1, "points_m": arm,
                 "end_types": ["junction", "end"]},
                {"id": 3, "label": "LEG_A", "volume": 0.3, "points_m": leg,
                 "end_types": ["junction", "end"]}],
            "edges": [[0, 1], [0, 2], [0, 3]],
            "joints": {"head_top": [0, 0, 1.7], "neck": [0, 0, 1.4], "pelvis": [0, 0, 0.9],
                       "hand_a": [0.5, 0, 1.15]}}


def _has_color(img: Image.Image, rgb, box=None, tol=0) -> int:
    a = np.asarray(img.crop(box) if box else img).astype(int)
    return int(np.all(np.abs(a - np.array(rgb)) <= tol, axis=-1).sum())


def test_project_orthographic_front_and_side():
    p = np.array([[1.0, 2.0, 3.0], [1.5, 2.0, 2.0]])
    front = project(p, (0, 2), np.array([1.0, 2.0, 3.0]), 100.0, (50.0, 60.0))
    np.testing.assert_allclose(front, [[50, 60], [100, 160]])  # +x right, +z up
    side = project(p, (1, 2), np.zeros(3), 10.0, (0.0, 0.0))
    np.testing.assert_allclose(side, [[20, -30], [20, -20]])


@pytest.mark.parametrize("panel_px", [200, 400])
def test_skeleton_figure_size_and_label_colours(tmp_path, panel_px):
    out = skeleton_figure(_frame(), out_png=tmp_path / "f.png", panel_px=panel_px)
    img = Image.open(out).convert("RGB")
    assert img.size == figure_size(panel_px) == (3 * panel_px, img.size[1])
    W, H = img.size
    front = (0, 46, panel_px, H)
    side = (panel_px, 46, 2 * panel_px, H)
    graph = (2 * panel_px, 46, W, H)
    for lab in ("BODY", "HEAD", "ARM_A", "LEG_A"):
        for box in (front, graph):
            assert _has_color(img, label_color(lab), box) > 0, (lab, box)
    # the arm goes along +x: visible in front, collapsed to a short line in the side view
    def x_extent(box):
        a = np.asarray(img.crop(box)).astype(int)
        xs = np.nonzero(np.all(a == label_color("ARM_A"), axis=-1))[1]
        return xs.max() - xs.min()

    assert x_extent(front) > 0.25 * panel_px and x_extent(side) < 10
    assert _has_color(img, JUNCTION_COLOR, front) > 0
    assert _has_color(img, JOINT_COLOR, front) > 0 and _has_color(img, JOINT_COLOR, side) > 0
    # dark background dominates
    assert _has_color(img, BACKGROUND) > 0.6 * W * H


def test_skeleton_figure_geometry_in_front_view(tmp_path):
    # The head is above the leg's lowest point and the arm's end lies to the right.
    img = np.asarray(Image.open(skeleton_figure(_frame(), out_png=tmp_path / "f.png",
                                                panel_px=300)).convert("RGB")).astype(int)
    front = img[46:, :300]

    def where(rgb):
        ys, xs = np.nonzero(np.all(front == rgb, axis=-1))
        return ys, xs

    hy, _ = where(label_color("HEAD"))
    ly, _ = where(label_color("LEG_A"))
    _, bx = where(label_color("BODY"))
    _, ax = where(label_color("ARM_A"))
    assert hy.max() < ly.min()  # image rows grow downwards: head above the leg
    assert ax.max() > bx.max() + 50


def test_model_graph_variants(tmp_path):
    g = nx.Graph()
    g.add_node("a", label="BODY_ARM", volume=0.6, length=0.3)
    g.add_node("b", label="HEAD", volume=0.1, length=0.2)
    g.add_edge("a", "b")
    W, H = figure_size(300)
    graph_box = (600, 46, W, H)
    img = Image.open(skeleton_figure(_frame(), model_graph=g, out_png=tmp_path / "g.png",
                                     panel_px=300)).convert("RGB")
    assert _has_color(img, label_color("BODY_ARM"), graph_box) > 100
    assert _has_color(img, label_color("LEG_A"), graph_box) == 0
    as_dict = {"nodes": [{"id": "a", "label": "HEAD", "volume": 0.5}], "edges": []}
    img = Image.open(skeleton_figure(_frame(), model_graph=as_dict, out_png=tmp_path / "d.png",
                                     panel_px=300)).convert("RGB")
    assert _has_color(img, label_color("HEAD"), graph_box) > 100
    with pytest.raises(ValueError, match="model_graph"):
        skeleton_figure(_frame(), model_graph=42, out_png=tmp_path / "x.png")


def test_volume_points_drawn_faintly_behind(tmp_path):
    f = _frame()
    plain = np.asarray(Image.open(skeleton_figure(f, out_png=tmp_path / "a.png")).convert("RGB"))
    pts = np.random.default_rng(0).uniform([-0.2, -0.2, 0], [0.6, 0.2, 1.7], (4000, 3))
    withv = np.asarray(Image.open(skeleton_figure(f, volume_points=pts,
                                                  out_png=tmp_path / "b.png")).convert("RGB"))
    from volcap.plots import VOLUME_COLOR
    assert (np.all(withv == VOLUME_COLOR, axis=-1).sum()
            > np.all(plain == VOLUME_COLOR, axis=-1).sum() + 500)


def test_failed_or_empty_frame_still_draws(tmp_path):
    out = skeleton_figure({"frame": 3, "error": "RuntimeError: empty hull"},
                          out_png=tmp_path / "e.png", panel_px=150)
    assert Image.open(out).size == figure_size(150)


def test_montage_grid(tmp_path):
    a = skeleton_figure(_frame(), out_png=tmp_path / "a.png", panel_px=150)
    b = skeleton_figure(_frame(), out_png=tmp_path / "b.png", panel_px=200)
    m = Image.open(montage([a, b, a], tmp_path / "m.png", cols=2))
    w, h = figure_size(200)
    assert m.size == (2 * w, 2 * h)
    with pytest.raises(ValueError, match="no images"):
        montage([], tmp_path / "n.png")
    bad = tmp_path / "bad.png"
    bad.write_text("not a png")
    with pytest.raises(ValueError, match="bad.png"):
        montage([bad], tmp_path / "n.png")


# --- PLY ----------------------------------------------------------------------------

def test_write_ply_volume_reads_back(tmp_path):
    import open3d as o3d
    from volcap.io.ply import write_ply_volume

    occ = np.zeros((5, 6, 7), bool)
    occ[1:4, 2:5, 3] = True
    occ[0, 0, 0] = True
    vol = Volume(occ, origin=(1.0, 2.0, 3.0), pitch=0.02)
    out = write_ply_volume(vol, tmp_path / "v.ply")
    pc = o3d.io.read_point_cloud(str(out))
    pts = np.asarray(pc.points)
    assert len(pts) == vol.n_voxels == 10
    np.testing.assert_allclose(np.sort(pts, axis=0), np.sort(vol.occupied_centers(), axis=0),
                               atol=1e-9)
    cols = np.zeros((10, 3), np.uint8)
    cols[:, 0] = 255
    pc = o3d.io.read_point_cloud(str(write_ply_volume(vol, tmp_path / "c.ply", colors=cols)))
    np.testing.assert_allclose(np.asarray(pc.colors), np.tile([1.0, 0, 0], (10, 1)))
    with pytest.raises(ValueError, match="colors"):
        write_ply_volume(vol, tmp_path / "bad.ply", colors=np.zeros((3, 3)))
    assert not (tmp_path / "bad.ply").exists()


def test_write_ply_skeleton_reads_back(tmp_path):
    import open3d as o3d
    from volcap.io.ply import write_ply_skeleton

    f = _frame()
    out = write_ply_skeleton(f, tmp_path / "s.ply")
    ls = o3d.io.read_line_set(str(out))
    n_pts = sum(len(b["points_m"]) for b in f["branches"])
    n_lines = sum(len(b["points_m"]) - 1 for b in f["branches"])
    assert len(ls.points) == n_pts and len(ls.lines) == n_lines
    cols = np.asarray(ls.colors)
    first_arm = len(f["branches"][0]["points_m"]) - 1 + len(f["branches"][1]["points_m"]) - 1
    np.testing.assert_allclose(cols[0], np.array(label_color("BODY")) / 255, atol=1e-6)
    np.testing.assert_allclose(cols[first_arm], np.array(label_color("ARM_A")) / 255, atol=1e-6)
    lines = np.asarray(ls.lines)
    # segments join consecutive points only: length one voxel step (2 cm * up to sqrt(1.25))
    seg = np.linalg.norm(np.asarray(ls.points)[lines[:, 0]] - np.asarray(ls.points)[lines[:, 1]],
                         axis=1)
    assert seg.max() < 0.03


def test_graph_figure_colours_nodes_by_label_and_draws_edges(tmp_path):
    g = nx.Graph()
    g.add_node(0, label="BODY", volume=0.6)
    g.add_node(1, label="HEAD", volume=0.1)
    g.add_edge(0, 1)
    out = graph_figure(g, tmp_path / "g.png", labels={1: "ARM_A"}, title="x", size=(320, 240))
    img = np.asarray(Image.open(out).convert("RGB"))
    assert img.shape == (240, 320, 3)
    colours = {tuple(c) for c in img.reshape(-1, 3)}
    assert tuple(label_color("BODY")) in colours and tuple(label_color("ARM_A")) in colours
    assert tuple(label_color("HEAD")) not in colours  # the override wins


def test_skeleton_preview_draws_both_views_and_refuses_an_empty_graph(tmp_path):
    g = nx.Graph()
    g.add_node(0, points_m=[[0, 0, 1.0], [0, 0, 1.6]], end_types=["junction", "end"])
    g.add_node(1, points_m=[[0, 0, 1.0], [0.3, 0.2, 0.9]], end_types=["junction", "end"])
    assert skeleton_preview(g, {0: "HEAD", 1: "ARM_A"}, tmp_path / "p.png", size=(200, 100))
    img = np.asarray(Image.open(tmp_path / "p.png").convert("RGB"))
    head = np.all(img == label_color("HEAD"), axis=-1)
    arm = np.all(img == label_color("ARM_A"), axis=-1)
    # the head is vertical: seen in the front view (left), a dot from the top (right)
    assert head[:, :100].sum() > 3 * max(head[:, 100:].sum(), 1)
    assert arm[:, :100].any() and arm[:, 100:].any()
    empty = nx.Graph()
    empty.add_node(0, points_m=[])
    assert not skeleton_preview(empty, {}, tmp_path / "e.png")
    assert not (tmp_path / "e.png").exists()
