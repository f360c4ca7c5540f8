//! The righting arm over the heel range (sim/src/tug/gz.rs): a wall-sided box against the
//! wall-sided formula, the shipped tugs' curves (slope GM_T at upright, odd, vanishing angle), a
//! static sweep of heeling moment in the time domain, and capsize in a world.

use std::f64::consts::PI;

use glam::DVec3;
use tugsim_sim::integrator::{OdeSystem, Rk4};
use tugsim_sim::towline::coupling::{LineEnd, LineModel, Towline};
use tugsim_sim::tug::Tug;
use tugsim_sim::tug::asd::AZIMUTH;
use tugsim_sim::tug::geometry::Strips;
use tugsim_sim::tug::gz::{DownfloodingPoint, GzCurve, SectionHull, SectionSpec, StabilityWatch};
use tugsim_sim::vessel::{Vessel, VesselModel};
use tugsim_sim::world::World;

use crate::common::asset;
use crate::tug::load_tug;

const TUGS: [&str; 5] = [
    "vessels/tugs/rastar_3200w.toml",
    "vessels/tugs/damen_asd_3212.toml",
    "vessels/tugs/damen_asd_2411.toml",
    "vessels/tugs/sealink_32m.toml",
    "vessels/tugs/generic_escort_tug.toml",
];

/// A box barge 30 × 10 m, draught 3 m, depth 5 m, KG 3.6 m (as strips).
fn box_strips() -> Strips {
    let (l, n) = (30.0, 30);
    let dx = l / n as f64;
    Strips {
        dx,
        x: (0..n).map(|i| -0.5 * l + (i as f64 + 0.5) * dx).collect(),
        draught: vec![3.0; n],
        beam: vec![10.0; n],
        lateral_draught: vec![3.0; n],
    }
}

fn box_spec(bulwark_buoyant: bool) -> SectionSpec {
    let (b, t, kg) = (10.0, 3.0, 3.6);
    let bm = b * b / (12.0 * t);
    SectionSpec {
        depth_m: 5.0,
        canoe_draught_m: t,
        beam_wl_m: b,
        deck_beam_m: b,
        bulwark_height_m: 1.0,
        bulwark_buoyant,
        kg_m: kg,
        displacement_m3: 30.0 * b * t,
        gm_t_m: 0.5 * t + bm - kg,
        kb_m: 0.5 * t,
        downflooding: DownfloodingPoint { name: "vent".into(), position_m: DVec3::new(0.0, 4.0, -3.0) },
    }
}

/// A wall-sided box: GZ = sin φ (GM + ½ BM tan² φ) up to deck-edge immersion, which is at
/// atan(freeboard / (B/2)); the sections' KB is the hydrostatic one (no shift).
#[test]
fn wall_sided_box_reproduces_the_wall_sided_formula_and_deck_edge() {
    let (strips, spec) = (box_strips(), box_spec(false));
    let curve = GzCurve::compute(&strips, &spec).expect("curve");
    let hull = SectionHull::new(&strips, &spec).expect("hull");
    let bm = 10.0 * 10.0 / 36.0;
    assert!(curve.kb_shift_m.abs() < 1e-9, "KB shift {}", curve.kb_shift_m);
    let de = (2.0f64 / 5.0).atan();
    assert!((curve.deck_edge_rad - de).abs() < 1e-6, "deck edge {} vs {}", curve.deck_edge_rad.to_degrees(), de.to_degrees());
    let table = curve.table();
    for k in 1..=21 {
        let phi = f64::from(k).to_radians();
        let ws = phi.sin() * (spec.gm_t_m + 0.5 * bm * phi.tan().powi(2));
        let (direct, sinkage) = hull.gz_sections_m(phi);
        assert!((direct - ws).abs() < 1e-9, "φ {k}°: sections {direct} vs wall-sided {ws}");
        assert!(sinkage.abs() < 1e-9, "a box heeled before deck-edge immersion does not sink: {sinkage}");
        assert!((table.gz_m(phi) - ws).abs() < 2e-4, "φ {k}°: table {} vs {ws}", table.gz_m(phi));
    }
    // Beyond the deck edge the wall-sided formula overestimates GZ (the deck goes under).
    let phi = 35f64.to_radians();
    assert!(hull.gz_sections_m(phi).0 < phi.sin() * (spec.gm_t_m + 0.5 * bm * phi.tan().powi(2)) - 0.05);
    // Vanishing stability where GZ crosses zero, positive before, negative after.
    let v = curve.vanishing_rad;
    assert!(v > curve.angle_of_max_gz_rad && v < PI);
    assert!(hull.gz_sections_m(v).0.abs() < 1e-6, "GZ at vanishing {}", hull.gz_sections_m(v).0);
    assert!(hull.gz_sections_m(v - 0.01).0 > 0.0 && hull.gz_sections_m(v + 0.01).0 < 0.0);
    // Maximum GZ is the largest of the curve.
    assert!(curve.gz_m.iter().all(|&g| g <= curve.max_gz_m + 1e-4));
    assert!((table.gz_m(curve.angle_of_max_gz_rad) - curve.max_gz_m).abs() < 1e-3);
    // Downflooding: the point (y 4, z −3) reaches the heeled waterline there.
    let s = hull.sinkage_m(curve.downflooding_rad);
    let d = 4.0 * curve.downflooding_rad.sin() - 3.0 * curve.downflooding_rad.cos() + s;
    assert!(d.abs() < 1e-6, "downflooding point depth {d}");
}

