//! The trainer: the physics thread (stamping, latest-wins snapshots, replay of a trainer run)
//! and the whole app driven headless by egui_kittest on the software rasterizer. Time is driven
//! by steps (manual pacing) or runs unpaced; nothing here asserts wall-clock timing. Timeouts
//! only guard against a hung thread.

// Test helpers outside `#[test]` functions may unwrap too.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::path::{Path, PathBuf};
use std::time::Duration;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use tugsim::trainer::quality::{Quality, RenderScale};
use tugsim::trainer::scene::CameraMode;
use tugsim::trainer::{AppOptions, MappingSource, Pacing, PhysicsConfig, PhysicsHandle, TrainerApp, When};
use tugsim_sim::command::Command;

use crate::support;

/// Guard against a hung physics thread (never a timing assertion).
const SYNC: Duration = Duration::from_secs(300);

/// A shipped scenario (`scenarios/NAME`, its file's duration `from_s`) shortened to
/// `duration_s`, with absolute asset paths, written as `file` in `dir`.
fn shortened(dir: &Path, name: &str, from_s: f64, duration_s: f64, file: &str) -> PathBuf {
    let text = std::fs::read_to_string(support::asset(&format!("scenarios/{name}"))).unwrap();
    let text = text
        .replace("../vessels/", "@VESSELS@/")
        .replace("../towlines/", "@VESSELS@/../towlines/")
        .replace(&format!("duration_s = {from_s:.1}"), &format!("duration_s = {duration_s:.1}"));
    support::write_scenario(dir, file, &text)
}

/// The escort stand-by scenario, shortened to `duration_s`, with absolute asset paths.
fn standby(dir: &Path, duration_s: f64) -> PathBuf {
    shortened(dir, "escort_standby_10kn.toml", 3600.0, duration_s, "standby_short.toml")
}

fn manual(scenario: &Path, out: &Path) -> PhysicsHandle {
    PhysicsHandle::spawn(PhysicsConfig { pacing: Pacing::Manual, ..PhysicsConfig::new(scenario, out) }).unwrap()
}

fn throttle(unit: usize, frac: f64) -> Command {
    Command::SetThrottle { vessel: "tug".into(), unit, frac }
}

/// `tugsim replay` of the run folder `out` into `replay` reproduces its outputs byte for byte.
fn assert_replays_identically(out: &Path, replay: &Path) {
    let o = support::run(&["replay", out.to_str().unwrap(), "--out", replay.to_str().unwrap()]);
    assert!(o.status.success(), "{}", support::text(&o));
    for file in ["timeseries.csv", "events.log", "summary.json"] {
        let a = std::fs::read(out.join(file)).unwrap();
        let b = std::fs::read(replay.join(file)).unwrap();
        assert!(a == b, "{file} differs between the run and its replay ({} vs {} bytes)", a.len(), b.len());
    }
}

fn journal(run_dir: &Path) -> Vec<(u64, Command)> {
    let v = support::json(&run_dir.join("run.json"));
    v["journal"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| (e["step"].as_u64().unwrap(), serde_json::from_value(e["command"].clone()).unwrap()))
        .collect()
}

#[test]
fn commands_apply_at_their_stamped_step() {
    let dir = support::scratch("trainer-stamp");
    let scenario = standby(&dir, 60.0);
    let out = dir.join("run");
    let mut p = manual(&scenario, &out);
    assert_eq!(p.latest().step, 0);
    p.send(When::AtStep(100), throttle(0, 0.8));
    p.send(When::AtTime(3.0), Command::SetAzimuth { vessel: "tug".into(), unit: 1, deg: 30.0 });
    p.advance(10);
    // "Now" is the step about to be integrated: 10.
    p.send(When::Now, throttle(1, 0.5));
    // A step in the past means now (step 20 after the next advance).
    p.advance(10);
    p.send(When::AtStep(5), Command::SetClutch { vessel: "tug".into(), unit: 1, engaged: true });
    p.advance(200);
    assert!(p.sync(SYNC));
    let s = p.latest().clone();
    assert_eq!(s.step, 220);
    assert_eq!(s.journal_len, 4, "{:?}", s.events);
    let tug = s.tug.as_ref().unwrap();
    assert_eq!(tug.units[0].throttle, 0.8);
    assert_eq!(tug.units[1].throttle, 0.5);
    assert!((tug.units[1].azimuth_cmd_rad.to_degrees() - 30.0).abs() < 1e-9);
    let report = p.shutdown().unwrap();
    assert_eq!(report.steps, 220);
    let j = journal(&out);
    let expected = vec![
        (10, throttle(1, 0.5)),
        (20, Command::SetClutch { vessel: "tug".into(), unit: 1, engaged: true }),
        (100, throttle(0, 0.8)),
        (150, Command::SetAzimuth { vessel: "tug".into(), unit: 1, deg: 30.0 }),
    ];
    assert_eq!(j, expected);
    // The run folder is complete even though the run was stopped early, and its replay stops
    // at the same step with the same outputs.
    let summary = support::json(&out.join("summary.json"));
    assert_eq!(summary["completed"], false);
    assert_eq!(summary["steps"], 220.0);
    assert_replays_identically(&out, &dir.join("replayed"));
}

