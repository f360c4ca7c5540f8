//! Instructor station: trigger faults now or at a set sim time, restore them, and read the event
//! log. Faults: tanker propulsion failure (shaft locked or windmilling), tanker steering failure
//! (rudder jam), loss of the tug's port or starboard engine, winch brake failure, towline break.
//!
//! The station returns `(at sim time, command)` pairs (`None` = now) with `Command::Fail` /
//! `Command::Restore` addressed to the vessel and line names of the view; the trainer stamps and
//! sends them. Faults set for a later sim time are listed as PENDING with their time and a
//! Cancel button (the station returns the ids to cancel; a cancelled fault is never applied).
//! The event log can be filtered (faults and alarms, commands, all) and wraps long lines. Each
//! button's text is its accessibility label.

use egui::{Color32, RichText, Ui};
use tugsim_sim::command::{Command, Fault};
use tugsim_sim::tanker::ShaftFailureMode;

use crate::instruments::clock::format_sim_time;
use crate::palette::{Palette, mix};
use crate::state::{InstructorState, LogFilter};
use crate::view::{ConsoleView, LogKind, LogLine};

/// A fault row of the station.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FaultKind {
    /// Tanker propulsion failure.
    TankerPropulsion,
    /// Tanker steering failure.
    TankerSteering,
    /// Tug port engine loss.
    TugEngine1,
    /// Tug starboard engine loss.
    TugEngine2,
    /// Winch brake failure.
    WinchBrake,
    /// Towline break.
    TowlineBreak,
}

impl FaultKind {
    /// All rows, in station order.
    pub const ALL: [FaultKind; 6] = [
        FaultKind::TankerPropulsion,
        FaultKind::TankerSteering,
        FaultKind::TugEngine1,
        FaultKind::TugEngine2,
        FaultKind::WinchBrake,
        FaultKind::TowlineBreak,
    ];

    /// Text (and accessibility label) of the trigger button.
    pub fn fail_label(self) -> &'static str {
        match self {
            FaultKind::TankerPropulsion => "Tanker propulsion failure",
            FaultKind::TankerSteering => "Tanker steering failure",
            FaultKind::TugEngine1 => "Tug port engine loss",
            FaultKind::TugEngine2 => "Tug starboard engine loss",
            FaultKind::WinchBrake => "Winch brake failure",
            FaultKind::TowlineBreak => "Towline break",
        }
    }

    /// Text (and accessibility label) of the restore button.
    pub fn restore_label(self) -> &'static str {
        match self {
            FaultKind::TankerPropulsion => "Restore tanker propulsion",
            FaultKind::TankerSteering => "Restore tanker steering",
            FaultKind::TugEngine1 => "Restore tug port engine",
            FaultKind::TugEngine2 => "Restore tug starboard engine",
            FaultKind::WinchBrake => "Restore winch brake",
            FaultKind::TowlineBreak => "Restore towline",
        }
    }

    /// The model's fault for this row.
    pub fn fault(self, view: &ConsoleView, mode: ShaftFailureMode) -> Fault {
        match self {
            FaultKind::TankerPropulsion => Fault::TankerPropulsion { vessel: view.tanker_name.clone(), mode },
            FaultKind::TankerSteering => Fault::TankerSteering { vessel: view.tanker_name.clone() },
            FaultKind::TugEngine1 => Fault::TugEngine { vessel: view.tug_name.clone(), unit: 0 },
            FaultKind::TugEngine2 => Fault::TugEngine { vessel: view.tug_name.clone(), unit: 1 },
            FaultKind::WinchBrake => Fault::WinchBrake { line: view.line_name.clone() },
            FaultKind::TowlineBreak => Fault::TowlineBreak { line: view.line_name.clone() },
        }
    }
}

/// What the station asks for in a frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct InstructorOutput {
    /// Commands to send, each with the sim time to apply it at (`None` = now).
    pub commands: Vec<(Option<f64>, Command)>,
    /// Pending commands to cancel, by [`crate::view::PendingView::id`].
    pub cancels: Vec<u64>,
}

