//! Forces of the line on the ship: the steering (transverse) and braking (longitudinal) components
//! and their resultant drawn as vectors at the ship's stern on a small plan silhouette (bow up),
//! with the numbers in tonnes.

use egui::{Align2, Shape, Stroke, Ui, pos2, vec2};

use super::common::{self, LABEL, label_font};
use crate::palette::{Palette, mix};
use crate::view::ShipForcesView;

/// Paints the ship-forces indicator.
pub fn ship_forces_ui(ui: &mut Ui, data: &ShipForcesView, pal: &Palette) -> egui::Response {
    let (rect, response) = common::allocate(ui, vec2(290.0, 128.0), vec2(180.0, 100.0));
    let painter = ui.painter_at(rect);
    let body = common::title(&painter, rect, "LINE FORCE ON SHIP", pal);

    // Silhouette on the left, bow up, the tow point (centre lead aft) at the stern with room
    // astern and abeam for the force vector.
    let pic_w = (body.height() * 1.1).min(body.width() * 0.45);
    let pic = egui::Rect::from_min_size(body.min, vec2(pic_w, body.height()));
    let hull_len = pic.height() * 0.50;
    let hull_c = pos2(pic.center().x, pic.top() + hull_len * 0.5 + 2.0);
    let hull = common::hull_outline(hull_c, vec2(0.0, -1.0), hull_len, hull_len * 0.2, false);
    painter.add(Shape::convex_polygon(hull.clone(), pal.surface, Stroke::NONE));
    painter.add(Shape::closed_line(hull, Stroke::new(1.5, pal.dim)));
    let tow = pos2(hull_c.x, hull_c.y + hull_len * 0.5);
    painter.circle_filled(tow, 2.5, pal.regular);

    // Scale: a round number of tonnes at least as large as the largest force fills the room.
    let full = data.steering_t.abs().max(data.braking_t.abs()).max(data.bollard_pull_t).max(20.0);
    let scale = common::nice_step(full, 1.0).max(full);
    let room = (pic.bottom() - tow.y - 4.0).min(pic.width() * 0.5 - 4.0).max(16.0);
    let px = |t: f64| (t / scale) as f32 * room;
    let steer = vec2(px(data.steering_t), 0.0);
    let brake = vec2(0.0, px(data.braking_t));
    let comp = Stroke::new(1.5, pal.regular);
    if steer.length() > 1.0 {
        painter.add(Shape::dashed_line(&[tow + brake, tow + brake + steer], comp, 4.0, 3.0));
        painter.add(Shape::dashed_line(&[tow, tow + steer], Stroke::new(1.0, pal.dim), 2.0, 3.0));
    }
    if brake.length() > 1.0 {
        painter.add(Shape::dashed_line(&[tow + steer, tow + steer + brake], comp, 4.0, 3.0));
        painter.add(Shape::dashed_line(&[tow, tow + brake], Stroke::new(1.0, pal.dim), 2.0, 3.0));
    }
    let res = steer + brake;
    if res.length() > 2.0 {
        painter.arrow(tow, res, Stroke::new(3.0, pal.enhanced));
    }
    painter.text(
        pic.right_bottom() + vec2(-2.0, -2.0),
        Align2::RIGHT_BOTTOM,
        format!("ring {scale:.0} t"),
        label_font(LABEL - 2.0),
        pal.dim,
    );
    painter.circle_stroke(tow, room, Stroke::new(1.0, mix(pal.background, pal.frame, 0.8)));

    // Numbers on the right.
    let nums = egui::Rect::from_min_max(pos2(pic.right() + 8.0, body.top()), body.max);
    let side = if data.steering_t > 0.05 {
        " S"
    } else if data.steering_t < -0.05 {
        " P"
    } else {
        ""
    };
    let mut y = nums.top() + 14.0;
    common::label_value_row(
        &painter,
        nums,
        y,
        "STEERING",
        &format!("{:.0}", data.steering_t.abs()),
        &format!("t{side}"),
        pal.enhanced,
        pal,
    );
    y += 28.0;
    let braking_word = if data.braking_t >= 0.0 { "BRAKING" } else { "TOWING AHEAD" };
    common::label_value_row(&painter, nums, y, braking_word, &format!("{:.0}", data.braking_t.abs()), "t", pal.enhanced, pal);
    y += 28.0;
    common::label_value_row(&painter, nums, y, "LINE PULL", &format!("{:.0}", data.bollard_pull_t), "t", pal.regular, pal);

    common::describe(
        &response,
        format!("steering {:.0} t{side}, braking {:.0} t, line pull {:.0} t", data.steering_t.abs(), data.braking_t, data.bollard_pull_t),
    );
    response
}
