//! Input: gamepad and keyboard mapped to sim commands and UI actions by pure functions.
//!
//! ```text
//! gilrs ──► GilrsSource::poll ──► PadState ─┐
//!                                           ├─► map_pad / map_keys ──► LeverState ──► Vec<ControlEvent>
//! egui::InputState ──► KeyState ────────────┘        (set-points persist between frames)
//! ```
//!
//! [`LeverState`] holds the set-points (azimuth and throttle per unit, the winch request and
//! brake, the pad mode) and what was last sent, so a command leaves only when a set-point moved by
//! more than a small step ([`AZIMUTH_STEP_DEG`], [`THROTTLE_STEP`], [`WINCH_SPEED_STEP_M_S`]), or
//! when it has settled on a value not yet sent: the physics thread is not flooded, and the last
//! value always arrives. When the pad disconnects the levers keep their set-points and the
//! keyboard works at once; [`LeverState::pad_status`] raises the console alert.

pub mod bindings;
pub mod gamepad;
pub mod keyboard;
pub mod mapping;
pub mod pad;

use tugsim_sim::command::{Command, WinchAction};

pub use keyboard::{KEY_BINDINGS, KeyBinding, KeyControl, KeyState, map_keys};
pub use mapping::{Mapping, MappingError, PadAction, PadMode};
pub use pad::{ButtonSet, PadButton, PadState, map_pad};

use crate::view::{ConsoleView, PadStatus};

/// Smallest azimuth change sent while a lever moves [°].
pub const AZIMUTH_STEP_DEG: f64 = 0.5;
/// Smallest throttle change sent while a lever moves [lever fraction].
pub const THROTTLE_STEP: f64 = 0.005;
/// Smallest winch speed change sent while a trigger moves [m/s].
pub const WINCH_SPEED_STEP_M_S: f64 = 0.02;
/// Winch speeds below this are "stopped" [m/s].
const WINCH_IDLE_M_S: f64 = 1e-3;

/// A UI action (handled by the console or the trainer, not sent to the model).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum UiAction {
    /// Next camera.
    CycleCamera,
    /// Pause or resume the simulation.
    TogglePause,
    /// Show or hide the help overlay.
    ToggleHelp,
    /// Show or hide the instructor station.
    ToggleInstructor,
    /// Faster time scale.
    TimeScaleUp,
    /// Slower time scale.
    TimeScaleDown,
    /// Reset the exercise.
    Reset,
    /// Rewind: the attempt so far on the debrief timeline, to take control from an earlier
    /// moment.
    Rewind,
    /// Next palette.
    CyclePalette,
    /// Mini-map north-up / ship-up.
    ToggleMapOrientation,
    /// The pad mode changed (already applied to the levers).
    SwitchPadMode(PadMode),
}

/// What the input mapping produces.
#[derive(Clone, Debug, PartialEq)]
pub enum ControlEvent {
    /// A command for the model.
    Sim(Command),
    /// An action for the console or the trainer.
    Ui(UiAction),
}

/// One unit's lever set-points.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct UnitLevers {
    /// Azimuth set-point [°], −180 … 180, 0 = thrust ahead, +90 = to starboard.
    pub azimuth_deg: f64,
    /// Throttle set-point, 0 … 1.
    pub throttle: f64,
}

/// Lever set-points and toggles that persist between frames.
#[derive(Clone, Debug, PartialEq)]
pub struct LeverState {
    /// The tug the lever commands go to.
    pub vessel: String,
    /// The towline the winch commands go to.
    pub line: String,
    /// Set-points per unit (0 = port, 1 = starboard).
    pub units: [UnitLevers; 2],
    /// Winch speed request [m/s], positive paying out, 0 = stopped.
    pub winch_speed_m_s: f64,
    /// Winch brake wanted on while the drum is stopped (off = render/recover).
    pub winch_brake: bool,
    /// Current pad mode.
    pub pad_mode: PadMode,
    /// The pad was connected at the last frame.
    pub pad_connected: bool,
    /// A pad has been connected in this session.
    pub pad_seen: bool,
    /// Pause requested by the pause control (toggles on each press).
    pub paused: bool,
    /// Number of camera-cycle presses (the trainer takes it modulo its camera count).
    pub camera: usize,
    /// Input to the model is held (the simulation is paused): see [`Controls::map_frame`].
    pub frozen: bool,
    /// The keyboard drives the winch (PgUp / PgDn held at the last frame).
    pub(crate) keyboard_winch: bool,
    sent: Sent,
    checked: Sent,
}