/// Paints the station; returns the commands to send and the pending ones to cancel.
pub fn instructor_ui(ui: &mut Ui, view: &ConsoleView, state: &mut InstructorState, pal: &Palette) -> InstructorOutput {
    let mut out = InstructorOutput::default();
    ui.horizontal(|ui| {
        ui.label(RichText::new("INSTRUCTOR STATION").strong().color(pal.regular));
        ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
            ui.label(RichText::new(format_sim_time(view.sim_time_s)).monospace().color(pal.enhanced));
            ui.label(RichText::new("SIM").small().color(pal.dim));
        });
    });
    ui.separator();

    ui.label(RichText::new("WHEN").small().color(pal.dim));
    ui.horizontal(|ui| {
        ui.radio_value(&mut state.at_time, false, "Now");
        ui.radio_value(&mut state.at_time, true, "At sim time");
        let label = ui.label(RichText::new("t =").color(pal.dim));
        ui.add_enabled(state.at_time, egui::DragValue::new(&mut state.at_time_s).range(0.0..=1.0e6).speed(1.0).suffix(" s"))
            .labelled_by(label.id);
    });
    if state.at_time {
        let dt = state.at_time_s - view.sim_time_s;
        let note = if dt > 0.0 {
            format!("at {} (in {:.0} s)", format_sim_time(state.at_time_s), dt)
        } else {
            "that time has passed: the fault applies at once".to_string()
        };
        ui.label(RichText::new(note).small().color(pal.dim));
    }
    ui.add_space(4.0);

    ui.label(RichText::new("TANKER SHAFT AFTER PROPULSION FAILURE").small().color(pal.dim));
    ui.horizontal(|ui| {
        ui.radio_value(&mut state.propulsion_mode, ShaftFailureMode::Locked, "Locked");
        ui.radio_value(&mut state.propulsion_mode, ShaftFailureMode::Windmilling, "Windmilling");
    });
    ui.add_space(4.0);

    ui.label(RichText::new("FAULTS").small().color(pal.dim));
    let when = if state.at_time { Some(state.at_time_s) } else { None };
    let fail_fill = mix(pal.surface, pal.warning, 0.35);
    let fail_text = if pal.dark { Color32::WHITE } else { Color32::BLACK };
    egui::Grid::new("instructor_faults").num_columns(2).spacing([8.0, 6.0]).show(ui, |ui| {
        for kind in FaultKind::ALL {
            let fail =
                egui::Button::new(RichText::new(kind.fail_label()).color(fail_text)).fill(fail_fill).min_size(egui::vec2(170.0, 24.0));
            if ui.add(fail).clicked() {
                out.commands.push((when, Command::Fail { fault: kind.fault(view, state.propulsion_mode) }));
            }
            if ui.add(egui::Button::new(kind.restore_label()).min_size(egui::vec2(150.0, 24.0))).clicked() {
                out.commands.push((when, Command::Restore { fault: kind.fault(view, state.propulsion_mode) }));
            }
            ui.end_row();
        }
    });
    ui.add_space(6.0);
    bridge_ui(ui, view, state, pal, when, &mut out.commands);
    ui.add_space(6.0);
    pilot_orders_ui(ui, view, state, pal, when, &mut out.commands);
    ui.add_space(6.0);
    pending_ui(ui, view, pal, &mut out.cancels);
    ui.separator();
    event_log_ui(ui, view, state, pal);
    out
}

/// Engine telegraph positions: label and fraction of the rated rpm.
pub const TELEGRAPH: [(&str, f64); 9] = [
    ("Full astern", -1.0),
    ("Half astern", -0.5),
    ("Slow astern", -0.25),
    ("Dead slow astern", -0.1),
    ("Stop", 0.0),
    ("Dead slow ahead", 0.1),
    ("Slow ahead", 0.25),
    ("Half ahead", 0.5),
    ("Full ahead", 1.0),
];

