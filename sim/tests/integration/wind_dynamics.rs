//! A steady wind (`[environment] wind`, `set_wind`) in the dynamics: the loads of Blendermann's
//! coefficients (`wind.rs`) on each vessel's windage, for the relative wind over the ground; and
//! the two closed forms: a stopped tanker's leeway speed in a beam wind, a tug's heel.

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

/// Steps `run` to `t_s` with vessel 0 restrained in yaw (heading and yaw rate zero: the
/// restraint of a captive test) and in the `held` body velocities (indices into ν). The restraint
/// acts as an impulse after every step, in the held DOFs only: J solves (M⁻¹)_HH·J = −ν_H and
/// ν += M⁻¹·J (M = M_RB + M_A), so the free DOFs move as under a restraint force. (Zeroing the
/// held velocities alone would leave the free DOFs the mass coupling of the unrestrained
/// acceleration: through m·x_G the tanker's unbalanced yaw moment would push her sideways, and
/// through m·z_G the tug's unbalanced side force would heel her.)
fn run_held(run: &mut Run, t_s: f64, held: &[usize]) {
    use tugsim_sim::vessel::VesselModel;
    let m_inv = match &run.world.vessels()[0].model {
        VesselModel::Tanker(t) => t.body.m_inv,
        VesselModel::Tug(t) => t.body.m_inv,
    };
    let mut dofs = vec![5];
    dofs.extend_from_slice(held);
    let n = dofs.len();
    while run.world.time_s() < t_s - 1e-9 {
        run.step().expect("step");
        let (_, x) = run.world.vessel_mut(0);
        // Gaussian elimination on the n × n system (n ≤ 4).
        let mut a: Vec<Vec<f64>> = dofs.iter().map(|&i| dofs.iter().map(|&j| m_inv[i][j]).chain([-x[6 + i]]).collect()).collect();
        for c in 0..n {
            let p = (c..n).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs())).expect("pivot");
            a.swap(c, p);
            let pivot = a[c].clone();
            for (r, row) in a.iter_mut().enumerate() {
                if r != c {
                    let f = row[c] / pivot[c];
                    for (v, pv) in row.iter_mut().zip(&pivot).skip(c) {
                        *v -= f * pv;
                    }
                }
            }
        }
        let impulse: Vec<f64> = (0..n).map(|r| a[r][n] / a[r][r]).collect();
        for k in 0..6 {
            x[6 + k] += dofs.iter().zip(&impulse).map(|(&j, im)| m_inv[k][j] * im).sum::<f64>();
        }
        x[5] = 0.0;
    }
}

/// Runs as [`run_held`] to `t_s`, then on for `window_s` more; the mean, the least and the most
/// heel over that window [rad] (the tug's roll is lightly damped at rest: the mean over a window
/// of many roll periods is the equilibrium, the spread what is left of the oscillation).
fn heel_over_window(run: &mut Run, t_s: f64, window_s: f64, held: &[usize]) -> (f64, f64, f64) {
    run_held(run, t_s, held);
    let (mut sum, mut n, mut lo, mut hi) = (0.0, 0usize, f64::INFINITY, f64::NEG_INFINITY);
    while run.world.time_s() < t_s + window_s - 1e-9 {
        let next = run.world.time_s() + run.world.dt_s();
        run_held(run, next, held);
        let phi = run.world.vessel_state(0)[3];
        sum += phi;
        n += 1;
        lo = lo.min(phi);
        hi = hi.max(phi);
    }
    (sum / n as f64, lo, hi)
}

