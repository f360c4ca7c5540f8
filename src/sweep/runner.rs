//! Running a sweep on this machine: its cases in parallel worker threads (`--jobs N`, each
//! pulling the next case from a shared counter; the rows do not depend on N), a progress bar on
//! stderr (hidden when stderr is not a terminal, or with `--quiet`), resumable (a case whose
//! `row.json` holds this case's values is done and skipped), then `OUT/sweep.csv`. For a batch
//! system: one case (`--case I`), and the collection of every `row.json` into the table
//! (`--collect DIR`).

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::file::Sweep;
use super::table::{CaseRow, table_csv};

/// How a sweep runs here.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// Worker threads (at least 1).
    pub jobs: usize,
    /// Show the progress bar (on a terminal).
    pub progress: bool,
    /// Run again the cases whose row holds an error.
    pub retry_failed: bool,
}

/// What a run of a sweep did.
#[derive(Clone, Debug)]
pub struct RunReport {
    /// Every case's row that exists now, sorted by case.
    pub rows: Vec<CaseRow>,
    /// Cases skipped because they were done.
    pub skipped: usize,
    /// Cases run now.
    pub ran: usize,
    /// Rows with an error.
    pub failed: usize,
    /// Stopped by Ctrl-C or SIGTERM before every case ran (no table written then).
    pub interrupted: bool,
    /// The table (`OUT/sweep.csv`), when written.
    pub table: Option<PathBuf>,
}

/// The row of case `index` in the sweep's folder when it is done: its `row.json` reads and
/// holds this case's values (a row of an edited sweep file is not this case's).
pub fn done_row(sweep: &Sweep, index: usize) -> Option<CaseRow> {
    let text = std::fs::read_to_string(sweep.case_dir(index).join("row.json")).ok()?;
    let row = CaseRow::from_json(&text).ok()?;
    (row.case == index && Some(&row.parameters) == sweep.case_parameters(index).as_ref()).then_some(row)
}

/// Runs every case not done yet, `options.jobs` at a time, then writes `OUT/sweep.csv`.
pub fn run_sweep(sweep: &Sweep, options: &RunOptions) -> Result<RunReport> {
    let n = sweep.case_count();
    std::fs::create_dir_all(sweep.out_dir()).with_context(|| format!("cannot create {}", sweep.out_dir().display()))?;
    let mut rows = Vec::with_capacity(n);
    let mut pending = Vec::new();
    for i in 0..n {
        match done_row(sweep, i) {
            Some(r) if r.ok() || !options.retry_failed => rows.push(r),
            _ => pending.push(i),
        }
    }
    let skipped = rows.len();
    if skipped > 0 {
        eprintln!("{}: skipped {skipped} done cases (rows in {})", sweep.name(), sweep.out_dir().join("cases").display());
    }
    let bar =
        if options.progress { ProgressBar::with_draw_target(Some(n as u64), ProgressDrawTarget::stderr()) } else { ProgressBar::hidden() };
    if let Ok(style) = ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} cases, {elapsed} (eta {eta}) {msg}") {
        bar.set_style(style.progress_chars("#>."));
    }
    bar.set_prefix(sweep.name().to_string());
    bar.set_position(skipped as u64);
    let next = AtomicUsize::new(0);
    let done: Mutex<Vec<CaseRow>> = Mutex::new(Vec::with_capacity(pending.len()));
    let jobs = options.jobs.max(1).min(pending.len().max(1));
    std::thread::scope(|s| {
        for _ in 0..jobs {
            s.spawn(|| {
                loop {
                    if crate::files::interrupted() {
                        break;
                    }
                    let Some(&case) = pending.get(next.fetch_add(1, Ordering::Relaxed)) else { break };
                    let row = sweep.run_case(case);
                    if crate::files::interrupted() && row.error.as_deref() == Some("interrupted") {
                        break;
                    }
                    if let Some(e) = &row.error {
                        bar.println(format!("case {case}: {e}"));
                    }
                    bar.inc(1);
                    if let Ok(mut d) = done.lock() {
                        d.push(row);
                    }
                }
            });
        }
    });
    bar.finish_and_clear();
    let new_rows = done.into_inner().unwrap_or_default();
    let ran = new_rows.len();
    rows.extend(new_rows);
    rows.sort_by_key(|r| r.case);
    let failed = rows.iter().filter(|r| !r.ok()).count();
    let interrupted = rows.len() < n;
    let table = if interrupted {
        None
    } else {
        let path = sweep.out_dir().join("sweep.csv");
        crate::files::write_atomic(&path, table_csv(sweep, &rows).as_bytes())?;
        Some(path)
    };
    Ok(RunReport { rows, skipped, ran, failed, interrupted, table })
}

/// The exit status for `failed` cases: their number (at most 125; 0 when none failed).
pub fn failed_status(failed: usize) -> ExitCode {
    ExitCode::from(u8::try_from(failed.min(125)).unwrap_or(125))
}

