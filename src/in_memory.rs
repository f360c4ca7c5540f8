//! A headless run kept in memory: the rows `timeseries.csv` would hold (as numbers, one column
//! per channel), the lines of `events.log` and the text of `summary.json`, with no file written.
//! The Python package runs scenarios through it; [`InMemoryRun::write_folder`] writes the same
//! three files through the run folder's own writers.
//!
//! The steps and the rows are those of [`crate::headless::drive`]: a row at step 0, then after
//! each step its events and, when one is due, a row.

use std::path::Path;

use anyhow::Result;
use tugsim_sim::run::Run;

use crate::output::{CsvStream, EventLog};

/// How often `keep_going` is asked whether to go on [steps].
pub const POLL_EVERY_STEPS: u64 = 500;

/// Why a run kept in memory did not finish.
#[derive(Debug)]
pub enum RunError {
    /// The scenario (or a file it names) could not be read or built: every problem located
    /// `file:line:column: field: …`, as `tugsim run` prints them.
    Scenario(String),
    /// The simulation stopped on an error (a non-finite state): as `tugsim run` says it.
    Simulation(String),
    /// `keep_going` said stop.
    Stopped,
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Scenario(m) | Self::Simulation(m) => f.write_str(m),
            Self::Stopped => f.write_str("the run was stopped"),
        }
    }
}

impl std::error::Error for RunError {}

/// The outputs of a run, in memory.
#[derive(Clone, Debug)]
pub struct InMemoryRun {
    /// The scenario's name.
    pub name: String,
    /// The CSV header: `t_s` first, then every channel.
    pub columns: Vec<String>,
    /// One vector per column, one value per output row.
    pub values: Vec<Vec<f64>>,
    /// The events `(t_s, message)` in order.
    pub events: Vec<(f64, String)>,
    /// The text of `summary.json`.
    pub summary_json: String,
}

impl InMemoryRun {
    /// Number of output rows.
    pub fn rows(&self) -> usize {
        self.values.first().map_or(0, Vec::len)
    }

    /// Writes `timeseries.csv`, `events.log` and `summary.json` into `dir` (created if needed)
    /// with the writers of the run folder, so the files are those `tugsim run --headless` writes.
    pub fn write_folder(&self, dir: &Path) -> Result<()> {
        use anyhow::Context as _;
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        let mut csv = CsvStream::create(&dir.join("timeseries.csv"), &self.columns, f64::INFINITY)?;
        let mut row = vec![0.0; self.columns.len()];
        for r in 0..self.rows() {
            for (slot, column) in row.iter_mut().zip(&self.values) {
                *slot = column[r];
            }
            csv.row(row[0], &row)?;
        }
        csv.finish()?;
        let mut log = EventLog::create(&dir.join("events.log"))?;
        for (t, message) in &self.events {
            log.line(*t, message)?;
        }
        log.flush()?;
        crate::files::write_atomic(&dir.join("summary.json"), self.summary_json.as_bytes())
    }
}

/// Runs the scenario file `path` to its end in memory (or for `duration_s` instead of the
/// scenario's duration). `keep_going` is asked every [`POLL_EVERY_STEPS`] steps (a caller's
/// interrupt check); when it answers false the run ends with [`RunError::Stopped`].
pub fn run_in_memory(path: &Path, duration_s: Option<f64>, keep_going: &mut dyn FnMut() -> bool) -> Result<InMemoryRun, RunError> {
    let mut scenario = tugsim_sim::scenario::read_scenario(path).map_err(|p| RunError::Scenario(p.to_string()))?;
    if let Some(d) = duration_s {
        if !(d.is_finite() && d > 0.0) {
            return Err(RunError::Scenario(format!("duration_s = {d}: a run's duration must be a number of seconds > 0")));
        }
        scenario.duration_s = d;
    }
    let mut run = Run::new(&scenario).map_err(|e| RunError::Scenario(format!("{}: {e}", path.display())))?;
    let columns = run.world.channel_names();
    let mut values: Vec<Vec<f64>> = vec![Vec::with_capacity(run.total_steps() as usize / 50 + 1); columns.len()];
    let mut row = Vec::with_capacity(columns.len());
    let mut push_row = |run: &Run, values: &mut Vec<Vec<f64>>| {
        run.world.channel_values(&mut row);
        for (column, v) in values.iter_mut().zip(&row) {
            column.push(*v);
        }
    };
    push_row(&run, &mut values);
    let mut events = Vec::new();
    while !run.done() {
        if run.world.step_index().is_multiple_of(POLL_EVERY_STEPS) && !keep_going() {
            return Err(RunError::Stopped);
        }
        if let Err(e) = run.step() {
            return Err(RunError::Simulation(format!("{}: the simulation stopped: {e}", scenario.name)));
        }
        events.extend(run.world.drain_events().into_iter().map(|e| (e.time_s, e.message)));
        if run.output_due() {
            push_row(&run, &mut values);
        }
    }
    let summary_json = crate::output::summary_json(&run.summary()).map_err(|e| RunError::Simulation(format!("{e:#}")))?;
    Ok(InMemoryRun { name: scenario.name.clone(), columns, values, events, summary_json })
}