/// A buoyant bulwark changes nothing until the deck edge immerses, and adds righting arm after.
#[test]
fn a_buoyant_bulwark_adds_righting_arm_only_beyond_the_deck_edge() {
    let strips = box_strips();
    let open = SectionHull::new(&strips, &box_spec(false)).expect("hull");
    let closed = SectionHull::new(&strips, &box_spec(true)).expect("hull");
    for deg in [5.0f64, 15.0, 21.0] {
        let phi = deg.to_radians();
        assert!((open.gz_sections_m(phi).0 - closed.gz_sections_m(phi).0).abs() < 1e-9, "{deg}°");
    }
    for deg in [30.0f64, 45.0] {
        let phi = deg.to_radians();
        assert!(closed.gz_sections_m(phi).0 > open.gz_sections_m(phi).0 + 0.05, "{deg}°");
    }
}

/// The process-wide cache gives the curve a computation gives, for each input its own: a
/// different loading (the buoyant bulwark) is not served the cached curve of another.
#[test]
fn the_cached_curve_is_the_computed_one_and_keyed_by_every_input() {
    let strips = box_strips();
    for buoyant in [false, true, false] {
        let spec = box_spec(buoyant);
        let computed = GzCurve::compute(&strips, &spec).expect("curve");
        assert_eq!(GzCurve::compute_cached(&strips, &spec).expect("cached"), computed);
        assert_eq!(GzCurve::compute_cached(&strips, &spec).expect("cached again"), computed);
    }
    let (open, closed) = (
        GzCurve::compute_cached(&strips, &box_spec(false)).expect("open"),
        GzCurve::compute_cached(&strips, &box_spec(true)).expect("closed"),
    );
    assert_ne!(open, closed, "a buoyant bulwark changes the curve beyond the deck edge");
}

/// Every shipped tug: the curve's slope at upright is the hydrostatic GM_T, the curve is odd,
/// positive to the angle of vanishing stability and negative just beyond, and the angles are
/// in order (deck edge < downflooding; maximum GZ < vanishing).
#[test]
fn shipped_tugs_gz_has_the_hydrostatic_slope_is_odd_and_vanishes_where_it_crosses_zero() {
    for f in TUGS {
        let t = load_tug(f);
        let r = &t.body.restoring;
        let c = &t.gz;
        let h = 1e-5;
        assert!((r.righting_lever_m(h) / h / r.gm_t_m - 1.0).abs() < 1e-4, "{f}: slope {} vs GM {}", r.righting_lever_m(h) / h, r.gm_t_m);
        // The section curve itself (without the table) has the same slope within its KB shift.
        assert!(c.kb_shift_m.abs() < 0.15, "{f}: sections' KB differs from the hydrostatic KB by {} m", c.kb_shift_m);
        for deg in [0.5f64, 3.0, 12.0, 30.0, 60.0, 120.0] {
            let phi = deg.to_radians();
            assert!((r.righting_lever_m(phi) + r.righting_lever_m(-phi)).abs() < 1e-12, "{f}: odd at {deg}°");
        }
        let v = c.vanishing_rad;
        for k in 1..179 {
            let phi = f64::from(k).to_radians();
            if phi < v - 0.01 {
                assert!(r.righting_lever_m(phi) > 0.0, "{f}: GZ ≤ 0 at {k}° before vanishing {}", v.to_degrees());
            }
        }
        assert!(r.righting_lever_m(v + 0.02) < 0.0, "{f}: GZ not negative beyond vanishing");
        assert!(c.deck_edge_rad > 0.0 && c.deck_edge_rad < c.downflooding_rad, "{f}");
        assert!(c.angle_of_max_gz_rad < v && c.max_gz_m > 0.0, "{f}");
        assert_eq!(t.particulars.deck_edge_rad, c.deck_edge_rad);
    }
}

