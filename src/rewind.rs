//! `tugsim rewind RUN_DIR --at T_S --out DIR [--then keep|drop]`: a new run that branches from a
//! recorded one at a moment. The world at step k = round(T / dt) is rebuilt bit for bit by
//! replaying the recorded journal from the start (the model is deterministic; a replay runs at
//! thousands of times real time, so 30 minutes take about a second); from there it continues
//! with the original's later commands (`keep`: the outputs equal the original's) or with none
//! (`drop`: a trainee takes control here). The new folder's `run.json` records where it branched
//! (`branch_of: {run, step}`) and holds every command the branch applied, so the branch replays
//! on its own, and so does a branch of a branch. An exercise attempt (`exercise.json`) stays an
//! attempt: the branch gets its own `exercise.json` with the parent, its `assessment.json` and
//! `report.html` (with the comparison to its parent), and is recorded in the records database.

use std::path::Path;
use std::process::ExitCode;

use anyhow::{Context, Result, anyhow, bail};
use tugsim_sim::run::Run;

use crate::exercise::assessment::BranchOf;
use crate::exercise::runner::{AttemptInfo, assess_folder, now_utc};
use crate::headless::{TelemetryOptions, drive, load, read_record};

/// What the branch does after the rewind point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Then {
    /// The original run's later commands.
    Keep,
    /// No command after the rewind point.
    Drop,
}

/// Branches `run_dir` at `at_s` into `out`.
pub fn rewind(run_dir: &Path, at_s: f64, out: &Path, then: Then, db: Option<&Path>) -> Result<ExitCode> {
    let record = read_record(run_dir)?;
    let scenario = load(Path::new(&record.scenario))?;
    if !(at_s.is_finite() && at_s >= 0.0) {
        bail!("--at {at_s}: expected a time ≥ 0 in seconds");
    }
    let step = (at_s / scenario.dt_s).round() as u64;
    let last = record.stop_step.unwrap_or_else(|| scenario.total_steps());
    if step > last {
        bail!("--at {at_s}: the run {} ends at t = {:.2} s (step {last})", run_dir.display(), last as f64 * scenario.dt_s);
    }
    if crate::files::same_file(run_dir, out) {
        bail!("the branch's folder {} is the run being rewound: give another --out", out.display());
    }
    // Commands stamped at the rewind step are applied at its start, after the moment shown.
    let journal: Vec<_> = match then {
        Then::Keep => record.journal.clone(),
        Then::Drop => record.journal.iter().filter(|c| c.step < step).cloned().collect(),
    };
    let run = Run::replay(&scenario, &journal).map_err(|e| anyhow!("{}: {e}", record.scenario))?;
    let parent = std::fs::canonicalize(run_dir).unwrap_or_else(|_| run_dir.to_path_buf()).display().to_string();
    let branch_of = BranchOf { run: parent, step };
    let branch = crate::output::RunRecord {
        journal: Vec::new(),
        closed: false,
        format: crate::output::RUN_FORMAT.into(),
        stop_step: match then {
            Then::Keep => record.stop_step,
            Then::Drop => None,
        },
        branch_of: Some(branch_of.clone()),
        ..record
    };
    let code = drive(run, out, branch, &scenario, &TelemetryOptions::default(), false, &mut |_, _| Ok(()))?;
    let attempt = run_dir.join("exercise.json");
    if attempt.exists() {
        let text = crate::files::read_input(&attempt)?;
        let parent: AttemptInfo =
            serde_json::from_str(&text).with_context(|| format!("{}: not an exercise attempt record", attempt.display()))?;
        let info = AttemptInfo { branch_of: Some(branch_of), started_utc: now_utc(), ..parent };
        crate::files::write_atomic(&out.join("exercise.json"), serde_json::to_string_pretty(&info)?.as_bytes())?;
        let ex = crate::exercise::runner::load(Path::new(&info.exercise_file))?;
        let mut a = assess_folder(&ex, out)?;
        // A retake is an attempt like any other: recorded (linked to its parent) and reported.
        crate::exercise::runner::file_attempt(out, &mut a, db)?;
    }
    println!(
        "branched {} at t = {:.2} s (step {step}), then {}: outputs in {}",
        run_dir.display(),
        step as f64 * scenario.dt_s,
        match then {
            Then::Keep => "the original's commands",
            Then::Drop => "no commands",
        },
        out.display()
    );
    Ok(code)
}
