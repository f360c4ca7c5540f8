"""Shared fixtures: the repository root and the `tugsim` command line the package is checked
against (``target/release/tugsim``, built by ``cargo test --workspace --release``, under
``CARGO_TARGET_DIR`` when that is set; ``TUGSIM_BIN`` names another)."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pandas as pd
import pytest

# `pandas.read_csv` options that read floats to the last digit (pandas 3 does so by default).
ROUND_TRIP = {} if int(pd.__version__.split(".")[0]) >= 3 else {"float_precision": "round_trip"}

REPO = Path(__file__).resolve().parents[2]
ASSETS = REPO / "assets"


@pytest.fixture(scope="session")
def tugsim_bin() -> Path:
    target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    path = Path(os.environ.get("TUGSIM_BIN", (REPO / target) / "release" / "tugsim"))
    if not path.is_file():
        pytest.fail(f"{path} not found: build it first (cargo build --release -p tugsim)")
    return path


@pytest.fixture
def cli(tugsim_bin):
    """Runs ``tugsim ARGS...`` in the repository root; returns the completed process."""

    def run(*args, check=True) -> subprocess.CompletedProcess:
        p = subprocess.run([str(tugsim_bin), *map(str, args)], cwd=REPO, capture_output=True, text=True, check=False)
        if check and p.returncode != 0:
            raise AssertionError(f"tugsim {' '.join(map(str, args))} failed ({p.returncode}):\n{p.stderr}")
        return p

    return run


@pytest.fixture(autouse=True)
def in_repo(monkeypatch):
    """Relative paths (and the default assets) resolve from the repository root, as for the CLI."""
    monkeypatch.chdir(REPO)
