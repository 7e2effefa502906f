"""`mgdb generate --name-map` and `synth render --name-map`: foreign BVH skeletons."""

from __future__ import annotations

import dataclasses

from mgdb_tools.cli import main
from mgdb_tools.generate import plan_units, run_unit
from synth.bvh import default_bvh, read_bvh, write_bvh
from synth.cli import main as synth_main
from synth.retarget import load_name_map


def _foreign(tmp_path):
    m = read_bvh(default_bvh())
    m = dataclasses.replace(m, joints=tuple("x_" + j for j in m.joints), frames=m.frames[:30])
    bvh = tmp_path / "x.bvh"
    write_bvh(m, bvh)
    base = load_name_map("cmu_3dsmax")
    text = "units_to_m: 0.05644444444444444\njoints:\n" + "".join(
        f"  x_{k}: {v}\n" for k, v in base.joints.items())
    text += "segments:\n" + "".join(f"  {b}: [{s}, {e}]\n" for b, (s, e) in base.segments.items())
    (tmp_path / "x.yaml").write_text(text)
    return bvh, tmp_path / "x.yaml"


def test_unmapped_or_absent_joints_are_one_clear_line(tmp_path, capsys):
    bvh, _ = _foreign(tmp_path)
    assert main(["generate", str(tmp_path / "db"), "--bvh", str(bvh), "--frames", "5:6",
                 "--name-map", "cmu_mb"]) == 2
    err = capsys.readouterr().err
    assert "required joints not in the BVH" in err and "LeftUpLeg" in err
    assert synth_main(["render", str(tmp_path / "cap"), "--bvh", str(bvh), "--name-map",
                       "cmu_mb"]) == 2
    assert "required joints not in the BVH" in capsys.readouterr().err
    assert not (tmp_path / "db" / "mgdb.yaml").exists()


def test_a_generated_entry_from_a_foreign_bvh_matches_the_original(tmp_path):
    bvh, nm = _foreign(tmp_path)
    a = run_unit(plan_units(bvh=str(bvh), frames=[20], name_map=str(nm))[0])
    b = run_unit(plan_units(bvh=str(default_bvh()), frames=[20])[0])
    assert a["status"] == "ok", a
    assert a["topology"] == b["topology"]
    assert [n["label"] for n in a["nodes"]] == [n["label"] for n in b["nodes"]]
