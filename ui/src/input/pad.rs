//! The gamepad as plain data ([`PadState`]) and its pure mapping to lever set-points and events
//! ([`map_pad`]).
//!
//! Thrust-vector mode (default): each stick's direction is its unit's azimuth (up = thrust ahead =
//! 0°, right = 90° = thrust to starboard, down = 180°, left = −90°) and its deflection beyond the
//! radial dead-zone, through the expo curve, the throttle. Inside the dead-zone the azimuth holds;
//! the throttle goes to 0 when the stick comes back into it.
//!
//! Lever mode: stick Y is the throttle lever (absolute, up = more; below centre = idle) and stick X
//! slews the azimuth at `deflection × max_slew_deg_s`, integrated over the frame time. The dead-zone
//! applies per axis.
//!
//! A stick resting in its dead-zone writes nothing, so the keyboard can move the same levers while
//! a pad is connected. Triggers: right pays out, left heaves in, speed proportional to the travel
//! beyond the trigger dead-zone. Buttons act on the press edge only.

use serde::{Deserialize, Serialize};

use super::mapping::{AxisMapping, Mapping, PadMode};
use super::{ControlEvent, LeverState, UiAction, wrap_deg};

/// A gamepad button, by its gilrs name (the names used in the mapping file).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum PadButton {
    /// Bottom face button (A / Cross).
    South,
    /// Right face button (B / Circle).
    East,
    /// Top face button (Y / Triangle).
    North,
    /// Left face button (X / Square).
    West,
    /// Extra face button C (some pads).
    C,
    /// Extra face button Z (some pads).
    Z,
    /// Left bumper (LB / L1).
    LeftTrigger,
    /// Left trigger (LT / L2).
    LeftTrigger2,
    /// Right bumper (RB / R1).
    RightTrigger,
    /// Right trigger (RT / R2).
    RightTrigger2,
    /// Select / View / Back.
    Select,
    /// Start / Menu.
    Start,
    /// Guide / PS button.
    Mode,
    /// Left stick pressed (L3).
    LeftThumb,
    /// Right stick pressed (R3).
    RightThumb,
    /// D-pad up.
    DPadUp,
    /// D-pad down.
    DPadDown,
    /// D-pad left.
    DPadLeft,
    /// D-pad right.
    DPadRight,
}

impl PadButton {
    /// Every button.
    pub const ALL: [PadButton; 19] = [
        PadButton::South,
        PadButton::East,
        PadButton::North,
        PadButton::West,
        PadButton::C,
        PadButton::Z,
        PadButton::LeftTrigger,
        PadButton::LeftTrigger2,
        PadButton::RightTrigger,
        PadButton::RightTrigger2,
        PadButton::Select,
        PadButton::Start,
        PadButton::Mode,
        PadButton::LeftThumb,
        PadButton::RightThumb,
        PadButton::DPadUp,
        PadButton::DPadDown,
        PadButton::DPadLeft,
        PadButton::DPadRight,
    ];

