"""Type stubs of the compiled module ``tugsim._tugsim`` (use the ``tugsim`` package instead)."""

from pathlib import Path
from typing import final

import numpy as np
import numpy.typing as npt

__version__: str

@final
class RunData:
    """The outputs of a run kept in memory."""

    @property
    def name(self) -> str: ...
    @property
    def summary_json(self) -> str: ...
    @property
    def columns(self) -> list[str]: ...
    @property
    def rows(self) -> int: ...
    @property
    def events(self) -> list[tuple[float, str]]: ...
    def arrays(self) -> list[npt.NDArray[np.float64]]: ...
    def write_folder(self, dir: str) -> None: ...

def run_scenario(path: str, duration_s: float | None = None) -> RunData: ...
def escort_polar(
    tug: str,
    speed_kn: float,
    ship: str | None = None,
    line: str | None = None,
    line_length_m: float | None = None,
    azimuths: list[float] | None = None,
    rpm: list[float] | None = None,
    speeds: list[float] | None = None,
    environment: str | None = None,
    progress: bool = False,
) -> tuple[str, str, str | None]: ...
def catenary(span: float, height: float, length: float, weight: float, ea: float) -> str: ...
def catenary_many(
    span: npt.NDArray[np.float64],
    height: npt.NDArray[np.float64],
    length: npt.NDArray[np.float64],
    weight: npt.NDArray[np.float64],
    ea: npt.NDArray[np.float64],
) -> dict[str, npt.NDArray[np.generic] | list[str | None]]: ...
def sweep_info(path: str, out: str | None = None) -> tuple[str, int, list[str], Path]: ...
def sweep_run_case(path: str, index: int, out: str | None = None) -> str: ...
def sweep_table(path: str, rows: list[str], out: str | None = None, write: bool = True) -> str: ...
def sweep_run_local(path: str, jobs: int, out: str | None = None, progress: bool = False) -> str: ...
