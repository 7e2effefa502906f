"""The capture directory format: writer/reader round trip, frame specs, bad files, `volcap carve`."""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml

from volcap.hull.cameras import studio8
from volcap.io.capture import CaptureWriter, open_capture, parse_frames
from volcap.errors import VolcapError
from volcap.hull.carving import carve
from volcap.cli import main as volcap_main
from tests.fixtures.solids import Ball, to_volume
from tests.fixtures.masks import render_shape_mask
from volcap.volume import load_volume

W, H = 160, 120
BLUE = np.array([40, 70, 200])


@pytest.fixture(scope="module")
def rig():
    return studio8(W, H)


def colour_views(rig, shape):
    """Colour frames (skin on blue) and plates for a shape, plus its exact masks."""
    masks = [render_shape_mask(c, shape) for c in rig]
    plates, images = [], []
    for m in masks:
        bg = np.empty((H, W, 3), np.uint8)
        bg[:] = BLUE
        img = bg.copy()
        img[m] = (224, 172, 140)
        plates.append(bg)
        images.append(img)
    return masks, images, plates


@pytest.fixture(scope="module")
def capture_dir(tmp_path_factory, rig):
    root = tmp_path_factory.mktemp("cap") / "capture"
    ball = Ball((0.05, 0.0, 1.0), 0.3)
    masks, images, plates = colour_views(rig, ball)
    gt = to_volume(ball, 0.02)
    parts = np.where(gt.occupancy, 0, -1).astype(np.int8)
    with CaptureWriter(root, rig, source="test", fps=30.0) as w:
        for f in (0, 20, 40):
            w.write_masks(f, masks)
        w.write_images(60, images)  # colour only: needs background subtraction
        for cam, bg in zip(rig, plates):
            w.write_background(cam.name, bg)
        w.write_gt(0, {"head": [0.05, 0.0, 1.0]}, pose="ball", topology=None, volume=gt,
                   parts=parts, part_names=["head"], extra={"seed": 7})
    return root, masks, gt


def test_round_trip(capture_dir, rig):
    root, masks, gt = capture_dir
    cap = open_capture(root)
    assert cap.frames == [0, 20, 40, 60] and cap.fps == 30.0 and cap.source == "test"
    assert cap.rig.names == rig.names
    got = cap.masks(20)
    assert all(np.array_equal(a, b) for a, b in zip(got, masks))
    assert np.array_equal(cap.masks(0, source="mask")[3], masks[3])
    # Colour-only frame: "auto" falls back to background subtraction, exact here.
    sub = cap.masks(60)
    assert all(np.array_equal(a, b) for a, b in zip(sub, masks))
    assert cap.images(60)[0].shape == (H, W, 3)
    with pytest.raises(ValueError, match=r"cam0\.png: missing colour image"):
        cap.masks(0, source="image")
    assert cap.background("cam2").shape == (H, W, 3)
    assert cap.has_gt(0) and not cap.has_gt(20)
    rec = cap.gt(0)
    assert rec["joints"] == {"head": [0.05, 0.0, 1.0]} and rec["pose"] == "ball" and rec["seed"] == 7
    vol, parts, names = cap.gt_volume(0)
    assert vol.equals(gt) and names == ["head"] and parts.dtype == np.int8
    assert np.array_equal(parts >= 0, gt.occupancy)


def test_partial_capture_stays_readable(tmp_path, rig):
    m = [np.zeros((H, W), bool) for _ in rig]
    w = CaptureWriter(tmp_path / "c", rig)
    w.write_masks(3, m)
    assert open_capture(tmp_path / "c").frames == [3]  # before close()
    w.write_masks(1, m)
    assert open_capture(tmp_path / "c").frames == [1, 3]
    # Re-opening a writer appends (once the first one has released the capture).
    w.close()
    with CaptureWriter(tmp_path / "c", rig) as w2:
        w2.write_masks(5, m)
    assert open_capture(tmp_path / "c").frames == [1, 3, 5]


