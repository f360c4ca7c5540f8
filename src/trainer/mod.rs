//! The interactive trainer: a fixed-rate physics thread, the instruments and the 3D view in one
//! window.
//!
//! ```text
//!  gilrs pad ─┐                                         ┌─► run folder: timeseries.csv, events.log,
//!  keyboard ──┼─► tugsim_ui::Controls ─► Command ─┐      │   run.json (journal), summary.json
//!  instructor ┴─► console_ui ──────────► Command ─┤      ├─► Rerun telemetry (optional)
//!                                                ▼      │
//!                crossbeam channel (When::Now / AtStep / AtTime → the step it applies at)
//!                                                ▼      │
//!                 physics thread: Run::step at the scenario's dt, paced to wall time × scale,
//!                 ≤ 5 steps of catch-up per wake, achieved/requested speed measured
//!                                                │ Snapshot (triple buffer, latest wins)
//!                                                ▼
//!        UI thread (eframe): History (tracks, trends) ─► ConsoleView ─► console_ui
//!                                                    └─► SceneFrame ─► SceneRenderer ─► egui image
//! ```
//!
//! * [`physics`]: the thread, its handle, pacing, stamping, outputs and reset.
//! * [`snapshot`]: the plain data the thread publishes.
//! * [`event_tail`]: the event log the trainer shows (typed lines, lever movements coalesced).
//! * [`view`]: snapshot → [`tugsim_ui::ConsoleView`] (sailor's units), tracks and trends.
//! * [`scene`]: snapshot → [`tugsim_render::SceneFrame`], cameras.
//! * [`app`]: the [`eframe::App`], live or in debrief mode.
//! * [`debrief_mode`]: a recorded run at a cursor in place of the physics thread
//!   ([`crate::debrief`]).
//! * [`bench`]: `--bench-frames` measurements.
//! * [`instrument_layer`]: the console drawn offscreen at its own rate, copied into each frame.
//! * [`quality`]: the 3D view's render scale (fixed or automatic) and the instruments' rate.
//! * [`priority`]: the software rasteriser's threads below the physics thread.
//! * [`runtime_dir`]: a private `XDG_RUNTIME_DIR` when the session has none.
//!
//! The run folder is the headless runner's, so `tugsim replay RUN_DIR` reproduces a trainer
//! run: the scenario's own events, the manoeuvre's commands and every lever, pad and instructor
//! command are in the journal with the step they were applied at.

pub mod app;
pub mod bench;
pub mod debrief_mode;
pub mod event_tail;
pub mod exercise_view;
pub mod instrument_layer;
pub mod physics;
pub mod priority;
pub mod quality;
pub mod runtime_dir;
pub mod scene;
pub mod snapshot;
pub mod view;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Result, anyhow};

pub use app::{AppOptions, MappingSource, TrainerApp};
pub use physics::{BranchFrom, ExerciseSetup, Pacing, PhysicsConfig, PhysicsHandle, PhysicsReport, When};
pub use snapshot::Snapshot;

/// Default window size [points].
pub const WINDOW_SIZE: [f32; 2] = [1280.0, 720.0];

/// How the command line starts the trainer.
#[derive(Clone, Debug, Default)]
pub struct TrainerOptions {
    /// Run folder (timeseries.csv, events.log, run.json, summary.json).
    pub out_dir: PathBuf,
    /// Rerun telemetry.
    pub telemetry: crate::headless::TelemetryOptions,
    /// Run this many frames as fast as the window allows, print the bench report and exit.
    pub bench_frames: Option<u32>,
    /// Drawing quality (`--render-scale`, `--instruments-hz`).
    pub quality: quality::Quality,
}

/// True when a window can be opened: `DISPLAY` or `WAYLAND_DISPLAY` is set and not empty.
pub fn display_available() -> bool {
    let set = |k: &str| std::env::var_os(k).is_some_and(|v| !v.is_empty());
    set("DISPLAY") || set("WAYLAND_DISPLAY")
}

/// Opens the trainer window on a scenario and runs until it is closed.
pub fn run(scenario: &Path, opts: TrainerOptions) -> Result<ExitCode> {
    run_with(scenario, opts, None)
}

/// Opens the trainer on an exercise: the brief first, then the exercise on its scenario.
pub fn run_exercise(setup: ExerciseSetup, opts: TrainerOptions) -> Result<ExitCode> {
    let scenario = setup.exercise.scenario_file.clone();
    run_with(&scenario, opts, Some(setup))
}

/// Opens a recorded run folder in debrief mode; attempts taken from it go to `db`.
pub fn debrief(run_dir: &Path, db: Option<PathBuf>) -> Result<ExitCode> {
    let record = crate::headless::read_record(run_dir)?;
    run_window(Path::new(&record.scenario), TrainerOptions::default(), None, Some((run_dir.to_path_buf(), db)))
}

fn run_with(scenario: &Path, opts: TrainerOptions, exercise: Option<ExerciseSetup>) -> Result<ExitCode> {
    run_window(scenario, opts, exercise, None)
}

fn run_window(
    scenario: &Path,
    opts: TrainerOptions,
    exercise: Option<ExerciseSetup>,
    debrief: Option<(PathBuf, Option<PathBuf>)>,
) -> Result<ExitCode> {
    let name = exercise.as_ref().map_or_else(|| crate::headless::load(scenario).map(|s| s.name), |e| Ok(e.exercise.name.clone()))?;
    let name = if debrief.is_some() { format!("debrief of {name}") } else { name };
    let title = format!("tugsim — {name}");
    let bench = opts.bench_frames.is_some();
    let mut native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default().with_inner_size(WINDOW_SIZE).with_title(title.clone()).with_app_id("tugsim"),
        renderer: eframe::Renderer::Wgpu,
        depth_buffer: 0,
        multisampling: 1,
        ..Default::default()
    };
    if bench {
        native.wgpu_options.surface =
            egui_wgpu::SurfaceConfig { present_mode: egui_wgpu::wgpu::PresentMode::AutoNoVsync, desired_maximum_frame_latency: Some(2) };
    }
    let options = AppOptions {
        scenario: scenario.to_path_buf(),
        out_dir: opts.out_dir,
        telemetry: opts.telemetry,
        pacing: Pacing::RealTime,
        time_scale: 1.0,
        mapping: MappingSource::Assets,
        gamepad: true,
        bench_frames: opts.bench_frames,
        exercise,
        debrief: debrief.as_ref().map(|(d, _)| d.clone()),
        db: debrief.and_then(|(_, db)| db),
        quality: opts.quality,
        clear_background: true,
    };
    eframe::run_native(&title, native, Box::new(move |cc| Ok(Box::new(TrainerApp::new(cc, options)?))))
        .map_err(|e| anyhow!("the trainer window failed: {e}"))?;
    Ok(ExitCode::SUCCESS)
}
