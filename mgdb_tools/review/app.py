"""The ``mgdb review`` Textual app: one queued graph at a time, keyboard first.

All persistence goes through :class:`mgdb_tools.review.state.ReviewSession`; the
app holds the labels being edited (and a typed topology name) for the graph on
screen and journals every edit as a draft, so a killed session resumes with them.

Everything shown that comes from a file or the reviewer (item and graph ids,
topology names, model names, messages) is drawn as plain text, never parsed as
Textual markup: a name such as ``oops[/bold]`` is shown as typed. A journalled
draft that cannot be loaded or drawn is reported and left out, so a bad draft
cannot stop the next session from starting.
"""

from __future__ import annotations

from rich.text import Text
from textual.app import App, ComposeResult, SystemCommand
from textual.binding import Binding
from textual.containers import Horizontal
from textual.widgets import DataTable, Header, Static

from mgdb_tools.textview import label_style, projection_text, wrap_list
from volcap.labels import LABELS

from .state import ReviewSession
from .widgets import HelpScreen, KeyBar, LabelPicker, TopologyInput

__all__ = ["ReviewApp", "BRANCH_TABLE_WIDTH", "DRAWING_MIN_WIDTH"]

#: Character cells the branch table may take: the screen width less
#: DRAWING_MIN_WIDTH, but at least BRANCH_TABLE_WIDTH. The adjacency column
#: wraps between ids to fit; the table grows past it only when a single id does
#: not fit. At 80 columns this leaves the skeleton drawing 32 cells (28 inside
#: its border), enough to tell arms from legs in the front view.
BRANCH_TABLE_WIDTH = 44
DRAWING_MIN_WIDTH = 32
#: Cells of the branch table that are not column content: 6 columns with one
#: cell of padding either side, and the vertical scroll bar (2).
_TABLE_CHROME = 6 * 2 + 2


