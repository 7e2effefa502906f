"""Exports of a body fit (``volcap estimate --joints body``): the fit's own rotations.

Ground truth: poses of the body model (random, within its anatomical limits) and their
forward kinematics with :mod:`volcap.body.skeleton`; the exported BVH is read back with
synth's reader and with the forward kinematics of tests/export/test_bvh.py, the GLB with
pygltflib, composing node transforms and skinning the mesh here.
"""

from __future__ import annotations

import json

import numpy as np
import pygltflib
import pytest
import trimesh
from scipy.spatial.transform import Rotation, Slerp

from synth.body import load_body
from synth.bvh import read_bvh
from synth.frames import iter_bvh_frames
from synth.retarget import detect_table
from synth.skinning import pose_body
from tests.export.test_bvh import MB, own_fk, _to_world
from tests.export.test_c3d_gltf import _read_c3d
from tests.export.truth import body_result, result_from_truth
from volcap.body.skeleton import JOINTS, BodyDims
from volcap.cli import main as volcap
from volcap.export.body_mesh import body_mesh, rest_positions
from volcap.export.body_motion import skeleton_motion
from volcap.export.bvh import write_bvh
from volcap.export.gltf import write_glb
from volcap.export.ik import solve_skeleton
from volcap.export.motion import ExportError, load_result_motion, motion_from_positions


def _load(doc, tmp_path, name="RESULT.json"):
    path = tmp_path / name
    path.write_text(json.dumps(doc))
    return load_result_motion(path, fps=30.0, warn=lambda m: None)


@pytest.mark.parametrize("naming,units,up", [("ours", "m", "y"), ("cmu-motionbuilder", "cm", "y"),
                                             ("cmu-3dsmax", "m", "z")])
def test_body_rotations_give_the_fit_joints_within_1mm(tmp_path, naming, units, up):
    doc, truth = body_result(4)
    sm = skeleton_motion(doc, _load(doc, tmp_path))
    assert sm.method == "body"
    side = write_bvh(sm, tmp_path / "b.bvh", naming=naming, units=units, up=up)
    mo = read_bvh(tmp_path / "b.bvh")
    names = {"ours": {n: n for n in JOINTS}, "cmu-motionbuilder": MB}.get(naming)
    if names is None:    # 3dsmax: the names of test_bvh's table with the right side too
        names = {"Hips": "pelvis", "LeftKnee": "knee_l", "RightAnkle": "ankle_r", "LeftToe": "foot_l",
                 "Head": "neck", "Head_End": "head_top", "RightElbow": "elbow_r", "LFingers": "hand_l"}
    worst = 0.0
    for r in range(mo.n_frames):
        ours, _ = mo.fk(r)
        mine = own_fk(mo, r)
        for bvh_name, joint in names.items():
            a = _to_world(ours[mo.joint_index(bvh_name)], units, up)
            b = _to_world(mine[bvh_name], units, up)
            assert np.allclose(a, b, atol=1e-9)
            worst = max(worst, float(np.linalg.norm(b - truth[r, JOINTS.index(joint)])))
    assert worst < 1e-3
    assert "body fit's own rotations" in side.read_text()
    if naming != "ours":
        assert detect_table(mo) == {"cmu-motionbuilder": "cmu_mb", "cmu-3dsmax": "cmu_3dsmax"}[naming]


def test_rest_pose_is_the_t_pose_of_the_ik_path(tmp_path):
    doc, _ = body_result(2)
    write_bvh(skeleton_motion(doc, _load(doc, tmp_path)), tmp_path / "b.bvh", up="z")
    mo = read_bvh(tmp_path / "b.bvh")
    off = {n: mo.offsets[mo.joint_index(n)] for n in mo.joints}
    bones = doc["body"]["bones_m"]
    assert np.allclose(off["elbow_l"], [bones["upper_arm"], 0, 0], atol=1e-6)
    assert np.allclose(off["wrist_r"], [-bones["forearm"], 0, 0], atol=1e-6)
    assert np.allclose(off["foot_l"], [0, -bones["foot"], 0], atol=1e-6)
    assert np.allclose(off["knee_r"], [0, 0, -bones["thigh"]], atol=1e-6)
    assert np.allclose(off["hip_l"], [bones["pelvis_width"] / 2, 0, -bones["pelvis_drop"]], atol=1e-6)


def test_failed_body_frame_is_slerped_and_listed(tmp_path):
    doc, truth = body_result(5, failed=(2,))
    sm = skeleton_motion(doc, _load(doc, tmp_path))
    side = write_bvh(sm, tmp_path / "g.bvh").read_text()
    assert "gaps: 1 rows" in side and "\n4\tno estimate (no match)" in side
    assert sm.filled[2].all() and not sm.filled[[0, 1, 3, 4]].any()
    mo = read_bvh(tmp_path / "g.bvh")
    for r in (0, 1, 3, 4):
        p = own_fk(mo, r)
        assert max(np.linalg.norm(_to_world(p[n], "m", "y") - truth[r, j]) for j, n in enumerate(JOINTS)) < 1e-3
    # the gap's root lies halfway, its elbow rotation is the slerp midpoint of its neighbours'
    assert np.allclose(sm.root_positions[2], (truth[1, 0] + truth[3, 0]) / 2, atol=1e-6)
    e = sm.skeleton.index("elbow_l")
    mid = Slerp([0.0, 1.0], Rotation.from_matrix(sm.rotations[[1, 3], e]))(0.5).as_matrix()
    assert np.allclose(sm.rotations[2, e], mid, atol=1e-6)


