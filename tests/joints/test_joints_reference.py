"""The compiled joint fit gives the slow reference's joints, bit for bit (paper section 2.4).

Reference: :mod:`tests.fixtures.joints_reference`, the networkx trail search, the
numpy dynamic programme and the numpy means the speed work replaced. Hand-built
graphs of :mod:`tests.fixtures.branch_graphs` (every rule's case), the same graphs
with noise and other labels (several curves per label, loops, rings), and frames
of the real pipeline (capsule people carved, thinned and matched against the
shipped MGDB) are fitted both ways; every field of :class:`~volcap.joints.fit.Joints`
must be equal (same keys in the same order, same dtype, same bits).
"""

import networkx as nx
import numpy as np
import pytest

from tests.fixtures import joints_reference as ref
from tests.fixtures.branch_graphs import (
    MIRROR,
    C,
    E_A,
    H,
    N,
    P,
    S_A,
    add_branch,
    connect,
    labels_of,
    stick_figure,
)
from tests.fixtures.solids import stick_figure as capsule_person
from tests.fixtures.solids import to_volume
from volcap.defaults import default_mgdb
from volcap.joints.curves import join_branches, points_close
from volcap.joints.fit import fit_joints
from volcap.joints.polyline import curve_length, fit_polyline, interior_angles
from volcap.labels import LABELS
from volcap.mgdb.database import load_database
from volcap.pipeline import estimate_graph, skeleton_stages

FIELDS = ("positions", "angles", "polylines", "point_names", "curves", "radii")


def _same(a, b, what):
    if isinstance(a, dict):
        assert list(a) == list(b), what
        for k in a:
            _same(a[k], b[k], f"{what}.{k}")
    elif isinstance(a, (tuple, str, float)):
        assert type(a) is type(b) and a == b, (what, a, b)
    else:
        a, b = np.asarray(a), np.asarray(b)
        assert a.dtype == b.dtype and a.shape == b.shape, what
        assert a.tobytes() == b.tobytes(), what  # bit for bit, NaN and -0.0 included


def _check(graph, labels, **kw):
    """Fit both ways: the same Joints, or the same exception."""
    try:
        want = ref.fit_joints(graph, labels, **kw)
    except Exception as e:  # noqa: BLE001 - the new code must fail alike
        with pytest.raises(type(e)):
            fit_joints(graph, labels, **kw)
        return None
    got = fit_joints(graph, labels, **kw)
    for f in FIELDS:
        _same(getattr(got, f), getattr(want, f), f)
    return got


def _hand_graphs():
    yield stick_figure()
    yield stick_figure(reverse=(0, 2, 4))
    yield stick_figure(reverse=(3,), flip=True)
    g = stick_figure()
    g.nodes[0]["label"] = "HEAD_UPARM"
    yield g
    # hand on the head: a loop back to the shoulder junction (open_loop)
    elbow, shoulder = np.array([0.25, 0.0, 1.55]), np.array([0.18, 0.0, 1.42])
    g = nx.Graph()
    add_branch(g, 0, "HEAD_BODY_ARMS", [P, C, N, H, elbow, shoulder], (1, 1))
    add_branch(g, 1, "LEG_A", [P, P + [0.1, 0, -0.5], P + [0.1, 0, -0.9]], (1, -1), 0.04)
    add_branch(g, 2, "ARM_A", [shoulder, shoulder + [0.2, 0.0, -0.3]], (1, -1))
    connect(g)
    yield g
    # two branches between the same junctions (a ring of one label), a ring at one
    # junction, and a disconnected second curve of the same label
    g = nx.Graph()
    add_branch(g, 0, "ARM_A", [C, S_A, E_A], (0, 1))
    add_branch(g, 1, "ARM_A", [C, S_A + [0, 0.05, 0], E_A], (0, 1))
    add_branch(g, 2, "ARM_A", [E_A, E_A + [0.2, 0, -0.1]], (1, -1))
    add_branch(g, 3, "ARM_A", [C * MIRROR + [-0.3, 0, 0], C * MIRROR + [-0.5, 0, -0.2]], (5, -1))
    add_branch(g, 4, "UNLABELED", [E_A, E_A + [0, 0.05, 0], E_A + [0.03, 0.05, 0], E_A], (1, 1))
    add_branch(g, 5, "BODY", [C, P], (0, 2))
    add_branch(g, 6, "LEG_A", [P, P + [0.1, 0, -0.8]], (2, -1), 0.04)
    add_branch(g, 7, "LEG_B", [P, P + [-0.1, 0, -0.8]], (2, -1), 0.04)
    connect(g)
    yield g


