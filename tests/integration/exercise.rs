//! Exercises: the shipped exercises run headless with and without the demonstration
//! controller, `assess` reproduces `assessment.json`, bad exercise files are refused with their
//! location, instructor overrides keep the automatic verdict, and rewind branches replay.

use std::path::Path;

use crate::support::{asset, bin, json, run, scratch, text};

fn exercise(name: &str) -> String {
    asset(&format!("exercises/{name}.toml")).display().to_string()
}

/// `tugsim rewind FROM --at AT --out OUT EXTRA…`.
fn rewind(from: &Path, at: &str, out: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["rewind", from.to_str().expect("path"), "--at", at, "--out", out.to_str().expect("path")];
    args.extend_from_slice(extra);
    run(&args)
}

fn run_exercise(name: &str, out: &Path, extra: &[&str]) -> serde_json::Value {
    let ex = exercise(name);
    let db = out.parent().expect("parent").join("records.sqlite");
    let db = db.to_str().expect("path").to_string();
    let mut args = vec!["exercise", "run", ex.as_str(), "--headless", "--out", out.to_str().expect("path"), "--db", db.as_str()];
    args.extend_from_slice(extra);
    let o = run(&args);
    assert!(o.status.success(), "{}", text(&o));
    json(&out.join("assessment.json"))
}

fn criterion<'a>(a: &'a serde_json::Value, id: &str) -> &'a serde_json::Value {
    a["criteria"].as_array().expect("criteria").iter().find(|c| c["id"] == id).unwrap_or_else(|| panic!("no criterion {id}"))
}

#[test]
fn the_exercises_are_listed_and_briefed_with_every_criterion() {
    let o = run(&["exercise", "list"]);
    assert!(o.status.success(), "{}", text(&o));
    let t = text(&o);
    for name in ["Stand-by and indirect steering", "Propulsion failure, arrest", "Steering failure, heading hold"] {
        assert!(t.contains(name), "{t}");
    }
    let o = run(&["exercise", "brief", &exercise("propulsion_failure_arrest")]);
    let t = text(&o);
    assert!(o.status.success(), "{t}");
    for id in ["arrest_time", "head_reach", "line_below_swl", "heel_limit", "no_contact", "line_intact"] {
        assert!(t.contains(&format!("[{id}]")), "{id} missing from the brief:\n{t}");
    }
    assert!(t.contains("at most 1400 s") && t.contains("Objectives:") && t.contains("Limits:"), "{t}");
}

#[test]
fn indirect_steering_passes_with_the_controller_and_fails_without_a_trainee() {
    let d = scratch("ex-steering");
    let demo = run_exercise("standby_indirect_steering", &d.join("demo"), &["--autopilot", "--trainee", "Demo"]);
    assert_eq!(demo["passed"], true, "{demo:#}");
    assert_eq!(demo["score"], 100.0);
    assert_eq!(demo["trainee"], "Demo");
    assert_eq!(demo["validated"], false, "automatic scores are advisory until validated");
    assert!(criterion(&demo, "steering_force")["value"].as_f64().expect("value") >= 60.0);
    let idle = run_exercise("standby_indirect_steering", &d.join("idle"), &[]);
    assert_eq!(idle["passed"], false);
    let c = criterion(&idle, "steering_force");
    assert_eq!(c["passed"], false);
    // An achievement never reached is breached at the end of its phase (the whole run, 1800 s).
    assert_eq!(c["first_breach_s"], 1800.0, "{c:#}");
    assert!(idle["score"].as_f64().expect("score") < 100.0);
    // Both attempts are in the records, with their scores, and each folder has its report.
    let db = d.join("records.sqlite");
    let o = run(&["history", "--db", db.to_str().expect("path"), "--json"]);
    assert!(o.status.success(), "{}", text(&o));
    let h: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    let scores: Vec<f64> = h["attempts"].as_array().expect("attempts").iter().map(|a| a["score"].as_f64().expect("score")).collect();
    assert_eq!(scores.len(), 2, "{h:#}");
    assert!(scores.contains(&100.0) && scores.iter().any(|s| *s < 100.0), "{scores:?}");
    for run in ["demo", "idle"] {
        let html = std::fs::read_to_string(d.join(run).join("report.html")).expect("report.html");
        assert!(html.contains("steering_force"), "{run}: the report lists the criteria");
    }
}

