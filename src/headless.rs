//! The headless runner: a scenario in fast time, outputs streamed to a run folder.
//!
//! Folder contents: `timeseries.csv` (one row per output interval, header with units in the
//! names), `summary.json` (run and manoeuvre quantities), `run.json` (scenario, input files with
//! their hashes, and on close the command journal, for `tugsim replay`), `journal.jsonl` (the
//! journal appended as it grows), `events.log`. Ctrl-C (or SIGTERM) stops the run cleanly:
//! everything written so far is kept and the summary says `"completed": false`. A simulation
//! error or a write error (a full disk) also closes the folder with what can be kept and an
//! `error` in the summary.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use anyhow::{Context, Result, bail};
use tugsim_sim::run::Run;
use tugsim_sim::scenario::{Scenario, read_scenario};

use crate::output::RunRecord;
use crate::run_folder::RunFolder;
use crate::telemetry::{Sink, Telemetry};

/// `journal.jsonl` is flushed at most this often while commands are applied (a kill loses at
/// most this much wall time of journal; every flush is a write to disk).
const JOURNAL_FLUSH_INTERVAL: Duration = Duration::from_millis(50);

/// Where a run's telemetry goes (Rerun, NMEA 0183).
#[derive(Clone, Debug, Default)]
pub struct TelemetryOptions {
    /// Record to this `.rrd` file.
    pub record: Option<PathBuf>,
    /// Stream to a live viewer (connect to a running one, or spawn `rerun`).
    pub viewer: bool,
    /// NMEA 0183 output over UDP (none by default).
    pub nmea: crate::nmea::NmeaArgs,
}

impl TelemetryOptions {
    /// Starts the telemetry, or nothing if no sink was asked for.
    pub fn start(&self) -> Result<Option<Telemetry>> {
        let mut sinks = Vec::new();
        if let Some(p) = &self.record {
            sinks.push(Sink::File(p.clone()));
        }
        if self.viewer {
            sinks.push(Sink::Viewer);
        }
        if sinks.is_empty() {
            return Ok(None);
        }
        Ok(Some(Telemetry::start("tugsim", &sinks).map_err(|e| anyhow::anyhow!("{e}"))?))
    }
}

/// Reads a scenario or returns every problem as one error.
pub fn load(path: &Path) -> Result<Scenario> {
    read_scenario(path).map_err(|p| anyhow::anyhow!("{p}"))
}

fn interrupt_flag() -> Arc<AtomicBool> {
    crate::files::interrupt_flag()
}

/// Runs a scenario headless into `out_dir`.
pub fn run_scenario(path: &Path, out_dir: &Path, telemetry: &TelemetryOptions) -> Result<ExitCode> {
    start_run(path, out_dir, telemetry, true)
}

/// As [`run_scenario`], without the closing line on stdout (for tools that time runs).
pub fn run_scenario_quietly(path: &Path, out_dir: &Path, telemetry: &TelemetryOptions) -> Result<ExitCode> {
    start_run(path, out_dir, telemetry, false)
}

fn start_run(path: &Path, out_dir: &Path, telemetry: &TelemetryOptions, announce: bool) -> Result<ExitCode> {
    let scenario = load(path)?;
    let run = Run::new(&scenario).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    let record = RunRecord::for_scenario(path)?;
    drive(run, out_dir, record, &scenario, telemetry, announce, &mut |_, _| Ok(()))
}

/// Reads a run folder's record and its journal, refusing what would not replay faithfully: an
/// unknown format, an input file that changed or is gone, a journal entry out of range.
pub fn read_record(run_dir: &Path) -> Result<RunRecord> {
    let rec_path = run_dir.join("run.json");
    let text = crate::files::read_input(&rec_path)?;
    let mut record: RunRecord =
        serde_json::from_str(&text).with_context(|| format!("{} is not a tugsim run record", rec_path.display()))?;
    if !crate::output::RUN_FORMATS_READ.contains(&record.format.as_str()) {
        bail!(
            "{}: format \"{}\" is not one this version reads ({})",
            rec_path.display(),
            record.format,
            crate::output::RUN_FORMATS_READ.join(", ")
        );
    }
    let path = PathBuf::from(&record.scenario);
    let current = crate::files::read_input(&path).with_context(|| format!("cannot read the run's scenario {}", path.display()))?;
    if current != record.scenario_text {
        bail!("the scenario {} changed since the run was recorded; a replay would not be faithful", path.display());
    }
    if let Some(why) = crate::provenance::changed_input(&record.inputs) {
        bail!("{why}; a replay would not be faithful");
    }
    let journal_path = run_dir.join("journal.jsonl");
    if !record.closed && journal_path.exists() {
        // The run did not close (killed): its journal is what was appended.
        record.journal = crate::output::JournalLog::read(&journal_path)?;
    }
    for (i, c) in record.journal.iter().enumerate() {
        if let Err(e) = c.command.validate() {
            bail!("{}: journal entry {} ({}): {e}", rec_path.display(), i + 1, c.command.describe());
        }
    }
    Ok(record)
}

