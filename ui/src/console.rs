//! The console layout: a top bar (sim clock, alert banner, pad state, palette, help and
//! instructor buttons), a bottom strip (port drive and engine, towline tension, winch, starboard
//! engine and drive: port on the left, starboard on the right, as the hands are), a narrow right
//! column (ship, line force on the ship, tug attitude, line lead and hull clearance, mini-map,
//! force plot), the instructor
//! station on the left when shown, the other tugs' panels over the 3D view's top-right corner
//! and the escort envelope over its bottom-left, and the help overlay. The central area stays free for the 3D
//! view; [`console_ui`] returns its rect.

use egui::{Color32, Frame, Margin, Rect, RichText, Stroke, Ui, vec2};
use tugsim_sim::command::Command;

use crate::help::help_ui;
use crate::input::UiAction;
use crate::instructor::instructor_ui;
use crate::instruments::{self, ClockView};
use crate::palette::{Palette, PaletteKind};
use crate::state::UiState;
use crate::view::ConsoleView;

/// Height of the top bar [points].
pub const TOP_BAR_HEIGHT: f32 = 34.0;
/// Height of the bottom console strip [points].
pub const CONSOLE_HEIGHT: f32 = 232.0;
/// Width of the right column [points].
pub const RIGHT_COLUMN_WIDTH: f32 = 300.0;
/// Width of the instructor station [points].
pub const INSTRUCTOR_WIDTH: f32 = 380.0;

/// What the console produced in a frame.
#[derive(Clone, Debug, PartialEq)]
pub struct ConsoleOutput {
    /// The free central area, for the 3D view.
    pub scene_rect: Rect,
    /// Instructor commands with the sim time to apply them at (`None` = now).
    pub commands: Vec<(Option<f64>, Command)>,
    /// Pending instructor commands to cancel (ids of [`crate::view::PendingView`]).
    pub cancels: Vec<u64>,
    /// Actions for the trainer from the console's buttons (pause, time scale).
    pub actions: Vec<UiAction>,
}

/// A console panel: filled with the background, unless the window was cleared to it.
fn panel_frame(pal: &Palette, margin: Margin, cleared: bool) -> Frame {
    let frame = Frame::new().inner_margin(margin);
    if cleared { frame } else { frame.fill(pal.background) }
}

/// An instrument card: exactly `size`, a thin frame, the contents inside a 5-point margin.
fn card(ui: &mut Ui, pal: &Palette, size: egui::Vec2, add: impl FnOnce(&mut Ui)) {
    let (rect, _) = ui.allocate_exact_size(size, egui::Sense::hover());
    ui.painter().rect_stroke(rect, 4.0, Stroke::new(1.0, pal.frame), egui::StrokeKind::Inside);
    let inner = rect.shrink(5.0);
    let mut child = ui.new_child(egui::UiBuilder::new().max_rect(inner).layout(egui::Layout::top_down(egui::Align::Min)));
    child.set_clip_rect(inner.intersect(ui.clip_rect()));
    add(&mut child);
}

/// An instrument card over the 3D view: the card on a mostly opaque panel of the background
/// colour, so the scene behind does not show through its text.
fn overlay_card(ui: &mut Ui, pal: &Palette, size: egui::Vec2, add: impl FnOnce(&mut Ui)) {
    let rect = egui::Rect::from_min_size(ui.cursor().min, size);
    ui.painter().rect_filled(rect, 4.0, pal.background.gamma_multiply(0.88));
    card(ui, pal, size, add);
}

