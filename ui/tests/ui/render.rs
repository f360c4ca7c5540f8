//! Rendering with egui_kittest on the software rasterizer: every instrument paints, the console
//! snapshot at 1280×720, the instructor panel's buttons, the help overlay and the pad diagram.

use egui::{Color32, UiBuilder, Vec2};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use tugsim_sim::command::{Command, Fault};
use tugsim_sim::tanker::ShaftFailureMode;
use tugsim_ui::input::bindings::{key_rows, pad_rows};
use tugsim_ui::instruments::{self, ClockView};
use tugsim_ui::{ConsoleOutput, ConsoleView, InstructorState, Mapping, Palette, PaletteKind, PendingView, UiState};

/// Pixels within `tol` (per channel) of `color`.
fn count_color(harness: &mut Harness<'_, impl Sized>, color: Color32, tol: i32) -> usize {
    let image = harness.render().expect("render");
    image
        .pixels()
        .filter(|p| {
            let [r, g, b, _] = p.0;
            (i32::from(r) - i32::from(color.r())).abs() <= tol
                && (i32::from(g) - i32::from(color.g())).abs() <= tol
                && (i32::from(b) - i32::from(color.b())).abs() <= tol
        })
        .count()
}

/// Renders one instrument on the night palette and checks it painted its enhanced colour and
/// published its accessibility label.
fn instrument(name: &str, size: Vec2, label_part: &str, paint: impl FnMut(&mut egui::Ui, &Palette)) {
    instrument_in(name, size, label_part, Palette::night().enhanced, paint);
}

fn instrument_in(name: &str, size: Vec2, label_part: &str, color: Color32, mut paint: impl FnMut(&mut egui::Ui, &Palette)) {
    let pal = Palette::night();
    let mut harness = Harness::builder().with_size(size).build_ui(move |ui| {
        ui.style_mut().visuals = pal.visuals();
        paint(ui, &pal);
    });
    harness.run();
    let n = count_color(&mut harness, color, 6);
    assert!(n > 30, "{name}: only {n} pixels in the expected colour");
    let found = harness.query_all_by(|node| node.label().is_some_and(|l| l.contains(label_part))).count();
    assert!(found >= 1, "{name}: no node labelled with {label_part:?}");
}

#[test]
fn every_instrument_renders() {
    let v = ConsoleView::sample();
    let size = Vec2::new(320.0, 240.0);
    instrument("azimuth", size, "PORT azimuth S 35°", |ui, pal| {
        instruments::azimuth_ui(ui, &v.units[0], pal);
    });
    instrument("engine", size, "STBD engine 1690 rpm", |ui, pal| {
        instruments::engine_ui(ui, &v.units[1], &v.trends.engine_rpm[1], pal);
    });
    instrument("winch", size, "winch line out 80 m", |ui, pal| {
        instruments::winch_ui(ui, &v.winch, pal);
    });
    // Above the SWL the gauge reads in the caution colour.
    instrument_in("tension", size, "towline tension 176 t, 43 % MBL, above SWL", Palette::night().caution, |ui, pal| {
        instruments::tension_ui(ui, &v.towline, &v.trends.tension_t, pal);
    });
    instrument("ship forces", size, "steering 92 t P, braking 150 t", |ui, pal| {
        instruments::ship_forces_ui(ui, &v.forces, pal);
    });
    instrument("attitude", size, "tug heel S 9.5°", |ui, pal| {
        instruments::attitude_ui(ui, &v.tug, pal);
    });
    instrument("ship", size, "ship speed 6.1 kn, heading 005°", |ui, pal| {
        instruments::ship_ui(ui, &v.ship, pal);
    });
    instrument_in("mini-map", size, "plan view, north up", Palette::night().water, |ui, pal| {
        instruments::minimap_ui(ui, &v.map, pal);
    });
    instrument("plots", size, "force plot", |ui, pal| {
        instruments::plots_ui(ui, &v.trends, v.towline.swl_t, pal);
    });
    let orders = vec![
        tugsim_ui::view::OrderView {
            tug: "tug".into(),
            text: "steer 60 t to port".into(),
            hint: Some("az 35°, 195 rpm, bow 32° to port".into()),
            ai: false,
        },
        tugsim_ui::view::OrderView { tug: "bow_tug".into(), text: "brake max on the starboard quarter".into(), hint: None, ai: true },
    ];
    let envelope = tugsim_ui::view::CapabilityView {
        grid_speed_kn: 10.0,
        dots: (0..20)
            .map(|k| tugsim_ui::view::EnvelopeDot {
                steering_t: -95.0 + 5.0 * f64::from(k),
                braking_t: 15.0 + 7.0 * f64::from(k),
                usable: true,
                unstable: false,
            })
            .chain([tugsim_ui::view::EnvelopeDot { steering_t: -111.0, braking_t: 27.0, usable: false, unstable: true }])
            .collect(),
        operating: (-40.0, 12.0),
        heel_margin_deg: 9.5,
        line_margin_t: 120.0,
    };
    instrument(
        "capability",
        size,
        "capability at 10 kn: usable steering up to 95 t, braking up to 148 t; operating point steering -40 t, braking 12 t; heel margin 9.5° · line margin 120 t",
        |ui, pal| {
            instruments::capability_ui(ui, &envelope, pal);
        },
    );
    instrument("order", size, "ORDER: steer 60 t to port, hint az 35°, 195 rpm, bow 32° to port; BOW_TUG (AI): brake max", |ui, pal| {
        instruments::order_ui(ui, &orders, "tug", pal);
    });
    instrument_in("alert banner", Vec2::new(900.0, 40.0), "TOWLINE 43 % MBL — ABOVE SWL", Palette::night().warning, |ui, pal| {
        instruments::alert_banner_ui(ui, &v.alerts, pal);
    });
    instrument("clock", Vec2::new(600.0, 40.0), "", |ui, pal| {
        let clock = ClockView { sim_time_s: 742.5, time_scale: 2.0, paused: true, running_slow: Some(0.8) };
        instruments::clock_ui(ui, &clock, pal);
    });
}

