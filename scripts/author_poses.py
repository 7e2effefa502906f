"""Author synth/poses/library.yaml: point bones along chosen world directions.

The pose library was tuned with this script: each pose is given as world
directions of arm/leg bones (left side; the right mirrors it unless given),
converted to bone-local Euler angles, and its declared contacts (touch < 1 cm)
and clearances (apart > 4 cm) are checked on the skinned mesh.
Run: .venv/bin/python scripts/author_poses.py [POSE ...]  (writes the YAML only
when run for all poses).
"""
import sys
from pathlib import Path

import numpy as np
import yaml

# Run as a script (python scripts/author_poses.py), not installed: the repository root
# goes first on sys.path so that volcap and synth import from this checkout.
REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))

OUT = REPO_ROOT / "synth" / "poses" / "library.yaml"
from synth.body import load_body
from synth.skinning import pose_body
from synth.poses import part_distance, parse_library
b = load_body()
n = lambda *v: np.array(v, float) / np.linalg.norm(v)
def M(v):  # mirror a left direction to the right side
    return np.array([-v[0], v[1], v[2]])
def mirror_euler(e): return [e[0], -e[1], -e[2]]

FREE_APART = [["shin_l", "shin_r"], ["forearm_l", "torso"], ["forearm_r", "torso"]]
specs = {}
def pose(name, topo, desc, arm_l=None, arm_r=None, leg_l=None, leg_r=None, euler=None, sym_arms=True, sym_legs=True, touch=(), apart=()):
    d = {}
    if arm_l is not None:
        for bone, v in zip(("LeftArm", "LeftForeArm", "LeftHand"), arm_l):
            if v is not None: d[bone] = n(*v)
        if arm_r is None and sym_arms: arm_r = [None if v is None else M(v) for v in arm_l]
    if arm_r is not None:
        for bone, v in zip(("RightArm", "RightForeArm", "RightHand"), arm_r):
            if v is not None: d[bone] = n(*v)
    if leg_l is not None:
        for bone, v in zip(("LeftUpLeg", "LeftLeg", "LeftFoot"), leg_l):
            if v is not None: d[bone] = n(*v)
        if leg_r is None and sym_legs: leg_r = [None if v is None else M(v) for v in leg_l]
    if leg_r is not None:
        for bone, v in zip(("RightUpLeg", "RightLeg", "RightFoot"), leg_r):
            if v is not None: d[bone] = n(*v)
    specs[name] = (topo, desc, d, euler or {}, [list(t) for t in touch], [list(t) for t in apart])

# --- pose specifications ---
FA = FREE_APART
pose("t_pose", "free", "T pose: arms horizontal, legs slightly apart", arm_l=[(1,0,0),(1,0,0)], apart=FA + [["upper_arm_l","torso"],["upper_arm_r","torso"],["upper_leg_l","upper_leg_r"],["head","upper_arm_l"]])
pose("a_pose", "free", "A pose: straight arms 45 degrees down", arm_l=[(1,0,-1),(1,0,-1)], apart=FA)
pose("rest", "free", "MakeHuman rest pose (arms down and out, elbows bent forward)", apart=FA)
pose("arms_raised", "free", "both arms raised above the head in a V", arm_l=[(0.4,0,1),(0.4,0,1)], apart=FA + [["hand_l","hand_r"],["arm_l","head"]])
pose("arms_forward", "free", "both arms straight forward, horizontal", arm_l=[(0.15,-1,0),(0.1,-1,0)], apart=FA + [["hand_l","hand_r"]])
pose("arm_raised_l", "free", "left arm raised up, right arm in A", arm_l=[(0.3,0,1),(0.3,0,1)], arm_r=[M((1,0,-1)),M((1,0,-1))], apart=FA)
pose("wave_r", "free", "right hand waving above the shoulder, left arm in A", arm_l=[(1,0,-1),(1,0,-1)], arm_r=[M((1,0,0.1)),M((0.2,-0.2,1))], apart=FA + [["arm_r","head"]])
pose("walk_l", "free", "walking, left leg forward, arms swinging", arm_l=[(0.35,0.45,-1),(0.35,0.2,-1)], arm_r=[M((0.35,-0.45,-1)),M((0.35,-0.8,-1))],
     leg_l=[(0.1,-0.45,-1),(0.1,-0.1,-1)], leg_r=[M((0.1,0.35,-1)),M((0.1,0.6,-1))], apart=FA)
pose("walk_r", "free", "walking, right leg forward, arms swinging", arm_r=[M((0.35,0.45,-1)),M((0.35,0.2,-1))], arm_l=[(0.35,-0.45,-1),(0.35,-0.8,-1)],
     leg_r=[M((0.1,-0.45,-1)),M((0.1,-0.1,-1))], leg_l=[(0.1,0.35,-1),(0.1,0.6,-1)], apart=FA)
