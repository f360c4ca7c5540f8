//! Sim clock: elapsed sim time, the time scale, and the PAUSED and RUNNING SLOW states, with
//! small buttons for pause and time scale.

use egui::{Align2, Ui, vec2};

use super::common::{self, LABEL, VALUE, label_font};
use crate::input::UiAction;
use crate::palette::Palette;
use crate::view::AlertLevel;

/// What the clock shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClockView {
    /// Sim time [s].
    pub sim_time_s: f64,
    /// Requested time scale.
    pub time_scale: f64,
    /// Paused.
    pub paused: bool,
    /// Achieved speed ratio when the physics is slower than asked.
    pub running_slow: Option<f32>,
}

/// "01:02:03.4" from seconds.
pub fn format_sim_time(t: f64) -> String {
    let t = t.max(0.0);
    let tenths = (t * 10.0).floor() as u64;
    let (h, rem) = (tenths / 36_000, tenths % 36_000);
    let (m, rem) = (rem / 600, rem % 600);
    format!("{h:02}:{m:02}:{:02}.{}", rem / 10, rem % 10)
}

/// "×1", "×0.5", "×4".
pub fn format_time_scale(s: f64) -> String {
    if (s - s.round()).abs() < 1e-6 { format!("×{s:.0}") } else { format!("×{s:.2}").trim_end_matches('0').to_string() }
}

/// Paints the clock in a horizontal strip; returns the action of a clicked button.
pub fn clock_ui(ui: &mut Ui, data: &ClockView, pal: &Palette) -> Option<UiAction> {
    let mut action = None;
    ui.horizontal(|ui| {
        ui.spacing_mut().item_spacing.x = 6.0;
        ui.label(egui::RichText::new("SIM").font(label_font(LABEL)).color(pal.dim));
        ui.label(egui::RichText::new(format_sim_time(data.sim_time_s)).monospace().size(VALUE + 1.0).color(pal.enhanced));
        ui.label(egui::RichText::new(format_time_scale(data.time_scale)).monospace().size(VALUE).color(pal.regular));
        let small = |t: &str| egui::Button::new(egui::RichText::new(t).size(LABEL)).min_size(vec2(24.0, 20.0));
        if ui.add(small("−")).on_hover_text("Time scale slower (-)").clicked() {
            action = Some(UiAction::TimeScaleDown);
        }
        if ui.add(small("+")).on_hover_text("Time scale faster (+)").clicked() {
            action = Some(UiAction::TimeScaleUp);
        }
        let pause_text = if data.paused { "RUN" } else { "PAUSE" };
        if ui.add(small(pause_text)).on_hover_text("Pause / resume (Space)").clicked() {
            action = Some(UiAction::TogglePause);
        }
        let mut chips = Vec::new();
        if data.paused {
            chips.push("PAUSED".to_string());
        }
        if let Some(ratio) = data.running_slow {
            chips.push(format!("RUNNING SLOW ×{ratio:.1}"));
        }
        for text in chips {
            let w = ui.painter().layout_no_wrap(text.clone(), label_font(LABEL + 1.0), pal.regular).size().x + 12.0;
            let (rect, response) = ui.allocate_exact_size(vec2(w, 22.0), egui::Sense::hover());
            common::chip(
                ui.painter(),
                rect.center(),
                Align2::CENTER_CENTER,
                &text,
                LABEL + 1.0,
                pal.caution,
                pal.on_level(AlertLevel::Caution),
            );
            common::describe(&response, text);
        }
    });
    action
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_formats() {
        assert_eq!(format_sim_time(3723.45), "01:02:03.4");
        assert_eq!(format_sim_time(-1.0), "00:00:00.0");
        assert_eq!(format_time_scale(1.0), "×1");
        assert_eq!(format_time_scale(0.5), "×0.5");
        assert_eq!(format_time_scale(0.25), "×0.25");
    }
}
