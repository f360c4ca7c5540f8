"""Sweeps (``tugsim sweep``): every case of a sweep file run here in threads, or one Dask task per
case on a Dask distributed cluster; either way the table is ``sweep.csv`` of the command line."""

from __future__ import annotations

import os
from typing import Any

from . import _tugsim
from ._tables import read_csv_text


def _run_case(path: str, index: int, out: str | None) -> str:
    """One case, run where the task runs (a Dask worker): its row as JSON."""
    return _tugsim.sweep_run_case(path, index, out)


def sweep(
    file: str | os.PathLike[str],
    client: Any = None,
    jobs: int | None = None,
    *,
    out: str | os.PathLike[str] | None = None,
    progress: bool = False,
):
    """Runs every case of a sweep file and returns its table: ``tugsim sweep FILE``.

    The table has the columns and values of the command line's ``sweep.csv`` (``case``, the
    parameters, the collected summary keys, ``error``), one row per case in case order; it is
    also written to ``OUT/sweep.csv``, and each case's outputs to ``OUT/cases/NNNN/`` (``OUT`` is
    ``out``, default ``runs/sweeps/NAME``).

    Args:
        file: the sweep file (TOML).
        client: a ``distributed.Client``: each case becomes one task (``client.map``), run
            where the cluster puts it, and the rows are gathered here. Without one the cases run
            in this process, ``jobs`` at a time, resuming a sweep whose folder already holds
            finished cases (as the command line does); the GIL is released meanwhile.
        jobs: cases at a time without a client (default: the CPU count).
        out: the output folder (on the workers, for their case folders: a relative path is taken
            from each worker's working directory, as ``file`` is).
        progress: a progress bar on stderr (without a client).

    Raises:
        ScenarioError: the sweep file (or its base file) cannot be read; the message lists every
            problem as ``file:line:column: field: ...``.
    """
    path = os.fspath(file)
    out_dir = None if out is None else os.fspath(out)
    if client is None:
        text = _tugsim.sweep_run_local(path, int(jobs or os.cpu_count() or 1), out_dir, bool(progress))
    else:
        _, n, _, _ = _tugsim.sweep_info(path, out_dir)
        futures = client.map(_run_case, [path] * n, list(range(n)), [out_dir] * n, pure=False)
        rows = client.gather(futures)
        text = _tugsim.sweep_table(path, rows, out_dir, True)
    return read_csv_text(text)
