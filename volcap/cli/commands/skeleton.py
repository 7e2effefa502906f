"""``volcap skeleton``: clean up and thin a volume, write its attributed skeleton graph.

Stages (paper 2.2-2.3.2a): cleanup (``volcap.skeleton.morphology.cleanup``), squared EDT,
distance-ordered thinning, skeleton analysis, branch graph. Output JSON::

    {"branches": [{"id", "length", "volume", "length_m", "n_voxels", "end_types"}],
     "edges": [[id, id], ...], "n_components": int, "cycle_rank": int,
     "n_skeleton_voxels": int, "timings_ms": {stage: ms}}
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from volcap.cli.tools import CLIError
from volcap.io.atomic import atomic_write_text
from volcap.matching.graph import graph_to_json, skeleton_graph
from volcap.skeleton.morphology import cleanup
from volcap.skeleton.skeletonize import skeletonize_volume
from volcap.volume import Volume, load_volume


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("volume", metavar="VOLUME.npz", help="occupancy volume (keys occupancy, origin, pitch)")
    p.add_argument("--json", dest="json_out", metavar="OUT.json", required=True,
                   help="where to write the skeleton graph")
    p.add_argument("--method", choices=("saito", "lee"), default="saito",
                   help="thinning: the paper's distance-ordered method (default) or "
                        "scikit-image's Lee 1994, for comparison")
    p.add_argument("--no-cleanup", action="store_true",
                   help="skip the morphological cleanup of the volume")
    p.add_argument("--prune", action="store_true",
                   help="remove short spurs after thinning (off by default, as in the paper)")


def run(args) -> int:
    volume = load_volume(args.volume)
    if volume.occupancy.size == 0:
        raise CLIError(f"{args.volume}: occupancy has zero size (shape "
                       f"{'x'.join(map(str, volume.occupancy.shape))}): nothing to skeletonise")
    if volume.n_voxels == 0:
        raise CLIError(f"{args.volume}: occupancy has no occupied voxel: nothing to skeletonise")
    # Load the compiled kernels first (numba cache) so timings_ms measure the
    # stages, not the one-off JIT start-up of a fresh process.

    warm = np.zeros((5, 5, 5), bool)
    warm[1:4, 1:4, 1:4] = True
    skeleton_graph(skeletonize_volume(Volume(warm, (0, 0, 0), volume.pitch), method=args.method))
    timings: dict[str, float] = {}
    if not args.no_cleanup:
        t0 = time.perf_counter()
        volume = cleanup(volume)
        timings["cleanup"] = (time.perf_counter() - t0) * 1e3
    skel = skeletonize_volume(volume, method=args.method, prune=args.prune, timings=timings)
    t0 = time.perf_counter()
    graph = skeleton_graph(skel)
    doc = graph_to_json(graph)
    timings["graph"] = (time.perf_counter() - t0) * 1e3
    if not doc["branches"]:
        raise CLIError(f"{args.volume}: the skeleton has no branch "
                       f"({volume.n_voxels} voxels{' after cleanup' if not args.no_cleanup else ''}); "
                       "nothing written")
    doc["timings_ms"] = {k: round(v, 3) for k, v in timings.items()}
    atomic_write_text(args.json_out, json.dumps(doc, indent=1) + "\n")
    print(f"{len(doc['branches'])} branches, {len(doc['edges'])} edges, "
          f"{doc['n_components']} component(s), cycle rank {doc['cycle_rank']} -> {args.json_out}")
    return 0
