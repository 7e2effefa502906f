"""The compiled skeleton analysis gives the slow reference's tables and graph, bit for bit.

Reference: :mod:`tests.fixtures.skeleton_reference`, the numpy/Python code the
kernels replaced (paper 2.3.1, 2.3.2a, 2.4). Analytic shapes of
:mod:`tests.fixtures.solids`, random blobs and noisy volumes are thinned and
analysed both ways; every table, every graph attribute must be equal (same
dtype, same bits).
"""

import numpy as np
import pytest
from hypothesis import given, settings

from tests.fixtures import skeleton_reference as ref
from tests.fixtures.solids import reference_shapes, stick_figure, to_volume
from tests.fixtures.strategies import blobs
from volcap.aot import kernels
from volcap.matching.attributes import add_height
from volcap.matching.graph import skeleton_graph
from volcap.skeleton.betti import betti_numbers, sparse_betti_numbers
from volcap.skeleton.distance import squared_edt
from volcap.skeleton.skeletonize import Skeleton, _crop, skeletonize_volume
from volcap.skeleton.thinning import thin
from volcap.skeleton.tracing import trace_branches
from volcap.volume import Volume


def _same(a, b, what="value"):
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        assert a.dtype == b.dtype and a.shape == b.shape, what
        assert np.array_equal(a, b), what  # floats bit for bit (no NaN here)
    elif isinstance(a, (list, tuple)):
        assert type(a) is type(b) and len(a) == len(b), what
        for i, (x, y) in enumerate(zip(a, b)):
            _same(x, y, f"{what}[{i}]")
    elif isinstance(a, dict):
        assert list(a) == list(b), what
        for k in a:
            _same(a[k], b[k], f"{what}.{k}")
    else:
        assert type(a) is type(b) and a == b, (what, a, b)


def _check(volume: Volume, skel=None, sq=None):
    """Analyse ``volume``'s thinning both ways and compare everything."""
    if sq is None:
        sq = squared_edt(volume.occupancy)
    if skel is None:
        skel = thin(volume.occupancy, sqdist=sq)
    sk = Skeleton.from_thinned(volume, skel, sq)
    tr = ref.trace(skel)
    for name in ("paths", "end_types", "end_junctions", "junction_voxels", "n_components"):
        _same(getattr(sk.trace, name), tr[name], f"trace.{name}")
    own = ref.owner(volume.occupancy, list(tr["paths"]))
    _same(sk.owner, own, "owner")
    tab = ref.tables(volume, skel, sq, tr, own)
    for name in ("junction_points_m", "junction_radius_m", "n_voxels", "cycle_rank",
                 "graph_cycle_rank", "n_skeleton_voxels"):
        _same(getattr(sk, name), tab[name], name)
    assert len(sk.branches) == len(tab["branches"])
    for b, r in zip(sk.branches, tab["branches"]):
        for name, value in r.items():
            _same(getattr(b, name), value, f"branch {b.id}.{name}")
    g, h = add_height(skeleton_graph(sk)), add_height(ref.graph(volume, tr, tab))
    _same(dict(g.graph), dict(h.graph), "graph")
    assert list(g.nodes) == list(h.nodes) and list(g.edges) == list(h.edges)
    for n in g.nodes:
        _same(dict(g.nodes[n]), dict(h.nodes[n]), f"node {n}")
    for e in g.edges:
        _same(dict(g.edges[e]), dict(h.edges[e]), f"edge {e}")
    return sk


@pytest.mark.parametrize("shape", reference_shapes()[0], ids=reference_shapes()[1])
def test_analytic_shapes_match_the_reference(shape):
    volume, _ = _crop(to_volume(shape))
    _check(volume)


def test_uncropped_and_border_touching_volumes_match_the_reference():
    # the owner kernel runs in place only with an empty rim; else on a padded copy
    occ = np.zeros((9, 30, 9), bool)
    occ[3:6, 2:12, 3:6] = True
    occ[3:6, 18:28, 3:6] = True
    occ[4, 11:16, 4] = True
    _check(Volume(occ, (0, 0, 0), 1.0))
    _check(Volume(occ[:, :, 3:], (0, 0, 0), 1.0))
    _check(Volume(occ[3:6, 2:12, 3:6].copy(), (0.5, 0, 0), 0.02))   # a full block


