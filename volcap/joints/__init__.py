"""Joint positions and angles from a labelled skeleton graph (paper section 2.4, Fig. 8, Table 1).

In: the skeleton graph of :mod:`volcap.matching` (branch points in metres and
skeleton radii on its nodes) and a label per branch. The branches of one label are
joined into a curve (:mod:`~volcap.joints.curves`), the curve rules of
:mod:`~volcap.joints.steps` (our extensions) prepare it, the curve is approximated
by a polyline with as many segments as Table 1 gives the label
(:mod:`~volcap.joints.polyline`), and the polyline's vertices are named by the
joint table (:mod:`~volcap.joints.table`); the facing direction the feet give
is :mod:`~volcap.joints.facing` (our extension). Every
tuned number is a field of :class:`~volcap.joints.params.JointFitParams`. Out:
:class:`~volcap.joints.fit.Joints` (named positions in metres, interior angles in
degrees, the polylines), written to RESULT.json by :mod:`volcap.pipeline`.
"""

from __future__ import annotations

from volcap.lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "fit": ["Joints", "fit_joints"],
    "params": ["JointFitParams"],
    "table": ["LABEL_POINTS"],
    "curves": ["join_branches"],
    "polyline": ["split_polyline", "fit_polyline", "interior_angles"],
    "facing": ["facing_from_feet"],
})