#[test]
fn snapshots_are_latest_wins() {
    let dir = support::scratch("trainer-latest");
    let scenario = standby(&dir, 60.0);
    let mut p = manual(&scenario, &dir.join("run"));
    let first = p.latest().seq;
    // Ten publications while the reader looks away.
    for _ in 0..10 {
        p.advance(1);
    }
    assert!(p.sync(SYNC));
    assert!(p.updated());
    let s = p.latest();
    assert_eq!(s.step, 10, "the reader sees the newest state only");
    assert!(s.seq >= first + 10, "ten snapshots were published: seq {} -> {}", first, s.seq);
    let seq = s.seq;
    // Nothing new: reading again gives the same snapshot, and never waits.
    assert!(!p.updated());
    assert_eq!(p.latest().seq, seq);
    assert_eq!(p.current().step, 10);
}

#[test]
fn trainer_run_replays_bit_identically() {
    let dir = support::scratch("trainer-replay");
    let scenario = standby(&dir, 40.0);
    let out = dir.join("run");
    let mut p = PhysicsHandle::spawn(PhysicsConfig { pacing: Pacing::Manual, ..PhysicsConfig::new(&scenario, &out) }).unwrap();
    // Lever, winch and instructor commands at chosen steps, as the UI sends them.
    p.send(When::AtStep(150), throttle(0, 0.9));
    p.send(When::AtStep(150), throttle(1, 0.9));
    p.send(When::AtStep(400), Command::SetAzimuth { vessel: "tug".into(), unit: 0, deg: -35.0 });
    p.send(
        When::AtTime(12.0),
        Command::Winch { line: "towline".into(), action: tugsim_sim::command::WinchAction::PayOut { speed_m_s: 0.5 } },
    );
    p.send(When::AtTime(16.0), Command::Winch { line: "towline".into(), action: tugsim_sim::command::WinchAction::Hold });
    p.advance(900);
    p.send(
        When::Now,
        Command::Fail {
            fault: tugsim_sim::command::Fault::TankerPropulsion {
                vessel: "tanker".into(),
                mode: tugsim_sim::tanker::ShaftFailureMode::Locked,
            },
        },
    );
    // Then run the rest unpaced-fast: one big advance to the end of the scenario.
    p.advance(10_000);
    assert!(p.sync(SYNC));
    let s = p.latest().clone();
    assert!(s.finished, "the scenario ran to its end: step {} of {}", s.step, s.total_steps);
    assert_eq!(s.step, 2000);
    assert!(s.failure.is_none(), "{:?}", s.failure);
    p.shutdown().unwrap();
    assert_eq!(journal(&out).len(), 6);

    assert_replays_identically(&out, &dir.join("replayed"));
    let rows = std::fs::read_to_string(out.join("timeseries.csv")).unwrap().lines().count();
    assert_eq!(rows, 1 + 41, "header and one row per second from 0 to 40 s");
}