struct Heeled<'a> {
    tug: &'a Tug,
    moment_nm: f64,
}

impl OdeSystem for Heeled<'_> {
    fn derivative(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) {
        self.tug.derivative(x, &[0.0, 0.0, 0.0, self.moment_nm, 0.0, 0.0], dx);
    }
}

/// Heel on the rising branch at which ρ g ∇ GZ(φ) = M (bisection on the dynamics' curve).
fn static_heel(t: &Tug, m: f64) -> f64 {
    let w = t.body.restoring.displacement_weight_n;
    let (mut lo, mut hi) = (0.0, t.gz.angle_of_max_gz_rad);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if w * t.body.restoring.righting_lever_m(mid) < m { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

/// A steady heeling moment applied slowly to the tug at rest (engines stopped) settles at the
/// heel where ρ g ∇ GZ(φ) = M, for moments below and above the deck-edge moment.
#[test]
fn static_sweep_of_heeling_moment_reproduces_the_gz_curve() {
    let mut tug = load_tug("vessels/tugs/generic_escort_tug.toml");
    let mut x0 = vec![0.0; tug.state_len()];
    tug.stop_engines(&mut x0);
    let w = tug.body.restoring.displacement_weight_n;
    let m_max = w * tug.gz.max_gz_m;
    let dt = 0.02;
    for frac in [0.2, 0.5, 0.75, 0.9] {
        let target = frac * m_max;
        let mut x = x0.clone();
        let mut rk = Rk4::new(x.len());
        let (ramp, hold) = (120.0, 200.0);
        let steps = ((ramp + hold) / dt) as usize;
        for k in 0..steps {
            let t = k as f64 * dt;
            let mut sys = Heeled { tug: &tug, moment_nm: target * (t / ramp).min(1.0) };
            rk.step(&mut sys, t, dt, &mut x);
        }
        let expected = static_heel(&tug, target);
        assert!(
            (x[3] - expected).abs() < 0.05f64.to_radians(),
            "M = {frac} M_max: heel {:.3}° vs GZ curve {:.3}°",
            x[3].to_degrees(),
            expected.to_degrees()
        );
        assert!(x[9].abs() < 1e-3, "still rolling at {} rad/s", x[9]);
    }
    // The sweep passes the deck edge: the largest case is beyond it.
    assert!(static_heel(&tug, 0.9 * m_max) > tug.gz.deck_edge_rad);
}

/// The alarms sound once per crossing (1° hysteresis), and the watch stays quiet after a capsize.
#[test]
fn heel_alarms_sound_once_per_crossing() {
    let t = load_tug("vessels/tugs/rastar_3200w.toml");
    let c = &t.gz;
    let (inertia, weight) = (t.body.total_mass_matrix()[3][3], t.body.restoring.displacement_weight_n);
    let mut w = StabilityWatch::default();
    let de = c.deck_edge_rad;
    let mut alarms = 0;
    for (k, phi) in [de - 0.02, de + 0.002, de - 0.004, de + 0.003, de - 0.001, de + 0.004].iter().enumerate() {
        alarms += w.check(c, k as f64, *phi, 0.0, 0.0, inertia, weight).messages.len();
    }
    assert_eq!(alarms, 1, "oscillating within the hysteresis band: one alarm");
    let _ = w.check(c, 10.0, de - 0.03, 0.0, 0.0, inertia, weight);
    assert_eq!(w.check(c, 11.0, -(de + 0.01), 0.0, 0.0, inertia, weight).messages.len(), 1, "a new crossing (to port): a new alarm");
    let r = w.check(c, 12.0, 0.81 * c.downflooding_rad, 0.0, 0.0, inertia, weight);
    assert!(r.messages.iter().any(|m| m.contains("80 % of the downflooding")), "{:?}", r.messages);
    let r = w.check(c, 13.0, c.downflooding_rad + 0.01, 0.1, 0.0, inertia, weight);
    assert!(r.capsized_now && r.messages[0].contains("TUG CAPSIZED"), "{:?}", r.messages);
    assert_eq!(w.capsized_at_s, Some(13.0));
    assert!(w.check(c, 14.0, 0.0, 0.0, 0.0, inertia, weight).messages.is_empty());
    // Past the angle of maximum GZ: capsize only while still heeling further with more energy
    // than the rest of the curve absorbs.
    let mut w = StabilityWatch::default();
    let past = 0.5 * (c.angle_of_max_gz_rad + c.downflooding_rad.min(c.vanishing_rad));
    if past > c.angle_of_max_gz_rad + 1e-3 {
        assert!(!w.check(c, 0.0, past, -0.1, 0.5, inertia, weight).capsized_now, "coming back: no capsize");
        assert!(!w.check(c, 0.1, past, 0.1, -0.5, inertia, weight).capsized_now, "still heeling but decelerating: no capsize yet");
        assert!(w.check(c, 0.2, past, 0.1, 0.5, inertia, weight).capsized_now, "heeling further and accelerating hard: capsize");
    }
}

/// A tug girted by a taut line abeam: both units thrust to starboard at full power against a line
/// to a bollard on the port beam, made fast at a hook 8 m above the waterline at midship. The
/// heeling couple (thrust × the height between the line and the units) exceeds ρ g ∇ GZ_max:
/// the tug capsizes, the event is logged, the line is released and the engines stop.
#[test]
fn a_tug_girted_by_a_taut_line_abeam_capsizes_releases_the_line_and_stops_its_engines() {
    let mut tug = load_tug("vessels/tugs/rastar_3200w.toml");
    let bollard_pull = tugsim_sim::trials::bollard_pull(&tug).expect("bollard").pull_n;
    let hook = DVec3::new(0.0, 0.0, -8.0);
    let arm = tug.units[0].position_m.z - hook.z;
    let w = tug.body.restoring.displacement_weight_n;
    assert!(bollard_pull * arm > 1.2 * w * tug.gz.max_gz_m, "the test needs a heeling couple beyond the curve's maximum");
    let mut x = vec![0.0; tug.state_len()];
    let omega = tug.units[0].engine.rated_rad_s / tug.units[0].shaft.gear_ratio;
    tug.set_shaft_speed(&mut x, omega, 0.0);
    for k in 0..tug.units.len() {
        x[Tug::unit_range(k)][AZIMUTH] = PI / 2.0;
        tug.controls[k].azimuth_cmd_rad = PI / 2.0;
        tug.controls[k].throttle = 1.0;
    }
    let props = tugsim_sim::scenario::towline::read_towline_file(&asset("towlines/hmpe_80mm.toml")).expect("line");
    let line = Towline::new(
        "line".into(),
        props.clone(),
        LineEnd::Fixed { point_ned: DVec3::new(0.0, -59.8, hook.z) },
        LineEnd::Vessel { index: 0, point_in_body: hook },
        props.weight_air_n_m,
        60.0,
        LineModel::Catenary,
        None,
    );
    let mut world =
        World::with_towlines(0.02, vec![(Vessel { name: "tug".into(), model: VesselModel::Tug(Box::new(tug)) }, x)], vec![line]);
    let mut events = Vec::new();
    let mut max_heel: f64 = 0.0;
    for _ in 0..(180.0 / 0.02) as usize {
        world.step().expect("step");
        max_heel = max_heel.max(world.vessel_state(0)[3].abs());
        events.extend(world.drain_events().into_iter().map(|e| e.message));
        if world.capsized(0).is_some() {
            break;
        }
    }
    let at = world.capsized(0).unwrap_or_else(|| panic!("no capsize; max heel {:.1}°; events {events:?}", max_heel.to_degrees()));
    assert!(at > 0.0);
    assert!(events.iter().any(|m| m.starts_with("tug: TUG CAPSIZED at ")), "{events:?}");
    assert_eq!(events.iter().filter(|m| m.contains("deck edge immersed")).count(), 1, "{events:?}");
    assert!(events.iter().filter(|m| m.contains("80 % of the downflooding")).count() <= 1, "{events:?}");
    assert!(events.iter().any(|m| m.starts_with("line: released")), "{events:?}");
    assert!(world.towlines()[0].broken, "the line is released");
    // After the capsize the engines stay stopped and nothing more is logged about it.
    for _ in 0..100 {
        world.step().expect("step");
    }
    assert!(world.drain_events().iter().all(|e| !e.message.contains("CAPSIZED")));
    let VesselModel::Tug(t) = &world.vessels()[0].model else { panic!("tug") };
    assert!(t.controls.iter().all(|c| !c.engine_running && !c.clutched));
    assert_eq!(world.capsized(0), Some(at));
}
