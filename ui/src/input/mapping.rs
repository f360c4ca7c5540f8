//! The input mapping file (`assets/input/gamepad.toml`): pad mode, dead-zones, per-axis invert and
//! scale, expo curve, slew and winch rates, button assignments and keyboard rates.
//!
//! Every section and field is optional; a missing one takes the value of [`Mapping::default`],
//! which equals the shipped file. Unknown fields are errors (they are usually typos), and every
//! error names the line, the column and the field, e.g.
//! `gamepad.toml:7:13: pad.dead_zone: must be within 0 … 0.9, got 1.5`.

use std::fmt;
use std::path::Path;

use serde::de::{self, Deserializer, Visitor};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use super::pad::PadButton;

/// How the sticks drive the units.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PadMode {
    /// The stick's direction is the unit's azimuth, its deflection the throttle.
    #[default]
    ThrustVector,
    /// Stick Y is the throttle lever (absolute), stick X slews the azimuth at a rate.
    Lever,
}

impl PadMode {
    /// Name shown on the console.
    pub fn label(self) -> &'static str {
        match self {
            PadMode::ThrustVector => "THRUST VECTOR",
            PadMode::Lever => "LEVER",
        }
    }

    /// The other mode.
    pub fn toggled(self) -> Self {
        match self {
            PadMode::ThrustVector => PadMode::Lever,
            PadMode::Lever => PadMode::ThrustVector,
        }
    }
}

/// Conditioning of one raw axis: `value = clamp(raw × scale × (invert ? −1 : 1))`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AxisMapping {
    /// Reverse the axis.
    pub invert: bool,
    /// Gain on the raw value, 0.1 … 4 (a worn stick that no longer reaches 1 can be scaled up).
    #[serde(deserialize_with = "de_scale")]
    pub scale: f32,
}

impl Default for AxisMapping {
    fn default() -> Self {
        Self { invert: false, scale: 1.0 }
    }
}

impl AxisMapping {
    /// Applies invert and scale to a raw value and clamps to `range`.
    pub fn apply(&self, raw: f32, range: (f32, f32)) -> f32 {
        let v = if raw.is_finite() { raw } else { 0.0 };
        let v = v * self.scale * if self.invert { -1.0 } else { 1.0 };
        v.clamp(range.0, range.1)
    }
}

/// The six analog inputs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AxesMapping {
    /// Left stick X (right positive).
    pub left_x: AxisMapping,
    /// Left stick Y (up positive).
    pub left_y: AxisMapping,
    /// Right stick X (right positive).
    pub right_x: AxisMapping,
    /// Right stick Y (up positive).
    pub right_y: AxisMapping,
    /// Left trigger (0 released … 1 fully pressed).
    pub left_trigger: AxisMapping,
    /// Right trigger (0 released … 1 fully pressed).
    pub right_trigger: AxisMapping,
}

/// Triggers to winch.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TriggerMapping {
    /// Travel ignored at the start of the trigger, 0 … 0.9.
    #[serde(deserialize_with = "de_dead_zone")]
    pub dead_zone: f32,
    /// Pay-out speed with the right trigger fully pressed [m/s].
    #[serde(deserialize_with = "de_speed")]
    pub pay_out_max_m_s: f32,
    /// Heave-in speed with the left trigger fully pressed [m/s].
    #[serde(deserialize_with = "de_speed")]
    pub heave_in_max_m_s: f32,
}

impl Default for TriggerMapping {
    fn default() -> Self {
        Self { dead_zone: 0.05, pay_out_max_m_s: 1.0, heave_in_max_m_s: 0.5 }
    }
}

/// Button assignments (gilrs button names); a missing entry leaves the action off the pad.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ButtonMapping {
    /// Toggles the winch brake (on = hold).
    pub winch_brake: Option<PadButton>,
    /// Cycles the camera.
    pub cycle_camera: Option<PadButton>,
    /// Pauses and resumes.
    pub pause: Option<PadButton>,
    /// Switches between thrust-vector and lever mode.
    pub switch_mode: Option<PadButton>,
    /// Shows or hides the help overlay.
    pub help: Option<PadButton>,
    /// Faster time scale.
    pub time_scale_up: Option<PadButton>,
    /// Slower time scale.
    pub time_scale_down: Option<PadButton>,
}

