"""The export tests' fixtures live in :mod:`tests.export.truth` (the CLI tests use them too)."""

from tests.export.truth import gt_joints, train_clip  # noqa: F401  (pytest fixtures)
