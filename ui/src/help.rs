//! Help overlay (F1): every key and pad control, generated from the key table and the mapping.

use egui::{Align2, RichText, Ui};

use crate::input::PadMode;
use crate::input::bindings::{BindingRow, key_rows, pad_rows};
use crate::palette::Palette;
use crate::state::UiState;

fn table(ui: &mut Ui, id: &str, rows: &[BindingRow], pal: &Palette) {
    egui::Grid::new(id).num_columns(2).spacing([14.0, 3.0]).striped(false).show(ui, |ui| {
        for r in rows {
            ui.label(RichText::new(&r.control).monospace().color(pal.enhanced));
            ui.label(RichText::new(&r.action).color(pal.regular));
            ui.end_row();
        }
    });
}

/// Shows the help window over the console while `state.show_help` is set (its close button
/// clears it). `pad_mode` is the pad's current mode.
pub fn help_ui(ui: &mut Ui, state: &mut UiState, pad_mode: PadMode) {
    let pal = state.pal();
    let mapping = state.mapping;
    let mut open = state.show_help;
    egui::Window::new("CONTROLS")
        .id(egui::Id::unique("tugsim_help"))
        .open(&mut open)
        .collapsible(false)
        .resizable(false)
        .anchor(Align2::CENTER_CENTER, egui::Vec2::ZERO)
        .show(ui.ctx(), |ui| {
            ui.columns(2, |cols| {
                cols[0].label(RichText::new("KEYBOARD").small().color(pal.dim));
                table(&mut cols[0], "help_keys", &key_rows(&mapping), &pal);
                cols[1].label(RichText::new(format!("GAMEPAD — {} MODE", pad_mode.label())).small().color(pal.dim));
                table(&mut cols[1], "help_pad", &pad_rows(&mapping, pad_mode), &pal);
                cols[1].add_space(6.0);
                let other = pad_mode.toggled();
                cols[1].label(RichText::new(format!("IN {} MODE", other.label())).small().color(pal.dim));
                table(&mut cols[1], "help_pad_other", &pad_rows(&mapping, other)[..2], &pal);
                cols[1].add_space(6.0);
                cols[1].label(
                    RichText::new(format!(
                        "Dead-zone {:.0} %, expo {:.2}. A disconnected pad leaves the levers where they were; the keyboard works at once.",
                        mapping.pad.dead_zone * 100.0,
                        mapping.pad.expo
                    ))
                    .small()
                    .color(pal.dim),
                );
            });
        });
    state.show_help = open;
}
