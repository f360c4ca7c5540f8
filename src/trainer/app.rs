//! The trainer window: an [`eframe::App`] that reads the latest physics snapshot each frame,
//! maps pad and keys to commands, lays out the console around the 3D view and renders the scene.
//!
//! Per frame:
//! 1. [`eframe::App::logic`]: read the newest [`Snapshot`] (never waits), update the history
//!    (tracks, trends), build the [`ConsoleView`]; poll the [`Controls`] (gilrs pad and keyboard)
//!    and send each `ControlEvent::Sim` command to the physics thread stamped [`When::Now`];
//!    handle `ControlEvent::Ui` actions (camera, pause, time scale, reset, help, instructor).
//! 2. [`eframe::App::ui`]: [`console_ui`] draws the top bar, bottom strip, right column and the
//!    instructor station, and returns the free scene rect, the instructor's commands (sent at
//!    their sim time, or now) and button actions; the scene is rendered by
//!    [`SceneRenderer`] into its own colour + depth target (a separate submission on egui's
//!    device and queue, before egui's own), registered once as an egui native texture and shown
//!    as an image filling the scene rect. Mouse drag and scroll over it steer the orbit and plan
//!    cameras.

use std::path::PathBuf;
use std::time::Instant;

use anyhow::Result;
use egui_wgpu::wgpu;
use tugsim_render::{SceneBlit, SceneRenderer};
use tugsim_ui::input::FrameClock;
use tugsim_ui::input::gamepad::GilrsSource;
use tugsim_ui::{
    ConsoleView, ControlEvent, Controls, KeyState, LogKind, LogLine, Mapping, UiAction, UiState, console_ui, scene_placeholder_ui,
};

use super::bench::{BenchQuality, BenchReport, FrameBench};
use super::debrief_mode::DebriefMode;
use super::instrument_layer::InstrumentLayer;
use super::physics::{Pacing, PhysicsConfig, PhysicsHandle, PhysicsReport, When, step_time_scale};
use super::quality::{AutoScale, Quality, RenderScale, quality_note};
use super::scene::{CameraMode, OrbitState, lighting, scene_frame};
use super::snapshot::Snapshot;
use super::view::{History, console_view};
use crate::headless::TelemetryOptions;

/// Where the input mapping comes from.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum MappingSource {
    /// `input/gamepad.toml` in the assets folder.
    #[default]
    Assets,
    /// This file.
    File(PathBuf),
    /// The built-in defaults.
    Builtin,
}

/// How to start the trainer app.
#[derive(Clone, Debug)]
pub struct AppOptions {
    /// Scenario file.
    pub scenario: PathBuf,
    /// Run folder.
    pub out_dir: PathBuf,
    /// Rerun telemetry.
    pub telemetry: TelemetryOptions,
    /// Physics pacing.
    pub pacing: Pacing,
    /// Initial time scale.
    pub time_scale: f64,
    /// Input mapping.
    pub mapping: MappingSource,
    /// Read a gamepad through gilrs (false: keyboard only).
    pub gamepad: bool,
    /// Close after this many timed frames and print the bench report.
    pub bench_frames: Option<u32>,
    /// An exercise on the scenario: the brief is shown first, the physics waits for Start.
    pub exercise: Option<super::ExerciseSetup>,
    /// Open this run folder in debrief mode instead of starting the scenario.
    pub debrief: Option<PathBuf>,
    /// The records database for attempts taken from a debrief (none: not recorded).
    pub db: Option<PathBuf>,
    /// Drawing quality: the 3D view's render scale, the instruments' redraw rate.
    pub quality: Quality,
    /// The window is cleared to the console's background before egui draws (eframe does it with
    /// [`eframe::App::clear_color`]), so the panels need not fill themselves; false where the
    /// frame is cleared to transparent (egui's test harness).
    pub clear_background: bool,
}

impl AppOptions {
    /// Real-time, pad and keyboard, mapping from the assets folder, no telemetry.
    pub fn new(scenario: impl Into<PathBuf>, out_dir: impl Into<PathBuf>) -> Self {
        Self {
            scenario: scenario.into(),
            out_dir: out_dir.into(),
            telemetry: TelemetryOptions::default(),
            pacing: Pacing::RealTime,
            time_scale: 1.0,
            mapping: MappingSource::Assets,
            gamepad: true,
            bench_frames: None,
            exercise: None,
            debrief: None,
            db: None,
            quality: Quality::FULL,
            clear_background: false,
        }
    }
}

