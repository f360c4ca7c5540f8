//! A recorded run on one timeline: the state at any step, for the debrief's scrubber.
//!
//! **How scrubbing is made instant: world snapshots at an interval, then the journal replayed
//! from the nearest one.** Opening the timeline replays the run once from its journal (bit for
//! bit what the run did: the model is deterministic) and keeps a copy of the whole [`Run`] and of
//! the display's [`History`] (tracks, trends) every [`KEYFRAME_INTERVAL_S`] of sim time. Showing
//! step k restores the keyframe at or before k and steps forward at most one interval (500
//! steps at dt = 0.02 s, a few milliseconds); playing forward steps on from the state shown.
//!
//! Why not store what the display needs: the 3D scene, every instrument and "take control
//! here" need the full state (line shape, rpm, azimuths, winch, fender loads, controller
//! states), which is the world itself; the CSV holds only the channels. Snapshots of the world
//! give every display exactly what it showed live, and the state a branch starts from, with
//! one mechanism. Memory: one world and one history per keyframe (a 30-minute run: 180
//! keyframes).

use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow};
use tugsim_sim::run::Run;
use tugsim_sim::scenario::Scenario;
use tugsim_ui::{LogKind, LogLine};

use crate::exercise::assessment::{Assessment, event_kind};
use crate::headless::{load, read_record};
use crate::output::RunRecord;
use crate::trainer::snapshot::{EVENT_TAIL, Snapshot};
use crate::trainer::view::History;

/// Sim time between keyframes [s].
pub const KEYFRAME_INTERVAL_S: f64 = 10.0;
/// Sim time between the history's observations while replaying [s] (the trend interval's
/// fifth, as a live trainer at 10 frames per second observes at least).
pub const OBSERVE_INTERVAL_S: f64 = 0.1;

/// The run and what the display remembered, at one step.
#[derive(Clone)]
struct State {
    run: Run,
    history: History,
}

/// A recorded run, ready to show at any step.
pub struct Timeline {
    /// The run folder.
    pub run_dir: PathBuf,
    /// Its record.
    pub record: RunRecord,
    /// Its scenario.
    pub scenario: Scenario,
    /// The last step recorded.
    pub last_step: u64,
    /// The run reached the scenario's end.
    pub completed: bool,
    /// `events.log`, in order.
    pub events: Vec<(f64, String)>,
    /// `assessment.json`, for an exercise attempt.
    pub assessment: Option<Assessment>,
    keyframes: Vec<State>,
    every: u64,
    observe_every: u64,
    current: State,
}

impl std::fmt::Debug for Timeline {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Timeline").field("run_dir", &self.run_dir).field("last_step", &self.last_step).finish_non_exhaustive()
    }
}

fn observe(state: &mut State, scratch: &mut Snapshot) {
    scratch.fill(&state.run.world);
    state.history.observe(scratch);
}

/// Steps `state` to `step`, observing the history at the interval.
fn advance(state: &mut State, step: u64, observe_every: u64, scratch: &mut Snapshot) -> Result<()> {
    while state.run.world.step_index() < step {
        state.run.step().map_err(|e| anyhow!("the replay stopped at t = {:.2} s: {e}", state.run.world.time_s()))?;
        // Events are read from the folder's log; the replay's are not kept.
        state.run.world.drain_events();
        if state.run.world.step_index().is_multiple_of(observe_every) {
            observe(state, scratch);
        }
    }
    Ok(())
}

