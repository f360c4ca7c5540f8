//! The sweep file, read and checked:
//!
//! ```toml
//! [sweep]
//! name = "failure_manoeuvre"            # names the default output folder runs/sweeps/NAME
//! kind = "scenario"                      # or "polar"
//! base = "../scenarios/escort_propulsion_failure_10kn_baseline.toml"   # relative to this file
//!
//! [parameters]                           # dotted paths of values written in the base file
//! "manoeuvre.start_s" = [30.0, 60.0, 120.0]
//! "escort_controller.0.max_lever" = { from = 0.55, to = 0.85, step = 0.1 }
//!
//! [outputs]
//! collect = ["time_to_1kn_s", "max_tension_t"]   # keys of each case's summary.json
//! ```
//!
//! A parameter is a list of values, a range `{ from, to, step }` (`to` included) or one value
//! (fixed for every case). Its path names a value the base file writes (a key, an array index, a
//! key…; `[[vessel]]` tables are `vessel.0`, `vessel.1`); a path that names none is a problem of
//! the sweep file, at the parameter's line. Every problem is reported as the scenario reader
//! reports them: `file:line:column: field: what was expected`.

use std::ops::Range;
use std::path::{Path, PathBuf};

use serde_json::Value;
use toml::Spanned;
use toml::de::{DeTable, DeValue};
use tugsim_sim::config::{Diagnostics, Document, Problem, Table};

use super::cases::{self, Parameter};
use super::overrides;

/// What a sweep's cases run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A scenario, headless (`tugsim run --headless`): the base is a scenario file.
    Scenario,
    /// An escort polar (`tugsim escort polar`): the base is a polar file (`tug`, `ship`, `line`,
    /// `line_length_m`, `speed_kn`, `azimuths`, `rpm`, `environment`, as the command's options).
    Polar,
}

/// A sweep, read and checked.
#[derive(Clone, Debug)]
pub struct Sweep {
    pub(super) path: PathBuf,
    pub(super) name: String,
    pub(super) kind: Kind,
    pub(super) base: PathBuf,
    pub(super) base_text: String,
    pub(super) parameters: Vec<Parameter>,
    pub(super) outputs: Vec<String>,
    pub(super) out_dir: PathBuf,
}

