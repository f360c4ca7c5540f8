//! Trainee records: an embedded SQLite database (one file, default [`DEFAULT_DB`]) of every
//! recorded exercise attempt, with its criteria verdicts, and of the instructors' validations of
//! exercise files.
//!
//! * [`Records::open`] creates the file (and its folder) when missing, switches it to write-ahead
//!   logging and waits up to [`BUSY_TIMEOUT`] for another writer, so that several processes
//!   recording at once all land; it refuses, naming the file, a file that is not a database or the
//!   database of another program.
//! * [`Records::record_attempt`] records a run folder's `assessment.json` in one transaction;
//!   recording the same folder again updates its attempt (after an instructor's override).
//! * [`Records::mark_validated`] / [`Records::is_validated`]: an instructor validates a criteria
//!   set, i.e. one exercise file's exact content, by its SHA-256.
//! * [`Records::history`]: the attempts and, per trainee and exercise version, the best and
//!   latest score.
//!
//! The schema is in [`schema`], the assessment's reading in [`assessment`], the writing of an
//! attempt in [`attempt`], the queries in [`history`], the commands' printing in [`report`].

pub mod assessment;
mod attempt;
pub mod history;
pub mod report;
pub mod schema;

use std::path::{Path, PathBuf};
use std::time::Duration;

use anyhow::{Context, Result, bail};
use rusqlite::{Connection, OptionalExtension as _, TransactionBehavior};

pub use assessment::{Assessment, FORMAT};
pub use history::{AttemptRow, History, SummaryRow};

/// The records database used when none is named, relative to the working directory.
pub const DEFAULT_DB: &str = "runs/tugsim.sqlite";

/// How long a writer waits for another one to finish before giving up.
pub const BUSY_TIMEOUT: Duration = Duration::from_secs(10);

/// An open records database.
pub struct Records {
    conn: Connection,
    path: PathBuf,
}

