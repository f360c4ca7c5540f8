//! The physics thread: owns the [`Run`], steps it at the scenario's fixed `dt`, writes the run
//! folder, and publishes a [`Snapshot`] after every batch of steps.
//!
//! ```text
//!  UI thread                      channel (crossbeam, unbounded)         physics thread
//!  PhysicsHandle::send(When, Command) ──► Msg::Command ──► World::submit(step, command)
//!  pause / time scale / reset / advance ► Msg::...      ──► pacing state, Run rebuild
//!  PhysicsHandle::latest() ◄── triple buffer (latest wins) ◄── Snapshot::fill after each batch
//! ```
//!
//! * **Stamping.** Every command is stamped with the step it applies at before it enters the
//!   world: [`When::Now`] is the step about to be integrated, [`When::AtStep`] a given step and
//!   [`When::AtTime`] the step nearest a sim time (past steps mean "now"). The world records the
//!   step each command was applied at in its journal, which `run.json` carries for
//!   `tugsim replay`. A command for a later step is held by the thread (listed in
//!   [`Snapshot::pending`]) and handed to the world at the start of its step, so that
//!   [`PhysicsHandle::cancel`] can withdraw it before then: a cancelled command never reaches
//!   the world or its journal.
//! * **Pacing** ([`Pacing::RealTime`]): tick `i` of an exercise segment is due at
//!   `origin + i·dt/scale` of wall time. The thread sleeps (in `recv_deadline`, so a command
//!   wakes it at once) until the next tick, then runs the steps that are due, at most
//!   [`MAX_CATCH_UP`] per wake; a larger backlog is dropped (counted in
//!   [`PacingStats::dropped_steps`]) rather than chased, and the achieved speed over the last
//!   [`RATIO_WINDOW_S`] wall seconds, divided by the requested scale, is published as
//!   [`PacingStats::speed_ratio`] (the UI shows "RUNNING SLOW ×0.8" below 0.95). The lateness
//!   of each timed wake-up is the jitter measure (p50/p99 over the last samples).
//!   [`Pacing::Unpaced`] steps as fast as it can; [`Pacing::Manual`] only steps on
//!   [`PhysicsHandle::advance`] (tests drive time by steps this way).
//! * **Outputs** are those of the headless runner, written by the same
//!   [`crate::run_folder::RunFolder`]: `timeseries.csv`, `events.log` and `journal.jsonl` (the
//!   journal appended as it grows, flushed at most every [`JOURNAL_WRITE_INTERVAL_S`] of wall
//!   time), `run.json` (at the start, and at the end with the journal and the stop step) and
//!   `summary.json` when the scenario's duration is reached, or
//!   when the exercise is reset or the trainer closes (`"completed": false`). Replaying the
//!   folder with `tugsim replay` reproduces its outputs byte for byte, also for a run stopped
//!   early (the replay stops at the same step).
//! * **Reset** rebuilds the run from the scenario file as read at start: the journal restarts
//!   empty, and the new attempt writes its own run folder next to the first
//!   (`<out>-2`, `<out>-3`, …), each replayable on its own. The previous attempt is closed first.
//! * **Telemetry** (Rerun, optional) is logged from this thread at the output interval; the NMEA
//!   0183 sentences (optional, [`crate::nmea`]) are sent from it in simulated time, after the
//!   step they describe (a send never blocks).

use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use anyhow::{Context, Result, anyhow};
use crossbeam_channel::{Receiver, RecvTimeoutError, Sender, TryRecvError};
use tugsim_sim::command::Command;
use tugsim_sim::run::Run;
use tugsim_sim::scenario::Scenario;

use super::event_tail::EventTail;
use super::snapshot::{PacingStats, PendingCommand, Snapshot};
use crate::headless::TelemetryOptions;
use crate::output::RunRecord;
use crate::run_folder::RunFolder;
use crate::telemetry::Telemetry;
use tugsim_ui::LogKind;

/// Most steps run in one wake-up of the paced loop (the catch-up bound).
pub const MAX_CATCH_UP: u64 = 5;
/// Slowest and fastest time scales.
pub const TIME_SCALE_RANGE: (f64, f64) = (0.25, 10.0);
/// Wall-time window of the achieved-speed measurement [s].
pub const RATIO_WINDOW_S: f64 = 2.0;
/// Below this achieved/requested ratio the UI reports "running slow".
pub const SLOW_RATIO: f64 = 0.95;
/// `run.json` is rewritten at most this often while the journal grows [wall s].
pub const JOURNAL_WRITE_INTERVAL_S: f64 = 1.0;
/// Lateness samples kept for the jitter percentiles.
const JITTER_SAMPLES: usize = 4096;
/// While idle (paused, finished) the thread still wakes this often to publish [s].
const IDLE_WAKE_S: f64 = 0.1;
/// Unpaced mode: longest batch of steps between publications [wall s].
const UNPACED_BATCH_S: f64 = 0.004;