@pytest.mark.parametrize("extend", [True, False])
def test_hand_built_graphs_fit_as_before(extend):
    for g in _hand_graphs():
        _check(g, labels_of(g), extend_to_surface=extend)


def test_noisy_and_relabelled_graphs_fit_as_before():
    rng = np.random.default_rng(7)
    names = sorted(LABELS)
    for trial in range(40):
        for g in _hand_graphs():
            g = g.copy()
            for n in g:
                d = dict(g.nodes[n])
                d["points_m"] = d["points_m"] + rng.normal(0, 0.004, d["points_m"].shape)
                d["radius_m"] = d["radius_m"] * rng.uniform(0.7, 1.3, len(d["radius_m"]))
                if rng.random() < 0.3:
                    d["tips_m"] = [None if rng.random() < 0.5 else
                                   d["points_m"][s] + rng.normal(0, 0.03, 3) for s in (0, -1)]
                g.nodes[n].update(d)
            labels = labels_of(g)
            if trial % 2:
                labels = {n: names[rng.integers(len(names))] for n in g}
            _check(g, labels, extend_to_surface=bool(trial % 3))


@pytest.fixture(scope="module")
def real_frames():
    db = load_database(default_mgdb())
    out = []
    for joined in (False, True):
        graph = skeleton_stages(to_volume(capsule_person(joined_hands=joined))).graph
        out.append((graph, estimate_graph(graph, db)["labels"]))
    return out


def test_real_frames_fit_as_before(real_frames):
    for graph, labels in real_frames:
        for extend in (True, False):
            assert _check(graph, labels, extend_to_surface=extend).positions


@pytest.mark.parametrize("n", [2, 3, 4, 5, 9, 40, 150])
def test_polyline_programme_matches_numpy(n):
    rng = np.random.default_rng(n)
    for trial in range(30):
        pts = np.cumsum(rng.normal(0, 0.02, (n, 3)), axis=0)
        if trial % 10 == 0:
            pts[:] = pts[0]  # no length: the fractions are evenly spaced
        k = int(rng.integers(1, 6))
        prior = np.sort(rng.uniform(0, 1, k + 1)).tolist()
        if k > 2:
            prior[1] = None
        sd = rng.uniform(0.05, 0.3, k + 1).tolist() if trial % 2 else 0.12
        for p in (prior, None):
            got = fit_polyline(pts, k, p, scale_m=0.02, prior_sd=sd)
            want = ref.fit_polyline(pts, k, p, scale_m=0.02, prior_sd=sd)
            assert got.dtype == want.dtype and np.array_equal(got, want)


def test_joined_curves_and_point_test_match_the_reference():
    for g in _hand_graphs():
        for lab in set(labels_of(g).values()):
            nodes = [n for n in g if g.nodes[n]["label"] == lab]
            got, want = join_branches(g, nodes), ref.join_branches(g, nodes)
            assert len(got) == len(want)
            for (p, r, e), (p2, r2, e2) in zip(got, want):
                assert e == e2 and p.tobytes() == p2.tobytes() and r.tobytes() == r2.tobytes()
    rng = np.random.default_rng(3)
    for _ in range(2000):
        a = rng.normal(0, 1, 3)
        b = a + rng.normal(0, 1, 3) * 10.0 ** rng.integers(-12, 0)
        assert points_close(a.tolist(), b.tolist()) == np.allclose(a, b)
    for a, b in (([np.inf, 0, 0], [np.inf, 0, 0]), ([np.nan, 0, 0], [np.nan, 0, 0]),
                 ([np.inf, 0, 0], [1e300, 0, 0])):
        assert points_close(a, b) == np.allclose(a, b)


def test_lengths_and_angles_match_numpy():
    rng = np.random.default_rng(11)
    for n in (1, 2, 3, 4, 7, 30, 200):
        for trial in range(40):
            p = np.cumsum(rng.normal(0, 0.03, (n, 3)), axis=0)
            if trial % 4 == 0 and n > 2:
                p[1] = p[0]  # a zero-length segment
            got, want = curve_length(p), ref.curve_length(p)
            assert type(got) is type(want) and got == want
            a, b = interior_angles(p), ref.interior_angles(p)
            assert a.dtype == b.dtype and a.tobytes() == b.tobytes()
