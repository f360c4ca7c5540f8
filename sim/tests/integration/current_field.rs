//! A current field read from a CSV grid (`[environment] current = { field = "…" }`): a field that
//! is uniform everywhere gives the uniform current's run to the bit; a vessel drifting with its
//! propulsion stopped in a field that varies in space ends up moving with the water where it is
//! (not with the water where it started: the field enters the dynamics, it is no position offset);
//! the lumped line's drag sees the field at each node; bad files are named with their lines and
//! columns.

use std::path::{Path, PathBuf};

use glam::DVec3;
use tugsim_sim::current_field::{Current, CurrentField};
use tugsim_sim::run::Run;
use tugsim_sim::scenario::{Scenario, read_scenario};
use tugsim_sim::towline::lumped::{LumpedLine, LumpedParams};
use tugsim_sim::units::kn_to_m_s;

use crate::common::asset;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tugsim-current-field-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// An asset scenario with its `../` paths made absolute, `extra` appended, written to `dir`.
fn scenario_with(dir: &Path, asset_name: &str, extra: &str) -> PathBuf {
    let base = std::fs::read_to_string(asset(asset_name)).expect("scenario");
    let base = base.replace("file = \"../", &format!("file = \"{}/", asset("").display().to_string().replace('\\', "/")));
    let p = dir.join("s.toml");
    std::fs::write(&p, format!("{base}\n{extra}\n")).expect("write scenario");
    p
}

/// A field file: every node of the grid (north × east × t) with `speed_kn(north, east, t)` and
/// `towards_deg(north, east, t)`; the rows written in reverse order (any order is allowed).
fn write_field(path: &Path, north: &[f64], east: &[f64], t: &[f64], f: impl Fn(f64, f64, f64) -> (f64, f64)) {
    let mut rows = Vec::new();
    for &tk in t {
        for &n in north {
            for &e in east {
                let (s, towards) = f(n, e, tk);
                rows.push(format!("{e},{towards},{n},{s},{tk}"));
            }
        }
    }
    rows.reverse();
    std::fs::write(path, format!("# a test field\neast_m,towards_deg,north_m,speed_kn,t_s\n{}\n", rows.join("\n"))).expect("write field");
}

/// The largest difference of any state of any vessel between two runs, step by step.
fn largest_difference(a: &Scenario, b: &Scenario) -> f64 {
    let (mut ra, mut rb) = (Run::new(a).expect("world a"), Run::new(b).expect("world b"));
    let mut worst = 0.0f64;
    while !ra.done() {
        ra.step().expect("step a");
        rb.step().expect("step b");
        for i in 0..ra.world.vessels().len() {
            for (x, y) in ra.world.vessel_state(i).iter().zip(rb.world.vessel_state(i)) {
                worst = worst.max((x - y).abs() / x.abs().max(1.0));
            }
        }
        let (la, lb) = (ra.world.line_states(), rb.world.line_states());
        for (p, q) in la.iter().zip(lb) {
            worst = worst.max((p.max_tension_n() - q.max_tension_n()).abs() / p.max_tension_n().max(1.0));
        }
    }
    worst
}

#[test]
fn a_uniform_field_gives_the_uniform_current_run_state_by_state() {
    // The coupled escort (tanker, tug, catenary line, winch, contact watch) in 1.5 kn towards
    // 120°, uniform, against the same current as a field of 4 × 3 nodes and 3 time levels that
    // the vessels cross (cells, edges, the clamped outside, the time interpolation all used).
    let dir = scratch("uniform");
    write_field(&dir.join("uniform.csv"), &[-5000.0, 0.0, 150.0, 20000.0], &[-2000.0, 10.0, 2000.0], &[0.0, 250.0, 1e5], |_, _, _| {
        (1.5, 120.0)
    });
    let uniform =
        scenario_with(&dir, "scenarios/escort_standby_10kn.toml", "[environment]\ncurrent = { speed_kn = 1.5, towards_deg = 120.0 }");
    let mut u = read_scenario(&uniform).expect("uniform scenario");
    let field = scenario_with(&dir, "scenarios/escort_standby_10kn.toml", "[environment]\ncurrent = { field = \"uniform.csv\" }");
    let mut f = read_scenario(&field).expect("field scenario");
    assert!(f.environment.current_field.is_some() && f.environment.current.is_none());
    u.duration_s = 600.0;
    f.duration_s = 600.0;
    let worst = largest_difference(&u, &f);
    eprintln!("uniform field against the uniform current: largest state difference {worst:e} (relative) over 600 s");
    assert!(worst <= 1e-12, "the runs differ by {worst:e}");
    // And the test can fail: a field of 1.6 kn is another run.
    write_field(&dir.join("uniform.csv"), &[0.0], &[0.0], &[0.0], |_, _, _| (1.6, 120.0));
    let mut g = read_scenario(&field).expect("field scenario");
    g.duration_s = 60.0;
    u.duration_s = 60.0;
    assert!(largest_difference(&u, &g) > 1e-3);
}

