//! `assessment.json`: the verdict of an exercise run, computed from what the run recorded (its
//! `timeseries.csv` and `events.log`), so that `tugsim assess` on the folder gives the same
//! numbers as the run itself. The score is the weighted share of the criteria met (0–100); the
//! run passes when every criterion is met. `validated` stays false until an instructor has
//! marked this exact criteria set (by the file's SHA-256) as validated: STCW A-I/12 asks that
//! automatic scores be used with caution until then. An instructor's override (`overrides.json`
//! in the run folder) changes a criterion's final verdict and keeps the automatic one beside it.

use std::path::Path;

use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};

use super::criteria::{Outcome, evaluate};
use super::file::{Brief, Comparison, Exercise};
use super::series::{Series, needed_channels};
use super::triggers::TriggerClock;

/// Format marker of `assessment.json`.
pub const ASSESSMENT_FORMAT: &str = "tugsim-assessment-1";

/// An instructor's verdict on one criterion, with the reason.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Override {
    /// Final verdict.
    pub passed: bool,
    /// Why.
    pub remark: String,
    /// Who.
    pub by: String,
}

/// One criterion's result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CriterionResult {
    /// Id.
    pub id: String,
    /// What the trainee reads.
    pub description: String,
    /// What is measured, in words.
    pub quantity: String,
    /// The channel it is about (charts draw its threshold), if any.
    pub channel: Option<String>,
    /// Measured value (null: its phase never came or its condition was never met).
    pub value: Option<f64>,
    /// Threshold.
    pub threshold: f64,
    /// `at_most` or `at_least`.
    pub comparison: Comparison,
    /// Unit of value and threshold.
    pub unit: String,
    /// When it applies.
    pub phase: String,
    /// Weight in the score.
    pub weight: f64,
    /// Final verdict (the instructor's when overridden).
    pub passed: bool,
    /// The automatic verdict.
    pub automatic_passed: bool,
    /// First time it was breached [s].
    pub first_breach_s: Option<f64>,
    /// The instructor's override.
    #[serde(rename = "override")]
    pub override_: Option<Override>,
}

/// An event of the exercise's timeline.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TimelineEvent {
    /// Time [s].
    pub t_s: f64,
    /// fault, alarm, contact, breach, trigger, command or other.
    pub kind: String,
    /// Text.
    pub message: String,
}

/// Where a retake branched from.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct BranchOf {
    /// The parent run folder.
    pub run: String,
    /// The step it branched at.
    pub step: u64,
}

/// `assessment.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Assessment {
    /// Format marker.
    pub format: String,
    /// Exercise name.
    pub exercise: String,
    /// Exercise file.
    pub exercise_file: String,
    /// SHA-256 of the exercise file.
    pub exercise_sha256: String,
    /// Trainee.
    pub trainee: Option<String>,
    /// When the run started (UTC, RFC 3339).
    pub started_utc: String,
    /// The run reached the exercise's end.
    pub completed: bool,
    /// Every criterion met (final verdicts).
    pub passed: bool,
    /// Weighted share of the criteria met, 0–100.
    pub score: f64,
    /// The criteria set is validated by an instructor.
    pub validated: bool,
    /// The candidate's brief.
    pub brief: Brief,
    /// Each criterion.
    pub criteria: Vec<CriterionResult>,
    /// Faults, alarms, contacts, triggers and breaches with their times.
    pub events: Vec<TimelineEvent>,
    /// The parent attempt of a retake.
    pub branch_of: Option<BranchOf>,
}

/// What the run folder tells besides the rows: who, when, whether it completed, its parent.
#[derive(Clone, Debug, Default)]
pub struct RunFacts {
    /// Trainee.
    pub trainee: Option<String>,
    /// Start time (UTC).
    pub started_utc: String,
    /// Ran to the end.
    pub completed: bool,
    /// Parent attempt.
    pub branch_of: Option<BranchOf>,
    /// Instructor marked the criteria set as validated.
    pub validated: bool,
}

/// Kind of a logged event, for the timeline.
pub fn event_kind(message: &str) -> &'static str {
    let m = message.to_ascii_uppercase();
    if m.contains("FAULT") || m.contains("PARTED") || m.contains("LOST") || m.contains("RESTORED") || m.contains("CAPSIZED") {
        "fault"
    } else if m.contains("CONTACT") || m.contains("COLLISION") {
        "contact"
    } else if m.starts_with("EXERCISE:") {
        "trigger"
    } else if m.contains("ALARM") || m.contains("WARNING") || m.contains("DECK EDGE") || m.contains("DOWNFLOODING") || m.contains("HEEL") {
        "alarm"
    } else if m.contains(": ") {
        "command"
    } else {
        "other"
    }
}

/// SHA-256 of a text, hex.
pub fn sha256_hex(text: &str) -> String {
    use sha2::Digest;
    sha2::Sha256::digest(text.as_bytes()).iter().map(|b| format!("{b:02x}")).collect()
}

