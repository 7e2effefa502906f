"""volcap.body.calibrate / volcap calibrate: bone lengths from the capture, against the synth rig.

Ground truth: captures of the whole pose library (calibration looks at 24 of its 29
poses, as it does on any capture) rendered on two body shapes: height x0.9, a shape
the calibration constants were not fitted on, and x1.1 with thickness x1.3, the shape
of one of the five train/ captures they were fitted on (docs/joints.md, *Body
dimensions*); the true bones are read from the synthetic rig
(:func:`synth.bodydims.true_body_dims`). Four poses alone were too few: their median
geodesic moved by 3 % with the references.
"""

from __future__ import annotations

import pytest

from volcap.body.calibrate import calibrate_body, extremity_geodesics
from volcap.body.skeleton import read_body
from volcap.cli import main as volcap
from volcap.defaults import default_mgdb
from volcap.errors import VolcapError
from volcap.estimate import calibrate_capture
from volcap.hull.cameras import studio8
from volcap.io.capture import open_capture
from volcap.mgdb.database import load_database

POSES = "all"
SHAPES = [(0.9, 1.0), (1.1, 1.3)]


@pytest.fixture(scope="module")
def captures(tmp_path_factory):
    from synth.frames import iter_library_frames, write_capture

    root = tmp_path_factory.mktemp("cal")
    out = {}
    for h, t in SHAPES:
        write_capture(root / f"{h}_{t}", iter_library_frames(POSES), rig=studio8(),
                      height_scale=h, thickness_scale=t, progress=False)
        out[(h, t)] = root / f"{h}_{t}"
    return out


@pytest.mark.slow
@pytest.mark.parametrize("shape", SHAPES)
def test_every_bone_within_15_mm_of_the_rig(captures, shape, tmp_path):
    from synth.bodydims import true_body_dims

    body = tmp_path / "body.yaml"
    assert volcap(["calibrate", str(captures[shape]), "--out", str(body)]) == 0
    got, true = read_body(body).bones(), true_body_dims(*shape).bones()
    err = {k: abs(got[k] - true[k]) for k in true}
    assert max(err.values()) <= 0.015, {k: round(v * 1000) for k, v in err.items()}


@pytest.mark.slow
def test_thicker_body_gets_thicker_capsules(captures):
    db = load_database(default_mgdb())
    thin = calibrate_capture(open_capture(captures[(0.9, 1.0)]), db)
    thick = calibrate_capture(open_capture(captures[(1.1, 1.3)]), db)
    assert thick.thickness > thin.thickness + 0.15
    assert thick.dims.r_thigh > thin.dims.r_thigh * 1.3


def test_no_free_limb_is_a_clear_error():
    import networkx as nx

    g = nx.Graph()
    g.add_node(0, length_m=1.5, points_m=[[0, 0, 0], [0, 0, 1.5]], tips_m=[None, None],
               end_types=["end", "end"], radius_m=[0.1, 0.1])
    assert extremity_geodesics(g, {0: "FULL"}) == {}
    with pytest.raises(VolcapError, match="no frame shows a free head, arm or leg"):
        calibrate_body([(g, {0: "FULL"})], source="cap")
