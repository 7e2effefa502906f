"""The library's error types: one base class the command line maps to exit code 2."""

from __future__ import annotations

__all__ = ["VolcapError"]


class VolcapError(Exception):
    """Bad input or a refused operation; the message names the file and what is wrong."""
