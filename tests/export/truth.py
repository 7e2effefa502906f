"""Ground-truth joint motions and results for the export tests (synthetic body, no rendering).

The joints are those ``synth`` writes to ``gt/<frame>.json``: the default body posed by
frames of a CMU *training* clip (retargeted, as ``synth render --bvh`` does).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from synth.body import load_body
from synth.bvh import default_bvh
from synth.frames import iter_bvh_frames
from synth.skinning import pose_body
from volcap.body.skeleton import (BONE_NAMES, JOINTS, BodyDims, Pose, clamp_pose, forward_kinematics,
                                  rest_offsets)
from volcap.export.skeleton import CANONICAL_PARENT

TRAIN_CLIP = "01_01.bvh"
#: Bones whose length is exactly rigid on the synthetic rig (a single rig bone each).
RIGID = {("pelvis", "hip"), ("hip", "knee"), ("knee", "ankle"), ("neck", "head_top"),
         ("shoulder", "elbow"), ("elbow", "wrist")}


@pytest.fixture(scope="session")
def train_clip():
    """A CMU training clip, as shipped in ``synth/motion/cmu/train`` (copied from shared/)."""
    return default_bvh().parent / "cmu" / "train" / TRAIN_CLIP


@pytest.fixture(scope="session")
def gt_joints(train_clip):
    """Ground-truth joints ``[{name: (3,)}]`` of 6 frames (0, 20, ..., 100) of a training clip."""
    body = load_body()
    return [pose_body(body, it.rotations, root_translation=it.root_translation).joints()
            for it in iter_bvh_frames(train_clip, "0:120:20", body=body)]


def rigid_copy(frames):
    """The same directions with every bone of the first frame's length: a rigid estimate."""
    order = ["pelvis", "hip", "knee", "ankle", "foot", "chest", "neck", "head_top",
             "shoulder", "elbow", "wrist", "hand"]
    first = frames[0]
    out = []
    for joints in frames:
        new = {"pelvis": np.asarray(joints["pelvis"], float)}
        for base in order[1:]:
            for side in (("",) if base in ("chest", "neck", "head_top") else ("_l", "_r")):
                name, parent = base + side, CANONICAL_PARENT[base]
                parent = parent if parent in ("pelvis", "chest", "neck") else parent + side
                d = joints[name] - joints[parent]
                length = np.linalg.norm(first[name] - first[parent])
                new[name] = new[parent] + length * d / np.linalg.norm(d)
        out.append(new)
    return out


CHAINS = {"HEAD": ["neck", "head_top"], "BODY": ["chest", "pelvis"],
          "ARM_A": ["chest", "shoulder_l", "elbow_l", "wrist_l", "hand_l"],
          "ARM_B": ["chest", "shoulder_r", "elbow_r", "wrist_r", "hand_r"],
          "LEG_A": ["pelvis", "hip_l", "knee_l", "ankle_l", "foot_l"],
          "LEG_B": ["pelvis", "hip_r", "knee_r", "ankle_r", "foot_r"]}


def result_from_truth(joints_per_frame, failed=()):
    """A RESULT.json whose skeleton is the ground-truth bones, labelled by part, 1 cm apart."""
    frames = []
    for k, joints in enumerate(joints_per_frame):
        if k in failed:
            frames.append({"frame": k, "error": "empty hull"})
            continue
        branches = []
        for label, chain in CHAINS.items():
            pts = [np.asarray(joints[a]) + t * (np.asarray(joints[b]) - joints[a])
                   for a, b in zip(chain, chain[1:]) for t in np.linspace(0, 1, 20, endpoint=False)]
            branches.append({"id": len(branches), "label": label, "points_m": np.round(pts, 4).tolist()})
        ab = {n.replace("_l", "_a").replace("_r", "_b"): [float(v) for v in p] for n, p in joints.items()}
        frames.append({"frame": k, "model": f"syn-{k:04d}", "cost": 0.5 + k, "branches": branches,
                       "joints": ab})
    return {"capture": None, "config": {"pitch": 0.02, "bounds": None, "min_views": 6}, "frames": frames}


def body_result(n_frames=5, failed=(), seed=0, scale=0.95):
    """A body-mode RESULT.json (``--joints body``): random poses within the body's limits.

    Returns the document and the (f, 20, 3) joint positions of forward kinematics of
    each pose, computed with :mod:`volcap.body.skeleton` (the fit's own model).
    """
    rng = np.random.default_rng(seed)
    dims = BodyDims().scaled(scale, provenance="test body")
    off = rest_offsets(dims)
    frames, truth = [], []
    for k in range(n_frames):
        rot = Rotation.from_rotvec(rng.normal(0, 0.5, (len(JOINTS), 3))).as_matrix()
        rot[0] = Rotation.from_euler("zx", [rng.uniform(-np.pi, np.pi), rng.normal(0, 0.1)]).as_matrix()
        pose = clamp_pose(Pose(np.array([0.1 * k, -0.05 * k, 0.9]), rot))
        pos, _ = forward_kinematics(pose, off)
        truth.append(pos)
        if k in failed:
            frames.append({"frame": 2 * k, "error": "no match"})
            continue
        q = Rotation.from_matrix(pose.rotations).as_quat()
        wxyz = np.round(np.concatenate([q[:, 3:], q[:, :3]], axis=1), 6).tolist()
        rots = {("root" if j == 0 else BONE_NAMES[j]): wxyz[j] for j in range(len(JOINTS))}
        frames.append({"frame": 2 * k, "model": f"m{k}", "cost": 1.0, "joint_mode": "body",
                       "joints": {n: np.round(pos[j], 5).tolist() for j, n in enumerate(JOINTS)},
                       "pose": {"root_m": pose.root_m.tolist(), "rotations": rots}})
    doc = {"capture": None, "joint_mode": "body", "body": dims.to_dict(),
           "config": {"pitch": 0.02}, "frames": frames}
    return doc, np.array(truth)