impl Timeline {
    /// Opens a run folder: reads its record, events and assessment and replays it once to lay
    /// the keyframes.
    pub fn open(run_dir: &Path) -> Result<Self> {
        let record = read_record(run_dir)?;
        let scenario = load(Path::new(&record.scenario))?;
        let summary: serde_json::Value = std::fs::read_to_string(run_dir.join("summary.json"))
            .ok()
            .and_then(|t| serde_json::from_str(&t).ok())
            .unwrap_or(serde_json::Value::Null);
        let completed = summary.get("completed").and_then(serde_json::Value::as_bool).unwrap_or(false);
        let last_step = record.stop_step.unwrap_or_else(|| scenario.total_steps());
        let events = crate::exercise::series::read_events_log(run_dir)?;
        let assessment = match std::fs::read_to_string(run_dir.join("assessment.json")) {
            Ok(text) => Some(
                serde_json::from_str(&text)
                    .map_err(|e| anyhow!("{}: not an assessment: {e}", run_dir.join("assessment.json").display()))?,
            ),
            Err(_) => None,
        };
        let run = Run::replay(&scenario, &record.journal).map_err(|e| anyhow!("{}: {e}", record.scenario))?;
        let every = scenario.step_of(KEYFRAME_INTERVAL_S).max(1);
        let observe_every = scenario.step_of(OBSERVE_INTERVAL_S).max(1);
        let mut scratch = Snapshot::default();
        let mut state = State { run, history: History::default() };
        observe(&mut state, &mut scratch);
        let mut keyframes = vec![state.clone()];
        let mut k = 0;
        while k < last_step {
            k = (k + every).min(last_step);
            advance(&mut state, k, observe_every, &mut scratch)?;
            if k.is_multiple_of(every) {
                keyframes.push(state.clone());
            }
        }
        let current = keyframes[0].clone();
        Ok(Self {
            run_dir: run_dir.to_path_buf(),
            record,
            scenario,
            last_step,
            completed,
            events,
            assessment,
            keyframes,
            every,
            observe_every,
            current,
        })
    }

    /// Step size [s].
    pub fn dt_s(&self) -> f64 {
        self.scenario.dt_s
    }

    /// The time of the last step [s].
    pub fn end_s(&self) -> f64 {
        self.last_step as f64 * self.scenario.dt_s
    }

    /// The step nearest a time, within the run.
    pub fn step_of(&self, t_s: f64) -> u64 {
        if t_s.is_finite() { self.scenario.step_of(t_s.max(0.0)).min(self.last_step) } else { 0 }
    }

    /// The step shown.
    pub fn step(&self) -> u64 {
        self.current.run.world.step_index()
    }

    /// Number of keyframes kept.
    pub fn keyframes(&self) -> usize {
        self.keyframes.len()
    }

    /// Moves to `step` (clamped to the run): forward from the state shown when that is nearer
    /// than the keyframe before `step`, else from that keyframe.
    pub fn seek(&mut self, step: u64) -> Result<()> {
        let step = step.min(self.last_step);
        let now = self.step();
        let key = ((step / self.every) as usize).min(self.keyframes.len() - 1);
        let key_step = self.keyframes[key].run.world.step_index();
        if !(step >= now && now >= key_step) {
            self.current = self.keyframes[key].clone();
        }
        let mut scratch = Snapshot::default();
        advance(&mut self.current, step, self.observe_every, &mut scratch)
    }

    /// The run as it is at the step shown.
    pub fn run(&self) -> &Run {
        &self.current.run
    }

    /// The display's history at the step shown.
    pub fn history(&self) -> &History {
        &self.current.history
    }

    /// The snapshot of the step shown, as the live trainer published it (the event log is the
    /// folder's, up to the step's time; the criteria are the final assessment's).
    pub fn snapshot(&self, out: &mut Snapshot) {
        let run = &self.current.run;
        out.fill(&run.world);
        out.scenario.clone_from(&self.scenario.name);
        out.total_steps = run.total_steps();
        out.paused = true;
        out.finished = self.step() == self.last_step && self.completed;
        out.failure = None;
        out.out_dir.clone_from(&self.run_dir);
        let t = run.world.time_s() + 1e-9;
        let upto = self.events.partition_point(|(te, _)| *te <= t);
        out.events.clear();
        out.events
            .extend(self.events[upto.saturating_sub(EVENT_TAIL)..upto].iter().map(|(te, m)| LogLine::new(*te, log_kind(m), m.clone())));
        out.events_total = upto as u64;
        out.pending.clear();
        out.exercise = self.assessment.as_ref().map(crate::trainer::exercise_view::from_assessment);
    }
}

/// How the event log shows a logged line.
pub fn log_kind(message: &str) -> LogKind {
    match event_kind(message) {
        "command" => LogKind::Command,
        "other" => LogKind::Info,
        _ => LogKind::Fault,
    }
}
