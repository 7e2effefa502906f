"""`mgdb review` with hostile text: markup in names and ids, bad drafts, the key bar, the table.

Everything a reviewer types or a queue file holds must be shown as typed, a
crash must not be journalled into every later start, and the keys on screen
must be the keys docs/review.md lists.
"""

from __future__ import annotations

import asyncio
import html
import json
import re
from pathlib import Path

import networkx as nx
import numpy as np
import pytest
from textual.app import App

from mgdb_tools.cli import main as mgdb_main
from mgdb_tools.queue import Suggestion, write_queue_item
from mgdb_tools.review import app as app_module
from mgdb_tools.review.app import ReviewApp
from mgdb_tools.review.state import JOURNAL_NAME, ReviewSession, read_journal
from mgdb_tools.textview import wrap_list
from volcap.mgdb.database import create_database

REPO = Path(__file__).resolve().parents[2]
MARKUP = ["[/bold]", "[red]x", "[x]", "oops[/bold]"]
LABELS = {0: "BODY", 1: "HEAD", 2: "ARM_A", 3: "ARM_B", 4: "LEG_A", 5: "LEG_B"}
TOPO = "ARM*2+BODY+HEAD+LEG*2/c0"


def skeleton_graph(cliques=False):
    """Free-limbs skeleton graph: trunk 0, head 1, arms 2-3, legs 4-5 (metres).

    With ``cliques`` the edges are as the pipeline makes them: every pair of
    branches meeting at a junction (shoulder: 0-1-2-3, hip: 0-4-5) is adjacent.
    """
    g = nx.Graph()
    top, hip = np.array([0, 0, 1.4]), np.array([0, 0, 0.9])
    g.add_node(0, length=0.2, volume=0.4, points_m=np.linspace(top, hip, 10),
               end_types=["junction", "junction"])
    ends = {1: (0, 0, 1.7), 2: (-0.8, 0, 1.4), 3: (0.8, 0, 1.4), 4: (-0.2, 0, 0), 5: (0.2, 0, 0)}
    for n, e in ends.items():
        g.add_node(n, length=0.16, volume=0.12, points_m=np.linspace(top if n <= 3 else hip, e, 12),
                   end_types=["junction", "end"])
    groups = [(0, 1, 2, 3), (0, 4, 5)] if cliques else [(0, n) for n in ends]
    for grp in groups:
        g.add_edges_from((a, b) for i, a in enumerate(grp) for b in grp[i + 1:])
    g.graph["cycle_rank"] = 0
    return g


def make_queue(root: Path, item_id="cap-00000", graph=None, suggestions=None):
    db = root / "db"
    create_database(db, "markup-test")
    q = root / "queue"
    graph = skeleton_graph() if graph is None else graph
    labels = {n: LABELS.get(n, "UNLABELED") for n in graph.nodes}
    sugg = suggestions or [Suggestion("syn-0001", 0.01, TOPO, labels)]
    write_queue_item(q, item_id, graph, {"capture": "capA", "frame": 0}, sugg)
    return q, db


def screen_text(app) -> list[str]:
    """The screen as plain text lines, read back from Textual's SVG screenshot."""
    svg = app.export_screenshot()
    rows: dict[float, list] = {}
    for m in re.finditer(r'<text class="[^"]*" x="([\d.]+)" y="([\d.]+)"[^>]*>(.*?)</text>', svg):
        rows.setdefault(float(m.group(2)), []).append((float(m.group(1)), html.unescape(m.group(3))))
    lines = []
    for y in sorted(rows):
        line = ""
        for x, t in sorted(rows[y]):
            line = line.ljust(round(x / 12.2)) + t
        lines.append(line.replace("\xa0", " "))
    return lines


async def _drive(q, db, steps, check, size=(80, 24)):
    s = ReviewSession(q, db, "ann")
    app = ReviewApp(s)
    try:
        async with app.run_test(size=size, notifications=True) as pilot:
            await pilot.pause()
            for step in steps:
                if isinstance(step, str):
                    await pilot.press(step)
                else:
                    await step(pilot)
                await pilot.pause()
            await pilot.pause()
            check(app)
    finally:
        s.close()
    return app


