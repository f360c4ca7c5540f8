//! The run folder's other files, as far as the report uses them, each optional: `run.json` (the
//! scenario, for the vessels' outlines and the step), `summary.json` (scenario name, simulated
//! time) and `events.log` (the run's own event lines). A missing or unreadable one only leaves
//! its part of the report out; the report says so where it matters.

use std::path::Path;

use crate::output::RunRecord;

/// A vessel's outline in its body frame: `(x forward, y starboard)` vertices [m].
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    /// Vessel name.
    pub vessel: String,
    /// Closed polygon.
    pub points: Vec<(f64, f64)>,
}

/// What the report takes from the run folder besides the assessment and the time series.
#[derive(Clone, Debug, Default)]
pub struct RunFiles {
    /// Outlines of the scenario's vessels (empty when the scenario could not be read).
    pub outlines: Vec<Outline>,
    /// Why there are no outlines, when there are none.
    pub outlines_missing: Option<String>,
    /// Integration step [s].
    pub dt_s: Option<f64>,
    /// Scenario name (summary).
    pub scenario: Option<String>,
    /// Simulated time (summary) [s].
    pub simulated_s: Option<f64>,
    /// The lines of `events.log`: time and message.
    pub log: Vec<(f64, String)>,
}

impl RunFiles {
    /// Reads what there is in `dir`.
    pub fn read(dir: &Path) -> Self {
        let mut files = Self::default();
        match read_record(dir) {
            Ok(record) => {
                files.dt_s = scenario_dt(&record.scenario_text);
                match tugsim_sim::scenario::read_scenario(Path::new(&record.scenario)) {
                    Ok(s) => {
                        files.outlines = s
                            .vessels
                            .iter()
                            .map(|v| Outline {
                                vessel: v.vessel.name.clone(),
                                points: v.contact.outline.polygon().iter().map(|p| (p.x, p.y)).collect(),
                            })
                            .collect();
                    }
                    Err(_) => files.outlines_missing = Some("the scenario file named in run.json cannot be read".into()),
                }
            }
            Err(why) => files.outlines_missing = Some(why),
        }
        if let Ok(text) = crate::files::read_input(&dir.join("summary.json"))
            && let Ok(summary) = serde_json::from_str::<serde_json::Value>(&text)
        {
            files.scenario = summary.get("scenario").and_then(|v| v.as_str()).map(str::to_string);
            files.simulated_s = summary.get("simulated_s").and_then(serde_json::Value::as_f64);
        }
        if let Ok(text) = crate::files::read_input(&dir.join("events.log")) {
            files.log = text.lines().filter_map(parse_log_line).collect();
        }
        files
    }
}

fn read_record(dir: &Path) -> Result<RunRecord, String> {
    let path = dir.join("run.json");
    let text = crate::files::read_input(&path).map_err(|_| "the run folder has no readable run.json".to_string())?;
    serde_json::from_str(&text).map_err(|_| "run.json is not a run record".to_string())
}

/// The step `[scenario] dt_s` of a scenario's text.
fn scenario_dt(text: &str) -> Option<f64> {
    let doc: toml::Table = text.parse().ok()?;
    doc.get("scenario")?.get("dt_s")?.as_float().filter(|dt| *dt > 0.0)
}

/// One `events.log` line: the time right-aligned, ` s  `, the message.
pub fn parse_log_line(line: &str) -> Option<(f64, String)> {
    let (time, message) = line.trim_start().split_once(" s  ")?;
    Some((time.trim().parse().ok()?, message.to_string()))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]
    use super::*;

    #[test]
    fn log_lines_and_the_step_are_read() {
        assert_eq!(parse_log_line("     10.00 s  tug: port drive throttle 100 %"), Some((10.0, "tug: port drive throttle 100 %".into())));
        assert_eq!(parse_log_line("garbage"), None);
        assert_eq!(scenario_dt("[scenario]\nname = \"x\"\ndt_s = 0.02\n"), Some(0.02));
        assert_eq!(scenario_dt("not toml ["), None);
    }
}
