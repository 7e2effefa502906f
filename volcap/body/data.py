"""What the body fit sees of one frame: hull samples, signed distance, labelled skeleton.

The fit (:mod:`volcap.body.fit`) compares the body model with the visual hull
(section 2.1) and with the skeleton branches labelled by the MGDB match (2.3.2c).
This module turns a frame's :class:`volcap.skeleton.skeletonize.Skeleton`, branch
graph and labels into plain arrays: a subsample of hull voxel centres and of
skeleton points, each with the label of its branch, and an inside-distance lookup.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from volcap.body.skeleton import BONE_NAMES, JOINTS
from volcap.labels import LABELS

__all__ = ["FrameData", "GroupedData", "frame_data", "allowed_bones", "signed_inside", "PART_BONES"]

#: Ground-truth part -> bones of the body model that stand for it. The torso takes
#: the spine and the hip and shoulder girdles.
PART_BONES: dict[str, tuple[str, ...]] = {
    "head": ("neck", "head"), "torso": ("spine", "pelvis_l", "pelvis_r", "clavicle_l", "clavicle_r"),
    **{f"upper_arm_{s}": (f"upper_arm_{s}",) for s in "lr"},
    **{f"lower_arm_{s}": (f"forearm_{s}",) for s in "lr"},
    **{f"hand_{s}": (f"hand_{s}",) for s in "lr"},
    **{f"upper_leg_{s}": (f"thigh_{s}",) for s in "lr"},
    **{f"lower_leg_{s}": (f"shin_{s}",) for s in "lr"},
    **{f"foot_{s}": (f"foot_{s}",) for s in "lr"},
}
_BONE = {b: j - 1 for j, b in enumerate(BONE_NAMES) if j}
N_BONES = len(JOINTS) - 1

#: Where a limb branch starts inside the trunk (section 2.3.1: it owns trunk voxels
#: near its junction), so its label also admits the girdle bone on its side.
_LIMB_ROOT = {"ARM": "clavicle", "LOWARM": None, "LEG": "pelvis"}


def allowed_bones(label: str, sides: dict[str, str]) -> np.ndarray:
    """(19,) bool: the bones a voxel or skeleton point of branch label ``label`` may belong to.

    Parameters
    ----------
    label : str
        A Table 1 label (``ARM_A``, ``BODY_LEGS``, ``UNLABELED``, ...).
    sides : dict
        ``{"ARM_A": "l", "ARM_B": "r", "LEG_A": ..., "LEG_B": ...}``: which side each
        A/B limb instance is, in the hypothesis being fitted.

    Returns
    -------
    ndarray (19,) bool
        Merged labels allow the union of the parts they cover; unlabelled or unknown
        labels allow every bone.
    """
    out = np.zeros(N_BONES, bool)
    lab = LABELS.get(label)
    if lab is None or not lab.covers:
        out[:] = True
        return out
    parts = set(lab.covers)
    base, _, letter = label.rpartition("_")
    if letter in ("A", "B") and lab.limbs:
        kind = "ARM" if "ARM" in base else "LEG"
        side = sides.get(f"{kind}_{letter}", "l")
        parts = {p for p in parts if p.endswith(f"_{side}")} or parts
        root = _LIMB_ROOT.get(base)
        if root:
            out[_BONE[f"{root}_{side}"]] = True
    for p in parts:
        for b in PART_BONES.get(p, ()):
            out[_BONE[b]] = True
    if label == "HEAD":
        out[_BONE["spine"]] = True  # the head branch starts at the arms' junction
    return out


@dataclass(frozen=True, eq=False)
class FrameData:
    """One frame as the body fit sees it.

    Attributes
    ----------
    voxels : ndarray (n, 3)
        Subsampled hull voxel centres, metres.
    voxel_label : ndarray (n,) of int
        Index into ``labels`` of the branch owning each voxel.
    skel : ndarray (m, 3)
        Subsampled skeleton points of labelled branches, metres.
    skel_label : ndarray (m,) of int
    labels : tuple of str
        The label of every index (``UNLABELED`` included).
    inside_m : ndarray (nx, ny, nz)
        Distance of each hull voxel centre to the hull's outside, metres (0 outside).
    origin, pitch : ndarray (3,), float
        The grid of ``inside_m``.
    all_voxels : ndarray (k, 3)
        Every hull voxel centre (for radii and the outside distance).
    """

    voxels: np.ndarray
    voxel_label: np.ndarray
    skel: np.ndarray
    skel_label: np.ndarray
    labels: tuple
    inside_m: np.ndarray
    origin: np.ndarray
    pitch: float
    all_voxels: np.ndarray

    @cached_property
    def grouped(self) -> "GroupedData":
        """The arrays of the compiled fit, built once per frame (:class:`GroupedData`)."""
        n = len(self.labels)
        vox, vstart = _group_by_code(self.voxels, self.voxel_label, n)
        skel, kstart = _group_by_code(self.skel, self.skel_label, n)
        vsorted = np.ascontiguousarray(vox[np.argsort(vox[:, 0], kind="stable")])
        return GroupedData(vox, vstart, skel, kstart, vsorted,
                           np.ascontiguousarray(self.inside_m, float),
                           np.asarray(self.origin, float).reshape(3))

    def allowed(self, sides: dict[str, str]) -> tuple[np.ndarray, np.ndarray]:
        """(n, 19) and (m, 19) bool: bones each voxel and skeleton point may belong to."""
        table = np.stack([allowed_bones(lab, sides) for lab in self.labels])
        return table[self.voxel_label], table[self.skel_label]


@dataclass(frozen=True, eq=False)
class GroupedData:
    """A frame's fit arrays as the compiled fit takes them.

    Attributes
    ----------
    voxels, skel : ndarray (n, 3), (m, 3)
        :attr:`FrameData.voxels` and :attr:`FrameData.skel` reordered by label code.
    vstart, kstart : ndarray (len(labels) + 1,) of int
        Code ``c`` owns rows ``start[c]:start[c + 1]``.
    vsorted : ndarray (n, 3)
        The voxels sorted by x (for nearest-voxel searches).
    inside_m, origin
        :attr:`FrameData.inside_m` (C-contiguous float64) and its origin.
    """

    voxels: np.ndarray
    vstart: np.ndarray
    skel: np.ndarray
    kstart: np.ndarray
    vsorted: np.ndarray
    inside_m: np.ndarray
    origin: np.ndarray


def _group_by_code(points: np.ndarray, codes: np.ndarray, n_codes: int):
    """Points reordered by label code (stable) and where each code's run starts."""
    codes = np.asarray(codes, np.int64).reshape(-1)
    order = np.argsort(codes, kind="stable")
    start = np.searchsorted(codes[order], np.arange(n_codes + 1)).astype(np.int64)
    return np.ascontiguousarray(np.asarray(points, float).reshape(-1, 3)[order]), start


