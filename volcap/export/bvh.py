"""BVH export of an estimated motion: HIERARCHY from the bone lengths, MOTION from rotations.

BVH (Biovision hierarchy) has no comments, so what the file cannot say (frames that
were interpolated, limb sides that were not decided) goes to a side file
``OUT.bvh.gaps.txt``. Joint names follow one of three tables: ``ours`` (the
estimate's names), ``cmu-3dsmax`` and ``cmu-motionbuilder`` (the two CMU BVH
releases, which retargeting tools and :mod:`synth.retarget` recognise).

Axes: ``up="y"`` (default, the BVH convention: +Y up, the performer facing +Z, the
performer's left +X) maps world ``(x, y, z)`` to ``(x, z, -y)``; ``up="z"`` keeps
world axes. Units: metres or centimetres. Rotation channels are
``Zrotation Xrotation Yrotation`` (the matrix ``Rz @ Rx @ Ry``, degrees).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from volcap.export.ik import SkeletonMotion
from volcap.export.motion import ExportError
from volcap.io.atomic import atomic_write_text

__all__ = ["NAMINGS", "UNITS", "AXES", "export_names", "write_bvh", "gaps_text", "axes_matrix"]

#: Metres per output unit.
UNITS = {"m": 1.0, "cm": 0.01}
#: World (+Z up) -> output axes.
AXES = {"y": np.array([[1.0, 0, 0], [0, 0, 1.0], [0, -1.0, 0]]), "z": np.eye(3)}


def _sided(table: dict) -> dict:
    out = {}
    for key, value in table.items():
        for x, S, s in (("l", "Left", "L"), ("r", "Right", "R")):
            def sub(t):
                return t.replace("{S}", S).replace("{s}", s)
            k = key.replace("{x}", x)
            out[k] = (tuple(sub(v) for v in value) if isinstance(value, tuple)
                      else None if value is None else sub(value))
    return out


# Internal joint -> exported name. A tuple splits the bone to the joint evenly into
# joints that do not rotate, the last one being the joint (the CMU spine and neck have
# several bones where the estimate has one: each then follows the estimated bone).
# None: the terminal point is the parent's End Site (the CMU head's "Head_End").
# "*_noparent" entries name a terminal joint when the optional joint above it (ankle,
# wrist) is absent, so the bone keeps the name retargeting tools expect.
_CMU_3DSMAX = _sided({
    "pelvis": "Hips", "hipjoint_{x}": "{s}HipJoint", "hip_{x}": "{S}Hip", "knee_{x}": "{S}Knee",
    "ankle_{x}": "{S}Ankle", "foot_{x}": "{S}Toe", "foot_{x}_noparent": "{S}Ankle",
    "lowerback": "lowerback", "chest": ("Chest", "Chest2"), "lowerneck": "lowerneck",
    "neck": ("Neck", "Head"), "head_top": None, "collar_{x}": "{S}Collar", "shoulder_{x}": "{S}Shoulder",
    "elbow_{x}": "{S}Elbow", "wrist_{x}": "{S}Wrist", "hand_{x}": "{s}Fingers",
    "hand_{x}_noparent": "{S}Wrist",
})
_CMU_MB = _sided({
    "pelvis": "Hips", "hipjoint_{x}": "{s}HipJoint", "hip_{x}": "{S}UpLeg", "knee_{x}": "{S}Leg",
    "ankle_{x}": "{S}Foot", "foot_{x}": "{S}ToeBase", "foot_{x}_noparent": "{S}Foot",
    "lowerback": "LowerBack", "chest": ("Spine", "Spine1", "Spine2"), "lowerneck": "Neck",
    "neck": ("Neck1", "Head"), "head_top": None, "collar_{x}": "{S}Shoulder", "shoulder_{x}": "{S}Arm",
    "elbow_{x}": "{S}ForeArm", "wrist_{x}": "{S}Hand", "hand_{x}": "{S}FingerBase",
    "hand_{x}_noparent": "{S}Hand",
})
NAMINGS = {"ours": {}, "cmu-3dsmax": _CMU_3DSMAX, "cmu-motionbuilder": _CMU_MB}
_OPTIONAL_ABOVE = {"foot": "ankle", "hand": "wrist"}


def export_names(joints, naming: str) -> list[tuple]:
    """Exported name(s) of every joint under ``naming`` (a tuple per joint).

    Parameters
    ----------
    joints : sequence of str
        :attr:`volcap.export.skeleton.ExportSkeleton.joints`.
    naming : {"ours", "cmu-3dsmax", "cmu-motionbuilder"}

    Returns
    -------
    list of tuple of str
        One name, or several when the table splits the bone (CMU spines), or ``(None,)``
        when the joint is written as its parent's End Site.
    """
    if naming not in NAMINGS:
        raise ExportError(f"naming: {naming!r} is not one of {', '.join(NAMINGS)}")
    table = NAMINGS[naming]
    present = set(joints)
    out = []
    for name in joints:
        base, side = name[:-2], name[-2:]
        key = name
        if base in _OPTIONAL_ABOVE and _OPTIONAL_ABOVE[base] + side not in present:
            key = name + "_noparent"
        value = table.get(key, table.get(name, name))
        out.append(value if isinstance(value, tuple) else (value,))
    return out


def axes_matrix(up: str) -> np.ndarray:
    if up not in AXES:
        raise ExportError(f"up: {up!r} is not one of {', '.join(AXES)}")
    return AXES[up]


def _euler_zxy(matrices: np.ndarray) -> np.ndarray:
    """(f, 3) Z, X, Y degrees of (f, 3, 3) rotations, unwrapped along frames."""
    e = Rotation.from_matrix(matrices).as_euler("ZXY", degrees=True)
    return np.degrees(np.unwrap(np.radians(e), axis=0))


def write_bvh(sm: SkeletonMotion, path, *, naming: str = "ours", units: str = "m",
              up: str = "y") -> Path:
    """Write ``sm`` as a BVH file and its side file ``<path>.gaps.txt`` (atomic writes).

    Parameters
    ----------
    sm : SkeletonMotion
        From :func:`volcap.export.ik.solve_skeleton`.
    path : str or Path
    naming : {"ours", "cmu-3dsmax", "cmu-motionbuilder"}
    units : {"m", "cm"}
    up : {"y", "z"}

    Returns
    -------
    Path
        The side file written (gaps, sides, units and axes in words).

    References
    ----------
    Paper section 2.4 (the joints exported); docs/formats.md, *Exports*.
    """
    if units not in UNITS:
        raise ExportError(f"units: {units!r} is not one of {', '.join(UNITS)}")
    a = axes_matrix(up)
    scale = 1.0 / UNITS[units]
    sk = sm.skeleton
    names = export_names(sk.joints, naming)
    flat = [n for group in names for n in group if n is not None]
    if len(set(flat)) != len(flat):
        raise ExportError(f"naming {naming}: two joints would share a name")
    local = np.einsum("ab,fjbc,dc->fjad", a, sm.rotations, a)   # A L A^T
    lines = ["HIERARCHY"]
    order: list[int] = []   # joints with channels, in file order

    def joint(name: str, off, depth: int, root: bool = False):
        ind = "\t" * depth
        chans = "6 Xposition Yposition Zposition" if root else "3"
        lines.extend([f"{ind}{'ROOT' if root else 'JOINT'} {name}", ind + "{",
                      f"{ind}\tOFFSET " + " ".join(f"{v:.6f}" for v in off),
                      f"{ind}\tCHANNELS {chans} Zrotation Xrotation Yrotation"])

    def end_site(off, depth: int):
        ind = "\t" * depth
        lines.extend([f"{ind}End Site", ind + "{",
                      f"{ind}\tOFFSET " + " ".join(f"{v:.6f}" for v in off), ind + "}"])

    def emit(j: int, depth: int):
        group = names[j]
        off = scale * (a @ sk.offsets[j])
        if group == (None,):            # a terminal point that the table makes an End Site
            end_site(off, depth)
            return
        # the bone to this joint split evenly by joints that do not rotate (CMU spines)
        for k, name in enumerate(group):
            joint(name, off / len(group), depth + k, root=sk.parents[j] < 0)
            order.append(j if k == len(group) - 1 else -1)
        inner = depth + len(group) - 1
        kids = sk.children(j)
        if not kids:
            end_site(scale * (a @ sk.end_offsets[j]), inner + 1)
        for c in kids:
            emit(c, inner + 1)
        for k in range(len(group) - 1, -1, -1):
            lines.append("\t" * (depth + k) + "}")

    emit(0, 0)
    f = sm.rotations.shape[0]
    cols = []
    for j in order:
        if j == 0:
            cols.append(scale * sm.root_positions @ a.T)
        cols.append(np.zeros((f, 3)) if j < 0 else _euler_zxy(local[:, j]))
    values = np.concatenate(cols, axis=1)
    lines += ["MOTION", f"Frames: {f}", f"Frame Time: {1.0 / sm.motion.fps:.7f}"]
    lines += [" ".join(f"{v:.6f}" for v in row) for row in values]
    path = Path(path)
    atomic_write_text(path, "\n".join(lines) + "\n")
    side = path.with_name(path.name + ".gaps.txt")
    atomic_write_text(side, gaps_text(sm, f"{path.name}: naming {naming}, units {units}, +{up.upper()} up"))
    return side


def gaps_text(sm: SkeletonMotion, header: str) -> str:
    """The side file of an export: what the motion file cannot say.

    Parameters
    ----------
    sm : SkeletonMotion
    header : str
        First line (file, naming, units, axes).

    Returns
    -------
    str
        Source, where the rotations come from (body fit or IK), frame grid, sides, then one ``frame<TAB>reason`` line per
        interpolated row (or ``no gaps``).
    """
    m = sm.motion
    out = [header, f"source: {m.source or '-'}", f"rotations: {sm.describe()}",
           f"rows: {m.n_frames} (capture frames {int(m.frames[0])}..{int(m.frames[-1])}"
           f" step {int(m.frames[1] - m.frames[0]) if m.n_frames > 1 else 1}), {m.fps:g} rows per second"]
    if not m.sides_known:
        out.append("sides: UNKNOWN - the estimate named limbs A/B; A was exported as left, B as right")
    gaps = sm.gaps()
    out.append(f"gaps: {len(gaps)} rows interpolated (slerp of rotations, linear root position)"
               if gaps else "gaps: none")
    out += [f"{fr}\t{why}" for fr, why in gaps]
    return "\n".join(out) + "\n"
