//! A run that branches from a recorded one at a step: the world there is rebuilt bit for bit by
//! replaying the parent's journal from the start (the model is deterministic), and the run goes
//! on from there. Shared by `tugsim rewind` (headless) and the trainer's "take control here".
//!
//! * [`Then::Keep`]: every command of the parent, before and after the step (the outputs equal
//!   the parent's).
//! * [`Then::Drop`]: the parent's commands before the step only; what comes after is the
//!   trainee's. What is not the trainee's is **re-armed**: the scenario's own scripted events
//!   due at or after the step, and, for an exercise attempt, the exercise's triggers
//!   (fixed, random-window and condition triggers, with the same seed, so a fault the parent
//!   met at t = 412 s comes at 412 s again). The demonstration controller (`--autopilot`) is
//!   not re-armed: the trainee has taken control. Commands stamped at the branch step itself
//!   apply at its start, after the moment shown, so they belong to what comes after.
//!
//! The branch's `run.json` holds every command it applied (`branch_of: {run, step}` says where
//! it came from), so it replays on its own, and a branch of a branch does too.

use std::path::Path;

use anyhow::{Context, Result, anyhow, bail};
use tugsim_sim::run::Run;
use tugsim_sim::scenario::Scenario;

use crate::exercise::assessment::BranchOf;
use crate::exercise::driver::ExerciseDriver;
use crate::exercise::runner::{AttemptInfo, now_utc};
use crate::headless::{load, read_record};
use crate::output::RunRecord;

/// What the branch does after the branch step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Then {
    /// The original run's later commands.
    Keep,
    /// No trainee command after the branch step (the exercise's triggers re-armed).
    Drop,
}

/// A branch ready to run from step 0 (its first `step` steps reproduce the parent's).
pub struct Branch {
    /// The scenario.
    pub scenario: Scenario,
    /// The branch's record (no journal yet; `branch_of` set).
    pub record: RunRecord,
    /// The run at step 0 with the commands it will apply.
    pub run: Run,
    /// Where it branched.
    pub of: BranchOf,
    /// The exercise riding on the branch (an exercise attempt's parent): its driver, set on
    /// [`Self::run`].
    pub driver: Option<ExerciseDriver>,
}

impl Branch {
    /// The branch step.
    pub fn step(&self) -> u64 {
        self.of.step
    }
}

/// The step nearest `at_s` in a run folder, checked against where the run ends.
pub fn step_at(run_dir: &Path, at_s: f64) -> Result<u64> {
    let record = read_record(run_dir)?;
    let scenario = load(Path::new(&record.scenario))?;
    if !(at_s.is_finite() && at_s >= 0.0) {
        bail!("--at {at_s}: expected a time ≥ 0 in seconds");
    }
    let step = scenario.step_of(at_s);
    let last = record.stop_step.unwrap_or_else(|| scenario.total_steps());
    if step > last {
        bail!("--at {at_s}: the run {} ends at t = {:.2} s (step {last})", run_dir.display(), last as f64 * scenario.dt_s);
    }
    Ok(step)
}

/// Prepares the branch of `run_dir` at `step`.
pub fn branch(run_dir: &Path, step: u64, then: Then) -> Result<Branch> {
    let record = read_record(run_dir)?;
    let scenario = load(Path::new(&record.scenario))?;
    let last = record.stop_step.unwrap_or_else(|| scenario.total_steps());
    if step > last {
        bail!("step {step}: the run {} ends at step {last}", run_dir.display());
    }
    let journal: Vec<_> = match then {
        Then::Keep => record.journal.clone(),
        Then::Drop => record.journal.iter().filter(|c| c.step < step).cloned().collect(),
    };
    let mut run = Run::replay(&scenario, &journal).map_err(|e| anyhow!("{}: {e}", record.scenario))?;
    if then == Then::Drop {
        for e in scenario.events.iter().filter(|e| scenario.step_of(e.t_s) >= step) {
            run.world.submit(scenario.step_of(e.t_s), e.command.clone());
        }
    }
    let parent = std::fs::canonicalize(run_dir).unwrap_or_else(|_| run_dir.to_path_buf()).display().to_string();
    let of = BranchOf { run: parent, step };
    let driver = match read_attempt(run_dir)? {
        None => None,
        Some(info) => {
            let ex = crate::exercise::runner::load(Path::new(&info.exercise_file))?;
            let (submit_from, autopilot) = match then {
                // Every command is in the journal already: the driver only logs the triggers.
                Then::Keep => (u64::MAX, info.autopilot),
                Then::Drop => (step, false),
            };
            let info = AttemptInfo { branch_of: Some(of.clone()), started_utc: now_utc(), autopilot, ..info };
            Some(ExerciseDriver::resume(ex, &mut run, info, submit_from)?)
        }
    };
    let record = RunRecord {
        journal: Vec::new(),
        closed: false,
        format: crate::output::RUN_FORMAT.into(),
        stop_step: match then {
            Then::Keep => record.stop_step,
            Then::Drop => None,
        },
        branch_of: Some(of.clone()),
        ..record
    };
    Ok(Branch { scenario, record, run, of, driver })
}

/// The folder's `exercise.json`, if it is an exercise attempt.
pub fn read_attempt(run_dir: &Path) -> Result<Option<AttemptInfo>> {
    let path = run_dir.join("exercise.json");
    if !path.exists() {
        return Ok(None);
    }
    let text = crate::files::read_input(&path)?;
    let info = serde_json::from_str(&text).with_context(|| format!("{}: not an exercise attempt record", path.display()))?;
    Ok(Some(info))
}
