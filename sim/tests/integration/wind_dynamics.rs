//! A steady wind (`[environment] wind`, `set_wind`) in the dynamics: the loads of Blendermann's
//! coefficients (`wind.rs`) on each vessel's windage, for the relative wind over the ground.

use tugsim_sim::run::Run;
use tugsim_sim::scenario::read_scenario;
use tugsim_sim::units::kn_to_m_s;
use tugsim_sim::wind::Windage;

use crate::common::asset;

/// A scenario of `vessel` at `speed_kn` heading north with `environment` (TOML lines).
fn world(vessel: &str, speed_kn: f64, environment: &str, tag: &str) -> Run {
    let dir = std::env::temp_dir().join(format!("tugsim-wind-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = asset(vessel).display().to_string().replace('\\', "/");
    let propeller = if speed_kn > 0.0 { "propeller = \"self_propulsion\"" } else { "propeller_rpm = 0.0" };
    let text = format!(
        "[scenario]\nname = \"wind\"\nduration_s = 200.0\ndt_s = 0.02\noutput_interval_s = 1.0\n\n\
         [[vessel]]\nname = \"v\"\nfile = \"{file}\"\n[vessel.initial]\nspeed_kn = {speed_kn}\n{propeller}\n\n{environment}\n"
    );
    let path = dir.join("wind.toml");
    std::fs::write(&path, text).expect("write");
    Run::new(&read_scenario(&path).expect("scenario")).expect("world")
}

fn windage(vessel: &str) -> Windage {
    tugsim_sim::scenario::read_vessel_windage(&asset(vessel)).expect("vessel").1.expect("windage")
}

#[test]
fn the_relative_wind_is_the_true_wind_less_the_motion_over_the_ground() {
    let ship = "vessels/kvlcc2.toml";
    let w = windage(ship);
    // 10 kn ahead into a 10 kn head wind: 20 kn over the bow; with the same wind from astern, none.
    let head = world(ship, 10.0, "[environment]\nwind = { speed_kn = 10.0, from_deg = 0.0 }", "head");
    let expected = w.loads(kn_to_m_s(20.0), 0.0);
    let got = head.world.wind_wrench(0);
    assert!((got[0] - expected.x_n).abs() <= 1e-9 * expected.x_n.abs() && got[0] < 0.0, "{got:?} against {expected:?}");
    assert!(got[1].abs() < 1e-6 * expected.x_n.abs());
    let following = world(ship, 10.0, "[environment]\nwind = { speed_kn = 10.0, from_deg = 180.0 }", "following");
    assert!(following.world.wind_wrench(0).iter().all(|f| f.abs() < 1e-6), "{:?}", following.world.wind_wrench(0));
    // A beam wind from starboard on a stopped ship pushes her to port and heels her to port.
    let beam = world(ship, 0.0, "[environment]\nwind = { speed_kn = 30.0, from_deg = 90.0 }", "beam");
    let b = beam.world.wind_wrench(0);
    let l = w.loads(kn_to_m_s(30.0), std::f64::consts::FRAC_PI_2);
    assert!((b[1] - l.y_n).abs() <= 1e-9 * l.y_n.abs() && b[1] < 0.0 && b[3] < 0.0);
}

#[test]
fn a_head_wind_drives_a_stopped_ship_astern_and_a_beam_wind_sets_a_tug_to_leeward_heeled() {
    let mut ship = world("vessels/kvlcc2.toml", 0.0, "[environment]\nwind = { speed_kn = 40.0, from_deg = 0.0 }", "astern");
    while ship.world.time_s() < 100.0 {
        ship.step().expect("step");
    }
    assert!(ship.world.vessel_state(0)[6] < -0.01, "u = {}", ship.world.vessel_state(0)[6]);
    let mut tug = world("vessels/tugs/rastar_3200w.toml", 0.0, "[environment]\nwind = { speed_kn = 40.0, from_deg = 90.0 }", "tug");
    while tug.world.time_s() < 60.0 {
        tug.step().expect("step");
    }
    let x = tug.world.vessel_state(0);
    // Wind from starboard: she drifts to port (west, heading north) and heels to port.
    assert!(x[1] < -1.0 && x[3] < 0.0, "y = {}, heel = {}°", x[1], x[3].to_degrees());
    let names = tug.world.channel_names();
    for c in ["wind_speed_kn", "wind_from_deg", "v_X_wind_N", "v_Y_wind_N", "v_N_wind_Nm"] {
        assert!(names.iter().any(|n| n == c), "no column {c}");
    }
    // Calm: no wind loads at all.
    let calm = world("vessels/kvlcc2.toml", 10.0, "", "calm");
    assert_eq!(calm.world.wind_wrench(0), [0.0; 6]);
}
