"""C3D and GLB exports read back: labels, rate, units, invalid points; glTF nodes,
animation samples and a joint's position composed from the node transforms."""

from __future__ import annotations

import warnings

import c3d
import numpy as np
import pygltflib
import trimesh
from scipy.spatial.transform import Rotation

from tests.export.truth import rigid_copy
from volcap.export.c3d import write_c3d
from volcap.export.gltf import write_glb
from volcap.export.ik import solve_skeleton
from volcap.export.motion import motion_from_positions


def _read_c3d(path):
    with open(path, "rb") as handle, warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        reader = c3d.Reader(handle)
        frames = [points.copy() for _, points, _ in reader.read_frames()]
        labels = [s.strip() for s in reader.point_labels]
        units = reader.get("POINT").get("UNITS").string_value.strip()
        return reader.point_rate, labels, units, frames


def test_c3d_points_labels_rate_units(gt_joints, tmp_path):
    est = list(gt_joints)
    est[3] = {k: v for k, v in est[3].items() if k != "hand_r"}
    m = motion_from_positions(est, fps=24.0)
    write_c3d(m, tmp_path / "j.c3d")
    rate, labels, units, frames = _read_c3d(tmp_path / "j.c3d")
    assert rate == 24.0 and units == "mm" and len(frames) == 6
    assert sorted(labels) == sorted(gt_joints[0])
    for r, pts in enumerate(frames):
        for k, name in enumerate(labels):
            if r == 3 and name == "hand_r":
                assert pts[k, 3] < 0   # invalid point: residual -1
                continue
            assert pts[k, 3] >= 0
            assert np.allclose(pts[k, :3], est[r][name] * 1000.0, atol=0.01)   # float32 mm


def _node_world(gltf, sample: int):
    """World position of every node at one animation sample (own TRS composition)."""
    blob = gltf.binary_blob()

    def read(acc_index, width):
        acc = gltf.accessors[acc_index]
        view = gltf.bufferViews[acc.bufferView]
        data = np.frombuffer(blob, np.float32, count=acc.count * width,
                             offset=view.byteOffset + (acc.byteOffset or 0))
        return data.reshape(acc.count, width)

    anim = gltf.animations[0]
    rot = {n: np.array(node.rotation or [0, 0, 0, 1.0]) for n, node in enumerate(gltf.nodes)}
    tra = {n: np.array(node.translation or [0, 0, 0.0]) for n, node in enumerate(gltf.nodes)}
    for ch in anim.channels:
        sampler = anim.samplers[ch.sampler]
        if ch.target.path == "rotation":
            rot[ch.target.node] = read(sampler.output, 4)[sample]
        elif ch.target.path == "translation":
            tra[ch.target.node] = read(sampler.output, 3)[sample]
    world = {}

    def visit(n, parent_r, parent_t):
        t = parent_t + parent_r @ tra[n]
        r = parent_r @ Rotation.from_quat(rot[n]).as_matrix()
        world[gltf.nodes[n].name] = t
        for c in gltf.nodes[n].children or []:
            visit(c, r, t)

    for root in gltf.scenes[0].nodes:
        visit(root, np.eye(3), np.zeros(3))
    return world, read(anim.samplers[0].input, 1)[:, 0]


def test_glb_skeleton_animation_loads_in_trimesh_and_pygltflib(gt_joints, tmp_path):
    est = rigid_copy(gt_joints)
    sm = solve_skeleton(motion_from_positions(est, fps=6.0))
    hull = [(est[r]["pelvis"] + np.random.default_rng(r).normal(0, 0.1, (40, 3)),
             np.tile([230, 40, 40], (40, 1))) for r in range(6)]
    write_glb(sm, tmp_path / "m.glb", hull=hull)
    scene = trimesh.load(tmp_path / "m.glb")
    n_joints = len(sm.skeleton.joints)
    # one skinned body mesh, every frame a point cloud
    assert len(scene.graph.nodes_geometry) == 1 + 6
    gltf = pygltflib.GLTF2().load(str(tmp_path / "m.glb"))
    assert len(gltf.nodes) == n_joints + 1 + 6 and gltf.skins[0].joints == list(range(n_joints))
    assert gltf.animations[0].channels[0].target.path == "rotation"
    for sample in (0, 4):
        world, times = _node_world(gltf, sample)
        assert len(times) == 6 and np.allclose(times, np.arange(6) / 6.0)
        for name in ("hand_l", "foot_r", "head_top", "knee_l"):
            x, y, z = world[name]       # glTF +Y up: world (x, y, z) = (x, -z, y)
            assert np.linalg.norm(np.array([x, -z, y]) - est[sample][name]) < 1e-4, name
    hull_nodes = [n for n in gltf.nodes if n.name.startswith("hull_")]
    assert [n.scale for n in hull_nodes[:2]] == [[1.0, 1.0, 1.0], [0.0, 0.0, 0.0]]
