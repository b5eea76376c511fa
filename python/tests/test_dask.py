"""The Dask driver on a LocalCluster of two workers: the same results file as
`brepscope batch`, failures included."""

import json
import os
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


def test_dask_local_cluster_writes_the_batch_file(exe, tmp_path):
    env = dict(os.environ, BREPSCOPE_BATCH_FAULT="crash:cube.step;hang:torus_occt")
    common = ["--timeout", "3", "--element-size", "2"]
    batch = subprocess.run([exe, "batch", str(FIXTURES), "-o", str(tmp_path / "batch.jsonl"),
                            "--jobs", "2", *common], env=env, capture_output=True, text=True)
    assert batch.returncode == 1, batch.stderr  # the crash and the timeout
    dask = subprocess.run([sys.executable, "-m", "brepscope.dask", str(FIXTURES),
                           "-o", str(tmp_path / "dask.jsonl"), "--workers", "2", *common],
                          env=env, capture_output=True, text=True, timeout=240)
    assert dask.returncode == 1, dask.stderr
    ours, theirs = records(tmp_path / "dask.jsonl"), records(tmp_path / "batch.jsonl")
    assert len(ours) == 35
    assert ours == theirs
    status = {os.path.basename(r["path"]): r["status"] for r in ours}
    assert status["cube.step"] == "crashed"
    assert status["torus_occt_loop.step"] == "timeout"
    assert "crashed 1" in dask.stdout and "timeout 1" in dask.stdout
    assert (tmp_path / "dask.svg").read_text().startswith("<svg")
