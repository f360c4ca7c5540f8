"""The Dask path's overhead per case of a sweep: ``tugsim sweep FILE --jobs 2`` against
``tugsim.sweep(FILE, client=...)`` on a LocalCluster of two single-threaded worker processes
(loopback, no dashboard), the same two cores either way; each timed REPEATS times, alternating,
every run into a fresh folder (no resume). The cluster's start-up is timed apart: it is paid
once per cluster, not per sweep.

    target/py-venv/bin/python py/benchmarks/dask_sweep_overhead.py [SWEEP_FILE] [REPEATS]

from the repository root (default assets/sweeps/failure_manoeuvre.toml, 3 repeats).
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import distributed
import pandas as pd

import tugsim

FILE = sys.argv[1] if len(sys.argv) > 1 else "assets/sweeps/failure_manoeuvre.toml"
REPEATS = int(sys.argv[2]) if len(sys.argv) > 2 else 3
TUGSIM = Path("target/release/tugsim")


def main() -> None:
    scratch = Path(tempfile.mkdtemp(prefix="dask_overhead_"))
    start = time.perf_counter()
    cluster = distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, host="127.0.0.1", dashboard_address=None)
    client = distributed.Client(cluster)
    startup = time.perf_counter() - start
    cli_s, dask_s = [], []
    try:
        for r in range(REPEATS):
            out = scratch / f"cli{r}"
            t = time.perf_counter()
            subprocess.run([str(TUGSIM), "sweep", FILE, "--jobs", "2", "--out", str(out)], check=False, capture_output=True)
            cli_s.append(time.perf_counter() - t)
            t = time.perf_counter()
            table = tugsim.sweep(FILE, client=client, out=scratch / f"dask{r}")
            dask_s.append(time.perf_counter() - t)
            pd.testing.assert_frame_equal(table, pd.read_csv(out / "sweep.csv"), check_exact=True)
    finally:
        client.close()
        cluster.close()
    n = len(table)
    cli, dask = statistics.median(cli_s), statistics.median(dask_s)
    print(f"{FILE}: {n} cases, {REPEATS} runs each (tables equal to the CLI's every time)")
    print(f"tugsim sweep --jobs 2:        {cli:7.2f} s  ({cli / n:.3f} s per case)   runs: {', '.join(f'{x:.2f}' for x in cli_s)}")
    print(f"Dask, 2 workers x 1 thread:   {dask:7.2f} s  ({dask / n:.3f} s per case)   runs: {', '.join(f'{x:.2f}' for x in dask_s)}")
    print(f"overhead per case: {(dask - cli) / n * 1000:+.0f} ms, {100 * (dask - cli) / cli:+.1f} % of the CLI's time per case")
    print(f"cluster start-up (once): {startup:.2f} s")


if __name__ == "__main__":
    main()
