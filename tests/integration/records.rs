//! Trainee records: `tugsim record`, `tugsim history`, `tugsim validate-exercise` and the
//! [`tugsim::records::Records`] API on hand-written assessments.

use std::path::{Path, PathBuf};
use std::process::Output;
use std::time::Instant;

use serde_json::{Value, json};
use tugsim::records::Records;

use crate::support::{bin, scratch, text};

const SHA_A: &str = "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa";
const SHA_B: &str = "bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb";

/// An assessment as the exercise runner writes it.
fn assessment(trainee: Option<&str>, sha: &str, started: &str, score: f64, passed: bool) -> Value {
    json!({
        "format": "tugsim-assessment-1",
        "exercise": "Propulsion failure, arrest",
        "exercise_file": "assets/exercises/propulsion_failure_arrest.toml",
        "exercise_sha256": sha,
        "trainee": trainee,
        "started_utc": started,
        "completed": true,
        "passed": passed,
        "score": score,
        "validated": false,
        "criteria": [
            { "id": "arrest_time", "description": "Ship below 1 kn within", "value": 1213.0, "threshold": 1100.0,
              "comparison": "at_most", "unit": "s", "weight": 2.0, "passed": passed, "automatic_passed": false,
              "first_breach_s": 1130.0, "override": null },
            { "id": "max_tension", "description": "Line tension at most", "value": 383.0, "threshold": 412.0,
              "comparison": "at_most", "unit": "t", "weight": 1.0, "passed": true, "automatic_passed": true,
              "first_breach_s": null, "override": null }
        ],
        "events": [ { "t_s": 30.0, "text": "FAULT tanker propulsion lost" } ],
        "branch_of": null
    })
}

fn write_run(dir: &Path, name: &str, a: &Value) -> PathBuf {
    let run = dir.join(name);
    std::fs::create_dir_all(&run).unwrap();
    std::fs::write(run.join("assessment.json"), serde_json::to_string_pretty(a).unwrap()).unwrap();
    run
}

fn record(db: &Path, run: &Path) -> Output {
    bin().args(["record", run.to_str().unwrap(), "--db", db.to_str().unwrap()]).output().unwrap()
}

fn recorded(db: &Path, run: &Path) {
    let o = record(db, run);
    assert!(o.status.success(), "{}", text(&o));
}

fn history_json(db: &Path, extra: &[&str]) -> Value {
    let mut args = vec!["history", "--json", "--db", db.to_str().unwrap()];
    args.extend_from_slice(extra);
    let o = bin().args(&args).output().unwrap();
    assert!(o.status.success(), "{}", text(&o));
    serde_json::from_slice(&o.stdout).expect("one JSON object")
}

