"""Carving and cleanup benchmark: our carver vs open3d's ``VoxelGrid.carve_silhouette``.

Same input for both: the 8 ``studio8`` masks (1024x768) of the capsule stick
figure, 2 cm voxels. open3d carves the same lattice (its grid origin is the
minimum corner, so it is shifted by half a pitch) over the figure's box; we
report our carver both over the same box and over the rig's whole common
volume (the CLI default). Floors: ``bench_floors`` (``carve_ms``, ``carve_vs_open3d``).

Run: ``python scripts/bench_carving.py [--repeats N] [--json]``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

# Run as a script (python scripts/bench_carving.py), not installed: the repository root
# goes first on sys.path so that volcap, synth and tests.fixtures (the benchmark shapes)
# import from this checkout.
REPO_ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO_ROOT))

import numpy as np

from bench_timing import median_ms
from synth.mask_noise import DEFAULT_LEVEL, add_mask_noise, noise_for_level



def bench_carving(repeats: int = 10, open3d_repeats: int = 3, pitch: float = 0.02) -> dict:
    """Median timings (ms) of carving and cleanup on a person-sized input.

    Returns
    -------
    dict
        ``ours_box_ms``, ``ours_common_ms`` (carving over the figure's box and over
        the rig's common volume, with a prebuilt :class:`~volcap.hull.carving.Carver`),
        ``ours_common_crop_ms`` (the same with ``crop=True``),
        ``ours_carve_call_ms`` (a repeated :func:`~volcap.hull.carving.carve` call, whose
        set-up is cached), ``carver_setup_ms`` (building the common-volume carver,
        including :func:`~volcap.hull.cameras.common_bounds`), ``open3d_ms``,
        ``speedup_vs_open3d`` (open3d / ours over the
        same box), ``cleanup_ms`` (on the figure-box hull), ``cleanup_crop_ms`` (on a
        cropped hull, ``crop=True``), voxel counts and ``agreement`` (fraction of our
        voxels inside open3d's hull).
    """
    import open3d as o3d

    from volcap.hull.cameras import open3d_camera, studio8
    from volcap.hull.carving import Carver, carve, grid_for_bounds
    from tests.fixtures.solids import stick_figure
    from volcap.skeleton.morphology import cleanup
    from tests.fixtures.masks import render_shape_mask

    rig = studio8(1024, 768)
    fig = stick_figure()
    masks = [render_shape_mask(c, fig) for c in rig]
    lo, hi = fig.bounds()
    box = (lo - 0.2, hi + 0.2)
    box[0][2] = 0.0

    carver_box = Carver(rig, pitch, box)
    t0 = time.perf_counter()
    carver_common = Carver(rig, pitch)
    setup_ms = (time.perf_counter() - t0) * 1e3
    ours_box = median_ms(lambda: carver_box.carve(masks), repeats)
    ours_common = median_ms(lambda: carver_common.carve(masks), repeats)
    ours_common_crop = median_ms(lambda: carver_common.carve(masks, crop=True), repeats)
    carve(rig, masks, pitch=pitch)  # fills carve()'s set-up cache
    call_ms = median_ms(lambda: carve(rig, masks, pitch=pitch), repeats)
    hull = carver_box.carve(masks)

    ilo, shape = grid_for_bounds(box, pitch)
    params = [open3d_camera(cam) for cam in rig]
    images = [o3d.geometry.Image(m.astype(np.float32)) for m in masks]  # float32 or it carves all

    def o3d_carve():
        vg = o3d.geometry.VoxelGrid.create_dense(ilo * pitch - pitch / 2, np.array([1.0, 0, 0]), pitch,
                                                 shape[0] * pitch, shape[1] * pitch, shape[2] * pitch)
        for img, p in zip(images, params):
            vg.carve_silhouette(img, p, keep_voxels_outside_image=False)
        return vg

    o3d_ms = median_ms(o3d_carve, open3d_repeats)
    # Segmentation noise at synth's default level (1 px boundary, 0.2 % speckle, holes;
    # no floor shadow: the figure has no skin mesh). The footprints alone stop culling
    # here; the hit masks (loaded by the first noisy carve) take over.
    noisy = add_mask_noise(masks, rig.cameras, noise_for_level(DEFAULT_LEVEL), seed=1, frame=0)
    noisy_hull = carver_common.carve(noisy)
    noisy_alive = carver_common.last_stats["blocks_alive"]
    ours_noisy = median_ms(lambda: carver_common.carve(noisy), repeats)
    footprints_only = Carver(rig, pitch, hits_after=10 ** 9)
    ours_noisy_footprints = median_ms(lambda: footprints_only.carve(noisy), max(3, repeats // 3))
    noisy_same = bool(footprints_only.carve(noisy).equals(noisy_hull))
    noisy_footprint_alive = footprints_only.last_stats["blocks_alive"]
    clean_images = images
    images = [o3d.geometry.Image(m.astype(np.float32)) for m in noisy]
    o3d_noisy_ms = median_ms(o3d_carve, open3d_repeats)
    images = clean_images
    vg = o3d_carve()
    idx = np.array([v.grid_index for v in vg.get_voxels()], dtype=np.int64).reshape(-1, 3)
    theirs = np.zeros(shape, bool)
    theirs[tuple(idx.T)] = True
    cleanup_ms = median_ms(lambda: cleanup(hull), repeats)
    small = carver_common.carve(masks, crop=True)
    cleanup_crop_ms = median_ms(lambda: cleanup(small, crop=True), repeats)
    return {
        "pitch_m": pitch,
        "image_size": [rig[0].width, rig[0].height],
        "n_cameras": len(rig),
        "box_shape": list(shape),
        "common_shape": list(carver_common.shape),
        "ours_box_ms": ours_box,
        "ours_common_ms": ours_common,
        "ours_common_crop_ms": ours_common_crop,
        "ours_carve_call_ms": call_ms,
        "carver_setup_ms": setup_ms,
        "open3d_ms": o3d_ms,
        "speedup_vs_open3d": o3d_ms / ours_box,
        "noisy_ms": ours_noisy,
        "noisy_footprints_only_ms": ours_noisy_footprints,
        "noisy_open3d_ms": o3d_noisy_ms,
        "noisy_speedup_vs_open3d": o3d_noisy_ms / ours_noisy,
        "noisy_blocks_alive": int(noisy_alive),
        "noisy_footprint_blocks_alive": int(noisy_footprint_alive),
        "noisy_same_hull_as_footprints_only": noisy_same,
        "cleanup_ms": cleanup_ms,
        "cleanup_crop_ms": cleanup_crop_ms,
        "hull_voxels": hull.n_voxels,
        "open3d_voxels": int(theirs.sum()),
        "agreement": float(np.count_nonzero(hull.occupancy & theirs) / max(hull.n_voxels, 1)),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=10)
    ap.add_argument("--json", action="store_true", help="print JSON only")
    args = ap.parse_args(argv)
    res = bench_carving(repeats=args.repeats)
    if args.json:
        print(json.dumps(res, indent=1))
        return 0
    w, h = res["image_size"]
    print(f"carving, {res['n_cameras']} x {w}x{h} masks, {res['pitch_m'] * 100:g} cm voxels")
    print(f"  ours, figure box {res['box_shape']}:      {res['ours_box_ms']:8.2f} ms")
    print(f"  ours, common volume {res['common_shape']}: {res['ours_common_ms']:8.2f} ms")
    print(f"  ours, common volume, crop=True:        {res['ours_common_crop_ms']:8.2f} ms")
    print(f"  ours, repeated carve() call:           {res['ours_carve_call_ms']:8.2f} ms")
    print(f"  ours, Carver set-up (once per rig):    {res['carver_setup_ms']:8.1f} ms")
    print(f"  ours, noisy masks (hit masks):         {res['noisy_ms']:8.2f} ms "
          f"(footprints only {res['noisy_footprints_only_ms']:.2f} ms, same hull: "
          f"{res['noisy_same_hull_as_footprints_only']}; open3d {res['noisy_open3d_ms']:.1f} ms)")
    print(f"  open3d carve_silhouette, figure box:   {res['open3d_ms']:8.1f} ms"
          f"  ({res['speedup_vs_open3d']:.0f}x slower)")
    print(f"  hull {res['hull_voxels']} voxels, open3d {res['open3d_voxels']}, "
          f"{100 * res['agreement']:.2f} % of ours inside open3d's")
    print(f"cleanup (closing + auto opening + largest component): {res['cleanup_ms']:.2f} ms, "
          f"{res['cleanup_crop_ms']:.2f} ms on a cropped hull")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
