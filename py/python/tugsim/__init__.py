"""tugsim from Python: the escort-tug simulator's scenarios run in-process, the escort polar,
the elastic catenary, and sweeps, locally or on a Dask cluster.

The numbers are those of the ``tugsim`` command line, to the last digit: a run's summary is
parsed from the very JSON text ``tugsim run --headless`` writes to ``summary.json``, its time
series holds the float64 values written to ``timeseries.csv``, and the polar, catenary and sweep
tables come from the same code as ``polar.csv``, ``towline solve --json`` and ``sweep.csv``.

Tables are pandas DataFrames when pandas is installed, otherwise dicts of numpy arrays.
Simulations run with the GIL released, so other Python threads go on meanwhile; Ctrl-C stops
a run (KeyboardInterrupt). Bad input raises :class:`ScenarioError` (a ``ValueError``) with the
command line's message, ``file:line:column: field: ...``; a failed run raises
:class:`TugsimError`.

Relative paths are taken from the current directory, as on the command line; the default ship
and line of the escort analyses are found in ``$TUGSIM_ASSETS`` or ``./assets``.
"""

from __future__ import annotations

import json as _json
import os as _os
from pathlib import Path as _Path
from typing import Any as _Any

import numpy as _np

from . import _tugsim
from ._errors import ScenarioError, TugsimError
from ._sweep import sweep
from ._tables import read_csv_text as _read_csv_text
from ._tables import table as _table

__version__ = _tugsim.__version__

__all__ = [
    "Polar",
    "Run",
    "ScenarioError",
    "TugsimError",
    "catenary",
    "escort_polar",
    "run_scenario",
    "sweep",
]


class Run:
    """The outputs of one scenario run, in memory (see :func:`run_scenario`).

    Attributes:
        name: the scenario's name.
        summary: the run summary, a dict with the keys and values of ``summary.json``.
        timeseries: the time series, one float64 column per ``timeseries.csv`` column (``t_s``
            first): a pandas DataFrame, or a dict of numpy arrays without pandas.
        events: the events ``(t_s, message)`` in order, the lines of ``events.log``.
    """

    __slots__ = ("_data", "events", "name", "summary", "timeseries")

    def __init__(self, data: _tugsim.RunData) -> None:
        self._data = data
        self.name: str = data.name
        self.summary: dict[str, _Any] = _json.loads(data.summary_json)
        self.timeseries = _table(data.columns, data.arrays())
        self.events: list[tuple[float, str]] = data.events

    @property
    def columns(self) -> list[str]:
        """The names of the time-series columns, in the order of ``timeseries.csv``."""
        return self._data.columns

    def to_folder(self, folder: str | _os.PathLike[str]) -> _Path:
        """Writes ``timeseries.csv``, ``events.log`` and ``summary.json`` into ``folder`` (created
        if needed), byte for byte as ``tugsim run --headless`` writes them; returns the folder."""
        self._data.write_folder(_os.fspath(folder))
        return _Path(folder)

    def __repr__(self) -> str:
        return f"<tugsim.Run {self.name!r}: {self._data.rows} rows x {len(self._data.columns)} columns>"


def run_scenario(path: str | _os.PathLike[str], *, duration_s: float | None = None) -> Run:
    """Runs a scenario file headless, in memory, and returns its outputs.

    The same run as ``tugsim run PATH --headless``: ``run.summary`` equals the ``summary.json``
    it writes and ``run.timeseries`` its ``timeseries.csv``, to the last digit; no file is
    written. The GIL is released while the simulation runs; Ctrl-C raises KeyboardInterrupt.

    Args:
        path: the scenario file (TOML).
        duration_s: simulate this long [s] instead of the scenario's ``duration_s``.

    Raises:
        ScenarioError: the scenario (or a file it names) cannot be read; the message lists every
            problem as ``file:line:column: field: ...``, as ``tugsim run`` prints it.
        TugsimError: the simulation stopped on an error.
    """
    return Run(_tugsim.run_scenario(_os.fspath(path), duration_s))


