//! `tugsim escort report`: what a designer hands to class for an escort notation, from the
//! escort mimic's direct solver (models.md §7.1) at each escort speed: the largest steering and
//! braking forces of the escort capability, and of the part of it inside the operating limits
//! (the tug's escort heel limit, the line's SWL), each with its heel, drift, attitude, azimuth,
//! rpm, line angles and tension against SWL and MBL; the force diagram; the equilibria that are
//! dynamically unstable; the tug's GZ-based heel angles; and the assumptions and model sources.
//!
//! Outputs: `report.json` (the numbers) and `report.html` (self-contained: inline style sheet
//! and SVG, no script, nothing loaded), both written through a temporary file and a rename once
//! every speed is computed (an interrupted report writes nothing).
//!
//! The capability is the polar's (`escort polar`, same sweep: azimuths 0–180° by 5°, 8 rpm
//! levels): a converged, statically stable equilibrium with the line taut, the tug abaft the
//! ship's towing point and heeled less than the downflooding angle. "Usable" adds |heel| ≤ the
//! tug file's `escort_heel_limit_deg`, the largest line tension ≤ the line file's SWL and
//! dynamic stability (no growing mode: an unstable equilibrium is held only by active control).

mod page;

use std::path::{Path, PathBuf};

use anyhow::{Result, bail};
use serde_json::{Value, json};
use tugsim_sim::escort::capability::is_usable;
use tugsim_sim::escort::point::EscortPoint;
use tugsim_sim::escort::polar::{PolarSummary, direct_polar, summarize};
use tugsim_sim::escort::{EscortRig, rig_from_files};
use tugsim_sim::units::n_to_tonnes;

/// Format marker of `report.json`.
pub const ESCORT_REPORT_FORMAT: &str = "tugsim-escort-report-1";

/// Options of `escort report`.
pub struct ReportArgs {
    /// Tug file.
    pub tug: PathBuf,
    /// Ship file.
    pub ship: PathBuf,
    /// Line file.
    pub line: PathBuf,
    /// Line length [m] (default: the line file's).
    pub line_length_m: Option<f64>,
    /// Escort speeds [kn].
    pub speeds_kn: Vec<f64>,
    /// Output folder.
    pub out: PathBuf,
}

/// The operating limits a point is judged against.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// The tug's escort heel limit [deg].
    pub heel_deg: f64,
    /// The line's safe working load [t].
    pub swl_t: f64,
    /// The line's minimum breaking load [t].
    pub mbl_t: f64,
}

impl Limits {
    fn of(rig: &EscortRig) -> Self {
        Self {
            heel_deg: rig.tug.particulars.heel_limit_rad.to_degrees(),
            swl_t: n_to_tonnes(rig.line.swl_n),
            mbl_t: n_to_tonnes(rig.line.mbl_n),
        }
    }

    /// What a capability point exceeds: `"heel"`, `"swl"`.
    pub fn exceeded(&self, p: &EscortPoint) -> Vec<&'static str> {
        let mut out = Vec::new();
        if p.heel_deg.abs() > self.heel_deg {
            out.push("heel");
        }
        if p.tension_t > self.swl_t {
            out.push("swl");
        }
        out
    }

    /// A usable point: in the capability, inside the operating limits and dynamically stable
    /// (an unstable equilibrium cannot be held without active control).
    pub fn usable(&self, p: &EscortPoint) -> bool {
        is_usable(p, self.heel_deg, self.swl_t)
    }
}

/// One escort speed of the report.
pub struct SpeedResult {
    /// Escort speed [kn].
    pub speed_kn: f64,
    /// Every point of the sweep.
    pub points: Vec<EscortPoint>,
    /// The polar's envelope (the whole capability).
    pub summary: PolarSummary,
}

