"""Shared plumbing for the three thin command-line front ends.

Each subcommand lives in ``<package>/commands/<name>.py`` and exposes
``add_arguments(parser)`` and ``run(args) -> int``; modules are imported lazily
so that ``--help`` and light commands never pay for OpenGL or numba start-up.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence


class CLIError(Exception):
    """An error whose message is shown to the user as one line (exit code 2)."""


def build_parser(prog: str, description: str, package: str,
                 commands: dict[str, str]) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog=prog, description=description)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for name, help_text in commands.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        module = importlib.import_module(f"{package}.commands.{name.replace('-', '_')}")
        module.add_arguments(p)
        p.set_defaults(_run=module.run)
    return parser


def dispatch(prog: str, description: str, package: str, commands: dict[str, str],
             argv: Sequence[str] | None = None) -> int:
    parser = build_parser(prog, description, package, commands)
    args = parser.parse_args(argv)
    try:
        return int(args._run(args) or 0)
    except CLIError as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return 2
    except (FileNotFoundError, PermissionError, IsADirectoryError) as exc:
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