/// The ship's bridge, for the pilot's and the master's orders to the escorted ship: helm,
/// engine telegraph and the heading autopilot. Orders are commands like any other (journaled,
/// replayed), at the time chosen above.
fn bridge_ui(
    ui: &mut Ui,
    view: &ConsoleView,
    state: &mut InstructorState,
    pal: &Palette,
    when: Option<f64>,
    commands: &mut Vec<(Option<f64>, Command)>,
) {
    let vessel = view.tanker_name.clone();
    ui.label(RichText::new("SHIP'S BRIDGE").small().color(pal.dim));
    ui.horizontal(|ui| {
        let label = ui.label("Helm");
        ui.add(egui::Slider::new(&mut state.helm_deg, -35.0..=35.0).step_by(1.0).suffix("°")).labelled_by(label.id);
        if ui.button("Order helm").clicked() {
            commands.push((when, Command::SetRudder { vessel: vessel.clone(), deg: state.helm_deg }));
        }
    });
    ui.label(RichText::new("helm: − port, + starboard; a helm order switches the autopilot off (hand steering)").small().color(pal.dim));
    ui.horizontal_wrapped(|ui| {
        ui.label("Telegraph");
        for (name, order) in TELEGRAPH {
            if ui.small_button(name).clicked() {
                commands.push((when, Command::SetEngineOrder { vessel: vessel.clone(), order }));
            }
        }
    });
    ui.horizontal(|ui| {
        let label = ui.label("Autopilot heading");
        ui.add(egui::DragValue::new(&mut state.autopilot_heading_deg).range(0.0..=359.0).speed(1.0).suffix("°")).labelled_by(label.id);
        if ui.button("Autopilot on").clicked() {
            commands.push((when, Command::SetAutopilot { vessel: vessel.clone(), heading_deg: Some(state.autopilot_heading_deg) }));
        }
        if ui.button("Autopilot off").clicked() {
            commands.push((when, Command::SetAutopilot { vessel: vessel.clone(), heading_deg: None }));
        }
    });
}

/// The pilot's orders to the tugs (`tug_order`): tug, mode, side, force. An AI tug's escort
/// controller carries the order out; the trainee's tug (the one the console drives) is only told,
/// and its console shows the order with the controller's set-point as a hint.
fn pilot_orders_ui(
    ui: &mut Ui,
    view: &ConsoleView,
    state: &mut InstructorState,
    pal: &Palette,
    when: Option<f64>,
    commands: &mut Vec<(Option<f64>, Command)>,
) {
    use tugsim_sim::escort::order::OrderMode;
    state.order_tug = state.order_tug.min(view.tugs.len().saturating_sub(1));
    state.order_mode = state.order_mode.min(OrderMode::NAMES.len() - 1);
    // Folded by default, orders and environment under one header: the event log keeps its room.
    let header = RichText::new("PILOT'S ORDERS · ENVIRONMENT").small().color(pal.dim);
    egui::CollapsingHeader::new(header).id_salt("pilot_orders").default_open(false).show(ui, |ui| {
        if view.tugs.len() > 1 {
            trainee_row(ui, view, state, when, commands);
        }
        if !view.tugs.is_empty() {
            pilot_order_rows(ui, view, state, when, commands);
        }
        environment_rows(ui, state, when, commands);
    });
}