/// Last values sent (or seen at the last check).
#[derive(Clone, Debug, PartialEq)]
struct Sent {
    azimuth_deg: [f64; 2],
    throttle: [f64; 2],
    winch: WinchAction,
}

/// Signed difference `a − b` of two angles, −180 … 180 [°].
pub fn angle_diff_deg(a: f64, b: f64) -> f64 {
    wrap_deg(a - b)
}

/// Wraps an angle to (−180, 180] [°].
pub fn wrap_deg(deg: f64) -> f64 {
    if !deg.is_finite() {
        return 0.0;
    }
    let mut a = deg % 360.0;
    if a <= -180.0 {
        a += 360.0;
    } else if a > 180.0 {
        a -= 360.0;
    }
    a
}

impl LeverState {
    /// Levers at rest (azimuths ahead, throttles idle, brake on) for a tug and its towline,
    /// counted as already sent.
    pub fn new(vessel: impl Into<String>, line: impl Into<String>, mapping: &Mapping) -> Self {
        let sent = Sent { azimuth_deg: [0.0; 2], throttle: [0.0; 2], winch: WinchAction::Hold };
        Self {
            vessel: vessel.into(),
            line: line.into(),
            units: [UnitLevers::default(); 2],
            winch_speed_m_s: 0.0,
            winch_brake: true,
            pad_mode: mapping.pad.mode,
            pad_connected: false,
            pad_seen: false,
            paused: false,
            camera: 0,
            frozen: false,
            keyboard_winch: false,
            checked: sent.clone(),
            sent,
        }
    }

    /// Takes the set-points the model has now (commanded azimuth, throttle, winch brake and
    /// pause) as the lever positions, without sending anything. Call it at start and after a
    /// reset, so that the first lever movement starts from where the model is.
    pub fn sync_from_view(&mut self, view: &ConsoleView) {
        self.vessel.clone_from(&view.tug_name);
        self.line.clone_from(&view.line_name);
        for (lever, unit) in self.units.iter_mut().zip(&view.units) {
            lever.azimuth_deg = wrap_deg(unit.azimuth_cmd_deg);
            lever.throttle = unit.throttle_cmd.clamp(0.0, 1.0);
        }
        self.winch_speed_m_s = 0.0;
        self.winch_brake = view.winch.brake_on;
        self.paused = view.paused;
        let sent = Sent {
            azimuth_deg: [self.units[0].azimuth_deg, self.units[1].azimuth_deg],
            throttle: [self.units[0].throttle, self.units[1].throttle],
            winch: self.winch_action(None),
        };
        self.checked = sent.clone();
        self.sent = sent;
    }

    /// The pad as the console shows it.
    pub fn pad_status(&self, name: &str) -> PadStatus {
        PadStatus { connected: self.pad_connected, seen: self.pad_seen, mode: self.pad_mode, name: name.to_string() }
    }

    /// The winch action the current request stands for. Rendering uses the mapping's set-point.
    pub fn winch_action(&self, mapping: Option<&Mapping>) -> WinchAction {
        let v = self.winch_speed_m_s;
        if v > WINCH_IDLE_M_S {
            WinchAction::PayOut { speed_m_s: v }
        } else if v < -WINCH_IDLE_M_S {
            WinchAction::HeaveIn { speed_m_s: -v }
        } else if self.winch_brake {
            WinchAction::Hold
        } else {
            let w = mapping.map_or_else(|| Mapping::default().winch, |m| m.winch);
            WinchAction::Render { set_tension_t: f64::from(w.render_set_tension_t), dead_band_t: f64::from(w.render_dead_band_t) }
        }
    }

