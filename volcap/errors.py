"""The library's error types: one base class the command line maps to exit code 2.

Every stage (sections 2.1-2.4) and every reader of a file raises
:class:`VolcapError`, a subclass of it, or :class:`ValueError` for bad input;
:func:`volcap.cli.tools.dispatch` turns them into a message and exit code 2.
"""

from __future__ import annotations

__all__ = ["VolcapError"]


class VolcapError(Exception):
    """Bad input or a refused operation; the message names the file and what is wrong."""