/// Loads the mapping; on any problem the defaults, with the warning to show.
pub fn load_mapping(source: &MappingSource) -> (Mapping, Option<String>) {
    let path = match source {
        MappingSource::Builtin => return (Mapping::default(), None),
        MappingSource::File(p) => p.clone(),
        MappingSource::Assets => match crate::assets::assets_dir() {
            Some(a) => a.join("input/gamepad.toml"),
            None => return (Mapping::default(), Some("input: no assets folder found; using the default mapping".to_string())),
        },
    };
    match Mapping::load(&path) {
        Ok(m) => (m, None),
        Err(e) => (Mapping::default(), Some(format!("input: {e}; using the default mapping"))),
    }
}

/// The 3D view's GPU side: the renderer and its target; the [`SceneBlit`] that shows the target
/// lives in egui's callback resources.
struct SceneTarget {
    renderer: SceneRenderer,
}

/// Paint callback: copies the 3D view's target into egui's pass over the scene rect.
struct ScenePaint;

impl egui_wgpu::CallbackTrait for ScenePaint {
    fn paint(&self, _info: egui::PaintCallbackInfo, pass: &mut wgpu::RenderPass<'static>, resources: &egui_wgpu::CallbackResources) {
        if let Some(blit) = resources.get::<SceneBlit>() {
            blit.draw(pass);
        }
    }
}

/// The trainer application.
pub struct TrainerApp {
    options: AppOptions,
    physics: Option<PhysicsHandle>,
    /// Debrief mode: a recorded run at a cursor in place of the physics thread.
    debrief: Option<DebriefMode>,
    /// Every run folder written by this window's physics threads, in order.
    run_dirs: Vec<PathBuf>,
    render_state: Option<egui_wgpu::RenderState>,
    scene: Option<SceneTarget>,
    controls: Controls,
    frame_clock: FrameClock,
    ui_state: UiState,
    history: History,
    view: ConsoleView,
    camera: CameraMode,
    orbit: OrbitState,
    time_scale: f64,
    local_events: Vec<LogLine>,
    synced: bool,
    frames: u64,
    bench: Option<FrameBench>,
    bench_report: Option<BenchReport>,
    scene_px: (u32, u32),
    scene_view_px: (u32, u32),
    report: Option<PhysicsReport>,
    /// The candidate has pressed Start on the brief (or resumed the exercise).
    exercise_started: bool,
    /// The automatic render scale, fed with every frame's duration.
    auto_scale: AutoScale,
    last_frame: Option<Instant>,
    /// The console drawn offscreen at its own rate (when `instruments_hz` > 0 and there is a
    /// GPU device).
    instruments: Option<InstrumentLayer>,
}

impl std::fmt::Debug for TrainerApp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TrainerApp").field("frames", &self.frames).field("camera", &self.camera).finish_non_exhaustive()
    }
}

