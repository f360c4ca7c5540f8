//! An exercise run's `assessment.json` as the records read it: the keys they store, every other
//! key (the events, anything added later) ignored.

use anyhow::{Context, Result, bail};
use serde::Deserialize;

/// The assessment format this build reads.
pub const FORMAT: &str = "tugsim-assessment-1";

/// The recorded part of an assessment.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct Assessment {
    /// [`FORMAT`].
    pub format: String,
    /// The exercise's name.
    pub exercise: String,
    /// The exercise file as the runner named it.
    pub exercise_file: String,
    /// SHA-256 of the exercise file's content, hex.
    pub exercise_sha256: String,
    /// The trainee's name (none: an unnamed attempt).
    pub trainee: Option<String>,
    /// When the run started (ISO 8601, UTC).
    pub started_utc: String,
    /// The run reached the end of the exercise.
    pub completed: bool,
    /// The attempt passed (after overrides).
    pub passed: bool,
    /// The score (none when the runner gave none).
    pub score: Option<f64>,
    /// The exercise's criteria were validated when the run was assessed.
    #[serde(default)]
    pub validated: bool,
    /// The criteria verdicts.
    #[serde(default)]
    pub criteria: Vec<Criterion>,
    /// The recorded run this one branched from.
    pub branch_of: Option<BranchOf>,
}

/// One criterion's verdict.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct Criterion {
    /// The criterion's id in the exercise file.
    pub id: String,
    pub description: Option<String>,
    pub value: Option<f64>,
    pub threshold: Option<f64>,
    /// `at_most`, `at_least`, …
    pub comparison: Option<String>,
    pub unit: Option<String>,
    pub weight: Option<f64>,
    /// The verdict after an instructor's override, if any.
    pub passed: bool,
    /// The verdict of the automatic assessment.
    pub automatic_passed: Option<bool>,
    pub first_breach_s: Option<f64>,
    /// An instructor's override.
    #[serde(rename = "override")]
    pub overridden: Option<Override>,
}

/// An instructor's override of a criterion's verdict.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct Override {
    pub passed: bool,
    pub remark: Option<String>,
    pub by: Option<String>,
}

/// The run a branch started from, and the step it branched at.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct BranchOf {
    /// The parent's run folder.
    pub run: String,
    pub step: Option<i64>,
}

impl Assessment {
    /// Reads the recorded keys of an assessment, checking its format, the hash and the names.
    pub fn from_value(value: &serde_json::Value) -> Result<Self> {
        let format = value.get("format").and_then(|f| f.as_str()).unwrap_or("");
        if format != FORMAT {
            bail!("format {format:?} is not {FORMAT:?} (is this an assessment.json?)");
        }
        let mut a = Assessment::deserialize(value).context("the assessment")?;
        a.exercise_sha256 = normal_sha256(&a.exercise_sha256).context("exercise_sha256")?;
        a.trainee = a.trainee.map(|t| t.trim().to_string()).filter(|t| !t.is_empty());
        if a.exercise.trim().is_empty() {
            bail!("the assessment names no exercise");
        }
        Ok(a)
    }
}

/// A SHA-256 in lower-case hex, or an error saying what it is not.
pub fn normal_sha256(sha: &str) -> Result<String> {
    let s = sha.trim().to_ascii_lowercase();
    if s.len() != 64 || !s.bytes().all(|b| b.is_ascii_hexdigit()) {
        bail!("{sha:?} is not a SHA-256 (64 hex digits)");
    }
    Ok(s)
}