/// Replays a run folder written by `run`, into `<run>/replay` (or `out_dir`).
pub fn replay(run_dir: &Path, out_dir: Option<&Path>, telemetry: &TelemetryOptions) -> Result<ExitCode> {
    let record = read_record(run_dir)?;
    let path = PathBuf::from(&record.scenario);
    let scenario = load(&path)?;
    let run = Run::replay(&scenario, &record.journal).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    let out = out_dir.map_or_else(|| run_dir.join("replay"), Path::to_path_buf);
    // The replay writes its own record: the same scenario, and the journal as it is applied again.
    let record = RunRecord { journal: Vec::new(), closed: false, format: crate::output::RUN_FORMAT.into(), ..record };
    drive(run, &out, record, &scenario, telemetry, true, &mut |_, _| Ok(()))
}

/// What a driver does after each step's outputs (an exercise's triggers): it may submit
/// commands and write to the folder's event log.
pub type StepHook<'a> = dyn FnMut(&mut Run, &mut RunFolder) -> Result<()> + 'a;

/// Runs to the end (or the record's stop step, or an interruption) writing the folder; `hook`
/// after every step.
pub fn drive(
    mut run: Run,
    out_dir: &Path,
    record: RunRecord,
    scenario: &Scenario,
    telemetry: &TelemetryOptions,
    announce: bool,
    hook: &mut StepHook<'_>,
) -> Result<ExitCode> {
    let stop_at = record.stop_step;
    let mut rerun = telemetry.start()?;
    let mut nmea = crate::nmea::NmeaOutput::open(&telemetry.nmea, scenario, &run.world, true)?;
    let stop = interrupt_flag();
    let mut folder = RunFolder::open(&run, scenario, out_dir, record, JOURNAL_FLUSH_INTERVAL, &mut rerun)?;
    if let Some(n) = &mut nmea {
        if announce {
            println!("{}", n.describe());
        }
        n.after_step(&run.world);
    }
    let mut failure = None;
    while !run.done() && stop_at.is_none_or(|s| run.world.step_index() < s) {
        if stop.load(Ordering::Relaxed) {
            break;
        }
        if let Err(e) = run.step() {
            failure = Some(e.to_string());
            break;
        }
        if let Err(e) = folder.after_step(&mut run, &mut rerun, |_, _| {}).and_then(|()| hook(&mut run, &mut folder)) {
            // Keep what can be kept: the rows so far and a summary saying why it stopped.
            let msg = format!("{e:#}");
            let _ = folder.close(&run, Some(&msg));
            return Err(e.context(format!("{}: the run stopped at t = {:.1} s", scenario.name, run.world.time_s())));
        }
        if let Some(n) = &mut nmea {
            n.after_step(&run.world);
        }
    }
    folder.close(&run, failure.as_deref())?;
    if let Some(t) = rerun {
        t.finish().map_err(|e| anyhow::anyhow!("{e}"))?;
    }
    if let Some(e) = failure {
        bail!("{}: the simulation stopped: {e}", scenario.name);
    }
    if stop.load(Ordering::Relaxed) {
        eprintln!("interrupted at t = {:.1} s; outputs so far are in {}", run.world.time_s(), out_dir.display());
        return Ok(ExitCode::from(130));
    }
    if announce {
        println!(
            "{}: {:.1} s simulated in {} steps; outputs in {}",
            scenario.name,
            run.world.time_s(),
            run.world.step_index(),
            out_dir.display()
        );
    }
    Ok(ExitCode::SUCCESS)
}
