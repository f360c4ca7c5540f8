//! A run folder being written, shared by the headless runner and the trainer's physics thread:
//! `timeseries.csv` (a row at step 0 and at every output interval), `events.log`, `run.json`
//! (scenario and command journal, rewritten when the journal has grown — at once, or at most
//! every `journal_interval` — and on close, with the step the run stopped at when it stopped
//! before the scenario's end), `summary.json` on close, the Fig. 7 plots of an escort
//! manoeuvre, and the Rerun telemetry of the same rows and events.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, anyhow};
use tugsim_sim::manoeuvre::{ManoeuvreSpec, SummaryValue};
use tugsim_sim::run::Run;
use tugsim_sim::scenario::Scenario;

use crate::output::{CsvStream, EventLog, RunRecord, write_summary};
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
        let header = run.world.channel_names();
        let csv = CsvStream::create(&out_dir.join("timeseries.csv"), &header, FLUSH_INTERVAL_S)?;
        let log = EventLog::create(&out_dir.join("events.log"))?;
        let mut folder = Self {
            out_dir: out_dir.to_path_buf(),
            record,
            csv: Some(csv),
            log,
            values: Vec::with_capacity(header.len()),
            journal_written: 0,
            journal_written_at: Instant::now(),
            journal_interval,
            manoeuvre: scenario.manoeuvre.clone(),
        };
        folder.write_record(run)?;
        folder.write_row(run, telemetry)?;
        Ok(folder)
    }

    /// The folder.
    pub fn out_dir(&self) -> &Path {
        &self.out_dir
    }

    /// True once closed.
    pub fn is_closed(&self) -> bool {
        self.csv.is_none()
    }

    fn write_record(&mut self, run: &Run) -> Result<()> {
        self.record.journal.clear();
        self.record.journal.extend_from_slice(run.world.journal());
        let text = serde_json::to_string_pretty(&self.record)?;
        std::fs::write(self.out_dir.join("run.json"), text).context("cannot write run.json")?;
        self.journal_written = self.record.journal.len();
        self.journal_written_at = Instant::now();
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
        for e in run.world.drain_events() {
            self.log.line(e.time_s, &e.message)?;
            if let Some(t) = telemetry {
                t.log_event(e.time_s, &e.message).map_err(|e| anyhow!("telemetry: {e}"))?;
            }
            on_event(e.time_s, &e.message);
        }
        let grown = run.world.journal().len() != self.journal_written;
        if grown && self.journal_written_at.elapsed() >= self.journal_interval {
            self.write_record(run)?;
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
        self.write_record(run)?;
        csv.finish()?;
        let mut summary = run.summary();
        if let Some(e) = error {
            summary.push(("error".into(), SummaryValue::Text(e.to_string())));
        }
        write_summary(&self.out_dir.join("summary.json"), &summary)?;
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
