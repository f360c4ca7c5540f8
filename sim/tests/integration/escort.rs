//! The escort analyses: the direct equilibrium solver against the time-domain mimic, force
//! balance at an equilibrium, port/starboard mirror symmetry, the full-DOF manoeuvre's energy
//! budget, a line break mid-manoeuvre, and bad rig input.

use tugsim_sim::command::{Command, Fault};
use tugsim_sim::escort::equilibrium::{NewtonOptions, scaled_residual_norm, solve_equilibrium};
use tugsim_sim::escort::marching::{MarchOptions, Marcher};
use tugsim_sim::escort::point::EscortPoint;
use tugsim_sim::escort::polar::{PolarSpec, direct_polar};
use tugsim_sim::escort::rig::MimicCommand;
use tugsim_sim::escort::{EscortRig, RigError, rig_from_files};
use tugsim_sim::manoeuvre::SummaryValue;
use tugsim_sim::run::Run;
use tugsim_sim::scenario::read_scenario;
use tugsim_sim::towline::catenary::{CatenaryInput, solve};
use tugsim_sim::units::TONNE_FORCE;
use tugsim_sim::vessel::VesselModel;

use crate::common::asset;

/// The default escort rig: KVLCC2 at `speed_kn`, RAstar 3200-W on the 80 mm HMPE line.
fn rig_at(speed_kn: f64, line_length_m: Option<f64>) -> Result<EscortRig, RigError> {
    rig_from_files(
        &asset("vessels/kvlcc2.toml"),
        &asset("vessels/tugs/rastar_3200w.toml"),
        &asset("towlines/hmpe_80mm.toml"),
        speed_kn,
        line_length_m,
    )
}

fn rig() -> EscortRig {
    rig_at(10.0, None).expect("default escort rig")
}

fn half_power_rpm(rig: &EscortRig) -> f64 {
    rig.idle_propeller_rpm() + 0.5 * (rig.max_propeller_rpm() - rig.idle_propeller_rpm())
}

/// The pose of a converged point (the ship sits at the origin heading north).
fn pose(p: &EscortPoint) -> [f64; 6] {
    // z and the small angles are re-solved from this guess; the plane position and heading
    // identify the equilibrium.
    [p.x_rel_m, p.y_rel_m, 0.0, p.heel_deg.to_radians(), p.trim_deg.to_radians(), p.heading_rel_deg.to_radians()]
}

/// Time-domain marching from stand-by reaches the equilibrium the direct solver finds, within
/// 0.5 m on position and 1 % of the line force on steering and braking, at every dynamically
/// stable point of a sample across the sweep (half power and full power, indirect to direct).
#[test]
fn direct_solver_and_time_domain_agree_on_a_sample_of_the_sweep() {
    let rig = rig();
    let spec = PolarSpec { azimuths_deg: vec![45.0, 75.0, 105.0, 135.0, 165.0], propeller_rpms: vec![half_power_rpm(&rig)] };
    let mut direct = direct_polar(&rig, &spec, &mut |_, _| {});
    let full = PolarSpec { azimuths_deg: vec![105.0, 120.0, 135.0, 150.0], propeller_rpms: vec![rig.max_propeller_rpm()] };
    direct.extend(direct_polar(&rig, &full, &mut |_, _| {}));
    let stable: Vec<&EscortPoint> = direct.iter().filter(|p| p.converged && p.dynamically_stable).collect();
    assert!(stable.len() >= 7, "only {} of {} sample points are stable equilibria", stable.len(), direct.len());
    for d in stable {
        let cmd = MimicCommand { azimuth_rad: d.azimuth_deg.to_radians(), propeller_rpm: d.propeller_rpm_cmd };
        // A 120 s ramp from stand-by (not the default 30 s): with the tug's real GZ curve (maximum
        // at 21.5° for the RAstar) the 30 s ramp to full power at 105° heels it past the angle of
        // maximum GZ in the transient and it capsizes (tug::gz), although the equilibrium is at 9°.
        let m = Marcher::new(&rig, MarchOptions { ramp_s: 120.0, ..MarchOptions::default() }).point(&cmd, None);
        let m = m.expect("marching runs");
        assert!(
            m.converged,
            "marching did not settle at az {} rpm {:.0}; heel direct {} marching {} tension {}",
            d.azimuth_deg, d.propeller_rpm_cmd, d.heel_deg, m.heel_deg, d.tension_t
        );
        let line_force = d.steering_t.hypot(d.braking_t);
        let at = format!("az {} rpm {:.0}", d.azimuth_deg, d.propeller_rpm_cmd);
        assert!(
            (m.x_rel_m - d.x_rel_m).abs() < 0.5 && (m.y_rel_m - d.y_rel_m).abs() < 0.5,
            "{at}: position {:?} vs {:?}",
            (m.x_rel_m, m.y_rel_m),
            (d.x_rel_m, d.y_rel_m)
        );
        assert!((m.steering_t - d.steering_t).abs() < 0.01 * line_force, "{at}: steering {} vs {}", m.steering_t, d.steering_t);
        assert!((m.braking_t - d.braking_t).abs() < 0.01 * line_force, "{at}: braking {} vs {}", m.braking_t, d.braking_t);
    }
}

