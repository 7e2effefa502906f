"""Fixtures shared by every test folder.

The analytic solids, their exact silhouettes and the hand-built skeleton graphs
live in :mod:`tests.fixtures` (import them from there); this file holds the
pytest fixtures built on them.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from tests.fixtures.solids import stick_figure, to_volume

REPO_ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session", autouse=True)
def private_cache_dir(tmp_path_factory) -> Path:
    """Caches (the carving tables, volcap.io.cache) go to a fresh directory, not the user's.

    Set in the environment, so subprocesses started by tests use it too.
    """
    old = os.environ.get("VOLCAP_CACHE_DIR")
    path = tmp_path_factory.mktemp("volcap-cache")
    os.environ["VOLCAP_CACHE_DIR"] = str(path)
    yield path
    if old is None:
        os.environ.pop("VOLCAP_CACHE_DIR", None)
    else:
        os.environ["VOLCAP_CACHE_DIR"] = old


@pytest.fixture(scope="session")
def repo_root() -> Path:
    """The checkout the tests run from (holds volcap/, synth/, mgdb_tools/, scripts/)."""
    return REPO_ROOT


@pytest.fixture(scope="session")
def stick_volume():
    """The 2 cm capsule person of :func:`tests.fixtures.solids.stick_figure` as a Volume.

    Session-scoped: callers must not modify it (copy ``.occupancy`` first).
    """
    return to_volume(stick_figure())