impl Records {
    /// Opens (creating when missing, with its parent folder) the records database at `path`,
    /// in WAL mode with a busy timeout, and brings its schema up to date.
    pub fn open(path: &Path) -> Result<Records> {
        if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
            std::fs::create_dir_all(parent)
                .with_context(|| format!("cannot create the folder {} of the records database", parent.display()))?;
        }
        if path.exists() {
            crate::files::check_regular(path)?;
        }
        let what = || format!("cannot open the records database {}", path.display());
        let mut conn = Connection::open(path).with_context(what)?;
        conn.busy_timeout(BUSY_TIMEOUT).with_context(what)?;
        // Two processes opening a new database at once race for the switch to WAL and the
        // schema; SQLite reports some of those races as busy at once, without its busy handler,
        // so the set-up is retried (briefly, within the busy timeout) while the file is busy.
        retry_while_busy(|| Self::set_up(&mut conn)).with_context(what)?;
        Ok(Records { conn, path: path.to_path_buf() })
    }

    /// The checks and settings of a freshly opened connection.
    fn set_up(conn: &mut Connection) -> Result<()> {
        // The first statement that reads the file: a file that is not a database fails here,
        // another program's database before anything is changed in it.
        schema::refuse_foreign(conn)?;
        let mode: String = conn.query_row("PRAGMA journal_mode = WAL", [], |r| r.get(0))?;
        if !mode.eq_ignore_ascii_case("wal") {
            bail!("cannot use write-ahead logging (the journal mode stays {mode})");
        }
        conn.pragma_update(None, "foreign_keys", true)?;
        schema::migrate(conn)
    }

    /// The database file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Records the attempt of `run_dir` from its assessment (the content of its
    /// `assessment.json`), in one transaction, and returns the attempt's id. The run folder must
    /// exist: it is the attempt's key (its absolute path), so recording the same folder again
    /// updates the attempt and replaces its verdicts.
    pub fn record_attempt(&mut self, run_dir: &Path, assessment: &serde_json::Value) -> Result<i64> {
        retry_while_busy(|| attempt::record(&mut self.conn, run_dir, assessment))
            .with_context(|| format!("{}: cannot record the attempt of {}", self.path.display(), run_dir.display()))
    }

    /// Marks the exercise file with this SHA-256 (its criteria as they are in that content) as
    /// validated by `by`. Marking it again by the same person updates the time.
    pub fn mark_validated(&mut self, exercise_sha256: &str, by: &str) -> Result<()> {
        let sha = assessment::normal_sha256(exercise_sha256)?;
        let by = by.trim();
        if by.is_empty() {
            bail!("give the name of the instructor who validates the exercise");
        }
        let tx = self.conn.transaction_with_behavior(TransactionBehavior::Immediate)?;
        tx.execute(
            "INSERT INTO validations (exercise_sha256, validated_by, at_utc) VALUES (?1, ?2, strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))
             ON CONFLICT (exercise_sha256, validated_by) DO UPDATE SET at_utc = excluded.at_utc",
            (&sha, by),
        )?;
        tx.commit().with_context(|| format!("{}: cannot record the validation", self.path.display()))
    }

    /// True when the exercise file with this SHA-256 has been validated by someone.
    pub fn is_validated(&self, exercise_sha256: &str) -> Result<bool> {
        let sha = assessment::normal_sha256(exercise_sha256)?;
        let found = self
            .conn
            .query_row("SELECT 1 FROM validations WHERE exercise_sha256 = ?1 LIMIT 1", [&sha], |_| Ok(()))
            .optional()
            .with_context(|| format!("{}: cannot read the validations", self.path.display()))?;
        Ok(found.is_some())
    }

    /// The recorded attempts, oldest first, of one trainee (exact name) and/or on one exercise
    /// file, and the summary per trainee and exercise version. `exercise_file` selects the
    /// attempts on the file's present content, by its SHA-256: the same criteria. Attempts on an
    /// earlier version of the file are not included; each version is its own summary row.
    pub fn history(&self, trainee: Option<&str>, exercise_file: Option<&Path>) -> Result<History> {
        let sha = match exercise_file {
            Some(f) => Some(crate::provenance::sha256_of(f).with_context(|| format!("cannot hash the exercise file {}", f.display()))?),
            None => None,
        };
        history::query(&self.conn, trainee, sha.as_deref()).with_context(|| format!("{}: cannot read the attempts", self.path.display()))
    }
}

/// Reads `RUN_DIR/assessment.json`.
pub fn read_assessment(run_dir: &Path) -> Result<serde_json::Value> {
    let file = run_dir.join("assessment.json");
    let text = crate::files::read_input(&file)?;
    serde_json::from_str(&text).with_context(|| format!("{}: not valid JSON", file.display()))
}

/// Opens the database at `db` and records the attempt of `run_dir`: what the exercise runner
/// calls after writing the run folder (an error leaves the folder as written).
pub fn record_run(db: &Path, run_dir: &Path, assessment: &serde_json::Value) -> Result<i64> {
    Records::open(db)?.record_attempt(run_dir, assessment)
}

/// True when an error is SQLite's "busy" or "locked" (another connection holds the file).
fn is_busy(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<rusqlite::Error>()
            .is_some_and(|r| matches!(r.sqlite_error_code(), Some(rusqlite::ErrorCode::DatabaseBusy | rusqlite::ErrorCode::DatabaseLocked)))
    })
}

/// Runs `f` again while SQLite reports the file busy (some contention — a WAL switch, a
/// checkpoint's recovery — is reported at once, without the busy handler), for at most
/// [`BUSY_TIMEOUT`]; every attempt is a whole transaction, so a retry repeats nothing half done.
fn retry_while_busy<T>(mut f: impl FnMut() -> Result<T>) -> Result<T> {
    let started = std::time::Instant::now();
    loop {
        match f() {
            Err(e) if is_busy(&e) && started.elapsed() < BUSY_TIMEOUT => std::thread::sleep(Duration::from_millis(10)),
            other => return other,
        }
    }
}
