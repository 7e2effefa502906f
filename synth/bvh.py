"""Reading BVH motion files and their forward kinematics.

A BVH file is a joint hierarchy (``ROOT``/``JOINT`` with ``OFFSET`` and ``CHANNELS``,
``End Site`` leaves) followed by ``MOTION`` frames. Rotation channels compose in the
order they are listed (``Zrotation Xrotation Yrotation`` means ``Rz @ Rx @ Ry``);
position channels are added to the joint's offset. Positions stay in the file's units
and axes (CMU: +Y up, 1 unit = 0.056444 m); :mod:`synth.retarget` maps them onto the rig.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from volcap.io.atomic import atomic_write_text

__all__ = ["Motion", "read_bvh", "write_bvh", "parse_frame_range"]

_AXES = {"x": 0, "y": 1, "z": 2}
_CHANNEL_RE = re.compile(r"^([XYZ])(position|rotation)$", re.IGNORECASE)
#: Deepest joint hierarchy read (a human skeleton is about 10 deep; CMU files 8).
MAX_DEPTH = 200


@dataclass(frozen=True, eq=False)
class Motion:
    """A parsed BVH clip.

    Attributes
    ----------
    joints : tuple of str
        Joint names, parents before children. End sites are included, named
        ``<parent>_End`` (``end_site`` is True for them; they have no channels).
    parents : tuple of int
        Parent joint index, -1 for the root.
    offsets : (j, 3) float64
        Rest offset of each joint from its parent, file units.
    channels : tuple of tuple of str
        Channel names of each joint, in file order (e.g. ``("Zrotation", "Yrotation",
        "Xrotation")``); empty for end sites.
    end_site : tuple of bool
    frames : (f, c) float64
        Channel values per frame (rotations in degrees), columns in joint order.
    frame_time : float
        Seconds per frame.
    source : str
        File the motion was read from.
    """

    joints: tuple
    parents: tuple
    offsets: np.ndarray
    channels: tuple
    end_site: tuple
    frames: np.ndarray
    frame_time: float
    source: str = ""

    @property
    def n_frames(self) -> int:
        return int(self.frames.shape[0])

    def joint_index(self, name: str) -> int:
        try:
            return self.joints.index(name)
        except ValueError:
            raise KeyError(f"{self.source}: no joint {name!r}") from None

    def channel_columns(self) -> list[range]:
        """Column range of each joint's channels in :attr:`frames`."""
        out, c = [], 0
        for ch in self.channels:
            out.append(range(c, c + len(ch)))
            c += len(ch)
        return out

    def fk(self, frame: int) -> tuple[np.ndarray, np.ndarray]:
        """World positions (j, 3) and rotations (j, 3, 3) of every joint at ``frame``.

        In the file's units and axes. ``rotations[j]`` maps joint ``j``'s local offsets
        (of its children) to world; a child's position is
        ``positions[j] + rotations[j] @ (offset_child + translation_child)``.
        """
        if not -self.n_frames <= frame < self.n_frames:
            raise IndexError(f"{self.source}: frame {frame} out of range (0..{self.n_frames - 1})")
        values = self.frames[frame]
        plan = self._plan
        nj = len(self.joints)
        local = np.broadcast_to(np.eye(3), (nj, 3, 3)).copy()
        for order, joints, cols in plan["rotations"]:   # one scipy call per channel order
            local[joints] = Rotation.from_euler(order, values[cols], degrees=True).as_matrix()
        trans = self.offsets.copy()
        for j, axis, c in plan["positions"]:
            trans[j, axis] += values[c]
        pos = np.zeros((nj, 3))
        rot = np.zeros((nj, 3, 3))
        for j, p in enumerate(self.parents):
            if p < 0:
                pos[j] = trans[j]
                rot[j] = local[j]
            else:
                pos[j] = pos[p] + rot[p] @ trans[j]
                rot[j] = rot[p] @ local[j]
        return pos, rot

    @cached_property
    def _plan(self):
        """Channel bookkeeping for :meth:`fk`, grouped by rotation order."""
        groups: dict[str, tuple[list, list]] = {}
        positions = []
        for j, (cols, chans) in enumerate(zip(self.channel_columns(), self.channels)):
            order, rcols = "", []
            for c, name in zip(cols, chans):
                if name[1:].lower() == "position":
                    positions.append((j, _AXES[name[0].lower()], c))
                else:
                    order += name[0].upper()
                    rcols.append(c)
            if order:
                g = groups.setdefault(order, ([], []))
                g[0].append(j)
                g[1].append(rcols)
        rotations = [(o, np.array(js), np.array(cs)) for o, (js, cs) in groups.items()]
        return {"rotations": rotations, "positions": positions}

    def frame_indices(self, spec: str | None) -> range:
        """Frames selected by ``START:STOP:STEP`` (see :func:`parse_frame_range`)."""
        return parse_frame_range(spec, self.n_frames)