/// The point of `points` kept by `keep` with the largest `key`.
pub fn best(points: &[EscortPoint], keep: impl Fn(&EscortPoint) -> bool, key: impl Fn(&EscortPoint) -> f64) -> Option<&EscortPoint> {
    points.iter().filter(|p| keep(p) && key(p).is_finite()).max_by(|a, b| key(a).total_cmp(&key(b)))
}

fn finite(x: f64) -> Value {
    if x.is_finite() { json!(x) } else { Value::Null }
}

/// A point as the report describes it, with the force it is the maximum of.
fn point_json(p: &EscortPoint, force_t: f64, limits: &Limits) -> Value {
    json!({
        "force_t": finite(force_t),
        "steering_t": finite(p.steering_t),
        "braking_t": finite(p.braking_t),
        "azimuth_deg": p.azimuth_deg,
        "propeller_rpm_cmd": p.propeller_rpm_cmd,
        "propeller_rpm": finite(p.propeller_rpm),
        "engine_power_kw": finite(p.engine_power_kw),
        "heel_deg": finite(p.heel_deg),
        "drift_deg": finite(p.drift_deg),
        "heading_rel_deg": finite(p.heading_rel_deg),
        "x_rel_m": finite(p.x_rel_m),
        "y_rel_m": finite(p.y_rel_m),
        "tension_t": finite(p.tension_t),
        "tension_over_swl": finite(p.tension_t / limits.swl_t),
        "tension_over_mbl": finite(p.tension_t / limits.mbl_t),
        "line_angle_deg": finite(p.line_angle_deg),
        "line_vertical_ship_deg": finite(p.line_vertical_ship_deg),
        "line_vertical_tug_deg": finite(p.line_vertical_tug_deg),
        "statically_stable": p.statically_stable,
        "dynamically_stable": p.dynamically_stable,
        "max_growth_rate_1_s": finite(p.max_growth_rate_1_s),
        "beyond_deck_edge": p.beyond_deck_edge,
        "exceeds": limits.exceeded(p),
    })
}

fn max_json(p: Option<&EscortPoint>, force: impl Fn(&EscortPoint) -> f64, limits: &Limits) -> Value {
    p.map_or(Value::Null, |p| point_json(p, force(p), limits))
}

pub fn steering(p: &EscortPoint) -> f64 {
    p.steering_t.abs()
}

pub fn braking(p: &EscortPoint) -> f64 {
    p.braking_t
}

/// The JSON of one speed.
fn speed_json(s: &SpeedResult, limits: &Limits) -> Value {
    let cap = |p: &EscortPoint| p.in_capability();
    let usable = |p: &EscortPoint| limits.usable(p);
    let unstable: Vec<Value> = s
        .points
        .iter()
        .filter(|p| p.in_capability() && !p.dynamically_stable)
        .map(|p| {
            json!({
                "azimuth_deg": p.azimuth_deg,
                "propeller_rpm_cmd": p.propeller_rpm_cmd,
                "steering_t": finite(p.steering_t),
                "braking_t": finite(p.braking_t),
                "heel_deg": finite(p.heel_deg),
                "max_growth_rate_1_s": finite(p.max_growth_rate_1_s),
                "critical_mode_period_s": finite(p.critical_mode_period_s),
            })
        })
        .collect();
    let count = |f: &dyn Fn(&EscortPoint) -> bool| s.points.iter().filter(|p| f(p)).count();
    json!({
        "speed_kn": s.speed_kn,
        "bollard_pull_t": finite(s.summary.bollard_pull_t),
        "points": s.summary.points,
        "equilibria": s.summary.converged,
        "capability_points": s.summary.capability,
        "usable_points": count(&usable),
        "beyond_heel_limit_points": count(&|p| p.in_capability() && p.heel_deg.abs() > limits.heel_deg),
        "beyond_swl_points": count(&|p| p.in_capability() && p.tension_t > limits.swl_t),
        "beyond_deck_edge_points": count(&|p| p.in_capability() && p.beyond_deck_edge),
        "unstable_equilibria": unstable.len(),
        "max_steering": max_json(best(&s.points, cap, steering), steering, limits),
        "max_braking": max_json(best(&s.points, cap, braking), braking, limits),
        "max_steering_usable": max_json(best(&s.points, usable, steering), steering, limits),
        "max_braking_usable": max_json(best(&s.points, usable, braking), braking, limits),
        "unstable_points": unstable,
    })
}

