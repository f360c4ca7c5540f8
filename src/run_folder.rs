//! A run folder being written, shared by the headless runner and the trainer's physics thread:
//! `timeseries.csv` (a row at step 0 and at every output interval), `events.log`, `run.json`
//! (scenario, input files and their hashes; written whole at the start and on close, with the
//! full journal and the step the run stopped at when it stopped before the scenario's end),
//! `journal.jsonl` (every applied command appended as it is applied, flushed at once or at most
//! every `journal_interval`, so a killed run still replays), `summary.json` on close, the Fig. 7
//! plots of an escort manoeuvre, and the Rerun telemetry of the same rows and events.
//!
//! A folder that holds the outputs of an earlier run has those files removed first, so nothing
//! stale (another manoeuvre's plots) is left beside the new run; other files are left alone.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, anyhow};
use tugsim_sim::manoeuvre::{ManoeuvreSpec, SummaryValue};
use tugsim_sim::run::Run;
use tugsim_sim::scenario::Scenario;

use crate::output::{CsvStream, EventLog, JournalLog, RunRecord, write_summary};
use crate::telemetry::Telemetry;
use crate::telemetry_bridge::telemetry_frame;

/// CSV lines are flushed at least this often in simulated time [s].
const FLUSH_INTERVAL_S: f64 = 60.0;

/// The outputs of one run, open while it runs.
pub struct RunFolder {
    out_dir: PathBuf,
    record: RunRecord,
    csv: Option<CsvStream>,
    log: EventLog,
    journal: JournalLog,
    values: Vec<f64>,
    journal_written: usize,
    journal_written_at: Instant,
    journal_interval: Duration,
    manoeuvre: Option<ManoeuvreSpec>,
}

impl RunFolder {
    /// Creates the folder and its files, writes `run.json` and the row at the current step.
    pub fn open(
        run: &Run,
        scenario: &Scenario,
        out_dir: &Path,
        record: RunRecord,
        journal_interval: Duration,
        telemetry: &mut Option<Telemetry>,
    ) -> Result<Self> {
        std::fs::create_dir_all(out_dir).with_context(|| format!("cannot create {}", out_dir.display()))?;
        clear_previous_outputs(out_dir)?;
        let header = run.world.channel_names();
        let csv = CsvStream::create(&out_dir.join("timeseries.csv"), &header, FLUSH_INTERVAL_S)?;
        let log = EventLog::create(&out_dir.join("events.log"))?;
        let journal = JournalLog::create(&out_dir.join("journal.jsonl"))?;
        let mut folder = Self {
            out_dir: out_dir.to_path_buf(),
            record,
            csv: Some(csv),
            log,
            journal,
            values: Vec::with_capacity(header.len()),
            journal_written: 0,
            journal_written_at: Instant::now(),
            journal_interval,
            manoeuvre: scenario.manoeuvre.clone(),
        };
        folder.write_record(run, false)?;
        folder.write_row(run, telemetry)?;
        Ok(folder)
    }

    /// The folder.
    pub fn out_dir(&self) -> &Path {
        &self.out_dir
    }

