"""The articulated body fitted to the labelled hull (our extension of paper section 2.4).

``skeleton`` (kinematic tree, :class:`BodyDims`, forward kinematics), ``data`` (what
the fit sees of a frame), ``fit`` (Levenberg-Marquardt), ``sides`` (facing
hypotheses, left/right), ``calibrate`` (body dimensions from a capture),
``tracking`` (sequences) and ``frame`` (one frame, start to RESULT record).
"""
