//! The towline coupled to vessels: equilibrium against thrust, breaking, winch, lumped line.

use glam::DVec3;
use tugsim_sim::command::{Command, Fault, WinchAction};
use tugsim_sim::scenario::towline::read_towline_file;
use tugsim_sim::towline::coupling::{LineEnd, LineModel, Towline};
use tugsim_sim::towline::lumped::LumpedLine;
use tugsim_sim::towline::winch::{Winch, WinchParams};
use tugsim_sim::tug::Tug;
use tugsim_sim::vessel::{Vessel, VesselModel};
use tugsim_sim::world::{Motion, World};

use crate::common::asset;
use crate::tug::load_tug;

fn hmpe() -> tugsim_sim::towline::properties::LineProperties {
    read_towline_file(&asset("towlines/hmpe_80mm.toml")).expect("line")
}

/// A tug at rest with its stern towing point 60 m ahead of a bollard, on 60.5 m of HMPE. The
/// towing point is raised 12 m above the water (and the bollard with it) so that the sagging line
/// stays in air, where the catenary's single weight applies.
fn tug_on_bollard(model: &str, with_winch: bool, mut props: tugsim_sim::towline::properties::LineProperties) -> (World, Tug) {
    let mut tug = load_tug("vessels/tugs/rastar_3200w.toml");
    let mut x = vec![0.0; tug.state_len()];
    tug.set_shaft_speed(&mut x, tug.units[0].engine.idle_rad_s / tug.units[0].shaft.gear_ratio, 0.0);
    let mut stern = tug.towing_points.iter().find(|(n, _)| n == "stern").expect("stern").1;
    stern.z = -12.0;
    // Place the tug so its stern point is 60 m north of the bollard (at the same height).
    let bollard = DVec3::new(0.0, 0.0, stern.z);
    x[0] = 60.0 - stern.x;
    let length = 60.5;
    props.mbl_n = props.mbl_n.max(1.0);
    let end_b = LineEnd::Vessel { index: 0, point_in_body: stern };
    let lm = match model {
        "lumped" => LineModel::Lumped(Box::new(
            LumpedLine::new(props.lumped_params(20), length, bollard, DVec3::new(x[0] + stern.x, 0.0, stern.z)).expect("lumped"),
        )),
        _ => LineModel::Catenary,
    };
    let winch = with_winch.then(|| Winch::new(WinchParams::from_mbl(props.mbl_n, 5.0, 300.0), length).expect("winch"));
    let line =
        Towline::new("line".into(), props.clone(), LineEnd::Fixed { point_ned: bollard }, end_b, props.weight_air_n_m, length, lm, winch);
    let w =
        World::with_towlines(0.02, vec![(Vessel { name: "tug".into(), model: VesselModel::Tug(Box::new(tug.clone())) }, x)], vec![line]);
    (w, tug)
}

fn full_ahead(w: &mut World) {
    for unit in 0..2 {
        w.submit(0, Command::SetThrottle { vessel: "tug".into(), unit, frac: 1.0 });
    }
}

/// A tug pulling on a line to a fixed point settles where its thrust equals the line tension.
#[test]
fn tug_on_a_line_settles_where_thrust_equals_tension() {
    let (mut w, tug) = tug_on_bollard("catenary", false, hmpe());
    full_ahead(&mut w);
    for _ in 0..(600.0 / 0.02) as usize {
        w.step().expect("step");
    }
    let x = w.vessel_state(0).to_vec();
    assert!(x[6].abs() < 1e-3, "tug still moving: u = {}", x[6]);
    let VesselModel::Tug(t) = &w.vessels()[0].model else { panic!() };
    let thrust = t.propulsor_surge_force(&x) + t.hull.forces(x[6], x[7], x[11], x[3]).total[0];
    let line = w.line_states()[0];
    assert!((line.h_n / thrust - 1.0).abs() < 0.005, "line H {} vs thrust {thrust}", line.h_n);
    // And the thrust is the bollard pull of the trial.
    let b = tugsim_sim::trials::bollard_pull(&tug).expect("bollard");
    assert!((thrust / b.pull_n - 1.0).abs() < 0.01, "thrust {thrust} vs bollard pull {}", b.pull_n);
}

/// A lumped-mass line under the same tug settles to the catenary's tension (20 segments).
#[test]
fn lumped_line_settles_to_the_catenary() {
    let (mut wc, _) = tug_on_bollard("catenary", false, hmpe());
    let (mut wl, _) = tug_on_bollard("lumped", false, hmpe());
    for w in [&mut wc, &mut wl] {
        w.set_motion(0, Motion::Prescribed);
        for _ in 0..(60.0 / 0.02) as usize {
            w.step().expect("step");
        }
    }
    let (c, l) = (wc.line_states()[0], wl.line_states()[0]);
    assert!(c.h_n > 1e3, "the line should be loaded by its weight, H = {}", c.h_n);
    assert!((l.h_n / c.h_n - 1.0).abs() < 0.005, "lumped H {} vs catenary {}", l.h_n, c.h_n);
}

