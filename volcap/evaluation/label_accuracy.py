"""Part-label accuracy: does a skeleton voxel's predicted label cover the true part there.

The part-label metric of ``volcap eval`` (paper section 3.2, Table 1: composite
labels count as covering their parts); in the evaluation stage it is called by
:mod:`volcap.evaluation.metrics`, which re-exports it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from scipy.spatial import cKDTree

from volcap.labels import LABELS

__all__ = ["NEAREST_PART_VOXELS", "junction_zone_mask", "label_counts", "branch_label_counts"]

#: Skeleton voxels outside the GT volume take the part of the nearest GT voxel
#: within this many voxels (hull excess is at most 2-4 voxels deep at 2 cm).
NEAREST_PART_VOXELS = 3.0

def junction_zone_mask(points: np.ndarray, junctions: Sequence[Mapping] | None) -> np.ndarray:
    """True for points inside a junction's maximal inscribed ball.

    Where branches meet, the skeleton runs through the junction's maximal ball (a
    limb branch starts at a junction inside the trunk): those voxels belong to the
    junction, not to any one branch, and the paper draws them white (section 3.2).
    ``junctions``: RESULT.json records with ``position`` (metres) and ``radius_m``.
    """
    inside = np.zeros(len(points), bool)
    for j in junctions or ():
        c = np.asarray(j["position"], float)
        inside |= np.linalg.norm(points - c, axis=1) <= float(j["radius_m"])
    return inside


def label_counts(branches: Sequence[Mapping], gt_volume, gt_parts: np.ndarray,
                 part_names: Sequence[str], *, junctions: Sequence[Mapping] | None = None,
                 _branch_out: list | None = None) -> tuple[int, int, int]:
    """Count skeleton voxels whose predicted label covers the ground-truth part there.

    Every point of every branch (``points_m``) is looked up in the GT part array. A
    point outside the GT body (hull excess, at most a few voxels deep) takes the part
    of the nearest GT voxel within :data:`NEAREST_PART_VOXELS` voxels; beyond that it is
    *unknown* and left out of the total. ``UNLABELED`` and unknown labels cover nothing.
    With ``junctions``, points inside a junction's maximal ball are not scored
    (:func:`junction_zone_mask`).

    Parameters
    ----------
    branches : sequence of mapping
        RESULT.json branches: ``label`` and ``points_m`` ((n, 3) metres).
    gt_volume : volcap.volume.Volume
        Ground-truth lattice (origin, pitch); occupancy marks the body.
    gt_parts : int ndarray, same shape as ``gt_volume.occupancy``
        Index into ``part_names`` per voxel, ``-1`` outside the body.
    part_names : sequence of str

    Returns
    -------
    (correct, total, unknown) : int
    """
    parts = np.asarray(gt_parts)
    if parts.shape != gt_volume.shape:
        raise ValueError(f"gt parts: shape {parts.shape} differs from the GT volume's "
                         f"{gt_volume.shape}")
    inside = gt_volume.occupancy & (parts >= 0)
    inside_idx = np.argwhere(inside)
    tree = None
    branch_out = _branch_out
    correct = total = unknown = 0
    names = list(part_names)
    for b in branches:
        pts = np.asarray(b.get("points_m") or [], dtype=np.float64).reshape(-1, 3)
        if junctions:
            pts = pts[~junction_zone_mask(pts, junctions)]
        if len(pts) == 0:
            continue
        covers = LABELS[b.get("label")].covers if b.get("label") in LABELS else frozenset()
        ijk = gt_volume.world_to_index(pts)
        in_grid = np.all((ijk >= 0) & (ijk < np.array(gt_volume.shape)), axis=1)
        part = np.full(len(pts), -1, dtype=np.int64)
        g = ijk[in_grid]
        hit = inside[g[:, 0], g[:, 1], g[:, 2]]
        part[np.flatnonzero(in_grid)[hit]] = parts[g[hit, 0], g[hit, 1], g[hit, 2]]
        miss = np.flatnonzero(part < 0)
        if len(miss) and len(inside_idx):
            if tree is None:
                tree = cKDTree(inside_idx)
            d, j = tree.query(ijk[miss], distance_upper_bound=NEAREST_PART_VOXELS + 1e-9)
            ok = np.isfinite(d)
            near = inside_idx[j[ok]]
            part[miss[ok]] = parts[near[:, 0], near[:, 1], near[:, 2]]
        known = part >= 0
        unknown += int(np.count_nonzero(~known))
        total += int(np.count_nonzero(known))
        kp = part[known]
        if len(kp) and kp.max() >= len(names):
            raise ValueError(f"gt parts: part index {kp.max()} but only {len(names)} part names")
        covered = np.array([n in covers for n in names] or [False])
        correct += int(np.count_nonzero(covered[kp]))
        if branch_out is not None and len(kp):
            branch_out.append(bool(covered[np.bincount(kp).argmax()]))
    return correct, total, unknown


def branch_label_counts(branches: Sequence[Mapping], gt_volume, gt_parts: np.ndarray,
                        part_names: Sequence[str]) -> tuple[int, int]:
    """Branches whose label covers the majority GT part of their voxels: ``(correct, total)``.

    A coarser companion of :func:`label_counts`: a limb branch starts at a junction
    inside the trunk, so even a correctly labelled arm has its first few voxels in the
    torso; per branch, the majority part decides. Branches with no known voxel are not
    counted. Parameters as :func:`label_counts`.
    """
    out: list[bool] = []
    label_counts(branches, gt_volume, gt_parts, part_names, _branch_out=out)
    return sum(out), len(out)
