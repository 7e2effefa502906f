"""The review's first screen with a warm ``mgdb.index``: no graph file is parsed.

Before the index the review parsed every graph file of the database twice (38-45 s
for the shipped one). With the index built by an earlier command, opening a
session and drawing the first screen must read the database from the index only;
without it, the same run parses the graph files (so the check can fail).
"""

from __future__ import annotations

import shutil
from pathlib import Path

from tests.mgdb_tools.test_review import make_queue, run_app
from volcap.io import yamlio
from volcap.mgdb.database import load_database
from volcap.mgdb.index import INDEX_NAME

REPO = Path(__file__).resolve().parents[2]


def _parsed_graph_files(q, db, monkeypatch) -> list[str]:
    parsed: list[str] = []
    real = yamlio.load_yaml

    def recording(text, source="<string>"):
        parsed.append(str(source))
        return real(text, source)

    with monkeypatch.context() as m:
        m.setattr(yamlio, "load_yaml", recording)
        run_app(q, db, [])
    return [p for p in parsed if Path(p).parent == db / "graphs"]


def test_first_screen_parses_no_graph_file_when_the_index_is_warm(tmp_path, monkeypatch):
    q, db = make_queue(tmp_path)
    shipped = sorted((REPO / "mgdb" / "graphs").glob("*.yaml"))[:25]
    for f in shipped:
        shutil.copy2(f, db / "graphs" / f.name)
    assert len(load_database(db)) == 25            # an earlier command builds the index
    assert (db / INDEX_NAME).is_file()
    assert _parsed_graph_files(q, db, monkeypatch) == []
    (db / INDEX_NAME).unlink()
    cold = _parsed_graph_files(q, db, monkeypatch)
    # without the index every file is parsed, each once
    assert sorted(Path(p).name for p in cold) == [f.name for f in shipped]
