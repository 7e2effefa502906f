"""``volcap view RESULT.json --html OUT.html [--capture DIR] [--serve [PORT]]``: a 3-D page.

One self-contained HTML file (three.js inlined, :mod:`volcap.export.viewer`) that plays
the estimate's frames: labelled hull voxels (carved again from ``--capture`` with the
estimate's settings), skeleton, joints, matched model and cost, a frame slider and
play/pause. ``--serve`` also serves it on localhost (for work over SSH:
``ssh -L PORT:localhost:PORT``). Exit codes: 0 written (or served until Ctrl-C);
2 bad usage or input.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from volcap.cli.tools import CLIError
from volcap.export.viewer import serve, write_viewer
from volcap.io.capture import open_capture


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("result", metavar="RESULT.json", help="output of `volcap estimate`")
    p.add_argument("--html", metavar="OUT.html", required=True, help="page to write")
    p.add_argument("--capture", metavar="DIR",
                   help="capture directory: also show each frame's hull, coloured by label")
    p.add_argument("--serve", nargs="?", const=8000, type=int, default=None, metavar="PORT",
                   help="then serve the page on http://127.0.0.1:PORT (default 8000) until Ctrl-C")


def run(args) -> int:
    result = Path(args.result)
    if not result.is_file():
        raise CLIError(f"{result}: no such RESULT.json file")
    if Path(args.html).is_dir():
        raise CLIError(f"{args.html}: is a directory, expected an output file")
    try:
        doc = json.loads(result.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise CLIError(f"{result}: cannot read RESULT.json: {exc}") from None
    if not isinstance(doc, dict) or not isinstance(doc.get("frames"), list) or not doc["frames"]:
        raise CLIError(f"{result}: not a RESULT.json with frames")
    if any(not isinstance(r, dict) or not isinstance(r.get("frame"), int) for r in doc["frames"]):
        raise CLIError(f"{result}: a frame record has no integer 'frame'")
    capture = open_capture(args.capture) if args.capture else None

    def progress(done, total):
        print(f"\rframe {done}/{total}", end="" if done < total else "\n", flush=True)

    path = write_viewer(doc, args.html, capture=capture, title=result.name, progress=progress)
    print(f"wrote {path} ({path.stat().st_size / 1e6:.1f} MB): open it in a browser")
    if args.serve is not None:
        serve(path, args.serve, ready=lambda url: print(f"serving {url} (Ctrl-C to stop)", flush=True))
    return 0
