//! The KVLCC2 tanker: MMG checks, straight-run balance, symmetry, roll decay, determinism.

use tugsim_sim::run::Run;
use tugsim_sim::scenario::read_scenario;
use tugsim_sim::tanker::{PROPELLER, RUDDER, TANKER_STATES, Tanker};
use tugsim_sim::units::kn_to_m_s;
use tugsim_sim::vessel::{Vessel, VesselModel};
use tugsim_sim::world::World;

use crate::common::{asset, load_tanker};

fn state(u: f64, v: f64, r: f64, n: f64) -> [f64; TANKER_STATES] {
    let mut x = [0.0; TANKER_STATES];
    x[6] = u;
    x[7] = v;
    x[11] = r;
    x[PROPELLER] = n;
    x
}

/// Appendix B: at v = r = 0 and δ = 0 the MMG sway and yaw forces vanish (the model is then
/// laterally symmetric, except the propeller torque's roll reaction).
#[test]
fn straight_motion_has_no_lateral_force() {
    let t = load_tanker("vessels/kvlcc2.toml");
    let l = t.loads(&state(7.0, 0.0, 0.0, 1.5), &[0.0; 6]);
    assert!(l.total[1].abs() < 1e-6 * l.total[0].abs().max(1.0), "Y = {}", l.total[1]);
    assert!(l.total[5].abs() < 1e-6 * l.total[0].abs().max(1.0), "N = {}", l.total[5]);
    assert!(l.propeller.open_water.thrust_n > 0.0);
}

/// Appendix B: the wake factor is 1 − w_P0 at β_P = 0 and tends to (1 − w_P0)·C2 at large |β_P|.
#[test]
fn wake_factor_limits() {
    let t = load_tanker("vessels/kvlcc2.toml");
    let p = &t.propulsion;
    assert!((p.one_minus_wake(5.0, 0.0, 0.0) - 0.6).abs() < 1e-12);
    // Large drift to starboard turn side (β_P > 0: v < 0) and to the other side.
    let big_pos = p.one_minus_wake(0.5, -5.0, 0.0);
    let big_neg = p.one_minus_wake(0.5, 5.0, 0.0);
    assert!((big_pos - 0.6 * 1.6).abs() < 0.6 * 0.6 * (-2.0f64 * 1.47).exp() + 1e-9, "{big_pos}");
    assert!((big_neg - 0.6 * 1.1).abs() < 0.6 * 0.1 * (-2.0f64 * 1.47).exp() + 1e-9, "{big_neg}");
}

/// The low-speed/large-drift blend is continuous across its thresholds.
#[test]
fn hull_blend_is_continuous() {
    let t = load_tanker("vessels/kvlcc2.toml");
    let h = &t.hull;
    let scale = 0.5 * 1025.0 * 320.0 * 20.8;
    for &(u, v) in &[
        (0.5, 0.0),
        (1.3, 0.0),
        (2.0 * 30f64.to_radians().cos(), -2.0 * 30f64.to_radians().sin()),
        (2.0 * 60f64.to_radians().cos(), 2.0 * 60f64.to_radians().sin()),
    ] {
        let a = h.forces(u * (1.0 - 1e-7), v * (1.0 - 1e-7), 0.001);
        let b = h.forces(u * (1.0 + 1e-7), v * (1.0 + 1e-7), 0.001);
        assert!((a.y_n - b.y_n).abs() < 1e-4 * scale, "Y jumps at ({u}, {v})");
        assert!((a.x_n - b.x_n).abs() < 1e-4 * scale, "X jumps at ({u}, {v})");
    }
}

fn tanker_world(t: Tanker, u: f64, n: f64, dt: f64) -> World {
    let mut t = t;
    t.rps_cmd = n;
    let x = state(u, 0.0, 0.0, n).to_vec();
    World::new(dt, vec![(Vessel { name: "tanker".into(), model: VesselModel::Tanker(Box::new(t)) }, x)])
}

