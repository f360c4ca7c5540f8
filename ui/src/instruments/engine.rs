//! Engine indicator, one per unit: engine rpm as a vertical bar (filled = actual, hollow = the
//! throttle's set-point) with the numbers, the load in %, and a small trend of the engine speed.

use egui::{Align2, Rect, Ui, pos2, vec2};

use super::common::{self, BIG, LABEL, label_font};
use crate::palette::Palette;
use crate::view::{DriveView, TREND_WINDOW_S};

/// Load above which the load reads as a warning [%].
pub const OVERLOAD_PCT: f64 = 100.0;

/// Paints one unit's engine indicator; `rpm_trend` is `[sim time s, rpm]`, oldest first.
pub fn engine_ui(ui: &mut Ui, data: &DriveView, rpm_trend: &[[f64; 2]], pal: &Palette) -> egui::Response {
    let (rect, response) = common::allocate(ui, vec2(125.0, 215.0), vec2(100.0, 160.0));
    let painter = ui.painter_at(rect);
    let body = common::title(&painter, rect, &format!("{} ENGINE", data.name), pal);

    let live = data.engine_running;
    let color = if live { pal.enhanced } else { pal.dim };
    let trend_h = 28.0;
    let bar = Rect::from_min_max(pos2(body.left() + 6.0, body.top() + 6.0), pos2(body.left() + 24.0, body.bottom() - trend_h - 26.0));
    common::vbar(&painter, bar, data.engine_rpm, Some(data.engine_rpm_cmd), data.engine_rpm_rated, color, pal);

    let x = bar.right() + 12.0;
    let right = body.right() - 2.0;
    let mut y = body.top() + 2.0;
    painter.text(pos2(x, y), Align2::LEFT_TOP, "RPM", label_font(LABEL), pal.dim);
    y += 13.0;
    if live {
        common::value_unit(&painter, pos2(right, y), Align2::RIGHT_TOP, &format!("{:.0}", data.engine_rpm), "rpm", BIG - 6.0, color, pal);
    } else {
        common::chip(
            &painter,
            pos2(right, y),
            Align2::RIGHT_TOP,
            "STOPPED",
            LABEL + 1.0,
            pal.alarm,
            pal.on_level(crate::view::AlertLevel::Alarm),
        );
    }
    y += 24.0;
    painter.text(pos2(right, y), Align2::RIGHT_TOP, format!("set {:.0} rpm", data.engine_rpm_cmd), label_font(LABEL + 1.0), pal.regular);
    y += 22.0;
    painter.text(pos2(x, y + 3.0), Align2::LEFT_TOP, "LOAD", label_font(LABEL), pal.dim);
    let load_color = if data.engine_load_pct > OVERLOAD_PCT { pal.warning } else { color };
    common::value_unit(
        &painter,
        pos2(right, y),
        Align2::RIGHT_TOP,
        &format!("{:.0}", data.engine_load_pct),
        "%",
        BIG - 8.0,
        load_color,
        pal,
    );
    y += 22.0;
    let load_bar = Rect::from_min_size(pos2(x, y), vec2(right - x, 8.0));
    common::hbar(&painter, load_bar, data.engine_load_pct, None, 110.0, load_color, pal, true);
    let x100 = load_bar.left() + 2.0 + (load_bar.width() - 4.0) * (100.0 / 110.0);
    painter.vline(x100, load_bar.expand(2.0).y_range(), egui::Stroke::new(1.0, pal.dim));
    y = load_bar.bottom() + 8.0;
    let clutch = if data.clutched { "CLUTCH IN" } else { "CLUTCH OUT" };
    let clutch_color = if data.clutched { pal.dim } else { pal.warning };
    painter.text(pos2(x, y), Align2::LEFT_TOP, clutch, label_font(LABEL), clutch_color);

    // Rated-rpm and idle labels beside the bar.
    painter.text(pos2(bar.left(), bar.bottom() + 3.0), Align2::LEFT_TOP, "0", label_font(LABEL - 1.0), pal.dim);

    // Trend of the engine speed.
    let trend = Rect::from_min_max(pos2(body.left() + 4.0, body.bottom() - trend_h), pos2(body.right() - 2.0, body.bottom() - 2.0));
    let now = rpm_trend.last().map_or(0.0, |p| p[0]);
    common::sparkline(&painter, trend, rpm_trend, now, TREND_WINDOW_S, data.engine_rpm_rated * 1.05, pal.enhanced, &[], pal);
    painter.text(trend.left_top() - vec2(-1.0, 1.0), Align2::LEFT_BOTTOM, "rpm, 3 min", label_font(LABEL - 2.0), pal.dim);

    common::describe(
        &response,
        format!(
            "{} engine {:.0} rpm set {:.0} rpm, load {:.0} %, {}",
            data.name,
            data.engine_rpm,
            data.engine_rpm_cmd,
            data.engine_load_pct,
            if live { clutch } else { "stopped" }
        ),
    );
    response
}
