"""Modal screens of the review app: label picker, topology name, help."""

from __future__ import annotations

from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Vertical
from textual.screen import ModalScreen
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
            v.border_title = f"label of branch {self.node}"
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
