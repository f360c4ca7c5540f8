//! Sweeps from Python (`tugsim.sweep`): the sweep file read once per call, one case run (what a
//! Dask task does: its row as JSON, the same JSON `row.json` holds), the table from rows, and the
//! whole sweep run here as `tugsim sweep --jobs N` runs it. The GIL is released while cases run.

use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;
use std::time::Duration;

use pyo3::prelude::*;
use tugsim::sweep::{CaseRow, Sweep, table_csv};

use crate::{scenario_error, tugsim_error};

/// Reads a sweep file (into `out` instead of its default folder when given).
fn read(py: Python<'_>, path: &Path, out: Option<PathBuf>) -> PyResult<Sweep> {
    let sweep = Sweep::read(path).map_err(|e| scenario_error(py, e))?;
    Ok(match out {
        Some(dir) => sweep.with_out_dir(dir),
        None => sweep,
    })
}

/// `(name, case count, table columns, output folder)` of a sweep file.
#[pyfunction]
#[pyo3(signature = (path, out=None))]
fn sweep_info(py: Python<'_>, path: PathBuf, out: Option<PathBuf>) -> PyResult<(String, usize, Vec<String>, PathBuf)> {
    let s = read(py, &path, out)?;
    Ok((s.name().to_string(), s.case_count(), s.columns(), s.out_dir().to_path_buf()))
}

/// Runs case `index` of the sweep file `path` in this process (into its case folder) and returns
/// its row as JSON. A case that fails has its error in the row; it never raises for that.
#[pyfunction]
#[pyo3(signature = (path, index, out=None))]
fn sweep_run_case(py: Python<'_>, path: PathBuf, index: usize, out: Option<PathBuf>) -> PyResult<String> {
    let sweep = read(py, &path, out)?;
    Ok(py.detach(|| sweep.run_case(index).to_json()))
}

/// The `sweep.csv` text of the rows (JSON, as `sweep_run_case` returns them), written to the
/// sweep's folder as `sweep.csv` too when `write` is true.
#[pyfunction]
#[pyo3(signature = (path, rows, out=None, write=true))]
fn sweep_table(py: Python<'_>, path: PathBuf, rows: Vec<String>, out: Option<PathBuf>, write: bool) -> PyResult<String> {
    let sweep = read(py, &path, out)?;
    let rows: Vec<CaseRow> = rows.iter().map(|r| CaseRow::from_json(r)).collect::<Result<_, _>>().map_err(|e| tugsim_error(py, e))?;
    let csv = table_csv(&sweep, &rows);
    if write {
        let dir = sweep.out_dir().to_path_buf();
        py.detach(|| {
            std::fs::create_dir_all(&dir).map_err(anyhow::Error::from)?;
            tugsim::files::write_atomic(&dir.join("sweep.csv"), csv.as_bytes())
        })
        .map_err(|e| tugsim_error(py, format!("{e:#}")))?;
    }
    Ok(csv)
}

/// Runs the whole sweep here, `jobs` cases at a time (`tugsim sweep FILE --jobs N`: resumable,
/// writes `OUT/sweep.csv`); returns the table's text. Ctrl-C (seen by the interpreter, checked
/// every 50 ms) stops it as it stops the command: the running cases end, no table; a call again
/// resumes.
#[pyfunction]
#[pyo3(signature = (path, jobs, out=None, progress=false))]
fn sweep_run_local(py: Python<'_>, path: PathBuf, jobs: usize, out: Option<PathBuf>, progress: bool) -> PyResult<String> {
    let sweep = read(py, &path, out)?;
    let options = tugsim::sweep::runner::RunOptions { jobs: jobs.max(1), progress, retry_failed: false };
    let flag = tugsim::files::interrupt_flag_for_host();
    flag.store(false, Ordering::SeqCst);
    let mut interrupt: Option<PyErr> = None;
    let report = py.detach(|| {
        std::thread::scope(|s| {
            let worker = s.spawn(|| tugsim::sweep::runner::run_sweep(&sweep, &options));
            while !worker.is_finished() {
                std::thread::sleep(Duration::from_millis(50));
                if interrupt.is_none()
                    && let Err(e) = Python::attach(|py| py.check_signals())
                {
                    interrupt = Some(e);
                    flag.store(true, Ordering::SeqCst);
                }
            }
            worker.join().unwrap_or_else(|_| Err(anyhow::anyhow!("the sweep's runner panicked")))
        })
    });
    flag.store(false, Ordering::SeqCst);
    let report = report.map_err(|e| tugsim_error(py, format!("{e:#}")))?;
    if let Some(e) = interrupt {
        return Err(e);
    }
    if report.interrupted {
        return Err(tugsim_error(py, format!("{}: only {} of {} cases ran", sweep.name(), report.rows.len(), sweep.case_count())));
    }
    Ok(table_csv(&sweep, &report.rows))
}

/// Adds the sweep functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(sweep_info, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_run_case, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_table, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_run_local, m)?)?;
    Ok(())
}
