//! The pure input mapping with synthetic pad and keyboard states.

use tugsim_sim::command::{Command, WinchAction};
use tugsim_ui::input::pad::shape;
use tugsim_ui::input::{
    ButtonSet, ControlEvent, KeyControl, KeyState, LeverState, Mapping, PadButton, PadMode, PadState, UiAction, map_keys, map_pad,
};
use tugsim_ui::view::AlertLevel;
use tugsim_ui::{ConsoleView, derive_alerts};

const DT: f32 = 1.0 / 60.0;

fn levers(m: &Mapping) -> LeverState {
    LeverState::new("tug", "towline", m)
}

fn pad() -> PadState {
    PadState { connected: true, ..PadState::default() }
}

fn with_left(x: f32, y: f32) -> PadState {
    PadState { left_stick: [x, y], ..pad() }
}

fn with_right(x: f32, y: f32) -> PadState {
    PadState { right_stick: [x, y], ..pad() }
}

fn sim(events: &[ControlEvent]) -> Vec<Command> {
    events.iter().filter_map(|e| if let ControlEvent::Sim(c) = e { Some(c.clone()) } else { None }).collect()
}

fn ui(events: &[ControlEvent]) -> Vec<UiAction> {
    events.iter().filter_map(|e| if let ControlEvent::Ui(a) = e { Some(*a) } else { None }).collect()
}

fn azimuth_cmds(events: &[ControlEvent], unit: usize) -> Vec<f64> {
    sim(events)
        .into_iter()
        .filter_map(|c| if let Command::SetAzimuth { unit: u, deg, .. } = c { (u == unit).then_some(deg) } else { None })
        .collect()
}

fn throttle_cmds(events: &[ControlEvent], unit: usize) -> Vec<f64> {
    sim(events)
        .into_iter()
        .filter_map(|c| if let Command::SetThrottle { unit: u, frac, .. } = c { (u == unit).then_some(frac) } else { None })
        .collect()
}