def frame_data(skeleton, graph, labels: dict | None, *, n_voxels: int = 400,
               n_skeleton: int = 150, seed: int = 0) -> FrameData:
    """Arrays for the body fit from a frame's skeleton, branch graph and labels.

    Parameters
    ----------
    skeleton : volcap.skeleton.skeletonize.Skeleton
        Its ``volume`` (the cleaned hull), ``sqdist`` and ``owner``.
    graph : networkx.Graph
        Branch graph (node = branch id, ``points_m``).
    labels : dict or None
        Branch id -> Table 1 label (None: nothing labelled).
    n_voxels, n_skeleton : int
        How many hull voxels and skeleton points to keep (uniform random subsample,
        ``seed``): the fit's cost grows linearly with them.

    Returns
    -------
    FrameData
    """
    labels = labels or {}
    vol = skeleton.volume
    occ = vol.occupancy
    pitch = float(vol.pitch)
    origin = np.asarray(vol.origin, float)
    # origin + np.argwhere(occ) * pitch, the same numbers: per axis a table of the
    # centres (origin + i * pitch) indexed by the split C-order flat index
    flat = np.flatnonzero(occ)
    _, ny, nz = occ.shape
    i, rest = np.divmod(flat, ny * nz)
    axes = (origin[a] + np.arange(n) * pitch for a, n in enumerate(occ.shape))
    centres = np.stack([t[q] for t, q in zip(axes, (i, *np.divmod(rest, nz)))], axis=1)
    names = ["UNLABELED"] + sorted({str(v) for v in labels.values()} - {"UNLABELED"})
    code = {n: i for i, n in enumerate(names)}
    rng = np.random.default_rng(seed)
    pick = rng.choice(len(centres), size=min(n_voxels, len(centres)), replace=False) \
        if len(centres) else np.zeros(0, np.int64)
    owner = np.asarray(skeleton.owner).reshape(-1)[flat[pick]].astype(np.int64)
    # branch id -> label code as a lookup table (owner -1: no branch, code 0)
    top = int(max([int(owner.max()) if len(owner) else -1] + [int(b) for b in labels])) + 2
    lut = np.zeros(top, np.int64)
    for b, lab in labels.items():
        if int(b) >= 0:
            lut[int(b)] = code.get(str(lab), 0)
    vl = lut[np.where(owner >= 0, owner, top - 1)]
    sk, sl = [], []
    for n, d in graph.nodes(data=True):
        lab = str(labels.get(n, "UNLABELED"))
        if lab == "UNLABELED":
            continue
        pts = np.asarray(d.get("points_m", np.zeros((0, 3))), float).reshape(-1, 3)
        sk.append(pts)
        sl.append(np.full(len(pts), code[lab], np.int64))
    skel = np.concatenate(sk) if sk else np.zeros((0, 3))
    skl = np.concatenate(sl) if sl else np.zeros(0, np.int64)
    if len(skel) > n_skeleton:
        keep = np.sort(rng.choice(len(skel), size=n_skeleton, replace=False))
        skel, skl = skel[keep], skl[keep]
    # same values as sqrt(float(sqdist)) * pitch, without the float copy of the grid
    inside = np.sqrt(skeleton.sqdist, dtype=np.float64)
    inside *= pitch
    return FrameData(centres[pick], vl, skel, skl, tuple(names), inside, origin, pitch, centres)