#[test]
fn the_heading_hold_passes_with_the_controller_and_fails_without_a_trainee() {
    let d = scratch("ex-heading");
    let demo = run_exercise("steering_failure_heading_hold", &d.join("demo"), &["--autopilot"]);
    assert_eq!(demo["passed"], true, "{demo:#}");
    let hold = criterion(&demo, "heading_hold");
    assert!(hold["value"].as_f64().expect("value") <= 10.0, "{hold:#}");
    let idle = run_exercise("steering_failure_heading_hold", &d.join("idle"), &[]);
    let c = criterion(&idle, "heading_hold");
    assert_eq!(c["passed"], false, "with the rudder jammed and nobody on the tug the ship swings away: {c:#}");
    // The jam is at 120 s; the first breach is when the swing first passes 10°, inside the 10 minutes.
    let breach = c["first_breach_s"].as_f64().expect("breach");
    assert!(breach > 126.0 && breach < 720.0, "{breach}");
    let csv = std::fs::read_to_string(d.join("idle/timeseries.csv")).expect("csv");
    let mut rows = csv::Reader::from_reader(csv.as_bytes());
    let k = rows.headers().expect("header").iter().position(|h| h == "tanker_psi_deg").expect("heading column");
    let psi = |t: f64| {
        csv::Reader::from_reader(csv.as_bytes())
            .records()
            .map(|r| r.expect("row"))
            .find(|r| (r[0].parse::<f64>().expect("t") - t).abs() < 1e-6)
            .map(|r| r[k].parse::<f64>().expect("psi"))
            .expect("row")
    };
    // At the breach the heading is 10° off the one at the jam; one row earlier it was not.
    let (h0, hb, hp) = (psi(120.0), psi(breach), psi(breach - 1.0));
    assert!((hb - h0).abs() > 10.0 && (hp - h0).abs() <= 10.0, "{h0} {hp} {hb}");
}

#[test]
fn without_a_trainee_the_arrest_fails_when_its_time_runs_out_after_the_random_failure() {
    let d = scratch("ex-arrest");
    let a = run_exercise("propulsion_failure_arrest", &d.join("a"), &[]);
    let b = run_exercise("propulsion_failure_arrest", &d.join("b"), &[]);
    let failure = |a: &serde_json::Value| {
        a["events"].as_array().expect("events").iter().find(|e| e["kind"] == "trigger").expect("the failure fired")["t_s"]
            .as_f64()
            .expect("t")
    };
    let t_fail = failure(&a);
    // Drawn in the window [120, 300] s, the same for every attempt (the seed is in the file).
    assert!((120.0..=300.0).contains(&t_fail), "{t_fail}");
    assert_eq!(t_fail, failure(&b));
    let arrest = criterion(&a, "arrest_time");
    assert_eq!(arrest["passed"], false);
    assert!(arrest["value"].is_null(), "never arrested: {arrest:#}");
    let breach = arrest["first_breach_s"].as_f64().expect("breach");
    // Breached when the 1 400 s allowed after the failure ran out (the log's 0.01 s resolution).
    assert!((breach - (t_fail + 1400.0)).abs() < 0.02, "breach {breach}, failure {t_fail}");
    assert_eq!(std::fs::read(d.join("a/timeseries.csv")).expect("csv"), std::fs::read(d.join("b/timeseries.csv")).expect("csv"));
}

#[test]
fn assess_recomputes_the_assessment_json_of_a_run_folder() {
    let d = scratch("ex-assess");
    let out = d.join("demo");
    let a = run_exercise("propulsion_failure_arrest", &out, &["--autopilot"]);
    let o = run(&["assess", out.to_str().expect("path"), "--exercise", &exercise("propulsion_failure_arrest"), "--json"]);
    assert!(o.status.success(), "{}", text(&o));
    let again: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    assert_eq!(again, a);
    // The demonstration passes: the ship arrested in time, the line below its SWL throughout
    // (the controller's 30 s change to direct braking keeps it loaded: no snatch).
    assert_eq!(a["passed"], true, "{a:#}");
    assert_eq!(criterion(&a, "arrest_time")["passed"], true, "{a:#}");
    assert!(criterion(&a, "line_below_swl")["value"].as_f64().expect("peak") <= 165.0);
    assert_eq!(criterion(&a, "no_contact")["passed"], true);
    // A retake from before the failure, with no commands after it: its own attempt, linked.
    let db = d.join("records.sqlite");
    let o = rewind(&out, "100", &d.join("retake"), &["--db", db.to_str().expect("path")]);
    assert!(o.status.success(), "{}", text(&o));
    let r = json(&d.join("retake/assessment.json"));
    assert_eq!(r["branch_of"]["step"], 5000);
    assert!(d.join("retake/report.html").exists());
    let o = run(&["history", "--db", db.to_str().expect("path"), "--json"]);
    let h: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    let attempts = h["attempts"].as_array().expect("attempts");
    assert_eq!(attempts.len(), 2, "{h:#}");
    assert!(attempts.iter().any(|a| !a["branch_parent"].is_null()), "the retake links to its parent: {h:#}");
}

