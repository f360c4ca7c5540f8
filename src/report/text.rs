//! Text for the report: HTML/SVG escaping of everything read from files, and the way numbers,
//! times and verdicts are written.

/// Escapes `&`, `<`, `>`, `"` and `'` for HTML text and attribute values (also in SVG).
pub fn esc(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// A value with the digits a table needs: whole numbers from 1000 up, then 1, 2 or 3
/// decimals as the value gets smaller, trailing zeros dropped; `—` when not finite.
pub fn num(v: f64) -> String {
    if !v.is_finite() {
        return "—".into();
    }
    let a = v.abs();
    let decimals = if a >= 1000.0 {
        0
    } else if a >= 100.0 {
        1
    } else if a >= 1.0 {
        2
    } else {
        3
    };
    let mut s = format!("{v:.decimals$}");
    if s.contains('.') {
        s = s.trim_end_matches('0').trim_end_matches('.').to_string();
    }
    if s == "-0" { "0".into() } else { s }
}

/// A value with its unit (`—` for none).
pub fn with_unit(v: Option<f64>, unit: &str) -> String {
    match v {
        Some(v) if v.is_finite() && unit.is_empty() => num(v),
        Some(v) if v.is_finite() => format!("{} {unit}", num(v)),
        _ => "—".into(),
    }
}

/// A signed difference (`+1.5`, `−2`, `0`).
pub fn signed(v: f64) -> String {
    if !v.is_finite() {
        return "—".into();
    }
    let s = num(v.abs());
    if s == "0" {
        s
    } else if v > 0.0 {
        format!("+{s}")
    } else {
        format!("−{s}")
    }
}

/// A simulated time: `412.3 s`.
pub fn time_s(t: f64) -> String {
    if t.is_finite() { format!("{t:.1} s") } else { "—".into() }
}

/// `PASS` or `FAIL`.
pub fn verdict(passed: bool) -> &'static str {
    if passed { "PASS" } else { "FAIL" }
}

/// An RFC 3339 UTC time as `2026-12-17 07:00 UTC` (other texts as they are).
pub fn utc(text: &str) -> String {
    let b = text.as_bytes();
    let shaped = b.len() >= 17 && b[4] == b'-' && b[7] == b'-' && b[10] == b'T' && b[13] == b':' && text.ends_with('Z');
    match (shaped, text.get(..10), text.get(11..16)) {
        (true, Some(date), Some(time)) => format!("{date} {time} UTC"),
        _ => text.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_and_numbers() {
        assert_eq!(esc(r#"<b a="x">&'"#), "&lt;b a=&quot;x&quot;&gt;&amp;&#39;");
        assert_eq!(num(1213.0), "1213");
        assert_eq!(num(62.5), "62.5");
        assert_eq!(num(0.125), "0.125");
        assert_eq!(num(12.3456), "12.35");
        assert_eq!(num(-0.0001), "0");
        assert_eq!(num(f64::NAN), "—");
        assert_eq!(signed(-2.0), "−2");
        assert_eq!(signed(1.25), "+1.25");
        assert_eq!(with_unit(Some(1100.0), "s"), "1100 s");
        assert_eq!(utc("2026-12-17T07:00:00Z"), "2026-12-17 07:00 UTC");
        assert_eq!(utc("yesterday"), "yesterday");
    }
}
