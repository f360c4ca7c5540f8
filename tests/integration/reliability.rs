//! Reliability: bad input never crashes, hangs or loses data; one test per defect found by
//! trying as a hostile user would.

use std::io::Write as _;
use std::path::Path;
use std::process::Stdio;
use std::time::{Duration, Instant};

use crate::support::{asset, bin, json, run, scratch, text, write_scenario};

const SHORT: &str = r#"[scenario]
name = "short"
duration_s = 20.0
dt_s = 0.02
output_interval_s = 1.0

[[vessel]]
name = "tanker"
file = "@VESSELS@/kvlcc2.toml"
[vessel.initial]
speed_kn = 10.0
propeller = "self_propulsion"
"#;

fn check_code(p: &Path) -> (i32, String) {
    let o = run(&["check", p.to_str().expect("path")]);
    (o.status.code().unwrap_or(-1), text(&o))
}

#[test]
fn towline_solve_refuses_to_overwrite_its_input_and_writes_outputs_whole() {
    let dir = scratch("solve-self");
    let input = dir.join("cases.csv");
    std::fs::write(&input, "l_m,h_m,L_m,W_N_per_m,EA_N\n79,-6.6,80,31.13,2.265e8\n").expect("write");
    let before = std::fs::read(&input).expect("read");
    let o = run(&["towline", "solve", "--cases", input.to_str().expect("p"), "--out", input.to_str().expect("p")]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("the output is the input"), "{}", text(&o));
    // The same file under another name (a hard link) is refused too.
    let link = dir.join("link.csv");
    std::fs::hard_link(&input, &link).expect("link");
    let o = run(&["towline", "solve", "--cases", input.to_str().expect("p"), "--out", link.to_str().expect("p")]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert_eq!(std::fs::read(&input).expect("read"), before, "the input is untouched");
    let out = dir.join("out.csv");
    let o = run(&["towline", "solve", "--cases", input.to_str().expect("p"), "--out", out.to_str().expect("p")]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(std::fs::read_to_string(&out).expect("out").lines().count() == 2);
    let leftovers: Vec<_> =
        std::fs::read_dir(&dir).expect("dir").flatten().filter(|e| e.file_name().to_string_lossy().contains(".tmp-")).collect();
    assert!(leftovers.is_empty(), "temporary files left: {leftovers:?}");
}

#[test]
fn a_non_finite_state_stops_the_run_with_an_error_in_the_summary_never_a_panic() {
    let dir = scratch("nonfinite");
    let line = std::fs::read_to_string(asset("towlines/hmpe_80mm.toml")).expect("line");
    let heavy = replace_value(&line, "weight_in_air_n_m", "1e300");
    std::fs::write(dir.join("line.toml"), heavy).expect("write");
    let scenario = std::fs::read_to_string(asset("scenarios/escort_standby_10kn.toml"))
        .expect("scenario")
        .replace("../vessels/", &format!("{}/", asset("vessels").display()))
        .replace("../towlines/hmpe_80mm.toml", dir.join("line.toml").to_str().expect("p"))
        .replace("duration_s = 3600.0", "duration_s = 30.0");
    let p = dir.join("s.toml");
    std::fs::write(&p, scenario).expect("write");
    let (code, t) = check_code(&p);
    assert_ne!(code, 101, "check panicked: {t}");
    let out = dir.join("out");
    let o = run(&["run", p.to_str().expect("p"), "--headless", "--out", out.to_str().expect("p")]);
    assert_ne!(o.status.code(), Some(101), "run panicked: {}", text(&o));
    if code == 0 {
        // Accepted: then the run must complete or stop with a summary saying why.
        let s = json(&out.join("summary.json"));
        assert!(s["completed"] == true || s["error"].is_string(), "{s}");
    } else {
        assert_eq!(code, 2, "{t}");
        assert!(t.contains("weight_in_air_n_m") || t.contains("the run fails"), "{t}");
    }
    if out.join("timeseries.csv").exists() {
        let csv = std::fs::read_to_string(out.join("timeseries.csv")).expect("csv");
        assert!(!csv.lines().skip(1).any(|l| l.split(',').any(|f| f == "NaN")), "a NaN row");
    }
}

fn replace_value(text: &str, key: &str, value: &str) -> String {
    text.lines()
        .map(|l| {
            let t = l.trim_start();
            if t.starts_with(key) && t[key.len()..].trim_start().starts_with('=') {
                let comment = l.find('#').map_or("", |i| &l[i..]);
                format!("{key} = {value}   {comment}")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn run_json_is_never_rewritten_in_place_and_a_killed_run_replays() {
    let dir = scratch("killed");
    let mut body = SHORT.replace("duration_s = 20.0", "duration_s = 36000.0");
    for k in 0..4000 {
        body.push_str(&format!(
            "[[event]]\nt_s = {}\ntype = \"set_rudder\"\nvessel = \"tanker\"\ndeg = {}\n",
            f64::from(k) * 0.5,
            if k % 2 == 0 { 5 } else { -5 }
        ));
    }
    let p = write_scenario(&dir, "s.toml", &body);
    let out = dir.join("out");
    let mut child = bin()
        .args(["run", p.to_str().expect("p"), "--headless", "--out", out.to_str().expect("p")])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawn");
    // Let it apply a good part of the events, then kill it outright.
    let t0 = Instant::now();
    while t0.elapsed() < Duration::from_secs(20) {
        std::thread::sleep(Duration::from_millis(100));
        let n = std::fs::read_to_string(out.join("journal.jsonl")).map_or(0, |s| s.lines().count());
        if n > 200 {
            break;
        }
    }
    child.kill().expect("kill");
    let _ = child.wait();
    let record = json(&out.join("run.json"));
    assert_eq!(record["closed"], false);
    assert_eq!(record["format"], "tugsim-run-2");
    assert!(record["inputs"].as_array().is_some_and(|a| a.len() >= 2), "the scenario and the vessel file are recorded");
    let o = run(&["replay", out.to_str().expect("p"), "--out", dir.join("replay").to_str().expect("p")]);
    assert!(o.status.success(), "a killed run replays: {}", text(&o));
    let replayed = json(&dir.join("replay").join("run.json"));
    assert!(replayed["journal"].as_array().is_some_and(|j| j.len() > 200), "the journal up to the kill is replayed");
}

#[test]
fn replay_refuses_a_run_whose_vessel_file_changed() {
    let dir = scratch("provenance");
    let ship = dir.join("ship.toml");
    let text_ship = std::fs::read_to_string(asset("vessels/kvlcc2.toml"))
        .expect("ship")
        .replace("../../", &format!("{}/", asset("").display()))
        .replace("../", &format!("{}/", asset("").display()));
    std::fs::write(&ship, &text_ship).expect("write");
    let p = dir.join("s.toml");
    std::fs::write(&p, SHORT.replace("@VESSELS@/kvlcc2.toml", ship.to_str().expect("p"))).expect("write");
    let out = dir.join("out");
    let o = run(&["run", p.to_str().expect("p"), "--headless", "--out", out.to_str().expect("p")]);
    assert!(o.status.success(), "{}", text(&o));
    std::fs::write(&ship, text_ship.replace("gm_t_m = 5.73", "gm_t_m = 5.70")).expect("edit");
    let o = run(&["replay", out.to_str().expect("p")]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o).contains("ship.toml changed"), "{}", text(&o));
}

#[test]
fn non_regular_files_are_refused_at_once() {
    for p in ["/dev/zero", "/dev/null"] {
        let t0 = Instant::now();
        let (code, t) = check_code(Path::new(p));
        assert_eq!(code, 2, "{p}: {t}");
        assert!(t.contains("not a regular file"), "{t}");
        assert!(t0.elapsed() < Duration::from_secs(10));
    }
    let dir = scratch("fifo");
    let fifo = dir.join("f.toml");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status().is_ok_and(|s| s.success());
    if made {
        let (code, t) = check_code(&fifo);
        assert_eq!(code, 2, "{t}");
    }
}

#[test]
fn names_that_would_break_the_csv_header_are_refused() {
    let dir = scratch("names");
    for bad in ["tan,ker", "tan\\nker", "1tanker", ""] {
        let p = write_scenario(&dir, "s.toml", &SHORT.replace("name = \"tanker\"", &format!("name = \"{bad}\"")));
        let (code, t) = check_code(&p);
        assert_eq!(code, 2, "{bad}: {t}");
        assert!(t.contains("vessel[0].name") && t.contains("s.toml:"), "{t}");
    }
}

#[test]
fn one_real_error_gives_one_line_not_a_list_of_false_unknown_fields() {
    let dir = scratch("false-unknown");
    let p = write_scenario(
        &dir,
        "s.toml",
        &format!("{SHORT}\n[[event]]\nt_s = 5.0\ntype = \"set_rudder\"\nvessel = \"tanker\"\ndeg = 200.0\n"),
    );
    let (code, t) = check_code(&p);
    assert_eq!(code, 2);
    assert!(t.contains("event[0].deg") && !t.contains("unknown field"), "{t}");
    assert!(t.contains("1 problem(s)"), "{t}");
}

#[test]
fn negative_numbers_on_the_command_line_get_the_valid_range() {
    let o = run(&["towline", "solve", "--span", "79", "--height", "-6.6", "--length", "-80", "--weight", "31.13", "--ea", "2.265e8"]);
    let t = text(&o);
    assert!(!t.contains("unexpected argument"), "{t}");
    assert!(!o.status.success() && t.to_lowercase().contains("length"), "{t}");
    let o = run(&["escort", "polar", "--tug", asset("vessels/tugs/rastar_3200w.toml").to_str().expect("p"), "--speed-kn", "-5", "--quiet"]);
    let t = text(&o);
    assert!(!t.contains("unexpected argument") && t.contains("(0, 30] kn"), "{t}");
}

#[test]
fn degenerate_physics_is_refused_by_check() {
    let dir = scratch("degenerate");
    let cases: [(&str, String, &str); 4] = [
        ("dt", SHORT.replace("dt_s = 0.02", "dt_s = 1.0"), "scenario.dt_s"),
        ("interval", SHORT.replace("output_interval_s = 1.0", "output_interval_s = 0.03"), "scenario.output_interval_s"),
        (
            "late event",
            format!("{SHORT}\n[[event]]\nt_s = 1e300\ntype = \"set_rudder\"\nvessel = \"tanker\"\ndeg = 10.0\n"),
            "event[0].t_s",
        ),
        (
            "drive order to a tanker",
            format!("{SHORT}\n[[event]]\nt_s = 1.0\ntype = \"set_throttle\"\nvessel = \"tanker\"\nunit = 0\nfrac = 1.0\n"),
            "event[0].type",
        ),
    ];
    for (what, body, field) in cases {
        let p = write_scenario(&dir, "s.toml", &body);
        let (code, t) = check_code(&p);
        assert_eq!(code, 2, "{what}: {t}");
        assert!(t.contains(field), "{what}: {t}");
    }
    // A unit the tug does not have.
    let standby = std::fs::read_to_string(asset("scenarios/escort_standby_10kn.toml"))
        .expect("scenario")
        .replace("../vessels/", &format!("{}/", asset("vessels").display()))
        .replace("../towlines/", &format!("{}/", asset("towlines").display()));
    let p = dir.join("u.toml");
    std::fs::write(&p, format!("{standby}\n[[event]]\nt_s = 1.0\ntype = \"set_throttle\"\nvessel = \"tug\"\nunit = 7\nfrac = 1.0\n"))
        .expect("write");
    let (code, t) = check_code(&p);
    assert_eq!(code, 2, "{t}");
    assert!(t.contains("event[0].unit") && t.contains("2 propulsion units"), "{t}");
    std::fs::write(&p, standby.replace("chord_over_length = 0.99", "chord_over_length = 1.05")).expect("write");
    let (code, t) = check_code(&p);
    assert_eq!(code, 2, "{t}");
}

#[test]
fn a_write_error_names_the_file_and_keeps_the_summary() {
    let dir = scratch("disk-full");
    let p =
        write_scenario(&dir, "s.toml", &format!("{SHORT}\n[[event]]\nt_s = 5.0\ntype = \"set_rudder\"\nvessel = \"tanker\"\ndeg = 10.0\n"));
    let out = dir.join("out");
    std::fs::create_dir_all(&out).expect("out");
    // /dev/full answers every write with "No space left on device".
    std::os::unix::fs::symlink("/dev/full", out.join("events.log")).expect("symlink");
    let o = run(&["run", p.to_str().expect("p"), "--headless", "--out", out.to_str().expect("p")]);
    let t = text(&o);
    assert_eq!(o.status.code(), Some(1), "{t}");
    assert!(t.contains("events.log"), "the file is named: {t}");
    // What could be kept is: the rows up to the failure and a summary saying why.
    let s = json(&out.join("summary.json"));
    assert!(s["error"].as_str().is_some_and(|e| e.contains("events.log")), "{s}");
    let rows = std::fs::read_to_string(out.join("timeseries.csv")).expect("csv").lines().count();
    assert!(rows >= 6, "rows to t = 5 s kept ({rows})");
    let _ = std::fs::remove_file(out.join("events.log"));
}

#[test]
fn a_reused_output_folder_loses_the_earlier_runs_files() {
    let dir = scratch("reuse");
    let out = dir.join("out");
    std::fs::create_dir_all(&out).expect("out");
    std::fs::write(out.join("run.json"), "{}").expect("write");
    std::fs::write(out.join("fig7a_trajectory.png"), "stale").expect("write");
    std::fs::write(out.join("notes.txt"), "mine").expect("write");
    let p = write_scenario(&dir, "s.toml", SHORT);
    let o = run(&["run", p.to_str().expect("p"), "--headless", "--out", out.to_str().expect("p")]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(!out.join("fig7a_trajectory.png").exists(), "the stale plot is gone");
    assert!(out.join("notes.txt").exists(), "a file that is not a run output stays");
}

#[test]
fn interrupted_tools_stop_with_130_and_leave_no_cut_file() {
    let dir = scratch("interrupt");
    let input = dir.join("cases.csv");
    let mut f = std::fs::File::create(&input).expect("create");
    writeln!(f, "l_m,h_m,L_m,W_N_per_m,EA_N").expect("w");
    for k in 0..400_000 {
        writeln!(f, "{},-6.6,80,31.13,2.265e8", 40.0 + f64::from(k % 400) * 0.1).expect("w");
    }
    drop(f);
    let out = dir.join("out.csv");
    let mut child = bin()
        .args(["towline", "solve", "--cases", input.to_str().expect("p"), "--out", out.to_str().expect("p")])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawn");
    std::thread::sleep(Duration::from_millis(600));
    let _ = std::process::Command::new("kill").args(["-INT", &child.id().to_string()]).status();
    let status = child.wait().expect("wait");
    if status.code() == Some(130) {
        assert!(!out.exists(), "no cut output");
    } else {
        // It finished before the signal: then the file is whole.
        assert!(status.success());
        assert_eq!(std::fs::read_to_string(&out).expect("out").lines().count(), 400_001);
    }
    let leftovers: Vec<_> =
        std::fs::read_dir(&dir).expect("dir").flatten().filter(|e| e.file_name().to_string_lossy().contains(".tmp-")).collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn a_closed_pipe_is_not_an_error() {
    let dir = scratch("pipe");
    let input = dir.join("cases.csv");
    let mut body = String::from("l_m,h_m,L_m,W_N_per_m,EA_N\n");
    for k in 0..20_000 {
        body.push_str(&format!("{},-6.6,80,31.13,2.265e8\n", 40.0 + f64::from(k % 400) * 0.1));
    }
    std::fs::write(&input, body).expect("write");
    let mut child = bin()
        .args(["towline", "solve", "--cases", input.to_str().expect("p")])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let mut stdout = child.stdout.take().expect("stdout");
    let mut buf = [0u8; 64];
    let _ = std::io::Read::read(&mut stdout, &mut buf);
    drop(stdout);
    let o = child.wait_with_output().expect("wait");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("Broken pipe") && !err.contains("panicked"), "{err}");
    assert_ne!(o.status.code(), Some(101));
}

#[test]
fn escort_polar_without_any_equilibrium_says_so_instead_of_printing_nan() {
    let dir = scratch("polar4");
    let o = run(&[
        "escort",
        "polar",
        "--tug",
        asset("vessels/tugs/rastar_3200w.toml").to_str().expect("p"),
        "--speed-kn",
        "4",
        "--azimuths",
        "30,40",
        "--rpm",
        "100",
        "--quiet",
        "--out",
        dir.to_str().expect("p"),
    ]);
    let t = text(&o);
    assert!(!t.contains("NaN"), "{t}");
    let summary = json(&dir.join("summary.json"));
    if summary["equilibria"] == 0 {
        assert_eq!(o.status.code(), Some(1), "{t}");
        assert!(t.contains("no equilibrium found"), "{t}");
    } else {
        assert!(o.status.success(), "{t}");
    }
    let csv = std::fs::read_to_string(dir.join("polar.csv")).expect("csv");
    assert!(!csv.contains("NaN"), "{csv}");
}

/// A reader that goes away before the output is written (`tugsim … | head`): every printing
/// command ends quietly with exit 0, never a panic.
#[test]
fn a_reader_that_goes_away_is_not_an_error() {
    let ex = asset("exercises/propulsion_failure_arrest.toml");
    let ex = ex.to_str().expect("path");
    for args in [vec!["exercise", "list"], vec!["exercise", "brief", ex], vec!["towline", "solve", "--help"], vec!["--help"]] {
        let mut child = bin().args(&args).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("spawn");
        // Close our end of the pipe before the child writes: its first write meets EPIPE.
        drop(child.stdout.take());
        let o = child.wait_with_output().expect("wait");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(o.status.success() && !err.contains("panicked"), "{args:?}: {:?} {err}", o.status);
    }
}
