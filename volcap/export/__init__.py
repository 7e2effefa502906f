"""Motion out: the estimate as BVH, C3D and glTF files, and a 3-D HTML viewer.

Exporters for other tools (docs/formats.md, *Exports*): :mod:`volcap.export.motion`
reads a RESULT.json's joints (paper section 2.4), :mod:`volcap.export.skeleton` and
:mod:`volcap.export.ik` turn them into a kinematic tree with rotations (or
:mod:`volcap.export.body_motion` takes a body fit's own), :mod:`volcap.export.body_mesh`
builds the body mesh a GLB skins,
:mod:`volcap.export.bvh`, :mod:`volcap.export.c3d` and :mod:`volcap.export.gltf` write
the files, :mod:`volcap.export.viewer` the page (three.js in ``vendor/``).
"""
