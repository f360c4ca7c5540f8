//! `tugsim escort polar` and the full-DOF escort scenario from the command line: outputs, their
//! consistency with each other, Rerun recording, and bad input.

use crate::support::{asset, json, run, scratch, text};

const TUG: &str = "assets/vessels/tugs/rastar_3200w.toml";

fn is_png(path: &std::path::Path) -> bool {
    std::fs::read(path).is_ok_and(|b| b.len() > 1000 && b.starts_with(b"\x89PNG\r\n\x1a\n"))
}

/// A small polar: the CSV has one row per swept point, the summary's maxima are the CSV's maxima
/// over the escort capability, and the plot is a PNG.
#[test]
fn polar_outputs_agree_with_each_other() {
    let dir = scratch("escort-polar");
    let o = run(&[
        "escort",
        "polar",
        "--tug",
        TUG,
        "--speed-kn",
        "10",
        "--azimuths",
        "45,60,90,120,150",
        "--rpm",
        "150,213",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let csv = std::fs::read_to_string(dir.join("polar.csv")).expect("polar.csv");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap_or_else(|| panic!("column {name} in {header:?}"));
    let (steer, brake, cap) = (col("steering_t"), col("braking_t"), col("in_capability"));
    let rows: Vec<Vec<String>> = lines.map(|l| l.split(',').map(str::to_owned).collect()).collect();
    assert_eq!(rows.len(), 10, "one row per swept point");
    let in_cap: Vec<&Vec<String>> = rows.iter().filter(|r| r[cap] == "true" || r[cap] == "1").collect();
    assert!(!in_cap.is_empty(), "no point in the capability:\n{csv}");
    let max_of = |i: usize, abs: bool| {
        in_cap.iter().map(|r| r[i].parse::<f64>().expect("number")).map(|v| if abs { v.abs() } else { v }).fold(f64::NEG_INFINITY, f64::max)
    };
    let s = json(&dir.join("summary.json"));
    let num = |k: &str| s[k].as_f64().unwrap_or_else(|| panic!("summary {k}: {s}"));
    assert!((num("max_steering_force_t") - max_of(steer, true)).abs() < 1e-3);
    assert!((num("max_braking_force_t") - max_of(brake, false)).abs() < 1e-3);
    assert_eq!(num("speed_kn"), 10.0);
    assert!(num("bollard_pull_t") > 50.0);
    assert!(s["unstable_equilibria"].is_u64());
    assert!(is_png(&dir.join("polar.png")));
}

/// `--speeds` gives the envelope against speed: one line per speed (the main speed included),
/// the steering force rising with speed for an escort tug in its indirect mode (the hull's lift
/// grows as the square of the speed).
#[test]
fn envelope_against_speed() {
    let dir = scratch("escort-speeds");
    let o = run(&[
        "escort",
        "polar",
        "--tug",
        TUG,
        "--speed-kn",
        "10",
        "--speeds",
        "12",
        "--azimuths",
        "20,30,40,50,60",
        "--rpm",
        "180,213",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let table = std::fs::read_to_string(dir.join("speeds.csv")).expect("speeds.csv");
    let mut lines = table.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let si = header.iter().position(|h| *h == "max_steering_force_t").expect("steering column");
    let mut rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|v| v.parse().unwrap_or(f64::NAN)).collect()).collect();
    assert_eq!(rows.len(), 2, "{table}");
    rows.sort_by(|a, b| a[0].total_cmp(&b[0]));
    assert!(rows[1][si] > rows[0][si], "steering at 12 kn {} not above 10 kn {}:\n{table}", rows[1][si], rows[0][si]);
}

#[test]
fn polar_bad_input_is_explained() {
    let dir = scratch("escort-bad");
    let out = dir.to_str().unwrap();
    let o = run(&["escort", "polar", "--tug", TUG, "--speed-kn", "30", "--out", out]);
    assert!(!o.status.success());
    assert!(text(&o).contains("outside the tug's means"), "{}", text(&o));
    let o = run(&["escort", "polar", "--tug", TUG, "--speed-kn", "10", "--azimuths", "", "--out", out]);
    assert!(!o.status.success());
    assert!(text(&o).contains("--azimuths"), "{}", text(&o));
    // Negative azimuths (to port) are numbers, not options.
    let o = run(&["escort", "polar", "--tug", TUG, "--speed-kn", "10", "--azimuths", "-90,-60", "--rpm", "150", "--out", out, "--quiet"]);
    assert!(o.status.success(), "{}", text(&o));
    let o = run(&["escort", "polar", "--tug", TUG, "--speed-kn", "10", "--line-length-m", "3", "--out", out]);
    assert!(!o.status.success());
    assert!(text(&o).contains("shorter than the height between the towing points"), "{}", text(&o));
    let o = run(&["escort", "polar", "--tug", "assets/vessels/kvlcc2.toml", "--speed-kn", "10", "--out", out]);
    assert!(!o.status.success());
    assert!(text(&o).contains("is not a tug"), "{}", text(&o));
    assert!(!text(&o).contains("panicked"));
}

/// The propulsion-failure scenario end to end: its summary says the ship was arrested with the
/// line intact and the tug's heel inside the limit, the Fig. 7 plots exist, and `--record`
/// writes a Rerun recording.
#[test]
fn propulsion_failure_scenario_outputs() {
    let dir = scratch("escort-failure");
    let rrd = dir.join("run.rrd");
    let scenario = asset("scenarios/escort_propulsion_failure_10kn.toml");
    let o = run(&["run", scenario.to_str().unwrap(), "--out", dir.to_str().unwrap(), "--record", rrd.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o));
    let s = json(&dir.join("summary.json"));
    assert!(s["time_to_1kn_s"].as_f64().is_some_and(|t| t > 30.0), "{s}");
    assert_eq!(s["line_broken"], serde_json::Value::Bool(false));
    assert!(s["max_tug_heel_deg"].as_f64().is_some_and(|h| h > 1.0 && h < 15.0), "{s}");
    assert!(s["heading_change_deg"].as_f64().is_some_and(|h| h.abs() > 10.0), "{s}");
    assert!(s["max_tension_t"].as_f64().is_some_and(|t| t > 10.0), "{s}");
    for png in ["fig7a_trajectory.png", "fig7b_tug.png", "fig7c_ship.png"] {
        assert!(is_png(&dir.join(png)), "{png}");
    }
    let size = std::fs::metadata(&rrd).map(|m| m.len()).unwrap_or(0);
    assert!(size > 10_000, "recording of {size} bytes");
}

/// `escort polar --environment FILE` at one azimuth and two rpms: the rows of `polar.csv` as
/// numbers by column name.
fn polar_in(dir: &std::path::Path, name: &str, azimuth: &str, environment: Option<&str>) -> Vec<std::collections::HashMap<String, f64>> {
    let out = dir.join(name);
    let mut args = vec!["escort", "polar", "--tug", TUG, "--speed-kn", "10", "--azimuths", azimuth, "--rpm", "150,200", "--quiet"];
    let out_s = out.to_str().unwrap().to_string();
    args.extend(["--out", &out_s]);
    let env_path = environment.map(|body| {
        let p = dir.join(format!("{name}.toml"));
        std::fs::write(&p, body).unwrap();
        p.to_str().unwrap().to_string()
    });
    if let Some(p) = &env_path {
        args.extend(["--environment", p]);
    }
    let o = run(&args);
    assert!(o.status.success(), "{}", text(&o));
    let csv = std::fs::read_to_string(out.join("polar.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(str::to_owned).collect();
    lines.map(|l| header.iter().cloned().zip(l.split(',').map(|v| v.parse().unwrap_or(f64::NAN))).collect()).collect()
}

/// The polar in a wind: a tug on the port quarter in a wind from 60° on the starboard bow is the
/// mirror image of one on the starboard quarter in the same wind from 60° on the port bow (steering,
/// lateral position, heading and heel change sign, braking does not); a 20 kn head wind over a
/// 1.5 kn following current is a 21.5 kn head wind in still water (only the wind relative to the
/// water counts, the mimic being written through the water), and a current alone changes nothing;
/// and the wind does change the equilibria (40 kn on the bow).
#[test]
fn the_polar_in_a_wind_and_current_keeps_its_symmetries() {
    let dir = scratch("escort-polar-environment");
    let wind = |speed: f64, from: f64| format!("[environment]\nwind = {{ speed_kn = {speed}, from_deg = {from} }}\n");
    let port = polar_in(&dir, "port", "60", Some(&wind(40.0, 60.0)));
    let stbd = polar_in(&dir, "stbd", "-60", Some(&wind(40.0, -60.0)));
    assert_eq!(port.len(), 2);
    for (p, s) in port.iter().zip(&stbd) {
        for (key, sign) in
            [("steering_t", -1.0), ("y_rel_m", -1.0), ("heading_rel_deg", -1.0), ("heel_deg", -1.0), ("braking_t", 1.0), ("x_rel_m", 1.0)]
        {
            assert!((p[key] - sign * s[key]).abs() < 1e-6 * p[key].abs().max(1.0), "{key}: {} against {}", p[key], s[key]);
        }
    }
    let calm = polar_in(&dir, "calm", "60", None);
    let moved = (port[0]["steering_t"] - calm[0]["steering_t"]).abs() + (port[0]["heel_deg"] - calm[0]["heel_deg"]).abs();
    assert!(moved > 0.1, "a 40 kn wind moves the equilibrium: {port:?} against {calm:?}");

    let over_current = format!("{}current = {{ speed_kn = 1.5, towards_deg = 0.0 }}\n", wind(20.0, 0.0));
    let a = polar_in(&dir, "over_current", "60", Some(&over_current));
    let b = polar_in(&dir, "still_water", "60", Some(&wind(21.5, 0.0)));
    for (p, q) in a.iter().zip(&b) {
        for key in ["steering_t", "braking_t", "heel_deg", "x_rel_m", "y_rel_m"] {
            assert!((p[key] - q[key]).abs() < 1e-9 * p[key].abs().max(1.0), "{key}: {} against {}", p[key], q[key]);
        }
    }
    let current_only = polar_in(&dir, "current_only", "60", Some("[environment]\ncurrent = { speed_kn = 2.0, towards_deg = 90.0 }\n"));
    for (p, q) in current_only.iter().zip(&calm) {
        assert_eq!(p["steering_t"].to_bits(), q["steering_t"].to_bits(), "a current alone changes nothing");
    }
}

/// A file without `[environment]`, or with a bad value in it, is refused with its place.
#[test]
fn the_polar_refuses_an_environment_file_without_one() {
    let dir = scratch("escort-polar-bad-environment");
    let p = dir.join("env.toml");
    std::fs::write(&p, "[scenario]\nname = \"x\"\n").unwrap();
    let o =
        run(&["escort", "polar", "--tug", TUG, "--speed-kn", "10", "--azimuths", "60", "--quiet", "--environment", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("env.toml:1:1: environment: expected an [environment] table"), "{}", text(&o));
    std::fs::write(&p, "[environment]\nwind = { speed_kn = -3.0, from_deg = 0.0 }\n").unwrap();
    let o =
        run(&["escort", "polar", "--tug", TUG, "--speed-kn", "10", "--azimuths", "60", "--quiet", "--environment", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("env.toml:2:") && text(&o).contains("speed_kn"), "{}", text(&o));
}

/// The polar in a sea takes its mean drift on the tug: a short sea from 60° on the starboard bow
/// moves the equilibria, and a tug on the port quarter in it is the mirror image of one on the
/// starboard quarter in the same sea from 60° on the port bow.
#[test]
fn the_polar_in_waves_takes_their_mean_drift() {
    let dir = scratch("escort-polar-waves");
    let waves = |from: f64| format!("[environment]\nwaves = {{ hs_m = 1.5, tp_s = 4.0, from_deg = {from}, seed = 2 }}\n");
    let port = polar_in(&dir, "port", "60", Some(&waves(60.0)));
    let stbd = polar_in(&dir, "stbd", "-60", Some(&waves(-60.0)));
    for (p, s) in port.iter().zip(&stbd) {
        for (key, sign) in [("steering_t", -1.0), ("y_rel_m", -1.0), ("heel_deg", -1.0), ("braking_t", 1.0)] {
            assert!((p[key] - sign * s[key]).abs() < 1e-6 * p[key].abs().max(1.0), "{key}: {} against {}", p[key], s[key]);
        }
    }
    let calm = polar_in(&dir, "calm", "60", None);
    let moved = (port[0]["steering_t"] - calm[0]["steering_t"]).abs() + (port[0]["y_rel_m"] - calm[0]["y_rel_m"]).abs();
    assert!(moved > 0.01, "the drift moves the equilibrium: {port:?} against {calm:?}");
    let s = json(&dir.join("port").join("summary.json"));
    assert_eq!(s["environment"]["waves_as"], "mean drift on the tug");
}
