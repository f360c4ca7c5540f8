//! The trainer window in debrief mode: a recorded run's [`Timeline`] in place of the physics
//! thread. The cursor moves by the scrubber, the markers, or by playing at ×1 to ×60 of sim
//! time per wall second; the window shows the [`Snapshot`] and the [`History`] of the step at
//! the cursor, so the 3D scene, the instruments and the trends are what the trainee saw then.

use std::path::{Path, PathBuf};

use anyhow::Result;
use tugsim_ui::{DebriefOutput, DebriefView, Marker};

use super::physics::{BranchFrom, ExerciseSetup};
use super::snapshot::Snapshot;
use super::view::History;
use crate::debrief::{Timeline, branch_dir, markers::markers};

/// A run being debriefed.
pub struct DebriefMode {
    timeline: Timeline,
    markers: Vec<Marker>,
    snapshot: Snapshot,
    playing: bool,
    speed: f64,
    /// Where a cursor that plays is, between steps [s].
    cursor_s: f64,
    error: Option<String>,
}

impl std::fmt::Debug for DebriefMode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DebriefMode").field("timeline", &self.timeline).field("cursor_s", &self.cursor_s).finish_non_exhaustive()
    }
}

impl DebriefMode {
    /// Opens a run folder with the cursor at `at_s` (clamped to the run; `None`: its end).
    pub fn open(run_dir: &Path, at_s: Option<f64>) -> Result<Self> {
        let timeline = Timeline::open(run_dir)?;
        let markers = markers(&timeline);
        let mut d = Self { timeline, markers, snapshot: Snapshot::default(), playing: false, speed: 1.0, cursor_s: 0.0, error: None };
        let t = at_s.unwrap_or_else(|| d.timeline.end_s());
        d.seek(t);
        Ok(d)
    }

    /// Moves the cursor to `t_s`.
    pub fn seek(&mut self, t_s: f64) {
        let step = self.timeline.step_of(t_s);
        if let Err(e) = self.timeline.seek(step) {
            self.error = Some(format!("{e:#}"));
            self.playing = false;
        }
        self.cursor_s = self.timeline.step() as f64 * self.timeline.dt_s();
        self.timeline.snapshot(&mut self.snapshot);
    }

    /// Advances a playing cursor by `wall_dt` seconds of wall time.
    pub fn tick(&mut self, wall_dt: f64) {
        if !(self.playing && wall_dt.is_finite() && wall_dt > 0.0) {
            return;
        }
        // A slow frame does not make the replay jump more than a second of wall time.
        let t = self.cursor_s + wall_dt.min(1.0) * self.speed;
        if t >= self.timeline.end_s() {
            self.playing = false;
        }
        let t = t.min(self.timeline.end_s());
        self.seek(t);
        self.cursor_s = t;
    }

    /// Applies what the debrief bar asked for; returns true for "take control here".
    pub fn apply(&mut self, out: &DebriefOutput) -> bool {
        if let Some(s) = out.speed {
            self.speed = s;
        }
        if out.toggle_play {
            self.toggle_play();
        }
        if let Some(t) = out.seek_s {
            self.seek(t);
        }
        out.take_control
    }

    /// Play or pause (playing from the end starts again at the beginning).
    pub fn toggle_play(&mut self) {
        self.playing = !self.playing;
        if self.playing && self.timeline.step() >= self.timeline.last_step {
            self.seek(0.0);
        }
    }

    /// The replay speed one step up or down.
    pub fn step_speed(&mut self, up: bool) {
        self.speed = tugsim_ui::debrief::step_speed(self.speed, up);
    }

    /// Replay speed.
    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// Playing.
    pub fn playing(&self) -> bool {
        self.playing
    }

    /// The timeline.
    pub fn timeline(&self) -> &Timeline {
        &self.timeline
    }

    /// The markers.
    pub fn markers(&self) -> &[Marker] {
        &self.markers
    }

    /// The state at the cursor, as the live trainer published it.
    pub fn snapshot(&self) -> &Snapshot {
        &self.snapshot
    }

    /// What the display remembered at the cursor.
    pub fn history(&self) -> &History {
        self.timeline.history()
    }

    /// Why the replay stopped, if it did.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// The debrief bar's view.
    pub fn view(&self) -> DebriefView {
        DebriefView {
            run: self.timeline.run_dir.display().to_string(),
            t_s: self.cursor_s,
            end_s: self.timeline.end_s(),
            playing: self.playing,
            speed: self.speed,
            markers: self.markers.clone(),
        }
    }

    /// Where taking control here starts, and the folder it writes.
    pub fn branch_here(&self) -> (BranchFrom, PathBuf) {
        let from = BranchFrom { run_dir: self.timeline.run_dir.clone(), step: self.timeline.step() };
        (from, branch_dir(&self.timeline.run_dir, self.cursor_s))
    }

    /// The exercise of the run, for the live attempt that branches from it (the trainee takes
    /// over: no demonstration controller). `None` for a run that is not an exercise attempt.
    pub fn exercise_setup(&self, db: Option<PathBuf>) -> Result<Option<ExerciseSetup>> {
        let Some(info) = crate::branch::read_attempt(&self.timeline.run_dir)? else { return Ok(None) };
        let exercise = crate::exercise::runner::load(Path::new(&info.exercise_file))?;
        Ok(Some(ExerciseSetup { exercise, trainee: info.trainee, autopilot: false, db }))
    }
}