def test_hand_made_skeletons_match_the_reference():
    m = np.zeros((15, 15, 3), bool)
    g = np.mgrid[0:15, 0:15]
    m[:, :, 1] = np.abs(np.hypot(g[0] - 7, g[1] - 7) - 5) < 0.5   # a ring with a diameter
    m[3:12, 7, 1] = True
    _check(Volume(m, (0, 0, 0), 1.0), skel=thin(m))
    _check(Volume(m, (0, 0, 0), 1.0), skel=m)                       # not thin: clusters
    line = np.zeros((12, 12, 12), bool)
    for p in [(1, 1, 1), (2, 2, 1), (3, 3, 2), (4, 3, 3), (8, 8, 8), (10, 1, 1), (10, 2, 2)]:
        line[p] = True
    _check(Volume(line, (0, 0, 0), 1.0), skel=line)
    _check(Volume(np.zeros((4, 4, 4), bool), (0, 0, 0), 1.0))      # empty


@settings(max_examples=30, deadline=None)
@given(occ=blobs())
def test_random_blobs_match_the_reference(occ):
    _check(Volume(occ, (0.1, -0.2, 0.3), 1.0))


def _noisy(seed: int) -> Volume:
    # A speckled hull with a ragged surface: it thins to hundreds of short
    # spurs, whose tips often hinge on a voxel exactly on the root's plane.
    rng = np.random.default_rng(seed)
    occ = to_volume(stick_figure(), pitch=0.02).occupancy
    band = occ ^ np.roll(occ, 1, axis=seed % 3)
    occ = occ ^ (band & (rng.random(occ.shape) < 0.3))
    occ |= rng.random(occ.shape) < 0.003
    return _crop(Volume(occ, (0, 0, 0), 0.02))[0]


@pytest.mark.parametrize("seed", [0, 1])
def test_noisy_volumes_match_the_reference(seed):
    _check(_noisy(seed))


def test_undecided_tips_are_exercised():
    # The case the kernel hands back to numpy (free_end_tip's own float test)
    # must occur in the noisy volumes above, or that code would go untested.
    k = kernels("volcap.skeleton._skeleton_kernel")
    undecided = 0
    for seed in (0, 1):
        sk = skeletonize_volume(_noisy(seed))
        pc, pstart, ends, _, _, _ = sk._flat
        ev = np.stack([pc[pstart[:-1]], pc[pstart[1:] - 1]], axis=1).reshape(-1, 3)
        rad = np.sqrt(sk.sqdist[tuple(ev.T)]).astype(np.float64).reshape(-1, 2)
        status = k.owned_and_tips(sk.owner, np.flatnonzero(sk.volume.occupancy), pc, pstart,
                                  ends, rad, 1.0, 0.5, 0.5)[2]
        undecided += int((status == 2).sum())
    assert undecided > 0


def test_trace_of_random_masks_matches_the_reference():
    rng = np.random.default_rng(7)
    for _ in range(200):
        m = rng.random(tuple(rng.integers(1, 12, 3))) < rng.uniform(0.02, 0.6)
        tr, r = trace_branches(m), ref.trace(m)
        for name in ("paths", "end_types", "end_junctions", "junction_voxels", "n_components"):
            _same(getattr(tr, name), r[name], name)


def test_sparse_betti_numbers_equal_betti_numbers():
    rng = np.random.default_rng(3)
    seen = set()
    for _ in range(1500):
        m = rng.random(tuple(rng.integers(1, 10, 3))) < rng.uniform(0.05, 0.95)
        b = betti_numbers(m)
        assert sparse_betti_numbers(m) == b
        seen |= {i for i in range(3) if b[i] > 0}
    assert seen == {0, 1, 2}  # components, tunnels and cavities all occurred
    assert sparse_betti_numbers(np.zeros((3, 4, 5), bool)) == (0, 0, 0)
    assert sparse_betti_numbers(np.ones((1, 1, 1), bool)) == (1, 0, 0)


def test_geodesic_owner_matches_the_old_kernel_with_many_tied_seeds():
    k = kernels("volcap.skeleton._thinning_kernel")
    rng = np.random.default_rng(11)
    for _ in range(20):
        shape = tuple(int(s) for s in rng.integers(4, 20, 3))
        occ = rng.random(shape) < 0.7
        occ[[0, -1]] = False
        occ[:, [0, -1]] = False
        occ[:, :, [0, -1]] = False
        obj = np.flatnonzero(occ)
        if len(obj) == 0:
            continue
        seeds = rng.choice(obj, size=min(len(obj), int(rng.integers(1, 40))))  # repeats too
        labels = rng.integers(0, 7, len(seeds)).astype(np.int32)
        args = (occ.view(np.uint8).reshape(-1), seeds.astype(np.int64), labels,
                np.array(shape, np.int64))
        assert np.array_equal(k.geodesic_owner(*args), ref.geodesic_owner(*args))
