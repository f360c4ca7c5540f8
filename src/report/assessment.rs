//! `assessment.json` as the exercise assessment writes it (format `tugsim-assessment-1`), read
//! for the report: every key the report shows, extra keys ignored, optional keys defaulted.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use serde::Deserialize;

/// Format marker of the assessments this version reads.
pub const ASSESSMENT_FORMAT: &str = "tugsim-assessment-1";

/// File name of the assessment in a run folder.
pub const ASSESSMENT_FILE: &str = "assessment.json";

/// The assessment of one exercise attempt.
#[derive(Clone, Debug, Deserialize)]
pub struct Assessment {
    /// Format marker.
    pub format: String,
    /// Exercise name.
    pub exercise: String,
    /// The exercise file.
    #[serde(default)]
    pub exercise_file: Option<String>,
    /// SHA-256 of the exercise file, hex.
    #[serde(default)]
    pub exercise_sha256: Option<String>,
    /// The trainee, when named.
    #[serde(default)]
    pub trainee: Option<String>,
    /// Start of the attempt (UTC, RFC 3339).
    #[serde(default)]
    pub started_utc: Option<String>,
    /// True when the exercise ran to its end.
    #[serde(default)]
    pub completed: bool,
    /// Final verdict (after the instructor's overrides).
    #[serde(default)]
    pub passed: bool,
    /// Weighted score.
    #[serde(default)]
    pub score: Option<f64>,
    /// True once an instructor has validated the criteria.
    #[serde(default)]
    pub validated: bool,
    /// The exercise brief.
    #[serde(default)]
    pub brief: Brief,
    /// The assessed criteria.
    pub criteria: Vec<Criterion>,
    /// Events of the attempt.
    #[serde(default)]
    pub events: Vec<Event>,
    /// The attempt this one retakes, from a step of it.
    #[serde(default)]
    pub branch_of: Option<BranchOf>,
}

/// The exercise brief.
#[derive(Clone, Debug, Default, Deserialize)]
pub struct Brief {
    /// Title.
    #[serde(default)]
    pub title: String,
    /// One paragraph.
    #[serde(default)]
    pub summary: String,
    /// What the trainee is to achieve.
    #[serde(default)]
    pub objectives: Vec<String>,
    /// Ship, tug, environment.
    #[serde(default)]
    pub conditions: Vec<String>,
    /// Limits to keep.
    #[serde(default)]
    pub limits: Vec<String>,
}

/// How a value is compared with its threshold.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Comparison {
    /// Passed when value ≤ threshold.
    AtMost,
    /// Passed when value ≥ threshold.
    AtLeast,
}

impl Comparison {
    /// The sign written before the threshold.
    pub fn symbol(self) -> &'static str {
        match self {
            Self::AtMost => "≤",
            Self::AtLeast => "≥",
        }
    }
}

/// One criterion and its result.
#[derive(Clone, Debug, Deserialize)]
pub struct Criterion {
    /// Identifier.
    pub id: String,
    /// What is assessed.
    #[serde(default)]
    pub description: String,
    /// How the value is measured.
    #[serde(default)]
    pub quantity: String,
    /// The time-series channel the value comes from, when there is one.
    #[serde(default)]
    pub channel: Option<String>,
    /// The measured value (none when it could not be measured).
    #[serde(default)]
    pub value: Option<f64>,
    /// The threshold.
    #[serde(default)]
    pub threshold: Option<f64>,
    /// How the value is compared with the threshold.
    pub comparison: Comparison,
    /// Unit of value and threshold.
    #[serde(default)]
    pub unit: String,
    /// The phase of the exercise it applies to.
    #[serde(default)]
    pub phase: Option<String>,
    /// Weight in the score.
    #[serde(default)]
    pub weight: Option<f64>,
    /// Final verdict.
    #[serde(default)]
    pub passed: bool,
    /// The automatic verdict.
    #[serde(default)]
    pub automatic_passed: bool,
    /// First time the threshold was breached [s].
    #[serde(default)]
    pub first_breach_s: Option<f64>,
    /// The instructor's override.
    #[serde(default, rename = "override")]
    pub override_: Option<Override>,
}

/// An instructor's override of a criterion's verdict.
#[derive(Clone, Debug, Deserialize)]
pub struct Override {
    /// The verdict given.
    pub passed: bool,
    /// Why.
    #[serde(default)]
    pub remark: String,
    /// Who.
    #[serde(default)]
    pub by: String,
}