/// A break mid-run: the line parts at MBL, the event is logged with the tension, the run goes on
/// uncoupled without NaN and the tug accelerates away.
#[test]
fn the_line_parts_at_its_breaking_load_and_the_run_goes_on() {
    let mut weak = hmpe();
    weak.mbl_n = 3.0e5; // 31 t: far below the tug's bollard pull
    weak.swl_n = 1.2e5;
    let (mut w, _) = tug_on_bollard("catenary", false, weak);
    full_ahead(&mut w);
    let mut parted_at = None;
    for _ in 0..(300.0 / 0.02) as usize {
        w.step().expect("step");
        for e in w.drain_events() {
            if e.message.contains("PARTED") {
                parted_at = Some((e.time_s, e.message));
            }
        }
    }
    let (t, msg) = parted_at.expect("the line should part");
    assert!(t > 1.0 && msg.contains("t ("), "{t}: {msg}");
    assert!(w.towlines()[0].broken);
    assert_eq!(w.line_states()[0].max_tension_n(), 0.0);
    let x = w.vessel_state(0);
    assert!(x.iter().all(|v| v.is_finite()));
    assert!(x[6] > 2.0, "free tug should run away at speed, u = {}", x[6]);
}

/// Winch pay-out changes L at the commanded rate and the tension drops.
#[test]
fn winch_pay_out_changes_the_length_at_the_commanded_rate() {
    let (mut w, _) = tug_on_bollard("catenary", true, hmpe());
    full_ahead(&mut w);
    for _ in 0..(300.0 / 0.02) as usize {
        w.step().expect("step");
    }
    let t0 = w.line_states()[0].tension_b_n;
    w.set_motion(0, Motion::Prescribed); // hold the tug: the geometry stays, only L changes
    let l0 = w.towlines()[0].length_m();
    w.submit(w.step_index(), Command::Winch { line: "line".into(), action: WinchAction::PayOut { speed_m_s: 0.5 } });
    for _ in 0..(10.0 / 0.02) as usize {
        w.step().expect("step");
    }
    let l1 = w.towlines()[0].length_m();
    // 10 s at 0.5 m/s after a 1 s acceleration ramp at 0.5 m/s²: 5.0 − 0.25 m.
    assert!((l1 - l0 - 4.75).abs() < 0.05, "paid out {} m", l1 - l0);
    let t1 = w.line_states()[0].tension_b_n;
    assert!(t1 < 0.05 * t0, "tension {t1} should drop far below {t0} once the line is slack");
}

/// The instructor's towline break and winch brake faults act on the line.
#[test]
fn towline_faults_apply() {
    let (mut w, _) = tug_on_bollard("catenary", true, hmpe());
    full_ahead(&mut w);
    for _ in 0..500 {
        w.step().expect("step");
    }
    w.apply_now(Command::Fail { fault: Fault::WinchBrake { line: "line".into() } }).expect("brake fault");
    assert!(w.towlines()[0].winch.as_ref().expect("winch").brake_failed());
    w.apply_now(Command::Fail { fault: Fault::TowlineBreak { line: "line".into() } }).expect("break");
    w.step().expect("step");
    assert!(w.towlines()[0].broken && w.line_states()[0].max_tension_n() == 0.0);
    assert!(w.apply_now(Command::Fail { fault: Fault::TowlineBreak { line: "nope".into() } }).is_err());
}

mod reference {
    //! The catenary solver against the 50-digit reference of `sim/tests/fixtures/catenary_mp50.csv`
    //! (written by `scripts/catenary_reference.py` with mpmath from the equations of models.md §6.2).

    use tugsim_sim::towline::catenary::{CatenaryBranch, CatenaryInput, CatenarySolution, solve, solve_next};

    /// Tension error allowed, relative to the peak tension max(T_A, T_B) of the reference.
    const TENSION_REL: f64 = 1e-9;

    struct Row {
        family: String,
        input: CatenaryInput,
        /// H, V, V_A, T_A, T_B, N.
        reference: [f64; 5],
    }