impl Default for ButtonMapping {
    fn default() -> Self {
        Self {
            winch_brake: Some(PadButton::South),
            cycle_camera: Some(PadButton::North),
            pause: Some(PadButton::Start),
            switch_mode: Some(PadButton::Select),
            help: Some(PadButton::West),
            time_scale_up: Some(PadButton::DPadUp),
            time_scale_down: Some(PadButton::DPadDown),
        }
    }
}

impl ButtonMapping {
    /// The assignments as (action, button) pairs, in help order.
    pub fn entries(&self) -> [(PadAction, Option<PadButton>); 7] {
        [
            (PadAction::WinchBrake, self.winch_brake),
            (PadAction::CycleCamera, self.cycle_camera),
            (PadAction::Pause, self.pause),
            (PadAction::SwitchMode, self.switch_mode),
            (PadAction::Help, self.help),
            (PadAction::TimeScaleUp, self.time_scale_up),
            (PadAction::TimeScaleDown, self.time_scale_down),
        ]
    }
}

/// What a pad button can be assigned to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PadAction {
    /// Winch brake toggle.
    WinchBrake,
    /// Cycle camera.
    CycleCamera,
    /// Pause / resume.
    Pause,
    /// Switch pad mode.
    SwitchMode,
    /// Help overlay.
    Help,
    /// Time scale up.
    TimeScaleUp,
    /// Time scale down.
    TimeScaleDown,
}

impl PadAction {
    /// Description for the help overlay and the pad diagram.
    pub fn description(self) -> &'static str {
        match self {
            PadAction::WinchBrake => "Winch brake on / off",
            PadAction::CycleCamera => "Cycle camera",
            PadAction::Pause => "Pause / resume",
            PadAction::SwitchMode => "Switch pad mode (thrust vector / lever)",
            PadAction::Help => "Help overlay",
            PadAction::TimeScaleUp => "Time scale faster",
            PadAction::TimeScaleDown => "Time scale slower",
        }
    }
}

/// Gamepad settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PadMapping {
    /// Mode at start.
    pub mode: PadMode,
    /// Stick dead-zone, a fraction of full deflection, 0 … 0.9 (radial in thrust-vector mode,
    /// per axis in lever mode).
    #[serde(deserialize_with = "de_dead_zone")]
    pub dead_zone: f32,
    /// Expo curve, 0 … 1: output = (1 − expo)·d + expo·d³ of the deflection d beyond the dead-zone.
    #[serde(deserialize_with = "de_unit")]
    pub expo: f32,
    /// Lever mode: azimuth slew rate at full stick X [°/s].
    #[serde(deserialize_with = "de_slew")]
    pub max_slew_deg_s: f32,
    /// Per-axis invert and scale.
    pub axes: AxesMapping,
    /// Triggers to winch.
    pub triggers: TriggerMapping,
    /// Button assignments.
    pub buttons: ButtonMapping,
}

impl Default for PadMapping {
    fn default() -> Self {
        Self {
            mode: PadMode::ThrustVector,
            dead_zone: 0.12,
            expo: 0.3,
            max_slew_deg_s: 30.0,
            axes: AxesMapping::default(),
            triggers: TriggerMapping::default(),
            buttons: ButtonMapping::default(),
        }
    }
}

/// Keyboard rates (the keys themselves are fixed: see [`super::keyboard::KEY_BINDINGS`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct KeyboardMapping {
    /// Azimuth slew while a slew key is held [°/s].
    #[serde(deserialize_with = "de_slew")]
    pub slew_deg_s: f32,
    /// Throttle change while a throttle key is held [lever fraction per s].
    #[serde(deserialize_with = "de_rate")]
    pub throttle_per_s: f32,
    /// Winch speed while PgUp / PgDn is held [m/s].
    #[serde(deserialize_with = "de_speed")]
    pub winch_speed_m_s: f32,
}