/// Kinds of events.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EventKind {
    /// An injected or arising fault.
    Fault,
    /// An alarm.
    Alarm,
    /// Hull contact.
    Contact,
    /// A criterion's threshold breached.
    Breach,
    /// An exercise trigger.
    Trigger,
    /// A command.
    Command,
    /// Anything else (also any kind this version does not know).
    #[serde(other)]
    Other,
}

impl EventKind {
    /// Every kind, in the order the timeline shows them.
    pub const ALL: [Self; 7] = [Self::Fault, Self::Alarm, Self::Contact, Self::Breach, Self::Trigger, Self::Command, Self::Other];

    /// The name written in the assessment.
    pub fn name(self) -> &'static str {
        match self {
            Self::Fault => "fault",
            Self::Alarm => "alarm",
            Self::Contact => "contact",
            Self::Breach => "breach",
            Self::Trigger => "trigger",
            Self::Command => "command",
            Self::Other => "other",
        }
    }
}

/// One event of the attempt.
#[derive(Clone, Debug, Deserialize)]
pub struct Event {
    /// Simulated time [s].
    pub t_s: f64,
    /// Kind.
    pub kind: EventKind,
    /// Text.
    #[serde(default)]
    pub message: String,
}

/// Where a retake branched off its parent attempt.
#[derive(Clone, Debug, Deserialize)]
pub struct BranchOf {
    /// The parent run folder.
    pub run: String,
    /// The parent's step the retake started from.
    #[serde(default)]
    pub step: Option<u64>,
}

/// Reads `dir/assessment.json`.
pub fn read_assessment(dir: &Path) -> Result<Assessment> {
    let path = dir.join(ASSESSMENT_FILE);
    if !path.exists() {
        bail!("{}: no assessment in the run folder (a report needs the assessment.json of an exercise)", path.display());
    }
    let text = crate::files::read_input(&path)?;
    let a: Assessment = serde_json::from_str(&text).with_context(|| format!("{}: not a valid assessment", path.display()))?;
    if a.format != ASSESSMENT_FORMAT {
        bail!("{}: format {:?}, this version reads {ASSESSMENT_FORMAT:?}", path.display(), a.format);
    }
    Ok(a)
}

/// The parent run folder named by `branch_of.run`: as given when absolute; a relative path is
/// looked up beside the retake's folder, inside it, then from the working folder. `None` when
/// no such folder exists.
pub fn parent_dir(run_dir: &Path, branch: &BranchOf) -> Option<PathBuf> {
    let given = Path::new(&branch.run);
    let candidates: Vec<PathBuf> = if given.is_absolute() {
        vec![given.to_path_buf()]
    } else {
        let beside = run_dir.parent().map(|p| p.join(given));
        beside.into_iter().chain([run_dir.join(given), given.to_path_buf()]).collect()
    };
    candidates.into_iter().find(|c| c.is_dir() && !crate::files::same_file(c, run_dir))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]
    use super::*;

    #[test]
    fn reads_the_schema_with_extra_keys_and_unknown_kinds() {
        let text = r#"{"format":"tugsim-assessment-1","exercise":"E","trainee":null,"completed":true,"passed":false,
            "score":62.5,"validated":false,"extra":1,
            "brief":{"title":"T","summary":"S","objectives":["o"],"conditions":[],"limits":["l"],"more":2},
            "criteria":[{"id":"a","description":"d","quantity":"q","channel":null,"value":1.0,"threshold":2.0,
              "comparison":"at_least","unit":"s","phase":"p","weight":2.0,"passed":true,"automatic_passed":false,
              "first_breach_s":null,"override":{"passed":true,"remark":"r","by":"b"}}],
            "events":[{"t_s":1.0,"kind":"fault","message":"m"},{"t_s":2.0,"kind":"novel","message":"n"}],
            "branch_of":{"run":"../x","step":3}}"#;
        let a: Assessment = serde_json::from_str(text).unwrap();
        assert_eq!(a.criteria[0].comparison, Comparison::AtLeast);
        assert!(a.criteria[0].override_.as_ref().is_some_and(|o| o.passed && o.remark == "r"));
        assert_eq!(a.events[1].kind, EventKind::Other);
        assert_eq!(a.branch_of.as_ref().and_then(|b| b.step), Some(3));
    }
}