    fn rows() -> Vec<Row> {
        let text = include_str!("../fixtures/catenary_mp50.csv");
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("family,span_m,height_m,length_m,weight_n_m,ea_n,th_n,tv_b_n,va_n,t_a_n,t_b_n"));
        lines
            .map(|l| {
                let f: Vec<&str> = l.split(',').collect();
                assert_eq!(f.len(), 11, "{l}");
                let x: Vec<f64> = f[1..].iter().map(|s| s.parse::<f64>().expect(s)).collect();
                Row {
                    family: f[0].to_string(),
                    input: CatenaryInput { span: x[0], height: x[1], length: x[2], weight: x[3], ea: x[4] },
                    reference: [x[5], x[6], x[7], x[8], x[9]],
                }
            })
            .collect()
    }

    /// max |x - x_ref| over H, V, V_A, T_A, T_B, relative to the reference peak tension.
    fn error(s: &CatenarySolution, r: &[f64; 5]) -> f64 {
        let peak = r[3].max(r[4]);
        let got = [s.horizontal_tension, s.vertical_tension_b, s.vertical_force_a, s.tension_a, s.tension_b];
        got.iter().zip(r).map(|(g, e)| (g - e).abs() / peak).fold(0.0, f64::max)
    }

    #[test]
    fn every_fixture_case_within_1e_9_of_the_peak_tension() {
        let rows = rows();
        assert!(rows.len() >= 300, "{} cases", rows.len());
        let mut worst: std::collections::BTreeMap<(String, &str), f64> = Default::default();
        let mut checked = 0;
        for row in rows.iter().filter(|r| r.input.ea.is_finite()) {
            let i = row.input;
            let cold = solve(&i, None).expect("valid");
            // warm starts from a neighbour 1 cm away (previous step), its first-order prediction, and
            // `solve_next` from it
            let nb = solve(&CatenaryInput { span: i.span + 0.01, height: i.height - 0.005, ..i }, None).expect("valid");
            let warm = solve(&i, nb.warm_start()).expect("valid");
            let pred = solve(&i, nb.predict_warm_start(&i)).expect("valid");
            let next = solve_next(&i, &nb).expect("valid");
            // The tensions of a line within ~1e-6 of taut are ill-conditioned in f64: the residual F
            // rounds to eps l, which the stiffness K_B = J^-1 multiplies into the tensions. The
            // near-taut rows at chord/L - 1 = +-1e-7 are held to that bound instead (4 eps l |K_B|);
            // every other row to 1e-9 of the peak tension.
            let peak = row.reference[3].max(row.reference[4]);
            let k = cold.tangent_stiffness().in_plane;
            let kmax = k.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
            let conditioning = 4.0 * f64::EPSILON * i.length * kmax / peak;
            let ill = row.family == "near_taut" && (i.span.hypot(i.height) / i.length - 1.0).abs() < 2e-7;
            let allowed = if ill { TENSION_REL.max(conditioning) } else { TENSION_REL };
            for (mode, s) in [("cold", cold), ("warm", warm), ("predicted", pred), ("next", next)] {
                assert!(s.converged && !s.is_fallback(), "{} {mode} {i:?}: {s:?}", row.family);
                let e = error(&s, &row.reference);
                if e > 1e-10 {
                    eprintln!(
                        "{} {mode}: error {e:.2e}, conditioning {conditioning:.2e}, chord/L - 1 = {:.1e}, EA {:e}, W {}",
                        row.family,
                        i.span.hypot(i.height) / i.length - 1.0,
                        i.ea,
                        i.weight
                    );
                }
                assert!(e < allowed, "{} {mode}: error {e:e} of the peak tension for {i:?}: {s:?} vs {:?}", row.family, row.reference);
                let w = worst.entry((row.family.clone(), mode)).or_insert(0.0);
                *w = w.max(e);
            }
            checked += 1;
        }
        eprintln!("catenary vs 50-digit reference, {checked} cases, worst error / peak tension: {worst:?}");
    }

    /// Stiff lines (EA 1e16 .. 1e20 N) tend to the inextensible limit, TH = 5239.14 N (issue 16:
    /// they used to take the weightless-slack branch and return TH = 0).
    #[test]
    fn stiff_lines_reach_the_inextensible_limit() {
        let rows = rows();
        let limit = rows.iter().find(|r| r.family == "stiff" && r.input.ea.is_infinite()).expect("inextensible row");
        assert!((limit.reference[0] - 5239.14).abs() < 0.01, "{:?}", limit.reference);
        for k in 16..=20 {
            let ea = 10f64.powi(k);
            let s = solve(&CatenaryInput { ea, ..limit.input }, None).expect("valid");
            assert!(matches!(s.branch, CatenaryBranch::General), "EA {ea:e}: {s:?}");
            let e = (s.horizontal_tension - limit.reference[0]).abs() / limit.reference[0];
            assert!(e < 1e-9, "EA {ea:e}: TH {} vs the inextensible {} (rel {e:e})", s.horizontal_tension, limit.reference[0]);
            let ev = (s.vertical_tension_b - limit.reference[1]).abs() / limit.reference[0];
            assert!(ev < 1e-9, "EA {ea:e}: TV {} vs {}", s.vertical_tension_b, limit.reference[1]);
        }
    }
}
