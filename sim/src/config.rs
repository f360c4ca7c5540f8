//! Reading the project's TOML files (scenarios, vessels, towlines) with precise diagnostics.
//!
//! Files are parsed into toml's spanned tree so that every problem can be reported as
//! `file:line:column: field: what was expected`. Readers collect *all* problems of a file
//! instead of stopping at the first one (`tugsim check` prints them all); unknown keys are
//! reported with a "did you mean" hint, non-finite numbers (TOML's `nan`, `inf`) are rejected,
//! and a string where a number is expected is reported as a unit error.

use std::cell::RefCell;
use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

use glam::DVec3;
use toml::Spanned;
use toml::de::{DeTable, DeValue};

/// One problem found in an input file.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// The file as given (relative paths stay relative).
    pub file: String,
    /// 1-based line (0 when the problem concerns the whole file).
    pub line: usize,
    /// 1-based column (0 when unknown).
    pub column: usize,
    /// Dotted field path, e.g. `vessel[0].initial.speed_kn`.
    pub field: String,
    /// What is wrong and what was expected.
    pub message: String,
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.line, self.field.is_empty()) {
            (0, true) => write!(f, "{}: {}", self.file, self.message),
            (0, false) => write!(f, "{}: {}: {}", self.file, self.field, self.message),
            (_, true) => write!(f, "{}:{}:{}: {}", self.file, self.line, self.column, self.message),
            (_, false) => write!(f, "{}:{}:{}: {}: {}", self.file, self.line, self.column, self.field, self.message),
        }
    }
}

/// All problems found while reading one or more files.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub struct Problems(pub Vec<Problem>);

impl fmt::Display for Problems {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, p) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{p}")?;
        }
        Ok(())
    }
}

impl Problems {
    /// A single whole-file problem.
    pub fn single(file: &str, field: &str, message: impl Into<String>) -> Self {
        Problems(vec![Problem { file: file.to_string(), line: 0, column: 0, field: field.to_string(), message: message.into() }])
    }
}

/// Largest input file read [bytes] (16 MiB: far above any scenario, vessel or table file).
pub const MAX_FILE_BYTES: u64 = 16 << 20;

/// The text of one input file and its line index.
#[derive(Clone, Debug)]
pub struct Document {
    label: String,
    path: PathBuf,
    text: String,
    line_starts: Vec<usize>,
}

impl Document {
    /// Reads a file from disk: a regular file of at most [`MAX_FILE_BYTES`] (a device such as
    /// `/dev/zero`, a FIFO or a folder is refused rather than read).
    pub fn read(path: &Path) -> Result<Self, Problems> {
        let label = path.display().to_string();
        let fail = |m: String| Problems::single(&label, "", m);
        let meta = std::fs::metadata(path).map_err(|e| fail(format!("cannot read the file: {e}")))?;
        if !meta.is_file() {
            return Err(fail("not a regular file (a device, pipe, socket or folder cannot be read as a file)".into()));
        }
        if meta.len() > MAX_FILE_BYTES {
            return Err(fail(format!("the file is {} bytes; an input file may have at most {MAX_FILE_BYTES}", meta.len())));
        }
        let text = std::fs::read_to_string(path).map_err(|e| fail(format!("cannot read the file: {e}")))?;
        Ok(Self::from_text(&label, path, text))
    }

    /// A document from text already in memory; `label` names it in messages.
    pub fn from_text(label: &str, path: &Path, text: String) -> Self {
        let mut line_starts = vec![0];
        line_starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        Self { label: label.to_string(), path: path.to_path_buf(), text, line_starts }
    }

    /// The name used in messages.
    pub fn label(&self) -> &str {
        &self.label
    }

    /// The text of the document.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The path the document was read from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Resolves a path written inside this document relative to the document's folder.
    pub fn resolve(&self, relative: &str) -> PathBuf {
        let p = Path::new(relative);
        if p.is_absolute() { p.to_path_buf() } else { self.path.parent().unwrap_or_else(|| Path::new(".")).join(p) }
    }

