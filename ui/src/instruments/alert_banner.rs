//! Alert banner: the active alerts as chips in their level's colour, most urgent first; "NO
//! ALERTS" when there are none. Alerts that do not fit are counted ("+2 MORE").

use egui::{Align2, Ui, pos2, vec2};

use super::common::{self, LABEL, label_font};
use crate::palette::Palette;
use crate::view::Alert;

/// Paints the banner across the available width (one line).
pub fn alert_banner_ui(ui: &mut Ui, alerts: &[Alert], pal: &Palette) -> egui::Response {
    let (rect, response) = ui.allocate_exact_size(vec2(ui.available_width(), 24.0), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    let y = rect.center().y;
    if alerts.is_empty() {
        painter.text(pos2(rect.left() + 4.0, y), Align2::LEFT_CENTER, "NO ALERTS", label_font(LABEL + 1.0), pal.dim);
    }
    let mut sorted: Vec<&Alert> = alerts.iter().collect();
    sorted.sort_by_key(|a| std::cmp::Reverse(a.level));
    let mut x = rect.left() + 2.0;
    let more_w = 70.0;
    for (i, a) in sorted.iter().enumerate() {
        let g = painter.layout_no_wrap(a.text.clone(), label_font(LABEL + 2.0), pal.regular);
        let w = g.size().x + 12.0;
        let last = i + 1 == sorted.len();
        if x + w > rect.right() - if last { 0.0 } else { more_w } {
            let rest = sorted.len() - i;
            painter.text(pos2(x + 4.0, y), Align2::LEFT_CENTER, format!("+{rest} MORE"), label_font(LABEL + 1.0), pal.regular);
            break;
        }
        let r = common::chip(&painter, pos2(x, y), Align2::LEFT_CENTER, &a.text, LABEL + 2.0, pal.level(a.level), pal.on_level(a.level));
        x = r.right() + 6.0;
    }
    let text =
        if alerts.is_empty() { "no alerts".to_string() } else { sorted.iter().map(|a| a.text.as_str()).collect::<Vec<_>>().join("; ") };
    common::describe(&response, format!("alerts: {text}"));
    response
}