#[test]
fn unpaced_thread_runs_the_scenario_to_its_end_and_resets() {
    let dir = support::scratch("trainer-unpaced");
    let scenario = standby(&dir, 20.0);
    let out = dir.join("run");
    let mut p =
        PhysicsHandle::spawn(PhysicsConfig { pacing: Pacing::Unpaced, start_paused: true, ..PhysicsConfig::new(&scenario, &out) }).unwrap();
    assert!(p.latest().paused);
    p.send(When::AtStep(50), throttle(0, 1.0));
    p.set_paused(false);
    let mut finished = false;
    for _ in 0..10_000 {
        assert!(p.sync(SYNC));
        if p.latest().finished {
            finished = true;
            break;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    assert!(finished);
    assert!(out.join("summary.json").exists());
    assert_eq!(support::json(&out.join("summary.json"))["completed"], true);
    // The journal has the step the command took effect at, and the free-running run replays.
    let j = journal(&out);
    assert_eq!(j, vec![(50, throttle(0, 1.0))]);
    let replay = dir.join("replayed");
    let o = support::run(&["replay", out.to_str().unwrap(), "--out", replay.to_str().unwrap()]);
    assert!(o.status.success(), "{}", support::text(&o));
    assert!(std::fs::read(out.join("timeseries.csv")).unwrap() == std::fs::read(replay.join("timeseries.csv")).unwrap());
    // Reset (paused, so the new attempt stays at its start): a fresh attempt in its own folder,
    // with an empty journal.
    p.set_paused(true);
    p.reset();
    assert!(p.sync(SYNC));
    let s = p.latest().clone();
    assert_eq!(s.attempt, 1);
    assert_eq!(s.step, 0);
    assert!(s.paused && !s.finished);
    assert!(s.out_dir.ends_with("run-2"), "{}", s.out_dir.display());
    let report = p.shutdown().unwrap();
    assert_eq!(report.run_dirs, vec![out.clone(), dir.join("run-2")]);
    assert!(journal(&dir.join("run-2")).is_empty());
}

/// The whole app in a kittest harness at 1280 × 720, physics stepped by hand.
fn harness(scenario: &Path, out: &Path, mapping: MappingSource, gamepad: bool) -> Harness<'static, TrainerApp> {
    let options = AppOptions { pacing: Pacing::Manual, mapping, gamepad, ..AppOptions::new(scenario.to_path_buf(), out.to_path_buf()) };
    Harness::builder()
        .with_size(egui::vec2(1280.0, 720.0))
        .with_step_dt(1.0 / 20.0)
        .with_render_cursor(false)
        .wgpu()
        .build_eframe(move |cc| TrainerApp::new(cc, options).expect("trainer app"))
}

/// Advances the physics by `steps` and lets the app read the result.
fn advance(h: &mut Harness<'static, TrainerApp>, steps: u64) {
    let p = h.state().physics().unwrap();
    p.advance(steps);
    assert!(p.sync(SYNC));
    h.step();
}

/// The RGBA bytes of the pixels `xs` × `ys` of a `w`-wide image.
fn region(rgba: &[u8], w: u32, xs: std::ops::Range<u32>, ys: std::ops::Range<u32>) -> Vec<u8> {
    let mut v = Vec::new();
    for y in ys {
        for x in xs.clone() {
            let i = ((y * w + x) * 4) as usize;
            v.extend_from_slice(&rgba[i..i + 4]);
        }
    }
    v
}

fn distinct_colours(img: &[u8]) -> usize {
    let mut set = std::collections::HashSet::new();
    for px in img.chunks_exact(4) {
        set.insert([px[0], px[1], px[2]]);
    }
    set.len()
}

fn save_png(path: &Path, w: u32, h: u32, rgba: &[u8]) {
    let file = std::fs::File::create(path).unwrap();
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), w, h);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    enc.write_header().unwrap().write_image_data(rgba).unwrap();
}

