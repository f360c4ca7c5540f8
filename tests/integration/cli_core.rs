//! `tugsim run` / `tugsim check` on the tanker scenarios: outputs, bad input, determinism,
//! streaming and memory.

use crate::support::*;

const GOOD: &str = r#"
[scenario]
name = "test straight run"
duration_s = 30.0
dt_s = 0.05
output_interval_s = 1.0

[[vessel]]
name = "tanker"
file = "@VESSELS@/kvlcc2.toml"
[vessel.initial]
speed_kn = 10.0
propeller = "self_propulsion"
"#;

fn check_fails(name: &str, body: &str, expect_line: usize, expect_field: &str) {
    let dir = scratch(name);
    let p = write_scenario(&dir, "s.toml", body);
    for args in [
        vec!["check", p.to_str().expect("path")],
        vec!["run", p.to_str().expect("path"), "--headless", "--out", dir.join("out").to_str().expect("path")],
    ] {
        let o = run(&args);
        let t = text(&o);
        assert!(!o.status.success(), "{name}: {args:?} should fail:\n{t}");
        assert!(!t.contains("panicked"), "{name}: panic:\n{t}");
        let loc = format!("s.toml:{expect_line}:");
        assert!(t.contains(&loc), "{name}: no {loc} in:\n{t}");
        assert!(t.contains(expect_field), "{name}: field {expect_field} not named in:\n{t}");
    }
}

#[test]
fn good_scenario_checks_and_runs() {
    let dir = scratch("good");
    let p = write_scenario(&dir, "s.toml", GOOD);
    let o = run(&["check", p.to_str().expect("path")]);
    assert!(o.status.success(), "{}", text(&o));
    let out = dir.join("out");
    let o = run(&["run", p.to_str().expect("path"), "--headless", "--out", out.to_str().expect("path")]);
    assert!(o.status.success(), "{}", text(&o));
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).expect("csv");
    let header: Vec<&str> = csv.lines().next().expect("header").split(',').collect();
    for col in ["t_s", "tanker_x_m", "tanker_psi_deg", "tanker_u_m_s", "tanker_rudder_deg", "tanker_prop_rpm", "tanker_X_hull_N"] {
        assert!(header.contains(&col), "missing column {col}");
    }
    assert_eq!(csv.lines().count(), 1 + 31, "one row per second plus t = 0");
    let s = json(&out.join("summary.json"));
    assert_eq!(s["completed"], true);
}

#[test]
fn misspelt_field_is_reported() {
    check_fails("misspelt", &GOOD.replace("duration_s", "duraton_s"), 4, "scenario.duraton_s");
}

#[test]
fn missing_vessel_file_is_reported() {
    check_fails("missing-file", &GOOD.replace("kvlcc2.toml", "no_such_ship.toml"), 10, "vessel[0].file");
}

#[test]
fn negative_duration_is_reported() {
    check_fails("negative", &GOOD.replace("duration_s = 30.0", "duration_s = -30.0"), 4, "scenario.duration_s");
}

#[test]
fn nan_is_reported() {
    check_fails("nan", &GOOD.replace("speed_kn = 10.0", "speed_kn = nan"), 12, "vessel[0].initial.speed_kn");
}

#[test]
fn unit_error_is_reported() {
    check_fails("unit", &GOOD.replace("speed_kn = 10.0", "speed_kn = \"10 m/s\""), 12, "vessel[0].initial.speed_kn");
}

#[test]
fn every_problem_is_printed() {
    let dir = scratch("many");
    let bad =
        GOOD.replace("duration_s = 30.0", "duration_s = -30.0").replace("speed_kn = 10.0", "speed_kn = nan").replace("dt_s", "dt_seconds");
    let p = write_scenario(&dir, "s.toml", &bad);
    let o = run(&["check", p.to_str().expect("path")]);
    let t = text(&o);
    assert!(!o.status.success());
    assert!(t.contains("3 problem(s)") || t.contains("4 problem(s)"), "{t}");
    assert!(t.contains("duration_s") && t.contains("speed_kn") && t.contains("dt_seconds"), "{t}");
}

#[test]
fn nonsense_file_is_rejected() {
    let dir = scratch("nonsense");
    let p = dir.join("bad.toml");
    std::fs::write(&p, "[nonsense_section_q]\nx = 1\n").expect("write");
    let o = run(&["check", p.to_str().expect("path")]);
    assert!(!o.status.success());
    assert!(text(&o).contains("nonsense_section_q"));
}

/// Two runs of one scenario give byte-identical CSV.
#[test]
fn runs_are_byte_identical() {
    let dir = scratch("determinism");
    let sc = asset("scenarios/kvlcc2_zigzag_10_10.toml");
    let mut files = Vec::new();
    for k in 0..2 {
        let out = dir.join(format!("out{k}"));
        let o = run(&["run", sc.to_str().expect("path"), "--headless", "--out", out.to_str().expect("path")]);
        assert!(o.status.success(), "{}", text(&o));
        files.push(std::fs::read(out.join("timeseries.csv")).expect("csv"));
    }
    assert!(files[0].len() > 10_000);
    assert!(files[0] == files[1], "CSV outputs differ");
}

