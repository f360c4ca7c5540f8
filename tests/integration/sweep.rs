//! `tugsim sweep`: the same table from every way of running a sweep (parallel with 1 or 2 jobs,
//! one case at a time then `--collect`, the library's `Sweep::run_case` and `table_csv`), a
//! failing case reported in its row while the others run, resume, and bad sweep files.

use std::path::{Path, PathBuf};

use crate::support::{asset, json, run, scratch, text};

const BASE: &str = "scenarios/escort_propulsion_failure_10kn_baseline.toml";

/// A sweep of 4 short cases (60 s) of the baseline failure manoeuvre: failure at 10 or 20 s, the
/// controller's lever limit 0.6 or 1.5; 1.5 is out of the reader's range [0, 1], so cases 1 and 3
/// fail.
fn small_sweep(dir: &Path) -> PathBuf {
    let p = dir.join("small.toml");
    let body = format!(
        r#"[sweep]
name = "small"
kind = "scenario"
base = "{}"

[parameters]
"scenario.duration_s" = 60.0
"manoeuvre.start_s" = [10.0, 20.0]
"escort_controller.0.max_lever" = [0.6, 1.5]

[outputs]
collect = ["simulated_s", "max_tension_t", "max_tug_heel_deg", "line_broken"]
"#,
        asset(BASE).display()
    );
    std::fs::write(&p, body).unwrap();
    p
}

