"""Locations of the data shipped with the toolkit.

Not a pipeline stage: the matching stage (paper section 2.3.2c) and the ``volcap``
commands use :func:`default_mgdb` when no ``--mgdb`` is given.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from volcap.errors import VolcapError

__all__ = ["REPO_ROOT", "mgdb_search_path", "default_mgdb"]

REPO_ROOT = Path(__file__).resolve().parent.parent


def mgdb_search_path() -> list[tuple[str, Path]]:
    """Where :func:`default_mgdb` looks, in order, as ``(what, directory)`` pairs.

    ``$VOLCAP_MGDB`` (when set), the checkout's ``mgdb/`` (running from the
    repository), then ``<sys.prefix>/share/mgdb-toolkit/mgdb`` (an installed copy).
    """
    out = []
    env = os.environ.get("VOLCAP_MGDB")
    if env:
        out.append(("$VOLCAP_MGDB", Path(env)))
    out.append(("the checkout", REPO_ROOT / "mgdb"))
    out.append(("the installation", Path(sys.prefix) / "share" / "mgdb-toolkit" / "mgdb"))
    return out


def default_mgdb() -> Path:
    """The shipped MGDB: the first directory of :func:`mgdb_search_path` with an ``mgdb.yaml``.

    ``$VOLCAP_MGDB``, when set, is used as given (a wrong one is an error, not skipped).

    Raises
    ------
    VolcapError
        Listing the places searched and how to pass a database explicitly.
    """
    places = mgdb_search_path()
    if places[0][0] == "$VOLCAP_MGDB":
        path = places[0][1]
        if not (path / "mgdb.yaml").is_file():
            raise VolcapError(f"$VOLCAP_MGDB={path}: not an MGDB (no mgdb.yaml); "
                              "fix the variable or pass --mgdb DIR")
        return path
    for _, path in places:
        if (path / "mgdb.yaml").is_file():
            return path
    where = "; ".join(f"{what}: {path}" for what, path in places)
    raise VolcapError(f"no model graph database found (looked in {where}); pass --mgdb DIR, "
                      "set $VOLCAP_MGDB, or build one with `mgdb generate`")
