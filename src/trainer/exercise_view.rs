//! The exercise as the trainer's window shows it: the brief, each criterion's value so far and
//! state (met, close to its limit, broken with the time, or still open), and the verdict once the
//! assessment is written.

use tugsim_ui::{CriterionState, CriterionView, ExerciseView};

use crate::exercise::assessment::Assessment;
use crate::exercise::driver::ExerciseDriver;
use crate::exercise::file::{Comparison, Measure};

/// The view of a running exercise; with `done`, its final assessment.
pub fn view(d: &ExerciseDriver, done: Option<&Assessment>) -> ExerciseView {
    let ex = &d.exercise;
    let live = d.live();
    let criteria = ex
        .criteria
        .iter()
        .zip(&live)
        .map(|(c, o)| {
            let cmp = match c.comparison {
                Comparison::AtMost => "≤",
                Comparison::AtLeast => "≥",
            };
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
            CriterionView {
                id: c.id.clone(),
                description: c.description.clone(),
                threshold: format!("{cmp} {} {}", c.threshold, c.unit),
                value: o.value.map_or_else(String::new, |v| format!("{v:.1} {}", c.unit)),
                state,
                breach_s: if state == CriterionState::Broken { o.first_breach_s } else { None },
            }
        })
        .collect();
    ExerciseView {
        name: ex.name.clone(),
        summary: ex.brief.summary.clone(),
        objectives: ex.brief.objectives.clone(),
        conditions: ex.brief.conditions.clone(),
        limits: ex.brief.limits.clone(),
        criteria,
        started: false,
        verdict: done.map(verdict),
    }
}

/// The view of a finished attempt from its `assessment.json` (the debrief's criteria table):
/// each criterion's final verdict and value, and the time of its first breach.
pub fn from_assessment(a: &Assessment) -> ExerciseView {
    let criteria = a
        .criteria
        .iter()
        .map(|c| {
            let cmp = match c.comparison {
                Comparison::AtMost => "≤",
                Comparison::AtLeast => "≥",
            };
            let state = if c.passed { CriterionState::Met } else { CriterionState::Broken };
            CriterionView {
                id: c.id.clone(),
                description: c.description.clone(),
                threshold: format!("{cmp} {} {}", c.threshold, c.unit),
                value: c.value.map_or_else(String::new, |v| format!("{v:.1} {}", c.unit)),
                state,
                breach_s: c.first_breach_s,
            }
        })
        .collect();
    ExerciseView {
        name: a.exercise.clone(),
        summary: a.brief.summary.clone(),
        objectives: a.brief.objectives.clone(),
        conditions: a.brief.conditions.clone(),
        limits: a.brief.limits.clone(),
        criteria,
        started: true,
        verdict: Some(verdict(a)),
    }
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
