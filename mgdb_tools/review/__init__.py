"""``mgdb review``: label queued graphs in a terminal (Textual app + persistent state)."""
