"""The carving tables' cache (volcap.io.cache): same hull with and without it, never trusted damaged."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.fixtures.masks import render_shape_mask
from tests.fixtures.solids import stick_figure
from volcap.hull import carving as carving_mod
from volcap.hull.cameras import studio8
from volcap.hull.carving import Carver
from volcap.io.cache import cache_dir, load_arrays, store_arrays

PITCH = 0.04
REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def case():
    rig = studio8(160, 120)
    fig = stick_figure()
    return rig, [render_shape_mask(c, fig) for c in rig]


def _same_arrays(xs, ys) -> bool:
    return all(np.array_equal(x, y) and x.dtype == y.dtype for x, y in zip(xs, ys))


def same_tables(a: Carver, b: Carver) -> bool:
    return (all(np.array_equal(x, y) for x, y in zip(a.bounds, b.bounds))
            and np.array_equal(a.ilo, b.ilo) and a.shape == b.shape
            and _same_arrays((a._rects, a._unseen), (b._rects, b._unseen)))


def same_hit_tables(a: Carver, b: Carver) -> bool:
    return (_same_arrays(a.hit_tables(), b.hit_tables())
            and _same_arrays(a.part_tables(), b.part_tables()))


def no_kernels(monkeypatch):
    """Make computing any table fail, so a carver that is built read them from the cache."""
    def refuse(*a, **k):
        raise AssertionError("carving table computed although the cache holds it")
    for name in ("footprints", "view_counts"):
        monkeypatch.setattr(carving_mod.kern, name, refuse)
    for name in ("hit_masks", "unseen_counts", "part_footprints", "part_hit_masks"):
        monkeypatch.setattr(carving_mod.hkern, name, refuse)
    monkeypatch.setattr(carving_mod, "common_bounds", refuse)


def test_cached_tables_give_the_same_hull(case, tmp_path, monkeypatch):
    rig, masks = case
    plain = Carver(rig, PITCH, cache=False)
    first = Carver(rig, PITCH, cache=tmp_path)          # computes and stores
    assert len(list(tmp_path.iterdir())) == 2           # common box, footprints
    first.hit_tables()
    assert len(list(tmp_path.iterdir())) == 3           # the hit masks
    ref = plain.carve(masks, min_views=6)
    # stores the view counts and (the hit masks in use) each block's unseen voxels of 6
    # views and its octants' hit masks
    assert first.carve(masks, min_views=6).equals(ref) and first.last_stats["hit_masks"]
    assert len(list(tmp_path.iterdir())) == 6
    seen = {m: plain.seen_by(m) for m in (1, 6, 8)}
    plain.hit_tables(), plain.part_tables()
    kept = plain._unseen_kept(6)
    no_kernels(monkeypatch)
    warm = Carver(rig, PITCH, cache=tmp_path)
    assert same_tables(warm, plain) and same_hit_tables(warm, plain)
    assert np.array_equal(warm._unseen_kept(6), kept)
    assert warm.carve(masks, min_views=6).equals(ref)
    assert warm.carve(masks).equals(plain.carve(masks))
    for m, want in seen.items():
        assert all(np.array_equal(a, b) for a, b in zip(warm.seen_by(m), want))


def test_other_pitch_box_or_rig_is_another_entry(case, tmp_path):
    rig, _ = case
    Carver(rig, PITCH, cache=tmp_path)
    n = len(list(tmp_path.iterdir()))
    Carver(rig, PITCH * 2, cache=tmp_path)
    assert len(list(tmp_path.iterdir())) == n + 1       # same common box, new footprints
    box = ((-0.5, -0.5, 0.0), (0.5, 0.5, 1.8))
    c = Carver(rig, PITCH, box, cache=tmp_path)
    assert same_tables(c, Carver(rig, PITCH, box, cache=False))
    other = studio8(200, 150)
    assert same_tables(Carver(other, PITCH, cache=tmp_path), Carver(other, PITCH, cache=False))


@pytest.mark.parametrize("damage", [
    lambda p: p.write_bytes(p.read_bytes()[: len(p.read_bytes()) // 2]),   # truncated
    lambda p: p.write_bytes(p.read_bytes()[:-40] + bytes(40)),             # tail zeroed
    lambda p: p.write_bytes(b"garbage"),
    lambda p: p.write_bytes(b""),
], ids=["truncated", "zeroed", "garbage", "empty"])
def test_damaged_cache_file_is_ignored_and_rewritten(case, tmp_path, damage):
    rig, masks = case
    plain = Carver(rig, PITCH, cache=False)
    Carver(rig, PITCH, cache=tmp_path).seen_by(6)
    files = sorted(tmp_path.iterdir())
    for f in files:
        damage(f)
    again = Carver(rig, PITCH, cache=tmp_path)
    assert same_tables(again, plain)
    assert again.carve(masks, min_views=6).equals(plain.carve(masks, min_views=6))
    assert sorted(tmp_path.iterdir()) == files          # rewritten in place, nothing left over
    assert all(f.stat().st_size > 100 for f in files)


def test_a_flipped_array_byte_is_caught(tmp_path):
    key = b"some key"
    store_arrays(tmp_path, key, {"a": np.arange(1000, dtype=np.int64)})
    (f,) = tmp_path.iterdir()
    data = bytearray(f.read_bytes())
    i = data.find(np.arange(1000, dtype=np.int64)[500:501].tobytes())
    data[i] ^= 1
    f.write_bytes(bytes(data))
    assert load_arrays(tmp_path, key) is None
    store_arrays(tmp_path, key, {"a": np.arange(1000, dtype=np.int64)})
    assert np.array_equal(load_arrays(tmp_path, key)["a"], np.arange(1000))


def test_a_file_of_another_key_is_not_used(tmp_path):
    store_arrays(tmp_path, b"key one", {"a": np.zeros(3)})
    (f,) = tmp_path.iterdir()
    store_arrays(tmp_path, b"key two", {"a": np.ones(3)})
    other = next(p for p in tmp_path.iterdir() if p != f)
    other.write_bytes(f.read_bytes())                   # key two's name, key one's contents
    assert load_arrays(tmp_path, b"key two") is None
    assert np.array_equal(load_arrays(tmp_path, b"key one")["a"], np.zeros(3))


def test_unwritable_or_disabled_cache_is_no_error(case, tmp_path, monkeypatch):
    rig, masks = case
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    c = Carver(rig, PITCH, cache=blocker / "cache")     # mkdir fails: computed, not stored
    assert c.carve(masks).equals(Carver(rig, PITCH, cache=False).carve(masks))
    monkeypatch.setenv("VOLCAP_CACHE_DIR", "off")
    assert cache_dir("carving") is None
    monkeypatch.setenv("VOLCAP_CACHE_DIR", str(tmp_path / "c"))
    assert cache_dir("carving") == tmp_path / "c" / "carving"
    monkeypatch.delenv("VOLCAP_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache_dir("carving") == tmp_path / "xdg" / "volcap" / "carving"


def test_cache_files_are_plain_arrays_without_pickle(case, tmp_path):
    rig, _ = case
    Carver(rig, PITCH, cache=tmp_path).seen_by(6)
    for f in tmp_path.iterdir():
        with np.load(f, allow_pickle=False) as z:          # would raise on an object array
            assert all(z[name].dtype != object for name in z.files)


@pytest.mark.slow
def test_two_processes_filling_the_cache_at_once(case, tmp_path):
    """Each renames a complete file into place; whichever survives verifies and is used."""
    rig, masks = case
    code = ("import sys; from volcap.hull.cameras import studio8; "
            "from volcap.hull.carving import Carver; "
            "print(int(Carver(studio8(160, 120), 0.04, cache=sys.argv[1]).seen_by(6)[0].sum()))")
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    procs = [subprocess.Popen([sys.executable, "-c", code, str(tmp_path)], env=env,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(2)]
    outs = [p.communicate(timeout=300) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], outs
    want = int(Carver(rig, PITCH, cache=False).seen_by(6)[0].sum())
    assert [int(o) for o, _ in outs] == [want, want]
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]
    assert len(list(tmp_path.iterdir())) == 3
    warm = Carver(rig, PITCH, cache=tmp_path)
    assert same_tables(warm, Carver(rig, PITCH, cache=False))
    assert warm.carve(masks, min_views=6).equals(Carver(rig, PITCH, cache=False).carve(masks, min_views=6))