    /// The gilrs name, as written in the mapping file.
    pub fn name(self) -> &'static str {
        match self {
            PadButton::South => "South",
            PadButton::East => "East",
            PadButton::North => "North",
            PadButton::West => "West",
            PadButton::C => "C",
            PadButton::Z => "Z",
            PadButton::LeftTrigger => "LeftTrigger",
            PadButton::LeftTrigger2 => "LeftTrigger2",
            PadButton::RightTrigger => "RightTrigger",
            PadButton::RightTrigger2 => "RightTrigger2",
            PadButton::Select => "Select",
            PadButton::Start => "Start",
            PadButton::Mode => "Mode",
            PadButton::LeftThumb => "LeftThumb",
            PadButton::RightThumb => "RightThumb",
            PadButton::DPadUp => "DPadUp",
            PadButton::DPadDown => "DPadDown",
            PadButton::DPadLeft => "DPadLeft",
            PadButton::DPadRight => "DPadRight",
        }
    }

    /// A name a player recognises on the common pads (Xbox / PlayStation labels).
    pub fn common_label(self) -> &'static str {
        match self {
            PadButton::South => "A / Cross",
            PadButton::East => "B / Circle",
            PadButton::North => "Y / Triangle",
            PadButton::West => "X / Square",
            PadButton::C => "C",
            PadButton::Z => "Z",
            PadButton::LeftTrigger => "LB / L1",
            PadButton::LeftTrigger2 => "LT / L2",
            PadButton::RightTrigger => "RB / R1",
            PadButton::RightTrigger2 => "RT / R2",
            PadButton::Select => "View / Select",
            PadButton::Start => "Menu / Start",
            PadButton::Mode => "Guide / PS",
            PadButton::LeftThumb => "L3 (left stick press)",
            PadButton::RightThumb => "R3 (right stick press)",
            PadButton::DPadUp => "D-pad up",
            PadButton::DPadDown => "D-pad down",
            PadButton::DPadLeft => "D-pad left",
            PadButton::DPadRight => "D-pad right",
        }
    }

    fn bit(self) -> u32 {
        1 << (self as u32)
    }
}

/// A set of pad buttons (those held down).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct ButtonSet(u32);

impl ButtonSet {
    /// The empty set.
    pub const EMPTY: ButtonSet = ButtonSet(0);

    /// Adds a button.
    pub fn insert(&mut self, b: PadButton) {
        self.0 |= b.bit();
    }

    /// Removes a button.
    pub fn remove(&mut self, b: PadButton) {
        self.0 &= !b.bit();
    }

    /// The set with a button added.
    #[must_use]
    pub fn with(mut self, b: PadButton) -> Self {
        self.insert(b);
        self
    }

    /// Whether a button is in the set.
    pub fn contains(self, b: PadButton) -> bool {
        self.0 & b.bit() != 0
    }

    /// Buttons in `self` but not in `prev`: those pressed since `prev`.
    pub fn pressed_since(self, prev: ButtonSet) -> ButtonSet {
        ButtonSet(self.0 & !prev.0)
    }

    /// No button.
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }
}

impl FromIterator<PadButton> for ButtonSet {
    fn from_iter<I: IntoIterator<Item = PadButton>>(iter: I) -> Self {
        let mut s = ButtonSet::EMPTY;
        for b in iter {
            s.insert(b);
        }
        s
    }
}

/// Raw gamepad state of one frame (axes −1 … 1 with Y up positive, triggers 0 … 1).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PadState {
    /// A pad is connected.
    pub connected: bool,
    /// Left stick `[x, y]`.
    pub left_stick: [f32; 2],
    /// Right stick `[x, y]`.
    pub right_stick: [f32; 2],
    /// Left analog trigger, 0 … 1.
    pub left_trigger: f32,
    /// Right analog trigger, 0 … 1.
    pub right_trigger: f32,
    /// Buttons held down.
    pub buttons: ButtonSet,
}

/// Deflection beyond a dead-zone, rescaled to 0 … 1 and shaped by the expo curve.
pub fn shape(deflection: f32, dead_zone: f32, expo: f32) -> f32 {
    let d = deflection.abs();
    if d <= dead_zone {
        return 0.0;
    }
    let x = ((d - dead_zone) / (1.0 - dead_zone).max(1e-3)).clamp(0.0, 1.0);
    (1.0 - expo) * x + expo * x * x * x
}

/// Conditioned sticks `[port, starboard]`, each `[x, y]`.
fn sticks(pad: &PadState, m: &Mapping) -> [[f32; 2]; 2] {
    let a = &m.pad.axes;
    let cond = |ax: &AxisMapping, v: f32| ax.apply(v, (-1.0, 1.0));
    [
        [cond(&a.left_x, pad.left_stick[0]), cond(&a.left_y, pad.left_stick[1])],
        [cond(&a.right_x, pad.right_stick[0]), cond(&a.right_y, pad.right_stick[1])],
    ]
}