def signed_inside(data: FrameData, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Signed distance to the hull surface (inside > 0) and its gradient, at ``points``.

    Inside, the hull's distance transform at the nearest voxel minus half a voxel
    (centre to surface); outside, minus the distance to the nearest subsampled hull
    voxel. The gradient is a central difference on the grid inside and the
    direction away from that voxel outside.

    Returns
    -------
    s : ndarray (n,)
        Metres.
    grad : ndarray (n, 3)
    """
    p = np.asarray(points, float).reshape(-1, 3)
    g = data.inside_m
    shape = np.array(g.shape)
    ijk = np.rint((p - data.origin) / data.pitch).astype(np.int64)
    inb = np.all((ijk >= 1) & (ijk < shape - 1), axis=1)
    s = np.zeros(len(p))
    grad = np.zeros((len(p), 3))
    ii = ijk[inb]
    val = g[ii[:, 0], ii[:, 1], ii[:, 2]]
    inside = np.zeros(len(p), bool)
    inside[inb] = val > 0
    if inb.any():
        for ax in range(3):
            e = np.zeros(3, np.int64)
            e[ax] = 1
            hi, lo = ii + e, ii - e
            grad[inb, ax] = (g[hi[:, 0], hi[:, 1], hi[:, 2]] - g[lo[:, 0], lo[:, 1], lo[:, 2]]) \
                / (2 * data.pitch)
        s[inb] = val - 0.5 * data.pitch
    out = ~inside
    if out.any() and len(data.voxels):
        q = p[out]
        d = q[:, None, :] - data.voxels[None, :, :]
        dist2 = np.einsum("ijk,ijk->ij", d, d)
        k = np.argmin(dist2, axis=1)
        dist = np.sqrt(dist2[np.arange(len(q)), k])
        s[out] = -dist
        dirn = d[np.arange(len(q)), k] / np.maximum(dist, 1e-9)[:, None]
        grad[out] = -dirn
    return s, grad
