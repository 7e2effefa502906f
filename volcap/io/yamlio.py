"""Reading YAML safely, with errors that name the file."""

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
    except UnicodeDecodeError as exc:
        raise ValueError(f"{path}: not a UTF-8 text file "
                         f"(byte {exc.start}: {exc.reason})") from None
    except RecursionError:
        raise ValueError(f"{path}: malformed YAML: nested too deeply") from None
    except yaml.YAMLError as exc:
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ValueError(f"{path}: malformed YAML: {problem}") from None
    if not isinstance(data, dict):
        raise ValueError(f"{path}: expected a mapping")
    return data