/// How the physics thread relates sim time to wall time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Pacing {
    /// Paced to wall time × the time scale, with bounded catch-up (interactive use).
    #[default]
    RealTime,
    /// As fast as possible (fast-time runs, tests).
    Unpaced,
    /// Only when told to, by [`PhysicsHandle::advance`] (tests).
    Manual,
}

/// When a command applies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum When {
    /// Before the next step integrated.
    Now,
    /// Before step `k` (now, if `k` has passed).
    AtStep(u64),
    /// Before the step nearest this sim time [s] (now, if it has passed).
    AtTime(f64),
}

/// How to start the physics thread.
#[derive(Clone, Debug)]
pub struct PhysicsConfig {
    /// Scenario file.
    pub scenario: PathBuf,
    /// Run folder of the first attempt.
    pub out_dir: PathBuf,
    /// Rerun telemetry.
    pub telemetry: TelemetryOptions,
    /// Pacing.
    pub pacing: Pacing,
    /// Initial time scale (clamped to [`TIME_SCALE_RANGE`]).
    pub time_scale: f64,
    /// Start paused.
    pub start_paused: bool,
    /// The exercise run on the scenario (its triggers, live criteria and assessment), if any.
    pub exercise: Option<ExerciseSetup>,
    /// Start from a recorded run at a step ("take control here") instead of the scenario's
    /// start; the scenario is the recorded run's.
    pub branch: Option<BranchFrom>,
}

/// Where a branch starts: a recorded run folder and a step of it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BranchFrom {
    /// The parent run folder.
    pub run_dir: PathBuf,
    /// The step the trainee takes control at.
    pub step: u64,
}

/// An exercise in the trainer.
#[derive(Clone, Debug)]
pub struct ExerciseSetup {
    /// The exercise (its scenario is the one run).
    pub exercise: crate::exercise::file::Exercise,
    /// Trainee name.
    pub trainee: Option<String>,
    /// The escort controller acts as the trainee.
    pub autopilot: bool,
    /// The records database the attempt goes to (none: not recorded).
    pub db: Option<PathBuf>,
}

impl PhysicsConfig {
    /// Real-time pacing at 1×, running, no telemetry.
    pub fn new(scenario: impl Into<PathBuf>, out_dir: impl Into<PathBuf>) -> Self {
        Self {
            scenario: scenario.into(),
            out_dir: out_dir.into(),
            telemetry: TelemetryOptions::default(),
            pacing: Pacing::RealTime,
            time_scale: 1.0,
            start_paused: false,
            exercise: None,
            branch: None,
        }
    }
}

/// What the physics thread reports when it ends.
#[derive(Clone, Debug, PartialEq)]
pub struct PhysicsReport {
    /// Final pacing statistics.
    pub pacing: PacingStats,
    /// Steps integrated over all attempts.
    pub steps: u64,
    /// Run folders written, in order.
    pub run_dirs: Vec<PathBuf>,
}

enum Msg {
    Command(u64, When, Command),
    Cancel(u64),
    SetPaused(bool),
    TogglePause,
    SetTimeScale(f64),
    Reset,
    Advance(u64),
    RestartPacingStats,
    Sync(Sender<()>),
    Shutdown,
}

/// The UI side of the physics thread.
pub struct PhysicsHandle {
    tx: Sender<Msg>,
    next_id: AtomicU64,
    snapshots: triple_buffer::Output<Snapshot>,
    thread: Option<JoinHandle<Result<PhysicsReport>>>,
    pacing: Pacing,
}

impl std::fmt::Debug for PhysicsHandle {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PhysicsHandle").field("pacing", &self.pacing).field("running", &self.thread.is_some()).finish()
    }
}

/// Clamps a time scale to [`TIME_SCALE_RANGE`] (non-finite → 1).
pub fn clamp_time_scale(s: f64) -> f64 {
    if s.is_finite() { s.clamp(TIME_SCALE_RANGE.0, TIME_SCALE_RANGE.1) } else { 1.0 }
}

/// The time scales the − / + controls step through.
pub const TIME_SCALES: [f64; 6] = [0.25, 0.5, 1.0, 2.0, 5.0, 10.0];

/// The next time scale up (`up`) or down from `s`.
pub fn step_time_scale(s: f64, up: bool) -> f64 {
    let next =
        if up { TIME_SCALES.iter().copied().find(|&v| v > s + 1e-9) } else { TIME_SCALES.iter().rev().copied().find(|&v| v < s - 1e-9) };
    next.unwrap_or(s)
}