/// The self-propulsion rps holds the speed: a straight run stays at the approach speed.
#[test]
fn self_propulsion_point_holds_the_speed() {
    let t = load_tanker("vessels/kvlcc2.toml");
    let u0 = kn_to_m_s(15.5);
    let n = t.self_propulsion_rps(u0, 0.0).expect("balance");
    assert!(t.straight_run_surge_force(u0, n).abs() < 1.0, "residual surge force");
    let t_q = -t.loads(&state(u0, 0.0, 0.0, n), &[0.0; 6]).propeller.open_water.torque_nm;
    let g44 = t.body.restoring.g44_nm();
    let mut w = tanker_world(t, u0, n, 0.05);
    // 1500 s: long enough for the lightly damped roll transient to die out.
    for _ in 0..30_000 {
        w.step().expect("step");
    }
    let x = w.vessel_state(0);
    assert!((x[6] - u0).abs() < 1e-6 * u0, "u drifted to {}", x[6]);
    // The right-handed screw's torque heels the ship slightly (K_P = −Q); through the roll–sway
    // coupling of M_RB this gives a trace of sway, which the course-unstable KVLCC2 (rudder fixed
    // at 0°) amplifies only slowly.
    let heel_expected = t_q / g44;
    assert!((x[3] - heel_expected).abs() < 0.05 * heel_expected.abs(), "heel {} vs Q/G44 {heel_expected}", x[3]);
    assert!(x[7].abs() < 1e-3 * u0 && x[11].abs() < 1e-5, "lateral motion v = {}, r = {}", x[7], x[11]);
}

