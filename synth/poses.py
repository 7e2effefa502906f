"""Named pose library, topology classes, contact checks and a random pose sampler.

The paper's database (section 2.3.2, Fig. 5, Table 1) must hold every skeleton
topology a person takes: free limbs, limbs merged with the trunk, loops closed by
touching hands. ``synth/poses/library.yaml`` lists hand-tuned poses of the
synthetic body, each declaring its expected topology class and which body parts
must touch (closest skin distance < 1 cm, so a 2 cm volume merges them) and which
must stay apart (> 4 cm, so they stay separate branches).

YAML format (degrees, Euler XYZ in each bone's rest frame, as in
:func:`synth.skinning.pose_body`)::

    t_pose:
      topology: free
      description: arms horizontal
      bones: {LeftArm: [0, 0, 25], RightArm: [0, 0, -25]}
      touch: [[hand_l, hand_r]]          # optional
      apart: [[arm_l, torso]]            # optional

Part names are those of :data:`synth.body.PART_NAMES` or the groups of
:data:`PART_GROUPS` (``arm_l``, ``leg_r``, ...).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import trimesh
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra
from scipy.spatial import cKDTree

from volcap.io.yamlio import load_yaml

from .body import PART_NAMES, load_body

__all__ = ["Pose", "TOPOLOGIES", "PART_GROUPS", "JOINT_LIMITS", "LIBRARY_PATH", "LEG_BONES",
           "ARM_BONES", "TWO_HANDED", "load_library", "jitter_pose", "mix_poses", "mix_pairs",
           "arm_mix_triples", "parse_library", "random_pose",
           "part_distance", "expand_parts"]

LIBRARY_PATH = Path(__file__).resolve().parent / "poses" / "library.yaml"

#: Topology classes a pose can declare (the lead maps them to labelled graphs).
TOPOLOGIES: tuple[str, ...] = (
    "free", "arm_on_body", "arms_on_body", "upper_arm_on_body", "forearm_on_body",
    "hands_clasped", "hands_on_head", "hands_on_hips", "arms_crossed", "legs_together",
    "head_on_shoulder", "full",
)

#: Shorthand part groups usable in ``touch``/``apart``.
PART_GROUPS: dict[str, tuple[str, ...]] = {
    "arm_l": ("upper_arm_l", "lower_arm_l", "hand_l"),
    "arm_r": ("upper_arm_r", "lower_arm_r", "hand_r"),
    "forearm_l": ("lower_arm_l", "hand_l"),
    "forearm_r": ("lower_arm_r", "hand_r"),
    "leg_l": ("upper_leg_l", "lower_leg_l", "foot_l"),
    "leg_r": ("upper_leg_r", "lower_leg_r", "foot_r"),
    "shin_l": ("lower_leg_l", "foot_l"),
    "shin_r": ("lower_leg_r", "foot_r"),
}

_L = {  # left-side limits, degrees: (xmin, xmax), (ymin, ymax), (zmin, zmax)
    "LeftShoulder": ((-10, 10), (-5, 5), (-10, 20)),
    "LeftArm": ((-40, 110), (-45, 45), (-25, 100)),
    "LeftForeArm": ((-35, 100), (-45, 45), (-5, 5)),
    "LeftHand": ((-40, 40), (-20, 20), (-30, 30)),
    "LeftUpLeg": ((-90, 20), (-25, 25), (-40, 8)),
    "LeftLeg": ((0, 120), (-5, 5), (-3, 3)),
    "LeftFoot": ((-20, 30), (-10, 10), (-10, 10)),
}


def _mirror(limits):
    (x, y, z) = limits
    return (x, (-y[1], -y[0]), (-z[1], -z[0]))


#: Bone -> ((xmin, xmax), (ymin, ymax), (zmin, zmax)) in degrees, bone-local Euler XYZ.
#: Right-side limits mirror the left ones (y and z negated).
JOINT_LIMITS: dict[str, tuple] = {
    "LowerBack": ((-10, 25), (-15, 15), (-10, 10)),
    "Spine": ((-5, 15), (-10, 10), (-8, 8)),
    "Spine1": ((-5, 15), (-10, 10), (-8, 8)),
    "Neck": ((-15, 20), (-20, 20), (-12, 12)),
    "Head": ((-20, 20), (-30, 30), (-12, 12)),
    **_L,
    **{k.replace("Left", "Right"): _mirror(v) for k, v in _L.items()},
}


@dataclass(frozen=True, eq=False)
class Pose:
    """A named pose.

    Attributes
    ----------
    name : str
    rotations : dict bone -> (3,) float
        Euler XYZ radians in each bone's rest frame.
    topology : str
        One of :data:`TOPOLOGIES` (``""`` for random poses: unknown until measured).
    description : str
    touch, apart : tuple of (str, str)
        Part (or group) pairs that must touch / stay apart (see the module docs).
    """

    name: str
    rotations: dict
    topology: str
    description: str = ""
    touch: tuple = field(default=())
    apart: tuple = field(default=())


def expand_parts(name: str) -> tuple[str, ...]:
    """Part names of a part or group name; ``KeyError`` if unknown."""
    if name in PART_GROUPS:
        return PART_GROUPS[name]
    if name in PART_NAMES:
        return (name,)
    raise KeyError(name)


def _pairs(src, pose, key, value):
    if not isinstance(value, list):
        raise ValueError(f"{src}: pose {pose!r}: {key}: must be a list of [part, part] pairs")
    out = []
    for item in value:
        if not (isinstance(item, list) and len(item) == 2 and all(isinstance(p, str) for p in item)):
            raise ValueError(f"{src}: pose {pose!r}: {key}: {item!r} is not a [part, part] pair")
        for p in item:
            try:
                expand_parts(p)
            except KeyError:
                raise ValueError(f"{src}: pose {pose!r}: {key}: unknown part {p!r} (valid: "
                                 f"{', '.join(PART_NAMES + tuple(PART_GROUPS))})") from None
        out.append(tuple(item))
    return tuple(out)


def parse_library(data, source: str = "<library>", bones=None) -> dict[str, Pose]:
    """Validate a loaded library mapping and build its poses.

    ``bones`` is the set of valid bone names (default: the body's). Raises
    ``ValueError`` naming ``source``, the pose and the key for any problem.
    """
    if bones is None:
        bones = load_body().bones
    bones = set(bones)
    if not isinstance(data, dict) or not data:
        raise ValueError(f"{source}: expected a mapping of pose name -> pose")
    out = {}
    for name, entry in data.items():
        if not isinstance(name, str) or not name:
            raise ValueError(f"{source}: pose name {name!r} must be a non-empty string")
        if not isinstance(entry, dict):
            raise ValueError(f"{source}: pose {name!r}: expected a mapping with topology, description, bones")
        extra = set(entry) - {"topology", "description", "bones", "touch", "apart"}
        if extra:
            raise ValueError(f"{source}: pose {name!r}: unknown key(s) {', '.join(sorted(map(str, extra)))}")
        topo = entry.get("topology")
        if topo not in TOPOLOGIES:
            raise ValueError(f"{source}: pose {name!r}: topology: {topo!r} is not one of {', '.join(TOPOLOGIES)}")
        desc = entry.get("description", "")
        if not isinstance(desc, str):
            raise ValueError(f"{source}: pose {name!r}: description: must be a string")
        rot_src = entry.get("bones", {}) or {}
        if not isinstance(rot_src, dict):
            raise ValueError(f"{source}: pose {name!r}: bones: must be a mapping bone -> [x, y, z] degrees")
        rotations = {}
        for bone, angles in rot_src.items():
            if bone not in bones:
                raise ValueError(f"{source}: pose {name!r}: bones: unknown bone {bone!r}")
            ok = (isinstance(angles, list) and len(angles) == 3
                  and all(isinstance(a, (int, float)) and not isinstance(a, bool) and math.isfinite(a)
                          for a in angles))
            if not ok:
                raise ValueError(f"{source}: pose {name!r}: bones: {bone}: expected [x, y, z] degrees, got {angles!r}")
            rotations[bone] = np.radians(np.asarray(angles, dtype=np.float64))
        out[name] = Pose(name=name, rotations=rotations, topology=topo, description=desc,
                         touch=_pairs(source, name, "touch", entry.get("touch", [])),
                         apart=_pairs(source, name, "apart", entry.get("apart", [])))
    return out


def load_library(path=None) -> dict[str, Pose]:
    """Load the pose library (default ``synth/poses/library.yaml``).

    Returns
    -------
    dict name -> Pose, in file order.

    References
    ----------
    Paper Fig. 5 and Table 1 (the topologies the database must cover).
    """
    path = Path(path) if path is not None else LIBRARY_PATH
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ValueError(f"{path}: cannot read pose library: {exc.strerror}") from None
    return parse_library(load_yaml(text, path), str(path))


def random_pose(rng: np.random.Generator, *, limits=None, name: str = "random") -> Pose:
    """A random pose, each listed bone uniform within its joint limits.

    Parameters
    ----------
    rng : numpy.random.Generator
        Seeded generator (the pose is a deterministic function of its state).
    limits : mapping bone -> ((xmin, xmax), (ymin, ymax), (zmin, zmax)) degrees
        Default :data:`JOINT_LIMITS`.
    name : str
        Pose name; callers use ``random-<seed>-<i>``.

    Returns
    -------
    Pose
        ``topology`` is ``""``: it is whatever the ground truth shows.
    """
    limits = JOINT_LIMITS if limits is None else limits
    rotations = {}
    for bone in sorted(limits):
        lo, hi = np.asarray(limits[bone], dtype=np.float64).T
        if np.any(hi < lo):
            raise ValueError(f"random_pose: limits of {bone}: max < min")
        rotations[bone] = np.radians(rng.uniform(lo, hi))
    return Pose(name=name, rotations=rotations, topology="", description="random pose within joint limits")


def jitter_pose(pose: Pose, rng: np.random.Generator, *, sd_deg: float = 8.0,
                limits=None, name: str | None = None) -> Pose:
    """A variant of ``pose``: every limb and spine bone turned by Gaussian noise.

    The same posture held by another person, or a moment later: MGDB entries of one
    topology with other attribute values (section 3.1 keeps several graphs per
    topology). The noise (``sd_deg`` per Euler angle) is added to the pose's own
    rotation of each bone of ``limits`` (default :data:`JOINT_LIMITS`) and clipped to
    those limits. The declared topology is kept as the pose's intent; a variant may
    lose or gain a contact, which the ground truth of the carved hull then shows.
    """
    limits = JOINT_LIMITS if limits is None else limits
    rotations = {b: np.asarray(r, float).copy() for b, r in pose.rotations.items()}
    for bone in sorted(limits):
        lo, hi = np.radians(np.asarray(limits[bone], dtype=np.float64).T)
        base = rotations.get(bone, np.zeros(3))
        noisy = base + np.radians(rng.normal(0.0, sd_deg, 3))
        # keep the pose's own angle where it is already outside the sampling limits
        rotations[bone] = np.where((base >= lo) & (base <= hi), np.clip(noisy, lo, hi), noisy)
    return Pose(name=name or f"{pose.name}~", rotations=rotations, topology=pose.topology,
                description=f"{pose.description} (jittered {sd_deg:g} deg)")


#: Bones of the legs: what :func:`mix_poses` takes from the lower-body pose.
LEG_BONES: frozenset = frozenset(f"{side}{b}" for side in ("Left", "Right")
                                 for b in ("UpLeg", "Leg", "Foot"))


def _arm_bones(side: str) -> frozenset:
    return frozenset(f"{side}{b}" for b in ("Shoulder", "Arm", "ForeArm", "Hand"))


#: Bones of each arm: what :func:`mix_poses` takes from the ``left_arm`` /
#: ``right_arm`` poses (the person's own left and right).
ARM_BONES: dict = {"l": _arm_bones("Left"), "r": _arm_bones("Right")}


def mix_poses(upper: Pose, lower: Pose | None = None, *, left_arm: Pose | None = None,
              right_arm: Pose | None = None, name: str | None = None) -> Pose:
    """The trunk and head of ``upper`` with the legs of ``lower`` and each arm of another pose.

    The library poses vary one thing at a time (an arm on the body, legs together),
    while a person combines them: walking with the arms at the sides merges the arms
    with the trunk *and* swings the legs; one hand goes to the head while the other
    hangs. Section 3.1 asks the database to hold every topology that occurs;
    crossing the library's leg and per-arm postures produces those combinations from
    poses whose parts are each plausible. The declared topology is left empty: it
    is whatever the carved hull's ground truth shows (contacts may appear or vanish).
    Omitted parts come from ``upper``.
    """
    groups = [(lower, LEG_BONES), (left_arm, ARM_BONES["l"]), (right_arm, ARM_BONES["r"])]
    taken = frozenset().union(*(bones for src, bones in groups if src is not None))
    rotations = {b: np.asarray(r, float).copy() for b, r in upper.rotations.items()
                 if b not in taken}
    for src, bones in groups:
        if src is not None:
            rotations.update({b: np.asarray(r, float).copy() for b, r in src.rotations.items()
                              if b in bones})
    parts = [f"legs of {lower.name}"] if lower is not None else []
    parts += [f"{side} arm of {src.name}" for side, src in (("left", left_arm), ("right", right_arm))
              if src is not None]
    return Pose(name=name or "+".join([upper.name] + [p.name for p in (lower, left_arm, right_arm)
                                                       if p is not None]),
                rotations=rotations, topology="",
                description=f"{upper.name} with {', '.join(parts) or 'nothing mixed'}")


def _bones_key(pose: Pose, bones) -> tuple:
    """The pose's rotations of ``bones``, rounded, as a hashable key (absent = rest)."""
    return tuple((b, tuple(np.round(np.degrees(np.asarray(pose.rotations[b], float)), 3)))
                 for b in sorted(bones) if b in pose.rotations
                 and np.any(np.asarray(pose.rotations[b], float) != 0))


def _legs(pose: Pose) -> tuple:
    return _bones_key(pose, LEG_BONES)


def _postures(library: dict, names, bones) -> dict:
    """Distinct postures of ``bones`` among ``names``: key -> first pose showing it."""
    out: dict = {}
    for n in names:
        out.setdefault(_bones_key(library[n], bones), n)
    return out


#: Poses whose arms hold each other or the legs: their arms are not mixed singly.
TWO_HANDED = ("hands_clasped", "arms_crossed", "full")


def arm_mix_triples(library: dict, names=None, *,
                    exclude=TWO_HANDED) -> list[tuple[str, str, str]]:
    """(left-arm pose, right-arm pose, leg pose) names for :func:`mix_poses`.

    Every distinct left-arm posture of the poses ``names`` (default all, minus
    ``exclude``) is paired with every distinct right-arm posture of another pose;
    the legs cycle through the distinct leg postures so that each pair gets one
    (a full product would be tens of thousands of renders). The trunk and head
    are the left-arm pose's.
    """
    names = [n for n in (library if names is None else names) if n not in exclude]
    firsts = {side: list(_postures(library, names, ARM_BONES[side]).values()) for side in "lr"}
    legs = list(_postures(library, names, LEG_BONES).values())
    out = []
    for a in firsts["l"]:
        for b in firsts["r"]:
            if _bones_key(library[a], ARM_BONES["r"]) == _bones_key(library[b], ARM_BONES["r"]):
                continue  # the left-arm pose itself
            out.append((a, b, legs[len(out) % len(legs)]))
    return out


def mix_pairs(library: dict, names=None, *, exclude=("full",)) -> list[tuple[str, str]]:
    """(upper, lower) pose-name pairs for :func:`mix_poses`, in library order.

    Every pose of ``names`` (default all; minus ``exclude``, whose arms hold the
    legs) is combined with one representative of every *other* distinct leg
    posture among those poses; pairs that would reproduce a library pose's legs
    are skipped.
    """
    names = [n for n in (library if names is None else names) if n not in exclude]
    legs = _postures(library, names, LEG_BONES)
    return [(u, lo) for u in names for key, lo in legs.items()
            if key != _legs(library[u])]


def _mesh_distance_from(posed, sources, limit):
    """Edge-path distance (metres) of every vertex from the ``sources`` vertices."""

    n = len(posed.vertices)
    if not sources.any():
        return np.full(n, np.inf)
    e = np.concatenate([posed.faces[:, [0, 1]], posed.faces[:, [1, 2]], posed.faces[:, [2, 0]]])
    w = np.linalg.norm(posed.vertices[e[:, 0]] - posed.vertices[e[:, 1]], axis=1)
    # a virtual source vertex n joined to all sources at zero (tiny) cost
    src = np.flatnonzero(sources)
    rows = np.concatenate([e[:, 0], e[:, 1], np.full(len(src), n)])
    cols = np.concatenate([e[:, 1], e[:, 0], src])
    vals = np.concatenate([w, w, np.full(len(src), 1e-12)])
    g = coo_matrix((vals, (rows, cols)), shape=(n + 1, n + 1)).tocsr()
    return dijkstra(g, indices=n, limit=limit * 1.0001)[:n]


def part_distance(posed, parts_a, parts_b, *, exclude_boundary_m: float = 0.05) -> float:
    """Closest distance (metres) between the skin of two sets of body parts.

    Distance from the vertices of each set to the triangles of the other (a triangle
    belongs to a set when all three of its vertices do); parts that interpenetrate
    give ~0.

    Parameters
    ----------
    posed : synth.skinning.Posed
    parts_a, parts_b : str or sequence of str
        Part or group names (:data:`PART_NAMES`, :data:`PART_GROUPS`); must not overlap.
    exclude_boundary_m : float
        Adjacent parts (upper arm and torso, say) always meet along their shared
        border; vertices within this distance of the other set, measured along the
        mesh edges, are left out so that only real contact counts.
    """

    def mask(parts):
        names = (parts,) if isinstance(parts, str) else tuple(parts)
        ids = [PART_NAMES.index(p) for n in names for p in expand_parts(n)]
        return np.isin(posed.vertex_part, ids)

    ma, mb = mask(parts_a), mask(parts_b)
    if (ma & mb).any():
        raise ValueError(f"part_distance: {parts_a!r} and {parts_b!r} share parts")
    if exclude_boundary_m > 0:
        near_b = _mesh_distance_from(posed, mb, exclude_boundary_m) <= exclude_boundary_m
        near_a = _mesh_distance_from(posed, ma, exclude_boundary_m) <= exclude_boundary_m
        ma, mb = ma & ~near_b, mb & ~near_a
    best = np.inf
    for src, dst in ((ma, mb), (mb, ma)):
        pts = posed.vertices[src]
        tri = posed.faces[dst[posed.faces].all(axis=1)]
        if len(pts) == 0 or len(tri) == 0:
            continue
        d, _ = cKDTree(posed.vertices[dst]).query(pts)
        best = min(best, float(d.min()))
        near = pts[d < min(best, 0.08) + 0.03]
        if len(near):
            mesh = trimesh.Trimesh(posed.vertices, tri, process=False)
            _, dist, _ = trimesh.proximity.closest_point(mesh, near)
            best = min(best, float(dist.min()))
    return best
