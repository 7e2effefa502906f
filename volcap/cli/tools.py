"""Shared plumbing for the three thin command-line front ends.

Not a pipeline stage: ``volcap`` (:mod:`volcap.cli`), ``synth`` and ``mgdb`` parse
their arguments here and map library errors to exit code 2.

Each subcommand lives in ``<package>.commands.<name>`` and exposes
``add_arguments(parser)`` and ``run(args) -> int``. Only the module of the command
being run is imported, so ``--help`` and light commands never pay for the modules
of heavy ones (OpenGL, numba kernels, the review tool).
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence

from volcap import lazy
from volcap.errors import VolcapError

__all__ = ["CLIError", "NoBar", "build_parser", "dispatch", "progress_bar"]

# tqdm (0.1-0.3 s to import: it reads its version through importlib.metadata) is
# imported only when a bar is drawn, so `--quiet` and logs do not pay for it.
tqdm = lazy.module("tqdm")


class CLIError(VolcapError):
    """An error whose message is shown to the user as one line (exit code 2)."""


class NoBar:
    """The part of a tqdm bar the commands use, doing nothing (no terminal or ``--quiet``)."""

    def __enter__(self) -> "NoBar":
        return self

    def __exit__(self, *exc) -> None:
        return None

    def update(self, n: int = 1) -> None:
        """Ignore ``n`` more done units."""

    def set_postfix(self, **fields) -> None:
        """Ignore the counts shown after the bar."""


def progress_bar(total: int | None, desc: str, unit: str, quiet: bool = False, file=None):
    """A tqdm bar on ``file`` (default stderr) if it is a terminal and not ``quiet``.

    Parameters
    ----------
    total : int or None
        Number of units, if known.
    desc, unit : str
        tqdm's label and unit name.
    quiet : bool
        Never draw (``--quiet``).
    file : file object, optional
        Where the bar goes (default ``sys.stderr``).

    Returns
    -------
    tqdm.tqdm or NoBar
        A context manager with ``update`` and ``set_postfix``. Off a terminal tqdm is
        not even imported, so a log file gets no carriage-return lines.
    """
    file = sys.stderr if file is None else file
    if quiet or not (hasattr(file, "isatty") and file.isatty()):
        return NoBar()
    return tqdm.tqdm(total=total, desc=desc, unit=unit, file=file)


def _chosen(argv: Sequence[str], commands: dict[str, str]) -> str | None:
    """The subcommand named in ``argv`` (its first non-option word), if any."""
    for word in argv:
        if not word.startswith("-"):
            return word if word in commands else None
    return None


def build_parser(prog: str, description: str, package: str, commands: dict[str, str],
                 argv: Sequence[str] | None = None) -> argparse.ArgumentParser:
    """The command's parser; only the subcommand named in ``argv`` gets its arguments.

    With ``argv=None`` every subcommand is fully built (for documentation and tests).
    """
    parser = argparse.ArgumentParser(prog=prog, description=description)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    chosen = None if argv is None else _chosen(argv, commands)
    for name, help_text in commands.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        if argv is None or name == chosen:
            module = importlib.import_module(f"{package}.commands.{name.replace('-', '_')}")
            module.add_arguments(p)
            p.set_defaults(_run=module.run)
    return parser


def dispatch(prog: str, description: str, package: str, commands: dict[str, str],
             argv: Sequence[str] | None = None) -> int:
    """Parse ``argv``, run the chosen subcommand and map errors to exit codes.

    Exit codes: what the command returns (0 = success); 2 for bad usage or input
    (a :class:`volcap.errors.VolcapError`, an unreadable file, a ``ValueError``
    whose message names the file); 130 on Ctrl-C; 141 when the reader of stdout left.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(prog, description, package, commands, argv)
    args = parser.parse_args(argv)
    try:
        return int(args._run(args) or 0)
    except VolcapError as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return 2
    except (FileNotFoundError, PermissionError, IsADirectoryError, NotADirectoryError,
            FileExistsError) as exc:
        print(f"{prog}: error: {exc.filename or ''}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    except ValueError as exc:
        # Library code raises ValueError with the file/key already in the message.
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # `mgdb stats | head`: the reader left; say nothing, and keep Python from
        # complaining again when it flushes stdout at exit.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