/// The assumptions the numbers rest on (also on the page).
pub const ASSUMPTIONS: &[&str] = &[
    "Steady escort in calm, deep water: no wind, current or waves; the ship sails straight at the escort speed, restrained in every degree of freedom (only its geometry and towing point matter).",
    "Both propulsion units at the same azimuth and propeller-speed set-point (the escort mimic of the seed paper, models.md §7.1); sweep of azimuths 0–180° by 5° and 8 propeller speeds from idle to rated, the same as `tugsim escort polar`.",
    "Equilibria by the direct solver: Newton on the tug's 6-DOF steady equations with the elastic-catenary towline, with continuation along the sweep (models.md §7.1); stability from the eigenvalues of the linearised coupled dynamics.",
    "Escort capability: converged, statically stable, line taut (over 1 % of the bollard pull), tug abaft the ship's towing point, heel below the downflooding angle. Usable: also |heel| at most the tug file's escort heel limit, the largest line tension at most the line file's SWL, and dynamically stable (an unstable equilibrium is held only by active control).",
    "Steering force: the line force on the ship across her centreline; braking force: along it, aft positive (models.md §7.1 outputs).",
    "GZ-based heel limit: the smaller of the angle of the largest righting arm and the downflooding angle, from the tug's section hull (beyond the largest GZ a steady heeling moment leaves no margin; beyond downflooding the tug floods) [A].",
];

/// The comment block at the head of an input file: where its data come from, as it says.
fn file_sources(path: &Path) -> String {
    let Ok(text) = crate::files::read_input(path) else { return String::new() };
    text.lines()
        .take_while(|l| l.trim_start().starts_with('#') || l.trim().is_empty())
        .map(|l| l.trim_start_matches('#').trim())
        .collect::<Vec<_>>()
        .join("\n")
        .trim()
        .to_string()
}

fn tug_json(rig: &EscortRig, path: &Path) -> Value {
    let gz = &rig.tug.gz;
    let gz_limit = gz.angle_of_max_gz_rad.min(gz.downflooding_rad);
    json!({
        "file": path.display().to_string(),
        "type_name": rig.tug.type_name,
        "bollard_pull_t": n_to_tonnes(rig.bollard_pull_n),
        "escort_heel_limit_deg": rig.tug.particulars.heel_limit_rad.to_degrees(),
        "deck_edge_deg": gz.deck_edge_rad.to_degrees(),
        "gm_t_m": gz.gm_t_m,
        "max_gz_m": gz.max_gz_m,
        "angle_of_max_gz_deg": gz.angle_of_max_gz_rad.to_degrees(),
        "downflooding_deg": gz.downflooding_rad.to_degrees(),
        "downflooding_point": gz.downflooding_name,
        "vanishing_stability_deg": gz.vanishing_rad.to_degrees(),
        "gz_heel_limit_deg": gz_limit.to_degrees(),
        "sources": file_sources(path),
    })
}

