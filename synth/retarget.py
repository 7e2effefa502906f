"""Retargeting BVH motion onto the synthetic body's rig.

Each rig bone is matched to a BVH segment (start joint -> end joint). For every
frame, the body's root orientation is taken from the motion's pelvis frame (up =
pelvis -> chest, lateral = right hip -> left hip), then bones, parents first, get the
smallest rotation (in their own rest frame, the pose rotations of
:func:`synth.skinning.pose_body`) that points them along their segment's world
direction. Twist about a bone's own axis is not transferred (it does not change bone
directions, joints or the skeleton topology).

Axes: BVH +Y up, the performer facing +Z, is mapped to world +Z up facing -Y by
``(x, y, z) -> (x, -z, y)``, the same as the MakeHuman OBJ, so a performer's left
(+X in CMU files) is the person's left in the world. CMU units times
``0.0254 / 0.45`` are metres.

Root translation: x, y follow the motion's hips (metres, relative to the body's rest
hips). Vertically, ``retarget(..., floor="frame")`` (default) puts each frame's lowest
skin vertex on z = 0; ``floor="clip"`` uses one offset for the whole clip (its lowest
vertex over all frames on z = 0, so jumps are kept); ``floor="none"`` keeps the
motion's hip height scaled by the ratio of the rig's to the motion's rest hip height.
Pass the result to ``pose_body(..., root_translation=t)``, which keeps it as given.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from dataclasses import dataclass, field
from pathlib import Path

from volcap.io.yamlio import read_yaml_mapping

from .body import Body
from .bvh import Motion
from .skinning import pose_body

__all__ = ["CMU_UNITS_TO_M", "BVH_TO_WORLD", "TABLES", "TABLE_CMU_3DSMAX", "TABLE_CMU_MB",
           "NAME_MAP_DIR", "REQUIRED_JOINTS", "NameMap", "load_name_map", "apply_name_map",
           "detect_table", "retarget", "bvh_directions", "rotations_from_directions", "GIRDLE_BONES"]

CMU_UNITS_TO_M = 0.0254 / 0.45
#: Rotation taking BVH axes (+Y up, facing +Z) to world axes (+Z up, facing -Y).
BVH_TO_WORLD = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def _sides(table_lr: dict) -> dict:
    out = {}
    for rig, (a, b) in table_lr.items():
        for s, S, x in (("L", "Left", "l"), ("R", "Right", "r")):
            def sub(t):
                return t.replace("{S}", S).replace("{s}", s).replace("{x}", x)
            out[sub(rig)] = (sub(a), sub(b))
    return out


_MAX_SIDE = {
    "{s}HipJoint": ("Hips", "{S}Hip"),
    "{S}UpLeg": ("{S}Hip", "{S}Knee"),
    "{S}Leg": ("{S}Knee", "{S}Ankle"),
    "{S}Foot": ("{S}Ankle", "{S}Toe"),
    "{S}ToeBase": ("{S}Toe", "{S}Toe_End"),
    "{S}Shoulder": ("{S}Collar", "{S}Shoulder"),
    "{S}Arm": ("{S}Shoulder", "{S}Elbow"),
    "{S}ForeArm": ("{S}Elbow", "{S}Wrist"),
    "{S}Hand": ("{S}Wrist", "{s}Fingers"),
    "{S}FingerBase": ("{s}Fingers", "{s}Fingers_End"),
    "{S}HandFinger1": ("{s}Fingers", "{s}Fingers_End"),
    "{s}Thumb": ("{s}Thumb", "{s}Thumb_End"),
}
#: Rig bone -> (start, end) joints of the CMU 3dsMax-friendly BVH release.
TABLE_CMU_3DSMAX: dict[str, tuple[str, str]] = {
    "LowerBack": ("lowerback", "Chest"), "Spine": ("Chest", "Chest2"), "Spine1": ("Chest", "Chest2"),
    "Neck": ("lowerneck", "Neck"), "Neck1": ("Neck", "Head"), "Head": ("Head", "Head_End"),
    **_sides(_MAX_SIDE),
}
_MB_SIDE = {
    "{s}HipJoint": ("{s}HipJoint", "{S}UpLeg"),
    "{S}UpLeg": ("{S}UpLeg", "{S}Leg"),
    "{S}Leg": ("{S}Leg", "{S}Foot"),
    "{S}Foot": ("{S}Foot", "{S}ToeBase"),
    "{S}ToeBase": ("{S}ToeBase", "{S}ToeBase_End"),
    "{S}Shoulder": ("{S}Shoulder", "{S}Arm"),
    "{S}Arm": ("{S}Arm", "{S}ForeArm"),
    "{S}ForeArm": ("{S}ForeArm", "{S}Hand"),
    "{S}Hand": ("{S}Hand", "{S}FingerBase"),
    "{S}FingerBase": ("{S}FingerBase", "{S}HandIndex1"),
    "{S}HandFinger1": ("{S}HandIndex1", "{S}HandIndex1_End"),
    "{s}Thumb": ("{s}Thumb", "{s}Thumb_End"),
}
#: Rig bone -> (start, end) joints of the CMU MotionBuilder-friendly BVH release.
TABLE_CMU_MB: dict[str, tuple[str, str]] = {
    "LowerBack": ("LowerBack", "Spine"), "Spine": ("Spine", "Spine1"), "Spine1": ("Spine1", "Neck"),
    "Neck": ("Neck", "Neck1"), "Neck1": ("Neck1", "Head"), "Head": ("Head", "Head_End"),
    **_sides(_MB_SIDE),
}
# The MotionBuilder release names the middle finger LeftHandIndex1 in some files and
# the rig calls it LeftHandFinger1; accept either.
TABLES = {"cmu_3dsmax": TABLE_CMU_3DSMAX, "cmu_mb": TABLE_CMU_MB}
# pelvis frame: (root, up-end, left hip, right hip) per table
_PELVIS = {"cmu_3dsmax": ("Hips", "Chest2", "LeftHip", "RightHip"),
           "cmu_mb": ("Hips", "Spine1", "LeftUpLeg", "RightUpLeg")}
_RIG_PELVIS = ("Hips", "Spine1", "LeftUpLeg", "RightUpLeg")  # Spine1 *head*


#: Shipped name maps (``cmu_mb.yaml``, ``cmu_3dsmax.yaml``, ``mixamo.yaml``).
NAME_MAP_DIR = Path(__file__).resolve().parent / "motion" / "namemaps"
#: Joints (MotionBuilder-friendly names) a name map must reach: the pelvis frame and
#: the start and end of every trunk, head and limb segment that moves the skeleton.
REQUIRED_JOINTS: tuple[str, ...] = (
    "Hips", "Spine", "Spine1", "Neck1", "Head",
    *(f"{s}{j}" for s in ("Left", "Right")
      for j in ("UpLeg", "Leg", "Foot", "Arm", "ForeArm", "Hand")),
)


@dataclass(frozen=True)
class NameMap:
    """BVH joint names -> the rig's (MotionBuilder-friendly CMU) joint names.

    Attributes
    ----------
    name : str
    joints : dict str -> str
        BVH joint -> rig joint (``LeftUpLeg``...); end sites follow their joint
        (``X_End`` -> ``<map[X]>_End``).
    segments : dict str -> (str, str)
        Rig bone -> (start, end) rig joints, replacing the MotionBuilder table's
        segment for that bone (skeletons whose joints sit elsewhere).
    units_to_m : float
        Metres per BVH unit (CMU 0.056444, Mixamo centimetres 0.01).
    source : str
        The YAML file.
    """

    name: str
    joints: dict
    segments: dict = field(default_factory=dict)
    units_to_m: float = 1.0
    source: str = ""

    def table(self) -> dict:
        """Rig bone -> (start, end) joints of the renamed motion (:func:`apply_name_map`)."""
        return {**TABLE_CMU_MB, **{b: tuple(se) for b, se in self.segments.items()}}


def load_name_map(path) -> NameMap:
    """Read a name-map YAML file (docs/synth-body.md, *BVH name maps*).

    ``path`` is a file or the name of a shipped map (``cmu_mb``, ``cmu_3dsmax``,
    ``mixamo``, see :data:`NAME_MAP_DIR`). The file holds ``joints:`` (BVH joint:
    rig joint), optional ``segments:`` (rig bone: [start, end]), ``units_to_m``
    and ``name``. Raises ``ValueError`` naming the file and the key.
    """
    p = Path(path)
    if not p.exists() and (NAME_MAP_DIR / f"{p.name}.yaml").is_file():
        p = NAME_MAP_DIR / f"{p.name}.yaml"
    if not p.is_file():
        shipped = ", ".join(sorted(q.stem for q in NAME_MAP_DIR.glob("*.yaml")))
        raise ValueError(f"{path}: no such name-map file (shipped: {shipped})")
    data = read_yaml_mapping(p)
    joints = data.get("joints")
    if not isinstance(joints, dict) or not joints or not all(
            isinstance(k, str) and isinstance(v, str) for k, v in joints.items()):
        raise ValueError(f"{p}: joints: expected a mapping BVH joint name -> rig joint name")
    targets = list(joints.values())
    dup = sorted({t for t in targets if targets.count(t) > 1})
    if dup:
        raise ValueError(f"{p}: joints: several BVH joints map to {', '.join(dup)}")
    segs = data.get("segments") or {}
    if not isinstance(segs, dict) or not all(
            isinstance(v, list) and len(v) == 2 and all(isinstance(x, str) for x in v)
            for v in segs.values()):
        raise ValueError(f"{p}: segments: expected a mapping rig bone -> [start joint, end joint]")
    unknown = sorted(set(segs) - set(TABLE_CMU_MB))
    if unknown:
        raise ValueError(f"{p}: segments: unknown rig bone(s) {', '.join(unknown)}")
    units = data.get("units_to_m", 1.0)
    if not isinstance(units, (int, float)) or isinstance(units, bool) or not units > 0:
        raise ValueError(f"{p}: units_to_m: expected a number > 0, got {units!r}")
    missing = [j for j in REQUIRED_JOINTS if j not in targets]
    if missing:
        raise ValueError(f"{p}: joints: required rig joints not mapped: {', '.join(missing)}")
    return NameMap(str(data.get("name") or p.stem), dict(joints),
                   {b: tuple(v) for b, v in segs.items()}, float(units), str(p))


def apply_name_map(motion: Motion, name_map: NameMap) -> Motion:
    """``motion`` with its joints renamed by ``name_map`` (unmapped joints keep their name).

    Raises ``ValueError`` listing the required joints the file does not provide.
    """
    have = set(motion.joints)
    absent = [f"{b} (-> {r})" for b, r in name_map.joints.items()
              if r in REQUIRED_JOINTS and b not in have]
    if absent:
        raise ValueError(f"{motion.source}: name map {name_map.source}: required joints not in "
                         f"the BVH: {', '.join(absent)} (BVH joints: {', '.join(motion.joints[:12])}, ...)")
    ren = []
    for j, end in zip(motion.joints, motion.end_site):
        base = j[:-4] if end and j.endswith("_End") else j
        new = name_map.joints.get(base, base)
        ren.append(f"{new}_End" if end and j.endswith("_End") else new)
    clash = sorted({n for n in ren if ren.count(n) > 1})
    if clash:
        raise ValueError(f"{motion.source}: name map {name_map.source}: two joints would be "
                         f"called {', '.join(clash)} (map the BVH joint of that name too)")
    return Motion(tuple(ren), motion.parents, motion.offsets, motion.channels, motion.end_site,
                  motion.frames, motion.frame_time, motion.source)


def detect_table(motion: Motion) -> str:
    """Name of the naming table that matches most of ``motion``'s joints."""
    names = set(motion.joints)
    score = {k: sum(a in names and b in names for a, b in t.values()) for k, t in TABLES.items()}
    best = max(score, key=score.get)
    if score[best] < 10 or not set(_PELVIS[best]) <= names:
        raise ValueError(f"{motion.source}: joint names match no retargeting table "
                         f"(known: {', '.join(TABLES)}; joints: {', '.join(motion.joints[:8])}, ...)")
    return best


