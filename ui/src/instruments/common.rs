//! Painting helpers shared by the instruments: fonts, dial geometry, value-with-unit text,
//! bars with filled (actual) and hollow (commanded) markers, and a small trend line.

use egui::epaint::PathShape;
use egui::{Align2, Color32, FontId, Painter, Pos2, Rect, Sense, Shape, Stroke, StrokeKind, Ui, Vec2, pos2, vec2};

use crate::palette::Palette;

/// Font for instrument titles and labels.
pub fn label_font(size: f32) -> FontId {
    FontId::proportional(size)
}

/// Font for numbers (monospace so that changing digits do not jitter).
pub fn value_font(size: f32) -> FontId {
    FontId::monospace(size)
}

/// Title size.
pub const TITLE: f32 = 11.5;
/// Label and unit size.
pub const LABEL: f32 = 11.0;
/// Value size.
pub const VALUE: f32 = 15.0;
/// Large value size.
pub const BIG: f32 = 24.0;

/// Allocates the instrument's rect: `preferred` shrunk to the available space, never below `min`.
pub fn allocate(ui: &mut Ui, preferred: Vec2, min: Vec2) -> (Rect, egui::Response) {
    let avail = ui.available_size();
    let size = vec2(preferred.x.min(avail.x).max(min.x), preferred.y.min(avail.y).max(min.y));
    ui.allocate_exact_size(size, Sense::hover())
}

/// Sets the instrument's accessibility label (so tests and screen readers can find it).
pub fn describe(response: &egui::Response, text: String) {
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Meter, true, &text));
}

/// Draws the title in the top-left corner; returns the rect below it.
pub fn title(painter: &Painter, rect: Rect, text: &str, pal: &Palette) -> Rect {
    let r = painter.text(rect.left_top() + vec2(2.0, 1.0), Align2::LEFT_TOP, text, label_font(TITLE), pal.dim);
    Rect::from_min_max(pos2(rect.left(), r.bottom() + 2.0), rect.max)
}

/// Point on a dial: 0° at the top, clockwise positive (screen y points down).
pub fn dial_point(center: Pos2, radius: f32, deg: f64) -> Pos2 {
    let a = deg.to_radians() as f32;
    pos2(center.x + radius * a.sin(), center.y - radius * a.cos())
}

/// Unit vector of a dial direction.
pub fn dial_dir(deg: f64) -> Vec2 {
    let a = deg.to_radians() as f32;
    vec2(a.sin(), -a.cos())
}

/// Polyline along an arc of a dial, from `from_deg` to `to_deg`.
pub fn arc(center: Pos2, radius: f32, from_deg: f64, to_deg: f64) -> Vec<Pos2> {
    let n = (((to_deg - from_deg).abs() / 3.0).ceil() as usize).max(2);
    (0..=n).map(|i| dial_point(center, radius, from_deg + (to_deg - from_deg) * i as f64 / n as f64)).collect()
}

/// Paints an arc band (thick arc line).
pub fn arc_band(painter: &Painter, center: Pos2, radius: f32, from_deg: f64, to_deg: f64, width: f32, color: Color32) {
    if (to_deg - from_deg).abs() < 0.1 {
        return;
    }
    painter.add(Shape::line(arc(center, radius, from_deg, to_deg), Stroke::new(width, color)));
}

/// Paints a value with its unit after it (smaller, dimmer); `anchor` places the pair. Returns the
/// rect of both.
#[allow(clippy::too_many_arguments)]
pub fn value_unit(painter: &Painter, pos: Pos2, anchor: Align2, value: &str, unit: &str, size: f32, color: Color32, pal: &Palette) -> Rect {
    value_unit_boxed(painter, pos, anchor, value, unit, size, color, None, pal)
}

/// Like [`value_unit`], on a filled box of colour `fill` when given (the unit then takes the
/// value's colour): how an alert colours a number legibly on any palette.
#[allow(clippy::too_many_arguments)]
pub fn value_unit_boxed(
    painter: &Painter,
    pos: Pos2,
    anchor: Align2,
    value: &str,
    unit: &str,
    size: f32,
    color: Color32,
    fill: Option<Color32>,
    pal: &Palette,
) -> Rect {
    let unit_color = if fill.is_some() { color } else { pal.dim };
    let vg = painter.layout_no_wrap(value.to_string(), value_font(size), color);
    let ug = painter.layout_no_wrap(unit.to_string(), label_font((size * 0.62).max(LABEL)), unit_color);
    let gap = if unit.is_empty() { 0.0 } else { 3.0 };
    let size_all = vec2(vg.size().x + gap + ug.size().x, vg.size().y.max(ug.size().y));
    let rect = anchor.anchor_size(pos, size_all);
    if let Some(fill) = fill {
        painter.rect_filled(rect.expand2(vec2(6.0, 1.0)), 3.0, fill);
    }
    let vpos = pos2(rect.left(), rect.bottom() - vg.size().y);
    // Units sit on the value's baseline (approximately: bottom-aligned, nudged up).
    let upos = pos2(rect.left() + vg.size().x + gap, rect.bottom() - ug.size().y - (vg.size().y - ug.size().y) * 0.12);
    painter.galley(vpos, vg, color);
    painter.galley(upos, ug, unit_color);
    rect
}