#[test]
fn a_stopped_tanker_drifts_to_leeward_where_the_beam_wind_s_side_force_meets_the_sway_drag() {
    // KVLCC2 stopped (propeller 0 rpm, rudder amidships), 40 kn beam wind from starboard, held in
    // yaw (the wind's centre of pressure lies 30.5 m aft of midships and the hull's Munk moment
    // would turn her: the closed form is for a pure beam drift). At u = 0 the drift is 90°, where
    // the hull model is the cross-flow model alone (`tanker/hull.rs`, the MMG weight 0 beyond
    // 60°): Y_H = ½ρLd·U·Y'_v·v − ½ρd·C_D·L·|v|v = −½ρLd·(C_D − Y'_v)·|v|v. The stopped rudder
    // sees v_R = γ_R·U·β = γ_R·(π/2)·|v| with no axial inflow (u_P = 0, T = 0), an angle of
    // attack of 90°, beyond stall: F_N = ½ρA_R·v_R²·f_α·sin α_stall, Y_R = (1 + a_H)·F_N against
    // the drift (`tanker/rudder.rs`). The relative wind stays abeam at V − s, so
    // ½ρ_a·CD_t·A_L·(V − s)² = k·s², k = ½ρLd(C_D − Y'_v) + ½ρA_R(γ_R π/2)² f_α sin α_stall (1 + a_H),
    // s = V·√k_w/(√k_w + √k).
    use std::f64::consts::FRAC_PI_2;
    use tugsim_sim::vessel::VesselModel;
    let ship = "vessels/kvlcc2.toml";
    let v_wind = kn_to_m_s(40.0);
    let mut run = world(ship, 0.0, "[environment]\nwind = { speed_kn = 40.0, from_deg = 90.0 }", "drift");
    let VesselModel::Tanker(t) = &run.world.vessels()[0].model else { panic!("the KVLCC2 is a tanker") };
    let (h, rd) = (&t.hull, &t.rudder);
    let k_hull = 0.5 * h.rho * h.lpp_m * h.draught_m * (h.low_speed.cross_flow_cd - h.derivatives.y_v);
    // Drifting to port (v < 0): β = atan2(−v, u) = +90°, U·β > 0, the γ_R of β_R > 0.
    let k_rudder = 0.5 * rd.rho * rd.area_m2 * (rd.gamma_plus * FRAC_PI_2).powi(2) * rd.f_alpha * rd.stall_rad.sin() * (1.0 + rd.a_h);
    let k_wind = windage(ship).loads(1.0, FRAC_PI_2).y_n.abs();
    let closed = v_wind * k_wind.sqrt() / (k_wind.sqrt() + (k_hull + k_rudder).sqrt());
    run_held(&mut run, 2500.0, &[]);
    let x = run.world.vessel_state(0).to_vec();
    let drift = -x[7];
    println!(
        "KVLCC2 in a 40 kn beam wind: drift {drift:.5} m/s simulated, {closed:.5} m/s closed form ({:+.3} %); k_hull {k_hull:.4e}, k_rudder {k_rudder:.4e}, k_wind {k_wind:.1} N/(m/s)², heel {:.4}°",
        100.0 * (drift / closed - 1.0),
        x[3].to_degrees()
    );
    assert!(drift > 0.0 && (drift / closed - 1.0).abs() < 0.02, "drift {drift} m/s against the closed form {closed} m/s");
    // Steady: no surge, the sway settled (the change over the last 100 s is below 0.1 %).
    assert!(x[6].abs() < 1e-3 * drift, "u = {}", x[6]);
    let before = drift;
    run_held(&mut run, 2600.0, &[]);
    assert!((-run.world.vessel_state(0)[7] / before - 1.0).abs() < 1e-3, "not yet steady");
}

