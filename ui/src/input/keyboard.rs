//! Keyboard fallback: left hand for the port unit, right hand for the starboard unit.
//!
//! The keys are the table [`KEY_BINDINGS`] (the help overlay is generated from it); the rates come
//! from the mapping file's `[keyboard]` section. Slew and throttle keys act while held, at their
//! rate × the frame time; the other keys act on the press.

use std::collections::BTreeSet;

use egui::Key;

use super::mapping::Mapping;
use super::{ControlEvent, LeverState, UiAction, wrap_deg};

/// A keyboard control.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum KeyControl {
    /// Port azimuth toward port (counter-clockwise).
    PortSlewLeft,
    /// Port azimuth toward starboard (clockwise).
    PortSlewRight,
    /// Port throttle up.
    PortThrottleUp,
    /// Port throttle down.
    PortThrottleDown,
    /// Starboard azimuth toward port.
    StbdSlewLeft,
    /// Starboard azimuth toward starboard.
    StbdSlewRight,
    /// Starboard throttle up.
    StbdThrottleUp,
    /// Starboard throttle down.
    StbdThrottleDown,
    /// Winch pay out (held).
    WinchPayOut,
    /// Winch heave in (held).
    WinchHeaveIn,
    /// Winch brake toggle.
    WinchBrake,
    /// Cycle camera.
    CycleCamera,
    /// Pause / resume.
    Pause,
    /// Help overlay.
    Help,
    /// Instructor station.
    Instructor,
    /// Time scale faster.
    TimeScaleUp,
    /// Time scale slower.
    TimeScaleDown,
    /// Next palette.
    Palette,
    /// Mini-map north-up / ship-up.
    MapOrientation,
    /// Reset the exercise.
    Reset,
    /// Rewind to take control from an earlier moment.
    Rewind,
}

/// One row of the key table.
#[derive(Clone, Copy, Debug)]
pub struct KeyBinding {
    /// The control.
    pub control: KeyControl,
    /// Keys that trigger it (any of them).
    pub keys: &'static [Key],
    /// What it does, for the help overlay.
    pub description: &'static str,
    /// Acts while held (true) or on the press (false).
    pub held: bool,
}

/// The keyboard table.
pub const KEY_BINDINGS: &[KeyBinding] = &[
    KeyBinding { control: KeyControl::PortSlewLeft, keys: &[Key::A], description: "Port drive: slew azimuth to port", held: true },
    KeyBinding { control: KeyControl::PortSlewRight, keys: &[Key::D], description: "Port drive: slew azimuth to starboard", held: true },
    KeyBinding { control: KeyControl::PortThrottleUp, keys: &[Key::W], description: "Port drive: throttle up", held: true },
    KeyBinding { control: KeyControl::PortThrottleDown, keys: &[Key::S], description: "Port drive: throttle down", held: true },
    KeyBinding { control: KeyControl::StbdSlewLeft, keys: &[Key::J], description: "Starboard drive: slew azimuth to port", held: true },
    KeyBinding {
        control: KeyControl::StbdSlewRight,
        keys: &[Key::L],
        description: "Starboard drive: slew azimuth to starboard",
        held: true,
    },
    KeyBinding { control: KeyControl::StbdThrottleUp, keys: &[Key::I], description: "Starboard drive: throttle up", held: true },
    KeyBinding { control: KeyControl::StbdThrottleDown, keys: &[Key::K], description: "Starboard drive: throttle down", held: true },
    KeyBinding { control: KeyControl::WinchPayOut, keys: &[Key::PageUp], description: "Winch: pay out (hold)", held: true },
    KeyBinding { control: KeyControl::WinchHeaveIn, keys: &[Key::PageDown], description: "Winch: heave in (hold)", held: true },
    KeyBinding { control: KeyControl::WinchBrake, keys: &[Key::B], description: "Winch brake on / off", held: false },
    KeyBinding { control: KeyControl::CycleCamera, keys: &[Key::C], description: "Cycle camera", held: false },
    KeyBinding { control: KeyControl::Pause, keys: &[Key::Space], description: "Pause / resume", held: false },
    KeyBinding { control: KeyControl::Help, keys: &[Key::F1], description: "Help overlay", held: false },
    KeyBinding { control: KeyControl::Instructor, keys: &[Key::F2], description: "Instructor station", held: false },
    KeyBinding { control: KeyControl::TimeScaleUp, keys: &[Key::Plus, Key::Equals], description: "Time scale faster", held: false },
    KeyBinding { control: KeyControl::TimeScaleDown, keys: &[Key::Minus], description: "Time scale slower", held: false },
    KeyBinding { control: KeyControl::Palette, keys: &[Key::F3], description: "Palette day / dusk / night / bright", held: false },
    KeyBinding { control: KeyControl::MapOrientation, keys: &[Key::N], description: "Mini-map north-up / ship-up", held: false },
    KeyBinding { control: KeyControl::Reset, keys: &[Key::F5], description: "Reset the exercise", held: false },
    KeyBinding {
        control: KeyControl::Rewind,
        keys: &[Key::F6],
        description: "Rewind: this attempt on the debrief timeline, take control from any moment",
        held: false,
    },
];