impl Sweep {
    /// Reads and checks a sweep file: its tables, its parameters' values, that each parameter
    /// names a value of the base file, and that the base file reads as it is.
    /// Errors: every problem, one a line, `FILE:LINE:COLUMN: field: expected …`.
    pub fn read(path: &Path) -> Result<Sweep, String> {
        let doc = Document::read(path).map_err(|p| p.to_string())?;
        let tree = doc.parse().map_err(|p| p.to_string())?;
        let diag = Diagnostics::new();
        let root = Table::root(&doc, &diag, &tree);
        let head = root.table("sweep");
        let (name, kind, base) = match &head {
            Some(s) => {
                s.allow(&["description"]);
                let _ = s.opt_string("description");
                let name = s.name("name").map(str::to_string);
                let kind = s.choice("kind", &["scenario", "polar"], None).map(|k| if k == "polar" { Kind::Polar } else { Kind::Scenario });
                let base = s.string("base").map(|b| (b.to_string(), doc.resolve(b)));
                (name, kind, base)
            }
            None => (None, None, None),
        };
        if let Some(s) = head {
            s.finish();
        }
        let outputs = read_outputs(&root);
        root.allow(&["parameters"]);
        let parameters_table = tree.get_ref().iter().find(|(k, _)| k.get_ref().as_ref() == "parameters").map(|(_, v)| v);
        if parameters_table.is_none() {
            root.report("parameters", "missing required field (expected a [parameters] table: path = [values] or { from, to, step })");
        }
        root.finish();
        let mut leaves = Vec::new();
        if let Some(p) = parameters_table {
            match p.get_ref() {
                DeValue::Table(t) => collect_leaves(&doc, &diag, "", t, &mut leaves),
                other => problem(&doc, &diag, p.span(), "parameters", format!("expected a table, got a {}", other.type_str())),
            }
        }
        leaves.sort_by_key(|l| l.key_span.start);

        let base = base.and_then(|(written, resolved)| {
            if resolved.is_file() {
                Some(resolved)
            } else {
                let span = key_span(&tree, &["sweep", "base"]);
                problem(
                    &doc,
                    &diag,
                    span,
                    "sweep.base",
                    format!("cannot read the base file {written} (looked for {})", resolved.display()),
                );
                None
            }
        });
        let base_doc = match &base {
            Some(b) => match Document::read(b) {
                Ok(d) => Some(d),
                Err(p) => {
                    diag.extend(p);
                    None
                }
            },
            None => None,
        };
        let base_tree = base_doc.as_ref().and_then(|d| match d.parse() {
            Ok(t) => Some(t),
            Err(p) => {
                diag.extend(p);
                None
            }
        });
        let mut parameters: Vec<Parameter> = Vec::new();
        for leaf in leaves {
            let field = format!("parameters.{}", leaf.name);
            if ["case", "error"].contains(&leaf.name.as_str()) || outputs.iter().flatten().any(|o| *o == leaf.name) {
                problem(&doc, &diag, leaf.key_span.clone(), &field, format!("`{}` is also a column of the table's; rename it", leaf.name));
                continue;
            }
            if let Some(other) = parameters.iter().find(|p| overlap(&p.name, &leaf.name)) {
                problem(
                    &doc,
                    &diag,
                    leaf.key_span.clone(),
                    &field,
                    format!("overlaps the parameter `{}`: each value is varied by one parameter", other.name),
                );
                continue;
            }
            let Some(t) = &base_tree else { continue };
            match overrides::locate(t, &leaf.name) {
                Ok(target) => parameters.push(Parameter { name: leaf.name, values: leaf.values, target }),
                Err(why) => problem(&doc, &diag, leaf.key_span.clone(), &field, why),
            }
        }
        let outputs = outputs.unwrap_or_default();
        if cases::case_count(&parameters) > cases::MAX_CASES
            || parameters.iter().try_fold(1usize, |n, p| n.checked_mul(p.values.len())).is_none()
        {
            problem(&doc, &diag, key_span(&tree, &["parameters"]), "parameters", format!("more than {} cases", cases::MAX_CASES));
        }
        let (name, kind, base, base_doc) = diag.finish((name, kind, base, base_doc)).map_err(|p| p.to_string())?;
        let (Some(name), Some(kind), Some(base), Some(base_doc)) = (name, kind, base, base_doc) else {
            return Err(format!("{}: the sweep could not be read", path.display()));
        };
        let sweep = Sweep {
            path: path.to_path_buf(),
            out_dir: PathBuf::from("runs").join("sweeps").join(&name),
            name,
            kind,
            base,
            base_text: base_doc.text().to_string(),
            parameters,
            outputs,
        };
        sweep.check_base()?;
        Ok(sweep)
    }

    /// The sweep's name (`[sweep] name`).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// What its cases run.
    pub fn kind(&self) -> Kind {
        self.kind
    }

    /// The sweep file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The base file (resolved against the sweep file's folder).
    pub fn base(&self) -> &Path {
        &self.base
    }

    /// The output folder: `runs/sweeps/NAME` unless set by [`Sweep::with_out_dir`].
    pub fn out_dir(&self) -> &Path {
        &self.out_dir
    }

    /// The same sweep writing into `dir`.
    pub fn with_out_dir(mut self, dir: impl Into<PathBuf>) -> Sweep {
        self.out_dir = dir.into();
        self
    }

    /// Number of cases.
    pub fn case_count(&self) -> usize {
        cases::case_count(&self.parameters)
    }

    /// The parameters' names (dotted paths), in order.
    pub fn parameter_names(&self) -> impl Iterator<Item = &str> {
        self.parameters.iter().map(|p| p.name.as_str())
    }