#[test]
fn two_attempts_are_listed_with_their_best_and_latest_score_and_a_rerecord_updates() {
    let dir = scratch("records-two");
    let db = dir.join("records.sqlite");
    let exercise = dir.join("arrest.toml");
    std::fs::write(&exercise, "[exercise]\nname = \"Propulsion failure, arrest\"\n").unwrap();
    let sha = tugsim::provenance::sha256_of(&exercise).unwrap();
    let first = write_run(&dir, "first", &assessment(Some("A. Smith"), &sha, "2026-12-17T07:00:00Z", 62.5, false));
    let second = write_run(&dir, "second", &assessment(Some("A. Smith"), &sha, "2026-12-17T08:00:00Z", 55.0, false));
    let other = write_run(&dir, "other", &assessment(Some("B. Jones"), SHA_B, "2026-12-17T09:00:00Z", 90.0, true));
    for r in [&first, &second, &other] {
        recorded(&db, r);
    }

    let o = bin().args(["history", "--db", db.to_str().unwrap()]).output().unwrap();
    let table = text(&o);
    assert!(o.status.success(), "{table}");
    for s in ["A. Smith", "B. Jones", "62.5", "55.0", "90.0", "failed", "passed", "best", "latest"] {
        assert!(table.contains(s), "no {s} in:\n{table}");
    }

    let h = history_json(&db, &["--trainee", "A. Smith"]);
    let keys: Vec<&str> = h.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(keys, ["attempts", "summary"]);
    let attempts = h["attempts"].as_array().unwrap();
    assert_eq!(attempts.len(), 2);
    for k in ["id", "trainee", "exercise", "started_utc", "score", "passed", "run_dir", "branch_parent"] {
        assert!(attempts[0].get(k).is_some(), "attempt has no {k}: {}", attempts[0]);
    }
    assert_eq!(attempts[0]["score"], 62.5);
    assert_eq!(attempts[1]["score"], 55.0);
    assert_eq!(h["summary"].as_array().unwrap().len(), 1);
    let s = &h["summary"][0];
    for k in ["trainee", "exercise", "attempts", "best_score", "latest_score"] {
        assert!(s.get(k).is_some(), "summary has no {k}: {s}");
    }
    assert_eq!((s["trainee"].as_str(), s["attempts"].as_u64()), (Some("A. Smith"), Some(2)));
    assert_eq!((s["best_score"].as_f64(), s["latest_score"].as_f64()), (Some(62.5), Some(55.0)));

    // By exercise file: its present content.
    let h = history_json(&db, &["--exercise", exercise.to_str().unwrap()]);
    assert_eq!(h["attempts"].as_array().unwrap().len(), 2, "{h}");
    std::fs::write(&exercise, "[exercise]\nname = \"edited\"\n").unwrap();
    assert_eq!(history_json(&db, &["--exercise", exercise.to_str().unwrap()])["attempts"].as_array().unwrap().len(), 0);

    // An instructor's override, re-recorded: the same attempt, updated.
    let mut a = assessment(Some("A. Smith"), &sha, "2026-12-17T07:00:00Z", 80.0, true);
    a["criteria"][0]["override"] = json!({ "passed": true, "remark": "arrested in shallow water", "by": "Capt. B" });
    write_run(&dir, "first", &a);
    recorded(&db, &first);
    let h = history_json(&db, &["--trainee", "A. Smith"]);
    assert_eq!(h["attempts"].as_array().unwrap().len(), 2);
    assert_eq!((h["attempts"][0]["id"].clone(), h["attempts"][0]["passed"].clone()), (attempts[0]["id"].clone(), json!(true)));
    let s = &h["summary"][0];
    assert_eq!((s["best_score"].as_f64(), s["latest_score"].as_f64()), (Some(80.0), Some(55.0)));
    let conn = rusqlite::Connection::open(&db).unwrap();
    let remark: String = conn
        .query_row("SELECT remark FROM verdicts WHERE criterion = 'arrest_time' AND override_by = 'Capt. B'", [], |r| r.get(0))
        .unwrap();
    assert_eq!(remark, "arrested in shallow water");
    let verdicts: i64 = conn.query_row("SELECT count(*) FROM verdicts", [], |r| r.get(0)).unwrap();
    assert_eq!(verdicts, 6, "two criteria for each of three attempts, none duplicated");
}

#[test]
fn two_processes_recording_at_once_both_land() {
    let dir = scratch("records-concurrent");
    // A fresh database in a folder that does not exist yet: the first two processes create it together.
    let db = dir.join("new").join("records.sqlite");
    let rounds: u32 = 50;
    let runs: Vec<(PathBuf, PathBuf)> = (0..rounds)
        .map(|i| {
            let started = format!("2026-12-17T{:02}:{:02}:00Z", 7 + i / 60, i % 60);
            (
                write_run(&dir, &format!("a{i}"), &assessment(Some("A. Smith"), SHA_A, &started, f64::from(i), false)),
                write_run(&dir, &format!("b{i}"), &assessment(Some("B. Jones"), SHA_A, &started, 100.0 - f64::from(i), true)),
            )
        })
        .collect();
    let t0 = Instant::now();
    for (a, b) in &runs {
        let spawn = |run: &Path| bin().args(["record", run.to_str().unwrap(), "--db", db.to_str().unwrap()]).output().unwrap();
        let (oa, ob) = std::thread::scope(|s| {
            let ha = s.spawn(|| spawn(a));
            let hb = s.spawn(|| spawn(b));
            (ha.join().unwrap(), hb.join().unwrap())
        });
        assert!(oa.status.success(), "{}", text(&oa));
        assert!(ob.status.success(), "{}", text(&ob));
    }
    eprintln!("{} pairs of concurrent `tugsim record` in {:.2} s", rounds, t0.elapsed().as_secs_f64());
    let h = history_json(&db, &[]);
    assert_eq!(h["attempts"].as_array().unwrap().len(), 2 * rounds as usize);
    let summary = h["summary"].as_array().unwrap();
    assert_eq!(summary.len(), 2);
    assert_eq!((summary[0]["trainee"].as_str(), summary[0]["best_score"].as_f64()), (Some("A. Smith"), Some(49.0)));
    assert_eq!((summary[1]["trainee"].as_str(), summary[1]["latest_score"].as_f64()), (Some("B. Jones"), Some(51.0)));
    let conn = rusqlite::Connection::open(&db).unwrap();
    let check: String = conn.query_row("PRAGMA integrity_check", [], |r| r.get(0)).unwrap();
    assert_eq!(check, "ok");
    let mode: String = conn.query_row("PRAGMA journal_mode", [], |r| r.get(0)).unwrap();
    assert_eq!(mode, "wal");
}