/// Paints "LABEL  value unit" on one line inside `rect` at height `y`: label left, value right.
#[allow(clippy::too_many_arguments)]
pub fn label_value_row(painter: &Painter, rect: Rect, y: f32, label: &str, value: &str, unit: &str, color: Color32, pal: &Palette) {
    painter.text(pos2(rect.left() + 2.0, y), Align2::LEFT_CENTER, label, label_font(LABEL), pal.dim);
    value_unit(painter, pos2(rect.right() - 2.0, y), Align2::RIGHT_CENTER, value, unit, VALUE, color, pal);
}

/// Formats an angle with its side: "S 35°", "P 12°", "0°" (positive = starboard).
pub fn side_deg(deg: f64, decimals: usize) -> String {
    let shown = format!("{:.*}", decimals, deg.abs());
    let zero = format!("{:.*}", decimals, 0.0);
    if shown == zero {
        format!("{zero}°")
    } else if (deg.abs() - 180.0).abs() < 0.5 * 10f64.powi(-(decimals as i32)) {
        format!("{shown}°")
    } else if deg > 0.0 {
        format!("S {shown}°")
    } else {
        format!("P {shown}°")
    }
}

/// Formats a heading as three digits: "005°".
pub fn heading(deg: f64) -> String {
    let d = deg.rem_euclid(360.0).round() as i64 % 360;
    format!("{d:03}°")
}

/// A hollow triangle marker pointing along `dir` with its tip at `tip`.
pub fn hollow_triangle(painter: &Painter, tip: Pos2, dir: Vec2, size: f32, stroke: Stroke) {
    let n = vec2(-dir.y, dir.x);
    let base = tip - dir * size;
    let pts = vec![tip, base + n * size * 0.6, base - n * size * 0.6];
    painter.add(Shape::Path(PathShape::closed_line(pts, stroke)));
}

/// A filled triangle marker pointing along `dir` with its tip at `tip`.
pub fn filled_triangle(painter: &Painter, tip: Pos2, dir: Vec2, size: f32, color: Color32) {
    let n = vec2(-dir.y, dir.x);
    let base = tip - dir * size;
    let pts = vec![tip, base + n * size * 0.6, base - n * size * 0.6];
    painter.add(Shape::convex_polygon(pts, color, Stroke::NONE));
}

/// A horizontal bar from 0 to `max`: filled to `actual`, hollow marker at `command`.
#[allow(clippy::too_many_arguments)]
pub fn hbar(painter: &Painter, rect: Rect, actual: f64, command: Option<f64>, max: f64, fill: Color32, pal: &Palette, frame: bool) {
    if frame {
        painter.rect_stroke(rect, 1.0, Stroke::new(1.0, pal.frame), StrokeKind::Inside);
    }
    let frac = |v: f64| if max > 0.0 { (v / max).clamp(0.0, 1.0) as f32 } else { 0.0 };
    let inner = rect.shrink(2.0);
    let filled = Rect::from_min_max(inner.min, pos2(inner.left() + inner.width() * frac(actual), inner.bottom()));
    painter.rect_filled(filled, 0.0, fill);
    if let Some(c) = command {
        let x = inner.left() + inner.width() * frac(c);
        let tip = pos2(x, rect.top() - 1.0);
        hollow_triangle(painter, tip, vec2(0.0, 1.0), 7.0, Stroke::new(1.5, pal.regular));
        painter.vline(x, rect.y_range(), Stroke::new(1.5, pal.regular));
    }
}

/// A vertical bar from 0 (bottom) to `max` (top): filled to `actual`, hollow marker at `command`.
pub fn vbar(painter: &Painter, rect: Rect, actual: f64, command: Option<f64>, max: f64, fill: Color32, pal: &Palette) {
    painter.rect_stroke(rect, 1.0, Stroke::new(1.0, pal.frame), StrokeKind::Inside);
    let frac = |v: f64| if max > 0.0 { (v / max).clamp(0.0, 1.0) as f32 } else { 0.0 };
    let inner = rect.shrink(2.0);
    let filled = Rect::from_min_max(pos2(inner.left(), inner.bottom() - inner.height() * frac(actual)), inner.max);
    painter.rect_filled(filled, 0.0, fill);
    if let Some(c) = command {
        let y = inner.bottom() - inner.height() * frac(c);
        let tip = pos2(rect.right() + 1.0, y);
        hollow_triangle(painter, tip, vec2(-1.0, 0.0), 8.0, Stroke::new(1.5, pal.regular));
        painter.hline(rect.x_range(), y, Stroke::new(1.5, pal.regular));
    }
}

