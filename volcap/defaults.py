"""Locations of the data shipped with the toolkit.

Not a pipeline stage: the matching stage (paper section 2.3.2c) and the ``volcap``
commands use :func:`default_mgdb` when no ``--mgdb`` is given.
"""

from __future__ import annotations

import os
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent


def default_mgdb() -> Path:
    """The shipped MGDB (``mgdb/`` of the repository), or ``$VOLCAP_MGDB``."""
    env = os.environ.get("VOLCAP_MGDB")
    return Path(env) if env else REPO_ROOT / "mgdb"
