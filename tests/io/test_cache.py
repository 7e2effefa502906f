"""volcap.io.cache: the size cap removes the least recently used entries and nothing else."""

from __future__ import annotations

import os

import numpy as np
import pytest

from volcap.io import cache as cache_mod
from volcap.io.cache import CACHE_MAX_ENV, load_arrays, prune, store_arrays

MIB = 1 << 20


def entry(n_bytes: int, seed: int) -> dict:
    return {"a": np.random.default_rng(seed).integers(0, 255, n_bytes, dtype=np.uint8)}


def stored(directory):
    return sorted(p.name for p in directory.iterdir() if cache_mod._ENTRY.fullmatch(p.name))


def age(path, seconds_ago: float):
    t = os.stat(path).st_mtime - seconds_ago
    os.utime(path, (t, t))


def test_store_keeps_the_directory_under_the_cap_oldest_first(tmp_path, monkeypatch):
    monkeypatch.setenv(CACHE_MAX_ENV, "2.5")       # room for two 1 MiB entries
    for i in range(3):
        assert store_arrays(tmp_path, b"key %d" % i, entry(MIB, i))
        age(cache_mod._path(tmp_path, b"key %d" % i), 100 - 10 * i)
    store_arrays(tmp_path, b"key 3", entry(MIB, 3))
    assert load_arrays(tmp_path, b"key 0") is None and load_arrays(tmp_path, b"key 1") is None
    for i in (2, 3):
        got = load_arrays(tmp_path, b"key %d" % i)
        assert got is not None and np.array_equal(got["a"], entry(MIB, i)["a"])
    assert sum(p.stat().st_size for p in tmp_path.iterdir()) <= 2.5 * MIB


def test_a_hit_makes_an_entry_recent(tmp_path, monkeypatch):
    monkeypatch.setenv(CACHE_MAX_ENV, "2.5")
    for i in range(2):
        store_arrays(tmp_path, b"key %d" % i, entry(MIB, i))
        age(cache_mod._path(tmp_path, b"key %d" % i), 100 - 10 * i)
    assert load_arrays(tmp_path, b"key 0") is not None     # key 0 is now the newest
    store_arrays(tmp_path, b"key 2", entry(MIB, 2))
    assert load_arrays(tmp_path, b"key 0") is not None
    assert load_arrays(tmp_path, b"key 1") is None


def test_the_entry_just_stored_survives_a_cap_below_its_size(tmp_path, monkeypatch):
    monkeypatch.setenv(CACHE_MAX_ENV, "0.5")
    store_arrays(tmp_path, b"old", entry(MIB, 0))
    store_arrays(tmp_path, b"new", entry(MIB, 1))
    assert stored(tmp_path) == [cache_mod._path(tmp_path, b"new").name]
    assert load_arrays(tmp_path, b"new") is not None


def test_prune_leaves_files_that_are_not_entries(tmp_path):
    store_arrays(tmp_path, b"k", entry(1000, 0))
    others = [tmp_path / ".abc.npz.0123456789abcdef.tmp", tmp_path / "notes.txt",
              tmp_path / ("f" * 31 + ".npz")]
    for p in others:
        p.write_bytes(b"x" * 5000)
    removed = prune(tmp_path, 0)
    assert removed == [cache_mod._path(tmp_path, b"k")]
    assert all(p.exists() for p in others)


@pytest.mark.parametrize("value", ["lots", "", "-3"])
def test_a_bad_cap_setting_does_not_stop_a_store(tmp_path, monkeypatch, value):
    monkeypatch.setenv(CACHE_MAX_ENV, value)
    store_arrays(tmp_path, b"old", entry(1000, 1))
    assert store_arrays(tmp_path, b"k", entry(1000, 0))
    # unreadable: the default cap keeps both; negative: like any cap below the size
    kept = {"lots": 2, "": 2, "-3": 1}[value]
    assert len(stored(tmp_path)) == kept
    assert load_arrays(tmp_path, b"k") is not None


def test_prune_of_a_missing_or_disabled_directory_is_no_error(tmp_path):
    assert prune(None, 0) == []
    assert prune(tmp_path / "absent", 0) == []
