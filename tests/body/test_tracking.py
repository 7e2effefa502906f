"""volcap.body.tracking and volcap.body.sides: prediction, recovery trigger, default, sides."""

from __future__ import annotations

import numpy as np

from volcap.body.fit import FitResult
from volcap.body.sides import limb_sides, root_frames, side_joint_names
from volcap.body.skeleton import Pose, rest_pose
from volcap.body.tracking import Tracker, TrackParams, default_track


def _fit(root, rms=0.01):
    p = rest_pose(root)
    return FitResult(p, np.zeros((20, 3)), 1.0, rms, np.ones(20), 3, {})


def test_constant_velocity_prediction_of_the_root():
    t = Tracker(fps=120.0)
    assert t.predict(0) is None
    t.update(0, _fit((0.0, 0.0, 1.0)))
    assert np.allclose(t.predict(2).root_m, (0, 0, 1))  # one fit: stays
    t.update(2, _fit((0.1, 0.0, 1.0)))
    assert np.allclose(t.predict(4).root_m, (0.2, 0, 1))
    assert np.allclose(t.predict(3).root_m, (0.15, 0, 1))
    assert t.predict(2 + 120) is None  # a second later: too far apart to carry the pose


def test_residual_jump_triggers_recovery_and_failure_resets():
    t = Tracker(TrackParams(jump_factor=1.5))
    for f in range(5):
        t.update(f, _fit((0, 0, 1), rms=0.010))
    assert not t.needs_recovery(_fit((0, 0, 1), rms=0.013))
    assert t.needs_recovery(_fit((0, 0, 1), rms=0.02))
    t.update(5, None)
    assert t.predict(6) is None


def test_default_track_needs_fps_and_close_frames():
    assert default_track(120.0, range(0, 100, 4))        # 33 ms apart
    assert not default_track(120.0, range(0, 1000, 100))  # 0.83 s apart
    assert not default_track(None, range(10))
    assert not default_track(30.0, [5])


def test_sides_follow_the_root_frame():
    # a person facing -y (rest): their left is +x
    joints = {"pelvis": [0, 0, 1.0], "chest": [0, 0, 1.5], "hip_a": [-0.1, 0, 0.95],
              "hip_b": [0.1, 0, 0.95], "hand_a": [0.5, 0, 1.0], "hand_b": [-0.5, 0, 1.0],
              "knee_a": [-0.12, -0.05, 0.5]}
    R1, R2 = root_frames(joints, np.zeros((0, 3)))
    assert np.allclose(np.cross(R1[:, 0], R1[:, 1]), R1[:, 2])  # proper rotation
    s1 = limb_sides(joints, R1 if R1[0, 0] > 0 else R2)  # the hypothesis whose left is +x
    assert s1 == {"ARM_A": "l", "ARM_B": "r", "LEG_A": "r", "LEG_B": "l"}
    named = side_joint_names(joints, s1)
    assert np.allclose(named["hand_l"], [0.5, 0, 1.0]) and np.allclose(named["knee_r"], joints["knee_a"])
    s2 = limb_sides(joints, R2 if R1[0, 0] > 0 else R1)
    assert s2 == {"ARM_A": "r", "ARM_B": "l", "LEG_A": "l", "LEG_B": "r"}
