"""synth: synthetic 8-camera captures of a posed CAD human, with ground truth.

The paper builds part of its Model Graph Database from CAD human data (section
2.3.2b) and judges its results on captured sequences by eye (section 3). This
package makes both measurable: it poses a MakeHuman CC0 body and renders it into
the cameras of a :class:`volcap.hull.cameras.Rig`, writing a capture directory that
``volcap`` reads like a real one, plus the truth a real capture lacks.

Data flow: a :class:`~synth.body.Body` (mesh, CMU-named rig, skinning weights, a
body part per vertex) -> posed by :func:`synth.skinning.pose_body` from a library
pose (:mod:`synth.poses`, the topologies of Fig. 5 and Table 1), a random pose or
a BVH frame (:mod:`synth.bvh`, :mod:`synth.retarget`) -> rendered off-screen
through OSMesa into masks and colour images (:mod:`synth.render`) -> ground truth
(:mod:`synth.groundtruth`: 20 named joints, a voxel volume with a body part per
voxel, the topology class) -> one frame of a capture directory
(:mod:`synth.frames`, :class:`volcap.io.capture.CaptureWriter`). The command line
is ``synth`` (:mod:`synth.cli`); docs/synth-body.md and docs/synth-rendering.md
describe the body and the rendering.

Dependencies run one way: synth imports volcap, never mgdb_tools, and volcap
never imports synth.
"""
