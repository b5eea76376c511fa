"""Run a batch on a Dask cluster: the same files, worker command and records as
`brepscope batch`, mapped over a `distributed.Client` instead of local processes.

    python3 -m brepscope.dask DIR|@LIST|FILE... -o RESULTS.jsonl [--scheduler ADDRESS]
        [--workers N] [--shard I/N] [--timeout S] [--max-memory MB]
        [--element-size S|auto] [--axis ox,oy,oz,dx,dy,dz|auto]

With no --scheduler a LocalCluster of N single-threaded worker processes is started here.
Each file still runs in its own `brepscope batch-worker` process on the Dask worker that
takes it, so a crash, a hang (killed at the timeout) or a memory blow-up (the limit is the
process's address space) is that file's record and never loses a Dask worker. The program
is $BREPSCOPE_EXE, else the one this package was built with, else `brepscope` on PATH; on
a cluster it must exist at that path on every worker machine, and the files at the paths
given (a shared file system).
"""

import argparse
import os
import shutil
import signal
import subprocess
import sys
import time

from . import _brepscope


def worker_program():
    exe = os.environ.get("BREPSCOPE_EXE")
    if exe:
        return exe
    try:
        from ._paths import BREPSCOPE_EXE
        if os.path.exists(BREPSCOPE_EXE):
            return BREPSCOPE_EXE
    except ImportError:
        pass
    found = shutil.which("brepscope")
    if not found:
        raise RuntimeError("no brepscope program: set BREPSCOPE_EXE")
    return found


def analyse_file(path, exe, element_size, axis, timeout_seconds, max_memory_mb):
    """One file's record (a JSON line), as `brepscope batch` writes it."""
    # The worker sets its own memory limit; its own process group lets a timeout kill all
    # it started (and needs no preexec_fn, so the large Dask worker is not forked).
    argv = _brepscope.worker_argv(exe, path, element_size, axis, max_memory_mb)
    start = time.monotonic()
    try:
        proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                process_group=0)
    except OSError as e:
        return _brepscope.outcome_record(path, False, False, -1, 0, "", str(e), 0.0, 0.0, 0.0,
                                         timeout_seconds, max_memory_mb)
    timed_out = False
    try:
        out, err = proc.communicate(timeout=timeout_seconds or None)
    except subprocess.TimeoutExpired:
        timed_out = True
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        out, err = proc.communicate()
    # The process is reaped here, for its resource use (Popen's own wait would not say).
    try:
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
    except ChildProcessError:  # already reaped by communicate()
        status, usage = None, None
    seconds = time.monotonic() - start
    code, sig = -1, 0
    if status is not None:
        if os.WIFEXITED(status):
            code = os.WEXITSTATUS(status)
        if os.WIFSIGNALED(status):
            sig = os.WTERMSIG(status)
    elif proc.returncode is not None:
        code, sig = (proc.returncode, 0) if proc.returncode >= 0 else (-1, -proc.returncode)
    cpu = usage.ru_utime + usage.ru_stime if usage else 0.0
    peak = usage.ru_maxrss / 1024.0 if usage else 0.0
    return _brepscope.outcome_record(path, True, timed_out, code, sig,
                                     out.decode("utf-8", "replace"),
                                     err.decode("utf-8", "replace"), seconds, cpu, peak,
                                     timeout_seconds, max_memory_mb)


def run(files, output, client, element_size=None, axis=None, timeout_seconds=300.0,
        max_memory_mb=0, progress=sys.stderr):
    """Maps the files over the client; writes the records sorted by path; returns them."""
    from distributed import as_completed

    exe = worker_program()
    futures = client.map(analyse_file, files, exe=exe, element_size=element_size, axis=axis,
                         timeout_seconds=timeout_seconds, max_memory_mb=max_memory_mb,
                         pure=False)
    path_of = {f.key: path for f, path in zip(futures, files)}
    records = {}
    start = time.monotonic()
    with open(output, "w") as log:
        for done, future in enumerate(as_completed(futures), 1):
            line = future.result()
            log.write(line + "\n")
            log.flush()
            records[path_of[future.key]] = line
            if progress and (done == len(files) or done % 100 == 0):
                rate = done / max(time.monotonic() - start, 1e-9)
                print(f"brepscope.dask: {done}/{len(files)} files, {rate:.1f} files/s",
                      file=progress, flush=True)
    lines = [records[p] for p in sorted(records)]
    tmp = output + ".sorting"
    with open(tmp, "w") as f:
        for line in lines:
            f.write(line + "\n")
    os.replace(tmp, output)
    return lines, time.monotonic() - start


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m brepscope.dask", description=__doc__.split("\n")[0])
    p.add_argument("inputs", nargs="+", help="directories, @LIST files or STEP files")
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                   help="LocalCluster worker processes (default: one per core)")
    p.add_argument("--shard", default="1/1")
    p.add_argument("--timeout", type=float, default=300.0)
    p.add_argument("--max-memory", type=int, default=0)
    p.add_argument("--element-size", default=None)
    p.add_argument("--axis", default=None)
    p.add_argument("--histogram", default=None)
    a = p.parse_args(argv)
    try:
        shard, shards = (int(x) for x in a.shard.split("/"))
        files = _brepscope.batch_files(a.inputs, shard, shards)
    except ValueError as e:
        print(f"brepscope.dask: {e}", file=sys.stderr)
        return 2
    element_size = None if a.element_size in (None, "auto") else a.element_size
    from distributed import Client, LocalCluster

    if a.scheduler:
        client = Client(a.scheduler)
        cluster = None
    else:
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        lines, wall = run(files, a.output, client, element_size, a.axis, a.timeout, a.max_memory)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    print(_brepscope.batch_summary(lines, wall), end="")
    svg = a.histogram or os.path.splitext(a.output)[0] + ".svg"
    with open(svg, "w") as f:
        f.write(_brepscope.histogram_svg(lines, "log10 C over " + os.path.basename(a.output)))
    print(f"  histogram of log10 C: {svg}\n  results: {a.output}")
    return _brepscope.batch_exit_code(lines)


if __name__ == "__main__":
    sys.exit(main())
