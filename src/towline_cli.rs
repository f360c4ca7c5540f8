//! `tugsim towline solve`: the elastic-catenary calculator for engineers and for checks.
//!
//! Conventions: end A (ship towing point) at the origin; end B (tug towing point) at horizontal
//! distance `l_m ≥ 0` and height `h_m = z_B − z_A`, positive up; `W_N_per_m > 0` sinks (negative:
//! buoyant); `TH_N` is the horizontal tension; `TV_B_N` the vertical tension component at B,
//! positive when the line rises into B (it pulls B down); `V_A_N = TV_B_N − W·L` the vertical force
//! of the line on A, positive up.

use std::path::Path;
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use serde_json::json;
use tugsim_sim::towline::catenary::{CatenaryInput, CatenarySolution, solve};

/// The columns a cases file must have.
pub const INPUT_COLUMNS: [&str; 5] = ["l_m", "h_m", "L_m", "W_N_per_m", "EA_N"];
/// The columns appended to each row.
pub const OUTPUT_COLUMNS: [&str; 6] = ["TH_N", "TV_B_N", "V_A_N", "iterations", "converged", "error"];

/// The JSON object `towline solve --json` prints for a solution.
pub fn describe(sol: &CatenarySolution) -> serde_json::Value {
    json!({
        "TH_N": sol.horizontal_tension,
        "TV_B_N": sol.vertical_tension_b,
        "V_A_N": sol.vertical_force_a,
        "T_A_N": sol.tension_a,
        "T_B_N": sol.tension_b,
        "iterations": sol.iterations,
        "converged": sol.converged,
        "branch": format!("{:?}", sol.branch),
        "residual_m": sol.residual,
    })
}

/// One case from the command line.
pub fn solve_one(input: CatenaryInput, json_out: bool) -> Result<ExitCode> {
    let sol = solve(&input, None).map_err(|e| anyhow::anyhow!("{e}"))?;
    if json_out {
        println!("{}", describe(&sol));
    } else {
        println!(
            "Elastic catenary: l = {} m, h = {} m, L = {} m, W = {} N/m, EA = {} N",
            input.span, input.height, input.length, input.weight, input.ea
        );
        println!("  TH   = {:14.3} N   horizontal tension", sol.horizontal_tension);
        println!("  TV_B = {:14.3} N   vertical tension at B (line rises into B if > 0)", sol.vertical_tension_b);
        println!("  V_A  = {:14.3} N   vertical force on A, up positive", sol.vertical_force_a);
        println!("  T_A  = {:14.3} N,  T_B = {:.3} N", sol.tension_a, sol.tension_b);
        println!(
            "  {} after {} iterations ({:?}), residual {:.2e} m",
            if sol.converged { "converged" } else { "NOT converged" },
            sol.iterations,
            sol.branch,
            sol.residual
        );
    }
    Ok(if sol.converged { ExitCode::SUCCESS } else { ExitCode::from(2) })
}

fn parse_row(record: &csv::StringRecord, idx: &[usize; 5]) -> std::result::Result<CatenaryInput, String> {
    let mut v = [0.0; 5];
    for (k, &i) in idx.iter().enumerate() {
        let raw = record.get(i).unwrap_or("").trim();
        v[k] = raw.parse::<f64>().map_err(|_| format!("{}: expected a number, got \"{raw}\"", INPUT_COLUMNS[k]))?;
    }
    let input = CatenaryInput { span: v[0], height: v[1], length: v[2], weight: v[3], ea: v[4] };
    input.validate().map_err(|e| e.to_string())?;
    Ok(input)
}

/// A file of cases; writes `out` (or stdout) with the result columns appended.
/// The output goes through a temporary file renamed into place when complete, and is refused when
/// it is the input; Ctrl-C stops with exit 130 and leaves no partial output.
pub fn solve_cases(path: &Path, out: Option<&Path>) -> Result<ExitCode> {
    let text = crate::files::read_input(path)?;
    if let Some(o) = out {
        crate::files::refuse_overwriting_input(o, &[path])?;
    }
    let mut reader = csv::ReaderBuilder::new().flexible(true).from_reader(text.as_bytes());
    let header = reader.headers().with_context(|| format!("{}: no header row", path.display()))?.clone();
    let mut idx = [0usize; 5];
    for (k, name) in INPUT_COLUMNS.iter().enumerate() {
        match header.iter().position(|h| h.trim() == *name) {
            Some(i) => idx[k] = i,
            None => bail!("{}:1: the header lacks the column `{name}` (needs {})", path.display(), INPUT_COLUMNS.join(",")),
        }
    }
    let mut file = out.map(crate::files::AtomicFile::create).transpose()?;
    let sink: Box<dyn std::io::Write + '_> = match &mut file {
        Some(f) => Box::new(f),
        None => Box::new(std::io::stdout().lock()),
    };
    let mut writer = csv::Writer::from_writer(sink);
    let mut head: Vec<String> = header.iter().map(str::to_string).collect();
    head.extend(OUTPUT_COLUMNS.iter().map(|s| s.to_string()));
    writer.write_record(&head)?;
    let (mut ok, mut bad) = (0usize, 0usize);
    let mut warm: Option<CatenarySolution> = None;
    for (row, record) in reader.records().enumerate() {
        if crate::files::interrupted() {
            eprintln!("interrupted at row {}; no output written", row + 2);
            return Ok(ExitCode::from(130));
        }
        let line = row + 2;
        let record = match record {
            Ok(r) => r,
            Err(e) => {
                eprintln!("{}:{line}: unreadable row: {e}", path.display());
                bad += 1;
                continue;
            }
        };
        let mut fields: Vec<String> = record.iter().map(str::to_string).collect();
        fields.resize(header.len(), String::new());
        match parse_row(&record, &idx) {
            Ok(input) => {
                // Neighbouring rows of a sweep are close: warm-start from the previous solution.
                let seed = warm.as_ref().and_then(|w| w.predict_warm_start(&input));
                match solve(&input, seed) {
                    Ok(sol) => {
                        fields.extend([
                            sol.horizontal_tension.to_string(),
                            sol.vertical_tension_b.to_string(),
                            sol.vertical_force_a.to_string(),
                            sol.iterations.to_string(),
                            sol.converged.to_string(),
                            String::new(),
                        ]);
                        if sol.converged {
                            ok += 1;
                        } else {
                            bad += 1;
                        }
                        warm = Some(sol);
                    }
                    Err(e) => {
                        eprintln!("{}:{line}: {e}", path.display());
                        fields.extend(["", "", "", "0", "false"].map(String::from));
                        fields.push(e.to_string());
                        bad += 1;
                    }
                }
            }
            Err(msg) => {
                eprintln!("{}:{line}: {msg}", path.display());
                fields.extend(["", "", "", "0", "false"].map(String::from));
                fields.push(msg);
                bad += 1;
            }
        }
        writer.write_record(&fields)?;
    }
    writer.flush()?;
    drop(writer);
    if let Some(f) = file {
        f.commit()?;
    }
    if out.is_some() {
        eprintln!("{ok} case(s) solved, {bad} failed");
    }
    Ok(if bad == 0 { ExitCode::SUCCESS } else { ExitCode::from(2) })
}