def test_writer_validation(tmp_path, rig):
    w = CaptureWriter(tmp_path / "c", rig)
    with pytest.raises(ValueError, match="expected 8"):
        w.write_masks(0, [np.zeros((H, W), bool)] * 7)
    with pytest.raises(ValueError, match=r"masks\[cam0\]: expected 120x160"):
        w.write_masks(0, [np.zeros((H, W + 1), bool)] + [np.zeros((H, W), bool)] * 7)
    with pytest.raises(ValueError, match="frame"):
        w.write_masks(-1, [np.zeros((H, W), bool)] * 8)
    with pytest.raises(KeyError):
        w.write_background("nope", np.zeros((H, W, 3), np.uint8))


def test_writer_refuses_another_frame_rate_for_existing_frames(tmp_path, rig):
    masks = [np.zeros((H, W), bool)] * 8
    with CaptureWriter(tmp_path / "c", rig, fps=120) as w:
        w.write_masks(0, masks)
    with pytest.raises(VolcapError, match=r"capture.yaml: the capture's frames are at 120 fps, not 30"):
        CaptureWriter(tmp_path / "c", rig, fps=30)
    with CaptureWriter(tmp_path / "c", rig, fps=120.0) as w:      # the same rate appends
        w.write_masks(1, masks)
    with CaptureWriter(tmp_path / "c", rig) as w:                 # no rate keeps the capture's
        assert w.fps == 120.0
    assert open_capture(tmp_path / "c").fps == 120.0 and open_capture(tmp_path / "c").frames == [0, 1]
    # a capture with no frames yet takes the new rate
    CaptureWriter(tmp_path / "d", rig, fps=120).close()
    with CaptureWriter(tmp_path / "d", rig, fps=30) as w:
        assert w.fps == 30.0


@pytest.mark.parametrize("spec, expected", [
    ("all", [0, 20, 40, 60]), ("0:100:20", [0, 20, 40, 60]), ("0:41", [0, 20, 40]),
    ("20:", [20, 40, 60]), (":40", [0, 20]), ("3:61:20", []), ("60,0", [0, 60]),
    ("0:40:40,60", [0, 60]), (" 20 ", [20]),
])
def test_parse_frames(spec, expected):
    assert parse_frames(spec, [60, 0, 20, 40]) == expected


@pytest.mark.parametrize("spec, pattern", [
    ("5", "frame 5 is not in the capture"), ("a:b", "malformed"), ("1:2:0", "malformed"),
    ("1:2:3:4", "malformed"), ("", "empty"), ("x", "malformed"),
])
def test_parse_frames_errors(spec, pattern):
    with pytest.raises(ValueError, match=pattern):
        parse_frames(spec, [0, 20])


def _copy_capture(src, dst):
    import shutil

    shutil.copytree(src, dst)
    return dst


@pytest.mark.parametrize("edit, pattern", [
    (lambda r: (r / "capture.yaml").write_text("format: [unclosed\n"), r"capture\.yaml: malformed YAML"),
    (lambda r: (r / "capture.yaml").write_text("format: other\nversion: 1\nframes: []\n"),
     r"capture\.yaml: format: expected 'volcap-capture'"),
    (lambda r: (r / "capture.yaml").write_text("format: volcap-capture\nversion: 9\nframes: []\n"),
     r"capture\.yaml: version: unsupported 9"),
    (lambda r: (r / "capture.yaml").write_text("format: volcap-capture\nversion: 1\nframes: [1, x]\n"),
     r"capture\.yaml: frames: expected a list of non-negative integers"),
    (lambda r: (r / "capture.yaml").write_text("format: volcap-capture\nversion: 1\nframes: [1, 1]\n"),
     r"capture\.yaml: frames: duplicate"),
    (lambda r: (r / "capture.yaml").write_text("format: volcap-capture\nversion: 1\nframes: []\nfps: -3\n"),
     r"capture\.yaml: fps: expected a positive number"),
    (lambda r: (r / "capture.yaml").unlink(), r"capture\.yaml: missing"),
    (lambda r: (r / "rig.yaml").unlink(), r"rig\.yaml: missing"),
    (lambda r: (r / "rig.yaml").write_text("cameras: 3\n"), r"rig\.yaml: cameras: expected a non-empty list"),
])
def test_bad_capture_files(capture_dir, tmp_path, edit, pattern):
    root = _copy_capture(capture_dir[0], tmp_path / "bad")
    edit(root)
    with pytest.raises(ValueError, match=pattern):
        open_capture(root)


