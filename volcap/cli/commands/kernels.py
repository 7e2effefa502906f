"""``volcap kernels``: show or build the ahead-of-time compiled kernels (:mod:`volcap.aot`).

Without options it lists each kernel module and whether its current extension is
built (then commands import no numba); ``--build`` compiles the missing ones (about
ten seconds per module, once per installation: ``scripts/setup.sh`` runs it).
Exit code 1 when, after the command, a kernel module has no current extension.
"""

from __future__ import annotations

import sys

from volcap import lazy
from volcap.aot import KERNELS, artifact_path, current_artifact, enabled

# numba (1 s to import and set up) only when building, never for the listing.
aot_build = lazy.module("volcap.aot.build")


def add_arguments(p) -> None:
    p.add_argument("--build", action="store_true",
                   help="compile the kernel modules whose current extension is missing")
    p.add_argument("--force", action="store_true", help="with --build: compile all again")
    p.add_argument("--quiet", action="store_true", help="print only errors")


def _show(result) -> None:
    what = "compiled" if result.built else "current"
    print(f"{what:9} {result.module}  ({result.n_exports} entry points, "
          f"{result.seconds:.1f} s) -> {result.path}", flush=True)


def run(args) -> int:
    n_missing = sum(current_artifact(m) is None for m in KERNELS)
    if args.build and (n_missing or args.force):
        if not args.quiet:
            print(f"compiling {len(KERNELS) if args.force else n_missing} of {len(KERNELS)} "
                  "kernel modules ahead of time (about 10 s each)...", flush=True)
        aot_build.build(force=args.force, progress=None if args.quiet else _show)
    missing = [m for m in KERNELS if current_artifact(m) is None]
    if not args.quiet and not args.build:
        for m in KERNELS:
            state = "built  " if m not in missing else "missing"
            print(f"{state} {m}  {artifact_path(m)}")
    if not enabled() and not args.quiet:
        print("VOLCAP_AOT is off: commands use the numba modules", file=sys.stderr)
    if missing:
        if not args.quiet or not args.build:
            print(f"{len(missing)} kernel module(s) not built ahead of time (numba compiles "
                  "them on first use): run `volcap kernels --build`", file=sys.stderr)
        return 1
    return 0