impl TrainerApp {
    /// Starts the physics thread on the scenario and sets up input and the 3D view.
    pub fn new(cc: &eframe::CreationContext<'_>, options: AppOptions) -> Result<Self> {
        let (mut physics, debrief) = match &options.debrief {
            Some(dir) => (None, Some(DebriefMode::open(dir, Some(0.0))?)),
            None => (
                Some(PhysicsHandle::spawn(PhysicsConfig {
                    scenario: options.scenario.clone(),
                    out_dir: options.out_dir.clone(),
                    telemetry: options.telemetry.clone(),
                    pacing: options.pacing,
                    time_scale: options.time_scale,
                    // An exercise waits for the candidate to read the brief and press Start.
                    start_paused: options.exercise.is_some(),
                    exercise: options.exercise.clone(),
                    branch: None,
                })?),
                None,
            ),
        };
        let mut local_events = Vec::new();
        let (mapping, warning) = load_mapping(&options.mapping);
        if let Some(w) = warning {
            eprintln!("warning: {w}");
            local_events.push(LogLine::new(0.0, LogKind::Info, w));
        }
        let snap = match (&mut physics, &debrief) {
            (Some(p), _) => p.latest().clone(),
            (None, Some(d)) => d.snapshot().clone(),
            (None, None) => Snapshot::default(),
        };
        let history = History::default();
        let tug = snap.tug_vessel().map(|v| v.name.clone()).unwrap_or_default();
        let line = snap.line.as_ref().map(|l| l.name.clone()).unwrap_or_default();
        let controls = if options.gamepad { Controls::new(mapping, &tug, &line) } else { Controls::keyboard_only(mapping, &tug, &line) };
        if let Some(e) = controls.source.as_ref().and_then(GilrsSource::error) {
            local_events.push(LogLine::new(0.0, LogKind::Info, format!("{e}; keyboard only")));
        }
        let render_scale = match options.quality.render_scale {
            RenderScale::Auto => None,
            RenderScale::Fixed(s) => Some(s),
        };
        let ui_state = UiState { mapping, background_cleared: options.clear_background, render_scale, ..UiState::default() };
        let view = console_view(&snap, &history, controls.pad_status(), &local_events);
        let bench = options.bench_frames.map(FrameBench::new);
        let time_scale = if debrief.is_some() { options.time_scale } else { snap.pacing.time_scale };
        Ok(Self {
            options,
            physics,
            debrief,
            run_dirs: Vec::new(),
            render_state: cc.wgpu_render_state.clone(),
            scene: None,
            controls,
            frame_clock: FrameClock::default(),
            ui_state,
            history,
            view,
            camera: CameraMode::default(),
            orbit: OrbitState::default(),
            time_scale,
            local_events,
            synced: false,
            frames: 0,
            bench,
            bench_report: None,
            scene_px: (0, 0),
            scene_view_px: (0, 0),
            report: None,
            exercise_started: false,
            // a software rasteriser starts at the lowest scale (see quality)
            auto_scale: AutoScale::starting_low(
                cc.wgpu_render_state.as_ref().is_some_and(|rs| rs.adapter.get_info().device_type == wgpu::DeviceType::Cpu),
            ),
            last_frame: None,
            instruments: None,
        })
    }

    /// The physics thread (tests advance it step by step).
    pub fn physics(&self) -> Option<&PhysicsHandle> {
        self.physics.as_ref()
    }

    /// The snapshot the last frame showed (the newest one read; this does not look for a newer
    /// one; in debrief mode the state at the cursor).
    pub fn snapshot(&self) -> Option<&Snapshot> {
        if let Some(d) = &self.debrief {
            return Some(d.snapshot());
        }
        self.physics.as_ref().map(PhysicsHandle::current)
    }

    /// The debrief, in debrief mode.
    pub fn debrief(&self) -> Option<&DebriefMode> {
        self.debrief.as_ref()
    }

    /// The debrief, in debrief mode (tests move its cursor).
    pub fn debrief_mut(&mut self) -> Option<&mut DebriefMode> {
        self.debrief.as_mut()
    }

    /// Every run folder this window's physics threads have written, in order.
    pub fn run_dirs(&self) -> &[PathBuf] {
        &self.run_dirs
    }

    /// The console view of the last frame.
    pub fn view(&self) -> &ConsoleView {
        &self.view
    }

    /// The console state (palette, overlays, instructor inputs).
    pub fn ui_state_mut(&mut self) -> &mut UiState {
        &mut self.ui_state
    }

    /// The current camera.
    pub fn camera(&self) -> CameraMode {
        self.camera
    }

    /// The lever set-points and the mapping in use.
    pub fn controls(&self) -> &Controls {
        &self.controls
    }

    /// Frames run so far.
    pub fn frames(&self) -> u64 {
        self.frames
    }

    /// The bench report, once `bench_frames` frames have run.
    pub fn bench_report(&self) -> Option<&BenchReport> {
        self.bench_report.as_ref()
    }

    /// Instrument redraws so far when the console is drawn at its own rate (None: every frame,
    /// in the window's own pass).
    pub fn instrument_redraws(&self) -> Option<u64> {
        self.instruments.as_ref().map(InstrumentLayer::redraws)
    }

    /// Size of the 3D view's render target [px] at the last frame (its rect × the render scale).
    pub fn scene_target_px(&self) -> (u32, u32) {
        self.scene_px
    }

