"""volcap.io.maskpng: the fast mask reader gives PIL's arrays and PIL's errors, file for file.

Ground truth: :func:`volcap.hull.silhouettes.read_mask` (PIL) on the same file. The
plain-PNG decoder (zlib-ng and the compiled unfilter) meets every filter type, chunk
layout and flaw from ``tests/io/pngfiles.py``; it must decode the plain binary masks
and hand everything else on.
"""

from __future__ import annotations

import io
import zlib

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from PIL import Image

from tests.fixtures.masks import render_shape_mask
from tests.fixtures.solids import stick_figure
from tests.io.pngfiles import adam7_rows, assert_same_as_pil, chunk, filter_rows, fix_crcs, png
from volcap.hull.cameras import studio8
from volcap.hull.silhouettes import read_mask, write_mask
from volcap.io import maskpng
from volcap.io.capture import CaptureWriter, open_capture
from volcap.io.maskpng import binary_mask, decode_mask_png, png_header, read_mask_fast

H, W = 96, 128


def _person(seed=0):
    """The exact silhouette of the capsule person in one studio view, with speckle."""
    rng = np.random.default_rng(seed)
    m = render_shape_mask(studio8(W, H).cameras[seed % 8], stick_figure())
    assert m.any()
    return m | (rng.random((H, W)) < 0.01)



def test_0_255_synthetic_mask_decoded_fast_equal_to_pil(tmp_path):
    m = _person()
    p = tmp_path / "cam0.mask.png"
    write_mask(p, m)
    data = p.read_bytes()
    assert png_header(data) == (W, H, 8, 0)
    fast = decode_mask_png(data)
    assert fast is not None and np.array_equal(fast, m)   # the fast path was taken
    assert np.array_equal(assert_same_as_pil(p), m)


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
    got = assert_same_as_pil(p)
    if kind in ("0/1", "0/255", "mode 1", "16-bit", "interlaced"):
        assert np.array_equal(got, m)
    elif kind == "black":
        assert got is not None and not got.any()
    else:
        assert got is None   # an error, the same one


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


