"""The matching index built from the MGDB index's columns equals the one built from graphs."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from volcap.matching.edit_distance import match
from volcap.matching.index import build_index, index_for
from volcap.mgdb.database import Database, load_database

REPO = Path(__file__).resolve().parents[2]
SHIPPED = REPO / "mgdb"


@pytest.fixture(scope="module")
def db(tmp_path_factory):
    """Every 20th graph of the shipped database (about 190 real entries), loaded from its index."""
    if not (SHIPPED / "mgdb.yaml").is_file():
        pytest.skip("the shipped mgdb/ is not in this checkout")
    path = tmp_path_factory.mktemp("db") / "db"
    (path / "graphs").mkdir(parents=True)
    shutil.copy2(SHIPPED / "mgdb.yaml", path / "mgdb.yaml")
    for f in sorted((SHIPPED / "graphs").glob("*.yaml"))[::20]:
        shutil.copy2(f, path / "graphs" / f.name)
    load_database(path)                       # writes the index
    return load_database(path)


def as_graphs(db) -> Database:
    """The same database with its graphs in a plain dict (built from networkx graphs)."""
    return Database(db.path, db.name, db.description, db.k1, db.k2,
                    {k: db.graphs[k] for k in db.graphs}, db.labels, db.k3)


def test_same_arrays_bit_for_bit(db):
    cols, graphs = build_index(db), build_index(as_graphs(db))
    assert cols.ids == graphs.ids and (cols.k1, cols.k2, cols.k3) == (graphs.k1, graphs.k2, graphs.k3)
    for a, b in zip(cols.packed, graphs.packed):
        assert a.dtype == b.dtype and a.shape == b.shape
        assert a.tobytes() == b.tobytes()     # NaN padding included
    assert cols.sorted_vol.tobytes() == graphs.sorted_vol.tobytes()
    assert cols.n_edges.tobytes() == graphs.n_edges.tobytes()
    for r in range(len(cols.ids)):
        a, b = cols.arrays[r], graphs.arrays[r]
        assert a.nodes == b.nodes and a.n_edges == b.n_edges
        assert all(x.tobytes() == y.tobytes() for x, y in zip(a[1:6], b[1:6]))
        assert cols.graphs[r] is graphs.graphs[r]


def test_same_matches(db):
    g = db.graphs[list(db.graphs)[7]].graph.copy()     # a model, its attributes perturbed
    for i, n in enumerate(g.nodes):
        g.nodes[n]["length"] *= 1.0 + 0.05 * (i % 3)
        g.nodes[n]["volume"] *= 1.0 - 0.04 * (i % 2)
    for k3 in (0.0, 1.0):
        a = match(g, db, k=5, k3=k3)
        b = match(g, as_graphs(db), k=5, k3=k3)
        assert [(m.model_id, m.cost, m.mapping) for m in a] == \
            [(m.model_id, m.cost, m.mapping) for m in b]


def test_index_is_kept_while_the_table_is_unchanged(db):
    assert index_for(db) is index_for(db)
    changed = load_database(db.path)
    before = index_for(changed)
    first = next(iter(changed.graphs))
    changed.graphs[first] = changed.graphs[first]   # now only the graphs describe the table
    after = index_for(changed)
    assert after is not before and after.ids == before.ids
    assert np.array_equal(after.packed[1], before.packed[1])
