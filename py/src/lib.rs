//! `tugsim._tugsim`: the compiled half of the Python package. It returns plain values (columns
//! as numpy arrays, the JSON and CSV texts the command line writes); the pure-Python package
//! `python/tugsim` on top builds the DataFrames and dicts. Every simulation runs with the GIL
//! released. Errors are raised as `tugsim.ScenarioError` (bad input: the message located
//! `file:line:column: field: …` as the command line prints it) or `tugsim.TugsimError` (a run
//! or analysis that failed).

use std::path::PathBuf;
use std::time::{Duration, Instant};

use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use tugsim::in_memory::{InMemoryRun, RunError, run_in_memory};

mod sweep;

/// The exception classes live in `tugsim._errors` (pure Python, so that `ScenarioError` is also
/// a `ValueError`).
fn error(py: Python<'_>, class: &str, message: impl Into<String>) -> PyErr {
    let message = message.into();
    match py.import("tugsim._errors").and_then(|m| m.getattr(class)) {
        Ok(cls) => PyErr::from_type(cls.cast_into().unwrap_or_else(|_| py.get_type::<PyValueError>()), message),
        Err(_) => PyValueError::new_err(message),
    }
}

/// Bad input: a file that cannot be read, a value out of range.
pub(crate) fn scenario_error(py: Python<'_>, message: impl Into<String>) -> PyErr {
    error(py, "ScenarioError", message)
}

/// A run or an analysis that failed.
pub(crate) fn tugsim_error(py: Python<'_>, message: impl Into<String>) -> PyErr {
    error(py, "TugsimError", message)
}

/// The outputs of a run kept in memory (see `tugsim.run_scenario`).
#[pyclass(module = "tugsim._tugsim", frozen)]
struct RunData {
    run: InMemoryRun,
}

#[pymethods]
impl RunData {
    /// The scenario's name.
    #[getter]
    fn name(&self) -> &str {
        &self.run.name
    }

    /// The text of `summary.json`.
    #[getter]
    fn summary_json(&self) -> &str {
        &self.run.summary_json
    }

    /// The names of the `timeseries.csv` columns, `t_s` first.
    #[getter]
    fn columns(&self) -> Vec<String> {
        self.run.columns.clone()
    }

    /// Number of output rows.
    #[getter]
    fn rows(&self) -> usize {
        self.run.rows()
    }

    /// Every column's values as float64 arrays, in the order of `columns`.
    fn arrays<'py>(&self, py: Python<'py>) -> Vec<Bound<'py, PyArray1<f64>>> {
        self.run.values.iter().map(|c| c.clone().into_pyarray(py)).collect()
    }

    /// The events `(t_s, message)` in order (the lines of `events.log`).
    #[getter]
    fn events(&self) -> Vec<(f64, String)> {
        self.run.events.clone()
    }

    /// Writes `timeseries.csv`, `events.log` and `summary.json` into `dir`, as `tugsim run
    /// --headless` writes them.
    fn write_folder(&self, py: Python<'_>, dir: PathBuf) -> PyResult<()> {
        let run = &self.run;
        py.detach(|| run.write_folder(&dir)).map_err(|e| tugsim_error(py, format!("{e:#}")))
    }
}

/// How often a run looks for Ctrl-C (a Python signal handler's exception).
const SIGNAL_CHECK_INTERVAL: Duration = Duration::from_millis(50);