class ReviewApp(App):
    """Review a queue of skeleton graphs and accept labelled ones into an MGDB."""

    TITLE = "mgdb review"
    CSS = """
    #main { height: 1fr; }
    #branches { width: auto; height: 1fr; }
    #projection { width: 1fr; height: 1fr; border: round $panel-lighten-2; padding: 0 1; }
    #suggestions { height: 5; border: round $panel-lighten-2; padding: 0 1; }
    #status { height: 1; padding: 0 1; background: $boost; }
    """
    BINDINGS = [
        # The key bar shows every binding with show=True, as docs/review.md lists them.
        Binding("1", "accept_suggestion(1)", "accept suggestion", key_display="1-3"),
        Binding("2", "accept_suggestion(2)", "accept suggestion 2", show=False),
        Binding("3", "accept_suggestion(3)", "accept suggestion 3", show=False),
        Binding("a", "accept_current", "accept labels"),
        Binding("l", "set_label", "label"),
        Binding("t", "new_topology", "topology"),
        Binding("x", "reject", "reject"),
        Binding("s", "skip", "skip"),
        Binding("u", "undo", "undo"),
        Binding("f", "cycle_filter", "filter"),
        Binding("n", "next_item", "next/prev", key_display="n/p"),
        Binding("p", "prev_item", "previous", show=False),
        Binding("v", "toggle_view", "view"),
        Binding("question_mark", "help", "help", key_display="?"),
        Binding("q", "quit", "quit"),
    ]

    def __init__(self, session: ReviewSession):
        super().__init__()
        self.session = session
        self.drafts: dict[str, dict] = {}
        self.topologies: dict[str, str] = {}
        # Items whose labels on screen come from a journalled draft of an earlier session.
        self.resumed_drafts: set[str] = set()
        self.view = "front"
        self.filter = "all"
        start = session.next_undecided(0)
        self.index = 0 if start is None else start
        self.selected = None

    # ---------------------------------------------------------------- layout
    def compose(self) -> ComposeResult:
        yield Header()
        with Horizontal(id="main"):
            yield DataTable(id="branches", cursor_type="row", zebra_stripes=False)
            yield Static(id="projection")
        yield Static(id="suggestions")
        yield Static(id="status")
        yield KeyBar(self.shown_keys(), id="keys")

    def on_mount(self) -> None:
        self.w_table = table = self.query_one(DataTable)
        self.w_proj = self.query_one("#projection", Static)
        self.w_sugg = self.query_one("#suggestions", Static)
        self.w_status = self.query_one("#status", Static)
        table.add_columns("br", "label", "len", "vol", "deg", "adj")
        self._shown = True
        self.refresh_item()
        table.focus()

    def shown_keys(self) -> list[tuple[str, str]]:
        """(key, description) of every binding the key bar shows, the palette's last."""
        keys = [(self.get_key_display(b), b.description) for b in self.BINDINGS if b.show]
        palette = Binding(self.COMMAND_PALETTE_BINDING, "command_palette", "commands")
        return keys + [(self.get_key_display(palette), palette.description)]

    def say(self, message: str, **kwargs) -> None:
        """A notification shown as plain text (ids and names may contain ``[``)."""
        self.notify(message, markup=False, **kwargs)

    def get_system_commands(self, screen):
        yield from super().get_system_commands(screen)
        for name, action, help_ in [
            ("Accept suggestion 1", "accept_suggestion(1)", "accept the best model's labels"),
            ("Accept current labels", "accept_current", "accept the labels as edited"),
            ("Set branch label", "set_label", "pick a Table 1 label for the selected branch"),
            ("New topology name", "new_topology", "name a topology class for this graph"),
            ("Reject graph", "reject", "do not add this graph to the database"),
            ("Skip graph", "skip", "leave undecided, go to the next one"),
            ("Undo last decision", "undo", "undo the last accept or reject"),
            ("Filter graphs", "cycle_filter", "all / undecided / by suggested topology"),
        ]:
            yield SystemCommand(name, help_, lambda a=action: self.run_action(a))

    # ----------------------------------------------------------------- state
    @property
    def item(self):
        return self.session.items[self.index]

    def labels_of(self, item) -> dict:
        if item.id not in self.drafts:
            d = self.session.decision(item.id)
            try:
                saved = self.session.draft(item.id)
            except ValueError as exc:
                self.say(f"draft ignored: {exc}", severity="warning", timeout=10)
                saved = None
            if saved is not None:
                labels = saved["labels"]
                self.resumed_drafts.add(item.id)
                if saved["topology"]:
                    self.topologies.setdefault(item.id, saved["topology"])
            elif d and d["action"] == "accept":
                labels = {n["id"]: n["label"] for n in d["entry"]["nodes"]}
            elif item.suggestions:
                labels = dict(item.suggestions[0].labels)
            else:
                labels = {}
            self.drafts[item.id] = {n: labels.get(n, "UNLABELED") for n in item.graph.nodes}
        return self.drafts[item.id]

    def _filter_options(self) -> list[str]:
        topos = sorted({it.suggestions[0].topology for it in self.session.items if it.suggestions})
        return ["all", "undecided"] + [f"topology {t}" for t in topos]

    def _visible(self, i: int) -> bool:
        it = self.session.items[i]
        if self.filter == "undecided":
            return self.session.status(it.id) is None
        if self.filter.startswith("topology "):
            return bool(it.suggestions) and it.suggestions[0].topology == self.filter[9:]
        return True

    def _step(self, direction: int, undecided_only: bool = False) -> bool:
        n = len(self.session.items)
        for k in range(1, n + 1):
            i = (self.index + direction * k) % n
            if self._visible(i) and (not undecided_only or self.session.status(self.session.items[i].id) is None):
                if i == self.index and undecided_only:
                    break
                self.index, self.selected = i, None
                return True
        return False

    # --------------------------------------------------------------- drawing
    def refresh_item(self) -> None:
        """Redraw the current item; a resumed draft that cannot be drawn is dropped."""
        try:
            self._draw_item()
        except Exception as exc:
            item_id = self.item.id if self.session.items else None
            if item_id not in self.resumed_drafts:
                raise
            # Drawing a draft journalled by an earlier session failed: show the item
            # without it rather than fail again on every start.
            self.resumed_drafts.discard(item_id)
            self.drafts.pop(item_id, None)
            self.topologies.pop(item_id, None)
            self.session.ignore_draft(item_id)
            self.say(f"{item_id}: journalled draft ignored, it could not be shown "
                     f"({type(exc).__name__}: {exc})", severity="error", timeout=10)
            self._draw_item()

    def _draw_item(self) -> None:
        s = self.session
        n = len(s.items)
        self.sub_title = (f"{self.index + 1} of {n} · {s.n_decided} decided"
                          + ("" if self.filter == "all" else f" · filter: {self.filter}"))
        if not n:
            self.w_status.update("queue is empty")
            return
        item = self.item
        labels = self.labels_of(item)
        table = self.w_table
        table.clear()
        g = item.graph
        rows = []
        for b in item.branches:
            nid = b["id"]
            lab = labels.get(nid, "UNLABELED")
            adj = [str(m) for m in sorted(g.neighbors(nid), key=str)]
            rows.append((str(nid), lab, f"{b['length']:.3f}", f"{b['volume']:.3f}", str(b["degree"]), adj))
        # The adjacency column wraps between ids (never inside one) so that the
        # table fits its budget; the other columns are as wide as their widest
        # cell or header ("len"/"vol" are 5).
        budget = max(BRANCH_TABLE_WIDTH, self.size.width - DRAWING_MIN_WIDTH)
        fixed = (max([2] + [len(r[0]) for r in rows]) + max([5] + [len(r[1]) for r in rows])
                 + 5 + 5 + max([3] + [len(r[4]) for r in rows]))
        adj_width = max(3, budget - _TABLE_CHROME - fixed)
        for nid, lab, length, volume, degree, adj in rows:
            lines = wrap_list(adj, adj_width) or ["-"]
            table.add_row(Text(nid), Text(lab, style=label_style(lab)), length, volume, degree,
                          Text("\n".join(lines)), key=nid, height=len(lines))
        nodes = [b["id"] for b in item.branches]
        if self.selected not in nodes:
            self.selected = nodes[0] if nodes else None
        if self.selected is not None:
            table.move_cursor(row=nodes.index(self.selected), animate=False)
        self._draw_projection()
        self._draw_rest()

    def _draw_projection(self) -> None:
        item, labels, proj = self.item, self.labels_of(self.item), self.w_proj
        proj.border_title = "front (x-z)" if self.view == "front" else "top (x-y)"
        pts = [(b["id"], b[self.view]) for b in item.branches if self.view in b]
        if pts:
            w = max(10, proj.content_size.width or 30)
            h = max(5, proj.content_size.height or 12)
            proj.update(projection_text(pts, labels, width=w, height=h, selected=self.selected))
        else:
            proj.update("(no skeleton points in this queue item)")

    def _draw_rest(self) -> None:
        s, item, labels = self.session, self.item, self.labels_of(self.item)
        sug = Text()
        for i, sg in enumerate(item.suggestions[:3], 1):
            if i > 1:
                sug.append("\n")
            same = sg.labels == labels
            sug.append(f"{i} ", style="bold")
            sug.append(f"{sg.model:<16} cost {sg.cost:7.4f}  {sg.topology}"[:70],
                       style="bold" if same else "")
        if not item.suggestions:
            sug.append("no suggestions (queue built without a database)")
        box = self.w_sugg
        box.border_title = "suggestions"
        box.update(sug)
        st = s.status(item.id) or "undecided"
        topo = self.topologies.get(item.id) or "auto"
        src = item.source
        self.w_status.update(Text.assemble(
            str(item.id), " ", (st, "bold"), f" · frame {src.get('frame')} · topology: ", str(topo)))

    def on_resize(self) -> None:
        if getattr(self, "_shown", False):
            self.call_after_refresh(self.refresh_item)

    def on_data_table_row_highlighted(self, event: DataTable.RowHighlighted) -> None:
        key = event.row_key.value if event.row_key is not None else None
        for b in self.item.branches:
            if str(b["id"]) == key and b["id"] != self.selected:
                self.selected = b["id"]
                self._draw_projection()
                break

    # --------------------------------------------------------------- actions
    def _after_decision(self, msg: str) -> None:
        moved = self._step(+1, undecided_only=True)
        if not moved and self.session.next_undecided(0) is None:
            msg += " · all graphs decided"
        self.say(msg, timeout=3)
        self.refresh_item()

    def action_accept_suggestion(self, k: int) -> None:
        item = self.item
        if k > len(item.suggestions):
            self.say(f"no suggestion {k}", severity="warning")
            return
        labels = {n: item.suggestions[k - 1].labels.get(n, "UNLABELED") for n in item.graph.nodes}
        self.drafts[item.id] = labels
        mid = self.session.accept(item.id, labels, topology=self.topologies.get(item.id),
                                  suggestion=k)
        self._after_decision(f"accepted {item.id} as {mid}")

    def action_accept_current(self) -> None:
        item = self.item
        mid = self.session.accept(item.id, self.labels_of(item), topology=self.topologies.get(item.id))
        self._after_decision(f"accepted {item.id} as {mid}")

    def action_reject(self) -> None:
        self.session.reject(self.item.id)
        self._after_decision(f"rejected {self.item.id}")

    def action_skip(self) -> None:
        self.session.skip(self.item.id)
        if not self._step(+1, undecided_only=True):
            self._step(+1)
        self.refresh_item()

    def action_undo(self) -> None:
        last = self.session.undo()
        if last is None:
            self.say("nothing to undo", severity="warning")
            return
        self.index = self.session.queue.index(last["item"])
        self.selected = None
        self.say(f"undid {last['action']} of {last['item']}", timeout=3)
        self.refresh_item()

    def action_next_item(self) -> None:
        self._step(+1)
        self.refresh_item()

    def action_prev_item(self) -> None:
        self._step(-1)
        self.refresh_item()

    def action_cycle_filter(self) -> None:
        options = self._filter_options()
        self.filter = options[(options.index(self.filter) + 1) % len(options)] \
            if self.filter in options else "all"
        if not self._visible(self.index):
            if not self._step(+1):
                self.say("no graph matches this filter", severity="warning")
        self.refresh_item()

    def action_toggle_view(self) -> None:
        self.view = "top" if self.view == "front" else "front"
        self.refresh_item()

    def action_set_label(self) -> None:
        item, node = self.item, self.selected
        if node is None:
            return

        def done(choice):
            if choice in LABELS:
                self.labels_of(item)[node] = choice
                self.session.save_draft(item.id, self.labels_of(item), self.topologies.get(item.id))
                self.refresh_item()

        self.push_screen(LabelPicker(node, self.labels_of(item).get(node, "UNLABELED")), done)

    def action_new_topology(self) -> None:
        item = self.item

        def done(name):
            if name is None:
                return
            if name:
                self.topologies[item.id] = name
            else:
                self.topologies.pop(item.id, None)
            self.session.save_draft(item.id, self.labels_of(item), self.topologies.get(item.id))
            self.refresh_item()

        self.push_screen(TopologyInput(self.topologies.get(item.id, "")), done)

    def action_help(self) -> None:
        self.push_screen(HelpScreen())