impl Default for KeyboardMapping {
    fn default() -> Self {
        Self { slew_deg_s: 30.0, throttle_per_s: 0.25, winch_speed_m_s: 0.5 }
    }
}

/// What the winch does when it is neither paying out nor heaving in.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WinchMapping {
    /// Brake off: render/recover around this tension [t].
    #[serde(deserialize_with = "de_tension")]
    pub render_set_tension_t: f32,
    /// Dead band of the render/recover mode [t].
    #[serde(deserialize_with = "de_tension")]
    pub render_dead_band_t: f32,
}

impl Default for WinchMapping {
    fn default() -> Self {
        Self { render_set_tension_t: 80.0, render_dead_band_t: 4.0 }
    }
}

/// The complete input mapping.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Mapping {
    /// Gamepad.
    pub pad: PadMapping,
    /// Keyboard.
    pub keyboard: KeyboardMapping,
    /// Winch idle behaviour.
    pub winch: WinchMapping,
}

/// A mapping file that cannot be used.
#[derive(Clone, Debug, Error, PartialEq, Eq)]
pub enum MappingError {
    /// The text is not valid TOML or a value is wrong.
    #[error("{}{line}:{column}: {field}: {message}", origin.as_ref().map(|o| format!("{o}:")).unwrap_or_default())]
    Invalid {
        /// File the text came from, if known.
        origin: Option<String>,
        /// Line, from 1.
        line: usize,
        /// Column, from 1 (in characters).
        column: usize,
        /// Dotted path of the field, e.g. `pad.dead_zone` (`(document)` when unknown).
        field: String,
        /// What is wrong and what was expected.
        message: String,
    },
    /// The file cannot be read.
    #[error("{path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// The reason.
        message: String,
    },
}

impl Mapping {
    /// Parses a mapping file's text.
    pub fn from_toml_str(text: &str) -> Result<Mapping, MappingError> {
        toml::from_str::<Mapping>(text).map_err(|e| {
            let offset = e.span().map_or(0, |s| s.start);
            let (line, column) = line_col(text, offset);
            let mut field = field_at(text, e.span());
            let message = e.message().trim().to_string();
            if let Some(missing) = backticked_after(&message, "missing field ") {
                field = join_path(&field, &missing);
            }
            MappingError::Invalid { origin: None, line, column, field, message }
        })
    }

    /// Reads and parses a mapping file; errors carry the path.
    pub fn load(path: &Path) -> Result<Mapping, MappingError> {
        let shown = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| MappingError::Io { path: shown.clone(), message: e.to_string() })?;
        Self::from_toml_str(&text).map_err(|e| match e {
            MappingError::Invalid { line, column, field, message, .. } => {
                MappingError::Invalid { origin: Some(shown), line, column, field, message }
            }
            other => other,
        })
    }
}

/// Line and column (both from 1, column in characters) of a byte offset.
fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = text.get(..offset).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = before.get(line_start..).map_or(0, |s| s.chars().count()) + 1;
    (line, column)
}

fn join_path(a: &str, b: &str) -> String {
    if a.is_empty() || a == DOCUMENT { b.to_string() } else { format!("{a}.{b}") }
}

const DOCUMENT: &str = "(document)";

/// The text between the first pair of backticks after `prefix` in `message`.
fn backticked_after(message: &str, prefix: &str) -> Option<String> {
    let rest = &message[message.find(prefix)? + prefix.len()..];
    let rest = rest.strip_prefix('`')?;
    Some(rest[..rest.find('`')?].to_string())
}

/// Dotted path of the deepest key whose key or value contains the error span.
fn field_at(text: &str, span: Option<std::ops::Range<usize>>) -> String {
    let Some(span) = span else { return DOCUMENT.to_string() };
    if let Ok(table) = toml::de::DeTable::parse(text) {
        let mut path = Vec::new();
        if find_in_table(table.get_ref(), span.start, &mut path) {
            return path.join(".");
        }
        return DOCUMENT.to_string();
    }
    field_from_line(text, span.start)
}