#[test]
fn broken_line_and_failures_render_in_alarm_colours() {
    let pal = Palette::night();
    let mut v = ConsoleView::sample();
    v.towline.broken = true;
    v.units[0].engine_running = false;
    v.winch.brake_failed = true;
    let mut harness = Harness::builder().with_size(Vec2::new(700.0, 240.0)).build_ui(move |ui| {
        ui.style_mut().visuals = pal.visuals();
        ui.horizontal(|ui| {
            instruments::tension_ui(ui, &v.towline, &v.trends.tension_t, &pal);
            instruments::azimuth_ui(ui, &v.units[0], &pal);
            instruments::winch_ui(ui, &v.winch, &pal);
        });
    });
    harness.run();
    assert!(count_color(&mut harness, pal.alarm, 4) > 300, "alarm chips are painted");
    assert!(harness.query_by_label("towline parted").is_some());
}

#[test]
fn winch_after_a_break_shows_the_line_parted_not_live_readings() {
    let pal = Palette::night();
    let mut v = ConsoleView::sample();
    v.towline.broken = true;
    v.winch.parted = true;
    v.winch.mode = "RENDER".to_string();
    v.winch.brake_on = false;
    v.winch.line_speed_m_s = 0.88;
    let winch = v.winch.clone();
    let mut harness = Harness::builder().with_size(Vec2::new(200.0, 240.0)).build_ui(move |ui| {
        ui.style_mut().visuals = pal.visuals();
        instruments::winch_ui(ui, &winch, &pal);
    });
    harness.run();
    assert!(harness.query_by_label("winch: line parted, no line on the drum end").is_some());
    assert!(harness.query_by_label_contains("line speed").is_none(), "no live line speed after the break");
    assert!(count_color(&mut harness, pal.alarm, 4) > 100, "LINE PARTED chip in the alarm colour");
    // The same panel with the line fast reads the live values.
    let mut live = v.winch.clone();
    live.parted = false;
    let mut harness = Harness::builder().with_size(Vec2::new(200.0, 240.0)).build_ui(move |ui| {
        ui.style_mut().visuals = pal.visuals();
        instruments::winch_ui(ui, &live, &pal);
    });
    harness.run();
    assert!(harness.query_by_label_contains("line speed +0.88 m/s").is_some());
}