/// The lone tug with its clutches out at t = 0 (the propellers windmill), heading east across a
/// current setting north whose speed rises from 0.5 kn at north = 0 to 2 kn at north = 600 m.
fn drift_scenario(dir: &Path, speed_kn: f64, field: &str) -> Scenario {
    let tug = asset("vessels/tugs/rastar_3200w.toml").display().to_string().replace('\\', "/");
    let mut text = format!(
        "[scenario]\nname = \"drift\"\nduration_s = 1500.0\ndt_s = 0.02\noutput_interval_s = 1.0\n\n\
         [[vessel]]\nname = \"tug\"\nfile = \"{tug}\"\n[vessel.initial]\nheading_deg = 90.0\nspeed_kn = {speed_kn}\n\n"
    );
    for unit in [0, 1] {
        text.push_str(&format!("[[event]]\nt_s = 0.0\ntype = \"set_clutch\"\nvessel = \"tug\"\nunit = {unit}\nengaged = false\n\n"));
    }
    if !field.is_empty() {
        text.push_str(&format!("[environment]\ncurrent = {{ field = \"{field}\" }}\n"));
    }
    let p = dir.join(format!("drift_{}.toml", if field.is_empty() { "calm" } else { "field" }));
    std::fs::write(&p, text).expect("write");
    read_scenario(&p).expect("drift scenario")
}

fn shear_field(dir: &Path) {
    // One east column: the field is constant east–west; the speed linear in north between
    // 0 and 600 m, held outside.
    write_field(&dir.join("stream.csv"), &[0.0, 200.0, 400.0, 600.0], &[0.0], &[0.0], |n, _, _| (0.5 + 1.5 * n / 600.0, 0.0));
}

/// Speed through the water [m/s] and the distance from the local current [m/s] of vessel 0.
fn through_water(run: &Run) -> (f64, DVec3, DVec3) {
    let (over, through) = run.world.velocities_ned(0);
    let x = run.world.vessel_state(0);
    (through.truncate().length(), over, run.world.current().velocity_ned(x[0], x[1], run.world.time_s()))
}

#[test]
fn a_drifting_vessel_moves_with_the_local_current_where_it_goes() {
    let dir = scratch("drift");
    shear_field(&dir);
    // Starting at rest over the ground (the scenario's speeds are through the water: stop it),
    // 0.5 kn of current on its port beam.
    let mut run = Run::new(&drift_scenario(&dir, 0.0, "stream.csv")).expect("world");
    {
        let (_, x) = run.world.vessel_mut(0);
        x[6..9].fill(0.0);
    }
    // In still water the same tug, declutched, swaying to starboard (south) at 0.5 kn: the
    // drift's motion through the water at t = 0.
    let mut calm = Run::new(&drift_scenario(&dir, 0.0, "")).expect("calm world");
    {
        let (_, x) = calm.world.vessel_mut(0);
        x[7] = kn_to_m_s(0.5);
    }
    let (v0, _, _) = through_water(&run);
    assert!((v0 - kn_to_m_s(0.5)).abs() < 1e-9, "starts at rest in 0.5 kn: {v0}");
    let mut along_track = 0.0f64;
    while !run.done() {
        run.step().expect("drift step");
        calm.step().expect("calm step");
        if run.world.time_s() >= 750.0 {
            let (_, over, local) = through_water(&run);
            along_track = along_track.max((over - local).truncate().length());
        }
    }
    let (vr, over, local) = through_water(&run);
    let x = run.world.vessel_state(0);
    let calm_speed = calm.world.velocities_ned(0).1.truncate().length();
    eprintln!(
        "drift: after 1500 s at north {:.1} m, east {:.1} m: over the ground {:.4} m/s, the local current {:.4} m/s, through the water {vr:.2e} m/s (the calm coast-down from 0.5 kn: {calm_speed:.2e} m/s); from 750 s on |v − v_c(p)| ≤ {along_track:.2e} m/s",
        x[0],
        x[1],
        over.truncate().length(),
        local.length()
    );
    // It went into the fast water and moves with it there (not with the 0.5 kn it started in).
    assert!(x[0] > 600.0, "the tug drifted {:.0} m north only", x[0]);
    assert!((local.x - kn_to_m_s(2.0)).abs() < 1e-12, "{local}");
    // In the water's frame the drift is the calm coast-down from 0.5 kn on the beam (the same
    // hull, the same relative motion at t = 0, the water's acceleration carried by Dv_c/Dt), with
    // one more term, the stretching of the accelerating stream −(∂v_c/∂n)·v_r, which only damps
    // the relative motion further. So its speed through the water is at most the calm
    // coast-down's at the same time (1 mm/s allowed for the transient's yaw, which differs a
    // little as the stream's gradient acts on it); the stopped hull's damping at low speed is
    // weak (quadratic), so that is centimetres per second after 1500 s, not zero.
    let tolerance = calm_speed + 1e-3;
    assert!(vr < tolerance, "through the water {vr} m/s, more than {tolerance}");
    assert!(vr < 0.1 * kn_to_m_s(0.5), "through the water {vr} m/s: not a tenth of the 0.5 kn it started with");
    assert!(along_track < 0.05 * kn_to_m_s(2.0), "from 750 s on the ground velocity differs from the local current by {along_track}");
}