fn sweep(args: &[&str]) -> std::process::Output {
    let mut a = vec!["sweep"];
    a.extend_from_slice(args);
    run(&a)
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The table's rows as maps column -> field (plain CSV: the fixture's fields hold no comma
/// except inside a quoted error, which is the last column).
fn table(csv: &str) -> Vec<std::collections::BTreeMap<String, String>> {
    let mut r = csv::Reader::from_reader(csv.as_bytes());
    let header: Vec<String> = r.headers().unwrap().iter().map(str::to_string).collect();
    r.records().map(|rec| header.iter().cloned().zip(rec.unwrap().iter().map(str::to_string)).collect()).collect()
}

/// The base scenario with the values of a case written in by hand, run by `tugsim run`.
fn reference_summary(dir: &Path, start_s: &str, lever: &str) -> serde_json::Value {
    let body = read(&asset(BASE))
        .replace("duration_s = 1500.0", "duration_s = 60.0")
        .replace("start_s = 30.0", &format!("start_s = {start_s}"))
        .replace("max_lever = 0.75", &format!("max_lever = {lever}"));
    // Its files named from the assets folder, as the base's relative paths name them.
    let body = body.replace("\"../", &format!("\"{}/", asset("").display()));
    let scenario = dir.join(format!("reference_{start_s}.toml"));
    std::fs::write(&scenario, body).unwrap();
    let out = dir.join(format!("ref_{start_s}"));
    let o = run(&["run", s(&scenario), "--headless", "--out", s(&out)]);
    assert!(o.status.success(), "{}", text(&o));
    json(&out.join("summary.json"))
}

#[test]
fn jobs_1_and_2_give_the_same_table_with_failing_cases_in_their_rows() {
    let dir = scratch("sweep-jobs");
    let file = small_sweep(&dir);
    let (a, b) = (dir.join("a"), dir.join("b"));
    let o1 = sweep(&[s(&file), "--jobs", "1", "--out", s(&a)]);
    let o2 = sweep(&[s(&file), "--jobs", "2", "--out", s(&b), "--quiet"]);
    // Two of the four cases fail: the exit status says how many.
    assert_eq!(o1.status.code(), Some(2), "{}", text(&o1));
    assert_eq!(o2.status.code(), Some(2), "{}", text(&o2));
    let t1 = read(&a.join("sweep.csv"));
    assert_eq!(t1, read(&b.join("sweep.csv")), "the table does not depend on --jobs");

    let rows = table(&t1);
    assert_eq!(
        t1.lines().next().unwrap(),
        "case,scenario.duration_s,manoeuvre.start_s,escort_controller.0.max_lever,simulated_s,max_tension_t,max_tug_heel_deg,line_broken,error"
    );
    let grid: Vec<(&str, &str, &str)> =
        rows.iter().map(|r| (r["case"].as_str(), r["manoeuvre.start_s"].as_str(), r["escort_controller.0.max_lever"].as_str())).collect();
    assert_eq!(grid, [("0", "10", "0.6"), ("1", "10", "1.5"), ("2", "20", "0.6"), ("3", "20", "1.5")], "the last parameter varies fastest");
    // The failing cases: the reader's message, located at the base file's max_lever line.
    let line = read(&asset(BASE)).lines().position(|l| l.starts_with("max_lever")).unwrap() + 1;
    for r in [&rows[1], &rows[3]] {
        let e = &r["error"];
        assert!(e.contains(&format!("escort_propulsion_failure_10kn_baseline.toml:{line}:")), "{e}");
        assert!(e.contains("max_lever") && e.contains("must be in [0, 1], got 1.5"), "{e}");
        assert!(r["max_tension_t"].is_empty() && r["simulated_s"].is_empty(), "a failed case has no outputs: {r:?}");
    }
    // The others ran, and their values are those of the same scenario run by `tugsim run`.
    for (r, start) in [(&rows[0], "10.0"), (&rows[2], "20.0")] {
        assert!(r["error"].is_empty(), "{r:?}");
        let reference = reference_summary(&dir, start, "0.6");
        assert_eq!(r["simulated_s"].parse::<f64>().unwrap(), 60.0);
        assert_eq!(r["max_tension_t"].parse::<f64>().unwrap(), reference["max_tension_t"].as_f64().unwrap(), "{r:?}");
        assert_eq!(r["max_tug_heel_deg"].parse::<f64>().unwrap(), reference["max_tug_heel_deg"].as_f64().unwrap());
        assert_eq!(r["line_broken"], reference["line_broken"].to_string());
    }
    // Each case's folder holds the run's outputs and its row.
    for f in ["timeseries.csv", "summary.json", "row.json", "scenario.toml"] {
        assert!(a.join("cases/0000").join(f).is_file(), "{f}");
    }
    assert!(!a.join("cases/0001/summary.json").exists(), "a case refused by the reader has no run");
    assert!(a.join("cases/0001/row.json").is_file());
}

#[test]
fn single_cases_then_collect_and_the_library_give_the_same_table() {
    let dir = scratch("sweep-cases");
    let file = small_sweep(&dir);
    let whole = dir.join("whole");
    let o = sweep(&[s(&file), "--jobs", "2", "--out", s(&whole), "--quiet"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let reference = read(&whole.join("sweep.csv"));

    // A job array: one process per case, then the collection.
    let parts = dir.join("parts");
    for i in [3, 0, 2] {
        let o = sweep(&[s(&file), "--case", &i.to_string(), "--out", s(&parts)]);
        assert_eq!(o.status.code(), Some(i32::from(i % 2 == 1)), "{}", text(&o));
    }
    let o = sweep(&[s(&file), "--collect", s(&parts)]);
    assert!(!o.status.success(), "a case is missing");
    assert!(text(&o).contains("1 of 4 cases have no row yet") && text(&o).contains(": 1\n"), "{}", text(&o));
    assert_eq!(table(&read(&parts.join("sweep.csv"))).len(), 3);
    let o = sweep(&[s(&file), "--case", "1", "--out", s(&parts)]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    let o = sweep(&[s(&file), "--collect", s(&parts)]);
    assert_eq!(o.status.code(), Some(2), "two failed cases: {}", text(&o));
    assert_eq!(read(&parts.join("sweep.csv")), reference);
    let o = sweep(&[s(&file), "--case", "4", "--out", s(&parts)]);
    assert!(!o.status.success() && text(&o).contains("has 4 cases, numbered 0 to 3"), "{}", text(&o));
    let o = sweep(&[s(&file), "--collect", s(&dir.join("nowhere"))]);
    assert!(o.status.code() == Some(1) && text(&o).contains("no such folder"), "{}", text(&o));

    // The library, as the Python package drives it: rows through their JSON.
    let lib = tugsim::sweep::Sweep::read(&file).unwrap().with_out_dir(dir.join("lib"));
    assert_eq!(lib.case_count(), 4);
    assert_eq!(lib.columns(), reference.lines().next().unwrap().split(',').collect::<Vec<_>>());
    let rows: Vec<tugsim::sweep::CaseRow> =
        (0..4).rev().map(|i| tugsim::sweep::CaseRow::from_json(&lib.run_case(i).to_json()).unwrap()).collect();
    assert_eq!(tugsim::sweep::table_csv(&lib, &rows), reference);
    assert!(rows.iter().all(|r| r.ok() != r.outputs.is_empty()), "failed rows have no outputs, the others all");
    let past = lib.run_case(9);
    assert!(past.error.unwrap().contains("past the last case"));
}

#[test]
fn a_second_run_skips_the_done_cases() {
    let dir = scratch("sweep-resume");
    let file = small_sweep(&dir);
    let out = dir.join("out");
    let o = sweep(&[s(&file), "--jobs", "2", "--out", s(&out), "--quiet"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let first = read(&out.join("sweep.csv"));
    let stamp = |i: usize| std::fs::metadata(out.join(format!("cases/000{i}/row.json"))).unwrap().modified().unwrap();
    let before: Vec<_> = (0..4).map(stamp).collect();
    // Case 2 as if the machine had stopped during it: no row.
    std::fs::remove_file(out.join("cases/0002/row.json")).unwrap();
    std::thread::sleep(std::time::Duration::from_millis(20));
    let o = sweep(&[s(&file), "--jobs", "2", "--out", s(&out), "--quiet"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("skipped 3 done cases"), "{}", text(&o));
    assert!(text(&o).contains("(1 run, 3 done before, 2 failed)"), "{}", text(&o));
    for i in [0, 1, 3] {
        assert_eq!(stamp(i), before[i], "case {i} was not run again");
    }
    assert!(stamp(2) > before[2], "case 2 ran again");
    assert_eq!(read(&out.join("sweep.csv")), first);
    // A row of another sweep's values is not this case's: the case runs again.
    let row = read(&out.join("cases/0000/row.json")).replace("10.0", "11.0");
    std::fs::write(out.join("cases/0000/row.json"), row).unwrap();
    let o = sweep(&[s(&file), "--jobs", "1", "--out", s(&out), "--quiet", "--retry-failed"]);
    assert!(text(&o).contains("skipped 1 done cases") && text(&o).contains("(3 run, 1 done before, 2 failed)"), "{}", text(&o));
    assert_eq!(read(&out.join("sweep.csv")), first);
}

#[test]
fn a_polar_sweep_gives_the_polar_command_s_summary() {
    let dir = scratch("sweep-polar");
    let polar = dir.join("polar.toml");
    std::fs::write(
        &polar,
        format!(
            "tug = \"{}\"\nline_length_m = 80.0\nspeed_kn = 10.0\nazimuths = [30, 90, 150]\nrpm = [150, 213]\n",
            asset("vessels/tugs/rastar_3200w.toml").display()
        ),
    )
    .unwrap();
    let file = dir.join("envelope.toml");
    std::fs::write(
        &file,
        "[sweep]\nname = \"envelope\"\nkind = \"polar\"\nbase = \"polar.toml\"\n[parameters]\nspeed_kn = [0.0, 8.0]\nline_length_m = { from = 60, to = 100, step = 40 }\n[outputs]\ncollect = [\"max_steering_force_t\", \"max_braking_force_t\", \"capability_points\"]\n",
    )
    .unwrap();
    let out = dir.join("out");
    let o = sweep(&[s(&file), "--out", s(&out), "--quiet"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    let rows = table(&read(&out.join("sweep.csv")));
    assert_eq!(rows.len(), 4);
    for r in &rows[..2] {
        assert!(r["error"].contains("escort speed 0 kn"), "{r:?}");
    }
    for (r, length) in [(&rows[2], "60"), (&rows[3], "100")] {
        assert_eq!((r["speed_kn"].as_str(), r["line_length_m"].as_str()), ("8", length));
        let reference = dir.join(format!("ref_{length}"));
        let o = run(&[
            "escort",
            "polar",
            "--tug",
            "assets/vessels/tugs/rastar_3200w.toml",
            "--speed-kn",
            "8",
            "--line-length-m",
            length,
            "--azimuths",
            "30,90,150",
            "--rpm",
            "150,213",
            "--quiet",
            "--out",
            s(&reference),
        ]);
        assert!(o.status.success(), "{}", text(&o));
        let j = json(&reference.join("summary.json"));
        for k in ["max_steering_force_t", "max_braking_force_t", "capability_points"] {
            assert_eq!(r[k].parse::<f64>().unwrap(), j[k].as_f64().unwrap(), "{k}");
        }
        assert_eq!(
            read(&out.join(format!("cases/000{}/polar.csv", if length == "60" { 2 } else { 3 }))),
            read(&reference.join("polar.csv"))
        );
    }
}

#[test]
fn bad_sweep_files_are_reported_at_their_lines() {
    let dir = scratch("sweep-bad");
    let base = asset(BASE).display().to_string();
    let cases: [(&str, String, &[&str]); 6] = [
        (
            "unknown path",
            format!(
                "[sweep]\nname = \"x\"\nkind = \"scenario\"\nbase = \"{base}\"\n[parameters]\n\"manoeuvre.start_x\" = [1.0]\n[outputs]\ncollect = [\"max_tension_t\"]\n"
            ),
            &[":6:1: parameters.manoeuvre.start_x: `manoeuvre` has no `start_x`"],
        ),
        (
            "index past the end",
            format!(
                "[sweep]\nname = \"x\"\nkind = \"scenario\"\nbase = \"{base}\"\n[parameters]\nvessel.2.initial.speed_kn = [1.0]\n[outputs]\ncollect = [\"max_tension_t\"]\n"
            ),
            &[":6:18: parameters.vessel.2.initial.speed_kn:", "index 2 is past the last (1)"],
        ),
        (
            "bad range and empty list",
            format!(
                "[sweep]\nname = \"x\"\nkind = \"scenario\"\nbase = \"{base}\"\n[parameters]\n\"manoeuvre.start_s\" = {{ from = 10, to = 0, step = 5 }}\n\"scenario.duration_s\" = []\n[outputs]\ncollect = [\"max_tension_t\"]\n"
            ),
            &[":6:23: parameters.manoeuvre.start_s: step 5 goes away", ":7:25: parameters.scenario.duration_s: an empty list"],
        ),
        (
            "missing base and outputs, unknown kind",
            "[sweep]\nname = \"x\"\nkind = \"sceanrio\"\nbase = \"nowhere.toml\"\n[parameters]\n".to_string(),
            &[
                ":3:8: sweep.kind: unknown value \"sceanrio\"",
                ":4:1: sweep.base: cannot read the base file nowhere.toml",
                "outputs: missing required field",
            ],
        ),
        ("syntax", "[sweep\nname = 1\n".to_string(), &[":1:"]),
        (
            "duplicate output and a typo",
            format!(
                "[sweep]\nname = \"x\"\nkind = \"scenario\"\nbase = \"{base}\"\n[parameters]\n[outputs]\ncollect = [\"a\", \"a\"]\ncolect = 1\n"
            ),
            &[":7:11: outputs.collect: `a` is listed twice", ":8:1: outputs.colect: unknown field; did you mean `collect`?"],
        ),
    ];
    for (what, body, expected) in cases {
        let f = dir.join("bad.toml");
        std::fs::write(&f, body).unwrap();
        let o = sweep(&[s(&f), "--out", s(&dir.join("out"))]);
        assert_eq!(o.status.code(), Some(1), "{what}: {}", text(&o));
        for e in expected {
            assert!(
                text(&o).contains(&format!("bad.toml{e}")) || (!e.starts_with(':') && text(&o).contains(e)),
                "{what}: expected {e:?} in\n{}",
                text(&o)
            );
        }
        assert!(!dir.join("out").exists(), "{what}: nothing is run");
    }
}
