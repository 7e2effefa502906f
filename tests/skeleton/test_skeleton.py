"""Skeleton analysis: voxel classes, junction clusters, branches, owned volume."""

import numpy as np
import pytest
from hypothesis import given, settings
from skan import Skeleton as SkanSkeleton, summarize

from tests.fixtures.solids import ball, stick_figure, to_volume, torus
from volcap.skeleton.skeletonize import Skeleton, skeletonize_volume
from volcap.skeleton.tracing import trace_branches
from volcap.skeleton.thinning import thin
from volcap.skeleton.betti import betti_numbers
from volcap.volume import Volume

from tests.fixtures.strategies import blobs


def _vol(mask, pitch=1.0):
    return Volume(mask, (0, 0, 0), pitch)


def _mask_of(voxels):
    voxels = voxels - voxels.min(0)
    m = np.zeros(tuple(voxels.max(0) + 1), bool)
    m[tuple(voxels.T)] = True
    return m


def _line(shape, pts):
    m = np.zeros(shape, bool)
    for p in pts:
        m[tuple(p)] = True
    return m


@pytest.fixture(scope="module")
def figure(stick_volume):
    return skeletonize_volume(stick_volume)


@pytest.fixture(scope="module")
def joined():
    return skeletonize_volume(to_volume(stick_figure(joined_hands=True)))


def test_stick_figure_branches_junctions_and_ends(figure):
    sk = figure
    assert (sk.n_branches, sk.n_junctions, sk.n_components, sk.cycle_rank) == (6, 2, 1, 0)
    ends = sorted(b.end_types for b in sk.branches)
    assert ends.count(("junction", "end")) == 5 and ends.count(("junction", "junction")) == 1
    # free ends: head near the top, hands out to the sides, feet near the floor
    tips = np.array([b.points_m[-1] for b in sk.branches if b.end_types == ("junction", "end")])
    assert tips[:, 2].max() > 1.5                                  # head
    assert (np.abs(tips[:, 0]) > 0.35).sum() == 2                   # hands
    assert (tips[:, 2] < 0.2).sum() == 2                            # feet
    # shoulder junction above the hip junction, both on the body axis
    jz = sorted(sk.junction_points_m[:, 2])
    assert 0.8 < jz[0] < 1.1 and 1.2 < jz[1] < 1.5
    assert np.abs(sk.junction_points_m[:, :2]).max() < 0.05


def test_joined_hands_has_one_loop_branch(joined):
    sk = joined
    assert sk.cycle_rank == 1 and sk.n_components == 1
    loops = [b for b in sk.branches if b.end_types == ("junction", "junction")
             and b.end_junctions[0] == b.end_junctions[1]]
    assert len(loops) == 1
    # the loop passes through the joined hands in front of the chest
    assert loops[0].points_m[:, 1].min() < -0.4


def test_owner_covers_every_occupied_voxel_and_volumes_add_up(figure, joined):
    for sk in (figure, joined):
        occ = sk.volume.occupancy
        assert (sk.owner[occ] >= 0).all() and (sk.owner[~occ] == -1).all()
        assert sum(b.n_voxels for b in sk.branches) == sk.volume.n_voxels
        np.testing.assert_allclose(sum(b.volume_m3 for b in sk.branches),
                                   sk.volume.n_voxels * 0.02 ** 3)
        # each branch owns its own path voxels
        for b in sk.branches:
            assert (sk.owner[tuple(b.path_ijk.T)] == b.id).all()


def test_owner_is_the_nearest_branch_through_the_object():
    # Two bars joined by a thin bridge: the bridge's far end belongs to the
    # bar it is attached to, though it lies closer (in straight line) to the other.
    occ = np.zeros((9, 30, 9), bool)
    occ[3:6, 2:12, 3:6] = True      # bar A along y
    occ[3:6, 18:28, 3:6] = True     # bar B along y
    occ[4, 11:16, 4] = True         # spur off A that almost reaches B
    vol = _vol(occ)
    sk = skeletonize_volume(vol)
    assert sk.n_components == 2
    owner = sk.owner_on(vol)        # back on the uncropped grid
    assert owner.shape == occ.shape and ((owner >= 0) == occ).all()
    tip = owner[4, 15, 4]
    assert tip == owner[4, 6, 4] != owner[4, 22, 4]


