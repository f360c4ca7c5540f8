//! An exercise riding on a run, shared by the headless runner and the trainer's physics
//! thread: schedules the fixed and window triggers' commands (and the demonstration's), tests
//! the condition triggers on each recorded row, logs each trigger in `events.log`, keeps the rows
//! and events the criteria read, evaluates them live (for the trainer's panel: met, close to the
//! limit, broken with the time) and, when the run closes, writes `exercise.json` and the
//! assessment from the folder's records.

use std::path::Path;

use anyhow::Result;
use tugsim_sim::command::Command;
use tugsim_sim::run::Run;

use super::assessment::{Assessment, sha256_hex, trigger_message};
use super::criteria::{Outcome, evaluate};
use super::file::Exercise;
use super::runner::{AttemptInfo, assess_folder, now_utc, write_assessment};
use super::series::{Series, needed_channels};
use super::triggers::TriggerClock;
use crate::run_folder::RunFolder;

/// The exercise side of a run.
pub struct ExerciseDriver {
    /// The exercise.
    pub exercise: Exercise,
    autopilot: bool,
    clock: TriggerClock,
    series: Series,
    index: Vec<usize>,
    logged: Vec<bool>,
    info: AttemptInfo,
    /// Commands for earlier steps are not submitted (a branch has them in its journal).
    submit_from: u64,
}

impl ExerciseDriver {
    /// Sets an exercise on a fresh run (step 0): its planned commands are submitted now.
    pub fn start(exercise: Exercise, run: &mut Run, trainee: Option<String>, autopilot: bool) -> Result<Self> {
        let info = AttemptInfo {
            exercise_file: std::fs::canonicalize(&exercise.file).unwrap_or_else(|_| exercise.file.clone()).display().to_string(),
            exercise_sha256: sha256_hex(&exercise.text),
            trainee,
            started_utc: now_utc(),
            autopilot,
            branch_of: None,
        };
        Self::resume(exercise, run, info, 0)
    }

    /// Sets an exercise on a run at step 0 that will replay a recorded prefix (a branch): the
    /// triggers are followed from the start, but only the commands due at `submit_from` or later
    /// are submitted (the earlier ones are in the replayed journal). `u64::MAX` submits nothing
    /// and only logs the triggers (a branch that keeps every recorded command).
    pub fn resume(exercise: Exercise, run: &mut Run, info: AttemptInfo, submit_from: u64) -> Result<Self> {
        let dt = exercise.scenario.dt_s;
        let clock = TriggerClock::new(&exercise, dt);
        let header = run.world.channel_names();
        let (series, index) = Series::new(needed_channels(&exercise), &header)?;
        let autopilot = info.autopilot;
        let d = Self { logged: vec![false; exercise.triggers.len()], exercise, autopilot, clock, series, index, info, submit_from };
        d.schedule_planned(run);
        Ok(d)
    }

    fn submit(&self, run: &mut Run, step: u64, command: Command) {
        if step >= self.submit_from {
            run.world.submit(step, command);
        }
    }

    fn step_of(&self, t: f64) -> u64 {
        (t / self.exercise.scenario.dt_s).round().max(0.0) as u64
    }

    /// Fixed and window triggers' commands, and the demonstration's at the start or after them.
    fn schedule_planned(&self, run: &mut Run) {
        let ex = &self.exercise;
        for (k, trig) in ex.triggers.iter().enumerate() {
            if let Some(t) = self.clock.planned(k) {
                for (after, c) in &trig.commands {
                    self.submit(run, self.step_of(t + after), c.clone());
                }
            }
        }
        if self.autopilot {
            for a in &ex.autopilot {
                let base = match &a.after_trigger {
                    None => Some(0.0),
                    Some(id) => ex.triggers.iter().position(|t| &t.id == id).and_then(|k| self.clock.planned(k)),
                };
                if let Some(t) = base {
                    self.submit(run, self.step_of(t + a.after_s), a.command.clone());
                }
            }
        }
    }

    /// The commands a condition trigger gives when it fires (its own, and the demonstration's
    /// that wait for it), with their delays.
    fn fired_commands(&self, k: usize) -> Vec<(f64, Command)> {
        let trig = &self.exercise.triggers[k];
        let mut out = trig.commands.clone();
        if self.autopilot {
            let waiting = self.exercise.autopilot.iter().filter(|a| a.after_trigger.as_deref() == Some(trig.id.as_str()));
            out.extend(waiting.map(|a| (a.after_s, a.command.clone())));
        }
        out
    }

    /// After a step's outputs: the row (if one was written), condition triggers, trigger notes.
    pub fn after_step(&mut self, run: &mut Run, folder: &mut RunFolder) -> Result<()> {
        if run.output_due() {
            self.series.push_row(&self.index, folder.values());
            for k in self.clock.on_row(&self.exercise, &self.series) {
                let now = run.world.step_index();
                for (after, c) in self.fired_commands(k) {
                    let at = now + self.step_of(after);
                    self.submit(run, at, c);
                }
            }
        }
        let t = run.world.time_s();
        for (k, fired) in self.clock.fired_by(t).iter().enumerate() {
            if let (Some(at), false) = (fired, self.logged[k]) {
                self.logged[k] = true;
                let trig = &self.exercise.triggers[k];
                let message = trigger_message(&trig.id, &trig.description);
                folder.log_line(*at, &message)?;
                self.series.push_event(*at, &message);
            }
        }
        Ok(())
    }

    /// An event of the run (as logged), for the live evaluation.
    pub fn on_event(&mut self, t: f64, message: &str) {
        self.series.push_event(t, message);
    }

    /// The criteria as they stand now (the same evaluation as the assessment's, over the rows so
    /// far).
    pub fn live(&self) -> Vec<Outcome> {
        let now = self.series.t.last().copied().unwrap_or(0.0);
        let fired = self.clock.fired_by(now);
        let ids: Vec<&str> = self.exercise.triggers.iter().map(|t| t.id.as_str()).collect();
        self.exercise.criteria.iter().map(|c| evaluate(c, &self.series, &fired, &ids)).collect()
    }

    /// After the run folder is closed: `exercise.json` and `assessment.json`.
    pub fn finish(&self, out_dir: &Path) -> Result<Assessment> {
        crate::files::write_atomic(&out_dir.join("exercise.json"), serde_json::to_string_pretty(&self.info)?.as_bytes())?;
        let a = assess_folder(&self.exercise, out_dir)?;
        write_assessment(out_dir, &a)?;
        Ok(a)
    }
}
