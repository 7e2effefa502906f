"""Property-based fuzzing of the file readers: rig, MGDB and capture YAML, volume NPZ, BVH, masks.

Every reader is fed random bytes, byte-mutated valid files and (for the structured
formats) valid files with random parts replaced by random YAML values or arrays.
The only exceptions a reader may raise are the documented ones, ``ValueError`` or
``volcap.errors.VolcapError``, with a message naming the file (docs/formats.md);
anything else (``TypeError``, ``KeyError``, ``zipfile.BadZipFile``, ``struct.error``,
a ``UnicodeDecodeError`` that does not name the file, ...) fails the test. Inputs are
a few kB at most; the deadline only catches a hang.
"""

from __future__ import annotations

import copy
import io
import os
from datetime import timedelta

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from PIL import Image

from synth.bvh import read_bvh
from tests.io.pngfiles import assert_same_as_pil, fix_crcs, png
from volcap.errors import VolcapError
from volcap.hull.cameras import load_rig, rig_to_dict, save_rig, studio8
from volcap.hull.silhouettes import read_mask, write_mask
from volcap.io.capture import open_capture
from volcap.mgdb.database import MGDBError, create_database, load_database, validate_database
from volcap.volume import Volume, load_volume, save_volume

# A fixed sequence of examples in the test suite; VOLCAP_FUZZ_EXAMPLES=N explores N
# fresh random examples per reader instead.
_EXPLORE = int(os.environ.get("VOLCAP_FUZZ_EXAMPLES", "0"))
FUZZ = settings(max_examples=_EXPLORE or 120, derandomize=not _EXPLORE, database=None,
                deadline=timedelta(seconds=20), print_blob=True,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
#: The readers that take milliseconds per example get more of them.
FUZZ_MORE = settings(FUZZ, max_examples=_EXPLORE or 200)


def read_clean(read, path, name: str | None = None):
    """``read(path)``: a result, or ``None`` after a documented error naming the file."""
    try:
        return read(path)
    except (ValueError, VolcapError) as exc:
        named = name or str(path)
        assert named in str(exc), f"{type(exc).__name__} does not name {named}: {exc}"
        return None


# ------------------------------------------------------------------ strategies
@st.composite
def byte_mutations(draw, seed: bytes) -> bytes:
    """``seed`` with a few bytes flipped, set, inserted, deleted, or cut off."""
    data = bytearray(seed)
    for _ in range(draw(st.integers(1, 6))):
        if not data:
            break
        op = draw(st.sampled_from(("flip", "set", "insert", "delete", "truncate", "repeat")))
        i = draw(st.integers(0, len(data) - 1))
        if op == "flip":
            data[i] ^= 1 << draw(st.integers(0, 7))
        elif op == "set":
            data[i] = draw(st.sampled_from((0, 1, 0x7F, 0x80, 0xFF, ord("9"), ord(" "))))
        elif op == "insert":
            data[i:i] = draw(st.binary(min_size=1, max_size=8))
        elif op == "delete":
            del data[i:i + draw(st.integers(1, 16))]
        elif op == "truncate":
            del data[i:]
        else:
            data[i:i] = data[i:i + draw(st.integers(1, 32))]
    return bytes(data)


#: Values that broke readers before: huge integers, NaN, wrong types in the right place.
NASTY = (10 ** 400, -10 ** 400, 2 ** 63, float("nan"), float("inf"), 0, -1, 1.5, True, None,
         "", "x", [], {}, [[1, 2], [3]], {"a": 1})
SCALARS = (st.sampled_from(NASTY) | st.integers(-2 ** 70, 2 ** 70)
           | st.floats(allow_nan=True, allow_infinity=True) | st.text(max_size=8))
YAML_VALUES = st.recursive(
    SCALARS, lambda inner: st.lists(inner, max_size=4)
    | st.dictionaries(st.text(max_size=6) | st.integers(-3, 3), inner, max_size=4),
    max_leaves=12)


def _paths(node, prefix=()):
    """Every path (tuple of keys) into a nested structure, the root excluded."""
    items = node.items() if isinstance(node, dict) else enumerate(node) \
        if isinstance(node, list) else ()
    for k, v in items:
        yield prefix + (k,)
        yield from _paths(v, prefix + (k,))


@st.composite
def structure_mutations(draw, base):
    """A deep copy of ``base`` with up to three values (any depth) replaced or deleted."""
    obj = copy.deepcopy(base)
    for _ in range(draw(st.integers(1, 3))):
        paths = list(_paths(obj))
        if not paths:
            obj = copy.deepcopy(draw(YAML_VALUES))
            continue
        path = draw(st.sampled_from(paths))
        parent = obj
        for k in path[:-1]:
            parent = parent[k]
        action = draw(st.sampled_from(("scalar", "scalar", "value", "delete")))
        if action == "delete":
            del parent[path[-1]]
        else:
            # a copy: NASTY's lists and dicts are shared and must not be mutated later
            parent[path[-1]] = copy.deepcopy(draw(SCALARS if action == "scalar" else YAML_VALUES))
    return obj


def dump(obj) -> bytes:
    return yaml.safe_dump(obj, sort_keys=False, default_flow_style=None).encode()


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    return tmp_path_factory.mktemp("fuzz")


# ------------------------------------------------------------------ rig YAML
RIG = rig_to_dict(studio8(16, 12).subset([0, 1]))


@FUZZ
@given(data=st.one_of(st.binary(max_size=600), byte_mutations(dump(RIG)),
                      structure_mutations(RIG).map(dump)))
def test_rig_reader(work, data):
    path = work / "rig.yaml"
    path.write_bytes(data)
    rig = read_clean(load_rig, path)
    if rig is not None:
        assert len(rig) >= 1 and all(c.width > 0 and c.height > 0 for c in rig)


# ------------------------------------------------------------------ MGDB graph YAML
GRAPH = {"id": "g", "topology": "BODY+HEAD", "provenance": {"kind": "synthetic", "pose": "t"},
         "nodes": [{"id": 0, "label": "BODY", "length": 0.6, "volume": 0.7, "height": 0.5},
                   {"id": 1, "label": "HEAD", "length": 0.4, "volume": 0.3, "height": 0.9}],
         "edges": [[0, 1]]}


@pytest.fixture(scope="module")
def db(work):
    root = work / "db"
    create_database(root, "fuzz")
    return root


def _header(db):
    return yaml.safe_load((db / "mgdb.yaml").read_text())


def _load_and_validate(db):
    """Validation reports (never raises); loading raises MGDBError listing the same problems."""
    problems = validate_database(db)
    named = (f"{db / 'mgdb.yaml'}: ", f"{db / 'graphs' / 'g.yaml'}: ")  # real paths
    assert all(str(p).startswith(named) for p in problems)
    try:
        load_database(db)
    except MGDBError as exc:
        assert problems and str(exc) == "\n".join(str(p) for p in problems)
    else:
        assert not problems


@FUZZ
@given(data=st.one_of(st.binary(max_size=600), byte_mutations(dump(GRAPH)),
                      structure_mutations(GRAPH).map(dump)))
def test_graph_reader(db, data):
    (db / "graphs" / "g.yaml").write_bytes(data)
    try:
        _load_and_validate(db)
    finally:
        (db / "graphs" / "g.yaml").unlink()


@FUZZ
@given(data=st.data())
def test_database_header_reader(db, data):
    original = (db / "mgdb.yaml").read_bytes()
    header = _header(db)
    text = data.draw(st.one_of(byte_mutations(original), structure_mutations(header).map(dump)))
    (db / "graphs" / "g.yaml").write_bytes(dump(GRAPH))
    (db / "mgdb.yaml").write_bytes(text)
    try:
        _load_and_validate(db)
    finally:
        (db / "mgdb.yaml").write_bytes(original)
        (db / "graphs" / "g.yaml").unlink()


# ------------------------------------------------------------------ volume NPZ
def _npz(compressed: bool) -> bytes:
    occ = np.zeros((3, 4, 2), bool)
    occ[1, 1:3, :] = True
    buf = io.BytesIO()
    (np.savez_compressed if compressed else np.savez)(
        buf, occupancy=occ, origin=np.zeros(3), pitch=np.float64(0.02),
        parts=np.where(occ, 0, -1).astype(np.int8), part_names=np.array(["body"]))
    return buf.getvalue()


ARRAYS = hnp.arrays(
    dtype=st.one_of(hnp.boolean_dtypes(), hnp.integer_dtypes(), hnp.floating_dtypes(),
                    hnp.complex_number_dtypes(), hnp.unicode_string_dtypes(max_len=3),
                    hnp.byte_string_dtypes(max_len=3), hnp.datetime64_dtypes(),
                    st.just(np.dtype([("a", "<i4"), ("b", "<f8")]))),
    shape=hnp.array_shapes(min_dims=0, max_dims=4, min_side=0, max_side=3))


@st.composite
def npz_structures(draw) -> bytes:
    keys = draw(st.lists(st.sampled_from(("occupancy", "origin", "pitch", "other")),
                         unique=True, max_size=4))
    arrays = {k: draw(ARRAYS) for k in keys}
    buf = io.BytesIO()
    np.savez(buf, **arrays)
    return buf.getvalue()


@FUZZ_MORE
@given(data=st.one_of(st.binary(max_size=600), byte_mutations(_npz(True)),
                      byte_mutations(_npz(False)), npz_structures()))
def test_volume_reader(work, data):
    path = work / "v.npz"
    path.write_bytes(data)
    vol = read_clean(load_volume, path)
    if vol is not None:
        assert vol.occupancy.dtype == bool and vol.occupancy.size > 0 and vol.pitch > 0


def test_volume_reader_names_empty_grids_and_plain_npy(tmp_path):
    save_volume(Volume(np.zeros((0, 3, 3), bool), (0, 0, 0), 0.02), tmp_path / "empty.npz")
    with pytest.raises(ValueError, match=r"empty\.npz: occupancy: empty grid of shape \(0, 3, 3\)"):
        load_volume(tmp_path / "empty.npz")
    np.save(tmp_path / "plain.npy", np.zeros((2, 2, 2), bool))
    with pytest.raises(ValueError, match=r"plain\.npy: not an NPZ archive"):
        load_volume(tmp_path / "plain.npy")
    (tmp_path / "cut.npz").write_bytes(_npz(True)[:200])
    with pytest.raises(ValueError, match=r"cut\.npz: not a readable NPZ volume"):
        load_volume(tmp_path / "cut.npz")


# ------------------------------------------------------------------ BVH
BVH = """HIERARCHY
ROOT Hips
{
\tOFFSET 0.0 0.0 0.0
\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
\tJOINT Chest
\t{
\t\tOFFSET 0.0 5.0 0.0
\t\tCHANNELS 3 Zrotation Xrotation Yrotation
\t\tEnd Site
\t\t{
\t\t\tOFFSET 0.0 3.0 0.0
\t\t}
\t}
}
MOTION
Frames: 2
Frame Time: 0.0333333
0 1 2 10 20 30 1 2 3
0 1 2 11 21 31 4 5 6
"""
BVH_WORDS = ("{", "}", "JOINT", "End", "Site", "ROOT", "OFFSET", "CHANNELS", "MOTION", "Frames:",
             "Frame", "Time:", "Xrotation", "Yposition", "0", "-1", "3", "6", "1e400", "nan",
             "inf", "99999999999999999999", "\u00b2", "\uff13", "Hips", "x", "")


@st.composite
def bvh_token_mutations(draw) -> bytes:
    lines = [ln.split() for ln in BVH.splitlines()]
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(lines) - 1))
        op = draw(st.sampled_from(("replace", "insert", "drop_line", "dup_line")))
        if op == "drop_line":
            del lines[i]
        elif op == "dup_line":
            lines.insert(i, list(lines[i]))
        else:
            j = draw(st.integers(0, len(lines[i])))
            word = draw(st.sampled_from(BVH_WORDS) | st.text(max_size=4))
            if op == "replace" and j < len(lines[i]):
                lines[i][j] = word
            else:
                lines[i].insert(j, word)
        if not lines:
            break
    return "\n".join(" ".join(ln) for ln in lines).encode("utf-8", "surrogatepass")


