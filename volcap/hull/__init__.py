"""Visual hull: cameras, silhouettes and carving (paper sections 2.1 and 3.1).

In: a calibrated :class:`~volcap.hull.cameras.Rig` (OpenCV pinhole cameras with
lens distortion, world metres, +Z up) and one boolean silhouette mask per camera,
given as files or made by hue-aware background subtraction. Out: the visual hull,
a :class:`volcap.volume.Volume` on a grid whose voxel centres lie on multiples of
the pitch (2 cm by default), which :mod:`volcap.skeleton` cleans and thins.

Modules: :mod:`~volcap.hull.cameras` (cameras, rigs, rig YAML, the 8-camera studio),
:mod:`~volcap.hull.silhouettes` (mask and image files, background subtraction,
2-D cleanup), :mod:`~volcap.hull.carving` (:class:`Carver`, :func:`carve`).
"""

from __future__ import annotations

from volcap.lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "cameras": ["Camera", "Rig", "load_rig", "save_rig", "studio8", "common_bounds"],
    "silhouettes": ["read_mask", "write_mask", "read_image", "subtract_background",
                    "clean_mask"],
    "carving": ["Carver", "carve", "brute_force_carve", "grid_for_bounds"],
})