/// The console filling a 1280×720 window.
fn console_harness<'a>(view: ConsoleView, state: UiState) -> Harness<'a, (UiState, Option<ConsoleOutput>)> {
    Harness::builder().with_size(Vec2::new(1280.0, 720.0)).build_ui_state(
        move |ui, (state, out): &mut (UiState, Option<ConsoleOutput>)| {
            let screen = ui.ctx().content_rect();
            let mut full = ui.new_child(UiBuilder::new().max_rect(screen));
            full.set_clip_rect(screen);
            let o = tugsim_ui::console_ui(&mut full, &view, state);
            tugsim_ui::scene_placeholder_ui(&full, o.scene_rect, &state.pal());
            *out = Some(o);
        },
        (state, None),
    )
}

#[test]
fn console_snapshot_night() {
    let mut harness = console_harness(ConsoleView::sample(), UiState::default());
    harness.run();
    let out = harness.state().1.clone().expect("output");
    let free = out.scene_rect;
    assert!(free.width() > 900.0 && free.height() > 420.0, "3D area {free:?}");
    assert!(free.left() >= 0.0 && free.top() >= 30.0 && free.right() <= 1280.0 - 290.0 && free.bottom() <= 720.0 - 220.0);
    assert!(out.commands.is_empty() && out.actions.is_empty());
    harness.snapshot("console_night");
}

#[test]
fn console_snapshot_with_instructor_station() {
    let state = UiState { show_instructor: true, ..UiState::default() };
    let mut harness = console_harness(ConsoleView::sample(), state);
    harness.run();
    let free = harness.state().1.as_ref().expect("output").scene_rect;
    assert!(free.left() >= 370.0, "the station takes the left of the 3D area: {free:?}");
    harness.snapshot("console_instructor");
}

#[test]
fn console_applies_every_palette() {
    for kind in PaletteKind::ALL {
        let state = UiState { palette: kind, ..UiState::default() };
        let mut harness = console_harness(ConsoleView::sample(), state);
        harness.run();
        let pal = Palette::of(kind);
        let n = count_color(&mut harness, pal.background, 1);
        assert!(n > 100_000, "{kind:?}: {n} background pixels");
    }
}

#[test]
fn console_buttons_toggle_overlays_and_return_actions() {
    let mut harness = console_harness(ConsoleView::sample(), UiState::default());
    harness.run();
    harness.get_by_label("HELP F1").click();
    harness.run();
    assert!(harness.state().0.show_help);
    harness.get_by_label("INSTRUCTOR F2").click();
    harness.run();
    assert!(harness.state().0.show_instructor);
    harness.get_by_label("PAUSE").click();
    harness.step();
    let actions = harness.state().1.as_ref().expect("output").actions.clone();
    assert_eq!(actions, vec![tugsim_ui::UiAction::TogglePause]);
}

#[test]
fn help_overlay_lists_every_key_and_pad_control() {
    let state = UiState { show_help: true, ..UiState::default() };
    let mut harness = console_harness(ConsoleView::sample(), state);
    harness.run();
    let m = Mapping::default();
    let mode = ConsoleView::sample().pad.mode;
    for row in key_rows(&m).into_iter().chain(pad_rows(&m, mode)) {
        assert!(harness.query_all_by_label(&row.control).count() >= 1, "help lacks the control {:?}", row.control);
        assert!(harness.query_all_by_label(&row.action).count() >= 1, "help lacks {:?}", row.action);
    }
}

type Sent = Vec<(Option<f64>, Command)>;

fn instructor_harness<'a>() -> Harness<'a, (InstructorState, Sent)> {
    instructor_harness_of(ConsoleView::sample(), 520.0)
}

/// The instructor station of `view`, 420 points wide and `height` high.
fn instructor_harness_of<'a>(view: ConsoleView, height: f32) -> Harness<'a, (InstructorState, Sent)> {
    Harness::builder().with_size(Vec2::new(420.0, height)).build_ui_state(
        move |ui, (state, sent): &mut (InstructorState, Sent)| {
            let pal = Palette::night();
            ui.style_mut().visuals = pal.visuals();
            sent.extend(tugsim_ui::instructor_ui(ui, &view, state, &pal).commands);
        },
        (InstructorState::default(), Vec::new()),
    )
}

#[test]
fn instructor_propulsion_failure_button_returns_the_fail_command() {
    let mut harness = instructor_harness();
    harness.run();
    harness.get_by_label("Tanker propulsion failure").click();
    harness.run();
    let sent = &harness.state().1;
    assert_eq!(
        sent,
        &vec![(None, Command::Fail { fault: Fault::TankerPropulsion { vessel: "tanker".to_string(), mode: ShaftFailureMode::Locked } })]
    );
}