    /// The values of the last row written (`t_s` first, the CSV header's order).
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Writes a line to `events.log` (an exercise's trigger).
    pub fn log_line(&mut self, t_s: f64, message: &str) -> Result<()> {
        self.log.line(t_s, message)
    }

    /// True once closed.
    pub fn is_closed(&self) -> bool {
        self.csv.is_none()
    }

    /// Writes `run.json` whole; the journal in it only when `closing` (it is complete then).
    fn write_record(&mut self, run: &Run, closing: bool) -> Result<()> {
        let journal = if closing { run.world.journal() } else { &[] };
        // Indented to the journal's entries, one entry a line (10⁵ commands stay readable and
        // about half the size of fully indented JSON).
        let text = crate::json_outline::to_string_outline(&self.record.view(journal, closing), 2)? + "\n";
        crate::files::write_atomic(&self.out_dir.join("run.json"), text.as_bytes())
    }

    /// Appends the commands applied since the last call to `journal.jsonl`.
    fn append_journal(&mut self, run: &Run, flush_now: bool) -> Result<()> {
        let journal = run.world.journal();
        if journal.len() > self.journal_written {
            self.journal.append(&journal[self.journal_written..])?;
            self.journal_written = journal.len();
        }
        if flush_now || self.journal_written_at.elapsed() >= self.journal_interval {
            // The event log goes out with the journal (at most every `journal_interval`).
            self.log.flush()?;
            self.journal.flush()?;
            self.journal_written_at = Instant::now();
        }
        Ok(())
    }

    fn write_row(&mut self, run: &Run, telemetry: &mut Option<Telemetry>) -> Result<()> {
        run.world.channel_values(&mut self.values);
        if let Some(csv) = &mut self.csv {
            csv.row(run.world.time_s(), &self.values)?;
        }
        if let Some(t) = telemetry {
            t.log(&telemetry_frame(&run.world)).map_err(|e| anyhow!("telemetry: {e}"))?;
        }
        Ok(())
    }

    /// The outputs of the step just taken: its events (also passed to `on_event`), the journal,
    /// and the row when one is due.
    pub fn after_step(&mut self, run: &mut Run, telemetry: &mut Option<Telemetry>, mut on_event: impl FnMut(f64, &str)) -> Result<()> {
        if self.is_closed() {
            return Ok(());
        }
        let events = run.world.drain_events();
        let logged = !events.is_empty();
        for e in events {
            self.log.line(e.time_s, &e.message)?;
            if let Some(t) = telemetry {
                t.log_event(e.time_s, &e.message).map_err(|e| anyhow!("telemetry: {e}"))?;
            }
            on_event(e.time_s, &e.message);
        }
        if run.world.journal().len() != self.journal_written || (logged && self.journal_written_at.elapsed() >= self.journal_interval) {
            self.append_journal(run, false)?;
        }
        if run.output_due() {
            self.write_row(run, telemetry)?;
        }
        Ok(())
    }

    /// Closes the outputs (once): the journal (with the stop step if the scenario did not run to
    /// its end), the rest of the CSV, the summary (with `error` if given) and the escort plots.
    pub fn close(&mut self, run: &Run, error: Option<&str>) -> Result<()> {
        let Some(csv) = self.csv.take() else { return Ok(()) };
        self.record.stop_step = (!run.done()).then(|| run.world.step_index());
        // Everything that can be kept is written even if one part fails (a full disk), and the
        // summary says what failed.
        let log = self.log.flush();
        let journal = self.append_journal(run, true);
        let record = self.write_record(run, true);
        let rows = csv.finish();
        let failed = [log, journal, record, rows].into_iter().find_map(Result::err);
        let mut summary = run.summary();
        if let Some(e) = error.map(str::to_string).or_else(|| failed.as_ref().map(|e| format!("{e:#}"))) {
            summary.push(("error".into(), SummaryValue::Text(e)));
        }
        write_summary(&self.out_dir.join("summary.json"), &summary)?;
        if let Some(e) = failed {
            return Err(e);
        }
        if let Some(ManoeuvreSpec::EscortFailure { vessel, tug, line, .. }) = &self.manoeuvre {
            let lpp = run.world.vessel_index(vessel).map_or(1.0, |i| run.world.vessels()[i].length_m());
            crate::escort_plots::escort_failure_plots(&self.out_dir, vessel, tug, line, lpp)?;
        }
        Ok(())
    }

    /// Abandons the outputs after a write failure: nothing more is written.
    pub fn abandon(&mut self) {
        self.csv = None;
    }
}

/// Files a run writes into its folder (besides the escort plots `fig7*.png` and `replay/`).
pub const RUN_OUTPUTS: &[&str] = &["timeseries.csv", "summary.json", "run.json", "journal.jsonl", "events.log"];

/// Files an exercise run adds (removed with the others, so no earlier verdict is left beside a
/// new run).
pub const EXERCISE_OUTPUTS: &[&str] = &["exercise.json", "assessment.json", "overrides.json", "report.html"];

/// Removes the outputs of an earlier run from `dir` (only when it holds a run record, so an
/// unrelated folder is never touched beyond the files this run will write anyway).
fn clear_previous_outputs(dir: &Path) -> Result<()> {
    if !dir.join("run.json").exists() {
        return Ok(());
    }
    let entries = std::fs::read_dir(dir).with_context(|| format!("cannot read {}", dir.display()))?;
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        let plot = name.starts_with("fig7") && name.ends_with(".png");
        if RUN_OUTPUTS.contains(&name.as_str()) || EXERCISE_OUTPUTS.contains(&name.as_str()) || plot {
            std::fs::remove_file(e.path()).with_context(|| format!("cannot remove the earlier run's {}", e.path().display()))?;
        }
    }
    Ok(())
}
