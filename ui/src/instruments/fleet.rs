//! One compact panel per other tug of the run (the AI tugs): who drives it and the order it is
//! carrying out, its line's tension against SWL and MBL, its heel against the deck edge and
//! the escort heel limit, its speed, and each drive's azimuth and propeller speed. Values turn
//! to the alert colours at the same limits as the trainee's own instruments
//! ([`crate::alerts`]), so a glance over the AI tugs reads like a glance at the console.

use egui::{Align2, Color32, Ui, pos2, vec2};

use super::common::{self, LABEL, VALUE, label_font, value_font};
use crate::alerts::{TOWLINE_ALARM_PCT_MBL, TOWLINE_WARNING_PCT_MBL};
use crate::palette::Palette;
use crate::view::TugPanelView;

/// Size of one tug's panel [points].
pub const TUG_PANEL_SIZE: egui::Vec2 = vec2(236.0, 84.0);

/// The colour of a line tension: alarm, warning, caution (above SWL) or the value colour.
fn tension_colour(t: &TugPanelView, pal: &Palette) -> Color32 {
    let l = &t.towline;
    if l.broken || l.pct_mbl >= TOWLINE_ALARM_PCT_MBL {
        pal.alarm
    } else if l.pct_mbl >= TOWLINE_WARNING_PCT_MBL {
        pal.warning
    } else if l.tension_t > l.swl_t {
        pal.caution
    } else {
        pal.enhanced
    }
}

/// The colour of a heel: alarm beyond the heel limit, warning beyond the deck edge.
fn heel_colour(t: &TugPanelView, pal: &Palette) -> Color32 {
    let h = t.heel_deg.abs();
    if h > t.heel_limit_deg {
        pal.alarm
    } else if h > t.deck_edge_deg {
        pal.warning
    } else {
        pal.enhanced
    }
}

/// Paints one tug's panel.
pub fn tug_panel_ui(ui: &mut Ui, t: &TugPanelView, pal: &Palette) -> egui::Response {
    let size = TUG_PANEL_SIZE - vec2(10.0, 10.0);
    let (rect, response) = common::allocate(ui, size, size);
    let painter = ui.painter_at(rect);
    let (left, right) = (rect.left() + 2.0, rect.right() - 2.0);
    let who = if t.capsized {
        "CAPSIZED"
    } else if t.ai {
        "AI"
    } else {
        "NOBODY AT THE LEVERS"
    };
    let who_colour = if t.capsized { pal.alarm } else { pal.dim };
    painter.text(pos2(left, rect.top()), Align2::LEFT_TOP, t.name.to_uppercase(), label_font(LABEL + 0.5), pal.regular);
    painter.text(pos2(right, rect.top()), Align2::RIGHT_TOP, who, label_font(LABEL), who_colour);
    let order = t.order.as_deref().unwrap_or("no order");
    painter.text(pos2(left, rect.top() + 14.0), Align2::LEFT_TOP, order, label_font(LABEL), pal.enhanced);

    let y = rect.top() + 30.0;
    let line = &t.towline;
    let line_text = if line.mbl_t <= 0.0 {
        "no line".to_string()
    } else if line.broken {
        "PARTED".to_string()
    } else {
        format!("{:.0} t", line.tension_t)
    };
    painter.text(pos2(left, y + 2.0), Align2::LEFT_TOP, "LINE", label_font(LABEL), pal.dim);
    painter.text(pos2(left + 34.0, y), Align2::LEFT_TOP, &line_text, value_font(VALUE - 2.0), tension_colour(t, pal));
    if line.mbl_t > 0.0 && !line.broken {
        painter.text(pos2(left + 34.0, y + 15.0), Align2::LEFT_TOP, format!("SWL {:.0} t", line.swl_t), label_font(LABEL - 1.0), pal.dim);
    }
    let mid = rect.center().x - 4.0;
    painter.text(pos2(mid, y + 2.0), Align2::LEFT_TOP, "HEEL", label_font(LABEL), pal.dim);
    painter.text(pos2(mid + 34.0, y), Align2::LEFT_TOP, common::side_deg(t.heel_deg, 1), value_font(VALUE - 2.0), heel_colour(t, pal));
    painter.text(pos2(mid + 34.0, y + 15.0), Align2::LEFT_TOP, format!("{:.1} kn", t.speed_kn), label_font(LABEL - 1.0), pal.dim);
    let drives: Vec<String> =
        t.drives.iter().map(|(az, rpm, running)| if *running { format!("{az:.0}° {rpm:.0}") } else { "LOST".to_string() }).collect();
    painter.text(pos2(left, y + 30.0), Align2::LEFT_TOP, "DRIVES", label_font(LABEL - 1.0), pal.dim);
    painter.text(
        pos2(left + 44.0, y + 30.0),
        Align2::LEFT_TOP,
        format!("{} rpm", drives.join(" · ")),
        label_font(LABEL - 1.0),
        pal.regular,
    );

    common::describe(
        &response,
        format!(
            "{}: {who}, order {order}, line {line_text}, heel {}, {:.1} kn, drives {}",
            t.name,
            common::side_deg(t.heel_deg, 1),
            t.speed_kn,
            drives.join(", ")
        ),
    );
    response
}
