"""Progress bars are drawn on a terminal only: a log file gets no carriage-return lines.

Each long command runs once with its progress shown (no ``--quiet``) and its output
captured, as when it is redirected to a file; the output must hold no ``\\r``.
``volcap estimate`` is checked in tests/cli/test_estimate.py; the shared helper
(volcap.cli.tools.progress_bar) in tests/cli/test_estimate_imports.py.
"""

from __future__ import annotations

import pytest

from mgdb_tools.cli import main as mgdb
from synth.cli import main as synth


@pytest.mark.slow  # renders 1 + 9 bodies with OSMesa: 30-90 s on 2 shared cores
def test_synth_render_and_mgdb_generate_write_no_carriage_returns_to_a_log(tmp_path, capfd):
    assert synth(["render", str(tmp_path / "cap"), "--pose", "t_pose"]) == 0
    assert mgdb(["generate", str(tmp_path / "db"), "--poses", "t_pose"]) == 0
    out, err = capfd.readouterr()
    assert "\r" not in out and "\r" not in err
    assert "1 new" in out  # the commands did report (the check is not on empty output)
