//! A case's values written into the base file's text: each parameter names a value of the base
//! file by its dotted path (`vessel.1.initial.speed_kn`: key, array index, key), and the case's
//! value replaces that value's text in place, so every other byte stays where it was and the
//! normal reader of the file reports problems at the base file's own lines and columns.

use std::ops::Range;

use serde_json::Value;
use toml::Spanned;
use toml::de::{DeTable, DeValue};

/// Where the value at the dotted `path` is in the text of `tree` [bytes], or why the path names
/// no value of it.
pub fn locate(tree: &Spanned<DeTable<'_>>, path: &str) -> Result<Range<usize>, String> {
    let mut table: Option<&DeTable<'_>> = Some(tree.get_ref());
    let mut value: Option<&Spanned<DeValue<'_>>> = None;
    let mut walked = String::new();
    for segment in path.split('.') {
        let next = match (table, value.map(Spanned::get_ref)) {
            (Some(t), _) => match t.iter().find(|(k, _)| k.get_ref().as_ref() == segment) {
                Some((_, v)) => v,
                None => {
                    let keys: Vec<&str> = t.iter().map(|(k, _)| k.get_ref().as_ref()).collect();
                    let what = if walked.is_empty() { "the base file".to_string() } else { format!("`{walked}`") };
                    return Err(format!(
                        "{what} has no `{segment}` (it has: {}); a parameter replaces a value written in the base file",
                        keys.join(", ")
                    ));
                }
            },
            (None, Some(DeValue::Array(items))) => {
                let Ok(i) = segment.parse::<usize>() else {
                    return Err(format!(
                        "`{walked}` is an array: the next part of the path is an index (0 to {})",
                        items.len().saturating_sub(1)
                    ));
                };
                match items.get(i) {
                    Some(v) => v,
                    None => {
                        return Err(format!(
                            "`{walked}` has {} entries: index {i} is past the last ({})",
                            items.len(),
                            items.len().saturating_sub(1)
                        ));
                    }
                }
            }
            (None, Some(other)) => return Err(format!("`{walked}` is a {}, not a table or an array", other.type_str())),
            (None, None) => return Err(format!("`{path}` is not a path into the base file")),
        };
        if !walked.is_empty() {
            walked.push('.');
        }
        walked.push_str(segment);
        table = match next.get_ref() {
            DeValue::Table(t) => Some(t),
            _ => None,
        };
        value = Some(next);
    }
    let Some(v) = value else { return Err(format!("`{path}` is not a path into the base file")) };
    match v.get_ref() {
        DeValue::Table(t) => {
            let keys: Vec<&str> = t.iter().map(|(k, _)| k.get_ref().as_ref()).collect();
            Err(format!("`{path}` is a table; name one of its values ({})", keys.join(", ")))
        }
        DeValue::Array(items) if items.iter().any(|i| matches!(i.get_ref(), DeValue::Table(_))) => {
            Err(format!("`{path}` is an array of tables; name a value of one entry (`{path}.0.…`)"))
        }
        _ => Ok(v.span()),
    }
}

/// The TOML text of a value: a float always with a point or an exponent (`30.0`), an integer as
/// written, a string quoted and escaped, an array inline.
pub fn toml_literal(v: &Value) -> String {
    match v {
        Value::Number(n) => match (n.as_i64(), n.as_u64(), n.as_f64()) {
            (Some(i), _, _) => i.to_string(),
            (None, Some(u), _) => u.to_string(),
            (None, None, Some(f)) => format!("{f:?}"),
            _ => n.to_string(),
        },
        // JSON's escapes (\" \\ \n \t \uXXXX) are TOML's basic-string escapes.
        Value::String(s) => Value::String(s.clone()).to_string(),
        Value::Bool(b) => b.to_string(),
        Value::Array(items) => format!("[{}]", items.iter().map(toml_literal).collect::<Vec<_>>().join(", ")),
        Value::Object(map) => {
            format!(
                "{{ {} }}",
                map.iter().map(|(k, v)| format!("{} = {}", Value::String(k.clone()), toml_literal(v))).collect::<Vec<_>>().join(", ")
            )
        }
        Value::Null => "\"\"".into(),
    }
}

