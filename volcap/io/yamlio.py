"""Reading YAML safely, with errors that name the file.

Used by the readers of rigs and capture directories (section 2.1 input) so that a
broken file gives ``file: problem``, never a traceback from inside yaml.
"""

from __future__ import annotations

from pathlib import Path

import yaml


def read_yaml_mapping(path: str | Path) -> dict:
    """``yaml.safe_load`` a file that must hold a mapping.

    Raises
    ------
    ValueError
        ``"<path>: malformed YAML: <problem>"`` or ``"<path>: expected a mapping"``.
    """

    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ValueError(f"{path}: malformed YAML: {problem}") from None
    if not isinstance(data, dict):
        raise ValueError(f"{path}: expected a mapping")
    return data