#[test]
fn app_runs_headless_throttle_and_instructor_fault() {
    let dir = support::scratch("trainer-app");
    let scenario = support::asset("scenarios/escort_standby_10kn.toml");
    let out = dir.join("run");
    let mut h = harness(&scenario, &out, MappingSource::Builtin, false);
    // 200 frames, 5 steps each (20 s of sim).
    let frames0 = h.state().frames();
    for _ in 0..200 {
        h.state().physics().unwrap().advance(5);
        h.step();
    }
    assert!(h.state().physics().unwrap().sync(SYNC));
    h.step();
    assert_eq!(h.state().frames(), frames0 + 201);
    let s = h.state().snapshot().unwrap().clone();
    assert_eq!(s.step, 1000);
    assert!(s.failure.is_none());
    let rpm0 = s.tug.as_ref().unwrap().units[0].prop_rpm;
    let lever0 = h.state().controls().levers.units[0].throttle;

    // Port throttle up: W held, the same path a key press takes (KeyState → levers → command).
    h.key_down(egui::Key::W);
    for _ in 0..60 {
        h.step();
    }
    h.key_up(egui::Key::W);
    h.step();
    let lever1 = h.state().controls().levers.units[0].throttle;
    assert!(lever1 > lever0 + 0.2 || lever1 == 1.0, "lever {lever0} -> {lever1}");
    advance(&mut h, 750);
    let s = h.state().snapshot().unwrap().clone();
    let u = &s.tug.as_ref().unwrap().units[0];
    assert!((u.throttle - lever1).abs() < 1e-12, "model throttle {} vs lever {lever1}", u.throttle);
    assert!(u.prop_rpm > rpm0 + 20.0, "port propeller {rpm0:.1} -> {:.1} rpm", u.prop_rpm);
    assert!(s.journal_len >= 1);
    assert!(h.state().view().units[0].prop_rpm > rpm0 + 20.0);

    // Instructor station (F2), then the fault button by its accessibility label.
    h.key_press(egui::Key::F2);
    h.step();
    assert!(h.state().view().ship.propulsion_ok);
    let rpm_ship = s.tanker.as_ref().unwrap().prop_rpm;
    assert!(rpm_ship > 10.0, "tanker propeller running at {rpm_ship:.1} rpm");
    h.get_by_label("Tanker propulsion failure").click();
    h.step();
    h.step();
    // Spin-down of a locked shaft: 30 s (1500 steps); give it 40 s.
    advance(&mut h, 2000);
    let s = h.state().snapshot().unwrap().clone();
    let t = s.tanker.as_ref().unwrap();
    assert_eq!(t.prop_rpm, 0.0, "tanker propeller stopped");
    assert!(!matches!(t.shaft, tugsim_sim::tanker::ShaftState::Driven));
    assert!(!h.state().view().ship.propulsion_ok);
    assert!(h.state().view().alerts.iter().any(|a| a.text == "TANKER PROPULSION LOST"));
    assert!(s.events.iter().any(|l| l.text.contains("propulsion lost")), "{:?}", s.events);

    // The whole window: instruments, the 3D view and the instructor station.
    h.step();
    let img = h.render().expect("render");
    let (w, hgt) = (img.width(), img.height());
    assert_eq!((w, hgt), (1280, 720));
    let rgba = img.as_raw();
    let colours = distinct_colours(rgba);
    // The README's screenshots are refreshed with TUGSIM_UPDATE_SCREENSHOTS=1; otherwise they
    // go to the build folder, so that a test run leaves the tree as it was.
    let docs = if std::env::var_os("TUGSIM_UPDATE_SCREENSHOTS").is_some() {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("docs")
    } else {
        Path::new(env!("CARGO_TARGET_TMPDIR")).join("screenshots")
    };
    std::fs::create_dir_all(&docs).unwrap();
    save_png(&docs.join("trainer_instructor.png"), w, hgt, rgba);
    assert!(colours > 1000, "only {colours} distinct colours");
    // The 3D view's centre region is a picture, not a flat fill.
    assert!(distinct_colours(&region(rgba, w, 600..800, 200..300)) > 50, "3D view looks empty");

    // Without the instructor, in the default chase camera, then each camera by C.
    h.key_press(egui::Key::F2);
    h.step();
    h.step();
    let img = h.render().expect("render");
    save_png(&docs.join("trainer_window.png"), img.width(), img.height(), img.as_raw());
    let next_camera = |h: &mut Harness<'static, TrainerApp>, presses: usize, expected: CameraMode, png: &str| {
        for _ in 0..presses {
            h.key_press(egui::Key::C);
            h.step();
        }
        assert_eq!(h.state().camera(), expected);
        h.step();
        let img = h.render().expect("render");
        save_png(&docs.join(png), img.width(), img.height(), img.as_raw());
    };
    next_camera(&mut h, 1, CameraMode::Wheelhouse, "trainer_wheelhouse.png");
    next_camera(&mut h, 2, CameraMode::TopDown, "trainer_plan.png");
    // The day palette: chase, then the orbit camera from the tug's starboard quarter.
    h.state_mut().ui_state_mut().palette = tugsim_ui::PaletteKind::Day;
    next_camera(&mut h, 1, CameraMode::Chase, "trainer_day.png");
    next_camera(&mut h, 2, CameraMode::Orbit, "trainer_orbit.png");

    // Closing writes the summary.
    let report = h.state_mut().shutdown().cloned().unwrap();
    assert_eq!(report.run_dirs, vec![out.clone()]);
    assert_eq!(support::json(&out.join("summary.json"))["completed"], false);
}

#[test]
fn app_survives_missing_mapping_file_and_gamepad() {
    let dir = support::scratch("trainer-nomap");
    let scenario = support::asset("scenarios/escort_standby_10kn.toml");
    let missing = dir.join("no_such_mapping.toml");
    let mut h = harness(&scenario, &dir.join("run"), MappingSource::File(missing), true);
    for _ in 0..5 {
        advance(&mut h, 2);
    }
    let app = h.state();
    assert_eq!(app.controls().mapping, tugsim_ui::Mapping::default());
    let warned = app.view().events.iter().any(|l| l.text.contains("no_such_mapping.toml") && l.text.contains("default mapping"));
    assert!(warned, "{:?}", app.view().events);
    assert!(!app.view().pad.connected);
    // Pause from the keyboard reaches the physics thread.
    h.key_press(egui::Key::Space);
    h.step();
    assert!(h.state().physics().unwrap().sync(SYNC));
    h.step();
    assert!(h.state().snapshot().unwrap().paused);
}