def drive(q, db, steps, check=lambda app: None, size=(80, 24)):
    """Run a fresh app on (q, db): press keys (str) or run coroutines (pilot), then check."""
    return asyncio.run(_drive(q, db, steps, check, size))


def typed(text):
    async def step(pilot):
        await pilot.press(*text)
    return step


def status(app) -> str:
    return str(app.w_status.render())


# ------------------------------------------------------------------ markup

@pytest.mark.parametrize("text", MARKUP)
def test_markup_typed_into_every_text_field_is_shown_as_typed(tmp_path, text):
    q, db = make_queue(tmp_path)
    seen = {}

    def check(app):
        seen["status"] = status(app)
        seen["screen"] = "\n".join(screen_text(app))
        seen["screen_name"] = type(app.screen).__name__
        seen["palette_input"] = app.screen.query_one("Input").value

    drive(q, db, [
        # topology name
        "t", typed(text), "enter",
        # the label picker takes no text: typed markup must change nothing, esc closes it
        "l", typed(text), "escape",
        # the command palette's search field
        "ctrl+p", typed(text),
    ], check)
    assert seen["screen_name"] == "CommandPalette" and seen["palette_input"] == text
    assert seen["status"] == f"cap-00000 undecided · frame 0 · topology: {text}"
    assert f"topology: {text}" in seen["screen"]
    # accepting with that name stores it as typed
    drive(q, db, ["1"])
    rec = read_journal(q / JOURNAL_NAME)[-1]
    assert rec["action"] == "accept" and rec["topology"] == text == rec["entry"]["topology"]


def test_markup_in_queue_ids_models_and_topologies_is_shown_as_typed(tmp_path):
    g = nx.relabel_nodes(skeleton_graph(), {1: "[red]h", 2: "[/bold]"})
    labels = {n: "UNLABELED" for n in g.nodes}
    sugg = [Suggestion("syn[x]", 0.01, "[red]T/c0", labels), Suggestion("m[/b]", 0.2, "[x]/c0", labels)]
    q, db = make_queue(tmp_path, item_id="cap[x]-00000", graph=g, suggestions=sugg)
    seen = {}

    def check(app):
        seen["screen"] = screen_text(app)
        seen["status"] = status(app)

    # f cycles the filter to the suggested topology "[red]T/c0" (shown in the header),
    # down selects branch "[red]h", l opens the picker titled with its id
    drive(q, db, ["f", "f", "down", "l"], check)
    screen = "\n".join(seen["screen"])
    assert "filter: topology [red]T/c0" in screen
    assert "label of branch [red]h" in screen
    assert seen["status"].startswith("cap[x]-00000 undecided")
    drive(q, db, [], lambda app: seen.update(main="\n".join(screen_text(app))))
    for shown in ("syn[x]", "m[/b]", "[red]T/c0", "[x]/c0", "[red]h", "[/bold]"):
        assert shown in seen["main"], shown
    # the notification after a decision names the item as it is
    drive(q, db, ["x"], lambda app: seen.update(after="\n".join(screen_text(app))))
    assert "rejected cap[x]-00000" in seen["after"]


# -------------------------------------------------------------- bad drafts

def test_a_saved_markup_draft_does_not_crash_the_next_start(tmp_path):
    q, db = make_queue(tmp_path)
    with ReviewSession(q, db, "ann") as s:     # as the app journals a typed name
        s.save_draft("cap-00000", {**LABELS, 2: "LOWARM_A"}, "oops[/bold]")
    seen = {}
    drive(q, db, [], lambda app: seen.update(status=status(app), labels=dict(app.labels_of(app.item))))
    assert seen == {"status": "cap-00000 undecided · frame 0 · topology: oops[/bold]",
                    "labels": {**LABELS, 2: "LOWARM_A"}}


