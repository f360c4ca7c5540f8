//! The model-based escort controller in the full-DOF world: the propulsion-failure arrest in open
//! water and on track, against the baseline controller, and pilot orders carried out by an AI tug.

use tugsim_sim::command::Command;
use tugsim_sim::manoeuvre::SummaryValue;
use tugsim_sim::run::Run;
use tugsim_sim::scenario::read_scenario;
use tugsim_sim::units::TONNE_FORCE;

use crate::common::asset;

const SWL_T: f64 = 165.0;
const HEEL_LIMIT_DEG: f64 = 15.0;

/// Runs a scenario to its end, calling `each_step` after every step; returns the run and every
/// event message.
fn run_scenario(name: &str, mut each_step: impl FnMut(&mut Run)) -> (Run, Vec<String>) {
    let scenario = read_scenario(&asset(&format!("scenarios/{name}"))).expect("scenario");
    let mut run = Run::new(&scenario).expect("world");
    let mut events = Vec::new();
    while !run.done() {
        run.step().expect("step");
        events.extend(run.world.drain_events().into_iter().map(|e| format!("{:.1} s {}", e.time_s, e.message)));
        each_step(&mut run);
    }
    (run, events)
}

fn number(run: &Run, key: &str) -> Option<f64> {
    match run.summary().into_iter().find(|(k, _)| k == key).map(|(_, v)| v) {
        Some(SummaryValue::Number(x)) => Some(x),
        _ => None,
    }
}

fn no_contact(run: &Run) -> bool {
    matches!(run.summary().into_iter().find(|(k, _)| k == "contacts").map(|(_, v)| v), Some(SummaryValue::Integer(0)))
}

fn flag(run: &Run, key: &str) -> bool {
    matches!(run.summary().into_iter().find(|(k, _)| k == key).map(|(_, v)| v), Some(SummaryValue::Bool(true)))
}

/// The ship's largest distance off her track at the failure (t = 30 s; she heads north, so the
/// track is the meridian she was on) while she is above 1 kn [m].
fn lateral_deviation(run: &Run, track_east_m: &mut Option<f64>, worst: &mut f64) {
    let x = run.world.vessel_state(0);
    if run.world.time_s() < 30.0 {
        return;
    }
    let e0 = *track_east_m.get_or_insert(x[1]);
    if x[6].hypot(x[7]) > tugsim_sim::units::kn_to_m_s(1.0) {
        *worst = worst.max((x[1] - e0).abs());
    }
}

#[test]
fn the_model_based_arrest_meets_its_figures_where_the_baseline_snatches_the_line() {
    let (mb, _) = run_scenario("escort_propulsion_failure_10kn.toml", |_| {});
    let t1 = number(&mb, "time_to_1kn_s").expect("arrested");
    let tension = number(&mb, "max_tension_t").expect("tension");
    let heel = number(&mb, "max_tug_heel_deg").expect("heel");
    assert!(t1 <= 1050.0, "below 1 kn after {t1:.0} s");
    assert!(tension <= SWL_T, "largest tension {tension:.1} t above the SWL");
    assert!(heel <= HEEL_LIMIT_DEG, "largest heel {heel:.1}°");
    assert!(!flag(&mb, "line_broken") && no_contact(&mb));
    let (base, _) = run_scenario("escort_propulsion_failure_10kn_baseline.toml", |_| {});
    let bt1 = number(&base, "time_to_1kn_s").expect("baseline arrested");
    let bt = number(&base, "max_tension_t").expect("baseline tension");
    // The baseline's figures as reported: the snatch at the change to direct braking, the
    // arrest later.
    assert!(bt > 2.0 * SWL_T && bt1 > t1 + 100.0, "baseline {bt1:.0} s, {bt:.0} t against {t1:.0} s, {tension:.0} t");
}

#[test]
fn the_channel_arrest_keeps_the_ship_on_her_heading_and_track() {
    let (mut track, mut worst) = (None, 0.0);
    let (run, _) = run_scenario("escort_propulsion_failure_channel_10kn.toml", |r| lateral_deviation(r, &mut track, &mut worst));
    let lpp = number(&run, "lpp_m").expect("lpp");
    let heading = number(&run, "heading_change_deg").expect("heading change");
    assert!(number(&run, "time_to_1kn_s").is_some(), "arrested");
    assert!(heading.abs() <= 20.0, "heading change {heading:.1}°");
    assert!(worst <= 0.5 * lpp, "{worst:.0} m off the track");
    assert!(number(&run, "max_tension_t").is_some_and(|t| t <= SWL_T));
    assert!(number(&run, "max_tug_heel_deg").is_some_and(|h| h <= HEEL_LIMIT_DEG));
    assert!(!flag(&run, "line_broken") && no_contact(&run));
}

