//! Mini-map: plan view of ship and tug with their tracks, the towline and a scale bar, north-up or
//! ship's-head-up; the other tugs with their lines, and the ghost of the trainee's tug (dashed)
//! where the equilibrium that delivers its order would put it. Clicking it toggles the orientation (the console does that through its state).

use egui::{Align2, Pos2, Sense, Shape, Stroke, StrokeKind, Ui, pos2, vec2};

use super::common::{self, LABEL, label_font};
use crate::palette::{Palette, mix};
use crate::view::MapView;

/// Paints the mini-map with the orientation in `data`.
pub fn minimap_ui(ui: &mut Ui, data: &MapView, pal: &Palette) -> egui::Response {
    minimap_oriented_ui(ui, data, data.north_up, pal)
}

/// Paints the mini-map north-up (`north_up`) or ship's-head-up; the response is clickable.
pub fn minimap_oriented_ui(ui: &mut Ui, data: &MapView, north_up: bool, pal: &Palette) -> egui::Response {
    let avail = ui.available_size();
    let size = vec2(avail.x.clamp(160.0, 290.0), avail.y.clamp(110.0, 190.0));
    let (rect, response) = ui.allocate_exact_size(size, Sense::click());
    let painter = ui.painter_at(rect);
    let body = common::title(&painter, rect, "PLAN", pal);
    let map = body.shrink2(vec2(2.0, 1.0));
    painter.rect_filled(map, 2.0, pal.water);
    painter.rect_stroke(map, 2.0, Stroke::new(1.0, pal.frame), StrokeKind::Inside);
    let painter = painter.with_clip_rect(map.shrink(1.0));

    // View: centred between ship and tug, scaled to show both with a margin.
    let (ship_p, ship_h) = data.ship_pose;
    let (tug_p, _) = data.tug_pose;
    let centre = [(ship_p[0] + tug_p[0]) * 0.5, (ship_p[1] + tug_p[1]) * 0.5];
    let dist = |p: [f64; 2]| ((p[0] - centre[0]).powi(2) + (p[1] - centre[1]).powi(2)).sqrt();
    let half_extent = (dist(ship_p) + data.ship_length_m * 0.6).max(dist(tug_p) + data.tug_length_m).max(60.0) * 1.25;
    let scale = (map.width().min(map.height()) * 0.5) as f64 / half_extent; // points per metre
    // Counter-clockwise rotation of the chart that brings the ship's head up.
    let theta = if north_up { 0.0 } else { ship_h.to_radians() };
    let (sr, cr) = theta.sin_cos();
    let mc = map.center();
    let to_screen = |p: [f64; 2]| -> Pos2 {
        let (n, e) = (p[0] - centre[0], p[1] - centre[1]);
        // Rotate the earth frame so that the ship's head points up when head-up.
        let (e2, n2) = (e * cr - n * sr, e * sr + n * cr);
        pos2(mc.x + (e2 * scale) as f32, mc.y - (n2 * scale) as f32)
    };
    let screen_dir = |heading_deg: f64| common::dial_dir(heading_deg - theta.to_degrees());

    // Tracks.
    let track = |pts: &[[f64; 2]], color| {
        let step = (pts.len() / 400).max(1);
        let line: Vec<Pos2> = pts.iter().step_by(step).map(|p| to_screen(*p)).collect();
        if line.len() >= 2 {
            painter.add(Shape::dashed_line(&line, Stroke::new(1.0, color), 4.0, 3.0));
        }
    };
    track(&data.ship_track, mix(pal.water, pal.regular, 0.55));
    track(&data.tug_track, mix(pal.water, pal.enhanced, 0.55));

    // Lines.
    for (a, b) in data.line.iter().chain(data.other_tugs.iter().filter_map(|t| t.line.as_ref())) {
        painter.line_segment([to_screen(*a), to_screen(*b)], Stroke::new(1.5, pal.caution));
    }

    // Vessels (at least a few points long so they stay visible).
    let ship_len = ((data.ship_length_m * scale) as f32).max(8.0);
    let ship_beam = ((data.ship_beam_m * scale) as f32).max(3.0);
    let ship = common::hull_outline(to_screen(ship_p), screen_dir(ship_h), ship_len, ship_beam, false);
    painter.add(Shape::convex_polygon(ship, mix(pal.water, pal.regular, 0.35), Stroke::new(1.0, pal.regular)));
    let (_, tug_h) = data.tug_pose;
    let tug_len = ((data.tug_length_m * scale) as f32).max(7.0);
    let tug_beam = ((data.tug_beam_m * scale) as f32).max(3.5);
    let tug = common::hull_outline(to_screen(tug_p), screen_dir(tug_h), tug_len, tug_beam, true);
    painter.add(Shape::convex_polygon(tug, pal.enhanced, Stroke::NONE));
    // The other tugs, outlined; the ghost of the trainee's tug at its order's equilibrium, dashed.
    for t in &data.other_tugs {
        let len = ((t.length_m * scale) as f32).max(7.0);
        let beam = ((t.beam_m * scale) as f32).max(3.5);
        let hull = common::hull_outline(to_screen(t.pose.0), screen_dir(t.pose.1), len, beam, true);
        painter.add(Shape::convex_polygon(hull, mix(pal.water, pal.regular, 0.45), Stroke::new(1.0, pal.regular)));
    }
    if let Some((p, h)) = data.ghost {
        let mut ghost = common::hull_outline(to_screen(p), screen_dir(h), tug_len, tug_beam, true);
        if let Some(first) = ghost.first().copied() {
            ghost.push(first);
        }
        painter.add(Shape::dashed_line(&ghost, Stroke::new(1.0, pal.enhanced), 3.0, 2.0));
    }

    // North arrow and orientation.
    let na = pos2(map.right() - 14.0, map.top() + 16.0);
    let nd = screen_dir(0.0);
    common::filled_triangle(&painter, na + nd * 9.0, nd, 9.0, pal.regular);
    painter.line_segment([na - nd * 7.0, na + nd * 2.0], Stroke::new(1.5, pal.regular));
    painter.text(na - nd * 15.0, Align2::CENTER_CENTER, "N", label_font(LABEL - 1.0), pal.regular);
    let orient = if north_up { "NORTH UP" } else { "HEAD UP" };
    painter.text(pos2(map.right() - 28.0, map.top() + 4.0), Align2::RIGHT_TOP, orient, label_font(LABEL - 1.0), pal.dim);

    // Scale bar.
    let target_m = half_extent * 0.6;
    let bar_m = common::nice_step(target_m, 1.0).min(target_m.max(1.0));
    let bar_px = (bar_m * scale) as f32;
    let y = map.bottom() - 8.0;
    let x0 = map.left() + 8.0;
    let s = Stroke::new(1.5, pal.regular);
    painter.line_segment([pos2(x0, y), pos2(x0 + bar_px, y)], s);
    painter.line_segment([pos2(x0, y - 4.0), pos2(x0, y + 1.0)], s);
    painter.line_segment([pos2(x0 + bar_px, y - 4.0), pos2(x0 + bar_px, y + 1.0)], s);
    painter.text(pos2(x0 + bar_px + 5.0, y), Align2::LEFT_CENTER, format!("{bar_m:.0} m"), label_font(LABEL - 1.0), pal.regular);

    let response = response.on_hover_text("Click: north-up / head-up (N)");
    common::describe(&response, format!("plan view, {}, scale bar {bar_m:.0} m", orient.to_lowercase()));
    response
}
