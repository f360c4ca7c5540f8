//! The escort tug: derived hull constants against the reference, drift symmetry and continuity,
//! propulsion chain (governor, azimuth), trials, bad input.

use tugsim_sim::scenario::read_vessel_file;
use tugsim_sim::trials;
use tugsim_sim::tug::Tug;
use tugsim_sim::vessel::VesselModel;

use crate::common::asset;

pub fn load_tug(rel: &str) -> Tug {
    match read_vessel_file(&asset(rel)).expect("tug file") {
        VesselModel::Tug(t) => *t,
        VesselModel::Tanker(_) => panic!("not a tug"),
    }
}

fn close(what: &str, got: f64, expected: f64, rel: f64) {
    assert!((got / expected - 1.0).abs() < rel, "{what}: {got:.4e} vs reference {expected:.4e}");
}

/// The generic tug reproduces the derived constants of the modelling reference (models.md §8.2:
/// strip integrals of the default tables, 40 strips here).
#[test]
fn generic_tug_matches_the_reference_constants() {
    let t = load_tug("vessels/tugs/generic_escort_tug.toml");
    let ma = &t.body.m_a;
    let m = t.body.mass.mass_kg;
    close("mass", m, 9.066e5, 0.002);
    close("m11", ma[0][0], 9.07e4, 0.005);
    close("m22", ma[1][1], 8.36e5, 0.02);
    close("m26", ma[1][5], 2.11e6, 0.03);
    close("m66", ma[5][5], 4.37e7, 0.02);
    close("m24", ma[1][3], -1.64e6, 0.02);
    close("m46", ma[3][5], -5.57e6, 0.03);
    close("m44", ma[3][3], 5.13e6, 0.02);
    close("A33", ma[2][2], 1.57e6, 0.02);
    close("A35", ma[2][4], 2.13e6, 0.05);
    close("A55", ma[4][4], 9.58e7, 0.02);
    close("m_max", t.hull.m_max, 5.416e4, 0.002);
    close("M_e0 ahead", t.hull.ahead.me0, 1.450e6, 0.02);
    close("M_e1 ahead", t.hull.ahead.me1, -2.568e6, 0.03);
    close("M_e0 astern", t.hull.astern.me0, 1.038e6, 0.02);
    close("M_e1 astern", t.hull.astern.me1, 4.676e6, 0.03);
    let r = &t.body.restoring;
    close("G33", r.g33_n_m, 3.41e6, 0.01);
    close("G35", r.g35_n, 3.09e6, 0.03);
    close("G44", r.g44_nm(), 1.94e7, 0.02);
    close("G55", r.g55_nm, 2.10e8, 0.02);
    close("GM_T", r.gm_t_m, 2.18, 0.02);
    // Natural periods (check values T3 5.4 s, T4 6.8 s, T5 5.3 s).
    let mt = t.body.total_mass_matrix();
    let tau = std::f64::consts::TAU;
    close("T3", tau * (mt[2][2] / r.g33_n_m).sqrt(), 5.4, 0.03);
    close("T4", tau * (mt[3][3] / r.g44_nm()).sqrt(), 6.8, 0.03);
    close("T5", tau * (mt[4][4] / r.g55_nm).sqrt(), 5.3, 0.03);
    // Deck-edge immersion from the sections (tug::gz): with the flare to the moulded beam (12.8 m)
    // the deck edge is at half the moulded beam, so the angle is near atan(1.4/6.4) = 12.3°, a little
    // below the reference's wall-sided atan(freeboard/(B_WL/2)) = 12.6°.
    let de = t.particulars.deck_edge_rad.to_degrees();
    close("deck edge", de, (1.4f64 / 6.4).atan().to_degrees(), 0.02);
    assert!(de < 12.6, "deck edge {de}° beyond the wall-sided value");
}

/// Correction 0.1.3: at r = 0 the lift acts at x_cp = M_e0/m_max − L/2, forward of midship near
/// the forward end of the skeg (the skeg ends at x = +13.0 m).
#[test]
fn lift_centre_of_pressure_is_near_the_forward_skeg() {
    let t = load_tug("vessels/tugs/generic_escort_tug.toml");
    let f = t.hull.forces(5.0, -0.5, 0.0, 0.0);
    let x_cp = f.lift[1] / f.lift[0];
    let expected = t.hull.ahead.me0 / t.hull.m_max - 0.5 * t.hull.length_m;
    assert!((x_cp - expected).abs() < 1e-9 * expected.abs(), "{x_cp} vs {expected}");
    assert!(x_cp > 8.0 && x_cp < 14.0, "centre of pressure {x_cp} m");
    // At 30° drift the total side force still acts well forward of midship.
    let b = 30f64.to_radians();
    let f = t.hull.forces(5.0 * b.cos(), -5.0 * b.sin(), 0.0, 0.0);
    assert!(f.total[5] / f.total[1] > 3.0, "x_cp at 30°: {}", f.total[5] / f.total[1]);
}

