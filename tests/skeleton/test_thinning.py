"""Distance-ordered thinning: simple points, topology, thickness, centring."""

import numpy as np
import pytest
from hypothesis import given, settings
from scipy import ndimage as ndi
from skimage.morphology import skeletonize

from volcap.skeleton.distance import squared_edt
from tests.fixtures.solids import Torus, Union, ball, stick_figure, to_volume, torus
from tests.fixtures.strategies import blobs
from volcap.skeleton.tracing import voxel_degrees
from volcap.skeleton.thinning import is_simple_point, prune_spurs, thin
from volcap.skeleton.betti import betti_numbers

S26 = np.ones((3, 3, 3), bool)
S6 = ndi.generate_binary_structure(3, 1)
CORNERS = np.zeros((3, 3, 3), bool)
CORNERS[::2, ::2, ::2] = True


def brute_simple(nb):
    """(26, 6) simple point by labelling, the definition of Bertrand & Malandain."""
    obj = nb.copy()
    obj[1, 1, 1] = False
    t26 = ndi.label(obj, S26)[1]
    bg = ~nb
    bg[1, 1, 1] = False
    bg[CORNERS] = False                 # the 18-neighbourhood only
    lab, _ = ndi.label(bg, S6)
    faces = [lab[1, 1, 0], lab[1, 1, 2], lab[1, 0, 1], lab[1, 2, 1], lab[0, 1, 1], lab[2, 1, 1]]
    t6 = len({f for f in faces if f > 0})
    return t26 == 1 and t6 == 1


def test_simple_point_test_matches_brute_force_on_random_neighbourhoods():
    rng = np.random.default_rng(3)
    n_simple = 0
    for density in (0.2, 0.4, 0.5, 0.6, 0.8, 0.9):
        for _ in range(2500):
            nb = rng.random((3, 3, 3)) < density
            nb[1, 1, 1] = True
            ours = is_simple_point(nb)
            assert ours == brute_simple(nb), nb.astype(int)
            n_simple += ours
    assert 1000 < n_simple < 14000   # both outcomes well represented


def test_simple_point_deletion_preserves_topology_of_isolated_block():
    rng = np.random.default_rng(5)
    for _ in range(1500):
        nb = rng.random((3, 3, 3)) < 0.55
        nb[1, 1, 1] = True
        if is_simple_point(nb):
            before = betti_numbers(np.pad(nb, 2))
            nb2 = nb.copy()
            nb2[1, 1, 1] = False
            assert betti_numbers(np.pad(nb2, 2)) == before


@pytest.mark.parametrize("case,simple", [
    ("isolated", False), ("one_neighbour", True), ("full_cube", False), ("bridge", False),
    ("face_plate", False)])
def test_simple_point_hand_cases(case, simple):
    nb = np.zeros((3, 3, 3), bool)
    nb[1, 1, 1] = True
    if case == "one_neighbour":
        nb[0, 0, 0] = True
    elif case == "full_cube":
        nb[:] = True          # deleting the centre makes a cavity
    elif case == "bridge":
        nb[0, 1, 1] = nb[2, 1, 1] = True
    elif case == "face_plate":
        nb[:, :, 1] = True    # centre of a plate: deletion punches a tunnel
    assert is_simple_point(nb) is simple


def _ends(skel):
    deg = voxel_degrees(skel)
    return int((skel & (deg == 1)).sum())


@pytest.mark.parametrize("radius,center", [(0.05, (0, 0, 0)), (0.1, (0.01, 0, 0)),
                                           (0.2, (0.003, 0.007, 0.001)), (0.3, (0, 0, 0))])
def test_ball_thins_to_one_voxel_near_its_centre(radius, center):
    vol = to_volume(ball(radius, center))
    skel = thin(vol.occupancy)
    assert skel.sum() == 1
    p = vol.index_to_world(np.argwhere(skel)[0])
    assert np.linalg.norm(p - center) <= 0.02 * np.sqrt(3)


