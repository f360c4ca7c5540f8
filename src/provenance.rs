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

/// Collects the distinct string values of a document (each is looked up on disk once: a
/// script of 10⁵ events repeats a handful of strings).
fn strings<'a>(value: &'a toml::Value, out: &mut BTreeSet<&'a str>) {
    match value {
        toml::Value::String(s) if s.len() < 4096 => {
            out.insert(s);
        }
        toml::Value::Array(items) => items.iter().for_each(|v| strings(v, out)),
        toml::Value::Table(t) => t.values().for_each(|v| strings(v, out)),
        _ => {}
    }
}

fn walk(value: &toml::Value, dir: &Path, found: &mut Vec<PathBuf>) {
    let mut distinct = BTreeSet::new();
    strings(value, &mut distinct);
    found.extend(distinct.into_iter().map(|s| dir.join(s)).filter(|p| p.is_file()));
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
            && let Ok(table) = toml::from_str::<toml::Table>(&text)
        {
            let mut found = Vec::new();
            walk(&toml::Value::Table(table), canon.parent().unwrap_or(Path::new(".")), &mut found);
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