def _append_raw(q, rec):
    with open(q / JOURNAL_NAME, "a") as fh:
        fh.write(json.dumps(rec) + "\n")


@pytest.mark.parametrize("bad, message", [
    ({"labels": {"0": "WING"}, "topology": None}, "unknown label 'WING'"),
    ({"labels": {"9": "HEAD"}, "topology": None}, "has no branch '9'"),
    ({"labels": ["BODY"], "topology": None}, "labels is not a mapping"),
    ({"labels": {"0": "BODY"}, "topology": 5}, "topology is not a string"),
])
def test_a_draft_that_does_not_fit_is_reported_and_skipped(tmp_path, bad, message):
    q, db = make_queue(tmp_path)
    _append_raw(q, {"seq": 1, "time": "2024-01-01T00:00:00+00:00", "reviewer": "ann",
                    "action": "draft", "item": "cap-00000", **bad})
    with ReviewSession(q, db, "ann") as s:
        with pytest.raises(ValueError, match=re.escape(message)) as err:
            s.draft("cap-00000")
        assert f"{q / JOURNAL_NAME}: draft seq 1 of cap-00000" in str(err.value)
    seen = {}
    drive(q, db, [], lambda app: seen.update(labels=dict(app.labels_of(app.item)),
                                             topo=app.topologies.get("cap-00000"),
                                             screen="\n".join(screen_text(app))))
    assert seen["labels"] == LABELS and seen["topo"] is None   # suggestion 1, as if no draft
    assert "draft ignored" in seen["screen"]


def test_a_draft_that_cannot_be_drawn_is_dropped_but_a_new_crash_is_not_hidden(tmp_path, monkeypatch):
    q, db = make_queue(tmp_path)
    real = app_module.projection_text

    def fragile(branches, labels, **kw):
        if "LOWARM_A" in labels.values():
            raise RuntimeError("cannot draw LOWARM_A")
        return real(branches, labels, **kw)

    monkeypatch.setattr(app_module, "projection_text", fragile)
    with ReviewSession(q, db, "ann") as s:
        s.save_draft("cap-00000", {**LABELS, 2: "LOWARM_A"}, "named")
    for _ in range(2):  # reported and skipped on every start, never re-crashing
        seen = {}
        drive(q, db, [], lambda app: seen.update(labels=dict(app.labels_of(app.item)),
                                                 status=status(app),
                                                 screen="\n".join(screen_text(app))))
        assert seen["labels"] == LABELS and seen["status"].endswith("topology: auto")
        assert "journalled draft ignored" in seen["screen"]
    # the same failure from an edit made in this session is a crash, not swallowed
    with pytest.raises(RuntimeError, match="cannot draw"):
        drive(q, db, ["down", "down", "l", "home"] + ["down"] * 6 + ["enter"])


def test_mgdb_review_exits_non_zero_when_the_app_crashes(tmp_path, monkeypatch, capsys):
    q, db = make_queue(tmp_path)

    def boom(self):
        raise RuntimeError("drawing failed")

    monkeypatch.setattr(ReviewApp, "run", lambda self: App.run(self, headless=True))
    monkeypatch.setattr(ReviewApp, "refresh_item", boom)
    code = mgdb_main(["review", str(q), "--db", str(db), "--reviewer", "ann"])
    assert code == 1
    assert "stopped on an error" in capsys.readouterr().err
    # and the lock was released: a normal session can open the DB again
    with ReviewSession(q, db, "bob"):
        pass


# ----------------------------------------------------------------- key bar

def _doc_keys() -> list[str]:
    """Keys of the key table in docs/review.md (`1` `2` `3`, `n` / `p`, ...)."""
    text = (REPO / "docs" / "review.md").read_text(encoding="utf-8")
    keys = []
    for line in text.splitlines():
        m = re.match(r"\|\s*(`[^|]*)\|\s*(.*?)\s*\|$", line)
        if m and not m.group(1).startswith("`up"):       # row navigation belongs to the table
            keys += re.findall(r"`([^`]+)`", m.group(1))
    return keys