@FUZZ_MORE
@given(data=st.one_of(st.binary(max_size=600), byte_mutations(BVH.encode()), bvh_token_mutations()))
def test_bvh_reader(work, data):
    path = work / "m.bvh"
    path.write_bytes(data)
    motion = read_clean(read_bvh, path)
    if motion is not None:
        n_ch = sum(len(c) for c in motion.channels)
        assert motion.frames.shape == (motion.n_frames, n_ch)
        assert np.all(np.isfinite(motion.frames)) and np.all(np.isfinite(motion.offsets))
        if motion.n_frames:
            motion.fk(0)


def test_bvh_reader_deep_nesting_is_a_clean_error(tmp_path):
    depth = 5000
    text = ("HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 0\n"
            + "".join(f"JOINT j{i}\n{{\nOFFSET 0 0 0\nCHANNELS 0\n" for i in range(1, depth))
            + "}\n" * depth + "MOTION\nFrames: 0\nFrame Time: 0.1\n")
    (tmp_path / "deep.bvh").write_text(text)
    with pytest.raises(ValueError, match=r"deep\.bvh:\d+: joint j\d+: hierarchy nested deeper"):
        read_bvh(tmp_path / "deep.bvh")


@pytest.mark.parametrize("edit, message", [
    (("Frames: 2", "Frames: \u00b2"), "Frames: expected a count"),
    (("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation Xrotation Xrotation"),
     "channel Xrotation listed twice"),
    (("OFFSET 0.0 5.0 0.0", "OFFSET 0.0 nan 0.0"), "expected a finite number"),
    (("0 1 2 11 21 31 4 5 6", "0 1 2 11 21 31 4 5 inf"), "frame values must be finite"),
])
def test_bvh_reader_rejects_what_it_cannot_use(tmp_path, edit, message):
    (tmp_path / "m.bvh").write_text(BVH.replace(*edit))
    with pytest.raises(ValueError, match=rf"m\.bvh:\d+: .*{message}"):
        read_bvh(tmp_path / "m.bvh")


