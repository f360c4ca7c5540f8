//! One case run in this process, into its folder `OUT/cases/NNNN/`:
//!
//! * a scenario case writes the base scenario with its values (`scenario.toml`, for the record)
//!   and runs it as `tugsim run --headless` does ([`crate::headless::drive`]: `timeseries.csv`,
//!   `summary.json`, `run.json`, `journal.jsonl`, `events.log`, the escort plots);
//! * a polar case writes its polar file (`polar.toml`) and computes the polar as `tugsim escort
//!   polar` does ([`crate::escort_cli::compute_polar`]: `polar.csv`, `summary.json`);
//!
//! then its [`CaseRow`] (`row.json`, last, atomically). A case that fails (a value the reader
//! refuses, a simulation error, a summary key it does not have, a panic) has its error in its row;
//! an interrupted case writes no row (it is run again on resume).

use std::panic::AssertUnwindSafe;
use std::path::Path;

use serde_json::{Map, Value};
use tugsim_sim::config::{Check, Diagnostics, Document, Table};

use super::file::{Kind, Sweep};
use super::table::CaseRow;
use crate::escort_cli::PolarArgs;

/// Why a case gave no outputs.
enum Failure {
    /// Its error (one line).
    Error(String),
    /// Ctrl-C or SIGTERM stopped it.
    Interrupted,
}

impl From<String> for Failure {
    fn from(e: String) -> Self {
        Failure::Error(e)
    }
}

/// Errors of several lines (every problem of a file) on one line, for a table's field.
fn one_line(e: &str) -> String {
    e.lines().map(str::trim_end).filter(|l| !l.is_empty()).collect::<Vec<_>>().join("; ")
}

impl Sweep {
    /// Runs case `index` in this process into [`Sweep::case_dir`] and writes its `row.json`
    /// (unless interrupted). Never panics: a failing case returns a row with `error: Some(message)`
    /// and empty outputs.
    pub fn run_case(&self, index: usize) -> CaseRow {
        let Some(parameters) = self.case_parameters(index) else {
            return CaseRow {
                case: index,
                parameters: Vec::new(),
                outputs: Vec::new(),
                error: Some(format!("case {index} is past the last case of {} ({} cases)", self.name, self.case_count())),
            };
        };
        let dir = self.case_dir(index);
        let run = std::panic::catch_unwind(AssertUnwindSafe(|| self.case_outputs(index, &dir)));
        let outcome = match run {
            Ok(r) => r,
            Err(payload) => {
                let text = payload.downcast_ref::<String>().cloned().or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()));
                Err(Failure::Error(format!("the case panicked: {}", text.unwrap_or_else(|| "(no message)".into()))))
            }
        };
        let (outputs, error, interrupted) = match outcome {
            Ok(o) => (o, None, false),
            Err(Failure::Error(e)) => (Vec::new(), Some(one_line(&e)), false),
            Err(Failure::Interrupted) => (Vec::new(), Some("interrupted".to_string()), true),
        };
        let mut row = CaseRow { case: index, parameters, outputs, error };
        if !interrupted && let Err(e) = crate::files::write_atomic(&dir.join("row.json"), row.to_json().as_bytes()) {
            row.outputs.clear();
            row.error = Some(one_line(&format!("{e:#}")));
        }
        row
    }

    /// Runs the case and picks the collected keys from its summary.
    fn case_outputs(&self, index: usize, dir: &Path) -> Result<Vec<(String, Value)>, Failure> {
        let text = self.case_text(index).ok_or_else(|| format!("case {index} has no values"))?;
        std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        // A row left by an earlier run of this case is not this run's.
        let _ = std::fs::remove_file(dir.join("row.json"));
        let summary = match self.kind {
            Kind::Scenario => self.run_scenario(&text, dir)?,
            Kind::Polar => self.run_polar(&text, dir)?,
        };
        self.outputs
            .iter()
            .map(|key| match summary.get(key) {
                Some(v) => Ok((key.clone(), v.clone())),
                None => {
                    let keys: Vec<&str> = summary.keys().map(String::as_str).collect();
                    Err(Failure::Error(format!("the case's summary has no `{key}` (it has: {})", keys.join(", "))))
                }
            })
            .collect()
    }

    fn label(&self) -> String {
        self.base.display().to_string()
    }

    fn run_scenario(&self, text: &str, dir: &Path) -> Result<Map<String, Value>, Failure> {
        let write = |name: &str, bytes: &[u8]| crate::files::write_atomic(&dir.join(name), bytes).map_err(|e| format!("{e:#}"));
        write("scenario.toml", text.as_bytes())?;
        let label = self.label();
        let scenario = tugsim_sim::scenario::read_scenario_text(&label, &self.base, text.to_string()).map_err(|p| p.to_string())?;
        let run = tugsim_sim::run::Run::new(&scenario).map_err(|e| format!("{label}: {e}"))?;
        let mut record = crate::output::RunRecord::for_scenario(&self.base).map_err(|e| format!("{e:#}"))?;
        // What ran: the base with this case's values.
        record.scenario_text = text.to_string();
        let telemetry = crate::headless::TelemetryOptions::default();
        crate::headless::drive(run, dir, record, &scenario, &telemetry, false, &mut |_, _| Ok(())).map_err(|e| format!("{e:#}"))?;
        if crate::files::interrupted() {
            return Err(Failure::Interrupted);
        }
        read_summary(&dir.join("summary.json"))
    }

    fn run_polar(&self, text: &str, dir: &Path) -> Result<Map<String, Value>, Failure> {
        let write = |name: &str, bytes: &[u8]| crate::files::write_atomic(&dir.join(name), bytes).map_err(|e| format!("{e:#}"));
        write("polar.toml", text.as_bytes())?;
        let args = read_polar_file(&self.label(), &self.base, text.to_string(), dir)?;
        let mut before_speed = |_: usize, _: f64| Ok(!crate::files::interrupted());
        let mut after_first = |_: &_, points: &[_], _: &_, _: f64| {
            crate::files::write_atomic(&dir.join("polar.csv"), crate::escort_cli::polar_csv(points).as_bytes())
        };
        let hooks = crate::escort_cli::PolarHooks { before_speed: &mut before_speed, after_first: &mut after_first };
        let Some(outcome) = crate::escort_cli::compute_polar(&args, hooks).map_err(|e| format!("{e:#}"))? else {
            return Err(Failure::Interrupted);
        };
        let json = serde_json::to_string_pretty(&outcome.summary_json).map_err(|e| e.to_string())? + "\n";
        write("summary.json", json.as_bytes())?;
        if let Some(e) = outcome.no_equilibrium() {
            return Err(Failure::Error(e));
        }
        match outcome.summary_json {
            Value::Object(map) => Ok(map),
            _ => Err(Failure::Error("the polar's summary is not an object".into())),
        }
    }
}

