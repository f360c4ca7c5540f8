//! The pilot's order to the trainee's tug ("ORDER  steer 60 t to port") with the set-point the
//! escort controller would choose for it as a hint ("az 35°, 195 rpm, bow 32° to port"), and one
//! line per AI tug with the order it is carrying out.

use egui::{Align2, Ui, pos2, vec2};

use super::common::{self, LABEL, VALUE, label_font, value_font};
use crate::palette::Palette;
use crate::view::OrderView;

/// Height of the card for `n` orders [points].
pub fn order_height(n: usize) -> f32 {
    8.0 + 19.0 * n.max(1) as f32 + 15.0
}

/// Paints the orders: the trainee's tug (`trainee`) first, with its hint, then the AI tugs.
pub fn order_ui(ui: &mut Ui, orders: &[OrderView], trainee: &str, pal: &Palette) -> egui::Response {
    let mut rows: Vec<&OrderView> = orders.iter().filter(|o| o.tug == trainee).collect();
    rows.extend(orders.iter().filter(|o| o.tug != trainee));
    let h = order_height(rows.len()) - 4.0;
    let (rect, response) = common::allocate(ui, vec2(290.0, h), vec2(180.0, h));
    let painter = ui.painter_at(rect);
    let (left, right) = (rect.left() + 4.0, rect.right() - 4.0);
    let mut y = rect.top() + 2.0;
    let mut said = Vec::new();
    for o in &rows {
        let label = if o.tug == trainee { "ORDER".to_string() } else { format!("{} (AI)", o.tug.to_uppercase()) };
        painter.text(pos2(left, y + 2.0), Align2::LEFT_TOP, &label, label_font(LABEL), pal.dim);
        painter.text(pos2(right, y), Align2::RIGHT_TOP, &o.text, value_font(VALUE - 2.0), pal.enhanced);
        y += 19.0;
        if o.tug == trainee
            && let Some(h) = &o.hint
        {
            painter.text(pos2(right, y), Align2::RIGHT_TOP, format!("hint: {h}"), label_font(LABEL), pal.regular);
            y += 15.0;
        }
        said.push(format!(
            "{label}: {}{}",
            o.text,
            o.hint.as_ref().filter(|_| o.tug == trainee).map_or(String::new(), |h| format!(", hint {h}"))
        ));
    }
    common::describe(&response, said.join("; "));
    response
}
