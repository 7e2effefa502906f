"""Benchmark of distance transform + thinning and of the skeleton graph (issue 2).

Side by side, in one process, on the same input (default: the 2 cm capsule
person of :func:`tests.fixtures.solids.stick_figure`):

* ours (:func:`volcap.skeleton.distance.squared_edt` + :func:`volcap.skeleton.thinning.thin`)
  vs scikit-image ``skeletonize`` (Lee 1994) on the full array and on the same
  occupied box + 1 (floors in ``bench_floors``: time and speed-up on the cropped
  box);
* skeleton graph (:meth:`volcap.skeleton.skeletonize.Skeleton.from_thinned` with per-branch
  tables + :func:`volcap.matching.graph.skeleton_graph`, which also assigns every voxel
  its branch) vs skan ``Skeleton`` + ``summarize`` on the same skeleton
  (floor: ours <= 5 ms).

Compiled kernels are warmed up first, so numba compile/cache-load time is not
counted. Medians over ``repeats`` runs. Run as a script:
``python scripts/bench_thinning.py [--repeats N] [--json]``.
"""

from __future__ import annotations

import argparse
import json
import sys
import warnings
from pathlib import Path

# Run as a script (python scripts/bench_thinning.py), not installed: the repository root
# goes first on sys.path so that volcap, synth and tests.fixtures (the benchmark shapes)
# import from this checkout.
REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))

from volcap.skeleton.distance import squared_edt
from volcap.matching.graph import skeleton_graph
from volcap.skeleton.skeletonize import Skeleton
from volcap.skeleton.thinning import thin
from volcap.volume import Volume

from bench_floors import FLOORS
from bench_timing import median_ms
from tests.fixtures.solids import stick_figure, to_volume




def bench_thinning(volume: Volume | None = None, repeats: int = 30) -> dict:
    """Time distance+thinning and the skeleton graph against peers.

    Parameters
    ----------
    volume : Volume, optional
        Input; default the 2 cm stick figure.
    repeats : int
        Timed runs per measurement (the median is reported).

    Returns
    -------
    dict
        Medians in ms (``ours_ms``, ``skimage_full_ms``, ``skimage_cropped_ms``,
        ``graph_ms``, ``skan_ms``), ratios, input sizes and ``floors_met``.
    """
    from skimage.morphology import skeletonize

    if volume is None:
        volume = to_volume(stick_figure(), pitch=0.02)
    occ = volume.occupancy
    cropped, _ = volume.crop(1)
    box = cropped.occupancy

    def ours():
        return thin(occ, sqdist=squared_edt(occ))

    ours_ms = median_ms(ours, repeats)
    ours_cropped_ms = median_ms(lambda: thin(box, sqdist=squared_edt(box)), repeats)
    sk_full_ms = median_ms(lambda: skeletonize(occ), repeats)
    sk_crop_ms = median_ms(lambda: skeletonize(box), repeats)

    # the skeleton stage works on the cropped box, as skeletonize_volume does
    skel_mask = thin(box, sqdist=squared_edt(box))
    sq = squared_edt(box)

    def graph():
        s = Skeleton.from_thinned(cropped, skel_mask, sq)
        return skeleton_graph(s)

    graph_ms = median_ms(graph, repeats)
    try:
        from skan import Skeleton as SkanSkeleton, summarize

        def skan_run():
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                return summarize(SkanSkeleton(skel_mask, spacing=volume.pitch), separator="_")

        skan_ms = median_ms(skan_run, repeats)
    except ImportError:  # skan is a test extra
        skan_ms = float("nan")
    g = graph()
    res = {
        "input_shape": list(occ.shape), "cropped_shape": list(box.shape),
        "n_voxels": int(occ.sum()), "n_skeleton_voxels": int(skel_mask.sum()),
        "n_branches": g.number_of_nodes(),
        "ours_ms": ours_ms, "ours_cropped_ms": ours_cropped_ms,
        "skimage_full_ms": sk_full_ms, "skimage_cropped_ms": sk_crop_ms,
        "speedup_full": sk_full_ms / ours_ms, "speedup_cropped": sk_crop_ms / ours_cropped_ms,
        "graph_ms": graph_ms, "skan_ms": skan_ms, "graph_vs_skan": skan_ms / graph_ms,
        "repeats": repeats,
    }
    res["floors_met"] = bool(ours_cropped_ms <= FLOORS["thin_ms"]
                             and res["speedup_cropped"] >= FLOORS["thin_vs_skimage"]
                             and graph_ms <= FLOORS["graph_ms"]
                             and res["graph_vs_skan"] >= FLOORS["graph_vs_skan"])
    return res


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=30)
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    args = p.parse_args(argv)
    r = bench_thinning(repeats=args.repeats)
    if args.json:
        print(json.dumps(r, indent=1))
        return 0
    print(f"input {r['input_shape']} ({r['n_voxels']} voxels), cropped box {r['cropped_shape']}")
    print(f"distance + thinning, ours          {r['ours_ms']:8.2f} ms  (cropped box {r['ours_cropped_ms']:.2f} ms)")
    print(f"skimage skeletonize, full array    {r['skimage_full_ms']:8.2f} ms  ({r['speedup_full']:.1f}x)")
    print(f"skimage skeletonize, cropped box   {r['skimage_cropped_ms']:8.2f} ms  ({r['speedup_cropped']:.1f}x)")
    print(f"skeleton graph, ours               {r['graph_ms']:8.2f} ms  ({r['n_branches']} branches)")
    print(f"skan Skeleton + summarize          {r['skan_ms']:8.2f} ms  ({r['graph_vs_skan']:.1f}x)")
    print(f"floors met: {r['floors_met']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