#[test]
fn instructor_schedules_and_restores() {
    let mut harness = instructor_harness();
    harness.run();
    harness.get_by_label("Windmilling").click();
    harness.get_by_label("At sim time").click();
    harness.run();
    harness.state_mut().0.at_time_s = 900.0;
    harness.run();
    harness.get_by_label("Tanker propulsion failure").click();
    harness.run();
    harness.get_by_label("Restore tug starboard engine").click();
    harness.run();
    harness.get_by_label("Towline break").click();
    harness.run();
    let sent = harness.state().1.clone();
    assert_eq!(
        sent,
        vec![
            (
                Some(900.0),
                Command::Fail { fault: Fault::TankerPropulsion { vessel: "tanker".to_string(), mode: ShaftFailureMode::Windmilling } }
            ),
            (Some(900.0), Command::Restore { fault: Fault::TugEngine { vessel: "tug".to_string(), unit: 1 } }),
            (Some(900.0), Command::Fail { fault: Fault::TowlineBreak { line: "towline".to_string() } }),
        ]
    );
    for label in
        ["Tanker steering failure", "Tug port engine loss", "Tug starboard engine loss", "Winch brake failure", "Restore tanker propulsion"]
    {
        assert!(harness.query_by_label(label).is_some(), "{label}");
    }
    assert!(harness.query_by_label("FAULT tanker propulsion lost (Locked)").is_some(), "event log");
}

#[test]
fn instructor_log_filter_shows_faults_or_commands() {
    let mut harness = instructor_harness();
    harness.run();
    let fault = "FAULT tanker propulsion lost (Locked)";
    let command = "tug: port drive azimuth 48° (from 20°)";
    assert!(harness.query_by_label(fault).is_some() && harness.query_by_label(command).is_some());
    harness.get_by_label("Faults & alarms").click();
    harness.run();
    assert!(harness.query_by_label(fault).is_some());
    assert!(harness.query_by_label(command).is_none(), "commands hidden under faults & alarms");
    harness.get_by_label("Commands").click();
    harness.run();
    assert!(harness.query_by_label(fault).is_none());
    assert!(harness.query_by_label(command).is_some());
}

#[test]
fn instructor_lists_pending_faults_and_cancels_them() {
    let mut view = ConsoleView::sample();
    view.pending = vec![PendingView { id: 7, t_s: 900.0, text: "FAULT towline parted".to_string() }];
    let mut harness = Harness::builder().with_size(Vec2::new(420.0, 620.0)).build_ui_state(
        move |ui, cancels: &mut Vec<u64>| {
            let pal = Palette::night();
            ui.style_mut().visuals = pal.visuals();
            let mut state = InstructorState::default();
            cancels.extend(tugsim_ui::instructor_ui(ui, &view, &mut state, &pal).cancels);
        },
        Vec::new(),
    );
    harness.run();
    assert!(harness.query_by_label("PENDING").is_some());
    assert!(harness.query_by_label("FAULT towline parted").is_some());
    assert!(harness.query_by_label("00:15:00.0").is_some(), "the pending fault's sim time");
    harness.get_by_label("Cancel").click();
    harness.run();
    assert_eq!(harness.state(), &vec![7]);
}

#[test]
fn gamepad_mapping_diagram() {
    let pal = Palette::night();
    let mapping = Mapping::default();
    let mut harness = Harness::builder().with_size(Vec2::new(1000.0, 520.0)).build_ui(move |ui| {
        let screen = ui.ctx().content_rect();
        let mut full = ui.new_child(UiBuilder::new().max_rect(screen));
        full.set_clip_rect(screen);
        tugsim_ui::gamepad_diagram_ui(&mut full, &mapping, &pal);
    });
    harness.run();
    harness.snapshot("gamepad_mapping");
}

#[test]
fn the_ships_bridge_orders_helm_telegraph_and_autopilot() {
    let mut harness = instructor_harness();
    harness.run();
    harness.get_by_label("Half ahead").click();
    harness.run();
    harness.get_by_label("Autopilot on").click();
    harness.run();
    harness.get_by_label("Autopilot off").click();
    harness.run();
    harness.get_by_label("Order helm").click();
    harness.run();
    let sent = &harness.state().1;
    let ship = "tanker".to_string();
    assert_eq!(
        sent,
        &vec![
            (None, Command::SetEngineOrder { vessel: ship.clone(), order: 0.5 }),
            (None, Command::SetAutopilot { vessel: ship.clone(), heading_deg: Some(0.0) }),
            (None, Command::SetAutopilot { vessel: ship.clone(), heading_deg: None }),
            (None, Command::SetRudder { vessel: ship, deg: 0.0 }),
        ]
    );
}

