"""Convert the MakeHuman base mesh, CMU rig and weights into ``synth/assets``.

Reads the unchanged MPFB2 files (CC0) in ``../shared/assets/makehuman`` and writes the
compact ``synth/assets/makehuman_body.npz`` that :func:`synth.body.load_body` loads at
run time, plus a copy of the licence. Reproducible: the same inputs give the same NPZ.

What is kept: the skin (OBJ group ``body``, vertices 0..13379, quads split into two
triangles), the 31 bones with their parents and rolls, rest heads/tails from the
``joint-*`` cube centroids (bone ``strategy: CUBE``) or vertex means (``MEAN``), the
skinning weights of the skin vertices (at most ``k`` bones per vertex, renormalised),
and a few landmark cubes (fingertips, toe tips) with their own weights.

Coordinates are converted from the OBJ frame (decimetres, +Y up) to the world frame
of ``volcap`` (metres, +Z up): ``0.1 * (x, -z, y)``; the rest skin is then shifted so
its soles are on z = 0 and it is centred at x = y = 0 (bounding-box centre in x, and
y of the pelvis cube).

Usage::

    python scripts/convert_makehuman.py [SRC_DIR] [OUT_DIR]
"""

from __future__ import annotations

import hashlib
import json
import shutil
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_SRC = ROOT.parent / "shared" / "assets" / "makehuman"
DEFAULT_OUT = ROOT / "synth" / "assets"
N_BODY = 13380
LANDMARK_CUBES = ("joint-l-finger-3-4", "joint-r-finger-3-4", "joint-l-toe-2-4", "joint-r-toe-2-4")


def parse_obj(path: Path):
    """Vertices (all, in file order) and faces of each group, 0-based vertex indices."""
    verts, groups, group = [], {}, None
    with open(path, encoding="utf-8") as fh:
        for line in fh:
            if line.startswith("v "):
                verts.append([float(t) for t in line.split()[1:4]])
            elif line.startswith("g "):
                group = line.split(None, 1)[1].strip()
            elif line.startswith("f "):
                groups.setdefault(group, []).append([int(t.split("/")[0]) - 1 for t in line.split()[1:]])
    return np.asarray(verts, dtype=np.float64), groups


def group_indices(ranges):
    return np.concatenate([np.arange(a, b + 1) for a, b in ranges])


def obj_to_world(p):
    p = np.asarray(p, dtype=np.float64)
    return 0.1 * np.stack([p[..., 0], -p[..., 2], p[..., 1]], axis=-1)


def main(src: Path = DEFAULT_SRC, out: Path = DEFAULT_OUT) -> int:
    verts_obj, groups = parse_obj(src / "base.obj")
    vgroups = json.loads((src / "basemesh_vertex_groups.json").read_text())
    rig = json.loads((src / "rig.cmu_mb.json").read_text())
    weights = json.loads((src / "weights.cmu_mb.json").read_text())["weights"]

    body_ranges = vgroups["body"]
    assert body_ranges == [[0, N_BODY - 1]], body_ranges
    quads = np.asarray(groups["body"], dtype=np.int64)
    assert quads.shape[1] == 4 and quads.max() < N_BODY
    # split each quad (a, b, c, d) along a-c; winding is kept
    faces = np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
    faces = faces.reshape(2, -1, 3).transpose(1, 0, 2).reshape(-1, 3)

    world = obj_to_world(verts_obj)
    body = world[:N_BODY]

    def point(spec):
        if spec["strategy"] == "CUBE":
            return world[group_indices(vgroups[spec["cube_name"]])].mean(axis=0)
        if spec["strategy"] == "MEAN":
            return world[np.asarray(spec["vertex_indices"])].mean(axis=0)
        raise ValueError(f"rig: unknown strategy {spec['strategy']!r}")

    # parent-before-child order, ties broken by name for reproducibility
    order, placed = [], set()
    while len(order) < len(rig):
        for name in sorted(rig):
            par = rig[name].get("parent") or None
            if name not in placed and (par is None or par in placed):
                order.append(name)
                placed.add(name)
    index = {n: i for i, n in enumerate(order)}
    parents = np.array([index[rig[n]["parent"]] if rig[n].get("parent") else -1 for n in order], np.int16)
    heads = np.array([point(rig[n]["head"]) for n in order])
    tails = np.array([point(rig[n]["tail"]) for n in order])
    rolls = np.array([rig[n]["roll"] for n in order])

    # the floor and the centre
    shift = np.array([-0.5 * (body[:, 0].min() + body[:, 0].max()),
                      -heads[index["Hips"]][1],
                      -body[:, 2].min()])
    body, heads, tails = body + shift, heads + shift, tails + shift

    dense = np.zeros((len(world), len(order)))
    for bone, pairs in weights.items():
        arr = np.asarray(pairs, dtype=np.float64)
        dense[arr[:, 0].astype(int), index[bone]] += arr[:, 1]

    def sparse(rows):
        k = int((rows > 0).sum(axis=1).max())
        idx = np.argsort(-rows, axis=1, kind="stable")[:, :k]
        val = np.take_along_axis(rows, idx, axis=1)
        idx = np.where(val > 0, idx, 0)
        val = val / val.sum(axis=1, keepdims=True)
        return idx.astype(np.int8), val.astype(np.float32)

    w_idx, w_val = sparse(dense[:N_BODY])
    lm_pos, lm_idx, lm_val = [], [], []
    for cube in LANDMARK_CUBES:
        vi = group_indices(vgroups[cube])
        lm_pos.append(world[vi].mean(axis=0) + shift)
        row = dense[vi].mean(axis=0, keepdims=True)
        i, v = sparse(row)
        pad = w_idx.shape[1] - i.shape[1]
        lm_idx.append(np.pad(i[0], (0, pad)))
        lm_val.append(np.pad(v[0], (0, pad)))

    out.mkdir(parents=True, exist_ok=True)
    src_hash = hashlib.sha256((src / "base.obj").read_bytes()).hexdigest()
    np.savez_compressed(
        out / "makehuman_body.npz",
        vertices=body.astype(np.float32), faces=faces.astype(np.int16 if N_BODY < 32767 else np.int32),
        bones=np.array(order), parents=parents,
        heads=heads.astype(np.float32), tails=tails.astype(np.float32), rolls=rolls.astype(np.float32),
        weight_indices=w_idx, weight_values=w_val,
        landmark_names=np.array(LANDMARK_CUBES), landmark_positions=np.array(lm_pos, np.float32),
        landmark_indices=np.array(lm_idx, np.int8), landmark_values=np.array(lm_val, np.float32),
        source_sha256=np.array(src_hash),
    )
    shutil.copyfile(src / "LICENSE.md", out / "LICENSE.md")
    print(f"wrote {out / 'makehuman_body.npz'}: {len(body)} vertices, {len(faces)} triangles, "
          f"{len(order)} bones, up to {w_idx.shape[1]} weights per vertex")
    return 0


if __name__ == "__main__":
    args = [Path(a) for a in sys.argv[1:]]
    sys.exit(main(*args))
