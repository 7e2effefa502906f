"""scripts/coldstart.py: the scaled database and the generated Cold start section."""

from __future__ import annotations

import shutil

from volcap.mgdb.database import load_database, validate_database


def test_scaled_copy_holds_every_graph_n_plus_one_times_under_new_ids(tmp_path, repo_root,
                                                                       load_script):
    coldstart = load_script("coldstart")
    src = tmp_path / "db"
    (src / "graphs").mkdir(parents=True)
    shutil.copy2(repo_root / "mgdb" / "mgdb.yaml", src / "mgdb.yaml")
    for f in sorted((repo_root / "mgdb" / "graphs").glob("*.yaml"))[:4]:
        shutil.copy2(f, src / "graphs" / f.name)
    big = coldstart.scaled_copy(src, tmp_path / "big", 2)
    ids = sorted(load_database(big).graphs)
    base = sorted(load_database(src).graphs)
    assert ids == sorted(base + [f"c{k}-{i}" for k in (1, 2) for i in base])
    assert validate_database(big) == []


def test_section_is_replaced_and_the_notes_after_it_kept(load_script):
    cs = load_script("coldstart")
    old = (f"# Performance\n\nintro\n\n{cs.HEADING}\n\nold table\n\n{cs.END}\n\n"
           "**Notes** kept.\n")
    new = f"{cs.HEADING}\n\nnew table\n\n{cs.END}\n"
    text = cs.replace_section(old, new)
    assert text == f"# Performance\n\nintro\n\n{new}\n**Notes** kept.\n"
    assert "old table" not in text
    assert cs.replace_section("", new) == new
    assert cs.replace_section("# P\n", new) == f"# P\n\n{new}"