/// The line's force on the ship in her axes over a time window: (steering + to starboard,
/// braking + aft) [t].
fn forces(samples: &[(f64, f64, f64)], from_s: f64, to_s: f64) -> Vec<(f64, f64)> {
    samples.iter().filter(|s| s.0 >= from_s && s.0 < to_s).map(|s| (s.1, s.2)).collect()
}

fn sample(run: &Run, into: &mut Vec<(f64, f64, f64)>) {
    let (steer, brake) = run.world.steering_braking_n(0);
    into.push((run.world.time_s(), steer / TONNE_FORCE, brake / TONNE_FORCE));
}

#[test]
fn pilot_orders_settle_at_the_ordered_force_and_an_order_beyond_the_capability_at_its_edge() {
    let mut samples = Vec::new();
    let (run, events) = run_scenario("escort_orders_10kn.toml", |r| sample(r, &mut samples));
    // "steer 60 t to port" (30 s): settled within 5 t over its last 150 s.
    let steer = forces(&samples, 250.0, 400.0);
    assert!(
        steer.iter().all(|f| (-f.0 - 60.0).abs() <= 5.0),
        "steering {:?}",
        steer.iter().map(|f| f.0).fold((0.0f64, 0.0f64), |m, s| (m.0.min(s), m.1.max(s)))
    );
    // "brake 80 t" (400 s): within 5 t, and on average within 2 t, over its last minute.
    let brake = forces(&samples, 740.0, 800.0);
    assert!(brake.iter().all(|f| (f.1 - 80.0).abs() <= 5.0));
    let mean = brake.iter().map(|f| f.1).sum::<f64>() / brake.len() as f64;
    assert!((mean - 80.0).abs() <= 2.0, "mean braking {mean:.1} t");
    // "stop" (800 s): no pull, the tug towed on its line at idle.
    let stopped = forces(&samples, 1000.0, 1200.0);
    assert!(stopped.iter().all(|f| f.1 < 15.0 && f.0.abs() < 5.0));
    for said in ["order \"steer 60 t to port\"", "brake 80 t on the port quarter", "stop pulling"] {
        assert!(events.iter().any(|e| e.contains(said)), "no event with {said}: {events:?}");
    }
    assert!(!flag(&run, "line_broken"));

    // Beyond the capability: "steer 300 t to port" settles at the usable edge, with an event.
    let scenario = read_scenario(&asset("scenarios/escort_orders_10kn.toml")).expect("scenario");
    let mut run = Run::new(&scenario).expect("world");
    let order = Command::TugOrder {
        vessel: "tug".into(),
        mode: "steer".into(),
        side: "port".into(),
        force_t: Some(300.0),
        text: None,
        take_over: true,
    };
    run.world.submit(run.world.step_index() + (200.0 / run.world.dt_s()) as u64, order);
    let (mut events, mut samples) = (Vec::new(), Vec::new());
    while run.world.time_s() < 399.0 {
        run.step().expect("step");
        events.extend(run.world.drain_events().into_iter().map(|e| e.message));
        sample(&run, &mut samples);
    }
    assert!(events.iter().any(|e| e.contains("beyond the tug's usable capability")), "{events:?}");
    // A person taking the levers takes over from the AI.
    let lever = Command::SetThrottle { vessel: "tug".into(), unit: 0, frac: 0.2 };
    run.world.submit(run.world.step_index() + 1, lever);
    run.step().expect("step");
    run.step().expect("step");
    assert!(!run.world.controllers()[0].controller.enabled(), "the controller gave the levers up");
    assert!(run.world.drain_events().iter().any(|e| e.message.contains("levers taken")));
    let edge = forces(&samples, 330.0, 399.0);
    let most = edge.iter().map(|f| -f.0).fold(0.0, f64::max);
    assert!(most > 65.0 && most <= 130.0, "steering {most:.1} t at the edge");
    let x = run.world.vessel_state(1);
    assert!(x[3].abs().to_degrees() <= HEEL_LIMIT_DEG, "heel at the edge");
}

