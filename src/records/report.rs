//! The records commands: `tugsim history` (a table, or one JSON object), `tugsim record RUN_DIR`
//! and `tugsim validate-exercise FILE --by NAME`.

use std::fmt::Write as _;
use std::path::Path;
use std::process::ExitCode;

use anyhow::Result;

use super::{History, Records};

/// `tugsim history`: the attempts and the summary. A database that does not exist yet is not
/// created: it has no attempts.
pub fn history(db: &Path, trainee: Option<&str>, exercise: Option<&Path>, json: bool) -> Result<ExitCode> {
    let h = if db.exists() { Records::open(db)?.history(trainee, exercise)? } else { History::default() };
    if json {
        println!("{}", serde_json::to_string_pretty(&h)?);
    } else if h.attempts.is_empty() {
        println!("no attempts recorded in {}{}", db.display(), if db.exists() { "" } else { " (no such file yet)" });
    } else {
        print!("{}", table(&h));
    }
    Ok(ExitCode::SUCCESS)
}

/// `tugsim record RUN_DIR`: records (or updates) the attempt from `RUN_DIR/assessment.json`.
pub fn record(db: &Path, run_dir: &Path) -> Result<ExitCode> {
    let value = super::read_assessment(run_dir)?;
    let started = std::time::Instant::now();
    let id = super::record_run(db, run_dir, &value)?;
    let a = super::Assessment::from_value(&value)?;
    println!(
        "attempt {id}: {} on {}: score {}, {} (recorded in {} in {:.0} ms)",
        a.trainee.as_deref().unwrap_or("no trainee named"),
        a.exercise,
        score(a.score),
        verdict(a.completed, a.passed),
        db.display(),
        started.elapsed().as_secs_f64() * 1e3
    );
    Ok(ExitCode::SUCCESS)
}

/// `tugsim validate-exercise FILE --by NAME`: marks the file's present content validated.
pub fn validate(db: &Path, file: &Path, by: &str) -> Result<ExitCode> {
    let sha = crate::provenance::sha256_of(file)?;
    Records::open(db)?.mark_validated(&sha, by)?;
    println!("{}: validated by {} (SHA-256 {sha}), recorded in {}", file.display(), by.trim(), db.display());
    Ok(ExitCode::SUCCESS)
}

fn score(s: Option<f64>) -> String {
    s.map_or_else(|| "—".to_string(), |s| format!("{s:.1}"))
}

fn verdict(completed: bool, passed: bool) -> &'static str {
    match (completed, passed) {
        (_, true) => "passed",
        (true, false) => "failed",
        (false, false) => "incomplete",
    }
}

/// A run folder as shown: relative to the working directory when inside it.
fn shown_dir(dir: &str) -> String {
    let cwd = std::env::current_dir().ok().and_then(|c| std::fs::canonicalize(c).ok());
    cwd.and_then(|c| Path::new(dir).strip_prefix(c).ok().map(|p| p.display().to_string())).unwrap_or_else(|| dir.to_string())
}

/// Rows as aligned columns (the first row is the header), two spaces apart.
fn columns(rows: &[Vec<String>], right: &[bool]) -> String {
    let n = rows.first().map_or(0, Vec::len);
    let widths: Vec<usize> = (0..n).map(|i| rows.iter().map(|r| r.get(i).map_or(0, |c| c.chars().count())).max().unwrap_or(0)).collect();
    let mut out = String::new();
    for r in rows {
        let cells: Vec<String> =
            r.iter().zip(&widths).zip(right).map(|((c, &w), &right)| if right { format!("{c:>w$}") } else { format!("{c:<w$}") }).collect();
        let _ = writeln!(out, "{}", cells.join("  ").trim_end());
    }
    out
}

/// The readable form of `tugsim history`.
pub fn table(h: &History) -> String {
    let name = |t: &Option<String>| t.clone().unwrap_or_else(|| "(none)".to_string());
    let mut rows =
        vec![["id", "trainee", "exercise", "started (UTC)", "score", "result", "branch of", "run folder"].map(String::from).to_vec()];
    rows.extend(h.attempts.iter().map(|a| {
        vec![
            a.id.to_string(),
            name(&a.trainee),
            a.exercise.clone(),
            a.started_utc.clone(),
            score(a.score),
            verdict(a.completed, a.passed).to_string(),
            a.branch_parent.map_or_else(String::new, |p| match a.branch_step {
                Some(s) => format!("{p} @ step {s}"),
                None => p.to_string(),
            }),
            shown_dir(&a.run_dir),
        ]
    }));
    let mut out = columns(&rows, &[true, false, false, false, true, false, false, false]);
    out.push('\n');
    let mut rows = vec![["trainee", "exercise", "version", "attempts", "passed", "best", "latest", "validated"].map(String::from).to_vec()];
    rows.extend(h.summary.iter().map(|s| {
        vec![
            name(&s.trainee),
            s.exercise.clone(),
            s.exercise_sha256.chars().take(12).collect(),
            s.attempts.to_string(),
            s.passed_attempts.to_string(),
            score(s.best_score),
            score(s.latest_score),
            if s.exercise_validated { "yes" } else { "no" }.to_string(),
        ]
    }));
    out.push_str(&columns(&rows, &[false, false, false, true, true, true, true, false]));
    out
}
