//! Hull contact and safe reconnection: a tug rammed into a ship's side, pushing, symmetry, the
//! broad phase, and "Restore towline" across a chord longer than the line.

use std::path::PathBuf;

use tugsim_sim::contact::{ContactHull, ContactPoint, Fender, Outline};
use tugsim_sim::run::Run;
use tugsim_sim::scenario::read_scenario;
use tugsim_sim::vessel::VesselModel;

use crate::common::asset;

const SHIP_HALF_BEAM: f64 = 29.0;
/// Bow fender tip forward of the tug's CO: LOA/2 + the bow fender's 1.0 m.
const TUG_BOW_TIP: f64 = 17.0;

fn write_scenario(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tugsim-contact-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join("scenario.toml");
    std::fs::write(&p, text).expect("write");
    p
}

/// A ship at rest heading north and the RAstar approaching its side beam-on, declutched, at
/// `speed_m_s`, `gap_m` from touching; `side` −1 from port (west), +1 from starboard.
fn ramming(speed_m_s: f64, gap_m: f64, side: f64, extra: &str) -> Run {
    let east = side * (SHIP_HALF_BEAM + TUG_BOW_TIP + gap_m);
    let heading = if side < 0.0 { 90.0 } else { -90.0 };
    let text = format!(
        r#"[scenario]
name = "contact"
duration_s = 600.0
dt_s = 0.02
output_interval_s = 1.0
[[vessel]]
name = "tanker"
file = "{ship}"
[vessel.initial]
speed_kn = 0.0
[[vessel]]
name = "tug"
file = "{tug}"
[vessel.initial]
speed_m_s = {speed_m_s}
propeller_rpm = 100.0
heading_deg = {heading}
position_m = [0.0, {east}]
[[event]]
t_s = 0.0
type = "set_clutch"
vessel = "tug"
unit = 0
engaged = false
[[event]]
t_s = 0.0
type = "set_clutch"
vessel = "tug"
unit = 1
engaged = false
{extra}
"#,
        ship = asset("vessels/kvlcc2.toml").display(),
        tug = asset("vessels/tugs/rastar_3200w.toml").display(),
    );
    let path = write_scenario(&format!("ram-{speed_m_s}-{side}-{}", extra.len()), &text);
    Run::new(&read_scenario(&path).expect("scenario")).expect("run")
}

struct Impact {
    min_clearance_m: f64,
    max_force_n: f64,
    impulse_n_s: f64,
    v_in: f64,
    v_out: f64,
    events: Vec<String>,
}

fn run_impact(mut run: Run, seconds: f64) -> Impact {
    let tug = run.world.vessel_index("tug").expect("tug");
    let dt = run.world.dt_s();
    let mut out = Impact { min_clearance_m: f64::INFINITY, max_force_n: 0.0, impulse_n_s: 0.0, v_in: 0.0, v_out: 0.0, events: Vec::new() };
    let mut touched = false;
    for _ in 0..(seconds / dt) as u64 {
        let u = run.world.vessel_state(tug)[6];
        run.step().expect("step");
        let f = run.world.contact_force_n(tug);
        if f > 0.0 && !touched {
            touched = true;
            out.v_in = u;
        }
        out.impulse_n_s += f * dt;
        out.max_force_n = out.max_force_n.max(f);
        out.min_clearance_m = out.min_clearance_m.min(run.world.proximity(tug).expect("proximity").clearance_m);
        out.events.extend(run.world.drain_events().into_iter().map(|e| e.message));
    }
    out.v_out = run.world.vessel_state(tug)[6];
    out
}

fn bow_fender_limit_m() -> f64 {
    0.55
}

fn tug_surge_mass() -> f64 {
    let run = ramming(1.0, 2.0, -1.0, "");
    match &run.world.vessels()[1].model {
        VesselModel::Tug(t) => t.body.m_rb[0][0] + t.body.m_a[0][0],
        VesselModel::Tanker(_) => unreachable!(),
    }
}

#[test]
fn a_tug_rammed_at_1_m_s_is_stopped_by_its_fender_with_the_impulse_of_its_momentum() {
    let i = run_impact(ramming(1.0, 0.5, -1.0, ""), 20.0);
    assert!(i.max_force_n > 0.0, "the tug never touched");
    assert!(i.min_clearance_m < 0.0 && i.min_clearance_m > -bow_fender_limit_m(), "compression {}", -i.min_clearance_m);
    assert!(i.v_out < 0.0, "the tug rebounds (u = {})", i.v_out);
    assert!(i.events.iter().any(|e| e.starts_with("CONTACT tanker–tug")), "{:?}", i.events);
    assert!(!i.events.iter().any(|e| e.starts_with("COLLISION")), "{:?}", i.events);
    // Impulse = change of the tug's momentum (surge mass with added mass); the hull's own drag
    // over the ~2 s contact is a few per cent of it.
    let m = tug_surge_mass();
    let dp = m * (i.v_in - i.v_out);
    assert!((i.impulse_n_s - dp).abs() < 0.08 * dp, "impulse {} vs Δp {dp}", i.impulse_n_s);
    // The fender damping dissipates: restitution below 1.
    assert!(-i.v_out < 0.95 * i.v_in, "restitution {}", -i.v_out / i.v_in);
}

