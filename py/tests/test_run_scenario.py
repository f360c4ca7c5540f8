"""`tugsim.run_scenario` against `tugsim run --headless`: the same summary, time series and
events, to the last digit; bad scenarios raise with the command line's message."""

from __future__ import annotations

import json
import threading
import time

import numpy as np
import pandas as pd
import pytest
import tugsim
from conftest import ASSETS, ROUND_TRIP


def same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    """Equal float64 arrays bit for bit (every NaN equal to every NaN)."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    if a.shape != b.shape:
        return False
    nan_a, nan_b = np.isnan(a), np.isnan(b)
    return bool(np.array_equal(nan_a, nan_b) and np.array_equal(a[~nan_a].view(np.uint64), b[~nan_b].view(np.uint64)))


@pytest.mark.parametrize(
    "scenario",
    ["escort_propulsion_failure_10kn.toml", "kvlcc2_roll_decay.toml"],
)
def test_run_equals_the_cli_run(scenario, cli, tmp_path):
    path = ASSETS / "scenarios" / scenario
    out = tmp_path / "cli"
    cli("run", path, "--headless", "--out", out)
    run = tugsim.run_scenario(path)

    assert run.summary == json.loads((out / "summary.json").read_text())
    if scenario.startswith("escort_propulsion_failure"):
        assert run.summary["time_to_1kn_s"] > 0

    expected = pd.read_csv(out / "timeseries.csv", **ROUND_TRIP, dtype=np.float64)
    assert isinstance(run.timeseries, pd.DataFrame)
    assert list(run.timeseries.columns) == list(expected.columns) == run.columns
    assert len(run.timeseries) == len(expected)
    for c in expected.columns:
        assert run.timeseries[c].dtype == np.float64
        assert same_bits(run.timeseries[c].to_numpy(), expected[c].to_numpy()), c

    log = (out / "events.log").read_text().splitlines()
    assert [f"{t:10.2f} s  {m}" for t, m in run.events] == log

    # The folder written from memory is the CLI's, byte for byte.
    mine = run.to_folder(tmp_path / "py")
    for f in ("timeseries.csv", "summary.json", "events.log"):
        assert (mine / f).read_bytes() == (out / f).read_bytes(), f


def test_duration_override_runs_the_given_time():
    run = tugsim.run_scenario(ASSETS / "scenarios" / "kvlcc2_roll_decay.toml", duration_s=20.0)
    assert run.summary["simulated_s"] == 20.0
    assert run.timeseries["t_s"].iloc[-1] == 20.0
    with pytest.raises(tugsim.ScenarioError, match="duration_s = -1"):
        tugsim.run_scenario(ASSETS / "scenarios" / "kvlcc2_roll_decay.toml", duration_s=-1.0)


BAD = """[scenario]
name = "bad"
duration_s = "ten"
dt_s = 0.02

[[vessel]]
name = "tanker"
file = "{vessel}"
"""


def test_a_bad_scenario_raises_with_the_cli_message(cli, tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(BAD.format(vessel=ASSETS / "vessels" / "kvlcc2.toml"))
    p = cli("run", path, "--headless", "--out", tmp_path / "out", check=False)
    assert p.returncode != 0
    cli_message = p.stderr.strip().removeprefix("error: ")

    with pytest.raises(tugsim.ScenarioError) as err:
        tugsim.run_scenario(path)
    assert isinstance(err.value, ValueError) and isinstance(err.value, tugsim.TugsimError)
    assert str(err.value) == cli_message
    assert str(err.value).startswith(f"{path}:3:14: scenario.duration_s: expected a number in seconds")


def test_a_missing_vessel_file_is_located(cli, tmp_path):
    path = tmp_path / "missing.toml"
    path.write_text(BAD.format(vessel="no_such_vessel.toml").replace('"ten"', "60.0"))
    cli_message = cli("run", path, "--headless", "--out", tmp_path / "out", check=False).stderr.strip().removeprefix("error: ")
    with pytest.raises(tugsim.ScenarioError) as err:
        tugsim.run_scenario(path)
    assert str(err.value) == cli_message
    assert f"{path}:8:" in str(err.value)


def test_the_gil_is_released_while_the_simulation_runs():
    counts = {"n": 0}
    stop = threading.Event()

    def count():
        while not stop.is_set():
            counts["n"] += 1

    t = threading.Thread(target=count)
    t.start()
    try:
        time.sleep(0.05)
        before = counts["n"]
        start = time.perf_counter()
        tugsim.run_scenario(ASSETS / "scenarios" / "escort_propulsion_failure_10kn.toml", duration_s=150.0)
        elapsed = time.perf_counter() - start
        during = counts["n"] - before
    finally:
        stop.set()
        t.join()
    # A thread that held the GIL for the whole run would leave the counter where it was.
    assert elapsed > 0.05
    assert during > 10_000, (during, elapsed)