/// `text` with each range replaced by its new text (the ranges do not overlap).
pub fn apply(text: &str, edits: &[(Range<usize>, String)]) -> String {
    let mut sorted: Vec<&(Range<usize>, String)> = edits.iter().collect();
    sorted.sort_by_key(|(r, _)| r.start);
    let mut out = String::with_capacity(text.len() + 64);
    let mut at = 0;
    for (r, new) in sorted {
        if r.start < at || r.end > text.len() {
            continue;
        }
        out.push_str(text.get(at..r.start).unwrap_or(""));
        out.push_str(new);
        at = r.end;
    }
    out.push_str(text.get(at..).unwrap_or(""));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const BASE: &str = "[scenario]\nname = \"x\"   # the name\nduration_s = 60.0\n\n[[vessel]]\nname = \"a\"\n[[vessel]]\nname = \"b\"\n[vessel.initial]\nspeed_kn = 10\nastern_of = { line = \"l\", chord_over_length = 0.99 }\n";

    fn replaced(path: &str, v: Value) -> Result<String, String> {
        let tree = DeTable::parse(BASE).unwrap();
        let r = locate(&tree, path)?;
        Ok(apply(BASE, &[(r, toml_literal(&v))]))
    }

    #[test]
    fn a_value_is_replaced_in_place() {
        let t = replaced("scenario.duration_s", Value::from(30.0)).unwrap();
        assert_eq!(t, BASE.replace("duration_s = 60.0", "duration_s = 30.0"));
        let t = replaced("scenario.name", Value::from("y \"z\"")).unwrap();
        assert_eq!(t, BASE.replace("name = \"x\"   # the name", "name = \"y \\\"z\\\"\"   # the name"));
        let t = replaced("vessel.1.initial.speed_kn", Value::from(7)).unwrap();
        assert_eq!(t, BASE.replace("speed_kn = 10", "speed_kn = 7"));
        let t = replaced("vessel.1.initial.astern_of.chord_over_length", Value::from(0.95)).unwrap();
        assert_eq!(t, BASE.replace("0.99", "0.95"));
        assert_eq!(t.lines().count(), BASE.lines().count());
        // What was written reads back as the value.
        let tree = DeTable::parse(&t).unwrap();
        let r = locate(&tree, "vessel.1.initial.astern_of.chord_over_length").unwrap();
        assert_eq!(&t[r], "0.95");
    }

    #[test]
    fn paths_that_name_no_value_say_why() {
        assert!(replaced("scenario.dt_s", Value::from(1)).unwrap_err().contains("has no `dt_s`"));
        assert!(replaced("vessel.2.name", Value::from(1)).unwrap_err().contains("index 2 is past the last"));
        assert!(replaced("vessel.x", Value::from(1)).unwrap_err().contains("an index"));
        assert!(replaced("vessel", Value::from(1)).unwrap_err().contains("array of tables"));
        assert!(replaced("scenario", Value::from(1)).unwrap_err().contains("is a table"));
        assert!(replaced("scenario.name.x", Value::from(1)).unwrap_err().contains("not a table"));
    }

    #[test]
    fn literals_are_toml() {
        assert_eq!(toml_literal(&Value::from(30.0)), "30.0");
        assert_eq!(toml_literal(&Value::from(1e-7)), "1e-7");
        assert_eq!(toml_literal(&Value::from(-3)), "-3");
        assert_eq!(toml_literal(&Value::from(true)), "true");
        assert_eq!(toml_literal(&serde_json::json!([1, 2.5, "a"])), "[1, 2.5, \"a\"]");
        let back: toml::Table = toml::from_str(&format!("x = {}", toml_literal(&Value::from("a\nb\\c\u{1}")))).unwrap();
        assert_eq!(back["x"].as_str(), Some("a\nb\\c\u{1}"));
    }
}
