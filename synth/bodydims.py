"""The true body dimensions of the synthetic rig, as :class:`volcap.body.skeleton.BodyDims`.

Ground truth for tests of ``volcap calibrate``: bone lengths measured between the
rig's ground-truth joints (:data:`synth.skinning.JOINT_BONES`) in the rest pose,
so they mean what the capture's joints mean.
"""

from __future__ import annotations

import numpy as np

from volcap.body.skeleton import BodyDims

from .body import load_body
from .skinning import pose_body

__all__ = ["true_body_dims"]


def true_body_dims(height_scale: float = 1.0, thickness_scale: float = 1.0) -> BodyDims:
    """Bone lengths (metres) of the synthetic body of that shape; radii stay the defaults.

    Parameters
    ----------
    height_scale, thickness_scale : float
        As ``synth render --height-scale/--thickness-scale``.

    Returns
    -------
    BodyDims
        Left/right lengths averaged; ``provenance`` names the shape.
    """
    j = pose_body(load_body(height_scale, thickness_scale), {}).joints()

    def d(a, b):
        return float(np.linalg.norm(j[a] - j[b]))

    def both(a, b):
        return (d(f"{a}_l", f"{b}_l") + d(f"{a}_r", f"{b}_r")) / 2

    hip_z = (j["hip_l"][2] + j["hip_r"][2]) / 2
    sh_z = (j["shoulder_l"][2] + j["shoulder_r"][2]) / 2
    return BodyDims(
        pelvis_width=d("hip_l", "hip_r"), pelvis_drop=float(j["pelvis"][2] - hip_z),
        thigh=both("hip", "knee"), shin=both("knee", "ankle"), foot=both("ankle", "foot"),
        spine=d("pelvis", "chest"), neck=d("chest", "neck"), head=d("neck", "head_top"),
        shoulder_width=d("shoulder_l", "shoulder_r"), shoulder_drop=float(j["chest"][2] - sh_z),
        upper_arm=both("shoulder", "elbow"), forearm=both("elbow", "wrist"), hand=both("wrist", "hand"),
        provenance=f"synth rig, height x{height_scale}, thickness x{thickness_scale}")