    /// Size of the 3D view on screen [px] at the last frame.
    pub fn scene_view_px(&self) -> (u32, u32) {
        self.scene_view_px
    }

    /// The 3D view's render scale now: the top bar's choice, or the automatic one.
    pub fn render_scale(&self) -> f64 {
        self.ui_state.render_scale.unwrap_or_else(|| self.auto_scale.scale())
    }

    /// Feeds the automatic render scale with the time since the last frame and sets the top
    /// bar's note; lowers the background threads (rasteriser, capability tables) below the physics
    /// thread as they appear.
    fn pace_quality(&mut self) {
        let now = Instant::now();
        if let Some(last) = self.last_frame.replace(now)
            && self.ui_state.render_scale.is_none()
        {
            self.auto_scale.frame(now.duration_since(last).as_secs_f64() * 1e3);
        }
        self.ui_state.quality_note = quality_note(self.ui_state.render_scale, &self.auto_scale);
        if self.frames <= 2 || self.frames.is_multiple_of(30) {
            super::priority::lower_background_threads();
        }
    }

    /// Stops the physics thread (closing the run folder) and returns its report.
    pub fn shutdown(&mut self) -> Option<&PhysicsReport> {
        if let Some(p) = self.physics.take() {
            match p.shutdown() {
                Ok(r) => {
                    self.run_dirs.extend(r.run_dirs.iter().cloned());
                    self.report = Some(r);
                }
                Err(e) => eprintln!("physics: {e:#}"),
            }
        }
        self.report.as_ref()
    }

    fn note(&mut self, text: String) {
        eprintln!("trainer: {text}");
        let t = self.view.sim_time_s;
        self.local_events.push(LogLine::new(t, LogKind::Info, text));
    }

    /// Closes the live attempt and opens it in debrief mode with the cursor at `at_s` (F6
    /// during an exercise, or Debrief on the end-of-exercise screen).
    pub fn open_debrief(&mut self, at_s: f64) {
        if self.physics.is_none() {
            return;
        }
        let Some(dir) = self.shutdown().and_then(|r| r.run_dirs.last().cloned()) else { return };
        match DebriefMode::open(&dir, Some(at_s)) {
            Ok(d) => {
                self.debrief = Some(d);
                self.local_events.clear();
            }
            Err(e) => self.note(format!("cannot open the debrief of {}: {e:#}", dir.display())),
        }
    }

    /// "Take control here": the run at the debrief's cursor goes on live as a new attempt in its
    /// own folder (the trainee's later commands dropped, the exercise's triggers re-armed).
    pub fn take_control(&mut self) {
        let Some(d) = &self.debrief else { return };
        let (from, out_dir) = d.branch_here();
        let db = self.options.exercise.as_ref().and_then(|e| e.db.clone()).or_else(|| self.options.db.clone());
        let exercise = match d.exercise_setup(db) {
            Ok(e) => e,
            Err(e) => return self.note(format!("cannot take control: {e:#}")),
        };
        let config = PhysicsConfig {
            scenario: PathBuf::from(&d.timeline().record.scenario),
            out_dir,
            telemetry: self.options.telemetry.clone(),
            pacing: self.options.pacing,
            time_scale: self.time_scale.clamp(super::physics::TIME_SCALE_RANGE.0, super::physics::TIME_SCALE_RANGE.1),
            // The trainee gets the levers in hand first: Space (or the clock's button) goes on.
            start_paused: true,
            exercise,
            branch: Some(from),
        };
        let history = d.history().clone();
        match PhysicsHandle::spawn(config) {
            Ok(p) => {
                self.physics = Some(p);
                self.debrief = None;
                self.history = history;
                self.synced = false;
                self.exercise_started = true;
                self.refresh();
            }
            Err(e) => self.note(format!("cannot take control: {e:#}")),
        }
    }

