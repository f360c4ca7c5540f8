//! Which files a run read, and their SHA-256, so that a replay can refuse to run against edited
//! inputs. The files are found by walking the scenario's TOML: every string value that names an
//! existing file relative to the file it is written in (`file = "../vessels/kvlcc2.toml"`,
//! `ka_polynomial = "../../propellers/ka470_19a_poly.toml"`, …) is an input, and TOML inputs are
//! walked in turn. This follows the readers without reaching into them: whatever a reader can
//! resolve, this finds.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use anyhow::Result;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// An input file of a run.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct InputFile {
    /// Absolute path when recorded.
    pub path: String,
    /// SHA-256 of its bytes, hex.
    pub sha256: String,
}

/// SHA-256 of a file's bytes, hex (a non-regular or oversized file is an error).
pub fn sha256_of(path: &Path) -> Result<String> {
    crate::files::check_regular(path)?;
    let bytes = std::fs::read(path)?;
    Ok(Sha256::digest(&bytes).iter().map(|b| format!("{b:02x}")).collect())
}

/// The distinct string values of a TOML text, found by a lexical scan (basic and literal
/// strings outside comments; multi-line strings are skipped, they are never file names). A scan
/// rather than a parse: a script of 10⁵ events is 8 MB of TOML, which the scenario reader has
/// already parsed and checked; this only needs its strings (keys in quotes come along, and are
/// harmless: only strings naming an existing file count).
fn strings(text: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let b = text.as_bytes();
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'#' => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
            }
            q @ (b'"' | b'\'') => {
                if b[i..].starts_with(if q == b'"' { b"\"\"\"" } else { b"'''" }) {
                    // Multi-line string: skip to its end.
                    let close: &[u8] = if q == b'"' { b"\"\"\"" } else { b"'''" };
                    i += 3;
                    while i < b.len() && !b[i..].starts_with(close) {
                        i += if q == b'"' && b[i] == b'\\' { 2 } else { 1 };
                    }
                    i += 3;
                    continue;
                }
                let start = i + 1;
                let mut j = start;
                let mut escaped = false;
                while j < b.len() && b[j] != q && b[j] != b'\n' {
                    if q == b'"' && b[j] == b'\\' {
                        escaped = true;
                        j += 1;
                    }
                    j += 1;
                }
                // A string with escapes is not a path the readers would resolve as written.
                if !escaped && j > start && j - start < 4096 && j <= b.len() {
                    out.insert(text[start..j].to_string());
                }
                i = j + 1;
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    out
}

fn walk(text: &str, dir: &Path, found: &mut Vec<PathBuf>) {
    found.extend(strings(text).into_iter().map(|s| dir.join(s)).filter(|p| p.is_file()));
}

/// Every file reachable from the scenario (itself first), with its hash.
pub fn input_files(scenario: &Path) -> Result<Vec<InputFile>> {
    let mut seen = BTreeSet::new();
    let mut order = Vec::new();
    let mut queue = vec![scenario.to_path_buf()];
    while let Some(p) = queue.pop() {
        let canon = std::fs::canonicalize(&p).unwrap_or(p);
        if !seen.insert(canon.clone()) {
            continue;
        }
        if canon.extension().is_some_and(|e| e == "toml")
            && let Ok(text) = crate::files::read_input(&canon)
        {
            let mut found = Vec::new();
            walk(&text, canon.parent().unwrap_or(Path::new(".")), &mut found);
            queue.extend(found.into_iter().rev());
        }
        order.push(canon);
    }
    order.iter().map(|p| Ok(InputFile { path: p.display().to_string(), sha256: sha256_of(p)? })).collect()
}

/// The first recorded input whose present content differs (or that is gone), with why.
pub fn changed_input(recorded: &[InputFile]) -> Option<String> {
    recorded.iter().find_map(|f| match sha256_of(Path::new(&f.path)) {
        Ok(h) if h == f.sha256 => None,
        Ok(_) => Some(format!("{} changed since the run was recorded", f.path)),
        Err(e) => Some(format!("{} cannot be read any more ({e})", f.path)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn values<'a>(v: &'a toml::Value, out: &mut BTreeSet<&'a str>) {
        match v {
            toml::Value::String(s) => {
                out.insert(s);
            }
            toml::Value::Array(items) => items.iter().for_each(|v| values(v, out)),
            toml::Value::Table(t) => t.values().for_each(|v| values(v, out)),
            _ => {}
        }
    }

    #[test]
    fn the_scan_finds_every_string_value_a_parse_finds_in_the_shipped_files() {
        let mut stack = vec![PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets")];
        let mut files = 0;
        while let Some(d) = stack.pop() {
            for e in std::fs::read_dir(&d).expect("assets").flatten() {
                let p = e.path();
                if p.is_dir() {
                    stack.push(p);
                } else if p.extension().is_some_and(|x| x == "toml") {
                    let text = std::fs::read_to_string(&p).expect("read");
                    let parsed = toml::Value::Table(toml::from_str(&text).expect("shipped files parse"));
                    let mut expected = BTreeSet::new();
                    values(&parsed, &mut expected);
                    let scanned = strings(&text);
                    for s in expected.iter().filter(|s| !s.contains('\\') && !s.contains('\n')) {
                        assert!(scanned.contains(*s), "{}: \"{s}\" not found by the scan", p.display());
                    }
                    files += 1;
                }
            }
        }
        assert!(files > 20, "{files} files");
        // Comments and multi-line strings are skipped; escapes are not paths.
        let s = strings("a = \"x.toml\" # \"in-comment.toml\"\nb = '''\nnot.toml'''\nc = 'lit.csv'\nd = \"e\\\\scaped\"\n");
        assert_eq!(s.into_iter().collect::<Vec<_>>(), vec!["lit.csv".to_string(), "x.toml".to_string()]);
    }
}