fn read_summary(path: &Path) -> Result<Map<String, Value>, Failure> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    match serde_json::from_str(&text) {
        Ok(Value::Object(map)) => Ok(map),
        _ => Err(Failure::Error(format!("{} is not a JSON object", path.display()))),
    }
}

/// Reads a polar file: the options of `tugsim escort polar` as keys (`tug`, and optionally
/// `ship`, `line` (the shipped KVLCC2 and HMPE 80 mm line by default), `line_length_m`,
/// `speed_kn`, `azimuths`, `rpm`, `environment`; files relative to the polar file), text in
/// memory as if read from `path`; the polar's files go to `out`.
///
/// ```toml
/// tug = "../vessels/tugs/rastar_3200w.toml"
/// line_length_m = 80.0
/// speed_kn = 10.0
/// ```
pub fn read_polar_file(label: &str, path: &Path, text: String, out: &Path) -> Result<PolarArgs, String> {
    let doc = Document::from_text(label, path, text);
    let tree = doc.parse().map_err(|p| p.to_string())?;
    let diag = Diagnostics::new();
    let root = Table::root(&doc, &diag, &tree);
    root.allow(&["description"]);
    let _ = root.opt_string("description");
    let tug = root.string("tug").map(|s| doc.resolve(s));
    let assets = crate::assets::assets_dir().unwrap_or_else(|| std::path::PathBuf::from("assets"));
    let ship = root.opt_string("ship").map_or_else(|| assets.join("vessels/kvlcc2.toml"), |s| doc.resolve(s));
    let line = root.opt_string("line").map_or_else(|| assets.join("towlines/hmpe_80mm.toml"), |s| doc.resolve(s));
    let line_length_m = root.opt_number("line_length_m", Check::Positive);
    let speed_kn = root.number("speed_kn", Check::Range(0.0, 30.0));
    let azimuths_deg = root.opt_numbers("azimuths", Check::Range(-360.0, 360.0));
    let rpms = root.opt_numbers("rpm", Check::NonNegative);
    let environment = root.opt_string("environment").map(|s| doc.resolve(s));
    for (key, file) in [("tug", tug.as_ref()), ("environment", environment.as_ref())] {
        if let Some(f) = file
            && !f.is_file()
        {
            root.report(key, format!("cannot read {}", f.display()));
        }
    }
    root.finish();
    let (tug, speed_kn) = diag.finish((tug, speed_kn)).map_err(|p| p.to_string())?;
    let (Some(tug), Some(speed_kn)) = (tug, speed_kn) else { return Err(format!("{label}: the polar file could not be read")) };
    Ok(PolarArgs {
        tug,
        ship,
        line,
        line_length_m,
        speed_kn,
        speeds_kn: Vec::new(),
        azimuths_deg,
        rpms,
        out: out.to_path_buf(),
        progress: false,
        environment,
    })
}