/// Continuous lever work as the trainer does it: held keys mapped by `Controls` at an uneven
/// frame rate, each frame's commands sent now, the physics stepped between frames.
#[test]
fn continuous_lever_work_replays_byte_for_byte() {
    use tugsim_ui::input::{KeyControl as K, KeyState};
    let dir = support::scratch("trainer-levers");
    let scenario = standby(&dir, 30.0);
    let out = dir.join("run");
    let mut p = manual(&scenario, &out);
    let mut controls = tugsim_ui::Controls::keyboard_only(tugsim_ui::Mapping::default(), "tug", "towline");
    let mut sent = Vec::new();
    let patterns: [&[K]; 5] = [
        &[K::PortSlewRight, K::StbdSlewRight],
        &[K::PortThrottleUp, K::StbdSlewLeft],
        &[],
        &[K::PortSlewLeft, K::StbdThrottleUp],
        &[K::WinchPayOut],
    ];
    let mut steps = 0u64;
    for frame in 0..600u32 {
        let keys = KeyState::holding(patterns[(frame / 45) as usize % patterns.len()]);
        // 13 to 23 ms frames: the set-points take many-digit values.
        let dt = 0.013 + 0.001 * f64::from(frame % 11);
        for e in controls.map_frame(&tugsim_ui::PadState::default(), &keys, dt as f32) {
            if let tugsim_ui::ControlEvent::Sim(c) = e {
                p.send(When::Now, c.clone());
                sent.push(c);
            }
        }
        p.advance(1);
        steps += 1;
    }
    assert!(p.sync(SYNC));
    let s = p.latest().clone();
    assert_eq!(s.step, steps);
    let azimuths = s.events.iter().filter(|l| l.text.contains("drive azimuth")).count();
    assert!(azimuths <= 8, "lever movements are coalesced in the trainer's log: {:?}", s.events);
    p.shutdown().unwrap();
    // The journal carries exactly the values applied, bit for bit.
    let j: Vec<Command> = journal(&out).into_iter().map(|(_, c)| c).collect();
    assert!(sent.len() > 100, "only {} commands", sent.len());
    assert_eq!(j.len(), sent.len());
    for (a, b) in j.iter().zip(&sent) {
        match (a, b) {
            (Command::SetAzimuth { deg: x, .. }, Command::SetAzimuth { deg: y, .. }) => assert_eq!(x.to_bits(), y.to_bits(), "{x} vs {y}"),
            (Command::SetThrottle { frac: x, .. }, Command::SetThrottle { frac: y, .. }) => assert_eq!(x.to_bits(), y.to_bits()),
            _ => assert_eq!(a, b),
        }
    }
    assert_replays_identically(&out, &dir.join("replayed"));
}

#[test]
fn a_cancelled_fault_is_never_applied_nor_journaled() {
    use tugsim_sim::command::Fault;
    let dir = support::scratch("trainer-pending");
    let scenario = standby(&dir, 30.0);
    let out = dir.join("run");
    let mut p = manual(&scenario, &out);
    let brake = Command::Fail { fault: Fault::WinchBrake { line: "towline".into() } };
    let part = Command::Fail { fault: Fault::TowlineBreak { line: "towline".into() } };
    let kept = p.send(When::AtTime(4.0), brake.clone());
    let cancelled = p.send(When::AtTime(6.0), part);
    p.advance(50);
    assert!(p.sync(SYNC));
    let pending: Vec<_> = p.latest().pending.iter().map(|c| (c.id, c.step)).collect();
    assert_eq!(pending, vec![(kept, 200), (cancelled, 300)], "both pending, with their steps");
    assert!((p.latest().pending[1].time_s - 6.0).abs() < 1e-9);
    p.cancel(cancelled);
    p.advance(500);
    assert!(p.sync(SYNC));
    let s = p.latest().clone();
    assert!(s.pending.is_empty());
    assert!(!s.line.as_ref().unwrap().broken, "the cancelled break never happened");
    assert!(s.line.as_ref().unwrap().winch.as_ref().unwrap().brake_failed, "the other fault applied");
    p.shutdown().unwrap();
    assert_eq!(journal(&out), vec![(200, brake)]);
}

/// Holds D and L (both drives slewing to starboard) for `hold_s` in the app at `fps`; returns the
/// two azimuth set-points.
fn hold_slew_keys(fps: f32, hold_s: f32, tag: &str) -> [f64; 2] {
    let dir = support::scratch(&format!("trainer-keys-{tag}"));
    let scenario = support::asset("scenarios/escort_standby_10kn.toml");
    let options = AppOptions {
        pacing: Pacing::Manual,
        mapping: MappingSource::Builtin,
        gamepad: false,
        ..AppOptions::new(scenario, dir.join("run"))
    };
    let mut h = Harness::builder()
        .with_size(egui::vec2(1280.0, 720.0))
        .with_step_dt(1.0 / fps)
        .wgpu()
        .build_eframe(move |cc| TrainerApp::new(cc, options).expect("trainer app"));
    h.step();
    let start = h.state().controls().levers.units.map(|u| u.azimuth_deg);
    assert_eq!(start, [0.0, 0.0]);
    // Both keys go down in one frame and up in one frame (kittest runs a frame per queued
    // event, so they are put into the next frame's input together).
    let both = |h: &mut Harness<'static, TrainerApp>, pressed: bool| {
        for key in [egui::Key::D, egui::Key::L] {
            let modifiers = egui::Modifiers::default();
            h.input_mut().events.push(egui::Event::Key { key, physical_key: None, pressed, repeat: false, modifiers });
        }
    };
    both(&mut h, true);
    let frames = (hold_s * fps).round() as u32;
    for _ in 0..frames {
        h.step();
    }
    both(&mut h, false);
    h.step();
    let end = h.state().controls().levers.units.map(|u| u.azimuth_deg);
    h.state_mut().shutdown();
    end
}