    /// 1-based (line, column) of a byte offset.
    pub fn location(&self, offset: usize) -> (usize, usize) {
        let line = self.line_starts.partition_point(|&s| s <= offset);
        let start = self.line_starts.get(line.saturating_sub(1)).copied().unwrap_or(0);
        let column = self.text.get(start..offset.min(self.text.len())).map_or(1, |s| s.chars().count() + 1);
        (line.max(1), column)
    }

    /// Parses the TOML syntax. Syntax errors are fatal for the file.
    pub fn parse(&self) -> Result<Spanned<DeTable<'_>>, Problems> {
        DeTable::parse(&self.text).map_err(|e| {
            let (line, column) = e.span().map_or((0, 0), |s| self.location(s.start));
            Problems(vec![Problem {
                file: self.label.clone(),
                line,
                column,
                field: String::new(),
                message: format!("TOML syntax error: {}", e.message().trim()),
            }])
        })
    }
}

/// Collects problems while reading.
#[derive(Debug, Default)]
pub struct Diagnostics {
    problems: RefCell<Vec<Problem>>,
}

impl Diagnostics {
    /// An empty collector.
    pub fn new() -> Self {
        Self::default()
    }

    /// Records a problem.
    pub fn push(&self, p: Problem) {
        self.problems.borrow_mut().push(p);
    }

    /// Moves problems of another collection in.
    pub fn extend(&self, p: Problems) {
        self.problems.borrow_mut().extend(p.0);
    }

    /// How many problems were reported so far.
    pub fn len(&self) -> usize {
        self.problems.borrow().len()
    }

    /// True when nothing was reported.
    pub fn is_empty(&self) -> bool {
        self.problems.borrow().is_empty()
    }

    /// `Ok(value)` when nothing was reported, otherwise all problems.
    pub fn finish<T>(self, value: T) -> Result<T, Problems> {
        let p = self.problems.into_inner();
        if p.is_empty() { Ok(value) } else { Err(Problems(p)) }
    }
}

/// Range and sign checks applied to numbers as they are read.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Check {
    /// Any finite number.
    Any,
    /// > 0.
    Positive,
    /// ≥ 0.
    NonNegative,
    /// In [lo, hi].
    Range(f64, f64),
}

impl Check {
    fn violated(self, x: f64) -> Option<String> {
        match self {
            Check::Any => None,
            Check::Positive if x <= 0.0 => Some(format!("must be > 0, got {x}")),
            Check::NonNegative if x < 0.0 => Some(format!("must be ≥ 0, got {x}")),
            Check::Range(lo, hi) if !(lo..=hi).contains(&x) => Some(format!("must be in [{lo}, {hi}], got {x}")),
            _ => None,
        }
    }
}

/// A table being read: tracks the keys used so unknown ones can be reported.
pub struct Table<'a> {
    doc: &'a Document,
    diag: &'a Diagnostics,
    path: String,
    span: Range<usize>,
    entries: &'a DeTable<'a>,
    used: RefCell<Vec<String>>,
}

fn unit_of(key: &str) -> Option<&'static str> {
    const UNITS: &[(&str, &str)] = &[
        ("_m_s", "m/s"),
        ("_deg_s", "deg/s"),
        ("_kn", "knots"),
        ("_deg", "degrees"),
        ("_rpm", "rpm"),
        ("_rps", "rev/s"),
        ("_s", "seconds"),
        ("_m2", "m²"),
        ("_m3", "m³"),
        ("_m", "metres"),
        ("_kg", "kg"),
        ("_kn_force", "kN"),
        ("_n", "newtons"),
        ("_t", "tonnes-force"),
        ("_kw", "kW"),
    ];
    UNITS.iter().find(|(s, _)| key.ends_with(s)).map(|(_, u)| *u)
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            cur[j + 1] = (prev[j] + usize::from(ca != *cb)).min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

