"""volcap.io.maskpng: the fast mask reader gives PIL's arrays and PIL's errors, file for file.

Ground truth: :func:`volcap.hull.silhouettes.read_mask` (PIL) on the same file.
"""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from tests.fixtures.masks import render_shape_mask
from tests.fixtures.solids import stick_figure
from volcap.hull.cameras import studio8
from volcap.hull.silhouettes import read_mask, write_mask
from volcap.io import maskpng
from volcap.io.maskpng import binary_mask, decode_mask_png, png_header, read_mask_fast

pyspng = pytest.importorskip("pyspng")

H, W = 96, 128


def _person(seed=0):
    """The exact silhouette of the capsule person in one studio view, with speckle."""
    rng = np.random.default_rng(seed)
    m = render_shape_mask(studio8(W, H).cameras[seed % 8], stick_figure())
    assert m.any()
    return m | (rng.random((H, W)) < 0.01)


def _same_as_pil(path):
    """Both readers on one file: equal arrays, or the same exception and message."""
    try:
        want = read_mask(path)
    except Exception as exc:  # noqa: BLE001 - compared, not swallowed
        with pytest.raises(type(exc)) as got:
            read_mask_fast(path)
        assert str(got.value) == str(exc)
        return None
    got = read_mask_fast(path)
    assert got.dtype == bool and np.array_equal(got, want)
    return got


def test_0_255_synthetic_mask_decoded_by_libspng_equal_to_pil(tmp_path):
    m = _person()
    p = tmp_path / "cam0.mask.png"
    write_mask(p, m)
    data = p.read_bytes()
    assert png_header(data) == (W, H, 8, 0)
    fast = decode_mask_png(data)
    assert fast is not None and np.array_equal(fast, m)   # the fast path was taken
    assert np.array_equal(_same_as_pil(p), m)


@pytest.mark.parametrize("kind", ["0/1", "0/255", "black", "mode 1", "16-bit", "soft", "rgb",
                                  "two values", "truncated", "not a png", "interlaced"])
def test_every_kind_of_file_reads_as_pil_reads_it(tmp_path, kind):
    m = _person(1)
    p = tmp_path / "m.png"
    if kind == "0/1":
        Image.fromarray(m.astype(np.uint8), "L").save(p)
    elif kind == "0/255":
        Image.fromarray(np.where(m, 255, 0).astype(np.uint8), "L").save(p)
    elif kind == "black":
        Image.fromarray(np.zeros((H, W), np.uint8), "L").save(p)
    elif kind == "mode 1":
        Image.fromarray(m).convert("1").save(p)
    elif kind == "16-bit":
        Image.fromarray(np.where(m, 65535, 0).astype(np.uint16)).save(p)
    elif kind == "soft":
        Image.fromarray(np.where(m, 250, 3).astype(np.uint8), "L").save(p)
    elif kind == "two values":   # 0, 1 and 255 mixed: not binary either way
        Image.fromarray(np.where(m, 255, 0).astype(np.uint8) | (~m).astype(np.uint8), "L").save(p)
    elif kind == "rgb":
        Image.fromarray(np.stack([np.where(m, 255, 0).astype(np.uint8)] * 3, -1), "RGB").save(p)
    elif kind == "truncated":
        write_mask(p, m)
        p.write_bytes(p.read_bytes()[:60])
    elif kind == "not a png":
        p.write_bytes(b"hello")
    elif kind == "interlaced":
        Image.fromarray(np.where(m, 255, 0).astype(np.uint8), "L").save(p, interlace=1)
    got = _same_as_pil(p)
    if kind in ("0/1", "0/255", "mode 1", "16-bit", "interlaced"):
        assert np.array_equal(got, m)
    elif kind == "black":
        assert got is not None and not got.any()
    else:
        assert got is None   # an error, the same one


def test_without_pyspng_the_pil_reader_is_used(tmp_path, monkeypatch):
    m = _person(2)
    p = tmp_path / "m.png"
    write_mask(p, m)
    monkeypatch.setattr(maskpng, "pyspng", None)
    assert decode_mask_png(p.read_bytes()) is None
    assert np.array_equal(read_mask_fast(p), m)


def test_binary_mask_rules():
    a = np.zeros((4, 5), np.uint8)
    assert binary_mask(a).dtype == bool and not binary_mask(a).any()
    a[1, 2] = 255
    assert np.array_equal(binary_mask(a), a == 255)
    a[1, 2] = 1
    assert np.array_equal(binary_mask(a), a == 1)
    a[0, 0] = 255   # 0, 1 and 255
    assert binary_mask(a) is None
    assert binary_mask(np.full((2, 2), 7, np.uint8)) is None


def test_missing_file_raises_like_pil(tmp_path):
    with pytest.raises(FileNotFoundError):
        read_mask(tmp_path / "none.png")
    with pytest.raises(FileNotFoundError):
        read_mask_fast(tmp_path / "none.png")
