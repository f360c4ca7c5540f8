//! Live plot of towline tension and of the steering and braking forces on the ship over the last
//! minutes (egui_plot), in tonnes against seconds before now, with the SWL as a reference line.

use egui::{Stroke, Ui, vec2};
use egui_plot::{HLine, Line, LineStyle, Plot, PlotPoints};

use super::common;
use crate::palette::{Palette, mix};
use crate::view::{TREND_WINDOW_S, Trends};

fn braking_color(pal: &Palette) -> egui::Color32 {
    mix(pal.regular, pal.dim, 0.5)
}

/// Paints the force plot; `swl_t` draws the SWL line when positive.
pub fn plots_ui(ui: &mut Ui, data: &Trends, swl_t: f64, pal: &Palette) -> egui::Response {
    let avail = ui.available_size();
    let size = vec2(avail.x.clamp(180.0, 290.0), avail.y.clamp(100.0, 200.0));
    let now = data.tension_t.last().map_or(0.0, |p| p[0]);
    let rel =
        |v: &[[f64; 2]]| -> PlotPoints<'static> { v.iter().filter(|p| p[0] >= now - TREND_WINDOW_S).map(|p| [p[0] - now, p[1]]).collect() };
    let y_max =
        data.tension_t.iter().chain(&data.steering_t).chain(&data.braking_t).map(|p| p[1].abs()).fold(swl_t * 1.1, f64::max).max(10.0);
    let inner = ui.allocate_ui(size, |ui| {
        let painter = ui.painter().clone();
        let rect = ui.max_rect();
        // Title with the series names in their line colours (no legend over the data).
        let mut x = rect.left() + 2.0;
        for (text, color) in
            [("TENSION", pal.enhanced), ("STEERING", pal.regular), ("BRAKING - -", braking_color(pal)), ("t, 3 min", pal.dim)]
        {
            let r = painter.text(egui::pos2(x, rect.top() + 1.0), egui::Align2::LEFT_TOP, text, common::label_font(common::TITLE), color);
            x = r.right() + 8.0;
        }
        let body = egui::Rect::from_min_max(egui::pos2(rect.left(), rect.top() + 17.0), rect.max);
        ui.add_space(body.top() - rect.top());
        let mut style = (**ui.style()).clone();
        style.visuals.extreme_bg_color = pal.surface;
        style.override_text_style = Some(egui::TextStyle::Small);
        ui.set_style(style);
        Plot::new("tugsim_force_plot")
            .width(size.x)
            .height(body.height())
            .allow_zoom(false)
            .allow_drag(false)
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .allow_double_click_reset(false)
            .show_x(false)
            .show_y(false)
            .default_x_bounds(-TREND_WINDOW_S, 0.0)
            .default_y_bounds(0.0, y_max * 1.05)
            .y_axis_min_width(26.0)
            .grid_color(mix(pal.surface, pal.dim, 0.35))
            .x_axis_formatter(|m, _| format!("{:.0}s", m.value))
            .y_axis_formatter(|m, _| format!("{:.0}", m.value))
            .show(ui, |p| {
                if swl_t > 0.0 {
                    p.hline(HLine::new("SWL", swl_t).stroke(Stroke::new(1.0, pal.caution)).style(LineStyle::dashed_loose()));
                }
                p.line(Line::new("tension", rel(&data.tension_t)).stroke(Stroke::new(2.0, pal.enhanced)));
                p.line(Line::new("steering", rel(&data.steering_t)).stroke(Stroke::new(1.5, pal.regular)));
                p.line(
                    Line::new("braking", rel(&data.braking_t))
                        .stroke(Stroke::new(1.5, braking_color(pal)))
                        .style(LineStyle::dashed_dense()),
                );
            })
            .response
    });
    let response = inner.inner;
    common::describe(&response, "force plot: tension, steering and braking over the last 3 minutes".to_string());
    response
}