impl PhysicsHandle {
    /// Reads the scenario, starts the thread, and waits for its first snapshot (the run folder
    /// is open and the initial row written when this returns).
    pub fn spawn(config: PhysicsConfig) -> Result<Self> {
        let scenario = crate::headless::load(&config.scenario)?;
        let text = std::fs::read_to_string(&config.scenario).with_context(|| format!("cannot read {}", config.scenario.display()))?;
        // Check that the scenario builds before the thread starts.
        Run::new(&scenario).map_err(|e| anyhow!("{}: {e}", config.scenario.display()))?;
        let (tx, rx) = crossbeam_channel::unbounded();
        let (input, snapshots) = triple_buffer::triple_buffer(&Snapshot::default());
        let pacing = config.pacing;
        let thread = std::thread::Builder::new()
            .name("tugsim-physics".into())
            .spawn(move || PhysicsThread::new(config, scenario, text, rx, input)?.run())
            .context("cannot start the physics thread")?;
        let mut handle = Self { tx, next_id: AtomicU64::new(1), snapshots, thread: Some(thread), pacing };
        if !handle.sync(Duration::from_secs(60)) {
            let e = handle.join().err().unwrap_or_else(|| anyhow!("the physics thread did not start"));
            return Err(e);
        }
        Ok(handle)
    }

    /// The pacing the thread was started with.
    pub fn pacing(&self) -> Pacing {
        self.pacing
    }

    /// Sends a command for the model, to apply at `when`. Returns its id, which
    /// [`Self::cancel`] takes while the command is pending (due at a later step).
    pub fn send(&self, when: When, command: Command) -> u64 {
        let id = self.next_id.fetch_add(1, Ordering::Relaxed);
        let _ = self.tx.send(Msg::Command(id, when, command));
        id
    }

    /// Withdraws a pending command (one sent for a later step that has not come yet); it will
    /// not be applied nor journaled. A command already applied stays applied.
    pub fn cancel(&self, id: u64) {
        let _ = self.tx.send(Msg::Cancel(id));
    }

    /// Pauses or resumes.
    pub fn set_paused(&self, paused: bool) {
        let _ = self.tx.send(Msg::SetPaused(paused));
    }

    /// Toggles pause.
    pub fn toggle_pause(&self) {
        let _ = self.tx.send(Msg::TogglePause);
    }

    /// Sets the time scale (clamped to [`TIME_SCALE_RANGE`]).
    pub fn set_time_scale(&self, scale: f64) {
        let _ = self.tx.send(Msg::SetTimeScale(clamp_time_scale(scale)));
    }

    /// Forgets the wake-up lateness measured so far (the jitter percentiles start again from
    /// the next wake-up; the achieved speed keeps its window): `--bench-frames` calls it when its
    /// warm-up ends, so that start-up (window, pipelines, capability tables) is not counted.
    pub fn restart_pacing_stats(&self) {
        let _ = self.tx.send(Msg::RestartPacingStats);
    }

    /// Closes the current attempt and starts the scenario again (new run folder, empty journal).
    pub fn reset(&self) {
        let _ = self.tx.send(Msg::Reset);
    }

    /// Runs `steps` steps at once (whatever the pacing and pause), then publishes.
    pub fn advance(&self, steps: u64) {
        let _ = self.tx.send(Msg::Advance(steps));
    }

    /// Waits until the thread has handled every message sent before and published a snapshot
    /// after them. False if the thread has stopped or `timeout` passed.
    pub fn sync(&self, timeout: Duration) -> bool {
        let (reply_tx, reply_rx) = crossbeam_channel::bounded(1);
        if self.tx.send(Msg::Sync(reply_tx)).is_err() {
            return false;
        }
        reply_rx.recv_timeout(timeout).is_ok()
    }

    /// The newest snapshot published (never waits for the physics thread).
    pub fn latest(&mut self) -> &Snapshot {
        self.snapshots.read()
    }

    /// The snapshot last returned by [`Self::latest`] (does not look for a newer one).
    pub fn current(&self) -> &Snapshot {
        self.snapshots.output_buffer()
    }

    /// Whether a newer snapshot than the one last read is waiting.
    pub fn updated(&self) -> bool {
        self.snapshots.updated()
    }

    /// True while the thread runs.
    pub fn is_running(&self) -> bool {
        self.thread.as_ref().is_some_and(|t| !t.is_finished())
    }

    fn join(&mut self) -> Result<PhysicsReport> {
        let Some(t) = self.thread.take() else { return Err(anyhow!("the physics thread has already been joined")) };
        t.join().map_err(|_| anyhow!("the physics thread panicked"))?
    }