def test_torus_thins_to_one_closed_loop_of_one_voxel_thickness():
    vol = to_volume(torus())
    skel = thin(vol.occupancy)
    assert betti_numbers(skel) == (1, 1, 0)
    deg = voxel_degrees(skel)
    assert (deg[skel] == 2).all()          # a simple closed curve: no ends, no crossings
    # on the core circle (radius 0.3 m in z = 0) within a voxel
    p = vol.index_to_world(np.argwhere(skel))
    assert np.abs(np.hypot(p[:, 0], p[:, 1]) - 0.3).max() <= 0.02 * 1.5
    assert np.abs(p[:, 2]).max() <= 0.02


def test_stick_figure_is_a_tree_with_five_ends_and_joined_hands_one_loop():
    skel = thin(to_volume(stick_figure()).occupancy)
    assert betti_numbers(skel) == (1, 0, 0) and _ends(skel) == 5
    skel = thin(to_volume(stick_figure(joined_hands=True)).occupancy)
    assert betti_numbers(skel) == (1, 1, 0) and _ends(skel) == 3   # head and two feet


def test_hollow_box_and_linked_tori_keep_cavity_and_tunnels():
    hollow = np.zeros((12, 12, 12), bool)
    hollow[1:11, 1:11, 1:11] = True
    hollow[4:8, 4:8, 4:8] = False
    assert betti_numbers(thin(hollow)) == betti_numbers(hollow) == (1, 0, 1)
    linked = Union((Torus((0, 0, 0), 0.3, 0.07), Torus((0.3, 0, 0), 0.3, 0.07, axis=(0, 1, 0))))
    occ = to_volume(linked).occupancy
    assert betti_numbers(thin(occ)) == betti_numbers(occ) == (2, 2, 0)


@settings(max_examples=60, deadline=None)
@given(occ=blobs())
def test_thinning_preserves_betti_numbers_and_leaves_only_non_deletable_voxels(occ):
    skel = thin(occ)
    assert not (skel & ~occ).any()
    assert betti_numbers(skel) == betti_numbers(occ)
    deg = voxel_degrees(skel)
    p = np.pad(skel, 1)
    for i, j, k in np.argwhere(skel):
        nb = p[i:i + 3, j:j + 3, k:k + 3]
        assert deg[i, j, k] == 1 or not is_simple_point(nb)
    assert np.array_equal(thin(skel), skel)   # idempotent


@pytest.mark.parametrize("width", [3, 4])
def test_forearm_bars_keep_a_skeleton_spanning_most_of_their_length(width):
    # scikit-image issue #3757: Lee 1994 returns nothing for a 4x4 bar.
    occ = np.zeros((width + 2, width + 2, 44), bool)
    occ[1:-1, 1:-1, 2:-2] = True
    skel = thin(occ)
    assert betti_numbers(skel) == (1, 0, 0)
    z = np.nonzero(skel.any(axis=(0, 1)))[0]
    assert z.max() - z.min() + 1 >= 0.8 * 40
    assert _ends(skel) == 2


def test_skeleton_of_long_box_and_cylinder_lies_on_the_axis():
    box = np.zeros((11, 11, 62), bool)
    box[1:10, 1:10, 1:61] = True
    idx = np.argwhere(thin(box))
    assert np.abs(idx[:, :2] - 5).max() <= 1
    g = np.mgrid[0:15, 0:15, 0:60]
    cyl = ((g[0] - 7) ** 2 + (g[1] - 7) ** 2 <= 36) & (g[2] >= 2) & (g[2] < 58)
    idx = np.argwhere(thin(cyl))
    assert np.abs(idx[:, :2] - 7).max() <= 1
    assert idx[:, 2].max() - idx[:, 2].min() >= 40


def test_lee_method_is_scikit_image_and_agrees_where_it_preserves_topology():
    for shape in (stick_figure(), stick_figure(joined_hands=True), torus()):
        occ = to_volume(shape).occupancy
        lee = thin(occ, method="lee")
        assert np.array_equal(lee, skeletonize(occ).astype(bool))
        if betti_numbers(lee) == betti_numbers(occ):
            assert betti_numbers(thin(occ)) == betti_numbers(lee)
            assert _ends(thin(occ)) == _ends(lee)


