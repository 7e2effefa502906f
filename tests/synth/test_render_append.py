"""``synth render`` into a capture appends; a different rig, a file, a busy capture is refused."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from synth.cli import main
from volcap.errors import VolcapError
from volcap.hull.cameras import load_rig, save_rig, studio8
from volcap.io.capture import CaptureBusy, CaptureWriter, open_capture

W, H = 160, 120
REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def rigs(tmp_path_factory):
    d = tmp_path_factory.mktemp("rigs")
    save_rig(studio8(W, H), d / "small.yaml")
    save_rig(studio8(W + 40, H + 30), d / "other.yaml")
    return d / "small.yaml", d / "other.yaml"


def _snapshot(root: Path) -> dict:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*"))
            if p.is_file() and p.name != ".capture.lock"}


@pytest.fixture(scope="module")
def appended(tmp_path_factory, rigs):
    """t_pose rendered, then a_pose and t_pose rendered into the same capture."""
    out = tmp_path_factory.mktemp("cap") / "c"
    small, _ = rigs
    assert main(["render", str(out), "--pose", "t_pose", "--rig", str(small), "--no-progress"]) == 0
    first = _snapshot(out)
    assert main(["render", str(out), "--pose", "a_pose,t_pose", "--rig", str(small),
                 "--no-progress"]) == 0
    return out, first


def test_second_render_appends_new_frames(appended):
    out, first = appended
    cap = open_capture(out)
    assert cap.frames == [0, 1, 2]
    assert [cap.gt(f)["pose"] for f in cap.frames] == ["t_pose", "a_pose", "t_pose"]
    # frame 0 and its ground truth are byte-for-byte what the first render wrote
    after = _snapshot(out)
    for name, data in first.items():
        if name != "capture.yaml":
            assert after[name] == data, name
    # the appended t_pose is the same pose: same silhouettes as frame 0
    for a, b in zip(cap.masks(0), cap.masks(2)):
        assert np.array_equal(a, b)
    assert not np.array_equal(np.stack(cap.masks(0)), np.stack(cap.masks(1)))


def test_different_rig_is_refused_naming_both(appended, rigs, capsys):
    out, _ = appended
    _, other = rigs
    before = _snapshot(out)
    rc = main(["render", str(out), "--pose", "t_pose", "--rig", str(other), "--no-progress"])
    err = capsys.readouterr().err
    assert rc == 2
    assert str(out / "rig.yaml") in err and str(other) in err and "differs" in err
    assert "Traceback" not in err
    assert _snapshot(out) == before


def test_overwrite_replaces_the_capture(tmp_path, rigs):
    small, other = rigs
    out = tmp_path / "c"
    with CaptureWriter(out, load_rig(small)) as w:
        for f in (0, 1, 7):
            w.write_masks(f, [np.zeros((H, W), bool)] * 8)
    (out / "notes.txt").write_text("kept")
    assert main(["render", str(out), "--pose", "a_pose", "--rig", str(other), "--overwrite",
                 "--no-progress"]) == 0
    cap = open_capture(out)
    assert cap.frames == [0] and cap.gt(0)["pose"] == "a_pose"
    assert (cap.rig[0].width, cap.rig[0].height) == (W + 40, H + 30)
    assert not (out / "frames" / "000007").exists()
    assert (out / "notes.txt").read_text() == "kept"


def test_file_as_out_dir_is_one_line(tmp_path, capsys):
    target = tmp_path / "rig.yaml"
    target.write_text("x")
    rc = main(["render", str(target), "--pose", "t_pose", "--no-progress"])
    err = capsys.readouterr().err
    assert rc == 2 and f"{target}:" in err and "not a capture directory" in err
    assert err.count("\n") == 1 and target.read_text() == "x"


def test_writer_refuses_a_file_and_a_different_rig(tmp_path):
    (tmp_path / "f").write_text("x")
    with pytest.raises(VolcapError, match="not a directory"):
        CaptureWriter(tmp_path / "f", studio8(W, H))
    CaptureWriter(tmp_path / "c", studio8(W, H)).close()
    with pytest.raises(VolcapError, match=r"rig\.yaml: the capture's rig differs from my rig "
                                          r"\(cam0 is 160x120 vs 200x150\)"):
        CaptureWriter(tmp_path / "c", studio8(W + 40, H + 30), rig_source="my rig")
    assert load_rig(tmp_path / "c" / "rig.yaml").cameras[0].width == W


def test_writer_never_rewrites_an_existing_frame(tmp_path):
    rig = studio8(W, H)
    ones = [np.ones((H, W), bool)] * 8
    with CaptureWriter(tmp_path / "c", rig) as w:
        w.write_masks(0, ones)
        w.write_masks(0, ones)          # the same writer may rewrite its own frame
    with CaptureWriter(tmp_path / "c", rig) as w:
        assert w.next_frame == 1
        with pytest.raises(VolcapError, match="frame 0 is already in the capture"):
            w.write_masks(0, [np.zeros((H, W), bool)] * 8)
        w.write_masks(w.next_frame, ones)
    cap = open_capture(tmp_path / "c")
    assert cap.frames == [0, 1] and cap.masks(0)[0].all()


def test_next_frame_skips_files_of_an_interrupted_writer(tmp_path):
    rig = studio8(W, H)
    with CaptureWriter(tmp_path / "c", rig) as w:
        w.write_masks(0, [np.ones((H, W), bool)] * 8)
    (tmp_path / "c" / "gt").mkdir()
    (tmp_path / "c" / "gt" / "000004.json").write_text("{}")   # ground truth, views never listed
    with CaptureWriter(tmp_path / "c", rig) as w:
        assert w.next_frame == 5


def test_second_writer_in_another_process_is_refused(tmp_path):
    rig_path = tmp_path / "rig.yaml"
    save_rig(studio8(W, H), rig_path)
    holder = textwrap.dedent(f"""
        import sys
        from volcap.hull.cameras import load_rig
        from volcap.io.capture import CaptureWriter
        w = CaptureWriter({str(tmp_path / 'c')!r}, load_rig({str(rig_path)!r}))
        print("open", flush=True)
        sys.stdin.readline()
        w.close()
        print("closed", flush=True)
    """)
    proc = subprocess.Popen([sys.executable, "-c", holder], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, text=True, cwd=REPO,
                            env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"})
    try:
        assert proc.stdout.readline().strip() == "open"
        with pytest.raises(CaptureBusy, match=rf"another writer has this capture open "
                                              rf"\(pid {proc.pid} "):
            CaptureWriter(tmp_path / "c", studio8(W, H))
        proc.stdin.write("\n")
        proc.stdin.flush()
        assert proc.stdout.readline().strip() == "closed"
    finally:
        proc.stdin.close()
        proc.wait(timeout=60)
    with CaptureWriter(tmp_path / "c", studio8(W, H)) as w:   # free again once closed
        w.write_masks(0, [np.ones((H, W), bool)] * 8)
    assert open_capture(tmp_path / "c").frames == [0]