#[test]
fn ramming_at_3_m_s_bottoms_the_fender_a_collision_but_the_hulls_do_not_pass_through() {
    let i = run_impact(ramming(3.0, 0.5, -1.0, ""), 20.0);
    let collision = i.events.iter().find(|e| e.starts_with("COLLISION tanker–tug")).unwrap_or_else(|| panic!("{:?}", i.events));
    let v: f64 = collision.split(" at ").nth(1).and_then(|s| s.split(' ').next()).and_then(|s| s.parse().ok()).expect("speed");
    assert!((v - 3.0).abs() < 0.3, "closing speed in the event {v}");
    // The steel hull lines (the outline less the 1.0 m fender) never overlap.
    assert!(i.min_clearance_m > -1.0, "clearance {}", i.min_clearance_m);
    assert!(i.v_out < 0.0, "the tug is thrown back (u = {})", i.v_out);
}

#[test]
fn contact_from_port_and_from_starboard_is_mirror_symmetric() {
    let p = run_impact(ramming(2.0, 0.5, -1.0, ""), 12.0);
    let s = run_impact(ramming(2.0, 0.5, 1.0, ""), 12.0);
    assert!((p.max_force_n - s.max_force_n).abs() < 1e-6 * p.max_force_n, "{} vs {}", p.max_force_n, s.max_force_n);
    assert!((p.min_clearance_m - s.min_clearance_m).abs() < 1e-6);
    assert!((p.v_out - s.v_out).abs() < 1e-6);
}

#[test]
fn a_tug_pushing_full_ahead_holds_its_bollard_pull_against_the_ship_and_moves_it() {
    let throttle = |u: usize| {
        format!(
            "[[event]]\nt_s = 0.1\ntype = \"set_clutch\"\nvessel = \"tug\"\nunit = {u}\nengaged = true\n[[event]]\nt_s = 0.2\ntype = \"set_throttle\"\nvessel = \"tug\"\nunit = {u}\nfrac = 1.0\n"
        )
    };
    let mut run = ramming(0.0, 0.05, -1.0, &(throttle(0) + &throttle(1)));
    let tug = run.world.vessel_index("tug").expect("tug");
    let ship = run.world.vessel_index("tanker").expect("ship");
    let bollard = match &run.world.vessels()[tug].model {
        VesselModel::Tug(t) => tugsim_sim::trials::bollard_pull(t).expect("bollard").pull_n,
        VesselModel::Tanker(_) => unreachable!(),
    };
    let dt = run.world.dt_s();
    let mut mean = 0.0;
    let mut n = 0.0;
    for step in 0..(150.0 / dt) as u64 {
        run.step().expect("step");
        if step as f64 * dt > 120.0 {
            mean += run.world.contact_force_n(tug);
            n += 1.0;
        }
    }
    mean /= n;
    assert!((mean - bollard).abs() < 0.10 * bollard, "contact force {:.1} t vs bollard pull {:.1} t", mean / 9806.65, bollard / 9806.65);
    let ship_east_speed = run.world.vessel_state(ship)[7];
    assert!(ship_east_speed > 0.01, "the ship is pushed to starboard (v = {ship_east_speed})");
}

#[test]
fn vessels_far_apart_never_touch_and_report_their_clearance() {
    let path = asset("scenarios/escort_standby_10kn.toml");
    let mut run = Run::new(&read_scenario(&path).expect("scenario")).expect("run");
    let tug = run.world.vessel_index("tug").expect("tug");
    for _ in 0..500 {
        run.step().expect("step");
    }
    let p = run.world.proximity(tug).expect("proximity");
    assert!(p.clearance_m > 50.0 && p.clearance_m < 90.0, "clearance {}", p.clearance_m);
    assert_eq!(run.world.contact_force_n(tug), 0.0);
    assert_eq!(run.world.contact_stats().contacts, 0);
    let names = run.world.channel_names();
    for c in ["tug_clearance_m", "tug_closing_speed_m_s", "tug_contact_force_N", "towline_angle_off_stern_deg"] {
        assert!(names.iter().any(|n| n == c), "missing channel {c}");
    }
}

