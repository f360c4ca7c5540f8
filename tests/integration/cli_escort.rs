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