def test_branch_points_meet_at_junction_centres_and_radius_is_local_depth(figure):
    sk = figure
    for b in sk.branches:
        assert len(b.points_m) == len(b.radius_m)
        for end, j in zip((0, -1), b.end_junctions):
            if j >= 0:
                np.testing.assert_allclose(b.points_m[end], sk.junction_points_m[j])
        inner = np.sqrt(sk.sqdist[tuple(b.path_ijk.T)]) * 0.02
        np.testing.assert_allclose(b.radius_m[1:1 + len(inner)], inner)
        assert np.isclose(b.length_m, np.linalg.norm(np.diff(b.points_m, axis=0), axis=1).sum())
    # forearm radius ~3.5 cm, torso ~13 cm
    r = {round(b.length_m, 2): np.median(b.radius_m) for b in sk.branches}
    assert min(r.values()) < 0.06 and max(r.values()) > 0.09


def test_ball_is_one_zero_length_branch_and_torus_one_loop():
    sk = skeletonize_volume(to_volume(ball()))
    assert sk.n_branches == 1 and sk.branches[0].end_types == ("end", "end")
    assert sk.branches[0].length_m == 0 and sk.cycle_rank == 0
    sk = skeletonize_volume(to_volume(torus(major_m=0.3)))
    (b,) = sk.branches
    assert b.end_types == ("loop", "loop") and sk.cycle_rank == 1
    assert 2 * np.pi * 0.3 * 0.95 < b.length_m < 2 * np.pi * 0.3 * 1.12


def test_trace_hand_made_skeletons():
    # a plus sign: the centre and its 4 neighbours (mutually 26-adjacent
    # diagonally) have >= 3 neighbours, so they form one cluster; arms of 2
    m = np.zeros((9, 9, 3), bool)
    m[1:8, 4, 1] = True
    m[4, 1:8, 1] = True
    tr = trace_branches(m)
    assert tr.n_junctions == 1 and len(tr.junction_voxels[0]) == 5
    assert sorted(len(p) for p in tr.paths) == [2, 2, 2, 2]
    assert all(e == ("junction", "end") for e in tr.end_types)
    # an open chain, a lone voxel and a two-voxel piece, in separate components
    m = _line((12, 12, 12), [(1, 1, 1), (2, 2, 1), (3, 3, 2), (4, 3, 3), (8, 8, 8), (10, 1, 1), (10, 2, 2)])
    tr = trace_branches(m)
    assert tr.n_components == 3
    lens = sorted((len(p), e) for p, e in zip(tr.paths, tr.end_types))
    assert lens == [(1, ("end", "end")), (2, ("end", "end")), (4, ("end", "end"))]
    chain = [p for p in tr.paths if len(p) == 4][0]
    assert np.abs(np.diff(chain, axis=0)).max() == 1     # ordered: consecutive voxels adjacent
    assert trace_branches(np.zeros((3, 3, 3), bool)).paths == ()


def test_theta_shape_two_junctions_three_branches():
    # a ring with a diameter: two junctions, three branches between them
    m = np.zeros((15, 15, 3), bool)
    g = np.mgrid[0:15, 0:15]
    ring = np.abs(np.hypot(g[0] - 7, g[1] - 7) - 5) < 0.5
    m[:, :, 1] = ring
    m[3:12, 7, 1] = True
    sk = Skeleton.from_thinned(_vol(m | False), thin(m))
    assert sk.cycle_rank == betti_numbers(thin(m))[1] == 2


@settings(max_examples=40, deadline=None)
@given(occ=blobs())
def test_cycle_rank_and_components_match_betti_numbers_of_the_skeleton(occ):
    sk = skeletonize_volume(_vol(occ))
    b0, b1, _ = betti_numbers(sk.mask)
    assert sk.n_components == b0
    assert sk.cycle_rank == b1 == betti_numbers(occ)[1]
    # the branch graph sees every loop except rings hidden inside a junction
    # cluster; with none of those the two counts agree
    hidden = sum(betti_numbers(np.pad(_mask_of(jv), 1))[1] for jv in sk.trace.junction_voxels)
    assert sk.graph_cycle_rank == b1 - hidden
    assert sum(len(p) for p in sk.trace.paths) + sum(len(j) for j in sk.trace.junction_voxels) \
        == sk.n_skeleton_voxels
    assert (sk.owner_on(_vol(occ))[occ] >= 0).all()
    assert sk.volume.n_voxels == occ.sum()


