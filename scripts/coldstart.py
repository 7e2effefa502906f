#!/usr/bin/env python
"""Cold-start times of the commands that open an MGDB: first run (no index) and second run.

Runs each command as a fresh subprocess, as a user would, and prints a markdown
table of whole-command wall times:

* ``mgdb stats DB``;
* ``volcap estimate CAPTURE --frames 0 --mgdb DB`` (result to a temporary file);
* the review tool's first screen: a ``ReviewSession`` on a one-frame queue and
  the ``ReviewApp`` run headless until its first screen is mounted;
* for each, ``import`` of the command's modules alone (what is left when the
  database costs nothing).

"first" removes ``DB/mgdb.index`` and starts with an empty carving-table cache
(``$VOLCAP_CACHE_DIR``, a temporary directory here), so the index and the
tables are rebuilt; "second" is the median of ``--repeat`` runs with both in
place. The kernels compiled ahead of time (``volcap kernels --build``, volcap.aot)
and numba's own cache (``__pycache__``) are there in both: both are built once per
installation. So is Python's bytecode of the project's modules:
the script compiles it first (``compileall``, as ``pip install`` does), because
with ``PYTHONDONTWRITEBYTECODE`` set (as on some shared machines) every run
would otherwise compile all of volcap from source (0.2-0.4 s). The database
directory gets an index and a lock file: pass a copy. ``--db`` may be given
several times (e.g. the shipped database and a larger one); each gets its rows.
``--scale N`` also measures, for each ``--db``, a database of its graphs N + 1
times over (copies under the ids ``c1-<id>`` ... ``cN-<id>``, built in a
temporary directory): the database is growing to 10,000-30,000 graphs and the
second run must not grow with it.

Usage::

    python scripts/coldstart.py --db /tmp/mgdb-copy [--db /tmp/mgdb-20k] --capture /tmp/base/lib \\
        [--scale 5] [--repeat 3] [--write docs/performance.md]

``--write`` replaces the "Cold start" section of the file (its last) with the
table, up to the ``END`` marker line; the notes after that line are kept.
"""

from __future__ import annotations

import argparse
import compileall
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from datetime import date
from pathlib import Path

from volcap.io.atomic import atomic_write_text

REPO = Path(__file__).resolve().parent.parent
HEADING = "## Cold start"  # scripts/bench.py keeps this section when it rewrites the file
END = "<!-- end of the scripts/coldstart.py table; notes below are kept -->"
INDEX_NAME = "mgdb.index"  # volcap.mgdb.index.INDEX_NAME; not imported: this script times imports

REVIEW_FIRST_SCREEN = """
import sys
from mgdb_tools.review.app import ReviewApp
from mgdb_tools.review.state import ReviewSession

async def first_screen(pilot):
    await pilot.pause()
    pilot.app.exit()

with ReviewSession(sys.argv[1], sys.argv[2], "coldstart") as session:
    ReviewApp(session).run(headless=True, size=(120, 40), auto_pilot=first_screen)
"""


CACHE_ENV = "VOLCAP_CACHE_DIR"  # volcap.io.cache.CACHE_ENV; not imported: this script times imports
_CACHE: dict = {}  # CACHE_ENV -> the directory used by the timed commands


def _env() -> dict:
    return {**os.environ, **_CACHE, "PYTHONPATH": os.pathsep.join(
        [str(REPO)] + ([os.environ["PYTHONPATH"]] if os.environ.get("PYTHONPATH") else []))}


def _children_cpu() -> float:
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime


def timed(argv: list[str]) -> tuple[float, float]:
    """(wall, CPU) seconds of one subprocess; raises if it fails.

    CPU (user + system) is reported beside wall time because on a shared
    machine the wall time also counts waiting for a core.
    """
    c0, t0 = _children_cpu(), time.perf_counter()
    r = subprocess.run(argv, env=_env(), capture_output=True, text=True, cwd=REPO)
    dt, dc = time.perf_counter() - t0, _children_cpu() - c0
    if r.returncode != 0:
        raise SystemExit(f"failed ({r.returncode}): {' '.join(argv)}\n{r.stderr[-2000:]}")
    return dt, dc


def _median(runs: list) -> tuple[float, float]:
    return statistics.median(w for w, _ in runs), statistics.median(c for _, c in runs)


_ID_LINE = re.compile(r"^id: (\S+)$", re.MULTILINE)


def scaled_copy(db: Path, out: Path, copies: int) -> Path:
    """``out``: the graphs of ``db`` and ``copies`` renamed copies of each (text only)."""
    (out / "graphs").mkdir(parents=True)
    shutil.copy2(db / "mgdb.yaml", out / "mgdb.yaml")
    for f in sorted((db / "graphs").glob("*.yaml")):
        text = f.read_text(encoding="utf-8")
        (out / "graphs" / f.name).write_text(text, encoding="utf-8")
        for k in range(1, copies + 1):
            new = _ID_LINE.sub(lambda m: f"id: c{k}-{m.group(1)}", text, count=1)
            (out / "graphs" / f"c{k}-{f.name}").write_text(new, encoding="utf-8")
    return out