    /// Closes the run folder (summary.json written) and stops the thread.
    pub fn shutdown(mut self) -> Result<PhysicsReport> {
        let _ = self.tx.send(Msg::Shutdown);
        self.join()
    }
}

impl Drop for PhysicsHandle {
    fn drop(&mut self) {
        if self.thread.is_some() {
            let _ = self.tx.send(Msg::Shutdown);
            if let Err(e) = self.join() {
                eprintln!("physics: {e:#}");
            }
        }
    }
}

/// The run folder of attempt `n` (0-based): the configured folder, then `<out>-2`, `<out>-3`, ….
pub fn attempt_dir(out_dir: &Path, n: u32) -> PathBuf {
    if n == 0 {
        return out_dir.to_path_buf();
    }
    let name = out_dir.file_name().map_or_else(|| "run".to_string(), |s| s.to_string_lossy().to_string());
    out_dir.with_file_name(format!("{name}-{}", n + 1))
}

/// One attempt at the scenario: the run and its open outputs.
struct Attempt {
    run: Run,
    folder: RunFolder,
    /// The exercise riding on the run.
    driver: Option<crate::exercise::driver::ExerciseDriver>,
    /// The live criteria (recomputed at each recorded row) and the verdict at the end.
    exercise_view: Option<tugsim_ui::ExerciseView>,
    /// Where the attempt is recorded.
    db: Option<PathBuf>,
    out_dir: PathBuf,
    /// Outputs closed (scenario complete, failed, or the attempt abandoned).
    closed: bool,
    failure: Option<String>,
}

impl Attempt {
    fn open(
        scenario: &Scenario,
        base: &RunRecord,
        out_dir: PathBuf,
        telemetry: &mut Option<Telemetry>,
        exercise: Option<&ExerciseSetup>,
    ) -> Result<Self> {
        let mut run = Run::new(scenario).map_err(|e| anyhow!("{}: {e}", base.scenario))?;
        let driver = match exercise {
            Some(e) => Some(crate::exercise::driver::ExerciseDriver::start(e.exercise.clone(), &mut run, e.trainee.clone(), e.autopilot)?),
            None => None,
        };
        let record = RunRecord { journal: Vec::new(), stop_step: None, ..base.clone() };
        let interval = Duration::from_secs_f64(JOURNAL_WRITE_INTERVAL_S);
        let folder = RunFolder::open(&run, scenario, &out_dir, record, interval, telemetry)?;
        let exercise_view = driver.as_ref().map(|d| super::exercise_view::view(d, None));
        let db = exercise.and_then(|e| e.db.clone());
        Ok(Self { run, folder, driver, exercise_view, db, out_dir, closed: false, failure: None })
    }

    /// A branch of a recorded run ([`crate::branch`], the trainee's later commands dropped,
    /// the triggers re-armed), run to its branch step with its outputs (which reproduce the
    /// parent's up to there), ready to go on live.
    fn branch(
        from: &BranchFrom,
        out_dir: PathBuf,
        telemetry: &mut Option<Telemetry>,
        db: Option<PathBuf>,
        tail: &mut EventTail,
    ) -> Result<Self> {
        let b = crate::branch::branch(&from.run_dir, from.step, crate::branch::Then::Drop)?;
        let interval = Duration::from_secs_f64(JOURNAL_WRITE_INTERVAL_S);
        let folder = RunFolder::open(&b.run, &b.scenario, &out_dir, b.record, interval, telemetry)?;
        let exercise_view = b.driver.as_ref().map(|d| super::exercise_view::view(d, None));
        let mut a = Self { run: b.run, folder, driver: b.driver, exercise_view, db, out_dir, closed: false, failure: None };
        while a.run.world.step_index() < from.step && !a.closed {
            a.step(telemetry, tail)?;
        }
        tail.push(
            a.run.world.time_s(),
            LogKind::Info,
            format!(
                "taking control at t = {:.1} s of {}: outputs in {}",
                a.run.world.time_s(),
                from.run_dir.display(),
                a.out_dir.display()
            ),
        );
        Ok(a)
    }

    fn stopped(&self) -> bool {
        self.closed
    }