def parse_frame_range(spec: str | None, n_frames: int) -> range:
    """Parse ``START:STOP:STEP`` (Python slice semantics, each part optional) or ``N``.

    ``None`` or ``""`` selects every frame. Raises ``ValueError`` on malformed text.
    """
    if spec is None or str(spec).strip() == "":
        return range(n_frames)
    text = str(spec).strip()
    parts = text.split(":")
    try:
        if len(parts) == 1:
            i = int(parts[0])
            if not -n_frames <= i < n_frames:
                raise ValueError
            i %= n_frames
            return range(i, i + 1)
        if len(parts) > 3:
            raise ValueError
        vals = [int(p) if p.strip() else None for p in parts]
    except ValueError:
        raise ValueError(f"frames: {text!r} is not START:STOP:STEP within 0..{n_frames - 1}") from None
    if len(vals) == 3 and vals[2] is not None and vals[2] <= 0:
        raise ValueError(f"frames: {text!r}: STEP must be > 0")
    return range(n_frames)[slice(*vals)]


class _Tokens:
    def __init__(self, text: str, source: str):
        self.items = [(tok, n + 1) for n, line in enumerate(text.splitlines()) for tok in line.split()]
        self.i = 0
        self.source = source
        self.lines = text.splitlines()

    def error(self, msg: str, line: int | None = None):
        if line is None:
            line = self.items[min(self.i, len(self.items) - 1)][1] if self.items else 1
        return ValueError(f"{self.source}:{line}: {msg}")

    def next(self, what: str) -> str:
        if self.i >= len(self.items):
            raise self.error(f"unexpected end of file, expected {what}")
        tok = self.items[self.i][0]
        self.i += 1
        return tok

    def expect(self, word: str):
        tok = self.next(repr(word))
        if tok.upper() != word.upper():
            self.i -= 1
            raise self.error(f"expected {word!r}, found {tok!r}")

    def number(self, what: str) -> float:
        tok = self.next(what)
        try:
            value = float(tok)
        except ValueError:
            self.i -= 1
            raise self.error(f"expected a number for {what}, found {tok!r}") from None
        if not math.isfinite(value):
            self.i -= 1
            raise self.error(f"expected a finite number for {what}, found {tok!r}")
        return value

    def count(self, what: str) -> int:
        """A non-negative decimal integer (ASCII digits only)."""
        tok = self.next(what)
        if not (tok.isascii() and tok.isdigit()):
            self.i -= 1
            raise self.error(f"{what}: expected a count, found {tok!r}")
        return int(tok)