def _resolve(motion: Motion, table) -> tuple[str, dict]:
    if isinstance(table, dict):
        return "custom", table
    name = detect_table(motion) if table == "auto" else table
    if name not in TABLES:
        raise ValueError(f"retarget: unknown table {table!r} (known: auto, {', '.join(TABLES)})")
    tab = dict(TABLES[name])
    if name == "cmu_mb":
        for s in ("Left", "Right"):
            if f"{s}HandIndex1" not in motion.joints and f"{s}HandFinger1" in motion.joints:
                tab[f"{s}FingerBase"] = (f"{s}FingerBase", f"{s}HandFinger1")
                tab[f"{s}HandFinger1"] = (f"{s}HandFinger1", f"{s}HandFinger1_End")
    return name, tab


def bvh_directions(motion: Motion, frame: int, table="auto") -> dict[str, np.ndarray]:
    """World unit direction of each rig bone's BVH segment at ``frame``.

    Segments of zero length or with a missing joint are left out.
    """
    _, tab = _resolve(motion, table)
    return _directions(motion, motion.fk(frame)[0], tab)


def _directions(motion, pos, tab):
    out = {}
    for bone, (a, b) in tab.items():
        if a not in motion.joints or b not in motion.joints:
            continue
        d = BVH_TO_WORLD @ (pos[motion.joints.index(b)] - pos[motion.joints.index(a)])
        n = np.linalg.norm(d)
        if n > 1e-9:
            out[bone] = d / n
    return out