#[test]
fn hull_force_is_symmetric_in_drift() {
    let t = load_tug("vessels/tugs/rastar_3200w.toml");
    for b in [5.0f64, 30.0, 60.0, 90.0, 120.0, 175.0] {
        let br = b.to_radians();
        let (u, v, r) = (5.0 * br.cos(), -5.0 * br.sin(), 0.01);
        let p = t.hull.forces(u, v, r, 0.0);
        let m = t.hull.forces(u, -v, -r, 0.0);
        assert!((p.total[0] - m.total[0]).abs() < 1e-9 * p.total[0].abs().max(1.0), "X at {b}°");
        for i in [1, 3, 5] {
            assert!((p.total[i] + m.total[i]).abs() < 1e-9 * p.total[i].abs().max(1.0), "dof {i} at {b}°");
        }
    }
}

#[test]
fn beam_on_side_force_is_the_cross_flow_integral() {
    let t = load_tug("vessels/tugs/rastar_3200w.toml");
    let v = -3.0;
    let f = t.hull.forces(0.0, v, 0.0, 0.0);
    let s = &t.hull.strips;
    let expected: f64 = (0..s.x.len()).map(|i| -0.5 * 1025.0 * t.hull.cd[i] * s.lateral_draught[i] * v.abs() * v * s.dx).sum();
    assert_eq!(f.lift[0], 0.0);
    assert!((f.total[1] - expected).abs() < 1e-9 * expected.abs(), "{} vs {expected}", f.total[1]);
    assert!(f.total[0].abs() < 1e-9, "no surge force in pure sway");
}

#[test]
fn straight_ahead_leaves_only_resistance() {
    let t = load_tug("vessels/tugs/rastar_3200w.toml");
    let f = t.hull.forces(5.0, 0.0, 0.0, 0.0);
    assert!(f.total[1] == 0.0 && f.total[3] == 0.0 && f.total[5] == 0.0, "{:?}", f.total);
    assert!(f.total[0] < 0.0 && (f.total[0] - t.hull.resistance_n(5.0)).abs() < 1e-9);
}

/// No discontinuity anywhere in 0–180°: over a 0.01° scan no step exceeds a few times its neighbours.
#[test]
fn hull_force_is_continuous_over_the_drift_range() {
    let t = load_tug("vessels/tugs/rastar_3200w.toml");
    let pts = trials::drift_trial(&t, 5.0, &(0..=18_000).map(|i| f64::from(i) * 0.01).collect::<Vec<_>>());
    let scale_y = pts.iter().map(|p| p.y_n.abs()).fold(0.0, f64::max);
    let scale_n = pts.iter().map(|p| p.n_nm.abs()).fold(0.0, f64::max);
    for w in pts.windows(2) {
        assert!((w[1].y_n - w[0].y_n).abs() < 2e-3 * scale_y, "Y jumps at {}°", w[0].drift_deg);
        assert!((w[1].n_nm - w[0].n_nm).abs() < 2e-3 * scale_n, "N jumps at {}°", w[0].drift_deg);
        assert!((w[1].x_n - w[0].x_n).abs() < 2e-3 * scale_y, "X jumps at {}°", w[0].drift_deg);
    }
}