#[test]
fn two_connections_writing_back_to_back_all_land() {
    // Harder contention than two processes: two threads, each with its own connection, record
    // 100 attempts each as fast as they can.
    let dir = scratch("records-threads");
    let db = dir.join("records.sqlite");
    let n: u32 = 100;
    let runs: Vec<Vec<PathBuf>> = ["a", "b"]
        .iter()
        .map(|who| {
            (0..n)
                .map(|i| {
                    let started = format!("2026-12-17T07:{:02}:{:02}Z", i / 60, i % 60);
                    write_run(&dir, &format!("{who}{i}"), &assessment(Some(who), SHA_A, &started, f64::from(i), true))
                })
                .collect()
        })
        .collect();
    let t0 = Instant::now();
    std::thread::scope(|s| {
        for folders in &runs {
            let db = &db;
            s.spawn(move || {
                let mut r = Records::open(db).unwrap();
                for f in folders {
                    r.record_attempt(f, &tugsim::records::read_assessment(f).unwrap()).unwrap();
                }
            });
        }
    });
    eprintln!("2 × {n} record_attempt from two connections at once: {:.2} ms each", t0.elapsed().as_secs_f64() * 1e3 / f64::from(2 * n));
    let h = Records::open(&db).unwrap().history(None, None).unwrap();
    assert_eq!(h.attempts.len(), 2 * n as usize);
    assert_eq!(h.summary.iter().map(|s| s.attempts).collect::<Vec<_>>(), [n as usize, n as usize]);
}

#[test]
fn the_database_folder_is_created_and_a_file_that_is_not_a_database_is_refused() {
    let dir = scratch("records-files");
    let run = write_run(&dir, "run", &assessment(None, SHA_A, "2026-12-17T07:00:00Z", 62.5, false));
    let db = dir.join("deep").join("er").join("records.sqlite");
    recorded(&db, &run);
    assert!(db.is_file());
    assert_eq!(history_json(&db, &[])["attempts"][0]["trainee"], Value::Null);

    let not_db = dir.join("notes.sqlite");
    let junk = "these are an instructor's notes, not a database\n".repeat(40);
    std::fs::write(&not_db, &junk).unwrap();
    for mut args in
        [vec!["record", run.to_str().unwrap()], vec!["history"], vec!["validate-exercise", not_db.to_str().unwrap(), "--by", "Capt. B"]]
    {
        args.extend(["--db", not_db.to_str().unwrap()]);
        let o = bin().args(&args).output().unwrap();
        let t = text(&o);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {t}");
        assert!(!t.contains("panicked"), "{t}");
        assert!(t.contains(not_db.to_str().unwrap()) && t.contains("not a database"), "{args:?}: {t}");
    }
    assert_eq!(std::fs::read_to_string(&not_db).unwrap(), junk, "left as it was");

    // Another program's SQLite database is not taken over.
    let foreign = dir.join("foreign.sqlite");
    rusqlite::Connection::open(&foreign).unwrap().execute_batch("CREATE TABLE orders (id INTEGER PRIMARY KEY)").unwrap();
    let o = record(&foreign, &run);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("another program"), "{}", text(&o));
    let mode: String = rusqlite::Connection::open(&foreign).unwrap().query_row("PRAGMA journal_mode", [], |r| r.get(0)).unwrap();
    assert_eq!(mode, "delete", "nothing changed in it");

    // A folder is not a database; an assessment of another format is refused, naming the run.
    let o = record(&dir, &run);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    let odd = write_run(&dir, "odd", &json!({ "format": "tugsim-run-2" }));
    let o = record(&db, &odd);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("odd") && text(&o).contains("tugsim-assessment-1"), "{}", text(&o));
}