    /// Handles a UI action from a key, a pad button or a console button.
    pub fn handle_action(&mut self, action: UiAction) {
        if self.ui_state.apply(action) {
            return;
        }
        if let Some(d) = &mut self.debrief {
            match action {
                UiAction::CycleCamera => self.camera = self.camera.next(),
                UiAction::TogglePause => d.toggle_play(),
                UiAction::TimeScaleUp | UiAction::TimeScaleDown => d.step_speed(action == UiAction::TimeScaleUp),
                _ => {}
            }
            return;
        }
        if action == UiAction::Rewind {
            let t = self.view.sim_time_s;
            return self.open_debrief(t);
        }
        let Some(p) = &self.physics else { return };
        match action {
            UiAction::CycleCamera => self.camera = self.camera.next(),
            UiAction::TogglePause => p.toggle_pause(),
            UiAction::TimeScaleUp | UiAction::TimeScaleDown => {
                self.time_scale = step_time_scale(self.time_scale, action == UiAction::TimeScaleUp);
                p.set_time_scale(self.time_scale);
            }
            UiAction::Reset => {
                p.reset();
                self.synced = false;
            }
            UiAction::SwitchPadMode(mode) => {
                let t = self.view.sim_time_s;
                self.local_events.push(LogLine::new(t, LogKind::Info, format!("pad mode: {}", mode.label())));
            }
            UiAction::Rewind
            | UiAction::ToggleHelp
            | UiAction::ToggleInstructor
            | UiAction::CyclePalette
            | UiAction::ToggleMapOrientation => {}
        }
    }

    /// Sends input events: commands to the physics thread (now), actions to [`Self::handle_action`].
    pub fn handle_events(&mut self, events: Vec<ControlEvent>) {
        for e in events {
            match e {
                ControlEvent::Sim(cmd) => {
                    if let Some(p) = &self.physics {
                        let _ = p.send(When::Now, cmd);
                    }
                }
                ControlEvent::Ui(a) => self.handle_action(a),
            }
        }
    }

    /// Reads the newest snapshot and rebuilds the view.
    fn refresh(&mut self) {
        if let Some(d) = &self.debrief {
            self.view = console_view(d.snapshot(), d.history(), self.controls.pad_status(), &self.local_events);
            self.view.paused = !d.playing();
            self.view.time_scale = d.speed();
            return;
        }
        let Some(p) = &mut self.physics else { return };
        let snap = p.latest();
        if self.history.observe(snap) {
            self.synced = false;
            self.local_events.retain(|l| l.t_s <= snap.time_s);
        }
        self.time_scale = snap.pacing.time_scale;
        self.view = console_view(snap, &self.history, self.controls.pad_status(), &self.local_events);
        // A new attempt, or the instructor gave the trainee another tug: the levers start
        // from where that tug's are.
        if !self.synced || self.controls.levers.vessel != self.view.tug_name {
            self.controls.levers.sync_from_view(&self.view);
            self.synced = true;
        }
    }