    /// One step with its outputs, as the headless runner does them.
    fn step(&mut self, telemetry: &mut Option<Telemetry>, tail: &mut EventTail) -> Result<()> {
        if self.closed {
            return Ok(());
        }
        let journaled = self.run.world.journal().len();
        if let Err(e) = self.run.step() {
            let message = format!("the simulation stopped: {e}");
            tail.push(self.run.world.time_s(), LogKind::Fault, message);
            self.failure = Some(e.to_string());
            return self.close();
        }
        // The commands applied in this step, in the order their events come.
        let mut applied: VecDeque<(String, Command)> =
            self.run.world.journal()[journaled..].iter().map(|c| (c.command.describe(), c.command.clone())).collect();
        let driver = &mut self.driver;
        self.folder.after_step(&mut self.run, telemetry, |t, m| {
            if let Some(d) = driver.as_mut() {
                d.on_event(t, m);
            }
            if applied.front().is_some_and(|(text, _)| text == m)
                && let Some((_, command)) = applied.pop_front()
            {
                tail.command(t, &command);
            } else {
                tail.push(t, LogKind::Fault, m.to_string());
            }
        })?;
        if let Some(d) = &mut self.driver {
            d.after_step(&mut self.run, &mut self.folder)?;
            if self.run.output_due() {
                self.exercise_view = Some(super::exercise_view::view(d, None));
            }
        }
        let w = &self.run.world;
        if let Some(t) = (0..w.vessels().len()).find_map(|i| w.capsized(i)) {
            // A capsized tug ends the exercise: nothing a trainee does can follow it.
            tail.push(t, LogKind::Fault, format!("TUG CAPSIZED: exercise over; outputs in {}", self.out_dir.display()));
            self.close()?;
        } else if self.run.done() {
            tail.push(self.run.world.time_s(), LogKind::Info, format!("exercise complete: outputs in {}", self.out_dir.display()));
            self.close()?;
        }
        Ok(())
    }

    /// Writes the journal, the buffered CSV lines and the summary (once).
    fn close(&mut self) -> Result<()> {
        if self.closed {
            return Ok(());
        }
        self.closed = true;
        self.folder.close(&self.run, self.failure.as_deref())?;
        if let Some(d) = &self.driver {
            let mut a = d.finish(&self.out_dir)?;
            crate::exercise::runner::file_attempt(&self.out_dir, &mut a, self.db.as_deref())?;
            self.exercise_view = Some(super::exercise_view::view(d, Some(&a)));
        }
        Ok(())
    }
}

/// A command held until its step.
struct Scheduled {
    id: u64,
    step: u64,
    command: Command,
}

/// Wake-up lateness samples and their cached percentiles.
struct Jitter {
    samples: VecDeque<f64>,
    p50: f64,
    p99: f64,
    computed_at: Option<Instant>,
}

impl Jitter {
    fn new() -> Self {
        Self { samples: VecDeque::with_capacity(JITTER_SAMPLES), p50: 0.0, p99: 0.0, computed_at: None }
    }

    fn push(&mut self, late_ms: f64) {
        if self.samples.len() >= JITTER_SAMPLES {
            self.samples.pop_front();
        }
        self.samples.push_back(late_ms);
    }

    /// Recomputes the percentiles if `force` or half a second has passed.
    fn update(&mut self, force: bool) {
        if !force && self.computed_at.is_some_and(|t| t.elapsed() < Duration::from_millis(500)) {
            return;
        }
        let mut v: Vec<f64> = self.samples.iter().copied().collect();
        v.sort_by(f64::total_cmp);
        self.p50 = super::bench::percentile(&v, 0.50);
        self.p99 = super::bench::percentile(&v, 0.99);
        self.computed_at = Some(Instant::now());
    }
}

/// Tick schedule of the paced loop for one segment (since the last resume or scale change).
struct Clock {
    origin: Instant,
    ticks: u64,
    period_s: f64,
}

impl Clock {
    fn new(dt: f64, scale: f64) -> Self {
        Self { origin: Instant::now(), ticks: 0, period_s: dt / scale }
    }

    fn next_due(&self) -> Instant {
        self.origin + Duration::from_secs_f64((self.ticks + 1) as f64 * self.period_s)
    }

    /// Steps due now, bounded by [`MAX_CATCH_UP`]; the rest is dropped and returned second.
    fn take_due(&mut self, now: Instant) -> (u64, u64) {
        let elapsed = now.saturating_duration_since(self.origin).as_secs_f64();
        let target = (elapsed / self.period_s).floor() as u64;
        let due = target.saturating_sub(self.ticks);
        let dropped = due.saturating_sub(MAX_CATCH_UP);
        let run = due - dropped;
        self.ticks += due;
        (run, dropped)
    }
}

struct PhysicsThread {
    config: PhysicsConfig,
    scenario: Scenario,
    base: RunRecord,
    rx: Receiver<Msg>,
    out: triple_buffer::Input<Snapshot>,
    attempt: Attempt,
    attempt_no: u32,
    run_dirs: Vec<PathBuf>,
    telemetry: Option<Telemetry>,
    /// NMEA 0183 output (`--nmea`), if asked.
    nmea: Option<crate::nmea::NmeaOutput>,
    tail: EventTail,
    /// Commands for later steps, by (step, id), not yet handed to the world.
    scheduled: Vec<Scheduled>,
    paused: bool,
    scale: f64,
    clock: Clock,
    jitter: Jitter,
    window: VecDeque<(Instant, f64)>,
    dropped: u64,
    steps: u64,
    seq: u64,
    ratio: f64,
    /// The escort capability of the trainee's tug (computed off this thread), for the display,
    /// with the tug it is for.
    capability: Option<(usize, Option<std::sync::Arc<tugsim_sim::escort::pending::PendingTable>>)>,
}

