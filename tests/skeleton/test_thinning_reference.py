"""The thinning and distance kernels give the old code's output, voxel for voxel.

Reference: :mod:`tests.fixtures.thinning_reference`, the thinning as it was before
it worked on a list of object voxels with plane codes and a simple-point table
(paper section 2.2); the squared distances against scipy. Analytic shapes,
random blobs, noisy and random volumes, full grids and volumes touching the grid's
border are thinned both ways.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from numba import njit
from scipy import ndimage as ndi

from tests.fixtures import thinning_reference as ref
from tests.fixtures.solids import reference_shapes, stick_figure, to_volume
from tests.fixtures.strategies import blobs
from volcap.skeleton import _thinning_kernel as K
from volcap.skeleton.distance import row_spans, squared_edt
from volcap.skeleton.thinning import prune_spurs, thin


@njit(cache=True)
def _table_mismatches():
    # Every neighbourhood: the 26 bits around the centre, the centre set.
    bad = 0
    for nb0 in range(1 << 26):
        nb = (nb0 & 8191) | ((nb0 >> 13) << 14) | K.CENTER
        if K._simple_fast(nb) != K.is_simple(nb):
            bad += 1
    return bad


def test_simple_point_table_equals_the_flood_fill_test_on_every_neighbourhood():
    assert _table_mismatches() == 0


def _sq_reference(occ):
    d = ndi.distance_transform_edt(np.pad(occ, 1))[1:-1, 1:-1, 1:-1]
    return np.rint(d ** 2).astype(np.int32)


def _same_as_reference(occ, sqdist=None):
    sq = squared_edt(occ)
    assert np.array_equal(sq, _sq_reference(occ))
    key = sq if sqdist is None else sqdist
    skel = thin(occ, sqdist=key)
    assert np.array_equal(skel, ref.thin(occ, np.asarray(key)))
    assert skel.dtype == bool and skel.shape == occ.shape
    return skel


@pytest.mark.parametrize("shape", reference_shapes()[0], ids=reference_shapes()[1])
def test_analytic_shapes_match_the_reference(shape):
    occ = to_volume(shape).occupancy
    _same_as_reference(occ)
    _same_as_reference(np.ascontiguousarray(occ[1:-1, 2:, :-3]))   # other margins
    # Fortran order and a non-int32 sqdist take the converting paths
    _same_as_reference(np.asfortranarray(occ), squared_edt(occ).astype(np.float64))


def test_volumes_touching_the_border_match_the_reference():
    occ = to_volume(stick_figure()).occupancy
    i = np.flatnonzero(occ.any(axis=(1, 2)))[0]
    j = np.flatnonzero(occ.any(axis=(0, 2)))[-1]
    _same_as_reference(np.ascontiguousarray(occ[i:, :j + 1]))   # on two faces of the grid
    _same_as_reference(np.ones((5, 7, 9), bool))                 # the whole grid
    _same_as_reference(np.ones((1, 1, 1), bool))


@settings(max_examples=60, deadline=None)
@given(occ=blobs())
def test_random_blobs_match_the_reference(occ):
    _same_as_reference(occ)


def test_random_and_noisy_volumes_match_the_reference():
    rng = np.random.default_rng(5)
    for _ in range(150):
        shape = tuple(int(s) for s in rng.integers(1, 16, 3))
        _same_as_reference(rng.random(shape) < rng.uniform(0.1, 0.95))
    for seed in range(3):
        _same_as_reference(_noisy(seed))


def _noisy(seed):
    # A speckled hull with a ragged surface: it thins to many short spurs.
    rng = np.random.default_rng(seed)
    occ = to_volume(stick_figure(), pitch=0.02).occupancy
    band = occ ^ np.roll(occ, 1, axis=seed % 3)
    return occ ^ (band & (rng.random(occ.shape) < 0.3)) | (rng.random(occ.shape) < 0.003)


def test_thinning_a_skeleton_again_matches_the_reference():
    # as prune_spurs does after cutting spurs (the old code masked the distances)
    occ = to_volume(stick_figure()).occupancy.copy()
    occ[40:43, 5:9, 60:63] = True
    sq = squared_edt(occ)
    skel = thin(occ, sqdist=sq)
    rng = np.random.default_rng(1)
    for _ in range(5):
        cut = skel & (rng.random(skel.shape) < 0.9)
        assert np.array_equal(thin(cut, sqdist=sq), ref.thin(cut, np.where(cut, sq, 0)))


@pytest.mark.parametrize("extra,rounds", [(1.0, 3), (3.0, 1), (0.0, 5)])
def test_pruning_matches_the_reference(extra, rounds):
    occ = to_volume(stick_figure()).occupancy.copy()
    occ[40:43, 5:9, 60:63] = True   # a bump that grows a spur
    cases = [occ] + [_noisy(seed) for seed in range(3)]
    pruned_any = False
    for o in cases:
        sq = squared_edt(o)
        skel = thin(o, sqdist=sq)
        got = prune_spurs(skel, sq, extra_voxels=extra, max_rounds=rounds)
        assert np.array_equal(got, ref.prune_spurs(skel, sq, extra_voxels=extra, max_rounds=rounds))
        pruned_any |= not np.array_equal(got, skel)
    assert pruned_any


def test_row_spans_and_box():
    rng = np.random.default_rng(2)
    for _ in range(100):
        occ = rng.random(tuple(int(s) for s in rng.integers(1, 12, 3))) < rng.uniform(0, 0.2)
        span, box = row_spans(occ)
        anyk = occ.any(axis=2)
        first = np.where(anyk, occ.argmax(axis=2), 0)
        last = np.where(anyk, occ.shape[2] - occ[:, :, ::-1].argmax(axis=2), 0)
        assert np.array_equal(span[..., 0], first) and np.array_equal(span[..., 1], last)
        if not occ.any():
            assert not box.any()
            continue
        idx = np.argwhere(occ)
        assert np.array_equal(box[0::2], idx.min(axis=0))
        assert np.array_equal(box[1::2], idx.max(axis=0) + 1)
