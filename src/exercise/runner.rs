//! Running an exercise headless (`tugsim exercise run FILE --headless [--autopilot]`): the
//! scenario with the exercise's triggers (fixed and window triggers scheduled at the start,
//! condition triggers tested on each recorded row) and, with `--autopilot`, the demonstration
//! commands (the tug's escort controller acting as the trainee); then the assessment from the
//! folder's records (`assessment.json`), exactly what `tugsim assess` recomputes.
//! `exercise.json` in the folder names the exercise, the trainee and the start time.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result, anyhow};
use serde::{Deserialize, Serialize};
use tugsim_sim::run::Run;

use super::assessment::{Assessment, BranchOf, RunFacts, assess, read_overrides, read_series};
use super::file::{Exercise, read_exercise};
use crate::headless::TelemetryOptions;
use crate::output::RunRecord;

/// `exercise.json`: what the folder is an attempt at.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AttemptInfo {
    /// The exercise file.
    pub exercise_file: String,
    /// Its SHA-256 when the attempt was made.
    pub exercise_sha256: String,
    /// Trainee (none for a demonstration).
    pub trainee: Option<String>,
    /// Start (UTC, RFC 3339).
    pub started_utc: String,
    /// The escort controller acted as the trainee.
    pub autopilot: bool,
    /// The parent attempt of a retake.
    pub branch_of: Option<BranchOf>,
}

/// Reads an exercise, every problem as one error.
pub fn load(path: &Path) -> Result<Exercise> {
    read_exercise(path).map_err(|p| anyhow!("{p}"))
}

/// Now, UTC, to the second.
pub fn now_utc() -> String {
    jiff::Timestamp::now().round(jiff::Unit::Second).map_or_else(|_| jiff::Timestamp::now().to_string(), |t| t.to_string())
}

/// Options of an exercise run.
#[derive(Clone, Debug, Default)]
pub struct ExerciseRunOptions {
    /// Trainee name.
    pub trainee: Option<String>,
    /// Output folder.
    pub out: Option<PathBuf>,
    /// The escort controller acts as the trainee.
    pub autopilot: bool,
    /// The records database (none: not recorded).
    pub db: Option<PathBuf>,
}

/// The default folder of an attempt: `runs/<exercise file stem>/<UTC time>[-<trainee>]`.
pub fn default_out(ex: &Exercise, trainee: Option<&str>) -> PathBuf {
    let stem = ex.file.file_stem().map_or_else(|| "exercise".into(), |s| s.to_string_lossy().into_owned());
    let when = now_utc().replace([':', '-'], "");
    let who = trainee
        .map(|t| format!("-{}", t.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect::<String>()))
        .unwrap_or_default();
    PathBuf::from("runs").join(stem).join(format!("{when}{who}"))
}

/// Runs an exercise headless; writes the folder and `assessment.json`; returns the assessment.
pub fn run_headless(path: &Path, opts: &ExerciseRunOptions) -> Result<(Assessment, PathBuf, ExitCode)> {
    let ex = load(path)?;
    let out = opts.out.clone().unwrap_or_else(|| default_out(&ex, opts.trainee.as_deref()));
    let mut run = Run::new(&ex.scenario).map_err(|e| anyhow!("{}: {e}", ex.scenario_file.display()))?;
    let record = RunRecord::for_scenario(&ex.scenario_file)?;
    let scenario = ex.scenario.clone();
    let mut driver = super::driver::ExerciseDriver::start(ex, &mut run, opts.trainee.clone(), opts.autopilot)?;
    std::fs::create_dir_all(&out).with_context(|| format!("cannot create {}", out.display()))?;
    let code = crate::headless::drive(run, &out, record, &scenario, &TelemetryOptions::default(), false, &mut |run, folder| {
        driver.after_step(run, folder)
    })?;
    let mut assessment = driver.finish(&out)?;
    file_attempt(&out, &mut assessment, opts.db.as_deref())?;
    Ok((assessment, out, code))
}

/// Files a finished attempt: the `validated` flag from the records database (the instructor's
/// validation of this exact criteria set), `assessment.json`, the attempt in the database and
/// `report.html`. A database that cannot be opened or written, or a report that cannot be made,
/// is reported on stderr and in the returned notes; the run folder is written regardless.
pub fn file_attempt(dir: &Path, a: &mut Assessment, db: Option<&Path>) -> Result<Vec<String>> {
    let mut notes = Vec::new();
    let mut records = match db.map(crate::records::Records::open) {
        Some(Ok(r)) => Some(r),
        Some(Err(e)) => {
            notes.push(format!("the attempt is not recorded: {e:#}"));
            None
        }
        None => None,
    };
    if let Some(r) = &records {
        match r.is_validated(&a.exercise_sha256) {
            Ok(v) => a.validated = v,
            Err(e) => notes.push(format!("cannot read the criteria's validation: {e:#}")),
        }
    }
    write_assessment(dir, a)?;
    if let Some(r) = &mut records
        && let Err(e) = r.record_attempt(dir, &serde_json::to_value(&*a)?)
    {
        notes.push(format!("the attempt is not recorded: {e:#}"));
    }
    if let Err(e) = crate::report::write_report(dir) {
        notes.push(format!("no report.html: {e:#}"));
    }
    for n in &notes {
        eprintln!("warning: {n}");
    }
    Ok(notes)
}

/// Writes `assessment.json`.
pub fn write_assessment(dir: &Path, a: &Assessment) -> Result<()> {
    crate::files::write_atomic(&dir.join("assessment.json"), serde_json::to_string_pretty(a)?.as_bytes())
}

