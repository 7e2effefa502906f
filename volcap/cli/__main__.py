"""``python -m volcap.cli``: the ``volcap`` command."""

from volcap.cli import main

raise SystemExit(main())
