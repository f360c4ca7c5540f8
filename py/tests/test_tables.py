"""Tables without pandas: the dict of numpy arrays holds what `pandas.read_csv` reads, column by
column (numbers to the last digit, booleans, gaps as NaN or None)."""

from __future__ import annotations

import io

import numpy as np
import pandas as pd
import pytest
from conftest import ROUND_TRIP
from tugsim import _tables

TEXTS = {
    "numbers, booleans, gaps": 'a,b,c,d\n1,true,0.1,x\n-0,false,,\n2.5e-300,true,NaN,"y,z"\n',
    "booleans with a gap": 'case,flag,error\n0,false,\n1,,"bad, very"\n2,true,\n',
}


@pytest.mark.parametrize("text", TEXTS.values(), ids=TEXTS.keys())
def test_without_pandas_the_columns_are_what_pandas_reads(text, monkeypatch):
    expected = pd.read_csv(io.StringIO(text), **ROUND_TRIP)
    monkeypatch.setattr(_tables, "pd", None)
    table = _tables.read_csv_text(text)
    assert isinstance(table, dict) and list(table) == list(expected.columns)
    for name, column in table.items():
        want = expected[name].to_numpy()
        assert len(column) == len(want)
        for got, ref in zip(column.tolist(), want.tolist()):
            if isinstance(ref, float) and np.isnan(ref):
                assert got is None or (isinstance(got, float) and np.isnan(got)), (name, got)
            else:
                assert got == ref and type(got) is type(ref), (name, got, ref)


def test_without_pandas_a_polar_table_is_what_pandas_reads(monkeypatch):
    from tugsim import _tugsim

    text, _, _ = _tugsim.escort_polar("assets/vessels/tugs/rastar_3200w.toml", 10.0)
    expected = pd.read_csv(io.StringIO(text), **ROUND_TRIP)
    monkeypatch.setattr(_tables, "pd", None)
    table = _tables.read_csv_text(text)
    assert list(table) == list(expected.columns)
    for name, column in table.items():
        assert column.dtype == expected[name].dtype, name
        assert np.array_equal(column, expected[name].to_numpy(), equal_nan=column.dtype.kind == "f"), name
