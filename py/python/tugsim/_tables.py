"""Tables: DataFrames when pandas is installed, otherwise dicts of numpy arrays."""

from __future__ import annotations

import csv
import io
import re

import numpy as np

try:  # pandas is optional: without it tables are dicts of numpy arrays.
    import pandas as pd
except ImportError:  # pragma: no cover - exercised only where pandas is absent
    pd = None

# pandas before 3 reads floats to the last digit only when asked; from 3 on it always does (and
# the option is deprecated).
ROUND_TRIP = {} if pd is None or int(pd.__version__.split(".")[0]) >= 3 else {"float_precision": "round_trip"}


def table(columns: list[str], arrays: list[np.ndarray]):
    """A DataFrame (or, without pandas, a dict of arrays) of named columns."""
    data = dict(zip(columns, arrays))
    if pd is None:
        return data
    return pd.DataFrame(data, copy=False)


_INTEGER = re.compile(r"[+-]?[0-9]{1,18}")


def _column(values: list[str]) -> np.ndarray:
    """One CSV column as pandas would read it: booleans (with a gap: objects, None there), integers
    (int64, no gap), numbers (empty: NaN) or text (empty: None)."""
    present = [v for v in values if v != ""]
    if present and all(v in ("true", "false") for v in present):
        if len(present) == len(values):
            return np.array([v == "true" for v in values], dtype=bool)
        return np.array([None if v == "" else v == "true" for v in values], dtype=object)
    if present and len(present) == len(values) and all(_INTEGER.fullmatch(v) for v in values):
        return np.array([int(v) for v in values], dtype=np.int64)
    try:
        return np.array([float(v) if v != "" else np.nan for v in values], dtype=np.float64)
    except ValueError:
        return np.array([v if v != "" else None for v in values], dtype=object)


def read_csv_text(text: str):
    """A CSV text as ``pandas.read_csv(..., float_precision="round_trip")`` reads it, or, without
    pandas, as a dict of numpy arrays."""
    if pd is not None:
        return pd.read_csv(io.StringIO(text), **ROUND_TRIP)
    rows = list(csv.reader(io.StringIO(text)))
    if not rows:
        return {}
    header, body = rows[0], rows[1:]
    return {name: _column([r[i] if i < len(r) else "" for r in body]) for i, name in enumerate(header)}