def test_failed_body_frame_with_leftover_polyline_joints_is_a_gap(tmp_path):
    """A frame whose fit failed keeps the paper's A/B joints of the stage before it: they
    are not the estimate (no A/B names leak into a body-mode export)."""
    doc, _ = body_result(3, failed=(1,))
    doc["frames"][1]["joints"] = {"pelvis": [0, 0, 1.0], "hand_a": [0.5, 0, 1.0], "hand_b": [-0.5, 0, 1.0]}
    m = _load(doc, tmp_path)
    assert m.sides_known and not np.isfinite(m.positions[1]).any() and 2 in m.errors
    assert skeleton_motion(doc, m).filled[1].all()


def test_polyline_result_keeps_ik_and_body_needs_a_fit(gt_joints, tmp_path):
    doc = result_from_truth(gt_joints[:3])
    motion = _load(doc, tmp_path)
    assert skeleton_motion(doc, motion).method == "ik"
    with pytest.raises(ExportError, match="no body fit"):
        skeleton_motion(doc, motion, "body")
    body, _ = body_result(3)
    assert skeleton_motion(body, _load(body, tmp_path, "b.json"), "ik").method == "ik"


def _read(gltf, index):
    blob = gltf.binary_blob()
    acc = gltf.accessors[index]
    view = gltf.bufferViews[acc.bufferView]
    dtype = {pygltflib.FLOAT: np.float32, pygltflib.UNSIGNED_SHORT: np.uint16,
             pygltflib.UNSIGNED_BYTE: np.uint8}[acc.componentType]
    width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}[acc.type]
    return np.frombuffer(blob, dtype, count=acc.count * width,
                         offset=view.byteOffset + (acc.byteOffset or 0)).reshape(acc.count, width)


def _globals(gltf, sample):
    """4x4 world matrix of every node at one animation sample (glTF axes)."""
    anim = gltf.animations[0]
    trs = {n: (np.array(node.translation or [0, 0, 0.0]), np.array(node.rotation or [0, 0, 0, 1.0]))
           for n, node in enumerate(gltf.nodes)}
    for ch in anim.channels:
        out = _read(gltf, anim.samplers[ch.sampler].output)[sample]
        t, q = trs[ch.target.node]
        if ch.target.path == "rotation":
            trs[ch.target.node] = (t, out)
        elif ch.target.path == "translation":
            trs[ch.target.node] = (out, q)
    world = {}

    def visit(n, parent):
        m = np.eye(4)
        m[:3, :3] = Rotation.from_quat(trs[n][1]).as_matrix()
        m[:3, 3] = trs[n][0]
        world[n] = parent @ m
        for c in gltf.nodes[n].children or []:
            visit(c, world[n])

    for root in gltf.scenes[0].nodes:
        visit(root, np.eye(4))
    return world