/// Runs the scenario file `path` in memory with the GIL released (checking for Ctrl-C now and
/// then); `duration_s` replaces the scenario's duration.
#[pyfunction]
#[pyo3(signature = (path, duration_s=None))]
fn run_scenario(py: Python<'_>, path: PathBuf, duration_s: Option<f64>) -> PyResult<RunData> {
    let mut interrupt: Option<PyErr> = None;
    let result = py.detach(|| {
        // The GIL is taken back for the check at most every SIGNAL_CHECK_INTERVAL, so a busy
        // Python thread beside the run delays it little.
        let mut last = Instant::now();
        let mut keep_going = || {
            if last.elapsed() < SIGNAL_CHECK_INTERVAL {
                return true;
            }
            last = Instant::now();
            match Python::attach(|py| py.check_signals()) {
                Ok(()) => true,
                Err(e) => {
                    interrupt = Some(e);
                    false
                }
            }
        };
        run_in_memory(&path, duration_s, &mut keep_going)
    });
    match result {
        Ok(run) => Ok(RunData { run }),
        Err(RunError::Stopped) => Err(interrupt.unwrap_or_else(|| tugsim_error(py, "the run was stopped"))),
        Err(RunError::Scenario(m)) => Err(scenario_error(py, m)),
        Err(RunError::Simulation(m)) => Err(tugsim_error(py, m)),
    }
}

/// The escort polar of `tugsim escort polar`: returns `(polar_csv, summary_json, speeds_csv or
/// None)`, the texts of the files the command line writes (without `speeds_table` in the
/// summary, which names a file).
#[pyfunction]
#[pyo3(signature = (tug, speed_kn, ship=None, line=None, line_length_m=None, azimuths=None, rpm=None, speeds=None, environment=None, progress=false))]
#[allow(clippy::too_many_arguments)]
fn escort_polar(
    py: Python<'_>,
    tug: PathBuf,
    speed_kn: f64,
    ship: Option<PathBuf>,
    line: Option<PathBuf>,
    line_length_m: Option<f64>,
    azimuths: Option<Vec<f64>>,
    rpm: Option<Vec<f64>>,
    speeds: Option<Vec<f64>>,
    environment: Option<PathBuf>,
    progress: bool,
) -> PyResult<(String, String, Option<String>)> {
    let (default_ship, default_line) = tugsim::escort_cli::default_ship_and_line();
    let args = tugsim::escort_cli::PolarArgs {
        tug,
        ship: ship.unwrap_or(default_ship),
        line: line.unwrap_or(default_line),
        line_length_m,
        speed_kn,
        speeds_kn: speeds.unwrap_or_default(),
        azimuths_deg: azimuths,
        rpms: rpm,
        out: PathBuf::new(),
        progress,
        environment,
    };
    let mut interrupt: Option<PyErr> = None;
    let outcome = py.detach(|| {
        let mut before_speed = |_: usize, _: f64| -> anyhow::Result<bool> {
            Ok(match Python::attach(|py| py.check_signals()) {
                Ok(()) => true,
                Err(e) => {
                    interrupt = Some(e);
                    false
                }
            })
        };
        let mut after_first = |_: &_, _: &[_], _: &_, _: f64| Ok(());
        let hooks = tugsim::escort_cli::PolarHooks { before_speed: &mut before_speed, after_first: &mut after_first };
        tugsim::escort_cli::compute_polar(&args, hooks)
            .map(|o| o.map(|o| (o.polar_csv(), o.summary_json.clone(), o.speeds_csv.clone(), o.no_equilibrium())))
    });
    let outcome = outcome.map_err(|e| scenario_error(py, format!("{e:#}")))?;
    let Some((csv, summary, speeds_csv, no_equilibrium)) = outcome else {
        return Err(interrupt.unwrap_or_else(|| tugsim_error(py, "the polar was stopped")));
    };
    if let Some(e) = no_equilibrium {
        return Err(tugsim_error(py, e));
    }
    let summary = serde_json::to_string_pretty(&summary).map_err(|e| tugsim_error(py, e.to_string()))?;
    Ok((csv, summary, speeds_csv))
}

fn catenary_input(span: f64, height: f64, length: f64, weight: f64, ea: f64) -> tugsim_sim::towline::catenary::CatenaryInput {
    tugsim_sim::towline::catenary::CatenaryInput { span, height, length, weight, ea }
}