def read_bvh(path) -> Motion:
    """Read a BVH file.

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    Motion

    Raises
    ------
    ValueError
        For malformed files, naming the file and line.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise ValueError(f"{path}: cannot read BVH: {exc.strerror}") from None
    tk = _Tokens(text, str(path))
    joints, parents, offsets, channels, ends = [], [], [], [], []

    def parse_joint(name: str, parent: int, end: bool, depth: int = 0):
        if depth > MAX_DEPTH:
            raise tk.error(f"joint {name}: hierarchy nested deeper than {MAX_DEPTH} joints")
        idx = len(joints)
        joints.append(name)
        parents.append(parent)
        ends.append(end)
        tk.expect("{")
        tk.expect("OFFSET")
        offsets.append([tk.number(f"OFFSET of {name}") for _ in range(3)])
        chans: list[str] = []
        if not end:
            tk.expect("CHANNELS")
            for _ in range(tk.count(f"CHANNELS of {name}")):
                c = tk.next(f"channel of {name}")
                if not _CHANNEL_RE.match(c):
                    tk.i -= 1
                    raise tk.error(f"joint {name}: unknown channel {c!r}")
                c = c[0].upper() + c[1:].lower()
                if c in chans:
                    tk.i -= 1
                    raise tk.error(f"joint {name}: channel {c} listed twice")
                chans.append(c)
        channels.append(tuple(chans))
        while True:
            tok = tk.next("'}' or JOINT")
            up = tok.upper()
            if up == "}":
                return
            if end:
                tk.i -= 1
                raise tk.error(f"End Site of {joints[parent]}: expected '}}', found {tok!r}")
            if up == "JOINT":
                parse_joint(tk.next("joint name"), idx, False, depth + 1)
            elif up == "END":
                tk.expect("Site")
                parse_joint(f"{name}_End", idx, True, depth + 1)
            else:
                tk.i -= 1
                raise tk.error(f"joint {name}: expected JOINT, End Site or '}}', found {tok!r}")

    tk.expect("HIERARCHY")
    tk.expect("ROOT")
    parse_joint(tk.next("root name"), -1, False)
    if len(set(joints)) != len(joints):
        dup = sorted({j for j in joints if joints.count(j) > 1})
        raise tk.error(f"duplicate joint names: {', '.join(dup)}")
    tk.expect("MOTION")
    tk.expect("Frames:")
    n_frames = tk.count("Frames")
    tk.expect("Frame")
    tk.expect("Time:")
    frame_time = tk.number("Frame Time")
    if not frame_time > 0:
        raise tk.error(f"Frame Time must be > 0, got {frame_time}")
    n_ch = sum(len(c) for c in channels)
    first_line = tk.items[tk.i][1] if tk.i < len(tk.items) else len(tk.lines) + 1
    rows = [ln for ln in tk.lines[first_line - 1:]]
    data = []
    for k, line in enumerate(rows):
        if not line.strip():
            continue
        try:
            vals = [float(t) for t in line.split()]
        except ValueError:
            raise tk.error("frame values must be numbers", first_line + k) from None
        if not all(math.isfinite(v) for v in vals):
            raise tk.error("frame values must be finite numbers", first_line + k)
        if len(vals) != n_ch:
            raise tk.error(f"frame has {len(vals)} values, expected {n_ch} (one per channel)", first_line + k)
        data.append(vals)
    if len(data) != n_frames:
        raise tk.error(f"header says Frames: {n_frames} but {len(data)} frame lines follow", len(tk.lines))
    frames = np.asarray(data, dtype=np.float64).reshape(n_frames, n_ch)
    return Motion(joints=tuple(joints), parents=tuple(parents), offsets=np.asarray(offsets, float),
                  channels=tuple(channels), end_site=tuple(ends), frames=frames,
                  frame_time=float(frame_time), source=str(path))


def write_bvh(motion: Motion, path) -> None:
    """Write ``motion`` as a BVH file (atomic write)."""

    children = {i: [] for i in range(len(motion.joints))}
    for j, p in enumerate(motion.parents):
        if p >= 0:
            children[p].append(j)
    out = ["HIERARCHY"]

    def emit(j, depth):
        ind = "\t" * depth
        if motion.end_site[j]:
            out.append(f"{ind}End Site")
        else:
            out.append(f"{ind}{'ROOT' if motion.parents[j] < 0 else 'JOINT'} {motion.joints[j]}")
        out.append(ind + "{")
        out.append(f"{ind}\tOFFSET " + " ".join(f"{v:.6f}" for v in motion.offsets[j]))
        if not motion.end_site[j]:
            out.append(f"{ind}\tCHANNELS {len(motion.channels[j])} " + " ".join(motion.channels[j]))
        for c in children[j]:
            emit(c, depth + 1)
        out.append(ind + "}")

    order: list[int] = []

    def visit(j):
        order.append(j)
        for c in children[j]:
            visit(c)

    root = motion.parents.index(-1)
    visit(root)
    emit(root, 0)
    # a file lists channels in depth-first order, which need not be the joint order here
    cols = motion.channel_columns()
    perm = [c for j in order for c in cols[j]]
    out += ["MOTION", f"Frames: {motion.n_frames}", f"Frame Time: {motion.frame_time:.7f}"]
    out += [" ".join(f"{v:.6f}" for v in row) for row in motion.frames[:, perm]]
    atomic_write_text(path, "\n".join(out) + "\n")


def default_bvh() -> Path:
    """The CMU trial shipped with the toolkit (131_01, "Start Walk Stop"; synth/motion/README.md)."""
    return Path(__file__).resolve().parent / "motion" / "131_01.bvh"