/// Starting slower with a fixed rps, the ship accelerates to the speed where the surge forces
/// balance (found independently by bisection on the force function).
#[test]
fn steady_speed_equals_the_surge_force_balance() {
    let t = load_tanker("vessels/kvlcc2_l7.toml");
    let n = 12.0;
    let (mut lo, mut hi) = (0.1, 3.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if t.straight_run_surge_force(mid, n) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let u_balance = 0.5 * (lo + hi);
    let mut w = tanker_world(t, 0.7 * u_balance, n, 0.01);
    for _ in 0..60_000 {
        w.step().expect("step");
    }
    let u = w.vessel_state(0)[6];
    assert!((u / u_balance - 1.0).abs() < 1e-4, "steady {u} vs balance {u_balance}");
}

fn turn(rudder_deg: f64, symmetric: bool) -> (f64, f64, Vec<[f64; 2]>) {
    let mut t = load_tanker("vessels/kvlcc2_l7.toml");
    if symmetric {
        let g = 0.5 * (t.rudder.gamma_plus + t.rudder.gamma_minus);
        t.rudder.gamma_plus = g;
        t.rudder.gamma_minus = g;
        let c2 = 0.5 * (t.propulsion.wake_c2_plus + t.propulsion.wake_c2_minus);
        t.propulsion.wake_c2_plus = c2;
        t.propulsion.wake_c2_minus = c2;
        t.propulsion.rotation_sign = 0.0;
    }
    let u0 = 1.179;
    let n = t.self_propulsion_rps(u0, 0.0).expect("balance");
    let mut w = tanker_world(t, u0, n, 0.005);
    w.submit(0, tugsim_sim::command::Command::SetRudder { vessel: "tanker".into(), deg: rudder_deg });
    let mut track = Vec::new();
    for i in 0..16_000 {
        w.step().expect("step");
        if i % 400 == 0 {
            let x = w.vessel_state(0);
            track.push([x[0], x[1]]);
        }
    }
    let x = w.vessel_state(0);
    (x[5], x[RUDDER], track)
}

/// With the model's own asymmetries neutralised (γ_R±, C2±, propeller torque reaction), port and
/// starboard turns are exact mirror images.
#[test]
fn symmetric_model_turns_mirror_exactly() {
    let (psi_s, d_s, track_s) = turn(35.0, true);
    let (psi_p, d_p, track_p) = turn(-35.0, true);
    assert!((psi_s + psi_p).abs() < 1e-9 * psi_s.abs(), "heading {psi_s} vs {psi_p}");
    assert!((d_s + d_p).abs() < 1e-12);
    for (a, b) in track_s.iter().zip(&track_p) {
        assert!((a[0] - b[0]).abs() < 1e-7 && (a[1] + b[1]).abs() < 1e-7, "{a:?} vs {b:?}");
    }
}

/// The MMG model itself is asymmetric through γ_R (0.640 / 0.395), the wake's C2 (1.6 / 1.1) and
/// the right-handed propeller's torque reaction in roll; the turns then differ, but by little.
#[test]
fn port_and_starboard_turns_agree_within_the_model_asymmetry() {
    let (psi_s, _, track_s) = turn(35.0, false);
    let (psi_p, _, track_p) = turn(-35.0, false);
    assert!((psi_s + psi_p).abs() > 1e-6, "the full model should not be exactly symmetric");
    assert!((psi_s + psi_p).abs() < 0.05 * psi_s.abs(), "heading {psi_s} vs {psi_p}");
    let reach = |t: &[[f64; 2]]| t.iter().map(|p| p[1].abs()).fold(0.0, f64::max);
    let (a, b) = (reach(&track_s), reach(&track_p));
    assert!((a / b - 1.0).abs() < 0.03, "transfer extent {a} vs {b}");
}

/// Roll decay at zero speed: the period equals 2π√(M_eff/G44), with M_eff the roll inertia
/// (rigid + added) reduced over the free surge, sway and yaw motions, corrected for the measured
/// damping ratio.
#[test]
fn roll_decay_period_matches_the_closed_form() {
    let scenario = read_scenario(&asset("scenarios/kvlcc2_roll_decay.toml")).expect("scenario");
    let mut run = Run::new(&scenario).expect("run");
    while !run.done() {
        run.step().expect("step");
    }
    let summary = run.summary();
    let get = |k: &str| match summary.iter().find(|(n, _)| n == k).map(|(_, v)| v.clone()) {
        Some(tugsim_sim::manoeuvre::SummaryValue::Number(x)) => x,
        other => panic!("{k}: {other:?}"),
    };
    let period = get("roll_period_s");
    let zeta = get("roll_damping_ratio");
    let t = load_tanker("vessels/kvlcc2.toml");
    let m = t.body.total_mass_matrix();
    // Schur complement of the free DOFs (surge 0, sway 1, yaw 5) on roll (3).
    let f = [0usize, 1, 5];
    let mut a = [[0.0; 3]; 3];
    let mut b = [0.0; 3];
    for (i, &fi) in f.iter().enumerate() {
        for (j, &fj) in f.iter().enumerate() {
            a[i][j] = m[fi][fj];
        }
        b[i] = m[fi][3];
    }
    // Solve a·y = b (3×3, Cramer).
    let det3 = |a: &[[f64; 3]; 3]| {
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    };
    let d = det3(&a);
    let mut y = [0.0; 3];
    for k in 0..3 {
        let mut ak = a;
        for r in 0..3 {
            ak[r][k] = b[r];
        }
        y[k] = det3(&ak) / d;
    }
    let m_eff = m[3][3] - (0..3).map(|i| b[i] * y[i]).sum::<f64>();
    let tn = std::f64::consts::TAU * (m_eff / t.body.restoring.g44_nm()).sqrt();
    let expected = tn / (1.0 - zeta * zeta).sqrt();
    assert!((period / expected - 1.0).abs() < 0.01, "roll period {period} s vs closed form {expected} s (ζ = {zeta})");
    assert!(zeta > 0.002 && zeta < 0.1, "Ikeda damping ratio {zeta}");
}

/// Two runs of one scenario give bit-identical outputs.
#[test]
fn runs_are_deterministic() {
    let scenario = read_scenario(&asset("scenarios/kvlcc2_zigzag_10_10.toml")).expect("scenario");
    let trace = || {
        let mut run = Run::new(&scenario).expect("run");
        let mut out = Vec::new();
        let mut v = Vec::new();
        for _ in 0..20_000 {
            run.step().expect("step");
            if run.output_due() {
                run.world.channel_values(&mut v);
                out.extend(v.iter().map(|x| x.to_bits()));
            }
        }
        out
    };
    assert_eq!(trace(), trace());
}