def replace_section(old: str, section: str) -> str:
    """``old`` with its Cold start section (``HEADING`` up to the ``END`` line) replaced.

    What comes before the heading and the notes after ``END`` are kept; a file
    without the section gets it at the end.
    """
    head, _, rest = old.partition(HEADING)
    notes = rest.partition(END)[2] if END in rest else ""
    text = (head.rstrip("\n") + "\n\n" if head.strip() else "") + section
    if notes.strip():
        text += "\n" + notes.lstrip("\n")
    return text


def commands(db: Path, capture: Path, work: Path) -> dict:
    """name -> (argv of the command, argv importing only its modules)."""
    py = sys.executable
    return {
        "mgdb stats": ([py, "-m", "mgdb_tools.cli", "stats", str(db)],
                       [py, "-c", "import mgdb_tools.cli, mgdb_tools.commands.stats, "
                                  "volcap.mgdb.database"]),
        "volcap estimate (1 frame)": (
            [py, "-c", "import sys; from volcap.cli import main; sys.exit(main())", "estimate", str(capture), "--frames", "0", "--mgdb", str(db),
             "--out", str(work / "result.json"), "--quiet"],
            [py, "-c", "import volcap.cli, volcap.cli.commands.estimate"]),
        "review first screen": ([py, "-c", REVIEW_FIRST_SCREEN, str(work / "queue"), str(db)],
                                [py, "-c", "import mgdb_tools.review.app, "
                                           "mgdb_tools.review.state"]),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--db", required=True, type=Path, action="append",
                    help="MGDB directory (a copy: it gets an index); may be repeated")
    ap.add_argument("--capture", required=True, type=Path, help="capture directory; frame 0 is used")
    ap.add_argument("--repeat", type=int, default=3, help="second runs to take the median of")
    ap.add_argument("--scale", type=int, default=0, metavar="N",
                    help="also time each database with N renamed copies of every graph")
    ap.add_argument("--write", metavar="MD", type=Path, default=None,
                    help="replace the Cold start section of this Markdown file")
    args = ap.parse_args(argv)
    for package in ("volcap", "mgdb_tools", "synth"):
        compileall.compile_dir(str(REPO / package), quiet=1)
    rows = []
    loads = []
    big = tempfile.TemporaryDirectory(prefix="coldstart-db-")
    dbs = list(args.db)
    if args.scale > 0:
        dbs += [scaled_copy(db, Path(big.name) / f"db{i}", args.scale)
                for i, db in enumerate(args.db)]
    for db in dbs:
        load0 = os.getloadavg()[0]
        n = sum(1 for _ in (db / "graphs").glob("*.yaml"))
        with tempfile.TemporaryDirectory(prefix="coldstart-") as tmp:
            work = Path(tmp)
            _CACHE[CACHE_ENV] = str(work / "cache")
            # The review needs a queue; building it is setup, not timed.
            timed([sys.executable, "-m", "mgdb_tools.cli", "queue", str(args.capture),
                   "--out", str(work / "queue"), "--frames", "0", "--db", str(db)])
            for name, (cmd, imports) in commands(db, args.capture, work).items():
                (db / INDEX_NAME).unlink(missing_ok=True)
                shutil.rmtree(work / "cache", ignore_errors=True)
                first = timed(cmd)
                second = _median([timed(cmd) for _ in range(args.repeat)])
                imp = _median([timed(imports) for _ in range(args.repeat)])
                rows.append((name, n, first, second, imp))
                print(f"{name}, {n} graphs: first {first[0]:.2f} s, second {second[0]:.2f} s, "
                      f"imports {imp[0]:.2f} s (wall)", file=sys.stderr)
        loads.append(f"{load0:.1f} -> {os.getloadavg()[0]:.1f}")
    big.cleanup()
    lines = [HEADING, "",
             f"Written by `python scripts/coldstart.py --db DB [--db DB2] --capture CAPTURE "
             f"--write docs/performance.md` ({date.today().isoformat()}): whole-command wall time "
             f"of a fresh process, {os.cpu_count()} CPUs, 1-minute load average "
             f"{'; '.join(loads)} (start -> end of each database). First run: without "
             f"`mgdb.index` and with an empty carving-table cache (every YAML file parsed "
             f"with libyaml, the index and the tables written; the ahead-of-time kernels and "
             f"Python's bytecode in place for both); second run: median of "
             f"{args.repeat} with both. \"imports alone\" is `python -c 'import ...'` of the "
             f"command's modules (numpy, networkx, textual, volcap's): the floor of the second "
             f"run.", "",
             "Each cell: wall time (CPU time, user + system).", "",
             "| command | graphs | first run (no index) | second run | imports alone |",
             "| --- | ---: | ---: | ---: | ---: |"]
    lines += [f"| {name} | {n:,} | " + " | ".join(f"{w:.2f} s ({c:.2f} s)"
                                               for w, c in (first, second, imp)) + " |"
              for name, n, first, second, imp in rows]
    section = "\n".join(lines + ["", END]) + "\n"
    print(section)
    if args.write:
        old = args.write.read_text(encoding="utf-8") if args.write.is_file() else ""
        atomic_write_text(args.write, replace_section(old, section))
        print(f"wrote {args.write}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
