//! The ship's heading autopilot: a course change is made and held, to starboard and to port,
//! a helm order takes the rudder back, and a jammed rudder ignores the autopilot.

use tugsim_sim::command::{Command, Fault};
use tugsim_sim::run::Run;
use tugsim_sim::scenario::read_scenario;

use crate::common::asset;

fn ship_at_10_kn(tag: &str) -> Run {
    let dir = std::env::temp_dir().join(format!("tugsim-autopilot-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let p = dir.join("s.toml");
    let text = format!(
        "[scenario]\nname = \"autopilot\"\nduration_s = 1200.0\ndt_s = 0.05\noutput_interval_s = 1.0\n[[vessel]]\nname = \"tanker\"\nfile = \"{}\"\n[vessel.initial]\nspeed_kn = 10.0\npropeller = \"self_propulsion\"\n",
        asset("vessels/kvlcc2.toml").display()
    );
    std::fs::write(&p, text).expect("write");
    Run::new(&read_scenario(&p).expect("scenario")).expect("run")
}

/// Heading history [deg] over `seconds` after ordering the autopilot to `heading_deg`.
fn course_change(heading_deg: f64, seconds: f64, tag: &str) -> Vec<f64> {
    let mut run = ship_at_10_kn(tag);
    run.world.submit(0, Command::SetAutopilot { vessel: "tanker".into(), heading_deg: Some(heading_deg) });
    let steps = (seconds / run.world.dt_s()) as usize;
    (0..steps)
        .map(|_| {
            run.step().expect("step");
            run.world.vessel_state(0)[5].to_degrees()
        })
        .collect()
}

#[test]
fn the_autopilot_makes_a_course_change_and_holds_it_symmetrically() {
    let stbd = course_change(20.0, 900.0, "stbd");
    let port = course_change(-20.0, 900.0, "port");
    let last = *stbd.last().expect("ran");
    // Settled on the new course (no integral term, no steady disturbance: no steady error).
    assert!((last - 20.0).abs() < 0.5, "heading after 900 s: {last}");
    let overshoot = stbd.iter().copied().fold(f64::MIN, f64::max) - 20.0;
    assert!(overshoot < 5.0, "overshoot {overshoot}°");
    // To port as well (not a mirror image: the MMG flow straightening γ_R differs for port and
    // starboard inflow, the single screw's asymmetry, so only the end state is compared).
    let last_port = *port.last().expect("ran");
    assert!((last_port + 20.0).abs() < 0.5, "heading after 900 s to port: {last_port}");
    let overshoot_port = -20.0 - port.iter().copied().fold(f64::MAX, f64::min);
    assert!(overshoot_port < 5.0, "overshoot to port {overshoot_port}°");
}

#[test]
fn a_helm_order_switches_the_autopilot_off_and_a_jammed_rudder_ignores_it() {
    let mut run = ship_at_10_kn("helm");
    run.world.submit(0, Command::SetAutopilot { vessel: "tanker".into(), heading_deg: Some(30.0) });
    run.world.submit(100, Command::SetRudder { vessel: "tanker".into(), deg: -5.0 });
    for _ in 0..400 {
        run.step().expect("step");
    }
    let rudder_cmd = |run: &Run| match &run.world.vessels()[0].model {
        tugsim_sim::vessel::VesselModel::Tanker(t) => (t.rudder_cmd_rad.to_degrees(), t.autopilot.heading_rad),
        tugsim_sim::vessel::VesselModel::Tug(_) => unreachable!(),
    };
    assert_eq!(rudder_cmd(&run), (-5.0, None), "hand steering after the helm order");
    // Autopilot on again, then the rudder jams: the order no longer moves it.
    run.world.submit(run.world.step_index(), Command::SetAutopilot { vessel: "tanker".into(), heading_deg: Some(30.0) });
    run.world.submit(run.world.step_index() + 1, Command::Fail { fault: Fault::TankerSteering { vessel: "tanker".into() } });
    run.step().expect("step");
    run.step().expect("step");
    let jammed_at = run.world.vessel_state(0)[tugsim_sim::tanker::RUDDER];
    for _ in 0..400 {
        run.step().expect("step");
    }
    assert_eq!(run.world.vessel_state(0)[tugsim_sim::tanker::RUDDER], jammed_at);
}