/// Replaying a run folder reproduces its outputs byte for byte.
#[test]
fn replay_reproduces_the_run() {
    let dir = scratch("replay");
    let sc = asset("scenarios/kvlcc2_zigzag_20_20.toml");
    let out = dir.join("live");
    let o = run(&["run", sc.to_str().expect("path"), "--headless", "--out", out.to_str().expect("path")]);
    assert!(o.status.success(), "{}", text(&o));
    let o = run(&["replay", out.to_str().expect("path")]);
    assert!(o.status.success(), "{}", text(&o));
    let a = std::fs::read(out.join("timeseries.csv")).expect("live csv");
    let b = std::fs::read(out.join("replay/timeseries.csv")).expect("replay csv");
    assert!(a == b, "replay differs from the live run");
}

fn long_scenario(dir: &std::path::Path, duration_s: f64) -> std::path::PathBuf {
    write_scenario(
        dir,
        &format!("long{duration_s}.toml"),
        &GOOD
            .replace("duration_s = 30.0", &format!("duration_s = {duration_s}"))
            .replace("dt_s = 0.05", "dt_s = 0.1")
            .replace("output_interval_s = 1.0", "output_interval_s = 0.5"),
    )
}

/// Outputs stream to disk: a 6 h run needs no more memory than a 10 min one.
#[test]
fn memory_stays_flat_with_duration() {
    let dir = scratch("memory");
    let peak = |duration: f64| {
        let p = long_scenario(&dir, duration);
        let out = dir.join(format!("out{duration}"));
        let o = run(&["run", p.to_str().expect("path"), "--headless", "--out", out.to_str().expect("path"), "--print-peak-memory"]);
        assert!(o.status.success(), "{}", text(&o));
        let t = text(&o);
        let kb: Option<u64> = t.lines().find_map(|l| l.strip_prefix("peak_rss_kb ")).and_then(|v| v.trim().parse().ok());
        kb
    };
    let (Some(short), Some(long)) = (peak(600.0), peak(6.0 * 3600.0)) else {
        eprintln!("no /proc/self/status on this system: memory check skipped");
        return;
    };
    assert!(long < short + 4096, "peak RSS {long} kB for 6 h vs {short} kB for 10 min");
}

/// Checks a CSV written by a run that was stopped: a header, then rows of the header's width
/// with numbers only. With `cut_last_line_allowed`, a last line without its newline (a write
/// cut by SIGKILL) must be the beginning of such a row. Returns the number of complete rows.
fn check_stopped_csv(csv: &str, cut_last_line_allowed: bool) -> usize {
    let complete = match csv.rfind('\n') {
        Some(i) => &csv[..=i],
        None => panic!("not even a header line"),
    };
    let tail = &csv[complete.len()..];
    assert!(tail.is_empty() || cut_last_line_allowed, "last line incomplete: {tail:?}");
    let mut lines = complete.lines();
    let n = lines.next().expect("header").split(',').count();
    let mut rows = 0;
    for l in lines {
        assert_eq!(l.split(',').count(), n, "short row");
        assert!(l.split(',').all(|v| v.parse::<f64>().is_ok()), "bad value in {l}");
        rows += 1;
    }
    let fields: Vec<&str> = tail.split(',').collect();
    assert!(fields.len() <= n, "the cut line has more fields than the header");
    // Every field but the one the cut went through is a whole number.
    assert!(fields.iter().rev().skip(1).all(|v| v.parse::<f64>().is_ok()), "bad value in the cut line {tail:?}");
    rows
}

fn start_long_run(name: &str) -> (std::process::Child, std::path::PathBuf) {
    let dir = scratch(name);
    let p = long_scenario(&dir, 48.0 * 3600.0);
    let out = dir.join("out");
    let child = bin().args(["run", p.to_str().expect("path"), "--headless", "--out", out.to_str().expect("path")]).spawn().expect("spawn");
    std::thread::sleep(std::time::Duration::from_millis(1500));
    (child, out)
}

/// A run terminated midway (SIGTERM, as `kill` or a closing session sends; Ctrl-C is the same)
/// stops cleanly: every line of the CSV complete, the summary written with `completed: false`.
#[test]
fn terminated_run_leaves_a_valid_csv_and_summary() {
    let (mut child, out) = start_long_run("terminated");
    let sent = std::process::Command::new("kill").args(["-TERM", &child.id().to_string()]).status().expect("kill");
    assert!(sent.success());
    let status = child.wait().expect("wait");
    assert_eq!(status.code(), Some(130), "exit code after SIGTERM");
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).expect("csv");
    let rows = check_stopped_csv(&csv, false);
    assert!(rows > 100, "only {rows} rows written before the stop");
    let summary = json(&out.join("summary.json"));
    assert_eq!(summary["completed"], false);
}

/// A run killed outright (SIGKILL: no chance to clean up) still leaves a readable CSV: every
/// complete line is a valid row. The kernel may cut a write in progress at a page boundary, so
/// the very last line can be incomplete; readers drop a last line without its newline.
#[test]
fn killed_run_leaves_a_valid_csv() {
    let (mut child, out) = start_long_run("killed");
    child.kill().expect("kill");
    let _ = child.wait();
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).expect("csv");
    let rows = check_stopped_csv(&csv, true);
    assert!(rows > 100, "only {rows} rows written before the kill");
}