impl PhysicsThread {
    fn new(
        config: PhysicsConfig,
        scenario: Scenario,
        text: String,
        rx: Receiver<Msg>,
        out: triple_buffer::Input<Snapshot>,
    ) -> Result<Self> {
        let path = &config.scenario;
        // The text as read at start (resets rebuild from it), the inputs' hashes as they are now.
        let base = RunRecord { scenario_text: text, ..RunRecord::for_scenario(path)? };
        let mut tail = EventTail::default();
        let mut telemetry = match config.telemetry.start() {
            Ok(t) => t,
            Err(e) => {
                tail.push(0.0, LogKind::Info, format!("telemetry unavailable: {e:#}"));
                None
            }
        };
        let attempt = match &config.branch {
            Some(from) => {
                let db = config.exercise.as_ref().and_then(|e| e.db.clone());
                Attempt::branch(from, config.out_dir.clone(), &mut telemetry, db, &mut tail)?
            }
            None => Attempt::open(&scenario, &base, config.out_dir.clone(), &mut telemetry, config.exercise.as_ref())?,
        };
        let mut nmea = match crate::nmea::NmeaOutput::open(&config.telemetry.nmea, &scenario, &attempt.run.world, false) {
            Ok(n) => n,
            Err(e) => {
                tail.push(0.0, LogKind::Fault, format!("NMEA output unavailable: {e:#}"));
                None
            }
        };
        if let Some(n) = &mut nmea {
            tail.push(0.0, LogKind::Info, n.describe());
            n.after_step(&attempt.run.world);
        }
        let scale = clamp_time_scale(config.time_scale);
        let dt = scenario.dt_s;
        Ok(Self {
            paused: config.start_paused,
            run_dirs: vec![config.out_dir.clone()],
            config,
            scenario,
            base,
            rx,
            out,
            attempt,
            attempt_no: 0,
            telemetry,
            nmea,
            tail,
            scheduled: Vec::new(),
            scale,
            clock: Clock::new(dt, scale),
            jitter: Jitter::new(),
            window: VecDeque::new(),
            dropped: 0,
            steps: 0,
            seq: 0,
            ratio: 1.0,
            capability: None,
        })
    }

    fn dt(&self) -> f64 {
        self.scenario.dt_s
    }

    /// Keeps the displayed capability that of the tug the trainee drives (it is computed off
    /// this thread, once per tug and process, and drawn as it becomes ready).
    fn follow_trainee(&mut self) {
        let world = &self.attempt.run.world;
        let Some(i) = world.trainee_tug() else {
            self.capability = None;
            return;
        };
        if self.capability.as_ref().is_some_and(|(k, _)| *k == i) {
            return;
        }
        let name = world.vessels()[i].name.clone();
        self.capability = Some((i, tugsim_sim::scenario::capability_for(&self.scenario, &name)));
    }

    fn pacing_stats(&self) -> PacingStats {
        PacingStats {
            time_scale: self.scale,
            speed_ratio: self.ratio,
            jitter_p50_ms: self.jitter.p50,
            jitter_p99_ms: self.jitter.p99,
            jitter_samples: self.jitter.samples.len(),
            dropped_steps: self.dropped,
            paced: self.config.pacing == Pacing::RealTime,
        }
    }

    fn running(&self) -> bool {
        !self.paused && !self.attempt.stopped()
    }

    /// Restarts the pacing segment (after a resume, a scale change or a reset).
    fn restart_clock(&mut self) {
        self.clock = Clock::new(self.dt(), self.scale);
        self.window.clear();
        self.ratio = 1.0;
    }

    fn step_n(&mut self, n: u64) -> Result<()> {
        for _ in 0..n {
            if self.attempt.stopped() {
                break;
            }
            self.release_due();
            if let Err(e) = self.attempt.step(&mut self.telemetry, &mut self.tail) {
                // An output that cannot be written stops the exercise; the UI shows why.
                let message = format!("{e:#}");
                self.tail.push(self.attempt.run.world.time_s(), LogKind::Fault, format!("outputs failed, simulation stopped: {message}"));
                self.attempt.failure = Some(message);
                self.attempt.closed = true;
                self.attempt.folder.abandon();
                break;
            }
            self.steps += 1;
            if let Some(n) = &mut self.nmea {
                n.after_step(&self.attempt.run.world);
            }
        }
        Ok(())
    }

