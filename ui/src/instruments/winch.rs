//! Winch indicator: line out (m), mode, brake state and line speed (a centre-zero bar, pay-out to
//! the right). After a towline break the panel says "LINE PARTED" in the alarm colour and shows
//! no line out or line speed: nothing is fast to the drum, so no reading pretends motion.

use egui::{Align2, Rect, Stroke, Ui, pos2, vec2};

use super::common::{self, BIG, LABEL, VALUE, label_font};
use crate::palette::Palette;
use crate::view::{AlertLevel, WinchView};

/// Paints the winch indicator.
pub fn winch_ui(ui: &mut Ui, data: &WinchView, pal: &Palette) -> egui::Response {
    let (rect, response) = common::allocate(ui, vec2(150.0, 215.0), vec2(110.0, 160.0));
    let painter = ui.painter_at(rect);
    let body = common::title(&painter, rect, "WINCH", pal);
    if data.parted {
        parted_ui(&painter, body, pal);
        common::describe(&response, "winch: line parted, no line on the drum end".to_string());
        return response;
    }
    let left = body.left() + 4.0;
    let right = body.right() - 4.0;

    let mut y = body.top() + 4.0;
    painter.text(pos2(left, y), Align2::LEFT_TOP, "LINE OUT", label_font(LABEL), pal.dim);
    y += 14.0;
    common::value_unit(&painter, pos2(right, y), Align2::RIGHT_TOP, &format!("{:.0}", data.line_out_m), "m", BIG, pal.enhanced, pal);
    y += 34.0;

    painter.text(pos2(left, y), Align2::LEFT_TOP, "MODE", label_font(LABEL), pal.dim);
    common::outline_chip(&painter, pos2(right, y - 2.0), Align2::RIGHT_TOP, &data.mode, VALUE - 2.0, pal.enhanced);
    y += 24.0;

    painter.text(pos2(left, y), Align2::LEFT_TOP, "BRAKE", label_font(LABEL), pal.dim);
    if data.brake_failed {
        common::chip(&painter, pos2(right, y - 2.0), Align2::RIGHT_TOP, "FAILED", VALUE - 2.0, pal.alarm, pal.on_level(AlertLevel::Alarm));
    } else if data.brake_on {
        common::outline_chip(&painter, pos2(right, y - 2.0), Align2::RIGHT_TOP, "ON", VALUE - 2.0, pal.regular);
    } else {
        painter.text(pos2(right - 6.0, y), Align2::RIGHT_TOP, "OFF", label_font(VALUE - 2.0), pal.dim);
    }
    y += 26.0;

    painter.text(pos2(left, y), Align2::LEFT_TOP, "LINE SPEED", label_font(LABEL), pal.dim);
    y += 14.0;
    let v = data.line_speed_m_s;
    let dir = if v > 0.005 {
        "OUT"
    } else if v < -0.005 {
        "IN"
    } else {
        ""
    };
    common::value_unit(&painter, pos2(right, y), Align2::RIGHT_TOP, &format!("{:+.2}", v), &format!("m/s {dir}"), VALUE, pal.enhanced, pal);
    y += 22.0;

    // Centre-zero speed bar: heave-in left, pay-out right.
    let bar = Rect::from_min_size(pos2(left, y), vec2(right - left, 10.0));
    painter.rect_stroke(bar, 1.0, Stroke::new(1.0, pal.frame), egui::StrokeKind::Inside);
    let max = data.line_speed_max_m_s.max(0.1);
    let c = bar.center().x;
    let x = c + (bar.width() * 0.5 - 2.0) * (v / max).clamp(-1.0, 1.0) as f32;
    let fill = Rect::from_x_y_ranges(c.min(x)..=c.max(x), bar.shrink(2.0).y_range());
    painter.rect_filled(fill, 0.0, pal.enhanced);
    painter.vline(c, bar.expand(3.0).y_range(), Stroke::new(1.0, pal.regular));
    let y = bar.bottom() + 7.0;
    painter.text(pos2(bar.left(), y), Align2::LEFT_CENTER, "IN", label_font(LABEL - 1.0), pal.dim);
    painter.text(pos2(bar.right(), y), Align2::RIGHT_CENTER, "OUT", label_font(LABEL - 1.0), pal.dim);

    common::describe(
        &response,
        format!(
            "winch line out {:.0} m, mode {}, brake {}, line speed {:+.2} m/s",
            data.line_out_m,
            data.mode,
            if data.brake_failed {
                "failed"
            } else if data.brake_on {
                "on"
            } else {
                "off"
            },
            v
        ),
    );
    response
}

/// The panel after a towline break: "LINE PARTED" and dashes for the live readings.
fn parted_ui(painter: &egui::Painter, body: Rect, pal: &Palette) {
    let left = body.left() + 4.0;
    let right = body.right() - 4.0;
    let mut y = body.top() + 4.0;
    painter.text(pos2(left, y), Align2::LEFT_TOP, "LINE OUT", label_font(LABEL), pal.dim);
    y += 14.0;
    painter.text(pos2(right, y), Align2::RIGHT_TOP, "—", label_font(BIG), pal.dim);
    y += 34.0;
    painter.text(pos2(left, y), Align2::LEFT_TOP, "MODE", label_font(LABEL), pal.dim);
    y += 16.0;
    let at = pos2(body.center().x, y);
    common::chip(painter, at, Align2::CENTER_TOP, "LINE PARTED", VALUE - 1.0, pal.alarm, pal.on_level(AlertLevel::Alarm));
    y += 30.0;
    painter.text(pos2(left, y), Align2::LEFT_TOP, "LINE SPEED", label_font(LABEL), pal.dim);
    y += 14.0;
    painter.text(pos2(right, y), Align2::RIGHT_TOP, "—", label_font(VALUE), pal.dim);
}