    /// Applies the lever-side toggle of a UI action (pause, camera count) and wraps it.
    pub(crate) fn ui_action(&mut self, action: UiAction) -> ControlEvent {
        match action {
            UiAction::TogglePause => self.paused = !self.paused,
            UiAction::CycleCamera => self.camera = self.camera.wrapping_add(1),
            _ => {}
        }
        ControlEvent::Ui(action)
    }

    /// The commands for the set-points that moved since they were last sent.
    pub(crate) fn emit_changes(&mut self, mapping: &Mapping) -> Vec<ControlEvent> {
        let mut out = Vec::new();
        for u in 0..2 {
            let az = self.units[u].azimuth_deg;
            let d = angle_diff_deg(az, self.sent.azimuth_deg[u]).abs();
            let settled = az == self.checked.azimuth_deg[u];
            if d >= AZIMUTH_STEP_DEG || (d > 0.0 && settled) {
                out.push(ControlEvent::Sim(Command::SetAzimuth { vessel: self.vessel.clone(), unit: u, deg: az }));
                self.sent.azimuth_deg[u] = az;
            }
            self.checked.azimuth_deg[u] = az;

            let thr = self.units[u].throttle;
            let d = (thr - self.sent.throttle[u]).abs();
            let settled = thr == self.checked.throttle[u];
            let at_end = thr <= 0.0 || thr >= 1.0;
            if d >= THROTTLE_STEP || (d > 0.0 && (settled || at_end)) {
                out.push(ControlEvent::Sim(Command::SetThrottle { vessel: self.vessel.clone(), unit: u, frac: thr }));
                self.sent.throttle[u] = thr;
            }
            self.checked.throttle[u] = thr;
        }

        let action = self.winch_action(Some(mapping));
        let settled = action == self.checked.winch;
        if winch_differs(&action, &self.sent.winch, settled) {
            out.push(ControlEvent::Sim(Command::Winch { line: self.line.clone(), action: action.clone() }));
            self.sent.winch = action.clone();
        }
        self.checked.winch = action;
        out
    }
}

fn winch_speed(a: &WinchAction) -> Option<f64> {
    match a {
        WinchAction::PayOut { speed_m_s } => Some(*speed_m_s),
        WinchAction::HeaveIn { speed_m_s } => Some(-*speed_m_s),
        _ => None,
    }
}

/// Whether a winch action must be sent: a different mode, or a speed moved by a step (or settled
/// on a new value).
fn winch_differs(now: &WinchAction, sent: &WinchAction, settled: bool) -> bool {
    match (winch_speed(now), winch_speed(sent)) {
        (Some(a), Some(b)) if a.signum() == b.signum() => {
            let d = (a - b).abs();
            d >= WINCH_SPEED_STEP_M_S || (d > 0.0 && settled)
        }
        _ => now != sent,
    }
}

/// Longest frame gap counted as holding a key [s]: a longer stall (the window dragged or
/// hidden) counts as this much, so a held key cannot jump a lever across its range.
pub const MAX_FRAME_DT_S: f64 = 0.5;

/// Frame time for the held-key and stick rates, from the UI's clock (wall time in the trainer,
/// simulated time in tests): the difference of successive frame times, so the held time adds
/// up to the wall time whatever the frame rate (bounded by [`MAX_FRAME_DT_S`] per frame).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameClock {
    last_s: Option<f64>,
}

impl FrameClock {
    /// The time since the previous frame [s] for a frame at `now_s`; 0 on the first frame.
    pub fn tick(&mut self, now_s: f64) -> f64 {
        let dt = self.last_s.map_or(0.0, |l| now_s - l);
        self.last_s = Some(now_s);
        if dt.is_finite() { dt.clamp(0.0, MAX_FRAME_DT_S) } else { 0.0 }
    }
}

