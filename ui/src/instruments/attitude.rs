//! Tug attitude: an inclinometer (the tug's cross-section seen from astern, heeled, on a scale with
//! the deck-edge and girting-limit marks each side) and the drift angle (the hull in plan against
//! its course through the water), with speed and heading.

use egui::{Align2, Pos2, Rect, Shape, Stroke, Ui, Vec2, pos2, vec2};

use super::common::{self, LABEL, label_font};
use crate::palette::Palette;
use crate::view::{AlertLevel, TugAttitudeView};

/// Alert level of the heel (same thresholds as [`crate::alerts::derive_alerts`]).
pub fn heel_level(d: &TugAttitudeView) -> Option<AlertLevel> {
    let h = d.heel_deg.abs();
    if h > d.heel_limit_deg {
        Some(AlertLevel::Alarm)
    } else if h > d.deck_edge_deg {
        Some(AlertLevel::Warning)
    } else {
        None
    }
}

fn rotate(v: Vec2, deg: f64) -> Vec2 {
    let (s, c) = (deg.to_radians() as f32).sin_cos();
    vec2(v.x * c - v.y * s, v.x * s + v.y * c)
}

/// Paints the tug-attitude indicator.
pub fn attitude_ui(ui: &mut Ui, data: &TugAttitudeView, pal: &Palette) -> egui::Response {
    let (rect, response) = common::allocate(ui, vec2(290.0, 118.0), vec2(180.0, 100.0));
    let painter = ui.painter_at(rect);
    let body = common::title(&painter, rect, "TUG ATTITUDE", pal);
    // Three columns: inclinometer, drift picture, numbers.
    let w = body.width();
    let left = Rect::from_min_size(body.min, vec2(w * 0.38, body.height()));
    let mid = Rect::from_min_size(pos2(left.right(), body.top()), vec2(w * 0.26, body.height()));
    let nums = Rect::from_min_max(pos2(mid.right() + 6.0, body.top()), body.max);

    // Inclinometer.
    let level = heel_level(data);
    let color = pal.level_or_enhanced(level);
    let scale_max = (data.heel_limit_deg * 1.6).max(20.0);
    let r = (left.height() - 8.0).min(left.width() * 0.5 / (scale_max.to_radians().sin() as f32).max(0.3) - 12.0).max(20.0);
    let c = pos2(left.center().x, left.top() + r + 4.0);
    common::arc_band(&painter, c, r, -scale_max, scale_max, 1.5, pal.frame);
    let mut d = -(scale_max / 5.0).floor() * 5.0;
    while d <= scale_max {
        let major = (d as i64) % 10 == 0;
        let len = if major { 7.0 } else { 3.5 };
        painter.line_segment([common::dial_point(c, r, d), common::dial_point(c, r - len, d)], Stroke::new(1.0, pal.dim));
        d += 5.0;
    }
    for side in [-1.0, 1.0] {
        for (deg, col) in [(data.deck_edge_deg, pal.warning), (data.heel_limit_deg, pal.alarm)] {
            let a = side * deg;
            painter.line_segment([common::dial_point(c, r + 2.0, a), common::dial_point(c, r - 9.0, a)], Stroke::new(2.5, col));
        }
    }
    painter.text(common::dial_point(c, r + 9.0, -scale_max), Align2::RIGHT_CENTER, "P", label_font(LABEL), pal.dim);
    painter.text(common::dial_point(c, r + 9.0, scale_max), Align2::LEFT_CENTER, "S", label_font(LABEL), pal.dim);
    // Cross-section seen from astern (starboard on the right), heeled about its centre.
    let s = (r * 0.30).min(left.width() * 0.3);
    let section = [vec2(-1.0, -0.25), vec2(1.0, -0.25), vec2(0.8, 0.35), vec2(0.3, 0.55), vec2(-0.3, 0.55), vec2(-0.8, 0.35)];
    let hc = pos2(c.x, c.y - s * 0.3);
    let pts: Vec<Pos2> = section.iter().map(|p| hc + rotate(*p * s, data.heel_deg)).collect();
    painter.add(Shape::convex_polygon(pts, pal.surface, Stroke::new(1.5, color)));
    let mast_top = hc + rotate(vec2(0.0, -1.0), data.heel_deg) * (r - 2.0);
    painter.line_segment([hc + rotate(vec2(0.0, -0.25 * s), data.heel_deg), mast_top], Stroke::new(2.5, color));
    // The waterline stays level.
    painter.hline((c.x - s * 1.6)..=(c.x + s * 1.6), hc.y + s * 0.1, Stroke::new(1.0, pal.dim));

    // Drift: the course through the water points up, the hull is turned by the drift angle.
    let pr = (mid.width() * 0.5 - 6.0).min(mid.height() * 0.5 - 6.0).max(12.0);
    let pc = mid.center();
    painter.circle_stroke(pc, pr, Stroke::new(1.0, pal.frame));
    painter.add(Shape::dashed_line(&[pc + vec2(0.0, pr), pc - vec2(0.0, pr)], Stroke::new(1.0, pal.dim), 3.0, 3.0));
    common::filled_triangle(&painter, pc - vec2(0.0, pr + 1.0), vec2(0.0, -1.0), 6.0, pal.dim);
    let hull = common::hull_outline(pc, common::dial_dir(data.drift_deg), pr * 1.5, pr * 0.6, true);
    painter.add(Shape::convex_polygon(hull, pal.surface, Stroke::new(1.5, pal.enhanced)));

    // Numbers.
    let heel_text = common::side_deg(data.heel_deg, 1);
    let row_h = nums.height() / 4.0;
    let y = |i: f32| nums.top() + row_h * (i + 0.5);
    common::label_value_row(&painter, nums, y(0.0), "HEEL", &heel_text, "", color, pal);
    common::label_value_row(&painter, nums, y(1.0), "DRIFT", &common::side_deg(data.drift_deg, 0), "", pal.enhanced, pal);
    common::label_value_row(&painter, nums, y(2.0), "SPD", &format!("{:.1}", data.speed_kn), "kn", pal.enhanced, pal);
    common::label_value_row(&painter, nums, y(3.0), "HDG", &common::heading(data.heading_deg), "", pal.enhanced, pal);

    common::describe(
        &response,
        format!(
            "tug heel {heel_text} (deck edge {:.1}°, limit {:.1}°), drift {}, speed {:.1} kn, heading {}",
            data.deck_edge_deg,
            data.heel_limit_deg,
            common::side_deg(data.drift_deg, 0),
            data.speed_kn,
            common::heading(data.heading_deg)
        ),
    );
    response
}