# ------------------------------------------------------------------ mask PNG
def _png(mask) -> bytes:
    buf = io.BytesIO()
    Image.fromarray(np.where(mask, 255, 0).astype(np.uint8), "L").save(buf, format="PNG")
    return buf.getvalue()


MASK = np.zeros((6, 7), bool)
MASK[1:4, 2:6] = True


@st.composite
def png_structures(draw):
    """Small images of every mode a mask file might come in, 0/1, 0/255 or other values."""
    mode = draw(st.sampled_from(("1", "L", "I;16", "I", "F", "LA", "RGB", "P")))
    shape = draw(st.tuples(st.integers(1, 6), st.integers(1, 6)))
    values = draw(st.sampled_from(((0, 1), (0, 255), (0, 65535), (0, 1, 255), (0, 128), (7,))))
    a = np.array(draw(st.lists(st.sampled_from(values), min_size=shape[0] * shape[1],
                               max_size=shape[0] * shape[1]))).reshape(shape)
    fmt = "PNG"
    if mode in ("LA", "RGB"):
        img = Image.fromarray(np.stack([a.astype(np.uint8)] * len(mode), -1))
    elif mode == "I;16":
        img = Image.fromarray(a.astype(np.uint16))
    elif mode in ("I", "F"):                    # PNG cannot hold these: TIFF, read as mode I / F
        img, fmt = Image.fromarray(a.astype(np.int32 if mode == "I" else np.float32)), "TIFF"
    else:
        img = Image.fromarray(a.astype(np.uint8)).convert(mode)
    buf = io.BytesIO()
    img.save(buf, format=fmt)
    return buf.getvalue()