#: Rig bones of the pelvis and shoulder girdles. Their BVH segments (hip joint offsets
#: from the pelvis, collar offsets from the chest) are fixed proportions of the motion's
#: skeleton, not motion: in the CMU files their channels are all zero. Pointing the rig's
#: girdle bones along them would give the rig the performer's skeleton proportions on a
#: skin built for its own (CMU: hip joints 13 cm apart instead of the rig's 22 cm and 5 cm
#: lower, shoulders 5 cm higher; docs/synth-body.md). They turn with their BVH start
#: joint instead, keeping the rig's own rest direction.
GIRDLE_BONES = ("LHipJoint", "RHipJoint", "LeftShoulder", "RightShoulder")


def _girdle_directions(motion, rot_bvh, body, tab) -> dict:
    """World direction of each girdle bone: its rest direction turned as its start joint.

    A BVH rest pose (all channels zero) has every joint frame aligned with the file's
    axes, facing the way the rig's rest faces once mapped by :data:`BVH_TO_WORLD`, so
    the start joint's world rotation (:meth:`Motion.fk`) applied to the rig bone's rest
    direction is that bone carried along by the motion without its proportions.
    """
    out = {}
    for bone in GIRDLE_BONES:
        if bone not in tab or bone not in body.bones or tab[bone][0] not in motion.joints:
            continue
        i = body.bone_index(bone)
        rest = body.tails[i] - body.heads[i]
        r = BVH_TO_WORLD @ rot_bvh[motion.joints.index(tab[bone][0])] @ BVH_TO_WORLD.T
        out[bone] = r @ (rest / np.linalg.norm(rest))
    return out


