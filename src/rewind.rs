//! `tugsim rewind RUN_DIR --at T_S --out DIR [--then keep|drop]`: a new run that branches from a
//! recorded one at a moment. The world at step k = round(T / dt) is rebuilt bit for bit by
//! replaying the recorded journal from the start (the model is deterministic; a replay runs at
//! thousands of times real time, so 30 minutes take about a second); from there it continues
//! with the original's later commands (`keep`: the outputs equal the original's) or with none
//! (`drop`: a trainee takes control here; the scenario's events and the exercise's triggers due
//! later are re-armed, see [`crate::branch`]). The new folder's `run.json` records where it branched
//! (`branch_of: {run, step}`) and holds every command the branch applied, so the branch replays
//! on its own, and so does a branch of a branch. An exercise attempt (`exercise.json`) stays an
//! attempt: the branch gets its own `exercise.json` with the parent, its `assessment.json` and
//! `report.html` (with the comparison to its parent), and is recorded in the records database.

use std::path::Path;
use std::process::ExitCode;

use anyhow::{Result, bail};

pub use crate::branch::Then;
use crate::branch::{branch, step_at};
use crate::exercise::runner::file_attempt;
use crate::headless::{TelemetryOptions, drive};

/// Branches `run_dir` at `at_s` into `out`.
pub fn rewind(run_dir: &Path, at_s: f64, out: &Path, then: Then, db: Option<&Path>) -> Result<ExitCode> {
    let step = step_at(run_dir, at_s)?;
    if crate::files::same_file(run_dir, out) {
        bail!("the branch's folder {} is the run being rewound: give another --out", out.display());
    }
    let b = branch(run_dir, step, then)?;
    let dt = b.scenario.dt_s;
    let mut driver = b.driver;
    let code = drive(b.run, out, b.record, &b.scenario, &TelemetryOptions::default(), false, &mut |run, folder| match &mut driver {
        Some(d) => d.after_step(run, folder),
        None => Ok(()),
    })?;
    if let Some(d) = &driver {
        // A retake is an attempt like any other: assessed, recorded (linked to its parent) and
        // reported.
        let mut a = d.finish(out)?;
        file_attempt(out, &mut a, db)?;
    }
    println!(
        "branched {} at t = {:.2} s (step {step}), then {}: outputs in {}",
        run_dir.display(),
        step as f64 * dt,
        match then {
            Then::Keep => "the original's commands",
            Then::Drop => "no commands",
        },
        out.display()
    );
    Ok(code)
}