pose("knee_raised_l", "free", "left knee raised to hip height, arms in A", arm_l=[(1,0,-0.8),(1,0,-0.8)], leg_l=[(0.1,-1,0),(0.05,0,-1)], leg_r=[M((0.1,0,-1)),M((0,0,-1))], apart=FA)
pose("knee_raised_r", "free", "right knee raised to hip height, arms forward", arm_l=[(0.2,-1,-0.2),(0.15,-1,0)], leg_r=[M((0.1,-1,0)),M((0.05,0,-1))], leg_l=[(0.1,0,-1),(0,0,-1)], apart=FA)
pose("squat", "free", "squat with thighs near horizontal, arms forward", arm_l=[(0.25,-1,0),(0.2,-1,0)], leg_l=[(0.35,-1,-0.3),(0.1,0.45,-1),(0.05,-1,-0.2)], euler={"LowerBack":[20,0,0]}, apart=FA[:1] + [["forearm_l","leg_l"],["forearm_r","leg_r"]])
pose("kick_r", "free", "right leg kicking forward, arms out", arm_l=[(1,0,-0.3),(1,0,-0.3)], leg_r=[M((0.1,-1,-0.6)),M((0.1,-1,-0.6))], leg_l=[(0.1,0,-1),(0,0,-1)], apart=FA)
pose("lunge_l", "free", "forward lunge on the left leg, hands reaching forward", arm_l=[(0.3,-1,0.2),(0.3,-1,0.2)], leg_l=[(0.1,-1,-0.6),(0.05,0.1,-1)], leg_r=[M((0.1,0.7,-1)),M((0.1,0.8,-0.5))], apart=FA)
pose("reach_side_l", "free", "leaning to the right reaching up-left", arm_l=[(0.6,0,1),(0.6,0,1)], arm_r=[M((1,0,-1)),M((1,0,-1))], euler={"LowerBack":[0,0,10],"Spine":[0,0,8]}, apart=FA)
# contacts
pose("arm_on_body_l", "arm_on_body", "left arm hanging straight against the side, right arm in A", arm_l=[(0,0,-1),(0,0,-1)], arm_r=[M((1,0,-1)),M((1,0,-1))],
     touch=[["upper_arm_l","torso"],["lower_arm_l","torso"]], apart=[["forearm_r","torso"],["shin_l","shin_r"]])
pose("arm_on_body_r", "arm_on_body", "right arm hanging straight against the side, left arm in T", arm_r=[M((0,0,-1)),M((0,0,-1))], arm_l=[(1,0,0),(1,0,0)],
     touch=[["upper_arm_r","torso"],["lower_arm_r","torso"]], apart=[["forearm_l","torso"],["shin_l","shin_r"]])
pose("arms_on_body", "arms_on_body", "both arms hanging straight against the sides", arm_l=[(0,0,-1),(0,0,-1)],
     touch=[["upper_arm_l","torso"],["lower_arm_l","torso"],["upper_arm_r","torso"],["lower_arm_r","torso"]], apart=[["shin_l","shin_r"]])
pose("upper_arm_on_body_l", "upper_arm_on_body", "left upper arm against the side, forearm forward; right arm in A", arm_l=[(0,0,-1),(0.1,-1,0)], arm_r=[M((1,0,-1)),M((1,0,-1))],
     touch=[["upper_arm_l","torso"]], apart=[["hand_l","torso"],["forearm_r","torso"],["shin_l","shin_r"]])
pose("upper_arms_on_body", "upper_arm_on_body", "both upper arms against the sides, forearms forward", arm_l=[(0,0,-1),(0.1,-1,0)],
     touch=[["upper_arm_l","torso"],["upper_arm_r","torso"]], apart=[["hand_l","torso"],["hand_r","torso"],["shin_l","shin_r"]])
pose("hand_on_belly_l", "forearm_on_body", "left forearm across the belly, right arm in A", arm_l=[(0.15,-0.25,-1),(-1,-0.25,0.1)], arm_r=[M((1,0,-1)),M((1,0,-1))],
     touch=[["lower_arm_l","torso"],["hand_l","torso"]], apart=[["forearm_r","torso"],["shin_l","shin_r"]])
pose("hands_clasped", "hands_clasped", "hands clasped in front of the belly, arms clear of the body", arm_l=[(0.3,-0.8,-0.6),(-0.6,-0.75,0.15)],
     touch=[["hand_l","hand_r"]], apart=[["lower_arm_l","torso"],["lower_arm_r","torso"],["shin_l","shin_r"]])
pose("hands_on_head", "hands_on_head", "both hands on top of the head, elbows out", arm_l=[(1,0,0.7),(-0.8,0,0.6),(-1,0,-0.3)],
     touch=[["hand_l","head"],["hand_r","head"]], apart=[["lower_arm_l","torso"],["lower_arm_r","torso"],["shin_l","shin_r"]])