    fn reset(&mut self) -> Result<()> {
        self.attempt.close()?;
        self.attempt_no += 1;
        let dir = attempt_dir(&self.config.out_dir, self.attempt_no);
        self.tail = EventTail::default();
        self.attempt = Attempt::open(&self.scenario, &self.base, dir.clone(), &mut self.telemetry, self.config.exercise.as_ref())?;
        if let Some(n) = &mut self.nmea {
            n.after_step(&self.attempt.run.world);
        }
        self.tail.push(0.0, LogKind::Info, format!("exercise reset (attempt {}): outputs in {}", self.attempt_no + 1, dir.display()));
        self.scheduled.clear();
        self.run_dirs.push(dir);
        self.restart_clock();
        Ok(())
    }

    /// Handles one message; `Ok(false)` ends the thread.
    fn handle(&mut self, msg: Msg, replies: &mut Vec<Sender<()>>) -> Result<bool> {
        match msg {
            Msg::Command(id, when, command) => self.stamp(id, when, command),
            Msg::Cancel(id) => self.scheduled.retain(|c| c.id != id),
            Msg::SetPaused(p) => self.set_paused(p),
            Msg::TogglePause => self.set_paused(!self.paused),
            Msg::SetTimeScale(s) => {
                self.scale = clamp_time_scale(s);
                self.restart_clock();
            }
            Msg::Reset => self.reset()?,
            Msg::Advance(n) => {
                self.step_n(n)?;
                self.publish();
            }
            Msg::RestartPacingStats => self.jitter = Jitter::new(),
            Msg::Sync(reply) => replies.push(reply),
            Msg::Shutdown => return Ok(false),
        }
        Ok(true)
    }

    /// Stamps a command with its step: now goes to the world, a later step waits in
    /// [`Self::scheduled`].
    fn stamp(&mut self, id: u64, when: When, command: Command) {
        let world = &mut self.attempt.run.world;
        let now = world.step_index();
        let step = match when {
            When::Now => now,
            When::AtStep(k) => k,
            When::AtTime(t) if t.is_finite() && t > 0.0 => (t / world.dt_s()).round() as u64,
            When::AtTime(_) => now,
        };
        if step <= now {
            world.submit(now, command);
            return;
        }
        let at = self.scheduled.partition_point(|c| c.step <= step);
        self.scheduled.insert(at, Scheduled { id, step, command });
    }

    /// Hands the commands due at the current step to the world, in (step, arrival) order.
    fn release_due(&mut self) {
        let world = &mut self.attempt.run.world;
        let now = world.step_index();
        let due = self.scheduled.partition_point(|c| c.step <= now);
        for c in self.scheduled.drain(..due) {
            world.submit(now, c.command);
        }
    }

    fn set_paused(&mut self, p: bool) {
        if p != self.paused {
            self.paused = p;
            self.restart_clock();
        }
    }

    fn measure_ratio(&mut self, now: Instant) {
        if !self.running() || self.config.pacing == Pacing::Manual {
            return;
        }
        let t = self.attempt.run.world.time_s();
        self.window.push_back((now, t));
        while self.window.front().is_some_and(|(w, _)| now.duration_since(*w).as_secs_f64() > RATIO_WINDOW_S) {
            self.window.pop_front();
        }
        if let Some((w0, t0)) = self.window.front() {
            let wall = now.duration_since(*w0).as_secs_f64();
            if wall >= 0.5 {
                let requested = if self.config.pacing == Pacing::RealTime { self.scale } else { 1.0 };
                self.ratio = (t - t0) / wall / requested;
            }
        }
    }

    fn publish(&mut self) {
        self.seq += 1;
        self.jitter.update(false);
        let pacing = self.pacing_stats();
        self.follow_trainee();
        let snap = self.out.input_buffer_mut();
        snap.fill(&self.attempt.run.world);
        snap.fill_capability(&self.attempt.run.world, self.capability.as_ref().and_then(|(_, t)| t.as_deref()));
        snap.fill_ghost(&self.attempt.run.world, self.capability.as_ref().and_then(|(_, t)| t.as_deref()));
        snap.seq = self.seq;
        snap.attempt = self.attempt_no;
        snap.scenario.clone_from(&self.scenario.name);
        snap.total_steps = self.attempt.run.total_steps();
        snap.paused = self.paused;
        snap.finished = self.attempt.run.done();
        snap.failure.clone_from(&self.attempt.failure);
        snap.pacing = pacing;
        if snap.events_total != self.tail.revision || snap.events.len() != self.tail.lines().len() {
            snap.events.clear();
            snap.events.extend(self.tail.lines().cloned());
            snap.events_total = self.tail.revision;
        }
        let dt = self.scenario.dt_s;
        snap.pending.clear();
        snap.pending.extend(self.scheduled.iter().map(|c| PendingCommand {
            id: c.id,
            step: c.step,
            time_s: c.step as f64 * dt,
            text: c.command.describe(),
        }));
        if snap.exercise != self.attempt.exercise_view {
            snap.exercise.clone_from(&self.attempt.exercise_view);
        }
        if snap.out_dir != self.attempt.out_dir {
            snap.out_dir.clone_from(&self.attempt.out_dir);
        }
        self.out.publish();
    }