fn winch_cmds(events: &[ControlEvent]) -> Vec<WinchAction> {
    sim(events).into_iter().filter_map(|c| if let Command::Winch { action, .. } = c { Some(action) } else { None }).collect()
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// Runs one pad frame from a resting pad to `state`.
fn one_frame(state: PadState, m: &Mapping, l: &mut LeverState) -> Vec<ControlEvent> {
    let rest = pad();
    map_pad(&rest, &PadState::default(), m, l, DT); // connect at rest
    map_pad(&state, &rest, m, l, DT)
}

#[test]
fn thrust_vector_directions_give_the_azimuth() {
    let m = Mapping::default();
    for ((x, y), want) in [
        ((0.0, 1.0), 0.0),
        ((1.0, 0.0), 90.0),
        ((0.0, -1.0), 180.0),
        ((-1.0, 0.0), -90.0),
        ((std::f32::consts::FRAC_1_SQRT_2, std::f32::consts::FRAC_1_SQRT_2), 45.0),
    ] {
        let mut l = levers(&m);
        let ev = one_frame(with_left(x, y), &m, &mut l);
        assert!(close(l.units[0].azimuth_deg, want, 1e-3), "left stick ({x}, {y}) → {} want {want}", l.units[0].azimuth_deg);
        assert!(close(l.units[0].throttle, 1.0, 1e-3), "full deflection is full throttle");
        assert_eq!(l.units[1], Default::default(), "the left stick drives the port unit only");
        if want != 0.0 {
            assert_eq!(azimuth_cmds(&ev, 0).len(), 1);
            assert!(close(azimuth_cmds(&ev, 0)[0], want, 1e-3));
        }
        assert_eq!(throttle_cmds(&ev, 0).len(), 1);
        assert!(close(throttle_cmds(&ev, 0)[0], 1.0, 1e-3));
        assert!(azimuth_cmds(&ev, 1).is_empty() && throttle_cmds(&ev, 1).is_empty());

        let mut l = levers(&m);
        let ev = one_frame(with_right(x, y), &m, &mut l);
        assert!(close(l.units[1].azimuth_deg, want, 1e-3), "right stick ({x}, {y})");
        assert_eq!(l.units[0], Default::default(), "the right stick drives the starboard unit only");
        assert_eq!(throttle_cmds(&ev, 1).len(), 1);
        for c in sim(&ev) {
            if let Command::SetAzimuth { vessel, .. } | Command::SetThrottle { vessel, .. } = c {
                assert_eq!(vessel, "tug");
            }
        }
    }
}

#[test]
fn deflection_sets_throttle_through_dead_zone_and_expo() {
    let m = Mapping::default();
    let dz = m.pad.dead_zone;
    for r in [0.2f32, 0.5, 0.8, 1.0] {
        let mut l = levers(&m);
        one_frame(with_left(0.0, r), &m, &mut l);
        let x = (r - dz) / (1.0 - dz);
        let want = f64::from((1.0 - m.pad.expo) * x + m.pad.expo * x * x * x);
        assert!(close(l.units[0].throttle, want, 1e-6), "deflection {r}: {} want {want}", l.units[0].throttle);
    }
    // Over-travel on a diagonal (square gate) is clamped to full.
    let mut l = levers(&m);
    one_frame(with_left(1.0, 1.0), &m, &mut l);
    assert!(close(l.units[0].throttle, 1.0, 1e-9));
    assert!(close(l.units[0].azimuth_deg, 45.0, 1e-9));
}

#[test]
fn inside_the_dead_zone_azimuth_holds_and_throttle_goes_to_zero() {
    let m = Mapping::default();
    let mut l = levers(&m);
    let rest = pad();
    map_pad(&rest, &PadState::default(), &m, &mut l, DT);
    let out = with_left(0.8, 0.0);
    map_pad(&out, &rest, &m, &mut l, DT);
    assert!(close(l.units[0].azimuth_deg, 90.0, 1e-6) && l.units[0].throttle > 0.5);

    let inside = with_left(0.0, -0.5 * m.pad.dead_zone); // would be 180° if it counted
    let ev = map_pad(&inside, &out, &m, &mut l, DT);
    assert!(close(l.units[0].azimuth_deg, 90.0, 1e-9), "azimuth held: {}", l.units[0].azimuth_deg);
    assert_eq!(l.units[0].throttle, 0.0);
    assert_eq!(throttle_cmds(&ev, 0), vec![0.0]);
    assert!(azimuth_cmds(&ev, 0).is_empty(), "no azimuth command from inside the dead-zone");

    // Resting inside the dead-zone writes nothing, so a keyboard throttle is not overridden.
    map_keys(&KeyState::holding(&[KeyControl::PortThrottleUp]), &m, &mut l, 1.0);
    let kb = l.units[0].throttle;
    assert!(kb > 0.2);
    let ev = map_pad(&inside, &inside, &m, &mut l, DT);
    assert_eq!(l.units[0].throttle, kb);
    assert!(sim(&ev).is_empty());
}

#[test]
fn each_axis_honours_invert_and_scale() {
    let mut m = Mapping::default();
    m.pad.axes.left_x.invert = true;
    let mut l = levers(&m);
    one_frame(with_left(1.0, 0.0), &m, &mut l);
    assert!(close(l.units[0].azimuth_deg, -90.0, 1e-6), "inverted left X");

    let mut m = Mapping::default();
    m.pad.axes.right_y.invert = true;
    let mut l = levers(&m);
    one_frame(with_right(0.0, 1.0), &m, &mut l);
    assert!(close(l.units[1].azimuth_deg, 180.0, 1e-6), "inverted right Y");

    let mut m = Mapping::default();
    m.pad.axes.left_y.scale = 2.0;
    m.pad.expo = 0.0;
    let mut l = levers(&m);
    one_frame(with_left(0.0, 0.4), &m, &mut l);
    let want = f64::from(shape(0.8, m.pad.dead_zone, 0.0));
    assert!(close(l.units[0].throttle, want, 1e-6), "scaled left Y: {} want {want}", l.units[0].throttle);

    let mut m = Mapping::default();
    m.pad.axes.right_x.scale = 0.5;
    let mut l = levers(&m);
    one_frame(with_right(1.0, 0.5), &m, &mut l);
    assert!(close(l.units[1].azimuth_deg, 45.0, 1e-4), "scaled right X: {}", l.units[1].azimuth_deg);

    let mut m = Mapping::default();
    m.pad.axes.right_trigger.scale = 0.5;
    let mut l = levers(&m);
    one_frame(PadState { right_trigger: 1.0, ..pad() }, &m, &mut l);
    let want = f64::from(shape(0.5, m.pad.triggers.dead_zone, 0.0) * m.pad.triggers.pay_out_max_m_s);
    assert!(close(l.winch_speed_m_s, want, 1e-6));
    let mut m = Mapping::default();
    m.pad.axes.left_trigger.invert = true; // a trigger reading 0 … −1 on some pads
    let mut l = levers(&m);
    one_frame(PadState { left_trigger: -1.0, ..pad() }, &m, &mut l);
    assert!(close(l.winch_speed_m_s, -f64::from(m.pad.triggers.heave_in_max_m_s), 1e-6));
}

#[test]
fn lever_mode_y_is_throttle_and_x_slews() {
    let mut m = Mapping::default();
    m.pad.mode = PadMode::Lever;
    let mut l = levers(&m);
    assert_eq!(l.pad_mode, PadMode::Lever);
    one_frame(with_left(0.0, 1.0), &m, &mut l);
    assert_eq!(l.units[0].throttle, 1.0);
    assert_eq!(l.units[0].azimuth_deg, 0.0, "Y alone does not turn the drive");

    let mut l = levers(&m);
    one_frame(with_left(0.0, 0.5), &m, &mut l);
    assert!(close(l.units[0].throttle, f64::from(shape(0.5, m.pad.dead_zone, m.pad.expo)), 1e-6));

    let mut l = levers(&m);
    one_frame(with_left(0.0, -0.9), &m, &mut l);
    assert_eq!(l.units[0].throttle, 0.0, "below centre is idle");

    // X slews at deflection × max rate, integrated over dt.
    let mut l = levers(&m);
    let rest = pad();
    map_pad(&rest, &PadState::default(), &m, &mut l, DT);
    let x = with_right(0.6, 0.0);
    let mut prev = rest;
    let dt = 0.1;
    let mut sent = Vec::new();
    for _ in 0..10 {
        sent.extend(map_pad(&x, &prev, &m, &mut l, dt));
        prev = x;
    }
    let rate = f64::from(shape(0.6, m.pad.dead_zone, m.pad.expo) * m.pad.max_slew_deg_s);
    assert!(close(l.units[1].azimuth_deg, rate * 1.0, 1e-4), "{} want {}", l.units[1].azimuth_deg, rate);
    assert_eq!(l.units[1].throttle, 0.0, "X alone leaves the throttle");
    let last = azimuth_cmds(&sent, 1);
    assert!(!last.is_empty() && close(*last.last().unwrap_or(&0.0), l.units[1].azimuth_deg, 0.5));

    // Full left slews the other way and wraps through 180°.
    let mut l = levers(&m);
    l.units[0].azimuth_deg = -175.0;
    map_pad(&rest, &PadState::default(), &m, &mut l, DT);
    map_pad(&with_left(-1.0, 0.0), &rest, &m, &mut l, 0.5);
    assert!(close(l.units[0].azimuth_deg, 170.0, 1e-6), "wrapped: {}", l.units[0].azimuth_deg);
}

#[test]
fn triggers_pay_out_and_heave_in() {
    let m = Mapping::default();
    let t = m.pad.triggers;
    let mut l = levers(&m);
    let rest = pad();
    map_pad(&rest, &PadState::default(), &m, &mut l, DT);

    let rt = PadState { right_trigger: 1.0, ..pad() };
    let ev = map_pad(&rt, &rest, &m, &mut l, DT);
    assert_eq!(winch_cmds(&ev), vec![WinchAction::PayOut { speed_m_s: f64::from(t.pay_out_max_m_s) }]);

    let half = PadState { right_trigger: 0.5, ..pad() };
    let ev = map_pad(&half, &rt, &m, &mut l, DT);
    let want = f64::from(shape(0.5, t.dead_zone, 0.0) * t.pay_out_max_m_s);
    match winch_cmds(&ev).as_slice() {
        [WinchAction::PayOut { speed_m_s }] => assert!(close(*speed_m_s, want, 1e-6), "{speed_m_s} want {want}"),
        other => panic!("expected one pay-out command, got {other:?}"),
    }

    let lt = PadState { left_trigger: 1.0, ..pad() };
    let ev = map_pad(&lt, &half, &m, &mut l, DT);
    assert_eq!(winch_cmds(&ev), vec![WinchAction::HeaveIn { speed_m_s: f64::from(t.heave_in_max_m_s) }]);

    // Released: the drum stops on the brake.
    let ev = map_pad(&rest, &lt, &m, &mut l, DT);
    assert_eq!(winch_cmds(&ev), vec![WinchAction::Hold]);

    // Brake off (South): render/recover at the mapping's set tension.
    let south = PadState { buttons: ButtonSet::EMPTY.with(PadButton::South), ..pad() };
    let ev = map_pad(&south, &rest, &m, &mut l, DT);
    assert!(!l.winch_brake);
    assert_eq!(
        winch_cmds(&ev),
        vec![WinchAction::Render {
            set_tension_t: f64::from(m.winch.render_set_tension_t),
            dead_band_t: f64::from(m.winch.render_dead_band_t)
        }]
    );
    for c in sim(&ev) {
        if let Command::Winch { line, .. } = c {
            assert_eq!(line, "towline");
        }
    }

    // Inside the trigger dead-zone nothing happens.
    let ev = map_pad(&PadState { right_trigger: 0.5 * t.dead_zone, ..pad() }, &south, &m, &mut l, DT);
    assert!(winch_cmds(&ev).is_empty());
}

#[test]
fn buttons_act_on_the_press_edge_only() {
    let m = Mapping::default();
    let mut l = levers(&m);
    let rest = pad();
    map_pad(&rest, &PadState::default(), &m, &mut l, DT);
    assert!(l.winch_brake);

    let south = PadState { buttons: ButtonSet::EMPTY.with(PadButton::South), ..pad() };
    map_pad(&south, &rest, &m, &mut l, DT);
    assert!(!l.winch_brake, "press toggles");
    for _ in 0..5 {
        map_pad(&south, &south, &m, &mut l, DT);
    }
    assert!(!l.winch_brake, "holding does not toggle again");
    map_pad(&rest, &south, &m, &mut l, DT);
    map_pad(&south, &rest, &m, &mut l, DT);
    assert!(l.winch_brake, "a second press toggles back");

    let start = PadState { buttons: ButtonSet::EMPTY.with(PadButton::Start), ..pad() };
    let ev = map_pad(&start, &rest, &m, &mut l, DT);
    assert_eq!(ui(&ev), vec![UiAction::TogglePause]);
    assert!(l.paused);
    assert!(ui(&map_pad(&start, &start, &m, &mut l, DT)).is_empty());

    let north = PadState { buttons: ButtonSet::EMPTY.with(PadButton::North), ..pad() };
    assert_eq!(ui(&map_pad(&north, &rest, &m, &mut l, DT)), vec![UiAction::CycleCamera]);
    assert_eq!(l.camera, 1);

    let select = PadState { buttons: ButtonSet::EMPTY.with(PadButton::Select), ..pad() };
    assert_eq!(ui(&map_pad(&select, &rest, &m, &mut l, DT)), vec![UiAction::SwitchPadMode(PadMode::Lever)]);
    assert_eq!(l.pad_mode, PadMode::Lever);

    let both = PadState { buttons: [PadButton::DPadUp, PadButton::West].into_iter().collect(), ..pad() };
    let acts = ui(&map_pad(&both, &rest, &m, &mut l, DT));
    assert!(acts.contains(&UiAction::TimeScaleUp) && acts.contains(&UiAction::ToggleHelp), "{acts:?}");

    // A pad that appears with a button held does not fire it.
    let mut l = levers(&m);
    let ev = map_pad(&start, &PadState::default(), &m, &mut l, DT);
    assert!(ui(&ev).is_empty() && !l.paused);

    // An unassigned button does nothing.
    let mut m2 = Mapping::default();
    m2.pad.buttons.pause = None;
    let mut l = levers(&m2);
    map_pad(&rest, &PadState::default(), &m2, &mut l, DT);
    assert!(map_pad(&start, &rest, &m2, &mut l, DT).is_empty());
}

#[test]
fn disconnect_holds_levers_raises_the_alert_and_keyboard_works_at_once() {
    let m = Mapping::default();
    let mut l = levers(&m);
    let rest = pad();
    map_pad(&rest, &PadState::default(), &m, &mut l, DT);
    let out = with_left(0.6, 0.6);
    map_pad(&out, &rest, &m, &mut l, DT);
    let held = l.units;
    assert!(held[0].throttle > 0.0);

    let gone = PadState::default();
    let ev = map_pad(&gone, &out, &m, &mut l, DT);
    assert!(ev.is_empty(), "nothing is sent on disconnect: {ev:?}");
    assert_eq!(l.units, held, "levers hold their set-points");
    for _ in 0..10 {
        assert!(map_pad(&gone, &gone, &m, &mut l, DT).is_empty());
    }
    assert_eq!(l.units, held);

    let mut view = ConsoleView::sample();
    view.pad = l.pad_status("");
    let alerts = derive_alerts(&view);
    let a = alerts.iter().find(|a| a.text == "PAD DISCONNECTED — LEVERS HELD").expect("pad alert");
    assert_eq!(a.level, AlertLevel::Warning);

    let ev = map_keys(&KeyState::holding(&[KeyControl::PortThrottleUp]), &m, &mut l, 0.2);
    let want = held[0].throttle + 0.2 * f64::from(m.keyboard.throttle_per_s);
    assert_eq!(throttle_cmds(&ev, 0).len(), 1);
    assert!(close(throttle_cmds(&ev, 0)[0], want, 1e-9));

    // Reconnected: the alert goes, the levers are still where the keyboard left them.
    map_pad(&rest, &gone, &m, &mut l, DT);
    view.pad = l.pad_status("pad");
    assert!(!derive_alerts(&view).iter().any(|a| a.text.starts_with("PAD")));
    assert!(close(l.units[0].throttle, want, 1e-9));
}

#[test]
fn no_pad_ever_seen_raises_no_alert() {
    let m = Mapping::default();
    let mut l = levers(&m);
    map_pad(&PadState::default(), &PadState::default(), &m, &mut l, DT);
    let mut view = ConsoleView::sample();
    view.pad = l.pad_status("");
    assert!(!derive_alerts(&view).iter().any(|a| a.text.starts_with("PAD")));
}

#[test]
fn keyboard_slews_and_throttles_at_the_configured_rates() {
    let m = Mapping::default();
    let kb = m.keyboard;
    let mut l = levers(&m);
    map_keys(&KeyState::holding(&[KeyControl::PortSlewRight]), &m, &mut l, 0.5);
    assert!(close(l.units[0].azimuth_deg, 0.5 * f64::from(kb.slew_deg_s), 1e-9));
    map_keys(&KeyState::holding(&[KeyControl::PortSlewLeft]), &m, &mut l, 1.0);
    assert!(close(l.units[0].azimuth_deg, -0.5 * f64::from(kb.slew_deg_s), 1e-9));

    map_keys(&KeyState::holding(&[KeyControl::StbdSlewLeft, KeyControl::StbdThrottleUp]), &m, &mut l, 2.0);
    assert!(close(l.units[1].azimuth_deg, -2.0 * f64::from(kb.slew_deg_s), 1e-9));
    assert!(close(l.units[1].throttle, 2.0 * f64::from(kb.throttle_per_s), 1e-9));
    map_keys(&KeyState::holding(&[KeyControl::StbdSlewRight, KeyControl::StbdThrottleDown]), &m, &mut l, 1.0);
    assert!(close(l.units[1].azimuth_deg, -f64::from(kb.slew_deg_s), 1e-9));
    assert!(close(l.units[1].throttle, f64::from(kb.throttle_per_s), 1e-9));

    // Throttle clamps to 0 … 1.
    map_keys(&KeyState::holding(&[KeyControl::PortThrottleUp]), &m, &mut l, 100.0);
    assert_eq!(l.units[0].throttle, 1.0);
    map_keys(&KeyState::holding(&[KeyControl::PortThrottleDown]), &m, &mut l, 100.0);
    assert_eq!(l.units[0].throttle, 0.0);

    // Many small frames add up to the same as one long one (and a command at least every step).
    let mut a = levers(&m);
    let mut events = Vec::new();
    for _ in 0..60 {
        events.extend(map_keys(&KeyState::holding(&[KeyControl::PortSlewRight]), &m, &mut a, DT));
    }
    assert!(close(a.units[0].azimuth_deg, f64::from(kb.slew_deg_s), 1e-4));
    let sent = azimuth_cmds(&events, 0);
    assert!(sent.len() >= 20 && sent.len() <= 61, "{} commands", sent.len());
    events = map_keys(&KeyState::none(), &m, &mut a, DT);
    let last = azimuth_cmds(&events, 0).last().copied().or(sent.last().copied()).unwrap_or_default();
    assert!(close(last, a.units[0].azimuth_deg, 1e-9), "the final value is sent once the key is released");

    // Winch keys while held, brake toggle on press.
    let mut l = levers(&m);
    let ev = map_keys(&KeyState::holding(&[KeyControl::WinchPayOut]), &m, &mut l, DT);
    assert_eq!(winch_cmds(&ev), vec![WinchAction::PayOut { speed_m_s: f64::from(kb.winch_speed_m_s) }]);
    let ev = map_keys(&KeyState::holding(&[KeyControl::WinchHeaveIn]), &m, &mut l, DT);
    assert_eq!(winch_cmds(&ev), vec![WinchAction::HeaveIn { speed_m_s: f64::from(kb.winch_speed_m_s) }]);
    let ev = map_keys(&KeyState::none(), &m, &mut l, DT);
    assert_eq!(winch_cmds(&ev), vec![WinchAction::Hold]);
    let ev = map_keys(&KeyState::holding(&[KeyControl::WinchBrake]), &m, &mut l, DT);
    assert!(!l.winch_brake);
    assert!(matches!(winch_cmds(&ev).as_slice(), [WinchAction::Render { .. }]));

    // UI keys.
    for (c, a) in [
        (KeyControl::CycleCamera, UiAction::CycleCamera),
        (KeyControl::Pause, UiAction::TogglePause),
        (KeyControl::Help, UiAction::ToggleHelp),
        (KeyControl::Instructor, UiAction::ToggleInstructor),
        (KeyControl::TimeScaleUp, UiAction::TimeScaleUp),
        (KeyControl::TimeScaleDown, UiAction::TimeScaleDown),
        (KeyControl::Palette, UiAction::CyclePalette),
        (KeyControl::MapOrientation, UiAction::ToggleMapOrientation),
        (KeyControl::Reset, UiAction::Reset),
    ] {
        assert_eq!(ui(&map_keys(&KeyState::holding(&[c]), &m, &mut l, DT)), vec![a], "{c:?}");
    }
    // Held (not pressed this frame) edge keys do nothing.
    let mut held_only = KeyState::none();
    held_only.held.insert(KeyControl::Pause);
    assert!(map_keys(&held_only, &m, &mut l, DT).is_empty());
}

#[test]
fn keyboard_state_reads_egui_input() {
    let ctx = egui::Context::default();
    let mut input = egui::RawInput::default();
    input.events.push(egui::Event::Key {
        key: egui::Key::W,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers: egui::Modifiers::NONE,
    });
    input.events.push(egui::Event::Key {
        key: egui::Key::F1,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers: egui::Modifiers::NONE,
    });
    let mut state = KeyState::none();
    let _ = ctx.run_ui(input, |ui| state = ui.input(KeyState::from_input));
    assert!(state.held.contains(&KeyControl::PortThrottleUp));
    assert!(state.pressed.contains(&KeyControl::Help));
    assert!(!state.held.contains(&KeyControl::PortThrottleDown));
}

#[test]
fn nothing_is_sent_when_nothing_changes() {
    let m = Mapping::default();
    let mut l = levers(&m);
    let rest = pad();
    map_pad(&rest, &PadState::default(), &m, &mut l, DT);
    let held = PadState { left_stick: [0.3, 0.8], right_stick: [-0.5, -0.5], right_trigger: 0.7, ..pad() };
    let first = map_pad(&held, &rest, &m, &mut l, DT);
    assert!(!first.is_empty());
    let mut prev = held;
    let mut later = Vec::new();
    for _ in 0..200 {
        later.extend(map_pad(&held, &prev, &m, &mut l, DT));
        later.extend(map_keys(&KeyState::none(), &m, &mut l, DT));
        prev = held;
    }
    assert!(later.is_empty(), "steady input sends nothing: {} events", later.len());

    // A tiny jitter under the step sends at most the settled value, not a stream.
    let mut count = 0;
    for i in 0..200 {
        let j = if i % 2 == 0 { 0.001 } else { -0.001 };
        let p = PadState { left_stick: [0.3 + j, 0.8], ..held };
        count += sim(&map_pad(&p, &prev, &m, &mut l, DT)).len();
        prev = p;
    }
    assert!(count <= 4, "{count} commands for sub-step jitter");
}

#[test]
fn levers_start_from_the_model_without_sending() {
    let m = Mapping::default();
    let view = ConsoleView::sample();
    let mut l = levers(&m);
    l.sync_from_view(&view);
    assert_eq!(l.units[0].azimuth_deg, view.units[0].azimuth_cmd_deg);
    assert!(close(l.units[1].throttle, view.units[1].throttle_cmd, 1e-12));
    assert_eq!(l.vessel, view.tug_name);
    assert!(map_keys(&KeyState::none(), &m, &mut l, DT).is_empty());
    assert!(map_pad(&PadState::default(), &PadState::default(), &m, &mut l, DT).is_empty());
}

#[test]
fn frame_clock_adds_up_to_the_time_held_whatever_the_frame_rate() {
    use tugsim_ui::input::{FrameClock, MAX_FRAME_DT_S};
    let m = Mapping::default();
    let hold = |fps: f64| {
        let mut clock = FrameClock::default();
        let mut l = LeverState::new("tug", "towline", &m);
        let keys = KeyState::holding(&[KeyControl::PortSlewRight, KeyControl::StbdSlewRight, KeyControl::PortThrottleUp]);
        assert_eq!(clock.tick(10.0), 0.0, "the first frame has no past");
        let frames = (2.0 * fps).round() as u32;
        for k in 1..=frames {
            let dt = clock.tick(10.0 + f64::from(k) / fps);
            map_keys(&keys, &m, &mut l, dt as f32);
        }
        l
    };
    let (slow, fast) = (hold(5.0), hold(60.0));
    for l in [&slow, &fast] {
        assert!((l.units[0].azimuth_deg - 60.0).abs() < 1e-4, "{}", l.units[0].azimuth_deg);
        assert_eq!(l.units[0].azimuth_deg, l.units[1].azimuth_deg);
        assert!((l.units[0].throttle - 0.5).abs() < 1e-4, "25 %/s for 2 s: {}", l.units[0].throttle);
    }
    let mut clock = FrameClock::default();
    clock.tick(0.0);
    assert_eq!(clock.tick(30.0), MAX_FRAME_DT_S, "a stalled window counts one bounded frame");
    assert_eq!(clock.tick(29.0), 0.0, "time going back counts nothing");
}

#[test]
fn frozen_levers_ignore_sticks_and_keys_but_keep_ui_actions() {
    let m = Mapping::default();
    let mut c = tugsim_ui::Controls::keyboard_only(m, "tug", "towline");
    c.levers.frozen = true;
    let before = c.levers.clone();
    let mut pad = PadState { connected: true, ..PadState::default() };
    pad.left_stick = [0.9, 0.0];
    let keys = KeyState::holding(&[KeyControl::PortSlewRight, KeyControl::WinchBrake, KeyControl::CycleCamera]);
    let events = c.map_frame(&pad, &keys, 0.5);
    assert!(sim(&events).is_empty(), "{events:?}");
    assert_eq!(ui(&events), vec![UiAction::CycleCamera]);
    assert_eq!(c.levers.units, before.units);
    assert_eq!(c.levers.winch_brake, before.winch_brake);
    assert!(c.levers.pad_connected, "the pad's connection is still tracked");
    c.levers.frozen = false;
    let events = c.map_frame(&pad, &KeyState::holding(&[KeyControl::PortSlewRight]), 0.5);
    assert!(!sim(&events).is_empty(), "unfrozen, the levers move again");
}
