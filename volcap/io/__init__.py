"""Files: atomic writes, YAML, the capture directory and PLY exports (no paper section).

:mod:`~volcap.io.atomic` writes every database, queue and result file through a
temporary file and a rename, so readers never see half a file;
:mod:`~volcap.io.yamlio` reads YAML mappings with errors naming the file;
:mod:`~volcap.io.capture` reads and writes the capture directory (rig, per-frame
silhouettes or images, optional ground truth, docs/formats.md) that feeds
:mod:`volcap.hull`; :mod:`~volcap.io.ply` exports a volume and a labelled
skeleton for 3-D viewers.
"""

from __future__ import annotations

from volcap.lazy import attach

__getattr__, __dir__, __all__ = attach(__name__, {
    "atomic": ["atomic_open", "atomic_write_text", "atomic_write_bytes"],
    "yamlio": ["read_yaml_mapping"],
    "capture": ["Capture", "CaptureWriter", "open_capture", "parse_frames"],
    "ply": ["write_ply_volume", "write_ply_skeleton"],
})