    fn run(mut self) -> Result<PhysicsReport> {
        self.publish();
        let mut replies = Vec::new();
        let result = self.run_loop(&mut replies);
        let closed = self.attempt.close();
        if let Some(t) = self.telemetry.take()
            && let Err(e) = t.finish()
        {
            eprintln!("telemetry: {e}");
        }
        result?;
        closed?;
        self.jitter.update(true);
        Ok(PhysicsReport { pacing: self.pacing_stats(), steps: self.steps, run_dirs: self.run_dirs })
    }

    fn run_loop(&mut self, replies: &mut Vec<Sender<()>>) -> Result<()> {
        loop {
            let pacing = self.config.pacing;
            let deadline = match pacing {
                Pacing::Manual => None,
                _ if !self.running() => Some(Instant::now() + Duration::from_secs_f64(IDLE_WAKE_S)),
                Pacing::RealTime => Some(self.clock.next_due()),
                Pacing::Unpaced => Some(Instant::now()),
            };
            let first = match deadline {
                None => match self.rx.recv() {
                    Ok(m) => Some(m),
                    Err(_) => return Ok(()),
                },
                Some(d) => match self.rx.recv_deadline(d) {
                    Ok(m) => Some(m),
                    Err(RecvTimeoutError::Timeout) => None,
                    Err(RecvTimeoutError::Disconnected) => return Ok(()),
                },
            };
            let now = Instant::now();
            if first.is_none()
                && pacing == Pacing::RealTime
                && self.running()
                && let Some(d) = deadline
            {
                self.jitter.push(now.saturating_duration_since(d).as_secs_f64() * 1e3);
            }
            let mut changed = first.is_some();
            let mut next = first;
            while let Some(msg) = next {
                if !self.handle(msg, replies)? {
                    return Ok(());
                }
                next = match self.rx.try_recv() {
                    Ok(m) => Some(m),
                    Err(TryRecvError::Empty) => None,
                    Err(TryRecvError::Disconnected) => return Ok(()),
                };
            }
            if self.running() {
                match pacing {
                    Pacing::RealTime => {
                        let (n, dropped) = self.clock.take_due(Instant::now());
                        self.dropped += dropped;
                        if n > 0 {
                            self.step_n(n)?;
                            changed = true;
                        }
                    }
                    Pacing::Unpaced => {
                        let start = Instant::now();
                        while self.running() && start.elapsed().as_secs_f64() < UNPACED_BATCH_S {
                            self.step_n(16)?;
                        }
                        changed = true;
                    }
                    Pacing::Manual => {}
                }
            }
            self.measure_ratio(Instant::now());
            if changed || deadline.is_some_and(|d| now >= d) || !replies.is_empty() {
                self.publish();
            }
            for r in replies.drain(..) {
                let _ = r.send(());
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clock_bounds_catch_up_and_drops_the_rest() {
        let mut c = Clock::new(0.02, 1.0);
        let now = c.origin + Duration::from_secs_f64(0.02 * 12.5);
        assert_eq!(c.take_due(now), (5, 7));
        assert_eq!(c.ticks, 12);
        let later = c.origin + Duration::from_secs_f64(0.02 * 14.0 + 1e-6);
        assert_eq!(c.take_due(later), (2, 0));
        assert!(c.next_due() > later);
    }

    #[test]
    fn time_scale_steps() {
        assert_eq!(step_time_scale(1.0, true), 2.0);
        assert_eq!(step_time_scale(1.0, false), 0.5);
        assert_eq!(step_time_scale(10.0, true), 10.0);
        assert_eq!(step_time_scale(0.25, false), 0.25);
        assert_eq!(clamp_time_scale(100.0), 10.0);
        assert_eq!(clamp_time_scale(f64::NAN), 1.0);
    }

    #[test]
    fn attempt_dirs_are_siblings() {
        let d = Path::new("runs/escort");
        assert_eq!(attempt_dir(d, 0), PathBuf::from("runs/escort"));
        assert_eq!(attempt_dir(d, 1), PathBuf::from("runs/escort-2"));
    }
}