/// Equilibria the linear analysis marks dynamically unstable do not settle in the time domain:
/// with fixed commands the tug leaves them (and, at full power, the line parts or goes slack).
#[test]
fn linearly_unstable_equilibria_do_not_settle_in_the_time_domain() {
    let rig = rig();
    let spec = PolarSpec { azimuths_deg: vec![30.0, 45.0, 60.0], propeller_rpms: vec![rig.max_propeller_rpm()] };
    let direct = direct_polar(&rig, &spec, &mut |_, _| {});
    let unstable: Vec<&EscortPoint> = direct.iter().filter(|p| p.converged && !p.dynamically_stable).collect();
    assert!(!unstable.is_empty(), "the high-steering equilibria at full power should be unstable: {direct:?}");
    for d in unstable {
        assert!(d.max_growth_rate_1_s > 0.0);
        let cmd = MimicCommand { azimuth_rad: d.azimuth_deg.to_radians(), propeller_rpm: d.propeller_rpm_cmd };
        let m = Marcher::new(&rig, MarchOptions::default()).point(&cmd, None).expect("marching runs");
        let settled_there = m.converged && (m.x_rel_m - d.x_rel_m).hypot(m.y_rel_m - d.y_rel_m) < 0.5;
        assert!(!settled_there, "az {}: the time domain settled on an equilibrium marked unstable", d.azimuth_deg);
    }
}

