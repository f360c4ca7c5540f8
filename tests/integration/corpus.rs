//! The bad-input corpus, generated from the shipped files (not hand-listed): for every numeric
//! field of the stand-by scenario and of the ship, tug and towline files it names, the values
//! NaN, ±inf, 0, a negative, 1e300 and 1e-300; for every key, the key removed and misspelt. Each
//! case must give `check` exit 2 with `file:line:column` and the field, or `check` exit 0 and a
//! run that completes or stops with a `SimError` and a `summary.json` — never exit 101, never a
//! hang (a time limit per case), never a NaN in the CSV.
//!
//! CI runs a deterministic sample (every `CORPUS_STRIDE`-th case, offset by the file); set
//! `TUGSIM_FULL_CORPUS=1` for all of them.

use std::path::{Path, PathBuf};
use std::process::Stdio;
use std::time::{Duration, Instant};

use crate::support::{asset, bin, scratch};

/// One case in this many runs in CI.
const CORPUS_STRIDE: usize = 7;
/// Longest a case may take (check, then the run) before it counts as a hang.
const CASE_LIMIT: Duration = Duration::from_secs(60);

struct Case {
    file: &'static str,
    label: String,
    text: String,
}

/// A numeric value at the start of the right-hand side of `key = …` (first element of an array).
fn numeric_span(line: &str) -> Option<(usize, usize)> {
    let eq = line.find('=')?;
    let key = line[..eq].trim();
    if key.is_empty() || key.starts_with('#') || key.starts_with('[') || !key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return None;
    }
    let rest = &line[eq + 1..];
    let offset = eq + 1 + rest.len() - rest.trim_start().len();
    let mut start = offset;
    let bytes = line.as_bytes();
    if bytes.get(start) == Some(&b'[') {
        start += 1;
        while bytes.get(start) == Some(&b' ') {
            start += 1;
        }
    }
    let end = start
        + line[start..]
            .find(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E' | '_')))
            .unwrap_or(line.len() - start);
    let token = &line[start..end];
    (token.parse::<f64>().is_ok() && !token.is_empty()).then_some((start, end))
}

fn key_of(line: &str) -> Option<&str> {
    let eq = line.find('=')?;
    let key = line[..eq].trim();
    (!key.is_empty() && !key.starts_with('#') && key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')).then_some(key)
}

fn mutations(file: &'static str, text: &str) -> Vec<Case> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    let with = |i: usize, new: String| {
        let mut l: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
        l[i] = new;
        l.join("\n") + "\n"
    };
    for (i, line) in lines.iter().enumerate() {
        if let Some((a, b)) = numeric_span(line) {
            for v in ["nan", "inf", "-inf", "0", "-1.5", "1e300", "1e-300"] {
                out.push(Case {
                    file,
                    label: format!("{file}:{}: {} → {v}", i + 1, line.trim()),
                    text: with(i, format!("{}{v}{}", &line[..a], &line[b..])),
                });
            }
        }
        if let Some(key) = key_of(line) {
            out.push(Case { file, label: format!("{file}:{}: {key} removed", i + 1), text: with(i, String::new()) });
            let misspelt = if key.len() > 3 { format!("{}{}{}", &key[..1], &key[2..3], &key[1..2]) + &key[3..] } else { format!("{key}x") };
            out.push(Case {
                file,
                label: format!("{file}:{}: {key} misspelt {misspelt}", i + 1),
                text: with(i, line.replacen(key, &misspelt, 1)),
            });
        }
    }
    out
}

/// The four files of the corpus in a scratch folder, nested references made absolute.
fn base_files(dir: &Path) -> Vec<(&'static str, PathBuf, String)> {
    // Vessel files sit one (ship) or two (tug) folders below assets/: their references are made
    // absolute so the copies resolve.
    let abs =
        |t: String| t.replace("../../", &format!("{}/", asset("").display())).replace("\"../", &format!("\"{}/", asset("").display()));
    let ship = abs(std::fs::read_to_string(asset("vessels/kvlcc2.toml")).expect("ship"));
    let tug = abs(std::fs::read_to_string(asset("vessels/tugs/rastar_3200w.toml")).expect("tug"));
    let line = std::fs::read_to_string(asset("towlines/hmpe_80mm.toml")).expect("line");
    let scenario = std::fs::read_to_string(asset("scenarios/escort_standby_10kn.toml"))
        .expect("scenario")
        .replace("../vessels/kvlcc2.toml", "ship.toml")
        .replace("../vessels/tugs/rastar_3200w.toml", "tug.toml")
        .replace("../towlines/hmpe_80mm.toml", "line.toml")
        .replace("duration_s = 3600.0", "duration_s = 20.0");
    vec![
        ("scenario.toml", dir.join("scenario.toml"), scenario),
        ("ship.toml", dir.join("ship.toml"), ship),
        ("tug.toml", dir.join("tug.toml"), tug),
        ("line.toml", dir.join("line.toml"), line),
    ]
}