/// Two tugs aft, one on each quarter, each with its own line, winch and AI controller: ordered
/// to steer 40 t to their own sides, both lines are loaded and the forces cancel — the set-up is
/// its own mirror, so the tugs' states mirror each other (to millimetres and thousandths of a
/// degree: the ship alone, rudder midships, is not bit-symmetric either) and the ship holds her
/// heading; when the starboard tug stops, the port tug's steering alone turns her to starboard.
#[test]
fn two_tugs_load_both_lines_mirror_each_other_and_the_ship_answers_to_both() {
    let (mut position_gap, mut angle_gap): (f64, f64) = (0.0, 0.0);
    let mut heading_both: f64 = 0.0;
    let mut loaded = (f64::INFINITY, f64::INFINITY);
    let (run, _) = run_scenario("escort_two_tugs_10kn.toml", |r| {
        let t = r.world.time_s();
        if (150.0..400.0).contains(&t) {
            let (p, s) = (r.world.vessel_state(1), r.world.vessel_state(2));
            // Mirror: x unchanged, y, heel and heading change sign.
            position_gap = position_gap.max((p[0] - s[0]).abs()).max((p[1] + s[1]).abs());
            angle_gap = angle_gap.max((p[3] + s[3]).abs()).max((p[5] + s[5]).abs());
            heading_both = heading_both.max(r.world.vessel_state(0)[5].abs());
            let lines = r.world.line_states();
            loaded = (loaded.0.min(lines[0].max_tension_n()), loaded.1.min(lines[1].max_tension_n()));
        }
    });
    assert!(loaded.0 > 20.0 * TONNE_FORCE && loaded.1 > 20.0 * TONNE_FORCE, "both lines loaded: {loaded:?} N");
    assert!(
        position_gap < 0.01 && angle_gap.to_degrees() < 0.01,
        "the tugs mirror each other to {position_gap:.4} m, {:.4}°",
        angle_gap.to_degrees()
    );
    assert!(heading_both.to_degrees() < 0.01, "the ship's heading moved {:e}° with both tugs steering", heading_both.to_degrees());
    // The starboard tug stopped at 400 s: by 700 s the port tug alone has turned the ship.
    let psi = run.world.vessel_state(0)[5].to_degrees();
    assert!(psi > 10.0, "heading {psi:.1}° at the end");
    assert!(!flag(&run, "line_broken") && no_contact(&run));
}

/// The capability of a tug on a quarter chock: on either side, every usable set-point puts the
/// tug's bow staple a chord of the taut line (0.85 of its 80 m, up to its length plus the
/// elastic stretch below SWL, < 2 %) from its own chock — the
/// starboard side is computed for the starboard chock, not mirrored from the port side of it.
#[test]
fn a_quarter_chocks_capability_puts_the_tug_on_its_line_from_that_chock_on_both_sides() {
    use tugsim_sim::escort::capability::Side;
    let scenario = read_scenario(&asset("scenarios/escort_two_tugs_10kn.toml")).expect("scenario");
    let (chock, staple, length) = ([-150.0, 20.0, -10.2], [14.0, 0.0, -3.58], 80.0);
    let table = tugsim_sim::scenario::capability_for(&scenario, "stbd_tug").expect("a line from the ship");
    let table = table.get();
    for side in [Side::Port, Side::Starboard] {
        let (_, points) = table.usable_at(10.0, side).expect("10 kn");
        assert!(points.len() > 10, "{side:?}: {} usable points", points.len());
        for p in &points {
            let (s, c) = p.heading_rel_deg.to_radians().sin_cos();
            let bow = [p.x_rel_m + c * staple[0], p.y_rel_m + s * staple[0]];
            let chord = (bow[0] - chock[0]).hypot(bow[1] - chock[1]);
            assert!((0.85 * length..=1.02 * length).contains(&chord), "{side:?}: staple {chord:.1} m from the chock at {p:?}");
        }
    }
    // The two sides differ on an off-centre chock: the port side is not the starboard's mirror.
    let port = table.choose(10.0, Side::Port, tugsim_sim::escort::capability::Demand::Steer(Some(40.0))).expect("port");
    let stbd = table.choose(10.0, Side::Starboard, tugsim_sim::escort::capability::Demand::Steer(Some(40.0))).expect("stbd");
    assert!((port.point.y_rel_m + stbd.point.y_rel_m).abs() > 10.0, "{port:?} vs {stbd:?}");
}
