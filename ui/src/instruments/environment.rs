//! The wind and the current as the tug master reads them: the true wind (mean, where it comes
//! from, and the gust now), the apparent wind over the tug's deck (speed and the side and angle
//! off the bow it comes from), and the current's set (where it flows to) and drift (its speed),
//! with the tug's speed through the water, and the sea (Hs, Tp, where it comes from). Drawn only
//! when there is wind, current or sea.

use egui::{Align2, Ui, pos2, vec2};

use super::common::{self, LABEL, VALUE, label_font, value_font};
use crate::palette::Palette;
use crate::view::EnvironmentView;

/// Size of the card [points].
pub const ENVIRONMENT_SIZE: egui::Vec2 = vec2(246.0, 84.0);

/// True when there is anything to show (wind or current).
pub fn has_environment(e: &EnvironmentView) -> bool {
    e.true_wind.is_some() || e.current.is_some() || e.waves.is_some()
}

/// Paints the card.
pub fn environment_ui(ui: &mut Ui, e: &EnvironmentView, pal: &Palette) -> egui::Response {
    let size = ENVIRONMENT_SIZE - vec2(10.0, 10.0);
    let (rect, response) = common::allocate(ui, size, size);
    let painter = ui.painter_at(rect);
    let (left, value_x) = (rect.left() + 2.0, rect.left() + 74.0);
    let mut said = Vec::new();
    let mut row = |y: f32, label: &str, value: String, spoken: String| {
        painter.text(pos2(left, y + 2.0), Align2::LEFT_TOP, label, label_font(LABEL), pal.dim);
        painter.text(pos2(value_x, y), Align2::LEFT_TOP, value, value_font(VALUE - 3.0), pal.enhanced);
        said.push(spoken);
    };
    let wind = match e.true_wind {
        Some((v, from)) => {
            let gust = if (e.wind_now_kn - v).abs() >= 0.5 { format!(", now {:.0}", e.wind_now_kn) } else { String::new() };
            (format!("{v:.0} kn from {}{gust}", common::heading(from)), format!("true wind {v:.0} kn from {}{gust}", common::heading(from)))
        }
        None => ("calm".to_string(), "calm air".to_string()),
    };
    row(rect.top(), "WIND", wind.0, wind.1);
    let apparent = match e.apparent_wind {
        Some((v, angle)) => {
            let from = common::side_deg(angle, 0);
            (format!("{v:.0} kn from {from}"), format!("apparent wind {v:.0} kn from {from} off the bow"))
        }
        None => ("—".to_string(), "no apparent wind".to_string()),
    };
    row(rect.top() + 18.0, "APPARENT", apparent.0, apparent.1);
    let current = match e.current {
        Some((drift, set)) => (
            format!("set {} drift {drift:.1} kn", common::heading(set)),
            format!(
                "current set {} drift {drift:.1} kn, tug {:.1} kn through the water",
                common::heading(set),
                e.tug_speed_through_water_kn
            ),
        ),
        None => ("none".to_string(), "no current".to_string()),
    };
    row(rect.top() + 36.0, "CURRENT", current.0, current.1);
    let sea = match e.waves {
        Some((hs, tp, from)) => (
            format!("Hs {hs:.1} m, {tp:.0} s, {}", common::heading(from)),
            format!("sea Hs {hs:.1} m, Tp {tp:.0} s, from {}", common::heading(from)),
        ),
        None => ("calm".to_string(), "calm sea".to_string()),
    };
    row(rect.top() + 54.0, "SEA", sea.0, sea.1);
    common::describe(&response, said.join("; "));
    response
}
