"""Skeleton graph and error-correcting matching against the MGDB (paper 2.3.2a, 2.3.2c).

In: a :class:`volcap.skeleton.skeletonize.Skeleton`. Section 2.3.2a: every branch
becomes a node of a :class:`networkx.Graph` carrying its normalised ``length`` and
``volume``; branches meeting at a junction are joined by an edge
(:mod:`~volcap.matching.graph`). Our extension adds the normalised branch
``height`` (:mod:`~volcap.matching.attributes`). Section 2.3.2c: the graph edit
distance with the paper's costs ranks the model graphs of a
:class:`volcap.mgdb.database.Database` (:mod:`~volcap.matching.edit_distance`).
Out: the best :class:`~volcap.matching.edit_distance.Match` objects (model id,
cost, node mapping) and the body-part label of every branch, which
:mod:`~volcap.matching.completion` extends to deleted limb continuations and
:mod:`volcap.joints` fits joints to.
"""

from __future__ import annotations

from volcap.lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "graph": ["skeleton_graph", "graph_to_json"],
    "attributes": ["add_height", "branch_heights"],
    "edit_distance": ["graph_edit_distance", "ged_lower_bound", "edit_path_cost", "Match",
                      "match", "label_branches", "confidence"],
    "index": ["MatchIndex", "build_index"],
    "completion": ["complete_limbs"],
})
