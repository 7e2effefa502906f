"""What a valid MGDB file holds: format v1 checks (paper section 2.3.2).

Every check returns a list of :class:`Problem` (``file: key: problem``) instead of
raising, so a database is validated whole and every problem is reported at once;
:mod:`volcap.mgdb.database` loads and writes databases with these checks. See
docs/mgdb-format.md.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass

from volcap.labels import LABELS

__all__ = ["SCHEMA_VERSION", "NORM_TOL", "Problem", "MGDBError", "check_header_dict",
           "check_graph_dict"]

SCHEMA_VERSION = 1
#: Tolerance on the sums of the normalised attributes.
NORM_TOL = 1e-3
#: What a graph id may look like (it is also the file name ``graphs/<id>.yaml``).
ID_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.+-]*$")
_KINDS = {"synthetic", "captured"}


@dataclass(frozen=True)
class Problem:
    """One validation finding; ``str()`` gives ``file: key: problem``."""

    file: str
    key: str
    message: str

    def __str__(self) -> str:
        return f"{self.file}: {self.key}: {self.message}"


class MGDBError(ValueError):
    """A database (or entry) failed validation; the message lists every problem."""

    def __init__(self, problems):
        self.problems = list(problems)
        super().__init__("\n".join(str(p) for p in self.problems))



def _n_components(nodes, edges) -> int:
    """Connected components of a small graph (node ids hashable, edges pairs of them)."""
    root = {n: n for n in nodes}

    def find(n):
        while root[n] != n:
            root[n] = root[root[n]]
            n = root[n]
        return n

    for u, v in edges:
        root[find(u)] = find(v)
    return sum(1 for n in root if find(n) == n)


def _is_num(v) -> bool:
    if not isinstance(v, (int, float)) or isinstance(v, bool):
        return False
    try:
        return math.isfinite(v)
    except OverflowError:   # an integer beyond float range (YAML ints are unbounded)
        return False



def check_header_dict(data, file: str = "mgdb.yaml") -> list[Problem]:
    """Problems of the ``mgdb.yaml`` contents (schema, matching, label table)."""
    P = lambda key, msg: Problem(file, key, msg)  # noqa: E731
    if not isinstance(data, Mapping):
        return [P("<root>", f"expected a mapping, got {type(data).__name__}")]
    out = []
    if "schema_version" not in data:
        out.append(P("schema_version", "missing key"))
    elif data["schema_version"] != SCHEMA_VERSION:
        out.append(P("schema_version", f"unsupported version {data['schema_version']!r}"
                                        f" (this toolkit reads {SCHEMA_VERSION})"))
    for key in ("name",):
        if key not in data:
            out.append(P(key, "missing key"))
        elif not isinstance(data[key], str) or not data[key]:
            out.append(P(key, "expected a non-empty string"))
    if "description" in data and not isinstance(data["description"], (str, type(None))):
        out.append(P("description", "expected a string"))
    m = data.get("matching", {})
    if not isinstance(m, Mapping):
        out.append(P("matching", "expected a mapping {k1, k2, k3}"))
    else:
        for k in ("k1", "k2", "k3"):
            if k in m and not (_is_num(m[k]) and m[k] >= 0):
                out.append(P(f"matching.{k}", f"expected a number >= 0, got {m[k]!r}"))
    labels = data.get("labels")
    if labels is None:
        out.append(P("labels", "missing key"))
    elif not isinstance(labels, list):
        out.append(P("labels", "expected a list of {name, joints, colour}"))
    else:
        seen = set()
        for i, lab in enumerate(labels):
            key = f"labels[{i}]"
            if not isinstance(lab, Mapping) or "name" not in lab:
                out.append(P(key, "expected a mapping with a name"))
                continue
            name = lab["name"]
            if not isinstance(name, str) or name not in LABELS:
                out.append(P(f"{key}.name", f"unknown label {name!r} (not in Table 1)"))
                continue
            if name in seen:
                out.append(P(f"{key}.name", f"duplicate label {name!r}"))
            seen.add(name)
            if "joints" in lab and lab["joints"] != LABELS[name].n_joints:
                out.append(P(f"{key}.joints", f"{lab['joints']!r} disagrees with Table 1"
                                              f" ({LABELS[name].n_joints})"))
            col = lab.get("colour")
            if col is not None and not (isinstance(col, list) and len(col) == 3 and
                                        all(isinstance(c, int) and 0 <= c <= 255 for c in col)):
                out.append(P(f"{key}.colour", "expected [r, g, b] integers 0-255"))
    return out


def _check_provenance(prov, P) -> list[Problem]:
    if not isinstance(prov, Mapping):
        return [P("provenance", "expected a mapping")]
    kind = prov.get("kind")
    if not isinstance(kind, str) or kind not in _KINDS:
        return [P("provenance.kind", f"expected one of {sorted(_KINDS)}, got {kind!r}")]
    out = []
    if kind == "captured":
        for k in ("capture", "frame"):
            if k not in prov:
                out.append(P(f"provenance.{k}", "missing key"))
    elif not any(k in prov for k in ("pose", "name", "bvh")):
        out.append(P("provenance.pose", "missing key (synthetic entries name a pose or a bvh)"))
    elif "bvh" in prov and "frame" not in prov:
        out.append(P("provenance.frame", "missing key (a bvh entry names its frame)"))
    return out


def check_graph_dict(data, file: str, labels: set | None = None) -> list[Problem]:
    """Problems of one ``graphs/<id>.yaml`` contents.

    ``labels`` is the database's label table (defaults to all of Table 1).
    """
    P = lambda key, msg: Problem(file, key, msg)  # noqa: E731
    if not isinstance(data, Mapping):
        return [P("<root>", f"expected a mapping, got {type(data).__name__}")]
    allowed = set(LABELS) if labels is None else labels
    out = []
    for key in ("id", "topology", "provenance", "nodes", "edges"):
        if key not in data:
            out.append(P(key, "missing key"))
    if "id" in data and not (isinstance(data["id"], str) and ID_RE.match(data["id"])):
        out.append(P("id", f"expected an id of letters, digits, '_.+-', got {data['id']!r}"))
    if "topology" in data and not (isinstance(data["topology"], str) and data["topology"]):
        out.append(P("topology", "expected a non-empty string"))
    if "provenance" in data:
        out += _check_provenance(data["provenance"], P)
    if "cycle_rank" in data and not (isinstance(data["cycle_rank"], int)
                                     and not isinstance(data["cycle_rank"], bool)
                                     and data["cycle_rank"] >= 0):
        out.append(P("cycle_rank", "expected an integer >= 0"))
    nodes = data.get("nodes")
    ids: list = []
    if "nodes" in data:
        if not isinstance(nodes, list) or not nodes:
            out.append(P("nodes", "expected a non-empty list"))
            nodes = []
        sums = {"length": 0.0, "volume": 0.0}
        attrs_ok = True
        with_height = [isinstance(nd, Mapping) and "height" in nd for nd in nodes]
        for i, nd in enumerate(nodes):
            key = f"nodes[{i}]"
            if not isinstance(nd, Mapping):
                out.append(P(key, "expected a mapping {id, label, length, volume}"))
                attrs_ok = False
                continue
            for k in ("id", "label", "length", "volume"):
                if k not in nd:
                    out.append(P(f"{key}.{k}", "missing key"))
            if "id" in nd:
                nid = nd["id"]
                if not isinstance(nid, (int, str)) or isinstance(nid, bool):
                    out.append(P(f"{key}.id", f"expected an integer or string, got {nid!r}"))
                elif nid in ids:
                    out.append(P(f"{key}.id", f"duplicate node id {nid!r}"))
                else:
                    ids.append(nid)
            if "label" in nd and (not isinstance(nd["label"], str) or nd["label"] not in allowed):
                out.append(P(f"{key}.label", f"unknown label {nd['label']!r}"))
            for k in ("length", "volume"):
                if k not in nd:
                    attrs_ok = False
                    continue
                v = nd[k]
                if not _is_num(v):
                    out.append(P(f"{key}.{k}", f"expected a number, got {v!r}"))
                    attrs_ok = False
                elif not 0.0 <= v <= 1.0:
                    out.append(P(f"{key}.{k}", f"{v!r} not normalised (outside [0, 1])"))
                    attrs_ok = False
                else:
                    sums[k] += v
            # optional (our extension): a per-node position, not a share, so no sum
            if "height" in nd:
                h = nd["height"]
                if not _is_num(h):
                    out.append(P(f"{key}.height", f"expected a number, got {h!r}"))
                elif not 0.0 <= h <= 1.0:
                    out.append(P(f"{key}.height", f"{h!r} not normalised (outside [0, 1])"))
            elif any(with_height):
                out.append(P(f"{key}.height", "missing key (other nodes of this graph have "
                                              "a height: give it to all nodes or none)"))
        if attrs_ok and nodes:
            for k, s in sums.items():
                if abs(s - 1.0) > NORM_TOL:
                    out.append(P(f"nodes.{k}", f"not normalised: sums to {s:.6g}, expected 1"))
    edges = data.get("edges")
    if "edges" in data:
        if not isinstance(edges, list):
            out.append(P("edges", "expected a list of [id, id] pairs"))
            edges = []
        seen = set()
        ok_edges = []
        for i, e in enumerate(edges):
            key = f"edges[{i}]"
            if not (isinstance(e, list) and len(e) == 2):
                out.append(P(key, f"expected [id, id], got {e!r}"))
                continue
            bad = [x for x in e if x not in ids]
            if bad:
                out.append(P(key, f"names missing node {bad[0]!r}"))
                continue
            if e[0] == e[1]:
                out.append(P(key, f"self-loop on node {e[0]!r}"))
                continue
            pair = frozenset(e)
            if pair in seen:
                out.append(P(key, f"duplicate edge {e!r}"))
            seen.add(pair)
            ok_edges.append(e)
        if ids and len(ids) == len(nodes or []):
            n_comp = _n_components(ids, ok_edges)
            if n_comp > 1:
                out.append(P("edges", f"graph is disconnected ({n_comp} components)"))
    return out