/// At an equilibrium every force on the tug balances (the residual of the six equations of
/// motion vanishes, while a pose 5 m away is far from balance), the line's ends satisfy
/// V_A = TV_B − w·L with a common horizontal tension, and the steering and braking forces
/// reported are the line force at the ship's fairlead projected on the ship's axes, recomputed
/// here from the catenary between the two towing points.
#[test]
fn equilibrium_balances_forces_and_reports_the_projected_line_force() {
    let rig = rig();
    let spec = PolarSpec { azimuths_deg: vec![60.0, 90.0, 120.0], propeller_rpms: vec![half_power_rpm(&rig)] };
    let points = direct_polar(&rig, &spec, &mut |_, _| {});
    let mut checked = 0;
    for p in points.iter().filter(|p| p.converged) {
        let cmd = MimicCommand { azimuth_rad: p.azimuth_deg.to_radians(), propeller_rpm: p.propeller_rpm_cmd };
        let eq = solve_equilibrium(&rig, &cmd, pose(p), &NewtonOptions::default()).expect("re-solve from the reported pose");
        assert!((eq.eta[0] - p.x_rel_m).abs() < 1e-3 && (eq.eta[1] - p.y_rel_m).abs() < 1e-3, "a different equilibrium");
        let balance = scaled_residual_norm(&rig, &cmd, &eq.eta).expect("line solves");
        assert!(balance < 1e-6, "residual {balance} at az {}", p.azimuth_deg);
        let mut off = eq.eta;
        off[1] += 5.0;
        assert!(scaled_residual_norm(&rig, &cmd, &off).expect("line solves") > 1e-3, "a pose 5 m away balances too");

        // The catenary between the two towing points, solved again from the geometry.
        let a = rig.ship_point_ned();
        let b = tugsim_sim::kinematics::point_in_world(&eq.eta, rig.tug_towing_point);
        let d = b - a;
        let input =
            CatenaryInput { span: d.x.hypot(d.y), height: -d.z, length: rig.line_length_m, weight: rig.line_weight_n_m, ea: rig.line.ea_n };
        let cat = solve(&input, None).expect("catenary");
        let w_l = rig.line_weight_n_m * rig.line_length_m;
        assert!((cat.vertical_force_a - (cat.vertical_tension_b - w_l)).abs() < 1e-6 * cat.tension_b.max(1.0));
        let (c, s) = (d.y.atan2(d.x).cos(), d.y.atan2(d.x).sin());
        let steering = cat.horizontal_tension * s / TONNE_FORCE;
        let braking = -cat.horizontal_tension * c / TONNE_FORCE;
        assert!((p.steering_t - steering).abs() < 1e-3 * p.tension_t, "steering {} vs {steering}", p.steering_t);
        assert!((p.braking_t - braking).abs() < 1e-3 * p.tension_t, "braking {} vs {braking}", p.braking_t);
        assert!((p.steering_over_bollard - p.steering_t.abs() * TONNE_FORCE / rig.bollard_pull_n).abs() < 1e-12);
        checked += 1;
    }
    assert!(checked >= 2, "too few equilibria to check: {points:?}");
}

/// The sweep to port mirrors the sweep to starboard: same x, opposite y, heading, heel and
/// steering force, same braking force and tension.
#[test]
fn port_sweep_mirrors_starboard_sweep() {
    let rig = rig();
    let rpms = vec![half_power_rpm(&rig), rig.max_propeller_rpm()];
    let starboard: Vec<f64> = (1..=11).map(|i| f64::from(i) * 15.0).collect();
    let port: Vec<f64> = starboard.iter().map(|a| -a).collect();
    let s = direct_polar(&rig, &PolarSpec { azimuths_deg: starboard, propeller_rpms: rpms.clone() }, &mut |_, _| {});
    let p = direct_polar(&rig, &PolarSpec { azimuths_deg: port, propeller_rpms: rpms }, &mut |_, _| {});
    let mut pairs = 0;
    for (a, b) in s.iter().zip(&p) {
        assert_eq!(a.converged, b.converged, "az ±{} rpm {:.0}: found on one side only", a.azimuth_deg, a.propeller_rpm_cmd);
        if !a.converged {
            continue;
        }
        let close = |x: f64, y: f64, scale: f64| (x - y).abs() <= 1e-6 * scale.max(1.0);
        let at = format!("az ±{} rpm {:.0}", a.azimuth_deg, a.propeller_rpm_cmd);
        assert!(close(a.x_rel_m, b.x_rel_m, 100.0) && close(a.y_rel_m, -b.y_rel_m, 100.0), "{at}: position");
        assert!(close(a.heading_rel_deg, -b.heading_rel_deg, 90.0) && close(a.heel_deg, -b.heel_deg, 90.0), "{at}: attitude");
        assert!(close(a.steering_t, -b.steering_t, a.tension_t) && close(a.braking_t, b.braking_t, a.tension_t), "{at}: forces");
        assert!(close(a.tension_t, b.tension_t, a.tension_t), "{at}: tension");
        assert_eq!(a.dynamically_stable, b.dynamically_stable, "{at}: stability");
        pairs += 1;
    }
    assert!(pairs >= 15, "only {pairs} mirrored pairs converged");
}

