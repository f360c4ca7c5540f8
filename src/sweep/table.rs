//! A case's row and the sweep's table: `sweep.csv`, one row per case sorted by case, the columns
//! of [`Sweep::columns`](super::Sweep::columns). Numbers are written with Rust's shortest
//! round-trip formatting and a row read back from its JSON is the row written, so the table is
//! the same bytes whichever way its cases ran.

use serde::{Deserialize, Serialize};
use serde_json::Value;

use super::Sweep;

/// The outcome of one case: its parameter values, the summary keys collected, or its error.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct CaseRow {
    /// Case number, from 0.
    pub case: usize,
    /// The case's parameter values, in the sweep's order.
    pub parameters: Vec<(String, Value)>,
    /// The collected summary keys, in the sweep's order (empty when the case failed).
    pub outputs: Vec<(String, Value)>,
    /// Why the case failed (one line), `None` when it ran.
    pub error: Option<String>,
}

impl CaseRow {
    /// The row as JSON (what `row.json` holds and what the Python package passes between workers).
    pub fn to_json(&self) -> String {
        // Strings, numbers and pairs only: serialising cannot fail.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// A row from its JSON.
    pub fn from_json(text: &str) -> Result<CaseRow, String> {
        serde_json::from_str(text).map_err(|e| format!("not a sweep case row: {e}"))
    }

    /// True when the case ran.
    pub fn ok(&self) -> bool {
        self.error.is_none()
    }
}

/// One CSV field: a number in its shortest round-trip form, a string quoted when it must be, an
/// empty field for no value.
pub fn csv_field(v: &Value) -> String {
    match v {
        Value::Null => String::new(),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) => match (n.as_i64(), n.as_u64(), n.as_f64()) {
            (Some(i), _, _) => i.to_string(),
            (None, Some(u), _) => u.to_string(),
            (None, None, Some(f)) => f.to_string(),
            _ => n.to_string(),
        },
        Value::String(s) => quote(s),
        other => quote(&other.to_string()),
    }
}

fn quote(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) || s.starts_with(' ') || s.ends_with(' ') {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The `sweep.csv` text for `rows` (sorted by case, one row per case: a case given twice keeps
/// its last row), columns [`Sweep::columns`].
pub fn table_csv(sweep: &Sweep, rows: &[CaseRow]) -> String {
    let columns = sweep.columns();
    let mut sorted: Vec<&CaseRow> = Vec::with_capacity(rows.len());
    for r in rows {
        match sorted.iter().position(|s| s.case == r.case) {
            Some(i) => sorted[i] = r,
            None => sorted.push(r),
        }
    }
    sorted.sort_by_key(|r| r.case);
    let mut out = columns.iter().map(|c| quote(c)).collect::<Vec<_>>().join(",");
    out.push('\n');
    let find = |pairs: &[(String, Value)], name: &str| pairs.iter().find(|(k, _)| k == name).map(|(_, v)| csv_field(v));
    for r in sorted {
        let mut fields = vec![r.case.to_string()];
        fields.extend(sweep.parameter_names().map(|p| find(&r.parameters, p).unwrap_or_default()));
        fields.extend(sweep.output_names().map(|o| find(&r.outputs, o).unwrap_or_default()));
        fields.push(r.error.as_deref().map(quote).unwrap_or_default());
        out.push_str(&fields.join(","));
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_are_shortest_round_trip_and_quoted_when_needed() {
        assert_eq!(csv_field(&Value::from(6.0)), "6");
        assert_eq!(csv_field(&Value::from(0.1 + 0.2)), "0.30000000000000004");
        assert_eq!(csv_field(&Value::from(1e-7)), "0.0000001");
        assert_eq!(csv_field(&Value::from(-3)), "-3");
        assert_eq!(csv_field(&Value::Null), "");
        assert_eq!(csv_field(&Value::from(false)), "false");
        assert_eq!(csv_field(&Value::from("a, \"b\"")), "\"a, \"\"b\"\"\"");
        let x = 123.456_789_012_345_67_f64;
        assert_eq!(csv_field(&Value::from(x)).parse::<f64>().unwrap(), x);
    }

    #[test]
    fn a_row_survives_its_json() {
        let row = CaseRow {
            case: 3,
            parameters: vec![("a.b".into(), Value::from(0.1 + 0.2)), ("n".into(), Value::from(7)), ("s".into(), Value::from("x"))],
            outputs: vec![("t".into(), Value::from(1.0 / 3.0)), ("z".into(), Value::Null), ("f".into(), Value::from(6.0))],
            error: None,
        };
        let back = CaseRow::from_json(&row.to_json()).unwrap();
        assert_eq!(back, row);
        assert_eq!(back.outputs[2].1.as_f64(), Some(6.0));
        assert!(CaseRow::from_json("{}").is_err());
    }
}