/// The event text a trigger logs when it fires.
pub fn trigger_message(id: &str, description: &str) -> String {
    if description.is_empty() { format!("EXERCISE: trigger \"{id}\"") } else { format!("EXERCISE: trigger \"{id}\": {description}") }
}

/// Assesses recorded rows. `overrides` are the instructor's, by criterion id.
pub fn assess(ex: &Exercise, s: &Series, facts: &RunFacts, overrides: &[(String, Override)]) -> Assessment {
    let dt = ex.scenario.dt_s;
    let clock = TriggerClock::over(ex, dt, s);
    let now = s.t.last().copied().unwrap_or(0.0);
    let fired = clock.fired_by(now);
    let ids: Vec<&str> = ex.triggers.iter().map(|t| t.id.as_str()).collect();
    let outcomes: Vec<Outcome> = ex.criteria.iter().map(|c| evaluate(c, s, &fired, &ids)).collect();
    let criteria: Vec<CriterionResult> = ex
        .criteria
        .iter()
        .zip(&outcomes)
        .map(|(c, o)| {
            let ov = overrides.iter().find(|(id, _)| *id == c.id).map(|(_, o)| o.clone());
            CriterionResult {
                id: c.id.clone(),
                description: c.description.clone(),
                quantity: c.quantity(),
                channel: c.channel().map(str::to_string),
                value: o.value,
                threshold: c.threshold,
                comparison: c.comparison,
                unit: c.unit.clone(),
                phase: c.phase_text(),
                weight: c.weight,
                passed: ov.as_ref().map_or(o.passed, |v| v.passed),
                automatic_passed: o.passed,
                first_breach_s: o.first_breach_s,
                override_: ov,
            }
        })
        .collect();
    let total: f64 = criteria.iter().map(|c| c.weight).sum();
    let met: f64 = criteria.iter().filter(|c| c.passed).map(|c| c.weight).sum();
    let mut events: Vec<TimelineEvent> = s
        .events
        .iter()
        .filter_map(|(t, m)| {
            let kind = event_kind(m);
            (kind != "command" && kind != "other").then(|| TimelineEvent { t_s: *t, kind: kind.into(), message: m.clone() })
        })
        .collect();
    for (k, t) in fired.iter().enumerate() {
        if let Some(t) = t {
            let trig = &ex.triggers[k];
            let message = trigger_message(&trig.id, &trig.description);
            if !events.iter().any(|e| e.message == message) {
                events.push(TimelineEvent { t_s: *t, kind: "trigger".into(), message });
            }
        }
    }
    for c in &criteria {
        if let Some(t) = c.first_breach_s {
            events.push(TimelineEvent {
                t_s: t,
                kind: "breach".into(),
                message: format!("criterion {} breached: {}", c.id, c.description),
            });
        }
    }
    events.sort_by(|a, b| a.t_s.total_cmp(&b.t_s));
    Assessment {
        format: ASSESSMENT_FORMAT.into(),
        exercise: ex.name.clone(),
        exercise_file: ex.file.display().to_string(),
        exercise_sha256: sha256_hex(&ex.text),
        trainee: facts.trainee.clone(),
        started_utc: facts.started_utc.clone(),
        completed: facts.completed,
        passed: criteria.iter().all(|c| c.passed),
        score: if total > 0.0 { 100.0 * met / total } else { 0.0 },
        validated: facts.validated,
        brief: ex.brief.clone(),
        criteria,
        events,
        branch_of: facts.branch_of.clone(),
    }
}

/// The instructor's overrides kept in a run folder (`overrides.json`: id → override).
pub fn read_overrides(run_dir: &Path) -> Result<Vec<(String, Override)>> {
    let p = run_dir.join("overrides.json");
    if !p.exists() {
        return Ok(Vec::new());
    }
    let text = crate::files::read_input(&p)?;
    let map: serde_json::Map<String, serde_json::Value> =
        serde_json::from_str(&text).with_context(|| format!("{} is not a JSON object", p.display()))?;
    map.into_iter()
        .map(|(id, v)| {
            let o: Override = serde_json::from_value(v)
                .with_context(|| format!("{}: \"{id}\": expected {{\"passed\", \"remark\", \"by\"}}", p.display()))?;
            Ok((id, o))
        })
        .collect()
}

/// Writes `overrides.json`.
pub fn write_overrides(run_dir: &Path, overrides: &[(String, Override)]) -> Result<()> {
    let map: serde_json::Map<String, serde_json::Value> =
        overrides.iter().map(|(id, o)| Ok((id.clone(), serde_json::to_value(o)?))).collect::<Result<_, serde_json::Error>>()?;
    let text = serde_json::to_string_pretty(&map)?;
    crate::files::write_atomic(&run_dir.join("overrides.json"), text.as_bytes())
}

/// Reads the rows an exercise needs from a run folder.
pub fn read_series(ex: &Exercise, run_dir: &Path) -> Result<Series> {
    Series::read(run_dir, needed_channels(ex))
}
