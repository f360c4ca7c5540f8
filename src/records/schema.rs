//! The records database's tables and their migrations. The schema version is the file's
//! `PRAGMA user_version` (migration `i` takes it from `i` to `i + 1`); the file is marked as
//! tugsim's by `PRAGMA application_id`, so that the database of another program is refused
//! instead of having tables added to it.

use anyhow::{Result, bail};
use rusqlite::{Connection, TransactionBehavior};

/// `PRAGMA application_id` of a tugsim records database ("TUGS").
pub const APPLICATION_ID: i64 = 0x5455_4753;

/// The schema version this build reads and writes.
pub const SCHEMA_VERSION: i64 = MIGRATIONS.len() as i64;

/// The migrations, in order.
const MIGRATIONS: &[&str] = &[V1];

/// Version 1: trainees, exercises (one row per distinct file content), attempts with their
/// verdicts, validations.
const V1: &str = "
CREATE TABLE trainees (
    id INTEGER PRIMARY KEY,
    name TEXT NOT NULL UNIQUE
);
CREATE TABLE exercises (
    id INTEGER PRIMARY KEY,
    name TEXT NOT NULL,
    file TEXT NOT NULL,
    sha256 TEXT NOT NULL UNIQUE
);
CREATE TABLE attempts (
    id INTEGER PRIMARY KEY,
    trainee_id INTEGER REFERENCES trainees (id),
    exercise_id INTEGER NOT NULL REFERENCES exercises (id),
    run_dir TEXT NOT NULL UNIQUE,
    started_utc TEXT NOT NULL,
    completed INTEGER NOT NULL,
    passed INTEGER NOT NULL,
    score REAL,
    validated INTEGER NOT NULL,
    criteria_json TEXT NOT NULL,
    branch_of_run TEXT,
    branch_step INTEGER,
    branch_parent_id INTEGER REFERENCES attempts (id) ON DELETE SET NULL,
    recorded_utc TEXT NOT NULL
);
CREATE INDEX attempts_by_trainee ON attempts (trainee_id, exercise_id);
CREATE INDEX attempts_by_exercise ON attempts (exercise_id);
CREATE INDEX attempts_by_branch_of ON attempts (branch_of_run);
CREATE TABLE verdicts (
    attempt_id INTEGER NOT NULL REFERENCES attempts (id) ON DELETE CASCADE,
    position INTEGER NOT NULL,
    criterion TEXT NOT NULL,
    description TEXT,
    value REAL,
    threshold REAL,
    comparison TEXT,
    unit TEXT,
    weight REAL,
    automatic_passed INTEGER,
    passed INTEGER NOT NULL,
    first_breach_s REAL,
    remark TEXT,
    override_by TEXT,
    PRIMARY KEY (attempt_id, position)
);
CREATE TABLE validations (
    id INTEGER PRIMARY KEY,
    exercise_sha256 TEXT NOT NULL,
    validated_by TEXT NOT NULL,
    at_utc TEXT NOT NULL,
    UNIQUE (exercise_sha256, validated_by)
);
";

fn marks(conn: &Connection) -> rusqlite::Result<(i64, i64)> {
    let version = conn.query_row("PRAGMA user_version", [], |r| r.get(0))?;
    let app = conn.query_row("PRAGMA application_id", [], |r| r.get(0))?;
    Ok((version, app))
}

/// Refuses the database of another program: one marked by another application id, or one with
/// tables and no mark. Read before anything is written to the file.
pub fn refuse_foreign(conn: &Connection) -> Result<()> {
    // Tables first, then the mark: each read is its own snapshot, and another process's
    // migration writes both in one transaction, so in this order a migration that commits
    // between the two reads is seen as (no tables, marked) — accepted — never as (tables, no
    // mark), which would read as another program's database.
    let tables: i64 = conn.query_row("SELECT count(*) FROM sqlite_master", [], |r| r.get(0))?;
    let (_, app) = marks(conn)?;
    if app == APPLICATION_ID {
        return Ok(());
    }
    if app != 0 {
        bail!("the SQLite database of another program (application id {app:#x}), not tugsim records");
    }
    if tables > 0 {
        bail!("the SQLite database of another program (tables of its own and no tugsim mark), not tugsim records");
    }
    Ok(())
}

/// Brings the schema up to date (nothing to write when it is: no write lock taken).
pub fn migrate(conn: &mut Connection) -> Result<()> {
    if marks(conn)? == (SCHEMA_VERSION, APPLICATION_ID) {
        return Ok(());
    }
    // Another process may be migrating too: take the write lock, then look again.
    let tx = conn.transaction_with_behavior(TransactionBehavior::Immediate)?;
    refuse_foreign(&tx)?;
    let (version, _) = marks(&tx)?;
    let Ok(from) = usize::try_from(version) else { bail!("invalid schema version {version}") };
    if version > SCHEMA_VERSION {
        bail!("written by a newer tugsim (schema version {version}; this one knows up to {SCHEMA_VERSION})");
    }
    if version == SCHEMA_VERSION {
        return Ok(());
    }
    for sql in &MIGRATIONS[from..] {
        tx.execute_batch(sql)?;
    }
    tx.pragma_update(None, "user_version", SCHEMA_VERSION)?;
    tx.pragma_update(None, "application_id", APPLICATION_ID)?;
    tx.commit()?;
    Ok(())
}