#[test]
fn held_keys_slew_at_the_same_rate_at_5_and_60_fps() {
    let slow = hold_slew_keys(5.0, 2.0, "5fps");
    let fast = hold_slew_keys(60.0, 2.0, "60fps");
    // 30 °/s for 2 s.
    for (name, [port, stbd]) in [("5 fps", slow), ("60 fps", fast)] {
        assert!((port - 60.0).abs() < 0.01, "{name}: port {port}°");
        assert!((port - stbd).abs() < 1e-9, "{name}: both drives held together end equal: {port} vs {stbd}");
    }
    assert!((slow[0] - fast[0]).abs() < 0.01, "{} vs {}", slow[0], fast[0]);
}

#[test]
fn keys_pressed_while_paused_do_nothing() {
    let dir = support::scratch("trainer-pause-keys");
    let scenario = support::asset("scenarios/escort_standby_10kn.toml");
    let out = dir.join("run");
    let mut h = harness(&scenario, &out, MappingSource::Builtin, false);
    advance(&mut h, 10);
    h.key_press(egui::Key::Space);
    h.step();
    assert!(h.state().physics().unwrap().sync(SYNC));
    h.step();
    assert!(h.state().view().paused);
    let before = h.state().controls().levers.units;
    h.key_down(egui::Key::D);
    h.key_down(egui::Key::W);
    for _ in 0..40 {
        h.step();
    }
    h.key_up(egui::Key::D);
    h.key_up(egui::Key::W);
    h.key_press(egui::Key::B);
    h.step();
    assert_eq!(h.state().controls().levers.units, before, "set-points held while paused");
    assert!(h.state().controls().levers.winch_brake, "the brake toggle is held too");
    // The camera still cycles, and resuming applies nothing that was pressed while paused.
    h.key_press(egui::Key::C);
    h.step();
    assert_eq!(h.state().camera(), CameraMode::Wheelhouse);
    h.key_press(egui::Key::Space);
    h.step();
    advance(&mut h, 20);
    advance(&mut h, 1);
    let s = h.state().snapshot().unwrap().clone();
    assert!(!s.paused);
    assert_eq!(s.journal_len, 0, "no command queued while paused: {:?}", s.events);
    h.state_mut().shutdown();
}

#[test]
fn the_scene_follows_the_console_palette() {
    let dir = support::scratch("trainer-palette");
    let scenario = support::asset("scenarios/escort_standby_10kn.toml");
    let mut h = harness(&scenario, &dir.join("run"), MappingSource::Builtin, false);
    advance(&mut h, 5);
    let mut brightness = Vec::new();
    for kind in [tugsim_ui::PaletteKind::Day, tugsim_ui::PaletteKind::Dusk, tugsim_ui::PaletteKind::Night] {
        h.state_mut().ui_state_mut().palette = kind;
        h.step();
        h.step();
        let img = h.render().expect("render");
        let w = img.width();
        let rgba = img.as_raw();
        let mut sum = 0u64;
        let mut n = 0u64;
        // The 3D view's upper part (sky and sea), away from the instruments.
        for y in 60..300 {
            for x in 200..900 {
                let i = ((y * w + x) * 4) as usize;
                sum += u64::from(rgba[i]) + u64::from(rgba[i + 1]) + u64::from(rgba[i + 2]);
                n += 1;
            }
        }
        brightness.push(sum / n);
    }
    let [day, dusk, night] = [brightness[0], brightness[1], brightness[2]];
    assert!(dusk * 2 < day, "dusk {dusk} is not much darker than day {day}");
    assert!(night < dusk, "night {night} darker than dusk {dusk}");
    h.state_mut().shutdown();
}

/// The two-tug escort shortened to `duration_s`, with absolute asset paths.
fn two_tugs(dir: &Path, duration_s: f64) -> PathBuf {
    shortened(dir, "escort_two_tugs_10kn.toml", 900.0, duration_s, "two_tugs_short.toml")
}

