"""Reading YAML safely and fast, with errors that name the file.

Every YAML file the toolkit reads goes through :func:`load_yaml`: libyaml's C
parser (``yaml.CSafeLoader``) where PyYAML was built with it, else the
pure-Python ``yaml.SafeLoader``. Both construct plain data only (mappings,
lists, strings, numbers, booleans, null, timestamps), never arbitrary objects.

Used by the readers of rigs, capture directories and the MGDB, so that a broken
file gives ``file: problem``, never a traceback from inside yaml.
"""

from __future__ import annotations

from pathlib import Path

import yaml

from volcap.errors import VolcapError

__all__ = ["SAFE_LOADER", "MalformedYAMLError", "load_yaml", "read_yaml", "read_yaml_mapping"]

#: The safe loader used for every read. The C one parses the shipped MGDB
#: (3,749 graph files) in 2.9 s instead of 20.7 s (2-core machine, docs/performance.md).
SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class MalformedYAMLError(VolcapError, ValueError):
    """Text that is not valid YAML.

    ``str()`` is ``"<source>: malformed YAML at line <n>: <problem>"``;
    ``source``, ``line`` (1-based, or None when the parser gives none) and
    ``problem`` are kept for callers that report problems their own way.
    """

    def __init__(self, source: str, problem: str, line: int | None = None):
        self.source, self.problem, self.line = str(source), str(problem), line
        where = f" at line {line}" if line is not None else ""
        super().__init__(f"{self.source}: malformed YAML{where}: {self.problem}")


def load_yaml(text: str, source: str | Path = "<string>"):
    """Parse ``text`` with :data:`SAFE_LOADER`; ``source`` names it in errors.

    Raises
    ------
    MalformedYAMLError
        If ``text`` is not valid YAML.
    """

    try:
        return yaml.load(text, Loader=SAFE_LOADER)
    except RecursionError:
        raise MalformedYAMLError(str(source), "nested too deeply") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise MalformedYAMLError(str(source), problem,
                                 mark.line + 1 if mark is not None else None) from None


def read_yaml(path: str | Path):
    """:func:`load_yaml` the contents of a UTF-8 file (``OSError`` if unreadable).

    Raises
    ------
    MalformedYAMLError
        If the file is not UTF-8 text or not valid YAML.
    """

    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise MalformedYAMLError(str(path), f"not UTF-8 text (byte {exc.start}: {exc.reason})") from None
    return load_yaml(text, path)


def read_yaml_mapping(path: str | Path) -> dict:
    """:func:`read_yaml` a file that must hold a mapping.

    Raises
    ------
    ValueError
        ``"<path>: malformed YAML at line <n>: <problem>"`` or ``"<path>: expected a mapping"``.
    """

    path = Path(path)
    data = read_yaml(path)
    if not isinstance(data, dict):
        raise ValueError(f"{path}: expected a mapping")
    return data
