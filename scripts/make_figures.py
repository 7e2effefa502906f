"""Generate the figures of docs/ (``make docs-figures``); nothing in docs/figures is drawn by hand.

Run as ``python scripts/make_figures.py``:

* ``pipeline.png``: one camera's silhouette, the 2 cm visual hull, the thinned
  skeleton coloured by branch, and the labelled skeleton with joints and the
  matched model graph, for three library poses of different topology
  (paper Fig. 1-3 and 9-10).
* ``views.png``: the 8 ``studio8`` views of one pose (``synth preview``).
* ``mask_noise.png``: one camera's mask of a standing pose at ``synth render
  --mask-noise`` levels 0, 1 and 2, whole and around the feet; pixels the noise adds
  in green, pixels it removes in red (docs/synth-rendering.md).
"""

from __future__ import annotations

import sys
from pathlib import Path

# Run as a script (python scripts/make_figures.py), not installed: the repository root
# goes first on sys.path so that volcap and synth import from this checkout.
REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))

import numpy as np
from PIL import Image, ImageDraw

OUT = REPO_ROOT / "docs" / "figures"
POSES = ("t_pose", "hands_clasped", "legs_together")
PANEL = 300


def _points_panel(points: np.ndarray, colors, size=PANEL, title="") -> Image.Image:
    from volcap.plots import BACKGROUND
    img = Image.new("RGB", (size, size), BACKGROUND)
    d = ImageDraw.Draw(img)
    if len(points):
        lo, hi = points.min(0), points.max(0)
        scale = 0.9 * size / max(hi[0] - lo[0], hi[2] - lo[2], 1e-6)
        cx, cz = (lo[0] + hi[0]) / 2, (lo[2] + hi[2]) / 2
        order = np.argsort(points[:, 1])[::-1]  # far first (front view looks along +y)
        for i in order:
            u = size / 2 + (points[i, 0] - cx) * scale
            v = size / 2 - (points[i, 2] - cz) * scale
            r = max(1, int(scale * 0.01))
            d.ellipse([u - r, v - r, u + r, v + r], fill=tuple(colors[i]))
    d.text((6, 4), title, fill=(230, 230, 230))
    return img