/// The instructor hands the trainee the other tug: the console's tug and line follow, the tug
/// left becomes an AI tug (its controller on), the one taken has its controller off, the AI
/// tug gets its own panel, the ghost of the trainee's tug lies on its side of the ship near
/// where the AI had it, and the run replays bit for bit.
#[test]
fn the_trainee_takes_the_other_tug_and_the_run_replays() {
    let dir = support::scratch("trainer-handover");
    let scenario = two_tugs(&dir, 750.0);
    let out = dir.join("run");
    let mut p = manual(&scenario, &out);
    p.advance(5000); // 100 s: both tugs steering 40 t under their controllers since 60 s
    assert!(p.sync(SYNC));
    let s = p.latest().clone();
    let name = |i: usize| s.vessels[i].name.clone();
    assert_eq!(s.fleet.len(), 2);
    assert_eq!(s.lines.len(), 2);
    let trainee = s.tug.as_ref().unwrap();
    assert_eq!(name(trainee.vessel), "port_tug", "the first tug until the instructor chooses");
    assert_eq!(s.line.as_ref().unwrap().name, "port_line");
    assert!(s.fleet.iter().all(|t| t.ai), "both tugs carry out their orders");

    p.send(When::Now, Command::SetTraineeTug { vessel: "stbd_tug".into() });
    p.advance(1);
    assert!(p.sync(SYNC));
    let s = p.latest().clone();
    let name = |i: usize| s.vessels[i].name.clone();
    let trainee = s.tug.as_ref().unwrap();
    assert_eq!(name(trainee.vessel), "stbd_tug");
    assert!(!trainee.ai, "the trainee has the con: the controller is off");
    assert_eq!(s.line.as_ref().unwrap().name, "stbd_line");
    let left = s.fleet.iter().find(|t| name(t.vessel) == "port_tug").unwrap();
    assert!(left.ai, "the tug left is an AI tug");
    let view = tugsim::trainer::view::console_view(&s, &tugsim::trainer::view::History::default(), Default::default(), &[]);
    assert_eq!(view.tug_name, "stbd_tug");
    assert_eq!(view.other_tugs.len(), 1);
    assert_eq!(view.other_tugs[0].name, "port_tug");
    assert_eq!(view.other_tugs[0].order.as_deref(), Some("steer 40 t to port"), "the AI tug's panel names its order");
    assert!(view.other_tugs[0].towline.tension_t > 10.0, "its line is loaded: {:?}", view.other_tugs[0].towline);
    assert_eq!(view.map.other_tugs.len(), 1);
    // The ghost: the order's equilibrium, its bow staple a taut line's chord (80 m line) from
    // the starboard quarter chock (-150, +20) m, the tug's bow turned out to starboard.
    let ghost = s.ghost.expect("the order steer 40 t to starboard has an equilibrium");
    let ship = s.tanker_vessel().unwrap();
    let (sp, cp) = ship.eta[5].sin_cos();
    let chock = [ship.eta[0] + cp * -150.0 - sp * 20.0, ship.eta[1] + sp * -150.0 + cp * 20.0];
    let staple = [ghost[0] + 14.0 * ghost[2].cos(), ghost[1] + 14.0 * ghost[2].sin()];
    let chord = (staple[0] - chock[0]).hypot(staple[1] - chock[1]);
    assert!((68.0..=81.6).contains(&chord), "the ghost's staple is {chord:.1} m from the chock: {ghost:?}");
    assert!(ghost[1] > chock[1], "the ghost lies outboard of the starboard chock: {ghost:?}");
    let bow_out = tugsim_sim::units::wrap_to_pi(ghost[2] - ship.eta[5]).to_degrees();
    assert!((0.0..90.0).contains(&bow_out), "the ghost's bow is turned out to starboard: {bow_out:.1}°");
    assert!(s.events.iter().any(|l| l.text.contains("port_tug: AI tug")), "{:?}", s.events);
    p.advance(100_000);
    assert!(p.sync(SYNC));
    p.shutdown().unwrap();
    assert!(journal(&out).iter().any(|(_, c)| matches!(c, Command::SetTraineeTug { .. })));
    assert_replays_identically(&out, &dir.join("replayed"));
}

/// The console's wind and current: a 20 kn wind from the east over a 1 kn current setting north
/// meets the tug making 10 kn through the water (11 kn over the ground, north) as an apparent
/// wind of √(11² + 20²) = 22.8 kn from atan(20/11) = 61.2° on the starboard bow; the current reads
/// set 000°, drift 1.0 kn, and the tug's log 10 kn.
#[test]
fn the_console_reads_true_and_apparent_wind_and_the_current() {
    let dir = support::scratch("trainer-environment");
    let text = std::fs::read_to_string(standby(&dir, 10.0)).unwrap();
    let text = format!(
        "{text}\n[environment]\nwind = {{ speed_kn = 20.0, from_deg = 90.0 }}\ncurrent = {{ speed_kn = 1.0, towards_deg = 0.0 }}\n"
    );
    let scenario = support::write_scenario(&dir, "windy.toml", &text);
    let mut p = manual(&scenario, &dir.join("run"));
    p.advance(1);
    assert!(p.sync(SYNC));
    let s = p.latest().clone();
    let view = tugsim::trainer::view::console_view(&s, &tugsim::trainer::view::History::default(), Default::default(), &[]);
    let e = &view.environment;
    assert_eq!(e.true_wind, Some((20.0, 90.0)));
    let (speed, angle) = e.apparent_wind.expect("apparent wind");
    assert!((speed - 11f64.hypot(20.0)).abs() < 0.2, "apparent {speed:.2} kn");
    assert!((angle - 20f64.atan2(11.0).to_degrees()).abs() < 0.5, "from {angle:.2}° off the bow");
    let (drift, set) = e.current.expect("current");
    assert!((drift - 1.0).abs() < 1e-9 && set.abs() < 1e-9, "set {set}, drift {drift}");
    assert!((e.tug_speed_through_water_kn - 10.0).abs() < 0.1, "log {:.2} kn", e.tug_speed_through_water_kn);
    p.shutdown().unwrap();
}

