"""volcap.parallel and the parallel frame loop of volcap estimate (--jobs, --executor dask://).

The ground truth is the one-process run: the same RESULT.json frame for frame (only
``timings_ms`` differs: it is wall time measured in whichever process ran the frame),
the same exit code, frames in frame order.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest

from volcap import parallel
from volcap.cli import main as volcap
from volcap.errors import VolcapError
from volcap.estimate import estimate_capture
from volcap.hull.cameras import studio8
from volcap.io.capture import open_capture
from volcap.mgdb.database import load_database
from volcap.parallel import ExecutorError, imap, parse_executor, run_in_order, worker_cached
from volcap.pipeline import PipelineConfig


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    from mgdb_tools.cli import main as mgdb
    from synth.frames import iter_library_frames, write_capture

    root = tmp_path_factory.mktemp("par")
    assert mgdb(["generate", str(root / "db"), "--poses", "t_pose,a_pose,rest", "--quiet"]) == 0
    items = list(iter_library_frames(["t_pose", "a_pose", "rest", "walk_l"]))
    # frame 4: the t-pose 3 m from the centre, outside every view: a failed frame
    items.append(items[0]._replace(frame_index=4, root_translation=np.array([0.0, 3.0, 0.0])))
    write_capture(root / "cap", items, rig=studio8(), progress=False)
    return root


def _strip(doc: dict) -> dict:
    """RESULT.json without the wall-clock timings (the only field that differs)."""
    return {**doc, "frames": [{k: v for k, v in f.items() if k != "timings_ms"}
                              for f in doc["frames"]]}


def _run_cli(setup, out, *extra) -> int:
    return volcap(["estimate", str(setup / "cap"), "--mgdb", str(setup / "db"), "--out", str(out),
                   "--quiet", *extra])


@pytest.mark.slow  # two CLI runs, two spawned workers that each load the database
def test_jobs_2_writes_the_result_of_jobs_1(setup, tmp_path, capsys):
    rc1 = _run_cli(setup, tmp_path / "one.json", "--jobs", "1")
    rc2 = _run_cli(setup, tmp_path / "two.json", "--jobs", "2")
    err = capsys.readouterr().err
    one = json.loads((tmp_path / "one.json").read_text())
    two = json.loads((tmp_path / "two.json").read_text())
    # frame 4 fails in both: exit 1, the counts printed the same way
    assert rc1 == rc2 == 1
    assert err.count("4 estimated, 1 failed") == 2
    assert [f["frame"] for f in two["frames"]] == [0, 1, 2, 3, 4]
    assert _strip(one) == _strip(two)
    assert "error" in two["frames"][4] and "model" in two["frames"][3]
    assert all("decode" in f["timings_ms"] for f in two["frames"][:4])


def test_jobs_progress_counts_and_figures_from_workers(setup):
    cap, db = open_capture(setup / "cap"), load_database(setup / "db")
    seen, shown = [], []
    res = estimate_capture(cap, db, PipelineConfig(), frames=[0, 1, 4], jobs=2,
                           progress=lambda d, t, f: seen.append((d, t, f)),
                           on_frame=shown.append)
    assert [f.frame for f in res.frames] == [0, 1, 4] and res.n_failed == 1
    # one call per frame, counts rising to the total; one failure counted
    assert [d for d, _, _ in seen] == [1, 2, 3] and seen[-1] == (3, 3, 1)
    # on_frame gets the estimated frames with the volume sent back; the result drops it
    assert sorted(f.frame for f in shown) == [0, 1]
    assert all(f.skeleton is not None and f.skeleton.volume.n_voxels > 0 for f in shown)
    assert all(f.skeleton is None for f in res.frames)
    serial = estimate_capture(cap, db, PipelineConfig(), frames=[0, 1, 4])
    assert _strip(res.to_json_dict()) == _strip(serial.to_json_dict())


@pytest.mark.slow  # body mode: calibration, then a body fit per frame
def test_body_mode_untracked_in_parallel_and_tracked_in_order(setup):
    cap, db = open_capture(setup / "cap"), load_database(setup / "db")
    cfg = PipelineConfig(joint_mode="body")
    for track in (False, True):
        serial = estimate_capture(cap, db, cfg, frames=[0, 1, 2], track=track)
        two = estimate_capture(cap, db, cfg, frames=[0, 1, 2], track=track, jobs=2)
        assert two.tracked == serial.tracked == track
        assert _strip(two.to_json_dict()) == _strip(serial.to_json_dict())


def test_dask_local_cluster_gives_the_local_result(setup):
    distributed = pytest.importorskip("distributed")
    cap, db = open_capture(setup / "cap"), load_database(setup / "db")
    local = estimate_capture(cap, db, PipelineConfig(), frames=[0, 2, 3])
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  dashboard_address=None) as cluster:
        address = cluster.scheduler_address
        remote = estimate_capture(cap, db, PipelineConfig(), frames=[0, 2, 3],
                                  executor="dask://" + address.removeprefix("tcp://"))
    assert _strip(remote.to_json_dict()) == _strip(local.to_json_dict())


def test_unreachable_scheduler_exits_2_naming_it(setup, tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(parallel, "CONNECT_TIMEOUT_S", 0.5)
    rc = _run_cli(setup, tmp_path / "r.json", "--executor", "dask://127.0.0.1:1")
    err = capsys.readouterr().err
    assert rc == 2 and "127.0.0.1:1" in err and "dask scheduler" in err
    assert not (tmp_path / "r.json").exists()


def test_bad_executor_and_jobs_exit_2(setup, tmp_path, capsys):
    assert _run_cli(setup, tmp_path / "r.json", "--executor", "ray://x:1") == 2
    assert "dask://HOST:PORT" in capsys.readouterr().err
    assert _run_cli(setup, tmp_path / "r.json", "--jobs", "-1") == 2
    assert "--jobs -1" in capsys.readouterr().err


def test_parse_executor():
    assert parse_executor("dask://node1:8786") == "tcp://node1:8786"
    assert parse_executor("dask://tls://node1:8786") == "tls://node1:8786"
    for bad in ("node1:8786", "dask://", "tcp://node1:8786"):
        with pytest.raises(ExecutorError, match="dask://HOST:PORT"):
            parse_executor(bad)


def test_parallel_needs_paths(setup):
    class InMemory:
        rig = studio8()
        frames = [0, 1]

        def masks(self, frame, source="auto"):
            return open_capture(setup / "cap").masks(frame)

    with pytest.raises(VolcapError, match="on disk"):
        estimate_capture(InMemory(), load_database(setup / "db"), jobs=2)


def _square(x: int) -> int:
    return x * x


def test_imap_yields_every_index_once_and_run_in_order_sorts():
    items = [3, 1, 4, 1, 5, 9, 2, 6]
    for jobs in (1, 2):
        pairs = list(imap(_square, items, jobs=jobs))
        assert sorted(i for i, _ in pairs) == list(range(len(items)))
        assert dict(pairs) == {i: x * x for i, x in enumerate(items)}
    assert run_in_order(iter([(2, "c"), (0, "a"), (1, "b")]), 3) == ["a", "b", "c"]


def test_a_dying_worker_is_an_error_not_a_hang(tmp_path):
    # a script without a __main__ guard: each spawned child re-runs it and dies
    script = tmp_path / "noguard.py"
    script.write_text("from volcap.parallel import imap\n"
                      "print(sorted(imap(abs, [-1, -2, -3], jobs=2)))\n")
    env = {**os.environ, "PYTHONPATH": str(Path(parallel.__file__).resolve().parents[1])}
    run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                         timeout=300, env=env)
    assert run.returncode != 0
    assert "ExecutorError" in run.stderr and "__main__" in run.stderr


def test_worker_cached_builds_once_per_key_and_thread():
    built = []

    def build(tag):
        built.append(tag)
        return object()

    a = worker_cached(("k", 1), lambda: build(1))
    assert worker_cached(("k", 1), lambda: build(1)) is a and built == [1]
    b = worker_cached(("k", 2), lambda: build(2))
    assert b is not a and built == [1, 2]
    other = []
    t = threading.Thread(target=lambda: other.append(worker_cached(("k", 2), lambda: build(3))))
    t.start()
    t.join()
    assert other[0] is not b and built == [1, 2, 3]
