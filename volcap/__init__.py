"""volcap: marker-free motion capture from voxel volumes with a Model Graph Database.

A reference implementation of Shimanuki et al., IPSJ SIG Technical Report
2006-CVIM-154. Every frame is handled on its own (no tracking), as in the paper
(Fig. 1):

1. silhouettes of 8 calibrated cameras -> visual hull :class:`Volume` (section 2.1);
2. cleanup, squared EDT, distance-ordered thinning -> :class:`Skeleton` (2.2, 2.3.1);
3. skeleton -> attributed :class:`networkx.Graph`, one node per branch (2.3.2a);
4. error-correcting graph matching against the MGDB -> body-part labels (2.3.2c);
5. labelled branches -> polylines -> joint positions and angles (2.4).

Where each section lives:

==========================  ==============================================  =========
subpackage                  contents                                        paper
==========================  ==============================================  =========
:mod:`volcap.hull`          cameras and rigs, silhouettes, carving          2.1, 3.1
:mod:`volcap.skeleton`      cleanup, squared EDT, thinning, tracing,        2.2, 2.3.1
                            skeleton analysis, Betti numbers
:mod:`volcap.matching`      skeleton graph, height attribute, graph edit    2.3.2a, c
                            distance, MGDB match, limb completion
:mod:`volcap.mgdb`          the database on disk, its schema and lock,      2.3.2b
                            automatic labels from ground truth
:mod:`volcap.joints`        Table 1 joint table, curves, polyline fit,      2.4
                            facing, :func:`fit_joints`
:mod:`volcap.evaluation`    accuracy and speed against ground truth         3
:mod:`volcap.io`            atomic writes, YAML, capture directories, PLY   -
:mod:`volcap.cli`           the ``volcap`` command                          -
==========================  ==============================================  =========

Flat modules: :mod:`volcap.pipeline` (the whole frame, :class:`Pipeline`),
:mod:`volcap.volume` (the occupancy grid record), :mod:`volcap.labels` (Table 1),
:mod:`volcap.estimate` (a capture's frames, :func:`~volcap.estimate.estimate_capture`),
:mod:`volcap.plots` (Fig. 9/10 style figures), :mod:`volcap.defaults`,
:mod:`volcap.errors`, :mod:`volcap.lazy`, :mod:`volcap.jit` (numba's ``njit`` for
the compiled kernels). docs/overview.md draws the data passed between them.

The names below are imported from their defining modules on first use
(:mod:`volcap.lazy`), so ``import volcap`` itself stays light. Inside the package,
code imports from the defining module, never from a package ``__init__``.

Examples
--------
>>> import volcap
>>> volcap.thin is volcap.skeleton.thinning.thin
True
"""

from __future__ import annotations

from volcap.lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "pipeline": ["Pipeline", "PipelineConfig"],
    "volume": ["Volume"],
    "skeleton.thinning": ["thin"],
    "skeleton.skeletonize": ["Skeleton"],
    "matching.edit_distance": ["match"],
    "joints.fit": ["fit_joints"],
    "io.capture": ["open_capture"],
    "mgdb.database": ["load_database"],
})
