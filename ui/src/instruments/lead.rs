//! The line's lead and the hull clearance, the readouts a tug master works by: the towline's
//! horizontal angle off the ship's stern ("LINE 25° S OFF STERN"), its vertical angle at the tug,
//! and the distance to the ship's hull with the closing speed ("HULL 12.4 m, closing 0.8 m/s").
//!
//! The clearance is amber below [`HULL_CAUTION_M`] and red below [`HULL_DANGER_M`], or when
//! closing faster than [`CLOSING_DANGER_M_S`] inside [`HULL_CAUTION_M`]. Unknown values read "—".

use egui::{Align2, Ui, pos2, vec2};

use super::common::{self, LABEL, VALUE, label_font, value_font};
use crate::palette::Palette;
use crate::view::{AlertLevel, LeadView};

/// Clearance below which the hull readout turns amber [m].
pub const HULL_CAUTION_M: f64 = 10.0;
/// Clearance below which the hull readout turns red [m].
pub const HULL_DANGER_M: f64 = 3.0;
/// Closing speed that turns the readout red when near ([`HULL_CAUTION_M`]) [m/s].
pub const CLOSING_DANGER_M_S: f64 = 1.0;

/// The line's angle off the stern in words, e.g. "25° S OFF STERN", "DEAD ASTERN".
pub fn off_stern_text(deg: f64) -> String {
    let a = deg.abs();
    if a < 0.5 {
        return "DEAD ASTERN".to_string();
    }
    format!("{a:.0}° {} OFF STERN", if deg > 0.0 { "S" } else { "P" })
}

/// The hull clearance in words, e.g. "12.4 m, closing 0.8 m/s" or "12.4 m, opening 0.3 m/s".
pub fn hull_text(clearance_m: f64, closing_m_s: Option<f64>) -> String {
    match closing_m_s {
        Some(v) if v.abs() >= 0.05 => format!("{clearance_m:.1} m, {} {:.1} m/s", if v > 0.0 { "closing" } else { "opening" }, v.abs()),
        _ => format!("{clearance_m:.1} m"),
    }
}

/// Alert level of the hull clearance.
pub fn hull_level(clearance_m: f64, closing_m_s: Option<f64>) -> Option<AlertLevel> {
    let closing = closing_m_s.unwrap_or(0.0);
    if clearance_m < HULL_DANGER_M || (clearance_m < HULL_CAUTION_M && closing > CLOSING_DANGER_M_S) {
        Some(AlertLevel::Alarm)
    } else if clearance_m < HULL_CAUTION_M {
        Some(AlertLevel::Warning)
    } else {
        None
    }
}

/// Paints the lead and clearance readouts (three rows: line off stern, line at tug, hull).
pub fn lead_ui(ui: &mut Ui, data: &LeadView, pal: &Palette) -> egui::Response {
    let (rect, response) = common::allocate(ui, vec2(290.0, 62.0), vec2(180.0, 56.0));
    let painter = ui.painter_at(rect);
    let (left, right) = (rect.left() + 4.0, rect.right() - 4.0);
    let line = data.line_off_stern_deg.map_or_else(|| "—".to_string(), off_stern_text);
    let vertical = data
        .line_vertical_at_tug_deg
        .map_or_else(|| "—".to_string(), |d| format!("{:.0}° {}", d.abs(), if d >= 0.0 { "UP" } else { "DOWN" }));
    let (hull, level) = match data.clearance_m {
        Some(c) => (hull_text(c, data.closing_speed_m_s), hull_level(c, data.closing_speed_m_s)),
        None => ("—".to_string(), None),
    };
    let rows = [("LINE", line, None), ("LINE AT TUG", vertical, None), ("HULL", hull.clone(), level)];
    for (k, (label, value, level)) in rows.iter().enumerate() {
        let y = rect.top() + 2.0 + 19.0 * k as f32;
        painter.text(pos2(left, y + 2.0), Align2::LEFT_TOP, *label, label_font(LABEL), pal.dim);
        let colour = if data.clearance_m.is_none() && k == 2 { pal.dim } else { pal.level_or_enhanced(*level) };
        painter.text(pos2(right, y), Align2::RIGHT_TOP, value, value_font(VALUE - 2.0), colour);
    }
    common::describe(&response, format!("line {}, line at tug {}, hull {hull}", rows[0].1, rows[1].1));
    response
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_and_levels() {
        assert_eq!(off_stern_text(25.2), "25° S OFF STERN");
        assert_eq!(off_stern_text(-25.2), "25° P OFF STERN");
        assert_eq!(off_stern_text(0.1), "DEAD ASTERN");
        assert_eq!(hull_text(12.44, Some(0.8)), "12.4 m, closing 0.8 m/s");
        assert_eq!(hull_text(12.44, Some(-0.3)), "12.4 m, opening 0.3 m/s");
        assert_eq!(hull_level(12.0, Some(2.0)), None);
        assert_eq!(hull_level(9.0, Some(0.2)), Some(AlertLevel::Warning));
        assert_eq!(hull_level(9.0, Some(1.2)), Some(AlertLevel::Alarm));
        assert_eq!(hull_level(2.5, None), Some(AlertLevel::Alarm));
    }
}