/// Everything the trainer needs for input in one place: the mapping, the levers, the last pad
/// state and the gamepad (if any).
pub struct Controls {
    /// The mapping in use.
    pub mapping: Mapping,
    /// Lever set-points.
    pub levers: LeverState,
    /// The pad state of the last frame.
    pub prev_pad: PadState,
    /// The gamepad source; `None` runs keyboard-only.
    pub source: Option<gamepad::GilrsSource>,
}

impl Controls {
    /// Controls with a gamepad source (which quietly has no pad where gilrs cannot run).
    pub fn new(mapping: Mapping, vessel: &str, line: &str) -> Self {
        Self {
            levers: LeverState::new(vessel, line, &mapping),
            mapping,
            prev_pad: PadState::default(),
            source: Some(gamepad::GilrsSource::new()),
        }
    }

    /// Keyboard-only controls.
    pub fn keyboard_only(mapping: Mapping, vessel: &str, line: &str) -> Self {
        Self { levers: LeverState::new(vessel, line, &mapping), mapping, prev_pad: PadState::default(), source: None }
    }

    /// One frame: polls the pad, maps pad and keys, returns the events (pad first). `dt` is the
    /// wall time since the previous frame [s] (see [`FrameClock`]).
    pub fn update(&mut self, keys: &KeyState, dt: f32) -> Vec<ControlEvent> {
        let pad = self.source.as_mut().map(gamepad::GilrsSource::poll).unwrap_or_default();
        self.map_frame(&pad, keys, dt)
    }

    /// [`Self::update`] with a given pad state (tests and replays of input).
    ///
    /// While [`LeverState::frozen`] (the simulation is paused) the levers, triggers and the
    /// winch brake do nothing: the frame is mapped on a copy, only its UI actions (pause,
    /// camera, help, …) and the pad's connection and mode are kept, and no command leaves. The
    /// set-points stay where the model has them, so nothing is queued for the resume.
    pub fn map_frame(&mut self, pad: &PadState, keys: &KeyState, dt: f32) -> Vec<ControlEvent> {
        if !self.levers.frozen {
            let mut events = map_pad(pad, &self.prev_pad, &self.mapping, &mut self.levers, dt);
            events.extend(map_keys(keys, &self.mapping, &mut self.levers, dt));
            self.prev_pad = *pad;
            return events;
        }
        let mut scratch = self.levers.clone();
        let mut events = map_pad(pad, &self.prev_pad, &self.mapping, &mut scratch, dt);
        events.extend(map_keys(keys, &self.mapping, &mut scratch, dt));
        let l = &mut self.levers;
        (l.pad_mode, l.pad_connected, l.pad_seen) = (scratch.pad_mode, scratch.pad_connected, scratch.pad_seen);
        (l.paused, l.camera) = (scratch.paused, scratch.camera);
        events.retain(|e| matches!(e, ControlEvent::Ui(_)));
        self.prev_pad = *pad;
        events
    }

    /// The pad as the console shows it.
    pub fn pad_status(&self) -> PadStatus {
        let name = self.source.as_ref().map(|s| s.pad_name().to_string()).unwrap_or_default();
        self.levers.pad_status(&name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_keeps_half_open_interval() {
        assert_eq!(wrap_deg(180.0), 180.0);
        assert_eq!(wrap_deg(-180.0), 180.0);
        assert_eq!(wrap_deg(190.0), -170.0);
        assert_eq!(wrap_deg(-190.0), 170.0);
        assert_eq!(wrap_deg(720.0 + 5.0), 5.0);
        assert_eq!(wrap_deg(f64::NAN), 0.0);
    }

    #[test]
    fn settled_remainder_is_flushed_once() {
        let m = Mapping::default();
        let mut l = LeverState::new("tug", "towline", &m);
        l.units[0].azimuth_deg = 0.2; // below the step
        let first = l.emit_changes(&m);
        assert!(first.is_empty(), "a moving lever under the step waits: {first:?}");
        let second = l.emit_changes(&m);
        assert_eq!(second.len(), 1, "the settled value is sent");
        assert!(l.emit_changes(&m).is_empty());
    }
}