/// The environment: a steady wind (speed, where it comes from), a uniform current (speed,
/// where it sets to) and a sea (Hs, Tp, where it comes from; JONSWAP, long-crested), as
/// `set_wind`, `set_current` and `set_waves` commands at the time chosen above.
fn environment_rows(ui: &mut Ui, state: &mut InstructorState, when: Option<f64>, commands: &mut Vec<(Option<f64>, Command)>) {
    ui.horizontal(|ui| {
        let label = ui.label("Wind");
        ui.add(egui::DragValue::new(&mut state.wind_kn).range(0.0..=80.0).speed(1.0).suffix(" kn")).labelled_by(label.id);
        let label = ui.label("from");
        ui.add(egui::DragValue::new(&mut state.wind_from_deg).range(0.0..=359.0).speed(1.0).suffix("°")).labelled_by(label.id);
        if ui.button("Set wind").clicked() {
            commands.push((when, Command::SetWind { speed_kn: state.wind_kn, from_deg: state.wind_from_deg }));
        }
    });
    ui.horizontal(|ui| {
        let label = ui.label("Current");
        ui.add(egui::DragValue::new(&mut state.current_kn).range(0.0..=6.0).speed(0.1).suffix(" kn")).labelled_by(label.id);
        let label = ui.label("towards");
        ui.add(egui::DragValue::new(&mut state.current_towards_deg).range(0.0..=359.0).speed(1.0).suffix("°")).labelled_by(label.id);
        if ui.button("Set current").clicked() {
            commands.push((when, Command::SetCurrent { speed_kn: state.current_kn, towards_deg: state.current_towards_deg }));
        }
    });
    ui.horizontal(|ui| {
        let (hs, tp, from) = &mut state.waves;
        let label = ui.label("Sea Hs");
        ui.add(egui::DragValue::new(hs).range(0.0..=8.0).speed(0.1).suffix(" m")).labelled_by(label.id);
        let label = ui.label("Tp");
        ui.add(egui::DragValue::new(tp).range(3.0..=20.0).speed(0.5).suffix(" s")).labelled_by(label.id);
        let label = ui.label("from");
        ui.add(egui::DragValue::new(from).range(0.0..=359.0).speed(1.0).suffix("°")).labelled_by(label.id);
        if ui.button("Set waves").clicked() {
            let (hs_m, tp_s, from_deg) = state.waves;
            commands.push((when, Command::SetWaves { hs_m, tp_s, from_deg, spectrum: "jonswap".into(), gamma: None, seed: 1 }));
        }
    });
}

/// Which tug the trainee drives (`set_trainee_tug`): the others are AI tugs, carried by their
/// escort controllers.
fn trainee_row(
    ui: &mut Ui,
    view: &ConsoleView,
    state: &mut InstructorState,
    when: Option<f64>,
    commands: &mut Vec<(Option<f64>, Command)>,
) {
    state.trainee_pick = state.trainee_pick.min(view.tugs.len() - 1);
    ui.horizontal(|ui| {
        let label = ui.label("Trainee drives");
        egui::ComboBox::from_id_salt("trainee_tug")
            .selected_text(&view.tugs[state.trainee_pick])
            .show_ui(ui, |ui| {
                for (k, t) in view.tugs.iter().enumerate() {
                    ui.selectable_value(&mut state.trainee_pick, k, t);
                }
            })
            .response
            .labelled_by(label.id);
        let pick = &view.tugs[state.trainee_pick];
        if ui.add_enabled(pick != &view.tug_name, egui::Button::new("Hand over")).clicked() {
            commands.push((when, Command::SetTraineeTug { vessel: pick.clone() }));
        }
    });
}

