//! Scripted commands in bulk: `[scenario] events_file = "orders.jsonl"`, a JSON Lines file
//! beside the scenario's `[[event]]` tables.
//!
//! One command per line, in the journal's own form, stamped with a time or a step:
//!
//! ```text
//! {"t_s": 600.0, "command": {"type": "set_rudder", "vessel": "tanker", "deg": 10.0}}
//! {"step": 30000, "command": {"type": "set_rudder", "vessel": "tanker", "deg": 0.0}}
//! ```
//!
//! A run's `journal.jsonl` is such a file as it stands (its lines carry `step`), so the commands
//! of one run can be scripted into another scenario. Blank lines are skipped. Every line is
//! checked as an `[[event]]` table is: the command's values against the ranges a scenario
//! accepts ([`Command::validate`]), its vessel or line against the scenario, the time against
//! the run's length; problems name the file, line and column.
//!
//! Why a second form: TOML is the format for what people write, but a script of 10⁵ commands
//! is 8 MB of `[[event]]` tables whose parse alone takes longer than a one-hour run of the
//! tanker; the same commands as JSON Lines read about ten times faster.

use serde::Deserialize;

use super::VesselSpec;
use super::towline::TowlineSpec;
use super::{TimedCommand, check_target};
use crate::command::Command;
use crate::config::{Diagnostics, Document, Problem, Problems};

/// One line of an events file.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Line {
    /// Simulated time the command is applied at [s].
    t_s: Option<f64>,
    /// Or the step it is applied before (as in a journal).
    step: Option<u64>,
    command: Command,
}

/// What an events file is checked against: the scenario read so far.
pub(super) struct Context<'a> {
    pub vessels: &'a [VesselSpec],
    pub lines: &'a [TowlineSpec],
    /// The run's length [s] and step [s] (absent when the scenario's own fields are wrong).
    pub duration_s: Option<f64>,
    pub dt_s: Option<f64>,
}

/// Reads an events file; every problem goes to `diag`, located in the file.
pub(super) fn read_events_file(doc: &Document, diag: &Diagnostics, cx: &Context<'_>) -> Vec<TimedCommand> {
    let problem = |line: usize, column: usize, field: &str, message: String| {
        diag.push(Problem { file: doc.label().to_string(), line, column, field: field.to_string(), message })
    };
    let mut events = Vec::with_capacity(doc.text().bytes().filter(|&b| b == b'\n').count() + 1);
    for (i, text) in doc.text().lines().enumerate() {
        let n = i + 1;
        if text.trim().is_empty() {
            continue;
        }
        let line: Line = match serde_json::from_str(text) {
            Ok(l) => l,
            Err(e) => {
                // The position is in the problem's line and column, not repeated in its text.
                let full = e.to_string();
                let what = full.strip_suffix(&format!(" at line {} column {}", e.line(), e.column())).unwrap_or(&full);
                problem(n, e.column(), "", format!("expected {{\"t_s\": …, \"command\": {{\"type\": …}}}}: {what}"));
                continue;
            }
        };
        let t_s = match (line.t_s, line.step, cx.dt_s) {
            (Some(t), None, _) if t >= 0.0 => t,
            (Some(t), None, _) => {
                problem(n, 1, "t_s", format!("must be ≥ 0, got {t}"));
                continue;
            }
            (None, Some(step), Some(dt)) => step as f64 * dt,
            (None, Some(_), None) => continue,
            (Some(_), Some(_), _) => {
                problem(n, 1, "t_s", "give the time (t_s) or the step, not both".into());
                continue;
            }
            (None, None, _) => {
                problem(n, 1, "t_s", "missing required field (expected the time t_s in seconds, or the step)".into());
                continue;
            }
        };
        if let Some(d) = cx.duration_s
            && t_s > d
        {
            problem(n, 1, "t_s", super::after_the_end(t_s, d));
        }
        if let Err(m) = line.command.validate() {
            problem(n, 1, "command", m);
            continue;
        }
        let before = diag.len();
        check_target(&|field, m| problem(n, 1, &format!("command.{field}"), m), &line.command, cx.vessels, cx.lines);
        if diag.len() == before {
            events.push(TimedCommand { t_s, command: line.command });
        }
    }
    events
}

/// Reads the events file a scenario names, `path` as resolved against the scenario's folder.
pub(super) fn read_named(path: &std::path::Path, diag: &Diagnostics, cx: &Context<'_>) -> Result<Vec<TimedCommand>, Problems> {
    let doc = Document::read(path)?;
    Ok(read_events_file(&doc, diag, cx))
}