/// Appendix B: mirroring the hull fore and aft and reversing (u, r) keeps Y and reverses N.
#[test]
fn fore_aft_mirror_of_the_slender_body_lift() {
    use tugsim_sim::tug::geometry::{HullGeometry, Table1d};
    use tugsim_sim::tug::hull::{CrossFlowTable, HeelDerivatives, Resistance, TugHull};
    let t = load_tug("vessels/tugs/generic_escort_tug.toml");
    let l = t.hull.length_m;
    let table = |xs: &[f64], ys: &[f64]| Table1d::new(xs.to_vec(), ys.to_vec()).expect("table");
    let mirror = |xs: &[f64], ys: &[f64]| {
        let mx: Vec<f64> = xs.iter().rev().map(|x| -x).collect();
        let my: Vec<f64> = ys.iter().rev().copied().collect();
        Table1d::new(mx, my).expect("table")
    };
    let dx = [-0.5, -0.36, -0.2, -0.07, 0.26, 0.39, 0.5].map(|v| v * l);
    let dy = [1.4, 2.8, 3.8, 4.0, 4.0, 3.4, 2.0];
    let bx = [-0.5, -0.36, -0.13, 0.13, 0.33, 0.43, 0.5].map(|v| v * l);
    let by = [10.0, 11.9, 12.5, 12.5, 10.6, 7.5, 1.9];
    let sx = [-0.5, 0.07, 0.07, 0.26, 0.43, 0.5].map(|v| v * l);
    let sy = [0.0, 0.0, 1.8, 1.8, 0.0, 0.0];
    let cross = CrossFlowTable { table: table(&[0.01, 4.0], &[1.9, 0.56]) };
    let res = t.hull.resistance.clone();
    let build = |g: HullGeometry| TugHull::new(&g, 1025.0, 1.0, &cross, res.clone() as Resistance, false, HeelDerivatives::default());
    let a = build(HullGeometry { length_m: l, draught: table(&dx, &dy), beam: table(&bx, &by), skeg: table(&sx, &sy), strips: 40 });
    let b = build(HullGeometry { length_m: l, draught: mirror(&dx, &dy), beam: mirror(&bx, &by), skeg: mirror(&sx, &sy), strips: 40 });
    let (u, v, r) = (4.0, -1.0, 0.03);
    let fa = a.forces(u, v, r, 0.0);
    let fb = b.forces(-u, v, -r, 0.0);
    assert!((fa.lift[0] - fb.lift[0]).abs() < 1e-9 * fa.lift[0].abs(), "Y {} vs {}", fa.lift[0], fb.lift[0]);
    assert!((fa.lift[1] + fb.lift[1]).abs() < 1e-9 * fa.lift[1].abs(), "N {} vs {}", fa.lift[1], fb.lift[1]);
}

#[test]
fn bollard_pull_is_the_thrust_balance_of_the_matched_plant() {
    let t = load_tug("vessels/tugs/generic_escort_tug.toml");
    let b = trials::bollard_pull(&t).expect("trial");
    // Engine at rated speed (matched gear), full fuel.
    assert!((b.engine_rpm / 1800.0 - 1.0).abs() < 0.01, "engine {} rpm", b.engine_rpm);
    // Brake power equals rated power within the governor's steady error.
    assert!((b.brake_power_w / (2.0 * 2525e3) - 1.0).abs() < 0.02, "brake power {}", b.brake_power_w);
    // Pull from the Ka polynomial at J = 0: 2·(1 − t0)·K_T0·ρ n² D⁴ with n the steady propeller speed.
    let n = b.propeller_rpm / 60.0;
    let expected = 2.0 * 0.92 * 0.5257 * 1025.0 * n * n * 2.8f64.powi(4);
    assert!((b.pull_n / expected - 1.0).abs() < 1e-3, "pull {} vs {expected}", b.pull_n);
    let tonnes = b.pull_n / 9806.65;
    assert!(tonnes > 60.0 && tonnes < 100.0, "bollard pull {tonnes} t");
}

#[test]
fn free_running_speed_is_the_surge_balance() {
    let t = load_tug("vessels/tugs/rastar_3200w.toml");
    let s = trials::speed_trial(&t).expect("trial");
    let kn = s.speed_m_s / 0.514_444;
    assert!(kn > 10.0 && kn < 16.0, "speed {kn} kn");
}