/// Two bare bodies colliding through the contact law alone, integrated by RK4: with no damping
/// and no friction the kinetic plus elastic energy is conserved; with damping, what is lost is
/// the integral of the dissipation the law reports.
#[test]
fn the_contact_law_conserves_energy_without_damping_and_dissipates_what_it_reports() {
    for damping in [0.0, 2.0e5] {
        let fender = Fender {
            name: "test".into(),
            height_m: 1.0,
            compression: vec![0.0, 0.3, 0.5, 0.55],
            reaction_n_m: vec![0.0, 3.0e5, 6.0e5, 1.3e6],
            limit_fraction: 0.55,
            damping_n_s_m2: damping,
            friction: 0.0,
            hull_stiffness_n_m2: 2.0e8,
        };
        let outline = Outline::new(vec![-5.0, 5.0], vec![2.0, 2.0]).expect("outline");
        let points: Vec<ContactPoint> = (0..8)
            .map(|k| ContactPoint { position_m: glam::DVec3::new(5.0, -1.75 + 0.5 * f64::from(k), 0.0), length_m: 0.5, fender: 0 })
            .collect();
        let a = ContactHull::new(outline.clone(), -5.0, 5.0, vec![fender], points, true);
        let b = ContactHull::new(outline, -5.0, 5.0, vec![], vec![], false);
        let (ma, mb) = (1.0e6, 3.0e6);
        // 1-D: a at x, moving +x at 1 m/s towards b whose aft end is 0.1 m ahead of a's points.
        let state = |x: f64, u: f64| {
            let mut s = [0.0; 12];
            s[0] = x;
            s[6] = u;
            s
        };
        let force = |y: &[f64; 4]| {
            let c = a.against_with_energy(&state(y[0], y[1]), &b, &state(y[2], y[3]));
            (c.on_points[0], c.dissipation_w, c.elastic_energy_j)
        };
        let deriv = |y: &[f64; 4]| {
            let (f, _, _) = force(y);
            [y[1], f / ma, y[3], -f / mb]
        };
        let mut y = [0.0, 1.0, 15.1, 0.0];
        let e0 = 0.5 * ma * 1.0;
        let dt = 1e-3;
        let mut dissipated = 0.0;
        for _ in 0..6000 {
            let k1 = deriv(&y);
            let add = |y: &[f64; 4], k: &[f64; 4], h: f64| [y[0] + h * k[0], y[1] + h * k[1], y[2] + h * k[2], y[3] + h * k[3]];
            let k2 = deriv(&add(&y, &k1, 0.5 * dt));
            let k3 = deriv(&add(&y, &k2, 0.5 * dt));
            let k4 = deriv(&add(&y, &k3, dt));
            let d1 = force(&y).1;
            for i in 0..4 {
                y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            dissipated += 0.5 * (d1 + force(&y).1) * dt;
        }
        let (_, _, elastic) = force(&y);
        let e1 = 0.5 * ma * y[1] * y[1] + 0.5 * mb * y[3] * y[3] + elastic;
        assert!(y[1] < y[3], "the bodies separate");
        assert!((e0 - e1 - dissipated).abs() < 2e-3 * e0, "damping {damping}: E0 {e0}, E1 {e1}, dissipated {dissipated}");
        if damping == 0.0 {
            assert!(dissipated.abs() < 1e-9 * e0);
        } else {
            assert!(dissipated > 0.05 * e0);
        }
        // Momentum is conserved exactly (equal and opposite forces).
        assert!((ma * y[1] + mb * y[3] - ma).abs() < 1e-9 * ma);
    }
}

#[test]
fn restore_towline_beyond_the_line_length_pays_out_to_the_chord_and_never_spikes() {
    // Stand-by; the line parts at 10 s, the tug stops its engines and falls back, the line is
    // restored at 120 s when the towing points are well over 80 m apart.
    let text = std::fs::read_to_string(asset("scenarios/escort_standby_10kn.toml")).expect("scenario");
    let text = text
        .replace("../vessels/", &format!("{}/", asset("vessels").display()))
        .replace("../towlines/", &format!("{}/", asset("towlines").display()));
    let events = r#"
[[event]]
t_s = 10.0
type = "fail"
fault = "towline_break"
line = "towline"
[[event]]
t_s = 10.0
type = "set_throttle"
vessel = "tug"
unit = 0
frac = 0.0
[[event]]
t_s = 10.0
type = "set_throttle"
vessel = "tug"
unit = 1
frac = 0.0
[[event]]
t_s = 120.0
type = "restore"
fault = "towline_break"
line = "towline"
"#;
    for winch in [true, false] {
        let t = if winch { text.clone() } else { text.replace("winch = true", "winch = false") };
        let path = write_scenario(&format!("reconnect-{winch}"), &format!("{t}\n{events}"));
        let mut run = Run::new(&read_scenario(&path).expect("scenario")).expect("run");
        let dt = run.world.dt_s();
        let mut events = Vec::new();
        let mut chord_at_restore = 0.0;
        let mut max_after = 0.0f64;
        for step in 0..(200.0 / dt) as u64 {
            if step == (120.0 / dt) as u64 {
                let (x, off) = run.world.state_and_offsets();
                let ends = run.world.towlines()[0].ends(x, off);
                chord_at_restore = (ends.b - ends.a).length();
            }
            run.step().expect("step");
            if run.world.time_s() > 120.0 {
                max_after = max_after.max(run.world.line_states()[0].max_tension_n());
            }
            events.extend(run.world.drain_events().into_iter().map(|e| e.message));
        }
        assert!(chord_at_restore > 100.0, "the tug fell back only to {chord_at_restore} m");
        let line = &run.world.towlines()[0];
        if winch {
            assert!(!line.broken, "{events:?}");
            assert!(line.length_m() > chord_at_restore, "paid out to {} m for a chord of {chord_at_restore} m", line.length_m());
            assert!(
                max_after < line.props.swl_n,
                "tension after the restore {:.1} t (SWL {:.1} t)",
                max_after / 9806.65,
                line.props.swl_n / 9806.65
            );
            assert!(!events.iter().any(|e| e.contains("PARTED")), "{events:?}");
        } else {
            assert!(line.broken, "a fixed line cannot be made fast across {chord_at_restore} m");
            let refusal = events.iter().find(|e| e.contains("cannot reconnect towline")).unwrap_or_else(|| panic!("{events:?}"));
            assert!(refusal.contains("m apart") && refusal.contains("80.0 m long"), "{refusal}");
        }
    }
}

#[test]
fn the_tanker_outline_holds_its_waterplane_and_the_tug_outline_its_fenders() {
    let (ship, hull) = tugsim_sim::scenario::read_vessel_and_contact(&asset("vessels/kvlcc2.toml")).expect("ship");
    let VesselModel::Tanker(t) = ship else { panic!("not a tanker") };
    let awp = t.body.restoring.g33_n_m / (1025.0 * 9.81);
    let ratio = hull.outline.area_m2() / awp;
    assert!((1.0..1.15).contains(&ratio), "outline area / waterplane area {ratio}");
    assert!((hull.outline.max_half_breadth() - SHIP_HALF_BEAM).abs() < 1e-9);
    assert!(!hull.fendered);
    let (_, tug) = tugsim_sim::scenario::read_vessel_and_contact(&asset("vessels/tugs/rastar_3200w.toml")).expect("tug");
    assert!(tug.fendered && tug.fenders.len() == 2);
    // The bow fender's outer face is 1.0 m ahead of the 32 m hull; the points cover the belt.
    assert!((tug.outline.x_fwd() - TUG_BOW_TIP).abs() < 1e-9, "{}", tug.outline.x_fwd());
    let belt: f64 = tug.points.iter().map(|p| p.length_m).sum();
    assert!(belt > 2.0 * 32.0 && belt < 2.0 * (32.0 + 14.02), "belt length {belt}");
}

#[test]
fn a_bad_fender_is_reported_with_its_file_line_and_field() {
    let text = std::fs::read_to_string(asset("vessels/tugs/rastar_3200w.toml")).expect("tug");
    let text = text.replace("../../", &format!("{}/", asset("").display())).replace("limit = 0.55", "limit = 0.7");
    let p = write_scenario("bad-fender", &text);
    let e = tugsim_sim::scenario::read_vessel_file(&p).expect_err("a limit beyond the curve is refused").to_string();
    assert!(e.contains("contact.fender[0].compression") && e.contains("beyond the table"), "{e}");
    assert!(e.contains(":"), "{e}");
}

#[test]
fn the_first_stage_reuses_the_contact_of_the_last_step_bit_for_bit() {
    // The contact evaluated after a step (events, outputs) is the one the next step's first RK
    // stage needs; taking it from there must give exactly the run that evaluates it again.
    let mut cached = ramming(2.0, 0.3, -1.0, "");
    let mut fresh = ramming(2.0, 0.3, -1.0, "");
    let tug = cached.world.vessel_index("tug").expect("tug");
    let hull = fresh.world.contact_hull(tug).expect("hull").clone();
    let mut touched = 0;
    for _ in 0..400 {
        cached.step().expect("step");
        // Setting the hull again clears the cache: every stage is evaluated.
        fresh.world.set_contact_hull(tug, hull.clone());
        fresh.step().expect("step");
        let (a, b) = (cached.world.vessel_state(tug), fresh.world.vessel_state(tug));
        assert!(a.iter().zip(b).all(|(p, q)| p.to_bits() == q.to_bits()), "t = {}: {a:?} vs {b:?}", cached.world.time_s());
        touched += usize::from(cached.world.contact_force_n(tug) > 0.0);
    }
    assert!(touched > 20, "the tug touched the ship in {touched} steps only");
}
