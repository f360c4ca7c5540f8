//! Scripted commands from a JSON Lines file (`[scenario] events_file`): the same run as the
//! same commands in `[[event]]` tables, a run's journal scripted into another run, and every
//! bad line refused with its file, line and field.

use std::path::{Path, PathBuf};

use crate::support::{json, run, scratch, text, write_scenario};

const BASE: &str = r#"[scenario]
name = "events file"
duration_s = 60.0
dt_s = 0.02
output_interval_s = 1.0
@EVENTS_FILE@
[[vessel]]
name = "tanker"
file = "@VESSELS@/kvlcc2.toml"
[vessel.initial]
speed_kn = 10.0
propeller = "self_propulsion"
"#;

fn scenario(dir: &Path, name: &str, events_file: Option<&str>, tables: &str) -> PathBuf {
    let line = events_file.map_or(String::new(), |f| format!("events_file = \"{f}\""));
    write_scenario(dir, name, &(BASE.replace("@EVENTS_FILE@", &line) + tables))
}

fn headless(p: &Path, out: &Path) -> std::process::Output {
    run(&["run", p.to_str().expect("p"), "--headless", "--out", out.to_str().expect("p")])
}

/// (t_s, deg): a zigzag of rudder orders, some at the same time as each other.
const ORDERS: &[(f64, f64)] = &[(0.0, 5.0), (7.5, -10.0), (7.5, -12.0), (20.04, 20.0), (33.3, 0.0), (41.0, -35.0)];

#[test]
fn an_events_file_runs_as_the_same_commands_in_event_tables() {
    let dir = scratch("events-file-same");
    let tables: String =
        ORDERS.iter().map(|(t, d)| format!("[[event]]\nt_s = {t}\ntype = \"set_rudder\"\nvessel = \"tanker\"\ndeg = {d}\n")).collect();
    let lines: String = ORDERS
        .iter()
        .map(|(t, d)| format!("{{\"t_s\": {t}, \"command\": {{\"type\": \"set_rudder\", \"vessel\": \"tanker\", \"deg\": {d}}}}}\n\n"))
        .collect();
    std::fs::write(dir.join("orders.jsonl"), lines).expect("write");
    let with_tables = scenario(&dir, "tables.toml", None, &tables);
    let with_file = scenario(&dir, "file.toml", Some("orders.jsonl"), "");
    let (a, b) = (dir.join("a"), dir.join("b"));
    for (p, out) in [(&with_tables, &a), (&with_file, &b)] {
        let o = headless(p, out);
        assert!(o.status.success(), "{}", text(&o));
    }
    for f in ["timeseries.csv", "journal.jsonl", "events.log"] {
        let (x, y) = (std::fs::read(a.join(f)).expect("a"), std::fs::read(b.join(f)).expect("b"));
        assert!(x == y, "{f} differs between [[event]] tables and the events file");
    }
    // The orders were applied (the last one, −35°, ends the run with the rudder hard over)
    // and at equal times in the order written.
    let log = std::fs::read_to_string(b.join("events.log")).expect("log");
    let i10 = log.find("rudder -10.0°").expect("the −10° order");
    let i12 = log.find("rudder -12.0°").expect("the −12° order");
    assert!(i10 < i12, "{log}");
    assert!(log.contains("rudder -35.0°"), "{log}");
    // The events file is an input of the run: hashed, and a replay refuses an edited one.
    let record = json(&b.join("run.json"));
    let inputs = record["inputs"].as_array().expect("inputs");
    assert!(inputs.iter().any(|i| i["path"].as_str().is_some_and(|p| p.ends_with("orders.jsonl"))), "{record}");
    let replay = run(&["replay", b.to_str().expect("p"), "--out", dir.join("r").to_str().expect("p")]);
    assert!(replay.status.success(), "{}", text(&replay));
    assert_eq!(std::fs::read(b.join("timeseries.csv")).expect("b"), std::fs::read(dir.join("r/timeseries.csv")).expect("r"));
    std::fs::write(dir.join("orders.jsonl"), "").expect("edit");
    let refused = run(&["replay", b.to_str().expect("p"), "--out", dir.join("r2").to_str().expect("p")]);
    assert!(!refused.status.success(), "a replay against an edited events file must be refused");
}