/// The rows of the pilot's orders: tug and mode, then side, force and the button.
fn pilot_order_rows(
    ui: &mut Ui,
    view: &ConsoleView,
    state: &mut InstructorState,
    when: Option<f64>,
    commands: &mut Vec<(Option<f64>, Command)>,
) {
    use tugsim_sim::escort::order::OrderMode;
    ui.horizontal(|ui| {
        let label = ui.label("Tug");
        let shown = |t: &str| if t == view.tug_name { format!("{t} (trainee)") } else { format!("{t} (AI)") };
        egui::ComboBox::from_id_salt("order_tug")
            .selected_text(shown(&view.tugs[state.order_tug]))
            .show_ui(ui, |ui| {
                for (k, t) in view.tugs.iter().enumerate() {
                    ui.selectable_value(&mut state.order_tug, k, shown(t));
                }
            })
            .response
            .labelled_by(label.id);
        let label = ui.label("Mode");
        egui::ComboBox::from_id_salt("order_mode")
            .selected_text(OrderMode::NAMES[state.order_mode])
            .show_ui(ui, |ui| {
                for (k, m) in OrderMode::NAMES.iter().enumerate() {
                    ui.selectable_value(&mut state.order_mode, k, *m);
                }
            })
            .response
            .labelled_by(label.id);
    });
    ui.horizontal(|ui| {
        ui.radio_value(&mut state.order_starboard, false, "Port");
        ui.radio_value(&mut state.order_starboard, true, "Starboard");
        ui.checkbox(&mut state.order_max, "Max");
        let label = ui.label("Force");
        ui.add_enabled(!state.order_max, egui::DragValue::new(&mut state.order_force_t).range(0.0..=300.0).speed(1.0).suffix(" t"))
            .labelled_by(label.id);
        if ui.button("Give order").clicked() {
            let tug = view.tugs[state.order_tug].clone();
            let take_over = tug != view.tug_name;
            commands.push((
                when,
                Command::TugOrder {
                    vessel: tug,
                    mode: OrderMode::NAMES[state.order_mode].to_string(),
                    side: if state.order_starboard { "starboard" } else { "port" }.to_string(),
                    force_t: if state.order_max { None } else { Some(state.order_force_t) },
                    text: None,
                    take_over,
                },
            ));
        }
    });
}

/// The faults (and other commands) set for a later sim time, each with a Cancel button.
fn pending_ui(ui: &mut Ui, view: &ConsoleView, pal: &Palette, cancels: &mut Vec<u64>) {
    if view.pending.is_empty() {
        return;
    }
    ui.separator();
    ui.label(RichText::new("PENDING").small().color(pal.dim));
    for p in &view.pending {
        ui.horizontal(|ui| {
            if ui.button("Cancel").clicked() {
                cancels.push(p.id);
            }
            ui.label(RichText::new(format_sim_time(p.t_s)).monospace().color(pal.caution));
            ui.add(egui::Label::new(RichText::new(&p.text).color(pal.regular)).wrap());
        });
    }
}

/// The event log: a filter selector and the lines, wrapped at the station's width.
fn event_log_ui(ui: &mut Ui, view: &ConsoleView, state: &mut InstructorState, pal: &Palette) {
    ui.horizontal(|ui| {
        ui.label(RichText::new("EVENT LOG").small().color(pal.dim));
        ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
            for f in LogFilter::ALL.iter().rev() {
                ui.selectable_value(&mut state.log_filter, *f, f.label());
            }
        });
    });
    let filter = state.log_filter;
    // Its own scroll, at most the room left (bounded: the station itself may scroll).
    egui::ScrollArea::vertical()
        .max_height(ui.available_height().clamp(60.0, 240.0))
        .stick_to_bottom(true)
        .auto_shrink([false, false])
        .show(ui, |ui| {
            let mut shown = 0;
            for line in view.events.iter().filter(|l| filter.shows(l.kind)) {
                log_line_ui(ui, line, pal);
                shown += 1;
            }
            if shown == 0 {
                ui.label(RichText::new("no events yet").color(pal.dim));
            }
        });
}

/// One log line: the sim time (dim, monospace), then the text in its kind's colour, wrapped.
fn log_line_ui(ui: &mut Ui, line: &LogLine, pal: &Palette) {
    let colour = match line.kind {
        LogKind::Fault => pal.warning,
        LogKind::Command => pal.regular,
        LogKind::Info => pal.dim,
    };
    ui.horizontal_top(|ui| {
        ui.label(RichText::new(format_sim_time(line.t_s)).monospace().color(pal.dim));
        ui.add(egui::Label::new(RichText::new(&line.text).color(colour)).wrap());
    });
}