# ------------------------------------------------------------------ the plain-PNG decoder
def _plain_mask(h=H, w=W, on=255, seed=3):
    rng = np.random.default_rng(seed)
    m = np.zeros((h, w), bool)
    m[h // 4:3 * h // 4 + 1, w // 3:2 * w // 3 + 1] = True
    m |= rng.random((h, w)) < 0.05
    return m.astype(np.uint8) * on


def _check_file(path, data, decoded_here: bool):
    """Same as PIL, and decoded by the plain decoder exactly when ``decoded_here``."""
    path.write_bytes(data)
    got = assert_same_as_pil(path)
    plain = decode_mask_png(data)
    if decoded_here:
        assert plain is not None and plain.dtype == bool and np.array_equal(plain, got)
    else:
        assert plain is None
    return got


def test_capture_writer_masks_take_the_plain_path(tmp_path):
    rig = studio8(W, H)
    masks = [_person(i) for i in range(8)]
    with CaptureWriter(tmp_path / "cap", rig) as w:
        w.write_masks(0, masks)
    cap = open_capture(tmp_path / "cap")
    got = cap.masks(0, source="mask")
    for cam, m, g in zip(rig.cameras, masks, got):
        data = (tmp_path / "cap" / "frames" / "000000" / f"{cam.name}.mask.png").read_bytes()
        assert np.array_equal(decode_mask_png(data), m)
        assert g.dtype == bool and np.array_equal(g, m)


@pytest.mark.parametrize("on", [1, 255])
@pytest.mark.parametrize("filters", [0, 1, 2, 3, 4, "mixed"])
def test_every_filter_type_decodes_as_pil(tmp_path, filters, on):
    img = _plain_mask(on=on)
    if filters == "mixed":
        filters = list(np.random.default_rng(5).integers(0, 5, img.shape[0]))
    got = _check_file(tmp_path / "m.png", png(img, filters), True)
    assert np.array_equal(got, img == on)


@pytest.mark.parametrize("width", [1, 3, 1023])
def test_odd_widths(tmp_path, width):
    img = _plain_mask(h=5, w=width, seed=width)
    filters = [0, 1, 2, 3, 4]
    assert np.array_equal(_check_file(tmp_path / "m.png", png(img, filters), True), img == 255)


@pytest.mark.parametrize("kind", ["black", "all 255", "all 1", "3 IDATs", "empty IDAT", "stored",
                                  "level 9"])
def test_plain_layouts(tmp_path, kind):
    img = _plain_mask()
    if kind == "black":
        img = np.zeros_like(img)
    elif kind.startswith("all"):
        img = np.full_like(img, int(kind.split()[1]))
    parts = {"3 IDATs": 3, "empty IDAT": 1}.get(kind, 1)
    level = {"stored": 0, "level 9": 9}.get(kind, 6)
    data = png(img, 4, idat_parts=parts, level=level)
    if kind == "empty IDAT":  # a zero-length IDAT chunk among the others is allowed
        i = data.index(b"IDAT") - 4
        data = data[:i] + chunk(b"IDAT", b"") + data[i:]
    got = _check_file(tmp_path / "m.png", data, True)
    assert np.array_equal(got, img != 0)


def _flip_in_stream(data: bytes, offset: int) -> bytes:
    """A bit flipped in the zlib stream of the first IDAT, its CRC made right again."""
    b = bytearray(data)
    b[data.index(b"IDAT") + 4 + offset] ^= 0x10
    return fix_crcs(bytes(b))


def _declined(kind: str) -> bytes:
    img = _plain_mask()
    raw = filter_rows(img, 2)
    if kind == "grey values":
        return png(np.where(img > 0, 128, 0).astype(np.uint8), 1)
    if kind == "1 and 255":
        return png(np.where(img > 0, 255, 1).astype(np.uint8), 4)
    if kind == "filter 5":
        return png(img, [0] * 10 + [5] + [0] * (H - 11))
    if kind == "text before":
        return png(img, 2, before=[chunk(b"tEXt", b"Comment\x00mask")])
    if kind == "phys and time":
        return png(img, 2, before=[chunk(b"pHYs", bytes(9))], after=[chunk(b"tIME", bytes(7))])
    if kind == "bad IDAT crc":
        return png(img, 2).replace(chunk(b"IDAT", zlib.compress(raw)),
                                   chunk(b"IDAT", zlib.compress(raw), crc=1))
    if kind == "bad IHDR crc":
        d = bytearray(png(img, 2))
        d[29] ^= 0xFF
        return bytes(d)
    if kind == "bad IEND crc":
        return png(img, 2, iend=False) + chunk(b"IEND", b"", crc=0)
    if kind == "truncated IDAT":
        d = png(img, 2)
        return d[:d.index(b"IDAT") + 40]
    if kind == "corrupt stream":
        return _flip_in_stream(png(img, 2), 30)
    if kind == "bad adler":
        return _flip_in_stream(png(img, 2), len(zlib.compress(raw)) - 1)
    if kind == "short stream":
        return png(raw=raw[:-(W + 1)], shape=(H, W))
    if kind == "long stream":
        return png(raw=raw + raw[:W + 1], shape=(H, W))
    if kind == "junk after stream":
        return png(stream=zlib.compress(raw) + b"junk", shape=(H, W))
    if kind == "data after IEND":
        return png(img, 2, trailing=b"\x00" * 5)
    if kind == "no IEND":
        return png(img, 2, iend=False)
    if kind == "zero width":
        return png(raw=b"", shape=(H, 0))
    if kind == "interlace flag":
        return png(img, 2, interlace=1)
    if kind == "16-bit header":
        return png(raw=raw, shape=(H, W // 2), depth=16)
    if kind == "palette header":
        return png(img, 2, colour=3)
    raise AssertionError(kind)


@pytest.mark.parametrize("kind", ["grey values", "1 and 255", "filter 5", "text before",
                                  "phys and time", "bad IDAT crc", "bad IHDR crc", "bad IEND crc",
                                  "truncated IDAT", "corrupt stream", "bad adler", "short stream",
                                  "long stream", "junk after stream", "data after IEND", "no IEND",
                                  "zero width", "interlace flag", "16-bit header",
                                  "palette header"])
def test_flawed_or_other_files_go_to_pil(tmp_path, kind):
    _check_file(tmp_path / "m.png", _declined(kind), False)


@pytest.mark.parametrize("filters", [0, 4])
def test_adam7_interlaced_goes_to_pil(tmp_path, filters):
    img = _plain_mask(h=21, w=13)
    data = png(raw=adam7_rows(img, filters), shape=img.shape, interlace=1)
    assert np.array_equal(_check_file(tmp_path / "m.png", data, False), img == 255)


@pytest.mark.parametrize("mode", ["1", "P", "I;16", "LA"])
def test_other_modes_written_by_pil(tmp_path, mode):
    img = _plain_mask()
    buf = io.BytesIO()
    if mode == "I;16":
        Image.fromarray(img.astype(np.uint16) * 257).save(buf, format="PNG")
    elif mode == "LA":
        Image.fromarray(np.stack([img, img], -1), "LA").save(buf, format="PNG")
    else:
        Image.fromarray(img, "L").convert(mode).save(buf, format="PNG")
    _check_file(tmp_path / "m.png", buf.getvalue(), False)


def test_standard_zlib_inflates_the_same(tmp_path, monkeypatch):
    img = _plain_mask()
    data = png(img, list(np.arange(H) % 5))
    want = decode_mask_png(data)
    monkeypatch.setattr(maskpng, "_inflate", zlib)
    assert np.array_equal(decode_mask_png(data), want)
    assert decode_mask_png(_declined("corrupt stream")) is None


def test_decompression_bomb_limit_goes_to_pil(tmp_path, monkeypatch):
    data = png(_plain_mask(), 0)
    monkeypatch.setattr(Image, "MAX_IMAGE_PIXELS", H * W - 1)
    assert decode_mask_png(data) is None


@pytest.fixture(scope="module")
def scratch(tmp_path_factory):
    return tmp_path_factory.mktemp("hyp") / "m.png"


@st.composite
def small_pngs(draw, binary: bool):
    h, w = draw(st.integers(1, 12)), draw(st.integers(1, 12))
    if binary:
        on = draw(st.sampled_from((1, 255)))
        values = st.sampled_from((0, on))
    else:
        values = st.integers(0, 255)
    img = np.array(draw(st.lists(values, min_size=h * w, max_size=h * w)), np.uint8).reshape(h, w)
    filters = draw(st.lists(st.integers(0, 4), min_size=h, max_size=h))
    return img, png(img, filters, idat_parts=draw(st.integers(1, 3)))


@settings(max_examples=150, derandomize=True, database=None, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(case=small_pngs(binary=True))
def test_random_binary_masks_decode_here_as_pil(scratch, case):
    img, data = case
    got = _check_file(scratch, data, True)
    assert np.array_equal(got, img != 0)


@settings(max_examples=150, derandomize=True, database=None, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(case=small_pngs(binary=False))
def test_random_grey_images_decode_here_exactly_when_binary(scratch, case):
    img, data = case
    values = set(np.unique(img).tolist())
    _check_file(scratch, data, values <= {0, 1} or values <= {0, 255})