def _frame_from(up, left):
    z = up / np.linalg.norm(up)
    x = left - z * (left @ z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def _swing(a, b):
    """Smallest rotation matrix taking unit vector a onto unit vector b (Rodrigues)."""
    axis = np.cross(a, b)
    s = np.linalg.norm(axis)
    c = float(np.clip(a @ b, -1.0, 1.0))
    if s < 1e-12:
        if c > 0:
            return np.eye(3)
        perp = np.cross(a, [1.0, 0, 0])
        if np.linalg.norm(perp) < 1e-6:
            perp = np.cross(a, [0, 1.0, 0])
        k = perp / np.linalg.norm(perp)
        return 2.0 * np.outer(k, k) - np.eye(3)   # half turn about k
    k = axis / s
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + s * kx + (1 - c) * (kx @ kx)


def rotations_from_directions(body: Body, directions, *, root_rotation=None) -> dict[str, np.ndarray]:
    """Pose rotations that point bones along given world directions.

    Parameters
    ----------
    body : Body
    directions : mapping bone -> (3,) float
        Wanted world direction (head -> tail) of some bones; any length > 0. Bones
        not listed keep their rest orientation relative to their parent. The root
        bone is oriented by ``root_rotation`` only.
    root_rotation : (3, 3) float, optional
        World rotation of the whole body (as in :func:`synth.skinning.pose_body`).

    Returns
    -------
    dict bone -> (3,) float
        Euler XYZ radians in each bone's rest frame: the smallest rotation (no
        twist about the bone) from the parent-posed rest direction to the wanted one.
    """
    unknown = set(directions) - set(body.bones)
    if unknown:
        raise ValueError(f"rotations_from_directions: unknown bones {sorted(unknown)}")
    r0 = np.eye(3) if root_rotation is None else np.asarray(root_rotation, float)
    nb = len(body.bones)
    rest_rot = body.rest_frames
    world = np.empty((nb, 3, 3))   # posed world rotation of each bone's frame
    rotations = {}
    for i, p in enumerate(body.parents):
        # frame of bone i with a zero local rotation, given its posed parent
        base = (r0 if p < 0 else world[p] @ rest_rot[p].T) @ rest_rot[i]
        name_i = body.bones[i]
        local = np.eye(3)
        if name_i in directions and p >= 0:
            d = np.asarray(directions[name_i], float)
            target = base.T @ (d / np.linalg.norm(d))   # in the bone's unposed local frame
            local = _swing(np.array([0.0, 1.0, 0.0]), target)
            rotations[name_i] = local
        world[i] = base @ local
    if rotations:   # one batched conversion
        eul = Rotation.from_matrix(np.stack(list(rotations.values()))).as_euler("xyz")
        rotations = dict(zip(rotations, eul))
    return rotations


_CLIP_FLOOR: dict = {}


def retarget(motion: Motion, body: Body, frame: int, *, table="auto", units_to_m=None,
             floor: str = "frame"):
    """Rig pose that reproduces one BVH frame's bone directions.

    Parameters
    ----------
    motion : Motion
        From :func:`synth.bvh.read_bvh`.
    body : Body
        The target body.
    frame : int
        Frame index.
    table : {"auto", "cmu_3dsmax", "cmu_mb"} or dict
        Naming table (rig bone -> (start joint, end joint)); "auto" picks the one
        matching the motion's joint names.
    units_to_m : float, optional
        Metres per BVH unit. Default: the CMU factor 0.0254 / 0.45 for the CMU tables,
        1.0 for a custom table.
    floor : {"frame", "clip", "none"}
        Vertical root translation: "frame" puts this frame's lowest skin vertex on z = 0;
        "clip" shifts the whole clip by one offset so that its lowest vertex over all
        frames is on z = 0 (keeps jumps; computed once per motion and body); "none"
        keeps the motion's hip height scaled to the rig's leg length.

    Returns
    -------
    rotations : dict bone -> (3,) float
        Euler XYZ radians in each bone's rest frame (for :func:`synth.skinning.pose_body`);
        the body's world orientation is the ``Hips`` rotation (about the hips).
    root_translation : (3,) float
        World displacement of the rig's ``Hips`` head, metres (see the module notes).

    References
    ----------
    docs/synth-body.md, *BVH and retargeting* (bone world directions follow the motion's).
    """
    if floor not in ("frame", "clip", "none"):
        raise ValueError(f"retarget: floor must be 'frame', 'clip' or 'none', got {floor!r}")
    name, tab = _resolve(motion, table)
    if units_to_m is None:
        units_to_m = CMU_UNITS_TO_M if name in TABLES else 1.0
    pos, rot_bvh = motion.fk(frame)
    J = motion.joint_index   # KeyError naming the file for a missing pelvis joint

    # root orientation from the pelvis frames of the motion and of the rig
    root_j, up_j, lh_j, rh_j = _PELVIS.get(name, _PELVIS["cmu_mb"]) if name != "custom" else _PELVIS["cmu_mb"]
    m_up = BVH_TO_WORLD @ (pos[J(up_j)] - pos[J(root_j)])
    m_left = BVH_TO_WORLD @ (pos[J(lh_j)] - pos[J(rh_j)])
    bi = body.bone_index
    r_up = body.heads[bi(_RIG_PELVIS[1])] - body.heads[bi(_RIG_PELVIS[0])]
    r_left = body.heads[bi(_RIG_PELVIS[2])] - body.heads[bi(_RIG_PELVIS[3])]
    root_rot = _frame_from(m_up, m_left) @ _frame_from(r_up, r_left).T

    directions = _directions(motion, pos, tab)
    directions.update(_girdle_directions(motion, rot_bvh, body, tab))
    rotations = rotations_from_directions(body, directions, root_rotation=root_rot)

    # root translation
    rest_pos = _rest_positions(motion)
    motion_hip_h = float(rest_pos[J(root_j)][1] - rest_pos[:, 1].min())
    rig_hip = body.heads[bi("Hips")]
    hips = BVH_TO_WORLD @ pos[J(root_j)] * units_to_m
    ratio = rig_hip[2] / (motion_hip_h * units_to_m) if motion_hip_h > 0 else 1.0
    t = np.array([hips[0] - rig_hip[0], hips[1] - rig_hip[1], hips[2] * ratio - rig_hip[2]])
    # a world rotation R about the hips is the Hips pose rotation F^T R F (F: rest frame)
    f = body.rest_frames[bi("Hips")]
    rotations["Hips"] = Rotation.from_matrix(f.T @ root_rot @ f).as_euler("xyz")
    if floor == "frame":
        t[2] += _lowest(body, rotations, t)
    elif floor == "clip":
        key = (id(motion), id(body), str(table), units_to_m)
        hit = _CLIP_FLOOR.get(key)
        if hit is None or hit[0] is not motion or hit[1] is not body:
            lifts = [_lowest(body, *retarget(motion, body, k, table=table, units_to_m=units_to_m, floor="none"))
                     for k in range(motion.n_frames)]
            _CLIP_FLOOR.clear()  # keep one clip; the references guard against reused ids
            hit = _CLIP_FLOOR[key] = (motion, body, max(lifts))
        t[2] += hit[2]
    return rotations, t


def _lowest(body, rotations, t) -> float:
    """Height to add so the posed skin's lowest vertex is on z = 0."""
    return -float(pose_body(body, rotations, root_translation=t, floor=False).vertices[:, 2].min())


_REST: dict = {}


def _rest_positions(motion: Motion):
    """Joint positions with all channels zero (the BVH rest pose), cached per motion."""
    key = id(motion)
    if key not in _REST or _REST[key][0] is not motion:
        zero = Motion(motion.joints, motion.parents, motion.offsets, motion.channels, motion.end_site,
                      np.zeros((1, motion.frames.shape[1])), motion.frame_time, motion.source)
        _REST.clear()
        _REST[key] = (motion, zero.fk(0)[0])
    return _REST[key][1]
