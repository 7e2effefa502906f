"""BVH name maps: a BVH from another skeleton retargets like the CMU file it came from."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from synth.bvh import default_bvh, read_bvh, write_bvh
from synth.frames import iter_bvh_frames
from synth.retarget import TABLE_CMU_3DSMAX, apply_name_map, load_name_map, retarget


def _renamed(motion, prefix):
    """The motion with every joint called ``prefix + name`` (a foreign skeleton)."""
    ren = tuple(prefix + j for j in motion.joints)
    return dataclasses.replace(motion, joints=ren)


@pytest.fixture(scope="module")
def clip3ds():
    return read_bvh(default_bvh())   # 131_01, the 3dsMax-friendly naming


def test_shipped_3dsmax_map_reproduces_the_builtin_table(clip3ds):
    nm = load_name_map("cmu_3dsmax")
    inverse = {v: k for k, v in nm.joints.items()}

    def bvh_name(rig_joint):
        if rig_joint.endswith("_End"):
            return inverse[rig_joint[:-4]] + "_End"
        return inverse.get(rig_joint, rig_joint)

    table = {bone: (bvh_name(a), bvh_name(b)) for bone, (a, b) in nm.table().items()}
    for bone, seg in TABLE_CMU_3DSMAX.items():
        if seg[0] in clip3ds.joints and seg[1] in clip3ds.joints:
            assert table[bone] == seg, bone


def test_a_renamed_skeleton_with_a_map_retargets_like_the_original(tmp_path, clip3ds, body):
    foreign = _renamed(clip3ds, "rig:")
    bvh = tmp_path / "foreign.bvh"
    write_bvh(foreign, bvh)
    base = load_name_map("cmu_3dsmax")
    yaml_text = "name: foreign\nunits_to_m: 0.05644444444444444\njoints:\n" + "".join(
        f"  'rig:{k}': {v}\n" for k, v in base.joints.items())
    yaml_text += "segments:\n" + "".join(f"  {b}: [{s}, {e}]\n" for b, (s, e) in base.segments.items())
    (tmp_path / "foreign.yaml").write_text(yaml_text)
    with pytest.raises(ValueError, match="no retargeting table"):
        list(iter_bvh_frames(bvh, "10:11", body=body))
    got = next(iter_bvh_frames(bvh, "10:11", body=body, name_map=tmp_path / "foreign.yaml"))
    want = next(iter_bvh_frames(default_bvh(), "10:11", body=body))
    for bone, rot in want.rotations.items():
        np.testing.assert_allclose(got.rotations[bone], rot, atol=1e-9, err_msg=bone)
    np.testing.assert_allclose(got.root_translation, want.root_translation, atol=1e-6)


def test_a_map_missing_required_joints_names_them(tmp_path):
    (tmp_path / "m.yaml").write_text("joints:\n  Hips: Hips\n  Spine: Spine\n")
    with pytest.raises(ValueError) as err:
        load_name_map(tmp_path / "m.yaml")
    msg = str(err.value)
    assert "m.yaml" in msg and "LeftForeArm" in msg and "Head" in msg and "Hips," not in msg


def test_a_map_naming_joints_the_bvh_lacks_names_them(clip3ds):
    nm = load_name_map("cmu_mb")   # MotionBuilder names, applied to a 3dsMax file
    with pytest.raises(ValueError) as err:
        apply_name_map(clip3ds, nm)
    assert "LeftUpLeg" in str(err.value) and "not in the BVH" in str(err.value)


def test_bad_name_map_files_are_clear(tmp_path):
    with pytest.raises(ValueError, match="no such name-map file.*mixamo"):
        load_name_map(tmp_path / "nope.yaml")
    (tmp_path / "bad.yaml").write_text("joints: [1, 2]\n")
    with pytest.raises(ValueError, match="bad.yaml: joints"):
        load_name_map(tmp_path / "bad.yaml")


def test_shipped_maps_load(clip3ds, body):
    for name in ("cmu_mb", "cmu_3dsmax", "mixamo"):
        nm = load_name_map(name)
        assert nm.name == name and nm.units_to_m > 0
    nm = load_name_map("cmu_3dsmax")
    _, t = retarget(apply_name_map(clip3ds, nm), body, 50, table=nm.table(),
                      units_to_m=nm.units_to_m)
    _, t0 = retarget(clip3ds, body, 50)
    np.testing.assert_allclose(t, t0, atol=1e-9)


def test_no_recentre_keeps_the_clip_position(body):
    centred = next(iter_bvh_frames(default_bvh(), "100:101", body=body))
    own = next(iter_bvh_frames(default_bvh(), "100:101", body=body, center=False))
    # 131_01 walks along y near 1.9 m: recentring moves it, not keeping it does not
    assert abs(own.root_translation[1] - centred.root_translation[1]) > 0.5
    assert own.root_translation[2] == pytest.approx(centred.root_translation[2])
