"""Atomic writes give files the mode an ordinary open() would, and name a directory target."""

from __future__ import annotations

import os
import stat

import numpy as np
import pytest

from volcap.hull.silhouettes import write_mask
from volcap.io.atomic import atomic_open, atomic_write_bytes, atomic_write_text
from volcap.mgdb.database import create_database
from volcap.volume import Volume, save_volume


@pytest.fixture(params=[0o022, 0o077, 0o002])
def umask(request):
    old = os.umask(request.param)
    try:
        yield request.param
    finally:
        os.umask(old)


def _mode(path) -> int:
    return stat.S_IMODE(os.stat(path).st_mode)


def _plain_open_mode(tmp_path) -> int:
    ref = tmp_path / "reference.txt"
    with open(ref, "w") as fh:
        fh.write("x")
    return _mode(ref)


def test_new_files_get_the_umask_mode(tmp_path, umask):
    expected = 0o666 & ~umask
    assert _plain_open_mode(tmp_path) == expected   # the ground truth: what open() does
    atomic_write_text(tmp_path / "a.txt", "hello")
    atomic_write_bytes(tmp_path / "b.bin", b"\0\1")
    write_mask(tmp_path / "m.png", np.eye(4, dtype=bool))
    save_volume(Volume(np.ones((2, 2, 2), bool), (0, 0, 0), 0.02), tmp_path / "v.npz")
    create_database(tmp_path / "db", "test")
    for p in ("a.txt", "b.bin", "m.png", "v.npz", "db/mgdb.yaml"):
        assert _mode(tmp_path / p) == expected, p
    assert (tmp_path / "a.txt").read_text() == "hello"


def test_replacing_keeps_the_existing_mode(tmp_path, umask):
    target = tmp_path / "keep.txt"
    target.write_text("old")
    os.chmod(target, 0o640)
    atomic_write_text(target, "new")
    assert target.read_text() == "new" and _mode(target) == 0o640
    os.chmod(target, 0o604)
    atomic_write_bytes(target, b"newer")
    assert _mode(target) == 0o604


def test_no_temporary_file_left_behind(tmp_path):
    with pytest.raises(RuntimeError):
        with atomic_open(tmp_path / "x.txt") as fh:
            fh.write("partial")
            raise RuntimeError("boom")
    assert list(tmp_path.iterdir()) == []


def test_directory_as_target_is_named(tmp_path):
    out = tmp_path / "outdir"
    out.mkdir()
    with pytest.raises(IsADirectoryError) as info:
        atomic_write_text(out, "x")
    assert info.value.filename == str(out)
    assert "directory" in info.value.strerror
    assert list(out.iterdir()) == [] and sorted(p.name for p in tmp_path.iterdir()) == ["outdir"]


def test_cli_out_directory_error_names_it(tmp_path, capsys):
    from volcap.cli import main

    out = tmp_path / "outdir"
    out.mkdir()
    vol = tmp_path / "v.npz"
    save_volume(Volume(np.pad(np.ones((6, 6, 6), bool), 2), (0, 0, 0), 0.02), vol)
    rc = main(["skeleton", str(vol), "--json", str(out)])
    err = capsys.readouterr().err
    assert rc == 2
    assert f"{out}: is a directory" in err and ".tmp" not in err