/// Lays out the console around the free central area and returns that area, the instructor's
/// commands and the trainer's actions. Applies the palette to the context.
pub fn console_ui(ui: &mut Ui, view: &ConsoleView, state: &mut UiState) -> ConsoleOutput {
    let pal = state.pal();
    pal.apply(ui.ctx());
    ui.style_mut().visuals = pal.visuals();
    let mut out = ConsoleOutput { scene_rect: Rect::NOTHING, commands: Vec::new(), cancels: Vec::new(), actions: Vec::new() };

    egui::Panel::top("tugsim_top_bar")
        .exact_size(TOP_BAR_HEIGHT)
        .resizable(false)
        .show_separator_line(true)
        .frame(panel_frame(&pal, Margin::symmetric(8, 4), state.background_cleared))
        .show(ui, |ui| {
            ui.horizontal_centered(|ui| {
                let clock = ClockView {
                    sim_time_s: view.sim_time_s,
                    time_scale: view.time_scale,
                    paused: view.paused,
                    running_slow: view.running_slow,
                };
                if let Some(a) = instruments::clock_ui(ui, &clock, &pal) {
                    out.actions.push(a);
                }
                ui.separator();
                if let Some(note) = &state.quality_note {
                    ui.label(RichText::new(note).small().color(pal.caution));
                }
                ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                    if ui.selectable_label(state.show_instructor, "INSTRUCTOR F2").clicked() {
                        state.apply(UiAction::ToggleInstructor);
                    }
                    if ui.selectable_label(state.show_help, "HELP F1").clicked() {
                        state.apply(UiAction::ToggleHelp);
                    }
                    palette_menu(ui, state);
                    scale_menu(ui, state);
                    let (text, color) = if view.pad.connected {
                        (format!("PAD {}", view.pad.mode.label()), pal.regular)
                    } else if view.pad.seen {
                        ("PAD LOST".to_string(), pal.warning)
                    } else {
                        ("KEYBOARD".to_string(), pal.dim)
                    };
                    ui.label(RichText::new(text).small().color(color));
                    ui.separator();
                    instruments::alert_banner_ui(ui, &view.alerts, &pal);
                });
            });
        });

    egui::Panel::right("tugsim_right_column")
        .exact_size(RIGHT_COLUMN_WIDTH)
        .resizable(false)
        .frame(panel_frame(&pal, Margin::symmetric(6, 6), state.background_cleared))
        .show(ui, |ui| {
            ui.spacing_mut().item_spacing = vec2(4.0, 4.0);
            let w = ui.available_width();
            card(ui, &pal, vec2(w, 140.0), |ui| {
                instruments::ship_ui(ui, &view.ship, &pal);
            });
            card(ui, &pal, vec2(w, 118.0), |ui| {
                instruments::ship_forces_ui(ui, &view.forces, &pal);
            });
            card(ui, &pal, vec2(w, 112.0), |ui| {
                instruments::attitude_ui(ui, &view.tug, &pal);
            });
            card(ui, &pal, vec2(w, 68.0), |ui| {
                instruments::lead_ui(ui, &view.lead, &pal);
            });
            if !view.orders.is_empty() {
                card(ui, &pal, vec2(w, instruments::order_height(view.orders.len())), |ui| {
                    instruments::order_ui(ui, &view.orders, &view.tug_name, &pal);
                });
            }
            let rest = ui.available_height();
            let map_h = ((rest - 4.0) * 0.56).max(110.0);
            card(ui, &pal, vec2(w, map_h), |ui| {
                if instruments::minimap_oriented_ui(ui, &view.map, state.map_north_up, &pal).clicked() {
                    state.apply(UiAction::ToggleMapOrientation);
                }
            });
            let rest = ui.available_height();
            card(ui, &pal, vec2(w, rest.max(100.0)), |ui| {
                instruments::plots_ui(ui, &view.trends, view.towline.swl_t, &pal);
            });
        });

    egui::Panel::bottom("tugsim_console_strip")
        .exact_size(CONSOLE_HEIGHT)
        .resizable(false)
        .frame(panel_frame(&pal, Margin::symmetric(6, 4), state.background_cleared))
        .show(ui, |ui| {
            ui.spacing_mut().item_spacing = vec2(4.0, 0.0);
            let total = ui.available_width() - 5.0 * 4.0 - 2.0 * (8.0 + 4.0) - 1.0;
            let h = ui.available_height();
            ui.horizontal(|ui| {
                let share = |s: f32| vec2((total * s / 100.0).floor(), h);
                let [port, stbd] = &view.units;
                let [rpm_p, rpm_s] = &view.trends.engine_rpm;
                card(ui, &pal, share(17.5), |ui| {
                    instruments::azimuth_ui(ui, port, &pal);
                });
                card(ui, &pal, share(12.5), |ui| {
                    instruments::engine_ui(ui, port, rpm_p, &pal);
                });
                ui.add_space(8.0);
                card(ui, &pal, share(25.0), |ui| {
                    instruments::tension_ui(ui, &view.towline, &view.trends.tension_t, &pal);
                });
                card(ui, &pal, share(15.0), |ui| {
                    instruments::winch_ui(ui, &view.winch, &pal);
                });
                ui.add_space(8.0);
                card(ui, &pal, share(12.5), |ui| {
                    instruments::engine_ui(ui, stbd, rpm_s, &pal);
                });
                card(ui, &pal, vec2(ui.available_width().max(80.0), h), |ui| {
                    instruments::azimuth_ui(ui, stbd, &pal);
                });
            });
        });

    if state.show_instructor {
        egui::Panel::left("tugsim_instructor")
            .exact_size(INSTRUCTOR_WIDTH)
            .resizable(false)
            .frame(panel_frame(&pal, Margin::symmetric(10, 8), state.background_cleared).fill(pal.surface))
            .show(ui, |ui| {
                let pal = state.pal();
                // Above the console strip the station is taller than its panel at 720 lines:
                // it scrolls, so the orders, the pending faults and the log stay in reach.
                egui::ScrollArea::vertical().id_salt("tugsim_instructor_scroll").auto_shrink([false, false]).show(ui, |ui| {
                    let station = instructor_ui(ui, view, &mut state.instructor, &pal);
                    out.commands = station.commands;
                    out.cancels = station.cancels;
                });
            });
    }

    out.scene_rect = ui.available_rect_before_wrap();
    if let Some(cap) = &view.capability {
        // The live escort envelope, over the 3D view's bottom-left corner.
        let size = instruments::CAPABILITY_SIZE + vec2(12.0, 12.0);
        let pos = out.scene_rect.left_bottom() + vec2(8.0, -(size.y + 8.0));
        egui::Area::new(egui::Id::unique("tugsim_capability")).fixed_pos(pos).order(egui::Order::Foreground).show(ui.ctx(), |ui| {
            overlay_card(ui, &pal, size, |ui| {
                instruments::capability_ui(ui, cap, &pal);
            });
        });
    }
    if instruments::has_environment(&view.environment) {
        // Wind and current, under the camera label at the 3D view's top-left corner.
        let pos = out.scene_rect.left_top() + vec2(8.0, 34.0);
        egui::Area::new(egui::Id::unique("tugsim_environment")).fixed_pos(pos).order(egui::Order::Foreground).show(ui.ctx(), |ui| {
            overlay_card(ui, &pal, instruments::ENVIRONMENT_SIZE, |ui| {
                instruments::environment_ui(ui, &view.environment, &pal);
            });
        });
    }
    if !view.other_tugs.is_empty() {
        // The AI tugs, one panel each, down the 3D view's top-right corner.
        let size = instruments::TUG_PANEL_SIZE;
        // Below the 3D view's arrow legend (one line at its top-right corner).
        let pos = out.scene_rect.right_top() + vec2(-(size.x + 8.0), 34.0);
        egui::Area::new(egui::Id::unique("tugsim_other_tugs")).fixed_pos(pos).order(egui::Order::Foreground).show(ui.ctx(), |ui| {
            ui.spacing_mut().item_spacing = vec2(0.0, 4.0);
            for t in &view.other_tugs {
                overlay_card(ui, &pal, size, |ui| {
                    instruments::tug_panel_ui(ui, t, &pal);
                });
            }
        });
    }
    if state.show_help {
        help_ui(ui, state, view.pad.mode);
    }
    out
}