/// The pilot's orders: to the trainee's tug the order only tells (`take_over = false`, the
/// console shows it with a hint); to an AI tug its controller takes over.
#[test]
fn pilot_orders_tell_the_trainee_and_put_an_ai_tug_to_work() {
    let mut view = ConsoleView::sample();
    view.tugs = vec!["tug".into(), "bow_tug".into()];
    let mut harness = instructor_harness_of(view, 760.0);
    harness.run();
    harness.get_by_label("PILOT'S ORDERS · ENVIRONMENT").click();
    harness.run();
    harness.get_by_label("Give order").click();
    harness.run();
    let order = |vessel: &str, mode: &str, force_t: Option<f64>, take_over: bool| Command::TugOrder {
        vessel: vessel.into(),
        mode: mode.into(),
        side: "port".into(),
        force_t,
        text: None,
        take_over,
    };
    assert_eq!(harness.state().1, vec![(None, order("tug", "steer", Some(40.0), false))]);
    {
        let state = &mut harness.state_mut().0;
        state.order_tug = 1;
        state.order_mode = tugsim_sim::escort::order::OrderMode::NAMES.iter().position(|m| *m == "brake").expect("brake");
        state.order_max = true;
    }
    harness.run();
    harness.get_by_label("Give order").click();
    harness.run();
    assert_eq!(harness.state().1.last(), Some(&(None, order("bow_tug", "brake", None, true))));
}

/// The instructor sets the wind, the current and the sea: `set_wind`, `set_current` and
/// `set_waves` commands.
#[test]
fn the_instructor_sets_wind_and_current() {
    let mut view = ConsoleView::sample();
    view.tugs = vec!["tug".into()];
    let mut harness = instructor_harness_of(view, 820.0);
    harness.run();
    harness.get_by_label("PILOT'S ORDERS · ENVIRONMENT").click();
    harness.run();
    harness.get_by_label("Set wind").click();
    harness.run();
    harness.get_by_label("Set current").click();
    harness.run();
    harness.get_by_label("Set waves").click();
    harness.run();
    assert_eq!(
        harness.state().1,
        vec![
            (None, Command::SetWind { speed_kn: 20.0, from_deg: 45.0 }),
            (None, Command::SetCurrent { speed_kn: 1.0, towards_deg: 90.0 }),
            (None, Command::SetWaves { hs_m: 2.0, tp_s: 8.0, from_deg: 0.0, spectrum: "jonswap".into(), gamma: None, seed: 1 }),
        ]
    );
}

/// The instructor hands the trainee another tug (`set_trainee_tug`); the button is off for the
/// tug the trainee already drives.
#[test]
fn the_instructor_hands_the_trainee_another_tug() {
    let mut view = ConsoleView::sample();
    view.tugs = vec!["tug".into(), "bow_tug".into()];
    let mut harness = instructor_harness_of(view, 820.0);
    harness.run();
    harness.get_by_label("PILOT'S ORDERS · ENVIRONMENT").click();
    harness.run();
    harness.get_by_label("Hand over").click();
    harness.run();
    assert!(harness.state().1.is_empty(), "the trainee already drives the tug picked");
    harness.state_mut().0.trainee_pick = 1;
    harness.run();
    harness.get_by_label("Hand over").click();
    harness.run();
    assert_eq!(harness.state().1, vec![(None, Command::SetTraineeTug { vessel: "bow_tug".into() })]);
}

fn ai_tug() -> tugsim_ui::view::TugPanelView {
    tugsim_ui::view::TugPanelView {
        name: "tug_stbd".into(),
        ai: true,
        order: Some("brake 80 t on the starboard quarter".into()),
        towline: tugsim_ui::view::TowlineView { tension_t: 82.0, swl_t: 165.0, mbl_t: 412.0, pct_mbl: 82.0 / 412.0 * 100.0, broken: false },
        heel_deg: 6.2,
        deck_edge_deg: 12.2,
        heel_limit_deg: 15.0,
        speed_kn: 9.8,
        drives: vec![(45.0, 198.0, true), (40.0, 196.0, true)],
        capsized: false,
        contact: false,
    }
}