#[test]
fn a_vessel_at_rest_in_the_water_is_carried_by_an_accelerating_stream() {
    // Speed 0 through the water at t = 0: over the ground it starts with the local 0.5 kn. The
    // stream accelerates it to 2 kn with no drag needed (the water's acceleration Dv_c/Dt acts on
    // it as on the water around it), so it stays at rest in the water all the way.
    let dir = scratch("carried");
    shear_field(&dir);
    let mut run = Run::new(&drift_scenario(&dir, 0.0, "stream.csv")).expect("world");
    let (v0, over0, _) = through_water(&run);
    assert!(v0 < 1e-12 && (over0.x - kn_to_m_s(0.5)).abs() < 1e-12, "{v0} {over0}");
    let mut worst = 0.0f64;
    while !run.done() {
        run.step().expect("step");
        worst = worst.max(through_water(&run).0);
    }
    let (_, over, _) = through_water(&run);
    let x = run.world.vessel_state(0);
    eprintln!(
        "carried: from 0.5 kn to {:.3} kn over the ground, at north {:.1} m; speed through the water ≤ {worst:.2e} m/s",
        over.length() / kn_to_m_s(1.0),
        x[0]
    );
    assert!((over.x - kn_to_m_s(2.0)).abs() < 1e-3 * kn_to_m_s(2.0), "{over}");
    assert!(worst < 1e-4, "the tug lags the water by up to {worst} m/s");
}

/// A submerged lumped line held between fixed ends 95 m apart along east, in a current setting
/// north; the north deflection of its nodes after 60 s.
fn line_deflection(current: Current) -> Vec<f64> {
    let p = LumpedParams::hmpe_80mm(20);
    let a = DVec3::new(0.0, 0.0, 30.0);
    let b = DVec3::new(0.0, 95.0, 30.0);
    let mut line = LumpedLine::new(p, 100.0, a, b).expect("line");
    line.set_current_model(current, 0.0);
    for _ in 0..3000 {
        line.advance(0.02, (a, DVec3::ZERO), (a, DVec3::ZERO), (b, DVec3::ZERO), (b, DVec3::ZERO)).expect("advance");
    }
    line.node_positions().iter().map(|q| q.x).collect()
}

#[test]
fn the_lumped_line_sees_the_field_at_each_node() {
    let north = |s: f64| DVec3::new(kn_to_m_s(s), 0.0, 0.0);
    // A field of 0 kn at end A (east 0) rising to 2 kn at end B (east 95).
    let field = |f: &dyn Fn(f64) -> f64| {
        let east = [0.0, 95.0];
        let nodes = east.iter().map(|e| [north(f(*e)).x, 0.0]).collect();
        Current::Field(std::sync::Arc::new(CurrentField::from_nodes("line", vec![0.0], east.to_vec(), vec![0.0], nodes).expect("grid")))
    };
    let uniform = line_deflection(Current::Uniform(north(1.0)));
    let uniform_field = line_deflection(field(&|_| 1.0));
    assert_eq!(uniform, uniform_field, "a uniform field is the uniform current to the bit");
    let sheared = line_deflection(field(&|e| 2.0 * e / 95.0));
    let (quarter, three_quarters) = (sheared[5], sheared[15]);
    eprintln!(
        "lumped line: north deflection at 1/4 and 3/4 of the span {quarter:.3} m, {three_quarters:.3} m (uniform 1 kn: {:.3} m, {:.3} m)",
        uniform[5], uniform[15]
    );
    // The uniform current bows it symmetrically; the shear, more where the water runs faster.
    assert!((uniform[5] - uniform[15]).abs() < 1e-6 * uniform[10].abs(), "{} {}", uniform[5], uniform[15]);
    assert!(uniform[10] > 0.5, "the line is carried north: {}", uniform[10]);
    assert!(three_quarters > 1.5 * quarter && quarter > 0.0, "{quarter} {three_quarters}");
}