/// The assessment of a run folder against an exercise, from its recorded rows and events.
pub fn assess_folder(ex: &Exercise, run_dir: &Path) -> Result<Assessment> {
    let series = read_series(ex, run_dir)?;
    let info: Option<AttemptInfo> = match std::fs::read_to_string(run_dir.join("exercise.json")) {
        Ok(text) => Some(
            serde_json::from_str(&text)
                .with_context(|| format!("{}: not an exercise attempt record", run_dir.join("exercise.json").display()))?,
        ),
        Err(_) => None,
    };
    let summary: serde_json::Value = std::fs::read_to_string(run_dir.join("summary.json"))
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok())
        .unwrap_or(serde_json::Value::Null);
    let facts = RunFacts {
        trainee: info.as_ref().and_then(|i| i.trainee.clone()),
        started_utc: info.as_ref().map(|i| i.started_utc.clone()).unwrap_or_default(),
        completed: summary.get("completed").and_then(serde_json::Value::as_bool).unwrap_or(false),
        branch_of: info.as_ref().and_then(|i| i.branch_of.clone()),
        validated: false,
    };
    let overrides = read_overrides(run_dir)?;
    Ok(assess(ex, &series, &facts, &overrides))
}

/// Prints an assessment's verdict, one line per criterion.
pub fn print_verdict(a: &Assessment, out: &Path) {
    println!(
        "{}: {} — score {:.0}/100{}",
        a.exercise,
        if a.passed { "PASSED" } else { "NOT PASSED" },
        a.score,
        if a.validated { "" } else { " (criteria not validated)" }
    );
    for c in &a.criteria {
        let value = c.value.map_or_else(|| "—".to_string(), |v| format!("{v:.1}"));
        let cmp = match c.comparison {
            super::file::Comparison::AtMost => "≤",
            super::file::Comparison::AtLeast => "≥",
        };
        let breach = c.first_breach_s.map_or_else(String::new, |t| format!(", breached at {t:.0} s"));
        println!("  {} {:<24} {value} {} (needs {cmp} {} {}){breach}", if c.passed { "✓" } else { "✗" }, c.id, c.unit, c.threshold, c.unit);
    }
    println!("outputs in {}", out.display());
}

/// `tugsim exercise list`: the exercises in a folder, one line each (hidden files, such as an
/// editor's or a test's scratch copies, are not listed).
pub fn list(dir: &Path) -> Result<()> {
    let hidden = |p: &Path| p.file_name().is_some_and(|n| n.to_string_lossy().starts_with('.'));
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .with_context(|| format!("cannot read {}", dir.display()))?
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml") && !hidden(p))
        .collect();
    files.sort();
    for f in files {
        match load(&f) {
            Ok(ex) => println!("{:<44} {}", ex.name, f.display()),
            Err(e) => println!("{:<44} {} (does not read: {})", "?", f.display(), e.to_string().lines().next().unwrap_or("")),
        }
    }
    Ok(())
}

/// `tugsim exercise brief FILE`: the candidate's start card.
pub fn brief(path: &Path) -> Result<()> {
    let ex = load(path)?;
    let b = &ex.brief;
    println!("{}\n{}\n", b.title, "=".repeat(b.title.chars().count()));
    println!("{}\n", b.summary);
    for (head, items) in [("Objectives", &b.objectives), ("Conditions", &b.conditions), ("Limits", &b.limits)] {
        if !items.is_empty() {
            println!("{head}:");
            for i in items {
                println!("  - {i}");
            }
            println!();
        }
    }
    println!("Assessment criteria (weight):");
    for c in &ex.criteria {
        let cmp = match c.comparison {
            super::file::Comparison::AtMost => "at most",
            super::file::Comparison::AtLeast => "at least",
        };
        println!("  [{}] {} — {cmp} {} {} ({}; {}) ×{}", c.id, c.description, c.threshold, c.unit, c.quantity(), c.phase_text(), c.weight);
    }
    println!(
        "\nThe score is the weighted share of the criteria met; automatic scores are advisory until an instructor validates the criteria."
    );
    Ok(())
}

/// `tugsim assess RUN_DIR --exercise FILE [--json]`.
pub fn assess_command(run_dir: &Path, exercise: &Path, json: bool, overrides: &[String], by: Option<&str>) -> Result<()> {
    let ex = load(exercise)?;
    if !overrides.is_empty() {
        let mut current = read_overrides(run_dir)?;
        for o in overrides {
            let (id, rest) = o.split_once('=').ok_or_else(|| anyhow!("--override {o}: expected ID=pass:REMARK or ID=fail:REMARK"))?;
            let (verdict, remark) = rest.split_once(':').unwrap_or((rest, ""));
            let passed = match verdict {
                "pass" => true,
                "fail" => false,
                v => return Err(anyhow!("--override {o}: verdict \"{v}\" is not pass or fail")),
            };
            if !ex.criteria.iter().any(|c| c.id == id) {
                return Err(anyhow!("--override {o}: the exercise has no criterion \"{id}\""));
            }
            if remark.trim().is_empty() {
                return Err(anyhow!("--override {o}: an override needs a remark (ID={verdict}:why)"));
            }
            current.retain(|(i, _)| i != id);
            current.push((
                id.to_string(),
                super::assessment::Override { passed, remark: remark.to_string(), by: by.unwrap_or("instructor").to_string() },
            ));
        }
        super::assessment::write_overrides(run_dir, &current)?;
    }
    let a = assess_folder(&ex, run_dir)?;
    if !overrides.is_empty() {
        write_assessment(run_dir, &a)?;
    }
    if json {
        println!("{}", serde_json::to_string_pretty(&a)?);
    } else {
        print_verdict(&a, run_dir);
    }
    Ok(())
}