def pipeline_figure(out: Path) -> Path:
    from synth.body import load_body
    from synth.poses import load_library
    from synth.render import Renderer
    from synth.skinning import pose_body
    from volcap.hull.cameras import studio8
    from volcap.defaults import default_mgdb
    from volcap.mgdb.database import load_database
    from volcap.pipeline import Pipeline, PipelineConfig
    from volcap.plots import skeleton_figure

    rig, body, lib = studio8(), load_body(), load_library()
    db = load_database(default_mgdb())
    pipe = Pipeline(rig, db, PipelineConfig(joint_mode="polyline"))  # the paper's joints
    rows = []
    with Renderer(rig) as r:
        for name in POSES:
            posed = pose_body(body, lib[name].rotations)
            masks = r.masks(posed.vertices, posed.faces)
            fr = pipe.run(masks, frame=POSES.index(name))
            rec, res = fr.to_record(), fr.skeleton
            mask = Image.fromarray((masks[0] * 255).astype(np.uint8)).convert("RGB")
            mask.thumbnail((PANEL, PANEL))
            m = Image.new("RGB", (PANEL, PANEL), (0, 0, 0))
            m.paste(mask, ((PANEL - mask.width) // 2, (PANEL - mask.height) // 2))
            ImageDraw.Draw(m).text((6, 4), f"{name}: silhouette cam0", fill=(255, 80, 80))
            vox = res.volume.occupied_centers()
            hull = _points_panel(vox, np.full((len(vox), 3), 170), title="2 cm visual hull")
            rng = np.random.default_rng(0)
            pts, cols = [], []
            for _, dd in res.graph.nodes(data=True):
                p = np.asarray(dd["points_m"])
                pts.append(p)
                cols.append(np.repeat(rng.integers(80, 256, (1, 3)), len(p), axis=0))
            skel = _points_panel(np.vstack(pts), np.vstack(cols), title="skeleton branches")
            tmp = out.parent / f".{name}_labelled.png"
            skeleton_figure(rec, volume_points=vox, model_graph=db.graphs[rec["model"]].graph,
                            out_png=tmp, panel_px=PANEL)
            lab = Image.open(tmp).convert("RGB")
            tmp.unlink()
            row = Image.new("RGB", (3 * PANEL + lab.width, max(PANEL, lab.height)), (20, 20, 24))
            for i, im in enumerate((m, hull, skel)):
                row.paste(im, (i * PANEL, 0))
            row.paste(lab, (3 * PANEL, 0))
            rows.append(row)
    fig = Image.new("RGB", (rows[0].width, sum(r.height for r in rows)), (20, 20, 24))
    y = 0
    for row in rows:
        fig.paste(row, (0, y))
        y += row.height
    fig.save(out)
    return out


def views_figure(out: Path) -> Path:
    from synth.cli import main as synth
    synth(["preview", "hands_on_hips", "--out", str(out)])
    return out


def mask_noise_figure(out: Path, pose="a_pose", camera=0, levels=(0.0, 1.0, 2.0)) -> Path:
    from synth.body import load_body
    from synth.mask_noise import add_mask_noise, noise_for_level
    from synth.poses import load_library
    from synth.render import Renderer
    from synth.skinning import pose_body
    from volcap.hull.cameras import studio8

    rig = studio8()
    posed = pose_body(load_body(), load_library()[pose].rotations)
    with Renderer(rig) as r:
        clean = r.masks(posed.vertices, posed.faces)
    rows, cols = np.nonzero(clean[camera])
    r0, r1, c0, c1 = rows.min() - 12, rows.max() + 12, cols.min() - 12, cols.max() + 12
    feet = (r1 - 70, r1, (c0 + c1) // 2 - 60, (c0 + c1) // 2 + 60)
    whole_h, zoom = 420, 3
    tiles = []
    for level in levels:
        m = add_mask_noise(clean, rig, noise_for_level(level), seed=0, frame=0,
                           skin_vertices=posed.vertices)[camera]
        c = clean[camera]
        rgb = np.zeros(c.shape + (3,), np.uint8)
        rgb[m & c] = (235, 235, 235)
        rgb[m & ~c] = (60, 220, 60)
        rgb[~m & c] = (230, 50, 50)
        whole = Image.fromarray(rgb[r0:r1, c0:c1])
        whole = whole.resize((int(whole.width * whole_h / whole.height), whole_h), Image.NEAREST)
        crop = Image.fromarray(rgb[feet[0]:feet[1], feet[2]:feet[3]])
        crop = crop.resize((crop.width * zoom, crop.height * zoom), Image.NEAREST)
        w = max(whole.width, crop.width)
        tile = Image.new("RGB", (w, 24 + whole_h + 8 + crop.height), (20, 20, 28))
        ImageDraw.Draw(tile).text((6, 6), f"level {level:g}" + (" (clean)" if level == 0 else ""),
                                  fill=(255, 255, 255))
        tile.paste(whole, ((w - whole.width) // 2, 24))
        tile.paste(crop, ((w - crop.width) // 2, 24 + whole_h + 8))
        tiles.append(tile)
    fig = Image.new("RGB", (sum(t.width for t in tiles) + 8 * (len(tiles) + 1),
                            max(t.height for t in tiles) + 16), (20, 20, 28))
    x = 8
    for t in tiles:
        fig.paste(t, (x, 8))
        x += t.width + 8
    fig.save(out)
    return out


def main() -> int:
    OUT.mkdir(parents=True, exist_ok=True)
    for p in (pipeline_figure(OUT / "pipeline.png"), views_figure(OUT / "views.png"),
              mask_noise_figure(OUT / "mask_noise.png")):
        print(f"wrote {p}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