/// The keys of a binding as shown to people, e.g. "PgUp" or "+ / =".
pub fn keys_label(binding: &KeyBinding) -> String {
    binding.keys.iter().map(|k| key_label(*k)).collect::<Vec<_>>().join(" / ")
}

fn key_label(key: Key) -> &'static str {
    match key {
        Key::PageUp => "PgUp",
        Key::PageDown => "PgDn",
        Key::Space => "Space",
        other => other.symbol_or_name(),
    }
}

/// Which keyboard controls are held and which were pressed this frame.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct KeyState {
    /// Controls whose key is held down.
    pub held: BTreeSet<KeyControl>,
    /// Controls whose key went down this frame.
    pub pressed: BTreeSet<KeyControl>,
}

impl KeyState {
    /// No key.
    pub fn none() -> Self {
        Self::default()
    }

    /// Reads the table's keys from egui's input (modifier combinations are left to egui).
    pub fn from_input(input: &egui::InputState) -> Self {
        let mut s = Self::default();
        if input.modifiers.ctrl || input.modifiers.alt || input.modifiers.command {
            return s;
        }
        for b in KEY_BINDINGS {
            if b.keys.iter().any(|k| input.key_down(*k)) {
                s.held.insert(b.control);
            }
            if b.keys.iter().any(|k| input.key_pressed(*k)) {
                s.pressed.insert(b.control);
            }
        }
        s
    }

    /// Reads the keys from a context, or nothing while a text field has the keyboard.
    pub fn from_ctx(ctx: &egui::Context) -> Self {
        if ctx.egui_wants_keyboard_input() { Self::default() } else { ctx.input(Self::from_input) }
    }

    /// A state with these controls held (and pressed, for the edge-triggered ones).
    pub fn holding(controls: &[KeyControl]) -> Self {
        let mut s = Self::default();
        for c in controls {
            s.held.insert(*c);
            s.pressed.insert(*c);
        }
        s
    }

    fn is_held(&self, c: KeyControl) -> bool {
        self.held.contains(&c)
    }

    fn was_pressed(&self, c: KeyControl) -> bool {
        self.pressed.contains(&c)
    }
}

/// Maps one frame of keyboard input onto the levers and returns the resulting events. `dt` is the
/// frame time [s].
pub fn map_keys(keys: &KeyState, mapping: &Mapping, levers: &mut LeverState, dt: f32) -> Vec<ControlEvent> {
    let dt = f64::from(dt.max(0.0));
    let kb = &mapping.keyboard;
    let slew = f64::from(kb.slew_deg_s) * dt;
    let throttle = f64::from(kb.throttle_per_s) * dt;
    let axis = |plus: KeyControl, minus: KeyControl| -> f64 { f64::from(i8::from(keys.is_held(plus)) - i8::from(keys.is_held(minus))) };
    let rows = [
        (KeyControl::PortSlewRight, KeyControl::PortSlewLeft, KeyControl::PortThrottleUp, KeyControl::PortThrottleDown),
        (KeyControl::StbdSlewRight, KeyControl::StbdSlewLeft, KeyControl::StbdThrottleUp, KeyControl::StbdThrottleDown),
    ];
    for (unit, (right, left, up, down)) in rows.into_iter().enumerate() {
        let lever = &mut levers.units[unit];
        let s = axis(right, left);
        if s != 0.0 {
            lever.azimuth_deg = wrap_deg(lever.azimuth_deg + s * slew);
        }
        let t = axis(up, down);
        if t != 0.0 {
            lever.throttle = (lever.throttle + t * throttle).clamp(0.0, 1.0);
        }
    }

    let winch = axis(KeyControl::WinchPayOut, KeyControl::WinchHeaveIn);
    if winch != 0.0 {
        levers.winch_speed_m_s = winch * f64::from(kb.winch_speed_m_s);
        levers.keyboard_winch = true;
    } else if levers.keyboard_winch {
        levers.winch_speed_m_s = 0.0;
        levers.keyboard_winch = false;
    }

    let mut events = Vec::new();
    for b in KEY_BINDINGS.iter().filter(|b| !b.held) {
        if !keys.was_pressed(b.control) {
            continue;
        }
        let action = match b.control {
            KeyControl::WinchBrake => {
                levers.winch_brake = !levers.winch_brake;
                None
            }
            KeyControl::CycleCamera => Some(UiAction::CycleCamera),
            KeyControl::Pause => Some(UiAction::TogglePause),
            KeyControl::Help => Some(UiAction::ToggleHelp),
            KeyControl::Instructor => Some(UiAction::ToggleInstructor),
            KeyControl::TimeScaleUp => Some(UiAction::TimeScaleUp),
            KeyControl::TimeScaleDown => Some(UiAction::TimeScaleDown),
            KeyControl::Palette => Some(UiAction::CyclePalette),
            KeyControl::MapOrientation => Some(UiAction::ToggleMapOrientation),
            KeyControl::Reset => Some(UiAction::Reset),
            KeyControl::Rewind => Some(UiAction::Rewind),
            _ => None,
        };
        if let Some(a) = action {
            events.push(levers.ui_action(a));
        }
    }
    events.extend(levers.emit_changes(mapping));
    events
}
