"""The Model Graph Database: format, validation, lock, automatic labels (paper 2.3.2b).

The MGDB holds example graphs of the topologies a body takes (paper Fig. 5),
whose nodes carry the body-part labels of Table 1. On disk it is a directory of
YAML files (``mgdb.yaml`` and ``graphs/<id>.yaml``, docs/mgdb-format.md):
:mod:`~volcap.mgdb.database` loads it into a :class:`Database` of
:class:`ModelGraph` records (each holding a labelled :class:`networkx.Graph`, what
:func:`volcap.matching.edit_distance.match` compares with) and writes entries atomically;
:mod:`~volcap.mgdb.schema` checks every file and reports ``file: key: problem``;
:mod:`~volcap.mgdb.lock` keeps two writers apart. :mod:`~volcap.mgdb.autolabel`
labels the branches of a synthetic capture from its per-voxel ground-truth parts,
which is how ``mgdb generate`` builds entries from CAD bodies.
"""

from __future__ import annotations

from volcap.lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "database": ["Database", "ModelGraph", "load_database", "create_database",
                 "validate_database", "write_graph", "remove_graph", "graph_from_skeleton_graph"],
    "schema": ["SCHEMA_VERSION", "Problem", "MGDBError"],
    "lock": ["DatabaseLock", "DatabaseLocked", "database_lock", "lock_holder"],
    "autolabel": ["hull_parts", "ground_truth_labels", "ground_truth_topology"],
})
