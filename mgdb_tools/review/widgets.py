"""Widgets of the review app: the key bar and the modal screens (label picker, topology name, help)."""

from __future__ import annotations

from rich.markup import escape
from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Vertical
from textual.screen import ModalScreen
from textual.widget import Widget
from textual.widgets import Input, OptionList, Static
from textual.widgets.option_list import Option

from mgdb_tools.textview import label_style
from volcap.labels import LABELS

HELP = """\
[b]mgdb review[/b]: label captured skeleton graphs for the MGDB

 1 2 3   accept suggestion 1, 2 or 3 as it is
 a       accept the current labels (after relabelling)
 up/down select a branch      l  set its label (Table 1)
 t       name a new topology for this graph
 x       reject the graph     s  skip (stay undecided)
 u       undo the last accept/reject (survives restarts)
 f       filter: all / undecided / by suggested topology
 n p     next / previous graph     v  front/top view
 ctrl+p  command palette   ?  this help   q  quit

Every decision is journalled in QUEUE/decisions.jsonl
before the database is written; restarting resumes at
the next undecided graph.  (esc closes)"""


def key_bar_lines(keys, width: int) -> list[Text]:
    """Lay out ``(key, description)`` pairs into lines of at most ``width`` cells.

    Pairs are never split; a line holds as many as fit, two spaces apart.
    """
    lines: list[Text] = []
    line = Text()
    for key, desc in keys:
        item = Text.assemble((key, "bold"), " ", desc)
        if line.cell_len and line.cell_len + 2 + item.cell_len > width:
            lines.append(line)
            line = Text()
        if line.cell_len:
            line.append("  ")
        line.append_text(item)
    if line.cell_len or not lines:
        lines.append(line)
    return lines


class KeyBar(Widget):
    """Every shown key binding of the app, wrapped onto as many lines as needed.

    Textual's ``Footer`` is one line and scrolls the rest out of sight; at 80
    columns that hid half of the keys, so this bar wraps instead.
    """

    DEFAULT_CSS = """
    KeyBar { height: 2; background: $footer-background; color: $footer-description-foreground; padding: 0 1; }
    """

    def __init__(self, keys, id: str | None = None):
        super().__init__(id=id)
        self.keys = list(keys)

    def render(self) -> Text:
        width = max(1, self.content_size.width or 78)
        return Text("\n").join(key_bar_lines(self.keys, width))


class LabelPicker(ModalScreen[str | None]):
    """Choose a Table 1 label for the selected branch."""

    BINDINGS = [Binding("escape", "cancel", "Cancel")]
    DEFAULT_CSS = """
    LabelPicker { align: center middle; }
    LabelPicker > Vertical { width: 40; height: 22; border: thick $accent; background: $surface; }
    LabelPicker OptionList { height: 1fr; }
    """

    def __init__(self, node, current: str):
        super().__init__()
        self.node = node
        self.current = current

    def compose(self) -> ComposeResult:
        options = [Option(Text(f"{lab.name:<18} {lab.n_joints} joints", style=label_style(lab.name)),
                          id=lab.name) for lab in LABELS.values()]
        with Vertical() as v:
            v.border_title = f"label of branch {escape(str(self.node))}"
            yield OptionList(*options, id="labels")

    def on_mount(self) -> None:
        ol = self.query_one(OptionList)
        ol.highlighted = list(LABELS).index(self.current) if self.current in LABELS else 0
        ol.focus()

    def on_option_list_option_selected(self, event: OptionList.OptionSelected) -> None:
        self.dismiss(event.option.id)

    def action_cancel(self) -> None:
        self.dismiss(None)


class TopologyInput(ModalScreen[str | None]):
    """Type a new topology class name (empty: back to the automatic name)."""

    BINDINGS = [Binding("escape", "cancel", "Cancel")]
    DEFAULT_CSS = """
    TopologyInput { align: center middle; }
    TopologyInput > Vertical { width: 60; height: 5; border: thick $accent; background: $surface; }
    """

    def __init__(self, current: str = ""):
        super().__init__()
        self.current = current

    def compose(self) -> ComposeResult:
        with Vertical() as v:
            v.border_title = "new topology name (enter: set, empty: automatic)"
            yield Input(value=self.current, placeholder="e.g. arms-crossed", id="topology")

    def on_input_submitted(self, event: Input.Submitted) -> None:
        self.dismiss(event.value.strip())

    def action_cancel(self) -> None:
        self.dismiss(None)


class HelpScreen(ModalScreen[None]):
    BINDINGS = [Binding("escape,question_mark,q", "close", "Close")]
    DEFAULT_CSS = """
    HelpScreen { align: center middle; }
    HelpScreen > Static { width: 62; height: auto; border: thick $accent; background: $surface; padding: 0 1; }
    """

    def compose(self) -> ComposeResult:
        yield Static(HELP)

    def action_close(self) -> None:
        self.dismiss(None)
