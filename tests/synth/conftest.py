"""Fixtures shared by the synth tests."""

from __future__ import annotations

import pytest

from synth.body import load_body


@pytest.fixture(scope="module")
def body():
    """The shipped MakeHuman body at rest (a fresh one per module: tests may pose it)."""
    return load_body()
