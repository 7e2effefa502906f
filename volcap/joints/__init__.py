"""Joints from a labelled skeleton graph (paper section 2.4, Fig. 8, Table 1).

``fit`` fits the joints as a sequence of named steps (``steps``: the curve rules;
``curves``: joining branches; ``polyline``: the polyline fit; ``table``: which
vertex is which joint; ``facing``: the head joint the feet place); ``params``
holds every tuned number.
"""
