//! Azimuth drive indicator, one per unit: a round dial with the tug's outline, a filled needle for
//! the actual thrust direction and a hollow marker for the commanded one; under it the propeller
//! thrust bar (filled = actual rpm, hollow = commanded) and the drive's state ("AT SET-POINT" when
//! angle and rpm agree with their orders).

use egui::{Align2, Shape, Stroke, Ui, pos2, vec2};

use super::common::{self, LABEL, VALUE, label_font, value_font};
use crate::palette::{Palette, mix};
use crate::view::{AlertLevel, DriveView};

/// Angle error under which the drive counts as at its set-point [°].
pub const AT_SET_POINT_DEG: f64 = 2.0;
/// Propeller-speed error under which the drive counts as at its set-point [fraction of max].
pub const AT_SET_POINT_RPM_FRAC: f64 = 0.03;

/// What the drive is doing, in words and colour.
fn drive_state(d: &DriveView, pal: &Palette) -> (&'static str, egui::Color32, Option<AlertLevel>) {
    if !d.engine_running {
        ("ENGINE LOST", pal.alarm, Some(AlertLevel::Alarm))
    } else if !d.clutched {
        ("DECLUTCHED", pal.warning, Some(AlertLevel::Warning))
    } else if at_set_point(d) {
        ("AT SET-POINT", pal.enhanced, None)
    } else if crate::input::angle_diff_deg(d.azimuth_cmd_deg, d.azimuth_deg).abs() >= AT_SET_POINT_DEG {
        ("SLEWING", pal.regular, None)
    } else {
        ("RPM CHANGING", pal.regular, None)
    }
}

/// Whether the actual angle and rpm agree with their orders.
pub fn at_set_point(d: &DriveView) -> bool {
    let angle_ok = crate::input::angle_diff_deg(d.azimuth_cmd_deg, d.azimuth_deg).abs() < AT_SET_POINT_DEG;
    let rpm_ok = (d.prop_rpm_cmd - d.prop_rpm).abs() <= AT_SET_POINT_RPM_FRAC * d.prop_rpm_max.max(1.0);
    angle_ok && rpm_ok
}

/// Paints the azimuth dial and thrust bar of one unit.
pub fn azimuth_ui(ui: &mut Ui, data: &DriveView, pal: &Palette) -> egui::Response {
    let (rect, response) = common::allocate(ui, vec2(175.0, 215.0), vec2(120.0, 160.0));
    let painter = ui.painter_at(rect);
    let body = common::title(&painter, rect, &format!("{} AZIMUTH", data.name), pal);

    // Dial.
    let text_h = 74.0;
    let radius = ((body.height() - text_h).min(body.width()) * 0.5 - 10.0).max(30.0);
    let center = pos2(body.center().x, body.top() + radius + 8.0);
    painter.circle_filled(center, radius, pal.surface);
    painter.circle_stroke(center, radius, Stroke::new(1.5, pal.frame));
    for i in 0..36 {
        let deg = f64::from(i) * 10.0;
        let (len, w, c) = if i % 9 == 0 {
            (9.0, 2.0, pal.regular)
        } else if i % 3 == 0 {
            (6.0, 1.5, pal.dim)
        } else {
            (3.5, 1.0, pal.dim)
        };
        painter.line_segment([common::dial_point(center, radius, deg), common::dial_point(center, radius - len, deg)], Stroke::new(w, c));
    }
    let lbl = label_font(LABEL);
    for (deg, text) in [(0.0, "0"), (90.0, "S90"), (180.0, "180"), (-90.0, "P90")] {
        painter.text(common::dial_point(center, radius - 21.0, deg), Align2::CENTER_CENTER, text, lbl.clone(), pal.dim);
    }
    // Tug outline, bow up.
    let hull = common::hull_outline(center, vec2(0.0, -1.0), radius * 0.62, radius * 0.30, true);
    painter.add(Shape::closed_line(hull, Stroke::new(1.0, mix(pal.surface, pal.dim, 0.6))));

    let live = data.engine_running && data.clutched;
    let needle_color = if live { pal.enhanced } else { pal.dim };
    // Actual: a filled needle from the hub toward the thrust direction.
    let dir = common::dial_dir(data.azimuth_deg);
    let n = vec2(-dir.y, dir.x);
    let tip = center + dir * (radius - 4.0);
    let base = center - dir * radius * 0.18;
    painter.add(Shape::convex_polygon(vec![tip, base + n * 6.0, base - n * 6.0], needle_color, Stroke::NONE));
    painter.circle_filled(center, 4.5, needle_color);
    // Commanded: a hollow triangle outside the ring, pointing at the centre.
    let cdir = common::dial_dir(data.azimuth_cmd_deg);
    common::hollow_triangle(&painter, center + cdir * (radius + 1.0), -cdir, 10.0, Stroke::new(2.0, pal.regular));

    // Angle numbers.
    let mut y = center.y + radius + 14.0;
    let angle = common::side_deg(data.azimuth_deg, 0);
    common::value_unit(&painter, pos2(center.x, y), Align2::CENTER_CENTER, &angle, "", VALUE + 2.0, needle_color, pal);
    y += 16.0;
    painter.text(
        pos2(center.x, y),
        Align2::CENTER_CENTER,
        format!("set {}", common::side_deg(data.azimuth_cmd_deg, 0)),
        label_font(LABEL),
        pal.regular,
    );

    // Thrust bar: propeller rpm, actual filled, commanded hollow.
    y += 15.0;
    let bar = egui::Rect::from_min_size(pos2(body.left() + 6.0, y), vec2(body.width() - 12.0, 11.0));
    common::hbar(&painter, bar, data.prop_rpm, Some(data.prop_rpm_cmd), data.prop_rpm_max, needle_color, pal, true);
    y = bar.bottom() + 9.0;
    painter.text(pos2(bar.left(), y), Align2::LEFT_CENTER, "PROP", label_font(LABEL), pal.dim);
    let rpm = format!("{:.0}/{:.0}", data.prop_rpm, data.prop_rpm_cmd);
    common::value_unit(&painter, pos2(bar.right(), y), Align2::RIGHT_CENTER, &rpm, "rpm", LABEL + 1.0, pal.regular, pal);

    // State.
    let (state, color, level) = drive_state(data, pal);
    let y = (y + 15.0).min(rect.bottom() - 8.0);
    match level {
        None => {
            painter.text(pos2(center.x, y), Align2::CENTER_CENTER, state, value_font(LABEL), color);
        }
        Some(level) => {
            common::chip(&painter, pos2(center.x, y), Align2::CENTER_CENTER, state, LABEL, color, pal.on_level(level));
        }
    }

    common::describe(
        &response,
        format!(
            "{} azimuth {} set {}, propeller {:.0} of {:.0} rpm, {}",
            data.name,
            angle,
            common::side_deg(data.azimuth_cmd_deg, 0),
            data.prop_rpm,
            data.prop_rpm_cmd,
            state
        ),
    );
    response
}
