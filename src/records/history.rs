//! The attempts as recorded, and their summary per trainee and exercise version (the exercise
//! file's content, by SHA-256: scores under other criteria are not compared).

use std::collections::BTreeMap;

use anyhow::Result;
use rusqlite::Connection;
use serde::Serialize;

/// One recorded attempt.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AttemptRow {
    pub id: i64,
    pub trainee: Option<String>,
    pub exercise: String,
    pub exercise_file: String,
    pub exercise_sha256: String,
    pub started_utc: String,
    pub completed: bool,
    pub passed: bool,
    pub score: Option<f64>,
    pub validated: bool,
    /// The run folder (absolute path).
    pub run_dir: String,
    /// The recorded attempt this one branched from.
    pub branch_parent: Option<i64>,
    /// The step it branched at.
    pub branch_step: Option<i64>,
    pub recorded_utc: String,
}

/// The attempts of one trainee on one exercise version.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SummaryRow {
    pub trainee: Option<String>,
    pub exercise: String,
    pub exercise_file: String,
    pub exercise_sha256: String,
    pub attempts: usize,
    pub passed_attempts: usize,
    /// The highest score of the attempts (none when none has a score).
    pub best_score: Option<f64>,
    /// The score of the attempt started last.
    pub latest_score: Option<f64>,
    pub latest_started_utc: String,
    /// An instructor has validated this exercise version.
    pub exercise_validated: bool,
}

/// What `tugsim history` shows.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct History {
    /// Oldest first (by start time, then by id).
    pub attempts: Vec<AttemptRow>,
    /// By trainee, then exercise name.
    pub summary: Vec<SummaryRow>,
}

/// The attempts of `trainee` (exact name) on the exercise with content `sha256`, either or both
/// absent for all.
pub(super) fn query(conn: &Connection, trainee: Option<&str>, sha256: Option<&str>) -> Result<History> {
    let mut stmt = conn.prepare(
        "SELECT a.id, t.name, e.name, e.file, e.sha256, a.started_utc, a.completed, a.passed, a.score, a.validated,
                a.run_dir, a.branch_parent_id, a.branch_step, a.recorded_utc,
                EXISTS (SELECT 1 FROM validations v WHERE v.exercise_sha256 = e.sha256)
         FROM attempts a JOIN exercises e ON e.id = a.exercise_id LEFT JOIN trainees t ON t.id = a.trainee_id
         WHERE (?1 IS NULL OR t.name = ?1) AND (?2 IS NULL OR e.sha256 = ?2)
         ORDER BY a.started_utc, a.id",
    )?;
    let rows = stmt.query_map((trainee, sha256), |r| {
        Ok((
            AttemptRow {
                id: r.get(0)?,
                trainee: r.get(1)?,
                exercise: r.get(2)?,
                exercise_file: r.get(3)?,
                exercise_sha256: r.get(4)?,
                started_utc: r.get(5)?,
                completed: r.get(6)?,
                passed: r.get(7)?,
                score: r.get(8)?,
                validated: r.get(9)?,
                run_dir: r.get(10)?,
                branch_parent: r.get(11)?,
                branch_step: r.get(12)?,
                recorded_utc: r.get(13)?,
            },
            r.get::<_, bool>(14)?,
        ))
    })?;
    let mut attempts = Vec::new();
    let mut groups: BTreeMap<(Option<String>, String, String), SummaryRow> = BTreeMap::new();
    for row in rows {
        let (a, exercise_validated) = row?;
        let s = groups.entry((a.trainee.clone(), a.exercise.clone(), a.exercise_sha256.clone())).or_insert_with(|| SummaryRow {
            trainee: a.trainee.clone(),
            exercise: a.exercise.clone(),
            exercise_file: a.exercise_file.clone(),
            exercise_sha256: a.exercise_sha256.clone(),
            attempts: 0,
            passed_attempts: 0,
            best_score: None,
            latest_score: None,
            latest_started_utc: String::new(),
            exercise_validated,
        });
        // Rows come oldest first: each one is the latest so far.
        s.attempts += 1;
        s.passed_attempts += usize::from(a.passed);
        s.best_score = match (s.best_score, a.score) {
            (Some(b), Some(x)) => Some(b.max(x)),
            (b, x) => b.or(x),
        };
        s.latest_score = a.score;
        s.latest_started_utc.clone_from(&a.started_utc);
        attempts.push(a);
    }
    Ok(History { attempts, summary: groups.into_values().collect() })
}
