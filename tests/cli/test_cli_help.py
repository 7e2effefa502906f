"""The three command lines print plain text in their top-level help (no reST markup)."""

from __future__ import annotations

import importlib

import pytest


@pytest.mark.parametrize("module, prog, words", [
    ("mgdb_tools.cli", "mgdb", "author, review and maintain a Model Graph Database"),
    ("volcap.cli", "volcap", "marker-free motion capture from calibrated silhouettes"),
    ("synth.cli", "synth", "synthetic 8-camera captures with ground truth"),
])
def test_top_level_help_is_plain_text(module, prog, words, capsys):
    main = importlib.import_module(module).main
    with pytest.raises(SystemExit) as info:
        main(["--help"])
    assert info.value.code == 0
    out = " ".join(capsys.readouterr().out.split())   # argparse wraps lines
    assert f"{prog}: " in out and words in out
    assert "`" not in out