pose("hands_on_hips", "hands_on_hips", "hands on the hips, elbows out (akimbo)", arm_l=[(0.8,0.1,-0.6),(-0.55,0.05,-0.8)],
     touch=[["hand_l","torso"],["hand_r","torso"]], apart=[["shin_l","shin_r"]])
pose("arms_crossed", "arms_crossed", "arms folded across the chest", arm_l=[(0.2,-0.5,-1),(-1,-0.15,0.35)], arm_r=[M((0.2,-0.6,-1)),M((-1,-0.2,0.42))],
     touch=[["lower_arm_l","lower_arm_r"],["forearm_l","torso"]], apart=[["shin_l","shin_r"]])
pose("legs_together", "legs_together", "legs pressed together, arms in T", arm_l=[(1,0,0),(1,0,0)], leg_l=[(-0.155,0,-1),(-0.02,0,-1)],
     touch=[["lower_leg_l","lower_leg_r"],["upper_leg_l","upper_leg_r"]], apart=FA[1:])
pose("legs_together_a", "legs_together", "legs pressed together, arms in A", arm_l=[(1,0,-1),(1,0,-1)], leg_l=[(-0.155,0,-1),(-0.02,0,-1)],
     touch=[["lower_leg_l","lower_leg_r"],["upper_leg_l","upper_leg_r"]], apart=FA[1:])
pose("head_on_shoulder_l", "head_on_shoulder", "head tilted onto the raised left shoulder, arms out", arm_l=[(1,0,0.5),(1,0,0.1)], arm_r=[M((1,0,-0.5)),M((1,0,-0.5))],
     euler={"Neck":[0,0,-30],"Neck1":[0,0,-25],"Head":[0,0,-20],"LeftShoulder":[0,0,20]}, touch=[["head","upper_arm_l"]], apart=FA)
pose("full", "full", "arms against the sides and legs together: one branch", arm_l=[(0,0,-1),(0,0,-1)], leg_l=[(-0.155,0,-1),(-0.02,0,-1)],
     touch=[["upper_arm_l","torso"],["lower_arm_l","torso"],["upper_arm_r","torso"],["lower_arm_r","torso"],["lower_leg_l","lower_leg_r"],["upper_leg_l","upper_leg_r"]])


def build():
    lib = {}
    for name, (topo, desc, d, euler, touch, apart) in specs.items():
        # spine/head eulers first, then directions computed on top of them
        rot = {}
        # directions: compute with euler bones fixed -> do two passes: rotations_from_directions ignores eulers,
        # so apply eulers only to bones not given directions and recompute directions relative to posed parents
        rot = rotations_from_directions_with(b, d, euler)
        bones = {k: [round(float(x), 1) for x in np.degrees(v)] for k, v in rot.items() if np.abs(v).max() > 1e-6}
        entry = {"topology": topo, "description": desc, "bones": bones}
        if touch: entry["touch"] = touch
        if apart: entry["apart"] = apart
        lib[name] = entry
    return lib

def rotations_from_directions_with(body, directions, euler):
    from scipy.spatial.transform import Rotation
    from synth.retarget import _swing
    rest = body.rest_frames
    world = np.empty((len(body.bones), 3, 3)); out = {}
    for i, p in enumerate(body.parents):
        base = (np.eye(3) if p < 0 else world[p] @ rest[p].T) @ rest[i]
        nm = body.bones[i]; local = np.eye(3)
        if nm in euler:
            local = Rotation.from_euler('xyz', np.radians(euler[nm])).as_matrix()
        elif nm in directions and p >= 0:
            local = _swing(np.array([0., 1, 0]), base.T @ directions[nm])
        if nm in euler or nm in directions:
            out[nm] = Rotation.from_matrix(local).as_euler('xyz')
        world[i] = base @ local
    return out

if __name__ == "__main__":
    lib = build()
    poses = parse_library(lib, "gen")
    only = sys.argv[1:]
    bad = 0
    for name, p in poses.items():
        if only and name not in only: continue
        posed = pose_body(b, p.rotations)
        msg = []
        for a, c in p.touch:
            dd = part_distance(posed, a, c); ok = dd < 0.01; bad += not ok
            msg.append(f"T {a}-{c} {dd*100:.1f}{'' if ok else ' !!'}")
        for a, c in p.apart:
            dd = part_distance(posed, a, c); ok = dd > 0.04; bad += not ok
            msg.append(f"A {a}-{c} {dd*100:.1f}{'' if ok else ' !!'}")
        print(f"{name:22s} {p.topology:18s}", "; ".join(msg))
    print("bad", bad, "poses", len(poses))
    if not only:
        with open(OUT, 'w') as fh:
            yaml.safe_dump(lib, fh, sort_keys=False, default_flow_style=None, width=120)