    /// The collected summary keys, in order.
    pub fn output_names(&self) -> impl Iterator<Item = &str> {
        self.outputs.iter().map(String::as_str)
    }

    /// Column names of the table in order: "case", the parameter names, the output names, "error".
    pub fn columns(&self) -> Vec<String> {
        let mut c = vec!["case".to_string()];
        c.extend(self.parameter_names().map(str::to_string));
        c.extend(self.outputs.iter().cloned());
        c.push("error".into());
        c
    }

    /// The parameter values of case `index` (`None` past the last case).
    pub fn case_parameters(&self, index: usize) -> Option<Vec<(String, Value)>> {
        cases::case_values(&self.parameters, index)
    }

    /// The folder of case `index`: `OUT/cases/NNNN` (four digits at least).
    pub fn case_dir(&self, index: usize) -> PathBuf {
        let width = self.case_count().saturating_sub(1).to_string().len().max(4);
        self.out_dir.join("cases").join(format!("{index:0width$}"))
    }

    /// The base file's text with the values of case `index` written in.
    pub fn case_text(&self, index: usize) -> Option<String> {
        let values = self.case_parameters(index)?;
        let edits: Vec<(Range<usize>, String)> =
            self.parameters.iter().zip(&values).map(|(p, (_, v))| (p.target.clone(), overrides::toml_literal(v))).collect();
        Some(overrides::apply(&self.base_text, &edits))
    }

    /// The base file must read as it is (a problem of it would fail every case).
    fn check_base(&self) -> Result<(), String> {
        let label = self.base.display().to_string();
        let problems = match self.kind {
            Kind::Scenario => {
                tugsim_sim::scenario::read_scenario_text(&label, &self.base, self.base_text.clone()).err().map(|p| p.to_string())
            }
            Kind::Polar => super::case_run::read_polar_file(&label, &self.base, self.base_text.clone(), Path::new(".")).err(),
        };
        match problems {
            Some(p) => Err(format!("{}: the base file {} does not read:\n{p}", self.path.display(), self.base.display())),
            None => Ok(()),
        }
    }
}

/// A parameter as written: its path, its values and where its key is.
struct Leaf {
    name: String,
    values: Vec<Value>,
    key_span: Range<usize>,
}

fn problem(doc: &Document, diag: &Diagnostics, span: Range<usize>, field: &str, message: String) {
    let (line, column) = doc.location(span.start);
    diag.push(Problem { file: doc.label().to_string(), line, column, field: field.to_string(), message });
}

/// The span of the key at `path` in the root table (the whole file when absent).
fn key_span(tree: &Spanned<DeTable<'_>>, path: &[&str]) -> Range<usize> {
    let mut table = tree.get_ref();
    let mut span = 0..0;
    for segment in path {
        let Some((k, v)) = table.iter().find(|(k, _)| k.get_ref().as_ref() == *segment) else { break };
        span = k.span();
        match v.get_ref() {
            DeValue::Table(t) => table = t,
            _ => break,
        }
    }
    span
}

/// True when one path is the other or lies inside it.
fn overlap(a: &str, b: &str) -> bool {
    let inside = |long: &str, short: &str| long == short || long.strip_prefix(short).is_some_and(|r| r.starts_with('.'));
    inside(a, b) || inside(b, a)
}

const RANGE_KEYS: [&str; 3] = ["from", "to", "step"];