#[test]
fn a_runs_journal_scripts_the_same_commands_into_another_run() {
    let dir = scratch("events-file-journal");
    let tables: String =
        ORDERS.iter().map(|(t, d)| format!("[[event]]\nt_s = {t}\ntype = \"set_rudder\"\nvessel = \"tanker\"\ndeg = {d}\n")).collect();
    let first = scenario(&dir, "first.toml", None, &tables);
    let a = dir.join("a");
    assert!(headless(&first, &a).status.success());
    // The journal as it stands (lines stamped with `step`).
    std::fs::copy(a.join("journal.jsonl"), dir.join("script.jsonl")).expect("copy");
    let second = scenario(&dir, "second.toml", Some("script.jsonl"), "");
    let b = dir.join("b");
    let o = headless(&second, &b);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(std::fs::read(a.join("timeseries.csv")).expect("a"), std::fs::read(b.join("timeseries.csv")).expect("b"));
}

fn check_with_lines(name: &str, lines: &str) -> (Option<i32>, String) {
    let dir = scratch(name);
    std::fs::write(dir.join("bad.jsonl"), lines).expect("write");
    let p = scenario(&dir, "s.toml", Some("bad.jsonl"), "");
    let o = run(&["check", p.to_str().expect("p")]);
    (o.status.code(), text(&o))
}

#[test]
fn every_bad_line_of_an_events_file_is_refused_with_its_line_and_field() {
    let ok = r#"{"t_s": 1.0, "command": {"type": "set_rudder", "vessel": "tanker", "deg": 5.0}}"#;
    let cases: &[(&str, &str, &[&str])] = &[
        ("syntax", r#"{"t_s": 1.0, "command": {"type": "set_rudder""#, &["bad.jsonl:2:", "expected"]),
        (
            "range",
            r#"{"t_s": 1.0, "command": {"type": "set_rudder", "vessel": "tanker", "deg": 500.0}}"#,
            &["bad.jsonl:2:1: command:", "rudder angle"],
        ),
        (
            "vessel",
            r#"{"t_s": 1.0, "command": {"type": "set_rudder", "vessel": "tankr", "deg": 5.0}}"#,
            &["bad.jsonl:2:1: command.vessel:", "no vessel named \"tankr\""],
        ),
        (
            "tug-order-to-tanker",
            r#"{"t_s": 1.0, "command": {"type": "set_azimuth", "vessel": "tanker", "unit": 0, "deg": 5.0}}"#,
            &["bad.jsonl:2:1: command.type:", "is a tanker"],
        ),
        (
            "after-end",
            r#"{"t_s": 600.0, "command": {"type": "set_rudder", "vessel": "tanker", "deg": 5.0}}"#,
            &["bad.jsonl:2:1: t_s:", "after the end of the run"],
        ),
        ("negative", r#"{"t_s": -1.0, "command": {"type": "set_rudder", "vessel": "tanker", "deg": 5.0}}"#, &["t_s: must be ≥ 0"]),
        ("both", r#"{"t_s": 1.0, "step": 50, "command": {"type": "set_rudder", "vessel": "tanker", "deg": 5.0}}"#, &["not both"]),
        ("neither", r#"{"command": {"type": "set_rudder", "vessel": "tanker", "deg": 5.0}}"#, &["bad.jsonl:2:1: t_s: missing"]),
        (
            "unknown-key",
            r#"{"t_s": 1.0, "comand": {"type": "set_rudder", "vessel": "tanker", "deg": 5.0}}"#,
            &["bad.jsonl:2:", "unknown field `comand`"],
        ),
        (
            "unknown-command-key",
            r#"{"t_s": 1.0, "command": {"type": "set_rudder", "vessel": "tanker", "dg": 5.0}}"#,
            &["bad.jsonl:2:", "unknown field `dg`"],
        ),
        (
            "unknown-type",
            r#"{"t_s": 1.0, "command": {"type": "set_rudderr", "vessel": "tanker", "deg": 5.0}}"#,
            &["bad.jsonl:2:", "unknown variant `set_rudderr`"],
        ),
    ];
    for (name, bad, wanted) in cases {
        let (code, t) = check_with_lines(&format!("events-bad-{name}"), &format!("{ok}\n{bad}\n{ok}\n"));
        assert_eq!(code, Some(2), "{name}: {t}");
        for w in *wanted {
            assert!(t.contains(w), "{name}: expected {w:?} in:\n{t}");
        }
        assert_eq!(t.matches("bad.jsonl:").count(), 1, "{name}: only the bad line is reported:\n{t}");
    }
    // A file that is not there is reported at the scenario's `events_file` key.
    let dir = scratch("events-missing");
    let p = scenario(&dir, "s.toml", Some("absent.jsonl"), "");
    let o = run(&["check", p.to_str().expect("p")]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("s.toml:6:15: scenario.events_file:"), "{}", text(&o));
}