fn find_in_table(table: &toml::de::DeTable<'_>, offset: usize, path: &mut Vec<String>) -> bool {
    for (key, value) in table.iter() {
        path.push(key.get_ref().to_string());
        // A table's own span may cover only its header, so look inside tables first.
        if let Some(inner) = value.get_ref().as_table()
            && find_in_table(inner, offset, path)
        {
            return true;
        }
        if key.span().contains(&offset) || value.span().contains(&offset) {
            return true;
        }
        path.pop();
    }
    false
}

/// For text that is not valid TOML: the last `[table]` header before the offset and the key on
/// the offset's line.
fn field_from_line(text: &str, offset: usize) -> String {
    let offset = offset.min(text.len());
    let before = text.get(..offset).unwrap_or("");
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let line = text.get(line_start..).and_then(|s| s.lines().next()).unwrap_or("");
    let header = before
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('[') && !l.starts_with("[["))
        .map(|l| l.trim_matches(|c| c == '[' || c == ']').trim().to_string())
        .unwrap_or_default();
    let key = line.split('=').next().map(str::trim).filter(|k| !k.is_empty() && !k.starts_with('['));
    match key {
        Some(k) => join_path(&header, k),
        None if !header.is_empty() => header,
        None => DOCUMENT.to_string(),
    }
}

// Bounded numbers: accept TOML integers and floats, reject values out of range with a message that
// says what was expected; toml adds the span of the value.

struct NumberVisitor;

impl Visitor<'_> for NumberVisitor {
    type Value = f64;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a number")
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<f64, E> {
        Ok(v)
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<f64, E> {
        Ok(v as f64)
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<f64, E> {
        Ok(v as f64)
    }
}

fn bounded<'de, D: Deserializer<'de>>(d: D, min: f64, max: f64, unit: &str) -> Result<f32, D::Error> {
    let v = d.deserialize_any(NumberVisitor)?;
    if !v.is_finite() || v < min || v > max {
        return Err(de::Error::custom(format!("must be within {min} … {max}{unit}, got {v}")));
    }
    Ok(v as f32)
}

fn de_dead_zone<'de, D: Deserializer<'de>>(d: D) -> Result<f32, D::Error> {
    bounded(d, 0.0, 0.9, "")
}
fn de_unit<'de, D: Deserializer<'de>>(d: D) -> Result<f32, D::Error> {
    bounded(d, 0.0, 1.0, "")
}
fn de_scale<'de, D: Deserializer<'de>>(d: D) -> Result<f32, D::Error> {
    bounded(d, 0.1, 4.0, "")
}
fn de_slew<'de, D: Deserializer<'de>>(d: D) -> Result<f32, D::Error> {
    bounded(d, 0.1, 360.0, " °/s")
}
fn de_rate<'de, D: Deserializer<'de>>(d: D) -> Result<f32, D::Error> {
    bounded(d, 0.01, 10.0, " /s")
}
fn de_speed<'de, D: Deserializer<'de>>(d: D) -> Result<f32, D::Error> {
    bounded(d, 0.0, 10.0, " m/s")
}
fn de_tension<'de, D: Deserializer<'de>>(d: D) -> Result<f32, D::Error> {
    bounded(d, 0.0, 2000.0, " t")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_col_counts_from_one() {
        assert_eq!(line_col("a = 1\nbb = 2\n", 0), (1, 1));
        assert_eq!(line_col("a = 1\nbb = 2\n", 8), (2, 3));
    }

    #[test]
    fn syntax_error_names_the_key_on_its_line() {
        let err = Mapping::from_toml_str("[pad]\nexpo = = 0.3\n").unwrap_err();
        match err {
            MappingError::Invalid { line, field, .. } => {
                assert_eq!(line, 2);
                assert_eq!(field, "pad.expo");
            }
            other => panic!("unexpected {other:?}"),
        }
    }

    #[test]
    fn integers_are_numbers() {
        let m = Mapping::from_toml_str("[pad]\nmax_slew_deg_s = 45\n").unwrap();
        assert_eq!(m.pad.max_slew_deg_s, 45.0);
    }
}
