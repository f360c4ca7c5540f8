//! The escort envelope at the ship's present speed (the live capability display): every
//! equilibrium of the trainee's tug's escort capability as a dot in the plane of steering force
//! (across, + to starboard) against braking force (up) on the ship — filled where the tug can hold
//! it inside its heel and line margins, hollow in the caution colour where it is dynamically
//! unstable, dim where it heels or loads the line past the margins — with the tug's present
//! operating point as a ring and its margins to the heel and line limits in words.

use egui::{Align2, Stroke, Ui, pos2, vec2};

use super::common::{self, LABEL, label_font};
use crate::palette::Palette;
use crate::view::CapabilityView;

/// Size the display asks for [points].
pub const CAPABILITY_SIZE: egui::Vec2 = egui::Vec2::new(230.0, 180.0);

/// The largest force either axis is scaled to [t] (a 10 t margin above the largest).
fn scale_t(data: &CapabilityView) -> f64 {
    let most = data.dots.iter().map(|d| d.steering_t.abs().max(d.braking_t)).fold(data.operating.0.abs().max(data.operating.1), f64::max);
    (most / 10.0).ceil() * 10.0 + 10.0
}

/// Paints the envelope.
pub fn capability_ui(ui: &mut Ui, data: &CapabilityView, pal: &Palette) -> egui::Response {
    let (rect, response) = common::allocate(ui, CAPABILITY_SIZE, vec2(160.0, 130.0));
    let painter = ui.painter_at(rect);
    let plot = common::title(&painter, rect, &format!("CAPABILITY AT {:.0} KN", data.grid_speed_kn), pal);
    let plot = egui::Rect::from_min_max(plot.min, pos2(plot.max.x, plot.max.y - 30.0));
    let s = scale_t(data);
    let at = |steer: f64, brake: f64| {
        let x = plot.center().x + (steer / s) as f32 * 0.5 * plot.width();
        let y = plot.bottom() - (brake.max(0.0) / s) as f32 * plot.height();
        pos2(x, y)
    };
    // Axes: steering across the bottom, braking up the middle.
    let axis = Stroke::new(1.0, pal.dim);
    painter.line_segment([pos2(plot.left(), plot.bottom()), pos2(plot.right(), plot.bottom())], axis);
    painter.line_segment([pos2(plot.center().x, plot.bottom()), pos2(plot.center().x, plot.top())], axis);
    painter.text(pos2(plot.left(), plot.bottom() + 1.0), Align2::LEFT_TOP, "P", label_font(LABEL), pal.dim);
    painter.text(pos2(plot.right(), plot.bottom() + 1.0), Align2::RIGHT_TOP, "S", label_font(LABEL), pal.dim);
    painter.text(pos2(plot.center().x + 3.0, plot.top()), Align2::LEFT_TOP, format!("{s:.0} t"), label_font(LABEL), pal.dim);
    for d in &data.dots {
        let p = at(d.steering_t, d.braking_t);
        if d.unstable {
            painter.circle_stroke(p, 2.5, Stroke::new(1.0, pal.caution));
        } else if d.usable {
            painter.circle_filled(p, 2.0, pal.enhanced);
        } else {
            painter.circle_filled(p, 1.5, pal.dim);
        }
    }
    let op = at(data.operating.0, data.operating.1);
    painter.circle_stroke(op, 5.0, Stroke::new(2.0, pal.regular));
    let margins = format!("heel margin {:.1}° · line margin {:.0} t", data.heel_margin_deg, data.line_margin_t);
    let warn = data.heel_margin_deg < 0.0 || data.line_margin_t < 0.0;
    painter.text(
        pos2(rect.left() + 4.0, rect.bottom() - 2.0),
        Align2::LEFT_BOTTOM,
        &margins,
        label_font(LABEL),
        if warn { pal.warning } else { pal.regular },
    );
    let usable = data.dots.iter().filter(|d| d.usable);
    let (steer, brake) = usable.fold((0.0f64, 0.0f64), |m, d| (m.0.max(d.steering_t.abs()), m.1.max(d.braking_t)));
    common::describe(
        &response,
        format!(
            "capability at {:.0} kn: usable steering up to {steer:.0} t, braking up to {brake:.0} t; operating point steering {:.0} t, braking {:.0} t; {margins}",
            data.grid_speed_kn, data.operating.0, data.operating.1
        ),
    );
    response
}
