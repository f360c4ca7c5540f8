"""`tugsim.catenary` against `tugsim towline solve --json`, and its vectorised form against the
scalar calls."""

from __future__ import annotations

import json

import numpy as np
import pytest
import tugsim

CASES = [
    {"span": 79, "height": -6.6, "length": 80, "weight": 31.13, "ea": 2.265e8},  # the README's HMPE line
    {"span": 60, "height": -6.6, "length": 80, "weight": 31.13, "ea": 2.265e8},  # slack: on the seabed side
    {"span": 80.5, "height": 2.0, "length": 80, "weight": -5.0, "ea": 1.0e7},  # buoyant and stretched
]


@pytest.mark.parametrize("case", CASES)
def test_catenary_equals_the_cli(case, cli):
    args = [x for k, v in case.items() for x in (f"--{k}", v)]
    expected = json.loads(cli("towline", "solve", *args, "--json").stdout)
    assert tugsim.catenary(**case) == expected


def test_vectorised_form_equals_scalar_calls():
    span = np.linspace(60.0, 81.0, 8).reshape(2, 4)
    weight = np.array([31.13, -5.0, 10.0, 100.0])  # broadcast along the last axis
    out = tugsim.catenary(span=span, height=-6.6, length=80.0, weight=weight, ea=2.265e8)
    assert out["TH_N"].shape == (2, 4)
    for i in range(2):
        for j in range(4):
            one = tugsim.catenary(span=span[i, j], height=-6.6, length=80.0, weight=weight[j], ea=2.265e8)
            for key, value in one.items():
                assert out[key][i, j] == value, (key, i, j)
            assert out["error"][i, j] is None


def test_invalid_input(cli):
    p = cli("towline", "solve", "--span", 79, "--height", 0, "--length", -1, "--weight", 31.13, "--ea", 2.265e8, "--json", check=False)
    assert p.returncode != 0
    message = p.stderr.strip().removeprefix("error: ")
    with pytest.raises(tugsim.ScenarioError) as err:
        tugsim.catenary(span=79, height=0, length=-1, weight=31.13, ea=2.265e8)
    assert str(err.value) == message
    out = tugsim.catenary(span=[79.0, 79.0], height=0.0, length=[80.0, -1.0], weight=31.13, ea=2.265e8)
    assert out["converged"].tolist() == [True, False]
    assert np.isnan(out["TH_N"][1]) and out["error"][1] == message and out["error"][0] is None