/// The parameters of `[parameters]` (a dotted key is a nested table: walked down to its values).
fn collect_leaves(doc: &Document, diag: &Diagnostics, prefix: &str, table: &DeTable<'_>, out: &mut Vec<Leaf>) {
    for (k, v) in table.iter() {
        let name = if prefix.is_empty() { k.get_ref().to_string() } else { format!("{prefix}.{}", k.get_ref()) };
        let field = format!("parameters.{name}");
        let values = match v.get_ref() {
            DeValue::Table(t) if t.iter().all(|(k, _)| RANGE_KEYS.contains(&k.get_ref().as_ref())) && !t.is_empty() => {
                read_range(doc, diag, &field, v.span(), t)
            }
            DeValue::Table(t) => {
                collect_leaves(doc, diag, &name, t, out);
                continue;
            }
            DeValue::Array(items) => {
                if items.is_empty() {
                    problem(doc, diag, v.span(), &field, "an empty list gives no case: give at least one value".into());
                    None
                } else {
                    items.iter().map(|i| value_of(doc, diag, &field, i)).collect()
                }
            }
            _ => value_of(doc, diag, &field, v).map(|x| vec![x]),
        };
        if let Some(values) = values {
            out.push(Leaf { name, values, key_span: k.span() });
        }
    }
}

fn read_range(doc: &Document, diag: &Diagnostics, field: &str, span: Range<usize>, t: &DeTable<'_>) -> Option<Vec<Value>> {
    let get = |key: &str| -> Option<f64> {
        match t.iter().find(|(k, _)| k.get_ref().as_ref() == key) {
            None => {
                problem(
                    doc,
                    diag,
                    span.clone(),
                    &format!("{field}.{key}"),
                    "missing required field (a range is { from, to, step })".into(),
                );
                None
            }
            Some((_, v)) => match value_of(doc, diag, &format!("{field}.{key}"), v).and_then(|x| x.as_f64()) {
                Some(x) => Some(x),
                None => {
                    problem(doc, diag, v.span(), &format!("{field}.{key}"), "expected a number".into());
                    None
                }
            },
        }
    };
    let (from, to, step) = (get("from"), get("to"), get("step"));
    let values = match cases::range_values(from?, to?, step?) {
        Ok(v) => v,
        Err(e) => {
            problem(doc, diag, span, field, e);
            return None;
        }
    };
    Some(values.into_iter().map(Value::from).collect())
}

/// A value of a list: a number, a string, a boolean or an array of them.
fn value_of(doc: &Document, diag: &Diagnostics, field: &str, v: &Spanned<DeValue<'_>>) -> Option<Value> {
    let fail = |what: String| {
        problem(doc, diag, v.span(), field, what);
        None
    };
    match v.get_ref() {
        DeValue::Integer(i) => match i64::from_str_radix(&i.as_str().replace('_', ""), i.radix()) {
            Ok(x) => Some(Value::from(x)),
            Err(_) => fail(format!("expected an integer that fits 64 bits, got {}", i.as_str())),
        },
        DeValue::Float(f) => match f.as_str().replace('_', "").parse::<f64>() {
            Ok(x) if x.is_finite() => Some(Value::from(x)),
            _ => fail(format!("expected a finite number, got {}", f.as_str())),
        },
        DeValue::String(s) => Some(Value::String(s.to_string())),
        DeValue::Boolean(b) => Some(Value::Bool(*b)),
        DeValue::Array(items) => items.iter().map(|i| value_of(doc, diag, field, i)).collect::<Option<Vec<_>>>().map(Value::Array),
        other => fail(format!("expected a number, a string, a boolean or an array of them, got a {}", other.type_str())),
    }
}

/// `[outputs] collect`: the summary keys, at least one, each once.
fn read_outputs(root: &Table<'_>) -> Option<Vec<String>> {
    let o = root.table("outputs")?;
    if !o.contains("collect") {
        o.report("collect", "missing required field (expected a list of summary keys: collect = [\"max_tension_t\", …])");
    }
    let collect = o.opt_strings("collect");
    if let Some(c) = &collect {
        if c.is_empty() {
            o.report("collect", "give at least one summary key to collect");
        }
        for (i, k) in c.iter().enumerate() {
            if c[..i].contains(k) {
                o.report("collect", format!("`{k}` is listed twice"));
            }
            if ["case", "error"].contains(k) {
                o.report("collect", format!("`{k}` is a column of the table's own; it cannot be collected"));
            }
        }
    }
    o.finish();
    collect.map(|c| c.into_iter().map(str::to_string).collect())
}
