"""The Dask path's overhead per case of a sweep: ``tugsim sweep FILE --jobs 2`` against
``tugsim.sweep(FILE, client=...)`` on a LocalCluster of two single-threaded worker processes
(loopback, no dashboard), the same two cores either way. They are timed in PAIRS pairs, one right
after the other (which goes first alternates), every run into a fresh folder (no resume); the
overhead is the median over the pairs of the Dask run's extra wall time, so that a load that
comes and goes on the machine cancels within a pair. The cluster's start-up is timed apart: it is
paid once per cluster, not per sweep.

    target/py-venv/bin/python py/benchmarks/dask_sweep_overhead.py [SWEEP_FILE] [PAIRS]

from the repository root (default assets/sweeps/failure_manoeuvre.toml, 6 pairs).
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
PAIRS = int(sys.argv[2]) if len(sys.argv) > 2 else 6
TUGSIM = Path("target/release/tugsim")


def main() -> None:
    scratch = Path(tempfile.mkdtemp(prefix="dask_overhead_"))
    start = time.perf_counter()
    cluster = distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, host="127.0.0.1", dashboard_address=None)
    client = distributed.Client(cluster)
    startup = time.perf_counter() - start
    client.run(lambda: __import__("tugsim"))  # the workers' first import, paid once per worker

    def cli(r: int) -> float:
        t = time.perf_counter()
        subprocess.run([str(TUGSIM), "sweep", FILE, "--jobs", "2", "--out", str(scratch / f"cli{r}")], check=False, capture_output=True)
        return time.perf_counter() - t

    def dask(r: int) -> float:
        t = time.perf_counter()
        tables[r] = tugsim.sweep(FILE, client=client, out=scratch / f"dask{r}")
        return time.perf_counter() - t

    pairs, tables = [], {}
    try:
        for r in range(PAIRS):
            if r % 2 == 0:
                c = cli(r)
                d = dask(r)
            else:
                d = dask(r)
                c = cli(r)
            pd.testing.assert_frame_equal(tables[r], pd.read_csv(scratch / f"cli{r}" / "sweep.csv"), check_exact=True)
            pairs.append((c, d))
    finally:
        client.close()
        cluster.close()
    n = len(pd.read_csv(scratch / "cli0" / "sweep.csv"))
    extra = [d - c for c, d in pairs]
    ratio = [d / c - 1 for c, d in pairs]
    cli_med = statistics.median(c for c, _ in pairs)
    print(f"{FILE}: {n} cases, {PAIRS} pairs of runs (the Dask table equal to the CLI's every time)")
    for c, d in pairs:
        print(f"  tugsim sweep --jobs 2 {c:6.2f} s   Dask {d:6.2f} s   {100 * (d / c - 1):+5.1f} %")
    print(f"median CLI time {cli_med:.2f} s ({cli_med / n:.3f} s per case)")
    print(
        f"Dask overhead per case: median {statistics.median(extra) / n * 1000:+.0f} ms, "
        f"{100 * statistics.median(ratio):+.1f} % of the CLI's time per case (pairs from {100 * min(ratio):+.1f} to {100 * max(ratio):+.1f} %)"
    )
    print(f"cluster start-up (once): {startup:.2f} s")


if __name__ == "__main__":
    main()