def test_bad_frame_files(capture_dir, tmp_path):
    root = _copy_capture(capture_dir[0], tmp_path / "bad")
    (root / "frames" / "000020" / "cam4.mask.png").write_bytes(b"garbage")
    cap = open_capture(root)
    with pytest.raises(ValueError, match=r"000020/cam4\.mask\.png: not a readable image"):
        cap.masks(20)
    (root / "frames" / "000040" / "cam1.mask.png").unlink()
    with pytest.raises(ValueError, match=r"000040/cam1\.png: missing colour image"):
        cap.masks(40)
    with pytest.raises(ValueError, match=r"000040/cam1\.mask\.png: missing mask"):
        cap.masks(40, source="mask")
    from volcap.hull.silhouettes import write_mask
    write_mask(root / "frames" / "000000" / "cam2.mask.png", np.zeros((10, 10), bool))
    with pytest.raises(ValueError, match=r"cam2\.mask\.png: size 10x10 does not match rig camera cam2"):
        cap.masks(0)
    with pytest.raises(ValueError, match="frame 7 is not listed"):
        cap.masks(7)
    (root / "background" / "cam0.png").unlink()
    with pytest.raises(ValueError, match=r"background/cam0\.png: missing background plate"):
        cap.masks(60)
    (root / "gt" / "000000.json").write_text("{not json")
    with pytest.raises(ValueError, match=r"000000\.json: malformed JSON"):
        cap.gt(0)
    (root / "gt" / "000000.json").write_text(json.dumps({"joints": {"a": [1, 2]}}))
    with pytest.raises(ValueError, match=r"000000\.json: joints\.a: expected \[x, y, z\]"):
        cap.gt(0)
    with np.load(root / "gt" / "000000.npz") as d:
        arrays = {k: d[k] for k in d.files}
    arrays["parts"] = arrays["parts"][:-1]
    np.savez(root / "gt" / "000000.npz", **arrays)
    with pytest.raises(ValueError, match=r"000000\.npz: parts: shape"):
        cap.gt_volume(0)
    with pytest.raises(ValueError, match=r"000020\.npz: missing ground-truth volume"):
        cap.gt_volume(20)


def test_volcap_carve_cli(capture_dir, rig, tmp_path, capsys):
    root, masks, _ = capture_dir
    out = tmp_path / "v.npz"
    rc = volcap_main(["carve", str(root), "--frame", "20", "--out", str(out),
                      "--bounds=-0.5,-0.5,0.5,0.6,0.5,1.5"])
    assert rc == 0 and "voxels" in capsys.readouterr().out
    vol = load_volume(out)
    ref = carve(rig, masks, pitch=0.02, bounds=((-0.5, -0.5, 0.5), (0.6, 0.5, 1.5)))
    assert vol.equals(ref) and vol.n_voxels > 1000
    # Colour frame through background subtraction, cropped output.
    rc = volcap_main(["carve", str(root), "--frame", "60", "--out", str(out), "--pitch", "0.04",
                      "--source", "image", "--crop"])
    assert rc == 0
    v2 = load_volume(out)
    ref2 = carve(rig, masks, pitch=0.04)
    assert v2.n_voxels == ref2.n_voxels and v2.shape == ref2.crop(1)[0].shape


@pytest.mark.parametrize("argv, pattern", [
    (["--frame", "5"], "frame 5 is not in the capture"),
    (["--frame", "0", "--pitch", "0"], "--pitch"),
])
def test_volcap_carve_cli_errors(capture_dir, tmp_path, capsys, argv, pattern):
    rc = volcap_main(["carve", str(capture_dir[0]), "--out", str(tmp_path / "x.npz"), *argv])
    assert rc == 2 and pattern in capsys.readouterr().err
    rc = volcap_main(["carve", str(tmp_path / "nowhere"), "--frame", "0", "--out", str(tmp_path / "x.npz")])
    assert rc == 2 and "not a capture directory" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        volcap_main(["carve", str(capture_dir[0]), "--frame", "0", "--out", "x.npz", "--bounds", "1,2,3"])


def test_capture_yaml_is_plain(capture_dir):
    data = yaml.safe_load((capture_dir[0] / "capture.yaml").read_text())
    assert data == {"format": "volcap-capture", "version": 1, "frames": [0, 20, 40, 60],
                    "fps": 30.0, "source": "test"}
