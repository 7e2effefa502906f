"""The model graphs of a loaded MGDB, built one at a time when first asked for.

A database of 20,000 entries opens in a fraction of a second only if nothing is
done per entry: :class:`GraphTable` holds the columns of the compiled index
(:class:`volcap.mgdb.index.GraphColumns`) and builds the
:class:`volcap.mgdb.database.ModelGraph` of an id (a networkx graph, paper
section 2.3.2b) when it is first read. Matching reads the columns directly
(:func:`volcap.matching.index.index_from_columns`), ``mgdb stats`` summarises
them (:func:`volcap.mgdb.index.summarise`), so neither builds any graph.

It behaves like the ``dict`` it replaces, in the same order (the graph files
by name); writers that add entries in memory (``mgdb generate``) may set and
delete items, after which :attr:`GraphTable.columns` no longer describes the
table (:meth:`GraphTable.unchanged` is False) and matching builds its index from
the graphs.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterator, MutableMapping

from volcap.mgdb.index import GraphColumns, graph_dict, node_ids

__all__ = ["GraphTable"]


class GraphTable(MutableMapping):
    """Mapping id -> model graph over index columns, built lazily.

    Parameters
    ----------
    columns : GraphColumns
        Every entry, as checked when the index was built.
    build : callable(dict) -> ModelGraph
        Builds one entry from its plain dict (:func:`volcap.mgdb.index.graph_dict`).
    """

    def __init__(self, columns: GraphColumns, build: Callable[[dict], object]):
        self.columns = columns
        self._build = build
        self._row = {gid: r for r, gid in enumerate(columns.ids)}
        self._made: dict = {}
        self._extra: dict = {}      # set after loading: new ids, or ids replaced in place
        self._deleted: set = set()

    def unchanged(self) -> bool:
        """True while the table holds exactly the entries of :attr:`columns`."""
        return not self._extra and not self._deleted

    def node_ids(self, row: int) -> list:
        """The node ids of :attr:`columns` row ``row``, in file order."""
        return node_ids(self.columns, row)

    def kind(self, gid) -> str:
        """``str(self[gid].provenance.get("kind", "?"))`` from the columns (KeyError if absent)."""
        if gid in self._extra or gid in self._made:
            return str(self[gid].provenance.get("kind", "?"))
        if gid not in self:
            raise KeyError(gid)
        return self.columns.kinds[self._row[gid]]

    def provenance(self, gid) -> dict:
        """``self[gid].provenance`` without building the graph (KeyError if absent)."""
        if gid in self._extra or gid in self._made:
            return self[gid].provenance
        if gid not in self:
            raise KeyError(gid)
        a, r = self.columns.arrays, self._row[gid]
        return json.loads(a["prov"][a["prov_start"][r]:a["prov_start"][r + 1]].tobytes())

    def __getitem__(self, gid):
        if gid in self._extra:
            return self._extra[gid]
        if gid in self._deleted:
            raise KeyError(gid)
        try:
            return self._made[gid]
        except KeyError:
            pass
        try:
            row = self._row[gid]
        except (KeyError, TypeError):
            raise KeyError(gid) from None
        m = self._made[gid] = self._build(graph_dict(self.columns, row))
        return m

    def __contains__(self, gid) -> bool:
        try:
            return gid in self._extra or (gid in self._row and gid not in self._deleted)
        except TypeError:  # unhashable key, as a dict would say
            return False

    def __iter__(self) -> Iterator:
        for gid in self.columns.ids:
            if gid not in self._deleted:
                yield gid
        for gid in self._extra:
            if gid not in self._row:
                yield gid

    def __len__(self) -> int:
        return len(self._row) - len(self._deleted) + sum(g not in self._row for g in self._extra)

    def __setitem__(self, gid, model) -> None:
        self._deleted.discard(gid)
        if gid in self._row:
            self._made.pop(gid, None)
        self._extra[gid] = model

    def __delitem__(self, gid) -> None:
        if gid not in self:
            raise KeyError(gid)
        self._extra.pop(gid, None)
        if gid in self._row:
            self._deleted.add(gid)
            self._made.pop(gid, None)

    def __repr__(self) -> str:
        return f"GraphTable({len(self)} graphs)"
