"""The exported skeleton: a kinematic tree over the estimated joints, with bone lengths.

The tree follows the CMU motion-capture skeletons (which BVH tools know): the root
at the pelvis, and a zero-length joint wherever a bone leaves a junction of several
bones (the CMU ``LHipJoint``, ``lowerback``, ``lowerneck``, ``LeftCollar``), so that
every bone has a joint of its own whose rotation points it. Joints the estimate has
(paper section 2.4: pelvis, chest, neck, head_top, shoulders, elbows, hands, hips,
knees, feet; a body fit adds wrists and ankles) are placed on the chains below;
joints it never has are left out and their bone starts at the nearest ancestor.

Rest pose: a T-pose in world axes (+Z up, facing -Y, the person's left +X): legs
and spine vertical, arms horizontal; bones leaving the pelvis and chest keep the
median direction they have in that junction's frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from volcap.export.motion import ExportError, JointMotion

__all__ = ["ExportSkeleton", "CANONICAL_PARENT", "VIRTUAL_NAMES", "build_tree",
           "bone_lengths", "BODY_BONES", "REST_DIRECTIONS", "END_SITE_FRACTION",
           "split_side"]

#: Each joint's parent on the canonical chains (sides ``_l``/``_r`` alike).
CANONICAL_PARENT: dict[str, str] = {
    "hip": "pelvis", "knee": "hip", "ankle": "knee", "foot": "ankle",
    "chest": "pelvis", "neck": "chest", "head_top": "neck",
    "shoulder": "chest", "elbow": "shoulder", "wrist": "elbow", "hand": "wrist",
}
#: Zero-length joint at a junction that points the bone to this child (CMU names).
VIRTUAL_NAMES: dict[str, str] = {"hip": "hipjoint", "chest": "lowerback", "neck": "lowerneck",
                                 "head_top": "lowerneck", "shoulder": "collar"}
#: Rest direction (world axes, T-pose) of the bone ending at each joint.
REST_DIRECTIONS: dict[str, tuple] = {
    "knee": (0, 0, -1), "ankle": (0, 0, -1), "foot": (0, -1, 0),
    "neck": (0, 0, 1), "head_top": (0, 0, 1), "chest": (0, 0, 1),
    "elbow": (1, 0, 0), "wrist": (1, 0, 0), "hand": (1, 0, 0), "shoulder": (1, 0, 0), "hip": (1, 0, 0),
}
#: Body-record bone name (a fitted body's lengths, metres) of the bone ending at a joint.
BODY_BONES: dict[str, str] = {
    "knee": "thigh", "ankle": "shin", "foot": "foot", "chest": "spine", "neck": "neck",
    "head_top": "head", "elbow": "upper_arm", "wrist": "forearm", "hand": "hand",
}
#: End Site length of a terminal joint, as a fraction of its incoming bone.
END_SITE_FRACTION = 0.25


def split_side(name: str) -> tuple[str, str]:
    """(base, side suffix) of a joint name: ``"knee_l" -> ("knee", "_l")``."""
    if name[-2:] in ("_l", "_r"):
        return name[:-2], name[-2:]
    return name, ""


@dataclass(frozen=True, eq=False)
class ExportSkeleton:
    """A kinematic tree with rest offsets, parents before children.

    Attributes
    ----------
    joints : tuple of str
        Joint names (``_l``/``_r`` sides; zero-length junction joints have CMU names
        such as ``hipjoint_l``, ``lowerback``, ``lowerneck``, ``collar_l``).
    parents : tuple of int
        Parent index, -1 for the root (the pelvis).
    kinds : tuple of str
        ``"hub"`` (oriented by several children: pelvis from the hips, chest from the
        shoulders), ``"aim"`` (points its one child), ``"virtual"`` (zero length,
        points the bone leaving a hub), ``"end"`` (no child; an End Site in BVH).
    targets : tuple of int
        The child a ``"virtual"`` or ``"aim"`` joint points at, else -1.
    offsets : (j, 3) float64
        Rest offset from the parent, world axes (+Z up), metres.
    end_offsets : (j, 3) float64
        End Site offset of ``"end"`` joints (zeros for the others), metres.
    source : tuple of str or None
        The estimated joint each joint sits on (a virtual joint sits on its hub).
    """

    joints: tuple
    parents: tuple
    kinds: tuple
    targets: tuple
    offsets: np.ndarray
    end_offsets: np.ndarray
    source: tuple

    @property
    def n_joints(self) -> int:
        return len(self.joints)

    def index(self, name: str) -> int:
        return self.joints.index(name)

    def children(self, j: int) -> list[int]:
        return [c for c, p in enumerate(self.parents) if p == j]

    def rest_direction(self, child: int) -> np.ndarray:
        """Unit rest direction of ``child``'s offset (T-pose default when it is zero)."""
        off = self.offsets[child]
        n = np.linalg.norm(off)
        if n > 0:
            return off / n
        return np.asarray(REST_DIRECTIONS.get(split_side(self.joints[child])[0], (0, 0, 1)), float)


