"""Squared EDT: exact equality with scipy on random and analytic volumes."""

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy import ndimage as ndi

from volcap.skeleton.distance import squared_edt
from tests.fixtures.solids import stick_figure, to_volume


def _reference(occ):
    # scipy measures to the nearest zero *inside* the array; pad so the
    # outside counts as background, as squared_edt specifies.
    d = ndi.distance_transform_edt(np.pad(occ, 1))[1:-1, 1:-1, 1:-1]
    return np.rint(d ** 2).astype(np.int64)


@settings(max_examples=150, deadline=None)
@given(shape=st.tuples(*[st.integers(1, 13)] * 3), density=st.floats(0.05, 1.0),
       seed=st.integers(0, 2 ** 31 - 1), method=st.sampled_from(["auto", "window", "meijster"]))
def test_equals_scipy_on_random_volumes(shape, density, seed, method):
    occ = np.random.default_rng(seed).random(shape) < density
    d = squared_edt(occ, method=method)
    assert d.dtype == np.int32
    assert np.array_equal(d, _reference(occ))


@pytest.mark.parametrize("method", ["window", "meijster", "auto"])
def test_equals_scipy_on_stick_figure_and_solid_block(method):
    occ = to_volume(stick_figure()).occupancy
    assert np.array_equal(squared_edt(occ, method=method), _reference(occ))
    block = np.zeros((60, 60, 60), bool)   # large enough for auto -> meijster
    block[2:-2, 2:-2, 2:-2] = True
    block[30, 30, 30] = False
    assert np.array_equal(squared_edt(block, method=method), _reference(block))


def test_all_object_counts_outside_as_background_and_empty_is_zero():
    full = np.ones((5, 7, 9), bool)
    d = squared_edt(full)
    assert d[2, 3, 4] == 9 and d[0, 0, 0] == 1
    assert not squared_edt(np.zeros((4, 4, 4), bool)).any()


def test_bad_input():
    with pytest.raises(ValueError, match="3-D"):
        squared_edt(np.ones((3, 3), bool))
    with pytest.raises(ValueError, match="method"):
        squared_edt(np.ones((3, 3, 3), bool), method="fast")