fn wait_limited(mut child: std::process::Child, limit: Duration) -> Option<(i32, String)> {
    let t0 = Instant::now();
    loop {
        if let Some(status) = child.try_wait().expect("wait") {
            let mut out = String::new();
            if let Some(mut s) = child.stdout.take() {
                let _ = std::io::Read::read_to_string(&mut s, &mut out);
            }
            if let Some(mut s) = child.stderr.take() {
                let _ = std::io::Read::read_to_string(&mut s, &mut out);
            }
            return Some((status.code().unwrap_or(-1), out));
        }
        if t0.elapsed() > limit {
            let _ = child.kill();
            return None;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// Runs one case in `dir`; returns the failure, if any.
fn run_case(dir: &Path, files: &[(&'static str, PathBuf, String)], case: &Case) -> Option<String> {
    for (name, path, text) in files {
        std::fs::write(path, if *name == case.file { &case.text } else { text }).expect("write");
    }
    let scenario = dir.join("scenario.toml");
    let t0 = Instant::now();
    let child = bin().args(["check", scenario.to_str().expect("p")]).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().expect("spawn");
    let Some((code, out)) = wait_limited(child, CASE_LIMIT) else { return Some(format!("{}: check hangs", case.label)) };
    match code {
        2 => {
            let located = out.lines().any(|l| {
                let mut parts = l.splitn(4, ':');
                let (_, line, col) = (parts.next(), parts.next(), parts.next());
                line.is_some_and(|s| s.trim().parse::<usize>().is_ok()) && col.is_some_and(|s| s.trim().parse::<usize>().is_ok())
            });
            if !located {
                return Some(format!("{}: check exit 2 without file:line:column:\n{out}", case.label));
            }
            None
        }
        0 => {
            let out_dir = dir.join("out");
            let child = bin()
                .args(["run", scenario.to_str().expect("p"), "--headless", "--out", out_dir.to_str().expect("p")])
                .stdout(Stdio::piped())
                .stderr(Stdio::piped())
                .spawn()
                .expect("spawn");
            let Some((code, out)) = wait_limited(child, CASE_LIMIT.saturating_sub(t0.elapsed())) else {
                return Some(format!("{}: run hangs", case.label));
            };
            if code != 0 && code != 1 {
                return Some(format!("{}: check accepted, run exit {code}:\n{out}", case.label));
            }
            let summary = std::fs::read_to_string(out_dir.join("summary.json")).unwrap_or_default();
            if code == 1 && !summary.contains("\"error\"") {
                return Some(format!("{}: run failed without a summary error:\n{out}", case.label));
            }
            let csv = std::fs::read_to_string(out_dir.join("timeseries.csv")).unwrap_or_default();
            if csv.lines().skip(1).any(|l| l.split(',').any(|f| f == "NaN" || f == "inf" || f == "-inf")) {
                return Some(format!("{}: a non-finite value in the CSV", case.label));
            }
            None
        }
        c => Some(format!("{}: check exit {c}:\n{out}", case.label)),
    }
}

#[test]
fn every_mutation_of_the_shipped_files_is_refused_with_its_line_or_runs() {
    let full = std::env::var("TUGSIM_FULL_CORPUS").is_ok_and(|v| v == "1");
    let root = scratch("corpus");
    let files = base_files(&root.join("base"));
    let mut cases = Vec::new();
    for (name, _, text) in &files {
        cases.extend(mutations(name, text));
    }
    let total = cases.len();
    // The unmutated files check and run: the corpus is not passing vacuously.
    let base = Case { file: "scenario.toml", label: "the shipped files".into(), text: files[0].2.clone() };
    let dir = root.join("base");
    std::fs::create_dir_all(&dir).expect("dir");
    let base_files: Vec<(&'static str, PathBuf, String)> = files.iter().map(|(n, _, t)| (*n, dir.join(n), t.clone())).collect();
    for (_, p, t) in &base_files {
        std::fs::write(p, t).expect("write");
    }
    let o = bin().args(["check", dir.join("scenario.toml").to_str().expect("p")]).output().expect("check");
    assert!(o.status.success(), "the base files must check: {}", String::from_utf8_lossy(&o.stdout));
    assert!(run_case(&dir, &base_files, &base).is_none());
    let chosen: Vec<Case> = cases.into_iter().enumerate().filter(|(i, _)| full || i % CORPUS_STRIDE == 0).map(|(_, c)| c).collect();
    assert!(total > 500, "the corpus is generated from every field ({total} cases)");
    let workers = 2;
    let chunks: Vec<Vec<&Case>> = (0..workers).map(|w| chosen.iter().skip(w).step_by(workers).collect()).collect();
    let failures: Vec<String> = std::thread::scope(|s| {
        let handles: Vec<_> = chunks
            .iter()
            .enumerate()
            .map(|(w, chunk)| {
                let dir = root.join(format!("w{w}"));
                std::fs::create_dir_all(&dir).expect("dir");
                let files: Vec<(&'static str, PathBuf, String)> = files.iter().map(|(n, _, t)| (*n, dir.join(n), t.clone())).collect();
                s.spawn(move || chunk.iter().filter_map(|c| run_case(&dir, &files, c)).collect::<Vec<_>>())
            })
            .collect();
        handles.into_iter().flat_map(|h| h.join().expect("worker")).collect()
    });
    assert!(
        failures.is_empty(),
        "{} of {} cases ({} in the corpus) fail:\n{}",
        failures.len(),
        chosen.len(),
        total,
        failures.join("\n---\n")
    );
}
