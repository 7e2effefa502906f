"""`volcap export` and `volcap view` on the command line: files written, warnings,
exit code 2 with a message naming the file for bad input."""

from __future__ import annotations

import json

import pytest

from synth.bvh import read_bvh
from tests.export.truth import gt_joints, result_from_truth, train_clip  # noqa: F401  (fixtures)
from volcap.cli import main as volcap


@pytest.fixture()
def result(gt_joints, tmp_path):
    path = tmp_path / "RESULT.json"
    path.write_text(json.dumps(result_from_truth(gt_joints[:4], failed=(2,))))
    return path


def test_export_all_formats(result, tmp_path, capsys):
    out = tmp_path / "o"
    out.mkdir()
    rc = volcap(["export", str(result), "--bvh", str(out / "m.bvh"), "--c3d", str(out / "m.c3d"),
                 "--glb", str(out / "m.glb"), "--naming", "cmu-motionbuilder", "--fps", "60",
                 "--units", "cm"])
    text = capsys.readouterr().out
    assert rc == 0
    assert "limbs are named A/B" in text and "1 interpolated" in text
    assert (out / "m.c3d").stat().st_size > 0 and (out / "m.glb").stat().st_size > 0
    mo = read_bvh(out / "m.bvh")
    assert mo.n_frames == 4 and mo.frame_time == pytest.approx(1 / 60, abs=1e-6)
    assert "LeftForeArm" in mo.joints and mo.offsets[mo.joint_index("LeftLeg")][1] < -30   # cm
    gaps = (out / "m.bvh.gaps.txt").read_text()
    assert "2\tno estimate (empty hull)" in gaps and "sides: UNKNOWN" in gaps


def test_export_without_fps_assumes_30_and_says_so(result, tmp_path, capsys):
    assert volcap(["export", str(result), "--bvh", str(tmp_path / "m.bvh")]) == 0
    assert "assuming 30 fps" in capsys.readouterr().out
    assert read_bvh(tmp_path / "m.bvh").frame_time == pytest.approx(1 / 30, abs=1e-6)


@pytest.mark.parametrize("args,message", [
    ([], "nothing to write"),
    (["--bvh", "X", "--fps", "0"], "--fps"),
    (["--glb", "X", "--hull"], "--hull needs"),
])
def test_export_usage_errors(result, tmp_path, capsys, args, message):
    args = [a.replace("X", str(tmp_path / "x")) for a in args]
    assert volcap(["export", str(result), *args]) == 2
    assert message in capsys.readouterr().err


@pytest.mark.parametrize("content,message", [
    ("{not json", "cannot read RESULT.json"),
    ('{"frames": 3}', "no 'frames' list"),
    ('{"frames": [{"frame": 0, "joints": {"pelvis": [0, 1]}}]}', "frames[0].joints.pelvis"),
    ('{"frames": [{"frame": 0, "error": "empty hull"}]}', "no frame has joints"),
    ('{"frames": [{"frame": 0, "joints": {"neck": [0, 1, 2]}}]}', "no 'pelvis'"),
])
def test_export_bad_result_names_the_file(tmp_path, capsys, content, message):
    path = tmp_path / "bad.json"
    path.write_text(content)
    assert volcap(["export", str(path), "--bvh", str(tmp_path / "m.bvh")]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert not (tmp_path / "m.bvh").exists()


def test_view_writes_page_and_rejects_bad_input(result, tmp_path, capsys):
    assert volcap(["view", str(result), "--html", str(tmp_path / "v.html")]) == 0
    assert "three.js" in (tmp_path / "v.html").read_text()[:2000] or \
        "Three.js Authors" in (tmp_path / "v.html").read_text()
    assert volcap(["view", str(tmp_path / "none.json"), "--html", str(tmp_path / "w.html")]) == 2
    (tmp_path / "bad.json").write_text("[]")
    assert volcap(["view", str(tmp_path / "bad.json"), "--html", str(tmp_path / "w.html")]) == 2
    assert "not a RESULT.json" in capsys.readouterr().err