/// The palette chooser (laid out right to left: the combo box, then its label).
fn palette_menu(ui: &mut Ui, state: &mut UiState) {
    let combo = egui::ComboBox::from_id_salt("tugsim_palette")
        .selected_text(state.palette.label())
        .width(78.0)
        .show_ui(ui, |ui| {
            for kind in PaletteKind::ALL {
                ui.selectable_value(&mut state.palette, kind, kind.label());
            }
        })
        .response;
    let label = ui.label(RichText::new("PALETTE").small());
    let _ = combo.labelled_by(label.id);
}

/// The scales the 3D menu offers (`None`: automatic).
pub const RENDER_SCALES: [Option<f64>; 5] = [None, Some(1.0), Some(0.85), Some(0.7), Some(0.5)];

/// Label of a render-scale choice.
pub fn render_scale_label(scale: Option<f64>) -> String {
    match scale {
        None => "AUTO".to_string(),
        Some(s) => format!("{:.0} %", s * 100.0),
    }
}

/// The 3D view's render-scale chooser (laid out right to left: the combo box, then its label).
fn scale_menu(ui: &mut Ui, state: &mut UiState) {
    let combo = egui::ComboBox::from_id_salt("tugsim_render_scale")
        .selected_text(render_scale_label(state.render_scale))
        .width(62.0)
        .show_ui(ui, |ui| {
            for choice in RENDER_SCALES {
                ui.selectable_value(&mut state.render_scale, choice, render_scale_label(choice));
            }
        })
        .response;
    let label = ui.label(RichText::new("3D").small());
    let _ = combo.labelled_by(label.id);
}

/// Paints a plain placeholder for the 3D view (water colour and a label), for tests and for the
/// trainer before its first frame.
pub fn scene_placeholder_ui(ui: &Ui, rect: Rect, pal: &Palette) {
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, pal.water);
    painter.text(rect.center(), egui::Align2::CENTER_CENTER, "3D VIEW", egui::FontId::proportional(14.0), Color32::from_gray(70));
}
