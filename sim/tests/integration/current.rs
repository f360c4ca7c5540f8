//! A uniform current (`[environment] current`): Galilean invariance. A run in a steady uniform
//! current is the calm run carried along by the current — positions moved by v_c·t, velocities
//! over the ground raised by Rᵀv_c, everything else (attitude, rates, propellers, engines, line
//! tension, the escort controller's choices) the same — because every hydrodynamic term sees the
//! velocity through the water, for the tanker alone, the tug alone and the coupled escort.

use tugsim_sim::kinematics::world_from_body;
use tugsim_sim::run::Run;
use tugsim_sim::scenario::{Scenario, read_scenario};
use tugsim_sim::units::kn_to_m_s;

use crate::common::asset;

const CURRENT_KN: f64 = 1.5;
const TOWARDS_DEG: f64 = 120.0;

/// The largest differences between the current run and the calm one carried along: horizontal
/// position [m], angles [rad], velocity through the water against the calm velocity [m/s], and
/// the other states relative to their size.
fn compare(scenario: &Scenario, seconds: f64) -> (f64, f64, f64, f64) {
    let mut calm = scenario.clone();
    calm.duration_s = seconds;
    let mut drift = calm.clone();
    drift.environment.current = Some((kn_to_m_s(CURRENT_KN), TOWARDS_DEG.to_radians()));
    let vc = drift.environment.current_ned();
    let (mut a, mut b) = (Run::new(&calm).expect("calm world"), Run::new(&drift).expect("world in a current"));
    let mut worst = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    while !a.done() {
        a.step().expect("calm step");
        b.step().expect("step in a current");
        let t = a.world.time_s();
        for i in 0..a.world.vessels().len() {
            let (x, y) = (a.world.vessel_state(i), b.world.vessel_state(i));
            worst.0 = worst.0.max((y[0] - x[0] - vc.x * t).abs()).max((y[1] - x[1] - vc.y * t).abs()).max((y[2] - x[2]).abs());
            for k in 3..6 {
                worst.1 = worst.1.max((y[k] - x[k]).abs());
            }
            let through = world_from_body(y[3], y[4], y[5]).transpose() * vc;
            for k in 0..3 {
                worst.2 = worst.2.max((y[6 + k] - through[k] - x[6 + k]).abs());
                worst.1 = worst.1.max((y[9 + k] - x[9 + k]).abs());
            }
            for k in 12..x.len() {
                worst.3 = worst.3.max((y[k] - x[k]).abs() / x[k].abs().max(1.0));
            }
        }
    }
    worst
}

fn assert_carried_along(name: &str, scenario: &Scenario, seconds: f64) {
    let (position, angle, velocity, other) = compare(scenario, seconds);
    assert!(position < 1e-6, "{name}: positions off by {position:e} m after {seconds} s");
    assert!(angle < 1e-9, "{name}: angles or rates off by {angle:e}");
    assert!(velocity < 1e-9, "{name}: velocities through the water off by {velocity:e} m/s");
    assert!(other < 1e-9, "{name}: other states off by {other:e} (relative)");
}

#[test]
fn the_tanker_turning_in_a_current_is_the_calm_turn_carried_along() {
    let s = read_scenario(&asset("scenarios/kvlcc2_turning_stbd35.toml")).expect("scenario");
    assert_carried_along("tanker", &s, s.duration_s.min(1000.0));
}

#[test]
fn the_tug_turning_in_a_current_is_the_calm_turn_carried_along() {
    let dir = std::env::temp_dir().join(format!("tugsim-current-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let tug = asset("vessels/tugs/rastar_3200w.toml");
    let text = format!(
        "[scenario]\nname = \"tug turn\"\nduration_s = 1000.0\ndt_s = 0.02\noutput_interval_s = 1.0\n\n\
         [[vessel]]\nname = \"tug\"\nfile = \"{}\"\n[vessel.initial]\nspeed_kn = 8.0\npropeller = \"self_propulsion\"\n\n\
         [[event]]\nt_s = 20.0\ntype = \"set_azimuth\"\nvessel = \"tug\"\nunit = 0\ndeg = 25.0\n\n\
         [[event]]\nt_s = 20.0\ntype = \"set_azimuth\"\nvessel = \"tug\"\nunit = 1\ndeg = 25.0\n\n\
         [[event]]\nt_s = 20.0\ntype = \"set_throttle\"\nvessel = \"tug\"\nunit = 0\nfrac = 0.8\n",
        tug.display().to_string().replace('\\', "/")
    );
    let path = dir.join("tug_turn.toml");
    std::fs::write(&path, text).expect("write");
    let s = read_scenario(&path).expect("scenario");
    assert_carried_along("tug", &s, 1000.0);
}

#[test]
fn the_escort_with_its_controller_in_a_current_is_the_calm_escort_carried_along() {
    // Tanker, tug, catenary line, winch, contact watch and the model-based controller (which
    // works from the ship's speed through the water).
    let s = read_scenario(&asset("scenarios/escort_propulsion_failure_10kn.toml")).expect("scenario");
    assert_carried_along("escort", &s, 1000.0);
}

#[test]
fn the_environment_table_is_checked_and_speeds_are_through_the_water() {
    let dir = std::env::temp_dir().join(format!("tugsim-current-env-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let base = std::fs::read_to_string(asset("scenarios/kvlcc2_coastdown_10kn.toml")).expect("scenario");
    let base = base.replace("file = \"../", &format!("file = \"{}/", asset("").display().to_string().replace('\\', "/")));
    let write = |name: &str, extra: &str| {
        let p = dir.join(name);
        std::fs::write(&p, format!("{base}\n{extra}\n")).expect("write");
        p
    };
    let bad = write(
        "bad.toml",
        "[environment]\ncurrent = { speed_kn = 40.0, towards = 90.0 }\nwaves = { hs_m = 2.0, tp_s = 0.5, spectrum = \"bretschneider\" }\nwind = { speed_kn = 20.0, from_deg = 0.0, gusts = \"davenport\", seed = 1.5 }\n",
    );
    let text = read_scenario(&bad).expect_err("a bad environment").to_string();
    for said in [
        "speed_kn",
        "towards_deg",
        "towards",
        "waves.tp_s",
        "unknown value \"bretschneider\"; expected one of: jonswap, pm, ittc",
        "unknown value \"davenport\"; expected one of: none, npd, harris",
        "wind.seed",
        "expected a whole number",
    ] {
        assert!(text.contains(said), "{said} not in: {text}");
    }
    let good = write("good.toml", "[environment]\ncurrent = { speed_kn = 2.0, towards_deg = 90.0 }\n");
    let s = read_scenario(&good).expect("scenario");
    let run = Run::new(&s).expect("world");
    let (over, through) = run.world.velocities_ned(0);
    // 10 kn through the water heading north, 2 kn of current setting east.
    assert!((through.x - kn_to_m_s(10.0)).abs() < 1e-9 && through.y.abs() < 1e-9, "{through:?}");
    assert!((over.y - kn_to_m_s(2.0)).abs() < 1e-9, "{over:?}");
}