def _bar_keys(lines: list[str]) -> set[str]:
    """Keys shown in the two key bar lines: `1-3` is 1, 2 and 3; `n/p` is n and p."""
    keys = set()
    for item in re.split(r"\s{2,}", "  ".join(x.strip() for x in lines)):
        key = item.split(" ", 1)[0]
        if re.fullmatch(r"\d-\d", key):
            keys |= {str(k) for k in range(int(key[0]), int(key[2]) + 1)}
        else:
            keys |= set(key.split("/"))
    return keys


def test_key_bar_shows_every_documented_key_and_nothing_else(tmp_path):
    q, db = make_queue(tmp_path)
    seen = {}
    drive(q, db, [], lambda app: seen.update(screen=screen_text(app),
                                             bound={b.key for b in app.BINDINGS}))
    bar = seen["screen"][-2:]
    docs = _doc_keys()
    assert {"1", "2", "3", "a", "l", "t", "x", "s", "u", "f", "n", "p", "v", "ctrl+p", "?", "q"} == set(docs)
    display = {"ctrl+p": "^p"}
    assert _bar_keys(bar) == {display.get(k, k) for k in docs}
    # every documented key is bound (the palette's by Textual)
    names = {"?": "question_mark"}
    assert {names.get(k, k) for k in docs} - {"ctrl+p"} <= seen["bound"]
    joined = "  ".join(bar)
    assert "a accept labels" in joined and "1-3 accept suggestion" in joined and "Keep" not in joined
    for line in bar:
        assert len(line.rstrip()) <= 80


def test_documented_keys_do_what_the_docs_say(tmp_path):
    q, db = make_queue(tmp_path)
    seen = []
    drive(q, db, ["t", typed("named"), "enter"], lambda app: seen.append(app.topologies))
    drive(q, db, ["v"], lambda app: seen.append(app.view))
    drive(q, db, ["a"], lambda app: seen.append(app.session.status("cap-00000")))
    assert seen == [{"cap-00000": "named"}, "top", "accepted"]


# ---------------------------------------------------------- branch table

def test_wrap_list_breaks_between_items_only():
    assert wrap_list(["1", "2", "3", "14"], 4) == ["1,2,", "3,14"]
    assert wrap_list(["1", "2", "3", "14"], 3) == ["1,", "2,", "3,", "14"]
    assert wrap_list(["123456"], 3) == ["123456"]
    assert wrap_list([], 5) == []
    for width in range(1, 12):
        lines = wrap_list([str(i) for i in range(12)], width)
        assert "".join(lines).split(",") == [str(i) for i in range(12)]


def test_adjacency_is_never_cut_with_long_labels(tmp_path):
    g = skeleton_graph(cliques=True)
    long = {0: "HEAD_UPARMS_BODY", 1: "HEAD_BODY_ARMS", 2: "BODY_UPARM", 3: "LOWARM_B",
            4: "BODY_LEGS", 5: "UNLABELED"}
    q, db = make_queue(tmp_path, graph=g, suggestions=[Suggestion("syn-0001", 0.01, "x/c0", long)])
    seen = {}

    def check(app):
        t = app.w_table
        seen["fits"] = (t.virtual_size.width, t.scrollable_content_region.width)
        seen["adj"] = {str(t.get_row_at(i)[0]): str(t.get_row_at(i)[5]) for i in range(t.row_count)}
        seen["screen"] = screen_text(app)

    drive(q, db, [], check)
    width, region = seen["fits"]
    assert width <= region, seen["screen"]
    want = {str(n): ",".join(str(m) for m in sorted(g.neighbors(n), key=str)) for n in g.nodes}
    assert {n: a.replace("\n", "") for n, a in seen["adj"].items()} == want
    assert any("\n" in a for a in seen["adj"].values())  # the trunk's list had to wrap
    for a in seen["adj"].values():  # a wrapped line ends with ",": the list goes on
        assert all(line.endswith(",") for line in a.split("\n")[:-1])
    assert "HEAD_UPARMS_BODY" in "\n".join(seen["screen"])