/// Computes every speed and writes `report.json` and `report.html` into `args.out`.
pub fn report(args: &ReportArgs) -> Result<std::process::ExitCode> {
    if args.speeds_kn.is_empty() {
        bail!("--speeds is empty: give at least one escort speed in knots");
    }
    if let Some(bad) = args.speeds_kn.iter().find(|v| !(v.is_finite() && **v > 0.0 && **v <= 30.0)) {
        bail!("escort speed {bad} kn: the escort mimic needs a forward speed in (0, 30] kn");
    }
    if let Some(l) = args.line_length_m
        && !(l.is_finite() && l > 0.0)
    {
        bail!("--line-length-m {l}: a line length must be > 0 m");
    }
    let mut speeds: Vec<f64> = Vec::new();
    for v in &args.speeds_kn {
        if !speeds.contains(v) {
            speeds.push(*v);
        }
    }
    let mut results = Vec::new();
    let mut first_rig = None;
    for &v in &speeds {
        if crate::files::interrupted() {
            eprintln!("interrupted before {v} kn; no report written");
            return Ok(std::process::ExitCode::from(130));
        }
        let rig = rig_from_files(&args.ship, &args.tug, &args.line, v, args.line_length_m).map_err(|e| anyhow::anyhow!("{e}"))?;
        let spec = crate::escort_cli::default_spec(&rig, None, None)?;
        let points = direct_polar(&rig, &spec, &mut |_, _| {});
        let summary = summarize(&rig, &points);
        results.push(SpeedResult { speed_kn: v, points, summary });
        first_rig.get_or_insert(rig);
    }
    let Some(rig) = first_rig else { bail!("no speed to compute") };
    let limits = Limits::of(&rig);
    let report = json!({
        "format": ESCORT_REPORT_FORMAT,
        "tug": tug_json(&rig, &args.tug),
        "ship": {
            "file": args.ship.display().to_string(),
            "type_name": rig.ship.type_name,
            "lpp_m": rig.ship_lpp_m,
            "sources": file_sources(&args.ship),
        },
        "line": {
            "file": args.line.display().to_string(),
            "name": rig.line.name,
            "length_m": rig.line_length_m,
            "mbl_t": limits.mbl_t,
            "swl_t": limits.swl_t,
            "design_force_t": n_to_tonnes(rig.line.design_force_n),
            "sources": file_sources(&args.line),
        },
        "limits": { "heel_deg": limits.heel_deg, "swl_t": limits.swl_t, "mbl_t": limits.mbl_t },
        "speeds": results.iter().map(|s| speed_json(s, &limits)).collect::<Vec<_>>(),
        "assumptions": ASSUMPTIONS,
        "equations": "models.md §7.1 (escort mimic, direct solver, stability), §3 (tug 6-DOF model), §5 (elastic catenary), tug::gz (righting arm from the section hull)",
    });
    std::fs::create_dir_all(&args.out).map_err(|e| anyhow::anyhow!("cannot create {}: {e}", args.out.display()))?;
    let html = page::page(&report, &results, &limits);
    crate::files::write_atomic(&args.out.join("report.json"), (serde_json::to_string_pretty(&report)? + "\n").as_bytes())?;
    crate::files::write_atomic(&args.out.join("report.html"), html.as_bytes())?;
    for s in &results {
        let usable_steering = best(&s.points, |p| limits.usable(p), steering).map(steering);
        let usable_braking = best(&s.points, |p| limits.usable(p), braking).map(braking);
        if s.summary.capability == 0 {
            println!("{} kn: no equilibrium in the escort capability (the tug cannot hold a steady escort position)", s.speed_kn);
            continue;
        }
        let t = |x: Option<f64>| x.filter(|x| x.is_finite()).map_or("none".to_string(), |x| format!("{x:.1} t"));
        println!(
            "{} kn: max steering {}, braking {} (capability); usable (within {:.0}° heel and {:.0} t SWL, stable): {}, {}",
            s.speed_kn,
            t(Some(s.summary.max_steering_force_t)),
            t(Some(s.summary.max_braking_force_t)),
            limits.heel_deg,
            limits.swl_t,
            t(usable_steering),
            t(usable_braking),
        );
    }
    println!("escort report in {}", args.out.display());
    if results.iter().all(|s| s.summary.capability == 0) {
        bail!("no equilibrium found at any speed: the tug cannot hold a steady escort position (files in {})", args.out.display());
    }
    Ok(std::process::ExitCode::SUCCESS)
}