class Polar:
    """An escort polar (see :func:`escort_polar`); unpacks as ``table, summary``.

    Attributes:
        table: one row per azimuth and rpm, the columns and values of ``polar.csv``.
        summary: the dict of ``summary.json`` (without ``speeds_table``, which names a file).
        speeds: with ``speeds``, the envelope against speed (``speeds.csv``); else None.
    """

    __slots__ = ("speeds", "summary", "table")

    def __init__(self, table, summary: dict[str, _Any], speeds) -> None:
        self.table = table
        self.summary = summary
        self.speeds = speeds

    def __iter__(self):
        yield self.table
        yield self.summary

    def __repr__(self) -> str:
        s = self.summary
        return (
            f"<tugsim.Polar at {s.get('speed_kn')} kn: max steering {s.get('max_steering_force_t')} t, "
            f"max braking {s.get('max_braking_force_t')} t, {s.get('points')} points>"
        )


def _path_or_none(p):
    return None if p is None else _os.fspath(p)


def _floats_or_none(v):
    return None if v is None else [float(x) for x in _np.atleast_1d(v)]


def escort_polar(
    tug: str | _os.PathLike[str],
    speed_kn: float,
    *,
    ship: str | _os.PathLike[str] | None = None,
    line: str | _os.PathLike[str] | None = None,
    line_length_m: float | None = None,
    azimuths: _Any = None,
    rpm: _Any = None,
    speeds: _Any = None,
    environment: str | _os.PathLike[str] | None = None,
    progress: bool = False,
) -> Polar:
    """The escort mimic swept over azimuth and propeller speed: ``tugsim escort polar``.

    The options are the command line's (``tugsim escort polar --help``); the same inputs give
    the numbers of its ``polar.csv`` and ``summary.json``. The GIL is released meanwhile.

    Args:
        tug: the tug's vessel file.
        speed_kn: escort speed [kn].
        ship: ship file (default ``assets/vessels/kvlcc2.toml``).
        line: towline file (default ``assets/towlines/hmpe_80mm.toml``).
        line_length_m: line length [m] (default: the line file's).
        azimuths: azimuths [deg] (default 0, 5, ..., 180).
        rpm: propeller speeds [rpm] (default 8 levels from idle to rated).
        speeds: more speeds [kn] for the envelope against speed (``Polar.speeds``).
        environment: a scenario file whose ``[environment]`` (mean wind, current, waves' drift)
            the polar is computed in.
        progress: a progress bar on stderr.

    Raises:
        ScenarioError: a file that cannot be read or an option out of range.
        TugsimError: no azimuth and rpm gives an equilibrium.
    """
    csv_text, summary_text, speeds_text = _tugsim.escort_polar(
        _os.fspath(tug),
        float(speed_kn),
        _path_or_none(ship),
        _path_or_none(line),
        None if line_length_m is None else float(line_length_m),
        _floats_or_none(azimuths),
        _floats_or_none(rpm),
        _floats_or_none(speeds),
        _path_or_none(environment),
        bool(progress),
    )
    return Polar(
        _read_csv_text(csv_text),
        _json.loads(summary_text),
        None if speeds_text is None else _read_csv_text(speeds_text),
    )


def catenary(span, height, length, weight, ea):
    """The elastic catenary between two points: ``tugsim towline solve``.

    End A at the origin, end B at horizontal distance ``span`` [m] and height ``height`` [m]
    above A; unstretched ``length`` [m], weight ``weight`` [N/m] (> 0 sinks), axial stiffness
    ``ea`` [N].

    With numbers, returns the dict ``tugsim towline solve --json`` prints: ``TH_N``,
    ``TV_B_N``, ``V_A_N``, ``T_A_N``, ``T_B_N``, ``iterations``, ``converged``, ``branch``,
    ``residual_m``; invalid input raises :class:`ScenarioError`.

    With arrays (any argument; they broadcast), returns a dict of arrays of the broadcast shape
    with the same keys and ``error`` (None where the case solved); each case is solved as the
    scalar call solves it, and a case that cannot be solved has NaN forces, ``converged``
    False and its message in ``error``. The GIL is released meanwhile.
    """
    args = (span, height, length, weight, ea)
    if all(_np.ndim(a) == 0 for a in args):
        return _json.loads(_tugsim.catenary(*(float(a) for a in args)))
    arrays = _np.broadcast_arrays(*(_np.asarray(a, dtype=_np.float64) for a in args))
    shape = arrays[0].shape
    flat = [_np.ascontiguousarray(a.ravel()) for a in arrays]
    out = _tugsim.catenary_many(*flat)
    result = {}
    for key, value in out.items():
        if isinstance(value, list):
            value = _np.array(value, dtype=object)
        result[key] = value.reshape(shape)
    return result