fn number_of(v: &DeValue<'_>) -> Option<f64> {
    match v {
        DeValue::Integer(i) => i64::from_str_radix(i.as_str(), i.radix()).ok().map(|x| x as f64),
        DeValue::Float(f) => {
            // Digit separators are rare: copy only when there is one.
            let raw = f.as_str();
            let s: std::borrow::Cow<'_, str> = if raw.contains('_') { raw.replace('_', "").into() } else { raw.into() };
            match s.trim_start_matches(['+', '-']) {
                "nan" => Some(f64::NAN),
                "inf" => Some(if s.starts_with('-') { f64::NEG_INFINITY } else { f64::INFINITY }),
                _ => s.parse().ok(),
            }
        }
        _ => None,
    }
}

impl<'a> Table<'a> {
    /// The root table of a parsed document.
    pub fn root(doc: &'a Document, diag: &'a Diagnostics, root: &'a Spanned<DeTable<'a>>) -> Self {
        Self { doc, diag, path: String::new(), span: root.span(), entries: root.get_ref(), used: RefCell::new(Vec::new()) }
    }

    /// The document this table belongs to.
    pub fn document(&self) -> &'a Document {
        self.doc
    }

    /// The diagnostics collector.
    pub fn diagnostics(&self) -> &'a Diagnostics {
        self.diag
    }

    /// Dotted path of this table (empty for the root).
    pub fn path(&self) -> &str {
        &self.path
    }

    fn field(&self, key: &str) -> String {
        if self.path.is_empty() { key.to_string() } else { format!("{}.{key}", self.path) }
    }

    fn problem_at(&self, span: Range<usize>, field: String, message: String) {
        let (line, column) = self.doc.location(span.start);
        self.diag.push(Problem { file: self.doc.label.clone(), line, column, field, message });
    }

    /// Where this table is, as a message prefix: `file:line:column: path`.
    pub fn here(&self) -> String {
        let (line, column) = self.doc.location(self.span.start);
        format!("{}:{line}:{column}: {}", self.doc.label, if self.path.is_empty() { "(file)" } else { &self.path })
    }

    /// Reports a problem about `key` (at the key's value if present, else at the table).
    pub fn report(&self, key: &str, message: impl Into<String>) {
        let span = self.raw(key).map_or(self.span.clone(), Spanned::span);
        self.problem_at(span, self.field(key), message.into());
    }

    /// True if the key is present (does not mark it used).
    pub fn contains(&self, key: &str) -> bool {
        self.raw(key).is_some()
    }

    fn raw(&self, key: &str) -> Option<&'a Spanned<DeValue<'a>>> {
        self.entries.iter().find(|(k, _)| k.get_ref().as_ref() == key).map(|(_, v)| v)
    }

    fn get(&self, key: &str) -> Option<&'a Spanned<DeValue<'a>>> {
        self.used.borrow_mut().push(key.to_string());
        self.raw(key)
    }

    fn missing(&self, key: &str, what: &str) {
        self.problem_at(self.span.clone(), self.field(key), format!("missing required field (expected {what})"));
    }

    fn expect_number(&self, key: &str, v: &Spanned<DeValue<'a>>, check: Check) -> Option<f64> {
        // The unit is named only in messages (formatted when there is one to write).
        let unit = || unit_of(key).map_or(String::new(), |u| format!(" in {u}"));
        match number_of(v.get_ref()) {
            Some(x) if !x.is_finite() => {
                self.problem_at(v.span(), self.field(key), format!("expected a finite number{}, got {x}", unit()));
                None
            }
            Some(x) => match check.violated(x) {
                Some(msg) => {
                    self.problem_at(v.span(), self.field(key), msg);
                    None
                }
                None => Some(x),
            },
            None => {
                let got = match v.get_ref() {
                    DeValue::String(s) => {
                        format!("a string \"{s}\" (write a plain number{}; the unit is given by the field name, not by text)", unit())
                    }
                    other => format!("a {}", other.type_str()),
                };
                self.problem_at(v.span(), self.field(key), format!("expected a number{}, got {got}", unit()));
                None
            }
        }
    }

    /// A required number.
    pub fn number(&self, key: &str, check: Check) -> Option<f64> {
        match self.get(key) {
            Some(v) => self.expect_number(key, v, check),
            None => {
                self.missing(key, &format!("a number{}", unit_of(key).map_or(String::new(), |u| format!(" in {u}"))));
                None
            }
        }
    }

    /// An optional number (`None` if absent; absent and invalid are distinguished by the diagnostics).
    pub fn opt_number(&self, key: &str, check: Check) -> Option<f64> {
        self.get(key).and_then(|v| self.expect_number(key, v, check))
    }

    /// An optional number that may also be the word `"max"` (`Ok(None)`: absent or `"max"`, as much as
    /// there is); anything else is reported.
    pub fn opt_number_or_max(&self, key: &str, check: Check) -> Option<Option<f64>> {
        match self.get(key) {
            None => Some(None),
            Some(v) => match v.get_ref() {
                DeValue::String(s) if s.as_ref() == "max" => Some(None),
                DeValue::String(s) => {
                    self.problem_at(v.span(), self.field(key), format!("expected a number or \"max\", got \"{}\"", s.escape_debug()));
                    None
                }
                _ => self.expect_number(key, v, check).map(Some),
            },
        }
    }

    /// A number with a default when absent.
    pub fn number_or(&self, key: &str, default: f64, check: Check) -> f64 {
        match self.get(key) {
            Some(v) => self.expect_number(key, v, check).unwrap_or(default),
            None => default,
        }
    }

    /// A required string.
    pub fn string(&self, key: &str) -> Option<&'a str> {
        match self.get(key) {
            Some(v) => self.expect_string(key, v),
            None => {
                self.missing(key, "a string");
                None
            }
        }
    }

    /// A required name that becomes part of output column names and commands: letters, digits
    /// and `_` or `-`, starting with a letter, at most 40 characters.
    pub fn name(&self, key: &str) -> Option<&'a str> {
        let s = self.string(key)?;
        let ok = s.len() <= 40
            && s.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
            && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
        if ok {
            Some(s)
        } else {
            self.report(key, format!("\"{}\" is not a usable name: use letters, digits, '_' or '-', starting with a letter, at most 40 characters (it names CSV columns and commands)", s.escape_debug()));
            None
        }
    }

    fn expect_string(&self, key: &str, v: &'a Spanned<DeValue<'a>>) -> Option<&'a str> {
        match v.get_ref() {
            DeValue::String(s) => Some(s.as_ref()),
            other => {
                self.problem_at(v.span(), self.field(key), format!("expected a string, got a {}", other.type_str()));
                None
            }
        }
    }

    /// An optional string.
    pub fn opt_string(&self, key: &str) -> Option<&'a str> {
        self.get(key).and_then(|v| self.expect_string(key, v))
    }

    /// A string that must be one of `choices`.
    pub fn choice(&self, key: &str, choices: &[&'static str], default: Option<&'static str>) -> Option<&'static str> {
        let s = match (self.opt_string(key), default) {
            (Some(s), _) => s,
            (None, Some(d)) if !self.contains(key) => return Some(d),
            (None, None) if !self.contains(key) => {
                self.missing(key, &format!("one of {}", choices.join(", ")));
                return None;
            }
            _ => return None,
        };
        match choices.iter().find(|c| **c == s) {
            Some(c) => Some(c),
            None => {
                self.report(key, format!("unknown value \"{s}\"; expected one of: {}", choices.join(", ")));
                None
            }
        }
    }

    /// An optional boolean with a default.
    pub fn bool_or(&self, key: &str, default: bool) -> bool {
        match self.get(key) {
            Some(v) => match v.get_ref() {
                DeValue::Boolean(b) => *b,
                other => {
                    self.problem_at(v.span(), self.field(key), format!("expected true or false, got a {}", other.type_str()));
                    default
                }
            },
            None => default,
        }
    }

    fn sub(&self, key: &str, v: &'a Spanned<DeValue<'a>>, path: String) -> Option<Table<'a>> {
        match v.get_ref() {
            DeValue::Table(t) => {
                Some(Table { doc: self.doc, diag: self.diag, path, span: v.span(), entries: t, used: RefCell::new(Vec::new()) })
            }
            other => {
                self.problem_at(v.span(), self.field(key), format!("expected a table, got a {}", other.type_str()));
                None
            }
        }
    }

    /// A required sub-table.
    pub fn table(&self, key: &str) -> Option<Table<'a>> {
        match self.get(key) {
            Some(v) => self.sub(key, v, self.field(key)),
            None => {
                self.missing(key, "a table");
                None
            }
        }
    }

    /// An optional sub-table.
    pub fn opt_table(&self, key: &str) -> Option<Table<'a>> {
        self.get(key).and_then(|v| self.sub(key, v, self.field(key)))
    }

    /// An array of tables (`[[key]]`); empty when absent.
    pub fn tables(&self, key: &str) -> Vec<Table<'a>> {
        match self.get(key) {
            Some(v) => match v.get_ref() {
                DeValue::Array(items) => {
                    items.iter().enumerate().filter_map(|(i, item)| self.sub(key, item, format!("{}[{i}]", self.field(key)))).collect()
                }
                DeValue::Table(_) => self.sub(key, v, self.field(key)).into_iter().collect(),
                other => {
                    self.problem_at(v.span(), self.field(key), format!("expected an array of tables, got a {}", other.type_str()));
                    Vec::new()
                }
            },
            None => Vec::new(),
        }
    }

    /// An optional array of numbers.
    pub fn opt_numbers(&self, key: &str, check: Check) -> Option<Vec<f64>> {
        let v = self.get(key)?;
        match v.get_ref() {
            DeValue::Array(items) => {
                let mut out = Vec::with_capacity(items.len());
                for item in items {
                    out.push(self.expect_number(key, item, check)?);
                }
                Some(out)
            }
            other => {
                self.problem_at(v.span(), self.field(key), format!("expected an array of numbers, got a {}", other.type_str()));
                None
            }
        }
    }

    /// An optional array of strings (a brief's list of objectives).
    pub fn opt_strings(&self, key: &str) -> Option<Vec<&'a str>> {
        let v = self.get(key)?;
        match v.get_ref() {
            DeValue::Array(items) => {
                let mut out = Vec::with_capacity(items.len());
                for item in items {
                    out.push(self.expect_string(key, item)?);
                }
                Some(out)
            }
            other => {
                self.problem_at(v.span(), self.field(key), format!("expected an array of strings, got a {}", other.type_str()));
                None
            }
        }
    }

    /// A required array of numbers.
    pub fn numbers(&self, key: &str, check: Check) -> Option<Vec<f64>> {
        if !self.contains(key) {
            self.missing(key, "an array of numbers");
            return None;
        }
        self.opt_numbers(key, check)
    }

    /// A required point `{ x = .., y = .., z = .. }` or `[x, y, z]` in metres.
    pub fn point(&self, key: &str) -> Option<DVec3> {
        let v = match self.get(key) {
            Some(v) => v,
            None => {
                self.missing(key, "a point [x, y, z] in metres");
                return None;
            }
        };
        match v.get_ref() {
            DeValue::Array(items) if items.len() == 3 => {
                let x = self.expect_number(key, &items[0], Check::Any)?;
                let y = self.expect_number(key, &items[1], Check::Any)?;
                let z = self.expect_number(key, &items[2], Check::Any)?;
                Some(DVec3::new(x, y, z))
            }
            _ => {
                self.problem_at(
                    v.span(),
                    self.field(key),
                    "expected a point [x, y, z] in metres (body frame: x fwd, y stbd, z down)".into(),
                );
                None
            }
        }
    }

    /// Marks keys as known without reading them (documentation-only keys such as `source`).
    pub fn allow(&self, keys: &[&str]) {
        self.used.borrow_mut().extend(keys.iter().map(|k| k.to_string()));
    }

    /// All keys of this table, in file order.
    pub fn keys(&self) -> Vec<&'a str> {
        self.entries.iter().map(|(k, _)| k.get_ref().as_ref()).collect()
    }

    /// [`Table::finish`] after a reader that returned `ok`: a reader that gave up early (it
    /// reported why) left later keys unread, and those are not unknown, so nothing more is
    /// reported for the table then (only real problems are).
    pub fn finish_if_read(self, ok: bool) {
        if ok {
            self.finish();
        }
    }

    /// Reports every key that was not read. Call after reading all fields.
    pub fn finish(self) {
        let used = self.used.borrow();
        for (k, v) in self.entries.iter() {
            let key = k.get_ref().as_ref();
            if !used.iter().any(|u| u == key) {
                let hint = used
                    .iter()
                    .map(|u| (edit_distance(key, u), u.as_str()))
                    .filter(|(d, _)| *d <= 3.max(key.len() / 3))
                    .min()
                    .map_or(String::new(), |(_, u)| format!("; did you mean `{u}`?"));
                let _ = v;
                self.problem_at(k.span(), self.field(key), format!("unknown field{hint}"));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(text: &str, f: impl FnOnce(&Table<'_>)) -> Vec<Problem> {
        let doc = Document::from_text("t.toml", Path::new("t.toml"), text.to_string());
        let diag = Diagnostics::new();
        match doc.parse() {
            Ok(root) => {
                let t = Table::root(&doc, &diag, &root);
                f(&t);
                t.finish();
            }
            Err(p) => diag.extend(p),
        }
        diag.finish(()).err().map(|p| p.0).unwrap_or_default()
    }

    #[test]
    fn misspelt_field_is_reported_with_line_and_hint() {
        let p = read("[scenario]\nduraton_s = 10\n", |t| {
            let s = t.table("scenario").expect("table");
            let _ = s.opt_number("duration_s", Check::Positive);
            s.finish();
        });
        assert_eq!(p.len(), 1);
        assert_eq!(p[0].line, 2);
        assert_eq!(p[0].field, "scenario.duraton_s");
        assert!(p[0].message.contains("did you mean `duration_s`"), "{}", p[0].message);
    }

    #[test]
    fn nan_negative_and_unit_text_are_rejected() {
        let p = read("a_s = nan\nb_s = -3\nc_kn = \"10 kn\"\n", |t| {
            assert!(t.number("a_s", Check::Positive).is_none());
            assert!(t.number("b_s", Check::Positive).is_none());
            assert!(t.number("c_kn", Check::Any).is_none());
        });
        assert_eq!(p.len(), 3);
        assert_eq!((p[0].line, p[1].line, p[2].line), (1, 2, 3));
        assert!(p[0].message.contains("finite"));
        assert!(p[1].message.contains("> 0"));
        assert!(p[2].message.contains("knots") && p[2].message.contains("string"));
    }

    #[test]
    fn syntax_error_has_a_location() {
        let p = read("a = [1, 2\n", |_| {});
        assert_eq!(p.len(), 1);
        assert!(p[0].line >= 1 && p[0].message.contains("syntax"));
    }

    #[test]
    fn missing_field_is_reported() {
        let p = read("[x]\n", |t| {
            let x = t.table("x").expect("x");
            assert!(x.number("length_m", Check::Positive).is_none());
            x.finish();
        });
        assert_eq!(p.len(), 1);
        assert!(p[0].message.contains("missing"));
        assert_eq!(p[0].field, "x.length_m");
    }
}
