"""The Volume record and its NPZ file (volcap/volume.py)."""

from __future__ import annotations

import io
import zipfile

import numpy as np
import pytest

from volcap.volume import Volume, load_volume, save_volume


def sample(seed=0):
    rng = np.random.default_rng(seed)
    return Volume(rng.random((5, 6, 7)) < 0.3, (0.02, -0.04, 0.1), 0.02)


def test_round_trip(tmp_path):
    v = sample()
    save_volume(v, tmp_path / "v.npz", parts=np.arange(3))
    back = load_volume(tmp_path / "v.npz")
    assert back.equals(v) and back.occupancy.dtype == bool
    np.testing.assert_array_equal(back.origin, v.origin)
    assert back.pitch == 0.02
    with np.load(tmp_path / "v.npz") as d:
        assert set(d.files) == {"occupancy", "origin", "pitch", "parts"}


def test_geometry_helpers():
    v = Volume(np.zeros((4, 4, 4), bool), (1.0, 2.0, 3.0), 0.5)
    np.testing.assert_allclose(v.index_to_world([1, 2, 3]), [1.5, 3.0, 4.5])
    assert v.world_to_index([1.5, 3.0, 4.5]).tolist() == [1, 2, 3]
    occ = np.zeros((6, 6, 6), bool)
    occ[2:4, 1, 5] = True
    c, off = Volume(occ, (0, 0, 0), 1.0).crop(1)
    assert off.tolist() == [1, 0, 4] and c.shape == (4, 3, 3) and c.n_voxels == 2
    # The crop's world coordinates of occupied voxels are unchanged.
    np.testing.assert_allclose(c.occupied_centers(), Volume(occ, (0, 0, 0), 1.0).occupied_centers())


@pytest.mark.parametrize("kwargs, pattern", [
    ({"occupancy": np.zeros((2, 2), bool)}, "3-D"),
    ({"origin": (0, 0)}, "origin"),
    ({"origin": (0, np.nan, 0)}, "origin"),
    ({"pitch": 0.0}, "pitch"),
    ({"pitch": float("inf")}, "pitch"),
])
def test_constructor_errors(kwargs, pattern):
    args = {"occupancy": np.zeros((2, 2, 2), bool), "origin": (0, 0, 0), "pitch": 0.02, **kwargs}
    with pytest.raises(ValueError, match=pattern):
        Volume(**args)


def _npz(path, **arrays):
    np.savez(path, **arrays)
    return path


GOOD = {"occupancy": np.ones((2, 2, 2), bool), "origin": np.zeros(3), "pitch": np.float64(0.02)}


@pytest.mark.parametrize("change, pattern", [
    ({"occupancy": None}, r"v\.npz: missing key\(s\) occupancy"),
    ({"origin": None, "pitch": None}, r"v\.npz: missing key\(s\) origin, pitch"),
    ({"occupancy": np.ones((2, 2), bool)}, r"v\.npz: occupancy: expected a 3-D array"),
    ({"occupancy": np.full((2, 2, 2), 7, np.int32)}, r"v\.npz: occupancy: expected booleans"),
    ({"origin": np.zeros(2)}, r"v\.npz: origin must be 3 finite numbers"),
    ({"pitch": np.float64(-1)}, r"v\.npz: pitch must be a positive"),
    ({"pitch": np.zeros(0)}, r"v\.npz: "),
])
def test_bad_files_name_file_and_key(tmp_path, change, pattern):
    arrays = {k: v for k, v in {**GOOD, **change}.items() if v is not None}
    path = _npz(tmp_path / "v.npz", **arrays)
    with pytest.raises(ValueError, match=pattern):
        load_volume(path)


def test_not_an_npz(tmp_path):
    (tmp_path / "v.npz").write_bytes(b"hello")
    with pytest.raises(ValueError, match=r"v\.npz: not a readable NPZ volume"):
        load_volume(tmp_path / "v.npz")
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        z.writestr("occupancy.npy", b"\x93NUMPY garbage")
    (tmp_path / "w.npz").write_bytes(buf.getvalue())
    with pytest.raises(ValueError, match=r"w\.npz: "):
        load_volume(tmp_path / "w.npz")
    with pytest.raises(FileNotFoundError):
        load_volume(tmp_path / "missing.npz")


def test_object_arrays_are_refused(tmp_path):
    path = _npz(tmp_path / "v.npz", occupancy=np.array([[[None]]], dtype=object),
                origin=np.zeros(3), pitch=np.float64(0.02))
    with pytest.raises(ValueError, match=r"v\.npz: "):
        load_volume(path)


def test_integer_01_occupancy_is_accepted(tmp_path):
    path = _npz(tmp_path / "v.npz", **{**GOOD, "occupancy": np.ones((2, 2, 2), np.uint8)})
    assert load_volume(path).occupancy.dtype == bool


def test_extra_keys_are_ignored_even_pickled_ones(tmp_path):
    # load_volume never unpickles: an object array under an extra key is not read.
    path = _npz(tmp_path / "v.npz", **GOOD, meta=np.array([{"a": 1}], dtype=object))
    assert load_volume(path).n_voxels == 8


def test_save_leaves_no_temporary_files(tmp_path):
    v = sample()
    save_volume(v, tmp_path / "v.npz")
    save_volume(v, tmp_path / "v.npz")
    assert [p.name for p in tmp_path.iterdir()] == ["v.npz"]