/// A small trend line of `[t, value]` points over the last `window_s` before `now_s`, scaled to
/// `0 … y_max`; optional horizontal reference lines `(value, colour)`.
#[allow(clippy::too_many_arguments)]
pub fn sparkline(
    painter: &Painter,
    rect: Rect,
    points: &[[f64; 2]],
    now_s: f64,
    window_s: f64,
    y_max: f64,
    color: Color32,
    refs: &[(f64, Color32)],
    pal: &Palette,
) {
    painter.rect_stroke(rect, 1.0, Stroke::new(1.0, pal.frame), StrokeKind::Inside);
    let inner = rect.shrink(2.0);
    let y_max = if y_max > 0.0 { y_max } else { 1.0 };
    let to_screen = |t: f64, v: f64| {
        let fx = ((t - (now_s - window_s)) / window_s).clamp(0.0, 1.0) as f32;
        let fy = (v / y_max).clamp(0.0, 1.0) as f32;
        pos2(inner.left() + fx * inner.width(), inner.bottom() - fy * inner.height())
    };
    for (v, c) in refs {
        if *v > 0.0 && *v <= y_max {
            let y = to_screen(now_s, *v).y;
            painter.add(Shape::dashed_line(&[pos2(inner.left(), y), pos2(inner.right(), y)], Stroke::new(1.0, *c), 3.0, 3.0));
        }
    }
    let start = now_s - window_s;
    let pts: Vec<Pos2> = points.iter().filter(|p| p[0] >= start && p[0] <= now_s + 1e-9).map(|p| to_screen(p[0], p[1])).collect();
    if pts.len() >= 2 {
        painter.add(Shape::line(pts, Stroke::new(1.5, color)));
    }
}

/// A small plan-view hull outline (bow towards `dir`), length and beam in points.
pub fn hull_outline(center: Pos2, dir: Vec2, length: f32, beam: f32, blunt: bool) -> Vec<Pos2> {
    let n = vec2(-dir.y, dir.x); // to starboard when dir is ahead (screen coordinates)
    let l2 = length * 0.5;
    let b2 = beam * 0.5;
    let p = |x: f32, y: f32| center + dir * x + n * y;
    if blunt {
        // Tug: short, wide, rounded bow, square transom.
        vec![
            p(l2, 0.0),
            p(l2 * 0.85, b2 * 0.65),
            p(l2 * 0.55, b2),
            p(-l2, b2 * 0.9),
            p(-l2, -b2 * 0.9),
            p(l2 * 0.55, -b2),
            p(l2 * 0.85, -b2 * 0.65),
        ]
    } else {
        // Ship: parallel body, pointed bow.
        vec![p(l2, 0.0), p(l2 * 0.7, b2), p(-l2 * 0.92, b2), p(-l2, b2 * 0.6), p(-l2, -b2 * 0.6), p(-l2 * 0.92, -b2), p(l2 * 0.7, -b2)]
    }
}

/// A text chip: filled rounded rect with centred text; returns its rect.
pub fn chip(painter: &Painter, pos: Pos2, anchor: Align2, text: &str, size: f32, fill: Color32, text_color: Color32) -> Rect {
    let g = painter.layout_no_wrap(text.to_string(), label_font(size), text_color);
    let rect = anchor.anchor_size(pos, g.size() + vec2(12.0, 4.0));
    painter.rect_filled(rect, 3.0, fill);
    painter.galley(rect.center() - g.size() * 0.5, g, text_color);
    rect
}

/// A text chip with an outline only.
pub fn outline_chip(painter: &Painter, pos: Pos2, anchor: Align2, text: &str, size: f32, color: Color32) -> Rect {
    let g = painter.layout_no_wrap(text.to_string(), label_font(size), color);
    let rect = anchor.anchor_size(pos, g.size() + vec2(12.0, 4.0));
    painter.rect_stroke(rect, 3.0, Stroke::new(1.0, color), StrokeKind::Inside);
    painter.galley(rect.center() - g.size() * 0.5, g, color);
    rect
}

/// A "nice" scale step (1, 2 or 5 × 10ⁿ) for about `target` divisions of `range`.
pub fn nice_step(range: f64, target: f64) -> f64 {
    if range <= 0.0 || !range.is_finite() {
        return 1.0;
    }
    let raw = range / target.max(1.0);
    let mag = 10f64.powf(raw.log10().floor());
    let norm = raw / mag;
    let n = if norm < 1.5 {
        1.0
    } else if norm < 3.5 {
        2.0
    } else if norm < 7.5 {
        5.0
    } else {
        10.0
    };
    n * mag
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn side_formatting() {
        assert_eq!(side_deg(35.2, 0), "S 35°");
        assert_eq!(side_deg(-12.0, 0), "P 12°");
        assert_eq!(side_deg(0.3, 0), "0°");
        assert_eq!(side_deg(180.0, 0), "180°");
        assert_eq!(side_deg(-8.46, 1), "P 8.5°");
    }

    #[test]
    fn heading_three_digits() {
        assert_eq!(heading(5.2), "005°");
        assert_eq!(heading(359.7), "000°");
        assert_eq!(heading(-10.0), "350°");
    }

    #[test]
    fn nice_steps() {
        assert_eq!(nice_step(400.0, 4.0), 100.0);
        assert_eq!(nice_step(180.0, 4.0), 50.0);
        assert_eq!(nice_step(30.0, 3.0), 10.0);
    }
}