#[test]
fn a_beam_wind_heels_a_tug_to_the_angle_of_its_heeling_moment_over_the_roll_stiffness() {
    // The RAstar 3200-W stopped, both drives declutched (no thrust, no torque), a 40 kn beam
    // wind from starboard. The restoring is W·GZ(φ) about CO (waterline), the curve's slope at
    // upright GM_T (`tug/gz.rs`), so the small-angle equilibrium is φ = K/(ρg∇·GM_T). The roll
    // is lightly damped at rest (the oscillation of the sudden wind decays by e in about 90 s):
    // 1200 s.
    //
    // Held in sway, surge and yaw (ν = 0 but roll, heave and pitch; the tug at a mooring at CO):
    // K is the wind's alone, Blendermann's K = κ·s_H·Y_w for the true wind (`wind.rs`).
    // Tolerance 1 % on the small-angle form: this tug's GZ rises above GM_T·φ in proportion to
    // the heel (its sections flare from the waterline up, so the immersing side widens at once:
    // GZ/(GM_T·φ) = 1 + 0.41·φ[rad], 0.45 % at 0.63°, asserted below from the curve itself), and
    // the heeled body plane sees the beam wind at V·cos φ (the loads at cos²φ, 10⁻⁴). The exact
    // balance W·GZ(φ) = K_w(φ) of the simulated heel is asserted to 10⁻³.
    //
    // Drifting (held in yaw, where the wind's centre of pressure and the skeg would turn her, and
    // in surge, where a few newtons of transients leave a creep of mm/s that would add the hull's
    // slender-body lift, 0.6 % of the side force at 4 mm/s, to the pure-sway drag): the
    // right K is the whole roll moment at the steady drift, the wind's plus the hull's cross-flow
    // force, which acts at the strips' mid-depth below CO (`tug/hull.rs`: K_HC = −Σ ½T_i·dY_i =
    // −z̄·Y_H), and in the steady drift Y_H = −Y_w, so K = Y_w(V − s)·(κ·s_H + z̄): the water's
    // push on the keel heels her further to leeward. s from ½ρ_a·CD_t·A_L·(V − s)² = k_H·s², k_H
    // and z̄ from the hull's own pure-sway forces (Y_H ∝ |v|v, K_H/Y_H independent of v).
    // Tolerance 1 %: the GZ curve's 0.6 % at this heel (as above), and the lateral plane
    // projected by cos φ (10⁻⁴). The drift itself within 0.5 % of its closed form.
    use std::f64::consts::FRAC_PI_2;
    use tugsim_sim::command::Command;
    use tugsim_sim::vessel::VesselModel;
    let tug_file = "vessels/tugs/rastar_3200w.toml";
    let v_wind = kn_to_m_s(40.0);
    let w = windage(tug_file);
    let env = "[environment]\nwind = { speed_kn = 40.0, from_deg = 90.0 }";
    let declutched = |tag: &str| {
        let mut run = world(tug_file, 0.0, env, tag);
        for unit in 0..2 {
            run.world.apply_now(Command::SetClutch { vessel: "v".into(), unit, engaged: false }).expect("declutch");
        }
        run
    };
    let mut held = declutched("heel-held");
    let VesselModel::Tug(tug) = &held.world.vessels()[0].model else { panic!("a tug") };
    let r = tug.body.restoring.clone();
    let stiffness = r.displacement_weight_n * r.gm_t_m;
    let pure_sway = tug.hull.forces(0.0, -1.0, 0.0, 0.0).total;
    let (k_h, z_bar) = (pure_sway[1].abs(), -pure_sway[3] / pure_sway[1]);
    let still = w.loads(v_wind, FRAC_PI_2);
    let closed_held = still.k_nm / stiffness;
    let (heel_held, lo, hi) = heel_over_window(&mut held, 1000.0, 200.0, &[0, 1]);
    let xh = held.world.vessel_state(0).to_vec();
    println!(
        "tug held, 40 kn beam wind: heel {:.4}° simulated (±{:.1e}° left of the roll), {:.4}° = K_w/(W·GM) ({:+.3} %); K_w {:.1} kN m, W·GM {:.4e} N m/rad",
        heel_held.to_degrees(),
        0.5 * (hi - lo).to_degrees(),
        closed_held.to_degrees(),
        100.0 * (heel_held / closed_held - 1.0),
        still.k_nm / 1e3,
        stiffness
    );
    assert!(heel_held < 0.0 && (heel_held / closed_held - 1.0).abs() < 0.01, "heel {heel_held} against {closed_held} rad");
    assert!(hi - lo < 0.01 * closed_held.abs(), "still rolling: {lo}–{hi} rad");
    assert!(xh[6].abs() + xh[7].abs() + xh[11].abs() < 1e-12, "not held: {:?}", &xh[6..12]);
    let linearity = r.righting_lever_m(closed_held) / (r.gm_t_m * closed_held);
    assert!((linearity - 1.0).abs() < 0.006, "GZ/(GM·φ) = {linearity} at {closed_held} rad");
    let balance = r.displacement_weight_n * r.righting_lever_m(heel_held) / held.world.wind_wrench(0)[3];
    assert!((balance - 1.0).abs() < 1e-3, "W·GZ(φ)/K_w = {balance}");

    let mut free = declutched("heel-free");
    let (heel_free, lo, hi) = heel_over_window(&mut free, 1000.0, 200.0, &[0]);
    let xf = free.world.vessel_state(0).to_vec();
    let k_w = w.loads(1.0, FRAC_PI_2).y_n.abs();
    let s = v_wind * k_w.sqrt() / (k_w.sqrt() + k_h.sqrt());
    let y_w = w.loads(v_wind - s, FRAC_PI_2).y_n;
    let k_total = y_w * (w.kind.kappa * w.lateral_centroid_height_m + z_bar);
    let closed_free = k_total / stiffness;
    println!(
        "tug drifting, 40 kn beam wind: drift {:.5} m/s ({s:.5} closed form), heel {:.4}° simulated (±{:.1e}°), {:.4}° closed form ({:+.3} %); z̄ {z_bar:.3} m, K wind {:.1} + hull {:.1} kN m",
        -xf[7],
        heel_free.to_degrees(),
        0.5 * (hi - lo).to_degrees(),
        closed_free.to_degrees(),
        100.0 * (heel_free / closed_free - 1.0),
        y_w * w.kind.kappa * w.lateral_centroid_height_m / 1e3,
        y_w * z_bar / 1e3
    );
    assert!((-xf[7] / s - 1.0).abs() < 0.005, "drift {} against {s}", -xf[7]);
    assert!(heel_free < heel_held, "drifting, the keel's drag heels her further: {heel_free} vs {heel_held}");
    assert!(hi - lo < 0.01 * closed_free.abs(), "still rolling: {lo}–{hi} rad");
    assert!((heel_free / closed_free - 1.0).abs() < 0.01, "heel {heel_free} against {closed_free} rad");
}