def test_glb_is_a_skinned_body_whose_joints_and_vertices_follow_the_fit(tmp_path):
    doc, truth = body_result(4)
    sm = skeleton_motion(doc, _load(doc, tmp_path))
    write_glb(sm, tmp_path / "b.glb")
    gltf = pygltflib.GLTF2().load(str(tmp_path / "b.glb"))
    skin = gltf.skins[0]
    nj = len(sm.skeleton.joints)
    assert skin.joints == list(range(nj)) and [gltf.nodes[j].name for j in skin.joints] == list(sm.skeleton.joints)
    body = next(n for n in gltf.nodes if n.skin is not None)
    prim = gltf.meshes[body.mesh].primitives[0]
    verts = _read(gltf, prim.attributes.POSITION).astype(float)
    joint = _read(gltf, prim.attributes.JOINTS_0)[:, 0]
    weights = _read(gltf, prim.attributes.WEIGHTS_0)
    assert np.allclose(weights.sum(axis=1), 1.0) and (weights[:, 0] == 1).all()
    ibm = _read(gltf, skin.inverseBindMatrices).reshape(-1, 4, 4).transpose(0, 2, 1)   # column-major
    rest = _globals(gltf, 0)   # only for the tree; the bind pose is the inverse of ibm
    bind = np.linalg.inv(ibm)
    assert len(rest) == len(gltf.nodes) and np.allclose(bind[:, :3, :3], np.eye(3), atol=1e-6)
    to_world = np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]])   # glTF (x, y, z) = world (x, z, -y)
    for sample in (0, 3):
        g = _globals(gltf, sample)
        pos = {gltf.nodes[j].name: to_world @ g[j][:3, 3] for j in skin.joints}
        err = max(np.linalg.norm(pos[n] - truth[sample, k]) for k, n in enumerate(JOINTS))
        assert err < 1e-3
        # linear blend skinning with the file's own matrices: each bone's prism (16
        # vertices: two rings) has its ring centres on the fitted joints it joins
        skinned = np.einsum("nij,nj->ni", np.array([g[j] for j in joint]) @ ibm[joint],
                            np.c_[verts, np.ones(len(verts))])[:, :3] @ to_world.T
        for b in range(len(verts) // 16):
            ring0, ring1 = skinned[16 * b:16 * b + 8].mean(axis=0), skinned[16 * b + 8:16 * b + 16].mean(axis=0)
            rest0 = verts[16 * b:16 * b + 8].mean(axis=0)
            start = min(pos, key=lambda n: np.linalg.norm(bind[sm.skeleton.index(n)][:3, 3] - rest0))
            assert np.linalg.norm(ring0 - pos[start]) < 1e-3
            ends = [np.linalg.norm(ring1 - truth[sample, k]) for k in range(len(JOINTS))]
            assert min(ends) < 1e-3
    scene = trimesh.load(tmp_path / "b.glb")
    assert list(scene.geometry) == ["body"] and len(scene.geometry["body"].faces) > 200


def test_export_cli_on_a_body_result(tmp_path, capsys):
    doc, truth = body_result(3)
    path = tmp_path / "RESULT.json"
    path.write_text(json.dumps(doc))
    assert volcap(["export", str(path), "--bvh", str(tmp_path / "m.bvh"), "--glb", str(tmp_path / "m.glb"),
                   "--c3d", str(tmp_path / "m.c3d"), "--fps", "30"]) == 0
    assert "body rotations" in capsys.readouterr().out
    rate, labels, units, frames = _read_c3d(tmp_path / "m.c3d")   # the fit's 20 joints, mm
    assert rate == 15.0 and units == "mm" and sorted(labels) == sorted(JOINTS)   # every 2nd frame
    assert np.allclose(frames[2][labels.index("hand_l"), :3], truth[2, JOINTS.index("hand_l")] * 1000, atol=0.05)
    assert volcap(["export", str(path), "--bvh", str(tmp_path / "i.bvh"), "--rotations", "ik", "--fps", "30"]) == 0
    assert "inverse kinematics" in (tmp_path / "i.bvh.gaps.txt").read_text()
    doc["frames"][1]["pose"]["rotations"].pop("forearm_l")
    path.write_text(json.dumps(doc))
    assert volcap(["export", str(path), "--bvh", str(tmp_path / "x.bvh"), "--fps", "30"]) == 2
    err = capsys.readouterr().err
    assert "frame 2: pose.rotations.forearm_l: missing" in err and str(path) in err


LIMB_BONES = [("hip_l", "knee_l"), ("knee_l", "ankle_l"), ("hip_r", "knee_r"), ("knee_r", "ankle_r"),
              ("shoulder_l", "elbow_l"), ("elbow_l", "wrist_l"), ("shoulder_r", "elbow_r"),
              ("elbow_r", "wrist_r"), ("hip_l", "hip_r")]


@pytest.mark.parametrize("naming", ["cmu-motionbuilder", "cmu-3dsmax"])
def test_synth_poses_its_body_as_the_fit_from_the_export(tmp_path, naming):
    """What `synth render --bvh` poses from the exported file (its retargeting onto the
    default body) has every limb bone along the fit's (the bodies differ in size; the
    hands, feet and head of the two rigs end at different points of their bones)."""
    doc, truth = body_result(4, seed=3)
    write_bvh(skeleton_motion(doc, _load(doc, tmp_path)), tmp_path / "c.bvh", naming=naming, units="cm")
    body = load_body()
    worst = 0.0
    for r, item in enumerate(iter_bvh_frames(tmp_path / "c.bvh", body=body)):
        gt = pose_body(body, item.rotations, root_translation=item.root_translation,
                       root_rotation=item.root_rotation).joints()
        for a, b in LIMB_BONES:
            u = gt[b] - gt[a]
            v = truth[r, JOINTS.index(b)] - truth[r, JOINTS.index(a)]
            cos = u @ v / np.linalg.norm(u) / np.linalg.norm(v)
            worst = max(worst, float(np.degrees(np.arccos(np.clip(cos, -1, 1)))))
    assert worst < 1.0


def test_mesh_radius_of_a_bone_over_a_missing_joint_is_the_upper_bone_s(gt_joints):
    """The paper's joints have no wrists: elbow to hand is drawn as a forearm."""
    sm = solve_skeleton(motion_from_positions(gt_joints, fps=6.0))
    mesh = body_mesh(sm.skeleton, BodyDims(r_forearm=0.05, r_hand=0.02))
    rest = rest_positions(sm.skeleton)
    sk = sm.skeleton
    ring = mesh.vertices[mesh.joint == sk.index("elbow_l")]
    r = np.linalg.norm(np.cross(ring - rest[sk.index("elbow_l")], rest[sk.index("hand_l")] - rest[sk.index("elbow_l")]), axis=1)
    r /= np.linalg.norm(rest[sk.index("hand_l")] - rest[sk.index("elbow_l")])
    assert np.allclose(r, 0.05)