/// Clutch-in at full set-point: the engine speed dips, recovers without passing the high-idle
/// (overspeed) limit, and settles where engine and propeller torques balance.
#[test]
fn governor_recovers_from_a_clutch_in_load_step() {
    use tugsim_sim::command::Command;
    use tugsim_sim::tug::asd::{ENGINE, SHAFT};
    use tugsim_sim::vessel::Vessel;
    use tugsim_sim::world::{Motion, World};
    let mut t = load_tug("vessels/tugs/generic_escort_tug.toml");
    let mut x = vec![0.0; t.state_len()];
    let idle = t.units[0].engine.idle_rad_s;
    t.set_shaft_speed(&mut x, idle / t.units[0].shaft.gear_ratio, 0.0);
    let un = t.units[0].clone();
    let mut w = World::new(0.01, vec![(Vessel { name: "tug".into(), model: VesselModel::Tug(Box::new(t.clone())) }, x)]);
    w.set_motion(0, Motion::Prescribed);
    w.submit(0, Command::SetClutch { vessel: "tug".into(), unit: 0, engaged: false });
    w.submit(0, Command::SetThrottle { vessel: "tug".into(), unit: 0, frac: 1.0 });
    let r = Tug::unit_range(0);
    for _ in 0..3000 {
        w.step().expect("step");
    }
    let free = w.vessel_state(0)[r.start + ENGINE];
    let rated = un.engine.rated_rad_s;
    assert!((free / rated - 1.0).abs() < 0.01, "declutched engine at {} of rated", free / rated);
    w.submit(w.step_index(), Command::SetClutch { vessel: "tug".into(), unit: 0, engaged: true });
    let (mut min, mut max) = (f64::INFINITY, 0.0_f64);
    for _ in 0..12_000 {
        w.step().expect("step");
        let e = w.vessel_state(0)[r.start + ENGINE];
        min = min.min(e);
        max = max.max(e);
    }
    assert!(min < 0.95 * rated, "no dip: min {} of rated", min / rated);
    assert!(max <= un.engine.high_idle_fraction * rated, "overspeed: {} of rated", max / rated);
    let xs = w.vessel_state(0).to_vec();
    let e = xs[r.start + ENGINE];
    assert!((e / rated - 1.0).abs() < 0.01, "recovered to {} of rated", e / rated);
    // Steady torque balance on the propeller shaft.
    let VesselModel::Tug(tw) = &w.vessels()[0].model else { panic!("tug") };
    let l = tw.loads(&xs, &[0.0; 6]);
    let sh = &un.shaft;
    let drive = sh.gear_ratio * sh.eta_gear * sh.eta_shaft * l.units[0].engine_torque_nm;
    let load = l.units[0].demanded_torque_nm + sh.viscous_nm_s * xs[r.start + SHAFT];
    assert!((drive / load - 1.0).abs() < 1e-3, "drive {drive} vs load {load}");
}

/// A 180° azimuth order takes 180°/slew-rate, give or take one time constant.
#[test]
fn azimuth_slew_takes_the_rate_limited_time() {
    use tugsim_sim::command::Command;
    use tugsim_sim::tug::asd::AZIMUTH;
    use tugsim_sim::vessel::Vessel;
    use tugsim_sim::world::{Motion, World};
    let t = load_tug("vessels/tugs/rastar_3200w.toml");
    let rate = t.units[0].azimuth.max_rate_rad_s;
    let tc = t.units[0].azimuth.time_constant_s;
    let x = vec![0.0; t.state_len()];
    let mut w = World::new(0.01, vec![(Vessel { name: "tug".into(), model: VesselModel::Tug(Box::new(t)) }, x)]);
    w.set_motion(0, Motion::Prescribed);
    w.submit(0, Command::SetAzimuth { vessel: "tug".into(), unit: 1, deg: 180.0 });
    let r = Tug::unit_range(1);
    let mut reached = None;
    for _ in 0..5000 {
        w.step().expect("step");
        if reached.is_none() && (std::f64::consts::PI - w.vessel_state(0)[r.start + AZIMUTH]).abs() < 1f64.to_radians() {
            reached = Some(w.time_s());
        }
    }
    let expected = std::f64::consts::PI / rate;
    let got = reached.expect("reached");
    assert!((got - expected).abs() <= tc, "{got} s vs {expected} ± {tc} s");
}

fn variant(name: &str, edit: impl Fn(String) -> String) -> std::path::PathBuf {
    let src = std::fs::read_to_string(asset("vessels/tugs/rastar_3200w.toml")).expect("read");
    let abs = asset("").display().to_string();
    let text = edit(src.replace("\"../../", &format!("\"{abs}/")));
    let dir = std::env::temp_dir().join(format!("tugsim-tug-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let p = dir.join("tug.toml");
    std::fs::write(&p, text).expect("write");
    p
}

fn expect_problem(p: &std::path::Path, field: &str, words: &str) {
    let err = read_vessel_file(p).expect_err("should fail");
    let text = err.to_string();
    assert!(text.contains(field) && text.contains(words), "expected {field} / {words} in:\n{text}");
    assert!(text.contains("tug.toml:"), "no file:line in {text}");
}

#[test]
fn impossible_tug_data_is_reported() {
    expect_problem(
        &variant("neg", |s| s.replace("canoe_draught_m = 4.000", "canoe_draught_m = -4.0")),
        "principal.canoe_draught_m",
        "must be in [0.2, 20]",
    );
    expect_problem(
        &variant("prop", |s| s.replace("diameter_m = 3.00", "diameter_m = 6.00")),
        "position_m",
        "deeper than the maximum draught",
    );
    expect_problem(
        &variant("engine", |s| {
            let a = s.find("[engine]").expect("engine");
            let b = s.find("[limits]").expect("limits");
            format!("{}{}", &s[..a], &s[b..])
        }),
        "engine",
        "missing",
    );
    expect_problem(&variant("kg", |s| s.replace("kg_m = 4.750", "kg_m = 9.0")), "mass.kg_m", "unstable");
}
