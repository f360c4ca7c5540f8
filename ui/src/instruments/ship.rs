//! The escorted ship: speed, heading, rate of turn, rudder (a centre-zero bar, filled = actual,
//! hollow = ordered) and the propulsion and steering state.

use egui::{Align2, Rect, Stroke, Ui, pos2, vec2};

use super::common::{self, LABEL, VALUE, label_font};
use crate::palette::Palette;
use crate::view::{AlertLevel, ShipView};

/// Paints the ship indicator.
pub fn ship_ui(ui: &mut Ui, data: &ShipView, pal: &Palette) -> egui::Response {
    let (rect, response) = common::allocate(ui, vec2(290.0, 122.0), vec2(180.0, 100.0));
    let painter = ui.painter_at(rect);
    let body = common::title(&painter, rect, "SHIP", pal);
    let half = body.width() * 0.5;
    let col1 = Rect::from_min_size(body.min, vec2(half - 8.0, body.height()));
    let col2 = Rect::from_min_max(pos2(body.left() + half + 8.0, body.top()), body.max);

    let mut y = body.top() + 9.0;
    common::label_value_row(&painter, col1, y, "SPEED", &format!("{:.1}", data.speed_kn), "kn", pal.enhanced, pal);
    common::label_value_row(&painter, col2, y, "HDG", &common::heading(data.heading_deg), "", pal.enhanced, pal);
    y += 22.0;
    let rot = common::side_deg(data.rate_of_turn_deg_min, 1).replace('°', "");
    common::label_value_row(&painter, col1, y, "ROT", &rot, "°/min", pal.enhanced, pal);
    common::label_value_row(&painter, col2, y, "RUDDER", &common::side_deg(data.rudder_deg, 0), "", pal.enhanced, pal);
    y += 18.0;

    // Rudder bar, centre zero, port left.
    let bar = Rect::from_min_size(pos2(body.left() + 2.0, y), vec2(body.width() - 4.0, 10.0));
    painter.rect_stroke(bar, 1.0, Stroke::new(1.0, pal.frame), egui::StrokeKind::Inside);
    let max = data.rudder_max_deg.max(1.0);
    let cx = bar.center().x;
    let half_w = bar.width() * 0.5 - 2.0;
    let x_of = |deg: f64| cx + half_w * (deg / max).clamp(-1.0, 1.0) as f32;
    let xa = x_of(data.rudder_deg);
    let fill_color = if data.steering_ok { pal.enhanced } else { pal.warning };
    painter.rect_filled(Rect::from_x_y_ranges(cx.min(xa)..=cx.max(xa), bar.shrink(2.0).y_range()), 0.0, fill_color);
    let xc = x_of(data.rudder_cmd_deg);
    common::hollow_triangle(&painter, pos2(xc, bar.top() - 1.0), vec2(0.0, 1.0), 7.0, Stroke::new(1.5, pal.regular));
    for d in [-max, -max / 2.0, 0.0, max / 2.0, max] {
        painter.vline(x_of(d), bar.bottom()..=bar.bottom() + 3.0, Stroke::new(1.0, pal.dim));
    }
    painter.text(pos2(bar.left(), bar.bottom() + 3.0), Align2::LEFT_TOP, format!("P{max:.0}"), label_font(LABEL - 2.0), pal.dim);
    painter.text(pos2(bar.right(), bar.bottom() + 3.0), Align2::RIGHT_TOP, format!("S{max:.0}"), label_font(LABEL - 2.0), pal.dim);
    y = bar.bottom() + 22.0;

    painter.text(pos2(col1.left() + 2.0, y), Align2::LEFT_CENTER, "PROPULSION", label_font(LABEL), pal.dim);
    if data.propulsion_ok {
        painter.text(pos2(col2.right() - 2.0, y), Align2::RIGHT_CENTER, &data.propulsion, label_font(VALUE - 1.0), pal.regular);
    } else {
        common::chip(
            &painter,
            pos2(col2.right(), y),
            Align2::RIGHT_CENTER,
            &data.propulsion,
            LABEL + 1.0,
            pal.warning,
            pal.on_level(AlertLevel::Warning),
        );
    }
    y += 20.0;
    painter.text(pos2(col1.left() + 2.0, y), Align2::LEFT_CENTER, "STEERING", label_font(LABEL), pal.dim);
    if data.steering_ok {
        painter.text(pos2(col2.right() - 2.0, y), Align2::RIGHT_CENTER, "OK", label_font(VALUE - 1.0), pal.regular);
    } else {
        common::chip(
            &painter,
            pos2(col2.right(), y),
            Align2::RIGHT_CENTER,
            "RUDDER JAMMED",
            LABEL + 1.0,
            pal.warning,
            pal.on_level(AlertLevel::Warning),
        );
    }

    common::describe(
        &response,
        format!(
            "ship speed {:.1} kn, heading {}, rate of turn {} °/min, rudder {} ordered {}, propulsion {}, steering {}",
            data.speed_kn,
            common::heading(data.heading_deg),
            rot,
            common::side_deg(data.rudder_deg, 0),
            common::side_deg(data.rudder_cmd_deg, 0),
            data.propulsion,
            if data.steering_ok { "ok" } else { "failed" }
        ),
    );
    response
}
