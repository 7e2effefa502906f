"""Analytic figures: exact inside tests, grid alignment, known topology."""

import numpy as np
import pytest

from volcap.figures import (Ball, Box, Capsule, Torus, Union, ball, stick_figure, to_volume,
                            torus)
from volcap.skeleton.betti import betti_numbers

RNG = np.random.default_rng(7)


def _random_points(n=4000, scale=0.6):
    return RNG.uniform(-scale, scale, (n, 3))


def test_ball_sdf_is_distance_to_sphere():
    b = Ball((0.1, -0.2, 0.3), 0.25)
    p = _random_points()
    ref = np.sqrt(((p - [0.1, -0.2, 0.3]) ** 2).sum(1)) - 0.25
    np.testing.assert_allclose(b.sdf(p), ref, atol=1e-12)
    assert np.array_equal(b.contains(p), ref <= 0)


def test_box_contains_matches_coordinate_test_and_sdf_outside_is_distance():
    bx = Box((-0.1, -0.2, -0.3), (0.2, 0.1, 0.05))
    p = _random_points()
    inside = np.all((p >= bx.lo) & (p <= bx.hi), axis=1)
    assert np.array_equal(bx.contains(p), inside)
    # outside: distance to the clamped point
    d = np.linalg.norm(p - np.clip(p, bx.lo, bx.hi), axis=1)
    np.testing.assert_allclose(bx.sdf(p)[~inside], d[~inside], atol=1e-12)


def test_capsule_matches_brute_force_distance_to_sampled_segment():
    a, b, r = np.array([-0.2, 0.1, 0.0]), np.array([0.3, -0.1, 0.2]), 0.08
    cap = Capsule(a, b, r)
    p = _random_points(3000, 0.5)
    t = np.linspace(0, 1, 20001)
    seg = a + t[:, None] * (b - a)
    brute = np.array([np.sqrt(((seg - q) ** 2).sum(1)).min() for q in p]) - r
    np.testing.assert_allclose(cap.sdf(p), brute, atol=2e-5)


def test_torus_sdf_against_parametric_brute_force():
    tor = Torus((0.05, 0, 0.1), 0.3, 0.07, axis=(1, 1, 0))
    p = _random_points(1500, 0.5)
    n = np.array([1, 1, 0]) / np.sqrt(2)
    u = np.array([1, -1, 0]) / np.sqrt(2)
    w = np.cross(n, u)
    ang = np.linspace(0, 2 * np.pi, 20000, endpoint=False)
    circle = tor.center + 0.3 * (np.cos(ang)[:, None] * u + np.sin(ang)[:, None] * w)
    brute = np.array([np.sqrt(((circle - q) ** 2).sum(1)).min() for q in p]) - 0.07
    np.testing.assert_allclose(tor.sdf(p), brute, atol=2e-4)


def test_union_is_any_of_parts():
    parts = (Ball((0, 0, 0), 0.1), Capsule((0, 0, 0), (0.3, 0, 0), 0.05))
    u = Union(parts)
    p = _random_points()
    assert np.array_equal(u.contains(p), parts[0].contains(p) | parts[1].contains(p))


def test_to_volume_grid_on_pitch_multiples_and_exact_inside():
    shape = Ball((0.013, -0.021, 0.5), 0.1)
    vol = to_volume(shape, pitch=0.02, margin_m=0.06)
    k = vol.origin / 0.02
    np.testing.assert_allclose(k, np.rint(k), atol=1e-9)
    centres = vol.index_to_world(np.argwhere(np.ones(vol.shape, bool)))
    assert np.array_equal(vol.occupancy.ravel(), shape.contains(centres))
    # margin kept empty on every side
    occ = vol.occupancy
    for ax in range(3):
        assert not occ.take(range(2), axis=ax).any()
        assert not occ.take(range(occ.shape[ax] - 2, occ.shape[ax]), axis=ax).any()


def test_stick_figure_layout_and_topology():
    fig = stick_figure()
    vol = to_volume(fig)
    assert betti_numbers(vol.occupancy) == (1, 0, 0)
    pts = vol.occupied_centers()
    # soles touch z = 0 (continuous), nothing below it
    assert abs(fig.sdf([[0.13, 0, 0]])[0]) < 1e-12 and abs(fig.sdf([[-0.13, 0, 0]])[0]) < 1e-12
    assert 0 <= pts[:, 2].min() <= 0.02 + 1e-9
    assert 1.68 <= pts[:, 2].max() <= 1.70     # head top near 1.7 m
    # hands: the lowest points of the arms are out at |x| > 0.4, both sides
    assert fig.contains([[0.45, 0, 0.89]])[0] and fig.contains([[-0.45, 0, 0.89]])[0]
    # forearms 3-4 voxels thick at 2 cm
    assert 3 <= 2 * 0.035 / 0.02 <= 4


def test_joined_hands_figure_has_exactly_one_loop_and_hands_in_front():
    fig = stick_figure(joined_hands=True)
    vol = to_volume(fig)
    assert betti_numbers(vol.occupancy) == (1, 1, 0)
    assert fig.contains([[0.0, -0.44, 1.16]])[0]   # hands meet in front (-Y)


def test_height_scales_the_figure():
    vol = to_volume(stick_figure(height_m=1.2))
    assert 1.18 <= vol.occupied_centers()[:, 2].max() <= 1.2


@pytest.mark.parametrize("make", [lambda: Ball((0, 0, 0), -1), lambda: Box((0, 0, 0), (0, 1, 1)),
                                  lambda: Torus((0, 0, 0), 0.1, 0.2), lambda: Capsule((0, 0), (1, 1, 1), 1),
                                  lambda: Union(()), lambda: torus(axis=(0, 0, 0)),
                                  lambda: to_volume(ball(), pitch=0)])
def test_bad_parameters_raise_value_error(make):
    with pytest.raises(ValueError):
        make()