@FUZZ_MORE
@given(data=st.one_of(st.binary(max_size=400), byte_mutations(_png(MASK)), png_structures()))
def test_mask_reader(work, data):
    path = work / "m.png"
    path.write_bytes(data)
    m = read_clean(read_mask, path)
    if m is not None:
        assert m.dtype == bool and m.ndim == 2


#: A plain mask with every filter type (rows 0-5: None, Sub, Up, Average, Paeth, Paeth).
PLAIN = png(MASK.astype(np.uint8) * 255, [0, 1, 2, 3, 4, 4], idat_parts=2)


@FUZZ_MORE
@given(data=st.one_of(byte_mutations(_png(MASK)), byte_mutations(PLAIN).map(fix_crcs),
                      png_structures().map(fix_crcs), png_structures()))
def test_fast_mask_reader_is_pil(work, data):
    """``read_mask_fast`` = ``read_mask``: the same array, or the same exception and message.

    The mutations with their CRCs set right reach the fast decoder's own checks (zlib
    stream, sizes, filter types, values) instead of stopping at the first bad CRC.
    """
    path = work / "m.png"
    path.write_bytes(data)
    assert_same_as_pil(path)


@pytest.mark.parametrize("on", [1, 255])
def test_binary_masks_of_0_1_and_0_255_read_the_same(tmp_path, on):
    Image.fromarray(MASK.astype(np.uint8) * on, "L").save(tmp_path / "m.png")
    assert np.array_equal(read_mask(tmp_path / "m.png"), MASK)


def test_16bit_0_1_mask_is_binary(tmp_path):
    Image.fromarray(MASK.astype(np.uint16)).save(tmp_path / "m16.png")
    assert Image.open(tmp_path / "m16.png").mode == "I;16"
    assert np.array_equal(read_mask(tmp_path / "m16.png"), MASK)


def test_soft_mask_is_refused_listing_its_values(tmp_path):
    Image.fromarray((MASK * 200).astype(np.uint8), "L").save(tmp_path / "soft.png")
    with pytest.raises(ValueError, match=r"soft\.png: not a binary mask: 2 grey values \(0, 200\)"):
        read_mask(tmp_path / "soft.png")


def test_all_black_mask_is_empty(tmp_path):
    write_mask(tmp_path / "black.png", np.zeros((5, 5), bool))
    assert not read_mask(tmp_path / "black.png").any()


# ------------------------------------------------------------------ capture.yaml
@FUZZ
@given(data=st.one_of(st.binary(max_size=300),
                      structure_mutations({"format": "volcap-capture", "version": 1,
                                           "frames": [0, 2], "fps": 30.0,
                                           "source": "synth"}).map(dump)))
def test_capture_yaml_reader(work, data):
    root = work / "capture"
    if not (root / "rig.yaml").is_file():
        save_rig(studio8(16, 12).subset([0]), root / "rig.yaml")
    (root / "capture.yaml").write_bytes(data)
    cap = read_clean(open_capture, root, name=str(root))
    if cap is not None:
        assert all(isinstance(f, int) and f >= 0 for f in cap.frames)