/// A harness at 1280×720 drawing at `quality`, `step_dt` seconds a frame.
fn quality_harness(scenario: &Path, out: &Path, quality: Quality, step_dt: f32) -> Harness<'static, TrainerApp> {
    let options =
        AppOptions { pacing: Pacing::Manual, mapping: MappingSource::Builtin, gamepad: false, quality, ..AppOptions::new(scenario, out) };
    Harness::builder()
        .with_size(egui::vec2(1280.0, 720.0))
        .with_step_dt(step_dt)
        .with_render_cursor(false)
        .wgpu()
        .build_eframe(move |cc| TrainerApp::new(cc, options).expect("trainer app"))
}

#[test]
fn the_3d_target_has_the_render_scale_s_size() {
    let dir = support::scratch("trainer-render-scale");
    let scenario = standby(&dir, 60.0);
    let quality = Quality { render_scale: RenderScale::Fixed(0.5), instruments_hz: 0.0 };
    let mut h = quality_harness(&scenario, &dir.join("run"), quality, 1.0 / 20.0);
    advance(&mut h, 5);
    h.step();
    let (vw, vh) = h.state().scene_view_px();
    assert!(vw > 500 && vh > 300, "3D view {vw}×{vh}");
    let half = |n: u32| (f64::from(n) * 0.5).round() as u32;
    assert_eq!(h.state().scene_target_px(), (half(vw), half(vh)));
    // enlarged into the whole view: its centre is a picture, not a flat fill
    let img = h.render().expect("render");
    assert!(distinct_colours(&region(img.as_raw(), img.width(), 300..700, 200..300)) > 50, "enlarged 3D view looks empty");
    // the top bar's 3D menu: full scale
    h.state_mut().ui_state_mut().render_scale = Some(1.0);
    h.step();
    h.step();
    assert_eq!(h.state().scene_target_px(), h.state().scene_view_px());
    h.state_mut().shutdown();
}

#[test]
fn instruments_redraw_at_their_rate_and_at_once_on_a_click() {
    let dir = support::scratch("trainer-instrument-rate");
    let scenario = standby(&dir, 60.0);
    let quality = Quality { render_scale: RenderScale::Fixed(1.0), instruments_hz: 10.0 };
    // 60 frames a second
    let mut h = quality_harness(&scenario, &dir.join("run"), quality, 1.0 / 60.0);
    advance(&mut h, 5);
    let before = h.state().instrument_redraws().expect("the console is drawn at its own rate");
    for _ in 0..120 {
        h.step();
    }
    let redraws = h.state().instrument_redraws().unwrap() - before;
    assert!((19..=21).contains(&redraws), "{redraws} redraws in 2 s at 10 Hz");

    // The window shows the layer: the panels' instruments and the 3D view between them.
    let img = h.render().expect("render");
    let (w, hgt) = (img.width(), img.height());
    let rgba = img.as_raw().clone();
    assert_eq!((w, hgt), (1280, 720));
    assert!(distinct_colours(&region(&rgba, w, 0..980, 500..720)) > 100, "the console strip is missing");
    assert!(distinct_colours(&region(&rgba, w, 990..1270, 40..700)) > 100, "the right column is missing");
    assert!(distinct_colours(&region(&rgba, w, 300..700, 100..300)) > 50, "the 3D view is covered or empty");
    let docs = Path::new(env!("CARGO_TARGET_TMPDIR")).join("screenshots");
    std::fs::create_dir_all(&docs).unwrap();
    save_png(&docs.join("trainer_instrument_layer.png"), w, hgt, &rgba);

    // A click on the top bar's INSTRUCTOR button redraws at once and opens the station.
    assert!(!h.state_mut().ui_state_mut().show_instructor);
    let at = egui::pos2(1217.0, 16.0);
    h.event(egui::Event::PointerMoved(at));
    // right after a redraw by the clock, so that the next one is the click's
    loop {
        let n = h.state().instrument_redraws().unwrap();
        h.step();
        if h.state().instrument_redraws().unwrap() > n {
            break;
        }
    }
    let n0 = h.state().instrument_redraws().unwrap();
    h.event(egui::Event::PointerButton { pos: at, button: egui::PointerButton::Primary, pressed: true, modifiers: egui::Modifiers::NONE });
    h.event(egui::Event::PointerButton { pos: at, button: egui::PointerButton::Primary, pressed: false, modifiers: egui::Modifiers::NONE });
    h.step();
    let n1 = h.state().instrument_redraws().unwrap();
    assert!(n1 > n0, "a click redraws the instruments in its frame ({n0} → {n1})");
    assert!(h.state_mut().ui_state_mut().show_instructor, "the click reached the console's button");
    h.state_mut().shutdown();
}
