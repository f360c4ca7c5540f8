//! The control tables in words, generated from the key table and the mapping (the help overlay
//! and the pad diagram show these, so nothing is typed twice).

use super::keyboard::{KEY_BINDINGS, keys_label};
use super::mapping::{Mapping, PadMode};

/// One row: control (key or pad element) and what it does.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BindingRow {
    /// The key(s) or pad element, e.g. "PgUp" or "Left stick".
    pub control: String,
    /// What it does.
    pub action: String,
}

fn row(control: impl Into<String>, action: impl Into<String>) -> BindingRow {
    BindingRow { control: control.into(), action: action.into() }
}

/// The keyboard rows, with the mapping's rates.
pub fn key_rows(mapping: &Mapping) -> Vec<BindingRow> {
    let kb = &mapping.keyboard;
    KEY_BINDINGS
        .iter()
        .map(|b| {
            use super::keyboard::KeyControl as K;
            let rate = match b.control {
                K::PortSlewLeft | K::PortSlewRight | K::StbdSlewLeft | K::StbdSlewRight => format!(" ({:.0} °/s)", kb.slew_deg_s),
                K::PortThrottleUp | K::PortThrottleDown | K::StbdThrottleUp | K::StbdThrottleDown => {
                    format!(" ({:.0} %/s)", kb.throttle_per_s * 100.0)
                }
                K::WinchPayOut | K::WinchHeaveIn => format!(" ({:.1} m/s)", kb.winch_speed_m_s),
                _ => String::new(),
            };
            row(keys_label(b), format!("{}{rate}", b.description))
        })
        .collect()
}

/// What a stick does in a mode, for the unit named.
pub fn stick_action(mode: PadMode, unit: &str, mapping: &Mapping) -> String {
    match mode {
        PadMode::ThrustVector => format!("{unit} drive: direction = azimuth, deflection = throttle"),
        PadMode::Lever => format!("{unit} drive: Y = throttle lever, X = slew azimuth (max {:.0} °/s)", mapping.pad.max_slew_deg_s),
    }
}

/// The pad rows for the given mode (sticks, triggers, buttons).
pub fn pad_rows(mapping: &Mapping, mode: PadMode) -> Vec<BindingRow> {
    let t = &mapping.pad.triggers;
    let mut rows = vec![
        row("Left stick", stick_action(mode, "Port", mapping)),
        row("Right stick", stick_action(mode, "Starboard", mapping)),
        row("Right trigger", format!("Winch pay out (up to {:.1} m/s)", t.pay_out_max_m_s)),
        row("Left trigger", format!("Winch heave in (up to {:.1} m/s)", t.heave_in_max_m_s)),
    ];
    for (action, button) in mapping.pad.buttons.entries() {
        if let Some(b) = button {
            rows.push(row(format!("{} ({})", b.common_label(), b.name()), action.description()));
        }
    }
    rows
}