def build_tree(names) -> tuple[list[str], list[int], list[str], list[int], list]:
    """Joint order, parents, kinds, aim targets and sources for the estimated ``names``.

    Parameters
    ----------
    names : iterable of str
        Estimated joints with ``_l``/``_r`` sides; must include ``pelvis``.

    Returns
    -------
    joints, parents, kinds, targets, sources : lists
        As the fields of :class:`ExportSkeleton` (no offsets yet).

    Raises
    ------
    ExportError
        Without a ``pelvis`` (the root).
    """
    present = set(names)
    if "pelvis" not in present:
        raise ExportError("the estimate has no 'pelvis' joint (the root of every export)")

    def real_parent(name: str) -> str | None:
        base, side = split_side(name)
        while base in CANONICAL_PARENT:
            base = CANONICAL_PARENT[base]
            cand = base if base in ("pelvis", "chest", "neck", "head_top") else base + side
            if cand in present:
                return cand
        return None

    known = [n for n in names if n == "pelvis" or split_side(n)[0] in CANONICAL_PARENT]
    kids: dict[str, list[str]] = {n: [] for n in known}
    for n in known:
        if n != "pelvis":
            p = real_parent(n)
            if p is not None:
                kids[p].append(n)
    order_key = ["hip_l", "hip_r", "chest", "neck", "head_top", "shoulder_l", "shoulder_r"]
    joints, parents, kinds, targets, sources = [], [], [], [], []

    def add(name, parent, kind, source):
        joints.append(name)
        parents.append(parent)
        kinds.append(kind)
        targets.append(-1)
        sources.append(source)
        return len(joints) - 1

    def visit(name: str, parent: int):
        ch = sorted(kids[name], key=lambda c: (order_key.index(c) if c in order_key else 99, c))
        kind = "hub" if len(ch) >= 2 else ("aim" if ch else "end")
        j = add(name, parent, kind, name)
        for c in ch:
            if kind == "hub":
                base, side = split_side(c)
                v = add(VIRTUAL_NAMES.get(base, base + "_base") + side, j, "virtual", name)
                targets[v] = visit(c, v)
            else:
                targets[j] = visit(c, j)
        return j

    visit("pelvis", -1)
    return joints, parents, kinds, targets, sources


def _body_length(base: str, body) -> float | None:
    """A fitted body's length of the bone ending at ``base``, if it has one (metres)."""
    if base in BODY_BONES and BODY_BONES[base] in body:
        return float(body[BODY_BONES[base]])
    # the hips and shoulders sit half a width to the side and a drop below their junction
    width, drop = {"hip": ("pelvis_width", "pelvis_drop"),
                   "shoulder": ("shoulder_width", "shoulder_drop")}.get(base, (None, None))
    if width in body:
        return float(np.hypot(body[width] / 2.0, body.get(drop, 0.0)))
    return None


def bone_lengths(motion: JointMotion, joints, parents, sources, *, body=None) -> np.ndarray:
    """Length (m) of the bone ending at each joint: the body record's, else a median.

    Parameters
    ----------
    motion : JointMotion
    joints, parents, sources : sequences
        From :func:`build_tree`.
    body : mapping, optional
        A fitted body's bone lengths ``{name: metres}`` (names of :data:`BODY_BONES`,
        and ``pelvis_width``/``pelvis_drop``, ``shoulder_width``/``shoulder_drop``
        for the bones from the pelvis to the hips and from the chest to the shoulders).

    Returns
    -------
    (j,) float64
        0 for the root and the zero-length junction joints; the median over frames
        of the estimated parent-to-joint distance otherwise (robust to a few bad
        frames; a fitted body's length when it has one).
    """
    out = np.zeros(len(joints))
    pos = motion.positions
    for j, name in enumerate(joints):
        p = parents[j]
        if p < 0 or sources[j] == sources[p]:
            continue
        length = _body_length(split_side(name)[0], body or {})
        if length is None:
            d = np.linalg.norm(pos[:, motion.index(sources[j])] - pos[:, motion.index(sources[p])], axis=1)
            d = d[np.isfinite(d)]
            if d.size == 0:
                raise ExportError(f"{motion.source}: no frame has both {sources[p]} and {name}")
            length = float(np.median(d))
        out[j] = length
    return out