def test_given_sqdist_equals_computed_and_validated():
    occ = to_volume(stick_figure()).occupancy
    assert np.array_equal(thin(occ, sqdist=squared_edt(occ)), thin(occ))
    with pytest.raises(ValueError, match="shape"):
        thin(occ, sqdist=np.zeros((2, 2, 2), np.int32))
    with pytest.raises(ValueError, match="method"):
        thin(occ, method="zhang")
    with pytest.raises(ValueError, match="squared distances"):
        thin(occ, sqdist=-np.ones(occ.shape, np.int32))
    assert not thin(np.zeros((3, 3, 3), bool)).any()


def test_prune_removes_a_spur_without_changing_topology():
    vol = to_volume(stick_figure())
    occ = vol.occupancy.copy()
    # a 3x3 bump, 2 voxels high, on the front of the chest grows a spur
    i, j, k = vol.world_to_index([0.0, -0.13, 1.15])
    while not occ[i, j, k]:
        j += 1
    occ[i - 1:i + 2, j - 2:j, k - 1:k + 2] = True
    sq = squared_edt(occ)
    skel = thin(occ, sqdist=sq)
    assert _ends(skel) == 6
    pruned = prune_spurs(skel, sq)
    assert betti_numbers(pruned) == betti_numbers(skel) == (1, 0, 0)
    assert _ends(pruned) == 5
    assert not (pruned & ~skel).any()
    # the limbs are untouched: pruning the clean figure changes nothing
    clean = thin(vol.occupancy)
    assert np.array_equal(prune_spurs(clean, squared_edt(vol.occupancy)), clean)


@pytest.mark.parametrize("make,expected", [
    (lambda: to_volume(ball()).occupancy, (1, 0, 0)),
    (lambda: to_volume(torus()).occupancy, (1, 1, 0)),
    (lambda: to_volume(Union((Torus((0, 0, 0), 0.3, 0.07),
                              Torus((0.3, 0, 0), 0.3, 0.07, axis=(0, 1, 0))))).occupancy, (2, 2, 0)),
    (lambda: to_volume(stick_figure(joined_hands=True)).occupancy, (1, 1, 0)),
])
def test_betti_numbers_of_known_shapes(make, expected):
    assert betti_numbers(make()) == expected


def test_betti_numbers_of_hand_made_voxel_sets():
    hollow = np.zeros((7, 7, 7), bool)
    hollow[1:6, 1:6, 1:6] = True
    hollow[3, 3, 3] = False
    assert betti_numbers(hollow) == (1, 0, 1)
    two_cavities = np.pad(np.ones((5, 9, 5), bool), 1)
    two_cavities[3, 3, 3] = two_cavities[3, 7, 3] = False
    assert betti_numbers(two_cavities) == (1, 0, 2)
    # two voxels touching at a corner: one 26-component; a diagonal ring of
    # four voxels around a hole is one tunnel
    diag = np.zeros((2, 2, 2), bool)
    diag[0, 0, 0] = diag[1, 1, 1] = True
    assert betti_numbers(diag) == (1, 0, 0)
    ring = np.zeros((3, 3, 1), bool)
    ring[0, 1, 0] = ring[1, 0, 0] = ring[2, 1, 0] = ring[1, 2, 0] = True
    assert betti_numbers(ring) == (1, 1, 0)
    assert betti_numbers(np.zeros((2, 2, 2), bool)) == (0, 0, 0)


def test_euler_characteristic_matches_scikit_image():
    from skimage.measure import euler_number
    from volcap.skeleton.betti import euler_characteristic
    rng = np.random.default_rng(11)
    for _ in range(200):
        occ = rng.random(tuple(rng.integers(1, 9, 3))) < rng.uniform(0.2, 0.8)
        assert euler_characteristic(occ) == euler_number(occ, connectivity=3)