    fn render_scene(&mut self, ui: &mut egui::Ui, rect: egui::Rect) {
        let ppp = ui.ctx().pixels_per_point();
        self.scene_view_px = ((rect.width() * ppp).round().max(0.0) as u32, (rect.height() * ppp).round().max(0.0) as u32);
        let scale = self.render_scale();
        let w = (rect.width() * ppp * scale as f32).round().max(0.0) as u32;
        let h = (rect.height() * ppp * scale as f32).round().max(0.0) as u32;
        let enlarged = scale < 1.0;
        let pal = self.ui_state.pal();
        let (Some(rs), Some(snap)) = (&self.render_state, self.snapshot()) else {
            scene_placeholder_ui(ui, rect, &pal);
            return;
        };
        if w < 8 || h < 8 {
            return;
        }
        let history = self.debrief.as_ref().map_or(&self.history, DebriefMode::history);
        let frame = scene_frame(snap, history, self.camera, &self.orbit, lighting(self.ui_state.palette));
        let target = match &mut self.scene {
            Some(t) => {
                if t.renderer.size() != (w, h) {
                    t.renderer.resize(&rs.device, w, h);
                    bind_blit(rs, &t.renderer, enlarged);
                }
                t
            }
            None => {
                let renderer = SceneRenderer::new(&rs.device, w, h);
                rs.renderer.write().callback_resources.insert(SceneBlit::new(&rs.device, rs.target_format));
                bind_blit(rs, &renderer, enlarged);
                self.scene.insert(SceneTarget { renderer })
            }
        };
        let mut encoder = rs.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("tugsim scene") });
        target.renderer.render(&rs.device, &rs.queue, &mut encoder, &frame);
        rs.queue.submit([encoder.finish()]);
        self.scene_px = target.renderer.size();
        ui.painter().add(egui_wgpu::Callback::new_paint_callback(rect, ScenePaint));
    }

    /// Labels over the 3D view: camera, and big state words (paused, complete, stopped).
    fn scene_overlay(&self, ui: &egui::Ui, rect: egui::Rect) {
        let pal = self.ui_state.pal();
        let painter = ui.painter_at(rect);
        let text = format!("CAMERA  {}   (C: next)", self.camera.label());
        let font = egui::FontId::proportional(13.0);
        let galley = painter.layout_no_wrap(text, font, pal.regular);
        let at = rect.left_top() + egui::vec2(10.0, 8.0);
        painter.rect_filled(egui::Rect::from_min_size(at, galley.size()).expand(4.0), 3.0, pal.background.gamma_multiply(0.75));
        painter.galley(at, galley, pal.regular);
        let legend = [
            ("LINE PULL", super::scene::LINE_FORCE_COLOUR),
            ("THRUST", super::scene::THRUST_COLOUR),
            ("HULL FORCE", super::scene::HULL_FORCE_COLOUR),
        ];
        let mut x = rect.right() - 10.0;
        for (name, c) in legend.iter().rev() {
            let colour = egui::Color32::from_rgb((c[0] * 255.0) as u8, (c[1] * 255.0) as u8, (c[2] * 255.0) as u8);
            let g = painter.layout_no_wrap((*name).to_string(), egui::FontId::proportional(12.0), pal.regular);
            let swatch = 10.0;
            x -= g.size().x + swatch + 4.0;
            let pos = egui::pos2(x, rect.top() + 8.0);
            let bg = egui::Rect::from_min_size(pos, egui::vec2(swatch + 4.0 + g.size().x, g.size().y)).expand(3.0);
            painter.rect_filled(bg, 3.0, pal.background.gamma_multiply(0.75));
            let sw = egui::Rect::from_center_size(egui::pos2(pos.x + swatch / 2.0, pos.y + g.size().y / 2.0), egui::vec2(swatch, swatch));
            painter.rect_filled(sw, 2.0, colour);
            painter.galley(egui::pos2(pos.x + swatch + 4.0, pos.y), g, pal.regular);
            x -= 12.0;
        }
        let banner = match self.snapshot() {
            _ if self.debrief.is_some() => None,
            Some(s) if s.failure.is_some() => Some(("SIMULATION STOPPED", pal.alarm)),
            Some(s) if s.finished => Some(("EXERCISE COMPLETE", pal.caution)),
            Some(s) if s.paused => Some(("PAUSED", pal.regular)),
            _ => None,
        };
        if let Some((word, colour)) = banner {
            let g = painter.layout_no_wrap(word.to_string(), egui::FontId::proportional(28.0), colour);
            let pos = rect.center_top() + egui::vec2(-g.size().x / 2.0, 40.0);
            painter.rect_filled(egui::Rect::from_min_size(pos, g.size()).expand(8.0), 4.0, pal.background.gamma_multiply(0.8));
            painter.galley(pos, g, colour);
        }
    }
}

impl eframe::App for TrainerApp {
    fn clear_color(&self, _visuals: &egui::Visuals) -> [f32; 4] {
        self.ui_state.pal().background.to_normalized_gamma_f32()
    }

