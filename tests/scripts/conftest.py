"""The scripts in scripts/ are run as files, not imported as a package: load them by path."""

from __future__ import annotations

import importlib

import pytest


@pytest.fixture
def load_script(repo_root, monkeypatch):
    """``load_script("bench")`` imports ``scripts/bench.py`` as a script would see itself.

    A script's folder is first on ``sys.path`` when it runs, so its siblings
    (``bench_timing``, ``accuracy``) import by bare name; the same holds here.
    """
    monkeypatch.syspath_prepend(str(repo_root / "scripts"))

    def load(name: str):
        return importlib.import_module(name)

    return load
