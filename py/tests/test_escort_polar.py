"""`tugsim.escort_polar` against `tugsim escort polar`: the same polar.csv, summary.json and
speeds.csv for the same options."""

from __future__ import annotations

import json

import pandas as pd
import pytest
import tugsim
from conftest import ROUND_TRIP

TUG = "assets/vessels/tugs/rastar_3200w.toml"


def cli_polar(cli, out, *options):
    cli("escort", "polar", "--tug", TUG, "--out", out, "--quiet", *options)
    summary = json.loads((out / "summary.json").read_text())
    return pd.read_csv(out / "polar.csv", **ROUND_TRIP), summary


def test_the_issue_example_equals_the_cli(cli, tmp_path):
    table, summary = cli_polar(cli, tmp_path, "--speed-kn", 10)
    polar = tugsim.escort_polar(tug=TUG, speed_kn=10)
    pd.testing.assert_frame_equal(polar.table, table, check_exact=True)
    assert polar.summary == summary
    assert polar.speeds is None
    t, s = polar  # unpacks as (table, summary)
    assert t is polar.table and s is polar.summary
    assert summary["max_steering_force_t"] > 0


def test_options_as_on_the_command_line(cli, tmp_path):
    table, summary = cli_polar(
        cli, tmp_path, "--speed-kn", 8, "--azimuths", "0,40,80,120,160", "--rpm", "120,200", "--speeds", "10", "--line-length-m", 70
    )
    polar = tugsim.escort_polar(TUG, 8, azimuths=[0, 40, 80, 120, 160], rpm=[120, 200], speeds=[10], line_length_m=70)
    pd.testing.assert_frame_equal(polar.table, table, check_exact=True)
    speeds_table = summary.pop("speeds_table")
    assert polar.summary == summary
    pd.testing.assert_frame_equal(polar.speeds, pd.read_csv(speeds_table, **ROUND_TRIP), check_exact=True)
    assert len(polar.table) == 10


def test_bad_options_raise_the_cli_message(cli, tmp_path):
    p = cli("escort", "polar", "--tug", TUG, "--speed-kn", 10, "--rpm", 400, "--out", tmp_path, "--quiet", check=False)
    message = p.stderr.strip().removeprefix("error: ")
    with pytest.raises(tugsim.ScenarioError) as err:
        tugsim.escort_polar(TUG, 10, rpm=[400])
    assert str(err.value) == message
    with pytest.raises(tugsim.ScenarioError, match="forward speed"):
        tugsim.escort_polar(TUG, 0)
