"""Label skeleton branches from per-voxel ground-truth body parts.

Section 2.3.2b builds the MGDB from captured and CAD volumes whose branches are
labelled with body parts. For CAD (synthetic) data the labelling needs no person:
every hull voxel belongs to the branch that owns it (``Skeleton.owner``) and to the
ground-truth part of the body at that point, so each branch's label follows from
the parts it covers (:func:`volcap.labels.covered_parts`,
:func:`volcap.labels.label_for_parts`). The same labels give a synthetic frame its
ground-truth topology class.
"""

from __future__ import annotations

from collections import Counter

import numpy as np
from scipy.spatial import cKDTree

from volcap.labels import covered_parts, label_for_parts, label_side, topology_signature
from volcap.volume import Volume

__all__ = ["hull_parts", "branch_part_counts", "ground_truth_labels", "ground_truth_topology"]


def hull_parts(hull: Volume, gt: Volume, gt_parts: np.ndarray, *, max_dist_vox: float = 3.0
               ) -> np.ndarray:
    """Ground-truth part index of every occupied hull voxel (``-1`` where unknown).

    Hull voxels inside the ground-truth body take its part there; phantom voxels
    (the 10-15 % a visual hull adds, see the notes) take the part of the nearest
    body voxel within ``max_dist_vox`` voxels.

    Returns
    -------
    parts : int16 ndarray, shape ``hull.shape``, -1 outside or unknown
    """
    if not np.isclose(hull.pitch, gt.pitch):
        raise ValueError(f"hull pitch {hull.pitch} differs from ground-truth pitch {gt.pitch}")
    out = np.full(hull.shape, -1, np.int16)
    idx = np.argwhere(hull.occupancy)
    if len(idx) == 0:
        return out
    gi = gt.world_to_index(hull.index_to_world(idx))
    inside = np.all((gi >= 0) & (gi < np.array(gt.shape)), axis=1)
    part = np.full(len(idx), -1, np.int16)
    g = gi[inside]
    part[inside] = gt_parts[g[:, 0], g[:, 1], g[:, 2]]
    missing = part < 0
    body = np.argwhere(gt_parts >= 0)
    if missing.any() and len(body):
        tree = cKDTree(body)
        dist, nn = tree.query(gi[missing], distance_upper_bound=max_dist_vox)
        ok = np.isfinite(dist)
        fill = np.full(int(missing.sum()), -1, np.int16)
        nb = body[nn[ok]]
        fill[ok] = gt_parts[nb[:, 0], nb[:, 1], nb[:, 2]]
        part[missing] = fill
    out[tuple(idx.T)] = part
    return out


def branch_part_counts(owner: np.ndarray, parts: np.ndarray, part_names) -> dict[int, Counter]:
    """Voxels of each ground-truth part owned by each branch: ``{branch: Counter(part: n)}``."""
    sel = (owner >= 0) & (parts >= 0)
    pairs = Counter(zip(owner[sel].tolist(), parts[sel].tolist()))
    out: dict[int, Counter] = {}
    for (b, p), n in pairs.items():
        out.setdefault(b, Counter())[part_names[p]] += n
    return out


def ground_truth_labels(skeleton, graph, gt: Volume, gt_parts: np.ndarray, part_names
                        ) -> dict[int, str]:
    """Table 1 label of every branch of ``graph`` from the ground-truth parts.

    Parameters
    ----------
    skeleton : volcap.skeleton.skeletonize.Skeleton
        Its ``volume`` is the (cleaned) hull and ``owner`` the branch of every voxel.
    graph : networkx.Graph
        ``volcap.matching.graph.skeleton_graph(skeleton)``.
    gt, gt_parts, part_names
        Ground-truth voxels of the body and their part indices (``synth``).

    Returns
    -------
    dict node -> label
        Limb instances are A for the person's left and B for the right, so a
        model's A/B are consistent within the model; BODY is the trunk branch
        nearest the head and further trunk branches are LOWBODY.
    """
    parts = hull_parts(skeleton.volume, gt, gt_parts)
    counts = branch_part_counts(np.asarray(skeleton.owner), parts, part_names)
    totals: Counter = Counter()
    for c in counts.values():
        totals.update(c)
    n_total = sum(totals.values()) or 1
    labels: dict[int, str] = {}
    sides: dict[int, str | None] = {}
    for node in graph.nodes:
        c = counts.get(node, Counter())
        own = sum(c.values())
        present = covered_parts(c, totals, branch_share=own / n_total,
                                path_share=_path_share(graph.nodes[node], skeleton.volume, parts,
                                                       part_names))
        labels[node] = label_for_parts(present, head_share=c.get("head", 0),
                                       torso_share=c.get("torso", 0))
        sides[node] = label_side(q for q in present if c[q] >= 0.2 * own) or label_side(present)
    _assign_instances(graph, labels, sides)
    _order_trunk(graph, labels, counts)
    return labels


def _path_share(node: dict, hull: Volume, parts: np.ndarray, part_names) -> dict[str, float]:
    """Share of a branch's skeleton voxels (path) in each ground-truth part."""
    ijk = np.asarray(node.get("path_ijk", ()), dtype=np.int64).reshape(-1, 3)
    if len(ijk) == 0:
        return {}
    p = parts[ijk[:, 0], ijk[:, 1], ijk[:, 2]]
    p = p[p >= 0]
    if len(p) == 0:
        return {}
    n = np.bincount(p, minlength=len(part_names))
    return {part_names[i]: float(v) / len(p) for i, v in enumerate(n) if v}


def _assign_instances(graph, labels, sides) -> None:
    # A/B of Table 1 are two instances of one limb; give A to the person's left.
    by_base: dict[str, list[int]] = {}
    for n, lab in labels.items():
        if lab.endswith("_A"):
            by_base.setdefault(lab[:-2], []).append(n)
    for base, nodes in by_base.items():
        nodes.sort(key=lambda n: (0 if sides.get(n) == "l" else 1 if sides.get(n) == "r" else 2, n))
        for i, n in enumerate(nodes):
            labels[n] = f"{base}_{'A' if i % 2 == 0 else 'B'}"


def _order_trunk(graph, labels, counts) -> None:
    trunk = [n for n, lab in labels.items() if lab == "BODY"]
    if len(trunk) < 2:
        return
    # The trunk branch carrying the neck (most head voxels, then highest) stays BODY.
    def key(n):
        pts = np.asarray(graph.nodes[n]["points_m"])
        return (-counts.get(n, Counter()).get("head", 0), -float(pts[:, 2].mean()))
    trunk.sort(key=key)
    for n in trunk[1:]:
        labels[n] = "LOWBODY"


def ground_truth_topology(graph, labels: dict) -> str:
    """Topology class (:func:`volcap.labels.topology_signature`) of a labelled graph."""
    return topology_signature(labels.values(), int(graph.graph.get("cycle_rank", 0)))
