"""The Dask driver, on a LocalCluster of two workers and through a scheduler's address: the
same results file as `brepscope batch`, a worker's crash and a hung worker's timeout
included."""

import json
import os
import shutil
import subprocess
import sys

from conftest import FIXTURES

TIMINGS = ("seconds", "cpu_seconds", "peak_memory_mb")


def records(path):
    out = []
    with open(path) as f:
        for line in f:
            r = json.loads(line)
            for k in TIMINGS:
                r.pop(k)
            out.append(r)
    return out


def fixture_library(tmp_path):
    """The fixtures, copied: one of them is made to crash and one to hang through the
    worker's test-only fault hook (BREPSCOPE_BATCH_FAULT), so that the timeout does not
    depend on how fast any real file is measured."""
    lib = tmp_path / "lib"
    lib.mkdir()
    for f in FIXTURES.glob("*.step"):
        shutil.copy(f, lib / f.name)
    return lib


def test_dask_local_cluster_writes_the_batch_file(exe, tmp_path):
    lib = fixture_library(tmp_path)
    env = dict(os.environ, BREPSCOPE_BATCH_FAULT="crash:cube.step;hang:torus.step")
    common = ["--timeout", "3", "--element-size", "2"]
    batch = subprocess.run([exe, "batch", str(lib), "-o", str(tmp_path / "batch.jsonl"),
                            "--jobs", "2", *common], env=env, capture_output=True, text=True)
    assert batch.returncode == 1, batch.stderr  # the crash and the timeout
    dask = subprocess.run([sys.executable, "-m", "brepscope.dask", str(lib),
                           "-o", str(tmp_path / "dask.jsonl"), "--workers", "2", *common],
                          env=env, capture_output=True, text=True, timeout=240)
    assert dask.returncode == 1, dask.stderr
    ours, theirs = records(tmp_path / "dask.jsonl"), records(tmp_path / "batch.jsonl")
    assert len(ours) == 35
    assert ours == theirs
    status = {os.path.basename(r["path"]): r["status"] for r in ours}
    assert status["cube.step"] == "crashed"
    assert status["torus.step"] == "timeout"
    assert sum(s == "ok" for s in status.values()) == 33
    assert "crashed 1" in dask.stdout and "timeout 1" in dask.stdout
    assert (tmp_path / "dask.svg").read_text().startswith("<svg")


def test_dask_with_a_scheduler_address(exe, tmp_path):
    # A scheduler and workers started apart from the driver, as on a cluster.
    from distributed import LocalCluster

    files = [str(FIXTURES / n) for n in ("flange_7.step", "cube.step", "l_bracket.step")]
    batch = subprocess.run([exe, "batch", *files, "-o", str(tmp_path / "batch.jsonl")],
                           capture_output=True, text=True)
    assert batch.returncode == 0, batch.stderr
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:
        dask = subprocess.run([sys.executable, "-m", "brepscope.dask", *files,
                               "-o", str(tmp_path / "dask.jsonl"),
                               "--scheduler", cluster.scheduler_address],
                              capture_output=True, text=True, timeout=120)
    assert dask.returncode == 0, dask.stderr
    assert records(tmp_path / "dask.jsonl") == records(tmp_path / "batch.jsonl")
    assert len(records(tmp_path / "dask.jsonl")) == 3