/// Conditioned triggers `[left, right]`.
fn triggers(pad: &PadState, m: &Mapping) -> [f32; 2] {
    let a = &m.pad.axes;
    [a.left_trigger.apply(pad.left_trigger, (0.0, 1.0)), a.right_trigger.apply(pad.right_trigger, (0.0, 1.0))]
}

/// Maps one frame of pad input onto the levers and returns the resulting events: the set-point
/// commands that changed by more than a small step, and the UI actions of buttons pressed since
/// `prev`. `dt` is the frame time [s]. A disconnected pad changes nothing (the levers hold).
pub fn map_pad(pad: &PadState, prev: &PadState, mapping: &Mapping, levers: &mut LeverState, dt: f32) -> Vec<ControlEvent> {
    let mut events = Vec::new();
    if !pad.connected {
        levers.pad_connected = false;
        return events;
    }
    // On the frame a pad appears, what it already holds is the reference: no edges, no writes.
    let prev = if prev.connected && levers.pad_connected { *prev } else { *pad };
    levers.pad_connected = true;
    levers.pad_seen = true;

    let pressed = pad.buttons.pressed_since(prev.buttons);
    for (action, button) in mapping.pad.buttons.entries() {
        let Some(button) = button else { continue };
        if !pressed.contains(button) {
            continue;
        }
        use super::mapping::PadAction as A;
        match action {
            A::WinchBrake => levers.winch_brake = !levers.winch_brake,
            A::CycleCamera => events.push(levers.ui_action(UiAction::CycleCamera)),
            A::Pause => events.push(levers.ui_action(UiAction::TogglePause)),
            A::SwitchMode => {
                levers.pad_mode = levers.pad_mode.toggled();
                events.push(ControlEvent::Ui(UiAction::SwitchPadMode(levers.pad_mode)));
            }
            A::Help => events.push(ControlEvent::Ui(UiAction::ToggleHelp)),
            A::TimeScaleUp => events.push(ControlEvent::Ui(UiAction::TimeScaleUp)),
            A::TimeScaleDown => events.push(ControlEvent::Ui(UiAction::TimeScaleDown)),
        }
    }

    let dz = mapping.pad.dead_zone;
    let expo = mapping.pad.expo;
    let now = sticks(pad, mapping);
    let before = sticks(&prev, mapping);
    for unit in 0..2 {
        let [x, y] = now[unit];
        let [px, py] = before[unit];
        let lever = &mut levers.units[unit];
        match levers.pad_mode {
            PadMode::ThrustVector => {
                let r = x.hypot(y);
                let pr = px.hypot(py);
                if r > dz {
                    lever.azimuth_deg = wrap_deg(f64::from(x).atan2(f64::from(y)).to_degrees());
                    lever.throttle = f64::from(shape(r.min(1.0), dz, expo));
                } else if pr > dz {
                    lever.throttle = 0.0;
                }
            }
            PadMode::Lever => {
                if y.abs() > dz {
                    lever.throttle = if y > 0.0 { f64::from(shape(y, dz, expo)) } else { 0.0 };
                } else if py.abs() > dz {
                    lever.throttle = 0.0;
                }
                if x.abs() > dz {
                    let rate = f64::from(x.signum() * shape(x, dz, expo) * mapping.pad.max_slew_deg_s);
                    lever.azimuth_deg = wrap_deg(lever.azimuth_deg + rate * f64::from(dt.max(0.0)));
                }
            }
        }
    }

    let t = &mapping.pad.triggers;
    let [lt, rt] = triggers(pad, mapping);
    let [plt, prt] = triggers(&prev, mapping);
    let active = lt > t.dead_zone || rt > t.dead_zone;
    let was_active = plt > t.dead_zone || prt > t.dead_zone;
    if active {
        let pay = shape(rt, t.dead_zone, 0.0) * t.pay_out_max_m_s;
        let heave = shape(lt, t.dead_zone, 0.0) * t.heave_in_max_m_s;
        levers.winch_speed_m_s = f64::from(pay - heave);
    } else if was_active {
        levers.winch_speed_m_s = 0.0;
    }

    events.extend(levers.emit_changes(mapping));
    events
}
