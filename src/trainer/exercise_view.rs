//! The exercise as the trainer's window shows it: the brief, each criterion's value so far and
//! state (met, close to its limit, broken with the time, or still open), and the verdict once the
//! assessment is written.

use tugsim_ui::{CriterionState, CriterionView, ExerciseView};

use crate::exercise::assessment::Assessment;
use crate::exercise::driver::ExerciseDriver;
use crate::exercise::file::{Brief, Comparison, Measure};

/// "≤ 165 t".
fn threshold_text(cmp: Comparison, threshold: f64, unit: &str) -> String {
    let sign = match cmp {
        Comparison::AtMost => "≤",
        Comparison::AtLeast => "≥",
    };
    format!("{sign} {threshold} {unit}")
}

/// "126.1 t", or nothing.
fn value_text(value: Option<f64>, unit: &str) -> String {
    value.map_or_else(String::new, |v| format!("{v:.1} {unit}"))
}

/// One criterion's row: its threshold `(comparison, value, unit)` and the value measured.
fn row(
    id: &str,
    description: &str,
    (cmp, threshold, unit): (Comparison, f64, &str),
    value: Option<f64>,
    state: CriterionState,
    breach_s: Option<f64>,
) -> CriterionView {
    CriterionView {
        id: id.to_string(),
        description: description.to_string(),
        threshold: threshold_text(cmp, threshold, unit),
        value: value_text(value, unit),
        state,
        breach_s,
    }
}

/// The view with the exercise's brief.
fn with_brief(name: &str, brief: &Brief, criteria: Vec<CriterionView>, started: bool, verdict: Option<String>) -> ExerciseView {
    ExerciseView {
        name: name.to_string(),
        summary: brief.summary.clone(),
        objectives: brief.objectives.clone(),
        conditions: brief.conditions.clone(),
        limits: brief.limits.clone(),
        criteria,
        started,
        verdict,
    }
}

/// The view of a running exercise; with `done`, its final assessment.
pub fn view(d: &ExerciseDriver, done: Option<&Assessment>) -> ExerciseView {
    let ex = &d.exercise;
    let live = d.live();
    let criteria = ex
        .criteria
        .iter()
        .zip(&live)
        .map(|(c, o)| {
            // A limit is met as long as it is not broken; an achievement only once reached.
            let achievement = matches!(c.measure, Measure::Held { .. } | Measure::TimeTo { .. } | Measure::DistanceTo { .. })
                || c.comparison == Comparison::AtLeast;
            let state = if o.first_breach_s.is_some() && (!achievement || done.is_some()) {
                CriterionState::Broken
            } else if o.passed && o.warning {
                CriterionState::Close
            } else if o.passed {
                CriterionState::Met
            } else if o.value.is_some() && !achievement {
                CriterionState::Broken
            } else {
                CriterionState::Open
            };
            let breach = if state == CriterionState::Broken { o.first_breach_s } else { None };
            row(&c.id, &c.description, (c.comparison, c.threshold, &c.unit), o.value, state, breach)
        })
        .collect();
    with_brief(&ex.name, &ex.brief, criteria, false, done.map(verdict))
}

/// The view of a finished attempt from its `assessment.json` (the debrief's criteria table):
/// each criterion's final verdict and value, and the time of its first breach.
pub fn from_assessment(a: &Assessment) -> ExerciseView {
    let criteria = a
        .criteria
        .iter()
        .map(|c| {
            let state = if c.passed { CriterionState::Met } else { CriterionState::Broken };
            row(&c.id, &c.description, (c.comparison, c.threshold, &c.unit), c.value, state, c.first_breach_s)
        })
        .collect();
    with_brief(&a.exercise, &a.brief, criteria, true, Some(verdict(a)))
}

/// "PASSED — score 100/100" with the validation caveat.
pub fn verdict(a: &Assessment) -> String {
    format!(
        "{} — score {:.0}/100{}",
        if a.passed { "PASSED" } else { "NOT PASSED" },
        a.score,
        if a.validated { "" } else { " (criteria not validated)" }
    )
}
