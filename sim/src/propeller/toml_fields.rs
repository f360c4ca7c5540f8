//! Typed access to the numeric fields of the propeller coefficient files.
//!
//! The coefficient assets (`assets/propellers/*.toml`) are read as untyped TOML tables so that
//! every error can name the exact dotted path of the bad field (e.g. `kt_total.coef[3]`).
//! Integers are accepted wherever a real number is expected (TOML writes `4` and `4.0`
//! differently); every value must be finite.

use super::error::{PropellerError, Result};
use toml::{Table, Value};

/// Parses TOML text into a table.
pub fn parse_table(text: &str) -> Result<Table> {
    Ok(text.parse::<Table>()?)
}

/// Joins a parent path and a key into a dotted path (`parent.key`, or `key` at the root).
pub fn join(parent: &str, key: &str) -> String {
    if parent.is_empty() { key.to_owned() } else { format!("{parent}.{key}") }
}

/// Returns the value at `key`, or a `MissingField` error naming `parent.key`.
pub fn get<'a>(table: &'a Table, parent: &str, key: &str) -> Result<&'a Value> {
    table.get(key).ok_or_else(|| PropellerError::MissingField { field: join(parent, key) })
}

/// Returns the sub-table at `key`.
pub fn table<'a>(table: &'a Table, parent: &str, key: &str) -> Result<&'a Table> {
    get(table, parent, key)?.as_table().ok_or_else(|| PropellerError::WrongType { field: join(parent, key), expected: "a table" })
}

/// Converts a TOML value to a finite `f64` (integers accepted).
pub fn value_as_f64(value: &Value, field: &str) -> Result<f64> {
    let x = match value {
        Value::Float(x) => *x,
        // Exponents and blade numbers are small integers; the conversion is exact for them.
        Value::Integer(i) => *i as f64,
        _ => {
            return Err(PropellerError::WrongType { field: field.to_owned(), expected: "a number" });
        }
    };
    if x.is_finite() { Ok(x) } else { Err(PropellerError::NonFinite { field: field.to_owned() }) }
}

/// Reads the finite number at `key`.
pub fn number(table: &Table, parent: &str, key: &str) -> Result<f64> {
    value_as_f64(get(table, parent, key)?, &join(parent, key))
}

/// Reads the finite number at `key` if the key is present.
pub fn optional_number(table: &Table, parent: &str, key: &str) -> Result<Option<f64>> {
    match table.get(key) {
        Some(v) => value_as_f64(v, &join(parent, key)).map(Some),
        None => Ok(None),
    }
}

/// Reads the array of finite numbers at `key`.
pub fn numbers(table: &Table, parent: &str, key: &str) -> Result<Vec<f64>> {
    let field = join(parent, key);
    let array = get(table, parent, key)?
        .as_array()
        .ok_or_else(|| PropellerError::WrongType { field: field.clone(), expected: "an array of numbers" })?;
    array.iter().enumerate().map(|(i, v)| value_as_f64(v, &format!("{field}[{i}]"))).collect()
}

/// Reads the array at `key` and checks that it has `expected` entries.
pub fn numbers_len(table: &Table, parent: &str, key: &str, expected: usize) -> Result<Vec<f64>> {
    let v = numbers(table, parent, key)?;
    if v.len() == expected { Ok(v) } else { Err(PropellerError::LengthMismatch { field: join(parent, key), expected, found: v.len() }) }
}

/// Reads an array of small non-negative integer exponents (stored as integers or integral
/// floats) at `key`, checking that it has `expected` entries and that each entry is `<= max`.
pub fn exponents(table: &Table, parent: &str, key: &str, expected: usize, max: u32) -> Result<Vec<u32>> {
    let field = join(parent, key);
    let raw = numbers_len(table, parent, key, expected)?;
    raw.iter()
        .enumerate()
        .map(|(i, &x)| {
            if x >= 0.0 && x <= f64::from(max) && x.fract() == 0.0 {
                // Checked above: integral and within 0..=max, so the cast is exact.
                Ok(x as u32)
            } else {
                Err(PropellerError::Invalid {
                    field: format!("{field}[{i}]"),
                    reason: format!("exponent must be an integer in 0..={max}, found {x}"),
                })
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t(text: &str) -> Table {
        parse_table(text).unwrap()
    }

    #[test]
    fn numbers_accept_integers_and_floats() {
        let tab = t("a = [1, 2.5, -3]\nb = 4\n[s]\nc = 0.25");
        assert_eq!(numbers(&tab, "", "a").unwrap(), vec![1.0, 2.5, -3.0]);
        assert_eq!(number(&tab, "", "b").unwrap(), 4.0);
        let s = table(&tab, "", "s").unwrap();
        assert_eq!(number(s, "s", "c").unwrap(), 0.25);
        assert_eq!(optional_number(s, "s", "zz").unwrap(), None);
    }

    #[test]
    fn errors_name_the_field() {
        let tab = t("[s]\na = [1.0, \"x\"]\nb = nan\nc = [1, 2]\nd = [0, 1.5]\ne = 'text'");
        let s = table(&tab, "", "s").unwrap();
        let e = numbers(s, "s", "a").unwrap_err();
        assert!(e.to_string().contains("s.a[1]"), "{e}");
        let e = number(s, "s", "b").unwrap_err();
        assert!(matches!(e, PropellerError::NonFinite { ref field } if field == "s.b"));
        let e = numbers_len(s, "s", "c", 3).unwrap_err();
        assert!(matches!(e, PropellerError::LengthMismatch { expected: 3, found: 2, .. }));
        let e = exponents(s, "s", "d", 2, 6).unwrap_err();
        assert!(e.to_string().contains("s.d[1]"), "{e}");
        let e = number(s, "s", "missing").unwrap_err();
        assert!(e.to_string().contains("s.missing"), "{e}");
        let e = number(s, "s", "e").unwrap_err();
        assert!(matches!(e, PropellerError::WrongType { .. }));
        let e = table(&tab, "", "nope").unwrap_err();
        assert!(matches!(e, PropellerError::MissingField { .. }));
    }
}