@pytest.mark.filterwarnings("ignore:The inplace keyword")
def test_classes_and_comparison_with_skan(figure):
    cls = figure.classes()
    assert (cls[figure.mask] > 0).all() and (cls[~figure.mask] == 0).all()
    assert (cls == 1).sum() == 5
    # skan on the same skeleton: same number of junction-to-end branches
    summ = summarize(SkanSkeleton(figure.mask), separator="_")
    assert (summ["branch_type"] == 1).sum() == 5


def test_deterministic_and_validated():
    vol = to_volume(stick_figure())
    a, b = skeletonize_volume(vol), skeletonize_volume(vol)
    assert [x.end_junctions for x in a.branches] == [x.end_junctions for x in b.branches]
    assert np.array_equal(a.owner, b.owner)
    with pytest.raises(ValueError, match="shape"):
        Skeleton.from_thinned(vol, np.zeros((3, 3, 3), bool))
    timings = {}
    skeletonize_volume(vol, timings=timings)
    assert set(timings) == {"distance", "thinning", "skeleton"}


def test_owner_matches_brute_force_geodesic_distances(figure):
    """Each voxel's owner is a branch at minimal 3-4-5 chamfer distance through
    the object (scipy Dijkstra from each branch's voxels as the reference)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import dijkstra
    sk = figure
    occ = sk.volume.occupancy
    idx = np.argwhere(occ)
    index = np.full(occ.shape, -1, np.int64)
    index[tuple(idx.T)] = np.arange(len(idx))
    rows, cols, w = [], [], []
    for off in np.array(np.meshgrid(*[[-1, 0, 1]] * 3, indexing="ij")).reshape(3, -1).T:
        n_nz = int(np.count_nonzero(off))
        if n_nz == 0:
            continue
        q = idx + off
        ok = np.all((q >= 0) & (q < occ.shape), axis=1)
        nb = np.full(len(idx), -1)
        nb[ok] = index[tuple(q[ok].T)]
        hit = nb >= 0
        rows.append(np.nonzero(hit)[0]); cols.append(nb[hit]); w.append(np.full(hit.sum(), 2.0 + n_nz))
    g = coo_matrix((np.concatenate(w), (np.concatenate(rows), np.concatenate(cols))),
                   shape=(len(idx), len(idx))).tocsr()
    dist = np.stack([dijkstra(g, indices=index[tuple(b.path_ijk.T)], min_only=True)
                     for b in sk.branches])
    own = sk.owner[tuple(idx.T)]
    np.testing.assert_array_equal(dist[own, np.arange(len(idx))], dist.min(axis=0))


def test_free_end_tips_are_unbiased_surface_points_of_a_capsule_arm():
    # The arm capsule's far surface lies anywhere within a voxel beyond the last
    # voxel centre the hull keeps; the tip (farthest centres + half a voxel) is
    # then off by at most half a voxel, half the time either way. Without the
    # half voxel it would fall short by half a voxel on average.
    from tests.fixtures.solids import Capsule, Union
    pitch = 0.02
    errors = []
    for off in np.linspace(0.0005, 0.0195, 9):
        far = np.array([0.70 + off, 0.0, 1.0])
        body = Union((Capsule((0, 0, 0.6), (0, 0, 1.2), 0.12),
                      Capsule((0.0, 0, 1.0), far - (0.04, 0, 0), 0.04)))
        g = skeletonize_volume(to_volume(body, pitch=pitch))
        tips = [np.asarray(t) for b in g.branches for t in b.tips_m if t is not None]
        tip = min(tips, key=lambda t: np.linalg.norm(t - far))
        assert np.linalg.norm(tip[1:] - far[1:]) < 1e-9  # on the axis
        errors.append(tip[0] - far[0])
    errors = np.array(errors) / pitch
    assert np.abs(errors).max() <= 0.5 + 1e-9
    assert abs(errors.mean()) < 0.15