/// An AI tug's panel: its name, who drives it, its order, line, heel and drives; a heel past
/// the limit turns to the alarm colour.
#[test]
fn an_ai_tugs_panel_reads_its_order_line_and_heel() {
    let t = ai_tug();
    instrument(
        "tug panel",
        Vec2::new(320.0, 120.0),
        "tug_stbd: AI, order brake 80 t on the starboard quarter, line 82 t, heel S 6.2°, 9.8 kn, drives 45° 198, 40° 196",
        |ui, pal| {
            instruments::tug_panel_ui(ui, &t, pal);
        },
    );
    let mut heeled = ai_tug();
    heeled.heel_deg = -16.0;
    instrument_in("heeled tug panel", Vec2::new(320.0, 120.0), "heel P 16.0°", Palette::night().alarm, |ui, pal| {
        instruments::tug_panel_ui(ui, &heeled, pal);
    });
}

/// The plan shows the other tugs and the ghost of the trainee's tug: each covers water the
/// plan without them shows.
#[test]
fn the_plan_draws_other_tugs_and_the_ghost() {
    let pal = Palette::night();
    let plain = ConsoleView::sample();
    let count = |map: tugsim_ui::view::MapView, colour: Color32| {
        let mut harness = Harness::builder().with_size(Vec2::new(320.0, 240.0)).build_ui(move |ui| {
            ui.style_mut().visuals = pal.visuals();
            instruments::minimap_ui(ui, &map, &pal);
        });
        harness.run();
        count_color(&mut harness, colour, 6)
    };
    let mut with_other = plain.map.clone();
    let (tug_p, tug_h) = plain.map.tug_pose;
    with_other.other_tugs.push(tugsim_ui::view::MapTug {
        pose: ([tug_p[0] + 20.0, tug_p[1] - 60.0], tug_h),
        length_m: 32.0,
        beam_m: 12.8,
        line: Some((plain.map.ship_pose.0, [tug_p[0] + 20.0, tug_p[1] - 60.0])),
    });
    // Whatever is drawn covers the water.
    let (a, b) = (count(with_other, pal.water), count(plain.map.clone(), pal.water));
    assert!(a + 40 < b, "the other tug and its line cover the water: {a} against {b} water pixels");
    let mut with_ghost = plain.map.clone();
    with_ghost.ghost = Some(([tug_p[0] - 30.0, tug_p[1] + 25.0], tug_h + 30.0));
    let (a, b) = (count(with_ghost, pal.water), count(plain.map, pal.water));
    assert!(a + 10 < b, "the ghost is drawn: {a} against {b} water pixels");
}

/// The wind and current card reads true and apparent wind and the current's set and drift; the
/// tension gauge says its peak over the trend's window.
#[test]
fn the_environment_card_and_the_tension_peak_read_out() {
    let e = tugsim_ui::view::EnvironmentView {
        true_wind: Some((30.0, 45.0)),
        wind_now_kn: 34.2,
        apparent_wind: Some((38.0, 25.0)),
        current: Some((1.5, 120.0)),
        tug_speed_through_water_kn: 9.8,
        waves: Some((2.0, 8.0, 0.0)),
    };
    assert!(instruments::has_environment(&e));
    assert!(!instruments::has_environment(&tugsim_ui::view::EnvironmentView::default()));
    instrument(
        "environment",
        Vec2::new(320.0, 120.0),
        "true wind 30 kn from 045°, now 34; apparent wind 38 kn from S 25° off the bow; current set 120° drift 1.5 kn, tug 9.8 kn through the water; sea Hs 2.0 m, Tp 8 s, from 000°",
        |ui, pal| {
            instruments::environment_ui(ui, &e, pal);
        },
    );
    let v = ConsoleView::sample();
    let peak = v.trends.tension_t.iter().map(|p| p[1]).fold(f64::NEG_INFINITY, f64::max);
    let label = format!("peak {peak:.0} t in 3 min");
    instrument_in("tension peak", Vec2::new(320.0, 240.0), &label, Palette::night().caution, |ui, pal| {
        instruments::tension_ui(ui, &v.towline, &v.trends.tension_t, pal);
    });
}
