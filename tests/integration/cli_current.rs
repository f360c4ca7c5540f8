//! `[environment] current = { field = "…" }` from the command line: `tugsim check` names a bad
//! field file's line and column and exits 2; the shipped scenario with the harbour stream checks
//! and runs headless.

use super::support::{asset, run, scratch, text};

#[test]
fn check_names_a_bad_current_field_and_exits_2() {
    let dir = scratch("current-field");
    std::fs::write(dir.join("currents.csv"), "north_m,east_m,speed_kn,towards_deg\n0,0,1,90\n0,100,fast,90\n").expect("csv");
    let base = std::fs::read_to_string(asset("scenarios/kvlcc2_coastdown_10kn.toml")).expect("scenario");
    let base = base.replace("file = \"../", &format!("file = \"{}/", asset("").display().to_string().replace('\\', "/")));
    let p = dir.join("s.toml");
    std::fs::write(&p, format!("{base}\n[environment]\ncurrent = {{ field = \"currents.csv\" }}\n")).expect("scenario");
    let o = run(&["check", p.to_str().expect("path")]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(2), "{t}");
    assert!(t.contains("currents.csv:3:7: speed_kn: expected a number in knots, got \"fast\""), "{t}");
    assert!(t.contains("environment.current.field"), "{t}");
    assert!(!t.contains("panicked"), "{t}");
}

#[test]
fn the_harbour_stream_scenario_checks_and_runs_headless() {
    let sc = asset("scenarios/escort_standby_current_field.toml");
    let o = run(&["check", sc.to_str().expect("path")]);
    assert!(o.status.success(), "{}", text(&o));
    // A shortened copy next to the assets (its paths are relative to the scenarios folder).
    let short = std::fs::read_to_string(&sc).expect("scenario").replace("duration_s = 3600.0", "duration_s = 120.0");
    let dir = scratch("current-field-run");
    let body = short
        .replace("file = \"../", &format!("file = \"{}/", asset("").display().to_string().replace('\\', "/")))
        .replace("field = \"../environment/", &format!("field = \"{}/", asset("environment").display().to_string().replace('\\', "/")));
    let p = dir.join("s.toml");
    std::fs::write(&p, body).expect("scenario");
    let out = dir.join("out");
    let o = run(&["run", p.to_str().expect("path"), "--headless", "--out", out.to_str().expect("path")]);
    assert!(o.status.success(), "{}", text(&o));
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).expect("csv");
    let header: Vec<&str> = csv.lines().next().expect("header").split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap_or_else(|| panic!("no {name}"));
    let (over, through) = (col("tanker_speed_kn"), col("tanker_speed_through_water_kn"));
    let last: Vec<f64> = csv.lines().last().expect("row").split(',').map(|v| v.parse().expect("number")).collect();
    // Over the ground the flood stream (about 1.8 kn mid-channel) adds to the speed through it.
    assert!(last[over] - last[through] > 1.0, "over {} through {}", last[over], last[through]);
}