    fn logic(&mut self, ctx: &egui::Context, _frame: &mut eframe::Frame) {
        let dt = self.frame_clock.tick(ctx.input(|i| i.time));
        if let Some(d) = &mut self.debrief {
            d.tick(dt);
        }
        self.refresh();
        let keys = if self.instruments.as_ref().is_some_and(InstrumentLayer::wants_keyboard) {
            KeyState::default()
        } else {
            KeyState::from_ctx(ctx)
        };
        self.controls.levers.frozen = self.view.paused || self.debrief.is_some();
        let events = self.controls.update(&keys, dt as f32);
        self.handle_events(events);
        ctx.request_repaint();
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.frames += 1;
        let mut take_control = false;
        self.pace_quality();
        let hz = self.options.quality.instruments_hz;
        let mut out = match &self.render_state {
            Some(rs) if hz > 0.0 => {
                let layer = self.instruments.get_or_insert_with(|| InstrumentLayer::new(rs));
                layer.frame(ui.ctx(), rs, &self.view, &mut self.ui_state, hz)
            }
            _ => console_ui(ui, &self.view, &mut self.ui_state),
        };
        if let Some(d) = &mut self.debrief {
            let (scene, bar_rect) = tugsim_ui::split_scene_rect(out.scene_rect);
            out.scene_rect = scene;
            let bar = tugsim_ui::debrief_ui(ui, bar_rect, &d.view(), &self.ui_state.pal());
            take_control = d.apply(&bar);
        }
        if let Some(ex) = self.snapshot().and_then(|s| s.exercise.clone()) {
            // Resuming with the pause key also starts the exercise.
            self.exercise_started |= !self.view.paused && self.view.sim_time_s > 0.0;
            let live = self.debrief.is_none();
            let shown = tugsim_ui::ExerciseView { started: self.exercise_started || !live, ..ex };
            match tugsim_ui::exercise_window(ui.ctx(), &shown, &self.ui_state.pal(), live) {
                tugsim_ui::ExerciseAction::Start => {
                    self.exercise_started = true;
                    if let Some(p) = &self.physics {
                        p.set_paused(false);
                    }
                }
                tugsim_ui::ExerciseAction::Debrief => self.open_debrief(0.0),
                tugsim_ui::ExerciseAction::None => {}
            }
        }
        if take_control {
            self.take_control();
        }
        if let Some(p) = &self.physics {
            for (at, cmd) in out.commands {
                p.send(at.map_or(When::Now, When::AtTime), cmd);
            }
            for id in out.cancels {
                p.cancel(id);
            }
        }
        for a in out.actions {
            self.handle_action(a);
        }
        let rect = out.scene_rect;
        if rect.is_positive() {
            let response = ui.interact(rect, ui.make_persistent_id("tugsim_scene"), egui::Sense::click_and_drag());
            response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, "3D view"));
            if response.dragged() {
                let d = response.drag_delta();
                if self.camera != CameraMode::Orbit && d.length() > 2.0 && self.camera != CameraMode::TopDown {
                    self.camera = CameraMode::Orbit;
                }
                self.orbit.drag(d.x, d.y);
            }
            if response.hovered() {
                let scroll = ui.input(|i| i.smooth_scroll_delta.y);
                if scroll != 0.0 {
                    self.orbit.zoom(self.camera, scroll);
                }
            }
            self.render_scene(ui, rect);
            if let Some(layer) = &self.instruments {
                layer.paint(ui.painter(), ui.ctx().content_rect());
            }
            self.scene_overlay(ui, rect);
        }
        let bench_done = self.bench.as_mut().is_some_and(FrameBench::frame);
        if self.bench.as_ref().is_some_and(FrameBench::timing_started)
            && let Some(p) = &self.physics
        {
            // start-up (window, pipelines, capability tables) is not what the bench measures
            p.restart_pacing_stats();
        }
        if bench_done
            && self.bench_report.is_none()
            && let Some(b) = &self.bench
        {
            let pacing = self.physics.as_ref().map(|p| p.current().pacing).unwrap_or_default();
            let quality = BenchQuality {
                render_scale: self.render_scale(),
                auto: self.ui_state.render_scale.is_none(),
                instruments_hz: self.options.quality.instruments_hz,
            };
            let report = b.report(pacing, self.scene_px, quality);
            println!("{report}");
            self.bench_report = Some(report);
            ui.ctx().send_viewport_cmd(egui::ViewportCommand::Close);
        }
    }

    fn on_exit(&mut self) {
        self.shutdown();
        for d in &self.run_dirs {
            println!("trainer: outputs in {}", d.display());
        }
    }
}

/// Points the blit at the renderer's (new) target.
fn bind_blit(rs: &egui_wgpu::RenderState, renderer: &SceneRenderer, enlarged: bool) {
    if let Some(blit) = rs.renderer.write().callback_resources.get_mut::<SceneBlit>() {
        blit.bind(&rs.device, renderer.color_view(), enlarged);
    }
}