/// Runs the full-DOF propulsion-failure scenario, calling `each_step` after every step.
fn run_failure_scenario(mut each_step: impl FnMut(&mut Run)) -> Run {
    let scenario = read_scenario(&asset("scenarios/escort_propulsion_failure_10kn.toml")).expect("scenario");
    let mut run = Run::new(&scenario).expect("world");
    while !run.done() {
        run.step().expect("step");
        each_step(&mut run);
    }
    run
}

fn summary_number(run: &Run, key: &str) -> f64 {
    match run.summary().into_iter().find(|(k, _)| k == key).map(|(_, v)| v) {
        Some(SummaryValue::Number(x)) => x,
        other => panic!("summary {key}: {other:?}"),
    }
}

fn summary_bool(run: &Run, key: &str) -> bool {
    match run.summary().into_iter().find(|(k, _)| k == key).map(|(_, v)| v) {
        Some(SummaryValue::Bool(b)) => b,
        other => panic!("summary {key}: {other:?}"),
    }
}

/// The ship's mechanical energy and the power of the forces on it, split into the towline's and
/// the water's (hull, rudder, windmilling propeller, roll damping, the kept added-mass Coriolis
/// term and the heave/pitch damping).
fn ship_energy_and_powers(run: &Run) -> (f64, f64, f64) {
    const SHIP: usize = 0;
    let VesselModel::Tanker(t) = &run.world.vessels()[SHIP].model else { panic!("vessel 0 is the tanker") };
    let x = run.world.vessel_state(SHIP);
    let eta = [x[0], x[1], x[2], x[3], x[4], x[5]];
    let nu = [x[6], x[7], x[8], x[9], x[10], x[11]];
    let ext = run.world.external_forces(SHIP);
    let loads = t.loads(x, &ext);
    let (u, v, r) = (nu[0], nu[1], nu[5]);
    let coriolis_added = [-t.m_y * v * r, t.m_x * u * r, 0.0, 0.0, 0.0, 0.0];
    let mut water = [0.0; 6];
    for i in 0..6 {
        water[i] = loads.total[i] - ext[i] - coriolis_added[i];
    }
    water[2] -= t.body.heave_damping * nu[2];
    water[4] -= t.body.pitch_damping * nu[4];
    let dot = |f: &[f64; 6]| f.iter().zip(&nu).map(|(a, b)| a * b).sum::<f64>();
    let energy = t.body.kinetic_energy_j(&nu) + t.body.restoring.potential_energy_j(&eta);
    (energy, dot(&ext), dot(&water))
}

/// Full DOF: the energy the ship loses between the failure and the end equals the work of the
/// towline plus the work of the water on it (trapezoidal rule on the step-end powers, within
/// 1 %), the towline's own work is negative (the line brakes as well as steers), nothing goes NaN, and
/// the scenario ends as the escort requires: ship below 1 kn, line intact, heel inside the limit.
#[test]
fn full_dof_failure_energy_budget_and_outcome() {
    let mut previous: Option<(f64, f64, f64)> = None;
    let (mut e0, mut e1) = (None, 0.0);
    let (mut w_line, mut w_water) = (0.0, 0.0);
    let mut dt = 0.0;
    let run = run_failure_scenario(|run| {
        dt = run.world.dt_s();
        let (state, _) = run.world.state_and_offsets();
        assert!(state.iter().all(|v| v.is_finite()), "non-finite state at t = {}", run.world.time_s());
        let now = ship_energy_and_powers(run);
        if let Some(prev) = previous {
            w_line += 0.5 * dt * (prev.1 + now.1);
            w_water += 0.5 * dt * (prev.2 + now.2);
        }
        e0.get_or_insert(now.0);
        e1 = now.0;
        previous = Some(now);
    });
    let lost = e0.expect("steps") - e1;
    assert!(lost > 0.9 * e0.expect("steps"), "the ship was not arrested: lost {lost} J of {:?}", e0);
    let work = -(w_line + w_water);
    assert!((lost - work).abs() < 0.01 * lost, "energy lost {lost:.4e} J, work of towline + water {work:.4e} J");
    // The line mostly steers: it holds the ship in the induced turn, whose drift makes the hull
    // dissipate most of the energy; its own work is a few per cent of it, and negative.
    assert!(w_line < -0.01 * lost, "the towline did not take energy out of the ship: {w_line:.4e} J");

    assert!(summary_number(&run, "time_to_1kn_s").is_finite(), "the ship never got below 1 kn");
    assert!(!summary_bool(&run, "line_broken"));
    let VesselModel::Tug(tug) = &run.world.vessels()[1].model else { panic!("vessel 1 is the tug") };
    let heel_limit = tug.particulars.heel_limit_rad.to_degrees();
    let heel = summary_number(&run, "max_tug_heel_deg");
    assert!(heel < heel_limit, "tug heel {heel}° beyond its limit {heel_limit}°");
    // The winch went back on the brake once the braking pull was established: the tug is still
    // well astern of the ship, not hove in under its stern as the pull eased off.
    let line = &run.world.towlines()[0];
    assert!(line.length_m() > 0.5 * 80.0, "line hove in to {} m", line.length_m());
    assert!(run.world.line_states()[0].span_m > 0.5 * 80.0, "tug {} m from the ship's towing point", run.world.line_states()[0].span_m);
}

