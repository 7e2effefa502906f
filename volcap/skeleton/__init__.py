"""From a volume to its skeleton: cleanup, distance, thinning, tracing (paper 2.2, 2.3.1).

In: the visual hull, a :class:`volcap.volume.Volume`. Section 2.2: closing and
opening remove fine protrusions and holes (:mod:`~volcap.skeleton.morphology`),
the squared Euclidean distance transform gives every voxel its depth
(:mod:`~volcap.skeleton.distance`), and the distance-ordered thinning of Saito
and Toriwaki peels the volume to a one-voxel skeleton that keeps its components,
tunnels and cavities (:mod:`~volcap.skeleton.thinning`, checked with
:mod:`~volcap.skeleton.betti`). Section 2.3.1: the skeleton's end, connection and
crossing voxels make branches and junction clusters (:mod:`~volcap.skeleton.tracing`),
and every hull voxel is owned by its nearest branch. Out: a
:class:`~volcap.skeleton.skeletonize.Skeleton` (voxel indices, branches,
junctions, owned volume), from which :mod:`volcap.matching` builds the graph.
"""

from __future__ import annotations

from volcap.lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "morphology": ["cleanup", "closing", "opening", "keep_largest_component", "count_components"],
    "distance": ["squared_edt"],
    "thinning": ["thin", "prune_spurs", "is_simple_point"],
    "tracing": ["Trace", "trace_branches", "voxel_degrees"],
    "skeletonize": ["Skeleton", "skeletonize_volume", "free_end_tip"],
    "betti": ["betti_numbers", "euler_characteristic", "n_components"],
})
