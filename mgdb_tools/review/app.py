"""The ``mgdb review`` Textual app: one queued graph at a time, keyboard first.

All persistence goes through :class:`mgdb_tools.review.state.ReviewSession`; the
app holds the labels being edited (and a typed topology name) for the graph on
screen and journals every edit as a draft, so a killed session resumes with them.
"""

from __future__ import annotations

from rich.text import Text
from textual.app import App, ComposeResult, SystemCommand
from textual.binding import Binding
from textual.containers import Horizontal
from textual.widgets import DataTable, Footer, Header, Static

from mgdb_tools.textview import label_style, projection_text
from volcap.labels import LABELS

from .state import ReviewSession
from .widgets import HelpScreen, LabelPicker, TopologyInput

__all__ = ["ReviewApp"]


class ReviewApp(App):
    """Review a queue of skeleton graphs and accept labelled ones into an MGDB."""

    TITLE = "mgdb review"
    CSS = """
    #main { height: 1fr; }
    #branches { width: 44; height: 1fr; }
    #projection { width: 1fr; height: 1fr; border: round $panel-lighten-2; padding: 0 1; }
    #suggestions { height: 5; border: round $panel-lighten-2; padding: 0 1; }
    #status { height: 1; padding: 0 1; background: $boost; }
    """
    BINDINGS = [
        Binding("1", "accept_suggestion(1)", "Accept", key_display="1-3"),
        Binding("2", "accept_suggestion(2)", "Accept 2", show=False),
        Binding("3", "accept_suggestion(3)", "Accept 3", show=False),
        Binding("a", "accept_current", "Keep"),
        Binding("l", "set_label", "Label"),
        Binding("t", "new_topology", "Topology", show=False),
        Binding("x", "reject", "Reject"),
        Binding("s", "skip", "Skip"),
        Binding("u", "undo", "Undo"),
        Binding("f", "cycle_filter", "Filter"),
        Binding("n", "next_item", "Next", show=False),
        Binding("p", "prev_item", "Prev", show=False),
        Binding("v", "toggle_view", "View", show=False),
        Binding("question_mark", "help", "Help", key_display="?"),
        Binding("q", "quit", "Quit", show=False),
    ]

    def __init__(self, session: ReviewSession):
        super().__init__()
        self.session = session
        self.drafts: dict[str, dict] = {}
        self.topologies: dict[str, str] = {}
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
        yield Footer(compact=True)

    def on_mount(self) -> None:
        self.w_table = table = self.query_one(DataTable)
        self.w_proj = self.query_one("#projection", Static)
        self.w_sugg = self.query_one("#suggestions", Static)
        self.w_status = self.query_one("#status", Static)
        table.add_columns("br", "label", "len", "vol", "deg", "adj")
        self._shown = True
        self.refresh_item()
        table.focus()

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
            saved = self.session.draft(item.id)
            if saved is not None:
                labels = saved["labels"]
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
        for b in item.branches:
            nid = b["id"]
            lab = labels.get(nid, "UNLABELED")
            adj = ",".join(str(m) for m in sorted(g.neighbors(nid), key=str))
            table.add_row(str(nid), Text(lab, style=label_style(lab)), f"{b['length']:.3f}",
                          f"{b['volume']:.3f}", str(b["degree"]), adj or "-", key=str(nid))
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
        self.w_status.update(
            f"{item.id} [b]{st}[/b] · frame {src.get('frame')} · topology: {topo}")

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
        self.notify(msg, timeout=3)
        self.refresh_item()

    def action_accept_suggestion(self, k: int) -> None:
        item = self.item
        if k > len(item.suggestions):
            self.notify(f"no suggestion {k}", severity="warning")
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
            self.notify("nothing to undo", severity="warning")
            return
        self.index = self.session.queue.index(last["item"])
        self.selected = None
        self.notify(f"undid {last['action']} of {last['item']}", timeout=3)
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
                self.notify("no graph matches this filter", severity="warning")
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
