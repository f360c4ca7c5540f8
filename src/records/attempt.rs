//! Writing one attempt: its trainee and exercise rows, the attempt keyed by its run folder's
//! absolute path (inserted, or updated when the folder was recorded before), its verdicts, and
//! the links between a branch and the attempt it branched from, whichever was recorded first.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use rusqlite::{Connection, OptionalExtension as _, Transaction, TransactionBehavior, params};

use super::assessment::{Assessment, Criterion};

/// The key of a run folder: its absolute path with links resolved.
pub(super) fn run_key(run_dir: &Path) -> Result<String> {
    let p = std::fs::canonicalize(run_dir).with_context(|| format!("cannot find the run folder {}", run_dir.display()))?;
    Ok(p.display().to_string())
}

/// The key of a branch's parent folder: as written when absolute; a relative one is looked for
/// from the working directory, then beside the branch's own folder; a folder that is not found
/// (any more) keeps the path as written.
fn parent_key(parent: &str, run_dir: &Path) -> String {
    let p = Path::new(parent);
    let mut candidates: Vec<PathBuf> = vec![p.to_path_buf()];
    if p.is_relative()
        && let Some(beside) = run_dir.parent()
    {
        candidates.push(beside.join(p));
    }
    candidates.iter().find_map(|c| std::fs::canonicalize(c).ok()).map_or_else(|| parent.to_string(), |c| c.display().to_string())
}

/// Records the attempt (see [`super::Records::record_attempt`]).
pub(super) fn record(conn: &mut Connection, run_dir: &Path, value: &serde_json::Value) -> Result<i64> {
    let a = Assessment::from_value(value)?;
    let run = run_key(run_dir)?;
    let branch_of = a.branch_of.as_ref().map(|b| parent_key(&b.run, run_dir));
    let criteria_json = serde_json::to_string(value.get("criteria").unwrap_or(&serde_json::Value::Array(Vec::new())))?;

    let tx = conn.transaction_with_behavior(TransactionBehavior::Immediate)?;
    let trainee_id: Option<i64> = match &a.trainee {
        Some(name) => Some(tx.query_row(
            "INSERT INTO trainees (name) VALUES (?1) ON CONFLICT (name) DO UPDATE SET name = excluded.name RETURNING id",
            [name],
            |r| r.get(0),
        )?),
        None => None,
    };
    let exercise_id: i64 = tx.query_row(
        "INSERT INTO exercises (name, file, sha256) VALUES (?1, ?2, ?3)
         ON CONFLICT (sha256) DO UPDATE SET name = excluded.name, file = excluded.file RETURNING id",
        (&a.exercise, &a.exercise_file, &a.exercise_sha256),
        |r| r.get(0),
    )?;
    let parent: Option<i64> = match &branch_of {
        Some(p) => tx.query_row("SELECT id FROM attempts WHERE run_dir = ?1 AND run_dir != ?2", [p, &run], |r| r.get(0)).optional()?,
        None => None,
    };
    let id: i64 = tx.query_row(
        "INSERT INTO attempts (trainee_id, exercise_id, run_dir, started_utc, completed, passed, score, validated,
                               criteria_json, branch_of_run, branch_step, branch_parent_id, recorded_utc)
         VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))
         ON CONFLICT (run_dir) DO UPDATE SET
             trainee_id = excluded.trainee_id, exercise_id = excluded.exercise_id, started_utc = excluded.started_utc,
             completed = excluded.completed, passed = excluded.passed, score = excluded.score, validated = excluded.validated,
             criteria_json = excluded.criteria_json, branch_of_run = excluded.branch_of_run, branch_step = excluded.branch_step,
             branch_parent_id = excluded.branch_parent_id, recorded_utc = excluded.recorded_utc
         RETURNING id",
        params![
            trainee_id,
            exercise_id,
            run,
            a.started_utc,
            a.completed,
            a.passed,
            a.score,
            a.validated,
            criteria_json,
            branch_of,
            a.branch_of.as_ref().and_then(|b| b.step),
            parent
        ],
        |r| r.get(0),
    )?;
    write_verdicts(&tx, id, &a.criteria)?;
    // Branches recorded before this, their parent, link to it now.
    tx.execute(
        "UPDATE attempts SET branch_parent_id = ?1 WHERE branch_of_run = ?2 AND id != ?1 AND branch_parent_id IS NULL",
        params![id, run],
    )?;
    // Trainees and exercises that an update left without attempts go.
    tx.execute("DELETE FROM trainees WHERE id NOT IN (SELECT trainee_id FROM attempts WHERE trainee_id IS NOT NULL)", [])?;
    tx.execute("DELETE FROM exercises WHERE id NOT IN (SELECT exercise_id FROM attempts)", [])?;
    tx.commit()?;
    Ok(id)
}

fn write_verdicts(tx: &Transaction<'_>, attempt: i64, criteria: &[Criterion]) -> Result<()> {
    tx.execute("DELETE FROM verdicts WHERE attempt_id = ?1", [attempt])?;
    let mut insert = tx.prepare(
        "INSERT INTO verdicts (attempt_id, position, criterion, description, value, threshold, comparison, unit, weight,
                               automatic_passed, passed, first_breach_s, remark, override_by)
         VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14)",
    )?;
    for (position, c) in criteria.iter().enumerate() {
        let o = c.overridden.as_ref();
        insert.execute(params![
            attempt,
            i64::try_from(position)?,
            c.id,
            c.description,
            c.value,
            c.threshold,
            c.comparison,
            c.unit,
            c.weight,
            c.automatic_passed,
            c.passed,
            c.first_breach_s,
            o.and_then(|o| o.remark.as_deref()),
            o.and_then(|o| o.by.as_deref()),
        ])?;
    }
    Ok(())
}