/// A towline break mid-manoeuvre leaves the tanker coasting: from the break on no line force
/// acts on it, and it carries more speed than when the line holds.
#[test]
fn towline_break_mid_manoeuvre_leaves_the_tanker_coasting() {
    let break_at_s = 400.0;
    let compare_at_s = 700.0;
    let speed = |run: &Run| run.world.vessel_state(0)[6].hypot(run.world.vessel_state(0)[7]);
    let mut intact_speed = f64::NAN;
    run_failure_scenario(|run| {
        if (run.world.time_s() - compare_at_s).abs() < 0.5 * run.world.dt_s() {
            intact_speed = speed(run);
        }
    });
    let mut broken_speed = f64::NAN;
    let mut sent = false;
    let run = run_failure_scenario(|run| {
        let t = run.world.time_s();
        if !sent && t >= break_at_s {
            let at = run.world.step_index();
            run.world.submit(at, Command::Fail { fault: Fault::TowlineBreak { line: "towline".into() } });
            sent = true;
        }
        if t > break_at_s + 1.0 {
            assert!(run.world.towlines()[0].broken);
            assert!(run.world.external_forces(0).iter().all(|f| *f == 0.0), "line force on the ship after the break at t = {t}");
        }
        if (t - compare_at_s).abs() < 0.5 * run.world.dt_s() {
            broken_speed = speed(run);
        }
    });
    assert!(summary_bool(&run, "line_broken"));
    assert!(broken_speed > intact_speed + 0.2, "coasting {broken_speed} m/s, escorted {intact_speed} m/s");
}

/// Bad rig input: a speed outside the tug's means (beyond its free-running speed, or not
/// positive) and a line shorter than the height between the towing points are clear errors.
#[test]
fn bad_rig_input_gives_clear_errors() {
    for speed in [25.0, 0.0, -3.0, f64::NAN] {
        let e = rig_at(speed, None).expect_err("speed outside the tug's means").to_string();
        assert!(e.contains("outside the tug's means") && e.contains("kn"), "{e}");
    }
    let e = rig_at(10.0, Some(2.0)).expect_err("line too short").to_string();
    assert!(e.contains("shorter than the height between the towing points"), "{e}");
    let e = rig_from_files(
        &asset("vessels/tugs/rastar_3200w.toml"),
        &asset("vessels/tugs/rastar_3200w.toml"),
        &asset("towlines/hmpe_80mm.toml"),
        10.0,
        None,
    )
    .expect_err("a tug as the ship")
    .to_string();
    assert!(e.contains("not a ship to escort"), "{e}");
    // An empty sweep yields no points rather than an error inside the solver (the command line
    // refuses it before: see tests/integration of the binary).
    assert!(direct_polar(&rig(), &PolarSpec { azimuths_deg: vec![], propeller_rpms: vec![150.0] }, &mut |_, _| {}).is_empty());
}
