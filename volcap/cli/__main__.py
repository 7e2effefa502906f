"""``python -m volcap.cli``: the ``volcap`` command."""

from volcap.cli import main

if __name__ == "__main__":
    raise SystemExit(main())