/// The rows in `dir/cases/*/row.json` of this sweep's cases and the cases without one.
pub fn read_rows(sweep: &Sweep) -> (Vec<CaseRow>, Vec<usize>) {
    let mut rows = Vec::new();
    let mut missing = Vec::new();
    for i in 0..sweep.case_count() {
        match done_row(sweep, i) {
            Some(r) => rows.push(r),
            None => missing.push(i),
        }
    }
    (rows, missing)
}

/// Gathers the rows of the sweep's cases in `dir` into `dir/sweep.csv` (the cases that have one),
/// returning the rows and the cases without a row.
pub fn collect(sweep: &Sweep, dir: &Path) -> Result<(Vec<CaseRow>, Vec<usize>, PathBuf)> {
    if !dir.is_dir() {
        anyhow::bail!("{}: no such folder (give the --out folder the cases ran into)", dir.display());
    }
    let sweep = sweep.clone().with_out_dir(dir);
    let (rows, missing) = read_rows(&sweep);
    let path = dir.join("sweep.csv");
    crate::files::write_atomic(&path, table_csv(&sweep, &rows).as_bytes())?;
    Ok((rows, missing, path))
}

/// A list of case numbers for a message: all of them up to 20, else the first 20 and a count.
fn list_cases(cases: &[usize]) -> String {
    let shown: Vec<String> = cases.iter().take(20).map(usize::to_string).collect();
    if cases.len() > 20 { format!("{} and {} more", shown.join(", "), cases.len() - 20) } else { shown.join(", ") }
}

/// What `tugsim sweep` was asked.
#[derive(Clone, Debug)]
pub struct SweepCommand {
    /// The sweep file.
    pub file: PathBuf,
    /// Worker threads (default: the machine's available parallelism).
    pub jobs: Option<usize>,
    /// Output folder (default runs/sweeps/NAME).
    pub out: Option<PathBuf>,
    /// Run only this case.
    pub case: Option<usize>,
    /// Gather the rows in this folder into its sweep.csv.
    pub collect: Option<PathBuf>,
    /// No progress bar.
    pub quiet: bool,
    /// Run again the cases whose row holds an error.
    pub retry_failed: bool,
}

/// `tugsim sweep`: every case (in parallel, resumable), one case, or the collection.
/// Exit status: the number of failed (or, collecting, failed and missing) cases, at most 125;
/// 130 when interrupted.
pub fn sweep_command(c: &SweepCommand) -> Result<ExitCode> {
    let sweep = Sweep::read(&c.file).map_err(|e| anyhow::anyhow!("{e}"))?;
    let sweep = match &c.out {
        Some(o) => sweep.with_out_dir(o),
        None => sweep,
    };
    let n = sweep.case_count();
    if let Some(dir) = &c.collect {
        let (rows, missing, path) = collect(&sweep, dir)?;
        let failed = rows.iter().filter(|r| !r.ok()).count();
        if !missing.is_empty() {
            eprintln!("{}: {} of {n} cases have no row yet in {}: {}", sweep.name(), missing.len(), dir.display(), list_cases(&missing));
        }
        println!("{}: {} of {n} cases collected ({failed} failed) into {}", sweep.name(), rows.len(), path.display());
        return Ok(failed_status(failed + missing.len()));
    }
    if let Some(i) = c.case {
        if i >= n {
            anyhow::bail!("--case {i}: {} has {n} cases, numbered 0 to {}", c.file.display(), n.saturating_sub(1));
        }
        let row = sweep.run_case(i);
        if crate::files::interrupted() && row.error.as_deref() == Some("interrupted") {
            eprintln!("interrupted: case {i} wrote no row");
            return Ok(ExitCode::from(130));
        }
        let where_ = sweep.case_dir(i).join("row.json");
        match &row.error {
            None => println!("{}: case {i} of {n} done; row in {}", sweep.name(), where_.display()),
            Some(e) => println!("{}: case {i} of {n} failed: {e}; row in {}", sweep.name(), where_.display()),
        }
        return Ok(failed_status(usize::from(!row.ok())));
    }
    let jobs = c.jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, usize::from));
    if jobs == 0 {
        anyhow::bail!("--jobs 0: give at least one worker");
    }
    let report = run_sweep(&sweep, &RunOptions { jobs, progress: !c.quiet, retry_failed: c.retry_failed })?;
    if report.interrupted {
        eprintln!(
            "interrupted: {} of {n} cases have a row in {}; run the same command again to resume",
            report.rows.len(),
            sweep.out_dir().join("cases").display()
        );
        return Ok(ExitCode::from(130));
    }
    let failed: Vec<usize> = report.rows.iter().filter(|r| !r.ok()).map(|r| r.case).collect();
    if !failed.is_empty() {
        eprintln!(
            "{}: {} of {n} cases failed: {} (their errors are in the table's `error` column)",
            sweep.name(),
            failed.len(),
            list_cases(&failed)
        );
    }
    println!(
        "{}: {n} cases ({} run, {} done before, {} failed); table in {}",
        sweep.name(),
        report.ran,
        report.skipped,
        failed.len(),
        report.table.as_deref().unwrap_or(sweep.out_dir()).display()
    );
    Ok(failed_status(failed.len()))
}