/// One elastic catenary: the JSON text `tugsim towline solve --json` prints.
#[pyfunction]
fn catenary(py: Python<'_>, span: f64, height: f64, length: f64, weight: f64, ea: f64) -> PyResult<String> {
    let input = catenary_input(span, height, length, weight, ea);
    let sol = tugsim_sim::towline::catenary::solve(&input, None).map_err(|e| scenario_error(py, e.to_string()))?;
    Ok(tugsim::towline_cli::describe(&sol).to_string())
}

/// Many catenaries (equal-length float64 arrays, each case solved as the scalar form solves
/// it): a dict of arrays with the fields of `towline solve --json` and `error` (None where it
/// solved); a case that cannot be solved has NaN forces and `converged` False.
#[pyfunction]
fn catenary_many<'py>(
    py: Python<'py>,
    span: PyReadonlyArray1<'py, f64>,
    height: PyReadonlyArray1<'py, f64>,
    length: PyReadonlyArray1<'py, f64>,
    weight: PyReadonlyArray1<'py, f64>,
    ea: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let cols = [span.as_slice()?, height.as_slice()?, length.as_slice()?, weight.as_slice()?, ea.as_slice()?];
    let n = cols[0].len();
    if cols.iter().any(|c| c.len() != n) {
        return Err(PyValueError::new_err("catenary_many: the five arrays must have one length"));
    }
    let inputs: Vec<_> = (0..n).map(|i| catenary_input(cols[0][i], cols[1][i], cols[2][i], cols[3][i], cols[4][i])).collect();
    let solutions: Vec<_> = py.detach(|| inputs.iter().map(|i| tugsim_sim::towline::catenary::solve(i, None)).collect());
    let field = |f: &dyn Fn(&tugsim_sim::towline::catenary::CatenarySolution) -> f64| -> Vec<f64> {
        solutions.iter().map(|s| s.as_ref().map_or(f64::NAN, f)).collect()
    };
    let out = PyDict::new(py);
    out.set_item("TH_N", field(&|s| s.horizontal_tension).into_pyarray(py))?;
    out.set_item("TV_B_N", field(&|s| s.vertical_tension_b).into_pyarray(py))?;
    out.set_item("V_A_N", field(&|s| s.vertical_force_a).into_pyarray(py))?;
    out.set_item("T_A_N", field(&|s| s.tension_a).into_pyarray(py))?;
    out.set_item("T_B_N", field(&|s| s.tension_b).into_pyarray(py))?;
    let iterations: Vec<i64> = solutions.iter().map(|s| s.as_ref().map_or(0, |s| i64::from(s.iterations))).collect();
    out.set_item("iterations", iterations.into_pyarray(py))?;
    let converged: Vec<bool> = solutions.iter().map(|s| s.as_ref().is_ok_and(|s| s.converged)).collect();
    out.set_item("converged", converged.into_pyarray(py))?;
    let branch: Vec<Option<String>> = solutions.iter().map(|s| s.as_ref().ok().map(|s| format!("{:?}", s.branch))).collect();
    out.set_item("branch", PyList::new(py, branch)?)?;
    out.set_item("residual_m", field(&|s| s.residual).into_pyarray(py))?;
    let errors: Vec<Option<String>> = solutions.iter().map(|s| s.as_ref().err().map(ToString::to_string)).collect();
    out.set_item("error", PyList::new(py, errors)?)?;
    Ok(out)
}

/// The compiled module.
#[pymodule]
fn _tugsim(m: &Bound<'_, PyModule>) -> PyResult<()> {
    // Ctrl-C and SIGTERM stay the interpreter's: the library's runs see an interrupt only
    // through the flag this package sets itself (no signal handler is installed).
    let _ = tugsim::files::interrupt_flag_for_host();
    m.add_class::<RunData>()?;
    m.add_function(wrap_pyfunction!(run_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(escort_polar, m)?)?;
    m.add_function(wrap_pyfunction!(catenary, m)?)?;
    m.add_function(wrap_pyfunction!(catenary_many, m)?)?;
    sweep::register(m)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
