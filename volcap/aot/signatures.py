"""The argument types each kernel entry point is compiled for ahead of time.

Module -> entry point -> numba signatures (``"return_type(arg_types)"``, numba's type
syntax: ``float64[:, ::1]`` is a C-contiguous 2-D float64 array, ``Array(..., readonly=True)``
a read-only one). These are the types the pipeline passes (polyline and body modes,
the database query, the carving tables); a call with other types runs numba instead
(:func:`volcap.aot.kernels`). ``tests/test_aot.py`` checks that a one-frame estimate
needs no other, so a changed kernel argument shows up there.

Plain data: read by :mod:`volcap.aot` (for the build key) without importing numba,
evaluated against ``numba.core.types`` by :mod:`volcap.aot.build`.
"""

from __future__ import annotations

__all__ = ["SIGNATURES"]

SIGNATURES: dict[str, dict[str, tuple[str, ...]]] = {
    "volcap.hull._carving_kernel": {
        "view_counts": (
            "uint8[:, :, ::1](float64[:, ::1], int64[::1], int64[::1], float64)",
        ),
        "tile_tables_words": (
            "void(uint64[:, ::1], int64, int64, int16[:, :, :, ::1], uint64[:, :, ::1], int64)",
        ),
        "tile_tables_bytes": (
            "void(uint8[:, ::1], int64, int16[:, :, :, ::1], uint64[:, :, ::1], int64)",
        ),
        "classify_blocks": (
            "uint8[:, ::1](uint8[::1], int16[:, :, ::1], int32[:, ::1], int16[:, :, :, ::1], "
            "boolean)",
        ),
        "footprints": (
            "Tuple((int32[:, ::1], int32[::1]))(float64[::1], int64[::1], int64[::1], float64, "
            "int64, int64)",
        ),
        "carve_voxels": (
            "int64(boolean[:, :, ::1], int64[::1], int64[::1], int64[::1], int64, uint8[:, ::1], "
            "uint8[::1], float64[:, ::1], uint64[:, :, ::1], int64[::1], float64, int64, boolean, "
            "int64[::1], uint32[:, :, ::1], boolean[:, :, ::1], boolean)",
        ),
    },
    "volcap.hull._hitmask_kernel": {
        "hit_masks": (
            "uint64[::1](float64[:, ::1], int64[::1], int64[::1], float64, int64, "
            "int32[:, :, ::1], int64[::1])",
        ),
        "unseen_counts": (
            "int32[:, ::1](float64[:, ::1], int64[::1], int64[::1], float64, int64, "
            "boolean[:, :, ::1])",
        ),
        "part_footprints": (
            "Tuple((int32[:, :, ::1], int32[:, ::1]))(float64[:, ::1], int64[::1], int64[::1], "
            "float64, int64)",
        ),
        "part_hit_masks": (
            "uint64[::1](float64[:, ::1], int64[::1], int64[::1], float64, int64, "
            "int32[:, :, ::1], int64[::1])",
        ),
        "classify_parts": (
            "Tuple((uint8[:, ::1], uint8[::1]))(int64[::1], uint8[:, ::1], int16[:, :, ::1], "
            "uint8[:, ::1], int64[::1], uint64[::1], uint64[:, :, ::1], boolean)",
        ),
        "classify_hits": (
            "Tuple((uint8[:, ::1], uint8[::1]))(uint8[::1], int16[:, :, ::1], int32[:, ::1], "
            "int32[:, ::1], int16[:, :, :, ::1], int64[::1], uint64[::1], uint8[:, ::1], "
            "uint64[:, :, ::1], boolean, boolean)",
        ),
    },
    "volcap.io._png_kernel": {
        "unfilter_mask": (
            "int64(Array(uint8, 1, 'C', readonly=True), uint8[:, ::1])",
        ),
    },
    "volcap.skeleton._distance_kernel": {
        "box_bounds": (
            "int64[::1](boolean[:, :, ::1])",
        ),
        "row_spans": (
            "Tuple((int32[:, :, ::1], int64[::1]))(boolean[:, :, ::1])",
        ),
        "sqedt_window": (
            "void(boolean[:, :, ::1], int32[:, :, ::1], int64[::1], int32[:, :, ::1])",
        ),
        "sqedt3": (
            "int32[:, :, ::1](uint8[:, :, ::1])",
        ),
    },
    "volcap.skeleton._thinning_kernel": {
        "thin_kernel": (
            "UniTuple(int64, 4)(boolean[:, :, ::1], int32[:, :, ::1], int32[:, :, ::1], "
            "int64[::1], int64, boolean[:, :, ::1])",
        ),
        "geodesic_owner": (
            "int32[::1](uint8[::1], int64[::1], int32[::1], int64[::1])",
        ),
        "is_simple": (
            "boolean(int64)",
        ),
    },
    "volcap.skeleton._label_kernel": {
        "label26": (
            "Tuple((int32[:, :, ::1], int64))(boolean[:, :, ::1])",
        ),
        "count6": (
            "int64(boolean[:, :, ::1])",
        ),
        "largest26": (
            "Tuple((int64, uint64[:, :, ::1]))(uint64[:, :, ::1])",
        ),
        "count26": (
            "int64(uint64[:, :, ::1])",
        ),
    },
    "volcap.skeleton._morphology_kernel": {
        "box_bounds": (
            "int64[::1](Array(uint8, 1, 'C', readonly=True), Array(uint64, 1, 'C', readonly=True), "
            "int64, int64, int64, int64)",
        ),
        "pack_box": (
            "uint64[:, :, ::1](Array(uint8, 1, 'C', readonly=True), "
            "Array(uint64, 1, 'C', readonly=True), int64, int64, int64, int64[::1], int64[::1], "
            "int64, int64)",
        ),
        "close26": (
            "uint64[:, :, ::1](uint64[:, :, ::1], int64)",
        ),
        "open26": (
            "uint64[:, :, ::1](uint64[:, :, ::1])",
        ),
        "open6": (
            "uint64[:, :, ::1](uint64[:, :, ::1])",
        ),
        "paint": (
            "void(boolean[:, :, ::1], uint64[:, :, ::1], int64, int64, int64)",
        ),
        "auto_opening": (
            "Tuple((boolean, boolean, uint64[:, :, ::1]))(uint64[:, :, ::1], uint64[:, :, ::1], float64, float64)",
        ),
    },
    "volcap.skeleton._trace_kernel": {
        "trace_kernel": (
            "Tuple((int64[:, ::1], int64[::1], int64[::1], int64[:, ::1], int64[:, ::1], "
            "int64[::1], int64[::1], int64))(boolean[:, :, ::1], int64[::1])",
        ),
        "sparse_betti": (
            "UniTuple(int64, 3)(boolean[:, :, ::1], int64[::1])",
        ),
    },
    "volcap.skeleton._skeleton_kernel": {
        "branch_tables": (
            "Tuple((float64[:, ::1], float64[:, ::1], float64[::1], int64[::1], float64[::1]))("
            "int64[:, ::1], int64[::1], int64[:, ::1], int64[:, ::1], int64[:, ::1], int64[::1], "
            "float64[::1], float64[::1], float64[::1], float64)",
        ),
        "owned_and_tips": (
            "Tuple((int64[::1], float64[:, :, ::1], int64[:, ::1], int64[:, ::1], int64[:, ::1], "
            "int64[::1]))(int32[:, :, ::1], int64[::1], int64[:, ::1], int64[::1], "
            "int64[:, ::1], float64[:, ::1], float64, float64, float64)",
        ),
        "decided_tip": (
            "Tuple((int64, float64[::1]))(int64[:, ::1], int64[:, ::1], boolean[::1], int64, "
            "float64, float64)",
        ),
    },
    "volcap.matching._scan_kernel": {
        "model_bounds": (
            "float64[::1](float64[::1], float64[::1], float64[::1], float64[::1], "
            "float64[::1], float64[::1], float64[::1], int64[::1], float64[:, ::1], "
            "float64[:, ::1], float64[:, ::1], float64[:, ::1], float64[:, ::1], "
            "float64[:, ::1], float64[:, ::1], int64[::1], float64, float64, float64, "
            "float64[::1])",
        ),
        "scan_models": (
            "Tuple((float64[::1], int64[::1], int64[:, ::1], int64, int64[::1]))(float64[::1], "
            "float64[::1], float64[::1], uint8[:, ::1], uint8[::1], int64[::1], "
            "float64[:, ::1], float64[:, ::1], float64[:, ::1], uint8[:, :, ::1], "
            "uint8[:, ::1], int64[::1], float64[::1], int64, float64, float64, float64, "
            "float64, int64, int64, int64)",
        ),
    },
    "volcap.matching._ged_kernel": {
        "ged_search": (
            "Tuple((float64, int64[::1], boolean, int64, float64, boolean))(float64[::1], "
            "float64[::1], float64[::1], uint8[:, ::1], uint8[::1], float64[::1], "
            "float64[::1], float64[::1], uint8[:, ::1], uint8[::1], float64, float64, "
            "float64, float64, int64)",
        ),
        "root_bound": (
            "float64(float64[::1], float64[::1], float64[::1], uint8[:, ::1], uint8[::1], "
            "float64[::1], float64[::1], float64[::1], uint8[:, ::1], uint8[::1], float64, "
            "float64, float64)",
        ),
    },
    "volcap.joints._polyline_kernel": {
        "line_costs": (
            "float64[:, ::1](float64[:, ::1], float64[::1])",
        ),
        "fit_vertices": (
            "int64[::1](float64[:, ::1], float64, float64, float64[::1], float64[::1], boolean[::1])",
        ),
    },
    "volcap.body._pose_kernel": {
        "fk_kernel": (
            "Tuple((float64[:, ::1], float64[:, :, ::1]))(float64[::1], "
            "float64[:, :, ::1], float64[:, ::1], int64[::1])",
        ),
        "clamp_kernel": (
            "float64[:, :, ::1](float64[:, :, ::1], boolean[::1], int64[::1], "
            "boolean[:, ::1], float64[::1], int64[::1], float64[::1], float64[::1], "
            "float64[::1], float64[::1])",
        ),
        "aim_kernel": (
            "float64[:, :, ::1](float64[::1], float64[:, :, ::1], float64[:, ::1], int64[::1], "
            "int64[::1], float64[:, ::1], float64[:, ::1], int64[::1], float64[::1], float64, "
            "int64[::1], boolean[:, ::1], float64[::1], int64[::1], float64[::1], float64[::1], "
            "float64[::1], float64[::1])",
        ),
        "feet_kernel": (
            "float64(float64[:, ::1], float64[::1], int64[::1], boolean[::1], float64[:, ::1], "
            "float64, int64, int64[::1], int64[::1])",
        ),
    },
    "volcap.body._fit_kernel": {
        "lm_fit_kernel": (
            "Tuple((float64[::1], float64[:, :, ::1], float64, float64, float64, int64, "
            "int64, float64[:, ::1], float64[::1]))(float64[::1], "
            "float64[:, :, ::1], float64[:, ::1], float64[::1], float64[:, ::1], int64[::1], "
            "boolean[::1], int64[::1], int64[::1], "
            "Tuple((int64[:, ::1], int64[::1], int64[::1], int64[::1], int64[::1], int64[::1])), "
            "int64[::1], boolean[:, ::1], float64[::1], int64[::1], float64[::1], "
            "float64[::1], float64[::1], float64[::1], float64[:, ::1], int64[::1], "
            "float64[:, ::1], int64[::1], Array(boolean, 2, 'C', readonly=True), "
            "float64[:, :, ::1], float64[::1], float64, float64[:, ::1], int64[::1], "
            "float64[:, ::1], float64[::1], float64[::1], int64, int64, float64, float64, int64, "
            "float64[::1])",
        ),
        "normal_eq_kernel": (
            "Tuple((float64, float64, int64, float64[:, ::1], float64[::1]))(float64[::1], "
            "float64[:, :, ::1], float64[:, ::1], float64[::1], float64[:, ::1], int64[::1], "
            "boolean[::1], "
            "int64[::1], int64[::1], "
            "Tuple((int64[:, ::1], int64[::1], int64[::1], int64[::1], int64[::1], int64[::1])), "
            "float64[:, ::1], int64[::1], float64[:, ::1], int64[::1], "
            "Array(boolean, 2, 'C', readonly=True), float64[:, :, ::1], float64[::1], "
            "float64, float64[:, ::1], int64[::1], float64[:, ::1], float64[::1], "
            "float64[::1], int64, float64)",
        ),
    },

}
