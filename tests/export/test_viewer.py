"""`volcap view`: the page's data, and the page itself in headless Chromium (screenshots
of two frames, the DOM after the hash selects a frame)."""

from __future__ import annotations

import json
import queue
import shutil
import subprocess
import threading
import urllib.request

import numpy as np
import pytest
from PIL import Image

from synth.frames import iter_library_frames, write_capture
from tests.export.truth import CHAINS, result_from_truth
from volcap.cli import main as volcap
from volcap.export.viewer import THREE_VERSION, serve, viewer_data, viewer_html
from volcap.hull.cameras import studio8
from volcap.io.capture import open_capture

BACKGROUND = np.array([0x1C, 0x1C, 0x24])


def test_page_data_and_inlined_three(gt_joints):
    doc = result_from_truth(gt_joints[:3], failed=(1,))
    data = viewer_data(doc, title="t")
    assert [f["frame"] for f in data["frames"]] == [0, 1, 2]
    assert data["frames"][1]["error"] == "empty hull" and data["frames"][0]["model"] == "syn-0000"
    assert not data["sides_known"] and ["wrist_a", "hand_a"] in data["bones"]
    used = {lab["name"] for lab in data["labels"] if lab["used"]}
    assert used == set(CHAINS)
    page = viewer_html(data)
    assert f'const t="{THREE_VERSION.split(".")[1]}"' in page   # three.js r170 inlined
    assert "<script src" not in page and "http" not in page.split("three-src")[0]


def chromium():
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if exe is None:
        pytest.skip("Chromium is not installed (scripts/setup.sh installs the Debian package)")
    return exe


def browse(url, *args):
    cmd = [chromium(), "--headless=new", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
           "--enable-unsafe-swiftshader", "--hide-scrollbars", "--window-size=800,600",
           "--virtual-time-budget=15000", *args, url]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=180)


def screenshot(page, frame, out):
    browse(f"{page.as_uri()}#frame={frame}", f"--screenshot={out}")
    return np.asarray(Image.open(out).convert("RGB")).astype(int)


def colour_classes(img):
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    return {"red": int(((r > 140) & (g < 90) & (b < 90)).sum()),
            "green": int(((g > 120) & (r < 110) & (b < 110)).sum()),
            "cyan": int(((g > 140) & (b > 140) & (r < 90)).sum()),
            "blue": int(((b > 150) & (r < 110) & (g < 140)).sum())}


def _check_body(img, min_pixels):
    h, w, _ = img.shape
    centre = img[h // 6: h - 60, w // 3: 2 * w // 3]   # the body is framed in the middle
    differs = np.abs(centre - BACKGROUND).sum(axis=2) > 60
    assert differs.sum() > min_pixels, differs.sum()
    classes = colour_classes(centre)
    assert sum(v > 30 for v in classes.values()) >= 2, classes


@pytest.mark.slow
def test_page_in_chromium_shows_the_body_and_the_hash_selects_the_frame(gt_joints, tmp_path):
    doc = result_from_truth(gt_joints[:4], failed=(2,))
    (tmp_path / "r.json").write_text(json.dumps(doc))
    page = tmp_path / "v.html"
    assert volcap(["view", str(tmp_path / "r.json"), "--html", str(page)]) == 0
    a, b = screenshot(page, 0, tmp_path / "a.png"), screenshot(page, 3, tmp_path / "b.png")
    _check_body(a, 400)
    assert (np.abs(a - b).sum(axis=2) > 30).sum() > 100   # another frame, another pose
    dom = browse(f"{page.as_uri()}#frame=2", "--dump-dom").stdout
    assert 'data-state="ready"' in dom and 'data-frame="2"' in dom
    assert "FAILED: empty hull" in dom
    dom = browse(f"{page.as_uri()}#frame=3", "--dump-dom").stdout
    assert 'data-frame="3"' in dom and "model syn-0003" in dom


@pytest.mark.slow
def test_page_with_capture_shows_labelled_hull_voxels(tmp_path):
    write_capture(tmp_path / "cap", list(iter_library_frames(["t_pose"])),
                  rig=studio8(width=320, height=240), progress=False)
    cap = open_capture(tmp_path / "cap")
    doc = result_from_truth([cap.gt(0)["joints"]])
    (tmp_path / "r.json").write_text(json.dumps(doc))
    page = tmp_path / "v.html"
    assert volcap(["view", str(tmp_path / "r.json"), "--capture", str(tmp_path / "cap"),
                   "--html", str(page)]) == 0
    data = viewer_data(doc, capture=cap)
    hull = data["frames"][0]["hull"]
    assert hull is not None and hull["n"] > 1000
    img = screenshot(page, 0, tmp_path / "h.png")
    _check_body(img, 3000)   # voxels fill the silhouette, not only the skeleton lines
    dom = browse(f"{page.as_uri()}#frame=0", "--dump-dom").stdout
    assert f'data-voxels="{hull["n"]}"' in dom


def test_serve_answers_with_the_page(tmp_path):
    page = tmp_path / "p.html"
    page.write_text("<html>volcap page</html>")
    urls = queue.Queue()
    threading.Thread(target=serve, args=(page, 0), kwargs={"ready": urls.put}, daemon=True).start()
    url = urls.get(timeout=10)
    assert url.startswith("http://127.0.0.1:") and url.endswith("/p.html")
    with urllib.request.urlopen(url, timeout=10) as answer:
        assert b"volcap page" in answer.read()


@pytest.mark.slow
def test_moving_the_slider_shows_another_frame(gt_joints, tmp_path):
    """The slider's input event (as a user dragging it fires) selects the frame: the
    page is loaded with a script that moves the slider once the viewer is ready."""
    doc = result_from_truth(gt_joints[:4])
    (tmp_path / "r.json").write_text(json.dumps(doc))
    page = tmp_path / "v.html"
    assert volcap(["view", str(tmp_path / "r.json"), "--html", str(page)]) == 0
    drag = ("<script>addEventListener('load', () => setTimeout(() => {"
            "const s = document.getElementById('slider'); s.value = '3';"
            "s.dispatchEvent(new Event('input'));}, 200));</script></body>")
    moved = tmp_path / "moved.html"
    moved.write_text(page.read_text(encoding="utf-8").replace("</body>", drag), encoding="utf-8")
    before = browse(page.as_uri(), "--dump-dom").stdout
    after = browse(moved.as_uri(), "--dump-dom").stdout
    assert 'data-state="ready"' in after and 'data-frame="0"' in before and "model syn-0003" not in before
    assert 'data-frame="3"' in after and "model syn-0003" in after