#[test]
fn a_branch_links_to_its_parent_whichever_is_recorded_first() {
    let dir = scratch("records-branch");
    let db = dir.join("records.sqlite");
    let parent = write_run(&dir, "parent", &assessment(Some("A. Smith"), SHA_A, "2026-12-17T07:00:00Z", 40.0, false));
    let mut b = assessment(Some("A. Smith"), SHA_A, "2026-12-17T07:30:00Z", 70.0, true);
    b["branch_of"] = json!({ "run": parent.to_str().unwrap(), "step": 20615 });
    let branch = write_run(&dir, "branch", &b);
    // A branch of a branch, naming its parent beside itself, recorded before it.
    let mut c = assessment(Some("A. Smith"), SHA_A, "2026-12-17T07:45:00Z", 75.0, true);
    c["branch_of"] = json!({ "run": "branch", "step": 30000 });
    let twig = write_run(&dir, "twig", &c);
    recorded(&db, &parent);
    recorded(&db, &twig);
    recorded(&db, &branch);
    let h = history_json(&db, &[]);
    let a = h["attempts"].as_array().unwrap();
    assert_eq!(a.len(), 3);
    let id = |run: &Path| {
        let key = std::fs::canonicalize(run).unwrap().display().to_string();
        a.iter().find(|x| x["run_dir"] == key.as_str()).unwrap().clone()
    };
    assert_eq!(id(&parent)["branch_parent"], Value::Null);
    assert_eq!(id(&branch)["branch_parent"], id(&parent)["id"]);
    assert_eq!(id(&branch)["branch_step"], 20615);
    assert_eq!(id(&twig)["branch_parent"], id(&branch)["id"]);
}

#[test]
fn a_validation_holds_for_that_exercise_content_only() {
    let dir = scratch("records-validate");
    let db = dir.join("records.sqlite");
    let mut r = Records::open(&db).unwrap();
    assert!(!r.is_validated(SHA_A).unwrap());
    r.mark_validated(SHA_A, "Capt. B").unwrap();
    assert!(r.is_validated(SHA_A).unwrap());
    assert!(r.is_validated(&SHA_A.to_uppercase()).unwrap(), "hex in either case");
    assert!(!r.is_validated(SHA_B).unwrap());
    assert!(r.mark_validated("not a hash", "Capt. B").is_err());
    assert!(r.mark_validated(SHA_B, "  ").is_err());

    let exercise = dir.join("arrest.toml");
    std::fs::write(&exercise, "[exercise]\nname = \"arrest\"\n").unwrap();
    let o =
        bin().args(["validate-exercise", exercise.to_str().unwrap(), "--by", "Capt. B", "--db", db.to_str().unwrap()]).output().unwrap();
    assert!(o.status.success(), "{}", text(&o));
    let sha = tugsim::provenance::sha256_of(&exercise).unwrap();
    assert!(r.is_validated(&sha).unwrap());
    std::fs::write(&exercise, "[exercise]\nname = \"arrest, edited\"\n").unwrap();
    assert!(!r.is_validated(&tugsim::provenance::sha256_of(&exercise).unwrap()).unwrap(), "an edited file is another criteria set");

    // In-process recording and its cost.
    let run = write_run(&dir, "run", &assessment(Some("A. Smith"), &sha, "2026-12-17T07:00:00Z", 62.5, true));
    let a = tugsim::records::read_assessment(&run).unwrap();
    let n = 20;
    let t0 = Instant::now();
    for _ in 0..n {
        r.record_attempt(&run, &a).unwrap();
    }
    eprintln!("record_attempt: {:.2} ms each (the same folder, {n} times)", t0.elapsed().as_secs_f64() * 1e3 / f64::from(n));
    let h = r.history(Some("A. Smith"), None).unwrap();
    assert_eq!(h.attempts.len(), 1, "re-recorded, not duplicated");
    assert!(h.summary[0].exercise_validated);
}