#[test]
fn an_instructor_override_keeps_the_automatic_verdict() {
    let d = scratch("ex-override");
    let out = d.join("idle");
    run_exercise("standby_indirect_steering", &out, &[]);
    let ex = exercise("standby_indirect_steering");
    let o = run(&[
        "assess",
        out.to_str().expect("path"),
        "--exercise",
        &ex,
        "--override",
        "steering_force=pass:held the force by hand for the briefing",
        "--by",
        "J. Instructor",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let a = json(&out.join("assessment.json"));
    let c = criterion(&a, "steering_force");
    assert_eq!(c["passed"], true);
    assert_eq!(c["automatic_passed"], false);
    assert_eq!(c["override"]["by"], "J. Instructor");
    assert_eq!(a["passed"], true);
    // Recomputing keeps the override (it lives in overrides.json).
    let o = run(&["assess", out.to_str().expect("path"), "--exercise", &ex, "--json"]);
    let again: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    assert_eq!(criterion(&again, "steering_force")["override"]["remark"], "held the force by hand for the briefing");
    let o = run(&["assess", out.to_str().expect("path"), "--exercise", &ex, "--override", "nonesuch=pass:x"]);
    assert!(!o.status.success() && text(&o).contains("no criterion \"nonesuch\""), "{}", text(&o));
}

/// Writes a copy of an exercise with one edit, beside the shipped ones (so its relative
/// scenario path resolves).
fn edited(name: &str, from: &str, to: &str, tag: &str) -> std::path::PathBuf {
    let text = std::fs::read_to_string(asset(&format!("exercises/{name}.toml"))).expect("read");
    assert!(text.contains(from), "{from}");
    let p = asset(&format!("exercises/.test-{tag}-{}.toml", std::process::id()));
    std::fs::write(&p, text.replacen(from, to, 1)).expect("write");
    p
}

#[test]
fn bad_exercise_files_are_refused_with_file_line_and_field() {
    let cases = [
        (
            "channel",
            "channel = \"towline_tension_max_t\"",
            "channel = \"towline_tension_peak_t\"",
            "criterion[2].channel",
            "no recorded channel \"towline_tension_peak_t\"",
        ),
        (
            "unit",
            "at_most = 165.0\nunit = \"t\"",
            "at_most = 165.0\nunit = \"m\"",
            "criterion[2].unit",
            "\"m\" is a length, but the quantity is a force",
        ),
        (
            "trigger",
            "trigger = \"failure\"\nweight = 3.0",
            "trigger = \"failur\"\nweight = 3.0",
            "criterion[0].trigger",
            "unknown trigger \"failur\"",
        ),
        ("kind", "kind = \"time_to\"", "kind = \"time_until\"", "criterion[0].kind", "unknown value \"time_until\""),
        ("autopilot", "at = \"failure\"", "at = \"later\"", "autopilot[0].at", "not a trigger of this exercise"),
    ];
    for (tag, from, to, field, message) in cases {
        let p = edited("propulsion_failure_arrest", from, to, tag);
        let o = bin().args(["exercise", "brief", p.to_str().expect("path")]).output().expect("run");
        let t = text(&o);
        let _ = std::fs::remove_file(&p);
        assert!(!o.status.success(), "{tag}: accepted");
        let name = p.file_name().expect("name").to_string_lossy().into_owned();
        let line = t.lines().find(|l| l.contains(field)).unwrap_or_else(|| panic!("{tag}: no {field} in\n{t}"));
        let line = line.trim_start_matches("error: ");
        // file:line:column: field: message
        let mut parts = line.splitn(4, ':');
        assert!(parts.next().is_some_and(|f| f.ends_with(&name)), "{tag}: {line}");
        assert!(parts.next().is_some_and(|l| l.trim().parse::<usize>().is_ok()), "{tag}: {line}");
        assert!(parts.next().is_some_and(|c| c.trim().parse::<usize>().is_ok()), "{tag}: {line}");
        assert!(line.contains(message), "{tag}: {line}");
    }
}

#[test]
fn rewind_keep_reproduces_the_run_and_drop_takes_control_at_the_moment() {
    let d = scratch("ex-rewind");
    let scenario = asset("scenarios/kvlcc2_zigzag_10_10.toml");
    let orig = d.join("orig");
    let o = run(&["run", scenario.to_str().expect("path"), "--headless", "--out", orig.to_str().expect("path")]);
    assert!(o.status.success(), "{}", text(&o));
    let csv = |p: &Path| std::fs::read_to_string(p.join("timeseries.csv")).expect("csv");
    let rewind = |from: &Path, at: &str, out: &Path, then: &str| {
        let o = run(&["rewind", from.to_str().expect("path"), "--at", at, "--out", out.to_str().expect("path"), "--then", then]);
        assert!(o.status.success(), "{}", text(&o));
    };
    rewind(&orig, "60", &d.join("keep"), "keep");
    assert_eq!(csv(&d.join("keep")), csv(&orig), "keep: the original's outputs byte for byte");
    rewind(&orig, "60", &d.join("drop"), "drop");
    let (a, b) = (csv(&orig), csv(&d.join("drop")));
    // Rows at 0 … 60 s (one per second, and the header) are the same; later ones differ.
    let head = |s: &str| s.lines().take(62).collect::<Vec<_>>().join("\n");
    assert_eq!(head(&a), head(&b));
    assert_ne!(a, b, "the zig-zag's later rudder orders were dropped");
    let rec = json(&d.join("drop/run.json"));
    assert_eq!(rec["branch_of"]["step"], 3000);
    assert!(rec["branch_of"]["run"].as_str().expect("run").ends_with("orig"));
    // A branch of the branch, and its replay, byte for byte.
    rewind(&d.join("drop"), "30", &d.join("drop2"), "keep");
    assert_eq!(csv(&d.join("drop2")), b);
    let o = run(&["replay", d.join("drop2").to_str().expect("path"), "--out", d.join("replay").to_str().expect("path")]);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(csv(&d.join("replay")), b);
    let o = run(&["rewind", orig.to_str().expect("path"), "--at", "1e6", "--out", d.join("late").to_str().expect("path")]);
    assert!(!o.status.success() && text(&o).contains("ends at"), "{}", text(&o));
}

#[test]
fn a_retake_with_no_trainee_commands_meets_the_same_triggers_and_reproduces_the_run() {
    let d = scratch("ex-rearm");
    let orig = d.join("orig");
    let a = run_exercise("propulsion_failure_arrest", &orig, &[]);
    let trigger = |p: &Path| {
        let log = std::fs::read_to_string(p.join("events.log")).expect("events.log");
        log.lines().find(|l| l.contains("EXERCISE: trigger")).map(str::to_string).expect("the failure trigger is logged")
    };
    let t_fail: f64 = trigger(&orig).split(" s ").next().expect("time").trim().parse().expect("time");
    let csv = |p: &Path| std::fs::read(p.join("timeseries.csv")).expect("csv");
    // From before the seeded failure (it is re-armed at the same time) and after it (it is in
    // the replayed journal): with no trainee command to drop, both retakes are the run itself.
    for (tag, at) in [("before", t_fail / 2.0), ("after", t_fail + 120.0)] {
        let out = d.join(tag);
        let db = d.join("db.sqlite");
        let o = rewind(&orig, &format!("{at}"), &out, &["--then", "drop", "--db", db.to_str().expect("path")]);
        assert!(o.status.success(), "{}", text(&o));
        assert_eq!(trigger(&out), trigger(&orig), "{tag}: the trigger fires as it did");
        assert!(csv(&out) == csv(&orig), "{tag}: the retake's rows differ from the run's");
        let b = json(&out.join("assessment.json"));
        assert_eq!(b["criteria"], a["criteria"], "{tag}");
        assert_eq!(b["branch_of"]["step"].as_u64(), Some((at / 0.02).round() as u64));
    }
}