#[test]
fn bad_field_files_are_named_with_line_and_column() {
    let dir = scratch("bad");
    let head = "north_m,east_m,speed_kn,towards_deg\n";
    let scenario = |csv: &str, text: &str| {
        std::fs::write(dir.join(csv), text).expect("write csv");
        let p = scenario_with(&dir, "scenarios/kvlcc2_coastdown_10kn.toml", &format!("[environment]\ncurrent = {{ field = \"{csv}\" }}"));
        read_scenario(&p).expect_err("a bad field").to_string()
    };
    let cases = [
        (
            "missing.csv",
            format!("{head}0,0,1,90\n0,100,1,90\n100,0,1,90\n"),
            "missing.csv:4:5: east_m: no row for the node north_m = 100, east_m = 100",
        ),
        (
            "duplicate.csv",
            format!("{head}0,0,1,90\n0,0,1,90\n"),
            "duplicate.csv:3:1: north_m: the node north_m = 0, east_m = 0 is given again (first on line 2)",
        ),
        ("number.csv", format!("{head}0,0,1,90\n0,100,1.2.3,90\n"), "number.csv:3:7: speed_kn: expected a number in knots, got \"1.2.3\""),
        ("negative.csv", format!("{head}0,0,-0.5,90\n"), "negative.csv:2:5: speed_kn: must be ≥ 0"),
        (
            "header.csv",
            "north_m,east_m,speed_kn,direction_deg\n0,0,1,90\n".to_string(),
            "header.csv:1:25: direction_deg: unknown column \"direction_deg\"",
        ),
    ];
    for (csv, text, said) in cases {
        let message = scenario(csv, &text);
        assert!(message.contains(said), "{said}\nnot in:\n{message}");
        // And the scenario's own line points at it.
        assert!(message.contains("s.toml:") && message.contains("environment.current.field"), "{message}");
    }
    // Both a field and a uniform current; a file that is not there; a folder.
    let p =
        scenario_with(&dir, "scenarios/kvlcc2_coastdown_10kn.toml", "[environment]\ncurrent = { field = \"missing.csv\", speed_kn = 1.0 }");
    let message = read_scenario(&p).expect_err("both").to_string();
    assert!(message.contains("environment.current.speed_kn: give either field or speed_kn and towards_deg, not both"), "{message}");
    let p = scenario_with(&dir, "scenarios/kvlcc2_coastdown_10kn.toml", "[environment]\ncurrent = { field = \"nowhere.csv\" }");
    let message = read_scenario(&p).expect_err("no file").to_string();
    assert!(message.contains("environment.current.field: cannot read the current field nowhere.csv"), "{message}");
    std::fs::create_dir_all(dir.join("folder.csv")).expect("folder");
    let p = scenario_with(&dir, "scenarios/kvlcc2_coastdown_10kn.toml", "[environment]\ncurrent = { field = \"folder.csv\" }");
    let message = read_scenario(&p).expect_err("a folder").to_string();
    assert!(message.contains("not a regular file"), "{message}");
}

#[test]
fn the_shipped_harbour_stream_reads_and_a_set_current_replaces_it() {
    let s = read_scenario(&asset("scenarios/escort_standby_current_field.toml")).expect("scenario");
    let field = s.environment.current_field.clone().expect("a field");
    assert_eq!((field.north_m().len(), field.east_m().len(), field.t_s().len()), (14, 7, 4));
    // Mid-channel at the start 1.8 kn north; at the bank 40 % of it; easing in time.
    let v = field.velocity_ned(0.0, 0.0, 0.0);
    assert!((v.length() - kn_to_m_s(1.8)).abs() < 1e-9 && v.y.abs() < 1e-12, "{v}");
    assert!((field.velocity_ned(0.0, 1500.0, 0.0).length() / v.length() - 0.4).abs() < 0.01);
    assert!(field.velocity_ned(0.0, 0.0, 3600.0).length() < v.length());
    let mut s = s;
    s.duration_s = 20.0;
    let mut run = Run::new(&s).expect("world");
    // Speeds are through the water: over the ground the tanker makes 10 kn plus the local stream.
    let (over, through) = run.world.velocities_ned(0);
    assert!((through.x - kn_to_m_s(10.0)).abs() < 1e-9, "{through}");
    assert!((over.x - kn_to_m_s(11.8)).abs() < 0.01, "{over}");
    run.world.submit(0, tugsim_sim::command::Command::SetCurrent { speed_kn: 1.0, towards_deg: 90.0 });
    while !run.done() {
        run.step().expect("step");
    }
    assert!(run.world.current().field().is_none());
    let events: Vec<String> = run.world.drain_events().into_iter().map(|e| e.message).collect();
    assert!(events.iter().any(|m| m.contains("replaced by a uniform current")), "{events:?}");
}
